// SE(3) as a Lie group (include/xform/se3.hpp): the tangent layout (linear first, then angular),
// exp and log and their round trips, the Jacobians of the exponential map against finite
// differences of the long double exp and log, the adjoint and the Lie bracket, plus / minus /
// between, the 6x6 and twist arithmetic, and the NaN, zero and identity edges. Every value is
// checked against the long double reference of tests/support/lie_reference.hpp (from the
// rounded inputs), with tolerances in units of the tested type's epsilon, each set a little above
// the worst case measured (quoted in the comment beside it: the largest over XFORM_TEST_SEED =
// 1..60 and the default, with GCC 12 -O2 -march=x86-64-v3 (FMA contraction) and clang-16 -O1
// -ffp-contract=off). The broad per-regime accuracy sweeps are in
// test_lie_accuracy.cpp; this file holds the behaviour, the identities and the edges.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <xform/se3.hpp>

#include "core_support.hpp"
#include "float_rounding.hpp"
#include "lie_reference.hpp"
#include "ref4.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lmat3;
using xt::lmat4;
using xt::lmat6;
using xt::lquat;
using xt::lrigid;
using xt::ltwist;
using xt::lvec3;
using xt::nan_v;
using xt::record_measured;
using xt::str;
using xt::type_name;
using xt::worst_case;

template <class T>
class Se3 : public ::testing::Test {};
TYPED_TEST_SUITE(Se3, xt::Scalars, xt::ScalarNames);

constexpr ld kPi = xt::rng::pi();

// ---- helpers -----------------------------------------------------------------------------------

/// A twist with rho uniform in [-rho_max, rho_max)^3 and phi = angle * (random unit axis), rounded to T.
template <class T>
xform::twist<T> random_twist(xt::rng& r, ld angle, ld rho_max = 1) {
    const lvec3 rho{r.uniform(-rho_max, rho_max), r.uniform(-rho_max, rho_max), r.uniform(-rho_max, rho_max)};
    return {xt::from_ld<T>(rho), xt::from_ld<T>(r.unit_vector() * angle)};
}
/// A rigid transform: a uniformly random unit rotation and a translation in [-t_max, t_max)^3, rounded to T.
template <class T>
xform::rigid<T> random_rigid(xt::rng& r, ld t_max = 10) {
    const lvec3 t{r.uniform(-t_max, t_max), r.uniform(-t_max, t_max), r.uniform(-t_max, t_max)};
    return {xt::from_ld<T>(r.unit_quat()), xt::from_ld<T>(t)};
}

/// The rigid motion that x stands for, in long double: its rotation normalized.
template <class T>
lrigid to_ld_unit(const xform::rigid<T>& x) {
    return {xt::normalize(xt::to_ld(x.rotation)), xt::to_ld(x.translation)};
}

ld twist_norm(const ltwist& x) { return std::fmax(xt::length(x.rho), xt::length(x.phi)); }

/// Twist error in eps of T: max |x_i - ref_i| / max(1, scale, |rho_ref|, |phi_ref|).
template <class T>
ld twist_err_eps(const ltwist& ref, const xform::twist<T>& x, ld scale = 0) {
    return xt::max_abs_diff(ref, x) / std::fmax(1, std::fmax(scale, twist_norm(ref))) / xt::eps<T>();
}
/// Rigid transform error in eps of T: the larger of the rotation angle between them (sign-safe)
/// relative to max(1, rot_scale), and the translation error relative to max(1, scale, |t_ref|).
/// rot_scale is the angle of a rotation vector computed before the exponential (such as R phi):
/// its rounding is relative to its length.
template <class T>
ld rigid_err_eps(const lrigid& ref, const xform::rigid<T>& x, ld scale = 0, ld rot_scale = 0) {
    const ld rot = xt::quat_rotation_distance(ref.q, x.rotation) / std::fmax(1, rot_scale);
    const ld tr = xt::max_abs_diff(ref.t, x.translation) / std::fmax(1, std::fmax(scale, xt::length(ref.t)));
    return xt::max_nan(rot, tr) / xt::eps<T>();
}

template <class T>
lmat6 to_lmat6(const xform::mat6<T>& m) {
    lmat6 r;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) r.m[i][j] = static_cast<ld>(m.at(i, j));
    return r;
}
lmat6 lmat6_sum(const lmat6& a, const lmat6& b, ld sb = 1) {
    lmat6 r;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) r.m[i][j] = a.m[i][j] + sb * b.m[i][j];
    return r;
}
ld lmat6_inf_norm(const lmat6& a) {
    ld n = 0;
    for (const auto& row : a.m) {
        ld s = 0;
        for (const ld v : row) s += std::fabs(v);
        n = std::fmax(n, s);
    }
    return n;
}
/// The 6x6 matrix exponential in long double: Taylor series of A / 2^s (norm below 1/4, 30
/// terms: far below long double's eps), squared s times.
lmat6 expm6_ld(const lmat6& a) {
    int s = 0;
    ld scale = 1;
    for (ld n = lmat6_inf_norm(a); n > 0.25L; n /= 2) {
        ++s;
        scale /= 2;
    }
    lmat6 x;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) x.m[i][j] = a.m[i][j] * scale;
    lmat6 sum = lmat6::identity(), term = lmat6::identity();
    for (int k = 1; k <= 30; ++k) {
        term = term * x;
        for (auto& row : term.m)
            for (ld& v : row) v /= static_cast<ld>(k);
        sum = lmat6_sum(sum, term);
    }
    for (int i = 0; i < s; ++i) sum = sum * sum;
    return sum;
}
/// The 4x4 se(3) matrix [hat(phi) rho; 0 0] in long double.
lmat4 hat4_ld(const ltwist& xi) {
    lmat4 m = lmat4::zero();
    const lmat3 p = xt::hat(xi.phi);
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m.at(i, j) = p.at(i, j);
        m.at(i, 3) = xi.rho[i];
    }
    return m;
}
/// The 4x4 matrix exponential in long double, as expm6_ld.
lmat4 expm4_ld(const lmat4& a) {
    int s = 0;
    ld scale = 1;
    for (ld n = xt::norm_inf(a); n > 0.25L; n /= 2) {
        ++s;
        scale /= 2;
    }
    const lmat4 x = a * scale;
    lmat4 sum, term;
    for (int k = 1; k <= 30; ++k) {
        term = term * x * (1 / static_cast<ld>(k));
        lmat4 next;
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) next.c[j][i] = sum.c[j][i] + term.c[j][i];
        sum = next;
    }
    for (int i = 0; i < s; ++i) sum = sum * sum;
    return sum;
}

/// The long double bracket (phi_a x rho_b + rho_a x phi_b, phi_a x phi_b).
ltwist bracket_ld(const ltwist& a, const ltwist& b) {
    return {xt::cross(a.phi, b.rho) + xt::cross(a.rho, b.phi), xt::cross(a.phi, b.phi)};
}

// The four Jacobians, in the library, in the closed-form long double reference, and as central
// finite differences (Richardson) of their defining long double exp / log expressions.
enum class jac { right, left, right_inverse, left_inverse };
const char* name(jac j) {
    switch (j) {
        case jac::right: return "J_r";
        case jac::left: return "J_l";
        case jac::right_inverse: return "J_r^-1";
        case jac::left_inverse: return "J_l^-1";
    }
    return "?";
}
constexpr jac kAllJacobians[] = {jac::right, jac::left, jac::right_inverse, jac::left_inverse};
bool is_inverse(jac j) { return j == jac::right_inverse || j == jac::left_inverse; }

template <class T>
xform::mat6<T> library_jacobian(jac j, const xform::twist<T>& xi) {
    switch (j) {
        case jac::right: return xform::se3::right_jacobian(xi);
        case jac::left: return xform::se3::left_jacobian(xi);
        case jac::right_inverse: return xform::se3::right_jacobian_inverse(xi);
        case jac::left_inverse: return xform::se3::left_jacobian_inverse(xi);
    }
    return xform::mat6<T>::zero();
}
lmat6 reference_jacobian(jac j, const ltwist& xi) {
    switch (j) {
        case jac::right: return xt::se3_right_jacobian_ld(xi);
        case jac::left: return xt::se3_left_jacobian_ld(xi);
        case jac::right_inverse: return xt::se3_right_jacobian_inverse_ld(xi);
        case jac::left_inverse: return xt::se3_left_jacobian_inverse_ld(xi);
    }
    return lmat6{};
}
/// The finite-difference step: see ClosedFormJacobiansMatchFiniteDifferencesOfExpAndLog.
constexpr ld kStep = 1e-3L;
/// d/dd at d = 0 of: log(exp(xi)^-1 exp(xi + d)) (J_r), log(exp(xi + d) exp(xi)^-1) (J_l),
/// log(exp(xi) exp(d)) (J_r^-1), log(exp(d) exp(xi)) (J_l^-1). The inverses need |phi| < pi
/// by a margin of a few steps (log returns xi).
lmat6 finite_difference_jacobian(jac j, const ltwist& xi) {
    const lrigid x = xt::se3_exp_ld(xi), xinv = xt::inverse(x);
    switch (j) {
        case jac::right:
            return xt::fd_jacobian6([&](const ltwist& d) { return xt::se3_log_ld(xinv * xt::se3_exp_ld(xi + d)); }, ltwist{}, kStep);
        case jac::left:
            return xt::fd_jacobian6([&](const ltwist& d) { return xt::se3_log_ld(xt::se3_exp_ld(xi + d) * xinv); }, ltwist{}, kStep);
        case jac::right_inverse:
            return xt::fd_jacobian6([&](const ltwist& d) { return xt::se3_log_ld(x * xt::se3_exp_ld(d)); }, ltwist{}, kStep);
        case jac::left_inverse:
            return xt::fd_jacobian6([&](const ltwist& d) { return xt::se3_log_ld(xt::se3_exp_ld(d) * x); }, ltwist{}, kStep);
    }
    return lmat6{};
}

/// Angles at which the Jacobians are checked: tiny, generic, either side of the series / closed
/// form switches (1.5 and 1.7 in SO(3), 2.5 in Q), near pi (pi - 1e-2: the inverses' finite
/// differences move |phi| by up to 4 kStep).
const std::vector<ld>& jacobian_angles() {
    static const std::vector<ld> a = {1e-8L, 1e-3L, 0.3L, 1.2L, 1.45L, 1.55L, 1.65L, 1.75L, 2.4L, 2.49L, 2.51L, 3.0L, kPi - 1e-2L};
    return a;
}

template <class T>
bool any_nan(const xform::twist<T>& x) {
    for (int i = 0; i < 6; ++i)
        if (std::isnan(x[i])) return true;
    return false;
}
template <class T>
bool any_nan(const xform::mat6<T>& m) {
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            if (std::isnan(m.at(i, j))) return true;
    return false;
}
template <class T>
bool all_finite(const xform::mat6<T>& m) {
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            if (!std::isfinite(m.at(i, j))) return false;
    return true;
}
template <class T>
bool same_entries(const xform::mat6<T>& a, const xform::mat6<T>& b) {
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            if (!(a.at(i, j) == b.at(i, j))) return false;
    return true;
}
template <class T>
std::string str6(const xform::twist<T>& x) {
    return "(" + str(x.linear) + "; " + str(x.angular) + ")";
}

// ---- the tangent layout ----------------------------------------------------------------------------

TEST(Se3Layout, TwistIsSixScalarsLinearThenAngular) {
    static_assert(sizeof(xform::twistf) == 6 * sizeof(float));
    static_assert(sizeof(xform::twistd) == 6 * sizeof(double));
    static_assert(std::is_trivially_copyable_v<xform::twistd> && std::is_standard_layout_v<xform::twistd>);
    static_assert(std::is_aggregate_v<xform::twistf>);
    constexpr xform::twistd z{};
    static_assert(z[0] == 0 && z[5] == 0);
    constexpr xform::twistd xi{{1, 2, 3}, {4, 5, 6}};
    static_assert(xi[0] == 1 && xi[1] == 2 && xi[2] == 3 && xi[3] == 4 && xi[4] == 5 && xi[5] == 6);
    xform::twistf x{{1, 2, 3}, {4, 5, 6}};
    const float* d = x.data();
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(d[i], static_cast<float>(i + 1));
        EXPECT_EQ(x[i], static_cast<float>(i + 1));
    }
    x.data()[4] = 50;  // writes through data() land in the angular part
    EXPECT_EQ(x.angular.y, 50.0f);
    EXPECT_EQ(static_cast<const void*>(x.data()), static_cast<const void*>(&x));
}

TEST(Se3Layout, Mat6ElementIsBlockRowOverThreeColumnOverThree) {
    xform::mat6<double> m = xform::mat6<double>::zero();
    for (int bi = 0; bi < 2; ++bi)
        for (int bj = 0; bj < 2; ++bj)
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) m.blocks[bi][bj][c][r] = static_cast<double>(10 * (3 * bi + r) + (3 * bj + c));
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) EXPECT_EQ(m.at(r, c), static_cast<double>(10 * r + c)) << r << ", " << c;
    // default and identity(): I; zero(): 0; from_blocks(a, b, c, d) is [a b; c d]
    constexpr xform::mat6<double> id{};
    static_assert(id.at(0, 0) == 1 && id.at(5, 5) == 1 && id.at(0, 3) == 0 && id.at(4, 1) == 0);
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) {
            EXPECT_EQ(xform::mat6<float>::identity().at(r, c), r == c ? 1.0f : 0.0f);
            EXPECT_EQ(xform::mat6<float>::zero().at(r, c), 0.0f);
        }
    const xform::mat3d a = xform::mat3d::diagonal({1, 2, 3}), b = xform::hat(xform::vec3d(4, 5, 6)),
                       c = xform::mat3d::diagonal({7, 8, 9}), e = xform::mat3d::from_rows({1, 2, 3}, {4, 5, 6}, {7, 8, 9});
    const xform::mat6<double> f = xform::mat6<double>::from_blocks(a, b, c, e);
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(f.at(r, k), a.at(r, k));
            EXPECT_EQ(f.at(r, k + 3), b.at(r, k));
            EXPECT_EQ(f.at(r + 3, k), c.at(r, k));
            EXPECT_EQ(f.at(r + 3, k + 3), e.at(r, k));
        }
}

namespace out_of_range {
int calls = 0;
[[maybe_unused]] void count(const char*, const char*, const char*, int) { ++calls; }
} // namespace out_of_range

TEST(Se3Layout, Mat6AtOutOfRangeReturnsZeroAfterTheAssertHook) {
    // With checks on (debug builds), a failed index reaches the handler; a handler that returns
    // gets 0, not a read out of bounds. With checks off (NDEBUG) it returns 0 silently.
    out_of_range::calls = 0;
#if XFORM_ASSERTS_ENABLED
    const xform::assert_handler_t previous = xform::set_assert_handler(&out_of_range::count);
#endif
    xform::mat6<double> m;
    m.blocks[1][1] = xform::mat3d::diagonal({5, 5, 5});
    EXPECT_EQ(m.at(6, 0), 0.0);
    EXPECT_EQ(m.at(-1, 2), 0.0);
    EXPECT_EQ(m.at(3, 6), 0.0);
#if XFORM_ASSERTS_ENABLED
    xform::set_assert_handler(previous);
    EXPECT_EQ(out_of_range::calls, 3);
#else
    EXPECT_EQ(out_of_range::calls, 0);
#endif
    EXPECT_EQ(m.at(5, 5), 5.0);
}

// ---- twist and mat6 arithmetic -------------------------------------------------------------------------

TEST(Se3Layout, TwistArithmeticIsComponentwiseAndConstexpr) {
    constexpr xform::twistd a{{1, 2, 3}, {4, 5, 6}}, b{{0.5, -1, 2}, {-4, 0.25, 8}};
    static_assert((a + b) == xform::twistd{{1.5, 1, 5}, {0, 5.25, 14}});
    static_assert((a - b) == xform::twistd{{0.5, 3, 1}, {8, 4.75, -2}});
    static_assert(-a == xform::twistd{{-1, -2, -3}, {-4, -5, -6}});
    static_assert(a * 2.0 == xform::twistd{{2, 4, 6}, {8, 10, 12}} && 2.0 * a == a * 2.0);
    static_assert(a != b && !(a != a) && a == a);
    static_assert(a != xform::twistd{{1, 2, 3}, {4, 5, 7}} && a != xform::twistd{{1, 2, 4}, {4, 5, 6}});
}

TYPED_TEST(Se3, TwistArithmeticMatchesLongDouble) {
    using T = TypeParam;
    xt::rng r(1);
    for (int i = 0; i < 50; ++i) {
        const xform::twist<T> a = random_twist<T>(r, 2, 5), b = random_twist<T>(r, 2, 5);
        const T s = static_cast<T>(r.uniform(-3, 3));
        const ltwist la = xt::to_ld(a), lb = xt::to_ld(b);
        // each component rounded once: within half an eps of its size
        XT_EXPECT_EPS(T, xt::max_abs_diff(la + lb, a + b) / twist_norm(la + lb), 0.5);
        XT_EXPECT_EPS(T, xt::max_abs_diff(la - lb, a - b) / twist_norm(la - lb), 0.5);
        XT_EXPECT_EPS(T, xt::max_abs_diff(la * static_cast<ld>(s), a * s) / twist_norm(la * static_cast<ld>(s)), 0.5);
        EXPECT_EQ(s * a, a * s);
        EXPECT_EQ(-a, a * T(-1));
        EXPECT_TRUE(a - a == xform::twist<T>{});
        EXPECT_FALSE(a == b);
    }
    EXPECT_FALSE((xform::twist<T>{{nan_v<T>(), 0, 0}, {}} == xform::twist<T>{{nan_v<T>(), 0, 0}, {}}));
}

TYPED_TEST(Se3, Mat6ProductTransposeAndActionMatchLongDouble) {
    using T = TypeParam;
    xt::rng r(2);
    worst_case wp, wv;
    for (int i = 0; i < 50; ++i) {
        auto rnd = [&] { return xt::random_mat<xform::mat3<T>>(r, -2, 2); };
        const xform::mat6<T> a = xform::mat6<T>::from_blocks(rnd(), rnd(), rnd(), rnd());
        const xform::mat6<T> b = xform::mat6<T>::from_blocks(rnd(), rnd(), rnd(), rnd());
        const xform::twist<T> x = random_twist<T>(r, 2, 2);
        const lmat6 la = to_lmat6(a), lb = to_lmat6(b);
        // products of 6 terms: each entry's error is bounded by a few eps of sum_k |a_ik b_kj|,
        // so the metric is relative to the largest row-sum product (<= 6 * 2 * 2)
        wp.add(xt::max_abs_diff(la * lb, a * b) / (lmat6_inf_norm(la) * lmat6_inf_norm(lb) / 6) / xt::eps<T>(),
               [&] { return str(i); });
        ld xs = 0;
        for (int k = 0; k < 6; ++k) xs = std::fmax(xs, std::fabs(static_cast<ld>(x[k])));
        wv.add(xt::max_abs_diff(la * xt::to_ld(x), a * x) / (lmat6_inf_norm(la) * xs) / xt::eps<T>(), [&] { return str(i); });
        const xform::mat6<T> at = xform::transpose(a);
        for (int rr = 0; rr < 6; ++rr)
            for (int c = 0; c < 6; ++c) EXPECT_EQ(at.at(rr, c), a.at(c, rr));
        EXPECT_TRUE(same_entries(xform::mat6<T>::identity() * a, a));
        EXPECT_TRUE(same_entries(a * xform::mat6<T>::identity(), a));
        EXPECT_TRUE(same_entries(a * xform::mat6<T>::zero(), xform::mat6<T>::zero()));
        EXPECT_EQ(xform::mat6<T>::identity() * x, x);
    }
    record_measured(std::string("mat6 * mat6 vs long double (relative to |A| |B|), ") + type_name<T>(), wp.err);
    record_measured(std::string("mat6 * twist vs long double (relative to |A| |x|), ") + type_name<T>(), wv.err);
    EXPECT_LE(wp.err, 1.5);  // measured 1.1 float, 1.1 double
    EXPECT_LE(wv.err, 1);    // measured 0.62 float, 0.67 double
}

// ---- hat, vee and exp ------------------------------------------------------------------------------

TYPED_TEST(Se3, ExpOfAPureLinearTwistIsTheTranslationByRhoExactly) {
    using T = TypeParam;
    xt::rng r(3);
    for (int i = 0; i < 50; ++i) {
        const xform::vec3<T> rho = xt::random_vec_log<xform::vec3<T>>(r, -30, 30);
        const xform::rigid<T> x = xform::se3::exp(xform::twist<T>{rho, {}});
        EXPECT_EQ(x.translation, rho);
        EXPECT_EQ(x.rotation, xform::quat<T>());
        EXPECT_EQ(xform::se3::log(x), (xform::twist<T>{rho, {}}));  // and back, exactly
    }
    const T big = std::numeric_limits<T>::max() / 4;
    EXPECT_EQ(xform::se3::exp(xform::twist<T>{{big, -big, big}, {}}).translation, xform::vec3<T>(big, -big, big));
}

TYPED_TEST(Se3, ExpOfAPureAngularTwistIsTheRotationSo3Exp) {
    using T = TypeParam;
    xt::rng r(4);
    for (const ld angle : {1e-20L, 1e-8L, 0.5L, 2.0L, kPi, 4.0L, 20.0L}) {
        const xform::vec3<T> phi = xt::from_ld<T>(r.unit_vector() * angle);
        const xform::rigid<T> x = xform::se3::exp(xform::twist<T>{{}, phi});
        EXPECT_EQ(x.rotation, xform::so3::exp(phi));
        EXPECT_EQ(x.translation, xform::vec3<T>());
        // so3::exp itself: the rotation angle error is about the rounding of |phi| (0.5 ulp of the
        // angle): measured 2.3 eps at pi, 5.3 at 6, 12.8 at 20 (over 20000 axes)
        XT_EXPECT_EPS(T, xt::quat_rotation_distance(xt::exp_lquat(xt::to_ld(phi)), x.rotation), 1.5L + 0.75L * angle) << angle;
    }
}

TYPED_TEST(Se3, HatIsTheFourByFourSe3MatrixAndVeeInvertsIt) {
    using T = TypeParam;
    xt::rng r(5);
    for (int i = 0; i < 50; ++i) {
        const xform::twist<T> xi = random_twist<T>(r, r.uniform(0, 4), 10);
        const xform::mat4<T> h = xform::se3::hat(xi);
        EXPECT_EQ(xform::linear_part(h), xform::hat(xi.angular));
        EXPECT_EQ(h[3], xform::vec4<T>(xi.linear, T(0)));
        EXPECT_EQ(h.row(3), xform::vec4<T>(0, 0, 0, 0));
        EXPECT_EQ(h * xform::vec4<T>(0, 0, 0, 1), xform::vec4<T>(xi.linear, T(0)));  // rho is the last column
        EXPECT_EQ(xform::se3::vee(h), xi);
    }
    // vee reads the skew part of the upper-left block and the last column only.
    const xform::twist<T> xi{{1, -2, 3}, {T(0.5), 4, -6}};
    xform::mat4<T> h = xform::se3::hat(xi);
    h = h + xform::mat4<T>(xform::mat3<T>::from_rows({2, 1, 3}, {1, -4, 5}, {3, 5, 8})) - xform::mat4<T>::identity();
    h[0].w = 7;
    h[1].w = -9;
    h[3].w = 11;
    EXPECT_EQ(xform::se3::vee(h), xi);
}

TYPED_TEST(Se3, ExpIsTheMatrixExponentialOfHat) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(6);
    worst_case w;
    for (const ld angle : {0.0L, 1e-8L, 0.1L, 1.0L, 2.0L, 3.0L, kPi - 1e-4L, 4.5L, 6.0L})
        for (int i = 0; i < 16; ++i) {
            const xform::twist<T> xi = random_twist<T>(r, angle, 10);
            const lmat4 ref = expm4_ld(hat4_ld(xt::to_ld(xi)));
            const xform::mat4<T> m = xform::to_mat4(xform::se3::exp(xi));
            // rows 0-2 against the series; the last row exactly (0, 0, 0, 1)
            EXPECT_EQ(m.row(3), xform::vec4<T>(0, 0, 0, 1));
            w.add(xt::max_abs_diff(ref, m) / std::fmax(1, xt::length(xt::to_ld(xi.linear))) / xt::eps<T>(),
                  [&] { return "angle " + str(angle) + " xi " + str6(xi); });
        }
    record_measured(std::string("to_mat4(exp(xi)) vs the long double matrix exponential of hat(xi), ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 3.5) << w.where;  // measured 2.8 float, 2.8 double
}

// ---- exp and log round trips --------------------------------------------------------------------

TYPED_TEST(Se3, LogOfExpIsXiInsideThePiBall) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7);
    const bool f = std::is_same_v<T, float>;
    worst_case wr, wl;
    const std::vector<ld> angles = {1e-30L, 1e-8L, 1e-3L, 0.5L, 1.5L, 2.5L, 3.0L, kPi - 1e-3L, kPi - (f ? 1e-5L : 1e-9L)};
    for (const ld angle : angles)
        for (const ld rho_max : {1e-3L, 1.0L, 10.0L})
            for (int i = 0; i < 20; ++i) {
                const xform::twist<T> xi = random_twist<T>(r, angle, rho_max);
                const xform::rigid<T> x = xform::se3::exp(xi);
                const xform::twist<T> back = xform::se3::log(x);
                wr.add(twist_err_eps(xt::to_ld(xi), back), [&] { return "angle " + str(angle) + " xi " + str6(xi); });
                // log alone, against the reference log of the rounded transform it was given
                wl.add(twist_err_eps(xt::se3_log_ld(xt::to_ld(x)), back, xt::length(xt::to_ld(x.translation))),
                       [&] { return "angle " + str(angle) + " xi " + str6(xi); });
            }
    record_measured(std::string("log(exp(xi)) vs xi, |phi| < pi, ") + type_name<T>(), wr.err);
    record_measured(std::string("log(x) vs long double log(x), ") + type_name<T>(), wl.err);
    EXPECT_LE(wr.err, 5) << wr.where;    // measured 3.5 float, 4.2 double
    EXPECT_LE(wl.err, 2.5) << wl.where;  // measured 1.9 float, 1.7 double
}

TYPED_TEST(Se3, ExpOfLogIsXWithTheRotationUpToSign) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(8);
    worst_case w;
    for (int i = 0; i < 600; ++i) {
        xform::rigid<T> x = random_rigid<T>(r, i < 200 ? 1 : 10);
        if (i % 2) x.rotation = -x.rotation;
        const xform::twist<T> xi = xform::se3::log(x);
        EXPECT_LE(static_cast<ld>(xform::length(xi.angular)), kPi * (1 + xt::eps<T>())) << str6(xi);
        w.add(rigid_err_eps(to_ld_unit(x), xform::se3::exp(xi)), [&] { return str(x.rotation) + " " + str(x.translation); });
    }
    record_measured(std::string("exp(log(x)) vs x, ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 6) << w.where;  // measured 5.1 float, 5.0 double
}

TYPED_TEST(Se3, LogOfMinusQIsLogOfQ) {
    using T = TypeParam;
    xt::rng r(9);
    for (int i = 0; i < 100; ++i) {
        const xform::rigid<T> x = random_rigid<T>(r);
        EXPECT_EQ(xform::se3::log(x), xform::se3::log(xform::rigid<T>{-x.rotation, x.translation}));
        EXPECT_EQ(xform::se3::log(x).angular, xform::so3::log(x.rotation));
    }
}

TYPED_TEST(Se3, LogAtAnAngleOfExactlyPiReturnsOneOfTheTwoLogs) {
    using T = TypeParam;
    // w == 0: a half turn. phi and -phi are both logs, with different rho = J_l(+-phi)^-1 t;
    // log takes so3::log's sign (the first non-zero of x, y, z positive), and exp of either
    // twist is x.
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(10);
    const ld s3 = 1 / std::sqrt(3.0L);
    std::vector<lvec3> axes = {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {s3, -s3, s3}, {-s3, s3, s3}};
    for (int i = 0; i < 40; ++i) axes.push_back(r.unit_vector());
    worst_case wlog, wexp, wflip;
    for (const lvec3& a : axes) {
        const xform::vec3<T> v = xt::from_ld<T>(a);
        // t = at least 2 across the axis plus up to 3 along it: the two logs' rho differ by phi x t
        const lvec3 across = xt::normalize(xt::cross(a, r.unit_vector())) * r.uniform(2, 5);
        const xform::rigid<T> x{xform::quat<T>(v, T(0)), xt::from_ld<T>(across + a * r.uniform(-3, 3))};
        const xform::twist<T> xi = xform::se3::log(x);
        const lrigid lx = to_ld_unit(x);
        EXPECT_EQ(xi.angular, xform::so3::log(x.rotation));
        EXPECT_LE(std::fabs(static_cast<ld>(xform::length(xi.angular)) - kPi), 2 * kPi * xt::eps<T>());
        // the reference with the library's sign
        const lvec3 phi_ref = xt::log_ld(lx.q);
        const ld sign = xt::dot(phi_ref, xt::to_ld(xi.angular)) >= 0 ? 1 : -1;
        const ltwist ref{xt::so3_left_jacobian_inverse_ld(phi_ref * sign) * lx.t, phi_ref * sign};
        wlog.add(twist_err_eps(ref, xi, xt::length(lx.t)), [&] { return str(a); });
        wexp.add(rigid_err_eps(lx, xform::se3::exp(xi)), [&] { return str(a); });
        // the other log: -phi with its own rho
        const ltwist other{xt::so3_left_jacobian_inverse_ld(phi_ref * -sign) * lx.t, phi_ref * -sign};
        wflip.add(rigid_err_eps(lx, xform::se3::exp(xt::from_ld<T>(other))), [&] { return str(a); });
        EXPECT_GT(xt::length(ref.rho - other.rho), 6.0L);  // the two logs really differ (by |phi x t| >= 2 pi)
    }
    record_measured(std::string("log at an angle of pi vs the long double log of that sign, ") + type_name<T>(), wlog.err);
    record_measured(std::string("exp(log(x)) at an angle of pi, ") + type_name<T>(), wexp.err);
    record_measured(std::string("exp of the other-sign log at an angle of pi, ") + type_name<T>(), wflip.err);
    EXPECT_LE(wlog.err, 2.5) << wlog.where;    // measured 1.9 float, 1.9 double
    EXPECT_LE(wexp.err, 6) << wexp.where;      // measured 4.8 float, 3.7 double
    EXPECT_LE(wflip.err, 4.5) << wflip.where;  // measured 3.4 float, 3.4 double
}

TYPED_TEST(Se3, LogOfExpBeyondPiIsTheEquivalentTwistInThePiBall) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(11);
    worst_case wl, we;
    for (const ld angle : {kPi + 0.1L, 4.0L, 6.0L, 2 * kPi + 0.5L, 20.0L})
        for (int i = 0; i < 30; ++i) {
            const xform::twist<T> xi = random_twist<T>(r, angle, 3);
            const xform::rigid<T> x = xform::se3::exp(xi);
            const xform::twist<T> l = xform::se3::log(x);
            EXPECT_LE(static_cast<ld>(xform::length(l.angular)), kPi) << str6(l);
            wl.add(twist_err_eps(xt::se3_log_ld(xt::to_ld(x)), l, xt::length(xt::to_ld(x.translation))), [&] { return str6(xi); });
            we.add(rigid_err_eps(to_ld_unit(x), xform::se3::exp(l)), [&] { return str6(xi); });
        }
    record_measured(std::string("log(exp(xi)) beyond pi vs the long double log, ") + type_name<T>(), wl.err);
    record_measured(std::string("exp(log(exp(xi))) beyond pi vs exp(xi), ") + type_name<T>(), we.err);
    EXPECT_LE(wl.err, 2) << wl.where;    // measured 1.4 float, 1.5 double
    EXPECT_LE(we.err, 5.5) << we.where;  // measured 4.4 float, 3.3 double
}

TYPED_TEST(Se3, LargeTranslationsKeepTheirRelativeAccuracy) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(12);
    worst_case wr, we;
    for (const ld angle : {0.0L, 1e-8L, 0.5L, 2.0L, kPi - 1e-3L})
        for (int i = 0; i < 40; ++i) {
            const xform::twist<T> xi = random_twist<T>(r, angle, 1e6L);
            const xform::rigid<T> x = xform::se3::exp(xi);
            we.add(rigid_err_eps(xt::se3_exp_ld(xt::to_ld(xi)), x, xt::length(xt::to_ld(xi.linear))), [&] { return str6(xi); });
            wr.add(twist_err_eps(xt::to_ld(xi), xform::se3::log(x)), [&] { return str6(xi); });
        }
    record_measured(std::string("exp(xi) with |rho| ~ 1e6 vs long double (relative to |rho|), ") + type_name<T>(), we.err);
    record_measured(std::string("log(exp(xi)) with |rho| ~ 1e6 (relative to |rho|), ") + type_name<T>(), wr.err);
    EXPECT_LE(we.err, 3) << we.where;    // measured 2.4 float, 2.1 double
    EXPECT_LE(wr.err, 5.5) << wr.where;  // measured 4.4 float, 3.6 double
}

TYPED_TEST(Se3, TinyAndDenormalAnglesAreNotLost) {
    using T = TypeParam;
    xt::rng r(13);
    // 1e-8 and 1e-20: the rotation vector survives log(exp(xi)) to full relative accuracy.
    worst_case wp, wr;
    for (const ld angle : {1e-8L, 1e-20L})
        for (int i = 0; i < 20; ++i) {
            const xform::twist<T> xi = random_twist<T>(r, angle, 2);
            const xform::twist<T> back = xform::se3::log(xform::se3::exp(xi));
            wp.add(xt::max_abs_diff(xt::to_ld(xi.angular), back.angular) / xt::length(xt::to_ld(xi.angular)) / xt::eps<T>(),
                   [&] { return str6(xi); });
            wr.add(xt::max_abs_diff(xt::to_ld(xi.linear), back.linear) / xt::length(xt::to_ld(xi.linear)) / xt::eps<T>(),
                   [&] { return str6(xi); });
        }
    record_measured(std::string("log(exp(xi)) phi at |phi| = 1e-8, 1e-20, relative to |phi|, ") + type_name<T>(), wp.err);
    record_measured(std::string("log(exp(xi)) rho at |phi| = 1e-8, 1e-20, relative to |rho|, ") + type_name<T>(), wr.err);
    EXPECT_LE(wp.err, 1) << wp.where;    // measured 0
    EXPECT_LE(wr.err, 1.5) << wr.where;  // measured 0 float, 0.87 double
    // Denormal: exp is the translation rho exactly with the rotation (phi/2, 1); log gives phi
    // back to within the denormal spacing (phi/2 is rounded once to the denormal grid).
    const T dm = std::numeric_limits<T>::denorm_min();
    const xform::twist<T> xi{{T(0.25), -1, 2}, {dm * 1000, -dm * 3, dm * 512}};
    const xform::rigid<T> x = xform::se3::exp(xi);
    EXPECT_EQ(x.translation, xi.linear);
    EXPECT_EQ(x.rotation.w, T(1));
    const xform::twist<T> back = xform::se3::log(x);
    EXPECT_EQ(back.linear, xi.linear);
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::fabs(back.angular[k] - xi.angular[k]), 2 * dm) << k;
    EXPECT_GT(back.angular.x, T(0));
}

TYPED_TEST(Se3, ExpIsFiniteForHugeFiniteTwists) {
    using T = TypeParam;
    xt::rng r(14);
    const ld huge = std::is_same_v<T, float> ? 1e30L : 1e300L;
    for (int i = 0; i < 10; ++i) {
        const xform::twist<T> xi = random_twist<T>(r, huge, 1);
        const xform::rigid<T> x = xform::se3::exp(xi);
        EXPECT_TRUE(xform::is_finite(x.rotation) && xform::is_finite(x.translation)) << str6(xi);
        // |J_l(phi) rho| <= |rho|: J_l is 1 along phi and (sin(t/2) / (t/2)) times a rotation across it
        EXPECT_LE(static_cast<ld>(xform::length(x.translation)), xt::length(xt::to_ld(xi.linear)) * (1 + 4 * xt::eps<T>()));
        const xform::mat6<T> j = xform::se3::left_jacobian(xi);
        EXPECT_TRUE(all_finite(j) && all_finite(xform::se3::right_jacobian(xi))) << str6(xi);
    }
}

// ---- Jacobians ------------------------------------------------------------------------------------

TEST(Se3Reference, ClosedFormJacobiansMatchFiniteDifferencesOfExpAndLog) {
    // The long double closed forms the library is held to, against the defining derivatives.
    // h = 1e-3: the differences' error is rounding-bound below that (long double exp and log
    // carry a few ld eps times |xi|; divided by h: 1e-14 at h = 1e-4, 1e-15 at h = 1e-3), and
    // the O(h^4) truncation is still below it.
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(20);
    for (const jac j : kAllJacobians) {
        worst_case w;
        std::vector<ld> angles = jacobian_angles();
        // forward Jacobians also at and beyond pi (their definitions stay near the identity)
        if (!is_inverse(j)) angles.insert(angles.end(), {kPi - 1e-3L, kPi, 4.0L, 6.0L});
        for (const ld angle : angles)
            for (int i = 0; i < 3; ++i) {
                const ltwist xi = xt::to_ld(random_twist<double>(r, angle, 1));
                w.add(xt::matrix_error_eps<double>(finite_difference_jacobian(j, xi), reference_jacobian(j, xi)),
                      [&] { return "angle " + str(angle); });
            }
        record_measured(std::string("long double ") + name(j) + " vs finite differences, in double eps", w.err);
        EXPECT_LE(w.err, 9) << name(j) << " at " << w.where;  // measured 5.2 (J_r), 6.0 (J_l), 7.5 (J_r^-1), 6.9 (J_l^-1)
    }
}

TEST(Se3Jacobians, FloatJacobiansMatchFiniteDifferencesDirectly) {
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(21);
    for (const jac j : kAllJacobians) {
        worst_case w;
        std::vector<ld> angles = jacobian_angles();
        if (!is_inverse(j)) angles.insert(angles.end(), {kPi - 1e-3L, kPi, 4.0L});
        for (const ld angle : angles)
            for (int i = 0; i < 3; ++i) {
                const xform::twist<float> xi = random_twist<float>(r, angle, 1);
                w.add(xt::matrix_error_eps<float>(finite_difference_jacobian(j, xt::to_ld(xi)), library_jacobian(j, xi)),
                      [&] { return "angle " + str(angle) + " xi " + str6(xi); });
            }
        record_measured(std::string("float ") + name(j) + " vs finite differences", w.err);
        // measured 1.8 (J_r), 1.6 (J_l), 2.7 (J_r^-1), 2.8 (J_l^-1)
        EXPECT_LE(w.err, is_inverse(j) ? 3.5 : 2.5) << name(j) << " at " << w.where;
    }
}

TYPED_TEST(Se3, JacobiansMatchTheClosedFormReference) {
    using T = TypeParam;
    // Errors relative to max(1, max |J|). The Q block is a sum of products of hat(rho) and hat(n):
    // its rounding grows with |rho| (relative to max(1, |Q|)) and is multiplied twice by J^-1
    // in the inverse, so each class has its own bound.
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(22);
    struct regime {
        const char* what;
        ld rho_max;
        bool beyond_pi;
    };
    const regime regimes[] = {{"|phi| <= pi, |rho_i| <= 1", 1, false}, {"|phi| <= pi, |rho_i| <= 10", 10, false},
                              {"|phi| = 4 and 6, |rho_i| <= 1", 1, true}};
    for (const jac j : kAllJacobians)
        for (const regime& g : regimes) {
            if (g.beyond_pi && is_inverse(j)) continue;  // near 2 pi: InverseJacobianGrowsLikeOneOverTheDistanceToTwoPi
            std::vector<ld> angles = {4.0L, 6.0L};
            if (!g.beyond_pi) {
                angles = jacobian_angles();
                angles.insert(angles.end(), {0.0L, 1e-30L, kPi - 1e-3L, kPi});
            }
            worst_case w;
            for (const ld angle : angles)
                for (int i = 0; i < 6; ++i) {
                    const xform::twist<T> xi = random_twist<T>(r, angle, g.rho_max);
                    w.add(xt::matrix_error_eps<T>(reference_jacobian(j, xt::to_ld(xi)), library_jacobian(j, xi)),
                          [&] { return "angle " + str(angle) + " xi " + str6(xi); });
                }
            record_measured(std::string(name(j)) + " vs the long double closed form, " + g.what + ", " + type_name<T>(), w.err);
            // measured (float / double; in brackets: 2000 samples per angle, one seed): J, |rho| <= 1:
            // 2.0 / 1.8 [1.7]; J, |rho| <= 10: 4.3 / 5.2 [4.6]; J beyond pi: 2.5 / 3.0 [2.0];
            // J^-1, |rho| <= 1: 3.0 / 3.4 [3.3]; J^-1, |rho| <= 10: 7.5 / 7.4 [7.0]
            const ld bound = g.beyond_pi ? 4 : (g.rho_max > 1 ? (is_inverse(j) ? 9 : 6.5L) : (is_inverse(j) ? 4.5L : 2.5L));
            EXPECT_LE(w.err, bound) << name(j) << ", " << g.what << ", at " << w.where;
        }
}

TYPED_TEST(Se3, JacobiansAreTheFirstOrderTermsOfTheirDefinitions) {
    using T = TypeParam;
    // exp(xi + d) ~= exp(xi) exp(J_r d) ~= exp(J_l d) exp(xi), log(exp(xi) exp(d)) ~= xi + J_r^-1 d,
    // log(exp(d) exp(xi)) ~= xi + J_l^-1 d: with the library's J (in long double) the residual is
    // second order, |residual| <= K |d|^2 at |d| = 1e-3 and 1e-4; a Jacobian wrong by delta
    // would leave delta |d|.
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(23);
    ld worst = 0;
    for (const ld angle : {1e-6L, 0.7L, 2.0L, 3.0L})
        for (int i = 0; i < 4; ++i) {
            const xform::twist<T> xi = random_twist<T>(r, angle, 2);
            const ltwist lxi = xt::to_ld(xi);
            const lrigid x = xt::se3_exp_ld(lxi);
            ltwist u;
            for (int k = 0; k < 6; ++k) u[k] = r.uniform(-1, 1);
            u = u * (1 / std::sqrt(xt::dot(u.rho, u.rho) + xt::dot(u.phi, u.phi)));
            for (const jac j : kAllJacobians) {
                const lmat6 jm = to_lmat6(library_jacobian(j, xi));
                for (const ld s : {1e-3L, 1e-4L}) {
                    const ltwist d = u * s, jd = jm * d;
                    ltwist res;
                    switch (j) {
                        case jac::right: res = xt::se3_log_ld(xt::inverse(x * xt::se3_exp_ld(jd)) * xt::se3_exp_ld(lxi + d)); break;
                        case jac::left: res = xt::se3_log_ld(xt::se3_exp_ld(lxi + d) * xt::inverse(xt::se3_exp_ld(jd) * x)); break;
                        case jac::right_inverse: res = xt::se3_log_ld(x * xt::se3_exp_ld(d)) - lxi - jd; break;
                        case jac::left_inverse: res = xt::se3_log_ld(xt::se3_exp_ld(d) * x) - lxi - jd; break;
                    }
                    const ld k2 = twist_norm(res) / (s * s);
                    worst = std::fmax(worst, k2);
                    EXPECT_LE(k2, 1) << name(j) << " angle " << static_cast<double>(angle) << " |d| " << static_cast<double>(s);
                }
            }
        }
    std::printf("[measured] largest |residual| / |d|^2 of the Jacobian definitions, %s: %.3Lg\n", type_name<T>(), worst);
    // measured 0.58 (float and double)
}

TYPED_TEST(Se3, RightJacobianIsTheLeftJacobianOfMinusXi) {
    using T = TypeParam;
    xt::rng r(24);
    worst_case w, wr;
    for (const ld angle : {0.0L, 1e-8L, 1.0L, 2.7L, kPi, 5.0L})
        for (int i = 0; i < 20; ++i) {
            const xform::twist<T> xi = random_twist<T>(r, angle, 3);
            // the same function of the same values; under FMA contraction the two call sites may
            // round differently (measured 1 ulp of single entries, 0 with -ffp-contract=off)
            w.add(xt::matrix_error_eps<T>(to_lmat6(xform::se3::left_jacobian(-xi)), xform::se3::right_jacobian(xi)), [&] { return str6(xi); });
            w.add(xt::matrix_error_eps<T>(to_lmat6(xform::se3::left_jacobian_inverse(-xi)), xform::se3::right_jacobian_inverse(xi)),
                  [&] { return str6(xi); });
            // and both are the long double J_l(-xi)
            const ltwist mxi = xt::to_ld(-xi);
            wr.add(xt::matrix_error_eps<T>(xt::se3_left_jacobian_ld(mxi), xform::se3::right_jacobian(xi)), [&] { return str6(xi); });
        }
    record_measured(std::string("right_jacobian(xi) vs left_jacobian(-xi), ") + type_name<T>(), w.err);
    record_measured(std::string("right_jacobian(xi) vs long double J_l(-xi), ") + type_name<T>(), wr.err);
    EXPECT_LE(w.err, 1) << w.where;   // measured 0.5 float, 0 double (0 with -ffp-contract=off)
    EXPECT_LE(wr.err, 8) << wr.where; // |rho_i| <= 3: measured 6.7 float, 6.6 double
}

TYPED_TEST(Se3, JacobianTimesItsInverseIsIdentity) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(25);
    worst_case wl, wr;
    for (const ld angle : {0.0L, 1e-8L, 0.5L, 1.6L, 2.5L, 3.0L, kPi})
        for (int i = 0; i < 30; ++i) {
            const xform::twist<T> xi = random_twist<T>(r, angle, 3);
            const xform::mat6<T> pl = xform::se3::left_jacobian(xi) * xform::se3::left_jacobian_inverse(xi);
            const xform::mat6<T> pr = xform::se3::right_jacobian_inverse(xi) * xform::se3::right_jacobian(xi);
            // the product's rounding scales with |J| |J^-1| ~ (1 + |rho|)^2
            const ld scale = xt::max_abs(to_lmat6(xform::se3::left_jacobian(xi))) * xt::max_abs(to_lmat6(xform::se3::left_jacobian_inverse(xi)));
            wl.add(xt::max_abs_diff(lmat6::identity(), pl) / scale / xt::eps<T>(), [&] { return str6(xi); });
            wr.add(xt::max_abs_diff(lmat6::identity(), pr) / scale / xt::eps<T>(), [&] { return str6(xi); });
        }
    record_measured(std::string("J_l J_l^-1 - I (relative to |J| |J^-1|), ") + type_name<T>(), wl.err);
    record_measured(std::string("J_r^-1 J_r - I (relative to |J| |J^-1|), ") + type_name<T>(), wr.err);
    EXPECT_LE(wl.err, 6) << wl.where;    // measured 4.7 float, 5.0 double
    EXPECT_LE(wr.err, 6.5) << wr.where;  // measured 5.1 float, 4.7 double
}

TYPED_TEST(Se3, LeftJacobianIsTheAdjointOfExpTimesTheRightJacobian) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(26);
    worst_case w, wi;
    for (const ld angle : {0.0L, 1e-8L, 0.5L, 2.0L, 3.0L, kPi, 4.5L})
        for (int i = 0; i < 30; ++i) {
            const xform::twist<T> xi = random_twist<T>(r, angle, 3);
            const xform::mat6<T> ad = xform::se3::adjoint(xform::se3::exp(xi));
            const ltwist lxi = xt::to_ld(xi);
            const lmat6 ref = xt::se3_left_jacobian_ld(lxi);
            w.add(xt::matrix_error_eps<T>(ref, ad * xform::se3::right_jacobian(xi)), [&] { return str6(xi); });
            // and J_l^-1 = J_r^-1 Ad_exp(xi)^-1 = J_r^-1 Ad_exp(-xi)
            if (angle < 3.5L) {
                const xform::mat6<T> adi = xform::se3::adjoint(xform::se3::exp(-xi));
                wi.add(xt::matrix_error_eps<T>(xt::se3_left_jacobian_inverse_ld(lxi), xform::se3::right_jacobian_inverse(xi) * adi),
                       [&] { return str6(xi); });
            }
        }
    record_measured(std::string("Ad_exp(xi) J_r(xi) vs J_l(xi), ") + type_name<T>(), w.err);
    record_measured(std::string("J_r^-1(xi) Ad_exp(-xi) vs J_l^-1(xi), ") + type_name<T>(), wi.err);
    EXPECT_LE(w.err, 11) << w.where;   // measured 8.8 float, 8.5 double
    EXPECT_LE(wi.err, 12) << wi.where; // measured 8.5 float, 9.9 double
}

TYPED_TEST(Se3, JacobiansAreExactlyIdentityAtZeroAndHalfHatRhoWithoutRotation) {
    using T = TypeParam;
    const xform::twist<T> zero{};
    for (const jac j : kAllJacobians) EXPECT_TRUE(same_entries(library_jacobian(j, zero), xform::mat6<T>::identity())) << name(j);
    // phi == 0: J_l = [I, hat(rho)/2; 0, I], J_r = [I, -hat(rho)/2; 0, I], J_l^-1 = [I, -hat(rho)/2; 0, I]
    const xform::vec3<T> rho{T(0.75), -3, T(1.5)};
    const xform::mat3<T> h = xform::hat(rho) * T(0.5), i3 = xform::mat3<T>::identity(), z3 = xform::mat3<T>::zero();
    const xform::twist<T> xi{rho, {}};
    EXPECT_TRUE(same_entries(xform::se3::left_jacobian(xi), xform::mat6<T>::from_blocks(i3, h, z3, i3)));
    EXPECT_TRUE(same_entries(xform::se3::right_jacobian(xi), xform::mat6<T>::from_blocks(i3, -h, z3, i3)));
    EXPECT_TRUE(same_entries(xform::se3::left_jacobian_inverse(xi), xform::mat6<T>::from_blocks(i3, -h, z3, i3)));
    EXPECT_TRUE(same_entries(xform::se3::right_jacobian_inverse(xi), xform::mat6<T>::from_blocks(i3, h, z3, i3)));
}

TYPED_TEST(Se3, JacobiansAreBlockUpperTriangularWithTheSo3JacobianOnTheDiagonal) {
    using T = TypeParam;
    xt::rng r(27);
    worst_case w;
    for (const ld angle : {1e-8L, 0.5L, 2.0L, 3.0L})
        for (int i = 0; i < 10; ++i) {
            const xform::twist<T> xi = random_twist<T>(r, angle, 3);
            for (const jac j : kAllJacobians) {
                const xform::mat6<T> m = library_jacobian(j, xi);
                EXPECT_EQ(m.blocks[1][0], xform::mat3<T>::zero()) << name(j);
                EXPECT_EQ(m.blocks[0][0], m.blocks[1][1]) << name(j);
                const lvec3 phi = xt::to_ld(xi.angular);
                const lmat3 so3 = j == jac::right           ? xt::so3_right_jacobian_ld(phi)
                                  : j == jac::left          ? xt::so3_left_jacobian_ld(phi)
                                  : j == jac::right_inverse ? xt::so3_right_jacobian_inverse_ld(phi)
                                                            : xt::so3_left_jacobian_inverse_ld(phi);
                w.add(xt::max_abs_diff(so3, m.blocks[0][0]) / std::fmax(1, xt::max_abs(so3)) / xt::eps<T>(), [&] { return str6(xi); });
            }
        }
    record_measured(std::string("diagonal blocks vs the long double SO(3) Jacobians, ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 2.5) << w.where;  // measured 1.7 float, 1.8 double
}

TYPED_TEST(Se3, InverseJacobianGrowsLikeOneOverTheDistanceToTwoPi) {
    using T = TypeParam;
    // Documented: singular on |phi| = 2 pi k. At 2 pi - delta the largest entry is about 2 pi / delta,
    // and the rounding of |phi| is magnified by 2 pi / delta: the error relative to the largest
    // entry stays within a few eps times that factor.
    xt::rng r(28);
    const ld deltas[] = {1e-1L, 1e-2L, 1e-3L};
    for (const ld delta : deltas) {
        const xform::twist<T> xi = random_twist<T>(r, 2 * kPi - delta, 1);
        const ld t = xt::length(xt::to_ld(xi.angular));
        const ld d = 2 * kPi - t;  // the distance of the rounded input
        const xform::mat6<T> ji = xform::se3::left_jacobian_inverse(xi);
        const lmat6 ref = xt::se3_left_jacobian_inverse_ld(xt::to_ld(xi));
        const ld big = xt::max_abs(to_lmat6(ji));
        EXPECT_TRUE(all_finite(ji));
        EXPECT_GT(big * d, 1.0L) << static_cast<double>(delta);  // entries ~ 2 pi / delta
        const ld err = xt::max_abs_diff(ref, ji) / xt::max_abs(ref) / xt::eps<T>() / (2 * kPi / d);
        record_measured(std::string("J_l^-1 at 2 pi - delta vs long double, relative to max |J^-1| * 2 pi / delta, ") + type_name<T>(), err);
        EXPECT_LE(err, 2) << static_cast<double>(delta);  // measured 1.2 float, 1.4 double
    }
}

// ---- adjoint and bracket ------------------------------------------------------------------------

TYPED_TEST(Se3, AdjointMatrixIsRHatTRZeroR) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(30);
    worst_case w;
    for (int i = 0; i < 400; ++i) {
        const xform::rigid<T> x = random_rigid<T>(r);
        const xform::mat6<T> ad = xform::se3::adjoint(x);
        EXPECT_EQ(ad.blocks[1][0], xform::mat3<T>::zero());
        EXPECT_EQ(ad.blocks[0][0], ad.blocks[1][1]);
        w.add(xt::matrix_error_eps<T>(xt::se3_adjoint_ld(to_ld_unit(x)), ad), [&] { return str(i); });
    }
    record_measured(std::string("adjoint(x) vs long double, ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 3) << w.where;  // measured 2.2 float, 2.2 double
    EXPECT_TRUE(same_entries(xform::se3::adjoint(xform::rigid<T>::identity()), xform::mat6<T>::identity()));
}

TYPED_TEST(Se3, AdjointConjugatesTheExponential) {
    using T = TypeParam;
    // x exp(xi) x^-1 == exp(Ad_x xi), with the matrix and with the direct action.
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(31);
    worst_case wm, wa, wv;
    for (int i = 0; i < 400; ++i) {
        const xform::rigid<T> x = random_rigid<T>(r);
        const xform::twist<T> xi = random_twist<T>(r, r.uniform(0, 3), 3);
        const lrigid lx = to_ld_unit(x);
        const lrigid ref = lx * xt::se3_exp_ld(xt::to_ld(xi)) * xt::inverse(lx);
        const ltwist ad_ref = xt::se3_adjoint_ld(lx) * xt::to_ld(xi);
        const ld scale = xt::length(lx.t) * (1 + twist_norm(xt::to_ld(xi))), angle = xt::length(xt::to_ld(xi.angular));
        const xform::twist<T> a1 = xform::se3::adjoint(x) * xi, a2 = xform::se3::adjoint(x, xi);
        wm.add(rigid_err_eps(ref, xform::se3::exp(a1), scale, angle), [&] { return str(i); });
        wa.add(rigid_err_eps(ref, xform::se3::exp(a2), scale, angle), [&] { return str(i); });
        wv.add(xt::max_nan(twist_err_eps(ad_ref, a1, scale), twist_err_eps(ad_ref, a2, scale)), [&] { return str(i); });
    }
    record_measured(std::string("exp(adjoint(x) * xi) vs x exp(xi) x^-1, ") + type_name<T>(), wm.err);
    record_measured(std::string("exp(adjoint(x, xi)) vs x exp(xi) x^-1, ") + type_name<T>(), wa.err);
    record_measured(std::string("adjoint(x) * xi and adjoint(x, xi) vs long double Ad_x xi, ") + type_name<T>(), wv.err);
    EXPECT_LE(wm.err, 3) << wm.where;    // measured 2.3 float, 2.3 double
    EXPECT_LE(wa.err, 4.5) << wa.where;  // measured 3.8 float, 3.2 double
    EXPECT_LE(wv.err, 2.5) << wv.where;  // measured 1.7 float, 1.6 double
}

TYPED_TEST(Se3, AdjointOfAProductIsTheProductOfAdjoints) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(32);
    worst_case w, wp;
    for (int i = 0; i < 400; ++i) {
        const xform::rigid<T> a = random_rigid<T>(r), b = random_rigid<T>(r);
        const lmat6 ref = xt::se3_adjoint_ld(to_ld_unit(a)) * xt::se3_adjoint_ld(to_ld_unit(b));
        // the translation of a b, t_a + R_a t_b, may cancel: the scale is |t_a| + |t_b|
        const ld scale = std::fmax(1, xt::length(xt::to_ld(a.translation)) + xt::length(xt::to_ld(b.translation)));
        w.add(xt::max_abs_diff(ref, xform::se3::adjoint(a * b)) / scale / xt::eps<T>(), [&] { return str(i); });
        wp.add(xt::max_abs_diff(ref, xform::se3::adjoint(a) * xform::se3::adjoint(b)) / scale / xt::eps<T>(), [&] { return str(i); });
    }
    record_measured(std::string("adjoint(a * b) vs Ad_a Ad_b in long double, ") + type_name<T>(), w.err);
    record_measured(std::string("adjoint(a) * adjoint(b) vs long double, ") + type_name<T>(), wp.err);
    EXPECT_LE(w.err, 3) << w.where;   // measured 2.4 float, 2.3 double
    EXPECT_LE(wp.err, 3) << wp.where; // measured 2.5 float, 2.4 double
}

TYPED_TEST(Se3, AdjointOfTheInverseIsTheInverseAdjoint) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(33);
    worst_case w, wp;
    for (int i = 0; i < 400; ++i) {
        const xform::rigid<T> x = random_rigid<T>(r);
        const xform::mat6<T> adi = xform::se3::adjoint(xform::inverse(x));
        w.add(xt::matrix_error_eps<T>(xt::se3_adjoint_ld(xt::inverse(to_ld_unit(x))), adi), [&] { return str(i); });
        // the product in long double of the two rounded matrices, relative to |Ad|^2
        const lmat6 ad = to_lmat6(xform::se3::adjoint(x));
        wp.add(xt::max_abs_diff(lmat6::identity(), to_lmat6(adi) * ad) / (xt::max_abs(ad) * xt::max_abs(ad)) / xt::eps<T>(),
               [&] { return str(i); });
    }
    record_measured(std::string("adjoint(inverse(x)) vs long double, ") + type_name<T>(), w.err);
    record_measured(std::string("adjoint(inverse(x)) adjoint(x) - I, ") + type_name<T>(), wp.err);
    EXPECT_LE(w.err, 5) << w.where;   // measured 4.2 float, 3.9 double
    EXPECT_LE(wp.err, 5) << wp.where; // measured 4.2 float, 3.1 double
}

TYPED_TEST(Se3, AdjointOfExpIsTheExponentialOfAd) {
    using T = TypeParam;
    // Ad_exp(xi) = exp(ad_xi): ad is the derivative of Ad at the identity.
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(34);
    worst_case w;
    for (const ld angle : {0.0L, 1e-8L, 0.5L, 2.0L, 3.0L})
        for (int i = 0; i < 20; ++i) {
            const xform::twist<T> xi = random_twist<T>(r, angle, 3);
            const xform::mat6<T> m = xform::se3::ad(xi);
            // ad_xi is exactly [hat(phi), hat(rho); 0, hat(phi)]
            EXPECT_TRUE(same_entries(m, xform::mat6<T>::from_blocks(xform::hat(xi.angular), xform::hat(xi.linear),
                                                                     xform::mat3<T>::zero(), xform::hat(xi.angular))));
            w.add(xt::matrix_error_eps<T>(expm6_ld(to_lmat6(m)), xform::se3::adjoint(xform::se3::exp(xi))), [&] { return str6(xi); });
        }
    record_measured(std::string("adjoint(exp(xi)) vs the long double matrix exponential of ad(xi), ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 8) << w.where;  // measured 5.3 float, 6.5 double (hat(t) R with |t| up to 15)
}

TYPED_TEST(Se3, AdIsTheBracketAndTheMatrixCommutatorOfHats) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(35);
    worst_case wad, wbr, wcm;
    for (int i = 0; i < 400; ++i) {
        const xform::twist<T> a = random_twist<T>(r, r.uniform(0, 3), 3), b = random_twist<T>(r, r.uniform(0, 3), 3);
        const ltwist ref = bracket_ld(xt::to_ld(a), xt::to_ld(b));
        const ld scale = twist_norm(xt::to_ld(a)) * twist_norm(xt::to_ld(b));
        const xform::mat4<T> ha = xform::se3::hat(a), hb = xform::se3::hat(b);
        wad.add(xt::max_abs_diff(ref, xform::se3::ad(a) * b) / scale / xt::eps<T>(), [&] { return str(i); });
        wbr.add(xt::max_abs_diff(ref, xform::se3::bracket(a, b)) / scale / xt::eps<T>(), [&] { return str(i); });
        wcm.add(xt::max_abs_diff(ref, xform::se3::vee(ha * hb - hb * ha)) / scale / xt::eps<T>(), [&] { return str(i); });
        // the commutator is an se(3) matrix: its last row is zero
        EXPECT_EQ((ha * hb - hb * ha).row(3), xform::vec4<T>(0, 0, 0, 0));
    }
    record_measured(std::string("ad(a) * b vs long double [a, b] (relative to |a| |b|), ") + type_name<T>(), wad.err);
    record_measured(std::string("bracket(a, b) vs long double, ") + type_name<T>(), wbr.err);
    record_measured(std::string("vee(hat(a) hat(b) - hat(b) hat(a)) vs long double, ") + type_name<T>(), wcm.err);
    EXPECT_LE(wad.err, 2) << wad.where;  // measured 1.6 float, 1.2 double
    EXPECT_LE(wbr.err, 2) << wbr.where;  // measured 1.6 float, 1.1 double
    EXPECT_LE(wcm.err, 2) << wcm.where;  // measured 1.6 float, 1.1 double
}

TYPED_TEST(Se3, BracketIsAntisymmetricAndSatisfiesTheJacobiIdentity) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(36);
    worst_case ws, wj, wa;
    for (int i = 0; i < 400; ++i) {
        const xform::twist<T> a = random_twist<T>(r, r.uniform(0, 3), 3), b = random_twist<T>(r, r.uniform(0, 3), 3),
                              c = random_twist<T>(r, r.uniform(0, 3), 3);
        const ld na = twist_norm(xt::to_ld(a)), nb = twist_norm(xt::to_ld(b)), nc = twist_norm(xt::to_ld(c));
        using xform::se3::bracket;
        ws.add(xt::max_abs_diff(ltwist{}, bracket(a, b) + bracket(b, a)) / (na * nb) / xt::eps<T>(), [&] { return str(i); });
        wa.add(xt::max_abs_diff(ltwist{}, bracket(a, a)) / (na * na) / xt::eps<T>(), [&] { return str(i); });
        const xform::twist<T> jacobi = bracket(a, bracket(b, c)) + bracket(b, bracket(c, a)) + bracket(c, bracket(a, b));
        wj.add(xt::max_abs_diff(ltwist{}, jacobi) / (na * nb * nc) / xt::eps<T>(), [&] { return str(i); });
    }
    record_measured(std::string("|[a, b] + [b, a]| / (|a| |b|), ") + type_name<T>(), ws.err);
    record_measured(std::string("|Jacobi sum| / (|a| |b| |c|), ") + type_name<T>(), wj.err);
    record_measured(std::string("|[a, a]| / |a|^2, ") + type_name<T>(), wa.err);
    // Exact where nothing fuses (u x v is -(v x u) bit for bit). Where the compiler contracts, the
    // two orders round different products (fma(u_y, v_z, -(u_z v_y)) against fma(v_y, u_z,
    // -(v_z u_y))): eps/2 of a product per cross component, two crosses in rho: 2 eps of |a| |b|
    // (measured 0 with GCC 12's contraction, 1.05 / 1.09 with Clang 16 -march=x86-64-v3).
    EXPECT_LE(ws.err, xt::kMayFuse ? 2 : 0) << ws.where;
    EXPECT_LE(wa.err, 1) << wa.where;    // measured 0
    EXPECT_LE(wj.err, 3) << wj.where;    // measured 2.0 float, 2.1 double
}

// ---- plus, minus, between -------------------------------------------------------------------------

TYPED_TEST(Se3, MinusUndoesPlusAndPlusUndoesMinusRightAndLeft) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(40);
    worst_case wmr, wml, wpr, wpl;
    for (int i = 0; i < 500; ++i) {
        const xform::rigid<T> x = random_rigid<T>(r, 5), y = random_rigid<T>(r, 5);
        const xform::twist<T> tau = random_twist<T>(r, r.uniform(0, 3), 5);
        const ltwist lt = xt::to_ld(tau);
        const ld scale = xt::length(xt::to_ld(x.translation)) + xt::length(xt::to_ld(y.translation)) + twist_norm(lt);
        using namespace xform::se3;
        wmr.add(twist_err_eps(lt, minus_right(plus_right(x, tau), x), scale), [&] { return str(i); });
        wml.add(twist_err_eps(lt, minus_left(plus_left(x, tau), x), scale), [&] { return str(i); });
        wpr.add(rigid_err_eps(to_ld_unit(y), plus_right(x, minus_right(y, x)), scale), [&] { return str(i); });
        wpl.add(rigid_err_eps(to_ld_unit(y), plus_left(x, minus_left(y, x)), scale), [&] { return str(i); });
    }
    record_measured(std::string("minus_right(plus_right(x, tau), x) vs tau, ") + type_name<T>(), wmr.err);
    record_measured(std::string("minus_left(plus_left(x, tau), x) vs tau, ") + type_name<T>(), wml.err);
    record_measured(std::string("plus_right(x, minus_right(y, x)) vs y, ") + type_name<T>(), wpr.err);
    record_measured(std::string("plus_left(x, minus_left(y, x)) vs y, ") + type_name<T>(), wpl.err);
    EXPECT_LE(wmr.err, 3.5) << wmr.where;  // measured 2.8 float, 2.4 double
    EXPECT_LE(wml.err, 5) << wml.where;    // measured 4.1 float, 3.8 double
    EXPECT_LE(wpr.err, 7) << wpr.where;    // measured 5.6 float, 5.6 double
    EXPECT_LE(wpl.err, 7) << wpl.where;    // measured 5.5 float, 5.2 double
}

TYPED_TEST(Se3, PlusLeftIsPlusRightOfTheInverseAdjoint) {
    using T = TypeParam;
    // exp(tau) x == x exp(Ad_x^-1 tau), and the reference: exp(tau) x in long double.
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(41);
    worst_case wl, wr;
    for (int i = 0; i < 400; ++i) {
        const xform::rigid<T> x = random_rigid<T>(r, 5);
        const xform::twist<T> tau = random_twist<T>(r, r.uniform(0, 3), 5);
        const lrigid ref = xt::se3_exp_ld(xt::to_ld(tau)) * to_ld_unit(x);
        const ld scale = xt::length(xt::to_ld(x.translation)) * (1 + twist_norm(xt::to_ld(tau)));
        wl.add(rigid_err_eps(ref, xform::se3::plus_left(x, tau), scale), [&] { return str(i); });
        const xform::twist<T> local = xform::se3::adjoint(xform::inverse(x), tau);
        wr.add(rigid_err_eps(ref, xform::se3::plus_right(x, local), scale, xt::length(xt::to_ld(tau.angular))), [&] { return str(i); });
    }
    record_measured(std::string("plus_left(x, tau) vs long double exp(tau) x, ") + type_name<T>(), wl.err);
    record_measured(std::string("plus_right(x, Ad_x^-1 tau) vs long double exp(tau) x, ") + type_name<T>(), wr.err);
    EXPECT_LE(wl.err, 3.5) << wl.where;  // measured 2.8 float, 2.7 double
    EXPECT_LE(wr.err, 4) << wr.where;    // measured 3.1 float, 3.2 double
}

TYPED_TEST(Se3, PlusAndMinusAreTheRightForms) {
    using T = TypeParam;
    xt::rng r(42);
    worst_case w;
    for (int i = 0; i < 100; ++i) {
        const xform::rigid<T> x = random_rigid<T>(r), y = random_rigid<T>(r);
        const xform::twist<T> tau = random_twist<T>(r, 1, 2);
        const xform::rigid<T> p = xform::se3::plus(x, tau), pr = xform::se3::plus_right(x, tau);
        // the same code at two call sites: bitwise unless the target fuses multiply-adds
        XT_EXPECT_EQ_UP_TO_FMA(T, p.rotation, pr.rotation, T(1), 2);
        XT_EXPECT_EQ_UP_TO_FMA(T, p.translation, pr.translation, T(1) + xform::max_abs(pr.translation), 2);
        const xform::twist<T> m = xform::se3::minus(y, x), mr = xform::se3::minus_right(y, x);
        XT_EXPECT_EQ_UP_TO_FMA(T, m.linear, mr.linear, T(1) + xform::max_abs(mr.linear), 2);
        XT_EXPECT_EQ_UP_TO_FMA(T, m.angular, mr.angular, T(1) + xform::max_abs(mr.angular), 2);
        // right plus is x * exp(tau), left plus exp(tau) * x: they differ for a generic x
        w.add(rigid_err_eps(to_ld_unit(x) * xt::se3_exp_ld(xt::to_ld(tau)), pr, 10), [&] { return str(i); });
        EXPECT_FALSE(xform::approx_equal(pr, xform::se3::plus_left(x, tau), 1000));
    }
    record_measured(std::string("plus(x, tau) vs long double x exp(tau), ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 2.5) << w.where;  // measured 2.1 float, 1.9 double
}

TYPED_TEST(Se3, PlusRenormalizesTheRotation) {
    using T = TypeParam;
    xt::rng r(43);
    // from a rotation 1e-3 off unit length: the result is unit to within an eps
    const xform::rigid<T> x{xt::from_ld<T>(r.unit_quat()) * T(1.001), {1, 2, 3}};
    const xform::twist<T> tau = random_twist<T>(r, 0.3L, 1);
    XT_EXPECT_EPS(T, xt::unit_norm_error(xform::se3::plus_right(x, tau).rotation), 2);
    XT_EXPECT_EPS(T, xt::unit_norm_error(xform::se3::plus_left(x, tau).rotation), 2);
    EXPECT_GT(xt::unit_norm_error((x * xform::se3::exp(tau)).rotation), 5e-4L);  // what plus repairs
    // a long chain of small updates stays unit; the same chain of products drifts
    xform::rigid<T> a, b;
    ld worst = 0;
    for (int i = 0; i < 20000; ++i) {
        const xform::twist<T> step = random_twist<T>(r, 0.05L, 0.01L);
        a = xform::se3::plus(a, step);
        b = b * xform::se3::exp(step);
        worst = std::fmax(worst, xt::unit_norm_error(a.rotation));
    }
    record_measured(std::string("|1 - |q|| over 2e4 plus updates, ") + type_name<T>(), worst / xt::eps<T>());
    record_measured(std::string("|1 - |q|| after 2e4 products without normalize, ") + type_name<T>(), xt::unit_norm_error(b.rotation) / xt::eps<T>());
    XT_EXPECT_EPS(T, worst, 2);  // measured 1.4 float, 1.4 double (normalize: q times 1 / sqrt of the rounded |q|^2)
}

TYPED_TEST(Se3, BetweenIsTheInverseTimesAndComposesBack) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(44);
    worst_case wb, wc, wm, wr;
    for (int i = 0; i < 500; ++i) {
        const xform::rigid<T> a = random_rigid<T>(r), b = random_rigid<T>(r);
        const xform::rigid<T> d = xform::se3::between(a, b);
        const lrigid la = to_ld_unit(a), lb = to_ld_unit(b);
        const ld scale = xt::length(la.t) + xt::length(lb.t);
        wb.add(rigid_err_eps(xt::inverse(la) * lb, d, scale), [&] { return str(i); });
        wc.add(rigid_err_eps(lb, a * d, scale), [&] { return str(i); });
        // minus is the log of between: both within kMinusVsRef of the long double log of a^-1 b, and
        // equal where nothing fuses (to the contraction of the two call sites otherwise)
        const ltwist ref = xt::se3_log_ld(xt::inverse(la) * lb);
        const xform::twist<T> m = xform::se3::minus(b, a), l = xform::se3::log(d);
        wr.add(std::fmax(twist_err_eps(ref, m, scale), twist_err_eps(ref, l, scale)), [&] { return str(i); });
        wm.add(twist_err_eps(xt::to_ld(l), m, scale), [&] { return str(i); });
    }
    // not renormalized (a unit a assumed): a rotation 1e-3 off unit length in b stays so
    const xform::rigid<T> a{xt::from_ld<T>(r.unit_quat()), {1, 2, 3}};
    const xform::rigid<T> b{xt::from_ld<T>(r.unit_quat()) * T(1.001), {4, 5, 6}};
    EXPECT_LE(std::fabs(static_cast<ld>(xform::norm(xform::se3::between(a, b).rotation)) - static_cast<ld>(xform::norm(b.rotation))), 2 * xt::eps<T>());
    EXPECT_GT(std::fabs(static_cast<ld>(xform::norm(b.rotation)) - 1), 5e-4L);
    record_measured(std::string("between(a, b) vs long double a^-1 b, ") + type_name<T>(), wb.err);
    record_measured(std::string("a * between(a, b) vs b, ") + type_name<T>(), wc.err);
    record_measured(std::string("minus(b, a) vs log(between(a, b)), ") + type_name<T>(), wm.err);
    record_measured(std::string("minus(b, a) and log(between(a, b)) vs long double log(a^-1 b), ") + type_name<T>(), wr.err);
    EXPECT_LE(wb.err, 3) << wb.where;    // measured 2.1 float, 2.2 double
    EXPECT_LE(wc.err, 4.5) << wc.where;  // measured 3.7 float, 3.7 double
    // Against long double, relative to max(1, |t_a| + |t_b|, |xi|): between's rounding (3 asserted
    // above) passed through the log (its sensitivity to the transform, relative to that scale, at
    // most 1 for rotation angles below pi), plus the log's own (SE(3) log: 3 asserted in
    // tests/test_lie_accuracy.cpp): 6. Measured 1.65 / 1.91 (GCC -O3 -march=native), 1.73 / 2.31
    // (Clang -O2 -march=x86-64-v3), float / double.
    constexpr ld kMinusVsRef = 6;
    EXPECT_LE(wr.err, kMinusVsRef) << wr.where;
    // The two call sites: bitwise where nothing fuses. Where the compiler contracts, each is within
    // kMinusVsRef of the same reference, so within twice that of each other (implied by the check
    // above; inlining decides the contraction: 0 to 3.7 seen).
    EXPECT_LE(wm.err, xt::kMayFuse ? 2 * kMinusVsRef : 0) << wm.where;
}

// ---- zero, identity, NaN --------------------------------------------------------------------------

TYPED_TEST(Se3, ZeroTwistAndIdentityTransformAreExact) {
    using T = TypeParam;
    const xform::twist<T> zero{};
    const xform::rigid<T> id = xform::se3::exp(zero);
    EXPECT_EQ(id.rotation, xform::quat<T>());
    EXPECT_EQ(id.translation, xform::vec3<T>());
    EXPECT_EQ(xform::se3::log(xform::rigid<T>::identity()), zero);
    EXPECT_EQ(xform::se3::hat(zero), xform::mat4<T>::zero());
    EXPECT_TRUE(same_entries(xform::se3::ad(zero), xform::mat6<T>::zero()));
    xt::rng r(45);
    const xform::rigid<T> x = random_rigid<T>(r);
    const xform::twist<T> xi = random_twist<T>(r, 1, 3);
    EXPECT_EQ(xform::se3::adjoint(xform::rigid<T>::identity(), xi), xi);
    EXPECT_EQ(xform::se3::bracket(xi, zero), zero);
    // x (+) 0 == x (renormalized), x (-) x == 0 to rounding
    const xform::rigid<T> p = xform::se3::plus(x, zero);
    EXPECT_EQ(p.translation, x.translation);
    XT_EXPECT_EPS(T, xt::quat_rotation_distance(to_ld_unit(x).q, p.rotation), 1);
    // relative to |t|: inverse(x) * x leaves the rounding of R^T t
    const ld tn = xt::length(xt::to_ld(x.translation));
    record_measured(std::string("|minus(x, x)| / |t|, ") + type_name<T>(), xt::max_abs_diff(ltwist{}, xform::se3::minus(x, x)) / tn / xt::eps<T>());
    record_measured(std::string("|minus_left(x, x)| / |t|, ") + type_name<T>(), xt::max_abs_diff(ltwist{}, xform::se3::minus_left(x, x)) / tn / xt::eps<T>());
    XT_EXPECT_EPS(T, xt::max_abs_diff(ltwist{}, xform::se3::minus(x, x)) / tn, 1.5);       // measured 0.4 float, 0.9 double
    XT_EXPECT_EPS(T, xt::max_abs_diff(ltwist{}, xform::se3::minus_left(x, x)) / tn, 3.5);  // measured 2.7 float, 3.0 double
}

TYPED_TEST(Se3, NanInGivesNanOut) {
    using T = TypeParam;
    const T n = nan_v<T>();
    const xform::twist<T> nan_rho{{n, 0, 0}, {T(0.1), T(0.2), T(0.3)}}, nan_phi{{1, 2, 3}, {0, n, 0}};
    for (const xform::twist<T>& xi : {nan_rho, nan_phi}) {
        const xform::rigid<T> x = xform::se3::exp(xi);
        EXPECT_TRUE(xt::any_nan(x.translation)) << str6(xi);
        for (const jac j : kAllJacobians) EXPECT_TRUE(any_nan(library_jacobian(j, xi))) << name(j) << " " << str6(xi);
        EXPECT_TRUE(any_nan(xform::se3::ad(xi)));
    }
    // NaN in phi: the rotation is NaN too, and every Jacobian entry (all depend on phi)
    EXPECT_TRUE(xt::any_nan(xform::se3::exp(nan_phi).rotation));
    for (const jac j : kAllJacobians) {
        const xform::mat6<T> m = library_jacobian(j, nan_phi);
        for (int r = 0; r < 6; ++r)
            for (int c = 0; c < 6; ++c)
                if (r < 3 || c >= 3) {
                    EXPECT_TRUE(std::isnan(m.at(r, c))) << name(j) << " " << r << ", " << c;
                }
    }
    // log: NaN in the rotation or the translation
    const xform::rigid<T> nan_q{xform::quat<T>::from_xyzw(n, 0, 0, 1), {1, 2, 3}};
    const xform::rigid<T> nan_t{xform::normalize(xform::quat<T>::from_xyzw(1, 2, 3, 4)), {1, n, 3}};
    EXPECT_TRUE(xt::any_nan(xform::se3::log(nan_q).angular));
    EXPECT_TRUE(xt::any_nan(xform::se3::log(nan_q).linear));
    EXPECT_TRUE(xt::any_nan(xform::se3::log(nan_t).linear));
    EXPECT_FALSE(xt::any_nan(xform::se3::log(nan_t).angular));
    EXPECT_TRUE(any_nan(xform::se3::adjoint(nan_q)));
    EXPECT_TRUE(any_nan(xform::se3::adjoint(nan_t)));
    EXPECT_TRUE(any_nan(xform::se3::adjoint(nan_t, xform::twist<T>{{1, 0, 0}, {0, 1, 0}})));
    EXPECT_TRUE(xt::any_nan(xform::se3::plus(nan_t, xform::twist<T>{}).translation));
    EXPECT_TRUE(any_nan(xform::se3::minus(nan_q, xform::rigid<T>{})));
}

// ---- float se3::exp for |phi| <= 6.32: one rounding from double --------------------------------

TEST(Se3ExpFloat, TranslationIsTheExactJlRhoRoundedOnceAndTheRotationIsSo3Exp) {
    // For float phi with |phi|^2 <= 40, se3::exp computes J_l(phi) rho = rho + A phi x rho +
    // B phi x (phi x rho) in double (A = 2 k^2, B = (t - sin t)/t^3: so3.hpp's polynomial path),
    // each component rounded once, and the rotation by quat_from_rotation_vector's own path. The
    // claim: each translation component within half an ulp of the long double J_l(phi) rho of the
    // float inputs, beyond a slack of 5e-15 (|rho_i| + |phi| |rho| + |phi|^2 |rho|) (the
    // coefficients' errors and the double roundings of the cross products); the rotation bitwise
    // so3::exp(phi).
    SCOPED_TRACE(xt::seed_trace());
    xt::rng rng(45);
    const std::vector<xform::vec3f> phis = xt::small_rotation_vectors(rng);
    xt::worst_case w;
    std::size_t i = 0;
    for (const xform::vec3f& phi : phis) {
        const std::size_t m = i++ % 3;
        const ld scale = m == 0 ? 1e-3L : (m == 1 ? 10.0L : 1e6L);
        const xform::vec3f rho = xt::from_ld<float>(rng.unit_vector() * rng.uniform(0, scale));
        const xform::rigid<float> x = xform::se3::exp(xform::twist<float>{rho, phi});
        const xform::quat<float> q = xform::so3::exp(phi);
        ASSERT_EQ(std::memcmp(&x.rotation, &q, sizeof q), 0) << xt::str(phi);
        const lvec3 p = xt::to_ld(phi), r = xt::to_ld(rho);
        const lvec3 ref = xt::so3_left_jacobian_ld(p) * r;
        const ld np = length(p), nr = length(r);
        const ld rc[3] = {r.x, r.y, r.z}, refc[3] = {ref.x, ref.y, ref.z};
        const float got[3] = {x.translation.x, x.translation.y, x.translation.z};
        for (int j = 0; j < 3; ++j)
            w.add(xt::rounded_once_error(got[j], refc[j], 5e-15L * (std::fabs(rc[j]) + np * nr + np * np * nr)),
                  [&] { return xt::str(phi) + " rho " + xt::str(rho); });
    }
    xt::record_measured("se3::exp<float> translation, |phi|^2 <= 40: ulps beyond the polynomial slack (" + w.where + ")", w.err);
    EXPECT_LE(w.err, 0.5L) << w.where;
}

} // namespace
