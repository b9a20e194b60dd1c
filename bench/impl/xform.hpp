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

inline Vec3 to_impl(const v3& p) noexcept { return {p.x, p.y, p.z}; }
inline Vec4 to_impl(const v4& p) noexcept { return {p.x, p.y, p.z, p.w}; }
inline Quat to_impl(const q4& p) noexcept { return Quat::from_xyzw(p.x, p.y, p.z, p.w); }
inline Mat3 to_impl(const m3& p) noexcept {
    return Mat3::from_columns({p.c[0][0], p.c[0][1], p.c[0][2]}, {p.c[1][0], p.c[1][1], p.c[1][2]},
                              {p.c[2][0], p.c[2][1], p.c[2][2]});
}
inline Mat4 to_impl(const m4& p) noexcept {
    Mat4 m(xform::uninit);
    for (int c = 0; c < 4; ++c) m[c] = {p.c[c][0], p.c[c][1], p.c[c][2], p.c[c][3]};
    return m;
}

inline float to_impl(const ang& p) noexcept { return p.a; }
/// Sequence order, as xform takes them.
inline xform::euler_angles<float> to_impl(const e3& p) noexcept { return {p.a, p.b, p.c}; }
/// A rotation for euler_from_mat3, which takes a mat3.
inline Mat3 to_impl(const rot3& p) noexcept { return to_impl(p.m); }

inline v3 to_pod(const Vec3& v) noexcept { return {v.x, v.y, v.z}; }
inline e3 to_pod(const xform::euler_angles<float>& e) noexcept { return {e.first, e.second, e.third}; }
inline v4 to_pod(const Vec4& v) noexcept { return {v.x, v.y, v.z, v.w}; }
inline q4 to_pod(const Quat& q) noexcept { return {q.x, q.y, q.z, q.w}; }
inline m3 to_pod(const Mat3& m) noexcept {
    m3 p{};
    for (int c = 0; c < 3; ++c) p.c[c][0] = m[c].x, p.c[c][1] = m[c].y, p.c[c][2] = m[c].z;
    return p;
}
inline m4 to_pod(const Mat4& m) noexcept {
    m4 p{};
    for (int c = 0; c < 4; ++c) p.c[c][0] = m[c].x, p.c[c][1] = m[c].y, p.c[c][2] = m[c].z, p.c[c][3] = m[c].w;
    return p;
}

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
