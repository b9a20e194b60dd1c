// xform benchmarks: the adapter for GLM 0.9.9.8, plain (binary bench_glm) or with its SIMD
// switches GLM_FORCE_INTRINSICS + GLM_FORCE_DEFAULT_ALIGNED_GENTYPES (binary bench_glm_simd;
// the switches are compile definitions of that target, so they hold for every translation unit
// of the binary and GLM's types are the same everywhere in it).
#ifndef XFORM_BENCH_IMPL_GLM_HPP
#define XFORM_BENCH_IMPL_GLM_HPP

#include <glm/ext/quaternion_geometric.hpp>
#include <glm/ext/quaternion_trigonometric.hpp>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "../bench_common.hpp"

#if defined(XFORM_BENCH_IMPL_GLM_SIMD)
#if !defined(GLM_FORCE_INTRINSICS) || !defined(GLM_FORCE_DEFAULT_ALIGNED_GENTYPES)
#error "bench_glm_simd needs GLM_FORCE_INTRINSICS and GLM_FORCE_DEFAULT_ALIGNED_GENTYPES"
#endif
static_assert(GLM_CONFIG_SIMD == GLM_ENABLE, "GLM SIMD is not enabled: check the -march flags");
static_assert(sizeof(glm::vec3) == 16, "GLM aligned gentypes are not in effect (vec3 should be padded)");
#else
#if defined(GLM_FORCE_INTRINSICS) || defined(GLM_FORCE_DEFAULT_ALIGNED_GENTYPES)
#error "bench_glm is GLM plain: no GLM_FORCE_* switches"
#endif
static_assert(sizeof(glm::vec3) == 12, "GLM plain vec3 should be 12 bytes");
#endif

namespace bench::impl {

#if defined(XFORM_BENCH_IMPL_GLM_SIMD)
inline constexpr const char* kName = "glm_simd";
#else
inline constexpr const char* kName = "glm";
#endif

using Vec3 = glm::vec3;
using Vec4 = glm::vec4;
using Quat = glm::quat;
using Mat3 = glm::mat3;
using Mat4 = glm::mat4;

/// The conversions from and to the harness's plain data, for float and for double (batch ops);
/// the float ones are the free to_impl / to_pod below.
template <class T>
struct convert {
    static glm::vec<3, T> from(const v3& p) noexcept { return glm::vec<3, T>(p.x, p.y, p.z); }
    static glm::vec<4, T> from(const v4& p) noexcept { return glm::vec<4, T>(p.x, p.y, p.z, p.w); }
    /// By named fields, never through GLM's w-first constructor.
    static glm::qua<T> from(const q4& p) noexcept {
        glm::qua<T> q;
        q.x = p.x;
        q.y = p.y;
        q.z = p.z;
        q.w = p.w;
        return q;
    }
    static glm::mat<3, 3, T> from(const m3& p) noexcept {
        glm::mat<3, 3, T> m(T(1));
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) m[c][r] = p.c[c][r];
        return m;
    }
    static glm::mat<4, 4, T> from(const m4& p) noexcept {
        glm::mat<4, 4, T> m(T(1));
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = p.c[c][r];
        return m;
    }
    static v3 pod(const glm::vec<3, T>& v) noexcept { return {f(v.x), f(v.y), f(v.z)}; }
    static v4 pod(const glm::vec<4, T>& v) noexcept { return {f(v.x), f(v.y), f(v.z), f(v.w)}; }
    static q4 pod(const glm::qua<T>& q) noexcept { return {f(q.x), f(q.y), f(q.z), f(q.w)}; }
    static m3 pod(const glm::mat<3, 3, T>& m) noexcept {
        m3 p{};
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) p.c[c][r] = f(m[c][r]);
        return p;
    }
    static m4 pod(const glm::mat<4, 4, T>& m) noexcept {
        m4 p{};
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) p.c[c][r] = f(m[c][r]);
        return p;
    }
};

inline Vec3 to_impl(const v3& p) noexcept { return convert<float>::from(p); }
inline Vec4 to_impl(const v4& p) noexcept { return convert<float>::from(p); }
inline Quat to_impl(const q4& p) noexcept { return convert<float>::from(p); }
inline Mat3 to_impl(const m3& p) noexcept { return convert<float>::from(p); }
inline Mat4 to_impl(const m4& p) noexcept { return convert<float>::from(p); }

inline float to_impl(const ang& p) noexcept { return p.a; }
/// Euler angles in a vec3, in sequence order (GLM's builders take them as three scalars,
/// quat(vec3) as one vec3).
inline Vec3 to_impl(const e3& p) noexcept { return Vec3(p.a, p.b, p.c); }
/// A rotation for extractEulerAngle*, which takes a mat4: the rotation, last row and column
/// (0, 0, 0, 1).
inline Mat4 to_impl(const rot3& p) noexcept {
    Mat4 m(1.0f);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m[c][r] = p.m.c[c][r];
    return m;
}

inline v3 to_pod(const Vec3& v) noexcept { return convert<float>::pod(v); }
inline v4 to_pod(const Vec4& v) noexcept { return convert<float>::pod(v); }
inline q4 to_pod(const Quat& q) noexcept { return convert<float>::pod(q); }
inline m3 to_pod(const Mat3& m) noexcept { return convert<float>::pod(m); }
inline m4 to_pod(const Mat4& m) noexcept { return convert<float>::pod(m); }

inline Mat4 identity_mat4() noexcept { return Mat4(1.0f); }
inline Quat identity_quat() noexcept { return glm::identity<Quat>(); }

// ---- core ops ----
XFORM_BENCH_INLINE Mat4 mat4_mul(const Mat4& a, const Mat4& b) noexcept { return a * b; }
XFORM_BENCH_INLINE Vec4 mat4_mul_vec4(const Mat4& m, const Vec4& v) noexcept { return m * v; }
XFORM_BENCH_INLINE Quat quat_mul(const Quat& a, const Quat& b) noexcept { return a * b; }
XFORM_BENCH_INLINE Quat quat_normalize(const Quat& q) noexcept { return glm::normalize(q); }
XFORM_BENCH_INLINE Vec3 vec3_cross(const Vec3& a, const Vec3& b) noexcept { return glm::cross(a, b); }
XFORM_BENCH_INLINE Vec3 quat_rotate_vec3(const Quat& q, const Vec3& v) noexcept { return q * v; }

inline const char* simd_info() noexcept {
#if GLM_CONFIG_SIMD == GLM_ENABLE
#if GLM_ARCH & GLM_ARCH_AVX2_BIT
    return "GLM_CONFIG_SIMD on, GLM_ARCH AVX2";
#elif GLM_ARCH & GLM_ARCH_AVX_BIT
    return "GLM_CONFIG_SIMD on, GLM_ARCH AVX";
#elif GLM_ARCH & GLM_ARCH_SSE41_BIT
    return "GLM_CONFIG_SIMD on, GLM_ARCH SSE4.1";
#else
    return "GLM_CONFIG_SIMD on, GLM_ARCH SSE2";
#endif
#else
    return "GLM_CONFIG_SIMD off (pure C++)";
#endif
}

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_GLM_HPP
