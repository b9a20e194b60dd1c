// xform benchmarks: GLM's nearest equivalents of xform's rotation conversions.
#ifndef XFORM_BENCH_IMPL_GLM_ROTATION_HPP
#define XFORM_BENCH_IMPL_GLM_ROTATION_HPP

#include "glm.hpp"

namespace bench::impl {

XFORM_BENCH_INLINE Mat3 quat_to_mat3(const Quat& q) noexcept { return glm::mat3_cast(q); }
XFORM_BENCH_INLINE Quat mat3_to_quat(const Mat3& r) noexcept { return glm::quat_cast(r); }
/// GLM has no exp of a rotation vector: angleAxis(|r|, r / |r|) (undefined at r == 0).
XFORM_BENCH_INLINE Quat rotvec_to_quat(const Vec3& r) noexcept {
    const float t = glm::length(r);
    return glm::angleAxis(t, r / t);
}
/// mat3_cast(angleAxis(|r|, r / |r|)).
XFORM_BENCH_INLINE Mat3 rotvec_to_mat3(const Vec3& r) noexcept {
    const float t = glm::length(r);
    return glm::mat3_cast(glm::angleAxis(t, r / t));
}
/// axis(q) * angle(q) of q = quat_cast(R); angle in [0, 2 pi), so r may differ from xform's
/// by 2 pi along the axis (the same rotation: the check compares rotations).
XFORM_BENCH_INLINE Vec3 mat3_to_rotvec(const Mat3& r) noexcept {
    const Quat q = glm::quat_cast(r);
    return glm::axis(q) * glm::angle(q);
}
XFORM_BENCH_INLINE Vec3 quat_to_rotvec(const Quat& q) noexcept { return glm::axis(q) * glm::angle(q); }

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_GLM_ROTATION_HPP
