// The loops scripts/mca-aarch64.sh compiles for aarch64 and hands to llvm-mca: per operation, the
// scalar reference path and the kernel (or a candidate port that the library does not use), each
// the body of a loop over arrays, marked as an llvm-mca region. Not built by CMake.
//
// The candidates are two x86 kernels written in vector extensions (quat.hpp's rotate_simd,
// rotation.hpp's mat3_from_quat_times_simd), which compile for aarch64 as they are when their
// macros are defined to 1; docs/performance.md ("aarch64") says why neither is enabled there.

// The two x86 kernels of the candidates, compiled here too (quat.hpp, rotation.hpp).
#define XFORM_SIMD_QUAT_ROTATE 1
#define XFORM_SIMD_QUAT_TO_MAT3 1
#include <xform/xform.hpp>

#if !XFORM_SIMD_NEON
#error "compile for aarch64 (scripts/mca-aarch64.sh)"
#endif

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
XFORM_MCA_LOOP(quat_rotate__candidate, quatf, vec3f, vec3f, detail::rotate_simd(a[i], b[i]))
XFORM_MCA_LOOP(quat_to_mat3__scalar, quatf, float, mat3f, detail::mat3_from_quat_times(a[i], b[i]))
XFORM_MCA_LOOP(quat_to_mat3__candidate, quatf, float, mat3f, detail::mat3_from_quat_times_simd(a[i], b[i]))
