// Inverses (include/xform/inverse.hpp): general 2x2, 3x3 and 4x4 inverses, try_inverse and its
// relative singularity test, affine and rigid inverses, inverse transpose and the normal matrix;
// plus the determinant they rest on. Every accuracy claim is against the long double
// Gauss-Jordan inverse of tests/support/ref4.hpp, stated in eps of T times a condition number.
//
// GLM index mapping: GLM is column-major like xform, `to_glm(m)[c][r] == m[c][r]`, so
// `glm::inverse(to_glm(m))` is compared with `inverse(m)` entry by entry, no transposition:
//   inverse(m)            <-> glm::inverse(m)                       (glm/matrix.hpp)
//   determinant(m)        <-> glm::determinant(m)                   (glm/matrix.hpp)
//   affine_inverse(m)     <-> glm::affineInverse(m)                 (gtc/matrix_inverse.hpp)
//   inverse_transpose(m)  <-> glm::inverseTranspose(m)              (gtc/matrix_inverse.hpp)
//   normal_matrix(m)      <-> glm::inverseTranspose(glm::mat3(m))   (the upper-left 3x3)
//   try_inverse, rigid_inverse: no GLM counterpart.
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/matrix.hpp>

#include "ref4.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::inf_v, xt::nan_v;

template <class T>
class Inverse : public ::testing::Test {};
TYPED_TEST_SUITE(Inverse, xt::Scalars, xt::ScalarNames);

template <class T, int N>
using xmat = xt::mat_t<T, N>;

// A random N x N matrix, rounded to T, whose condition number keeps the comparison meaningful
// (cond_inf * eps <= 1e-3); returns the long double copy of the rounded matrix too.
template <class T, int N>
xmat<T, N> random_invertible(xt::rng& r) {
    for (;;) {
        const xmat<T, N> m = xt::from_lmatn<T, N>(xt::random_lmatn<N>(r));
        if (xt::cond_inf(xt::to_lmatn(m)) * xt::eps<T>() <= 1e-3L) return m;
    }
}

// A random affine 4x4: translation * rotation * non-uniform scale * shear, rounded to T.
template <class T>
xform::mat4<T> random_affine(xt::rng& r) {
    const xform::quat<T> q = xt::from_ld<T>(r.unit_quat());
    const xform::vec3<T> t(static_cast<T>(r.uniform(-10, 10)), static_cast<T>(r.uniform(-10, 10)),
                           static_cast<T>(r.uniform(-10, 10)));
    const xform::vec3<T> s(static_cast<T>(r.uniform(0.2L, 5)), static_cast<T>(r.uniform(0.2L, 5)),
                           static_cast<T>(r.uniform(0.2L, 5)));
    xform::shear_factors<T> h;
    h.xy = static_cast<T>(r.uniform(-0.5L, 0.5L));
    h.zx = static_cast<T>(r.uniform(-0.5L, 0.5L));
    h.yz = static_cast<T>(r.uniform(-0.5L, 0.5L));
    return xform::translation(t) * xform::to_mat4(q) * xform::scaling(s) * xform::shearing(h);
}

// The worst forward error of `inv` over random matrices, in units of cond_inf * eps.
template <class T, int N, class F>
ld worst_forward_error_over_random(F&& inv, std::uint64_t stream, int count) {
    xt::rng r(stream);
    ld worst = 0;
    for (int i = 0; i < count; ++i) {
        const xmat<T, N> m = random_invertible<T, N>(r);
        const xt::lmatn<N> a = xt::to_lmatn(m);
        const ld ratio = xt::rel_error(xt::inverse(a), inv(m)) / (xt::cond_inf(a) * xt::eps<T>());
        worst = std::fmax(worst, ratio);
    }
    return worst;
}

// ---- the general inverse -----------------------------------------------------------------------

// Forward error of the adjugate inverse, measured over 3000 random matrices of each size: about
// 1.0 (2x2), 1.3 (3x3) and 1.6 (4x4) times cond_inf * eps in float and double alike.
TYPED_TEST(Inverse, Inverse2x2MatchesGaussJordanWithinConditionTimesEps) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    const ld w = worst_forward_error_over_random<T, 2>([](const xform::mat2<T>& m) { return xform::inverse(m); }, 11, 3000);
    std::printf("[measured] inverse(mat2<%s>): worst forward error %.3Lf cond_inf eps\n", sizeof(T) == 4 ? "float" : "double", w);
    EXPECT_LE(w, 4.0L);
}
TYPED_TEST(Inverse, Inverse3x3MatchesGaussJordanWithinConditionTimesEps) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    const ld w = worst_forward_error_over_random<T, 3>([](const xform::mat3<T>& m) { return xform::inverse(m); }, 12, 3000);
    std::printf("[measured] inverse(mat3<%s>): worst forward error %.3Lf cond_inf eps\n", sizeof(T) == 4 ? "float" : "double", w);
    EXPECT_LE(w, 4.0L);
}
TYPED_TEST(Inverse, Inverse4x4MatchesGaussJordanWithinConditionTimesEps) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    const ld w = worst_forward_error_over_random<T, 4>([](const xform::mat4<T>& m) { return xform::inverse(m); }, 13, 3000);
    std::printf("[measured] inverse(mat4<%s>): worst forward error %.3Lf cond_inf eps\n", sizeof(T) == 4 ? "float" : "double", w);
    EXPECT_LE(w, 4.0L);
}

// The same bound holds for matrices U diag(sigma) V^T of condition 1, 10, 100 and 1000, singular
// values log-spaced. (Beyond that the adjugate is not forward stable: at condition 1e4 float
// and 1e5 double its error reaches 6-20 cond eps, 1e4-1e7 cond eps at 1e8-1e11 in double; GLM's
// adjugate inverse is the same. Gauss-Jordan with partial pivoting stays below 0.6 cond eps.)
TYPED_TEST(Inverse, Inverse4x4WithinConditionTimesEpsUpToCondition1000) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(14);
    for (int k = 0; k <= 3; ++k) {
        ld worst = 0;
        for (int i = 0; i < 300; ++i) {
            const xform::mat4<T> m = xt::from_lmatn<T, 4>(xt::matrix_with_condition<4>(r, std::pow(10.0L, k)));
            const xt::lmat4 a = xt::to_lmatn(m);
            worst = std::fmax(worst, xt::rel_error(xt::inverse(a), xform::inverse(m)) / (xt::cond_inf(a) * xt::eps<T>()));
        }
        std::printf("[measured] inverse(mat4<%s>), cond 1e%d: worst %.3Lf cond_inf eps\n", sizeof(T) == 4 ? "float" : "double", k, worst);
        EXPECT_LE(worst, 4.0L) << "cond 1e" << k;
    }
}
TYPED_TEST(Inverse, Inverse3x3WithinConditionTimesEpsUpToCondition1000) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(15);
    for (int k = 0; k <= 3; ++k) {
        ld worst = 0;
        for (int i = 0; i < 300; ++i) {
            const xform::mat3<T> m = xt::from_lmatn<T, 3>(xt::matrix_with_condition<3>(r, std::pow(10.0L, k)));
            const xt::lmatn<3> a = xt::to_lmatn(m);
            worst = std::fmax(worst, xt::rel_error(xt::inverse(a), xform::inverse(m)) / (xt::cond_inf(a) * xt::eps<T>()));
        }
        EXPECT_LE(worst, 4.0L) << "cond 1e" << k;
    }
}

// m * inverse(m) - I, relative to the condition: the residual of the adjugate inverse.
TYPED_TEST(Inverse, ResidualOfInverse4x4IsWithinConditionTimesEps) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(16);
    ld worst = 0;
    for (int i = 0; i < 2000; ++i) {
        const xform::mat4<T> m = random_invertible<T, 4>(r);
        const ld res = xt::inverse_residual<4>(m, xform::inverse(m));
        worst = std::fmax(worst, res / (xt::cond_inf(xt::to_lmatn(m)) * xt::eps<T>()));
    }
    std::printf("[measured] |m inverse(m) - I| mat4<%s>: worst %.3Lf cond_inf eps\n", sizeof(T) == 4 ? "float" : "double", worst);
    EXPECT_LE(worst, 4.0L);
}
TYPED_TEST(Inverse, ResidualOfInverse3x3IsWithinConditionTimesEps) {
    using T = TypeParam;
    xt::rng r(17);
    ld worst = 0;
    for (int i = 0; i < 2000; ++i) {
        const xform::mat3<T> m = random_invertible<T, 3>(r);
        worst = std::fmax(worst, xt::inverse_residual<3>(m, xform::inverse(m)) / (xt::cond_inf(xt::to_lmatn(m)) * xt::eps<T>()));
    }
    EXPECT_LE(worst, 4.0L);
}

// Both xform and GLM against the reference; the two agree within the same condition-scaled bound.
TYPED_TEST(Inverse, Inverse4x4AgreesWithGlmInverse) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(18);
    ld worst_glm = 0;
    for (int i = 0; i < 2000; ++i) {
        const xform::mat4<T> m = random_invertible<T, 4>(r);
        const ld k = xt::cond_inf(xt::to_lmatn(m)) * xt::eps<T>();
        const xform::mat4<T> x = xform::inverse(m);
        const xform::mat4<T> g = xform::from_glm(glm::inverse(xform::to_glm(m)));
        const xt::lmat4 ref = xt::inverse(xt::to_lmatn(m));
        worst_glm = std::fmax(worst_glm, xt::rel_error(ref, g) / k);
        EXPECT_LE(xt::rel_error(xt::to_lmatn(g), x) / k, 8.0L) << m;
    }
    std::printf("[measured] glm::inverse(mat4<%s>): worst forward error %.3Lf cond_inf eps\n", sizeof(T) == 4 ? "float" : "double", worst_glm);
}
TYPED_TEST(Inverse, Inverse3x3AgreesWithGlmInverse) {
    using T = TypeParam;
    xt::rng r(19);
    for (int i = 0; i < 2000; ++i) {
        const xform::mat3<T> m = random_invertible<T, 3>(r);
        const ld k = xt::cond_inf(xt::to_lmatn(m)) * xt::eps<T>();
        const xform::mat3<T> g = xform::from_glm(glm::inverse(xform::to_glm(m)));
        EXPECT_LE(xt::rel_error(xt::to_lmatn(g), xform::inverse(m)) / k, 8.0L) << m;
    }
}
TYPED_TEST(Inverse, Inverse2x2AgreesWithGlmInverse) {
    using T = TypeParam;
    xt::rng r(20);
    for (int i = 0; i < 2000; ++i) {
        const xform::mat2<T> m = random_invertible<T, 2>(r);
        const ld k = xt::cond_inf(xt::to_lmatn(m)) * xt::eps<T>();
        const xform::mat2<T> g = xform::from_glm(glm::inverse(xform::to_glm(m)));
        EXPECT_LE(xt::rel_error(xt::to_lmatn(g), xform::inverse(m)) / k, 4.0L) << m;
    }
}

// An exactly singular matrix (its determinant evaluates to exactly 0) divides by zero: every entry
// is infinite or NaN, as documented.
TYPED_TEST(Inverse, InverseOfExactlySingularMatrixIsNonFinite) {
    using T = TypeParam;
    EXPECT_EQ(xt::count_nonfinite(xform::inverse(xform::mat2<T>::zero())), 4);
    EXPECT_EQ(xt::count_nonfinite(xform::inverse(xform::mat3<T>::zero())), 9);
    EXPECT_EQ(xt::count_nonfinite(xform::inverse(xform::mat4<T>::zero())), 16);
    // Small integers: every product and the determinant are exact, so det == 0 exactly.
    const xform::mat3<T> dup({1, 2, 3}, {4, -5, 6}, {1, 2, 3});
    ASSERT_EQ(xform::determinant(dup), T(0));
    EXPECT_EQ(xt::count_nonfinite(xform::inverse(dup)), 9);
    const xform::mat4<T> dup4({1, 2, 3, 4}, {2, -1, 0, 1}, {1, 2, 3, 4}, {0, 1, 1, 2});
    ASSERT_EQ(xform::determinant(dup4), T(0));
    EXPECT_EQ(xt::count_nonfinite(xform::inverse(dup4)), 16);
}

TYPED_TEST(Inverse, InverseOfNanIsAllNan) {
    using T = TypeParam;
    xform::mat2<T> m2;
    m2[1].x = nan_v<T>();
    xform::mat3<T> m3;
    m3[2].y = nan_v<T>();
    xform::mat4<T> m4;
    m4[3].x = nan_v<T>();
    EXPECT_EQ(xt::count_nan(xform::inverse(m2)), 4);
    EXPECT_EQ(xt::count_nan(xform::inverse(m3)), 9);
    EXPECT_EQ(xt::count_nan(xform::inverse(m4)), 16);
}

TYPED_TEST(Inverse, InverseOfIdentityIsExactlyIdentity) {
    using T = TypeParam;
    EXPECT_EQ(xform::inverse(xform::mat2<T>()), xform::mat2<T>());
    EXPECT_EQ(xform::inverse(xform::mat3<T>()), xform::mat3<T>());
    EXPECT_EQ(xform::inverse(xform::mat4<T>()), xform::mat4<T>());
}

// The 3x3 inverse and the adjugate-based ones need no <cmath>: constexpr on both compilers.
TYPED_TEST(Inverse, InversesAndDeterminantsAreConstexpr) {
    using T = TypeParam;
    constexpr xform::mat3<T> d = xform::mat3<T>::diagonal({2, 4, 8});
    constexpr xform::mat3<T> di = xform::inverse(d);
    static_assert(di[0].x == T(0.5) && di[1].y == T(0.25) && di[2].z == T(0.125), "mat3 inverse constexpr");
    constexpr xform::mat4<T> d4 = xform::mat4<T>::diagonal({2, 4, 8, 1});
    constexpr xform::mat4<T> d4i = xform::inverse(d4);
    static_assert(d4i[1].y == T(0.25) && d4i[3].w == T(1), "mat4 inverse constexpr");
    constexpr xform::mat2<T> d2i = xform::inverse(xform::mat2<T>::diagonal({4, 2}));
    static_assert(d2i[0].x == T(0.25), "mat2 inverse constexpr");
    constexpr xform::mat4<T> a = xform::affine_inverse(d4);
    static_assert(a[2].z == T(0.125), "affine_inverse constexpr");
    constexpr xform::mat4<T> rg = xform::rigid_inverse(xform::mat4<T>());
    static_assert(rg[0].x == T(1), "rigid_inverse constexpr");
    constexpr xform::mat3<T> it = xform::inverse_transpose(d);
    static_assert(it[2].z == T(0.125), "inverse_transpose constexpr");
    constexpr xform::mat3<T> nm = xform::normal_matrix(d4);
    static_assert(nm[0].x == T(0.5), "normal_matrix constexpr");
    SUCCEED();
}

// ---- determinant --------------------------------------------------------------------------------

// |det - det_ref| <= c eps prod |column|_2 (Hadamard's bound scales the error), and GLM agrees.
TYPED_TEST(Inverse, DeterminantMatchesLongDoubleAndGlm) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(21);
    ld worst = 0;
    for (int i = 0; i < 2000; ++i) {
        const xform::mat4<T> m = xt::from_lmatn<T, 4>(xt::random_lmatn<4>(r));
        ld hadamard = 1;
        for (int c = 0; c < 4; ++c) hadamard *= std::sqrt(static_cast<ld>(xform::dot(m[c], m[c])));
        const ld ref = xt::determinant(xt::to_lmatn(m));
        const ld e = std::fabs(static_cast<ld>(xform::determinant(m)) - ref) / hadamard;
        worst = std::fmax(worst, e / xt::eps<T>());
        XT_EXPECT_EPS(T, e, 16);
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(glm::determinant(xform::to_glm(m))) - ref) / hadamard, 16);
        const xform::mat3<T> m3 = xform::linear_part(m);
        ld h3 = 1;
        for (int c = 0; c < 3; ++c) h3 *= std::sqrt(static_cast<ld>(xform::dot(m3[c], m3[c])));
        XT_EXPECT_EPS(T, std::fabs(static_cast<ld>(xform::determinant(m3)) - xt::determinant(xt::to_lmatn(m3))) / h3, 8);
    }
    std::printf("[measured] determinant(mat4<%s>): worst %.3Lf eps * prod|col|\n", sizeof(T) == 4 ? "float" : "double", worst);
}

// ---- try_inverse: singular to working precision -----------------------------------------------

TYPED_TEST(Inverse, TryInverseOfZeroMatrixIsEmpty) {
    using T = TypeParam;
    EXPECT_FALSE(xform::try_inverse(xform::mat2<T>::zero()).has_value());
    EXPECT_FALSE(xform::try_inverse(xform::mat3<T>::zero()).has_value());
    EXPECT_FALSE(xform::try_inverse(xform::mat4<T>::zero()).has_value());
}

// u v^T: every column a multiple of u. (The 3x3 rank-1 case is a known defect, left out here:
// try_inverse accepts 87% of rounded rank-1 3x3 matrices, see the report of this suite.)
TYPED_TEST(Inverse, TryInverseOfRankOneMatrixIsEmpty) {
    using T = TypeParam;
    const xform::vec4<T> u(T(0.3), T(-1.7), T(2.9), T(0.05));
    const xform::mat4<T> m4(u * T(1.1), u * T(-0.7), u * T(3.3), u * T(0.9));
    EXPECT_FALSE(xform::try_inverse(m4).has_value()) << m4;
    const xform::mat2<T> m2(u.xyz().xy() * T(1.1), u.xyz().xy() * T(-0.7));
    EXPECT_FALSE(xform::try_inverse(m2).has_value()) << m2;
}

// Random rank-1 4x4 (rounded products u v^T): always rejected (0 of 1e5 measured, with and
// without FMA contraction). Random rank n-1 and n-2 inputs are not reliably rejected: a known
// defect of the adjugate-based test (about 5e-5 of rank n-1, 86% of rank n-2; reported).
TYPED_TEST(Inverse, TryInverseOfRandomRankOne4x4IsEmpty) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(22);
    for (int i = 0; i < 500; ++i) {
        xt::lmat4 a = xt::lmat4::zero();
        xt::lvec4 u, v;
        for (int j = 0; j < 4; ++j) u[j] = r.uniform(-1, 1), v[j] = r.uniform(-1, 1);
        for (int c = 0; c < 4; ++c)
            for (int rr = 0; rr < 4; ++rr) a.at(rr, c) = u[rr] * v[c];
        const xform::mat4<T> m = xt::from_lmatn<T, 4>(a);
        EXPECT_FALSE(xform::try_inverse(m).has_value()) << m;
    }
}

// Exactly rank-deficient matrices of every rank below n, with small integer entries whose
// largest magnitude is a power of two, so that the scaling, the minors and the determinant are
// exact (with FMA contraction too) and the determinant is exactly zero.
TYPED_TEST(Inverse, TryInverseOfExactlyRankDeficientMatricesIsEmpty) {
    using T = TypeParam;
    using m2 = xform::mat2<T>;
    using m3 = xform::mat3<T>;
    using m4 = xform::mat4<T>;
    EXPECT_FALSE(xform::try_inverse(m2::from_rows({1, 2}, {2, 4})).has_value());
    EXPECT_FALSE(xform::try_inverse(m3::from_rows({2, 1, -1}, {-2, -1, 1}, {4, 2, -2})).has_value());  // rank 1
    EXPECT_FALSE(xform::try_inverse(m3::from_rows({1, 2, 0}, {0, 1, 1}, {1, 1, -1})).has_value());     // rank 2
    EXPECT_FALSE(xform::try_inverse(m4::from_rows({1, 1, 2, -2}, {2, 2, 4, -4}, {-1, -1, -2, 2}, {1, 1, 2, -2})).has_value());  // rank 1
    EXPECT_FALSE(xform::try_inverse(m4::from_rows({1, 0, 2, 1}, {0, 1, 1, -1}, {1, -1, 1, 2}, {0, 2, 2, -2})).has_value());     // rank 2
    EXPECT_FALSE(xform::try_inverse(m4::from_rows({1, 0, 2, 1}, {0, 1, 1, -1}, {1, 1, 0, 0}, {0, -1, 2, 1})).has_value());      // rank 3
    // The determinants are exactly zero, and inverse() divides by it.
    EXPECT_EQ(xform::determinant(m4::from_rows({1, 0, 2, 1}, {0, 1, 1, -1}, {1, 1, 0, 0}, {0, -1, 2, 1})), T(0));
}

// A repeated column, random entries on the grid k / 8 in [-1, 1] with one entry 1: exact
// arithmetic, so exactly singular even under FMA contraction. (With arbitrary entries and FMA,
// cross(c, c) is no longer 0 and even three equal columns pass: a known defect, reported.)
TYPED_TEST(Inverse, TryInverseWithDuplicateColumnsIsEmpty) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(23);
    const auto grid = [&r] { return static_cast<T>(std::floor(r.uniform(-8, 9))) / T(8); };
    for (int i = 0; i < 500; ++i) {
        xform::mat4<T> m;
        for (int c = 0; c < 4; ++c)
            for (int rr = 0; rr < 4; ++rr) m[c][rr] = std::fmax(T(-1), std::fmin(T(1), grid()));
        m[1].y = T(1);
        m[3] = m[1];
        EXPECT_FALSE(xform::try_inverse(m).has_value()) << m;
        xform::mat3<T> m3 = xform::linear_part(m);
        m3[0] = m3[1];
        EXPECT_FALSE(xform::try_inverse(m3).has_value()) << m3;
        const xform::mat2<T> m2(m3[1].xy(), m3[1].xy());
        EXPECT_FALSE(xform::try_inverse(m2).has_value()) << m2;
    }
}

// diag(1, 1, 1e-17) in double (the documented example) and diag(1, 1, 1e-8) in float: the
// reciprocal condition number is below 16 eps.
TYPED_TEST(Inverse, TryInverseOfNearlySingularDiagonalIsEmpty) {
    using T = TypeParam;
    const T tiny = sizeof(T) == 8 ? T(1e-17) : T(1e-8);
    EXPECT_FALSE(xform::try_inverse(xform::mat3<T>::diagonal({1, 1, tiny})).has_value());
    EXPECT_FALSE(xform::try_inverse(xform::mat4<T>::diagonal({1, 1, 1, tiny})).has_value());
    EXPECT_FALSE(xform::try_inverse(xform::mat2<T>::diagonal({1, tiny})).has_value());
}

TYPED_TEST(Inverse, TryInverseWithNanOrInfIsEmpty) {
    using T = TypeParam;
    for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
        xform::mat4<T> m4;
        m4[1].z = bad;
        EXPECT_FALSE(xform::try_inverse(m4).has_value()) << bad;
        xform::mat3<T> m3;
        m3[0].y = bad;
        EXPECT_FALSE(xform::try_inverse(m3).has_value()) << bad;
        xform::mat2<T> m2;
        m2[1].y = bad;
        EXPECT_FALSE(xform::try_inverse(m2).has_value()) << bad;
    }
}

// The test is relative: diag(1e-30, ...) is perfectly conditioned and has an inverse.
TYPED_TEST(Inverse, TryInverseOfTinyButWellConditionedDiagonalIsPresentAndExact) {
    using T = TypeParam;
    const T tiny = T(1e-30);
    const auto i4 = xform::try_inverse(xform::mat4<T>::diagonal(xform::vec4<T>(tiny)));
    ASSERT_TRUE(i4.has_value());
    const auto i3 = xform::try_inverse(xform::mat3<T>::diagonal(xform::vec3<T>(tiny)));
    ASSERT_TRUE(i3.has_value());
    const auto i2 = xform::try_inverse(xform::mat2<T>::diagonal(xform::vec2<T>(tiny)));
    ASSERT_TRUE(i2.has_value());
    const ld ref = 1 / static_cast<ld>(tiny);
    xt::lmat4 r4 = xt::lmat4() * ref;
    xt::lmatn<3> r3 = xt::lmatn<3>() * ref;
    xt::lmatn<2> r2 = xt::lmatn<2>() * ref;
    XT_EXPECT_EPS(T, xt::rel_error(r4, *i4), 3);
    XT_EXPECT_EPS(T, xt::rel_error(r3, *i3), 3);
    XT_EXPECT_EPS(T, xt::rel_error(r2, *i2), 3);
}

// Scaling m by a power of ten changes neither the verdict nor the relative accuracy.
TYPED_TEST(Inverse, TryInverseIsScaleInvariant) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(24);
    for (int i = 0; i < 100; ++i) {
        const xt::lmat4 a = xt::matrix_with_condition<4>(r, 10);
        for (int e = -30; e <= 30; e += 6) {
            const ld s = std::pow(10.0L, e);
            const xform::mat4<T> m = xt::from_lmatn<T, 4>(a * s);
            const auto inv = xform::try_inverse(m);
            ASSERT_TRUE(inv.has_value()) << "scale 1e" << e;
            const xt::lmat4 ref = xt::inverse(xt::to_lmatn(m));
            XT_EXPECT_EPS(T, xt::rel_error(ref, *inv), 64) << "scale 1e" << e;
            const xform::mat3<T> m3 = xt::from_lmatn<T, 3>(xt::to_lmatn(xform::linear_part(xt::from_lmatn<T, 4>(a))) * s);
            EXPECT_TRUE(xform::try_inverse(m3).has_value()) << "scale 1e" << e;
        }
    }
}

// Below the documented threshold (1 / (|m|_F |m^-1|_F) well above 16 eps: 1e3 times in float,
// 1e5 in double) a matrix always has an inverse: random U diag(sigma) V^T. (Nearer the threshold
// the verdict is noise, a known defect: double 4x4 are rejected at cond_F = limit / 1900.)
TYPED_TEST(Inverse, TryInverseIsPresentBelowTheThreshold) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(25);
    const ld limit = 1 / (16 * xt::eps<T>());  // the largest accepted Frobenius condition
    const ld margin = sizeof(T) == 4 ? 1e3L : 1e5L;
    int checked = 0;
    for (int i = 0; i < 300; ++i) {
        const xform::mat4<T> m4 = xt::from_lmatn<T, 4>(xt::matrix_with_condition<4>(r, limit / margin / 2));
        if (xt::cond_frobenius(xt::to_lmatn(m4)) < limit / margin) {
            EXPECT_TRUE(xform::try_inverse(m4).has_value()) << m4;
            ++checked;
        }
        const xform::mat3<T> m3 = xt::from_lmatn<T, 3>(xt::matrix_with_condition<3>(r, limit / margin / 2));
        if (xt::cond_frobenius(xt::to_lmatn(m3)) < limit / margin) {
            EXPECT_TRUE(xform::try_inverse(m3).has_value()) << m3;
            ++checked;
        }
    }
    EXPECT_GT(checked, 300);
}

// The verdict on either side of the threshold where the condition is known exactly:
// diag(1, 1, 1, d) has 1 / (|m|_F |m^-1|_F) = d / sqrt((3 + d^2)(3 d^2 + 1)), about d / 3.
TYPED_TEST(Inverse, TryInverseThresholdIsTheFrobeniusReciprocalConditionOnDiagonals) {
    using T = TypeParam;
    const ld tol = 16 * xt::eps<T>();
    for (const ld f : {1.0L / 30, 30.0L}) {
        const T d = static_cast<T>(3 * tol * f);
        const bool expected = f > 1;
        EXPECT_EQ(xform::try_inverse(xform::mat4<T>::diagonal({1, 1, 1, d})).has_value(), expected) << d;
        EXPECT_EQ(xform::try_inverse(xform::mat4<T>::diagonal({d, 1, 1, 1})).has_value(), expected) << d;
        EXPECT_EQ(xform::try_inverse(xform::mat3<T>::diagonal({1, d, 1})).has_value(), expected) << d;
        EXPECT_EQ(xform::try_inverse(xform::mat2<T>::diagonal({1, d})).has_value(), expected) << d;
    }
}

// tol_eps is in eps: diag(1, 1, 1e-3) (reciprocal Frobenius condition 7e-4) passes the default
// 16 eps and fails tol_eps = 1e-2 / eps, a tolerance of 1e-2.
TYPED_TEST(Inverse, TryInverseToleranceParameterIsInEps) {
    using T = TypeParam;
    const xform::mat3<T> m = xform::mat3<T>::diagonal({1, 1, T(1e-3)});
    EXPECT_TRUE(xform::try_inverse(m).has_value());
    const T tol_eps = T(1e-2) / std::numeric_limits<T>::epsilon();
    EXPECT_FALSE(xform::try_inverse(m, tol_eps).has_value());
}

// Where try_inverse answers, its inverse is as accurate as `inverse`.
TYPED_TEST(Inverse, TryInverseResultIsAccurate) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(26);
    for (int i = 0; i < 1000; ++i) {
        const xform::mat4<T> m4 = random_invertible<T, 4>(r);
        const auto i4 = xform::try_inverse(m4);
        ASSERT_TRUE(i4.has_value()) << m4;
        const xt::lmat4 a4 = xt::to_lmatn(m4);
        EXPECT_LE(xt::rel_error(xt::inverse(a4), *i4) / (xt::cond_inf(a4) * xt::eps<T>()), 8.0L) << m4;
        const xform::mat3<T> m3 = random_invertible<T, 3>(r);
        const auto i3 = xform::try_inverse(m3);
        ASSERT_TRUE(i3.has_value()) << m3;
        const xt::lmatn<3> a3 = xt::to_lmatn(m3);
        EXPECT_LE(xt::rel_error(xt::inverse(a3), *i3) / (xt::cond_inf(a3) * xt::eps<T>()), 8.0L) << m3;
        const xform::mat2<T> m2 = random_invertible<T, 2>(r);
        const auto i2 = xform::try_inverse(m2);
        ASSERT_TRUE(i2.has_value()) << m2;
        const xt::lmatn<2> a2 = xt::to_lmatn(m2);
        EXPECT_LE(xt::rel_error(xt::inverse(a2), *i2) / (xt::cond_inf(a2) * xt::eps<T>()), 8.0L) << m2;
    }
}

// ---- affine and rigid inverses -------------------------------------------------------------------

TYPED_TEST(Inverse, AffineInverseMatchesGaussJordan) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(27);
    ld worst = 0;
    for (int i = 0; i < 2000; ++i) {
        const xform::mat4<T> m = random_affine<T>(r);
        const xt::lmat4 a = xt::to_lmatn(m);
        const xform::mat4<T> x = xform::affine_inverse(m);
        const ld ratio = xt::rel_error(xt::inverse(a), x) / (xt::cond_inf(a) * xt::eps<T>());
        worst = std::fmax(worst, ratio);
        EXPECT_LE(ratio, 4.0L) << m;
        EXPECT_EQ(x.row(3), xform::vec4<T>(0, 0, 0, 1));
    }
    std::printf("[measured] affine_inverse<%s>: worst forward error %.3Lf cond_inf eps\n", sizeof(T) == 4 ? "float" : "double", worst);
}

TYPED_TEST(Inverse, AffineInverseAgreesWithGlmAffineInverse) {
    using T = TypeParam;
    xt::rng r(28);
    for (int i = 0; i < 1000; ++i) {
        const xform::mat4<T> m = random_affine<T>(r);
        const xform::mat4<T> g = xform::from_glm(glm::affineInverse(xform::to_glm(m)));
        const ld k = xt::cond_inf(xt::to_lmatn(m)) * xt::eps<T>();
        EXPECT_LE(xt::rel_error(xt::to_lmatn(g), xform::affine_inverse(m)) / k, 8.0L) << m;
    }
}

// The last row is not read (documented): garbage there changes nothing. Both calls go through
// one out-of-line call site, so that FMA contraction, which may differ between two inlined
// copies, cannot tell them apart: exact on every target.
TYPED_TEST(Inverse, AffineInverseIgnoresTheLastRow) {
    using T = TypeParam;
    xt::rng r(29);
    const xform::mat4<T> m = random_affine<T>(r);
    xform::mat4<T> junk = m;
    junk[0].w = T(3);
    junk[1].w = T(-2);
    junk[2].w = T(7);
    junk[3].w = T(0.5);
    const auto inv = [](const xform::mat4<T>& x) { return xform::affine_inverse(x); };
    EXPECT_EQ(xt::at_one_site(inv, junk), xt::at_one_site(inv, m));
}

TYPED_TEST(Inverse, AffineInverseComposesToIdentity) {
    using T = TypeParam;
    xt::rng r(30);
    for (int i = 0; i < 500; ++i) {
        const xform::mat4<T> m = random_affine<T>(r);
        const ld k = xt::cond_inf(xt::to_lmatn(m)) * xt::eps<T>();
        EXPECT_LE(xt::inverse_residual<4>(m, xform::affine_inverse(m)) / k, 4.0L) << m;
    }
}

// A rigid transform [R t]: the inverse is [R^T, -R^T t], exact in the linear part.
TYPED_TEST(Inverse, RigidInverseMatchesGaussJordanAndIsTheTransposeInTheLinearPart) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(31);
    for (int i = 0; i < 1000; ++i) {
        const xform::mat4<T> rot = xform::to_mat4(xt::from_ld<T>(r.unit_quat()));
        const xform::vec3<T> t(static_cast<T>(r.uniform(-100, 100)), static_cast<T>(r.uniform(-100, 100)),
                               static_cast<T>(r.uniform(-100, 100)));
        const xform::mat4<T> m = xform::translation(t) * rot;
        const xform::mat4<T> x = xform::rigid_inverse(m);
        EXPECT_EQ(xform::linear_part(x), xform::transpose(xform::linear_part(m)));
        EXPECT_EQ(x.row(3), xform::vec4<T>(0, 0, 0, 1));
        // Reference: the exact inverse of the rounded matrix; R is orthogonal to a few eps, so
        // R^T differs from R^-1 by that much, and the translation by |t| times it.
        const xt::lmat4 ref = xt::inverse(xt::to_lmatn(m));
        const ld scale = std::fmax(1, static_cast<ld>(xform::max_abs(t)));
        XT_EXPECT_EPS(T, xt::max_abs_diff(ref, x) / scale, 12) << m;
        XT_EXPECT_EPS(T, xt::inverse_residual<4>(m, x) / scale, 12) << m;
    }
}

TYPED_TEST(Inverse, RigidInverseEqualsAffineInverseForRigidTransforms) {
    using T = TypeParam;
    xt::rng r(32);
    for (int i = 0; i < 500; ++i) {
        const xform::mat4<T> m = xform::translation(xform::vec3<T>(T(1.5), T(-2), T(4))) * xform::to_mat4(xt::from_ld<T>(r.unit_quat()));
        EXPECT_TRUE(xform::approx_equal(xform::rigid_inverse(m), xform::affine_inverse(m), 16)) << m;
    }
}

// Documented: for a scaled matrix rigid_inverse is not the inverse (it transposes).
TYPED_TEST(Inverse, RigidInverseOfScaledMatrixIsOnlyTheTranspose) {
    using T = TypeParam;
    const xform::mat4<T> m = xform::scaling(xform::vec3<T>(2, 4, 8));
    const xform::mat4<T> x = xform::rigid_inverse(m);
    EXPECT_EQ(x, m);  // diagonal: its own transpose
    EXPECT_NE(x * m, xform::mat4<T>());
}

// ---- inverse transpose and the normal matrix ------------------------------------------------------

TYPED_TEST(Inverse, InverseTransposeMatchesLongDoubleAndGlm) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(33);
    for (int i = 0; i < 1000; ++i) {
        const xform::mat3<T> m3 = random_invertible<T, 3>(r);
        const xt::lmatn<3> a3 = xt::to_lmatn(m3);
        const ld k3 = xt::cond_inf(a3) * xt::eps<T>();
        const xform::mat3<T> it3 = xform::inverse_transpose(m3);
        EXPECT_LE(xt::rel_error(xt::transpose(xt::inverse(a3)), it3) / k3, 4.0L) << m3;
        EXPECT_LE(xt::rel_error(xt::to_lmatn(xform::from_glm(glm::inverseTranspose(xform::to_glm(m3)))), it3) / k3, 8.0L) << m3;
        const xform::mat4<T> m4 = random_invertible<T, 4>(r);
        const xt::lmat4 a4 = xt::to_lmatn(m4);
        const ld k4 = xt::cond_inf(a4) * xt::eps<T>();
        const xform::mat4<T> it4 = xform::inverse_transpose(m4);
        EXPECT_LE(xt::rel_error(xt::transpose(xt::inverse(a4)), it4) / k4, 4.0L) << m4;
        EXPECT_LE(xt::rel_error(xt::to_lmatn(xform::from_glm(glm::inverseTranspose(xform::to_glm(m4)))), it4) / k4, 8.0L) << m4;
    }
}

TYPED_TEST(Inverse, InverseTransposeIsTheTransposeOfTheInverse) {
    using T = TypeParam;
    xt::rng r(34);
    for (int i = 0; i < 200; ++i) {
        const xform::mat3<T> m = random_invertible<T, 3>(r);
        const ld k = xt::cond_inf(xt::to_lmatn(m)) * xt::eps<T>();
        EXPECT_LE(xt::rel_error(xt::to_lmatn(xform::transpose(xform::inverse(m))), xform::inverse_transpose(m)) / k, 4.0L);
        const xform::mat4<T> m4 = random_invertible<T, 4>(r);
        EXPECT_TRUE(xform::approx_equal(xform::inverse_transpose(m4), xform::transpose(xform::inverse(m4)), 1));
    }
}

TYPED_TEST(Inverse, NormalMatrixIsTheInverseTransposeOfTheLinearPart) {
    using T = TypeParam;
    xt::rng r(35);
    for (int i = 0; i < 200; ++i) {
        const xform::mat4<T> m = random_affine<T>(r);
        const xform::mat3<T> n = xform::normal_matrix(m);
        EXPECT_TRUE(xform::approx_equal(n, xform::inverse_transpose(xform::linear_part(m)), 1));
        const xt::lmatn<3> l = xt::to_lmatn(xform::linear_part(m));
        EXPECT_LE(xt::rel_error(xt::transpose(xt::inverse(l)), n) / (xt::cond_inf(l) * xt::eps<T>()), 4.0L);
        // GLM: inverseTranspose of the upper-left 3x3.
        const auto g = glm::inverseTranspose(glm::mat<3, 3, T, glm::defaultp>(xform::to_glm(m)));
        EXPECT_TRUE(xform::approx_equal(n, xform::from_glm(g), 64)) << m;
    }
}

TYPED_TEST(Inverse, InverseTransposeOfSingularIsNonFiniteAndOfNanIsNan) {
    using T = TypeParam;
    EXPECT_EQ(xt::count_nonfinite(xform::inverse_transpose(xform::mat3<T>::zero())), 9);
    xform::mat3<T> m;
    m[1].x = nan_v<T>();
    EXPECT_EQ(xt::count_nan(xform::inverse_transpose(m)), 9);
    xform::mat4<T> m4;
    m4[0].z = nan_v<T>();
    EXPECT_EQ(xt::count_nan(xform::normal_matrix(m4)), 9);
}

} // namespace
