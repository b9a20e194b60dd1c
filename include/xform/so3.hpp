// xform: SO(3) as a Lie group: the exponential and log maps, the left and right Jacobians of
// the exponential map and their inverses, plus / minus / between in both left and right forms,
// the adjoint, and the continuity tools for rotation vectors (canonicalization into the pi-ball,
// Grassia's reparameterization, unwrapping a sequence) with interpolation in the exponential map.
//
// Group elements are unit quaternions (`quat<T>`); the tangent space is R^3, a rotation vector
// phi = theta * n (angle theta in radians, unit axis n), with hat(phi) its skew matrix. All
// functions live in the namespace `xform::so3`.
//
// Conventions (as Sola, Deray and Atchuthan, "A micro Lie theory for state estimation in
// robotics", 2018, and Barfoot, "State Estimation for Robotics", 2017):
//   right plus   x (+) tau = x * exp(tau)          (tau in the tangent space at x, local frame)
//   left plus    tau (+) x = exp(tau) * x          (tau in the tangent space at the identity)
//   right minus  y (-) x = log(x^-1 * y)           left minus  y (-) x = log(y * x^-1)
//   between(a, b) = a^-1 * b
//   right Jacobian  exp(phi + d) ~= exp(phi) * exp(J_r(phi) d)
//   left Jacobian   exp(phi + d) ~= exp(J_l(phi) d) * exp(phi)
//   J_l(phi) = I + (1 - cos t)/t^2 hat(phi) + (t - sin t)/t^3 hat(phi)^2,  J_r(phi) = J_l(-phi)
//            = J_l(phi)^T, t = |phi|; J_l^-1(phi) = I - hat(phi)/2
//            + (1/t^2 - (1 + cos t)/(2 t sin t)) hat(phi)^2. `plus` and `minus` are the right forms.
//
// Numerics: the coefficients are evaluated in forms that do not cancel: (1 - cos t)/t as
// 2 sin^2(t/2)/t, (t - sin t)/t and 1 - (t/2) cot(t/2) by their Taylor series below the point
// where the closed form stops cancelling (t < 1.5 and t < 1.7, 6 and 8 terms in float, 10 and 15
// in double), so every coefficient is relatively accurate to a few eps for every angle, tiny
// and denormal angles included, and nothing underflows or overflows: the Jacobians are built from
// the unit axis n = phi/|phi|, so huge angles stay finite. float up to |phi| = 6.32 (host
// code) takes another path for exp, the Jacobians J_l and J_r and se3::exp: (1 - cos t)/t^2 and
// (t - sin t)/t^3 as polynomials in |phi|^2 in double (no square root, division or series
// branch), the vector form I + A hat(phi) + B hat(phi)^2, each entry rounded once. Measured
// accuracy: docs/lie.md.
//
// Singularities: the exponential map and the Jacobians are smooth everywhere; the inverse
// Jacobians are singular on the shells |phi| = 2 pi k (k >= 1), where (t/2) cot(t/2) has poles:
// their entries grow like 1 / |2 pi k - t| and are meaningless there (finite but huge at the
// rounded 2 pi). `log` returns angles in [0, pi], so J^-1 of a log is always well conditioned
// (its largest entry is at most pi^2/4 + 1). Canonicalize (`canonical`) before inverting a
// Jacobian of an arbitrary vector.
#ifndef XFORM_SO3_HPP
#define XFORM_SO3_HPP

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "detail/atan2.hpp"
#include "detail/sin_cos.hpp"
#include "angle.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "rotation.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {

// Horner evaluation of sum_{k < N} C::at(k) s^k, unrolled at compile time. C is a coefficient
// table (a struct with `size` and a constexpr `at(k)`, not an array: a namespace-scope array is a
// host variable, out of reach of CUDA device code); each coefficient is a constant expression.
template <class C, std::size_t K>
struct series_coefficient {
    static constexpr double value = C::at(K);
};
template <std::size_t N, class T, class C, std::size_t... I>
XFORM_HD XFORM_INLINE T horner_unrolled(C, T s, std::index_sequence<I...>) noexcept {
    T r = static_cast<T>(series_coefficient<C, N - 1>::value);
    ((r = r * s + static_cast<T>(series_coefficient<C, N - 2 - I>::value)), ...);
    return r;
}
template <std::size_t N, class T, class C>
XFORM_HD XFORM_INLINE T horner(C c, T s) noexcept {
    static_assert(N >= 1 && N <= C::size, "xform: series length");
    return horner_unrolled<N>(c, s, std::make_index_sequence<N - 1>{});
}

// Taylor coefficients, in s = t^2, of (t - sin t)/t^3 = sum (-1)^k s^k / (2k + 3)!.
struct series_t_minus_sin_over_t3 {
    static constexpr std::size_t size = 10;
    XFORM_HD static constexpr double at(std::size_t k) noexcept {
        constexpr double c[10] = {
            1.0 / 6.0, -1.0 / 120.0, 1.0 / 5040.0, -1.0 / 362880.0, 2.505210838544172e-08, -1.6059043836821613e-10,
            7.647163731819816e-13, -2.8114572543455206e-15, 8.22063524662433e-18, -1.9572941063391263e-20};
        return c[k];
    }
};
// Taylor coefficients, in s = t^2, of (1 - (t/2) cot(t/2)) / t^2 = sum |B_{2k+2}| / (2k + 2)! s^k.
struct series_one_minus_half_cot_over_t2 {
    static constexpr std::size_t size = 15;
    XFORM_HD static constexpr double at(std::size_t k) noexcept {
        constexpr double c[15] = {
            1.0 / 12.0, 1.0 / 720.0, 1.0 / 30240.0, 8.267195767195768e-07, 2.08767569878681e-08, 5.284190138687493e-10,
            1.3382536530684679e-11, 3.3896802963225827e-13, 8.586062056277845e-15, 2.174868698558062e-16,
            5.5090028283602295e-18, 1.3954464685812522e-19, 3.534707039629467e-21, 8.953517427037546e-23,
            2.267952452337683e-24};
        return c[k];
    }
};

// The number of series terms that reach eps / 20 of the value at each series' threshold.
template <class T>
XFORM_HD constexpr std::size_t series_terms(std::size_t float_terms, std::size_t double_terms) noexcept {
    return sizeof(T) == sizeof(float) ? float_terms : double_terms;
}

// (t - sin t) / t for t >= 0: the series for t < 1.5, the closed form above (where its relative
// error is below 3 eps). 0 at t == 0.
template <class T>
XFORM_HD inline T t_minus_sin_over_t(T t) noexcept {
    if (t < T(1.5)) {
        const T s = t * t;
        return s * horner<series_terms<T>(6, 10)>(series_t_minus_sin_over_t3{}, s);
    }
    return (t - std::sin(t)) / t;
}

// The unit axis, angle and half-angle sine and cosine of a rotation vector.
template <class T>
struct axis_angle_sc {
    vec3<T> n;  // unit axis; (0, 0, 0) when theta == 0
    T theta;    // |phi| >= 0 (scaled norm: no under- or overflow)
    T sh, ch;   // sin(theta / 2), cos(theta / 2)
};
template <class T>
XFORM_HD inline axis_angle_sc<T> split_rotation_vector(const vec3<T>& phi) noexcept {
    const T theta = length(phi);
    if (!(theta > T(0))) return {vec3<T>(), theta, theta * T(0), theta * T(0) + T(1)};  // 0, or NaN
    const T h = theta * T(0.5);
    const sin_cos_pair<T> sc = sin_cos(h);
    return {phi / theta, theta, sc.s, sc.c};
}

// exp(phi) from its split, bitwise as `quat_from_rotation_vector` (detail::exp_coefficients).
// float (host code) inside the polynomial's domain: that function's polynomial path, which does
// not use the split's sine; beyond it the split's sine and cosine, as that function's path there.
template <class T>
XFORM_HD inline quat<T> quat_from_split(const vec3<T>& phi, const axis_angle_sc<T>& e) noexcept {
    if constexpr (exp_by_polynomial<T>) {
        const exp_coefficients_d c = exp_coefficients_of_square(phi);
        if (c.u <= half_angle_of_square_limit) return exp_quat_of(c);
    }
    if (e.theta > huge_rotation_angle<T>()) return quat<T>(e.n * e.sh, e.ch);  // as quat_from_huge_rotation_vector
    const T k = e.theta * T(0.5) == T(0) ? T(0.5) : e.sh / e.theta;
    return quat<T>(phi * k, e.ch);
}

// The log of q (bitwise as `rotation_vector`) with its unit axis and angle; sh and ch hold
// |v| and w of the canonical q, proportional to sin(theta/2) and cos(theta/2) (for the ratio).
template <class T>
struct log_split {
    vec3<T> phi;
    axis_angle_sc<T> e;
};
template <class T>
XFORM_HD inline log_split<T> split_log(const quat<T>& q0) noexcept {
    const quat<T> q = canonical(q0);
    const vec_norm_w<T> p = vec_norm_w_of(q.vec(), q.w);  // as rotation_vector, from here on
    if (p.n == T(0)) {
        if (q.w != q.w) return {vec3<T>(q.w), {vec3<T>(q.w), q.w, q.w, q.w}};  // NaN w
        return {vec3<T>(), {vec3<T>(), T(0), T(0), T(1)}};
    }
    const T theta = T(2) * detail::atan2_by_atan(p.n, p.w);
    return {scaled_to_length(p.v, p.n, theta), {p.v / p.n, theta, p.n, p.w}};
}

// Left Jacobian coefficients in the unit-axis form J_l = I + a hat(n) + b hat(n)^2:
// a = (1 - cos t)/t = 2 sin^2(t/2)/t, b = (t - sin t)/t.
template <class T>
struct jacobian_coefficients {
    T a, b;
};
template <class T>
XFORM_HD inline jacobian_coefficients<T> so3_jacobian_coefficients(const axis_angle_sc<T>& e) noexcept {
    if (e.theta == T(0)) return {T(0), T(0)};
    return {T(2) * e.sh * (e.sh / e.theta), t_minus_sin_over_t(e.theta)};  // sh * sh would underflow for tiny t
}

// The inverse Jacobian coefficient c = 1 - (t/2) cot(t/2) in J_l^-1 = I - (t/2) hat(n) + c hat(n)^2:
// the series for t < 1.7, the closed form with the half-angle sine and cosine above. Poles at
// t = 2 pi k, k >= 1.
// Only the ratio e.ch / e.sh is used (as `split_log` provides).
template <class T>
XFORM_HD inline T so3_inverse_jacobian_coefficient(const axis_angle_sc<T>& e) noexcept {
    const T t = e.theta;
    if (t < T(1.7)) {
        const T s = t * t;
        return s * horner<series_terms<T>(8, 15)>(series_one_minus_half_cot_over_t2{}, s);
    }
    return T(1) - T(0.5) * t * e.ch / e.sh;
}

// I + a hat(n) + b hat(n)^2 with hat(n)^2 = n n^T - I: (1 - b) I + a hat(n) + b n n^T.
template <class T>
XFORM_HD inline mat3<T> identity_plus_axis_terms(const vec3<T>& n, T a, T b) noexcept {
    const T d = T(1) - b;
    const vec3<T> bn = n * b, an = n * a;
    return {{d + bn.x * n.x, bn.y * n.x + an.z, bn.z * n.x - an.y},
            {bn.x * n.y - an.z, d + bn.y * n.y, bn.z * n.y + an.x},
            {bn.x * n.z + an.y, bn.y * n.z - an.x, d + bn.z * n.z}};
}

// (t - sin t) / t^3 from u = t^2 alone, in double, for u in [0, half_angle_of_square_limit] = [0, 40]:
// 1/6 + u R(u), R of degree 10, a Chebyshev fit on [0, 40] as detail::half_angle_of_square's
// (mpmath chebyfit of (f(u) - 1/6) / u; coefficients rounded to double): absolute error 5.7e-16
// with the evaluation, against a value in [0.025, 1/6].
XFORM_HD XFORM_INLINE double t_minus_sin_over_t3_of_square(double u) noexcept {
    constexpr double r0 = -0x1.1111111111109p-7, r1 = 0x1.a01a01a0193e4p-13, r2 = -0x1.71de3a553b8bfp-19;
    constexpr double r3 = 0x1.ae645675c62d2p-26, r4 = -0x1.6124604527270p-33, r5 = 0x1.ae7f21b145395p-41;
    constexpr double r6 = -0x1.952a5c0b19e6ep-49, r7 = 0x1.2f3049071030ap-57, r8 = -0x1.702c7d492a7dep-66;
    constexpr double r9 = 0x1.66f297f94a1e8p-75, r10 = -0x1.d24d49886d718p-85;
    const double u2 = u * u, u4 = u2 * u2, u8 = u4 * u4;
    const double r = ((r0 + r1 * u) + u2 * (r2 + r3 * u)) + u4 * ((r4 + r5 * u) + u2 * (r6 + r7 * u)) +
                     u8 * ((r8 + r9 * u) + u2 * r10);
    return 1.0 / 6.0 + u * r;
}

// The SO(3) Jacobians of float phi inside the exponential's polynomial domain (rotation.hpp:
// exp_coefficients_of_square), in the vector form I + s A hat(phi) + B hat(phi)^2 with
// A = (1 - cos t)/t^2 = 2 k^2, B = (t - sin t)/t^3, s = +1 (left) or -1 (right): in double, each
// entry rounded once (within half an ulp plus about 1e-14 of the exact Jacobian of the float phi).
XFORM_HD XFORM_INLINE mat3<float> so3_jacobian_of_square(const exp_coefficients_d& e, double s) noexcept {
    return identity_plus_vector_terms(e, s * (2.0 * e.h.k * e.h.k), t_minus_sin_over_t3_of_square(e.u));
}

// The Jacobians by the unit axis and angle (split_rotation_vector): every T and phi; for float
// out of line, the angles beyond the polynomial's domain and NaN.
template <class T>
XFORM_HD inline mat3<T> so3_jacobian_by_angle(const vec3<T>& phi, bool left) noexcept {
    const axis_angle_sc<T> e = split_rotation_vector(phi);
    const jacobian_coefficients<T> k = so3_jacobian_coefficients(e);
    return identity_plus_axis_terms(e.n, left ? k.a : -k.a, k.b);
}
template <class T>
XFORM_HD XFORM_COLD mat3<T> so3_jacobian_of_large(const vec3<T>& phi, bool left) noexcept {
    return so3_jacobian_by_angle(phi, left);
}
template <class T>
XFORM_HD inline mat3<T> so3_jacobian(const vec3<T>& phi, bool left) noexcept {
    if constexpr (exp_by_polynomial<T>) {
        const exp_coefficients_d e = exp_coefficients_of_square(phi);
        if (e.u <= half_angle_of_square_limit) return so3_jacobian_of_square(e, left ? 1.0 : -1.0);
        return so3_jacobian_of_large(phi, left);
    } else {
        return so3_jacobian_by_angle(phi, left);
    }
}

} // namespace detail

namespace so3 {

/// The exponential map: the unit quaternion of the rotation vector phi (`quat_from_rotation_vector`,
/// rotation.hpp): float up to |phi| = 6.32, each component within half an ulp plus 2e-15 |phi_i|
/// of the exact exponential; otherwise within 1.1 eps of the reference for angles
/// up to pi, tiny and denormal ones included, and beyond pi the rounding of |phi| adds about
/// |phi|/4 eps (5 eps at 20 rad).
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> exp(const vec3<T>& phi) noexcept {
    return quat_from_rotation_vector(phi);
}

/// The log map: the rotation vector of q, angle in [0, pi] (`rotation_vector`, rotation.hpp):
/// exact at 0 and pi, right for non-unit q; q and -q give the same vector.
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> log(const quat<T>& q) noexcept {
    return rotation_vector(q);
}

/// The log map of a rotation matrix, through the Shepperd quaternion; angle in [0, pi].
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> log(const mat3<T>& r) noexcept {
    return rotation_vector(r);
}

/// The adjoint of x: the matrix Ad_x with x * exp(tau) = exp(Ad_x tau) * x, which for SO(3) is
/// the rotation matrix of x (`to_mat3`).
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> adjoint(const quat<T>& x) noexcept {
    return to_mat3(x);
}

/// The left Jacobian of the exponential map, J_l(phi) = I + (1 - cos t)/t^2 hat(phi)
/// + (t - sin t)/t^3 hat(phi)^2 (t = |phi|): exp(phi + d) ~= exp(J_l(phi) d) exp(phi) to first order.
/// Also the V matrix of SE(3): exp((rho, phi)) has translation J_l(phi) rho. Exactly I at
/// phi == 0; smooth and finite for every finite phi; NaN gives NaN. float with |phi| <= 6.32
/// (host code): both coefficients as polynomials in |phi|^2, the matrix in double, each entry
/// rounded once (half an ulp of the exact Jacobian plus about 5e-15 times its terms); otherwise by
/// the unit axis and angle.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> left_jacobian(const vec3<T>& phi) noexcept {
    return detail::so3_jacobian(phi, true);
}

/// The right Jacobian of the exponential map, J_r(phi) = J_l(-phi) = J_l(phi)^T:
/// exp(phi + d) ~= exp(phi) exp(J_r(phi) d) to first order. Edges as `left_jacobian`.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> right_jacobian(const vec3<T>& phi) noexcept {
    return detail::so3_jacobian(phi, false);
}

/// The inverse of the left Jacobian, J_l^-1(phi) = I - hat(phi)/2 + (1 - (t/2) cot(t/2))/t^2
/// hat(phi)^2: the derivative of the log map, log(exp(d) exp(phi)) ~= phi + J_l^-1(phi) d.
/// Exactly I at phi == 0. Singular on the shells |phi| = 2 pi k, k >= 1 (entries grow like
/// 1 / |2 pi k - |phi||); well conditioned for |phi| <= pi, the range of `log`.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> left_jacobian_inverse(const vec3<T>& phi) noexcept {
    const detail::axis_angle_sc<T> e = detail::split_rotation_vector(phi);
    return detail::identity_plus_axis_terms(e.n, T(-0.5) * e.theta, detail::so3_inverse_jacobian_coefficient(e));
}

/// The inverse of the right Jacobian, J_r^-1(phi) = J_l^-1(-phi) = J_l^-1(phi)^T:
/// log(exp(phi) exp(d)) ~= phi + J_r^-1(phi) d. Edges as `left_jacobian_inverse`.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> right_jacobian_inverse(const vec3<T>& phi) noexcept {
    const detail::axis_angle_sc<T> e = detail::split_rotation_vector(phi);
    return detail::identity_plus_axis_terms(e.n, T(0.5) * e.theta, detail::so3_inverse_jacobian_coefficient(e));
}

/// A rotation and the right Jacobian of the exponential map at the same tangent vector, sharing
/// one sine and cosine.
template <class T>
struct exp_and_jacobian {
    quat<T> rotation;       ///< exp(phi)
    mat3<T> right_jacobian; ///< J_r(phi)
};

} // namespace so3
namespace detail {
template <class T>
XFORM_HD inline so3::exp_and_jacobian<T> so3_exp_with_jacobian_by_angle(const vec3<T>& phi) noexcept {
    const axis_angle_sc<T> e = split_rotation_vector(phi);
    const jacobian_coefficients<T> k = so3_jacobian_coefficients(e);
    return {quat_from_split(phi, e), identity_plus_axis_terms(e.n, -k.a, k.b)};
}
template <class T>
XFORM_HD XFORM_COLD so3::exp_and_jacobian<T> so3_exp_with_jacobian_of_large(const vec3<T>& phi) noexcept {
    return so3_exp_with_jacobian_by_angle(phi);
}
} // namespace detail
namespace so3 {

/// `exp(phi)` and `right_jacobian(phi)` together (one evaluation of the half-angle coefficients:
/// for float up to |phi| = 6.32 the polynomials in |phi|^2, otherwise one sin and cos of the
/// half angle):
/// bitwise the same rotation as `exp` and the same matrix as `right_jacobian` (unless a compiler
/// contracts the two call sites into multiply-adds differently: then within 2 eps).
template <class T>
[[nodiscard]] XFORM_HD inline exp_and_jacobian<T> exp_with_jacobian(const vec3<T>& phi) noexcept {
    if constexpr (detail::exp_by_polynomial<T>) {
        const detail::exp_coefficients_d e = detail::exp_coefficients_of_square(phi);
        if (e.u <= detail::half_angle_of_square_limit) return {detail::exp_quat_of(e), detail::so3_jacobian_of_square(e, -1.0)};
        return detail::so3_exp_with_jacobian_of_large(phi);
    } else {
        return detail::so3_exp_with_jacobian_by_angle(phi);
    }
}

/// A tangent vector and the inverse right Jacobian at it.
template <class T>
struct log_and_jacobian {
    vec3<T> tangent;                ///< log(x), angle in [0, pi]
    mat3<T> right_jacobian_inverse; ///< J_r^-1(log(x))
};

/// `log(x)` and `right_jacobian_inverse(log(x))` together: the tangent vector and the
/// derivative of the log map in the local frame, log(x exp(d)) ~= log(x) + J_r^-1 d. The tangent
/// is bitwise `log(x)`; the matrix takes its axis and angle from the quaternion (no second sine
/// and cosine), so it agrees with `right_jacobian_inverse(log(x))` to rounding (within 3 eps of
/// the matrix's scale; each is within 2.6 eps of the exact one).
template <class T>
[[nodiscard]] XFORM_HD inline log_and_jacobian<T> log_with_jacobian(const quat<T>& x) noexcept {
    const detail::log_split<T> l = detail::split_log(x);
    return {l.phi, detail::identity_plus_axis_terms(l.e.n, T(0.5) * l.e.theta, detail::so3_inverse_jacobian_coefficient(l.e))};
}

/// Right plus: x * exp(tau), the rotation tau (in x's local frame) applied after x's own,
/// renormalized (so a long chain of updates does not drift from unit length).
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> plus_right(const quat<T>& x, const vec3<T>& tau) noexcept {
    return normalize(x * so3::exp(tau));
}

/// Left plus: exp(tau) * x, the rotation tau (in the fixed frame) applied to x, renormalized.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> plus_left(const quat<T>& x, const vec3<T>& tau) noexcept {
    return normalize(so3::exp(tau) * x);
}

/// Right minus: log(x^-1 * y), the local-frame rotation vector taking x to y along the
/// shortest path (angle in [0, pi]); plus_right(x, minus_right(y, x)) is y up to sign.
/// Unit x and y (the conjugate stands for the inverse).
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> minus_right(const quat<T>& y, const quat<T>& x) noexcept {
    return so3::log(conjugate(x) * y);
}

/// Left minus: log(y * x^-1), the fixed-frame rotation vector taking x to y along the shortest
/// path; plus_left(x, minus_left(y, x)) is y up to sign. Unit x and y.
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> minus_left(const quat<T>& y, const quat<T>& x) noexcept {
    return so3::log(y * conjugate(x));
}

/// The default plus is the right plus, x * exp(tau) (as manif and Sola et al.).
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> plus(const quat<T>& x, const vec3<T>& tau) noexcept {
    return plus_right(x, tau);
}

/// The default minus is the right minus, log(x^-1 * y).
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> minus(const quat<T>& y, const quat<T>& x) noexcept {
    return minus_right(y, x);
}

/// The relative rotation a^-1 * b (b seen from a): a * between(a, b) == b. Unit a (the conjugate
/// stands for the inverse); not renormalized.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> between(const quat<T>& a, const quat<T>& b) noexcept {
    return conjugate(a) * b;
}

// ---- continuity of rotation vectors ----------------------------------------------------------

/// The equivalent rotation vector in the pi-ball: the same rotation, angle in [0, pi], through
/// the quaternion (`log(exp(r))`), so that the angle is reduced modulo 2 pi with the exact pi of
/// the library's sine and cosine rather than a rounded 2 pi (20 pi + 1e-9 comes back as 1e-9 to
/// full relative accuracy). At an angle of exactly pi the sign of `canonical(quat)` is taken. NaN
/// gives NaN; infinite r gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> canonical(const vec3<T>& r) noexcept {
    return so3::log(so3::exp(r));
}

/// Grassia's reparameterization (Grassia 1998, "Practical parameterization of rotations using
/// the exponential map"): beyond the pi-ball, r <- (1 - 2 pi / |r|) r, the equivalent vector of
/// length | |r| - 2 pi | (pointing the other way when pi < |r| < 2 pi). Inside the pi-ball
/// (|r| <= pi) r is returned unchanged. One square root and one division: the cheap way to keep
/// an integrated rotation vector away from the singular shell at 2 pi. For |r| >= 3 pi it does not
/// reach the pi-ball (use `canonical`). NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> reparameterize(const vec3<T>& r) noexcept {
    const T theta = length(r);
    if (!(theta > pi_v<T>)) return r;
    return r * (T(1) - two_pi_v<T> / theta);
}

/// The rotation vector equivalent to r (the same rotation) that is nearest to `reference`:
/// among r_hat (|r| + 2 pi k), k any integer (negative k point the other way), the one closest to
/// reference, so that a sequence of rotation vectors (from `log`, or an integrator) is made
/// continuous across the pi and 2 pi shells. The zero rotation takes reference's direction
/// (2 pi k reference_hat). NaN in either argument gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> nearest(const vec3<T>& r, const vec3<T>& reference) noexcept {
    T theta = length(r);
    vec3<T> n;
    if (theta > T(0)) {
        n = r / theta;
    } else {
        const T rl = length(reference);
        if (!(rl > T(0))) return r + reference * T(0);  // both zero (or NaN): r, NaN propagated
        n = reference / rl;
    }
    // |n s - p|^2 is smallest for s nearest n . p among theta + 2 pi k
    const T k = std::round((dot(n, reference) - theta) / two_pi_v<T>);
    return n * (theta + k * two_pi_v<T>);
}

/// Makes a sequence of rotation vectors continuous in place: each r[i] (i >= 1) is replaced by
/// its equivalent nearest to r[i - 1] (`nearest`); r[0] is kept. count 0 or 1 does nothing.
template <class T>
XFORM_HD inline void unwrap(vec3<T>* r, std::size_t count) noexcept {
    for (std::size_t i = 1; i < count; ++i) r[i] = nearest(r[i], r[i - 1]);
}

/// Interpolation in the exponential map (slide 24): exp((1 - t) r0 + t r1') with r1' the
/// equivalent of r1 nearest to r0, so that with r0 in the pi-ball (a log) |r1'| <= 2 pi and the
/// blend stays inside the 2 pi ball, away from the singular shell. For rotation vectors
/// about one axis it is slerp; for others it is not a geodesic and its angular speed is not
/// constant (slerp is), but it is smooth, cheap to differentiate, and extends to blending many
/// rotations by weights. Exactly exp(r0) at t = 0 and exp(r1') (the rotation of r1) at t = 1.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> exp_lerp(const vec3<T>& r0, const vec3<T>& r1, type_identity_t<T> t) noexcept {
    return so3::exp(r0 * (T(1) - t) + nearest(r1, r0) * t);
}

} // namespace so3

XFORM_NAMESPACE_END

#endif // XFORM_SO3_HPP
