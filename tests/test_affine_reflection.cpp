// Reflections (include/xform/affine.hpp): linear::reflection, reflection through a plane and
// h2d::reflection, against GLM's reflect2D/reflect3D (gtx/transform2) and long double; they
// did not compile in the first affine.hpp (an ambiguous ADL call), so they have a file of
// their own.
#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/matrix_transform_2d.hpp>
#include <glm/gtx/transform2.hpp>

#include "affine_support.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::nan_v, xt::random_unit_vec3, xt::random_vec3;

template <class T>
class Affine : public ::testing::Test {};
TYPED_TEST_SUITE(Affine, xt::Scalars, xt::ScalarNames);

// transform2's reflect3D / reflect2D reflect through a plane (line) through the origin.
TYPED_TEST(Affine, ReflectionsAgreeWithGlmReflect) {
    using T = TypeParam;
    xt::rng r(48);
    for (int i = 0; i < 100; ++i) {
        const xform::vec3<T> n = random_unit_vec3<T>(r);
        const glm::mat<4, 4, T, glm::defaultp> id4(1);
        EXPECT_TRUE(xform::approx_equal(xform::reflection(n, xform::vec3<T>()), xform::from_glm(glm::reflect3D(id4, xform::to_glm(n))), 2));
        EXPECT_TRUE(xform::approx_equal(xform::linear::reflection(n),
                                        xform::linear_part(xform::from_glm(glm::reflect3D(id4, xform::to_glm(n)))), 2));
        const xform::vec2<T> n2 = xform::normalize(n.xy());
        const glm::mat<3, 3, T, glm::defaultp> id3(1);
        EXPECT_TRUE(xform::approx_equal(xform::h2d::reflection(n2, xform::vec2<T>()),
                                        xform::from_glm(glm::reflect2D(id3, glm::vec<3, T, glm::defaultp>(n2.x, n2.y, 0))), 2));
    }
}

// An involution (R R = I), det -1, points on the plane fixed, others mirrored: x - 2 (n.(x - p)) n.
TYPED_TEST(Affine, ReflectionIsAnInvolution) {
    using T = TypeParam;
    xt::rng r(66);
    for (int i = 0; i < 300; ++i) {
        const xform::vec3<T> n = random_unit_vec3<T>(r), p = random_vec3<T>(r, -10, 10);
        const xform::mat4<T> m = xform::reflection(n, p);
        const ld scale = 1 + static_cast<ld>(xform::max_abs(p));
        XT_EXPECT_EPS(T, xt::max_abs(xt::to_lmatn(m * m) - xt::lmat4()) / scale, 16);
        const xform::mat3<T> l = xform::linear::reflection(n);
        XT_EXPECT_EPS(T, xt::max_abs(xt::to_lmatn(l * l) - xt::lmatn<3>()), 6);
    }
}

TYPED_TEST(Affine, ReflectionHasDeterminantMinusOne) {
    using T = TypeParam;
    xt::rng r(67);
    for (int i = 0; i < 300; ++i) {
        const xform::vec3<T> n = random_unit_vec3<T>(r);
        XT_EXPECT_EPS(T, std::fabs(xt::determinant(xt::to_lmatn(xform::linear::reflection(n))) + 1), 8);
        XT_EXPECT_EPS(T, std::fabs(xt::determinant(xt::to_lmatn(xform::reflection(n, random_vec3<T>(r, -5, 5)))) + 1), 8);
    }
}

TYPED_TEST(Affine, ReflectionFixesThePlaneAndMirrorsOtherPoints) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(68);
    for (int i = 0; i < 500; ++i) {
        const xform::vec3<T> n = random_unit_vec3<T>(r), p = random_vec3<T>(r, -10, 10);
        const xform::mat4<T> m = xform::reflection(n, p);
        const xt::lvec3 nl = xt::to_ld(n), pl = xt::to_ld(p);
        // A point on the plane: p plus a vector perpendicular to n (in long double, then rounded).
        const xt::lvec3 u = xt::cross(nl, r.unit_vector()) * 5;
        const xform::vec3<T> on = xt::from_ld<T>(pl + u);
        const ld scale = 1 + static_cast<ld>(xform::max_abs(p)) + 5;
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_ld(on), xform::transform_point(m, on)) / scale, 12);
        const xform::vec3<T> x = random_vec3<T>(r, -10, 10);
        const xt::lvec3 xl = xt::to_ld(x);
        const xt::lvec3 ref = xl - nl * (2 * xt::dot(nl, xl - pl) / xt::dot(nl, nl));
        XT_EXPECT_EPS(T, xt::max_abs_diff(ref, xform::transform_point(m, x)) / (scale + 10), 12);
    }
}

TYPED_TEST(Affine, LinearReflectionNegatesTheNormalAndKeepsThePlane) {
    using T = TypeParam;
    xt::rng r(69);
    for (int i = 0; i < 300; ++i) {
        const xform::vec3<T> n = random_unit_vec3<T>(r);
        const xform::mat3<T> l = xform::linear::reflection(n);
        XT_EXPECT_EPS(T, xt::max_abs_diff(-xt::to_ld(n), l * n), 6);
        const xform::vec3<T> t = xt::from_ld<T>(xt::cross(xt::to_ld(n), r.unit_vector()));
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_ld(t), l * t), 6);
    }
}

TYPED_TEST(Affine, ScalingAlongByMinusOneIsTheReflection) {
    using T = TypeParam;
    xt::rng r(72);
    const xform::vec3<T> n = random_unit_vec3<T>(r);
    EXPECT_EQ(xform::linear::scaling_along(n, T(-1)), xform::linear::reflection(n));
    EXPECT_EQ(xform::scaling_along(n, T(-1)), xform::reflection(n, xform::vec3<T>()));
    EXPECT_EQ(xform::linear::scaling_along(xform::vec3<T>(0, 1, 0), T(3)), xform::linear::scaling(xform::vec3<T>(1, 3, 1)));
}

TYPED_TEST(Affine, ReflectionsAreConstexpr) {
    using T = TypeParam;
    constexpr xform::mat4<T> rf = xform::reflection(xform::vec3<T>(0, 0, 1), xform::vec3<T>(0, 0, 2));
    static_assert(rf[2].z == T(-1) && rf[3].z == T(4), "reflection");
    static_assert(xform::linear::reflection(xform::vec3<T>(1, 0, 0))[0].x == T(-1), "linear reflection");
    SUCCEED();
}

TYPED_TEST(Affine, ReflectionPropagatesNan) {
    using T = TypeParam;
    EXPECT_GT(xt::count_nan(xform::reflection(xform::vec3<T>(nan_v<T>(), 0, 0), xform::vec3<T>())), 0);
    EXPECT_GT(xt::count_nan(xform::linear::reflection(xform::vec3<T>(nan_v<T>(), 0, 0))), 0);
}

} // namespace
