// The exhaustive sweep of the vectorized float sine and cosine (include/xform/detail/sincos.hpp):
// every float of [-pi, pi] (2.16e9 of them, about 80 s of CPU at -O2) and every 7th float of the
// fast path's range [-8192, 8192], against long double references (tests/support/
// sincos_accuracy.hpp), at most 2 ulp; sin(-x) == -sin(x) and cos(-x) == cos(x) bitwise.
// Labelled `sweep` (excluded from the default ctest run); tests/test_batch_trig.cpp runs the
// strided version of both.
// The scalar detail::sin_cos (include/xform/detail/sin_cos.hpp) too: every float of [-pi, pi]
// and every 5th float of its fast path's range [-2^20, 2^20], at most 0.5001 ulp, symmetric bit
// for bit (tests/test_sin_cos.cpp runs a strided sweep and the floats nearest n pi/2).
#include <cstddef>
#include <cstdio>

#include <xform/detail/sin_cos.hpp>

#include <gtest/gtest.h>

#include "sincos_accuracy.hpp"

namespace {

/// Prints the sweep's worst errors and asserts them within `bound` ulp, and the symmetry.
void report(const char* kernel, const char* what, const xt::trig::sweep_result& r, xt::trig::ld bound) {
    std::printf("[measured] %s, %s (%llu floats): sin %.6Lf ulp at %.9g, cos %.6Lf ulp at %.9g\n", kernel, what,
                static_cast<unsigned long long>(r.count), r.sin_ulp, static_cast<double>(r.sin_at), r.cos_ulp,
                static_cast<double>(r.cos_at));
    EXPECT_LE(r.sin_ulp, bound) << "at " << r.sin_at;
    EXPECT_LE(r.cos_ulp, bound) << "at " << r.cos_at;
    EXPECT_EQ(r.asymmetric, 0u);
}

void report_batch(const char* what, const xt::trig::sweep_result& r) { report("sincos", what, r, 2.0L); }

TEST(SweepSincos, EveryFloatOfMinusPiToPi) { report_batch("every float of [-pi, pi]", xt::trig::sweep(0, xt::trig::kPiBits, 1)); }

TEST(SweepSincos, Every7thFloatOfTheFastRange) {
    report_batch("every 7th float of [-8192, 8192]", xt::trig::sweep(0, xt::trig::kLimitBits, 7));
}

/// detail::sin_cos over every `stride`-th float bit pattern of [0, hi_bits] and its negative.
xt::trig::sweep_result scalar_sweep(std::uint32_t hi_bits, std::uint32_t stride) {
    return xt::trig::sweep_with(0, hi_bits, stride, [](const float* x, float* s, float* c, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
            const xform::detail::sin_cos_pair<float> p = xform::detail::sin_cos(x[i]);
            s[i] = p.s;
            c[i] = p.c;
        }
    });
}

void report_scalar(const char* what, const xt::trig::sweep_result& r) { report("sin_cos<float>", what, r, 0.5001L); }

TEST(SweepSinCos, ScalarEveryFloatOfMinusPiToPi) { report_scalar("every float of [-pi, pi]", scalar_sweep(xt::trig::kPiBits, 1)); }

TEST(SweepSinCos, ScalarEvery5thFloatOfTheFastRange) {
    report_scalar("every 5th float of [-2^20, 2^20]", scalar_sweep(0x49800000u, 5));
}

} // namespace
