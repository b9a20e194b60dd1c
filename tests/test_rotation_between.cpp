// The rotation taking one direction to another (include/xform/frame.hpp: rotation_between,
// mat3_rotation_between) against a long double reference computed from the rounded inputs, in
// every regime of ../shared/ALGORITHMS.md (parallel, antiparallel, 1e-3 ... 1e-12 rad from either,
// magnitudes from denormal to near overflow, coordinate axes, zero, NaN), and against GLM's
// rotation(orig, dest) (gtx/quaternion.hpp) where GLM is right, with its defects near parallel
// and antiparallel recorded.
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <glm/gtx/quaternion.hpp>

#include <xform/frame.hpp>

#include "rotation_reference.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lmat3;
using xt::lquat;
using xt::lvec3;
using xt::inf_v, xt::nan_v, xt::type_name;

template <class T>
class RotationBetween : public ::testing::Test {};
TYPED_TEST_SUITE(RotationBetween, xt::Scalars, xt::ScalarNames);

template <class T>
bool all_nan(const xform::quat<T>& q) {
    return std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) && std::isnan(q.w);
}

// ---- long double reference and metrics -------------------------------------------------------

/// Angle between two non-zero vectors, atan2(|x y|, x . y), long double.
ld angle_between(lvec3 x, lvec3 y) { return std::atan2(xt::length(cross(x, y)), dot(x, y)); }

/// The mapping error of q for (a, b): the angle between R(q) a_hat and b_hat (R from q normalized
/// in long double, so that it measures the rotation, not |q|).
template <class T>
ld mapping_error(lvec3 a, lvec3 b, const xform::quat<T>& q) {
    return angle_between(xt::to_lmat3(xt::to_ld(q)) * a, b);
}

/// The least-angle rotation from a to b in long double (a, b not antiparallel): theta about a x b.
lquat between_ld(lvec3 a, lvec3 b) {
    const lvec3 c = cross(a, b);
    const ld s = xt::length(c);
    if (s == 0) return lquat{};
    return xt::axis_angle_lquat(c / s, std::atan2(s, dot(a, b)));
}

/// The metrics of one case, kept as the worst over a regime.
struct worst {
    ld map = 0, norm = 0, angle = 0, axis = 0;
    void add(ld m, ld n, ld a, ld x) {
        map = xt::max_nan(map, m);
        norm = xt::max_nan(norm, n);
        angle = xt::max_nan(angle, a);
        axis = xt::max_nan(axis, x);
    }
};

/// Every metric of rotation_between(a, b) for the rounded inputs a, b, asserted: mapping error and
/// |1 - |q||, the angle against atan2(|a x b|, a . b), w >= 0, and the distance to the reference
/// quaternion times cos(theta / 2) (the axis of a near-antiparallel pair is determined only to
/// eps / cos(theta / 2): every rotation by pi about an axis perpendicular to a maps a to -a).
template <class T>
void check_between(const xform::vec3<T>& a, const xform::vec3<T>& b, worst& w, ld map_bound, ld norm_bound, ld angle_bound,
                   ld axis_bound, const char* regime) {
    const xform::quat<T> q = xform::rotation_between(a, b);
    const lvec3 al = xt::to_ld(a), bl = xt::to_ld(b);
    const ld theta = angle_between(al, bl);
    const ld m = mapping_error(al, bl, q);
    const ld n = xt::unit_norm_error(q);
    const ld ang = std::fabs(xt::angle_ld(xt::to_ld(q)) - theta);
    const ld ax = xt::quat_rotation_distance(between_ld(al, bl), q) * std::cos(theta / 2);
    w.add(m, n, ang, ax);
    XT_EXPECT_EPS(T, m, map_bound) << regime << " a " << a << " b " << b << " q " << q;
    XT_EXPECT_EPS(T, n, norm_bound) << regime << " a " << a << " b " << b << " q " << q;
    XT_EXPECT_EPS(T, ang, angle_bound) << regime << " a " << a << " b " << b << " q " << q;
    XT_EXPECT_EPS(T, ax, axis_bound) << regime << " a " << a << " b " << b << " q " << q;
    EXPECT_GE(q.w, T(0)) << regime;
}

template <class T>
void print_worst(const char* what, const worst& w) {
    std::printf("[measured] %s rotation_between, %s: mapping %.2Lf eps, |1 - |q|| %.2Lf eps, angle %.2Lf eps, axis %.2Lf eps\n",
                type_name<T>(), what, w.map / xt::eps<T>(), w.norm / xt::eps<T>(), w.angle / xt::eps<T>(), w.axis / xt::eps<T>());
}

/// b at angle theta from a, both in general position (random a, random perpendicular rotation axis).
lvec3 at_angle(xt::rng& r, lvec3 a, ld theta) {
    const lvec3 p = xt::normalize(cross(a, r.unit_vector()));
    return xt::rodrigues(p, theta) * a;
}

// Bounds (in eps of T), each a little above the worst case measured over every regime below with
// GCC and Clang, -ffp-contract=off and fast with FMA (x86-64-v3), float and double, over 25 seeds:
// mapping 3.06, |1 - |q|| 1.53, angle 2.45, axis distance times cos(theta / 2) 1.67.
constexpr ld kMap = 3.5L, kNorm = 1.75L, kAngle = 2.75L, kAxis = 2;

// ---- accuracy in every regime ------------------------------------------------------------------

TYPED_TEST(RotationBetween, GenericDirectionsAndMagnitudes) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1);
    worst w;
    for (int i = 0; i < 8000; ++i) {
        const xform::vec3<T> a = xt::from_ld<T>(r.unit_vector() * std::exp(r.uniform(-7, 7)));
        const xform::vec3<T> b = xt::from_ld<T>(r.unit_vector() * std::exp(r.uniform(-7, 7)));
        check_between(a, b, w, kMap, kNorm, kAngle, kAxis, "generic");
    }
    print_worst<T>("generic", w);
}

TYPED_TEST(RotationBetween, NearParallelAndNearAntiparallel) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(2);
    const ld pi = xt::rng::pi();
    for (const ld d : {0.0L, 1e-12L, 1e-10L, 1e-8L, 1e-7L, 1e-6L, 1e-5L, 1e-4L, 1e-3L, 1e-2L, 0.5L}) {
        worst par, anti;
        for (int i = 0; i < 800; ++i) {
            const lvec3 a = r.unit_vector() * std::exp(r.uniform(-3, 3));
            const ld scale = std::exp(r.uniform(-3, 3));
            check_between(xt::from_ld<T>(a), xt::from_ld<T>(at_angle(r, a, d) * scale), par, kMap, kNorm, kAngle, kAxis, "near parallel");
            check_between(xt::from_ld<T>(a), xt::from_ld<T>(at_angle(r, a, pi - d) * scale), anti, kMap, kNorm, kAngle, kAxis,
                          "near antiparallel");
        }
        // the same angles on coordinate-aligned pairs, where float represents them exactly
        for (int i = 0; i < 3; ++i) {
            lvec3 e, f;
            e[i] = 1;
            f[(i + 1) % 3] = 1;
            for (const ld sgn : {1.0L, -1.0L}) {
                check_between(xt::from_ld<T>(e * sgn), xt::from_ld<T>(e * (sgn * std::cos(d)) + f * std::sin(d)), par, kMap, kNorm, kAngle,
                              kAxis, "near parallel, axis-aligned");
                check_between(xt::from_ld<T>(e * sgn), xt::from_ld<T>(e * (-sgn * std::cos(d)) + f * std::sin(d)), anti, kMap, kNorm,
                              kAngle, kAxis, "near antiparallel, axis-aligned");
            }
        }
        char what[64];
        std::snprintf(what, sizeof what, "%.0Le rad from parallel", d);
        print_worst<T>(what, par);
        std::snprintf(what, sizeof what, "%.0Le rad from antiparallel", d);
        print_worst<T>(what, anti);
    }
}

TYPED_TEST(RotationBetween, TinyHugeAndVeryDifferentMagnitudes) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(3);
    const ld pi = xt::rng::pi();
    const ld lo = static_cast<ld>(std::numeric_limits<T>::denorm_min()) * 1e6L;  // a few bits of mantissa left
    const ld tiny = sizeof(T) == 4 ? 1e-30L : 1e-300L, huge = sizeof(T) == 4 ? 1e30L : 1e300L;
    const ld big = static_cast<ld>(std::numeric_limits<T>::max()) / 4;
    worst w;
    for (const ld ma : {tiny, huge, 1.0L, lo, big}) {
        for (const ld mb : {tiny, huge, 1.0L, big}) {
            for (const ld theta : {0.0L, 1e-6L, 0.3L, 2.0L, pi - 1e-6L, pi}) {
                for (int i = 0; i < 100; ++i) {
                    const lvec3 u = r.unit_vector();
                    const lvec3 a = u * ma, b = at_angle(r, u, theta) * mb;
                    const xform::vec3<T> at = xt::from_ld<T>(a), bt = xt::from_ld<T>(b);
                    // a vector near the denormal floor is rounded coarsely: measure against what it is
                    check_between(at, bt, w, kMap, kNorm, kAngle, kAxis, "magnitudes");
                }
            }
        }
    }
    print_worst<T>("tiny, huge, denormal and mixed magnitudes", w);
}

// ---- edges --------------------------------------------------------------------------------------

TYPED_TEST(RotationBetween, CoordinateAxesGiveExactQuaternions) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    using Q = xform::quat<T>;
    const T h = std::sqrt(T(0.5));
    const V axes[3] = {V::unit_x(), V::unit_y(), V::unit_z()};
    for (int i = 0; i < 3; ++i) {
        for (const T si : {T(1), T(-1)}) {
            const V a = axes[i] * si;
            // parallel: the identity exactly, at any positive scale
            EXPECT_EQ(xform::rotation_between(a, a), Q());
            EXPECT_EQ(xform::rotation_between(a * T(3), a * T(0.25)), Q());
            for (int j = 0; j < 3; ++j) {
                if (j == i) continue;
                for (const T sj : {T(1), T(-1)}) {
                    const V b = axes[j] * sj;
                    // perpendicular: pi/2 about a x b, components 0 and sqrt(1/2) within 1 ulp
                    const Q q = xform::rotation_between(a * T(2), b * T(5));
                    const Q ref(cross(a, b) * h, h);
                    EXPECT_TRUE(xform::approx_equal(q, ref, 1)) << a << " -> " << b << ": " << q;
                    EXPECT_TRUE(xform::approx_equal(rotate(q, a), b, 1)) << a << " -> " << b << ": " << rotate(q, a);
                }
            }
        }
    }
    // exactly antiparallel: pi about the documented perpendicular (the coordinate axis least aligned
    // with a, first of x, y, z on ties): +-x -> +y, +-y -> +x, +-z -> +x
    EXPECT_EQ(xform::rotation_between(V(1, 0, 0), V(-1, 0, 0)), Q::from_xyzw(0, 1, 0, 0));
    EXPECT_EQ(xform::rotation_between(V(-2, 0, 0), V(3, 0, 0)), Q::from_xyzw(0, 1, 0, 0));
    EXPECT_EQ(xform::rotation_between(V(0, 1, 0), V(0, -1, 0)), Q::from_xyzw(1, 0, 0, 0));
    EXPECT_EQ(xform::rotation_between(V(0, -1, 0), V(0, 1, 0)), Q::from_xyzw(1, 0, 0, 0));
    EXPECT_EQ(xform::rotation_between(V(0, 0, 1), V(0, 0, -7)), Q::from_xyzw(1, 0, 0, 0));
    EXPECT_EQ(xform::rotation_between(V(0, 0, -1), V(0, 0, 1)), Q::from_xyzw(1, 0, 0, 0));
    EXPECT_EQ(rotate(xform::rotation_between(V(0, 0, 1), V(0, 0, -1)), V(0, 0, 1)), V(0, 0, -1));
}

TYPED_TEST(RotationBetween, ExactlyAntiparallelUsesTheDocumentedPerpendicular) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    // products of small integers are exact, so a x b is exactly zero even under FMA contraction
    const V cases[][2] = {{V(1, 1, 1), V(-2, -2, -2)}, {V(3, 1, 2), V(-6, -2, -4)}, {V(1, 2, 4), V(-1, -2, -4)},
                          {V(-4, 2, -1), V(8, -4, 2)}, {V(2, 2, 1), V(-2, -2, -1)}, {V(0, 3, 4), V(0, -3, -4)}};
    for (const auto& c : cases) {
        const xform::quat<T> q = xform::rotation_between(c[0], c[1]);
        const lvec3 ah = xt::normalize(xt::to_ld(c[0]));
        // the coordinate axis least aligned with a (first of x, y, z on ties), made perpendicular
        const ld ax = std::fabs(ah.x), ay = std::fabs(ah.y), az = std::fabs(ah.z);
        lvec3 e;
        e[(ax <= ay && ax <= az) ? 0 : (ay <= az ? 1 : 2)] = 1;
        const lvec3 axis = xt::normalize(e - ah * dot(ah, e));
        EXPECT_EQ(q.w, T(0)) << c[0];
        XT_EXPECT_EPS(T, xt::max_abs_diff(axis, q.vec()), 1) << c[0] << ": " << q;  // measured 0.57 (float), 0.89 (double)
        XT_EXPECT_EPS(T, mapping_error(xt::to_ld(c[0]), xt::to_ld(c[1]), q), kMap) << c[0];
        XT_EXPECT_EPS(T, xt::unit_norm_error(q), kNorm) << c[0];
    }
}

TYPED_TEST(RotationBetween, ZeroGivesIdentityAndNanOrInfinityGivesNan) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    using Q = xform::quat<T>;
    const T dn = std::numeric_limits<T>::denorm_min();
    EXPECT_EQ(xform::rotation_between(V(), V(1, 2, 3)), Q());
    EXPECT_EQ(xform::rotation_between(V(1, 2, 3), V()), Q());
    EXPECT_EQ(xform::rotation_between(V(), V()), Q());
    EXPECT_EQ(xform::rotation_between(V(-T(0), T(0), -T(0)), V(0, 0, 1)), Q());
    // denormal vectors are directions like any other
    const Q qd = xform::rotation_between(V(dn, 0, 0), V(0, dn, 0));
    EXPECT_TRUE(xform::approx_equal(qd, Q(V(0, 0, std::sqrt(T(0.5))), std::sqrt(T(0.5))), 1)) << qd;
    for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
        EXPECT_TRUE(all_nan(xform::rotation_between(V(bad, 0, 0), V(0, 1, 0)))) << bad;
        EXPECT_TRUE(all_nan(xform::rotation_between(V(0, 1, 0), V(1, 2, bad)))) << bad;
        EXPECT_TRUE(all_nan(xform::rotation_between(V(), V(bad, 0, 0)))) << bad;  // NaN wins over zero
        EXPECT_TRUE(all_nan(xform::rotation_between(V(1, 0, 0), V(bad, 0, 0)))) << bad;
    }
    const xform::mat3<T> mn = xform::mat3_rotation_between(V(nan_v<T>(), 0, 0), V(0, 1, 0));
    EXPECT_EQ(xform::mat3_rotation_between(V(0, 0, 2), V(0, 0, 5)), xform::mat3<T>::identity());
    EXPECT_EQ(xform::mat3_rotation_between(V(1, 0, 0), V(-1, 0, 0)), xform::mat3<T>(V(-1, 0, 0), V(0, 1, 0), V(0, 0, -1)));
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isnan(mn[c][k]));
    EXPECT_EQ(xform::mat3_rotation_between(V(), V(1, 0, 0)), xform::mat3<T>::identity());
}

TYPED_TEST(RotationBetween, ScaleFreeAndInverse) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(4);
    for (int i = 0; i < 3000; ++i) {
        const xform::vec3<T> a = xt::from_ld<T>(r.unit_vector()), b = xt::from_ld<T>(r.unit_vector() * 3);
        const xform::quat<T> q = xform::rotation_between(a, b);
        // powers of two scale every intermediate exactly: bit for bit, FMA contraction or not
        EXPECT_EQ(xform::rotation_between(a * T(4), b * T(0.125)), q);
        EXPECT_EQ(xform::rotation_between(a * T(1024), b * T(1024)), q);
        // other scales: the same rotation within the rounding of the scaled inputs
        const xform::quat<T> qs = xform::rotation_between(a * T(3.7), b * T(0.011));
        XT_EXPECT_EPS(T, xt::quat_rotation_distance(xt::to_ld(q), qs) * std::cos(xt::angle_ld(xt::to_ld(q)) / 2), 2.75L);  // measured 2.36
        // the reverse rotation is the conjugate (the axis b x a = -(a x b)), to the axis's
        // conditioning, 1 / cos(theta / 2), as against the reference: measured 1.95
        const xform::quat<T> back = xform::rotation_between(b, a);
        XT_EXPECT_EPS(T, xt::quat_rotation_distance(xt::to_ld(conjugate(q)), back) * std::cos(xt::angle_ld(xt::to_ld(q)) / 2), 2.5L);
    }
}

TYPED_TEST(RotationBetween, Mat3VersionIsTheMatrixOfTheQuaternion) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(5);
    ld worst_orth = 0, worst_map = 0;
    for (int i = 0; i < 3000; ++i) {
        const lvec3 a = xt::rounded<T>(r.unit_vector() * 2);
        const ld theta = (i % 3 == 0) ? xt::rng::pi() - std::pow(10.0L, -r.uniform(1, 12)) : r.uniform(0, xt::rng::pi());
        const lvec3 b = xt::rounded<T>(at_angle(r, a, theta));
        const xform::mat3<T> m = xform::mat3_rotation_between(xt::from_ld<T>(a), xt::from_ld<T>(b));
        // to_mat3 of the quaternion, polished: within the polish's change of it, times cos(theta / 2)
        // (near antiparallel the axis is determined to eps / cos(theta / 2) only, and FMA
        // contraction may round the two call sites differently): measured 1.94
        const xform::mat3<T> m2 = xform::to_mat3(xform::rotation_between(xt::from_ld<T>(a), xt::from_ld<T>(b)));
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_ld(m2), m) * std::cos(angle_between(a, b) / 2), 2.5L);
        const ld orth = xt::orthogonality_error(m);
        const ld map = angle_between(xt::to_ld(m) * a, b);
        worst_orth = std::fmax(worst_orth, orth);
        worst_map = std::fmax(worst_map, map);
        XT_EXPECT_EPS(T, orth, 3);       // frame.hpp's bound for every rotation it returns; measured 1.57
        XT_EXPECT_EPS(T, map, 3.25L);    // measured 2.86
    }
    std::printf("[measured] %s mat3_rotation_between: orthogonality %.2Lf eps, mapping %.2Lf eps\n", type_name<T>(),
                worst_orth / xt::eps<T>(), worst_map / xt::eps<T>());
}

// ---- against GLM --------------------------------------------------------------------------------

TYPED_TEST(RotationBetween, MatchesGlmRotationForUnitInputsAtGenericAngles) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(6);
    ld worst_diff = 0, worst_glm = 0;
    for (int i = 0; i < 4000; ++i) {
        const lvec3 u = r.unit_vector();
        const lvec3 a = xt::rounded<T>(u), b = xt::rounded<T>(at_angle(r, u, r.uniform(0.05L, 2.0L)));
        const xform::quat<T> q = xform::rotation_between(xt::from_ld<T>(a), xt::from_ld<T>(b));
        const xform::quat<T> g = xform::from_glm(glm::rotation(xform::to_glm(xt::from_ld<T>(a)), xform::to_glm(xt::from_ld<T>(b))));
        const ld diff = xt::quat_distance_up_to_sign(xt::to_ld(q), g);
        worst_diff = std::fmax(worst_diff, diff);
        worst_glm = std::fmax(worst_glm, mapping_error(a, b, g));
        XT_EXPECT_EPS(T, diff, 2.5L) << "xform and GLM differ at " << a << " -> " << b;
    }
    std::printf("[measured] %s rotation_between vs glm::rotation, unit inputs, 0.05 .. 2 rad: components %.2Lf eps; "
                "GLM mapping %.2Lf eps\n",
                type_name<T>(), worst_diff / xt::eps<T>(), worst_glm / xt::eps<T>());
}

TYPED_TEST(RotationBetween, GlmDefectJustOutsideAntiparallelIsNotAUnitRotation) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7);
    // just outside GLM's antiparallel test (cos theta < -1 + eps): 1e-7 rad in double, 1e-3 in float.
    // GLM's s = sqrt(2 (1 + cos theta)) then carries the rounding of the dot product, eps / (1 +
    // cos theta) relative: the quaternion is off unit length and its axis is not perpendicular to a.
    const ld d = sizeof(T) == 8 ? 1e-7L : 1e-3L;
    ld glm_norm = 0, glm_dist = 0, glm_map = 0, xf_norm = 0, xf_map = 0;
    for (int i = 0; i < 1000; ++i) {
        const lvec3 u = r.unit_vector();
        const lvec3 a = xt::rounded<T>(u), b = xt::rounded<T>(at_angle(r, u, xt::rng::pi() - d));
        const glm::vec<3, T, glm::defaultp> ga = xform::to_glm(xt::from_ld<T>(a)), gb = xform::to_glm(xt::from_ld<T>(b));
        const glm::qua<T, glm::defaultp> g = glm::rotation(ga, gb);
        const xform::quat<T> q = xform::rotation_between(xt::from_ld<T>(a), xt::from_ld<T>(b));
        glm_norm = std::fmax(glm_norm, xt::unit_norm_error(xform::from_glm(g)));
        glm_dist = std::fmax(glm_dist, xt::length(xt::to_ld(xform::from_glm(g * ga)) - b));           // GLM's own q * v
        glm_map = std::fmax(glm_map, mapping_error(a, b, xform::from_glm(g)));  // even once normalized
        xf_norm = std::fmax(xf_norm, xt::unit_norm_error(q));
        xf_map = std::fmax(xf_map, mapping_error(a, b, q));
        XT_EXPECT_EPS(T, mapping_error(a, b, q), kMap);
        XT_EXPECT_EPS(T, xt::unit_norm_error(q), kNorm);
        // end to end with xform's own rotate (its error, 2.4 eps, included): measured 6.5 eps
        XT_EXPECT_EPS(T, xt::length(xt::to_ld(rotate(q, xt::from_ld<T>(a))) - b), 7.5L);
    }
    std::printf("[glm defect] %s glm::rotation, %.0Le rad from antiparallel: |1 - |q|| up to %.3Lg, |q * a - b| up to %.3Lg; "
                "normalized, it maps a %.3Lg rad (%.3Lg eps) from b (xform: |1 - |q|| %.2Lf eps, mapping %.2Lf eps)\n",
                type_name<T>(), d, glm_norm, glm_dist, glm_map, glm_map / xt::eps<T>(), xf_norm / xt::eps<T>(), xf_map / xt::eps<T>());
    // measured over 1000 pairs: double |1 - |q|| up to 0.0117 and |q * a - b| up to 0.0471 (GCC with
    // FMA; 0.021 and 0.084 without FMA, 0.023 and 0.095 Clang with FMA), 2.4e-9 to 4.5e-9 rad (1e7 to
    // 2e7 eps) once normalized; float 0.095, 0.40 and 1.9e-4 rad (1.6e3 eps), every build.
    EXPECT_GT(glm_norm, 1e-3L) << "GLM's rotation defect no longer reproduces";
    EXPECT_GT(glm_dist, 1e-3L) << "GLM's rotation defect no longer reproduces";
}

TYPED_TEST(RotationBetween, GlmDefectNearParallelReturnsTheIdentity) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    // GLM returns the identity once cos theta >= 1 - eps, below theta = sqrt(2 eps): 2.1e-8 rad in
    // double, 4.9e-4 rad in float; the mapping error is then theta itself.
    const T d = sizeof(T) == 8 ? T(1e-8) : T(1e-4);
    const V a(1, 0, 0), b(std::cos(d), std::sin(d), 0);
    const glm::qua<T, glm::defaultp> g = glm::rotation(xform::to_glm(a), xform::to_glm(b));
    EXPECT_EQ(xform::from_glm(g), xform::quat<T>());
    const ld glm_map = mapping_error(xt::to_ld(a), xt::to_ld(b), xform::from_glm(g));
    EXPECT_NEAR(static_cast<double>(glm_map), static_cast<double>(d), 1e-3 * static_cast<double>(d));
    const xform::quat<T> q = xform::rotation_between(a, b);
    XT_EXPECT_EPS(T, mapping_error(xt::to_ld(a), xt::to_ld(b), q), kMap);
    const ld half = std::sin(static_cast<ld>(d) / 2);
    XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(q.z) - half) / half, 0.5L);  // full relative accuracy; measured 0.02
    std::printf("[glm defect] %s glm::rotation, %.0e rad from parallel: the identity, mapping error %.3Lg eps (xform %.2Lf eps)\n",
                type_name<T>(), static_cast<double>(d), glm_map / xt::eps<T>(), mapping_error(xt::to_ld(a), xt::to_ld(b), q) / xt::eps<T>());
}

} // namespace
