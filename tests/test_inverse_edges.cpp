// Inverse and projection edges that were defects in the first inverse.hpp and projection.hpp
// and are held fixed here: try_inverse on rank-deficient and ill-conditioned input (Gauss-Jordan
// with partial pivoting, not the adjugate), underflow of the minors and of det * scale, affine
// 4x4 judged by its linear part, the documented range of the unscaled `inverse`, and the
// reversed [0, 1] depth row computed without cancellation.
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>

#include <glm/ext/matrix_clip_space.hpp>

#include "ref4.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;

template <class T>
class InverseEdges : public ::testing::Test {};
TYPED_TEST_SUITE(InverseEdges, xt::Scalars, xt::ScalarNames);

template <class T, int N>
using xmat = xt::mat_t<T, N>;

template <int N>
xt::lmatn<N> low_rank(xt::rng& r, int rank) {
    xt::lmatn<N> a = xt::lmatn<N>::zero();
    for (int k = 0; k < rank; ++k) {
        ld u[xt::dim<N>], v[xt::dim<N>];
        for (int j = 0; j < N; ++j) u[j] = r.uniform(-1, 1), v[j] = r.uniform(-1, 1);
        for (int c = 0; c < N; ++c)
            for (int rr = 0; rr < N; ++rr) a.at(rr, c) += u[rr] * v[c];
    }
    return a;
}

// BUG 2 (inverse.hpp, try_inverse 3x3/4x4): rank n-2 matrices are accepted. Measured: 87% of
// rounded random rank-1 3x3 and 86% of rank-2 4x4, float and double.
TYPED_TEST(InverseEdges, TryInverseOfRankOne3x3IsEmpty) {
    using T = TypeParam;
    xt::rng r(101);
    int accepted = 0;
    for (int i = 0; i < 500; ++i) accepted += xform::try_inverse(xt::from_lmatn<T, 3>(low_rank<3>(r, 1))).has_value();
    EXPECT_EQ(accepted, 0) << "of 500 rank-1 3x3";
}
TYPED_TEST(InverseEdges, TryInverseOfRankTwo4x4IsEmpty) {
    using T = TypeParam;
    xt::rng r(102);
    int accepted = 0;
    for (int i = 0; i < 500; ++i) accepted += xform::try_inverse(xt::from_lmatn<T, 4>(low_rank<4>(r, 2))).has_value();
    EXPECT_EQ(accepted, 0) << "of 500 rank-2 4x4";
}

// BUG 2, continued: numerically singular matrices (condition 100 times the documented limit)
// are accepted; measured 100% in double 4x4, 87% in float 4x4, 31% float 3x3.
TYPED_TEST(InverseEdges, TryInverseRejectsMatricesFarAboveTheThreshold) {
    using T = TypeParam;
    xt::rng r(103);
    const ld limit = 1 / (16 * xt::eps<T>());
    int accepted4 = 0, accepted3 = 0, n4 = 0, n3 = 0;
    for (int i = 0; i < 500; ++i) {
        const xform::mat4<T> m4 = xt::from_lmatn<T, 4>(xt::matrix_with_condition<4>(r, 100 * limit));
        if (xt::cond_frobenius(xt::to_lmatn(m4)) > 30 * limit) ++n4, accepted4 += xform::try_inverse(m4).has_value();
        const xform::mat3<T> m3 = xt::from_lmatn<T, 3>(xt::matrix_with_condition<3>(r, 100 * limit));
        if (xt::cond_frobenius(xt::to_lmatn(m3)) > 30 * limit) ++n3, accepted3 += xform::try_inverse(m3).has_value();
    }
    EXPECT_EQ(accepted4, 0) << "of " << n4 << " 4x4";
    EXPECT_EQ(accepted3, 0) << "of " << n3 << " 3x3";
}

// BUG 2, continued: and below the threshold the verdict can be wrong the other way.
TYPED_TEST(InverseEdges, TryInverseAcceptsMatricesBelowTheThreshold) {
    using T = TypeParam;
    xt::rng r(104);
    const ld limit = 1 / (16 * xt::eps<T>());
    int rejected = 0, n = 0;
    for (int i = 0; i < 4000; ++i) {
        const xform::mat3<T> m3 = xt::from_lmatn<T, 3>(xt::matrix_with_condition<3>(r, limit / 100));
        if (xt::cond_frobenius(xt::to_lmatn(m3)) < limit / 30) ++n, rejected += !xform::try_inverse(m3).has_value();
    }
    EXPECT_EQ(rejected, 0) << "of " << n << " 3x3 with cond_F < limit / 30";
}

// BUG 3 (try_inverse accuracy): what try_inverse returns is the adjugate inverse, whose forward
// error reaches 1e4-1e7 cond eps in double at condition 1e8-1e11 (relative error up to 10).
TYPED_TEST(InverseEdges, TryInverseResultIsAccurateWheneverItIsPresent) {
    using T = TypeParam;
    xt::rng r(105);
    const int kmax = sizeof(T) == 4 ? 5 : 13;
    ld worst = 0;
    for (int k = 0; k <= kmax; ++k)
        for (int i = 0; i < 100; ++i) {
            const xform::mat4<T> m = xt::from_lmatn<T, 4>(xt::matrix_with_condition<4>(r, std::pow(10.0L, k)));
            const auto x = xform::try_inverse(m);
            if (!x) continue;
            const xt::lmat4 a = xt::to_lmatn(m);
            worst = std::fmax(worst, xt::rel_error(xt::inverse(a), *x) / (xt::cond_inf(a) * xt::eps<T>()));
        }
    EXPECT_LE(worst, 8.0L) << "worst forward error in cond_inf eps";
}

// BUG 2 with FMA contraction (-march=x86-64-v3): cross(c, c) is no longer exactly 0 (fma keeps
// one product exact), so even a 3x3 with three equal columns gets an "inverse".
TYPED_TEST(InverseEdges, TryInverseOfThreeEqualColumnsIsEmpty) {
    using T = TypeParam;
    xt::rng r(106);
    int accepted = 0;
    for (int i = 0; i < 500; ++i) {
        const xform::vec3<T> c(static_cast<T>(r.uniform(-1, 1)), static_cast<T>(r.uniform(-1, 1)), static_cast<T>(r.uniform(-1, 1)));
        accepted += xform::try_inverse(xform::mat3<T>(c, c, c)).has_value();
    }
    EXPECT_EQ(accepted, 0) << "of 500";
}

// BUG 4 (try_inverse 4x4): |adj|_F underflows to 0 in frobenius_unscaled, so the relative test
// passes for any det > 0: diag(1, 1e-12, 1e-12, 1e-12) in float (cond 1e12) is accepted.
TYPED_TEST(InverseEdges, TryInverse4x4WithUnderflowingAdjugateIsEmpty) {
    using T = TypeParam;
    const T d = sizeof(T) == 4 ? T(1e-12) : T(1e-100);
    EXPECT_FALSE(xform::try_inverse(xform::mat4<T>::diagonal({1, d, d, d})).has_value());
}

// BUG 4 + 5: try_inverse(scaling(1e-13f)) (4x4, cond_F 1.7e13) returns a present optional full
// of inf. Either answer is defensible (empty by the documented test, or diag(1e13, 1e13, 1e13, 1)
// judged on the linear part); a present non-finite matrix is not.
TEST(InverseEdgesFloat, TryInverseOfScaling1em13fIsEmptyOrFinite) {
    const auto x = xform::try_inverse(xform::scaling(xform::vec3f(1e-13f)));
    if (x) {
        EXPECT_EQ(xt::count_nonfinite(*x), 0) << *x;
    }
}

// BUG 5 (try_inverse 3x3/4x4): the result is adj * (1 / (det * s)); det * s underflows for
// tiny entries though the inverse is representable: diag(1e-37, 1e-37, 1e-38, 1e-38) in float
// gives inf and NaN instead of diag(1e37, 1e37, 1e38, 1e38).
TYPED_TEST(InverseEdges, TryInverseOfTinyEntriesIsFiniteAndAccurate) {
    using T = TypeParam;
    const T a = sizeof(T) == 4 ? T(1e-37) : T(1e-307), b = sizeof(T) == 4 ? T(1e-38) : T(1e-308);
    const auto x4 = xform::try_inverse(xform::mat4<T>::diagonal({a, a, b, b}));
    ASSERT_TRUE(x4.has_value());
    EXPECT_EQ(xt::count_nonfinite(*x4), 0) << *x4;
    XT_EXPECT_EPS(T, std::fabs(static_cast<ld>((*x4)[3].w) * static_cast<ld>(b) - 1), 4);
    const auto x3 = xform::try_inverse(xform::mat3<T>::diagonal({a, b, b}));
    ASSERT_TRUE(x3.has_value());
    EXPECT_EQ(xt::count_nonfinite(*x3), 0) << *x3;
}

// BUG 6 (try_inverse 4x4 on transforms): the Frobenius condition of a homogeneous matrix grows
// as |t|^2, so translation((500, 500, 500)) in float (cond_F 7.5e5) and (2e7, 2e7, 2e7) in double
// are "singular"; so is scaling(1e6f). Their inverses are exact.
TYPED_TEST(InverseEdges, TryInverseOfATranslationIsPresentAndExact) {
    using T = TypeParam;
    const T t = sizeof(T) == 4 ? T(500) : T(2e7);
    const auto x = xform::try_inverse(xform::translation(xform::vec3<T>(t)));
    ASSERT_TRUE(x.has_value());
    EXPECT_EQ(*x, xform::translation(xform::vec3<T>(-t)));
    const T s = sizeof(T) == 4 ? T(1e6) : T(1e15);
    EXPECT_TRUE(xform::try_inverse(xform::scaling(xform::vec3<T>(s))).has_value());
}

// BUG 7 (documentation, inverse.hpp: inverse): the unscaled determinant under/overflows for
// well-conditioned matrices: inverse(linear::scaling(1e-20f)) is inf/NaN (det 1e-60 -> 0),
// inverse(scaling(1e13f)) (4x4) is 0 and NaN (det 1e39 -> inf), though the inverses are
// representable. try_inverse (scaled) gets them right; the doc mentions only singular input.
TEST(InverseEdgesFloat, UnscaledInverseRangeIsDocumentedAndTryInverseCoversIt) {
    // `inverse` does not rescale its determinant (documented): well-conditioned matrices whose
    // entries to the power n leave float's range give inf or 0 there, and `try_inverse`, which
    // scales, returns the exact inverse.
    EXPECT_GT(xt::count_nonfinite(xform::inverse(xform::linear::scaling(xform::vec3f(1e-20f)))), 0);
    const std::optional<xform::mat3f> small = xform::try_inverse(xform::linear::scaling(xform::vec3f(1e-20f)));
    ASSERT_TRUE(small.has_value());
    EXPECT_TRUE(xform::approx_equal(*small * 1e-20f, xform::mat3f(), 1)) << *small;  // 1 / float(1e-20) rounded
    const std::optional<xform::mat4f> big = xform::try_inverse(xform::scaling(xform::vec3f(1e13f)));
    ASSERT_TRUE(big.has_value());
    EXPECT_TRUE(xform::approx_equal(xform::linear_part(*big) * 1e13f, xform::mat3f(), 1)) << *big;
    EXPECT_EQ(big->row(3), xform::vec4f(0, 0, 0, 1));
    EXPECT_EQ((*big)[3].xyz(), xform::vec3f());
}

// BUG 8 (projection.hpp, detail::reverse_depth with zero_to_one): the reversed depth row is
// computed as w - z after rounding; m[2].z = -1 - far / (near - far) cancels, a relative error
// of about eps * far / near: 553 eps (float, far / near = 1e4), 11308 eps (1e5), 7% (1e6); the
// far plane moves by that fraction. GLM's perspectiveRH_ZO(fovy, aspect, far, near) is exact.
TYPED_TEST(InverseEdges, ReversedZeroToOnePerspectiveDepthRowIsAccurate) {
    using T = TypeParam;
    for (const ld ratio : {1e2L, 1e3L, 1e4L, 1e5L, 1e6L}) {
        const T n = T(0.1), f = static_cast<T>(0.1L * ratio);
        const xform::mat4<T> m = xform::perspective(T(1), T(1.5), n, f, xform::depth_range::zero_to_one, xform::depth_order::reversed);
        const ld nl = static_cast<ld>(n), fl = static_cast<ld>(f);
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(m[2].z) / (nl / (fl - nl)) - 1), 4) << "far / near " << static_cast<double>(ratio);
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(m[3].z) / (nl * fl / (fl - nl)) - 1), 4) << "far / near " << static_cast<double>(ratio);
        EXPECT_TRUE(xform::approx_equal(m, xform::from_glm(glm::perspectiveRH_ZO(T(1), T(1.5), f, n)), 4)) << "far / near " << static_cast<double>(ratio);
        const xform::mat4<T> fr = xform::frustum(T(-0.1), T(0.1), T(-0.1), T(0.1), n, f, xform::depth_range::zero_to_one, xform::depth_order::reversed);
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(fr[2].z) / (nl / (fl - nl)) - 1), 4) << "frustum, far / near " << static_cast<double>(ratio);
    }
}

} // namespace
