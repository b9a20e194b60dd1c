// Test support: long double references for the rotation core (matrix to quaternion, log).
#ifndef XFORM_TEST_ROTATION_REFERENCE_HPP
#define XFORM_TEST_ROTATION_REFERENCE_HPP

#include <cmath>

#include "reference.hpp"

namespace xt {

/// Unit quaternion of a (near-)rotation matrix in long double: Shepperd's pivot, then
/// normalized, w >= 0. For a matrix rounded from a rotation it is the rotation the matrix
/// represents to within the rounding.
inline lquat lquat_from_lmat3(const lmat3& m) {
    const ld m00 = m.at(0, 0), m11 = m.at(1, 1), m22 = m.at(2, 2), tr = m00 + m11 + m22;
    lquat q;
    if (tr >= m00 && tr >= m11 && tr >= m22) {
        const ld s = std::sqrt(1 + tr), k = 0.5L / s;
        q = {(m.at(2, 1) - m.at(1, 2)) * k, (m.at(0, 2) - m.at(2, 0)) * k, (m.at(1, 0) - m.at(0, 1)) * k, s / 2};
    } else if (m00 >= m11 && m00 >= m22) {
        const ld s = std::sqrt(1 + m00 - m11 - m22), k = 0.5L / s;
        q = {s / 2, (m.at(0, 1) + m.at(1, 0)) * k, (m.at(0, 2) + m.at(2, 0)) * k, (m.at(2, 1) - m.at(1, 2)) * k};
    } else if (m11 >= m22) {
        const ld s = std::sqrt(1 - m00 + m11 - m22), k = 0.5L / s;
        q = {(m.at(0, 1) + m.at(1, 0)) * k, s / 2, (m.at(1, 2) + m.at(2, 1)) * k, (m.at(0, 2) - m.at(2, 0)) * k};
    } else {
        const ld s = std::sqrt(1 - m00 - m11 + m22), k = 0.5L / s;
        q = {(m.at(0, 2) + m.at(2, 0)) * k, (m.at(1, 2) + m.at(2, 1)) * k, s / 2, (m.at(1, 0) - m.at(0, 1)) * k};
    }
    q = normalize(q);
    if (q.w < 0) q = {-q.x, -q.y, -q.z, -q.w};
    return q;
}

/// Rotation angle in [0, pi] of a quaternion, 2 atan2(|v|, |w|), long double.
inline ld angle_ld(const lquat& q) { return 2 * std::atan2(length(q.vec()), std::fabs(q.w)); }

/// Rotation vector (log) of a quaternion in long double, angle in [0, pi].
inline lvec3 log_ld(const lquat& q) {
    const lvec3 v = q.w < 0 ? -q.vec() : q.vec();
    const ld n = length(v);
    if (n == 0) return {0, 0, 0};
    return v * (2 * std::atan2(n, std::fabs(q.w)) / n);
}

} // namespace xt

#endif // XFORM_TEST_ROTATION_REFERENCE_HPP
