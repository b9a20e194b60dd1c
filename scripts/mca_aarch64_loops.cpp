// The loops scripts/mca-aarch64.sh compiles for aarch64 and hands to llvm-mca: per operation, the
// scalar reference path and the kernel (or a candidate port that the library does not use), each
// the body of a loop over arrays, marked as an llvm-mca region. Not built by CMake.
//
// The candidates are copies of two x86 kernels written in vector extensions (quat.hpp's
// rotate_simd, rotation.hpp's mat3_from_quat_times_simd), which compile for aarch64 as they are;
// docs/performance.md ("aarch64") says why neither is enabled there.
#include <xform/xform.hpp>

#if !XFORM_SIMD_NEON
#error "compile for aarch64 (scripts/mca-aarch64.sh)"
#endif

namespace xform {
inline namespace XFORM_ABI_NAMESPACE {
namespace candidate {
[[nodiscard]] XFORM_INLINE vec3<float> rotate_candidate(const quat<float>& q, const vec3<float>& v) noexcept {
    using v4 = float __attribute__((vector_size(16)));
    using v2d = double __attribute__((vector_size(16)));
    v4 u;
    __builtin_memcpy(&u, &q, sizeof u);
    double xy;
    __builtin_memcpy(&xy, &v, sizeof xy);  // the bytes of v.x and v.y
    const v2d lo = {xy, 0.0};
    const v4 zv = {v.z, 0.0f, 0.0f, 0.0f};
    const v4 p = __builtin_shufflevector(reinterpret_cast<v4>(lo), zv, 0, 1, 4, 5);  // (x, y, z, 0)
    const v4 u_yzx = __builtin_shufflevector(u, u, 1, 2, 0, 3), u_zxy = __builtin_shufflevector(u, u, 2, 0, 1, 3);
    const v4 w = __builtin_shufflevector(u, u, 3, 3, 3, 3);
    const v4 c = u_yzx * __builtin_shufflevector(p, p, 2, 0, 1, 3) - u_zxy * __builtin_shufflevector(p, p, 1, 2, 0, 3);
    const v4 t = c * 2.0f;
    const v4 tw = t * w;
    const v4 s = p + tw;
    const v4 d = u_yzx * __builtin_shufflevector(t, t, 2, 0, 1, 3) - u_zxy * __builtin_shufflevector(t, t, 1, 2, 0, 3);
    const v4 r = s + d;
    vec3<float> out(uninit);
    const double rxy = reinterpret_cast<v2d>(r)[0];
    __builtin_memcpy(static_cast<void*>(&out), &rxy, sizeof rxy);  // out.x and out.y
    out.z = r[2];
    return out;
}
[[nodiscard]] XFORM_INLINE mat3<float> mat3_from_quat_times_candidate(const quat<float>& q, float s) noexcept {
    using v4 = float __attribute__((vector_size(16)));
    v4 u;
    __builtin_memcpy(&u, &q, sizeof u);
    const v4 sq = u * u;  // (xx, yy, zz, ww)
    const v4 ws = __builtin_shufflevector(sq, sq, 3, 3, 3, 3) + sq;  // (ww + xx, ww + yy, ww + zz, .)
    const v4 rs = __builtin_shufflevector(sq, sq, 1, 0, 0, 3) + __builtin_shufflevector(sq, sq, 2, 2, 1, 3);  // (yy + zz, xx + zz, xx + yy, .)
    const v4 a = __builtin_shufflevector(u, u, 0, 0, 1, 3) * __builtin_shufflevector(u, u, 1, 2, 2, 3);  // (xy, xz, yz, .)
    const v4 b = __builtin_shufflevector(u, u, 3, 3, 3, 3) * __builtin_shufflevector(u, u, 2, 1, 0, 3);  // (wz, wy, wx, .)
    const v4 d = ws - rs;
    const v4 p = a + b;  // (xy + wz, xz + wy, yz + wx)
    const v4 m = a - b;  // (xy - wz, xz - wy, yz - wx)
    const float s2 = s + s;
    const v4 ds = d * s, ps = p * s2, ms = m * s2;
    // Column-major: (d0, p0, m1 | m0, d1, p2 | p1, m2, d2).
    const v4 t = __builtin_shufflevector(ds, ps, 0, 4, 1, 5);  // (d0, p0, d1, p1)
    const v4 v0 = __builtin_shufflevector(t, ms, 0, 1, 5, 4);  // (d0, p0, m1, m0)
    const v4 l = __builtin_shufflevector(ds, ps, 1, 1, 6, 6);  // (d1, d1, p2, p2)
    const v4 h = __builtin_shufflevector(ps, ms, 1, 1, 6, 6);  // (p1, p1, m2, m2)
    const v4 v1 = __builtin_shufflevector(l, h, 0, 2, 4, 6);   // (d1, p2, p1, m2)
    static_assert(sizeof(mat3<float>) == 36, "mat3<float> is nine floats");
    mat3<float> r(uninit);
    unsigned char* out = static_cast<unsigned char*>(static_cast<void*>(&r));
    __builtin_memcpy(out, &v0, sizeof v0);
    __builtin_memcpy(out + 16, &v1, sizeof v1);
    r[2].z = ds[2];
    return r;
}
} // namespace candidate
} // namespace XFORM_ABI_NAMESPACE
} // namespace xform

using namespace xform;

// One loop per (op, path); flatten inlines every call (the scalar adjugate is out of line otherwise).
#define XFORM_MCA_LOOP(name, In1, In2, Out, expr)                                                  \
    __attribute__((flatten)) void name(const In1* a, [[maybe_unused]] const In2* b, Out* o, int n) {\
        for (int i = 0; i < n; ++i) {                                                              \
            asm volatile("# LLVM-MCA-BEGIN " #name);                                               \
            o[i] = expr;                                                                           \
            asm volatile("# LLVM-MCA-END " #name);                                                 \
        }                                                                                          \
    }

XFORM_MCA_LOOP(mat4_mul_vec4__scalar, mat4f, vec4f, vec4f, detail::mul_scalar(a[i], b[i]))
XFORM_MCA_LOOP(mat4_mul_vec4__kernel, mat4f, vec4f, vec4f, detail::mul_simd(a[i], b[i]))
XFORM_MCA_LOOP(mat4_mul__scalar, mat4f, mat4f, mat4f, detail::mul_scalar(a[i], b[i]))
XFORM_MCA_LOOP(mat4_mul__kernel, mat4f, mat4f, mat4f, detail::mul_simd(a[i], b[i]))
XFORM_MCA_LOOP(rigid_inverse__scalar, mat4f, int, mat4f, detail::rigid_inverse_scalar(a[i]))
XFORM_MCA_LOOP(rigid_inverse__kernel, mat4f, int, mat4f, detail::rigid_inverse_simd(a[i]))
XFORM_MCA_LOOP(quat_mul__scalar, quatf, quatf, quatf, detail::mul_scalar(a[i], b[i]))
XFORM_MCA_LOOP(quat_mul__kernel, quatf, quatf, quatf, detail::mul_simd(a[i], b[i]))
XFORM_MCA_LOOP(mat4_inverse__scalar, mat4f, int, mat4f, detail::inverse_scalar(a[i]))
XFORM_MCA_LOOP(mat4_inverse__kernel, mat4f, int, mat4f, detail::inverse_simd(a[i]))
XFORM_MCA_LOOP(quat_rotate__scalar, quatf, vec3f, vec3f, detail::rotate_scalar(a[i], b[i]))
XFORM_MCA_LOOP(quat_rotate__candidate, quatf, vec3f, vec3f, candidate::rotate_candidate(a[i], b[i]))
XFORM_MCA_LOOP(quat_to_mat3__scalar, quatf, float, mat3f, detail::mat3_from_quat_times(a[i], b[i]))
XFORM_MCA_LOOP(quat_to_mat3__candidate, quatf, float, mat3f, candidate::mat3_from_quat_times_candidate(a[i], b[i]))
