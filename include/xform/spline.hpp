// xform: rotation splines. Shoemake's squad (spherical cubic interpolation of unit quaternions
// through intermediate control points) and a C2-continuous rotation spline through timed
// keyframes with its angular velocity and acceleration (the algorithm of SciPy's RotationSpline,
// with natural ends).
//
// squad (Shoemake 1987, "Quaternion calculus and fast animation", SIGGRAPH course notes):
//   squad(q0, s0, s1, q1, t) = slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2 t (1 - t)),
//   s_i = squad_intermediate(q_{i-1}, q_i, q_{i+1}) = q_i exp(-(log(q_i^-1 q_{i+1}) + log(q_i^-1 q_{i-1})) / 4)
// with the quaternion log of unit quaternions (half rotation vectors). Through keys q_i at
// uniformly spaced parameters it is C1; it needs no solve, but its angular velocity is not
// continuous in time when the keys are not equally spaced in time, and its angular acceleration
// jumps at every key.
//
// The rotation spline: within segment i (keys q_i, q_{i+1} at times t_i < t_{i+1}, h_i their
// difference) the rotation is q(t) = q_i exp(r_i(t - t_i)), with r_i a cubic polynomial vector,
// r_i(0) = 0 and r_i(h_i) = theta_i = log(q_i^-1 q_{i+1}) (the short way, angle <= pi), so the
// curve passes through every key. The angular velocity is omega = J_r(r) r' and the angular
// acceleration alpha = J_r(r) r'' + (d/dt J_r(r)) r' (J_r the right Jacobian of so3::exp). The
// angular velocities omega_i at the keys are the unknowns: with them every r_i is the cubic
// Hermite polynomial of r(0) = 0, r'(0) = omega_i, r(h) = theta_i, r'(h) = J_r^-1(theta_i) omega_{i+1},
// so omega is continuous by construction; continuity of alpha at the interior keys and alpha = 0
// at the two ends (natural ends) give a block-tridiagonal system, linear in omega except for the
// quadratic term (d/dt J_r) r' (SciPy iterates on it as a fixed point; here Newton's method with
// continuation in that term, which converges where the fixed point does not).
//
// Accuracy (worst cases measured against long double evaluations of the same rounded inputs, in
// eps of T, float and double alike; tests/test_spline.cpp): squad 2.4, squad_intermediate 1.4. The
// spline against a long double solve of its conditions: rates 8 eps of W = the largest key rate +
// 1 rad over the shortest duration (the relative rotation of two rounded keys is only known to
// about 1 eps rad), accelerations 4.3 eps of W^2 + max (|theta_k| + 1 rad) / h_k^2, rotations 2.5 eps
// of 1 rad + the largest sum |c1| h + |c2| h^2 + |c3| h^3 of a segment's terms (about its angle);
// at the interior keys the two sides agree to 6.5 (rotation), 8 (rate) and 4 (acceleration) eps of
// the same scales.
//
// Frames: the angular velocity and acceleration are in the body (local) frame of q(t):
// dq/dt = q * (omega / 2, 0), i.e. R^T dR/dt = hat(omega), as SciPy's RotationSpline (whose rate is
// J_r(r) r', the body rate, too). In the world (fixed) frame they are rotate(q, omega) and
// rotate(q, alpha) (alpha_world = R alpha_body, since omega x omega = 0).
#ifndef XFORM_SPLINE_HPP
#define XFORM_SPLINE_HPP

#include <cmath>
#include <cstddef>
#include <limits>

#include "interpolate.hpp"
#include "inverse.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "so3.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {
// so3::minus(y, x), the short-way rotation vector from x to y, and exactly zero when y is x or -x
// (a held key), where conj(x) * y would leave rounding residues under fused multiply-adds.
template <class T>
XFORM_HD inline vec3<T> spline_minus(const quat<T>& y, const quat<T>& x) noexcept {
    if (y == x || y == -x) return vec3<T>();
    return so3::minus(y, x);
}
} // namespace detail

// ---- squad -------------------------------------------------------------------------------------

/// Shoemake's intermediate control point for the key q between q_prev and q_next:
/// q exp(-(log(q^-1 q_next) + log(q^-1 q_prev)) / 4) with the quaternion log of unit quaternions
/// (half rotation vectors), computed as q * so3::exp(-(so3::minus(q_next, q) + so3::minus(q_prev, q)) / 4)
/// (full rotation vectors, hence 1/4 on so3::exp's scale). Each relative rotation is taken the short
/// way (angle <= pi), so the signs of q_prev and q_next do not matter (the same bits, unless the
/// compiler contracts multiply-adds differently at two call sites), and a neighbour equal to +-q (a
/// held key) contributes exactly nothing; the result has q's sign and lies within a rotation of pi/2
/// of q (dot(q, s) >= 1/sqrt(2)). Within 2 eps of a long double evaluation.
/// Evenly spaced keys on one great circle (q_prev = q exp(-v), q_next = q exp(v)) give q. At the
/// ends of a sequence there is no neighbour: s = q (what a phantom key continuing the end segment's
/// rotation gives) starts the curve at the end segment's own rate; squad_intermediate(q, q, q_next)
/// (the key repeated) starts it at half that rate. Precondition: unit quaternions (the conjugate
/// stands for the inverse); NaN in gives NaN out.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> squad_intermediate(const quat<T>& q_prev, const quat<T>& q, const quat<T>& q_next) noexcept {
    const vec3<T> next = detail::spline_minus(q_next, q);
    const vec3<T> prev = detail::spline_minus(q_prev, q);
    return q * so3::exp((next + prev) * T(-0.25));
}

/// Shoemake's spherical quadrangle interpolation of the segment from q0 (t = 0) to q1 (t = 1) with
/// the intermediate points s0 of q0 and s1 of q1 (`squad_intermediate`):
/// slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2 t (1 - t)). The signs are aligned first for the short
/// path, so any sign of each of the four inputs gives the same rotation: q1 is negated when
/// q0 . q1 < 0, s0 is taken with q0's sign and s1 with the (aligned) q1's; the three slerps then
/// run along the arcs as aligned, without a further flip (`slerp_long`, its sines from std::sin:
/// a chain two slerps deep is latency-bound), so the curve is
/// continuous in t even where the two inner points are more than pi/2 apart on the sphere.
/// Returns q0 exactly at t = 0 and the aligned q1 exactly at t = 1. With s_i =
/// squad_intermediate(q_{i-1}, q_i, q_{i+1}) consecutive segments join with a continuous first
/// derivative (C1) in t: the body-frame rate at key i is, per unit of t, the mean
/// (log(q_{i-1}^-1 q_i) + log(q_i^-1 q_{i+1})) / 2 of the two adjacent rotation vectors (so3::minus),
/// from either side; the second derivative jumps. If the keys are not equally spaced in time, the
/// direction of the angular velocity is continuous but its magnitude jumps by the ratio of the
/// durations (use the rotation spline below for C2 in time). t outside [0, 1] extrapolates the same
/// formula (it soon leaves the keys' neighbourhood). Within 6 eps of a long double evaluation
/// (the inner slerps' 3 eps passed through the outer one, plus its own 3; up to 3.5 measured),
/// |1 - |q|| within 3 eps. Precondition: unit inputs (not checked); NaN in gives NaN out.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> squad(const quat<T>& q0, const quat<T>& s0, const quat<T>& s1, const quat<T>& q1,
                                            type_identity_t<T> t) noexcept {
    const quat<T> p1 = dot(q0, q1) < T(0) ? -q1 : q1;
    const quat<T> a0 = dot(q0, s0) < T(0) ? -s0 : s0;
    const quat<T> a1 = dot(p1, s1) < T(0) ? -s1 : s1;
    // slerp_long's arithmetic with std::sin: a chain two slerps deep is latency-bound (see slerp_sines)
    constexpr detail::slerp_sines libm = detail::slerp_sines::libm;
    return detail::slerp_long_with<libm>(detail::slerp_long_with<libm>(q0, p1, t), detail::slerp_long_with<libm>(a0, a1, t),
                                          T(2) * t * (T(1) - t));
}

// ---- the C2 rotation spline ----------------------------------------------------------------------

/// One segment of a rotation spline, from time t0 to t1: q(t) = q0 * so3::exp(r(t - t0)) with
/// r(tau) = c1 tau + c2 tau^2 + c3 tau^3 (the rotation vector from q0, in q0's frame). q0 is the unit
/// key at t0, its sign aligned with the previous segment's (so the quaternion curve is continuous,
/// not only the rotation); c1 is the body-frame angular velocity at t0.
template <class T>
struct rotation_spline_segment {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    T t0, t1;          ///< the key times (t0 < t1)
    quat<T> q0;        ///< the unit key at t0
    vec3<T> c1, c2, c3; ///< r(tau) = tau (c1 + tau (c2 + tau c3)), tau = t - t0
};

/// A point of a rotation spline: the rotation and its first two derivatives, both in the body
/// frame of `rotation` (dq/dt = q * (omega / 2, 0)). World frame: rotate(rotation, angular_velocity)
/// and rotate(rotation, angular_acceleration).
template <class T>
struct rotation_spline_sample {
    quat<T> rotation;
    vec3<T> angular_velocity;      ///< rad per unit of time, body frame
    vec3<T> angular_acceleration;  ///< rad per unit of time squared, body frame
};

/// The result of `build_rotation_spline`.
enum class spline_status {
    ok,                    ///< built: C2 to rounding
    too_few_keys,          ///< fewer than 2 keys; nothing written
    not_finite,            ///< a time or key component is NaN or infinite, a time difference overflows, or a
                           ///< coefficient overflows (durations so short that the rates exceed T's range); nothing written
    times_not_increasing,  ///< times[i + 1] <= times[i] for some i; nothing written
    zero_key,              ///< a key is the zero quaternion (no rotation); nothing written
    not_converged,         ///< Newton's method with continuation did not settle in `rotation_spline_max_iterations`
                           ///< steps (seen only for extreme data: a rotation of 1.5 rad in 0.05 s between segments of
                           ///< 11 s and more): the segments of the linear system (the quadratic term dropped) are
                           ///< written; they interpolate the keys with continuous angular velocity (C1), but the
                           ///< angular acceleration jumps at the interior keys
};

/// Scratch storage of `build_rotation_spline`, one per key; its contents are internal.
template <class T>
struct rotation_spline_scratch {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    quat<T> key;    // unit key, sign aligned
    vec3<T> theta;  // rotation vector of the segment from this key
    vec3<T> axis;   // its unit axis
    T g1, g2, g3;   // its quadratic-term coefficients
    T weight;       // weight of the quadratic term in this key's row
    mat3<T> jinv;   // J_r^-1(theta)
    mat3<T> left;   // the row's block on the previous key's rate
    mat3<T> right;  // the row's block on the next key's rate
    mat3<T> minv;   // inverse of the pivot block
    mat3<T> lower;  // minv * left
    mat3<T> upper;  // minv * right
    vec3<T> base;   // right-hand side without the quadratic term
    vec3<T> d;      // residual, then the forward-substituted Newton step
    vec3<T> omega;  // angular velocity at this key (body frame)
    vec3<T> step;   // Newton step
    vec3<T> linear; // the rates of the linear solve (the fallback)
    vec3<T> saved;  // the rates at the last converged continuation stage
};

/// The most Newton steps `build_rotation_spline` takes, continuation stages included.
inline constexpr int rotation_spline_max_iterations = 256;

namespace detail {

// Taylor coefficients, in s = t^2, of (2 (1 - cos t) - t sin t) / t^4 = sum (-1)^k (2k + 2) / (2k + 4)! s^k.
struct series_spline_g1 {
    static constexpr std::size_t size = 16;
    XFORM_HD static constexpr double at(std::size_t k) noexcept {
        constexpr double c[16] = {
            0.08333333333333333, -0.005555555555555556, 0.00014880952380952382, -2.204585537918871e-06,
            2.08767569878681e-08, -1.376489471727567e-10, 6.691268265342339e-13, -2.499073114973796e-15,
            7.398571721961897e-18, -1.7793582784901146e-20, 3.54582265641146e-23, -5.951031031739514e-26,
            8.527712016381578e-29, -1.0555965360684537e-31, 1.140117226456423e-34, -1.0838904113667718e-37};
        return c[k];
    }
};
// Taylor coefficients, in s = t^2, of (3 sin t - t cos t - 2 t) / t^5 = sum (-1)^(k+1) (2k + 2) / (2k + 5)! s^k.
struct series_spline_g2 {
    static constexpr std::size_t size = 16;
    XFORM_HD static constexpr double at(std::size_t k) noexcept {
        constexpr double c[16] = {
            -0.016666666666666666, 0.0007936507936507937, -1.6534391534391536e-05, 2.0041686708353376e-07,
            -1.6059043836821615e-09, 9.17659647818378e-12, -3.936040156083729e-14, 1.3153016394598927e-16,
            -3.523129391410427e-19, 7.736340341261368e-22, -1.4183290625645841e-24, 2.204085567310931e-27,
            -2.9405903504764064e-30, 3.4051501163498504e-33, -3.4549006862315854e-36, 3.096829746762205e-39};
        return c[k];
    }
};

// The coefficients of the quadratic term of the angular acceleration of q exp(r(t)),
// (d/dt J_r(r)) r' with r = t n (unit n): (n . v) (g1 (n x v) + g2 n x (n x v)) + g3 v x (n x v) for
// v = r', g1 = (2 (1 - cos t) - t sin t) / t^2, g2 = (3 sin t - t cos t - 2 t) / t^2,
// g3 = (t - sin t) / t^2 (SciPy's k1, k2, k3 times t^2, t^3, t). Series below the point where the
// closed forms stop cancelling (2 eps of each term's scale measured, for every t); 0 at t == 0.
template <class T>
struct spline_quadratic_coefficients {
    T g1, g2, g3;
};
template <class T>
XFORM_HD inline spline_quadratic_coefficients<T> spline_quadratic(const axis_angle_sc<T>& e) noexcept {
    const T t = e.theta;
    if (!(t > T(0))) return {t * T(0), t * T(0), t * T(0)};  // 0, NaN propagated
    const T s = t * t;
    spline_quadratic_coefficients<T> g{};
    const T sin_t = T(2) * e.sh * e.ch;
    const T cos_t = (e.ch - e.sh) * (e.ch + e.sh);
    if (t < T(2.5)) {
        g.g1 = s * horner<series_terms<T>(8, 13)>(series_spline_g1{}, s);
    } else {
        g.g1 = (T(4) * e.sh * e.sh - t * sin_t) / s;
    }
    if (t < T(3)) {
        g.g2 = t * s * horner<series_terms<T>(9, 15)>(series_spline_g2{}, s);
    } else {
        g.g2 = ((T(3) * sin_t - t * cos_t) - T(2) * t) / s;
    }
    if (t < T(1.5)) {
        g.g3 = t * horner<series_terms<T>(6, 10)>(series_t_minus_sin_over_t3{}, s);
    } else {
        g.g3 = (t - sin_t) / s;
    }
    return g;
}

// (d/dt J_r(r)) v for r = theta n (unit n) and v = r'.
template <class T>
XFORM_HD inline vec3<T> spline_quadratic_term(const vec3<T>& n, const spline_quadratic_coefficients<T>& g, const vec3<T>& v) noexcept {
    const vec3<T> c = cross(n, v);
    return (c * g.g1 + cross(n, c) * g.g2) * dot(n, v) + cross(v, c) * g.g3;
}

// The derivative of spline_quadratic_term with respect to v: with C = hat(n), c = n x v,
// (g1 c + g2 n x c) n^T + (n . v) (g1 C + g2 C^2) + g3 (hat(v) C - hat(c)).
template <class T>
XFORM_HD inline mat3<T> spline_quadratic_jacobian(const vec3<T>& n, const spline_quadratic_coefficients<T>& g, const vec3<T>& v) noexcept {
    const vec3<T> c = cross(n, v);
    const vec3<T> u = c * g.g1 + cross(n, c) * g.g2;
    const T nv = dot(n, v);
    const mat3<T> hn = hat(n), hv = hat(v);
    const mat3<T> outer(u * n.x, u * n.y, u * n.z);
    return outer + (hn * g.g1 + hn * hn * g.g2) * nv + (hv * hn - hat(c)) * g.g3;
}

// J_r(theta n) v = v - a (n x v) + b n x (n x v) with so3_jacobian_coefficients' a and b.
template <class T>
XFORM_HD inline vec3<T> spline_right_jacobian_times(const vec3<T>& n, const jacobian_coefficients<T>& k, const vec3<T>& v) noexcept {
    const vec3<T> c = cross(n, v);
    return v - c * k.a + cross(n, c) * k.b;
}

// The residual of row k of the system of `build_rotation_spline` at the current rates, with the
// quadratic term scaled by lambda, and the diagonal block of its Jacobian.
template <class T>
XFORM_HD inline vec3<T> spline_residual(const rotation_spline_scratch<T>* s, std::size_t n, std::size_t k, T lambda, mat3<T>& jac) noexcept {
    const rotation_spline_scratch<T>& r = s[k];
    vec3<T> f = r.omega - r.base;
    if (k > 0) {
        const rotation_spline_scratch<T>& p = s[k - 1];
        const spline_quadratic_coefficients<T> g{p.g1, p.g2, p.g3};
        const vec3<T> b = p.jinv * r.omega;  // r'(h) of segment k - 1
        const T wq = r.weight * lambda;
        f = f + r.left * p.omega + spline_quadratic_term(p.axis, g, b) * wq;
        jac = mat3<T>() + spline_quadratic_jacobian(p.axis, g, b) * p.jinv * wq;
    } else {
        jac = mat3<T>();
    }
    if (k + 1 < n) f = f + r.right * s[k + 1].omega;
    return f;
}

// The Newton step -J^-1 F at the current rates into s[k].step (quadratic term scaled by lambda):
// the block-tridiagonal Jacobian's block LU (no pivoting), forward and back substitution.
template <class T>
XFORM_HD inline void spline_newton_step(rotation_spline_scratch<T>* s, std::size_t n, T lambda) noexcept {
    for (std::size_t k = 0; k < n; ++k) {
        rotation_spline_scratch<T>& r = s[k];
        mat3<T> m(uninit);
        const vec3<T> f = spline_residual(s, n, k, lambda, m);
        if (k > 0) m = m - r.left * s[k - 1].upper;
        r.minv = inverse(m);
        r.lower = r.minv * r.left;
        r.upper = r.minv * r.right;
        r.d = -(r.minv * f);
        if (k > 0) r.d = r.d - r.lower * s[k - 1].d;
    }
    for (std::size_t k = n; k-- > 0;) s[k].step = k + 1 == n ? s[k].d : s[k].d - s[k].upper * s[k + 1].step;
}

// Applies the Newton steps to the rates: returns max_k |step_k| and sets scale = max_k |omega_k|.
template <class T>
XFORM_HD inline T spline_apply_step(rotation_spline_scratch<T>* s, std::size_t n, T& scale) noexcept {
    T delta = T(0);
    scale = T(0);
    for (std::size_t k = 0; k < n; ++k) {
        s[k].omega = s[k].omega + s[k].step;
        delta = max_nan(delta, max_abs(s[k].step));
        scale = max_nan(scale, max_abs(s[k].omega));
    }
    return delta;
}

} // namespace detail

/// The number of `rotation_spline_scratch` elements `build_rotation_spline` needs for n keys: n.
[[nodiscard]] XFORM_HD constexpr std::size_t rotation_spline_scratch_size(std::size_t n) noexcept { return n; }

/// Builds the C2 rotation spline through the keys `keys[i]` at `times[i]` (i < n): writes the n - 1
/// segments to `out`, using `scratch` (n elements, `rotation_spline_scratch_size`) as working
/// memory; nothing is allocated. The algorithm of SciPy's RotationSpline with natural ends: segment
/// i is q_i exp(r_i), r_i cubic, through q_i and q_{i+1} the short way (angle <= pi), so the signs of
/// the keys do not matter (flipping keys[0] negates every stored q0, flipping any other key changes
/// nothing); a key repeated (held) gives an exactly zero rotation vector. The angular velocity is
/// continuous by construction, the angular acceleration continuous at the interior keys and zero at
/// the first and last key: a block-tridiagonal system in the body-frame rates at the keys, each row
/// divided by its diagonal so that the off-diagonal blocks sum below 0.79 in norm (block diagonally
/// dominant while the quadratic term is small), solved by block LU without pivoting. The system is
/// linear but for the quadratic term (d/dt J_r) r' of the acceleration. It is solved by Newton's
/// method with continuation in that term: the first step, from zero rates, solves the linear system
/// (exact for rotations about one fixed axis); then Newton on the full system, until a step changes
/// the rates by at most 16 eps of their largest (or stops shrinking within 1024 eps: the rounding
/// floor of an ill-conditioned system). Where Newton does not contract, the quadratic term is
/// brought in by stages (lambda N, lambda from 0 to 1). Measured, the linear step included: 3 to 7
/// steps for up to 1.5 rad per segment and durations within a factor e^2 of each other (up to 20
/// with pi per segment); 5 to 12 on average, 86 at most, with durations spread over e^-3 to e^3.
/// (SciPy iterates on the quadratic term as a fixed point, 10 times at most, to 1e-9: slow or
/// divergent for large angles and uneven durations.) Two keys give constant angular velocity (slerp
/// in time). Keys need not be unit (each is normalized); the unit of time only scales the rates.
/// SciPy's spline differs at the ends: it fixes the end rates to the end segments' mean rates
/// theta / h instead of zero accelerations.
/// Returns `ok`, or `not_converged` (segments written, C1: see spline_status); on `too_few_keys`
/// (n < 2), `not_finite`, `times_not_increasing` and `zero_key` (checked in this order) `out` is not
/// written. Preconditions: times and keys hold n elements, out n - 1 and scratch n.
template <class T>
[[nodiscard]] XFORM_HD inline spline_status build_rotation_spline(const T* times, const quat<T>* keys, std::size_t n,
                                                                  rotation_spline_segment<T>* out,
                                                                  rotation_spline_scratch<T>* scratch) noexcept {
    if (n < 2) return spline_status::too_few_keys;
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(times[i]) || !is_finite(keys[i])) return spline_status::not_finite;
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (!(times[i + 1] > times[i])) return spline_status::times_not_increasing;
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (!(times[i + 1] - times[i] < detail::limits<T>::infinity())) return spline_status::not_finite;
    for (std::size_t i = 0; i < n; ++i)
        if (keys[i] == quat<T>::zero()) return spline_status::zero_key;

    rotation_spline_scratch<T>* s = scratch;
    // Unit keys, each with the sign of its predecessor; segment rotation vectors and their Jacobians.
    s[0].key = normalize(keys[0]);
    for (std::size_t i = 1; i < n; ++i) {
        const quat<T> q = normalize(keys[i]);
        s[i].key = dot(s[i - 1].key, q) < T(0) ? -q : q;
    }
    for (std::size_t i = 0; i < n; ++i) {
        rotation_spline_scratch<T>& r = s[i];
        r.theta = i + 1 < n ? detail::spline_minus(s[i + 1].key, r.key) : vec3<T>();
        const detail::axis_angle_sc<T> e = detail::split_rotation_vector(r.theta);
        const detail::spline_quadratic_coefficients<T> g = detail::spline_quadratic(e);
        r.axis = e.n;
        r.g1 = g.g1;
        r.g2 = g.g2;
        r.g3 = g.g3;
        r.jinv = so3::right_jacobian_inverse(r.theta);
        r.omega = vec3<T>();
    }

    // Row k, divided by its diagonal 4 (1/h_{k-1} + 1/h_k):
    //   (1 - w)/2 J_r(theta_{k-1}) omega_{k-1} + omega_k + w/2 J_r^-1(theta_k) omega_{k+1}
    //     + (1 - w) h_{k-1}/4 N_{k-1} = 3/2 ((1 - w) theta_{k-1}/h_{k-1} + w theta_k/h_k),
    // w = h_{k-1} / (h_{k-1} + h_k), with w = 1 in the first row (no left block) and w = 0 in the last
    // (no right block); N_{k-1} the quadratic term of segment k-1 at its end, where r' = J_r^-1 omega_k.
    for (std::size_t k = 0; k < n; ++k) {
        rotation_spline_scratch<T>& r = s[k];
        T w = T(1), wl = T(0);  // w and 1 - w, each from the ratio (no cancellation)
        if (k + 1 == n) {
            w = T(0);
            wl = T(1);
        } else if (k > 0) {
            const T h0 = times[k] - times[k - 1], h1 = times[k + 1] - times[k];
            w = T(1) / (T(1) + h1 / h0);
            wl = T(1) / (T(1) + h0 / h1);
        }
        r.base = vec3<T>();
        r.left = mat3<T>::zero();
        r.right = mat3<T>::zero();
        r.weight = T(0);
        if (k > 0) {
            const T h0 = times[k] - times[k - 1];
            r.base = s[k - 1].theta / h0 * (T(1.5) * wl);
            r.left = so3::right_jacobian(s[k - 1].theta) * (T(0.5) * wl);
            r.weight = T(0.25) * wl * h0;
        }
        if (k + 1 < n) {
            const T h1 = times[k + 1] - times[k];
            r.base = r.base + r.theta / h1 * (T(1.5) * w);
            r.right = r.jinv * (T(0.5) * w);
        }
    }

    // Newton's method with continuation in the quadratic term: the rows with lambda N, lambda from 0
    // to 1. At lambda = 0 the system is linear, solved by one step from zero rates (kept as the
    // fallback). Each stage runs Newton from the previous stage's rates, at most 6 steps, to 1e-4
    // relative (16 eps at lambda = 1), and gives up when a step is not 0.7 times the one before;
    // lambda's increment starts at 1 (plain Newton), doubles after a stage that converges and is
    // quartered after one that does not.
    const T eps = detail::limits<T>::epsilon();
    const T inf = detail::limits<T>::infinity();
    T scale = T(0);
    detail::spline_newton_step(s, n, T(0));
    static_cast<void>(detail::spline_apply_step(s, n, scale));
    if (!(scale < inf)) return spline_status::not_finite;  // the linear solve overflowed
    for (std::size_t k = 0; k < n; ++k) s[k].linear = s[k].saved = s[k].omega;
    spline_status status = spline_status::not_converged;
    T lambda = T(0), increment = T(1);
    int steps = 1;
    while (steps < rotation_spline_max_iterations && increment >= T(1) / T(4096)) {
        const T target = lambda + increment < T(1) ? lambda + increment : T(1);
        const T tol = target < T(1) ? T(1e-4) : T(16) * eps;
        bool converged = false;
        T previous = inf;
        for (int it = 0; it < 6 && steps < rotation_spline_max_iterations; ++it) {
            ++steps;
            detail::spline_newton_step(s, n, target);
            const T delta = detail::spline_apply_step(s, n, scale);
            if (!(scale < inf)) break;  // diverged (NaN or inf)
            if (delta <= tol * scale) {
                converged = true;
                break;
            }
            if (it >= 1 && !(delta < T(0.7) * previous)) {
                // Not contracting: at lambda = 1 within 1024 eps, the rounding floor of an ill-conditioned
                // system (accepted); otherwise a smaller increment.
                converged = !(target < T(1)) && delta <= T(1024) * eps * scale;
                break;
            }
            previous = delta;
        }
        if (converged) {
            lambda = target;
            for (std::size_t k = 0; k < n; ++k) s[k].saved = s[k].omega;
            if (!(lambda < T(1))) {
                status = spline_status::ok;
                break;
            }
            increment *= T(2);
        } else {
            for (std::size_t k = 0; k < n; ++k) s[k].omega = s[k].saved;
            increment *= T(0.25);
        }
    }
    if (status != spline_status::ok)
        for (std::size_t k = 0; k < n; ++k) s[k].omega = s[k].linear;

    // The Hermite coefficients: r(0) = 0, r'(0) = omega_k, r(h) = theta, r'(h) = J_r^-1(theta) omega_{k+1}.
    // Checked first, written second, so that nothing is written when a coefficient overflows.
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t k = 0; k + 1 < n; ++k) {
            const T h = times[k + 1] - times[k];
            const vec3<T> a = s[k].omega, b = s[k].jinv * s[k + 1].omega, m = s[k].theta / h;
            const vec3<T> c2 = (m * T(3) - a * T(2) - b) / h;
            const vec3<T> c3 = ((a + b) - m * T(2)) / h / h;
            if (pass == 0) {
                if (!is_finite(c2) || !is_finite(c3) || !is_finite(a)) return spline_status::not_finite;
            } else {
                out[k].t0 = times[k];
                out[k].t1 = times[k + 1];
                out[k].q0 = s[k].key;
                out[k].c1 = a;
                out[k].c2 = c2;
                out[k].c3 = c3;
            }
        }
    }
    return status;
}

/// The rotation, body-frame angular velocity and acceleration of one segment at time t: the
/// segment's cubic at tau = t - t0 for any t (no clamping: outside [t0, t1] it extrapolates the
/// cubic). At t = t0 exactly q0, c1 and 2 c2. NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline rotation_spline_sample<T> evaluate(const rotation_spline_segment<T>& seg, type_identity_t<T> t) noexcept {
    const T tau = t - seg.t0;
    const vec3<T> r = (seg.c1 + (seg.c2 + seg.c3 * tau) * tau) * tau;
    const vec3<T> v = seg.c1 + (seg.c2 * T(2) + seg.c3 * (T(3) * tau)) * tau;
    const vec3<T> a = seg.c2 * T(2) + seg.c3 * (T(6) * tau);
    const detail::axis_angle_sc<T> e = detail::split_rotation_vector(r);
    const detail::jacobian_coefficients<T> k = detail::so3_jacobian_coefficients(e);
    rotation_spline_sample<T> out;
    out.rotation = seg.q0 * detail::quat_from_split(r, e);
    out.angular_velocity = detail::spline_right_jacobian_times(e.n, k, v);
    out.angular_acceleration =
        detail::spline_right_jacobian_times(e.n, k, a) + detail::spline_quadratic_term(e.n, detail::spline_quadratic(e), v);
    return out;
}

/// The rotation spline of `count` segments (from `build_rotation_spline`) at time t: the segment with
/// t0 <= t < t1 (the later one at a key time, so a key time gives that segment's q0, the normalized
/// key, and c1 exactly; the last key time gives the end of the last segment, the last key to within
/// 2 eps of 1 rad + that segment's |c1| h + |c2| h^2 + |c3| h^3). Outside [first t0, last t1] the rotation
/// continues at the end's constant angular velocity, q_end exp(omega_end (t - t_end)), with zero
/// angular acceleration: C2 with the natural ends (zero acceleration there). To hold the end
/// rotations instead, clamp t to [segs[0].t0, segs[count - 1].t1] (the rates then still read the end
/// values). Binary search: O(log count). count == 0 or NaN t gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline rotation_spline_sample<T> evaluate(const rotation_spline_segment<T>* segs, std::size_t count,
                                                                 type_identity_t<T> t) noexcept {
    if (count == 0 || t != t) {
        const T nan = detail::limits<T>::quiet_NaN();
        return {quat<T>(vec3<T>(nan), nan), vec3<T>(nan), vec3<T>(nan)};
    }
    const rotation_spline_segment<T>& first = segs[0];
    if (t < first.t0) return {first.q0 * so3::exp(first.c1 * (t - first.t0)), first.c1, vec3<T>()};
    const rotation_spline_segment<T>& last = segs[count - 1];
    if (t > last.t1) {
        const rotation_spline_sample<T> e = evaluate(last, last.t1);
        return {e.rotation * so3::exp(e.angular_velocity * (t - last.t1)), e.angular_velocity, vec3<T>()};
    }
    std::size_t lo = 0, hi = count - 1;  // the last segment with t0 <= t
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo + 1) / 2;
        if (segs[mid].t0 <= t) {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    return evaluate(segs[lo], t);
}

XFORM_NAMESPACE_END

#endif // XFORM_SPLINE_HPP
