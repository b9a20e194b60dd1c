// detail::atan2_by_atan (include/xform/detail/atan2.hpp): the arc tangent of two arguments that
// the scalar rotation functions call instead of std::atan2 (for float: the octant reduced without
// branches, a polynomial arc tangent of the ratio evaluated in double, rounded once to float).
// What is proved:
//  - accuracy: float within 0.501 ulp (measured and printed, beside glibc's atan2f on the same
//    inputs) of atan2l of the same inputs, in every quadrant and octant: a strided sweep of every
//    float ratio in [0, 1] placed in all eight octants, seeded random pairs over 2^-60 .. 2^60 in
//    magnitude with random signs, and the octant borders (|y| == |x| and its neighbours);
//  - the special values are std::atan2's, bit for bit (C Annex F): +-0 against +-0 and +-x,
//    +-y against +-0, the four infinities and their mixtures with finite values, NaN in either
//    argument; subnormal and extreme finite ratios (the quotient underflows) within the bound
//    (not bitwise: glibc's atan2f(-FLT_MAX, -FLT_TRUE_MIN) is -pi/2 rounded toward zero, 1 ulp
//    from the nearest float, which this function returns);
//  - double and long double are std::atan2 itself, bit for bit.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include <xform/detail/atan2.hpp>

#include "sincos_accuracy.hpp"
#include "xform_test.hpp"

namespace {

using ld = long double;
using xform::detail::atan2_by_atan;

#if defined(XT_SANITIZED)
constexpr std::uint32_t kStride = 99991;
constexpr int kRandom = 20000;
#else
constexpr std::uint32_t kStride = 1009;
constexpr int kRandom = 400000;
#endif

// The bound asserted, in ulp of the float result: its one rounding (1/2), the polynomial's
// relative error (3.6e-12, 6e-5 ulp) and the double evaluation's roundings (the quotient, the
// polynomial, the sums with pi/4, pi/2 or pi: each about 2^-53, 2^-29 ulp), with room for the
// long double reference's own rounding: 0.501. A polynomial coefficient off by 1e-9 fails it.
constexpr ld kUlp = 0.501L;

struct worst_case {
    ld err = 0, std_err = 0;  // this function's worst, and std::atan2's on the same inputs
    float y = 0, x = 0;
    void check(float yv, float xv) {
        const ld ref = std::atan2(static_cast<ld>(yv), static_cast<ld>(xv));
        const ld e = xt::trig::ulp_error(atan2_by_atan(yv, xv), ref);
        if (!(e <= err)) err = e, y = yv, x = xv;
        std_err = std::max(std_err, xt::trig::ulp_error(std::atan2(yv, xv), ref));
    }
    /// (y, x) in all eight octants: the two orders and the four sign combinations.
    void check_octants(float a, float b) {
        for (const float sy : {1.0f, -1.0f})
            for (const float sx : {1.0f, -1.0f}) check(sy * a, sx * b), check(sy * b, sx * a);
    }
};

void bitwise_as_std(float y, float x) {
    const float got = atan2_by_atan(y, x), want = std::atan2(y, x);
    if (std::isnan(want)) {
        EXPECT_TRUE(std::isnan(got)) << "atan2(" << y << ", " << x << ") = " << got;
        return;
    }
    EXPECT_TRUE(std::memcmp(&got, &want, sizeof got) == 0)
        << "atan2(" << y << ", " << x << "): " << got << " (signbit " << std::signbit(got) << ") against std " << want
        << " (signbit " << std::signbit(want) << ")";
}

void special_values() {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const float tiny = std::numeric_limits<float>::denorm_min(), big = std::numeric_limits<float>::max();
    const std::vector<float> special = {0.0f, -0.0f, inf, -inf, nan, -nan};
    const std::vector<float> finite = {1.0f, -1.0f, 2.5f, -3.0f, tiny, -tiny, big, -big};
    for (const float y : special) {
        for (const float x : special) bitwise_as_std(y, x);
        for (const float x : finite) bitwise_as_std(y, x), bitwise_as_std(x, y);
    }
}

/// Every kStride-th float ratio t in [0, 1] as (t, 1) in each octant, and its neighbour, plus the
/// octant borders and seeded random pairs.
worst_case sweep() {
    worst_case w;
    for (std::uint32_t b = 0; b <= 0x3f800000u; b += kStride) {
        float t;
        std::memcpy(&t, &b, sizeof t);
        w.check_octants(t, 1.0f);
        w.check_octants(std::nextafter(t, 1.0f), 1.0f);
    }
    for (const float t : {1.0f, std::nextafter(1.0f, 0.0f), std::nextafter(1.0f, 2.0f), 0.5f, 1e-30f, 3e-39f})
        w.check_octants(t, 1.0f), w.check_octants(t * 1e20f, 1e20f);
    xt::rng r(41);
    for (int i = 0; i < kRandom; ++i) {
        const float a = static_cast<float>(std::exp2(r.uniform(-60, 60))), b = static_cast<float>(std::exp2(r.uniform(-60, 60)));
        w.check(r.uniform() < 0.5L ? a : -a, r.uniform() < 0.5L ? b : -b);
    }
    return w;
}

TEST(Atan2ByAtan, FloatIsRoundedOnce) {
    const worst_case w = sweep();
    EXPECT_LE(w.err, kUlp) << "at (" << w.y << ", " << w.x << ")";
    std::printf("[measured] atan2_by_atan<float>: %.3Lf ulp worst (at y = %a, x = %a); std::atan2 %.3Lf\n", w.err,
                static_cast<double>(w.y), static_cast<double>(w.x), w.std_err);
}

TEST(Atan2ByAtan, DoubleIsStdBitwise) {
    xt::rng r(42);
    for (int i = 0; i < 1000; ++i) {
        const double y = static_cast<double>(r.uniform(-2, 2)), x = static_cast<double>(r.uniform(-2, 2));
        const double got = atan2_by_atan(y, x), want = std::atan2(y, x);
        EXPECT_EQ(std::memcmp(&got, &want, sizeof got), 0) << y << " " << x;
    }
}

TEST(Atan2ByAtan, SpecialValuesAreStdBitwise) {
    special_values();
    // the exact octant results: atan2(y, y) is pi/4 rounded, in each quadrant
    EXPECT_EQ(atan2_by_atan(2.0f, 2.0f), static_cast<float>(xt::rng::pi() / 4));
    EXPECT_EQ(atan2_by_atan(-2.0f, -2.0f), static_cast<float>(-3 * xt::rng::pi() / 4));
    EXPECT_EQ(atan2_by_atan(1.0f, 0.0f), static_cast<float>(xt::rng::pi() / 2));
    EXPECT_EQ(atan2_by_atan(0.0f, -1.0f), static_cast<float>(xt::rng::pi()));
    EXPECT_EQ(atan2_by_atan(-0.0f, -1.0f), static_cast<float>(-xt::rng::pi()));
}

TEST(Atan2ByAtan, ExtremeRatios) {
    // the quotient underflows (to a subnormal or to zero) or the inputs are subnormal: the result
    // is still within the bound (or exact: 0, pi/2, pi)
    worst_case wf;
    const float fmin = std::numeric_limits<float>::denorm_min(), fmax = std::numeric_limits<float>::max();
    for (const float a : {fmin, 3 * fmin, 1e-38f, 1e-20f, 1.0f})
        for (const float b : {fmin, 7 * fmin, 1e-30f, 1.0f, 1e30f, fmax}) wf.check_octants(a, b);
    EXPECT_LE(wf.err, kUlp) << "at (" << wf.y << ", " << wf.x << ")";
}

TEST(Atan2ByAtan, LongDoubleIsStdBitwise) {
    for (const ld y : {0.3L, -2.0L, 0.0L})
        for (const ld x : {1.0L, -0.7L, -0.0L}) EXPECT_EQ(atan2_by_atan(y, x), std::atan2(y, x));
}

} // namespace
