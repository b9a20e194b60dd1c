// xform benchmarks: xform's Lie groups (include/xform/so3.hpp, se3.hpp) and quaternion
// exponential, logarithm and power (quat_exp.hpp), in float and in double: each op is a template
// over the scalar of its argument. Conversions of the types these ops take and return (twists,
// rigid transforms, the results with a Jacobian, double precision) are here too.
#ifndef XFORM_BENCH_IMPL_XFORM_LIE_HPP
#define XFORM_BENCH_IMPL_XFORM_LIE_HPP

#include <xform/quat_exp.hpp>
#include <xform/rigid.hpp>
#include <xform/se3.hpp>
#include <xform/so3.hpp>

#include "xform.hpp"

namespace bench::impl {

using Vec3d = xform::vec3d;
using Quatd = xform::quatd;
using Mat3d = xform::mat3d;

/// Double precision: the same (float) inputs, widened.
inline Vec3d to_impl_d(const v3& p) noexcept { return {p.x, p.y, p.z}; }
inline Quatd to_impl_d(const q4& p) noexcept { return Quatd::from_xyzw(p.x, p.y, p.z, p.w); }
inline xform::twistf to_impl(const tw6& p) noexcept { return {to_impl(p.rho), to_impl(p.phi)}; }
inline xform::twistd to_impl_d(const tw6& p) noexcept { return {to_impl_d(p.rho), to_impl_d(p.phi)}; }
inline xform::rigid<float> to_impl(const rt7& p) noexcept { return {to_impl(p.q), to_impl(p.t)}; }
inline xform::rigid<double> to_impl_d(const rt7& p) noexcept { return {to_impl_d(p.q), to_impl_d(p.t)}; }

inline v3 to_pod(const Vec3d& v) noexcept { return {f(v.x), f(v.y), f(v.z)}; }
inline q4 to_pod(const Quatd& q) noexcept { return {f(q.x), f(q.y), f(q.z), f(q.w)}; }
inline m3 to_pod(const Mat3d& m) noexcept {
    m3 p{};
    for (int c = 0; c < 3; ++c) p.c[c][0] = f(m[c].x), p.c[c][1] = f(m[c].y), p.c[c][2] = f(m[c].z);
    return p;
}
template <class T>
inline tw6 to_pod(const xform::twist<T>& t) noexcept { return {to_pod(t.linear), to_pod(t.angular)}; }
template <class T>
inline rt7 to_pod(const xform::rigid<T>& r) noexcept { return {to_pod(r.rotation), to_pod(r.translation)}; }
template <class T>
inline q4m3 to_pod(const xform::so3::exp_and_jacobian<T>& r) noexcept { return {to_pod(r.rotation), to_pod(r.right_jacobian)}; }
template <class T>
inline v3m3 to_pod(const xform::so3::log_and_jacobian<T>& r) noexcept {
    return {to_pod(r.tangent), to_pod(r.right_jacobian_inverse)};
}

// ---- SO(3) ----
template <class T>
XFORM_BENCH_INLINE xform::quat<T> so3_exp(const xform::vec3<T>& r) noexcept { return xform::so3::exp(r); }
template <class T>
XFORM_BENCH_INLINE xform::so3::exp_and_jacobian<T> so3_exp_jacobian(const xform::vec3<T>& r) noexcept {
    return xform::so3::exp_with_jacobian(r);
}
template <class T>
XFORM_BENCH_INLINE xform::mat3<T> so3_right_jacobian(const xform::vec3<T>& r) noexcept { return xform::so3::right_jacobian(r); }
template <class T>
XFORM_BENCH_INLINE xform::mat3<T> so3_right_jacobian_inverse(const xform::vec3<T>& r) noexcept {
    return xform::so3::right_jacobian_inverse(r);
}
template <class T>
XFORM_BENCH_INLINE xform::vec3<T> so3_log(const xform::quat<T>& q) noexcept { return xform::so3::log(q); }
template <class T>
XFORM_BENCH_INLINE xform::so3::log_and_jacobian<T> so3_log_jacobian(const xform::quat<T>& q) noexcept {
    return xform::so3::log_with_jacobian(q);
}

// ---- SE(3) ----
template <class T>
XFORM_BENCH_INLINE xform::rigid<T> se3_exp(const xform::twist<T>& xi) noexcept { return xform::se3::exp(xi); }
template <class T>
XFORM_BENCH_INLINE xform::twist<T> se3_log(const xform::rigid<T>& x) noexcept { return xform::se3::log(x); }

// ---- quaternion exp, log, pow ----
template <class T>
XFORM_BENCH_INLINE xform::quat<T> quat_exp(const xform::quat<T>& q) noexcept { return xform::exp(q); }
template <class T>
XFORM_BENCH_INLINE xform::quat<T> quat_log(const xform::quat<T>& q) noexcept { return xform::log(q); }
template <class T>
XFORM_BENCH_INLINE xform::quat<T> quat_pow(const xform::quat<T>& q) noexcept { return xform::pow(q, T(0.37)); }

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_XFORM_LIE_HPP
