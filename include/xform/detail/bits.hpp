// xform: selection by bit masks (detail/atan2.hpp) and the bits of a float (detail/sin_cos.hpp,
// detail/sincos.hpp), for the branch-free kernels.
#ifndef XFORM_DETAIL_BITS_HPP
#define XFORM_DETAIL_BITS_HPP

#include <cstdint>
#include <cstring>

#include "../config.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {

/// c ? x : y without a branch: the bits of x and y selected by a mask. GCC turns a selection
/// between two doubles into a branch where it can, and the conditions these kernels select on
/// (octants, quadrants, signs) are as unpredictable as their arguments.
XFORM_HD XFORM_INLINE double select_bits(bool c, double x, double y) noexcept {
    std::uint64_t bx = 0, by = 0;
    std::memcpy(&bx, &x, sizeof bx);
    std::memcpy(&by, &y, sizeof by);
    const std::uint64_t m = 0 - static_cast<std::uint64_t>(c);
    const std::uint64_t r = (bx & m) | (by & ~m);
    double out = 0;
    std::memcpy(&out, &r, sizeof out);
    return out;
}

/// The bits of a float, and the float of 32 bits (std::bit_cast of C++20).
XFORM_HD XFORM_INLINE std::uint32_t float_bits(float x) noexcept {
    std::uint32_t u = 0;
    std::memcpy(&u, &x, sizeof u);
    return u;
}
XFORM_HD XFORM_INLINE float bits_float(std::uint32_t u) noexcept {
    float x = 0;
    std::memcpy(&x, &u, sizeof x);
    return x;
}

} // namespace detail

XFORM_NAMESPACE_END

#endif // XFORM_DETAIL_BITS_HPP
