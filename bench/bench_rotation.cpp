// xform benchmarks: the rotation core (include/xform/rotation.hpp) beside GLM's nearest
// equivalents: quaternion rotation of a vector, quaternion <-> matrix, the exponential map of
// rotation vectors and its log. Throughput over independent items; names are `<op>/<impl>`.
// (quat * quat, throughput and latency, is in bench_core.cpp.)
//
// Results that stand for rotations are checked as rotations: q and -q agree, and so do the
// rotation vectors r and r - 2 pi r/|r| (GLM's angle() is in [0, 2 pi)).
#include "bench_common.hpp"
#include "impl_rotation.hpp"

namespace bench {
namespace ops {
struct quat_rotate_vec3 {
    XFORM_BENCH_INLINE impl::Vec3 operator()(const impl::Quat& q, const impl::Vec3& v) const noexcept { return impl::quat_rotate_vec3(q, v); }
};
struct quat_to_mat3 {
    XFORM_BENCH_INLINE impl::Mat3 operator()(const impl::Quat& q) const noexcept { return impl::quat_to_mat3(q); }
};
struct mat3_to_quat {
    XFORM_BENCH_INLINE impl::Quat operator()(const impl::Mat3& r) const noexcept { return impl::mat3_to_quat(r); }
};
struct rotvec_to_quat {
    XFORM_BENCH_INLINE impl::Quat operator()(const impl::Vec3& r) const noexcept { return impl::rotvec_to_quat(r); }
};
struct rotvec_to_mat3 {
    XFORM_BENCH_INLINE impl::Mat3 operator()(const impl::Vec3& r) const noexcept { return impl::rotvec_to_mat3(r); }
};
struct mat3_to_rotvec {
    XFORM_BENCH_INLINE impl::Vec3 operator()(const impl::Mat3& r) const noexcept { return impl::mat3_to_rotvec(r); }
};
struct quat_to_rotvec {
    XFORM_BENCH_INLINE impl::Vec3 operator()(const impl::Quat& q) const noexcept { return impl::quat_to_rotvec(q); }
};
} // namespace ops

void register_rotation() {
    const char* const name = impl::kName;
    const to_impl_fn ti;
    const to_pod_fn tp;

    add("quat_rotate_vec3", name, [=](benchmark::State& st) {
        run_map2(st, "quat_rotate_vec3", gen_unit_quat, gen_vec3, ops::quat_rotate_vec3{}, ti, tp, as_is{});
    });
    add("quat_to_mat3", name, [=](benchmark::State& st) {
        run_map1(st, "quat_to_mat3", gen_unit_quat, ops::quat_to_mat3{}, ti, tp, as_is{});
    });
    // Rotation matrices computed in double from uniform unit quaternions: all four Shepperd
    // pivots occur, in random order.
    add("mat3_to_quat", name, [=](benchmark::State& st) {
        run_map1(st, "mat3_to_quat", gen_rotation_mat3, ops::mat3_to_quat{}, ti, tp, as_rotation{});
    });
    // Rotation vectors: uniform direction, angle uniform in (0, pi).
    add("rotvec_to_quat", name, [=](benchmark::State& st) {
        run_map1(st, "rotvec_to_quat", gen_rotvec, ops::rotvec_to_quat{}, ti, tp, as_rotation{});
    });
    add("rotvec_to_mat3", name, [=](benchmark::State& st) {
        run_map1(st, "rotvec_to_mat3", gen_rotvec, ops::rotvec_to_mat3{}, ti, tp, as_is{});
    });
    add("mat3_to_rotvec", name, [=](benchmark::State& st) {
        run_map1(st, "mat3_to_rotvec", gen_rotation_mat3, ops::mat3_to_rotvec{}, ti, tp, as_rotation{});
    });
    // Canonical inputs (w >= 0): GLM's angle() is wrong for w < -cos(1/2), so w >= 0 keeps the
    // comparison to the work both do right (a GLM defect, not a speed question).
    add("quat_to_rotvec", name, [=](benchmark::State& st) {
        run_map1(st, "quat_to_rotvec", gen_canonical_quat, ops::quat_to_rotvec{}, ti, tp, as_rotation{});
    });
}

} // namespace bench
