// xform benchmarks: GLM's equivalents of xform's interpolation and construction ops, in float
// and in double (templates over GLM's scalar and qualifier): glm::slerp, glm::lerp + normalize,
// glm::tdualquat (gtx/dual_quaternion.hpp: the point action, the product, DLB as
// normalize(lerp)), glm::rotation, glm::squad and glm::intermediate (gtx/quaternion.hpp). GLM has
// no ScLERP and no rotation spline (bench_interpolate.cpp registers sclerp and spline_evaluate in
// bench_xform alone). Included by impl_interpolate.hpp, after the plain data and the argument
// structs (interp_args, squad_args, ...) it converts to.
#ifndef XFORM_BENCH_IMPL_GLM_INTERPOLATE_HPP
#define XFORM_BENCH_IMPL_GLM_INTERPOLATE_HPP

#include <glm/ext/quaternion_common.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/dual_quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include "glm.hpp"
#include "glm_lie.hpp"  // to_impl_d / to_pod of dvec3 and dquat

namespace bench::impl {

/// GLM's dual quaternion of this binary's qualifier (the one of Quat: aligned in bench_glm_simd;
/// glm::dualquat is always highp, unaligned).
using DualQuat = glm::tdualquat<float, glm::defaultp>;
using DualQuatd = glm::tdualquat<double, glm::defaultp>;

inline DualQuat to_impl(const dq8& p) noexcept { return DualQuat(to_impl(p.real), to_impl(p.dual)); }
inline DualQuatd to_impl_d(const dq8& p) noexcept { return DualQuatd(to_impl_d(p.real), to_impl_d(p.dual)); }
inline interp_args<Quat, float> to_impl(const qqt& p) noexcept { return {to_impl(p.q0), to_impl(p.q1), p.t}; }
inline interp_args<Quatd, double> to_impl_d(const qqt& p) noexcept { return {to_impl_d(p.q0), to_impl_d(p.q1), p.t}; }
inline interp_args<DualQuat, float> to_impl(const dqdqt& p) noexcept { return {to_impl(p.a), to_impl(p.b), p.t}; }
inline interp_args<DualQuatd, double> to_impl_d(const dqdqt& p) noexcept { return {to_impl_d(p.a), to_impl_d(p.b), p.t}; }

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

template <class T, glm::qualifier Q>
inline dq8 to_pod(const glm::tdualquat<T, Q>& q) noexcept { return {to_pod(q.real), to_pod(q.dual)}; }

// ---- quaternion interpolation ----
/// glm::slerp negates q1 where q0 . q1 < 0 (the short path, as xform's) and falls back to a
/// component-wise lerp (not normalized) where q0 . q1 > 1 - epsilon; the angle is acos(q0 . q1).
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::qua<T, Q> slerp(const interp_args<glm::qua<T, Q>, T>& a) noexcept { return glm::slerp(a.a, a.b, a.t); }
/// GLM has no nlerp: normalize(lerp(q0, q1, t)) (lerp does not flip: the inputs have q0 . q1 > 0).
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::qua<T, Q> nlerp(const interp_args<glm::qua<T, Q>, T>& a) noexcept {
    return glm::normalize(glm::lerp(a.a, a.b, a.t));
}

// ---- dual quaternions ----
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::vec<3, T, Q> dq_transform_point(const glm::tdualquat<T, Q>& q, const glm::vec<3, T, Q>& p) noexcept {
    return q * p;
}
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::tdualquat<T, Q> dq_mul(const glm::tdualquat<T, Q>& a, const glm::tdualquat<T, Q>& b) noexcept {
    return a * b;
}
/// DLB: glm::lerp of dual quaternions negates b's weight where a.real . b.real < 0 (as xform's
/// blend); glm::normalize divides both parts by |real| (xform's also removes the dual part's
/// component along real: the same transform, so the check compares transforms).
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::tdualquat<T, Q> dq_blend(const interp_args<glm::tdualquat<T, Q>, T>& a) noexcept {
    return glm::normalize(glm::lerp(a.a, a.b, a.t));
}

// ---- construction ----
/// glm::rotation(orig, dest) (gtx/quaternion.hpp) takes unit vectors: sqrt(2 (1 + cos)) and the
/// cross product (Melax), with special cases within epsilon of parallel and antiparallel.
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::qua<T, Q> rotation_between(const pair_args<glm::vec<3, T, Q>>& a) noexcept {
    return glm::rotation(a.a, a.b);
}

// ---- squad ----
/// glm::squad(q1, q2, s1, s2, h): the keys first, then the intermediate points (xform's order is
/// q0, s0, s1, q1); three glm::mix (slerp without the short-path flip, as xform's slerp_long).
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::qua<T, Q> squad(const squad_args<glm::qua<T, Q>, T>& a) noexcept {
    return glm::squad(a.q0, a.q1, a.s0, a.s1, a.t);
}
/// glm::intermediate(prev, curr, next): exp((log(next curr^-1) + log(prev curr^-1)) / -4) curr
/// (world-frame relative rotations; the same point as xform's body-frame form).
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::qua<T, Q> squad_intermediate(const triple_args<glm::qua<T, Q>>& a) noexcept {
    return glm::intermediate(a.prev, a.q, a.next);
}

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_GLM_INTERPOLATE_HPP
