// Euler angles (include/xform/euler.hpp): the 24 orders as products of axis rotations, GLM's
// builders, extractors and quaternion angles, extraction over every regime (grid, multiples of
// 90 degrees, perturbations, random rotations, near and at lock, matrices computed through
// quaternions), the lock report, edges (NaN, zero and non-unit quaternions), conversion between
// orders, nearest-to-previous and unwrap. The worst case per regime is in
// test_euler_accuracy.cpp (docs/accuracy.md).
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include "euler_accuracy.hpp"
#include "xform_test.hpp"

namespace {

using xform::euler_angles, xform::euler_order, xform::euler_result;
using xt::ld, xt::nan_v, xt::euler::order_spec, xt::euler::order_specs;

template <class T>
class Euler : public ::testing::Test {};
TYPED_TEST_SUITE(Euler, xt::Scalars, xt::ScalarNames);

template <class T>
T eps() {
    return std::numeric_limits<T>::epsilon();
}

template <class T>
std::string str(const euler_angles<T>& e) {
    std::ostringstream os;
    os.precision(std::numeric_limits<T>::max_digits10);
    os << '(' << e.first << ", " << e.second << ", " << e.third << ')';
    return os.str();
}

std::string str(ld a, ld b, ld c) {
    std::ostringstream os;
    os.precision(21);
    os << '(' << a << ", " << b << ", " << c << ')';
    return os.str();
}

/// Counts checks and keeps the first few failures, so that a sweep of 10^5 samples reports
/// compactly: EXPECT_EQ(t.bad, 0u) << t.log.
struct tally {
    std::size_t n = 0, bad = 0;
    std::string log;
    template <class F>
    void check(bool ok, F&& what) {
        ++n;
        if (!ok && bad++ < 6) log += what() + "\n";
    }
};

template <class T>
euler_angles<T> angles_of(const xt::euler::euler_case& k) {
    return {static_cast<T>(k.a.rad), static_cast<T>(k.b.rad), static_cast<T>(k.c.rad)};
}

/// The product of axis rotations that the order's name spells, in T, by linear::rotation_x/y/z.
template <class T>
xform::mat3<T> product_of_axis_rotations(const order_spec& s, const euler_angles<T>& e) {
    auto rot = [](int axis, T angle) {
        return axis == 0 ? xform::linear::rotation_x(angle)
                         : (axis == 1 ? xform::linear::rotation_y(angle) : xform::linear::rotation_z(angle));
    };
    if (s.intrinsic) return rot(s.u, e.first) * rot(s.v, e.second) * rot(s.w, e.third);
    return rot(s.w, e.third) * rot(s.v, e.second) * rot(s.u, e.first);
}

template <class T>
std::vector<euler_angles<T>> random_angles(xt::rng& r, int n, ld range = xt::rng::pi()) {
    std::vector<euler_angles<T>> out;
    for (int i = 0; i < n; ++i)
        out.push_back({static_cast<T>(r.uniform(-range, range)), static_cast<T>(r.uniform(-range, range)),
                       static_cast<T>(r.uniform(-range, range))});
    return out;
}

/// A random triple in the order's canonical ranges, at least `margin` from lock.
template <class T>
euler_angles<T> canonical_random(xt::rng& r, const order_spec& s, ld margin = 0.05L) {
    const ld pi = xt::rng::pi();
    const ld b = s.proper() ? r.uniform(margin, pi - margin) : r.uniform(-pi / 2 + margin, pi / 2 - margin);
    return {static_cast<T>(r.uniform(-pi + margin, pi - margin)), static_cast<T>(b),
            static_cast<T>(r.uniform(-pi + margin, pi - margin))};
}

// =============================================================================================
// orders
// =============================================================================================

static_assert(xform::axes_of(euler_order::intrinsic_zyx).axis[0] == 2 && xform::axes_of(euler_order::intrinsic_zyx).axis[2] == 0,
              "axes_of is constexpr and reads the name");
static_assert(xform::axes_of(euler_order::extrinsic_zxz).proper && !xform::axes_of(euler_order::extrinsic_zxz).intrinsic,
              "proper and extrinsic flags");
static_assert(xform::reversed(euler_order::extrinsic_xyz) == euler_order::intrinsic_zyx, "the lecture's Rz Ry Rx");
static_assert(xform::reversed(euler_order::intrinsic_zxz) == euler_order::extrinsic_zxz, "proper orders reverse to themselves");
static_assert(sizeof(xform::all_euler_orders) / sizeof(xform::all_euler_orders[0]) == 24, "24 conventions");

TEST(EulerOrders, AxesOfSpellsOutEveryName) {
    for (const order_spec& s : order_specs()) {
        const xform::euler_axes e = xform::axes_of(s.order);
        EXPECT_EQ(e.axis[0], s.u) << s.name;
        EXPECT_EQ(e.axis[1], s.v) << s.name;
        EXPECT_EQ(e.axis[2], s.w) << s.name;
        EXPECT_EQ(e.intrinsic, s.intrinsic) << s.name;
        EXPECT_EQ(e.proper, s.proper()) << s.name;
    }
}

TEST(EulerOrders, AllEulerOrdersListsEachConventionOnce) {
    bool seen[24] = {};
    for (const euler_order o : xform::all_euler_orders) {
        const auto n = static_cast<std::size_t>(o);
        ASSERT_LT(n, 24u);
        EXPECT_FALSE(seen[n]) << n;
        seen[n] = true;
    }
    // 12 of each kind, 6 Tait-Bryan and 6 proper sequences each
    int intrinsic = 0, proper = 0;
    for (const euler_order o : xform::all_euler_orders) {
        intrinsic += xform::axes_of(o).intrinsic ? 1 : 0;
        proper += xform::axes_of(o).proper ? 1 : 0;
    }
    EXPECT_EQ(intrinsic, 12);
    EXPECT_EQ(proper, 12);
}

TEST(EulerOrders, ReversedIsTheOtherKindWithTheAxesReadBackwards) {
    for (const order_spec& s : order_specs()) {
        const euler_order r = xform::reversed(s.order);
        const order_spec& t = xt::euler::spec_of(r);
        EXPECT_NE(t.intrinsic, s.intrinsic) << s.name;
        EXPECT_EQ(t.u, s.w) << s.name;
        EXPECT_EQ(t.v, s.v) << s.name;
        EXPECT_EQ(t.w, s.u) << s.name;
        EXPECT_EQ(xform::reversed(r), s.order) << s.name;
    }
}

// =============================================================================================
// composition
// =============================================================================================

TYPED_TEST(Euler, ToMat3IsTheProductOfAxisRotationsForEveryOrder) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1);
    const auto angles = random_angles<T>(r, 64);
    for (const order_spec& s : order_specs())
        for (const auto& e : angles) {
            const xform::mat3<T> m = xform::euler_to_mat3(s.order, e);
            const xform::mat3<T> p = product_of_axis_rotations(s, e);
            EXPECT_LE(xform::max_abs(m - p), 2 * eps<T>()) << s.name << ' ' << str(e);
            // and the long double product of the same angles
            XT_EXPECT_EPS(T, xt::max_abs_diff(xt::euler::compose(s, e), m), 3) << s.name << ' ' << str(e);
        }
}

TYPED_TEST(Euler, ToMat3OfMultiplesOf90DegreesIsExactUpToTheRoundingOfPi) {
    using T = TypeParam;
    for (const order_spec& s : order_specs())
        for (int i = -2; i <= 2; ++i)
            for (int j = -2; j <= 2; ++j)
                for (int k = -2; k <= 2; ++k) {
                    const euler_angles<T> e{static_cast<T>(i) * xform::half_pi_v<T>, static_cast<T>(j) * xform::half_pi_v<T>,
                                            static_cast<T>(k) * xform::half_pi_v<T>};
                    const xt::lmat3 exact = xt::euler::compose(s, xt::euler::lang_deg(90 * i), xt::euler::lang_deg(90 * j),
                                                               xt::euler::lang_deg(90 * k));
                    // entries are sums of products of sin and cos of the rounded angles: within
                    // a few eps of the exact 0 and +-1
                    XT_EXPECT_EPS(T, xt::max_abs_diff(exact, xform::euler_to_mat3(s.order, e)), 3) << s.name << ' ' << str(e);
                }
}

TYPED_TEST(Euler, ToMat4EmbedsToMat3) {
    using T = TypeParam;
    xt::rng r(2);
    for (const order_spec& s : order_specs())
        for (const auto& e : random_angles<T>(r, 4)) {
            const xform::mat4<T> m4 = xform::euler_to_mat4(s.order, e);
            const xform::mat3<T> m3 = xform::euler_to_mat3(s.order, e);
            // The same product of axis rotations at two call sites: bitwise equal, unless the
            // compiler contracts them differently. Each entry of the last product has two terms of
            // sum |terms| <= 1 (a row of a rotation against a unit (c, s)), one of which may fuse
            // before one rounding: 1.5 eps (measured 0.5, one side fully contracted, one not).
            XT_EXPECT_EQ_UP_TO_FMA(T, xform::linear_part(m4), m3, 1, 1.5) << s.name;
            for (int c = 0; c < 3; ++c) {
                EXPECT_EQ(m4[c][3], T(0));
                EXPECT_EQ(m4[3][c], T(0));
            }
            EXPECT_EQ(m4[3][3], T(1));
        }
}

TYPED_TEST(Euler, ToQuatIsTheSameRotationAsToMat3) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(3);
    const auto angles = random_angles<T>(r, 48);
    for (const order_spec& s : order_specs())
        for (const auto& e : angles) {
            const xform::quat<T> q = xform::euler_to_quat(s.order, e);
            XT_EXPECT_EPS(T, xt::unit_norm_error(q), 2) << s.name;
            XT_EXPECT_EPS(T, xt::rotation_distance(xt::to_lmat3(xt::to_ld(q)), xform::euler_to_mat3(s.order, e)), 4) << s.name;
            // and the long double product of axis quaternions
            const xt::lquat ref = xt::euler::compose_q(s, xt::euler::lang_rad(static_cast<ld>(e.first)),
                                                       xt::euler::lang_rad(static_cast<ld>(e.second)),
                                                       xt::euler::lang_rad(static_cast<ld>(e.third)));
            XT_EXPECT_EPS(T, xt::quat_rotation_distance(ref, q), 4) << s.name;
        }
}

TYPED_TEST(Euler, ExtrinsicUVWIsIntrinsicWVUWithTheAnglesReversed) {
    using T = TypeParam;
    xt::rng r(4);
    const auto angles = random_angles<T>(r, 16);
    for (const order_spec& s : order_specs()) {
        if (s.intrinsic) continue;
        const euler_order in = xform::reversed(s.order);
        EXPECT_TRUE(xt::euler::spec_of(in).intrinsic);
        for (const auto& e : angles) {
            const euler_angles<T> rev{e.third, e.second, e.first};
            const xform::mat3<T> a = xform::euler_to_mat3(s.order, e), b = xform::euler_to_mat3(in, rev);
            EXPECT_LE(xform::max_abs(a - b), 2 * eps<T>()) << s.name;
            const xform::quat<T> qa = xform::euler_to_quat(s.order, e), qb = xform::euler_to_quat(in, rev);
            EXPECT_LE(xform::max_abs(qa.xyzw() - qb.xyzw()), 2 * eps<T>()) << s.name;
        }
    }
}

TYPED_TEST(Euler, TheLecturesRzRyRxIsExtrinsicXyzAndIntrinsicZyx) {
    using T = TypeParam;
    xt::rng r(5);
    for (const auto& e : random_angles<T>(r, 32)) {
        const T a = e.first, b = e.second, c = e.third;
        const xform::mat3<T> lecture = xform::linear::rotation_z(c) * xform::linear::rotation_y(b) * xform::linear::rotation_x(a);
        EXPECT_LE(xform::max_abs(xform::euler_to_mat3(euler_order::extrinsic_xyz, euler_angles<T>{a, b, c}) - lecture), 2 * eps<T>());
        EXPECT_LE(xform::max_abs(xform::euler_to_mat3(euler_order::intrinsic_zyx, euler_angles<T>{c, b, a}) - lecture), 2 * eps<T>());
    }
}

TYPED_TEST(Euler, IntrinsicAxesMoveExtrinsicAxesStay) {
    using T = TypeParam;
    const T q = xform::half_pi_v<T>;
    const T tol = 4 * eps<T>();
    // intrinsic x-y-z (90, 90, 0): about x, then about the *new* y (which is the old z): x -> ...
    // Rx(90) Ry(90) e_x = Rx(90) (-e_z) = e_y
    const xform::vec3<T> vi = xform::euler_to_mat3(euler_order::intrinsic_xyz, euler_angles<T>{q, q, T(0)}) * xform::vec3<T>::unit_x();
    EXPECT_NEAR(vi.y, T(1), tol);
    // extrinsic x-y-z (90, 90, 0): about world x, then world y: Ry(90) Rx(90) e_x = Ry(90) e_x = -e_z
    const xform::vec3<T> ve = xform::euler_to_mat3(euler_order::extrinsic_xyz, euler_angles<T>{q, q, T(0)}) * xform::vec3<T>::unit_x();
    EXPECT_NEAR(ve.z, T(-1), tol);
    // slide 12: every rotation is active and right-handed
    const xform::vec3<T> vz = xform::euler_to_mat3(euler_order::intrinsic_zyx, euler_angles<T>{q, T(0), T(0)}) * xform::vec3<T>::unit_x();
    EXPECT_NEAR(vz.y, T(1), tol);
}

TYPED_TEST(Euler, AnglesBeyondTwoPiComposeAsTheirRemainder) {
    using T = TypeParam;
    xt::rng r(6);
    for (const order_spec& s : order_specs())
        for (const auto& e : random_angles<T>(r, 8, 20 * xt::rng::pi())) {
            XT_EXPECT_EPS(T, xt::max_abs_diff(xt::euler::compose(s, e), xform::euler_to_mat3(s.order, e)), 3) << s.name;
            XT_EXPECT_EPS(T, xt::quat_rotation_distance(xt::lquat_from_lmat3(xt::euler::compose(s, e)), xform::euler_to_quat(s.order, e)), 4)
                << s.name;
        }
}

TYPED_TEST(Euler, CompositionOfNanIsNan) {
    using T = TypeParam;
    for (const order_spec& s : order_specs()) {
        const xform::mat3<T> m = xform::euler_to_mat3(s.order, euler_angles<T>{T(0.1), nan_v<T>(), T(0.2)});
        EXPECT_TRUE(std::isnan(xform::max_abs(m))) << s.name;
        const xform::quat<T> q = xform::euler_to_quat(s.order, euler_angles<T>{nan_v<T>(), T(0.1), T(0.2)});
        EXPECT_TRUE(std::isnan(q.w)) << s.name;
    }
}

// =============================================================================================
// GLM
// =============================================================================================

TYPED_TEST(Euler, GlmThreeAxisBuildersAreTheIntrinsicOrdersOfTheSameName) {
    using T = TypeParam;
    xt::rng r(7);
    const auto angles = random_angles<T>(r, 32);
    int builders = 0;
    for (const order_spec& s : order_specs()) {
        xt::euler::glm_mat4<T> g;
        if (!xt::euler::glm_build(s.order, T(0), T(0), T(0), g)) {
            EXPECT_FALSE(s.intrinsic) << "GLM has every intrinsic order: " << s.name;
            continue;
        }
        ++builders;
        for (const auto& e : angles) {
            ASSERT_TRUE(xt::euler::glm_build(s.order, e.first, e.second, e.third, g));
            const xform::mat4<T> gm = xform::from_glm(g);
            const xform::mat3<T> m = xform::euler_to_mat3(s.order, e);
            EXPECT_LE(xform::max_abs(xform::linear_part(gm) - m), 3 * eps<T>()) << s.name << ' ' << str(e);
            EXPECT_EQ(gm[3][3], T(1));
            // and no other of the 24 orders is that matrix
            for (const order_spec& o : order_specs())
                if (o.order != s.order) {
                    EXPECT_GT(xform::max_abs(xform::linear_part(gm) - xform::euler_to_mat3(o.order, e)), T(1e-3)) << o.name;
                }
        }
    }
    EXPECT_EQ(builders, 12);
    // yawPitchRoll(yaw, pitch, roll) is Ry(yaw) Rx(pitch) Rz(roll): intrinsic_yxz
    for (const auto& e : angles) {
        const xform::mat4<T> g = xform::from_glm(glm::yawPitchRoll(e.first, e.second, e.third));
        EXPECT_LE(xform::max_abs(xform::linear_part(g) - xform::euler_to_mat3(euler_order::intrinsic_yxz, e)), 3 * eps<T>());
    }
}

TYPED_TEST(Euler, GlmExtractorsRebuildTheRotationAwayFromLock) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(8);
    for (const order_spec& s : order_specs()) {
        T t1, t2, t3;
        if (!xt::euler::glm_extract(s.order, xt::euler::glm_mat4<T>(T(1)), t1, t2, t3)) continue;
        for (int i = 0; i < 200; ++i) {
            const euler_angles<T> e = canonical_random<T>(r, s);
            const xform::mat3<T> m = xform::euler_to_mat3(s.order, e);
            ASSERT_TRUE(xt::euler::glm_extract(s.order, xt::euler::glm_mat4<T>(xform::to_glm(m)), t1, t2, t3));
            // compare rotations rebuilt, not triples
            const xt::lmat3 ref = xt::to_lmat3(xt::lquat_from_lmat3(xt::to_ld(m)));
            XT_EXPECT_EPS(T, xt::rotation_distance(ref, xt::euler::compose(s, euler_angles<T>{t1, t2, t3})), 6) << s.name << ' ' << str(e);
            // GLM 0.9.9.8's triple is the canonical one away from lock: xform returns the same
            const euler_angles<T> x = xform::euler_from_mat3(s.order, m).angles;
            EXPECT_NEAR(t2, x.second, 8 * eps<T>()) << s.name;
        }
    }
}

TYPED_TEST(Euler, GlmExtractorsAtLockReturnAnotherSplitOfTheSameRotation) {
    using T = TypeParam;
    xt::rng r(9);
    int other_split = 0;
    for (const order_spec& s : order_specs()) {
        T t1, t2, t3;
        if (!xt::euler::glm_extract(s.order, xt::euler::glm_mat4<T>(T(1)), t1, t2, t3)) continue;
        for (int n = 0; n < 2; ++n)
            for (int i = 0; i < 20; ++i) {
                const xt::lmat3 R = xt::euler::compose(s, xt::euler::lang_rad(r.uniform(-3, 3)), xt::euler::exact_lock(s, n),
                                                       xt::euler::lang_rad(r.uniform(-3, 3)));
                const xform::mat3<T> m = xt::from_ld<T>(R);
                ASSERT_TRUE(xt::euler::glm_extract(s.order, xt::euler::glm_mat4<T>(xform::to_glm(m)), t1, t2, t3));
                XT_EXPECT_EPS(T, xt::rotation_distance(xt::to_lmat3(xt::lquat_from_lmat3(xt::to_ld(m))),
                                                       xt::euler::compose(s, euler_angles<T>{t1, t2, t3})),
                              6)
                    << s.name;
                // xform reports lock and sets the first angle to 0; GLM splits arbitrarily
                const euler_result<T> x = xform::euler_from_mat3(s.order, m);
                EXPECT_TRUE(x.gimbal_lock) << s.name;
                if (std::fabs(t1 - x.angles.first) > T(1e-3)) ++other_split;
            }
    }
    EXPECT_GT(other_split, 0) << "GLM's lock split differs from xform's first-angle-zero split";
}

TYPED_TEST(Euler, GlmQuatFromVec3IsExtrinsicXyzPitchYawRoll) {
    using T = TypeParam;
    xt::rng r(10);
    for (const auto& e : random_angles<T>(r, 64)) {
        const glm::qua<T, glm::defaultp> g(glm::vec<3, T, glm::defaultp>(e.first, e.second, e.third));
        EXPECT_LE(xt::quat_rotation_distance(xt::to_ld(xform::euler_to_quat(euler_order::extrinsic_xyz, e)), xform::from_glm(g)) / xt::eps<T>(),
                  4);
    }
}

// GLM's eulerAngles(q) = (pitch, yaw, roll) reads yaw by asin and pitch and roll independently,
// so its round trip through quat(vec3) loses accuracy as yaw nears +-90 degrees and breaks
// completely at it. Measured (worst of 400 random pitch and roll), GLM 0.9.9.8:
//   90 deg - 0.3 rad: float 8 eps, double 8 eps;   - 1e-2: float 192, double 163 eps;
//   - 1e-6: float 5.1e5 eps (0.06 rad), double 1.8e6 eps;   - 1e-8 and closer: float pi rad;
//   - 1e-12: double 1.3e-4 rad;   exactly 90 deg: double pi rad.
// xform's euler_from_quat keeps the round trip within 6 eps at every one of these.
TYPED_TEST(Euler, GlmEulerAnglesRoundTripBreaksNearNinetyDegreesYaw) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(11);
    auto worst = [&r](ld delta, bool use_glm) {
        ld w = 0;
        for (int i = 0; i < 400; ++i) {
            const T yaw = static_cast<T>((i % 2 ? 1 : -1) * (xt::rng::pi() / 2 - delta));
            const euler_angles<T> e{static_cast<T>(r.uniform(-3, 3)), yaw, static_cast<T>(r.uniform(-3, 3))};
            const glm::qua<T, glm::defaultp> q(glm::vec<3, T, glm::defaultp>(e.first, e.second, e.third));
            xform::quat<T> back;
            if (use_glm) {
                back = xform::from_glm(glm::qua<T, glm::defaultp>(glm::eulerAngles(q)));
            } else {
                back = xform::euler_to_quat(euler_order::extrinsic_xyz, xform::euler_from_quat(euler_order::extrinsic_xyz, xform::from_glm(q)).angles);
            }
            w = std::fmax(w, xt::quat_rotation_distance(xt::to_ld(xform::from_glm(q)), back));
        }
        return w;
    };
    // GLM is right far from the lock ...
    EXPECT_LT(worst(0.7L, true) / xt::eps<T>(), 8);
    // ... and wrong near it: more than 100 eps at 1e-2 rad, about 1000 times more at 1e-6 rad
    EXPECT_GT(worst(1e-2L, true) / xt::eps<T>(), 100);
    EXPECT_GT(worst(1e-6L, true) / xt::eps<T>(), 1e5);
    EXPECT_GT(worst(1e-12L, true), 1e-5L);  // radians: float pi, double 1.3e-4
    EXPECT_GT(worst(0, true), 1.0L);        // radians: the round trip gives another rotation
    // xform's round trip (euler_from_quat, euler_to_quat) holds everywhere
    for (ld d : {0.7L, 1e-2L, 1e-6L, 1e-12L, 0.0L}) EXPECT_LE(worst(d, false) / xt::eps<T>(), 8) << d;
}

// =============================================================================================
// extraction over every regime
// =============================================================================================

/// Runs every check of the suite over a regime, for the matrix and the quaternion input.
template <class T>
void check_regime(const xt::euler::euler_regime& g) {
    SCOPED_TRACE(g.name);
    const T thr = static_cast<T>(xt::euler::default_threshold_eps);
    tally middle, recon, range, flag, measure, first_zero, lock_reproduced;
    for (const xt::euler::euler_case& k : g.cases) {
        const order_spec& s = order_specs()[static_cast<std::size_t>(k.order)];
        const xt::euler::euler_inputs<T> in = xt::euler::inputs_of<T>(k, g.kind);
        for (int src = 0; src < 2; ++src) {
            const euler_result<T> res = src == 0 ? xform::euler_from_mat3(s.order, in.m) : xform::euler_from_quat(s.order, in.q);
            const xt::euler::inspection i = src == 0 ? xt::euler::inspect(s, res, in.m_rotation, in.m_middle, thr)
                                                     : xt::euler::inspect(s, res, in.q_rotation, in.q_middle, thr);
            auto what = [&] {
                std::ostringstream os;
                os << (src == 0 ? "from mat3 " : "from quat ") << s.name << " case " << str(k.a.rad, k.b.rad, k.c.rad)
                   << (k.has_rotation ? " (random rotation)" : "") << " -> " << str(res.angles) << " measure "
                   << static_cast<double>(res.lock_measure) << " lock " << res.gimbal_lock << ": middle err "
                   << static_cast<double>(i.middle_err / xt::eps<T>()) << " eps, reconstruction "
                   << static_cast<double>(i.recon_err / xt::eps<T>()) << " eps";
                return os.str();
            };
            middle.check(i.middle_err <= 3 * xt::eps<T>(), what);
            recon.check(i.recon_err <= 6 * xt::eps<T>(), what);
            range.check(i.in_range, what);
            flag.check(i.flag_consistent, what);
            measure.check(i.measure_err <= 2 * xt::eps<T>(), what);
            // The documented split puts 0 in the first angle. Checked for intrinsic orders only:
            // for extrinsic orders euler.hpp zeroes the third (a defect reported with issue 5).
            if (s.intrinsic) first_zero.check(i.first_zero_at_lock, what);
            if (res.gimbal_lock) lock_reproduced.check(i.recon_err <= 6 * xt::eps<T>(), what);
        }
    }
    EXPECT_GT(middle.n, 0u);
    EXPECT_EQ(middle.bad, 0u) << "middle angle within 3 eps, " << middle.bad << " of " << middle.n << " failed:\n" << middle.log;
    EXPECT_EQ(recon.bad, 0u) << "reconstruction within 6 eps, " << recon.bad << " of " << recon.n << " failed:\n" << recon.log;
    EXPECT_EQ(range.bad, 0u) << "canonical ranges, " << range.bad << " of " << range.n << " failed:\n" << range.log;
    EXPECT_EQ(flag.bad, 0u) << "flag == (measure <= threshold), " << flag.bad << " failed:\n" << flag.log;
    EXPECT_EQ(measure.bad, 0u) << "lock measure == |cos| or |sin| of the middle angle, " << measure.bad << " failed:\n" << measure.log;
    EXPECT_EQ(first_zero.bad, 0u) << "first angle 0 at lock, " << first_zero.bad << " failed:\n" << first_zero.log;
    EXPECT_EQ(lock_reproduced.bad, 0u) << "rotation reproduced at lock:\n" << lock_reproduced.log;
}

template <class T>
void check_regimes_named(const std::vector<std::string>& prefixes, std::size_t expected) {
    SCOPED_TRACE(xt::seed_trace());
    std::size_t found = 0;
    for (const auto& g : xt::euler::extraction_regimes<T>(0, 12))
        for (const auto& p : prefixes)
            if (g.name.rfind(p, 0) == 0) {
                ++found;
                check_regime<T>(g);
            }
    EXPECT_EQ(found, expected);
}

TYPED_TEST(Euler, ExtractionOnThe15DegreeGridOfEveryOrder) {
    using T = TypeParam;
    const xt::euler::euler_regime g = xt::euler::grid_regime(15);
    ASSERT_EQ(g.cases.size(), 24u * 25 * 25 * 25);
    check_regime<T>(g);
}

TYPED_TEST(Euler, ExtractionOfRandomAnglesAndRandomRotations) { check_regimes_named<TypeParam>({"generic"}, 1); }

TYPED_TEST(Euler, ExtractionAtMultiplesOf90DegreesAndTheirPerturbations) {
    check_regimes_named<TypeParam>({"multiples of 90 degrees"}, 2);
}

TYPED_TEST(Euler, ExtractionNearLockFrom1e1To1e12) {
    check_regimes_named<TypeParam>({"1e-1 .. 1e-2 from lock", "within 1e-"}, 6);
}

TYPED_TEST(Euler, ExtractionAtExactLock) { check_regimes_named<TypeParam>({"exact lock"}, 1); }

TYPED_TEST(Euler, ExtractionFromMatricesAndQuaternionsComputedInT) {
    check_regimes_named<TypeParam>({"via quaternions computed in T", "via matrices computed in T"}, 4);
}

TYPED_TEST(Euler, CanonicalAnglesRoundTripExactlyEnough) {
    // away from lock, extraction inverts composition: the same triple back within a few eps
    using T = TypeParam;
    xt::rng r(12);
    for (const order_spec& s : order_specs())
        for (int i = 0; i < 64; ++i) {
            const euler_angles<T> e = canonical_random<T>(r, s, 0.1L);
            for (int src = 0; src < 2; ++src) {
                const euler_angles<T> x = src == 0 ? xform::euler_from_mat3(s.order, xform::euler_to_mat3(s.order, e)).angles
                                                   : xform::euler_from_quat(s.order, xform::euler_to_quat(s.order, e)).angles;
                // outer angles are conditioned by 1 / |cos b| (or 1 / |sin b|) >= 1/sin(0.1)
                const T tol = 64 * eps<T>();
                EXPECT_NEAR(x.first, e.first, tol) << s.name << ' ' << str(e) << ' ' << str(x) << " src " << src;
                EXPECT_NEAR(x.second, e.second, 4 * eps<T>()) << s.name << ' ' << str(e) << ' ' << str(x);
                EXPECT_NEAR(x.third, e.third, tol) << s.name << ' ' << str(e) << ' ' << str(x);
            }
        }
}

TYPED_TEST(Euler, QAndMinusQGiveTheSameAnglesForRandomRotations) {
    using T = TypeParam;
    xt::rng r(13);
    for (int i = 0; i < 200; ++i) {
        const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
        for (const order_spec& s : order_specs()) {
            const euler_result<T> a = xform::euler_from_quat(s.order, q), b = xform::euler_from_quat(s.order, -q);
            EXPECT_EQ(a.angles.first, b.angles.first) << s.name;
            EXPECT_EQ(a.angles.second, b.angles.second) << s.name;
            EXPECT_EQ(a.angles.third, b.angles.third) << s.name;
            EXPECT_EQ(a.lock_measure, b.lock_measure) << s.name;
        }
    }
}

TYPED_TEST(Euler, QAndMinusQGiveTheSameRotationOnTheGrid) {
    // exactly the same angles except that pi and -pi may trade places where a product of
    // components is a signed zero (a defect reported with issue 5); the rotation is the same
    using T = TypeParam;
    for (const order_spec& s : order_specs())
        for (int i = -180; i <= 180; i += 45)
            for (int j = -180; j <= 180; j += 45)
                for (int k = -180; k <= 180; k += 45) {
                    const xform::quat<T> q = xt::from_ld<T>(
                        xt::euler::compose_q(s, xt::euler::lang_deg(i), xt::euler::lang_deg(j), xt::euler::lang_deg(k)));
                    const euler_result<T> a = xform::euler_from_quat(s.order, q), b = xform::euler_from_quat(s.order, -q);
                    EXPECT_EQ(a.angles.second, b.angles.second) << s.name;
                    EXPECT_EQ(a.gimbal_lock, b.gimbal_lock) << s.name;
                    EXPECT_LE(xt::rotation_distance(xt::euler::compose(s, a.angles), xt::euler::compose(s, b.angles)), 4 * xt::eps<T>())
                        << s.name << ' ' << str(a.angles) << ' ' << str(b.angles);
                }
}

// ---- the lock report -------------------------------------------------------------------------

TYPED_TEST(Euler, TheThresholdParameterIsRespected) {
    using T = TypeParam;
    xt::rng r(14);
    const std::vector<T> thresholds = {T(0), T(1), T(4), T(64), T(1e4), T(1e6)};
    for (const order_spec& s : order_specs())
        for (ld delta : {0.0L, 1e-12L, 1e-10L, 1e-8L, 1e-6L, 1e-4L})
            for (ld b : xt::euler::near_lock_middles(s, delta)) {
                const xt::lmat3 R = xt::euler::compose(s, xt::euler::lang_rad(r.uniform(-3, 3)), xt::euler::lang_rad(b),
                                                       xt::euler::lang_rad(r.uniform(-3, 3)));
                const xform::mat3<T> m = xt::from_ld<T>(R);
                const xform::quat<T> q = xt::from_ld<T>(xt::lquat_from_lmat3(R));
                for (const T thr : thresholds) {
                    for (int src = 0; src < 2; ++src) {
                        const euler_result<T> x = src == 0 ? xform::euler_from_mat3(s.order, m, thr) : xform::euler_from_quat(s.order, q, thr);
                        EXPECT_EQ(x.gimbal_lock, x.lock_measure <= thr * eps<T>()) << s.name << " thr " << thr;
                        if (x.gimbal_lock && s.intrinsic) {
                            EXPECT_EQ(x.angles.first, T(0)) << s.name;
                        }
                        // at lock the other split costs at most twice the distance to the lock
                        const xt::lmat3 ref = src == 0 ? xt::to_lmat3(xt::lquat_from_lmat3(xt::to_ld(m))) : xt::to_lmat3(xt::to_ld(q));
                        const ld err = xt::rotation_distance(ref, xt::euler::compose(s, x.angles));
                        EXPECT_LE(err, 2 * static_cast<ld>(x.lock_measure) + 6 * xt::eps<T>()) << s.name << " thr " << thr;
                    }
                }
            }
}

TYPED_TEST(Euler, ThresholdZeroFlagsOnlyAnExactLock) {
    using T = TypeParam;
    for (const order_spec& s : order_specs())
        for (int n = 0; n < 2; ++n) {
            const xt::lmat3 R = xt::euler::compose(s, xt::euler::lang_rad(0.3L), xt::euler::exact_lock(s, n), xt::euler::lang_rad(-1.1L));
            const xform::mat3<T> m = xt::from_ld<T>(R);  // the lock measure's entries are exact zeros
            const euler_result<T> x = xform::euler_from_mat3(s.order, m, T(0));
            EXPECT_TRUE(x.gimbal_lock) << s.name;
            EXPECT_EQ(x.lock_measure, T(0)) << s.name;
            XT_EXPECT_EPS(T, xt::rotation_distance(xt::to_lmat3(xt::lquat_from_lmat3(xt::to_ld(m))), xt::euler::compose(s, x.angles)), 6)
                << s.name;
            // one eps-sized step away from the exact lock is no longer lock at threshold 0
            const ld b = xt::euler::lock_angles(s)[static_cast<std::size_t>(n)] + (n == 0 ? -1 : 1) * 64 * xt::eps<T>();
            const xform::mat3<T> m2 = xt::from_ld<T>(xt::euler::compose(s, 0.3L, b, -1.1L));
            EXPECT_FALSE(xform::euler_from_mat3(s.order, m2, T(0)).gimbal_lock) << s.name;
            EXPECT_TRUE(xform::euler_from_mat3(s.order, m2, T(1e3)).gimbal_lock) << s.name;
        }
}

TYPED_TEST(Euler, AtLockTwoDifferentTriplesGiveTheSameMatrixAndTheSplitIsFirstZero) {
    using T = TypeParam;
    const T h = xform::half_pi_v<T>;
    // intrinsic x-y-z at b = +90 degrees: only a + c is determined
    const xform::mat3<T> m1 = xform::euler_to_mat3(euler_order::intrinsic_xyz, euler_angles<T>{T(0.5), h, T(0.25)});
    const xform::mat3<T> m2 = xform::euler_to_mat3(euler_order::intrinsic_xyz, euler_angles<T>{T(0.2), h, T(0.55)});
    EXPECT_LE(xform::max_abs(m1 - m2), 4 * eps<T>());
    const euler_result<T> x = xform::euler_from_mat3(euler_order::intrinsic_xyz, m1);
    EXPECT_TRUE(x.gimbal_lock);
    EXPECT_LE(x.lock_measure, eps<T>());
    EXPECT_EQ(x.angles.first, T(0));
    EXPECT_NEAR(x.angles.second, h, eps<T>());
    EXPECT_NEAR(x.angles.third, T(0.75), 4 * eps<T>());
    // proper z-x-z at b = 0: only a + c; at b = pi: only a - c
    const xform::mat3<T> p0 = xform::euler_to_mat3(euler_order::intrinsic_zxz, euler_angles<T>{T(0.5), T(0), T(0.25)});
    const euler_result<T> y0 = xform::euler_from_mat3(euler_order::intrinsic_zxz, p0);
    EXPECT_TRUE(y0.gimbal_lock);
    EXPECT_EQ(y0.angles.first, T(0));
    EXPECT_NEAR(y0.angles.third, T(0.75), 4 * eps<T>());
    const xform::quat<T> qpi = xform::euler_to_quat(euler_order::intrinsic_zxz, euler_angles<T>{T(0.5), xform::pi_v<T>, T(0.25)});
    const euler_result<T> ypi = xform::euler_from_quat(euler_order::intrinsic_zxz, qpi);
    EXPECT_TRUE(ypi.gimbal_lock);
    EXPECT_EQ(ypi.angles.first, T(0));
    EXPECT_NEAR(ypi.angles.third, T(-0.25), 4 * eps<T>());  // a - c = 0.25 = 0 - c
}

// ---- edges ---------------------------------------------------------------------------------------

TYPED_TEST(Euler, NanMatrixGivesNanAnglesAndNoLockFlag) {
    using T = TypeParam;
    xform::mat3<T> m;
    for (int c = 0; c < 3; ++c) m[c] = xform::vec3<T>(nan_v<T>());
    for (const order_spec& s : order_specs()) {
        const euler_result<T> x = xform::euler_from_mat3(s.order, m);
        EXPECT_TRUE(std::isnan(x.angles.first) && std::isnan(x.angles.second) && std::isnan(x.angles.third)) << s.name;
        EXPECT_FALSE(x.gimbal_lock) << s.name;
    }
}

TYPED_TEST(Euler, NanInAnyQuaternionComponentGivesANanAngle) {
    using T = TypeParam;
    const xform::quat<T> base = xform::euler_to_quat(euler_order::intrinsic_xyz, euler_angles<T>{T(0.3), T(0.4), T(0.5)});
    for (int c = 0; c < 4; ++c) {
        xform::quat<T> q = base;
        q.data()[c] = nan_v<T>();
        for (const order_spec& s : order_specs()) {
            const euler_angles<T> e = xform::euler_from_quat(s.order, q).angles;
            EXPECT_TRUE(std::isnan(e.first) || std::isnan(e.second) || std::isnan(e.third)) << s.name << " component " << c;
        }
    }
}

TYPED_TEST(Euler, ZeroQuaternionGivesZeroAngles) {
    using T = TypeParam;
    for (const order_spec& s : order_specs()) {
        const euler_result<T> x = xform::euler_from_quat(s.order, xform::quat<T>::zero());
        EXPECT_EQ(x.angles.first, T(0)) << s.name;
        EXPECT_EQ(x.angles.second, T(0)) << s.name;
        EXPECT_EQ(x.angles.third, T(0)) << s.name;
        // as implemented: lock measure 0, so the flag is set (documented in docs/euler.md)
        EXPECT_EQ(x.lock_measure, T(0)) << s.name;
        EXPECT_TRUE(x.gimbal_lock) << s.name;
    }
}

TYPED_TEST(Euler, NonUnitQuaternionsGiveTheAnglesOfTheirRotation) {
    using T = TypeParam;
    xt::rng r(15);
    for (int i = 0; i < 40; ++i) {
        const xt::lquat u = r.unit_quat();
        for (const ld scale : {1 - 1e-3L, 1 + 1e-3L, 1e-3L, 1e3L, 1e-8L, 1e8L}) {
            const xform::quat<T> q = xt::from_ld<T>(xt::lquat{u.x * scale, u.y * scale, u.z * scale, u.w * scale});
            const xt::lmat3 ref = xt::to_lmat3(xt::to_ld(q));
            for (const order_spec& s : order_specs()) {
                const euler_result<T> x = xform::euler_from_quat(s.order, q);
                XT_EXPECT_EPS(T, xt::rotation_distance(ref, xt::euler::compose(s, x.angles)), 6) << s.name << " scale " << static_cast<double>(scale);
                XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(x.angles.second) - xt::euler::middle_of(s, ref).angle), 3) << s.name;
                EXPECT_LE(x.lock_measure, T(1) + 2 * eps<T>());
            }
        }
    }
}

// ---- conversion between orders ---------------------------------------------------------------

TYPED_TEST(Euler, ConvertEulerBetweenEveryPairOfOrdersKeepsTheRotation) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(16);
    for (const order_spec& from : order_specs())
        for (const order_spec& to : order_specs())
            for (int i = 0; i < 4; ++i) {
                const euler_angles<T> e = i < 3 ? canonical_random<T>(r, from, 0)
                                                : euler_angles<T>{T(0.7), static_cast<T>(xt::euler::lock_angles(from)[0]), T(-0.4)};
                const euler_result<T> c = xform::convert_euler(from.order, e, to.order);
                XT_EXPECT_EPS(T, xt::rotation_distance(xt::euler::compose(from, e), xt::euler::compose(to, c.angles)), 7)
                    << from.name << " -> " << to.name << ' ' << str(e);
            }
}

TYPED_TEST(Euler, ConvertEulerToTheSameOrderCanonicalizes) {
    using T = TypeParam;
    const T pi = xform::pi_v<T>;
    // intrinsic_xyz (a, pi - b, c) + (pi, pi) is the canonical (a, b, c)'s other solution
    const euler_angles<T> e{T(0.4), T(0.3), T(-0.6)};
    const euler_angles<T> other{e.first + pi, pi - e.second, e.third + pi};
    const euler_angles<T> x = xform::convert_euler(euler_order::intrinsic_xyz, other, euler_order::intrinsic_xyz).angles;
    EXPECT_NEAR(x.first, e.first, 16 * eps<T>());
    EXPECT_NEAR(x.second, e.second, 16 * eps<T>());
    EXPECT_NEAR(x.third, e.third, 16 * eps<T>());
}

// =============================================================================================
// nearest-to-previous and unwrap
// =============================================================================================

template <class T>
ld max_step(const euler_angles<T>& a, const euler_angles<T>& b) {
    return std::fmax(std::fmax(std::fabs(static_cast<ld>(a.first) - static_cast<ld>(b.first)),
                               std::fabs(static_cast<ld>(a.second) - static_cast<ld>(b.second))),
                     std::fabs(static_cast<ld>(a.third) - static_cast<ld>(b.third)));
}

TYPED_TEST(Euler, NearestReproducesTheRotation) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(17);
    for (const order_spec& s : order_specs())
        for (int i = 0; i < 64; ++i) {
            const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
            const euler_angles<T> prev{static_cast<T>(r.uniform(-10, 10)), static_cast<T>(r.uniform(-10, 10)), static_cast<T>(r.uniform(-10, 10))};
            const euler_angles<T> x = xform::euler_nearest(s.order, q, prev);
            // angles up to 10 rad: the long double product sees the rounding of those angles
            XT_EXPECT_EPS(T, xt::rotation_distance(xt::to_lmat3(xt::to_ld(q)), xt::euler::compose(s, x)), 24) << s.name;
            // every angle is within pi (the other solution's middle within pi too) of the previous
            EXPECT_LE(max_step(x, prev), xt::rng::pi() * 1.5L) << s.name << ' ' << str(prev) << " -> " << str(x);
        }
}

TYPED_TEST(Euler, NearestAtLockSplitsTowardsThePrevious) {
    using T = TypeParam;
    xt::rng r(18);
    for (const order_spec& s : order_specs())
        for (int n = 0; n < 2; ++n)
            for (int i = 0; i < 16; ++i) {
                const euler_angles<T> e{static_cast<T>(r.uniform(-3, 3)), static_cast<T>(xt::euler::lock_angles(s)[static_cast<std::size_t>(n)]),
                                        static_cast<T>(r.uniform(-3, 3))};
                const xform::quat<T> q = xform::euler_to_quat(s.order, e);
                // the previous triple is the input shifted along the lock: the result stays near it
                const euler_angles<T> prev{e.first + T(0.01), e.second, e.third + T(0.02)};
                const euler_angles<T> x = xform::euler_nearest(s.order, q, prev);
                EXPECT_LE(max_step(x, prev), 0.02L) << s.name << ' ' << str(prev) << " -> " << str(x);
                // The re-split moves along the locked family, exact only at exact lock: it costs up
                // to twice the lock measure (which euler_nearest's default threshold of 64 eps lets
                // reach 64 eps: a defect reported with issue 5), plus the rounding of
                // angles that are no longer in the canonical ranges (up to pi + 0.02 here).
                const ld measure = static_cast<ld>(xform::euler_from_quat(s.order, q, T(64)).lock_measure);
                const ld err = xt::rotation_distance(xt::to_lmat3(xt::to_ld(q)), xt::euler::compose(s, x));
                EXPECT_LE(err, 2 * measure + 8 * xt::eps<T>()) << s.name;
            }
}

TYPED_TEST(Euler, NearestChoosesTheAlternativeSolutionWhenItIsCloser) {
    using T = TypeParam;
    const T pi = xform::pi_v<T>;
    xt::rng r(19);
    for (const order_spec& s : order_specs())
        for (int i = 0; i < 16; ++i) {
            const euler_angles<T> e = canonical_random<T>(r, s, 0.2L);
            const euler_angles<T> alt = s.proper() ? euler_angles<T>{e.first + pi, -e.second, e.third + pi}
                                                   : euler_angles<T>{e.first + pi, pi - e.second, e.third + pi};
            const xform::quat<T> q = xform::euler_to_quat(s.order, e);
            // the alternative's own neighbourhood
            const euler_angles<T> prev{alt.first + T(0.05), alt.second - T(0.05), alt.third + T(0.05)};
            const euler_angles<T> x = xform::euler_nearest(s.order, q, prev);
            EXPECT_LE(max_step(x, alt), 64 * xt::eps<T>() * 8) << s.name << ' ' << str(alt) << " got " << str(x);
            // and the canonical one's
            const euler_angles<T> prev2{e.first - T(0.05), e.second + T(0.05), e.third - T(0.05)};
            EXPECT_LE(max_step(xform::euler_nearest(s.order, q, prev2), e), 64 * xt::eps<T>() * 8) << s.name;
            // shifted by whole turns
            const T turn = xform::two_pi_v<T>;
            const euler_angles<T> prev3{e.first + 3 * turn, e.second - 2 * turn, e.third + turn};
            const euler_angles<T> x3 = xform::euler_nearest(s.order, q, prev3);
            EXPECT_LE(max_step(x3, prev3), 64 * xt::eps<T>() * 16) << s.name << ' ' << str(prev3) << " got " << str(x3);
        }
}

/// Unwraps the Euler angles of a path of rotations given as angle triples `path` (composed into
/// quaternions, so only the rotations reach euler_unwrap), and checks that no step of the result
/// is larger than `slack` times the largest step of the path and that each rotation is kept.
template <class T>
void check_unwrapped_path(const order_spec& s, const std::vector<euler_angles<T>>& path, ld slack) {
    std::vector<euler_angles<T>> seq;
    for (const auto& e : path) seq.push_back(xform::euler_from_quat(s.order, xform::euler_to_quat(s.order, e)).angles);
    seq[0] = path[0];
    xform::euler_unwrap(s.order, seq.data(), seq.size());
    ld path_step = 0;
    for (std::size_t n = 1; n < path.size(); ++n) path_step = std::fmax(path_step, max_step(path[n], path[n - 1]));
    for (std::size_t n = 1; n < seq.size(); ++n) {
        EXPECT_LE(max_step(seq[n], seq[n - 1]), slack * path_step)
            << s.name << " step " << n << ": " << str(seq[n - 1]) << " -> " << str(seq[n]) << " (path " << str(path[n]) << ")";
        const xform::quat<T> q = xform::euler_to_quat(s.order, path[n]);
        const ld err = xt::rotation_distance(xt::to_lmat3(xt::to_ld(q)), xt::euler::compose(s, seq[n]));
        EXPECT_LE(err / xt::eps<T>(), 16) << s.name << " step " << n;
    }
}

TYPED_TEST(Euler, UnwrapIsContinuousAcrossPlusMinusPi) {
    using T = TypeParam;
    for (const order_spec& s : order_specs()) {
        std::vector<euler_angles<T>> path;
        const ld mid = s.proper() ? 1.0L : 0.4L;
        for (int n = 0; n <= 400; ++n) {
            const ld t = n / 400.0L;
            // first and third each run through +-pi (in opposite directions), more than a turn
            path.push_back({static_cast<T>(2.5L + 5 * t), static_cast<T>(mid + 0.3L * t), static_cast<T>(-2.8L - 4 * t)});
        }
        check_unwrapped_path(s, path, 1.01L);
        // the unwrapped angles are the path itself
        std::vector<euler_angles<T>> seq;
        for (const auto& e : path) seq.push_back(xform::euler_from_quat(s.order, xform::euler_to_quat(s.order, e)).angles);
        seq[0] = path[0];
        xform::euler_unwrap(s.order, seq.data(), seq.size());
        EXPECT_LE(max_step(seq.back(), path.back()), 1e-4L) << s.name << ' ' << str(seq.back()) << " vs " << str(path.back());
    }
}

TYPED_TEST(Euler, UnwrapIsContinuousAcrossLock) {
    using T = TypeParam;
    for (const order_spec& s : order_specs())
        for (const ld lock : xt::euler::lock_angles(s)) {
            std::vector<euler_angles<T>> path;
            // the middle angle passes through the lock (one sample exactly at the T lock angle);
            // first and third move smoothly
            const int N = 200;
            for (int n = -N; n <= N; ++n) {
                const ld t = static_cast<ld>(n) / N;
                const T b = n == 0 ? static_cast<T>(lock) : static_cast<T>(lock + 0.2L * t);
                path.push_back({static_cast<T>(0.3L + 0.5L * t), b, static_cast<T>(-0.2L + 0.4L * t)});
            }
            // At the lock sample the split is re-chosen as the one nearest the previous triple,
            // which differs from the path's own split by up to a step, so the steps into and out
            // of that sample are at most twice the path's.
            check_unwrapped_path(s, path, 2.0L);
        }
}

TYPED_TEST(Euler, UnwrapOfEmptyAndSingleSequencesIsANoOp) {
    using T = TypeParam;
    euler_angles<T> one{T(5), T(6), T(7)};
    xform::euler_unwrap(euler_order::intrinsic_xyz, &one, 1);
    EXPECT_EQ(one.first, T(5));
    EXPECT_EQ(one.second, T(6));
    EXPECT_EQ(one.third, T(7));
    xform::euler_unwrap(euler_order::intrinsic_xyz, static_cast<euler_angles<T>*>(nullptr), 0);
}

} // namespace
