// xform: unit dual quaternions for rigid transforms, as skinning code needs them: composition,
// the point action, screw linear interpolation (ScLERP) and dual-quaternion linear blending (DLB).
//
// A dual quaternion is q = real + eps dual (eps^2 = 0), both parts `quat<T>` (Hamilton, stored
// x, y, z, w). The rigid transform x -> R x + t (rotation first, then translation: the same
// transform as `rigid<T>{r, t}`) is the unit dual quaternion
//   real = r (unit),   dual = 1/2 (t, 0) * r,   so t = 2 vec(dual * conj(real)),
// and "unit" means |real| = 1 and dot(real, dual) = 0 (the dual part of the norm is zero).
// q and -q are the same transform (the double cover, as for quaternions). Composition follows
// the library's rule: `a * b` applies b first, as `rigid`'s operator*, and
// to_dual_quat(a * b) == to_dual_quat(a) * to_dual_quat(b) up to rounding.
//
// Layout: real (x, y, z, w) then dual (x, y, z, w), no padding: the order of GLM's tdualquat
// (real, dual) and of its mat2x4_cast columns. Trivially copyable, standard layout, an aggregate
// (`dual_quat<float>{real, dual}`); default construction gives the identity (real = identity,
// dual = 0).
//
// Three conjugates, named for what they conjugate (Kavan et al. 2007, sec. 3):
//   quaternion_conjugate(q)  = (conj(real), conj(dual))    the inverse of a unit q
//   dual_number_conjugate(q) = (real, -dual)
//   combined_conjugate(q)    = (conj(real), -conj(dual))   the point action: for unit q,
//                              q (1 + eps p) combined_conjugate(q) = 1 + eps (R p + t)
//
// Interpolation. `sclerp` (screw linear interpolation; Kavan, Collins, O'Sullivan, Zara 2006,
// "Dual quaternions for rigid transformation blending", TCD-CS-2006-46) is the constant-speed
// screw motion a (a^-1 b)^t: about the screw axis of a^-1 b by t times its angle and along it by
// t times its axial translation, evaluated as se3::exp(t * se3::log(a^-1 b)) (the twist is twice
// the dual-quaternion logarithm), so tiny angles, pure translations and exactly pi are handled by
// se3's series. `blend` is DLB (Kavan, Collins, Zara, O'Sullivan 2007, "Skinning with dual
// quaternions", I3D; 2008, "Geometric skinning with approximate dual quaternion blending", ACM
// TOG 27(4)): the normalized weighted sum, each input's sign aligned to the first. For two inputs
// a, b with a^-1 b = exp(Theta/2 N) (dual angle Theta = theta + eps d, unit dual axis N: the screw
// axis), DLB is a exp(Phi N) with Phi = f(Theta/2), f(x) = atan2(t sin x, 1 - t + t cos x) on dual
// numbers: the same screw axis as ScLERP, the rotation angle 2 f(theta/2) (nlerp's) and the axial
// translation d f'(theta/2), where ScLERP has t theta and t d; the two coincide at t = 0, 1/2 and
// 1 (f(x) = x/2 at t = 1/2). tests/test_dual_quat.cpp asserts this relation.
//
// Accuracy against long double references, worst cases over the seeded samples of
// tests/test_dual_quat.cpp (suite `DualQuat`), float and double alike, in eps: the doc comment of
// each function states its own.
#ifndef XFORM_DUAL_QUAT_HPP
#define XFORM_DUAL_QUAT_HPP

#include <cmath>
#include <cstddef>

#include "mat.hpp"
#include "quat.hpp"
#include "rigid.hpp"
#include "rotation.hpp"
#include "se3.hpp"
#include "vec.hpp"

XFORM_NAMESPACE_BEGIN

/// A dual number real + eps dual (eps^2 = 0): the value of `dot`, `norm_squared` and `norm` of
/// dual quaternions. An aggregate; default zero.
template <class T>
struct dual_scalar {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    T real{};
    T dual{};
};

namespace detail {
// 2 vec(d conj(r)) = 2 (r.w d.v - d.w r.v + r.v x d.v), not divided by |r|^2.
template <class T>
XFORM_HD constexpr vec3<T> dq_translation_unscaled(const quat<T>& r, const quat<T>& d) noexcept {
    const vec3<T> rv = r.vec(), dv = d.vec();
    return (dv * r.w - rv * d.w + cross(rv, dv)) * T(2);
}
// The rare path of `dual_quat::translation`: |r|^2 under- or overflows, r is zero, or NaN.
template <class T>
XFORM_HD constexpr vec3<T> dq_translation_rescaled(const quat<T>& r, const quat<T>& d) noexcept {
    const T m = max_abs(r.xyzw());
    if (m == T(0)) return vec3<T>();  // zero real: the documented fallback
    const quat<T> rs = r / m, ds = d / m;  // the translation is invariant under scaling both
    return dq_translation_unscaled(rs, ds) / dot(rs, rs);
}
} // namespace detail

/// A dual quaternion real + eps dual; unit ones are rigid transforms x -> R x + t with
/// real = r and dual = 1/2 (t, 0) * r.
template <class T>
struct dual_quat {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    quat<T> real{};                  ///< the rotation r (unit for a unit dual quaternion)
    quat<T> dual = quat<T>::zero();  ///< 1/2 (t, 0) * r

    /// The identity: real = (0, 0, 0, 1), dual = 0.
    [[nodiscard]] XFORM_HD static constexpr dual_quat identity() noexcept { return {}; }

    /// The rigid transform x -> R x + t (rotation first): real = unit_rotation,
    /// dual = 1/2 (t, 0) * unit_rotation (as GLM's tdualquat(q, t)). Exact products, no
    /// normalization: a non-unit rotation gives a non-unit dual quaternion of the same transform
    /// scaled (to_rigid and to_mat4 are scale-free; normalize before transform_point). NaN gives NaN.
    [[nodiscard]] XFORM_HD static constexpr dual_quat from_rotation_translation(const quat<T>& unit_rotation,
                                                                                const vec3<T>& translation) noexcept {
        const vec3<T> h = translation * T(0.5);
        const quat<T>& q = unit_rotation;
        return {q, quat<T>::from_xyzw(h.x * q.w + h.y * q.z - h.z * q.y,   //
                                      -h.x * q.z + h.y * q.w + h.z * q.x,  //
                                      h.x * q.y - h.y * q.x + h.z * q.w,   //
                                      -(h.x * q.x + h.y * q.y + h.z * q.z))};
    }
    /// The rotation alone: (unit_rotation, 0).
    [[nodiscard]] XFORM_HD static constexpr dual_quat from_rotation(const quat<T>& unit_rotation) noexcept {
        return {unit_rotation, quat<T>::zero()};
    }
    /// The translation alone: (identity, (t/2, 0)).
    [[nodiscard]] XFORM_HD static constexpr dual_quat from_translation(const vec3<T>& translation) noexcept {
        return {quat<T>(), quat<T>::pure(translation * T(0.5))};
    }

    /// The rotation part: `real` as stored (unit for a unit dual quaternion; a non-unit real is
    /// still the same rotation for to_mat3, or normalize first). No normalization, so constexpr.
    [[nodiscard]] XFORM_HD constexpr quat<T> rotation() const noexcept { return real; }

    /// The translation t = 2 vec(dual * conj(real)) / |real|^2: exact in scale, so a non-unit
    /// dual quaternion (a blend not yet normalized) gives the translation of its normalized
    /// transform; the component of dual along real (which `normalize` removes) does not enter.
    /// Within 2.1 eps of max(1, |t|). Tiny or huge real is rescaled first (no under- or overflow
    /// of |real|^2); a zero real (no transform) gives the zero vector; NaN gives NaN.
    [[nodiscard]] XFORM_HD constexpr vec3<T> translation() const noexcept {
        const T n2 = dot(real, real);
        if (detail::sq_norm_safe(n2)) return detail::dq_translation_unscaled(real, dual) / n2;
        return detail::dq_translation_rescaled(real, dual);
    }

    /// The eight scalars: real (x, y, z, w) then dual (x, y, z, w), GLM's tdualquat order.
    [[nodiscard]] XFORM_HD T* data() noexcept { return real.data(); }
    [[nodiscard]] XFORM_HD const T* data() const noexcept { return real.data(); }
};

using dual_quatf = dual_quat<float>;
using dual_quatd = dual_quat<double>;

// ---- conversions ------------------------------------------------------------------------------

/// The dual quaternion of a rigid transform: `from_rotation_translation(x.rotation,
/// x.translation)` (components within 0.6 eps of max(1, |t|)); the same transform, and
/// to_dual_quat(a * b) == to_dual_quat(a) * to_dual_quat(b) within 2.2 eps. NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD constexpr dual_quat<T> to_dual_quat(const rigid<T>& x) noexcept {
    return dual_quat<T>::from_rotation_translation(x.rotation, x.translation);
}

/// The dual quaternion of a rigid 4x4 matrix [R t; 0 1], through `to_rigid(m)` (Shepperd,
/// normalized, w >= 0; the last row is not read). Assumes m is rigid: for scale, shear or
/// reflection the result is unit but not meaningful (check with `try_to_rigid`). NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline dual_quat<T> to_dual_quat(const mat4<T>& m) noexcept {
    return to_dual_quat(to_rigid(m));
}

/// The rigid transform of q: rotation normalize(real) (0.6 eps), translation `q.translation()`
/// (2.1 eps of max(1, |t|)). Scale-free (a non-unit q, or one whose dual is not orthogonal to its
/// real part, gives the transform of normalize(q)); a zero real gives the identity; NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline rigid<T> to_rigid(const dual_quat<T>& q) noexcept {
    return {normalize(q.real), q.translation()};
}

/// The 4x4 matrix [R t; 0 1] with R = to_mat3(real) (divided by |real|^2: a rotation for any
/// non-zero real) and t = `q.translation()` (exact in scale, as GLM's mat3x4_cast): within 2.9 eps
/// of to_mat4 of the rigid transform. A zero real gives the identity matrix; NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline mat4<T> to_mat4(const dual_quat<T>& q) noexcept {
    const mat3<T> r = to_mat3(q.real);
    return {vec4<T>(r[0], T(0)), vec4<T>(r[1], T(0)), vec4<T>(r[2], T(0)), vec4<T>(q.translation(), T(1))};
}

// ---- linear-space arithmetic (for blending) ---------------------------------------------------

/// Part-wise sum (a.real + b.real, a.dual + b.dual).
template <class T>
[[nodiscard]] XFORM_HD constexpr dual_quat<T> operator+(const dual_quat<T>& a, const dual_quat<T>& b) noexcept {
    return {a.real + b.real, a.dual + b.dual};
}
/// Part-wise difference.
template <class T>
[[nodiscard]] XFORM_HD constexpr dual_quat<T> operator-(const dual_quat<T>& a, const dual_quat<T>& b) noexcept {
    return {a.real - b.real, a.dual - b.dual};
}
/// Negation: -q is the same transform as q (the double cover).
template <class T>
[[nodiscard]] XFORM_HD constexpr dual_quat<T> operator-(const dual_quat<T>& q) noexcept {
    return {-q.real, -q.dual};
}
/// Both parts times the real scalar s.
template <class T>
[[nodiscard]] XFORM_HD constexpr dual_quat<T> operator*(const dual_quat<T>& q, type_identity_t<T> s) noexcept {
    return {q.real * s, q.dual * s};
}
template <class T>
[[nodiscard]] XFORM_HD constexpr dual_quat<T> operator*(type_identity_t<T> s, const dual_quat<T>& q) noexcept {
    return q * s;
}
/// Both parts divided by the real scalar s (IEEE: s == 0 gives inf or NaN).
template <class T>
[[nodiscard]] XFORM_HD constexpr dual_quat<T> operator/(const dual_quat<T>& q, type_identity_t<T> s) noexcept {
    return {q.real / s, q.dual / s};
}

/// Exact component-wise equality (IEEE). q and -q are different dual quaternions but the same
/// transform: see `approx_equal`.
template <class T>
[[nodiscard]] XFORM_HD constexpr bool operator==(const dual_quat<T>& a, const dual_quat<T>& b) noexcept {
    return a.real == b.real && a.dual == b.dual;
}
template <class T>
[[nodiscard]] XFORM_HD constexpr bool operator!=(const dual_quat<T>& a, const dual_quat<T>& b) noexcept {
    return !(a == b);
}

// ---- algebra ----------------------------------------------------------------------------------

/// The dual-quaternion product (a.real b.real, a.real b.dual + a.dual b.real): for unit a and b
/// the composition that applies b first, matching `rigid`'s operator* (rotation within 2 eps,
/// translation within 1.3 eps of max(1, |t_a| + |t_b|)). Not renormalized (drift of up to about
/// 1 eps per product, some 3e3 eps after 1e4 products; see `normalize`). NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr dual_quat<T> operator*(const dual_quat<T>& a, const dual_quat<T>& b) noexcept {
    return {a.real * b.real, a.real * b.dual + a.dual * b.real};
}
template <class T>
XFORM_HD constexpr dual_quat<T>& operator*=(dual_quat<T>& a, const dual_quat<T>& b) noexcept { return a = a * b; }

/// The quaternion conjugate of both parts, (conj(real), conj(dual)): the inverse of a unit dual
/// quaternion (exact: no rounding), the transform x -> R^T (x - t).
template <class T>
[[nodiscard]] XFORM_HD constexpr dual_quat<T> quaternion_conjugate(const dual_quat<T>& q) noexcept {
    return {conjugate(q.real), conjugate(q.dual)};
}

/// The dual-number conjugate (real, -dual): for a unit q, the transform with the same rotation
/// and the opposite translation, x -> R x - t (still unit).
template <class T>
[[nodiscard]] XFORM_HD constexpr dual_quat<T> dual_number_conjugate(const dual_quat<T>& q) noexcept {
    return {q.real, -q.dual};
}

/// The combined conjugate (conj(real), -conj(dual)), both conjugations at once: the point action
/// of a unit q is q (1 + eps p) combined_conjugate(q) = 1 + eps (R p + t).
template <class T>
[[nodiscard]] XFORM_HD constexpr dual_quat<T> combined_conjugate(const dual_quat<T>& q) noexcept {
    return {conjugate(q.real), -conjugate(q.dual)};
}

/// The multiplicative inverse (real^-1, -real^-1 dual real^-1), for any q with a non-zero real:
/// q * inverse(q) == identity within 1.6 eps, a non-unit real and a dual part not orthogonal to
/// real included. For a unit q it equals `quaternion_conjugate(q)` within 1.5 eps (which is
/// cheaper and exact). A zero real (no inverse) gives the zero dual quaternion, as the quaternion
/// `inverse`; NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline dual_quat<T> inverse(const dual_quat<T>& q) noexcept {
    const quat<T> ri = inverse(q.real);
    return {ri, -(ri * q.dual * ri)};
}

/// The dual-number inner product: the scalar part of a * quaternion_conjugate(b),
/// (dot(a.real, b.real), dot(a.real, b.dual) + dot(a.dual, b.real)).
template <class T>
[[nodiscard]] XFORM_HD constexpr dual_scalar<T> dot(const dual_quat<T>& a, const dual_quat<T>& b) noexcept {
    return {dot(a.real, b.real), dot(a.real, b.dual) + dot(a.dual, b.real)};
}

/// The squared norm as a dual number, (|real|^2, 2 dot(real, dual)): (1, 0) for a unit q.
template <class T>
[[nodiscard]] XFORM_HD constexpr dual_scalar<T> norm_squared(const dual_quat<T>& q) noexcept {
    return {dot(q.real, q.real), T(2) * dot(q.real, q.dual)};
}

/// The norm as a dual number, (|real|, dot(real, dual) / |real|): the real norm (scaled, no
/// under- or overflow) and the dual part of the norm, (1, 0) for a unit q. A zero real gives
/// (0, 0) (the dual part, 0/0, has no limit); NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline dual_scalar<T> norm(const dual_quat<T>& q) noexcept {
    const T n = norm(q.real);
    if (n == T(0)) return {T(0), T(0)};
    return {n, dot(q.real / n, q.dual)};
}

namespace detail {
// The rare path of `normalize(dual_quat)`: |real|^2 under- or overflows, real is zero, or NaN.
template <class T>
XFORM_HD XFORM_COLD dual_quat<T> dq_normalize_rescaled(const dual_quat<T>& q) noexcept {
    const T n = norm(q.real);  // scaled; NaN stays NaN, inf stays inf
    if (n == T(0)) return dual_quat<T>();
    const quat<T> r = q.real / n, d = q.dual / n;  // inf / inf gives NaN
    return {r, d - r * dot(r, d)};
}
} // namespace detail

/// The unit dual quaternion of the same transform (division by the dual-number norm):
/// real <- real / |real|, and with r = real / |real|, d = dual / |real|, dual <- d - r dot(r, d):
/// the real part unit, the dual part made orthogonal to it (removing its component along real,
/// which no point action sees) and scaled like the real part, so the translation is unchanged.
/// Afterwards |1 - |real|| and |dot(real, dual)| are within 2.9 eps of 1 and of the scale
/// max(1, |t|, |dual| / |real|) (a dual far from orthogonal to real cancels in the projection:
/// the error is relative to its size), the components within 2.3 eps of the long double
/// projection. GLM's normalize only divides by |real|. A zero real gives the identity (as the
/// quaternion `normalize`); tiny and huge reals are rescaled first; NaN gives NaN; an infinite
/// component NaN.
template <class T>
[[nodiscard]] XFORM_HD inline dual_quat<T> normalize(const dual_quat<T>& q) noexcept {
    const T n2 = dot(q.real, q.real);
    if (!detail::sq_norm_safe(n2)) return detail::dq_normalize_rescaled(q);
    const T k = T(1) / std::sqrt(n2);
    const quat<T> r = q.real * k, d = q.dual * k;
    return {r, d - r * dot(r, d)};
}

/// True when all eight components are finite.
template <class T>
[[nodiscard]] XFORM_HD inline bool is_finite(const dual_quat<T>& q) noexcept {
    return is_finite(q.real) && is_finite(q.dual);
}

/// True when a and b are the same rigid transform to within tol_eps epsilons, whatever their
/// signs (q and -q are equal) and scales: `approx_equal(to_rigid(a), to_rigid(b), tol_eps)`, the
/// rotations within tol_eps * eps radians and the translations relative to max(1, |t|). NaN
/// gives false.
template <class T>
[[nodiscard]] XFORM_HD inline bool approx_equal(const dual_quat<T>& a, const dual_quat<T>& b, type_identity_t<T> tol_eps = 4) noexcept {
    return approx_equal(to_rigid(a), to_rigid(b), tol_eps);
}

// ---- the group action ---------------------------------------------------------------------------

/// The point p transformed, R p + t, for a unit q: p + 2 (rv x (rv x p + rw p + dv) + rw dv -
/// dw rv) with r = (rv, rw), dual = (dv, dw) (GLM's form: one rotation and the translation
/// 2 vec(dual conj(real)) folded together). Within 9.5 eps of max(1, |p| + |t|) of the long
/// double R p + t (the formula's rounding count, 18.6 u; 3.8 measured without FMA, 2.9 with), and
/// of `transform_point(rigid, p)` within 2.5 eps (measured). Precondition: unit q (not
/// checked; a non-unit q is not a rigid map: normalize first). NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> transform_point(const dual_quat<T>& q, const vec3<T>& p) noexcept {
    const vec3<T> rv = q.real.vec(), dv = q.dual.vec();
    return p + (cross(rv, cross(rv, p) + p * q.real.w + dv) + dv * q.real.w - rv * q.dual.w) * T(2);
}

/// The group action on points: `q * p` is `transform_point(q, p)` (bitwise, except where a
/// compiler contracts the two call sites into multiply-adds differently).
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> operator*(const dual_quat<T>& q, const vec3<T>& p) noexcept {
    return transform_point(q, p);
}

/// The direction v transformed: R v (`rotate(real, v)`, no translation; 3.3 eps of |v|); for a
/// rigid transform normals transform the same way. Precondition: unit real, as for `rotate`.
/// NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> transform_vector(const dual_quat<T>& q, const vec3<T>& v) noexcept {
    return rotate(q.real, v);
}

// ---- interpolation --------------------------------------------------------------------------------

/// The screw power q^t = exp(t log q): the rotation about q's screw axis by t times its angle
/// (taken in [0, pi]: the shortest path, so q and -q give the same result) and the translation
/// along the axis by t times q's, computed as to_dual_quat(se3::exp(t * se3::log(to_rigid(q)))).
/// Within 6 eps (rotation, radians) and 5 eps (translation, of max(1, |t_q|)) per max(1, |t|) of
/// the long double exp(t log q). t = 0 gives the identity exactly; t = 1 gives q (its w >= 0
/// sign) within 2.1 eps; t = -1 the inverse (2.5 eps); any t extrapolates. Tiny angles (se3's
/// series), pure translations (t times the translation) and an angle of exactly pi (the axis
/// sign of `so3::log`) are handled; never NaN for finite q. Scale-free (the power of
/// normalize(q)); a zero real gives the identity; NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline dual_quat<T> pow(const dual_quat<T>& q, type_identity_t<T> t) noexcept {
    return to_dual_quat(se3::exp(se3::log(to_rigid(q)) * t));
}

/// Screw linear interpolation from a (t = 0) to b (t = 1): a * pow(a^-1 b', t), with
/// b' = -b when dot(a.real, b.real) < 0 (the shortest path: the rotation turns by at most pi) and
/// a^-1 = quaternion_conjugate(a). The constant-speed screw motion: equal steps of t give equal
/// steps of angle about, and translation along, one fixed screw axis. Returns a exactly at t = 0
/// (up to the sign of zeros) and b' exactly at t = 1; t outside [0, 1] extrapolates along the
/// same screw. An identity difference (a == b) stays at a, a pure translation moves on a
/// straight line (lerp of the translations), and an angle of exactly pi takes so3::log's axis
/// sign; never NaN for finite unit input. Against a long double screw interpolation: rotation
/// within 5.7 eps (radians) and translation within 3.5 eps of max(1, |t_a| + |t_b|) for t in
/// [0, 1]; per max(1, |t|), within 7.2 eps and 5.7 eps over every regime (near and exactly pi,
/// extrapolation); the steps of equal t agree in angle within 4.4 eps. Precondition: unit a and b
/// (not checked): for a non-unit a the result carries a's norm (to_rigid and to_mat4 still read
/// the right transform). NaN in gives NaN out, t = 0 included.
template <class T>
[[nodiscard]] XFORM_HD inline dual_quat<T> sclerp(const dual_quat<T>& a, const dual_quat<T>& b, type_identity_t<T> t) noexcept {
    const dual_quat<T> p = dot(a.real, b.real) < T(0) ? -b : b;
    if (t == T(1) && is_finite(a)) return p;
    return a * pow(quaternion_conjugate(a) * p, t);
}

/// Dual-quaternion linear blending of two transforms (DLB, Kavan et al. 2007):
/// normalize((1 - t) a + t b'), b' = -b when dot(a.real, b.real) < 0. Not ScLERP: the same screw
/// axis, but the rotation is nlerp's (`nlerp(a.real, b.real, t)`, fastest mid-way) and the axial
/// translation is reparametrized with it (see the header comment; within 2 eps of that relation,
/// and within 1.5 eps of ScLERP at t = 1/2, where the two coincide); cheap, and unit at every t
/// (|1 - |real|| within 1.75 eps; 1.4 typical). Within 4.75 eps of max(1, |t_a| + |t_b|) of the
/// long double normalize((1 - t) a + t b') for t in [0, 1] (first order: the sum's rounding,
/// 3 u / |s| with |s| >= 1/sqrt(2), plus normalize's 5 u; 1.25 measured, dominated by the real
/// part when the translations are small). normalize(a) exactly at t = 0, b' within 0.6 eps at
/// t = 1. A zero blend gives the identity (as `normalize`); NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline dual_quat<T> blend(const dual_quat<T>& a, const dual_quat<T>& b, type_identity_t<T> t) noexcept {
    const dual_quat<T> p = dot(a.real, b.real) < T(0) ? -b : b;
    return normalize(a * (T(1) - t) + p * t);
}

/// Dual-quaternion linear blending of `count` transforms with `weights` (DLB, Kavan et al. 2007,
/// the skinning blend): normalize(sum_i w_i s_i q_i), s_i = -1 where dot(q_0.real, q_i.real) < 0
/// (each sign aligned to the first), else 1. Weights need not sum to 1 (normalization removes a
/// common scale) and may be negative. Against the long double blend, per max(1, sum of |t_i|),
/// within (n u sum |w_i| / |s| + 5 u), u = eps / 2, s the weighted sum's real part (the sum's
/// rounding plus normalize's): 5.25 eps for the skinning case (4 transforms, weights >= 0 summing
/// to 1, rotations within 1 rad of a common one, |s| >= sqrt(cos 1) = 0.735); 1.07 measured with small
/// translations, where the real part's error is not divided away. Unit within 1.5 eps (1.3
/// typical). A unit result for any inputs whose blend is non-zero;
/// count == 0 and a zero blend (weights summing to zero on equal transforms) give the identity;
/// NaN in a weight or a transform gives NaN. Both pointers may be null when count == 0.
template <class T>
[[nodiscard]] XFORM_HD inline dual_quat<T> blend(const dual_quat<T>* transforms, const T* weights, std::size_t count) noexcept {
    if (count == 0) return dual_quat<T>();
    const quat<T> first = transforms[0].real;
    dual_quat<T> s = transforms[0] * weights[0];
    for (std::size_t i = 1; i < count; ++i) {
        const T w = dot(first, transforms[i].real) < T(0) ? -weights[i] : weights[i];
        s = s + transforms[i] * w;
    }
    return normalize(s);
}

XFORM_NAMESPACE_END

#endif // XFORM_DUAL_QUAT_HPP
