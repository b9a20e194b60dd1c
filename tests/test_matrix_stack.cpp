// Conformance: xform/matrix_stack.hpp. matrix_stack<T> over float and double, the undo stack of
// the lecture's traversal (slide 40): a new stack is the identity base alone; push(m) saves the
// top and makes it top * m (m applies first), checked one push at a time against the long double
// product of the rounded top and m, and over a chain of pushes against the long double product
// base * m1 * ... * mk; push_replace(m) makes the top m itself; pop() restores the saved top
// bit for bit, and on the base returns false and changes nothing; reset(base) drops every push
// and sets the base; at(k) is level k (the base for k = 0 and k > depth()); depth() counts the
// pushes; reserve(n) changes nothing visible and makes room; a 100,000-step random walk of
// pushes, replaces and pops, and a monotone 100,000-deep push then pop, return bit for bit to
// every earlier top (the stack keeps them, it never recomputes).
//
// Tolerances, in units of T's epsilon, from Higham, "Accuracy and Stability of Numerical
// Algorithms", 3.5: each entry of a rounded 4x4 product is within gamma_4 = 4u / (1 - 4u) (u =
// eps / 2, so just over 2 eps) of the same entry of |A| |B|, with or without fused multiply-add
// contraction (a fused step rounds once instead of twice); a chain of k products is within
// (1 + gamma_4)^k - 1, just over 2k eps, of |A1| ... |Ak| element-wise. The tests assert 2k eps
// (plus 1%) of those element-wise scales and print the worst measured (GCC 12 -O3
// -march=x86-64-v3: one push 1.1 / 1.3 eps, float / double; a chain 0.91 / 0.78 k eps).
// Everything else is exact (bitwise: memcmp). Seeds: xt::rng streams 101..109 (XFORM_TEST_SEED,
// printed).
#include <xform/matrix_stack.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "ref4.hpp"
#include "xform_test.hpp"

namespace xf = xform;

namespace {

using xt::ld;
using xt::lmat4;

template <class T>
T uni(xt::rng& r, ld lo, ld hi) {
    return static_cast<T>(r.uniform(lo, hi));
}

// A general 4x4 matrix: entries uniform in [-2, 2], the last row included (projective).
template <class T>
xf::mat4<T> random_general(xt::rng& r) {
    xf::mat4<T> m;
    for (int c = 0; c < 4; ++c)
        for (int i = 0; i < 4; ++i) m[c][i] = uni<T>(r, -2, 2);
    return m;
}
// An affine map: a random rotation, axis scales in [0.5, 2], a translation in [-10, 10]^3.
template <class T>
xf::mat4<T> random_affine(xt::rng& r) {
    xf::trs<T> t;
    t.rotation = xf::normalize(xt::from_ld<T>(r.unit_quat()));
    for (int i = 0; i < 3; ++i) t.scale[i] = uni<T>(r, 0.5L, 2);
    for (int i = 0; i < 3; ++i) t.translation[i] = uni<T>(r, -10, 10);
    return xf::to_mat4(t);
}
// A rigid map (rotation and translation in [-1, 1]^3): products of many stay bounded.
template <class T>
xf::mat4<T> random_rigid(xt::rng& r) {
    xf::mat4<T> m = xf::to_mat4(xf::normalize(xt::from_ld<T>(r.unit_quat())));
    for (int i = 0; i < 3; ++i) m[3][i] = uni<T>(r, -1, 1);
    return m;
}

template <class T>
bool same_bits(const xf::mat4<T>& a, const xf::mat4<T>& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}
template <class T>
std::string show(const xf::mat4<T>& m) {
    std::string s = "[";
    char buf[64];
    for (int i = 0; i < 4; ++i) {
        for (int c = 0; c < 4; ++c) {
            std::snprintf(buf, sizeof buf, "%s%.17g", c ? " " : "", static_cast<double>(m[c][i]));
            s += buf;
        }
        s += i < 3 ? "; " : "]";
    }
    return s;
}

template <class T>
lmat4 to_lmat4(const xf::mat4<T>& m) {
    return xt::to_lmatn(m);
}
// The element-wise absolute value |m|.
lmat4 abs_of(const lmat4& m) {
    lmat4 r;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) r.c[j][i] = std::fabs(m.c[j][i]);
    return r;
}
// max_ij |m_ij - ref_ij| / (eps scale_ij); an entry with a zero scale must be matched exactly
// (infinity otherwise); NaN gives NaN.
template <class T>
ld err_eps(const lmat4& ref, const lmat4& scale, const xf::mat4<T>& m) {
    ld e = 0;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const ld d = std::fabs(static_cast<ld>(m[j][i]) - ref.c[j][i]);
            if (d == 0) continue;
            e = xt::max_nan(e, scale.c[j][i] > 0 ? d / scale.c[j][i] : std::numeric_limits<ld>::infinity());
        }
    return e / xt::eps<T>();
}

template <class T>
xf::mat4<T> identity() {
    return xf::mat4<T>{};
}

} // namespace

template <class T>
class MatrixStack : public ::testing::Test {};
TYPED_TEST_SUITE(MatrixStack, xt::Scalars, xt::ScalarNames);

TYPED_TEST(MatrixStack, NewStackIsTheIdentityBaseAlone) {
    using T = TypeParam;
    const xf::matrix_stack<T> s;
    EXPECT_EQ(s.depth(), 0u);
    EXPECT_TRUE(same_bits(s.top(), identity<T>()));
    EXPECT_TRUE(same_bits(s.base(), identity<T>()));
    EXPECT_TRUE(same_bits(s.at(0), identity<T>()));
    EXPECT_TRUE(same_bits(s.at(7), identity<T>()));  // k > depth(): the base
    EXPECT_EQ(&s.top(), &s.base());
}

// One push at a time: the new top against the long double product of the old top and m, within
// gamma_4 of |top| |m| per entry; the old top stays at its level, bit for bit.
TYPED_TEST(MatrixStack, PushMakesTheTopTopTimesM) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(101);
    ld worst = 0;
    const ld tol = 2 * 1.01L;
    for (int trial = 0; trial < 200; ++trial) {
        xf::matrix_stack<T> s;
        if (trial % 2) s.reset(random_affine<T>(r));
        std::vector<xf::mat4<T>> tops{s.top()};
        for (int k = 0; k < 6; ++k) {
            const xf::mat4<T> m = (k + trial) % 3 == 0 ? random_general<T>(r) : random_affine<T>(r);
            const lmat4 a = to_lmat4(s.top()), b = to_lmat4(m);
            ASSERT_TRUE(s.push(m));
            ASSERT_EQ(s.depth(), static_cast<std::size_t>(k + 1));
            const ld e = err_eps(a * b, abs_of(a) * abs_of(b), s.top());
            worst = std::fmax(worst, e);
            EXPECT_LE(e, tol) << "trial " << trial << " push " << k << ": " << show(s.top());
            tops.push_back(s.top());
            for (std::size_t j = 0; j < tops.size(); ++j) EXPECT_TRUE(same_bits(s.at(j), tops[j])) << "level " << j;
        }
    }
    std::printf("[measured] %s: push(m) vs long double top * m, worst %.3Lf eps of |top| |m| (tolerance %.2Lf)\n",
                xt::type_name<T>(), worst, tol);
}

// A chain: the top after k pushes against the long double base * m1 * ... * mk, within
// (1 + gamma_4)^k - 1 of |base| |m1| ... |mk|.
TYPED_TEST(MatrixStack, TopIsTheProductOfTheBaseAndEverythingPushed) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(102);
    ld worst = 0;
    constexpr int kChain = 12;
    xf::matrix_stack<T> s;
    for (int trial = 0; trial < 100; ++trial) {
        const xf::mat4<T> base = random_affine<T>(r);
        s.reset(base);
        lmat4 ref = to_lmat4(base), scale = abs_of(ref);
        for (int k = 1; k <= kChain; ++k) {
            const xf::mat4<T> m = k % 4 == 0 ? random_general<T>(r) : random_affine<T>(r);
            ASSERT_TRUE(s.push(m));
            ref = ref * to_lmat4(m);
            scale = scale * abs_of(to_lmat4(m));
            const ld e = err_eps(ref, scale, s.top());
            worst = std::fmax(worst, e / k);
            EXPECT_LE(e, 2 * 1.01L * k) << "trial " << trial << " after " << k << " pushes";
        }
    }
    std::printf("[measured] %s: top after k pushes vs long double base * m1 * ... * mk, worst %.3Lf k eps of the "
                "element-wise |product| (tolerance 2.02 k)\n",
                xt::type_name<T>(), worst);
}

TYPED_TEST(MatrixStack, PushReplaceMakesTheTopMItself) {
    using T = TypeParam;
    xt::rng r(103);
    xf::matrix_stack<T> s;
    s.reset(random_affine<T>(r));
    const xf::mat4<T> base = s.top();
    const xf::mat4<T> a = random_affine<T>(r), m = random_general<T>(r), b = random_affine<T>(r);
    ASSERT_TRUE(s.push(a));
    const xf::mat4<T> after_a = s.top();
    ASSERT_TRUE(s.push_replace(m));
    EXPECT_EQ(s.depth(), 2u);
    EXPECT_TRUE(same_bits(s.top(), m));  // not after_a * m
    EXPECT_TRUE(same_bits(s.at(1), after_a));
    EXPECT_TRUE(same_bits(s.base(), base));
    // A push on top of a replaced level composes with the replacement.
    ASSERT_TRUE(s.push(b));
    const lmat4 ref = to_lmat4(m) * to_lmat4(b);
    EXPECT_LE(err_eps(ref, abs_of(to_lmat4(m)) * abs_of(to_lmat4(b)), s.top()), 2 * 1.01L);
    EXPECT_TRUE(s.pop());
    EXPECT_TRUE(same_bits(s.top(), m));
    EXPECT_TRUE(s.pop());
    EXPECT_TRUE(same_bits(s.top(), after_a));
    // push_replace on the base level saves the base.
    EXPECT_TRUE(s.pop());
    ASSERT_TRUE(s.push_replace(m));
    EXPECT_TRUE(same_bits(s.top(), m));
    EXPECT_TRUE(s.pop());
    EXPECT_TRUE(same_bits(s.top(), base));
}

TYPED_TEST(MatrixStack, PopOnTheBaseReturnsFalseAndChangesNothing) {
    using T = TypeParam;
    xt::rng r(104);
    xf::matrix_stack<T> s;
    EXPECT_FALSE(s.pop());
    EXPECT_EQ(s.depth(), 0u);
    EXPECT_TRUE(same_bits(s.top(), identity<T>()));
    const xf::mat4<T> base = random_affine<T>(r);
    s.reset(base);
    for (int k = 0; k < 5; ++k) ASSERT_TRUE(s.push(random_affine<T>(r)));
    for (int k = 0; k < 5; ++k) EXPECT_TRUE(s.pop());
    EXPECT_EQ(s.depth(), 0u);
    for (int k = 0; k < 3; ++k) {
        EXPECT_FALSE(s.pop());
        EXPECT_EQ(s.depth(), 0u);
        EXPECT_TRUE(same_bits(s.top(), base));
        EXPECT_TRUE(same_bits(s.base(), base));
    }
    // Still usable: a push after the refused pops composes on the base.
    const xf::mat4<T> m = random_affine<T>(r);
    ASSERT_TRUE(s.push(m));
    EXPECT_LE(err_eps(to_lmat4(base) * to_lmat4(m), abs_of(to_lmat4(base)) * abs_of(to_lmat4(m)), s.top()),
              2 * 1.01L);
}

TYPED_TEST(MatrixStack, ResetDropsEveryPushAndSetsTheBase) {
    using T = TypeParam;
    xt::rng r(105);
    xf::matrix_stack<T> s;
    for (int k = 0; k < 4; ++k) ASSERT_TRUE(s.push(random_affine<T>(r)));
    const xf::mat4<T> b = random_general<T>(r);
    s.reset(b);
    EXPECT_EQ(s.depth(), 0u);
    EXPECT_TRUE(same_bits(s.top(), b));
    EXPECT_TRUE(same_bits(s.base(), b));
    EXPECT_TRUE(same_bits(s.at(0), b));
    EXPECT_TRUE(same_bits(s.at(3), b));  // the old levels are gone: k > depth() reads the base
    EXPECT_FALSE(s.pop());
    const xf::mat4<T> m = random_affine<T>(r);
    ASSERT_TRUE(s.push(m));
    EXPECT_LE(err_eps(to_lmat4(b) * to_lmat4(m), abs_of(to_lmat4(b)) * abs_of(to_lmat4(m)), s.top()),
              2 * 1.01L);
    s.reset();  // the default: the identity
    EXPECT_EQ(s.depth(), 0u);
    EXPECT_TRUE(same_bits(s.top(), identity<T>()));
    EXPECT_TRUE(same_bits(s.base(), identity<T>()));
}

TYPED_TEST(MatrixStack, AtReadsEveryLevelAndTheBaseBeyondTheTop) {
    using T = TypeParam;
    xt::rng r(106);
    xf::matrix_stack<T> s;
    s.reset(random_affine<T>(r));
    std::vector<xf::mat4<T>> tops{s.top()};
    for (int k = 0; k < 9; ++k) {
        ASSERT_TRUE(k % 3 == 2 ? s.push_replace(random_general<T>(r)) : s.push(random_affine<T>(r)));
        tops.push_back(s.top());
    }
    ASSERT_EQ(s.depth(), 9u);
    for (std::size_t k = 0; k < tops.size(); ++k) EXPECT_TRUE(same_bits(s.at(k), tops[k])) << "level " << k;
    EXPECT_EQ(&s.at(9), &s.top());
    EXPECT_EQ(&s.at(0), &s.base());
    for (std::size_t k : {std::size_t{10}, std::size_t{11}, std::size_t{1000}, std::numeric_limits<std::size_t>::max()})
        EXPECT_TRUE(same_bits(s.at(k), tops[0])) << "k = " << k;
    // After pops the levels above the top read as the base, though the storage keeps them.
    EXPECT_TRUE(s.pop());
    EXPECT_TRUE(s.pop());
    EXPECT_TRUE(same_bits(s.at(8), tops[0]));
    EXPECT_TRUE(same_bits(s.at(9), tops[0]));
    EXPECT_TRUE(same_bits(s.at(7), tops[7]));
}

TYPED_TEST(MatrixStack, ReserveChangesNothingVisible) {
    using T = TypeParam;
    xt::rng r(107);
    xf::matrix_stack<T> s;
    EXPECT_TRUE(s.reserve(0));
    EXPECT_EQ(s.depth(), 0u);
    ASSERT_TRUE(s.push(random_affine<T>(r)));
    ASSERT_TRUE(s.push(random_affine<T>(r)));
    const xf::mat4<T> l1 = s.at(1), l2 = s.at(2);
    EXPECT_TRUE(s.reserve(1000));  // beyond what was used
    EXPECT_EQ(s.depth(), 2u);
    EXPECT_TRUE(same_bits(s.at(1), l1));
    EXPECT_TRUE(same_bits(s.at(2), l2));
    EXPECT_TRUE(same_bits(s.top(), l2));
    EXPECT_TRUE(s.reserve(1));  // below what is used
    EXPECT_EQ(s.depth(), 2u);
    EXPECT_TRUE(same_bits(s.top(), l2));
    std::vector<xf::mat4<T>> tops{s.at(0), l1, l2};
    for (int k = 0; k < 998; ++k) {
        ASSERT_TRUE(s.push(random_rigid<T>(r)));
        tops.push_back(s.top());
    }
    ASSERT_EQ(s.depth(), 1000u);
    for (std::size_t k = tops.size(); k-- > 1;) {
        ASSERT_TRUE(same_bits(s.top(), tops[k])) << "level " << k;
        ASSERT_TRUE(s.pop());
    }
    EXPECT_FALSE(s.pop());
    EXPECT_TRUE(same_bits(s.top(), tops[0]));
}

// 100,000 random steps (push 50%, push_replace 10%, pop 40%: the depth drifts up to about
// 2 10^4, with a pop on the base refused early on) against a shadow of the tops: every pop
// returns to the saved top bit for bit, every level reads back.
TYPED_TEST(MatrixStack, DeepRandomPushPopReturnsExactlyToEarlierTops) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(108);
    std::vector<xf::mat4<T>> pool;
    for (int k = 0; k < 64; ++k) pool.push_back(k % 8 == 7 ? random_affine<T>(r) : random_rigid<T>(r));
    xf::matrix_stack<T> s;
    s.reset(random_rigid<T>(r));
    std::vector<xf::mat4<T>> shadow{s.top()};
    std::size_t refused_pops = 0, max_depth = 0, mismatches = 0;
    for (int step = 0; step < 100000; ++step) {
        const ld u = r.uniform();
        const xf::mat4<T>& m = pool[static_cast<std::size_t>(r.uniform(0, 64)) % 64];
        if (u < 0.5L) {
            ASSERT_TRUE(s.push(m));
            shadow.push_back(s.top());
        } else if (u < 0.6L) {
            ASSERT_TRUE(s.push_replace(m));
            if (!same_bits(s.top(), m)) ++mismatches;
            shadow.push_back(m);
        } else {
            const bool popped = s.pop();
            EXPECT_EQ(popped, shadow.size() > 1);
            if (popped) {
                shadow.pop_back();
            } else {
                ++refused_pops;
            }
            if (!same_bits(s.top(), shadow.back())) ++mismatches;
        }
        ASSERT_EQ(s.depth(), shadow.size() - 1);
        max_depth = std::max(max_depth, s.depth());
        if (step % 1000 == 0) {
            for (std::size_t k = 0; k < shadow.size(); k += 1 + shadow.size() / 64)
                if (!same_bits(s.at(k), shadow[k])) ++mismatches;
        }
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_GT(max_depth, 5000u);
    EXPECT_GT(refused_pops, 0u);
    for (std::size_t k = shadow.size(); k-- > 1;) {
        if (!same_bits(s.top(), shadow[k])) ++mismatches;
        ASSERT_TRUE(s.pop());
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_FALSE(s.pop());
    EXPECT_TRUE(same_bits(s.top(), shadow[0]));
    std::printf("[measured] %s: 100000 random steps, max depth %zu, %zu pops on the base refused\n", xt::type_name<T>(),
                max_depth, refused_pops);
}

TYPED_TEST(MatrixStack, HundredThousandPushesThenPopsReturnExactly) {
    using T = TypeParam;
    xt::rng r(109);
    std::vector<xf::mat4<T>> pool;
    for (int k = 0; k < 32; ++k) pool.push_back(random_rigid<T>(r));
    xf::matrix_stack<T> s;
    constexpr std::size_t kDepth = 100000;
    std::vector<xf::mat4<T>> tops{s.top()};
    tops.reserve(kDepth + 1);
    for (std::size_t k = 0; k < kDepth; ++k) {
        ASSERT_TRUE(s.push(pool[k % pool.size()]));
        tops.push_back(s.top());
    }
    ASSERT_EQ(s.depth(), kDepth);
    std::size_t mismatches = 0;
    for (std::size_t k = 0; k <= kDepth; k += 997)
        if (!same_bits(s.at(k), tops[k])) ++mismatches;
    for (std::size_t k = kDepth; k > 0; --k) {
        if (!same_bits(s.top(), tops[k])) ++mismatches;
        ASSERT_TRUE(s.pop());
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_EQ(s.depth(), 0u);
    EXPECT_TRUE(same_bits(s.top(), identity<T>()));
    EXPECT_FALSE(s.pop());
}
