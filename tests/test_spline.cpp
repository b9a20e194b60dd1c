// Rotation splines (include/xform/spline.hpp). squad and squad_intermediate against long double
// evaluations of the same rounded inputs, their C1 joins, endpoints and sign invariance, and
// GLM's squad and intermediate (agreement where GLM is right, its defects measured). The C2
// rotation spline against an independent long double solve of its defining conditions (dense
// Newton on the acceleration-continuity equations written with J_r r'' + (d/dt J_r) r'), the
// keys interpolated, the continuity of the angular velocity and acceleration at interior keys, the
// rates against finite differences of the orientation, the reduction to the scalar natural cubic
// spline about one axis, invariance under a common rotation, sign flips, extrapolation and edges.
//
// Tolerances are in eps of the tested type, a little above the worst case measured (noted beside
// each bound) over 41 seeds (XFORM_TEST_SEED) and 4 builds: GCC and Clang 16, each with FMA
// contraction (-march=x86-64-v3) and without.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <glm/gtx/quaternion.hpp>
#include <xform/spline.hpp>

#include "slerp_reference.hpp"
#include "core_support.hpp"
#include "lie_reference.hpp"
#include "rotation_reference.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lmat3;
using xt::lquat;
using xt::lvec3;
using xt::record_glm_defect, xt::record_measured, xt::str, xt::type_name, xt::worst_case;

template <class T>
class Spline : public ::testing::Test {};
TYPED_TEST_SUITE(Spline, xt::Scalars, xt::ScalarNames);

// ---- long double quaternion helpers ----------------------------------------------------------

using xt::lq::add, xt::lq::sub, xt::lq::scaled, xt::lq::neg, xt::lq::dot4, xt::lq::slerp_arc_ld;
ld max_abs4(const lquat& a) { return std::fmax(std::fmax(std::fabs(a.x), std::fabs(a.y)), std::fmax(std::fabs(a.z), std::fabs(a.w))); }

template <class T>
ld max_diff(const lquat& ref, const xform::quat<T>& q) {
    const lquat d = sub(ref, xt::to_ld(q));
    if (std::isnan(d.x) || std::isnan(d.y) || std::isnan(d.z) || std::isnan(d.w)) return std::numeric_limits<ld>::quiet_NaN();
    return max_abs4(d);
}
ld max_abs3(lvec3 v) { return xt::max_nan(xt::max_nan(std::fabs(v.x), std::fabs(v.y)), std::fabs(v.z)); }


/// Shoemake's squad in long double from the same (rounded) inputs, with the sign alignment of
/// xform's squad decided by the same T dot products (they differ from long double ones only at a
/// dot of +-0, which the tests avoid): slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2 t (1 - t)).
template <class T>
lquat squad_ld(const xform::quat<T>& q0, const xform::quat<T>& s0, const xform::quat<T>& s1, const xform::quat<T>& q1, ld t,
               bool unit = false) {
    const xform::quat<T> p1 = xform::dot(q0, q1) < T(0) ? -q1 : q1;
    const xform::quat<T> a0 = xform::dot(q0, s0) < T(0) ? -s0 : s0;
    const xform::quat<T> a1 = xform::dot(p1, s1) < T(0) ? -s1 : s1;
    // unit: the rotations the rounded inputs stand for (normalized in long double)
    const auto in = [unit](const xform::quat<T>& q) { return unit ? xt::normalize(xt::to_ld(q)) : xt::to_ld(q); };
    const lquat a = slerp_arc_ld(in(q0), in(p1), t);
    const lquat b = slerp_arc_ld(in(a0), in(a1), t);
    return slerp_arc_ld(a, b, 2 * t * (1 - t));
}

/// Shoemake's intermediate in long double: q exp(-(log(q^-1 q_next) + log(q^-1 q_prev)) / 4) with
/// the quaternion log of unit quaternions (half the rotation vector, the short way), i.e. the
/// rotation by -(phi_next + phi_prev) / 4.
lquat intermediate_ld(const lquat& prev, const lquat& q, const lquat& next) {
    const lvec3 hn = xt::log_ld(xt::conj(q) * next) * 0.5L, hp = xt::log_ld(xt::conj(q) * prev) * 0.5L;  // quaternion logs
    const lvec3 v = (hn + hp) * -0.25L;  // the pure quaternion exponentiated
    const ld a = xt::length(v);
    const lquat e = a == 0 ? lquat{0, 0, 0, 1} : xt::make_lquat(v * (std::sin(a) / a), std::cos(a));
    return q * e;
}

/// The body-frame angular velocity 2 vec(q* dq/dt) of a long double curve by central differences
/// with one Richardson step (error O(h^4)).
template <class F>
lvec3 fd_body_rate(F curve, ld t, ld h) {
    auto d = [&](ld s) {
        const lquat qm = curve(t - s), qp = curve(t + s);
        return sub(qp, qm);
    };
    const lquat q = curve(t);
    const lquat dq = scaled(sub(scaled(d(h / 2), 8), d(h)), 1 / (6 * h));  // (4 D(h/2) - D(h)) / 3 with D(s) = d(s) / (2 s)
    return (xt::conj(q) * dq).vec() * 2.0L;
}

/// A key sequence: a random walk of rotations with steps of angle up to `max_step` about random
/// axes, rounded to T, a random sign on each key.
template <class T>
std::vector<xform::quat<T>> random_keys(xt::rng& r, std::size_t n, ld max_step, ld min_step = 0) {
    std::vector<xform::quat<T>> keys;
    lquat q = r.unit_quat();
    for (std::size_t i = 0; i < n; ++i) {
        const xform::quat<T> k = xt::from_ld<T>(q);
        keys.push_back(r.uniform() < 0.5L ? -k : k);
        q = q * xt::axis_angle_lquat(r.unit_vector(), r.uniform(min_step, max_step));
    }
    return keys;
}

// ==== squad =======================================================================================

TYPED_TEST(Spline, SquadIntermediateWithinEpsOfLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1);
    worst_case w;
    for (const ld step : {1e-6L, 1e-3L, 0.1L, 1.0L, 2.0L, 3.0L, 3.14L}) {
        for (int i = 0; i < 200; ++i) {
            const std::vector<xform::quat<T>> k = random_keys<T>(r, 3, step, step / 2);
            const xform::quat<T> s = xform::squad_intermediate(k[0], k[1], k[2]);
            const lquat ref = intermediate_ld(xt::to_ld(k[0]), xt::to_ld(k[1]), xt::to_ld(k[2]));
            w.add(max_diff(ref, s) / xt::eps<T>(), [&] { return "step " + str(static_cast<double>(step)) + " keys " + str(k[0]) + str(k[1]) + str(k[2]); });
        }
    }
    record_measured(std::string("squad_intermediate vs long double, ") + type_name<T>() + " (" + w.where + ")", w.err);
    EXPECT_LE(w.err, 2) << w.where;  // measured 1.32 (float), 1.27 (double) over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not)
}

TYPED_TEST(Spline, SquadIntermediateIgnoresNeighbourSignsAndFollowsTheKeysSign) {
    using T = TypeParam;
    xt::rng r(2);
    for (int i = 0; i < 200; ++i) {
        const std::vector<xform::quat<T>> k = random_keys<T>(r, 3, 3.0L);
        const xform::quat<T> s = xform::squad_intermediate(k[0], k[1], k[2]);
        // The same bits where the compiler cannot fuse; call sites contracted differently differ by
        // rounding (measured 0.5 eps).
        XT_EXPECT_EQ_UP_TO_FMA(T, xform::squad_intermediate(-k[0], k[1], k[2]), s, T(1), 2);
        XT_EXPECT_EQ_UP_TO_FMA(T, xform::squad_intermediate(k[0], k[1], -k[2]), s, T(1), 2);
        XT_EXPECT_EQ_UP_TO_FMA(T, xform::squad_intermediate(-k[0], k[1], -k[2]), s, T(1), 2);
        XT_EXPECT_EQ_UP_TO_FMA(T, xform::squad_intermediate(k[0], -k[1], k[2]), -s, T(1), 2);
        // Within pi/2 of the key: dot(q, s) >= cos(pi/4).
        EXPECT_GE(xform::dot(k[1], s), static_cast<T>(std::sqrt(0.5L)) * (1 - 4 * std::numeric_limits<T>::epsilon()));
    }
}

TYPED_TEST(Spline, SquadIntermediateOfEvenKeysOnAGreatCircleIsTheKey) {
    using T = TypeParam;
    xt::rng r(3);
    worst_case w;
    for (int i = 0; i < 200; ++i) {
        const lquat q = r.unit_quat();
        const lquat e = xt::axis_angle_lquat(r.unit_vector(), r.uniform(0, 3));
        const xform::quat<T> prev = xt::from_ld<T>(q * xt::conj(e)), key = xt::from_ld<T>(q), next = xt::from_ld<T>(q * e);
        w.add(max_diff(xt::to_ld(key), xform::squad_intermediate(prev, key, next)) / xt::eps<T>(), [&] { return str(key); });
        const xform::quat<T> s = xform::squad_intermediate(key, key, key);
        EXPECT_EQ(s, key);  // exp(0) is the identity exactly
    }
    record_measured(std::string("squad_intermediate of evenly spaced keys vs the key, ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 1) << w.where;  // measured 0.63 (float), 0.75 (double): the rounding of the neighbours
}

TYPED_TEST(Spline, SquadWithinEpsOfLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(4);
    worst_case w, unit;
    for (const ld step : {1e-4L, 0.1L, 1.0L, 2.0L, 2.5L}) {
        for (int i = 0; i < 100; ++i) {
            const std::vector<xform::quat<T>> k = random_keys<T>(r, 4, step, step / 4);
            const xform::quat<T> s1 = xform::squad_intermediate(k[0], k[1], k[2]), s2 = xform::squad_intermediate(k[1], k[2], k[3]);
            for (const T t : {T(0), T(0.1), T(0.25), T(0.5), T(0.7), T(0.9), T(1)}) {
                const xform::quat<T> q = xform::squad(k[1], s1, s2, k[2], t);
                const auto where = [&] { return "step " + str(static_cast<double>(step)) + " t " + str(t); };
                w.add(max_diff(squad_ld(k[1], s1, s2, k[2], static_cast<ld>(t)), q) / xt::eps<T>(), where);
                unit.add(xt::unit_norm_error(q) / xt::eps<T>(), where);
            }
        }
    }
    record_measured(std::string("squad vs long double, ") + type_name<T>() + " (" + w.where + ")", w.err);
    record_measured(std::string("squad |1 - |q||, ") + type_name<T>() + " (" + unit.where + ")", unit.err);
    // 6: the two inner slerps' 3 eps pass through the outer slerp with weights 1 - h and h (at
    // most 3), plus its own 3 (tests/support/interp_accuracy.hpp); measured 2.34 (float), 2.19
    // (double) over 41 seeds and 4 builds, 3.01 to 3.46 in the accuracy sweep
    // (GCC -O1 -ffp-contract=off; other seeds)
    EXPECT_LE(w.err, 6) << w.where;
    EXPECT_LE(unit.err, 3.5) << unit.where;  // measured 2.62 (float), 2.39 (double)
}

TYPED_TEST(Spline, SquadEndpointsAreTheKeysExactly) {
    using T = TypeParam;
    xt::rng r(5);
    for (int i = 0; i < 200; ++i) {
        const std::vector<xform::quat<T>> k = random_keys<T>(r, 4, 2.5L);
        const xform::quat<T> s1 = xform::squad_intermediate(k[0], k[1], k[2]), s2 = xform::squad_intermediate(k[1], k[2], k[3]);
        const xform::quat<T> p = xform::dot(k[1], k[2]) < T(0) ? -k[2] : k[2];
        EXPECT_EQ(xform::squad(k[1], s1, s2, k[2], T(0)), k[1]);
        EXPECT_EQ(xform::squad(k[1], s1, s2, k[2], T(1)), p);
    }
}

TYPED_TEST(Spline, SquadSignsOfTheInputsDoNotChangeTheRotation) {
    using T = TypeParam;
    xt::rng r(6);
    worst_case w;
    for (int i = 0; i < 200; ++i) {
        const std::vector<xform::quat<T>> k = random_keys<T>(r, 4, 2.5L);
        const xform::quat<T> s1 = xform::squad_intermediate(k[0], k[1], k[2]), s2 = xform::squad_intermediate(k[1], k[2], k[3]);
        for (const T t : {T(0.2), T(0.5), T(0.8)}) {
            const xform::quat<T> q = xform::squad(k[1], s1, s2, k[2], t);
            // The aligned inputs are the same bits, or all negated: the same result, bitwise where the
            // compiler cannot fuse (call sites contracted differently differ by rounding).
            XT_EXPECT_EQ_UP_TO_FMA(T, xform::squad(k[1], -s1, s2, k[2], t), q, T(1), 4);
            XT_EXPECT_EQ_UP_TO_FMA(T, xform::squad(k[1], s1, -s2, k[2], t), q, T(1), 4);
            XT_EXPECT_EQ_UP_TO_FMA(T, xform::squad(k[1], s1, s2, -k[2], t), q, T(1), 4);
            XT_EXPECT_EQ_UP_TO_FMA(T, xform::squad(k[1], -s1, -s2, -k[2], t), q, T(1), 4);
            XT_EXPECT_EQ_UP_TO_FMA(T, xform::squad(-k[1], s1, s2, k[2], t), -q, T(1), 4);
        }
    }
}

// The body-frame rate of squad at t = 0 and t = 1 from its definition: slerp(A, B, u) = A exp(u
// log(A^-1 B)) with u = 2 t (1 - t) zero at both ends and u' = +-2, so the rate is A's own,
// log(q0^-1 q1), plus 2 log(q0^-1 s0) at t = 0 and minus 2 log(q1^-1 s1) at t = 1 (the aligned
// inputs; rotation vectors of the arcs as given, all within pi/2 of the identity on the sphere).
template <class T>
lvec3 squad_rate_ld(const xform::quat<T>& q0, const xform::quat<T>& s0, const xform::quat<T>& s1, const xform::quat<T>& q1, bool at_end) {
    const xform::quat<T> p1 = xform::dot(q0, q1) < T(0) ? -q1 : q1;
    const xform::quat<T> a0 = xform::dot(q0, s0) < T(0) ? -s0 : s0;
    const xform::quat<T> a1 = xform::dot(p1, s1) < T(0) ? -s1 : s1;
    const lquat l0 = xt::to_ld(q0), l1 = xt::to_ld(p1);
    const lvec3 seg = xt::log_ld(xt::conj(l0) * l1);
    if (!at_end) return seg + xt::log_ld(xt::conj(l0) * xt::to_ld(a0)) * 2.0L;
    return seg - xt::log_ld(xt::conj(l1) * xt::to_ld(a1)) * 2.0L;
}

TYPED_TEST(Spline, SquadThroughIntermediatesIsC1AtTheKeys) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7);
    worst_case jump, formula, predicted;
    for (int trial = 0; trial < 100; ++trial) {
        const std::vector<xform::quat<T>> k = random_keys<T>(r, 5, 2.0L, 0.2L);
        std::vector<xform::quat<T>> s(5);
        for (std::size_t i = 1; i + 1 < 5; ++i) s[i] = xform::squad_intermediate(k[i - 1], k[i], k[i + 1]);
        s[0] = k[0];
        s[4] = k[4];
        for (std::size_t i = 1; i + 1 < 5; ++i) {
            // Left segment (k[i-1], k[i]) at t = 1, right segment (k[i], k[i+1]) at t = 0, both in the
            // body frame of k[i] (the left one's end is the aligned k[i]: the same rotation).
            const lvec3 left = squad_rate_ld(k[i - 1], s[i - 1], s[i], k[i], true);
            const lvec3 right = squad_rate_ld(k[i], s[i], s[i + 1], k[i + 1], false);
            // Absolute, in rad per unit of t (the rates here are 0.2 to 2): the rounding of s[i], about
            // 1 eps rad, enters the two sides with opposite signs, times 2 each.
            jump.add(max_abs3(left - right) / xt::eps<T>(), [&] { return "key " + std::to_string(i); });
            // The rate is the mean of the adjacent rotation vectors.
            const lvec3 mean = (xt::log_ld(xt::conj(xt::to_ld(k[i - 1])) * xt::to_ld(k[i])) +
                                xt::log_ld(xt::conj(xt::to_ld(k[i])) * xt::to_ld(k[i + 1]))) * 0.5L;
            predicted.add(max_abs3(right - mean) / xt::eps<T>(), [&] { return "key " + std::to_string(i); });
        }
        // The endpoint-rate formula against central differences of the long double squad (which
        // extends smoothly beyond [0, 1]) of the unit inputs (the rounded ones are within eps of unit,
        // off the formula's A exp(u log(A^-1 B)) by that much); truncation about 1e-13 with h = 1e-3.
        for (std::size_t i = 0; i + 1 < 5; ++i) {
            const auto curve = [&](ld t) { return squad_ld(k[i], s[i], s[i + 1], k[i + 1], t, true); };
            const lvec3 f0 = fd_body_rate(curve, 0, 1e-3L);
            const lvec3 f1 = fd_body_rate(curve, 1, 1e-3L);
            formula.add(std::fmax(max_abs3(f0 - squad_rate_ld(k[i], s[i], s[i + 1], k[i + 1], false)),
                                  max_abs3(f1 - squad_rate_ld(k[i], s[i], s[i + 1], k[i + 1], true))),
                        [&] { return "segment " + std::to_string(i); });
        }
    }
    record_measured(std::string("squad rate jump at keys, rad per unit t, ") + type_name<T>() + " (" + jump.where + ")", jump.err);
    std::printf("[measured] squad endpoint-rate formula vs differences: %.3Lg rad per unit t\n", formula.err);
    record_measured(std::string("squad rate vs mean of adjacent rotation vectors, ") + type_name<T>(), predicted.err);
    // measured over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not): 8.4 (float), 8.0 (double); 4.2, 4.0; 7.3e-13 rad per unit t
    EXPECT_LE(jump.err, 11) << jump.where;
    EXPECT_LE(predicted.err, 6) << predicted.where;
    EXPECT_LE(formula.err, 2e-12L) << formula.where;
}

TYPED_TEST(Spline, SquadWithEndIntermediatesEqualToTheKeysStartsAtTheSegmentRate) {
    using T = TypeParam;
    xt::rng r(8);
    worst_case w;
    for (int i = 0; i < 50; ++i) {
        const std::vector<xform::quat<T>> k = random_keys<T>(r, 3, 2.0L, 0.2L);
        const xform::quat<T> s1 = xform::squad_intermediate(k[0], k[1], k[2]);
        const lvec3 seg = xt::log_ld(xt::conj(xt::to_ld(k[0])) * xt::to_ld(xform::dot(k[0], k[1]) < T(0) ? -k[1] : k[1]));
        const lvec3 rate = squad_rate_ld(k[0], k[0], s1, k[1], false);
        EXPECT_LE(max_abs3(rate - seg) / xt::eps<T>(), 1e-6L);  // s0 == q0 exactly: no offset, the same log
        // The key repeated as the phantom neighbour starts at half the rate (absolute, rad per unit t).
        const xform::quat<T> s0 = xform::squad_intermediate(k[0], k[0], k[1]);
        const lvec3 half = squad_rate_ld(k[0], s0, s1, k[1], false);
        w.add(max_abs3(half - seg * 0.5L) / xt::eps<T>(), [&] { return str(k[0]); });
    }
    record_measured(std::string("squad start rate with the key repeated vs half the segment rate, ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 4.5) << w.where;  // measured 3.5 (float), 3.6 (double) over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not), rad per unit t
}

TYPED_TEST(Spline, SquadEdgesNanAndHold) {
    using T = TypeParam;
    const T n = std::numeric_limits<T>::quiet_NaN();
    const xform::quat<T> q = xform::normalize(xform::quat<T>::from_xyzw(T(0.1), T(-0.7), T(0.3), T(0.6)));
    const xform::quat<T> qn = xform::quat<T>::from_xyzw(n, 0, 0, 1);
    EXPECT_TRUE(xt::any_nan(xform::squad_intermediate(qn, q, q)));
    EXPECT_TRUE(xt::any_nan(xform::squad_intermediate(q, qn, q)));
    EXPECT_TRUE(xt::any_nan(xform::squad(q, q, qn, q, T(0.5))));
    EXPECT_TRUE(xt::any_nan(xform::squad(q, q, q, q, n)));
    // A held key stored with both signs: the rotation stays put, never NaN.
    const xform::quat<T> s = xform::squad_intermediate(q, q, -q);
    EXPECT_EQ(s, q);
    for (const T t : {T(0), T(0.3), T(0.5), T(1)}) {
        const xform::quat<T> h = xform::squad(q, s, xform::squad_intermediate(q, -q, q), -q, t);
        EXPECT_LE(xt::quat_rotation_distance(xt::to_ld(q), h) / xt::eps<T>(), 2) << t;
    }
}

// ---- squad against GLM ---------------------------------------------------------------------------

template <class T>
xform::quat<T> glm_intermediate(const xform::quat<T>& a, const xform::quat<T>& b, const xform::quat<T>& c) {
    return xform::from_glm(glm::intermediate(xform::to_glm(a), xform::to_glm(b), xform::to_glm(c)));
}
template <class T>
xform::quat<T> glm_squad(const xform::quat<T>& q0, const xform::quat<T>& s0, const xform::quat<T>& s1, const xform::quat<T>& q1, T t) {
    // GLM's argument order: squad(q1, q2, s1, s2, h).
    return xform::from_glm(glm::squad(xform::to_glm(q0), xform::to_glm(q1), xform::to_glm(s0), xform::to_glm(s1), t));
}

/// Keys with positive consecutive dots (GLM neither aligns signs), steps of 1e-3 to `max_step` rad.
template <class T>
std::vector<xform::quat<T>> aligned_keys(xt::rng& r, std::size_t n, ld max_step) {
    std::vector<xform::quat<T>> k = random_keys<T>(r, n, max_step, 1e-3L);
    for (std::size_t i = 0; i < n; ++i)
        if (i == 0 ? k[0].w < T(0) : xform::dot(k[i - 1], k[i]) < T(0)) k[i] = -k[i];
    return k;
}

TYPED_TEST(Spline, GlmIntermediateAgreesWhereTheNeighboursAreAligned) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(20);
    worst_case theirs, ours;
    for (int i = 0; i < 500; ++i) {
        const std::vector<xform::quat<T>> k = aligned_keys<T>(r, 3, 2.5L);
        const lquat ref = intermediate_ld(xt::to_ld(k[0]), xt::to_ld(k[1]), xt::to_ld(k[2]));
        theirs.add(max_diff(ref, glm_intermediate(k[0], k[1], k[2])) / xt::eps<T>(), [&] { return str(k[1]); });
        ours.add(max_diff(ref, xform::squad_intermediate(k[0], k[1], k[2])) / xt::eps<T>(), [&] { return str(k[1]); });
    }
    record_measured(std::string("glm::intermediate vs long double, aligned neighbours, ") + type_name<T>() + " (" + theirs.where + ")", theirs.err);
    EXPECT_LE(ours.err, 2);
    EXPECT_LE(theirs.err, 2) << theirs.where;  // measured 1.18 (float), 1.19 (double) over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not): GLM is right here
}

TYPED_TEST(Spline, GlmIntermediateTakesTheLongWayForANegatedNeighbour) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(21);
    worst_case theirs;
    ld least = std::numeric_limits<ld>::infinity();
    for (int i = 0; i < 200; ++i) {
        const std::vector<xform::quat<T>> k = aligned_keys<T>(r, 3, 1.0L);
        const lquat ref = intermediate_ld(xt::to_ld(k[0]), xt::to_ld(k[1]), xt::to_ld(k[2]));
        // The same rotations with next stored negated: xform gives the same bits; GLM's log of
        // next * curr^-1 (w < 0) is the long way round (more than pi), and its intermediate moves.
        XT_EXPECT_EQ_UP_TO_FMA(T, xform::squad_intermediate(k[0], k[1], -k[2]), xform::squad_intermediate(k[0], k[1], k[2]), T(1), 2);
        const ld e = xt::quat_rotation_distance(ref, glm_intermediate(k[0], k[1], -k[2]));
        theirs.add(e, [&] { return str(k[1]); });
        least = std::fmin(least, e);
    }
    EXPECT_GT(least, 0.5L);  // measured: at least 0.79 rad off
    record_glm_defect(std::string("glm::intermediate(prev, curr, -next): no short-path flip, ") + type_name<T>(),
                      "the intermediate turns " + str(static_cast<double>(least)) + " to " + str(static_cast<double>(theirs.err)) +
                          " rad away from the short-path one (neighbour steps 1e-3 to 1 rad)");
}

TYPED_TEST(Spline, GlmIntermediateOfAHeldKeyWithFlippedSignTurnsByHalfPi) {
    using T = TypeParam;
    xt::rng r(22);
    worst_case theirs;
    ld least = std::numeric_limits<ld>::infinity();
    for (int i = 0; i < 100; ++i) {
        const std::vector<xform::quat<T>> k = aligned_keys<T>(r, 2, 1.0L);
        // next is curr held, stored negated: next * curr^-1 = -1, whose GLM log is (pi, 0, 0; 0).
        const lquat ref = intermediate_ld(xt::to_ld(k[0]), xt::to_ld(k[1]), xt::to_ld(k[1]));
        EXPECT_LE(max_diff(ref, xform::squad_intermediate(k[0], k[1], -k[1])) / xt::eps<T>(), 4);
        const ld e = xt::quat_rotation_distance(ref, glm_intermediate(k[0], k[1], -k[1]));
        theirs.add(e, [&] { return str(k[1]); });
        least = std::fmin(least, e);
    }
    EXPECT_GT(least, 1.0L);  // measured about pi/2
    record_glm_defect(std::string("glm::intermediate(prev, curr, -curr) (a held key, sign flipped), ") + type_name<T>(),
                      "glm::log(-1) = (pi, 0, 0; 0) puts the intermediate " + str(static_cast<double>(least)) + " to " +
                          str(static_cast<double>(theirs.err)) + " rad off");
}

TYPED_TEST(Spline, GlmSquadAgreesWhereTheInputsAreAligned) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(23);
    worst_case theirs, ours;
    for (int i = 0; i < 300; ++i) {
        const std::vector<xform::quat<T>> k = aligned_keys<T>(r, 4, 2.0L);
        const xform::quat<T> s1 = xform::squad_intermediate(k[0], k[1], k[2]), s2 = xform::squad_intermediate(k[1], k[2], k[3]);
        for (const T t : {T(0), T(0.1), T(0.3), T(0.5), T(0.8), T(1)}) {
            const lquat ref = squad_ld(k[1], s1, s2, k[2], static_cast<ld>(t));
            theirs.add(max_diff(ref, glm_squad(k[1], s1, s2, k[2], t)) / xt::eps<T>(), [&] { return str(k[1]) + " t " + str(t); });
            ours.add(max_diff(ref, xform::squad(k[1], s1, s2, k[2], t)) / xt::eps<T>(), [&] { return str(k[1]) + " t " + str(t); });
        }
    }
    record_measured(std::string("glm::squad vs long double, aligned inputs, ") + type_name<T>() + " (" + theirs.where + ")", theirs.err);
    EXPECT_LE(ours.err, 3);
    EXPECT_LE(theirs.err, 3) << theirs.where;  // measured 2.14 (float), 2.03 (double) over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not): GLM is right here
}

TYPED_TEST(Spline, GlmSquadTakesTheLongWayWithoutAlignment) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(24);
    ld least = std::numeric_limits<ld>::infinity(), most = 0;
    for (int i = 0; i < 200; ++i) {
        const std::vector<xform::quat<T>> k = aligned_keys<T>(r, 4, 1.0L);
        const xform::quat<T> s1 = xform::squad_intermediate(k[0], k[1], k[2]), s2 = xform::squad_intermediate(k[1], k[2], k[3]);
        const lquat ref = squad_ld(k[1], s1, s2, k[2], 0.5L);
        // q1 and s1 stored negated (the same rotations): xform aligns them, GLM's mix turns the long way.
        XT_EXPECT_EQ_UP_TO_FMA(T, xform::squad(k[1], s1, -s2, -k[2], T(0.5)), xform::squad(k[1], s1, s2, k[2], T(0.5)), T(1), 4);
        const ld e = xt::quat_rotation_distance(ref, glm_squad(k[1], s1, -s2, -k[2], T(0.5)));
        least = std::fmin(least, e);
        most = std::fmax(most, e);
    }
    EXPECT_GT(least, 1.0L);
    record_glm_defect(std::string("glm::squad(q0, -q1, s0, -s1, 0.5) (same rotations, signs not aligned), ") + type_name<T>(),
                      "mid-segment rotation " + str(static_cast<double>(least)) + " to " + str(static_cast<double>(most)) +
                          " rad off the short path");
}

TYPED_TEST(Spline, GlmSquadOfAHeldKeyWithFlippedSignIsNanOrGarbage) {
    using T = TypeParam;
    xt::rng r(25);
    int nan = 0, off = 0;
    const int tried = 200;
    ld worst = 0;
    for (int i = 0; i < tried; ++i) {
        const xform::quat<T> q = xt::random_unit_quat<T>(r);
        // A held key stored with both signs: q1 = -q0. GLM's mix(q0, -q0) takes acos of a dot of about
        // -1: NaN when it rounds below -1, else weights sin(.) / sin(acos(-1)) of order 1 / eps.
        const xform::quat<T> g = glm_squad(q, q, q, -q, T(0.3));
        EXPECT_LE(xt::quat_rotation_distance(xt::to_ld(q), xform::squad(q, q, q, -q, T(0.3))) / xt::eps<T>(), 2);
        if (xt::any_nan(g)) {
            ++nan;
        } else {
            const ld e = xt::quat_rotation_distance(xt::to_ld(q), g) + xt::unit_norm_error(g);
            worst = std::fmax(worst, e);
            if (e > 1e-3L) ++off;
        }
    }
    EXPECT_EQ(nan + off, tried);
    record_glm_defect(std::string("glm::squad(q, -q, q, q, 0.3) (a hold, sign flipped), ") + type_name<T>(),
                      std::to_string(nan) + " of " + std::to_string(tried) + " random q give NaN, the other " + std::to_string(off) +
                          " are off by up to " + str(static_cast<double>(worst)) + " (rotation angle + |1 - |q||)");
}

TYPED_TEST(Spline, GlmIntermediateOfHeldOrEvenlySpacedKeysIsTheZeroQuaternion) {
    using T = TypeParam;
    // glm::exp returns qua() (value-initialized: zero) below |v| = eps, so an intermediate whose
    // offset -(log(next curr^-1) + log(prev curr^-1)) / 4 is tiny (a held key, or keys evenly spaced
    // on a great circle, where the two logs cancel to rounding) is the zero quaternion, and squad
    // through it leaves the unit sphere.
    xt::rng r(26);
    int held_zero = 0, even_zero = 0, tried = 0;
    ld squad_norm = 0;
    for (int i = 0; i < 200; ++i, ++tried) {
        const lquat l = r.unit_quat();
        const xform::quat<T> q = xt::from_ld<T>(l);
        const xform::quat<T> g = glm_intermediate(q, q, q);
        if (g == xform::quat<T>::zero()) ++held_zero;
        EXPECT_EQ(xform::squad_intermediate(q, q, q), q);  // xform: exactly the key
        const lquat e = xt::axis_angle_lquat(r.unit_vector(), r.uniform(0.1L, 2));
        const xform::quat<T> prev = xt::from_ld<T>(l * xt::conj(e)), next = xt::from_ld<T>(l * e);
        if (glm_intermediate(prev, q, next) == xform::quat<T>::zero()) ++even_zero;
        EXPECT_LE(max_diff(xt::to_ld(q), xform::squad_intermediate(prev, q, next)) / xt::eps<T>(), 1);
        // squad of a held key through GLM's intermediates
        squad_norm = std::fmax(squad_norm, xt::unit_norm_error(glm_squad(q, g, g, q, T(0.5))));
        EXPECT_LE(xt::quat_rotation_distance(xt::to_ld(q), xform::squad(q, q, q, q, T(0.5))) / xt::eps<T>(), 1);
    }
    EXPECT_EQ(held_zero, tried);
    EXPECT_GT(squad_norm, 0.1L);
    record_glm_defect(std::string("glm::intermediate(q, q, q) and of evenly spaced keys, ") + type_name<T>(),
                      "the zero quaternion for " + std::to_string(held_zero) + " of " + std::to_string(tried) + " held keys and " +
                          std::to_string(even_zero) + " of " + std::to_string(tried) +
                          " evenly spaced triples (glm::exp of |v| < eps); glm::squad(q, s, s, q, 0.5) through it is " +
                          str(static_cast<double>(squad_norm)) + " off unit length");
}

// ==== the C2 rotation spline ======================================================================

// ---- long double reference ----------------------------------------------------------------------

/// (2 (1 - cos t) - t sin t) / t^4 (SciPy's k1): its series sum (-1)^j (2j + 2) / (2j + 4)! t^2j
/// below t = 1.5, the closed form above.
ld k1_ld(ld t) {
    if (t < 1.5L) {
        const ld s = t * t;
        ld sum = 0, f = 1.0L / 24;  // f = (-1)^j s^j / (2j + 4)!
        for (int j = 0; j < 40; ++j) {
            sum += (2 * j + 2) * f;
            f *= -s / ((2 * j + 5) * (2 * j + 6));
        }
        return sum;
    }
    return (2 * (1 - std::cos(t)) - t * std::sin(t)) / (t * t * t * t);
}

/// The quadratic term of the angular acceleration, (d/dt J_r(r)) v for r' = v, as SciPy writes it:
/// (r . v) (k1 r x v + k2 r x (r x v)) + k3 v x (r x v) with k2 = (3 sin t - t cos t - 2t) / t^5 and
/// k3 = (t - sin t) / t^3.
lvec3 quadratic_ld(lvec3 r, lvec3 v) {
    const ld t = xt::length(r);
    const lvec3 cp = xt::cross(r, v);
    return (cp * k1_ld(t) + xt::cross(r, cp) * (-2 * xt::lie_e(t))) * xt::dot(r, v) + xt::cross(v, cp) * xt::lie_b(t);
}

struct lsegment {
    ld t0, t1;
    lquat q0;
    lvec3 c1, c2, c3;
};
struct lsample {
    lquat q;
    lvec3 w, a;
};

/// A segment at time t in long double: q0 exp(r), omega = J_r(r) r', alpha = J_r(r) r'' + (d/dt J_r) r'.
lsample evaluate_ld(const lsegment& s, ld t) {
    const ld tau = t - s.t0;
    const lvec3 r = (s.c1 + (s.c2 + s.c3 * tau) * tau) * tau;
    const lvec3 v = s.c1 + (s.c2 * 2.0L + s.c3 * (3 * tau)) * tau;
    const lvec3 a = s.c2 * 2.0L + s.c3 * (6 * tau);
    const lmat3 jr = xt::so3_right_jacobian_ld(r);
    return {s.q0 * xt::exp_lquat(r), jr * v, jr * a + quadratic_ld(r, v)};
}
lquat orientation_ld(const lsegment& s, ld t) { return evaluate_ld(s, t).q; }

/// A T segment in long double, its key normalized (the rotation it stands for: a unit curve).
template <class T>
lsegment to_lsegment(const xform::rotation_spline_segment<T>& s) {
    return {static_cast<ld>(s.t0), static_cast<ld>(s.t1), xt::normalize(xt::to_ld(s.q0)), xt::to_ld(s.c1), xt::to_ld(s.c2), xt::to_ld(s.c3)};
}

/// Dense linear solve by Gaussian elimination with partial pivoting, long double.
std::vector<ld> solve_dense(std::vector<std::vector<ld>> a, std::vector<ld> b) {
    const std::size_t m = b.size();
    for (std::size_t c = 0; c < m; ++c) {
        std::size_t p = c;
        for (std::size_t i = c + 1; i < m; ++i)
            if (std::fabs(a[i][c]) > std::fabs(a[p][c])) p = i;
        std::swap(a[c], a[p]);
        std::swap(b[c], b[p]);
        for (std::size_t i = c + 1; i < m; ++i) {
            const ld f = a[i][c] / a[c][c];
            for (std::size_t j = c; j < m; ++j) a[i][j] -= f * a[c][j];
            b[i] -= f * b[c];
        }
    }
    std::vector<ld> x(m);
    for (std::size_t i = m; i-- > 0;) {
        ld s = b[i];
        for (std::size_t j = i + 1; j < m; ++j) s -= a[i][j] * x[j];
        x[i] = s / a[i][i];
    }
    return x;
}

/// The natural C2 rotation spline in long double, from its defining conditions (without the
/// quadratic term when `quadratic` is false: the linear system): segment k is
/// q_k exp(r_k), r_k the cubic Hermite polynomial of r(0) = 0, r'(0) = omega_k, r(h) = theta_k,
/// r'(h) = J_r^-1(theta_k) omega_{k+1}; the accelerations J_r(r) r'' + (d/dt J_r) r' agree at every
/// interior key and vanish at both ends. Newton's method with a finite-difference Jacobian (dense,
/// partial pivoting) from omega_k = theta_k / h_k, to long double precision. Keys rounded from T,
/// normalized and sign-aligned in long double; times as given.
template <class T>
std::vector<lsegment> reference_spline(const std::vector<T>& times, const std::vector<xform::quat<T>>& keys, bool* converged,
                                       bool quadratic = true) {
    const std::size_t n = keys.size();
    std::vector<lquat> q(n);
    std::vector<ld> t(n), h(n - 1);
    for (std::size_t i = 0; i < n; ++i) {
        q[i] = xt::normalize(xt::to_ld(keys[i]));
        if (i > 0 && dot4(q[i - 1], q[i]) < 0) q[i] = neg(q[i]);
        t[i] = static_cast<ld>(times[i]);
    }
    std::vector<lvec3> theta(n - 1);
    std::vector<lmat3> jr(n - 1), jri(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        h[k] = t[k + 1] - t[k];
        theta[k] = xt::log_ld(xt::conj(q[k]) * q[k + 1]);
        jr[k] = xt::so3_right_jacobian_ld(theta[k]);
        jri[k] = xt::so3_right_jacobian_inverse_ld(theta[k]);
    }
    const auto residual = [&](const std::vector<ld>& x) {
        const auto w = [&](std::size_t k) { return lvec3{x[3 * k], x[3 * k + 1], x[3 * k + 2]}; };
        std::vector<ld> f(3 * n);
        for (std::size_t k = 0; k < n; ++k) {
            lvec3 e{0, 0, 0};
            if (k + 1 < n) {  // minus the acceleration at the start of segment k: r''(0)
                const lvec3 b = jri[k] * w(k + 1);
                e = e - (theta[k] * 6.0L - w(k) * (4 * h[k]) - b * (2 * h[k])) / (h[k] * h[k]);
            }
            if (k > 0) {  // plus the acceleration at the end of segment k - 1
                const std::size_t p = k - 1;
                const lvec3 b = jri[p] * w(k);
                const lvec3 rdd = (theta[p] * -6.0L + w(p) * (2 * h[p]) + b * (4 * h[p])) / (h[p] * h[p]);
                e = e + jr[p] * rdd + (quadratic ? quadratic_ld(theta[p], b) : lvec3{0, 0, 0});
            }
            f[3 * k] = e.x;
            f[3 * k + 1] = e.y;
            f[3 * k + 2] = e.z;
        }
        return f;
    };
    std::vector<ld> x(3 * n);
    for (std::size_t k = 0; k < n; ++k) {
        const lvec3 w0 = k + 1 < n ? theta[k] / h[k] : theta[k - 1] / h[k - 1];
        x[3 * k] = w0.x;
        x[3 * k + 1] = w0.y;
        x[3 * k + 2] = w0.z;
    }
    *converged = false;
    for (int it = 0; it < 60 && !*converged; ++it) {
        const std::vector<ld> f = residual(x);
        ld scale = 1e-30L;
        for (const ld v : x) scale = std::fmax(scale, std::fabs(v));
        std::vector<std::vector<ld>> jac(3 * n, std::vector<ld>(3 * n));
        for (std::size_t j = 0; j < 3 * n; ++j) {
            std::vector<ld> xp = x, xm = x;
            const ld e = 1e-7L * scale;
            xp[j] += e;
            xm[j] -= e;
            const std::vector<ld> fp = residual(xp), fm = residual(xm);
            for (std::size_t i = 0; i < 3 * n; ++i) jac[i][j] = (fp[i] - fm[i]) / (2 * e);
        }
        std::vector<ld> mf(f.size());
        for (std::size_t i = 0; i < f.size(); ++i) mf[i] = -f[i];
        const std::vector<ld> d = solve_dense(jac, mf);
        ld dm = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            x[i] += d[i];
            dm = std::fmax(dm, std::fabs(d[i]));
        }
        if (dm <= 1e-18L * scale) *converged = true;
    }
    std::vector<lsegment> out(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        const lvec3 a{x[3 * k], x[3 * k + 1], x[3 * k + 2]};
        const lvec3 b = jri[k] * lvec3{x[3 * k + 3], x[3 * k + 4], x[3 * k + 5]};
        const lvec3 m = theta[k] / h[k];
        out[k] = {t[k], t[k + 1], q[k], a, (m * 3.0L - a * 2.0L - b) / h[k], (a + b - m * 2.0L) / (h[k] * h[k])};
    }
    return out;
}

/// The segment of a long double spline holding t (the later one at a key; clamped to the ends).
lsample evaluate_ld(const std::vector<lsegment>& s, ld t) {
    std::size_t i = 0;
    while (i + 1 < s.size() && s[i + 1].t0 <= t) ++i;
    return evaluate_ld(s[i], t);
}

// ---- test data --------------------------------------------------------------------------------------

template <class T>
struct spline_case {
    std::vector<T> times;
    std::vector<xform::quat<T>> keys;
    std::vector<xform::rotation_spline_segment<T>> segs;
    xform::spline_status status;
    std::string label;
};

template <class T>
spline_case<T> build(std::vector<T> times, std::vector<xform::quat<T>> keys, std::string label) {
    spline_case<T> c{std::move(times), std::move(keys), {}, xform::spline_status::ok, std::move(label)};
    const std::size_t n = c.keys.size();
    c.segs.resize(n > 0 ? n - 1 : 0);
    std::vector<xform::rotation_spline_scratch<T>> scratch(xform::rotation_spline_scratch_size(n));
    c.status = xform::build_rotation_spline(c.times.data(), c.keys.data(), n, c.segs.data(), scratch.data());
    return c;
}

/// n keys (random walk, steps up to max_step rad, random signs) at times with durations uniform in
/// [h_lo, h_hi), starting at t_start.
template <class T>
spline_case<T> random_spline(xt::rng& r, std::size_t n, ld max_step, ld h_lo, ld h_hi, ld t_start = 0) {
    std::vector<T> times;
    ld t = t_start;
    for (std::size_t i = 0; i < n; ++i) {
        times.push_back(static_cast<T>(t));
        t += r.uniform(h_lo, h_hi);
    }
    std::string label = "n " + std::to_string(n) + " steps <= " + str(static_cast<double>(max_step)) + " h in [" +
                        str(static_cast<double>(h_lo)) + ", " + str(static_cast<double>(h_hi)) + ")";
    return build<T>(times, random_keys<T>(r, n, max_step), label);
}

/// The regimes of the spline tests: step angles from 1e-3 to near pi, durations equal, mildly and
/// strongly uneven, and time scales of 1e-3 and 1e3.
template <class T>
std::vector<spline_case<T>> spline_cases(xt::rng& r) {
    std::vector<spline_case<T>> cs;
    for (int i = 0; i < 6; ++i) {
        cs.push_back(random_spline<T>(r, 8, 1e-3L, 0.5L, 2));
        cs.push_back(random_spline<T>(r, 8, 0.5L, 1, 1.0001L));
        cs.push_back(random_spline<T>(r, 8, 1.5L, 0.5L, 2));
        cs.push_back(random_spline<T>(r, 8, 2.5L, 0.5L, 2, 10));
        cs.push_back(random_spline<T>(r, 8, 3.1L, 1, 1.0001L));
        cs.push_back(random_spline<T>(r, 6, 1.0L, 0.1L, 3));
        cs.push_back(random_spline<T>(r, 6, 1.0L, 0.5e-3L, 2e-3L));
        cs.push_back(random_spline<T>(r, 6, 1.0L, 500, 2000, -3000));
    }
    return cs;
}

/// The scales that errors are measured against: W = the largest key rate plus 1 rad over the
/// shortest duration, A = max_k (|theta_k| + 1 rad) / h_k^2 + W^2, the size of the terms summed in
/// r'' and in the quadratic term, and for rotations 1 rad plus the largest sum of the terms of
/// r(tau) = c1 tau + c2 tau^2 + c3 tau^3 over a segment (about the segment's angle, more where the
/// cubic swings out and back). The 1 rad terms: the relative rotation of two rounded keys
/// (conj(q_k) q_{k+1}, cancelling) is only known to about eps rad absolute, so the rates to eps / h.
struct scales {
    ld w, a, rot;  ///< rot = 1 + max_k sum_j |c_j| h_k^j: the terms summed in r(tau)
};
scales scales_of(const std::vector<lsegment>& ref) {
    scales s{0, 0, 1};
    ld inv_h = 0;
    for (const lsegment& g : ref) {
        s.w = std::fmax(s.w, max_abs3(g.c1));
        inv_h = std::fmax(inv_h, 1 / (g.t1 - g.t0));
    }
    s.w += inv_h;
    for (const lsegment& g : ref) {
        const ld h = g.t1 - g.t0;
        const lvec3 theta = (g.c1 + (g.c2 + g.c3 * h) * h) * h;
        s.a = std::fmax(s.a, (max_abs3(theta) + 1) / (h * h));
        s.rot = std::fmax(s.rot, 1 + max_abs3(g.c1) * h + max_abs3(g.c2) * h * h + max_abs3(g.c3) * h * h * h);
    }
    s.a += s.w * s.w;
    return s;
}

/// Sample times inside every segment, at its keys, and beyond both ends.
template <class T>
std::vector<T> sample_times(const std::vector<T>& times) {
    std::vector<T> ts;
    for (std::size_t k = 0; k + 1 < times.size(); ++k) {
        const ld a = static_cast<ld>(times[k]), b = static_cast<ld>(times[k + 1]);
        for (const ld f : {0.0L, 0.13L, 0.5L, 0.77L, 0.999L}) ts.push_back(static_cast<T>(a + f * (b - a)));
    }
    ts.push_back(times.back());
    return ts;
}

// ---- against the long double reference -----------------------------------------------------------

TYPED_TEST(Spline, ReferenceQuadraticTermIsTheDerivativeOfTheJacobian) {
    using T = TypeParam;  // the reference's own check, independent of T
    xt::rng r(40);
    ld worst = 0;
    for (int i = 0; i < 200; ++i) {
        const lvec3 rv = r.unit_vector() * r.uniform(0, 6), v = r.unit_vector() * r.uniform(0.1L, 3);
        // (d/ds J_r(r + s v)) v at s = 0 by central differences with one Richardson step.
        const auto d = [&](ld e) { return (xt::so3_right_jacobian_ld(rv + v * e) - xt::so3_right_jacobian_ld(rv - v * e)) * (1 / (2 * e)); };
        const lmat3 dj = (d(5e-5L) * 4.0L - d(1e-4L)) * (1.0L / 3);
        worst = std::fmax(worst, max_abs3(dj * v - quadratic_ld(rv, v)) / (1 + max_abs3(v) * max_abs3(v)));
    }
    EXPECT_LE(worst, 1e-12L) << type_name<T>();  // measured 3e-15
}

TYPED_TEST(Spline, BuildAndEvaluateMatchTheLongDoubleSpline) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(41);
    worst_case rot, vel, acc, coef;
    for (const spline_case<T>& c : spline_cases<T>(r)) {
        ASSERT_EQ(c.status, xform::spline_status::ok) << c.label;
        bool converged = false;
        const std::vector<lsegment> ref = reference_spline(c.times, c.keys, &converged);
        ASSERT_TRUE(converged) << c.label;
        const scales sc = scales_of(ref);
        for (std::size_t k = 0; k < c.segs.size(); ++k)
            coef.add(max_abs3(ref[k].c1 - xt::to_ld(c.segs[k].c1)) / (sc.w * xt::eps<T>()), [&] { return c.label + " key " + std::to_string(k); });
        for (const T t : sample_times(c.times)) {
            const xform::rotation_spline_sample<T> s = xform::evaluate(c.segs.data(), c.segs.size(), t);
            const lsample e = evaluate_ld(ref, static_cast<ld>(t));
            const auto where = [&] { return c.label + " t " + str(t); };
            rot.add(xt::quat_rotation_distance(e.q, s.rotation) / (sc.rot * xt::eps<T>()), where);
            vel.add(max_abs3(e.w - xt::to_ld(s.angular_velocity)) / (sc.w * xt::eps<T>()), where);
            acc.add(max_abs3(e.a - xt::to_ld(s.angular_acceleration)) / (sc.a * xt::eps<T>()), where);
        }
    }
    record_measured(std::string("spline key rates vs long double, in eps of the largest rate, ") + type_name<T>() + " (" + coef.where + ")", coef.err);
    record_measured(std::string("spline rotation vs long double, ") + type_name<T>() + " (" + rot.where + ")", rot.err);
    record_measured(std::string("spline angular velocity vs long double, ") + type_name<T>() + " (" + vel.where + ")", vel.err);
    record_measured(std::string("spline angular acceleration vs long double, ") + type_name<T>() + " (" + acc.where + ")", acc.err);
    // measured over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not) (float, double): 1.91, 1.87; 2.07, 2.49; 7.9, 7.4; 4.27, 2.95
    EXPECT_LE(coef.err, 3) << coef.where;
    EXPECT_LE(rot.err, 3.5) << rot.where;
    EXPECT_LE(vel.err, 10) << vel.where;
    EXPECT_LE(acc.err, 5.5) << acc.where;
}

TYPED_TEST(Spline, EvaluateMatchesTheLongDoubleEvaluationOfTheSameCoefficients) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(42);
    worst_case rot, vel, acc, unit;
    for (const spline_case<T>& c : spline_cases<T>(r)) {
        ASSERT_EQ(c.status, xform::spline_status::ok) << c.label;
        std::vector<lsegment> ls;
        for (const auto& g : c.segs) ls.push_back(to_lsegment(g));
        const scales sc = scales_of(ls);
        for (std::size_t k = 0; k < c.segs.size(); ++k) {
            const ld a = static_cast<ld>(c.segs[k].t0), b = static_cast<ld>(c.segs[k].t1);
            for (const ld f : {0.0L, 0.3L, 0.6L, 1.0L}) {
                const T t = static_cast<T>(a + f * (b - a));
                const xform::rotation_spline_sample<T> s = xform::evaluate(c.segs[k], t);
                const lsample e = evaluate_ld(ls[k], static_cast<ld>(t));
                const auto where = [&] { return c.label + " segment " + std::to_string(k) + " t " + str(t); };
                rot.add(xt::quat_rotation_distance(e.q, s.rotation) / (sc.rot * xt::eps<T>()), where);
                unit.add(xt::unit_norm_error(s.rotation) / xt::eps<T>(), where);
                vel.add(max_abs3(e.w - xt::to_ld(s.angular_velocity)) / (sc.w * xt::eps<T>()), where);
                acc.add(max_abs3(e.a - xt::to_ld(s.angular_acceleration)) / (sc.a * xt::eps<T>()), where);
            }
        }
    }
    record_measured(std::string("segment evaluation, rotation, ") + type_name<T>() + " (" + rot.where + ")", rot.err);
    record_measured(std::string("segment evaluation, |1 - |q||, ") + type_name<T>(), unit.err);
    record_measured(std::string("segment evaluation, angular velocity, ") + type_name<T>() + " (" + vel.where + ")", vel.err);
    record_measured(std::string("segment evaluation, angular acceleration, ") + type_name<T>() + " (" + acc.where + ")", acc.err);
    // measured over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not) (float, double): 1.69, 1.8; 2.38, 2.28; 1.81, 1.97; 1.27, 1.27
    EXPECT_LE(rot.err, 2.5) << rot.where;
    EXPECT_LE(unit.err, 3) << unit.where;
    EXPECT_LE(vel.err, 2.5) << vel.where;
    EXPECT_LE(acc.err, 2) << acc.where;
}

// ---- the spline's own properties -----------------------------------------------------------------

TYPED_TEST(Spline, InterpolatesTheKeys) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(43);
    worst_case inner, last;
    for (const spline_case<T>& c : spline_cases<T>(r)) {
        ASSERT_EQ(c.status, xform::spline_status::ok) << c.label;
        for (std::size_t k = 0; k < c.keys.size(); ++k) {
            const xform::rotation_spline_sample<T> s = xform::evaluate(c.segs.data(), c.segs.size(), c.times[k]);
            std::vector<lsegment> ls;
            for (const auto& g : c.segs) ls.push_back(to_lsegment(g));
            // The last key comes out of the polynomial r(h): rounding of its terms, scaled as elsewhere.
            const ld scale = k + 1 < c.keys.size() ? 1 : scales_of(ls).rot;
            const ld e = xt::quat_rotation_distance(xt::to_ld(c.keys[k]), s.rotation) / (scale * xt::eps<T>());
            (k + 1 < c.keys.size() ? inner : last).add(e, [&] { return c.label + " key " + std::to_string(k); });
            if (k + 1 < c.keys.size()) {
                // At a key time the later segment starts: its stored key and rate exactly.
                EXPECT_EQ(s.rotation, c.segs[k].q0);
                EXPECT_EQ(s.angular_velocity, c.segs[k].c1);
            }
        }
    }
    record_measured(std::string("spline at interior key times vs the key, ") + type_name<T>(), inner.err);
    record_measured(std::string("spline at the last key time vs the key, ") + type_name<T>() + " (" + last.where + ")", last.err);
    EXPECT_LE(inner.err, 1) << inner.where;  // measured 0.55: the key normalized
    EXPECT_LE(last.err, 2.5) << last.where;  // measured 1.68 (float), 1.58 (double) over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not)
}

TYPED_TEST(Spline, RatesAreContinuousAtInteriorKeys) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(44);
    worst_case rot, vel, acc;
    for (const spline_case<T>& c : spline_cases<T>(r)) {
        ASSERT_EQ(c.status, xform::spline_status::ok) << c.label;
        std::vector<lsegment> ls;
        for (const auto& g : c.segs) ls.push_back(to_lsegment(g));
        const scales sc = scales_of(ls);
        for (std::size_t k = 1; k + 1 < c.keys.size(); ++k) {
            const xform::rotation_spline_sample<T> left = xform::evaluate(c.segs[k - 1], c.times[k]);
            const xform::rotation_spline_sample<T> right = xform::evaluate(c.segs[k], c.times[k]);
            const auto where = [&] { return c.label + " key " + std::to_string(k); };
            rot.add(xt::quat_distance_up_to_sign(xt::to_ld(right.rotation), left.rotation) / xt::eps<T>(), where);
            vel.add(max_abs3(xt::to_ld(left.angular_velocity) - xt::to_ld(right.angular_velocity)) / (sc.w * xt::eps<T>()), where);
            acc.add(max_abs3(xt::to_ld(left.angular_acceleration) - xt::to_ld(right.angular_acceleration)) / (sc.a * xt::eps<T>()), where);
        }
    }
    record_measured(std::string("spline rotation jump at interior keys, ") + type_name<T>() + " (" + rot.where + ")", rot.err);
    record_measured(std::string("spline angular velocity jump at interior keys, ") + type_name<T>() + " (" + vel.where + ")", vel.err);
    record_measured(std::string("spline angular acceleration jump at interior keys, ") + type_name<T>() + " (" + acc.where + ")", acc.err);
    // measured over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not) (float, double): 6.5, 6.4; 7.8, 5.9; 4.0, 4.0
    EXPECT_LE(rot.err, 8) << rot.where;
    EXPECT_LE(vel.err, 10) << vel.where;
    EXPECT_LE(acc.err, 5.5) << acc.where;
}

TYPED_TEST(Spline, NaturalEndsHaveZeroAngularAcceleration) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(45);
    worst_case w;
    for (const spline_case<T>& c : spline_cases<T>(r)) {
        ASSERT_EQ(c.status, xform::spline_status::ok) << c.label;
        std::vector<lsegment> ls;
        for (const auto& g : c.segs) ls.push_back(to_lsegment(g));
        const scales sc = scales_of(ls);
        const xform::rotation_spline_sample<T> a = xform::evaluate(c.segs.front(), c.times.front());
        const xform::rotation_spline_sample<T> b = xform::evaluate(c.segs.back(), c.times.back());
        w.add(std::fmax(max_abs3(xt::to_ld(a.angular_acceleration)), max_abs3(xt::to_ld(b.angular_acceleration))) / (sc.a * xt::eps<T>()),
              [&] { return c.label; });
    }
    record_measured(std::string("spline |alpha| at the ends, ") + type_name<T>() + " (" + w.where + ")", w.err);
    EXPECT_LE(w.err, 4.5) << w.where;  // measured 2.37 (float), 3.4 (double) over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not)
}

TYPED_TEST(Spline, AngularVelocityAndAccelerationAreTheDerivatives) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(46);
    worst_case formula_w, formula_a, direct;
    for (const spline_case<T>& c : spline_cases<T>(r)) {
        ASSERT_EQ(c.status, xform::spline_status::ok) << c.label;
        std::vector<lsegment> ls;
        for (const auto& g : c.segs) ls.push_back(to_lsegment(g));
        const scales sc = scales_of(ls);
        for (std::size_t k = 0; k < ls.size(); ++k) {
            const ld h = ls[k].t1 - ls[k].t0;
            for (const ld f : {0.2L, 0.5L, 0.9L}) {
                const ld t = ls[k].t0 + f * h;
                // The long double evaluation of the T coefficients: its omega against central
                // differences of its orientation (body frame: 2 q* dq/dt), its alpha against
                // differences of its omega. Relative error about (h_fd / h)^4.
                const lvec3 fw = fd_body_rate([&](ld u) { return orientation_ld(ls[k], u); }, t, 1e-3L * h);
                const lsample e = evaluate_ld(ls[k], t);
                formula_w.add(max_abs3(fw - e.w) / sc.w, [&] { return c.label; });
                const ld hd = 1e-3L * h;
                const auto wd = [&](ld s) { return (evaluate_ld(ls[k], t + s).w - evaluate_ld(ls[k], t - s).w) / (2 * s); };
                const lvec3 fa = (wd(hd / 2) * 4.0L - wd(hd)) / 3.0L;
                formula_a.add(max_abs3(fa - e.a) / sc.a, [&] { return c.label; });
                // xform's T rate against central differences of xform's T orientation (in long double):
                // truncation (h_fd/h)^2 / 6 relative plus rounding eps / h_fd.
                const T tt = static_cast<T>(t);
                const ld hs = (std::is_same_v<T, float> ? 3e-2L : 1e-5L) * h;
                const auto qt = [&](ld u) { return xt::to_ld(xform::evaluate(c.segs.data(), c.segs.size(), static_cast<T>(u)).rotation); };
                const ld tl = static_cast<ld>(tt);
                const lquat dq = scaled(sub(qt(tl + hs), qt(tl - hs)), 1 / (2 * hs));
                const lvec3 fd = (xt::conj(qt(tl)) * dq).vec() * 2.0L;
                direct.add(max_abs3(fd - xt::to_ld(xform::evaluate(c.segs.data(), c.segs.size(), tt).angular_velocity)) / sc.w,
                           [&] { return c.label + " t " + str(tt); });
            }
        }
    }
    std::printf("[measured] %s: long double omega vs differences of the orientation %.3Lg, alpha vs differences of omega %.3Lg, "
                "xform omega vs differences of xform's orientation %.3Lg (relative to the rate scale)\n",
                type_name<T>(), formula_w.err, formula_a.err, direct.err);
    EXPECT_LE(formula_w.err, 1.5e-11L) << formula_w.where;  // measured 7.5e-12 over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not)
    EXPECT_LE(formula_a.err, 3e-12L) << formula_a.where;  // measured 1.2e-12
    // Truncation (h_fd / h)^2 / 6 times the third derivative's scale, plus rounding eps / h_fd:
    // measured 1.7e-3 (float, h_fd = 0.03 h), 2.7e-10 (double, h_fd = 1e-5 h).
    EXPECT_LE(direct.err, (std::is_same_v<T, float> ? 3e-3L : 4e-10L)) << direct.where;
}

/// The natural cubic spline through (t_k, a_k) in long double (second-derivative form): its value,
/// first and second derivative at t (extrapolated linearly beyond the ends).
struct scalar_spline {
    std::vector<ld> t, a, m;
    explicit scalar_spline(std::vector<ld> tt, std::vector<ld> aa) : t(std::move(tt)), a(std::move(aa)), m(t.size(), 0) {
        const std::size_t n = t.size();
        std::vector<std::vector<ld>> mat(n, std::vector<ld>(n, 0));
        std::vector<ld> rhs(n, 0);
        mat[0][0] = mat[n - 1][n - 1] = 1;
        for (std::size_t k = 1; k + 1 < n; ++k) {
            const ld h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
            mat[k][k - 1] = h0;
            mat[k][k] = 2 * (h0 + h1);
            mat[k][k + 1] = h1;
            rhs[k] = 6 * ((a[k + 1] - a[k]) / h1 - (a[k] - a[k - 1]) / h0);
        }
        m = solve_dense(mat, rhs);
    }
    void eval(ld x, ld& s, ld& ds, ld& dds) const {
        std::size_t k = 0;
        while (k + 2 < t.size() && t[k + 1] <= x) ++k;
        const ld h = t[k + 1] - t[k], u = t[k + 1] - x, v = x - t[k];
        s = m[k] * u * u * u / (6 * h) + m[k + 1] * v * v * v / (6 * h) + (a[k] / h - m[k] * h / 6) * u + (a[k + 1] / h - m[k + 1] * h / 6) * v;
        ds = -m[k] * u * u / (2 * h) + m[k + 1] * v * v / (2 * h) - (a[k] / h - m[k] * h / 6) + (a[k + 1] / h - m[k + 1] * h / 6);
        dds = m[k] * u / h + m[k + 1] * v / h;
    }
};

TYPED_TEST(Spline, AboutOneAxisItIsTheNaturalCubicSplineOfTheAngles) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(47);
    worst_case rot, vel, acc;
    for (int trial = 0; trial < 40; ++trial) {
        const bool z_axis = trial % 2 == 0;  // exactly representable (the T spline is exactly planar) or random
        const lvec3 axis = z_axis ? lvec3{0, 0, 1} : r.unit_vector();
        const std::size_t n = 3 + static_cast<std::size_t>(trial % 6);
        std::vector<ld> tl, al;
        std::vector<T> times;
        std::vector<xform::quat<T>> keys;
        ld t = r.uniform(-2, 2), a = r.uniform(-3, 3);
        const lquat base = z_axis ? lquat{0, 0, 0, 1} : r.unit_quat();
        for (std::size_t i = 0; i < n; ++i) {
            times.push_back(static_cast<T>(t));
            tl.push_back(static_cast<ld>(times.back()));
            al.push_back(a);
            const xform::quat<T> k = xt::from_ld<T>(base * xt::axis_angle_lquat(axis, a));
            keys.push_back(i % 3 == 1 ? -k : k);
            t += r.uniform(0.3L, 3);
            a += r.uniform(-2.5L, 2.5L);  // the short way between keys: |step| < pi
        }
        const spline_case<T> c = build<T>(times, keys, "axis " + str(axis) + " n " + std::to_string(n));
        ASSERT_EQ(c.status, xform::spline_status::ok) << c.label;
        const scalar_spline ref(tl, al);
        // The scales of the spline tests (scales_of): the largest chord rate plus 1 rad over the shortest
        // duration; (|step| + 1 rad) / h^2 plus its square; 1 + the largest step.
        ld wmax = 0, amax = 0, inv_h = 0, rmax = 1;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            const ld h = tl[i + 1] - tl[i], d = std::fabs(al[i + 1] - al[i]);
            wmax = std::fmax(wmax, d / h);
            inv_h = std::fmax(inv_h, 1 / h);
            amax = std::fmax(amax, (d + 1) / (h * h));
            rmax = std::fmax(rmax, 1 + d);
        }
        wmax += inv_h;
        for (const T ts : sample_times(times)) {
            ld s, ds, dds;
            ref.eval(static_cast<ld>(ts), s, ds, dds);
            const xform::rotation_spline_sample<T> e = xform::evaluate(c.segs.data(), c.segs.size(), ts);
            // body frame of a rotation about a fixed axis: the axis itself (in base's frame)
            const lvec3 n_body = axis;
            const auto where = [&] { return c.label + " t " + str(ts); };
            rot.add(xt::quat_rotation_distance(base * xt::axis_angle_lquat(axis, s), e.rotation) / (rmax * xt::eps<T>()), where);
            vel.add(max_abs3(n_body * ds - xt::to_ld(e.angular_velocity)) / (wmax * xt::eps<T>()), where);
            acc.add(max_abs3(n_body * dds - xt::to_ld(e.angular_acceleration)) / ((amax + wmax * wmax) * xt::eps<T>()), where);
        }
    }
    record_measured(std::string("one-axis spline vs the natural cubic spline, rotation, ") + type_name<T>() + " (" + rot.where + ")", rot.err);
    record_measured(std::string("one-axis spline vs the natural cubic spline, rate, ") + type_name<T>() + " (" + vel.where + ")", vel.err);
    record_measured(std::string("one-axis spline vs the natural cubic spline, acceleration, ") + type_name<T>() + " (" + acc.where + ")", acc.err);
    // measured over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not) (float, double): 10.6, 10.3; 4.8, 9.1; 2.21, 2.9
    EXPECT_LE(rot.err, 13.5) << rot.where;
    EXPECT_LE(vel.err, 12) << vel.where;
    EXPECT_LE(acc.err, 4) << acc.where;
}

TYPED_TEST(Spline, ACommonRotationOfTheKeysRotatesTheCurve) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(48);
    worst_case rot_w, vel_w, acc_w, rot_b, vel_b;
    for (int trial = 0; trial < 30; ++trial) {
        const spline_case<T> c = random_spline<T>(r, 7, 2.0L, 0.5L, 2);
        ASSERT_EQ(c.status, xform::spline_status::ok) << c.label;
        const lquat g = r.unit_quat();
        std::vector<xform::quat<T>> kw, kb;
        for (const auto& k : c.keys) {
            kw.push_back(xt::from_ld<T>(g * xt::to_ld(k)));  // world frame: g q
            kb.push_back(xt::from_ld<T>(xt::to_ld(k) * g));  // body frame: q g
        }
        const spline_case<T> cw = build<T>(c.times, kw, c.label), cb = build<T>(c.times, kb, c.label);
        ASSERT_EQ(cw.status, xform::spline_status::ok);
        ASSERT_EQ(cb.status, xform::spline_status::ok);
        std::vector<lsegment> ls;
        for (const auto& s : c.segs) ls.push_back(to_lsegment(s));
        const scales sc = scales_of(ls);
        for (const T t : sample_times(c.times)) {
            const auto e = xform::evaluate(c.segs.data(), c.segs.size(), t);
            const auto ew = xform::evaluate(cw.segs.data(), cw.segs.size(), t);
            const auto eb = xform::evaluate(cb.segs.data(), cb.segs.size(), t);
            const auto where = [&] { return c.label + " t " + str(t); };
            // World frame: g q(t), the body rates unchanged.
            rot_w.add(xt::quat_rotation_distance(g * xt::to_ld(e.rotation), ew.rotation) / (sc.rot * xt::eps<T>()), where);
            vel_w.add(max_abs3(xt::to_ld(e.angular_velocity) - xt::to_ld(ew.angular_velocity)) / (sc.w * xt::eps<T>()), where);
            acc_w.add(max_abs3(xt::to_ld(e.angular_acceleration) - xt::to_ld(ew.angular_acceleration)) / (sc.a * xt::eps<T>()), where);
            // Body frame: q(t) g, the body rates seen from the new body frame, g^-1 omega g.
            rot_b.add(xt::quat_rotation_distance(xt::to_ld(e.rotation) * g, eb.rotation) / (sc.rot * xt::eps<T>()), where);
            vel_b.add(max_abs3(xt::rotate(xt::conj(g), xt::to_ld(e.angular_velocity)) - xt::to_ld(eb.angular_velocity)) / (sc.w * xt::eps<T>()),
                      where);
        }
    }
    record_measured(std::string("spline of g q_k vs g q(t), ") + type_name<T>() + " (" + rot_w.where + ")", rot_w.err);
    record_measured(std::string("spline of g q_k, rate change, ") + type_name<T>() + " (" + vel_w.where + ")", vel_w.err);
    record_measured(std::string("spline of g q_k, acceleration change, ") + type_name<T>() + " (" + acc_w.where + ")", acc_w.err);
    record_measured(std::string("spline of q_k g vs q(t) g, ") + type_name<T>() + " (" + rot_b.where + ")", rot_b.err);
    record_measured(std::string("spline of q_k g, rate vs g^-1 omega g, ") + type_name<T>() + " (" + vel_b.where + ")", vel_b.err);
    // measured over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not) (float, double): 2.09, 1.94; 8.3, 6.8; 3.7, 3.8; 2.68, 1.87; 7.0, 7.6
    EXPECT_LE(rot_w.err, 3) << rot_w.where;
    EXPECT_LE(vel_w.err, 10.5) << vel_w.where;
    EXPECT_LE(acc_w.err, 5) << acc_w.where;
    EXPECT_LE(rot_b.err, 3.5) << rot_b.where;
    EXPECT_LE(vel_b.err, 9.5) << vel_b.where;
}

TYPED_TEST(Spline, SignFlipsOfTheKeysDoNotChangeTheCurve) {
    using T = TypeParam;
    xt::rng r(49);
    for (int trial = 0; trial < 30; ++trial) {
        const spline_case<T> c = random_spline<T>(r, 7, 3.0L, 0.5L, 2);
        ASSERT_EQ(c.status, xform::spline_status::ok) << c.label;
        std::vector<xform::quat<T>> flipped = c.keys, first = c.keys;
        for (std::size_t i = 1; i < flipped.size(); ++i)
            if (r.uniform() < 0.5L) flipped[i] = -flipped[i];
        first[0] = -first[0];
        const spline_case<T> cf = build<T>(c.times, flipped, c.label), c0 = build<T>(c.times, first, c.label);
        for (std::size_t k = 0; k < c.segs.size(); ++k) {
            EXPECT_EQ(cf.segs[k].q0, c.segs[k].q0);
            EXPECT_EQ(cf.segs[k].c1, c.segs[k].c1);
            EXPECT_EQ(cf.segs[k].c2, c.segs[k].c2);
            EXPECT_EQ(cf.segs[k].c3, c.segs[k].c3);
            EXPECT_EQ(c0.segs[k].q0, -c.segs[k].q0);  // the first key's sign carries through
            EXPECT_EQ(c0.segs[k].c1, c.segs[k].c1);
            EXPECT_EQ(c0.segs[k].c2, c.segs[k].c2);
            EXPECT_EQ(c0.segs[k].c3, c.segs[k].c3);
        }
        // The stored keys are sign-aligned: the quaternion curve is continuous, not only the rotation.
        for (std::size_t k = 1; k < c.segs.size(); ++k) {
            const auto left = xform::evaluate(c.segs[k - 1], c.times[k]);
            EXPECT_GT(xform::dot(left.rotation, c.segs[k].q0), T(0.99));
        }
    }
}

TYPED_TEST(Spline, TwoKeysTurnAtConstantAngularVelocity) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(50);
    worst_case rot, vel, acc;
    for (int trial = 0; trial < 100; ++trial) {
        const spline_case<T> c = random_spline<T>(r, 2, 3.1L, 0.1L, 10);
        ASSERT_EQ(c.status, xform::spline_status::ok) << c.label;
        const T h = c.times[1] - c.times[0];
        const xform::quat<T> p = xform::dot(c.keys[0], c.keys[1]) < T(0) ? -c.keys[1] : c.keys[1];
        const lvec3 theta = xt::log_ld(xt::conj(xt::to_ld(c.keys[0])) * xt::to_ld(p));
        const lvec3 w = theta / static_cast<ld>(h);
        // The scales of scales_of: |w| + 1 rad / h, (|theta| + 1 rad) / h^2 plus its square, 1 + |theta|.
        const ld sw = max_abs3(w) + 1 / static_cast<ld>(h);
        const ld sa = (max_abs3(theta) + 1) / (static_cast<ld>(h) * static_cast<ld>(h)) + sw * sw, sr = 1 + xt::length(theta);
        for (const T f : {T(0), T(0.2), T(0.5), T(0.9), T(1)}) {
            const T t = c.times[0] + f * h;
            const auto e = xform::evaluate(c.segs.data(), 1, t);
            const auto where = [&] { return c.label + " f " + str(f); };
            rot.add(xt::quat_rotation_distance(xt::to_ld(c.keys[0]) * xt::exp_lquat(w * (static_cast<ld>(t) - static_cast<ld>(c.times[0]))), e.rotation) /
                        (sr * xt::eps<T>()),
                    where);
            vel.add(max_abs3(xt::to_ld(e.angular_velocity) - w) / (sw * xt::eps<T>()), where);
            acc.add(max_abs3(xt::to_ld(e.angular_acceleration)) / (sa * xt::eps<T>()), where);
        }
    }
    record_measured(std::string("two keys vs constant angular velocity, rotation, ") + type_name<T>(), rot.err);
    record_measured(std::string("two keys, rate, ") + type_name<T>(), vel.err);
    record_measured(std::string("two keys, |alpha|, ") + type_name<T>(), acc.err);
    // measured over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not) (float, double): 2.54, 2.48; 5.9, 5.7; 2.71, 2.67
    EXPECT_LE(rot.err, 3.5) << rot.where;
    EXPECT_LE(vel.err, 7.5) << vel.where;
    EXPECT_LE(acc.err, 3.5) << acc.where;
}

TYPED_TEST(Spline, BeyondTheEndsTheRotationTurnsAtTheEndRate) {
    using T = TypeParam;
    xt::rng r(51);
    worst_case rot;
    for (int trial = 0; trial < 30; ++trial) {
        const spline_case<T> c = random_spline<T>(r, 5, 2.0L, 0.5L, 2);
        ASSERT_EQ(c.status, xform::spline_status::ok) << c.label;
        const auto& segs = c.segs;
        const auto a = xform::evaluate(segs.front(), c.times.front());
        const auto b = xform::evaluate(segs.back(), c.times.back());
        for (const T d : {T(0.01), T(0.5), T(3)}) {
            const auto before = xform::evaluate(segs.data(), segs.size(), c.times.front() - d);
            const auto after = xform::evaluate(segs.data(), segs.size(), c.times.back() + d);
            EXPECT_EQ(before.angular_velocity, a.angular_velocity);
            EXPECT_EQ(after.angular_velocity, b.angular_velocity);
            EXPECT_EQ(before.angular_acceleration, xform::vec3<T>());
            EXPECT_EQ(after.angular_acceleration, xform::vec3<T>());
            const ld dl = static_cast<ld>((c.times.front() - d) - c.times.front());
            const ld dr = static_cast<ld>((c.times.back() + d) - c.times.back());
            rot.add(xt::quat_rotation_distance(xt::to_ld(a.rotation) * xt::exp_lquat(xt::to_ld(a.angular_velocity) * dl), before.rotation) / xt::eps<T>(),
                    [&] { return c.label; });
            rot.add(xt::quat_rotation_distance(xt::to_ld(b.rotation) * xt::exp_lquat(xt::to_ld(b.angular_velocity) * dr), after.rotation) / xt::eps<T>(),
                    [&] { return c.label; });
        }
    }
    record_measured(std::string("extrapolation vs q_end exp(omega_end dt), ") + type_name<T>(), rot.err);
    EXPECT_LE(rot.err, 13.5) << rot.where;  // measured 10.6 (float), 9.7 (double) over 41 seeds and 4 builds (GCC, Clang; FMA contracted or not), up to 3 time units beyond
}

TYPED_TEST(Spline, IdenticalKeysGiveZeroRates) {
    using T = TypeParam;
    const xform::quat<T> q = xform::normalize(xform::quat<T>::from_xyzw(T(0.3), T(-0.1), T(0.5), T(0.8)));
    const spline_case<T> c = build<T>({T(0), T(1), T(1.5), T(4)}, {q, -q, q, q}, "hold");
    ASSERT_EQ(c.status, xform::spline_status::ok);
    EXPECT_LE(xt::quat_rotation_distance(xt::to_ld(q), c.segs[0].q0) / xt::eps<T>(), 1);
    for (const T t : {T(-1), T(0), T(0.3), T(1), T(2), T(4), T(5)}) {
        const auto e = xform::evaluate(c.segs.data(), c.segs.size(), t);
        EXPECT_EQ(e.rotation, c.segs[0].q0) << t;  // a held key is an exactly zero rotation
        EXPECT_EQ(e.angular_velocity, xform::vec3<T>()) << t;
        EXPECT_EQ(e.angular_acceleration, xform::vec3<T>()) << t;
    }
}

TYPED_TEST(Spline, NotConvergedFallsBackToTheLinearSystem) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    // Extreme data (found by a search): 1.56 rad in 0.05 s between segments of 11 and 14 s. The C2
    // solution exists (a long double continuation in small steps reaches it) but Newton with
    // continuation does not settle within its step limit.
    const std::vector<T> times = {T(0), T(0.05), T(11.14), T(25.55)};
    const std::vector<xform::quat<T>> keys = {
        xform::quat<T>::from_xyzw(T(0), T(0), T(0), T(1)), xform::quat<T>::from_xyzw(T(-0.140611), T(0.210917), T(0.632751), T(0.731689)),
        xform::quat<T>::from_xyzw(T(-0.004235), T(-0.062203), T(-0.103040), T(0.992721)),
        xform::quat<T>::from_xyzw(T(0.127096), T(-0.830421), T(-0.536679), T(0.078888))};
    const spline_case<T> c = build<T>(times, keys, "extreme");
    ASSERT_EQ(c.status, xform::spline_status::not_converged);
    // The written segments are the linear system's: C1, through the keys, against the long double
    // solve of the same linear system.
    bool converged = false;
    const std::vector<lsegment> ref = reference_spline(times, keys, &converged, false);
    ASSERT_TRUE(converged);
    const scales sc = scales_of(ref);
    worst_case rate, key, c1;
    for (std::size_t k = 0; k < c.segs.size(); ++k)
        rate.add(max_abs3(ref[k].c1 - xt::to_ld(c.segs[k].c1)) / (sc.w * xt::eps<T>()), [&] { return std::to_string(k); });
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const auto e = xform::evaluate(c.segs.data(), c.segs.size(), times[k]);
        key.add(xt::quat_rotation_distance(xt::normalize(xt::to_ld(keys[k])), e.rotation) / (sc.rot * xt::eps<T>()), [&] { return std::to_string(k); });
    }
    ld jump = 0;
    for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
        const auto l = xform::evaluate(c.segs[k - 1], times[k]), r = xform::evaluate(c.segs[k], times[k]);
        c1.add(max_abs3(xt::to_ld(l.angular_velocity) - xt::to_ld(r.angular_velocity)) / (sc.w * xt::eps<T>()), [&] { return std::to_string(k); });
        jump = std::fmax(jump, max_abs3(xt::to_ld(l.angular_acceleration) - xt::to_ld(r.angular_acceleration)) / sc.a);
    }
    record_measured(std::string("not_converged fallback vs the long double linear solve, ") + type_name<T>(), rate.err);
    record_measured(std::string("not_converged fallback at the keys, ") + type_name<T>(), key.err);
    record_measured(std::string("not_converged fallback rate jump, ") + type_name<T>(), c1.err);
    // measured in 4 builds (float, double): 0.85, 0.53; 0.12, 0.07; 11.4, 6.2
    EXPECT_LE(rate.err, 2) << rate.where;
    EXPECT_LE(key.err, 0.5) << key.where;
    // Each side of the join is an evaluation within SplineEvaluate's 10 eps of the same long double
    // rate: the jump is within 20 (measured 11.4 float / 6.2 double on x86-64, 19.6 double with
    // aarch64 GCC, which contracts multiply-adds everywhere).
    EXPECT_LE(c1.err, 20) << c1.where;
    EXPECT_GT(jump, 1e-5L);  // the quadratic term left out: the acceleration jumps (measured 2.6e-4 of A, 2000 float eps)
}

TYPED_TEST(Spline, StatusOfBadInputAndNothingWritten) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity(), big = std::numeric_limits<T>::max();
    const xform::quat<T> q = xform::normalize(xform::quat<T>::from_xyzw(T(0.3), T(-0.1), T(0.5), T(0.8))), id;
    using S = xform::spline_status;
    struct bad {
        std::vector<T> t;
        std::vector<xform::quat<T>> k;
        S expect;
    };
    const std::vector<bad> cases = {
        {{}, {}, S::too_few_keys},
        {{T(0)}, {q}, S::too_few_keys},
        {{T(0), T(0)}, {q, id}, S::times_not_increasing},
        {{T(0), T(2), T(1)}, {q, id, q}, S::times_not_increasing},
        {{T(0), nan}, {q, id}, S::not_finite},
        {{T(0), inf}, {q, id}, S::not_finite},
        {{T(0), T(1)}, {q, xform::quat<T>::from_xyzw(nan, 0, 0, 1)}, S::not_finite},
        {{T(0), T(1)}, {xform::quat<T>::from_xyzw(0, inf, 0, 1), q}, S::not_finite},
        {{-big, big}, {q, id}, S::not_finite},                                   // the duration overflows
        {{T(0), std::numeric_limits<T>::min()}, {q, id}, S::not_finite},         // rates beyond T's range
        {{T(0), T(1), T(2)}, {q, xform::quat<T>::zero(), id}, S::zero_key},
        {{T(1), T(0)}, {q, xform::quat<T>::from_xyzw(nan, 0, 0, 1)}, S::not_finite},  // not_finite is checked first
    };
    for (const bad& b : cases) {
        const std::size_t n = b.k.size();
        std::vector<xform::rotation_spline_segment<T>> out(n + 1);
        for (auto& s : out) std::memset(static_cast<void*>(&s), 0x5a, sizeof s);
        std::vector<xform::rotation_spline_segment<T>> canary = out;
        std::vector<xform::rotation_spline_scratch<T>> scratch(n + 1);
        EXPECT_EQ(xform::build_rotation_spline(b.t.data(), b.k.data(), n, out.data(), scratch.data()), b.expect) << n;
        EXPECT_EQ(std::memcmp(static_cast<const void*>(out.data()), static_cast<const void*>(canary.data()), out.size() * sizeof out[0]), 0);
    }
}

TYPED_TEST(Spline, WritesOnlyItsSegmentsAndScratch) {
    using T = TypeParam;
    xt::rng r(52);
    const spline_case<T> c = random_spline<T>(r, 6, 1.0L, 0.5L, 2);
    const std::size_t n = c.keys.size();
    std::vector<xform::rotation_spline_segment<T>> out(n);  // one more than needed
    std::vector<xform::rotation_spline_scratch<T>> scratch(n + 1);
    std::memset(static_cast<void*>(&out[n - 1]), 0x5a, sizeof out[0]);
    std::memset(static_cast<void*>(&scratch[n]), 0x5a, sizeof scratch[0]);
    const xform::rotation_spline_segment<T> out_canary = out[n - 1];
    const xform::rotation_spline_scratch<T> scratch_canary = scratch[n];
    ASSERT_EQ(xform::build_rotation_spline(c.times.data(), c.keys.data(), n, out.data(), scratch.data()), xform::spline_status::ok);
    EXPECT_EQ(std::memcmp(static_cast<const void*>(&out[n - 1]), static_cast<const void*>(&out_canary), sizeof out_canary), 0);
    EXPECT_EQ(std::memcmp(static_cast<const void*>(&scratch[n]), static_cast<const void*>(&scratch_canary), sizeof scratch_canary), 0);
    static_assert(xform::rotation_spline_scratch_size(7) == 7);
}

TYPED_TEST(Spline, EvaluateEdges) {
    using T = TypeParam;
    xt::rng r(53);
    const spline_case<T> c = random_spline<T>(r, 4, 1.0L, 0.5L, 2);
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const auto e = xform::evaluate(c.segs.data(), c.segs.size(), nan);
    EXPECT_TRUE(xt::any_nan(e.rotation));
    EXPECT_TRUE(xt::any_nan(e.angular_velocity));
    EXPECT_TRUE(xt::any_nan(e.angular_acceleration));
    const auto z = xform::evaluate(c.segs.data(), 0, T(0.5));
    EXPECT_TRUE(xt::any_nan(z.rotation));
    EXPECT_TRUE(xt::any_nan(xform::evaluate(c.segs[0], nan).rotation));
}

} // namespace
