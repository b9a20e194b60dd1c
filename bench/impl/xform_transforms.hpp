// xform benchmarks: xform's homogeneous transforms (include/xform/inverse.hpp, affine.hpp).
#ifndef XFORM_BENCH_IMPL_XFORM_TRANSFORMS_HPP
#define XFORM_BENCH_IMPL_XFORM_TRANSFORMS_HPP

#include <xform/affine.hpp>
#include <xform/inverse.hpp>

#include "xform.hpp"

namespace bench::impl {

/// xform has no product specialized for affine matrices: the plain mat4 product.
XFORM_BENCH_INLINE Mat4 affine_mul(const Mat4& a, const Mat4& b) noexcept { return a * b; }
XFORM_BENCH_INLINE Mat4 mat4_inverse(const Mat4& m) noexcept { return xform::inverse(m); }
XFORM_BENCH_INLINE Mat4 affine_inverse(const Mat4& m) noexcept { return xform::affine_inverse(m); }
XFORM_BENCH_INLINE Mat4 rigid_inverse(const Mat4& m) noexcept { return xform::rigid_inverse(m); }
XFORM_BENCH_INLINE Vec3 transform_point(const Mat4& m, const Vec3& p) noexcept { return xform::transform_point(m, p); }
XFORM_BENCH_INLINE Mat4 rotation_x(float a) noexcept { return xform::rotation_x(a); }
XFORM_BENCH_INLINE Mat4 rotation_y(float a) noexcept { return xform::rotation_y(a); }
XFORM_BENCH_INLINE Mat4 rotation_z(float a) noexcept { return xform::rotation_z(a); }

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_XFORM_TRANSFORMS_HPP
