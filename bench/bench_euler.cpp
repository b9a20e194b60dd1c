// xform benchmarks: Euler angles (include/xform/euler.hpp) beside GLM's, in the orders GLM has:
// intrinsic x-y-z for the matrices (GLM's eulerAngleXYZ and extractEulerAngleXYZ, Rx Ry Rz) and
// extrinsic x-y-z for the quaternions (GLM's quat(vec3(pitch, yaw, roll)) and eulerAngles(q),
// Rz(roll) Ry(yaw) Rx(pitch)). Throughput over independent items; names are `<op>/<impl>`.
//
// Results that stand for rotations are checked as rotations: quaternions as q and -q alike,
// extracted angles through the rotation they rebuild (in double), so two valid triples of the
// same rotation agree (a first or third angle of pi against -pi; near gimbal lock, another split).
#include "bench_common.hpp"
#include "impl_euler.hpp"

namespace bench {
namespace ops {
struct euler_to_mat3 {
    XFORM_BENCH_INLINE impl::Mat3 operator()(const impl::Euler& e) const noexcept { return impl::euler_to_mat3(e); }
};
struct euler_from_mat3 {
    XFORM_BENCH_INLINE impl::Euler operator()(const impl::EulerMatrix& r) const noexcept { return impl::euler_from_mat3(r); }
};
struct euler_to_quat {
    XFORM_BENCH_INLINE impl::Quat operator()(const impl::Euler& e) const noexcept { return impl::euler_to_quat(e); }
};
struct euler_from_quat {
    XFORM_BENCH_INLINE impl::Euler operator()(const impl::Quat& q) const noexcept { return impl::euler_from_quat(q); }
};
} // namespace ops

void register_euler() {
    const char* const name = impl::kName;
    const to_impl_fn ti;
    const to_pod_fn tp;

    // Tait-Bryan angles in their canonical ranges (first, third in (-pi, pi), middle in
    // (-pi/2, pi/2)); intrinsic x-y-z.
    add("euler_to_mat3", name, [=](benchmark::State& st) {
        run_map1(st, "euler_to_mat3", gen_tait_bryan, ops::euler_to_mat3{}, ti, tp, as_is{});
    });
    // Rotation matrices from uniform quaternions (computed in double); intrinsic x-y-z. xform
    // takes a mat3, GLM a mat4 (the same rotation).
    add("euler_from_mat3", name, [=](benchmark::State& st) {
        run_map1(st, "euler_from_mat3", gen_rotation_for_euler, ops::euler_from_mat3{}, ti, tp,
                 as_euler_xyz_rotation{false});
    });
    // The same angles as euler_to_mat3; extrinsic x-y-z (GLM's quat(vec3)).
    add("euler_to_quat", name, [=](benchmark::State& st) {
        run_map1(st, "euler_to_quat", gen_tait_bryan, ops::euler_to_quat{}, ti, tp, as_rotation{});
    });
    // Uniform unit quaternions (w of either sign); extrinsic x-y-z (GLM's eulerAngles).
    add("euler_from_quat", name, [=](benchmark::State& st) {
        run_map1(st, "euler_from_quat", gen_unit_quat, ops::euler_from_quat{}, ti, tp, as_euler_xyz_rotation{true});
    });
}

} // namespace bench
