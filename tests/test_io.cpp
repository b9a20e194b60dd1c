// Conformance: xform/io.hpp. operator<< for every type, exact strings at the stream's default
// precision (6 significant digits): vectors as (x, y, z), matrices row by row as
// [r0; r1; ...], quaternions as quat(x=.., y=.., z=.., w=..) so that the storage order is
// unmistakable, angles with their unit.
#include "core_support.hpp"

#include <iomanip>
#include <sstream>

namespace xf = xform;
using namespace xform::literals;

namespace {

template <class X>
std::string print(const X& x) {
    std::ostringstream os;
    os << x;
    return os.str();
}

template <class X>
std::wstring wprint(const X& x) {
    std::wostringstream os;
    os << x;
    return os.str();
}

} // namespace

XT_TYPED_SUITE(Io);

TYPED_TEST(Io, Vec2PrintsComponentsInParentheses) {
    using T = TypeParam;
    EXPECT_EQ(print(xf::vec2<T>(T(1), T(-2.5))), "(1, -2.5)");
}

TYPED_TEST(Io, Vec3PrintsComponentsInParentheses) {
    using T = TypeParam;
    EXPECT_EQ(print(xf::vec3<T>(T(1), T(2), T(3))), "(1, 2, 3)");
    EXPECT_EQ(print(xf::vec3<T>(T(0.1), T(-0.25), T(1e10))), "(0.1, -0.25, 1e+10)");
}

TYPED_TEST(Io, Vec4PrintsComponentsInParentheses) {
    using T = TypeParam;
    EXPECT_EQ(print(xf::vec4<T>(T(0.5), -T(0), T(1) / T(3), T(4))), "(0.5, -0, 0.333333, 4)");
}

TYPED_TEST(Io, Mat2PrintsRowByRow) {
    using T = TypeParam;
    EXPECT_EQ(print(xf::mat2<T>::from_rows({T(1), T(2)}, {T(3), T(4)})), "[1, 2; 3, 4]");
}

TYPED_TEST(Io, Mat3PrintsRowByRow) {
    using T = TypeParam;
    EXPECT_EQ(print(xf::mat3<T>()), "[1, 0, 0; 0, 1, 0; 0, 0, 1]");
    const auto m = xf::mat3<T>::from_columns({T(1), T(2), T(3)}, {T(4), T(5), T(6)}, {T(7), T(8), T(9)});
    EXPECT_EQ(print(m), "[1, 4, 7; 2, 5, 8; 3, 6, 9]");  // columns are stored, rows are printed
}

TYPED_TEST(Io, Mat4PrintsRowByRowWithTheTranslationInTheLastColumn) {
    using T = TypeParam;
    xf::mat4<T> m;
    m[3] = xf::vec4<T>(T(5), T(6), T(7), T(1));
    EXPECT_EQ(print(m), "[1, 0, 0, 5; 0, 1, 0, 6; 0, 0, 1, 7; 0, 0, 0, 1]");
}

TYPED_TEST(Io, QuatPrintsNamedComponentsInStorageOrder) {
    using T = TypeParam;
    EXPECT_EQ(print(xf::quat<T>::from_wxyz(T(4), T(1), T(2), T(3))), "quat(x=1, y=2, z=3, w=4)");
    EXPECT_EQ(print(xf::quat<T>()), "quat(x=0, y=0, z=0, w=1)");
}

TYPED_TEST(Io, AnglesPrintTheirUnit) {
    using T = TypeParam;
    EXPECT_EQ(print(xf::deg<T>{T(90)}), "90 deg");
    EXPECT_EQ(print(xf::rad<T>{T(1.5)}), "1.5 rad");
}

TEST(IoLiterals, LiteralsPrintTheirUnit) {
    EXPECT_EQ(print(45_deg), "45 deg");
    EXPECT_EQ(print(0.25_radf), "0.25 rad");
}

TYPED_TEST(Io, NonFiniteValuesPrintAsTheStreamDoes) {
    using T = TypeParam;
    EXPECT_EQ(print(xf::vec3<T>(xt::nan_v<T>(), xt::inf_v<T>(), -xt::inf_v<T>())), "(nan, inf, -inf)");
}

TYPED_TEST(Io, StreamPrecisionIsHonoured) {
    using T = TypeParam;
    std::ostringstream os;
    os << std::setprecision(3) << xf::vec3<T>(T(3.14159), T(2.71828), T(1.41421)) << ' '
       << xf::quat<T>::from_xyzw(T(0.123456), T(0), T(0), T(0.987654));
    EXPECT_EQ(os.str(), "(3.14, 2.72, 1.41) quat(x=0.123, y=0, z=0, w=0.988)");
    std::ostringstream fixed;
    fixed << std::fixed << std::setprecision(2) << xf::vec2<T>(T(1), T(0.5));
    EXPECT_EQ(fixed.str(), "(1.00, 0.50)");
}

TYPED_TEST(Io, OperatorsChainAndReturnTheStream) {
    using T = TypeParam;
    std::ostringstream os;
    std::ostream& r = (os << xf::vec2<T>(T(1), T(2)));
    EXPECT_EQ(&r, &os);
    os << " and " << xf::mat2<T>();
    EXPECT_EQ(os.str(), "(1, 2) and [1, 0; 0, 1]");
}

TYPED_TEST(Io, WideStreamsPrintTheSameText) {
    using T = TypeParam;
    EXPECT_EQ(wprint(xf::vec3<T>(T(1), T(2), T(3))), L"(1, 2, 3)");
    EXPECT_EQ(wprint(xf::quat<T>()), L"quat(x=0, y=0, z=0, w=1)");
    EXPECT_EQ(wprint(xf::mat2<T>()), L"[1, 0; 0, 1]");
}

TYPED_TEST(Io, GoogleTestPrintsValuesThroughOperatorShift) {
    using T = TypeParam;
    // Failure messages show the values, not bytes.
    EXPECT_EQ(::testing::PrintToString(xf::vec3<T>(T(1), T(2), T(3))), "(1, 2, 3)");
    EXPECT_EQ(::testing::PrintToString(xf::quat<T>()), "quat(x=0, y=0, z=0, w=1)");
    EXPECT_EQ(::testing::PrintToString(xf::mat2<T>()), "[1, 0; 0, 1]");
}
