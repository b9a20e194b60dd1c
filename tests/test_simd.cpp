// The SIMD kernels (x86: include/xform/detail/simd*.hpp; aarch64: detail/simd_neon.hpp; the
// quaternion kernels of quat.hpp and rotation.hpp) against the scalar reference paths they
// replace at run time (detail::mul_scalar in mat.hpp, detail::inverse_scalar in inverse.hpp),
// called directly, and against long double references: seeded random inputs, then edge inputs
// (zeros, NaN, infinity, subnormals, singular matrices). Built at every level: where the level
// is scalar (XFORM_NO_SIMD, no SSE2) only the level name and the scalar paths are checked.
//
// Bitwise: the product kernels compute the scalar reference's sums in the same order, one
// product then fused multiply-adds where the target has FMA. Where no fusion is possible
// (xt::kMayFuse false: SSE2, SSE4) they must be bitwise equal; where it is, the scalar path may
// be contracted otherwise (Clang contracts only within one expression) and the bound is stated in
// eps of the summed magnitudes (XT_EXPECT_EQ_UP_TO_FMA). The count of differing results is
// printed; where a compiler is documented to contract the scalar path as the kernel fuses (GCC 12
// or Clang 16, optimizing: kDocumentedContraction), it is asserted to be 0.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

#include <xform/inverse.hpp>
#include <xform/mat.hpp>
#include <xform/rotation.hpp>

#include "ref4.hpp"
#include "reference.hpp"
#include "xform_test.hpp"

namespace {

using m4 = xform::mat4f;
using v4 = xform::vec4f;
using ld = long double;

[[maybe_unused]] constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
[[maybe_unused]] constexpr float kInf = std::numeric_limits<float>::infinity();
[[maybe_unused]] constexpr float kSub = std::numeric_limits<float>::denorm_min() * 1000;  // a subnormal

// Where a kernel is documented bitwise its scalar path under FMA, that is a fact about how GCC 12
// and Clang 16 contract the scalar code when optimizing; kDocumentedContraction says the build is
// one of those, so the tests assert the documented counts of differing results (0) there and only
// print them elsewhere (another compiler version, -O0). kClang tells the two apart.
#if defined(__clang__)
[[maybe_unused]] constexpr bool kClang = true;
#else
[[maybe_unused]] constexpr bool kClang = false;
#endif
// The quaternion kernels (product, rotation, to_mat3) are bitwise their scalar paths under Clang,
// which contracts the kernels' expressions as it contracts the scalar ones, and wherever nothing
// can fuse; under GCC's contraction they agree within the bounds each test states.
[[maybe_unused]] constexpr bool kQuatKernelsBitwise = kClang || !xt::kMayFuse;
#if defined(__OPTIMIZE__) && ((defined(__clang__) && __clang_major__ == 16) || (!defined(__clang__) && defined(__GNUC__) && __GNUC__ == 12))
[[maybe_unused]] constexpr bool kDocumentedContraction = true;
#else
[[maybe_unused]] constexpr bool kDocumentedContraction = false;
#endif

// The level the macros of config.hpp should select, spelled out independently.
const char* expected_level() {
#if defined(XFORM_NO_SIMD) || defined(__CUDACC__)
    return "scalar";
#elif defined(__AVX512F__) && defined(__AVX512VL__) && defined(__FMA__)
    return "avx512";
#elif defined(__AVX2__) && defined(__FMA__)
    return "avx2";
#elif defined(__SSE4_1__)
    return "sse4";
#elif defined(__SSE2__) || defined(_M_X64)
    return "sse2";
#elif defined(__ARM_NEON)
    return "neon";
#else
    return "scalar";
#endif
}

m4 random_m4(xt::rng& r, ld lo = -1, ld hi = 1) {
    m4 m(xform::uninit);
    for (int k = 0; k < 16; ++k) m.data()[k] = static_cast<float>(r.uniform(lo, hi));
    return m;
}
v4 random_v4(xt::rng& r) {
    return {static_cast<float>(r.uniform(-1, 1)), static_cast<float>(r.uniform(-1, 1)), static_cast<float>(r.uniform(-1, 1)),
            static_cast<float>(r.uniform(-1, 1))};
}

bool same_bits(const float* a, const float* b, int n) { return std::memcmp(a, b, sizeof(float) * static_cast<std::size_t>(n)) == 0; }

// The public function returns its kernel's result, bit for bit, on 1000 generated inputs. That
// shows the dispatch only on the inputs where the kernel and the scalar path differ, so their
// number is printed; where there are none (a kernel bitwise its scalar path under this
// compiler), KernelSelectionIsTheDocumentedOne asserts the selection macro instead.
template <class Gen, class Public, class Kernel, class Scalar>
void expect_public_returns_the_kernel(const char* name, Gen gen, Public pub, Kernel kernel, Scalar scalar) {
    int telling = 0;
    for (int i = 0; i < 1000; ++i) {
        const auto in = gen();
        const auto p = pub(in), k = kernel(in), sc = scalar(in);
        ASSERT_EQ(std::memcmp(&p, &k, sizeof p), 0) << name << ": the public function is not the kernel on input " << i;
        telling += std::memcmp(&k, &sc, sizeof k) != 0 ? 1 : 0;
    }
    std::printf("[measured] %s (%s) returns the kernel's result on 1000 inputs, %d of which tell it from the scalar path\n", name,
                xform::simd_level_name, telling);
}

#if XFORM_SIMD_KERNELS
// Per component: the magnitudes summed in (a * b)[j][i], sum_k |a[k][i] b[j][k]|.
m4 product_scale(const m4& a, const m4& b) {
    m4 s(xform::uninit);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            ld t = 0;
            for (int k = 0; k < 4; ++k) t += std::fabs(static_cast<ld>(a[k][i]) * static_cast<ld>(b[j][k]));
            s[j][i] = static_cast<float>(t);
        }
    return s;
}
v4 product_scale(const m4& a, const v4& v) {
    v4 s;
    for (int i = 0; i < 4; ++i) {
        ld t = 0;
        for (int k = 0; k < 4; ++k) t += std::fabs(static_cast<ld>(a[k][i]) * static_cast<ld>(v[k]));
        s[i] = static_cast<float>(t);
    }
    return s;
}

// Edge comparison of a kernel's result with the scalar path's, component by component: both NaN,
// or equal (infinities included), or, where fusion is possible, within bound_eps eps of the
// summed magnitude plus a few subnormal steps (a subnormal result is rounded absolutely).
::testing::AssertionResult edge_match(const float* simd, const float* scalar, const float* scale, int n, ld bound_eps) {
    for (int i = 0; i < n; ++i) {
        const float s = simd[i], r = scalar[i];
        if (std::isnan(s) && std::isnan(r)) continue;
        if (s == r) continue;
        const ld tol = static_cast<ld>(scale[i]) * bound_eps * xt::eps<float>() + 8 * static_cast<ld>(std::numeric_limits<float>::denorm_min());
        if (xt::kMayFuse && std::isfinite(s) && std::isfinite(r) && std::fabs(static_cast<ld>(s) - static_cast<ld>(r)) <= tol) continue;
        return ::testing::AssertionFailure() << "component " << i << ": simd " << s << ", scalar " << r;
    }
    return ::testing::AssertionSuccess();
}

// Matrices with special entries: every entry in turn NaN, +inf, -inf, 0, subnormal, in a random
// matrix; and the all-zero, all-subnormal and identity matrices.
template <class F>
void for_each_edge_matrix(xt::rng& r, F&& f) {
    const float specials[] = {kNan, kInf, -kInf, 0.0f, -0.0f, kSub, -kSub};
    for (float sp : specials)
        for (int k = 0; k < 16; ++k) {
            m4 m = random_m4(r);
            m.data()[k] = sp;
            f(m);
        }
    m4 sub(xform::uninit);
    for (int k = 0; k < 16; ++k) sub.data()[k] = (k % 2 ? -1.0f : 1.0f) * kSub;
    f(m4::zero());
    f(sub);
    f(m4::identity());
}

int count_nonfinite(const m4& m) {
    int n = 0;
    for (int k = 0; k < 16; ++k) n += std::isfinite(m.data()[k]) ? 0 : 1;
    return n;
}
int count_nan(const m4& m) {
    int n = 0;
    for (int k = 0; k < 16; ++k) n += std::isnan(m.data()[k]) ? 1 : 0;
    return n;
}

#endif // XFORM_SIMD_KERNELS

} // namespace

TEST(Simd, LevelNameIsTheOneTheTargetMacrosSelect) {
    EXPECT_EQ(std::string(xform::simd_level_name), std::string(expected_level()));
    std::printf("[measured] simd level: %s (XFORM_SIMD_LEVEL %d, x86 kernels %s, aarch64 kernels %s)\n", xform::simd_level_name,
                XFORM_SIMD_LEVEL, XFORM_SIMD_X86 ? "on" : "off", XFORM_SIMD_NEON ? "on" : "off");
#if defined(XFORM_NO_SIMD)
    EXPECT_EQ(XFORM_SIMD_LEVEL, 0);
    EXPECT_EQ(XFORM_SIMD_X86, 0);
    EXPECT_EQ(XFORM_SIMD_NEON, 0);
    EXPECT_EQ(XFORM_SIMD_KERNELS, 0);
#endif
}

// Which kernels run, spelled out from the compiler and target as the headers document it, so a
// change to the selection (or to the detection of __builtin_shufflevector, XFORM_VECTOR_SHUFFLE)
// fails here even where a kernel is bitwise its scalar path and no result could tell them apart.
TEST(Simd, KernelSelectionIsTheDocumentedOne) {
#if defined(__clang__)
    constexpr bool clang = true, shuffle = true;
#elif defined(__GNUC__)
    constexpr bool clang = false, shuffle = __GNUC__ >= 12;
#else
    constexpr bool clang = false, shuffle = false;
#endif
#if defined(XFORM_NO_SIMD) || defined(__CUDACC__)
    constexpr bool x86 = false, arm = false;
#elif defined(__aarch64__) && defined(__ARM_NEON)
    constexpr bool x86 = false, arm = true;
#elif (defined(__SSE2__) || defined(_M_X64)) && !defined(__ARM_NEON)
    constexpr bool x86 = true, arm = false;
#else
    constexpr bool x86 = false, arm = false;
#endif
    EXPECT_EQ(XFORM_VECTOR_SHUFFLE != 0, shuffle);
    EXPECT_EQ(XFORM_SIMD_X86 != 0, x86);
    EXPECT_EQ(XFORM_SIMD_NEON != 0, arm && shuffle);
    EXPECT_EQ(XFORM_SIMD_KERNELS != 0, x86 || (arm && shuffle));
    EXPECT_EQ(XFORM_SIMD_QUAT_PRODUCT != 0, (x86 && clang) || (arm && shuffle));
    EXPECT_EQ(XFORM_SIMD_QUAT_ROTATE != 0, x86 && shuffle);
    EXPECT_EQ(XFORM_SIMD_QUAT_TO_MAT3 != 0, x86 && shuffle);
#if XFORM_SIMD_KERNELS
    // mat4 * mat4: every x86 level but GCC's avx2 and avx512 (which vectorize the scalar product
    // better); on aarch64 Clang only.
    const bool gcc_wide = !clang && XFORM_SIMD_LEVEL >= 3;
    EXPECT_EQ(XFORM_SIMD_MAT4_PRODUCT != 0, x86 ? !gcc_wide : clang);
#endif
    std::printf("[measured] simd kernels (%s): mat4 product %s, quat product %s, rotate %s, quat -> mat3 %s\n",
                xform::simd_level_name,
#if XFORM_SIMD_KERNELS
                XFORM_SIMD_MAT4_PRODUCT ? "on" : "off",
#else
                "off",
#endif
                XFORM_SIMD_QUAT_PRODUCT ? "on" : "off", XFORM_SIMD_QUAT_ROTATE ? "on" : "off", XFORM_SIMD_QUAT_TO_MAT3 ? "on" : "off");
}

// Constant evaluation takes the scalar path (the public functions stay constexpr at every level).
TEST(Simd, ConstantEvaluationUsesTheScalarPath) {
    constexpr m4 a = m4::from_rows({1, 2, 0, 1}, {0, 1, 0, 2}, {0, 0, 2, 3}, {0, 0, 0, 1});
    constexpr m4 b = m4::diagonal({2, 4, 8, 1});
    constexpr m4 p = a * b;
    static_assert(p[1].x == 8.0f && p[2].z == 16.0f && p[3].w == 1.0f, "constexpr mat4 product");
    constexpr v4 v = a * v4(1, 1, 1, 1);
    static_assert(v.x == 4.0f && v.y == 3.0f && v.z == 5.0f && v.w == 1.0f, "constexpr mat4 * vec4");
    constexpr m4 bi = xform::inverse(b);
    static_assert(bi[0].x == 0.5f && bi[1].y == 0.25f && bi[2].z == 0.125f && bi[3].w == 1.0f, "constexpr mat4 inverse");
    EXPECT_EQ(p, xform::detail::mul_scalar(a, b));
    EXPECT_EQ(bi, xform::detail::inverse_scalar(b));
}

#if !XFORM_SIMD_KERNELS

// Without x86 kernels the public functions are the scalar paths, bit for bit.
TEST(Simd, PublicFunctionsAreTheScalarPathsWithoutKernels) {
    xt::rng r(1);
    for (int i = 0; i < 100; ++i) {
        const m4 a = random_m4(r), b = random_m4(r);
        const v4 v = random_v4(r);
        const m4 p = a * b, ps = xform::detail::mul_scalar(a, b);
        const v4 q = a * v, qs = xform::detail::mul_scalar(a, v);
        const m4 x = xform::inverse(a), xs = xform::detail::inverse_scalar(a);
        EXPECT_TRUE(same_bits(p.data(), ps.data(), 16));
        EXPECT_TRUE(same_bits(q.data(), qs.data(), 4));
        EXPECT_TRUE(same_bits(x.data(), xs.data(), 16));
    }
}

#else

// The public functions take the kernels at run time.
TEST(Simd, PublicFunctionsCallTheKernelsAtRunTime) {
    xt::rng r(1);
    using mv = std::pair<m4, v4>;
    // mat4 * mat4 takes the kernel where it pays (XFORM_SIMD_MAT4_PRODUCT: not with GCC at avx2
    // and avx512, or on aarch64, where GCC vectorizes the scalar product better).
#if XFORM_SIMD_MAT4_PRODUCT
    using mm = std::pair<m4, m4>;
    expect_public_returns_the_kernel(
        "mat4 * mat4", [&] { return mm(random_m4(r), random_m4(r)); }, [](const mm& x) { return x.first * x.second; },
        [](const mm& x) { return xform::detail::mul_simd(x.first, x.second); },
        [](const mm& x) { return xform::detail::mul_scalar(x.first, x.second); });
#else
    for (int i = 0; i < 100; ++i) {
        const m4 a = random_m4(r), b = random_m4(r), p = a * b, ps = xform::detail::mul_scalar(a, b);
        EXPECT_TRUE(same_bits(p.data(), ps.data(), 16));
    }
#endif
    expect_public_returns_the_kernel(
        "mat4 * vec4", [&] { return mv(random_m4(r), random_v4(r)); }, [](const mv& x) { return x.first * x.second; },
        [](const mv& x) { return xform::detail::mul_simd(x.first, x.second); },
        [](const mv& x) { return xform::detail::mul_scalar(x.first, x.second); });
    expect_public_returns_the_kernel(
        "inverse(mat4)", [&] { return random_m4(r); }, [](const m4& x) { return xform::inverse(x); },
        [](const m4& x) { return xform::detail::inverse_simd(x); }, [](const m4& x) { return xform::detail::inverse_scalar(x); });
}

// The product is within 2 eps of sum_k |a_ik b_kj| of the exact one (4 terms: 3 roundings after
// an exact or once-rounded product, 1/2 + 3/2 eps), and equal to the scalar reference up to FMA.
TEST(Simd, Mat4ProductMatchesTheScalarReference) {
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(2);
    int differing = 0;
    ld worst_ref = 0;
    for (int i = 0; i < 20000; ++i) {
        const ld lo = i % 4 == 0 ? -1000 : -1, hi = -lo;
        const m4 a = random_m4(r, lo, hi), b = random_m4(r, lo, hi);
        const m4 s = xform::detail::mul_simd(a, b), ref = xform::detail::mul_scalar(a, b);
        const m4 scale = product_scale(a, b);
        XT_EXPECT_EQ_UP_TO_FMA(float, s, ref, scale, 4);
        differing += same_bits(s.data(), ref.data(), 16) ? 0 : 1;
        const xt::lmat4 exact = xt::to_lmatn(a) * xt::to_lmatn(b);
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) {
                const ld e = std::fabs(exact.at(k, j) - static_cast<ld>(s[j][k])) / (static_cast<ld>(scale[j][k]) * xt::eps<float>());
                worst_ref = std::fmax(worst_ref, e);
            }
    }
    std::printf("[measured] simd mat4 * mat4 (%s): %d of 20000 differ from the scalar path; worst %.3Lf eps of sum |a b|\n",
                xform::simd_level_name, differing, worst_ref);
    EXPECT_LE(worst_ref, 2.0L);
    // Bitwise where nothing can fuse, and under GCC's contraction of the scalar product for the
    // 128-bit kernels (x86 below avx2, aarch64); not the 256-bit form, nor under Clang, which
    // leaves the scalar product unfused.
    const bool wide = XFORM_SIMD_X86 && XFORM_SIMD_LEVEL >= 3 && XFORM_VECTOR_SHUFFLE;
    if (!xt::kMayFuse || (kDocumentedContraction && !kClang && !wide)) {
        EXPECT_EQ(differing, 0);
    }
}

TEST(Simd, Mat4TimesVec4MatchesTheScalarReference) {
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(3);
    int differing = 0;
    ld worst_ref = 0;
    for (int i = 0; i < 20000; ++i) {
        const m4 a = random_m4(r);
        const v4 v = random_v4(r);
        const v4 s = xform::detail::mul_simd(a, v), ref = xform::detail::mul_scalar(a, v);
        const v4 scale = product_scale(a, v);
        XT_EXPECT_EQ_UP_TO_FMA(float, s, ref, scale, 4);
        differing += same_bits(s.data(), ref.data(), 4) ? 0 : 1;
        for (int k = 0; k < 4; ++k) {
            ld exact = 0;
            for (int c = 0; c < 4; ++c) exact += static_cast<ld>(a[c][k]) * static_cast<ld>(v[c]);
            worst_ref = std::fmax(worst_ref, std::fabs(exact - static_cast<ld>(s[k])) / (static_cast<ld>(scale[k]) * xt::eps<float>()));
        }
    }
    std::printf("[measured] simd mat4 * vec4 (%s): %d of 20000 differ from the scalar path; worst %.3Lf eps of sum |a v|\n",
                xform::simd_level_name, differing, worst_ref);
    EXPECT_LE(worst_ref, 2.0L);
    // Bitwise where nothing can fuse, and under GCC's contraction (x86 and aarch64).
    if (!xt::kMayFuse || (kDocumentedContraction && !kClang)) {
        EXPECT_EQ(differing, 0);
    }
}

TEST(Simd, ProductsOfEdgeInputsMatchTheScalarReference) {
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(4);
    int cases = 0;
    for_each_edge_matrix(r, [&](const m4& e) {
        const m4 o = random_m4(r);
        for (int side = 0; side < 2; ++side) {
            const m4& a = side ? o : e;
            const m4& b = side ? e : o;
            const m4 s = xform::detail::mul_simd(a, b), ref = xform::detail::mul_scalar(a, b);
            const m4 scale = product_scale(a, b);
            EXPECT_TRUE(edge_match(s.data(), ref.data(), scale.data(), 16, 4)) << "a " << a << "\nb " << b;
        }
        const v4 v = random_v4(r);
        const v4 s = xform::detail::mul_simd(e, v), ref = xform::detail::mul_scalar(e, v);
        const v4 scale = product_scale(e, v);
        EXPECT_TRUE(edge_match(s.data(), ref.data(), scale.data(), 4, 4)) << e;
        // the special values in the vector instead
        for (int k = 0; k < 4; ++k) {
            v4 w = random_v4(r);
            w[k] = e.data()[k];
            const v4 sw = xform::detail::mul_simd(o, w), rw = xform::detail::mul_scalar(o, w);
            const v4 scw = product_scale(o, w);
            EXPECT_TRUE(edge_match(sw.data(), rw.data(), scw.data(), 4, 4)) << w;
        }
        ++cases;
    });
    EXPECT_GT(cases, 100);
}

// The inverse kernel: the same forward-error bound as the scalar adjugate (test_inverse.cpp,
// 4 cond_inf eps up to condition 1e3), and close to the scalar path (not bitwise: det is formed
// as row 0 of m times column 0 of the adjugate, the scalar path by Laplace expansion).
// The quaternion product kernel (XFORM_SIMD_QUAT_PRODUCT: Clang at the x86 levels, both
// compilers on aarch64): bitwise the scalar Hamilton product under Clang, which contracts the
// kernel's `p * q + r` as it contracts the scalar expression, and wherever nothing can fuse. GCC
// (aarch64) contracts its packed scalar product otherwise: there each component is within 4 eps
// of sum |a_i b_j| of the scalar path's (each side within 2 of the exact sum, fused or not).
// Random quaternions (unit and of norms up to 1e3) and every component in turn NaN, +-inf, +-0
// and subnormal; within 2 eps of sum |a_i b_j| of the long double product.
TEST(Simd, QuatProductMatchesTheScalarProduct) {
#if XFORM_SIMD_QUAT_PRODUCT
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(9);
    using q4 = xform::quat<float>;
    constexpr bool bitwise = kQuatKernelsBitwise;
    int differing = 0;
    ld worst_vs_scalar = 0;
    const auto random_q = [&](ld lo, ld hi) {
        return q4::from_xyzw(static_cast<float>(r.uniform(lo, hi)), static_cast<float>(r.uniform(lo, hi)),
                             static_cast<float>(r.uniform(lo, hi)), static_cast<float>(r.uniform(lo, hi)));
    };
    ld worst = 0;
    for (int i = 0; i < 20000; ++i) {
        const ld k = i % 4 == 0 ? 1000 : 1;
        const q4 a = random_q(-k, k), b = random_q(-k, k);
        const q4 s = xform::detail::mul_simd(a, b), ref = xform::detail::mul_scalar(a, b);
        if (bitwise) {
            ASSERT_TRUE(std::memcmp(&s, &ref, sizeof s) == 0) << i;
        }
        differing += std::memcmp(&s, &ref, sizeof s) == 0 ? 0 : 1;
        const auto L = [](float v) { return static_cast<ld>(v); };
        const ld ax = L(a.x), ay = L(a.y), az = L(a.z), aw = L(a.w), bx = L(b.x), by = L(b.y), bz = L(b.z), bw = L(b.w);
        const ld exact[4] = {aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                             aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz};
        const ld mag[4] = {std::fabs(aw * bx) + std::fabs(ax * bw) + std::fabs(ay * bz) + std::fabs(az * by),
                           std::fabs(aw * by) + std::fabs(ax * bz) + std::fabs(ay * bw) + std::fabs(az * bx),
                           std::fabs(aw * bz) + std::fabs(ax * by) + std::fabs(ay * bx) + std::fabs(az * bw),
                           std::fabs(aw * bw) + std::fabs(ax * bx) + std::fabs(ay * by) + std::fabs(az * bz)};
        const float got[4] = {s.x, s.y, s.z, s.w}, scalar[4] = {ref.x, ref.y, ref.z, ref.w};
        for (int c = 0; c < 4; ++c) {
            worst = std::fmax(worst, std::fabs(exact[c] - static_cast<ld>(got[c])) / (mag[c] * xt::eps<float>()));
            const ld d = std::fabs(static_cast<ld>(got[c]) - static_cast<ld>(scalar[c])) / (mag[c] * xt::eps<float>());
            worst_vs_scalar = std::fmax(worst_vs_scalar, d);
            EXPECT_LE(d, 4.0L) << i << ", component " << c;
        }
    }
    const float specials[] = {kNan, kInf, -kInf, 0.0f, -0.0f, kSub, -kSub};
    for (const float sp : specials)
        for (int c = 0; c < 8; ++c) {
            q4 a = random_q(-1, 1), b = random_q(-1, 1);
            float* f = c < 4 ? &a.x : &b.x;
            f[c % 4] = sp;
            const q4 s = xform::detail::mul_simd(a, b), ref = xform::detail::mul_scalar(a, b);
            const float gs[4] = {s.x, s.y, s.z, s.w}, gr[4] = {ref.x, ref.y, ref.z, ref.w};
            for (int k = 0; k < 4; ++k) {
                // off the bitwise targets: both finite and within 4 eps of a bound on the terms'
                // magnitude, (sum |a_i|) (sum |b_j|), a few subnormal steps for a subnormal result
                ld sa = 0, sb = 0;
                for (int j = 0; j < 4; ++j) {
                    sa += std::fabs(static_cast<ld>((&a.x)[j]));
                    sb += std::fabs(static_cast<ld>((&b.x)[j]));
                }
                const ld mag = sa * sb;
                const bool near = !bitwise && std::isfinite(gs[k]) && std::isfinite(gr[k]) &&
                                  std::fabs(static_cast<ld>(gs[k]) - static_cast<ld>(gr[k])) <=
                                      4 * mag * xt::eps<float>() + 8 * static_cast<ld>(std::numeric_limits<float>::denorm_min());
                EXPECT_TRUE((std::isnan(gs[k]) && std::isnan(gr[k])) || std::memcmp(&gs[k], &gr[k], sizeof(float)) == 0 || near)
                    << "special " << sp << " at " << c << ", component " << k << ": " << gs[k] << " vs " << gr[k];
            }
        }
    using qq = std::pair<q4, q4>;
    expect_public_returns_the_kernel(
        "quat * quat", [&] { return qq(random_q(-1, 1), random_q(-1, 1)); }, [](const qq& x) { return x.first * x.second; },
        [](const qq& x) { return xform::detail::mul_simd(x.first, x.second); },
        [](const qq& x) { return xform::detail::mul_scalar(x.first, x.second); });
    std::printf("[measured] simd quat * quat (%s): %s the scalar path (%d of 20000 random pairs differ, by at most %.3Lf eps of "
                "sum |a b|); worst %.3Lf eps of sum |a b| against long double\n",
                xform::simd_level_name, bitwise ? "bitwise" : "within contraction of", differing, worst_vs_scalar, worst);
    EXPECT_LE(worst, 2.0L);
#else
    GTEST_SKIP() << "no quaternion product kernel with this compiler and target (XFORM_SIMD_QUAT_PRODUCT is 0)";
#endif
}

// The quaternion rotation kernel (XFORM_SIMD_QUAT_ROTATE, every x86 level): bitwise the scalar
// rotate under Clang (which contracts the kernel's statements as the scalar operators') and where
// nothing can fuse; under GCC's contraction within 4 eps of the terms' magnitudes,
// |v| (1 + 2 |u| (|w| + |u|)) (t = 2 u x v is at most 2 |u| |v|; each side's cross products and
// sums fused or not). Random unit and non-unit quaternions and vectors, and every component of q
// or v in turn NaN, +-inf, +-0 and subnormal (NaN where the scalar path gives NaN); the
// unit-quaternion result within 4 eps of |v| of the long double rotation (the bound of
// test_quat's rotate).
TEST(Simd, QuatRotateMatchesTheScalarRotate) {
#if XFORM_SIMD_QUAT_ROTATE
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(10);
    using q4 = xform::quat<float>;
    using v3 = xform::vec3<float>;
    constexpr bool bitwise = kQuatKernelsBitwise;
    const auto rv = [&](ld k) {
        return v3(static_cast<float>(r.uniform(-k, k)), static_cast<float>(r.uniform(-k, k)), static_cast<float>(r.uniform(-k, k)));
    };
    const auto L = [](float f) { return static_cast<ld>(f); };
    const auto scale_of = [&](const q4& q, const v3& v) {
        const ld nu = std::sqrt(L(q.x) * L(q.x) + L(q.y) * L(q.y) + L(q.z) * L(q.z));
        const ld nv = std::sqrt(L(v.x) * L(v.x) + L(v.y) * L(v.y) + L(v.z) * L(v.z));
        return nv * (1 + 2 * nu * (std::fabs(L(q.w)) + nu));
    };
    ld worst = 0, worst_vs_scalar = 0;
    int differing = 0;
    for (int i = 0; i < 20000; ++i) {
        const q4 q = i % 3 == 0 ? q4(rv(2), static_cast<float>(r.uniform(-2, 2))) : xt::from_ld<float>(r.unit_quat());
        const v3 v = rv(i % 4 == 0 ? 1000 : 1);
        const v3 s = xform::detail::rotate_simd(q, v), ref = xform::detail::rotate_scalar(q, v);
        const bool same = std::memcmp(&s, &ref, sizeof s) == 0;
        differing += same ? 0 : 1;
        if (bitwise) {
            ASSERT_TRUE(same) << i;
        } else {
            const ld d = std::fmax(std::fabs(L(s.x) - L(ref.x)), std::fmax(std::fabs(L(s.y) - L(ref.y)), std::fabs(L(s.z) - L(ref.z))));
            const ld e = d / (scale_of(q, v) * xt::eps<float>());
            ASSERT_LE(e, 4.0L) << i;
            worst_vs_scalar = std::fmax(worst_vs_scalar, e);
        }
        if (i % 3 != 0) {
            const xt::lquat lq = xt::to_ld(q);
            const xt::lquat lv{static_cast<ld>(v.x), static_cast<ld>(v.y), static_cast<ld>(v.z), 0};
            const xt::lquat e = lq * lv * xt::lquat{-lq.x, -lq.y, -lq.z, lq.w};
            const ld n = std::sqrt(lv.x * lv.x + lv.y * lv.y + lv.z * lv.z);
            const ld err = std::fmax(std::fabs(e.x - static_cast<ld>(s.x)), std::fmax(std::fabs(e.y - static_cast<ld>(s.y)), std::fabs(e.z - static_cast<ld>(s.z))));
            worst = std::fmax(worst, err / (n * xt::eps<float>()));
        }
    }
    const float specials[] = {kNan, kInf, -kInf, 0.0f, -0.0f, kSub, -kSub};
    for (const float sp : specials)
        for (int c = 0; c < 7; ++c) {
            q4 q = xt::from_ld<float>(r.unit_quat());
            v3 v = rv(1);
            if (c < 4) (&q.x)[c] = sp;
            else (&v.x)[c - 4] = sp;
            const v3 s = xform::detail::rotate_simd(q, v), ref = xform::detail::rotate_scalar(q, v);
            const float gs[3] = {s.x, s.y, s.z}, gr[3] = {ref.x, ref.y, ref.z};
            const ld tol = std::isfinite(scale_of(q, v)) && !bitwise ? 4 * scale_of(q, v) * xt::eps<float>() : 0;
            for (int k = 0; k < 3; ++k)
                EXPECT_TRUE((std::isnan(gs[k]) && std::isnan(gr[k])) || std::memcmp(&gs[k], &gr[k], sizeof(float)) == 0 ||
                            (std::isfinite(gs[k]) && std::isfinite(gr[k]) && std::fabs(L(gs[k]) - L(gr[k])) <= tol))
                    << "special " << sp << " at " << c << ", component " << k << ": " << gs[k] << " vs " << gr[k];
        }
    using qv = std::pair<q4, v3>;
    expect_public_returns_the_kernel(
        "rotate(quat, vec3)", [&] { return qv(xt::from_ld<float>(r.unit_quat()), rv(1)); },
        [](const qv& x) { return xform::rotate(x.first, x.second); },
        [](const qv& x) { return xform::detail::rotate_simd(x.first, x.second); },
        [](const qv& x) { return xform::detail::rotate_scalar(x.first, x.second); });
    std::printf("[measured] simd rotate(quat, vec3): %s the scalar path (%d of 20000 random pairs differ, by at most %.3Lf eps of "
                "the magnitudes); worst %.3Lf eps of |v| (unit q) against long double\n",
                bitwise ? "bitwise" : "within contraction of", differing, worst_vs_scalar, worst);
    EXPECT_LE(worst, 4.0L);
#else
    GTEST_SKIP() << "no quaternion rotation kernel with this compiler and target (XFORM_SIMD_QUAT_ROTATE is 0)";
#endif
}

// The quaternion-to-matrix kernel (XFORM_SIMD_QUAT_TO_MAT3, every x86 level) against the scalar
// to_mat3 (the same branches, then mat3_from_quat_times(q, 1 / |q|^2)): bitwise under Clang and
// where nothing can fuse. Under GCC's contraction each entry is within 4 eps of the magnitudes
// it is formed from: (xx + yy + zz + ww) |s| on the diagonal, 2 (|xy| + |wz|) |s| (and the like)
// off it, each side within 2 of the exact value fused or not. Random unit quaternions, non-unit
// ones of norms 1e-3 to 1e3, tiny and huge ones (the normalizing branch), and every component in
// turn NaN, +-inf, +-0 and subnormal; the unit-quaternion result within to_mat3's 4 eps an entry
// of the long double matrix.
TEST(Simd, QuatToMat3MatchesTheScalarPath) {
#if XFORM_SIMD_QUAT_TO_MAT3
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(13);
    using q4 = xform::quat<float>;
    using m3 = xform::mat3<float>;
    constexpr bool bitwise = kQuatKernelsBitwise;
    const auto scalar = [](const q4& q) { return xform::detail::to_mat3_scalar(q); };
    // The magnitudes each entry is formed from, for the q the conversion actually uses.
    const auto scale_of = [](const q4& q0) {
        const float n0 = xform::dot(q0, q0);
        const q4 q = xform::detail::sq_norm_safe(n0) ? q0 : xform::normalize(q0);
        const ld x = static_cast<ld>(q.x), y = static_cast<ld>(q.y), z = static_cast<ld>(q.z), w = static_cast<ld>(q.w);
        const ld s = 1 / static_cast<ld>(xform::dot(q, q)), diag = (x * x + y * y + z * z + w * w) * s;
        const auto off = [&](ld a, ld b) { return 2 * (std::fabs(a) + std::fabs(b)) * s; };
        m3 m(xform::uninit);
        m[0] = {static_cast<float>(diag), static_cast<float>(off(x * y, w * z)), static_cast<float>(off(x * z, w * y))};
        m[1] = {static_cast<float>(off(x * y, w * z)), static_cast<float>(diag), static_cast<float>(off(y * z, w * x))};
        m[2] = {static_cast<float>(off(x * z, w * y)), static_cast<float>(off(y * z, w * x)), static_cast<float>(diag)};
        return m;
    };
    int differing = 0;
    ld worst_vs_scalar = 0, worst = 0;
    const auto check = [&](const q4& q) {
        const m3 k = xform::detail::to_mat3_simd(q), ref = scalar(q);
        const bool same = std::memcmp(&k, &ref, sizeof k) == 0;
        differing += same ? 0 : 1;
        if (bitwise || same) {
            EXPECT_TRUE(same) << q.x << " " << q.y << " " << q.z << " " << q.w;
            return;
        }
        const m3 sc = scale_of(q);
        for (int c = 0; c < 3; ++c)
            for (int i = 0; i < 3; ++i) {
                const float a = k[c][i], b = ref[c][i];
                if (std::isnan(a) && std::isnan(b)) continue;
                ASSERT_TRUE(std::isfinite(a) && std::isfinite(b)) << a << " vs " << b;
                const ld d = std::fabs(static_cast<ld>(a) - static_cast<ld>(b)) / (static_cast<ld>(sc[c][i]) * xt::eps<float>());
                worst_vs_scalar = std::fmax(worst_vs_scalar, d);
                EXPECT_LE(d, 4.0L) << "entry (" << i << ", " << c << ") of " << q.x << " " << q.y << " " << q.z << " " << q.w;
            }
    };
    for (int i = 0; i < 20000; ++i) {
        const q4 u = xt::from_ld<float>(r.unit_quat());
        check(u);
        const xt::lmat3 exact = xt::to_lmat3(xt::to_ld(u));
        const m3 k = xform::detail::to_mat3_simd(u);
        for (int c = 0; c < 3; ++c)
            for (int j = 0; j < 3; ++j)
                worst = std::fmax(worst, std::fabs(exact.c[c][j] - static_cast<ld>(k[c][j])) / xt::eps<float>());
        const ld kk = i % 3 == 0 ? 1e3L : i % 3 == 1 ? 1 : 1e-3L;
        check(q4::from_xyzw(static_cast<float>(r.uniform(-kk, kk)), static_cast<float>(r.uniform(-kk, kk)),
                            static_cast<float>(r.uniform(-kk, kk)), static_cast<float>(r.uniform(-kk, kk))));
        if (i % 100 == 0) {
            check(u * 1e-30f);  // |q|^2 underflows: the normalizing branch
            check(u * 1e30f);   // |q|^2 overflows
        }
    }
    const float specials[] = {kNan, kInf, -kInf, 0.0f, -0.0f, kSub, -kSub};
    for (const float sp : specials)
        for (int c = 0; c < 4; ++c) {
            q4 q = xt::from_ld<float>(r.unit_quat());
            (&q.x)[c] = sp;
            check(q);
        }
    check(q4::from_xyzw(0, 0, 0, 0));
    check(q4::from_xyzw(kSub, -kSub, kSub, kSub));
    expect_public_returns_the_kernel(
        "to_mat3(quat)", [&] { return xt::from_ld<float>(r.unit_quat()); }, [](const q4& x) { return xform::to_mat3(x); },
        [](const q4& x) { return xform::detail::to_mat3_simd(x); }, scalar);
    std::printf("[measured] simd quat -> mat3 (%s): %s the scalar path (%d of the cases differ, by at most %.3Lf eps of the "
                "magnitudes); worst %.3Lf eps (unit q) against long double\n",
                xform::simd_level_name, bitwise ? "bitwise" : "within contraction of", differing, worst_vs_scalar, worst);
    EXPECT_LE(worst, 4.0L);
#else
    GTEST_SKIP() << "no quaternion-to-matrix kernel with this compiler and target (XFORM_SIMD_QUAT_TO_MAT3 is 0)";
#endif
}

#if XFORM_SIMD_X86
// The affine-inverse kernel: bitwise the scalar path (the rows of L^-1 as cross products over
// det, -(L^-1 t)) where the target cannot fuse; where it can, each entry within 4 eps of the
// magnitudes it is computed from (the cross product's two terms over |det|, det's own terms
// passed on, and for the translation the terms of L^-1 t), as the scalar path is contracted at its
// own call site. The last row of m is never read: every entry of it in turn NaN, infinite or
// subnormal leaves the result unchanged. Random affine transforms (well and badly conditioned),
// arbitrary matrices, and every entry in turn special.
TEST(Simd, AffineInverseMatchesTheScalarPath) {
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(12);
    int differing = 0;
    ld worst = 0;  // the largest |simd - scalar| / scale over the finite entries that differ
    const auto scale_of = [](const m4& m) {
        // |a b| + |c d| of each cross product component, rows (c1 x c2, c2 x c0, c0 x c1)
        ld cs[3][3], li[3][3];
        const int pair[3][2] = {{1, 2}, {2, 0}, {0, 1}};
        for (int k = 0; k < 3; ++k) {
            const xform::vec4f& a = m[pair[k][0]];
            const xform::vec4f& b = m[pair[k][1]];
            const ld ax = static_cast<ld>(a.x), ay = static_cast<ld>(a.y), az = static_cast<ld>(a.z);
            const ld bx = static_cast<ld>(b.x), by = static_cast<ld>(b.y), bz = static_cast<ld>(b.z);
            cs[k][0] = std::fabs(ay * bz) + std::fabs(az * by);
            cs[k][1] = std::fabs(az * bx) + std::fabs(ax * bz);
            cs[k][2] = std::fabs(ax * by) + std::fabs(ay * bx);
            li[k][0] = ay * bz - az * by, li[k][1] = az * bx - ax * bz, li[k][2] = ax * by - ay * bx;
        }
        const ld det = static_cast<ld>(m[0].x) * li[0][0] + static_cast<ld>(m[0].y) * li[0][1] + static_cast<ld>(m[0].z) * li[0][2];
        const ld dscale = std::fabs(static_cast<ld>(m[0].x)) * cs[0][0] + std::fabs(static_cast<ld>(m[0].y)) * cs[0][1] +
                          std::fabs(static_cast<ld>(m[0].z)) * cs[0][2];
        m4 sc = m4::zero();
        for (int k = 0; k < 3; ++k)      // row k of L^-1
            for (int j = 0; j < 3; ++j)  // column j
                sc[j][k] = static_cast<float>((cs[k][j] + std::fabs(li[k][j]) * dscale / std::fabs(det)) / std::fabs(det));
        for (int k = 0; k < 3; ++k) {
            ld t = 0;
            for (int j = 0; j < 3; ++j)
                t += (static_cast<ld>(sc[j][k]) + std::fabs(li[k][j] / det)) * std::fabs(static_cast<ld>(m[3][j]));
            sc[3][k] = static_cast<float>(t);
        }
        return sc;
    };
    const auto check = [&](const m4& m) {
        const m4 s = xform::detail::affine_inverse_simd(m), ref = xform::detail::affine_inverse_scalar(m);
        const m4 sc = scale_of(m);
        EXPECT_TRUE(edge_match(s.data(), ref.data(), sc.data(), 16, 4));
        differing += same_bits(s.data(), ref.data(), 16) ? 0 : 1;
        for (int k = 0; k < 16; ++k)
            if (std::isfinite(s.data()[k]) && std::isfinite(ref.data()[k]) && s.data()[k] != ref.data()[k] && sc.data()[k] > 0)
                worst = std::max(worst, std::fabs(static_cast<ld>(s.data()[k]) - static_cast<ld>(ref.data()[k])) /
                                            (static_cast<ld>(sc.data()[k]) * xt::eps<float>()));
        m4 bottom = m;  // the last row is not read
        for (const float sp : {kNan, kInf, kSub})
            for (int c = 0; c < 4; ++c) {
                bottom[c].w = sp;
                const m4 sb = xform::detail::affine_inverse_simd(bottom);
                ASSERT_TRUE(same_bits(sb.data(), s.data(), 16)) << "the last row changed the result (column " << c << ")";
                bottom[c].w = m[c].w;
            }
    };
    for (int i = 0; i < 20000; ++i) {
        m4 m = random_m4(r);
        for (int c = 0; c < 3; ++c) m[c].w = 0.0f;
        m[3] = v4(static_cast<float>(r.uniform(-100, 100)), static_cast<float>(r.uniform(-100, 100)),
                  static_cast<float>(r.uniform(-100, 100)), 1.0f);
        if (i % 3 == 1) m[2] = m[0] + m[1] * 0.999f + v4(1e-3f, 0, 0, 0);  // badly conditioned
        check(m);
        if (i % 4 == 0) check(random_m4(r));  // not affine: the same formula on the top three rows
    }
    for_each_edge_matrix(r, check);
    expect_public_returns_the_kernel(
        "affine_inverse", [&] { return random_m4(r); }, [](const m4& x) { return xform::affine_inverse(x); },
        [](const m4& x) { return xform::detail::affine_inverse_simd(x); },
        [](const m4& x) { return xform::detail::affine_inverse_scalar(x); });
    std::printf("[measured] simd affine inverse (%s): differs from the scalar path in %d of the cases, by at most %.3Lf eps "
                "of the magnitudes (4 asserted)\n",
                xform::simd_level_name, differing, worst);
    if (!xt::kMayFuse) {
        EXPECT_EQ(differing, 0);
    }
}

#endif // XFORM_SIMD_X86

// The rigid-inverse kernel: R^T copied exactly (bitwise, whatever the entries: NaN, infinities,
// signed zeros) with a 0 last row, -(R^T t) equal to the scalar path up to FMA contraction
// (bitwise where the target cannot fuse), the corner 1, on random rigid transforms and on
// arbitrary matrices with every entry in turn special.
TEST(Simd, RigidInverseMatchesTheScalarPath) {
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(11);
    int differing = 0;
    const auto check = [&](const m4& m) {
        const m4 s = xform::detail::rigid_inverse_simd(m), ref = xform::detail::rigid_inverse_scalar(m);
        for (int c = 0; c < 3; ++c) {
            ASSERT_TRUE(same_bits(s[c].data(), ref[c].data(), 4)) << "column " << c;
        }
        v4 scale;
        for (int k = 0; k < 3; ++k)
            scale[k] = static_cast<float>(std::fabs(static_cast<ld>(m[k].x) * static_cast<ld>(m[3].x)) +
                                          std::fabs(static_cast<ld>(m[k].y) * static_cast<ld>(m[3].y)) +
                                          std::fabs(static_cast<ld>(m[k].z) * static_cast<ld>(m[3].z)));
        scale[3] = 0;
        EXPECT_TRUE(edge_match(s[3].data(), ref[3].data(), scale.data(), 4, 2));
        differing += same_bits(s[3].data(), ref[3].data(), 4) ? 0 : 1;
    };
    for (int i = 0; i < 20000; ++i) {
        const xt::lquat q = r.unit_quat();
        m4 m = xform::mat4<float>(xform::to_mat3(xt::from_ld<float>(q)));
        m[3] = v4(static_cast<float>(r.uniform(-100, 100)), static_cast<float>(r.uniform(-100, 100)),
                  static_cast<float>(r.uniform(-100, 100)), 1.0f);
        check(m);
        if (i % 4 == 0) check(random_m4(r));  // not rigid: still the same formula
    }
    for_each_edge_matrix(r, check);
    expect_public_returns_the_kernel(
        "rigid_inverse", [&] { return random_m4(r); }, [](const m4& x) { return xform::rigid_inverse(x); },
        [](const m4& x) { return xform::detail::rigid_inverse_simd(x); },
        [](const m4& x) { return xform::detail::rigid_inverse_scalar(x); });
    std::printf("[measured] simd rigid inverse (%s): translation differs from the scalar path in %d of the cases\n",
                xform::simd_level_name, differing);
    // Bitwise where nothing can fuse, and under Clang, which contracts the kernel's statements as
    // the scalar operators' (x86 and aarch64); GCC contracts the scalar translation otherwise.
    if (!xt::kMayFuse || (kDocumentedContraction && kClang)) {
        EXPECT_EQ(differing, 0);
    }
}

TEST(Simd, Mat4InverseWithinConditionTimesEps) {
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(5);
    ld worst = 0, worst_scalar = 0;
    for (int i = 0; i < 3000; ++i) {
        const m4 m = random_m4(r);
        const xt::lmat4 a = xt::to_lmatn(m);
        const ld cond = xt::cond_inf(a);
        if (cond * xt::eps<float>() > 1e-3L) continue;
        const xt::lmat4 ref = xt::inverse(a);
        worst = std::fmax(worst, xt::rel_error(ref, xform::detail::inverse_simd(m)) / (cond * xt::eps<float>()));
        worst_scalar = std::fmax(worst_scalar, xt::rel_error(ref, xform::detail::inverse_scalar(m)) / (cond * xt::eps<float>()));
    }
    for (int k = 0; k <= 3; ++k)
        for (int i = 0; i < 300; ++i) {
            const m4 m = xt::from_lmatn<float, 4>(xt::matrix_with_condition<4>(r, std::pow(10.0L, k)));
            const xt::lmat4 a = xt::to_lmatn(m);
            const ld cond = xt::cond_inf(a);
            const xt::lmat4 ref = xt::inverse(a);
            worst = std::fmax(worst, xt::rel_error(ref, xform::detail::inverse_simd(m)) / (cond * xt::eps<float>()));
            worst_scalar = std::fmax(worst_scalar, xt::rel_error(ref, xform::detail::inverse_scalar(m)) / (cond * xt::eps<float>()));
        }
    std::printf("[measured] simd mat4 inverse (%s): worst forward error %.3Lf cond_inf eps (scalar path %.3Lf)\n",
                xform::simd_level_name, worst, worst_scalar);
    EXPECT_LE(worst, 4.0L);
}

// Per-entry error bounds of the adjugate inverse, from the magnitudes of the terms it sums (long
// double). inv[c][r] = C / det, where the cofactor C is the 3x3 determinant of m without row c and
// column r: its six terms k p q each pass through at most 5 roundings of eps/2 (the minor
// p q - r s: 2, fused or not; the three-term sum k1 g1 - k2 g2 + k3 g3: 3), so C is within
// 2.5 eps of S = perm|minor| (the permanent: the six terms' absolute sum). det, a 4-term dot of
// a row or column of m with cofactors (3 more roundings: the product, two sums), is within
// 4 eps of D = perm|m| (the 24 terms' absolute sum). 1 / det and the product round once each:
// |inv - exact| <= eps (2.5 S / |det| + |exact| (4 D / |det| + 1)), to first order.
struct inverse_bound {
    ld s[4][4];  // S / |det| per entry, column-major
    ld d;        // D / |det|
};
ld perm3_abs(const xt::lmat4& a, int skip_row, int skip_col) {
    int rs[3], cs[3], nr = 0, nc = 0;
    for (int i = 0; i < 4; ++i) {
        if (i != skip_row) rs[nr++] = i;
        if (i != skip_col) cs[nc++] = i;
    }
    const auto e = [&](int i, int j) { return std::fabs(a.at(rs[i], cs[j])); };
    return e(0, 0) * (e(1, 1) * e(2, 2) + e(1, 2) * e(2, 1)) + e(0, 1) * (e(1, 0) * e(2, 2) + e(1, 2) * e(2, 0)) +
           e(0, 2) * (e(1, 0) * e(2, 1) + e(1, 1) * e(2, 0));
}
inverse_bound adjugate_bound(const xt::lmat4& a) {
    const ld det = std::fabs(xt::determinant(a));
    inverse_bound b{};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) b.s[c][r] = perm3_abs(a, c, r) / det;
    ld d = 0;
    for (int j = 0; j < 4; ++j) d += std::fabs(a.at(0, j)) * perm3_abs(a, 0, j);
    b.d = d / det;
    return b;
}
// The worst of |x - exact| / bound over the entries (1: at the bound).
ld worst_vs_bound(const m4& x, const xt::lmat4& exact, const inverse_bound& b) {
    ld w = 0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            const ld e = exact.c[c][r], tol = xt::eps<float>() * (2.5L * b.s[c][r] + std::fabs(e) * (4 * b.d + 1));
            w = std::fmax(w, std::fabs(static_cast<ld>(x[c][r]) - e) / tol);
        }
    return w;
}
// The product of two floats, rounded (a volatile store: no contraction into a later sum).
float rounded_product(float a, float b) {
    volatile float p = a * b;
    return p;
}
// The kernel's determinant from the scalar path's adjugate, in the kernel's order: at the avx2
// level row 0 of the adjugate times column 0 of m, elsewhere row 0 of m times column 0 of the
// adjugate; (p0 + p2) + (p1 + p3), the products rounded.
float kernel_det(const m4& m, const m4& adj) {
    float p[4];
    for (int k = 0; k < 4; ++k)
        p[k] = XFORM_SIMD_LEVEL == 3 ? rounded_product(m[0][k], adj[k][0]) : rounded_product(m[k][0], adj[0][k]);
    return (p[0] + p[2]) + (p[1] + p[3]);
}

// Every level of the kernel against the long double inverse, entry by entry, within the bound
// above (the bound holds whatever is fused), on random matrices with entries in [-1, 1] and
// cond_inf up to 1e3, on matrices of prescribed condition 1 to 1e4 and on such matrices with
// columns and rows scaled by 2^-10 to 2^10 (entries of mixed magnitude, where a wrong cofactor
// or sign would stand out: the bound is per entry).
TEST(Simd, Mat4InverseWithinTheAdjugateBoundOfEachEntry) {
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(11);
    ld worst = 0, worst_scalar = 0;
    int cases = 0;
    const auto check = [&](const m4& m) {
        const xt::lmat4 a = xt::to_lmatn(m);
        const xt::lmat4 exact = xt::inverse(a);
        const inverse_bound b = adjugate_bound(a);
        const m4 x = xform::detail::inverse_simd(m);
        worst = std::fmax(worst, worst_vs_bound(x, exact, b));
        worst_scalar = std::fmax(worst_scalar, worst_vs_bound(xform::detail::inverse_scalar(m), exact, b));
        ++cases;
    };
    for (int i = 0; i < 4000; ++i) {
        const m4 m = random_m4(r);
        if (xt::cond_inf(xt::to_lmatn(m)) * xt::eps<float>() > 1e-4L) continue;
        check(m);
    }
    for (int k = 0; k <= 4; ++k)
        for (int i = 0; i < 400; ++i) {
            m4 m = xt::from_lmatn<float, 4>(xt::matrix_with_condition<4>(r, std::pow(10.0L, k)));
            if (i % 2 == 1) {  // exact power-of-two scalings of the columns and rows
                int ec[4], er[4];
                for (int j = 0; j < 4; ++j) {
                    ec[j] = static_cast<int>(std::lround(r.uniform(-10, 10)));
                    er[j] = static_cast<int>(std::lround(r.uniform(-10, 10)));
                }
                for (int c = 0; c < 4; ++c)
                    for (int j = 0; j < 4; ++j) m[c][j] = std::ldexp(m[c][j], ec[c] + er[j]);
            }
            check(m);
        }
    std::printf("[measured] simd mat4 inverse (%s): %d cases, worst %.3Lf of the per-entry adjugate bound (scalar path %.3Lf)\n",
                xform::simd_level_name, cases, worst, worst_scalar);
    EXPECT_GT(cases, 3000);
    EXPECT_LE(worst, 1.0L);
}

// Against the scalar path: the kernel is the scalar adjugate times the reciprocal of its own
// determinant (kernel_det, in the kernel's order; the scalar path's det is the Laplace expansion,
// rounded otherwise). Bitwise where nothing can fuse (sse2, sse4). Where FMA fuses, the x86
// 256 and 512-bit kernels fuse the minors and cofactors as GCC 12 and Clang 16 contract the
// scalar expressions at -O2 (0 differing entries, asserted), and so does Clang with the aarch64
// kernel; GCC contracts the scalar adjugate otherwise on aarch64 (41188 of 63936 entries differ)
// and the 128-bit x86 form is unfused (GCC 11 at avx2: 46527 differ). A path contracted
// otherwise differs in the cofactors by at most 2 x 2.5 eps of S and in det by 2 x 4 eps of D
// (each side within the bound of Mat4InverseWithinTheAdjugateBoundOfEachEntry), plus the two
// roundings of 1 / det and of the product on each side:
// |x - ref| <= eps (5 S / |det| + |ref| (8 D / |det| + 2)).
TEST(Simd, Mat4InverseIsTheScalarAdjugateOverItsDeterminant) {
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(12);
    int differing = 0, cases = 0;
    ld worst = 0;
    for (int i = 0; i < 4000; ++i) {
        const m4 m = i % 4 == 3 ? xt::from_lmatn<float, 4>(xt::matrix_with_condition<4>(r, std::pow(10.0L, i % 3)))
                                : random_m4(r, i % 4 == 0 ? -1000 : -1, i % 4 == 0 ? 1000 : 1);
        const xt::lmat4 a = xt::to_lmatn(m);
        if (xt::cond_inf(a) * xt::eps<float>() > 1e-3L) continue;
        const m4 adj = xform::detail::adjugate(m).adj;
        const m4 ref = adj * (1.0f / kernel_det(m, adj));
        const m4 x = xform::detail::inverse_simd(m);
        const inverse_bound b = adjugate_bound(a);
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k) {
                const ld e = static_cast<ld>(ref[c][k]), tol = xt::eps<float>() * (5 * b.s[c][k] + std::fabs(e) * (8 * b.d + 2));
                worst = std::fmax(worst, std::fabs(static_cast<ld>(x[c][k]) - e) / tol);
                differing += std::memcmp(&x[c][k], &ref[c][k], sizeof(float)) != 0;
            }
        ++cases;
    }
    std::printf("[measured] simd mat4 inverse (%s): %d of %d entries differ from the scalar adjugate over the kernel's det; "
                "worst %.3Lf of the bound\n",
                xform::simd_level_name, differing, 16 * cases, worst);
    EXPECT_GT(cases, 3000);
    EXPECT_LE(worst, 1.0L);
    if (!xt::kMayFuse || (kDocumentedContraction && XFORM_VECTOR_SHUFFLE && (XFORM_SIMD_X86 || kClang))) {
        EXPECT_EQ(differing, 0);
    }
}

// The documented edges of inverse(mat4): exactly singular -> every entry infinite or NaN; NaN
// anywhere -> all NaN; the identity and exact diagonals -> exact.
TEST(Simd, Mat4InverseKeepsTheDocumentedEdges) {
    EXPECT_EQ(count_nonfinite(xform::detail::inverse_simd(m4::zero())), 16);
    const m4 dup4({1, 2, 3, 4}, {2, -1, 0, 1}, {1, 2, 3, 4}, {0, 1, 1, 2});
    EXPECT_EQ(count_nonfinite(xform::detail::inverse_simd(dup4)), 16);
    const m4 rank3 = m4::from_rows({1, 0, 2, 1}, {0, 1, 1, -1}, {1, 1, 0, 0}, {0, -1, 2, 1});
    ASSERT_EQ(xform::determinant(rank3), 0.0f);
    EXPECT_EQ(count_nonfinite(xform::detail::inverse_simd(rank3)), 16);
    EXPECT_EQ(count_nonfinite(xform::detail::inverse_scalar(rank3)), 16);
    xt::rng r(6);
    for (int k = 0; k < 16; ++k) {
        m4 m = random_m4(r);
        m.data()[k] = kNan;
        EXPECT_EQ(count_nan(xform::detail::inverse_simd(m)), 16) << "NaN at " << k;
        EXPECT_EQ(count_nan(xform::detail::inverse_scalar(m)), 16) << "NaN at " << k;
    }
    EXPECT_EQ(xform::detail::inverse_simd(m4::identity()), m4::identity());
    const m4 d = m4::diagonal({2, -4, 0.125f, 1});
    EXPECT_EQ(xform::detail::inverse_simd(d), m4::diagonal({0.5f, -0.25f, 8, 1}));
    // A scaled rigid transform: exact where the scalar path is exact.
    const m4 t = m4::from_rows({0, -2, 0, 3}, {2, 0, 0, -1}, {0, 0, 2, 5}, {0, 0, 0, 1});
    EXPECT_EQ(xform::detail::inverse_simd(t), xform::detail::inverse_scalar(t));
}

// Infinities and subnormals. An infinite entry is not a documented edge of inverse(mat4) (only NaN
// is): the adjugate then holds inf - inf, and which entries come out NaN, infinite or zero depends
// on the order of the sums, so the kernel and the scalar path differ there; both give a result
// with non-finite entries (the kernel: all NaN, its det is inf - inf), never a finite one. A
// subnormal or zero entry: the kernel is non-finite exactly where the scalar path is.
TEST(Simd, Mat4InverseOfInfAndSubnormalInputsMatchesTheScalarPath) {
    xt::rng r(7);
    for (float sp : {kInf, -kInf})
        for (int k = 0; k < 16; ++k) {
            m4 m = random_m4(r);
            m.data()[k] = sp;
            EXPECT_GT(count_nonfinite(xform::detail::inverse_simd(m)), 0) << m;
            EXPECT_GT(count_nonfinite(xform::detail::inverse_scalar(m)), 0) << m;
        }
    for (float sp : {kSub, -kSub, 0.0f})
        for (int k = 0; k < 16; ++k) {
            m4 m = random_m4(r);
            m.data()[k] = sp;
            const m4 s = xform::detail::inverse_simd(m), ref = xform::detail::inverse_scalar(m);
            EXPECT_EQ(count_nonfinite(s), count_nonfinite(ref)) << m << "\nsimd " << s << "\nscalar " << ref;
            EXPECT_EQ(count_nan(s), count_nan(ref)) << m << "\nsimd " << s << "\nscalar " << ref;
        }
    m4 sub = m4::diagonal({kSub, kSub, kSub, kSub});  // det underflows to 0: every entry non-finite
    EXPECT_EQ(count_nonfinite(xform::detail::inverse_simd(sub)), count_nonfinite(xform::detail::inverse_scalar(sub)));
}

#endif // XFORM_SIMD_KERNELS
