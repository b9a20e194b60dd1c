// Conformance: xform::detail::limits (the host-and-device limits the headers use instead of
// std::numeric_limits, whose member functions nvcc refuses in device code) equals
// std::numeric_limits bit for bit, is constexpr, and the NaN it gives is a quiet NaN.
#include <cstdint>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>
#include <xform/vec.hpp>

namespace {

template <class T>
using L = xform::detail::limits<T>;
template <class T>
using S = std::numeric_limits<T>;

static_assert(L<float>::epsilon() == S<float>::epsilon() && L<double>::epsilon() == S<double>::epsilon());
static_assert(L<float>::min() == S<float>::min() && L<double>::min() == S<double>::min());
static_assert(L<float>::max() == S<float>::max() && L<double>::max() == S<double>::max());
static_assert(L<float>::infinity() == S<float>::infinity() && L<double>::infinity() == S<double>::infinity());
static_assert(L<float>::quiet_NaN() != L<float>::quiet_NaN() && L<double>::quiet_NaN() != L<double>::quiet_NaN());

std::uint32_t bits(float x) {
    std::uint32_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}
std::uint64_t bits(double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

TEST(Limits, FloatBitsEqualNumericLimits) {
    EXPECT_EQ(bits(L<float>::epsilon()), bits(S<float>::epsilon()));
    EXPECT_EQ(bits(L<float>::min()), bits(S<float>::min()));
    EXPECT_EQ(bits(L<float>::max()), bits(S<float>::max()));
    EXPECT_EQ(bits(L<float>::infinity()), bits(S<float>::infinity()));
    EXPECT_EQ(bits(L<float>::quiet_NaN()), bits(S<float>::quiet_NaN()));
    EXPECT_NE(bits(L<float>::quiet_NaN()) & 0x00400000u, 0u);  // the quiet bit
}

TEST(Limits, DoubleBitsEqualNumericLimits) {
    EXPECT_EQ(bits(L<double>::epsilon()), bits(S<double>::epsilon()));
    EXPECT_EQ(bits(L<double>::min()), bits(S<double>::min()));
    EXPECT_EQ(bits(L<double>::max()), bits(S<double>::max()));
    EXPECT_EQ(bits(L<double>::infinity()), bits(S<double>::infinity()));
    EXPECT_EQ(bits(L<double>::quiet_NaN()), bits(S<double>::quiet_NaN()));
    EXPECT_NE(bits(L<double>::quiet_NaN()) & 0x0008000000000000ull, 0u);  // the quiet bit
}

} // namespace
