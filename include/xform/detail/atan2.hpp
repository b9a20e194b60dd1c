// xform: two arc tangents of two arguments.
//
// atan2_by_atan(y, x): what the scalar functions call (rotation_vector, angle, slerp,
// euler_from_*, log, ...) in place of std::atan2. glibc's atan2f is not the most accurate way to
// get a float arc tangent: 1.36 ulp measured. For float the octant is reduced here, without
// branches, and the arc tangent of the ratio is evaluated in double and rounded once:
//   |atan2(y, x)| = base + s atan(num / den),  num = min(|y|, |x|), den = max(|y|, |x|),
// with (base, s) = (0, +1) for |y| <= |x|, x >= 0; (pi/2, -1) for |y| > |x|, x >= 0;
// (pi/2, +1) for |y| > |x|, x < 0; (pi, -1) for |y| <= |x|, x < 0 (x = -0 with y != 0 gives
// pi/2 either way), and the sign of y: each selection by a bit mask (select_bits), not a branch,
// and all of them beside the quotient rather than after the polynomial. atan(t), t = num / den
// in [0, 1], is reduced to |u| <= 0.4185 by atan t = pi/4 + atan((t - 1) / (t + 1)) from
// t >= 0.41 on (formed from num and den, whose sum and difference are exact in double, with one
// division), then u + u^3 P(u^2) with P of degree 6: a Chebyshev fit (mpmath chebyfit,
// coefficients rounded to double) whose relative error is 3.6e-12, 6e-5 of float's ulp. Every
// other step errs by about 2^-53, so the float result is rounded once: 0.50 ulp measured
// against atan2l (tests/test_atan2.cpp, all octants, strided sweeps of every ratio and random
// pairs; 0.501 asserted). This replaced one double std::atan of the ratio (the same 0.50 ulp):
// glibc's atan is a call with branches and table lookups, the polynomial about 15 inlined
// operations (docs/performance.md, "The scalar arc tangent without libm"). The special values
// are std::atan2's (C Annex F), tested bitwise: +-0 and -0 / +0 in x give +-0 or +-pi,
// infinities +-pi/4, +-3pi/4, +-pi/2, NaN in either gives NaN. Both zero, an infinite argument
// and a NaN x call std::atan2 out of line (atan2_special); a zero y or x with a finite nonzero
// other takes the polynomial path, which gives the exact values there. double and long double
// (where glibc's atan2 is within 0.52 ulp and no wider type is at hand), and CUDA device code
// (whose atan2 is fast), call std::atan2.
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
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "../config.hpp"
#include "bits.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {

/// atan2_by_atan's rare inputs, out of line: both zero, an infinite or a NaN larger magnitude.
/// std::atan2 gives the values of C Annex F there, each exact or pi/4 multiples rounded once.
XFORM_HD XFORM_COLD inline float atan2_special(float y, float x) noexcept { return std::atan2(y, x); }

/// std::atan2(y, x) with the same special values, for the scalar functions. float: the octant
/// reduced without branches, then a polynomial arc tangent in double, the result rounded once to
/// float (see the top of this file): 0.50 ulp measured, 0.501 asserted, where glibc's atan2f is 1.36
/// ulp. double, long double, and CUDA device code: std::atan2 itself.
template <class T>
XFORM_HD inline T atan2_by_atan(T y, T x) noexcept {
#if !defined(__CUDA_ARCH__)
    if constexpr (std::is_same_v<T, float>) {
        // pi/4, pi/2, pi to 2^-53: far below float's ulp
        constexpr double pi_4 = 0x1.921fb54442d18p-1, pi_2 = 0x1.921fb54442d18p+0, pi = 0x1.921fb54442d18p+1;
        // (atan u - u) / u^3 = c0 + c1 z + ... + c6 z^6, fitted on z = u^2 in [0, 0.176]
        constexpr double c0 = -0x1.55555554f3115p-2, c1 = 0x1.999997ed726eap-3, c2 = -0x1.2491afdac8a36p-3;
        constexpr double c3 = 0x1.c6f2f2ffdb1edp-4, c4 = -0x1.71a7d6d0330b0p-4, c5 = 0x1.234d331bd4937p-4;
        constexpr double c6 = -0x1.4735f574e0712p-5;
        const double yd = static_cast<double>(y), xd = static_cast<double>(x);
        const double ax = std::fabs(xd), ay = std::fabs(yd);
        const bool swap = ay > ax;  // NaN: false
        const double num = select_bits(swap, ax, ay), den = select_bits(swap, ay, ax);
        // den zero (both zero), infinite or NaN (x NaN); a NaN y is num and reaches the quotient
        if (!(den > 0.0 && den <= std::numeric_limits<double>::max())) return atan2_special(y, x);
        // atan(num / den) = (big ? pi/4 : 0) + atan(u). Ratios from 0.41 on: u = (num - den) /
        // (num + den), both exact in double (floats within a factor 2.5 of each other), so u is
        // the one rounding of the quotient and |u| <= 0.4185.
        const bool big = num >= 0.41 * den;
        const double u = (num - select_bits(big, den, 0.0)) / (den + select_bits(big, num, 0.0));
        // |atan2| = base + s atan(num / den) = k + s atan(u), k and s chosen beside the quotient
        // (off its path): x >= 0 gives r or pi/2 - r where |y| > |x|, x < 0 pi minus that (a zero
        // x, of either sign, gives pi/2 with either choice: r is 0 there).
        const bool neg_x = xd < 0.0;
        const double sgn = select_bits(swap != neg_x, -1.0, 1.0);
        const double base = select_bits(swap, pi_2, select_bits(neg_x, pi, 0.0));
        const double k = base + sgn * select_bits(big, pi_4, 0.0);
        // atan(u) = u + u z P(z), P by Estrin's scheme (a shorter dependency chain than Horner's)
        const double z = u * u, z2 = z * z, z4 = z2 * z2;
        const double p = (c0 + c1 * z) + z2 * (c2 + c3 * z) + z4 * ((c4 + c5 * z) + z2 * c6);
        return static_cast<float>(std::copysign(k + sgn * (u + u * z * p), yd));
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
