// xform benchmarks: xform's Euler angle conversions (include/xform/euler.hpp), in the orders
// GLM has: intrinsic x-y-z for the matrix pair (GLM's eulerAngleXYZ / extractEulerAngleXYZ),
// extrinsic x-y-z for the quaternion pair (GLM's quat(vec3) / eulerAngles).
#ifndef XFORM_BENCH_IMPL_XFORM_EULER_HPP
#define XFORM_BENCH_IMPL_XFORM_EULER_HPP

#include <xform/euler.hpp>

#include "xform.hpp"

namespace bench::impl {

using Euler = xform::euler_angles<float>;
/// What the matrix extraction takes.
using EulerMatrix = Mat3;

XFORM_BENCH_INLINE Mat3 euler_to_mat3(const Euler& e) noexcept {
    return xform::euler_to_mat3(xform::euler_order::intrinsic_xyz, e);
}
/// The angles of the result (its lock measure and flag are not used: GLM has neither).
XFORM_BENCH_INLINE Euler euler_from_mat3(const EulerMatrix& r) noexcept {
    return xform::euler_from_mat3(xform::euler_order::intrinsic_xyz, r).angles;
}
XFORM_BENCH_INLINE Quat euler_to_quat(const Euler& e) noexcept {
    return xform::euler_to_quat(xform::euler_order::extrinsic_xyz, e);
}
XFORM_BENCH_INLINE Euler euler_from_quat(const Quat& q) noexcept {
    return xform::euler_from_quat(xform::euler_order::extrinsic_xyz, q).angles;
}

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_XFORM_EULER_HPP
