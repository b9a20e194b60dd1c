// Conformance: every core function that needs no <cmath> is constexpr, proven by static_assert
// for float and double (the file must compile with GCC and Clang, C++17 and C++20), and the
// functions are noexcept. Each group is a constexpr function evaluated twice: in a
// static_assert at namespace scope (the proof) and at run time in a test (so that ctest lists it).
//
// Not constexpr by design: data() (pointer arithmetic across members is not a constant
// expression), the uninit constructors (C++17 forbids uninitialized members in constexpr
// constructors) and everything that calls <cmath>: length, distance, normalize, norm, inverse,
// angle, axis, angular_distance, same_rotation, is_finite.
#include "core_support.hpp"

#include <xform/se3.hpp>

namespace xf = xform;
using namespace xform::literals;

namespace {

template <class T>
constexpr bool construction() {
    using V2 = xf::vec2<T>;
    using V3 = xf::vec3<T>;
    using V4 = xf::vec4<T>;
    using U = std::conditional_t<std::is_same_v<T, float>, double, float>;
    bool ok = true;
    ok = ok && V3().x == T(0) && V3(T(2)).z == T(2) && V3(T(1), T(2), T(3)).y == T(2);
    ok = ok && V3(V2(T(1), T(2)), T(3)).z == T(3) && V4(V3(T(1), T(2), T(3)), T(4)).w == T(4);
    ok = ok && V3(xf::vec3<U>(U(1), U(2), U(3))) == V3(T(1), T(2), T(3));      // explicit float <-> double
    ok = ok && V2(xf::vec2<U>(U(1), U(2))) == V2(T(1), T(2)) && V4(xf::vec4<U>(U(4))) == V4(T(4));
    ok = ok && V3::unit_x().x == T(1) && V3::unit_y().y == T(1) && V3::unit_z().z == T(1);
    ok = ok && V3(T(1), T(2), T(3)).xy() == V2(T(1), T(2)) && V4(T(1), T(2), T(3), T(4)).xyz() == V3(T(1), T(2), T(3));
    V4 v;
    v[3] = T(5);  // non-const operator[] in a constant expression
    const V4 cv = v;
    ok = ok && cv[3] == T(5) && cv.w == T(5);
    using M2 = xf::mat2<T>;
    using M3 = xf::mat3<T>;
    using M4 = xf::mat4<T>;
    ok = ok && M3()[1][1] == T(1) && M3::identity() == M3() && M3::zero()[0][0] == T(0) && M4::zero()[3][3] == T(0);
    ok = ok && M2::identity()[1][1] == T(1) && M2::zero()[1][0] == T(0);
    ok = ok && M3::diagonal(V3(T(1), T(2), T(3))).at(2, 2) == T(3) && M4::diagonal(V4(T(1))).at(0, 0) == T(1);
    ok = ok && M3::from_columns(V3(T(1)), V3(T(2)), V3(T(3)))[2].x == T(3);
    ok = ok && M3::from_rows(V3(T(1), T(2), T(3)), V3(), V3()).at(0, 2) == T(3);
    ok = ok && M4::from_rows(V4(T(1), T(2), T(3), T(4)), V4(), V4(), V4()).row(0) == V4(T(1), T(2), T(3), T(4));
    ok = ok && M2::from_columns(V2(T(1)), V2(T(2))).at(1, 1) == T(2) && M2::from_rows(V2(T(1), T(2)), V2()).at(0, 1) == T(2);
    ok = ok && M2::diagonal(V2(T(3), T(4))).at(1, 1) == T(4);
    ok = ok && M3(V3(T(1)), V3(T(2)), V3(T(3))).row(1) == V3(T(1), T(2), T(3));
    ok = ok && M4(M3::diagonal(V3(T(2))))[3] == V4(T(0), T(0), T(0), T(1)) && xf::linear_part(M4()) == M3();
    ok = ok && M4(xf::mat4<U>()) == M4() && M3(xf::mat3<U>()) == M3() && M2(xf::mat2<U>()) == M2();
    M3 m;
    m[2][0] = T(4);
    ok = ok && m.at(0, 2) == T(4);
    using Q = xf::quat<T>;
    ok = ok && Q().w == T(1) && Q::identity() == Q() && Q::zero().w == T(0) && Q::pure(V3(T(1))).w == T(0);
    ok = ok && Q::from_xyzw(T(1), T(2), T(3), T(4)).w == T(4) && Q::from_wxyz(T(1), T(2), T(3), T(4)).w == T(1);
    ok = ok && Q(V3(T(1), T(2), T(3)), T(4)).vec() == V3(T(1), T(2), T(3)) && Q().xyzw() == V4(T(0), T(0), T(0), T(1));
    ok = ok && Q(xf::quat<U>()) == Q();
    return ok;
}

template <class T>
constexpr bool arithmetic() {
    using V3 = xf::vec3<T>;
    using V2 = xf::vec2<T>;
    using V4 = xf::vec4<T>;
    bool ok = true;
    const V3 a(T(1), T(2), T(3)), b(T(4), T(5), T(6));
    ok = ok && a + b == V3(T(5), T(7), T(9)) && b - a == V3(T(3)) && -a == V3(T(-1), T(-2), T(-3));
    ok = ok && a * T(2) == V3(T(2), T(4), T(6)) && T(2) * a == a * T(2) && b / T(2) == V3(T(2), T(2.5), T(3));
    ok = ok && V2(T(1), T(2)) + V2(T(1)) == V2(T(2), T(3)) && V2(T(1)) - V2(T(1)) == V2() && -V2(T(1)) == V2(T(-1));
    ok = ok && V2(T(1)) * T(3) == V2(T(3)) && T(3) * V2(T(1)) == V2(T(3)) && V2(T(4)) / T(2) == V2(T(2));
    ok = ok && V4(T(1)) + V4(T(1)) == V4(T(2)) && V4(T(1)) - V4(T(1)) == V4() && -V4(T(1)) == V4(T(-1));
    ok = ok && V4(T(1)) * T(3) == V4(T(3)) && T(3) * V4(T(1)) == V4(T(3)) && V4(T(4)) / T(2) == V4(T(2));
    V3 c = a;
    c += b;
    c -= a;
    c *= T(2);
    c /= T(4);
    ok = ok && c == V3(T(2), T(2.5), T(3)) && c != a;
    V2 c2(T(1));
    c2 += V2(T(1));
    c2 -= V2(T(0.5));
    c2 *= T(2);
    c2 /= T(3);
    ok = ok && c2 == V2(T(1)) && !(c2 != V2(T(1)));
    V4 c4(T(1));
    c4 += V4(T(1));
    c4 -= V4(T(0.5));
    c4 *= T(2);
    c4 /= T(3);
    ok = ok && c4 == V4(T(1)) && !(c4 != V4(T(1)));
    using M3 = xf::mat3<T>;
    const M3 i;
    ok = ok && (i + i)[0][0] == T(2) && (i - i) == M3::zero() && (-i)[1][1] == T(-1) && (i * T(3))[2][2] == T(3) &&
         (T(3) * i)[2][2] == T(3) && i != M3::zero();
    using M2 = xf::mat2<T>;
    using M4 = xf::mat4<T>;
    ok = ok && (M2() + M2())[1][1] == T(2) && (M2() - M2()) == M2::zero() && (-M2())[0][0] == T(-1) && (M2() * T(2))[0][0] == T(2) &&
         (T(2) * M2())[1][1] == T(2) && M2() != M2::zero();
    ok = ok && (M4() + M4())[3][3] == T(2) && (M4() - M4()) == M4::zero() && (-M4())[0][0] == T(-1) && (M4() * T(2))[1][1] == T(2) &&
         (T(2) * M4())[2][2] == T(2) && M4() != M4::zero();
    using Q = xf::quat<T>;
    const Q q = Q::from_xyzw(T(1), T(2), T(3), T(4));
    ok = ok && q + q == q * T(2) && q - q == Q::zero() && -q == Q::from_xyzw(T(-1), T(-2), T(-3), T(-4)) && T(2) * q == q * T(2) &&
         (q * T(2)) / T(2) == q && q != -q;
    return ok;
}

template <class T>
constexpr bool products() {
    using V2 = xf::vec2<T>;
    using V3 = xf::vec3<T>;
    using V4 = xf::vec4<T>;
    bool ok = true;
    ok = ok && xf::dot(V3(T(1), T(2), T(3)), V3(T(4), T(5), T(6))) == T(32) && xf::dot(V2(T(1), T(2)), V2(T(3), T(4))) == T(11);
    ok = ok && xf::dot(V4(T(1)), V4(T(2))) == T(8) && xf::length_squared(V3(T(1), T(2), T(2))) == T(9);
    ok = ok && xf::cross(V3::unit_x(), V3::unit_y()) == V3::unit_z() && xf::cross(V2(T(1), T(0)), V2(T(0), T(1))) == T(1);
    using M2 = xf::mat2<T>;
    using M3 = xf::mat3<T>;
    using M4 = xf::mat4<T>;
    const M3 rz = M3::from_rows(V3(T(0), T(-1), T(0)), V3(T(1), T(0), T(0)), V3(T(0), T(0), T(1)));
    ok = ok && rz * V3::unit_x() == V3::unit_y() && (rz * rz) * V3::unit_x() == -V3::unit_x();
    ok = ok && xf::mul_transpose(rz, V3::unit_y()) == V3::unit_x();
    ok = ok && M2::diagonal(V2(T(2), T(3))) * V2(T(1)) == V2(T(2), T(3)) && (M2() * M2()) == M2();
    ok = ok && M4::diagonal(V4(T(2))) * V4(T(1)) == V4(T(2)) && (M4() * M4::diagonal(V4(T(2)))) == M4::diagonal(V4(T(2)));
    M3 m = rz;
    m *= rz;
    ok = ok && m == rz * rz;
    M2 m2;
    m2 *= M2::diagonal(V2(T(2)));
    M4 m4;
    m4 *= M4::diagonal(V4(T(2)));
    ok = ok && m2[0][0] == T(2) && m4[3][3] == T(2);
    using Q = xf::quat<T>;
    const Q i = Q::from_xyzw(T(1), T(0), T(0), T(0)), j = Q::from_xyzw(T(0), T(1), T(0), T(0));
    ok = ok && i * j == Q::from_xyzw(T(0), T(0), T(1), T(0)) && xf::dot(i, j) == T(0) && xf::norm_squared(i + j) == T(2);
    Q k = i;
    k *= j;
    ok = ok && k == i * j;
    // Rotations by exact quaternions: 180 degrees about z (0, 0, 1, 0).
    const Q z180 = Q::from_xyzw(T(0), T(0), T(1), T(0));
    ok = ok && xf::rotate(z180, V3::unit_x()) == -V3::unit_x() && z180 * V3::unit_y() == -V3::unit_y();
    return ok;
}

template <class T>
constexpr bool matrix_functions() {
    using V3 = xf::vec3<T>;
    using V4 = xf::vec4<T>;
    using M2 = xf::mat2<T>;
    using M3 = xf::mat3<T>;
    using M4 = xf::mat4<T>;
    bool ok = true;
    const M3 a = M3::from_rows(V3(T(6), T(1), T(1)), V3(T(4), T(-2), T(5)), V3(T(2), T(8), T(7)));
    ok = ok && xf::transpose(a).at(0, 1) == a.at(1, 0) && xf::transpose(xf::transpose(a)) == a;
    ok = ok && xf::transpose(M2::from_rows({T(1), T(2)}, {T(3), T(4)})).at(0, 1) == T(3);
    ok = ok && xf::transpose(M4::from_rows(V4(T(1), T(2), T(3), T(4)), V4(), V4(), V4())).at(3, 0) == T(4);
    ok = ok && xf::trace(a) == T(11) && xf::trace(M2()) == T(2) && xf::trace(M4()) == T(4);
    ok = ok && xf::determinant(a) == T(-306) && xf::determinant(M2::from_rows({T(3), T(8)}, {T(4), T(6)})) == T(-14);
    ok = ok && xf::determinant(M4::diagonal(V4(T(1), T(2), T(3), T(4)))) == T(24);
    ok = ok && xf::max_abs(a) == T(8) && xf::max_abs(M2()) == T(1) && xf::max_abs(M4::zero()) == T(0);
    return ok;
}

template <class T>
constexpr bool quaternion_functions() {
    using Q = xf::quat<T>;
    bool ok = true;
    const Q q = Q::from_xyzw(T(1), T(-2), T(3), T(-4));
    ok = ok && xf::conjugate(q) == Q::from_xyzw(T(-1), T(2), T(-3), T(-4));
    ok = ok && xf::canonical(q) == -q && xf::canonical(-q) == -q;
    ok = ok && xf::canonical(Q::from_xyzw(T(0), T(-1), T(0), T(0))) == Q::from_xyzw(T(0), T(1), T(0), T(0));
    ok = ok && xf::canonical(Q::zero()) == Q::zero();
    ok = ok && xf::canonical(Q::from_xyzw(T(1), T(0), T(0), std::numeric_limits<T>::quiet_NaN())).x == T(1);  // NaN stays
    return ok;
}

template <class T>
constexpr bool comparisons_and_componentwise() {
    using V2 = xf::vec2<T>;
    using V3 = xf::vec3<T>;
    using V4 = xf::vec4<T>;
    constexpr T e = std::numeric_limits<T>::epsilon();
    constexpr T nan = std::numeric_limits<T>::quiet_NaN();
    bool ok = true;
    ok = ok && xf::approx_equal(V3(T(1)), V3(T(1) + 2 * e)) && !xf::approx_equal(V3(T(1)), V3(T(1) + 8 * e));
    ok = ok && xf::approx_equal(V2(T(1)), V2(T(1))) && xf::approx_equal(V4(T(1)), V4(T(1) + 8 * e), T(8));
    // (approx_equal of NaN is false at run time: Clang refuses arithmetic that yields NaN in a
    // constant expression, so it is tested in test_vec.cpp instead.)
    ok = ok && xf::approx_equal(xf::mat3<T>(), xf::mat3<T>()) && xf::approx_equal(xf::mat2<T>(), xf::mat2<T>()) &&
         !xf::approx_equal(xf::mat4<T>(), xf::mat4<T>::zero());
    ok = ok && xf::approx_equal(xf::quat<T>(), xf::quat<T>()) && !xf::approx_equal(xf::quat<T>(), -xf::quat<T>());
    const V3 a(T(1), T(-2), T(3)), b(T(2), T(2), T(-1));
    ok = ok && xf::cwise_mul(a, b) == V3(T(2), T(-4), T(-3)) && xf::cwise_div(a, b) == V3(T(0.5), T(-1), T(-3));
    ok = ok && xf::cwise_min(a, b) == V3(T(1), T(-2), T(-1)) && xf::cwise_max(a, b) == V3(T(2), T(2), T(3));
    ok = ok && xf::cwise_abs(a) == V3(T(1), T(2), T(3)) && xf::max_abs(a) == T(3);
    const T m = xf::cwise_min(V3(nan, T(1), T(1)), V3(T(1))).x;
    ok = ok && m != m;  // NaN propagates in constant expressions too
    ok = ok && xf::cwise_mul(V2(T(2)), V2(T(3))) == V2(T(6)) && xf::cwise_div(V4(T(6)), V4(T(3))) == V4(T(2));
    ok = ok && xf::cwise_min(V2(T(1), T(4)), V2(T(2), T(3))) == V2(T(1), T(3)) && xf::cwise_max(V4(T(1)), V4(T(2))) == V4(T(2));
    ok = ok && xf::cwise_abs(V2(T(-1))) == V2(T(1)) && xf::cwise_abs(V4(T(-2))) == V4(T(2)) && xf::max_abs(V4(T(-5))) == T(5);
    ok = ok && xf::max_abs(V2(T(-5), T(1))) == T(5) && xf::cwise_mul(V4(T(2)), V4(T(2))) == V4(T(4)) &&
         xf::cwise_div(V2(T(1)), V2(T(2))) == V2(T(0.5)) && xf::cwise_min(V4(T(1)), V4(T(2))) == V4(T(1)) &&
         xf::cwise_max(V2(T(1)), V2(T(2))) == V2(T(2));
    ok = ok && xf::lerp(V3(T(0)), V3(T(2)), T(0.5)) == V3(T(1)) && xf::lerp(V2(T(1)), V2(T(3)), T(1)) == V2(T(3));
    return ok;
}

constexpr bool angles() {
    bool ok = true;
    constexpr double r = 180_deg;
    constexpr float rf = 180_degf;
    ok = ok && r == xf::radians(180.0) && rf == xf::radians(180.0f) && static_cast<double>(1.5_rad) == 1.5 &&
         static_cast<float>(1.5_radf) == 1.5f;
    ok = ok && static_cast<double>(90_deg) == static_cast<double>(90.0_deg) && (45_deg).to_rad().value == xf::radians(45.0);
    ok = ok && xf::degrees(xf::radians(90.0)) > 89.999 && xf::degrees(xf::pi_v<float>) > 179.99f;
    ok = ok && xf::pi_v<double> > 3.14159 && xf::two_pi_v<float> > 6.28f && xf::half_pi_v<double> < 1.571;
    return ok;
}

} // namespace

// ---- the proofs --------------------------------------------------------------------------------

static_assert(construction<float>() && construction<double>(), "construction and access are constexpr");
static_assert(arithmetic<float>() && arithmetic<double>(), "arithmetic is constexpr");
static_assert(products<float>() && products<double>(), "dot, cross, matrix and quaternion products, rotate are constexpr");
static_assert(matrix_functions<float>() && matrix_functions<double>(), "transpose, trace, determinant, max_abs are constexpr");
static_assert(quaternion_functions<float>() && quaternion_functions<double>(), "conjugate and canonical are constexpr");
static_assert(comparisons_and_componentwise<float>() && comparisons_and_componentwise<double>(), "approx_equal, cwise_*, lerp are constexpr");
static_assert(angles(), "degree literals and radians/degrees are constexpr");

XT_TYPED_SUITE(Constexpr);

// se3.hpp: the twist algebra, hat and vee, ad, the bracket and the mat6 operations.
template <class T>
constexpr bool lie_algebra() {
    const xf::twist<T> a{xf::vec3<T>(T(1), T(2), T(3)), xf::vec3<T>(T(0), T(0), T(1))};
    const xf::twist<T> b{xf::vec3<T>(T(-1), T(0), T(2)), xf::vec3<T>(T(1), T(0), T(0))};
    const xf::twist<T> c = xf::se3::bracket(a, b);
    const xf::mat6<T> ad = xf::se3::ad(a);
    const xf::mat6<T> adt = xf::transpose(xf::mat6<T>::identity() * ad);
    // [a, b] = (phi_a x rho_b + rho_a x phi_b, phi_a x phi_b) = ((0, -1, 0) + (0, 3, -2), (0, 1, 0))
    return c == xf::twist<T>{xf::vec3<T>(T(0), T(2), T(-2)), xf::vec3<T>(T(0), T(1), T(0))} && ad * b == c &&
           xf::se3::vee(xf::se3::hat(a)) == a && (a + b) - b == a && -a * T(2) == a * T(-2) && T(2) * a == a * T(2) &&
           a != b && adt.at(4, 0) == ad.at(0, 4) && xf::mat6<T>::zero().at(0, 0) == T(0) && a[4] == T(0) && a[5] == T(1);
}

TYPED_TEST(Constexpr, ConstructionAndAccess) { EXPECT_TRUE(construction<TypeParam>()); }
TYPED_TEST(Constexpr, Arithmetic) { EXPECT_TRUE(arithmetic<TypeParam>()); }
TYPED_TEST(Constexpr, Products) { EXPECT_TRUE(products<TypeParam>()); }
TYPED_TEST(Constexpr, MatrixFunctions) { EXPECT_TRUE(matrix_functions<TypeParam>()); }
TYPED_TEST(Constexpr, QuaternionFunctions) { EXPECT_TRUE(quaternion_functions<TypeParam>()); }
TYPED_TEST(Constexpr, ComparisonsAndComponentWise) { EXPECT_TRUE(comparisons_and_componentwise<TypeParam>()); }
TEST(ConstexprAngles, LiteralsAndConversions) { EXPECT_TRUE(angles()); }
TYPED_TEST(Constexpr, LieAlgebra) {
    static_assert(lie_algebra<TypeParam>());
    EXPECT_TRUE(lie_algebra<TypeParam>());
}

TYPED_TEST(Constexpr, FunctionsAreNoexcept) {
    using T = TypeParam;
    const xf::vec3<T> v;
    const xf::vec4<T> v4;
    const xf::mat3<T> m;
    const xf::mat4<T> m4;
    const xf::quat<T> q;
    static_assert(noexcept(xf::vec3<T>()) && noexcept(xf::vec3<T>(xf::uninit)) && noexcept(xf::quat<T>::from_wxyz(T(1), T(0), T(0), T(0))));
    static_assert(noexcept(v + v) && noexcept(v * T(2)) && noexcept(v / T(2)) && noexcept(v == v) && noexcept(v[0]));
    static_assert(noexcept(xf::dot(v, v)) && noexcept(xf::cross(v, v)) && noexcept(xf::length(v)) && noexcept(xf::normalize(v4)));
    static_assert(noexcept(xf::distance(v, v)) && noexcept(xf::lerp(v, v, T(0))) && noexcept(xf::is_finite(v)));
    static_assert(noexcept(xf::cwise_min(v, v)) && noexcept(xf::approx_equal(v, v)) && noexcept(xf::max_abs(v)));
    static_assert(noexcept(m * m) && noexcept(m4 * v4) && noexcept(xf::transpose(m)) && noexcept(xf::determinant(m4)));
    static_assert(noexcept(xf::trace(m)) && noexcept(xf::linear_part(m4)) && noexcept(xf::approx_equal(m, m)) && noexcept(m[0]));
    static_assert(noexcept(q * q) && noexcept(xf::conjugate(q)) && noexcept(xf::normalize(q)) && noexcept(xf::inverse(q)));
    static_assert(noexcept(xf::rotate(q, v)) && noexcept(q * v) && noexcept(xf::canonical(q)) && noexcept(xf::angle(q)));
    static_assert(noexcept(xf::axis(q)) && noexcept(xf::angular_distance(q, q)) && noexcept(xf::same_rotation(q, q)));
    static_assert(noexcept(xf::norm(q)) && noexcept(xf::approx_equal(q, q)) && noexcept(xf::is_finite(q)));
    static_assert(noexcept(xf::radians(T(1))) && noexcept(xf::degrees(T(1))) && noexcept(static_cast<T>(xf::deg<T>{T(1)})));
    SUCCEED();
}
