// Swing-twist decomposition (include/xform/swing_twist.hpp) against a long double reference
// computed from the rounded inputs: q == swing * twist, the twist about the axis and canonical,
// the swing about a perpendicular axis, twist_angle, the signs for q and -q, non-unit q, the
// singular 180-degree swing and its neighbourhood, composition with rotations about the axis, and
// NaN. GLM has no counterpart (nor Eigen, Imath, SciPy or DirectXMath).
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <xform/swing_twist.hpp>

#include "rotation_reference.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lquat;
using xt::lvec3;
using xt::inf_v, xt::nan_v, xt::type_name;

template <class T>
class SwingTwist : public ::testing::Test {};
TYPED_TEST_SUITE(SwingTwist, xt::Scalars, xt::ScalarNames);

template <class T>
bool all_nan(const xform::quat<T>& q) {
    return std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) && std::isnan(q.w);
}

// ---- long double reference -----------------------------------------------------------------------

/// The decomposition from its definition in long double: twist = sigma ((v . n) n, w) / |(v . n, w)|
/// with sigma making twist.w > 0 (or twist.w == 0 and v . n > 0), swing = q conj(twist);
/// `h` = |(v . n, w)| / |q|, the conditioning of the split (1 / h).
struct st_ref {
    lquat swing, twist;
    ld h;
    ld angle;  // the twist angle, in (-pi, pi]
};
st_ref decompose_ld(const lquat& q, lvec3 n) {
    const ld a = dot(q.vec(), n), w = q.w;
    const ld hh = std::hypot(a, w);
    if (hh == 0) return {q, lquat{}, 0, 0};
    const ld sg = (w < 0 || (w == 0 && a < 0)) ? -1 : 1;
    const lquat t = xt::make_lquat(n * (sg * a / hh), sg * w / hh);
    return {q * xt::conj(t), t, hh / xt::norm(q), 2 * std::atan2(sg * a, sg * w)};
}

ld max_component_diff(const lquat& a, const lquat& b) {
    return xt::max_nan(xt::max_nan(std::fabs(a.x - b.x), std::fabs(a.y - b.y)), xt::max_nan(std::fabs(a.z - b.z), std::fabs(a.w - b.w)));
}

/// The worst case of every metric over a regime.
struct worst {
    ld product = 0, twist_norm = 0, twist_par = 0, swing_perp = 0, twist_ref = 0, swing_ref = 0, angle_ref = 0, angle_twist = 0;
};

// Bounds (in eps of T), each a little above the worst case measured over every regime below with
// GCC and Clang, -ffp-contract=off and fast with FMA (x86-64-v3), float and double, over 25 seeds:
// |swing * twist - q| / |q| 2.18; |1 - |twist|| 1.66; |twist.v x n| 0.40; |swing.v . n| / |q| 1.27;
// twist and swing against the reference, times h, 1.37 and 2.54; the twist angle against the
// reference, times h, 1.97; twist_angle against the angle of the returned twist, times h, 2.52.
constexpr ld kProduct = 2.5L, kTwistNorm = 2, kTwistPar = 0.5L, kSwingPerp = 1.5L, kTwistRef = 1.75L, kSwingRef = 3,
             kAngleRef = 2.25L, kAngleTwist = 2.75L;

/// Every property of swing_twist_decomposition(q, n) for the rounded inputs, asserted against the
/// reference: the product, the twist's norm and axis, the swing's axis, both parts and the twist
/// angle against the long double decomposition (in eps / h: the split is ill-conditioned near the
/// 180-degree swing), the canonical signs, and twist_angle against the returned twist.
template <class T>
void check_decomposition(const xform::quat<T>& q, const xform::vec3<T>& n, worst& w, const char* regime) {
    const xform::swing_twist<T> st = xform::swing_twist_decomposition(q, n);
    const lquat ql = xt::to_ld(q), sl = xt::to_ld(st.swing), tl = xt::to_ld(st.twist);
    const lvec3 nl = xt::normalize(xt::to_ld(n));
    const ld qn = xt::norm(ql);
    const st_ref ref = decompose_ld(ql, nl);
    const ld product = max_component_diff(sl * tl, ql) / qn;
    const ld twist_norm = xt::unit_norm_error(st.twist);
    const ld twist_par = xt::length(cross(tl.vec(), nl));
    const ld swing_perp = std::fabs(dot(sl.vec(), nl)) / qn;
    const ld twist_ref = max_component_diff(tl, ref.twist) * ref.h;
    const ld swing_ref = max_component_diff(sl, ref.swing) / qn * ref.h;
    const ld ang = static_cast<ld>(xform::twist_angle(q, n));
    const ld angle_ref = std::fabs(ang - ref.angle) * ref.h;
    // times h as well: v . n is computed at two call sites, which FMA contraction may round differently
    const ld angle_twist = std::fabs(ang - 2 * std::atan2(dot(tl.vec(), nl), tl.w)) * ref.h;
    w.product = xt::max_nan(w.product, product);
    w.twist_norm = xt::max_nan(w.twist_norm, twist_norm);
    w.twist_par = xt::max_nan(w.twist_par, twist_par);
    w.swing_perp = xt::max_nan(w.swing_perp, swing_perp);
    w.twist_ref = xt::max_nan(w.twist_ref, twist_ref);
    w.swing_ref = xt::max_nan(w.swing_ref, swing_ref);
    w.angle_ref = xt::max_nan(w.angle_ref, angle_ref);
    w.angle_twist = xt::max_nan(w.angle_twist, angle_twist);
    XT_EXPECT_EPS(T, product, kProduct) << regime << " q " << q << " n " << n;
    XT_EXPECT_EPS(T, twist_norm, kTwistNorm) << regime << " q " << q << " n " << n;
    XT_EXPECT_EPS(T, twist_par, kTwistPar) << regime << " q " << q << " n " << n;
    XT_EXPECT_EPS(T, swing_perp, kSwingPerp) << regime << " q " << q << " n " << n;
    XT_EXPECT_EPS(T, twist_ref, kTwistRef) << regime << " q " << q << " n " << n;
    XT_EXPECT_EPS(T, swing_ref, kSwingRef) << regime << " q " << q << " n " << n;
    XT_EXPECT_EPS(T, angle_ref, kAngleRef) << regime << " q " << q << " n " << n;
    XT_EXPECT_EPS(T, angle_twist, kAngleTwist) << regime << " q " << q << " n " << n;
    // the twist angle in (-pi, pi]; the twist canonical; the swing's w has the sign of q.w
    EXPECT_GE(ang, -static_cast<ld>(static_cast<T>(xt::rng::pi()))) << regime;
    EXPECT_LE(ang, static_cast<ld>(static_cast<T>(xt::rng::pi()))) << regime;
    EXPECT_GE(st.twist.w, T(0)) << regime << " q " << q;
    if (q.w > T(0)) {
        EXPECT_GE(st.swing.w, T(0)) << regime << " q " << q;
    }
    if (q.w < T(0)) {
        EXPECT_LE(st.swing.w, T(0)) << regime << " q " << q;
    }
}

template <class T>
void print_worst(const char* what, const worst& w) {
    const ld e = xt::eps<T>();
    std::printf("[measured] %s swing_twist %s: product %.2Lf, |1 - |twist|| %.2Lf, twist x n %.2Lf, swing . n %.2Lf, twist %.2Lf, "
                "swing %.2Lf, angle %.2Lf, twist_angle vs twist %.2Lf (times h) eps\n",
                type_name<T>(), what, w.product / e, w.twist_norm / e, w.twist_par / e, w.swing_perp / e, w.twist_ref / e, w.swing_ref / e,
                w.angle_ref / e, w.angle_twist / e);
}

template <class T>
xform::quat<T> rounded_quat(const lquat& q) {
    return xt::from_ld<T>(q);
}

// ---- accuracy ------------------------------------------------------------------------------------

TYPED_TEST(SwingTwist, RandomRotationsAboutEveryKindOfAxis) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1);
    worst w;
    for (const lvec3& axis : xt::axis_regimes<T>(r, 24)) {
        const xform::vec3<T> n = xt::from_ld<T>(axis);
        for (int i = 0; i < 600; ++i) {
            const xform::quat<T> q = rounded_quat<T>(r.unit_quat());
            check_decomposition(q, n, w, "random");
            check_decomposition(-q, n, w, "random, negated");
        }
    }
    print_worst<T>("random unit q", w);
}

TYPED_TEST(SwingTwist, TwistsSwingsAndTheirProductsAtEveryAngle) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(2);
    worst w;
    for (const lvec3& axis : xt::axis_regimes<T>(r, 6)) {
        const lvec3 n = xt::normalize(xt::to_ld(xt::from_ld<T>(axis)));
        const lvec3 p = xt::normalize(cross(n, r.unit_vector()));  // a swing axis
        for (const T phi : xt::angle_regimes<T>()) {
            for (const T psi : {T(0), T(1e-6), T(0.7), T(3)}) {
                const lquat twist = xt::axis_angle_lquat(n, static_cast<ld>(phi));
                const lquat swing = xt::axis_angle_lquat(p, static_cast<ld>(psi));
                const xform::vec3<T> nt = xt::from_ld<T>(axis);
                check_decomposition(rounded_quat<T>(swing * twist), nt, w, "swing * twist");
                check_decomposition(rounded_quat<T>(twist), nt, w, "pure twist");
                check_decomposition(rounded_quat<T>(xt::axis_angle_lquat(n, -static_cast<ld>(phi)) * swing), nt, w, "twist * swing");
            }
        }
    }
    print_worst<T>("swing * twist at the angle regimes", w);
}

TYPED_TEST(SwingTwist, PureTwistAndPureSwingAreRecovered) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(3);
    for (int i = 0; i < 2000; ++i) {
        const lvec3 nl = r.unit_vector();
        const V n = xt::from_ld<T>(nl);
        const T phi = static_cast<T>(r.uniform(-3, 3));
        // a rotation about the axis is all twist: swing = identity within rounding
        const xform::quat<T> tq = xform::quat_from_axis_angle(n, phi);
        const xform::swing_twist<T> a = xform::swing_twist_decomposition(tq, n);
        XT_EXPECT_EPS(T, xt::quat_rotation_distance(xt::lquat{}, a.swing), 2);                   // measured 1.71
        XT_EXPECT_EPS(T, xt::quat_distance_up_to_sign(xt::to_ld(tq), a.twist), 1.25L);           // measured 1.0
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(xform::twist_angle(tq, n)) - static_cast<ld>(phi)), 2.5L);  // 2.0, tq's rounding included
        // a rotation about a perpendicular axis (exactly perpendicular: coordinate axes) is all swing
        const int k = i % 3;
        V e, f;
        e[k] = T(1);
        f[(k + 1) % 3] = T(1);
        const xform::quat<T> sq = xform::quat_from_axis_angle(f, phi);
        const xform::swing_twist<T> b = xform::swing_twist_decomposition(sq, e);
        EXPECT_EQ(b.twist, xform::quat<T>()) << sq;
        EXPECT_EQ(b.swing, sq);
        EXPECT_EQ(xform::twist_angle(sq, e), T(0));
    }
}

TYPED_TEST(SwingTwist, TwistAngleMatchesTheReferenceAndFoldsIntoMinusPiPi) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    const ld pi = xt::rng::pi();
    const V z = V::unit_z();
    ld worst = 0;
    for (const T phi0 : xt::angle_regimes<T>()) {
        for (const T phi : {phi0, -phi0, T(phi0 + T(2) * static_cast<T>(pi)), T(phi0 - T(4) * static_cast<T>(pi))}) {
            // about z with exact components, so the reference is the angle of the rounded q
            const xform::quat<T> q = xform::quat_from_axis_angle(z, phi);
            const ld ref = 2 * std::atan2(static_cast<ld>(q.w < 0 || (q.w == 0 && q.z < 0) ? -q.z : q.z),
                                          static_cast<ld>(q.w < 0 || (q.w == 0 && q.z < 0) ? -q.w : q.w));
            const T a = xform::twist_angle(q, z);
            const ld err = std::fabs(static_cast<ld>(a) - ref);
            if (ref != 0) worst = std::fmax(worst, err / std::fabs(ref));
            XT_EXPECT_EPS(T, err, std::fabs(ref)) << phi;  // relative, tiny angles included: measured 0.39
            // (-pi, pi] before rounding: an angle within rounding of -pi may round to -pi_T
            EXPECT_GE(a, -static_cast<T>(pi)) << phi;
            EXPECT_LE(a, static_cast<T>(pi)) << phi;
            EXPECT_EQ(xform::twist_angle(-q, z), a) << phi;  // q and -q: the same angle, bit for bit
        }
    }
    std::printf("[measured] %s twist_angle about z at the angle regimes: %.2Lf eps (relative)\n", type_name<T>(), worst / xt::eps<T>());
    // the half turn is +pi, never -pi: (+-z, +-0) all give +pi
    const T pi_t = static_cast<T>(pi);
    EXPECT_EQ(xform::twist_angle(xform::quat<T>(z, T(0)), z), pi_t);
    EXPECT_EQ(xform::twist_angle(xform::quat<T>(-z, T(0)), z), pi_t);
    EXPECT_EQ(xform::twist_angle(xform::quat<T>(-z, -T(0)), z), pi_t);
    EXPECT_EQ(xform::twist_angle(xform::quat<T>(z, -T(0)), z), pi_t);
    const xform::swing_twist<T> half = xform::swing_twist_decomposition(xform::quat<T>(-z, -T(0)), z);
    EXPECT_EQ(half.twist, xform::quat<T>(z, T(0)));
    EXPECT_FALSE(std::signbit(half.twist.w));
    // the identity, and scale: tiny, huge and denormal q, against the angle of the scaled q
    EXPECT_EQ(xform::twist_angle(xform::quat<T>(), z), T(0));
    const xform::quat<T> q = xform::quat_from_axis_angle(xform::normalize(V(1, 2, 3)), T(1.25));
    const V n = xform::normalize(V(-1, 0.5, 2));
    EXPECT_EQ(xform::twist_angle(q * T(0.125), n), xform::twist_angle(q, n));  // exact scaling
    for (const T s : {T(1e-30), T(1e30), std::numeric_limits<T>::min(), std::numeric_limits<T>::denorm_min() * T(1 << 20)}) {
        const xform::quat<T> qs = q * s;
        const st_ref ref = decompose_ld(xt::to_ld(qs), xt::normalize(xt::to_ld(n)));
        // subnormal components: the rounding of v . n is absolute, a few units of denorm_min
        const ld hs = ref.h * xt::norm(xt::to_ld(qs));
        const ld tol = 8 * static_cast<ld>(std::numeric_limits<T>::denorm_min()) / hs;
        EXPECT_LE(std::fabs(static_cast<ld>(xform::twist_angle(qs, n)) - ref.angle), 2 * xt::eps<T>() * std::fabs(ref.angle) + tol) << s;
    }
}

// ---- signs, scale and edges -----------------------------------------------------------------------

TYPED_TEST(SwingTwist, NegatedQGivesTheSameTwistAndTheNegatedSwing) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(4);
    for (int i = 0; i < 3000; ++i) {
        const xform::vec3<T> n = xt::from_ld<T>(r.unit_vector());
        xform::quat<T> q = rounded_quat<T>(r.unit_quat());
        if (i % 5 == 0) q.w = T(0);           // half turns of the twist: w == 0, either sign of v . n
        if (i % 5 == 1) q.w = -T(0);
        const xform::swing_twist<T> a = xform::swing_twist_decomposition(q, n);
        const xform::swing_twist<T> b = xform::swing_twist_decomposition(-q, n);
        EXPECT_EQ(b.twist, a.twist) << q;     // bit for bit: negation is exact, FMA contraction or not
        EXPECT_EQ(b.swing, -a.swing) << q;
        EXPECT_GE(a.twist.w, T(0));
        EXPECT_FALSE(std::signbit(a.twist.w)) << q;  // +0, never -0
        // the sign rule of the swing: that of q.w, and of v . n where q.w is zero
        const T sa = q.w != T(0) ? q.w : dot(q.vec(), n);
        EXPECT_TRUE(sa == T(0) || (a.swing.w > T(0)) == (sa > T(0))) << q;
    }
}

TYPED_TEST(SwingTwist, NonUnitQHasAUnitTwistAndASwingCarryingTheNorm) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(5);
    worst w;
    ld worst_norm = 0;
    const ld tiny = sizeof(T) == 4 ? 1e-30L : 1e-300L, huge = sizeof(T) == 4 ? 1e30L : 1e300L;
    for (int i = 0; i < 1500; ++i) {
        const xform::vec3<T> n = xt::from_ld<T>(r.unit_vector());
        const lquat ql = r.unit_quat();
        const xform::quat<T> q = rounded_quat<T>(ql);
        const xform::swing_twist<T> st = xform::swing_twist_decomposition(q, n);
        // powers of two: the twist bit for bit, the swing scaled exactly
        for (const T s : {T(4), T(0.125), T(1024)}) {
            const xform::swing_twist<T> sc = xform::swing_twist_decomposition(q * s, n);
            EXPECT_EQ(sc.twist, st.twist);
            EXPECT_EQ(sc.swing, st.swing * s);
        }
        // |q| = 1 +- 1e-3, tiny, huge and denormal: the same properties, in eps of |q|
        // |q| = 1 +- 1e-3, tiny and huge: the same properties, in eps of |q|; |swing| = |q| / |twist|
        for (const ld s : {1 + 1e-3L, 1 - 1e-3L, 3.7L, tiny, huge}) {
            const xform::quat<T> qs = rounded_quat<T>(xt::make_lquat(ql.vec() * s, ql.w * s));
            check_decomposition(qs, n, w, "non-unit");
            const xform::swing_twist<T> d = xform::swing_twist_decomposition(qs, n);
            const ld sn = xt::norm(xt::to_ld(d.swing)) * xt::norm(xt::to_ld(d.twist)) / xt::norm(xt::to_ld(qs));
            worst_norm = std::fmax(worst_norm, std::fabs(sn - 1));
            XT_EXPECT_EPS(T, std::fabs(sn - 1), 2.75L);  // measured 2.39
        }
        // subnormal q: the components carry fewer digits, and so do the products (no rescaling):
        // the product within 2 eps of |q| plus a few units of the subnormal spacing
        const xform::quat<T> qd = rounded_quat<T>(xt::make_lquat(ql.vec() * static_cast<ld>(std::numeric_limits<T>::min()) * 0.25L,
                                                                 ql.w * static_cast<ld>(std::numeric_limits<T>::min()) * 0.25L));
        const xform::swing_twist<T> d = xform::swing_twist_decomposition(qd, n);
        const ld err = max_component_diff(xt::to_ld(d.swing) * xt::to_ld(d.twist), xt::to_ld(qd));
        XT_EXPECT_EPS(T, xt::unit_norm_error(d.twist), kTwistNorm);
        EXPECT_LE(err, 2 * xt::eps<T>() * xt::norm(xt::to_ld(qd)) + 4 * static_cast<ld>(std::numeric_limits<T>::denorm_min())) << qd;
    }
    print_worst<T>("non-unit q (1 +- 1e-3, 3.7, tiny, huge)", w);
    std::printf("[measured] %s |swing| |twist| / |q|: %.2Lf eps from 1\n", type_name<T>(), worst_norm / xt::eps<T>());
}

TYPED_TEST(SwingTwist, TheSingularHalfTurnSwingGivesIdentityTwist) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    using Q = xform::quat<T>;
    // (v . n, w) == 0 exactly: a rotation by pi about an axis perpendicular to n
    struct sing {
        Q q;
        V n;
    };
    // products with these axes are exact (a power of two times a component), so v . n == 0 exactly
    // even under FMA contraction
    const V d = xform::normalize(V(1, 1, 1)), e = xform::normalize(V(1, 1, 0));
    const sing cases[] = {{Q::from_xyzw(1, 0, 0, 0), V::unit_z()},          {Q::from_xyzw(0, T(0.6), T(0.8), 0), V::unit_x()},
                          {Q::from_xyzw(T(0.5), T(-0.5), 0, 0), d},         {Q::from_xyzw(0, -1, 0, -T(0)), V::unit_z()},
                          {Q::from_xyzw(T(-0.8), 0, T(0.6), 0), V::unit_y()}, {Q::from_xyzw(0, 3, 4, 0), V::unit_x()},
                          {Q::from_xyzw(T(0.5), T(-0.5), T(0.5), 0), e}};
    for (const sing& c : cases) {
        const xform::swing_twist<T> st = xform::swing_twist_decomposition(c.q, c.n);
        EXPECT_EQ(st.twist, Q()) << c.q;
        EXPECT_EQ(st.swing, c.q) << c.q;
        EXPECT_EQ(xform::twist_angle(c.q, c.n), T(0)) << c.q;
    }
    // the zero quaternion: {zero, identity}; a zero axis: {q, identity}
    const xform::swing_twist<T> z = xform::swing_twist_decomposition(Q::zero(), V::unit_z());
    EXPECT_EQ(z.swing, Q::zero());
    EXPECT_EQ(z.twist, Q());
    EXPECT_EQ(xform::twist_angle(Q::zero(), V::unit_z()), T(0));
    const Q q = xform::quat_from_axis_angle(xform::normalize(V(1, 2, 3)), T(0.5));
    EXPECT_EQ(xform::swing_twist_decomposition(q, V()).twist, Q());
    EXPECT_EQ(xform::swing_twist_decomposition(q, V()).swing, q);
}

TYPED_TEST(SwingTwist, NearTheSingularCaseTheSplitStaysExactAndTheSwingContinuous) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    using Q = xform::quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(6);
    const V n = V::unit_z();
    const ld pi = xt::rng::pi();
    for (int k = 1; k <= (sizeof(T) == 4 ? 36 : 300); k += (sizeof(T) == 4 ? 5 : 37)) {
        const T t = static_cast<T>(std::pow(10.0L, -k));
        // along rotations without twist ((v . n) == 0 exactly): twist stays the identity, the swing
        // tends to the singular result q0 = (0.6, 0.8, 0, 0): continuous into the documented choice
        const Q q0 = Q::from_xyzw(T(0.6), T(0.8), 0, 0);
        const Q qt = xform::normalize(Q::from_xyzw(T(0.6), T(0.8), 0, t));
        const xform::swing_twist<T> a = xform::swing_twist_decomposition(qt, n);
        EXPECT_EQ(a.twist, Q()) << t;
        EXPECT_EQ(a.swing, qt) << t;
        EXPECT_LE(static_cast<ld>(xform::angular_distance(a.swing, q0)), 2 * static_cast<ld>(t) + 4 * xt::eps<T>()) << t;
        // along a ray with twist ((v . n, w) = t (0.3, 0.4) exactly): the twist is the same at every t
        // (its limit depends on the direction of approach: the split is discontinuous there, and
        // the documented identity is the limit along twist-free rotations only); the swing's angle
        // tends to pi and its image of n, that of q, to -n
        const Q qr = Q::from_xyzw(T(0.6), T(0.8), T(0.3) * t, T(0.4) * t);
        const xform::swing_twist<T> b = xform::swing_twist_decomposition(qr, n);
        const lquat tref = xt::axis_angle_lquat({0, 0, 1}, 2 * std::atan2(0.3L, 0.4L));
        XT_EXPECT_EPS(T, max_component_diff(xt::to_ld(b.twist), tref), 1) << t;                            // measured 0.9
        XT_EXPECT_EPS(T, max_component_diff(xt::to_ld(b.swing) * xt::to_ld(b.twist), xt::to_ld(qr)), 1) << t;  // 0.6
        EXPECT_EQ(b.swing.z, T(0)) << t;  // perpendicular to z exactly
        EXPECT_LE(std::fabs(static_cast<ld>(xform::angle(b.swing)) - pi), 2.1L * static_cast<ld>(t) + 4 * xt::eps<T>()) << t;
        XT_EXPECT_EPS(T, max_component_diff(xt::to_ld(Q::pure(rotate(xform::normalize(b.swing), n))),
                                            xt::to_ld(Q::pure(rotate(xform::normalize(qr), n)))), 3)  // measured 2.0
            << t;
    }
    // general position within 1e-3 ... 1e-12 (relative) of the singular set: every property holds,
    // the split itself to eps / h
    worst w;
    for (const ld h : {1e-3L, 1e-6L, 1e-9L, 1e-12L}) {
        for (int i = 0; i < 800; ++i) {
            const lvec3 nl = r.unit_vector();
            const lvec3 p = xt::normalize(cross(nl, r.unit_vector()));
            const ld phi = r.uniform(-pi, pi);
            const lquat q = xt::make_lquat(p * std::sqrt(1 - h * h) + nl * (h * std::sin(phi)), h * std::cos(phi));
            check_decomposition(rounded_quat<T>(q), xt::from_ld<T>(nl), w, "near singular");
        }
    }
    print_worst<T>("within 1e-3 .. 1e-12 of the 180-degree swing", w);
}

TYPED_TEST(SwingTwist, RotationsAboutTheAxisComposeWithTheTwist) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7);
    ld worst_t = 0, worst_s = 0, worst_o = 0;
    for (int i = 0; i < 4000; ++i) {
        const lvec3 nl = xt::rounded<T>(r.unit_vector());
        const xform::vec3<T> n = xt::from_ld<T>(nl);
        const xform::quat<T> q = rounded_quat<T>(r.unit_quat());
        const xform::quat<T> rz = xform::quat_from_axis_angle(n, static_cast<T>(r.uniform(-3, 3)));
        const xform::swing_twist<T> a = xform::swing_twist_decomposition(q, n);
        const xform::swing_twist<T> b = xform::swing_twist_decomposition(q * rz, n);
        const ld h = decompose_ld(xt::to_ld(q), xt::normalize(nl)).h;
        // twist(q * R_n(a)) == twist(q) * R_n(a) and the swing unchanged, as rotations (the twist
        // is re-canonicalized, so up to sign), to eps / h
        const ld dt = xt::quat_rotation_distance(xt::to_ld(a.twist) * xt::to_ld(rz), b.twist) * h;
        const ld ds = xt::quat_rotation_distance(xt::to_ld(a.swing), b.swing) * h;
        worst_t = std::fmax(worst_t, dt);
        worst_s = std::fmax(worst_s, ds);
        XT_EXPECT_EPS(T, dt, 3.75L);  // measured 3.37
        XT_EXPECT_EPS(T, ds, 3.75L);  // measured 2.99
        // the other order, q == twist * swing2 with swing2 = conj(twist) * q (the doc comment):
        // swing2 is perpendicular to n as well
        const lquat s2 = xt::conj(xt::to_ld(a.twist)) * xt::to_ld(q);
        const ld o = std::fabs(dot(s2.vec(), xt::normalize(nl)));
        worst_o = std::fmax(worst_o, o);
        XT_EXPECT_EPS(T, o, 1.25L);  // measured 1.0
    }
    std::printf("[measured] %s swing_twist of q * R_n(a): twist %.2Lf, swing %.2Lf (times h); conj(twist) * q . n %.2Lf eps\n",
                type_name<T>(), worst_t / xt::eps<T>(), worst_s / xt::eps<T>(), worst_o / xt::eps<T>());
}

TYPED_TEST(SwingTwist, NanOrInfinityGivesNan) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    using Q = xform::quat<T>;
    const Q q = xform::quat_from_axis_angle(xform::normalize(V(1, 2, 3)), T(0.5));
    for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
        for (int k = 0; k < 4; ++k) {
            Q b = q;
            b.data()[k] = bad;
            const xform::swing_twist<T> st = xform::swing_twist_decomposition(b, V::unit_z());
            EXPECT_TRUE(all_nan(st.swing) && all_nan(st.twist)) << b;
            EXPECT_TRUE(std::isnan(xform::twist_angle(b, V::unit_z()))) << b;
        }
        for (int k = 0; k < 3; ++k) {
            V n = V::unit_z();
            n[k] = bad;
            const xform::swing_twist<T> st = xform::swing_twist_decomposition(q, n);
            EXPECT_TRUE(all_nan(st.swing) && all_nan(st.twist)) << n;
            EXPECT_TRUE(std::isnan(xform::twist_angle(q, n))) << n;
        }
        // NaN wins over the singular case and the zero quaternion
        EXPECT_TRUE(all_nan(xform::swing_twist_decomposition(Q::from_xyzw(bad, 0, 0, 0), V::unit_z()).twist));
        EXPECT_TRUE(all_nan(xform::swing_twist_decomposition(Q::zero(), V(0, 0, bad)).swing));
    }
}

TYPED_TEST(SwingTwist, HelpersAreConstexprAndTheTypeIsPlain) {
    using T = TypeParam;
    static_assert(std::is_trivially_copyable_v<xform::swing_twist<T>>, "swing_twist is plain data");
    static_assert(std::is_standard_layout_v<xform::swing_twist<T>>, "swing_twist is standard layout");
    constexpr xform::detail::twist_pair<T> p = xform::detail::swing_twist_pair(T(-0.5), -T(0));
    static_assert(p.s == T(0.5) && p.c == T(0) && p.flip, "a half turn folds to +pi");
    EXPECT_FALSE(std::signbit(p.c));
}

} // namespace
