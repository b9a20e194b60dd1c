// xform benchmarks: the batch adapters (bench_batch.cpp). Each adapter is a class template
// `impl::batch<T>` (T float or double) with the types of its library (Vec3, Vec4, Quat, Mat3,
// Mat4), conversions from and to the harness's plain data (from, pod), and one static function
// per batch op, the same for every implementation:
//
//   transform_points(m, in, out, n)        out[i] = the point in[i] transformed by the affine m
//   transform_vectors(m, in, out, n)       out[i] = the direction in[i] transformed by m
//   transform_vec4s(m, in, out, n)         out[i] = m * in[i]
//   transform_points_soa(m, x, y, z, ox, oy, oz, n)   the points as three streams
//   rotate_vectors(q, in, out, n)          out[i] = in[i] rotated by q (GLM: mat3_cast(q) * v)
//   rotate_vectors_qmul(q, in, out, n)     the same (GLM: q * v)
//   to_mat3s(in, out, n), to_quats(in, out, n)
//   multiply(a, b, out, n)                 out[i] = a[i] * b[i]
//   multiply_fixed(a, b, out, n)           out[i] = a * b[i]
//   euler_to_mat3s(in, out, n)             Euler angles to matrices, intrinsic x-y-z (float only)
//   euler_to_quats(in, out, n)             Euler angles to quaternions, extrinsic x-y-z (float only)
//   exp_quats(in, out, n), exp_mat3s(in, out, n)   rotation vectors to quaternions / matrices
//
// xform: one call of include/xform/batch.hpp each; GLM (plain and SIMD): the loop a GLM user
// writes over the same arrays (impl/glm_batch.hpp).
#ifndef XFORM_BENCH_IMPL_BATCH_HPP
#define XFORM_BENCH_IMPL_BATCH_HPP

#include "impl.hpp"

#if defined(XFORM_BENCH_IMPL_XFORM)
#include "impl/xform_batch.hpp"
#else
#include "impl/glm_batch.hpp"
#endif

#endif // XFORM_BENCH_IMPL_BATCH_HPP
