// xform: affine transforms. Builders for translation, scale, shear, axis rotations,
// rotation about an axis through a point and reflection, in three forms that say by namespace
// which a matrix is:
//   xform::        3D homogeneous transforms (mat4)
//   xform::linear  3D linear maps (mat3)
//   xform::h2d     2D homogeneous transforms (mat3)
// plus GLM-style post-multiplying helpers (`translate(m, v) == m * translation(v)`), and the
// application of a transform to points (w = 1), vectors (w = 0) and normals (inverse transpose).
//
// Every rotation is active and right-handed: rotation_z(90_deg) takes x to y (slide 12).
#ifndef XFORM_AFFINE_HPP
#define XFORM_AFFINE_HPP

#include <cmath>

#include "angle.hpp"
#include "detail/sin_cos.hpp"
#include "inverse.hpp"
#include "mat.hpp"
#include "rotation.hpp"

XFORM_NAMESPACE_BEGIN

/// The six shear factors of slide 6: `xy` adds xy * y to x, `xz` adds xz * z to x, and so on.
/// The matrix is [1 xy xz; yx 1 yz; zx zy 1] (rows). Zero-initialized: no shear.
template <class T>
struct shear_factors {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    T xy = 0, xz = 0, yx = 0, yz = 0, zx = 0, zy = 0;
};

namespace detail {
/// The rotation about `axis` (0, 1, 2: x, y, z) of the angle whose sine and cosine are s and c:
/// the matrices of slide 12 (linear::rotation_x, _y, _z; euler_to_mat3's first factor).
template <class T>
XFORM_HD XFORM_INLINE mat3<T> axis_rotation(int axis, T s, T c) noexcept {
    if (axis == 0) return {{1, 0, 0}, {0, c, s}, {0, -s, c}};
    if (axis == 1) return {{c, 0, -s}, {0, 1, 0}, {s, 0, c}};
    return {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
}
} // namespace detail

// =============================================================================================
// 3D linear maps (mat3)
// =============================================================================================
namespace linear {

/// Axis-aligned scale diag(s.x, s.y, s.z). Zero or negative factors are allowed (singular or
/// reflecting maps).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> scaling(const vec3<T>& s) noexcept {
    return mat3<T>::diagonal(s);
}
/// Uniform scale s I.
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat3<T> scaling(T s) noexcept {
    return mat3<T>::diagonal(vec3<T>(s));
}
/// Scale by `factor` along `unit_axis` only: I + (factor - 1) n n^T (perpendicular directions
/// are unchanged). factor = -1 is the reflection through the plane normal to n.
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> scaling_along(const vec3<T>& unit_axis, type_identity_t<T> factor) noexcept {
    const vec3<T> k = unit_axis * (factor - T(1));
    return {vec3<T>(1, 0, 0) + k * unit_axis.x, vec3<T>(0, 1, 0) + k * unit_axis.y, vec3<T>(0, 0, 1) + k * unit_axis.z};
}
/// Shear with the six factors of slide 6 (rows [1 xy xz; yx 1 yz; zx zy 1]).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> shearing(const shear_factors<T>& h) noexcept {
    return mat3<T>::from_rows({1, h.xy, h.xz}, {h.yx, 1, h.yz}, {h.zx, h.zy, 1});
}
/// Single-pair shears: `shearing_xy(h)` adds h * y to x, and so on.
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat3<T> shearing_xy(T h) noexcept { shear_factors<T> f; f.xy = h; return linear::shearing(f); }
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat3<T> shearing_xz(T h) noexcept { shear_factors<T> f; f.xz = h; return linear::shearing(f); }
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat3<T> shearing_yx(T h) noexcept { shear_factors<T> f; f.yx = h; return linear::shearing(f); }
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat3<T> shearing_yz(T h) noexcept { shear_factors<T> f; f.yz = h; return linear::shearing(f); }
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat3<T> shearing_zx(T h) noexcept { shear_factors<T> f; f.zx = h; return linear::shearing(f); }
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat3<T> shearing_zy(T h) noexcept { shear_factors<T> f; f.zy = h; return linear::shearing(f); }

/// Rotation about x (slide 12): rows [1 0 0; 0 c -s; 0 s c]. Takes y to z for +90 degrees.
template <class A, class T = angle_scalar_t<A>>
[[nodiscard]] XFORM_HD inline mat3<T> rotation_x(A angle) noexcept {
    const auto [s, c] = detail::sin_cos(static_cast<T>(angle));
    return detail::axis_rotation(0, s, c);
}
/// Rotation about y (slide 12): rows [c 0 s; 0 1 0; -s 0 c]. Takes z to x for +90 degrees.
template <class A, class T = angle_scalar_t<A>>
[[nodiscard]] XFORM_HD inline mat3<T> rotation_y(A angle) noexcept {
    const auto [s, c] = detail::sin_cos(static_cast<T>(angle));
    return detail::axis_rotation(1, s, c);
}
/// Rotation about z (slide 12): rows [c -s 0; s c 0; 0 0 1]. Takes x to y for +90 degrees.
template <class A, class T = angle_scalar_t<A>>
[[nodiscard]] XFORM_HD inline mat3<T> rotation_z(A angle) noexcept {
    const auto [s, c] = detail::sin_cos(static_cast<T>(angle));
    return detail::axis_rotation(2, s, c);
}
/// Rotation by `angle` about `unit_axis` (Rodrigues; same as `mat3_from_axis_angle`).
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> rotation(const vec3<T>& unit_axis, type_identity_t<T> angle) noexcept {
    return mat3_from_axis_angle(unit_axis, angle);
}
/// Reflection through the plane through the origin with normal `unit_normal`: I - 2 n n^T.
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> reflection(const vec3<T>& unit_normal) noexcept {
    return linear::scaling_along(unit_normal, T(-1));
}

} // namespace linear

// =============================================================================================
// 3D homogeneous transforms (mat4)
// =============================================================================================

/// Translation by t: the identity with t in the last column (slide 4).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat4<T> translation(const vec3<T>& t) noexcept {
    return {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {t.x, t.y, t.z, 1}};
}
/// Axis-aligned scale (slide 5).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat4<T> scaling(const vec3<T>& s) noexcept {
    return mat4<T>(linear::scaling(s));
}
/// Uniform scale.
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat4<T> scaling(T s) noexcept {
    return mat4<T>(linear::scaling(s));
}
/// Scale by `factor` along `unit_axis` (see linear::scaling_along).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat4<T> scaling_along(const vec3<T>& unit_axis, type_identity_t<T> factor) noexcept {
    return mat4<T>(linear::scaling_along(unit_axis, factor));
}
/// Shear with the six factors of slides 6-7 (rows [1 xy xz 0; yx 1 yz 0; zx zy 1 0; 0 0 0 1]).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat4<T> shearing(const shear_factors<T>& h) noexcept {
    return mat4<T>(linear::shearing(h));
}
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat4<T> shearing_xy(T h) noexcept { return mat4<T>(linear::shearing_xy(h)); }
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat4<T> shearing_xz(T h) noexcept { return mat4<T>(linear::shearing_xz(h)); }
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat4<T> shearing_yx(T h) noexcept { return mat4<T>(linear::shearing_yx(h)); }
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat4<T> shearing_yz(T h) noexcept { return mat4<T>(linear::shearing_yz(h)); }
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat4<T> shearing_zx(T h) noexcept { return mat4<T>(linear::shearing_zx(h)); }
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat4<T> shearing_zy(T h) noexcept { return mat4<T>(linear::shearing_zy(h)); }

/// Homogeneous rotations about x, y and z (slide 12); see linear::rotation_x.
template <class A, class T = angle_scalar_t<A>>
[[nodiscard]] XFORM_HD inline mat4<T> rotation_x(A angle) noexcept {
    return mat4<T>(linear::rotation_x(angle));
}
template <class A, class T = angle_scalar_t<A>>
[[nodiscard]] XFORM_HD inline mat4<T> rotation_y(A angle) noexcept {
    return mat4<T>(linear::rotation_y(angle));
}
template <class A, class T = angle_scalar_t<A>>
[[nodiscard]] XFORM_HD inline mat4<T> rotation_z(A angle) noexcept {
    return mat4<T>(linear::rotation_z(angle));
}
/// Homogeneous rotation by `angle` about `unit_axis` through the origin.
template <class T>
[[nodiscard]] XFORM_HD inline mat4<T> rotation(const vec3<T>& unit_axis, type_identity_t<T> angle) noexcept {
    return mat4<T>(mat3_from_axis_angle(unit_axis, angle));
}
/// Rotation by `angle` about the line through `point` with direction `unit_axis`:
/// translation(p) * rotation(axis, angle) * translation(-p), computed directly as [R, p - R p].
template <class T>
[[nodiscard]] XFORM_HD inline mat4<T> rotation_about_point(const vec3<T>& unit_axis, type_identity_t<T> angle,
                                                           const vec3<T>& point) noexcept {
    const mat3<T> r = mat3_from_axis_angle(unit_axis, angle);
    const vec3<T> t = point - r * point;
    return {vec4<T>(r[0], 0), vec4<T>(r[1], 0), vec4<T>(r[2], 0), vec4<T>(t, 1)};
}
/// Reflection through the plane with normal `unit_normal` containing `point`:
/// x' = x - 2 (n . (x - p)) n.
template <class T>
[[nodiscard]] XFORM_HD constexpr mat4<T> reflection(const vec3<T>& unit_normal, const vec3<T>& point) noexcept {
    const mat3<T> l = linear::reflection(unit_normal);
    const vec3<T> t = unit_normal * (T(2) * dot(unit_normal, point));
    return {vec4<T>(l[0], 0), vec4<T>(l[1], 0), vec4<T>(l[2], 0), vec4<T>(t, 1)};
}

// ---- post-multiplying helpers (as GLM's): the new transform applies first --------------------

/// m * translation(t).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat4<T> translate(const mat4<T>& m, const vec3<T>& t) noexcept {
    return {m[0], m[1], m[2], m[0] * t.x + m[1] * t.y + m[2] * t.z + m[3]};
}
/// m * scaling(s).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat4<T> scale(const mat4<T>& m, const vec3<T>& s) noexcept {
    return {m[0] * s.x, m[1] * s.y, m[2] * s.z, m[3]};
}
/// m * rotation(unit_axis, angle) (GLM's argument order: rotate(m, angle, axis)).
template <class T>
[[nodiscard]] XFORM_HD inline mat4<T> rotate(const mat4<T>& m, type_identity_t<T> angle, const vec3<T>& unit_axis) noexcept {
    return m * rotation(unit_axis, angle);
}
/// m * shearing(h).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat4<T> shear(const mat4<T>& m, const shear_factors<T>& h) noexcept {
    return m * shearing(h);
}

// ---- applying a transform ---------------------------------------------------------------------

/// The point p transformed by the affine m: (m * (p, 1)).xyz. The last row is not read (use
/// `project_point` for projective matrices).
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> transform_point(const mat4<T>& m, const vec3<T>& p) noexcept {
    return (m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3]).xyz();
}
/// The direction v transformed by m: (m * (v, 0)).xyz; translation does not apply.
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> transform_vector(const mat4<T>& m, const vec3<T>& v) noexcept {
    return (m[0] * v.x + m[1] * v.y + m[2] * v.z).xyz();
}
/// The surface normal n transformed by m: normal_matrix(m) * n (the inverse transpose of the
/// linear part), so it stays perpendicular to transformed tangents. Not normalized. Computes the
/// normal matrix on every call: for many normals, compute `normal_matrix(m)` once.
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> transform_normal(const mat4<T>& m, const vec3<T>& n) noexcept {
    return normal_matrix(m) * n;
}
/// The point p through the projective m, divided by w: (m (p, 1)).xyz / w. At w == 0 (a point
/// on the camera plane) the division gives infinities or NaN (IEEE).
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> project_point(const mat4<T>& m, const vec3<T>& p) noexcept {
    const vec4<T> h = m * vec4<T>(p, T(1));
    return h.xyz() / h.w;
}

// =============================================================================================
// 2D homogeneous transforms (mat3 acting on (x, y, 1))
// =============================================================================================
namespace h2d {

/// Translation by t (slide 4, 2D).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> translation(const vec2<T>& t) noexcept {
    return {{1, 0, 0}, {0, 1, 0}, {t.x, t.y, 1}};
}
/// Axis-aligned scale.
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> scaling(const vec2<T>& s) noexcept {
    return {{s.x, 0, 0}, {0, s.y, 0}, {0, 0, 1}};
}
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat3<T> scaling(T s) noexcept {
    return scaling(vec2<T>(s));
}
/// Shear: `xy` adds xy * y to x, `yx` adds yx * x to y (rows [1 xy 0; yx 1 0; 0 0 1]).
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat3<T> shearing(T xy, T yx) noexcept {
    return {{1, yx, 0}, {xy, 1, 0}, {0, 0, 1}};
}
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat3<T> shearing_xy(T h) noexcept { return shearing(h, T(0)); }
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD constexpr mat3<T> shearing_yx(T h) noexcept { return shearing(T(0), h); }
/// Counter-clockwise rotation by `angle`: rows [c -s 0; s c 0; 0 0 1].
template <class A, class T = angle_scalar_t<A>>
[[nodiscard]] XFORM_HD inline mat3<T> rotation(A angle) noexcept {
    const auto [s, c] = detail::sin_cos(static_cast<T>(angle));
    return {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
}
/// Rotation by `angle` about `point`: [R, p - R p].
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> rotation_about_point(type_identity_t<T> angle, const vec2<T>& point) noexcept {
    const auto [s, c] = detail::sin_cos(static_cast<T>(angle));
    const vec2<T> rp(c * point.x - s * point.y, s * point.x + c * point.y);
    return {{c, s, 0}, {-s, c, 0}, {point.x - rp.x, point.y - rp.y, 1}};
}
/// Reflection through the line with normal `unit_normal` containing `point`.
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> reflection(const vec2<T>& unit_normal, const vec2<T>& point) noexcept {
    const vec2<T> n = unit_normal;
    const T d2 = T(2) * dot(n, point);
    return {{T(1) - T(2) * n.x * n.x, -T(2) * n.x * n.y, 0}, {-T(2) * n.x * n.y, T(1) - T(2) * n.y * n.y, 0}, {d2 * n.x, d2 * n.y, 1}};
}

/// Post-multiplying helpers: m * translation(t), m * scaling(s), m * rotation(angle).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> translate(const mat3<T>& m, const vec2<T>& t) noexcept {
    return {m[0], m[1], m[0] * t.x + m[1] * t.y + m[2]};
}
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> scale(const mat3<T>& m, const vec2<T>& s) noexcept {
    return {m[0] * s.x, m[1] * s.y, m[2]};
}
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> rotate(const mat3<T>& m, type_identity_t<T> angle) noexcept {
    return m * rotation(angle);
}

/// The 2D point p transformed by the affine m: (m (p, 1)).xy; the last row is not read.
template <class T>
[[nodiscard]] XFORM_HD constexpr vec2<T> transform_point(const mat3<T>& m, const vec2<T>& p) noexcept {
    return (m[0] * p.x + m[1] * p.y + m[2]).xy();
}
/// The 2D direction v transformed by m: (m (v, 0)).xy.
template <class T>
[[nodiscard]] XFORM_HD constexpr vec2<T> transform_vector(const mat3<T>& m, const vec2<T>& v) noexcept {
    return (m[0] * v.x + m[1] * v.y).xy();
}
/// The 2D point p through the projective m, divided by w (IEEE at w == 0).
template <class T>
[[nodiscard]] XFORM_HD constexpr vec2<T> project_point(const mat3<T>& m, const vec2<T>& p) noexcept {
    const vec3<T> h = m * vec3<T>(p, T(1));
    return h.xy() / h.z;
}

} // namespace h2d

XFORM_NAMESPACE_END

#endif // XFORM_AFFINE_HPP
