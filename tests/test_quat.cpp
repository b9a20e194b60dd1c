// Conformance: xform/quat.hpp. quat<float> and quat<double> against GLM 0.9.9.8 (through
// xform/glm.hpp, by named fields) and against long double references from the same rounded
// inputs. Tolerances in units of eps. GLM's divergences are printed as "[glm defect]" lines and
// quoted in docs/glm.md; the tests assert xform's documented behaviour, never GLM's.
#include "core_support.hpp"

#include <glm/ext/quaternion_relational.hpp>

namespace xf = xform;

namespace {

constexpr int kSamples = 2000;
constexpr xt::ld kRefSlack = 1 + 1.0L / 1024;

/// Hamilton product in long double, component by component (x, y, z, w), with the scale
/// sum |terms| of each component.
std::array<std::pair<xt::ld, xt::ld>, 4> ld_product(const xt::lquat& a, const xt::lquat& b) {
    const auto comp = [](std::initializer_list<xt::ld> terms) {
        xt::ld v = 0, s = 0;
        for (const xt::ld t : terms) {
            v += t;
            s += std::fabs(t);
        }
        return std::pair<xt::ld, xt::ld>{v, s};
    };
    return {comp({a.w * b.x, a.x * b.w, a.y * b.z, -a.z * b.y}), comp({a.w * b.y, -a.x * b.z, a.y * b.w, a.z * b.x}),
            comp({a.w * b.z, a.x * b.y, -a.y * b.x, a.z * b.w}), comp({a.w * b.w, -a.x * b.x, -a.y * b.y, -a.z * b.z})};
}

/// The rotation angle 2 atan2(|v|, |w|) in long double.
xt::ld ld_angle(const xt::lquat& q) { return 2 * std::atan2(xt::length(q.vec()), std::fabs(q.w)); }

/// Rotation angles of ALGORITHMS.md's regimes plus angles beyond pi (w < 0), 2 pi and 20 pi.
template <class T>
std::vector<xt::ld> all_angles() {
    std::vector<xt::ld> a;
    for (const T t : xt::angle_regimes<T>()) a.push_back(static_cast<xt::ld>(t));
    const xt::ld pi = xt::rng::pi();
    for (const xt::ld t : {pi + 0.5L, 4.0L, 5.0L, 5.5L, 2 * pi - 1e-3L, 2 * pi, 20 * pi + 0.1L}) a.push_back(t);
    return a;
}

template <class T>
xf::quat<T> rounded_axis_angle(const xt::lvec3& axis, xt::ld angle) {
    return xt::from_ld<T>(xt::axis_angle_lquat(axis, angle));
}

template <class T>
xf::quat<T> nan_quat_at(int i) {
    xf::quat<T> q = xf::quat<T>::from_xyzw(T(0.5), T(0.5), T(0.5), T(0.5));
    q.data()[i] = xt::nan_v<T>();
    return q;
}

template <class T>
bool all_nan(const xf::quat<T>& q) {
    return std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) && std::isnan(q.w);
}

} // namespace

// ==== construction and access ===================================================================

XT_TYPED_SUITE(QuatConstruct);

TYPED_TEST(QuatConstruct, FromXyzwTakesStorageOrderAsGlmMakeQuat) {
    using T = TypeParam;
    const xf::quat<T> q = xf::quat<T>::from_xyzw(T(1), T(2), T(3), T(4));
    EXPECT_EQ(q.x, T(1));
    EXPECT_EQ(q.y, T(2));
    EXPECT_EQ(q.z, T(3));
    EXPECT_EQ(q.w, T(4));
    const T p[4] = {T(1), T(2), T(3), T(4)};
    EXPECT_TRUE(xt::same_bits_quat(q, glm::make_quat(p)));
}

TYPED_TEST(QuatConstruct, FromWxyzTakesScalarFirstAsGlmConstructor) {
    using T = TypeParam;
    const xf::quat<T> q = xf::quat<T>::from_wxyz(T(1), T(2), T(3), T(4));
    EXPECT_EQ(q.w, T(1));
    EXPECT_EQ(q.x, T(2));
    EXPECT_EQ(q.y, T(3));
    EXPECT_EQ(q.z, T(4));
    EXPECT_TRUE(xt::same_bits_quat(q, glm::qua<T>(T(1), T(2), T(3), T(4))));
}

TYPED_TEST(QuatConstruct, VectorAndScalarConstructorAsGlmScalarVectorConstructor) {
    using T = TypeParam;
    const xf::vec3<T> v(T(1), T(2), T(3));
    const xf::quat<T> q(v, T(4));
    EXPECT_EQ(q.vec(), v);
    EXPECT_EQ(q.w, T(4));
    EXPECT_TRUE(xt::same_bits_quat(q, glm::qua<T>(T(4), xf::to_glm(v))));
}

TYPED_TEST(QuatConstruct, IdentityZeroAndPure) {
    using T = TypeParam;
    EXPECT_TRUE(xt::same_bits_quat(xf::quat<T>::identity(), glm::quat_identity<T, glm::defaultp>()));
    EXPECT_EQ(xf::quat<T>::identity(), xf::quat<T>());
    EXPECT_TRUE(xt::same_bits_quat(xf::quat<T>::zero(), glm::qua<T>(T(0), T(0), T(0), T(0))));
    const xf::vec3<T> v(T(1), T(-2), T(3));
    EXPECT_TRUE(xt::same_bits_quat(xf::quat<T>::pure(v), glm::qua<T>(T(0), xf::to_glm(v))));
}

TYPED_TEST(QuatConstruct, VecAndXyzwReadTheComponents) {
    using T = TypeParam;
    const xf::quat<T> q = xf::quat<T>::from_xyzw(T(1), T(2), T(3), T(4));
    EXPECT_EQ(q.vec(), xf::vec3<T>(T(1), T(2), T(3)));
    EXPECT_EQ(q.xyzw(), xf::vec4<T>(T(1), T(2), T(3), T(4)));
    EXPECT_EQ(q.data(), &q.x);
    EXPECT_EQ(q.data()[3], T(4));
    EXPECT_EQ(static_cast<const T*>(glm::value_ptr(xf::to_glm(q)))[3], T(4));  // GLM stores x, y, z, w too
}

TYPED_TEST(QuatConstruct, UninitTagCompilesAndIsExplicit) {
    using T = TypeParam;
    static_assert(std::is_constructible_v<xf::quat<T>, xf::uninit_t>);
    static_assert(!std::is_convertible_v<xf::uninit_t, xf::quat<T>>);
    xf::quat<T> q(xf::uninit);  // written before it is read
    q = xf::quat<T>::zero();
    EXPECT_EQ(q, xf::quat<T>::zero());
}

TYPED_TEST(QuatConstruct, FloatAndDoubleConvertOnlyExplicitly) {
    using T = TypeParam;
    using U = std::conditional_t<std::is_same_v<T, float>, double, float>;
    static_assert(!std::is_convertible_v<xf::quat<U>, xf::quat<T>>);
    static_assert(std::is_constructible_v<xf::quat<T>, xf::quat<U>>);
    const xf::quat<U> u = xf::quat<U>::from_xyzw(static_cast<U>(0.1L), static_cast<U>(0.2L), static_cast<U>(0.3L), static_cast<U>(0.9L));
    const xf::quat<T> t(u);
    EXPECT_EQ(t, xf::quat<T>::from_xyzw(static_cast<T>(u.x), static_cast<T>(u.y), static_cast<T>(u.z), static_cast<T>(u.w)));
}

// ==== linear-space arithmetic: bit-exact against GLM ==========================================

XT_TYPED_SUITE(QuatArithmetic);

TYPED_TEST(QuatArithmetic, AddAndSubtractMatchGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(201);
    for (int k = 0; k < kSamples; ++k) {
        const auto a = xt::random_quat<T>(r), b = xt::random_quat<T>(r);
        ASSERT_TRUE(xt::same_bits_quat(a + b, xf::to_glm(a) + xf::to_glm(b))) << a << " + " << b;
        ASSERT_TRUE(xt::same_bits_quat(a - b, xf::to_glm(a) - xf::to_glm(b))) << a << " - " << b;
    }
}

TYPED_TEST(QuatArithmetic, NegateMatchesGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(202);
    for (int k = 0; k < kSamples; ++k) {
        const auto a = xt::random_quat<T>(r);
        ASSERT_TRUE(xt::same_bits_quat(-a, -xf::to_glm(a))) << a;
    }
}

TYPED_TEST(QuatArithmetic, ScalarMultiplyAndDivideMatchGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(203);
    for (int k = 0; k < kSamples; ++k) {
        const auto a = xt::random_quat<T>(r);
        const T s = static_cast<T>(r.uniform(0.1L, 10));
        ASSERT_TRUE(xt::same_bits_quat(a * s, xf::to_glm(a) * s)) << a << " * " << s;
        ASSERT_TRUE(xt::same_bits_quat(s * a, s * xf::to_glm(a))) << s << " * " << a;
        ASSERT_TRUE(xt::same_bits_quat(a / s, xf::to_glm(a) / s)) << a << " / " << s;
    }
}

TYPED_TEST(QuatArithmetic, EqualityIsExactAndDistinguishesQFromMinusQ) {
    using T = TypeParam;
    const auto q = xf::quat<T>::from_xyzw(T(0.5), T(-0.5), T(0.5), T(0.5));
    EXPECT_TRUE(q == q);
    EXPECT_FALSE(q != q);
    EXPECT_FALSE(q == -q);  // the same rotation, a different quaternion: see same_rotation
    EXPECT_TRUE(xf::quat<T>::from_xyzw(T(0), T(0), T(0), T(1)) == xf::quat<T>::from_xyzw(-T(0), T(0), -T(0), T(1)));
    const auto n = nan_quat_at<T>(3);
    EXPECT_FALSE(n == n);
}

// ==== products ==================================================================================

XT_TYPED_SUITE(QuatProduct);

TYPED_TEST(QuatProduct, HamiltonProductMatchesGlm) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(211);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const auto a = xt::random_quat<T>(r), b = xt::random_quat<T>(r);
        const auto ref = ld_product(xt::to_ld(a), xt::to_ld(b));
        const xf::quat<T> x = a * b, g = xf::from_glm(xf::to_glm(a) * xf::to_glm(b));
        for (int i = 0; i < 4; ++i)
            w.add(std::fabs(static_cast<xt::ld>(x.data()[i]) - static_cast<xt::ld>(g.data()[i])) / (ref[static_cast<std::size_t>(i)].second * xt::eps<T>()),
                  [&] { return xt::str(a, b); });
    }
    // Each within 2 eps of sum |terms|: within 4 of each other.
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 4) << " (per eps of sum |terms|) at " << w.where;
}

TYPED_TEST(QuatProduct, HamiltonProductErrorWithinTwoEps) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(212);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const auto a = xt::random_quat<T>(r, -10, 10), b = xt::random_quat<T>(r);
        const auto ref = ld_product(xt::to_ld(a), xt::to_ld(b));
        const xf::quat<T> x = a * b;
        for (int i = 0; i < 4; ++i) {
            const auto [v, s] = ref[static_cast<std::size_t>(i)];
            w.add(std::fabs(static_cast<xt::ld>(x.data()[i]) - v) / (s * xt::eps<T>()), [&] { return xt::str(a, b); });
        }
    }
    xt::record_measured(std::string("quat*quat ") + xt::type_name<T>() + " (per eps sum|terms|)", w.err);
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 2 * kRefSlack) << " (per eps of sum |terms|) at " << w.where;
}

TYPED_TEST(QuatProduct, CompoundMultiplyEqualsTheProduct) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(213);
    const auto a = xt::random_quat<T>(r), b = xt::random_quat<T>(r);
    xf::quat<T> c = a;
    c *= b;
    EXPECT_EQ(c, a * b);
}

TYPED_TEST(QuatProduct, IdentityIsNeutral) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(214);
    const auto a = xt::random_quat<T>(r);
    EXPECT_EQ(a * xf::quat<T>(), a);
    EXPECT_EQ(xf::quat<T>() * a, a);
}

TYPED_TEST(QuatProduct, ConjugateMatchesGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(215);
    for (int k = 0; k < 200; ++k) {
        const auto a = xt::random_quat<T>(r);
        ASSERT_TRUE(xt::same_bits_quat(xf::conjugate(a), glm::conjugate(xf::to_glm(a)))) << a;
        ASSERT_EQ(xf::conjugate(a), xf::quat<T>(-a.vec(), a.w));
    }
}

TYPED_TEST(QuatProduct, DotMatchesGlmAndLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(216);
    xt::worst_case wg, wr;
    for (int k = 0; k < kSamples; ++k) {
        const auto a = xt::random_quat<T>(r), b = xt::random_quat<T>(r);
        const auto la = xt::to_arr(a), lb = xt::to_arr(b);
        xt::ld ref = 0, scale = 0;
        for (std::size_t i = 0; i < 4; ++i) {
            ref += la[i] * lb[i];
            scale += std::fabs(la[i] * lb[i]);
        }
        const xt::ld d = static_cast<xt::ld>(xf::dot(a, b));
        wg.add(std::fabs(d - static_cast<xt::ld>(glm::dot(xf::to_glm(a), xf::to_glm(b)))) / (scale * xt::eps<T>()), [&] { return xt::str(a, b); });
        wr.add(std::fabs(d - ref) / (scale * xt::eps<T>()), [&] { return xt::str(a, b); });
    }
    XT_EXPECT_EPS(T, wg.err * xt::eps<T>(), 4) << " vs GLM at " << wg.where;
    XT_EXPECT_EPS(T, wr.err * xt::eps<T>(), 2 * kRefSlack) << " vs long double at " << wr.where;
}

TYPED_TEST(QuatProduct, NormSquaredMatchesGlmLength2) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(217);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const auto a = xt::random_quat<T>(r);
        const xt::ld ref = xt::norm(xt::to_ld(a));
        w.add(xt::rel_err_eps(xf::norm_squared(a), ref * ref), [&] { return xt::str(a); });
        ASSERT_EQ(xf::norm_squared(a), xf::dot(a, a));
        const T g = glm::length2(xf::to_glm(a));
        ASSERT_LE(std::fabs(static_cast<xt::ld>(g) - static_cast<xt::ld>(xf::norm_squared(a))), 4 * xt::eps<T>() * ref * ref) << a;
    }
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 2 * kRefSlack) << " at " << w.where;
}

// ==== norm, normalize, inverse ==================================================================

XT_TYPED_SUITE(QuatNorm);

TYPED_TEST(QuatNorm, NormMatchesGlmLengthInTheOrdinaryRange) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(221);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const auto a = xt::random_quat<T>(r, -100, 100);
        w.add(xt::rel_err_eps(xf::norm(a), static_cast<xt::ld>(glm::length(xf::to_glm(a)))), [&] { return xt::str(a); });
    }
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 1.5L) << " at " << w.where;
}

TYPED_TEST(QuatNorm, NormIsAccurateAtEveryMagnitude) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(222);
    for (const auto& [label, mag] : xt::magnitude_regimes<T>()) {
        xt::worst_case w;
        for (int k = 0; k < 500; ++k) {
            const auto a = xt::random_quat<T>(r, -mag, mag);
            const xt::ld ref = xt::norm(xt::to_ld(a));
            if (ref < static_cast<xt::ld>(std::numeric_limits<T>::min())) continue;
            w.add(xt::rel_err_eps(xf::norm(a), ref), [&] { return xt::str(a); });
        }
        XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 3) << " at magnitude " << label << ": " << w.where;
    }
    const bool f = std::is_same_v<T, float>;
    const auto tiny = xf::quat<T>::from_xyzw(T(0), T(0), T(0), static_cast<T>(f ? 1e-30L : 1e-200L));
    const T g = glm::length(xf::to_glm(tiny));
    if (g == T(0)) xt::record_glm_defect(std::string("glm::length(quat) underflows (") + xt::type_name<T>() + ")", "length(" + xt::str(tiny) + ") = 0");
}

TYPED_TEST(QuatNorm, NormalizeMatchesGlmInTheOrdinaryRange) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(223);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const auto a = xt::random_quat<T>(r, -100, 100);
        const auto g = xf::from_glm(glm::normalize(xf::to_glm(a)));
        w.add(static_cast<xt::ld>(xf::max_abs(xf::normalize(a).xyzw() - g.xyzw())) / xt::eps<T>(), [&] { return xt::str(a); });
    }
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 4) << " at " << w.where;
}

TYPED_TEST(QuatNorm, NormalizeGivesAUnitQuaternionAtEveryMagnitude) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(224);
    for (const auto& [label, mag] : xt::magnitude_regimes<T>()) {
        xt::worst_case dir, unit;
        for (int k = 0; k < 500; ++k) {
            const auto a = xt::random_quat<T>(r, -mag, mag);
            const xt::lquat ref = xt::normalize(xt::to_ld(a));
            const auto u = xf::normalize(a);
            dir.add(xt::quat_distance_up_to_sign(ref, u) / xt::eps<T>(), [&] { return xt::str(a); });
            unit.add(xt::unit_norm_error(u) / xt::eps<T>(), [&] { return xt::str(a); });
        }
        // As for vec4: (N/4 + 3/2) eps = 2.5 on the direct path, 3 on the scaled one.
        XT_EXPECT_EPS(T, dir.err * xt::eps<T>(), 3) << " component error at magnitude " << label << ": " << dir.where;
        XT_EXPECT_EPS(T, unit.err * xt::eps<T>(), 3) << " |1 - |q|| at magnitude " << label << ": " << unit.where;
    }
}

TYPED_TEST(QuatNorm, NormalizeOfTinyAndHugeQuaternionsIsRightWhereGlmFails) {
    using T = TypeParam;
    const bool f = std::is_same_v<T, float>;
    for (const xt::ld s : {f ? 1e-30L : 1e-200L, f ? 1e30L : 1e200L}) {
        const auto q = xf::quat<T>::from_xyzw(static_cast<T>(s), T(0), T(0), static_cast<T>(s));
        const auto u = xf::normalize(q);
        const T h = static_cast<T>(1 / std::sqrt(2.0L));
        EXPECT_TRUE(xf::approx_equal(u, xf::quat<T>::from_xyzw(h, T(0), T(0), h), T(2))) << u;
        const auto g = xf::from_glm(glm::normalize(xf::to_glm(q)));
        if (!xf::approx_equal(g, u, T(16)))
            xt::record_glm_defect(std::string("glm::normalize(quat) at magnitude ") + xt::str(s) + " (" + xt::type_name<T>() + ")",
                                  "normalize(" + xt::str(q) + ") = " + xt::str(g));
    }
}

TYPED_TEST(QuatNorm, NormalizeOfZeroGivesTheIdentity) {
    using T = TypeParam;
    EXPECT_EQ(xf::normalize(xf::quat<T>::zero()), xf::quat<T>::identity());
    EXPECT_EQ(xf::normalize(xf::quat<T>::from_xyzw(-T(0), -T(0), -T(0), -T(0))), xf::quat<T>::identity());
    EXPECT_TRUE(xt::same_bits_quat(xf::normalize(xf::quat<T>::zero()), glm::normalize(xf::to_glm(xf::quat<T>::zero()))));  // GLM agrees
}

TYPED_TEST(QuatNorm, NormalizeOfNaNOrInfinityGivesNaN) {
    using T = TypeParam;
    for (int i = 0; i < 4; ++i) EXPECT_TRUE(all_nan(xf::normalize(nan_quat_at<T>(i)))) << "NaN at " << i;
    const auto u = xf::normalize(xf::quat<T>::from_xyzw(xt::inf_v<T>(), T(0), T(0), T(1)));
    EXPECT_TRUE(std::isnan(u.x)) << u;
}

TYPED_TEST(QuatNorm, InverseMatchesGlmInTheOrdinaryRange) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(225);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const auto a = xt::random_quat<T>(r, -10, 10);
        const auto x = xf::inverse(a), g = xf::from_glm(glm::inverse(xf::to_glm(a)));
        for (int i = 0; i < 4; ++i) w.add(xt::rel_err_eps(x.data()[i], static_cast<xt::ld>(g.data()[i])), [&] { return xt::str(a); });
    }
    // The same formula conj(q) / dot(q, q), GLM summing the dot product pairwise: each within
    // 2.5 eps relative, so within 5 of each other.
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 5) << " at " << w.where;
}

TYPED_TEST(QuatNorm, InverseIsAccurateAtEveryMagnitude) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(226);
    for (const auto& [label, mag] : xt::magnitude_regimes<T>()) {
        xt::worst_case w;
        for (int k = 0; k < 500; ++k) {
            const auto a = xt::random_quat<T>(r, -mag, mag);
            const xt::lquat la = xt::to_ld(a);
            const xt::ld n2 = xt::norm(la) * xt::norm(la);
            const xt::lquat ref{-la.x / n2, -la.y / n2, -la.z / n2, la.w / n2};
            const auto x = xf::inverse(a);
            // Skip where the inverse leaves T's normal range (overflow or denormal results).
            const xt::ld big = xt::norm(ref);
            if (!(big < static_cast<xt::ld>(std::numeric_limits<T>::max()) / 2 && big > static_cast<xt::ld>(std::numeric_limits<T>::min()) / xt::eps<T>()))
                continue;
            w.add(xt::quat_distance_up_to_sign(ref, x) / (big * xt::eps<T>()), [&] { return xt::str(a); });
        }
        // Direct: |q|^2 (2 eps) and the division (0.5); scaled: the division by the largest
        // component, the product with it and the rounding of q / m: 5 eps of |q^-1|.
        XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 5) << " (per eps |q^-1|) at magnitude " << label << ": " << w.where;
    }
}

TYPED_TEST(QuatNorm, InverseOfTinyAndHugeQuaternionsIsRightWhereGlmFails) {
    using T = TypeParam;
    const bool f = std::is_same_v<T, float>;
    for (const xt::ld s : {f ? 1e-30L : 1e-200L, f ? 1e30L : 1e200L}) {
        const auto q = xf::quat<T>::from_xyzw(static_cast<T>(s), T(0), T(0), static_cast<T>(s));
        const auto x = xf::inverse(q);
        const T e = static_cast<T>(1 / (2 * static_cast<xt::ld>(static_cast<T>(s))));
        EXPECT_TRUE(xf::approx_equal(x.xyzw() / e, xf::vec4<T>(T(-1), T(0), T(0), T(1)), T(4))) << x;
        const auto g = xf::from_glm(glm::inverse(xf::to_glm(q)));
        if (!(xf::is_finite(g) && xf::approx_equal(g.xyzw() / e, x.xyzw() / e, T(16))))
            xt::record_glm_defect(std::string("glm::inverse(quat) at magnitude ") + xt::str(s) + " (" + xt::type_name<T>() + ")",
                                  "inverse(" + xt::str(q) + ") = " + xt::str(g));
    }
}

TYPED_TEST(QuatNorm, InverseTimesQuaternionIsTheIdentity) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(227);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const auto a = xt::random_quat<T>(r, -10, 10);
        const auto p = a * xf::inverse(a), q = xf::inverse(a) * a;
        w.add(static_cast<xt::ld>(std::fmax(xf::max_abs(p.xyzw() - xf::quat<T>().xyzw()), xf::max_abs(q.xyzw() - xf::quat<T>().xyzw()))) / xt::eps<T>(),
              [&] { return xt::str(a); });
    }
    // The inverse's 2.5 eps plus the product's 2 eps of sum |terms| (<= |q| |q^-1| = 1 per term pair).
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 6) << " at " << w.where;
}

TYPED_TEST(QuatNorm, InverseOfAUnitQuaternionIsItsConjugate) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(228);
    for (int k = 0; k < 200; ++k) {
        const auto q = xt::random_unit_quat<T>(r);
        EXPECT_TRUE(xf::approx_equal(xf::inverse(q), xf::conjugate(q), T(3))) << q;
    }
}

TYPED_TEST(QuatNorm, InverseOfZeroIsZeroWhereGlmGivesNaN) {
    using T = TypeParam;
    EXPECT_EQ(xf::inverse(xf::quat<T>::zero()), xf::quat<T>::zero());
    const auto g = xf::from_glm(glm::inverse(xf::to_glm(xf::quat<T>::zero())));
    if (!xf::is_finite(g)) xt::record_glm_defect("glm::inverse of the zero quaternion", "inverse(0) = " + xt::str(g));
}

TYPED_TEST(QuatNorm, InverseOfNaNIsNaN) {
    using T = TypeParam;
    for (int i = 0; i < 4; ++i) EXPECT_TRUE(all_nan(xf::inverse(nan_quat_at<T>(i)))) << "NaN at " << i;
}

// ==== rotating vectors ============================================================================

XT_TYPED_SUITE(QuatRotate);

TYPED_TEST(QuatRotate, MatchesGlmQuaternionTimesVector) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(231);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const auto q = xt::random_unit_quat<T>(r);
        const auto v = xt::random_vec<xf::vec3<T>>(r, -10, 10);
        const auto x = xf::rotate(q, v), g = xf::from_glm(xf::to_glm(q) * xf::to_glm(v));
        w.add(static_cast<xt::ld>(xf::max_abs(x - g)) / (static_cast<xt::ld>(xf::length(v)) * xt::eps<T>()), [&] { return xt::str(q, v); });
    }
    // GLM: v + 2 (w (u x v) + u x (u x v)); xform: t = 2 u x v, v + w t + u x t. Same terms.
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 6) << " (per eps |v|) at " << w.where;
}

TYPED_TEST(QuatRotate, ErrorWithinBoundOfTheRotationByTheNormalizedQuaternion) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(232);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const auto q = xt::random_unit_quat<T>(r);
        const auto v = xt::random_vec<xf::vec3<T>>(r, -10, 10);
        const xt::lvec3 ref = xt::to_lmat3(xt::to_ld(q)) * xt::to_ld(v);
        w.add(xt::max_abs_diff(ref, xf::rotate(q, v)) / (xt::length(xt::to_ld(v)) * xt::eps<T>()), [&] { return xt::str(q, v); });
    }
    xt::record_measured(std::string("rotate ") + xt::type_name<T>() + " (per eps |v|)", w.err);
    // Includes |q| - 1 of the rounded unit quaternion (up to 1 eps, doubled by the sandwich).
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 5) << " (per eps |v|) at " << w.where;
}

TYPED_TEST(QuatRotate, OperatorTimesIsRotate) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(233);
    for (int k = 0; k < 200; ++k) {
        const auto q = xt::random_unit_quat<T>(r);
        const auto v = xt::random_vec<xf::vec3<T>>(r);
        ASSERT_EQ(q * v, xf::rotate(q, v));
    }
}

TYPED_TEST(QuatRotate, ByTheIdentityIsExact) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(234);
    const auto v = xt::random_vec_log<xf::vec3<T>>(r, -10, 10);
    EXPECT_EQ(xf::rotate(xf::quat<T>(), v), v);
}

TYPED_TEST(QuatRotate, ComposesAsTheProduct) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(235);
    for (int k = 0; k < 200; ++k) {
        const auto a = xt::random_unit_quat<T>(r), b = xt::random_unit_quat<T>(r);
        const auto v = xt::random_vec<xf::vec3<T>>(r);
        EXPECT_TRUE(xf::approx_equal(xf::rotate(a * b, v), xf::rotate(a, xf::rotate(b, v)), T(16))) << a << b << v;
    }
}

TYPED_TEST(QuatRotate, NaNPropagates) {
    using T = TypeParam;
    const auto x = xf::rotate(nan_quat_at<T>(3), xf::vec3<T>(T(1), T(2), T(3)));
    EXPECT_FALSE(xf::is_finite(x)) << x;
    const auto y = xf::rotate(xf::quat<T>(), xf::vec3<T>(xt::nan_v<T>(), T(0), T(0)));
    EXPECT_TRUE(std::isnan(y.x)) << y;
}

// ==== double cover: canonical, angle, axis, distances ============================================

XT_TYPED_SUITE(QuatCanonical);

TYPED_TEST(QuatCanonical, PositiveWIsUnchanged) {
    using T = TypeParam;
    const auto q = xf::quat<T>::from_xyzw(T(-1), -T(0), T(3), T(0.5));
    EXPECT_TRUE(xt::same_bits(xf::canonical(q).xyzw(), xf::to_glm(q.xyzw())));
}

TYPED_TEST(QuatCanonical, NegativeWIsNegated) {
    using T = TypeParam;
    const auto q = xf::quat<T>::from_xyzw(T(-1), T(2), T(3), T(-0.5));
    EXPECT_EQ(xf::canonical(q), xf::quat<T>::from_xyzw(T(1), T(-2), T(-3), T(0.5)));
}

TYPED_TEST(QuatCanonical, ZeroWMakesTheFirstNonZeroOfXyzPositive) {
    using T = TypeParam;
    using Q = xf::quat<T>;
    EXPECT_EQ(xf::canonical(Q::from_xyzw(T(-1), T(2), T(3), T(0))), Q::from_xyzw(T(1), T(-2), T(-3), T(0)));
    EXPECT_EQ(xf::canonical(Q::from_xyzw(T(1), T(-2), T(3), T(0))), Q::from_xyzw(T(1), T(-2), T(3), T(0)));
    EXPECT_EQ(xf::canonical(Q::from_xyzw(T(0), T(-2), T(3), T(0))), Q::from_xyzw(T(0), T(2), T(-3), T(0)));
    EXPECT_EQ(xf::canonical(Q::from_xyzw(-T(0), T(0), T(-5), T(0))), Q::from_xyzw(T(0), T(0), T(5), T(0)));
}

TYPED_TEST(QuatCanonical, NegativeZeroWIsTreatedAsZeroAndBecomesPositiveZero) {
    using T = TypeParam;
    using Q = xf::quat<T>;
    const auto c = xf::canonical(Q::from_xyzw(T(0), T(-2), T(3), -T(0)));
    EXPECT_EQ(c, Q::from_xyzw(T(0), T(2), T(-3), T(0)));
    EXPECT_FALSE(std::signbit(c.w));
    EXPECT_FALSE(std::signbit(c.x));  // -(+0) turned back into +0
    const auto d = xf::canonical(Q::from_xyzw(T(1), T(2), T(3), -T(0)));
    EXPECT_FALSE(std::signbit(d.w));
    EXPECT_EQ(d, Q::from_xyzw(T(1), T(2), T(3), T(0)));
}

TYPED_TEST(QuatCanonical, ZeroQuaternionStaysZeroWithSignsCleared) {
    using T = TypeParam;
    const auto c = xf::canonical(xf::quat<T>::from_xyzw(-T(0), -T(0), -T(0), -T(0)));
    EXPECT_EQ(c, xf::quat<T>::zero());
    for (int i = 0; i < 4; ++i) EXPECT_FALSE(std::signbit(c.data()[i])) << "component " << i << ": " << c;
}

TYPED_TEST(QuatCanonical, NaNStaysNaN) {
    using T = TypeParam;
    EXPECT_TRUE(std::isnan(xf::canonical(nan_quat_at<T>(3)).w));
    const auto c = xf::canonical(xf::quat<T>::from_xyzw(xt::nan_v<T>(), T(1), T(1), T(0)));
    EXPECT_TRUE(std::isnan(c.x)) << c;
}

TYPED_TEST(QuatCanonical, PicksTheSameRepresentativeForQAndMinusQ) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(241);
    for (int k = 0; k < kSamples; ++k) {
        const auto q = xt::random_quat<T>(r);
        const auto c = xf::canonical(q);
        ASSERT_EQ(c, xf::canonical(-q)) << q;
        ASSERT_TRUE(c == q || c == -q) << q;
        ASSERT_GT(c.w, T(0)) << q;
    }
}

XT_TYPED_SUITE(QuatAngle);

TYPED_TEST(QuatAngle, WithinTwoEpsRelativeOfLongDoubleInEveryRegime) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(251);
    xt::worst_case w;
    for (const xt::lvec3& axis : xt::axis_regimes<T>(r, 16))
        for (const xt::ld a : all_angles<T>()) {
            const auto q = rounded_axis_angle<T>(axis, a);
            for (const auto& qq : {q, -q}) {
                const xt::ld ref = ld_angle(xt::to_ld(qq));
                w.add(xt::rel_err_eps(xf::angle(qq), ref), [&] { return xt::str(qq) + " (angle " + xt::str(a) + ")"; });
            }
        }
    xt::record_measured(std::string("angle(quat) ") + xt::type_name<T>() + " relative", w.err);
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 2) << " at " << w.where;
}

TYPED_TEST(QuatAngle, IsInZeroToPiAndFoldsTheSign) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(252);
    // angle(q) and angle(-q) through one out-of-line call site: two inlined copies may be
    // contracted into fused multiply-adds differently, one copy is the same arithmetic on
    // negated inputs, exact on every target.
    const auto angle_of = [](const xf::quat<T>& x) { return xf::angle(x); };
    for (int k = 0; k < kSamples; ++k) {
        const auto q = xt::random_unit_quat<T>(r);
        const T a = xt::at_one_site(angle_of, q);
        ASSERT_GE(a, T(0));
        ASSERT_LE(a, xf::pi_v<T>);
        ASSERT_EQ(a, xt::at_one_site(angle_of, -q)) << q;
    }
}

TYPED_TEST(QuatAngle, IsScaleFree) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(253);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const auto q = xt::random_unit_quat<T>(r);
        const T s = static_cast<T>(std::pow(10.0L, r.uniform(-3, 3)));
        const auto qs = q * s;
        const xt::ld ref = ld_angle(xt::to_ld(q));  // the angle of the unscaled q
        // The scaled quaternion's own rounding moves its angle by up to ~eps: 3 eps in all.
        w.add(std::fabs(static_cast<xt::ld>(xf::angle(qs)) - ref) / (xt::eps<T>() * std::fmax(ref, 1)), [&] { return xt::str(q, s); });
    }
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 3) << " at " << w.where;
}

TYPED_TEST(QuatAngle, OfZeroIsZeroAndOfNaNIsNaN) {
    using T = TypeParam;
    EXPECT_EQ(xf::angle(xf::quat<T>::zero()), T(0));
    EXPECT_EQ(xf::angle(xf::quat<T>()), T(0));
    for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isnan(xf::angle(nan_quat_at<T>(i)))) << "NaN at " << i;
}

TYPED_TEST(QuatAngle, ComparedWithGlmAngle) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(254);
    // Unit quaternions with w >= 0: GLM's 2 asin(|v|) (|w| > cos 1/2) or 2 acos(w) agree.
    xt::worst_case w;
    for (const xt::lvec3& axis : xt::axis_regimes<T>(r, 16))
        for (const T a : xt::angle_regimes<T>()) {
            const auto q = rounded_axis_angle<T>(axis, static_cast<xt::ld>(a));
            const xt::ld ref = ld_angle(xt::to_ld(q));
            w.add(std::fabs(static_cast<xt::ld>(glm::angle(xf::to_glm(q))) - ref) / xt::eps<T>(), [&] { return xt::str(q); });
        }
    xt::record_measured(std::string("glm::angle absolute error, unit q with w >= 0, ") + xt::type_name<T>(), w.err);
    EXPECT_LE(w.err, 8) << "GLM got worse than measured with 0.9.9.8 at " << w.where;
    // w < 0: GLM returns 2 acos(w) in (pi, 2 pi) where |w| < cos(1/2), 2 asin(|v|) below.
    const xt::lvec3 axis{0.6L, 0.8L, 0};
    for (const xt::ld a : {4.0L, 5.2L, 5.4L}) {
        const auto q = rounded_axis_angle<T>(axis, a);
        const T g = glm::angle(xf::to_glm(q));
        const T x = xf::angle(q);
        EXPECT_NEAR(static_cast<double>(x), static_cast<double>(2 * xt::rng::pi() - a), 1e-5);
        if (std::fabs(static_cast<xt::ld>(g) - static_cast<xt::ld>(x)) > 1e-3L)
            xt::record_glm_defect(std::string("glm::angle outside [0, pi] for w < 0 (") + xt::type_name<T>() + ")",
                                  "rotation by " + xt::str(a) + " rad: glm::angle = " + xt::str(g) + ", xform::angle = " + xt::str(x));
    }
    // Non-unit q: GLM assumes |q| = 1.
    const auto qn = rounded_axis_angle<T>(axis, 2.0L) * static_cast<T>(1.001L);
    const T gn = glm::angle(xf::to_glm(qn));
    EXPECT_NEAR(static_cast<double>(xf::angle(qn)), 2.0, 1e-6);
    xt::record_glm_defect(std::string("glm::angle of a quaternion with |q| = 1.001 (") + xt::type_name<T>() + ")",
                          "rotation by 2 rad: glm::angle = " + xt::str(gn) + " (error " + xt::str(std::fabs(static_cast<xt::ld>(gn) - 2)) + " rad)");
}

XT_TYPED_SUITE(QuatAxis);

TYPED_TEST(QuatAxis, WithinBoundOfLongDoubleInEveryRegime) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(261);
    xt::worst_case w;
    for (const xt::lvec3& axis : xt::axis_regimes<T>(r, 16))
        for (const xt::ld a : all_angles<T>()) {
            const auto q = rounded_axis_angle<T>(axis, a);
            const xt::lquat lq = xt::to_ld(q);
            const xt::lvec3 v = lq.w < 0 ? -lq.vec() : lq.vec();
            const xt::ld n = xt::length(v);
            const xt::lvec3 ref = n > 0 ? v / n : xt::lvec3{1, 0, 0};
            w.add(xt::max_abs_diff(ref, xf::axis(q)) / xt::eps<T>(), [&] { return xt::str(q) + " (angle " + xt::str(a) + ")"; });
        }
    xt::record_measured(std::string("axis(quat) ") + xt::type_name<T>(), w.err);
    // length (1.25 eps, 2.25 scaled) and the division (0.5).
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 3) << " at " << w.where;
}

TYPED_TEST(QuatAxis, FoldsTheSignOfWSoThatAngleAndAxisDescribeQ) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(262);
    for (int k = 0; k < kSamples; ++k) {
        const auto q = xt::random_unit_quat<T>(r);
        ASSERT_EQ(xf::axis(q), xf::axis(-q)) << q;
        // Rebuild the rotation from (axis, angle) in long double: the same rotation as q.
        const xt::lquat back = xt::axis_angle_lquat(xt::to_ld(xf::axis(q)), static_cast<xt::ld>(xf::angle(q)));
        ASSERT_LE(xt::quat_rotation_distance(back, q), 8 * xt::eps<T>()) << q;
    }
}

TYPED_TEST(QuatAxis, OfTheIdentityIsUnitX) {
    using T = TypeParam;
    EXPECT_EQ(xf::axis(xf::quat<T>()), xf::vec3<T>::unit_x());
    EXPECT_EQ(xf::axis(-xf::quat<T>()), xf::vec3<T>::unit_x());
    EXPECT_EQ(xf::axis(xf::quat<T>::zero()), xf::vec3<T>::unit_x());
}

TYPED_TEST(QuatAxis, ComparedWithGlmAxis) {
    using T = TypeParam;
    // GLM: v / sqrt(1 - w^2), cancelling near the identity, and (0, 0, 1) once 1 - w^2 <= 0.
    const xt::lvec3 axis{0.6L, 0.8L, 0};
    for (const xt::ld a : {1e-8L, 1e-6L, 1e-4L, 1e-2L, 1.0L}) {
        const auto q = rounded_axis_angle<T>(axis, a);
        const xt::lvec3 ref = xt::normalize(xt::to_ld(q).vec());
        const xt::ld ex = xt::max_abs_diff(ref, xf::axis(q)) / xt::eps<T>();
        const xt::ld eg = xt::max_abs_diff(ref, xf::from_glm(glm::axis(xf::to_glm(q)))) / xt::eps<T>();
        EXPECT_LE(ex, 3) << "angle " << a;
        if (eg > 8)
            xt::record_glm_defect(std::string("glm::axis near the identity (") + xt::type_name<T>() + ")",
                                  "angle " + xt::str(a) + ": error " + xt::str(eg) + " eps (xform " + xt::str(ex) + " eps), glm::axis = " +
                                      xt::str(xf::from_glm(glm::axis(xf::to_glm(q)))));
    }
    // Unit quaternions away from the identity with w > 0: both are right.
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(263);
    for (int k = 0; k < 200; ++k) {
        const auto q = xf::canonical(xt::random_unit_quat<T>(r));
        if (xf::angle(q) < T(0.5)) continue;
        EXPECT_TRUE(xf::approx_equal(xf::axis(q), xf::from_glm(glm::axis(xf::to_glm(q))), T(16))) << q;
    }
}

TYPED_TEST(QuatAxis, GlmAngleAxisPairIsTheInverseRotationBeyondTwoPiMinusOne) {
    using T = TypeParam;
    // A rotation by 5.5 rad about n: w = cos(2.75) < -cos(1/2). GLM's angle is 2 asin(|v|)
    // (the folded angle) but its axis is not folded: the pair is the inverse rotation.
    const xt::lvec3 n{0.6L, 0.8L, 0};
    const auto q = rounded_axis_angle<T>(n, 5.5L);
    const xt::lquat xback = xt::axis_angle_lquat(xt::to_ld(xf::axis(q)), static_cast<xt::ld>(xf::angle(q)));
    EXPECT_LE(xt::quat_rotation_distance(xback, q), 8 * xt::eps<T>());
    const auto gq = xf::to_glm(q);
    const xt::lquat gback = xt::axis_angle_lquat(xt::to_ld(xf::from_glm(glm::axis(gq))), static_cast<xt::ld>(glm::angle(gq)));
    const xt::ld d = xt::quat_rotation_distance(gback, q);
    if (d > 1e-3L)
        xt::record_glm_defect(std::string("glm::angle/glm::axis for w < -cos(1/2) (") + xt::type_name<T>() + ")",
                              "rotation by 5.5 rad: angleAxis(angle(q), axis(q)) is " + xt::str(d) + " rad from q");
}

XT_TYPED_SUITE(QuatDistance);

TYPED_TEST(QuatDistance, AngularDistanceWithinBoundOfLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(271);
    xt::worst_case w;
    for (int k = 0; k < 200; ++k) {
        const auto a = xt::random_unit_quat<T>(r);
        for (const T d : xt::angle_regimes<T>()) {
            const auto b = xt::from_ld<T>(xt::to_ld(a) * xt::axis_angle_lquat(r.unit_vector(), static_cast<xt::ld>(d)));
            const xt::ld ref = xt::quat_rotation_distance(xt::to_ld(a), xt::to_ld(b));
            w.add(std::fabs(static_cast<xt::ld>(xf::angular_distance(a, b)) - ref) / xt::eps<T>(), [&] { return xt::str(a, b); });
        }
    }
    xt::record_measured(std::string("angular_distance ") + xt::type_name<T>() + " absolute", w.err);
    // The product conj(a) b: each vector component within 2 eps (unit a, b), so |v| within
    // 2 sqrt(3) eps, doubled by the angle: 7 eps absolute, plus angle's 2 eps relative.
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 8) << " at " << w.where;
}

TYPED_TEST(QuatDistance, AngularDistanceIsSymmetricSignSafeAndScaleFree) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(272);
    for (int k = 0; k < 500; ++k) {
        const auto a = xt::random_unit_quat<T>(r), b = xt::random_unit_quat<T>(r);
        const T d = xf::angular_distance(a, b);
        ASSERT_GE(d, T(0));
        ASSERT_LE(d, xf::pi_v<T>);
        ASSERT_NEAR(static_cast<double>(xf::angular_distance(b, a)), static_cast<double>(d), 16 * static_cast<double>(std::numeric_limits<T>::epsilon()));
        // Exactly equal without FMA; contraction may fuse the negated product differently.
        ASSERT_NEAR(static_cast<double>(xf::angular_distance(a, -b)), static_cast<double>(d), 4 * static_cast<double>(std::numeric_limits<T>::epsilon()));
        ASSERT_NEAR(static_cast<double>(xf::angular_distance(a * T(3), b)), static_cast<double>(d), 16 * static_cast<double>(std::numeric_limits<T>::epsilon()));
    }
}

TYPED_TEST(QuatDistance, SameRotationHoldsForQAndMinusQAndScaledQ) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(273);
    for (int k = 0; k < 500; ++k) {
        const auto q = xt::random_unit_quat<T>(r);
        ASSERT_TRUE(xf::same_rotation(q, q)) << q;
        ASSERT_TRUE(xf::same_rotation(q, -q)) << q;
        ASSERT_TRUE(xf::same_rotation(q, q * T(2.5))) << q;
    }
}

TYPED_TEST(QuatDistance, SameRotationRejectsRotationsBeyondTheTolerance) {
    using T = TypeParam;
    const T e = std::numeric_limits<T>::epsilon();
    const xt::lvec3 z{0, 0, 1};
    const auto q = rounded_axis_angle<T>({0.6L, 0.8L, 0}, 1.0L);
    const auto near = xt::from_ld<T>(xt::to_ld(q) * xt::axis_angle_lquat(z, static_cast<xt::ld>(100 * e)));
    const auto far = xt::from_ld<T>(xt::to_ld(q) * xt::axis_angle_lquat(z, 1e-3L));
    EXPECT_FALSE(xf::same_rotation(q, near));            // 100 eps apart, default tolerance 4 eps
    EXPECT_TRUE(xf::same_rotation(q, near, T(200)));     // within a 200 eps tolerance
    EXPECT_FALSE(xf::same_rotation(q, far, T(1e3)));
}

TYPED_TEST(QuatDistance, SameRotationIsFalseForNaN) {
    using T = TypeParam;
    EXPECT_FALSE(xf::same_rotation(nan_quat_at<T>(0), nan_quat_at<T>(0)));
    EXPECT_FALSE(xf::same_rotation(xf::quat<T>(), nan_quat_at<T>(3), T(1e30)));
}

// ==== predicates ===================================================================================

XT_TYPED_SUITE(QuatPredicates);

TYPED_TEST(QuatPredicates, ApproxEqualIsComponentWiseWithoutSignFolding) {
    using T = TypeParam;
    const T e = std::numeric_limits<T>::epsilon();
    const auto q = xf::quat<T>::from_xyzw(T(0.5), T(0.5), T(0.5), T(0.5));
    EXPECT_TRUE(xf::approx_equal(q, q));
    EXPECT_TRUE(xf::approx_equal(q, q + xf::quat<T>::from_xyzw(T(0), T(0), T(0), 4 * e)));
    EXPECT_FALSE(xf::approx_equal(q, q + xf::quat<T>::from_xyzw(T(0), T(0), T(0), 5 * e)));
    EXPECT_FALSE(xf::approx_equal(q, -q));  // the same rotation, not approximately equal
    EXPECT_TRUE(xf::approx_equal(q, q + xf::quat<T>::from_xyzw(64 * e, T(0), T(0), T(0)), T(64)));
    EXPECT_FALSE(xf::approx_equal(nan_quat_at<T>(1), nan_quat_at<T>(1)));
}

TYPED_TEST(QuatPredicates, IsFiniteMatchesGlmIsnanAndIsinf) {
    using T = TypeParam;
    const std::array<xf::quat<T>, 4> qs = {xf::quat<T>(), nan_quat_at<T>(2), xf::quat<T>::from_xyzw(T(0), xt::inf_v<T>(), T(0), T(1)),
                                           xf::quat<T>::from_xyzw(T(0), T(0), T(0), std::numeric_limits<T>::max())};
    for (const auto& q : qs) {
        const auto g = xf::to_glm(q);
        EXPECT_EQ(xf::is_finite(q), !glm::any(glm::isnan(g)) && !glm::any(glm::isinf(g))) << q;
    }
    EXPECT_TRUE(xf::is_finite(qs[0]));
    EXPECT_FALSE(xf::is_finite(qs[1]));
    EXPECT_FALSE(xf::is_finite(qs[2]));
    EXPECT_TRUE(xf::is_finite(qs[3]));
}

// ==== header bug (reported, pending a fix in include/xform/quat.hpp) ===========================
// axis() documents "NaN gives NaN", but a NaN in w alone is dropped: `q.w < 0` is false for NaN,
// so axis(from_xyzw(0.6, 0.8, 0, NaN)) returns (0.6, 0.8, 0), and with v == 0 it returns unit_x.

TYPED_TEST(QuatAxis, OfNaNIsNaN) {
    using T = TypeParam;
    for (int i = 0; i < 4; ++i) {
        const xf::vec3<T> a = xf::axis(nan_quat_at<T>(i));
        EXPECT_TRUE(std::isnan(a.x) && std::isnan(a.y) && std::isnan(a.z)) << "NaN at " << i << ": axis = " << a;
    }
    const xf::vec3<T> b = xf::axis(xf::quat<T>::from_xyzw(T(0), T(0), T(0), xt::nan_v<T>()));
    EXPECT_TRUE(std::isnan(b.x)) << "axis((0, 0, 0, NaN)) = " << b;
}

// approx_equal of quaternions is not reflexive where a component is infinite (inf - inf = NaN).
TYPED_TEST(QuatPredicates, ApproxEqualIsReflexiveForInfiniteComponents) {
    using T = TypeParam;
    const auto q = xf::quat<T>::from_xyzw(T(0), xt::inf_v<T>(), T(0), T(1));
    ASSERT_TRUE(q == q);
    EXPECT_TRUE(xf::approx_equal(q, q)) << q;
}
