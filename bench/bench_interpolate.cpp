// xform benchmarks: interpolation and construction (issue 7): quaternion slerp and nlerp
// (include/xform/interpolate.hpp), unit dual quaternions (dual_quat.hpp: the point action, the
// product, DLB and ScLERP), rotation_between (frame.hpp), and squad, its intermediate points and
// the C2 rotation spline (spline.hpp), beside GLM's equivalents where GLM has one. Throughput
// over independent items; names are `<op>/<impl>`.
//
// Each op runs in float (`<op>`) and in double (`<op>_d`), on the same inputs (as bench_lie.cpp):
// the double variant takes the op's float inputs (the same stream), widened.
//
// GLM has no ScLERP and no rotation spline: sclerp and spline_evaluate are registered in
// bench_xform only (add_xform_only: the label "xform only" tells scripts/bench_table.py to expect
// no GLM result). GLM has no nlerp either: its side is normalize(lerp(q0, q1, t)), on inputs with
// q0 . q1 > 0 where that is nlerp.
//
// Inputs are chosen where both libraries compute the same function, so the checksums compare
// them: slerp and nlerp on pairs with q0 . q1 >= 1e-3 (both flip for the short path, GLM's lerp
// does not; no rounding can change the sign of the dot); squad on sign-aligned keys and
// intermediate points (GLM's squad aligns no signs); rotation_between on unit vectors (GLM's
// rotation assumes them) away from parallel and antiparallel. The quaternion results and the
// products are compared as components, rotation_between as a rotation, blend as the rigid
// transform (GLM's normalize keeps the dual part's component along real, which xform's removes
// and no point action sees).
#include "bench_common.hpp"
#include "impl_interpolate.hpp"

namespace bench {
namespace ops {
// One named function object per op and precision (the timed loop's symbol names its op: see
// scripts/bench_table.py --calls); the `_d` object is the same op, for double arguments.
struct slerp {
    template <class A>
    XFORM_BENCH_INLINE auto operator()(const A& a) const noexcept { return impl::slerp(a); }
};
struct slerp_d : slerp {};
struct nlerp {
    template <class A>
    XFORM_BENCH_INLINE auto operator()(const A& a) const noexcept { return impl::nlerp(a); }
};
struct nlerp_d : nlerp {};
struct dq_transform_point {
    template <class Q, class V>
    XFORM_BENCH_INLINE auto operator()(const Q& q, const V& p) const noexcept { return impl::dq_transform_point(q, p); }
};
struct dq_transform_point_d : dq_transform_point {};
struct dq_mul {
    template <class Q>
    XFORM_BENCH_INLINE auto operator()(const Q& a, const Q& b) const noexcept { return impl::dq_mul(a, b); }
};
struct dq_mul_d : dq_mul {};
struct dq_blend {
    template <class A>
    XFORM_BENCH_INLINE auto operator()(const A& a) const noexcept { return impl::dq_blend(a); }
};
struct dq_blend_d : dq_blend {};

struct rotation_between {
    template <class A>
    XFORM_BENCH_INLINE auto operator()(const A& a) const noexcept { return impl::rotation_between(a); }
};
struct rotation_between_d : rotation_between {};
#if XFORM_BENCH_HAS_SPLINE
struct squad {
    template <class A>
    XFORM_BENCH_INLINE auto operator()(const A& a) const noexcept { return impl::squad(a); }
};
struct squad_d : squad {};
struct squad_intermediate {
    template <class A>
    XFORM_BENCH_INLINE auto operator()(const A& a) const noexcept { return impl::squad_intermediate(a); }
};
struct squad_intermediate_d : squad_intermediate {};
#endif

#if defined(XFORM_BENCH_IMPL_XFORM)
struct sclerp {
    template <class A>
    XFORM_BENCH_INLINE auto operator()(const A& a) const noexcept { return impl::sclerp(a); }
};
struct sclerp_d : sclerp {};
#if XFORM_BENCH_HAS_SPLINE
struct spline_evaluate {
    template <class S, class T>
    XFORM_BENCH_INLINE auto operator()(const S& s, const T& t) const noexcept { return impl::spline_evaluate(s, t); }
};
struct spline_evaluate_d : spline_evaluate {};
#endif
#endif
} // namespace ops

namespace {
/// Registers `op/impl` (run_f) and `op_d/impl` (run_d), labelled "xform only" if xform_only.
template <class RunF, class RunD>
void add_float_double(bool xform_only, const char* op, RunF run_f, RunD run_d) {
    const char* const name = impl::kName;
    if (xform_only) {
        add_xform_only(op, name, run_f);
        add_xform_only(std::string(op) + "_d", name, run_d);
    } else {
        add(op, name, run_f);
        add(std::string(op) + "_d", name, run_d);
    }
}

/// out = fn(args) over independent items, float and double, inputs from op's stream.
template <class Gen, class OpF, class OpD, class Wrap>
void add_map1(bool xform_only, const char* op, Gen gen, OpF opf, OpD opd, Wrap wrap) {
    const interp_to_impl_fn ti;
    const interp_to_impl_d_fn td;
    const interp_to_pod_fn tp;
    add_float_double(
        xform_only, op, [=](benchmark::State& st) { run_map1(st, op, gen, opf, ti, tp, wrap); },
        [=](benchmark::State& st) { run_map1(st, op, gen, opd, td, tp, wrap); });
}
} // namespace

void register_interpolate() {
    const interp_to_impl_fn ti;
    const interp_to_impl_d_fn td;
    const interp_to_pod_fn tp;

    // Uniform unit quaternion pairs with q0 . q1 >= 1e-3 (generic angles), t uniform in (0, 1).
    add_map1(false, "slerp", gen_slerp_args, ops::slerp{}, ops::slerp_d{}, as_is{});
    add_map1(false, "nlerp", gen_slerp_args, ops::nlerp{}, ops::nlerp_d{}, as_is{});

    // Unit dual quaternions: uniform rotation (w of either sign), translation in (-1, 1)^3.
    // The point action in a batch (one transform per block of 1024 points in (-1, 1)^3, as
    // transform_point of a mat4 in bench_transforms.cpp).
    add_float_double(
        false, "dq_transform_point",
        [=](benchmark::State& st) {
            run_map_fixed(st, "dq_transform_point", gen_unit_dual_quat, gen_vec3, ops::dq_transform_point{}, ti, tp);
        },
        [=](benchmark::State& st) {
            run_map_fixed(st, "dq_transform_point", gen_unit_dual_quat, gen_vec3, ops::dq_transform_point_d{}, td, tp);
        });
    // The product of independent pairs.
    add_float_double(
        false, "dq_mul",
        [=](benchmark::State& st) {
            run_map2(st, "dq_mul", gen_unit_dual_quat, gen_unit_dual_quat, ops::dq_mul{}, ti, tp, as_is{});
        },
        [=](benchmark::State& st) {
            run_map2(st, "dq_mul", gen_unit_dual_quat, gen_unit_dual_quat, ops::dq_mul_d{}, td, tp, as_is{});
        });
    // Two independent unit dual quaternions (real parts' dot of either sign), t uniform in (0, 1).
    add_map1(false, "dq_blend", gen_dq_interp_args, ops::dq_blend{}, ops::dq_blend_d{}, as_dq_rigid{});
#if defined(XFORM_BENCH_IMPL_XFORM)
    add_map1(true, "sclerp", gen_dq_interp_args, ops::sclerp{}, ops::sclerp_d{}, as_is{});
#endif

    // Uniform unit vectors at a generic angle (|a . b| <= 0.999): GLM's rotation takes unit
    // vectors, xform's any. The results compared as rotations.
    add_map1(false, "rotation_between", gen_rotation_between_args, ops::rotation_between{}, ops::rotation_between_d{},
             as_rotation{});

#if XFORM_BENCH_HAS_SPLINE
    // A squad segment of a keyframe run (steps of 0.1 to 1.5 rad about uniform axes): keys q0,
    // q1 and their intermediate points from the neighbours (in double), all signs aligned (where
    // GLM's squad, which aligns none, is xform's); t uniform in (0, 1).
    add_map1(false, "squad", gen_squad_args, ops::squad{}, ops::squad_d{}, as_is{});
    // Three consecutive keys of such a run.
    add_map1(false, "squad_intermediate", gen_squad_intermediate_args, ops::squad_intermediate{},
             ops::squad_intermediate_d{}, as_is{});
#if defined(XFORM_BENCH_IMPL_XFORM)
    // One C2 rotation spline per block (16 keys of such a run at times 0, 1 +- 0.3, ..., 15,
    // built untimed), evaluated (segment search, rotation, angular velocity and acceleration) at
    // 1024 times uniform in (0, 15).
    add_float_double(
        true, "spline_evaluate",
        [=](benchmark::State& st) {
            run_map_fixed(st, "spline_evaluate", gen_spline_keys, gen_spline_time, ops::spline_evaluate{}, ti, tp);
        },
        [=](benchmark::State& st) {
            run_map_fixed(st, "spline_evaluate", gen_spline_keys, gen_spline_time, ops::spline_evaluate_d{}, td, tp);
        });
#endif
#endif
}

} // namespace bench
