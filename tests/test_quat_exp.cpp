// The quaternion exponential, logarithm, power and square root for general (non-unit)
// quaternions (include/xform/quat_exp.hpp), each against a long double reference of its defining
// formula computed from the rounded inputs:
//   exp(q)    = e^w (sin|v|/|v| v, cos|v|)
//   log(q)    = (atan2(|v|, w)/|v| v, ln|q|)
//   pow(q, t) = |q|^t (sin(t a) v/|v|, cos(t a)), q negated first when w < 0, a = atan2(|v|, |w|)
//   sqrt(q)   = pow(q, 1/2)
// over the regimes of ALGORITHMS.md (|v| = 0, denormal, 1e-20, 1e-8, sqrt(eps), 1e-4, generic,
// near pi, beyond pi; |q| = 1 +- 1e-3, 1e-10, 1e10; w = -0.0 and w < 0), then the identities
// between them (exp(log q) = q, log(exp q) = q below pi, exp of half a rotation vector, pow as
// slerp from the identity, integer powers as products, pow of pow, sqrt squared), the edges the
// header documents, and GLM's exp, log, pow and sqrt, with each GLM defect measured and recorded.
//
// Errors are in eps of the tested type: relative to |result| for whole quaternions (none of these
// results is unit in general); the vector part also relative to its own length where the formula
// keeps tiny vector parts accurate, with that length floored at the smallest normal T (so a
// denormal result is held to its absolute precision: one denormal step is 1 eps).
//
// Each bound is set a little above the worst case measured over 100 to 200 seeds (XFORM_TEST_SEED)
// with GCC 12 and clang 16 at -O2 -march=x86-64-v3 (multiply-adds fused) and GCC with
// -ffp-contract=off; the measured float and double numbers are beside it.
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <glm/ext/quaternion_exponential.hpp>
#include <glm/gtc/quaternion.hpp>
#include <xform/interpolate.hpp>
#include <xform/quat_exp.hpp>
#include <xform/rotation.hpp>

#include "core_support.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lquat;
using xt::lvec3;
using xt::any_nan, xt::record_glm_defect, xt::record_glm_policy, xt::record_measured, xt::str, xt::type_name,
    xt::worst_case;

template <class T>
using Q = xform::quat<T>;

constexpr ld pi_ld = xt::rng::pi();

template <class T>
class QuatExp : public ::testing::Test {};
TYPED_TEST_SUITE(QuatExp, xt::Scalars, xt::ScalarNames);
template <class T>
class QuatLog : public ::testing::Test {};
TYPED_TEST_SUITE(QuatLog, xt::Scalars, xt::ScalarNames);
template <class T>
class QuatPow : public ::testing::Test {};
TYPED_TEST_SUITE(QuatPow, xt::Scalars, xt::ScalarNames);
template <class T>
class QuatSqrt : public ::testing::Test {};
TYPED_TEST_SUITE(QuatSqrt, xt::Scalars, xt::ScalarNames);
template <class T>
class QuatExpLogIdentities : public ::testing::Test {};
TYPED_TEST_SUITE(QuatExpLogIdentities, xt::Scalars, xt::ScalarNames);
template <class T>
class QuatExpVsGlm : public ::testing::Test {};
TYPED_TEST_SUITE(QuatExpVsGlm, xt::Scalars, xt::ScalarNames);

// ---- long double references: the defining formulas ------------------------------------------

lquat neg(const lquat& q) { return {-q.x, -q.y, -q.z, -q.w}; }
lquat scaled(const lquat& q, ld s) { return {q.x * s, q.y * s, q.z * s, q.w * s}; }

/// e^q = e^w (sin|v|/|v| v, cos|v|); (0, e^w) for v == 0.
lquat exp_ref(const lquat& q) {
    const ld a = xt::length(q.vec());
    const ld s = a > 0 ? std::sin(a) / a : 1;
    const ld e = std::exp(q.w);
    return xt::make_lquat(q.vec() * (e * s), e * std::cos(a));
}

/// The principal log (atan2(|v|, w)/|v| v, ln|q|); for a real q the header's choice: (0, ln w)
/// for w >= 0 and (pi, 0, 0, ln|w|) for w < 0.
lquat log_ref(const lquat& q) {
    const ld a = xt::length(q.vec());
    const ld ln = std::log(xt::norm(q));
    if (a > 0) return xt::make_lquat(q.vec() * (std::atan2(a, q.w) / a), ln);
    if (q.w < 0) return {pi_ld, 0, 0, ln};
    return {0, 0, 0, ln};
}

/// The power along the shortest path: q negated when w < 0, then |q|^t (sin(t a) v/|v|, cos(t a))
/// with a = atan2(|v|, w) in [0, pi/2].
lquat pow_ref(const lquat& q0, ld t) {
    const lquat q = q0.w < 0 ? neg(q0) : q0;
    const ld a = xt::length(q.vec());
    const ld m = std::pow(xt::norm(q), t);
    if (!(a > 0)) return {0, 0, 0, m};
    const ld phi = t * std::atan2(a, q.w);
    return xt::make_lquat(q.vec() * (m * std::sin(phi) / a), m * std::cos(phi));
}

/// The principal power |q|^t exp(t log(q)/|log q| ...): no sign choice, a = atan2(|v|, w) in
/// [0, pi]. What GLM's pow means to compute (used only to characterize GLM).
lquat pow_principal_ref(const lquat& q, ld t) {
    const ld a = xt::length(q.vec());
    const ld m = std::pow(xt::norm(q), t);
    const ld phi = t * std::atan2(a, q.w);
    return xt::make_lquat(q.vec() * (m * std::sin(phi) / a), m * std::cos(phi));
}

/// The sign-chosen q of pow and sqrt: -q when w < 0.
template <class T>
Q<T> shortest(const Q<T>& q) {
    return q.w < T(0) ? -q : q;
}

// ---- error metrics (in eps of T) ---------------------------------------------------------------

template <class T>
ld min_normal() {
    return static_cast<ld>(std::numeric_limits<T>::min());
}

/// max_i |q_i - ref_i| over the four components; NaN if any difference is NaN.
ld max_diff_ld(const lquat& ref, const lquat& l) {
    const ld d[4] = {l.x - ref.x, l.y - ref.y, l.z - ref.z, l.w - ref.w};
    ld e = 0;
    for (const ld x : d) {
        if (std::isnan(x)) return std::numeric_limits<ld>::quiet_NaN();
        e = std::fmax(e, std::fabs(x));
    }
    return e;
}
template <class T>
ld max_diff(const lquat& ref, const Q<T>& q) {
    return max_diff_ld(ref, xt::to_ld(q));
}
/// The same for the vector parts only.
template <class T>
ld max_vec_diff(lvec3 ref, const xform::vec3<T>& v) {
    const lvec3 d = xt::to_ld(v) - ref;
    if (std::isnan(d.x) || std::isnan(d.y) || std::isnan(d.z)) return std::numeric_limits<ld>::quiet_NaN();
    return std::fmax(std::fmax(std::fabs(d.x), std::fabs(d.y)), std::fabs(d.z));
}

/// The error of q relative to the result's norm |ref|, in eps of T.
template <class T>
ld rel_err(const lquat& ref, const Q<T>& q) {
    return max_diff(ref, q) / (xt::eps<T>() * xt::norm(ref));
}
/// The vector part's error relative to its own length (floored at the smallest normal T), in eps.
template <class T>
ld vec_rel_err(const lquat& ref, const Q<T>& q) {
    return max_vec_diff(ref.vec(), q.vec()) / (xt::eps<T>() * std::fmax(xt::length(ref.vec()), min_normal<T>()));
}
/// The scalar part's error relative to max(1, |ref.w|), in eps: for log, whose ln|q| carries the
/// absolute error of |q|'s rounding.
template <class T>
ld scalar_err(const lquat& ref, const Q<T>& q) {
    const ld d = static_cast<ld>(q.w) - ref.w;
    if (std::isnan(d)) return std::numeric_limits<ld>::quiet_NaN();
    return std::fabs(d) / (xt::eps<T>() * std::fmax(1, std::fabs(ref.w)));
}

// ---- inputs ---------------------------------------------------------------------------------------

template <class T>
struct qcase {
    Q<T> q;
    std::string label;
};

template <class T>
ld denorm() {
    return static_cast<ld>(std::numeric_limits<T>::denorm_min());
}

/// General quaternions for log, pow and sqrt: q = n (sin(h) u, cos(h)) for half angles h from 0
/// to pi - 1e-8 (through denormal, 1e-20, 1e-8, sqrt(eps), 1e-4, generic, pi/2), norms n of 1,
/// 1 +- 1e-3, 3.7, 1e-10 and 1e10, the coordinate, diagonal and random axes u; each also negated
/// (so w < 0 near every angle); pure quaternions with w = +0 and w = -0.0; real ones (0, +-n);
/// vector parts of a few denormals. Rounded to T.
template <class T>
std::vector<qcase<T>> general_quats(xt::rng& r) {
    const std::vector<std::pair<std::string, ld>> halves = {
        {"0", 0},          {"denormal", denorm<T>()},      {"1e-20", 1e-20L},   {"1e-8", 1e-8L},
        {"sqrt(eps)", std::sqrt(xt::eps<T>())},             {"1e-4", 1e-4L},     {"0.3", 0.3L},
        {"1", 1},          {"pi/2 - 1e-4", pi_ld / 2 - 1e-4L}, {"2", 2},          {"pi - 1e-4", pi_ld - 1e-4L},
        {"pi - 1e-8", pi_ld - 1e-8L}};
    const std::vector<std::pair<std::string, ld>> norms = {{"1", 1},         {"1 - 1e-3", 1 - 1e-3L}, {"1 + 1e-3", 1 + 1e-3L},
                                                           {"3.7", 3.7L},    {"1e-10", 1e-10L},       {"1e10", 1e10L}};
    const std::vector<lvec3> axes = xt::axis_regimes<T>(r, 2);
    std::vector<qcase<T>> out;
    for (const auto& h : halves)
        for (const auto& n : norms)
            for (const lvec3& u : axes) {
                const Q<T> q = xt::from_ld<T>(xt::make_lquat(u * (n.second * std::sin(h.second)), n.second * std::cos(h.second)));
                const std::string lab = "half angle " + h.first + " |q| " + n.first + " axis " + str(u) + ": " + str(q);
                out.push_back({q, lab});
                out.push_back({-q, lab + " negated"});
            }
    for (const auto& n : norms)
        for (const lvec3& u : axes) {
            const xform::vec3<T> v = xt::from_ld<T>(u * n.second);
            out.push_back({Q<T>(v, T(0)), "pure, |q| " + n.first + ", " + str(v)});
            out.push_back({Q<T>(v, -T(0)), "pure with w = -0.0, |q| " + n.first + ", " + str(v)});
            out.push_back({Q<T>(xform::vec3<T>(), static_cast<T>(n.second)), "real " + n.first});
            out.push_back({Q<T>(xform::vec3<T>(), static_cast<T>(-n.second)), "real -" + n.first});
        }
    const T dn = std::numeric_limits<T>::denorm_min();
    for (const T w : {T(1), T(-1), T(0.5), T(-3)}) {
        out.push_back({Q<T>::from_xyzw(dn, 0, 0, w), "denormal v (dn, 0, 0), w " + str(w)});
        out.push_back({Q<T>::from_xyzw(dn, 2 * dn, -3 * dn, w), "denormal v (dn, 2dn, -3dn), w " + str(w)});
        out.push_back({Q<T>::from_xyzw(-5 * dn, 7 * dn, dn, w), "denormal v (-5dn, 7dn, dn), w " + str(w)});
    }
    return out;
}

/// Tangents (v, w) for exp: |v| from 0 to 10 (denormal, 1e-20, 1e-8, sqrt(eps), 1e-4, generic,
/// near pi, pi, beyond pi: 4, 2 pi, 10) and w of 0, -0.0, +-1e-3, +-1, +-ln(1e10) (|e^q| from
/// 1e-10 to 1e10).
template <class T>
std::vector<qcase<T>> tangents(xt::rng& r) {
    const std::vector<std::pair<std::string, ld>> lengths = {
        {"0", 0},     {"denormal", denorm<T>()}, {"1e-20", 1e-20L}, {"1e-8", 1e-8L},    {"sqrt(eps)", std::sqrt(xt::eps<T>())},
        {"1e-4", 1e-4L}, {"1e-2", 1e-2L},        {"0.3", 0.3L},     {"1", 1},           {"2", 2},
        {"pi - 1e-4", pi_ld - 1e-4L},            {"pi", pi_ld},     {"pi + 1e-4", pi_ld + 1e-4L},
        {"4", 4},     {"2 pi", 2 * pi_ld},       {"10", 10}};
    const ld l10 = std::log(1e10L);
    const std::vector<T> ws = {T(0), -T(0), T(1e-3), T(-1e-3), T(1), T(-1), static_cast<T>(l10), static_cast<T>(-l10)};
    const std::vector<lvec3> axes = xt::axis_regimes<T>(r, 2);
    std::vector<qcase<T>> out;
    for (const auto& len : lengths)
        for (const T w : ws)
            for (const lvec3& u : axes) {
                const Q<T> q(xt::from_ld<T>(u * len.second), w);
                out.push_back({q, "|v| " + len.first + " w " + str(w) + " axis " + str(u) + ": " + str(q)});
            }
    return out;
}

/// The half angle of q's rotation along the shortest path, atan2(|v|, |w|) in [0, pi/2].
template <class T>
ld short_half_angle(const Q<T>& q) {
    const lquat l = xt::to_ld(q);
    return std::atan2(xt::length(l.vec()), std::fabs(l.w));
}

// =================================================================================================
// exp
// =================================================================================================

TYPED_TEST(QuatExp, MatchesTheLongDoubleExponentialInEveryRegime) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1);
    worst_case upto_pi, beyond, vec_small;
    for (const auto& c : tangents<T>(r)) {
        const lquat ref = exp_ref(xt::to_ld(c.q));
        const Q<T> e = xform::exp(c.q);
        const ld a = xt::length(xt::to_ld(c.q.vec()));
        // The rounding of |v| (a relative error of about eps, so 3 eps absolute at pi and 10 at
        // |v| = 10) enters sin and cos: the error is stated in eps max(1, |v|).
        (a <= pi_ld + 1e-3L ? upto_pi : beyond).add(rel_err(ref, e) / std::fmax(1, a), [&] { return c.label; });
        // sin(a)/a v keeps tiny vector parts to their full relative accuracy.
        if (a <= 1) vec_small.add(vec_rel_err(ref, e), [&] { return c.label; });
    }
    record_measured(std::string("exp vs long double, |v| <= pi, in eps max(1, |v|), ") + type_name<T>() + " (" + upto_pi.where + ")", upto_pi.err);
    record_measured(std::string("exp vs long double, |v| in [4, 10], in eps |v|, ") + type_name<T>() + " (" + beyond.where + ")", beyond.err);
    record_measured(std::string("exp vector part relative, |v| <= 1, ") + type_name<T>() + " (" + vec_small.where + ")", vec_small.err);
    EXPECT_LE(upto_pi.err, 1) << upto_pi.where;  // 0.75 float, 0.84 double
    EXPECT_LE(beyond.err, 0.8) << beyond.where;  // 0.66 float, 0.64 double
    EXPECT_LE(vec_small.err, 1.25) << vec_small.where;  // 0.96 float, 0.96 double
}

TYPED_TEST(QuatExp, OfAPureQuaternionIsUnit) {
    using T = TypeParam;
    xt::rng r(2);
    worst_case w;
    for (const auto& c : tangents<T>(r)) {
        if (c.q.w != T(0)) continue;
        w.add(xt::unit_norm_error(xform::exp(c.q)) / xt::eps<T>(), [&] { return c.label; });
    }
    record_measured(std::string("exp of pure quaternions |1 - |q||, ") + type_name<T>() + " (" + w.where + ")", w.err);
    EXPECT_LE(w.err, 1) << w.where;  // 0.64 float, 0.73 double
}

TYPED_TEST(QuatExp, EdgesZeroRealTinyOverflowInfAndNan) {
    using T = TypeParam;
    const T dn = std::numeric_limits<T>::denorm_min();
    // e^0 = 1; a real q gives the real e^w; w = -0.0 is w = 0.
    EXPECT_EQ(xform::exp(Q<T>::zero()), Q<T>::identity());
    EXPECT_EQ(xform::exp(Q<T>(xform::vec3<T>(), -T(0))), Q<T>::identity());
    for (const T w : {T(1), T(-2), T(0.5), T(20)})
        EXPECT_EQ(xform::exp(Q<T>(xform::vec3<T>(), w)), Q<T>(xform::vec3<T>(), std::exp(w))) << w;
    // Tiny and denormal v: e^w (v, 1), never a zero quaternion.
    EXPECT_EQ(xform::exp(Q<T>::from_xyzw(dn, 0, -dn, 0)), Q<T>::from_xyzw(dn, 0, -dn, 1));
    EXPECT_EQ(xform::exp(Q<T>::from_xyzw(0, T(1e-20), 0, 0)), Q<T>::from_xyzw(0, T(1e-20), 0, 1));
    EXPECT_EQ(xform::exp(Q<T>::from_xyzw(T(1e-20), 0, 0, T(1))), Q<T>::from_xyzw(std::exp(T(1)) * T(1e-20), 0, 0, std::exp(T(1))));
    // Beyond w = 88 (float) / 709 (double) the scalar overflows to inf, a non-zero component to
    // inf, and a zero component to inf * 0 = NaN (documented).
    const T big = std::is_same_v<T, float> ? T(100) : T(1000);
    const Q<T> o = xform::exp(Q<T>::from_xyzw(T(0.5), 0, 0, big));
    EXPECT_EQ(o.w, xt::inf_v<T>()) << o;
    EXPECT_EQ(o.x, xt::inf_v<T>()) << o;
    EXPECT_TRUE(std::isnan(o.y) && std::isnan(o.z)) << o;
    // e^-inf = 0: the zero quaternion for a finite v.
    EXPECT_EQ(xform::exp(Q<T>::from_xyzw(T(0.3), T(-2), T(1), -xt::inf_v<T>())), Q<T>::zero());
    // An infinite v has no limit (sin and cos of inf): NaN.
    EXPECT_TRUE(any_nan(xform::exp(Q<T>::from_xyzw(xt::inf_v<T>(), 0, 0, 0))));
    // NaN in any component gives NaN.
    for (int i = 0; i < 4; ++i) {
        Q<T> q = Q<T>::from_xyzw(T(0.1), T(0.2), T(0.3), T(0.4));
        q.data()[i] = xt::nan_v<T>();
        EXPECT_TRUE(any_nan(xform::exp(q))) << i;
    }
}

// =================================================================================================
// log
// =================================================================================================

TYPED_TEST(QuatLog, MatchesThePrincipalLongDoubleLogarithmInEveryRegime) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(3);
    worst_case vec, scal;
    for (const auto& c : general_quats<T>(r)) {
        const lquat ref = log_ref(xt::to_ld(c.q));
        const Q<T> l = xform::log(c.q);
        // atan2(|v|, w)/|v| v: relative accuracy at every length, tiny and near pi included.
        vec.add(vec_rel_err(ref, l), [&] { return c.label; });
        scal.add(scalar_err(ref, l), [&] { return c.label; });
    }
    record_measured(std::string("log vector part relative, ") + type_name<T>() + " (" + vec.where + ")", vec.err);
    record_measured(std::string("log scalar part ln|q| in eps max(1, |ln|q||), ") + type_name<T>() + " (" + scal.where + ")", scal.err);
    EXPECT_LE(vec.err, 2) << vec.where;  // 1.57 float, 1.53 double
    EXPECT_LE(scal.err, 1.25) << scal.where;  // 0.81 float, 0.98 double
}

TYPED_TEST(QuatLog, VectorPartHasLengthInZeroToPi) {
    using T = TypeParam;
    xt::rng r(4);
    worst_case beyond_pi;
    for (const auto& c : general_quats<T>(r)) {
        const ld len = xt::length(xt::to_ld(xform::log(c.q).vec()));
        EXPECT_GE(len, 0) << c.label;
        beyond_pi.add((len - pi_ld) / (pi_ld * xt::eps<T>()), [&] { return c.label; });
    }
    // The rounded components of a vector of length pi may have a length a little beyond pi.
    record_measured(std::string("log |vector part| - pi, in eps pi, ") + type_name<T>() + " (" + beyond_pi.where + ")", beyond_pi.err);
    EXPECT_LE(beyond_pi.err, 2) << beyond_pi.where;  // 1.78 float, 1.24 double: the rounded components of (pi/|v|) v
}

TYPED_TEST(QuatLog, EdgesZeroRealNegativeRealInfAndNan) {
    using T = TypeParam;
    const T inf = xt::inf_v<T>();
    // log(0) = (0, 0, 0, -inf), for w = -0.0 too.
    for (const T w : {T(0), -T(0)}) {
        const Q<T> l = xform::log(Q<T>(xform::vec3<T>(), w));
        EXPECT_EQ(l.vec(), xform::vec3<T>()) << l;
        EXPECT_EQ(l.w, -inf) << l;
    }
    // Real q: (0, ln w) for w > 0; (pi, 0, 0, ln|w|) for w < 0 (the x axis, of all unit axes).
    EXPECT_EQ(xform::log(Q<T>::identity()), Q<T>::zero());
    EXPECT_EQ(xform::log(Q<T>(xform::vec3<T>(), T(3))), Q<T>(xform::vec3<T>(), std::log(T(3))));
    EXPECT_EQ(xform::log(Q<T>(xform::vec3<T>(), T(-1))), Q<T>::from_xyzw(xform::pi_v<T>, 0, 0, 0));
    EXPECT_EQ(xform::log(Q<T>(xform::vec3<T>(), T(-2))), Q<T>::from_xyzw(xform::pi_v<T>, 0, 0, std::log(T(2))));
    EXPECT_EQ(xform::log(Q<T>(xform::vec3<T>(), T(-1e-10))), Q<T>::from_xyzw(xform::pi_v<T>, 0, 0, std::log(T(1e-10))));
    // A pure unit quaternion: the rotation by pi, log = (pi/2 u, 0), w = -0.0 alike.
    for (const T w : {T(0), -T(0)}) {
        const Q<T> l = xform::log(Q<T>::from_xyzw(0, 1, 0, w));
        EXPECT_TRUE(xform::approx_equal(l, Q<T>::from_xyzw(0, xform::half_pi_v<T>, 0, 0), 1)) << l;
    }
    // Infinite components: |q| = inf, so ln|q| = +inf.
    EXPECT_EQ(xform::log(Q<T>(xform::vec3<T>(), -inf)), Q<T>::from_xyzw(xform::pi_v<T>, 0, 0, inf));
    EXPECT_EQ(xform::log(Q<T>::from_xyzw(inf, 0, 0, 1)).w, inf);
    EXPECT_EQ(xform::log(Q<T>(xform::vec3<T>(), inf)).w, inf);
    // NaN in any component gives NaN.
    for (int i = 0; i < 4; ++i) {
        Q<T> q = Q<T>::from_xyzw(T(0.1), T(0.2), T(0.3), T(0.4));
        q.data()[i] = xt::nan_v<T>();
        EXPECT_TRUE(any_nan(xform::log(q))) << i;
        Q<T> real = Q<T>(xform::vec3<T>(), T(2));
        real.data()[i] = xt::nan_v<T>();
        EXPECT_TRUE(any_nan(xform::log(real))) << i;
    }
}

// =================================================================================================
// pow
// =================================================================================================

template <class T>
std::vector<T> t_values() {
    return {T(0), T(1), T(-1), T(0.5), T(2), T(3), T(0.25), T(-0.3), T(1.7)};
}

TYPED_TEST(QuatPow, MatchesTheLongDoubleShortestPathPowerInEveryRegime) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(5);
    worst_case whole, vec;
    for (const auto& c : general_quats<T>(r)) {
        for (const T t : t_values<T>()) {
            const lquat ref = pow_ref(xt::to_ld(c.q), static_cast<ld>(t));
            const Q<T> p = xform::pow(c.q, t);
            whole.add(rel_err(ref, p), [&] { return c.label + " t " + str(t); });
            // For small angles, sin(t a) v/|v| keeps the vector part's relative accuracy (not
            // where the half angle itself is subnormal: PowOfASubnormalHalfAngleKeepsItsRelativeAccuracy).
            if (short_half_angle(c.q) <= 0.5L) vec.add(vec_rel_err(ref, p), [&] { return c.label + " t " + str(t); });
        }
    }
    record_measured(std::string("pow vs long double, ") + type_name<T>() + " (" + whole.where + ")", whole.err);
    record_measured(std::string("pow vector part relative, half angle <= 0.5, ") + type_name<T>() + " (" + vec.where + ")", vec.err);
    EXPECT_LE(whole.err, 3) << whole.where;  // 2.68 float, 2.66 double (t = 3 near a half angle of pi/2)
    EXPECT_LE(vec.err, 4) << vec.where;  // 2.21 float, 3.41 double
}

TYPED_TEST(QuatPow, IntegerPowersAreRepeatedProductsOfTheSignChosenQ) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(6);
    worst_case one, two, three, minus_one;
    for (const auto& c : general_quats<T>(r)) {
        const Q<T> s = shortest(c.q);
        const lquat l = xt::to_ld(s);
        // q^0 is the identity, exactly.
        EXPECT_EQ(xform::pow(c.q, T(0)), Q<T>::identity()) << c.label;
        // q^1 is q or -q, whichever has w >= 0.
        const Q<T> p1 = xform::pow(c.q, T(1));
        // (for pure q, cos(t * rounded pi/2) may be -0.37 eps in float: a sign left to rounding)
        EXPECT_GE(static_cast<ld>(p1.w), -xt::eps<T>() * xt::norm(l)) << c.label << " -> " << p1;
        one.add(rel_err(l, p1), [&] { return c.label; });
        two.add(rel_err(l * l, xform::pow(c.q, T(2))), [&] { return c.label; });
        three.add(rel_err(l * l * l, xform::pow(c.q, T(3))), [&] { return c.label; });
        const ld n2 = xt::norm(l) * xt::norm(l);
        minus_one.add(rel_err(scaled(xt::conj(l), 1 / n2), xform::pow(c.q, T(-1))), [&] { return c.label; });
    }
    record_measured(std::string("pow(q, 1) vs sign-chosen q, ") + type_name<T>() + " (" + one.where + ")", one.err);
    record_measured(std::string("pow(q, 2) vs q q, ") + type_name<T>() + " (" + two.where + ")", two.err);
    record_measured(std::string("pow(q, 3) vs q q q, ") + type_name<T>() + " (" + three.where + ")", three.err);
    record_measured(std::string("pow(q, -1) vs q^-1, ") + type_name<T>() + " (" + minus_one.where + ")", minus_one.err);
    EXPECT_LE(one.err, 1.5) << one.where;  // 1.08 float, 1.16 double
    EXPECT_LE(two.err, 2.75) << two.where;  // 1.90 float, 2.25 double
    EXPECT_LE(three.err, 3.25) << three.where;  // 2.49 float, 2.81 double
    EXPECT_LE(minus_one.err, 2.5) << minus_one.where;  // 2.24 float, 1.90 double
}

TYPED_TEST(QuatPow, OfAUnitQuaternionIsSlerpFromTheIdentity) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7);
    std::vector<Q<T>> qs;
    for (const auto& c : general_quats<T>(r))
        if (std::fabs(xt::norm(xt::to_ld(c.q)) - 1) < 4 * xt::eps<T>()) qs.push_back(c.q);
    for (int i = 0; i < 100; ++i) qs.push_back(xt::random_unit_quat<T>(r));
    // In eps max(1, |t|): both scale the angle by t, and its rounding with it.
    worst_case w;
    for (const Q<T>& q : qs)
        for (const T t : {T(0), T(1), T(-1), T(0.5), T(2), T(3), T(0.25), T(-0.1), T(1.1)})
            w.add(max_diff(xt::to_ld(xform::slerp(Q<T>::identity(), q, t)), xform::pow(q, t)) / (xt::eps<T>() * std::fmax(1, std::fabs(static_cast<ld>(t)))),
                  [&] { return str(q) + " t " + str(t); });
    record_measured(std::string("pow(q, t) vs slerp(1, q, t), unit q, in eps max(1, |t|), ") + type_name<T>() + " (" + w.where + ")", w.err);
    EXPECT_LE(w.err, 4.5) << w.where;  // 4.00 float, 3.50 double
}

TYPED_TEST(QuatPow, PowOfPowIsPowOfTheProductForExponentsUpToOne) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(8);
    // Exponents whose products are exact in T; |a| <= 1 keeps pow(q, a) on the short side.
    const std::vector<std::pair<T, T>> ab = {{T(0.5), T(0.5)}, {T(0.5), T(-0.5)}, {T(-0.25), T(0.75)}, {T(0.75), T(0.5)},
                                             {T(0.5), T(2)},   {T(1), T(0.3)},    {T(-1), T(-1)}};
    worst_case w;
    for (const auto& c : general_quats<T>(r)) {
        for (const auto& p : ab) {
            const Q<T> inner = xform::pow(c.q, p.first);
            // pow(q, a) a rotation by pi (w within rounding of 0, as pow(pure q, +-1)): its sign
            // is rounding's choice, and pow(., b) turns the other of the two equally short ways.
            if (std::fabs(static_cast<ld>(inner.w)) <= 4 * xt::eps<T>() * xt::norm(xt::to_ld(inner))) continue;
            const Q<T> lhs = xform::pow(inner, p.second);
            const Q<T> rhs = xform::pow(c.q, p.first * p.second);
            w.add(rel_err(xt::to_ld(rhs), lhs), [&] { return c.label + " a " + str(p.first) + " b " + str(p.second); });
        }
    }
    record_measured(std::string("pow(pow(q, a), b) vs pow(q, a b), ") + type_name<T>() + " (" + w.where + ")", w.err);
    EXPECT_LE(w.err, 3) << w.where;  // 2.50 float, 2.58 double
}

TYPED_TEST(QuatPow, EdgesZeroRealMinusZeroAndNan) {
    using T = TypeParam;
    // The zero quaternion: 0 for t > 0, the identity for t == 0, (0, inf) for t < 0.
    EXPECT_EQ(xform::pow(Q<T>::zero(), T(0.5)), Q<T>::zero());
    EXPECT_EQ(xform::pow(Q<T>::zero(), T(3)), Q<T>::zero());
    EXPECT_EQ(xform::pow(Q<T>::zero(), T(0)), Q<T>::identity());
    EXPECT_EQ(xform::pow(Q<T>::zero(), T(-1)), Q<T>(xform::vec3<T>(), xt::inf_v<T>()));
    // A real q: the real |w|^t (a negative real is the same rotation as its negation).
    EXPECT_EQ(xform::pow(Q<T>(xform::vec3<T>(), T(4)), T(0.5)), Q<T>(xform::vec3<T>(), T(2)));
    EXPECT_EQ(xform::pow(Q<T>(xform::vec3<T>(), T(-4)), T(0.5)), Q<T>(xform::vec3<T>(), T(2)));
    EXPECT_EQ(xform::pow(Q<T>(xform::vec3<T>(), T(-2)), T(3)), Q<T>(xform::vec3<T>(), T(8)));
    // w = -0.0 takes no flip: pow((u, -0), 1) is (u, +-0), the rotation by pi.
    const Q<T> p = xform::pow(Q<T>::from_xyzw(0, 0, 1, -T(0)), T(1));
    EXPECT_TRUE(xform::approx_equal(p, Q<T>::from_xyzw(0, 0, 1, 0), 1)) << p;
    // NaN in any component, or in t, gives NaN.
    for (int i = 0; i < 4; ++i) {
        Q<T> q = Q<T>::from_xyzw(T(0.1), T(0.2), T(0.3), T(0.4));
        q.data()[i] = xt::nan_v<T>();
        EXPECT_TRUE(any_nan(xform::pow(q, T(0.5)))) << i;
        Q<T> real = Q<T>(xform::vec3<T>(), T(2));
        real.data()[i] = xt::nan_v<T>();
        EXPECT_TRUE(any_nan(xform::pow(real, T(0.5)))) << i;
    }
    EXPECT_TRUE(any_nan(xform::pow(Q<T>::from_xyzw(T(0.1), T(0.2), T(0.3), T(0.4)), xt::nan_v<T>())));
    EXPECT_TRUE(any_nan(xform::pow(Q<T>::identity(), xt::nan_v<T>())));
}

// =================================================================================================
// sqrt
// =================================================================================================

TYPED_TEST(QuatSqrt, MatchesTheLongDoublePowerOfOneHalfInEveryRegime) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(9);
    worst_case whole, vec, vs_pow;
    for (const auto& c : general_quats<T>(r)) {
        const lquat ref = pow_ref(xt::to_ld(c.q), 0.5L);
        const Q<T> s = xform::sqrt(c.q);
        whole.add(rel_err(ref, s), [&] { return c.label; });
        vec.add(vec_rel_err(ref, s), [&] { return c.label; });  // v / (2 sqrt(h)): relative everywhere
        vs_pow.add(rel_err(xt::to_ld(xform::pow(c.q, T(0.5))), s), [&] { return c.label; });
    }
    record_measured(std::string("sqrt vs long double, ") + type_name<T>() + " (" + whole.where + ")", whole.err);
    record_measured(std::string("sqrt vector part relative, ") + type_name<T>() + " (" + vec.where + ")", vec.err);
    record_measured(std::string("sqrt vs pow(q, 1/2), ") + type_name<T>() + " (" + vs_pow.where + ")", vs_pow.err);
    EXPECT_LE(whole.err, 1) << whole.where;  // 0.81 float, 0.74 double (the header promises 2)
    EXPECT_LE(vec.err, 1.5) << vec.where;  // 1.15 float, 1.04 double
    EXPECT_LE(vs_pow.err, 1.5) << vs_pow.where;  // 1.04 float, 1.04 double
}

TYPED_TEST(QuatSqrt, SquaredIsQForNonNegativeWAndMinusQForNegativeW) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(10);
    worst_case w;
    for (const auto& c : general_quats<T>(r)) {
        const Q<T> s = xform::sqrt(c.q);
        EXPECT_FALSE(std::signbit(s.w)) << c.label << " -> " << s;
        const lquat l = xt::to_ld(s);
        const lquat target = c.q.w < T(0) ? neg(xt::to_ld(c.q)) : xt::to_ld(c.q);
        w.add(max_diff_ld(target, l * l) / (xt::eps<T>() * xt::norm(target)), [&] { return c.label; });
    }
    record_measured(std::string("sqrt(q)^2 vs q or -q, ") + type_name<T>() + " (" + w.where + ")", w.err);
    EXPECT_LE(w.err, 2) << w.where;  // 1.57 float, 1.57 double
}

TYPED_TEST(QuatSqrt, EdgesZeroRealPureAndNan) {
    using T = TypeParam;
    EXPECT_EQ(xform::sqrt(Q<T>::zero()), Q<T>::zero());
    EXPECT_EQ(xform::sqrt(Q<T>(xform::vec3<T>(), -T(0))), Q<T>::zero());
    EXPECT_EQ(xform::sqrt(Q<T>::identity()), Q<T>::identity());
    EXPECT_EQ(xform::sqrt(Q<T>(xform::vec3<T>(), T(4))), Q<T>(xform::vec3<T>(), T(2)));
    EXPECT_EQ(xform::sqrt(Q<T>(xform::vec3<T>(), T(-4))), Q<T>(xform::vec3<T>(), T(2)));  // squared: 4 = -q
    // The rotation by pi about y halves to the rotation by pi/2.
    const T h = static_cast<T>(std::sqrt(0.5L));
    EXPECT_TRUE(xform::approx_equal(xform::sqrt(Q<T>::from_xyzw(0, 1, 0, 0)), Q<T>::from_xyzw(0, h, 0, h), 1));
    EXPECT_TRUE(xform::approx_equal(xform::sqrt(Q<T>::from_xyzw(0, 1, 0, -T(0))), Q<T>::from_xyzw(0, h, 0, h), 1));
    for (int i = 0; i < 4; ++i) {
        Q<T> q = Q<T>::from_xyzw(T(0.1), T(0.2), T(0.3), T(0.4));
        q.data()[i] = xt::nan_v<T>();
        EXPECT_TRUE(any_nan(xform::sqrt(q))) << i;
    }
}

// =================================================================================================
// identities between them
// =================================================================================================

TYPED_TEST(QuatExpLogIdentities, ExpOfLogIsQ) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(11);
    worst_case whole, vec;
    for (const auto& c : general_quats<T>(r)) {
        const Q<T> l = xform::log(c.q);
        const Q<T> e = xform::exp(l);
        const lquat q = xt::to_ld(c.q);
        // log's ln|q| and angle carry absolute errors of about eps |ln|q|| and eps pi, which exp
        // turns into relative ones: the error is stated in eps max(1, |log q|).
        const ld scale = std::fmax(1, xt::norm(log_ref(q)));
        whole.add(rel_err(q, e) / scale, [&] { return c.label; });
        // Away from pi (where sin of the angle is small) and while log's vector part is normal
        // (a denormal log cannot carry relative accuracy back), the vector part round-trips too.
        if (std::atan2(xt::length(q.vec()), q.w) <= 1 && xform::length(l.vec()) >= std::numeric_limits<T>::min())
            vec.add(vec_rel_err(q, e) / scale, [&] { return c.label; });
    }
    record_measured(std::string("exp(log(q)) vs q, in eps max(1, |log q|), ") + type_name<T>() + " (" + whole.where + ")", whole.err);
    record_measured(std::string("exp(log(q)) vector part relative, angle <= 1, ") + type_name<T>() + " (" + vec.where + ")", vec.err);
    EXPECT_LE(whole.err, 2.5) << whole.where;  // 2.09 float, 1.58 double
    EXPECT_LE(vec.err, 2) << vec.where;  // 1.42 float, 1.49 double
}

TYPED_TEST(QuatExpLogIdentities, LogOfExpIsQBelowPi) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(12);
    worst_case vec, scal;
    for (const auto& c : tangents<T>(r)) {
        const lquat q = xt::to_ld(c.q);
        if (!(xt::length(q.vec()) < pi_ld - 1e-5L)) continue;
        const Q<T> l = xform::log(xform::exp(c.q));
        vec.add(vec_rel_err(q, l), [&] { return c.label; });
        scal.add(scalar_err(q, l), [&] { return c.label; });
    }
    record_measured(std::string("log(exp(q)) vector part relative, |v| < pi, ") + type_name<T>() + " (" + vec.where + ")", vec.err);
    record_measured(std::string("log(exp(q)) scalar part, ") + type_name<T>() + " (" + scal.where + ")", scal.err);
    EXPECT_LE(vec.err, 2.5) << vec.where;  // 2.00 float, 1.56 double
    EXPECT_LE(scal.err, 1.75) << scal.where;  // 1.19 float, 1.50 double
}

TYPED_TEST(QuatExpLogIdentities, ExpOfHalfARotationVectorIsQuatFromRotationVector) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(13);
    worst_case whole, vec;
    std::vector<T> angles = xt::angle_regimes<T>();
    for (const T a : {static_cast<T>(2 * pi_ld), T(10), T(-4)}) angles.push_back(a);
    for (const T a : angles)
        for (const lvec3& u : xt::axis_regimes<T>(r, 3)) {
            const xform::vec3<T> phi = xt::from_ld<T>(u * static_cast<ld>(a));
            if (xform::length(phi) > T(0) && xform::length(phi) < std::numeric_limits<T>::min()) continue;  // phi/2 would round
            const Q<T> e = xform::exp(Q<T>::pure(phi * T(0.5)));
            const Q<T> f = xform::quat_from_rotation_vector(phi);
            whole.add(max_diff(xt::to_ld(f), e) / xt::eps<T>(), [&] { return str(phi); });
            if (std::fabs(a) <= 1) vec.add(vec_rel_err(xt::to_ld(f), e), [&] { return str(phi); });
        }
    record_measured(std::string("exp((phi/2, 0)) vs quat_from_rotation_vector(phi), ") + type_name<T>() + " (" + whole.where + ")", whole.err);
    record_measured(std::string("  vector part relative, |phi| <= 1, ") + type_name<T>() + " (" + vec.where + ")", vec.err);
    EXPECT_LE(whole.err, 0.5) << whole.where;  // 0: the same sin and cos of the same half angle, bitwise equal
    EXPECT_LE(vec.err, 0.5) << vec.where;  // 0
}

// =================================================================================================
// Header defects found by this suite and fixed in quat_exp.hpp: each asserts the documented
// result on the inputs that failed before the fix.
// =================================================================================================

TYPED_TEST(QuatLog, LogOfATinyVectorPartWithNonPositiveWIsFinite) {
    using T = TypeParam;
    // atan2(|v|, w)/|v| overflows once |v| < pi/max_T (9.2e-39 float, 1.7e-308 double) with
    // w <= 0: v * inf gave inf and 0 * inf NaN, e.g. log((dn, 0, 0, -3)) = (inf, NaN, NaN, ln 3)
    // instead of (pi, 0, 0, ln 3). (v/|v|) * atan2(|v|, w) stays finite.
    const T dn = std::numeric_limits<T>::denorm_min();
    const T tiny = std::numeric_limits<T>::min() / 4;
    for (const Q<T>& q : {Q<T>::from_xyzw(dn, 0, 0, -3), Q<T>::from_xyzw(0, tiny, 0, -1), Q<T>::from_xyzw(dn, 2 * dn, -3 * dn, -1),
                          Q<T>::from_xyzw(dn, 0, 0, 0), Q<T>::from_xyzw(0, 0, tiny, 0)}) {
        const Q<T> l = xform::log(q);
        EXPECT_FALSE(any_nan(l)) << q << " -> " << l;
        EXPECT_LE(vec_rel_err(log_ref(xt::to_ld(q)), l), 2) << q << " -> " << l;
        EXPECT_LE(scalar_err(log_ref(xt::to_ld(q)), l), 1) << q << " -> " << l;
    }
}

TYPED_TEST(QuatLog, LogOfPositiveInfinityIsRealInfinity) {
    using T = TypeParam;
    // The header documents (0, ln w) for a real q with w > 0; for w = +inf the vector part was
    // v * 0 * w = 0 * inf = NaN: (NaN, NaN, NaN, inf).
    EXPECT_EQ(xform::log(Q<T>(xform::vec3<T>(), xt::inf_v<T>())), Q<T>(xform::vec3<T>(), xt::inf_v<T>()));
}

TYPED_TEST(QuatSqrt, SqrtOfPositiveInfinityIsPowOfOneHalf) {
    using T = TypeParam;
    // sqrt is documented as pow(q, 1/2); pow((0, inf), 0.5) = (0, inf) but sqrt gave
    // (0, 0, 0, h / sqrt(h)) = inf / inf = NaN.
    const Q<T> q(xform::vec3<T>(), xt::inf_v<T>());
    EXPECT_EQ(xform::pow(q, T(0.5)), q);
    EXPECT_EQ(xform::sqrt(q), q) << xform::sqrt(q);
}

TYPED_TEST(QuatPow, PowOfASubnormalHalfAngleKeepsItsRelativeAccuracy) {
    using T = TypeParam;
    // With the half angle |v|/w below the smallest normal T, atan2(|v|, w) is subnormal and keeps
    // only a few bits, and |q|^t / |v| scaled it back into a normal vector part. Measured before:
    // q = (|q| h, 0, 0, |q|), |q| = 1e10 or 1e5, t = 1, 1.7, 3: the vector part of pow(q, t) is
    // off by 45 to 73 eps at h = 1e-40 and by up to 1.6e5 eps (2%) at h = 1e-44 (float); 14 to
    // 26 eps at h = 1e-310 and up to 5.3e13 eps (1.2%) at h = 1e-322 (double); pow(q, 1) != q
    // included. Fixed by taking sin(t alpha)/|v| as t (sin(t alpha)/(t alpha)) (alpha/|v|), with
    // alpha/|v| = 1/w when alpha is subnormal.
    const bool f = std::is_same_v<T, float>;
    worst_case w;
    for (const ld h : {f ? 1e-40L : 1e-310L, f ? 1e-44L : 1e-322L})
        for (const ld n : {1e10L, 1e5L})
            for (const T t : {T(1), T(1.7), T(3)}) {
                const Q<T> q = xt::from_ld<T>(lquat{n * h, 0, 0, n});
                const Q<T> p = xform::pow(q, t);
                w.add(vec_rel_err(pow_ref(xt::to_ld(q), static_cast<ld>(t)), p), [&] { return str(q) + " t " + str(t) + " -> " + str(p); });
            }
    record_measured(std::string("pow vector part relative, subnormal half angle, ") + type_name<T>() + " (" + w.where + ")", w.err);
    EXPECT_LE(w.err, 4) << w.where;
}

// =================================================================================================
// GLM 0.9.9.8: glm::exp, glm::log, glm::pow, glm::sqrt (ext/quaternion_exponential.inl)
// =================================================================================================

template <class T>
Q<T> glm_exp(const Q<T>& q) {
    return xform::from_glm(glm::exp(xform::to_glm(q)));
}
template <class T>
Q<T> glm_log(const Q<T>& q) {
    return xform::from_glm(glm::log(xform::to_glm(q)));
}
template <class T>
Q<T> glm_pow(const Q<T>& q, T t) {
    return xform::from_glm(glm::pow(xform::to_glm(q), t));
}
template <class T>
Q<T> glm_sqrt(const Q<T>& q) {
    return xform::from_glm(glm::sqrt(xform::to_glm(q)));
}

/// A unit quaternion of half angle h about u, rounded to T.
template <class T>
Q<T> unit_q(lvec3 u, ld h, ld n = 1) {
    return xt::from_ld<T>(xt::make_lquat(u * (n * std::sin(h)), n * std::cos(h)));
}

TYPED_TEST(QuatExpVsGlm, ExpAgreesForPureQuaternionsAtGenericAngles) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(20);
    worst_case ours, theirs, between;
    for (const ld a : {1e-3L, 1e-2L, 0.3L, 1.0L, 2.0L, pi_ld - 1e-4L, pi_ld, 4.0L, 2 * pi_ld, 10.0L})
        for (const lvec3& u : xt::axis_regimes<T>(r, 4)) {
            const Q<T> q = Q<T>::pure(xt::from_ld<T>(u * a));
            const lquat ref = exp_ref(xt::to_ld(q));
            const Q<T> g = glm_exp(q), x = xform::exp(q);
            // In eps max(1, |v|): the rounding of |v| enters sin and cos (see QuatExp above).
            const ld scale = std::fmax(1, a);
            theirs.add(rel_err(ref, g) / scale, [&] { return str(q); });
            ours.add(rel_err(ref, x) / scale, [&] { return str(q); });
            between.add(max_diff(xt::to_ld(g), x) / (xt::eps<T>() * scale), [&] { return str(q); });
        }
    record_measured(std::string("glm::exp vs long double, w = 0, |v| in [1e-3, 10], in eps max(1, |v|), ") + type_name<T>() + " (" + theirs.where + ")", theirs.err);
    record_measured(std::string("glm::exp vs xform::exp, w = 0, ") + type_name<T>() + " (" + between.where + ")", between.err);
    record_measured(std::string("xform::exp vs long double, same inputs, ") + type_name<T>() + " (" + ours.where + ")", ours.err);
    EXPECT_LE(ours.err, 1) << ours.where;  // 0.71 float, 0.81 double
    EXPECT_LE(theirs.err, 1) << theirs.where;  // 0.76 float, 0.70 double
    EXPECT_LE(between.err, 1.5) << between.where;  // 0.65 float, 0.65 double; 1.20 with clang 16 (FMA contracted otherwise)
}

TYPED_TEST(QuatExpVsGlm, GlmExpIgnoresW) {
    using T = TypeParam;
    xt::rng r(21);
    worst_case ours;
    ld least_err = std::numeric_limits<ld>::infinity();
    std::string where;
    for (const T w : {T(1), T(-1), T(0.5), T(2)})
        for (const ld a : {1e-2L, 0.3L, 1.0L, 2.0L})
            for (const lvec3& u : xt::axis_regimes<T>(r, 1)) {
                const Q<T> q(xt::from_ld<T>(u * a), w);
                const lquat ref = exp_ref(xt::to_ld(q));
                ours.add(rel_err(ref, xform::exp(q)), [&] { return str(q); });
                // GLM returns exp((v, 0)), whatever w: off by the factor e^w.
                const Q<T> g = glm_exp(q);
                EXPECT_TRUE(xform::approx_equal(g, glm_exp(Q<T>::pure(q.vec())), 1)) << q;
                const ld e = max_diff(ref, g) / xt::norm(ref);
                if (e < least_err) {
                    least_err = e;
                    where = str(q);
                }
            }
    record_measured(std::string("xform::exp vs long double, w != 0, ") + type_name<T>() + " (" + ours.where + ")", ours.err);
    EXPECT_LE(ours.err, 2) << ours.where;  // 1.34 float, 1.77 double
    EXPECT_GT(least_err, 0.2L) << where;
    const Q<T> q1(xform::vec3<T>(T(0.3), 0, 0), T(1));
    const lquat ref1 = exp_ref(xt::to_ld(q1));
    const ld e1 = max_diff(ref1, glm_exp(q1)) / xt::norm(ref1);
    const ld ratio = xt::norm(xt::to_ld(glm_exp(q1))) / xt::norm(ref1);
    EXPECT_NEAR(static_cast<double>(ratio), std::exp(-1.0), 1e-6);
    record_glm_defect(std::string("glm::exp ignores w, ") + type_name<T>(),
                      "exp(((0.3, 0, 0), 1)): |glm| / |e^q| = " + str(static_cast<double>(ratio)) + " (e^-w), component error " +
                          str(static_cast<double>(e1)) + " of |e^q|; at least " + str(static_cast<double>(least_err)) +
                          " over w in {+-1, 0.5, 2} (" + where + ")");
}

TYPED_TEST(QuatExpVsGlm, GlmExpReturnsTheZeroQuaternionBelowEps) {
    using T = TypeParam;
    const T eps = std::numeric_limits<T>::epsilon();
    const T dn = std::numeric_limits<T>::denorm_min();
    for (const T a : {T(0), dn, T(1e-20), eps / 4, eps * T(0.99)}) {
        const Q<T> q = Q<T>::from_xyzw(0, a, 0, 0);
        const Q<T> g = glm_exp(q);
        EXPECT_EQ(g, Q<T>::zero()) << a;  // a value-initialized qua: (0, 0, 0, 0), not even the identity
        // xform: (v, 1), the vector part exact.
        EXPECT_EQ(xform::exp(q), Q<T>::from_xyzw(0, a, 0, 1)) << a;
    }
    // From |v| = eps on GLM is right again.
    const Q<T> q = Q<T>::from_xyzw(0, 2 * eps, 0, 0);
    EXPECT_LE(vec_rel_err(exp_ref(xt::to_ld(q)), glm_exp(q)), 0.5);  // measured 0 float, 8e-8 double
    record_glm_defect(std::string("glm::exp returns (0, 0, 0, 0) for |v| < eps, ") + type_name<T>(),
                      "exp((0, 0, 0, 0)) and exp((0, " + str(eps / 4) + ", 0, 0)) are the zero quaternion: error 1 (the whole unit result, |e^q| = 1); the vector part is lost below |v| = " + str(eps));
}

TYPED_TEST(QuatExpVsGlm, LogAgreesForUnitishQuaternionsAtGenericAngles) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(22);
    worst_case vec_g, scal_g, vec_x, scal_x;
    for (const ld h : {1e-3L, 1e-2L, 0.3L, 1.0L, pi_ld / 2, 2.0L, 3.0L, pi_ld - 1e-3L})
        for (const ld n : {1.0L, 1 - 1e-3L, 1 + 1e-3L})
            for (const lvec3& u : xt::axis_regimes<T>(r, 3)) {
                const Q<T> q = unit_q<T>(u, h, n);
                const lquat ref = log_ref(xt::to_ld(q));
                const Q<T> g = glm_log(q), x = xform::log(q);
                vec_g.add(vec_rel_err(ref, g), [&] { return str(q); });
                scal_g.add(scalar_err(ref, g), [&] { return str(q); });
                vec_x.add(vec_rel_err(ref, x), [&] { return str(q); });
                scal_x.add(scalar_err(ref, x), [&] { return str(q); });
            }
    record_measured(std::string("glm::log vector part, half angle in [1e-3, pi - 1e-3], ") + type_name<T>() + " (" + vec_g.where + ")", vec_g.err);
    record_measured(std::string("glm::log scalar part, |q| = 1 +- 1e-3, ") + type_name<T>() + " (" + scal_g.where + ")", scal_g.err);
    EXPECT_LE(vec_g.err, 2) << vec_g.where;  // 1.54 float, 1.29 double
    EXPECT_LE(scal_g.err, 1.25) << scal_g.where;  // 0.93 float, 0.94 double
    record_measured(std::string("xform::log vector part, same inputs, ") + type_name<T>() + " (" + vec_x.where + ")", vec_x.err);
    record_measured(std::string("xform::log scalar part, same inputs, ") + type_name<T>() + " (" + scal_x.where + ")", scal_x.err);
    EXPECT_LE(vec_x.err, 2) << vec_x.where;  // 1.53 float, 1.29 double
    EXPECT_LE(scal_x.err, 1) << scal_x.where;  // 0.78 float, 0.75 double
}

TYPED_TEST(QuatExpVsGlm, GlmLogDropsTheVectorPartBelowEps) {
    using T = TypeParam;
    const T eps = std::numeric_limits<T>::epsilon();
    // |v| = eps/4 with w > 0: GLM returns (0, 0, 0, ln w), the vector part lost (relative error 1).
    const Q<T> q = Q<T>::from_xyzw(0, eps / 4, 0, 1);
    const lquat ref = log_ref(xt::to_ld(q));
    const Q<T> g = glm_log(q);
    EXPECT_EQ(g.vec(), xform::vec3<T>()) << g;
    const ld eg = vec_rel_err(ref, g) * xt::eps<T>();
    EXPECT_GT(eg, 0.99L);
    EXPECT_LE(vec_rel_err(ref, xform::log(q)), 0.5);  // 2e-9 float, 0 double
    // With w < 0 GLM returns (pi, 0, 0, ln|w|) whatever v's direction: for v along y the log is
    // about (0, pi, 0): a vector error of pi sqrt(2).
    const Q<T> qn = Q<T>::from_xyzw(0, eps / 4, 0, -1);
    const lquat refn = log_ref(xt::to_ld(qn));
    const Q<T> gn = glm_log(qn);
    EXPECT_EQ(gn.vec(), xform::vec3<T>(xform::pi_v<T>, 0, 0)) << gn;
    const ld egn = xt::length(xt::to_ld(gn.vec()) - refn.vec());
    EXPECT_GT(egn, 4.0L);
    EXPECT_LE(vec_rel_err(refn, xform::log(qn)), 0.5);  // 0.10 float, 0.31 double
    record_glm_defect(std::string("glm::log drops the vector part below |v| = eps, ") + type_name<T>(),
                      "log((0, " + str(eps / 4) + ", 0, 1)) = (0, 0, 0, 0): vector relative error " + str(static_cast<double>(eg)) +
                          "; log((0, " + str(eps / 4) + ", 0, -1)) = (pi, 0, 0, 0) for a log along y: vector error " + str(static_cast<double>(egn)) + " (pi sqrt 2)");
}

TYPED_TEST(QuatExpVsGlm, GlmLogOfZeroIsAllPlusInfinity) {
    using T = TypeParam;
    const Q<T> g = glm_log(Q<T>::zero());
    const T inf = xt::inf_v<T>();
    EXPECT_EQ(g, Q<T>::from_xyzw(inf, inf, inf, inf)) << g;
    const Q<T> x = xform::log(Q<T>::zero());
    EXPECT_EQ(x.vec(), xform::vec3<T>());
    EXPECT_EQ(x.w, -inf);
    record_glm_defect(std::string("glm::log(0), ") + type_name<T>(),
                      "(inf, inf, inf, +inf) where ln|0| = -inf and the vector part is 0: xform gives (0, 0, 0, -inf)");
}

TYPED_TEST(QuatExpVsGlm, GlmLogSquaresTheNormAndOverflows) {
    using T = TypeParam;
    // GLM takes ln|q| as ln(|v|^2 + w^2)/2: inf once |q|^2 overflows (|q| > 1.8e19 float, 1.3e154 double).
    const ld n = std::is_same_v<T, float> ? 1e20L : 1e160L;
    const Q<T> q = unit_q<T>(lvec3{0, 0, 1}, 0.3L, n);
    const lquat ref = log_ref(xt::to_ld(q));
    const Q<T> g = glm_log(q);
    EXPECT_EQ(g.w, xt::inf_v<T>()) << g;
    EXPECT_LE(scalar_err(ref, xform::log(q)), 0.5);  // 0.08 float, 0.22 double
    EXPECT_LE(vec_rel_err(ref, xform::log(q)), 1);  // 0.37 float, 0.76 double
    record_glm_defect(std::string("glm::log scalar part overflows, ") + type_name<T>(),
                      "|q| = " + str(static_cast<double>(n)) + ": ln|q| = +inf instead of " + str(static_cast<double>(ref.w)));
}

TYPED_TEST(QuatExpVsGlm, PowAgreesForPositiveWAtGenericAngles) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(23);
    worst_case theirs, ours;
    for (const ld h : {1e-2L, 0.1L, 0.3L, 0.5L, 1.0L, 1.5L})
        for (const ld n : {1.0L, 1 - 1e-3L, 1 + 1e-3L, 3.7L})
            for (const lvec3& u : xt::axis_regimes<T>(r, 3)) {
                const Q<T> q = unit_q<T>(u, h, n);
                for (const T t : {T(1), T(-1), T(0.5), T(2), T(3), T(0.3)}) {
                    const lquat ref = pow_ref(xt::to_ld(q), static_cast<ld>(t));
                    theirs.add(rel_err(ref, glm_pow(q, t)), [&] { return str(q) + " t " + str(t); });
                    ours.add(rel_err(ref, xform::pow(q, t)), [&] { return str(q) + " t " + str(t); });
                }
                EXPECT_EQ(glm_pow(q, T(0)), Q<T>::identity());
            }
    record_measured(std::string("glm::pow vs long double, w > 0, half angle in [1e-2, 1.5], ") + type_name<T>() + " (" + theirs.where + ")", theirs.err);
    record_measured(std::string("xform::pow same inputs, ") + type_name<T>() + " (" + ours.where + ")", ours.err);
    EXPECT_LE(theirs.err, 4.5) << theirs.where;  // 4.00 float (-ffp-contract=off), 3.12 double
    EXPECT_LE(ours.err, 2.75) << ours.where;  // 2.29 float, 2.18 double
}

TYPED_TEST(QuatExpVsGlm, GlmPowReturnsARealBelowSqrtEps) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(24);
    // GLM returns (pow(w, t), 0, 0, 0) when |v|^2 < eps: find the largest |v| where it does.
    const lvec3 u = r.unit_vector();
    ld largest_real = 0;
    const ld se = std::sqrt(xt::eps<T>());
    for (ld a = se / 8; a < se * 8; a *= 1.01L) {
        const Q<T> q = unit_q<T>(u, a);
        if (glm_pow(q, T(0.5)).vec() == xform::vec3<T>()) largest_real = a;
    }
    EXPECT_GT(largest_real, se / 1.02L);
    EXPECT_LT(largest_real, se * 1.02L);
    // At |v| = sqrt(eps)/2 the vector part is lost (relative error 1); xform keeps it.
    const Q<T> q = unit_q<T>(u, se / 2);
    for (const T t : {T(0.5), T(2), T(3), T(-1)}) {
        const lquat ref = pow_ref(xt::to_ld(q), static_cast<ld>(t));
        EXPECT_EQ(glm_pow(q, t).vec(), xform::vec3<T>()) << t;
        EXPECT_LE(vec_rel_err(ref, xform::pow(q, t)), 1.25) << t;  // up to 1.02 over 200 seeds (the axis is random)
    }
    record_glm_defect(std::string("glm::pow returns a real below |v| = sqrt(eps), ") + type_name<T>(),
                      "(pow(w, t), 0, 0, 0) for |v| up to " + str(static_cast<double>(largest_real)) + " (rotation angles below " +
                          str(static_cast<double>(2 * largest_real)) + " rad): vector part lost, relative error 1");
}

TYPED_TEST(QuatExpVsGlm, GlmPowOfNegativeWTinyVIsNan) {
    using T = TypeParam;
    // The same real branch takes pow(w, t) of a negative w: NaN for non-integer t.
    const T a = static_cast<T>(std::sqrt(xt::eps<T>()) / 4);
    const Q<T> q = Q<T>::from_xyzw(a, 0, 0, -1);
    const Q<T> g = glm_pow(q, T(0.5));
    EXPECT_TRUE(std::isnan(g.w)) << g;
    EXPECT_LE(rel_err(pow_ref(xt::to_ld(q), 0.5L), xform::pow(q, T(0.5))), 0.5);  // 0.008
    record_glm_defect(std::string("glm::pow(q, 0.5) NaN for w < 0 and |v| < sqrt(eps), ") + type_name<T>(),
                      "pow((" + str(a) + ", 0, 0, -1), 0.5) = " + str(g));
}

TYPED_TEST(QuatExpVsGlm, GlmPowTakesTheWrongAngleForWBelowMinusCosOneHalf) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(25);
    // For |w|/|q| > cos(1/2) GLM takes the angle from asin(|v|/|q|), in [0, pi/2]: for w < 0 the
    // angle is pi minus that, so pow(q, 1) = (v, |w|), the inverse rotation, neither q nor -q.
    ld least = std::numeric_limits<ld>::infinity(), worst_ours = 0;
    std::string where;
    for (const ld h : {pi_ld - 0.45L, pi_ld - 0.3L, pi_ld - 0.1L, pi_ld - 1e-2L})
        for (const lvec3& u : xt::axis_regimes<T>(r, 2)) {
            const Q<T> q = unit_q<T>(u, h);
            ASSERT_LT(q.w, T(-0.8776));
            const Q<T> g = glm_pow(q, T(1));
            EXPECT_TRUE(xform::approx_equal(g, Q<T>(q.vec(), -q.w), 4)) << q << " -> " << g;
            const ld d = xt::quat_rotation_distance(xt::to_ld(q), g);
            if (d < least) {
                least = d;
                where = str(q);
            }
            worst_ours = std::fmax(worst_ours, rel_err(xt::to_ld(-q), xform::pow(q, T(1))));
        }
    EXPECT_GT(least, 0.03L);
    record_measured(std::string("xform::pow(q, 1) vs -q, w < -0.8776, ") + type_name<T>(), worst_ours);
    EXPECT_LE(worst_ours, 1);  // 0.25 float, 0.5 double
    const Q<T> q = unit_q<T>(lvec3{0, 0, 1}, pi_ld - 0.3L);
    const ld d = xt::quat_rotation_distance(xt::to_ld(q), glm_pow(q, T(1)));
    record_glm_defect(std::string("glm::pow wrong angle for w < -cos(1/2) = -0.8776, ") + type_name<T>(),
                      "pow(q, 1) = (v, |w|): for q of half angle pi - 0.3 (w = " + str(q.w) + ") the result is " + str(static_cast<double>(d)) +
                          " rad from q's rotation (4 x 0.3); at least " + str(static_cast<double>(least)) + " rad at half angle pi - 1e-2 (" + where + ")");
}

TYPED_TEST(QuatExpVsGlm, GlmPowIsThePrincipalPowerForNegativeWAboveMinusCosOneHalf) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(26);
    // For -cos(1/2) <= w/|q| < 0 GLM's acos gives the principal angle (> pi/2): the long way,
    // q^t = exp(t log q). xform takes the shortest path (q negated first). A policy difference.
    worst_case principal;
    for (const ld h : {pi_ld / 2 + 0.05L, 2.0L, 2.5L})
        for (const lvec3& u : xt::axis_regimes<T>(r, 2)) {
            const Q<T> q = unit_q<T>(u, h);
            for (const T t : {T(1), T(0.5), T(2), T(-1), T(0.3)})
                principal.add(rel_err(pow_principal_ref(xt::to_ld(q), static_cast<ld>(t)), glm_pow(q, t)),
                              [&] { return str(q) + " t " + str(t); });
        }
    EXPECT_LE(principal.err, 1.5) << principal.where;  // 0.97 float, 0.51 double
    const Q<T> q = unit_q<T>(lvec3{0, 0, 1}, 2.0L);
    const T d = xform::angular_distance(glm_pow(q, T(0.5)), xform::pow(q, T(0.5)));
    EXPECT_GT(d, T(1));
    record_glm_policy(std::string("glm::pow for -0.8776 < w < 0, ") + type_name<T>(),
                      "the principal power (long way, within " + str(static_cast<double>(principal.err)) + " eps of it); xform's is the shortest path: pow(q, 0.5) for a rotation by 4 rad differ by " +
                          str(d) + " rad");
}

TYPED_TEST(QuatExpVsGlm, GlmPowReturnsTheIdentityForTinyExponents) {
    using T = TypeParam;
    // |y| < eps: GLM returns (0, 0, 0, 1) even for non-unit q, dropping |q|^y and the angle y a.
    const T y = std::numeric_limits<T>::epsilon() / 2;
    const Q<T> q = unit_q<T>(lvec3{1, 0, 0}, 1.0L, 1e10L);
    const lquat ref = pow_ref(xt::to_ld(q), static_cast<ld>(y));
    const Q<T> g = glm_pow(q, y);
    EXPECT_EQ(g, Q<T>::identity()) << g;
    const ld e = rel_err(ref, g);
    EXPECT_GT(e, 8);
    EXPECT_LE(rel_err(ref, xform::pow(q, y)), 0.75);  // 0.49 float, 0.49 double
    EXPECT_LE(vec_rel_err(ref, xform::pow(q, y)), 0.75);  // 0.38 float, 0.56 double
    record_glm_defect(std::string("glm::pow(q, y) is the identity for |y| < eps, ") + type_name<T>(),
                      "|q| = 1e10, half angle 1, y = eps/2: error " + str(static_cast<double>(e)) + " eps (|q|^y = 1 + " +
                          str(static_cast<double>(ref.w / std::cos(static_cast<ld>(y)) - 1)) + "), vector part y = " + str(y) + " lost");
}

TYPED_TEST(QuatExpVsGlm, GlmPowOfZeroIsNan) {
    using T = TypeParam;
    const Q<T> g = glm_pow(Q<T>::zero(), T(0.5));
    EXPECT_TRUE(any_nan(g)) << g;
    EXPECT_EQ(xform::pow(Q<T>::zero(), T(0.5)), Q<T>::zero());
    record_glm_defect(std::string("glm::pow(0, 0.5), ") + type_name<T>(), "NaN (0/0 in w/|q|) where 0^0.5 = 0: xform gives 0 " + str(g));
}

TYPED_TEST(QuatExpVsGlm, SqrtAgreesForPositiveWAtGenericAngles) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(27);
    worst_case theirs, ours;
    for (const ld h : {1e-2L, 0.1L, 0.3L, 0.5L, 1.0L, 1.5L})
        for (const ld n : {1.0L, 1 - 1e-3L, 1 + 1e-3L, 3.7L})
            for (const lvec3& u : xt::axis_regimes<T>(r, 3)) {
                const Q<T> q = unit_q<T>(u, h, n);
                const lquat ref = pow_ref(xt::to_ld(q), 0.5L);
                theirs.add(rel_err(ref, glm_sqrt(q)), [&] { return str(q); });
                ours.add(rel_err(ref, xform::sqrt(q)), [&] { return str(q); });
            }
    record_measured(std::string("glm::sqrt vs long double, w > 0, half angle in [1e-2, 1.5], ") + type_name<T>() + " (" + theirs.where + ")", theirs.err);
    record_measured(std::string("xform::sqrt same inputs, ") + type_name<T>() + " (" + ours.where + ")", ours.err);
    EXPECT_LE(theirs.err, 1.25) << theirs.where;  // 0.82 float, 0.86 double
    EXPECT_LE(ours.err, 1) << ours.where;  // 0.72 float, 0.68 double
}

TYPED_TEST(QuatExpVsGlm, GlmSqrtInheritsPowsDefects) {
    using T = TypeParam;
    const ld se = std::sqrt(xt::eps<T>());
    // Below |v| = sqrt(eps): a real, the vector part lost.
    const Q<T> small = unit_q<T>(lvec3{0, 1, 0}, se / 2);
    EXPECT_EQ(glm_sqrt(small).vec(), xform::vec3<T>());
    EXPECT_LE(vec_rel_err(pow_ref(xt::to_ld(small), 0.5L), xform::sqrt(small)), 0.5);  // 0.03
    // Negative w, tiny v: NaN.
    const Q<T> neg_small = -small;
    EXPECT_TRUE(any_nan(glm_sqrt(neg_small))) << glm_sqrt(neg_small);
    EXPECT_LE(rel_err(pow_ref(xt::to_ld(neg_small), 0.5L), xform::sqrt(neg_small)), 0.5);  // 0.03
    // w < -cos(1/2): sqrt(q)^2 is neither q nor -q.
    const Q<T> q = unit_q<T>(lvec3{0, 0, 1}, pi_ld - 0.3L);
    const Q<T> g = glm_sqrt(q);
    const lquat g2 = xt::to_ld(g) * xt::to_ld(g);
    const ld miss = std::fmin(max_diff(g2, q), max_diff(g2, -q));
    EXPECT_GT(miss, 0.5L);
    const lquat x2 = xt::to_ld(xform::sqrt(q)) * xt::to_ld(xform::sqrt(q));
    XT_EXPECT_EPS(T, max_diff(x2, -q), 1.25);  // 0.26 float, 0.83 double
    record_glm_defect(std::string("glm::sqrt (pow(q, 0.5)), ") + type_name<T>(),
                      "real (vector lost) below |v| = sqrt(eps); NaN for w < 0 there (" + str(glm_sqrt(neg_small)) +
                          "); for w < -0.8776 sqrt(q)^2 is neither q nor -q: half angle pi - 0.3 gives a component error " + str(static_cast<double>(miss)));
    // For -0.8776 < w < 0 GLM's is the principal root, sqrt(q)^2 == q; xform's squares to -q.
    const Q<T> p = unit_q<T>(lvec3{0, 0, 1}, 2.0L);
    const lquat p2 = xt::to_ld(glm_sqrt(p)) * xt::to_ld(glm_sqrt(p));
    XT_EXPECT_EPS(T, max_diff(p2, p), 2);  // 0.33 float, 1.34 double
    record_glm_policy(std::string("glm::sqrt for -0.8776 < w < 0, ") + type_name<T>(), "the principal root (sqrt(q)^2 == q); xform's squares to -q (shortest path)");
}

} // namespace
