// xform: projections. Right-handed (the camera looks down -z, y up), with the clip-space depth
// range and the depth order chosen by enums, never by macros:
//   depth_range::negative_one_to_one   OpenGL's NDC z in [-1, 1]   (GLM's _NO)
//   depth_range::zero_to_one           Direct3D, Vulkan, Metal     (GLM's _ZO)
//   depth_order::standard              near -> the low end, far -> the high end
//   depth_order::reversed              near -> the high end, far -> the low end (reversed-Z, for
//                                      float depth buffers: use with zero_to_one)
#ifndef XFORM_PROJECTION_HPP
#define XFORM_PROJECTION_HPP

#include <cmath>

#include "angle.hpp"
#include "mat.hpp"

XFORM_NAMESPACE_BEGIN

/// The clip-space depth range of a projection.
enum class depth_range { negative_one_to_one, zero_to_one };
/// Whether near maps to the low end of the depth range (standard) or to the high end (reversed).
enum class depth_order { standard, reversed };

namespace detail {
// Reverses the depth of a projection: z_ndc -> -z_ndc for [-1, 1], z_ndc -> 1 - z_ndc for [0, 1],
// applied to the clip-space z row (row 2) so the w row is unchanged.
template <class T>
XFORM_HD constexpr mat4<T> reverse_depth(mat4<T> m, depth_range range) noexcept {
    for (int c = 0; c < 4; ++c) m[c].z = range == depth_range::negative_one_to_one ? -m[c].z : m[c].w - m[c].z;
    return m;
}
// A perspective projection without its depth row: x and y scaled by the field of view, w = -z.
template <class T>
XFORM_HD inline mat4<T> perspective_xyw(T fovy, T aspect) noexcept {
    const T f = T(1) / std::tan(fovy * T(0.5));
    mat4<T> m = mat4<T>::zero();
    m[0].x = f / aspect;
    m[1].y = f;
    m[2].w = T(-1);
    return m;
}

// The clip-space z row of a perspective projection (m[2].z, m[3].z). Reversed depth is the
// standard row with near and far swapped, computed directly (not as w - z, which cancels to a
// relative error of eps * far / near in m[2].z).
template <class T>
XFORM_HD constexpr void set_perspective_depth(mat4<T>& m, T z_near, T z_far, depth_range range, depth_order order) noexcept {
    const T n = order == depth_order::reversed ? z_far : z_near;
    const T f = order == depth_order::reversed ? z_near : z_far;
    if (range == depth_range::negative_one_to_one) {
        m[2].z = -(f + n) / (f - n);
        m[3].z = -(T(2) * f * n) / (f - n);
    } else {
        m[2].z = f / (n - f);
        m[3].z = -(f * n) / (f - n);
    }
}
} // namespace detail

/// Perspective projection from a vertical field of view `fovy_angle` (radians, or `60_deg`), `aspect` = width /
/// height and the distances `z_near` < `z_far` (both positive). Maps -z_near and -z_far (view
/// space) to the ends of `range`, in `order`. Degenerate input (fovy 0 or pi, aspect 0,
/// z_near == z_far) divides by zero and gives infinities or NaN.
/// Equals GLM's perspectiveRH_NO / perspectiveRH_ZO for the standard order.
template <class A, class T = angle_scalar_t<A>>
[[nodiscard]] XFORM_HD inline mat4<T> perspective(A fovy_angle, type_identity_t<T> aspect, type_identity_t<T> z_near,
                                                  type_identity_t<T> z_far,
                                                  depth_range range = depth_range::negative_one_to_one,
                                                  depth_order order = depth_order::standard) noexcept {
    mat4<T> m = detail::perspective_xyw(static_cast<T>(fovy_angle), aspect);
    detail::set_perspective_depth(m, z_near, z_far, range, order);
    return m;
}

/// Perspective projection with the far plane at infinity: the limit of `perspective` as z_far
/// grows without bound. With depth_order::reversed and zero_to_one this is the reversed-Z
/// infinite projection (near -> 1, infinity -> 0).
template <class A, class T = angle_scalar_t<A>>
[[nodiscard]] XFORM_HD inline mat4<T> perspective_infinite(A fovy_angle, type_identity_t<T> aspect, type_identity_t<T> z_near,
                                                           depth_range range = depth_range::negative_one_to_one,
                                                           depth_order order = depth_order::standard) noexcept {
    mat4<T> m = detail::perspective_xyw(static_cast<T>(fovy_angle), aspect);
    if (range == depth_range::negative_one_to_one) {
        m[2].z = T(-1);
        m[3].z = T(-2) * z_near;
    } else {
        m[2].z = T(-1);
        m[3].z = -z_near;
    }
    return order == depth_order::reversed ? detail::reverse_depth(m, range) : m;
}

/// Perspective projection of the view frustum with near-plane rectangle [left, right] x
/// [bottom, top] at distance z_near, far plane at z_far (glFrustum, right-handed).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat4<T> frustum(T left, type_identity_t<T> right, type_identity_t<T> bottom,
                                                 type_identity_t<T> top, type_identity_t<T> z_near, type_identity_t<T> z_far,
                                                 depth_range range = depth_range::negative_one_to_one,
                                                 depth_order order = depth_order::standard) noexcept {
    mat4<T> m = mat4<T>::zero();
    m[0].x = T(2) * z_near / (right - left);
    m[1].y = T(2) * z_near / (top - bottom);
    m[2].x = (right + left) / (right - left);
    m[2].y = (top + bottom) / (top - bottom);
    m[2].w = T(-1);
    detail::set_perspective_depth(m, z_near, z_far, range, order);
    return m;
}

/// Orthographic projection of the box [left, right] x [bottom, top] x [-z_far, -z_near] (view
/// space) onto clip space. Equals GLM's orthoRH_NO / orthoRH_ZO for the standard order.
/// left == right, bottom == top or z_near == z_far give infinities or NaN.
template <class T>
[[nodiscard]] XFORM_HD constexpr mat4<T> orthographic(T left, type_identity_t<T> right, type_identity_t<T> bottom,
                                                      type_identity_t<T> top, type_identity_t<T> z_near, type_identity_t<T> z_far,
                                                      depth_range range = depth_range::negative_one_to_one,
                                                      depth_order order = depth_order::standard) noexcept {
    mat4<T> m;
    m[0].x = T(2) / (right - left);
    m[1].y = T(2) / (top - bottom);
    m[3].x = -(right + left) / (right - left);
    m[3].y = -(top + bottom) / (top - bottom);
    if (range == depth_range::negative_one_to_one) {
        m[2].z = T(-2) / (z_far - z_near);
        m[3].z = -(z_far + z_near) / (z_far - z_near);
    } else {
        m[2].z = T(-1) / (z_far - z_near);
        m[3].z = -z_near / (z_far - z_near);
    }
    return order == depth_order::reversed ? detail::reverse_depth(m, range) : m;
}

XFORM_NAMESPACE_END

#endif // XFORM_PROJECTION_HPP
