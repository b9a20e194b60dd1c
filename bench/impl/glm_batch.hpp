// xform benchmarks: the batch adapter for GLM (plain and SIMD): the loops a GLM user writes over
// the same arrays. See impl_batch.hpp for the interface.
//
//   transform_points      out[i] = vec3(m * vec4(in[i], 1))
//   transform_vectors     const mat3 L(m); out[i] = L * in[i]     (the linear part, hoisted)
//   transform_vec4s       out[i] = m * in[i]
//   transform_points_soa  vec3 p(x[i], y[i], z[i]); r = vec3(m * vec4(p, 1)); ox[i] = r.x...
//   rotate_vectors        const mat3 R = mat3_cast(q); out[i] = R * in[i]   (hoisted)
//   rotate_vectors_qmul   out[i] = q * in[i]
//   to_mat3s, to_quats    out[i] = mat3_cast(in[i]), quat_cast(in[i])
//   multiply              out[i] = a[i] * b[i]
//   multiply_fixed        out[i] = a * b[i]
//   euler_to_mat3s        out[i] = mat3(eulerAngleXYZ(e.x, e.y, e.z))   (intrinsic x-y-z)
//   euler_to_quats        out[i] = quat(e)                               (extrinsic x-y-z)
//   exp_quats             t = length(r); out[i] = angleAxis(t, r / t)    (as rotvec_to_quat)
//   exp_mat3s             mat3_cast(angleAxis(t, r / t))
//   log_quats             axis(q) * angle(q)                          (as quat_to_rotvec)
//   log_mat3s             q = quat_cast(R), folded to w >= 0; axis(q) * angle(q)
#ifndef XFORM_BENCH_IMPL_GLM_BATCH_HPP
#define XFORM_BENCH_IMPL_GLM_BATCH_HPP

#include <cstddef>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>  // GLM_ENABLE_EXPERIMENTAL: a compile definition (bench/CMakeLists.txt)

#include "glm.hpp"

namespace bench::impl {

template <class T>
struct batch : convert<T> {
    using value_type = T;
    using Vec3 = glm::vec<3, T>;
    using Vec4 = glm::vec<4, T>;
    using Quat = glm::qua<T>;
    using Mat3 = glm::mat<3, 3, T>;
    using Mat4 = glm::mat<4, 4, T>;

    using Euler = Vec3;  // in sequence order

    using convert<T>::from;  // the conversions (impl/glm.hpp)
    using convert<T>::pod;
    static Euler from(const e3& p) noexcept { return Euler(p.a, p.b, p.c); }
    static T from(const par& p) noexcept { return static_cast<T>(p.t); }

    // ---- the loops a GLM user writes ----
    XFORM_BENCH_INLINE static void transform_points(const Mat4& m, const Vec3* in, Vec3* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) out[i] = Vec3(m * Vec4(in[i], T(1)));
    }
    XFORM_BENCH_INLINE static void transform_vectors(const Mat4& m, const Vec3* in, Vec3* out, std::size_t n) noexcept {
        const Mat3 l(m);
        for (std::size_t i = 0; i < n; ++i) out[i] = l * in[i];
    }
    XFORM_BENCH_INLINE static void transform_vec4s(const Mat4& m, const Vec4* in, Vec4* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) out[i] = m * in[i];
    }
    XFORM_BENCH_INLINE static void transform_points_soa(const Mat4& m, const T* x, const T* y, const T* z, T* ox, T* oy,
                                                        T* oz, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3 r = Vec3(m * Vec4(Vec3(x[i], y[i], z[i]), T(1)));
            ox[i] = r.x;
            oy[i] = r.y;
            oz[i] = r.z;
        }
    }
    XFORM_BENCH_INLINE static void rotate_vectors(const Quat& q, const Vec3* in, Vec3* out, std::size_t n) noexcept {
        const Mat3 r = glm::mat3_cast(q);
        for (std::size_t i = 0; i < n; ++i) out[i] = r * in[i];
    }
    XFORM_BENCH_INLINE static void rotate_vectors_qmul(const Quat& q, const Vec3* in, Vec3* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) out[i] = q * in[i];
    }
    XFORM_BENCH_INLINE static void to_mat3s(const Quat* in, Mat3* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) out[i] = glm::mat3_cast(in[i]);
    }
    XFORM_BENCH_INLINE static void to_quats(const Mat3* in, Quat* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) out[i] = glm::quat_cast(in[i]);
    }
    XFORM_BENCH_INLINE static void multiply(const Mat4* a, const Mat4* b, Mat4* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) out[i] = a[i] * b[i];
    }
    XFORM_BENCH_INLINE static void multiply_fixed(const Mat4& a, const Mat4* b, Mat4* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) out[i] = a * b[i];
    }
    XFORM_BENCH_INLINE static void euler_to_mat3s(const Euler* in, Mat3* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) out[i] = Mat3(glm::eulerAngleXYZ(in[i].x, in[i].y, in[i].z));
    }
    XFORM_BENCH_INLINE static void euler_to_quats(const Euler* in, Quat* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) out[i] = Quat(in[i]);
    }
    XFORM_BENCH_INLINE static void exp_quats(const Vec3* in, Quat* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) {
            const T t = glm::length(in[i]);
            out[i] = glm::angleAxis(t, in[i] / t);
        }
    }
    XFORM_BENCH_INLINE static void exp_mat3s(const Vec3* in, Mat3* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) {
            const T t = glm::length(in[i]);
            out[i] = glm::mat3_cast(glm::angleAxis(t, in[i] / t));
        }
    }
    XFORM_BENCH_INLINE static void log_quats(const Quat* in, Vec3* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) out[i] = glm::axis(in[i]) * glm::angle(in[i]);
    }
    XFORM_BENCH_INLINE static void log_mat3s(const Mat3* in, Vec3* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) {
            // quat_cast makes its largest component positive, not w: folded to w >= 0 first,
            // where GLM's angle is right (as log_quats' inputs)
            Quat q = glm::quat_cast(in[i]);
            if (q.w < T(0)) q = -q;
            out[i] = glm::axis(q) * glm::angle(q);
        }
    }
    XFORM_BENCH_INLINE static void slerps(const Quat* a, const Quat* b, T t, Quat* out, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) out[i] = glm::slerp(a[i], b[i], t);
    }
};

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_GLM_BATCH_HPP
