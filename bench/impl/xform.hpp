// xform benchmarks: the adapter for xform (binary bench_xform). Conversions from the harness's
// plain data, and each benchmarked op as a one-line call of xform's public API.
#ifndef XFORM_BENCH_IMPL_XFORM_HPP
#define XFORM_BENCH_IMPL_XFORM_HPP

#include <xform/xform.hpp>

#include "../bench_common.hpp"

namespace bench::impl {

inline constexpr const char* kName = "xform";

using Vec3 = xform::vec3f;
using Vec4 = xform::vec4f;
using Quat = xform::quatf;
using Mat3 = xform::mat3f;
using Mat4 = xform::mat4f;

/// The conversions from and to the harness's plain data, for float and for double (batch ops);
/// the float ones are the free to_impl / to_pod below.
template <class T>
struct convert {
    static xform::vec3<T> from(const v3& p) noexcept { return {p.x, p.y, p.z}; }
    static xform::vec4<T> from(const v4& p) noexcept { return {p.x, p.y, p.z, p.w}; }
    static xform::quat<T> from(const q4& p) noexcept { return xform::quat<T>::from_xyzw(p.x, p.y, p.z, p.w); }
    static xform::mat3<T> from(const m3& p) noexcept {
        return xform::mat3<T>::from_columns({p.c[0][0], p.c[0][1], p.c[0][2]}, {p.c[1][0], p.c[1][1], p.c[1][2]},
                                            {p.c[2][0], p.c[2][1], p.c[2][2]});
    }
    static xform::mat4<T> from(const m4& p) noexcept {
        xform::mat4<T> m(xform::uninit);
        for (int c = 0; c < 4; ++c) m[c] = {p.c[c][0], p.c[c][1], p.c[c][2], p.c[c][3]};
        return m;
    }
    static v3 pod(const xform::vec3<T>& v) noexcept { return {f(v.x), f(v.y), f(v.z)}; }
    static v4 pod(const xform::vec4<T>& v) noexcept { return {f(v.x), f(v.y), f(v.z), f(v.w)}; }
    static q4 pod(const xform::quat<T>& q) noexcept { return {f(q.x), f(q.y), f(q.z), f(q.w)}; }
    static m3 pod(const xform::mat3<T>& m) noexcept {
        m3 p{};
        for (int c = 0; c < 3; ++c) p.c[c][0] = f(m[c].x), p.c[c][1] = f(m[c].y), p.c[c][2] = f(m[c].z);
        return p;
    }
    static m4 pod(const xform::mat4<T>& m) noexcept {
        m4 p{};
        for (int c = 0; c < 4; ++c)
            p.c[c][0] = f(m[c].x), p.c[c][1] = f(m[c].y), p.c[c][2] = f(m[c].z), p.c[c][3] = f(m[c].w);
        return p;
    }
};

inline Vec3 to_impl(const v3& p) noexcept { return convert<float>::from(p); }
inline Vec4 to_impl(const v4& p) noexcept { return convert<float>::from(p); }
inline Quat to_impl(const q4& p) noexcept { return convert<float>::from(p); }
inline Mat3 to_impl(const m3& p) noexcept { return convert<float>::from(p); }
inline Mat4 to_impl(const m4& p) noexcept { return convert<float>::from(p); }

inline float to_impl(const ang& p) noexcept { return p.a; }
/// Sequence order, as xform takes them.
inline xform::euler_angles<float> to_impl(const e3& p) noexcept { return {p.a, p.b, p.c}; }
/// A rotation for euler_from_mat3, which takes a mat3.
inline Mat3 to_impl(const rot3& p) noexcept { return to_impl(p.m); }

inline v3 to_pod(const Vec3& v) noexcept { return convert<float>::pod(v); }
inline e3 to_pod(const xform::euler_angles<float>& e) noexcept { return {e.first, e.second, e.third}; }
inline v4 to_pod(const Vec4& v) noexcept { return convert<float>::pod(v); }
inline q4 to_pod(const Quat& q) noexcept { return convert<float>::pod(q); }
inline m3 to_pod(const Mat3& m) noexcept { return convert<float>::pod(m); }
inline m4 to_pod(const Mat4& m) noexcept { return convert<float>::pod(m); }

inline Mat4 identity_mat4() noexcept { return Mat4::identity(); }
inline Quat identity_quat() noexcept { return Quat::identity(); }

// ---- core ops ----
XFORM_BENCH_INLINE Mat4 mat4_mul(const Mat4& a, const Mat4& b) noexcept { return a * b; }
XFORM_BENCH_INLINE Vec4 mat4_mul_vec4(const Mat4& m, const Vec4& v) noexcept { return m * v; }
XFORM_BENCH_INLINE Quat quat_mul(const Quat& a, const Quat& b) noexcept { return a * b; }
XFORM_BENCH_INLINE Quat quat_normalize(const Quat& q) noexcept { return xform::normalize(q); }
XFORM_BENCH_INLINE Vec3 vec3_cross(const Vec3& a, const Vec3& b) noexcept { return xform::cross(a, b); }
XFORM_BENCH_INLINE Vec3 quat_rotate_vec3(const Quat& q, const Vec3& v) noexcept { return xform::rotate(q, v); }

inline const char* simd_info() noexcept { return xform::simd_level_name; }

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_XFORM_HPP
