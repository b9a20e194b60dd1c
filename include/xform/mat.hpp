// xform: square matrices `mat2<T>`, `mat3<T>`, `mat4<T>`, column-major.
//
// `m[c]` is column c (as in GLM and OpenGL) and `m[c][r]` the element in row r, column c;
// `m.at(r, c)` reads the same element in math order. Columns are the images of the basis
// vectors: `m * vec3::unit_x() == m[0]`. Vectors are columns, `m * v`, and `a * b` applies `b`
// first. Default construction gives the identity; `mat4f(xform::uninit)` leaves storage
// uninitialized. Layout: N columns of vecN, no padding (mat4<float> is 64 bytes).
#ifndef XFORM_MAT_HPP
#define XFORM_MAT_HPP

#include "vec.hpp"
#include "detail/simd_mat4.hpp"
#include "detail/simd_neon.hpp"

XFORM_NAMESPACE_BEGIN

/// 2x2 matrix: two columns of vec2.
template <class T>
struct mat2 {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    using col_type = vec2<T>;
    static constexpr int size = 2;
    col_type cols[2];

    XFORM_HD constexpr mat2() noexcept : cols{{1, 0}, {0, 1}} {}
    XFORM_HD explicit mat2(uninit_t) noexcept : cols{col_type(uninit), col_type(uninit)} {}
    /// From columns.
    XFORM_HD constexpr mat2(const col_type& c0, const col_type& c1) noexcept : cols{c0, c1} {}
    template <class U>
    XFORM_HD explicit constexpr mat2(const mat2<U>& m) noexcept : cols{col_type(m[0]), col_type(m[1])} {}

    [[nodiscard]] XFORM_HD static constexpr mat2 identity() noexcept { return {}; }
    [[nodiscard]] XFORM_HD static constexpr mat2 zero() noexcept { return {col_type(), col_type()}; }
    [[nodiscard]] XFORM_HD static constexpr mat2 diagonal(const col_type& d) noexcept { return {{d.x, 0}, {0, d.y}}; }
    [[nodiscard]] XFORM_HD static constexpr mat2 from_columns(const col_type& c0, const col_type& c1) noexcept { return {c0, c1}; }
    [[nodiscard]] XFORM_HD static constexpr mat2 from_rows(const col_type& r0, const col_type& r1) noexcept {
        return {{r0.x, r1.x}, {r0.y, r1.y}};
    }

    /// Column c in [0, 2); out of range is a precondition failure (asserted in debug).
    [[nodiscard]] XFORM_HD constexpr col_type& operator[](int c) noexcept {
        XFORM_ASSERT(c >= 0 && c < 2, "mat2 column out of range");
        return cols[(XFORM_ASSERTS_ENABLED && (c < 0 || c >= 2)) ? 0 : c];  // a returning handler stays in bounds
    }
    [[nodiscard]] XFORM_HD constexpr const col_type& operator[](int c) const noexcept {
        XFORM_ASSERT(c >= 0 && c < 2, "mat2 column out of range");
        return cols[(XFORM_ASSERTS_ENABLED && (c < 0 || c >= 2)) ? 0 : c];  // a returning handler stays in bounds
    }
    /// Element in row r, column c.
    [[nodiscard]] XFORM_HD constexpr T at(int r, int c) const noexcept { return (*this)[c][r]; }
    [[nodiscard]] XFORM_HD constexpr col_type row(int r) const noexcept { return {cols[0][r], cols[1][r]}; }
    [[nodiscard]] XFORM_HD T* data() noexcept { return cols[0].data(); }
    [[nodiscard]] XFORM_HD const T* data() const noexcept { return cols[0].data(); }
};

/// 3x3 matrix: three columns of vec3. A 3D linear map (rotation, scale) or, where a function
/// says so by name (`xform::h2d`), a 2D homogeneous transform.
template <class T>
struct mat3 {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    using col_type = vec3<T>;
    static constexpr int size = 3;
    col_type cols[3];

    XFORM_HD constexpr mat3() noexcept : cols{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}} {}
    XFORM_HD explicit mat3(uninit_t) noexcept : cols{col_type(uninit), col_type(uninit), col_type(uninit)} {}
    XFORM_HD constexpr mat3(const col_type& c0, const col_type& c1, const col_type& c2) noexcept : cols{c0, c1, c2} {}
    template <class U>
    XFORM_HD explicit constexpr mat3(const mat3<U>& m) noexcept : cols{col_type(m[0]), col_type(m[1]), col_type(m[2])} {}

    [[nodiscard]] XFORM_HD static constexpr mat3 identity() noexcept { return {}; }
    [[nodiscard]] XFORM_HD static constexpr mat3 zero() noexcept { return {col_type(), col_type(), col_type()}; }
    [[nodiscard]] XFORM_HD static constexpr mat3 diagonal(const col_type& d) noexcept { return {{d.x, 0, 0}, {0, d.y, 0}, {0, 0, d.z}}; }
    [[nodiscard]] XFORM_HD static constexpr mat3 from_columns(const col_type& c0, const col_type& c1, const col_type& c2) noexcept {
        return {c0, c1, c2};
    }
    [[nodiscard]] XFORM_HD static constexpr mat3 from_rows(const col_type& r0, const col_type& r1, const col_type& r2) noexcept {
        return {{r0.x, r1.x, r2.x}, {r0.y, r1.y, r2.y}, {r0.z, r1.z, r2.z}};
    }

    [[nodiscard]] XFORM_HD constexpr col_type& operator[](int c) noexcept {
        XFORM_ASSERT(c >= 0 && c < 3, "mat3 column out of range");
        return cols[(XFORM_ASSERTS_ENABLED && (c < 0 || c >= 3)) ? 0 : c];  // a returning handler stays in bounds
    }
    [[nodiscard]] XFORM_HD constexpr const col_type& operator[](int c) const noexcept {
        XFORM_ASSERT(c >= 0 && c < 3, "mat3 column out of range");
        return cols[(XFORM_ASSERTS_ENABLED && (c < 0 || c >= 3)) ? 0 : c];  // a returning handler stays in bounds
    }
    [[nodiscard]] XFORM_HD constexpr T at(int r, int c) const noexcept { return (*this)[c][r]; }
    [[nodiscard]] XFORM_HD constexpr col_type row(int r) const noexcept { return {cols[0][r], cols[1][r], cols[2][r]}; }
    [[nodiscard]] XFORM_HD T* data() noexcept { return cols[0].data(); }
    [[nodiscard]] XFORM_HD const T* data() const noexcept { return cols[0].data(); }
};

/// 4x4 matrix: four columns of vec4; a 3D homogeneous transform.
template <class T>
struct mat4 {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    using col_type = vec4<T>;
    static constexpr int size = 4;
    col_type cols[4];

    XFORM_HD constexpr mat4() noexcept : cols{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}} {}
    XFORM_HD explicit mat4(uninit_t) noexcept
        : cols{col_type(uninit), col_type(uninit), col_type(uninit), col_type(uninit)} {}
    XFORM_HD constexpr mat4(const col_type& c0, const col_type& c1, const col_type& c2, const col_type& c3) noexcept
        : cols{c0, c1, c2, c3} {}
    template <class U>
    XFORM_HD explicit constexpr mat4(const mat4<U>& m) noexcept
        : cols{col_type(m[0]), col_type(m[1]), col_type(m[2]), col_type(m[3])} {}
    /// Embeds a 3x3 linear map: upper-left block m, last row and column (0, 0, 0, 1).
    XFORM_HD explicit constexpr mat4(const mat3<T>& m) noexcept
        : cols{col_type(m[0], 0), col_type(m[1], 0), col_type(m[2], 0), col_type(0, 0, 0, 1)} {}

    [[nodiscard]] XFORM_HD static constexpr mat4 identity() noexcept { return {}; }
    [[nodiscard]] XFORM_HD static constexpr mat4 zero() noexcept { return {col_type(), col_type(), col_type(), col_type()}; }
    [[nodiscard]] XFORM_HD static constexpr mat4 diagonal(const col_type& d) noexcept {
        return {{d.x, 0, 0, 0}, {0, d.y, 0, 0}, {0, 0, d.z, 0}, {0, 0, 0, d.w}};
    }
    [[nodiscard]] XFORM_HD static constexpr mat4 from_columns(const col_type& c0, const col_type& c1, const col_type& c2,
                                                              const col_type& c3) noexcept {
        return {c0, c1, c2, c3};
    }
    [[nodiscard]] XFORM_HD static constexpr mat4 from_rows(const col_type& r0, const col_type& r1, const col_type& r2,
                                                           const col_type& r3) noexcept {
        return {{r0.x, r1.x, r2.x, r3.x}, {r0.y, r1.y, r2.y, r3.y}, {r0.z, r1.z, r2.z, r3.z}, {r0.w, r1.w, r2.w, r3.w}};
    }

    [[nodiscard]] XFORM_HD constexpr col_type& operator[](int c) noexcept {
        XFORM_ASSERT(c >= 0 && c < 4, "mat4 column out of range");
        return cols[(XFORM_ASSERTS_ENABLED && (c < 0 || c >= 4)) ? 0 : c];  // a returning handler stays in bounds
    }
    [[nodiscard]] XFORM_HD constexpr const col_type& operator[](int c) const noexcept {
        XFORM_ASSERT(c >= 0 && c < 4, "mat4 column out of range");
        return cols[(XFORM_ASSERTS_ENABLED && (c < 0 || c >= 4)) ? 0 : c];  // a returning handler stays in bounds
    }
    [[nodiscard]] XFORM_HD constexpr T at(int r, int c) const noexcept { return (*this)[c][r]; }
    [[nodiscard]] XFORM_HD constexpr col_type row(int r) const noexcept { return {cols[0][r], cols[1][r], cols[2][r], cols[3][r]}; }
    [[nodiscard]] XFORM_HD T* data() noexcept { return cols[0].data(); }
    [[nodiscard]] XFORM_HD const T* data() const noexcept { return cols[0].data(); }
};

using mat2f = mat2<float>;
using mat2d = mat2<double>;
using mat3f = mat3<float>;
using mat3d = mat3<double>;
using mat4f = mat4<float>;
using mat4d = mat4<double>;

/// The upper-left 3x3 block of a 4x4 matrix (its linear part).
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> linear_part(const mat4<T>& m) noexcept {
    return {m[0].xyz(), m[1].xyz(), m[2].xyz()};
}

// ---- element-wise arithmetic ---------------------------------------------------------------

template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat2<T> operator+(const mat2<T>& a, const mat2<T>& b) noexcept { return {a[0] + b[0], a[1] + b[1]}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat3<T> operator+(const mat3<T>& a, const mat3<T>& b) noexcept { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat4<T> operator+(const mat4<T>& a, const mat4<T>& b) noexcept {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]};
}
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat2<T> operator-(const mat2<T>& a, const mat2<T>& b) noexcept { return {a[0] - b[0], a[1] - b[1]}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat3<T> operator-(const mat3<T>& a, const mat3<T>& b) noexcept { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat4<T> operator-(const mat4<T>& a, const mat4<T>& b) noexcept {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]};
}
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat2<T> operator-(const mat2<T>& a) noexcept { return {-a[0], -a[1]}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat3<T> operator-(const mat3<T>& a) noexcept { return {-a[0], -a[1], -a[2]}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat4<T> operator-(const mat4<T>& a) noexcept { return {-a[0], -a[1], -a[2], -a[3]}; }

template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat2<T> operator*(const mat2<T>& a, type_identity_t<T> s) noexcept { return {a[0] * s, a[1] * s}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat3<T> operator*(const mat3<T>& a, type_identity_t<T> s) noexcept { return {a[0] * s, a[1] * s, a[2] * s}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat4<T> operator*(const mat4<T>& a, type_identity_t<T> s) noexcept {
    return {a[0] * s, a[1] * s, a[2] * s, a[3] * s};
}
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat2<T> operator*(type_identity_t<T> s, const mat2<T>& a) noexcept { return a * s; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat3<T> operator*(type_identity_t<T> s, const mat3<T>& a) noexcept { return a * s; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat4<T> operator*(type_identity_t<T> s, const mat4<T>& a) noexcept { return a * s; }

/// Exact element-wise equality (IEEE).
template <class T>
[[nodiscard]] XFORM_HD constexpr bool operator==(const mat2<T>& a, const mat2<T>& b) noexcept { return a[0] == b[0] && a[1] == b[1]; }
template <class T>
[[nodiscard]] XFORM_HD constexpr bool operator==(const mat3<T>& a, const mat3<T>& b) noexcept {
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}
template <class T>
[[nodiscard]] XFORM_HD constexpr bool operator==(const mat4<T>& a, const mat4<T>& b) noexcept {
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2] && a[3] == b[3];
}
template <class T>
[[nodiscard]] XFORM_HD constexpr bool operator!=(const mat2<T>& a, const mat2<T>& b) noexcept { return !(a == b); }
template <class T>
[[nodiscard]] XFORM_HD constexpr bool operator!=(const mat3<T>& a, const mat3<T>& b) noexcept { return !(a == b); }
template <class T>
[[nodiscard]] XFORM_HD constexpr bool operator!=(const mat4<T>& a, const mat4<T>& b) noexcept { return !(a == b); }

// ---- products ------------------------------------------------------------------------------
// m * v = sum_k v[k] * m[k]: a combination of columns (broadcast form).

/// Matrix times column vector.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec2<T> operator*(const mat2<T>& m, const vec2<T>& v) noexcept { return m[0] * v.x + m[1] * v.y; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> operator*(const mat3<T>& m, const vec3<T>& v) noexcept {
    return m[0] * v.x + m[1] * v.y + m[2] * v.z;
}
namespace detail {
// The scalar references of the mat4 products, always compiled (the SIMD kernels of
// detail/simd_mat4.hpp compute the same sums in the same order; tests/test_simd.cpp compares them).
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> mul_scalar(const mat4<T>& m, const vec4<T>& v) noexcept {
    return m[0] * v.x + m[1] * v.y + m[2] * v.z + m[3] * v.w;
}
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat4<T> mul_scalar(const mat4<T>& a, const mat4<T>& b) noexcept {
    return {mul_scalar(a, b[0]), mul_scalar(a, b[1]), mul_scalar(a, b[2]), mul_scalar(a, b[3])};
}
#if XFORM_SIMD_KERNELS
[[nodiscard]] XFORM_INLINE vec4<float> mul_simd(const mat4<float>& m, const vec4<float>& v) noexcept {
    vec4<float> r(uninit);
    simd::mat4_mul_vec4(m.data(), v.data(), r.data());
    return r;
}
[[nodiscard]] XFORM_INLINE mat4<float> mul_simd(const mat4<float>& a, const mat4<float>& b) noexcept {
    mat4<float> r(uninit);
    simd::mat4_mul(a.data(), b.data(), r.data());
    return r;
}
#endif
} // namespace detail

template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> operator*(const mat4<T>& m, const vec4<T>& v) noexcept {
#if XFORM_SIMD_KERNELS
    if constexpr (std::is_same_v<T, float>)
        if (!XFORM_IS_CONSTANT_EVALUATED()) return detail::mul_simd(m, v);
#endif
    return detail::mul_scalar(m, v);
}

/// Matrix product; `a * b` applies b first.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat2<T> operator*(const mat2<T>& a, const mat2<T>& b) noexcept { return {a * b[0], a * b[1]}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat3<T> operator*(const mat3<T>& a, const mat3<T>& b) noexcept { return {a * b[0], a * b[1], a * b[2]}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat4<T> operator*(const mat4<T>& a, const mat4<T>& b) noexcept {
#if XFORM_SIMD_KERNELS && XFORM_SIMD_MAT4_PRODUCT
    if constexpr (std::is_same_v<T, float>)
        if (!XFORM_IS_CONSTANT_EVALUATED()) return detail::mul_simd(a, b);
#endif
    return detail::mul_scalar(a, b);
}
template <class T>
XFORM_HD constexpr mat2<T>& operator*=(mat2<T>& a, const mat2<T>& b) noexcept { return a = a * b; }
template <class T>
XFORM_HD constexpr mat3<T>& operator*=(mat3<T>& a, const mat3<T>& b) noexcept { return a = a * b; }
template <class T>
XFORM_HD constexpr mat4<T>& operator*=(mat4<T>& a, const mat4<T>& b) noexcept { return a = a * b; }

/// Row vector times matrix, v^T m (equals transpose(m) * v).
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> mul_transpose(const mat3<T>& m, const vec3<T>& v) noexcept {
    return {dot(m[0], v), dot(m[1], v), dot(m[2], v)};
}

// ---- transpose, trace, determinant ---------------------------------------------------------

template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat2<T> transpose(const mat2<T>& m) noexcept { return {m.row(0), m.row(1)}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat3<T> transpose(const mat3<T>& m) noexcept { return {m.row(0), m.row(1), m.row(2)}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr mat4<T> transpose(const mat4<T>& m) noexcept { return {m.row(0), m.row(1), m.row(2), m.row(3)}; }

template <class T>
[[nodiscard]] XFORM_HD constexpr T trace(const mat2<T>& m) noexcept { return m[0].x + m[1].y; }
template <class T>
[[nodiscard]] XFORM_HD constexpr T trace(const mat3<T>& m) noexcept { return m[0].x + m[1].y + m[2].z; }
template <class T>
[[nodiscard]] XFORM_HD constexpr T trace(const mat4<T>& m) noexcept { return m[0].x + m[1].y + m[2].z + m[3].w; }

/// Determinant (cofactor expansion).
template <class T>
[[nodiscard]] XFORM_HD constexpr T determinant(const mat2<T>& m) noexcept { return m[0].x * m[1].y - m[1].x * m[0].y; }
/// Determinant: the triple product c0 . (c1 x c2).
template <class T>
[[nodiscard]] XFORM_HD constexpr T determinant(const mat3<T>& m) noexcept { return dot(m[0], cross(m[1], m[2])); }
/// Determinant by 2x2 minors of the first two and the last two columns (Laplace expansion).
template <class T>
[[nodiscard]] XFORM_HD constexpr T determinant(const mat4<T>& m) noexcept {
    const T s0 = m[0].x * m[1].y - m[1].x * m[0].y;
    const T s1 = m[0].x * m[1].z - m[1].x * m[0].z;
    const T s2 = m[0].x * m[1].w - m[1].x * m[0].w;
    const T s3 = m[0].y * m[1].z - m[1].y * m[0].z;
    const T s4 = m[0].y * m[1].w - m[1].y * m[0].w;
    const T s5 = m[0].z * m[1].w - m[1].z * m[0].w;
    const T c5 = m[2].z * m[3].w - m[3].z * m[2].w;
    const T c4 = m[2].y * m[3].w - m[3].y * m[2].w;
    const T c3 = m[2].y * m[3].z - m[3].y * m[2].z;
    const T c2 = m[2].x * m[3].w - m[3].x * m[2].w;
    const T c1 = m[2].x * m[3].z - m[3].x * m[2].z;
    const T c0 = m[2].x * m[3].y - m[3].x * m[2].y;
    return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
}

// ---- comparisons ---------------------------------------------------------------------------

/// Largest absolute element (NaN if any element is NaN).
template <class T>
[[nodiscard]] XFORM_HD constexpr T max_abs(const mat2<T>& m) noexcept { return detail::max_nan(max_abs(m[0]), max_abs(m[1])); }
template <class T>
[[nodiscard]] XFORM_HD constexpr T max_abs(const mat3<T>& m) noexcept {
    return detail::max_nan(detail::max_nan(max_abs(m[0]), max_abs(m[1])), max_abs(m[2]));
}
template <class T>
[[nodiscard]] XFORM_HD constexpr T max_abs(const mat4<T>& m) noexcept {
    return detail::max_nan(detail::max_nan(max_abs(m[0]), max_abs(m[1])), detail::max_nan(max_abs(m[2]), max_abs(m[3])));
}

/// Approximate equality, tolerance in units of epsilon, as for vectors:
/// max |a_ij - b_ij| <= tol_eps * eps * max(1, max |a_ij|, max |b_ij|). NaN gives false.
template <class T>
[[nodiscard]] XFORM_HD constexpr bool approx_equal(const mat2<T>& a, const mat2<T>& b, type_identity_t<T> tol_eps = 4) noexcept {
    T d = T(0), m = T(0);
    for (int c = 0; c < 2; ++c) {
        d = detail::max_nan(d, detail::max_abs_diff(a[c], b[c]));
        m = detail::max_nan(m, detail::max_nan(detail::max_finite_abs(a[c]), detail::max_finite_abs(b[c])));
    }
    return d <= tol_eps * detail::limits<T>::epsilon() * detail::max_nan(T(1), m);
}
template <class T>
[[nodiscard]] XFORM_HD constexpr bool approx_equal(const mat3<T>& a, const mat3<T>& b, type_identity_t<T> tol_eps = 4) noexcept {
    T d = T(0), m = T(0);
    for (int c = 0; c < 3; ++c) {
        d = detail::max_nan(d, detail::max_abs_diff(a[c], b[c]));
        m = detail::max_nan(m, detail::max_nan(detail::max_finite_abs(a[c]), detail::max_finite_abs(b[c])));
    }
    return d <= tol_eps * detail::limits<T>::epsilon() * detail::max_nan(T(1), m);
}
template <class T>
[[nodiscard]] XFORM_HD constexpr bool approx_equal(const mat4<T>& a, const mat4<T>& b, type_identity_t<T> tol_eps = 4) noexcept {
    T d = T(0), m = T(0);
    for (int c = 0; c < 4; ++c) {
        d = detail::max_nan(d, detail::max_abs_diff(a[c], b[c]));
        m = detail::max_nan(m, detail::max_nan(detail::max_finite_abs(a[c]), detail::max_finite_abs(b[c])));
    }
    return d <= tol_eps * detail::limits<T>::epsilon() * detail::max_nan(T(1), m);
}

/// True when every element is finite.
template <class T>
[[nodiscard]] XFORM_HD inline bool is_finite(const mat2<T>& m) noexcept { return is_finite(m[0]) && is_finite(m[1]); }
template <class T>
[[nodiscard]] XFORM_HD inline bool is_finite(const mat3<T>& m) noexcept { return is_finite(m[0]) && is_finite(m[1]) && is_finite(m[2]); }
template <class T>
[[nodiscard]] XFORM_HD inline bool is_finite(const mat4<T>& m) noexcept {
    return is_finite(m[0]) && is_finite(m[1]) && is_finite(m[2]) && is_finite(m[3]);
}

XFORM_NAMESPACE_END

#endif // XFORM_MAT_HPP
