// xform: Euler angles in all 24 conventions, with gimbal lock reported, not hidden.
//
// An order names its axis sequence and whether the axes move with the body (intrinsic) or stay
// fixed in the world (extrinsic). Angles (a, b, c) are always given and returned in sequence
// order, as `euler_angles<T>{first, second, third}`:
//   intrinsic_xyz (a, b, c) = Rx(a) * Ry(b) * Rz(c)      (rotate about x, then the new y, then the new z)
//   extrinsic_xyz (a, b, c) = Rz(c) * Ry(b) * Rx(a)      (rotate about world x first, then world y, then world z)
// so extrinsic u-v-w with (a, b, c) is intrinsic w-v-u with (c, b, a). The lecture's
// R = Rz * Ry * Rx is extrinsic_xyz, which is intrinsic_zyx. SciPy's "XYZ" is intrinsic_xyz and
// its "xyz" extrinsic_xyz; Imath's XYZ is extrinsic_xyz; GLM's eulerAngleXYZ(t1, t2, t3) is
// Rx(t1) Ry(t2) Rz(t3) = intrinsic_xyz.
//
// Canonical ranges of extracted angles: first and third in [-pi, pi]; the middle angle in
// [-pi/2, pi/2] for Tait-Bryan orders (three different axes) and in [0, pi] for proper Euler
// orders (first axis repeated).
//
// Gimbal lock: Tait-Bryan orders lock at middle = +-pi/2, proper Euler orders at 0 and pi,
// where only the sum or difference of the first and third angles is determined. Extraction
// reports `lock_measure` (|cos middle| for Tait-Bryan, |sin middle| for proper Euler; 0 at lock)
// and `gimbal_lock` when lock_measure <= threshold_eps * eps. At lock the first angle is set to 0
// and the third carries the whole rotation about the aligned axes; the result still reproduces
// the rotation.
#ifndef XFORM_EULER_HPP
#define XFORM_EULER_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "detail/atan2.hpp"
#include "detail/sin_cos.hpp"
#include "affine.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "rotation.hpp"

XFORM_NAMESPACE_BEGIN

/// The 24 Euler conventions: 6 Tait-Bryan and 6 proper Euler axis sequences, each intrinsic
/// (moving axes) or extrinsic (fixed axes).
enum class euler_order : std::uint8_t {
    intrinsic_xyz, intrinsic_xzy, intrinsic_yxz, intrinsic_yzx, intrinsic_zxy, intrinsic_zyx,
    intrinsic_xyx, intrinsic_xzx, intrinsic_yxy, intrinsic_yzy, intrinsic_zxz, intrinsic_zyz,
    extrinsic_xyz, extrinsic_xzy, extrinsic_yxz, extrinsic_yzx, extrinsic_zxy, extrinsic_zyx,
    extrinsic_xyx, extrinsic_xzx, extrinsic_yxy, extrinsic_yzy, extrinsic_zxz, extrinsic_zyz,
};

/// All 24 orders, for iteration.
inline constexpr euler_order all_euler_orders[24] = {
    euler_order::intrinsic_xyz, euler_order::intrinsic_xzy, euler_order::intrinsic_yxz, euler_order::intrinsic_yzx,
    euler_order::intrinsic_zxy, euler_order::intrinsic_zyx, euler_order::intrinsic_xyx, euler_order::intrinsic_xzx,
    euler_order::intrinsic_yxy, euler_order::intrinsic_yzy, euler_order::intrinsic_zxz, euler_order::intrinsic_zyz,
    euler_order::extrinsic_xyz, euler_order::extrinsic_xzy, euler_order::extrinsic_yxz, euler_order::extrinsic_yzx,
    euler_order::extrinsic_zxy, euler_order::extrinsic_zyx, euler_order::extrinsic_xyx, euler_order::extrinsic_xzx,
    euler_order::extrinsic_yxy, euler_order::extrinsic_yzy, euler_order::extrinsic_zxz, euler_order::extrinsic_zyz,
};

/// Three angles in radians, in the order's sequence order.
template <class T>
struct euler_angles {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    T first = 0, second = 0, third = 0;
};

/// The result of an extraction: the angles, how close the rotation is to gimbal lock, and the
/// flag.
template <class T>
struct euler_result {
    euler_angles<T> angles;
    T lock_measure;    ///< |cos middle| (Tait-Bryan) or |sin middle| (proper Euler): 0 at lock
    bool gimbal_lock;  ///< lock_measure <= threshold_eps * eps
};

/// The description of an order: its axis sequence (0 = x, 1 = y, 2 = z) in sequence order.
struct euler_axes {
    int axis[3];     ///< the axes in sequence order
    bool intrinsic;  ///< moving axes
    bool proper;     ///< first axis repeated (Euler) rather than three axes (Tait-Bryan)
};

/// The axes of an order.
[[nodiscard]] XFORM_HD constexpr euler_axes axes_of(euler_order order) noexcept {
    constexpr int seq[12][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
                                {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};
    const int n = static_cast<int>(order);
    const int s = n % 12;
    return {{seq[s][0], seq[s][1], seq[s][2]}, n < 12, s >= 6};
}

/// The order with the same axes read the other way round: intrinsic u-v-w <-> extrinsic w-v-u.
/// Angles (a, b, c) in one are (c, b, a) in the other.
[[nodiscard]] XFORM_HD constexpr euler_order reversed(euler_order order) noexcept {
    const euler_axes e = axes_of(order);
    const int a0 = e.axis[2], a1 = e.axis[1], a2 = e.axis[0];
    for (int n = 0; n < 24; ++n) {
        const euler_axes f = axes_of(static_cast<euler_order>(n));
        if (f.intrinsic != e.intrinsic && f.axis[0] == a0 && f.axis[1] == a1 && f.axis[2] == a2)
            return static_cast<euler_order>(n);
    }
    return order;  // unreachable
}

namespace detail {

// Every convention is reduced to intrinsic x-y-z or x-y-x by relabelling the axes: with the
// intrinsic sequence (i, j, k) (k the remaining axis for proper orders) and the proper rotation
// P: e_i -> e_x, e_j -> e_y, e_k -> s e_z (s = +1 for even (i, j, k), -1 for odd), the rotation
// M = P R P^T has entries M_rc = s_r s_c R(axis_r, axis_c) (s = (1, 1, s)), its quaternion is
// (q_i, q_j, s q_k, w), and R = R_i(a) R_j(b) R_k(c) becomes M = Rx(a) Ry(b) Rz(s c) (Tait-Bryan)
// or R_i(a) R_j(b) R_i(c) becomes M = Rx(a) Ry(b) Rx(c) (proper).
struct frame {
    int i, j, k;
    int s;  // parity of (i, j, k): +1 even, -1 odd
    bool proper;
    bool intrinsic;
};
XFORM_HD constexpr frame frame_of(euler_order order) noexcept {
    const euler_axes e = axes_of(order);
    int i = e.axis[0], j = e.axis[1], k = e.axis[2];
    if (!e.intrinsic) {  // extrinsic u-v-w is intrinsic w-v-u
        i = e.axis[2];
        k = e.axis[0];
    }
    if (e.proper) k = 3 - i - j;
    const int s = ((j - i + 3) % 3 == 1) ? 1 : -1;
    return {i, j, k, s, e.proper, e.intrinsic};
}

template <class T>
XFORM_HD inline T wrap_pi(T a) noexcept {
    // into [-pi, pi]; exact for inputs already there
    if (a > pi_v<T>) return a - two_pi_v<T>;
    if (a < -pi_v<T>) return a + two_pi_v<T>;
    return a;
}

// The quaternion (s e_axis, c): about `axis`, of the angle whose half has sine s and cosine c.
template <class T>
XFORM_HD XFORM_INLINE quat<T> axis_quat(int axis, T s, T c) noexcept {
    return quat<T>(vec3<T>(axis == 0 ? s : T(0), axis == 1 ? s : T(0), axis == 2 ? s : T(0)), c);
}

// The two axes after `axis` in cyclic order: (u, v) = (y, z), (z, x), (x, y).
XFORM_HD constexpr int next_axis(int axis) noexcept { return axis == 2 ? 0 : axis + 1; }

// m R_axis(angle), from sin and cos of the angle, touching only the two columns the rotation mixes
// (R's column u is c e_u + s e_v, column v is -s e_u + c e_v): the full product's sums without
// its terms in 0 or 1, 12 multiplications instead of 27. Without multiply-add contraction the
// entries are the full product's bit for bit but for the sign of a zero entry (and where m holds
// an infinity, whose product with 0 the full product makes NaN); with it, the compiler fuses other
// pairs than in the full product: within 2 eps (tests/test_euler.cpp).
template <class T>
XFORM_HD XFORM_INLINE mat3<T> times_axis_rotation(const mat3<T>& m, int axis, T s, T c) noexcept {
    const int u = next_axis(axis), v = next_axis(u);
    mat3<T> r = m;
    if (u < v) {
        r[u] = m[u] * c + m[v] * s;
        r[v] = m[u] * -s + m[v] * c;
    } else {
        r[u] = m[v] * s + m[u] * c;
        r[v] = m[v] * c + m[u] * -s;
    }
    return r;
}

// q (s e_axis, c): the Hamilton product with an axis quaternion without its terms in 0, 8
// multiplications instead of 16; (u, v) the axes after `axis`: r_u = q_u c + q_v s,
// r_v = q_v c - q_u s, r_axis = q_w s + q_axis c, r_w = q_w c - q_axis s. As above: the full
// product's values without contraction (but for the sign of a zero and an infinity in q), within
// its rounding with it.
template <class T>
XFORM_HD XFORM_INLINE quat<T> times_axis_quat(const quat<T>& q, int axis, T s, T c) noexcept {
    const int u = next_axis(axis), v = next_axis(u);
    const vec3<T> a = q.vec();
    vec3<T> r;
    r[u] = a[u] * c + a[v] * s;
    r[v] = a[v] * c - a[u] * s;
    r[axis] = q.w * s + a[axis] * c;
    return quat<T>(r, q.w * c - a[axis] * s);
}

// Angles of the intrinsic sequence (a, b, c) from the order's sequence-order angles.
template <class T>
XFORM_HD constexpr euler_angles<T> to_intrinsic(const frame& f, const euler_angles<T>& e) noexcept {
    return f.intrinsic ? e : euler_angles<T>{e.third, e.second, e.first};
}
template <class T>
XFORM_HD constexpr euler_angles<T> from_intrinsic(const frame& f, const euler_angles<T>& e) noexcept {
    return to_intrinsic(f, e);  // the same swap
}

// Finishes an extraction of M = Rx(a) Ry(b) R?(c) given the middle angle's sine-like and
// cosine-like parts, applying the lock policy and the parity of the third angle.
template <class T>
XFORM_HD inline euler_result<T> finish(const frame& f, T a, T b, T c, T lock_measure, bool lock) noexcept {
    if (lock && !f.intrinsic) {
        // The lock extraction put the whole locked rotation in the relabelled frame's third angle
        // (a == 0). For an extrinsic order that angle is the *first* in sequence order, so move
        // it to the relabelled first angle: at lock only a + k c is determined, k = +1 at
        // b = +pi/2 (Tait-Bryan) or b = 0 (proper), -1 at b = -pi/2 or b = pi.
        const T k = f.proper ? (b < half_pi_v<T> ? T(1) : T(-1)) : (b > T(0) ? T(1) : T(-1));
        a = k * c;
        c = T(0);
    }
    if (!f.proper) c = c * static_cast<T>(f.s);  // M = Rx(a) Ry(b) Rz(s c); proper orders have no sign
    euler_angles<T> e{wrap_pi(a), b, wrap_pi(c)};
    return {from_intrinsic(f, e), lock_measure, lock};
}

} // namespace detail

// ---- compose -------------------------------------------------------------------------------------

/// The rotation matrix of Euler angles `e` (sequence order) in `order`: the product of the three
/// axis rotations (see the header comment), each as slide 12 writes it, formed by mixing two
/// columns per factor (24 multiplications, not the 54 of two full products: the same sums without
/// their terms in 0, within 2 eps of the full product, tests/test_euler.cpp). Any angles, beyond
/// 2 pi included; a NaN angle gives NaN in the entries it enters (the third angle's axis column
/// keeps the first two rotations' values).
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE mat3<T> euler_to_mat3(euler_order order, const euler_angles<T>& e) noexcept {
    const detail::frame f = detail::frame_of(order);
    const euler_angles<T> in = detail::to_intrinsic(f, e);
    const int third = f.proper ? f.i : f.k;
    const detail::sin_cos_quad<T> sc = detail::sin_cos4(in.first, in.second, in.third, T(0));
    const mat3<T> m = detail::times_axis_rotation(detail::axis_rotation(f.i, sc.s[0], sc.c[0]), f.j, sc.s[1], sc.c[1]);
    return detail::times_axis_rotation(m, third, sc.s[2], sc.c[2]);
}

/// `euler_to_mat3` embedded in a 4x4 homogeneous rotation.
template <class T>
[[nodiscard]] XFORM_HD inline mat4<T> euler_to_mat4(euler_order order, const euler_angles<T>& e) noexcept {
    return mat4<T>(euler_to_mat3(order, e));
}

/// The unit quaternion of Euler angles `e` in `order`: the Hamilton product of the three axis
/// quaternions in the same order as the matrices, without the products' terms in 0 (16
/// multiplications, not 32). w may be negative (no canonicalization). NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE quat<T> euler_to_quat(euler_order order, const euler_angles<T>& e) noexcept {
    const detail::frame f = detail::frame_of(order);
    const euler_angles<T> in = detail::to_intrinsic(f, e);
    const int third = f.proper ? f.i : f.k;
    const detail::sin_cos_quad<T> sc = detail::sin_cos4(in.first * T(0.5), in.second * T(0.5), in.third * T(0.5), T(0));
    const quat<T> q = detail::times_axis_quat(detail::axis_quat(f.i, sc.s[0], sc.c[0]), f.j, sc.s[1], sc.c[1]);
    return detail::times_axis_quat(q, third, sc.s[2], sc.c[2]);
}

// ---- extract ---------------------------------------------------------------------------------------

/// Euler angles of the rotation matrix r in `order` (Shoemake, Graphics Gems IV, as Eigen does):
/// the middle angle by atan2 of its sine and cosine parts (never asin), then the first angle,
/// then the third from the residual rotation R_first^T r, which stays accurate near lock. Angles
/// in the canonical ranges; lock reported as described in the header comment. Assumes a rotation.
/// NaN gives NaN angles (and no lock flag).
template <class T>
[[nodiscard]] XFORM_HD inline euler_result<T> euler_from_mat3(euler_order order, const mat3<T>& r,
                                                              type_identity_t<T> threshold_eps = 2) noexcept {
    const detail::frame f = detail::frame_of(order);
    {  // NaN anywhere: NaN angles, no lock (not every entry is read on every path below)
        const T sum = (r[0].x + r[0].y + r[0].z) + (r[1].x + r[1].y + r[1].z) + (r[2].x + r[2].y + r[2].z);
        if (sum != sum) {
            const T n = detail::limits<T>::quiet_NaN();
            return {{n, n, n}, n, false};
        }
    }
    const int ax[3] = {f.i, f.j, f.k};
    const T sg[3] = {T(1), T(1), static_cast<T>(f.s)};
    // M_rc = s_r s_c R(axis_r, axis_c)
    auto m = [&](int row, int col) { return sg[row] * sg[col] * r[ax[col]][ax[row]]; };
    const T tol = threshold_eps * detail::limits<T>::epsilon();
    if (!f.proper) {
        // M = Rx(a) Ry(b) Rz(c): M02 = sin b, hypot(M00, M01) = cos b >= 0,
        // (M12, M22) = cos b (-sin a, cos a); residual Rx(-a) M = Ry(b) Rz(c): (N10, N11) = (sin c, cos c).
        const T cb = std::hypot(m(0, 0), m(0, 1));
        const bool lock = cb <= tol;
        // the first angle starts the dependent chain (atan2 -> sincos -> atan2): issue it first
        const T a = lock ? T(0) : detail::atan2_by_atan(-m(1, 2), m(2, 2));
        const T b = detail::atan2_by_atan(m(0, 2), cb);
        // std's sine and cosine, not detail::sin_cos: this chain (atan2 -> sincos -> atan2) is latency-
        // bound, and glibc's sinf / cosf are shorter for |a| <= pi/4 (Clang: 1.2x slower with sin_cos)
        const T sa = std::sin(a), ca = std::cos(a);
        const T n10 = ca * m(1, 0) + sa * m(2, 0);
        const T n11 = ca * m(1, 1) + sa * m(2, 1);
        const T c = detail::atan2_by_atan(n10, n11);
        return detail::finish(f, a, b, c, cb, lock);
    }
    // M = Rx(a) Ry(b) Rx(c): M00 = cos b, hypot(M01, M02) = sin b >= 0,
    // (M10, M20) = sin b (sin a, -cos a); residual Rx(-a) M = Ry(b) Rx(c): (-N12, N11) = (sin c, cos c).
    const T sb = std::hypot(m(0, 1), m(0, 2));
    const bool lock = sb <= tol;
    const T a = lock ? T(0) : detail::atan2_by_atan(m(1, 0), -m(2, 0));
    const T b = detail::atan2_by_atan(sb, m(0, 0));
    const T sa = std::sin(a), ca = std::cos(a);  // std, as above
    const T n12 = ca * m(1, 2) + sa * m(2, 2);
    const T n11 = ca * m(1, 1) + sa * m(2, 1);
    const T c = detail::atan2_by_atan(-n12, n11);
    return detail::finish(f, a, b, c, sb, lock);
}

/// Euler angles of the unit quaternion q in `order`, directly from its components (Bernardes
/// and Viollet 2022, PLoS ONE 17(11): e0276302): the middle angle as 2 atan2 of two hypotenuses,
/// the first and third from the half-sum and half-difference angles. Same ranges, lock measure
/// and lock policy as `euler_from_mat3`; right for non-unit q (scale-free); q and -q give the
/// same angles. The zero quaternion gives zero angles; NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline euler_result<T> euler_from_quat(euler_order order, const quat<T>& q0,
                                                              type_identity_t<T> threshold_eps = 2) noexcept {
    const detail::frame f = detail::frame_of(order);
    if (q0.x != q0.x || q0.y != q0.y || q0.z != q0.z || q0.w != q0.w) {
        const T n = detail::limits<T>::quiet_NaN();
        return {{n, n, n}, n, false};
    }
    // One representative of {q, -q} (bitwise, signed zeros included), so that both give the same
    // angles; rescaled where the products below would under- or overflow.
    quat<T> q = canonical(q0);
    if (!detail::sq_norm_safe(dot(q, q))) {
        const T m = max_abs(q.xyzw());
        if (m > T(0)) q = q / m;
    }
    const T v[3] = {q.x, q.y, q.z};
    // quaternion of M: (x', y', z', w) = (q_i, q_j, s q_k, w)
    const T x = v[f.i], y = v[f.j], z = static_cast<T>(f.s) * v[f.k], w = q.w;
    const T tol = threshold_eps * detail::limits<T>::epsilon();
    if (f.proper) {
        // Rx(a) Ry(b) Rx(c): w = cB cos(A+C), x = cB sin(A+C), y = sB cos(A-C), z = sB sin(A-C)
        // with A, B, C the half angles.
        const T hc = std::hypot(w, x), hs = std::hypot(y, z);
        const T b = T(2) * detail::atan2_by_atan(hs, hc);
        const T n = std::hypot(hc, hs);
        const T lock_measure = n > T(0) ? T(2) * (hc / n) * (hs / n) : T(0);  // |sin b| = 2 |cB sB|
        const bool lock = lock_measure <= tol;
        // a = (A+C) + (A-C) and c = (A+C) - (A-C) as the arguments of the products
        // (w + i x)(y + i z) and (w + i x) conj(y + i z): one atan2 each, already in [-pi, pi].
        T a, c;
        if (!lock) {
            a = detail::atan2_by_atan(w * z + x * y, w * y - x * z);
            c = detail::atan2_by_atan(x * y - w * z, w * y + x * z);
        } else if (hs <= hc) {  // b ~ 0: R = Rx(a + c); c = 2 (A+C) = arg((w + i x)^2)
            a = T(0);
            c = detail::atan2_by_atan(T(2) * w * x, (w - x) * (w + x));
        } else {  // b ~ pi: R = Rx(a - c) Ry(pi); c = -2 (A-C) = arg(conj(y + i z)^2)
            a = T(0);
            c = detail::atan2_by_atan(T(-2) * y * z, (y - z) * (y + z));
        }
        return detail::finish(f, detail::wrap_pi(a), b, detail::wrap_pi(c), lock_measure, lock);
    }
    // Rx(a) Ry(b) Rz(c): with B' = B + pi/4, (y + w, x + z) = sqrt2 sin B' (cos(A+C), sin(A+C)) and
    // (w - y, x - z) = sqrt2 cos B' (cos(A-C), sin(A-C)).
    const T p0 = y + w, p1 = x + z, m0 = w - y, m1 = x - z;
    const T hp = std::hypot(p0, p1), hm = std::hypot(m0, m1);
    const T n = std::hypot(hp, hm);
    const T b = n > T(0) ? T(2) * detail::atan2_by_atan(hp, hm) - half_pi_v<T> : T(0);  // the zero quaternion gives 0
    // cos b = sin(2 B') = 2 sin B' cos B'
    const T lock_measure = n > T(0) ? T(2) * (hp / n) * (hm / n) : T(0);
    const bool lock = lock_measure <= tol;
    // a and c as the arguments of (p0 + i p1)(m0 + i m1) and (p0 + i p1) conj(m0 + i m1)
    T a, c;
    if (!lock) {
        a = detail::atan2_by_atan(p0 * m1 + p1 * m0, p0 * m0 - p1 * m1);
        c = detail::atan2_by_atan(p1 * m0 - p0 * m1, p0 * m0 + p1 * m1);
    } else if (hm <= hp) {  // b ~ +pi/2: R = Rx(a + c) Ry(pi/2); c = 2 (A+C)
        a = T(0);
        c = detail::atan2_by_atan(T(2) * p0 * p1, (p0 - p1) * (p0 + p1));
    } else {  // b ~ -pi/2: R = Rx(a - c) Ry(-pi/2); c = -2 (A-C)
        a = T(0);
        c = detail::atan2_by_atan(T(-2) * m0 * m1, (m0 - m1) * (m0 + m1));
    }
    return detail::finish(f, detail::wrap_pi(a), b, detail::wrap_pi(c), lock_measure, lock);
}

/// The same rotation's angles in another order (through the quaternion).
template <class T>
[[nodiscard]] XFORM_HD inline euler_result<T> convert_euler(euler_order from, const euler_angles<T>& e, euler_order to,
                                                            type_identity_t<T> threshold_eps = 2) noexcept {
    return euler_from_quat(to, euler_to_quat(from, e), threshold_eps);
}

// ---- continuity --------------------------------------------------------------------------------------

namespace detail {
template <class T>
XFORM_HD inline T nearest_equivalent(T angle, T reference) noexcept {
    // angle + 2 pi k closest to reference
    return angle + two_pi_v<T> * std::nearbyint((reference - angle) / two_pi_v<T>);
}
template <class T>
XFORM_HD inline T sq_distance(const euler_angles<T>& a, const euler_angles<T>& b) noexcept {
    const T d0 = a.first - b.first, d1 = a.second - b.second, d2 = a.third - b.third;
    return d0 * d0 + d1 * d1 + d2 * d2;
}
template <class T>
XFORM_HD inline euler_angles<T> shift_towards(const euler_angles<T>& e, const euler_angles<T>& p) noexcept {
    return {nearest_equivalent(e.first, p.first), nearest_equivalent(e.second, p.second), nearest_equivalent(e.third, p.third)};
}
} // namespace detail

/// Among all angle triples of the same rotation in `order` (the two solutions of each order,
/// each shifted by multiples of 2 pi), the one closest to `previous` (Euclidean distance of the
/// triples): the animation-continuity extraction. At gimbal lock (as reported by extraction with
/// `threshold_eps`) every split of the locked sum or difference is valid, and the split closest
/// to `previous` is returned. Angles are not wrapped into the canonical ranges.
template <class T>
[[nodiscard]] XFORM_HD inline euler_angles<T> euler_nearest(euler_order order, const quat<T>& q, const euler_angles<T>& previous,
                                                            type_identity_t<T> threshold_eps = 2) noexcept {
    const euler_result<T> r = euler_from_quat(order, q, threshold_eps);
    const detail::frame f = detail::frame_of(order);
    euler_angles<T> e = r.angles;
    if (r.gimbal_lock) {
        // Only first + k third is determined: in the relabelled frame M = Rx(a) Ry(b) Rz(s c) locks
        // to Rx(a + s c) Ry(pi/2) at b = pi/2 and Rx(a - s c) Ry(-pi/2) at b = -pi/2; proper
        // orders lock to Rx(a + c) at b = 0 and Rx(a - c) Ry(pi) at b = pi. Reversing the
        // sequence (extrinsic) keeps k.
        const T k = f.proper ? (e.second < half_pi_v<T> ? T(1) : T(-1))
                             : static_cast<T>(f.s) * (e.second > T(0) ? T(1) : T(-1));
        // minimize (a - pa)^2 + (c - pc)^2 subject to a + k c = s (mod 2 pi)
        const T s = e.first + k * e.third;
        const T d = detail::nearest_equivalent(s, previous.first + k * previous.third) - (previous.first + k * previous.third);
        euler_angles<T> out{previous.first + d / 2, e.second, previous.third + k * d / 2};
        out.second = detail::nearest_equivalent(out.second, previous.second);
        return out;
    }
    // the other solution: (a + pi, pi - b, c + pi) for Tait-Bryan, (a + pi, -b, c + pi) for proper
    const euler_angles<T> alt = f.proper ? euler_angles<T>{e.first + pi_v<T>, -e.second, e.third + pi_v<T>}
                                         : euler_angles<T>{e.first + pi_v<T>, pi_v<T> - e.second, e.third + pi_v<T>};
    const euler_angles<T> c0 = detail::shift_towards(e, previous);
    const euler_angles<T> c1 = detail::shift_towards(alt, previous);
    return detail::sq_distance(c0, previous) <= detail::sq_distance(c1, previous) ? c0 : c1;
}

/// Makes a sequence of angle triples continuous in place: each triple after the first is replaced
/// by the equivalent triple (same rotation) nearest the one before it. `count` may be 0.
template <class T>
XFORM_HD inline void euler_unwrap(euler_order order, euler_angles<T>* angles, std::size_t count,
                                  type_identity_t<T> threshold_eps = 2) noexcept {
    for (std::size_t n = 1; n < count; ++n)
        angles[n] = euler_nearest(order, euler_to_quat(order, angles[n]), angles[n - 1], threshold_eps);
}

XFORM_NAMESPACE_END

#endif // XFORM_EULER_HPP
