// The mean of rotations (include/xform/average.hpp): Markley's chordal mean against a long double
// Markley mean (Jacobi in long double) of the same rounded inputs, and against closed forms: the
// mean of two rotations of equal weight is slerp(q0, q1, 1/2); about one axis it is the circular
// mean of the angles; in general it is the polar factor of sum w_i R(q_i) (the chordal L2 mean,
// long double Newton polar iteration). Then its invariances (a common rotation on either side,
// the signs of the inputs, the scale of the weights), degenerate inputs reported as ill-defined,
// and the documented fallbacks. The geodesic (Karcher) mean against a long double Karcher
// iteration, its zero-gradient condition, and about one axis the weighted arithmetic mean of the
// angles.
//
// Errors are rotation angles (radians) in eps of the tested type. Each bound is set a little
// above the worst case measured over seeds 1..60 (XFORM_TEST_SEED) with GCC 12 at -O2
// -march=x86-64-v3 (multiply-adds fused) and clang 16 with -ffp-contract=off; the measured float
// and double numbers are beside each bound.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <xform/average.hpp>
#include <xform/interpolate.hpp>

#include "core_support.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lmat3;
using xt::lquat;
using xt::lvec3;
using xt::record_measured, xt::str, xt::type_name, xt::worst_case;

template <class T>
using Q = xform::quat<T>;

constexpr ld kPi = xt::rng::pi();

template <class T>
class MeanRotation : public ::testing::Test {};
TYPED_TEST_SUITE(MeanRotation, xt::Scalars, xt::ScalarNames);
template <class T>
class MeanRotationGeodesic : public ::testing::Test {};
TYPED_TEST_SUITE(MeanRotationGeodesic, xt::Scalars, xt::ScalarNames);

// ---- long double references ------------------------------------------------------------------

lquat add(const lquat& a, const lquat& b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
lquat scaled(const lquat& a, ld s) { return {a.x * s, a.y * s, a.z * s, a.w * s}; }
lquat neg(const lquat& a) { return scaled(a, -1); }
ld dot4(const lquat& a, const lquat& b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
ld comp(const lquat& q, int i) { return i == 0 ? q.x : (i == 1 ? q.y : (i == 2 ? q.z : q.w)); }
lquat canonical_ld(const lquat& q) {
    if (q.w > 0) return q;
    if (q.w < 0) return neg(q);
    const ld s = q.x != 0 ? q.x : (q.y != 0 ? q.y : q.z);
    return s < 0 ? neg(q) : q;
}

/// Neumaier's compensated sum in long double (for the long sums of the references).
struct ld_sum {
    ld s = 0, c = 0;
    void add(ld y) {
        const ld t = s + y;
        c += std::fabs(s) >= std::fabs(y) ? (s - t) + y : (y - t) + s;
        s = t;
    }
    ld value() const { return s + c; }
};

struct ld_mean {
    lquat mean;
    ld gap = 0, largest = 0;
};

/// Markley's mean in long double: M = sum w q q^T (compensated sums), its eigen decomposition by
/// cyclic Jacobi to long double precision (rotations until every off-diagonal entry is below
/// eps_ld^2 tr M), the eigenvector of the largest eigenvalue, canonical.
ld_mean markley_ld(const std::vector<lquat>& q, const std::vector<ld>& w) {
    ld_sum s[4][4];
    for (std::size_t i = 0; i < q.size(); ++i)
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) s[r][c].add(w[i] * comp(q[i], r) * comp(q[i], c));
    ld a[4][4], v[4][4];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            a[r][c] = s[r][c].value();
            v[r][c] = r == c ? 1 : 0;
        }
    const ld tr = a[0][0] + a[1][1] + a[2][2] + a[3][3];
    const ld e = std::numeric_limits<ld>::epsilon();
    for (int sweep = 0; sweep < 100; ++sweep) {
        ld off = 0;
        for (int p = 0; p < 4; ++p)
            for (int c = p + 1; c < 4; ++c) off = std::fmax(off, std::fabs(a[p][c]));
        if (off <= e * e * tr) break;
        for (int p = 0; p < 3; ++p)
            for (int c = p + 1; c < 4; ++c) {
                if (a[p][c] == 0) continue;
                // the angle that zeroes a[p][c]: tan(2 phi) = 2 a_pc / (a_pp - a_cc)
                const ld phi = std::atan2(2 * a[p][c], a[p][p] - a[c][c]) / 2;
                const ld cs = std::cos(phi), sn = std::sin(phi);
                for (int k = 0; k < 4; ++k) {  // columns p, c of A G
                    const ld akp = a[k][p], akc = a[k][c];
                    a[k][p] = cs * akp + sn * akc;
                    a[k][c] = -sn * akp + cs * akc;
                }
                for (int k = 0; k < 4; ++k) {  // rows p, c of G^T (A G)
                    const ld apk = a[p][k], ack = a[c][k];
                    a[p][k] = cs * apk + sn * ack;
                    a[c][k] = -sn * apk + cs * ack;
                }
                a[p][c] = a[c][p] = 0;
                for (int k = 0; k < 4; ++k) {
                    const ld vkp = v[k][p], vkc = v[k][c];
                    v[k][p] = cs * vkp + sn * vkc;
                    v[k][c] = -sn * vkp + cs * vkc;
                }
            }
    }
    int i1 = 0;
    for (int i = 1; i < 4; ++i)
        if (a[i][i] > a[i1][i1]) i1 = i;
    ld l2 = -1e300L;
    for (int i = 0; i < 4; ++i)
        if (i != i1) l2 = std::fmax(l2, a[i][i]);
    ld_mean r;
    r.mean = canonical_ld(xt::normalize(lquat{v[0][i1], v[1][i1], v[2][i1], v[3][i1]}));
    r.gap = (a[i1][i1] - l2) / tr;
    r.largest = a[i1][i1] / tr;
    return r;
}

/// The polar factor of a long double matrix with det > 0 by Newton's iteration
/// X <- (X + X^-T) / 2 (Higham 1986), to long double precision.
lmat3 polar_ld(lmat3 x) {
    for (int it = 0; it < 100; ++it) {
        const ld d = xt::det(x);
        lmat3 cof;  // X^-T = cofactor(X) / det
        for (int j = 0; j < 3; ++j) cof.c[j] = xt::cross(x.c[(j + 1) % 3], x.c[(j + 2) % 3]) / d;
        lmat3 nx = (x + cof) * 0.5L;
        ld change = 0;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) change = std::fmax(change, std::fabs(nx.at(r, c) - x.at(r, c)));
        x = nx;
        if (change <= 4 * std::numeric_limits<ld>::epsilon()) break;
    }
    return x;
}

/// The geodesic (Karcher) mean in long double: Gauss-Newton from the long double Markley mean,
/// m <- m exp(sum w log(m^-1 q) / sum w), 200 updates or until an update is below 1e-19 rad.
lvec3 log_ld(const lquat& q0) {
    const lquat q = canonical_ld(q0);
    const ld vn = xt::length(q.vec());
    if (vn == 0) return {0, 0, 0};
    return q.vec() * (2 * std::atan2(vn, q.w) / vn);
}
lquat karcher_ld(const std::vector<lquat>& q, const std::vector<ld>& w) {
    lquat m = markley_ld(q, w).mean;
    for (int it = 0; it < 200; ++it) {
        ld_sum g[3], ws;
        for (std::size_t i = 0; i < q.size(); ++i) {
            const lvec3 d = log_ld(xt::conj(m) * q[i]);
            g[0].add(w[i] * d.x);
            g[1].add(w[i] * d.y);
            g[2].add(w[i] * d.z);
            ws.add(w[i]);
        }
        const lvec3 step = lvec3{g[0].value(), g[1].value(), g[2].value()} / ws.value();
        m = xt::normalize(m * xt::exp_lquat(step));
        if (xt::length(step) < 1e-19L) break;
    }
    return canonical_ld(m);
}

/// |sum w log(m^-1 q_i)| / sum w at m, in long double: the Karcher gradient.
ld karcher_gradient_ld(const std::vector<lquat>& q, const std::vector<ld>& w, const lquat& m) {
    ld_sum g[3], ws;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const lvec3 d = log_ld(xt::conj(m) * q[i]);
        g[0].add(w[i] * d.x);
        g[1].add(w[i] * d.y);
        g[2].add(w[i] * d.z);
        ws.add(w[i]);
    }
    return xt::length(lvec3{g[0].value(), g[1].value(), g[2].value()}) / ws.value();
}

// ---- input sets --------------------------------------------------------------------------------

/// Rotations rounded to T with their weights, and the same rounded values in long double.
template <class T>
struct rotation_set {
    std::vector<Q<T>> q;
    std::vector<T> w;
    std::vector<lquat> ql;
    std::vector<ld> wl;
    void push(const lquat& r, ld weight) {
        q.push_back(xt::from_ld<T>(r));
        w.push_back(static_cast<T>(weight));
        ql.push_back(xt::to_ld(q.back()));
        wl.push_back(static_cast<ld>(w.back()));
    }
    std::size_t size() const { return q.size(); }
};

/// n rotations about a random centre: centre * exp(sigma g), g standard normal (sigma < 0:
/// uniformly random rotations), each with a random sign; weights uniform in [0.05, 1), or all 1.
template <class T>
rotation_set<T> cluster(xt::rng& r, std::size_t n, ld sigma, bool weighted) {
    rotation_set<T> s;
    const lquat centre = r.unit_quat();
    for (std::size_t i = 0; i < n; ++i) {
        lquat q = sigma < 0 ? r.unit_quat() : centre * xt::exp_lquat(lvec3{r.normal(), r.normal(), r.normal()} * sigma);
        if (r.uniform() < 0.5L) q = neg(q);
        s.push(q, weighted ? r.uniform(0.05L, 1) : 1);
    }
    return s;
}

// One compiled copy of each function for the bit-for-bit comparisons: where the target has FMA,
// two inlined call sites may be contracted into multiply-adds differently (xt::kMayFuse), and the
// identities asserted bitwise (signs, power-of-two weights) hold for one compiled call.
#if defined(__GNUC__) || defined(__clang__)
#define XT_NOINLINE __attribute__((noinline))
#else
#define XT_NOINLINE
#endif
template <class T>
XT_NOINLINE xform::mean_rotation_result<T> chordal(const Q<T>* q, const T* w, std::size_t n) {
    return xform::mean_rotation(q, w, n);
}
template <class T>
XT_NOINLINE xform::mean_rotation_result<T> chordal(const Q<T>* q, std::size_t n) {
    return xform::mean_rotation(q, n);
}
template <class T>
XT_NOINLINE xform::geodesic_mean_result<T> geodesic(const Q<T>* q, const T* w, std::size_t n, int iterations) {
    return xform::mean_rotation_geodesic(q, w, n, iterations);
}

template <class T>
ld dist_eps(const lquat& ref, const Q<T>& q) {
    return xt::quat_rotation_distance(ref, q) / xt::eps<T>();
}
template <class T>
bool canonical_w(const Q<T>& q) {
    return q.w > 0 || (q.w == 0 && !std::signbit(q.w));
}
template <class T>
bool all_nan(const Q<T>& q) {
    return std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) && std::isnan(q.w);
}
template <class T>
bool bitwise_same(const xform::mean_rotation_result<T>& a, const xform::mean_rotation_result<T>& b) {
    return a.mean == b.mean && a.eigenvalue_gap == b.eigenvalue_gap && a.largest_eigenvalue == b.largest_eigenvalue &&
           a.status == b.status;
}
template <class T>
bool bitwise_equal_geodesic(const xform::geodesic_mean_result<T>& a, const xform::geodesic_mean_result<T>& b) {
    return a.mean == b.mean && a.last_step == b.last_step && a.iterations == b.iterations && a.status == b.status;
}
template <class T>
bool is_identity_fallback(const xform::mean_rotation_result<T>& r) {
    return r.mean == Q<T>() && r.eigenvalue_gap == T(0) && r.largest_eigenvalue == T(0);
}

// ---- Markley's mean against long double ---------------------------------------------------------

// Clusters of 1 to 1000 rotations, spread 0 to 2 radians and uniformly random, weighted and not.
// Where the eigenvalue gap is at least 0.5 (spread up to about 0.5 rad) the mean is within a few
// eps; everywhere the error times the gap (the conditioning) stays within a few eps, and so do
// the reported gap and largest eigenvalue.
TYPED_TEST(MeanRotation, MatchesLongDoubleMarkley) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1);
    worst_case conc, cond, gap, lar, unit;
    int ill = 0, total = 0;
    for (const std::size_t n : std::initializer_list<std::size_t>{1, 2, 3, 4, 7, 20, 100, 1000})
        for (const ld sigma : {0.0L, 1e-6L, 1e-3L, 0.1L, 0.5L, 1.0L, 2.0L, -1.0L})
            for (const bool weighted : {false, true})
                for (int trial = 0; trial < 3; ++trial) {
                    const rotation_set<T> s = cluster<T>(r, n, sigma, weighted);
                    const xform::mean_rotation_result<T> m =
                        weighted ? xform::mean_rotation(s.q.data(), s.w.data(), n) : xform::mean_rotation(s.q.data(), n);
                    const ld_mean ref = markley_ld(s.ql, s.wl);
                    const auto where = [&] {
                        return "n " + str(n) + " sigma " + str(static_cast<double>(sigma)) + (weighted ? " weighted" : "") +
                               " gap " + str(static_cast<double>(ref.gap));
                    };
                    ++total;
                    ASSERT_TRUE(canonical_w(m.mean)) << where();
                    unit.add(xt::unit_norm_error(m.mean) / xt::eps<T>(), where);
                    gap.add(std::fabs(static_cast<ld>(m.eigenvalue_gap) - ref.gap) / xt::eps<T>(), where);
                    lar.add(std::fabs(static_cast<ld>(m.largest_eigenvalue) - ref.largest) / xt::eps<T>(), where);
                    const ld threshold = std::sqrt(xt::eps<T>());
                    if (ref.gap > 1.01L * threshold) {
                        EXPECT_EQ(m.status, xform::mean_status::ok) << where();
                    }
                    if (ref.gap < 0.99L * threshold) {
                        EXPECT_EQ(m.status, xform::mean_status::ill_defined) << where();
                        ++ill;
                        continue;  // the mean is arbitrary
                    }
                    const ld err = dist_eps(ref.mean, m.mean);
                    if (ref.gap >= 0.5L) conc.add(err, where);
                    cond.add(err * ref.gap, where);
                }
    record_measured(std::string("mean_rotation vs long double Markley, gap >= 0.5, ") + type_name<T>(), conc.err);
    record_measured(std::string("mean_rotation vs long double Markley, error * gap, ") + type_name<T>(), cond.err);
    record_measured(std::string("mean_rotation eigenvalue_gap, ") + type_name<T>(), gap.err);
    record_measured(std::string("mean_rotation largest_eigenvalue, ") + type_name<T>(), lar.err);
    record_measured(std::string("mean_rotation |1 - |q||, ") + type_name<T>(), unit.err);
    std::printf("[measured] %d of %d sets ill-defined\n", ill, total);
    XT_EXPECT_EPS(T, conc.err * xt::eps<T>(), 3) << conc.where;   // measured 2.02 f, 2.05 d
    XT_EXPECT_EPS(T, cond.err * xt::eps<T>(), 3) << cond.where;   // measured 2.02 f, 2.05 d
    XT_EXPECT_EPS(T, gap.err * xt::eps<T>(), 4) << gap.where;     // measured 2.91 f, 3.50 d
    XT_EXPECT_EPS(T, lar.err * xt::eps<T>(), 3) << lar.where;     // measured 2.28 f, 2.57 d
    XT_EXPECT_EPS(T, unit.err * xt::eps<T>(), 2) << unit.where;   // measured 1.40 f, 1.28 d
}

// A single rotation (over the angle regimes) and 1000 copies of one are their own mean, with a
// gap of 1 and a largest eigenvalue of 1.
TYPED_TEST(MeanRotation, SingleRotationIsItsOwnMean) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(2);
    worst_case one, many, g;
    for (const T angle : xt::angle_regimes<T>())
        for (const lvec3& axis : xt::axis_regimes<T>(r, 3)) {
            const lquat ql = xt::axis_angle_lquat(axis, static_cast<ld>(angle));
            const Q<T> q = xt::from_ld<T>(ql);
            const lquat ref = canonical_ld(xt::normalize(xt::to_ld(q)));
            const auto where = [&] { return "angle " + str(angle) + " axis " + str(axis); };
            const xform::mean_rotation_result<T> m1 = xform::mean_rotation(&q, 1);
            ASSERT_EQ(m1.status, xform::mean_status::ok) << where();
            one.add(dist_eps(ref, m1.mean), where);
            g.add(std::fabs(1 - static_cast<ld>(m1.eigenvalue_gap)) / xt::eps<T>(), where);
            g.add(std::fabs(1 - static_cast<ld>(m1.largest_eigenvalue)) / xt::eps<T>(), where);
            const std::vector<Q<T>> copies(1000, q);
            const std::vector<T> w(1000, T(0.3));
            const xform::mean_rotation_result<T> mm = xform::mean_rotation(copies.data(), w.data(), copies.size());
            ASSERT_EQ(mm.status, xform::mean_status::ok) << where();
            many.add(dist_eps(ref, mm.mean), where);
        }
    record_measured(std::string("mean of one rotation, ") + type_name<T>(), one.err);
    record_measured(std::string("mean of 1000 copies, ") + type_name<T>(), many.err);
    record_measured(std::string("mean of one rotation: gap and largest eigenvalue 1, ") + type_name<T>(), g.err);
    XT_EXPECT_EPS(T, one.err * xt::eps<T>(), 2.5) << one.where;  // measured 1.54 f, 2.02 d
    XT_EXPECT_EPS(T, many.err * xt::eps<T>(), 3) << many.where;  // measured 1.95 f, 2.16 d
    XT_EXPECT_EPS(T, g.err * xt::eps<T>(), 3) << g.where;        // measured 2.00 f, 2.50 d
}

// Two rotations of equal weight: the mean is slerp(q0, q1, 1/2) = (q0 + q1') / |q0 + q1'| (q1'
// = q1 with the sign of q0 . q1), the gap is |q0 . q1| = cos(theta / 2), for relative angles theta
// from 0 to 2 pi (beyond pi the short path flips q1). Error within a few eps / gap; pi apart the
// mean is ill-defined.
TYPED_TEST(MeanRotation, TwoOfEqualWeightIsSlerpHalf) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(3);
    worst_case vs_ref, vs_slerp, gap;
    std::vector<ld> thetas = {0, 1e-20L, 1e-8L, 1e-4L, 1e-2L, 0.5L, 1, 2, 3, kPi - 1e-2L, kPi - 1e-4L, kPi + 1e-3L, 4, 6, 2 * kPi - 1e-3L};
    for (const ld th : thetas)
        for (const lvec3& axis : xt::axis_regimes<T>(r, 4))
            for (int trial = 0; trial < 3; ++trial) {
                rotation_set<T> s;
                const lquat q0 = r.unit_quat();
                s.push(q0, 0.7L);
                s.push(q0 * xt::axis_angle_lquat(axis, th), 0.7L);
                const ld d = dot4(s.ql[0], s.ql[1]);
                const lquat ref = canonical_ld(xt::normalize(add(s.ql[0], d < 0 ? neg(s.ql[1]) : s.ql[1])));
                const ld gap_ref = std::fabs(d) / (dot4(s.ql[0], s.ql[0]) + dot4(s.ql[1], s.ql[1])) * 2;
                const auto where = [&] { return "theta " + str(static_cast<double>(th)) + " axis " + str(axis); };
                const xform::mean_rotation_result<T> m = xform::mean_rotation(s.q.data(), s.w.data(), 2);
                if (gap_ref < std::sqrt(xt::eps<T>())) {  // float, pi - 1e-4 apart
                    EXPECT_EQ(m.status, xform::mean_status::ill_defined) << where();
                    continue;
                }
                ASSERT_EQ(m.status, xform::mean_status::ok) << where();
                gap.add(std::fabs(static_cast<ld>(m.eigenvalue_gap) - gap_ref) / xt::eps<T>(), where);
                vs_ref.add(dist_eps(ref, m.mean) * gap_ref, where);
                vs_slerp.add(xt::quat_rotation_distance(xt::to_ld(xform::slerp(s.q[0], s.q[1], T(0.5))), m.mean) /
                                 xt::eps<T>() * gap_ref,
                             where);
            }
    record_measured(std::string("mean of two vs long double (q0 + q1) / |q0 + q1|, error * gap, ") + type_name<T>(), vs_ref.err);
    record_measured(std::string("mean of two vs xform::slerp(q0, q1, 1/2), error * gap, ") + type_name<T>(), vs_slerp.err);
    record_measured(std::string("mean of two: gap vs |q0 . q1|, ") + type_name<T>(), gap.err);
    XT_EXPECT_EPS(T, vs_ref.err * xt::eps<T>(), 3) << vs_ref.where;      // measured 2.10 f, 2.19 d
    XT_EXPECT_EPS(T, vs_slerp.err * xt::eps<T>(), 4) << vs_slerp.where;  // measured 2.57 f, 2.79 d
    XT_EXPECT_EPS(T, gap.err * xt::eps<T>(), 4) << gap.where;            // measured 3.02 f, 3.00 d
}

// Rotations about one coordinate axis: M is zero outside the (axis, w) block, whose top
// eigenvector has the half angle psi = atan2(2 sum w s c, sum w (c^2 - s^2)) / 2 (s, c the
// rounded sin and cos of the half angles): the circular mean of the angles,
// atan2(sum w sin theta_i, sum w cos theta_i). The mean stays exactly on the axis.
TYPED_TEST(MeanRotation, AboutOneAxisIsTheCircularMean) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(4);
    worst_case err, gap;
    for (int axis = 0; axis < 3; ++axis)
        for (const ld sigma : {1e-8L, 1e-4L, 1e-2L, 0.3L, 1.0L, 2.0L})
            for (const std::size_t n : std::initializer_list<std::size_t>{2, 5, 50})
                for (int trial = 0; trial < 4; ++trial) {
                    rotation_set<T> s;
                    const ld theta0 = r.uniform(-kPi, kPi);
                    for (std::size_t i = 0; i < n; ++i) {
                        const ld th = theta0 + sigma * r.uniform(-1, 1);
                        lvec3 ax{0, 0, 0};
                        ax[axis] = 1;
                        s.push(xt::axis_angle_lquat(ax, th), r.uniform(0.05L, 1));
                    }
                    ld ss = 0, sc = 0, cc = 0;
                    for (std::size_t i = 0; i < n; ++i) {
                        const ld sn = comp(s.ql[i], axis), cs = s.ql[i].w;
                        ss += s.wl[i] * sn * sn;
                        sc += s.wl[i] * sn * cs;
                        cc += s.wl[i] * cs * cs;
                    }
                    const ld psi = std::atan2(2 * sc, cc - ss) / 2;
                    lvec3 v{0, 0, 0};
                    v[axis] = std::sin(psi);
                    const lquat ref = canonical_ld(xt::make_lquat(v, std::cos(psi)));
                    const ld gap_ref = std::hypot(cc - ss, 2 * sc) / (cc + ss);
                    const auto where = [&] {
                        return "axis " + str(axis) + " sigma " + str(static_cast<double>(sigma)) + " n " + str(n) +
                               " gap " + str(static_cast<double>(gap_ref));
                    };
                    const xform::mean_rotation_result<T> m = xform::mean_rotation(s.q.data(), s.w.data(), n);
                    for (int i = 0; i < 3; ++i) {
                        if (i != axis) {
                            EXPECT_EQ(m.mean.xyzw()[i], T(0)) << where();
                        }
                    }
                    gap.add(std::fabs(static_cast<ld>(m.eigenvalue_gap) - gap_ref) / xt::eps<T>(), where);
                    if (gap_ref < std::sqrt(xt::eps<T>())) continue;
                    err.add(dist_eps(ref, m.mean) * gap_ref, where);
                }
    record_measured(std::string("mean about one axis vs the circular mean, error * gap, ") + type_name<T>(), err.err);
    record_measured(std::string("mean about one axis: gap vs the resultant length, ") + type_name<T>(), gap.err);
    XT_EXPECT_EPS(T, err.err * xt::eps<T>(), 3) << err.where;  // measured 2.10 f, 1.91 d
    XT_EXPECT_EPS(T, gap.err * xt::eps<T>(), 3) << gap.where;  // measured 2.50 f, 2.23 d
}

// The chordal L2 mean: the rotation nearest sum w_i R(q_i) (its polar factor, long double Newton
// iteration) is Markley's mean.
TYPED_TEST(MeanRotation, IsThePolarFactorOfTheMeanMatrix) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(5);
    worst_case err;
    for (const ld sigma : {1e-3L, 0.1L, 0.5L, 1.0L})
        for (const std::size_t n : std::initializer_list<std::size_t>{2, 3, 10, 100})
            for (int trial = 0; trial < 4; ++trial) {
                const rotation_set<T> s = cluster<T>(r, n, sigma, true);
                lmat3 sum;
                for (int c = 0; c < 3; ++c) sum.c[c] = {0, 0, 0};
                for (std::size_t i = 0; i < n; ++i) sum = sum + xt::to_lmat3(s.ql[i]) * s.wl[i];
                if (!(xt::det(sum) > 0)) continue;
                const lmat3 polar = polar_ld(sum);
                const ld_mean ref = markley_ld(s.ql, s.wl);
                const xform::mean_rotation_result<T> m = xform::mean_rotation(s.q.data(), s.w.data(), n);
                const auto where = [&] { return "sigma " + str(static_cast<double>(sigma)) + " n " + str(n); };
                ASSERT_EQ(m.status, xform::mean_status::ok) << where();
                err.add(xt::rotation_distance(polar, xt::to_lmat3(xt::to_ld(m.mean))) / xt::eps<T>() * ref.gap, where);
            }
    record_measured(std::string("mean_rotation vs polar factor of sum w R, error * gap, ") + type_name<T>(), err.err);
    XT_EXPECT_EPS(T, err.err * xt::eps<T>(), 3) << err.where;  // measured 1.97 f, 2.04 d
}

// ---- invariances -------------------------------------------------------------------------------

// mean(a q_i b) == a mean(q_i) b: a common rotation on either side commutes with the mean.
TYPED_TEST(MeanRotation, CommutesWithACommonRotation) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(6);
    worst_case err;
    for (const ld sigma : {1e-3L, 0.3L, 1.0L})
        for (const std::size_t n : std::initializer_list<std::size_t>{2, 10, 100})
            for (int trial = 0; trial < 6; ++trial) {
                const rotation_set<T> s = cluster<T>(r, n, sigma, true);
                const Q<T> a = xt::random_unit_quat<T>(r), b = trial % 2 ? xt::random_unit_quat<T>(r) : Q<T>();
                std::vector<Q<T>> moved(n);
                for (std::size_t i = 0; i < n; ++i) moved[i] = a * s.q[i] * b;
                const xform::mean_rotation_result<T> m0 = xform::mean_rotation(s.q.data(), s.w.data(), n);
                const xform::mean_rotation_result<T> m1 = xform::mean_rotation(moved.data(), s.w.data(), n);
                const auto where = [&] { return "sigma " + str(static_cast<double>(sigma)) + " n " + str(n); };
                ASSERT_TRUE(m0.ok() && m1.ok()) << where();
                err.add(xt::quat_rotation_distance(xt::to_ld(a) * xt::to_ld(m0.mean) * xt::to_ld(b), m1.mean) / xt::eps<T>() *
                            static_cast<ld>(m0.eigenvalue_gap),
                        where);
            }
    record_measured(std::string("mean(a q b) vs a mean(q) b, error * gap, ") + type_name<T>(), err.err);
    XT_EXPECT_EPS(T, err.err * xt::eps<T>(), 4) << err.where;  // measured 3.12 f, 2.60 d
}

// Flipping the sign of any q_i changes nothing, bit for bit (M is the same).
TYPED_TEST(MeanRotation, IgnoresTheSignsOfTheInputs) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7);
    for (const ld sigma : {0.01L, 0.5L, -1.0L})
        for (const std::size_t n : std::initializer_list<std::size_t>{1, 2, 5, 50}) {
            const rotation_set<T> s = cluster<T>(r, n, sigma, true);
            std::vector<Q<T>> flipped = s.q;
            for (std::size_t i = 0; i < n; ++i)
                if (r.uniform() < 0.5L || i == 0) flipped[i] = -flipped[i];
            EXPECT_TRUE(bitwise_same(chordal(s.q.data(), s.w.data(), n), chordal(flipped.data(), s.w.data(), n)))
                << "n " << n;
            EXPECT_TRUE(bitwise_same(chordal(s.q.data(), n), chordal(flipped.data(), n))) << "n " << n;
        }
}

// Weights matter only up to a common factor: a power of two gives the same bits (the weights are
// scaled exactly), denormal and near-overflow weights included; any other factor moves the mean by
// the rounding of the scaled weights only.
TYPED_TEST(MeanRotation, WeightsMatterOnlyUpToAFactor) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(8);
    const bool f = std::is_same_v<T, float>;
    worst_case err;
    for (const ld sigma : {0.01L, 0.5L, 1.0L})
        for (const std::size_t n : std::initializer_list<std::size_t>{2, 5, 50}) {
            const rotation_set<T> s = cluster<T>(r, n, sigma, false);
            std::vector<T> w(n);
            for (std::size_t i = 0; i < n; ++i) w[i] = static_cast<T>(1 + std::floor(r.uniform(0, 1000)));  // integers
            const xform::mean_rotation_result<T> m = chordal(s.q.data(), w.data(), n);
            // powers of two, down to denormal weights (integers below 2^10 times 2^-1070 or 2^-140
            // are exact) and up to 2^1013 or 2^117 (below the largest finite)
            for (const int e : f ? std::vector<int>{-140, -100, -3, 1, 60, 117} : std::vector<int>{-1070, -600, -3, 1, 500, 1013}) {
                std::vector<T> ws(n);
                for (std::size_t i = 0; i < n; ++i) ws[i] = std::ldexp(w[i], e);
                EXPECT_TRUE(bitwise_same(m, chordal(s.q.data(), ws.data(), n))) << "2^" << e << " n " << n;
            }
            for (const ld c : {3.7L, 1e-3L, 1e20L, 1e-25L}) {
                std::vector<T> ws(n);
                for (std::size_t i = 0; i < n; ++i) ws[i] = static_cast<T>(static_cast<ld>(w[i]) * c);
                const xform::mean_rotation_result<T> mc = xform::mean_rotation(s.q.data(), ws.data(), n);
                ASSERT_TRUE(mc.ok());
                err.add(xt::quat_rotation_distance(xt::to_ld(m.mean), mc.mean) / xt::eps<T>() * static_cast<ld>(m.eigenvalue_gap),
                        [&] { return "factor " + str(static_cast<double>(c)) + " n " + str(n); });
            }
        }
    record_measured(std::string("mean with weights times c vs weights, error * gap, ") + type_name<T>(), err.err);
    XT_EXPECT_EPS(T, err.err * xt::eps<T>(), 3) << err.where;  // measured 2.40 f, 2.32 d
}

// The unweighted form is the weighted form with weights 1 (up to multiply-add contraction).
TYPED_TEST(MeanRotation, UnweightedIsUnitWeights) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(9);
    for (const std::size_t n : std::initializer_list<std::size_t>{1, 3, 30}) {
        const rotation_set<T> s = cluster<T>(r, n, 0.4L, false);
        const std::vector<T> ones(n, T(1));
        const xform::mean_rotation_result<T> a = xform::mean_rotation(s.q.data(), n);
        const xform::mean_rotation_result<T> b = xform::mean_rotation(s.q.data(), ones.data(), n);
        XT_EXPECT_EQ_UP_TO_FMA(T, a.mean, b.mean, 1.0L, 4);
        XT_EXPECT_EQ_UP_TO_FMA(T, a.eigenvalue_gap, b.eigenvalue_gap, 1.0L, 4);
        EXPECT_EQ(a.status, b.status);
    }
}

// ---- degenerate input and edges ------------------------------------------------------------------

// Two rotations of equal weight pi apart (about random and coordinate axes): the top eigenvalue
// is repeated, the gap at rounding level, the status ill_defined; the mean is still a unit,
// canonical quaternion. The identity and the three half turns (M = I / 4 exactly): gap exactly 0,
// largest eigenvalue exactly 1/4; turned by random rotations on both sides (a q_i b, rounded),
// still ill_defined. With
// unequal weights pi apart the mean is the heavier one, gap 1/3.
TYPED_TEST(MeanRotation, ReportsAnIllDefinedMean) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(10);
    worst_case gap, heavy, third, moved_gap;
    for (const lvec3& axis : xt::axis_regimes<T>(r, 8)) {
        rotation_set<T> s;
        const lquat q0 = r.unit_quat();
        s.push(q0, 1);
        s.push(q0 * xt::axis_angle_lquat(axis, kPi), 1);
        const xform::mean_rotation_result<T> m = xform::mean_rotation(s.q.data(), s.w.data(), 2);
        const auto where = [&] { return "axis " + str(axis); };
        EXPECT_EQ(m.status, xform::mean_status::ill_defined) << where();
        EXPECT_LE(xt::unit_norm_error(m.mean) / xt::eps<T>(), 2) << where();
        EXPECT_TRUE(canonical_w(m.mean)) << where();
        const ld_mean ref = markley_ld(s.ql, s.wl);
        gap.add(std::fabs(static_cast<ld>(m.eigenvalue_gap) - ref.gap) / xt::eps<T>(), where);
        EXPECT_LE(ref.gap, 4 * xt::eps<T>()) << where();  // the inputs themselves are this degenerate
        // unequal weights: the heavier rotation, gap 1/3, largest 2/3
        rotation_set<T> u = s;
        u.w[1] = T(2);
        u.wl[1] = 2;
        const xform::mean_rotation_result<T> mu = xform::mean_rotation(u.q.data(), u.w.data(), 2);
        EXPECT_EQ(mu.status, xform::mean_status::ok) << where();
        const lquat heavy_ref = markley_ld(u.ql, u.wl).mean;
        heavy.add(dist_eps(heavy_ref, mu.mean), where);
        // the reference is the heavier rotation, to the rounding of the inputs' right angle
        EXPECT_LE(xt::quat_rotation_distance(heavy_ref, u.ql[1]), 8 * xt::eps<T>()) << where();
        third.add(std::fabs(static_cast<ld>(mu.eigenvalue_gap) - 1.0L / 3) / xt::eps<T>(), where);
        third.add(std::fabs(static_cast<ld>(mu.largest_eigenvalue) - 2.0L / 3) / xt::eps<T>(), where);
    }
    record_measured(std::string("gap of two pi apart, ") + type_name<T>(), gap.err);
    record_measured(std::string("two pi apart, weights 1 and 2: the heavier, ") + type_name<T>(), heavy.err);
    record_measured(std::string("two pi apart, weights 1 and 2: gap 1/3, largest 2/3, ") + type_name<T>(), third.err);
    XT_EXPECT_EPS(T, gap.err * xt::eps<T>(), 2) << gap.where;      // measured 0.75 f, 0.91 d
    XT_EXPECT_EPS(T, heavy.err * xt::eps<T>(), 5) << heavy.where;  // eps / gap, gap 1/3: measured 2.37 f, 3.49 d
    XT_EXPECT_EPS(T, third.err * xt::eps<T>(), 2) << third.where;  // measured 1.58 f, 1.42 d

    const Q<T> four[4] = {Q<T>(), Q<T>::from_xyzw(1, 0, 0, 0), Q<T>::from_xyzw(0, 1, 0, 0), Q<T>::from_xyzw(0, 0, 1, 0)};
    const xform::mean_rotation_result<T> m4 = xform::mean_rotation(four, 4);
    EXPECT_EQ(m4.status, xform::mean_status::ill_defined);
    EXPECT_EQ(m4.eigenvalue_gap, T(0));
    EXPECT_EQ(m4.largest_eigenvalue, T(0.25));
    EXPECT_EQ(xt::unit_norm_error(m4.mean), 0);
    for (int trial = 0; trial < 10; ++trial) {
        const Q<T> a = xt::random_unit_quat<T>(r), b = xt::random_unit_quat<T>(r);
        Q<T> moved[4];
        for (int i = 0; i < 4; ++i) moved[i] = a * four[i] * b;
        const xform::mean_rotation_result<T> mm = xform::mean_rotation(moved, 4);
        EXPECT_EQ(mm.status, xform::mean_status::ill_defined);
        moved_gap.add(static_cast<ld>(mm.eigenvalue_gap) / xt::eps<T>(), [] { return std::string("four half turns, turned"); });
        XT_EXPECT_EPS(T, xt::unit_norm_error(mm.mean), 2);
    }
    record_measured(std::string("gap of the identity and three half turns, turned, ") + type_name<T>(), moved_gap.err);
    XT_EXPECT_EPS(T, moved_gap.err * xt::eps<T>(), 2);  // measured 0.50 f, 0.50 d
}

// The ill_defined threshold is a gap of sqrt(eps): two rotations of equal weight with
// cos(theta / 2) = 4 sqrt(eps) are ok (and accurate to eps / gap), at sqrt(eps) / 4 they are not.
TYPED_TEST(MeanRotation, IllDefinedBelowAGapOfSqrtEps) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(11);
    const ld se = std::sqrt(xt::eps<T>());
    worst_case err;
    for (int trial = 0; trial < 20; ++trial) {
        for (const ld g : {4 * se, se / 4}) {
            rotation_set<T> s;
            const lquat q0 = r.unit_quat();
            s.push(q0, 1);
            s.push(q0 * xt::axis_angle_lquat(r.unit_vector(), 2 * std::acos(g)), 1);
            const ld d = dot4(s.ql[0], s.ql[1]);
            const xform::mean_rotation_result<T> m = xform::mean_rotation(s.q.data(), 2);
            if (g > se) {
                EXPECT_EQ(m.status, xform::mean_status::ok);
                const lquat ref = canonical_ld(xt::normalize(add(s.ql[0], d < 0 ? neg(s.ql[1]) : s.ql[1])));
                err.add(dist_eps(ref, m.mean) * std::fabs(d), [] { return std::string("gap 4 sqrt(eps)"); });
            } else {
                EXPECT_EQ(m.status, xform::mean_status::ill_defined);
            }
        }
    }
    record_measured(std::string("two at gap 4 sqrt(eps), error * gap, ") + type_name<T>(), err.err);
    XT_EXPECT_EPS(T, err.err * xt::eps<T>(), 2);  // measured 1.14 f, 1.23 d
}

// Each edge gives its documented status and fallback.
TYPED_TEST(MeanRotation, EdgesGiveTheDocumentedFallbacks) {
    using T = TypeParam;
    const T nan = xt::nan_v<T>(), inf = xt::inf_v<T>();
    const Q<T> q[3] = {Q<T>::from_xyzw(T(0.6), 0, 0, T(0.8)), Q<T>::from_xyzw(0, T(0.6), 0, T(0.8)), Q<T>()};
    using S = xform::mean_status;
    // count 0, null pointers allowed
    for (const auto& m : {xform::mean_rotation<T>(nullptr, nullptr, 0), xform::mean_rotation<T>(nullptr, 0)}) {
        EXPECT_EQ(m.status, S::empty);
        EXPECT_TRUE(is_identity_fallback(m));
        EXPECT_FALSE(m.ok());
    }
    // zero weights (+0 and -0), and a zero quaternion as the only weighted input
    for (const T z : {T(0), -T(0)}) {
        const T w[3] = {z, z, z};
        const auto m = xform::mean_rotation(q, w, 3);
        EXPECT_EQ(m.status, S::zero_weight);
        EXPECT_TRUE(is_identity_fallback(m));
    }
    {
        const Q<T> zq[2] = {Q<T>::zero(), q[0]};
        const T w[2] = {1, 0};
        EXPECT_EQ(xform::mean_rotation(zq, w, 2).status, S::zero_weight);
        EXPECT_EQ(xform::mean_rotation(zq, 1).status, S::zero_weight);
        // a zero quaternion among others does not count, bit for bit
        const Q<T> with_zero[3] = {q[0], Q<T>::zero(), q[1]};
        const T w3[3] = {1, 5, 2};
        const T w2[2] = {1, 2};
        EXPECT_TRUE(bitwise_same(chordal(with_zero, w3, 3), chordal(q, w2, 2)));
    }
    // invalid weights, checked before the quaternions
    for (const T bad : {T(-1), -std::numeric_limits<T>::denorm_min(), nan, inf, -inf}) {
        const T w[3] = {1, bad, 1};
        const auto m = xform::mean_rotation(q, w, 3);
        EXPECT_EQ(m.status, S::invalid_weight) << bad;
        EXPECT_TRUE(is_identity_fallback(m)) << bad;
        const Q<T> nq[3] = {q[0], Q<T>::from_xyzw(nan, 0, 0, 1), q[2]};
        EXPECT_EQ(xform::mean_rotation(nq, w, 3).status, S::invalid_weight) << bad;
    }
    // NaN or infinite components, whatever their weight: a NaN mean
    for (const T bad : {nan, inf, -inf})
        for (int c = 0; c < 4; ++c)
            for (const T wbad : {T(1), T(0)}) {
                Q<T> b[3] = {q[0], q[1], q[2]};
                b[1].data()[c] = bad;
                const T w[3] = {1, wbad, 1};
                const auto m = xform::mean_rotation(b, w, 3);
                EXPECT_EQ(m.status, S::not_finite) << bad << " in " << c;
                EXPECT_TRUE(all_nan(m.mean));
                EXPECT_TRUE(std::isnan(m.eigenvalue_gap) && std::isnan(m.largest_eigenvalue));
                EXPECT_EQ(xform::mean_rotation(b, 3).status, S::not_finite);
            }
    // denormal and huge weights alone: scaled, not lost
    {
        const T w[2] = {std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::denorm_min()};
        const auto m = chordal(q, w, 2);
        EXPECT_TRUE(m.ok());
        const T big = std::ldexp(T(1), std::numeric_limits<T>::max_exponent - 1);  // 2^127, 2^1023
        const T wm[2] = {big, big};
        EXPECT_TRUE(bitwise_same(m, chordal(q, wm, 2)));
    }
    // a default result is the empty one
    const xform::mean_rotation_result<T> d;
    EXPECT_EQ(d.status, S::empty);
    EXPECT_TRUE(is_identity_fallback(d));
}

// ---- the geodesic (Karcher) mean -----------------------------------------------------------------

// Against a long double Karcher iteration of the same rounded inputs, for clusters spread up to
// 1 rad, with the default 8 iterations; the long double gradient at the result is zero to a few
// eps.
TYPED_TEST(MeanRotationGeodesic, MatchesLongDoubleKarcher) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(12);
    worst_case err, grad;
    int most = 0;
    for (const ld sigma : {1e-6L, 1e-3L, 0.1L, 0.3L, 0.6L})
        for (const std::size_t n : std::initializer_list<std::size_t>{2, 3, 10, 100})
            for (const bool weighted : {false, true})
                for (int trial = 0; trial < 3; ++trial) {
                    const rotation_set<T> s = cluster<T>(r, n, sigma, weighted);
                    const xform::geodesic_mean_result<T> m = weighted ? xform::mean_rotation_geodesic(s.q.data(), s.w.data(), n)
                                                                      : xform::mean_rotation_geodesic(s.q.data(), n);
                    const auto where = [&] {
                        return "sigma " + str(static_cast<double>(sigma)) + " n " + str(n) + (weighted ? " weighted" : "");
                    };
                    ASSERT_EQ(m.status, xform::mean_status::ok) << where();
                    ASSERT_TRUE(canonical_w(m.mean)) << where();
                    most = std::max(most, m.iterations);
                    err.add(dist_eps(karcher_ld(s.ql, s.wl), m.mean), where);
                    grad.add(karcher_gradient_ld(s.ql, s.wl, xt::to_ld(m.mean)) / xt::eps<T>(), where);
                    EXPECT_LE(static_cast<ld>(m.last_step), 1e3L * xt::eps<T>()) << where();
                }
    record_measured(std::string("mean_rotation_geodesic vs long double Karcher, ") + type_name<T>(), err.err);
    record_measured(std::string("mean_rotation_geodesic long double gradient, ") + type_name<T>(), grad.err);
    std::printf("[measured] most iterations taken: %d\n", most);
    XT_EXPECT_EPS(T, err.err * xt::eps<T>(), 2.5) << err.where;    // measured 1.60 f, 1.53 d
    XT_EXPECT_EPS(T, grad.err * xt::eps<T>(), 2.5) << grad.where;  // measured 1.60 f, 1.41 d
}

// About one coordinate axis, angles within 1 rad of each other: the weighted arithmetic mean of
// the angles (relative to the first), exactly on the axis, and within spread^3 / 62 of the chordal
// (circular) mean, as average.hpp states. Two of equal weight: slerp(q0, q1, 1/2).
TYPED_TEST(MeanRotationGeodesic, AboutOneAxisIsTheArithmeticMean) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(13);
    worst_case err, pair;
    ld third_order = 0;
    for (int axis = 0; axis < 3; ++axis)
        for (const ld sigma : {1e-8L, 1e-4L, 1e-2L, 0.3L, 0.5L})
            for (const std::size_t n : std::initializer_list<std::size_t>{2, 5, 50})
                for (int trial = 0; trial < 4; ++trial) {
                    rotation_set<T> s;
                    const ld theta0 = r.uniform(-kPi, kPi);
                    lvec3 ax{0, 0, 0};
                    ax[axis] = 1;
                    for (std::size_t i = 0; i < n; ++i) s.push(xt::axis_angle_lquat(ax, theta0 + sigma * r.uniform(-1, 1)), r.uniform(0.05L, 1));
                    // angles relative to the first rotation, in (-pi, pi]
                    const lquat c = xt::normalize(s.ql[0]);
                    ld sum = 0, wsum = 0;
                    for (std::size_t i = 0; i < n; ++i) {
                        const lquat rel = canonical_ld(xt::conj(c) * s.ql[i]);
                        sum += s.wl[i] * 2 * std::atan2(comp(rel, axis), rel.w);
                        wsum += s.wl[i];
                    }
                    const lquat ref = canonical_ld(c * xt::axis_angle_lquat(ax, sum / wsum));
                    const xform::geodesic_mean_result<T> m = xform::mean_rotation_geodesic(s.q.data(), s.w.data(), n);
                    const auto where = [&] { return "axis " + str(axis) + " sigma " + str(static_cast<double>(sigma)) + " n " + str(n); };
                    for (int i = 0; i < 3; ++i) {
                        if (i != axis) {
                            EXPECT_EQ(m.mean.xyzw()[i], T(0)) << where();
                        }
                    }
                    err.add(dist_eps(ref, m.mean), where);
                    // the chordal mean differs at third order: at most spread^3 / 62 (spread 2 sigma)
                    const xform::mean_rotation_result<T> c3 = xform::mean_rotation(s.q.data(), s.w.data(), n);
                    const ld third = xt::quat_rotation_distance(xt::to_ld(c3.mean), m.mean);
                    EXPECT_LE(third, std::pow(2 * sigma, 3) / 62 + 16 * xt::eps<T>()) << where();
                    if (sigma >= 0.3L) third_order = std::fmax(third_order, third / std::pow(2 * sigma, 3));
                }
    for (const ld th : {1e-6L, 1e-2L, 1.0L, 2.0L, 3.0L})
        for (int trial = 0; trial < 10; ++trial) {
            rotation_set<T> s;
            const lquat q0 = r.unit_quat();
            s.push(q0, 1);
            s.push(q0 * xt::axis_angle_lquat(r.unit_vector(), th), 1);
            const lquat ref = canonical_ld(xt::normalize(add(s.ql[0], dot4(s.ql[0], s.ql[1]) < 0 ? neg(s.ql[1]) : s.ql[1])));
            pair.add(dist_eps(ref, xform::mean_rotation_geodesic(s.q.data(), 2).mean), [&] { return "theta " + str(static_cast<double>(th)); });
        }
    record_measured(std::string("mean_rotation_geodesic about one axis vs arithmetic mean, ") + type_name<T>(), err.err);
    record_measured(std::string("mean_rotation_geodesic of two vs slerp half, ") + type_name<T>(), pair.err);
    std::printf("[measured] |chordal - geodesic| / spread^3 about one axis: at most %.4Lf (bound 1/62 = 0.0161)\n", third_order);
    XT_EXPECT_EPS(T, err.err * xt::eps<T>(), 2.5) << err.where;  // measured 1.62 f, 1.44 d
    XT_EXPECT_EPS(T, pair.err * xt::eps<T>(), 3) << pair.where;  // measured 2.02 f, 2.13 d
}

// The documented iteration counts: from the chordal start, at most 3 updates in float and 4 in
// double reach full precision for clusters of spread up to 0.6 rad per axis (quadratic
// convergence); max_iterations 0 returns the chordal mean (to multiply-add contraction).
TYPED_TEST(MeanRotationGeodesic, ConvergesInTheDocumentedIterations) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(14);
    const int limit = std::is_same_v<T, float> ? 3 : 4;
    for (const ld sigma : {0.1L, 0.3L, 0.6L, 1.0L}) {
        worst_case err;
        int most = 0;
        for (const std::size_t n : std::initializer_list<std::size_t>{3, 10, 100})
            for (int trial = 0; trial < 10; ++trial) {
                const rotation_set<T> a = cluster<T>(r, n, sigma, true);
                const xform::geodesic_mean_result<T> m = geodesic(a.q.data(), a.w.data(), n, 100);
                most = std::max(most, m.iterations);
                const xform::geodesic_mean_result<T> ml = geodesic(a.q.data(), a.w.data(), n, limit);
                err.add(dist_eps(karcher_ld(a.ql, a.wl), ml.mean), [&] { return "n " + str(n); });
                if (sigma == 0.3L) {
                    const xform::geodesic_mean_result<T> m0 = geodesic(a.q.data(), a.w.data(), n, 0);
                    EXPECT_EQ(m0.iterations, 0);
                    XT_EXPECT_EQ_UP_TO_FMA(T, m0.mean, xform::mean_rotation(a.q.data(), a.w.data(), n).mean, 1.0L, 8);
                }
            }
        std::printf("[measured] %s sigma %.1Lf: at most %d iterations; after %d: %.3Lg eps\n", type_name<T>(), sigma, most, limit,
                    err.err);
        if (sigma <= 0.6L) {
            EXPECT_LE(most, limit) << "sigma " << sigma;
            XT_EXPECT_EPS(T, err.err * xt::eps<T>(), 3) << err.where << " sigma " << sigma;  // measured 1.53 f, 2.05 d
        }
    }
}

// Bi-invariant (to rounding) and sign-free (bit for bit), as the chordal mean.
TYPED_TEST(MeanRotationGeodesic, CommutesWithACommonRotationAndIgnoresSigns) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(15);
    worst_case err;
    for (const std::size_t n : std::initializer_list<std::size_t>{2, 10, 100})
        for (int trial = 0; trial < 6; ++trial) {
            const rotation_set<T> s = cluster<T>(r, n, 0.5L, true);
            const Q<T> a = xt::random_unit_quat<T>(r), b = xt::random_unit_quat<T>(r);
            std::vector<Q<T>> moved(n), flipped = s.q;
            for (std::size_t i = 0; i < n; ++i) {
                moved[i] = a * s.q[i] * b;
                if (r.uniform() < 0.5L) flipped[i] = -flipped[i];
            }
            const xform::geodesic_mean_result<T> m0 = xform::mean_rotation_geodesic(s.q.data(), s.w.data(), n);
            const xform::geodesic_mean_result<T> m1 = xform::mean_rotation_geodesic(moved.data(), s.w.data(), n);
            EXPECT_TRUE(bitwise_equal_geodesic(geodesic(s.q.data(), s.w.data(), n, 8), geodesic(flipped.data(), s.w.data(), n, 8)))
                << "n " << n;
            err.add(xt::quat_rotation_distance(xt::to_ld(a) * xt::to_ld(m0.mean) * xt::to_ld(b), m1.mean) / xt::eps<T>(),
                    [&] { return "n " + str(n); });
        }
    record_measured(std::string("geodesic mean(a q b) vs a mean(q) b, ") + type_name<T>(), err.err);
    XT_EXPECT_EPS(T, err.err * xt::eps<T>(), 4) << err.where;  // measured 2.96 f, 2.47 d
}

// The edges of mean_rotation, reported with 0 iterations; an ill-defined start is still iterated
// (to a stationary point: the two rotations pi apart have a geodesic mean on either side).
TYPED_TEST(MeanRotationGeodesic, EdgesAsTheChordalMean) {
    using T = TypeParam;
    using S = xform::mean_status;
    const Q<T> q[2] = {Q<T>::from_xyzw(T(0.6), 0, 0, T(0.8)), Q<T>::from_xyzw(0, T(0.6), 0, T(0.8))};
    const T nan = xt::nan_v<T>();
    EXPECT_EQ(xform::mean_rotation_geodesic<T>(nullptr, nullptr, 0).status, S::empty);
    EXPECT_EQ(xform::mean_rotation_geodesic<T>(nullptr, 0).status, S::empty);
    const T wz[2] = {0, 0}, wneg[2] = {1, -1};
    EXPECT_EQ(xform::mean_rotation_geodesic(q, wz, 2).status, S::zero_weight);
    EXPECT_EQ(xform::mean_rotation_geodesic(q, wneg, 2).status, S::invalid_weight);
    EXPECT_TRUE(xform::mean_rotation_geodesic(q, wneg, 2).mean == Q<T>());
    const Q<T> qn[2] = {q[0], Q<T>::from_xyzw(0, nan, 0, 1)};
    const xform::geodesic_mean_result<T> mn = xform::mean_rotation_geodesic(qn, 2);
    EXPECT_EQ(mn.status, S::not_finite);
    EXPECT_TRUE(all_nan(mn.mean));
    EXPECT_EQ(mn.iterations, 0);
    // pi apart about x: the chordal start is arbitrary; the iteration ends on the great circle
    // through both (at pi/2 from each), with a unit result
    const Q<T> opp[2] = {Q<T>(), Q<T>::from_xyzw(1, 0, 0, 0)};
    const xform::geodesic_mean_result<T> mo = xform::mean_rotation_geodesic(opp, 2);
    EXPECT_EQ(mo.status, S::ill_defined);
    XT_EXPECT_EPS(T, xt::unit_norm_error(mo.mean), 2);
    for (const Q<T>& o : opp) {
        XT_EXPECT_EPS(T, std::fabs(xt::quat_rotation_distance(xt::to_ld(o), mo.mean) - kPi / 2), 2);  // measured 0.0 f, 0.71 d
    }
    // a zero quaternion does not count, bit for bit; a non-unit one counts as its rotation
    const Q<T> three[3] = {q[0], Q<T>::zero(), q[1]};
    const T w3[3] = {1, 5, 2}, w2[2] = {1, 2};
    EXPECT_TRUE(bitwise_equal_geodesic(geodesic(three, w3, 3, 8), geodesic(q, w2, 2, 8)));
    const Q<T> scaled_q[2] = {q[0] * T(3), q[1]};  // another chordal start (weight 9), the same geodesic mean
    XT_EXPECT_EPS(T, xt::quat_rotation_distance(xt::to_ld(geodesic(q, w2, 2, 8).mean), geodesic(scaled_q, w2, 2, 8).mean), 2);
    const xform::geodesic_mean_result<T> d;
    EXPECT_EQ(d.status, S::empty);
    EXPECT_EQ(d.iterations, 0);
}

} // namespace
