// xform: inverses. General 2x2, 3x3 and 4x4 inverses by the adjugate, `try_inverse` with a
// relative singularity test, affine and rigid inverses of 4x4 transforms, inverse transpose
// and the normal matrix.
#ifndef XFORM_INVERSE_HPP
#define XFORM_INVERSE_HPP

#include <cmath>
#include <limits>
#include <optional>

#include "mat.hpp"

XFORM_NAMESPACE_BEGIN

// ---- general inverse ----------------------------------------------------------------------------

/// Inverse by the adjugate: adj(m) / det(m), fast and unscaled (forward error about cond * eps
/// for condition numbers up to about 1e3; beyond that use `try_inverse`, whose Gauss-Jordan
/// elimination stays at cond * eps). An exactly singular matrix divides by zero and gives
/// infinities and NaN (IEEE); a nearly singular one gives large, inaccurate entries. The
/// determinant is not rescaled: it over- or underflows when the entries' magnitude to the power
/// n leaves T's range (beyond about 1e+-12 for a float 3x3, 1e+-9 for a float 4x4, 1e+-100 and
/// 1e+-75 in double), where `try_inverse`, which scales, still works. NaN in gives NaN out.
template <class T>
[[nodiscard]] XFORM_HD constexpr mat2<T> inverse(const mat2<T>& m) noexcept {
    const T inv_det = T(1) / determinant(m);
    return {{m[1].y * inv_det, -m[0].y * inv_det}, {-m[1].x * inv_det, m[0].x * inv_det}};
}

/// Inverse by cross products: the rows of the inverse are (c1 x c2, c2 x c0, c0 x c1) / det.
/// Accuracy, range and singular input as for the 2x2 inverse.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat3<T> inverse(const mat3<T>& m) noexcept {
    const vec3<T> r0 = cross(m[1], m[2]);
    const vec3<T> r1 = cross(m[2], m[0]);
    const vec3<T> r2 = cross(m[0], m[1]);
    const T inv_det = T(1) / dot(m[0], r0);
    return transpose(mat3<T>(r0 * inv_det, r1 * inv_det, r2 * inv_det));
}

namespace detail {
// The adjugate of a 4x4 matrix (transpose of its cofactor matrix) and its determinant, from the
// 2x2 minors of the first two and the last two columns (Laplace expansion).
template <class T>
struct adjugate4 {
    mat4<T> adj;
    T det;
};
template <class T>
XFORM_HD constexpr adjugate4<T> adjugate(const mat4<T>& m) noexcept {
    const vec4<T>& a = m[0];
    const vec4<T>& b = m[1];
    const vec4<T>& c = m[2];
    const vec4<T>& d = m[3];
    // minors of columns (a, b): s_ij = a_i b_j - a_j b_i; of columns (c, d): t_ij likewise
    const T s01 = a.x * b.y - a.y * b.x, s02 = a.x * b.z - a.z * b.x, s03 = a.x * b.w - a.w * b.x;
    const T s12 = a.y * b.z - a.z * b.y, s13 = a.y * b.w - a.w * b.y, s23 = a.z * b.w - a.w * b.z;
    const T t01 = c.x * d.y - c.y * d.x, t02 = c.x * d.z - c.z * d.x, t03 = c.x * d.w - c.w * d.x;
    const T t12 = c.y * d.z - c.z * d.y, t13 = c.y * d.w - c.w * d.y, t23 = c.z * d.w - c.w * d.z;
    const T det = s01 * t23 - s02 * t13 + s03 * t12 + s12 * t03 - s13 * t02 + s23 * t01;
    // Rows of the adjugate are the cofactors of the columns: adj * m = det * I.
    const vec4<T> r0(b.y * t23 - b.z * t13 + b.w * t12, -(b.x * t23 - b.z * t03 + b.w * t02),
                     b.x * t13 - b.y * t03 + b.w * t01, -(b.x * t12 - b.y * t02 + b.z * t01));
    const vec4<T> r1(-(a.y * t23 - a.z * t13 + a.w * t12), a.x * t23 - a.z * t03 + a.w * t02,
                     -(a.x * t13 - a.y * t03 + a.w * t01), a.x * t12 - a.y * t02 + a.z * t01);
    const vec4<T> r2(d.y * s23 - d.z * s13 + d.w * s12, -(d.x * s23 - d.z * s03 + d.w * s02),
                     d.x * s13 - d.y * s03 + d.w * s01, -(d.x * s12 - d.y * s02 + d.z * s01));
    const vec4<T> r3(-(c.y * s23 - c.z * s13 + c.w * s12), c.x * s23 - c.z * s03 + c.w * s02,
                     -(c.x * s13 - c.y * s03 + c.w * s01), c.x * s12 - c.y * s02 + c.z * s01);
    return {mat4<T>::from_rows(r0, r1, r2, r3), det};
}

// The scalar reference of the 4x4 inverse, always compiled; the SSE kernel of
// detail/simd_mat4.hpp computes the same adjugate (tests/test_simd.cpp compares them).
template <class T>
XFORM_HD constexpr mat4<T> inverse_scalar(const mat4<T>& m) noexcept {
    const adjugate4<T> a = adjugate(m);
    return a.adj * (T(1) / a.det);
}
#if XFORM_SIMD_KERNELS
XFORM_INLINE mat4<float> inverse_simd(const mat4<float>& m) noexcept {
    mat4<float> r(uninit);
    simd::mat4_inverse(m.data(), r.data());
    return r;
}
#endif

// The scalar reference of rigid_inverse, always compiled; the SSE kernel of detail/simd_mat4.hpp
// and the NEON one of detail/simd_neon.hpp compute the same (tests/test_simd.cpp compares them).
template <class T>
XFORM_HD XFORM_INLINE constexpr mat4<T> rigid_inverse_scalar(const mat4<T>& m) noexcept {
    const mat3<T> rt = transpose(linear_part(m));
    const vec3<T> t = -(rt * m[3].xyz());
    return {vec4<T>(rt[0], 0), vec4<T>(rt[1], 0), vec4<T>(rt[2], 0), vec4<T>(t, 1)};
}
#if XFORM_SIMD_KERNELS
XFORM_INLINE mat4<float> rigid_inverse_simd(const mat4<float>& m) noexcept {
    mat4<float> r(uninit);
    simd::mat4_rigid_inverse(m.data(), r.data());
    return r;
}
#endif

// The scalar reference of affine_inverse, always compiled; the SSE kernel of detail/simd_mat4.hpp
// computes the same (tests/test_simd.cpp compares them).
template <class T>
XFORM_HD constexpr mat4<T> affine_inverse_scalar(const mat4<T>& m) noexcept {
    const mat3<T> li = inverse(linear_part(m));
    const vec3<T> t = -(li * m[3].xyz());
    return {vec4<T>(li[0], 0), vec4<T>(li[1], 0), vec4<T>(li[2], 0), vec4<T>(t, 1)};
}
#if XFORM_SIMD_X86
XFORM_INLINE mat4<float> affine_inverse_simd(const mat4<float>& m) noexcept {
    mat4<float> r(uninit);
    simd::mat4_affine_inverse(m.data(), r.data());
    return r;
}
#endif

// Frobenius norm of a matrix whose entries are at most about 1 in magnitude (no scaling needed).
template <class M>
XFORM_HD inline typename M::value_type frobenius_unscaled(const M& m) noexcept {
    typename M::value_type s = 0;
    for (int c = 0; c < M::size; ++c) s += dot(m[c], m[c]);
    return std::sqrt(s);
}

} // namespace detail

/// Inverse by the adjugate; accuracy, range and singular input as for the 2x2 inverse.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat4<T> inverse(const mat4<T>& m) noexcept {
#if XFORM_SIMD_KERNELS
    if constexpr (std::is_same_v<T, float>)
        if (!XFORM_IS_CONSTANT_EVALUATED()) return detail::inverse_simd(m);
#endif
    return detail::inverse_scalar(m);
}

namespace detail {
// Gauss-Jordan elimination with partial pivoting: x = n^-1, false when a pivot is 0 or NaN.
template <class M>
XFORM_HD inline bool gauss_jordan(M a, M& x) noexcept {
    using T = typename M::value_type;
    x = M();
    for (int k = 0; k < M::size; ++k) {
        int p = k;
        for (int r = k + 1; r < M::size; ++r)
            if (std::fabs(a[k][r]) > std::fabs(a[k][p])) p = r;
        const T piv = a[k][p];
        if (!(std::fabs(piv) > T(0))) return false;
        for (int c = 0; c < M::size; ++c) {  // swap rows k and p, then scale row k by 1 / piv
            const T ta = a[c][p], tx = x[c][p];
            a[c][p] = a[c][k];
            x[c][p] = x[c][k];
            a[c][k] = ta / piv;
            x[c][k] = tx / piv;
        }
        for (int r = 0; r < M::size; ++r) {
            if (r == k) continue;
            const T f = a[k][r];
            for (int c = 0; c < M::size; ++c) {
                a[c][r] -= f * a[c][k];
                x[c][r] -= f * x[c][k];
            }
        }
    }
    return true;
}
template <class M>
XFORM_HD inline std::optional<M> try_inverse_gj(const M& m, typename M::value_type tol_eps) noexcept {
    using T = typename M::value_type;
    const T s = max_abs(m);
    if (!(s > T(0)) || !is_finite(m)) return std::nullopt;
    M n = m;
    for (int c = 0; c < M::size; ++c) n[c] = m[c] / s;  // entries in [-1, 1]; no 1 / s overflow
    M x(uninit);
    if (!gauss_jordan(n, x)) return std::nullopt;
    // |x|_F may overflow to inf for a nearly singular n: then the test fails, as it should.
    if (!(T(1) > tol_eps * detail::limits<T>::epsilon() * frobenius_unscaled(n) * frobenius_unscaled(x)))
        return std::nullopt;
    for (int c = 0; c < M::size; ++c) x[c] = x[c] / s;
    if (!is_finite(x)) return std::nullopt;
    return x;
}
} // namespace detail

/// The inverse, or an empty optional when m is singular to working precision: when its
/// reciprocal condition number in the Frobenius norm, 1 / (|m|_F |m^-1|_F), is at most
/// tol_eps * eps, with m^-1 computed by Gauss-Jordan elimination with partial pivoting on m
/// scaled to entries in [-1, 1] (forward error about cond * eps; the adjugate is not reliable
/// here: for rank-deficient input its determinant and minors are both rounding noise). The test
/// is relative: scaling m by any power of ten changes nothing (diag(1e-30, 1e-30, 1e-30) is
/// invertible, diag(1, 1, 1e-17) is not in double). For a 4x4 affine m (last row exactly
/// (0, 0, 0, 1)) the test applies to the linear part, so a translation never makes m singular.
/// Infinite or NaN entries, the zero matrix, and an inverse that overflows give an empty optional.
template <class T>
[[nodiscard]] XFORM_HD inline std::optional<mat2<T>> try_inverse(const mat2<T>& m, type_identity_t<T> tol_eps = 16) noexcept {
    return detail::try_inverse_gj(m, tol_eps);
}
template <class T>
[[nodiscard]] XFORM_HD inline std::optional<mat3<T>> try_inverse(const mat3<T>& m, type_identity_t<T> tol_eps = 16) noexcept {
    return detail::try_inverse_gj(m, tol_eps);
}
template <class T>
[[nodiscard]] XFORM_HD inline std::optional<mat4<T>> try_inverse(const mat4<T>& m, type_identity_t<T> tol_eps = 16) noexcept {
    if (m[0].w == T(0) && m[1].w == T(0) && m[2].w == T(0) && m[3].w == T(1)) {  // affine
        const std::optional<mat3<T>> li = detail::try_inverse_gj(linear_part(m), tol_eps);
        if (!li) return std::nullopt;
        const vec3<T> t = -(*li * m[3].xyz());
        if (!is_finite(t)) return std::nullopt;
        return mat4<T>{vec4<T>((*li)[0], 0), vec4<T>((*li)[1], 0), vec4<T>((*li)[2], 0), vec4<T>(t, 1)};
    }
    return detail::try_inverse_gj(m, tol_eps);
}

// ---- structured inverses ------------------------------------------------------------------------

/// Inverse of an affine 4x4 transform [L t; 0 1]: [L^-1, -L^-1 t; 0 1]. Assumes the last row is
/// (0, 0, 0, 1) (it is not read); a singular L as for the 3x3 inverse.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat4<T> affine_inverse(const mat4<T>& m) noexcept {
#if XFORM_SIMD_X86
    if constexpr (std::is_same_v<T, float>)
        if (!XFORM_IS_CONSTANT_EVALUATED()) return detail::affine_inverse_simd(m);
#endif
    return detail::affine_inverse_scalar(m);
}

/// Inverse of a rigid 4x4 transform [R t; 0 1] with R a rotation: [R^T, -R^T t; 0 1]. Exact
/// for a rotation up to rounding; for anything else (scale, shear) it is not the inverse.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat4<T> rigid_inverse(const mat4<T>& m) noexcept {
#if XFORM_SIMD_KERNELS
    if constexpr (std::is_same_v<T, float>)
        if (!XFORM_IS_CONSTANT_EVALUATED()) return detail::rigid_inverse_simd(m);
#endif
    return detail::rigid_inverse_scalar(m);
}

/// (m^-1)^T. Singular input as for `inverse`.
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> inverse_transpose(const mat3<T>& m) noexcept {
    // (m^-1)^T has columns (c1 x c2, c2 x c0, c0 x c1) / det.
    const vec3<T> r0 = cross(m[1], m[2]);
    const T inv_det = T(1) / dot(m[0], r0);
    return {r0 * inv_det, cross(m[2], m[0]) * inv_det, cross(m[0], m[1]) * inv_det};
}
template <class T>
[[nodiscard]] XFORM_HD constexpr mat4<T> inverse_transpose(const mat4<T>& m) noexcept {
    return transpose(inverse(m));
}

/// The normal matrix of a 4x4 affine transform: the inverse transpose of its linear part, so
/// that `normal_matrix(m) * n` is perpendicular to every transformed tangent. Not normalized:
/// normalize the transformed normal if unit length matters. Singular L as for `inverse`.
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> normal_matrix(const mat4<T>& m) noexcept {
    return inverse_transpose(linear_part(m));
}

XFORM_NAMESPACE_END

#endif // XFORM_INVERSE_HPP
