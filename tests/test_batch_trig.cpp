// The trigonometric batch kernels (include/xform/batch.hpp: euler_to_mat3s, euler_to_quats,
// quats_from_rotation_vectors, mat3s_from_rotation_vectors, rotation_vectors) and their
// vectorized float sine and cosine (include/xform/detail/sincos.hpp) and arc tangent
// (include/xform/detail/atan2.hpp). What is proved:
//  - sincos: at most 2 ulp (measured, printed) against long double references of the float
//    input (tests/support/sincos_accuracy.hpp), on every 29th float of [-pi, pi] at -O2 (every
//    float in tests/sweep_sincos.cpp; every 997th under the sanitizers), on a strided sweep of
//    [-8192, 8192] (the fast path's whole range); sin(-x) == -sin(x) and cos(-x) == cos(x)
//    bitwise; the edges: +-0 (sign kept), denormals, the neighbours of odd multiples of pi/4,
//    the top of the range, beyond it (std::sin / std::cos: equal bitwise), infinity and NaN (NaN
//    out), and a large element in a block leaving the other elements' results unchanged;
//  - each batch output element within a stated bound (eps of T, absolute: every component is
//    at most 1 in magnitude) of the scalar function (euler_to_mat3, euler_to_quat,
//    quat_from_rotation_vector, mat3_from_rotation_vector) and of a long double reference, for
//    all 24 orders, seeded random angles in (-pi, pi) and (-20, 20), edge angles (0, -0, +-pi,
//    +-pi/2, 1e-20, denormal, 8192, 1e5) in every combination, n in {0, 1, 2, 3, 7, 31, 255,
//    256, 257, 1000} at unaligned addresses; the worst cases are printed ([measured]);
//  - non-finite input: NaN exactly where the scalar function gives NaN, nowhere else, and no
//    effect on the other elements;
//  - the arc tangent: at most 2 ulp against atan2l on a strided sweep of every ratio in [0, 1]
//    in both octants (every ratio in tests/sweep_atan2.cpp), the reduction's switch at 1/2, and
//    random pairs over 2^-60 .. 2^60; rotation_vectors of quaternions and matrices (angles near
//    0, generic, near pi, some non-unit q) within a bound derived from its roundings of the long
//    double log and of rotation_vector, in eps of the angle; every edge (w == 0, zero, tiny, huge,
//    NaN, infinite) in any block position is rotation_vector's result bitwise;
//  - double: the scalar functions (bitwise); C++20: the span overloads.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include <xform/batch.hpp>

#include "euler_accuracy.hpp"
#include "sincos_accuracy.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xform::euler_angles;
using xform::euler_order;
using xform::mat3;
using xform::quat;
using xform::vec3;

// The bounds asserted (eps of float, absolute); the worst measured values are printed and quoted
// in docs/batch.md.
constexpr ld kSincosUlp = 2;
constexpr ld kMat3VsScalar = 3, kMat3VsRef = 3;
constexpr ld kQuatVsScalar = 3, kQuatVsRef = 3, kQuatNorm = 3;
constexpr ld kExpQuatVsScalar = 2, kExpQuatVsRef = 2;
constexpr ld kExpMat3VsScalar = 3, kExpMat3VsRef = 3;

constexpr std::size_t kSizes[] = {0, 1, 2, 3, 7, 31, 255, 256, 257, 1000};

#if defined(XT_SANITIZED)
constexpr std::uint32_t kPiStride = 997, kWideStride = 99991, kAtanStride = 99991;
constexpr int kAtanRandom = 20000;
#else
constexpr std::uint32_t kPiStride = 29, kWideStride = 1009, kAtanStride = 1009;
constexpr int kAtanRandom = 1000000;
#endif

std::uint32_t bits(float x) {
    std::uint32_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

void sincos1(float x, float& s, float& c) { xform::detail::sincos_n(&x, &s, &c, 1); }

// ---- sincos ---------------------------------------------------------------------------------

TEST(BatchSincos, PiRangeWithin2Ulp) {
    const xt::trig::sweep_result r = xt::trig::sweep(0, xt::trig::kPiBits, kPiStride);
    std::printf("[measured] sincos on every %u-th float of [-pi, pi] (%llu floats): sin %.3Lf ulp at %.9g, cos %.3Lf ulp at %.9g\n",
                kPiStride, static_cast<unsigned long long>(r.count), r.sin_ulp, static_cast<double>(r.sin_at), r.cos_ulp,
                static_cast<double>(r.cos_at));
    EXPECT_LE(r.sin_ulp, kSincosUlp) << "at " << r.sin_at;
    EXPECT_LE(r.cos_ulp, kSincosUlp) << "at " << r.cos_at;
    EXPECT_EQ(r.asymmetric, 0u);
}

TEST(BatchSincos, FastRangeWithin2Ulp) {
    const xt::trig::sweep_result r = xt::trig::sweep(0, xt::trig::kLimitBits, kWideStride);
    std::printf("[measured] sincos on every %u-th float of [-8192, 8192] (%llu floats): sin %.3Lf ulp at %.9g, cos %.3Lf ulp at %.9g\n",
                kWideStride, static_cast<unsigned long long>(r.count), r.sin_ulp, static_cast<double>(r.sin_at), r.cos_ulp,
                static_cast<double>(r.cos_at));
    EXPECT_LE(r.sin_ulp, kSincosUlp) << "at " << r.sin_at;
    EXPECT_LE(r.cos_ulp, kSincosUlp) << "at " << r.cos_at;
    EXPECT_EQ(r.asymmetric, 0u);
}

TEST(BatchSincos, TaylorReferenceMatchesLibm) {
    // the reference below 2^-12 is the same function as sinl / cosl
    for (std::uint32_t b = 0x30000000u; b < 0x39800000u; b += 77777u) {
        const float x = xt::trig::from_bits(b);
        ld s, c;
        xt::trig::reference(x, s, c);
        EXPECT_LE(std::fabs(s - std::sin(static_cast<ld>(x))), 0x1p-60L * std::fabs(s));
        EXPECT_LE(std::fabs(c - std::cos(static_cast<ld>(x))), 0x1p-60L);
    }
}

TEST(BatchSincos, Zeros) {
    float s, c;
    sincos1(0.0f, s, c);
    EXPECT_EQ(bits(s), bits(0.0f));
    EXPECT_EQ(c, 1.0f);
    sincos1(-0.0f, s, c);
    EXPECT_EQ(bits(s), bits(-0.0f)) << "sin(-0) keeps the sign";
    EXPECT_EQ(c, 1.0f);
}

TEST(BatchSincos, Denormals) {
    for (const float x : {std::numeric_limits<float>::denorm_min(), 1e-40f, 1e-39f, std::numeric_limits<float>::min(), 1e-30f,
                          1e-20f}) {
        for (const float y : {x, -x}) {
            float s, c;
            sincos1(y, s, c);
            EXPECT_EQ(s, y) << y;
            EXPECT_EQ(c, 1.0f) << y;
        }
    }
}

TEST(BatchSincos, EdgeValuesWithin2Ulp) {
    std::vector<float> xs;
    for (int k = -8; k <= 8; ++k) {  // odd multiples of pi/4 (quadrant boundaries) and multiples of pi/2
        const float m = static_cast<float>(static_cast<ld>(k) * xt::rng::pi() / 4);
        float a = m, b = m;
        for (int i = 0; i < 4; ++i) {
            xs.push_back(a);
            xs.push_back(b);
            a = std::nextafter(a, 1e9f);
            b = std::nextafter(b, -1e9f);
        }
    }
    float top = xform::detail::sincos_fast_limit;
    for (int i = 0; i < 8; ++i, top = std::nextafter(top, 0.0f)) {
        xs.push_back(top);
        xs.push_back(-top);
    }
    for (const float v : {8191.99951f, 8000.0f, 5000.0f, 4096.0f, 1e3f, 100.0f, 804.247742f}) xs.push_back(v);
    ld ws = 0, wc = 0;
    for (const float x : xs) {
        float s, c;
        sincos1(x, s, c);
        ld rs, rc;
        xt::trig::reference(x, rs, rc);
        const ld es = xt::trig::ulp_error(s, rs), ec = xt::trig::ulp_error(c, rc);
        EXPECT_LE(es, kSincosUlp) << "sin " << x;
        EXPECT_LE(ec, kSincosUlp) << "cos " << x;
        ws = std::max(ws, es);
        wc = std::max(wc, ec);
    }
    std::printf("[measured] sincos at the edges (pi/4 multiples, top of the range): sin %.3Lf ulp, cos %.3Lf ulp\n", ws, wc);
}

TEST(BatchSincos, BeyondTheRangeIsStd) {
    const float inf = std::numeric_limits<float>::infinity();
    for (const float x : {std::nextafter(8192.0f, 1e9f), 8193.0f, 1e5f, -3e6f, 1e30f, -std::numeric_limits<float>::max()}) {
        float s, c;
        sincos1(x, s, c);
        EXPECT_EQ(bits(s), bits(std::sin(x))) << x;
        EXPECT_EQ(bits(c), bits(std::cos(x))) << x;
    }
    for (const float x : {inf, -inf, std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN()}) {
        float s, c;
        sincos1(x, s, c);
        EXPECT_TRUE(std::isnan(s)) << x;
        EXPECT_TRUE(std::isnan(c)) << x;
    }
}

TEST(BatchSincos, ARareElementLeavesTheOthersUnchanged) {
    xt::rng r(11);
    std::vector<float> x(300), s0(300), c0(300), s1(300), c1(300);
    for (float& v : x) v = static_cast<float>(r.uniform(-10, 10));
    xform::detail::sincos_n(x.data(), s0.data(), c0.data(), x.size());
    for (const float odd : {1e6f, std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()}) {
        std::vector<float> y = x;
        y[17] = odd;
        xform::detail::sincos_n(y.data(), s1.data(), c1.data(), y.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (i == 17) continue;
            // the rare path runs the same kernel one element at a time: equal, or (where the
            // compiler may fuse differently in the vector and scalar loops) within 1 ulp
            if (xt::kMayFuse) {
                EXPECT_LE(std::fabs(s1[i] - s0[i]), std::numeric_limits<float>::epsilon()) << i;
                EXPECT_LE(std::fabs(c1[i] - c0[i]), std::numeric_limits<float>::epsilon()) << i;
            } else {
                EXPECT_EQ(bits(s1[i]), bits(s0[i])) << i;
                EXPECT_EQ(bits(c1[i]), bits(c0[i])) << i;
            }
        }
    }
}

// ---- long double references -------------------------------------------------------------------

xt::lquat axis_half_lquat(int axis, ld angle) {
    xt::lquat q{0, 0, 0, std::cos(angle / 2)};
    const ld s = std::sin(angle / 2);
    (axis == 0 ? q.x : (axis == 1 ? q.y : q.z)) = s;
    return q;
}
/// The quaternion of an order's angles, the same sign as euler_to_quat (no canonicalization).
xt::lquat euler_lquat(euler_order o, const euler_angles<float>& e) {
    const xt::euler::order_spec& s = xt::euler::spec_of(o);
    const ld a = static_cast<ld>(e.first), b = static_cast<ld>(e.second), c = static_cast<ld>(e.third);
    if (s.intrinsic) return axis_half_lquat(s.u, a) * axis_half_lquat(s.v, b) * axis_half_lquat(s.w, c);
    return axis_half_lquat(s.w, c) * axis_half_lquat(s.v, b) * axis_half_lquat(s.u, a);
}
xt::lquat exp_lquat(const vec3<float>& r) {
    const xt::lvec3 v{static_cast<ld>(r.x), static_cast<ld>(r.y), static_cast<ld>(r.z)};
    const ld t = xt::length(v);
    if (t == 0) return {v.x / 2, v.y / 2, v.z / 2, 1};
    const ld k = std::sin(t / 2) / t;
    return {v.x * k, v.y * k, v.z * k, std::cos(t / 2)};
}
xt::lmat3 lmat3_of(const xt::lquat& q) {
    xt::lmat3 m;
    const ld x = q.x, y = q.y, z = q.z, w = q.w;
    m.c[0] = {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
    m.c[1] = {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)};
    m.c[2] = {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
    return m;
}

std::array<ld, 9> comps(const mat3<float>& m) {
    std::array<ld, 9> a{};
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) a[static_cast<std::size_t>(3 * c + r)] = static_cast<ld>(m[c][r]);
    return a;
}
std::array<ld, 9> comps(const xt::lmat3& m) {
    std::array<ld, 9> a{};
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) a[static_cast<std::size_t>(3 * c + r)] = m.c[c][r];
    return a;
}
std::array<ld, 4> comps(const quat<float>& q) {
    return {static_cast<ld>(q.x), static_cast<ld>(q.y), static_cast<ld>(q.z), static_cast<ld>(q.w)};
}
std::array<ld, 4> comps(const xt::lquat& q) { return {q.x, q.y, q.z, q.w}; }

/// max |a - b| in eps of float (absolute); NaN where either is.
template <std::size_t N>
ld err_eps(const std::array<ld, N>& a, const std::array<ld, N>& b) {
    ld w = 0;
    for (std::size_t i = 0; i < N; ++i) w = xt::max_nan(w, std::fabs(a[i] - b[i]) / xt::eps<float>());
    return w;
}
template <std::size_t N>
bool same_nans(const std::array<ld, N>& a, const std::array<ld, N>& b) {
    for (std::size_t i = 0; i < N; ++i)
        if (std::isnan(a[i]) != std::isnan(b[i])) return false;
    return true;
}
template <std::size_t N>
bool any_nan(const std::array<ld, N>& a) {
    for (const ld v : a)
        if (std::isnan(v)) return true;
    return false;
}

struct worst {
    ld scalar = 0, ref = 0, norm = 0;
};

// ---- inputs -----------------------------------------------------------------------------------

std::vector<euler_angles<float>> random_angles(std::uint64_t stream, std::size_t n, ld range) {
    xt::rng r(stream);
    std::vector<euler_angles<float>> v(n);
    for (auto& e : v)
        e = {static_cast<float>(r.uniform(-range, range)), static_cast<float>(r.uniform(-range, range)),
             static_cast<float>(r.uniform(-range, range))};
    return v;
}

const std::vector<float>& edge_angles() {
    static const std::vector<float> v = [] {
        const float pi = static_cast<float>(xt::rng::pi());
        return std::vector<float>{0.0f, -0.0f, pi, -pi, pi / 2, -pi / 2, 1e-20f, -1e-20f, 1e-41f, 8192.0f, -1e5f, 3.0f};
    }();
    return v;
}
std::vector<euler_angles<float>> edge_triples() {
    std::vector<euler_angles<float>> v;
    for (const float a : edge_angles())
        for (const float b : edge_angles())
            for (const float c : edge_angles()) v.push_back({a, b, c});
    return v;
}

/// Runs a batch function on `in` copied to an address one element past the start of a buffer
/// (not 32-byte aligned), the output likewise, for the first n elements.
template <class In, class Out, class F>
std::vector<Out> run_unaligned(const std::vector<In>& in, std::size_t n, F f) {
    std::vector<In> ib(n + 1);
    std::vector<Out> ob(n + 2);
    std::copy(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(n), ib.begin() + 1);
    f(n == 0 ? nullptr : ib.data() + 1, n == 0 ? nullptr : ob.data() + 1, n);
    return std::vector<Out>(ob.begin() + 1, ob.begin() + 1 + static_cast<std::ptrdiff_t>(n));
}

// ---- Euler -----------------------------------------------------------------------------------

void check_euler_mat3(euler_order o, const std::vector<euler_angles<float>>& in, const std::vector<mat3<float>>& out,
                      worst& w, bool with_ref) {
    for (std::size_t i = 0; i < out.size(); ++i) {
        const auto b = comps(out[i]);
        const auto s = comps(xform::euler_to_mat3(o, in[i]));
        if (any_nan(s) || any_nan(b)) {
            EXPECT_TRUE(same_nans(b, s)) << xt::euler::spec_of(o).name << " element " << i;
            continue;
        }
        const ld ds = err_eps(b, s);
        EXPECT_LE(ds, kMat3VsScalar) << xt::euler::spec_of(o).name << " element " << i << " (" << in[i].first << ", "
                                     << in[i].second << ", " << in[i].third << ")";
        w.scalar = std::max(w.scalar, ds);
        if (with_ref) {
            const ld dr = err_eps(b, comps(xt::euler::compose(xt::euler::spec_of(o), in[i])));
            EXPECT_LE(dr, kMat3VsRef) << xt::euler::spec_of(o).name << " element " << i;
            w.ref = std::max(w.ref, dr);
        }
    }
}

void check_euler_quat(euler_order o, const std::vector<euler_angles<float>>& in, const std::vector<quat<float>>& out,
                      worst& w, bool with_ref) {
    for (std::size_t i = 0; i < out.size(); ++i) {
        const auto b = comps(out[i]);
        const auto s = comps(xform::euler_to_quat(o, in[i]));
        if (any_nan(s) || any_nan(b)) {
            EXPECT_TRUE(same_nans(b, s)) << xt::euler::spec_of(o).name << " element " << i;
            continue;
        }
        const ld ds = err_eps(b, s);
        EXPECT_LE(ds, kQuatVsScalar) << xt::euler::spec_of(o).name << " element " << i;
        w.scalar = std::max(w.scalar, ds);
        const ld n = std::fabs(1 - std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + b[3] * b[3])) / xt::eps<float>();
        EXPECT_LE(n, kQuatNorm);
        w.norm = std::max(w.norm, n);
        if (with_ref) {
            const ld dr = err_eps(b, comps(euler_lquat(o, in[i])));
            EXPECT_LE(dr, kQuatVsRef) << xt::euler::spec_of(o).name << " element " << i;
            w.ref = std::max(w.ref, dr);
        }
    }
}

TEST(BatchEuler, Mat3sAllOrdersRandom) {
    worst w;
    for (const euler_order o : xform::all_euler_orders) {
        for (const ld range : {xt::rng::pi(), ld(20)}) {
            const auto in = random_angles(static_cast<std::uint64_t>(o) + (range > 4 ? 100 : 0), 1000, range);
            for (const std::size_t n : kSizes) {
                const auto out = run_unaligned<euler_angles<float>, mat3<float>>(
                    in, n, [o](const euler_angles<float>* a, mat3<float>* m, std::size_t k) { xform::euler_to_mat3s(o, a, m, k); });
                check_euler_mat3(o, in, out, w, true);
            }
        }
    }
    std::printf("[measured] euler_to_mat3s (float, 24 orders, random): %.3Lf eps vs euler_to_mat3, %.3Lf eps vs long double\n",
                w.scalar, w.ref);
}

TEST(BatchEuler, QuatsAllOrdersRandom) {
    worst w;
    for (const euler_order o : xform::all_euler_orders) {
        for (const ld range : {xt::rng::pi(), ld(20)}) {
            const auto in = random_angles(static_cast<std::uint64_t>(o) + (range > 4 ? 300 : 200), 1000, range);
            for (const std::size_t n : kSizes) {
                const auto out = run_unaligned<euler_angles<float>, quat<float>>(
                    in, n, [o](const euler_angles<float>* a, quat<float>* q, std::size_t k) { xform::euler_to_quats(o, a, q, k); });
                check_euler_quat(o, in, out, w, true);
            }
        }
    }
    std::printf("[measured] euler_to_quats (float, 24 orders, random): %.3Lf eps vs euler_to_quat, %.3Lf eps vs long double, "
                "|1 - |q|| %.3Lf eps\n",
                w.scalar, w.ref, w.norm);
}

TEST(BatchEuler, EdgeAngles) {
    const auto in = edge_triples();
    worst wm, wq;
    for (const euler_order o : xform::all_euler_orders) {
        std::vector<mat3<float>> m(in.size());
        std::vector<quat<float>> q(in.size());
        xform::euler_to_mat3s(o, in.data(), m.data(), in.size());
        xform::euler_to_quats(o, in.data(), q.data(), in.size());
        check_euler_mat3(o, in, m, wm, true);
        check_euler_quat(o, in, q, wq, true);
    }
    std::printf("[measured] Euler edge angles: mat3 %.3Lf eps vs scalar, %.3Lf vs long double; quat %.3Lf vs scalar, %.3Lf vs long double\n",
                wm.scalar, wm.ref, wq.scalar, wq.ref);
}

TEST(BatchEuler, NonFiniteAnglesGiveTheScalarNaNs) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    std::vector<euler_angles<float>> in = random_angles(77, 40, xt::rng::pi());
    const std::size_t bad[] = {3, 10, 11, 20, 33};
    in[3].first = nan;
    in[10].second = inf;
    in[11].third = -inf;
    in[20] = {nan, nan, nan};
    in[33].second = nan;
    worst w;
    for (const euler_order o : xform::all_euler_orders) {
        std::vector<mat3<float>> m(in.size());
        std::vector<quat<float>> q(in.size());
        xform::euler_to_mat3s(o, in.data(), m.data(), in.size());
        xform::euler_to_quats(o, in.data(), q.data(), in.size());
        check_euler_mat3(o, in, m, w, false);  // NaN patterns equal to the scalar's; the rest within bounds
        check_euler_quat(o, in, q, w, false);
        for (const std::size_t i : bad) {
            EXPECT_TRUE(any_nan(comps(m[i])));
            const auto qc = comps(q[i]);
            EXPECT_TRUE(std::isnan(qc[0]) && std::isnan(qc[1]) && std::isnan(qc[2]) && std::isnan(qc[3]));
        }
        for (std::size_t i = 0; i < in.size(); ++i)
            if (std::find(std::begin(bad), std::end(bad), i) == std::end(bad)) {
                EXPECT_FALSE(any_nan(comps(m[i])));
                EXPECT_FALSE(any_nan(comps(q[i])));
            }
    }
}

TEST(BatchEuler, DoubleIsTheScalarLoop) {
    xt::rng r(5);
    std::vector<euler_angles<double>> in(37);
    for (auto& e : in) e = {static_cast<double>(r.uniform(-4, 4)), static_cast<double>(r.uniform(-4, 4)), static_cast<double>(r.uniform(-4, 4))};
    for (const euler_order o : xform::all_euler_orders) {
        std::vector<mat3<double>> m(in.size());
        std::vector<quat<double>> q(in.size());
        xform::euler_to_mat3s(o, in.data(), m.data(), in.size());
        xform::euler_to_quats(o, in.data(), q.data(), in.size());
        for (std::size_t i = 0; i < in.size(); ++i) {
            XT_EXPECT_EQ_UP_TO_FMA(double, m[i], xform::euler_to_mat3(o, in[i]), (std::array<ld, 9>{1, 1, 1, 1, 1, 1, 1, 1, 1}), 4);
            XT_EXPECT_EQ_UP_TO_FMA(double, q[i], xform::euler_to_quat(o, in[i]), (std::array<ld, 4>{1, 1, 1, 1}), 4);
        }
    }
}

// ---- rotation vectors ----------------------------------------------------------------------------

std::vector<vec3<float>> random_rotvecs(std::uint64_t stream, std::size_t n, ld max_angle) {
    xt::rng r(stream);
    std::vector<vec3<float>> v(n);
    for (auto& x : v) {
        const xt::lvec3 u = r.unit_vector();
        const ld t = r.uniform(0, max_angle);
        x = {static_cast<float>(u.x * t), static_cast<float>(u.y * t), static_cast<float>(u.z * t)};
    }
    return v;
}

void check_exp(const std::vector<vec3<float>>& in, const std::vector<quat<float>>& q, const std::vector<mat3<float>>& m,
               worst& wq, worst& wm, bool with_ref) {
    for (std::size_t i = 0; i < q.size(); ++i) {
        const auto bq = comps(q[i]), sq = comps(xform::quat_from_rotation_vector(in[i]));
        const auto bm = comps(m[i]), sm = comps(xform::mat3_from_rotation_vector(in[i]));
        if (any_nan(sq) || any_nan(bq) || any_nan(sm) || any_nan(bm)) {
            EXPECT_TRUE(same_nans(bq, sq)) << i;
            EXPECT_TRUE(same_nans(bm, sm)) << i;
            continue;
        }
        const ld dq = err_eps(bq, sq), dm = err_eps(bm, sm);
        EXPECT_LE(dq, kExpQuatVsScalar) << i << " (" << in[i].x << ", " << in[i].y << ", " << in[i].z << ")";
        EXPECT_LE(dm, kExpMat3VsScalar) << i;
        wq.scalar = std::max(wq.scalar, dq);
        wm.scalar = std::max(wm.scalar, dm);
        if (with_ref) {
            const xt::lquat lq = exp_lquat(in[i]);
            const ld rq = err_eps(bq, comps(lq)), rm = err_eps(bm, comps(lmat3_of(lq)));
            EXPECT_LE(rq, kExpQuatVsRef) << i;
            EXPECT_LE(rm, kExpMat3VsRef) << i;
            wq.ref = std::max(wq.ref, rq);
            wm.ref = std::max(wm.ref, rm);
        }
    }
}

TEST(BatchExp, RandomRotationVectors) {
    worst wq, wm;
    for (const ld max_angle : {xt::rng::pi(), ld(20), ld(1e-3)}) {
        const auto in = random_rotvecs(max_angle > 10 ? 501 : (max_angle > 1 ? 502 : 503), 1000, max_angle);
        for (const std::size_t n : kSizes) {
            const auto q = run_unaligned<vec3<float>, quat<float>>(
                in, n, [](const vec3<float>* a, quat<float>* o, std::size_t k) { xform::quats_from_rotation_vectors(a, o, k); });
            const auto m = run_unaligned<vec3<float>, mat3<float>>(
                in, n, [](const vec3<float>* a, mat3<float>* o, std::size_t k) { xform::mat3s_from_rotation_vectors(a, o, k); });
            // the long double reference where theta <= pi: beyond, float's rounding of theta
            // itself (the scalar function's too) dominates, 1 ulp of 20 being 8 eps of sin(theta/2)
            check_exp(in, q, m, wq, wm, max_angle < 4);
        }
    }
    std::printf("[measured] quats_from_rotation_vectors (float, |r| < 20; long double for |r| < pi): %.3Lf eps vs scalar, %.3Lf vs long double; "
                "mat3s_from_rotation_vectors %.3Lf vs scalar, %.3Lf vs long double\n",
                wq.scalar, wq.ref, wm.scalar, wm.ref);
}

TEST(BatchExp, EdgeRotationVectors) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float pi = static_cast<float>(xt::rng::pi());
    std::vector<vec3<float>> in = {
        {0, 0, 0},        {-0.0f, 0, -0.0f},     {1e-41f, 0, 0},     {1e-41f, -1e-41f, 1e-45f}, {1e-20f, 2e-20f, -1e-20f},
        {pi, 0, 0},       {0, -pi, 0},           {0, 0, 2 * pi},     {1e-30f, 1e-30f, 1e-30f},  {3e19f, 0, 0},
        {1e4f, 1e4f, 0},  {8192.0f, 0, 8192.0f}, {1e30f, 2e30f, 0},  {3e38f, 3e38f, 3e38f},     {nan, 0, 0},
        {0, inf, 0},      {1, 2, -inf},          {0.5f, 0.25f, 0.125f},  {1e19f, -1e19f, 1e19f},  {2e38f, 0, -1e38f},
    };
    // copies with every rare element alone in a block of ordinary ones
    worst wq, wm;
    std::vector<quat<float>> q(in.size());
    std::vector<mat3<float>> m(in.size());
    xform::quats_from_rotation_vectors(in.data(), q.data(), in.size());
    xform::mat3s_from_rotation_vectors(in.data(), m.data(), in.size());
    check_exp(in, q, m, wq, wm, false);
    // long double reference where theta is moderate (float theta of huge vectors is rounded)
    for (std::size_t i = 0; i < in.size(); ++i) {
        const xt::lvec3 v{static_cast<ld>(in[i].x), static_cast<ld>(in[i].y), static_cast<ld>(in[i].z)};
        const ld t = xt::length(v);
        if (!(t < 100) || !std::isfinite(in[i].x + in[i].y + in[i].z)) continue;
        EXPECT_LE(err_eps(comps(q[i]), comps(exp_lquat(in[i]))), kExpQuatVsRef) << i;
        EXPECT_LE(err_eps(comps(m[i]), comps(lmat3_of(exp_lquat(in[i])))), kExpMat3VsRef) << i;
    }
    // zero and denormal: (r/2, 1) exactly, as the scalar function
    EXPECT_EQ(q[0].w, 1.0f);
    EXPECT_EQ(q[2].x, 0.5e-41f);
    EXPECT_EQ(bits(q[1].x), bits(-0.0f));
    for (std::size_t i = 14; i <= 16; ++i) {
        const auto c = comps(q[i]);
        EXPECT_TRUE(std::isnan(c[0]) && std::isnan(c[1]) && std::isnan(c[2]) && std::isnan(c[3])) << i;
    }
}

TEST(BatchExp, DoubleIsTheScalarLoop) {
    xt::rng r(9);
    std::vector<vec3<double>> in(19);
    for (auto& v : in) v = {static_cast<double>(r.uniform(-3, 3)), static_cast<double>(r.uniform(-3, 3)), static_cast<double>(r.uniform(-3, 3))};
    std::vector<quat<double>> q(in.size());
    std::vector<mat3<double>> m(in.size());
    xform::quats_from_rotation_vectors(in.data(), q.data(), in.size());
    xform::mat3s_from_rotation_vectors(in.data(), m.data(), in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
        XT_EXPECT_EQ_UP_TO_FMA(double, q[i], xform::quat_from_rotation_vector(in[i]), (std::array<ld, 4>{1, 1, 1, 1}), 4);
        XT_EXPECT_EQ_UP_TO_FMA(double, m[i], xform::mat3_from_rotation_vector(in[i]), (std::array<ld, 9>{1, 1, 1, 1, 1, 1, 1, 1, 1}), 4);
    }
}

// ---- the logarithm: rotation_vectors and atan2_q1_kernel ----------------------------------------

TEST(BatchLog, Atan2KernelWithin2Ulp) {
    // Every kAtanStride-th float ratio t in [0, 1] as (t, 1) and (1, t): both octants, both
    // reductions and the switch between them at t = 1/2 (with den = 1 the division num / den is
    // exact: the random pairs below, over 2^-60 .. 2^60, are what exercise its rounding).
    ld worst = 0;
    float wy = 0, wx = 0;
    const auto check = [&](float y, float x) {
        const ld e = xt::trig::ulp_error(xform::detail::atan2_q1_kernel(y, x), std::atan2(static_cast<ld>(y), static_cast<ld>(x)));
        if (!(e <= worst)) worst = e, wy = y, wx = x;
    };
    for (std::uint32_t b = 0; b <= bits(1.0f); b += kAtanStride) {
        float t;
        std::memcpy(&t, &b, sizeof t);
        if (t != 0.0f) check(1.0f, t);
        check(t, 1.0f);
    }
    for (const float t : {0.5f, std::nextafter(0.5f, 0.0f), std::nextafter(0.5f, 1.0f), 1.0f, std::nextafter(1.0f, 0.0f),
                          0.414213562f, 1e-30f, 1e-45f, 3e38f})
        check(t, 1.0f), check(1.0f, t);
    // subnormal denominators: den / 2 would round (the reduction test doubles num instead)
    const float dmin = std::numeric_limits<float>::denorm_min();
    check(0.0f, dmin), check(dmin, 0.0f), check(dmin, 3 * dmin), check(3 * dmin, dmin), check(2 * dmin, 3 * dmin);
    xt::rng r(31);
    for (int i = 0; i < kAtanRandom; ++i)
        check(static_cast<float>(std::exp2(r.uniform(-60, 60))), static_cast<float>(std::exp2(r.uniform(-60, 60))));
    EXPECT_LE(worst, 2) << "at (" << wy << ", " << wx << ")";
    std::printf("[measured] atan2_q1_kernel: %.3Lf ulp worst (at y = %a, x = %a)\n", worst, static_cast<double>(wy),
                static_cast<double>(wx));
    EXPECT_EQ(xform::detail::atan2_q1_kernel(0.0f, 1.0f), 0.0f);
    EXPECT_EQ(xform::detail::atan2_q1_kernel(1.0f, 0.0f), static_cast<float>(xt::rng::pi() / 2));
    EXPECT_EQ(xform::detail::atan2_q1_kernel(2.0f, 2.0f), static_cast<float>(xt::rng::pi() / 4));
}

/// The long double log of a float quaternion: (v / |v|) 2 atan2(|v|, |w|), v folded to w >= 0.
xt::lvec3 log_lvec(const quat<float>& q) {
    const ld s = q.w < 0 ? -1 : 1;
    const xt::lvec3 v{s * static_cast<ld>(q.x), s * static_cast<ld>(q.y), s * static_cast<ld>(q.z)};
    const ld n = xt::length(v);
    if (n == 0) return {0, 0, 0};
    const ld k = 2 * std::atan2(n, std::fabs(static_cast<ld>(q.w))) / n;
    return {v.x * k, v.y * k, v.z * k};
}
std::array<ld, 3> comps(const vec3<float>& v) { return {static_cast<ld>(v.x), static_cast<ld>(v.y), static_cast<ld>(v.z)}; }
std::array<ld, 3> comps(const xt::lvec3& v) { return {v.x, v.y, v.z}; }

/// Rotation-vector error in eps of the angle (at least eps of 1e-3 rad, the smallest angle
/// sampled), NaN-aware.
ld log_err(const std::array<ld, 3>& a, const std::array<ld, 3>& b, ld theta) {
    return err_eps(a, b) / std::max(theta, ld(1e-3));
}

// Analysis of the bound against long double, relative to theta: the arc tangent 2 ulp of
// theta/2 (at most 2 eps relative), |v| by sqrt of the rounded dot (0.75 + 0.5 eps), theta / n
// and the product v k (0.5 + 0.5 eps): 4.25; asserted 5. Against the scalar function: the two arc
// tangents (2 ulp and glibc's atan2f, within 1), then theta / n and v k rounded independently on
// each side once the thetas differ (1 eps per side), and the dot's contraction, which may differ
// between the two call sites (1): 6, asserted.
constexpr ld kLogVsRef = 5, kLogVsScalar = 6;

TEST(BatchLog, RandomQuaternionsAndMatrices) {
    xt::rng r(32);
    std::vector<quat<float>> in;
    std::vector<mat3<float>> rs;
    for (int i = 0; i < 3000; ++i) {
        xt::lquat q = r.unit_quat();
        if (i % 3 == 1) {  // near the identity: angle in (0, 1e-2)
            const xt::lvec3 u = r.unit_vector();
            const ld h = r.uniform(5e-4L, 5e-3L);
            q = {u.x * std::sin(h), u.y * std::sin(h), u.z * std::sin(h), std::cos(h)};
        } else if (i % 3 == 2) {  // near pi: |w| small, either sign
            const xt::lvec3 u = r.unit_vector();
            const ld h = xt::rng::pi() / 2 - r.uniform(-1e-2L, 1e-2L);
            q = {u.x * std::sin(h), u.y * std::sin(h), u.z * std::sin(h), std::cos(h)};
        }
        const ld scale = i % 5 == 0 ? r.uniform(0.5L, 2.0L) : 1;  // some non-unit
        in.push_back(quat<float>::from_xyzw(static_cast<float>(q.x * scale), static_cast<float>(q.y * scale),
                                            static_cast<float>(q.z * scale), static_cast<float>(q.w * scale)));
        rs.push_back(xform::to_mat3(xt::from_ld<float>(q)));
    }
    ld ws = 0, wr = 0, wms = 0;
    for (const std::size_t n : kSizes) {
        if (n > in.size()) continue;
        const auto out = run_unaligned<quat<float>, vec3<float>>(
            in, n, [](const quat<float>* a, vec3<float>* o, std::size_t k) { xform::rotation_vectors(a, o, k); });
        const auto outm = run_unaligned<mat3<float>, vec3<float>>(
            rs, n, [](const mat3<float>* a, vec3<float>* o, std::size_t k) { xform::rotation_vectors(a, o, k); });
        for (std::size_t i = 0; i < n; ++i) {
            const xt::lvec3 ref = log_lvec(in[i]);
            const ld theta = xt::length(ref);
            const ld es = log_err(comps(out[i]), comps(xform::rotation_vector(in[i])), theta);
            const ld er = log_err(comps(out[i]), comps(ref), theta);
            EXPECT_LE(es, kLogVsScalar) << i;
            EXPECT_LE(er, kLogVsRef) << i;
            const ld em = log_err(comps(outm[i]), comps(xform::rotation_vector(rs[i])), xt::length(log_lvec(xform::to_quat(rs[i]))));
            EXPECT_LE(em, kLogVsScalar) << "matrix " << i;
            ws = std::max(ws, es), wr = std::max(wr, er), wms = std::max(wms, em);
        }
    }
    std::printf("[measured] rotation_vectors (float; angles near 0, generic, near pi; some non-unit): %.3Lf eps of the angle vs "
                "scalar, %.3Lf vs long double; of matrices %.3Lf vs scalar\n",
                ws, wr, wms);
}

TEST(BatchLog, EdgeQuaternionsAreTheScalarFunction) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float big = std::numeric_limits<float>::max(), tiny = std::numeric_limits<float>::denorm_min();
    const std::vector<quat<float>> rare = {
        quat<float>::from_xyzw(0, 0, 0, 1),       quat<float>::from_xyzw(0, 0, 0, -1),     quat<float>::from_xyzw(0, 0, 0, 0),
        quat<float>::from_xyzw(1, 0, 0, 0),       quat<float>::from_xyzw(-1, 0, 0, -0.0f), quat<float>::from_xyzw(0, -1, 1, 0),
        quat<float>::from_xyzw(1e-30f, 0, 0, 1),  quat<float>::from_xyzw(tiny, tiny, 0, 1), quat<float>::from_xyzw(big, big, 0, 0),
        quat<float>::from_xyzw(1e30f, 0, 0, 1e30f), quat<float>::from_xyzw(nan, 0, 0, 1),   quat<float>::from_xyzw(0, 0, 0, nan),
        quat<float>::from_xyzw(inf, 0, 0, 1),     quat<float>::from_xyzw(1, 0, 0, inf),    quat<float>::from_xyzw(1, 2, 3, -inf),
        // around the fast path's edges (|v|^2 at min / eps, |q|^2 at max eps, a subnormal w)
        quat<float>::from_xyzw(0x1p-51f, 0, 0, 1), quat<float>::from_xyzw(0x1p-52f, 0, 0, 1), quat<float>::from_xyzw(1, 0, 0, 1e-45f),
        quat<float>::from_xyzw(0x1p-51f, 0, 0, 0x1p52f), quat<float>::from_xyzw(0, 0x1p52f, 0, 0x1p52f)};
    xt::rng r(33);
    for (const std::size_t at : {std::size_t{0}, std::size_t{63}, std::size_t{64}, std::size_t{99}}) {
        for (const quat<float>& bad : rare) {
            std::vector<quat<float>> in;
            for (int i = 0; i < 100; ++i) in.push_back(xt::from_ld<float>(r.unit_quat()));
            in[at] = bad;
            std::vector<vec3<float>> out(in.size());
            xform::rotation_vectors(in.data(), out.data(), in.size());
            const vec3<float> e = xform::rotation_vector(bad);
            const bool all_nan = std::isnan(out[at].x) && std::isnan(out[at].y) && std::isnan(out[at].z) && std::isnan(e.x) &&
                                 std::isnan(e.y) && std::isnan(e.z);
            EXPECT_TRUE(std::memcmp(&out[at], &e, sizeof e) == 0 || all_nan)
                << "element " << at << ": " << out[at].x << " " << out[at].y << " " << out[at].z << " vs " << e.x << " " << e.y << " "
                << e.z;
            for (std::size_t i = 0; i < in.size(); ++i) {
                if (i != at) {
                    EXPECT_LE(log_err(comps(out[i]), comps(log_lvec(in[i])), xt::length(log_lvec(in[i]))), kLogVsRef) << i;
                }
            }
        }
    }
}

TEST(BatchLog, DoubleIsTheScalarLoop) {
    xt::rng r(34);
    std::vector<quat<double>> in;
    std::vector<mat3<double>> rs;
    for (int i = 0; i < 19; ++i) in.push_back(xt::from_ld<double>(r.unit_quat()));
    for (const auto& q : in) rs.push_back(xform::to_mat3(q));
    std::vector<vec3<double>> out(in.size()), outm(in.size());
    xform::rotation_vectors(in.data(), out.data(), in.size());
    xform::rotation_vectors(rs.data(), outm.data(), rs.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
        XT_EXPECT_EQ_UP_TO_FMA(double, out[i], xform::rotation_vector(in[i]), 4, 4);
        XT_EXPECT_EQ_UP_TO_FMA(double, outm[i], xform::rotation_vector(rs[i]), 4, 4);
    }
}

TEST(BatchTrig, ZeroCountWithNullPointers) {
    xform::euler_to_mat3s<float>(euler_order::intrinsic_xyz, nullptr, nullptr, 0);
    xform::euler_to_quats<float>(euler_order::extrinsic_zyz, nullptr, nullptr, 0);
    xform::quats_from_rotation_vectors<float>(nullptr, nullptr, 0);
    xform::mat3s_from_rotation_vectors<float>(nullptr, nullptr, 0);
    xform::rotation_vectors<float>(static_cast<const quat<float>*>(nullptr), nullptr, 0);
    xform::rotation_vectors<float>(static_cast<const mat3<float>*>(nullptr), nullptr, 0);
    SUCCEED();
}

#if defined(__cpp_lib_span)
TEST(BatchTrig, Spans) {
    const auto in = random_angles(3, 10, 3);
    std::vector<mat3<float>> m(10), m_short(9);
    std::vector<quat<float>> q(10), q_short(9);
    EXPECT_TRUE(xform::euler_to_mat3s(euler_order::intrinsic_zyx, std::span<const euler_angles<float>>(in), std::span<mat3<float>>(m)));
    EXPECT_TRUE(xform::euler_to_quats(euler_order::intrinsic_zyx, std::span<const euler_angles<float>>(in), std::span<quat<float>>(q)));
    std::vector<mat3<float>> mp(10);
    std::vector<quat<float>> qp(10);
    xform::euler_to_mat3s(euler_order::intrinsic_zyx, in.data(), mp.data(), 10);
    xform::euler_to_quats(euler_order::intrinsic_zyx, in.data(), qp.data(), 10);
    for (std::size_t i = 0; i < 10; ++i) {
        EXPECT_EQ(m[i], mp[i]);
        EXPECT_EQ(q[i], qp[i]);
    }
    const mat3<float> sentinel = mat3<float>::identity() * 7.0f;
    std::fill(m_short.begin(), m_short.end(), sentinel);
    EXPECT_FALSE(xform::euler_to_mat3s(euler_order::intrinsic_zyx, std::span<const euler_angles<float>>(in), std::span<mat3<float>>(m_short)));
    EXPECT_FALSE(xform::euler_to_quats(euler_order::intrinsic_zyx, std::span<const euler_angles<float>>(in), std::span<quat<float>>(q_short)));
    for (const auto& x : m_short) EXPECT_EQ(x, sentinel);
    const auto rv = random_rotvecs(4, 10, 3);
    EXPECT_TRUE(xform::quats_from_rotation_vectors(std::span<const vec3<float>>(rv), std::span<quat<float>>(q)));
    EXPECT_TRUE(xform::mat3s_from_rotation_vectors(std::span<const vec3<float>>(rv), std::span<mat3<float>>(m)));
    EXPECT_FALSE(xform::quats_from_rotation_vectors(std::span<const vec3<float>>(rv), std::span<quat<float>>(q_short)));
    EXPECT_FALSE(xform::mat3s_from_rotation_vectors(std::span<const vec3<float>>(rv), std::span<mat3<float>>(m_short)));
    for (const auto& x : m_short) EXPECT_EQ(x, sentinel);
    std::vector<vec3<float>> lv(10), lv_short(9, vec3<float>(7.0f)), lp(10);
    EXPECT_TRUE(xform::rotation_vectors(std::span<const quat<float>>(q), std::span<vec3<float>>(lv)));
    xform::rotation_vectors(q.data(), lp.data(), 10);
    EXPECT_TRUE(lv == lp);
    EXPECT_TRUE(xform::rotation_vectors(std::span<const mat3<float>>(m), std::span<vec3<float>>(lv)));
    xform::rotation_vectors(m.data(), lp.data(), 10);
    EXPECT_TRUE(lv == lp);
    EXPECT_FALSE(xform::rotation_vectors(std::span<const quat<float>>(q), std::span<vec3<float>>(lv_short)));
    EXPECT_FALSE(xform::rotation_vectors(std::span<const mat3<float>>(m), std::span<vec3<float>>(lv_short)));
    for (const auto& x : lv_short) EXPECT_EQ(x, vec3<float>(7.0f));
}
#endif

} // namespace
