// Projections (include/xform/projection.hpp): perspective, infinite perspective, frustum and
// orthographic, right-handed, each depth range and order; against GLM and against the defining
// depth maps evaluated in long double.
//
// GLM mapping (GLM 0.9.9.8, ext/matrix_clip_space.inl; same column-major indexing as xform):
//   perspective(fovy, a, n, f, negative_one_to_one)  <-> glm::perspectiveRH_NO(fovy, a, n, f)
//   perspective(fovy, a, n, f, zero_to_one)          <-> glm::perspectiveRH_ZO(fovy, a, n, f)
//   perspective(..., depth_order::reversed)          <-> glm::perspectiveRH_*(fovy, a, f, n): reversed
//                                                        depth is the standard matrix with near and far swapped
//   perspective_infinite(fovy, a, n)                 <-> glm::infinitePerspectiveRH(fovy, a, n), which is _NO
//                                                        only (near -> -1, infinity -> 1); GLM 0.9.9.8 has no
//                                                        infinite _ZO and no reversed form
//   frustum(l, r, b, t, n, f, range)                 <-> glm::frustumRH_NO / frustumRH_ZO
//   orthographic(l, r, b, t, n, f, range)            <-> glm::orthoRH_NO / orthoRH_ZO
#include <array>
#include <cstdio>
#include <limits>

#include <glm/ext/matrix_clip_space.hpp>

#include "ref4.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::nan_v;
using xform::depth_order;
using xform::depth_range;

template <class T>
class Projection : public ::testing::Test {};
TYPED_TEST_SUITE(Projection, xt::Scalars, xt::ScalarNames);

constexpr std::array<depth_range, 2> ranges = {depth_range::negative_one_to_one, depth_range::zero_to_one};
constexpr std::array<depth_order, 2> orders = {depth_order::standard, depth_order::reversed};

// The NDC depth of the near and far planes for a range and order.
template <class T>
T low_end(depth_range range) {
    return range == depth_range::negative_one_to_one ? T(-1) : T(0);
}
template <class T>
T near_ndc(depth_range range, depth_order order) {
    return order == depth_order::standard ? low_end<T>(range) : T(1);
}
template <class T>
T far_ndc(depth_range range, depth_order order) {
    return order == depth_order::standard ? T(1) : low_end<T>(range);
}
const char* name(depth_range r) { return r == depth_range::negative_one_to_one ? "[-1, 1]" : "[0, 1]"; }
const char* name(depth_order o) { return o == depth_order::standard ? "standard" : "reversed"; }

// NDC of the view-space point p through m, in long double from m's rounded entries.
template <class T>
xt::lvec3 ndc_ld(const xform::mat4<T>& m, const xform::vec3<T>& p) {
    const xt::lmat4 a = xt::to_lmatn(m);
    xt::lvec4 h;
    for (int r = 0; r < 4; ++r) h[r] = a.at(r, 0) * static_cast<ld>(p.x) + a.at(r, 1) * static_cast<ld>(p.y) + a.at(r, 2) * static_cast<ld>(p.z) + a.at(r, 3);
    return {h[0] / h[3], h[1] / h[3], h[2] / h[3]};
}

struct perspective_case {
    ld fovy, aspect, n, f;
};
const perspective_case perspective_cases[] = {
    {1.0471975511965977L, 16.0L / 9, 0.1L, 1000}, {0.5L, 1, 1, 10}, {2.5L, 0.5L, 0.01L, 50}, {1.2L, 2.35L, 3, 4}};

// ---- perspective against GLM -------------------------------------------------------------------

TYPED_TEST(Projection, PerspectiveMatchesGlmPerspectiveRhNoAndZo) {
    using T = TypeParam;
    for (const auto& c : perspective_cases) {
        const T fovy = static_cast<T>(c.fovy), a = static_cast<T>(c.aspect), n = static_cast<T>(c.n), f = static_cast<T>(c.f);
        EXPECT_TRUE(xform::approx_equal(xform::perspective(fovy, a, n, f, depth_range::negative_one_to_one),
                                        xform::from_glm(glm::perspectiveRH_NO(fovy, a, n, f)), 4))
            << "near " << n << " far " << f;
        EXPECT_TRUE(xform::approx_equal(xform::perspective(fovy, a, n, f, depth_range::zero_to_one),
                                        xform::from_glm(glm::perspectiveRH_ZO(fovy, a, n, f)), 4))
            << "near " << n << " far " << f;
    }
}

// Default arguments: [-1, 1], standard order.
TYPED_TEST(Projection, PerspectiveDefaultsToNegativeOneToOneStandard) {
    using T = TypeParam;
    EXPECT_EQ(xform::perspective(T(1), T(1.5), T(0.1), T(100)),
              xform::perspective(T(1), T(1.5), T(0.1), T(100), depth_range::negative_one_to_one, depth_order::standard));
}

// Reversed [-1, 1] depth negates the z row (exact): it is GLM's matrix with near and far swapped.
TYPED_TEST(Projection, ReversedNegativeOneToOneIsGlmWithNearAndFarSwapped) {
    using T = TypeParam;
    for (const auto& c : perspective_cases) {
        const T fovy = static_cast<T>(c.fovy), a = static_cast<T>(c.aspect), n = static_cast<T>(c.n), f = static_cast<T>(c.f);
        EXPECT_TRUE(xform::approx_equal(xform::perspective(fovy, a, n, f, depth_range::negative_one_to_one, depth_order::reversed),
                                        xform::from_glm(glm::perspectiveRH_NO(fovy, a, f, n)), 4))
            << "near " << n << " far " << f;
    }
}

// ---- depth mapping ------------------------------------------------------------------------------

// Near plane to the low end (-1 or 0), far plane to 1; reversed order swaps them; both ranges.
TYPED_TEST(Projection, PerspectiveMapsNearAndFarToTheEndsOfTheRange) {
    using T = TypeParam;
    for (const auto& c : perspective_cases)
        for (const depth_range range : ranges)
            for (const depth_order order : orders) {
                const T n = static_cast<T>(c.n), f = static_cast<T>(c.f);
                const xform::mat4<T> m = xform::perspective(static_cast<T>(c.fovy), static_cast<T>(c.aspect), n, f, range, order);
                const T zn = xform::project_point(m, xform::vec3<T>(0, 0, -n)).z;
                const T zf = xform::project_point(m, xform::vec3<T>(0, 0, -f)).z;
                // The near plane's depth cancels in (m22 (-n) + m32) / n: allow f / (f - n) eps.
                const ld slack = static_cast<ld>(f) / (static_cast<ld>(f) - static_cast<ld>(n));
                XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(zn) - static_cast<ld>(near_ndc<T>(range, order))), 4 * slack + 4)
                    << name(range) << " " << name(order) << " near " << n << " far " << f;
                XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(zf) - static_cast<ld>(far_ndc<T>(range, order))), 4 * slack + 4)
                    << name(range) << " " << name(order) << " near " << n << " far " << f;
            }
}

// Depth increases with distance in the standard order and decreases when reversed.
TYPED_TEST(Projection, PerspectiveDepthIsMonotonicInDistance) {
    using T = TypeParam;
    for (const depth_range range : ranges)
        for (const depth_order order : orders) {
            const xform::mat4<T> m = xform::perspective(T(1), T(1), T(0.5), T(50), range, order);
            T prev = xform::project_point(m, xform::vec3<T>(0, 0, T(-0.5))).z;
            for (T d = T(0.75); d <= T(50); d *= T(1.5)) {
                const T z = xform::project_point(m, xform::vec3<T>(0, 0, -d)).z;
                if (order == depth_order::standard)
                    EXPECT_GT(z, prev) << name(range) << " distance " << d;
                else
                    EXPECT_LT(z, prev) << name(range) << " distance " << d;
                prev = z;
            }
        }
}

// The near-plane rectangle of half-height n tan(fovy / 2) and half-width aspect times that maps
// to x, y = +-1; so does the far-plane one.
TYPED_TEST(Projection, PerspectiveMapsTheFrustumCornersToTheNdcSquare) {
    using T = TypeParam;
    for (const auto& c : perspective_cases)
        for (const depth_range range : ranges) {
            const T n = static_cast<T>(c.n), f = static_cast<T>(c.f), fovy = static_cast<T>(c.fovy), a = static_cast<T>(c.aspect);
            const xform::mat4<T> m = xform::perspective(fovy, a, n, f, range);
            for (const T d : {n, f}) {
                const T h = d * std::tan(fovy / 2), w = h * a;
                for (const T sx : {T(-1), T(1)})
                    for (const T sy : {T(-1), T(1)}) {
                        const xform::vec3<T> q = xform::project_point(m, xform::vec3<T>(sx * w, sy * h, -d));
                        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(q.x) - static_cast<ld>(sx)), 8) << "distance " << d;
                        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(q.y) - static_cast<ld>(sy)), 8) << "distance " << d;
                    }
            }
        }
}

// Every point's NDC through xform's matrix matches the defining map in long double:
// x = f_y / aspect * x / -z, y = f_y * y / -z, z from the range's formula.
TYPED_TEST(Projection, PerspectiveNdcMatchesTheDefiningFormulaInLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(81);
    for (const depth_range range : ranges) {
        const T fovy = T(1.1), a = T(1.6), n = T(0.25), f = T(80);
        const xform::mat4<T> m = xform::perspective(fovy, a, n, f, range);
        const ld fl = static_cast<ld>(f), nl = static_cast<ld>(n), fy = 1 / std::tan(static_cast<ld>(fovy) / 2);
        for (int i = 0; i < 500; ++i) {
            const ld d = static_cast<ld>(static_cast<T>(r.uniform(nl, fl)));
            const xform::vec3<T> p(static_cast<T>(r.uniform(-d, d)), static_cast<T>(r.uniform(-d, d)), static_cast<T>(-d));
            const xform::vec3<T> q = xform::project_point(m, p);
            const ld x = fy / static_cast<ld>(a) * static_cast<ld>(p.x) / d, y = fy * static_cast<ld>(p.y) / d;
            const ld z = range == depth_range::negative_one_to_one ? (fl + nl) / (fl - nl) - 2 * fl * nl / ((fl - nl) * d)
                                                                  : fl / (fl - nl) - fl * nl / ((fl - nl) * d);
            XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(q.x) - x), 8);
            XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(q.y) - y), 8);
            XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(q.z) - z), 8 * fl / (fl - nl) * (1 + nl / d * 2));
        }
    }
}

// ---- infinite perspective ------------------------------------------------------------------------

// glm::infinitePerspectiveRH is the [-1, 1] convention: it equals perspective_infinite(..., NO),
// and takes the near plane to -1.
TYPED_TEST(Projection, InfinitePerspectiveMatchesGlmInfinitePerspectiveRhWhichIsNegativeOneToOne) {
    using T = TypeParam;
    for (const auto& c : perspective_cases) {
        const T fovy = static_cast<T>(c.fovy), a = static_cast<T>(c.aspect), n = static_cast<T>(c.n);
        const auto g = glm::infinitePerspectiveRH(fovy, a, n);
        EXPECT_TRUE(xform::approx_equal(xform::perspective_infinite(fovy, a, n, depth_range::negative_one_to_one), xform::from_glm(g), 4));
        const xform::vec3<T> gn = xform::project_point(xform::from_glm(g), xform::vec3<T>(0, 0, -n));
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(gn.z) + 1), 2);
    }
}

// Near to the low end; points far away go toward 1 (standard) or toward the low end (reversed):
// exactly 1 - 2 n / d ([-1, 1]) and 1 - n / d ([0, 1]), reversed -(1 - 2 n / d) and n / d.
TYPED_TEST(Projection, InfinitePerspectiveMapsNearToTheLowEndAndInfinityToTheHighEnd) {
    using T = TypeParam;
    const T n = T(0.1);
    const ld nl = static_cast<ld>(n);
    for (const depth_range range : ranges)
        for (const depth_order order : orders) {
            const xform::mat4<T> m = xform::perspective_infinite(T(1), T(1.5), n, range, order);
            const T zn = xform::project_point(m, xform::vec3<T>(0, 0, -n)).z;
            XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(zn) - static_cast<ld>(near_ndc<T>(range, order))), 2) << name(range) << " " << name(order);
            T prev = zn;
            for (const T d : {T(1), T(1e2), T(1e4), T(1e6), T(1e12), T(1e30)}) {
                const T z = xform::project_point(m, xform::vec3<T>(0, 0, -d)).z;
                const ld dl = static_cast<ld>(d);
                const ld s = range == depth_range::negative_one_to_one ? 1 - 2 * nl / dl : 1 - nl / dl;
                const ld ref = order == depth_order::standard ? s : (range == depth_range::negative_one_to_one ? -s : nl / dl);
                XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(z) - ref), 2) << name(range) << " " << name(order) << " distance " << d;
                if (order == depth_order::standard)
                    EXPECT_GE(z, prev) << d;
                else
                    EXPECT_LE(z, prev) << d;
                prev = z;
            }
            // And infinity itself: a point at the far end maps to the high (standard) or low end.
            const T zi = xform::project_point(m, xform::vec3<T>(0, 0, -std::numeric_limits<T>::max() / 4)).z;
            XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(zi) - static_cast<ld>(far_ndc<T>(range, order))), 1) << name(range) << " " << name(order);
        }
}

// Reversed-Z with [0, 1] keeps relative precision far away: n / d exactly, so distant depths
// that the standard order rounds to the same float stay distinct and ordered.
TYPED_TEST(Projection, ReversedInfiniteZeroToOneSeparatesDistantDepths) {
    using T = TypeParam;
    const T n = T(0.1);
    const xform::mat4<T> std_m = xform::perspective_infinite(T(1), T(1), n, depth_range::zero_to_one);
    const xform::mat4<T> rev_m = xform::perspective_infinite(T(1), T(1), n, depth_range::zero_to_one, depth_order::reversed);
    const T d1 = sizeof(T) == 4 ? T(1e5) : T(1e14), d2 = d1 * T(1.001);
    // Standard: 1 - n / d, the two depths 1e-3 n / d apart, far below the spacing of T near 1.
    const T s1 = xform::project_point(std_m, xform::vec3<T>(0, 0, -d1)).z, s2 = xform::project_point(std_m, xform::vec3<T>(0, 0, -d2)).z;
    EXPECT_LE(std::fabs(s2 - s1), std::numeric_limits<T>::epsilon());
    // Reversed: n / d, the ratio of the two depths is 1.001 to full precision.
    const T r1 = xform::project_point(rev_m, xform::vec3<T>(0, 0, -d1)).z, r2 = xform::project_point(rev_m, xform::vec3<T>(0, 0, -d2)).z;
    XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(r1) / static_cast<ld>(r2) - static_cast<ld>(d2) / static_cast<ld>(d1)), 4);
}

// perspective_infinite is the limit of perspective as far grows: entries within n / far.
TYPED_TEST(Projection, InfinitePerspectiveIsTheLimitOfPerspective) {
    using T = TypeParam;
    const T far = sizeof(T) == 4 ? T(1e7) : T(1e15);
    for (const depth_range range : ranges) {
        const xform::mat4<T> inf = xform::perspective_infinite(T(0.9), T(1.25), T(1), range);
        const xform::mat4<T> fin = xform::perspective(T(0.9), T(1.25), T(1), far, range);
        EXPECT_LE(static_cast<ld>(xform::max_abs(inf - fin)), 4 / static_cast<ld>(far) + 4 * xt::eps<T>()) << name(range);
    }
}

// ---- frustum -----------------------------------------------------------------------------------

TYPED_TEST(Projection, FrustumMatchesGlmFrustumRhNoAndZo) {
    using T = TypeParam;
    const T l = T(-0.3), r = T(0.5), b = T(-0.2), t = T(0.4), n = T(0.5), f = T(200);
    EXPECT_TRUE(xform::approx_equal(xform::frustum(l, r, b, t, n, f, depth_range::negative_one_to_one),
                                    xform::from_glm(glm::frustumRH_NO(l, r, b, t, n, f)), 2));
    EXPECT_TRUE(xform::approx_equal(xform::frustum(l, r, b, t, n, f, depth_range::zero_to_one),
                                    xform::from_glm(glm::frustumRH_ZO(l, r, b, t, n, f)), 2));
}

// An asymmetric frustum: the near rectangle's corners go to (+-1, +-1, near depth) and the far
// rectangle's (scaled by f / n) to (+-1, +-1, far depth), in every range and order.
TYPED_TEST(Projection, FrustumMapsItsCornersToTheNdcCube) {
    using T = TypeParam;
    const T l = T(-0.3), r = T(0.5), b = T(-0.2), t = T(0.4), n = T(0.5), f = T(20);
    for (const depth_range range : ranges)
        for (const depth_order order : orders) {
            const xform::mat4<T> m = xform::frustum(l, r, b, t, n, f, range, order);
            for (const T d : {n, f}) {
                const T k = d / n;
                const T expect_z = d == n ? near_ndc<T>(range, order) : far_ndc<T>(range, order);
                for (const int ix : {0, 1})
                    for (const int iy : {0, 1}) {
                        const xform::vec3<T> q = xform::project_point(m, xform::vec3<T>((ix ? r : l) * k, (iy ? t : b) * k, -d));
                        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(q.x) - (ix ? 1 : -1)), 8) << name(range) << " " << name(order);
                        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(q.y) - (iy ? 1 : -1)), 8) << name(range) << " " << name(order);
                        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(q.z) - static_cast<ld>(expect_z)), 16) << name(range) << " " << name(order) << " d " << d;
                    }
            }
        }
}

// A symmetric frustum is the perspective with the same field of view.
TYPED_TEST(Projection, SymmetricFrustumEqualsPerspective) {
    using T = TypeParam;
    const T fovy = T(0.8), a = T(1.5), n = T(0.2), f = T(30);
    const T h = n * std::tan(fovy / 2), w = h * a;
    for (const depth_range range : ranges)
        for (const depth_order order : orders)
            EXPECT_TRUE(xform::approx_equal(xform::frustum(-w, w, -h, h, n, f, range, order), xform::perspective(fovy, a, n, f, range, order), 8))
                << name(range) << " " << name(order);
}

// ---- orthographic ---------------------------------------------------------------------------------

TYPED_TEST(Projection, OrthographicMatchesGlmOrthoRhNoAndZo) {
    using T = TypeParam;
    const T l = T(-4), r = T(6), b = T(-1.5), t = T(2.5), n = T(0.5), f = T(75);
    EXPECT_TRUE(xform::approx_equal(xform::orthographic(l, r, b, t, n, f, depth_range::negative_one_to_one),
                                    xform::from_glm(glm::orthoRH_NO(l, r, b, t, n, f)), 2));
    EXPECT_TRUE(xform::approx_equal(xform::orthographic(l, r, b, t, n, f, depth_range::zero_to_one),
                                    xform::from_glm(glm::orthoRH_ZO(l, r, b, t, n, f)), 2));
    // Reversed: GLM's with near and far swapped.
    EXPECT_TRUE(xform::approx_equal(xform::orthographic(l, r, b, t, n, f, depth_range::zero_to_one, depth_order::reversed),
                                    xform::from_glm(glm::orthoRH_ZO(l, r, b, t, f, n)), 4));
    EXPECT_TRUE(xform::approx_equal(xform::orthographic(l, r, b, t, n, f, depth_range::negative_one_to_one, depth_order::reversed),
                                    xform::from_glm(glm::orthoRH_NO(l, r, b, t, f, n)), 4));
}

// The eight corners of [l, r] x [b, t] x [-f, -n] go to the corners of the NDC cube.
TYPED_TEST(Projection, OrthographicMapsTheBoxCornersToTheNdcCubeCorners) {
    using T = TypeParam;
    const T l = T(-4), r = T(6), b = T(-1.5), t = T(2.5), n = T(0.5), f = T(75);
    for (const depth_range range : ranges)
        for (const depth_order order : orders) {
            const xform::mat4<T> m = xform::orthographic(l, r, b, t, n, f, range, order);
            EXPECT_EQ(m.row(3), xform::vec4<T>(0, 0, 0, 1));
            for (int corner = 0; corner < 8; ++corner) {
                const bool hx = corner & 1, hy = corner & 2, hz = corner & 4;
                const xform::vec3<T> q = xform::project_point(m, xform::vec3<T>(hx ? r : l, hy ? t : b, hz ? -f : -n));
                const T ez = hz ? far_ndc<T>(range, order) : near_ndc<T>(range, order);
                XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(q.x) - (hx ? 1 : -1)), 4) << name(range) << " corner " << corner;
                XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(q.y) - (hy ? 1 : -1)), 4) << name(range) << " corner " << corner;
                XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(q.z) - static_cast<ld>(ez)), 4) << name(range) << " " << name(order) << " corner " << corner;
            }
        }
}

// Orthographic depth is affine in z: the box's centre goes to the middle of the range.
TYPED_TEST(Projection, OrthographicIsAffineInDepth) {
    using T = TypeParam;
    const T n = T(1), f = T(9);
    for (const depth_range range : ranges) {
        const xform::mat4<T> m = xform::orthographic(T(-1), T(1), T(-1), T(1), n, f, range);
        const T mid = (low_end<T>(range) + T(1)) / 2;
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(xform::project_point(m, xform::vec3<T>(0, 0, T(-5))).z) - static_cast<ld>(mid)), 2);
    }
}

// No <cmath>: frustum and orthographic are constexpr.
TYPED_TEST(Projection, FrustumAndOrthographicAreConstexpr) {
    using T = TypeParam;
    constexpr xform::mat4<T> o = xform::orthographic(T(-1), T(1), T(-1), T(1), T(1), T(3), depth_range::zero_to_one);
    static_assert(o[2].z == T(-0.5) && o[3].z == T(-0.5), "orthographic constexpr");
    constexpr xform::mat4<T> fr = xform::frustum(T(-1), T(1), T(-1), T(1), T(1), T(3));
    static_assert(fr[2].w == T(-1) && fr[0].x == T(1), "frustum constexpr");
    constexpr xform::mat4<T> orev = xform::orthographic(T(-1), T(1), T(-1), T(1), T(1), T(3), depth_range::zero_to_one, depth_order::reversed);
    static_assert(orev[2].z == T(0.5) && orev[3].z == T(1.5), "reversed orthographic constexpr");
    SUCCEED();
}

// ---- degenerate input: infinities or NaN, as documented ----------------------------------------

TYPED_TEST(Projection, PerspectiveWithNearEqualToFarIsNonFinite) {
    using T = TypeParam;
    for (const depth_range range : ranges)
        for (const depth_order order : orders) {
            const xform::mat4<T> m = xform::perspective(T(1), T(1), T(2), T(2), range, order);
            EXPECT_FALSE(std::isfinite(m[2].z) && std::isfinite(m[3].z)) << name(range) << " " << name(order) << m;
            const xform::vec3<T> q = xform::project_point(m, xform::vec3<T>(0, 0, -2));
            EXPECT_FALSE(std::isfinite(q.z)) << name(range) << " " << name(order);
            EXPECT_FALSE(std::isfinite(xform::frustum(T(-1), T(1), T(-1), T(1), T(2), T(2), range, order)[3].z));
        }
}
TYPED_TEST(Projection, PerspectiveWithZeroFieldOfViewOrAspectIsNonFinite) {
    using T = TypeParam;
    const xform::mat4<T> z = xform::perspective(T(0), T(1), T(1), T(10));
    EXPECT_TRUE(std::isinf(z[0].x) && std::isinf(z[1].y));
    const xform::mat4<T> a = xform::perspective(T(1), T(0), T(1), T(10));
    EXPECT_TRUE(std::isinf(a[0].x));
    EXPECT_TRUE(std::isfinite(a[1].y));
}
TYPED_TEST(Projection, OrthographicWithAnEmptyBoxIsNonFinite) {
    using T = TypeParam;
    for (const depth_range range : ranges) {
        EXPECT_FALSE(std::isfinite(xform::orthographic(T(1), T(1), T(-1), T(1), T(1), T(2), range)[0].x));
        EXPECT_FALSE(std::isfinite(xform::orthographic(T(-1), T(1), T(3), T(3), T(1), T(2), range)[1].y));
        const xform::mat4<T> m = xform::orthographic(T(-1), T(1), T(-1), T(1), T(2), T(2), range);
        EXPECT_FALSE(std::isfinite(m[2].z)) << name(range);
        EXPECT_FALSE(std::isfinite(xform::project_point(m, xform::vec3<T>(0, 0, -2)).z)) << name(range);
    }
    EXPECT_TRUE(std::isnan(xform::orthographic(T(0), T(0), T(-1), T(1), T(1), T(2))[3].x));  // -(0 + 0) / 0
}
TYPED_TEST(Projection, FrustumWithAnEmptyRectangleIsNonFinite) {
    using T = TypeParam;
    const xform::mat4<T> m = xform::frustum(T(1), T(1), T(-1), T(1), T(1), T(2));
    EXPECT_TRUE(std::isinf(m[0].x) && std::isinf(m[2].x));
}

TYPED_TEST(Projection, NanInGivesNanOut) {
    using T = TypeParam;
    const T q = nan_v<T>();
    const xform::mat4<T> pf = xform::perspective(q, T(1), T(1), T(10));
    EXPECT_TRUE(std::isnan(pf[0].x) && std::isnan(pf[1].y));
    for (const depth_range range : ranges)
        for (const depth_order order : orders) {
            const xform::mat4<T> pn = xform::perspective(T(1), T(1), q, T(10), range, order);
            EXPECT_TRUE(std::isnan(pn[2].z) || std::isnan(pn[3].z)) << name(range) << " " << name(order);
            EXPECT_TRUE(std::isnan(xform::perspective_infinite(T(1), T(1), q, range, order)[3].z)) << name(range) << " " << name(order);
            EXPECT_TRUE(std::isnan(xform::orthographic(T(-1), T(1), T(-1), T(1), T(1), q, range, order)[2].z));
            EXPECT_TRUE(std::isnan(xform::frustum(q, T(1), T(-1), T(1), T(1), T(2), range, order)[0].x));
        }
    const xform::vec3<T> p = xform::project_point(xform::perspective(T(1), T(1), T(1), T(10)), xform::vec3<T>(0, q, -2));
    EXPECT_TRUE(std::isnan(p.y));
    EXPECT_EQ(xt::count_nan(xform::perspective(T(1), q, T(1), T(10))), 1);
}

TEST(ProjectionAngles, PerspectiveTakesDegreeLiteralsOfItsOwnType) {
    using namespace xform::literals;
    // one overload: the field of view is a plain T in radians, and 60_deg / 60_degf convert
    EXPECT_EQ(xform::perspective(60_deg, 1.5, 0.1, 100.0), xform::perspective(xform::radians(60.0), 1.5, 0.1, 100.0));
    EXPECT_EQ(xform::perspective(60_degf, 1.5f, 0.1f, 100.0f), xform::perspective(xform::radians(60.0f), 1.5f, 0.1f, 100.0f));
    EXPECT_EQ(xform::perspective_infinite(90_deg, 1.0, 0.5), xform::perspective_infinite(xform::half_pi_v<double>, 1.0, 0.5));
}

} // namespace
