// xform: the quaternion exponential, logarithm, power and square root, for general (non-unit)
// quaternions.
//
// For q = (v, w) with |v| = a:
//   exp(q)    = e^w (sin(a)/a v, cos a)                     (uses w; exp((v, 0)) is unit)
//   log(q)    = (atan2(a, w)/a v, ln |q|)                   (principal branch, angle in [0, pi])
//   pow(q, t) = |q|^t (sin(t alpha) v/a, cos(t alpha)),  alpha = atan2(a, |w|), with q's sign
//               chosen so that w >= 0: the shortest path, so pow(q, t) is the rotation of q scaled
//               to t times its angle (at most pi), as slerp(identity, q, t)
//   sqrt(q)   = pow(q, 1/2) without trigonometry: (v, |q| + |w|) / sqrt(2 (|q| + |w|)), with the
//               same sign choice, so sqrt(q)^2 == q when w >= 0 and == -q when w < 0 (the same
//               rotation as q)
// The exponential is the rotation one: for a pure quaternion (v, 0), exp is the rotation by the
// angle 2|v| about v: exp((phi/2, 0)) == so3::exp(phi). The log of a unit quaternion is
// (phi/2, 0) with phi the rotation vector of q when w >= 0 (of -q's long way round when w < 0:
// the principal log does not fold the sign; `rotation_vector` does).
//
// Angles come from atan2 and sin(a)/a, so tiny vector parts keep their full relative accuracy
// (GLM's exp returns a zero quaternion and its log drops the vector part below |v| = eps; its
// pow returns a real below |v| = sqrt(eps)); docs/glm.md has the measurements.
#ifndef XFORM_QUAT_EXP_HPP
#define XFORM_QUAT_EXP_HPP

#include <cmath>
#include <limits>

#include "detail/atan2.hpp"
#include "detail/sin_cos.hpp"
#include "angle.hpp"
#include "quat.hpp"
#include "rotation.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {
// e^q by a = |v| and its sine and cosine (sin_cos): every T and every q. For float it serves
// |v| beyond the polynomial's domain, out of line, so that the polynomial path is inlined.
template <class T>
XFORM_HD inline quat<T> quat_exp_by_angle(const quat<T>& q) noexcept {
    const vec3<T> v = q.vec();
    const T a = length(v);
    const auto [sn, cs] = detail::sin_cos(a);
    const T s = a > T(0) ? sn / a : T(1);  // sin(a)/a, 1 at a == 0 (a NaN v stays NaN)
    const T e = std::exp(q.w);
    return quat<T>(v * (e * s), e * cs);
}
template <class T>
XFORM_HD XFORM_COLD quat<T> quat_exp_of_large(const quat<T>& q) noexcept {
    return quat_exp_by_angle(q);
}
} // namespace detail

/// The quaternion exponential e^q = e^w (sin(a)/a v, cos a), a = |v|: uses w (a real quaternion
/// (0, w) gives (0, e^w)); tiny and denormal v give e^w (v, 1), never a zero quaternion.
/// exp(log(q)) == q within a few eps for q != 0. Overflows to inf (and inf * 0 to NaN in a
/// component) for w beyond about 88 (float) / 709 (double); NaN gives NaN.
/// - float with |v| <= 3.16 (pi included; host code): sin(a)/a and cos a from 4 |v|^2 in double
///   (detail::half_angle_of_square, as `quat_from_rotation_vector(2 v)`, so exp((phi/2, 0)) is
///   that function's result bit for bit), times e^w (std::exp of the float w), each component
///   rounded once: within 1.504 ulp of the exact e^q of the float input, beyond 2.5e-15 |v_i| e^w
///   (3e-15 e^w for w).
/// - Otherwise a from a scaled norm and its sine and cosine.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> exp(const quat<T>& q) noexcept {
    if constexpr (detail::exp_by_polynomial<T>) {
        // the coefficients of quat_from_rotation_vector(2v) (2v exact in float; where it overflows,
        // u is beyond the domain)
        const detail::exp_coefficients_d c = detail::exp_coefficients_of_square(q.vec() * T(2));
        if (!(c.u <= detail::half_angle_of_square_limit)) return detail::quat_exp_of_large(q);
        const double e = static_cast<double>(std::exp(q.w)), ek = e * c.h.k;
        return quat<T>(vec3<T>(static_cast<T>(c.x * ek), static_cast<T>(c.y * ek), static_cast<T>(c.z * ek)),
                       static_cast<T>(e * c.h.c));
    } else {
        return detail::quat_exp_by_angle(q);
    }
}

/// The principal quaternion logarithm (atan2(a, w)/a v, ln|q|), a = |v|, |q| from a scaled norm:
/// vector part of length in [0, pi]. Right for non-unit q; tiny angles keep their relative
/// accuracy (v / |q| to first order). The scalar part ln|q| is accurate to about 1 eps absolute
/// (not relative: at |q| = 1 + 1e-3 it is 1e-3 with the error of the rounded |q|, some 500 eps of
/// itself). A real q = (0, w): (0, ln w) for w > 0, and for w < 0,
/// where every unit axis is a logarithm, (pi, 0, 0, ln|w|) (the x axis). The zero quaternion
/// gives (0, 0, 0, -inf); NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> log(const quat<T>& q) noexcept {
    const vec3<T> v = q.vec();
    const T a = length(v);
    const T ln = std::log(length(q.xyzw()));
    if (a > T(0)) {
        // th / a would overflow for a below pi / max (tiny v, w <= 0): scaled_to_length handles it
        return quat<T>(detail::scaled_to_length(v, a, detail::atan2_by_atan(a, q.w)), ln);
    }
    if (q.w < T(0)) return quat<T>(vec3<T>(pi_v<T>, T(0), T(0)), ln);
    return quat<T>(v * T(0), ln);  // (0, ln w), w = +inf included; NaN in v or w propagates
}

/// The power q^t along the shortest path: |q|^t (sin(t alpha) v/a, cos(t alpha)) with q's sign
/// chosen so that w >= 0 and alpha = atan2(a, |w|) in [0, pi/2] the half angle. For unit q it is
/// the rotation about q's axis by t times q's angle (at most pi), slerp(identity, q, t): t = 0
/// gives the identity, t = 1 gives q or -q (w >= 0), t = -1 the inverse. The zero quaternion
/// gives (0, 0, 0, 0^t) = 0 for t > 0, the identity for t == 0, inf for t < 0. NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> pow(const quat<T>& q, type_identity_t<T> t) noexcept {
    const quat<T> c = q.w < T(0) ? -q : q;
    const vec3<T> v = c.vec();
    const T a = length(v);
    const T m = std::pow(length(c.xyzw()), t);
    if (!(a > T(0))) return quat<T>(v * T(0) * t, m);  // real q: (0, |q|^t); NaN propagates
    const T alpha = detail::atan2_by_atan(a, c.w);
    const T phi = t * alpha;
    // std's sine and cosine, not detail::sin_cos: with it GCC no longer inlined the arc tangent
    // above into pow, which measured 1.25-1.3x slower (docs/performance.md)
    const T sp = std::sin(phi), cp = std::cos(phi);
    if (alpha < detail::limits<T>::min()) {
        // a subnormal half angle keeps few bits: sin(t alpha) / a = t sinc(t alpha) alpha / a with
        // alpha / a = 1 / w (alpha is that tiny only for a << w)
        const T sinc = phi == T(0) ? T(1) : sp / phi;
        return quat<T>(v * (m * sinc * t / c.w), m * cp);
    }
    return quat<T>(v * (m * sp / a), m * cp);
}

/// The square root along the shortest path, pow(q, 1/2) without trigonometry:
/// (v/2, h) / sqrt(h) with h = (|q| + |w|)/2 and q's sign chosen so that w >= 0. sqrt(q)^2 is q
/// when w >= 0 and -q when w < 0, the same rotation (so for unit q the rotation by half q's
/// angle, at most pi/2). Within 2 eps. The zero quaternion gives zero; an infinite component
/// gives pow(q, 1/2); NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> sqrt(const quat<T>& q) noexcept {
    const quat<T> c = q.w < T(0) ? -q : q;
    const T h = T(0.5) * length(c.xyzw()) + T(0.5) * c.w;
    if (h == T(0)) return quat<T>::zero();
    if (!(h < detail::limits<T>::infinity())) return pow(q, T(0.5));  // infinite (or NaN) q
    const T r = std::sqrt(h);
    return quat<T>(c.vec() * (T(0.5) / r), h / r);
}

XFORM_NAMESPACE_END

#endif // XFORM_QUAT_EXP_HPP
