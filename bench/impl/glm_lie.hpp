// xform benchmarks: GLM's nearest equivalents of xform's Lie group and quaternion exp/log/pow
// ops, in float and in double (templates over GLM's scalar and qualifier). GLM has no
// Jacobians and no SE(3): those ops are xform's only (bench_lie.cpp registers them in bench_xform
// alone). Conversions for double precision are here too.
#ifndef XFORM_BENCH_IMPL_GLM_LIE_HPP
#define XFORM_BENCH_IMPL_GLM_LIE_HPP

#include <glm/ext/quaternion_exponential.hpp>
#include <glm/gtc/quaternion.hpp>

#include "glm.hpp"

namespace bench::impl {

using Vec3d = glm::dvec3;
using Quatd = glm::dquat;

/// Double precision: the same (float) inputs, widened; quaternions by named fields.
inline Vec3d to_impl_d(const v3& p) noexcept { return Vec3d(p.x, p.y, p.z); }
inline Quatd to_impl_d(const q4& p) noexcept {
    Quatd q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    q.w = p.w;
    return q;
}

inline v3 to_pod(const Vec3d& v) noexcept { return {f(v.x), f(v.y), f(v.z)}; }
inline q4 to_pod(const Quatd& q) noexcept { return {f(q.x), f(q.y), f(q.z), f(q.w)}; }

/// As rotvec_to_quat: GLM has no exp of a rotation vector, angleAxis(|r|, r / |r|) (undefined at
/// r == 0).
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::qua<T, Q> so3_exp(const glm::vec<3, T, Q>& r) noexcept {
    const T t = glm::length(r);
    return glm::angleAxis(t, r / t);
}
/// As quat_to_rotvec: axis(q) * angle(q) (angle in [0, 2 pi); right for w >= 0).
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::vec<3, T, Q> so3_log(const glm::qua<T, Q>& q) noexcept { return glm::axis(q) * glm::angle(q); }

/// glm::exp ignores w: (cos |v|, sin |v| v / |v|), the exponential only of pure quaternions (and a
/// default-constructed quaternion for |v| < epsilon).
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::qua<T, Q> quat_exp(const glm::qua<T, Q>& q) noexcept { return glm::exp(q); }
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::qua<T, Q> quat_log(const glm::qua<T, Q>& q) noexcept { return glm::log(q); }
/// glm::pow takes q as it is (the long way round for w < 0, where xform's takes -q).
template <class T, glm::qualifier Q>
XFORM_BENCH_INLINE glm::qua<T, Q> quat_pow(const glm::qua<T, Q>& q) noexcept { return glm::pow(q, T(0.37)); }

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_GLM_LIE_HPP
