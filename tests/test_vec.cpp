// Conformance: xform/vec.hpp. vec2/3/4 over float and double, checked against GLM 0.9.9.8
// (through xform/glm.hpp) and against long double references computed from the same rounded
// inputs. Tolerances are in units of the type's epsilon (eps = 2^-23 float, 2^-52 double);
// the bounds are the textbook ones (Higham, "Accuracy and Stability of Numerical Algorithms",
// section 3.1: a sum of n products is within (n/2) eps of sum |a_i b_i|).
#include "core_support.hpp"

#include <glm/gtx/exterior_product.hpp>

namespace xf = xform;

namespace {

constexpr int kSamples = 2000;
// Slack for the long double reference itself: its own rounding is 2^-64 relative, 2^-11 eps of
// double, so a bound of b eps is checked as b * (1 + 2^-10).
constexpr xt::ld kRefSlack = 1 + 1.0L / 1024;

template <class V>
V nan_at(int i) {
    V v(typename V::value_type(1));
    v[i] = xt::nan_v<typename V::value_type>();
    return v;
}

/// Elementwise check that `got` is the correctly rounded value of `ref`: at most 0.5 eps relative.
template <class V>
xt::ld worst_rel_err(const V& got, const xt::larr_of<V>& ref) {
    using T = typename V::value_type;
    xt::ld e = 0;
    for (int i = 0; i < V::size; ++i) e = std::fmax(e, xt::rel_err_eps<T>(got[i], xt::at(ref, i)));
    return e;
}

} // namespace

// ==== construction and access ===================================================================

XT_TYPED_SUITE(VecConstruct);

TYPED_TEST(VecConstruct, ComponentConstructorSetsMembersInOrder) {
    using T = TypeParam;
    const xf::vec2<T> a(T(1), T(2));
    const xf::vec3<T> b(T(1), T(2), T(3));
    const xf::vec4<T> c(T(1), T(2), T(3), T(4));
    EXPECT_EQ(a.x, T(1));
    EXPECT_EQ(a.y, T(2));
    EXPECT_EQ(b.x, T(1));
    EXPECT_EQ(b.y, T(2));
    EXPECT_EQ(b.z, T(3));
    EXPECT_EQ(c.x, T(1));
    EXPECT_EQ(c.y, T(2));
    EXPECT_EQ(c.z, T(3));
    EXPECT_EQ(c.w, T(4));
}

TYPED_TEST(VecConstruct, ScalarConstructorSetsEveryComponent) {
    using T = TypeParam;
    EXPECT_EQ(xf::vec2<T>(T(2.5)), xf::vec2<T>(T(2.5), T(2.5)));
    EXPECT_EQ(xf::vec3<T>(T(2.5)), xf::vec3<T>(T(2.5), T(2.5), T(2.5)));
    EXPECT_EQ(xf::vec4<T>(T(2.5)), xf::vec4<T>(T(2.5), T(2.5), T(2.5), T(2.5)));
    static_assert(!std::is_convertible_v<T, xf::vec3<T>>, "the scalar constructor is explicit");
}

TYPED_TEST(VecConstruct, WideningConstructorsAppendAComponent) {
    using T = TypeParam;
    EXPECT_EQ(xf::vec3<T>(xf::vec2<T>(T(1), T(2)), T(3)), xf::vec3<T>(T(1), T(2), T(3)));
    EXPECT_EQ(xf::vec4<T>(xf::vec3<T>(T(1), T(2), T(3)), T(4)), xf::vec4<T>(T(1), T(2), T(3), T(4)));
}

TYPED_TEST(VecConstruct, IndexRefersToTheMembersInOrder) {
    using T = TypeParam;
    xt::for_each_size([](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        V v;
        for (int i = 0; i < N; ++i) v[i] = T(10 + i);
        const V& cv = v;
        for (int i = 0; i < N; ++i) {
            EXPECT_EQ(&v[i], v.data() + i) << "N=" << N << " i=" << i;
            EXPECT_EQ(&cv[i], cv.data() + i) << "N=" << N << " i=" << i;
            EXPECT_EQ(cv[i], T(10 + i));
        }
        EXPECT_EQ(v.x, T(10));
        EXPECT_EQ(v.y, T(11));
    });
}

TYPED_TEST(VecConstruct, SwizzlesDropTheLastComponent) {
    using T = TypeParam;
    EXPECT_EQ(xf::vec3<T>(T(1), T(2), T(3)).xy(), xf::vec2<T>(T(1), T(2)));
    EXPECT_EQ(xf::vec4<T>(T(1), T(2), T(3), T(4)).xyz(), xf::vec3<T>(T(1), T(2), T(3)));
    // GLM's truncating constructors are the counterpart.
    EXPECT_TRUE(xt::same_bits(xf::vec3<T>(T(1), T(2), T(3)).xy(), glm::vec<2, T>(xf::to_glm(xf::vec3<T>(T(1), T(2), T(3))))));
    EXPECT_TRUE(xt::same_bits(xf::vec4<T>(T(1), T(2), T(3), T(4)).xyz(), glm::vec<3, T>(xf::to_glm(xf::vec4<T>(T(1), T(2), T(3), T(4))))));
}

TYPED_TEST(VecConstruct, UnitAxesAreTheBasisVectors) {
    using T = TypeParam;
    EXPECT_EQ(xf::vec3<T>::unit_x(), xf::vec3<T>(T(1), T(0), T(0)));
    EXPECT_EQ(xf::vec3<T>::unit_y(), xf::vec3<T>(T(0), T(1), T(0)));
    EXPECT_EQ(xf::vec3<T>::unit_z(), xf::vec3<T>(T(0), T(0), T(1)));
}

TYPED_TEST(VecConstruct, UninitTagCompilesAndIsExplicit) {
    using T = TypeParam;
    static_assert(std::is_constructible_v<xf::vec2<T>, xf::uninit_t>);
    static_assert(std::is_constructible_v<xf::vec3<T>, xf::uninit_t>);
    static_assert(std::is_constructible_v<xf::vec4<T>, xf::uninit_t>);
    static_assert(!std::is_convertible_v<xf::uninit_t, xf::vec3<T>>, "the uninit constructor is explicit");
    static_assert(std::is_nothrow_constructible_v<xf::vec3<T>, xf::uninit_t>);
    xf::vec3<T> v(xf::uninit);  // storage left uninitialized: written before it is read
    v = xf::vec3<T>(T(1), T(2), T(3));
    EXPECT_EQ(v, xf::vec3<T>(T(1), T(2), T(3)));
}

TYPED_TEST(VecConstruct, FloatAndDoubleConvertOnlyExplicitly) {
    using T = TypeParam;
    using U = std::conditional_t<std::is_same_v<T, float>, double, float>;
    static_assert(!std::is_convertible_v<xf::vec2<U>, xf::vec2<T>>);
    static_assert(!std::is_convertible_v<xf::vec3<U>, xf::vec3<T>>);
    static_assert(!std::is_convertible_v<xf::vec4<U>, xf::vec4<T>>);
    static_assert(std::is_constructible_v<xf::vec3<T>, xf::vec3<U>>);
    // Each component goes through static_cast: double to float rounds to nearest, float to
    // double is exact.
    const xf::vec3<U> u(static_cast<U>(0.1L), static_cast<U>(-1e-3L), static_cast<U>(1234.5678L));
    const xf::vec3<T> t(u);
    EXPECT_EQ(t, xf::vec3<T>(static_cast<T>(u.x), static_cast<T>(u.y), static_cast<T>(u.z)));
    EXPECT_EQ(xf::vec2<T>(xf::vec2<U>(U(1), U(2))), xf::vec2<T>(T(1), T(2)));
    EXPECT_EQ(xf::vec4<T>(xf::vec4<U>(U(1), U(2), U(3), U(4))), xf::vec4<T>(T(1), T(2), T(3), T(4)));
}

// ==== arithmetic: bit-exact against GLM, correctly rounded against long double ==================

XT_TYPED_SUITE(VecArithmetic);

TYPED_TEST(VecArithmetic, AddMatchesGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(11);
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r), b = xt::random_vec<V>(r);
            ASSERT_TRUE(xt::same_bits(a + b, xf::to_glm(a) + xf::to_glm(b))) << a << " + " << b;
        }
    });
}

TYPED_TEST(VecArithmetic, AddIsCorrectlyRounded) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(12);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec_log<V>(r, -3, 3), b = xt::random_vec_log<V>(r, -3, 3);
            xt::larr_of<V> ref{};
            for (int i = 0; i < N; ++i) ref[static_cast<std::size_t>(i)] = static_cast<xt::ld>(a[i]) + static_cast<xt::ld>(b[i]);
            w.add(worst_rel_err(a + b, ref), [&] { return xt::str(a, b); });
        }
    });
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 0.5L * kRefSlack) << " at " << w.where;
}

TYPED_TEST(VecArithmetic, SubtractMatchesGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(13);
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r), b = xt::random_vec<V>(r);
            ASSERT_TRUE(xt::same_bits(a - b, xf::to_glm(a) - xf::to_glm(b))) << a << " - " << b;
        }
    });
}

TYPED_TEST(VecArithmetic, SubtractIsCorrectlyRounded) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(14);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec_log<V>(r, -3, 3), b = xt::random_vec_log<V>(r, -3, 3);
            xt::larr_of<V> ref{};
            for (int i = 0; i < N; ++i) ref[static_cast<std::size_t>(i)] = static_cast<xt::ld>(a[i]) - static_cast<xt::ld>(b[i]);
            w.add(worst_rel_err(a - b, ref), [&] { return xt::str(a, b); });
        }
    });
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 0.5L * kRefSlack) << " at " << w.where;
}

TYPED_TEST(VecArithmetic, NegateMatchesGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(20);
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r);
            ASSERT_TRUE(xt::same_bits(-a, -xf::to_glm(a))) << "-" << a;
        }
    });
}

TYPED_TEST(VecArithmetic, NegateFlipsTheSignOfZero) {
    using T = TypeParam;
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        V v(T(0));
        v[0] = T(-1.5);
        v[1] = -T(0);
        const V neg = -v;
        EXPECT_EQ(neg[0], T(1.5));
        EXPECT_FALSE(std::signbit(neg[1])) << neg;
        for (int i = 2; i < V::size; ++i) EXPECT_TRUE(std::signbit(neg[i])) << neg;
        const V g = xf::from_glm(-xf::to_glm(v));
        if (!xt::same_bits(neg, xf::to_glm(neg)) || !xt::same_bits(g, xf::to_glm(neg)))
            xt::record_glm_defect("glm unary minus on vec" + std::to_string(V::size) + " computes 0 - v", "-" + xt::str(v) + " = " + xt::str(g));
    });
}

TYPED_TEST(VecArithmetic, ScalarMultiplyMatchesGlmExactlyOnBothSides) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(15);
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r);
            const T s = static_cast<T>(r.uniform(-10, 10));
            ASSERT_TRUE(xt::same_bits(a * s, xf::to_glm(a) * s)) << a << " * " << s;
            ASSERT_TRUE(xt::same_bits(s * a, s * xf::to_glm(a))) << s << " * " << a;
        }
    });
}

TYPED_TEST(VecArithmetic, ScalarMultiplyIsCorrectlyRounded) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(16);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec_log<V>(r, -3, 3);
            const T s = static_cast<T>(r.uniform(-10, 10));
            xt::larr_of<V> ref{};
            for (int i = 0; i < N; ++i) ref[static_cast<std::size_t>(i)] = static_cast<xt::ld>(a[i]) * static_cast<xt::ld>(s);
            w.add(worst_rel_err(a * s, ref), [&] { return xt::str(a, s); });
        }
    });
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 0.5L * kRefSlack) << " at " << w.where;
}

TYPED_TEST(VecArithmetic, ScalarDivideMatchesGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(17);
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r);
            const T s = static_cast<T>(r.uniform(0.1L, 10));
            ASSERT_TRUE(xt::same_bits(a / s, xf::to_glm(a) / s)) << a << " / " << s;
        }
    });
}

TYPED_TEST(VecArithmetic, ScalarDivideIsCorrectlyRounded) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(18);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec_log<V>(r, -3, 3);
            const T s = static_cast<T>(r.uniform(0.1L, 10));
            xt::larr_of<V> ref{};
            for (int i = 0; i < N; ++i) ref[static_cast<std::size_t>(i)] = static_cast<xt::ld>(a[i]) / static_cast<xt::ld>(s);
            w.add(worst_rel_err(a / s, ref), [&] { return xt::str(a, s); });
        }
    });
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 0.5L * kRefSlack) << " at " << w.where;
}

TYPED_TEST(VecArithmetic, DivideByZeroFollowsIeee) {
    using T = TypeParam;
    const xf::vec3<T> v = xf::vec3<T>(T(1), T(-1), T(0)) / T(0);
    EXPECT_EQ(v.x, xt::inf_v<T>());
    EXPECT_EQ(v.y, -xt::inf_v<T>());
    EXPECT_TRUE(std::isnan(v.z));
}

TYPED_TEST(VecArithmetic, CompoundAssignmentEqualsTheBinaryOperator) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(19);
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < 100; ++k) {
            const V a = xt::random_vec<V>(r), b = xt::random_vec<V>(r);
            const T s = static_cast<T>(r.uniform(0.5L, 2));
            V c = a;
            EXPECT_EQ(c += b, a + b);
            c = a;
            EXPECT_EQ(c -= b, a - b);
            c = a;
            EXPECT_EQ(c *= s, a * s);
            c = a;
            EXPECT_EQ(c /= s, a / s);
        }
    });
}

TYPED_TEST(VecArithmetic, EqualityIsExactIeeeComparison) {
    using T = TypeParam;
    const xf::vec3<T> a(T(1), T(2), T(3));
    EXPECT_TRUE(a == a);
    EXPECT_FALSE(a != a);
    EXPECT_FALSE(a == xf::vec3<T>(T(1), T(2), std::nextafter(T(3), T(4))));
    EXPECT_TRUE(xf::vec3<T>(T(0), T(0), T(0)) == xf::vec3<T>(-T(0), T(0), -T(0)));  // -0 == +0
    const auto n = nan_at<xf::vec3<T>>(1);
    EXPECT_FALSE(n == n);  // NaN != NaN
    EXPECT_TRUE(n != n);
}

// ==== named component-wise operations ==========================================================

XT_TYPED_SUITE(VecCwise);

TYPED_TEST(VecCwise, MulMatchesGlmVectorProductExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(21);
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r), b = xt::random_vec<V>(r);
            ASSERT_TRUE(xt::same_bits(xf::cwise_mul(a, b), xf::to_glm(a) * xf::to_glm(b))) << a << " .* " << b;
        }
    });
}

TYPED_TEST(VecCwise, DivMatchesGlmVectorQuotientExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(22);
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r), b = xt::random_vec<V>(r, 0.1L, 2);
            ASSERT_TRUE(xt::same_bits(xf::cwise_div(a, b), xf::to_glm(a) / xf::to_glm(b))) << a << " ./ " << b;
        }
    });
}

TYPED_TEST(VecCwise, MinMatchesGlmWithoutNaN) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(23);
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r), b = xt::random_vec<V>(r);
            ASSERT_TRUE(xt::same_bits(xf::cwise_min(a, b), glm::min(xf::to_glm(a), xf::to_glm(b)))) << a << ", " << b;
        }
    });
}

TYPED_TEST(VecCwise, MaxMatchesGlmWithoutNaN) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(24);
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r), b = xt::random_vec<V>(r);
            ASSERT_TRUE(xt::same_bits(xf::cwise_max(a, b), glm::max(xf::to_glm(a), xf::to_glm(b)))) << a << ", " << b;
        }
    });
}

TYPED_TEST(VecCwise, MinPropagatesNaNFromEitherArgument) {
    using T = TypeParam;
    const T nan = xt::nan_v<T>();
    const xf::vec3<T> a(nan, T(1), T(2)), b(T(0), nan, T(1));
    const xf::vec3<T> m = xf::cwise_min(a, b);
    EXPECT_TRUE(std::isnan(m.x));
    EXPECT_TRUE(std::isnan(m.y));
    EXPECT_EQ(m.z, T(1));
    const auto g = glm::min(xf::to_glm(a), xf::to_glm(b));
    if (!std::isnan(g.y)) xt::record_glm_defect("glm::min drops a NaN in its second argument", "min((nan, 1, 2), (0, nan, 1)) = " + xt::str(xf::from_glm(g)));
}

TYPED_TEST(VecCwise, MaxPropagatesNaNFromEitherArgument) {
    using T = TypeParam;
    const T nan = xt::nan_v<T>();
    const xf::vec3<T> a(nan, T(1), T(2)), b(T(0), nan, T(1));
    const xf::vec3<T> m = xf::cwise_max(a, b);
    EXPECT_TRUE(std::isnan(m.x));
    EXPECT_TRUE(std::isnan(m.y));
    EXPECT_EQ(m.z, T(2));
    const auto g = glm::max(xf::to_glm(a), xf::to_glm(b));
    if (!std::isnan(g.y)) xt::record_glm_defect("glm::max drops a NaN in its second argument", "max((nan, 1, 2), (0, nan, 1)) = " + xt::str(xf::from_glm(g)));
}

TYPED_TEST(VecCwise, AbsMatchesGlmOnNonZeroValues) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(25);
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r);
            ASSERT_TRUE(xt::same_bits(xf::cwise_abs(a), glm::abs(xf::to_glm(a)))) << a;
        }
    });
}

TYPED_TEST(VecCwise, AbsOfNegativeZeroIsPositiveZero) {
    using T = TypeParam;
    const xf::vec3<T> a = xf::cwise_abs(xf::vec3<T>(-T(0), T(-2), T(3)));
    EXPECT_FALSE(std::signbit(a.x));
    EXPECT_EQ(a, xf::vec3<T>(T(0), T(2), T(3)));
    const auto g = glm::abs(xf::to_glm(xf::vec3<T>(-T(0), T(-2), T(3))));
    if (std::signbit(g.x)) xt::record_glm_defect("glm::abs(-0) keeps the sign", "abs(-0) = -0");
}

TYPED_TEST(VecCwise, AbsOfNaNIsNaN) {
    using T = TypeParam;
    const xf::vec3<T> a = xf::cwise_abs(nan_at<xf::vec3<T>>(2));
    EXPECT_TRUE(std::isnan(a.z));
    EXPECT_EQ(a.x, T(1));
}

TYPED_TEST(VecCwise, MaxAbsIsTheLargestMagnitudeAsGlmCompMaxOfAbs) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(26);
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r);
            ASSERT_EQ(xf::max_abs(a), glm::compMax(glm::abs(xf::to_glm(a)))) << a;
        }
    });
    EXPECT_EQ(xf::max_abs(xf::vec3<T>(T(1), T(-7), T(3))), T(7));
}

TYPED_TEST(VecCwise, MaxAbsOfNaNIsNaN) {
    using T = TypeParam;
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isnan(xf::max_abs(nan_at<xf::vec3<T>>(i)))) << "NaN at " << i;
    for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isnan(xf::max_abs(nan_at<xf::vec4<T>>(i)))) << "NaN at " << i;
}

// ==== dot and cross ==============================================================================

XT_TYPED_SUITE(VecDot);

TYPED_TEST(VecDot, MatchesGlm) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(31);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r), b = xt::random_vec<V>(r);
            xt::ld scale = 0;
            for (int i = 0; i < N; ++i) scale += std::fabs(static_cast<xt::ld>(a[i]) * static_cast<xt::ld>(b[i]));
            const xt::ld d = std::fabs(static_cast<xt::ld>(xf::dot(a, b)) - static_cast<xt::ld>(glm::dot(xf::to_glm(a), xf::to_glm(b))));
            // Each is within (N/2) eps * sum|a_i b_i| of the exact value, so within N of each other.
            w.add(d / (scale * xt::eps<T>()) / N, [&] { return xt::str(a, b); });
        }
    });
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 1) << " (per N eps of sum |a_i b_i|) at " << w.where;
}

TYPED_TEST(VecDot, ErrorWithinHalfNEpsOfSumOfAbsoluteProducts) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(32);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec_log<V>(r, -2, 2), b = xt::random_vec_log<V>(r, -2, 2);
            xt::ld ref = 0, scale = 0;
            for (int i = 0; i < N; ++i) {
                const xt::ld p = static_cast<xt::ld>(a[i]) * static_cast<xt::ld>(b[i]);
                ref += p;
                scale += std::fabs(p);
            }
            const xt::ld e = std::fabs(static_cast<xt::ld>(xf::dot(a, b)) - ref) / (scale * xt::eps<T>());
            w.add(e / (N / 2.0L), [&] { return xt::str(a, b); });
        }
    });
    xt::record_measured(std::string("dot ") + xt::type_name<T>() + " (in units of (N/2) eps sum|a_i b_i|)", w.err);
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), kRefSlack) << " (per (N/2) eps of sum |a_i b_i|) at " << w.where;
}

TYPED_TEST(VecDot, NaNPropagates) {
    using T = TypeParam;
    EXPECT_TRUE(std::isnan(xf::dot(nan_at<xf::vec3<T>>(1), xf::vec3<T>(T(1)))));
    EXPECT_TRUE(std::isnan(xf::dot(xf::vec4<T>(T(0)), nan_at<xf::vec4<T>>(3))));
}

XT_TYPED_SUITE(VecCross);

TYPED_TEST(VecCross, MatchesGlm) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(41);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const xf::vec3<T> a = xt::random_vec<xf::vec3<T>>(r), b = xt::random_vec<xf::vec3<T>>(r);
        const xf::vec3<T> c = xf::cross(a, b);
        const xf::vec3<T> g = xf::from_glm(glm::cross(xf::to_glm(a), xf::to_glm(b)));
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3, l = (i + 2) % 3;
            const xt::ld scale = std::fabs(static_cast<xt::ld>(a[j]) * static_cast<xt::ld>(b[l])) +
                                 std::fabs(static_cast<xt::ld>(a[l]) * static_cast<xt::ld>(b[j]));
            const xt::ld d = std::fabs(static_cast<xt::ld>(c[i]) - static_cast<xt::ld>(g[i]));
            w.add(scale > 0 ? d / (scale * xt::eps<T>()) : d, [&] { return xt::str(a, b); });
        }
    }
    // Each component is within 1 eps of (|a_j b_l| + |a_l b_j|), so the two within 2.
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 2) << " at " << w.where;
}

TYPED_TEST(VecCross, ErrorWithinOneEpsPerComponent) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(42);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const xf::vec3<T> a = xt::random_vec_log<xf::vec3<T>>(r, -2, 2), b = xt::random_vec_log<xf::vec3<T>>(r, -2, 2);
        const xt::lvec3 ref = xt::cross(xt::to_ld(a), xt::to_ld(b));
        const xf::vec3<T> c = xf::cross(a, b);
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3, l = (i + 2) % 3;
            const xt::ld scale = std::fabs(static_cast<xt::ld>(a[j]) * static_cast<xt::ld>(b[l])) +
                                 std::fabs(static_cast<xt::ld>(a[l]) * static_cast<xt::ld>(b[j]));
            w.add(std::fabs(static_cast<xt::ld>(c[i]) - ref[i]) / (scale * xt::eps<T>()), [&] { return xt::str(a, b); });
        }
    }
    xt::record_measured(std::string("cross ") + xt::type_name<T>() + " (per eps (|a_j b_l| + |a_l b_j|))", w.err);
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), kRefSlack) << " at " << w.where;
}

TYPED_TEST(VecCross, TwoDimensionalCrossMatchesGlmExteriorProduct) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(43);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const xf::vec2<T> a = xt::random_vec<xf::vec2<T>>(r), b = xt::random_vec<xf::vec2<T>>(r);
        const xt::ld scale = std::fabs(static_cast<xt::ld>(a.x) * static_cast<xt::ld>(b.y)) +
                             std::fabs(static_cast<xt::ld>(a.y) * static_cast<xt::ld>(b.x));
        const xt::ld d = std::fabs(static_cast<xt::ld>(xf::cross(a, b)) - static_cast<xt::ld>(glm::cross(xf::to_glm(a), xf::to_glm(b))));
        w.add(d / (scale * xt::eps<T>()), [&] { return xt::str(a, b); });
    }
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 2) << " at " << w.where;
}

TYPED_TEST(VecCross, TwoDimensionalCrossIsZOfTheThreeDimensionalOne) {
    using T = TypeParam;
    // Small integers: every product and difference is exact, whatever the contraction.
    const xf::vec2<T> a(T(3), T(-2)), b(T(5), T(7));
    EXPECT_EQ(xf::cross(a, b), xf::cross(xf::vec3<T>(a, T(0)), xf::vec3<T>(b, T(0))).z);
    EXPECT_EQ(xf::cross(a, b), T(31));
}

TYPED_TEST(VecCross, OfBasisVectorsIsRightHanded) {
    using T = TypeParam;
    using V = xf::vec3<T>;
    EXPECT_EQ(xf::cross(V::unit_x(), V::unit_y()), V::unit_z());
    EXPECT_EQ(xf::cross(V::unit_y(), V::unit_z()), V::unit_x());
    EXPECT_EQ(xf::cross(V::unit_z(), V::unit_x()), V::unit_y());
    EXPECT_EQ(xf::cross(V::unit_y(), V::unit_x()), -V::unit_z());
}

// ==== length and distance ====================================================================

XT_TYPED_SUITE(VecLength);

TYPED_TEST(VecLength, LengthSquaredMatchesGlmLength2) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(51);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r);
            const xt::ld ref = xt::ld_length(xt::to_arr(a));
            const xt::ld d = std::fabs(static_cast<xt::ld>(xf::length_squared(a)) - static_cast<xt::ld>(glm::length2(xf::to_glm(a))));
            w.add(d / (ref * ref * xt::eps<T>()) / N, [&] { return xt::str(a); });
        }
    });
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 1) << " (per N eps relative) at " << w.where;
}

TYPED_TEST(VecLength, LengthSquaredErrorWithinHalfNEpsRelative) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(52);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec_log<V>(r, -3, 3);
            const xt::ld ref = xt::ld_length(xt::to_arr(a));
            w.add(xt::rel_err_eps(xf::length_squared(a), ref * ref) / (N / 2.0L), [&] { return xt::str(a); });
        }
    });
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), kRefSlack) << " (per (N/2) eps relative) at " << w.where;
}

TYPED_TEST(VecLength, LengthMatchesGlmInTheOrdinaryRange) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(53);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec_log<V>(r, -3, 3);
            const T g = glm::length(xf::to_glm(a));
            w.add(xt::rel_err_eps(xf::length(a), static_cast<xt::ld>(g)), [&] { return xt::str(a); });
        }
    });
    // Both are sqrt(dot) here: the same operations in the same order.
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 1.5L) << " at " << w.where;
}

TYPED_TEST(VecLength, LengthIsAccurateAtEveryMagnitude) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(54);
    for (const auto& [label, mag] : xt::magnitude_regimes<T>()) {
        xt::worst_case w;
        xt::for_each_size([&, m = mag](auto n) {
            constexpr int N = decltype(n)::value;
            using V = xt::vec_t<T, N>;
            for (int k = 0; k < 500; ++k) {
                V a;
                for (int i = 0; i < N; ++i) a[i] = static_cast<T>(r.uniform(-1, 1) * m);
                const xt::ld ref = xt::ld_length(xt::to_arr(a));
                if (ref < static_cast<xt::ld>(std::numeric_limits<T>::min())) continue;  // denormal results: see below
                w.add(xt::rel_err_eps(xf::length(a), ref), [&] { return xt::str(a); });
            }
        });
        // sqrt(dot): (N/4 + 1/2) eps; the scaled path adds the division by the largest
        // component and the final product: (N/4 + 2) eps, 3 eps for vec4.
        XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 3) << " at magnitude " << label << ": " << w.where;
    }
}

TYPED_TEST(VecLength, LengthOfDenormalVectorsIsExactWhereRepresentable) {
    using T = TypeParam;
    const T d = std::numeric_limits<T>::denorm_min();
    EXPECT_EQ(xf::length(xf::vec3<T>(d, T(0), T(0))), d);
    EXPECT_EQ(xf::length(xf::vec3<T>(T(0), -d, T(0))), d);
    EXPECT_EQ(xf::length(xf::vec3<T>(3 * d, 4 * d, T(0))), 5 * d);
    EXPECT_EQ(xf::length(xf::vec4<T>(2 * d, 2 * d, 2 * d, 2 * d)), 4 * d);
    EXPECT_EQ(xf::length(xf::vec2<T>(T(0), 12 * d)), 12 * d);
}

TYPED_TEST(VecLength, LengthOfTinyAndHugeVectorsIsRightWhereGlmUnderOrOverflows) {
    using T = TypeParam;
    const bool f = std::is_same_v<T, float>;
    const T tiny = static_cast<T>(f ? 1e-30L : 1e-200L), huge = static_cast<T>(f ? 1e30L : 1e200L);
    const xf::vec3<T> a(3 * tiny, 4 * tiny, T(0)), b(3 * huge, 4 * huge, T(0));
    XT_EXPECT_EPS(T, std::fabs(static_cast<xt::ld>(xf::length(a)) / (5 * static_cast<xt::ld>(tiny)) - 1), 2);
    XT_EXPECT_EPS(T, std::fabs(static_cast<xt::ld>(xf::length(b)) / (5 * static_cast<xt::ld>(huge)) - 1), 2);
    const T ga = glm::length(xf::to_glm(a)), gb = glm::length(xf::to_glm(b));
    if (ga == T(0)) xt::record_glm_defect(std::string("glm::length underflows (") + xt::type_name<T>() + ")", "length(" + xt::str(a) + ") = " + xt::str(ga));
    if (std::isinf(gb)) xt::record_glm_defect(std::string("glm::length overflows (") + xt::type_name<T>() + ")", "length(" + xt::str(b) + ") = " + xt::str(gb));
}

TYPED_TEST(VecLength, LengthOfZeroIsZero) {
    using T = TypeParam;
    EXPECT_EQ(xf::length(xf::vec3<T>()), T(0));
    EXPECT_EQ(xf::length(xf::vec4<T>(-T(0))), T(0));
    EXPECT_EQ(xf::length(xf::vec2<T>()), T(0));
}

TYPED_TEST(VecLength, LengthOfNaNIsNaNAndOfInfinityIsInfinity) {
    using T = TypeParam;
    const T inf = xt::inf_v<T>();
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isnan(xf::length(nan_at<xf::vec3<T>>(i)))) << "NaN at " << i;
    EXPECT_EQ(xf::length(xf::vec3<T>(T(1), -inf, T(2))), inf);
    EXPECT_EQ(xf::length(xf::vec4<T>(inf, inf, T(0), T(0))), inf);
    EXPECT_TRUE(std::isnan(xf::length(xf::vec3<T>(inf, xt::nan_v<T>(), T(0)))));
}

TYPED_TEST(VecLength, DistanceMatchesGlm) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(55);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r), b = xt::random_vec<V>(r);
            const T g = glm::distance(xf::to_glm(a), xf::to_glm(b));
            w.add(xt::rel_err_eps(xf::distance(a, b), static_cast<xt::ld>(g)), [&] { return xt::str(a, b); });
        }
    });
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 1.5L) << " at " << w.where;
}

TYPED_TEST(VecLength, DistanceIsTheLengthOfTheDifference) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(56);
    for (int k = 0; k < 200; ++k) {
        const auto a = xt::random_vec<xf::vec3<T>>(r), b = xt::random_vec<xf::vec3<T>>(r);
        EXPECT_EQ(xf::distance(a, b), xf::length(a - b));
    }
    const T huge = std::numeric_limits<T>::max() / 4;
    EXPECT_TRUE(std::isfinite(xf::distance(xf::vec3<T>(huge, T(0), T(0)), xf::vec3<T>(T(0), huge, T(0)))));
}

// ==== normalize ==================================================================================

XT_TYPED_SUITE(VecNormalize);

TYPED_TEST(VecNormalize, MatchesGlmInTheOrdinaryRange) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(61);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        using V = xt::vec_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec_log<V>(r, -3, 3);
            const V g = xf::from_glm(glm::normalize(xf::to_glm(a)));
            w.add(static_cast<xt::ld>(xf::max_abs(xf::normalize(a) - g)) / xt::eps<T>(), [&] { return xt::str(a); });
        }
    });
    // GLM multiplies by inversesqrt(dot); xform by 1 / sqrt(dot): each within 2.5 eps.
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 3) << " at " << w.where;
}

TYPED_TEST(VecNormalize, ComponentErrorWithinBound) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(62);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec_log<V>(r, -3, 3);
            xt::larr_of<V> ref = xt::to_arr(a);
            const xt::ld len = xt::ld_length(ref);
            for (auto& c : ref) c /= len;
            w.add(xt::max_abs_diff_n(ref, xf::normalize(a)) / xt::eps<T>(), [&] { return xt::str(a); });
        }
    });
    xt::record_measured(std::string("normalize ") + xt::type_name<T>(), w.err);
    // dot (N/2) eps relative, halved by sqrt, plus sqrt, reciprocal and product: N/4 + 3/2.
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 2.5L) << " at " << w.where;
}

TYPED_TEST(VecNormalize, GivesAUnitVectorAtEveryMagnitude) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(63);
    for (const auto& [label, mag] : xt::magnitude_regimes<T>()) {
        xt::worst_case w;
        xt::for_each_size([&, m = mag](auto n) {
            constexpr int N = decltype(n)::value;
            using V = xt::vec_t<T, N>;
            for (int k = 0; k < 500; ++k) {
                V a;
                for (int i = 0; i < N; ++i) a[i] = static_cast<T>(r.uniform(-1, 1) * m);
                xt::larr_of<V> ref = xt::to_arr(a);
                const xt::ld len = xt::ld_length(ref);
                if (!(len > 0)) continue;
                for (auto& c : ref) c /= len;
                w.add(xt::max_abs_diff_n(ref, xf::normalize(a)) / xt::eps<T>(), [&] { return xt::str(a); });
            }
        });
        // The scaled path (tiny, huge, denormal components) rounds once more: 3 eps.
        XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 3) << " at magnitude " << label << ": " << w.where;
    }
}

TYPED_TEST(VecNormalize, TinyAndHugeVectorsGiveUnitVectorsWhereGlmFails) {
    using T = TypeParam;
    const bool f = std::is_same_v<T, float>;
    for (const xt::ld s : {f ? 1e-30L : 1e-200L, f ? 1e30L : 1e200L}) {
        const xf::vec3<T> a(static_cast<T>(3 * s), static_cast<T>(4 * s), T(0));
        const xf::vec3<T> u = xf::normalize(a);
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::lvec3{0.6L, 0.8L, 0}, u), 3) << "scale " << s;
        const xf::vec3<T> g = xf::from_glm(glm::normalize(xf::to_glm(a)));
        if (!(xf::is_finite(g) && xf::approx_equal(g, u, 16)))
            xt::record_glm_defect(std::string("glm::normalize of a vector of magnitude ") + xt::str(s) + " (" + xt::type_name<T>() + ")",
                                  "normalize(" + xt::str(a) + ") = " + xt::str(g));
    }
}

TYPED_TEST(VecNormalize, DenormalVectorsGiveUnitVectorsWhereGlmFails) {
    using T = TypeParam;
    const T d = std::numeric_limits<T>::denorm_min();
    EXPECT_EQ(xf::normalize(xf::vec3<T>(d, T(0), T(0))), xf::vec3<T>(T(1), T(0), T(0)));
    EXPECT_EQ(xf::normalize(xf::vec3<T>(T(0), T(0), -d)), xf::vec3<T>(T(0), T(0), T(-1)));
    const xf::vec3<T> a(3 * d, 4 * d, T(0));
    XT_EXPECT_EPS(T, xt::max_abs_diff(xt::lvec3{0.6L, 0.8L, 0}, xf::normalize(a)), 3);
    const xf::vec3<T> g = xf::from_glm(glm::normalize(xf::to_glm(a)));
    if (!xf::is_finite(g)) xt::record_glm_defect(std::string("glm::normalize of a denormal vector (") + xt::type_name<T>() + ")", "normalize(" + xt::str(a) + ") = " + xt::str(g));
}

TYPED_TEST(VecNormalize, ZeroGivesZeroWhereGlmGivesNaN) {
    using T = TypeParam;
    EXPECT_EQ(xf::normalize(xf::vec2<T>()), xf::vec2<T>());
    EXPECT_EQ(xf::normalize(xf::vec3<T>()), xf::vec3<T>());
    EXPECT_EQ(xf::normalize(xf::vec4<T>()), xf::vec4<T>());
    const xf::vec3<T> g = xf::from_glm(glm::normalize(xf::to_glm(xf::vec3<T>())));
    if (!xf::is_finite(g)) xt::record_glm_defect("glm::normalize of the zero vector", "normalize((0, 0, 0)) = " + xt::str(g));
}

TYPED_TEST(VecNormalize, NaNInAnyComponentGivesNaNInEveryComponent) {
    using T = TypeParam;
    for (int i = 0; i < 3; ++i) {
        const xf::vec3<T> u = xf::normalize(nan_at<xf::vec3<T>>(i));
        EXPECT_TRUE(std::isnan(u.x) && std::isnan(u.y) && std::isnan(u.z)) << "NaN at " << i << ": " << u;
    }
    const xf::vec4<T> u4 = xf::normalize(nan_at<xf::vec4<T>>(3));
    EXPECT_TRUE(std::isnan(u4.x) && std::isnan(u4.w)) << u4;
}

TYPED_TEST(VecNormalize, InfiniteComponentGivesNaN) {
    using T = TypeParam;
    const xf::vec3<T> u = xf::normalize(xf::vec3<T>(xt::inf_v<T>(), T(1), T(0)));
    EXPECT_FALSE(xf::is_finite(u)) << u;
    EXPECT_TRUE(std::isnan(u.x)) << u;
}

// ==== lerp =======================================================================================

XT_TYPED_SUITE(VecLerp);

TYPED_TEST(VecLerp, MatchesGlmMix) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(71);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r), b = xt::random_vec<V>(r);
            const T t = static_cast<T>(r.uniform(-0.5L, 1.5L));
            const V x = xf::lerp(a, b, t), g = xf::from_glm(glm::mix(xf::to_glm(a), xf::to_glm(b), t));
            for (int i = 0; i < N; ++i) {
                const xt::ld scale = std::fabs(static_cast<xt::ld>(a[i]) * (1 - static_cast<xt::ld>(t))) +
                                     std::fabs(static_cast<xt::ld>(b[i]) * static_cast<xt::ld>(t));
                const xt::ld d = std::fabs(static_cast<xt::ld>(x[i]) - static_cast<xt::ld>(g[i]));
                w.add(scale > 0 ? d / (scale * xt::eps<T>()) : d, [&] { return xt::str(a, b) + ", t=" + xt::str(t); });
            }
        }
    });
    // The same formula a (1 - t) + b t; only FMA contraction can make them differ.
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 3) << " at " << w.where;
}

TYPED_TEST(VecLerp, ErrorWithinBound) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(72);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const V a = xt::random_vec<V>(r), b = xt::random_vec<V>(r);
            const T t = static_cast<T>(r.uniform(0, 1));
            const V x = xf::lerp(a, b, t);
            for (int i = 0; i < N; ++i) {
                const xt::ld la = static_cast<xt::ld>(a[i]), lb = static_cast<xt::ld>(b[i]), lt = static_cast<xt::ld>(t);
                const xt::ld ref = la * (1 - lt) + lb * lt;
                const xt::ld scale = std::fabs(la * (1 - lt)) + std::fabs(lb * lt) + std::fabs(la) * xt::eps<T>();
                w.add(std::fabs(static_cast<xt::ld>(x[i]) - ref) / (scale * xt::eps<T>()), [&] { return xt::str(a, b) + ", t=" + xt::str(t); });
            }
        }
    });
    xt::record_measured(std::string("lerp ") + xt::type_name<T>(), w.err);
    // (1 - t) rounds (0.5 eps of |a|), two products and a sum: 1.5 eps of |a (1-t)| + |b t|.
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 1.5L) << " at " << w.where;
}

TYPED_TEST(VecLerp, EndpointsAreExact) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(73);
    for (int k = 0; k < 200; ++k) {
        const auto a = xt::random_vec_log<xf::vec4<T>>(r, -5, 5), b = xt::random_vec_log<xf::vec4<T>>(r, -5, 5);
        EXPECT_EQ(xf::lerp(a, b, T(0)), a);
        EXPECT_EQ(xf::lerp(a, b, T(1)), b);
    }
}

// ==== predicates ===================================================================================

XT_TYPED_SUITE(VecPredicates);

TYPED_TEST(VecPredicates, IsFiniteDetectsNaNAndInfinity) {
    using T = TypeParam;
    xt::for_each_size([](auto n) {
        constexpr int N = decltype(n)::value;
        using V = xt::vec_t<T, N>;
        EXPECT_TRUE(xf::is_finite(V(std::numeric_limits<T>::max())));
        EXPECT_TRUE(xf::is_finite(V(std::numeric_limits<T>::denorm_min())));
        for (int i = 0; i < N; ++i) {
            V a(T(1)), b(T(1));
            a[i] = xt::nan_v<T>();
            b[i] = -xt::inf_v<T>();
            EXPECT_FALSE(xf::is_finite(a)) << a;
            EXPECT_FALSE(xf::is_finite(b)) << b;
            for (const V& c : {a, b, V(T(1))}) {
                const auto g = xf::to_glm(c);
                EXPECT_EQ(xf::is_finite(c), !glm::any(glm::isnan(g)) && !glm::any(glm::isinf(g))) << c;
            }
        }
    });
}

TYPED_TEST(VecPredicates, ApproxEqualAcceptsDifferencesUpToTheToleranceInEps) {
    using T = TypeParam;
    const T e = std::numeric_limits<T>::epsilon();
    const xf::vec3<T> a(T(0.5), T(0.25), T(0));
    EXPECT_TRUE(xf::approx_equal(a, a));
    EXPECT_TRUE(xf::approx_equal(a, a + xf::vec3<T>(4 * e, T(0), T(0))));   // default 4 eps
    EXPECT_FALSE(xf::approx_equal(a, a + xf::vec3<T>(5 * e, T(0), T(0))));
    EXPECT_TRUE(xf::approx_equal(a, a - xf::vec3<T>(T(0), T(0), 4 * e)));
    EXPECT_FALSE(xf::approx_equal(a, a - xf::vec3<T>(T(0), T(0), 5 * e)));
}

TYPED_TEST(VecPredicates, ApproxEqualIsRelativeForLargeValues) {
    using T = TypeParam;
    const T e = std::numeric_limits<T>::epsilon();
    const xf::vec3<T> a(T(1024), T(-512), T(1));
    EXPECT_TRUE(xf::approx_equal(a, a + xf::vec3<T>(T(1024) * 4 * e, T(0), T(0))));
    EXPECT_TRUE(xf::approx_equal(a, a + xf::vec3<T>(T(0), T(0), T(1024) * 4 * e)));  // scale is the largest component
    EXPECT_FALSE(xf::approx_equal(a, a + xf::vec3<T>(T(1024) * 6 * e, T(0), T(0))));
}

TYPED_TEST(VecPredicates, ApproxEqualIsAbsoluteNearZero) {
    using T = TypeParam;
    const T e = std::numeric_limits<T>::epsilon();
    const xf::vec3<T> z;
    EXPECT_TRUE(xf::approx_equal(z, xf::vec3<T>(T(1e-30), T(0), T(0))));
    EXPECT_TRUE(xf::approx_equal(z, xf::vec3<T>(4 * e, T(0), T(0))));
    EXPECT_FALSE(xf::approx_equal(z, xf::vec3<T>(5 * e, T(0), T(0))));
}

TYPED_TEST(VecPredicates, ApproxEqualHonoursACustomTolerance) {
    using T = TypeParam;
    const T e = std::numeric_limits<T>::epsilon();
    const xf::vec2<T> a(T(1), T(1)), b(T(1) + 64 * e, T(1));
    EXPECT_FALSE(xf::approx_equal(a, b));
    EXPECT_TRUE(xf::approx_equal(a, b, T(65)));
    EXPECT_FALSE(xf::approx_equal(a, b, T(32)));
    EXPECT_TRUE(xf::approx_equal(a, a, T(0)));
}

TYPED_TEST(VecPredicates, ApproxEqualIsFalseForNaN) {
    using T = TypeParam;
    const auto n = nan_at<xf::vec4<T>>(2);
    EXPECT_FALSE(xf::approx_equal(n, n));
    EXPECT_FALSE(xf::approx_equal(n, xf::vec4<T>(T(1)), T(1e30)));
    EXPECT_FALSE(xf::approx_equal(xf::vec4<T>(T(1)), n, T(1e30)));
}

// ==== header bug (reported, pending a fix in include/xform/vec.hpp) ============================
// approx_equal is not reflexive where a component is infinite: a - b is inf - inf = NaN there,
// so approx_equal(v, v) is false although v == v. Exact equality should imply approximate
// equality for every non-NaN value.

TYPED_TEST(VecPredicates, ApproxEqualIsReflexiveForInfiniteComponents) {
    using T = TypeParam;
    const xf::vec3<T> v(xt::inf_v<T>(), T(1), -xt::inf_v<T>());
    ASSERT_TRUE(v == v);
    EXPECT_TRUE(xf::approx_equal(v, v)) << v;
    EXPECT_TRUE(xf::approx_equal(xf::vec4<T>(xt::inf_v<T>()), xf::vec4<T>(xt::inf_v<T>())));
    EXPECT_FALSE(xf::approx_equal(v, xf::vec3<T>(-xt::inf_v<T>(), T(1), -xt::inf_v<T>()), T(1e30)));
}
