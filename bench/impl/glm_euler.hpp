// xform benchmarks: GLM's Euler angle conversions (gtx/euler_angles.hpp, gtc/quaternion.hpp):
// eulerAngleXYZ(t1, t2, t3) = Rx(t1) Ry(t2) Rz(t3) (xform's intrinsic_xyz) and
// extractEulerAngleXYZ; quat(vec3(pitch, yaw, roll)) = Rz(roll) Ry(yaw) Rx(pitch) (xform's
// extrinsic_xyz) and eulerAngles(q) = (pitch, yaw, roll). See docs/euler.md.
#ifndef XFORM_BENCH_IMPL_GLM_EULER_HPP
#define XFORM_BENCH_IMPL_GLM_EULER_HPP

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>  // GLM_ENABLE_EXPERIMENTAL: a compile definition (bench/CMakeLists.txt)

#include "glm.hpp"

namespace bench::impl {

using Euler = Vec3;
/// What the matrix extraction takes: extractEulerAngleXYZ has only a mat4 overload.
using EulerMatrix = Mat4;

/// GLM builds only a mat4: its linear part (the conversion is free once inlined).
XFORM_BENCH_INLINE Mat3 euler_to_mat3(const Euler& e) noexcept { return Mat3(glm::eulerAngleXYZ(e.x, e.y, e.z)); }
/// extractEulerAngleXYZ takes only a mat4 (the input pool holds mat4 rotations for GLM).
XFORM_BENCH_INLINE Euler euler_from_mat3(const EulerMatrix& r) noexcept {
    float t1, t2, t3;
    glm::extractEulerAngleXYZ(r, t1, t2, t3);
    return Euler(t1, t2, t3);
}
XFORM_BENCH_INLINE Quat euler_to_quat(const Euler& e) noexcept { return Quat(e); }
XFORM_BENCH_INLINE Euler euler_from_quat(const Quat& q) noexcept { return glm::eulerAngles(q); }

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_GLM_EULER_HPP
