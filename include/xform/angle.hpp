// xform: angles. Every angle parameter in xform is a plain `T` in radians. `deg<T>` and
// `rad<T>` (and the literals `90_deg`, `90_degf`, `1.5_rad`, `1.5_radf`) convert implicitly
// to radians of exactly their own scalar type, so `rotation_x(90_deg)` reads right with one
// overload, and a `deg<double>` never silently becomes a float.
#ifndef XFORM_ANGLE_HPP
#define XFORM_ANGLE_HPP

#include "config.hpp"

XFORM_NAMESPACE_BEGIN

/// pi rounded to T.
template <class T>
inline constexpr T pi_v = static_cast<T>(3.141592653589793238462643383279502884L);
/// 2 pi rounded to T.
template <class T>
inline constexpr T two_pi_v = static_cast<T>(6.283185307179586476925286766559005768L);
/// pi / 2 rounded to T.
template <class T>
inline constexpr T half_pi_v = static_cast<T>(1.570796326794896619231321691639751442L);

/// Degrees to radians: `d * (pi / 180)`, with the factor rounded once to T.
template <class T>
[[nodiscard]] XFORM_HD constexpr T radians(T degrees) noexcept {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    return degrees * static_cast<T>(0.01745329251994329576923690768488612713L);
}
/// Radians to degrees: `r * (180 / pi)`, with the factor rounded once to T.
template <class T>
[[nodiscard]] XFORM_HD constexpr T degrees(T radians) noexcept {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    return radians * static_cast<T>(57.29577951308232087679815481410517033L);
}

/// An angle in radians. Converts implicitly to `T` (radians) and to nothing else.
template <class T>
struct rad {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    T value;  ///< radians
    /// Implicit conversion to radians, only to the same scalar type.
    template <class U, std::enable_if_t<std::is_same_v<U, T>, int> = 0>
    XFORM_HD constexpr operator U() const noexcept {  // NOLINT(google-explicit-constructor)
        return value;
    }
    /// The opposite angle, so that `-1.5_rad` reads right.
    [[nodiscard]] XFORM_HD constexpr rad operator-() const noexcept { return rad{-value}; }
};

/// An angle in degrees. Converts implicitly to `T` in radians and to nothing else.
template <class T>
struct deg {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    T value;  ///< degrees
    /// Implicit conversion to radians, only to the same scalar type.
    template <class U, std::enable_if_t<std::is_same_v<U, T>, int> = 0>
    XFORM_HD constexpr operator U() const noexcept {  // NOLINT(google-explicit-constructor)
        return radians(value);
    }
    /// The same angle as `rad<T>`.
    [[nodiscard]] XFORM_HD constexpr rad<T> to_rad() const noexcept { return rad<T>{radians(value)}; }
    /// The opposite angle, so that `rotation_x(-90_deg)` reads right.
    [[nodiscard]] XFORM_HD constexpr deg operator-() const noexcept { return deg{-value}; }
};

namespace detail {
template <class A>
struct angle_scalar {};
template <>
struct angle_scalar<float> {
    using type = float;
};
template <>
struct angle_scalar<double> {
    using type = double;
};
template <class T>
struct angle_scalar<deg<T>> {
    using type = T;
};
template <class T>
struct angle_scalar<rad<T>> {
    using type = T;
};
} // namespace detail

/// The scalar type of an angle argument: T for T, deg<T> and rad<T>; no type otherwise
/// (so builders that take only an angle reject ints and long doubles at compile time).
template <class A>
using angle_scalar_t = typename detail::angle_scalar<std::remove_cv_t<std::remove_reference_t<A>>>::type;

/// Literals: `_deg`/`_rad` give double, `_degf`/`_radf` give float.
namespace literals {
[[nodiscard]] constexpr deg<double> operator""_deg(long double v) noexcept { return {static_cast<double>(v)}; }
[[nodiscard]] constexpr deg<double> operator""_deg(unsigned long long v) noexcept { return {static_cast<double>(v)}; }
[[nodiscard]] constexpr deg<float> operator""_degf(long double v) noexcept { return {static_cast<float>(v)}; }
[[nodiscard]] constexpr deg<float> operator""_degf(unsigned long long v) noexcept { return {static_cast<float>(v)}; }
[[nodiscard]] constexpr rad<double> operator""_rad(long double v) noexcept { return {static_cast<double>(v)}; }
[[nodiscard]] constexpr rad<double> operator""_rad(unsigned long long v) noexcept { return {static_cast<double>(v)}; }
[[nodiscard]] constexpr rad<float> operator""_radf(long double v) noexcept { return {static_cast<float>(v)}; }
[[nodiscard]] constexpr rad<float> operator""_radf(unsigned long long v) noexcept { return {static_cast<float>(v)}; }
} // namespace literals

XFORM_NAMESPACE_END

#endif // XFORM_ANGLE_HPP
