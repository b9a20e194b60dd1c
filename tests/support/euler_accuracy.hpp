// Test support for include/xform/euler.hpp: long double references for the 24 orders (spelled out
// here independently of euler.hpp), the inputs of every regime, the per-sample inspection of an
// extraction, and the accuracy sweep `measure_euler<T>()`, shared by the conformance test that
// asserts the bounds (tests/test_euler_accuracy.cpp) and the generator of docs/accuracy.md
// (tests/accuracy_report.cpp), so the table and the assertions can never disagree.
//
// Metrics (long double, then in eps of the tested type):
//   middle angle error   |b - b_ref|, b_ref = atan2 of the middle angle's sine and cosine read
//                        off the input (rounded to T) in long double: the defining formula, so
//                        the error is the algorithm's, not the input's rounding.
//   reconstruction       the angle of R_ref^T R(angles), R(angles) the long double product of the
//                        axis rotations of the extracted angles, R_ref the rotation the input
//                        represents (Shepperd in long double for a rounded matrix, the normalized
//                        quaternion for a quaternion).
#ifndef XFORM_TEST_EULER_ACCURACY_HPP
#define XFORM_TEST_EULER_ACCURACY_HPP

#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include <xform/euler.hpp>
#include <xform/glm.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include "generators.hpp"
#include "reference.hpp"
#include "rotation_accuracy.hpp"
#include "rotation_reference.hpp"

namespace xt::euler {

// ---- the 24 orders, spelled out ------------------------------------------------------------------

/// An order as its name says: axes u, v, w in sequence order (0 = x, 1 = y, 2 = z); intrinsic
/// u-v-w with angles (a, b, c) is Ru(a) Rv(b) Rw(c), extrinsic u-v-w is Rw(c) Rv(b) Ru(a).
struct order_spec {
    xform::euler_order order;
    const char* name;
    int u, v, w;
    bool intrinsic;
    bool proper() const { return u == w; }
};

inline const std::array<order_spec, 24>& order_specs() {
    using O = xform::euler_order;
    static const std::array<order_spec, 24> s = {{
        {O::intrinsic_xyz, "intrinsic_xyz", 0, 1, 2, true},  {O::intrinsic_xzy, "intrinsic_xzy", 0, 2, 1, true},
        {O::intrinsic_yxz, "intrinsic_yxz", 1, 0, 2, true},  {O::intrinsic_yzx, "intrinsic_yzx", 1, 2, 0, true},
        {O::intrinsic_zxy, "intrinsic_zxy", 2, 0, 1, true},  {O::intrinsic_zyx, "intrinsic_zyx", 2, 1, 0, true},
        {O::intrinsic_xyx, "intrinsic_xyx", 0, 1, 0, true},  {O::intrinsic_xzx, "intrinsic_xzx", 0, 2, 0, true},
        {O::intrinsic_yxy, "intrinsic_yxy", 1, 0, 1, true},  {O::intrinsic_yzy, "intrinsic_yzy", 1, 2, 1, true},
        {O::intrinsic_zxz, "intrinsic_zxz", 2, 0, 2, true},  {O::intrinsic_zyz, "intrinsic_zyz", 2, 1, 2, true},
        {O::extrinsic_xyz, "extrinsic_xyz", 0, 1, 2, false}, {O::extrinsic_xzy, "extrinsic_xzy", 0, 2, 1, false},
        {O::extrinsic_yxz, "extrinsic_yxz", 1, 0, 2, false}, {O::extrinsic_yzx, "extrinsic_yzx", 1, 2, 0, false},
        {O::extrinsic_zxy, "extrinsic_zxy", 2, 0, 1, false}, {O::extrinsic_zyx, "extrinsic_zyx", 2, 1, 0, false},
        {O::extrinsic_xyx, "extrinsic_xyx", 0, 1, 0, false}, {O::extrinsic_xzx, "extrinsic_xzx", 0, 2, 0, false},
        {O::extrinsic_yxy, "extrinsic_yxy", 1, 0, 1, false}, {O::extrinsic_yzy, "extrinsic_yzy", 1, 2, 1, false},
        {O::extrinsic_zxz, "extrinsic_zxz", 2, 0, 2, false}, {O::extrinsic_zyz, "extrinsic_zyz", 2, 1, 2, false},
    }};
    return s;
}

inline const order_spec& spec_of(xform::euler_order o) {
    for (const order_spec& s : order_specs())
        if (s.order == o) return s;
    return order_specs()[0];  // unreachable for a valid order
}

// ---- long double angles, axis rotations and compositions -------------------------------------------

/// An angle with its cosine and sine; exact (0, +-1) at multiples of 90 degrees when built by
/// `lang_deg` or `lang_exact`, so that compositions of such angles have exact zero entries.
struct lang {
    ld rad;
    ld c;
    ld s;
};
inline lang lang_rad(ld a) { return {a, std::cos(a), std::sin(a)}; }
inline lang lang_exact(ld a, ld c, ld s) { return {a, c, s}; }
/// d degrees; exact cosine and sine at multiples of 90.
inline lang lang_deg(ld d) {
    const ld r = d * (rng::pi() / 180);
    const ld q = d / 90;
    if (q == std::floor(q)) {
        const long k = ((static_cast<long>(q) % 4) + 4) % 4;
        static const ld cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        return {r, cs[k][0], cs[k][1]};
    }
    return lang_rad(r);
}

/// The rotation by an angle about a coordinate axis, as slide 12 writes it:
/// Rx rows [1 0 0; 0 c -s; 0 s c], Ry rows [c 0 s; 0 1 0; -s 0 c], Rz rows [c -s 0; s c 0; 0 0 1].
inline lmat3 axis_rot(int axis, const lang& a) {
    lmat3 r;
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    r.at(i, i) = a.c;
    r.at(j, j) = a.c;
    r.at(j, i) = a.s;
    r.at(i, j) = -a.s;
    return r;
}
/// The unit quaternion of the same rotation (either sign), from the cosine and sine of the angle.
inline lquat axis_lquat(int axis, const lang& a) {
    ld ch, sh;  // cos and sin of the half angle, up to a common sign
    if (a.c >= 0) {
        ch = std::sqrt((1 + a.c) / 2);
        sh = a.s / (2 * ch);
    } else {
        sh = std::sqrt((1 - a.c) / 2);
        ch = a.s / (2 * sh);
    }
    lquat q{0, 0, 0, ch};
    (axis == 0 ? q.x : (axis == 1 ? q.y : q.z)) = sh;
    return q;
}

inline lmat3 compose(const order_spec& s, const lang& a, const lang& b, const lang& c) {
    if (s.intrinsic) return axis_rot(s.u, a) * axis_rot(s.v, b) * axis_rot(s.w, c);
    return axis_rot(s.w, c) * axis_rot(s.v, b) * axis_rot(s.u, a);
}
inline lmat3 compose(const order_spec& s, ld a, ld b, ld c) { return compose(s, lang_rad(a), lang_rad(b), lang_rad(c)); }
template <class T>
lmat3 compose(const order_spec& s, const xform::euler_angles<T>& e) {
    return compose(s, static_cast<ld>(e.first), static_cast<ld>(e.second), static_cast<ld>(e.third));
}
inline lquat compose_q(const order_spec& s, const lang& a, const lang& b, const lang& c) {
    if (s.intrinsic) return axis_lquat(s.u, a) * axis_lquat(s.v, b) * axis_lquat(s.w, c);
    return axis_lquat(s.w, c) * axis_lquat(s.v, b) * axis_lquat(s.u, a);
}

// ---- the middle angle and the lock measure of a rotation, by definition ----------------------------

struct middle {
    ld angle;         ///< in the canonical range: [-pi/2, pi/2] Tait-Bryan, [0, pi] proper Euler
    ld lock_measure;  ///< |cos| (Tait-Bryan) or |sin| (proper Euler) of the middle angle
};
/// Read off row p of R, p the outermost axis of the intrinsic reading (u for intrinsic u-v-w, w
/// for extrinsic u-v-w = intrinsic w-v-u): R = Rp(a) Rq(b) Rr(c) has row p = row p of Rq(b) Rr(c),
/// which is (cos b, sin b (...)) for proper orders and holds par * sin b at column r for
/// Tait-Bryan orders (par = +1 for cyclic (p, q, r), -1 otherwise). Scale-free.
inline middle middle_of(const order_spec& s, const lmat3& R) {
    const int p = s.intrinsic ? s.u : s.w, q = s.v, r = s.intrinsic ? s.w : s.u;
    if (s.proper()) {
        const int k = 3 - p - q;
        const ld cb = R.at(p, p), sb = std::hypot(R.at(p, q), R.at(p, k));
        return {std::atan2(sb, cb), sb / std::hypot(sb, cb)};
    }
    const ld par = ((q - p + 3) % 3 == 1) ? 1 : -1;
    const ld sb = par * R.at(p, r), cb = std::hypot(R.at(p, p), R.at(p, q));
    return {std::atan2(sb, cb), cb / std::hypot(sb, cb)};
}

/// The middle angle(s) where an order locks: +-pi/2 (Tait-Bryan) or 0 and pi (proper Euler).
inline std::array<ld, 2> lock_angles(const order_spec& s) {
    const ld pi = rng::pi();
    return s.proper() ? std::array<ld, 2>{0, pi} : std::array<ld, 2>{pi / 2, -pi / 2};
}
/// The exact lock angle (exact cosine and sine) number `n` of an order.
inline lang exact_lock(const order_spec& s, int n) {
    const ld pi = rng::pi();
    if (s.proper()) return n == 0 ? lang_exact(0, 1, 0) : lang_exact(pi, -1, 0);
    return n == 0 ? lang_exact(pi / 2, 0, 1) : lang_exact(-pi / 2, 0, -1);
}

// ---- inspection of one extraction --------------------------------------------------------------

/// The default `threshold_eps` of euler_from_mat3 / euler_from_quat / convert_euler, as documented
/// in euler.hpp: the flag is checked against it wherever an extraction runs with the default.
inline constexpr double default_threshold_eps = 2;

/// Everything the conformance suite demands of one extraction result.
struct inspection {
    ld middle_err = 0;         ///< radians
    ld recon_err = 0;          ///< radians
    ld measure_err = 0;        ///< |lock_measure - |cos b|| (or |sin b|), b the returned middle angle
    bool in_range = true;      ///< first, third in [-pi, pi]; middle in its family's range (T constants)
    bool flag_consistent = true;  ///< gimbal_lock == (lock_measure <= threshold_eps * eps)
    bool first_zero_at_lock = true;  ///< !gimbal_lock || first == 0
};

template <class T>
inspection inspect(const order_spec& s, const xform::euler_result<T>& r, const lmat3& rotation_ref, ld middle_ref,
                   T threshold_eps = static_cast<T>(default_threshold_eps)) {
    inspection out;
    const xform::euler_angles<T>& e = r.angles;
    const T pi = xform::pi_v<T>, half = xform::half_pi_v<T>;
    out.middle_err = std::fabs(static_cast<ld>(e.second) - middle_ref);
    out.recon_err = rotation_distance(rotation_ref, compose(s, e));
    const ld b = static_cast<ld>(e.second);
    const ld expect_measure = s.proper() ? std::fabs(std::sin(b)) : std::fabs(std::cos(b));
    out.measure_err = std::fabs(static_cast<ld>(r.lock_measure) - expect_measure);
    const bool mid_ok = s.proper() ? (e.second >= T(0) && e.second <= pi) : (e.second >= -half && e.second <= half);
    out.in_range = mid_ok && e.first >= -pi && e.first <= pi && e.third >= -pi && e.third <= pi;
    out.flag_consistent = r.gimbal_lock == (r.lock_measure <= threshold_eps * std::numeric_limits<T>::epsilon());
    out.first_zero_at_lock = !r.gimbal_lock || e.first == T(0);
    return out;
}

// ---- regimes ------------------------------------------------------------------------------------

/// How a case becomes the T input of an extraction.
enum class input_kind {
    exact,     ///< composed in long double, rounded to T (matrix and quaternion alike)
    via_quat,  ///< angles rounded to T, q = euler_to_quat in T; the matrix is to_mat3(q)
    via_mat3,  ///< angles rounded to T, m = euler_to_mat3 in T; the quaternion is to_quat(m)
};

struct euler_case {
    int order;  ///< index into order_specs()
    lang a, b, c;
    bool has_rotation = false;  ///< the case is `rotation` itself rather than the angles
    lquat rotation{};
};

struct euler_regime {
    std::string name;
    input_kind kind;
    std::vector<euler_case> cases;
};

/// The inputs of one case for type T, and the references they are measured against.
template <class T>
struct euler_inputs {
    xform::mat3<T> m;
    xform::quat<T> q;
    lmat3 m_rotation;  ///< the rotation m represents (long double Shepperd of m, normalized)
    ld m_middle;       ///< the middle angle of m, read off m in long double
    lmat3 q_rotation;  ///< the rotation of q (normalized in long double)
    ld q_middle;
};

template <class T>
euler_inputs<T> inputs_of(const euler_case& k, input_kind kind) {
    const order_spec& s = order_specs()[static_cast<std::size_t>(k.order)];
    euler_inputs<T> in{};
    if (k.has_rotation) {  // a rotation given directly: rounded (exact) or through the rounded quaternion
        in.q = from_ld<T>(k.rotation);
        in.m = kind == input_kind::exact ? from_ld<T>(to_lmat3(k.rotation)) : xform::to_mat3(in.q);
    } else if (kind == input_kind::exact) {
        in.m = from_ld<T>(compose(s, k.a, k.b, k.c));
        in.q = from_ld<T>(compose_q(s, k.a, k.b, k.c));
    } else {
        const xform::euler_angles<T> e{static_cast<T>(k.a.rad), static_cast<T>(k.b.rad), static_cast<T>(k.c.rad)};
        if (kind == input_kind::via_quat) {
            in.q = xform::euler_to_quat(s.order, e);
            in.m = xform::to_mat3(in.q);
        } else {
            in.m = xform::euler_to_mat3(s.order, e);
            in.q = xform::to_quat(in.m);
        }
    }
    in.m_rotation = to_lmat3(lquat_from_lmat3(to_ld(in.m)));
    in.m_middle = middle_of(s, to_ld(in.m)).angle;
    in.q_rotation = to_lmat3(to_ld(in.q));
    in.q_middle = middle_of(s, in.q_rotation).angle;
    return in;
}

/// Random first and third angles in (-pi, pi).
inline std::vector<std::array<ld, 2>> random_outer(rng& r, int n) {
    std::vector<std::array<ld, 2>> out;
    const ld pi = rng::pi();
    for (int i = 0; i < n; ++i) out.push_back({r.uniform(-pi, pi), r.uniform(-pi, pi)});
    return out;
}

/// Middle angles at `delta` radians from each lock angle, on both sides.
inline std::vector<ld> near_lock_middles(const order_spec& s, ld delta) {
    std::vector<ld> out;
    for (ld l : lock_angles(s)) {
        out.push_back(l - delta);
        out.push_back(l + delta);
    }
    return out;
}

/// A grid over -180 .. 180 degrees in `step_deg` steps for all three angles of every order.
inline euler_regime grid_regime(int step_deg) {
    euler_regime g{std::to_string(step_deg) + "-degree grid (-180 .. 180)", input_kind::exact, {}};
    for (int o = 0; o < 24; ++o)
        for (int i = -180; i <= 180; i += step_deg)
            for (int j = -180; j <= 180; j += step_deg)
                for (int k = -180; k <= 180; k += step_deg)
                    g.cases.push_back({o, lang_deg(i), lang_deg(j), lang_deg(k)});
    return g;
}

/// Every regime of the extraction sweep, for type T: the grid in `grid_step_deg` steps (none for
/// 0), and `outer` random (first, third) pairs per order and lock side in the near-lock regimes.
/// Middle angles 0.5 .. 3.9 eps of T from each lock angle: the band under the default lock
/// threshold (4 eps) where forcing the first angle to 0 costs up to twice the lock measure.
template <class T>
euler_regime lock_threshold_regime() {
    euler_regime g{"at the lock threshold (0.5 .. 3.9 eps from lock)", input_kind::exact, {}};
    rng r(211);
    const ld pi = rng::pi();
    for (int o = 0; o < 24; ++o) {
        const order_spec& s = order_specs()[static_cast<std::size_t>(o)];
        for (ld k : {0.5L, 1.0L, 1.5L, 2.0L, 2.5L, 3.0L, 3.5L, 3.9L})
            for (ld b : near_lock_middles(s, k * eps<T>()))
                for (int i = 0; i < 12; ++i) {
                    // first angles near +-pi are the worst: the forced split is then furthest off
                    const ld a = i < 4 ? (i % 2 ? 1 : -1) * (pi - r.uniform(0, 0.3L)) : r.uniform(-pi, pi);
                    g.cases.push_back({o, lang_rad(a), lang_rad(b), lang_rad(r.uniform(-pi, pi))});
                }
    }
    return g;
}

template <class T>
std::vector<euler_regime> extraction_regimes(int grid_step_deg = 15, int outer = 12) {
    const ld pi = rng::pi();
    std::vector<euler_regime> regs;
    rng r(101);

    {  // random rotations, as random angle triples over each order's full range
        euler_regime g{"generic (random angles)", input_kind::exact, {}};
        for (int o = 0; o < 24; ++o) {
            const bool proper = order_specs()[static_cast<std::size_t>(o)].proper();
            for (int i = 0; i < 8 * outer; ++i) {
                const ld b = proper ? r.uniform(0, pi) : r.uniform(-pi / 2, pi / 2);
                g.cases.push_back({o, lang_rad(r.uniform(-pi, pi)), lang_rad(b), lang_rad(r.uniform(-pi, pi))});
            }
        }
        // uniformly random rotations (Shoemake), as quaternions
        for (int i = 0; i < 4 * outer; ++i) {
            const lquat q = r.unit_quat();
            for (int o = 0; o < 24; ++o) {
                euler_case k{o, lang_rad(0), lang_rad(0), lang_rad(0)};
                k.has_rotation = true;
                k.rotation = q;
                g.cases.push_back(k);
            }
        }
        regs.push_back(std::move(g));
    }
    if (grid_step_deg > 0) regs.push_back(grid_regime(grid_step_deg));
    {
        euler_regime g{"multiples of 90 degrees", input_kind::exact, {}};
        for (int o = 0; o < 24; ++o)
            for (int i = -180; i <= 180; i += 90)
                for (int j = -180; j <= 180; j += 90)
                    for (int k = -180; k <= 180; k += 90) g.cases.push_back({o, lang_deg(i), lang_deg(j), lang_deg(k)});
        regs.push_back(std::move(g));
    }
    {
        euler_regime g{"multiples of 90 degrees +- 1e-7", input_kind::exact, {}};
        const ld d = 1e-7L, q90 = pi / 2;
        for (int o = 0; o < 24; ++o)
            for (int i = -2; i <= 2; ++i)
                for (int j = -2; j <= 2; ++j)
                    for (int k = -2; k <= 2; ++k)
                        for (int n = 0; n < 2; ++n) {
                            const ld da = r.uniform() < 0.5L ? -d : d, db = n == 0 ? -d : d, dc = r.uniform() < 0.5L ? -d : d;
                            g.cases.push_back({o, lang_rad(i * q90 + da), lang_rad(j * q90 + db), lang_rad(k * q90 + dc)});
                        }
        regs.push_back(std::move(g));
    }
    struct band {
        const char* name;
        std::vector<ld> deltas;
    };
    const std::vector<band> bands = {
        {"1e-1 .. 1e-2 from lock", {1e-1L, 3e-2L, 1e-2L}}, {"within 1e-4 of lock", {1e-3L, 1e-4L}},
        {"within 1e-6 of lock", {1e-5L, 1e-6L}},           {"within 1e-8 of lock", {1e-7L, 1e-8L}},
        {"within 1e-10 of lock", {1e-9L, 1e-10L}},         {"within 1e-12 of lock", {1e-11L, 1e-12L}},
    };
    for (const band& bd : bands) {
        euler_regime g{bd.name, input_kind::exact, {}};
        for (int o = 0; o < 24; ++o) {
            const order_spec& s = order_specs()[static_cast<std::size_t>(o)];
            for (ld delta : bd.deltas)
                for (ld b : near_lock_middles(s, delta))
                    for (const auto& ac : random_outer(r, outer)) g.cases.push_back({o, lang_rad(ac[0]), lang_rad(b), lang_rad(ac[1])});
        }
        regs.push_back(std::move(g));
    }
    {
        euler_regime g{"exact lock", input_kind::exact, {}};
        for (int o = 0; o < 24; ++o) {
            const order_spec& s = order_specs()[static_cast<std::size_t>(o)];
            for (int n = 0; n < 2; ++n)
                for (const auto& ac : random_outer(r, 2 * outer)) {
                    g.cases.push_back({o, lang_rad(ac[0]), exact_lock(s, n), lang_rad(ac[1])});
                    // the lock angle rounded to T, composed exactly
                    g.cases.push_back({o, lang_rad(ac[0]), lang_rad(static_cast<ld>(static_cast<T>(lock_angles(s)[static_cast<std::size_t>(n)]))),
                                       lang_rad(ac[1])});
                }
        }
        regs.push_back(std::move(g));
    }
    for (const input_kind kind : {input_kind::via_quat, input_kind::via_mat3}) {
        // "via quaternions": q = euler_to_quat in T, the matrix to_mat3(q); "via matrices":
        // m = euler_to_mat3 in T, the quaternion to_quat(m)
        const std::string via = kind == input_kind::via_quat ? "via quaternions computed in T" : "via matrices computed in T";
        euler_regime gen{via + " (generic)", kind, {}};
        euler_regime lock{via + " (near and at lock)", kind, {}};
        for (int o = 0; o < 24; ++o) {
            const order_spec& s = order_specs()[static_cast<std::size_t>(o)];
            for (int i = 0; i < 4 * outer; ++i) {
                const ld b = s.proper() ? r.uniform(0, pi) : r.uniform(-pi / 2, pi / 2);
                gen.cases.push_back({o, lang_rad(r.uniform(-pi, pi)), lang_rad(b), lang_rad(r.uniform(-pi, pi))});
                if (kind == input_kind::via_quat) {  // and uniformly random rotations, rounded to T as quaternions
                    euler_case k{o, lang_rad(0), lang_rad(0), lang_rad(0)};
                    k.has_rotation = true;
                    k.rotation = r.unit_quat();
                    gen.cases.push_back(k);
                }
            }
            for (ld delta : {1e-2L, 1e-4L, 1e-6L, 1e-8L, 1e-10L, 1e-12L, 0.0L})
                for (ld b : near_lock_middles(s, delta))
                    for (const auto& ac : random_outer(r, outer / 2 + 1)) lock.cases.push_back({o, lang_rad(ac[0]), lang_rad(b), lang_rad(ac[1])});
        }
        regs.push_back(std::move(gen));
        regs.push_back(std::move(lock));
    }
    regs.push_back(lock_threshold_regime<T>());
    return regs;
}

// ---- GLM's counterparts ---------------------------------------------------------------------------

template <class T>
using glm_mat4 = glm::mat<4, 4, T, glm::defaultp>;

/// GLM's three-axis builder for an order (gtx/euler_angles.hpp): eulerAngleXYZ(t1, t2, t3) is
/// Rx(t1) Ry(t2) Rz(t3), intrinsic_xyz, and likewise for the other 11; GLM has no extrinsic
/// builders. False where GLM has none.
template <class T>
bool glm_build(xform::euler_order o, T t1, T t2, T t3, glm_mat4<T>& out) {
    using O = xform::euler_order;
    switch (o) {
        case O::intrinsic_xyz: out = glm::eulerAngleXYZ(t1, t2, t3); return true;
        case O::intrinsic_xzy: out = glm::eulerAngleXZY(t1, t2, t3); return true;
        case O::intrinsic_yxz: out = glm::eulerAngleYXZ(t1, t2, t3); return true;
        case O::intrinsic_yzx: out = glm::eulerAngleYZX(t1, t2, t3); return true;
        case O::intrinsic_zxy: out = glm::eulerAngleZXY(t1, t2, t3); return true;
        case O::intrinsic_zyx: out = glm::eulerAngleZYX(t1, t2, t3); return true;
        case O::intrinsic_xyx: out = glm::eulerAngleXYX(t1, t2, t3); return true;
        case O::intrinsic_xzx: out = glm::eulerAngleXZX(t1, t2, t3); return true;
        case O::intrinsic_yxy: out = glm::eulerAngleYXY(t1, t2, t3); return true;
        case O::intrinsic_yzy: out = glm::eulerAngleYZY(t1, t2, t3); return true;
        case O::intrinsic_zxz: out = glm::eulerAngleZXZ(t1, t2, t3); return true;
        case O::intrinsic_zyz: out = glm::eulerAngleZYZ(t1, t2, t3); return true;
        default: return false;
    }
}

/// GLM's extractor for an order (extractEulerAngleXYZ ...), the inverse of the builder of the
/// same name. False where GLM has none.
template <class T>
bool glm_extract(xform::euler_order o, const glm_mat4<T>& m, T& t1, T& t2, T& t3) {
    using O = xform::euler_order;
    switch (o) {
        case O::intrinsic_xyz: glm::extractEulerAngleXYZ(m, t1, t2, t3); return true;
        case O::intrinsic_xzy: glm::extractEulerAngleXZY(m, t1, t2, t3); return true;
        case O::intrinsic_yxz: glm::extractEulerAngleYXZ(m, t1, t2, t3); return true;
        case O::intrinsic_yzx: glm::extractEulerAngleYZX(m, t1, t2, t3); return true;
        case O::intrinsic_zxy: glm::extractEulerAngleZXY(m, t1, t2, t3); return true;
        case O::intrinsic_zyx: glm::extractEulerAngleZYX(m, t1, t2, t3); return true;
        case O::intrinsic_xyx: glm::extractEulerAngleXYX(m, t1, t2, t3); return true;
        case O::intrinsic_xzx: glm::extractEulerAngleXZX(m, t1, t2, t3); return true;
        case O::intrinsic_yxy: glm::extractEulerAngleYXY(m, t1, t2, t3); return true;
        case O::intrinsic_yzy: glm::extractEulerAngleYZY(m, t1, t2, t3); return true;
        case O::intrinsic_zxz: glm::extractEulerAngleZXZ(m, t1, t2, t3); return true;
        case O::intrinsic_zyz: glm::extractEulerAngleZYZ(m, t1, t2, t3); return true;
        default: return false;
    }
}

/// GLM's quaternion Euler angles: glm::eulerAngles(q) is (pitch, yaw, roll) and glm::quat(vec3)
/// builds Rz(roll) Ry(yaw) Rx(pitch) from them: extrinsic_xyz, angles in sequence order.
inline constexpr xform::euler_order glm_quat_order = xform::euler_order::extrinsic_xyz;

} // namespace xt::euler

namespace xt::acc {

/// Every accuracy row of euler.hpp for type T: composition, extraction from matrices (Shoemake)
/// and from quaternions (Bernardes-Viollet), conversion between orders; worst case per regime, in
/// eps of T, xform and GLM's nearest equivalent where GLM has one.
template <class T>
std::vector<row> measure_euler() {
    using namespace xt::euler;
    using xform::euler_angles;
    std::deque<row> rows;  // a deque: `add` hands out references that must stay valid
    auto add = [&rows](const char* conv, const char* metric, ld bound, const std::string& reg) -> worst& {
        rows.push_back({conv, metric, bound, reg, {}});
        return rows.back().w;
    };
    const ld pi = rng::pi();

    // ---- composition: angles rounded to T; reference the long double product of those angles
    {
        struct comp_regime {
            std::string name;
            std::vector<euler_case> cases;
        };
        std::vector<comp_regime> cr;
        rng r(103);
        comp_regime gen{"generic (random angles)", {}};
        for (int o = 0; o < 24; ++o)
            for (int i = 0; i < 64; ++i)
                gen.cases.push_back({o, lang_rad(r.uniform(-pi, pi)), lang_rad(r.uniform(-pi, pi)), lang_rad(r.uniform(-pi, pi))});
        cr.push_back(gen);
        comp_regime big{"angles beyond 2 pi (up to 20 pi)", {}};
        for (int o = 0; o < 24; ++o)
            for (int i = 0; i < 32; ++i)
                big.cases.push_back({o, lang_rad(r.uniform(-20 * pi, 20 * pi)), lang_rad(r.uniform(-20 * pi, 20 * pi)),
                                     lang_rad(r.uniform(-20 * pi, 20 * pi))});
        cr.push_back(big);
        comp_regime m90{"multiples of 90 degrees", {}};
        for (int o = 0; o < 24; ++o)
            for (int i = -180; i <= 180; i += 90)
                for (int j = -180; j <= 180; j += 90)
                    for (int k = -180; k <= 180; k += 90) m90.cases.push_back({o, lang_deg(i), lang_deg(j), lang_deg(k)});
        cr.push_back(m90);
        for (const comp_regime& g : cr) {
            worst& em = add("Euler to mat3", "max entry error", 3, g.name);
            worst& eq = add("Euler to quat", "quat error up to sign", 3, g.name);
            worst& en = add("Euler to quat", "unit norm error", 2, g.name);
            worst& ec = add("Euler to quat vs to mat3", "rotation error", 4, g.name);
            for (const euler_case& k : g.cases) {
                const order_spec& s = order_specs()[static_cast<std::size_t>(k.order)];
                const euler_angles<T> e{static_cast<T>(k.a.rad), static_cast<T>(k.b.rad), static_cast<T>(k.c.rad)};
                const lmat3 ref = compose(s, e);
                const lquat refq = lquat_from_lmat3(ref);
                const xform::mat3<T> m = xform::euler_to_mat3(s.order, e);
                const xform::quat<T> q = xform::euler_to_quat(s.order, e);
                em.add_xform(in_eps<T>(max_abs_diff(ref, m)));
                eq.add_xform(in_eps<T>(quat_distance_up_to_sign(refq, q)));
                en.add_xform(in_eps<T>(unit_norm_error(q)));
                ec.add_xform(in_eps<T>(rotation_distance(to_lmat3(to_ld(q)), m)));
                glm_mat4<T> gm;
                if (glm_build(s.order, e.first, e.second, e.third, gm))
                    em.add_glm(in_eps<T>(max_abs_diff(ref, xform::from_glm(glm::mat<3, 3, T, glm::defaultp>(gm)))));
                if (s.order == glm_quat_order) {
                    const xform::quat<T> gq = xform::from_glm(glm::qua<T, glm::defaultp>(glm::vec<3, T, glm::defaultp>(e.first, e.second, e.third)));
                    eq.add_glm(in_eps<T>(quat_distance_up_to_sign(refq, gq)));
                    en.add_glm(in_eps<T>(unit_norm_error(gq)));
                }
            }
        }
    }

    // ---- extraction, every regime, from the matrix and from the quaternion
    for (const euler_regime& g : extraction_regimes<T>(15)) {
        worst& mm = add("Euler from mat3 (Shoemake)", "middle angle error", 3, g.name);
        worst& mr = add("Euler from mat3 (Shoemake)", "reconstruction (rotation error)", 6, g.name);
        worst& qm = add("Euler from quat (Bernardes-Viollet)", "middle angle error", 3, g.name);
        worst& qr = add("Euler from quat (Bernardes-Viollet)", "reconstruction (rotation error)", 6, g.name);
        for (const euler_case& k : g.cases) {
            const order_spec& s = order_specs()[static_cast<std::size_t>(k.order)];
            const euler_inputs<T> in = inputs_of<T>(k, g.kind);
            const inspection im = inspect(s, xform::euler_from_mat3(s.order, in.m), in.m_rotation, in.m_middle);
            mm.add_xform(in_eps<T>(im.middle_err));
            mr.add_xform(in_eps<T>(im.recon_err));
            const inspection iq = inspect(s, xform::euler_from_quat(s.order, in.q), in.q_rotation, in.q_middle);
            qm.add_xform(in_eps<T>(iq.middle_err));
            qr.add_xform(in_eps<T>(iq.recon_err));
            T t1 = 0, t2 = 0, t3 = 0;
            if (glm_extract(s.order, glm_mat4<T>(xform::to_glm(in.m)), t1, t2, t3)) {
                mm.add_glm(in_eps<T>(std::fabs(static_cast<ld>(t2) - in.m_middle)));
                mr.add_glm(in_eps<T>(rotation_distance(in.m_rotation, compose(s, euler_angles<T>{t1, t2, t3}))));
            }
            if (s.order == glm_quat_order) {
                const glm::vec<3, T, glm::defaultp> ga = glm::eulerAngles(xform::to_glm(in.q));
                qm.add_glm(in_eps<T>(std::fabs(static_cast<ld>(ga.y) - in.q_middle)));
                qr.add_glm(in_eps<T>(rotation_distance(in.q_rotation, compose(s, euler_angles<T>{ga.x, ga.y, ga.z}))));
            }
        }
    }

    // ---- conversion between orders: the rotation of the input angles is kept
    {
        rng r(107);
        worst& cg = add("convert_euler (all 576 pairs)", "rotation error", 7, "generic (random angles)");
        worst& cl = add("convert_euler (all 576 pairs)", "rotation error", 7, "source at or near lock");
        for (int from = 0; from < 24; ++from) {
            const order_spec& sf = order_specs()[static_cast<std::size_t>(from)];
            for (int to = 0; to < 24; ++to) {
                const order_spec& st = order_specs()[static_cast<std::size_t>(to)];
                for (int i = 0; i < 6; ++i) {
                    const bool lock = i >= 4;
                    const ld b = lock ? lock_angles(sf)[static_cast<std::size_t>(i - 4)] + (i == 5 ? 1e-9L : 0)
                                      : (sf.proper() ? r.uniform(0, pi) : r.uniform(-pi / 2, pi / 2));
                    const euler_angles<T> e{static_cast<T>(r.uniform(-pi, pi)), static_cast<T>(b), static_cast<T>(r.uniform(-pi, pi))};
                    const lmat3 ref = compose(sf, e);
                    const xform::euler_result<T> c = xform::convert_euler(sf.order, e, st.order);
                    (lock ? cl : cg).add_xform(in_eps<T>(rotation_distance(ref, compose(st, c.angles))));
                }
            }
        }
    }
    return std::vector<row>(rows.begin(), rows.end());
}

} // namespace xt::acc

#endif // XFORM_TEST_EULER_ACCURACY_HPP
