// The exhaustive sweep of the vectorized float sine and cosine (include/xform/detail/sincos.hpp):
// every float of [-pi, pi] (2.16e9 of them, about 80 s of CPU at -O2) and every 7th float of the
// fast path's range [-8192, 8192], against long double references (tests/support/
// sincos_accuracy.hpp), at most 2 ulp; sin(-x) == -sin(x) and cos(-x) == cos(x) bitwise.
// Labelled `sweep` (excluded from the default ctest run); tests/test_batch_trig.cpp runs the
// strided version of both.
// The scalar detail::sin_cos (include/xform/detail/sin_cos.hpp) too: every float of [-pi, pi]
// and every 5th float of its fast path's range [-2^20, 2^20], at most 0.5001 ulp, symmetric bit
// for bit (tests/test_sin_cos.cpp runs a strided sweep and the floats nearest n pi/2).
#include <cstdio>
#include <cstring>

#include <xform/detail/sin_cos.hpp>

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

/// detail::sin_cos over every `stride`-th float bit pattern of [0, hi_bits] and its negative.
xt::trig::sweep_result scalar_sweep(std::uint32_t hi_bits, std::uint32_t stride) {
    xt::trig::sweep_result r;
    for (std::uint64_t b = 0; b <= hi_bits; b += stride) {
        const float x = xt::trig::from_bits(static_cast<std::uint32_t>(b));
        const xform::detail::sin_cos_pair<float> p = xform::detail::sin_cos(x), m = xform::detail::sin_cos(-x);
        xt::trig::ld rs, rc;
        xt::trig::reference(x, rs, rc);
        const xt::trig::ld es = xt::trig::ulp_error(p.s, rs), ec = xt::trig::ulp_error(p.c, rc);
        if (es > r.sin_ulp) r.sin_ulp = es, r.sin_at = x;
        if (ec > r.cos_ulp) r.cos_ulp = ec, r.cos_at = x;
        const float ns = -m.s;
        if (std::memcmp(&ns, &p.s, sizeof ns) != 0 || std::memcmp(&m.c, &p.c, sizeof ns) != 0) ++r.asymmetric;
        r.count += 2;
    }
    return r;
}

void report_scalar(const char* what, const xt::trig::sweep_result& r) {
    std::printf("[measured] sin_cos<float>, %s (%llu floats): sin %.6Lf ulp at %a, cos %.6Lf ulp at %a\n", what,
                static_cast<unsigned long long>(r.count), r.sin_ulp, static_cast<double>(r.sin_at), r.cos_ulp,
                static_cast<double>(r.cos_at));
    EXPECT_LE(r.sin_ulp, 0.5001L) << "at " << r.sin_at;
    EXPECT_LE(r.cos_ulp, 0.5001L) << "at " << r.cos_at;
    EXPECT_EQ(r.asymmetric, 0u);
}

TEST(SweepSinCos, ScalarEveryFloatOfMinusPiToPi) { report_scalar("every float of [-pi, pi]", scalar_sweep(xt::trig::kPiBits, 1)); }

TEST(SweepSinCos, ScalarEvery5thFloatOfTheFastRange) {
    report_scalar("every 5th float of [-2^20, 2^20]", scalar_sweep(0x49800000u, 5));
}

} // namespace
