// xform: rigid transforms. `rigid<T>` is a unit quaternion and a translation, x -> R x + t: the
// rotation applies first, then the translation (the 4x4 [R t; 0 1]). Composition follows the
// library's rule: `a * b` applies b first.
//
// Layout: rotation (x, y, z, w) then translation (x, y, z), no padding; trivially copyable,
// standard layout, an aggregate: `rigid<float>{q, t}`. Default construction gives the identity.
//
// Composition multiplies quaternions and does not renormalize: after many products the rotation
// drifts from unit length (about 1 eps per product); call `normalize` now and then.
#ifndef XFORM_RIGID_HPP
#define XFORM_RIGID_HPP

#include <cmath>
#include <limits>
#include <optional>

#include "interpolate.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "rotation.hpp"

XFORM_NAMESPACE_BEGIN

/// A rigid transform (proper rotation and translation): x -> rotation * x + translation.
template <class T>
struct rigid {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    quat<T> rotation{};     ///< unit quaternion
    vec3<T> translation{};

    /// The identity: no rotation, no translation.
    [[nodiscard]] XFORM_HD static constexpr rigid identity() noexcept { return {}; }
};

using rigidf = rigid<float>;
using rigidd = rigid<double>;

/// Composition: (a * b)(x) = a(b(x)), b first: (a.q * b.q, a.q b.t + a.t). Exact in the group
/// (up to rounding); the product quaternion is not renormalized (see `normalize`).
template <class T>
[[nodiscard]] XFORM_HD constexpr rigid<T> operator*(const rigid<T>& a, const rigid<T>& b) noexcept {
    return {a.rotation * b.rotation, rotate(a.rotation, b.translation) + a.translation};
}

/// The point p transformed: R p + t.
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> transform_point(const rigid<T>& a, const vec3<T>& p) noexcept {
    return rotate(a.rotation, p) + a.translation;
}

/// The group action on points: `a * p` is `transform_point(a, p)` = R p + t (bitwise, except
/// where a compiler contracts the two call sites into multiply-adds differently).
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> operator*(const rigid<T>& a, const vec3<T>& p) noexcept {
    return transform_point(a, p);
}

/// The direction v transformed: R v (translation does not apply). For a rigid transform normals
/// transform the same way.
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> transform_vector(const rigid<T>& a, const vec3<T>& v) noexcept {
    return rotate(a.rotation, v);
}

/// The inverse (conj(q), -(conj(q) t)): exact for a unit rotation up to rounding, a * inverse(a)
/// == identity. For a non-unit quaternion it is not the inverse (normalize first).
template <class T>
[[nodiscard]] XFORM_HD constexpr rigid<T> inverse(const rigid<T>& a) noexcept {
    const quat<T> c = conjugate(a.rotation);
    return {c, -rotate(c, a.translation)};
}

/// The 4x4 matrix [R t; 0 1] with R = to_mat3(rotation) (a slightly non-unit quaternion still
/// gives a rotation within 4 eps; the zero quaternion gives R = I).
template <class T>
[[nodiscard]] XFORM_HD inline mat4<T> to_mat4(const rigid<T>& a) noexcept {
    const mat3<T> r = to_mat3(a.rotation);
    return {vec4<T>(r[0], T(0)), vec4<T>(r[1], T(0)), vec4<T>(r[2], T(0)), vec4<T>(a.translation, T(1))};
}

/// The rigid transform of a rigid 4x4 matrix [R t; 0 1]: rotation normalize(to_quat(R)) (Shepperd,
/// w >= 0), translation the last column; the last row is not read. Assumes R is a rotation: for a
/// matrix with scale, shear or reflection the quaternion is still unit but not meaningful (the
/// Shepperd formulas mix the scale into the angle): use `try_to_rigid` to check, or `to_trs` /
/// `decompose` (decompose.hpp) to separate the scale. NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline rigid<T> to_rigid(const mat4<T>& m) noexcept {
    return {normalize(to_quat(linear_part(m))), m[3].xyz()};
}

/// `to_rigid(m)` when m is a rigid transform to within tol_eps epsilons: its linear part passes
/// `is_rotation(R, tol_eps)` (orthonormal, det > 0) and its last row is (0, 0, 0, 1) within
/// tol_eps * eps in each entry; otherwise (scale, shear, reflection, projection, NaN or
/// infinity) an empty optional.
template <class T>
[[nodiscard]] XFORM_HD inline std::optional<rigid<T>> try_to_rigid(const mat4<T>& m, type_identity_t<T> tol_eps = 64) noexcept {
    const T tol = tol_eps * detail::limits<T>::epsilon();
    if (!is_finite(m)) return std::nullopt;
    if (!(std::fabs(m[0].w) <= tol && std::fabs(m[1].w) <= tol && std::fabs(m[2].w) <= tol && std::fabs(m[3].w - T(1)) <= tol))
        return std::nullopt;
    if (!is_rotation(linear_part(m), tol_eps)) return std::nullopt;
    return to_rigid(m);
}

/// Interpolation from a (t = 0) to b (t = 1): slerp of the rotations (shortest path) and lerp of
/// the translations, each on its own. This is not the screw motion (the constant-velocity
/// motion of the body, along which the origin moves on a helix): the origin moves on a straight
/// line. ScLERP of dual quaternions gives the screw motion. t outside [0, 1] extrapolates both.
/// Edges as for `slerp` and `lerp`.
template <class T>
[[nodiscard]] XFORM_HD inline rigid<T> interpolate(const rigid<T>& a, const rigid<T>& b, type_identity_t<T> t) noexcept {
    return {slerp(a.rotation, b.rotation, t), lerp(a.translation, b.translation, t)};
}

/// The same transform with its rotation renormalized (`normalize(quat)`: the zero quaternion
/// becomes the identity, NaN stays NaN); the translation is unchanged.
template <class T>
[[nodiscard]] XFORM_HD inline rigid<T> normalize(const rigid<T>& a) noexcept {
    return {normalize(a.rotation), a.translation};
}

/// True when a and b are the same transform to within tol_eps epsilons: the same rotation up to
/// sign (`same_rotation`, angle at most tol_eps * eps) and translations `approx_equal` (relative
/// to max(1, |t|)). NaN gives false.
template <class T>
[[nodiscard]] XFORM_HD inline bool approx_equal(const rigid<T>& a, const rigid<T>& b, type_identity_t<T> tol_eps = 4) noexcept {
    return same_rotation(a.rotation, b.rotation, tol_eps) && approx_equal(a.translation, b.translation, tol_eps);
}

XFORM_NAMESPACE_END

#endif // XFORM_RIGID_HPP
