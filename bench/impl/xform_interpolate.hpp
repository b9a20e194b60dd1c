// xform benchmarks: xform's interpolation (include/xform/interpolate.hpp: slerp, nlerp), dual
// quaternions (dual_quat.hpp: the point action, the product, ScLERP, DLB), rotation_between
// (frame.hpp), squad and the rotation spline (spline.hpp), in float and in double: each op is a
// template over the scalar. Included by impl_interpolate.hpp, after the plain data and the
// argument structs (interp_args, squad_args, ...) it converts to.
#ifndef XFORM_BENCH_IMPL_XFORM_INTERPOLATE_HPP
#define XFORM_BENCH_IMPL_XFORM_INTERPOLATE_HPP

#include <xform/dual_quat.hpp>
#include <xform/frame.hpp>
#include <xform/interpolate.hpp>
#if XFORM_BENCH_HAS_SPLINE
#include <xform/spline.hpp>
#endif

#include <deque>
#include <limits>

#include "xform.hpp"
#include "xform_lie.hpp"  // to_impl_d / to_pod of vec3d and quatd

namespace bench::impl {

inline xform::dual_quatf to_impl(const dq8& p) noexcept { return {to_impl(p.real), to_impl(p.dual)}; }
inline xform::dual_quatd to_impl_d(const dq8& p) noexcept { return {to_impl_d(p.real), to_impl_d(p.dual)}; }
inline interp_args<Quat, float> to_impl(const qqt& p) noexcept { return {to_impl(p.q0), to_impl(p.q1), p.t}; }
inline interp_args<Quatd, double> to_impl_d(const qqt& p) noexcept { return {to_impl_d(p.q0), to_impl_d(p.q1), p.t}; }
inline interp_args<xform::dual_quatf, float> to_impl(const dqdqt& p) noexcept { return {to_impl(p.a), to_impl(p.b), p.t}; }
inline interp_args<xform::dual_quatd, double> to_impl_d(const dqdqt& p) noexcept {
    return {to_impl_d(p.a), to_impl_d(p.b), p.t};
}

inline squad_args<Quat, float> to_impl(const sq5& p) noexcept {
    return {to_impl(p.q0), to_impl(p.s0), to_impl(p.s1), to_impl(p.q1), p.t};
}
inline squad_args<Quatd, double> to_impl_d(const sq5& p) noexcept {
    return {to_impl_d(p.q0), to_impl_d(p.s0), to_impl_d(p.s1), to_impl_d(p.q1), p.t};
}
inline triple_args<Quat> to_impl(const qqq& p) noexcept { return {to_impl(p.prev), to_impl(p.q), to_impl(p.next)}; }
inline triple_args<Quatd> to_impl_d(const qqq& p) noexcept { return {to_impl_d(p.prev), to_impl_d(p.q), to_impl_d(p.next)}; }
inline pair_args<Vec3> to_impl(const vv& p) noexcept { return {to_impl(p.a), to_impl(p.b)}; }
inline pair_args<Vec3d> to_impl_d(const vv& p) noexcept { return {to_impl_d(p.a), to_impl_d(p.b)}; }

template <class T>
inline dq8 to_pod(const xform::dual_quat<T>& q) noexcept { return {to_pod(q.real), to_pod(q.dual)}; }

// ---- quaternion interpolation ----
template <class T>
XFORM_BENCH_INLINE xform::quat<T> slerp(const interp_args<xform::quat<T>, T>& a) noexcept { return xform::slerp(a.a, a.b, a.t); }
template <class T>
XFORM_BENCH_INLINE xform::quat<T> nlerp(const interp_args<xform::quat<T>, T>& a) noexcept { return xform::nlerp(a.a, a.b, a.t); }

// ---- dual quaternions ----
template <class T>
XFORM_BENCH_INLINE xform::vec3<T> dq_transform_point(const xform::dual_quat<T>& q, const xform::vec3<T>& p) noexcept {
    return xform::transform_point(q, p);
}
template <class T>
XFORM_BENCH_INLINE xform::dual_quat<T> dq_mul(const xform::dual_quat<T>& a, const xform::dual_quat<T>& b) noexcept { return a * b; }
template <class T>
XFORM_BENCH_INLINE xform::dual_quat<T> dq_blend(const interp_args<xform::dual_quat<T>, T>& a) noexcept {
    return xform::blend(a.a, a.b, a.t);
}
template <class T>
XFORM_BENCH_INLINE xform::dual_quat<T> sclerp(const interp_args<xform::dual_quat<T>, T>& a) noexcept {
    return xform::sclerp(a.a, a.b, a.t);
}

// ---- construction ----
template <class T>
XFORM_BENCH_INLINE xform::quat<T> rotation_between(const pair_args<xform::vec3<T>>& a) noexcept {
    return xform::rotation_between(a.a, a.b);
}

// ---- squad and the rotation spline ----
#if XFORM_BENCH_HAS_SPLINE
template <class T>
XFORM_BENCH_INLINE xform::quat<T> squad(const squad_args<xform::quat<T>, T>& a) noexcept {
    return xform::squad(a.q0, a.s0, a.s1, a.q1, a.t);
}
template <class T>
XFORM_BENCH_INLINE xform::quat<T> squad_intermediate(const triple_args<xform::quat<T>>& a) noexcept {
    return xform::squad_intermediate(a.prev, a.q, a.next);
}

/// A rotation spline through kSplineKeys keys, built (untimed) by build_rotation_spline, as the
/// timed loop takes it: a pointer to its segments (kept for the life of the process in
/// `splines()`), so that the fixed operand passed to the loop is small. A spline whose build did
/// not return ok is all NaN (the benchmark then reports an error).
template <class T>
struct rotation_spline {
    const xform::rotation_spline_segment<T>* segs;
};
template <class T>
struct spline_segments {
    xform::rotation_spline_segment<T> segs[kSplineKeys - 1];
};
template <class T>
inline std::deque<spline_segments<T>>& splines() {
    static std::deque<spline_segments<T>> all;  // a deque: the elements never move
    return all;
}
template <class T, class ToQuat>
inline rotation_spline<T> build_spline(const spline_keys& p, ToQuat to_q) {
    T times[kSplineKeys];
    xform::quat<T> keys[kSplineKeys];
    for (int i = 0; i < kSplineKeys; ++i) times[i] = p.times[i], keys[i] = to_q(p.keys[i]);
    xform::rotation_spline_scratch<T> scratch[kSplineKeys];
    spline_segments<T>& s = splines<T>().emplace_back();
    if (xform::build_rotation_spline(times, keys, kSplineKeys, s.segs, scratch) != xform::spline_status::ok) {
        const T nan = std::numeric_limits<T>::quiet_NaN();
        for (auto& g : s.segs) g.q0 = xform::quat<T>::from_xyzw(nan, nan, nan, nan);
    }
    return {s.segs};
}
inline rotation_spline<float> to_impl(const spline_keys& p) {
    return build_spline<float>(p, [](const q4& q) { return to_impl(q); });
}
inline rotation_spline<double> to_impl_d(const spline_keys& p) {
    return build_spline<double>(p, [](const q4& q) { return to_impl_d(q); });
}
inline float to_impl(const spline_time& p) noexcept { return p.t; }
inline double to_impl_d(const spline_time& p) noexcept { return p.t; }
template <class T>
inline q4v3v3 to_pod(const xform::rotation_spline_sample<T>& s) noexcept {
    return {to_pod(s.rotation), to_pod(s.angular_velocity), to_pod(s.angular_acceleration)};
}

/// The spline at time t: the segment by binary search, then its cubic, the rotation vector's
/// exponential and the two rates.
template <class T>
XFORM_BENCH_INLINE xform::rotation_spline_sample<T> spline_evaluate(const rotation_spline<T>& s, T t) noexcept {
    return xform::evaluate(s.segs, kSplineKeys - 1, t);
}
#endif

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_XFORM_INTERPOLATE_HPP
