// The exhaustive sweep of the vectorized first-quadrant float arc tangent
// (include/xform/detail/atan2.hpp): atan2_q1_kernel(t, 1) and atan2_q1_kernel(1, t) for every
// float t in [0, 1] (2.13e9 evaluations, about a minute of CPU at -O2), against atan2l of the
// same floats (long double), at most 2 ulp. With den = 1 the division num / den of the
// unreduced branch is exact here: tests/test_batch_trig.cpp's random pairs (and its strided
// version of this sweep) cover the division's rounding. Labelled `sweep` (excluded from the
// default ctest run).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include <xform/detail/atan2.hpp>

#include "sincos_accuracy.hpp"

namespace {

using ld = long double;
using xt::trig::ulp_error;  // the float ulp at the reference's magnitude (sincos_accuracy.hpp)

TEST(SweepAtan2, EveryFloatRatioInBothOctants) {
    ld worst = 0;
    float at_y = 0, at_x = 0;
    std::uint32_t one;
    const float f1 = 1.0f;
    std::memcpy(&one, &f1, sizeof one);
    for (std::uint32_t b = 0; b <= one; ++b) {
        float t;
        std::memcpy(&t, &b, sizeof t);
        const ld lt = static_cast<ld>(t);
        const ld e0 = ulp_error(xform::detail::atan2_q1_kernel(t, 1.0f), std::atan2(lt, 1.0L));
        if (e0 > worst) worst = e0, at_y = t, at_x = 1.0f;
        if (t != 0.0f) {
            const ld e1 = ulp_error(xform::detail::atan2_q1_kernel(1.0f, t), std::atan2(1.0L, lt));
            if (e1 > worst) worst = e1, at_y = 1.0f, at_x = t;
        }
    }
    std::printf("[measured] atan2_q1_kernel over every float ratio of [0, 1], both octants: %.4Lf ulp at (%a, %a)\n", worst,
                static_cast<double>(at_y), static_cast<double>(at_x));
    EXPECT_LE(worst, 2.0L);
}

} // namespace
