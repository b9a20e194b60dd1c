// xform: interpolation of rotations. Spherical linear interpolation of unit quaternions along
// the shortest path (`slerp`) and along the path through the given signs (`slerp_long`), and
// normalized linear interpolation (`nlerp`).
//
// slerp (Shoemake 1985) moves at constant angular speed along the great arc from q0 to q1:
//   q(t) = sin((1 - t) Omega) / sin(Omega) q0 + sin(t Omega) / sin(Omega) q1,
// with the robust 4D angle Omega = 2 atan2(|q0 - q1|, |q0 + q1|): accurate for every angle,
// where acos(q0 . q1) loses half the digits near 0 and gives NaN for a rounded dot just below
// -1 (GLM's `mix`). Measured against a long double slerp of the same inputs: within 3 eps,
// |1 - |q|| within 2 eps for t in [0, 1], never NaN for finite unit input
// (tests/test_interpolate.cpp).
//
// q and -q are the same rotation. The shortest path flips q1 when q0 . q1 < 0, so the rotation
// turns by at most pi; `slerp_long` does not flip and turns the other way round when q0 . q1 < 0.
// t outside [0, 1] extrapolates along the same great circle.
#ifndef XFORM_INTERPOLATE_HPP
#define XFORM_INTERPOLATE_HPP

#include <cmath>

#include "detail/atan2.hpp"
#include "detail/sin_cos.hpp"
#include "quat.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {
// Where slerp's sines come from. `lanes`: sin4, the three sines in one evaluation of the four-lane
// polynomial (detail/sin_cos.hpp), for the throughput of independent slerps (1.4x that of glibc's
// three sinf calls). `libm`: std::sin, whose latency is shorter for angles below pi/4 (glibc skips
// the reduction there: 8.5 ns against 21), for squad's chain of slerps two deep (1.1-1.2x faster
// so).
enum class slerp_sines { lanes, libm };

// The weights form of slerp on the arc from q0 to q1 of 4D angle omega in [0, pi/2]:
// sin((1 - t) omega) / sin(omega) q0 + sin(t omega) / sin(omega) q1. Exactly q0 at t = 0 and q1
// at t = 1; omega == 0 (q0 == q1, or both zero) is the only special case: the linear blend.
template <slerp_sines S = slerp_sines::lanes, class T>
XFORM_HD inline quat<T> slerp_weights(const quat<T>& q0, const quat<T>& q1, T omega, T t) noexcept {
    if (omega == T(0)) return q0 * (T(1) - t) + q1 * t;
    if constexpr (S == slerp_sines::libm) {
        const T s = std::sin(omega);
        return q0 * (std::sin((T(1) - t) * omega) / s) + q1 * (std::sin(t * omega) / s);
    } else {
        const sin_quad<T> w = sin4(omega, (T(1) - t) * omega, t * omega, T(0));
        return q0 * (w.s[1] / w.s[0]) + q1 * (w.s[2] / w.s[0]);
    }
}

// 4D length of a quaternion, scaled so that it neither under- nor overflows.
template <class T>
XFORM_HD inline T quat_length(const quat<T>& q) noexcept {
    return length(q.xyzw());
}
} // namespace detail

/// Spherical linear interpolation from q0 (t = 0) to q1 (t = 1) along the shortest path: q1 is
/// negated when q0 . q1 < 0, so the rotation turns by at most pi. Weights
/// sin((1 - t) Omega) / sin(Omega) and sin(t Omega) / sin(Omega) with
/// Omega = 2 atan2(|q0 - q1|, |q0 + q1|) in [0, pi/2] (Shoemake 1985; the angle as in
/// ALGORITHMS.md). Returns q0 exactly at t = 0 and the (possibly negated) q1 exactly at t = 1;
/// t outside [0, 1] extrapolates at the same angular speed. Within 3 eps of a long double slerp,
/// |1 - |q|| within 2 eps for t in [0, 1] (beyond, the rounding grows with the weights' |1 - t| +
/// |t|: 2.07 measured at t = 1.1), never NaN for finite unit input (q0 == +-q1 included).
/// Precondition: unit q0 and q1 (not checked). Two quaternions of the same non-unit norm give a
/// result of that norm; other non-unit or zero input gives a finite, meaningless result (no NaN):
/// normalize first. NaN in gives NaN out.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> slerp(const quat<T>& q0, const quat<T>& q1, type_identity_t<T> t) noexcept {
    const quat<T> p = dot(q0, q1) < T(0) ? -q1 : q1;
    const T omega = T(2) * detail::atan2_by_atan(detail::quat_length(q0 - p), detail::quat_length(q0 + p));
    return detail::slerp_weights(q0, p, omega, t);
}

namespace detail {
// slerp_long (below) with the sines of S.
template <slerp_sines S, class T>
XFORM_HD inline quat<T> slerp_long_with(const quat<T>& q0, const quat<T>& q1, T t) noexcept {
    const quat<T> dq = q1 - q0;
    quat<T> m = q0 + q1;
    const T a = quat_length(dq), b = quat_length(m);
    const T omega = T(2) * atan2_by_atan(a, b);
    if (!(dot(q0, q1) < T(0))) return slerp_weights<S>(q0, q1, omega, t);  // as slerp; NaN too
    const quat<T> d = dq / a;  // a > 0: q0 . q1 < 0 rules out q1 == q0
    m = m - d * dot(m, d);
    m = m - d * dot(m, d);
    const T mn = quat_length(m);
    // m left at the rounding level of the half sum (q0, q1 antipodal as 4-vectors up to their norms'
    // rounding: q0 + q1 parallel to d) is noise, not a direction: the great circle is not unique
    // there, as at q1 == -q0 exactly.
    const bool plane_known = mn > T(16) * limits<T>::epsilon() * b;
    m = plane_known ? m / mn : quat<T>::from_xyzw(-d.y, d.x, -d.w, d.z);
    const T phi = (t - T(0.5)) * omega;
    if constexpr (S == slerp_sines::libm) {
        return m * std::cos(phi) + d * std::sin(phi);
    } else {
        const sin_cos_pair<T> sc = sin_cos(phi);
        return m * sc.c + d * sc.s;
    }
}
} // namespace detail

/// Spherical linear interpolation from q0 to q1 without the shortest-path flip: the great arc
/// from q0 to q1 as given, so when q0 . q1 < 0 the rotation turns the long way round (by more
/// than pi, up to 2 pi). Where q0 . q1 >= 0 it runs the code of `slerp` (the same result, bitwise
/// unless a compiler contracts the two call sites into multiply-adds differently). For an arc
/// beyond pi/2 (q0 . q1 < 0) it is evaluated in an orthonormal basis of the arc's plane, which
/// stays accurate up to q1 == -q0 (where the weights form divides by sin(Omega) -> 0):
/// q(t) = cos((t - 1/2) Omega) m + sin((t - 1/2) Omega) d, with d = (q1 - q0) / |q1 - q0| and m
/// the half sum q0 + q1 made orthogonal to d (twice) and normalized: unit by construction (so,
/// unlike `slerp`, two inputs of one non-unit norm give a unit result on this branch). Where q1
/// is exactly -q0 the great circle is not unique: the one through m = (-d.y, d.x, -d.w, d.z),
/// perpendicular to d, is taken; so it is where q0 and q1 are antipodal up to rounding (the
/// orthogonalized half sum below 16 eps of |q0 + q1|: a plane that rounding, not the input,
/// would choose). Returns q0 and q1 at t = 0 and 1 to within 2 eps; within 3 eps
/// of a long double evaluation and |1 - |q|| within 2 eps up to the antipode.
/// Precondition: unit q0 and q1 (not checked); NaN in gives NaN out.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> slerp_long(const quat<T>& q0, const quat<T>& q1, type_identity_t<T> t) noexcept {
    return detail::slerp_long_with<detail::slerp_sines::lanes>(q0, q1, t);
}

/// Normalized linear interpolation along the shortest path: normalize((1 - t) q0 + t q1'), with
/// q1' = -q1 when q0 . q1 < 0. The same path as `slerp` but not at constant speed (it is fastest
/// mid-way, by up to sqrt(2) at an angle of pi): cheaper, and accurate enough for small steps
/// and for blending. Unit at every t, extrapolation beyond [0, 1] included; normalize(q0) at
/// t = 0 (within 1 ulp of a unit q0). A zero blend (zero input) gives the identity, as
/// `normalize` does; NaN in gives NaN out.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> nlerp(const quat<T>& q0, const quat<T>& q1, type_identity_t<T> t) noexcept {
    const quat<T> p = dot(q0, q1) < T(0) ? -q1 : q1;
    return normalize(q0 * (T(1) - t) + p * t);
}

XFORM_NAMESPACE_END

#endif // XFORM_INTERPOLATE_HPP
