// xform: internals. The aarch64 kernels: mat4 * vec4, mat4 * mat4 and the rigid inverse on
// 128-bit NEON registers.
//
// Included by mat.hpp; compiled only where XFORM_SIMD_NEON (config.hpp) is 1: 64-bit Arm with GCC
// or Clang. They are written in the compilers' vector extensions, not <arm_neon.h>. A splat
// multiplied into an accumulator compiles to one by-element fmla (`fmla v.4s, a.4s, b.s[k]`). The
// zip shuffles compile to zip1 and zip2.
//
// Only the kernels that pay on aarch64 are here. It has no machine to time on, so what pays is
// judged by llvm-mca's models of three cores (docs/performance.md, "aarch64"):
// - GCC 12 already vectorizes the scalar mat4 * mat4 and mat4 * vec4 into by-element fmla; Clang
//   16 vectorizes them without fusing, with scalar loads;
// - the scalar quaternion product compiles to tbl shuffles with both compilers (quat.hpp takes its
//   vector-extension kernel on aarch64 too);
// - a port of the 128-bit 4x4 inverse and the quaternion rotation modeled slower than the scalar
//   code, so neither is here.
//
// Nothing here is public API. The public functions keep the scalar code as the reference, always
// compiled, and call a kernel only for float, only at run time (XFORM_IS_CONSTANT_EVALUATED()).
// Products are written as `a * b + c` in one expression, so each compiler contracts the kernel as
// it contracts the scalar path (GCC across statements, Clang within one expression).
#ifndef XFORM_DETAIL_SIMD_NEON_HPP
#define XFORM_DETAIL_SIMD_NEON_HPP

#include <cstring>

#include "../config.hpp"

#if XFORM_SIMD_NEON

// Whether `mat4 * mat4` calls the kernel: Clang leaves the scalar product unfused, with 16 scalar
// loads (43 instructions; llvm-mca 20.7 cycles a product on the tsv110 model), where the kernel
// is 23 (10.2). GCC's own vectorization of the scalar product is the kernel's code or better
// (8.2 cycles), as on x86 at the avx2 level.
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
