// Conformance: xform/angle.hpp. radians/degrees against long double and GLM 0.9.9.8, the
// constants, and the deg<T>/rad<T> literals: they convert to radians of their own scalar type
// and to nothing else, so one `T angle` overload serves degrees and radians alike.
#include "core_support.hpp"

#include <glm/gtc/constants.hpp>

namespace xf = xform;
using namespace xform::literals;

namespace {

constexpr int kSamples = 5000;
constexpr xt::ld kPi = 3.141592653589793238462643383279502884L;

/// Distance in units in the last place between two finite values of T.
template <class T>
long ulp_distance(T a, T b) {
    long n = 0;
    while (a != b && n < 1000) {
        a = std::nextafter(a, b);
        ++n;
    }
    return n;
}

// Detects whether angle_scalar_t<A> names a type.
template <class A, class = void>
struct has_angle_scalar : std::false_type {};
template <class A>
struct has_angle_scalar<A, std::void_t<xf::angle_scalar_t<A>>> : std::true_type {};

/// What a builder such as rotation_x looks like: one overload, a plain T in radians.
template <class T>
T takes_radians(xf::type_identity_t<T> angle) {
    return angle;
}

} // namespace

// ==== radians and degrees ========================================================================

XT_TYPED_SUITE(AngleConversion);

TYPED_TEST(AngleConversion, RadiansWithinOneEpsOfLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(301);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const T d = static_cast<T>(r.uniform(-720, 720));
        w.add(xt::rel_err_eps(xf::radians(d), static_cast<xt::ld>(d) * kPi / 180), [&] { return xt::str(d); });
    }
    // The factor pi/180 rounded once (0.5 eps) and the product (0.5 eps).
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 1) << " at " << w.where;
}

TYPED_TEST(AngleConversion, DegreesWithinOneEpsOfLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(302);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const T a = static_cast<T>(r.uniform(-20, 20));
        w.add(xt::rel_err_eps(xf::degrees(a), static_cast<xt::ld>(a) * 180 / kPi), [&] { return xt::str(a); });
    }
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 1) << " at " << w.where;
}

TYPED_TEST(AngleConversion, RadiansAndDegreesMatchGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(303);
    for (int k = 0; k < kSamples; ++k) {
        const T d = static_cast<T>(r.uniform(-720, 720));
        ASSERT_EQ(xf::radians(d), glm::radians(d)) << d;
        ASSERT_EQ(xf::degrees(d), glm::degrees(d)) << d;
    }
}

TYPED_TEST(AngleConversion, RoundTripWithinTwoEps) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(304);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const T d = static_cast<T>(r.uniform(-720, 720));
        w.add(xt::rel_err_eps(xf::degrees(xf::radians(d)), static_cast<xt::ld>(d)), [&] { return xt::str(d); });
    }
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 2) << " at " << w.where;
}

TYPED_TEST(AngleConversion, SpecialValues) {
    using T = TypeParam;
    EXPECT_EQ(xf::radians(T(0)), T(0));
    EXPECT_TRUE(std::signbit(xf::radians(-T(0))));
    EXPECT_LE(ulp_distance(xf::radians(T(180)), xf::pi_v<T>), 1);
    EXPECT_LE(ulp_distance(xf::radians(T(90)), xf::half_pi_v<T>), 1);
    EXPECT_LE(ulp_distance(xf::degrees(xf::pi_v<T>), T(180)), 1);
    EXPECT_TRUE(std::isnan(xf::radians(xt::nan_v<T>())));
    EXPECT_EQ(xf::radians(xt::inf_v<T>()), xt::inf_v<T>());
}

TYPED_TEST(AngleConversion, ConstantsAreCorrectlyRoundedAndMatchGlm) {
    using T = TypeParam;
    // pi rounded to T is within half an ulp of pi.
    const xt::ld half_ulp = static_cast<xt::ld>(std::nextafter(xf::pi_v<T>, T(4)) - xf::pi_v<T>) / 2;
    EXPECT_LE(std::fabs(static_cast<xt::ld>(xf::pi_v<T>) - kPi), half_ulp);
    EXPECT_LE(std::fabs(static_cast<xt::ld>(xf::two_pi_v<T>) - 2 * kPi), 2 * half_ulp);
    EXPECT_LE(std::fabs(static_cast<xt::ld>(xf::half_pi_v<T>) - kPi / 2), half_ulp / 2);
    EXPECT_EQ(xf::pi_v<T>, glm::pi<T>());
    EXPECT_EQ(xf::two_pi_v<T>, glm::two_pi<T>());
    EXPECT_EQ(xf::half_pi_v<T>, glm::half_pi<T>());
}

// ==== deg<T> and rad<T> ============================================================================

XT_TYPED_SUITE(AngleTypes);

TYPED_TEST(AngleTypes, DegConvertsToRadiansOfItsOwnTypeOnly) {
    using T = TypeParam;
    using U = std::conditional_t<std::is_same_v<T, float>, double, float>;
    static_assert(std::is_convertible_v<xf::deg<T>, T>);
    static_assert(!std::is_convertible_v<xf::deg<T>, U>, "no silent float/double mixing");
    static_assert(!std::is_convertible_v<xf::deg<T>, long double>);
    static_assert(!std::is_convertible_v<xf::deg<T>, int>);
    static_assert(!std::is_convertible_v<xf::deg<T>, xf::rad<T>>);
    const T r = xf::deg<T>{T(45)};
    EXPECT_EQ(r, xf::radians(T(45)));
}

TYPED_TEST(AngleTypes, RadConvertsToItsValueOfItsOwnTypeOnly) {
    using T = TypeParam;
    using U = std::conditional_t<std::is_same_v<T, float>, double, float>;
    static_assert(std::is_convertible_v<xf::rad<T>, T>);
    static_assert(!std::is_convertible_v<xf::rad<T>, U>);
    static_assert(!std::is_convertible_v<xf::rad<T>, int>);
    const T r = xf::rad<T>{T(1.25)};
    EXPECT_EQ(r, T(1.25));
}

TYPED_TEST(AngleTypes, ToRadGivesTheSameAngle) {
    using T = TypeParam;
    const xf::deg<T> d{T(30)};
    const xf::rad<T> r = d.to_rad();
    EXPECT_EQ(r.value, xf::radians(T(30)));
    EXPECT_EQ(static_cast<T>(r), static_cast<T>(d));
}

TYPED_TEST(AngleTypes, OneOverloadTakesDegreesRadiansAndPlainScalars) {
    using T = TypeParam;
    EXPECT_EQ(takes_radians<T>(xf::deg<T>{T(90)}), xf::radians(T(90)));
    EXPECT_EQ(takes_radians<T>(xf::rad<T>{T(0.5)}), T(0.5));
    EXPECT_EQ(takes_radians<T>(T(0.25)), T(0.25));
}

TYPED_TEST(AngleTypes, AngleScalarTypeIsDefinedForAnglesOnly) {
    using T = TypeParam;
    static_assert(std::is_same_v<xf::angle_scalar_t<T>, T>);
    static_assert(std::is_same_v<xf::angle_scalar_t<xf::deg<T>>, T>);
    static_assert(std::is_same_v<xf::angle_scalar_t<const xf::rad<T>&>, T>);
    static_assert(std::is_same_v<xf::angle_scalar_t<T&&>, T>);
    static_assert(!has_angle_scalar<int>::value, "ints are rejected at compile time");
    static_assert(!has_angle_scalar<long double>::value);
    static_assert(!has_angle_scalar<xf::vec3<T>>::value);
    SUCCEED();
}

// ==== literals ======================================================================================

TEST(AngleLiterals, DegAndRadGiveDoubleAndTheSuffixFGivesFloat) {
    static_assert(std::is_same_v<decltype(90_deg), xf::deg<double>>);
    static_assert(std::is_same_v<decltype(90.5_deg), xf::deg<double>>);
    static_assert(std::is_same_v<decltype(90_degf), xf::deg<float>>);
    static_assert(std::is_same_v<decltype(1.5_rad), xf::rad<double>>);
    static_assert(std::is_same_v<decltype(1_radf), xf::rad<float>>);
    EXPECT_EQ((90_deg).value, 90.0);
    EXPECT_EQ((90.5_deg).value, 90.5);
    EXPECT_EQ((90_degf).value, 90.0f);
    EXPECT_EQ((1.5_rad).value, 1.5);
    EXPECT_EQ((1.5_radf).value, 1.5f);
}

TEST(AngleLiterals, IntegerAndFloatingFormsAgree) {
    EXPECT_EQ(static_cast<double>(90_deg), static_cast<double>(90.0_deg));
    EXPECT_EQ(static_cast<float>(45_degf), static_cast<float>(45.0_degf));
    EXPECT_EQ(static_cast<double>(2_rad), 2.0);
}

TEST(AngleLiterals, NinetyDegreesIsHalfPiWithinOneUlp) {
    const double r = 90_deg;
    const float f = 90_degf;
    EXPECT_LE(ulp_distance(r, xf::half_pi_v<double>), 1);
    EXPECT_LE(ulp_distance(f, xf::half_pi_v<float>), 1);
}

TEST(AngleLiterals, DegDoubleDoesNotConvertToFloat) {
    static_assert(!std::is_convertible_v<decltype(90_deg), float>, "deg<double> must not narrow to float");
    static_assert(!std::is_convertible_v<decltype(90_degf), double>, "deg<float> must not widen silently");
    static_assert(!std::is_convertible_v<decltype(1.5_rad), float>);
    SUCCEED();
}

// ==== header bug (reported, pending a fix in include/xform/angle.hpp) ===========================
// `-90_deg` does not compile (GCC: no match for operator-; Clang: invalid argument type), so
// `rotation_x(-90_deg)` cannot be written: built-in operator candidates are not found through
// deg<T>'s conversion function template. Fix: give deg<T> and rad<T> a unary minus returning
// the same type. Detected here without breaking the build.

namespace {
template <class A, class = void>
struct negatable : std::false_type {};
template <class A>
struct negatable<A, std::void_t<decltype(-std::declval<A>())>> : std::true_type {};

template <class T, class A>
T negated_radians(A a) {
    if constexpr (negatable<A>::value) {
        return -a;
    } else {
        return std::numeric_limits<T>::quiet_NaN();
    }
}
} // namespace

TEST(AngleLiterals, NegatedLiteralIsNegativeRadians) {
    EXPECT_TRUE(negatable<xf::deg<double>>::value) << "-90_deg does not compile: deg<T> has no unary minus";
    EXPECT_TRUE(negatable<xf::rad<float>>::value) << "-1.5_radf does not compile: rad<T> has no unary minus";
    EXPECT_EQ(negated_radians<double>(90_deg), -xf::radians(90.0));
    EXPECT_EQ(negated_radians<float>(90_degf), -xf::radians(90.0f));
    EXPECT_EQ(negated_radians<double>(1.5_rad), -1.5);
}
