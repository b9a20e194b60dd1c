// Affine transforms (include/xform/affine.hpp): the lecture's matrices entry by entry (slides
// 4-7, 11-12), the builders against GLM and long double references, the post-multiplying
// helpers, applying transforms to points, vectors and normals, rotation about a point,
// reflections and scaling along an axis, angle literals, and NaN propagation.
//
// Index mapping to GLM. Both are column-major: `to_glm(m)[c][r] == m[c][r] == m.at(r, c)`, so
// "GLM r[1][0] = s" is row 0, column 1: the entry that adds s * y to x (h_xy). Verified against
// GLM 0.9.9.8's source in /usr/include/glm:
//   translate(m, v)          <-> glm::translate(m, v)          gtc/matrix_transform: Result[3] = m0 v0 + m1 v1 + m2 v2 + m3
//   scale(m, v)              <-> glm::scale(m, v)              gtc/matrix_transform: Result[i] = m[i] * v[i]
//   rotate(m, a, axis)       <-> glm::rotate(m, a, axis)       returns m * R; GLM normalizes the axis, xform requires unit
//   rotation_x/y/z(a)        <-> glm::eulerAngleX/Y/Z(a)       gtx/euler_angles: same cos/sin in the same places
//   m * h2d::shearing_xy(s)  <-> glm::shearX2D(m, s)           gtx/transform2: r[1][0] = s (row 0, col 1: h_xy, x += s y)
//   m * h2d::shearing_yx(s)  <-> glm::shearY2D(m, s)           gtx/transform2: r[0][1] = s (h_yx)
//   m * h2d::shearing_yx(y)  <-> glm::shearX(m, y)             gtx/matrix_transform_2d: Result[0][1] = y (h_yx, y += y x)
//   m * h2d::shearing_xy(x)  <-> glm::shearY(m, x)             gtx/matrix_transform_2d: Result[1][0] = x (h_xy)
//   shear(m, {yx=s, zx=t})   <-> glm::shearX3D(m, s, t)        gtx/transform2: r[0][1] = s, r[0][2] = t (h_yx, h_zx)
//   shear(m, {xy=s, zy=t})   <-> glm::shearY3D(m, s, t)        r[1][0] = s, r[1][2] = t (h_xy, h_zy)
//   shear(m, {xz=s, yz=t})   <-> glm::shearZ3D(m, s, t)        r[2][0] = s, r[2][1] = t (h_xz, h_yz)
//   h2d::translate/rotate/scale <-> glm::translate/rotate/scale(mat3, ...)  gtx/matrix_transform_2d
//   linear::reflection(n)    <-> glm::mat3(glm::reflect3D(I, n))  gtx/transform2 (plane through the origin)
//   h2d::reflection(n, 0)    <-> glm::reflect2D(I, vec3(n, 0))    gtx/transform2
//   normal_matrix(m) * n     <-> glm::inverseTranspose(glm::mat3(m)) * n   gtc/matrix_inverse
// So GLM's two shear extensions name the same matrix oppositely: transform2's shearX2D shears x
// by y, matrix_transform_2d's shearX shears y by x (as does shearX3D, in y and z).
#include <array>
#include <cmath>
#include <cstdio>
#include <type_traits>
#include <utility>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/matrix_transform_2d.hpp>
#include <glm/gtx/transform2.hpp>

#include "affine_support.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::expect_rows, xt::nan_v, xt::random_affine, xt::random_mat4, xt::random_unit_vec3, xt::random_vec3,
    xt::type_name;

template <class T>
class Affine : public ::testing::Test {};
TYPED_TEST_SUITE(Affine, xt::Scalars, xt::ScalarNames);

// ---- the lecture's matrices, entry by entry -------------------------------------------------------

// Slide 4, 3D: the identity with (tx, ty, tz) in the last column.
TYPED_TEST(Affine, TranslationMatchesSlide4In3D) {
    using T = TypeParam;
    const T tx = T(1.5), ty = T(-2.25), tz = T(7);
    expect_rows<xform::mat4<T>, 4>(xform::translation(xform::vec3<T>(tx, ty, tz)),
                                   {{{1, 0, 0, tx}, {0, 1, 0, ty}, {0, 0, 1, tz}, {0, 0, 0, 1}}});
}

// Slide 4, 2D: [1 0 tx; 0 1 ty; 0 0 1].
TYPED_TEST(Affine, TranslationMatchesSlide4In2D) {
    using T = TypeParam;
    const T tx = T(-3.5), ty = T(0.125);
    expect_rows<xform::mat3<T>, 3>(xform::h2d::translation(xform::vec2<T>(tx, ty)), {{{1, 0, tx}, {0, 1, ty}, {0, 0, 1}}});
}

// Slide 5: diag(sx, sy, sz, 1) and diag(sx, sy, 1); the uniform forms; the 3D linear map.
TYPED_TEST(Affine, ScaleMatchesSlide5) {
    using T = TypeParam;
    const T sx = T(2), sy = T(-0.5), sz = T(3.75);
    expect_rows<xform::mat4<T>, 4>(xform::scaling(xform::vec3<T>(sx, sy, sz)),
                                   {{{sx, 0, 0, 0}, {0, sy, 0, 0}, {0, 0, sz, 0}, {0, 0, 0, 1}}});
    expect_rows<xform::mat3<T>, 3>(xform::linear::scaling(xform::vec3<T>(sx, sy, sz)), {{{sx, 0, 0}, {0, sy, 0}, {0, 0, sz}}});
    expect_rows<xform::mat3<T>, 3>(xform::h2d::scaling(xform::vec2<T>(sx, sy)), {{{sx, 0, 0}, {0, sy, 0}, {0, 0, 1}}});
    expect_rows<xform::mat4<T>, 4>(xform::scaling(sz), {{{sz, 0, 0, 0}, {0, sz, 0, 0}, {0, 0, sz, 0}, {0, 0, 0, 1}}});
    expect_rows<xform::mat3<T>, 3>(xform::linear::scaling(sy), {{{sy, 0, 0}, {0, sy, 0}, {0, 0, sy}}});
    expect_rows<xform::mat3<T>, 3>(xform::h2d::scaling(sx), {{{sx, 0, 0}, {0, sx, 0}, {0, 0, 1}}});
}

// Slides 6-7 with six distinct factors: row 0 is [1 h_xy h_xz], row 1 [h_yx 1 h_yz], row 2
// [h_zx h_zy 1] (slide 7 prints h_zy twice in row 2; DESIGN.md's erratum: the first is h_zx).
TYPED_TEST(Affine, ShearMatchesSlides6And7WithAllSixFactors) {
    using T = TypeParam;
    xform::shear_factors<T> h;
    h.xy = 1, h.xz = 2, h.yx = 3, h.yz = 4, h.zx = 5, h.zy = 6;
    expect_rows<xform::mat4<T>, 4>(xform::shearing(h), {{{1, 1, 2, 0}, {3, 1, 4, 0}, {5, 6, 1, 0}, {0, 0, 0, 1}}});
    expect_rows<xform::mat3<T>, 3>(xform::linear::shearing(h), {{{1, 1, 2}, {3, 1, 4}, {5, 6, 1}}});
}

// h_xy adds h_xy * y to x (the convention), and each single-pair form sets only its entry.
TYPED_TEST(Affine, SinglePairShearHxyAddsHxyTimesYToX) {
    using T = TypeParam;
    const T h = T(0.75);
    const xform::vec3<T> p(2, 4, 8);
    EXPECT_EQ(xform::linear::shearing_xy(h) * p, xform::vec3<T>(2 + h * 4, 4, 8));
    EXPECT_EQ(xform::linear::shearing_xz(h) * p, xform::vec3<T>(2 + h * 8, 4, 8));
    EXPECT_EQ(xform::linear::shearing_yx(h) * p, xform::vec3<T>(2, 4 + h * 2, 8));
    EXPECT_EQ(xform::linear::shearing_yz(h) * p, xform::vec3<T>(2, 4 + h * 8, 8));
    EXPECT_EQ(xform::linear::shearing_zx(h) * p, xform::vec3<T>(2, 4, 8 + h * 2));
    EXPECT_EQ(xform::linear::shearing_zy(h) * p, xform::vec3<T>(2, 4, 8 + h * 4));
    EXPECT_EQ(xform::transform_point(xform::shearing_xy(h), p), xform::vec3<T>(2 + h * 4, 4, 8));
    EXPECT_EQ(xform::transform_point(xform::shearing_zy(h), p), xform::vec3<T>(2, 4, 8 + h * 4));
}

TYPED_TEST(Affine, HomogeneousSinglePairShearsEmbedTheLinearOnes) {
    using T = TypeParam;
    const T h = T(-1.25);
    EXPECT_EQ(xform::shearing_xy(h), xform::mat4<T>(xform::linear::shearing_xy(h)));
    EXPECT_EQ(xform::shearing_xz(h), xform::mat4<T>(xform::linear::shearing_xz(h)));
    EXPECT_EQ(xform::shearing_yx(h), xform::mat4<T>(xform::linear::shearing_yx(h)));
    EXPECT_EQ(xform::shearing_yz(h), xform::mat4<T>(xform::linear::shearing_yz(h)));
    EXPECT_EQ(xform::shearing_zx(h), xform::mat4<T>(xform::linear::shearing_zx(h)));
    EXPECT_EQ(xform::shearing_zy(h), xform::mat4<T>(xform::linear::shearing_zy(h)));
}

// The single-pair forms against GLM's 3D shears on the identity (exact products):
// shearX3D(I, s, t) = {yx = s, zx = t}, shearY3D = {xy = s, zy = t}, shearZ3D = {xz = s, yz = t}.
TYPED_TEST(Affine, SinglePairShearsEqualGlmShear3DOnTheIdentity) {
    using T = TypeParam;
    const glm::mat<4, 4, T, glm::defaultp> id(1);
    const T s = T(0.375);
    EXPECT_EQ(xform::shearing_yx(s), xform::from_glm(glm::shearX3D(id, s, T(0))));
    EXPECT_EQ(xform::shearing_zx(s), xform::from_glm(glm::shearX3D(id, T(0), s)));
    EXPECT_EQ(xform::shearing_xy(s), xform::from_glm(glm::shearY3D(id, s, T(0))));
    EXPECT_EQ(xform::shearing_zy(s), xform::from_glm(glm::shearY3D(id, T(0), s)));
    EXPECT_EQ(xform::shearing_xz(s), xform::from_glm(glm::shearZ3D(id, s, T(0))));
    EXPECT_EQ(xform::shearing_yz(s), xform::from_glm(glm::shearZ3D(id, T(0), s)));
}

// Slide 6, 2D: [1 h_xy 0; h_yx 1 0; 0 0 1].
TYPED_TEST(Affine, Shear2DMatchesSlide6) {
    using T = TypeParam;
    expect_rows<xform::mat3<T>, 3>(xform::h2d::shearing(T(0.5), T(-2)), {{{1, T(0.5), 0}, {T(-2), 1, 0}, {0, 0, 1}}});
    expect_rows<xform::mat3<T>, 3>(xform::h2d::shearing_xy(T(3)), {{{1, 3, 0}, {0, 1, 0}, {0, 0, 1}}});
    expect_rows<xform::mat3<T>, 3>(xform::h2d::shearing_yx(T(3)), {{{1, 0, 0}, {3, 1, 0}, {0, 0, 1}}});
    EXPECT_EQ(xform::h2d::transform_point(xform::h2d::shearing_xy(T(3)), xform::vec2<T>(1, 2)), xform::vec2<T>(7, 2));
}

// Slide 12: Rx = [1 0 0; 0 c -s; 0 s c], Ry = [c 0 s; 0 1 0; -s 0 c], Rz = [c -s 0; s c 0; 0 0 1],
// with c and s the cosine and sine of the angle in T: every entry exact.
TYPED_TEST(Affine, AxisRotationsMatchSlide12) {
    using T = TypeParam;
    for (const T a : {T(0.3), T(-1.2), T(2.5), T(4)}) {
        const T c = std::cos(a), s = std::sin(a);
        expect_rows<xform::mat3<T>, 3>(xform::linear::rotation_x(a), {{{1, 0, 0}, {0, c, -s}, {0, s, c}}});
        expect_rows<xform::mat3<T>, 3>(xform::linear::rotation_y(a), {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}});
        expect_rows<xform::mat3<T>, 3>(xform::linear::rotation_z(a), {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}});
        expect_rows<xform::mat4<T>, 4>(xform::rotation_x(a), {{{1, 0, 0, 0}, {0, c, -s, 0}, {0, s, c, 0}, {0, 0, 0, 1}}});
        expect_rows<xform::mat4<T>, 4>(xform::rotation_y(a), {{{c, 0, s, 0}, {0, 1, 0, 0}, {-s, 0, c, 0}, {0, 0, 0, 1}}});
        expect_rows<xform::mat4<T>, 4>(xform::rotation_z(a), {{{c, -s, 0, 0}, {s, c, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}});
    }
}

// Slide 11: the 2D rotation [c -s; s c] in homogeneous form.
TYPED_TEST(Affine, Rotation2DMatchesSlide11) {
    using T = TypeParam;
    for (const T a : {T(0.3), T(-1.2), T(2.5)}) {
        const T c = std::cos(a), s = std::sin(a);
        expect_rows<xform::mat3<T>, 3>(xform::h2d::rotation(a), {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}});
    }
}

// ---- active, right-handed rotations ------------------------------------------------------------

TYPED_TEST(Affine, RotationZOf90DegreesMapsXToY) {
    using T = TypeParam;
    const T q = xform::half_pi_v<T>;
    EXPECT_TRUE(xform::approx_equal(xform::transform_vector(xform::rotation_z(q), xform::vec3<T>(1, 0, 0)), xform::vec3<T>(0, 1, 0), 1));
    EXPECT_TRUE(xform::approx_equal(xform::linear::rotation_z(q) * xform::vec3<T>(0, 1, 0), xform::vec3<T>(-1, 0, 0), 1));
}
TYPED_TEST(Affine, RotationXOf90DegreesMapsYToZ) {
    using T = TypeParam;
    const T q = xform::half_pi_v<T>;
    EXPECT_TRUE(xform::approx_equal(xform::transform_vector(xform::rotation_x(q), xform::vec3<T>(0, 1, 0)), xform::vec3<T>(0, 0, 1), 1));
    EXPECT_TRUE(xform::approx_equal(xform::linear::rotation_x(q) * xform::vec3<T>(0, 0, 1), xform::vec3<T>(0, -1, 0), 1));
}
TYPED_TEST(Affine, RotationYOf90DegreesMapsZToX) {
    using T = TypeParam;
    const T q = xform::half_pi_v<T>;
    EXPECT_TRUE(xform::approx_equal(xform::transform_vector(xform::rotation_y(q), xform::vec3<T>(0, 0, 1)), xform::vec3<T>(1, 0, 0), 1));
    EXPECT_TRUE(xform::approx_equal(xform::linear::rotation_y(q) * xform::vec3<T>(1, 0, 0), xform::vec3<T>(0, 0, -1), 1));
}
TYPED_TEST(Affine, Rotation2DOf90DegreesIsCounterClockwise) {
    using T = TypeParam;
    const T q = xform::half_pi_v<T>;
    EXPECT_TRUE(xform::approx_equal(xform::h2d::transform_vector(xform::h2d::rotation(q), xform::vec2<T>(1, 0)), xform::vec2<T>(0, 1), 1));
}

// The general rotation about an axis agrees with the axis rotations and with long double Rodrigues.
TYPED_TEST(Affine, RotationAboutAnAxisMatchesLongDoubleRodrigues) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(41);
    ld worst = 0;
    for (int i = 0; i < 1000; ++i) {
        const xform::vec3<T> axis = random_unit_vec3<T>(r);
        const T a = static_cast<T>(r.uniform(-7, 7));
        const xt::lmat3 ref = xt::rodrigues(xt::normalize(xt::to_ld(axis)), static_cast<ld>(a));
        const ld e = xt::max_abs_diff(ref, xform::linear::rotation(axis, a));
        worst = std::fmax(worst, e / xt::eps<T>());
        XT_EXPECT_EPS(T, e, 8);
        EXPECT_TRUE(xform::approx_equal(xform::linear_part(xform::rotation(axis, a)), xform::linear::rotation(axis, a), 1));
    }
    std::printf("[measured] rotation(axis, angle)<%s>: worst entry error %.2Lf eps\n", type_name<T>(), worst);
    const T a = T(0.7);
    EXPECT_TRUE(xform::approx_equal(xform::rotation(xform::vec3<T>(1, 0, 0), a), xform::rotation_x(a), 2));
    EXPECT_TRUE(xform::approx_equal(xform::rotation(xform::vec3<T>(0, 1, 0), a), xform::rotation_y(a), 2));
    EXPECT_TRUE(xform::approx_equal(xform::rotation(xform::vec3<T>(0, 0, 1), a), xform::rotation_z(a), 2));
}

// ---- angle literals and the angle type ------------------------------------------------------------

template <class A, class = void>
struct can_rotation_x : std::false_type {};
template <class A>
struct can_rotation_x<A, std::void_t<decltype(xform::rotation_x(std::declval<A>()))>> : std::true_type {};
template <class A, class = void>
struct can_linear_rotation_z : std::false_type {};
template <class A>
struct can_linear_rotation_z<A, std::void_t<decltype(xform::linear::rotation_z(std::declval<A>()))>> : std::true_type {};
template <class A, class = void>
struct can_h2d_rotation : std::false_type {};
template <class A>
struct can_h2d_rotation<A, std::void_t<decltype(xform::h2d::rotation(std::declval<A>()))>> : std::true_type {};
template <class V, class A, class = void>
struct can_rotation_about : std::false_type {};
template <class V, class A>
struct can_rotation_about<V, A, std::void_t<decltype(xform::rotation(std::declval<V>(), std::declval<A>()))>> : std::true_type {};

// rotation_x(1) (an int) must not compile: the angle's type picks T, and int is not an angle.
static_assert(!can_rotation_x<int>::value, "rotation_x(int) must not compile");
static_assert(!can_rotation_x<long>::value, "rotation_x(long) must not compile");
static_assert(!can_rotation_x<long double>::value, "rotation_x(long double) must not compile");
static_assert(!can_linear_rotation_z<int>::value, "linear::rotation_z(int) must not compile");
static_assert(!can_h2d_rotation<int>::value, "h2d::rotation(int) must not compile");
static_assert(can_rotation_x<float>::value && can_rotation_x<double>::value, "rotation_x(T) compiles");
static_assert(can_rotation_x<xform::deg<double>>::value && can_rotation_x<xform::rad<float>>::value, "rotation_x(angle) compiles");
// A double angle never silently narrows to a float rotation.
static_assert(!can_rotation_about<xform::vec3<float>, xform::deg<double>>::value, "deg<double> must not become float");
static_assert(can_rotation_about<xform::vec3<float>, xform::deg<float>>::value, "deg<float> converts for a float axis");

TEST(AffineAngles, RotationXOf90DegLiteralIsDoubleAndEqualsRadians) {
    using namespace xform::literals;
    static_assert(std::is_same_v<decltype(xform::rotation_x(90_deg)), xform::mat4<double>>, "90_deg gives double");
    EXPECT_EQ(xform::rotation_x(90_deg), xform::rotation_x(xform::radians(90.0)));
    EXPECT_EQ(xform::linear::rotation_y(45.5_deg), xform::linear::rotation_y(xform::radians(45.5)));
    EXPECT_EQ(xform::rotation_z(1.5_rad), xform::rotation_z(1.5));
    EXPECT_TRUE(xform::approx_equal(xform::rotation_x(90_deg), xform::rotation_x(xform::half_pi_v<double>), 1));
}
TEST(AffineAngles, RotationXOf90DegfLiteralIsFloatAndEqualsRadians) {
    using namespace xform::literals;
    static_assert(std::is_same_v<decltype(xform::rotation_x(90_degf)), xform::mat4<float>>, "90_degf gives float");
    static_assert(std::is_same_v<decltype(xform::h2d::rotation(30_degf)), xform::mat3<float>>, "h2d float");
    EXPECT_EQ(xform::rotation_x(90_degf), xform::rotation_x(xform::radians(90.0f)));
    EXPECT_EQ(xform::h2d::rotation(30_degf), xform::h2d::rotation(xform::radians(30.0f)));
    EXPECT_EQ(xform::rotation_y(0.25_radf), xform::rotation_y(0.25f));
    EXPECT_TRUE(xform::approx_equal(xform::rotation_x(90_degf), xform::rotation_x(xform::half_pi_v<float>), 1));
}
TEST(AffineAngles, DegreeLiteralsConvertWhereAnAngleParameterIsAPlainT) {
    using namespace xform::literals;
    const xform::vec3d axis(0, 0, 1);
    // (Within 1 eps rather than bitwise: FMA contraction may differ between the two call sites.)
    EXPECT_TRUE(xform::approx_equal(xform::rotation(axis, 90_deg), xform::rotation(axis, xform::radians(90.0)), 1));
    EXPECT_TRUE(xform::approx_equal(xform::rotate(xform::mat4f(), 90_degf, xform::vec3f(1, 0, 0)),
                                    xform::rotate(xform::mat4f(), xform::radians(90.0f), xform::vec3f(1, 0, 0)), 1));
    EXPECT_TRUE(xform::approx_equal(xform::h2d::rotation_about_point(90_deg, xform::vec2d(1, 2)),
                                    xform::h2d::rotation_about_point(xform::radians(90.0), xform::vec2d(1, 2)), 1));
}

// ---- against GLM ------------------------------------------------------------------------------------

// glm::eulerAngleX/Y/Z compute the same cos and sin and put them in the same places.
TYPED_TEST(Affine, AxisRotationsEqualGlmEulerAngles) {
    using T = TypeParam;
    for (const T a : {T(0.3), T(-1.2), T(2.5), T(-3), T(6)}) {
        EXPECT_EQ(xform::rotation_x(a), xform::from_glm(glm::eulerAngleX(a))) << a;
        EXPECT_EQ(xform::rotation_y(a), xform::from_glm(glm::eulerAngleY(a))) << a;
        EXPECT_EQ(xform::rotation_z(a), xform::from_glm(glm::eulerAngleZ(a))) << a;
    }
}

TYPED_TEST(Affine, TranslationAndScaleEqualGlmOnTheIdentity) {
    using T = TypeParam;
    const xform::vec3<T> v(T(1.5), T(-2), T(0.25));
    const glm::mat<4, 4, T, glm::defaultp> id(1);
    EXPECT_EQ(xform::translation(v), xform::from_glm(glm::translate(id, xform::to_glm(v))));
    EXPECT_EQ(xform::scaling(v), xform::from_glm(glm::scale(id, xform::to_glm(v))));
}

TYPED_TEST(Affine, TranslateScaleRotateAgreeWithGlmOnRandomMatrices) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(42);
    for (int i = 0; i < 500; ++i) {
        const xform::mat4<T> m = random_mat4<T>(r);
        const auto g = xform::to_glm(m);
        const xform::vec3<T> v = random_vec3<T>(r, -5, 5);
        // Same sums in the same order: equal up to FMA contraction.
        EXPECT_TRUE(xform::approx_equal(xform::translate(m, v), xform::from_glm(glm::translate(g, xform::to_glm(v))), 2));
        EXPECT_EQ(xform::scale(m, v), xform::from_glm(glm::scale(g, xform::to_glm(v))));
        const xform::vec3<T> axis = random_unit_vec3<T>(r);
        const T a = static_cast<T>(r.uniform(-3.2L, 3.2L));
        EXPECT_TRUE(xform::approx_equal(xform::rotate(m, a, axis), xform::from_glm(glm::rotate(g, a, xform::to_glm(axis))), 16))
            << "angle " << a;
    }
}

// glm::rotate(I, a, axis) and rotation(axis, a) against long double: both within a few eps; GLM's
// c + (1 - c) a a^T form is also accurate in absolute terms.
TYPED_TEST(Affine, RotationAndGlmRotateAgreeWithLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(43);
    ld worst_x = 0, worst_g = 0;
    const glm::mat<4, 4, T, glm::defaultp> id(1);
    for (int i = 0; i < 1000; ++i) {
        const xform::vec3<T> axis = random_unit_vec3<T>(r);
        const T a = static_cast<T>(r.uniform(-3.2L, 3.2L));
        const xt::lmat4 ref = xt::affine_lmat4(xt::rodrigues(xt::normalize(xt::to_ld(axis)), static_cast<ld>(a)));
        worst_x = std::fmax(worst_x, xt::max_abs_diff(ref, xform::rotation(axis, a)) / xt::eps<T>());
        worst_g = std::fmax(worst_g, xt::max_abs_diff(ref, xform::from_glm(glm::rotate(id, a, xform::to_glm(axis)))) / xt::eps<T>());
    }
    std::printf("[measured] rotation vs glm::rotate<%s>: worst entry error xform %.2Lf eps, GLM %.2Lf eps\n", type_name<T>(), worst_x, worst_g);
    EXPECT_LE(worst_x, 8.0L);
    EXPECT_LE(worst_g, 16.0L);
}

// transform2's shearX2D(m, s) is m * shearing_xy(s) (x += s y); shearY2D is h_yx.
TYPED_TEST(Affine, GlmShearX2DSetsHxyAndShearY2DSetsHyx) {
    using T = TypeParam;
    xt::rng r(44);
    const xform::mat3<T> m = xform::linear_part(random_mat4<T>(r));
    const T s = T(0.625);
    // Products: equal up to FMA contraction.
    EXPECT_TRUE(xform::approx_equal(xform::from_glm(glm::shearX2D(xform::to_glm(m), s)), m * xform::h2d::shearing_xy(s), 2));
    EXPECT_TRUE(xform::approx_equal(xform::from_glm(glm::shearY2D(xform::to_glm(m), s)), m * xform::h2d::shearing_yx(s), 2));
    const glm::mat<3, 3, T, glm::defaultp> id(1);
    EXPECT_EQ(xform::from_glm(glm::shearX2D(id, s)), xform::h2d::shearing_xy(s));
}

// matrix_transform_2d's shearX(m, y) is the opposite pair: m * shearing_yx(y) (y += y_factor x).
TYPED_TEST(Affine, GlmMatrixTransform2DShearXSetsHyx) {
    using T = TypeParam;
    xt::rng r(45);
    const xform::mat3<T> m = xform::linear_part(random_mat4<T>(r));
    const T s = T(-1.5);
    EXPECT_TRUE(xform::approx_equal(xform::from_glm(glm::shearX(xform::to_glm(m), s)), m * xform::h2d::shearing_yx(s), 2));
    EXPECT_TRUE(xform::approx_equal(xform::from_glm(glm::shearY(xform::to_glm(m), s)), m * xform::h2d::shearing_xy(s), 2));
    const glm::mat<3, 3, T, glm::defaultp> id(1);
    EXPECT_EQ(xform::from_glm(glm::shearX(id, s)), xform::h2d::shearing_yx(s));
}

// shearX3D(m, s, t) shears y and z by x: h_yx = s, h_zx = t; shearY3D and shearZ3D likewise.
TYPED_TEST(Affine, GlmShear3DSetsTheFactorsOfOneSourceAxis) {
    using T = TypeParam;
    xt::rng r(46);
    const xform::mat4<T> m = random_mat4<T>(r);
    const auto g = xform::to_glm(m);
    const T s = T(0.5), t = T(-0.75);
    xform::shear_factors<T> hx, hy, hz;
    hx.yx = s, hx.zx = t;
    hy.xy = s, hy.zy = t;
    hz.xz = s, hz.yz = t;
    EXPECT_TRUE(xform::approx_equal(xform::from_glm(glm::shearX3D(g, s, t)), xform::shear(m, hx), 2));
    EXPECT_TRUE(xform::approx_equal(xform::from_glm(glm::shearY3D(g, s, t)), xform::shear(m, hy), 2));
    EXPECT_TRUE(xform::approx_equal(xform::from_glm(glm::shearZ3D(g, s, t)), xform::shear(m, hz), 2));
    // On the identity the product is exact: the entries are where the mapping says.
    const glm::mat<4, 4, T, glm::defaultp> id(1);
    EXPECT_EQ(xform::from_glm(glm::shearX3D(id, s, t)), xform::shearing(hx));
    EXPECT_EQ(xform::from_glm(glm::shearY3D(id, s, t)), xform::shearing(hy));
    EXPECT_EQ(xform::from_glm(glm::shearZ3D(id, s, t)), xform::shearing(hz));
}

TYPED_TEST(Affine, H2dHelpersAgreeWithGlmMatrixTransform2D) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(47);
    for (int i = 0; i < 300; ++i) {
        const xform::mat3<T> m = xform::linear_part(random_mat4<T>(r));
        const auto g = xform::to_glm(m);
        const xform::vec2<T> v(static_cast<T>(r.uniform(-5, 5)), static_cast<T>(r.uniform(-5, 5)));
        const T a = static_cast<T>(r.uniform(-3.2L, 3.2L));
        EXPECT_TRUE(xform::approx_equal(xform::h2d::translate(m, v), xform::from_glm(glm::translate(g, xform::to_glm(v))), 2));
        EXPECT_EQ(xform::h2d::scale(m, v), xform::from_glm(glm::scale(g, xform::to_glm(v))));
        EXPECT_TRUE(xform::approx_equal(xform::h2d::rotate(m, a), xform::from_glm(glm::rotate(g, a)), 2));
    }
    const glm::mat<3, 3, T, glm::defaultp> id(1);
    const xform::vec2<T> t(T(3), T(-4));
    EXPECT_EQ(xform::h2d::translation(t), xform::from_glm(glm::translate(id, xform::to_glm(t))));
    EXPECT_EQ(xform::h2d::scaling(t), xform::from_glm(glm::scale(id, xform::to_glm(t))));
    EXPECT_EQ(xform::h2d::rotation(T(0.8)), xform::from_glm(glm::rotate(id, T(0.8))));
}

TYPED_TEST(Affine, TransformNormalAgreesWithGlmInverseTranspose) {
    using T = TypeParam;
    xt::rng r(49);
    for (int i = 0; i < 300; ++i) {
        const xform::mat4<T> m = random_affine<T>(r);
        const xform::vec3<T> n = random_unit_vec3<T>(r);
        const auto g = glm::inverseTranspose(glm::mat<3, 3, T, glm::defaultp>(xform::to_glm(m))) * xform::to_glm(n);
        const xform::vec3<T> x = xform::transform_normal(m, n);
        const ld k = xt::cond_inf(xt::to_lmatn(xform::linear_part(m)));
        EXPECT_LE(static_cast<ld>(xform::max_abs(x - xform::from_glm(g))) / (xt::eps<T>() * k * static_cast<ld>(xform::max_abs(x))), 16.0L);
    }
}

// ---- post-multiplying helpers: the new transform applies first ------------------------------------

TYPED_TEST(Affine, TranslateIsMTimesTranslation) {
    using T = TypeParam;
    xt::rng r(50);
    for (int i = 0; i < 300; ++i) {
        const xform::mat4<T> m = random_mat4<T>(r);
        const xform::vec3<T> t = random_vec3<T>(r, -10, 10);
        // Column 3 is ((m0 tx + m1 ty) + m2 tz) + m3 either way, the product's own order and
        // contraction on one side (its SIMD kernel where it runs), translate's on the other: equal
        // where nothing fuses; else each side, fused or not, is within 4 roundings of eps/2 of the
        // terms' magnitude S (the 4-term sum's bound), so the two are within 4 eps of S (a sum that
        // cancels keeps only that); columns 0-2 are m's (times 1 plus exact zeros) both ways.
        xform::mat4<T> scale = xform::mat4<T>::zero();
        for (int c = 0; c < 3; ++c) scale[c] = xform::cwise_abs(m[c]);
        scale[3] = xform::cwise_abs(m[0]) * std::fabs(t.x) + xform::cwise_abs(m[1]) * std::fabs(t.y) + xform::cwise_abs(m[2]) * std::fabs(t.z) + xform::cwise_abs(m[3]);
        XT_EXPECT_EQ_UP_TO_FMA(T, xform::translate(m, t), m * xform::translation(t), scale, 4);
    }
}
TYPED_TEST(Affine, ScaleIsMTimesScaling) {
    using T = TypeParam;
    xt::rng r(51);
    for (int i = 0; i < 300; ++i) {
        const xform::mat4<T> m = random_mat4<T>(r);
        const xform::vec3<T> s = random_vec3<T>(r, -10, 10);
        EXPECT_EQ(xform::scale(m, s), m * xform::scaling(s));
    }
}
TYPED_TEST(Affine, RotateIsMTimesRotation) {
    using T = TypeParam;
    xt::rng r(52);
    for (int i = 0; i < 300; ++i) {
        const xform::mat4<T> m = random_mat4<T>(r);
        const xform::vec3<T> axis = random_unit_vec3<T>(r);
        const T a = static_cast<T>(r.uniform(-4, 4));
        // The same product; within 2 eps since FMA contraction may differ between call sites.
        EXPECT_TRUE(xform::approx_equal(xform::rotate(m, a, axis), m * xform::rotation(axis, a), 2));
    }
}
TYPED_TEST(Affine, ShearIsMTimesShearing) {
    using T = TypeParam;
    xt::rng r(53);
    for (int i = 0; i < 300; ++i) {
        const xform::mat4<T> m = random_mat4<T>(r);
        xform::shear_factors<T> h;
        h.xy = static_cast<T>(r.uniform(-1, 1)), h.xz = static_cast<T>(r.uniform(-1, 1)), h.yx = static_cast<T>(r.uniform(-1, 1));
        h.yz = static_cast<T>(r.uniform(-1, 1)), h.zx = static_cast<T>(r.uniform(-1, 1)), h.zy = static_cast<T>(r.uniform(-1, 1));
        EXPECT_TRUE(xform::approx_equal(xform::shear(m, h), m * xform::shearing(h), 2));  // FMA: see RotateIsMTimesRotation
    }
}
TYPED_TEST(Affine, H2dTranslateScaleRotateAreMTimesTheBuilders) {
    using T = TypeParam;
    xt::rng r(54);
    for (int i = 0; i < 300; ++i) {
        const xform::mat3<T> m = xform::linear_part(random_mat4<T>(r));
        const xform::vec2<T> v(static_cast<T>(r.uniform(-5, 5)), static_cast<T>(r.uniform(-5, 5)));
        const T a = static_cast<T>(r.uniform(-4, 4));
        // The same sums m0 v.x + m1 v.y + m2 at two call sites: bitwise equal, unless the compiler
        // contracts them differently: a product fused into the first sum, then 2 roundings, 2.5 eps
        // of each row's sum |terms| (measured 1.98 with one side fully contracted, the other not).
        std::array<xt::ld, 9> scale{};  // columns 0 and 1 are copied, exactly
        for (int rr = 0; rr < 3; ++rr)
            scale[static_cast<std::size_t>(6 + rr)] = std::fabs(static_cast<xt::ld>(m[0][rr]) * static_cast<xt::ld>(v.x)) +
                                                      std::fabs(static_cast<xt::ld>(m[1][rr]) * static_cast<xt::ld>(v.y)) +
                                                      std::fabs(static_cast<xt::ld>(m[2][rr]));
        XT_EXPECT_EQ_UP_TO_FMA(T, xform::h2d::translate(m, v), m * xform::h2d::translation(v), scale, 2.5);
        EXPECT_EQ(xform::h2d::scale(m, v), m * xform::h2d::scaling(v));
        EXPECT_TRUE(xform::approx_equal(xform::h2d::rotate(m, a), m * xform::h2d::rotation(a), 2));
    }
}
// The helper's transform applies first: translate(scaling(2), t) moves a point by t, then scales.
TYPED_TEST(Affine, PostMultipliedTransformAppliesFirst) {
    using T = TypeParam;
    const xform::mat4<T> m = xform::translate(xform::scaling(T(2)), xform::vec3<T>(1, 2, 3));
    EXPECT_EQ(xform::transform_point(m, xform::vec3<T>(0, 0, 0)), xform::vec3<T>(2, 4, 6));
    const xform::mat3<T> m2 = xform::h2d::translate(xform::h2d::scaling(T(2)), xform::vec2<T>(1, 2));
    EXPECT_EQ(xform::h2d::transform_point(m2, xform::vec2<T>(0, 0)), xform::vec2<T>(2, 4));
}

// ---- applying transforms ------------------------------------------------------------------------

// (m (p, 1)).xyz against long double, error relative to sum_k |m_ik| |p_k| + |t_i|.
TYPED_TEST(Affine, TransformPointMatchesLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(55);
    for (int i = 0; i < 1000; ++i) {
        const xform::mat4<T> m = random_affine<T>(r);
        const xform::vec3<T> p = random_vec3<T>(r, -100, 100);
        const xt::lmat4 a = xt::to_lmatn(m);
        const xform::vec3<T> x = xform::transform_point(m, p);
        for (int row = 0; row < 3; ++row) {
            ld ref = a.at(row, 3), mag = std::fabs(a.at(row, 3));
            for (int k = 0; k < 3; ++k) ref += a.at(row, k) * static_cast<ld>(p[k]), mag += std::fabs(a.at(row, k) * static_cast<ld>(p[k]));
            XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(x[row]) - ref) / mag, 3) << "row " << row;
        }
    }
}

// Translation does not apply to directions.
TYPED_TEST(Affine, TransformVectorIgnoresTranslation) {
    using T = TypeParam;
    xt::rng r(56);
    for (int i = 0; i < 300; ++i) {
        const xform::mat4<T> m = random_affine<T>(r);
        const xform::vec3<T> v = random_vec3<T>(r, -10, 10);
        xform::mat4<T> no_t = m;
        no_t[3] = xform::vec4<T>(0, 0, 0, 1);
        EXPECT_EQ(xform::transform_vector(m, v), xform::transform_vector(no_t, v));
        EXPECT_TRUE(xform::approx_equal(xform::transform_vector(m, v), xform::linear_part(m) * v, 2));
        EXPECT_EQ(xform::transform_vector(xform::translation(v), v), v);
    }
}

// Documented: transform_point does not read the last row (use project_point for projective m).
TYPED_TEST(Affine, TransformPointIgnoresTheLastRow) {
    using T = TypeParam;
    xt::rng r(57);
    const xform::mat4<T> m = random_affine<T>(r);
    xform::mat4<T> junk = m;
    junk[0].w = T(5), junk[1].w = T(-1), junk[2].w = T(2), junk[3].w = T(9);
    const xform::vec3<T> p(1, 2, 3);
    EXPECT_EQ(xform::transform_point(junk, p), xform::transform_point(m, p));
}

// (m (p, 1)).xyz / w against long double for a general projective m.
TYPED_TEST(Affine, ProjectPointDividesByW) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(58);
    int checked = 0;
    for (int i = 0; i < 2000; ++i) {
        const xform::mat4<T> m = random_mat4<T>(r);
        const xform::vec3<T> p = random_vec3<T>(r, -2, 2);
        const xt::lmat4 a = xt::to_lmatn(m);
        xt::lvec4 h, mag;
        for (int row = 0; row < 4; ++row) {
            h[row] = a.at(row, 3), mag[row] = std::fabs(a.at(row, 3));
            for (int k = 0; k < 3; ++k) h[row] += a.at(row, k) * static_cast<ld>(p[k]), mag[row] += std::fabs(a.at(row, k) * static_cast<ld>(p[k]));
        }
        if (std::fabs(h[3]) < 0.1L * mag[3]) continue;  // keep w away from cancellation
        ++checked;
        const xform::vec3<T> x = xform::project_point(m, p);
        for (int row = 0; row < 3; ++row) {
            const ld ref = h[row] / h[3];
            const ld bound = (mag[row] / std::fabs(h[3]) + std::fabs(ref) * mag[3] / std::fabs(h[3]));
            XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(x[row]) - ref) / bound, 4) << "row " << row;
        }
    }
    EXPECT_GT(checked, 1000);
    // An affine m has w = 1: project_point is transform_point.
    const xform::mat4<T> aff = random_affine<T>(r);
    EXPECT_TRUE(xform::approx_equal(xform::project_point(aff, xform::vec3<T>(1, -2, 3)), xform::transform_point(aff, xform::vec3<T>(1, -2, 3)), 2));
}

// Documented: at w == 0 the division gives infinities or NaN.
TYPED_TEST(Affine, ProjectPointAtWZeroIsNonFinite) {
    using T = TypeParam;
    xform::mat4<T> m;
    m[2].w = T(1);
    m[3].w = T(0);  // w = z
    const xform::vec3<T> x = xform::project_point(m, xform::vec3<T>(1, 0, 0));
    EXPECT_TRUE(std::isinf(x.x));
    EXPECT_TRUE(std::isnan(x.y) && std::isnan(x.z));  // 0 / 0
}

// The normal matrix keeps normals perpendicular to the transformed tangents under non-uniform
// scale and shear: cos(angle(n', t')) within a few eps times the condition of the linear part.
TYPED_TEST(Affine, TransformedNormalStaysPerpendicularToTransformedTangents) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(59);
    ld worst = 0;
    for (int i = 0; i < 1000; ++i) {
        const xform::mat4<T> m = random_affine<T>(r);
        const xform::vec3<T> n = random_unit_vec3<T>(r);
        const xform::vec3<T> t1 = xform::normalize(xform::cross(n, random_unit_vec3<T>(r)));
        const xform::vec3<T> t2 = xform::cross(n, t1);
        const xform::vec3<T> nn = xform::transform_normal(m, n);
        const ld k = xt::cond_inf(xt::to_lmatn(xform::linear_part(m)));
        for (const xform::vec3<T>& t : {t1, t2}) {
            const xform::vec3<T> tt = xform::transform_vector(m, t);
            // The input tangent is perpendicular only to within rounding: subtract that part.
            const ld in = std::fabs(xt::dot(xt::to_ld(n), xt::to_ld(t)));
            const ld cosine = std::fabs(xt::dot(xt::to_ld(nn), xt::to_ld(tt))) / (xt::length(xt::to_ld(nn)) * xt::length(xt::to_ld(tt)));
            worst = std::fmax(worst, (cosine - in) / (k * xt::eps<T>()));
            EXPECT_LE(cosine, (4 * k + 4) * xt::eps<T>() + k * in) << m;
        }
    }
    std::printf("[measured] transform_normal<%s>: worst |cos(n', t')| %.3Lf cond eps\n", type_name<T>(), worst);
}

// The check above can fail: transforming a normal as a vector breaks perpendicularity under a
// non-uniform scale (here by cos = 0.6).
TYPED_TEST(Affine, TransformingANormalAsAVectorIsNotPerpendicular) {
    using T = TypeParam;
    const xform::mat4<T> m = xform::scaling(xform::vec3<T>(1, 2, 1));
    const xform::vec3<T> n = xform::normalize(xform::vec3<T>(1, 1, 0)), t = xform::normalize(xform::vec3<T>(1, -1, 0));
    const xform::vec3<T> wrong = xform::transform_vector(m, n), tt = xform::transform_vector(m, t);
    EXPECT_NEAR(static_cast<double>(xform::dot(xform::normalize(wrong), xform::normalize(tt))), -0.6, 1e-6);
    EXPECT_NEAR(static_cast<double>(xform::dot(xform::transform_normal(m, n), tt)), 0.0, 1e-6);
}

TYPED_TEST(Affine, TransformNormalIsTheNormalMatrixTimesN) {
    using T = TypeParam;
    xt::rng r(60);
    for (int i = 0; i < 200; ++i) {
        const xform::mat4<T> m = random_affine<T>(r);
        const xform::vec3<T> n = random_unit_vec3<T>(r);
        // Bitwise equal without FMA; with it, the cross products of the inverse transpose may be
        // contracted differently at the two call sites, a difference of cond eps.
        const xform::vec3<T> a = xform::transform_normal(m, n), b = xform::normal_matrix(m) * n;
        const ld k = xt::cond_inf(xt::to_lmatn(xform::linear_part(m)));
        XT_EXPECT_EPS(T, static_cast<ld>(xform::max_abs(a - b)) / (k * static_cast<ld>(xform::max_abs(b))), 4);
        // A rotation's normal matrix is the rotation: normals rotate like vectors.
        const xform::mat4<T> rot = xform::to_mat4(xt::from_ld<T>(r.unit_quat()));
        EXPECT_TRUE(xform::approx_equal(xform::transform_normal(rot, n), xform::transform_vector(rot, n), 8));
    }
}

// 2D applications against long double.
TYPED_TEST(Affine, H2dTransformPointVectorAndProjectMatchLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(61);
    for (int i = 0; i < 1000; ++i) {
        const xform::mat3<T> m = xform::h2d::translate(xform::h2d::rotate(xform::h2d::scaling(xform::vec2<T>(T(2), T(0.5))), T(0.3)),
                                                       xform::vec2<T>(static_cast<T>(r.uniform(-5, 5)), T(1)));
        const xform::vec2<T> p(static_cast<T>(r.uniform(-10, 10)), static_cast<T>(r.uniform(-10, 10)));
        const xt::lmatn<3> a = xt::to_lmatn(m);
        const ld px = static_cast<ld>(p.x), py = static_cast<ld>(p.y);
        const xform::vec2<T> x = xform::h2d::transform_point(m, p);
        const xform::vec2<T> v = xform::h2d::transform_vector(m, p);
        for (int row = 0; row < 2; ++row) {
            const ld mag = std::fabs(a.at(row, 0) * px) + std::fabs(a.at(row, 1) * py) + std::fabs(a.at(row, 2));
            XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(x[row]) - (a.at(row, 0) * px + a.at(row, 1) * py + a.at(row, 2))) / mag, 3);
            XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(v[row]) - (a.at(row, 0) * px + a.at(row, 1) * py)) / mag, 3);
        }
        EXPECT_TRUE(xform::approx_equal(xform::h2d::project_point(m, p), x, 2));  // w = 1 exactly for an affine m
    }
    xform::mat3<T> proj;
    proj[0].z = T(0.5);  // w = 1 + x / 2
    EXPECT_TRUE(xform::approx_equal(xform::h2d::project_point(proj, xform::vec2<T>(2, 4)), xform::vec2<T>(1, 2), 1));
}

// ---- rotation about a point ---------------------------------------------------------------------------

TYPED_TEST(Affine, RotationAboutPointFixesThePointAndTheAxisLine) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(62);
    for (int i = 0; i < 500; ++i) {
        const xform::vec3<T> axis = random_unit_vec3<T>(r), p = random_vec3<T>(r, -50, 50);
        const T a = static_cast<T>(r.uniform(-4, 4));
        const xform::mat4<T> m = xform::rotation_about_point(axis, a, p);
        const ld scale = static_cast<ld>(xform::max_abs(p));
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_ld(p), xform::transform_point(m, p)) / scale, 8);
        const xform::vec3<T> on_axis = p + axis * T(3);
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_ld(on_axis), xform::transform_point(m, on_axis)) / (scale + 3), 8);
    }
}

// Other points rotate about the line: p + R (q - p), against long double Rodrigues.
TYPED_TEST(Affine, RotationAboutPointRotatesOtherPointsAboutTheLine) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(63);
    for (int i = 0; i < 500; ++i) {
        const xform::vec3<T> axis = random_unit_vec3<T>(r), p = random_vec3<T>(r, -50, 50), q = random_vec3<T>(r, -50, 50);
        const T a = static_cast<T>(r.uniform(-4, 4));
        const xform::mat4<T> m = xform::rotation_about_point(axis, a, p);
        const xt::lmat3 rot = xt::rodrigues(xt::normalize(xt::to_ld(axis)), static_cast<ld>(a));
        const xt::lvec3 ref = xt::to_ld(p) + rot * (xt::to_ld(q) - xt::to_ld(p));
        const ld scale = static_cast<ld>(xform::max_abs(p)) + static_cast<ld>(xform::max_abs(q));
        XT_EXPECT_EPS(T, xt::max_abs_diff(ref, xform::transform_point(m, q)) / scale, 8);
        // Distance to the point is preserved.
        const ld d0 = xt::length(xt::to_ld(q) - xt::to_ld(p)), d1 = xt::length(xt::to_ld(xform::transform_point(m, q)) - xt::to_ld(p));
        XT_EXPECT_EPS(T, std::fabs(d1 - d0) / scale, 8);
    }
}

TYPED_TEST(Affine, RotationAboutPointIsTranslateRotateTranslateBack) {
    using T = TypeParam;
    xt::rng r(64);
    for (int i = 0; i < 300; ++i) {
        const xform::vec3<T> axis = random_unit_vec3<T>(r), p = random_vec3<T>(r, -10, 10);
        const T a = static_cast<T>(r.uniform(-4, 4));
        const xform::mat4<T> composed = xform::translation(p) * xform::rotation(axis, a) * xform::translation(-p);
        const ld err = static_cast<ld>(xform::max_abs(xform::rotation_about_point(axis, a, p) - composed));
        XT_EXPECT_EPS(T, err / (1 + static_cast<ld>(xform::max_abs(p))), 6) << p << " angle " << a;
    }
}

TYPED_TEST(Affine, H2dRotationAboutPointFixesThePointAndRotatesOthers) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(65);
    for (int i = 0; i < 500; ++i) {
        const xform::vec2<T> p(static_cast<T>(r.uniform(-50, 50)), static_cast<T>(r.uniform(-50, 50)));
        const xform::vec2<T> q(static_cast<T>(r.uniform(-50, 50)), static_cast<T>(r.uniform(-50, 50)));
        const T a = static_cast<T>(r.uniform(-4, 4));
        const xform::mat3<T> m = xform::h2d::rotation_about_point(a, p);
        const ld scale = static_cast<ld>(xform::max_abs(p)) + static_cast<ld>(xform::max_abs(q));
        const xform::vec2<T> fp = xform::h2d::transform_point(m, p);
        XT_EXPECT_EPS(T, std::fmax(std::fabs(static_cast<ld>(fp.x) - static_cast<ld>(p.x)), std::fabs(static_cast<ld>(fp.y) - static_cast<ld>(p.y))) / scale, 8);
        const ld c = std::cos(static_cast<ld>(a)), s = std::sin(static_cast<ld>(a));
        const ld dx = static_cast<ld>(q.x) - static_cast<ld>(p.x), dy = static_cast<ld>(q.y) - static_cast<ld>(p.y);
        const xform::vec2<T> fq = xform::h2d::transform_point(m, q);
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(fq.x) - (static_cast<ld>(p.x) + c * dx - s * dy)) / scale, 8);
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(fq.y) - (static_cast<ld>(p.y) + s * dx + c * dy)) / scale, 8);
        // The translation p - R p cancels: compare relative to |p|, not to the entries.
        const xform::mat3<T> composed = xform::h2d::translation(p) * xform::h2d::rotation(a) * xform::h2d::translation(-p);
        XT_EXPECT_EPS(T, static_cast<ld>(xform::max_abs(m - composed)) / (1 + static_cast<ld>(xform::max_abs(p))), 4);
    }
}

// ---- reflections -----------------------------------------------------------------------------------
// (The 3D reflections, linear::reflection and reflection(n, p), do not compile yet: linear::reflection
// calls scaling_along unqualified, which ADL makes ambiguous with xform::scaling_along; reported
// with this suite, their tests join this file with the fix.)

// transform2's reflect2D reflects through a line through the origin.
TYPED_TEST(Affine, H2dReflectionAgreesWithGlmReflect2D) {
    using T = TypeParam;
    xt::rng r(48);
    const glm::mat<3, 3, T, glm::defaultp> id3(1);
    for (int i = 0; i < 100; ++i) {
        const ld ang = r.uniform(0, 2 * xt::rng::pi());
        const xform::vec2<T> n(static_cast<T>(std::cos(ang)), static_cast<T>(std::sin(ang)));
        EXPECT_TRUE(xform::approx_equal(xform::h2d::reflection(n, xform::vec2<T>()),
                                        xform::from_glm(glm::reflect2D(id3, glm::vec<3, T, glm::defaultp>(n.x, n.y, 0))), 2));
    }
}

TYPED_TEST(Affine, H2dReflectionIsAnInvolutionFixingItsLine) {
    using T = TypeParam;
    xt::rng r(70);
    for (int i = 0; i < 300; ++i) {
        const ld ang = r.uniform(0, 2 * xt::rng::pi());
        const xform::vec2<T> n(static_cast<T>(std::cos(ang)), static_cast<T>(std::sin(ang)));
        const xform::vec2<T> p(static_cast<T>(r.uniform(-10, 10)), static_cast<T>(r.uniform(-10, 10)));
        const xform::mat3<T> m = xform::h2d::reflection(n, p);
        const ld scale = 1 + static_cast<ld>(xform::max_abs(p));
        XT_EXPECT_EPS(T, xt::max_abs(xt::to_lmatn(m * m) - xt::lmatn<3>()) / scale, 16);
        XT_EXPECT_EPS(T, std::fabs(xt::determinant(xt::to_lmatn(m)) + 1), 8);
        const xform::vec2<T> on = p + xform::vec2<T>(-n.y, n.x) * T(4);
        const xform::vec2<T> fon = xform::h2d::transform_point(m, on);
        XT_EXPECT_EPS(T, static_cast<ld>(xform::max_abs(fon - on)) / (scale + 4), 12);
    }
}

// ---- scaling along an axis ---------------------------------------------------------------------------

TYPED_TEST(Affine, ScalingAlongScalesTheAxisAndKeepsThePerpendicularPlane) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(71);
    for (int i = 0; i < 500; ++i) {
        const xform::vec3<T> n = random_unit_vec3<T>(r);
        const T f = static_cast<T>(r.uniform(-4, 4));
        const xform::mat3<T> m = xform::linear::scaling_along(n, f);
        const ld scale = 1 + std::fabs(static_cast<ld>(f));
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_ld(n) * static_cast<ld>(f), m * n) / scale, 6);
        const xform::vec3<T> t = xt::from_ld<T>(xt::cross(xt::to_ld(n), r.unit_vector()));
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_ld(t), m * t) / scale, 6);
        // Against I + (f - 1) n n^T in long double, and det = f.
        const xt::lvec3 nl = xt::to_ld(n);
        xt::lmat3 ref;
        for (int c = 0; c < 3; ++c)
            for (int rr = 0; rr < 3; ++rr) ref.at(rr, c) += (static_cast<ld>(f) - 1) * nl[rr] * nl[c];
        XT_EXPECT_EPS(T, xt::max_abs_diff(ref, m) / scale, 4);
        XT_EXPECT_EPS(T, std::fabs(xt::determinant(xt::to_lmatn(m)) - static_cast<ld>(f)) / scale, 12);
        EXPECT_TRUE(xform::approx_equal(xform::scaling_along(n, f), xform::mat4<T>(m), 1));
    }
    EXPECT_EQ(xform::linear::scaling_along(xform::vec3<T>(0, 1, 0), T(3)), xform::linear::scaling(xform::vec3<T>(1, 3, 1)));
}

// ---- constexpr ------------------------------------------------------------------------------------

TYPED_TEST(Affine, BuildersWithoutCmathAreConstexpr) {
    using T = TypeParam;
    constexpr xform::mat4<T> t = xform::translation(xform::vec3<T>(1, 2, 3));
    static_assert(t[3].y == T(2), "translation");
    constexpr xform::mat4<T> s = xform::scaling(xform::vec3<T>(2, 3, 4));
    static_assert(s[2].z == T(4), "scaling");
    static_assert(xform::scaling(T(5))[1].y == T(5), "uniform scaling");
    static_assert(xform::linear::scaling(T(3))[2].z == T(3), "linear scaling");
    constexpr xform::mat4<T> sh = xform::shearing_zy(T(6));
    static_assert(sh[1].z == T(6), "shearing_zy");
    static_assert(xform::linear::shearing_xz(T(2))[2].x == T(2), "linear shearing_xz");
    constexpr xform::mat3<T> sa = xform::linear::scaling_along(xform::vec3<T>(1, 0, 0), T(3));
    static_assert(sa[0].x == T(3) && sa[1].y == T(1), "scaling_along");
    static_assert(xform::scaling_along(xform::vec3<T>(0, 0, 1), T(-2))[2].z == T(-2), "scaling_along (mat4)");
    constexpr xform::mat4<T> tr = xform::translate(s, xform::vec3<T>(1, 1, 1));
    static_assert(tr[3].x == T(2) && tr[3].z == T(4), "translate");
    static_assert(xform::scale(t, xform::vec3<T>(2, 2, 2))[0].x == T(2), "scale");
    constexpr xform::vec3<T> p = xform::transform_point(t, xform::vec3<T>(1, 1, 1));
    static_assert(p.z == T(4), "transform_point");
    static_assert(xform::transform_vector(t, xform::vec3<T>(1, 1, 1)).z == T(1), "transform_vector");
    static_assert(xform::project_point(t, xform::vec3<T>(0, 0, 0)).x == T(1), "project_point");
    static_assert(xform::transform_normal(s, xform::vec3<T>(0, 0, 4)).z == T(1), "transform_normal");
    static_assert(xform::h2d::translation(xform::vec2<T>(1, 2))[2].y == T(2), "h2d translation");
    static_assert(xform::h2d::shearing(T(1), T(2))[0].y == T(2), "h2d shearing");
    static_assert(xform::h2d::reflection(xform::vec2<T>(1, 0), xform::vec2<T>(1, 0))[2].x == T(2), "h2d reflection");
    static_assert(xform::h2d::transform_point(xform::h2d::scaling(T(2)), xform::vec2<T>(1, 1)).y == T(2), "h2d transform_point");
    SUCCEED();
}

// ---- NaN in, NaN out --------------------------------------------------------------------------------

TYPED_TEST(Affine, BuildersPropagateNan) {
    using T = TypeParam;
    const T q = nan_v<T>();
    const xform::mat4<T> t = xform::translation(xform::vec3<T>(q, 0, 0));
    EXPECT_EQ(xt::count_nan(t), 1);
    EXPECT_TRUE(std::isnan(t[3].x));
    EXPECT_EQ(xt::count_nan(xform::scaling(xform::vec3<T>(q))), 3);
    EXPECT_EQ(xt::count_nan(xform::scaling(q)), 3);
    xform::shear_factors<T> h;
    h.yz = q;
    EXPECT_EQ(xt::count_nan(xform::shearing(h)), 1);
    EXPECT_EQ(xt::count_nan(xform::linear::shearing_yz(q)), 1);
    EXPECT_EQ(xt::count_nan(xform::shearing_zx(q)), 1);
    EXPECT_EQ(xt::count_nan(xform::linear::rotation_x(q)), 4);
    EXPECT_EQ(xt::count_nan(xform::rotation_y(q)), 4);
    EXPECT_EQ(xt::count_nan(xform::rotation_z(q)), 4);
    EXPECT_EQ(xt::count_nan(xform::h2d::rotation(q)), 4);
    EXPECT_EQ(xt::count_nan(xform::linear::rotation(xform::vec3<T>(0, 0, 1), q)), 9);
    EXPECT_GT(xt::count_nan(xform::rotation(xform::vec3<T>(q, 0, 0), T(1))), 0);
    EXPECT_GT(xt::count_nan(xform::rotation_about_point(xform::vec3<T>(0, 0, 1), T(1), xform::vec3<T>(q, 0, 0))), 0);
    EXPECT_GT(xt::count_nan(xform::linear::scaling_along(xform::vec3<T>(1, 0, 0), q)), 0);
    EXPECT_GT(xt::count_nan(xform::h2d::reflection(xform::vec2<T>(1, 0), xform::vec2<T>(q, 0))), 0);
    EXPECT_GT(xt::count_nan(xform::h2d::rotation_about_point(q, xform::vec2<T>(1, 1))), 0);
    EXPECT_EQ(xt::count_nan(xform::h2d::translation(xform::vec2<T>(0, q))), 1);
}

TYPED_TEST(Affine, ApplicationsPropagateNan) {
    using T = TypeParam;
    const T q = nan_v<T>();
    xt::rng r(73);
    const xform::mat4<T> m = random_affine<T>(r);
    const xform::vec3<T> bad(q, 1, 2);
    const auto all_nan = [](const xform::vec3<T>& v) { return std::isnan(v.x) && std::isnan(v.y) && std::isnan(v.z); };
    EXPECT_TRUE(all_nan(xform::transform_point(m, bad)));
    EXPECT_TRUE(all_nan(xform::transform_vector(m, bad)));
    EXPECT_TRUE(all_nan(xform::transform_normal(m, bad)));
    EXPECT_TRUE(all_nan(xform::project_point(m, bad)));
    xform::mat4<T> mn = m;
    mn[1].y = q;  // NaN in the linear part: the normal matrix is all NaN
    EXPECT_TRUE(all_nan(xform::transform_normal(mn, xform::vec3<T>(1, 0, 0))));
    xform::mat4<T> wn = m;
    wn[3].w = q;  // NaN in w
    EXPECT_TRUE(all_nan(xform::project_point(wn, xform::vec3<T>(1, 2, 3))));
    const xform::vec2<T> b2 = xform::h2d::transform_point(xform::linear_part(m), xform::vec2<T>(q, 0));
    EXPECT_TRUE(std::isnan(b2.x) && std::isnan(b2.y));
    EXPECT_GT(xt::count_nan(xform::translate(m, bad)), 0);
    EXPECT_GT(xt::count_nan(xform::rotate(m, q, xform::vec3<T>(0, 1, 0))), 0);
}

} // namespace
