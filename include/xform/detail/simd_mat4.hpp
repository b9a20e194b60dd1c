// xform: internals. x86 kernels of the float mat4 operations, on the column-major storage of
// mat.hpp (16 floats, 4-byte aligned: unaligned loads and stores only).
//
// Each kernel computes what the scalar reference in mat.hpp computes, term for term in the same
// order: the products sum_k a[k] * b[j][k] as ((a0 b0 + a1 b1) + a2 b2) + a3 b3 (with FMA: one
// product, then three fused multiply-adds). See tests/test_simd.cpp.
#ifndef XFORM_DETAIL_SIMD_MAT4_HPP
#define XFORM_DETAIL_SIMD_MAT4_HPP

#include "simd.hpp"

#if XFORM_SIMD_X86

XFORM_NAMESPACE_BEGIN
namespace detail {
namespace simd {

/// out = m * v: the columns of m scaled by v's elements, broadcast from memory, and summed.
XFORM_INLINE void mat4_mul_vec4(const float* m, const float* v, float* out) noexcept {
    __m128 r = _mm_mul_ps(_mm_loadu_ps(m), _mm_set1_ps(v[0]));
    r = madd(_mm_loadu_ps(m + 4), _mm_set1_ps(v[1]), r);
    r = madd(_mm_loadu_ps(m + 8), _mm_set1_ps(v[2]), r);
    r = madd(_mm_loadu_ps(m + 12), _mm_set1_ps(v[3]), r);
    _mm_storeu_ps(out, r);
}

/// out = a * b (b applies first); out may alias a or b (every input is read before the stores).
XFORM_INLINE void mat4_mul(const float* a, const float* b, float* out) noexcept {
#if XFORM_SIMD_LEVEL >= 4
    // All four columns of the result in one zmm: lane group j holds column j. a's columns are
    // copied into the four 128-bit groups from one load (vshuff32x4: measured faster than four
    // broadcast loads, which also stall on store forwarding in a dependent chain); b[j][k] is
    // splat within group j by an in-lane shuffle. (The maskz forms with a full mask are the plain
    // instructions; the unmasked intrinsics start from _mm512_undefined_ps, which GCC 12 reports
    // as used uninitialized once inlined.)
    constexpr __mmask16 all = 0xFFFF;
    const __m512 az = _mm512_loadu_ps(a);
    const __m512 bz = _mm512_loadu_ps(b);
    const __m512 a0 = _mm512_maskz_shuffle_f32x4(all, az, az, 0x00);
    const __m512 a1 = _mm512_maskz_shuffle_f32x4(all, az, az, 0x55);
    const __m512 a2 = _mm512_maskz_shuffle_f32x4(all, az, az, 0xAA);
    const __m512 a3 = _mm512_maskz_shuffle_f32x4(all, az, az, 0xFF);
    __m512 r = _mm512_mul_ps(a0, _mm512_maskz_permute_ps(all, bz, 0x00));
    r = madd(a1, _mm512_maskz_permute_ps(all, bz, 0x55), r);
    r = madd(a2, _mm512_maskz_permute_ps(all, bz, 0xAA), r);
    r = madd(a3, _mm512_maskz_permute_ps(all, bz, 0xFF), r);
    _mm512_storeu_ps(out, r);
#elif XFORM_SIMD_LEVEL >= 3
    // Two columns of the result per ymm, as above with two 128-bit groups.
    const __m256 a0 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(a));
    const __m256 a1 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(a + 4));
    const __m256 a2 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(a + 8));
    const __m256 a3 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(a + 12));
    const __m256 b01 = _mm256_loadu_ps(b);
    const __m256 b23 = _mm256_loadu_ps(b + 8);
    __m256 r01 = _mm256_mul_ps(a0, _mm256_permute_ps(b01, 0x00));
    __m256 r23 = _mm256_mul_ps(a0, _mm256_permute_ps(b23, 0x00));
    r01 = madd(a1, _mm256_permute_ps(b01, 0x55), r01);
    r23 = madd(a1, _mm256_permute_ps(b23, 0x55), r23);
    r01 = madd(a2, _mm256_permute_ps(b01, 0xAA), r01);
    r23 = madd(a2, _mm256_permute_ps(b23, 0xAA), r23);
    r01 = madd(a3, _mm256_permute_ps(b01, 0xFF), r01);
    r23 = madd(a3, _mm256_permute_ps(b23, 0xFF), r23);
    _mm256_storeu_ps(out, r01);
    _mm256_storeu_ps(out + 8, r23);
#else
    // One column at a time; b's elements broadcast from memory (loads, not shuffles).
    const __m128 a0 = _mm_loadu_ps(a), a1 = _mm_loadu_ps(a + 4), a2 = _mm_loadu_ps(a + 8), a3 = _mm_loadu_ps(a + 12);
    __m128 r[4];
    for (int j = 0; j < 4; ++j) {
        const float* bj = b + 4 * j;
        __m128 c = _mm_mul_ps(a0, _mm_set1_ps(bj[0]));
        c = madd(a1, _mm_set1_ps(bj[1]), c);
        c = madd(a2, _mm_set1_ps(bj[2]), c);
        r[j] = madd(a3, _mm_set1_ps(bj[3]), c);
    }
    for (int j = 0; j < 4; ++j) _mm_storeu_ps(out + 4 * j, r[j]);
#endif
}

} // namespace simd
} // namespace detail
XFORM_NAMESPACE_END

#endif // XFORM_SIMD_X86
#endif // XFORM_DETAIL_SIMD_MAT4_HPP
