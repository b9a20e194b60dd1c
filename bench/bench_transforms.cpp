// xform benchmarks: homogeneous transforms (include/xform/inverse.hpp, affine.hpp) beside GLM's
// nearest equivalents: the product of affine matrices, the general, affine and rigid inverses,
// transform_point in a batch, and the axis rotations. Throughput over independent items; names
// are `<op>/<impl>`. (mat4 * mat4 on rigid inputs, throughput and latency, is in bench_core.cpp.)
#include "bench_common.hpp"
#include "impl_transforms.hpp"

namespace bench {
namespace ops {
struct affine_mul {
    XFORM_BENCH_INLINE impl::Mat4 operator()(const impl::Mat4& a, const impl::Mat4& b) const noexcept { return impl::affine_mul(a, b); }
};
struct mat4_inverse {
    XFORM_BENCH_INLINE impl::Mat4 operator()(const impl::Mat4& m) const noexcept { return impl::mat4_inverse(m); }
};
struct affine_inverse {
    XFORM_BENCH_INLINE impl::Mat4 operator()(const impl::Mat4& m) const noexcept { return impl::affine_inverse(m); }
};
struct rigid_inverse {
    XFORM_BENCH_INLINE impl::Mat4 operator()(const impl::Mat4& m) const noexcept { return impl::rigid_inverse(m); }
};
struct transform_point {
    XFORM_BENCH_INLINE impl::Vec3 operator()(const impl::Mat4& m, const impl::Vec3& p) const noexcept { return impl::transform_point(m, p); }
};
struct rotation_x {
    XFORM_BENCH_INLINE impl::Mat4 operator()(const float& a) const noexcept { return impl::rotation_x(a); }
};
struct rotation_y {
    XFORM_BENCH_INLINE impl::Mat4 operator()(const float& a) const noexcept { return impl::rotation_y(a); }
};
struct rotation_z {
    XFORM_BENCH_INLINE impl::Mat4 operator()(const float& a) const noexcept { return impl::rotation_z(a); }
};
} // namespace ops

void register_transforms() {
    const char* const name = impl::kName;
    const to_impl_fn ti;
    const to_pod_fn tp;

    // General affine transforms (rotation * scale * shear, translation): the mat4 product, as
    // neither library has an affine one.
    add("affine_mul", name, [=](benchmark::State& st) {
        run_map2(st, "affine_mul", gen_affine_mat4, gen_affine_mat4, ops::affine_mul{}, ti, tp, as_is{});
    });
    // Dense 4x4 matrices, entries in (-1, 1), well conditioned (Hadamard ratio >= 0.1).
    add("mat4_inverse", name, [=](benchmark::State& st) {
        run_map1(st, "mat4_inverse", gen_general_mat4, ops::mat4_inverse{}, ti, tp, as_is{});
    });
    add("affine_inverse", name, [=](benchmark::State& st) {
        run_map1(st, "affine_inverse", gen_affine_mat4, ops::affine_inverse{}, ti, tp, as_is{});
    });
    // Rigid inputs; GLM has no rigid inverse, so its side is affineInverse.
    add("rigid_inverse", name, [=](benchmark::State& st) {
        run_map1(st, "rigid_inverse", gen_rigid_mat4, ops::rigid_inverse{}, ti, tp, as_is{});
    });
    // One affine matrix per pass times 1024 independent points in (-1, 1)^3 (a batch transform).
    add("transform_point", name, [=](benchmark::State& st) {
        run_map_fixed(st, "transform_point", gen_affine_mat4, gen_vec3, ops::transform_point{}, ti, tp);
    });
    // Angles uniform in (-pi, pi); homogeneous (mat4) results, as GLM's eulerAngleX/Y/Z.
    add("rotation_x", name, [=](benchmark::State& st) {
        run_map1(st, "rotation_x", gen_angle, ops::rotation_x{}, ti, tp, as_is{});
    });
    add("rotation_y", name, [=](benchmark::State& st) {
        run_map1(st, "rotation_y", gen_angle, ops::rotation_y{}, ti, tp, as_is{});
    });
    add("rotation_z", name, [=](benchmark::State& st) {
        run_map1(st, "rotation_z", gen_angle, ops::rotation_z{}, ti, tp, as_is{});
    });
}

} // namespace bench
