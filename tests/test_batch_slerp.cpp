// The batch slerp (include/xform/batch.hpp: slerps, with an array of parameters or one for every
// pair). What is proved:
//  - float, every element within kVsRef eps (absolute; unit quaternions) of a long double slerp
//    of the same inputs (the short path: q1 negated where q0 . q1 < 0) and within kVsScalar of
//    xform::slerp, for seeded random pairs (generic, close, nearly perpendicular in 4D, either
//    sign of the dot), t in [0, 1] and [-0.1, 1.1], n in {0, 1, 2, 3, 7, 63, 64, 65, 255, 1000}
//    at unaligned addresses; the worst cases are printed ([measured]); and within kVsGlm of a
//    glm::slerp loop on generic pairs (where GLM is right);
//  - the end points: t == 0 gives q0 and t == 1 the (possibly negated) q1, bit for bit;
//  - the edges off the fast path are slerp's, bit for bit, in any block position: both zero, tiny
//    and huge quaternions, |q0 - p|^2 underflowing while q0 != p, NaN and infinite components; on
//    the fast path q0 == +-q1 (the linear blend: bitwise where nothing fuses), one zero quaternion
//    and neighbours one ulp apart are within kVsScalar of slerp, and a NaN or infinite t gives NaN
//    in that element as slerp does; none of them changes the other elements;
//  - in place (out == q0, out == q1) gives the same bits as out of place, fallback elements
//    included; one parameter for
//    every pair gives the bits of the array form; double is the scalar loop; n == 0 with null
//    pointers; C++20: the span overloads.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <xform/batch.hpp>
#include <xform/glm.hpp>

#include "slerp_reference.hpp"
#include "xform_test.hpp"

namespace {

using ld = long double;
using xform::quat;

// The bounds asserted (eps of float, absolute: every component is at most 1 in magnitude).
// Against long double, per component q0_k w0 + p_k w1: the weights' relative error is the two
// sines' (1.56 ulp each, detail/sincos.hpp) and the division's (1/2); the arc tangent's 1.71 ulp
// of the angle moves both sines together, which the quotient sin(t omega) / sin(omega) cancels to
// first order (its sensitivity tw cot(tw) - w cot(w) is at most 1 and small where the angle is);
// |w0| + |w1| <= sqrt(2) for t in [0, 1]: about 3 in the worst alignment, 1.3-1.8 measured; asserted 4.
// Against the scalar function the same budget less libm's smaller errors on that side, plus the two
// call sites' contraction: asserted 4 (1.5-2 measured).
constexpr ld kVsRef = 4, kVsScalar = 4;
// Against a glm::slerp loop, where GLM is right (generic pairs: its acos loses digits only near
// q0 . q1 = 1, and it switches to an unnormalized lerp above 1 - eps): both within their bounds of
// the long double slerp, xform's 4 and GLM's (2.6 measured in tests/test_interpolate.cpp, 3 taken).
constexpr ld kVsGlm = kVsRef + 3;

constexpr std::size_t kSizes[] = {0, 1, 2, 3, 7, 63, 64, 65, 255, 1000};

std::array<ld, 4> comps(const quat<float>& q) {
    return {static_cast<ld>(q.x), static_cast<ld>(q.y), static_cast<ld>(q.z), static_cast<ld>(q.w)};
}
std::array<ld, 4> comps(const xt::lquat& q) { return {q.x, q.y, q.z, q.w}; }
xt::lquat to_lquat(const quat<float>& q) { return {static_cast<ld>(q.x), static_cast<ld>(q.y), static_cast<ld>(q.z), static_cast<ld>(q.w)}; }

ld err_eps(const std::array<ld, 4>& a, const std::array<ld, 4>& b) {
    ld w = 0;
    for (std::size_t i = 0; i < 4; ++i) w = xt::max_nan(w, std::fabs(a[i] - b[i]) / xt::eps<float>());
    return w;
}

bool same_bits(const quat<float>& a, const quat<float>& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool all_nan(const quat<float>& q) { return std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) && std::isnan(q.w); }
bool any_nan(const quat<float>& q) { return std::isnan(q.x) || std::isnan(q.y) || std::isnan(q.z) || std::isnan(q.w); }

/// The long double slerp along the short path of the float inputs.
xt::lquat slerp_ref(const quat<float>& q0, const quat<float>& q1, float t) {
    const xt::lquat a = to_lquat(q0), b = to_lquat(q1);
    return xt::lq::slerp_arc_ld(a, xt::lq::dot4(a, b) < 0 ? xt::lq::neg(b) : b, static_cast<ld>(t));
}

struct pairs {
    std::vector<quat<float>> q0, q1;
    std::vector<float> t;
};

/// Seeded pairs: a third generic, a third close (4D angle below 1e-2), a third nearly
/// perpendicular in 4D (rotations about pi apart), each q1 negated with probability 1/2.
pairs random_pairs(std::uint64_t seed, std::size_t n, ld t_lo, ld t_hi) {
    xt::rng r(seed);
    pairs p;
    for (std::size_t i = 0; i < n; ++i) {
        const xt::lquat a = r.unit_quat();
        xt::lquat b = r.unit_quat();
        if (i % 3 == 1) {  // close: a rotated by a small angle about a random axis
            const xt::lvec3 u = r.unit_vector();
            const ld h = r.uniform(1e-6L, 5e-3L);
            b = a * xt::lquat{u.x * std::sin(h), u.y * std::sin(h), u.z * std::sin(h), std::cos(h)};
        } else if (i % 3 == 2) {  // nearly perpendicular: half angle near pi/2
            const xt::lvec3 u = r.unit_vector();
            const ld h = xt::rng::pi() / 2 - r.uniform(-1e-2L, 1e-2L);
            b = a * xt::lquat{u.x * std::sin(h), u.y * std::sin(h), u.z * std::sin(h), std::cos(h)};
        }
        if (r.uniform() < 0.5L) b = xt::lq::neg(b);
        p.q0.push_back(xt::from_ld<float>(a));
        p.q1.push_back(xt::from_ld<float>(b));
        p.t.push_back(static_cast<float>(r.uniform(t_lo, t_hi)));
    }
    return p;
}

/// slerps on copies of the inputs one element past an aligned start (so not 16-byte aligned).
std::vector<quat<float>> run_unaligned(const pairs& p, std::size_t n) {
    std::vector<quat<float>> a(n + 1), b(n + 1), o(n + 2);
    std::vector<float> t(n + 1);
    std::copy_n(p.q0.begin(), n, a.begin() + 1);
    std::copy_n(p.q1.begin(), n, b.begin() + 1);
    std::copy_n(p.t.begin(), n, t.begin() + 1);
    xform::slerps(a.data() + 1, b.data() + 1, t.data() + 1, o.data() + 1, n);
    return std::vector<quat<float>>(o.begin() + 1, o.begin() + 1 + static_cast<std::ptrdiff_t>(n));
}

void check_random(ld t_lo, ld t_hi, const char* what) {
    const pairs p = random_pairs(51, 1000, t_lo, t_hi);
    ld wr = 0, ws = 0;
    std::size_t at_r = 0;
    for (const std::size_t n : kSizes) {
        const auto out = run_unaligned(p, n);
        for (std::size_t i = 0; i < n; ++i) {
            const ld er = err_eps(comps(out[i]), comps(slerp_ref(p.q0[i], p.q1[i], p.t[i])));
            const ld es = err_eps(comps(out[i]), comps(xform::slerp(p.q0[i], p.q1[i], p.t[i])));
            EXPECT_LE(er, kVsRef) << what << " element " << i << " of " << n << ", t = " << p.t[i];
            EXPECT_LE(es, kVsScalar) << what << " element " << i << " of " << n << ", t = " << p.t[i];
            if (er > wr) wr = er, at_r = i;
            ws = std::max(ws, es);
        }
    }
    std::printf("[measured] slerps (float, t in %s): %.3Lf eps vs long double (element %zu: q0 . q1 = %.6f, t = %.6f), %.3Lf vs "
                "slerp\n",
                what, wr, at_r, static_cast<double>(xform::dot(p.q0[at_r], p.q1[at_r])), static_cast<double>(p.t[at_r]), ws);
}

TEST(BatchSlerp, RandomPairsWithinBounds) {
    check_random(0, 1, "[0, 1]");
    check_random(-0.1L, 1.1L, "[-0.1, 1.1]");
}

TEST(BatchSlerp, AgreesWithAGlmLoopOnGenericPairs) {
    xt::rng r(58);
    std::vector<quat<float>> a, b;
    std::vector<float> t;
    while (a.size() < 2000) {
        const quat<float> q0 = xt::from_ld<float>(r.unit_quat()), q1 = xt::from_ld<float>(r.unit_quat());
        const float d = std::fabs(xform::dot(q0, q1));
        if (d < 1e-3f || d > 0.999f) continue;  // the sign of the dot unambiguous; away from GLM's lerp switch
        a.push_back(q0), b.push_back(q1), t.push_back(static_cast<float>(r.uniform(0, 1)));
    }
    std::vector<quat<float>> out(a.size());
    xform::slerps(a.data(), b.data(), t.data(), out.data(), out.size());
    ld w = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const quat<float> g = xform::from_glm(glm::slerp(xform::to_glm(a[i]), xform::to_glm(b[i]), t[i]));
        const ld e = err_eps(comps(out[i]), comps(g));
        EXPECT_LE(e, kVsGlm) << "element " << i;
        w = std::max(w, e);
    }
    std::printf("[measured] slerps against a glm::slerp loop (generic pairs, t in [0, 1]): %.3Lf eps\n", w);
}

TEST(BatchSlerp, EndPointsAreExact) {
    pairs p = random_pairs(52, 300, 0, 1);
    for (std::size_t i = 0; i < p.t.size(); ++i) p.t[i] = i % 2 == 0 ? 0.0f : 1.0f;
    const auto out = run_unaligned(p, p.t.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        const quat<float> want = p.t[i] == 0.0f ? p.q0[i] : (xform::dot(p.q0[i], p.q1[i]) < 0.0f ? -p.q1[i] : p.q1[i]);
        EXPECT_TRUE(same_bits(out[i], want)) << "element " << i << ", t = " << p.t[i];
    }
}

TEST(BatchSlerp, EdgesAreTheScalarFunction) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float big = std::numeric_limits<float>::max(), tiny = std::numeric_limits<float>::denorm_min();
    const quat<float> u = xform::normalize(quat<float>::from_xyzw(0.1f, -0.7f, 0.2f, 0.5f));
    const quat<float> v = xform::normalize(quat<float>::from_xyzw(-0.4f, 0.3f, 0.6f, 0.1f));
    const quat<float> zero = quat<float>::from_xyzw(0, 0, 0, 0);
    // rare: off the fast path, recomputed by slerp itself (bitwise); otherwise the fast path
    // (NaN where slerp gives NaN, else within kVsScalar; the exactly equal pairs take the linear
    // blend of both: bitwise where nothing fuses)
    enum class path { rare, fast, blend };
    struct edge {
        quat<float> q0, q1;
        float t;
        path how;
    };
    const std::vector<edge> edges = {
        {u, u, 0.3f, path::blend},   // the same: omega == 0, the linear blend
        {u, -u, 0.3f, path::blend},  // antipodal as 4-vectors: the same rotation, flipped to the same
        {u, zero, 0.4f, path::fast},  // one zero: |q0 - p| = |q0 + p| = |u|, on the fast path
        {zero, zero, 0.5f, path::rare},  // both zero: |q0 + p|^2 = 0
        {quat<float>::from_xyzw(tiny, 0, 0, 0), quat<float>::from_xyzw(0, tiny, 0, 0), 0.5f, path::rare},  // norms underflow
        // |q0 - p|^2 = 4e-60 underflows to 0 while q0 != p (the rescaled length in slerp)
        {quat<float>::from_xyzw(1e-30f, 0.6f, 0, 0.8f), quat<float>::from_xyzw(3e-30f, 0.6f, 0, 0.8f), 0.7f, path::rare},
        {u, quat<float>::from_xyzw(u.x, u.y, u.z, std::nextafter(u.w, 1.0f)), 0.25f, path::fast},  // one ulp apart
        {quat<float>::from_xyzw(big, 0, 0, 0), quat<float>::from_xyzw(0, big, 0, 0), 0.5f, path::rare},  // norms overflow
        {quat<float>::from_xyzw(1e30f, 0, 0, 1e30f), quat<float>::from_xyzw(0, 1e30f, 0, 1e30f), 0.7f, path::rare},
        {quat<float>::from_xyzw(nan, 0, 0, 1), v, 0.5f, path::rare},
        {u, quat<float>::from_xyzw(0, 0, nan, 1), 0.5f, path::rare},
        {quat<float>::from_xyzw(inf, 0, 0, 1), v, 0.5f, path::rare},
        {u, quat<float>::from_xyzw(0, 0, 0, -inf), 0.5f, path::rare},
        {u, v, nan, path::fast},
        {u, v, inf, path::fast},
        {u, v, -inf, path::fast},
    };
    for (const std::size_t at : {std::size_t{0}, std::size_t{63}, std::size_t{64}, std::size_t{99}}) {
        for (const edge& e : edges) {
            pairs p = random_pairs(54, 100, 0, 1);
            p.q0[at] = e.q0, p.q1[at] = e.q1, p.t[at] = e.t;
            std::vector<quat<float>> out(100);
            xform::slerps(p.q0.data(), p.q1.data(), p.t.data(), out.data(), out.size());
            const quat<float> want = xform::slerp(e.q0, e.q1, e.t);
            const bool bitwise = e.how == path::rare || (e.how == path::blend && !xt::kMayFuse);
            const bool nans = all_nan(out[at]) && all_nan(want);
            if (bitwise || any_nan(want)) {
                EXPECT_TRUE(same_bits(out[at], want) || nans)
                    << "at " << at << ": (" << out[at].x << ", " << out[at].y << ", " << out[at].z << ", " << out[at].w << ") vs ("
                    << want.x << ", " << want.y << ", " << want.z << ", " << want.w << ")";
            } else {
                EXPECT_LE(err_eps(comps(out[at]), comps(want)), kVsScalar) << "at " << at;
            }
            for (std::size_t i = 0; i < out.size(); ++i) {
                if (i != at) {
                    EXPECT_LE(err_eps(comps(out[i]), comps(slerp_ref(p.q0[i], p.q1[i], p.t[i]))), kVsRef) << i;
                }
            }
        }
    }
    // the exactly equal pair is exactly the linear blend (q0 (1 - t) + q0 t, rounded)
    std::vector<quat<float>> same(3, u), out(3);
    const float ts[3] = {0.0f, 0.5f, 1.0f};
    xform::slerps(same.data(), same.data(), ts, out.data(), 3);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(same_bits(out[i], u * (1.0f - ts[i]) + u * ts[i])) << i;
}

TEST(BatchSlerp, InPlaceAndOneParameter) {
    pairs p = random_pairs(55, 333, 0, 1);
    // a few elements on the fallback path (recomputed by slerp from the block's local copies)
    p.q0[5] = quat<float>::from_xyzw(std::numeric_limits<float>::quiet_NaN(), 0, 0, 1);
    p.q0[70] = quat<float>::from_xyzw(1e-30f, 0.6f, 0, 0.8f), p.q1[70] = quat<float>::from_xyzw(3e-30f, 0.6f, 0, 0.8f);
    p.q1[200] = quat<float>::from_xyzw(std::numeric_limits<float>::max(), 0, 0, 0);
    std::vector<quat<float>> out(p.q0.size());
    xform::slerps(p.q0.data(), p.q1.data(), p.t.data(), out.data(), out.size());
    std::vector<quat<float>> a = p.q0, b = p.q1;
    xform::slerps(a.data(), p.q1.data(), p.t.data(), a.data(), a.size());  // out == q0
    xform::slerps(p.q0.data(), b.data(), p.t.data(), b.data(), b.size());  // out == q1
    for (std::size_t i = 0; i < out.size(); ++i) {
        EXPECT_TRUE(same_bits(a[i], out[i]) || (all_nan(a[i]) && all_nan(out[i]))) << "out == q0, element " << i;
        EXPECT_TRUE(same_bits(b[i], out[i]) || (all_nan(b[i]) && all_nan(out[i]))) << "out == q1, element " << i;
    }
    for (const std::size_t i : {std::size_t{5}, std::size_t{70}, std::size_t{200}}) {
        const quat<float> want = xform::slerp(p.q0[i], p.q1[i], p.t[i]);
        EXPECT_TRUE(same_bits(a[i], want) || (all_nan(a[i]) && all_nan(want))) << "fallback element " << i << " in place";
    }
    const std::vector<float> ts(p.q0.size(), 0.37f);
    std::vector<quat<float>> one(p.q0.size()), arr(p.q0.size());
    xform::slerps(p.q0.data(), p.q1.data(), 0.37f, one.data(), one.size());
    xform::slerps(p.q0.data(), p.q1.data(), ts.data(), arr.data(), arr.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
        EXPECT_TRUE(same_bits(one[i], arr[i]) || (all_nan(one[i]) && all_nan(arr[i]))) << "one parameter, element " << i;
        if (i != 5 && i != 70 && i != 200) {
            EXPECT_LE(err_eps(comps(one[i]), comps(slerp_ref(p.q0[i], p.q1[i], 0.37f))), kVsRef) << i;
        }
    }
}

TEST(BatchSlerp, DoubleIsTheScalarLoop) {
    xt::rng r(56);
    std::vector<quat<double>> a, b, out(21), one(21);
    std::vector<double> t;
    for (int i = 0; i < 21; ++i) {
        a.push_back(xt::from_ld<double>(r.unit_quat()));
        b.push_back(xt::from_ld<double>(r.unit_quat()));
        t.push_back(static_cast<double>(r.uniform(-0.1L, 1.1L)));
    }
    xform::slerps(a.data(), b.data(), t.data(), out.data(), out.size());
    xform::slerps(a.data(), b.data(), 0.25, one.data(), one.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        XT_EXPECT_EQ_UP_TO_FMA(double, out[i], xform::slerp(a[i], b[i], t[i]), 2, 4);
        XT_EXPECT_EQ_UP_TO_FMA(double, one[i], xform::slerp(a[i], b[i], 0.25), 2, 4);
    }
}

TEST(BatchSlerp, ZeroCountWithNullPointers) {
    xform::slerps<float>(nullptr, nullptr, static_cast<const float*>(nullptr), nullptr, 0);
    xform::slerps<float>(nullptr, nullptr, 0.5f, nullptr, 0);
    xform::slerps<double>(nullptr, nullptr, static_cast<const double*>(nullptr), nullptr, 0);
    SUCCEED();
}

#if defined(__cpp_lib_span)
TEST(BatchSlerp, Spans) {
    const pairs p = random_pairs(57, 10, 0, 1);
    std::vector<quat<float>> out(10), ptr(10), one(10), shorter(9, quat<float>::from_xyzw(7, 7, 7, 7));
    using cspan = std::span<const quat<float>>;
    EXPECT_TRUE(xform::slerps(cspan(p.q0), cspan(p.q1), std::span<const float>(p.t), std::span<quat<float>>(out)));
    xform::slerps(p.q0.data(), p.q1.data(), p.t.data(), ptr.data(), 10);
    for (std::size_t i = 0; i < 10; ++i) EXPECT_TRUE(same_bits(out[i], ptr[i])) << i;
    EXPECT_TRUE(xform::slerps(cspan(p.q0), cspan(p.q1), 0.5f, std::span<quat<float>>(one)));
    const std::vector<float> halves(10, 0.5f);
    xform::slerps(p.q0.data(), p.q1.data(), halves.data(), ptr.data(), 10);
    for (std::size_t i = 0; i < 10; ++i) EXPECT_TRUE(same_bits(one[i], ptr[i])) << i;
    EXPECT_FALSE(xform::slerps(cspan(p.q0), cspan(p.q1), std::span<const float>(p.t), std::span<quat<float>>(shorter)));
    EXPECT_FALSE(xform::slerps(cspan(p.q0), cspan(p.q1), 0.5f, std::span<quat<float>>(shorter)));
    EXPECT_FALSE(xform::slerps(cspan(p.q0), cspan(p.q1).first(9), std::span<const float>(p.t), std::span<quat<float>>(out)));
    EXPECT_FALSE(xform::slerps(cspan(p.q0), cspan(p.q1), std::span<const float>(p.t).first(9), std::span<quat<float>>(out)));
    for (const auto& q : shorter) EXPECT_TRUE(same_bits(q, quat<float>::from_xyzw(7, 7, 7, 7)));
}
#endif

} // namespace
