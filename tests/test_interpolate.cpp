// Quaternion interpolation (include/xform/interpolate.hpp): slerp, slerp_long and nlerp against
// long double references of the same rounded inputs, an independent formula (Piponi's
// q0 (q0* q1)^t), the edges (t = 0 and 1, extrapolation, q1 == +-q0, zero and NaN input), and
// GLM's slerp, mix, lerp and fastMix, with GLM's `mix` NaN recorded.
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <xform/interpolate.hpp>

#include "slerp_reference.hpp"
#include "core_support.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lquat;
using xt::any_nan, xt::random_unit_quat, xt::record_glm_defect, xt::record_measured, xt::str, xt::type_name,
    xt::worst_case;

template <class T>
class Interpolate : public ::testing::Test {};
TYPED_TEST_SUITE(Interpolate, xt::Scalars, xt::ScalarNames);

// ---- long double quaternion helpers ----------------------------------------------------------

using xt::lq::add, xt::lq::sub, xt::lq::scaled, xt::lq::neg, xt::lq::dot4, xt::lq::slerp_arc_ld;


/// Piponi's form q0 (q0^-1 q1)^t in long double, an independent formula: the power of the
/// relative rotation through its angle and axis (shortest path when the relative w >= 0).
lquat slerp_power_ld(const lquat& q0, const lquat& q1, ld t) {
    const lquat r = xt::normalize(xt::conj(q0) * q1);
    const ld vn = xt::length(r.vec());
    const ld half = std::atan2(vn, r.w);  // in [0, pi]: half the angle of r, sign of w kept
    if (vn == 0) return q0;
    const xt::lvec3 axis = r.vec() / vn;
    return xt::normalize(q0) * xt::make_lquat(axis * std::sin(t * half), std::cos(t * half));
}

/// slerp and nlerp take the short path by the sign of their rounded q0 . q1, which the tests
/// recompute at their own call site to give the reference the same branch: the same expression,
/// bitwise, unless the compiler contracts the two differently (xt::kMayFuse). Then a dot within
/// the contraction difference of 0 (a sum of 4 products of sum |terms| <= 1: 2.5 eps allowed,
/// 1.5 measured with one side fully contracted) may have either sign at either site, and both
/// paths are shortest there: both references count.
template <class T>
bool branch_may_differ(const xform::quat<T>& q0, const xform::quat<T>& q1) {
    return xt::kMayFuse && static_cast<ld>(std::fabs(xform::dot(q0, q1))) <= xt::fma_tol<T>(2.5L, 1);
}

template <class T>
ld max_diff(const lquat& ref, const xform::quat<T>& q) {
    const lquat d = sub(ref, xt::to_ld(q));
    ld e = std::fmax(std::fmax(std::fabs(d.x), std::fabs(d.y)), std::fmax(std::fabs(d.z), std::fabs(d.w)));
    if (std::isnan(d.x) || std::isnan(d.y) || std::isnan(d.z) || std::isnan(d.w)) e = std::numeric_limits<ld>::quiet_NaN();
    return e;
}

/// Pairs (q0, q1) over the regimes of ALGORITHMS.md: q1 = q0 * (rotation by theta about an axis)
/// for rotation angles theta from 0 to 2 pi (beyond pi, q0 . q1 < 0: the short path flips),
/// each also with q1 negated; rounded to T. Each with a label.
template <class T>
struct pair_case {
    xform::quat<T> q0, q1;
    std::string label;
};
template <class T>
std::vector<pair_case<T>> slerp_pairs(xt::rng& r) {
    const ld pi = xt::rng::pi();
    std::vector<ld> thetas = {0,
                              static_cast<ld>(std::numeric_limits<T>::denorm_min()),
                              1e-20L,
                              1e-8L,
                              static_cast<ld>(std::sqrt(std::numeric_limits<T>::epsilon())),
                              1e-4L,
                              1e-2L,
                              0.5L,
                              1,
                              pi / 2,
                              2,
                              3};
    for (const ld d : {1e-2L, 1e-4L, 1e-6L, 1e-8L, 1e-12L}) thetas.push_back(pi - d);
    thetas.push_back(pi);
    for (const ld d : {1e-6L, 1e-2L, 1.0L}) thetas.push_back(pi + d);
    for (const ld d : {1e-2L, 1e-4L, 1e-8L}) thetas.push_back(2 * pi - d);
    std::vector<pair_case<T>> out;
    const std::vector<xt::lvec3> axes = xt::axis_regimes<T>(r, 4);
    for (const ld th : thetas)
        for (const auto& ax : axes) {
            const lquat q0 = r.unit_quat();
            const lquat q1 = q0 * xt::axis_angle_lquat(ax, th);
            const std::string lab = "theta " + str(static_cast<double>(th)) + " axis " + str(ax);
            out.push_back({xt::from_ld<T>(q0), xt::from_ld<T>(q1), lab});
            out.push_back({xt::from_ld<T>(q0), xt::from_ld<T>(neg(q1)), lab + " (q1 negated)"});
        }
    return out;
}

/// t beyond the regimes of ALGORITHMS.md (0, 1, 0.5, -0.1, 1.1): far extrapolation, where the
/// angle (t - 1/2) Omega itself carries a rounding error proportional to |t|.
template <class T>
bool far_t(T t) {
    return t < T(-0.1) || t > T(1.1);
}

template <class T>
std::vector<T> t_values() {
    return {T(0), T(1), T(0.5), T(0.25), T(0.75), T(1e-3), T(1) - T(1e-3), T(-0.1), T(1.1), T(-1), T(2)};
}

// ---- slerp: accuracy against the long double reference ----------------------------------------

TYPED_TEST(Interpolate, SlerpWithin3EpsOfTheLongDoubleSlerpInEveryRegime) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(101);
    worst_case comp, far, unit;
    for (const auto& c : slerp_pairs<T>(r)) {
        // The reference takes the same branch (flip or not) as the T computation: at q0 . q1 == 0
        // both are shortest paths, and the sign of a rounded dot decides.
        const bool flip = xform::dot(c.q0, c.q1) < T(0), either = branch_may_differ(c.q0, c.q1);
        const lquat l0 = xt::to_ld(c.q0), l1 = flip ? neg(xt::to_ld(c.q1)) : xt::to_ld(c.q1);
        for (const T t : t_values<T>()) {
            const xform::quat<T> q = xform::slerp(c.q0, c.q1, t);
            ld e = max_diff(slerp_arc_ld(l0, l1, static_cast<ld>(t)), q);
            if (either) e = std::fmin(e, max_diff(slerp_arc_ld(l0, neg(l1), static_cast<ld>(t)), q));
            (far_t(t) ? far : comp).add(e / xt::eps<T>(), [&] { return c.label + " t " + str(t); });
            if (t >= T(0) && t <= T(1))  // extrapolated results inherit the inputs' norm error, amplified
                unit.add(xt::unit_norm_error(q) / xt::eps<T>(), [&] { return c.label + " t " + str(t); });
        }
    }
    record_measured(std::string("slerp vs long double, t in [-0.1, 1.1], ") + type_name<T>() + " (" + comp.where + ")", comp.err);
    record_measured(std::string("slerp vs long double, t = -1 and 2, ") + type_name<T>() + " (" + far.where + ")", far.err);
    record_measured(std::string("slerp |1 - |q||, ") + type_name<T>() + " (" + unit.where + ")", unit.err);
    EXPECT_LE(comp.err, 3) << comp.where;
    EXPECT_LE(far.err, 5) << far.where;
    EXPECT_LE(unit.err, 2) << unit.where;
}

TYPED_TEST(Interpolate, SlerpAgreesWithPiponisPowerForm) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(102);
    worst_case w;
    for (const auto& c : slerp_pairs<T>(r)) {
        // Shortest path: the power form with the relative rotation's w made non-negative.
        const lquat l0 = xt::to_ld(c.q0);
        const lquat l1 = dot4(l0, xt::to_ld(c.q1)) < 0 ? neg(xt::to_ld(c.q1)) : xt::to_ld(c.q1);
        if (std::fabs(dot4(l0, l1)) < 1e-3L) continue;  // rotation by ~pi: either path is shortest
        for (const T t : {T(0.5), T(0.25), T(0.9), T(-0.1), T(1.1)}) {
            const lquat ref = slerp_power_ld(l0, l1, static_cast<ld>(t));
            const ld e = xt::quat_rotation_distance(ref, xform::slerp(c.q0, c.q1, t));
            w.add(e / xt::eps<T>(), [&] { return c.label + " t " + str(t); });
        }
    }
    // The power form normalizes its inputs; the slerp of rounded inputs differs from it by the
    // inputs' own non-unit rounding (about 1 eps), so the bound is wider than 3.
    EXPECT_LE(w.err, 6) << w.where;
}

TYPED_TEST(Interpolate, SlerpEndpointsAreExactAndTheShortPathFlips) {
    using T = TypeParam;
    xt::rng r(103);
    for (int i = 0; i < 200; ++i) {
        const xform::quat<T> q0 = random_unit_quat<T>(r), q1 = random_unit_quat<T>(r);
        const xform::quat<T> p = xform::dot(q0, q1) < T(0) ? -q1 : q1;
        EXPECT_EQ(xform::slerp(q0, q1, T(0)), q0);
        EXPECT_EQ(xform::slerp(q0, q1, T(1)), p);
        // The short path turns by at most pi.
        EXPECT_LE(xform::angular_distance(q0, xform::slerp(q0, q1, T(0.5))), static_cast<T>(xt::rng::pi() / 2) * (1 + 8 * std::numeric_limits<T>::epsilon()));
        EXPECT_GE(xform::dot(q0, xform::slerp(q0, q1, T(0.5))), T(0));
    }
}

TYPED_TEST(Interpolate, SlerpMovesAtConstantAngularSpeed) {
    using T = TypeParam;
    xt::rng r(104);
    for (int i = 0; i < 50; ++i) {
        const xform::quat<T> q0 = random_unit_quat<T>(r), q1 = random_unit_quat<T>(r);
        const T total = xform::angular_distance(q0, q1);
        for (const T t : {T(0.1), T(0.3), T(0.5), T(0.8), T(1.3)}) {
            const T step = xform::angular_distance(xform::slerp(q0, q1, t), xform::slerp(q0, q1, t + T(0.1)));
            EXPECT_NEAR(step, total * T(0.1), 32 * std::numeric_limits<T>::epsilon()) << t;
        }
    }
}

TYPED_TEST(Interpolate, SlerpIsNeverNanForFiniteUnitInput) {
    using T = TypeParam;
    xt::rng r(105);
    for (int i = 0; i < 100; ++i) {
        const xform::quat<T> q = random_unit_quat<T>(r);
        for (const T t : t_values<T>()) {
            EXPECT_FALSE(any_nan(xform::slerp(q, q, t)));
            EXPECT_FALSE(any_nan(xform::slerp(q, -q, t)));  // the same rotation: flips to q
            EXPECT_FALSE(any_nan(xform::slerp_long(q, -q, t)));
            EXPECT_FALSE(any_nan(xform::nlerp(q, -q, t)));
        }
        EXPECT_TRUE(xform::approx_equal(xform::slerp(q, -q, T(0.3)), q, 2));
        EXPECT_TRUE(xform::approx_equal(xform::slerp(q, q, T(0.7)), q, 2));
    }
}

TYPED_TEST(Interpolate, SlerpEdgesZeroAndNan) {
    using T = TypeParam;
    const xform::quat<T> z = xform::quat<T>::zero(), id;
    const xform::quat<T> q = xform::normalize(xform::quat<T>::from_xyzw(1, 2, 3, 4));
    for (const T t : t_values<T>()) {
        EXPECT_FALSE(any_nan(xform::slerp(z, z, t)));
        EXPECT_FALSE(any_nan(xform::slerp(z, q, t)));
        EXPECT_FALSE(any_nan(xform::slerp(q, z, t)));
        EXPECT_FALSE(any_nan(xform::slerp_long(z, q, t)));
        EXPECT_EQ(xform::nlerp(z, z, t), id);  // normalize's documented fallback
    }
    EXPECT_EQ(xform::slerp(z, z, T(0.5)), z);
    const T n = std::numeric_limits<T>::quiet_NaN();
    const xform::quat<T> qn = xform::quat<T>::from_xyzw(n, 0, 0, 1);
    EXPECT_TRUE(any_nan(xform::slerp(qn, q, T(0.5))));
    EXPECT_TRUE(any_nan(xform::slerp(q, qn, T(0.5))));
    EXPECT_TRUE(any_nan(xform::slerp_long(qn, q, T(0.5))));
    EXPECT_TRUE(any_nan(xform::nlerp(q, qn, T(0.5))));
    EXPECT_TRUE(any_nan(xform::slerp(q, q, n)));
}

TYPED_TEST(Interpolate, SlerpOfEqualNonUnitNormsKeepsTheNorm) {
    using T = TypeParam;
    xt::rng r(106);
    for (int i = 0; i < 50; ++i) {
        const xform::quat<T> q0 = random_unit_quat<T>(r) * T(3), q1 = random_unit_quat<T>(r) * T(3);
        const xform::quat<T> q = xform::slerp(q0, q1, T(0.4));
        EXPECT_NEAR(xform::norm(q), T(3), 16 * std::numeric_limits<T>::epsilon());
        EXPECT_TRUE(xform::same_rotation(q, xform::slerp(xform::normalize(q0), xform::normalize(q1), T(0.4)), 8));
    }
}

// ---- slerp_long --------------------------------------------------------------------------------

TYPED_TEST(Interpolate, SlerpLongIsSlerpWhereTheDotIsNonNegative) {
    using T = TypeParam;
    xt::rng r(107);
    for (int i = 0; i < 200; ++i) {
        const xform::quat<T> q0 = random_unit_quat<T>(r);
        xform::quat<T> q1 = random_unit_quat<T>(r);
        if (xform::dot(q0, q1) < T(0)) q1 = -q1;
        // The same code path: bitwise equal unless multiply-adds are contracted differently.
        for (const T t : t_values<T>()) EXPECT_TRUE(xform::approx_equal(xform::slerp_long(q0, q1, t), xform::slerp(q0, q1, t), 1));
    }
}

TYPED_TEST(Interpolate, SlerpLongWithin3EpsUpToTheAntipode) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(108);
    worst_case comp, far, unit;
    for (const auto& c : slerp_pairs<T>(r)) {
        const lquat l0 = xt::to_ld(c.q0), l1 = xt::to_ld(c.q1);
        for (const T t : t_values<T>()) {
            const xform::quat<T> q = xform::slerp_long(c.q0, c.q1, t);
            (far_t(t) ? far : comp).add(max_diff(slerp_arc_ld(l0, l1, static_cast<ld>(t)), q) / xt::eps<T>(),
                     [&] { return c.label + " t " + str(t); });
            if (t >= T(0) && t <= T(1))
                unit.add(xt::unit_norm_error(q) / xt::eps<T>(), [&] { return c.label + " t " + str(t); });
        }
    }
    record_measured(std::string("slerp_long vs long double, t in [-0.1, 1.1], ") + type_name<T>() + " (" + comp.where + ")", comp.err);
    record_measured(std::string("slerp_long vs long double, t = -1 and 2, ") + type_name<T>() + " (" + far.where + ")", far.err);
    record_measured(std::string("slerp_long |1 - |q||, ") + type_name<T>() + " (" + unit.where + ")", unit.err);
    EXPECT_LE(comp.err, 3) << comp.where;
    EXPECT_LE(far.err, 5) << far.where;
    EXPECT_LE(unit.err, 2) << unit.where;
}

TYPED_TEST(Interpolate, SlerpLongTakesTheLongWayRound) {
    using T = TypeParam;
    // q1 = q0 * Rz(pi/2) negated: slerp turns by +pi/2 about z, slerp_long by -(2 pi - pi/2).
    const xform::quat<T> q0;
    const T h = static_cast<T>(xt::rng::pi() / 4);
    const xform::quat<T> q1 = -xform::quat<T>(xform::vec3<T>(0, 0, std::sin(h)), std::cos(h));
    const xform::vec3<T> x = xform::vec3<T>::unit_x();
    const xform::vec3<T> s = xform::rotate(xform::slerp(q0, q1, T(0.5)), x);
    const xform::vec3<T> l = xform::rotate(xform::slerp_long(q0, q1, T(0.5)), x);
    const T c = static_cast<T>(std::sqrt(0.5L));
    EXPECT_TRUE(xform::approx_equal(s, xform::vec3<T>(c, c, 0), 4)) << s;    // +45 degrees
    EXPECT_TRUE(xform::approx_equal(l, xform::vec3<T>(-c, -c, 0), 4)) << l;  // -135 degrees
    // Exactly antipodal: a defined full turn, unit at every t, back at -q0 for t = 1.
    const xform::quat<T> qa = xform::normalize(xform::quat<T>::from_xyzw(T(0.1), T(-0.7), T(0.3), T(0.6)));
    for (const T t : t_values<T>()) EXPECT_NEAR(xform::norm(xform::slerp_long(qa, -qa, t)), T(1), 2 * std::numeric_limits<T>::epsilon());
    EXPECT_TRUE(xform::approx_equal(xform::slerp_long(qa, -qa, T(1)), -qa, 2));
    EXPECT_TRUE(xform::approx_equal(xform::slerp_long(qa, -qa, T(0)), qa, 2));
    EXPECT_NEAR(xform::dot(xform::slerp_long(qa, -qa, T(0.5)), qa), T(0), 2 * std::numeric_limits<T>::epsilon());
}

// ---- nlerp ---------------------------------------------------------------------------------------

TYPED_TEST(Interpolate, NlerpIsTheNormalizedBlendOnTheShortPath) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(109);
    worst_case comp, unit;
    for (const auto& c : slerp_pairs<T>(r)) {
        const bool flip = xform::dot(c.q0, c.q1) < T(0), either = branch_may_differ(c.q0, c.q1);
        const lquat l0 = xt::to_ld(c.q0), l1 = flip ? neg(xt::to_ld(c.q1)) : xt::to_ld(c.q1);
        for (const T t : t_values<T>()) {
            const xform::quat<T> q = xform::nlerp(c.q0, c.q1, t);
            const auto blend = [&](const lquat& p1) {
                return xt::normalize(add(scaled(l0, 1 - static_cast<ld>(t)), scaled(p1, static_cast<ld>(t))));
            };
            ld e = max_diff(blend(l1), q);
            if (either) e = std::fmin(e, max_diff(blend(neg(l1)), q));
            comp.add(e / xt::eps<T>(), [&] { return c.label + " t " + str(t); });
            unit.add(xt::unit_norm_error(q) / xt::eps<T>(), [&] { return c.label + " t " + str(t); });
        }
    }
    record_measured(std::string("nlerp vs long double, ") + type_name<T>() + " (" + comp.where + ")", comp.err);
    EXPECT_LE(comp.err, 3) << comp.where;
    EXPECT_LE(unit.err, 2) << unit.where;
}

TYPED_TEST(Interpolate, NlerpFollowsSlerpsPathAndEndpoints) {
    using T = TypeParam;
    xt::rng r(110);
    for (int i = 0; i < 100; ++i) {
        const xform::quat<T> q0 = random_unit_quat<T>(r), q1 = random_unit_quat<T>(r);
        EXPECT_TRUE(xform::approx_equal(xform::nlerp(q0, q1, T(0)), q0, 1));
        EXPECT_TRUE(xform::same_rotation(xform::nlerp(q0, q1, T(1)), q1, 4));
        // The midpoint of the same arc is the same point.
        EXPECT_TRUE(xform::approx_equal(xform::nlerp(q0, q1, T(0.5)), xform::slerp(q0, q1, T(0.5)), 6));
    }
}

// ---- GLM ------------------------------------------------------------------------------------------

TYPED_TEST(Interpolate, GlmSlerpMatchesWithinItsOwnError) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(111);
    worst_case ours, theirs;
    for (const auto& c : slerp_pairs<T>(r)) {
        const bool flip = xform::dot(c.q0, c.q1) < T(0), either = branch_may_differ(c.q0, c.q1);
        const lquat l0 = xt::to_ld(c.q0), l1 = flip ? neg(xt::to_ld(c.q1)) : xt::to_ld(c.q1);
        for (const T t : t_values<T>()) {
            const lquat ref = slerp_arc_ld(l0, l1, static_cast<ld>(t));
            const xform::quat<T> g = xform::from_glm(glm::slerp(xform::to_glm(c.q0), xform::to_glm(c.q1), t));
            const std::string where = c.label + " t " + str(t);
            // GLM sums the dot in another order: at a rounded dot of +-0 its flip may differ.
            ld eg = max_diff(ref, g);
            if (std::fabs(xform::dot(c.q0, c.q1)) <= 16 * std::numeric_limits<T>::epsilon())
                eg = std::fmin(eg, max_diff(slerp_arc_ld(l0, neg(l1), static_cast<ld>(t)), g));
            theirs.add(eg / xt::eps<T>(), [&] { return where; });
            const xform::quat<T> q = xform::slerp(c.q0, c.q1, t);
            ld e = max_diff(ref, q);
            if (either) e = std::fmin(e, max_diff(slerp_arc_ld(l0, neg(l1), static_cast<ld>(t)), q));
            ours.add(e / xt::eps<T>(), [&] { return where; });
        }
    }
    record_measured(std::string("glm::slerp vs long double, ") + type_name<T>() + " (" + theirs.where + ")", theirs.err);
    EXPECT_LE(ours.err, 3);
    EXPECT_FALSE(std::isnan(theirs.err));
    if (theirs.err > 3)
        record_glm_defect(std::string("glm::slerp accuracy, ") + type_name<T>(),
                              str(static_cast<double>(theirs.err)) + " eps at " + theirs.where);
}

TYPED_TEST(Interpolate, GlmMixIsTheLongPathAndGivesNanJustBelowMinusOne) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(112);
    // Where the dot is comfortably above -1, GLM's mix (no flip) is slerp_long.
    for (int i = 0; i < 200; ++i) {
        const xform::quat<T> q0 = random_unit_quat<T>(r), q1 = random_unit_quat<T>(r);
        if (xform::dot(q0, q1) < T(-0.9)) continue;
        const xform::quat<T> g = xform::from_glm(glm::mix(xform::to_glm(q0), xform::to_glm(q1), T(0.3)));
        EXPECT_TRUE(xform::approx_equal(g, xform::slerp_long(q0, q1, T(0.3)), 64)) << q0 << q1;
    }
    // A unit quaternion rounded to T whose |q|^2 rounds above 1: mix(q, -q) takes acos of a dot
    // below -1 and returns NaN. xform's slerp_long (and slerp) stay finite and unit.
    int found = 0;
    std::string example;
    for (int i = 0; i < 10000 && found < 20; ++i) {
        const xform::quat<T> q = random_unit_quat<T>(r);
        if (!(glm::dot(xform::to_glm(q), xform::to_glm(-q)) < T(-1))) continue;  // GLM's own dot
        const auto g = glm::mix(xform::to_glm(q), xform::to_glm(-q), T(0.5));
        EXPECT_TRUE(std::isnan(g.x) || std::isnan(g.w)) << q;
        const xform::quat<T> s = xform::slerp_long(q, -q, T(0.5));
        EXPECT_FALSE(any_nan(s));
        EXPECT_NEAR(xform::norm(s), T(1), 2 * std::numeric_limits<T>::epsilon());
        EXPECT_FALSE(any_nan(xform::slerp(q, -q, T(0.5))));
        if (found == 0) example = str(q) + ", glm::dot(q, -q) = -1 - " + str(static_cast<double>(-1 - glm::dot(xform::to_glm(q), xform::to_glm(-q))));
        ++found;
    }
    ASSERT_GT(found, 0);
    record_glm_defect(std::string("glm::mix(q, -q, 0.5) returns NaN, ") + type_name<T>(),
                          std::to_string(found) + " of the first rounded unit quaternions with dot(q, -q) < -1, e.g. " + example);
    // Just below -1 as GLM issue 901 reports: q1 = -q0 turned by a tiny angle.
    const xform::quat<T> q0 = xform::normalize(xform::quat<T>::from_xyzw(T(0.3), T(0.4), T(0.5), T(0.7)));
    EXPECT_FALSE(any_nan(xform::slerp_long(q0, -q0, T(0.25))));
}

TYPED_TEST(Interpolate, GlmLerpAndFastMixAreNlerpWithoutTheFlip) {
    using T = TypeParam;
    xt::rng r(113);
    for (int i = 0; i < 200; ++i) {
        const xform::quat<T> q0 = random_unit_quat<T>(r);
        xform::quat<T> q1 = random_unit_quat<T>(r);
        if (xform::dot(q0, q1) < T(0)) q1 = -q1;  // GLM neither flips
        const xform::quat<T> fm = xform::from_glm(glm::fastMix(xform::to_glm(q0), xform::to_glm(q1), T(0.3)));
        const xform::quat<T> lm = xform::from_glm(glm::normalize(glm::lerp(xform::to_glm(q0), xform::to_glm(q1), T(0.3))));
        EXPECT_TRUE(xform::approx_equal(fm, xform::nlerp(q0, q1, T(0.3)), 4));
        EXPECT_TRUE(xform::approx_equal(lm, xform::nlerp(q0, q1, T(0.3)), 4));
        // With the dot negative, GLM's fastMix takes the long way and xform's nlerp the short.
        const xform::quat<T> g = xform::from_glm(glm::fastMix(xform::to_glm(q0), xform::to_glm(-q1), T(0.5)));
        EXPECT_TRUE(xform::same_rotation(xform::nlerp(q0, -q1, T(0.5)), xform::nlerp(q0, q1, T(0.5)), 4));
        if (xform::dot(q0, q1) > T(0.1)) {
            EXPECT_FALSE(xform::same_rotation(g, xform::nlerp(q0, q1, T(0.5)), 1024));
        }
    }
}

TYPED_TEST(Interpolate, GlmShortMixNormError) {
    using T = TypeParam;
    // gtx/quaternion's shortMix takes sin(Omega) = sqrt(1 - d^2) from the rounded dot.
    xt::rng r(114);
    worst_case theirs, ours;
    for (const ld th : {1e-4L, 3e-4L, 1e-3L, 3e-3L, 1e-2L, 0.1L}) {
        for (int i = 0; i < 50; ++i) {
            const lquat l0 = r.unit_quat();
            const lquat l1 = l0 * xt::axis_angle_lquat(r.unit_vector(), th);
            const xform::quat<T> q0 = xt::from_ld<T>(l0), q1 = xt::from_ld<T>(l1);
            const lquat ref = slerp_arc_ld(xt::to_ld(q0), xt::to_ld(q1), 0.3L);
            const xform::quat<T> g = xform::from_glm(glm::shortMix(xform::to_glm(q0), xform::to_glm(q1), T(0.3)));
            theirs.add(max_diff(ref, g) / xt::eps<T>(), [&] { return "theta " + str(static_cast<double>(th)); });
            ours.add(max_diff(ref, xform::slerp(q0, q1, T(0.3))) / xt::eps<T>(), [&] { return "theta " + str(static_cast<double>(th)); });
        }
    }
    EXPECT_LE(ours.err, 3);
    record_measured(std::string("glm::shortMix vs long double, ") + type_name<T>() + " (" + theirs.where + ")", theirs.err);
}

// ---- constexpr-free API surface: types and overloads --------------------------------------------

TEST(InterpolateApi, AcceptsDoubleLiteralsForFloatParametersThroughTypeIdentity) {
    const xform::quatf a, b = xform::normalize(xform::quatf::from_xyzw(0, 0, 1, 1));
    const xform::quatf q = xform::slerp(a, b, 0.5);
    EXPECT_NEAR(xform::angle(q), static_cast<float>(xt::rng::pi() / 4), 4 * std::numeric_limits<float>::epsilon());
    static_assert(std::is_same_v<decltype(xform::nlerp(a, b, 0.5)), xform::quatf>);
    static_assert(std::is_same_v<decltype(xform::slerp_long(a, b, 0.5)), xform::quatf>);
}

// slerp_long between unit quaternions that are antipodal as 4-vectors up to the rounding of their
// norms (fuzz finding quat_interp-slerp-long-near-antipode): q0 + q1 is parallel to q1 - q0, the
// plane of the arc is not determined, and the result must stay unit (it was 0.34 in float and
// the zero quaternion in double) and reach q0 and q1 at the ends.
TYPED_TEST(Interpolate, SlerpLongBetweenRoundedAntipodesStaysUnit) {
    using T = TypeParam;
    const T h = std::sqrt(T(0.5));
    for (int k = -4; k <= 4; ++k) {
        const T a = std::nextafter(h, k < 0 ? T(0) : T(1)), b = k == 0 ? h : std::nextafter(std::nextafter(h, T(1)), T(1));
        const xform::quat<T> q0 = xform::quat<T>::from_xyzw(0, 0, -a, -a);
        const xform::quat<T> q1 = xform::quat<T>::from_xyzw(0, 0, b, b);
        for (const T t : {T(0), T(0.1719), T(0.25), T(0.5), T(0.75), T(1)}) {
            const xform::quat<T> q = xform::slerp_long(q0, q1, t);
            EXPECT_LE(xt::unit_norm_error(q) / xt::eps<T>(), 2) << q0 << " " << q1 << " t " << t;
        }
        const xform::quat<T> e0 = xform::slerp_long(q0, q1, T(0)), e1 = xform::slerp_long(q0, q1, T(1));
        EXPECT_LE(xt::quat_rotation_distance(xt::normalize(xt::to_ld(q0)), e0) / xt::eps<T>(), 4);
        EXPECT_LE(xt::quat_rotation_distance(xt::normalize(xt::to_ld(q1)), e1) / xt::eps<T>(), 4);
        // the midpoint of a half-turn arc is perpendicular to both ends (as 4-vectors)
        const xform::quat<T> mid = xform::slerp_long(q0, q1, T(0.5));
        EXPECT_LE(std::fabs(dot(mid, q0)), 4 * std::numeric_limits<T>::epsilon());
    }
}

} // namespace
