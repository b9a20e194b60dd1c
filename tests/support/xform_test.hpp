// Test support umbrella: xform, GLM, the bridge, references, generators.
#ifndef XFORM_TEST_HPP
#define XFORM_TEST_HPP

#include <gtest/gtest.h>

#include <xform/xform.hpp>
#include <xform/glm.hpp>

#include "generators.hpp"
#include "reference.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

// XT_SANITIZED: defined to 1 in a build with AddressSanitizer (GCC or Clang) or Clang's
// UndefinedBehaviorSanitizer, where the long accuracy sweeps take a coarser stride (GCC defines no
// macro for UBSan: its builds keep the full sweeps).
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define XT_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) && !defined(XT_SANITIZED)
#define XT_SANITIZED 1
#endif

namespace xt {

/// True where the compiler may contract `a * b + c` into a fused multiply-add: the target has
/// FMA (-mfma, -march=x86-64-v3 and later, most ARM64 targets), where GCC contracts by default
/// (-ffp-contract=fast) and Clang within an expression (on), and more across inlined calls at
/// -O3 or with -ffp-contract=fast. Where it is true, the same expression evaluated at two call
/// sites may be contracted differently and its results differ in the last bits; where it is
/// false no fusion is possible and such identities are exact (bitwise).
#if defined(__FMA__) || defined(__FP_FAST_FMA) || defined(__FP_FAST_FMAF)
inline constexpr bool kMayFuse = true;
#else
inline constexpr bool kMayFuse = false;
#endif

namespace fma_detail {

// The components of a scalar, vector, matrix (column-major), quaternion (x, y, z, w) or box (lo
// then hi), as long double, for comparing them one by one.
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
std::array<long double, 1> components(T x) {
    return {static_cast<long double>(x)};
}
template <class V, std::enable_if_t<xform::is_vec_v<V>, int> = 0>
std::array<long double, static_cast<std::size_t>(V::size)> components(const V& v) {
    std::array<long double, static_cast<std::size_t>(V::size)> r{};
    for (int i = 0; i < V::size; ++i) r[static_cast<std::size_t>(i)] = static_cast<long double>(v[i]);
    return r;
}
template <class M, int N = M::size, class C = typename M::col_type, std::enable_if_t<xform::is_vec_v<C> && C::size == N, int> = 0>
std::array<long double, static_cast<std::size_t>(N * N)> components(const M& m) {
    std::array<long double, static_cast<std::size_t>(N * N)> r{};
    for (int c = 0; c < N; ++c)
        for (int i = 0; i < N; ++i) r[static_cast<std::size_t>(c * N + i)] = static_cast<long double>(m[c][i]);
    return r;
}
template <class T>
std::array<long double, 4> components(const xform::quat<T>& q) {
    return components(q.xyzw());
}
template <class B, int D = B::dim, class V = typename B::vec_type>
std::array<long double, static_cast<std::size_t>(2 * D)> components(const B& b) {
    std::array<long double, static_cast<std::size_t>(2 * D)> r{};
    for (int i = 0; i < D; ++i) {
        r[static_cast<std::size_t>(i)] = static_cast<long double>(b.lo[i]);
        r[static_cast<std::size_t>(D + i)] = static_cast<long double>(b.hi[i]);
    }
    return r;
}
template <std::size_t N>
const std::array<long double, N>& components(const std::array<long double, N>& a) {
    return a;
}

template <std::size_t N>
std::string show(const std::array<long double, N>& a, int digits) {
    std::ostringstream os;
    os.precision(digits);
    os << '(';
    for (std::size_t i = 0; i < N; ++i) os << (i ? ", " : "") << a[i];
    os << ')';
    return os.str();
}

} // namespace fma_detail

/// The tolerance of a cross-call-site identity: 0 where the compiler cannot fuse, else
/// `bound_eps` eps of T times `scale` (see XT_EXPECT_EQ_UP_TO_FMA).
template <class T>
constexpr long double fma_tol(long double bound_eps, long double scale) {
    return kMayFuse ? bound_eps * static_cast<long double>(std::numeric_limits<T>::epsilon()) * scale : 0.0L;
}

/// `a` and `b` evaluate the same expression at two call sites. Where the compiler cannot fuse
/// (!kMayFuse) they must be equal (`a == b`, as EXPECT_EQ). Where it can, each site may be
/// contracted differently: every component must be equal or within `bound_eps` eps of T times
/// its scale, where `scale` is a number (every component) or per component (a value of a's type,
/// or a std::array<long double, N> in the order of fma_detail::components), the magnitude of
/// the terms summed. Derive `bound_eps` from the operation: the fused products skip their
/// roundings (eps/2 of the scale in all), and each rounding after them, the result's included,
/// may then land on the other neighbour (1 eps of the scale each), so a sum that fuses before
/// r roundings is within 1/2 + r eps; state the bound a little above the worst case measured
/// with one side fully contracted and the other not. NaN in either fails.
template <class T, class A, class S, class B>
::testing::AssertionResult eq_up_to_fma(const char* a_expr, const char* b_expr, const A& a, const A& b, const S& scale,
                                        B bound) {
    const long double bound_eps = static_cast<long double>(bound);
    constexpr int digits = std::numeric_limits<T>::max_digits10;
    const auto ca = fma_detail::components(a), cb = fma_detail::components(b);
    if (!kMayFuse) {
        if (a == b) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << a_expr << " != " << b_expr << " (no FMA on this target: must be exact)\n  "
                                             << fma_detail::show(ca, digits) << "\n  " << fma_detail::show(cb, digits);
    }
    constexpr std::size_t n = std::tuple_size<std::decay_t<decltype(ca)>>::value;
    std::array<long double, n> s{};
    if constexpr (std::is_arithmetic_v<S>) {
        s.fill(static_cast<long double>(scale));
    } else {
        const auto cs = fma_detail::components(scale);
        static_assert(std::tuple_size<std::decay_t<decltype(cs)>>::value == n, "one scale per component");
        for (std::size_t i = 0; i < n; ++i) s[i] = std::fabs(cs[i]);
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (ca[i] == cb[i]) continue;  // infinities included
        const long double d = std::fabs(ca[i] - cb[i]), tol = fma_tol<T>(bound_eps, s[i]);
        if (!(d <= tol))
            return ::testing::AssertionFailure()
                   << a_expr << " and " << b_expr << " differ by " << d / (static_cast<long double>(std::numeric_limits<T>::epsilon()) * s[i])
                   << " eps of the scale " << s[i] << " in component " << i << " (at most " << bound_eps
                   << " allowed under FMA contraction)\n  " << fma_detail::show(ca, digits) << "\n  " << fma_detail::show(cb, digits);
    }
    return ::testing::AssertionSuccess();
}

/// Calls f(a...) through one out-of-line call site: every call of one instantiation runs the
/// same machine code, however the compiler contracts it. For an identity between two calls of
/// the same function on inputs that agree wherever it reads them (angle(q) == angle(-q), "the
/// last row is not read"), which then stays exact (EXPECT_EQ) on FMA targets too.
#if defined(__GNUC__) && !defined(__clang__)
#define XT_ONE_SITE __attribute__((noipa))  // noinline, noclone, and no IPA across it
#elif defined(__clang__)
#define XT_ONE_SITE __attribute__((noinline))
#elif defined(_MSC_VER)
#define XT_ONE_SITE __declspec(noinline)
#else
#define XT_ONE_SITE
#endif
template <class F, class... A>
XT_ONE_SITE auto at_one_site(F f, const A&... a) {
    return f(a...);
}

} // namespace xt

/// Expects the cross-call-site identity a == b: bitwise where the compiler cannot fuse, within
/// `bound_eps` eps of T times `scale` per component where it may contract either site into
/// fused multiply-adds (xt::kMayFuse). Streams a message like EXPECT_EQ.
#define XT_EXPECT_EQ_UP_TO_FMA(T, a, b, scale, bound_eps)                                                                  \
    EXPECT_TRUE(::xt::eq_up_to_fma<T>(#a, #b, (a), (b), (scale), (bound_eps)))

/// Expects `err` (long double, absolute) to be at most `bound` epsilons of T, printing both.
#define XT_EXPECT_EPS(T, err, bound)                                                               \
    EXPECT_LE(static_cast<long double>(err) / ::xt::eps<T>(), static_cast<long double>(bound))     \
        << #err " in eps of " << (sizeof(T) == 4 ? "float" : "double")

#endif // XFORM_TEST_HPP
