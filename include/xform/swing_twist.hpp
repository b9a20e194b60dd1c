// xform: swing-twist decomposition of a rotation about an axis: q = swing * twist, with the twist
// a rotation about the axis (applied first) and the swing a rotation about an axis perpendicular
// to it (applied second). Used for joint limits (a cone for the swing, an interval for the twist),
// twist bones and the twist of a limb about its own direction. GLM, Eigen, Imath, SciPy and
// DirectXMath have no counterpart.
//
// With q = (v, w), the unit axis n and p = (v . n, w), the twist is the quaternion ((v . n) n, w)
// normalized: (sin(phi/2) n, cos(phi/2)) with phi = 2 atan2(v . n, w), the twist angle. The swing
// is q * twist^-1, computed directly as (cos(phi/2) v_perp + sin(phi/2) n x v, |p|) / |twist|^2
// with v_perp = v - (v . n) n: its vector part is perpendicular to n by construction (to the
// rounding of v_perp), and dividing by the rounded |twist|^2 (1 within 3 eps) keeps
// swing * twist == q to the rounding of the products, however |twist| rounds.
//
// Signs. twist is canonical: w >= 0, so phi in [-pi, pi]; at w == 0 (a half turn) twist = (n, 0),
// phi = +pi. swing is then fixed by swing * twist == q (sign included): swing.w = +-|p| takes the
// sign of q.w (of v . n when q.w == 0), so a canonical q (w > 0, as to_quat and rotation_between
// return) gives a canonical swing, and -q gives the same twist and -swing.
//
// The singular case: p == 0 (q.w == 0 and v perpendicular to n: a rotation by pi about an axis
// perpendicular to n, a 180-degree swing) has no defined twist (every phi fits): the result is
// twist = identity, swing = q, the limit approached along rotations without twist (v . n == 0).
// Along other paths the twist has other limits: near the singular case the decomposition stays
// exact (swing * twist == q within a few eps, the axes as stated), but the split itself is
// ill-conditioned: phi moves by about eps / |p| (|q| = 1) when q moves by eps.
//
// Accuracy (worst case measured against long double over random rotations, every angle regime,
// non-unit q and the neighbourhood of the singular case, GCC and Clang with and without FMA; see
// tests/test_swing_twist.cpp), in eps of T: |swing * twist - q| 2.2 of |q|; |swing.v . n| 1.3 of
// |q|; |1 - |twist|| 1.7; twist, swing and the twist angle within 1.4, 2.6 and 2.0 eps / h of the
// reference, where h = |p| / |q| (1 / h is the condition number of the split); the twist
// angle's 2.0 is the default seed's, other seeds go slightly above it, and the tests and the
// accuracy sweep assert 2.25. Subnormal q: the
// precision of its components (no rescaling).
#ifndef XFORM_SWING_TWIST_HPP
#define XFORM_SWING_TWIST_HPP

#include <cmath>
#include <limits>

#include "detail/atan2.hpp"
#include "quat.hpp"

XFORM_NAMESPACE_BEGIN

/// The result of `swing_twist_decomposition`: q == swing * twist (twist applied first).
template <class T>
struct swing_twist {
    quat<T> swing;  ///< about an axis perpendicular to the twist axis; |swing| = |q| / |twist|; applied second
    quat<T> twist;  ///< unit, about the twist axis, w >= 0 (canonical); applied first
};

namespace detail {

template <class T>
XFORM_HD constexpr quat<T> swing_twist_nan_quat() noexcept {
    const T n = detail::limits<T>::quiet_NaN();
    return quat<T>(vec3<T>(n), n);
}

// The twist's half-angle pair (sin, cos) before normalization: sigma (v . n, w), sigma = +-1 so
// that the cosine is > 0, or == 0 with the sine > 0 (a half turn is +pi, never -pi); zeros are
// made +0. `flip` says whether sigma is -1.
template <class T>
struct twist_pair {
    T s, c;
    bool flip;
};
template <class T>
XFORM_HD constexpr twist_pair<T> swing_twist_pair(T a, T w) noexcept {
    const bool flip = w < T(0) || (w == T(0) && a < T(0));
    return {(flip ? -a : a) + T(0), (flip ? -w : w) + T(0), flip};
}

} // namespace detail

/// The swing-twist decomposition of q about `unit_axis` n: q == swing * twist, the twist about n
/// (applied first), the swing about an axis perpendicular to n (applied second). twist =
/// normalize((v . n) n, w) made canonical (w >= 0: twist angle in [-pi, pi], +pi at a half turn);
/// swing = q * twist^-1, computed directly so that swing.v . n is zero to rounding; swing.w takes
/// the sign of q.w (of v . n when q.w == 0): a canonical q gives a canonical swing, and -q gives
/// (-swing, twist), bit for bit. For the other order, q == twist * swing2 (the swing first), the
/// twist is the same and swing2 = conj(twist) * q = conj(twist) * swing * twist (the swing with its
/// axis turned back about n by the twist): no second function is needed. Non-unit q: the twist is
/// scale-invariant (always unit), |swing| = |q| / |twist|, so the product is still q; normalize q
/// first for a unit swing. Powers of two scale the swing exactly and leave the twist bit for bit
/// (absent under- and overflow).
/// v . n == 0 exactly gives {q, identity} (no twist); so does the singular case (v . n, w) == 0,
/// a 180-degree swing with no defined twist (the limit along twist-free rotations; nearby the
/// twist moves by about eps / |(v . n, w)|), and the zero quaternion ({zero, identity}).
/// unit_axis must be unit (a zero axis also gives {q, identity}). A NaN or infinite component in
/// q or unit_axis gives NaN in every component of both.
template <class T>
[[nodiscard]] XFORM_HD inline swing_twist<T> swing_twist_decomposition(const quat<T>& q, const vec3<T>& unit_axis) noexcept {
    const vec3<T> v = q.vec();
    const T a = dot(v, unit_axis);
    if (!std::isfinite(a) || !std::isfinite(q.w)) {  // a is NaN or infinite if any input component is
        const quat<T> n = detail::swing_twist_nan_quat<T>();
        return {n, n};
    }
    if (a == T(0)) return {q, quat<T>()};  // no twist (exactly); with q.w == 0 too, the singular case
    const detail::twist_pair<T> p = detail::swing_twist_pair(a, q.w);
    const vec2<T> pv(p.s, p.c);
    const vec2<T> u = normalize(pv);  // sin and cos of half the twist angle
    // 1 / |u|^2 (1 within 3 eps) on the swing makes swing * twist == q however |twist| rounds
    const T k = T(1) / dot(u, u);
    const T h = dot(u, pv) * k;  // |(v . n, w)| / |u|, no under- or overflow
    const vec3<T> v_perp = v - unit_axis * a;
    const quat<T> swing((v_perp * u.y + cross(unit_axis, v) * u.x) * k, p.flip ? -h : h);
    return {swing, quat<T>(unit_axis * u.x, u.y)};
}

/// The signed twist angle of q about `unit_axis` n, in (-pi, pi]: 2 atan2(v . n, w) with the sign
/// of (v . n, w) folded so that w >= 0 (q and -q give the same angle, bit for bit; a half turn,
/// w == 0, gives +pi; an angle within rounding of -pi may round to -pi in T); the angle of
/// `swing_twist_decomposition(q, unit_axis).twist` about n. Relative accuracy for tiny angles.
/// Scale-invariant (non-unit q is fine). The singular case (v . n, w) == 0 (a 180-degree swing)
/// and the zero quaternion give 0. unit_axis must be unit. A NaN or infinite component in q or
/// unit_axis gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline T twist_angle(const quat<T>& q, const vec3<T>& unit_axis) noexcept {
    const T a = dot(q.vec(), unit_axis);
    if (!std::isfinite(a) || !std::isfinite(q.w)) return detail::limits<T>::quiet_NaN();
    const detail::twist_pair<T> p = detail::swing_twist_pair(a, q.w);
    return T(2) * detail::atan2_by_atan(p.s, p.c);
}

XFORM_NAMESPACE_END

#endif // XFORM_SWING_TWIST_HPP
