// xform: internals. x86 kernels of the float mat4 operations, on the column-major storage of
// mat.hpp (16 floats, 4-byte aligned: unaligned loads and stores only).
//
// Each kernel computes what the scalar reference in mat.hpp / inverse.hpp computes, term for term
// in the same order: the products sum_k a[k] * b[j][k] as ((a0 b0 + a1 b1) + a2 b2) + a3 b3 (with
// FMA: one product, then three fused multiply-adds), the inverse as the adjugate from the 2x2
// minors of columns (a, b) and (c, d) times 1 / det (one division, no rcpps). See tests/test_simd.cpp.
#ifndef XFORM_DETAIL_SIMD_MAT4_HPP
#define XFORM_DETAIL_SIMD_MAT4_HPP

#include <cstring>

#include "simd.hpp"

#if XFORM_SIMD_X86

// Whether `mat4 * mat4` calls the kernel: GCC vectorizes the scalar product of the avx2 and
// avx512 levels by itself and does better than with the kernel (1.15 against 3.0 ns a product,
// and 4.7 against 14.6 ns in a dependent chain, measured in the same run); Clang does not (5.4
// ns), and the kernel gives it 1.24.
#if XFORM_SIMD_LEVEL >= 3 && defined(__GNUC__) && !defined(__clang__)
#define XFORM_SIMD_MAT4_PRODUCT 0
#else
#define XFORM_SIMD_MAT4_PRODUCT 1
#endif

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
/// 256-bit at the avx2 and avx512 levels (with XFORM_VECTOR_SHUFFLE, else the 128-bit form), in
/// vector extensions rather than intrinsics: the AVX
/// intrinsics need <immintrin.h>, about 450 ms of parsing in every translation unit with GCC 12.
XFORM_INLINE void mat4_mul(const float* a, const float* b, float* out) noexcept {
#if XFORM_SIMD_LEVEL >= 3 && XFORM_VECTOR_SHUFFLE
    // Two columns of the result per 256-bit register, in the compilers' vector extensions (GCC and
    // Clang: no <immintrin.h>): a's columns copied into both 128-bit halves, b[j][k] splat within
    // half j, then one product and three multiply-adds (fused as the scalar path is: by the
    // compiler's contraction, so -ffp-contract=off leaves both unfused).
    using v4 = float __attribute__((vector_size(16)));
    using v8 = float __attribute__((vector_size(32)));
    v4 c[4];
    v8 b01, b23;
    std::memcpy(c, a, sizeof c);
    std::memcpy(&b01, b, sizeof b01);
    std::memcpy(&b23, b + 8, sizeof b23);
    const v8 a0 = __builtin_shufflevector(c[0], c[0], 0, 1, 2, 3, 0, 1, 2, 3);
    const v8 a1 = __builtin_shufflevector(c[1], c[1], 0, 1, 2, 3, 0, 1, 2, 3);
    const v8 a2 = __builtin_shufflevector(c[2], c[2], 0, 1, 2, 3, 0, 1, 2, 3);
    const v8 a3 = __builtin_shufflevector(c[3], c[3], 0, 1, 2, 3, 0, 1, 2, 3);
    v8 r01 = a0 * __builtin_shufflevector(b01, b01, 0, 0, 0, 0, 4, 4, 4, 4);
    v8 r23 = a0 * __builtin_shufflevector(b23, b23, 0, 0, 0, 0, 4, 4, 4, 4);
    r01 = a1 * __builtin_shufflevector(b01, b01, 1, 1, 1, 1, 5, 5, 5, 5) + r01;
    r23 = a1 * __builtin_shufflevector(b23, b23, 1, 1, 1, 1, 5, 5, 5, 5) + r23;
    r01 = a2 * __builtin_shufflevector(b01, b01, 2, 2, 2, 2, 6, 6, 6, 6) + r01;
    r23 = a2 * __builtin_shufflevector(b23, b23, 2, 2, 2, 2, 6, 6, 6, 6) + r23;
    r01 = a3 * __builtin_shufflevector(b01, b01, 3, 3, 3, 3, 7, 7, 7, 7) + r01;
    r23 = a3 * __builtin_shufflevector(b23, b23, 3, 3, 3, 3, 7, 7, 7, 7) + r23;
    std::memcpy(out, &r01, sizeof r01);
    std::memcpy(out + 8, &r23, sizeof r23);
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

/// out = the inverse of m by the adjugate, as detail::adjugate (inverse.hpp) computes it: the 2x2
/// minors s_kl of columns (a, b) and t_kl of (c, d), the cofactors from them, det = row 0 of m
/// times column 0 of the adjugate, and the adjugate times 1 / det. Each vector below holds one
/// column of the result: lanes (r0, r1, r2, r3)[j] of the adjugate's rows, r0 and r1 from b, a
/// and the t minors, r2 and r3 from d, c and the s minors.
///
/// Three forms, by level, each computing the same adjugate:
/// - avx512: the whole matrix is one 512-bit register and so is the adjugate, its four columns
///   side by side: 9 one-source permutes of m, 6 minor operations (3 products, 3 fused
///   multiply-subtracts), 3 cofactor ones (a product, 2 fused), 1 sign flip; det in 128 bits
///   (1 permute, 1 product, 2 shuffles, 2 sums), 1 / det by a scalar division, broadcast, 1
///   product: 29 instructions with the load and the store.
/// - avx2: the rows of the adjugate two per 256-bit register, then a transpose: 4 loads with
///   inserts, 12 in-half permutes, 6 minor and 6 cofactor operations, 4 transposing shuffles, det
///   (1 sign flip, 1 product, 2 shuffles, 2 sums), 1 division, broadcast, 1 sign flip, 2
///   products: about 50.
/// - sse2, sse4 (and where the above do not compile): 128 bits, unfused: 19 shuffles, 29
///   products, 16 sums and 4 sign flips, the division, about 75.
/// The 512 and 256-bit forms fuse the minors and cofactors as GCC and Clang contract the scalar
/// expressions (p q - r s as fmsub(p, q, r s), then + u v fused into it): their adjugate is
/// bitwise detail::adjugate's where the scalar path is contracted that way (GCC 12 and Clang 16
/// at -O2 with FMA; tests/test_simd.cpp bounds the difference otherwise). The 128-bit form is
/// not fused even where FMA is available: on AMD Zen 5 the fused form moves every sum onto the
/// two multiply pipes and measured slower (6.2 against 5.5 ns an inverse, where the 256-bit form
/// takes 4.4 and the 512-bit 3.2, in one run).
XFORM_INLINE void mat4_inverse(const float* m, float* out) noexcept {
#if XFORM_SIMD_LEVEL >= 4 && defined(__AVX512F__) && XFORM_VECTOR_SHUFFLE
    f32x16 v;
    std::memcpy(&v, m, sizeof v);  // lanes 0-3: a, 4-7: b, 8-11: c, 12-15: d
    // Within each group of four lanes: P_k = (c_k, c_k, a_k, a_k), Q_k = (d_k, d_k, b_k, b_k), so
    // F_kl = P_k Q_l - P_l Q_k = (t_kl, t_kl, s_kl, s_kl); the factors K_k = (b_k, a_k, d_k, c_k).
#define XFORM_INV_P(k) 8 + k, 8 + k, k, k
#define XFORM_INV_Q(k) 12 + k, 12 + k, 4 + k, 4 + k
#define XFORM_INV_K(k) 4 + k, k, 12 + k, 8 + k
    const f32x16 p2211 = __builtin_shufflevector(v, v, XFORM_INV_P(2), XFORM_INV_P(2), XFORM_INV_P(1), XFORM_INV_P(1));
    const f32x16 p3332 = __builtin_shufflevector(v, v, XFORM_INV_P(3), XFORM_INV_P(3), XFORM_INV_P(3), XFORM_INV_P(2));
    const f32x16 p1000 = __builtin_shufflevector(v, v, XFORM_INV_P(1), XFORM_INV_P(0), XFORM_INV_P(0), XFORM_INV_P(0));
    const f32x16 q3332 = __builtin_shufflevector(v, v, XFORM_INV_Q(3), XFORM_INV_Q(3), XFORM_INV_Q(3), XFORM_INV_Q(2));
    const f32x16 q2211 = __builtin_shufflevector(v, v, XFORM_INV_Q(2), XFORM_INV_Q(2), XFORM_INV_Q(1), XFORM_INV_Q(1));
    const f32x16 q1000 = __builtin_shufflevector(v, v, XFORM_INV_Q(1), XFORM_INV_Q(0), XFORM_INV_Q(0), XFORM_INV_Q(0));
    // The minors each column's cofactors take, in the order of their terms.
    const f32x16 g1 = madd(p2211, q3332, -(p3332 * q2211));  // (F23, F23, F13, F12)
    const f32x16 g2 = madd(p1000, q3332, -(p3332 * q1000));  // (F13, F03, F03, F02)
    const f32x16 g3 = madd(p1000, q2211, -(p2211 * q1000));  // (F12, F02, F01, F01)
    const f32x16 k1 = __builtin_shufflevector(v, v, XFORM_INV_K(1), XFORM_INV_K(0), XFORM_INV_K(0), XFORM_INV_K(0));
    const f32x16 k2 = __builtin_shufflevector(v, v, XFORM_INV_K(2), XFORM_INV_K(2), XFORM_INV_K(1), XFORM_INV_K(1));
    const f32x16 k3 = __builtin_shufflevector(v, v, XFORM_INV_K(3), XFORM_INV_K(3), XFORM_INV_K(3), XFORM_INV_K(2));
#undef XFORM_INV_P
#undef XFORM_INV_Q
#undef XFORM_INV_K
    // (k1 g1 - k2 g2) + k3 g3, then the cofactor signs: lanes 1, 3 of columns 0, 2; 0, 2 of 1, 3.
    const int n = static_cast<int>(0x80000000u);
    const i32x16 sign = {0, n, 0, n, n, 0, n, 0, 0, n, 0, n, n, 0, n, 0};
    const f32x16 adj = reinterpret_cast<f32x16>(reinterpret_cast<i32x16>(madd(k3, g3, madd(k1, g1, -(k2 * g2)))) ^ sign);
    // det = row 0 of m . column 0 of the adjugate, ((p0 + p2) + (p1 + p3)) as below.
    using f32x4 = float __attribute__((vector_size(16)));
    f32x4 p = __builtin_shufflevector(v, v, 0, 4, 8, 12) * __builtin_shufflevector(adj, adj, 0, 1, 2, 3);
    p = p + __builtin_shufflevector(p, p, 2, 3, 0, 1);
    p = p + __builtin_shufflevector(p, p, 1, 0, 3, 2);
    // A scalar 1 / det, then broadcast (a 128-bit vector widened by __builtin_shufflevector goes
    // through memory with GCC 12, a store-forwarding stall that doubled the time).
    const f32x16 r = adj * (1.0f / p[0]);
    std::memcpy(out, &r, sizeof r);
#elif XFORM_SIMD_LEVEL >= 3 && defined(__AVX2__) && defined(__FMA__) && XFORM_VECTOR_SHUFFLE
    // The rows of the adjugate, two per 256-bit register, then a transpose. x = [a | c] and
    // y = [b | d] give the factors, xs = [c | a] and ys = [d | b] the minors, as (t | s), so that
    // every permute stays within its 128-bit half (vpermilps): rows 0 and 2 are
    // (b | d)1 (t | s)1 - (b | d)2 (t | s)2 + (b | d)3 (t | s)3, rows 1 and 3 the same of (a | c),
    // negated.
    using f32x4 = float __attribute__((vector_size(16)));
    using i32x4 = int __attribute__((vector_size(16)));
    f32x4 a, b, c, d;
    std::memcpy(&a, m, sizeof a);
    std::memcpy(&b, m + 4, sizeof b);
    std::memcpy(&c, m + 8, sizeof c);
    std::memcpy(&d, m + 12, sizeof d);
    const f32x8 x = __builtin_shufflevector(a, c, 0, 1, 2, 3, 4, 5, 6, 7);
    const f32x8 y = __builtin_shufflevector(b, d, 0, 1, 2, 3, 4, 5, 6, 7);
    const f32x8 xs = __builtin_shufflevector(c, a, 0, 1, 2, 3, 4, 5, 6, 7);
    const f32x8 ys = __builtin_shufflevector(d, b, 0, 1, 2, 3, 4, 5, 6, 7);
#define XFORM_INV_H(v, i, j, k, l) __builtin_shufflevector(v, v, i, j, k, l, 4 + i, 4 + j, 4 + k, 4 + l)
    const f32x8 x2211 = XFORM_INV_H(xs, 2, 2, 1, 1), x3332 = XFORM_INV_H(xs, 3, 3, 3, 2), x1000 = XFORM_INV_H(xs, 1, 0, 0, 0);
    const f32x8 y2211 = XFORM_INV_H(ys, 2, 2, 1, 1), y3332 = XFORM_INV_H(ys, 3, 3, 3, 2), y1000 = XFORM_INV_H(ys, 1, 0, 0, 0);
    const f32x8 g1 = madd(x2211, y3332, -(x3332 * y2211));  // (t23, t23, t13, t12 | s...)
    const f32x8 g2 = madd(x1000, y3332, -(x3332 * y1000));  // (t13, t03, t03, t02 | s...)
    const f32x8 g3 = madd(x1000, y2211, -(x2211 * y1000));  // (t12, t02, t01, t01 | s...)
    const f32x8 b1 = XFORM_INV_H(y, 1, 0, 0, 0), b2 = XFORM_INV_H(y, 2, 2, 1, 1), b3 = XFORM_INV_H(y, 3, 3, 3, 2);
    const f32x8 a1 = XFORM_INV_H(x, 1, 0, 0, 0), a2 = XFORM_INV_H(x, 2, 2, 1, 1), a3 = XFORM_INV_H(x, 3, 3, 3, 2);
#undef XFORM_INV_H
    // Rows 0 | 2 and -(rows 1 | 3), each but for the signs of lanes 1 and 3: the negation exact,
    // as -((p - r) + u) rounds as (r - p) - u (the same products fused).
    const f32x8 e = madd(b3, g3, madd(b1, g1, -(b2 * g2)));
    const f32x8 f = madd(-a3, g3, madd(-a1, g1, a2 * g2));
    // Transposed: columns (0 | 1) and (2 | 3), columns 1 and 3 negated (the lanes 1, 3 above).
    const f32x8 lo = __builtin_shufflevector(e, f, 0, 8, 1, 9, 4, 12, 5, 13);
    const f32x8 hi = __builtin_shufflevector(e, f, 2, 10, 3, 11, 6, 14, 7, 15);
    const f32x8 c01 = __builtin_shufflevector(lo, lo, 0, 1, 4, 5, 2, 3, 6, 7);
    const f32x8 c23 = __builtin_shufflevector(hi, hi, 0, 1, 4, 5, 2, 3, 6, 7);
    // det = row 0 of the adjugate . column 0 of m (row 0: e's low half, lanes 1 and 3 negated),
    // ((p0 + p2) + (p1 + p3)); one scalar division, broadcast, negated for columns 1 and 3.
    const int n = static_cast<int>(0x80000000u);
    f32x4 p = reinterpret_cast<f32x4>(reinterpret_cast<i32x4>(a) ^ i32x4{0, n, 0, n}) * __builtin_shufflevector(e, e, 0, 1, 2, 3);
    p = p + __builtin_shufflevector(p, p, 2, 3, 0, 1);
    p = p + __builtin_shufflevector(p, p, 1, 0, 3, 2);
    const float inv_det = 1.0f / p[0];
    const f32x8 s = reinterpret_cast<f32x8>(reinterpret_cast<i32x8>(f32x8{inv_det, inv_det, inv_det, inv_det, inv_det, inv_det, inv_det, inv_det}) ^
                                            i32x8{0, 0, 0, 0, n, n, n, n});
    const f32x8 r01 = c01 * s, r23 = c23 * s;
    std::memcpy(out, &r01, sizeof r01);
    std::memcpy(out + 8, &r23, sizeof r23);
#else
    const __m128 a = _mm_loadu_ps(m), b = _mm_loadu_ps(m + 4), c = _mm_loadu_ps(m + 8), d = _mm_loadu_ps(m + 12);
    const __m128 ab_xy = _mm_unpacklo_ps(a, b);  // (a.x, b.x, a.y, b.y)
    const __m128 cd_xy = _mm_unpacklo_ps(c, d);  // (c.x, d.x, c.y, d.y)
    const __m128 ab_zw = _mm_unpackhi_ps(a, b);  // (a.z, b.z, a.w, b.w)
    const __m128 cd_zw = _mm_unpackhi_ps(c, d);  // (c.z, d.z, c.w, d.w)
    // P_k = (c_k, c_k, a_k, a_k), Q_k = (d_k, d_k, b_k, b_k): F_kl = P_k Q_l - P_l Q_k is
    // (t_kl, t_kl, s_kl, s_kl).
    const __m128 px = _mm_shuffle_ps(cd_xy, ab_xy, _MM_SHUFFLE(0, 0, 0, 0));
    const __m128 qx = _mm_shuffle_ps(cd_xy, ab_xy, _MM_SHUFFLE(1, 1, 1, 1));
    const __m128 py = _mm_shuffle_ps(cd_xy, ab_xy, _MM_SHUFFLE(2, 2, 2, 2));
    const __m128 qy = _mm_shuffle_ps(cd_xy, ab_xy, _MM_SHUFFLE(3, 3, 3, 3));
    const __m128 pz = _mm_shuffle_ps(cd_zw, ab_zw, _MM_SHUFFLE(0, 0, 0, 0));
    const __m128 qz = _mm_shuffle_ps(cd_zw, ab_zw, _MM_SHUFFLE(1, 1, 1, 1));
    const __m128 pw = _mm_shuffle_ps(cd_zw, ab_zw, _MM_SHUFFLE(2, 2, 2, 2));
    const __m128 qw = _mm_shuffle_ps(cd_zw, ab_zw, _MM_SHUFFLE(3, 3, 3, 3));
    const __m128 f01 = _mm_sub_ps(_mm_mul_ps(px, qy), _mm_mul_ps(py, qx));
    const __m128 f02 = _mm_sub_ps(_mm_mul_ps(px, qz), _mm_mul_ps(pz, qx));
    const __m128 f03 = _mm_sub_ps(_mm_mul_ps(px, qw), _mm_mul_ps(pw, qx));
    const __m128 f12 = _mm_sub_ps(_mm_mul_ps(py, qz), _mm_mul_ps(pz, qy));
    const __m128 f13 = _mm_sub_ps(_mm_mul_ps(py, qw), _mm_mul_ps(pw, qy));
    const __m128 f23 = _mm_sub_ps(_mm_mul_ps(pz, qw), _mm_mul_ps(pw, qz));
    // K' = (b_k, a_k, d_k, c_k): the factors of the cofactors, lane by lane.
    const __m128 xs = _mm_shuffle_ps(ab_xy, cd_xy, _MM_SHUFFLE(0, 1, 0, 1));
    const __m128 ys = _mm_shuffle_ps(ab_xy, cd_xy, _MM_SHUFFLE(2, 3, 2, 3));
    const __m128 zs = _mm_shuffle_ps(ab_zw, cd_zw, _MM_SHUFFLE(0, 1, 0, 1));
    const __m128 ws = _mm_shuffle_ps(ab_zw, cd_zw, _MM_SHUFFLE(2, 3, 2, 3));
    const __m128 odd = _mm_castsi128_ps(_mm_set_epi32(int(0x80000000u), 0, int(0x80000000u), 0));   // -(lanes 1, 3)
    const __m128 even = _mm_castsi128_ps(_mm_set_epi32(0, int(0x80000000u), 0, int(0x80000000u)));  // -(lanes 0, 2)
    const __m128 c0 = flip_sign(_mm_add_ps(_mm_sub_ps(_mm_mul_ps(ys, f23), _mm_mul_ps(zs, f13)), _mm_mul_ps(ws, f12)), odd);
    const __m128 c1 = flip_sign(_mm_add_ps(_mm_sub_ps(_mm_mul_ps(xs, f23), _mm_mul_ps(zs, f03)), _mm_mul_ps(ws, f02)), even);
    const __m128 c2 = flip_sign(_mm_add_ps(_mm_sub_ps(_mm_mul_ps(xs, f13), _mm_mul_ps(ys, f03)), _mm_mul_ps(ws, f01)), odd);
    const __m128 c3 = flip_sign(_mm_add_ps(_mm_sub_ps(_mm_mul_ps(xs, f12), _mm_mul_ps(ys, f02)), _mm_mul_ps(zs, f01)), even);
    // det = (m * adj)[0][0] = row 0 of m . column 0 of the adjugate, in every lane.
    const __m128 row0 = _mm_movelh_ps(ab_xy, cd_xy);  // (a.x, b.x, c.x, d.x)
    __m128 p = _mm_mul_ps(row0, c0);
    p = _mm_add_ps(p, _mm_shuffle_ps(p, p, _MM_SHUFFLE(1, 0, 3, 2)));
    p = _mm_add_ps(p, _mm_shuffle_ps(p, p, _MM_SHUFFLE(2, 3, 0, 1)));
    const __m128 inv_det = _mm_div_ps(_mm_set1_ps(1.0f), p);
    _mm_storeu_ps(out, _mm_mul_ps(c0, inv_det));
    _mm_storeu_ps(out + 4, _mm_mul_ps(c1, inv_det));
    _mm_storeu_ps(out + 8, _mm_mul_ps(c2, inv_det));
    _mm_storeu_ps(out + 12, _mm_mul_ps(c3, inv_det));
#endif
}

/// out = the affine inverse of m, [L^-1, -L^-1 t; 0 1], as inverse.hpp's affine_inverse: the rows
/// of L^-1 as the cross products (c1 x c2, c2 x c0, c0 x c1), each a.yzx b.zxy - a.zxy b.yzx as
/// the scalar cross, det = (c0.x r0.x + c0.y r0.y) + c0.z r0.z, one division, the rows scaled and
/// transposed into columns (lane 3 from a zero row), then -((l0 tx + l1 ty) + l2 tz) with lane 3
/// set to 1: each product and sum its own operation, as the scalar path's. The last row of m is
/// not read into any result lane (its lanes are computed and dropped).
XFORM_INLINE void mat4_affine_inverse(const float* m, float* out) noexcept {
    const __m128 c0 = _mm_loadu_ps(m), c1 = _mm_loadu_ps(m + 4), c2 = _mm_loadu_ps(m + 8), c3 = _mm_loadu_ps(m + 12);
    const auto yzx = [](__m128 v) { return _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 0, 2, 1)); };
    const auto zxy = [](__m128 v) { return _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 1, 0, 2)); };
    const auto cross = [&](__m128 a, __m128 b) { return _mm_sub_ps(_mm_mul_ps(yzx(a), zxy(b)), _mm_mul_ps(zxy(a), yzx(b))); };
    const __m128 r0 = cross(c1, c2), r1 = cross(c2, c0), r2 = cross(c0, c1);
    const __m128 p = _mm_mul_ps(c0, r0);
    const __m128 det = _mm_add_ss(_mm_add_ss(p, _mm_shuffle_ps(p, p, _MM_SHUFFLE(1, 1, 1, 1))), _mm_movehl_ps(p, p));
    const __m128 inv = _mm_div_ss(_mm_set_ss(1.0f), det);
    const __m128 inv4 = _mm_shuffle_ps(inv, inv, _MM_SHUFFLE(0, 0, 0, 0));
    const __m128 s0 = _mm_mul_ps(r0, inv4), s1 = _mm_mul_ps(r1, inv4), s2 = _mm_mul_ps(r2, inv4);  // rows of L^-1
    const __m128 zero = _mm_setzero_ps();
    const __m128 t0 = _mm_unpacklo_ps(s0, s1), t1 = _mm_unpacklo_ps(s2, zero);  // (s0x s1x s0y s1y), (s2x 0 s2y 0)
    const __m128 t2 = _mm_unpackhi_ps(s0, s1), t3 = _mm_unpackhi_ps(s2, zero);  // (s0z s1z . .), (s2z 0 . 0)
    const __m128 l0 = _mm_movelh_ps(t0, t1), l1 = _mm_movehl_ps(t1, t0), l2 = _mm_movelh_ps(t2, t3);  // columns, lane 3: 0
    const __m128 u = _mm_add_ps(_mm_add_ps(_mm_mul_ps(l0, _mm_shuffle_ps(c3, c3, 0x00)), _mm_mul_ps(l1, _mm_shuffle_ps(c3, c3, 0x55))),
                                _mm_mul_ps(l2, _mm_shuffle_ps(c3, c3, 0xaa)));  // L^-1 t (lane 3: 0 or NaN)
    const __m128 xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
    const __m128 t = _mm_or_ps(_mm_and_ps(_mm_xor_ps(u, _mm_set1_ps(-0.0f)), xyz), _mm_set_ps(1.0f, 0.0f, 0.0f, 0.0f));
    _mm_storeu_ps(out, l0);
    _mm_storeu_ps(out + 4, l1);
    _mm_storeu_ps(out + 8, l2);
    _mm_storeu_ps(out + 12, t);
}

/// out = the rigid inverse of m, (R^T, -R^T t), as inverse.hpp's rigid_inverse: the 4x4 transpose
/// of m's columns by unpacks and moves (R^T's columns with t's components in lane 3, cleared),
/// then -(R^T t) as ((r0 tx + r1 ty) + r2 tz) negated, each product and sum its own operation as
/// in the scalar path (mat3 * vec3 through vec3's operators), lane 3 set to 1.
XFORM_INLINE void mat4_rigid_inverse(const float* m, float* out) noexcept {
    const __m128 c0 = _mm_loadu_ps(m), c1 = _mm_loadu_ps(m + 4), c2 = _mm_loadu_ps(m + 8), c3 = _mm_loadu_ps(m + 12);
    const __m128 t0 = _mm_unpacklo_ps(c0, c1), t1 = _mm_unpacklo_ps(c2, c3);  // (c0x c1x c0y c1y), (c2x c3x c2y c3y)
    const __m128 t2 = _mm_unpackhi_ps(c0, c1), t3 = _mm_unpackhi_ps(c2, c3);  // (c0z c1z . .), (c2z c3z . .)
    const __m128 xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));          // lanes 0-2 kept, 3 cleared
    const __m128 r0 = _mm_and_ps(_mm_movelh_ps(t0, t1), xyz);                   // (R00 R01 R02 0): row 0 of R
    const __m128 r1 = _mm_and_ps(_mm_movehl_ps(t1, t0), xyz);                   // row 1
    const __m128 r2 = _mm_and_ps(_mm_movelh_ps(t2, t3), xyz);                   // row 2
    const __m128 p0 = _mm_mul_ps(r0, _mm_shuffle_ps(c3, c3, 0x00));
    const __m128 p1 = _mm_mul_ps(r1, _mm_shuffle_ps(c3, c3, 0x55));
    const __m128 p2 = _mm_mul_ps(r2, _mm_shuffle_ps(c3, c3, 0xaa));
    const __m128 u = _mm_add_ps(_mm_add_ps(p0, p1), p2);                       // R^T t (lane 3: 0 or NaN)
    const __m128 neg = _mm_xor_ps(u, _mm_set1_ps(-0.0f));
    const __m128 t = _mm_or_ps(_mm_and_ps(neg, xyz), _mm_set_ps(1.0f, 0.0f, 0.0f, 0.0f));
    _mm_storeu_ps(out, r0);
    _mm_storeu_ps(out + 4, r1);
    _mm_storeu_ps(out + 8, r2);
    _mm_storeu_ps(out + 12, t);
}

} // namespace simd
} // namespace detail
XFORM_NAMESPACE_END

#endif // XFORM_SIMD_X86
#endif // XFORM_DETAIL_SIMD_MAT4_HPP
