// xform: the rotation core. Quaternion <-> matrix, axis-angle, the exponential map of rotation
// vectors (Rodrigues) and its log, rotation-matrix analysis, hat and vee.
//
// Accuracy (worst case over every regime, in eps of T, measured against long double; see
// docs/accuracy.md): exp to quat 4 and |1 - |q|| 2; exp to matrix entries 8, orthogonality 12
// (float up to |r| = 6.32: each component within half an ulp plus 2e-15 |r_i| of the exact
// exponential, see quat_from_rotation_vector); log 8 (rotation) and 6 (angle) for every angle in [0, pi], exactly
// pi included; matrix to quat 3; quat to matrix 4 for |q| = 1 +- 1e-3.
//
// A rotation vector r is axis times angle: theta = |r|, r_hat = r / theta.
#ifndef XFORM_ROTATION_HPP
#define XFORM_ROTATION_HPP

#include <cmath>
#include <limits>
#include <type_traits>

#include "detail/atan2.hpp"
#include "detail/sin_cos.hpp"
#include "mat.hpp"
#include "quat.hpp"

XFORM_NAMESPACE_BEGIN

/// A unit axis and an angle in radians.
template <class T>
struct axis_angle {
    vec3<T> axis;  ///< unit length
    T angle;       ///< radians
};

// ---- hat and vee -----------------------------------------------------------------------------

/// The cross-product matrix (slide 23's `(a x)`): hat(a) * v == cross(a, v). Skew-symmetric.
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> hat(const vec3<T>& a) noexcept {
    return {{T(0), a.z, -a.y}, {-a.z, T(0), a.x}, {a.y, -a.x, T(0)}};
}

/// The vector of the skew-symmetric part of m: ((m21 - m12)/2, (m02 - m20)/2, (m10 - m01)/2)
/// in row-column indices, so vee(hat(a)) == a exactly. Inverse of `hat` on skew matrices.
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> vee(const mat3<T>& m) noexcept {
    return {(m[1].z - m[2].y) * T(0.5), (m[2].x - m[0].z) * T(0.5), (m[0].y - m[1].x) * T(0.5)};
}

// ---- quaternion to matrix ----------------------------------------------------------------------


namespace detail {
// The non-reduced rotation matrix of q times s = 1 / |q|^2 (the batch kernels compute s for a
// block of quaternions at once).
template <class T>
XFORM_HD XFORM_INLINE mat3<T> mat3_from_quat_times(const quat<T>& q, T s) noexcept {
    const T xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z, ww = q.w * q.w;
    const T xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
    const T wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
    const T s2 = s + s;
    return {{((ww + xx) - (yy + zz)) * s, (xy + wz) * s2, (xz - wy) * s2},
            {(xy - wz) * s2, ((ww + yy) - (xx + zz)) * s, (yz + wx) * s2},
            {(xz + wy) * s2, (yz - wx) * s2, ((ww + zz) - (xx + yy)) * s}};
}
// The non-reduced rotation matrix of q divided by n = |q|^2.
template <class T>
XFORM_HD XFORM_INLINE mat3<T> mat3_from_quat_scaled(const quat<T>& q, T n) noexcept {
    return mat3_from_quat_times(q, T(1) / n);
}
template <class T>
XFORM_HD XFORM_COLD mat3<T> mat3_from_quat_rescaled(const quat<T>& q0) noexcept {
    const quat<T> q = normalize(q0);  // zero -> identity, NaN -> NaN, tiny/huge -> unit
    return mat3_from_quat_scaled(q, dot(q, q));
}
template <class T>
XFORM_HD XFORM_COLD quat<T> normalize_cold(const quat<T>& q) noexcept {
    return normalize(q);
}
/// to_mat3(q), scalar: the reference (always compiled; the kernel below computes the same).
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> to_mat3_scalar(const quat<T>& q) noexcept {
    const T n = dot(q, q);
    if (sq_norm_safe(n)) return mat3_from_quat_scaled(q, n);
    return mat3_from_quat_rescaled(q);
}
} // namespace detail

// Whether `to_mat3(quat<float>)` runs the 128-bit kernel below (every x86 level, GCC 12+ and
// Clang). Defined to 1 before xform is included, it compiles the kernel on other targets too
// (scripts/mca_aarch64_loops.cpp models it so on aarch64); that is honoured only where
// XFORM_VECTOR_KERNELS (config.hpp) is 1, else it is 0.
#if !defined(XFORM_SIMD_QUAT_TO_MAT3)
#if XFORM_SIMD_X86 && XFORM_VECTOR_KERNELS
#define XFORM_SIMD_QUAT_TO_MAT3 1
#else
#define XFORM_SIMD_QUAT_TO_MAT3 0
#endif
#elif XFORM_SIMD_QUAT_TO_MAT3 && !XFORM_VECTOR_KERNELS
#undef XFORM_SIMD_QUAT_TO_MAT3
#define XFORM_SIMD_QUAT_TO_MAT3 0
#endif

#if XFORM_SIMD_QUAT_TO_MAT3
namespace detail {
/// mat3_from_quat_times(q, s) on 128-bit vectors (vector extensions, no intrinsics): the squares
/// and the products (xy, xz, yz), w (z, y, x) in one multiply each, the diagonal
/// (ww + xx) - (yy + zz) and its permutations, the off-diagonal sums and differences, each
/// operation a statement of its own as the scalar path's; then 5 shuffles put the 9 entries in
/// column-major order for a 16, 16 and 4-byte store. Bitwise the scalar path under Clang, which
/// contracts neither; under GCC bitwise where nothing fuses, and within its contraction otherwise
/// (tests/test_simd.cpp).
[[nodiscard]] XFORM_INLINE mat3<float> mat3_from_quat_times_simd(const quat<float>& q, float s) noexcept {
    using v4 = float __attribute__((vector_size(16)));
    v4 u;
    __builtin_memcpy(&u, &q, sizeof u);
    const v4 sq = u * u;  // (xx, yy, zz, ww)
    const v4 ws = __builtin_shufflevector(sq, sq, 3, 3, 3, 3) + sq;  // (ww + xx, ww + yy, ww + zz, .)
    const v4 rs = __builtin_shufflevector(sq, sq, 1, 0, 0, 3) + __builtin_shufflevector(sq, sq, 2, 2, 1, 3);  // (yy + zz, xx + zz, xx + yy, .)
    const v4 a = __builtin_shufflevector(u, u, 0, 0, 1, 3) * __builtin_shufflevector(u, u, 1, 2, 2, 3);  // (xy, xz, yz, .)
    const v4 b = __builtin_shufflevector(u, u, 3, 3, 3, 3) * __builtin_shufflevector(u, u, 2, 1, 0, 3);  // (wz, wy, wx, .)
    const v4 d = ws - rs;
    const v4 p = a + b;  // (xy + wz, xz + wy, yz + wx)
    const v4 m = a - b;  // (xy - wz, xz - wy, yz - wx)
    const float s2 = s + s;
    const v4 ds = d * s, ps = p * s2, ms = m * s2;
    // Column-major: (d0, p0, m1 | m0, d1, p2 | p1, m2, d2).
    const v4 t = __builtin_shufflevector(ds, ps, 0, 4, 1, 5);  // (d0, p0, d1, p1)
    const v4 v0 = __builtin_shufflevector(t, ms, 0, 1, 5, 4);  // (d0, p0, m1, m0)
    const v4 l = __builtin_shufflevector(ds, ps, 1, 1, 6, 6);  // (d1, d1, p2, p2)
    const v4 h = __builtin_shufflevector(ps, ms, 1, 1, 6, 6);  // (p1, p1, m2, m2)
    const v4 v1 = __builtin_shufflevector(l, h, 0, 2, 4, 6);   // (d1, p2, p1, m2)
    static_assert(sizeof(mat3<float>) == 36, "mat3<float> is nine floats");
    mat3<float> r(uninit);
    unsigned char* out = static_cast<unsigned char*>(static_cast<void*>(&r));
    __builtin_memcpy(out, &v0, sizeof v0);
    __builtin_memcpy(out + 16, &v1, sizeof v1);
    r[2].z = ds[2];
    return r;
}
/// to_mat3(q) through the kernel, with the scalar function's branches: a q whose |q|^2 would
/// under- or overflow (or is 0 or NaN) is normalized first. Under Clang both paths end in the
/// kernel: where the cold path returns a matrix of its own, Clang merges the two results through a
/// stack temporary, whose 16-byte stores and 32-byte reload do not forward (5.6 against 3.8 ns a
/// conversion in one scratch run); GCC keeps the fast path's result in registers either way and
/// measured faster with the cold path apart (3.3 against 4.2).
[[nodiscard]] XFORM_INLINE mat3<float> to_mat3_simd(const quat<float>& q) noexcept {
    float n = dot(q, q);
#if defined(__clang__)
    quat<float> u = q;
    if (!sq_norm_safe(n)) {
        u = normalize_cold(q);
        n = dot(u, u);
    }
    return mat3_from_quat_times_simd(u, 1.0f / n);
#else
    if (sq_norm_safe(n)) return mat3_from_quat_times_simd(q, 1.0f / n);
    return mat3_from_quat_rescaled(q);
#endif
}
} // namespace detail
#endif

/// The rotation matrix of q, exact in its scale: the non-reduced form
/// (w^2 + x^2 - y^2 - z^2, 2(xy + wz), ...) divided by |q|^2, so a slightly non-unit q gives a
/// rotation within 4 eps, and R(q) == R(-q) exactly. The zero quaternion gives the identity (as
/// `normalize` does); a q whose |q|^2 would under- or overflow is normalized first; NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> to_mat3(const quat<T>& q) noexcept {
#if XFORM_SIMD_QUAT_TO_MAT3
    if constexpr (std::is_same_v<T, float>) return detail::to_mat3_simd(q);
#endif
    return detail::to_mat3_scalar(q);
}

/// The 4x4 homogeneous rotation of q: `to_mat3(q)` embedded, no translation.
template <class T>
[[nodiscard]] XFORM_HD inline mat4<T> to_mat4(const quat<T>& q) noexcept {
    return mat4<T>(to_mat3(q));
}

// ---- matrix to quaternion ----------------------------------------------------------------------

/// The unit quaternion of a rotation matrix by Shepperd's pivot (Shepperd 1978): the largest of
/// 4w^2 - 1 = tr, and 4x^2 - 1, 4y^2 - 1, 4z^2 - 1 on the diagonal, is computed by a square root
/// and the other three from sums and differences of the off-diagonal pairs; about 2.4 eps, no
/// loss near pi. Returns w >= 0. Assumes `r` is a rotation: a scaled, sheared or noisy matrix
/// gives a silently wrong (non-unit) result, so take its nearest rotation first. NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> to_quat(const mat3<T>& r) noexcept {
    // m_rc is row r, column c: r[c] component r.
    const T m00 = r[0].x, m11 = r[1].y, m22 = r[2].z;
    const T tr = m00 + m11 + m22;
    quat<T> q(uninit);
    if (tr >= m00 && tr >= m11 && tr >= m22) {
        const T s = std::sqrt(T(1) + tr);  // 2w
        const T k = T(0.5) / s;
        q = quat<T>::from_xyzw((r[1].z - r[2].y) * k, (r[2].x - r[0].z) * k, (r[0].y - r[1].x) * k, s * T(0.5));
    } else if (m00 >= m11 && m00 >= m22) {
        const T s = std::sqrt((T(1) + m00) - (m11 + m22));  // 2x
        const T k = T(0.5) / s;
        q = quat<T>::from_xyzw(s * T(0.5), (r[1].x + r[0].y) * k, (r[2].x + r[0].z) * k, (r[1].z - r[2].y) * k);
    } else if (m11 >= m22) {
        const T s = std::sqrt((T(1) + m11) - (m00 + m22));  // 2y
        const T k = T(0.5) / s;
        q = quat<T>::from_xyzw((r[1].x + r[0].y) * k, s * T(0.5), (r[2].y + r[1].z) * k, (r[2].x - r[0].z) * k);
    } else {
        const T s = std::sqrt((T(1) + m22) - (m00 + m11));  // 2z
        const T k = T(0.5) / s;
        q = quat<T>::from_xyzw((r[2].x + r[0].z) * k, (r[2].y + r[1].z) * k, s * T(0.5), (r[0].y - r[1].x) * k);
    }
    return q * std::copysign(T(1), q.w);  // w >= 0, branch-free (a coin toss for random input)
}

/// `to_quat` of the linear part of a 4x4 rotation (translation and last row ignored).
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> to_quat(const mat4<T>& m) noexcept {
    return to_quat(linear_part(m));
}

// ---- rotation-matrix analysis --------------------------------------------------------------------

/// True when r is a proper rotation to within tol_eps epsilons: every entry of R^T R - I is at
/// most tol_eps * eps in magnitude and det(R) > 0. NaN or infinity gives false.
template <class T>
[[nodiscard]] XFORM_HD inline bool is_rotation(const mat3<T>& r, type_identity_t<T> tol_eps = 16) noexcept {
    const T tol = tol_eps * detail::limits<T>::epsilon();
    const mat3<T> p = transpose(r) * r;
    const T e = max_abs(p - mat3<T>::identity());
    return e <= tol && determinant(r) > T(0);
}

/// Rotation angle of r in [0, pi], through the Shepperd quaternion: 2 atan2(|v|, |w|); accurate
/// near 0 and at pi, unlike acos((tr - 1) / 2). Assumes a rotation.
template <class T>
[[nodiscard]] XFORM_HD inline T rotation_angle(const mat3<T>& r) noexcept {
    return angle(to_quat(r));
}

/// The unit rotation axis of r (slide 37: the real eigenvector, r * axis == axis), oriented so
/// that the rotation is by rotation_angle(r) in [0, pi] about it. The identity has no axis and
/// gives (1, 0, 0); at exactly pi both signs are valid and the one from the Shepperd quaternion
/// is returned. Assumes a rotation.
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> rotation_axis(const mat3<T>& r) noexcept {
    return axis(to_quat(r));
}

// ---- axis-angle ---------------------------------------------------------------------------------

/// The quaternion of the rotation by `angle` radians about `unit_axis`:
/// (sin(angle/2) unit_axis, cos(angle/2)). A non-unit axis gives a non-unit quaternion (scaled by
/// |axis|); a zero axis gives (0, 0, 0, cos(angle/2)). Any angle, beyond 2 pi included.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> quat_from_axis_angle(const vec3<T>& unit_axis, type_identity_t<T> angle) noexcept {
    const detail::sin_cos_pair<T> sc = detail::sin_cos(angle * T(0.5));
    return quat<T>(unit_axis * sc.s, sc.c);
}

/// The rotation matrix by `angle` about `unit_axis` (slide 30):
/// I + sin(angle) (a x) + (1 - cos(angle)) (a x)^2, with 1 - cos = 2 sin^2(angle/2) and
/// sin = 2 sin(angle/2) cos(angle/2), so small angles keep full relative accuracy: the
/// half-angle quaternion's matrix divided by its squared norm (`to_mat3`), which keeps the
/// result orthogonal within 4 eps. A non-unit axis still gives a rotation, but by another angle
/// (2 atan2(|a| sin(angle/2), cos(angle/2))): normalize it first. A zero axis gives the identity.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> mat3_from_axis_angle(const vec3<T>& unit_axis, type_identity_t<T> angle) noexcept {
    const detail::sin_cos_pair<T> sc = detail::sin_cos(angle * T(0.5));
    return to_mat3(quat<T>(unit_axis * sc.s, sc.c));
}

/// Axis and angle of q: angle(q) in [0, pi] and axis(q) (the sign of w folded in). A rotation by
/// zero gives axis (1, 0, 0), angle 0. Right for non-unit q. NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline axis_angle<T> to_axis_angle(const quat<T>& q) noexcept {
    return {axis(q), angle(q)};
}

/// Axis and angle of a rotation matrix, through the Shepperd quaternion (robust near 0 and pi).
/// Assumes a rotation.
template <class T>
[[nodiscard]] XFORM_HD inline axis_angle<T> to_axis_angle(const mat3<T>& r) noexcept {
    return to_axis_angle(to_quat(r));
}

/// Rotates v by `angle` about `unit_axis` directly by Rodrigues' formula (slide 22):
/// v cos + (a x v) sin + a (a . v)(1 - cos), with 1 - cos = 2 sin^2(angle/2).
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> rotate_axis_angle(const vec3<T>& unit_axis, type_identity_t<T> angle,
                                                        const vec3<T>& v) noexcept {
    const T h = std::sin(angle * T(0.5));
    const T one_minus_cos = T(2) * h * h;
    const detail::sin_cos_pair<T> sc = detail::sin_cos(angle);
    return v * sc.c + cross(unit_axis, v) * sc.s + unit_axis * (dot(unit_axis, v) * one_minus_cos);
}

// ---- exponential map ------------------------------------------------------------------------------

namespace detail {
// (sin(theta/2) / theta, cos(theta/2)) for theta = |r| >= 0, without underflow: when theta/2
// underflows to 0 the first is the limit 1/2, so a denormal r gives (r/2, 1), not the identity.
template <class T>
struct half_angle {
    T k;  // sin(theta/2) / theta
    T c;  // cos(theta/2)
};
template <class T>
XFORM_HD inline half_angle<T> exp_coefficients(T theta) noexcept {
    const T h = theta * T(0.5);
    if (h == T(0)) return {T(0.5), T(1)};
    const sin_cos_pair<T> sc = sin_cos(h);
    return {sc.s / theta, sc.c};
}
// Above this angle sin(theta/2) / theta can be subnormal (sin(theta/2) of a huge argument is as
// small as about 2^-61 in double, 2^-30 in float), losing bits: there the exponential is formed
// as (r / theta) sin(theta/2) instead (`quat_from_huge_rotation_vector`). sqrt(max) rounded down
// to a power of two: 2^511 in double, 2^63 in float.
template <class T>
XFORM_HD constexpr T huge_rotation_angle() noexcept {
    if constexpr (sizeof(T) == sizeof(float)) {
        return T(0x1p63f);
    } else {
        return T(0x1p511);
    }
}
template <class T>
XFORM_HD XFORM_COLD quat<T> quat_from_huge_rotation_vector(const vec3<T>& r, T theta) noexcept {
    const T h = theta * T(0.5);
    const sin_cos_pair<T> sc = sin_cos(h);  // theta == inf: NaN
    return quat<T>((r / theta) * sc.s, sc.c);
}

// The float exponential map for theta = |r| <= 6.32 (where detail::exp_by_polynomial<T>): r
// and u = |r|^2 in double (each float square exact, the two sums rounded), the half-angle sine and
// cosine as polynomials in u (detail::half_angle_of_square, sin_cos.hpp), and every float
// component rounded once from its double value: within half an ulp plus 2e-15 |r_i| of the
// exact exponential of the float input. No square root, division or argument reduction. (The path
// for larger angles, and for double, rounds theta, the sine, the quotient and the products
// one after another.)
struct exp_coefficients_d {
    double x, y, z;  // r in double
    double u;        // |r|^2: beyond half_angle_of_square_limit, or NaN, outside this path's domain
    half_angle_d h;  // sin(theta/2) / theta and cos(theta/2), where u is in the domain
};
// Guarded (the scalar functions): outside the domain, or for NaN, the polynomials see 0 instead of
// u (a select), so that a huge finite r raises no FE_INVALID (inf - inf) on a value that is never
// used. Unguarded (the batch kernels' vectorized pass, where the select stopped GCC 12 vectorizing
// the quaternion loop: 6.5 against 1.4 ns an element): the polynomials on u whatever it is.
template <bool Guarded = true>
XFORM_HD XFORM_INLINE exp_coefficients_d exp_coefficients_of_square(const vec3<float>& r) noexcept {
    exp_coefficients_d e{};
    e.x = static_cast<double>(r.x);
    e.y = static_cast<double>(r.y);
    e.z = static_cast<double>(r.z);
    e.u = (e.x * e.x + e.y * e.y) + e.z * e.z;
    if constexpr (Guarded) {
        e.h = half_angle_of_square(e.u <= half_angle_of_square_limit ? e.u : 0.0);
    } else {
        e.h = half_angle_of_square(e.u);
    }
    return e;
}
// The exponential's quaternion from its coefficients, each component rounded once.
XFORM_HD XFORM_INLINE quat<float> exp_quat_of(const exp_coefficients_d& e) noexcept {
    return quat<float>(vec3<float>(static_cast<float>(e.x * e.h.k), static_cast<float>(e.y * e.h.k),
                                   static_cast<float>(e.z * e.h.k)),
                       static_cast<float>(e.h.c));
}
// I + a hat(r) + b hat(r)^2 in double (hat(r)^2 = r r^T - |r|^2 I), each entry rounded once:
// Rodrigues' matrix below, and the SO(3) Jacobians (so3.hpp) with their own a and b.
XFORM_HD XFORM_INLINE mat3<float> identity_plus_vector_terms(const exp_coefficients_d& e, double a, double b) noexcept {
    const double xx = e.x * e.x, yy = e.y * e.y, zz = e.z * e.z;
    const double bxy = b * (e.x * e.y), bxz = b * (e.x * e.z), byz = b * (e.y * e.z);
    const double ax = a * e.x, ay = a * e.y, az = a * e.z;
    using F = float;
    return {{F(1.0 - b * (yy + zz)), F(bxy + az), F(bxz - ay)},
            {F(bxy - az), F(1.0 - b * (xx + zz)), F(byz + ax)},
            {F(bxz + ay), F(byz - ax), F(1.0 - b * (xx + yy))}};
}
// The exponential's matrix, Rodrigues' I + A hat(r) + B hat(r)^2 with A = sin(theta) / theta =
// 2 c k and B = (1 - cos(theta)) / theta^2 = 2 k^2 (the reduced quaternion form, exact in double
// to the coefficients' error since c^2 + theta^2 k^2 = 1 there), each entry rounded once.
XFORM_HD XFORM_INLINE mat3<float> exp_mat3_of(const exp_coefficients_d& e) noexcept {
    return identity_plus_vector_terms(e, 2.0 * e.h.c * e.h.k, 2.0 * e.h.k * e.h.k);
}
} // namespace detail

namespace detail {
// The exponential map by theta = |r|, its half-angle sine and cosine (sin_cos): every T and
// every r. For float it serves the angles beyond the polynomial's domain, out of line, so that
// the polynomial path stays small enough to be inlined.
template <class T>
XFORM_HD inline quat<T> quat_from_rotation_vector_by_angle(const vec3<T>& r) noexcept {
    const T theta = length(r);
    if (theta > detail::huge_rotation_angle<T>()) return detail::quat_from_huge_rotation_vector(r, theta);
    const detail::half_angle<T> e = detail::exp_coefficients(theta);
    return quat<T>(r * e.k, e.c);
}
template <class T>
XFORM_HD inline mat3<T> mat3_from_rotation_vector_by_angle(const vec3<T>& r) noexcept {
    const T theta = length(r);
    if (theta > detail::huge_rotation_angle<T>()) {
        const quat<T> q = detail::quat_from_huge_rotation_vector(r, theta);
        return detail::mat3_from_quat_scaled(q, dot(q, q));
    }
    const detail::half_angle<T> e = detail::exp_coefficients(theta);
    const quat<T> q(r * e.k, e.c);
    return detail::mat3_from_quat_scaled(q, dot(q, q));
}
template <class T>
XFORM_HD XFORM_COLD quat<T> quat_from_large_rotation_vector(const vec3<T>& r) noexcept {
    return quat_from_rotation_vector_by_angle(r);
}
template <class T>
XFORM_HD XFORM_COLD mat3<T> mat3_from_large_rotation_vector(const vec3<T>& r) noexcept {
    return mat3_from_rotation_vector_by_angle(r);
}
} // namespace detail

/// The unit quaternion of the rotation vector r (the exponential map):
/// (sin(theta/2) / theta * r, cos(theta/2)), theta = |r|. Any theta, beyond 2 pi included.
/// - float with |r| <= 6.32 (2 pi, and the floats near it, included; host code): from |r|^2 in
///   double, without a square root, a division or a reduction (detail::half_angle_of_square), each
///   component rounded once from double: within half an ulp plus 2e-15 |r_i| (2e-15 for w) of the
///   exact exponential of the float input (in ulps, components near 0 at theta near 2 pi, and w
///   near pi, keep only the absolute 2e-15).
/// - Otherwise theta from a scaled norm, so neither denormal nor huge r under- or overflows, and
///   the half-angle sine and cosine of the rounded theta (1.1 eps up to pi).
/// r == 0 and denormal r give (r/2, 1), r/2 rounded once. |r| beyond the largest finite T, or NaN,
/// gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> quat_from_rotation_vector(const vec3<T>& r) noexcept {
    if constexpr (detail::exp_by_polynomial<T>) {
        const detail::exp_coefficients_d e = detail::exp_coefficients_of_square(r);
        if (e.u <= detail::half_angle_of_square_limit) return detail::exp_quat_of(e);
        return detail::quat_from_large_rotation_vector(r);
    } else {
        return detail::quat_from_rotation_vector_by_angle(r);
    }
}

/// The rotation matrix of the rotation vector r: Rodrigues' formula (slide 30),
/// I + (sin theta / theta) hat(r) + ((1 - cos theta) / theta^2) hat(r)^2, with
/// 1 - cos(theta) = 2 sin^2(theta/2) so that small angles keep their relative accuracy.
/// - float with |r| <= 6.32 (host code): the coefficients from |r|^2 in double as in
///   `quat_from_rotation_vector`, the matrix in double, each entry rounded once: within half an
///   ulp plus 5e-15 times the magnitudes of its terms, so orthogonal within about 1.5 eps.
/// - Otherwise through the half-angle quaternion, its matrix divided by the quaternion's squared
///   norm so that the rounding of |q| does not show as non-orthogonality (4 eps measured over
///   millions of samples, against 13 for the reduced 1 - 2(y^2 + z^2) form).
/// Same edges as `quat_from_rotation_vector` (r == 0 gives the identity, NaN gives NaN).
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> mat3_from_rotation_vector(const vec3<T>& r) noexcept {
    if constexpr (detail::exp_by_polynomial<T>) {
        const detail::exp_coefficients_d e = detail::exp_coefficients_of_square(r);
        if (e.u <= detail::half_angle_of_square_limit) return detail::exp_mat3_of(e);
        return detail::mat3_from_large_rotation_vector(r);
    } else {
        return detail::mat3_from_rotation_vector_by_angle(r);
    }
}

/// The rotation vector of q (the log map), angle in [0, pi]: with q made canonical (w >= 0, and
/// at w == 0 the first non-zero of x, y, z positive), 2 atan2(|v|, w) * v / |v|. Exact at 0 and
/// at pi, right for non-unit q; tiny angles keep full relative accuracy. The zero quaternion
/// and the identity give (0, 0, 0); NaN gives NaN (a NaN w with v == 0 included). Scale-free also
/// where |v| would overflow or be subnormal (q scaled by a power of two first); an infinite
/// component of v gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> rotation_vector(const quat<T>& q0) noexcept {
    const quat<T> q = canonical(q0);
    const detail::vec_norm_w<T> p = detail::vec_norm_w_of(q.vec(), q.w);
    if (p.n == T(0)) return q.w == q.w ? vec3<T>() : vec3<T>(q.w);  // identity or zero quaternion (+0)
    const T theta = T(2) * detail::atan2_by_atan(p.n, p.w);
    return detail::scaled_to_length(p.v, p.n, theta);  // tiny non-unit q: no overflow
}

/// The rotation vector of a rotation matrix (the log map), through the Shepperd quaternion and
/// `rotation_vector(quat)`: about 4.5 eps everywhere, exactly pi included (unlike the lecture's
/// theta / (2 sin theta) (R - R^T) with theta = acos((tr R - 1) / 2), which loses sqrt(eps) near 0
/// and fails near pi). Assumes a rotation.
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> rotation_vector(const mat3<T>& r) noexcept {
    return rotation_vector(to_quat(r));
}

XFORM_NAMESPACE_END

#endif // XFORM_ROTATION_HPP
