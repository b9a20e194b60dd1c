// xform benchmarks: GLM's nearest equivalents of xform's homogeneous transforms.
#ifndef XFORM_BENCH_IMPL_GLM_TRANSFORMS_HPP
#define XFORM_BENCH_IMPL_GLM_TRANSFORMS_HPP

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtx/euler_angles.hpp>  // GLM_ENABLE_EXPERIMENTAL: a compile definition (bench/CMakeLists.txt)

#include "glm.hpp"

namespace bench::impl {

/// GLM has no affine product: the plain mat4 product, as for xform.
XFORM_BENCH_INLINE Mat4 affine_mul(const Mat4& a, const Mat4& b) noexcept { return a * b; }
XFORM_BENCH_INLINE Mat4 mat4_inverse(const Mat4& m) noexcept { return glm::inverse(m); }
XFORM_BENCH_INLINE Mat4 affine_inverse(const Mat4& m) noexcept { return glm::affineInverse(m); }
/// GLM has no rigid inverse: affineInverse, its nearest (a 3x3 inverse where xform transposes).
XFORM_BENCH_INLINE Mat4 rigid_inverse(const Mat4& m) noexcept { return glm::affineInverse(m); }
XFORM_BENCH_INLINE Vec3 transform_point(const Mat4& m, const Vec3& p) noexcept { return Vec3(m * Vec4(p, 1.0f)); }
XFORM_BENCH_INLINE Mat4 rotation_x(float a) noexcept { return glm::eulerAngleX(a); }
XFORM_BENCH_INLINE Mat4 rotation_y(float a) noexcept { return glm::eulerAngleY(a); }
XFORM_BENCH_INLINE Mat4 rotation_z(float a) noexcept { return glm::eulerAngleZ(a); }

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_GLM_TRANSFORMS_HPP
