// xform: SE(3), rigid motions, as a Lie group: the exponential and log maps between twists and
// rigid transforms (through the V matrix), the adjoint, the Lie bracket, the left and right
// Jacobians and their inverses, plus / minus / between in both left and right forms. Functions
// live in `xform::se3`; the types `twist` and `mat6` in `xform`.
//
// Group elements are `rigid<T>` (rigid.hpp): a unit quaternion and a translation, x -> R x + t.
//
// TANGENT LAYOUT (stated once, tested in tests/test_se3.cpp): a twist xi = (rho, phi) is the
// LINEAR part first, then the ANGULAR part, as Sophus, manif and Barfoot order it (GTSAM puts the
// rotation first). `twist::data()` gives the six scalars in that order and the rows and columns
// of every 6x6 matrix here (`mat6`) follow it: block row and column 0 is linear, 1 is angular.
//   hat(xi) = [hat(phi) rho; 0 0] (4x4),  exp(xi) = (exp(phi), J_l(phi) rho)
//   log(R, t) = (J_l(phi)^-1 t, phi) with phi = so3::log(R), angle in [0, pi]
//   Ad_(R, t) = [R, hat(t) R; 0, R]:   x * exp(xi) * x^-1 == exp(Ad_x xi)
//   ad_xi = [hat(phi), hat(rho); 0, hat(phi)]:   ad_a b is the Lie bracket [a, b]
//   J_l(xi) = [J_l(phi), Q(rho, phi); 0, J_l(phi)],   J_r(xi) = J_l(-xi)
//   J_l(xi)^-1 = [J_l^-1, -J_l^-1 Q J_l^-1; 0, J_l^-1]
// with Q from Barfoot (2017, eq. 7.86) / Sola et al. (2018, eq. 180), for t = |phi|:
//   Q = 1/2 hat(rho) + (t - sin t)/t^3 (P R + R P + P R P)
//     + (t^2 + 2 cos t - 2)/(2 t^4) (P P R + R P P - 3 P R P)
//     + (2 t - 3 sin t + t cos t)/(2 t^5) (P R P P + P P R P),    P = hat(phi), R = hat(rho).
// Plus and minus as in so3.hpp: right plus x * exp(tau), left plus exp(tau) * x, right minus
// log(x^-1 y), left minus log(y x^-1), between(a, b) = a^-1 b; `plus` and `minus` are the right
// forms.
//
// Numerics: the coefficients of Q are the Taylor series below t = 2.5 (where the closed forms
// cancel: (2t - 3 sin t + t cos t) is t^5/60 to first order) and closed forms above, scaled by
// the powers of t that go with the unit axis, so tiny, denormal and huge angles neither cancel
// nor under- or overflow. The inverse Jacobians are singular on the shells |phi| = 2 pi k,
// k >= 1, as in SO(3); `log` returns |phi| <= pi. Measured accuracy: docs/lie.md.
#ifndef XFORM_SE3_HPP
#define XFORM_SE3_HPP

#include <cmath>
#include <cstddef>

#include "detail/sin_cos.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "rigid.hpp"
#include "rotation.hpp"
#include "so3.hpp"
#include "vec.hpp"

XFORM_NAMESPACE_BEGIN

/// A twist, an element of the Lie algebra se(3): linear part rho first, then angular part phi
/// (a rotation vector). As a velocity: linear and angular velocity in the body or world frame
/// (right or left forms). Twelve or twenty-four bytes, no padding; an aggregate:
/// `twist<float>{rho, phi}`; default the zero twist.
template <class T>
struct twist {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    vec3<T> linear{};   ///< rho: translation-like part (not the translation of exp: that is J_l(phi) rho)
    vec3<T> angular{};  ///< phi: rotation vector

    /// The six scalars in tangent order: rho.x, rho.y, rho.z, phi.x, phi.y, phi.z.
    [[nodiscard]] XFORM_HD T* data() noexcept { return linear.data(); }
    [[nodiscard]] XFORM_HD const T* data() const noexcept { return linear.data(); }
    /// Component i (0..5) in tangent order.
    [[nodiscard]] XFORM_HD constexpr T operator[](int i) const noexcept { return i < 3 ? linear[i] : angular[i - 3]; }
};

using twistf = twist<float>;
using twistd = twist<double>;

template <class T>
[[nodiscard]] XFORM_HD constexpr twist<T> operator+(const twist<T>& a, const twist<T>& b) noexcept {
    return {a.linear + b.linear, a.angular + b.angular};
}
template <class T>
[[nodiscard]] XFORM_HD constexpr twist<T> operator-(const twist<T>& a, const twist<T>& b) noexcept {
    return {a.linear - b.linear, a.angular - b.angular};
}
template <class T>
[[nodiscard]] XFORM_HD constexpr twist<T> operator-(const twist<T>& a) noexcept {
    return {-a.linear, -a.angular};
}
template <class T>
[[nodiscard]] XFORM_HD constexpr twist<T> operator*(const twist<T>& a, type_identity_t<T> s) noexcept {
    return {a.linear * s, a.angular * s};
}
template <class T>
[[nodiscard]] XFORM_HD constexpr twist<T> operator*(type_identity_t<T> s, const twist<T>& a) noexcept {
    return a * s;
}
template <class T>
[[nodiscard]] XFORM_HD constexpr bool operator==(const twist<T>& a, const twist<T>& b) noexcept {
    return a.linear == b.linear && a.angular == b.angular;
}
template <class T>
[[nodiscard]] XFORM_HD constexpr bool operator!=(const twist<T>& a, const twist<T>& b) noexcept {
    return !(a == b);
}

/// A 6x6 matrix on twists, as 3x3 blocks: `blocks[i][j]` is block row i, block column j (0
/// linear, 1 angular), so the element in row r and column c is blocks[r/3][c/3].at(r%3, c%3).
/// Default the identity.
template <class T>
struct mat6 {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    mat3<T> blocks[2][2] = {{mat3<T>::identity(), mat3<T>::zero()}, {mat3<T>::zero(), mat3<T>::identity()}};

    [[nodiscard]] XFORM_HD static constexpr mat6 identity() noexcept { return {}; }
    [[nodiscard]] XFORM_HD static constexpr mat6 zero() noexcept {
        return {{{mat3<T>::zero(), mat3<T>::zero()}, {mat3<T>::zero(), mat3<T>::zero()}}};
    }
    /// The block matrix [a b; c d].
    [[nodiscard]] XFORM_HD static constexpr mat6 from_blocks(const mat3<T>& a, const mat3<T>& b, const mat3<T>& c,
                                                             const mat3<T>& d) noexcept {
        return {{{a, b}, {c, d}}};
    }
    /// The element in row r and column c, 0 <= r, c < 6 (tangent order).
    [[nodiscard]] XFORM_HD constexpr T at(int r, int c) const noexcept {
        XFORM_ASSERT(r >= 0 && r < 6 && c >= 0 && c < 6, "mat6 index out of range");
        const bool ok = r >= 0 && r < 6 && c >= 0 && c < 6;  // a returning handler stays in bounds
        return ok ? blocks[r / 3][c / 3].at(r % 3, c % 3) : T(0);
    }
};

template <class T>
[[nodiscard]] XFORM_HD constexpr twist<T> operator*(const mat6<T>& m, const twist<T>& x) noexcept {
    return {m.blocks[0][0] * x.linear + m.blocks[0][1] * x.angular, m.blocks[1][0] * x.linear + m.blocks[1][1] * x.angular};
}
template <class T>
[[nodiscard]] XFORM_HD constexpr mat6<T> operator*(const mat6<T>& a, const mat6<T>& b) noexcept {
    return mat6<T>::from_blocks(a.blocks[0][0] * b.blocks[0][0] + a.blocks[0][1] * b.blocks[1][0],
                                a.blocks[0][0] * b.blocks[0][1] + a.blocks[0][1] * b.blocks[1][1],
                                a.blocks[1][0] * b.blocks[0][0] + a.blocks[1][1] * b.blocks[1][0],
                                a.blocks[1][0] * b.blocks[0][1] + a.blocks[1][1] * b.blocks[1][1]);
}
/// The transpose: blocks transposed and the off-diagonal blocks swapped.
template <class T>
[[nodiscard]] XFORM_HD constexpr mat6<T> transpose(const mat6<T>& m) noexcept {
    return mat6<T>::from_blocks(transpose(m.blocks[0][0]), transpose(m.blocks[1][0]), transpose(m.blocks[0][1]),
                                transpose(m.blocks[1][1]));
}

namespace detail {

// Taylor coefficients, in s = t^2, of (t^2 + 2 cos t - 2)/(2 t^4) = sum (-1)^k s^k / (2k + 4)!.
struct series_se3_d {
    static constexpr std::size_t size = 12;
    XFORM_HD static constexpr double at(std::size_t k) noexcept {
        constexpr double c[12] = {
            1.0 / 24.0, -1.0 / 720.0, 1.0 / 40320.0, -2.755731922398589e-07, 2.08767569878681e-09,
            -1.1470745597729725e-11, 4.779477332387385e-14, -1.5619206968586225e-16, 4.110317623312165e-19,
            -8.896791392450574e-22, 1.6117375710961184e-24, -2.4795962632247976e-27};
        return c[k];
    }
};
// Taylor coefficients, in s = t^2, of (2t - 3 sin t + t cos t)/(2 t^5) = sum (-1)^k (k + 1) s^k / (2k + 5)!.
struct series_se3_e {
    static constexpr std::size_t size = 13;
    XFORM_HD static constexpr double at(std::size_t k) noexcept {
        constexpr double c[13] = {
            1.0 / 120.0, -1.0 / 2520.0, 8.267195767195768e-06, -1.0020843354176688e-07, 8.029521918410807e-10,
            -4.58829823909189e-12, 1.9680200780418645e-14, -6.576508197299464e-17, 1.7615646957052136e-19,
            -3.868170170630684e-22, 7.091645312822921e-25, -1.1020427836554655e-27, 1.4702951752382032e-30};
        return c[k];
    }
};

// Q(rho, phi) of the SE(3) left Jacobian in the unit-axis form (N = hat(n), R = hat(rho)):
// Q = R/2 + q1 (N R + R N) + (q2 - 3 q3) N R N + q3 (N N R + R N N) + q4 (N R N N + N N R N),
// q1 = (t - sin t)/t^2, q2 = (t - sin t)/t, q3 = (t^2 + 2 cos t - 2)/(2 t^2),
// q4 = (2t - 3 sin t + t cos t)/(2 t^2).
template <class T>
XFORM_HD inline mat3<T> se3_q(const vec3<T>& rho, const axis_angle_sc<T>& e) noexcept {
    const mat3<T> r = hat(rho);
    const T t = e.theta;
    if (t == T(0)) return r * T(0.5);
    T q3, q4;
    const T q2 = t_minus_sin_over_t(t);  // relatively accurate at every t (series below 1.5)
    const T q1 = q2 / t;
    if (t < T(2.5)) {
        const T s = t * t;
        q3 = s * horner<series_terms<T>(7, 12)>(series_se3_d{}, s);
        q4 = t * s * horner<series_terms<T>(7, 13)>(series_se3_e{}, s);
    } else {
        const auto [st, ct] = detail::sin_cos(t);
        q3 = T(0.5) - T(2) * e.sh * e.sh / t / t;
        q4 = T(0.5) * ((T(2) + ct) / t - T(3) * st / t / t);
    }
    const mat3<T> n = hat(e.n);
    const mat3<T> nr = n * r, rn = r * n, nrn = nr * n, nn = n * n;
    return r * T(0.5) + (nr + rn) * q1 + nrn * (q2 - T(3) * q3) + (nn * r + r * nn) * q3 + (nrn * n + nn * rn) * q4;
}

template <class T>
XFORM_HD inline mat6<T> se3_left_jacobian(const vec3<T>& rho, const vec3<T>& phi) noexcept {
    const axis_angle_sc<T> e = split_rotation_vector(phi);
    const jacobian_coefficients<T> k = so3_jacobian_coefficients(e);
    const mat3<T> j = identity_plus_axis_terms(e.n, k.a, k.b);
    return mat6<T>::from_blocks(j, se3_q(rho, e), mat3<T>::zero(), j);
}

template <class T>
XFORM_HD inline mat6<T> se3_left_jacobian_inverse(const vec3<T>& rho, const vec3<T>& phi) noexcept {
    const axis_angle_sc<T> e = split_rotation_vector(phi);
    const mat3<T> ji = identity_plus_axis_terms(e.n, T(-0.5) * e.theta, so3_inverse_jacobian_coefficient(e));
    return mat6<T>::from_blocks(ji, -(ji * se3_q(rho, e) * ji), mat3<T>::zero(), ji);
}

// se3::exp by the unit axis and angle: every T and twist; for float out of line, the angles
// beyond the polynomial's domain and NaN.
template <class T>
XFORM_HD inline rigid<T> se3_exp_by_angle(const twist<T>& xi) noexcept {
    const axis_angle_sc<T> e = split_rotation_vector(xi.angular);
    const jacobian_coefficients<T> k = so3_jacobian_coefficients(e);
    const vec3<T> nr = cross(e.n, xi.linear);
    const vec3<T> t = xi.linear + nr * k.a + cross(e.n, nr) * k.b;  // J_l(phi) rho
    return {quat_from_split(xi.angular, e), t};                      // bitwise so3::exp(phi)
}
template <class T>
XFORM_HD XFORM_COLD rigid<T> se3_exp_of_large(const twist<T>& xi) noexcept {
    return se3_exp_by_angle(xi);
}
// float phi inside the exponential's polynomial domain (rotation.hpp): the rotation is
// exp_quat_of (bitwise so3::exp(phi)); the translation J_l(phi) rho = rho + A phi x rho +
// B phi x (phi x rho), A = 2 k^2 and B = (t - sin t)/t^3 as in so3_jacobian_of_square, in double,
// each component rounded once.
XFORM_HD XFORM_INLINE rigid<float> se3_exp_of_square(const exp_coefficients_d& e, const vec3<float>& rho) noexcept {
    const double a = 2.0 * e.h.k * e.h.k, b = t_minus_sin_over_t3_of_square(e.u);
    const double rx = static_cast<double>(rho.x), ry = static_cast<double>(rho.y), rz = static_cast<double>(rho.z);
    const double cx = e.y * rz - e.z * ry, cy = e.z * rx - e.x * rz, cz = e.x * ry - e.y * rx;  // phi x rho
    const double dx = e.y * cz - e.z * cy, dy = e.z * cx - e.x * cz, dz = e.x * cy - e.y * cx;  // phi x (phi x rho)
    const vec3<float> t(static_cast<float>(rx + a * cx + b * dx), static_cast<float>(ry + a * cy + b * dy),
                        static_cast<float>(rz + a * cz + b * dz));
    return {exp_quat_of(e), t};
}

} // namespace detail

namespace se3 {

/// The 4x4 matrix of a twist, [hat(phi) rho; 0 0] (an element of se(3)): its matrix exponential
/// is to_mat4(exp(xi)).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat4<T> hat(const twist<T>& xi) noexcept {
    const mat3<T> p = xform::hat(xi.angular);
    return {vec4<T>(p[0], T(0)), vec4<T>(p[1], T(0)), vec4<T>(p[2], T(0)), vec4<T>(xi.linear, T(0))};
}

/// The twist of a 4x4 se(3) matrix: rho from the last column, phi = vee of the upper-left block
/// (its skew part: the symmetric part and the last row are not read).
template <class T>
[[nodiscard]] XFORM_HD constexpr twist<T> vee(const mat4<T>& m) noexcept {
    return {m[3].xyz(), xform::vee(linear_part(m))};
}

/// The exponential map: the rigid transform (exp(phi), J_l(phi) rho) of the twist (rho, phi),
/// the screw motion of unit duration. Exact at phi == 0 (a pure translation by rho); finite for
/// every finite twist; NaN gives NaN, and so does an infinite component (inf * 0 in the V matrix).
/// The rotation is bitwise so3::exp(phi). float with |phi| <= 6.32 (host code): J_l(phi) rho =
/// rho + A phi x rho + B phi x (phi x rho) in double with so3::left_jacobian's polynomial
/// coefficients, each component rounded once; otherwise by the unit axis and angle.
template <class T>
[[nodiscard]] XFORM_HD inline rigid<T> exp(const twist<T>& xi) noexcept {
    if constexpr (detail::exp_by_polynomial<T>) {
        const detail::exp_coefficients_d e = detail::exp_coefficients_of_square(xi.angular);
        if (e.u <= detail::half_angle_of_square_limit) return detail::se3_exp_of_square(e, xi.linear);
        return detail::se3_exp_of_large(xi);
    } else {
        return detail::se3_exp_by_angle(xi);
    }
}

/// The log map: the twist (J_l(phi)^-1 t, phi) of a rigid transform, phi = so3::log(rotation)
/// with angle in [0, pi] (where J_l^-1 is well conditioned), so exp(log(x)) == x (the rotation up
/// to sign). At an angle of exactly pi both signs of phi are logs; the sign of `so3::log` is
/// taken. Assumes a unit rotation; NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline twist<T> log(const rigid<T>& x) noexcept {
    const detail::log_split<T> l = detail::split_log(x.rotation);  // phi bitwise so3::log
    const T c = detail::so3_inverse_jacobian_coefficient(l.e);
    const vec3<T> nt = cross(l.e.n, x.translation);
    return {x.translation - nt * (T(0.5) * l.e.theta) + cross(l.e.n, nt) * c, l.phi};
}

/// The adjoint matrix Ad_x = [R, hat(t) R; 0, R] (tangent order linear, angular):
/// x * exp(xi) * x^-1 == exp(Ad_x xi), Ad_(a b) = Ad_a Ad_b.
template <class T>
[[nodiscard]] XFORM_HD inline mat6<T> adjoint(const rigid<T>& x) noexcept {
    const mat3<T> r = to_mat3(x.rotation);
    return mat6<T>::from_blocks(r, xform::hat(x.translation) * r, mat3<T>::zero(), r);
}

/// The adjoint action on a twist without the 6x6 matrix: Ad_x xi = (R rho + t x R phi, R phi).
template <class T>
[[nodiscard]] XFORM_HD inline twist<T> adjoint(const rigid<T>& x, const twist<T>& xi) noexcept {
    const vec3<T> w = rotate(x.rotation, xi.angular);
    return {rotate(x.rotation, xi.linear) + cross(x.translation, w), w};
}

/// The adjoint of the Lie algebra, ad_xi = [hat(phi), hat(rho); 0, hat(phi)]: the derivative of
/// Ad at the identity; ad_a b is the Lie bracket [a, b].
template <class T>
[[nodiscard]] XFORM_HD constexpr mat6<T> ad(const twist<T>& xi) noexcept {
    const mat3<T> p = xform::hat(xi.angular);
    return mat6<T>::from_blocks(p, xform::hat(xi.linear), mat3<T>::zero(), p);
}

/// The Lie bracket [a, b] = ad_a b = (phi_a x rho_b + rho_a x phi_b, phi_a x phi_b), the twist
/// of the matrix commutator hat(a) hat(b) - hat(b) hat(a).
template <class T>
[[nodiscard]] XFORM_HD constexpr twist<T> bracket(const twist<T>& a, const twist<T>& b) noexcept {
    return {cross(a.angular, b.linear) + cross(a.linear, b.angular), cross(a.angular, b.angular)};
}

/// The left Jacobian of the exponential map, [J_l(phi), Q(rho, phi); 0, J_l(phi)]:
/// exp(xi + d) ~= exp(J_l(xi) d) exp(xi) to first order. Exactly I at xi == 0 (then Q = 0).
/// Smooth and finite for every finite twist; NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline mat6<T> left_jacobian(const twist<T>& xi) noexcept {
    return detail::se3_left_jacobian(xi.linear, xi.angular);
}

/// The right Jacobian, J_r(xi) = J_l(-xi): exp(xi + d) ~= exp(xi) exp(J_r(xi) d).
template <class T>
[[nodiscard]] XFORM_HD inline mat6<T> right_jacobian(const twist<T>& xi) noexcept {
    return detail::se3_left_jacobian(-xi.linear, -xi.angular);
}

/// The inverse of the left Jacobian, [J_l^-1, -J_l^-1 Q J_l^-1; 0, J_l^-1]:
/// log(exp(d) exp(xi)) ~= xi + J_l^-1(xi) d. Singular on the shells |phi| = 2 pi k, k >= 1.
template <class T>
[[nodiscard]] XFORM_HD inline mat6<T> left_jacobian_inverse(const twist<T>& xi) noexcept {
    return detail::se3_left_jacobian_inverse(xi.linear, xi.angular);
}

/// The inverse of the right Jacobian, J_r^-1(xi) = J_l^-1(-xi): log(exp(xi) exp(d)) ~= xi + J_r^-1 d.
template <class T>
[[nodiscard]] XFORM_HD inline mat6<T> right_jacobian_inverse(const twist<T>& xi) noexcept {
    return detail::se3_left_jacobian_inverse(-xi.linear, -xi.angular);
}

/// Right plus: x * exp(tau) (tau in x's local frame), the rotation renormalized.
template <class T>
[[nodiscard]] XFORM_HD inline rigid<T> plus_right(const rigid<T>& x, const twist<T>& tau) noexcept {
    return normalize(x * se3::exp(tau));
}

/// Left plus: exp(tau) * x (tau in the fixed frame), the rotation renormalized.
template <class T>
[[nodiscard]] XFORM_HD inline rigid<T> plus_left(const rigid<T>& x, const twist<T>& tau) noexcept {
    return normalize(se3::exp(tau) * x);
}

/// Right minus: log(x^-1 * y); plus_right(x, minus_right(y, x)) == y. Unit rotations.
template <class T>
[[nodiscard]] XFORM_HD inline twist<T> minus_right(const rigid<T>& y, const rigid<T>& x) noexcept {
    return se3::log(inverse(x) * y);
}

/// Left minus: log(y * x^-1); plus_left(x, minus_left(y, x)) == y. Unit rotations.
template <class T>
[[nodiscard]] XFORM_HD inline twist<T> minus_left(const rigid<T>& y, const rigid<T>& x) noexcept {
    return se3::log(y * inverse(x));
}

/// The default plus is the right plus, x * exp(tau).
template <class T>
[[nodiscard]] XFORM_HD inline rigid<T> plus(const rigid<T>& x, const twist<T>& tau) noexcept {
    return plus_right(x, tau);
}

/// The default minus is the right minus, log(x^-1 * y).
template <class T>
[[nodiscard]] XFORM_HD inline twist<T> minus(const rigid<T>& y, const rigid<T>& x) noexcept {
    return minus_right(y, x);
}

/// The relative transform a^-1 * b: a * between(a, b) == b. Unit rotation in a; not renormalized.
template <class T>
[[nodiscard]] XFORM_HD inline rigid<T> between(const rigid<T>& a, const rigid<T>& b) noexcept {
    return inverse(a) * b;
}

} // namespace se3

XFORM_NAMESPACE_END

#endif // XFORM_SE3_HPP
