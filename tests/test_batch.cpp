// Batch kernels (include/xform/batch.hpp). What is proved, for float and double, for every
// batch function and n in {0, 1, 2, 3, 7, 8, 9, 31, 1000} (so vector bodies, their remainders
// and the 16-element blocks of transform_points_soa are all reached) on seeded random inputs:
//  - every output element equals the scalar function's result for that element: bitwise where
//    the target cannot fuse (xt::kMayFuse false, e.g. the -ffp-contract=off sanitizer build),
//    within a small FMA-contraction bound of the sum of the absolute products otherwise;
//  - it agrees with the GLM loop (glm::mat4 * glm::vec4(p, 1), mat3_cast, quat_cast, mat4 *
//    mat4) within a few eps of that scale, and with the long double reference within the
//    scalar function's documented bound (docs/glm.md); the worst cases are printed
//    ([measured]);
//  - in place (out == in, out == a or b, each SoA stream onto itself) gives the out-of-place
//    result; n == 0 with null pointers does nothing; a NaN in one element's input reaches that
//    element's output only, the others are unchanged bitwise;
//  - the non-<cmath> kernels are constexpr (static_assert);
//  - C++20: the std::span overloads return true and equal the pointer forms, and refuse a
//    short output (or mismatched inputs) by returning false and writing nothing.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include <xform/batch.hpp>

#include "affine_support.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;

template <class T>
class Batch : public ::testing::Test {};
TYPED_TEST_SUITE(Batch, xt::Scalars, xt::ScalarNames);

constexpr std::size_t kSizes[] = {0, 1, 2, 3, 7, 8, 9, 31, 1000};

template <class X>
auto comps(const X& x) {
    return xt::fma_detail::components(x);
}

/// max over components of |a - b| / (eps * scale); NaN if either is NaN.
template <class T, std::size_t N>
ld worst_eps(const std::array<ld, N>& a, const std::array<ld, N>& b, const std::array<ld, N>& scale) {
    ld w = 0;
    for (std::size_t i = 0; i < N; ++i) {
        const ld s = std::max(scale[i], static_cast<ld>(std::numeric_limits<T>::min()));
        w = xt::max_nan(w, std::fabs(a[i] - b[i]) / (xt::eps<T>() * s));
    }
    return w;
}

/// Worst cases of one kernel, in eps of the scale: against the scalar call, GLM, long double.
struct worst_t {
    ld scalar = 0, glm = 0, ref = 0;
};

/// Checks one batch output element: equal to the scalar result up to FMA contraction
/// (`fma_bound`), within `glm_bound` of GLM's and `ref_bound` of the long double reference,
/// all in eps of the per-component `scale`.
template <class T, class V, std::size_t N>
void check_element(worst_t& w, const V& batch, const V& scalar, const V& glm, const std::array<ld, N>& ref,
                   const std::array<ld, N>& scale, ld fma_bound, ld glm_bound, ld ref_bound) {
    XT_EXPECT_EQ_UP_TO_FMA(T, batch, scalar, scale, fma_bound);
    const ld ds = worst_eps<T>(comps(batch), comps(scalar), scale);
    const ld dg = worst_eps<T>(comps(batch), comps(glm), scale);
    const ld dr = worst_eps<T>(comps(batch), ref, scale);
    EXPECT_LE(dg, glm_bound) << "vs GLM";
    EXPECT_LE(dr, ref_bound) << "vs long double";
    w.scalar = xt::max_nan(w.scalar, ds);
    w.glm = xt::max_nan(w.glm, dg);
    w.ref = xt::max_nan(w.ref, dr);
}

template <class T>
void print_worst(const char* what, const worst_t& w) {
    std::printf("[measured] %s<%s>: worst vs scalar %.2Lf, vs GLM %.2Lf, vs long double %.2Lf eps of the scale\n", what,
                xt::type_name<T>(), w.scalar, w.glm, w.ref);
}

/// Expects a and b equal up to FMA contraction, element by element (in place vs out of place).
template <class T, class V>
void expect_same(const std::vector<V>& a, const std::vector<V>& b, ld scale, ld bound) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) XT_EXPECT_EQ_UP_TO_FMA(T, a[i], b[i], scale, bound) << "element " << i;
}

template <class T>
std::vector<xform::vec3<T>> random_points(xt::rng& r, std::size_t n) {
    std::vector<xform::vec3<T>> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(xt::uniform_vec3<T>(r, -10, 10));
    return v;
}
template <class T>
std::vector<xform::vec4<T>> random_vec4s(xt::rng& r, std::size_t n) {
    std::vector<xform::vec4<T>> v;
    for (std::size_t i = 0; i < n; ++i) {
        const xform::vec3<T> p = xt::uniform_vec3<T>(r, -10, 10);
        v.emplace_back(p, xt::uniform_t<T>(r, -2, 2));
    }
    return v;
}
template <class T>
std::vector<xform::mat4<T>> random_mat4s(xt::rng& r, std::size_t n) {
    std::vector<xform::mat4<T>> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(xt::random_mat4<T>(r));
    return v;
}

/// Per row of the point transform: sum_k abs(m_ik p_k) (+ abs(t_i) for points), in long double.
template <class T>
std::array<ld, 3> affine_scale(const xform::mat4<T>& m, const xform::vec3<T>& p, bool point) {
    std::array<ld, 3> s{};
    for (int i = 0; i < 3; ++i) {
        ld a = 0;
        for (int k = 0; k < 3; ++k) a += std::fabs(static_cast<ld>(m[k][i]) * static_cast<ld>(p[k]));
        if (point) a += std::fabs(static_cast<ld>(m[3][i]));
        s[static_cast<std::size_t>(i)] = a;
    }
    return s;
}
template <class T>
std::array<ld, 3> affine_ref(const xform::mat4<T>& m, const xform::vec3<T>& p, bool point) {
    std::array<ld, 3> s{};
    for (int i = 0; i < 3; ++i) {
        ld a = point ? static_cast<ld>(m[3][i]) : 0;
        for (int k = 0; k < 3; ++k) a += static_cast<ld>(m[k][i]) * static_cast<ld>(p[k]);
        s[static_cast<std::size_t>(i)] = a;
    }
    return s;
}

// ---- each kernel against the scalar call, GLM and long double ------------------------------------

TYPED_TEST(Batch, TransformPointsEqualsScalarGlmAndLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1);
    worst_t w;
    for (const std::size_t n : kSizes) {
        const xform::mat4<T> m = xt::random_affine<T>(r);
        const auto in = random_points<T>(r, n);
        std::vector<xform::vec3<T>> out(n);
        xform::transform_points(m, in.data(), out.data(), n);
        const auto gm = xform::to_glm(m);
        for (std::size_t i = 0; i < n; ++i)
            check_element<T>(w, out[i], xform::transform_point(m, in[i]),
                             xform::from_glm(glm::vec<3, T, glm::defaultp>(gm * glm::vec<4, T, glm::defaultp>(xform::to_glm(in[i]), T(1)))),
                             affine_ref(m, in[i], true), affine_scale(m, in[i], true), 4, 4, 3);
    }
    print_worst<T>("transform_points", w);
}

TYPED_TEST(Batch, TransformVectorsEqualsScalarGlmAndLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(2);
    worst_t w;
    for (const std::size_t n : kSizes) {
        const xform::mat4<T> m = xt::random_affine<T>(r);
        const auto in = random_points<T>(r, n);
        std::vector<xform::vec3<T>> out(n);
        xform::transform_vectors(m, in.data(), out.data(), n);
        const auto gm = xform::to_glm(m);
        for (std::size_t i = 0; i < n; ++i)
            check_element<T>(w, out[i], xform::transform_vector(m, in[i]),
                             xform::from_glm(glm::vec<3, T, glm::defaultp>(gm * glm::vec<4, T, glm::defaultp>(xform::to_glm(in[i]), T(0)))),
                             affine_ref(m, in[i], false), affine_scale(m, in[i], false), 3, 3, 1.5L);
    }
    print_worst<T>("transform_vectors", w);
}

TYPED_TEST(Batch, TransformVec4sEqualsScalarGlmAndLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(3);
    worst_t w;
    for (const std::size_t n : kSizes) {
        const xform::mat4<T> m = xt::random_mat4<T>(r);
        const auto in = random_vec4s<T>(r, n);
        std::vector<xform::vec4<T>> out(n);
        xform::transform_vec4s(m, in.data(), out.data(), n);
        const auto gm = xform::to_glm(m);
        for (std::size_t i = 0; i < n; ++i) {
            std::array<ld, 4> ref{}, scale{};
            for (int row = 0; row < 4; ++row)
                for (int k = 0; k < 4; ++k) {
                    const ld t = static_cast<ld>(m[k][row]) * static_cast<ld>(in[i][k]);
                    ref[static_cast<std::size_t>(row)] += t;
                    scale[static_cast<std::size_t>(row)] += std::fabs(t);
                }
            check_element<T>(w, out[i], m * in[i], xform::from_glm(gm * xform::to_glm(in[i])), ref, scale, 4, 4, 2);
        }
    }
    print_worst<T>("transform_vec4s", w);
}

TYPED_TEST(Batch, TransformPointsSoaEqualsScalarGlmAndLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(4);
    worst_t w;
    for (const std::size_t n : kSizes) {
        const xform::mat4<T> m = xt::random_affine<T>(r);
        const auto in = random_points<T>(r, n);
        std::vector<T> x(n), y(n), z(n), ox(n), oy(n), oz(n);
        for (std::size_t i = 0; i < n; ++i) x[i] = in[i].x, y[i] = in[i].y, z[i] = in[i].z;
        xform::transform_points_soa(m, x.data(), y.data(), z.data(), ox.data(), oy.data(), oz.data(), n);
        const auto gm = xform::to_glm(m);
        for (std::size_t i = 0; i < n; ++i)
            check_element<T>(w, xform::vec3<T>(ox[i], oy[i], oz[i]), xform::transform_point(m, in[i]),
                             xform::from_glm(glm::vec<3, T, glm::defaultp>(gm * glm::vec<4, T, glm::defaultp>(xform::to_glm(in[i]), T(1)))),
                             affine_ref(m, in[i], true), affine_scale(m, in[i], true), 4, 4, 3);
    }
    print_worst<T>("transform_points_soa", w);
}

TYPED_TEST(Batch, RotateVectorsEqualsScalarGlmAndLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(5);
    worst_t w;
    for (const std::size_t n : kSizes) {
        const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
        const auto in = random_points<T>(r, n);
        std::vector<xform::vec3<T>> out(n);
        xform::rotate_vectors(q, in.data(), out.data(), n);
        const xform::mat3<T> rm = xform::to_mat3(q);
        const auto gr = glm::mat3_cast(xform::to_glm(q));
        const xt::lmat3 lr = xt::to_lmat3(xt::to_ld(q));  // the rotation of the rounded q
        for (std::size_t i = 0; i < n; ++i) {
            const ld l1 = std::fabs(static_cast<ld>(in[i].x)) + std::fabs(static_cast<ld>(in[i].y)) + std::fabs(static_cast<ld>(in[i].z));
            const xt::lvec3 ref = lr * xt::to_ld(in[i]);
            // to_mat3's 4 eps per entry plus the product's 1.5, of sum abs(v_k); GLM's mat3_cast is
            // within 6 eps of to_mat3 per entry.
            check_element<T>(w, out[i], rm * in[i], xform::from_glm(gr * xform::to_glm(in[i])), std::array<ld, 3>{ref.x, ref.y, ref.z},
                             std::array<ld, 3>{l1, l1, l1}, 3, 9, 5.5L);
        }
    }
    print_worst<T>("rotate_vectors", w);
}

TYPED_TEST(Batch, ToMat3sEqualsScalarGlmAndLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(6);
    worst_t w;
    for (const std::size_t n : kSizes) {
        std::vector<xform::quat<T>> in;
        for (std::size_t i = 0; i < n; ++i) in.push_back(xt::from_ld<T>(r.unit_quat()));
        std::vector<xform::mat3<T>> out(n);
        xform::to_mat3s(in.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            const xt::lmat3 lr = xt::to_lmat3(xt::to_ld(in[i]));
            std::array<ld, 9> ref{}, scale{};
            for (int c = 0; c < 3; ++c)
                for (int k = 0; k < 3; ++k) ref[static_cast<std::size_t>(c * 3 + k)] = lr.at(k, c);
            scale.fill(1);
            check_element<T>(w, out[i], xform::to_mat3(in[i]), xform::from_glm(glm::mat3_cast(xform::to_glm(in[i]))), ref, scale, 4, 6, 4);
        }
    }
    print_worst<T>("to_mat3s", w);
}

TYPED_TEST(Batch, ToQuatsEqualsScalarGlmAndLongDoubleUpToSign) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7);
    worst_t w;
    for (const std::size_t n : kSizes) {
        std::vector<xt::lquat> lq;
        std::vector<xform::mat3<T>> in;
        for (std::size_t i = 0; i < n; ++i) {
            lq.push_back(r.unit_quat());
            in.push_back(xt::from_ld<T>(xt::to_lmat3(lq.back())));  // the exact rotation, rounded to T
        }
        std::vector<xform::quat<T>> out(n);
        xform::to_quats(in.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            // GLM makes its largest component positive and the reference has either sign: both
            // are compared with the sign of the batch result (xform's w >= 0).
            const auto align = [&](std::array<ld, 4> v) {
                const std::array<ld, 4> b = comps(out[i]);
                ld same = 0, flip = 0;
                for (std::size_t k = 0; k < 4; ++k) same += std::fabs(v[k] - b[k]), flip += std::fabs(v[k] + b[k]);
                if (flip < same)
                    for (ld& c : v) c = -c;
                return v;
            };
            const xform::quat<T> g = xform::from_glm(glm::quat_cast(xform::to_glm(in[i])));
            const std::array<ld, 4> ga = align(comps(g));
            const xform::quat<T> g_aligned = xform::quat<T>::from_xyzw(static_cast<T>(ga[0]), static_cast<T>(ga[1]),
                                                                      static_cast<T>(ga[2]), static_cast<T>(ga[3]));
            std::array<ld, 4> scale{};
            scale.fill(1);
            check_element<T>(w, out[i], xform::to_quat(in[i]), g_aligned, align({lq[i].x, lq[i].y, lq[i].z, lq[i].w}), scale, 4, 4, 3);
        }
    }
    print_worst<T>("to_quats", w);
}

/// a * b per entry in long double, and sum abs(a_rk b_kc) per entry (column-major order).
template <class T>
void product_ref(const xform::mat4<T>& a, const xform::mat4<T>& b, std::array<ld, 16>& ref, std::array<ld, 16>& scale) {
    ref.fill(0);
    scale.fill(0);
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row)
            for (int k = 0; k < 4; ++k) {
                const ld t = static_cast<ld>(a[k][row]) * static_cast<ld>(b[c][k]);
                ref[static_cast<std::size_t>(c * 4 + row)] += t;
                scale[static_cast<std::size_t>(c * 4 + row)] += std::fabs(t);
            }
}

TYPED_TEST(Batch, MultiplyPairsEqualsScalarGlmAndLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(8);
    worst_t w;
    for (const std::size_t n : kSizes) {
        const auto a = random_mat4s<T>(r, n), b = random_mat4s<T>(r, n);
        std::vector<xform::mat4<T>> out(n);
        xform::multiply(a.data(), b.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            std::array<ld, 16> ref{}, scale{};
            product_ref(a[i], b[i], ref, scale);
            check_element<T>(w, out[i], a[i] * b[i], xform::from_glm(xform::to_glm(a[i]) * xform::to_glm(b[i])), ref, scale, 4, 4, 2);
        }
    }
    print_worst<T>("multiply(a[i], b[i])", w);
}

TYPED_TEST(Batch, MultiplyFixedLeftEqualsScalarGlmAndLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(9);
    worst_t w;
    for (const std::size_t n : kSizes) {
        const xform::mat4<T> a = xt::random_mat4<T>(r);
        const auto b = random_mat4s<T>(r, n);
        std::vector<xform::mat4<T>> out(n);
        xform::multiply(a, b.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            std::array<ld, 16> ref{}, scale{};
            product_ref(a, b[i], ref, scale);
            check_element<T>(w, out[i], a * b[i], xform::from_glm(xform::to_glm(a) * xform::to_glm(b[i])), ref, scale, 4, 4, 2);
        }
    }
    print_worst<T>("multiply(a, b[i])", w);
}

// ---- in place, n == 0, NaN ----------------------------------------------------------------------

TYPED_TEST(Batch, InPlaceEqualsOutOfPlace) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(10);
    for (const std::size_t n : kSizes) {
        SCOPED_TRACE(n);
        const xform::mat4<T> m = xt::random_affine<T>(r), g = xt::random_mat4<T>(r);
        const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
        const auto pts = random_points<T>(r, n);
        const auto v4 = random_vec4s<T>(r, n);
        const auto ma = random_mat4s<T>(r, n), mb = random_mat4s<T>(r, n);
        // The bound is in eps of the largest magnitude involved (|t| <= 10 plus products <= 10 * 10 * 3).
        {
            std::vector<xform::vec3<T>> out(n), io = pts;
            xform::transform_points(m, pts.data(), out.data(), n);
            xform::transform_points(m, io.data(), io.data(), n);
            expect_same<T>(io, out, 400, 4);
        }
        {
            std::vector<xform::vec3<T>> out(n), io = pts;
            xform::transform_vectors(m, pts.data(), out.data(), n);
            xform::transform_vectors(m, io.data(), io.data(), n);
            expect_same<T>(io, out, 400, 4);
        }
        {
            std::vector<xform::vec4<T>> out(n), io = v4;
            xform::transform_vec4s(g, v4.data(), out.data(), n);
            xform::transform_vec4s(g, io.data(), io.data(), n);
            expect_same<T>(io, out, 100, 4);
        }
        {
            std::vector<T> x(n), y(n), z(n), ox(n), oy(n), oz(n);
            for (std::size_t i = 0; i < n; ++i) x[i] = pts[i].x, y[i] = pts[i].y, z[i] = pts[i].z;
            xform::transform_points_soa(m, x.data(), y.data(), z.data(), ox.data(), oy.data(), oz.data(), n);
            xform::transform_points_soa(m, x.data(), y.data(), z.data(), x.data(), y.data(), z.data(), n);
            expect_same<T>(x, ox, 400, 4);
            expect_same<T>(y, oy, 400, 4);
            expect_same<T>(z, oz, 400, 4);
        }
        {
            std::vector<xform::vec3<T>> out(n), io = pts;
            xform::rotate_vectors(q, pts.data(), out.data(), n);
            xform::rotate_vectors(q, io.data(), io.data(), n);
            expect_same<T>(io, out, 30, 4);
        }
        {
            std::vector<xform::mat4<T>> out(n), ia = ma, ib = mb;
            xform::multiply(ma.data(), mb.data(), out.data(), n);
            xform::multiply(ia.data(), mb.data(), ia.data(), n);  // out == a
            xform::multiply(ma.data(), ib.data(), ib.data(), n);  // out == b
            expect_same<T>(ia, out, 16, 4);
            expect_same<T>(ib, out, 16, 4);
            std::vector<xform::mat4<T>> out2(n), ib2 = mb;
            xform::multiply(g, mb.data(), out2.data(), n);
            xform::multiply(g, ib2.data(), ib2.data(), n);
            expect_same<T>(ib2, out2, 16, 4);
        }
    }
}

TYPED_TEST(Batch, ZeroCountWithNullPointersDoesNothing) {
    using T = TypeParam;
    const xform::mat4<T> m = xform::translation(xform::vec3<T>(1, 2, 3));
    const xform::quat<T> q;
    xform::transform_points<T>(m, nullptr, nullptr, 0);
    xform::transform_vectors<T>(m, nullptr, nullptr, 0);
    xform::transform_vec4s<T>(m, nullptr, nullptr, 0);
    xform::transform_points_soa<T>(m, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, 0);
    xform::rotate_vectors<T>(q, nullptr, nullptr, 0);
    xform::to_mat3s<T>(nullptr, nullptr, 0);
    xform::to_quats<T>(nullptr, nullptr, 0);
    xform::multiply<T>(static_cast<const xform::mat4<T>*>(nullptr), nullptr, nullptr, 0);
    xform::multiply<T>(m, nullptr, nullptr, 0);
    SUCCEED();  // the sanitizer build proves no pointer was read
}

/// True when every component of x is NaN.
template <class X>
bool all_nan(const X& x) {
    for (const ld c : comps(x))
        if (!std::isnan(c)) return false;
    return true;
}
/// Bitwise equality of two objects (the unaffected elements of a NaN run).
template <class X>
bool same_bits(const X& a, const X& b) {
    return std::memcmp(&a, &b, sizeof(X)) == 0;
}

TYPED_TEST(Batch, NaNInOneElementStaysInThatElement) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(11);
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const std::size_t n = 40;  // two SoA blocks and a tail
    const xform::mat4<T> m = xt::random_affine<T>(r), g = xt::random_mat4<T>(r);
    const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
    const auto pts = random_points<T>(r, n);
    const auto v4 = random_vec4s<T>(r, n);
    const auto ma = random_mat4s<T>(r, n), mb = random_mat4s<T>(r, n);
    std::vector<xform::quat<T>> qs;
    for (std::size_t i = 0; i < n; ++i) qs.push_back(xt::from_ld<T>(r.unit_quat()));
    std::vector<xform::mat3<T>> rs;
    for (const auto& qi : qs) rs.push_back(xform::to_mat3(qi));
    for (const std::size_t k : {std::size_t{0}, std::size_t{5}, std::size_t{17}, std::size_t{39}}) {
        SCOPED_TRACE(k);
        // Runs `run(input, output)` on the clean input and on one with element k poisoned, and
        // expects NaN in output k only, the other elements bitwise as in the clean run.
        const auto check = [&](auto in, auto poison, auto run) {
            using Out = typename decltype(run(in))::value_type;
            const std::vector<Out> clean = run(in);
            poison(in[k]);
            const std::vector<Out> dirty = run(in);
            for (std::size_t i = 0; i < n; ++i) {
                if (i == k)
                    EXPECT_TRUE(all_nan(dirty[i])) << "element " << i;
                else
                    EXPECT_TRUE(same_bits(dirty[i], clean[i])) << "element " << i;
            }
        };
        const auto nan_x = [&](auto& v) { v.x = nan; };
        check(pts, nan_x, [&](const std::vector<xform::vec3<T>>& in) {
            std::vector<xform::vec3<T>> out(n);
            xform::transform_points(m, in.data(), out.data(), n);
            return out;
        });
        check(pts, nan_x, [&](const std::vector<xform::vec3<T>>& in) {
            std::vector<xform::vec3<T>> out(n);
            xform::transform_vectors(m, in.data(), out.data(), n);
            return out;
        });
        check(v4, nan_x, [&](const std::vector<xform::vec4<T>>& in) {
            std::vector<xform::vec4<T>> out(n);
            xform::transform_vec4s(g, in.data(), out.data(), n);
            return out;
        });
        check(pts, nan_x, [&](const std::vector<xform::vec3<T>>& in) {
            std::vector<T> x(n), y(n), z(n);
            for (std::size_t i = 0; i < n; ++i) x[i] = in[i].x, y[i] = in[i].y, z[i] = in[i].z;
            xform::transform_points_soa(m, x.data(), y.data(), z.data(), x.data(), y.data(), z.data(), n);
            std::vector<xform::vec3<T>> out;
            for (std::size_t i = 0; i < n; ++i) out.emplace_back(x[i], y[i], z[i]);
            return out;
        });
        check(pts, nan_x, [&](const std::vector<xform::vec3<T>>& in) {
            std::vector<xform::vec3<T>> out(n);
            xform::rotate_vectors(q, in.data(), out.data(), n);
            return out;
        });
        check(qs, nan_x, [&](const std::vector<xform::quat<T>>& in) {
            std::vector<xform::mat3<T>> out(n);
            xform::to_mat3s(in.data(), out.data(), n);
            return out;
        });
        check(rs, [&](xform::mat3<T>& a) { a[1].y = nan; }, [&](const std::vector<xform::mat3<T>>& in) {
            std::vector<xform::quat<T>> out(n);
            xform::to_quats(in.data(), out.data(), n);
            return out;
        });
        const auto poison_b = [&](xform::mat4<T>& a) {
            for (int c = 0; c < 4; ++c) a[c].x = nan;  // row 0 of b: every product entry reads it
        };
        check(mb, poison_b, [&](const std::vector<xform::mat4<T>>& in) {
            std::vector<xform::mat4<T>> out(n);
            xform::multiply(ma.data(), in.data(), out.data(), n);
            return out;
        });
        check(mb, poison_b, [&](const std::vector<xform::mat4<T>>& in) {
            std::vector<xform::mat4<T>> out(n);
            xform::multiply(g, in.data(), out.data(), n);
            return out;
        });
    }
    // A NaN quaternion rotates every vector to NaN (to_mat3 of NaN is NaN).
    std::vector<xform::vec3<T>> out(n);
    xform::rotate_vectors(xform::quat<T>::from_xyzw(nan, 0, 0, 1), pts.data(), out.data(), n);
    for (const auto& v : out) EXPECT_TRUE(all_nan(v));
}

// ---- constexpr ----------------------------------------------------------------------------------

template <class T>
constexpr bool batch_kernels_are_constexpr() {
    const xform::mat4<T> m = xform::translation(xform::vec3<T>(1, 2, 3));
    xform::vec3<T> p[2] = {{1, 0, 0}, {0, 1, 0}};
    xform::transform_points(m, p, p, 2);
    xform::vec3<T> v[1] = {{1, 1, 1}};
    xform::transform_vectors(m, v, v, 1);
    xform::vec4<T> h[1] = {xform::vec4<T>(1, 1, 1, 1)};
    xform::transform_vec4s(m, h, h, 1);
    xform::mat4<T> b[1] = {m};
    xform::multiply(m, b, b, 1);
    xform::mat4<T> c[1] = {m};
    xform::multiply(c, b, c, 1);
    return p[0] == xform::vec3<T>(2, 2, 3) && p[1] == xform::vec3<T>(1, 3, 3) && v[0] == xform::vec3<T>(1, 1, 1) &&
           h[0] == xform::vec4<T>(2, 3, 4, 1) && b[0] == xform::translation(xform::vec3<T>(2, 4, 6)) &&
           c[0] == xform::translation(xform::vec3<T>(3, 6, 9));
}
static_assert(batch_kernels_are_constexpr<float>());
static_assert(batch_kernels_are_constexpr<double>());

// ---- to_mat3s and to_quats in blocks -------------------------------------------------------------

/// to_mat3s recomputes by to_mat3 exactly the elements whose squared norm under- or overflows,
/// wherever they sit in the 64-element blocks (first, last, between two blocks, the tail); the
/// others come from the vectorized block and equal to_mat3 up to FMA contraction.
TYPED_TEST(Batch, ToMat3sRareElementsInAnyBlockPositionEqualToMat3) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(21);
    constexpr T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    const T tiny = std::numeric_limits<T>::min(), huge = std::numeric_limits<T>::max() / 4;
    // |q|^2 just below the smallest squared norm used directly (min / eps) and just above the
    // largest (max eps), for this T: sqrt(min / eps) / 2 and 2 sqrt(max eps).
    const T below = std::sqrt(std::numeric_limits<T>::min() / std::numeric_limits<T>::epsilon()) / 2;
    const T above = 2 * std::sqrt(std::numeric_limits<T>::max() * std::numeric_limits<T>::epsilon());
    const std::vector<xform::quat<T>> rare = {
        xform::quat<T>::from_xyzw(0, 0, 0, 0),           xform::quat<T>::from_xyzw(tiny, -tiny, 0, tiny * 3),
        xform::quat<T>::from_xyzw(huge, huge, 0, -huge), xform::quat<T>::from_xyzw(0, inf, 0, 1),
        xform::quat<T>::from_xyzw(0, 0, nan, 1),         xform::quat<T>::from_xyzw(below, 0, 0, below),
        xform::quat<T>::from_xyzw(0, above, 0, -above)};
    const std::size_t n = 200;  // three full blocks and a tail of 8
    for (const std::size_t at : {std::size_t{0}, std::size_t{63}, std::size_t{64}, std::size_t{130}, std::size_t{199}}) {
        for (const auto& bad : rare) {
            std::vector<xform::quat<T>> in;
            for (std::size_t i = 0; i < n; ++i) in.push_back(xt::from_ld<T>(r.unit_quat()));
            in[at] = bad;
            in[(at + 1) % n] = rare[0];  // a second rare element in the same or the next block
            in[(at + 2) % n] = in[(at + 2) % n] * T(1.75);  // non-unit on the block path
            std::vector<xform::mat3<T>> out(n);
            xform::to_mat3s(in.data(), out.data(), n);
            for (std::size_t i = 0; i < n; ++i) {
                const xform::mat3<T> e = xform::to_mat3(in[i]);
                if (i == at || i == (at + 1) % n) {
                    // The rescaled path, called from both sides the same way: the same bits.
                    EXPECT_TRUE(same_bits(out[i], e) || (all_nan(out[i]) && all_nan(e))) << "rare element " << i;
                } else {
                    XT_EXPECT_EQ_UP_TO_FMA(T, out[i], e, 1, 3) << "element " << i;
                }
            }
        }
    }
}

/// to_quats' branch-free block computes to_quat's operations (no multiply-add in them, so
/// nothing to contract): bitwise equal to to_quat on every pivot, on non-rotations (zero,
/// negative diagonals, scaled) and on NaN, in every block position.
TYPED_TEST(Batch, ToQuatsBitwiseEqualToQuatOnEveryPivotAndEdge) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(22);
    constexpr T nan = std::numeric_limits<T>::quiet_NaN();
    std::vector<xform::mat3<T>> in;
    for (int i = 0; i < 300; ++i) in.push_back(xform::to_mat3(xt::from_ld<T>(r.unit_quat())));
    // Each pivot exactly (pi about each axis, the identity) and ties between diagonal entries.
    in.push_back(xform::mat3<T>::identity());
    in.push_back(xform::mat3<T>(xform::vec3<T>(1, 0, 0), xform::vec3<T>(0, -1, 0), xform::vec3<T>(0, 0, -1)));
    in.push_back(xform::mat3<T>(xform::vec3<T>(-1, 0, 0), xform::vec3<T>(0, 1, 0), xform::vec3<T>(0, 0, -1)));
    in.push_back(xform::mat3<T>(xform::vec3<T>(-1, 0, 0), xform::vec3<T>(0, -1, 0), xform::vec3<T>(0, 0, 1)));
    in.push_back(xform::mat3<T>(xform::vec3<T>(0, 1, 0), xform::vec3<T>(1, 0, 0), xform::vec3<T>(0, 0, -1)));
    in.push_back(xform::mat3<T>(xform::vec3<T>(T(0)), xform::vec3<T>(T(0)), xform::vec3<T>(T(0))));
    in.push_back(xform::mat3<T>(xform::vec3<T>(T(-1)), xform::vec3<T>(T(-1)), xform::vec3<T>(T(-1))));
    in.push_back(xform::mat3<T>(xform::vec3<T>(T(3)), xform::vec3<T>(T(3)), xform::vec3<T>(T(3))));
    xform::mat3<T> poisoned = in[7];
    poisoned[1].y = nan;
    in.push_back(poisoned);
    poisoned = in[8];
    poisoned[2].x = nan;
    in.push_back(poisoned);
    for (std::size_t shift = 0; shift < 3; ++shift) {  // the edges at other block positions
        std::rotate(in.begin(), in.begin() + 97, in.end());
        std::vector<xform::quat<T>> out(in.size());
        xform::to_quats(in.data(), out.data(), in.size());
        for (std::size_t i = 0; i < in.size(); ++i) {
            const xform::quat<T> e = xform::to_quat(in[i]);
            EXPECT_TRUE(same_bits(out[i], e) || (all_nan(out[i]) && all_nan(e)))
                << "element " << i << ": " << out[i] << " vs to_quat " << e;
        }
    }
}

// ---- batch_store::streaming ---------------------------------------------------------------------

/// The streaming overloads compute each block with the ordinary kernel and only store it
/// differently: equal to the default overloads (bitwise without FMA; with it, within the
/// contraction bound, as the kernel is compiled at another call site),
/// for every count around the 256-element block and every alignment of the output (offsets of
/// 0 to 3 elements, so the 16-byte aligned middle starts anywhere), in place too, and with the
/// elements before and after the output range untouched.
TYPED_TEST(Batch, StreamingStoresEqualNormalStores) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(23);
    const xform::mat4<T> m = xt::random_affine<T>(r), g = xt::random_mat4<T>(r);
    const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
    constexpr auto S = xform::batch_store::streaming;
    for (const std::size_t n : {0u, 1u, 2u, 3u, 5u, 255u, 256u, 257u, 1000u}) {
        for (std::size_t off = 0; off < 4; ++off) {
            SCOPED_TRACE(testing::Message() << "n " << n << ", offset " << off);
            const auto pts = random_points<T>(r, n + 8);
            const auto v4 = random_vec4s<T>(r, n + 8);
            const auto run3 = [&](auto normal, auto streaming) {
                std::vector<xform::vec3<T>> a(n + 8, xform::vec3<T>(7)), b = a, io = pts;
                normal(pts.data() + off, a.data() + off);
                streaming(pts.data() + off, b.data() + off);
                streaming(io.data() + off, io.data() + off);  // in place
                for (std::size_t i = 0; i < n + 8; ++i) {
                    if (i < off || i >= off + n) {
                        EXPECT_TRUE(same_bits(b[i], xform::vec3<T>(7))) << "outside the output, element " << i;
                        EXPECT_TRUE(same_bits(io[i], pts[i])) << "outside the output (in place), element " << i;
                    } else {
                        XT_EXPECT_EQ_UP_TO_FMA(T, b[i], a[i], 30, 4) << "element " << i;
                        XT_EXPECT_EQ_UP_TO_FMA(T, io[i], a[i], 30, 4) << "in place, element " << i;
                    }
                }
            };
            run3([&](const xform::vec3<T>* in, xform::vec3<T>* out) { xform::transform_points(m, in, out, n); },
                 [&](const xform::vec3<T>* in, xform::vec3<T>* out) { xform::transform_points(m, in, out, n, S); });
            run3([&](const xform::vec3<T>* in, xform::vec3<T>* out) { xform::transform_vectors(m, in, out, n); },
                 [&](const xform::vec3<T>* in, xform::vec3<T>* out) { xform::transform_vectors(m, in, out, n, S); });
            run3([&](const xform::vec3<T>* in, xform::vec3<T>* out) { xform::rotate_vectors(q, in, out, n); },
                 [&](const xform::vec3<T>* in, xform::vec3<T>* out) { xform::rotate_vectors(q, in, out, n, S); });
            std::vector<xform::vec4<T>> a(n + 8, xform::vec4<T>(7)), b = a, io = v4;
            xform::transform_vec4s(g, v4.data() + off, a.data() + off, n);
            xform::transform_vec4s(g, v4.data() + off, b.data() + off, n, S);
            xform::transform_vec4s(g, io.data() + off, io.data() + off, n, S);
            for (std::size_t i = 0; i < n + 8; ++i) {
                if (i < off || i >= off + n) {
                    EXPECT_TRUE(same_bits(b[i], xform::vec4<T>(7))) << "vec4s: outside the output, element " << i;
                    EXPECT_TRUE(same_bits(io[i], v4[i])) << "vec4s: outside the output (in place), element " << i;
                } else {
                    XT_EXPECT_EQ_UP_TO_FMA(T, b[i], a[i], 30, 4) << "vec4s: element " << i;
                    XT_EXPECT_EQ_UP_TO_FMA(T, io[i], a[i], 30, 4) << "vec4s: in place, element " << i;
                }
            }
            // The normal-store overload taking batch_store::normal is the default one.
            std::vector<xform::vec3<T>> c(n + 8);
            xform::transform_points(m, pts.data() + off, c.data() + off, n, xform::batch_store::normal);
            std::vector<xform::vec3<T>> d(n + 8);
            xform::transform_points(m, pts.data() + off, d.data() + off, n);
            for (std::size_t i = 0; i < n + 8; ++i) XT_EXPECT_EQ_UP_TO_FMA(T, c[i], d[i], 30, 4) << "normal, element " << i;
        }
    }
    xform::transform_points<T>(m, nullptr, nullptr, 0, S);  // n == 0: nothing read or written
    xform::rotate_vectors<T>(q, nullptr, nullptr, 0, S);
}

// ---- std::span overloads (C++20) ----------------------------------------------------------------
#if defined(__cpp_lib_span)

/// The batch_store span overloads refuse a short output (nothing written) and otherwise equal the
/// pointer forms with the same batch_store (the same instantiation: bitwise).
TYPED_TEST(Batch, StreamingSpanOverloadsEqualThePointerFormsAndRefuseShortOutputs) {
    using T = TypeParam;
    using V3 = xform::vec3<T>;
    using V4 = xform::vec4<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(24);
    const std::size_t n = 300;
    const xform::mat4<T> m = xt::random_affine<T>(r);
    const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
    const std::vector<V3> pts = random_points<T>(r, n);
    const std::vector<V4> v4 = random_vec4s<T>(r, n);
    constexpr auto S = xform::batch_store::streaming;
    std::vector<V3> short_out(n - 1, V3(T(7))), out(n), ref(n);
    EXPECT_FALSE(xform::transform_points(m, pts, std::span<V3>(short_out), S));
    EXPECT_FALSE(xform::transform_vectors(m, pts, std::span<V3>(short_out), S));
    EXPECT_FALSE(xform::rotate_vectors(q, pts, std::span<V3>(short_out), S));
    for (const V3& v : short_out) EXPECT_EQ(v, V3(T(7)));
    EXPECT_TRUE(xform::transform_points(m, pts, std::span<V3>(out), S));
    xform::transform_points(m, pts.data(), ref.data(), n, S);
    EXPECT_TRUE(out == ref);
    EXPECT_TRUE(xform::transform_vectors(m, pts, std::span<V3>(out), S));
    xform::transform_vectors(m, pts.data(), ref.data(), n, S);
    EXPECT_TRUE(out == ref);
    EXPECT_TRUE(xform::rotate_vectors(q, pts, std::span<V3>(out), S));
    xform::rotate_vectors(q, pts.data(), ref.data(), n, S);
    EXPECT_TRUE(out == ref);
    std::vector<V4> short4(n - 1, V4(T(7))), out4(n), ref4(n);
    EXPECT_FALSE(xform::transform_vec4s(m, v4, std::span<V4>(short4), S));
    for (const V4& v : short4) EXPECT_EQ(v, V4(T(7)));
    EXPECT_TRUE(xform::transform_vec4s(m, v4, std::span<V4>(out4), S));
    xform::transform_vec4s(m, v4.data(), ref4.data(), n, S);
    EXPECT_TRUE(out4 == ref4);
}

TYPED_TEST(Batch, SpanOverloadsEqualThePointerFormsAndRefuseShortOutputs) {
    using T = TypeParam;
    using V3 = xform::vec3<T>;
    using V4 = xform::vec4<T>;
    using M3 = xform::mat3<T>;
    using M4 = xform::mat4<T>;
    using Q = xform::quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(12);
    const std::size_t n = 9;
    const M4 m = xt::random_affine<T>(r);
    const Q q = xt::from_ld<T>(r.unit_quat());
    const std::vector<V3> pts = random_points<T>(r, n);
    const std::vector<V4> v4 = random_vec4s<T>(r, n);
    const std::vector<M4> ma = random_mat4s<T>(r, n), mb = random_mat4s<T>(r, n);
    std::vector<Q> qs;
    for (std::size_t i = 0; i < n; ++i) qs.push_back(xt::from_ld<T>(r.unit_quat()));
    std::vector<M3> rs;
    for (const Q& qi : qs) rs.push_back(xform::to_mat3(qi));
    const T sentinel = T(12345);

    // Output spans one element too short are refused and left as they were; a right-sized one
    // gives the pointer form's result (the same instantiation: bitwise).
    {
        std::vector<V3> short_out(n - 1, V3(sentinel)), out(n), ref(n);
        EXPECT_FALSE(xform::transform_points(m, pts, std::span<V3>(short_out)));
        for (const V3& v : short_out) EXPECT_EQ(v, V3(sentinel));
        EXPECT_TRUE(xform::transform_points(m, pts, std::span<V3>(out)));
        xform::transform_points(m, pts.data(), ref.data(), n);
        EXPECT_TRUE(out == ref);
        EXPECT_FALSE(xform::transform_vectors(m, pts, std::span<V3>(short_out)));
        for (const V3& v : short_out) EXPECT_EQ(v, V3(sentinel));
        EXPECT_TRUE(xform::transform_vectors(m, std::span<const V3>(pts), out));
        xform::transform_vectors(m, pts.data(), ref.data(), n);
        EXPECT_TRUE(out == ref);
        EXPECT_FALSE(xform::rotate_vectors(q, pts, std::span<V3>(short_out)));
        for (const V3& v : short_out) EXPECT_EQ(v, V3(sentinel));
        EXPECT_TRUE(xform::rotate_vectors(q, pts, std::span<V3>(out)));
        xform::rotate_vectors(q, pts.data(), ref.data(), n);
        EXPECT_TRUE(out == ref);
        std::vector<V3> longer(n + 2, V3(sentinel));  // a longer output keeps its tail
        EXPECT_TRUE(xform::transform_points(m, pts, std::span<V3>(longer)));
        EXPECT_EQ(longer[n], V3(sentinel));
        EXPECT_EQ(longer[n + 1], V3(sentinel));
    }
    {
        std::vector<V4> short_out(n - 1, V4(sentinel)), out(n), ref(n);
        EXPECT_FALSE(xform::transform_vec4s(m, v4, std::span<V4>(short_out)));
        for (const V4& v : short_out) EXPECT_EQ(v, V4(sentinel));
        EXPECT_TRUE(xform::transform_vec4s(m, v4, std::span<V4>(out)));
        xform::transform_vec4s(m, v4.data(), ref.data(), n);
        EXPECT_TRUE(out == ref);
    }
    {
        std::vector<T> x(n), y(n), z(n), ox(n), oy(n), oz(n), rx(n), ry(n), rz(n), shrt(n - 1, sentinel);
        for (std::size_t i = 0; i < n; ++i) x[i] = pts[i].x, y[i] = pts[i].y, z[i] = pts[i].z;
        EXPECT_FALSE(xform::transform_points_soa(m, x, y, z, std::span<T>(ox), std::span<T>(oy), std::span<T>(shrt)));
        EXPECT_FALSE(xform::transform_points_soa(m, x, y, std::span<const T>(z).first(n - 1), std::span<T>(ox), std::span<T>(oy),
                                                 std::span<T>(oz)));
        for (const T& v : shrt) EXPECT_EQ(v, sentinel);
        for (const T& v : ox) EXPECT_EQ(v, T(0));
        EXPECT_TRUE(xform::transform_points_soa(m, x, y, z, std::span<T>(ox), std::span<T>(oy), std::span<T>(oz)));
        xform::transform_points_soa(m, x.data(), y.data(), z.data(), rx.data(), ry.data(), rz.data(), n);
        EXPECT_TRUE(ox == rx && oy == ry && oz == rz);
    }
    {
        std::vector<M3> short_out(n - 1, M3::zero()), out(n), ref(n);
        EXPECT_FALSE(xform::to_mat3s(qs, std::span<M3>(short_out)));
        for (const M3& v : short_out) EXPECT_EQ(v, M3::zero());
        EXPECT_TRUE(xform::to_mat3s(qs, std::span<M3>(out)));
        xform::to_mat3s(qs.data(), ref.data(), n);
        EXPECT_TRUE(out == ref);
    }
    {
        std::vector<Q> short_out(n - 1, Q::from_xyzw(sentinel, 0, 0, 0)), out(n), ref(n);
        EXPECT_FALSE(xform::to_quats(rs, std::span<Q>(short_out)));
        for (const Q& v : short_out) EXPECT_EQ(v.x, sentinel);
        EXPECT_TRUE(xform::to_quats(rs, std::span<Q>(out)));
        xform::to_quats(rs.data(), ref.data(), n);
        for (std::size_t i = 0; i < n; ++i) EXPECT_TRUE(same_bits(out[i], ref[i]));
    }
    {
        std::vector<M4> short_out(n - 1, M4::zero()), out(n), ref(n);
        EXPECT_FALSE(xform::multiply(ma, mb, std::span<M4>(short_out)));
        EXPECT_FALSE(xform::multiply(ma, std::span<const M4>(mb).first(n - 1), std::span<M4>(out)));
        EXPECT_FALSE(xform::multiply(m, mb, std::span<M4>(short_out)));
        for (const M4& v : short_out) EXPECT_EQ(v, M4::zero());
        for (const M4& v : out) EXPECT_EQ(v, M4::identity());
        EXPECT_TRUE(xform::multiply(ma, mb, std::span<M4>(out)));
        xform::multiply(ma.data(), mb.data(), ref.data(), n);
        EXPECT_TRUE(out == ref);
        EXPECT_TRUE(xform::multiply(m, mb, std::span<M4>(out)));
        xform::multiply(m, mb.data(), ref.data(), n);
        EXPECT_TRUE(out == ref);
    }
}

#endif // __cpp_lib_span

} // namespace
