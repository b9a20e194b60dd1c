// Conformance: xform/bounds.hpp. aabb and aabb2 over float and double: the empty, closed-box,
// NaN and infinity policies stated at the top of the header; exact truth tables (touching and
// empty cases included); the box of a transformed box (Arvo 1990) against the box of the
// transformed corners computed in long double from the same rounded inputs, and its tightness;
// projective boxes with xform::perspective, behind-the-camera and clipped cases included.
//
// Tolerances are in units of the type's epsilon, relative to the magnitude of the terms summed
// (Higham, "Accuracy and Stability of Numerical Algorithms", 3.1: a sum of n rounded products is
// within n/2 eps of the sum of their absolute values). Where the test compares xform against
// itself (the box of float-transformed corners, project_box against project_box_clipped), it is
// exact, unless the compiler may contract either side into fused multiply-adds (xt::kMayFuse),
// where the two differ by a few eps of the terms' scale (XT_EXPECT_EQ_UP_TO_FMA).
#include <xform/bounds.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "xform_test.hpp"

namespace xf = xform;

namespace {

using xt::ld;
using xt::type_name;

template <class T>
constexpr T inf_v = std::numeric_limits<T>::infinity();
template <class T>
constexpr T nan_v = std::numeric_limits<T>::quiet_NaN();

template <class V>
std::string str(const V& v) {
    std::ostringstream os;
    os.precision(std::numeric_limits<typename V::value_type>::max_digits10);
    os << v;
    return os.str();
}
template <class B>
std::string show(const B& b) {
    return "[" + str(b.lo) + " .. " + str(b.hi) + "]";
}

template <class T>
T uni(xt::rng& r, ld lo, ld hi) {
    return static_cast<T>(r.uniform(lo, hi));
}
template <class T>
xf::vec3<T> uvec3(xt::rng& r, ld lo, ld hi) {
    return {uni<T>(r, lo, hi), uni<T>(r, lo, hi), uni<T>(r, lo, hi)};
}
template <class T>
xf::vec2<T> uvec2(xt::rng& r, ld lo, ld hi) {
    return {uni<T>(r, lo, hi), uni<T>(r, lo, hi)};
}

// A random box: center in [-50, 50]^3, half sizes in [0, 20], one axis in ten flat.
template <class B>
B random_box(xt::rng& r) {
    using T = typename B::value_type;
    using V = typename B::vec_type;
    V lo, hi;
    for (int i = 0; i < B::dim; ++i) {
        const T c = uni<T>(r, -50, 50);
        const T h = r.uniform() < 0.1L ? T(0) : uni<T>(r, 0, 20);
        lo[i] = c - h;
        hi[i] = c + h;
    }
    return B::from_lo_hi(lo, hi);
}

// A random box with integer faces in [-4, 4] (many touching and equal faces), or empty.
template <class B>
B grid_box(xt::rng& r) {
    using T = typename B::value_type;
    using V = typename B::vec_type;
    if (r.uniform() < 0.05L) return B::empty();
    V lo, hi;
    for (int i = 0; i < B::dim; ++i) {
        const T a = std::floor(uni<T>(r, -4, 5));
        const T b = std::floor(uni<T>(r, -4, 5));
        lo[i] = std::min(a, b);
        hi[i] = std::max(a, b);
    }
    return B::from_lo_hi(lo, hi);
}
template <class V>
V grid_point(xt::rng& r) {
    using T = typename V::value_type;
    V p;
    for (int i = 0; i < V::size; ++i) p[i] = std::floor(uni<T>(r, -5, 6));
    return p;
}

// A random affine map: translation * Rz * Ry * Rx * scale (either sign) * shear.
template <class T>
xf::mat4<T> random_affine(xt::rng& r) {
    const ld pi = xt::rng::pi();
    xf::vec3<T> s;
    for (int i = 0; i < 3; ++i) {
        s[i] = uni<T>(r, 0.1L, 10);
        if (r.uniform() < 0.25L) s[i] = -s[i];
    }
    xf::shear_factors<T> h;
    h.xy = uni<T>(r, -1, 1);
    h.xz = uni<T>(r, -1, 1);
    h.yx = uni<T>(r, -1, 1);
    h.yz = uni<T>(r, -1, 1);
    h.zx = uni<T>(r, -1, 1);
    h.zy = uni<T>(r, -1, 1);
    const xf::vec3<T> t = uvec3<T>(r, -100, 100);  // one draw per statement: a fixed order
    const T az = uni<T>(r, -pi, pi);
    const T ay = uni<T>(r, -pi, pi);
    const T ax = uni<T>(r, -pi, pi);
    return xf::translation(t) * xf::rotation_z(az) * xf::rotation_y(ay) * xf::rotation_x(ax) * xf::scaling(s) * xf::shearing(h);
}
template <class T>
xf::mat3<T> random_affine_2d(xt::rng& r) {
    const ld pi = xt::rng::pi();
    xf::vec2<T> s;
    s.x = uni<T>(r, 0.1L, 10);
    if (r.uniform() < 0.25L) s.x = -s.x;
    s.y = uni<T>(r, 0.1L, 10);
    const T hxy = uni<T>(r, -1, 1);
    const T hyx = uni<T>(r, -1, 1);
    const xf::vec2<T> t = uvec2<T>(r, -100, 100);
    const T a = uni<T>(r, -pi, pi);
    return xf::h2d::translation(t) * xf::h2d::rotation(a) * xf::h2d::scaling(s) * xf::h2d::shearing(hxy, hyx);
}

// ---- long double references -----------------------------------------------------------------------

struct lbox {
    ld lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    ld scale[3] = {0, 0, 0};  // the magnitude the rounding errors are relative to
    bool empty = true;
    void add(const ld* p, const ld* s, int n) {
        for (int i = 0; i < n; ++i) {
            lo[i] = empty ? p[i] : std::fmin(lo[i], p[i]);
            hi[i] = empty ? p[i] : std::fmax(hi[i], p[i]);
            scale[i] = std::fmax(scale[i], s[i]);
        }
        empty = false;
    }
};

// The box of the 2^n corners of b mapped by the affine m, in long double; scale_i is
// |t_i| + sum_j |m_ij| max(|lo_j|, |hi_j|).
template <class M, class B>
lbox ref_affine_box(const M& m, const B& b) {
    constexpr int n = B::dim;
    lbox r;
    for (int k = 0; k < (1 << n); ++k) {
        const auto c = xf::corner(b, k);
        ld p[3] = {0, 0, 0}, s[3] = {0, 0, 0};
        for (int i = 0; i < n; ++i) {
            p[i] = static_cast<ld>(m[n][i]);
            s[i] = std::fabs(p[i]);
            for (int j = 0; j < n; ++j) {
                p[i] += static_cast<ld>(m[j][i]) * static_cast<ld>(c[j]);
                s[i] += std::fabs(static_cast<ld>(m[j][i])) *
                        std::fmax(std::fabs(static_cast<ld>(b.lo[j])), std::fabs(static_cast<ld>(b.hi[j])));
            }
        }
        r.add(p, s, n);
    }
    return r;
}

// Homogeneous image (n + 1 components) of a long double point under m.
template <class M>
std::array<ld, 4> ref_hom(const M& m, const ld* p, int n, ld* abs_sum) {
    std::array<ld, 4> h{};
    for (int i = 0; i <= n; ++i) {
        h[static_cast<std::size_t>(i)] = static_cast<ld>(m[n][i]);
        abs_sum[i] = std::fabs(static_cast<ld>(m[n][i]));
        for (int j = 0; j < n; ++j) {
            h[static_cast<std::size_t>(i)] += static_cast<ld>(m[j][i]) * p[j];
            abs_sum[i] += std::fabs(static_cast<ld>(m[j][i]) * p[j]);
        }
    }
    return h;
}
// The projection of a homogeneous point, with the rounding scale of each coordinate:
// (|num|_abs + |p| |w|_abs) / w.
inline void ref_project(const std::array<ld, 4>& h, const ld* abs_sum, int n, ld w, ld* p, ld* s) {
    for (int i = 0; i < n; ++i) {
        p[i] = h[static_cast<std::size_t>(i)] / w;
        s[i] = (abs_sum[i] + std::fabs(p[i]) * abs_sum[n]) / std::fabs(w);
    }
}

// The box of the image of {p in b : w(p) >= w_min} under the projective m, in long double: the
// projected corners with w >= w_min and the crossings of the edges with w = w_min.
template <class M, class B>
lbox ref_projected_box(const M& m, const B& b, ld w_min) {
    constexpr int n = B::dim;
    constexpr int nc = 1 << n;
    std::array<std::array<ld, 4>, 8> h{};
    std::array<std::array<ld, 4>, 8> a{};
    for (int k = 0; k < nc; ++k) {
        const auto c = xf::corner(b, k);
        ld p[3] = {0, 0, 0};
        for (int j = 0; j < n; ++j) p[j] = static_cast<ld>(c[j]);
        h[static_cast<std::size_t>(k)] = ref_hom(m, p, n, a[static_cast<std::size_t>(k)].data());
    }
    lbox r;
    for (int k = 0; k < nc; ++k) {
        const auto& hk = h[static_cast<std::size_t>(k)];
        if (hk[static_cast<std::size_t>(n)] >= w_min) {
            ld p[3], s[3];
            ref_project(hk, a[static_cast<std::size_t>(k)].data(), n, hk[static_cast<std::size_t>(n)], p, s);
            r.add(p, s, n);
        }
    }
    for (int d = 0; d < n; ++d) {
        for (int k = 0; k < nc; ++k) {
            const int k2 = k | (1 << d);
            if (k2 == k) continue;
            const auto& f0 = h[static_cast<std::size_t>(k)];
            const auto& g0 = h[static_cast<std::size_t>(k2)];
            const ld wf = f0[static_cast<std::size_t>(n)], wg = g0[static_cast<std::size_t>(n)];
            if ((wf >= w_min) == (wg >= w_min)) continue;
            const bool front_first = wf >= w_min;
            const auto& f = front_first ? f0 : g0;
            const auto& g = front_first ? g0 : f0;
            const auto& af = a[static_cast<std::size_t>(front_first ? k : k2)];
            const auto& ag = a[static_cast<std::size_t>(front_first ? k2 : k)];
            const ld t = (f[static_cast<std::size_t>(n)] - w_min) / (f[static_cast<std::size_t>(n)] - g[static_cast<std::size_t>(n)]);
            std::array<ld, 4> q{};
            ld qa[4] = {0, 0, 0, 0};
            for (int i = 0; i <= n; ++i) {
                q[static_cast<std::size_t>(i)] = f[static_cast<std::size_t>(i)] + (g[static_cast<std::size_t>(i)] - f[static_cast<std::size_t>(i)]) * t;
                qa[i] = std::fmax(af[static_cast<std::size_t>(i)], ag[static_cast<std::size_t>(i)]) * 4;  // interpolation adds a few roundings
            }
            ld p[3], s[3];
            ref_project(q, qa, n, w_min, p, s);
            // The crossing moves along the edge by (error in w) / (w_f - w_g): an edge nearly
            // parallel to the plane is ill-conditioned, and the bound says so.
            const ld dw = f[static_cast<std::size_t>(n)] - g[static_cast<std::size_t>(n)];
            const ld w_err = af[static_cast<std::size_t>(n)] + ag[static_cast<std::size_t>(n)] + w_min;
            for (int i = 0; i < n; ++i)
                s[i] += std::fabs(g[static_cast<std::size_t>(i)] - f[static_cast<std::size_t>(i)]) * w_err / (dw * w_min);
            r.add(p, s, n);
        }
    }
    return r;
}

// Expects each face of `got` within `bound` eps (of the face's scale) of the reference.
// Returns the worst error in eps of the scale.
template <class B>
ld expect_box_near(const B& got, const lbox& ref, ld bound, const std::string& what) {
    using T = typename B::value_type;
    EXPECT_FALSE(ref.empty) << what;
    EXPECT_FALSE(xf::is_empty(got)) << what;
    if (ref.empty || xf::is_empty(got)) return 0;
    ld worst = 0;
    for (int i = 0; i < B::dim; ++i) {
        const ld s = std::fmax(ref.scale[i], std::numeric_limits<ld>::min());
        const ld e_lo = std::fabs(static_cast<ld>(got.lo[i]) - ref.lo[i]) / s;
        const ld e_hi = std::fabs(static_cast<ld>(got.hi[i]) - ref.hi[i]) / s;
        XT_EXPECT_EPS(T, e_lo, bound) << what << " lo axis " << i << " " << show(got);
        XT_EXPECT_EPS(T, e_hi, bound) << what << " hi axis " << i << " " << show(got);
        worst = std::fmax(worst, std::fmax(e_lo, e_hi) / xt::eps<T>());
    }
    return worst;
}

// The per-component scale of a reference box, lo then hi, for XT_EXPECT_EQ_UP_TO_FMA.
inline std::array<ld, 6> box_scale(const lbox& ref) {
    return {ref.scale[0], ref.scale[1], ref.scale[2], ref.scale[0], ref.scale[1], ref.scale[2]};
}

// True when p is in b grown by tol_eps eps of `scale` on every face.
template <class B, class P>
bool contains_within(const B& b, const P& p, const ld* scale, ld tol_eps) {
    using T = typename B::value_type;
    for (int i = 0; i < B::dim; ++i) {
        const ld tol = tol_eps * xt::eps<T>() * scale[i];
        if (!(static_cast<ld>(b.lo[i]) - tol <= p[i] && p[i] <= static_cast<ld>(b.hi[i]) + tol)) return false;
    }
    return true;
}

template <class B>
bool all_nan(const B& b) {
    for (int i = 0; i < B::dim; ++i)
        if (!std::isnan(b.lo[i]) || !std::isnan(b.hi[i])) return false;
    return true;
}
template <class B>
bool is_canonical_empty(const B& b) {
    using T = typename B::value_type;
    for (int i = 0; i < B::dim; ++i)
        if (!(b.lo[i] == inf_v<T> && b.hi[i] == -inf_v<T>)) return false;
    return true;
}
template <class B>
bool all_infinite(const B& b) {
    using T = typename B::value_type;
    for (int i = 0; i < B::dim; ++i)
        if (!(b.lo[i] == -inf_v<T> && b.hi[i] == inf_v<T>)) return false;
    return true;
}

template <class T>
class BoundsBasics : public ::testing::Test {};
TYPED_TEST_SUITE(BoundsBasics, xt::Scalars, xt::ScalarNames);
template <class T>
class BoundsPredicates : public ::testing::Test {};
TYPED_TEST_SUITE(BoundsPredicates, xt::Scalars, xt::ScalarNames);
template <class T>
class BoundsMeasures : public ::testing::Test {};
TYPED_TEST_SUITE(BoundsMeasures, xt::Scalars, xt::ScalarNames);
template <class T>
class BoundsNaN : public ::testing::Test {};
TYPED_TEST_SUITE(BoundsNaN, xt::Scalars, xt::ScalarNames);
template <class T>
class BoundsTransform : public ::testing::Test {};
TYPED_TEST_SUITE(BoundsTransform, xt::Scalars, xt::ScalarNames);
template <class T>
class BoundsProject : public ::testing::Test {};
TYPED_TEST_SUITE(BoundsProject, xt::Scalars, xt::ScalarNames);
template <class T>
class Bounds2D : public ::testing::Test {};
TYPED_TEST_SUITE(Bounds2D, xt::Scalars, xt::ScalarNames);
template <class T>
class BoundsConstexpr : public ::testing::Test {};
TYPED_TEST_SUITE(BoundsConstexpr, xt::Scalars, xt::ScalarNames);

// The unit box [0, 1]^3 and its neighbours for the truth tables.
template <class T>
xf::aabb<T> box3(T x0, T y0, T z0, T x1, T y1, T z1) {
    return xf::aabb<T>::from_lo_hi({x0, y0, z0}, {x1, y1, z1});
}

} // namespace

// ==== layout and construction ======================================================================

TYPED_TEST(BoundsBasics, LayoutIsTwoPackedVectorsLoThenHi) {
    using T = TypeParam;
    static_assert(sizeof(xf::aabb<T>) == 6 * sizeof(T));
    static_assert(sizeof(xf::aabb2<T>) == 4 * sizeof(T));
    static_assert(std::is_standard_layout_v<xf::aabb<T>> && std::is_trivially_copyable_v<xf::aabb<T>>);
    static_assert(std::is_standard_layout_v<xf::aabb2<T>> && std::is_trivially_copyable_v<xf::aabb2<T>>);
    static_assert(std::is_nothrow_constructible_v<xf::aabb<T>, xf::uninit_t>);
    static_assert(!std::is_convertible_v<xf::aabb<float>, xf::aabb<double>>, "float/double conversion is explicit");
    static_assert(!std::is_aggregate_v<xf::aabb<T>>, "no positional brace construction: use the named constructors");
    xf::aabb<T> b = box3<T>(1, 2, 3, 4, 5, 6);
    const T* d = b.data();
    for (int i = 0; i < 6; ++i) EXPECT_EQ(d[i], T(i + 1));
    xf::aabb2<T> b2 = xf::aabb2<T>::from_lo_hi({1, 2}, {3, 4});
    for (int i = 0; i < 4; ++i) EXPECT_EQ(b2.data()[i], T(i + 1));
    b.data()[3] = T(9);
    EXPECT_EQ(b.hi.x, T(9));
}

TYPED_TEST(BoundsBasics, DefaultIsTheCanonicalEmptyBox) {
    using T = TypeParam;
    const xf::aabb<T> d;
    EXPECT_TRUE(is_canonical_empty(d));
    EXPECT_TRUE(is_canonical_empty(xf::aabb<T>::empty()));
    EXPECT_TRUE(is_canonical_empty(xf::aabb2<T>()));
    EXPECT_TRUE(is_canonical_empty(xf::aabb2<T>::empty()));
    EXPECT_TRUE(all_infinite(xf::aabb2<T>::infinite()));
    EXPECT_TRUE(xf::is_empty(d));
    EXPECT_FALSE(xf::has_nan(d));
    EXPECT_TRUE(all_infinite(xf::aabb<T>::infinite()));
    EXPECT_FALSE(xf::is_empty(xf::aabb<T>::infinite()));
}

TYPED_TEST(BoundsBasics, FromCornersTakesTheComponentwiseMinAndMax) {
    using T = TypeParam;
    const xf::aabb<T> b = xf::aabb<T>::from_corners({3, -1, 5}, {1, 2, 5});
    EXPECT_EQ(b.lo, xf::vec3<T>(1, -1, 5));
    EXPECT_EQ(b.hi, xf::vec3<T>(3, 2, 5));
    EXPECT_EQ(b, xf::aabb<T>::from_corners({1, 2, 5}, {3, -1, 5}));
    EXPECT_FALSE(xf::is_empty(b));  // flat in z, not empty
    EXPECT_EQ(xf::aabb<T>::from_point({1, 2, 3}), box3<T>(1, 2, 3, 1, 2, 3));
}

TYPED_TEST(BoundsBasics, FromLoHiStoresAsGivenAndInvertedAxesAreEmpty) {
    using T = TypeParam;
    const xf::aabb<T> e = xf::aabb<T>::from_lo_hi({2, 0, 0}, {1, 1, 1});
    EXPECT_EQ(e.lo.x, T(2));
    EXPECT_TRUE(xf::is_empty(e));
    EXPECT_EQ(e, xf::aabb<T>::empty());  // set equality
    EXPECT_FALSE(is_canonical_empty(e));
}

TYPED_TEST(BoundsBasics, FromCenterHalfSize) {
    using T = TypeParam;
    const xf::aabb<T> b = xf::aabb<T>::from_center_half_size({1, 2, 3}, {0.5, 0, 2});
    EXPECT_EQ(b, box3<T>(0.5, 2, 1, 1.5, 2, 5));
    EXPECT_EQ(xf::center(b), xf::vec3<T>(1, 2, 3));
    EXPECT_EQ(xf::half_size(b), xf::vec3<T>(0.5, 0, 2));
    EXPECT_TRUE(is_canonical_empty(xf::aabb<T>::from_center_half_size({1, 2, 3}, {1, -1, 1})));
    EXPECT_TRUE(xf::has_nan(xf::aabb<T>::from_center_half_size({1, 2, 3}, {1, nan_v<T>, 1})));
}

TYPED_TEST(BoundsBasics, FromPointsContainsEveryPointAndEachFaceHoldsOne) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(11);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<xf::vec3<T>> pts(1 + static_cast<std::size_t>(trial * 7));
        for (auto& p : pts) p = uvec3<T>(r, -1000, 1000);
        const xf::aabb<T> b = xf::aabb<T>::from_points(pts.data(), pts.size());
        xf::aabb<T> folded;
        for (const auto& p : pts) {
            EXPECT_TRUE(xf::contains(b, p)) << str(p) << " " << show(b);
            folded = xf::expand(folded, p);
        }
        EXPECT_EQ(b.lo, folded.lo);
        EXPECT_EQ(b.hi, folded.hi);
        for (int i = 0; i < 3; ++i) {
            EXPECT_TRUE(std::any_of(pts.begin(), pts.end(), [&](const xf::vec3<T>& p) { return p[i] == b.lo[i]; })) << i;
            EXPECT_TRUE(std::any_of(pts.begin(), pts.end(), [&](const xf::vec3<T>& p) { return p[i] == b.hi[i]; })) << i;
        }
    }
}

TYPED_TEST(BoundsBasics, FromPointsOfNothingIsEmptyAndOfOnePointIsFlat) {
    using T = TypeParam;
    const xf::vec3<T> p(1, -2, 3);
    EXPECT_TRUE(is_canonical_empty(xf::aabb<T>::from_points(&p, 0)));
    EXPECT_TRUE(is_canonical_empty(xf::aabb<T>::from_points(nullptr, 5)));
    const xf::aabb<T> b = xf::aabb<T>::from_points(&p, 1);
    EXPECT_EQ(b, xf::aabb<T>::from_point(p));
    EXPECT_EQ(xf::volume(b), T(0));
    EXPECT_TRUE(xf::contains(b, p));
}

TYPED_TEST(BoundsBasics, ConversionBetweenFloatAndDouble) {
    using T = TypeParam;
    using U = std::conditional_t<std::is_same_v<T, float>, double, float>;
    const xf::aabb<T> b = box3<T>(1, 2, 3, 4.5, 5, 6);
    const xf::aabb<U> c(b);
    EXPECT_EQ(xf::aabb<T>(c), b);
    EXPECT_TRUE(is_canonical_empty(xf::aabb<U>(xf::aabb<T>::empty())));
    const xf::aabb<float> huge(xf::aabb<double>::from_lo_hi({-1e300, 0, 0}, {1e300, 1, 1}));
    EXPECT_EQ(huge.lo.x, -inf_v<float>);  // beyond float's range: an infinite face, still containing
    EXPECT_EQ(huge.hi.x, inf_v<float>);
}

TYPED_TEST(BoundsBasics, CornersAreInBitOrderXThenYThenZ) {
    using T = TypeParam;
    const xf::aabb<T> b = box3<T>(1, 2, 3, 4, 5, 6);
    const std::array<xf::vec3<T>, 8> c = xf::corners(b);
    const xf::vec3<T> expected[8] = {{1, 2, 3}, {4, 2, 3}, {1, 5, 3}, {4, 5, 3}, {1, 2, 6}, {4, 2, 6}, {1, 5, 6}, {4, 5, 6}};
    for (int i = 0; i < 8; ++i) {
        EXPECT_EQ(c[static_cast<std::size_t>(i)], expected[i]) << i;
        EXPECT_EQ(xf::corner(b, i), expected[i]) << i;
    }
    EXPECT_EQ(xf::corner(b, 0), b.lo);
    EXPECT_EQ(xf::corner(b, 7), b.hi);
    // Every corner is contained, and the corners' box is the box.
    for (const auto& p : c) EXPECT_TRUE(xf::contains(b, p));
    EXPECT_EQ(xf::aabb<T>::from_points(c.data(), c.size()), b);
}

// ==== predicates and combinations: truth tables =====================================================

TYPED_TEST(BoundsPredicates, OverlapsAndContainsTruthTable) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    const T up = std::nextafter(T(1), T(2));
    const B a = box3<T>(0, 0, 0, 1, 1, 1);
    struct row {
        const char* name;
        B b;
        bool overlaps, a_contains_b, b_contains_a;
    };
    const row rows[] = {
        {"disjoint", box3<T>(2, 2, 2, 3, 3, 3), false, false, false},
        {"one ulp apart", box3<T>(up, 0, 0, 2, 1, 1), false, false, false},
        {"touching face", box3<T>(1, 0, 0, 2, 1, 1), true, false, false},
        {"touching edge", box3<T>(1, 1, 0, 2, 2, 1), true, false, false},
        {"touching corner", box3<T>(1, 1, 1, 2, 2, 2), true, false, false},
        {"partial", box3<T>(0.5, 0.5, 0.5, 1.5, 1.5, 1.5), true, false, false},
        {"nested", box3<T>(0.25, 0.25, 0.25, 0.75, 0.75, 0.75), true, true, false},
        {"nested touching a face", box3<T>(0, 0.25, 0.25, 0.75, 0.75, 0.75), true, true, false},
        {"equal", a, true, true, true},
        {"enclosing", box3<T>(-1, -1, -1, 2, 2, 2), true, false, true},
        {"flat inside", box3<T>(0.5, 0, 0, 0.5, 1, 1), true, true, false},
        {"flat on a face", box3<T>(1, 0, 0, 1, 1, 1), true, true, false},
        {"point at a corner", B::from_point({1, 1, 1}), true, true, false},
        {"crossing slab", box3<T>(-5, 0.25, 0.25, 5, 0.75, 0.75), true, false, false},
        {"empty", B::empty(), false, true, false},
        {"non-canonical empty", box3<T>(0.75, 0, 0, 0.25, 1, 1), false, true, false},
        {"infinite", B::infinite(), true, false, true},
    };
    for (const row& c : rows) {
        EXPECT_EQ(xf::overlaps(a, c.b), c.overlaps) << c.name;
        EXPECT_EQ(xf::overlaps(c.b, a), c.overlaps) << c.name << " (swapped)";
        EXPECT_EQ(xf::contains(a, c.b), c.a_contains_b) << c.name;
        EXPECT_EQ(xf::contains(c.b, a), c.b_contains_a) << c.name;
        EXPECT_EQ(xf::overlaps(a, c.b), !xf::is_empty(xf::intersection(a, c.b))) << c.name;
    }
}

TYPED_TEST(BoundsPredicates, EmptyBoxesOverlapNothingAndAreContainedEverywhere) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    const B e = B::empty(), inf = B::infinite(), e2 = box3<T>(0, 5, 0, 1, -5, 1);
    EXPECT_FALSE(xf::overlaps(e, e));
    EXPECT_FALSE(xf::overlaps(e, inf));  // lo = +inf <= hi = +inf would pass a naive test
    EXPECT_FALSE(xf::overlaps(inf, e));
    EXPECT_FALSE(xf::overlaps(e2, inf));
    EXPECT_TRUE(xf::overlaps(inf, inf));
    EXPECT_TRUE(xf::contains(inf, e));
    EXPECT_TRUE(xf::contains(e, e));
    EXPECT_TRUE(xf::contains(e, e2));
    EXPECT_FALSE(xf::contains(e, inf));
    EXPECT_FALSE(xf::contains(e, xf::vec3<T>(0, 0, 0)));
    EXPECT_FALSE(xf::contains(e2, xf::vec3<T>(0.5, 0, 0.5)));
    EXPECT_FALSE(xf::contains(e, xf::vec3<T>(inf_v<T>, -inf_v<T>, inf_v<T>)));
    EXPECT_TRUE(xf::contains(inf, xf::vec3<T>(inf_v<T>, -inf_v<T>, std::numeric_limits<T>::max())));
    EXPECT_TRUE(is_canonical_empty(xf::intersection(e, inf)));
    EXPECT_TRUE(is_canonical_empty(xf::intersection(e2, inf)));
}

TYPED_TEST(BoundsPredicates, ContainsPointIsClosed) {
    using T = TypeParam;
    const xf::aabb<T> a = box3<T>(0, 0, 0, 1, 1, 1);
    const T up = std::nextafter(T(1), T(2)), dn = std::nextafter(T(0), T(-1));
    EXPECT_TRUE(xf::contains(a, xf::vec3<T>(0.5, 0.5, 0.5)));
    EXPECT_TRUE(xf::contains(a, xf::vec3<T>(1, 0.5, 0.5)));  // on a face
    EXPECT_TRUE(xf::contains(a, xf::vec3<T>(1, 1, 0.5)));    // on an edge
    EXPECT_TRUE(xf::contains(a, xf::vec3<T>(0, 0, 0)));      // corners
    EXPECT_TRUE(xf::contains(a, xf::vec3<T>(1, 1, 1)));
    EXPECT_FALSE(xf::contains(a, xf::vec3<T>(up, 0.5, 0.5)));
    EXPECT_FALSE(xf::contains(a, xf::vec3<T>(0.5, dn, 0.5)));
    EXPECT_FALSE(xf::contains(a, xf::vec3<T>(0.5, 0.5, 2)));
    const xf::aabb<T> flat = xf::aabb<T>::from_point({1, 2, 3});
    EXPECT_TRUE(xf::contains(flat, xf::vec3<T>(1, 2, 3)));
    EXPECT_FALSE(xf::contains(flat, xf::vec3<T>(1, 2, std::nextafter(T(3), T(4)))));
}

TYPED_TEST(BoundsPredicates, MergeIntersectionAndPredicatesAgreeOnAGrid) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(21);
    for (int trial = 0; trial < 2000; ++trial) {
        const B a = grid_box<B>(r);
        const B b = grid_box<B>(r);
        const B u = xf::merge(a, b), x = xf::intersection(a, b);
        const std::string ctx = show(a) + " " + show(b);
        EXPECT_EQ(xf::merge(b, a), u) << ctx;
        EXPECT_EQ(xf::intersection(b, a), x) << ctx;
        EXPECT_TRUE(xf::contains(u, a) && xf::contains(u, b)) << ctx;
        EXPECT_TRUE(xf::contains(a, x) && xf::contains(b, x)) << ctx;
        EXPECT_EQ(xf::overlaps(a, b), !xf::is_empty(x)) << ctx;
        if (xf::is_empty(x)) { EXPECT_TRUE(is_canonical_empty(x)) << ctx; }
        EXPECT_EQ(xf::contains(a, b), xf::merge(a, b) == a) << ctx;
        EXPECT_EQ(xf::contains(a, b), xf::intersection(a, b) == b) << ctx;
        // The union is tight: each face is a face of a non-empty operand.
        if (!xf::is_empty(u)) {
            for (int i = 0; i < 3; ++i) {
                EXPECT_TRUE((!xf::is_empty(a) && u.lo[i] == a.lo[i]) || (!xf::is_empty(b) && u.lo[i] == b.lo[i])) << ctx;
                EXPECT_TRUE((!xf::is_empty(a) && u.hi[i] == a.hi[i]) || (!xf::is_empty(b) && u.hi[i] == b.hi[i])) << ctx;
            }
        } else {
            EXPECT_TRUE(xf::is_empty(a) && xf::is_empty(b) && is_canonical_empty(u)) << ctx;
        }
        // The intersection is exactly the set of points in both (integer points, touching included).
        for (int k = 0; k < 20; ++k) {
            const xf::vec3<T> p = grid_point<xf::vec3<T>>(r);
            EXPECT_EQ(xf::contains(x, p), xf::contains(a, p) && xf::contains(b, p)) << ctx << " " << str(p);
            if (xf::contains(a, p) || xf::contains(b, p)) { EXPECT_TRUE(xf::contains(u, p)) << ctx; }
        }
    }
}

TYPED_TEST(BoundsPredicates, MergeIsAssociativeAndEmptyIsItsIdentity) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(22);
    const B odd_empty = box3<T>(3, 0, 0, -3, 1, 1);
    for (int trial = 0; trial < 500; ++trial) {
        const B a = random_box<B>(r);
        const B b = random_box<B>(r);
        const B c = random_box<B>(r);
        EXPECT_EQ(xf::merge(xf::merge(a, b), c), xf::merge(a, xf::merge(b, c)));
        EXPECT_EQ(xf::merge(a, B::empty()).lo, a.lo);
        EXPECT_EQ(xf::merge(B::empty(), a).hi, a.hi);
        EXPECT_EQ(xf::merge(odd_empty, a).lo, a.lo);  // any empty box, not only the canonical one
        EXPECT_EQ(xf::merge(a, odd_empty).hi, a.hi);
        EXPECT_EQ(xf::merge(a, a), a);
        EXPECT_EQ(xf::expand(odd_empty, a.lo), B::from_point(a.lo));
        EXPECT_EQ(xf::expand(xf::expand(B(), a.lo), a.hi), a);
    }
    EXPECT_TRUE(is_canonical_empty(xf::merge(odd_empty, odd_empty)));
}

TYPED_TEST(BoundsPredicates, TouchingBoxesIntersectInTheirSharedFace) {
    using T = TypeParam;
    const xf::aabb<T> a = box3<T>(0, 0, 0, 1, 1, 1), b = box3<T>(1, 0.5, -1, 2, 2, 2);
    const xf::aabb<T> x = xf::intersection(a, b);
    EXPECT_EQ(x, box3<T>(1, 0.5, 0, 1, 1, 1));
    EXPECT_FALSE(xf::is_empty(x));
    EXPECT_EQ(xf::volume(x), T(0));
    EXPECT_EQ(xf::surface_area(x), T(2 * 0.5));
    const xf::aabb<T> corner_touch = xf::intersection(a, box3<T>(1, 1, 1, 3, 3, 3));
    EXPECT_EQ(corner_touch, xf::aabb<T>::from_point({1, 1, 1}));
}

TYPED_TEST(BoundsPredicates, EqualityIsSetEquality) {
    using T = TypeParam;
    const xf::aabb<T> a = box3<T>(0, 0, 0, 1, 1, 1);
    EXPECT_TRUE(a == box3<T>(0, 0, 0, 1, 1, 1));
    EXPECT_TRUE(a == box3<T>(-T(0), 0, 0, 1, 1, 1));
    EXPECT_TRUE(a != box3<T>(0, 0, 0, 1, 1, 2));
    EXPECT_TRUE(xf::aabb<T>::empty() == box3<T>(1, 0, 0, 0, 1, 1));
    EXPECT_TRUE(box3<T>(0, 2, 0, 1, 1, 1) == box3<T>(5, 5, 5, 4, 4, 4));
    EXPECT_TRUE(a != xf::aabb<T>::empty());
    EXPECT_TRUE(xf::aabb<T>::infinite() == xf::aabb<T>::infinite());
}

TYPED_TEST(BoundsPredicates, InflateGrowsAndShrinks) {
    using T = TypeParam;
    const xf::aabb<T> a = box3<T>(0, 0, 0, 1, 2, 3);
    EXPECT_EQ(xf::inflate(a, T(1)), box3<T>(-1, -1, -1, 2, 3, 4));
    EXPECT_EQ(xf::inflate(a, T(-0.5)), box3<T>(0.5, 0.5, 0.5, 0.5, 1.5, 2.5));  // flat, not empty
    EXPECT_TRUE(is_canonical_empty(xf::inflate(a, T(-0.75))));
    EXPECT_TRUE(is_canonical_empty(xf::inflate(xf::aabb<T>::empty(), T(5))));
    EXPECT_TRUE(all_nan(xf::inflate(a, nan_v<T>)));
    EXPECT_TRUE(all_nan(xf::inflate(xf::aabb<T>::empty(), nan_v<T>)));
    EXPECT_TRUE(all_infinite(xf::inflate(a, inf_v<T>)));
    EXPECT_TRUE(is_canonical_empty(xf::inflate(a, -inf_v<T>)));
    EXPECT_EQ(xf::inflate(a, T(0)), a);
}

// ==== measures ===================================================================================

TYPED_TEST(BoundsMeasures, OfAnOrdinaryBox) {
    using T = TypeParam;
    const xf::aabb<T> b = box3<T>(1, 3, -1, 2, 5, 3);
    EXPECT_EQ(xf::size(b), xf::vec3<T>(1, 2, 4));
    EXPECT_EQ(xf::half_size(b), xf::vec3<T>(0.5, 1, 2));
    EXPECT_EQ(xf::center(b), xf::vec3<T>(1.5, 4, 1));
    EXPECT_EQ(xf::volume(b), T(8));
    EXPECT_EQ(xf::surface_area(b), T(28));
    EXPECT_EQ(xf::aabb<T>::from_center_half_size(xf::center(b), xf::half_size(b)), b);
}

TYPED_TEST(BoundsMeasures, OfTheEmptyBoxAreZero) {
    using T = TypeParam;
    for (const xf::aabb<T>& e : {xf::aabb<T>::empty(), box3<T>(0, 0, 0, 1, -1, 1)}) {
        EXPECT_EQ(xf::size(e), xf::vec3<T>(0, 0, 0));
        EXPECT_EQ(xf::half_size(e), xf::vec3<T>(0, 0, 0));
        EXPECT_EQ(xf::center(e), xf::vec3<T>(0, 0, 0));
        EXPECT_EQ(xf::volume(e), T(0));
        EXPECT_EQ(xf::surface_area(e), T(0));
    }
}

TYPED_TEST(BoundsMeasures, HugeAndInfiniteBoxes) {
    using T = TypeParam;
    const T mx = std::numeric_limits<T>::max();
    const xf::aabb<T> huge = box3<T>(-mx, -mx, mx, mx, mx, mx);
    EXPECT_EQ(xf::center(huge), xf::vec3<T>(0, 0, mx));  // no overflow in (lo + hi) / 2
    EXPECT_EQ(xf::half_size(huge), xf::vec3<T>(mx, mx, 0));
    EXPECT_EQ(xf::size(huge).x, inf_v<T>);  // the true size exceeds max
    EXPECT_EQ(xf::volume(huge), T(0));
    const xf::aabb<T> all = xf::aabb<T>::infinite();
    EXPECT_EQ(xf::center(all), xf::vec3<T>(0, 0, 0));
    EXPECT_EQ(xf::volume(all), inf_v<T>);
    EXPECT_EQ(xf::surface_area(all), inf_v<T>);
    const xf::aabb<T> half_space = box3<T>(0, -inf_v<T>, -inf_v<T>, inf_v<T>, inf_v<T>, inf_v<T>);
    EXPECT_EQ(xf::center(half_space), xf::vec3<T>(inf_v<T>, 0, 0));
    const xf::aabb<T> flat_strip = box3<T>(0, -inf_v<T>, 0, 0, inf_v<T>, 1);  // zero width, infinite height
    EXPECT_EQ(xf::volume(flat_strip), T(0));                                  // not 0 * inf = NaN
    EXPECT_EQ(xf::surface_area(flat_strip), inf_v<T>);
    const xf::aabb<T> flat_line = box3<T>(0, -inf_v<T>, 0, 0, inf_v<T>, 0);
    EXPECT_EQ(xf::volume(flat_line), T(0));
    EXPECT_EQ(xf::surface_area(flat_line), T(0));
}

TYPED_TEST(BoundsMeasures, RandomBoxesAgreeWithLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(31);
    for (int trial = 0; trial < 500; ++trial) {
        const xf::aabb<T> b = random_box<xf::aabb<T>>(r);
        ld s[3], v = 1;
        for (int i = 0; i < 3; ++i) {
            s[i] = static_cast<ld>(b.hi[i]) - static_cast<ld>(b.lo[i]);
            v *= s[i];
            const ld c = (static_cast<ld>(b.hi[i]) + static_cast<ld>(b.lo[i])) / 2;
            const ld m = std::fmax(std::fabs(static_cast<ld>(b.lo[i])), std::fabs(static_cast<ld>(b.hi[i])));
            XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(xf::center(b)[i]) - c) / m, 0.5);
            XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(xf::size(b)[i]) - s[i]) / m, 1);
            XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(xf::half_size(b)[i]) - s[i] / 2) / m, 0.5);
        }
        const ld area = 2 * (s[0] * s[1] + s[1] * s[2] + s[2] * s[0]);
        if (v > 0) { XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(xf::volume(b)) - v) / v, 8); }
        if (area > 0) { XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(xf::surface_area(b)) - area) / area, 8); }
    }
}

// ==== NaN policy: NaN poisons, never dropped, never UB ==============================================

TYPED_TEST(BoundsNaN, ANanPointPoisonsItsAxis) {
    using T = TypeParam;
    const xf::aabb<T> a = box3<T>(0, 0, 0, 1, 1, 1);
    const xf::aabb<T> r = xf::expand(a, xf::vec3<T>(nan_v<T>, 2, 0.5));
    EXPECT_TRUE(std::isnan(r.lo.x) && std::isnan(r.hi.x));
    EXPECT_EQ(r.lo.y, T(0));
    EXPECT_EQ(r.hi.y, T(2));
    EXPECT_TRUE(xf::has_nan(r));
    EXPECT_FALSE(xf::is_empty(r));
    // Once NaN, always NaN: further points and merges keep it.
    EXPECT_TRUE(std::isnan(xf::expand(r, xf::vec3<T>(5, 5, 5)).lo.x));
    EXPECT_TRUE(std::isnan(xf::merge(r, a).hi.x));
    EXPECT_TRUE(std::isnan(xf::merge(a, r).hi.x));
    EXPECT_TRUE(std::isnan(xf::merge(xf::aabb<T>::empty(), r).hi.x));
    EXPECT_TRUE(std::isnan(xf::merge(r, xf::aabb<T>::empty()).hi.x));
    EXPECT_TRUE(std::isnan(xf::intersection(r, a).lo.x));
    EXPECT_TRUE(std::isnan(xf::intersection(xf::aabb<T>::empty(), r).lo.x));
    EXPECT_TRUE(std::isnan(xf::expand(xf::aabb<T>::empty(), xf::vec3<T>(0, nan_v<T>, 0)).lo.y));
    EXPECT_TRUE(std::isnan(xf::aabb<T>::from_corners({0, 0, 0}, {1, 1, nan_v<T>}).lo.z));
    EXPECT_TRUE(std::isnan(xf::aabb<T>::from_corners({0, 0, nan_v<T>}, {1, 1, 1}).hi.z));
}

TYPED_TEST(BoundsNaN, ANanBoxContainsNothingOverlapsNothingAndMeasuresNan) {
    using T = TypeParam;
    const xf::aabb<T> n = xf::expand(box3<T>(0, 0, 0, 1, 1, 1), xf::vec3<T>(0.5, nan_v<T>, 0.5));
    const xf::aabb<T> all = xf::aabb<T>::infinite();
    EXPECT_FALSE(xf::contains(n, xf::vec3<T>(0.5, 0.5, 0.5)));
    EXPECT_FALSE(xf::contains(all, n));
    EXPECT_FALSE(xf::contains(n, xf::aabb<T>::empty()));
    EXPECT_FALSE(xf::contains(n, n));
    EXPECT_FALSE(xf::overlaps(n, all));
    EXPECT_FALSE(xf::overlaps(all, n));
    EXPECT_FALSE(n == n);
    EXPECT_TRUE(n != n);
    EXPECT_TRUE(std::isnan(xf::volume(n)));
    EXPECT_TRUE(std::isnan(xf::surface_area(n)));
    EXPECT_TRUE(std::isnan(xf::center(n).y));
    EXPECT_TRUE(std::isnan(xf::size(n).y));
    EXPECT_FALSE(xf::contains(all, xf::vec3<T>(nan_v<T>, 0, 0)));
    // A NaN box stays NaN (not empty) even where another axis is inverted.
    const xf::aabb<T> mixed = box3<T>(nan_v<T>, 1, 0, 1, 0, 1);
    EXPECT_FALSE(xf::is_empty(mixed));
    EXPECT_TRUE(std::isnan(xf::volume(mixed)));
}

TYPED_TEST(BoundsNaN, FromPointsWithOneNanPoint) {
    using T = TypeParam;
    std::vector<xf::vec3<T>> pts = {{0, 0, 0}, {1, 2, 3}, {-1, nan_v<T>, 5}, {4, 4, 4}};
    const xf::aabb<T> b = xf::aabb<T>::from_points(pts.data(), pts.size());
    EXPECT_EQ(b.lo.x, T(-1));
    EXPECT_EQ(b.hi.x, T(4));
    EXPECT_TRUE(std::isnan(b.lo.y) && std::isnan(b.hi.y));
    EXPECT_EQ(b.hi.z, T(5));
    pts[0].x = nan_v<T>;  // NaN in the first point propagates too
    EXPECT_TRUE(std::isnan(xf::aabb<T>::from_points(pts.data(), pts.size()).hi.x));
}

TYPED_TEST(BoundsNaN, TransformsOfNanGiveTheAllNanBox) {
    using T = TypeParam;
    const xf::aabb<T> n = xf::expand(box3<T>(0, 0, 0, 1, 1, 1), xf::vec3<T>(nan_v<T>, 0, 0));
    const xf::mat4<T> p = xf::perspective(T(1), T(1), T(0.1), T(100));
    EXPECT_TRUE(all_nan(xf::transform_box(xf::translation(xf::vec3<T>(1, 2, 3)), n)));
    EXPECT_TRUE(all_nan(xf::project_box(p, n)));
    EXPECT_TRUE(all_nan(xf::project_box_clipped(p, n, T(0.1))));
    xf::mat4<T> m = xf::translation(xf::vec3<T>(0, 0, -5));
    m[1].z = nan_v<T>;
    const xf::aabb<T> a = box3<T>(0, 0, 0, 1, 1, 1);
    EXPECT_TRUE(std::isnan(xf::transform_box(m, a).lo.z));
    EXPECT_TRUE(all_nan(xf::project_box(p * m, a)));
    EXPECT_TRUE(all_nan(xf::project_box_clipped(p * m, a, T(0.1))));
}

// ==== transform by an affine matrix (Arvo) ===========================================================

TYPED_TEST(BoundsTransform, ArvoEqualsTheLongDoubleBoxOfTheTransformedCorners) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(41);
    ld worst = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const xf::mat4<T> m = random_affine<T>(r);
        const xf::aabb<T> b = random_box<xf::aabb<T>>(r);
        const xf::aabb<T> t = xf::transform_box(m, b);
        // A sum of 3 rounded products and a translation: within 2 eps of the sum of |terms|.
        worst = std::fmax(worst, expect_box_near(t, ref_affine_box(m, b), 2, show(b)));
    }
    std::printf("[measured] %s: transform_box vs the long double box of the 8 transformed corners, worst %.2Lf eps of sum |terms|\n",
                type_name<T>(), worst);
}

TYPED_TEST(BoundsTransform, ArvoIsTightEachFaceIsATransformedCorner) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(42);
    for (int trial = 0; trial < 2000; ++trial) {
        const xf::mat4<T> m = random_affine<T>(r);
        const xf::aabb<T> b = random_box<xf::aabb<T>>(r);
        const xf::aabb<T> t = xf::transform_box(m, b);
        std::array<xf::vec3<T>, 8> img{};
        for (int k = 0; k < 8; ++k) img[static_cast<std::size_t>(k)] = xf::transform_point(m, xf::corner(b, k));
        const xf::aabb<T> of_corners = xf::aabb<T>::from_points(img.data(), img.size());
        // Every face is bitwise the coordinate of a float corner, unless transform_point is
        // contracted (Arvo's sums are not: min and max stand between product and sum); both
        // are within 2 eps of exact.
        XT_EXPECT_EQ_UP_TO_FMA(T, t, of_corners, box_scale(ref_affine_box(m, b)), 4) << show(t);
    }
}

TYPED_TEST(BoundsTransform, ArvoContainsTheImageOfEveryPointOfTheBox) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(43);
    for (int trial = 0; trial < 300; ++trial) {
        const xf::mat4<T> m = random_affine<T>(r);
        const xf::aabb<T> b = random_box<xf::aabb<T>>(r);
        const xf::aabb<T> t = xf::transform_box(m, b);
        const lbox ref = ref_affine_box(m, b);
        for (int k = 0; k < 50; ++k) {
            xf::vec3<T> p;
            for (int i = 0; i < 3; ++i) p[i] = static_cast<T>(r.uniform(static_cast<ld>(b.lo[i]), static_cast<ld>(b.hi[i])));
            if (!xf::contains(b, p)) continue;  // rounding put it just outside
            const xf::vec3<T> q = xf::transform_point(m, p);
            if (!xt::kMayFuse) { EXPECT_TRUE(xf::contains(t, q)) << str(q) << " " << show(t); }  // monotone rounding
            const ld ql[3] = {static_cast<ld>(q.x), static_cast<ld>(q.y), static_cast<ld>(q.z)};
            EXPECT_TRUE(contains_within(t, ql, ref.scale, 1)) << str(q) << " " << show(t);
        }
    }
}

TYPED_TEST(BoundsTransform, EmptyInEmptyOut) {
    using T = TypeParam;
    xt::rng r(44);
    const xf::mat4<T> m = random_affine<T>(r);
    EXPECT_TRUE(is_canonical_empty(xf::transform_box(m, xf::aabb<T>::empty())));
    EXPECT_TRUE(is_canonical_empty(xf::transform_box(m, box3<T>(0, 0, 1, 1, 1, 0))));
    EXPECT_TRUE(is_canonical_empty(xf::transform_box(xf::mat4<T>::zero(), xf::aabb<T>::empty())));
    // A singular map flattens a box, it does not empty it.
    const xf::aabb<T> flat = xf::transform_box(xf::translate(xf::mat4<T>::zero(), xf::vec3<T>(1, 2, 3)), box3<T>(0, 0, 0, 1, 1, 1));
    EXPECT_EQ(flat, xf::aabb<T>::from_point({0, 0, 0}));
    xf::mat4<T> z = xf::mat4<T>::zero();
    z[3] = xf::vec4<T>(1, 2, 3, 1);
    EXPECT_EQ(xf::transform_box(z, box3<T>(0, 0, 0, 1, 1, 1)), xf::aabb<T>::from_point({1, 2, 3}));
}

TYPED_TEST(BoundsTransform, ExactForAxisAlignedMaps) {
    using T = TypeParam;
    const xf::aabb<T> b = box3<T>(1, 2, 3, 4, 6, 8);
    EXPECT_EQ(xf::transform_box(xf::mat4<T>::identity(), b), b);
    EXPECT_EQ(xf::transform_box(xf::translation(xf::vec3<T>(1, -2, 0.5)), b), box3<T>(2, 0, 3.5, 5, 4, 8.5));
    EXPECT_EQ(xf::transform_box(xf::scaling(xf::vec3<T>(2, -1, 0.5)), b), box3<T>(2, -6, 1.5, 8, -2, 4));
    // An exact quarter turn about z: x -> y, y -> -x.
    const xf::mat4<T> qz({0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1});
    EXPECT_EQ(xf::transform_box(qz, b), box3<T>(-6, 1, 3, -2, 4, 8));
    // A 45-degree turn of the unit cube about z: the box of a diamond, width sqrt(2).
    const xf::aabb<T> c = xf::transform_box(xf::rotation_z(xf::pi_v<T> / 4), box3<T>(0, 0, 0, 1, 1, 1));
    const ld s = std::sqrt(2.0L);
    XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(c.lo.x) + s / 2), 2);
    XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(c.hi.x) - s / 2), 2);
    XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(c.lo.y)), 2);
    XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(c.hi.y) - s), 2);
    EXPECT_EQ(c.lo.z, T(0));
    EXPECT_EQ(c.hi.z, T(1));
}

TYPED_TEST(BoundsTransform, InfiniteBoxesMapAsSets) {
    using T = TypeParam;
    const T i = inf_v<T>;
    const xf::aabb<T> half_space = box3<T>(-i, -i, 0, i, i, i);  // z >= 0
    const xf::aabb<T> moved = xf::transform_box(xf::translation(xf::vec3<T>(1, 2, 3)), half_space);
    EXPECT_EQ(moved, box3<T>(-i, -i, 3, i, i, i));  // zero entries times inf are zero, not NaN
    EXPECT_EQ(xf::transform_box(xf::scaling(xf::vec3<T>(1, 1, -2)), half_space), box3<T>(-i, -i, -i, i, i, 0));
    EXPECT_TRUE(all_infinite(xf::transform_box(xf::rotation_x(T(0.3)), xf::aabb<T>::infinite())));
    EXPECT_FALSE(xf::has_nan(xf::transform_box(xf::rotation_x(T(0.3)), half_space)));
}

TYPED_TEST(BoundsTransform, CompositionOnlyGrowsTheBox) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(45);
    for (int trial = 0; trial < 500; ++trial) {
        const xf::mat4<T> a = random_affine<T>(r);
        const xf::mat4<T> c = random_affine<T>(r);
        const xf::aabb<T> b = random_box<xf::aabb<T>>(r);
        const xf::aabb<T> once = xf::transform_box(a * c, b), twice = xf::transform_box(a, xf::transform_box(c, b));
        // Boxing after each step can only lose tightness: once lies in twice (to rounding).
        const lbox ref = ref_affine_box(a, xf::transform_box(c, b));
        for (int i = 0; i < 3; ++i) {
            const ld tol = 64 * xt::eps<T>() * ref.scale[i];
            EXPECT_LE(static_cast<ld>(twice.lo[i]), static_cast<ld>(once.lo[i]) + tol) << i;
            EXPECT_GE(static_cast<ld>(twice.hi[i]), static_cast<ld>(once.hi[i]) - tol) << i;
        }
    }
}

// ==== projective transforms ==========================================================================

TYPED_TEST(BoundsProject, InFrontIsTheTightBoxOfTheProjectedCorners) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(51);
    ld worst = 0;
    int front_cases = 0;
    for (const xf::depth_range range : {xf::depth_range::negative_one_to_one, xf::depth_range::zero_to_one}) {
        for (int trial = 0; trial < 500; ++trial) {
            const T fovy = uni<T>(r, 0.3L, 2.5L);
            const T aspect = uni<T>(r, 0.5L, 2);
            const xf::mat4<T> p = xf::perspective(fovy, aspect, T(0.1), T(100), range);
            const xf::mat4<T> view = xf::translation(xf::vec3<T>(0, 0, -60)) * xf::rotation_y(uni<T>(r, -0.5L, 0.5L));
            const xf::aabb<T> b = random_box<xf::aabb<T>>(r);  // view z in [-130, 10]: mostly in front
            const xf::mat4<T> m = p * view;
            bool front = true;
            for (int k = 0; k < 8; ++k) front = front && (m * xf::vec4<T>(xf::corner(b, k), 1)).w > T(0);
            const xf::aabb<T> got = xf::project_box(m, b);
            if (!front) continue;
            std::array<xf::vec3<T>, 8> img{};
            for (int k = 0; k < 8; ++k) img[static_cast<std::size_t>(k)] = xf::project_point(m, xf::corner(b, k));
            if (!xt::kMayFuse) { EXPECT_EQ(got, xf::aabb<T>::from_points(img.data(), img.size())) << show(got); }  // the same expression
            const lbox ref = ref_projected_box(m, b, std::numeric_limits<ld>::min());
            worst = std::fmax(worst, expect_box_near(got, ref, 4, show(b)));
            ++front_cases;
            // No corner is clipped: the same corners m (p, 1) and quotients at another call site,
            // bitwise equal unless contracted differently: 2 eps of the quotient's scale (measured
            // 1.0 with one side fully contracted, the other not).
            XT_EXPECT_EQ_UP_TO_FMA(T, xf::project_box_clipped(m, b, std::numeric_limits<T>::min()), got, box_scale(ref), 2) << show(got);
        }
    }
    EXPECT_GT(front_cases, 500);
    std::printf("[measured] %s: project_box (perspective, %d boxes in front) vs long double, worst %.2Lf eps of the terms' scale\n",
                type_name<T>(), front_cases, worst);
}

TYPED_TEST(BoundsProject, InFrontContainsTheImageOfEveryPointOfTheBox) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(52);
    const xf::mat4<T> p = xf::perspective(T(1.2), T(1.5), T(0.5), T(50));
    for (int trial = 0; trial < 200; ++trial) {
        const xf::vec3<T> c0 = uvec3<T>(r, -20, 20);
        const xf::vec3<T> c1{uni<T>(r, -20, 20), uni<T>(r, -20, 20), uni<T>(r, -40, -1)};
        const xf::aabb<T> b = xf::aabb<T>::from_corners(c0, c1);
        const xf::aabb<T> b2 = xf::aabb<T>::from_lo_hi(b.lo, {b.hi.x, b.hi.y, std::min(b.hi.z, T(-1))});
        if (xf::is_empty(b2)) continue;
        const xf::aabb<T> got = xf::project_box(p, b2);
        ASSERT_FALSE(xf::is_empty(got));
        const lbox ref = ref_projected_box(p, b2, std::numeric_limits<ld>::min());
        for (int k = 0; k < 50; ++k) {
            ld q[3];
            for (int i = 0; i < 3; ++i) q[i] = r.uniform(static_cast<ld>(b2.lo[i]), static_cast<ld>(b2.hi[i]));
            ld a[4], s[3], pr[3];
            const std::array<ld, 4> h = ref_hom(p, q, 3, a);
            ref_project(h, a, 3, h[3], pr, s);
            EXPECT_TRUE(contains_within(got, pr, ref.scale, 4)) << show(got);
        }
    }
}

TYPED_TEST(BoundsProject, WhollyBehindTheCameraIsEmpty) {
    using T = TypeParam;
    const xf::mat4<T> p = xf::perspective(T(1), T(1), T(0.1), T(100));
    const xf::aabb<T> behind = box3<T>(-1, -1, 1, 1, 1, 5);      // view z > 0: w = -z < 0
    const xf::aabb<T> to_plane = box3<T>(-1, -1, 0, 1, 1, 5);    // w in [-5, 0]: nothing with w > 0
    EXPECT_TRUE(is_canonical_empty(xf::project_box(p, behind)));
    EXPECT_TRUE(is_canonical_empty(xf::project_box(p, to_plane)));
    EXPECT_TRUE(is_canonical_empty(xf::project_box_clipped(p, behind, T(0.1))));
    EXPECT_TRUE(is_canonical_empty(xf::project_box_clipped(p, to_plane, T(0.1))));
    EXPECT_TRUE(is_canonical_empty(xf::project_box(p, xf::aabb<T>::empty())));
    EXPECT_TRUE(is_canonical_empty(xf::project_box_clipped(p, xf::aabb<T>::empty(), T(0.1))));
    // In front of the camera but nearer than w_min: clipped away entirely.
    EXPECT_TRUE(is_canonical_empty(xf::project_box_clipped(p, box3<T>(-1, -1, T(-0.05), 1, 1, T(-0.01)), T(0.1))));
}

TYPED_TEST(BoundsProject, StraddlingTheCameraPlaneIsInfiniteUnclippedAndFiniteClipped) {
    using T = TypeParam;
    for (const xf::depth_range range : {xf::depth_range::negative_one_to_one, xf::depth_range::zero_to_one}) {
        const T n = T(0.5);
        const xf::mat4<T> p = xf::perspective(T(1.2), T(1.5), n, T(100), range);
        const xf::aabb<T> b = box3<T>(-2, -1, -10, 3, 1, 4);  // from 10 in front to 4 behind the camera
        const xf::aabb<T> un = xf::project_box(p, b);
        EXPECT_TRUE(all_infinite(un)) << show(un);
        EXPECT_FALSE(xf::has_nan(un));
        const xf::aabb<T> c = xf::project_box_clipped(p, b, n);
        ASSERT_FALSE(xf::is_empty(c));
        ASSERT_FALSE(xf::has_nan(c));
        for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(c.lo[i]) && std::isfinite(c.hi[i])) << show(c);
        // The clip plane w = z_near is the near plane: its depth is the low end of the range.
        const lbox ref = ref_projected_box(p, b, static_cast<ld>(n));
        const ld near_depth = range == xf::depth_range::negative_one_to_one ? -1 : 0;
        EXPECT_LT(std::fabs(ref.lo[2] - near_depth), 1e-12L) << static_cast<double>(ref.lo[2]);
        expect_box_near(c, ref, 16, show(b));
        // The near plane's rectangle: x = 3 at w = n is x_ndc = 3 (f / aspect) / n, with
        // f / aspect the matrix entry; the crossing keeps x exactly (x is constant along z edges).
        const ld x_ndc = 3 * static_cast<ld>(p[0].x) / static_cast<ld>(n);
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(c.hi.x) - x_ndc) / x_ndc, 0.5);
    }
}

TYPED_TEST(BoundsProject, ClippedBoundsEveryPointBeyondTheClipPlane) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(53);
    const T n = T(1);
    const xf::mat4<T> p = xf::perspective(T(1), T(1.25), n, T(100));
    int clipped_cases = 0;
    ld worst = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const T ay = uni<T>(r, -0.7L, 0.7L);
        const T ax = uni<T>(r, -0.7L, 0.7L);
        const xf::mat4<T> m = p * xf::rotation_y(ay) * xf::rotation_x(ax);
        const xf::vec3<T> c0 = uvec3<T>(r, -10, 10);
        const xf::vec3<T> c1 = uvec3<T>(r, -10, 10);
        const xf::aabb<T> b = xf::aabb<T>::from_corners(c0, c1);
        const xf::aabb<T> c = xf::project_box_clipped(m, b, n);
        const lbox ref = ref_projected_box(m, b, static_cast<ld>(n));
        if (ref.empty) {
            EXPECT_TRUE(xf::is_empty(c)) << show(b) << " " << show(c);
            continue;
        }
        ++clipped_cases;
        worst = std::fmax(worst, expect_box_near(c, ref, 8, show(b)));
        for (int k = 0; k < 50; ++k) {
            ld q[3];
            for (int i = 0; i < 3; ++i) q[i] = r.uniform(static_cast<ld>(b.lo[i]), static_cast<ld>(b.hi[i]));
            ld a[4], s[3], pr[3];
            const std::array<ld, 4> h = ref_hom(m, q, 3, a);
            if (h[3] < static_cast<ld>(n)) continue;
            ref_project(h, a, 3, h[3], pr, s);
            EXPECT_TRUE(contains_within(c, pr, ref.scale, 8)) << show(c);
        }
    }
    EXPECT_GT(clipped_cases, 50);
    std::printf("[measured] %s: project_box_clipped (%d boxes) vs long double, worst %.2Lf eps of the conditioning-scaled terms\n",
                type_name<T>(), clipped_cases, worst);
}

TYPED_TEST(BoundsProject, ClippingOnlyShrinks) {
    using T = TypeParam;
    const xf::mat4<T> p = xf::perspective(T(1), T(1), T(0.1), T(100));
    const xf::aabb<T> b = box3<T>(-1, -1, -10, 1, 1, T(-0.2));  // all in front, partly nearer than w = 1
    const xf::aabb<T> un = xf::project_box(p, b), c = xf::project_box_clipped(p, b, T(1));
    EXPECT_TRUE(xf::contains(un, c)) << show(un) << " " << show(c);
    EXPECT_NE(un, c);
    EXPECT_EQ(xf::project_box_clipped(p, b, T(0.2)), un);  // nothing clipped at the nearest corner's w
}

TYPED_TEST(BoundsProject, NonPositiveOrNanWMinIsRaisedToTheSmallestNormal) {
    using T = TypeParam;
    const xf::mat4<T> p = xf::perspective(T(1), T(1), T(0.1), T(100));
    const xf::aabb<T> b = box3<T>(-1, -1, -10, 1, 1, 5);
    const xf::aabb<T> at_min = xf::project_box_clipped(p, b, std::numeric_limits<T>::min());
    EXPECT_FALSE(xf::has_nan(at_min));
    EXPECT_FALSE(xf::is_empty(at_min));
    for (const T w : {T(0), -T(0), T(-1), -inf_v<T>, nan_v<T>, std::numeric_limits<T>::denorm_min()}) {
        const xf::aabb<T> c = xf::project_box_clipped(p, b, w);
        EXPECT_EQ(c.lo, at_min.lo) << w;
        EXPECT_EQ(c.hi, at_min.hi) << w;
    }
}

TYPED_TEST(BoundsProject, AffineAndOrthographicMatricesGiveArvosBox) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(54);
    const xf::mat4<T> o = xf::orthographic(T(-10), T(10), T(-5), T(5), T(0.1), T(100));
    for (int trial = 0; trial < 500; ++trial) {
        const xf::mat4<T> m = trial % 2 ? random_affine<T>(r) : o * random_affine<T>(r);
        const xf::aabb<T> b = random_box<xf::aabb<T>>(r);
        const xf::aabb<T> p = xf::project_box(m, b), a = xf::transform_box(m, b);
        // w = 1 exactly: the same corners, the same sums, divided by 1.
        if (!xt::kMayFuse) { EXPECT_EQ(p, a) << show(p) << " " << show(a); }
        expect_box_near(p, ref_affine_box(m, b), 2, show(b));
        EXPECT_EQ(xf::project_box_clipped(m, b, T(1)), p);
        EXPECT_TRUE(is_canonical_empty(xf::project_box_clipped(m, b, T(2))));  // w = 1 < 2 everywhere
    }
}

// ==== 2D boxes ====================================================================================

TYPED_TEST(Bounds2D, BasicsPredicatesAndMeasures) {
    using T = TypeParam;
    using B = xf::aabb2<T>;
    const B a = B::from_corners({1, 0}, {0, 1});
    EXPECT_EQ(a, B::from_lo_hi({0, 0}, {1, 1}));
    EXPECT_TRUE(xf::is_empty(B()));
    EXPECT_TRUE(xf::is_empty(B::from_lo_hi({0, 1}, {1, 0})));
    EXPECT_TRUE(xf::overlaps(a, B::from_lo_hi({1, 1}, {2, 2})));  // touching corner
    EXPECT_FALSE(xf::overlaps(a, B::from_lo_hi({std::nextafter(T(1), T(2)), 0}, {2, 1})));
    EXPECT_FALSE(xf::overlaps(B(), B::infinite()));
    EXPECT_TRUE(xf::contains(a, xf::vec2<T>(1, 0.5)));
    EXPECT_TRUE(xf::contains(a, B()));
    EXPECT_TRUE(xf::contains(B::infinite(), a));
    EXPECT_EQ(xf::intersection(a, B::from_lo_hi({1, 0.5}, {3, 3})), B::from_lo_hi({1, 0.5}, {1, 1}));
    EXPECT_TRUE(is_canonical_empty(xf::intersection(a, B::from_lo_hi({2, 0}, {3, 1}))));
    EXPECT_EQ(xf::merge(a, B::from_point({-1, 3})), B::from_lo_hi({-1, 0}, {1, 3}));
    EXPECT_EQ(xf::merge(B(), a), a);
    EXPECT_EQ(xf::expand(B(), xf::vec2<T>(2, 3)), B::from_point({2, 3}));
    EXPECT_EQ(xf::inflate(a, T(1)), B::from_lo_hi({-1, -1}, {2, 2}));
    const B b = B::from_lo_hi({1, 3}, {2, 7});
    EXPECT_EQ(xf::size(b), xf::vec2<T>(1, 4));
    EXPECT_EQ(xf::half_size(b), xf::vec2<T>(0.5, 2));
    EXPECT_EQ(xf::center(b), xf::vec2<T>(1.5, 5));
    EXPECT_EQ(xf::area(b), T(4));
    EXPECT_EQ(xf::perimeter(b), T(10));
    EXPECT_EQ(xf::area(B()), T(0));
    EXPECT_EQ(xf::perimeter(B()), T(0));
    EXPECT_EQ(xf::area(B::from_lo_hi({0, -inf_v<T>}, {0, inf_v<T>})), T(0));
    EXPECT_EQ(B::from_center_half_size({1.5, 5}, {0.5, 2}), b);
    const std::array<xf::vec2<T>, 4> c = xf::corners(b);
    const xf::vec2<T> expected[4] = {{1, 3}, {2, 3}, {1, 7}, {2, 7}};
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(c[static_cast<std::size_t>(i)], expected[i]) << i;
        EXPECT_EQ(xf::corner(b, i), expected[i]) << i;
    }
    EXPECT_EQ(B::from_points(c.data(), c.size()), b);
    EXPECT_TRUE(is_canonical_empty(B::from_points(c.data(), 0)));
    EXPECT_EQ(xf::aabb2<T>(xf::aabb2<double>(b)), b);
}

TYPED_TEST(Bounds2D, NanPolicy) {
    using T = TypeParam;
    using B = xf::aabb2<T>;
    const B n = xf::expand(B::from_lo_hi({0, 0}, {1, 1}), xf::vec2<T>(nan_v<T>, 0.5));
    EXPECT_TRUE(xf::has_nan(n));
    EXPECT_FALSE(xf::is_empty(n));
    EXPECT_FALSE(xf::contains(n, xf::vec2<T>(0.5, 0.5)));
    EXPECT_FALSE(xf::overlaps(n, B::infinite()));
    EXPECT_TRUE(std::isnan(xf::area(n)));
    EXPECT_TRUE(std::isnan(xf::merge(B(), n).lo.x));
    EXPECT_TRUE(all_nan(xf::h2d::transform_box(xf::h2d::translation(xf::vec2<T>(1, 2)), n)));
    EXPECT_TRUE(all_nan(xf::h2d::project_box(xf::mat3<T>::identity(), n)));
}

TYPED_TEST(Bounds2D, ArvoEqualsTheLongDoubleBoxOfTheTransformedCornersAndIsTight) {
    using T = TypeParam;
    using B = xf::aabb2<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(61);
    for (int trial = 0; trial < 2000; ++trial) {
        const xf::mat3<T> m = random_affine_2d<T>(r);
        const B b = random_box<B>(r);
        const B t = xf::h2d::transform_box(m, b);
        expect_box_near(t, ref_affine_box(m, b), 1.5L, show(b));  // 2 products and a translation
        std::array<xf::vec2<T>, 4> img{};
        for (int k = 0; k < 4; ++k) img[static_cast<std::size_t>(k)] = xf::h2d::transform_point(m, xf::corner(b, k));
        if (!xt::kMayFuse) { EXPECT_EQ(t, B::from_points(img.data(), img.size())) << show(t); }
    }
    EXPECT_TRUE(is_canonical_empty(xf::h2d::transform_box(random_affine_2d<T>(r), B())));
    const T i = inf_v<T>;
    EXPECT_EQ(xf::h2d::transform_box(xf::h2d::translation(xf::vec2<T>(1, 2)), B::from_lo_hi({0, -i}, {i, i})),
              B::from_lo_hi({1, -i}, {i, i}));
}

TYPED_TEST(Bounds2D, ProjectiveFrontBehindStraddlingAndClipped) {
    using T = TypeParam;
    using B = xf::aabb2<T>;
    // A 2D perspective: w = 1 + x / 4 (w = 0 on the line x = -4), y' = y.
    const xf::mat3<T> m = xf::mat3<T>::from_rows({1, 0, 0}, {0, 1, 0}, {0.25, 0, 1});
    const B front = B::from_lo_hi({0, -1}, {4, 1});
    const B got = xf::h2d::project_box(m, front);
    std::array<xf::vec2<T>, 4> img{};
    for (int k = 0; k < 4; ++k) img[static_cast<std::size_t>(k)] = xf::h2d::project_point(m, xf::corner(front, k));
    EXPECT_EQ(got, B::from_points(img.data(), img.size()));
    EXPECT_EQ(got, B::from_lo_hi({0, -1}, {2, 1}));  // x / (1 + x/4): 0 -> 0, 4 -> 2; y / w in [-1, 1]
    EXPECT_EQ(xf::h2d::project_box_clipped(m, front, T(0.5)), got);
    EXPECT_TRUE(is_canonical_empty(xf::h2d::project_box(m, B::from_lo_hi({-10, -1}, {-4, 1}))));
    const B straddle = B::from_lo_hi({-8, -1}, {4, 1});
    EXPECT_TRUE(all_infinite(xf::h2d::project_box(m, straddle)));
    // Clipped at w = 1/2 (x = -2): x' = -2 / (1/2) = -4, y' = +-1 / (1/2) = +-2.
    const B c = xf::h2d::project_box_clipped(m, straddle, T(0.5));
    EXPECT_EQ(c, B::from_lo_hi({-4, -2}, {2, 2})) << show(c);
    expect_box_near(c, ref_projected_box(m, straddle, 0.5L), 8, show(straddle));
}

// ==== constexpr ===================================================================================

TYPED_TEST(BoundsConstexpr, EveryFunctionIsAConstantExpression) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    using V = xf::vec3<T>;
    constexpr B e = B::empty();
    constexpr B d{};
    constexpr B all = B::infinite();
    constexpr B a = B::from_corners(V(1, 2, 3), V(0, 0, 0));
    constexpr B f = B::from_point(V(1, 1, 1));
    constexpr B h = B::from_center_half_size(V(1, 1, 1), V(1, 2, 3));
    constexpr std::array<V, 3> pts{{V(1, 0, 0), V(0, -1, 4), V(2, 2, 2)}};
    constexpr B p = B::from_points(pts.data(), pts.size());
    static_assert(is_empty(e) && is_empty(d) && !is_empty(all) && !is_empty(f));
    static_assert(!has_nan(a) && has_nan(B::from_point(V(nan_v<T>, 0, 0))));
    static_assert(a.lo == V(0, 0, 0) && a.hi == V(1, 2, 3));
    static_assert(h.lo == V(0, -1, -2) && h.hi == V(2, 3, 4));
    static_assert(p.lo == V(0, -1, 0) && p.hi == V(2, 2, 4));
    static_assert(B::from_lo_hi(V(1, 1, 1), V(0, 0, 0)) == e);
    static_assert(contains(a, V(1, 2, 3)) && !contains(a, V(1, 2, 4)) && !contains(e, V(0, 0, 0)));
    static_assert(contains(a, f) && contains(a, e) && !contains(f, a) && contains(all, a));
    static_assert(overlaps(a, f) && !overlaps(a, e) && !overlaps(e, all));
    static_assert(overlaps(a, B::from_corners(V(1, 2, 3), V(5, 5, 5))));  // touching corner
    static_assert(merge(a, e) == a && merge(e, e) == e && merge(a, B::from_point(V(-1, 5, 0))) == B::from_lo_hi(V(-1, 0, 0), V(1, 5, 3)));
    static_assert(expand(e, V(1, 2, 3)) == B::from_point(V(1, 2, 3)) && expand(a, V(2, 0, 0)).hi == V(2, 2, 3));
    static_assert(intersection(a, h) == B::from_lo_hi(V(0, 0, 0), V(1, 2, 3)) && is_empty(intersection(a, B::from_point(V(5, 5, 5)))));
    static_assert(inflate(a, T(1)) == B::from_lo_hi(V(-1, -1, -1), V(2, 3, 4)) && is_empty(inflate(a, T(-1))));
    static_assert(center(a) == V(0.5, 1, 1.5) && center(e) == V(0, 0, 0) && center(all) == V(0, 0, 0));
    static_assert(size(a) == V(1, 2, 3) && size(e) == V(0, 0, 0) && half_size(a) == V(0.5, 1, 1.5));
    static_assert(volume(a) == T(6) && volume(e) == T(0) && volume(f) == T(0) && volume(all) == inf_v<T>);
    static_assert(surface_area(a) == T(22) && surface_area(e) == T(0));
    static_assert(corner(a, 5) == V(1, 0, 3) && corners(a)[6] == V(0, 2, 3));
    static_assert(a != f && !(a != a));
    // Arvo with constexpr builders: scale, then translate.
    constexpr xf::mat4<T> m = xf::translation(V(1, 2, 3)) * xf::scaling(V(2, -1, 1));
    static_assert(transform_box(m, a) == B::from_lo_hi(V(1, 0, 3), V(3, 2, 6)));
    static_assert(is_empty(transform_box(m, e)));
    // A frustum (constexpr) with near 1: x_ndc = x / w, w = -z.
    constexpr xf::mat4<T> fr = xf::frustum(T(-1), T(1), T(-1), T(1), T(1), T(10));
    constexpr B in_front = B::from_lo_hi(V(-1, -1, -2), V(1, 1, -1));
    static_assert(project_box(fr, in_front).lo.x == T(-1) && project_box(fr, in_front).hi.y == T(1));
    static_assert(is_empty(project_box(fr, B::from_lo_hi(V(-1, -1, 1), V(1, 1, 2)))));
    constexpr B straddle = B::from_lo_hi(V(-1, -1, -2), V(1, 1, 0.5));
    static_assert(project_box(fr, straddle) == all);
    static_assert(project_box_clipped(fr, straddle, T(1)).lo.x == T(-1) && project_box_clipped(fr, straddle, T(1)).hi.x == T(1));
    // 2D.
    using B2 = xf::aabb2<T>;
    using V2 = xf::vec2<T>;
    constexpr B2 q = B2::from_corners(V2(2, 0), V2(0, 1));
    static_assert(area(q) == T(2) && perimeter(q) == T(6) && is_empty(B2()) && corner(q, 1) == V2(2, 0));
    static_assert(xf::h2d::transform_box(xf::h2d::translation(V2(1, 1)), q) == B2::from_lo_hi(V2(1, 1), V2(3, 2)));
    static_assert(xf::h2d::project_box(xf::mat3<T>::identity(), q) == q);
    static_assert(xf::h2d::project_box_clipped(xf::mat3<T>::identity(), q, T(0.5)) == q);
    static_assert(B2::from_points(nullptr, 0) == B2() && B2::from_point(V2(1, 2)) == B2::from_corners(V2(1, 2), V2(1, 2)));
    static_assert(contains(q, V2(2, 1)) && overlaps(q, q) && merge(q, B2()) == q && intersection(q, q) == q);
    static_assert(center(q) == V2(1, 0.5) && size(q) == V2(2, 1) && half_size(q) == V2(1, 0.5) && inflate(q, T(0)) == q);
    static_assert(expand(B2(), V2(1, 1)) == B2::from_point(V2(1, 1)) && !has_nan(q) && B2::infinite() == B2::infinite());
    SUCCEED();
}
