// Test support: long double quaternion arithmetic on lquat (4D sums, scaling, dot) and the long
// double slerp on a given great arc, shared by tests/test_interpolate.cpp and test_spline.cpp.
#ifndef XFORM_TEST_SLERP_REFERENCE_HPP
#define XFORM_TEST_SLERP_REFERENCE_HPP

#include <cmath>

#include "reference.hpp"

namespace xt::lq {

inline lquat add(const lquat& a, const lquat& b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
inline lquat sub(const lquat& a, const lquat& b) { return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}; }
inline lquat scaled(const lquat& a, ld s) { return {a.x * s, a.y * s, a.z * s, a.w * s}; }
inline lquat neg(const lquat& a) { return scaled(a, -1); }
inline ld dot4(const lquat& a, const lquat& b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }

/// slerp on the great arc from q0 to q1 as given (no flip), in long double: the weights form for
/// q0 . q1 >= 0 (a 4D angle up to pi/2), beyond it the orthonormal basis (m, d) of the arc's plane
/// scaled by the mean norm (exact formulas for the same arc; the second stays well conditioned up
/// to q1 == -q0, with xform's choice of circle at q1 == -q0 exactly): the definition of xform's
/// slerp_long evaluated in long double.
inline lquat slerp_arc_ld(const lquat& q0, const lquat& q1, ld t) {
    const lquat dq = sub(q1, q0);
    lquat m = add(q0, q1);
    const ld a = xt::norm(dq), b = xt::norm(m);
    const ld omega = 2 * std::atan2(a, b);
    if (omega == 0) return add(scaled(q0, 1 - t), scaled(q1, t));
    if (dot4(q0, q1) >= 0) {
        const ld s = std::sin(omega);
        return add(scaled(q0, std::sin((1 - t) * omega) / s), scaled(q1, std::sin(t * omega) / s));
    }
    const lquat d = scaled(dq, 1 / a);
    m = sub(m, scaled(d, dot4(m, d)));
    m = sub(m, scaled(d, dot4(m, d)));
    const ld mn = xt::norm(m);
    m = mn > 0 ? scaled(m, 1 / mn) : lquat{-d.y, d.x, -d.w, d.z};
    const ld r = std::sqrt(a * a + b * b) / 2;
    const ld phi = (t - 0.5L) * omega;
    return add(scaled(m, r * std::cos(phi)), scaled(d, r * std::sin(phi)));
}

} // namespace xt::lq

#endif // XFORM_TEST_SLERP_REFERENCE_HPP
