// xform: batch kernels. The scalar point, vector, rotation and product functions applied to
// arrays (array of structures, and structure of arrays for points), in loops written so that
// the compiler can vectorize them: no intrinsics here, the same scalar arithmetic in the same
// order, with the matrix hoisted into locals and every iteration independent of the others.
//
// Contract, for every function below (tested in tests/test_batch.cpp):
//  - Each output element equals the scalar function's result for that element:
//      transform_points      out[i] = transform_point(m, in[i])      (affine.hpp)
//      transform_vectors     out[i] = transform_vector(m, in[i])     (affine.hpp)
//      transform_vec4s       out[i] = m * in[i]                      (mat.hpp)
//      transform_points_soa  (out_x, out_y, out_z)[i] = transform_point(m, (x, y, z)[i])
//      rotate_vectors        out[i] = to_mat3(q) * in[i]             (one to_mat3, rotation.hpp)
//      to_mat3s              out[i] = to_mat3(in[i])                 (rotation.hpp)
//      to_quats              out[i] = to_quat(in[i])                 (rotation.hpp)
//      multiply              out[i] = a[i] * b[i], or a * b[i]       (mat.hpp)
//      euler_to_mat3s, euler_to_quats, quats_from_rotation_vectors, mat3s_from_rotation_vectors,
//      rotation_vectors (the log, of quaternions or matrices), slerps:
//                            the scalar functions of euler.hpp, rotation.hpp and
//                            interpolate.hpp (see below)
//    bit for bit where the compiler cannot fuse multiply-adds, and within FMA contraction
//    (a few eps of the sum of the absolute products) where it can: the two call sites may be
//    contracted differently. So the accuracy, and the result on NaN, infinity and degenerate
//    input (element by element: a NaN in in[i] reaches out[i] only), are the scalar function's.
//  - n == 0 does nothing; the pointers are then not read and may be null.
//  - In place: `out` may equal an input array exactly (out == in; for multiply out == a or
//    out == b; for transform_points_soa each output stream may equal its own input stream),
//    because iteration i reads all of element i before it writes out[i]. Partial overlap (out
//    shifted from in by less than n elements) is not allowed: the result is then unspecified
//    (each element of out is still written once). to_mat3s and to_quats change the element type,
//    so their out must not overlap in at all.
//  - The matrix or quaternion argument (m, q, the single a) is read once, before the loop, into
//    locals: out must not overlap it either (out may alias nothing but its own input exactly).
//  - No allocation, no exceptions, no preconditions checked: every function is noexcept.
//  - Except the trigonometric kernels (float): euler_to_mat3s and euler_to_quats compute their
//    sines and cosines with a vectorized polynomial (detail/sincos.hpp, at most 1.56 ulp) instead
//    of the scalar functions' sin_cos, rotation_vectors its arc tangent (detail/atan2.hpp, at
//    most 1.71 ulp) instead of the scalar functions' atan2, and slerps both, so they agree with
//    euler_to_mat3, euler_to_quat, rotation_vector and slerp within a few eps (stated at each),
//    not bitwise; their double overloads are the scalar functions in a loop.
//    quats_from_rotation_vectors and mat3s_from_rotation_vectors vectorize the scalar
//    functions' own polynomial path (rotation.hpp), so they give the scalar results. The
//    trigonometric kernels' out must not overlap in, except slerps' (out == q0 or out == q1
//    allowed).
//
// C++20: each function has a std::span overload (declared where the library has std::span,
// `__cpp_lib_span`) that returns false and writes nothing when an output span is shorter than
// the input (or two input spans differ in length), and true after transforming every element.
// An output span longer than the input keeps its tail. The input spans convert from any
// contiguous range of the element type (std::vector, std::array, a span of non-const elements);
// where no matrix argument gives T (to_mat3s, to_quats, multiply of two arrays) the output must
// be a std::span of the non-const element type.
#ifndef XFORM_BATCH_HPP
#define XFORM_BATCH_HPP

#include <cstddef>

#if defined(__has_include)
#if __has_include(<version>)
#include <version>
#endif
#endif
#if defined(__cpp_lib_span)
#include <span>
#endif

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "affine.hpp"
#include "detail/atan2.hpp"
#include "detail/simd.hpp"
#include "detail/sincos.hpp"
#include "euler.hpp"
#include "interpolate.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "vec.hpp"

XFORM_NAMESPACE_BEGIN

// ---- points and vectors through a 4x4 matrix ----------------------------------------------------

/// out[i] = transform_point(m, in[i]) for i < n: (m * (p, 1)).xyz, the last row of m not read.
/// Accuracy: transform_point's (within 3 eps of sum abs(m_ik p_k) + abs(t_i)). In place
/// (out == in) allowed; see the contract at the top.
template <class T>
XFORM_VECTORIZE XFORM_HD constexpr void transform_points(const mat4<T>& m, const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    const T m00 = m[0].x, m01 = m[0].y, m02 = m[0].z;  // column 0
    const T m10 = m[1].x, m11 = m[1].y, m12 = m[1].z;  // column 1
    const T m20 = m[2].x, m21 = m[2].y, m22 = m[2].z;  // column 2
    const T m30 = m[3].x, m31 = m[3].y, m32 = m[3].z;  // column 3 (translation)
    for (std::size_t i = 0; i < n; ++i) {
        const T px = in[i].x, py = in[i].y, pz = in[i].z;
        // transform_point's order: ((m0 px + m1 py) + m2 pz) + m3
        out[i] = vec3<T>(m00 * px + m10 * py + m20 * pz + m30, m01 * px + m11 * py + m21 * pz + m31,
                         m02 * px + m12 * py + m22 * pz + m32);
    }
}

/// out[i] = transform_vector(m, in[i]) for i < n: (m * (v, 0)).xyz, translation not applied.
/// Accuracy: transform_vector's. In place (out == in) allowed.
template <class T>
XFORM_VECTORIZE XFORM_HD constexpr void transform_vectors(const mat4<T>& m, const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    const T m00 = m[0].x, m01 = m[0].y, m02 = m[0].z;
    const T m10 = m[1].x, m11 = m[1].y, m12 = m[1].z;
    const T m20 = m[2].x, m21 = m[2].y, m22 = m[2].z;
    for (std::size_t i = 0; i < n; ++i) {
        const T vx = in[i].x, vy = in[i].y, vz = in[i].z;
        out[i] = vec3<T>(m00 * vx + m10 * vy + m20 * vz, m01 * vx + m11 * vy + m21 * vz, m02 * vx + m12 * vy + m22 * vz);
    }
}

/// out[i] = m * in[i] for i < n (homogeneous 4-vectors, all four rows). Accuracy: mat4 * vec4's
/// (within 2 eps of sum abs(m_rc v_c)). In place (out == in) allowed.
template <class T>
XFORM_VECTORIZE XFORM_HD constexpr void transform_vec4s(const mat4<T>& m, const vec4<T>* in, vec4<T>* out, std::size_t n) noexcept {
    const T m00 = m[0].x, m01 = m[0].y, m02 = m[0].z, m03 = m[0].w;
    const T m10 = m[1].x, m11 = m[1].y, m12 = m[1].z, m13 = m[1].w;
    const T m20 = m[2].x, m21 = m[2].y, m22 = m[2].z, m23 = m[2].w;
    const T m30 = m[3].x, m31 = m[3].y, m32 = m[3].z, m33 = m[3].w;
    for (std::size_t i = 0; i < n; ++i) {
        const T vx = in[i].x, vy = in[i].y, vz = in[i].z, vw = in[i].w;
        // operator*(mat4, vec4)'s order: ((m0 x + m1 y) + m2 z) + m3 w
        out[i] = vec4<T>(m00 * vx + m10 * vy + m20 * vz + m30 * vw, m01 * vx + m11 * vy + m21 * vz + m31 * vw,
                         m02 * vx + m12 * vy + m22 * vz + m32 * vw, m03 * vx + m13 * vy + m23 * vz + m33 * vw);
    }
}

namespace detail {
/// Elements per block of transform_points_soa: its inputs are copied to local arrays, the
/// block computed there and copied out, so the compiler sees no aliasing between the six
/// streams (in place must work, so they cannot be `__restrict`) and vectorizes the arithmetic
/// without runtime alias checks (which GCC's -O2 cost model refuses).
inline constexpr std::size_t batch_soa_block = 16;
} // namespace detail

/// transform_points on three coordinate streams (structure of arrays): for i < n,
/// (out_x[i], out_y[i], out_z[i]) = transform_point(m, (x[i], y[i], z[i])). Each output stream
/// may equal its own input stream (out_x == x, ...); no other overlap. Accuracy:
/// transform_point's. Works in blocks of detail::batch_soa_block elements (each block read
/// whole before it is written), then the remainder one by one.
template <class T>
XFORM_HD inline void transform_points_soa(const mat4<T>& m, const T* x, const T* y, const T* z, T* out_x, T* out_y, T* out_z,
                                          std::size_t n) noexcept {
    constexpr std::size_t B = detail::batch_soa_block;
    const T m00 = m[0].x, m01 = m[0].y, m02 = m[0].z;
    const T m10 = m[1].x, m11 = m[1].y, m12 = m[1].z;
    const T m20 = m[2].x, m21 = m[2].y, m22 = m[2].z;
    const T m30 = m[3].x, m31 = m[3].y, m32 = m[3].z;
    std::size_t i = 0;
    for (; i + B <= n; i += B) {
        T px[B], py[B], pz[B], rx[B], ry[B], rz[B];
        for (std::size_t j = 0; j < B; ++j) {
            px[j] = x[i + j];
            py[j] = y[i + j];
            pz[j] = z[i + j];
        }
        for (std::size_t j = 0; j < B; ++j) {
            // transform_point's order: ((m0 px + m1 py) + m2 pz) + m3
            rx[j] = m00 * px[j] + m10 * py[j] + m20 * pz[j] + m30;
            ry[j] = m01 * px[j] + m11 * py[j] + m21 * pz[j] + m31;
            rz[j] = m02 * px[j] + m12 * py[j] + m22 * pz[j] + m32;
        }
        for (std::size_t j = 0; j < B; ++j) out_x[i + j] = rx[j];
        for (std::size_t j = 0; j < B; ++j) out_y[i + j] = ry[j];
        for (std::size_t j = 0; j < B; ++j) out_z[i + j] = rz[j];
    }
    for (; i < n; ++i) {
        const T px = x[i], py = y[i], pz = z[i];
        const T rx = m00 * px + m10 * py + m20 * pz + m30;
        const T ry = m01 * px + m11 * py + m21 * pz + m31;
        const T rz = m02 * px + m12 * py + m22 * pz + m32;
        out_x[i] = rx;
        out_y[i] = ry;
        out_z[i] = rz;
    }
}

// ---- rotations ------------------------------------------------------------------------------

/// out[i] = to_mat3(q) * in[i] for i < n: one quaternion-to-matrix conversion before the loop,
/// then a 3x3 product per vector (cheaper than the sandwich q v q* per vector). q need not be
/// unit (to_mat3 divides by |q|^2); the zero quaternion rotates by the identity, NaN gives NaN
/// everywhere. Accuracy: to_mat3's 4 eps per entry plus the product's 1.5 eps, so within
/// 5.5 eps of sum abs(v_k) of the exact rotation. In place (out == in) allowed.
template <class T>
XFORM_VECTORIZE XFORM_HD inline void rotate_vectors(const quat<T>& q, const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    if (n == 0) return;
    const mat3<T> r = to_mat3(q);
    const T r00 = r[0].x, r01 = r[0].y, r02 = r[0].z;
    const T r10 = r[1].x, r11 = r[1].y, r12 = r[1].z;
    const T r20 = r[2].x, r21 = r[2].y, r22 = r[2].z;
    for (std::size_t i = 0; i < n; ++i) {
        const T vx = in[i].x, vy = in[i].y, vz = in[i].z;
        // operator*(mat3, vec3)'s order: (r0 x + r1 y) + r2 z
        out[i] = vec3<T>(r00 * vx + r10 * vy + r20 * vz, r01 * vx + r11 * vy + r21 * vz, r02 * vx + r12 * vy + r22 * vz);
    }
}

namespace detail {
/// Elements per block of to_mat3s and to_quats: a block is copied to (or computed into) local
/// streams, one per component, so that the arithmetic vectorizes across elements; only the
/// copies in or out of the 9-entry mat3 layout stay scalar.
inline constexpr std::size_t batch_quat_block = 64;

// One block of to_mat3s: mat3_from_quat_times(q, 1 / |q|^2) per element (rotation.hpp), the
// same operations in the same order, into nine local streams, then stored. True when some
// squared norm under- or overflows (zero, tiny, huge, non-finite q): the caller then recomputes
// those elements with to_mat3.
template <class T>
XFORM_VECTORIZE inline bool quat_mat3_block(const quat<T>* in, mat3<T>* out, std::size_t n) noexcept {
    constexpr std::size_t B = batch_quat_block;
    T e[9][B];
    std::uint32_t rare = 0;
    for (std::size_t t = 0; t < n; ++t) {
        const T x = in[t].x, y = in[t].y, z = in[t].z, w = in[t].w;
        const T d = x * x + y * y + z * z + w * w;  // dot's order
        rare |= static_cast<std::uint32_t>(!sq_norm_safe(d));
        const T s = T(1) / d;
        const T xx = x * x, yy = y * y, zz = z * z, ww = w * w;
        const T xy = x * y, xz = x * z, yz = y * z;
        const T wx = w * x, wy = w * y, wz = w * z;
        const T s2 = s + s;
        e[0][t] = ((ww + xx) - (yy + zz)) * s, e[1][t] = (xy + wz) * s2, e[2][t] = (xz - wy) * s2;
        e[3][t] = (xy - wz) * s2, e[4][t] = ((ww + yy) - (xx + zz)) * s, e[5][t] = (yz + wx) * s2;
        e[6][t] = (xz + wy) * s2, e[7][t] = (yz - wx) * s2, e[8][t] = ((ww + zz) - (xx + yy)) * s;
    }
    XFORM_NO_LOOP_VECTORIZE
    for (std::size_t t = 0; t < n; ++t)
        out[t] = mat3<T>(vec3<T>(e[0][t], e[1][t], e[2][t]), vec3<T>(e[3][t], e[4][t], e[5][t]),
                         vec3<T>(e[6][t], e[7][t], e[8][t]));
    return rare != 0;
}

// One block of to_quats: to_quat's Shepperd pivot (rotation.hpp) without branches. The entries
// are copied to local streams; per element the pivot selects one radicand, then one square
// root, one division, and the components are selected from the six pair sums and differences:
// the same operations as to_quat's branch, so the same bits.
template <class T>
XFORM_VECTORIZE inline void mat3_quat_block(const mat3<T>* in, quat<T>* out, std::size_t n) noexcept {
    constexpr std::size_t B = batch_quat_block;
    T r[9][B], rad[B], piv[B], u[6][B];  // r[3 c + k][t]: column c, row k; piv: 0 w, 1 x, 2 y, 3 z
    XFORM_NO_LOOP_VECTORIZE
    for (std::size_t t = 0; t < n; ++t)  // scalar (GCC vectorizes no 9-float group)
        for (int c = 0; c < 3; ++c) r[3 * c][t] = in[t][c].x, r[3 * c + 1][t] = in[t][c].y, r[3 * c + 2][t] = in[t][c].z;
    for (std::size_t t = 0; t < n; ++t) {
        const T m00 = r[0][t], m11 = r[4][t], m22 = r[8][t];
        const T tr = m00 + m11 + m22;
        const bool pw = tr >= m00 && tr >= m11 && tr >= m22;  // NaN: the tests as to_quat's branches
        const bool px = !pw && m00 >= m11 && m00 >= m22;
        const bool py = !pw && !px && m11 >= m22;
        rad[t] = pw ? T(1) + tr : (px ? (T(1) + m00) - (m11 + m22) : (py ? (T(1) + m11) - (m00 + m22) : (T(1) + m22) - (m00 + m11)));
        piv[t] = pw ? T(0) : (px ? T(1) : (py ? T(2) : T(3)));
        // r[1].z - r[2].y, r[2].x - r[0].z, r[0].y - r[1].x: 4w (x, y, z)
        u[0][t] = r[5][t] - r[7][t], u[1][t] = r[6][t] - r[2][t], u[2][t] = r[1][t] - r[3][t];
        // r[1].x + r[0].y, r[2].x + r[0].z, r[2].y + r[1].z: 4 (xy, xz, yz)
        u[3][t] = r[3][t] + r[1][t], u[4][t] = r[6][t] + r[2][t], u[5][t] = r[7][t] + r[5][t];
    }
    for (std::size_t t = 0; t < n; ++t) rad[t] = std::sqrt(rad[t]);  // twice the pivot component
    for (std::size_t t = 0; t < n; ++t) {
        const T s = rad[t], p = piv[t];
        const T k = T(0.5) / s, h = s * T(0.5);
        const T a = u[0][t] * k, b = u[1][t] * k, c = u[2][t] * k, d = u[3][t] * k, e = u[4][t] * k, f = u[5][t] * k;
        const bool pw = p == T(0), px = p == T(1), py = p == T(2);
        const T x = pw ? a : (px ? h : (py ? d : e));
        const T y = pw ? b : (px ? d : (py ? h : f));
        const T z = pw ? c : (px ? e : (py ? f : h));
        const T w = pw ? h : (px ? a : (py ? b : c));
        const T sign = std::copysign(T(1), w);  // w >= 0, as to_quat
        out[t] = quat<T>::from_xyzw(x * sign, y * sign, z * sign, w * sign);
    }
}
} // namespace detail

/// out[i] = to_mat3(in[i]) for i < n (exact in scale, zero gives the identity, NaN gives NaN,
/// element by element). Works in blocks of detail::batch_quat_block, vectorized across
/// elements; an element whose squared norm under- or overflows (zero, tiny, huge, non-finite) is
/// then recomputed by to_mat3 itself (its rescaled path). out must not overlap in.
template <class T>
XFORM_HD inline void to_mat3s(const quat<T>* in, mat3<T>* out, std::size_t n) noexcept {
#if !defined(__CUDA_ARCH__)
    constexpr std::size_t B = detail::batch_quat_block;
    for (std::size_t i = 0; i < n; i += B) {
        const std::size_t m = n - i < B ? n - i : B;
        if (detail::quat_mat3_block(in + i, out + i, m))
            for (std::size_t t = i; t < i + m; ++t)
                if (!detail::sq_norm_safe(dot(in[t], in[t]))) out[t] = to_mat3(in[t]);
    }
#else
    for (std::size_t i = 0; i < n; ++i) out[i] = to_mat3(in[i]);
#endif
}

/// out[i] = to_quat(in[i]) for i < n (Shepperd, w >= 0; assumes rotations). Works in blocks of
/// detail::batch_quat_block without branches on the pivot, vectorized across elements (random
/// rotations mispredict to_quat's branch about half the time). out must not overlap in.
template <class T>
XFORM_HD inline void to_quats(const mat3<T>* in, quat<T>* out, std::size_t n) noexcept {
#if !defined(__CUDA_ARCH__)
    constexpr std::size_t B = detail::batch_quat_block;
    for (std::size_t i = 0; i < n; i += B) detail::mat3_quat_block(in + i, out + i, n - i < B ? n - i : B);
#else
    for (std::size_t i = 0; i < n; ++i) out[i] = to_quat(in[i]);
#endif
}

// ---- the logarithm (arc tangent batched) ------------------------------------------------------

namespace detail {
// True when rotation_vectors' vectorized path computes q's rotation vector as rotation_vector(q)
// does (up to the arc tangent): |v|^2 and |q|^2 neither under- nor overflow and w != 0 (w == 0 is
// the pi rotation, whose sign rule canonical() applies; NaN fails the tests).
XFORM_INLINE bool log_fast_path(const quat<float>& q) noexcept {
    const float d = q.x * q.x + q.y * q.y + q.z * q.z;  // dot's order, as length(q.vec())
    return static_cast<bool>(static_cast<int>(sq_norm_safe(d)) & static_cast<int>(sq_norm_safe(d + q.w * q.w)) &
                             static_cast<int>(q.w != 0.0f));
}

// One block of rotation_vectors: rotation_vector(q) per element (rotation.hpp), the fold to
// w >= 0, n = |v| by the same square root, theta = 2 atan2(n, |w|) by atan2_q1_kernel and
// v (theta / n). True when some element is off log_fast_path: the caller recomputes those.
XFORM_VECTORIZE inline bool log_quat_block(const quat<float>* in, vec3<float>* out, std::size_t n) noexcept {
    constexpr std::size_t B = batch_quat_block;
    float nv[B], aw[B];
    std::uint32_t rare = 0;
    for (std::size_t t = 0; t < n; ++t) {
        rare |= static_cast<std::uint32_t>(!log_fast_path(in[t]));
        nv[t] = in[t].x * in[t].x + in[t].y * in[t].y + in[t].z * in[t].z;
        aw[t] = std::fabs(in[t].w);
    }
    for (std::size_t t = 0; t < n; ++t) nv[t] = std::sqrt(nv[t]);  // |v| (scalar: errno semantics)
    for (std::size_t t = 0; t < n; ++t) {
        const float theta = 2.0f * atan2_q1_kernel(nv[t], aw[t]);
        const float k = std::copysign(theta / nv[t], in[t].w);  // canonical(q) negates q for w < 0
        out[t] = vec3<float>(in[t].x * k, in[t].y * k, in[t].z * k);
    }
    return rare != 0;
}
} // namespace detail

/// out[i] = rotation_vector(in[i]) for i < n (rotation.hpp, the log map: the rotation vector of
/// the rotation q, angle in [0, pi], q and -q alike, any scale). float: theta = 2 atan2(|v|, |w|)
/// by a vectorized polynomial arc tangent (detail/atan2.hpp, at most 1.71 ulp measured) instead of
/// the scalar function's (atan2_by_atan), in blocks of detail::batch_quat_block. Accuracy
/// (tests/test_batch_trig.cpp, per component in eps of the angle): within 5 eps (measured 1.15) of
/// the long double log and within 6 eps (measured 1.8) of the scalar function, bounds derived from
/// the roundings. An element off the
/// fast path (w == 0, a squared norm that under- or overflows: zero, tiny, huge, NaN, infinite)
/// is computed by the scalar function itself, so the edges are its edges (the identity gives 0,
/// NaN gives NaN). double, and CUDA device code: the scalar function in a loop. out must not
/// overlap in; n == 0 does nothing.
template <class T>
XFORM_HD inline void rotation_vectors(const quat<T>* in, vec3<T>* out, std::size_t n) noexcept {
#if !defined(__CUDA_ARCH__)
    if constexpr (std::is_same_v<T, float>) {
        constexpr std::size_t B = detail::batch_quat_block;
        for (std::size_t i = 0; i < n; i += B) {
            const std::size_t m = n - i < B ? n - i : B;
            if (detail::log_quat_block(in + i, out + i, m))
                for (std::size_t t = i; t < i + m; ++t)
                    if (!detail::log_fast_path(in[t])) out[t] = rotation_vector(in[t]);
        }
        return;
    }
#endif
    for (std::size_t i = 0; i < n; ++i) out[i] = rotation_vector(in[i]);
}

/// out[i] = rotation_vector(in[i]) for i < n (rotation.hpp: rotation_vector(to_quat(r))),
/// assuming rotations. float: to_quats' branch-free block (bitwise to_quat), then
/// rotation_vectors' (see there), so within the same 6 eps of the scalar function. double, and CUDA
/// device code: the scalar function in a loop. out must not overlap in; n == 0 does nothing.
template <class T>
XFORM_HD inline void rotation_vectors(const mat3<T>* in, vec3<T>* out, std::size_t n) noexcept {
#if !defined(__CUDA_ARCH__)
    if constexpr (std::is_same_v<T, float>) {
        constexpr std::size_t B = detail::batch_quat_block;
        for (std::size_t i = 0; i < n; i += B) {
            const std::size_t m = n - i < B ? n - i : B;
            quat<float> q[B];
            detail::mat3_quat_block(in + i, q, m);
            if (detail::log_quat_block(q, out + i, m))
                for (std::size_t t = 0; t < m; ++t)
                    if (!detail::log_fast_path(q[t])) out[i + t] = rotation_vector(q[t]);
        }
        return;
    }
#endif
    for (std::size_t i = 0; i < n; ++i) out[i] = rotation_vector(in[i]);
}

// ---- non-temporal stores ----------------------------------------------------------------------

/// How a batch kernel writes its output array. Pass `streaming` only for an output larger than
/// the last-level cache that is not read again soon (it is written past the caches); the default
/// overloads (no batch_store argument) are `normal`. Never chosen silently.
enum class batch_store : unsigned char {
    normal,     ///< ordinary stores: each output line is read for ownership and stays cached
    streaming,  ///< x86 non-temporal stores (movntps / movntpd), then a store fence (sfence)
};

namespace detail {
/// Elements per block of the streaming overloads: a block is computed into a local buffer (the
/// ordinary vectorized kernel, so the same bits), then copied out with non-temporal stores.
inline constexpr std::size_t batch_stream_block = 256;

// kernel(in + i, buf, m) block by block into a local buffer, each block then streamed to out + i
// (detail/simd.hpp's stream_copy), one fence after the last. In place (out == in) works: a block
// is read whole before it is written.
// The block buffer holds Out objects created in unsigned char storage (Out is trivially copyable
// with a trivial destructor: implicit object creation, C++20's P0593, a defect report that GCC and
// Clang honour in every mode), and each block is copied as its flat array of T, as vec3 and vec4
// are laid out (the same assumption as data() in vec.hpp).
template <class Out, class In, class K>
XFORM_HD XFORM_INLINE void streamed(const In* in, Out* out, std::size_t n, K&& kernel) noexcept {
#if XFORM_SIMD_X86 && !defined(__CUDA_ARCH__)
    using T = typename Out::value_type;
    constexpr std::size_t B = batch_stream_block;
    alignas(16) unsigned char raw[B * sizeof(Out)];  // storage for B Outs (trivially copyable), not zeroed
    Out* const buf = reinterpret_cast<Out*>(raw);
    for (std::size_t i = 0; i < n; i += B) {
        const std::size_t m = n - i < B ? n - i : B;
        kernel(in + i, buf, m);
        simd::stream_copy(reinterpret_cast<T*>(out + i), reinterpret_cast<const T*>(buf), m * (sizeof(Out) / sizeof(T)));
    }
    if (n != 0) simd::stream_fence();
#else
    kernel(in, out, n);
#endif
}
} // namespace detail

/// transform_points with a choice of stores: `batch_store::streaming` computes blocks of 256 points
/// with the ordinary kernel and writes them with non-temporal stores (x86 SSE2 and later; the
/// same values as the normal overload: bitwise where the compiler cannot fuse multiply-adds,
/// within FMA contraction where it can, as the kernel is then compiled at another call site). Where XFORM_SIMD_X86 is 0 (XFORM_NO_SIMD, aarch64, CUDA
/// device code) `streaming` writes with ordinary stores. In place (out == in) allowed.
template <class T>
XFORM_HD inline void transform_points(const mat4<T>& m, const vec3<T>* in, vec3<T>* out, std::size_t n, batch_store store) noexcept {
    if (store == batch_store::streaming)
        detail::streamed(in, out, n, [&](const vec3<T>* a, vec3<T>* b, std::size_t k) { transform_points(m, a, b, k); });
    else
        transform_points(m, in, out, n);
}
/// transform_vectors with a choice of stores (see transform_points with batch_store).
template <class T>
XFORM_HD inline void transform_vectors(const mat4<T>& m, const vec3<T>* in, vec3<T>* out, std::size_t n, batch_store store) noexcept {
    if (store == batch_store::streaming)
        detail::streamed(in, out, n, [&](const vec3<T>* a, vec3<T>* b, std::size_t k) { transform_vectors(m, a, b, k); });
    else
        transform_vectors(m, in, out, n);
}
/// transform_vec4s with a choice of stores (see transform_points with batch_store).
template <class T>
XFORM_HD inline void transform_vec4s(const mat4<T>& m, const vec4<T>* in, vec4<T>* out, std::size_t n, batch_store store) noexcept {
    if (store == batch_store::streaming)
        detail::streamed(in, out, n, [&](const vec4<T>* a, vec4<T>* b, std::size_t k) { transform_vec4s(m, a, b, k); });
    else
        transform_vec4s(m, in, out, n);
}
/// rotate_vectors with a choice of stores (see transform_points with batch_store); q's matrix is
/// formed once per block of 256 vectors (the same matrix each time).
template <class T>
XFORM_HD inline void rotate_vectors(const quat<T>& q, const vec3<T>* in, vec3<T>* out, std::size_t n, batch_store store) noexcept {
    if (store == batch_store::streaming)
        detail::streamed(in, out, n, [&](const vec3<T>* a, vec3<T>* b, std::size_t k) { rotate_vectors(q, a, b, k); });
    else
        rotate_vectors(q, in, out, n);
}

// ---- Euler angles and rotation vectors (sine and cosine batched) --------------------------------

namespace detail {
/// Elements per block of the trigonometric batch kernels: a block's angles are copied to a local
/// buffer, replaced there by their sines (their cosines into a second one) by sincos_inplace
/// (detail/sincos.hpp, vectorized), then the matrices or quaternions built from them (6 KiB of
/// stack for Euler angles).
inline constexpr std::size_t batch_trig_block = 256;

template <int N>
using int_c = std::integral_constant<int, N>;

// Calls fn(int_c<i>, int_c<j>, proper, intrinsic) with the order's relabelled frame as constants
// (frame_of, euler.hpp), so each of the 24 orders gets a loop of its own with fixed indices and
// signs. frame_of gives (i, j) one of the six ordered pairs of different axes.
template <class F>
XFORM_INLINE void euler_dispatch(const frame& f, F&& fn) noexcept {
    auto by_kind = [&](auto i, auto j) XFORM_INLINE_LAMBDA {
        if (f.proper) {
            if (f.intrinsic) fn(i, j, std::true_type{}, std::true_type{});
            else fn(i, j, std::true_type{}, std::false_type{});
        } else {
            if (f.intrinsic) fn(i, j, std::false_type{}, std::true_type{});
            else fn(i, j, std::false_type{}, std::false_type{});
        }
    };
    const int key = f.i * 3 + f.j;
    switch (key) {
    case 1: by_kind(int_c<0>{}, int_c<1>{}); break;
    case 2: by_kind(int_c<0>{}, int_c<2>{}); break;
    case 3: by_kind(int_c<1>{}, int_c<0>{}); break;
    case 5: by_kind(int_c<1>{}, int_c<2>{}); break;
    case 6: by_kind(int_c<2>{}, int_c<0>{}); break;
    default: by_kind(int_c<2>{}, int_c<1>{}); break;  // 7
    }
}

// One block of euler_to_mat3s: s and c hold the sines and cosines of the block's angles in
// sequence order (3 per element). In the relabelled frame (euler.hpp, detail::frame) the matrix
// is M = Rx(a) Ry(b) Rz(S c) (Tait-Bryan) or Rx(a) Ry(b) Rx(c) (proper), multiplied out here, and
// R(axis_r, axis_col) = s_r s_col M_r,col with axes (I, J, K) and signs (1, 1, S).
template <int I, int J, bool Proper, bool Intrinsic>
XFORM_VECTORIZE inline void euler_mat3_block(const float* s, const float* c, mat3<float>* out, std::size_t n) noexcept {
    constexpr int K = 3 - I - J;
    constexpr float S = ((J - I + 3) % 3 == 1) ? 1.0f : -1.0f;
    constexpr int ia = Intrinsic ? 0 : 2, ic = Intrinsic ? 2 : 0;
    constexpr int ax[3] = {I, J, K};
    constexpr float sg[3] = {1.0f, 1.0f, S};
    for (std::size_t t = 0; t < n; ++t) {
        const float sa = s[3 * t + ia], ca = c[3 * t + ia];
        const float sb = s[3 * t + 1], cb = c[3 * t + 1];
        const float sc = Proper ? s[3 * t + ic] : S * s[3 * t + ic], cc = c[3 * t + ic];
        float m[3][3];  // m[row][col] of M
        if (Proper) {
            const float cbsc = cb * sc, cbcc = cb * cc;
            m[0][0] = cb;       m[0][1] = sb * sc;                m[0][2] = sb * cc;
            m[1][0] = sa * sb;  m[1][1] = ca * cc - sa * cbsc;    m[1][2] = -(ca * sc + sa * cbcc);
            m[2][0] = -ca * sb; m[2][1] = sa * cc + ca * cbsc;    m[2][2] = ca * cbcc - sa * sc;
        } else {
            const float sasb = sa * sb, casb = ca * sb;
            m[0][0] = cb * cc;               m[0][1] = -cb * sc;              m[0][2] = sb;
            m[1][0] = sasb * cc + ca * sc;   m[1][1] = ca * cc - sasb * sc;   m[1][2] = -sa * cb;
            m[2][0] = sa * sc - casb * cc;   m[2][1] = casb * sc + sa * cc;   m[2][2] = ca * cb;
        }
        float r[3][3];  // r[col][row] of R
        r[ax[0]][ax[0]] = m[0][0];
        r[ax[1]][ax[0]] = m[0][1];
        r[ax[2]][ax[0]] = sg[2] * m[0][2];
        r[ax[0]][ax[1]] = m[1][0];
        r[ax[1]][ax[1]] = m[1][1];
        r[ax[2]][ax[1]] = sg[2] * m[1][2];
        r[ax[0]][ax[2]] = sg[2] * m[2][0];
        r[ax[1]][ax[2]] = sg[2] * m[2][1];
        r[ax[2]][ax[2]] = m[2][2];
        out[t] = mat3<float>(vec3<float>(r[0][0], r[0][1], r[0][2]), vec3<float>(r[1][0], r[1][1], r[1][2]),
                             vec3<float>(r[2][0], r[2][1], r[2][2]));
    }
}

// One block of euler_to_quats: s and c of the half angles. The relabelled frame's quaternion
// (x', y', z', w) = qx(a) qy(b) qz(S c) or qx(a) qy(b) qx(c), Hamilton products multiplied out;
// R's quaternion has q_I = x', q_J = y', q_K = S z'.
template <int I, int J, bool Proper, bool Intrinsic>
XFORM_VECTORIZE inline void euler_quat_block(const float* s, const float* c, quat<float>* out, std::size_t n) noexcept {
    constexpr int K = 3 - I - J;
    constexpr float S = ((J - I + 3) % 3 == 1) ? 1.0f : -1.0f;
    constexpr int ia = Intrinsic ? 0 : 2, ic = Intrinsic ? 2 : 0;
    for (std::size_t t = 0; t < n; ++t) {
        const float sa = s[3 * t + ia], ca = c[3 * t + ia];
        const float sb = s[3 * t + 1], cb = c[3 * t + 1];
        const float sc = Proper ? s[3 * t + ic] : S * s[3 * t + ic], cc = c[3 * t + ic];
        // qx(a) qy(b) = (sa cb, ca sb, sa sb, ca cb)
        const float px = sa * cb, py = ca * sb, pz = sa * sb, pw = ca * cb;
        float q[3], w;
        if (Proper) {  // times qx(c) = (sc, 0, 0, cc)
            q[0] = pw * sc + px * cc;
            q[1] = py * cc + pz * sc;
            q[2] = S * (pz * cc - py * sc);
            w = pw * cc - px * sc;
        } else {  // times qz(c') = (0, 0, sc', cc)
            q[0] = px * cc + py * sc;
            q[1] = py * cc - px * sc;
            q[2] = S * (pw * sc + pz * cc);
            w = pw * cc - pz * sc;
        }
        float v[3];
        v[I] = q[0];
        v[J] = q[1];
        v[K] = q[2];
        out[t] = quat<float>(vec3<float>(v[0], v[1], v[2]), w);
    }
}

// Copies a block of angle triples into buf (sequence order, 3 floats each), scaled by k (1 or
// exactly 0.5 for half angles).
XFORM_VECTORIZE inline void euler_gather(const euler_angles<float>* in, float* buf, std::size_t n, float k) noexcept {
    for (std::size_t t = 0; t < n; ++t) {
        buf[3 * t] = in[t].first * k;
        buf[3 * t + 1] = in[t].second * k;
        buf[3 * t + 2] = in[t].third * k;
    }
}

// One block of the float exponential maps: the scalar functions' polynomial path (rotation.hpp:
// exp_coefficients_of_square, then exp_quat_of or exp_mat3_of), the same double operations in the
// same order, vectorized across the block. True when some element's |r|^2 is beyond that path's
// domain, or NaN: the caller recomputes those elements with the scalar function.
XFORM_VECTORIZE inline bool exp_quat_block(const vec3<float>* in, quat<float>* out, std::size_t n) noexcept {
    // The components into local streams, then interleaved: Clang 16 does not vectorize the
    // quaternion stores of a single loop (4.9 against 0.9 ns an element, 1024 in L1, native),
    // GCC vectorizes both (2.3 against 1.06).
    float qx[batch_trig_block], qy[batch_trig_block], qz[batch_trig_block], qw[batch_trig_block];
    std::uint32_t rare = 0;
    for (std::size_t t = 0; t < n; ++t) {
        const exp_coefficients_d e = exp_coefficients_of_square<false>(in[t]);
        rare |= static_cast<std::uint32_t>(!(e.u <= half_angle_of_square_limit));
        const quat<float> q = exp_quat_of(e);
        qx[t] = q.x;
        qy[t] = q.y;
        qz[t] = q.z;
        qw[t] = q.w;
    }
    for (std::size_t t = 0; t < n; ++t) out[t] = quat<float>(vec3<float>(qx[t], qy[t], qz[t]), qw[t]);
    return rare != 0;
}
XFORM_VECTORIZE inline bool exp_mat3_poly_block(const vec3<float>* in, mat3<float>* out, std::size_t n) noexcept {
    // Two loops, so that both vectorize (one would be unprofitable to GCC's cost model): the
    // coefficients into local streams, then the matrices. Each entry's expression is
    // exp_mat3_of's, whole within one loop, so it contracts into multiply-adds as there.
    double k[batch_trig_block], c[batch_trig_block];
    std::uint32_t rare = 0;
    for (std::size_t t = 0; t < n; ++t) {
        const exp_coefficients_d e = exp_coefficients_of_square<false>(in[t]);
        rare |= static_cast<std::uint32_t>(!(e.u <= half_angle_of_square_limit));
        k[t] = e.h.k;
        c[t] = e.h.c;
    }
    for (std::size_t t = 0; t < n; ++t) {
        exp_coefficients_d e{};
        e.x = static_cast<double>(in[t].x);
        e.y = static_cast<double>(in[t].y);
        e.z = static_cast<double>(in[t].z);
        e.h = {k[t], c[t]};
        out[t] = exp_mat3_of(e);
    }
    return rare != 0;
}
} // namespace detail

/// out[i] = euler_to_mat3(order, in[i]) for i < n (euler.hpp), for any of the 24 orders. float:
/// the sines and cosines of a block of angles are computed together by a vectorized polynomial
/// kernel (detail/sincos.hpp: at most 1.56 ulp measured against long double for |angle| <= 8192;
/// beyond that, std::sin and std::cos), and the product of the three axis rotations is multiplied
/// out per order. Accuracy (tests/test_batch_trig.cpp, all 24 orders, random and edge angles):
/// entries within 3 eps (absolute; measured 1.5) of the long double rotation and within 3 eps
/// (measured 2) of the scalar euler_to_mat3, whose sine and cosine are detail/sin_cos.hpp's
/// (0.5 ulp), so the two are not bitwise equal. Non-finite angles: NaN in exactly the entries where euler_to_mat3 gives NaN
/// (those that depend on that angle), the other elements unaffected. double, and CUDA device
/// code: the scalar function in a loop. out must not overlap in; n == 0 does nothing.
template <class T>
XFORM_HD inline void euler_to_mat3s(euler_order order, const euler_angles<T>* in, mat3<T>* out, std::size_t n) noexcept {
#if !defined(__CUDA_ARCH__)
    if constexpr (std::is_same_v<T, float>) {
        constexpr std::size_t B = detail::batch_trig_block;
        const detail::frame f = detail::frame_of(order);
        for (std::size_t i = 0; i < n; i += B) {
            const std::size_t m = n - i < B ? n - i : B;
            float s[3 * B], c[3 * B];
            detail::euler_gather(in + i, s, m, 1.0f);  // the angles, then their sines
            detail::sincos_inplace(s, c, 3 * m);
            detail::euler_dispatch(f, [&](auto I, auto J, auto P, auto In) XFORM_INLINE_LAMBDA {
                detail::euler_mat3_block<decltype(I)::value, decltype(J)::value, decltype(P)::value, decltype(In)::value>(
                    s, c, out + i, m);
            });
        }
        return;
    }
#endif
    for (std::size_t i = 0; i < n; ++i) out[i] = euler_to_mat3(order, in[i]);
}

/// out[i] = euler_to_quat(order, in[i]) for i < n (euler.hpp), for any of the 24 orders: the
/// Hamilton product of the three axis quaternions, the same sign as euler_to_quat (no
/// canonicalization). float: sines and cosines of the half angles by the vectorized kernel (see
/// euler_to_mat3s). Accuracy (tests/test_batch_trig.cpp): components within 3 eps (measured 1.6)
/// of the long double quaternion and within 3 eps (measured 2) of the scalar euler_to_quat;
/// |1 - |q|| within 3 eps (measured 1.7). A non-finite angle gives NaN in every component, as
/// euler_to_quat. double, and CUDA device code: the scalar function in a loop. out must not
/// overlap in; n == 0 does nothing.
template <class T>
XFORM_HD inline void euler_to_quats(euler_order order, const euler_angles<T>* in, quat<T>* out, std::size_t n) noexcept {
#if !defined(__CUDA_ARCH__)
    if constexpr (std::is_same_v<T, float>) {
        constexpr std::size_t B = detail::batch_trig_block;
        const detail::frame f = detail::frame_of(order);
        for (std::size_t i = 0; i < n; i += B) {
            const std::size_t m = n - i < B ? n - i : B;
            float s[3 * B], c[3 * B];
            detail::euler_gather(in + i, s, m, 0.5f);  // the half angles, then their sines
            detail::sincos_inplace(s, c, 3 * m);
            detail::euler_dispatch(f, [&](auto I, auto J, auto P, auto In) XFORM_INLINE_LAMBDA {
                detail::euler_quat_block<decltype(I)::value, decltype(J)::value, decltype(P)::value, decltype(In)::value>(
                    s, c, out + i, m);
            });
        }
        return;
    }
#endif
    for (std::size_t i = 0; i < n; ++i) out[i] = euler_to_quat(order, in[i]);
}

/// out[i] = quat_from_rotation_vector(in[i]) for i < n (rotation.hpp, the exponential map):
/// (sin(theta/2)/theta r, cos(theta/2)), theta = |r|. float (where the scalar function has its
/// polynomial path): that path, from |r|^2 in double, vectorized across elements, so each result
/// is the scalar function's (tests/test_batch_trig.cpp: bitwise, or within 2 eps where a compiler
/// contracts the two differently; each component within half an ulp plus 2e-15 |r_i| of the
/// exact exponential); an element beyond |r| = 6.32, or NaN, is computed by the scalar function
/// itself (the vectorized pass evaluates it too, so it may raise floating-point flags). double, CUDA device code and -ffast-math builds: the scalar function in a loop. out
/// must not overlap in; n == 0 does nothing.
template <class T>
XFORM_VECTORIZE XFORM_HD inline void quats_from_rotation_vectors(const vec3<T>* in, quat<T>* out, std::size_t n) noexcept {
    if constexpr (detail::exp_by_polynomial<T>) {
        constexpr std::size_t B = detail::batch_trig_block;
        for (std::size_t i = 0; i < n; i += B) {
            const std::size_t m = n - i < B ? n - i : B;
            if (detail::exp_quat_block(in + i, out + i, m))
                for (std::size_t t = 0; t < m; ++t)
                    if (!(detail::exp_coefficients_of_square(in[i + t]).u <= detail::half_angle_of_square_limit))
                        out[i + t] = quat_from_rotation_vector(in[i + t]);
        }
        return;
    }
    for (std::size_t i = 0; i < n; ++i) out[i] = quat_from_rotation_vector(in[i]);
}

/// out[i] = mat3_from_rotation_vector(in[i]) for i < n (rotation.hpp): Rodrigues' matrix. float:
/// the scalar function's polynomial path vectorized across elements, as in
/// quats_from_rotation_vectors (each entry the scalar function's, within half an ulp plus 5e-15
/// times its terms' magnitudes of the exact rotation); beyond |r| = 6.32, or NaN, the scalar
/// function itself. double, CUDA device code and -ffast-math builds: the scalar function in a
/// loop. out must not overlap in; n == 0 does nothing.
template <class T>
XFORM_VECTORIZE XFORM_HD inline void mat3s_from_rotation_vectors(const vec3<T>* in, mat3<T>* out, std::size_t n) noexcept {
    if constexpr (detail::exp_by_polynomial<T>) {
        constexpr std::size_t B = detail::batch_trig_block;
        for (std::size_t i = 0; i < n; i += B) {
            const std::size_t m = n - i < B ? n - i : B;
            if (detail::exp_mat3_poly_block(in + i, out + i, m))
                for (std::size_t t = 0; t < m; ++t)
                    if (!(detail::exp_coefficients_of_square(in[i + t]).u <= detail::half_angle_of_square_limit))
                        out[i + t] = mat3_from_rotation_vector(in[i + t]);
        }
        return;
    }
    for (std::size_t i = 0; i < n; ++i) out[i] = mat3_from_rotation_vector(in[i]);
}

// ---- slerp (sines and arc tangent batched) --------------------------------------------------

namespace detail {
// One block of slerps: slerp(q0, q1, t) per element (interpolate.hpp), with the same operations
// in the same order: p = -q1 where q0 . q1 < 0, omega = 2 atan2(|q0 - p|, |q0 + p|) by
// atan2_q1_kernel, the sines of omega, (1 - t) omega and t omega by sincos_inplace, the weights
// (1 - t, t where omega == 0), q0 w0 + p w1. q0 and p are copied to local streams first, so out
// may equal q0 or q1 (in place), and an element off the fast path (|q0 + p|^2 under- or
// overflowing, |q0 - p|^2 underflowing while q0 != p, NaN or infinite q: the norms' rescaled
// paths) is then computed by slerp itself from those copies.
XFORM_VECTORIZE inline void slerp_block(const quat<float>* q0, const quat<float>* q1, const float* t, quat<float>* out,
                                        std::size_t n) noexcept {
    constexpr std::size_t B = batch_quat_block;
    float a[4][B], p[4][B], s[3][B], c[3][B], rare[B];  // s: the sines' arguments, then the sines
    for (std::size_t i = 0; i < n; ++i) {
        const float ax = q0[i].x, ay = q0[i].y, az = q0[i].z, aw = q0[i].w;
        const float sg = ax * q1[i].x + ay * q1[i].y + az * q1[i].z + aw * q1[i].w < 0.0f ? -1.0f : 1.0f;  // dot's order
        const float px = sg * q1[i].x, py = sg * q1[i].y, pz = sg * q1[i].z, pw = sg * q1[i].w;  // exact: -q1 or q1
        const float dx = ax - px, dy = ay - py, dz = az - pz, dw = aw - pw;
        const float ex = ax + px, ey = ay + py, ez = az + pz, ew = aw + pw;
        const float d2 = dx * dx + dy * dy + dz * dz + dw * dw, e2 = ex * ex + ey * ey + ez * ez + ew * ew;
        const int same = static_cast<int>(dx == 0.0f) & static_cast<int>(dy == 0.0f) & static_cast<int>(dz == 0.0f) &
                         static_cast<int>(dw == 0.0f);
        rare[i] = static_cast<float>(static_cast<int>(!sq_norm_safe(e2)) | static_cast<int>(!(static_cast<int>(sq_norm_safe(d2)) | same)));
        a[0][i] = ax, a[1][i] = ay, a[2][i] = az, a[3][i] = aw;
        p[0][i] = px, p[1][i] = py, p[2][i] = pz, p[3][i] = pw;
        s[0][i] = d2, c[0][i] = e2;
    }
    for (std::size_t i = 0; i < n; ++i) s[0][i] = std::sqrt(s[0][i]), c[0][i] = std::sqrt(c[0][i]);  // |q0 - p|, |q0 + p|
    for (std::size_t i = 0; i < n; ++i) {
        const float omega = 2.0f * atan2_q1_kernel(s[0][i], c[0][i]);
        s[0][i] = omega, s[1][i] = (1.0f - t[i]) * omega, s[2][i] = t[i] * omega;
    }
    for (int k = 0; k < 3; ++k) sincos_inplace(s[k], c[k], n);
    std::uint32_t any_rare = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const bool lin = s[0][i] == 0.0f;  // omega == 0: the linear blend
        const float w0 = lin ? 1.0f - t[i] : s[1][i] / s[0][i], w1 = lin ? t[i] : s[2][i] / s[0][i];
        // q0 * w0 + p * w1 as slerp's quat operators: the products in statements of their own,
        // which Clang does not contract into the sums (as it does not across the operator calls)
        const float ux = a[0][i] * w0, uy = a[1][i] * w0, uz = a[2][i] * w0, uw = a[3][i] * w0;
        const float vx = p[0][i] * w1, vy = p[1][i] * w1, vz = p[2][i] * w1, vw = p[3][i] * w1;
        out[i] = quat<float>::from_xyzw(ux + vx, uy + vy, uz + vz, uw + vw);
        any_rare |= static_cast<std::uint32_t>(rare[i] != 0.0f);
    }
    if (any_rare != 0)
        for (std::size_t i = 0; i < n; ++i)
            if (rare[i] != 0.0f)
                out[i] = slerp(quat<float>::from_xyzw(a[0][i], a[1][i], a[2][i], a[3][i]),
                               quat<float>::from_xyzw(p[0][i], p[1][i], p[2][i], p[3][i]), t[i]);
}
} // namespace detail

/// out[i] = slerp(q0[i], q1[i], t[i]) for i < n (interpolate.hpp: the shortest path, constant
/// angular speed, t outside [0, 1] extrapolating). float: the 4D angle by the vectorized arc
/// tangent (detail/atan2.hpp) and the three sines by the vectorized sine (detail/sincos.hpp),
/// in blocks of detail::batch_quat_block. Accuracy (tests/test_batch_slerp.cpp): components
/// within 4 eps of a long double slerp and of the scalar function for t in [0, 1]; exactly q0 at
/// t = 0 and the (possibly negated) q1 at t = 1, as slerp. An element whose norms leave the
/// fast path (both quaternions zero, tiny or huge, |q0 - p|^2 underflowing while q0 != p, NaN or
/// infinite components) is computed by slerp itself, so those edges are its edges, bitwise (NaN
/// in gives NaN out, element by element); one zero quaternion, and q0 == +-q1 (the linear
/// blend), stay on the fast path, within the bound above. double, and CUDA device
/// code: the scalar function in a loop. out may equal q0 or q1 exactly (in place); no other
/// overlap, and t must not overlap out. n == 0 does nothing.
template <class T>
XFORM_HD inline void slerps(const quat<T>* q0, const quat<T>* q1, const T* t, quat<T>* out, std::size_t n) noexcept {
#if !defined(__CUDA_ARCH__)
    if constexpr (std::is_same_v<T, float>) {
        constexpr std::size_t B = detail::batch_quat_block;
        for (std::size_t i = 0; i < n; i += B) detail::slerp_block(q0 + i, q1 + i, t + i, out + i, n - i < B ? n - i : B);
        return;
    }
#endif
    for (std::size_t i = 0; i < n; ++i) out[i] = slerp(q0[i], q1[i], t[i]);
}

/// out[i] = slerp(q0[i], q1[i], t) for i < n: one parameter for every pair (blending two poses
/// by one weight). As slerps with an array of parameters, each equal to t.
template <class T>
XFORM_HD inline void slerps(const quat<T>* q0, const quat<T>* q1, type_identity_t<T> t, quat<T>* out, std::size_t n) noexcept {
#if !defined(__CUDA_ARCH__)
    if constexpr (std::is_same_v<T, float>) {
        constexpr std::size_t B = detail::batch_quat_block;
        float tb[B];
        for (std::size_t i = 0; i < B; ++i) tb[i] = t;
        for (std::size_t i = 0; i < n; i += B) detail::slerp_block(q0 + i, q1 + i, tb, out + i, n - i < B ? n - i : B);
        return;
    }
#endif
    for (std::size_t i = 0; i < n; ++i) out[i] = slerp(q0[i], q1[i], t);
}

// ---- matrix products -------------------------------------------------------------------------

/// out[i] = a[i] * b[i] for i < n (b[i] applies first). out may equal a or b exactly (in
/// place). Accuracy: mat4 * mat4's (within 2 eps of sum abs(a_rk b_kc)).
template <class T>
XFORM_HD constexpr void multiply(const mat4<T>* a, const mat4<T>* b, mat4<T>* out, std::size_t n) noexcept {
    XFORM_NO_LOOP_VECTORIZE
    for (std::size_t i = 0; i < n; ++i) {
        const mat4<T> ai = a[i], bi = b[i];  // element i read whole before out[i] is written
        out[i] = ai * bi;
    }
}

/// out[i] = a * b[i] for i < n (a fixed left factor, as a parent world times child locals).
/// a is read once before the loop; out may equal b exactly (in place) and must not overlap a.
template <class T>
XFORM_HD constexpr void multiply(const mat4<T>& a, const mat4<T>* b, mat4<T>* out, std::size_t n) noexcept {
    const mat4<T> al = a;
    XFORM_NO_LOOP_VECTORIZE
    for (std::size_t i = 0; i < n; ++i) {
        const mat4<T> bi = b[i];
        out[i] = al * bi;
    }
}

// ---- std::span overloads (C++20) --------------------------------------------------------------
#if defined(__cpp_lib_span)

/// transform_points over spans; false (nothing written) when out.size() < in.size().
template <class T>
[[nodiscard]] XFORM_HD constexpr bool transform_points(const mat4<T>& m, std::span<const vec3<type_identity_t<T>>> in,
                                                       std::span<vec3<type_identity_t<T>>> out) noexcept {
    if (out.size() < in.size()) return false;
    transform_points(m, in.data(), out.data(), in.size());
    return true;
}

/// transform_vectors over spans; false (nothing written) when out.size() < in.size().
template <class T>
[[nodiscard]] XFORM_HD constexpr bool transform_vectors(const mat4<T>& m, std::span<const vec3<type_identity_t<T>>> in,
                                                        std::span<vec3<type_identity_t<T>>> out) noexcept {
    if (out.size() < in.size()) return false;
    transform_vectors(m, in.data(), out.data(), in.size());
    return true;
}

/// transform_vec4s over spans; false (nothing written) when out.size() < in.size().
template <class T>
[[nodiscard]] XFORM_HD constexpr bool transform_vec4s(const mat4<T>& m, std::span<const vec4<type_identity_t<T>>> in,
                                                      std::span<vec4<type_identity_t<T>>> out) noexcept {
    if (out.size() < in.size()) return false;
    transform_vec4s(m, in.data(), out.data(), in.size());
    return true;
}

/// transform_points_soa over spans; false (nothing written) unless x, y and z have one length
/// and each output stream is at least that long.
template <class T>
[[nodiscard]] XFORM_HD inline bool transform_points_soa(const mat4<T>& m, std::span<const type_identity_t<T>> x,
                                                        std::span<const type_identity_t<T>> y, std::span<const type_identity_t<T>> z,
                                                        std::span<type_identity_t<T>> out_x, std::span<type_identity_t<T>> out_y,
                                                        std::span<type_identity_t<T>> out_z) noexcept {
    const std::size_t n = x.size();
    if (y.size() != n || z.size() != n || out_x.size() < n || out_y.size() < n || out_z.size() < n) return false;
    transform_points_soa(m, x.data(), y.data(), z.data(), out_x.data(), out_y.data(), out_z.data(), n);
    return true;
}

/// rotate_vectors over spans; false (nothing written) when out.size() < in.size().
template <class T>
[[nodiscard]] XFORM_HD inline bool rotate_vectors(const quat<T>& q, std::span<const vec3<type_identity_t<T>>> in,
                                                  std::span<vec3<type_identity_t<T>>> out) noexcept {
    if (out.size() < in.size()) return false;
    rotate_vectors(q, in.data(), out.data(), in.size());
    return true;
}

/// The batch_store overloads over spans (see transform_points with batch_store); false (nothing
/// written) when out.size() < in.size().
template <class T>
[[nodiscard]] XFORM_HD inline bool transform_points(const mat4<T>& m, std::span<const vec3<type_identity_t<T>>> in,
                                                    std::span<vec3<type_identity_t<T>>> out, batch_store store) noexcept {
    if (out.size() < in.size()) return false;
    transform_points(m, in.data(), out.data(), in.size(), store);
    return true;
}
template <class T>
[[nodiscard]] XFORM_HD inline bool transform_vectors(const mat4<T>& m, std::span<const vec3<type_identity_t<T>>> in,
                                                     std::span<vec3<type_identity_t<T>>> out, batch_store store) noexcept {
    if (out.size() < in.size()) return false;
    transform_vectors(m, in.data(), out.data(), in.size(), store);
    return true;
}
template <class T>
[[nodiscard]] XFORM_HD inline bool transform_vec4s(const mat4<T>& m, std::span<const vec4<type_identity_t<T>>> in,
                                                   std::span<vec4<type_identity_t<T>>> out, batch_store store) noexcept {
    if (out.size() < in.size()) return false;
    transform_vec4s(m, in.data(), out.data(), in.size(), store);
    return true;
}
template <class T>
[[nodiscard]] XFORM_HD inline bool rotate_vectors(const quat<T>& q, std::span<const vec3<type_identity_t<T>>> in,
                                                  std::span<vec3<type_identity_t<T>>> out, batch_store store) noexcept {
    if (out.size() < in.size()) return false;
    rotate_vectors(q, in.data(), out.data(), in.size(), store);
    return true;
}
/// to_mat3s over spans (T from out); false (nothing written) when out.size() < in.size().
template <class T>
[[nodiscard]] XFORM_HD inline bool to_mat3s(std::span<const quat<type_identity_t<T>>> in, std::span<mat3<T>> out) noexcept {
    if (out.size() < in.size()) return false;
    to_mat3s(in.data(), out.data(), in.size());
    return true;
}

/// to_quats over spans (T from out); false (nothing written) when out.size() < in.size().
template <class T>
[[nodiscard]] XFORM_HD inline bool to_quats(std::span<const mat3<type_identity_t<T>>> in, std::span<quat<T>> out) noexcept {
    if (out.size() < in.size()) return false;
    to_quats(in.data(), out.data(), in.size());
    return true;
}

/// multiply(a[i], b[i]) over spans (T from out); false (nothing written) unless a and b have one
/// length and out is at least that long.
template <class T>
[[nodiscard]] XFORM_HD constexpr bool multiply(std::span<const mat4<type_identity_t<T>>> a,
                                               std::span<const mat4<type_identity_t<T>>> b, std::span<mat4<T>> out) noexcept {
    if (b.size() != a.size() || out.size() < a.size()) return false;
    multiply(a.data(), b.data(), out.data(), a.size());
    return true;
}

/// multiply(a, b[i]) over spans; false (nothing written) when out.size() < b.size().
template <class T>
[[nodiscard]] XFORM_HD constexpr bool multiply(const mat4<T>& a, std::span<const mat4<type_identity_t<T>>> b,
                                               std::span<mat4<type_identity_t<T>>> out) noexcept {
    if (out.size() < b.size()) return false;
    multiply(a, b.data(), out.data(), b.size());
    return true;
}

/// euler_to_mat3s over spans (T from out); false (nothing written) when out.size() < in.size().
template <class T>
[[nodiscard]] XFORM_HD inline bool euler_to_mat3s(euler_order order, std::span<const euler_angles<type_identity_t<T>>> in,
                                                  std::span<mat3<T>> out) noexcept {
    if (out.size() < in.size()) return false;
    euler_to_mat3s(order, in.data(), out.data(), in.size());
    return true;
}

/// euler_to_quats over spans (T from out); false (nothing written) when out.size() < in.size().
template <class T>
[[nodiscard]] XFORM_HD inline bool euler_to_quats(euler_order order, std::span<const euler_angles<type_identity_t<T>>> in,
                                                  std::span<quat<T>> out) noexcept {
    if (out.size() < in.size()) return false;
    euler_to_quats(order, in.data(), out.data(), in.size());
    return true;
}

/// rotation_vectors over spans (T from out), of quaternions or of rotation matrices; false
/// (nothing written) when out.size() < in.size().
template <class T>
[[nodiscard]] XFORM_HD inline bool rotation_vectors(std::span<const quat<type_identity_t<T>>> in, std::span<vec3<T>> out) noexcept {
    if (out.size() < in.size()) return false;
    rotation_vectors(in.data(), out.data(), in.size());
    return true;
}
template <class T>
[[nodiscard]] XFORM_HD inline bool rotation_vectors(std::span<const mat3<type_identity_t<T>>> in, std::span<vec3<T>> out) noexcept {
    if (out.size() < in.size()) return false;
    rotation_vectors(in.data(), out.data(), in.size());
    return true;
}
/// slerps over spans (T from out); false (nothing written) unless q0, q1 and t have one length
/// and out is at least that long.
template <class T>
[[nodiscard]] XFORM_HD inline bool slerps(std::span<const quat<type_identity_t<T>>> q0, std::span<const quat<type_identity_t<T>>> q1,
                                          std::span<const type_identity_t<T>> t, std::span<quat<T>> out) noexcept {
    if (q1.size() != q0.size() || t.size() != q0.size() || out.size() < q0.size()) return false;
    slerps(q0.data(), q1.data(), t.data(), out.data(), q0.size());
    return true;
}
/// slerps with one parameter over spans (T from out); false (nothing written) unless q0 and q1
/// have one length and out is at least that long.
template <class T>
[[nodiscard]] XFORM_HD inline bool slerps(std::span<const quat<type_identity_t<T>>> q0, std::span<const quat<type_identity_t<T>>> q1,
                                          type_identity_t<T> t, std::span<quat<T>> out) noexcept {
    if (q1.size() != q0.size() || out.size() < q0.size()) return false;
    slerps(q0.data(), q1.data(), t, out.data(), q0.size());
    return true;
}

/// quats_from_rotation_vectors over spans (T from out); false (nothing written) when
/// out.size() < in.size().
template <class T>
[[nodiscard]] XFORM_HD inline bool quats_from_rotation_vectors(std::span<const vec3<type_identity_t<T>>> in,
                                                               std::span<quat<T>> out) noexcept {
    if (out.size() < in.size()) return false;
    quats_from_rotation_vectors(in.data(), out.data(), in.size());
    return true;
}

/// mat3s_from_rotation_vectors over spans (T from out); false (nothing written) when
/// out.size() < in.size().
template <class T>
[[nodiscard]] XFORM_HD inline bool mat3s_from_rotation_vectors(std::span<const vec3<type_identity_t<T>>> in,
                                                               std::span<mat3<T>> out) noexcept {
    if (out.size() < in.size()) return false;
    mat3s_from_rotation_vectors(in.data(), out.data(), in.size());
    return true;
}

#endif // __cpp_lib_span

XFORM_NAMESPACE_END

#endif // XFORM_BATCH_HPP
