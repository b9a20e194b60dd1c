// xform: a branch-free float sine and cosine for the batch kernels (batch.hpp), written so that
// GCC (-O2 with XFORM_VECTORIZE, config.hpp) and Clang vectorize a loop over it: no calls, no
// branches, no tables; the quadrant chosen by integer bit operations.
//
// Algorithm (per element):
//  1. j = nearest integer to |x| * 2/pi, by the 1.5 * 2^23 rounding trick (exact for
//     |x| * 2/pi < 2^22); its low two bits are the quadrant, read from the float's bits.
//  2. Cody-Waite reduction r = |x| - j pi/2 with pi/2 split into five floats: four of at most
//     11 significant bits (so j * part is exact for j < 2^13, with or without a fused
//     multiply-add: -ffp-contract=fast on an FMA target and -ffp-contract=off give results within
//     the same bound) and a fifth holding the next 24 bits: the split is pi/2 to 2.7e-24. The
//     first two subtractions are exact (Sterbenz); the third is done by Knuth's TwoSum, its
//     rounding error added back with the last two parts, so r is rounded once, and a reduced
//     argument near a multiple of pi/2 keeps its relative accuracy.
//  3. sin and cos of r in [-pi/4, pi/4] by the minimax polynomials of Cephes sinf.c / cosf.c
//     (S. L. Moshier, Cephes Math Library 2.2, 1992): sin r = r + r^3 (s1 + s2 r^2 + s3 r^4),
//     cos r = 1 - r^2/2 + r^4 (c1 + c2 r^2 + c3 r^4).
//  4. Quadrant q = j mod 4: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s); the sine's sign bit
//     then xor-ed with x's, so sin(-x) == -sin(x) and cos(-x) == cos(x) bit for bit, and
//     sin(-0) == -0.
//
// Range and edges: the fast path holds for |x| <= sincos_fast_limit = 8192 (2^13; j < 2^13).
// A block holding an element beyond it (or infinite, or NaN) is computed element by element
// instead, with std::sin / std::cos for the elements beyond the limit: NaN gives NaN and
// infinity NaN, as std does.
// Denormals are handled (sin x == x, cos x == 1), as long as the FPU does not flush them.
//
// Measured error against sinl / cosl of the float input (long double): over every float of
// [-pi, pi] (tests/sweep_sincos.cpp) sin 1.415 ulp (at 0.811314046) and cos 1.551 ulp (at
// 2.37077618) with FMA contraction (-march=x86-64-v3), sin 1.429 / cos 1.551 without
// (-march=x86-64, -ffp-contract=off); over every 7th float of [-8192, 8192] sin 1.560 ulp (at
// 922.822876) and cos 1.547 ulp (at 3.92391896).
// tests/test_batch_trig.cpp asserts 2 ulp on strided sweeps of both ranges and the edges.
#ifndef XFORM_DETAIL_SINCOS_HPP
#define XFORM_DETAIL_SINCOS_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "../config.hpp"
#include "bits.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {

/// The largest |x| of sincos_kernel's fast path (sincos_n recomputes lanes beyond it with std).
inline constexpr float sincos_fast_limit = 8192.0f;

/// sin x and cos x for |x| <= sincos_fast_limit (NaN in gives NaN); no branches. Beyond the
/// limit the result is meaningless: sincos_n handles those lanes.
XFORM_INLINE void sincos_kernel(float x, float& s_out, float& c_out) noexcept {
    constexpr float two_over_pi = 0.636619772367581343f;
    constexpr float round_magic = 12582912.0f;  // 1.5 * 2^23: adding it rounds to an integer
    // pi/2 = p1 + p2 + p3 + p4 + p5 to 2.7e-24; p1..p4 have at most 11 significant bits.
    constexpr float p1 = 0x1.92p+0f;       // 1.5703125
    constexpr float p2 = 0x1.fb4p-12f;     // 4.8375129699707031e-4
    constexpr float p3 = 0x1.444p-24f;     // 7.5495336204767227e-8
    constexpr float p4 = 0x1.68cp-39f;     // 2.5632829192545614e-12
    constexpr float p5 = 0x1.1a6264p-54f;  // 6.1232342629258393e-17
    // Cephes sinf.c / cosf.c minimax coefficients on [-pi/4, pi/4].
    constexpr float s1 = -1.6666654611e-1f, s2 = 8.3321608736e-3f, s3 = -1.9515295891e-4f;
    constexpr float c1 = 4.166664568298827e-2f, c2 = -1.388731625493765e-3f, c3 = 2.443315711809948e-5f;

    const std::uint32_t xb = float_bits(x);
    const std::uint32_t sign = xb & 0x80000000u;
    const float ax = bits_float(xb & 0x7fffffffu);
    const float t = ax * two_over_pi + round_magic;
    const std::uint32_t q = float_bits(t);  // low bits: j (mod 4)
    const float j = t - round_magic;
    float r = ax - j * p1;  // exact
    r = r - j * p2;         // exact
    // r - j (p3 + p4 + p5) with a single rounding: the difference r - j p3 by Knuth's TwoSum
    // (its rounding error e recovered exactly), then the small tail added to e
    const float a3 = j * p3;  // exact
    const float r3 = r - a3;
    const float bv = r3 - r;
    const float e3 = (r - (r3 - bv)) + (-a3 - bv);
    r = r3 + (e3 - (j * p4 + j * p5));
    const float z = r * r;
    const float sp = r + r * z * (s1 + z * (s2 + z * s3));
    const float cp = (1.0f - 0.5f * z) + z * z * (c1 + z * (c2 + z * c3));
    // quadrant: odd j swaps sine and cosine; sin negated for j mod 4 in {2, 3}, cos for {1, 2}
    const std::uint32_t swap = 0u - (q & 1u);  // all ones when j is odd
    const std::uint32_t spb = float_bits(sp), cpb = float_bits(cp);
    const std::uint32_t sb = (spb & ~swap) | (cpb & swap);
    const std::uint32_t cb = (cpb & ~swap) | (spb & swap);
    const std::uint32_t sneg = (q << 30) & 0x80000000u;         // bit 1 of j
    const std::uint32_t cneg = ((q + 1u) << 30) & 0x80000000u;  // bit 1 of j + 1
    s_out = bits_float(sb ^ sneg ^ sign);
    c_out = bits_float(cb ^ cneg);
}

/// In place: on return xs[i] = sin(x_i) and c[i] = cos(x_i) for the x_i that xs held, i < n.
/// sincos_kernel over the array (vectorized) when every |x_i| <= sincos_fast_limit; otherwise
/// (a rare block with a large, infinite or NaN element) element by element, std::sin and std::cos
/// for the elements beyond the limit. c must not overlap xs. n == 0 touches nothing.
XFORM_VECTORIZE inline void sincos_inplace(float* xs, float* c, std::size_t n) noexcept {
    std::uint32_t far = 0;
    for (std::size_t i = 0; i < n; ++i)
        far |= static_cast<std::uint32_t>((float_bits(xs[i]) & 0x7fffffffu) > 0x46000000u);  // |x| > 8192, inf, NaN
    if (far != 0) {
        for (std::size_t i = 0; i < n; ++i) {
            const float x = xs[i];
            if (std::fabs(x) > sincos_fast_limit) {  // NaN takes the kernel (NaN out)
                xs[i] = std::sin(x);
                c[i] = std::cos(x);
            } else {
                sincos_kernel(x, xs[i], c[i]);
            }
        }
        return;
    }
    for (std::size_t i = 0; i < n; ++i) {
        float si, ci;
        sincos_kernel(xs[i], si, ci);
        xs[i] = si;
        c[i] = ci;
    }
}

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n (sincos_inplace on a copy of x in s). s and c
/// must not overlap each other; s may equal x.
inline void sincos_n(const float* x, float* s, float* c, std::size_t n) noexcept {
    if (s != x)
        for (std::size_t i = 0; i < n; ++i) s[i] = x[i];
    sincos_inplace(s, c, n);
}

} // namespace detail

XFORM_NAMESPACE_END

#endif // XFORM_DETAIL_SINCOS_HPP
