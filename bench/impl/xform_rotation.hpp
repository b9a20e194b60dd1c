// xform benchmarks: the rotation conversions of xform (include/xform/rotation.hpp).
#ifndef XFORM_BENCH_IMPL_XFORM_ROTATION_HPP
#define XFORM_BENCH_IMPL_XFORM_ROTATION_HPP

#include <xform/rotation.hpp>

#include "xform.hpp"

namespace bench::impl {

XFORM_BENCH_INLINE Mat3 quat_to_mat3(const Quat& q) noexcept { return xform::to_mat3(q); }
XFORM_BENCH_INLINE Quat mat3_to_quat(const Mat3& r) noexcept { return xform::to_quat(r); }
XFORM_BENCH_INLINE Quat rotvec_to_quat(const Vec3& r) noexcept { return xform::quat_from_rotation_vector(r); }
XFORM_BENCH_INLINE Mat3 rotvec_to_mat3(const Vec3& r) noexcept { return xform::mat3_from_rotation_vector(r); }
XFORM_BENCH_INLINE Vec3 mat3_to_rotvec(const Mat3& r) noexcept { return xform::rotation_vector(r); }
XFORM_BENCH_INLINE Vec3 quat_to_rotvec(const Quat& q) noexcept { return xform::rotation_vector(q); }

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_XFORM_ROTATION_HPP
