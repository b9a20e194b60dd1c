// xform benchmarks: SO(3) and SE(3) as Lie groups (include/xform/so3.hpp, se3.hpp) and the
// quaternion exponential, logarithm and power (quat_exp.hpp), beside GLM's nearest equivalents
// where GLM has one. Throughput over independent items; names are `<op>/<impl>`.
//
// Each op runs in float (`<op>`) and in double (`<op>_d`), on the same inputs: the double
// variant takes the op's float inputs (the same stream), widened, so the two rows differ only in
// the precision of the arithmetic.
//
// GLM has no Jacobians and no SE(3): so3_exp_jacobian, so3_right_jacobian(_inverse),
// so3_log_jacobian, se3_exp and se3_log are registered in bench_xform only (add_xform_only: the
// label "xform only" tells scripts/bench_table.py to expect no GLM result). so3_exp and so3_log
// are the same functions as rotvec_to_quat and quat_to_rotvec (bench_rotation.cpp), timed
// here beside their Jacobian variants.
//
// Inputs are chosen where GLM's result is right, so the checksums compare the implementations:
// quat_exp on pure quaternions (v, 0) (glm::exp ignores w), quat_pow and so3_log on w > 0
// (GLM's pow takes the long way round for w < 0 and its angle() is wrong for w < -cos(1/2)).
// Rotations (so3_exp, so3_log) are checked as rotations, the quaternion functions as their
// components.
#include "bench_common.hpp"
#include "impl_lie.hpp"

namespace bench {
namespace ops {
// One named function object per op and precision (the timed loop's symbol names its op: see
// scripts/bench_table.py --calls); the `_d` object is the same op, for double arguments.
struct so3_exp {
    template <class V>
    XFORM_BENCH_INLINE auto operator()(const V& r) const noexcept { return impl::so3_exp(r); }
};
struct so3_exp_d : so3_exp {};
struct so3_log {
    template <class Q>
    XFORM_BENCH_INLINE auto operator()(const Q& q) const noexcept { return impl::so3_log(q); }
};
struct so3_log_d : so3_log {};
struct quat_exp {
    template <class Q>
    XFORM_BENCH_INLINE auto operator()(const Q& q) const noexcept { return impl::quat_exp(q); }
};
struct quat_exp_d : quat_exp {};
struct quat_log {
    template <class Q>
    XFORM_BENCH_INLINE auto operator()(const Q& q) const noexcept { return impl::quat_log(q); }
};
struct quat_log_d : quat_log {};
struct quat_pow {
    template <class Q>
    XFORM_BENCH_INLINE auto operator()(const Q& q) const noexcept { return impl::quat_pow(q); }
};
struct quat_pow_d : quat_pow {};

#if defined(XFORM_BENCH_IMPL_XFORM)
struct so3_exp_jacobian {
    template <class V>
    XFORM_BENCH_INLINE auto operator()(const V& r) const noexcept { return impl::so3_exp_jacobian(r); }
};
struct so3_exp_jacobian_d : so3_exp_jacobian {};
struct so3_right_jacobian {
    template <class V>
    XFORM_BENCH_INLINE auto operator()(const V& r) const noexcept { return impl::so3_right_jacobian(r); }
};
struct so3_right_jacobian_d : so3_right_jacobian {};
struct so3_right_jacobian_inverse {
    template <class V>
    XFORM_BENCH_INLINE auto operator()(const V& r) const noexcept { return impl::so3_right_jacobian_inverse(r); }
};
struct so3_right_jacobian_inverse_d : so3_right_jacobian_inverse {};
struct so3_log_jacobian {
    template <class Q>
    XFORM_BENCH_INLINE auto operator()(const Q& q) const noexcept { return impl::so3_log_jacobian(q); }
};
struct so3_log_jacobian_d : so3_log_jacobian {};
struct se3_exp {
    template <class X>
    XFORM_BENCH_INLINE auto operator()(const X& xi) const noexcept { return impl::se3_exp(xi); }
};
struct se3_exp_d : se3_exp {};
struct se3_log {
    template <class X>
    XFORM_BENCH_INLINE auto operator()(const X& x) const noexcept { return impl::se3_log(x); }
};
struct se3_log_d : se3_log {};
#endif
} // namespace ops

namespace {
/// Registers `op/impl` (float) and `op_d/impl` (double), both over the inputs of op's stream.
template <class OpF, class OpD, class Gen, class Wrap>
void add_float_double(bool xform_only, const char* op, Gen gen, OpF opf, OpD opd, Wrap wrap) {
    const char* const name = impl::kName;
    const lie_to_impl_fn ti;
    const lie_to_impl_d_fn td;
    const lie_to_pod_fn tp;
    if (xform_only) {
        add_xform_only(op, name, [=](benchmark::State& st) { run_map1(st, op, gen, opf, ti, tp, wrap); });
        add_xform_only(std::string(op) + "_d", name, [=](benchmark::State& st) { run_map1(st, op, gen, opd, td, tp, wrap); });
    } else {
        add(op, name, [=](benchmark::State& st) { run_map1(st, op, gen, opf, ti, tp, wrap); });
        add(std::string(op) + "_d", name, [=](benchmark::State& st) { run_map1(st, op, gen, opd, td, tp, wrap); });
    }
}
} // namespace

void register_lie() {
    // Rotation vectors: uniform direction, angle uniform in (0, pi) (as rotvec_to_quat). The
    // Jacobians take both branches of their coefficients (series below 1.5 and 1.7 rad, closed
    // form above), in random order.
    add_float_double(false, "so3_exp", gen_rotvec, ops::so3_exp{}, ops::so3_exp_d{}, as_rotation{});
#if defined(XFORM_BENCH_IMPL_XFORM)
    add_float_double(true, "so3_exp_jacobian", gen_rotvec, ops::so3_exp_jacobian{}, ops::so3_exp_jacobian_d{}, as_is{});
    add_float_double(true, "so3_right_jacobian", gen_rotvec, ops::so3_right_jacobian{}, ops::so3_right_jacobian_d{}, as_is{});
    add_float_double(true, "so3_right_jacobian_inverse", gen_rotvec, ops::so3_right_jacobian_inverse{},
                     ops::so3_right_jacobian_inverse_d{}, as_is{});
#endif
    // Unit quaternions with w >= 0 (GLM's angle() is wrong for w < -cos(1/2)), as quat_to_rotvec.
    add_float_double(false, "so3_log", gen_canonical_quat, ops::so3_log{}, ops::so3_log_d{}, as_rotation{});
#if defined(XFORM_BENCH_IMPL_XFORM)
    // Uniform unit quaternions, w of either sign (the log folds the sign).
    add_float_double(true, "so3_log_jacobian", gen_unit_quat, ops::so3_log_jacobian{}, ops::so3_log_jacobian_d{}, as_is{});
    // Twists: rho in (-1, 1)^3, phi a rotation vector as above.
    add_float_double(true, "se3_exp", gen_twist, ops::se3_exp{}, ops::se3_exp_d{}, as_is{});
    // Rigid transforms: uniform unit quaternion (w of either sign), translation in (-1, 1)^3.
    add_float_double(true, "se3_log", gen_rigid, ops::se3_log{}, ops::se3_log_d{}, as_is{});
#endif
    // Pure quaternions (v, 0), |v| in (0, pi): glm::exp ignores w, so only there are the two the
    // same function (xform's exp still computes e^w).
    add_float_double(false, "quat_exp", gen_pure_quat, ops::quat_exp{}, ops::quat_exp_d{}, as_is{});
    // Non-unit quaternions, |q| in (0.5, 2), w of either sign (both logs are principal).
    add_float_double(false, "quat_log", gen_nonunit_quat, ops::quat_log{}, ops::quat_log_d{}, as_is{});
    // q^0.37, non-unit quaternions with w >= 0 (for w < 0 GLM's pow takes the long way round).
    add_float_double(false, "quat_pow", gen_nonunit_canonical_quat, ops::quat_pow{}, ops::quat_pow_d{}, as_is{});
}

} // namespace bench
