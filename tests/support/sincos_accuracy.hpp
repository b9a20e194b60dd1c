// Test support for include/xform/detail/sincos.hpp (and detail/sin_cos.hpp through sweep_with):
// the error of a float sine and cosine in ulp, over a range of float bit patterns, against long
// double references of the float input. Shared by tests/test_batch_trig.cpp (exhaustive on [-pi, pi] at -O2, strided under the
// sanitizers) and tests/sweep_sincos.cpp (exhaustive everywhere).
//
// Reference: sinl / cosl of the float input for |x| >= 2^-12; below that, the Taylor series to
// x^9 / x^8 in long double (truncation below 2^-90 relative, far under float's 2^-24: the same
// values as sinl / cosl to long double rounding, which the test checks on a sample), because
// 90% of the floats of [-pi, pi] lie there and the libm calls would take a minute.
// ulp: the spacing of floats at the reference's magnitude, 2^(e - 24) for the reference in
// [2^(e-1), 2^e), at least 2^-149 (denormals).
#ifndef XFORM_TEST_SINCOS_ACCURACY_HPP
#define XFORM_TEST_SINCOS_ACCURACY_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include <xform/detail/sincos.hpp>

namespace xt::trig {

using ld = long double;

inline float from_bits(std::uint32_t u) {
    float x;
    std::memcpy(&x, &u, sizeof x);
    return x;
}

/// The float ulp at the magnitude of `ref`.
inline ld ulp_of(ld ref) {
    int e = 0;
    (void)std::frexp(ref, &e);
    return std::ldexp(1.0L, e - 24 < -149 ? -149 : e - 24);
}
inline ld ulp_error(float got, ld ref) {
    if (std::isnan(got) || std::isnan(ref)) return std::isnan(got) && std::isnan(ref) ? 0.0L : 1e30L;
    return std::fabs(static_cast<ld>(got) - ref) / ulp_of(ref);
}

inline constexpr ld kTaylorBelow = 0x1p-12L;
inline void reference(float xf, ld& s, ld& c) {
    const ld x = static_cast<ld>(xf);
    if (std::fabs(x) >= kTaylorBelow) {
        s = std::sin(x);
        c = std::cos(x);
        return;
    }
    const ld z = x * x;
    s = x + x * z * (-1.0L / 6 + z * (1.0L / 120 + z * (-1.0L / 5040 + z * (1.0L / 362880))));
    c = 1 + z * (-0.5L + z * (1.0L / 24 + z * (-1.0L / 720 + z * (1.0L / 40320))));
}

struct sweep_result {
    ld sin_ulp = 0, cos_ulp = 0;
    float sin_at = 0, cos_at = 0;
    std::uint64_t count = 0;
    std::uint64_t asymmetric = 0;  ///< x where sin(-x) != -sin(x) or cos(-x) != cos(x) bitwise
};

/// Every `stride`-th float bit pattern in [lo_bits, hi_bits] (positive floats), and its negative,
/// through fill(x, s, c, n), which writes the sines and cosines of x[0..n) to s and c.
template <class Fill>
sweep_result sweep_with(std::uint32_t lo_bits, std::uint32_t hi_bits, std::uint32_t stride, Fill fill) {
    constexpr std::size_t B = 4096;
    std::vector<float> x(2 * B), s(2 * B), c(2 * B);
    sweep_result r;
    for (std::uint64_t b = lo_bits; b <= hi_bits;) {
        std::size_t n = 0;
        for (; n < B && b <= hi_bits; ++n, b += stride) {
            x[n] = from_bits(static_cast<std::uint32_t>(b));
            x[B + n] = -x[n];
        }
        fill(x.data(), s.data(), c.data(), n);
        fill(x.data() + B, s.data() + B, c.data() + B, n);
        for (std::size_t i = 0; i < n; ++i) {
            ld rs, rc;
            reference(x[i], rs, rc);
            const ld es = ulp_error(s[i], rs), ec = ulp_error(c[i], rc);
            if (es > r.sin_ulp) r.sin_ulp = es, r.sin_at = x[i];
            if (ec > r.cos_ulp) r.cos_ulp = ec, r.cos_at = x[i];
            std::uint32_t a, bneg, ca, cb;
            const float ns = -s[B + i];
            std::memcpy(&a, &s[i], 4);
            std::memcpy(&bneg, &ns, 4);
            std::memcpy(&ca, &c[i], 4);
            std::memcpy(&cb, &c[B + i], 4);
            if (a != bneg || ca != cb) ++r.asymmetric;
        }
        r.count += 2 * n;
    }
    return r;
}

/// sweep_with through the vectorized kernel (detail/sincos.hpp).
inline sweep_result sweep(std::uint32_t lo_bits, std::uint32_t hi_bits, std::uint32_t stride) {
    return sweep_with(lo_bits, hi_bits, stride, [](const float* x, float* s, float* c, std::size_t n) {
        xform::detail::sincos_n(x, s, c, n);
    });
}

/// Float bit patterns of pi (the float just above pi: every float of [0, pi] is below it) and
/// of the fast path's limit 8192.
inline constexpr std::uint32_t kPiBits = 0x40490FDBu;
inline constexpr std::uint32_t kLimitBits = 0x46000000u;

} // namespace xt::trig

#endif // XFORM_TEST_SINCOS_ACCURACY_HPP
