// xform: internals. The aarch64 kernels: mat4 * vec4, mat4 * mat4, the general and the rigid
// 4x4 inverse, on 128-bit NEON registers.
//
// Included by mat.hpp; compiled only where XFORM_SIMD_NEON (config.hpp) is 1: 64-bit Arm with GCC
// 12+ or Clang (XFORM_VECTOR_SHUFFLE). They are written in the compilers' vector extensions, not <arm_neon.h>: a splat
// multiplied into an accumulator compiles to one by-element fmla (`fmla v.4s, a.4s, b.s[k]`), and
// the shuffles are the ones NEON has as single instructions (zip1, zip2, ext, rev64, dup).
//
// Only the kernels that pay on aarch64 are here. With no Arm machine to time them on, what pays
// is judged by llvm-mca's models of three cores (scripts/mca-aarch64.sh; docs/performance.md,
// "aarch64"):
// - GCC 12 vectorizes the scalar mat4 * mat4 and mat4 * vec4 into by-element fmla already; Clang
//   16 vectorizes them without fusing, with scalar loads;
// - the scalar adjugate is 112 (GCC) and 131 (Clang) instructions, the kernel 65-70;
// - the scalar quaternion product compiles to tbl shuffles with both compilers (quat.hpp takes
//   its vector-extension kernel on aarch64 too);
// - a port of the x86 quaternion rotation kernel models 2.7-5.7x slower than the scalar code on
//   every model; one of the quaternion-to-matrix kernel 1.06-1.27x faster on neoverse-n2 and
//   apple-a14 but 1.7-2.5x slower on cortex-a57. Neither runs here.
//
// Nothing here is public API. The public functions keep the scalar code as the reference, always
// compiled, and call a kernel only for float, only at run time (XFORM_IS_CONSTANT_EVALUATED()).
// Products are written as `a * b + c` in one expression, as the scalar expressions are; whether a
// kernel is then bitwise its scalar path depends on how the compiler contracts the scalar code,
// which tests/test_simd.cpp checks per compiler: GCC's products and Clang's adjugate and rigid
// translation are bitwise; Clang leaves the scalar products unfused (most results differ, within
// contraction) and GCC contracts the scalar adjugate otherwise (within the adjugate bound).
#ifndef XFORM_DETAIL_SIMD_NEON_HPP
#define XFORM_DETAIL_SIMD_NEON_HPP

#include <cstring>

#include "../config.hpp"

#if XFORM_SIMD_NEON

// Whether `mat4 * mat4` calls the kernel: Clang leaves the scalar product unfused, with 16 scalar
// loads (43 instructions; llvm-mca 16.6 / 42.1 / 14.2 cycles a product on the neoverse-n2,
// cortex-a57 and apple-a14 models), where the kernel is 23 (10.2 / 18.3 / 6.2). GCC's own
// vectorization of the scalar product is the kernel's code or better (23 instructions, 10.1 /
// 16.2 / 5.5 cycles), as on x86 at the avx2 level.
#if defined(__clang__)
#define XFORM_SIMD_MAT4_PRODUCT 1
#else
#define XFORM_SIMD_MAT4_PRODUCT 0
#endif

XFORM_NAMESPACE_BEGIN
namespace detail {
namespace simd {

using f32x4 = float __attribute__((vector_size(16)));

XFORM_INLINE f32x4 load4(const float* p) noexcept {
    f32x4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
XFORM_INLINE void store4(float* p, f32x4 v) noexcept { std::memcpy(p, &v, sizeof v); }
/// Lane k of v in every lane; as a factor of a product, the by-element form of fmul and fmla.
template <int K>
XFORM_INLINE f32x4 splat(f32x4 v) noexcept {
    return __builtin_shufflevector(v, v, K, K, K, K);
}

/// out = m * v: the columns of m times v's lanes, summed in the scalar path's order.
XFORM_INLINE void mat4_mul_vec4(const float* m, const float* v, float* out) noexcept {
    const f32x4 x = load4(v);
    f32x4 r = load4(m) * splat<0>(x);
    r = load4(m + 4) * splat<1>(x) + r;
    r = load4(m + 8) * splat<2>(x) + r;
    r = load4(m + 12) * splat<3>(x) + r;
    store4(out, r);
}

/// out = a * b (b applies first), a column at a time; out may alias a or b (every input is read
/// before the stores).
XFORM_INLINE void mat4_mul(const float* a, const float* b, float* out) noexcept {
    const f32x4 a0 = load4(a), a1 = load4(a + 4), a2 = load4(a + 8), a3 = load4(a + 12);
    f32x4 r[4];
    for (int j = 0; j < 4; ++j) {
        const f32x4 x = load4(b + 4 * j);
        f32x4 c = a0 * splat<0>(x);
        c = a1 * splat<1>(x) + c;
        c = a2 * splat<2>(x) + c;
        r[j] = a3 * splat<3>(x) + c;
    }
    for (int j = 0; j < 4; ++j) store4(out + 4 * j, r[j]);
}

/// out = the inverse of m by the adjugate, as detail::adjugate (inverse.hpp) computes it, in the
/// x86 128-bit kernel's layout (detail/simd_mat4.hpp) with every shuffle a zip, ext or rev64:
/// P_k = (c_k, c_k, a_k, a_k) and Q_k = (d_k, d_k, b_k, b_k) from the zips of (c, a) and (d, b),
/// so F_kl = P_k Q_l - P_l Q_k holds the minors (t_kl, t_kl, s_kl, s_kl); the cofactor factors
/// (b_k, a_k, d_k, c_k) from the same zips; each vector below one column of the adjugate; det =
/// row 0 of m times column 0; one division; four products. 20 shuffles, 12 + 12 multiply(-add)s
/// for the minors and cofactors, 4 sign flips, 3 for det. The minors and cofactors are written as
/// the scalar expressions are: Clang contracts them alike (the adjugate is bitwise the scalar
/// one), GCC contracts the scalar adjugate otherwise (within the bound of tests/test_simd.cpp).
XFORM_INLINE void mat4_inverse(const float* m, float* out) noexcept {
    const f32x4 a = load4(m), b = load4(m + 4), c = load4(m + 8), d = load4(m + 12);
    const f32x4 x = __builtin_shufflevector(c, a, 0, 4, 1, 5);   // (c.x, a.x, c.y, a.y): zip1
    const f32x4 xh = __builtin_shufflevector(c, a, 2, 6, 3, 7);  // (c.z, a.z, c.w, a.w): zip2
    const f32x4 y = __builtin_shufflevector(d, b, 0, 4, 1, 5);   // (d.x, b.x, d.y, b.y)
    const f32x4 yh = __builtin_shufflevector(d, b, 2, 6, 3, 7);  // (d.z, b.z, d.w, b.w)
    const f32x4 px = __builtin_shufflevector(x, x, 0, 0, 1, 1), py = __builtin_shufflevector(x, x, 2, 2, 3, 3);
    const f32x4 pz = __builtin_shufflevector(xh, xh, 0, 0, 1, 1), pw = __builtin_shufflevector(xh, xh, 2, 2, 3, 3);
    const f32x4 qx = __builtin_shufflevector(y, y, 0, 0, 1, 1), qy = __builtin_shufflevector(y, y, 2, 2, 3, 3);
    const f32x4 qz = __builtin_shufflevector(yh, yh, 0, 0, 1, 1), qw = __builtin_shufflevector(yh, yh, 2, 2, 3, 3);
    const f32x4 f01 = px * qy - py * qx, f02 = px * qz - pz * qx, f03 = px * qw - pw * qx;
    const f32x4 f12 = py * qz - pz * qy, f13 = py * qw - pw * qy, f23 = pz * qw - pw * qz;
    // (b_k, a_k, d_k, c_k): the zip of (y, x) is (d_k, c_k, b_k, a_k), its halves swapped (ext).
    const f32x4 kx = __builtin_shufflevector(y, x, 0, 4, 1, 5), ky = __builtin_shufflevector(y, x, 2, 6, 3, 7);
    const f32x4 kz = __builtin_shufflevector(yh, xh, 0, 4, 1, 5), kw = __builtin_shufflevector(yh, xh, 2, 6, 3, 7);
    const f32x4 xs = __builtin_shufflevector(kx, kx, 2, 3, 0, 1), ys = __builtin_shufflevector(ky, ky, 2, 3, 0, 1);
    const f32x4 zs = __builtin_shufflevector(kz, kz, 2, 3, 0, 1), ws = __builtin_shufflevector(kw, kw, 2, 3, 0, 1);
    using u32x4 = unsigned __attribute__((vector_size(16)));
    constexpr unsigned n = 0x80000000u;  // the sign bit: xor negates exactly
    const u32x4 odd = {0, n, 0, n}, even = {n, 0, n, 0};
    const f32x4 c0 = reinterpret_cast<f32x4>(reinterpret_cast<u32x4>(ys * f23 - zs * f13 + ws * f12) ^ odd);
    const f32x4 c1 = reinterpret_cast<f32x4>(reinterpret_cast<u32x4>(xs * f23 - zs * f03 + ws * f02) ^ even);
    const f32x4 c2 = reinterpret_cast<f32x4>(reinterpret_cast<u32x4>(xs * f13 - ys * f03 + ws * f01) ^ odd);
    const f32x4 c3 = reinterpret_cast<f32x4>(reinterpret_cast<u32x4>(xs * f12 - ys * f02 + zs * f01) ^ even);
    // det = row 0 of m . column 0 of the adjugate; row 0 = (a.x, b.x, c.x, d.x) is xs's pairs swapped.
    f32x4 p = __builtin_shufflevector(xs, xs, 1, 0, 3, 2) * c0;
    p = p + __builtin_shufflevector(p, p, 2, 3, 0, 1);
    p = p + __builtin_shufflevector(p, p, 1, 0, 3, 2);
    const float inv_det = 1.0f / p[0];
    store4(out, c0 * inv_det);
    store4(out + 4, c1 * inv_det);
    store4(out + 8, c2 * inv_det);
    store4(out + 12, c3 * inv_det);
}

/// out = the rigid inverse of m, (R^T, -R^T t), as inverse.hpp's rigid_inverse: R's transpose by
/// zips against a zero column (so lane 3 of each row is 0), then -(R^T t) as
/// ((r0 tx + r1 ty) + r2 tz) negated, each product and sum a statement of its own as in the scalar
/// path (mat3 * vec3 through vec3's operators), lane 3 set to 1.
XFORM_INLINE void mat4_rigid_inverse(const float* m, float* out) noexcept {
    const f32x4 c0 = load4(m), c1 = load4(m + 4), c2 = load4(m + 8), c3 = load4(m + 12);
    const f32x4 zero = {0.0f, 0.0f, 0.0f, 0.0f};
    const f32x4 t0 = __builtin_shufflevector(c0, c1, 0, 4, 1, 5), t1 = __builtin_shufflevector(c2, zero, 0, 4, 1, 5);
    const f32x4 t2 = __builtin_shufflevector(c0, c1, 2, 6, 3, 7), t3 = __builtin_shufflevector(c2, zero, 2, 6, 3, 7);
    const f32x4 r0 = __builtin_shufflevector(t0, t1, 0, 1, 4, 5);  // (R00 R01 R02 0): row 0 of R
    const f32x4 r1 = __builtin_shufflevector(t0, t1, 2, 3, 6, 7);  // row 1
    const f32x4 r2 = __builtin_shufflevector(t2, t3, 0, 1, 4, 5);  // row 2
    const f32x4 p0 = r0 * splat<0>(c3);
    const f32x4 p1 = r1 * splat<1>(c3);
    const f32x4 p2 = r2 * splat<2>(c3);
    const f32x4 s = p0 + p1;
    const f32x4 u = s + p2;  // R^T t (lane 3: 0 or NaN)
    f32x4 t = -u;
    t[3] = 1.0f;
    store4(out, r0);
    store4(out + 4, r1);
    store4(out + 8, r2);
    store4(out + 12, t);
}

} // namespace simd
} // namespace detail
XFORM_NAMESPACE_END

#endif // XFORM_SIMD_NEON
#endif // XFORM_DETAIL_SIMD_NEON_HPP
