// Dual quaternions (include/xform/dual_quat.hpp): layout, conversions to and from rigid
// transforms and matrices, the product and the point action, the three conjugates, inverse,
// norms and normalization, the screw power, ScLERP and dual-quaternion linear blending, against
// long double references (the defining formulas, from the rounded inputs) and against GLM's
// tdualquat (glm/gtx/dual_quaternion.hpp).
//
// Metrics: a transform is compared as a rotation (the sign-safe angle between the quaternions,
// radians) and a translation (max component difference relative to the scale of the
// translations involved, max(1, |t_a| + |t_b| + ...)); dual quaternions component by component
// relative to max(1, |t|) (the dual part is t r / 2). Every bound below is in eps of the tested
// type and sits a little above the worst case measured over the seeded samples of 16 seeds (the
// default and XFORM_TEST_SEED=1 ... 15) with GCC 12 -O2 -march=x86-64-v3 (FMA contraction on)
// and Clang 16 -O1 -ffp-contract=off (ASan + UBSan); the comment beside each bound gives those
// worst cases, float / double.
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/gtx/dual_quaternion.hpp>
#include <xform/dual_quat.hpp>
#include <xform/glm.hpp>

#include "core_support.hpp"
#include "lie_reference.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lquat;
using xt::lrigid;
using xt::ltwist;
using xt::lvec3;
using xt::nan_v, xt::random_unit_quat, xt::random_vec3, xt::record_glm_defect, xt::record_glm_policy,
    xt::record_measured, xt::str, xt::type_name, xt::worst_case;

template <class T>
class DualQuat : public ::testing::Test {};
TYPED_TEST_SUITE(DualQuat, xt::Scalars, xt::ScalarNames);

// ---- long double dual quaternions ---------------------------------------------------------------

lquat qadd(const lquat& a, const lquat& b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
lquat qsub(const lquat& a, const lquat& b) { return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}; }
lquat qscale(const lquat& a, ld s) { return {a.x * s, a.y * s, a.z * s, a.w * s}; }
ld qdot(const lquat& a, const lquat& b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
lquat qneg(const lquat& a) { return {-a.x, -a.y, -a.z, -a.w}; }

struct ldq {
    lquat r{}, d{0, 0, 0, 0};
};
ldq operator*(const ldq& a, const ldq& b) { return {a.r * b.r, qadd(a.r * b.d, a.d * b.r)}; }
ldq operator+(const ldq& a, const ldq& b) { return {qadd(a.r, b.r), qadd(a.d, b.d)}; }
ldq operator*(const ldq& a, ld s) { return {qscale(a.r, s), qscale(a.d, s)}; }
ldq ldq_neg(const ldq& a) { return {qneg(a.r), qneg(a.d)}; }

template <class T>
ldq to_ldq(const xform::dual_quat<T>& q) {
    return {xt::to_ld(q.real), xt::to_ld(q.dual)};
}
/// The unit dual quaternion of a rigid transform: (q, 1/2 (t, 0) q).
ldq ldq_of(const lrigid& x) { return {x.q, qscale(xt::make_lquat(x.t, 0) * x.q, 0.5L)}; }
/// 2 vec(d conj(r)) / |r|^2: the translation of any dual quaternion with a non-zero real part.
lvec3 ld_translation(const ldq& q) { return (q.d * xt::conj(q.r)).vec() * (2 / qdot(q.r, q.r)); }
/// The rigid transform of a dual quaternion: rotation normalized, translation exact in scale.
lrigid rigid_of(const ldq& q) { return {xt::normalize(q.r), ld_translation(q)}; }
template <class T>
lrigid rigid_of(const xform::dual_quat<T>& q) {
    return rigid_of(to_ldq(q));
}
/// Division by the dual-number norm: r / |r|, and d / |r| made orthogonal to r / |r|.
ldq ldq_normalize(const ldq& q) {
    const ld n = xt::norm(q.r);
    const lquat r = qscale(q.r, 1 / n), d = qscale(q.d, 1 / n);
    return {r, qsub(d, qscale(r, qdot(r, d)))};
}
/// The long double rigid transform a T rigid transform represents (rotation normalized).
template <class T>
lrigid ld_rigid(const xform::rigid<T>& x) {
    return {xt::normalize(xt::to_ld(x.rotation)), xt::to_ld(x.translation)};
}

ld vdiff(lvec3 a, lvec3 b) {
    return xt::max_nan(xt::max_nan(std::fabs(a.x - b.x), std::fabs(a.y - b.y)), std::fabs(a.z - b.z));
}
ld qdiff(const lquat& a, const lquat& b) {
    return xt::max_nan(xt::max_nan(std::fabs(a.x - b.x), std::fabs(a.y - b.y)), xt::max_nan(std::fabs(a.z - b.z), std::fabs(a.w - b.w)));
}
/// max component difference of two dual quaternions (signs as given).
ld dq_diff(const ldq& a, const ldq& b) { return xt::max_nan(qdiff(a.r, b.r), qdiff(a.d, b.d)); }
/// The same up to the double-cover sign.
ld dq_diff_up_to_sign(const ldq& a, const ldq& b) { return std::fmin(dq_diff(a, b), dq_diff(a, ldq_neg(b))); }

/// Rotation (radians, sign-safe) and translation (absolute) errors of a transform.
struct terr {
    ld rot = 0, trans = 0;
};
terr transform_error(const lrigid& ref, const lrigid& x) {
    return {xt::quat_rotation_distance(ref.q, x.q), vdiff(ref.t, x.t)};
}
template <class T>
terr transform_error(const lrigid& ref, const xform::dual_quat<T>& q) {
    return transform_error(ref, rigid_of(q));
}

/// |1 - |real|| and |dot(real, dual)| (the dual part of the norm) of a dual quaternion, in long double.
template <class T>
ld unit_real_error(const xform::dual_quat<T>& q) {
    return std::fabs(1 - xt::norm(xt::to_ld(q.real)));
}
template <class T>
ld dual_norm_error(const xform::dual_quat<T>& q) {
    return std::fabs(qdot(xt::to_ld(q.real), xt::to_ld(q.dual)));
}

// ---- long double screws ---------------------------------------------------------------------------

/// The twist of x with the rotation's sign chosen as xform's `canonical` does (w > 0; at w == 0
/// the first non-zero of x, y, z positive), so that at an angle of exactly pi the axis sign is
/// xform's; then phi = log (angle in [0, pi]) and rho = J_l^-1(phi) t.
ltwist screw_log_ld(const lrigid& x) {
    lquat q = x.q;
    const ld s = q.x != 0 ? q.x : (q.y != 0 ? q.y : q.z);
    if (q.w < 0 || (q.w == 0 && s < 0)) q = qneg(q);
    return xt::se3_log_ld({q, x.t});
}
/// The twist of x with the rotation taken as given (no sign folding): angle 2 atan2(|v|, w) in
/// [0, 2 pi], the long way round when w < 0.
ltwist screw_log_raw_ld(const lrigid& x) {
    const lvec3 v = x.q.vec();
    const ld s = xt::length(v);
    if (s == 0) return {x.t, {0, 0, 0}};
    const lvec3 phi = v * (2 * std::atan2(s, x.q.w) / s);
    return {xt::so3_left_jacobian_inverse_ld(phi) * x.t, phi};
}

/// ScLERP in long double: A exp(t log(A^-1 P)), the shortest screw (canonical log).
lrigid sclerp_ld(const lrigid& a, const lrigid& p, ld t) {
    return a * xt::se3_exp_ld(screw_log_ld(inverse(a) * p) * t);
}
/// The same with the other screw of the same endpoints (the rotation's other sign: the long way
/// round when the short one is below pi): near an angle of pi the two are the two candidates.
lrigid sclerp_other_ld(const lrigid& a, const lrigid& p, ld t) {
    lrigid d = inverse(a) * p;
    const ltwist c = screw_log_ld(d);
    // the canonical twist's rotation sign, negated and taken without folding
    lquat q = xt::exp_lquat(c.phi);
    d.q = qneg(q);
    return a * xt::se3_exp_ld(screw_log_raw_ld(d) * t);
}

/// DLB of two unit transforms as reparametrized ScLERP (the relation the blend test asserts):
/// with A^-1 P = exp(Theta/2 N) (dual angle Theta = theta + eps d, unit dual axis N),
/// normalize((1 - t) + t exp(Theta/2 N)) = exp(f(Theta/2) N), f(x) = atan2(t sin x, 1 - t + t cos x)
/// as a dual-number function: rotation angle 2 f(theta/2) and axial translation d f'(theta/2)
/// about and along the same screw axis. Takes P's sign as given (no folding).
lrigid dlb_two_ld(const lrigid& a, const lrigid& p, ld t) {
    const lrigid dl = inverse(a) * p;
    const lvec3 v = dl.q.vec();
    const ld s = xt::length(v);
    if (s == 0) return a * lrigid{lquat{}, dl.t * t};  // pure translation: lerp
    const ld x = std::atan2(s, dl.q.w), theta = 2 * x;
    const lvec3 n = v / s;
    const lvec3 rho = xt::so3_left_jacobian_inverse_ld(n * theta) * dl.t;
    const ld d = dot(rho, n);
    const ld f = std::atan2(t * std::sin(x), 1 - t + t * std::cos(x));
    const ld fp = t * (t + (1 - t) * std::cos(x)) / ((1 - t) * (1 - t) + 2 * t * (1 - t) * std::cos(x) + t * t);
    const ld alpha = 2 * f, beta = d * fp;
    const lvec3 rho2 = (rho - n * d) * (alpha / theta) + n * beta;
    return a * xt::se3_exp_ld({rho2, n * alpha});
}

// ---- generators -----------------------------------------------------------------------------------

template <class T>
xform::rigid<T> random_rigid(xt::rng& r, ld tscale = 10) {
    return {random_unit_quat<T>(r), random_vec3<T>(r, -tscale, tscale)};
}
template <class T>
xform::dual_quat<T> random_dq(xt::rng& r, ld tscale = 10) {
    return xform::to_dual_quat(random_rigid<T>(r, tscale));
}
/// a * (rotation by angle about a random axis, translation u), computed in long double and
/// rounded to T.
template <class T>
xform::dual_quat<T> relative_to(xt::rng& r, const xform::dual_quat<T>& a, ld angle, lvec3 u) {
    const lrigid d{xt::axis_angle_lquat(r.unit_vector(), angle), u};
    const lrigid b = rigid_of(a) * d;
    return xform::to_dual_quat(xform::rigid<T>{xt::from_ld<T>(b.q), xt::from_ld<T>(b.t)});
}
lvec3 random_lvec(xt::rng& r, ld scale) { return r.unit_vector() * (scale * r.uniform(0.1L, 1)); }

/// The scale of the translations of a set of transforms: max(1, sum |t_i|).
ld tscale(std::initializer_list<lrigid> xs) {
    ld s = 0;
    for (const lrigid& x : xs) s += xt::length(x.t);
    return std::fmax(1, s);
}

/// Records a measured worst case (in eps) and asserts it against its bound.
template <class T>
void check(const std::string& what, const worst_case& w, double bound) {
    record_measured(what + ", " + type_name<T>(), w.err);
    EXPECT_LE(w.err, static_cast<ld>(bound)) << what << " (" << type_name<T>() << "), worst at " << w.where;
}

/// True where the compiler may contract `a * b + c` into a fused multiply-add (the target has
/// FMA): the same expression evaluated at two call sites may then differ in the last bits.
#if defined(__FMA__) || defined(__FP_FAST_FMA) || defined(__FP_FAST_FMAF)
constexpr bool may_fuse = true;
#else
constexpr bool may_fuse = false;
#endif

/// a and b are the same expression evaluated at two call sites: bitwise equal where the compiler
/// cannot fuse multiply-adds, otherwise within bound_eps eps of `scale` per component (each site
/// may be contracted differently).
template <class T>
void expect_same_up_to_fma(const xform::dual_quat<T>& a, const xform::dual_quat<T>& b, ld scale, double bound_eps,
                           const std::string& where) {
    if constexpr (!may_fuse) {
        EXPECT_EQ(a, b) << where;
    } else {
        EXPECT_LE(dq_diff(to_ldq(a), to_ldq(b)) / scale / xt::eps<T>(), static_cast<ld>(bound_eps)) << where;
    }
}
template <class T>
void expect_same_up_to_fma(const xform::vec3<T>& a, const xform::vec3<T>& b, ld scale, double bound_eps, const std::string& where) {
    if constexpr (!may_fuse) {
        EXPECT_EQ(a, b) << where;
    } else {
        EXPECT_LE(vdiff(xt::to_ld(a), xt::to_ld(b)) / scale / xt::eps<T>(), static_cast<ld>(bound_eps)) << where;
    }
}

template <class T>
bool any_nan(const xform::dual_quat<T>& q) {
    return xt::any_nan(q.real) || xt::any_nan(q.dual);
}
template <class T>
bool all_nan(const xform::vec3<T>& v) {
    return std::isnan(v.x) && std::isnan(v.y) && std::isnan(v.z);
}

// ---- the type -------------------------------------------------------------------------------------

TEST(DualQuatApi, LayoutDefaultAndConstexpr) {
    static_assert(sizeof(xform::dual_quatf) == 8 * sizeof(float));
    static_assert(sizeof(xform::dual_quatd) == 8 * sizeof(double));
    static_assert(offsetof(xform::dual_quatd, dual) == 4 * sizeof(double));
    static_assert(std::is_trivially_copyable_v<xform::dual_quatf>);
    static_assert(std::is_standard_layout_v<xform::dual_quatd>);
    static_assert(std::is_aggregate_v<xform::dual_quatf>);
    static_assert(std::is_aggregate_v<xform::dual_scalar<double>>);
    using dq = xform::dual_quatd;
    using q4 = xform::quatd;
    using v3 = xform::vec3d;
    constexpr dq id{};
    static_assert(id.real == q4::identity() && id.dual == q4::zero() && dq::identity() == id);
    // pi about z, then (1, 2, 3): every product below is exact
    constexpr dq a = dq::from_rotation_translation(q4::from_xyzw(0, 0, 1, 0), v3(1, 2, 3));
    static_assert(a.dual == q4::from_xyzw(1, -0.5, 0, -1.5));
    static_assert(a.translation() == v3(1, 2, 3) && a.rotation() == q4::from_xyzw(0, 0, 1, 0));
    static_assert(a * v3(1, 0, 0) == v3(0, 2, 3) && xform::transform_point(a, v3(0, 1, 0)) == v3(1, 1, 3));
    static_assert(xform::transform_vector(a, v3(0, 1, 0)) == v3(0, -1, 0));
    static_assert((a * id) == a && (id * a) == a);
    static_assert((a * xform::quaternion_conjugate(a)).real == q4::identity());
    static_assert((xform::quaternion_conjugate(a) * a).dual.x == 0 && (xform::quaternion_conjugate(a) * a).dual.w == 0);
    static_assert(xform::dual_number_conjugate(a).translation() == v3(-1, -2, -3));
    static_assert(xform::combined_conjugate(a) == xform::dual_number_conjugate(xform::quaternion_conjugate(a)));
    static_assert(xform::norm_squared(a).real == 1 && xform::norm_squared(a).dual == 0);
    static_assert(xform::dot(a, id).real == 0);
    static_assert(dq::from_translation(v3(2, 4, 6)).translation() == v3(2, 4, 6));
    static_assert(dq::from_rotation(q4::from_xyzw(0, 1, 0, 0)).dual == q4::zero());
    static_assert(xform::to_dual_quat(xform::rigidd{q4::from_xyzw(0, 0, 1, 0), v3(1, 2, 3)}) == a);
    static_assert((a + a - a) == a && (-a) * -1.0 == a && (a * 2.0) / 2.0 == 2.0 * a / 2.0);
    static_assert(dq{} != a);
    // data(): real x, y, z, w then dual x, y, z, w
    dq m = a;
    EXPECT_EQ(m.data()[2], 1.0);
    EXPECT_EQ(m.data()[4], 1.0);
    EXPECT_EQ(m.data()[5], -0.5);
    EXPECT_EQ(m.data()[7], -1.5);
    m.data()[6] = 7;
    EXPECT_EQ(m.dual.z, 7.0);
    const dq& c = m;
    EXPECT_EQ(c.data(), &m.real.x);
}

// ---- conversions ----------------------------------------------------------------------------------

TYPED_TEST(DualQuat, RoundTripsRigidDualQuatMat4) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(701);
    worst_case w_dq, w_back_rot, w_back_t, w_mat, w_from_mat, w_scaled, w_scaled_mat;
    for (int i = 0; i < 1000; ++i) {
        const xform::rigid<T> x = random_rigid<T>(r, i % 2 ? 10 : 1e3L);
        const lrigid xl{xt::to_ld(x.rotation), xt::to_ld(x.translation)};  // not normalized: the exact formula
        const ld sc = std::fmax(1, xt::length(xl.t));
        const xform::dual_quat<T> q = xform::to_dual_quat(x);
        // construction: dual = 1/2 (t, 0) r, component error relative to max(1, |t|)
        w_dq.add(dq_diff(ldq_of(xl), to_ldq(q)) / sc / xt::eps<T>(), [&] { return str(i); });
        // back to rigid: the rotation normalized (an ulp), the translation 2 vec(d r*) / |r|^2
        const xform::rigid<T> y = xform::to_rigid(q);
        w_back_rot.add(xt::quat_rotation_distance(xl.q, y.rotation) / xt::eps<T>(), [&] { return str(i); });
        w_back_t.add(vdiff(xl.t, xt::to_ld(y.translation)) / sc / xt::eps<T>(), [&] { return str(i); });
        EXPECT_TRUE(xform::approx_equal(y, x, 4));
        EXPECT_EQ(q.rotation(), q.real);
        expect_same_up_to_fma(q.translation(), y.translation, sc, 3, str(i));  // to_rigid's translation is translation()
        // to the matrix [R t; 0 1]: the rigid transform's matrix within a few eps
        const xform::mat4<T> m = xform::to_mat4(q);
        const xform::mat4<T> mr = xform::to_mat4(x);
        w_mat.add(xt::rel_mat_err(m, mr) / xt::eps<T>(), [&] { return str(i); });
        EXPECT_EQ(m[0].w, T(0));
        EXPECT_EQ(m[3].w, T(1));
        // from the matrix, through to_rigid: the same dual quaternion up to sign
        const xform::dual_quat<T> qm = xform::to_dual_quat(m);
        w_from_mat.add(dq_diff_up_to_sign(to_ldq(q), to_ldq(qm)) / sc / xt::eps<T>(), [&] { return str(i); });
        // scale-free: 2 q and a drifted dual (+ 1e-3 real, invisible to points) read the same transform
        xform::dual_quat<T> s = q * T(2);
        s.dual = s.dual + s.real * T(1e-3);
        const terr es = transform_error(ld_rigid(x), ld_rigid(xform::to_rigid(s)));
        w_scaled.add(std::fmax(es.rot, es.trans / sc) / xt::eps<T>(), [&] { return str(i); });
        w_scaled_mat.add(xt::rel_mat_err(xform::to_mat4(s), m) / xt::eps<T>(), [&] { return str(i); });
    }
    check<T>("to_dual_quat(rigid) components vs long double, / max(1, |t|)", w_dq, 0.75);  // GCC 0.57 / 0.47, Clang 0.57 / 0.52
    check<T>("to_rigid(dual_quat) rotation", w_back_rot, 0.75);  // GCC 0.56 / 0.57, Clang 0.56 / 0.57
    check<T>("to_rigid(dual_quat) translation, / max(1, |t|)", w_back_t, 2.5);  // GCC 1.81 / 1.70, Clang 2.06 / 1.88
    check<T>("to_mat4(dual_quat) vs to_mat4(rigid)", w_mat, 3.25);  // GCC 2.18 / 2.02, Clang 2.80 / 2.87
    check<T>("to_dual_quat(to_mat4(q)) vs q up to sign, / max(1, |t|)", w_from_mat, 1.75);  // GCC 1.29 / 1.26, Clang 1.15 / 1.36
    check<T>("to_rigid of 2 q with a drifted dual vs the transform", w_scaled, 2.75);  // GCC 1.81 / 1.85, Clang 2.50 / 1.90
    check<T>("to_mat4 of 2 q with a drifted dual vs to_mat4(q)", w_scaled_mat, 2.75);  // GCC 2.00 / 2.12, Clang 2.15 / 2.30
}

TYPED_TEST(DualQuat, ZeroRealAndNanEdges) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    const xform::vec3<T> t(1, 2, 3);
    const dq z{xform::quat<T>::zero(), xform::quat<T>::pure(t)};
    // a zero real is no transform: documented fallbacks, never NaN
    EXPECT_EQ(z.translation(), xform::vec3<T>());
    EXPECT_EQ(xform::to_mat4(z), xform::mat4<T>::identity());
    EXPECT_EQ(xform::to_rigid(z).rotation, xform::quat<T>::identity());
    EXPECT_EQ(xform::normalize(z), dq::identity());
    EXPECT_EQ(xform::inverse(z), (dq{xform::quat<T>::zero(), xform::quat<T>::zero()}));
    EXPECT_EQ(xform::norm(z).real, T(0));
    EXPECT_EQ(xform::norm(z).dual, T(0));
    EXPECT_EQ(xform::pow(z, T(0.5)), dq::identity());
    // tiny and huge reals: the translation is still exact in scale (rescaled path)
    for (const ld s : {1e-30L, 1e-39L, 1e30L}) {
        if (s < static_cast<ld>(std::numeric_limits<T>::denorm_min()) * 1e6L || s > static_cast<ld>(std::numeric_limits<T>::max()) / 1e6L)
            continue;
        const dq q = xform::to_dual_quat(xform::rigid<T>{xform::quat<T>::identity(), t}) * static_cast<T>(s);
        EXPECT_TRUE(xform::approx_equal(q.translation(), t, 4)) << s << " " << q.translation();
        EXPECT_TRUE(xform::approx_equal(xform::normalize(q), xform::to_dual_quat(xform::rigid<T>{xform::quat<T>::identity(), t}), 4));
        EXPECT_TRUE(xform::is_finite(xform::normalize(q).dual));
    }
    // NaN in gives NaN out; is_finite sees every component
    const T n = nan_v<T>();
    for (int k = 0; k < 8; ++k) {
        dq q = xform::to_dual_quat(xform::rigid<T>{xform::quat<T>::identity(), t});
        q.data()[k] = n;
        EXPECT_FALSE(xform::is_finite(q));
        EXPECT_TRUE(any_nan(xform::normalize(q))) << k;
        EXPECT_TRUE(any_nan(xform::pow(q, T(0.5)))) << k;
        EXPECT_TRUE(any_nan(q * dq::identity())) << k;
        EXPECT_TRUE(any_nan(xform::inverse(q))) << k;
        EXPECT_TRUE(xt::any_nan(xform::to_rigid(q).translation) || xt::any_nan(xform::to_rigid(q).rotation)) << k;
        EXPECT_TRUE(xt::any_nan(xform::transform_point(q, t))) << k;
        EXPECT_FALSE(xform::approx_equal(q, q));
        q.data()[k] = xt::inf_v<T>();
        EXPECT_FALSE(xform::is_finite(q));
        EXPECT_TRUE(any_nan(xform::normalize(q)) || k >= 4) << k;  // an infinite real gives NaN
    }
    EXPECT_TRUE(xform::is_finite(dq::identity()));
    EXPECT_TRUE(xt::any_nan(xform::transform_point(dq::identity(), xform::vec3<T>(n, 0, 0))));
    EXPECT_TRUE(any_nan(dq::from_rotation_translation(xform::quat<T>::identity(), xform::vec3<T>(0, n, 0))));
    EXPECT_TRUE(std::isnan(xform::norm(dq{xform::quat<T>::identity(), xform::quat<T>::from_xyzw(n, 0, 0, 0)}).dual));
}

// ---- algebra --------------------------------------------------------------------------------------

TYPED_TEST(DualQuat, ProductIsRigidComposition) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(702);
    worst_case w_rot, w_t, w_rigid, w_unit;
    for (int i = 0; i < 1000; ++i) {
        const xform::rigid<T> a = random_rigid<T>(r), b = random_rigid<T>(r);
        const xform::dual_quat<T> qa = xform::to_dual_quat(a), qb = xform::to_dual_quat(b);
        const lrigid ra = rigid_of(qa), rb = rigid_of(qb), ref = ra * rb;  // a(b(x)): b first
        const xform::dual_quat<T> p = qa * qb;
        const terr e = transform_error(ref, p);
        const ld sc = tscale({ra, rb});
        w_rot.add(e.rot / xt::eps<T>(), [&] { return str(i); });
        w_t.add(e.trans / sc / xt::eps<T>(), [&] { return str(i); });
        // the same transform as rigid's product
        const terr er = transform_error(ld_rigid(a * b), p);
        w_rigid.add(std::fmax(er.rot, er.trans / sc) / xt::eps<T>(), [&] { return str(i); });
        w_unit.add(std::fmax(unit_real_error(p), dual_norm_error(p) / sc) / xt::eps<T>(), [&] { return str(i); });
        xform::dual_quat<T> c = qa;
        c *= qb;
        // the same product; bitwise unless the two (force-inlined) call sites contract into
        // multiply-adds differently
        for (int k = 0; k < 8; ++k)
            EXPECT_LE(std::fabs(static_cast<ld>(c.data()[k]) - static_cast<ld>(p.data()[k])), 2 * xt::eps<T>() * sc) << k;
    }
    check<T>("a * b rotation vs long double a(b(x))", w_rot, 2.25);  // GCC 1.73 / 1.97, Clang 1.89 / 1.90
    check<T>("a * b translation vs long double, / max(1, |ta| + |tb|)", w_t, 1.5);  // GCC 1.25 / 1.28, Clang 1.16 / 1.28
    check<T>("a * b vs rigid a * b", w_rigid, 2.5);  // GCC 2.19 / 1.81, Clang 1.99 / 1.89
    check<T>("a * b unit errors (|1 - |r||, |r . d|)", w_unit, 1.5);  // GCC 1.16 / 1.08, Clang 1.18 / 1.30
}

TYPED_TEST(DualQuat, TransformPointMatchesRigid) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(703);
    worst_case w_p, w_v, w_rig, w_sandwich;
    for (int i = 0; i < 2000; ++i) {
        const xform::rigid<T> x = random_rigid<T>(r, i % 4 == 0 ? 1e3L : 10);
        const xform::dual_quat<T> q = xform::to_dual_quat(x);
        const xform::vec3<T> p = random_vec3<T>(r);
        const lrigid xl = rigid_of(q);
        const lvec3 ref = xt::rotate(xl.q, xt::to_ld(p)) + xl.t;
        // R p + t can cancel: the error is relative to |p| + |t|, the size of the terms
        const ld sc = std::fmax(1, xt::length(xt::to_ld(p)) + xt::length(xl.t));
        const xform::vec3<T> y = xform::transform_point(q, p);
        w_p.add(xt::max_abs_diff(ref, y) / sc / xt::eps<T>(), [&] { return str(i); });
        w_rig.add(vdiff(xt::to_ld(xform::transform_point(x, p)), xt::to_ld(y)) / sc / xt::eps<T>(), [&] { return str(i); });
        expect_same_up_to_fma(q * p, y, sc, 3, str(i));  // operator* is transform_point
        const lvec3 rv = xt::rotate(xl.q, xt::to_ld(p));
        w_v.add(xt::max_abs_diff(rv, xform::transform_vector(q, p)) / std::fmax(1, xt::length(rv)) / xt::eps<T>(), [&] { return str(i); });
        // the point action as a sandwich with the combined conjugate: q (1 + eps p) q_bar* = 1 + eps (R p + t)
        const xform::dual_quat<T> s = q * xform::dual_quat<T>{xform::quat<T>(), xform::quat<T>::pure(p)} * xform::combined_conjugate(q);
        w_sandwich.add(xt::max_nan(xt::max_nan(xt::max_abs_diff(ref, s.dual.vec()), std::fabs(static_cast<ld>(s.dual.w))) / sc,
                                   qdiff(xt::to_ld(s.real), lquat{})) /
                           xt::eps<T>(),
                       [&] { return str(i); });
    }
    // 9.5: the rounding count of the formula (tests/support/transform_accuracy.hpp), 18.64 u;
    // GCC 2.22 / 2.24, Clang 2.84 / 2.26 here, 3.82 (double, Clang -O1 -ffp-contract=off, |p| 100)
    check<T>("transform_point vs long double R p + t, / max(1, |p| + |t|)", w_p, 9.5);
    check<T>("transform_point vs rigid's transform_point", w_rig, 2.75);  // GCC 2.35 / 2.22, Clang 2.47 / 2.35
    check<T>("transform_vector vs long double R v", w_v, 3.75);  // GCC 2.99 / 2.72, Clang 3.30 / 2.81
    check<T>("q (1 + eps p) combined_conjugate(q) vs R p + t", w_sandwich, 2);  // GCC 1.38 / 1.55, Clang 1.75 / 1.61
}

TYPED_TEST(DualQuat, ConjugateAndInverseIdentities) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(704);
    worst_case w_qc, w_anti, w_inv_unit, w_inv_general, w_inv_product, w_norm, w_norm_unit, w_dot;
    for (int i = 0; i < 1000; ++i) {
        const dq a = random_dq<T>(r), b = random_dq<T>(r);
        const lrigid ra = rigid_of(a);
        const ld sc = tscale({ra});
        // involutions, exactly
        EXPECT_EQ(xform::quaternion_conjugate(xform::quaternion_conjugate(a)), a);
        EXPECT_EQ(xform::dual_number_conjugate(xform::dual_number_conjugate(a)), a);
        EXPECT_EQ(xform::combined_conjugate(xform::combined_conjugate(a)), a);
        EXPECT_EQ(xform::combined_conjugate(a), xform::dual_number_conjugate(xform::quaternion_conjugate(a)));
        EXPECT_EQ(xform::combined_conjugate(a), xform::quaternion_conjugate(xform::dual_number_conjugate(a)));
        // the dual-number conjugate: same rotation, opposite translation (exactly)
        EXPECT_EQ(xform::dual_number_conjugate(a).translation(), -a.translation());
        // the quaternion conjugate is the inverse of a unit dual quaternion, on both sides
        const dq e1 = a * xform::quaternion_conjugate(a), e2 = xform::quaternion_conjugate(a) * a;
        w_qc.add(xt::max_nan(dq_diff(ldq{}, to_ldq(e1)), dq_diff(ldq{}, to_ldq(e2))) / sc / xt::eps<T>(), [&] { return str(i); });
        // an anti-automorphism: conj(a b) = conj(b) conj(a)
        const ld scab = tscale({ra, rigid_of(b)});
        w_anti.add(dq_diff(to_ldq(xform::quaternion_conjugate(a * b)), to_ldq(xform::quaternion_conjugate(b) * xform::quaternion_conjugate(a))) /
                       scab / xt::eps<T>(),
                   [&] { return str(i); });
        // inverse == quaternion conjugate for unit input
        w_inv_unit.add(dq_diff(to_ldq(xform::quaternion_conjugate(a)), to_ldq(xform::inverse(a))) / sc / xt::eps<T>(), [&] { return str(i); });
        // inverse of a general dual quaternion (scaled real, dual not orthogonal): the long double
        // dual-number inverse (r^-1, -r^-1 d r^-1)
        const T k = static_cast<T>(r.uniform(0.25L, 4));
        dq g = a * k;
        g.dual = g.dual + g.real * static_cast<T>(r.uniform(-1, 1));
        const ldq gl = to_ldq(g);
        const lquat ri = qscale(xt::conj(gl.r), 1 / qdot(gl.r, gl.r));
        const ldq gi{ri, qneg(ri * gl.d * ri)};
        const ld gs = std::fmax(1, xt::norm(gi.r)) * sc;
        w_inv_general.add(dq_diff(gi, to_ldq(xform::inverse(g))) / gs / xt::eps<T>(), [&] { return str(i); });
        w_inv_product.add(dq_diff(ldq{}, to_ldq(g * xform::inverse(g))) / sc / xt::eps<T>(), [&] { return str(i); });
        // norms: dual numbers, (|r|, r . d / |r|) and (|r|^2, 2 r . d)
        const ld nr = xt::norm(gl.r), nd = qdot(gl.r, gl.d) / nr;
        const xform::dual_scalar<T> n = xform::norm(g), n2 = xform::norm_squared(g);
        const ld nr_t = static_cast<ld>(n.real), nd_t = static_cast<ld>(n.dual), n2r_t = static_cast<ld>(n2.real), n2d_t = static_cast<ld>(n2.dual);
        w_norm.add(xt::max_nan(xt::max_nan(std::fabs(nr_t - nr) / nr, std::fabs(nd_t - nd) / (sc * nr)),
                               xt::max_nan(std::fabs(n2r_t - nr * nr) / (nr * nr), std::fabs(n2d_t - 2 * nd * nr) / (sc * nr * nr))) /
                       xt::eps<T>(),
                   [&] { return str(i); });
        w_norm_unit.add(xt::max_nan(std::fabs(static_cast<ld>(xform::norm(a).real) - 1), std::fabs(static_cast<ld>(xform::norm(a).dual)) / sc) /
                            xt::eps<T>(),
                        [&] { return str(i); });
        // dot is the scalar part of a * quaternion_conjugate(b), as a dual number
        const ldq pab = to_ldq(a) * ldq{xt::conj(xt::to_ld(b.real)), xt::conj(xt::to_ld(b.dual))};
        const xform::dual_scalar<T> d = xform::dot(a, b);
        w_dot.add(xt::max_nan(std::fabs(static_cast<ld>(d.real) - pab.r.w), std::fabs(static_cast<ld>(d.dual) - pab.d.w) / scab) / xt::eps<T>(),
                  [&] { return str(i); });
    }
    check<T>("a * conj(a), conj(a) * a vs identity, / max(1, |t|)", w_qc, 1.25);  // GCC 1.00 / 0.85, Clang 1.00 / 1.05
    check<T>("conj(a b) vs conj(b) conj(a), / max(1, |ta| + |tb|)", w_anti, 1);  // GCC 0.70 / 0.71, Clang 0.75 / 0.69
    check<T>("inverse(unit q) vs quaternion_conjugate(q)", w_inv_unit, 1.75);  // GCC 1.42 / 1.39, Clang 1.42 / 1.49
    check<T>("inverse(general q) vs long double", w_inv_general, 1.75);  // GCC 1.28 / 1.38, Clang 1.49 / 1.48
    check<T>("g * inverse(g) vs identity, general g", w_inv_product, 1.75);  // GCC 1.24 / 1.59, Clang 1.32 / 1.47
    check<T>("norm, norm_squared (real relative, dual / max(1, |t|))", w_norm, 1.75);  // GCC 1.27 / 1.39, Clang 1.40 / 1.39
    check<T>("norm(unit q) vs (1, 0)", w_norm_unit, 1.25);  // GCC 0.50 / 1.00, Clang 0.50 / 0.50
    check<T>("dot vs scalar part of a conj(b)", w_dot, 1.25);  // GCC 0.86 / 0.79, Clang 0.88 / 0.88
}

TYPED_TEST(DualQuat, NormalizeDriftedInputs) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(705);
    worst_case w_ref, w_unit, w_transform;
    auto measure = [&](const dq& in, const std::string& where) {
        const ldq il = to_ldq(in);
        const lrigid tr = rigid_of(il);  // the transform it represents (scale-free)
        // the projection cancels the dual's component along the real part: the error is relative
        // to the size of the terms, max(1, |t|, |dual| / |real|)
        const ld sc = std::fmax(tscale({tr}), std::sqrt(qdot(il.d, il.d) / qdot(il.r, il.r)));
        const dq out = xform::normalize(in);
        w_ref.add(dq_diff(ldq_normalize(il), to_ldq(out)) / sc / xt::eps<T>(), [&] { return where; });
        w_unit.add(std::fmax(unit_real_error(out), dual_norm_error(out) / sc) / xt::eps<T>(), [&] { return where; });
        const terr e = transform_error(tr, out);
        w_transform.add(std::fmax(e.rot, e.trans / sc) / xt::eps<T>(), [&] { return where; });
    };
    for (int i = 0; i < 500; ++i) {
        const dq a = random_dq<T>(r);
        for (const ld s : {1e-3L, -1e-3L, 0.5L, 3.0L}) {
            // real and dual scaled by 1 + s (a blend before normalization) and the dual drifted
            // along the real part by s (the component no point sees)
            dq q = a * static_cast<T>(1 + s);
            q.dual = q.dual + q.real * static_cast<T>(s);
            measure(q, str(i, s));
        }
    }
    // drift from 1e4 compositions without renormalization (a random walk: four chains, so that
    // at least one drifts far)
    ld drift = 0;
    for (int c = 0; c < 4; ++c) {
        dq chain = dq::identity();
        const dq step = random_dq<T>(r, 1);
        for (int i = 0; i < 10000; ++i) chain = chain * step;
        drift = std::fmax(drift, std::fmax(unit_real_error(chain), dual_norm_error(chain) / tscale({rigid_of(chain)})));
        measure(chain, "chain " + str(c));
    }
    record_measured(std::string("unit error after 1e4 products, before normalize (worst of 4 chains), ") + type_name<T>(), drift / xt::eps<T>());
    EXPECT_GT(drift / xt::eps<T>(), 16) << "the chains must drift for the test to mean anything";
    // magnitudes: the rescaled path
    for (const auto& [label, m] : xt::magnitude_regimes<T>()) {
        if (m > 1e30L && sizeof(T) == 4) continue;  // the dual part (m * |t|) would overflow
        const dq a = random_dq<T>(r);
        measure(a * static_cast<T>(m), label);
    }
    check<T>("normalize vs long double (division by the dual norm), / scale", w_ref, 2.75);  // GCC 1.99 / 2.26, Clang 2.20 / 2.29
    check<T>("normalize unit errors (|1 - |r||, |r . d| / scale)", w_unit, 3.25);  // GCC 2.41 / 2.81, Clang 2.69 / 2.63
    check<T>("normalize keeps the transform", w_transform, 1.25);  // GCC 0.99 / 0.84, Clang 0.99 / 0.93
}

TYPED_TEST(DualQuat, ApproxEqualComparesTransforms) {
    using T = TypeParam;
    xt::rng r(706);
    for (int i = 0; i < 100; ++i) {
        const xform::dual_quat<T> a = random_dq<T>(r);
        EXPECT_TRUE(xform::approx_equal(a, -a, 1)) << "the double cover";
        EXPECT_TRUE(xform::approx_equal(a, a * T(3), 4)) << "scale-free";
        xform::dual_quat<T> b = a;
        b.dual.x = b.dual.x + T(1e-3);
        EXPECT_FALSE(xform::approx_equal(a, b)) << "a translation of 2e-3";
        const xform::dual_quat<T> c = xform::dual_quat<T>::from_rotation(xform::quat_from_axis_angle(xform::vec3<T>::unit_x(), T(1e-3))) * a;
        EXPECT_FALSE(xform::approx_equal(a, c)) << "a rotation of 1e-3";
    }
}

// ---- the screw power and ScLERP ----------------------------------------------------------------------

TYPED_TEST(DualQuat, PowIsTheScrewPower) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(707);
    worst_case w_rot, w_t, w_one, w_inv, w_half;
    for (int i = 0; i < 500; ++i) {
        const dq q = i % 3 == 0 ? relative_to(r, dq::identity(), std::pow(10.0L, r.uniform(-9, 0)), random_lvec(r, 10)) : random_dq<T>(r);
        const lrigid ql = rigid_of(q);
        const ld sc = tscale({ql});
        const ltwist xi = screw_log_ld(ql);
        for (const ld t : {-1.5L, -1.0L, 0.3L, 0.5L, 2.0L}) {
            const lrigid ref = xt::se3_exp_ld(xi * t);
            const terr e = transform_error(ref, xform::pow(q, static_cast<T>(t)));
            w_rot.add(e.rot / std::fmax(1, std::fabs(t)) / xt::eps<T>(), [&] { return str(i, t); });
            w_t.add(e.trans / (sc * std::fmax(1, std::fabs(t))) / xt::eps<T>(), [&] { return str(i, t); });
        }
        EXPECT_EQ(xform::pow(q, T(0)), dq::identity());
        // t = 1: q (its w >= 0 sign); t = -1: the inverse; pow(q, 1/2)^2 == q
        const dq p1 = xform::pow(q, T(1));
        EXPECT_GE(p1.real.w, T(0));
        w_one.add(dq_diff_up_to_sign(to_ldq(q), to_ldq(p1)) / sc / xt::eps<T>(), [&] { return str(i); });
        w_inv.add(dq_diff_up_to_sign(to_ldq(xform::quaternion_conjugate(q)), to_ldq(xform::pow(q, T(-1)))) / sc / xt::eps<T>(), [&] { return str(i); });
        const dq h = xform::pow(q, T(0.5));
        w_half.add(dq_diff_up_to_sign(to_ldq(q), to_ldq(h * h)) / sc / xt::eps<T>(), [&] { return str(i); });
    }
    check<T>("pow(q, t) rotation vs long double exp(t log q)", w_rot, 6.75);  // GCC 5.91 / 5.15, Clang 5.68 / 5.46
    check<T>("pow(q, t) translation, / (max(1, |t|) max(1, |t_q|))", w_t, 5.5);  // GCC 4.36 / 4.67, Clang 4.99 / 4.85
    check<T>("pow(q, 1) vs q up to sign", w_one, 2.5);  // GCC 2.06 / 1.96, Clang 2.03 / 1.98
    check<T>("pow(q, -1) vs quaternion_conjugate(q)", w_inv, 2.75);  // GCC 1.78 / 1.96, Clang 2.49 / 2.27
    check<T>("pow(q, 1/2)^2 vs q", w_half, 2);  // GCC 1.50 / 1.43, Clang 1.63 / 1.58
}

/// Measures sclerp(a, b, t) against the long double screw for each t, and checks the shortest
/// path's sign (the result stays on a's side for t in [0, 1]), unit output and no NaN.
template <class T>
void measure_sclerp(const xform::dual_quat<T>& a, const xform::dual_quat<T>& b, std::initializer_list<ld> ts, worst_case& w_rot,
                    worst_case& w_t, worst_case& w_unit, const std::string& where, bool either_screw = false) {
    const bool flip = xform::dot(a.real, b.real) < T(0);
    const lrigid al = rigid_of(a), pl = rigid_of(flip ? -b : b);
    const ld sc = tscale({al, pl});
    for (const ld t : ts) {
        const xform::dual_quat<T> s = xform::sclerp(a, b, static_cast<T>(t));
        ASSERT_TRUE(xform::is_finite(s)) << where << " t = " << t;
        terr e = transform_error(sclerp_ld(al, pl, t), s);
        if (either_screw) {
            const terr e2 = transform_error(sclerp_other_ld(al, pl, t), s);
            if (std::fmax(e2.rot, e2.trans / sc) < std::fmax(e.rot, e.trans / sc)) e = e2;
        }
        const ld tm = std::fmax(1, std::fabs(t));
        w_rot.add(e.rot / tm / xt::eps<T>(), [&] { return where + " t = " + str(t); });
        w_t.add(e.trans / (sc * tm) / xt::eps<T>(), [&] { return where + " t = " + str(t); });
        w_unit.add(std::fmax(unit_real_error(s), dual_norm_error(s) / sc) / tm / xt::eps<T>(), [&] { return where + " t = " + str(t); });
        if (t >= 0 && t <= 1 && !either_screw) {
            EXPECT_GE(qdot(xt::to_ld(s.real), xt::to_ld(a.real)), -1e-3L) << where << " t = " << t;
        }
    }
}

TYPED_TEST(DualQuat, SclerpMatchesLongDoubleScrew) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(708);
    worst_case w_rot, w_t, w_unit;
    for (int i = 0; i < 400; ++i) {
        const xform::dual_quat<T> a = random_dq<T>(r), b = random_dq<T>(r);
        measure_sclerp(a, b, {0.0L, 0.1L, 0.25L, 0.5L, 0.75L, 0.9L, 1.0L}, w_rot, w_t, w_unit, str(i));
    }
    check<T>("sclerp rotation vs long double screw, random pairs", w_rot, 6.25);  // GCC 5.67 / 4.56, Clang 5.33 / 4.45
    check<T>("sclerp translation vs long double, / max(1, |ta| + |tb|)", w_t, 4);  // GCC 2.88 / 3.41, Clang 3.15 / 2.96
    check<T>("sclerp unit errors", w_unit, 2);  // GCC 1.65 / 1.51, Clang 1.79 / 1.49
}

TYPED_TEST(DualQuat, SclerpEndpointsAreExact) {
    using T = TypeParam;
    xt::rng r(709);
    for (int i = 0; i < 500; ++i) {
        const xform::dual_quat<T> a = random_dq<T>(r), b = random_dq<T>(r);
        const xform::dual_quat<T> p = xform::dot(a.real, b.real) < T(0) ? -b : b;
        EXPECT_EQ(xform::sclerp(a, b, T(0)), a) << i;
        EXPECT_EQ(xform::sclerp(a, b, T(1)), p) << i;
        EXPECT_EQ(xform::sclerp(a, a, T(1)), a) << i;
    }
}

TYPED_TEST(DualQuat, SclerpHasConstantScrewSpeed) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(710);
    constexpr int n = 8;
    worst_case w_angle, w_axial, w_twist;
    for (int i = 0; i < 100; ++i) {
        const xform::dual_quat<T> a = random_dq<T>(r), b = random_dq<T>(r);
        const bool flip = xform::dot(a.real, b.real) < T(0);
        const lrigid al = rigid_of(a), pl = rigid_of(flip ? -b : b);
        const ld sc = tscale({al, pl});
        const ltwist xi = screw_log_ld(inverse(al) * pl);
        const ld theta = xt::length(xi.phi);
        const lvec3 axis = xi.phi / theta;
        const ld d = dot(xi.rho, axis);  // translation along the screw axis
        lrigid prev = al;
        for (int k = 1; k <= n; ++k) {
            const lrigid cur = rigid_of(xform::sclerp(a, b, static_cast<T>(k) / T(n)));
            const ltwist step = screw_log_ld(inverse(prev) * cur);
            const ld angle = xt::length(step.phi);
            const lvec3 step_axis = step.phi / angle;
            // each step turns by theta / n about, and moves by d / n along, the same axis
            w_angle.add(std::fabs(angle - theta / n) / xt::eps<T>(), [&] { return str(i, k); });
            w_axial.add(std::fabs(dot(step.rho, step_axis) - d / n) / sc / xt::eps<T>(), [&] { return str(i, k); });
            w_twist.add(xt::max_nan(vdiff(step.phi, xi.phi * (1.0L / n)), vdiff(step.rho, xi.rho * (1.0L / n)) / sc) / xt::eps<T>(),
                        [&] { return str(i, k); });
            prev = cur;
        }
    }
    check<T>("sclerp step angle vs theta / 8 (absolute)", w_angle, 5);  // GCC 4.39 / 3.43, Clang 4.14 / 4.16
    check<T>("sclerp step axial translation vs d / 8, / scale", w_axial, 2.75);  // GCC 2.48 / 1.95, Clang 2.20 / 2.26
    check<T>("sclerp step twist vs log(a^-1 b) / 8", w_twist, 4.75);  // GCC 4.29 / 3.42, Clang 4.02 / 3.92
}

TYPED_TEST(DualQuat, SclerpTakesTheShortestPath) {
    using T = TypeParam;
    xt::rng r(711);
    int flipped = 0;
    worst_case w_turn;
    for (int i = 0; i < 300; ++i) {
        const xform::dual_quat<T> a = random_dq<T>(r), b = random_dq<T>(r);
        flipped += xform::dot(a.real, b.real) < T(0) ? 1 : 0;
        const lrigid al = rigid_of(a), bl = rigid_of(b);
        const ld total = xt::quat_rotation_distance(al.q, bl.q);  // in [0, pi]
        for (const T t : {T(0.25), T(0.5), T(0.75)}) {
            // b and -b give the same path
            expect_same_up_to_fma(xform::sclerp(a, b, t), xform::sclerp(a, -b, t), tscale({al, bl}), 8, str(i));
            // the rotation turns by t times the shortest angle (at most pi)
            const ld turned = xt::quat_rotation_distance(al.q, rigid_of(xform::sclerp(a, b, t)).q);
            w_turn.add(std::fabs(turned - static_cast<ld>(t) * total) / xt::eps<T>(), [&] { return str(i, t); });
        }
    }
    EXPECT_GT(flipped, 50) << "half of the random pairs need the flip";
    check<T>("sclerp turns by t times the shortest angle (absolute)", w_turn, 4.75);  // GCC 3.36 / 3.76, Clang 3.99 / 4.25
}

TYPED_TEST(DualQuat, SclerpRegimes) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(712);
    const std::initializer_list<ld> ts = {-1.0L, -0.25L, 0.0L, 0.3L, 0.5L, 0.8L, 1.0L, 1.5L, 2.0L};
    struct regime {
        const char* name;
        worst_case rot, t, unit;
        double bound_rot, bound_t, bound_unit;
    };
    regime same{"identity difference (a == b)", {}, {}, {}, 1.25, 1, 0.75};
    // rotation GCC 1.03 / 0.74, Clang 0.94 / 0.94; translation GCC 0.54 / 0.71, Clang 0.54 / 0.63; unit GCC 0.33 / 0.39, Clang 0.38 / 0.34
    regime tiny{"tiny rotation (1e-8) with translation 1e3", {}, {}, {}, 2, 3.25, 1.25};
    // rotation GCC 1.03 / 1.50, Clang 0.94 / 1.66; translation GCC 2.09 / 2.75, Clang 1.82 / 2.28; unit GCC 0.46 / 0.86, Clang 0.57 / 1.01
    regime pure{"pure translation", {}, {}, {}, 1.75, 2.25, 1.5};
    // rotation GCC 1.01 / 1.03, Clang 0.97 / 1.36; translation GCC 1.49 / 1.79, Clang 1.71 / 1.86; unit GCC 1.24 / 1.19, Clang 1.27 / 1.24
    regime near_pi{"near pi (pi - 1e-2 ... well above eps)", {}, {}, {}, 7.5, 3.75, 2};
    // rotation GCC 4.69 / 6.22, Clang 6.08 / 6.64; translation GCC 2.26 / 3.35, Clang 3.17 / 3.29; unit GCC 1.49 / 1.53, Clang 1.58 / 1.65
    regime at_pi{"exactly pi (a identity, b = (n, 0))", {}, {}, {}, 7.25, 6.25, 1.5};
    // rotation GCC 6.38 / 5.16, Clang 6.30 / 4.12; translation GCC 3.84 / 4.11, Clang 3.71 / 5.66; unit GCC 1.09 / 1.12, Clang 1.20 / 1.11
    regime near_pi_amb{"pi within eps (either screw)", {}, {}, {}, 8, 4, 2.25};
    // rotation GCC 7.03 / 7.11, Clang 6.76 / 6.21; translation GCC 3.48 / 3.51, Clang 2.99 / 3.05; unit GCC 1.83 / 1.44, Clang 1.69 / 1.89
    regime extra{"random pairs, t outside [0, 1]", {}, {}, {}, 5.75, 4.25, 1.75};
    // rotation GCC 4.80 / 5.14, Clang 4.82 / 4.53; translation GCC 3.18 / 3.53, Clang 3.31 / 3.68; unit GCC 1.19 / 1.44, Clang 1.33 / 1.54
    for (int i = 0; i < 60; ++i) {
        const dq a = random_dq<T>(r);
        measure_sclerp(a, a, ts, same.rot, same.t, same.unit, str(i));
        const dq id_t = xform::to_dual_quat(xform::rigid<T>{xform::quat<T>(), random_vec3<T>(r)});
        for (const dq& base : {a, id_t}) {
            const dq b = relative_to(r, base, 1e-8L, random_lvec(r, 1e3L));
            measure_sclerp(base, b, ts, tiny.rot, tiny.t, tiny.unit, str(i));
        }
        // the same rounded rotation, different translations; and the identity rotation exactly
        const xform::rigid<T> ar = xform::to_rigid(a);
        const dq b = xform::to_dual_quat(xform::rigid<T>{ar.rotation, random_vec3<T>(r, -100, 100)});
        measure_sclerp(a, b, ts, pure.rot, pure.t, pure.unit, str(i));
        const dq c = xform::to_dual_quat(xform::rigid<T>{xform::quat<T>(), random_vec3<T>(r, -100, 100)});
        measure_sclerp(id_t, c, ts, pure.rot, pure.t, pure.unit, str(i));
        EXPECT_EQ(xform::sclerp(id_t, c, T(0.3)).real, xform::quat<T>()) << "pure translation keeps the rotation";
        // near pi: the difference's half-angle cosine well above rounding, and within it
        for (const ld delta : {1e-2L, 1e-4L, 1e-6L, 1e-8L, 1e-10L, 1e-12L, 0.0L}) {
            const dq bn = relative_to(r, a, xt::rng::pi() - delta, random_lvec(r, 10));
            if (delta > 1e4L * xt::eps<T>())
                measure_sclerp(a, bn, ts, near_pi.rot, near_pi.t, near_pi.unit, str(i, delta));
            else
                measure_sclerp(a, bn, ts, near_pi_amb.rot, near_pi_amb.t, near_pi_amb.unit, str(i, delta), true);
        }
        // exactly pi with an exact difference: the identity and (n, 0)
        const xform::vec3<T> n = xt::from_ld<T>(r.unit_vector());
        const dq bp = xform::to_dual_quat(xform::rigid<T>{xform::quat<T>(n, T(0)), random_vec3<T>(r)});
        measure_sclerp(id_t, bp, ts, at_pi.rot, at_pi.t, at_pi.unit, str(i));
        measure_sclerp(a, random_dq<T>(r), {-1.0L, -0.5L, 1.5L, 2.0L, 3.0L}, extra.rot, extra.t, extra.unit, str(i));
    }
    for (regime* g : {&same, &tiny, &pure, &near_pi, &at_pi, &near_pi_amb, &extra}) {
        check<T>(std::string("sclerp rotation, ") + g->name + " (per max(1, |t|))", g->rot, g->bound_rot);
        check<T>(std::string("sclerp translation, ") + g->name + " (per max(1, |t|))", g->t, g->bound_t);
        check<T>(std::string("sclerp unit errors, ") + g->name, g->unit, g->bound_unit);
    }
}

TYPED_TEST(DualQuat, SclerpNanPropagatesAndFiniteStaysFinite) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    xt::rng r(713);
    const dq a = random_dq<T>(r), b = random_dq<T>(r);
    const T n = nan_v<T>();
    for (int k = 0; k < 8; ++k) {
        dq an = a, bn = b;
        an.data()[k] = n;
        bn.data()[k] = n;
        for (const T t : {T(0), T(0.5), T(1), T(2)}) {
            EXPECT_TRUE(any_nan(xform::sclerp(an, b, t))) << k << " " << t;
            EXPECT_TRUE(any_nan(xform::sclerp(a, bn, t))) << k << " " << t;
            EXPECT_TRUE(any_nan(xform::blend(an, b, t))) << k << " " << t;
            EXPECT_TRUE(any_nan(xform::blend(a, bn, t))) << k << " " << t;
        }
    }
    EXPECT_TRUE(any_nan(xform::sclerp(a, b, n)));
    EXPECT_TRUE(any_nan(xform::pow(a, n)));
    EXPECT_TRUE(any_nan(xform::blend(a, b, n)));
    // finite unit input never gives NaN, down to the smallest and up to large t
    for (const T t : {std::numeric_limits<T>::denorm_min(), T(1e-30), T(0.5), T(1) - std::numeric_limits<T>::epsilon(), T(1e3)}) {
        EXPECT_TRUE(xform::is_finite(xform::sclerp(a, b, t))) << t;
        EXPECT_TRUE(xform::is_finite(xform::sclerp(a, a, t))) << t;
        EXPECT_TRUE(xform::is_finite(xform::sclerp(a, -a, t))) << t;
    }
}

// ---- blending -----------------------------------------------------------------------------------------

TYPED_TEST(DualQuat, BlendOfTwoIsReparametrizedSclerp) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(714);
    worst_case w_rot, w_t, w_nlerp, w_def, w_arr, w_half, w_unit, w_end;
    ld max_dev_rot = 0, max_dev_t = 0;
    for (int i = 0; i < 400; ++i) {
        const dq a = random_dq<T>(r);
        const dq b = i % 4 == 0 ? relative_to(r, a, r.uniform(0, 1e-3L), random_lvec(r, 10)) : random_dq<T>(r);
        const bool flip = xform::dot(a.real, b.real) < T(0);
        const dq p = flip ? -b : b;
        const lrigid al = rigid_of(a), pl = rigid_of(p);
        const ld sc = tscale({al, pl});
        for (const ld t : {0.0L, 0.1L, 0.3L, 0.5L, 0.7L, 0.9L, 1.0L}) {
            const T tt = static_cast<T>(t);
            const dq s = xform::blend(a, b, tt);
            // the same screw axis as ScLERP, reparametrized (Kavan et al. 2008)
            const terr e = transform_error(dlb_two_ld(al, pl, t), s);
            w_rot.add(e.rot / xt::eps<T>(), [&] { return str(i, t); });
            w_t.add(e.trans / sc / xt::eps<T>(), [&] { return str(i, t); });
            w_unit.add(std::fmax(unit_real_error(s), dual_norm_error(s) / sc) / xt::eps<T>(), [&] { return str(i, t); });
            // the rotation is nlerp's
            w_nlerp.add(qdiff(xt::to_ld(xform::nlerp(a.real, b.real, tt)), xt::to_ld(s.real)) / xt::eps<T>(), [&] { return str(i, t); });
            // the definition, in long double
            const ldq def = ldq_normalize(to_ldq(a) * (1 - t) + to_ldq(p) * t);
            w_def.add(dq_diff(def, to_ldq(s)) / sc / xt::eps<T>(), [&] { return str(i, t); });
            // the array form with weights (1 - t, t)
            const dq qs[2] = {a, b};
            const T ws[2] = {T(1) - tt, tt};
            w_arr.add(dq_diff(to_ldq(s), to_ldq(xform::blend(qs, ws, 2))) / sc / xt::eps<T>(), [&] { return str(i, t); });
            // how far DLB is from ScLERP at the same t (not a bound: recorded); at t = 1/2,
            // f(x) = x / 2 and f'(x) = 1 / 2: there the two coincide
            const terr dev = transform_error(sclerp_ld(al, pl, t), s);
            max_dev_rot = std::fmax(max_dev_rot, dev.rot);
            max_dev_t = std::fmax(max_dev_t, dev.trans / sc);
            if (t == 0.5L) w_half.add(std::fmax(dev.rot, dev.trans / sc) / xt::eps<T>(), [&] { return str(i); });
        }
        // the ends: normalize(a) exactly, and b' within rounding
        EXPECT_EQ(xform::blend(a, b, T(0)), xform::normalize(a)) << i;
        w_end.add(dq_diff(to_ldq(p), to_ldq(xform::blend(a, b, T(1)))) / sc / xt::eps<T>(), [&] { return str(i); });
    }
    check<T>("blend(a, b, t) rotation vs reparametrized long double ScLERP", w_rot, 2.25);  // GCC 1.81 / 2.00, Clang 1.94 / 2.01
    check<T>("blend(a, b, t) translation vs reparametrized ScLERP, / scale", w_t, 1.5);  // GCC 0.83 / 1.05, Clang 0.81 / 1.14
    // The same weighted sum and normalization at two sites: equal up to rounding where nothing
    // fuses (0.5); where the compiler may contract, each site may fuse the products of the sum
    // and of the squared norm differently: <= sqrt(2) u per component after dividing by
    // |s| >= 1/sqrt 2, plus u for |s| and u for the final products, 1.7 eps (2 asserted; aarch64
    // GCC, which contracts by default, measures 1.5; x86-64-v3 GCC and Clang 0.00).
    check<T>("blend(a, b, t).real vs nlerp(a.real, b.real, t)", w_nlerp, may_fuse ? 2 : 0.5);
    // 4.75: the sum's rounding (3 u / |s|, |s| >= 1/sqrt(2)) plus normalize's 5 u
    // (tests/support/interp_accuracy.hpp); GCC 0.50 / 0.68, Clang 0.58 / 0.68 here, 1.25 with
    // translations of 1e-3 (no FMA)
    check<T>("blend(a, b, t) vs long double normalize((1 - t) a + t b')", w_def, 4.75);
    // The same formula; only a compiler's multiply-add contraction differs between the two: one
    // product rounded or not (u t |b| / |s| <= sqrt(2) u), then normalize of the nearby sums, whose
    // reciprocal may round one ulp apart (2 u) and whose final products each round (2 u): 5.41 u
    // = 2.71 eps (was 0.75: 0.76 at XFORM_TEST_SEED=2, double, GCC -O2 -march=x86-64-v3).
    // Measured GCC 0.44 / 0.00, Clang 0.00 / 0.00 (default seed)
    check<T>("blend(a, b, t) vs blend({a, b}, {1 - t, t}, 2)", w_arr, 2.75);
    check<T>("blend(a, b, 1/2) vs long double ScLERP at 1/2", w_half, 1.75);  // GCC 1.43 / 1.49, Clang 1.43 / 1.43
    check<T>("blend(a, b, t) unit errors", w_unit, 1.75);  // GCC 1.33 / 1.33, Clang 1.33 / 1.37
    check<T>("blend(a, b, 1) vs b' (sign aligned)", w_end, 0.75);  // GCC 0.55 / 0.52, Clang 0.39 / 0.45
    std::printf("[measured] DLB vs ScLERP at the same t (%s): rotation %.3Lg rad, translation %.3Lg of the scale\n", type_name<T>(),
                max_dev_rot, max_dev_t);
    EXPECT_GT(max_dev_rot, 0.01L) << "DLB is not ScLERP: the relation above must be the reparametrized one";
}

TYPED_TEST(DualQuat, BlendManyMatchesLongDouble) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(715);
    worst_case w_def, w_unit, w_scale3;
    for (int i = 0; i < 500; ++i) {
        const std::size_t count = 1 + static_cast<std::size_t>(i % 6);
        std::vector<dq> qs(count);
        std::vector<T> ws(count);
        // bones near each other (as in skinning) and anywhere, with weights summing to 1
        const dq base = random_dq<T>(r);
        ld sum = 0;
        for (std::size_t k = 0; k < count; ++k) {
            qs[k] = i % 2 ? relative_to(r, base, r.uniform(0, 2), random_lvec(r, 2)) : random_dq<T>(r);
            if (r.uniform() < 0.5L) qs[k] = -qs[k];  // signs must not matter
            ws[k] = static_cast<T>(r.uniform(0.05L, 1));
            sum += static_cast<ld>(ws[k]);
        }
        for (T& w : ws) w = static_cast<T>(static_cast<ld>(w) / sum);
        ldq acc{lquat{0, 0, 0, 0}, lquat{0, 0, 0, 0}};
        ld sc = 1;
        bool near_tie = false;
        for (std::size_t k = 0; k < count; ++k) {
            const ld d = qdot(xt::to_ld(qs[0].real), xt::to_ld(qs[k].real));
            near_tie = near_tie || std::fabs(d) < 1e-3L;
            acc = acc + to_ldq(qs[k]) * (static_cast<ld>(ws[k]) * (d < 0 ? -1 : 1));
            sc += xt::length(rigid_of(qs[k]).t);
        }
        if (near_tie) continue;  // the sign rule's decision is ill-conditioned there
        const dq s = xform::blend(qs.data(), ws.data(), count);
        w_def.add(dq_diff(ldq_normalize(acc), to_ldq(s)) / sc / xt::eps<T>(), [&] { return str(i); });
        w_unit.add(std::fmax(unit_real_error(s), dual_norm_error(s) / sc) / xt::eps<T>(), [&] { return str(i); });
        // weights not summing to 1: the same blend (normalization removes the scale)
        std::vector<T> ws3 = ws;
        for (T& w : ws3) w *= T(3);
        w_scale3.add(dq_diff(to_ldq(s), to_ldq(xform::blend(qs.data(), ws3.data(), count))) / sc / xt::eps<T>(), [&] { return str(i); });
        // flipping every sign (the first included) flips the result
        std::vector<dq> neg = qs;
        for (dq& q : neg) q = -q;
        expect_same_up_to_fma(xform::blend(neg.data(), ws.data(), count), -s, sc, 2, str(i));
    }
    // The sum's n u sum |w_i| / |s| plus normalize's 5 u (tests/support/interp_accuracy.hpp):
    // 5.25 for the skinning case (n = 4, weights >= 0, rotations within 1 rad, |s| >= 0.735);
    // GCC 0.53 / 0.53, Clang 0.52 / 0.55 here (up to 6 bones, translations up to 10 in the
    // scale), 1.07 in the sweep with translations of 1e-3
    check<T>("blend(count, weights) vs long double, / max(1, sum |t|)", w_def, 5.25);
    check<T>("blend unit errors", w_unit, 1.5);  // GCC 1.27 / 1.30, Clang 1.25 / 1.20
    check<T>("blend with weights times 3 vs with weights", w_scale3, 1.25);  // GCC 0.89 / 0.94, Clang 0.75 / 0.99
    // edges: nothing to blend, a zero blend, one input, NaN weight
    EXPECT_EQ(xform::blend<T>(nullptr, nullptr, 0), dq::identity());
    const dq a = random_dq<T>(r);
    const dq two[2] = {a, a};
    const T opposite[2] = {T(1), T(-1)};
    EXPECT_EQ(xform::blend(two, opposite, 2), dq::identity());
    const T one[1] = {T(1)};
    EXPECT_EQ(xform::blend(&a, one, 1), xform::normalize(a));
    const T nanw[2] = {T(0.5), nan_v<T>()};
    EXPECT_TRUE(any_nan(xform::blend(two, nanw, 2)));
}

// ---- GLM ------------------------------------------------------------------------------------------

template <class T>
using gdq = glm::tdualquat<T, glm::defaultp>;
template <class T>
using gq = glm::qua<T, glm::defaultp>;
template <class T>
using gv3 = glm::vec<3, T, glm::defaultp>;

template <class T>
gdq<T> to_glm_dq(const xform::dual_quat<T>& q) {
    return gdq<T>(xform::to_glm(q.real), xform::to_glm(q.dual));
}
template <class T>
xform::dual_quat<T> from_glm_dq(const gdq<T>& g) {
    return {xform::from_glm(g.real), xform::from_glm(g.dual)};
}

TYPED_TEST(DualQuat, MatchesGlmConstructionAndStorage) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(716);
    // GLM's quaternion constructor takes w first; its storage is x, y, z, w (as xform's)
    const gq<T> g1(T(1), T(2), T(3), T(4));
    EXPECT_EQ(xform::from_glm(g1), xform::quat<T>::from_wxyz(1, 2, 3, 4));
    const gdq<T> gid = glm::dual_quat_identity<T, glm::defaultp>();
    EXPECT_EQ(from_glm_dq(gid), dq::identity());
    static_assert(sizeof(gdq<T>) == sizeof(dq));
    worst_case w_ctor;
    for (int i = 0; i < 500; ++i) {
        const xform::rigid<T> x = random_rigid<T>(r);
        const dq q = xform::to_dual_quat(x);
        const gdq<T> g(xform::to_glm(x.rotation), xform::to_glm(x.translation));
        const ld sc = std::fmax(1, xt::length(xt::to_ld(x.translation)));
        w_ctor.add(dq_diff(to_ldq(q), to_ldq(from_glm_dq(g))) / sc / xt::eps<T>(), [&] { return str(i); });
        // the same eight scalars in the same order: real x, y, z, w, dual x, y, z, w
        T raw[8];
        std::memcpy(raw, &g, sizeof raw);
        for (int k = 0; k < 8; ++k) EXPECT_EQ(raw[k], from_glm_dq(g).data()[k]) << k;
        // mat2x4_cast: column 0 real (x, y, z, w), column 1 dual; dualquat_cast reads it back
        const glm::mat<2, 4, T, glm::defaultp> m = glm::mat2x4_cast(to_glm_dq(q));
        EXPECT_EQ(xform::from_glm(m[0]), q.real.xyzw());
        EXPECT_EQ(xform::from_glm(m[1]), q.dual.xyzw());
        EXPECT_EQ(from_glm_dq(glm::dualquat_cast(m)), q);
        // from_rotation is GLM's tdualquat(q) (dual 0); from_translation tdualquat(identity, t)
        EXPECT_EQ(from_glm_dq(gdq<T>(xform::to_glm(x.rotation))), dq::from_rotation(x.rotation));
        EXPECT_EQ(from_glm_dq(gdq<T>(gq<T>(T(1), T(0), T(0), T(0)), xform::to_glm(x.translation))), dq::from_translation(x.translation));
    }
    check<T>("from_rotation_translation vs glm::tdualquat(q, t), / max(1, |t|)", w_ctor, 0.75);  // GCC 0.00 / 0.48, Clang 0.00 / 0.00
}

TYPED_TEST(DualQuat, MatchesGlmProductPointActionAndInverse) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(717);
    worst_case w_prod, w_point, w_inv_point, w_inv, w_inv_drift, w_ours_nonunit;
    ld glm_nonunit = 0;
    for (int i = 0; i < 500; ++i) {
        const dq a = random_dq<T>(r), b = random_dq<T>(r);
        const ld sc = tscale({rigid_of(a), rigid_of(b)});
        w_prod.add(dq_diff(to_ldq(a * b), to_ldq(from_glm_dq(to_glm_dq(a) * to_glm_dq(b)))) / sc / xt::eps<T>(), [&] { return str(i); });
        const xform::vec3<T> p = random_vec3<T>(r);
        const ld ps = sc + xt::length(xt::to_ld(p));
        w_point.add(vdiff(xt::to_ld(xform::transform_point(a, p)), xt::to_ld(xform::from_glm(to_glm_dq(a) * xform::to_glm(p)))) / ps / xt::eps<T>(),
                    [&] { return str(i); });
        // GLM's v * q is the inverse transform
        w_inv_point.add(vdiff(xt::to_ld(xform::transform_point(xform::quaternion_conjugate(a), p)),
                              xt::to_ld(xform::from_glm(xform::to_glm(p) * to_glm_dq(a))))  / ps / xt::eps<T>(),
                        [&] { return str(i); });
        // inverse: for unit input and for a unit real with a drifted dual GLM is right
        w_inv.add(dq_diff(to_ldq(xform::inverse(a)), to_ldq(from_glm_dq(glm::inverse(to_glm_dq(a))))) / sc / xt::eps<T>(), [&] { return str(i); });
        dq drifted = a;
        drifted.dual = drifted.dual + drifted.real * static_cast<T>(r.uniform(-1, 1));
        w_inv_drift.add(dq_diff(to_ldq(xform::inverse(drifted)), to_ldq(from_glm_dq(glm::inverse(to_glm_dq(drifted))))) / sc / xt::eps<T>(),
                        [&] { return str(i); });
        // a non-unit real: GLM's inverse is the conjugate-based formula, off by |r|^2
        const dq g = a * T(2);
        const dq eg = g * from_glm_dq(glm::inverse(to_glm_dq(g)));
        glm_nonunit = std::fmax(glm_nonunit, dq_diff(ldq{}, to_ldq(eg)));
        w_ours_nonunit.add(dq_diff(ldq{}, to_ldq(g * xform::inverse(g))) / sc / xt::eps<T>(), [&] { return str(i); });
    }
    check<T>("a * b vs GLM's tdualquat product", w_prod, 1);  // GCC 0.67 / 0.62, Clang 0.76 / 0.65
    check<T>("transform_point vs GLM's q * v", w_point, 2);  // GCC 1.76 / 1.34, Clang 0.00 / 0.00
    check<T>("transform_point(conj(q), p) vs GLM's v * q", w_inv_point, 1.75);  // GCC 1.44 / 1.40, Clang 1.34 / 1.41
    check<T>("inverse vs glm::inverse, unit q", w_inv, 1.5);  // GCC 0.90 / 0.90, Clang 0.86 / 1.11
    check<T>("inverse vs glm::inverse, unit real with a drifted dual", w_inv_drift, 1.25);  // GCC 0.92 / 1.02, Clang 1.06 / 0.90
    record_glm_defect(std::string("glm::inverse(tdualquat) assumes |real| = 1: q * inverse(q) - identity for |real| = 2, ") + type_name<T>(),
                      "max component " + str(static_cast<double>(glm_nonunit)) + " (xform: " + str(static_cast<double>(w_ours_nonunit.err)) + " eps)");
    check<T>("2 q * inverse(2 q) vs identity", w_ours_nonunit, 1);  // GCC 0.68 / 0.63, Clang 0.66 / 0.65
    EXPECT_GT(glm_nonunit, 1) << "GLM's inverse of 2 q is (conj(q) / 2, ...) times 4: the real part of q * inverse(q) is 4";
}

TYPED_TEST(DualQuat, GlmNormalizeLeavesTheDualPartOfTheNorm) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(718);
    ld glm_dual_norm = 0, ours = 0;
    worst_case w_points, w_real;
    for (int i = 0; i < 300; ++i) {
        const dq a = random_dq<T>(r);
        const ld sc = tscale({rigid_of(a)});
        dq q = a * T(1.25);
        q.dual = q.dual + q.real * T(1e-3);  // drift along the real part: |r . d| = 1.5e-3
        const dq gn = from_glm_dq(glm::normalize(to_glm_dq(q)));
        const dq xn = xform::normalize(q);
        glm_dual_norm = std::fmax(glm_dual_norm, dual_norm_error(gn) / sc);
        ours = std::fmax(ours, dual_norm_error(xn) / sc);
        // the real parts agree, and so do the point actions (the drift is invisible to points)
        w_real.add(qdiff(xt::to_ld(xn.real), xt::to_ld(gn.real)) / xt::eps<T>(), [&] { return str(i); });
        const xform::vec3<T> p = random_vec3<T>(r);
        w_points.add(vdiff(xt::to_ld(xform::transform_point(xn, p)), xt::to_ld(xform::from_glm(to_glm_dq(gn) * xform::to_glm(p)))) / (sc + 10) /
                         xt::eps<T>(),
                     [&] { return str(i); });
    }
    check<T>("normalize(q).real vs glm::normalize(q).real", w_real, 1.25);  // GCC 1.00 / 1.00, Clang 1.00 / 1.00
    check<T>("transform_point(normalize(q)) vs GLM's normalize(q) * p", w_points, 5.25);  // GCC 3.87 / 4.77, Clang 4.42 / 4.77
    worst_case w_ours;
    w_ours.add(ours / xt::eps<T>(), [] { return std::string("drift 1e-3"); });
    check<T>("|real . dual| / max(1, |t|) after normalize", w_ours, 0.5);  // GCC 0.30 / 0.27, Clang 0.31 / 0.30
    record_glm_defect(std::string("glm::normalize(tdualquat) divides by |real| only: |real . dual| / max(1, |t|) after it, input drift 1e-3, ") +
                          type_name<T>(),
                      str(static_cast<double>(glm_dual_norm)) + " (xform: " + str(static_cast<double>(ours / xt::eps<T>())) + " eps)");
    EXPECT_GT(glm_dual_norm, 1e-4L);
    // the zero dual quaternion and a tiny real: GLM divides by a zero length
    const dq z{xform::quat<T>::zero(), xform::quat<T>::zero()};
    const dq gz = from_glm_dq(glm::normalize(to_glm_dq(z)));
    EXPECT_TRUE(any_nan(gz)) << "GLM: 0 / 0";
    EXPECT_EQ(xform::normalize(z), dq::identity());
    const T tiny = sizeof(T) == 4 ? T(1e-30) : T(1e-200);
    const dq small = random_dq<T>(r) * tiny;
    const dq gs = from_glm_dq(glm::normalize(to_glm_dq(small)));
    EXPECT_FALSE(xform::is_finite(gs)) << "GLM: |real|^2 underflows to 0";
    EXPECT_TRUE(xform::is_finite(xform::normalize(small)));
    EXPECT_LE(unit_real_error(xform::normalize(small)) / xt::eps<T>(), 2);
    record_glm_defect(std::string("glm::normalize(tdualquat) of the zero dual quaternion and of one with |real| = ") + str(static_cast<double>(tiny)) +
                          ", " + type_name<T>(),
                      std::string("NaN and ") + (xform::is_finite(gs) ? "finite" : "non-finite") + " (xform: the identity, and unit)");
}

TYPED_TEST(DualQuat, MatchesGlmLerpNormalized) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(719);
    worst_case w;
    ld min_norm = 2;
    for (int i = 0; i < 300; ++i) {
        const dq a = random_dq<T>(r), b = random_dq<T>(r);
        const ld sc = tscale({rigid_of(a), rigid_of(b)});
        for (const T t : {T(0), T(0.25), T(0.5), T(0.75), T(1)}) {
            const dq gl = from_glm_dq(glm::lerp(to_glm_dq(a), to_glm_dq(b), t));
            min_norm = std::fmin(min_norm, xt::norm(xt::to_ld(gl.real)));
            w.add(dq_diff(to_ldq(xform::blend(a, b, t)), to_ldq(xform::normalize(gl))) / sc / xt::eps<T>(), [&] { return str(i, t); });
        }
    }
    // The same arithmetic: 0 without FMA; with FMA the two call sites may contract differently
    // (0.64 eps measured with GCC -march=x86-64-v3).
    check<T>("blend(a, b, t) vs normalize(glm::lerp(a, b, t))", w, xt::kMayFuse ? 1.5 : 0.5);
    record_glm_policy(std::string("glm::lerp(tdualquat) is the un-normalized blend (DLB before its division), ") + type_name<T>(),
                      "|real| down to " + str(static_cast<double>(min_norm)) + "; xform's blend is unit");
    EXPECT_LT(min_norm, 0.8L);
}

TYPED_TEST(DualQuat, MatchesGlmMat3x4Casts) {
    using T = TypeParam;
    using dq = xform::dual_quat<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(720);
    worst_case w_to, w_from, w_glm_unit;
    for (int i = 0; i < 500; ++i) {
        dq q = random_dq<T>(r);
        if (i % 2) {  // non-unit: |real| = 1 +- 1e-3 and a drifted dual; both are exact in scale
            q = q * static_cast<T>(1 + r.uniform(-1e-3L, 1e-3L));
            q.dual = q.dual + q.real * static_cast<T>(r.uniform(-1e-3L, 1e-3L));
        }
        const ld sc = tscale({rigid_of(q)});
        // GLM's mat3x4 holds the rows of [R t]: m34[row][col]
        const glm::mat<3, 4, T, glm::defaultp> m34 = glm::mat3x4_cast(to_glm_dq(q));
        const xform::mat4<T> m = xform::to_mat4(q);
        ld e = 0;
        for (int row = 0; row < 3; ++row)
            for (int col = 0; col < 4; ++col) e = std::fmax(e, std::fabs(static_cast<ld>(m[col][row]) - static_cast<ld>(m34[row][col])));
        w_to.add(e / sc / xt::eps<T>(), [&] { return str(i); });
        // and back: GLM's dualquat_cast(mat3x4) against to_dual_quat(mat4), up to sign
        const dq back = xform::to_dual_quat(m);
        const dq gback = from_glm_dq(glm::dualquat_cast(m34));
        w_from.add(dq_diff_up_to_sign(to_ldq(back), to_ldq(gback)) / sc / xt::eps<T>(), [&] { return str(i); });
        w_glm_unit.add(unit_real_error(gback) / xt::eps<T>(), [&] { return str(i); });
        EXPECT_LE(unit_real_error(back) / xt::eps<T>(), 2);
    }
    check<T>("to_mat4 vs glm::mat3x4_cast (rows), / max(1, |t|)", w_to, 2.5);  // GCC 2.03 / 2.20, Clang 1.76 / 1.88
    check<T>("to_dual_quat(mat4) vs glm::dualquat_cast(mat3x4) up to sign", w_from, 2);  // GCC 1.58 / 1.69, Clang 1.41 / 1.28
    record_measured(std::string("glm::dualquat_cast(mat3x4) |1 - |real|| (not renormalized), ") + type_name<T>(), w_glm_unit.err);
}

} // namespace
