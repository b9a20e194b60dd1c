// xform: vectors. `vec2<T>`, `vec3<T>`, `vec4<T>` for T in {float, double}.
//
// Layout is part of the contract: trivially copyable, standard layout, members x, y, z, w in
// that order with no padding (vec3<float> is 12 bytes). Default construction gives zero;
// `vec3f(xform::uninit)` leaves the storage uninitialized.
//
// `operator*` between two vectors does not exist: the component-wise operations have names
// (`cwise_mul`, `cwise_div`, `cwise_min`, `cwise_max`, `cwise_abs`).
#ifndef XFORM_VEC_HPP
#define XFORM_VEC_HPP

#include <cmath>
#include <limits>

#include "config.hpp"
#include "detail/limits.hpp"

XFORM_NAMESPACE_BEGIN

template <class T>
struct vec2;
template <class T>
struct vec3;
template <class T>
struct vec4;

/// Two-component vector.
template <class T>
struct vec2 {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    static constexpr int size = 2;
    T x, y;

    XFORM_HD constexpr vec2() noexcept : x(0), y(0) {}
    XFORM_HD explicit vec2(uninit_t) noexcept {}  // NOLINT: uninitialized on purpose
    XFORM_HD constexpr vec2(T x_, T y_) noexcept : x(x_), y(y_) {}
    /// All components set to `s`.
    XFORM_HD explicit constexpr vec2(T s) noexcept : x(s), y(s) {}
    /// Explicit conversion between float and double.
    template <class U>
    XFORM_HD explicit constexpr vec2(const vec2<U>& v) noexcept : x(static_cast<T>(v.x)), y(static_cast<T>(v.y)) {}

    /// Component i in [0, 2); out of range is a precondition failure (asserted in debug).
    [[nodiscard]] XFORM_HD constexpr T& operator[](int i) noexcept {
        XFORM_ASSERT(i >= 0 && i < 2, "vec2 index out of range");
        return i == 0 ? x : y;
    }
    [[nodiscard]] XFORM_HD constexpr const T& operator[](int i) const noexcept {
        XFORM_ASSERT(i >= 0 && i < 2, "vec2 index out of range");
        return i == 0 ? x : y;
    }
    [[nodiscard]] XFORM_HD T* data() noexcept { return &x; }
    [[nodiscard]] XFORM_HD const T* data() const noexcept { return &x; }
};

/// Three-component vector, 3 * sizeof(T) bytes.
template <class T>
struct vec3 {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    static constexpr int size = 3;
    T x, y, z;

    XFORM_HD constexpr vec3() noexcept : x(0), y(0), z(0) {}
    XFORM_HD explicit vec3(uninit_t) noexcept {}  // NOLINT: uninitialized on purpose
    XFORM_HD constexpr vec3(T x_, T y_, T z_) noexcept : x(x_), y(y_), z(z_) {}
    XFORM_HD explicit constexpr vec3(T s) noexcept : x(s), y(s), z(s) {}
    XFORM_HD constexpr vec3(const vec2<T>& v, T z_) noexcept : x(v.x), y(v.y), z(z_) {}
    template <class U>
    XFORM_HD explicit constexpr vec3(const vec3<U>& v) noexcept
        : x(static_cast<T>(v.x)), y(static_cast<T>(v.y)), z(static_cast<T>(v.z)) {}

    /// Component i in [0, 3); out of range is a precondition failure (asserted in debug).
    [[nodiscard]] XFORM_HD constexpr T& operator[](int i) noexcept {
        XFORM_ASSERT(i >= 0 && i < 3, "vec3 index out of range");
        return i == 0 ? x : (i == 1 ? y : z);
    }
    [[nodiscard]] XFORM_HD constexpr const T& operator[](int i) const noexcept {
        XFORM_ASSERT(i >= 0 && i < 3, "vec3 index out of range");
        return i == 0 ? x : (i == 1 ? y : z);
    }
    [[nodiscard]] XFORM_HD T* data() noexcept { return &x; }
    [[nodiscard]] XFORM_HD const T* data() const noexcept { return &x; }
    [[nodiscard]] XFORM_HD constexpr vec2<T> xy() const noexcept { return {x, y}; }

    [[nodiscard]] XFORM_HD static constexpr vec3 unit_x() noexcept { return {1, 0, 0}; }
    [[nodiscard]] XFORM_HD static constexpr vec3 unit_y() noexcept { return {0, 1, 0}; }
    [[nodiscard]] XFORM_HD static constexpr vec3 unit_z() noexcept { return {0, 0, 1}; }
};

/// Four-component vector (homogeneous coordinates: w = 1 for points, 0 for directions).
template <class T>
struct vec4 {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    static constexpr int size = 4;
    T x, y, z, w;

    XFORM_HD constexpr vec4() noexcept : x(0), y(0), z(0), w(0) {}
    XFORM_HD explicit vec4(uninit_t) noexcept {}  // NOLINT: uninitialized on purpose
    XFORM_HD constexpr vec4(T x_, T y_, T z_, T w_) noexcept : x(x_), y(y_), z(z_), w(w_) {}
    XFORM_HD explicit constexpr vec4(T s) noexcept : x(s), y(s), z(s), w(s) {}
    XFORM_HD constexpr vec4(const vec3<T>& v, T w_) noexcept : x(v.x), y(v.y), z(v.z), w(w_) {}
    template <class U>
    XFORM_HD explicit constexpr vec4(const vec4<U>& v) noexcept
        : x(static_cast<T>(v.x)), y(static_cast<T>(v.y)), z(static_cast<T>(v.z)), w(static_cast<T>(v.w)) {}

    /// Component i in [0, 4); out of range is a precondition failure (asserted in debug).
    [[nodiscard]] XFORM_HD constexpr T& operator[](int i) noexcept {
        XFORM_ASSERT(i >= 0 && i < 4, "vec4 index out of range");
        return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w));
    }
    [[nodiscard]] XFORM_HD constexpr const T& operator[](int i) const noexcept {
        XFORM_ASSERT(i >= 0 && i < 4, "vec4 index out of range");
        return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w));
    }
    [[nodiscard]] XFORM_HD T* data() noexcept { return &x; }
    [[nodiscard]] XFORM_HD const T* data() const noexcept { return &x; }
    [[nodiscard]] XFORM_HD constexpr vec3<T> xyz() const noexcept { return {x, y, z}; }
};

using vec2f = vec2<float>;
using vec2d = vec2<double>;
using vec3f = vec3<float>;
using vec3d = vec3<double>;
using vec4f = vec4<float>;
using vec4d = vec4<double>;

/// True for vec2<T>, vec3<T> and vec4<T>: the generic vector functions below accept only these.
template <class V>
inline constexpr bool is_vec_v = false;
template <class T>
inline constexpr bool is_vec_v<vec2<T>> = true;
template <class T>
inline constexpr bool is_vec_v<vec3<T>> = true;
template <class T>
inline constexpr bool is_vec_v<vec4<T>> = true;

// ---- component-wise arithmetic -------------------------------------------------------------

template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec2<T> operator+(const vec2<T>& a, const vec2<T>& b) noexcept { return {a.x + b.x, a.y + b.y}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> operator+(const vec3<T>& a, const vec3<T>& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> operator+(const vec4<T>& a, const vec4<T>& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }

template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec2<T> operator-(const vec2<T>& a, const vec2<T>& b) noexcept { return {a.x - b.x, a.y - b.y}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> operator-(const vec3<T>& a, const vec3<T>& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> operator-(const vec4<T>& a, const vec4<T>& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}; }

template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec2<T> operator-(const vec2<T>& a) noexcept { return {-a.x, -a.y}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> operator-(const vec3<T>& a) noexcept { return {-a.x, -a.y, -a.z}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> operator-(const vec4<T>& a) noexcept { return {-a.x, -a.y, -a.z, -a.w}; }

template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec2<T> operator*(const vec2<T>& a, type_identity_t<T> s) noexcept { return {a.x * s, a.y * s}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> operator*(const vec3<T>& a, type_identity_t<T> s) noexcept { return {a.x * s, a.y * s, a.z * s}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> operator*(const vec4<T>& a, type_identity_t<T> s) noexcept { return {a.x * s, a.y * s, a.z * s, a.w * s}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec2<T> operator*(type_identity_t<T> s, const vec2<T>& a) noexcept { return a * s; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> operator*(type_identity_t<T> s, const vec3<T>& a) noexcept { return a * s; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> operator*(type_identity_t<T> s, const vec4<T>& a) noexcept { return a * s; }

/// Division by a scalar divides each component (IEEE semantics: by zero gives inf or NaN).
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec2<T> operator/(const vec2<T>& a, type_identity_t<T> s) noexcept { return {a.x / s, a.y / s}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> operator/(const vec3<T>& a, type_identity_t<T> s) noexcept { return {a.x / s, a.y / s, a.z / s}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> operator/(const vec4<T>& a, type_identity_t<T> s) noexcept { return {a.x / s, a.y / s, a.z / s, a.w / s}; }

template <class T>
XFORM_HD XFORM_INLINE constexpr vec2<T>& operator+=(vec2<T>& a, const vec2<T>& b) noexcept { return a = a + b; }
template <class T>
XFORM_HD XFORM_INLINE constexpr vec3<T>& operator+=(vec3<T>& a, const vec3<T>& b) noexcept { return a = a + b; }
template <class T>
XFORM_HD XFORM_INLINE constexpr vec4<T>& operator+=(vec4<T>& a, const vec4<T>& b) noexcept { return a = a + b; }
template <class T>
XFORM_HD XFORM_INLINE constexpr vec2<T>& operator-=(vec2<T>& a, const vec2<T>& b) noexcept { return a = a - b; }
template <class T>
XFORM_HD XFORM_INLINE constexpr vec3<T>& operator-=(vec3<T>& a, const vec3<T>& b) noexcept { return a = a - b; }
template <class T>
XFORM_HD XFORM_INLINE constexpr vec4<T>& operator-=(vec4<T>& a, const vec4<T>& b) noexcept { return a = a - b; }
template <class T>
XFORM_HD XFORM_INLINE constexpr vec2<T>& operator*=(vec2<T>& a, type_identity_t<T> s) noexcept { return a = a * s; }
template <class T>
XFORM_HD XFORM_INLINE constexpr vec3<T>& operator*=(vec3<T>& a, type_identity_t<T> s) noexcept { return a = a * s; }
template <class T>
XFORM_HD XFORM_INLINE constexpr vec4<T>& operator*=(vec4<T>& a, type_identity_t<T> s) noexcept { return a = a * s; }
template <class T>
XFORM_HD XFORM_INLINE constexpr vec2<T>& operator/=(vec2<T>& a, type_identity_t<T> s) noexcept { return a = a / s; }
template <class T>
XFORM_HD XFORM_INLINE constexpr vec3<T>& operator/=(vec3<T>& a, type_identity_t<T> s) noexcept { return a = a / s; }
template <class T>
XFORM_HD XFORM_INLINE constexpr vec4<T>& operator/=(vec4<T>& a, type_identity_t<T> s) noexcept { return a = a / s; }

/// Exact component-wise equality (IEEE: NaN != NaN, -0 == +0).
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr bool operator==(const vec2<T>& a, const vec2<T>& b) noexcept { return a.x == b.x && a.y == b.y; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr bool operator==(const vec3<T>& a, const vec3<T>& b) noexcept { return a.x == b.x && a.y == b.y && a.z == b.z; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr bool operator==(const vec4<T>& a, const vec4<T>& b) noexcept { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr bool operator!=(const vec2<T>& a, const vec2<T>& b) noexcept { return !(a == b); }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr bool operator!=(const vec3<T>& a, const vec3<T>& b) noexcept { return !(a == b); }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr bool operator!=(const vec4<T>& a, const vec4<T>& b) noexcept { return !(a == b); }

// ---- named component-wise operations ------------------------------------------------------

/// Component-wise (Hadamard) product.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec2<T> cwise_mul(const vec2<T>& a, const vec2<T>& b) noexcept { return {a.x * b.x, a.y * b.y}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> cwise_mul(const vec3<T>& a, const vec3<T>& b) noexcept { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> cwise_mul(const vec4<T>& a, const vec4<T>& b) noexcept { return {a.x * b.x, a.y * b.y, a.z * b.z, a.w * b.w}; }
/// Component-wise quotient (IEEE semantics for zero divisors).
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec2<T> cwise_div(const vec2<T>& a, const vec2<T>& b) noexcept { return {a.x / b.x, a.y / b.y}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> cwise_div(const vec3<T>& a, const vec3<T>& b) noexcept { return {a.x / b.x, a.y / b.y, a.z / b.z}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> cwise_div(const vec4<T>& a, const vec4<T>& b) noexcept { return {a.x / b.x, a.y / b.y, a.z / b.z, a.w / b.w}; }

namespace detail {
// min/max that propagate NaN from either argument (std::min does not).
template <class T>
XFORM_HD constexpr T min_nan(T a, T b) noexcept { return (a != a) ? a : ((b != b) ? b : (b < a ? b : a)); }
template <class T>
XFORM_HD constexpr T max_nan(T a, T b) noexcept { return (a != a) ? a : ((b != b) ? b : (a < b ? b : a)); }
template <class T>
XFORM_HD constexpr T abs(T a) noexcept { return a < T(0) ? -a : (a == T(0) ? T(0) : a); }
} // namespace detail

/// Component-wise minimum; a NaN in either argument gives NaN in that component.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec2<T> cwise_min(const vec2<T>& a, const vec2<T>& b) noexcept { return {detail::min_nan(a.x, b.x), detail::min_nan(a.y, b.y)}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> cwise_min(const vec3<T>& a, const vec3<T>& b) noexcept { return {detail::min_nan(a.x, b.x), detail::min_nan(a.y, b.y), detail::min_nan(a.z, b.z)}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> cwise_min(const vec4<T>& a, const vec4<T>& b) noexcept { return {detail::min_nan(a.x, b.x), detail::min_nan(a.y, b.y), detail::min_nan(a.z, b.z), detail::min_nan(a.w, b.w)}; }
/// Component-wise maximum; a NaN in either argument gives NaN in that component.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec2<T> cwise_max(const vec2<T>& a, const vec2<T>& b) noexcept { return {detail::max_nan(a.x, b.x), detail::max_nan(a.y, b.y)}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> cwise_max(const vec3<T>& a, const vec3<T>& b) noexcept { return {detail::max_nan(a.x, b.x), detail::max_nan(a.y, b.y), detail::max_nan(a.z, b.z)}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> cwise_max(const vec4<T>& a, const vec4<T>& b) noexcept { return {detail::max_nan(a.x, b.x), detail::max_nan(a.y, b.y), detail::max_nan(a.z, b.z), detail::max_nan(a.w, b.w)}; }
/// Component-wise absolute value (|-0| = +0).
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec2<T> cwise_abs(const vec2<T>& a) noexcept { return {detail::abs(a.x), detail::abs(a.y)}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> cwise_abs(const vec3<T>& a) noexcept { return {detail::abs(a.x), detail::abs(a.y), detail::abs(a.z)}; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec4<T> cwise_abs(const vec4<T>& a) noexcept { return {detail::abs(a.x), detail::abs(a.y), detail::abs(a.z), detail::abs(a.w)}; }

/// Largest absolute component (NaN if any component is NaN).
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr T max_abs(const vec2<T>& a) noexcept { return detail::max_nan(detail::abs(a.x), detail::abs(a.y)); }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr T max_abs(const vec3<T>& a) noexcept { return detail::max_nan(detail::max_nan(detail::abs(a.x), detail::abs(a.y)), detail::abs(a.z)); }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr T max_abs(const vec4<T>& a) noexcept {
    return detail::max_nan(detail::max_nan(detail::abs(a.x), detail::abs(a.y)), detail::max_nan(detail::abs(a.z), detail::abs(a.w)));
}

// ---- products and norms -----------------------------------------------------------------------

/// Dot product.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr T dot(const vec2<T>& a, const vec2<T>& b) noexcept { return a.x * b.x + a.y * b.y; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr T dot(const vec3<T>& a, const vec3<T>& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr T dot(const vec4<T>& a, const vec4<T>& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }

/// Right-handed cross product: cross(x, y) = z.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr vec3<T> cross(const vec3<T>& a, const vec3<T>& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// 2D cross product (the z component of the 3D one): a.x b.y - a.y b.x.
template <class T>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr T cross(const vec2<T>& a, const vec2<T>& b) noexcept { return a.x * b.y - a.y * b.x; }

/// Squared Euclidean length. Overflows to inf above sqrt(max) and underflows below sqrt(min).
template <class V, std::enable_if_t<is_vec_v<V>, int> = 0>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr typename V::value_type length_squared(const V& v) noexcept { return dot(v, v); }

namespace detail {
// True when a squared norm d can be used directly: neither underflowed nor overflowed.
template <class T>
XFORM_HD constexpr bool sq_norm_safe(T d) noexcept {
    // `&` of the two tests, not `&&`: no branch, so the batch loops that test it vectorize (GCC
    // sees `&&` as control flow).
    constexpr T lo = detail::limits<T>::min() * T(1) / detail::limits<T>::epsilon();
    constexpr T hi = detail::limits<T>::max() * detail::limits<T>::epsilon();
    return static_cast<bool>(static_cast<int>(d >= lo) & static_cast<int>(d <= hi));
}
} // namespace detail

namespace detail {
// The rare paths of `length` and `normalize`: the vector scaled by its largest component.
template <class V>
XFORM_HD XFORM_COLD typename V::value_type length_rescaled(const V& v) noexcept {
    using T = typename V::value_type;
    const T m = max_abs(v);
    if (!(m > T(0)) || m > detail::limits<T>::max()) return m;  // zero, NaN or inf
    const V s = v / m;
    return m * std::sqrt(dot(s, s));
}
template <class V>
XFORM_HD XFORM_COLD V normalize_rescaled(const V& v) noexcept {
    using T = typename V::value_type;
    const T m = max_abs(v);
    if (m == T(0)) return v;
    const V s = v / m;  // NaN stays NaN; inf / inf gives NaN
    return s / std::sqrt(dot(s, s));
}
} // namespace detail

/// Euclidean length, accurate for every finite input: sqrt(dot) when that neither underflows
/// nor overflows, otherwise computed on the vector scaled by its largest component (so 1e-200
/// and 1e200 in double, or denormals, give the right length). NaN in gives NaN; inf gives inf.
template <class V, std::enable_if_t<is_vec_v<V>, int> = 0>
[[nodiscard]] XFORM_HD inline typename V::value_type length(const V& v) noexcept {
    const auto d = dot(v, v);
    if (detail::sq_norm_safe(d)) return std::sqrt(d);
    return detail::length_rescaled(v);
}

/// Distance between two points, |a - b|.
template <class V, std::enable_if_t<is_vec_v<V>, int> = 0>
[[nodiscard]] XFORM_HD inline typename V::value_type distance(const V& a, const V& b) noexcept { return length(a - b); }

/// Unit vector in the direction of v, accurate for every finite non-zero v (denormal and huge
/// included). The zero vector gives the zero vector; NaN in any component gives NaN; an
/// infinite component gives NaN.
template <class V, std::enable_if_t<is_vec_v<V>, int> = 0>
[[nodiscard]] XFORM_HD inline V normalize(const V& v) noexcept {
    using T = typename V::value_type;
    const T d = dot(v, v);
    if (detail::sq_norm_safe(d)) return v * (T(1) / std::sqrt(d));
    return detail::normalize_rescaled(v);
}

namespace detail {
// v scaled to length len, given n = |v| > 0: v * (len / n), or, where len / n overflows (a tiny v
// with a len that is not tiny), the unit vector (rescaled: exact for denormal v) times len.
template <class V>
XFORM_HD inline V scaled_to_length(const V& v, typename V::value_type n, typename V::value_type len) noexcept {
    const typename V::value_type k = len / n;
    return k <= detail::limits<typename V::value_type>::max() ? v * k : normalize(v) * len;
}
} // namespace detail

/// Linear interpolation a + t (b - a); exact at t = 0, and at t = 1 for finite inputs.
template <class V, std::enable_if_t<is_vec_v<V>, int> = 0>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr V lerp(const V& a, const V& b, typename V::value_type t) noexcept {
    using T = typename V::value_type;
    return a * (T(1) - t) + b * t;
}

/// True when every component is finite.
template <class T>
[[nodiscard]] XFORM_HD inline bool is_finite(const vec2<T>& v) noexcept { return std::isfinite(v.x) && std::isfinite(v.y); }
template <class T>
[[nodiscard]] XFORM_HD inline bool is_finite(const vec3<T>& v) noexcept { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
template <class T>
[[nodiscard]] XFORM_HD inline bool is_finite(const vec4<T>& v) noexcept {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

namespace detail {
// max_i |a_i - b_i| with equal components (infinities included) contributing 0; NaN if any is NaN.
template <class V>
XFORM_HD constexpr typename V::value_type max_abs_diff(const V& a, const V& b) noexcept {
    using T = typename V::value_type;
    T d = T(0);
    for (int i = 0; i < V::size; ++i) d = max_nan(d, a[i] == b[i] ? T(0) : abs(a[i] - b[i]));
    return d;
}
// max_i |v_i| over the finite components (0 if none).
template <class V>
XFORM_HD constexpr typename V::value_type max_finite_abs(const V& v) noexcept {
    using T = typename V::value_type;
    T m = T(0);
    for (int i = 0; i < V::size; ++i) {
        const T x = abs(v[i]);
        if (x <= detail::limits<T>::max() && x > m) m = x;
    }
    return m;
}
} // namespace detail

/// Approximate equality with a tolerance in units of epsilon:
/// max_i |a_i - b_i| <= tol_eps * eps * max(1, max_i |a_i|, max_i |b_i|) over the finite
/// components (absolute near zero, relative for large values); equal components, infinities
/// included, differ by 0. NaN anywhere gives false.
template <class V, std::enable_if_t<is_vec_v<V>, int> = 0>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr bool approx_equal(const V& a, const V& b, typename V::value_type tol_eps = 4) noexcept {
    using T = typename V::value_type;
    const T scale = detail::max_nan(T(1), detail::max_nan(detail::max_finite_abs(a), detail::max_finite_abs(b)));
    return detail::max_abs_diff(a, b) <= tol_eps * detail::limits<T>::epsilon() * scale;
}

/// Scalar approximate equality, the same rule: |a - b| <= tol_eps * eps * max(1, |a|, |b|)
/// over finite values; a == b (infinities included) is always equal; NaN gives false.
template <class T, std::enable_if_t<is_scalar_v<T>, int> = 0>
[[nodiscard]] XFORM_HD XFORM_INLINE constexpr bool approx_equal(T a, type_identity_t<T> b, type_identity_t<T> tol_eps = 4) noexcept {
    return approx_equal(vec2<T>(a, T(0)), vec2<T>(b, T(0)), tol_eps);
}

XFORM_NAMESPACE_END

#endif // XFORM_VEC_HPP
