// xform benchmarks: the batch adapter for xform: each op is one call of the batch API of
// include/xform/batch.hpp. See impl_batch.hpp for the interface.
#ifndef XFORM_BENCH_IMPL_XFORM_BATCH_HPP
#define XFORM_BENCH_IMPL_XFORM_BATCH_HPP

#include <cstddef>

#include <xform/batch.hpp>

#include "xform.hpp"

namespace bench::impl {

template <class T>
struct batch : convert<T> {
    using value_type = T;
    using Vec3 = xform::vec3<T>;
    using Vec4 = xform::vec4<T>;
    using Quat = xform::quat<T>;
    using Mat3 = xform::mat3<T>;
    using Mat4 = xform::mat4<T>;

    using Euler = xform::euler_angles<T>;

    using convert<T>::from;  // the conversions (impl/xform.hpp)
    using convert<T>::pod;
    static Euler from(const e3& p) noexcept { return {p.a, p.b, p.c}; }
    static T from(const par& p) noexcept { return static_cast<T>(p.t); }

    // ---- the batch ops: one call each ----
    XFORM_BENCH_INLINE static void transform_points(const Mat4& m, const Vec3* in, Vec3* out, std::size_t n) noexcept {
        xform::transform_points(m, in, out, n);
    }
    /// xform only (bench_batch.cpp registers it for bench_xform alone): non-temporal stores.
    XFORM_BENCH_INLINE static void transform_points_stream(const Mat4& m, const Vec3* in, Vec3* out, std::size_t n) noexcept {
        xform::transform_points(m, in, out, n, xform::batch_store::streaming);
    }
    XFORM_BENCH_INLINE static void transform_vectors(const Mat4& m, const Vec3* in, Vec3* out, std::size_t n) noexcept {
        xform::transform_vectors(m, in, out, n);
    }
    XFORM_BENCH_INLINE static void transform_vec4s(const Mat4& m, const Vec4* in, Vec4* out, std::size_t n) noexcept {
        xform::transform_vec4s(m, in, out, n);
    }
    XFORM_BENCH_INLINE static void transform_points_soa(const Mat4& m, const T* x, const T* y, const T* z, T* ox, T* oy,
                                                        T* oz, std::size_t n) noexcept {
        xform::transform_points_soa(m, x, y, z, ox, oy, oz, n);
    }
    XFORM_BENCH_INLINE static void rotate_vectors(const Quat& q, const Vec3* in, Vec3* out, std::size_t n) noexcept {
        xform::rotate_vectors(q, in, out, n);
    }
    /// xform has one rotate_vectors: the GLM side of this op is q * v (impl/glm_batch.hpp).
    XFORM_BENCH_INLINE static void rotate_vectors_qmul(const Quat& q, const Vec3* in, Vec3* out, std::size_t n) noexcept {
        xform::rotate_vectors(q, in, out, n);
    }
    XFORM_BENCH_INLINE static void to_mat3s(const Quat* in, Mat3* out, std::size_t n) noexcept { xform::to_mat3s(in, out, n); }
    XFORM_BENCH_INLINE static void to_quats(const Mat3* in, Quat* out, std::size_t n) noexcept { xform::to_quats(in, out, n); }
    XFORM_BENCH_INLINE static void multiply(const Mat4* a, const Mat4* b, Mat4* out, std::size_t n) noexcept {
        xform::multiply(a, b, out, n);
    }
    XFORM_BENCH_INLINE static void multiply_fixed(const Mat4& a, const Mat4* b, Mat4* out, std::size_t n) noexcept {
        xform::multiply(a, b, out, n);
    }
    /// The orders GLM has (as bench_euler.cpp): intrinsic x-y-z matrices, extrinsic x-y-z quaternions.
    XFORM_BENCH_INLINE static void euler_to_mat3s(const Euler* in, Mat3* out, std::size_t n) noexcept {
        xform::euler_to_mat3s(xform::euler_order::intrinsic_xyz, in, out, n);
    }
    XFORM_BENCH_INLINE static void euler_to_quats(const Euler* in, Quat* out, std::size_t n) noexcept {
        xform::euler_to_quats(xform::euler_order::extrinsic_xyz, in, out, n);
    }
    XFORM_BENCH_INLINE static void exp_quats(const Vec3* in, Quat* out, std::size_t n) noexcept {
        xform::quats_from_rotation_vectors(in, out, n);
    }
    XFORM_BENCH_INLINE static void exp_mat3s(const Vec3* in, Mat3* out, std::size_t n) noexcept {
        xform::mat3s_from_rotation_vectors(in, out, n);
    }
    XFORM_BENCH_INLINE static void log_quats(const Quat* in, Vec3* out, std::size_t n) noexcept { xform::rotation_vectors(in, out, n); }
    XFORM_BENCH_INLINE static void log_mat3s(const Mat3* in, Vec3* out, std::size_t n) noexcept { xform::rotation_vectors(in, out, n); }
    /// One parameter for the whole block (blending two poses by one weight).
    XFORM_BENCH_INLINE static void slerps(const Quat* a, const Quat* b, T t, Quat* out, std::size_t n) noexcept {
        xform::slerps(a, b, t, out, n);
    }
};

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_XFORM_BATCH_HPP
