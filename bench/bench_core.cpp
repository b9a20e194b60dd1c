// xform benchmarks: core ops (mat4 * mat4, mat4 * vec4, quat * quat, quat normalize, vec3 cross),
// throughput and, for the compose paths, latency. Compiled into each benchmark binary with that
// binary's implementation adapter (impl.hpp); names are `<op>/<impl>`.
//
// Each op is a named function object in bench::ops, so the timed loop's symbol names its op
// (scripts/bench_table.py --calls lists what each timed loop still calls out of line).
#include "bench_common.hpp"
#include "impl.hpp"

namespace bench {
namespace ops {
struct mat4_mul {
    XFORM_BENCH_INLINE impl::Mat4 operator()(const impl::Mat4& a, const impl::Mat4& b) const noexcept { return impl::mat4_mul(a, b); }
};
struct mat4_mul_latency {
    XFORM_BENCH_INLINE impl::Mat4 operator()(const impl::Mat4& acc, const impl::Mat4& m) const noexcept { return impl::mat4_mul(acc, m); }
};
struct mat4_mul_vec4 {
    XFORM_BENCH_INLINE impl::Vec4 operator()(const impl::Mat4& m, const impl::Vec4& v) const noexcept { return impl::mat4_mul_vec4(m, v); }
};
struct quat_mul {
    XFORM_BENCH_INLINE impl::Quat operator()(const impl::Quat& a, const impl::Quat& b) const noexcept { return impl::quat_mul(a, b); }
};
struct quat_mul_latency {
    XFORM_BENCH_INLINE impl::Quat operator()(const impl::Quat& acc, const impl::Quat& q) const noexcept { return impl::quat_mul(acc, q); }
};
struct quat_normalize {
    XFORM_BENCH_INLINE impl::Quat operator()(const impl::Quat& q) const noexcept { return impl::quat_normalize(q); }
};
struct vec3_cross {
    XFORM_BENCH_INLINE impl::Vec3 operator()(const impl::Vec3& a, const impl::Vec3& b) const noexcept { return impl::vec3_cross(a, b); }
};
} // namespace ops

void register_core() {
    const char* const name = impl::kName;
    const to_impl_fn ti;
    const to_pod_fn tp;

    // Rigid transforms (rotation + translation), so a 1024-long product chain stays bounded.
    add("mat4_mul", name, [=](benchmark::State& st) {
        run_map2(st, "mat4_mul", gen_rigid_mat4, gen_rigid_mat4, ops::mat4_mul{}, ti, tp, as_is{});
    });
    add("mat4_mul_latency", name, [=](benchmark::State& st) {
        run_chain(st, "mat4_mul_latency", gen_rigid_mat4, impl::identity_mat4(), ops::mat4_mul_latency{}, ti, tp);
    });
    // One matrix per pass times 1024 independent vectors (a batch transform).
    add("mat4_mul_vec4", name, [=](benchmark::State& st) {
        run_map_fixed(st, "mat4_mul_vec4", gen_rigid_mat4, gen_vec4, ops::mat4_mul_vec4{}, ti, tp);
    });
    add("quat_mul", name, [=](benchmark::State& st) {
        run_map2(st, "quat_mul", gen_unit_quat, gen_unit_quat, ops::quat_mul{}, ti, tp, as_is{});
    });
    add("quat_mul_latency", name, [=](benchmark::State& st) {
        run_chain(st, "quat_mul_latency", gen_unit_quat, impl::identity_quat(), ops::quat_mul_latency{}, ti, tp);
    });
    // Non-unit inputs, |q| in (0.5, 2).
    add("quat_normalize", name, [=](benchmark::State& st) {
        run_map1(st, "quat_normalize", gen_nonunit_quat, ops::quat_normalize{}, ti, tp, as_is{});
    });
    add("vec3_cross", name, [=](benchmark::State& st) {
        run_map2(st, "vec3_cross", gen_vec3, gen_vec3, ops::vec3_cross{}, ti, tp, as_is{});
    });
}

} // namespace bench
