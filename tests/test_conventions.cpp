// Conformance: the conventions block of include/xform/xform.hpp, one test per convention.
// docs/conventions.md lists each convention with an example and the name of its test here.
#include "core_support.hpp"

#include <xform/hierarchy.hpp>
#include <xform/scene_graph.hpp>
#include <xform/se3.hpp>
#include <xform/so3.hpp>

#include <cstddef>

namespace xf = xform;
using namespace xform::literals;

namespace {

// Exact 90-degree rotations with integer entries, so that every product below is exact.
template <class T>
xf::mat3<T> rz90() {  // x -> y, y -> -x
    return xf::mat3<T>::from_rows({T(0), T(-1), T(0)}, {T(1), T(0), T(0)}, {T(0), T(0), T(1)});
}
template <class T>
xf::mat3<T> rx90() {  // y -> z, z -> -y
    return xf::mat3<T>::from_rows({T(1), T(0), T(0)}, {T(0), T(0), T(-1)}, {T(0), T(1), T(0)});
}
// The quaternions of the same rotations: (sin 45 axis, cos 45).
template <class T>
xf::quat<T> qz90() {
    const T h = static_cast<T>(0.7071067811865475244008443621048490393L);
    return xf::quat<T>(xf::vec3<T>(T(0), T(0), h), h);
}
template <class T>
xf::quat<T> qx90() {
    const T h = static_cast<T>(0.7071067811865475244008443621048490393L);
    return xf::quat<T>(xf::vec3<T>(h, T(0), T(0)), h);
}

/// Within 2 eps of the exact unit-length result (rotations by rounded 45-degree quaternions).
template <class T>
bool near_unit(const xf::vec3<T>& got, const xf::vec3<T>& want) {
    return xf::approx_equal(got, want, T(2));
}

} // namespace

XT_TYPED_SUITE(Conventions);

// handedness: right-handed, cross(x, y) == z.
TYPED_TEST(Conventions, HandednessCrossOfXAndYIsZ) {
    using T = TypeParam;
    using V = xf::vec3<T>;
    EXPECT_EQ(xf::cross(V::unit_x(), V::unit_y()), V::unit_z());
    EXPECT_EQ(xf::cross(V::unit_y(), V::unit_z()), V::unit_x());
    EXPECT_EQ(xf::cross(V::unit_z(), V::unit_x()), V::unit_y());
    EXPECT_EQ(xf::determinant(xf::mat3<T>(V::unit_x(), V::unit_y(), V::unit_z())), T(1));
}

// vectors: column vectors, M * v combines the columns of M with the components of v.
TYPED_TEST(Conventions, VectorsMatrixTimesColumnVectorCombinesColumns) {
    using T = TypeParam;
    const auto m = xf::mat3<T>::from_rows({T(1), T(2), T(3)}, {T(4), T(5), T(6)}, {T(7), T(8), T(10)});
    const xf::vec3<T> v(T(1), T(-1), T(2));
    EXPECT_EQ(m * v, m[0] * v.x + m[1] * v.y + m[2] * v.z);
    EXPECT_EQ(m * v, xf::vec3<T>(T(5), T(11), T(19)));  // row r of m dotted with v
    EXPECT_NE(m * v, xf::mul_transpose(m, v));        // the row-vector product differs
}

// storage: column-major, m[c] is column c and data()[N*c + r] == m[c][r] == m.at(r, c).
TYPED_TEST(Conventions, StorageColumnMajorDataLayout) {
    using T = TypeParam;
    xf::mat4<T> m;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = T(10 * c + r);
    const T* d = m.data();
    const auto g = xf::to_glm(m);
    const T* gd = glm::value_ptr(g);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            EXPECT_EQ(d[4 * c + r], m[c][r]);
            EXPECT_EQ(d[4 * c + r], m.at(r, c));
            EXPECT_EQ(d[4 * c + r], T(10 * c + r));
            EXPECT_EQ(gd[4 * c + r], d[4 * c + r]);  // GLM and OpenGL agree
        }
    xf::mat3<T> m3;
    m3[2][1] = T(7);
    EXPECT_EQ(m3.data()[3 * 2 + 1], T(7));
    xf::mat2<T> m2;
    m2[1][0] = T(5);
    EXPECT_EQ(m2.data()[2 * 1 + 0], T(5));
}

// storage: the columns of a linear map are the images of the basis vectors.
TYPED_TEST(Conventions, StorageColumnsAreTheImagesOfTheAxes) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(401);
    const auto m = xt::random_mat<xf::mat3<T>>(r);
    EXPECT_EQ(m * xf::vec3<T>::unit_x(), m[0]);
    EXPECT_EQ(m * xf::vec3<T>::unit_y(), m[1]);
    EXPECT_EQ(m * xf::vec3<T>::unit_z(), m[2]);
    const auto m4 = xt::random_mat<xf::mat4<T>>(r);
    EXPECT_EQ(m4 * xf::vec4<T>(T(1), T(0), T(0), T(0)), m4[0]);
    EXPECT_EQ(m4 * xf::vec4<T>(T(0), T(0), T(0), T(1)), m4[3]);  // the translation column
    EXPECT_EQ(rz90<T>() * xf::vec3<T>::unit_x(), xf::vec3<T>::unit_y());
}

// composition: a * b applies b first, for matrices.
TYPED_TEST(Conventions, CompositionMatrixProductAppliesTheRightOperandFirst) {
    using T = TypeParam;
    using V = xf::vec3<T>;
    const auto a = rz90<T>(), b = rx90<T>();
    // b maps y to z, then a keeps z: (a * b) y = z. The other order maps y to -x.
    EXPECT_EQ((a * b) * V::unit_y(), V::unit_z());
    EXPECT_EQ((b * a) * V::unit_y(), -V::unit_x());
    EXPECT_EQ((a * b) * V(T(1), T(2), T(3)), a * (b * V(T(1), T(2), T(3))));
}

// composition: a * b applies b first, for quaternions: rotate by b, then by a.
TYPED_TEST(Conventions, CompositionQuaternionProductAppliesTheRightOperandFirst) {
    using T = TypeParam;
    using V = xf::vec3<T>;
    const auto a = qz90<T>(), b = qx90<T>();
    EXPECT_TRUE(near_unit(xf::rotate(a * b, V::unit_y()), V::unit_z())) << xf::rotate(a * b, V::unit_y());
    EXPECT_TRUE(near_unit(xf::rotate(b * a, V::unit_y()), -V::unit_x())) << xf::rotate(b * a, V::unit_y());
    // The same order as the matrices: Rz * Rx.
    EXPECT_TRUE(near_unit(xf::rotate(a * b, V(T(0.6), T(0), T(0.8))), (rz90<T>() * rx90<T>()) * V(T(0.6), T(0), T(0.8))));
}

// quaternions: Hamilton, i*j = k (and cyclically), i*i = j*j = k*k = i*j*k = -1.
TYPED_TEST(Conventions, QuaternionsHamiltonProductIJEqualsK) {
    using T = TypeParam;
    using Q = xf::quat<T>;
    const Q i = Q::from_xyzw(T(1), T(0), T(0), T(0)), j = Q::from_xyzw(T(0), T(1), T(0), T(0)), k = Q::from_xyzw(T(0), T(0), T(1), T(0));
    const Q minus_one = Q::from_xyzw(T(0), T(0), T(0), T(-1));
    EXPECT_EQ(i * j, k);
    EXPECT_EQ(j * k, i);
    EXPECT_EQ(k * i, j);
    EXPECT_EQ(j * i, -k);  // not commutative
    EXPECT_EQ(i * i, minus_one);
    EXPECT_EQ(j * j, minus_one);
    EXPECT_EQ(k * k, minus_one);
    EXPECT_EQ(i * j * k, minus_one);
    // GLM agrees (its product is Hamilton's too).
    EXPECT_EQ(xf::from_glm(xf::to_glm(i) * xf::to_glm(j)), k);
}

// quaternions: stored x, y, z, w, the scalar last.
TYPED_TEST(Conventions, QuaternionsStoredXyzwWithTheScalarLast) {
    using T = TypeParam;
    const auto q = xf::quat<T>::from_xyzw(T(1), T(2), T(3), T(4));
    EXPECT_EQ(q.data()[0], T(1));
    EXPECT_EQ(q.data()[1], T(2));
    EXPECT_EQ(q.data()[2], T(3));
    EXPECT_EQ(q.data()[3], T(4));
    EXPECT_EQ(q.data()[3], q.w);
    EXPECT_EQ(offsetof(xf::quat<T>, w), 3 * sizeof(T));
    EXPECT_EQ(glm::value_ptr(xf::to_glm(q))[3], T(4));  // GLM 0.9.9.8 stores x, y, z, w too
}

// quaternion construction: from_wxyz takes the scalar first, from_xyzw last.
TYPED_TEST(Conventions, QuaternionsFromWxyzVersusFromXyzw) {
    using T = TypeParam;
    using Q = xf::quat<T>;
    const Q a = Q::from_wxyz(T(1), T(2), T(3), T(4));
    const Q b = Q::from_xyzw(T(2), T(3), T(4), T(1));
    EXPECT_EQ(a, b);
    EXPECT_EQ(a.w, T(1));
    EXPECT_EQ(a.x, T(2));
    EXPECT_NE(Q::from_wxyz(T(1), T(2), T(3), T(4)), Q::from_xyzw(T(1), T(2), T(3), T(4)));
    // GLM's four-scalar constructor is w-first: it matches from_wxyz.
    EXPECT_EQ(xf::from_glm(glm::qua<T>(T(1), T(2), T(3), T(4))), a);
}

// quaternions: unit quaternions rotate actively, +90 degrees about z takes x to y.
TYPED_TEST(Conventions, QuaternionsRotationIsActive) {
    using T = TypeParam;
    using V = xf::vec3<T>;
    EXPECT_TRUE(near_unit(xf::rotate(qz90<T>(), V::unit_x()), V::unit_y())) << xf::rotate(qz90<T>(), V::unit_x());
    EXPECT_TRUE(near_unit(qz90<T>() * V::unit_y(), -V::unit_x()));
    EXPECT_TRUE(near_unit(xf::rotate(qx90<T>(), V::unit_y()), V::unit_z()));
}

// quaternions: the rotation is the sandwich x' = q x q*.
TYPED_TEST(Conventions, QuaternionsRotationIsTheSandwich) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(402);
    for (int k = 0; k < 200; ++k) {
        const auto q = xt::random_unit_quat<T>(r);
        const auto v = xt::random_vec<xf::vec3<T>>(r);
        const auto s = q * xf::quat<T>::pure(v) * xf::conjugate(q);
        EXPECT_TRUE(xf::approx_equal(xf::rotate(q, v), s.vec(), T(12))) << q << " " << v;
    }
}

// construction: no positional four-scalar constructor; quat is not an aggregate.
TYPED_TEST(Conventions, ConstructionQuatHasNoPositionalFourScalarConstructor) {
    using T = TypeParam;
    static_assert(!std::is_constructible_v<xf::quat<T>, T, T, T, T>);
    static_assert(!std::is_aggregate_v<xf::quat<T>>);
    static_assert(std::is_constructible_v<xf::quat<T>, xf::vec3<T>, T>);
    SUCCEED();
}

// construction: defaults are vec zero, mat identity, quat identity.
TYPED_TEST(Conventions, ConstructionDefaultsAreZeroIdentityAndIdentity) {
    using T = TypeParam;
    EXPECT_EQ(xf::vec3<T>(), xf::vec3<T>(T(0), T(0), T(0)));
    EXPECT_EQ(xf::mat4<T>(), xf::mat4<T>::identity());
    EXPECT_EQ(xf::quat<T>(), xf::quat<T>::from_xyzw(T(0), T(0), T(0), T(1)));
}

// angles: an angle is a plain T in radians; 90_deg converts to pi/2 (within 1 ulp).
TEST(ConventionsAngles, AnglesNinetyDegreesIsHalfPiWithinOneUlp) {
    const double r = 90_deg;
    const float f = 90_degf;
    EXPECT_LE(std::fabs(r - xf::half_pi_v<double>), std::nextafter(xf::half_pi_v<double>, 4.0) - xf::half_pi_v<double>);
    EXPECT_LE(std::fabs(f - xf::half_pi_v<float>), std::nextafter(xf::half_pi_v<float>, 4.0f) - xf::half_pi_v<float>);
    const double r2 = 1.5_rad;
    EXPECT_EQ(r2, 1.5);
}

// angles: deg<double> does not convert to float (nor deg<float> to double).
TEST(ConventionsAngles, AnglesDegDoubleDoesNotConvertToFloat) {
    static_assert(!std::is_convertible_v<xf::deg<double>, float>);
    static_assert(!std::is_convertible_v<xf::deg<float>, double>);
    static_assert(std::is_convertible_v<xf::deg<double>, double>);
    static_assert(std::is_convertible_v<xf::deg<float>, float>);
    SUCCEED();
}

// scalars: T is float or double and float and double never mix implicitly.
TYPED_TEST(Conventions, ScalarsFloatAndDoubleDoNotMixImplicitly) {
    using T = TypeParam;
    using U = std::conditional_t<std::is_same_v<T, float>, double, float>;
    static_assert(xf::is_scalar_v<T>);
    static_assert(!xf::is_scalar_v<int> && !xf::is_scalar_v<long double>);
    static_assert(!std::is_convertible_v<xf::vec3<U>, xf::vec3<T>>);
    static_assert(!std::is_convertible_v<xf::mat4<U>, xf::mat4<T>>);
    static_assert(!std::is_convertible_v<xf::quat<U>, xf::quat<T>>);
    static_assert(std::is_constructible_v<xf::vec3<T>, xf::vec3<U>>);  // explicit conversion exists
    SUCCEED();
}

// errors: no exceptions; bad data gets a documented result (NaN in gives NaN out).
TYPED_TEST(Conventions, ErrorsBadDataGetsADocumentedResultWithoutExceptions) {
    using T = TypeParam;
    const xf::vec3<T> n(xt::nan_v<T>(), T(0), T(0));
    static_assert(noexcept(xf::normalize(n)) && noexcept(xf::length(n)) && noexcept(xf::inverse(xf::quat<T>())));
    EXPECT_TRUE(std::isnan(xf::normalize(n).x));
    EXPECT_EQ(xf::normalize(xf::vec3<T>()), xf::vec3<T>());                  // zero stays zero
    EXPECT_EQ(xf::normalize(xf::quat<T>::zero()), xf::quat<T>::identity());  // documented fallback
    EXPECT_EQ(xf::inverse(xf::quat<T>::zero()), xf::quat<T>::zero());
}

// constexpr: every function that needs no <cmath> is constexpr (test_constexpr.cpp proves
// each; here one line of each kind).
TYPED_TEST(Conventions, ConstexprFunctionsWithoutCmathAreConstantExpressions) {
    using T = TypeParam;
    constexpr xf::vec3<T> z = xf::cross(xf::vec3<T>::unit_x(), xf::vec3<T>::unit_y());
    static_assert(z == xf::vec3<T>::unit_z());
    constexpr T d = xf::determinant(xf::mat3<T>::diagonal({T(2), T(3), T(4)}));
    static_assert(d == T(24));
    constexpr auto k = xf::quat<T>::from_xyzw(T(1), T(0), T(0), T(0)) * xf::quat<T>::from_xyzw(T(0), T(1), T(0), T(0));
    static_assert(k == xf::quat<T>::from_xyzw(T(0), T(0), T(1), T(0)));
    SUCCEED();
}

// Lie groups: `plus` is the right plus, x (+) tau = x * exp(tau), tau in x's local frame;
// `plus_left` is exp(tau) * x; `minus` undoes `plus`.
TYPED_TEST(Conventions, LiePlusIsTheRightPlusXTimesExpTau) {
    using T = TypeParam;
    const xf::quat<T> x = qz90<T>();
    const xf::vec3<T> tau(T(0.25), T(0), T(0));  // about x's own x axis, which x turned to world y
    const xf::quat<T> p = xf::so3::plus(x, tau);
    EXPECT_TRUE(xf::same_rotation(p, xf::quat_from_rotation_vector(xf::vec3<T>(T(0), T(0.25), T(0))) * x, T(4)));
    EXPECT_TRUE(xf::same_rotation(xf::so3::plus_left(x, tau), xf::quat_from_rotation_vector(tau) * x, T(4)));
    EXPECT_FALSE(xf::same_rotation(xf::so3::plus_left(x, tau), p, T(4)));
    EXPECT_TRUE(xf::approx_equal(xf::so3::minus(p, x), tau, T(4)));
}

// Lie groups: a twist is (linear, angular): data() and operator[] give rho then phi, and every
// 6x6 matrix has its rows and columns in that order.
TYPED_TEST(Conventions, LieTwistIsTheLinearPartThenTheAngularPart) {
    using T = TypeParam;
    const xf::twist<T> lin{xf::vec3<T>(T(1), T(2), T(3)), xf::vec3<T>()};
    EXPECT_EQ(lin.data()[0], T(1));
    EXPECT_EQ(lin[2], T(3));
    EXPECT_EQ(lin[3], T(0));
    EXPECT_EQ(xf::se3::exp(lin).translation, lin.linear);  // a pure linear twist translates by rho
    EXPECT_EQ(xf::se3::exp(lin).rotation, xf::quat<T>::identity());
    const xf::twist<T> ang{xf::vec3<T>(), xf::vec3<T>(T(0), T(0), T(0.5))};
    EXPECT_EQ(xf::se3::exp(ang).rotation, xf::quat_from_rotation_vector(ang.angular));
    EXPECT_EQ(xf::se3::exp(ang).translation, xf::vec3<T>());
    // the linear part of ad(lin) applied to ang is lin x ang: row block 0, column block 1
    const xf::mat6<T> a = xf::se3::ad(lin);
    EXPECT_EQ(a.at(0, 4), a.blocks[0][1].at(0, 1));
    EXPECT_EQ(a.at(0, 4), -lin.linear.z);  // hat(rho)(0, 1) = -rho.z
    EXPECT_EQ(a.at(4, 0), T(0));           // the lower-left block is zero
}

// Hierarchies: world = world(parent) * local, the node's transform applying to its own bounds and
// its subtree, in the flat hierarchy and along a scene-graph path alike; a refused edit changes
// nothing.
TYPED_TEST(Conventions, HierarchyWorldIsParentWorldTimesLocal) {
    using T = TypeParam;
    const xf::mat4<T> a = xf::translation(xf::vec3<T>(T(1), T(0), T(0))) * xf::rotation_z<T>(T(0.5));
    const xf::mat4<T> b = xf::scaling(xf::vec3<T>(T(2), T(1), T(1))) * xf::translation(xf::vec3<T>(T(0), T(3), T(0)));
    xf::hierarchy<xf::mat4<T>> h;
    const xf::node_handle pa = h.add(a).value;
    const xf::node_handle ch = h.add(b, pa).value;
    const xf::aabb<T> unit = xf::aabb<T>::from_lo_hi(xf::vec3<T>(T(0)), xf::vec3<T>(T(1)));
    ASSERT_EQ(h.set_local_bounds(ch, unit), xf::hierarchy_status::ok);
    h.update();
    EXPECT_TRUE(xf::approx_equal(*h.world(ch), a * b, T(4)));
    EXPECT_EQ(*h.world_bounds(ch), xf::transform_box(*h.world(ch), unit));  // the local applies to its own bounds
    const std::size_t before = h.size();
    EXPECT_EQ(h.reparent(pa, ch), xf::hierarchy_status::cycle);
    EXPECT_EQ(h.size(), before);
    EXPECT_EQ(h.parent(ch), pa);

    xf::scene_graph<T> g;
    const xf::scene_node ga = g.add_transform(a).value;
    const xf::scene_node gb = g.add_transform(b).value;
    ASSERT_EQ(g.add_child(ga, gb), xf::scene_status::ok);
    const xf::scene_node path[2] = {ga, gb};
    EXPECT_TRUE(xf::approx_equal(*g.world(path, 2), a * b, T(4)));
    EXPECT_EQ(g.add_child(gb, ga), xf::scene_status::cycle);
    EXPECT_EQ(g.child_count(gb), 0u);
}
