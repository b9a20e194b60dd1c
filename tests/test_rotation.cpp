// The rotation core (include/xform/rotation.hpp): behaviour, edges, the lecture's derivations,
// and the comparisons with GLM. Accuracy sweeps per regime are in test_rotation_accuracy.cpp.
#include <cfenv>
#include <cmath>
#include <complex>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_interpolation.hpp>
#include <glm/gtx/vector_angle.hpp>
#include <xform/batch.hpp>
#include <xform/quat_exp.hpp>

#include "core_support.hpp"
#include "float_rounding.hpp"
#include "rotation_reference.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;

template <class T>
class Rotation : public ::testing::Test {};
TYPED_TEST_SUITE(Rotation, xt::Scalars, xt::ScalarNames);

template <class T>
T nan() {
    return std::numeric_limits<T>::quiet_NaN();
}

template <class T>
bool all_nan(const xform::vec3<T>& v) {
    return std::isnan(v.x) && std::isnan(v.y) && std::isnan(v.z);
}
template <class T>
bool any_nan(const xform::mat3<T>& m) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (std::isnan(m[c][r])) return true;
    return false;
}
template <class T>
bool any_nan(const xform::quat<T>& q) {
    return std::isnan(q.x) || std::isnan(q.y) || std::isnan(q.z) || std::isnan(q.w);
}

// ---- quaternion to matrix --------------------------------------------------------------------

TYPED_TEST(Rotation, ToMat3MatchesGlmMat3CastForUnitQuaternions) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1);
    for (int i = 0; i < 200; ++i) {
        const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
        const xform::mat3<T> m = xform::to_mat3(q);
        const xform::mat3<T> g = xform::from_glm(glm::mat3_cast(xform::to_glm(q)));
        EXPECT_TRUE(xform::approx_equal(m, g, 6)) << q << "\n" << m << "\n" << g;
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_lmat3(xt::to_ld(q)), m), 4);
    }
}

TYPED_TEST(Rotation, ToMat3IsExactlyTheSameForMinusQ) {
    using T = TypeParam;
    xt::rng r(2);
    for (int i = 0; i < 100; ++i) {
        const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
        EXPECT_EQ(xform::to_mat3(q), xform::to_mat3(-q)) << q;
    }
}

TYPED_TEST(Rotation, ToMat3DividesByTheSquaredNormSoScaleDoesNotMatter) {
    using T = TypeParam;
    xt::rng r(3);
    const xt::lquat u = r.unit_quat();
    const xt::lmat3 ref = xt::to_lmat3(u);
    for (const ld s : {1e-30L, 1e-3L, 0.999L, 1.001L, 7.0L, 1e30L}) {
        const xform::quat<T> q = xt::from_ld<T>(xt::lquat{u.x * s, u.y * s, u.z * s, u.w * s});
        const xform::mat3<T> m = xform::to_mat3(q);
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_lmat3(xt::to_ld(q)), m), 4) << "scale " << static_cast<double>(s);
        XT_EXPECT_EPS(T, xt::max_abs_diff(ref, m), 6) << "scale " << static_cast<double>(s);
    }
}

TYPED_TEST(Rotation, ToMat3EdgesZeroGivesIdentityNanGivesNan) {
    using T = TypeParam;
    EXPECT_EQ(xform::to_mat3(xform::quat<T>::zero()), xform::mat3<T>::identity());
    EXPECT_EQ(xform::to_mat3(xform::quat<T>()), xform::mat3<T>::identity());
    EXPECT_TRUE(any_nan(xform::to_mat3(xform::quat<T>::from_xyzw(nan<T>(), 0, 0, 1))));
    EXPECT_TRUE(any_nan(xform::to_mat3(xform::quat<T>::from_xyzw(0, 0, 0, nan<T>()))));
    const T big = std::numeric_limits<T>::max() / 4;
    const xform::mat3<T> m = xform::to_mat3(xform::quat<T>::from_xyzw(0, 0, big, big));  // 90 deg about z
    EXPECT_TRUE(xform::approx_equal(m, xform::mat3<T>({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}), 4)) << m;
}

TYPED_TEST(Rotation, ToMat4EmbedsTheRotation) {
    using T = TypeParam;
    const xform::quat<T> q = xform::normalize(xform::quat<T>::from_xyzw(1, 2, 3, 4));
    const xform::mat4<T> m = xform::to_mat4(q);
    EXPECT_EQ(xform::linear_part(m), xform::to_mat3(q));
    EXPECT_EQ(m[3], xform::vec4<T>(0, 0, 0, 1));
    EXPECT_EQ(m.row(3), xform::vec4<T>(0, 0, 0, 1));
    EXPECT_TRUE(xform::approx_equal(m, xform::from_glm(glm::mat4_cast(xform::to_glm(q))), 6));
}

// ---- matrix to quaternion --------------------------------------------------------------------

TYPED_TEST(Rotation, ToQuatMatchesGlmQuatCastUpToSignOnEveryPivot) {
    using T = TypeParam;
    // Rotations whose largest of w, x, y, z is each in turn, and ties between them.
    const ld s2 = 1 / std::sqrt(2.0L), s3 = 1 / std::sqrt(3.0L);
    const std::vector<std::pair<xt::lvec3, ld>> cases = {
        {{1, 0, 0}, 0.3L},  {{1, 0, 0}, 3.0L},  {{0, 1, 0}, 3.0L},    {{0, 0, 1}, 3.0L},   {{s3, s3, s3}, xt::rng::pi()},
        {{s2, s2, 0}, xt::rng::pi()}, {{0, s2, s2}, xt::rng::pi()}, {{s3, -s3, s3}, 2.0L}, {{0, 0, 1}, xt::rng::pi() / 2}};
    for (const auto& c : cases) {
        const xt::lquat ref = xt::axis_angle_lquat(c.first, c.second);
        const xform::mat3<T> m = xt::from_ld<T>(xt::to_lmat3(ref));
        const xform::quat<T> q = xform::to_quat(m);
        const xform::quat<T> g = xform::from_glm(glm::quat_cast(xform::to_glm(m)));
        EXPECT_GE(q.w, T(0));
        XT_EXPECT_EPS(T, xt::quat_distance_up_to_sign(xt::lquat_from_lmat3(xt::to_ld(m)), q), 3) << c.first;
        XT_EXPECT_EPS(T, xt::quat_distance_up_to_sign(xt::to_ld(g), q), 4) << c.first;
    }
}

TYPED_TEST(Rotation, ToQuatInvertsToMat3) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(4);
    for (int i = 0; i < 300; ++i) {
        const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
        const xform::quat<T> back = xform::to_quat(xform::to_mat3(q));
        EXPECT_TRUE(xform::same_rotation(q, back, 8)) << q << " vs " << back;
        EXPECT_GE(back.w, T(0));
    }
}

TYPED_TEST(Rotation, ToQuatOfMat4UsesTheLinearPart) {
    using T = TypeParam;
    const xform::quat<T> q = xform::normalize(xform::quat<T>::from_xyzw(-1, 2, T(0.5), 3));
    xform::mat4<T> m = xform::to_mat4(q);
    m[3] = xform::vec4<T>(5, 6, 7, 1);
    EXPECT_TRUE(xform::approx_equal(xform::to_quat(m), xform::to_quat(xform::to_mat3(q)), 1));  // two inlined copies may round differently
}

TYPED_TEST(Rotation, ToQuatNanGivesNan) {
    using T = TypeParam;
    for (int c = 0; c < 3; ++c)
        for (int rr = 0; rr < 3; ++rr) {
            xform::mat3<T> m;
            m[c][rr] = nan<T>();
            EXPECT_TRUE(any_nan(xform::to_quat(m))) << c << "," << rr;
        }
}

// ---- rotation-matrix analysis ----------------------------------------------------------------

TYPED_TEST(Rotation, IsRotationAcceptsRotationsAndRejectsEverythingElse) {
    using T = TypeParam;
    xt::rng r(5);
    for (int i = 0; i < 50; ++i) EXPECT_TRUE(xform::is_rotation(xform::to_mat3(xt::from_ld<T>(r.unit_quat()))));
    const xform::mat3<T> rot = xform::to_mat3(xform::normalize(xform::quat<T>::from_xyzw(1, 2, 3, 4)));
    EXPECT_FALSE(xform::is_rotation(rot * T(1.001)));                                   // scaled
    EXPECT_FALSE(xform::is_rotation(xform::mat3<T>::diagonal({1, 1, -1})));             // reflection
    EXPECT_FALSE(xform::is_rotation(-xform::mat3<T>::identity()));                      // det -1
    EXPECT_FALSE(xform::is_rotation(xform::mat3<T>::zero()));                           // singular
    xform::mat3<T> noisy = rot;
    noisy[1].x += 64 * std::numeric_limits<T>::epsilon();
    EXPECT_FALSE(xform::is_rotation(noisy));
    EXPECT_TRUE(xform::is_rotation(noisy, 256));  // the tolerance is the caller's
    xform::mat3<T> bad = rot;
    bad[2].z = nan<T>();
    EXPECT_FALSE(xform::is_rotation(bad));
    bad[2].z = std::numeric_limits<T>::infinity();
    EXPECT_FALSE(xform::is_rotation(bad));
}

TYPED_TEST(Rotation, TheAxisIsTheRealEigenvector) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(6);
    for (const T a : xt::angle_regimes<T>()) {
        if (!(a > T(1e-6))) continue;  // the axis of a near-identity rotation is ill-conditioned
        for (int i = 0; i < 10; ++i) {
            const xt::lvec3 u = r.unit_vector();
            const xform::mat3<T> m = xt::from_ld<T>(xt::rodrigues(u, static_cast<ld>(a)));
            const xform::vec3<T> axis = xform::rotation_axis(m);
            XT_EXPECT_EPS(T, std::fabs(xt::length(xt::to_ld(axis)) - 1), 2);
            // R axis == axis
            XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_ld(m) * xt::to_ld(axis), axis), 8) << "angle " << a;
            // and the angle about it reproduces R
            const xform::mat3<T> back = xform::mat3_from_axis_angle(axis, xform::rotation_angle(m));
            XT_EXPECT_EPS(T, xt::rotation_distance(xt::to_ld(m), back), 8) << "angle " << a;
        }
    }
}

TYPED_TEST(Rotation, AxisAndAngleOfTheIdentityAndOfAHalfTurn) {
    using T = TypeParam;
    EXPECT_EQ(xform::rotation_axis(xform::mat3<T>::identity()), xform::vec3<T>(1, 0, 0));
    EXPECT_EQ(xform::rotation_angle(xform::mat3<T>::identity()), T(0));
    const xform::mat3<T> half_turn_y = xform::mat3<T>::diagonal({-1, 1, -1});
    EXPECT_EQ(xform::rotation_axis(half_turn_y), xform::vec3<T>(0, 1, 0));
    EXPECT_EQ(xform::rotation_angle(half_turn_y), xform::pi_v<T>);
    const xform::axis_angle<T> aa = xform::to_axis_angle(half_turn_y);
    EXPECT_EQ(aa.axis, xform::vec3<T>(0, 1, 0));
    EXPECT_EQ(aa.angle, xform::pi_v<T>);
}

TYPED_TEST(Rotation, ColumnsAreTheImagesOfTheAxesAndRowsTheAxesInTheNewFrame) {
    using T = TypeParam;
    const xform::mat3<T> m = xform::to_mat3(xform::normalize(xform::quat<T>::from_xyzw(T(0.3), T(-0.5), T(0.2), T(0.8))));
    const xform::vec3<T> e[3] = {xform::vec3<T>::unit_x(), xform::vec3<T>::unit_y(), xform::vec3<T>::unit_z()};
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(m * e[i], m[i]);  // slide 38: columns are where the axes go
        // rows are the original axes expressed in the rotated frame: R^-1 e_i = R^T e_i = row i
        EXPECT_EQ(xform::mul_transpose(m, e[i]), m.row(i));
        EXPECT_TRUE(xform::approx_equal(m * m.row(i), e[i], 4)) << i;
    }
    // For a non-rotation the rows are not the inverse images: a scale shows it.
    const xform::mat3<T> s = xform::mat3<T>::diagonal({2, 1, 1});
    EXPECT_NE(s * s.row(0), e[0]);
}

// ---- axis-angle ------------------------------------------------------------------------------

TYPED_TEST(Rotation, AxisAngleToQuatAndMat3MatchGlmAndTheReference) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7);
    for (const T a : xt::angle_regimes<T>()) {
        const xt::lvec3 u = xt::normalize(xt::rounded<T>(r.unit_vector()));
        const xform::vec3<T> axis = xt::from_ld<T>(u);
        const xform::quat<T> q = xform::quat_from_axis_angle(axis, a);
        const xform::quat<T> g = xform::from_glm(glm::angleAxis(a, xform::to_glm(axis)));
        EXPECT_TRUE(xform::approx_equal(q, g, 2)) << q << " vs GLM " << g;
        const xt::lquat ref = xt::axis_angle_lquat(xt::to_ld(axis), static_cast<ld>(a));
        XT_EXPECT_EPS(T, xt::quat_distance_up_to_sign(ref, q), 4) << "angle " << a;
        const xform::mat3<T> m = xform::mat3_from_axis_angle(axis, a);
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::rodrigues(xt::to_ld(axis), static_cast<ld>(a)), m), 8) << "angle " << a;
        XT_EXPECT_EPS(T, xt::orthogonality_error(m), 12);
    }
}

TYPED_TEST(Rotation, AxisAngleRoundTripsThroughQuatAndMatrix) {
    using T = TypeParam;
    xt::rng r(8);
    for (int i = 0; i < 100; ++i) {
        const xform::vec3<T> axis = xt::from_ld<T>(r.unit_vector());
        const T a = static_cast<T>(r.uniform(0.01L, 3.1L));
        for (const xform::axis_angle<T> aa :
             {xform::to_axis_angle(xform::quat_from_axis_angle(axis, a)), xform::to_axis_angle(xform::mat3_from_axis_angle(axis, a))}) {
            EXPECT_NEAR(aa.angle, a, 16 * std::numeric_limits<T>::epsilon());
            EXPECT_TRUE(xform::approx_equal(aa.axis, axis, 64)) << aa.axis << " vs " << axis;
        }
    }
}

TYPED_TEST(Rotation, AnglesBeyondTwoPiAndNegativeAngles) {
    using T = TypeParam;
    const xform::vec3<T> axis = xform::normalize(xform::vec3<T>(1, 2, 2));
    const T tp = xform::two_pi_v<T>;
    const xform::quat<T> q = xform::quat_from_axis_angle(axis, T(0.5));
    EXPECT_TRUE(xform::same_rotation(xform::quat_from_axis_angle(axis, T(0.5) + tp), q, 32));
    EXPECT_TRUE(xform::same_rotation(xform::quat_from_axis_angle(axis, T(0.5) + 10 * tp), q, 256));
    EXPECT_TRUE(xform::same_rotation(xform::quat_from_axis_angle(-axis, T(-0.5)), q, 2));
    EXPECT_TRUE(xform::approx_equal(xform::mat3_from_axis_angle(axis, T(0.5) + tp), xform::mat3_from_axis_angle(axis, T(0.5)), 32));
}

TYPED_TEST(Rotation, RodriguesVectorFormMatchesTheMatrix) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(9);
    for (const T a : xt::angle_regimes<T>()) {
        const xform::vec3<T> axis = xt::from_ld<T>(xt::normalize(r.unit_vector()));
        const xform::vec3<T> v = xt::from_ld<T>(r.unit_vector() * 3);
        const xform::vec3<T> out = xform::rotate_axis_angle(axis, a, v);
        const xt::lvec3 ref = xt::rodrigues(xt::normalize(xt::to_ld(axis)), static_cast<ld>(a)) * xt::to_ld(v);
        XT_EXPECT_EPS(T, xt::max_abs_diff(ref, out) / 3, 4) << "angle " << a;
    }
}

TYPED_TEST(Rotation, ZeroAxisAndNanEdges) {
    using T = TypeParam;
    const xform::quat<T> q = xform::quat_from_axis_angle(xform::vec3<T>(), T(1));
    EXPECT_EQ(q.vec(), xform::vec3<T>());
    EXPECT_EQ(q.w, std::cos(T(0.5)));
    EXPECT_TRUE(any_nan(xform::quat_from_axis_angle(xform::vec3<T>(1, 0, 0), nan<T>())));
    EXPECT_TRUE(any_nan(xform::mat3_from_axis_angle(xform::vec3<T>(nan<T>(), 0, 0), T(1))));
    EXPECT_TRUE(all_nan(xform::to_axis_angle(xform::quat<T>::from_xyzw(nan<T>(), 0, 0, 1)).axis));
}

// ---- exponential map -------------------------------------------------------------------------

TYPED_TEST(Rotation, ExpOfZeroIsTheIdentityAndMinusZeroKeepsItsSign) {
    using T = TypeParam;
    EXPECT_EQ(xform::quat_from_rotation_vector(xform::vec3<T>()), xform::quat<T>());
    EXPECT_EQ(xform::mat3_from_rotation_vector(xform::vec3<T>()), xform::mat3<T>::identity());
    const xform::quat<T> q = xform::quat_from_rotation_vector(xform::vec3<T>(-T(0), 0, 0));
    EXPECT_TRUE(std::signbit(q.x));
}

TYPED_TEST(Rotation, ExpOfATinyVectorIsHalfOfItNeverTheIdentity) {
    using T = TypeParam;
    for (const T t : {std::numeric_limits<T>::denorm_min() * 6, std::numeric_limits<T>::min(), T(1e-20), T(1e-30)}) {
        const xform::vec3<T> v(t, -2 * t, 4 * t);
        const xform::quat<T> q = xform::quat_from_rotation_vector(v);
        EXPECT_EQ(q.vec(), v * T(0.5)) << t;
        EXPECT_EQ(q.w, T(1));
        EXPECT_NE(q.vec(), xform::vec3<T>());
    }
}

TYPED_TEST(Rotation, ExpOfAHugeVectorStaysFiniteAndUnit) {
    using T = TypeParam;
    for (const T big : {T(1e30), std::numeric_limits<T>::max() / 8}) {
        const xform::vec3<T> r(big, big, -big);
        const xform::quat<T> q = xform::quat_from_rotation_vector(r);
        ASSERT_TRUE(xform::is_finite(q)) << big;
        XT_EXPECT_EPS(T, xt::unit_norm_error(q), 2);
        EXPECT_TRUE(xform::is_rotation(xform::mat3_from_rotation_vector(r)));
    }
    // Beyond the largest finite length the angle is not a number: documented NaN.
    const T m = std::numeric_limits<T>::max();
    EXPECT_TRUE(any_nan(xform::quat_from_rotation_vector(xform::vec3<T>(m, m, m))));
    EXPECT_TRUE(any_nan(xform::quat_from_rotation_vector(xform::vec3<T>(nan<T>(), 0, 0))));
    EXPECT_TRUE(any_nan(xform::mat3_from_rotation_vector(xform::vec3<T>(0, nan<T>(), 0))));
}

TYPED_TEST(Rotation, ExpToMat3AgreesWithExpToQuat) {
    using T = TypeParam;
    xt::rng r(10);
    for (int i = 0; i < 200; ++i) {
        const xform::vec3<T> v = xt::from_ld<T>(r.unit_vector() * r.uniform(0, 12));
        EXPECT_TRUE(xform::approx_equal(xform::mat3_from_rotation_vector(v), xform::to_mat3(xform::quat_from_rotation_vector(v)), 8));
    }
}

TYPED_TEST(Rotation, LogOfExpIsTheIdentityMapWithinFourEpsRelative) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(11);
    for (const ld mag : {static_cast<ld>(std::numeric_limits<T>::min()) * 16, 1e-30L, 1e-12L, 1e-6L, 1e-3L, 0.1L, 1.0L, 3.0L}) {
        if (mag < static_cast<ld>(std::numeric_limits<T>::min())) continue;
        for (int i = 0; i < 50; ++i) {
            const xform::vec3<T> v = xt::from_ld<T>(r.unit_vector() * mag);
            const xform::vec3<T> q_back = xform::rotation_vector(xform::quat_from_rotation_vector(v));
            const xform::vec3<T> m_back = xform::rotation_vector(xform::mat3_from_rotation_vector(v));
            const ld n = xt::length(xt::to_ld(v));
            XT_EXPECT_EPS(T, xt::length(xt::to_ld(q_back) - xt::to_ld(v)) / n, 4) << "|v| " << static_cast<double>(mag);
            if (mag <= 1e-3L) {  // through a matrix the absolute error is eps: relative only for angles near 1
                XT_EXPECT_EPS(T, xt::length(xt::to_ld(m_back) - xt::to_ld(v)), 4) << "|v| " << static_cast<double>(mag);
            } else {
                XT_EXPECT_EPS(T, xt::length(xt::to_ld(m_back) - xt::to_ld(v)) / n, 8) << "|v| " << static_cast<double>(mag);
            }
        }
    }
}

TYPED_TEST(Rotation, ExpOfLogIsTheSameRotation) {
    using T = TypeParam;
    xt::rng r(12);
    for (int i = 0; i < 200; ++i) {
        const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
        EXPECT_TRUE(xform::same_rotation(xform::quat_from_rotation_vector(xform::rotation_vector(q)), q, 8)) << q;
        const xform::mat3<T> m = xform::to_mat3(q);
        XT_EXPECT_EPS(T, xt::rotation_distance(xt::to_ld(m), xform::mat3_from_rotation_vector(xform::rotation_vector(m))), 12);
    }
}

// ---- log map ---------------------------------------------------------------------------------

TYPED_TEST(Rotation, LogIsInThePiBallAndFoldsTheDoubleCover) {
    using T = TypeParam;
    xt::rng r(13);
    for (int i = 0; i < 200; ++i) {
        const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
        const xform::vec3<T> v = xform::rotation_vector(q);
        EXPECT_LE(xform::length(v), xform::pi_v<T>);
        EXPECT_EQ(v, xform::rotation_vector(-q));
        // scale-free: a non-unit quaternion has the same log
        EXPECT_TRUE(xform::approx_equal(v, xform::rotation_vector(q * T(3.5)), 4));
    }
}

TYPED_TEST(Rotation, LogAtExactlyPiIsPiTimesTheCanonicalAxis) {
    using T = TypeParam;
    const xform::vec3<T> u = xform::normalize(xform::vec3<T>(-1, 2, 3));
    for (const xform::quat<T> q : {xform::quat<T>(u, T(0)), xform::quat<T>(-u, T(0)), xform::quat<T>(u, -T(0))}) {
        const xform::vec3<T> v = xform::rotation_vector(q);
        const xform::vec3<T> canonical_axis = -u;  // u.x < 0: the first non-zero component made positive
        EXPECT_TRUE(xform::approx_equal(v, canonical_axis * xform::pi_v<T>, 2)) << v;
        EXPECT_EQ(xform::length(v) <= xform::pi_v<T> * (1 + std::numeric_limits<T>::epsilon()), true);
    }
    const xform::mat3<T> half_turn = xform::to_mat3(xform::quat<T>(u, T(0)));
    XT_EXPECT_EPS(T, xt::rotation_distance(xt::to_ld(half_turn), xform::mat3_from_rotation_vector(xform::rotation_vector(half_turn))), 8);
    EXPECT_NEAR(xform::length(xform::rotation_vector(half_turn)), xform::pi_v<T>, 6 * std::numeric_limits<T>::epsilon());
}

TYPED_TEST(Rotation, LogEdgesIdentityZeroNan) {
    using T = TypeParam;
    EXPECT_EQ(xform::rotation_vector(xform::quat<T>()), xform::vec3<T>());
    EXPECT_EQ(xform::rotation_vector(-xform::quat<T>()), xform::vec3<T>());
    EXPECT_EQ(xform::rotation_vector(xform::quat<T>::zero()), xform::vec3<T>());
    EXPECT_EQ(xform::rotation_vector(xform::mat3<T>::identity()), xform::vec3<T>());
    EXPECT_TRUE(all_nan(xform::rotation_vector(xform::quat<T>::from_xyzw(nan<T>(), 0, 0, 1))));
    xform::mat3<T> m;
    m[0].y = nan<T>();
    EXPECT_TRUE(all_nan(xform::rotation_vector(m)));
}

TYPED_TEST(Rotation, TheLecturesLogFormulaFailsWhereOursDoesNot) {
    using T = TypeParam;
    // slide 37: theta = acos((tr R - 1)/2), (r_hat x) theta = theta / (2 sin theta) (R - R^T)
    auto lecture_log = [](const xform::mat3<T>& m) {
        const T c = std::fmin(T(1), std::fmax(T(-1), (xform::trace(m) - 1) / 2));
        const T theta = std::acos(c);
        return xform::vee(m - xform::transpose(m)) * (theta / std::sin(theta));
    };
    const xform::vec3<T> u = xform::normalize(xform::vec3<T>(1, 2, 3));
    // near 0: sqrt(eps) error (or 0/0)
    const xform::vec3<T> small = u * T(1e-4);
    const xform::mat3<T> ms = xform::mat3_from_rotation_vector(small);
    const ld ours = xt::length(xt::to_ld(xform::rotation_vector(ms)) - xt::to_ld(small)) / xt::length(xt::to_ld(small));
    const ld theirs = xt::length(xt::to_ld(lecture_log(ms)) - xt::to_ld(small)) / xt::length(xt::to_ld(small));
    XT_EXPECT_EPS(T, ours, 4096);  // a 1e-4 rotation through a matrix: absolute eps, relative eps / 1e-4
    // (in float the lecture's theta rounds to 0 and gives 0/0: NaN, which also fails this)
    EXPECT_FALSE(theirs <= std::fmax(100 * ours, 100 * xt::eps<T>())) << static_cast<double>(theirs);
    // near pi: the lecture's formula loses the axis (sin theta -> 0)
    const xform::vec3<T> big = u * (xform::pi_v<T> - T(1e-5));
    const xform::mat3<T> mb = xform::mat3_from_rotation_vector(big);
    EXPECT_LT(xt::length(xt::to_ld(xform::rotation_vector(mb)) - xt::to_ld(big)), 1e3L * xt::eps<T>());
    EXPECT_GT(xt::length(xt::to_ld(lecture_log(mb)) - xt::to_ld(big)), 1e4L * xt::eps<T>());
}

// ---- hat and vee -----------------------------------------------------------------------------

TYPED_TEST(Rotation, HatIsTheCrossProductMatrixAndVeeItsInverse) {
    using T = TypeParam;
    xt::rng r(14);
    for (int i = 0; i < 50; ++i) {
        const xform::vec3<T> a = xt::from_ld<T>(r.unit_vector() * 5);
        const xform::vec3<T> v = xt::from_ld<T>(r.unit_vector() * 2);
        const xform::mat3<T> h = xform::hat(a);
        // equal up to the rounding of the two formulas (they differ when FMA contracts one)
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_ld(h * v), xform::cross(a, v)) / (5 * 2), 2);
        EXPECT_EQ(xform::transpose(h), -h);
        EXPECT_EQ(xform::vee(h), a);
    }
    // vee takes the skew-symmetric part
    const xform::mat3<T> m = xform::hat(xform::vec3<T>(1, 2, 3)) + xform::mat3<T>::diagonal({4, 5, 6});
    EXPECT_EQ(xform::vee(m), xform::vec3<T>(1, 2, 3));
}

// ---- the lecture's derivations ---------------------------------------------------------------

TYPED_TEST(Rotation, CompoundingInfinitesimalRotationsTendsToRodrigues) {
    using T = TypeParam;
    // slides 25-26: (I + (r_hat x) theta / n)^n -> exp, computed by k squarings for n = 2^k.
    const xform::vec3<T> r = xform::normalize(xform::vec3<T>(1, -2, T(0.5))) * T(1.2);
    const xform::mat3<T> exact = xform::mat3_from_rotation_vector(r);
    T previous = std::numeric_limits<T>::max();
    const int kmax = std::is_same<T, float>::value ? 10 : 20;
    for (int k = 2; k <= kmax; k += 2) {
        xform::mat3<T> m = xform::mat3<T>::identity() + xform::hat(r) * std::ldexp(T(1), -k);
        for (int i = 0; i < k; ++i) m = m * m;
        const T err = xform::max_abs(m - exact);
        EXPECT_LT(err, previous) << "n = 2^" << k;
        previous = err;
    }
    EXPECT_LT(previous, (std::is_same<T, float>::value ? T(2e-3) : T(2e-6)));
}

// Axis-aligned rotations as slide 12 writes them (local to this test: the builders belong to
// the transforms issue).
template <class T>
xform::mat3<T> rx(T a) {
    return {{1, 0, 0}, {0, std::cos(a), std::sin(a)}, {0, -std::sin(a), std::cos(a)}};
}
template <class T>
xform::mat3<T> rz(T a) {
    return {{std::cos(a), std::sin(a), 0}, {-std::sin(a), std::cos(a), 0}, {0, 0, 1}};
}

TYPED_TEST(Rotation, TheMethodFromTheTextGivesTheSameMatrix) {
    using T = TypeParam;
    // slide 19: rotate the axis into the x-y plane (about x), align it with x (about z),
    // rotate theta about x, then undo both.
    xt::rng r(15);
    for (int i = 0; i < 50; ++i) {
        const xform::vec3<T> a = xt::from_ld<T>(r.unit_vector());
        const T theta = static_cast<T>(r.uniform(-3, 3));
        const T alpha = std::atan2(a.z, a.y);             // Rx(-alpha) zeroes z
        const xform::mat3<T> to_plane = rx(-alpha);
        const xform::vec3<T> p = to_plane * a;            // (a.x, sqrt(a.y^2 + a.z^2), 0)
        const T beta = std::atan2(p.y, p.x);              // Rz(-beta) aligns with x
        const xform::mat3<T> align = rz(-beta) * to_plane;
        const xform::mat3<T> m = xform::transpose(align) * rx(theta) * align;
        EXPECT_TRUE(xform::approx_equal(m, xform::mat3_from_axis_angle(a, theta), 16)) << m;
    }
}

TYPED_TEST(Rotation, TheEigenvaluesAreOneAndEToThePlusMinusITheta) {
    using T = TypeParam;
    using C = std::complex<ld>;
    xt::rng r(16);
    for (int i = 0; i < 50; ++i) {
        const xt::lvec3 a = xt::rounded<T>(r.unit_vector());
        const T theta = static_cast<T>(r.uniform(0.1L, 3.0L));
        const xform::mat3<T> m = xform::mat3_from_axis_angle(xt::from_ld<T>(a), theta);
        const xt::lmat3 ml = xt::to_ld(m);
        const xt::lvec3 an = xt::normalize(a);
        // eigenvalue 1 with the axis as eigenvector
        XT_EXPECT_EPS(T, xt::max_abs_diff(ml * an, xt::from_ld<T>(an)), 8);
        // e^{+i theta} with eigenvector u - i (a x u), for u perpendicular to a
        const xt::lvec3 u = xt::normalize(xt::cross(an, xt::lvec3{0.3L, -0.7L, 0.2L}));
        const xt::lvec3 w = xt::cross(an, u);
        const C lambda = std::polar(1.0L, static_cast<ld>(theta));
        const xt::lvec3 mu = ml * u, mw = ml * w;
        for (int k = 0; k < 3; ++k) {
            const C lhs(mu[k], -mw[k]);               // R (u - i w)
            const C rhs = lambda * C(u[k], -w[k]);    // e^{i theta} (u - i w)
            XT_EXPECT_EPS(T, std::abs(lhs - rhs), 8);
        }
        // and the trace is 1 + 2 cos theta (the sum of the three eigenvalues)
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(xform::trace(m)) - (1 + 2 * std::cos(static_cast<ld>(theta)))), 8);
    }
}

// ---- GLM defects recorded in docs/glm.md (asserted so that the record stays true) --------------

TYPED_TEST(Rotation, GlmDefectAxisAngleReturnsPiOverFourOrZero) {
    using T = TypeParam;
    const xform::vec3<T> u = xform::normalize(xform::vec3<T>(1, 2, 3));
    glm::vec<3, T, glm::defaultp> axis;
    T angle;
    for (const T a : {T(0.02), T(1), T(2), T(3.1)}) {
        glm::axisAngle(xform::to_glm(xform::to_mat4(xform::quat_from_axis_angle(u, a))), axis, angle);
        EXPECT_EQ(angle, glm::pi<T>() * T(0.25)) << "GLM's axisAngle at " << a;
        EXPECT_NEAR(xform::to_axis_angle(xform::mat3_from_axis_angle(u, a)).angle, a, 8 * std::numeric_limits<T>::epsilon());
    }
    glm::axisAngle(xform::to_glm(xform::to_mat4(xform::quat_from_axis_angle(u, T(0.004)))), axis, angle);
    EXPECT_EQ(angle, T(0)) << "GLM's axisAngle below 0.005 rad";
    EXPECT_NEAR(xform::to_axis_angle(xform::mat3_from_axis_angle(u, T(0.004))).angle, T(0.004), 8 * std::numeric_limits<T>::epsilon());
}

TYPED_TEST(Rotation, GlmDefectVectorAngleIsZeroAtOneENegEight) {
    using T = TypeParam;
    const glm::vec<3, T, glm::defaultp> a(1, 0, 0), b(std::cos(T(1e-8)), std::sin(T(1e-8)), 0);
    EXPECT_EQ(glm::angle(a, b), T(0));  // acos(dot) of a dot that rounds to 1
    // xform's quaternion angle of the same rotation keeps it
    EXPECT_NEAR(xform::angle(xform::quat_from_axis_angle(xform::vec3<T>(0, 0, 1), T(1e-8))), T(1e-8), T(1e-8) * 2 * std::numeric_limits<T>::epsilon());
}

TEST(RotationGlm, GlmDefectLogOfQuatDropsAnglesBelowEpsInFloat) {
    const float a = 1e-8f;  // a rotation by 1e-8 rad about z
    const glm::quat q = glm::angleAxis(a, glm::vec3(0, 0, 1));
    const glm::quat l = glm::log(q);
    EXPECT_EQ(l.z, 0.0f);  // GLM: |v| < epsilon -> (log w, 0, 0, 0)
    const xform::vec3f v = xform::rotation_vector(xform::from_glm(q));
    EXPECT_NEAR(v.z, a, a * 2e-7f);
}

TYPED_TEST(Rotation, GlmDefectAngleUsesAcosAndLosesSmallAnglesInAxis) {
    using T = TypeParam;
    // glm::axis computes 1/sqrt(1 - w^2): for tiny angles w rounds to 1 and the axis is lost.
    const xform::quat<T> q = xform::quat_from_axis_angle(xform::normalize(xform::vec3<T>(1, 1, 0)), T(1e-9));
    const auto g = glm::axis(xform::to_glm(q));
    EXPECT_EQ(xform::from_glm(g), xform::vec3<T>(0, 0, 1));  // GLM's fallback axis, wrong
    EXPECT_TRUE(xform::approx_equal(xform::axis(q), xform::normalize(xform::vec3<T>(1, 1, 0)), 4));
}

// ---- float exponential maps for |r| <= 6.32: one rounding from double ---------------------------
// quat_from_rotation_vector and mat3_from_rotation_vector (and quat exp) evaluate float inputs
// with |r|^2 <= 40 in double (detail::half_angle_of_square, sin_cos.hpp) and round each
// component once. The claim tested: every component is within half a float ulp of the long
// double exponential of the float input, plus a slack that the polynomials' errors bound
// (sin(theta/2)/theta within 7e-16 plus about 5e-16 of evaluation, cos(theta/2) within 2.3e-16
// plus about 1e-15): 2e-15 |r_i| for the quaternion's vector part and 2e-15 for w; for a matrix
// entry, whose coefficients A = 2 c k and B = 2 k^2 are then within 4e-15 and 2.4e-15, 5e-15
// times the magnitudes of its terms (|r_k| and |r_i r_j| off the diagonal, r_j^2 + r_k^2 on it)
// plus 2e-16 for the roundings of 1 - B (...). A one-ulp error fails wherever the slack is below
// an ulp (all but the few floats nearest 2 pi for x, y, z and nearest pi for w, whose components
// tend to 0), and so does a polynomial off by 1e-13.

using xt::exp_lquat, xt::lmat3, xt::lquat, xt::lvec3, xt::to_lmat3;

using xt::float_ulp, xt::rounded_once_error, xt::small_rotation_vectors, xt::square_in_double;

TEST(RotationExpFloat, QuatAndMatrixAreTheExactExponentialRoundedOnceUpToTwoPi) {
    SCOPED_TRACE(xt::seed_trace());
    xt::rng rng(41);
    const std::vector<xform::vec3f> inputs = small_rotation_vectors(rng);
    ASSERT_GT(inputs.size(), 120000u);
    std::size_t near_two_pi = 0;
    for (const xform::vec3f& v : inputs)
        if (std::fabs(std::sqrt(static_cast<ld>(square_in_double(v))) - 2 * xt::rng::pi()) < 1e-3L) ++near_two_pi;
    EXPECT_GT(near_two_pi, 200u);  // the top of the domain is sampled
    xt::worst_case wq, wm;
    for (const xform::vec3f& r : inputs) {
        const lvec3 rl = xt::to_ld(r);
        const lquat ref = exp_lquat(rl);
        const xform::quat<float> q = xform::quat_from_rotation_vector(r);
        const ld rc[3] = {rl.x, rl.y, rl.z};
        const float qc[4] = {q.x, q.y, q.z, q.w};
        const ld refc[4] = {ref.x, ref.y, ref.z, ref.w};
        for (int i = 0; i < 4; ++i)
            wq.add(rounded_once_error(qc[i], refc[i], i < 3 ? 2e-15L * std::fabs(rc[i]) : 2e-15L), [&] { return xt::str(r); });
        const xform::mat3<float> m = xform::mat3_from_rotation_vector(r);
        const lmat3 refm = to_lmat3(ref);
        for (int c = 0; c < 3; ++c)
            for (int w = 0; w < 3; ++w) {
                const int k = 3 - c - w;  // the third index, for an off-diagonal entry
                const ld terms = c == w ? rc[(c + 1) % 3] * rc[(c + 1) % 3] + rc[(c + 2) % 3] * rc[(c + 2) % 3]
                                        : std::fabs(rc[c] * rc[w]) + std::fabs(rc[k]);
                wm.add(rounded_once_error(m[c][w], refm.c[c][w], 5e-15L * terms + 2e-16L), [&] { return xt::str(r); });
            }
    }
    xt::record_measured("quat_from_rotation_vector<float>, |r|^2 <= 40: ulps beyond the polynomial slack (" + wq.where + ")", wq.err);
    xt::record_measured("mat3_from_rotation_vector<float>, |r|^2 <= 40: ulps beyond the polynomial slack (" + wm.where + ")", wm.err);
    EXPECT_LE(wq.err, 0.5L) << wq.where;
    EXPECT_LE(wm.err, 0.5L) << wm.where;
}

TEST(RotationExpFloat, ZeroTinyAndSubnormalVectorsAreHalvedExactly) {
    // u = 0 gives sin(theta/2)/theta = 1/2 and cos = 1 exactly, and a tiny u changes neither:
    // (r/2, 1) with r/2 rounded once (exact where r/2 is a float).
    for (const float x : {1e-20f, -3e-30f, 1e-38f, 0x1p-148f, -0x1p-149f, 0.0f, -0.0f}) {
        const xform::vec3f r(x, -x, x * 0.5f);
        const xform::quat<float> q = xform::quat_from_rotation_vector(r);
        EXPECT_EQ(q.x, static_cast<float>(static_cast<double>(x) * 0.5)) << x;
        EXPECT_EQ(q.y, static_cast<float>(static_cast<double>(-x) * 0.5)) << x;
        EXPECT_EQ(q.w, 1.0f) << x;
        EXPECT_EQ(std::signbit(q.x), std::signbit(x)) << x;
        const xform::mat3<float> m = xform::mat3_from_rotation_vector(r);
        EXPECT_EQ(m[0][0], 1.0f) << x;
        EXPECT_EQ(m[0][1], r.z) << x;   // b xy + A z, A = 1 and b xy = 0 or below z's rounding
        EXPECT_EQ(m[1][0], -r.z) << x;  // b xy - A z
        EXPECT_EQ(m[0][2], x) << x;     // b xz - A y
    }
}

TEST(RotationExpFloat, HugeFiniteVectorsRaiseNoInvalidOperation) {
    // Outside the polynomial's domain the scalar functions evaluate its coefficients on 0, not on
    // |r|^2 (inf for this r: inf - inf would raise FE_INVALID on a value that is never used). The
    // batch kernels evaluate every lane (their flags are not part of their contract) and hand such
    // elements to the scalar functions: the same results.
    volatile float big = 1e30f;  // not folded at compile time
    const xform::vec3f r(big, -big * 0.5f, 3.0f);
    std::feclearexcept(FE_ALL_EXCEPT);
    const xform::quat<float> q = xform::quat_from_rotation_vector(r);
    const xform::mat3<float> m = xform::mat3_from_rotation_vector(r);
    EXPECT_EQ(std::fetestexcept(FE_INVALID), 0);  // (length's scaled norm may raise FE_OVERFLOW first: not new)
    EXPECT_NEAR(static_cast<double>(xform::norm(q)), 1.0, 1e-6);
    std::vector<xform::vec3f> rs(9, xform::vec3f(0.1f, 0.2f, 0.3f));
    rs[4] = r;
    std::vector<xform::quat<float>> qs(rs.size());
    std::vector<xform::mat3<float>> ms(rs.size());
    xform::quats_from_rotation_vectors(rs.data(), qs.data(), rs.size());
    xform::mat3s_from_rotation_vectors(rs.data(), ms.data(), rs.size());
    EXPECT_EQ(std::memcmp(&qs[4], &q, sizeof q), 0);
    EXPECT_EQ(std::memcmp(&ms[4], &m, sizeof m), 0);
}

TEST(RotationExpFloat, QuatExpWithARealPartIsTheExactExponentialWithinOneAndAHalfUlp) {
    // exp((v, w)), 4 |v|^2 <= 40: E = std::exp(w) in float (glibc: within 0.502 ulp, so a relative
    // 1.004 x 2^-24), times the double coefficients, rounded once. A relative 1.004 x 2^-24 of a
    // component is at most 1.004 ulps at its magnitude, the rounding adds 0.5: 1.504 ulp, beyond
    // the polynomial's slack (2.5e-15 |v_i| E for the vector part: k's 1.2e-15 times |2 v_i|, and
    // the products' roundings; 3e-15 E for w), as quat_exp.hpp documents.
    SCOPED_TRACE(xt::seed_trace());
    xt::rng rng(42);
    xt::worst_case w;
    for (int i = 0; i < 50000; ++i) {
        const xform::vec3f v = xt::from_ld<float>(rng.unit_vector() * rng.uniform(0, std::sqrt(10.0L)));
        const float re = static_cast<float>(rng.uniform(-4, 4));
        if (square_in_double(v * 2.0f) > 40.0) continue;
        const xform::quat<float> e = xform::exp(xform::quat<float>(v, re));
        const lvec3 vl = xt::to_ld(v);
        const ld a = length(vl), ew = std::exp(static_cast<ld>(re));
        const ld s = a == 0 ? 1 : std::sin(a) / a;
        const ld ref[4] = {ew * s * vl.x, ew * s * vl.y, ew * s * vl.z, ew * std::cos(a)};
        const ld slack[4] = {2.5e-15L * ew * std::fabs(vl.x), 2.5e-15L * ew * std::fabs(vl.y),
                             2.5e-15L * ew * std::fabs(vl.z), 3e-15L * ew};
        const float got[4] = {e.x, e.y, e.z, e.w};
        for (int j = 0; j < 4; ++j)
            w.add(rounded_once_error(got[j], ref[j], slack[j]), [&] { return xt::str(v) + " w " + xt::str(re); });
    }
    xt::record_measured("quat exp<float>, |v| <= 3.16, w in [-4, 4]: ulps beyond the polynomial slack (" + w.where + ")", w.err);
    EXPECT_LE(w.err, 1.504L) << w.where;
}
} // namespace
