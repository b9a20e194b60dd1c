// detail::sin_cos (include/xform/detail/sin_cos.hpp): the sine and cosine of one angle that the
// scalar functions call instead of std::sin and std::cos (for float: Cody-Waite reduction and
// both polynomials in double, without branches, each result rounded once to float).
// What is proved:
//  - accuracy: float within 0.5001 ulp of sinl / cosl of the same input (measured and printed,
//    beside glibc's sinf / cosf on the same inputs): a strided sweep of every float of the fast
//    path's range [-2^20, 2^20], and the floats nearest to every multiple n pi/2, n < 2^20, with
//    their neighbours, where the reduced argument is smallest (down to 4.2e-9) and the reduction's
//    error counts most;
//  - sin(-x) == -sin(x) and cos(-x) == cos(x) bit for bit on the sweep; sin(+-0) == +-0,
//    cos(+-0) == 1, a subnormal x gives (x, 1) exactly;
//  - beyond the fast path (|x| > 2^20), infinities and NaN: std::sin and std::cos bit for bit
//    (so an infinity gives NaN);
//  - double and long double are std::sin and std::cos themselves, bit for bit;
//  - sin_cos4, four angles at once (one vector of doubles where the compiler has vector
//    extensions): every lane is sin_cos of its angle bit for bit (and uniform angles' lanes within
//    0.5001 ulp of sinl / cosl directly), on random floats of the fast
//    path, on the floats nearest n pi/2, and with special values (zeros, subnormals, the limit and
//    beyond, infinities, NaN) in every lane beside ordinary ones; sin4 is sin_cos4's sines; the
//    vector form is selected where it is documented to be.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

#include <xform/detail/sin_cos.hpp>

#include "sincos_accuracy.hpp"
#include "xform_test.hpp"

namespace {

using ld = long double;
using xform::detail::sin_cos;
using xform::detail::sin_cos_fast_limit;

#if defined(XT_SANITIZED)
constexpr std::uint32_t kStride = 100003;
constexpr long kMultipleStride = 211;
constexpr int kLaneCases = 20000;  // sin_cos4's random quadruples
constexpr long kLaneMultipleStride = 4099;
#else
constexpr std::uint32_t kStride = 1009;
constexpr long kMultipleStride = 1;
constexpr int kLaneCases = 1000000;
constexpr long kLaneMultipleStride = 7;
#endif

// The bound asserted, in ulp of the float result: its one rounding (1/2), the polynomials'
// relative errors (1.9e-14 and 1.3e-12, at most 2e-5 ulp), the reduction's (about 1e-12 relative
// at the closest approach to a multiple of pi/2, 2e-5 ulp) and the double evaluation's roundings
// (each about 2^-53, 2^-29 ulp), with room for the long double reference's own rounding (2^-64):
// 0.5001. A polynomial coefficient off by 1e-9 (relative) fails it: 0.5002 to 0.5010 measured,
// and a c2 of 17 bits 2.3 ulp.
constexpr ld kUlp = 0.5001L;

std::uint32_t bits_of(float x) {
    std::uint32_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}
float from_bits(std::uint32_t u) {
    float x;
    std::memcpy(&x, &u, sizeof x);
    return x;
}
// The bits of the largest float of the fast path, 2^20.
std::uint32_t float_bits_max_fast() { return bits_of(sin_cos_fast_limit); }

struct worst_case {
    ld sin_err = 0, cos_err = 0, std_sin_err = 0, std_cos_err = 0;
    float sin_at = 0, cos_at = 0;
    ld smallest = 1;  // the smallest |sin x| or |cos x| met: how close the inputs came to n pi/2
    std::uint64_t count = 0, asymmetric = 0;
    void check(float x) {
        ld rs = 0, rc = 0;
        xt::trig::reference(x, rs, rc);
        const xform::detail::sin_cos_pair<float> p = sin_cos(x);
        const ld es = xt::trig::ulp_error(p.s, rs), ec = xt::trig::ulp_error(p.c, rc);
        if (!(es <= sin_err)) sin_err = es, sin_at = x;
        if (!(ec <= cos_err)) cos_err = ec, cos_at = x;
        std_sin_err = std::max(std_sin_err, xt::trig::ulp_error(std::sin(x), rs));
        std_cos_err = std::max(std_cos_err, xt::trig::ulp_error(std::cos(x), rc));
        if (x != 0.0f) smallest = std::min({smallest, std::fabs(rs), std::fabs(rc)});
        const xform::detail::sin_cos_pair<float> m = sin_cos(-x);
        if (bits_of(m.s) != (bits_of(p.s) ^ 0x80000000u) || bits_of(m.c) != bits_of(p.c)) ++asymmetric;
        ++count;
    }
    void expect_within(const char* what) const {
        EXPECT_LE(sin_err, kUlp) << what << ": sin at " << sin_at;
        EXPECT_LE(cos_err, kUlp) << what << ": cos at " << cos_at;
        EXPECT_EQ(asymmetric, 0u) << what;
        std::printf("[measured] sin_cos<float>, %s (%llu floats and their negatives): sin %.6Lf ulp (at %a), cos %.6Lf ulp (at %a); "
                    "std::sin %.4Lf, std::cos %.4Lf; smallest |sin| or |cos| %.3Lg\n",
                    what, static_cast<unsigned long long>(count), sin_err, static_cast<double>(sin_at), cos_err,
                    static_cast<double>(cos_at), std_sin_err, std_cos_err, smallest);
    }
};

void expect_bitwise_std(float x) {
    const xform::detail::sin_cos_pair<float> p = sin_cos(x);
    const float s = std::sin(x), c = std::cos(x);
    if (std::isnan(s)) {
        EXPECT_TRUE(std::isnan(p.s)) << "sin " << x;
    } else {
        EXPECT_EQ(bits_of(p.s), bits_of(s)) << "sin " << x << ": " << p.s << " against " << s;
    }
    if (std::isnan(c)) {
        EXPECT_TRUE(std::isnan(p.c)) << "cos " << x;
    } else {
        EXPECT_EQ(bits_of(p.c), bits_of(c)) << "cos " << x << ": " << p.c << " against " << c;
    }
}

TEST(SinCos, FloatIsRoundedOnce) {
    worst_case w;
    const std::uint32_t limit = bits_of(sin_cos_fast_limit);
    for (std::uint32_t b = 0; b <= limit; b += kStride) {
        float x;
        std::memcpy(&x, &b, sizeof x);
        w.check(x);
    }
    for (const float x : {0.1f, 0.5f, 0.785398185f, 1.0f, 1.57079637f, 2.0f, 3.14159274f, 4.71238899f, 6.28318548f,
                          100.0f, 1000.0f, sin_cos_fast_limit})
        w.check(x), w.check(std::nextafter(x, 0.0f));
    w.expect_within("strided sweep of [-2^20, 2^20]");
}

TEST(SinCos, NearMultiplesOfHalfPi) {
    // the float nearest to n pi/2 and its two neighbours: there sin or cos is as small as the
    // reduced argument, whose relative accuracy the reduction must keep
    worst_case w;
    const ld half_pi = std::acos(-1.0L) / 2;
    for (long n = 1; n <= (1L << 20); n += kMultipleStride) {
        const float f = static_cast<float>(half_pi * static_cast<ld>(n));
        for (const float x : {std::nextafter(f, 0.0f), f, std::nextafter(f, 2e30f)})
            if (x <= sin_cos_fast_limit) w.check(x);
    }
    w.expect_within("nearest floats to n pi/2, n <= 2^20");
#if !defined(XT_SANITIZED)
    // the search reached the closest approach, 0x1.f9cbe2p+7 (n = 161): |cos| = 4.2e-9 there
    EXPECT_LT(w.smallest, 4.3e-9L);
#endif
}

TEST(SinCos, EdgesAndSpecialValues) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const float tiny = std::numeric_limits<float>::denorm_min(), fmin = std::numeric_limits<float>::min();
    // zeros keep their sign in the sine; subnormal and tiny x give (x, 1) exactly
    for (const float x : {0.0f, -0.0f, tiny, -tiny, 3 * tiny, fmin, -fmin, 1e-20f, -1e-20f}) {
        const xform::detail::sin_cos_pair<float> p = sin_cos(x);
        EXPECT_EQ(bits_of(p.s), bits_of(x)) << x;
        EXPECT_EQ(p.c, 1.0f) << x;
    }
    // beyond the fast path, infinities, NaN: std's values
    const float above = std::nextafter(sin_cos_fast_limit, inf);
    for (const float x : {above, -above, 3e6f, -1e10f, 1e30f, std::numeric_limits<float>::max(), inf, -inf, nan, -nan})
        expect_bitwise_std(x);
    EXPECT_TRUE(std::isnan(sin_cos(inf).s));
    EXPECT_TRUE(std::isnan(sin_cos(-inf).c));
    // the limit itself is on the fast path and within the bound
    worst_case w;
    w.check(sin_cos_fast_limit);
    w.check(std::nextafter(sin_cos_fast_limit, 0.0f));
    EXPECT_LE(std::max(w.sin_err, w.cos_err), kUlp);
}

// sin_cos4's lanes against sin_cos one at a time; both NaN counts as equal (the payload may differ
// between the vector and the scalar conversion).
struct lanes_check {
    std::uint64_t lanes = 0, differing = 0;
    void check(float x0, float x1, float x2, float x3) {
        const float x[4] = {x0, x1, x2, x3};
        const xform::detail::sin_cos_quad<float> q = xform::detail::sin_cos4(x0, x1, x2, x3);
        for (int i = 0; i < 4; ++i) {
            const xform::detail::sin_cos_pair<float> p = sin_cos(x[i]);
            const bool s_same = bits_of(p.s) == bits_of(q.s[i]) || (std::isnan(p.s) && std::isnan(q.s[i]));
            const bool c_same = bits_of(p.c) == bits_of(q.c[i]) || (std::isnan(p.c) && std::isnan(q.c[i]));
            ++lanes;
            if (!(s_same && c_same)) {
                if (++differing <= 5) ADD_FAILURE() << "lane " << i << " of sin_cos4 at " << std::hexfloat << x[i] << ": (" << q.s[i] << ", " << q.c[i] << ") against sin_cos's (" << p.s << ", " << p.c << ")";
            }
        }
    }
};

TEST(SinCos4, EveryLaneIsSinCosBitwise) {
    lanes_check l;
    xt::rng r(47);
    std::uniform_int_distribution<std::uint32_t> bits(0, float_bits_max_fast());
    const int n = kLaneCases;
    for (int i = 0; i < n; ++i) {
        float x[4];
        for (float& v : x) {
            const std::uint32_t b = bits(r.engine());  // |x| <= 2^20, every binade alike
            v = from_bits(b | (static_cast<std::uint32_t>(r.engine()()) & 0x80000000u));
        }
        l.check(x[0], x[1], x[2], x[3]);
    }
    // uniform angles of a few turns, the common case; these lanes also against the long double
    // reference directly (sinl / cosl), within sin_cos's bound
    ld worst = 0;
    for (int i = 0; i < n; ++i) {
        const float a = static_cast<float>(r.uniform(-20, 20)), b = static_cast<float>(r.uniform(-20, 20));
        const float c = static_cast<float>(r.uniform(-20, 20)), d = static_cast<float>(r.uniform(-20, 20));
        l.check(a, b, c, d);
        const float x[4] = {a, b, c, d};
        const xform::detail::sin_cos_quad<float> q = xform::detail::sin_cos4(a, b, c, d);
        for (int k = 0; k < 4; ++k) {
            ld rs = 0, rc = 0;
            xt::trig::reference(x[k], rs, rc);
            worst = std::max({worst, xt::trig::ulp_error(q.s[k], rs), xt::trig::ulp_error(q.c[k], rc)});
        }
    }
    EXPECT_LE(worst, kUlp) << "sin_cos4 against sinl / cosl";
    // the floats nearest n pi/2 (the smallest reduced arguments), each in a different lane
    const long k_max = static_cast<long>(static_cast<ld>(sin_cos_fast_limit) / 1.570796326794896619231321691639751442L);
    for (long k = 1; k <= k_max; k += kLaneMultipleStride) {  // all on the fast path
        const float x = static_cast<float>(static_cast<ld>(k) * 1.570796326794896619231321691639751442L);
        l.check(x, std::nextafter(x, 0.0f), -std::nextafter(x, 2 * x), static_cast<float>(k % 4));
        l.check(-x, 0.5f, x, std::nextafter(x, 0.0f));
    }
    EXPECT_EQ(l.differing, 0u) << "of " << l.lanes << " lanes";
    std::printf("[measured] sin_cos4: %llu of %llu lanes differ from sin_cos (vector form: %d); uniform lanes within %.6Lf ulp of sinl / cosl\n",
                static_cast<unsigned long long>(l.differing), static_cast<unsigned long long>(l.lanes), XFORM_DETAIL_SIN_COS4_VECTOR, worst);
}

TEST(SinCos4, SpecialValuesInEveryLane) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const float tiny = std::numeric_limits<float>::denorm_min();
    const float above = std::nextafter(sin_cos_fast_limit, inf);
    const float specials[] = {0.0f, -0.0f, tiny, -tiny, std::numeric_limits<float>::min(), sin_cos_fast_limit,
                              -sin_cos_fast_limit, above, -above, 1e30f, std::numeric_limits<float>::max(), inf, -inf, nan, -nan};
    const float ordinary[] = {2.0f, -5.0f, 100.25f, -3.14159274f};  // quadrants 1, 3, 0, 2
    lanes_check l;
    for (const float sp : specials) {
        for (int lane = 0; lane < 4; ++lane) {
            float x[4] = {ordinary[0], ordinary[1], ordinary[2], ordinary[3]};
            x[lane] = sp;
            l.check(x[0], x[1], x[2], x[3]);
        }
        l.check(sp, sp, sp, sp);
    }
    EXPECT_EQ(l.differing, 0u) << "of " << l.lanes << " lanes";
    // the fallback keeps std's values: an infinity in one lane gives NaN there and the ordinary
    // lanes their own values
    const xform::detail::sin_cos_quad<float> q = xform::detail::sin_cos4(0.7f, inf, -0.0f, 2.0f);
    EXPECT_TRUE(std::isnan(q.s[1]) && std::isnan(q.c[1]));
    EXPECT_EQ(bits_of(q.s[2]), bits_of(-0.0f));
    EXPECT_EQ(q.c[2], 1.0f);
    EXPECT_EQ(q.s[0], sin_cos(0.7f).s);
}

TEST(SinCos4, VectorFormWhereDocumented) {
#if (defined(__x86_64__) || defined(__aarch64__)) && !defined(XFORM_NO_SIMD) && !defined(__FAST_MATH__) && \
    (defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 12))
    EXPECT_EQ(XFORM_DETAIL_SIN_COS4_VECTOR, 1) << "x86-64 and aarch64 with GCC 12+ or Clang take the vector form";
#endif
}

TEST(SinCos4, Sin4IsSinCosBitwise) {
    xt::rng r(53);
    std::uint64_t differing = 0;
    for (int i = 0; i < 100000; ++i) {
        float x[4];
        for (float& v : x) v = static_cast<float>(r.uniform(-50, 50));
        const xform::detail::sin_quad<float> q = xform::detail::sin4(x[0], x[1], x[2], x[3]);
        for (int k = 0; k < 4; ++k) differing += bits_of(q.s[k]) != bits_of(sin_cos(x[k]).s);
    }
    EXPECT_EQ(differing, 0u);
    const xform::detail::sin_quad<double> d = xform::detail::sin4(0.3, -2.0, 1e6, 7.25);
    EXPECT_EQ(d.s[0], std::sin(0.3));
    EXPECT_EQ(d.s[1], std::sin(-2.0));
    EXPECT_EQ(d.s[2], std::sin(1e6));
    EXPECT_EQ(d.s[3], std::sin(7.25));
}

TEST(SinCos4, LongDoubleIsStd) {
    const xform::detail::sin_cos_quad<ld> q = xform::detail::sin_cos4(0.3L, -2.0L, 0.0L, 1e6L);
    const ld x[4] = {0.3L, -2.0L, 0.0L, 1e6L};
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(q.s[i], std::sin(x[i]));
        EXPECT_EQ(q.c[i], std::cos(x[i]));
    }
}

TEST(SinCos4, DoubleIsStdBitwise) {
    const xform::detail::sin_cos_quad<double> q = xform::detail::sin_cos4(0.3, -2.0, 1e6, 7.25);
    const double x[4] = {0.3, -2.0, 1e6, 7.25};
    for (int i = 0; i < 4; ++i) {
        const double s = std::sin(x[i]), c = std::cos(x[i]);
        EXPECT_EQ(std::memcmp(&q.s[i], &s, sizeof s), 0) << x[i];
        EXPECT_EQ(std::memcmp(&q.c[i], &c, sizeof c), 0) << x[i];
    }
}

TEST(SinCos, DoubleIsStdBitwise) {
    xt::rng r(43);
    for (int i = 0; i < 1000; ++i) {
        const double x = static_cast<double>(r.uniform(-100, 100));
        const xform::detail::sin_cos_pair<double> p = sin_cos(x);
        const double s = std::sin(x), c = std::cos(x);
        EXPECT_EQ(std::memcmp(&p.s, &s, sizeof s), 0) << x;
        EXPECT_EQ(std::memcmp(&p.c, &c, sizeof c), 0) << x;
    }
}

TEST(SinCos, LongDoubleIsStdBitwise) {
    for (const ld x : {0.3L, -2.0L, 0.0L, 1e6L}) {
        EXPECT_EQ(sin_cos(x).s, std::sin(x));
        EXPECT_EQ(sin_cos(x).c, std::cos(x));
    }
}

} // namespace
