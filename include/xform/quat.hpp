// xform: quaternions `quat<T>`: Hamilton convention (i*j = k), stored x, y, z, w (vector part,
// then scalar: the lecture's q = (z, s)). Unit quaternions rotate actively: x' = q x q*.
//
// There is no positional four-scalar constructor, so quat is not an aggregate and never
// silently reads w-first data as x-first: use `quat::from_xyzw`, `quat::from_wxyz` or
// `quat(vec3 v, T w)`. Default construction gives the identity (0, 0, 0, 1); `quat::zero()`
// gives (0, 0, 0, 0); `quatf(xform::uninit)` leaves storage uninitialized.
#ifndef XFORM_QUAT_HPP
#define XFORM_QUAT_HPP

#include <type_traits>

#include "detail/atan2.hpp"
#include "vec.hpp"

XFORM_NAMESPACE_BEGIN

/// Quaternion w + x i + y j + z k, stored (x, y, z, w).
template <class T>
struct quat {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    T x, y, z, w;

    /// The identity rotation (0, 0, 0, 1).
    XFORM_HD constexpr quat() noexcept : x(0), y(0), z(0), w(1) {}
    XFORM_HD explicit quat(uninit_t) noexcept {}  // NOLINT: uninitialized on purpose
    /// From the vector part v = (x, y, z) and the scalar part w.
    XFORM_HD constexpr quat(const vec3<T>& v, T w_) noexcept : x(v.x), y(v.y), z(v.z), w(w_) {}
    template <class U>
    XFORM_HD explicit constexpr quat(const quat<U>& q) noexcept
        : x(static_cast<T>(q.x)), y(static_cast<T>(q.y)), z(static_cast<T>(q.z)), w(static_cast<T>(q.w)) {}

    /// From components in storage order x, y, z, w (as GLM's storage, Eigen's coeffs()).
    [[nodiscard]] XFORM_HD static constexpr quat from_xyzw(T x_, T y_, T z_, T w_) noexcept { return quat(vec3<T>(x_, y_, z_), w_); }
    /// From components scalar first: w, x, y, z (as GLM's constructor, Eigen's constructor, SciPy's scalar_first).
    [[nodiscard]] XFORM_HD static constexpr quat from_wxyz(T w_, T x_, T y_, T z_) noexcept { return quat(vec3<T>(x_, y_, z_), w_); }
    [[nodiscard]] XFORM_HD static constexpr quat identity() noexcept { return {}; }
    [[nodiscard]] XFORM_HD static constexpr quat zero() noexcept { return quat(vec3<T>(), T(0)); }
    /// The pure quaternion (v, 0): a vector as a quaternion.
    [[nodiscard]] XFORM_HD static constexpr quat pure(const vec3<T>& v) noexcept { return quat(v, T(0)); }

    /// The vector (imaginary) part (x, y, z).
    [[nodiscard]] XFORM_HD constexpr vec3<T> vec() const noexcept { return {x, y, z}; }
    /// Components in storage order as a vec4 (x, y, z, w).
    [[nodiscard]] XFORM_HD constexpr vec4<T> xyzw() const noexcept { return {x, y, z, w}; }
    [[nodiscard]] XFORM_HD T* data() noexcept { return &x; }
    [[nodiscard]] XFORM_HD const T* data() const noexcept { return &x; }
};

using quatf = quat<float>;
using quatd = quat<double>;

// ---- linear-space arithmetic ----------------------------------------------------------------

template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr quat<T> operator+(const quat<T>& a, const quat<T>& b) noexcept { return quat<T>(a.vec() + b.vec(), a.w + b.w); }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr quat<T> operator-(const quat<T>& a, const quat<T>& b) noexcept { return quat<T>(a.vec() - b.vec(), a.w - b.w); }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr quat<T> operator-(const quat<T>& a) noexcept { return quat<T>(-a.vec(), -a.w); }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr quat<T> operator*(const quat<T>& a, type_identity_t<T> s) noexcept { return quat<T>(a.vec() * s, a.w * s); }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr quat<T> operator*(type_identity_t<T> s, const quat<T>& a) noexcept { return a * s; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr quat<T> operator/(const quat<T>& a, type_identity_t<T> s) noexcept { return quat<T>(a.vec() / s, a.w / s); }

/// Exact component-wise equality (IEEE). q and -q are different quaternions but the same
/// rotation: see `same_rotation`.
template <class T>
[[nodiscard]] XFORM_HD constexpr bool operator==(const quat<T>& a, const quat<T>& b) noexcept {
    return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}
template <class T>
[[nodiscard]] XFORM_HD constexpr bool operator!=(const quat<T>& a, const quat<T>& b) noexcept { return !(a == b); }

// ---- algebra ----------------------------------------------------------------------------------

// Whether `quat<float> * quat<float>` runs the 128-bit kernel below: with Clang at the x86 SIMD
// levels, which leaves the scalar product scalar (2.3 ns against GCC's packed 1.06 in the same
// benchmark); GCC packs the scalar product itself there. On aarch64 with both compilers: GCC 12
// and Clang 16 pack the scalar product with tbl shuffles and moves, where the kernel takes
// 1.6-7.7x fewer llvm-mca cycles on the neoverse-n2, cortex-a57 and apple-a14 models
// (docs/performance.md, "aarch64").
#if (XFORM_SIMD_X86 && defined(__clang__)) || XFORM_SIMD_NEON
#define XFORM_SIMD_QUAT_PRODUCT 1
#else
#define XFORM_SIMD_QUAT_PRODUCT 0
#endif

namespace detail {
/// The Hamilton product, scalar: the reference (always compiled).
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr quat<T> mul_scalar(const quat<T>& a, const quat<T>& b) noexcept {
    return quat<T>::from_xyzw(a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,  //
                              a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,  //
                              a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,  //
                              a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);
}
#if XFORM_SIMD_QUAT_PRODUCT
/// The same product on one 128-bit vector (Clang's vector extensions, no intrinsics): a.x times
/// b permuted (w, z, y, x) with the signs of the scalar terms, then a.w b, a.y and a.z times their
/// permutations added in the scalar path's order. Clang contracts `p * q + r` within one
/// expression, as it contracts the scalar form (the first product fused with the second as its
/// addend, then each further product): bitwise the scalar path's result, fused or not. GCC
/// (aarch64) contracts its packed scalar product otherwise: there the two agree within 1 eps of
/// sum |a_i b_j| (tests/test_simd.cpp).
[[nodiscard]] XFORM_INLINE quat<float> mul_simd(const quat<float>& a, const quat<float>& b) noexcept {
    using v4 = float __attribute__((vector_size(16)));
    using v4u = unsigned __attribute__((vector_size(16)));
    constexpr unsigned m = 0x80000000u;  // the sign bit: xor negates exactly
    v4 av, bv;
    static_assert(sizeof(quat<float>) == sizeof(v4), "quat<float> is four floats");
    __builtin_memcpy(&av, &a, sizeof av);
    __builtin_memcpy(&bv, &b, sizeof bv);
    const v4 b1 = reinterpret_cast<v4>(reinterpret_cast<v4u>(__builtin_shufflevector(bv, bv, 3, 2, 1, 0)) ^ v4u{0, m, 0, m});
    const v4 b2 = reinterpret_cast<v4>(reinterpret_cast<v4u>(__builtin_shufflevector(bv, bv, 2, 3, 0, 1)) ^ v4u{0, 0, m, m});
    const v4 b3 = reinterpret_cast<v4>(reinterpret_cast<v4u>(__builtin_shufflevector(bv, bv, 1, 0, 3, 2)) ^ v4u{m, 0, 0, m});
    const v4 ax = __builtin_shufflevector(av, av, 0, 0, 0, 0), ay = __builtin_shufflevector(av, av, 1, 1, 1, 1);
    const v4 az = __builtin_shufflevector(av, av, 2, 2, 2, 2), aw = __builtin_shufflevector(av, av, 3, 3, 3, 3);
    const v4 t = ax * b1;           // (x bw, -x bz, x by, -x bx)
    v4 r = aw * bv + t;             // w b + that
    r = ay * b2 + r;                // + (y bz, y bw, -y bx, -y by)
    r = az * b3 + r;                // + (-z by, z bx, z bw, -z bz)
    quat<float> q(uninit);
    __builtin_memcpy(static_cast<void*>(&q), &r, sizeof q);
    return q;
}
#endif
} // namespace detail

/// Hamilton product: (a.w b.v + b.w a.v + a.v x b.v, a.w b.w - a.v . b.v); i*j = k.
/// For unit quaternions `a * b` is the rotation that applies b first, then a.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr quat<T> operator*(const quat<T>& a, const quat<T>& b) noexcept {
#if XFORM_SIMD_QUAT_PRODUCT
    if constexpr (std::is_same_v<T, float>)
        if (!XFORM_IS_CONSTANT_EVALUATED()) return detail::mul_simd(a, b);
#endif
    return detail::mul_scalar(a, b);
}
template <class T>
XFORM_HD constexpr quat<T>& operator*=(quat<T>& a, const quat<T>& b) noexcept { return a = a * b; }

/// Conjugate (-v, w); the inverse rotation for a unit quaternion.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr quat<T> conjugate(const quat<T>& q) noexcept { return quat<T>(-q.vec(), q.w); }

/// Four-dimensional dot product.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr T dot(const quat<T>& a, const quat<T>& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }

/// |q|^2 = x^2 + y^2 + z^2 + w^2 (the "norm" of some texts; see `norm` for |q|).
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr T norm_squared(const quat<T>& q) noexcept { return dot(q, q); }

/// |q|, accurate for every finite q (scaled when the square would under- or overflow).
template <class T>
[[nodiscard]] XFORM_HD inline T norm(const quat<T>& q) noexcept { return length(q.xyzw()); }

namespace detail {
// The rare paths of `normalize` and `inverse`: |q|^2 under- or overflows, or q is zero or NaN.
template <class T>
XFORM_HD XFORM_COLD quat<T> normalize_rescaled(const quat<T>& q) noexcept {
    if (q.x == T(0) && q.y == T(0) && q.z == T(0) && q.w == T(0)) return quat<T>();
    const vec4<T> n = normalize(q.xyzw());
    if (n.x == T(0) && n.y == T(0) && n.z == T(0) && n.w == T(0)) return quat<T>();
    return quat<T>::from_xyzw(n.x, n.y, n.z, n.w);
}
template <class T>
XFORM_HD XFORM_COLD quat<T> inverse_rescaled(const quat<T>& q) noexcept {
    const T m = max_abs(q.xyzw());
    if (m == T(0)) return quat<T>::zero();
    if (!(m <= detail::limits<T>::max())) {  // NaN or inf: NaN
        const quat<T> s = q / m;
        return conjugate(s) / (dot(s, s) * m);
    }
    // 1/q = 2^-e * 1/(q 2^-e), the scalings exact (ldexp: no reciprocal of a tiny m to overflow,
    // no product of a huge one to overflow where the inverse itself is subnormal).
    int e = 0;
    static_cast<void>(std::frexp(m, &e));
    const quat<T> s = quat<T>::from_xyzw(std::ldexp(q.x, -e), std::ldexp(q.y, -e), std::ldexp(q.z, -e), std::ldexp(q.w, -e));
    const quat<T> r = conjugate(s) / dot(s, s);
    return quat<T>::from_xyzw(std::ldexp(r.x, -e), std::ldexp(r.y, -e), std::ldexp(r.z, -e), std::ldexp(r.w, -e));
}
} // namespace detail

/// q / |q|. The zero quaternion gives the identity (a documented fallback, as a rotation it is
/// the only defined choice); NaN in gives NaN; an infinite component gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> normalize(const quat<T>& q) noexcept {
    const T d = dot(q, q);
    if (detail::sq_norm_safe(d)) return q * (T(1) / std::sqrt(d));
    return detail::normalize_rescaled(q);
}

/// Multiplicative inverse conj(q) / |q|^2; equals the conjugate for unit q. Accurate wherever
/// the inverse is representable: a q whose |q|^2 would under- or overflow is scaled by a power
/// of two first (subnormal inverses of huge q included). The zero quaternion (no inverse) gives
/// the zero quaternion; NaN in gives NaN; an infinite component gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> inverse(const quat<T>& q) noexcept {
    const T d = dot(q, q);
    if (detail::sq_norm_safe(d)) return conjugate(q) / d;
    return detail::inverse_rescaled(q);
}

// Whether `rotate(quat<float>, vec3<float>)` runs the 128-bit kernel below (x86 SIMD levels, GCC
// 12+ and Clang). Defined to 1 before xform is included, it compiles the kernel on other targets
// too (scripts/mca_aarch64_loops.cpp models it so on aarch64); that is honoured only where
// XFORM_VECTOR_KERNELS (config.hpp) is 1, else it is 0.
#if !defined(XFORM_SIMD_QUAT_ROTATE)
#if XFORM_SIMD_X86 && XFORM_VECTOR_KERNELS
#define XFORM_SIMD_QUAT_ROTATE 1
#else
#define XFORM_SIMD_QUAT_ROTATE 0
#endif
#elif XFORM_SIMD_QUAT_ROTATE && !XFORM_VECTOR_KERNELS
#undef XFORM_SIMD_QUAT_ROTATE
#define XFORM_SIMD_QUAT_ROTATE 0
#endif

namespace detail {
/// rotate(q, v), scalar: the reference (always compiled).
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> rotate_scalar(const quat<T>& q, const vec3<T>& v) noexcept {
    const vec3<T> u = q.vec();
    const vec3<T> t = cross(u, v) * T(2);
    return v + t * q.w + cross(u, t);
}
#if XFORM_SIMD_QUAT_ROTATE
/// The same on 128-bit vectors (vector extensions, no intrinsics): each cross product as
/// u.yzx v.zxy - u.zxy v.yzx in one expression (contracted as the scalar cross is), the other
/// operations in statements of their own (the scalar path's separate operator calls, which Clang
/// does not contract across): bitwise the scalar path under Clang, fused or not; under GCC
/// bitwise where nothing fuses, within its contraction otherwise (tests/test_simd.cpp). v is read
/// as 8 bytes and 4, and written back so (a 12-byte copy into the vector went through the stack
/// with GCC 12: 13.8 ns a rotation against 2.7 for the scalar code; this form 1.5).
[[nodiscard]] XFORM_INLINE vec3<float> rotate_simd(const quat<float>& q, const vec3<float>& v) noexcept {
    using v4 = float __attribute__((vector_size(16)));
    using v2d = double __attribute__((vector_size(16)));
    v4 u;
    __builtin_memcpy(&u, &q, sizeof u);
    double xy;
    __builtin_memcpy(&xy, &v, sizeof xy);  // the bytes of v.x and v.y
    const v2d lo = {xy, 0.0};
    const v4 zv = {v.z, 0.0f, 0.0f, 0.0f};
    const v4 p = __builtin_shufflevector(reinterpret_cast<v4>(lo), zv, 0, 1, 4, 5);  // (x, y, z, 0)
    const v4 u_yzx = __builtin_shufflevector(u, u, 1, 2, 0, 3), u_zxy = __builtin_shufflevector(u, u, 2, 0, 1, 3);
    const v4 w = __builtin_shufflevector(u, u, 3, 3, 3, 3);
    const v4 c = u_yzx * __builtin_shufflevector(p, p, 2, 0, 1, 3) - u_zxy * __builtin_shufflevector(p, p, 1, 2, 0, 3);
    const v4 t = c * 2.0f;
    const v4 tw = t * w;
    const v4 s = p + tw;
    const v4 d = u_yzx * __builtin_shufflevector(t, t, 2, 0, 1, 3) - u_zxy * __builtin_shufflevector(t, t, 1, 2, 0, 3);
    const v4 r = s + d;
    vec3<float> out(uninit);
    const double rxy = reinterpret_cast<v2d>(r)[0];
    __builtin_memcpy(static_cast<void*>(&out), &rxy, sizeof rxy);  // out.x and out.y
    out.z = r[2];
    return out;
}
#endif
} // namespace detail

/// Rotates v by the unit quaternion q: q (v, 0) q*, computed as t = 2 q.v x v,
/// v' = v + w t + q.v x t (15 multiplies). For non-unit q the result is not scaled by |q|^2
/// as the sandwich would be, but is not a rotation either: normalize q first.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> rotate(const quat<T>& q, const vec3<T>& v) noexcept {
#if XFORM_SIMD_QUAT_ROTATE
    if constexpr (std::is_same_v<T, float>)
        if (!XFORM_IS_CONSTANT_EVALUATED()) return detail::rotate_simd(q, v);
#endif
    return detail::rotate_scalar(q, v);
}
/// The group action: `q * v` rotates v by the unit quaternion q (same as `rotate(q, v)`).
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> operator*(const quat<T>& q, const vec3<T>& v) noexcept { return rotate(q, v); }

// ---- double cover -----------------------------------------------------------------------------

/// The representative of {q, -q} with w > 0; where w == 0 (either sign) the first non-zero of
/// x, y, z is positive and w is +0. The zero quaternion stays zero (signs cleared); NaN stays NaN.
template <class T>
[[nodiscard]] XFORM_HD constexpr quat<T> canonical(const quat<T>& q) noexcept {
    if (q.w > T(0)) return q;
    if (q.w < T(0)) return -q;
    if (q.w != q.w) return q;  // NaN
    const T s = q.x != T(0) ? q.x : (q.y != T(0) ? q.y : q.z);
    const quat<T> r = (s < T(0)) ? -q : q;
    return quat<T>(r.vec() + vec3<T>(), T(0));  // + 0 turns -0 into +0
}

namespace detail {
// |v| and w of q, or of q scaled by a power of two (exact, so the ratio, and the angle, is that of
// q) where |v| overflows (components near the largest T) or is subnormal (its bits rounded
// away): then the largest of |x|, |y|, |z|, |w| is brought into [1/2, 1). (Not the largest of
// v alone: a subnormal v beside w = 1 is a subnormal angle, whose spacing is all the precision
// there is, and scaling w up would overflow it.) Zero, NaN and infinite parts are left as they are.
template <class T>
struct vec_norm_w {
    vec3<T> v;
    T n;  // |v|
    T w;
};
template <class T>
XFORM_HD XFORM_COLD vec_norm_w<T> vec_norm_w_rescaled(const vec3<T>& v, T n, T w) noexcept {
    const T m = detail::max_nan(max_abs(v), std::fabs(w));
    if (!(m > T(0)) || m > detail::limits<T>::max()) return {v, n, w};
    int e = 0;
    static_cast<void>(std::frexp(m, &e));
    // A subnormal v beside |w| >= 1/2 is a subnormal angle: scaling down would round v's bits away.
    if (e > 0 && !(n > detail::limits<T>::max())) return {v, n, w};
    const vec3<T> s(std::ldexp(v.x, -e), std::ldexp(v.y, -e), std::ldexp(v.z, -e));
    return {s, length(s), std::ldexp(w, -e)};
}
template <class T>
XFORM_HD inline vec_norm_w<T> vec_norm_w_of(const vec3<T>& v, T w) noexcept {
    const T n = length(v);
    if ((n >= detail::limits<T>::min() && n <= detail::limits<T>::max()) || n == T(0)) return {v, n, w};
    return vec_norm_w_rescaled(v, n, w);  // subnormal or overflowed |v|, or NaN
}
} // namespace detail

/// Rotation angle of q in [0, pi]: 2 atan2(|v|, |w|). Right for non-unit q (scale-free, also
/// where |v| would overflow or be subnormal) and accurate near 0 and pi, unlike 2 acos(w). The
/// zero quaternion gives 0; NaN gives NaN; an infinite component gives the limit (pi for an
/// infinite v and finite w, 0 for an infinite w and finite v, pi/2 for both).
template <class T>
[[nodiscard]] XFORM_HD inline T angle(const quat<T>& q) noexcept {
    const detail::vec_norm_w<T> p = detail::vec_norm_w_of(q.vec(), q.w);
    return T(2) * detail::atan2_by_atan(p.n, std::fabs(p.w));
}

/// Unit rotation axis v / |v| with the sign of w folded in, so that angle(q) in [0, pi] and
/// axis(q) describe the same rotation; accurate for every finite non-zero v (`normalize`:
/// subnormal and huge v included). A rotation by 0 (v == 0) has no axis: gives (1, 0, 0).
/// NaN gives NaN, and so does an infinite component of v.
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> axis(const quat<T>& q) noexcept {
    if (q.w != q.w) return vec3<T>(q.w);  // NaN w: NaN axis (the sign to fold is unknown)
    const vec3<T> v = q.w < T(0) ? -q.vec() : q.vec();
    if (v.x == T(0) && v.y == T(0) && v.z == T(0)) return vec3<T>::unit_x();
    return normalize(v);
}

/// Angle in [0, pi] of the rotation taking a to b: angle(conj(a) * b). Sign-safe (q and -q are
/// the same rotation) and scale-free.
template <class T>
[[nodiscard]] XFORM_HD inline T angular_distance(const quat<T>& a, const quat<T>& b) noexcept {
    return angle(conjugate(a) * b);
}

/// True when a and b are the same rotation (up to sign and scale) within tol_eps * eps radians.
/// NaN gives false.
template <class T>
[[nodiscard]] XFORM_HD inline bool same_rotation(const quat<T>& a, const quat<T>& b, type_identity_t<T> tol_eps = 4) noexcept {
    return angular_distance(a, b) <= tol_eps * detail::limits<T>::epsilon();
}

/// Component-wise approximate equality (no sign folding), tolerance in units of epsilon as
/// for vectors.
template <class T>
[[nodiscard]] XFORM_HD constexpr bool approx_equal(const quat<T>& a, const quat<T>& b, type_identity_t<T> tol_eps = 4) noexcept {
    return approx_equal(a.xyzw(), b.xyzw(), tol_eps);
}

/// True when every component is finite.
template <class T>
[[nodiscard]] XFORM_HD inline bool is_finite(const quat<T>& q) noexcept { return is_finite(q.xyzw()); }

XFORM_NAMESPACE_END

#endif // XFORM_QUAT_HPP
