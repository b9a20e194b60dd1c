// The exhaustive sweep of the vectorized float sine and cosine (include/xform/detail/sincos.hpp):
// every float of [-pi, pi] (2.16e9 of them, about 80 s of CPU at -O2) and every 7th float of the
// fast path's range [-8192, 8192], against long double references (tests/support/
// sincos_accuracy.hpp), at most 2 ulp; sin(-x) == -sin(x) and cos(-x) == cos(x) bitwise.
// Labelled `sweep` (excluded from the default ctest run); tests/test_batch_trig.cpp runs the
// strided version of both.
#include <cstdio>

#include <gtest/gtest.h>

#include "sincos_accuracy.hpp"

namespace {

void report(const char* what, const xt::trig::sweep_result& r) {
    std::printf("[measured] sincos, %s (%llu floats): sin %.4Lf ulp at %.9g, cos %.4Lf ulp at %.9g\n", what,
                static_cast<unsigned long long>(r.count), r.sin_ulp, static_cast<double>(r.sin_at), r.cos_ulp,
                static_cast<double>(r.cos_at));
    EXPECT_LE(r.sin_ulp, 2.0L) << "at " << r.sin_at;
    EXPECT_LE(r.cos_ulp, 2.0L) << "at " << r.cos_at;
    EXPECT_EQ(r.asymmetric, 0u);
}

TEST(SweepSincos, EveryFloatOfMinusPiToPi) { report("every float of [-pi, pi]", xt::trig::sweep(0, xt::trig::kPiBits, 1)); }

TEST(SweepSincos, Every7thFloatOfTheFastRange) {
    report("every 7th float of [-8192, 8192]", xt::trig::sweep(0, xt::trig::kLimitBits, 7));
}

} // namespace
