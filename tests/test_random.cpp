// Uniform random rotations and directions (include/xform/random.hpp): the bit recipe of
// random_canonical pinned against the outputs the C++ standard fixes for its engines
// ([rand.predef]: the 10000th output of a default-constructed engine), Shoemake's map and the
// sphere map against long double evaluations of the same numbers, exact quarter turns, edges,
// reproducibility; then uniformity as statistical tests with fixed seeds, each shown able to fail
// by rejecting a plausible wrong sampler: the angle of a uniform rotation has density
// (1 - cos theta) / pi on [0, pi] (Kolmogorov-Smirnov), rotated axes and random_unit_vector are
// uniform on the sphere (chi-square over equal-area cells), E[q q^T] = I / 4. GLM's sphericalRand
// (gtc/random.hpp) is measured beside random_unit_vector.
//
// Accuracy bounds are in eps of the tested type, set a little above the worst case measured over
// seeds 1..40 (XFORM_TEST_SEED) with GCC 12 (-O2 -march=x86-64-v3) and clang 16
// (-ffp-contract=off); measured float and double numbers beside each. The statistical tests use
// fixed seeds (not XFORM_TEST_SEED) and a significance level of 0.001 each.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/random.hpp>
#include <xform/random.hpp>

#include "core_support.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lquat;
using xt::lvec3;
using xt::record_glm_defect, xt::record_glm_policy, xt::record_measured, xt::str, xt::type_name, xt::worst_case;

template <class T>
using Q = xform::quat<T>;

constexpr ld kPi = xt::rng::pi();

template <class T>
class RandomCanonical : public ::testing::Test {};
TYPED_TEST_SUITE(RandomCanonical, xt::Scalars, xt::ScalarNames);
template <class T>
class RandomRotation : public ::testing::Test {};
TYPED_TEST_SUITE(RandomRotation, xt::Scalars, xt::ScalarNames);
template <class T>
class RandomUnitVector : public ::testing::Test {};
TYPED_TEST_SUITE(RandomUnitVector, xt::Scalars, xt::ScalarNames);

template <class T>
constexpr int digits = std::numeric_limits<T>::digits;
/// k * 2^-P as T: the documented conversion of P bits.
template <class T>
T from_bits(std::uint64_t k) {
    return static_cast<T>(std::ldexp(static_cast<ld>(k), -digits<T>));
}

/// A generator of k-bit numbers (range [0, 2^k - 1]) counting 1, 2, 3... times a multiplier.
template <int K>
struct counting_bits {
    using result_type = std::uint32_t;
    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return static_cast<result_type>((std::uint64_t(1) << K) - 1); }
    std::uint64_t n = 0, mul = 2654435761u;
    result_type operator()() { return static_cast<result_type>((++n * mul) & max()); }
};
/// A generator returning its largest value, or zero, always.
template <bool Ones>
struct constant_bits {
    using result_type = std::uint64_t;
    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return ~result_type(0); }
    result_type operator()() { return Ones ? max() : 0; }
};

// ---- the bit recipe ------------------------------------------------------------------------------

// The standard fixes the 10000th output of each default-constructed engine: mt19937_64 gives
// 9981545732273789042, mt19937 4123659995, ranlux24 9901578, ranlux48 249142670248501. The
// numbers follow the documented recipe from those bits exactly.
TYPED_TEST(RandomCanonical, FollowsTheDocumentedBitRecipeOnStandardEngines) {
    using T = TypeParam;
    const bool f = std::is_same_v<T, float>;
    {
        std::mt19937_64 g;
        g.discard(9999);
        std::mt19937_64 ref = g;
        const std::uint64_t a = ref();
        EXPECT_EQ(a, 9981545732273789042ull);
        EXPECT_EQ(xform::random_canonical<T>(g), from_bits<T>(a >> (64 - digits<T>)));
        EXPECT_TRUE(g == ref) << "one draw per number";
    }
    {
        std::mt19937 g;
        g.discard(9999);
        std::mt19937 ref = g;
        const std::uint64_t a = ref();
        EXPECT_EQ(a, 4123659995u);
        const std::uint64_t bits = f ? a >> 8 : (a << 21) | (ref() >> 11);
        EXPECT_EQ(xform::random_canonical<T>(g), from_bits<T>(bits));
        EXPECT_TRUE(g == ref) << "a float takes one 32-bit draw, a double two";
    }
    {
        std::ranlux24 g;
        g.discard(9999);
        std::ranlux24 ref = g;
        const std::uint64_t a = ref();
        EXPECT_EQ(a, 9901578u);
        std::uint64_t bits = a;
        if (!f) {
            const std::uint64_t b = ref(), c = ref();
            bits = (a << 29) | (b << 5) | (c >> 19);
        }
        EXPECT_EQ(xform::random_canonical<T>(g), from_bits<T>(bits));
        EXPECT_TRUE(g == ref) << "a float takes one 24-bit draw, a double three";
    }
    {
        std::ranlux48 g;
        g.discard(9999);
        std::ranlux48 ref = g;
        const std::uint64_t a = ref();
        EXPECT_EQ(a, 249142670248501ull);
        const std::uint64_t bits = f ? a >> 24 : (a << 5) | (ref() >> 43);
        EXPECT_EQ(xform::random_canonical<T>(g), from_bits<T>(bits));
        EXPECT_TRUE(g == ref) << "a float takes one 48-bit draw, a double two";
    }
}

// Narrow generators are concatenated high bits first (an 8-bit one: 3 draws for a float, 7 for a
// double, the last giving its top 5 bits); all-ones bits give 1 - 2^-P, never 1; zero bits 0.
TYPED_TEST(RandomCanonical, ConcatenatesNarrowDrawsAndStaysBelowOne) {
    using T = TypeParam;
    counting_bits<8> g, copy;
    std::uint64_t bits = 0;
    int have = 0;
    while (have < digits<T>) {
        const int take = std::min(8, digits<T> - have);
        bits = (bits << take) | (copy() >> (8 - take));
        have += take;
    }
    EXPECT_EQ(xform::random_canonical<T>(g), from_bits<T>(bits));
    EXPECT_EQ(g.n, copy.n);
    constant_bits<true> ones;
    constant_bits<false> zeros;
    EXPECT_EQ(xform::random_canonical<T>(ones), T(1) - std::numeric_limits<T>::epsilon() / 2);
    EXPECT_LT(xform::random_canonical<T>(ones), T(1));
    EXPECT_EQ(xform::random_canonical<T>(zeros), T(0));
}

// ---- Shoemake's map --------------------------------------------------------------------------------

/// 2 pi u in long double with the whole turns of u removed first (exactly), so that a large u
/// loses nothing to the rounding of the product.
ld turns_ld(ld u) { return 2 * kPi * (u - std::nearbyint(u)); }
lquat shoemake_ld(ld u1, ld u2, ld u3) {
    const ld a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return {a * std::sin(turns_ld(u2)), a * std::cos(turns_ld(u2)), b * std::sin(turns_ld(u3)), b * std::cos(turns_ld(u3))};
}
template <class T>
ld max_diff(const lquat& ref, const Q<T>& q) {
    const lquat d{ref.x - static_cast<ld>(q.x), ref.y - static_cast<ld>(q.y), ref.z - static_cast<ld>(q.z), ref.w - static_cast<ld>(q.w)};
    return xt::max_nan(xt::max_nan(std::fabs(d.x), std::fabs(d.y)), xt::max_nan(std::fabs(d.z), std::fabs(d.w)));
}

// Component by component against the long double formula of the same u (random, and the
// edges 0, 1/8, 1/4, 1/2, 1 - 2^-P, 1 for u1; negative, beyond 1 and large u2 and u3); unit norm.
TYPED_TEST(RandomRotation, MatchesShoemakeInLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(20);
    worst_case comp, unit;
    std::vector<T> u1s = {T(0), T(0.125), T(0.25), T(0.5), T(1) - std::numeric_limits<T>::epsilon() / 2, T(1),
                          std::numeric_limits<T>::denorm_min()};
    std::vector<T> u2s = {T(0), T(0.125), T(0.3), T(-0.3), T(1.7), T(-12345.678), T(0.999)};
    for (int i = 0; i < 100000; ++i) {
        T u[3];
        for (T& x : u) x = static_cast<T>(r.uniform());
        if (i < 49) {
            u[0] = u1s[static_cast<std::size_t>(i % 7)];
            u[1] = u2s[static_cast<std::size_t>(i / 7)];
            u[2] = u2s[static_cast<std::size_t>((i + 3) % 7)];
        }
        const Q<T> q = xform::random_rotation(u[0], u[1], u[2]);
        const auto where = [&] { return str(u[0]) + ", " + str(u[1]) + ", " + str(u[2]); };
        comp.add(max_diff(shoemake_ld(static_cast<ld>(u[0]), static_cast<ld>(u[1]), static_cast<ld>(u[2])), q) / xt::eps<T>(), where);
        unit.add(xt::unit_norm_error(q) / xt::eps<T>(), where);
    }
    record_measured(std::string("random_rotation(u1, u2, u3) component error, ") + type_name<T>(), comp.err);
    record_measured(std::string("random_rotation(u1, u2, u3) |1 - |q||, ") + type_name<T>(), unit.err);
    XT_EXPECT_EPS(T, comp.err * xt::eps<T>(), 2) << comp.where;  // measured 0.97 f, 0.96 d
    XT_EXPECT_EPS(T, unit.err * xt::eps<T>(), 2) << unit.where;  // measured 0.97 f, 0.99 d
}

// Quarter turns of u2 and u3 give exact components; u1 = 1, u3 = 0 the identity.
TYPED_TEST(RandomRotation, QuarterTurnsAreExact) {
    using T = TypeParam;
    for (const T u1 : {T(0), T(0.25), T(0.5), T(1)})
        for (int k2 = -4; k2 <= 8; ++k2)
            for (int k3 = -4; k3 <= 8; ++k3) {
                const T u2 = T(0.25) * static_cast<T>(k2), u3 = T(0.25) * static_cast<T>(k3);
                const Q<T> q = xform::random_rotation(u1, u2, u3);
                const T a = std::sqrt(T(1) - u1), b = std::sqrt(u1);
                const int m2 = ((k2 % 4) + 4) % 4, m3 = ((k3 % 4) + 4) % 4;
                const T s2[4] = {0, 1, 0, -1}, s3[4] = {0, 1, 0, -1};
                EXPECT_EQ(q.x, a * s2[m2]) << u1 << " " << u2 << " " << u3;
                EXPECT_EQ(q.y, a * s2[(m2 + 1) % 4]) << u1 << " " << u2 << " " << u3;
                EXPECT_EQ(q.z, b * s3[m3]) << u1 << " " << u2 << " " << u3;
                EXPECT_EQ(q.w, b * s3[(m3 + 1) % 4]) << u1 << " " << u2 << " " << u3;
            }
    EXPECT_EQ(xform::random_rotation(T(1), T(0.3), T(0)), Q<T>());
}

// u1 outside [0, 1], NaN or infinite u give NaN, as documented.
TYPED_TEST(RandomRotation, EdgesGiveNaN) {
    using T = TypeParam;
    const T nan = xt::nan_v<T>(), inf = xt::inf_v<T>();
    const auto has_nan = [](const Q<T>& q) { return xt::any_nan(q); };
    EXPECT_TRUE(has_nan(xform::random_rotation(T(1.5), T(0.1), T(0.2))));
    EXPECT_TRUE(has_nan(xform::random_rotation(T(-0.5), T(0.1), T(0.2))));
    EXPECT_TRUE(has_nan(xform::random_rotation(nan, T(0.1), T(0.2))));
    EXPECT_TRUE(has_nan(xform::random_rotation(T(0.5), nan, T(0.2))));
    EXPECT_TRUE(has_nan(xform::random_rotation(T(0.5), T(0.1), inf)));
    EXPECT_TRUE(has_nan(xform::random_rotation(T(0.5), -inf, T(0.2))));
    EXPECT_TRUE(xt::any_nan(xform::random_unit_vector(T(1.5), T(0.1))));
    EXPECT_TRUE(xt::any_nan(xform::random_unit_vector(T(0.5), inf)));
    EXPECT_TRUE(xt::any_nan(xform::random_unit_vector(nan, T(0.1))));
}

// The generator overload is random_rotation of three random_canonical draws in order, bit for
// bit; the same seed gives the same sequence.
TYPED_TEST(RandomRotation, GeneratorOverloadIsReproducible) {
    using T = TypeParam;
    std::mt19937_64 g(12345), h(12345), copy(12345);
    for (int i = 0; i < 1000; ++i) {
        const T u1 = xform::random_canonical<T>(copy), u2 = xform::random_canonical<T>(copy), u3 = xform::random_canonical<T>(copy);
        const Q<T> a = xform::random_rotation<T>(g);
        EXPECT_EQ(a, xform::random_rotation(u1, u2, u3));
        EXPECT_EQ(a, xform::random_rotation<T>(h));
    }
    std::mt19937 g32(7), copy32(7);
    const T v1 = xform::random_canonical<T>(copy32), v2 = xform::random_canonical<T>(copy32);
    EXPECT_EQ(xform::random_unit_vector<T>(g32), xform::random_unit_vector(v1, v2));
}

// Golden values: the first rotations of std::mt19937_64 seeded 20260101, whose outputs the
// standard fixes. The numbers u are exact (from the bit recipe); the quaternions are held to the
// long double formula of those u and to the printed values within 2 eps (a math library may round
// sin and cos differently by an ulp).
TYPED_TEST(RandomRotation, GoldenValuesOfASeed) {
    using T = TypeParam;
    std::mt19937_64 g(20260101);
    std::mt19937_64 raw(20260101);
    const bool f = std::is_same_v<T, float>;
    // golden[i] = x, y, z, w of rotation i, printed from a run of this test (GCC 12, glibc 2.36)
    const ld golden_d[3][4] = {{0.772669224967988954589L, -0.466408177915018595794L, -0.387633198329064621035L, 0.1875798067877768871L},
                               {0.286597868574633429795L, 0.405547277102418002315L, -0.460458051995531192357L, -0.735779484707050235315L},
                               {-0.155901696313000548422L, 0.839550797046488717079L, -0.479387960150249536895L, 0.202574193638570598797L}};
    const ld golden_f[3][4] = {{0.772669374942779541016L, -0.466407895088195800781L, -0.387633174657821655273L, 0.187579765915870666504L},
                               {0.28659775853157043457L, 0.405547380447387695312L, -0.460457950830459594727L, -0.735779523849487304688L},
                               {-0.15590190887451171875L, 0.839550793170928955078L, -0.479387968778610229492L, 0.202574133872985839844L}};
    for (int i = 0; i < 3; ++i) {
        ld u[3];
        for (ld& x : u) x = static_cast<ld>(from_bits<T>(raw() >> (64 - digits<T>)));
        const Q<T> q = xform::random_rotation<T>(g);
        EXPECT_LE(max_diff(shoemake_ld(u[0], u[1], u[2]), q) / xt::eps<T>(), 2) << i;
        const ld* gold = f ? golden_f[i] : golden_d[i];
        EXPECT_LE(max_diff(lquat{gold[0], gold[1], gold[2], gold[3]}, q) / xt::eps<T>(), 2) << i;
    }
}

// ---- uniformity ------------------------------------------------------------------------------------

/// The Kolmogorov distribution's upper tail P(K > x) = 2 sum (-1)^(k-1) exp(-2 k^2 x^2).
ld kolmogorov_p(ld x) {
    ld p = 0;
    for (int k = 1; k < 100; ++k) p += (k % 2 ? 2 : -2) * std::exp(-2.0L * k * k * x * x);
    return std::fmin(1, std::fmax(0, p));
}
/// sqrt(n) * the Kolmogorov-Smirnov statistic of angles against the Haar angle CDF
/// F(theta) = (theta - sin theta) / pi.
ld ks_haar_angle(std::vector<ld> theta) {
    std::sort(theta.begin(), theta.end());
    const ld n = static_cast<ld>(theta.size());
    ld d = 0;
    for (std::size_t i = 0; i < theta.size(); ++i) {
        const ld F = (theta[i] - std::sin(theta[i])) / kPi;
        d = std::fmax(d, std::fmax(std::fabs(F - static_cast<ld>(i) / n), std::fabs(static_cast<ld>(i + 1) / n - F)));
    }
    return d * std::sqrt(n);
}
constexpr ld kKsCritical = 1.9495L;  // P(K > 1.9495) = 0.001

/// Chi-square of directions over 10 bands of equal height in z (equal area, Archimedes) times 20
/// sectors of longitude: 200 cells of equal probability, 199 degrees of freedom.
struct sphere_cells {
    std::vector<long> count = std::vector<long>(200, 0);
    long n = 0;
    void add(const lvec3& v) {
        const int band = std::min(9, static_cast<int>((v.z + 1) / 2 * 10));
        const ld lon = std::atan2(v.y, v.x) + kPi;
        const int sector = std::min(19, static_cast<int>(lon / (2 * kPi) * 20));
        ++count[static_cast<std::size_t>(band * 20 + sector)];
        ++n;
    }
    ld chi2() const {
        const ld e = static_cast<ld>(n) / 200;
        ld c = 0;
        for (const long k : count) c += (static_cast<ld>(k) - e) * (static_cast<ld>(k) - e) / e;
        return c;
    }
};
/// The 0.001 upper critical value of chi-square with k degrees of freedom (Wilson-Hilferty), and
/// the upper tail probability of a value (the same approximation).
ld chi2_critical(int k) {
    const ld a = 2.0L / (9 * k), z = 3.0902L;
    return k * std::pow(1 - a + z * std::sqrt(a), 3);
}
ld chi2_p(ld x, int k) {
    const ld a = 2.0L / (9 * k);
    const ld z = (std::cbrt(x / k) - (1 - a)) / std::sqrt(a);
    return std::erfc(z / std::sqrt(2.0L)) / 2;
}

/// A random_canonical<double> draw as long double.
ld canonical_ld(std::mt19937_64& g) { return static_cast<ld>(xform::random_canonical<double>(g)); }

/// Plausible wrong samplers, to show each test can fail: Shoemake without the square roots
/// (normalized), a uniform axis with a uniform angle, and Shoemake with u1 squared.
lquat no_sqrt_sampler(std::mt19937_64& g) {
    const ld u1 = canonical_ld(g), u2 = canonical_ld(g), u3 = canonical_ld(g);
    return xt::normalize(lquat{(1 - u1) * std::sin(2 * kPi * u2), (1 - u1) * std::cos(2 * kPi * u2), u1 * std::sin(2 * kPi * u3),
                               u1 * std::cos(2 * kPi * u3)});
}
lquat uniform_angle_sampler(std::mt19937_64& g) {
    const xform::vec3d axis = xform::random_unit_vector<double>(g);
    const ld angle = kPi * canonical_ld(g);
    return xt::axis_angle_lquat(xt::to_ld(axis), angle);
}
lquat squared_u1_sampler(std::mt19937_64& g) {
    const ld u1 = canonical_ld(g);
    const ld u2 = canonical_ld(g), u3 = canonical_ld(g);
    return shoemake_ld(u1 * u1, u2, u3);
}

ld angle_ld(const lquat& q) { return 2 * std::atan2(xt::length(q.vec()), std::fabs(q.w)); }

// The rotation angle of 100000 random rotations against the Haar density (1 - cos theta) / pi:
// Kolmogorov-Smirnov at the 0.001 level. The no-square-root and uniform-angle samplers are
// rejected by the same test.
TYPED_TEST(RandomRotation, AngleHasTheHaarDensity) {
    using T = TypeParam;
    const std::size_t n = 100000;
    std::mt19937_64 g(1001);
    std::vector<ld> theta(n), bad1(n), bad2(n);
    for (std::size_t i = 0; i < n; ++i) theta[i] = angle_ld(xt::to_ld(xform::random_rotation<T>(g)));
    const ld ks = ks_haar_angle(theta);
    std::printf("[measured] %s: KS sqrt(n) D = %.4Lf, p = %.3Lf (reject above %.4Lf)\n", type_name<T>(), ks, kolmogorov_p(ks), kKsCritical);
    EXPECT_LT(ks, kKsCritical);
    std::mt19937_64 h(1002);
    for (std::size_t i = 0; i < n; ++i) bad1[i] = angle_ld(no_sqrt_sampler(h));
    for (std::size_t i = 0; i < n; ++i) bad2[i] = angle_ld(uniform_angle_sampler(h));
    const ld ks1 = ks_haar_angle(bad1), ks2 = ks_haar_angle(bad2);
    std::printf("[measured] wrong samplers: KS sqrt(n) D = %.2Lf (no sqrt), %.2Lf (uniform angle)\n", ks1, ks2);
    EXPECT_GT(ks1, kKsCritical);
    EXPECT_GT(ks2, kKsCritical);
}

// Each rotated axis (x, y, z) of 200000 random rotations is uniform on the sphere: chi-square
// over 200 equal-area cells at the 0.001 level; the uniform-angle sampler is rejected.
TYPED_TEST(RandomRotation, RotatedAxesAreUniformOnTheSphere) {
    using T = TypeParam;
    const int n = 200000;
    std::mt19937_64 g(2001);
    sphere_cells cells[3], bad;
    for (int i = 0; i < n; ++i) {
        const lquat q = xt::to_ld(xform::random_rotation<T>(g));
        cells[0].add(xt::rotate(q, {1, 0, 0}));
        cells[1].add(xt::rotate(q, {0, 1, 0}));
        cells[2].add(xt::rotate(q, {0, 0, 1}));
    }
    const ld crit = chi2_critical(199);
    for (int a = 0; a < 3; ++a) {
        const ld c = cells[a].chi2();
        std::printf("[measured] %s: rotated axis %d chi2 = %.1Lf (199 dof), p = %.3Lf (reject above %.1Lf)\n", type_name<T>(), a, c,
                    chi2_p(c, 199), crit);
        EXPECT_LT(c, crit) << "axis " << a;
    }
    std::mt19937_64 h(2002);
    for (int i = 0; i < n; ++i) bad.add(xt::rotate(uniform_angle_sampler(h), {1, 0, 0}));
    std::printf("[measured] uniform-angle sampler: rotated x chi2 = %.1Lf\n", bad.chi2());
    EXPECT_GT(bad.chi2(), crit);
}

// E[q q^T] = I / 4 and E[q] = 0 over 200000 random rotations: each entry within 4.5 standard
// errors (sd of q_i^2: 1/4, of q_i q_j: 1/sqrt(24), of q_i: 1/2 on the unit 3-sphere; 14
// statistics at 6.8e-6 each: 1e-4 in all). The squared-u1 sampler is rejected.
TYPED_TEST(RandomRotation, SecondMomentIsAQuarterOfTheIdentity) {
    using T = TypeParam;
    constexpr int n = 200000;
    const auto moments = [](auto&& draw, ld& worst) {
        ld m[4][4] = {}, mean[4] = {};
        for (int i = 0; i < n; ++i) {
            const lquat q = draw();
            const ld c[4] = {q.x, q.y, q.z, q.w};
            for (int a = 0; a < 4; ++a) {
                mean[a] += c[a];
                for (int b = 0; b < 4; ++b) m[a][b] += c[a] * c[b];
            }
        }
        worst = 0;  // in standard errors
        const ld se = 1 / std::sqrt(static_cast<ld>(n));
        for (int a = 0; a < 4; ++a) {
            worst = std::fmax(worst, std::fabs(mean[a] / n) / (0.5L * se));
            for (int b = a; b < 4; ++b) {
                const ld sd = a == b ? 0.25L : 1 / std::sqrt(24.0L);
                worst = std::fmax(worst, std::fabs(m[a][b] / n - (a == b ? 0.25L : 0)) / (sd * se));
            }
        }
    };
    std::mt19937_64 g(3001), h(3002);
    ld worst = 0, worst_bad = 0;
    moments([&] { return xt::to_ld(xform::random_rotation<T>(g)); }, worst);
    moments([&] { return squared_u1_sampler(h); }, worst_bad);
    std::printf("[measured] %s: E[q q^T] - I/4 and E[q], worst %.2Lf standard errors; squared-u1 sampler %.1Lf\n", type_name<T>(), worst,
                worst_bad);
    EXPECT_LT(worst, 4.5L);
    EXPECT_GT(worst_bad, 4.5L);
}

// ---- random_unit_vector ----------------------------------------------------------------------------

// Against the long double formula of the same u; unit norm; the exact poles and equator.
TYPED_TEST(RandomUnitVector, MatchesTheSphereMapInLongDouble) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(21);
    worst_case comp, unit;
    for (int i = 0; i < 100000; ++i) {
        const T u1 = static_cast<T>(r.uniform()), u2 = static_cast<T>(r.uniform(-2, 2));
        const xform::vec3<T> v = xform::random_unit_vector(u1, u2);
        const ld z = 1 - 2 * static_cast<ld>(u1), rad = std::sqrt(1 - z * z);
        const lvec3 ref{rad * std::cos(turns_ld(static_cast<ld>(u2))), rad * std::sin(turns_ld(static_cast<ld>(u2))), z};
        const auto where = [&] { return str(u1) + ", " + str(u2); };
        comp.add(xt::max_abs_diff(ref, v) / xt::eps<T>(), where);
        unit.add(std::fabs(1 - xt::length(xt::to_ld(v))) / xt::eps<T>(), where);
    }
    record_measured(std::string("random_unit_vector(u1, u2) component error, ") + type_name<T>(), comp.err);
    record_measured(std::string("random_unit_vector(u1, u2) |1 - |v||, ") + type_name<T>(), unit.err);
    XT_EXPECT_EPS(T, comp.err * xt::eps<T>(), 2) << comp.where;  // measured 1.11 f, 1.07 d
    XT_EXPECT_EPS(T, unit.err * xt::eps<T>(), 2) << unit.where;  // measured 1.19 f, 1.11 d
    EXPECT_EQ(xform::random_unit_vector(T(0), T(0.3)), xform::vec3<T>(0, 0, 1));
    EXPECT_EQ(xform::random_unit_vector(T(0.5), T(0.25)), xform::vec3<T>(0, 1, 0));
    EXPECT_EQ(xform::random_unit_vector(T(0.5), T(0.5)), xform::vec3<T>(-1, 0, 0));
}

// 200000 directions are uniform on the sphere (chi-square over 200 equal-area cells, 0.001),
// with mean 0 and E[v v^T] = I/3 within 4.5 standard errors; GLM's sphericalRand is measured
// beside it.
TYPED_TEST(RandomUnitVector, IsUniformOnTheSphere) {
    using T = TypeParam;
    const int n = 200000;
    std::mt19937_64 g(4001);
    sphere_cells cells;
    ld m[3][3] = {}, mean[3] = {};
    for (int i = 0; i < n; ++i) {
        const lvec3 v = xt::to_ld(xform::random_unit_vector<T>(g));
        cells.add(v);
        for (int a = 0; a < 3; ++a) {
            mean[a] += v[a];
            for (int b = 0; b < 3; ++b) m[a][b] += v[a] * v[b];
        }
    }
    const ld c = cells.chi2(), crit = chi2_critical(199);
    ld worst = 0;
    const ld se = 1 / std::sqrt(static_cast<ld>(n));
    for (int a = 0; a < 3; ++a) {
        worst = std::fmax(worst, std::fabs(mean[a] / n) / (std::sqrt(1.0L / 3) * se));  // Var(v_a) = 1/3
        for (int b = a; b < 3; ++b) {
            const ld sd = a == b ? std::sqrt(4.0L / 45) : std::sqrt(1.0L / 15);  // E v^4 = 1/5, E v_a^2 v_b^2 = 1/15
            worst = std::fmax(worst, std::fabs(m[a][b] / n - (a == b ? 1.0L / 3 : 0)) / (sd * se));
        }
    }
    std::printf("[measured] %s: random_unit_vector chi2 = %.1Lf (199 dof), p = %.3Lf (reject above %.1Lf); moments %.2Lf se\n",
                type_name<T>(), c, chi2_p(c, 199), crit, worst);
    EXPECT_LT(c, crit);
    EXPECT_LT(worst, 4.5L);
}

// GLM's sphericalRand (gtc/random.hpp) draws from std::rand, whose sequence differs between C
// libraries (and is global, shared state), so a seed does not reproduce across platforms. Its
// bytes are std::rand() % 255, never 255, so linearRand(-1, 1) never exceeds
// 2 * 0xFEFEFEFE / 0xFFFFFFFF - 1 = 0.99216 and the cap within 7.2 degrees of +z (0.39% of the
// sphere) is never sampled. random_unit_vector samples it at the expected rate.
TYPED_TEST(RandomUnitVector, GlmSphericalRandMissesThePolarCap) {
    using T = TypeParam;
    const int n = 100000;
    const ld cap_z = 0.995L;  // above GLM's largest z; 0.25% of the sphere
    std::srand(5001);
    long glm_in_cap = 0, xform_in_cap = 0;
    ld glm_max_z = -1;
    std::mt19937_64 g(5001);
    for (int i = 0; i < n; ++i) {
        const glm::vec<3, T, glm::defaultp> v = glm::sphericalRand(T(1));
        glm_max_z = std::fmax(glm_max_z, static_cast<ld>(v.z));
        if (static_cast<ld>(v.z) > cap_z) ++glm_in_cap;
        if (static_cast<ld>(xform::random_unit_vector<T>(g).z) > cap_z) ++xform_in_cap;
    }
    const ld expected = n * (1 - cap_z) / 2, sd = std::sqrt(expected);
    record_glm_defect(std::string("sphericalRand never returns z > 0.99216 (bytes are rand() % 255), ") + type_name<T>(),
                      "max z " + str(static_cast<double>(glm_max_z)) + ", " + str(glm_in_cap) + " of " + str(n) + " in z > 0.995 (expected " +
                          str(static_cast<double>(expected)) + "); xform " + str(xform_in_cap));
    record_glm_policy("sphericalRand/linearRand", "draw from std::rand: global state, sequence differs between C libraries");
    EXPECT_LE(glm_max_z, 0.99216L);
    EXPECT_EQ(glm_in_cap, 0);
    EXPECT_LE(std::fabs(static_cast<ld>(xform_in_cap) - expected), 4.5L * sd);
}

} // namespace
