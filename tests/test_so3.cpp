// SO(3) as a Lie group (include/xform/so3.hpp): behaviour, identities and edges. Broad accuracy
// sweeps per regime are in test_lie_accuracy.cpp; here each function is held to its doc comment.
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <xform/interpolate.hpp>
#include <xform/so3.hpp>

#include "core_support.hpp"
#include "float_rounding.hpp"
#include "lie_reference.hpp"
#include "rotation_reference.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lmat3;
using xt::lquat;
using xt::lvec3;
namespace so3 = xform::so3;

template <class T>
class So3 : public ::testing::Test {};
TYPED_TEST_SUITE(So3, xt::Scalars, xt::ScalarNames);

constexpr ld kPi = xt::rng::pi();
constexpr ld kTwoPi = 2 * kPi;

// ---- helpers ---------------------------------------------------------------------------------

template <class T>
bool all_nan(const xform::vec3<T>& v) {
    return std::isnan(v.x) && std::isnan(v.y) && std::isnan(v.z);
}
template <class T>
bool all_nan(const xform::quat<T>& q) {
    return std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) && std::isnan(q.w);
}
template <class T>
bool all_nan(const xform::mat3<T>& m) {
    for (int c = 0; c < 3; ++c)
        if (!all_nan(m[c])) return false;
    return true;
}
template <class T>
bool all_finite(const xform::mat3<T>& m) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}
/// Bit-for-bit equality of two trivially copyable values (NaN equal to the same NaN, -0 != +0).
template <class X>
bool bitwise_equal(const X& a, const X& b) {
    return std::memcmp(&a, &b, sizeof(X)) == 0;
}

// Where the target has FMA, GCC and Clang fuse multiply-adds by default (-ffp-contract=fast for
// GCC, =on for Clang), and two inlined copies of the same expression may be fused differently: the
// functions documented as "bitwise the same" (and the thin wrappers) are then equal to within the
// rounding of one fused product. Without FMA in the target (or with -ffp-contract=off) they must
// be equal bit for bit.
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA) || defined(__FP_FAST_FMA)
constexpr bool kTargetHasFma = true;
#else
constexpr bool kTargetHasFma = false;
#endif

ld max_abs_ld(lvec3 v) { return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z))); }
ld max_abs_ld(const lquat& q) { return std::fmax(max_abs_ld(q.vec()), std::fabs(q.w)); }
ld max_abs_ld(const lmat3& m) { return xt::max_abs(m); }
ld max_abs_diff_ld(lvec3 a, lvec3 b) { return max_abs_ld(a - b); }
ld max_abs_diff_ld(const lquat& a, const lquat& b) { return max_abs_ld(xt::lquat{a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}); }
ld max_abs_diff_ld(const lmat3& a, const lmat3& b) { return xt::max_abs_diff(a, b); }

/// a and b computed by the same arithmetic: bit for bit without FMA in the target, otherwise
/// within `fused_eps` eps of max(1, their largest component) (the products of unit quaternions
/// round absolutely; NaN fails). Measured on x86-64-v3 with GCC's default contraction, over 40
/// seeds: see the bound.
template <class X>
::testing::AssertionResult same_arithmetic(const X& a, const X& b, ld fused_eps = 3) {
    if (bitwise_equal(a, b)) return ::testing::AssertionSuccess();
    if (!kTargetHasFma) return ::testing::AssertionFailure() << "not bitwise equal: " << a << " vs " << b;
    const auto la = xt::to_ld(a), lb = xt::to_ld(b);
    const ld d = max_abs_diff_ld(la, lb) / std::fmax(1.0L, max_abs_ld(la)) / xt::eps<typename X::value_type>();
    if (d <= fused_eps) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << d << " eps apart (FMA target): " << a << " vs " << b;
}

/// |v| <= pi to the rounding of the length itself (log's angle is at most pi; the length of the
/// vector it returns rounds once more).
template <class T>
bool in_pi_ball(const xform::vec3<T>& v) {
    return xt::length(xt::to_ld(v)) <= kPi * (1 + 2 * xt::eps<T>());
}

template <class T>
xform::mat3<T> identity3() {
    return xform::mat3<T>::identity();
}

/// max |ref_ij - m_ij| for two long double matrices, in eps of T relative to max(1, max |ref|).
template <class T>
ld lmat_error_eps(const lmat3& ref, const lmat3& m) {
    return xt::max_abs_diff(ref, m) / std::fmax(1.0L, xt::max_abs(ref)) / xt::eps<T>();
}

/// The equivalent of r (r_hat (|r| + 2 pi k), k in [-5, 5]) nearest to ref, by brute force in long
/// double; the zero vector takes ref's direction (as the header documents).
lvec3 nearest_ld(lvec3 r, lvec3 ref) {
    ld theta = xt::length(r);
    lvec3 n;
    if (theta > 0) {
        n = r / theta;
    } else {
        const ld rl = xt::length(ref);
        if (rl == 0) return r;
        n = ref / rl;
        theta = 0;
    }
    lvec3 best = r;
    ld best_d = std::numeric_limits<ld>::infinity();
    for (int k = -5; k <= 5; ++k) {
        const lvec3 c = n * (theta + kTwoPi * k);
        const ld d = xt::length(c - ref);
        if (d < best_d) {
            best_d = d;
            best = c;
        }
    }
    return best;
}

/// log(exp(r)) in long double: the pi-ball equivalent of r (accurate when |r| is exact, e.g. for
/// an axis-aligned r: glibc's sinl and cosl reduce large arguments exactly).
lvec3 canonical_ld(lvec3 r) { return xt::log_ld(xt::exp_lquat(r)); }

// Finite-difference Jacobians of the long double exp and log (fd_jacobian3: central differences
// with one Richardson step), straight from the definitions in so3.hpp. The step is 3e-4, not
// fd_jacobian3's default 1e-4: below it the long double rounding of the exp / log values divided
// by h dominates, above it the O(h^4) truncation. Measured at |phi| = 4.5 (the worst input here), in
// double eps: J_l 52 (h = 1e-4), 6.0 (3e-4), 5.5 (1e-3); J_l^-1 36, 13, 85.
constexpr ld kFdStep = 3e-4L;
/// J_r: exp(phi + d) = exp(phi) exp(J_r d), so J_r = d/dx log(exp(phi)^-1 exp(x)) at x = phi.
lmat3 fd_right_jacobian(lvec3 phi) {
    const lquat inv = xt::conj(xt::exp_lquat(phi));
    return xt::fd_jacobian3([&](lvec3 x) { return xt::log_ld(inv * xt::exp_lquat(x)); }, phi, kFdStep);
}
/// J_l: exp(phi + d) = exp(J_l d) exp(phi), so J_l = d/dx log(exp(x) exp(phi)^-1) at x = phi.
lmat3 fd_left_jacobian(lvec3 phi) {
    const lquat inv = xt::conj(xt::exp_lquat(phi));
    return xt::fd_jacobian3([&](lvec3 x) { return xt::log_ld(xt::exp_lquat(x) * inv); }, phi, kFdStep);
}
/// J_r^-1 = d/dd log(exp(phi) exp(d)) at d = 0, the log taken on phi's branch (nearest to phi),
/// so that it stays smooth where |phi| is near or beyond pi.
lmat3 fd_right_jacobian_inverse(lvec3 phi) {
    const lquat x = xt::exp_lquat(phi);
    return xt::fd_jacobian3([&](lvec3 d) { return nearest_ld(xt::log_ld(x * xt::exp_lquat(d)), phi); }, lvec3{}, kFdStep);
}
/// J_l^-1 = d/dd log(exp(d) exp(phi)) at d = 0, on phi's branch.
lmat3 fd_left_jacobian_inverse(lvec3 phi) {
    const lquat x = xt::exp_lquat(phi);
    return xt::fd_jacobian3([&](lvec3 d) { return nearest_ld(xt::log_ld(xt::exp_lquat(d) * x), phi); }, lvec3{}, kFdStep);
}

/// Rotation vectors phi = angle * axis for the regimes the Jacobian tests need: tiny (1e-8,
/// 1e-4), generic, near pi (pi - 1e-3, pi - 1e-6) and beyond pi (4.5, away from the 2 pi shell),
/// over the axes of axis_regimes; each rounded to T.
template <class T>
std::vector<xform::vec3<T>> jacobian_inputs(xt::rng& r) {
    std::vector<xform::vec3<T>> out;
    const std::vector<lvec3> axes = xt::axis_regimes<T>(r, 4);
    for (const ld a : {1e-8L, 1e-4L, 0.3L, 1.0L, 2.0L, 3.0L, kPi - 1e-3L, kPi - 1e-6L, 4.5L})
        for (const lvec3& u : axes) out.push_back(xt::from_ld<T>(u * a));
    return out;
}

/// The conditioning of the inverse Jacobians at |phi| = t: 1 in the pi-ball, t / |2 pi k - t| beyond,
/// 2 pi k the nearest shell (the rounding of |phi|, eps t, moves the pole term (t/2) cot(t/2) by
/// eps t / |2 pi k - t| of its size).
ld inverse_conditioning(ld t) {
    if (t <= kPi) return 1;
    const ld k = std::fmax(1, std::round(t / kTwoPi));
    return std::fmax(1, t / std::fabs(kTwoPi * k - t));
}

/// Uniformly random rotation vectors with |phi| in [lo, hi), rounded to T.
template <class T>
xform::vec3<T> random_tangent(xt::rng& r, ld lo, ld hi) {
    return xt::from_ld<T>(r.unit_vector() * r.uniform(lo, hi));
}

/// A random unit quaternion rounded to T.
template <class T>
xform::quat<T> random_rotation(xt::rng& r) {
    return xt::from_ld<T>(r.unit_quat());
}

// ---- Jacobians against finite differences ------------------------------------------------------

// The closed-form long double references (lie_reference.hpp) are the defining formulas; their
// finite differences prove them. The FD error is ~1e-15 relative: below float eps, not below
// double eps, so float Jacobians are also asserted directly against the FD and double Jacobians
// against the closed form.
TYPED_TEST(So3, TheClosedFormJacobiansAreTheDerivativesOfExpAndLog) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(101);
    xt::worst_case jl, jr, jli, jri;
    for (const xform::vec3<T>& p : jacobian_inputs<T>(r)) {
        const lvec3 phi = xt::to_ld(p);
        auto where = [&] { return xt::str(phi); };
        jl.add(lmat_error_eps<double>(xt::so3_left_jacobian_ld(phi), fd_left_jacobian(phi)), where);
        jr.add(lmat_error_eps<double>(xt::so3_right_jacobian_ld(phi), fd_right_jacobian(phi)), where);
        jli.add(lmat_error_eps<double>(xt::so3_left_jacobian_inverse_ld(phi), fd_left_jacobian_inverse(phi)), where);
        jri.add(lmat_error_eps<double>(xt::so3_right_jacobian_inverse_ld(phi), fd_right_jacobian_inverse(phi)), where);
    }
    // in double eps, the FD's own error, worst at |phi| = 4.5: measured J_l, J_r 22, J_l^-1 14,
    // J_r^-1 12 (worst of float and double inputs over 40 seeds); below 3 for |phi| <= pi
    xt::record_measured(std::string("closed form vs FD, J_l, in double eps, at ") + xt::type_name<T>() + " inputs", jl.err);
    xt::record_measured(std::string("closed form vs FD, J_l^-1, in double eps, at ") + xt::type_name<T>() + " inputs", jli.err);
    xt::record_measured(std::string("closed form vs FD, J_r^-1, in double eps, at ") + xt::type_name<T>() + " inputs", jri.err);
    EXPECT_LE(jl.err, 25) << jl.where;
    EXPECT_LE(jr.err, 25) << jr.where;
    EXPECT_LE(jli.err, 25) << jli.where;
    EXPECT_LE(jri.err, 25) << jri.where;
}

TYPED_TEST(So3, JacobiansMatchTheClosedFormReference) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(102);
    std::vector<xform::vec3<T>> inputs = jacobian_inputs<T>(r);
    for (int i = 0; i < 200; ++i) inputs.push_back(random_tangent<T>(r, 0, kPi));
    for (int i = 0; i < 100; ++i) inputs.push_back(random_tangent<T>(r, kPi, 12));
    // [function][0: |phi| <= pi, 1: beyond]; the inverses beyond pi divided by their conditioning
    xt::worst_case w[4][2];
    const char* names[4] = {"J_l", "J_r", "J_l^-1", "J_r^-1"};
    for (const xform::vec3<T>& p : inputs) {
        const lvec3 phi = xt::to_ld(p);
        const ld t = xt::length(phi), cond = inverse_conditioning(t);
        const int g = t <= kPi ? 0 : 1;
        auto where = [&] { return xt::str(phi); };
        w[0][g].add(xt::matrix_error_eps<T>(xt::so3_left_jacobian_ld(phi), so3::left_jacobian(p)), where);
        w[1][g].add(xt::matrix_error_eps<T>(xt::so3_right_jacobian_ld(phi), so3::right_jacobian(p)), where);
        w[2][g].add(xt::matrix_error_eps<T>(xt::so3_left_jacobian_inverse_ld(phi), so3::left_jacobian_inverse(p)) / cond, where);
        w[3][g].add(xt::matrix_error_eps<T>(xt::so3_right_jacobian_inverse_ld(phi), so3::right_jacobian_inverse(p)) / cond, where);
    }
    for (int f = 0; f < 4; ++f) {
        xt::record_measured(std::string(names[f]) + " vs reference, |phi| <= pi, " + xt::type_name<T>(), w[f][0].err);
        xt::record_measured(std::string(names[f]) + (f < 2 ? " vs reference, |phi| > pi, " : " vs reference / conditioning, |phi| > pi, ") +
                                xt::type_name<T>(), w[f][1].err);
    }
    // measured (worst of float and double, GCC with FMA and Clang without, over 40 seeds): J in the
    // pi-ball 2.02 (near pi: three rounded terms per entry), beyond 2.42 (the coefficient
    // 2 sin^2(t/2)/t inherits the rounding of |phi|); J^-1 in the pi-ball 1.43, beyond (over the
    // conditioning t / |2 pi k - t|) 1.64
    for (int f = 0; f < 4; ++f) {
        EXPECT_LE(w[f][0].err, f < 2 ? 2.25 : 1.75) << names[f] << " at " << w[f][0].where;
        EXPECT_LE(w[f][1].err, f < 2 ? 2.75 : 2) << names[f] << " at " << w[f][1].where;
    }
}

TEST(So3Float, JacobiansMatchTheFiniteDifferencesDirectly) {
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(103);
    xt::worst_case jl, jr, jli, jri;
    for (const xform::vec3f& p : jacobian_inputs<float>(r)) {
        const lvec3 phi = xt::to_ld(p);
        auto where = [&] { return xt::str(phi); };
        jl.add(xt::matrix_error_eps<float>(fd_left_jacobian(phi), so3::left_jacobian(p)), where);
        jr.add(xt::matrix_error_eps<float>(fd_right_jacobian(phi), so3::right_jacobian(p)), where);
        const ld cond = inverse_conditioning(xt::length(phi));
        jli.add(xt::matrix_error_eps<float>(fd_left_jacobian_inverse(phi), so3::left_jacobian_inverse(p)) / cond, where);
        jri.add(xt::matrix_error_eps<float>(fd_right_jacobian_inverse(phi), so3::right_jacobian_inverse(p)) / cond, where);
    }
    xt::record_measured("J_l float vs FD", jl.err);
    xt::record_measured("J_r^-1 float vs FD / conditioning", jri.err);
    // measured 1.59, 1.59, 1.37, 1.37 float eps over 40 seeds (the FD's error is ~1e-8 of that)
    EXPECT_LE(jl.err, 1.75) << jl.where;
    EXPECT_LE(jr.err, 1.75) << jr.where;
    EXPECT_LE(jli.err, 1.75) << jli.where;
    EXPECT_LE(jri.err, 1.75) << jri.where;
}

// exp(phi + d) = exp(phi) exp(J_r d) + O(|d|^2): halving d quarters the residual. A wrong Jacobian
// (J_l in J_r's place) leaves a first-order residual, which only halves: the test tells them apart.
TYPED_TEST(So3, TheJacobiansLinearizeExpToSecondOrder) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(104);
    ld worst_ratio = 0, worst_swapped = 0, worst_constant = 0;  // |ratio - 4|, |ratio - 2|, residual / |d|^2
    for (const ld a : {0.5L, 1.0L, 2.5L, kPi - 1e-3L, 5.0L}) {
        const lvec3 phi = xt::to_ld(xt::from_ld<T>(r.unit_vector() * a));
        const lvec3 u = r.unit_vector();
        const lquat e = xt::exp_lquat(phi);
        const lmat3 jr = xt::to_ld(so3::right_jacobian(xt::from_ld<T>(phi)));
        const lmat3 jl = xt::to_ld(so3::left_jacobian(xt::from_ld<T>(phi)));
        auto right_residual = [&](const lmat3& j, ld s) {
            const lvec3 d = u * s;
            return xt::quat_rotation_distance(xt::exp_lquat(phi + d), e * xt::exp_lquat(j * d));
        };
        auto left_residual = [&](const lmat3& j, ld s) {
            const lvec3 d = u * s;
            return xt::quat_rotation_distance(xt::exp_lquat(phi + d), xt::exp_lquat(j * d) * e);
        };
        for (ld s = 1e-2L; s > 1e-3L; s /= 2) {
            // the library's Jacobians and the long double reference: second order
            for (const lmat3& j : {jr, xt::so3_right_jacobian_ld(phi)}) {
                const ld ratio = right_residual(j, s) / right_residual(j, s / 2);
                worst_ratio = std::fmax(worst_ratio, std::fabs(ratio - 4));
                EXPECT_NEAR(static_cast<double>(ratio), 4.0, 0.01) << "J_r at |phi| " << static_cast<double>(a) << " d " << static_cast<double>(s);
                worst_constant = std::fmax(worst_constant, right_residual(j, s) / (s * s));
            }
            for (const lmat3& j : {jl, xt::so3_left_jacobian_ld(phi)}) {
                const ld ratio = left_residual(j, s) / left_residual(j, s / 2);
                worst_ratio = std::fmax(worst_ratio, std::fabs(ratio - 4));
                EXPECT_NEAR(static_cast<double>(ratio), 4.0, 0.01) << "J_l at |phi| " << static_cast<double>(a) << " d " << static_cast<double>(s);
                worst_constant = std::fmax(worst_constant, left_residual(j, s) / (s * s));
            }
            // the swapped Jacobians are only first order
            const ld swapped = right_residual(jl, s) / right_residual(jl, s / 2);
            worst_swapped = std::fmax(worst_swapped, std::fabs(swapped - 2));
            EXPECT_NEAR(static_cast<double>(swapped), 2.0, 0.01) << "J_l used as J_r at |phi| " << static_cast<double>(a);
        }
    }
    std::printf("[measured] %s: second-order ratio within %.3Lg of 4, residual <= %.3Lg |d|^2; swapped ratio within %.3Lg of 2\n",
                xt::type_name<T>(), worst_ratio, worst_constant, worst_swapped);
    // measured over 40 seeds: ratios within 0.0025 of 4 (third-order terms, O(|d|)) and 0.004 of 2,
    // residual at most 0.16 |d|^2
    EXPECT_LT(worst_constant, 0.2);
}

// ---- Jacobian identities -----------------------------------------------------------------------

TYPED_TEST(So3, RightJacobianIsLeftJacobianOfMinusPhiExactlyAndItsTranspose) {
    using T = TypeParam;
    xt::rng r(105);
    xt::worst_case tr, tri;
    std::vector<xform::vec3<T>> inputs = jacobian_inputs<T>(r);
    for (int i = 0; i < 200; ++i) inputs.push_back(random_tangent<T>(r, 0, 10));
    for (const xform::vec3<T>& p : inputs) {
        // J_r(phi) == J_l(-phi): the same arithmetic on -n, bit for bit
        EXPECT_TRUE(same_arithmetic(so3::right_jacobian(p), so3::left_jacobian(-p))) << p;
        EXPECT_TRUE(same_arithmetic(so3::right_jacobian_inverse(p), so3::left_jacobian_inverse(-p))) << p;
        // J_r == J_l^T: the off-diagonal products b n_i n_j round in a different order
        const lmat3 jl = xt::to_ld(so3::left_jacobian(p)), jli = xt::to_ld(so3::left_jacobian_inverse(p));
        tr.add(lmat_error_eps<T>(xt::transpose(jl), xt::to_ld(so3::right_jacobian(p))), [&] { return xt::str(p); });
        tri.add(lmat_error_eps<T>(xt::transpose(jli), xt::to_ld(so3::right_jacobian_inverse(p))), [&] { return xt::str(p); });
    }
    // the products b n_i n_j round in a different order: measured 0.5 with FMA (the product fused
    // into the sum), 1.0 without (two roundings); J^-1 (c n_i n_j up to 3.5) 1.0 and 1.22 eps of the
    // matrix's scale, over 40 seeds
    xt::record_measured(std::string("J_r vs J_l^T ") + xt::type_name<T>(), tr.err);
    xt::record_measured(std::string("J_r^-1 vs J_l^-T ") + xt::type_name<T>(), tri.err);
    EXPECT_LE(tr.err, 1.25) << tr.where;
    EXPECT_LE(tri.err, 1.5) << tri.where;
}

TYPED_TEST(So3, JacobianTimesItsInverseIsTheIdentityInThePiBall) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(106);
    xt::worst_case left, right;
    std::vector<xform::vec3<T>> inputs;
    for (const xform::vec3<T>& p : jacobian_inputs<T>(r))
        if (xt::length(xt::to_ld(p)) <= kPi) inputs.push_back(p);
    for (int i = 0; i < 300; ++i) inputs.push_back(random_tangent<T>(r, 0, kPi));
    for (const T a : xt::angle_regimes<T>())
        if (static_cast<ld>(a) <= kPi) inputs.push_back(xt::from_ld<T>(xt::normalize(r.unit_vector()) * static_cast<ld>(a)));
    for (const xform::vec3<T>& p : inputs) {
        const lmat3 i3{};
        const lmat3 jl = xt::to_ld(so3::left_jacobian(p)), jli = xt::to_ld(so3::left_jacobian_inverse(p));
        const lmat3 jr = xt::to_ld(so3::right_jacobian(p)), jri = xt::to_ld(so3::right_jacobian_inverse(p));
        auto where = [&] { return xt::str(p); };
        left.add(std::fmax(lmat_error_eps<T>(i3, jl * jli), lmat_error_eps<T>(i3, jli * jl)), where);
        right.add(std::fmax(lmat_error_eps<T>(i3, jr * jri), lmat_error_eps<T>(i3, jri * jr)), where);
    }
    xt::record_measured(std::string("J_l J_l^-1 - I ") + xt::type_name<T>(), left.err);
    xt::record_measured(std::string("J_r J_r^-1 - I ") + xt::type_name<T>(), right.err);
    // measured 3.89 (left) and 3.91 (right) eps, worst of float and double over 40 seeds (near pi,
    // where J^-1 reaches pi^2/4 + 1)
    EXPECT_LE(left.err, 4.5) << left.where;
    EXPECT_LE(right.err, 4.5) << right.where;
}

TYPED_TEST(So3, LeftJacobianIsTheRotationTimesTheRightJacobian) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(107);
    xt::worst_case w;
    for (int i = 0; i < 300; ++i) {
        const xform::vec3<T> p = random_tangent<T>(r, 0, 8);
        const lvec3 phi = xt::to_ld(p);
        // the identity itself, in long double
        EXPECT_LE(lmat_error_eps<double>(xt::so3_left_jacobian_ld(phi), xt::to_lmat3(xt::exp_lquat(phi)) * xt::so3_right_jacobian_ld(phi)), 0.01);  // 0.002
        // and the library's matrices: J_l = Ad_exp(phi) J_r
        const lmat3 prod = xt::to_ld(so3::adjoint(so3::exp(p))) * xt::to_ld(so3::right_jacobian(p));
        w.add(lmat_error_eps<T>(xt::to_ld(so3::left_jacobian(p)), prod), [&] { return xt::str(p); });
    }
    xt::record_measured(std::string("J_l vs R J_r ") + xt::type_name<T>(), w.err);
    EXPECT_LE(w.err, 2.5) << w.where;  // measured 2.24 eps over 40 seeds
}

// ---- Jacobian edges ----------------------------------------------------------------------------

TYPED_TEST(So3, AllJacobiansAreExactlyTheIdentityAtZero) {
    using T = TypeParam;
    for (const xform::vec3<T> z : {xform::vec3<T>(), xform::vec3<T>(-T(0), T(0), -T(0))}) {
        EXPECT_EQ(so3::left_jacobian(z), identity3<T>());
        EXPECT_EQ(so3::right_jacobian(z), identity3<T>());
        EXPECT_EQ(so3::left_jacobian_inverse(z), identity3<T>());
        EXPECT_EQ(so3::right_jacobian_inverse(z), identity3<T>());
        EXPECT_EQ(so3::exp_with_jacobian(z).right_jacobian, identity3<T>());
    }
}

// J_l(phi) = I + hat(phi)/2 + O(|phi|^2) and J_l^-1(phi) = I - hat(phi)/2 + O(|phi|^2): at 1e-30 and
// at denormal phi the off-diagonal entries are +-phi_i / 2, and the matrices match the reference.
TYPED_TEST(So3, TinyAndDenormalPhiGiveIPlusHalfHatPhi) {
    using T = TypeParam;
    const T dn = std::numeric_limits<T>::denorm_min();
    for (const xform::vec3<T> p : {xform::vec3<T>(T(1e-30), T(-2e-30), T(3e-30)), xform::vec3<T>(dn * 64, -dn * 128, dn * 32),
                                   xform::vec3<T>(dn, 0, 0), xform::vec3<T>(std::numeric_limits<T>::min(), 0, 0)}) {
        const lvec3 phi = xt::to_ld(p);
        EXPECT_LE(xt::matrix_error_eps<T>(xt::so3_left_jacobian_ld(phi), so3::left_jacobian(p)), 0.5) << p;
        EXPECT_LE(xt::matrix_error_eps<T>(xt::so3_right_jacobian_ld(phi), so3::right_jacobian(p)), 0.5) << p;
        EXPECT_LE(xt::matrix_error_eps<T>(xt::so3_left_jacobian_inverse_ld(phi), so3::left_jacobian_inverse(p)), 0.5) << p;
        EXPECT_LE(xt::matrix_error_eps<T>(xt::so3_right_jacobian_inverse_ld(phi), so3::right_jacobian_inverse(p)), 0.5) << p;
        // the diagonal is exactly 1 (the second-order terms are far below eps)
        const xform::mat3<T> jli = so3::left_jacobian_inverse(p);
        for (int i = 0; i < 3; ++i) EXPECT_EQ(jli[i][i], T(1)) << p;
        // J_l^-1's off-diagonal entries are those of -hat(phi)/2 ((2, 1) = -phi_x / 2 ...), to within
        // the rounding of a denormal (one unit of denorm_min) or 2 eps relative
        const lmat3 h = xt::hat(phi) * -0.5L;
        for (int c = 0; c < 3; ++c)
            for (int rr = 0; rr < 3; ++rr) {
                if (c == rr) continue;
                const ld ref = h.at(rr, c), got = static_cast<ld>(jli[c][rr]);
                EXPECT_LE(std::fabs(got - ref), std::fmax(static_cast<ld>(dn), 2 * xt::eps<T>() * std::fabs(ref))) << p << " entry " << rr << "," << c;
            }
    }
}

// The same for J_l's +hat(phi)/2 term. The coefficient (1 - cos t)/t was computed as
// 2 sin^2(t/2)/t, whose square underflowed below t ~ 2 sqrt(min) (float 2e-19, double 3e-154):
// J_l(1e-30) in float was exactly I. The header now computes 2 sh (sh / t).
TYPED_TEST(So3, TinyAndDenormalPhiKeepTheHalfHatPhiTermOfTheLeftJacobian) {
    using T = TypeParam;
    const T dn = std::numeric_limits<T>::denorm_min();
    for (const xform::vec3<T> p : {xform::vec3<T>(T(1e-30), T(-2e-30), T(3e-30)), xform::vec3<T>(dn * 64, -dn * 128, dn * 32),
                                   xform::vec3<T>(std::numeric_limits<T>::min(), 0, 0)}) {
        const lvec3 phi = xt::to_ld(p);
        const xform::mat3<T> jl = so3::left_jacobian(p);
        const lmat3 h = xt::hat(phi) * 0.5L;
        for (int c = 0; c < 3; ++c)
            for (int rr = 0; rr < 3; ++rr) {
                if (c == rr) continue;
                const ld ref = h.at(rr, c), got = static_cast<ld>(jl[c][rr]);
                EXPECT_LE(std::fabs(got - ref), std::fmax(static_cast<ld>(dn), 2 * xt::eps<T>() * std::fabs(ref))) << p << " entry " << rr << "," << c;
            }
    }
}

TYPED_TEST(So3, JacobiansOfHugePhiAreFiniteAndMatchTheReference) {
    using T = TypeParam;
    xt::rng r(108);
    for (const ld big : {1e30L, 1e15L, static_cast<ld>(std::numeric_limits<T>::max()) / 8}) {
        const xform::vec3<T> p = xt::from_ld<T>(xt::normalize(r.unit_vector()) * big);
        const lvec3 phi = xt::to_ld(p);
        ASSERT_TRUE(all_finite(so3::left_jacobian(p))) << p;
        ASSERT_TRUE(all_finite(so3::right_jacobian(p))) << p;
        // J_l -> n n^T + (terms of order 1/t): the axis is accurate, the angle's rounding does not matter
        EXPECT_LE(xt::matrix_error_eps<T>(xt::so3_left_jacobian_ld(phi), so3::left_jacobian(p)), 2.75) << p;  // measured 2.36, 40 seeds
        EXPECT_LE(xt::matrix_error_eps<T>(xt::so3_right_jacobian_ld(phi), so3::right_jacobian(p)), 2.75) << p;
    }
}

// J^-1 grows like 1 / |2 pi k - t| near the shells: its largest entry is |c| - 1 with
// c = 1 - (t/2) cot(t/2) ~ t / (2 pi k - t), so max |J^-1| * |2 pi k - t| ~ 2 pi k.
TYPED_TEST(So3, InverseJacobiansGrowLikeOneOverTheDistanceToTheShells) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(109);
    const lvec3 axis_x{1, 0, 0};
    const std::vector<ld> deltas = std::is_same<T, float>::value ? std::vector<ld>{1e-1L, 1e-2L, 1e-3L, 1e-4L}
                                                                 : std::vector<ld>{1e-1L, 1e-2L, 1e-3L, 1e-5L, 1e-8L};
    xt::worst_case aligned, random_axis;
    for (const ld shell : {kTwoPi, 2 * kTwoPi}) {
        for (const ld delta : deltas) {
            for (const ld side : {-1.0L, 1.0L}) {
                // an axis-aligned phi has an exact length: the matrix is accurate to a few eps of its scale
                const xform::vec3<T> p = xt::from_ld<T>(axis_x * (shell + side * delta));
                const lvec3 phi = xt::to_ld(p);
                const ld d = std::fabs(shell - xt::length(phi));  // the rounded input's distance to the shell
                const xform::mat3<T> m = so3::right_jacobian_inverse(p);
                ASSERT_TRUE(all_finite(m)) << p;
                const ld growth = static_cast<ld>(xform::max_abs(m)) * d;
                EXPECT_NEAR(static_cast<double>(growth), static_cast<double>(shell), 1.5 * static_cast<double>(d))
                    << "shell " << static_cast<double>(shell) << " delta " << static_cast<double>(side * delta);
                aligned.add(xt::matrix_error_eps<T>(xt::so3_right_jacobian_inverse_ld(phi), m), [&] { return xt::str(phi); });
                aligned.add(xt::matrix_error_eps<T>(xt::so3_left_jacobian_inverse_ld(phi), so3::left_jacobian_inverse(p)),
                            [&] { return xt::str(phi); });
                // a random axis: |phi| is rounded by ~eps t, which moves c by ~eps t^2 / d^2: relative to
                // the matrix's scale t / d that is ~eps t / d
                const xform::vec3<T> q = xt::from_ld<T>(xt::normalize(r.unit_vector()) * (shell + side * delta));
                const lvec3 psi = xt::to_ld(q);
                const ld dq = std::fabs(shell - xt::length(psi));
                random_axis.add(xt::matrix_error_eps<T>(xt::so3_right_jacobian_inverse_ld(psi), so3::right_jacobian_inverse(q)) * dq / shell,
                                [&] { return xt::str(psi); });
            }
        }
    }
    xt::record_measured(std::string("J^-1 near 2 pi k, axis-aligned, ") + xt::type_name<T>(), aligned.err);
    xt::record_measured(std::string("J^-1 near 2 pi k, random axis, error * d / t, ") + xt::type_name<T>(), random_axis.err);
    // measured 0.86 (aligned) and 0.73 (random axis, scaled) eps over 40 seeds
    EXPECT_LE(aligned.err, 1.25) << aligned.where;
    EXPECT_LE(random_axis.err, 1) << random_axis.where;
    // the growth at t = 2 pi - 1e-3 as a number: max entry 2 pi / 1e-3 - 1 = 6282 (in float the
    // rounded t is 2.3e-7 farther from the shell: 6280.7)
    const xform::mat3<T> m = so3::left_jacobian_inverse(xt::from_ld<T>(axis_x * (kTwoPi - 1e-3L)));
    EXPECT_NEAR(static_cast<double>(xform::max_abs(m)), 6282.2, 2.0);
}

TYPED_TEST(So3, InverseJacobiansAtTheRoundedTwoPiAreFiniteButHuge) {
    using T = TypeParam;
    const xform::vec3<T> p(xform::two_pi_v<T>, 0, 0);
    const lvec3 phi = xt::to_ld(p);
    const xform::mat3<T> m = so3::right_jacobian_inverse(p);
    ASSERT_TRUE(all_finite(m));
    EXPECT_GT(static_cast<ld>(xform::max_abs(m)), 0.1L / xt::eps<T>());
    // and even there the matrix is the exact one of the rounded input (the axis-aligned length is exact)
    EXPECT_LE(xt::matrix_error_eps<T>(xt::so3_right_jacobian_inverse_ld(phi), m), 0.5);  // measured 0.29
}

TYPED_TEST(So3, JacobiansOfNanOrInfinityAreNanInEveryEntry) {
    using T = TypeParam;
    const T n = xt::nan_v<T>(), inf = xt::inf_v<T>();
    for (const xform::vec3<T> p : {xform::vec3<T>(n, 0, 0), xform::vec3<T>(0, 0, n), xform::vec3<T>(1, n, 2), xform::vec3<T>(inf, 0, 0),
                                   xform::vec3<T>(0, -inf, 0), xform::vec3<T>(inf, inf, 1)}) {
        EXPECT_TRUE(all_nan(so3::left_jacobian(p))) << p << "\n" << so3::left_jacobian(p);
        EXPECT_TRUE(all_nan(so3::right_jacobian(p))) << p << "\n" << so3::right_jacobian(p);
        EXPECT_TRUE(all_nan(so3::left_jacobian_inverse(p))) << p << "\n" << so3::left_jacobian_inverse(p);
        EXPECT_TRUE(all_nan(so3::right_jacobian_inverse(p))) << p << "\n" << so3::right_jacobian_inverse(p);
        EXPECT_TRUE(all_nan(so3::exp_with_jacobian(p).right_jacobian)) << p;
    }
}

// ---- exp, log and the fused forms ----------------------------------------------------------------

TYPED_TEST(So3, ExpAndLogAreTheRotationVectorMaps) {
    using T = TypeParam;
    xt::rng r(110);
    for (int i = 0; i < 100; ++i) {
        const xform::vec3<T> p = random_tangent<T>(r, 0, 12);
        const xform::quat<T> q = random_rotation<T>(r);
        EXPECT_TRUE(same_arithmetic(so3::exp(p), xform::quat_from_rotation_vector(p)));
        EXPECT_TRUE(same_arithmetic(so3::log(q), xform::rotation_vector(q)));
        EXPECT_TRUE(same_arithmetic(so3::log(xform::to_mat3(q)), xform::rotation_vector(xform::to_mat3(q))));
    }
}

template <class T>
std::vector<xform::vec3<T>> fused_inputs(xt::rng& r) {
    std::vector<xform::vec3<T>> inputs = jacobian_inputs<T>(r);
    for (int i = 0; i < 300; ++i) inputs.push_back(random_tangent<T>(r, 0, 20));
    const T dn = std::numeric_limits<T>::denorm_min();
    inputs.insert(inputs.end(), {xform::vec3<T>(), xform::vec3<T>(-T(0), 0, 0), xform::vec3<T>(dn, -dn, 0), xform::vec3<T>(T(1e30), 0, T(-1e30)),
                                 xform::vec3<T>(xform::pi_v<T>, 0, 0), xform::vec3<T>(0, -xform::two_pi_v<T>, 0)});
    return inputs;
}

TYPED_TEST(So3, ExpWithJacobianIsBitwiseExpAndTheRightJacobian) {
    using T = TypeParam;
    xt::rng r(111);
    for (const xform::vec3<T>& p : fused_inputs<T>(r)) {
        const so3::exp_and_jacobian<T> e = so3::exp_with_jacobian(p);
        EXPECT_TRUE(same_arithmetic(e.rotation, so3::exp(p))) << p;
        EXPECT_TRUE(same_arithmetic(e.right_jacobian, so3::right_jacobian(p))) << p;
    }
}

// The tangent is bitwise log(x); the matrix takes the axis and cot(theta/2) from the quaternion
// (|v| and w), so it is J_r^-1(log(x)) to rounding, unit or not, either sign.
TYPED_TEST(So3, LogWithJacobianIsBitwiseLogAndTheInverseRightJacobianOfItToRounding) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(111);
    xt::worst_case vs_separate, vs_ref;
    std::vector<xform::quat<T>> qs;
    for (const xform::vec3<T>& p : fused_inputs<T>(r)) {
        const xform::quat<T> x = so3::exp(p);
        qs.insert(qs.end(), {x, -x, x * T(1.5), x * T(0.75)});
    }
    const xform::vec3<T> u = xform::normalize(xform::vec3<T>(2, -1, 2));
    qs.insert(qs.end(), {xform::quat<T>(u, T(0)), xform::quat<T>(-u, -T(0)), xform::quat<T>::zero()});  // exactly pi; zero
    for (const xform::quat<T>& q : qs) {
        const so3::log_and_jacobian<T> l = so3::log_with_jacobian(q);
        EXPECT_TRUE(same_arithmetic(l.tangent, so3::log(q))) << q;
        auto where = [&] { return xt::str(q); };
        vs_separate.add(lmat_error_eps<T>(xt::to_ld(so3::right_jacobian_inverse(so3::log(q))), xt::to_ld(l.right_jacobian_inverse)), where);
        vs_ref.add(xt::matrix_error_eps<T>(xt::so3_right_jacobian_inverse_ld(xt::to_ld(l.tangent)), l.right_jacobian_inverse), where);
    }
    xt::record_measured(std::string("log_with_jacobian J_r^-1 vs right_jacobian_inverse(log) ") + xt::type_name<T>(), vs_separate.err);
    xt::record_measured(std::string("log_with_jacobian J_r^-1 vs reference at its tangent ") + xt::type_name<T>(), vs_ref.err);
    // measured up to 3.1 eps of the matrix's scale apart (the header says "about 1 eps"), each
    // within 2.6 eps of the reference (worst for non-unit q), over 40 seeds
    EXPECT_LE(vs_separate.err, 3.5) << vs_separate.where;
    EXPECT_LE(vs_ref.err, 3) << vs_ref.where;
    // the zero quaternion and the identity: the identity matrix exactly
    EXPECT_EQ(so3::log_with_jacobian(xform::quat<T>::zero()).right_jacobian_inverse, identity3<T>());
    EXPECT_EQ(so3::log_with_jacobian(xform::quat<T>()).right_jacobian_inverse, identity3<T>());
    EXPECT_EQ(so3::log_with_jacobian(-xform::quat<T>()).tangent, xform::vec3<T>());
}

TYPED_TEST(So3, LogWithJacobianGivesTheDerivativeOfLogInTheLocalFrame) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(112);
    xt::worst_case w;
    for (int i = 0; i < 50; ++i) {
        const xform::quat<T> x = random_rotation<T>(r);
        const so3::log_and_jacobian<T> l = so3::log_with_jacobian(x);
        // log(x exp(d)) ~= log(x) + J_r^-1 d, on log(x)'s branch
        const lvec3 phi = xt::to_ld(l.tangent);
        const lquat xl = xt::exp_lquat(phi);
        const lmat3 fd = xt::fd_jacobian3([&](lvec3 d) { return nearest_ld(xt::log_ld(xl * xt::exp_lquat(d)), phi); }, lvec3{}, kFdStep);
        w.add(xt::matrix_error_eps<T>(fd, l.right_jacobian_inverse), [&] { return xt::str(x); });
    }
    xt::record_measured(std::string("log_with_jacobian J_r^-1 vs FD ") + xt::type_name<T>(), w.err);
    // float: the library's error; double: the FD's own ~2e-15 dominates (measured 1.9 float, 9.8
    // double, over 40 seeds)
    const ld bound = std::is_same<T, float>::value ? 2.5L : 12.0L;
    EXPECT_LE(w.err, bound) << w.where;
}

// ---- plus, minus, between, adjoint ---------------------------------------------------------------

TYPED_TEST(So3, MinusUndoesPlusInBothForms) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(113);
    xt::worst_case right, left;
    for (int i = 0; i < 500; ++i) {
        const xform::quat<T> x = random_rotation<T>(r);
        const ld mag = i % 5 == 0 ? r.uniform(1e-8L, 1e-3L) : r.uniform(0, kPi - 1e-2L);
        const xform::vec3<T> tau = xt::from_ld<T>(r.unit_vector() * mag);
        auto where = [&] { return xt::str(x, tau); };
        // absolute error: two products and a log, each eps-accurate in the components
        right.add(xt::max_abs_diff(xt::to_ld(tau), so3::minus_right(so3::plus_right(x, tau), x)) / xt::eps<T>(), where);
        left.add(xt::max_abs_diff(xt::to_ld(tau), so3::minus_left(so3::plus_left(x, tau), x)) / xt::eps<T>(), where);
    }
    xt::record_measured(std::string("minus_right(plus_right(x, tau), x) - tau ") + xt::type_name<T>(), right.err);
    xt::record_measured(std::string("minus_left(plus_left(x, tau), x) - tau ") + xt::type_name<T>(), left.err);
    EXPECT_LE(right.err, 5) << right.where;  // measured 4 (right) and 4 (left) eps over 40 seeds
    EXPECT_LE(left.err, 5) << left.where;
}

TYPED_TEST(So3, PlusUndoesMinusUpToSign) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(114);
    xt::worst_case right, left;
    for (int i = 0; i < 500; ++i) {
        const xform::quat<T> x = random_rotation<T>(r), y = random_rotation<T>(r);
        auto where = [&] { return xt::str(x, y); };
        right.add(xt::quat_distance_up_to_sign(xt::to_ld(y), so3::plus_right(x, so3::minus_right(y, x))) / xt::eps<T>(), where);
        left.add(xt::quat_distance_up_to_sign(xt::to_ld(y), so3::plus_left(x, so3::minus_left(y, x))) / xt::eps<T>(), where);
    }
    xt::record_measured(std::string("plus_right(x, minus_right(y, x)) vs y ") + xt::type_name<T>(), right.err);
    xt::record_measured(std::string("plus_left(x, minus_left(y, x)) vs y ") + xt::type_name<T>(), left.err);
    EXPECT_LE(right.err, 3) << right.where;  // measured 2.5 (right) and 2.48 (left) eps over 40 seeds
    EXPECT_LE(left.err, 3) << left.where;
}

TYPED_TEST(So3, PlusAndMinusDefaultToTheRightForms) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(115);
    xt::worst_case right, left;
    for (int i = 0; i < 200; ++i) {
        const xform::quat<T> x = random_rotation<T>(r), y = random_rotation<T>(r);
        const xform::vec3<T> tau = random_tangent<T>(r, 0, 3);
        EXPECT_TRUE(same_arithmetic(so3::plus(x, tau), so3::plus_right(x, tau)));
        EXPECT_TRUE(same_arithmetic(so3::minus(y, x), so3::minus_right(y, x)));
        // the right form is x exp(tau), the left exp(tau) x, against the exact products
        const lquat xl = xt::to_ld(x), e = xt::exp_lquat(xt::to_ld(tau));
        auto where = [&] { return xt::str(x, tau); };
        right.add(xt::quat_distance_up_to_sign(xt::normalize(xl * e), so3::plus_right(x, tau)) / xt::eps<T>(), where);
        left.add(xt::quat_distance_up_to_sign(xt::normalize(e * xl), so3::plus_left(x, tau)) / xt::eps<T>(), where);
    }
    xt::record_measured(std::string("plus_right vs x exp(tau) ") + xt::type_name<T>(), right.err);
    xt::record_measured(std::string("plus_left vs exp(tau) x ") + xt::type_name<T>(), left.err);
    EXPECT_LE(right.err, 2) << right.where;  // measured 1.6 eps (either form) over 40 seeds
    EXPECT_LE(left.err, 2) << left.where;
    // and they differ: 1 about x then 1 about y is not 1 about y then 1 about x
    const xform::quat<T> x = so3::exp(xform::vec3<T>(1, 0, 0));
    const xform::vec3<T> tau(0, 1, 0);
    EXPECT_GT(xt::quat_distance_up_to_sign(xt::to_ld(so3::plus_left(x, tau)), so3::plus_right(x, tau)), 0.1L);
}

TYPED_TEST(So3, MinusTakesTheShortestPathWhateverTheSigns) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(116);
    xt::worst_case w;
    for (int i = 0; i < 300; ++i) {
        const xform::quat<T> x = random_rotation<T>(r);
        // y = x exp(tau) with |tau| up to 2 pi: beyond pi the shortest path is the other way round
        const xform::vec3<T> tau = random_tangent<T>(r, 0, kTwoPi - 1e-2L);
        xform::quat<T> y = so3::plus_right(x, tau);
        if (xform::dot(x, y) > T(0)) y = -y;  // the quaternions have a negative dot
        const xform::vec3<T> d = so3::minus_right(y, x);
        EXPECT_TRUE(in_pi_ball(d)) << x << y;
        EXPECT_TRUE(bitwise_equal(d, so3::minus_right(-y, x))) << x << y;  // the sign of y does not matter
        EXPECT_TRUE(bitwise_equal(so3::minus_left(y, x), so3::minus_left(-y, x))) << x << y;
        // the pi-ball equivalent of tau (through the exact long double rotations of x and y)
        const lvec3 ref = xt::log_ld(xt::conj(xt::to_ld(x)) * xt::to_ld(y));
        w.add(xt::max_abs_diff(ref, d) / xt::eps<T>(), [&] { return xt::str(x, y); });
        // which, for |tau| < pi, is tau itself, and beyond pi points the other way
        const lvec3 t = xt::to_ld(tau);
        if (xt::length(t) > kPi + 1e-3L && xt::length(t) < kTwoPi - 1e-3L) { EXPECT_LT(xt::dot(t, xt::to_ld(d)), 0) << tau << d; }
    }
    xt::record_measured(std::string("minus_right vs log_ld(x* y) ") + xt::type_name<T>(), w.err);
    EXPECT_LE(w.err, 4.5) << w.where;  // measured 3.98 eps over 40 seeds
}

TYPED_TEST(So3, PlusRenormalizesSoLongChainsStayUnit) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(117);
    xform::quat<T> renormalized = random_rotation<T>(r), raw = renormalized;
    ld worst = 0, drift = 0;
    for (int i = 0; i < 100000; ++i) {
        const xform::vec3<T> tau = random_tangent<T>(r, 0, 0.1L);
        renormalized = so3::plus_right(renormalized, tau);
        raw = raw * so3::exp(tau);
        worst = std::fmax(worst, xt::unit_norm_error(renormalized));
        drift = std::fmax(drift, xt::unit_norm_error(raw));
    }
    xt::record_measured(std::string("|1 - |q|| after 1e5 plus_right ") + xt::type_name<T>(), worst / xt::eps<T>());
    xt::record_measured(std::string("|1 - |q|| after 1e5 unnormalized products ") + xt::type_name<T>(), drift / xt::eps<T>());
    XT_EXPECT_EPS(T, worst, 1.75);  // measured 1.48 eps over 40 seeds
    // at least 46 eps over 40 seeds (up to 247): well beyond what renormalizing allows
    EXPECT_GT(drift / xt::eps<T>(), 16) << "the unnormalized chain drifts";
}

TYPED_TEST(So3, LeftPlusIsRightPlusOfTheTangentInTheLocalFrame) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(118);
    xt::worst_case w;
    for (int i = 0; i < 300; ++i) {
        const xform::quat<T> x = random_rotation<T>(r);
        const xform::vec3<T> tau = random_tangent<T>(r, 0, kPi);
        // exp(tau) x == x exp(R^T tau), R = Ad_x
        const xform::vec3<T> local = xform::transpose(so3::adjoint(x)) * tau;
        w.add(xt::quat_distance_up_to_sign(xt::to_ld(so3::plus_left(x, tau)), so3::plus_right(x, local)) / xt::eps<T>(),
              [&] { return xt::str(x, tau); });
        // and minus_left is the adjoint of minus_right: log(y x^-1) = R log(x^-1 y)
        const xform::quat<T> y = random_rotation<T>(r);
        const xform::vec3<T> rotated = so3::adjoint(x) * so3::minus_right(y, x);
        const lvec3 ref = xt::log_ld(xt::to_ld(y) * xt::conj(xt::to_ld(x)));
        if (xt::length(ref) < kPi - 1e-3L)  // at pi the two logs may pick opposite signs
            w.add(xt::max_abs_diff(ref, rotated) / xt::eps<T>() / 2, [&] { return xt::str(x, y); });
    }
    xt::record_measured(std::string("plus_left vs plus_right(R^T tau) ") + xt::type_name<T>(), w.err);
    EXPECT_LE(w.err, 4) << w.where;  // measured 3.47 eps over 40 seeds
}

TYPED_TEST(So3, BetweenIsTheRelativeRotation) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(119);
    xt::worst_case w;
    for (int i = 0; i < 300; ++i) {
        const xform::quat<T> a = random_rotation<T>(r), b = random_rotation<T>(r);
        const xform::quat<T> d = so3::between(a, b);
        EXPECT_TRUE(same_arithmetic(d, xform::conjugate(a) * b));
        EXPECT_TRUE(same_arithmetic(so3::log(d), so3::minus_right(b, a)));
        w.add(xt::quat_distance_up_to_sign(xt::to_ld(b), a * d) / xt::eps<T>(), [&] { return xt::str(a, b); });
    }
    xt::record_measured(std::string("a * between(a, b) vs b ") + xt::type_name<T>(), w.err);
    EXPECT_LE(w.err, 2) << w.where;  // measured 1.5 eps over 40 seeds
    EXPECT_EQ(so3::between(xform::quat<T>(), xform::quat<T>()), xform::quat<T>());
}

TYPED_TEST(So3, AdjointMovesATangentAcrossTheGroupElement) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(120);
    xt::worst_case w, wr;
    for (int i = 0; i < 300; ++i) {
        const xform::quat<T> x = random_rotation<T>(r);
        const xform::vec3<T> tau = random_tangent<T>(r, 0, kPi);
        EXPECT_TRUE(same_arithmetic(so3::adjoint(x), xform::to_mat3(x)));
        // x exp(tau) x^-1 == exp(Ad_x tau)
        const xform::quat<T> lhs = x * so3::exp(tau) * xform::conjugate(x);
        const xform::quat<T> rhs = so3::exp(so3::adjoint(x) * tau);
        w.add(xt::quat_distance_up_to_sign(xt::to_ld(lhs), rhs) / xt::eps<T>(), [&] { return xt::str(x, tau); });
        // against the exact conjugation of the same rounded x and tau
        const lquat xl = xt::to_ld(x);
        wr.add(xt::quat_distance_up_to_sign(xl * xt::exp_lquat(xt::to_ld(tau)) * xt::conj(xl), rhs) / xt::eps<T>(), [&] { return xt::str(x, tau); });
    }
    xt::record_measured(std::string("x exp(tau) x^-1 vs exp(Ad tau) ") + xt::type_name<T>(), w.err);
    xt::record_measured(std::string("exp(Ad tau) vs reference ") + xt::type_name<T>(), wr.err);
    EXPECT_LE(w.err, 4.5) << w.where;  // measured 4.0 eps over 40 seeds
    EXPECT_LE(wr.err, 4) << wr.where;  // measured 3.49 eps
}

TYPED_TEST(So3, PlusMinusAndBetweenOfNanAreNan) {
    using T = TypeParam;
    const T n = xt::nan_v<T>();
    const xform::quat<T> x = xform::normalize(xform::quat<T>::from_xyzw(1, 2, 3, 4));
    const xform::quat<T> qn = xform::quat<T>::from_xyzw(0, n, 0, 1);
    const xform::vec3<T> tau(T(0.1), T(-0.2), T(0.3)), vn(0, 0, n);
    EXPECT_TRUE(all_nan(so3::plus_right(x, vn)));
    EXPECT_TRUE(all_nan(so3::plus_left(x, vn)));
    EXPECT_TRUE(all_nan(so3::plus(qn, tau)));
    EXPECT_TRUE(all_nan(so3::plus_left(qn, tau)));
    EXPECT_TRUE(all_nan(so3::minus_right(qn, x)));
    EXPECT_TRUE(all_nan(so3::minus_right(x, qn)));
    EXPECT_TRUE(all_nan(so3::minus_left(qn, x)));
    EXPECT_TRUE(all_nan(so3::minus(x, qn)));
    EXPECT_TRUE(xt::any_nan(so3::between(qn, x)));
    EXPECT_TRUE(all_nan(so3::exp(vn)));
    EXPECT_TRUE(all_nan(so3::log(qn)));
    EXPECT_TRUE(all_nan(so3::log_with_jacobian(qn).tangent));
    EXPECT_TRUE(all_nan(so3::log_with_jacobian(qn).right_jacobian_inverse));
    EXPECT_TRUE(all_nan(so3::exp_with_jacobian(vn).rotation));
}

// ---- continuity: canonical, reparameterize, nearest, unwrap ------------------------------------

TYPED_TEST(So3, CanonicalIsTheSameRotationInThePiBall) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(121);
    xt::worst_case w;
    for (int i = 0; i < 500; ++i) {
        const xform::vec3<T> v = random_tangent<T>(r, 0, 100);
        const xform::vec3<T> c = so3::canonical(v);
        const lvec3 vl = xt::to_ld(v);
        EXPECT_TRUE(in_pi_ball(c)) << v << " -> " << c;
        // the rotation of the rounded input: |v| itself rounds by ~eps |v| (one rounding of the length)
        w.add(xt::quat_rotation_distance(xt::exp_lquat(vl), so3::exp(c)) / xt::eps<T>() / std::fmax(1.0L, xt::length(vl)),
              [&] { return xt::str(v); });
    }
    xt::record_measured(std::string("canonical rotation error / max(1, |v|) ") + xt::type_name<T>(), w.err);
    EXPECT_LE(w.err, 2) << w.where;  // measured 1.77 eps over 40 seeds
}

TYPED_TEST(So3, CanonicalReducesModuloTwoPiWithTheExactPi) {
    using T = TypeParam;
    // 20 pi + 1e-9 (and others near a multiple of 2 pi) about a coordinate axis: the angle of the
    // rounded input modulo the real 2 pi, to full relative accuracy
    for (const ld a : {20 * kPi + 1e-9L, 20 * kPi - 1e-9L, 2 * kPi + 1e-5L, 200 * kPi + 1e-3L, 1e4L}) {
        for (const lvec3 axis : {lvec3{1, 0, 0}, lvec3{0, -1, 0}}) {
            const xform::vec3<T> v = xt::from_ld<T>(axis * a);
            const lvec3 ref = canonical_ld(xt::to_ld(v));
            const xform::vec3<T> c = so3::canonical(v);
            XT_EXPECT_EPS(T, xt::max_abs_diff(ref, c) / xt::length(ref), 1) << v << " -> " << c << " vs " << ref;  // measured 0.71
        }
    }
    if (std::is_same<T, double>::value) {  // 20 pi + 1e-9 is representable in double to 7e-15
        const xform::vec3<T> c = so3::canonical(xform::vec3<T>(static_cast<T>(20 * kPi + 1e-9L), 0, 0));
        EXPECT_NEAR(static_cast<double>(c.x), 1e-9, 1e-14);
    }
}

TYPED_TEST(So3, CanonicalAtPiAndTwoPi) {
    using T = TypeParam;
    const T pi = xform::pi_v<T>, tp = xform::two_pi_v<T>;
    // the rounded pi: in double it is just below pi (kept), in float just above (the equivalent
    // 2 pi - pi_f about the other direction); either way |result| <= pi and the same rotation
    for (const lvec3 axis : {lvec3{1, 0, 0}, lvec3{0, 0, -1}, xt::normalize(lvec3{1, 2, 3})}) {
        const xform::vec3<T> v = xt::from_ld<T>(axis * static_cast<ld>(pi));
        const xform::vec3<T> c = so3::canonical(v);
        EXPECT_TRUE(in_pi_ball(c)) << v << " -> " << c;
        XT_EXPECT_EPS(T, xt::quat_rotation_distance(xt::exp_lquat(xt::to_ld(v)), so3::exp(c)), 2.5) << v;  // measured 1.9
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(xform::length(c)) - kPi), 2) << v;                        // measured 1.45
    }
    const xform::vec3<T> px(pi, 0, 0), c = so3::canonical(px);
    if (static_cast<ld>(pi) < kPi) {
        EXPECT_GT(c.x, T(0));
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(c.x) - static_cast<ld>(pi)), 1);
    } else {
        EXPECT_LT(c.x, T(0));
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(c.x) + (kTwoPi - static_cast<ld>(pi))), 1);
    }
    // exactly pi as a quaternion (w == 0): the log's canonical sign, and a vector of length pi
    const xform::vec3<T> u = xform::normalize(xform::vec3<T>(-1, 2, 3));
    const xform::vec3<T> lp = so3::log(xform::quat<T>(u, T(0))), lm = so3::log(xform::quat<T>(-u, T(0)));
    EXPECT_EQ(lp, lm);
    EXPECT_GT(lp.x, T(0));  // the first non-zero component positive
    // 2 pi -> (nearly) 0: the rounded 2 pi's distance from the real one, exactly
    for (const xform::vec3<T> v : {xform::vec3<T>(tp, 0, 0), xform::vec3<T>(0, -tp, 0), xform::vec3<T>(0, 0, 2 * tp)}) {
        const xform::vec3<T> z = so3::canonical(v);
        const lvec3 ref = canonical_ld(xt::to_ld(v));
        XT_EXPECT_EPS(T, xform::length(z), 4) << v;  // the rounding of 2 pi and 4 pi: measured 2.9
        EXPECT_LE(xt::max_abs_diff(ref, z), 2 * xt::eps<T>() * xt::length(ref)) << v << " -> " << z << " vs " << ref;
    }
    EXPECT_EQ(so3::canonical(xform::vec3<T>()), xform::vec3<T>());
}

TYPED_TEST(So3, CanonicalOfNanOrInfinityIsNan) {
    using T = TypeParam;
    const T n = xt::nan_v<T>(), inf = xt::inf_v<T>();
    EXPECT_TRUE(all_nan(so3::canonical(xform::vec3<T>(n, 0, 0))));
    EXPECT_TRUE(all_nan(so3::canonical(xform::vec3<T>(1, 2, n))));
    EXPECT_TRUE(all_nan(so3::canonical(xform::vec3<T>(inf, 0, 0))));
    EXPECT_TRUE(all_nan(so3::canonical(xform::vec3<T>(0, -inf, 1))));
}

TYPED_TEST(So3, ReparameterizeLeavesThePiBallAloneAndFoldsTheNextShell) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(122);
    xt::worst_case vec_err, rot_err;
    for (int i = 0; i < 500; ++i) {
        // inside the pi-ball: unchanged, bit for bit
        const xform::vec3<T> in = random_tangent<T>(r, 0, kPi);
        if (xform::length(in) <= xform::pi_v<T>) { EXPECT_TRUE(bitwise_equal(so3::reparameterize(in), in)) << in; }
        // pi < |r| < 3 pi: length | |r| - 2 pi |, reversed for |r| < 2 pi, the same rotation
        const xform::vec3<T> v = random_tangent<T>(r, kPi + 1e-3L, 3 * kPi - 1e-3L);
        const lvec3 vl = xt::to_ld(v);
        const ld len = xt::length(vl);
        const xform::vec3<T> p = so3::reparameterize(v);
        const lvec3 ref = vl * (1 - kTwoPi / len);
        auto where = [&] { return xt::str(v); };
        vec_err.add(xt::max_abs_diff(ref, p) / xt::eps<T>() / len, where);
        rot_err.add(xt::quat_rotation_distance(xt::exp_lquat(vl), so3::exp(p)) / xt::eps<T>() / len, where);
        EXPECT_LE(xform::length(p), xform::pi_v<T>) << v;
        if (len < kTwoPi) { EXPECT_LT(xt::dot(vl, xt::to_ld(p)), 0) << v; }
        if (len > kTwoPi) { EXPECT_GT(xt::dot(vl, xt::to_ld(p)), 0) << v; }
    }
    xt::record_measured(std::string("reparameterize vector error / |r| ") + xt::type_name<T>(), vec_err.err);
    xt::record_measured(std::string("reparameterize rotation error / |r| ") + xt::type_name<T>(), rot_err.err);
    EXPECT_LE(vec_err.err, 2.25) << vec_err.where;  // measured 1.9 eps over 40 seeds
    EXPECT_LE(rot_err.err, 2.75) << rot_err.where;  // measured 2.33 eps
    // the boundary: exactly pi_v stays, and just beyond it folds to just below pi the other way
    const xform::vec3<T> at_pi(xform::pi_v<T>, 0, 0);
    EXPECT_TRUE(bitwise_equal(so3::reparameterize(at_pi), at_pi));
    const xform::vec3<T> beyond(std::nextafter(xform::pi_v<T>, T(4)), 0, 0);
    EXPECT_LT(so3::reparameterize(beyond).x, T(0));
    EXPECT_EQ(so3::reparameterize(xform::vec3<T>()), xform::vec3<T>());
}

TYPED_TEST(So3, ReparameterizeIsOneStepOnlyBeyondThreePi) {
    using T = TypeParam;
    // as documented: |r| >= 3 pi does not reach the pi-ball (|r| - 2 pi > pi), but is the same rotation
    for (const ld a : {3 * kPi + 0.1L, 3.5L * kPi, 10 * kPi + 1}) {
        const lvec3 u = xt::normalize(lvec3{1, -2, 2});
        const xform::vec3<T> v = xt::from_ld<T>(u * a);
        const xform::vec3<T> p = so3::reparameterize(v);
        const ld len = xt::length(xt::to_ld(v));
        EXPECT_GT(xform::length(p), xform::pi_v<T>) << v;
        // relative to |r|: measured 0.83 and 0.82 eps
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(xform::length(p)) - (len - kTwoPi)) / len, 1) << v;
        XT_EXPECT_EPS(T, xt::quat_rotation_distance(xt::exp_lquat(xt::to_ld(v)), so3::exp(p)) / len, 1) << v;
        // canonical does reach it
        EXPECT_TRUE(in_pi_ball(so3::canonical(v))) << v;
    }
}

TYPED_TEST(So3, ReparameterizeOfNanIsNan) {
    using T = TypeParam;
    const T n = xt::nan_v<T>();
    EXPECT_TRUE(xt::any_nan(so3::reparameterize(xform::vec3<T>(n, 0, 0))));
    EXPECT_TRUE(xt::any_nan(so3::reparameterize(xform::vec3<T>(1, n, 1))));
    EXPECT_TRUE(all_nan(so3::reparameterize(xform::vec3<T>(n, n, n))));
}

TYPED_TEST(So3, NearestIsTheClosestEquivalentOfTheSameRotation) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(123);
    xt::worst_case vec_err, rot_err;
    for (int i = 0; i < 1000; ++i) {
        const xform::vec3<T> v = random_tangent<T>(r, 1e-3L, 4 * kPi);
        const xform::vec3<T> ref = random_tangent<T>(r, 0, 15);
        const lvec3 vl = xt::to_ld(v), refl = xt::to_ld(ref);
        const xform::vec3<T> c = so3::nearest(v, ref);
        const lvec3 best = nearest_ld(vl, refl);
        // n (|r| + 2 pi k): the terms are as large as |r| and |r'|, whatever the result's size
        const ld scale = std::fmax(1.0L, xt::length(vl) + xt::length(best));
        auto where = [&] { return xt::str(v, ref); };
        vec_err.add(xt::max_abs_diff(best, c) / xt::eps<T>() / scale, where);
        rot_err.add(xt::quat_rotation_distance(xt::exp_lquat(vl), so3::exp(c)) / xt::eps<T>() / scale, where);
    }
    xt::record_measured(std::string("nearest vs brute force / max(1, |r| + |r'|) ") + xt::type_name<T>(), vec_err.err);
    xt::record_measured(std::string("nearest rotation error / max(1, |r| + |r'|) ") + xt::type_name<T>(), rot_err.err);
    EXPECT_LE(vec_err.err, 1.75) << vec_err.where;  // measured 1.45 eps over 40 seeds
    EXPECT_LE(rot_err.err, 2.25) << rot_err.where;   // measured 1.85 eps
    // negative k point the other way: (1, 0, 0) near (-5, 0, 0) is (1 - 2 pi, 0, 0)
    const xform::vec3<T> c = so3::nearest(xform::vec3<T>(1, 0, 0), xform::vec3<T>(-5, 0, 0));
    XT_EXPECT_EPS(T, xt::max_abs_diff(lvec3{1 - kTwoPi, 0, 0}, c), 2);  // measured 1.47
    // and a reference in the pi-ball leaves a pi-ball vector alone
    EXPECT_EQ(so3::nearest(xform::vec3<T>(1, 2, 0), xform::vec3<T>(0, 1, 0)), xform::vec3<T>(1, 2, 0));
}

TYPED_TEST(So3, NearestOfZeroTakesTheReferencesDirection) {
    using T = TypeParam;
    const T tp = xform::two_pi_v<T>;
    const xform::vec3<T> z;
    EXPECT_EQ(so3::nearest(z, xform::vec3<T>(7, 0, 0)), xform::vec3<T>(tp, 0, 0));
    EXPECT_EQ(so3::nearest(z, xform::vec3<T>(0, 0, -13)), xform::vec3<T>(0, 0, -2 * tp));
    EXPECT_EQ(so3::nearest(z, xform::vec3<T>(1, 2, 2)), z);  // |ref| = 3 < pi: k = 0
    EXPECT_EQ(so3::nearest(z, z), z);
    const xform::vec3<T> d = so3::nearest(z, xform::vec3<T>(3, 4, 0) * T(2));  // |ref| = 10: k = 2, along (0.6, 0.8, 0)
    XT_EXPECT_EPS(T, xt::max_abs_diff(lvec3{0.6L * 2 * kTwoPi, 0.8L * 2 * kTwoPi, 0}, d), 8);  // measured 5.8 (|d| = 12.6)
}

TYPED_TEST(So3, NearestOfNanIsNan) {
    using T = TypeParam;
    const T n = xt::nan_v<T>();
    const xform::vec3<T> v(1, 2, 3), z, vn(n, 0, 0);
    EXPECT_TRUE(all_nan(so3::nearest(vn, v)));
    EXPECT_TRUE(all_nan(so3::nearest(v, vn)));
    EXPECT_TRUE(xt::any_nan(so3::nearest(z, vn)));
    EXPECT_TRUE(xt::any_nan(so3::nearest(vn, z)));
}

// A rotation about a fixed axis turning through 6 pi in 1000 steps, seen through log (angles in
// [0, pi], flipping at every odd multiple of pi): unwrap recovers the turning vector.
TYPED_TEST(So3, UnwrapMakesTheLogsOfAFixedAxisTurnContinuous) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(124);
    const lvec3 axis = xt::normalize(r.unit_vector());
    constexpr int steps = 1000;
    const ld total = 6 * kPi;
    std::vector<xform::vec3<T>> path, seq;
    for (int i = 0; i <= steps; ++i) {
        path.push_back(xt::from_ld<T>(axis * (total * i / steps)));
        seq.push_back(so3::log(so3::exp(path.back())));
    }
    // the logs jump: by about 2 pi at every odd multiple of pi
    ld max_jump = 0;
    for (std::size_t i = 1; i < seq.size(); ++i) max_jump = std::fmax(max_jump, xt::length(xt::to_ld(seq[i]) - xt::to_ld(seq[i - 1])));
    EXPECT_GT(max_jump, 6);
    so3::unwrap(seq.data(), seq.size());
    xt::worst_case w, step;
    for (std::size_t i = 0; i < seq.size(); ++i) {
        const lvec3 p = xt::to_ld(path[i]);
        w.add(xt::max_abs_diff(p, seq[i]) / xt::eps<T>() / std::fmax(1.0L, xt::length(p)), [&] { return xt::str(path[i]); });
        if (i > 0) step.add(std::fabs(xt::length(xt::to_ld(seq[i]) - xt::to_ld(seq[i - 1])) - total / steps) / xt::eps<T>(), [&] { return xt::str(path[i]); });
    }
    xt::record_measured(std::string("unwrap fixed axis vs the turning vector / max(1, |r|) ") + xt::type_name<T>(), w.err);
    EXPECT_LE(w.err, 3) << w.where;  // measured 2.53 eps over 40 seeds
    // each step is 6 pi / 1000, to the rounding of two vectors of up to 6 pi, each within 2.5 eps
    // relative (at most 5 x 6 pi = 94 eps): measured 54
    EXPECT_LE(step.err, 62) << step.where;
    // the integrated angle, relative (measured 1.24 eps)
    XT_EXPECT_EPS(T, std::fabs(xt::dot(xt::to_ld(seq.back()), axis) - total) / total, 1.5);
}

// The same with an axis that wobbles while the angle grows from 0.2 to 0.2 + 6 pi.
TYPED_TEST(So3, UnwrapMakesTheLogsOfAWobblingRotationContinuous) {
    using T = TypeParam;
    constexpr int steps = 1000;
    std::vector<xform::vec3<T>> path, seq;
    for (int i = 0; i <= steps; ++i) {
        const ld s = static_cast<ld>(i) / steps;
        const lvec3 axis = xt::normalize(lvec3{1, 0.4L * std::sin(7 * s), 0.3L * std::cos(5 * s)});
        path.push_back(xt::from_ld<T>(axis * (0.2L + 6 * kPi * s)));
        seq.push_back(so3::log(so3::exp(path.back())));
    }
    so3::unwrap(seq.data(), seq.size());
    xt::worst_case w;
    ld max_step = 0, max_ref_step = 0;
    for (std::size_t i = 0; i < seq.size(); ++i) {
        const lvec3 p = xt::to_ld(path[i]);
        w.add(xt::max_abs_diff(p, seq[i]) / xt::eps<T>() / std::fmax(1.0L, xt::length(p)), [&] { return xt::str(path[i]); });
        if (i > 0) {
            max_step = std::fmax(max_step, xt::length(xt::to_ld(seq[i]) - xt::to_ld(seq[i - 1])));
            max_ref_step = std::fmax(max_ref_step, xt::length(p - xt::to_ld(path[i - 1])));
        }
    }
    xt::record_measured(std::string("unwrap wobbling axis vs the path / max(1, |r|) ") + xt::type_name<T>(), w.err);
    EXPECT_LE(w.err, 2.5) << w.where;  // measured 1.95 eps over 40 seeds
    EXPECT_LE(max_step, max_ref_step * (1 + 1e-3L));
    XT_EXPECT_EPS(T, std::fabs(xt::length(xt::to_ld(seq.back())) - (0.2L + 6 * kPi)) / (0.2L + 6 * kPi), 0.5);  // measured 0.18
}

TYPED_TEST(So3, UnwrapOfNoneOrOneVectorDoesNothing) {
    using T = TypeParam;
    so3::unwrap(static_cast<xform::vec3<T>*>(nullptr), 0);
    xform::vec3<T> one(4, 0, 0);
    so3::unwrap(&one, 1);
    EXPECT_EQ(one, xform::vec3<T>(4, 0, 0));
    xform::vec3<T> two[2] = {xform::vec3<T>(3, 0, 0), xform::vec3<T>(-3, 0, 0)};
    so3::unwrap(two, 2);
    EXPECT_EQ(two[0], xform::vec3<T>(3, 0, 0));  // the first is kept
    XT_EXPECT_EPS(T, xt::max_abs_diff(lvec3{kTwoPi - 3, 0, 0}, two[1]), 2);  // measured 1.47
}

// ---- exp_lerp --------------------------------------------------------------------------------------

TYPED_TEST(So3, ExpLerpIsSlerpForACommonAxis) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(125);
    xt::worst_case vs_slerp, vs_ref;
    for (int i = 0; i < 300; ++i) {
        const lvec3 axis = xt::normalize(xt::rounded<T>(r.unit_vector()));
        const xform::vec3<T> r0 = xt::from_ld<T>(axis * r.uniform(-kPi, kPi)), r1 = xt::from_ld<T>(axis * r.uniform(-kPi, kPi));
        const lvec3 r1n = nearest_ld(xt::to_ld(r1), xt::to_ld(r0));
        for (const T t : {T(0.1), T(0.25), T(0.5), T(0.9)}) {
            const xform::quat<T> e = so3::exp_lerp(r0, r1, t);
            const xform::quat<T> s = xform::slerp(so3::exp(r0), so3::exp(r1), t);
            auto where = [&] { return xt::str(r0, r1) + " t " + xt::str(t); };
            vs_slerp.add(xt::quat_distance_up_to_sign(xt::to_ld(s), e) / xt::eps<T>(), where);
            const ld tl = static_cast<ld>(t);
            vs_ref.add(xt::quat_distance_up_to_sign(xt::exp_lquat(xt::to_ld(r0) * (1 - tl) + r1n * tl), e) / xt::eps<T>(), where);
        }
    }
    xt::record_measured(std::string("exp_lerp vs slerp, common axis ") + xt::type_name<T>(), vs_slerp.err);
    xt::record_measured(std::string("exp_lerp vs reference ") + xt::type_name<T>(), vs_ref.err);
    EXPECT_LE(vs_slerp.err, 5.5) << vs_slerp.where;  // measured 4.5 eps over 40 seeds
    EXPECT_LE(vs_ref.err, 5) << vs_ref.where;        // measured 4.3 eps
}

TYPED_TEST(So3, ExpLerpEndsExactlyAtExpOfR0AndOfTheNearestR1) {
    using T = TypeParam;
    xt::rng r(126);
    for (int i = 0; i < 200; ++i) {
        const xform::vec3<T> r0 = random_tangent<T>(r, 0, kPi), r1 = random_tangent<T>(r, 0, kPi);
        EXPECT_EQ(so3::exp_lerp(r0, r1, T(0)), so3::exp(r0)) << r0 << r1;
        EXPECT_EQ(so3::exp_lerp(r0, r1, T(1)), so3::exp(so3::nearest(r1, r0))) << r0 << r1;
        // which is r1's rotation
        // (nearest adds 2 pi k: the rounding of a value up to 2 pi, measured 9.5 eps over 40 seeds)
        XT_EXPECT_EPS(T, xt::quat_rotation_distance(xt::exp_lquat(xt::to_ld(r1)), so3::exp_lerp(r0, r1, T(1))), 11) << r0 << r1;
        // for pi-ball inputs the nearest r1 stays inside the 2 pi shell, so the blend never crosses it
        EXPECT_LT(xform::length(so3::nearest(r1, r0)), xform::two_pi_v<T>) << r0 << r1;
    }
    // (the header's "never crosses a 2 pi shell" needs r0 in the pi-ball: from r0 = 6 x, the
    // nearest equivalent of 0.5 x is (0.5 + 2 pi) x, and the blend from 6 to 6.78 crosses 2 pi)
    EXPECT_GT(xform::length(so3::nearest(xform::vec3<T>(T(0.5), 0, 0), xform::vec3<T>(6, 0, 0))), xform::two_pi_v<T>);
    // the short way round: 3 about x to 3 about -x (2 pi - 3 about x) turns through 2 pi - 6, not 6
    const xform::vec3<T> a(3, 0, 0), b(-3, 0, 0);
    const xform::quat<T> mid = so3::exp_lerp(a, b, T(0.5));
    XT_EXPECT_EPS(T, xt::quat_distance_up_to_sign(xt::exp_lquat(lvec3{kPi, 0, 0}), mid), 1);  // measured 0.37
}

TYPED_TEST(So3, ExpLerpIsNotAGeodesicForDifferentAxes) {
    using T = TypeParam;
    // documented: for different axes it differs from slerp between the (exact) endpoints
    const xform::vec3<T> r0(T(1.5), 0, 0), r1(0, T(1.5), 0);
    const xform::quat<T> e = so3::exp_lerp(r0, r1, T(0.5)), s = xform::slerp(so3::exp(r0), so3::exp(r1), T(0.5));
    EXPECT_GT(xt::quat_rotation_distance(xt::to_ld(s), e), 1e-2L);
}

TYPED_TEST(So3, ExpLerpOfNanIsNan) {
    using T = TypeParam;
    const T n = xt::nan_v<T>();
    const xform::vec3<T> v(1, 0, 0), vn(0, n, 0);
    EXPECT_TRUE(all_nan(so3::exp_lerp(vn, v, T(0.5))));
    EXPECT_TRUE(all_nan(so3::exp_lerp(v, vn, T(0.5))));
    EXPECT_TRUE(all_nan(so3::exp_lerp(v, v, n)));
}

// ---- float Jacobians for |phi| <= 6.32: one rounding from double -------------------------------

TEST(So3JacobianFloat, EachEntryIsTheExactJacobianRoundedOnceUpToTwoPi) {
    // For float phi with |phi|^2 <= 40 the Jacobians are I + s A hat(phi) + B hat(phi)^2 in double
    // (so3.hpp: A = 2 k^2 from detail::half_angle_of_square, B = (t - sin t)/t^3 by its own
    // polynomial, within 5.7e-16), each entry rounded once. The claim: within half an ulp of the
    // long double Jacobian of the float phi, beyond a slack of 5e-15 times the magnitudes of the
    // entry's terms (|phi_i phi_j| + |phi_k| off the diagonal, phi_j^2 + phi_k^2 on it: A is within
    // 2.4e-15, B within 1e-15, the products round at 1.1e-16) plus 2e-16. B off by 1e-12 fails.
    SCOPED_TRACE(xt::seed_trace());
    xt::rng rng(43);
    const std::vector<xform::vec3f> inputs = xt::small_rotation_vectors(rng);
    ASSERT_GT(inputs.size(), 120000u);
    xt::worst_case wl, wr;
    for (const xform::vec3f& phi : inputs) {
        const lvec3 p = xt::to_ld(phi);
        const ld pc[3] = {p.x, p.y, p.z};
        const lmat3 refl = xt::so3_left_jacobian_ld(p), refr = xt::so3_right_jacobian_ld(p);
        const xform::mat3<float> jl = so3::left_jacobian(phi), jr = so3::right_jacobian(phi);
        for (int c = 0; c < 3; ++c)
            for (int w = 0; w < 3; ++w) {
                const int k = 3 - c - w;  // the third index, for an off-diagonal entry
                const ld terms = c == w ? pc[(c + 1) % 3] * pc[(c + 1) % 3] + pc[(c + 2) % 3] * pc[(c + 2) % 3]
                                        : std::fabs(pc[c] * pc[w]) + std::fabs(pc[k]);
                const ld slack = 5e-15L * terms + 2e-16L;
                wl.add(xt::rounded_once_error(jl[c][w], refl.c[c][w], slack), [&] { return xt::str(phi); });
                wr.add(xt::rounded_once_error(jr[c][w], refr.c[c][w], slack), [&] { return xt::str(phi); });
            }
    }
    xt::record_measured("so3::left_jacobian<float>, |phi|^2 <= 40: ulps beyond the polynomial slack (" + wl.where + ")", wl.err);
    xt::record_measured("so3::right_jacobian<float>, |phi|^2 <= 40: ulps beyond the polynomial slack (" + wr.where + ")", wr.err);
    EXPECT_LE(wl.err, 0.5L) << wl.where;
    EXPECT_LE(wr.err, 0.5L) << wr.where;
}

TEST(So3JacobianFloat, ExpWithJacobianIsExpAndTheRightJacobianOnBothSidesOfTheDomain) {
    // Inside |phi|^2 <= 40 (the polynomial path) and beyond it (the axis-angle path), NaN included:
    // the rotation bitwise so3::exp, the matrix right_jacobian's within 2 eps (contraction may
    // differ between the two call sites; 0 differ where it does not).
    xt::rng rng(44);
    std::vector<xform::vec3f> inputs;
    for (int i = 0; i < 20000; ++i)
        inputs.push_back(xt::from_ld<float>(rng.unit_vector() * rng.uniform(0, i % 2 == 0 ? 6.3L : 30.0L)));
    inputs.push_back(xform::vec3f(std::sqrt(40.0f), 0.0f, 0.0f));
    inputs.push_back(xform::vec3f(std::nextafter(std::sqrt(40.0f), 10.0f), 0.0f, 0.0f));
    std::size_t beyond = 0;
    for (const xform::vec3f& phi : inputs) {
        beyond += xt::square_in_double(phi) > 40.0;
        const so3::exp_and_jacobian<float> ej = so3::exp_with_jacobian(phi);
        const xform::quat<float> q = so3::exp(phi);
        EXPECT_EQ(std::memcmp(&ej.rotation, &q, sizeof q), 0) << xt::str(phi);
        const xform::mat3<float> jr = so3::right_jacobian(phi);
        const float tol = 2 * std::numeric_limits<float>::epsilon();  // 2 eps: the entries are at most 1 (|J|_2 <= 1)
        for (int c = 0; c < 3; ++c)
            for (int w = 0; w < 3; ++w) EXPECT_NEAR(ej.right_jacobian[c][w], jr[c][w], tol) << xt::str(phi);
    }
    EXPECT_GT(beyond, 5000u);
    const so3::exp_and_jacobian<float> nan = so3::exp_with_jacobian(xform::vec3f(std::nanf(""), 0.0f, 0.0f));
    EXPECT_TRUE(all_nan(nan.rotation));
}

} // namespace
