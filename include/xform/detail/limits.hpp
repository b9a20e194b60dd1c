// xform: the floating-point limits that xform's functions use, callable on the host and on a
// CUDA device alike. std::numeric_limits' member functions are constexpr host functions, which
// nvcc refuses in device code without --expt-relaxed-constexpr; these are the same values from
// the compiler's predefined macros and builtins (GCC, Clang and nvcc all provide them).
#ifndef XFORM_DETAIL_LIMITS_HPP
#define XFORM_DETAIL_LIMITS_HPP

#include <limits>

#include "../config.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {

#if defined(__FLT_EPSILON__) && defined(__DBL_EPSILON__) && (defined(__GNUC__) || defined(__clang__))

template <class T>
struct limits;

/// float's limits: bit for bit those of std::numeric_limits<float>.
template <>
struct limits<float> {
    XFORM_HD static constexpr float epsilon() noexcept { return __FLT_EPSILON__; }
    XFORM_HD static constexpr float min() noexcept { return __FLT_MIN__; }  ///< smallest normal
    XFORM_HD static constexpr float max() noexcept { return __FLT_MAX__; }
    XFORM_HD static constexpr float infinity() noexcept { return __builtin_huge_valf(); }
    XFORM_HD static constexpr float quiet_NaN() noexcept { return __builtin_nanf(""); }
};

/// double's limits: bit for bit those of std::numeric_limits<double>.
template <>
struct limits<double> {
    XFORM_HD static constexpr double epsilon() noexcept { return __DBL_EPSILON__; }
    XFORM_HD static constexpr double min() noexcept { return __DBL_MIN__; }  ///< smallest normal
    XFORM_HD static constexpr double max() noexcept { return __DBL_MAX__; }
    XFORM_HD static constexpr double infinity() noexcept { return __builtin_huge_val(); }
    XFORM_HD static constexpr double quiet_NaN() noexcept { return __builtin_nan(""); }
};

#else

/// Other compilers (no CUDA there): the standard library's limits.
template <class T>
struct limits : std::numeric_limits<T> {};

#endif

} // namespace detail

XFORM_NAMESPACE_END

#endif // XFORM_DETAIL_LIMITS_HPP
