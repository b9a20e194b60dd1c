// xform: internals. The x86 SIMD helpers shared by the kernels of detail/simd_*.hpp.
//
// Included only where XFORM_SIMD_X86 (config.hpp) is 1: SSE2 and later (the level decides which
// of the 128, 256 and 512-bit kernels compile). Nothing here is public API; the public functions
// keep the scalar code as the reference, always compiled, and call a kernel only for float, only
// at run time (XFORM_IS_CONSTANT_EVALUATED()), so constexpr evaluation and double never see it.
#ifndef XFORM_DETAIL_SIMD_HPP
#define XFORM_DETAIL_SIMD_HPP

#include <cstddef>
#include <cstdint>

#include "../config.hpp"

#if XFORM_SIMD_X86
// SSE and SSE2 only (about 30 ms to parse, where <immintrin.h>, which the AVX and FMA intrinsics
// need, costs about 450 ms in every translation unit): the kernels are 128-bit, and the fused
// multiply-add is the compiler builtin that _mm_fmadd_ps wraps (GCC and Clang alike).
#include <emmintrin.h>

XFORM_NAMESPACE_BEGIN
namespace detail {
namespace simd {

/// a * b + c: one fused multiply-add where the target has FMA, else a product and a sum (two
/// roundings), the same as the scalar reference compiled for that target.
XFORM_INLINE __m128 madd(__m128 a, __m128 b, __m128 c) noexcept {
#if defined(__FMA__)
    return reinterpret_cast<__m128>(__builtin_ia32_vfmaddps(reinterpret_cast<__v4sf>(a), reinterpret_cast<__v4sf>(b),
                                                             reinterpret_cast<__v4sf>(c)));
#else
    return _mm_add_ps(_mm_mul_ps(a, b), c);
#endif
}

#if XFORM_SIMD_LEVEL >= 3 && defined(__AVX2__) && defined(__FMA__)
/// 8 floats, one 256-bit register, in the compilers' vector extensions (as f32x16 below).
using f32x8 = float __attribute__((vector_size(32)));
using i32x8 = int __attribute__((vector_size(32)));

/// a * b + c with one rounding (vfmadd...ps ymm, the builtin _mm256_fmadd_ps wraps in GCC and
/// Clang); negated operands give the fused a * b - c and c - a * b.
XFORM_INLINE f32x8 madd(f32x8 a, f32x8 b, f32x8 c) noexcept { return __builtin_ia32_vfmaddps256(a, b, c); }
#endif

#if XFORM_SIMD_LEVEL >= 4 && defined(__AVX512F__)
/// 16 floats, one 512-bit register, in the compilers' vector extensions (GCC and Clang), so that
/// the 512-bit kernels need no <immintrin.h>: arithmetic by operators, shuffles by
/// __builtin_shufflevector (the compiler picks vpermps, vshufps or vpermilps).
using f32x16 = float __attribute__((vector_size(64)));
using i32x16 = int __attribute__((vector_size(64)));

/// a * b + c with one rounding (vfmadd...ps zmm: the builtin _mm512_fmadd_ps wraps, in GCC and
/// Clang alike); negate b or c for the fused forms a * b - c and c - a * b, which the compiler
/// folds into vfmsub / vfnmadd. The avx512 level implies FMA (config.hpp).
XFORM_INLINE f32x16 madd(f32x16 a, f32x16 b, f32x16 c) noexcept {
#if defined(__clang__)
    using mask16 = unsigned short;  // the builtins' __mmask16 parameter: unsigned in Clang, signed in GCC
#else
    using mask16 = short;
#endif
    return __builtin_ia32_vfmaddps512_mask(a, b, c, static_cast<mask16>(-1), 4 /* _MM_FROUND_CUR_DIRECTION */);
}
#endif

/// Flips the sign of the lanes whose mask lane is -0.0f (exactly, as scalar negation does).
XFORM_INLINE __m128 flip_sign(__m128 v, __m128 mask) noexcept { return _mm_xor_ps(v, mask); }

/// Copies count floats (or doubles) from src to dst: non-temporal stores (movntps, movntpd) for
/// the 16-byte aligned middle of dst, ordinary stores for the unaligned head (at most 3 floats or
/// 1 double, as dst is aligned to its element) and the tail. The values are copied exactly. Call
/// stream_fence() after the last streamed store, before the output is handed to anyone.
XFORM_INLINE void stream_copy(float* dst, const float* src, std::size_t count) noexcept {
    std::size_t i = 0;
    for (; i < count && (reinterpret_cast<std::uintptr_t>(dst + i) & 15u) != 0; ++i) dst[i] = src[i];
    for (; i + 16 <= count; i += 16) {
        _mm_stream_ps(dst + i, _mm_loadu_ps(src + i));
        _mm_stream_ps(dst + i + 4, _mm_loadu_ps(src + i + 4));
        _mm_stream_ps(dst + i + 8, _mm_loadu_ps(src + i + 8));
        _mm_stream_ps(dst + i + 12, _mm_loadu_ps(src + i + 12));
    }
    for (; i + 4 <= count; i += 4) _mm_stream_ps(dst + i, _mm_loadu_ps(src + i));
    for (; i < count; ++i) dst[i] = src[i];
}
XFORM_INLINE void stream_copy(double* dst, const double* src, std::size_t count) noexcept {
    std::size_t i = 0;
    for (; i < count && (reinterpret_cast<std::uintptr_t>(dst + i) & 15u) != 0; ++i) dst[i] = src[i];
    for (; i + 8 <= count; i += 8) {
        _mm_stream_pd(dst + i, _mm_loadu_pd(src + i));
        _mm_stream_pd(dst + i + 2, _mm_loadu_pd(src + i + 2));
        _mm_stream_pd(dst + i + 4, _mm_loadu_pd(src + i + 4));
        _mm_stream_pd(dst + i + 6, _mm_loadu_pd(src + i + 6));
    }
    for (; i + 2 <= count; i += 2) _mm_stream_pd(dst + i, _mm_loadu_pd(src + i));
    for (; i < count; ++i) dst[i] = src[i];
}
/// Orders the streamed (weakly ordered) stores before every later store (sfence).
XFORM_INLINE void stream_fence() noexcept { _mm_sfence(); }


} // namespace simd
} // namespace detail
XFORM_NAMESPACE_END

#endif // XFORM_SIMD_X86
#endif // XFORM_DETAIL_SIMD_HPP
