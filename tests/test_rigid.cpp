// Rigid transforms (include/xform/rigid.hpp): composition order, inverse, matrices both ways,
// point and vector transforms, interpolation and normalization, against long double references
// and GLM (mat4 builders, affineInverse, dual quaternions, gtx/matrix_interpolation).
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/dual_quaternion.hpp>
#include <glm/gtx/matrix_interpolation.hpp>
#include <xform/rigid.hpp>

#include "core_support.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lquat;
using xt::lvec3;
using xt::nan_v, xt::random_unit_quat, xt::random_vec3, xt::record_glm_defect, xt::record_measured, xt::rel_mat_err,
    xt::str, xt::type_name, xt::worst_case;

template <class T>
class Rigid : public ::testing::Test {};
TYPED_TEST_SUITE(Rigid, xt::Scalars, xt::ScalarNames);

template <class T>
xform::rigid<T> random_rigid(xt::rng& r) {
    return {random_unit_quat<T>(r), random_vec3<T>(r)};
}

/// x -> q x q* + t in long double, from the rounded parts.
template <class T>
lvec3 ld_point(const xform::rigid<T>& a, const xform::vec3<T>& p) {
    return xt::rotate(xt::normalize(xt::to_ld(a.rotation)), xt::to_ld(p)) + xt::to_ld(a.translation);
}

/// max_i |ref_i - v_i| / max(1, scale).
template <class T>
ld rel_vec_err(lvec3 ref, const xform::vec3<T>& v, ld scale = 0) {
    return xt::max_abs_diff(ref, v) / std::fmax(1, std::fmax(scale, xt::length(ref)));
}

// ---- the type ------------------------------------------------------------------------------------

TEST(RigidApi, LayoutDefaultAndConstexpr) {
    static_assert(sizeof(xform::rigidf) == 7 * sizeof(float));
    static_assert(sizeof(xform::rigidd) == 7 * sizeof(double));
    static_assert(std::is_trivially_copyable_v<xform::rigidf>);
    static_assert(std::is_standard_layout_v<xform::rigidd>);
    static_assert(std::is_aggregate_v<xform::rigidf>);
    constexpr xform::rigidd id{};
    static_assert(id.rotation.w == 1 && id.translation.x == 0);
    constexpr xform::rigidd a{xform::quatd::from_xyzw(0, 0, 1, 0), {1, 2, 3}};  // pi about z, then (1, 2, 3)
    constexpr xform::vec3d p = a * xform::vec3d(1, 0, 0);
    static_assert(p.x == 0 && p.y == 2 && p.z == 3);
    static_assert((a * id).translation.y == 2 && (id * a).rotation.z == 1);
    static_assert(xform::transform_vector(a, xform::vec3d(0, 1, 0)).y == -1);
    constexpr xform::rigidd ai = xform::inverse(a);
    static_assert((a * ai).translation.x == 0 && (a * ai).translation.y == 0 && (a * ai).rotation.w == 1);
    static_assert(xform::rigidd::identity().rotation.w == 1);
}

// ---- composition, application ---------------------------------------------------------------------

TYPED_TEST(Rigid, CompositionAppliesTheRightOperandFirst) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(301);
    worst_case w;
    for (int i = 0; i < 500; ++i) {
        const xform::rigid<T> a = random_rigid<T>(r), b = random_rigid<T>(r);
        const xform::vec3<T> p = random_vec3<T>(r);
        const lvec3 ref = ld_point(a, xt::from_ld<T>(ld_point(b, p)));
            const ld scale = xt::length(xt::to_ld(p)) + xt::length(xt::to_ld(a.translation)) + xt::length(xt::to_ld(b.translation));
        w.add(rel_vec_err(ref, (a * b) * p, scale) / xt::eps<T>(), [&] { return str(i); });
        EXPECT_TRUE(xform::approx_equal((a * b) * p, a * (b * p), 64));
        EXPECT_LE(rel_mat_err(xform::to_mat4(a * b), xform::to_mat4(a) * xform::to_mat4(b)) / xt::eps<T>(), 64);
    }
    record_measured(std::string("(a * b) * p vs a(b(p)) in long double, ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 4);
}

TYPED_TEST(Rigid, PointAndVectorTransformsAgainstLongDouble) {
    using T = TypeParam;
    xt::rng r(302);
    worst_case wp, wv;
    for (int i = 0; i < 1000; ++i) {
        const xform::rigid<T> a = random_rigid<T>(r);
        const xform::vec3<T> p = random_vec3<T>(r);
        // R p + t can cancel: the error is relative to |p| + |t|, the size of the terms.
        const ld scale = xt::length(xt::to_ld(p)) + xt::length(xt::to_ld(a.translation));
        wp.add(rel_vec_err(ld_point(a, p), xform::transform_point(a, p), scale) / xt::eps<T>(), [&] { return str(i); });
        const lvec3 rv = xt::rotate(xt::normalize(xt::to_ld(a.rotation)), xt::to_ld(p));
        wv.add(rel_vec_err(rv, xform::transform_vector(a, p)) / xt::eps<T>(), [&] { return str(i); });
        // The same formula; FMA contraction may differ per call site.
        EXPECT_LE(rel_vec_err(xt::to_ld(xform::transform_point(a, p)), a * p, scale) / xt::eps<T>(), 4);
        EXPECT_TRUE(xform::approx_equal(xform::transform_point(a, p), xform::transform_point(xform::to_mat4(a), p), 32));
        EXPECT_TRUE(xform::approx_equal(xform::transform_vector(a, p), xform::transform_vector(xform::to_mat4(a), p), 32));
    }
    record_measured(std::string("transform_point vs long double (relative to max(1, |p| + |t|)), ") + type_name<T>(), wp.err);
    record_measured(std::string("transform_vector vs long double, ") + type_name<T>(), wv.err);
    EXPECT_LE(wp.err, 4);
    EXPECT_LE(wv.err, 4);
}

TYPED_TEST(Rigid, MatchesGlmMatricesAndDualQuaternions) {
    using T = TypeParam;
    xt::rng r(303);
    using gq = glm::qua<T, glm::defaultp>;
    using gv = glm::vec<3, T, glm::defaultp>;
    for (int i = 0; i < 200; ++i) {
        const xform::rigid<T> a = random_rigid<T>(r), b = random_rigid<T>(r);
        // to_mat4 is translate(I, t) * mat4_cast(q).
        const auto gm = glm::translate(glm::mat<4, 4, T, glm::defaultp>(T(1)), xform::to_glm(a.translation)) *
                        glm::mat4_cast(xform::to_glm(a.rotation));
        EXPECT_TRUE(xform::approx_equal(xform::to_mat4(a), xform::from_glm(gm), 8));
        // The inverse is GLM's affineInverse of the matrix.
        EXPECT_TRUE(xform::approx_equal(xform::to_mat4(xform::inverse(a)), xform::from_glm(glm::affineInverse(gm)), 64));
        // Composition and the point action agree with GLM's dual quaternions.
        const glm::tdualquat<T, glm::defaultp> da(gq(xform::to_glm(a.rotation)), gv(xform::to_glm(a.translation)));
        const glm::tdualquat<T, glm::defaultp> db(gq(xform::to_glm(b.rotation)), gv(xform::to_glm(b.translation)));
        const xform::vec3<T> p = random_vec3<T>(r);
        EXPECT_TRUE(xform::approx_equal((a * b) * p, xform::from_glm((da * db) * xform::to_glm(p)), 64));
        EXPECT_TRUE(xform::approx_equal(a * p, xform::from_glm(da * xform::to_glm(p)), 32));
    }
}

TYPED_TEST(Rigid, InverseUndoesTheTransform) {
    using T = TypeParam;
    xt::rng r(304);
    worst_case w;
    for (int i = 0; i < 500; ++i) {
        const xform::rigid<T> a = random_rigid<T>(r);
        const xform::rigid<T> e = a * xform::inverse(a);
        EXPECT_TRUE(xform::approx_equal(e, xform::rigid<T>::identity(), 64)) << e.rotation << e.translation;
        EXPECT_TRUE(xform::approx_equal(xform::inverse(a) * a, xform::rigid<T>::identity(), 64));
        const xform::vec3<T> p = random_vec3<T>(r);
        const ld scale = xt::length(xt::to_ld(p)) + xt::length(xt::to_ld(a.translation));
        w.add(rel_vec_err(xt::to_ld(p), xform::inverse(a) * (a * p), scale) / xt::eps<T>(), [&] { return str(i); });
        EXPECT_TRUE(xform::approx_equal(xform::to_mat4(xform::inverse(a)), xform::rigid_inverse(xform::to_mat4(a)), 32));
    }
    record_measured(std::string("inverse(a) * (a * p) vs p, ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 4);
}

// ---- to and from matrices -------------------------------------------------------------------------

TYPED_TEST(Rigid, ToRigidInvertsToMat4) {
    using T = TypeParam;
    xt::rng r(305);
    for (int i = 0; i < 500; ++i) {
        const xform::rigid<T> a = random_rigid<T>(r);
        const xform::mat4<T> m = xform::to_mat4(a);
        EXPECT_EQ(m.row(3), xform::vec4<T>(0, 0, 0, 1));
        const xform::rigid<T> b = xform::to_rigid(m);
        EXPECT_TRUE(xform::approx_equal(a, b, 8));
        EXPECT_GE(b.rotation.w, T(0));
        EXPECT_EQ(b.translation, a.translation);
        const std::optional<xform::rigid<T>> c = xform::try_to_rigid(m);
        ASSERT_TRUE(c.has_value());
        EXPECT_TRUE(xform::approx_equal(c->rotation, b.rotation, 1));
    }
}

TYPED_TEST(Rigid, TryToRigidRejectsWhatIsNotRigid) {
    using T = TypeParam;
    const xform::mat4<T> r0 = xform::rotation_z(T(0.3));
    EXPECT_TRUE(xform::try_to_rigid(r0).has_value());
    EXPECT_FALSE(xform::try_to_rigid(r0 * xform::scaling(T(1.001))).has_value());
    EXPECT_FALSE(xform::try_to_rigid(r0 * xform::scaling(xform::vec3<T>(1, 1, -1))).has_value());  // reflection
    xform::shear_factors<T> h;
    h.xy = T(0.01);
    EXPECT_FALSE(xform::try_to_rigid(r0 * xform::shearing(h)).has_value());
    xform::mat4<T> p = r0;
    p[0].w = T(0.1);
    EXPECT_FALSE(xform::try_to_rigid(p).has_value());
    xform::mat4<T> n = r0;
    n[3].x = nan_v<T>();
    EXPECT_FALSE(xform::try_to_rigid(n).has_value());
    n = r0;
    n[1].y = std::numeric_limits<T>::infinity();
    EXPECT_FALSE(xform::try_to_rigid(n).has_value());
    // Noise within the tolerance is accepted.
    xform::mat4<T> q = r0;
    q[0].x += 4 * std::numeric_limits<T>::epsilon();
    EXPECT_TRUE(xform::try_to_rigid(q).has_value());
}

TYPED_TEST(Rigid, ToRigidOfAScaledMatrixIsUnitButNotMeaningful) {
    using T = TypeParam;
    const xform::mat4<T> m = xform::rotation_z(T(0.3)) * xform::scaling(T(2));
    const xform::rigid<T> a = xform::to_rigid(m);
    EXPECT_NEAR(xform::norm(a.rotation), T(1), 2 * std::numeric_limits<T>::epsilon());
    EXPECT_FALSE(std::isnan(a.rotation.x));
    // NaN gives NaN.
    xform::mat4<T> n;
    n[0].x = nan_v<T>();
    EXPECT_TRUE(std::isnan(xform::to_rigid(n).rotation.w) || std::isnan(xform::to_rigid(n).rotation.x));
}

// ---- interpolation, normalization, comparison --------------------------------------------------------

TYPED_TEST(Rigid, InterpolateIsSlerpAndLerpNotTheScrewMotion) {
    using T = TypeParam;
    xt::rng r(306);
    for (int i = 0; i < 200; ++i) {
        const xform::rigid<T> a = random_rigid<T>(r), b = random_rigid<T>(r);
        EXPECT_EQ(xform::interpolate(a, b, T(0)).rotation, a.rotation);
        EXPECT_EQ(xform::interpolate(a, b, T(0)).translation, a.translation);
        EXPECT_TRUE(xform::approx_equal(xform::interpolate(a, b, T(1)), b, 4));
        const xform::rigid<T> m = xform::interpolate(a, b, T(0.25));
        EXPECT_TRUE(xform::approx_equal(m.rotation, xform::slerp(a.rotation, b.rotation, T(0.25)), 1));
        EXPECT_TRUE(xform::approx_equal(m.translation, xform::lerp(a.translation, b.translation, T(0.25)), 1));
    }
    // A quarter turn about z while moving: the origin moves on the straight line, not on the
    // screw's helix.
    const T h = static_cast<T>(xt::rng::pi() / 4);
    const xform::rigid<T> a{}, b{xform::quat<T>(xform::vec3<T>(0, 0, std::sin(h)), std::cos(h)), {2, 0, 1}};
    const xform::vec3<T> mid = xform::interpolate(a, b, T(0.5)) * xform::vec3<T>();
    EXPECT_TRUE(xform::approx_equal(mid, xform::vec3<T>(1, 0, T(0.5)), 4)) << mid;
}

TYPED_TEST(Rigid, InterpolateAgainstGlmInterpolate) {
    using T = TypeParam;
    // gtx/matrix_interpolation's interpolate(m1, m2, t) also slerps the rotation in the world frame
    // and lerps the translation, through axisAngle (whose defects are in DESIGN.md).
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(307);
    worst_case g;
    int agree = 0, n = 0;
    for (int i = 0; i < 200; ++i) {
        const xform::rigid<T> a = random_rigid<T>(r), b = random_rigid<T>(r);
        const xform::mat4<T> ours = xform::to_mat4(xform::interpolate(a, b, T(0.3)));
        const xform::mat4<T> theirs = xform::from_glm(glm::interpolate(xform::to_glm(xform::to_mat4(a)), xform::to_glm(xform::to_mat4(b)), T(0.3)));
        const ld e = xt::rotation_distance(xt::to_ld(xform::linear_part(ours)), xt::to_ld(xform::linear_part(theirs)));
        g.add(e, [&] { return str(i); });
        agree += e < 1e-3L;
        ++n;
        EXPECT_TRUE(xform::approx_equal(ours[3], theirs[3], 16));
    }
    EXPECT_LT(agree, n);  // recorded, not copied
    // The simplest case: from I to Rz(1) at t = 0.3 GLM turns by 0.3 * pi/4 (axisAngle returns pi/4).
    const xform::mat4<T> rz1 = xform::rotation_z(T(1));
    const xform::mat4<T> gi = xform::from_glm(glm::interpolate(xform::to_glm(xform::mat4<T>::identity()), xform::to_glm(rz1), T(0.3)));
    const T glm_angle = std::atan2(gi[0].y, gi[0].x);
    const xform::rigid<T> ri = xform::interpolate(xform::rigid<T>{}, xform::to_rigid(rz1), T(0.3));
    EXPECT_NEAR(xform::angle(ri.rotation), T(0.3), 4 * std::numeric_limits<T>::epsilon());
    record_glm_defect(std::string("glm::interpolate(m1, m2, 0.3) of rigid matrices, ") + type_name<T>(),
                      "rotation off xform's slerp by up to " + str(static_cast<double>(g.err)) + " rad; within 1e-3 rad for " +
                          std::to_string(agree) + " of " + std::to_string(n) + " random pairs; I to Rz(1) turns by " + str(glm_angle) +
                          " rad instead of 0.3 (axisAngle's pi/4)");
}

TYPED_TEST(Rigid, NormalizeRemovesTheDriftOfManyCompositions) {
    using T = TypeParam;
    xt::rng r(308);
    const xform::rigid<T> step = random_rigid<T>(r);
    xform::rigid<T> a;
    for (int i = 0; i < 100000; ++i) a = step * a;
    const ld drift = xt::unit_norm_error(a.rotation) / xt::eps<T>();
    record_measured(std::string("|1 - |q|| after 1e5 rigid compositions without normalize, ") + type_name<T>(), drift);
    const xform::rigid<T> b = xform::normalize(a);
    EXPECT_LE(xt::unit_norm_error(b.rotation) / xt::eps<T>(), 1);
    EXPECT_EQ(b.translation, a.translation);
    EXPECT_EQ(xform::normalize(xform::rigid<T>{xform::quat<T>::zero(), {1, 2, 3}}).rotation, xform::quat<T>());
    EXPECT_TRUE(std::isnan(xform::normalize(xform::rigid<T>{xform::quat<T>::from_xyzw(nan_v<T>(), 0, 0, 1), {}}).rotation.w));
}

TYPED_TEST(Rigid, ApproxEqualIsUpToTheQuaternionSign) {
    using T = TypeParam;
    const xform::rigid<T> a{xform::normalize(xform::quat<T>::from_xyzw(1, 2, 3, 4)), {1, 2, 3}};
    const xform::rigid<T> b{-a.rotation, a.translation};
    EXPECT_TRUE(xform::approx_equal(a, b));
    EXPECT_EQ(xform::to_mat4(a), xform::to_mat4(b));
    EXPECT_FALSE(xform::approx_equal(a, xform::rigid<T>{a.rotation, {1, 2, T(3.01)}}));
    EXPECT_FALSE(xform::approx_equal(a, xform::rigid<T>{xform::quat<T>(), a.translation}));
    EXPECT_FALSE(xform::approx_equal(a, xform::rigid<T>{a.rotation, {nan_v<T>(), 2, 3}}));
}

} // namespace
