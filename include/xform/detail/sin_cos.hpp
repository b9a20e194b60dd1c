// xform: the sine and cosine of one angle (detail::sin_cos), which the scalar functions that need
// both call instead of std::sin and std::cos: the axis rotations, axis-angle, the exponential maps
// (rotation vector, quaternion exp, SE(3); for float up to 6.32 rad they take
// half_angle_of_square instead, below), slerp_long's arc beyond pi/2 and uniform random
// rotations; and of four angles at once (detail::sin_cos4, detail::sin4: the four lanes of one
// vector of doubles, each lane sin_cos's bits), which Euler angles to matrices and quaternions (three
// angles) and slerp's weights (three sines) call. (t - sin t) / t keeps std::sin: glibc's sinf of
// one small argument is shorter. So do quaternion pow (with sin_cos in it, GCC stopped inlining
// pow's arc tangent: 1.25-1.3x slower) and the Euler extraction from a matrix (a latency-bound
// chain: 1.2x slower with Clang).
//
// For float, glibc's sinf and cosf (which GCC merges into one sincosf call) are within 0.56 ulp.
// Here the argument is reduced and both polynomials evaluated in double, inline and without
// branches, and each result rounded once to float (0.500011 ulp measured over every float of
// [-pi, pi], tests/sweep_sincos.cpp; 0.5001 asserted):
//  1. n = nearest integer to |x| 2/pi, by adding 1.5 * 2^52 (the low bits of the sum are n mod 4);
//  2. r = (|x| - n c1) - n c2, Cody-Waite with pi/2 = c1 + c2 + 3.5e-27: c1 has 31 significant
//     bits, so n c1 and the first difference are exact for n < 2^22 (fused or not), and r errs
//     by n 3.5e-27 plus one rounding of n c2 and of the difference. No float of the fast path
//     comes closer to a multiple of pi/2 than 4.2e-9 (2^-27.8, at 0x1.f9cbe2p+7: every multiple
//     n < 2^21 searched in __float128), so r keeps a relative accuracy of 1e-12 there (2e-5 of
//     float's ulp);
//  3. sin r = r + r^3 S(r^2), S of degree 4, and cos r = 1 - r^2/2 + r^4 C(r^2), C of degree 3,
//     on |r| <= pi/4 (mpmath chebyfit, coefficients rounded to double; relative errors 1.9e-14
//     and 1.3e-12), by Estrin's scheme, each rounded to float;
//  4. the quadrant n mod 4 swaps and negates them on the float bits: (sin, cos) of |x| = (s, c),
//     (c, -s), (-s, -c), (-c, s); the sine then takes x's sign, so sin(-x) == -sin(x) and
//     cos(-x) == cos(x) bit for bit, and sin(-0) == -0.
// Every other step errs by about 2^-53 relative, so each float result is the rounding of a value
// within about 1e-12 of the true one (tests/test_sin_cos.cpp: a strided sweep of the fast path
// and the floats nearest every multiple of pi/2 below 2^20, against sinl / cosl).
// Domain of the fast path: |x| <= 2^20 (n < 2^20). Beyond it, and for an infinity or a NaN,
// std::sin and std::cos are called out of line (sin_cos_libm): their values, bit for bit, so an
// infinity gives NaN and a NaN gives NaN, as before. A subnormal x gives (x, 1) exactly.
//
// Speed (docs/performance.md, "The scalar sine and cosine without libm"): the polynomial has about
// the throughput of glibc's sincosf and no call, so independent calls gain most (the axis
// rotations 2-2.5x, the exponential maps 1.45-1.8x); its latency is 4-7 ns above glibc's for
// |x| < pi/4, where glibc skips the reduction, so a long dependent chain of small angles loses
// (spline evaluation 1.15x slower, squad's intermediate point 1.03-1.08x). A branch to skip the
// reduction below pi/4 won that back but cost 30-45% on random angles (mispredicted) and was not
// kept. Neither is the function forced inline: se3_exp and quat exp were 1.2-1.6x slower with it.
//
// double and long double (where no wider type is at hand to round once from), CUDA device code
// (whose sincosf is fast), -ffast-math builds and targets with excess precision call std::sin and
// std::cos.
#ifndef XFORM_DETAIL_SIN_COS_HPP
#define XFORM_DETAIL_SIN_COS_HPP

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "../config.hpp"
#include "bits.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {

// The polynomial path needs double arithmetic evaluated as written: not under -ffast-math (which
// may fold (t + 1.5 * 2^52) - 1.5 * 2^52 back to t) nor with excess precision (x87,
// FLT_EVAL_METHOD != 0); there, and in CUDA device code, sin_cos is std::sin and std::cos.
#if !defined(__CUDA_ARCH__) && !defined(__FAST_MATH__) && (!defined(__FLT_EVAL_METHOD__) || __FLT_EVAL_METHOD__ == 0)
#define XFORM_DETAIL_SIN_COS_POLY 1
#else
#define XFORM_DETAIL_SIN_COS_POLY 0
#endif

/// The sine and cosine of one angle.
template <class T>
struct sin_cos_pair {
    T s;  ///< sin x
    T c;  ///< cos x
};

/// The largest |x| that sin_cos<float> reduces itself (beyond it: std::sin and std::cos).
inline constexpr float sin_cos_fast_limit = 0x1p20f;

/// sin_cos<float>'s rare inputs, out of line: |x| > 2^20, infinities and NaN.
XFORM_HD XFORM_COLD inline sin_cos_pair<float> sin_cos_libm(float x) noexcept { return {std::sin(x), std::cos(x)}; }

#if XFORM_DETAIL_SIN_COS_POLY
/// The reduction and both polynomials of step 1-3 above on ax = |x| (a double, or a vector of
/// doubles lane by lane: the same operations in the same order, so the same values): t, whose
/// low bits are n, and sin r and cos r before their rounding to float.
template <class D>
XFORM_HD XFORM_INLINE void sin_cos_reduced(const D& ax, D& t, D& sr, D& cr) noexcept {
    constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
    constexpr double shift = 0x1.8p52;  // adding it rounds to an integer; low bits: the integer
    // pi/2 = c1 + c2 + 3.5e-27; c1 has 31 significant bits
    constexpr double c1 = 0x1.921fb544p+0, c2 = 0x1.0b4611a626331p-34;
    // (sin r - r) / r^3 = s0 + s1 z + ... + s4 z^4, (cos r - 1 + z / 2) / z^2 = k0 + ... + k3 z^3,
    // z = r^2 in [0, (pi/4)^2]
    constexpr double s0 = -0x1.555555555516bp-3, s1 = 0x1.1111110fd3d39p-7, s2 = -0x1.a019fd9b346d6p-13;
    constexpr double s3 = 0x1.71d9a9f2f92d5p-19, s4 = -0x1.aa285701d01b8p-26;
    constexpr double k0 = 0x1.5555555502cf2p-5, k1 = -0x1.6c16bf54e65aep-10, k2 = 0x1.a015c47c8395cp-16;
    constexpr double k3 = -0x1.25244dcc3a26dp-22;
    t = ax * two_over_pi + shift;
    const D n = t - shift;
    const D r = (ax - n * c1) - n * c2;
    // Estrin's scheme, grouped for the shortest dependency chain from r
    const D z = r * r, z2 = z * z;
    const D ps = ((s0 + s1 * z) + z2 * s2) + z2 * z * (s3 + s4 * z);
    const D pc = (k0 + k1 * z) + z2 * (k2 + k3 * z);
    sr = r + r * z * ps;
    cr = (1.0 - 0.5 * z) + z2 * pc;
}
#endif

/// {std::sin(x), std::cos(x)}. float: reduced and evaluated in double without branches, each
/// rounded once (see the top of this file): 0.500011 ulp measured, 0.5001 asserted, where glibc's sinf
/// and cosf are 0.56 ulp; |x| > 2^20, infinities and NaN are std's values. double, long double
/// and CUDA device code: std::sin and std::cos themselves.
template <class T>
XFORM_HD inline sin_cos_pair<T> sin_cos(T x) noexcept {
#if XFORM_DETAIL_SIN_COS_POLY
    if constexpr (std::is_same_v<T, float>) {
        const double xd = static_cast<double>(x), ax = std::fabs(xd);
        if (!(ax <= static_cast<double>(sin_cos_fast_limit))) return sin_cos_libm(x);  // NaN too
        double t = 0, srd = 0, crd = 0;
        sin_cos_reduced(ax, t, srd, crd);
        std::uint64_t tb = 0;
        std::memcpy(&tb, &t, sizeof tb);
        const float sr = static_cast<float>(srd), cr = static_cast<float>(crd);
        // quadrant q = n mod 4: (sin, cos)(|x|) = (sr, cr), (cr, -sr), (-sr, -cr), (-cr, sr); the
        // sine then takes x's sign. Swaps and signs on the float bits: no branch, no FP work.
        const std::uint32_t odd = static_cast<std::uint32_t>(tb & 1u), half = static_cast<std::uint32_t>(tb >> 1) & 1u;
        const std::uint32_t swap = 0u - odd;  // all ones for odd n
        const std::uint32_t sb = float_bits(sr), cb = float_bits(cr);
        const std::uint32_t sign_s = (half ^ static_cast<std::uint32_t>(std::signbit(xd))) << 31, sign_c = (half ^ odd) << 31;
        return {bits_float(((cb & swap) | (sb & ~swap)) ^ sign_s), bits_float(((sb & swap) | (cb & ~swap)) ^ sign_c)};
    } else {
        return {std::sin(x), std::cos(x)};
    }
#else
    return {std::sin(x), std::cos(x)};
#endif
}

/// The sines and cosines of four angles: s[i] = sin x_i, c[i] = cos x_i.
template <class T>
struct sin_cos_quad {
    T s[4];
    T c[4];
};

/// sin_cos of each of four angles in turn.
template <class T>
XFORM_HD inline sin_cos_quad<T> sin_cos4_each(T x0, T x1, T x2, T x3) noexcept {
    const sin_cos_pair<T> p0 = sin_cos(x0), p1 = sin_cos(x1), p2 = sin_cos(x2), p3 = sin_cos(x3);
    return {{p0.s, p1.s, p2.s, p3.s}, {p0.c, p1.c, p2.c, p3.c}};
}
// Whether sin_cos4<float> evaluates its four lanes in one vector of doubles (the compilers'
// vector extensions, where XFORM_VECTOR_KERNELS: x86 or NEON with GCC 12+ or Clang; 256 bits, two
// 128-bit halves below AVX); else it calls sin_cos four times.
#if XFORM_DETAIL_SIN_COS_POLY && XFORM_VECTOR_KERNELS
#define XFORM_DETAIL_SIN_COS4_VECTOR 1
#else
#define XFORM_DETAIL_SIN_COS4_VECTOR 0
#endif

#if XFORM_DETAIL_SIN_COS4_VECTOR
/// sin_cos4<float>'s rare inputs (a lane beyond 2^20, infinite or NaN), out of line.
XFORM_COLD inline sin_cos_quad<float> sin_cos4_rare(float x0, float x1, float x2, float x3) noexcept {
    return sin_cos4_each(x0, x1, x2, x3);
}
#endif

/// The sines and cosines of four angles at once, each lane sin_cos(x_i)'s values: for float
/// (where XFORM_DETAIL_SIN_COS4_VECTOR), the four reductions and polynomials in one vector of
/// doubles (the same operations as sin_cos's, so the same bits; tests/test_sin_cos.cpp), the
/// quadrant's swap and signs on the doubles' bits before the rounding to float (with which they
/// commute in the default rounding mode, which the reduction assumes too).
/// For about the price of one scalar sin_cos in throughput: Euler angles' three factors and slerp's
/// three sines take one call. Its latency is one sin_cos's (about 21 ns in a dependent loop, where
/// glibc's sinf of an angle below pi/4 takes 8.5), so a chain of them loses: squad, two slerps
/// deep, is 1.1x slower than on glibc's sinf while slerp alone is 1.45x faster. A lane beyond
/// 2^20, infinite or NaN sends all four to sin_cos (std's values there, out of line). double and
/// long double: four std::sin and std::cos.
template <class T>
XFORM_HD inline sin_cos_quad<T> sin_cos4(T x0, T x1, T x2, T x3) noexcept {
#if XFORM_DETAIL_SIN_COS4_VECTOR
    if constexpr (std::is_same_v<T, float>) {
        using f4 = float __attribute__((vector_size(16)));
        using d4 = double __attribute__((vector_size(32)));
        using u4 = std::uint64_t __attribute__((vector_size(32)));
        using w4 = std::uint32_t __attribute__((vector_size(16)));
        const f4 xf = {x0, x1, x2, x3};
        // The fast path's test on the floats' bits: limit - |x| has its sign bit set where |x|
        // exceeds the limit or is NaN (both below 2^31 as integers), and the four lanes are
        // tested by one OR of their two halves.
        w4 xfb;
        std::memcpy(&xfb, &xf, sizeof xfb);
        const w4 axfb = xfb & 0x7fffffffu;
        const w4 over = float_bits(sin_cos_fast_limit) - axfb;
        std::uint64_t halves[2];
        std::memcpy(halves, &over, sizeof halves);
        if ((halves[0] | halves[1]) & 0x8000000080000000u) return sin_cos4_rare(x0, x1, x2, x3);
        const d4 xd = __builtin_convertvector(xf, d4);
        u4 xb;
        std::memcpy(&xb, &xd, sizeof xb);
        constexpr std::uint64_t magnitude = ~(std::uint64_t{1} << 63);
        const u4 axb = xb & magnitude;
        d4 ax;
        std::memcpy(&ax, &axb, sizeof ax);
        d4 t, srd, crd;
        sin_cos_reduced(ax, t, srd, crd);
        u4 tb, sb, cb;
        std::memcpy(&tb, &t, sizeof tb);
        std::memcpy(&sb, &srd, sizeof sb);
        std::memcpy(&cb, &crd, sizeof cb);
        // sin_cos's quadrant step, but on the doubles' bits before their rounding to float: the
        // swap and negation commute with rounding to nearest (which the reduction's 1.5 * 2^52
        // assumes anyway), and no narrowing of n's bits to 32-bit lanes is needed (which cost up to
        // 10%: euler_to_quat 5-10%, slerp 2-3%)
        const u4 swap = 0 - (tb & 1);  // all ones for odd n
        const u4 sign_s = (((tb >> 1) ^ (xb >> 63)) & 1) << 63, sign_c = (((tb >> 1) ^ tb) & 1) << 63;
        const u4 s_bits = ((cb & swap) | (sb & ~swap)) ^ sign_s, c_bits = ((sb & swap) | (cb & ~swap)) ^ sign_c;
        d4 sd, cd;
        std::memcpy(&sd, &s_bits, sizeof sd);
        std::memcpy(&cd, &c_bits, sizeof cd);
        const f4 sf = __builtin_convertvector(sd, f4), cf = __builtin_convertvector(cd, f4);
        return {{sf[0], sf[1], sf[2], sf[3]}, {cf[0], cf[1], cf[2], cf[3]}};
    } else {
        return sin_cos4_each(x0, x1, x2, x3);
    }
#else
    return sin_cos4_each(x0, x1, x2, x3);
#endif
}

/// The sines of four angles: s[i] = sin x_i.
template <class T>
struct sin_quad {
    T s[4];
};
/// The sines of four angles: for float sin_cos4's (the same bits as sin_cos(x_i).s; the cosines'
/// last steps, unused, are dropped by the compiler, though not their polynomial, which odd
/// quadrants' sines take); double and long double: four std::sin.
template <class T>
XFORM_HD inline sin_quad<T> sin4(T x0, T x1, T x2, T x3) noexcept {
    if constexpr (std::is_same_v<T, float>) {
        const sin_cos_quad<T> q = sin_cos4(x0, x1, x2, x3);
        return {{q.s[0], q.s[1], q.s[2], q.s[3]}};
    } else {
        return {{std::sin(x0), std::sin(x1), std::sin(x2), std::sin(x3)}};
    }
}

/// The half-angle sine and cosine of theta from u = theta^2 alone, in double, for u in
/// [0, half_angle_of_square_limit] = [0, 40] (theta <= 6.32: 2 pi, and every float near it, included):
///   k = sin(theta/2) / theta = 1/2 + u P(u),   c = cos(theta/2) = 1 + u Q(u),
/// P of degree 8 and Q of degree 9, Chebyshev fits on [0, 40] (mpmath chebyfit of (f(u) - f(0)) / u,
/// so u = 0 gives 1/2 and 1 exactly; coefficients rounded to double), whose absolute errors are
/// 7.0e-16 and 2.3e-16; the evaluation adds about 5e-16 to k and 1e-15 to c. No square root,
/// division or reduction: the float exponential maps (rotation.hpp's quat_from_rotation_vector
/// and mat3_from_rotation_vector, quat_exp.hpp's exp) take it where exp_by_polynomial<T>,
/// forming u from the float inputs in double (exact squares) and rounding each result once.
/// Outside the domain the values are meaningless (the callers test u first; a NaN u fails that
/// test).
struct half_angle_d {
    double k;  // sin(theta/2) / theta
    double c;  // cos(theta/2)
};
inline constexpr double half_angle_of_square_limit = 40.0;
XFORM_HD XFORM_INLINE half_angle_d half_angle_of_square(double u) noexcept {
    constexpr double p0 = -0x1.5555555555550p-6, p1 = 0x1.1111111110c15p-12, p2 = -0x1.a01a019fe4cefp-20;
    constexpr double p3 = 0x1.71de3a47c0c9fp-28, p4 = -0x1.ae6452f9aa3ccp-37, p5 = 0x1.6123de9776068p-46;
    constexpr double p6 = -0x1.ae68f78a41de8p-56, p7 = 0x1.92f3a785745e5p-66, p8 = -0x1.106c6890b8f50p-76;
    constexpr double q0 = -0x1.0000000000000p-3, q1 = 0x1.5555555555529p-9, q2 = -0x1.6c16c16c159a7p-16;
    constexpr double q3 = 0x1.a01a019fbb86cp-24, q4 = -0x1.27e4fb682a1ecp-32, q5 = 0x1.1eed8c1f5294ep-41;
    constexpr double q6 = -0x1.9396a2b11d2d8p-51, q7 = 0x1.ae678404f04e9p-61, q8 = -0x1.661ec37c12decp-71;
    constexpr double q9 = 0x1.b363a52597855p-82;
    const double u2 = u * u, u4 = u2 * u2, u8 = u4 * u4;
    // Estrin's scheme: a shorter dependency chain than Horner's
    const double p = ((p0 + p1 * u) + u2 * (p2 + p3 * u)) + u4 * ((p4 + p5 * u) + u2 * (p6 + p7 * u)) + u8 * p8;
    const double q = ((q0 + q1 * u) + u2 * (q2 + q3 * u)) + u4 * ((q4 + q5 * u) + u2 * (q6 + q7 * u)) + u8 * (q8 + q9 * u);
    return {0.5 + u * p, 1.0 + u * q};
}
/// True where T's exponential maps take half_angle_of_square for small enough angles: float,
/// where sin_cos has its polynomial (not in CUDA device code, whose double rate may be a small
/// fraction of float's, nor with -ffast-math or excess precision).
template <class T>
inline constexpr bool exp_by_polynomial = std::is_same_v<T, float> && XFORM_DETAIL_SIN_COS_POLY;

} // namespace detail

XFORM_NAMESPACE_END

#endif // XFORM_DETAIL_SIN_COS_HPP
