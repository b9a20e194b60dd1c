// xform: two arc tangents of two arguments.
//
// atan2_by_atan(y, x): what the scalar functions call (rotation_vector, angle, slerp,
// euler_from_*, log, ...) in place of std::atan2. glibc's atan2f is not the most accurate way to
// get a float arc tangent: 1.36 ulp measured, where one double atan of the ratio, rounded once,
// gives 0.50, and takes a little less time (a loop of 1024 calls, GCC 12 -O2 -march=native, this
// project's CPU: 11.0 against 12.1 ns a call in one run). For float, the octant is reduced
// here, without branches, and one double std::atan of a ratio in [0, 1] does the rest:
//   |atan2(y, x)| = base + s atan(num / den),  num = min(|y|, |x|), den = max(|y|, |x|),
// with (base, s) = (0, +1) for |y| <= |x|, x >= 0; (pi/2, -1) for |y| > |x|, x >= 0;
// (pi/2, +1) for |y| > |x|, x < 0; (pi, -1) for |y| <= |x|, x < 0 (x < 0: sign bit, so -0 too),
// and the sign of y. In double the quotient, the arc tangent and the sum each err by about 2^-53,
// so the float result is rounded once: 0.50 ulp measured against atan2l (tests/test_atan2.cpp,
// all octants, strided sweeps of every ratio and random pairs; 1 asserted). The special values
// are std::atan2's (C Annex F), tested bitwise: +-0 and -0 / +0 in x give +-0 or +-pi,
// infinities +-pi/4, +-3pi/4, +-pi/2, NaN in either gives NaN. double and long double (where
// glibc's atan2 is within 0.52 ulp and no wider type is at hand), and CUDA device code (whose
// atan2 is fast), call std::atan2.
//
// atan2_q1_kernel(y, x), float, first quadrant: a branch-free polynomial arc tangent for the
// batch logarithm (batch.hpp), written so that GCC (-O2 with XFORM_VECTORIZE, config.hpp) and
// Clang vectorize a loop over it: no calls, no branches, no tables.
//
// Algorithm (per element):
//  1. Octant: with num = min(y, x) and den = max(y, x), atan2(y, x) = r for y <= x and
//     pi/2 - r for y > x, where r = atan(num / den) is in [0, pi/4].
//  2. Reduction to |u| <= 1/2: where num >= den / 2, r = pi/4 + atan(u) with
//     u = (num - den) / (num + den), in [-1/3, 0] (the identity atan t = pi/4 + atan((t - 1) /
//     (t + 1)), formed from num and den with one division; num - den is exact there, by
//     Sterbenz's lemma); otherwise u = num / den, in [0, 1/2). Only the division and the sum
//     num + den round: u is within about 1 ulp.
//  3. atan u = u + u^3 P(u^2), P of degree 5: a Chebyshev fit of (atan u - u) / u^3 on
//     u^2 in [0, 1/4] (mpmath chebyfit, coefficients rounded to float), relative error 4.5e-9 on
//     [0, 1/2] (0.08 of 2^-24), so the polynomial's own error is negligible against the roundings.
//     (Cephes atanf.c's degree-3 P on [0, tan(pi/8)] costs 1.2 x 2^-24 by itself, and its
//     reduction threshold tan(pi/8) makes num - den inexact: 2.27 ulp measured that way.)
//  4. pi/4 and pi/2 are added as two floats (head and tail), so r's error is not swamped by the
//     constant's rounding.
//
// Domain: y >= 0 and x >= 0, finite, not both zero, and y + x finite (the callers route
// anything else to std::atan2). Inside it the result is in [0, pi/2].
//
// Measured error against atan2l of the float inputs (long double): every float ratio t in [0, 1]
// as (t, 1) and (1, t) (tests/sweep_atan2.cpp, 2.1e9 pairs) 1.605 ulp (at y = 0x1.07e4b2p-1,
// x = 1; GCC 12 -march=x86-64-v3, fused); 2e7 random pairs over 2^-60 .. 2^60 1.708 ulp fused and
// 1.671 unfused (-march=x86-64 -ffp-contract=off); Clang 16 on tests/test_batch_trig.cpp's
// strided sweep 1.616. tests/test_batch_trig.cpp asserts 2 ulp.
#ifndef XFORM_DETAIL_ATAN2_HPP
#define XFORM_DETAIL_ATAN2_HPP

#include <cmath>
#include <type_traits>

#include "../config.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {

/// std::atan2(y, x) with the same special values, for the scalar functions. float: one std::atan
/// of a ratio in [0, 1] in double, the octant reduced without branches and the result rounded once
/// to float (see the top of this file): 0.50 ulp measured, 1 asserted, where glibc's atan2f is
/// 1.36 ulp (and 10% slower). double, long double, and CUDA device code: std::atan2 itself.
template <class T>
XFORM_HD inline T atan2_by_atan(T y, T x) noexcept {
#if !defined(__CUDA_ARCH__)
    if constexpr (std::is_same_v<T, float>) {
        constexpr double pi_2 = 0x1.921fb54442d18p+0, pi = 0x1.921fb54442d18p+1;  // to 2^-53: far below float's ulp
        const double yd = static_cast<double>(y), xd = static_cast<double>(x);
        const double ax = std::fabs(xd), ay = std::fabs(yd);
        const bool swap = ay > ax;  // NaN: false, and the NaN reaches the quotient
        const double num = swap ? ax : ay, den = swap ? ay : ax;
        // equal magnitudes: both zero gives 0 (not 0 / 0), both infinite pi/4 (not inf / inf)
        const double r = std::atan(num == den ? (num > 0.0 ? 1.0 : 0.0) : num / den);
        const bool neg_x = std::signbit(xd);
        const double base = swap ? pi_2 : (neg_x ? pi : 0.0);
        return static_cast<float>(std::copysign(base + (swap != neg_x ? -r : r), yd));
    } else {
        return std::atan2(y, x);
    }
#else
    return std::atan2(y, x);
#endif
}

/// atan2(y, x) for y >= 0, x >= 0 finite, not both zero, y + x finite; no branches. At most
/// 1.71 ulp measured (see the top of this file; 2 asserted). Exact at the octant edges:
/// (0, x) gives 0, (y, 0) pi/2 rounded, (y, y) pi/4 rounded. Outside the domain the result is
/// meaningless.
XFORM_INLINE float atan2_q1_kernel(float y, float x) noexcept {
    constexpr float pi_4_hi = 0x1.921fb6p-1f, pi_4_lo = -0x1.777a5cp-26f;  // pi/4 = hi + lo to 2^-50
    constexpr float pi_2_hi = 0x1.921fb6p+0f, pi_2_lo = -0x1.777a5cp-25f;  // pi/2 = hi + lo
    // (atan u - u) / u^3 = c1 + c2 z + ... + c6 z^5, z = u^2 in [0, 1/4]
    constexpr float c1 = -0x1.555556p-2f, c2 = 0x1.9998f2p-3f, c3 = -0x1.247348p-3f;
    constexpr float c4 = 0x1.c2d782p-4f, c5 = -0x1.51538ap-4f, c6 = 0x1.5a2b0ep-5f;

    const bool swap = y > x;
    const float num = swap ? x : y, den = swap ? y : x;
    const bool big = num + num >= den;  // num >= den / 2, exactly (doubling is exact; den / 2 of a subnormal is not)
    const float u = (big ? num - den : num) / (big ? num + den : den);
    const float z = u * u;
    const float p = u + u * z * (c1 + z * (c2 + z * (c3 + z * (c4 + z * (c5 + z * c6)))));
    const float r = big ? pi_4_hi + (p + pi_4_lo) : p;  // atan(num / den), in [0, pi/4]
    return swap ? pi_2_hi + (pi_2_lo - r) : r;
}

} // namespace detail

XFORM_NAMESPACE_END

#endif // XFORM_DETAIL_ATAN2_HPP
