// Test support: the accuracy sweeps of interpolation (slerp, slerp_long, nlerp, squad and its
// intermediate points, the C2 rotation spline's evaluation, dual-quaternion ScLERP and blending),
// shared by the conformance test that asserts the bounds (tests/test_interp_accuracy.cpp) and
// the generator of docs/accuracy.md (tests/accuracy_report.cpp).
//
// Every sweep measures xform and GLM on the same rounded inputs against a long double evaluation
// of the same defining formula on those inputs (tests/support/slerp_reference.hpp,
// lie_reference.hpp), worst case per regime, in units of the tested type's epsilon.
#ifndef XFORM_TEST_INTERP_ACCURACY_HPP
#define XFORM_TEST_INTERP_ACCURACY_HPP

#include <cmath>
#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include <xform/dual_quat.hpp>
#include <xform/glm.hpp>
#include <xform/interpolate.hpp>
#include <xform/spline.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/dual_quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include "generators.hpp"
#include "lie_reference.hpp"
#include "reference.hpp"
#include "rotation_accuracy.hpp"
#include "rotation_reference.hpp"
#include "slerp_reference.hpp"

namespace xt::acc {

namespace interp {

/// A regime of quaternion pairs: the rotation angle between q0 and q1 (radians).
struct pair_regime {
    std::string name;
    ld lo, hi;  // angles uniform in [lo, hi] (log-uniform when lo > 0 and hi / lo > 100)
};

inline ld draw_angle(rng& r, const pair_regime& g) {
    if (g.lo > 0 && g.hi / g.lo > 100) return std::exp(r.uniform(std::log(g.lo), std::log(g.hi)));
    return r.uniform(g.lo, g.hi);
}

inline std::vector<pair_regime> pair_regimes() {
    const ld pi = rng::pi();
    return {{"small angle (1e-7 .. 1e-2 rad)", 1e-7L, 1e-2L},
            {"generic (1e-2 .. pi - 1e-2)", 1e-2L, pi - 1e-2L},
            {"near pi (pi - 1e-2 .. pi - 1e-7)", pi - 1e-2L, pi - 1e-7L}};
}

/// Interpolation parameters: the ends, the middle, quarters, a third, and extrapolation.
template <class T>
std::vector<T> params() {
    return {T(0), T(1), T(0.5), T(0.25), T(0.75), static_cast<T>(1.0L / 3), T(0.9), T(-0.1), T(1.1)};
}

inline ld max_component_diff(const lquat& a, const lquat& b) {
    return max_nan(max_nan(std::fabs(a.x - b.x), std::fabs(a.y - b.y)), max_nan(std::fabs(a.z - b.z), std::fabs(a.w - b.w)));
}
template <class T>
ld quat_error(const lquat& ref, const xform::quat<T>& q) {
    return max_component_diff(ref, xt::to_ld(q));
}
template <class T>
xform::quat<T> from_glm_q(const glm::qua<T, glm::defaultp>& q) {
    return xform::from_glm(q);
}

/// A rounded unit quaternion q0 and q1 = +-(q0 * rotation by `angle` about a random axis), rounded.
template <class T>
void draw_pair(rng& r, ld angle, xform::quat<T>& q0, xform::quat<T>& q1, bool negate) {
    const lquat a = r.unit_quat();
    lquat b = a * axis_angle_lquat(r.unit_vector(), angle);
    if (negate) b = lq::neg(b);
    q0 = from_ld<T>(a);
    q1 = from_ld<T>(b);
}

// ---- long double dual quaternions -----------------------------------------------------------

struct ldq {
    lquat real, dual;
};
template <class T>
ldq to_ldq(const xform::dual_quat<T>& q) {
    return {xt::to_ld(q.real), xt::to_ld(q.dual)};
}
/// The rigid transform of a (not necessarily unit) dual quaternion: rotation normalize(real),
/// translation 2 vec(dual conj(real)) / |real|^2.
inline lrigid to_lrigid(const ldq& q) {
    const ld n = norm(q.real);
    const lvec3 t = (q.dual * conj(q.real)).vec() * (2 / (n * n));
    return {normalize(q.real), t};
}
/// The unit dual quaternion of a rigid transform: (q, (t, 0) q / 2).
inline ldq from_lrigid(const lrigid& x) { return {x.q, lq::scaled(make_lquat(x.t, 0) * x.q, 0.5L)}; }
/// xform's normalize in long double: r = real / |real|, d = dual / |real|, dual = d - r (r . d).
inline ldq normalize_ldq(const ldq& q) {
    const ld n = norm(q.real);
    const lquat r = lq::scaled(q.real, 1 / n), d = lq::scaled(q.dual, 1 / n);
    return {r, lq::sub(d, lq::scaled(r, lq::dot4(r, d)))};
}
inline ld max_component_diff(const ldq& a, const ldq& b) {
    return max_nan(max_component_diff(a.real, b.real), max_component_diff(a.dual, b.dual));
}

template <class T>
glm::tdualquat<T, glm::defaultp> to_glm_dq(const xform::dual_quat<T>& q) {
    return {xform::to_glm(q.real), xform::to_glm(q.dual)};
}

/// A rounded unit dual quaternion: a random rotation and a translation of size `scale`.
template <class T>
xform::dual_quat<T> draw_dq(rng& r, ld scale) {
    const xform::quat<T> q = from_ld<T>(r.unit_quat());
    const xform::vec3<T> t = from_ld<T>(r.unit_vector() * (scale * r.uniform(0.5L, 1)));
    return xform::to_dual_quat(xform::rigid<T>{q, t});
}

} // namespace interp

/// Every accuracy row of interpolation for type T.
template <class T>
std::vector<row> measure_interp() {
    using namespace interp;
    using xform::quat;
    std::deque<row> rows;
    auto add = [&rows](const char* conv, const char* metric, ld bound, const std::string& reg) -> worst& {
        rows.push_back({conv, metric, bound, reg, {}});
        return rows.back().w;
    };
    const std::vector<T> ts = params<T>();

    // slerp (shortest path) and GLM's slerp (which also flips), against the long double slerp on
    // the aligned arc; slerp_long (no flip) and GLM's mix (no flip), against the long double arc.
    for (const pair_regime& g : pair_regimes()) {
        worst& se = add("slerp", "quat error", 3, g.name);
        worst& sn = add("slerp", "|1 - |q||, t in [0, 1]", 2, g.name);
        worst& le = add("slerp_long (no flip)", "quat error", 3, g.name);
        worst& ln = add("slerp_long (no flip)", "|1 - |q||, t in [0, 1]", 2, g.name);
        worst& ne = add("nlerp", "quat error", 4, g.name);
        worst& nn = add("nlerp", "|1 - |q||", 2, g.name);
        rng r(101);
        for (int i = 0; i < 1000; ++i) {
            quat<T> q0, q1;
            draw_pair<T>(r, draw_angle(r, g), q0, q1, i % 2 == 1);
            const quat<T> p = xform::dot(q0, q1) < T(0) ? -q1 : q1;
            const lquat l0 = xt::to_ld(q0), l1 = xt::to_ld(q1), lp = xt::to_ld(p);
            for (const T t : ts) {
                const ld tl = static_cast<ld>(t);
                const lquat ref = lq::slerp_arc_ld(l0, lp, tl);
                const quat<T> s = xform::slerp(q0, q1, t);
                // extrapolated results inherit the inputs' norm error, amplified by |1 - t| + |t|
                // (tests/test_interpolate.cpp): the norm bound is for t in [0, 1]
                const bool inside = t >= T(0) && t <= T(1);
                se.add_xform(in_eps<T>(quat_error(ref, s)));
                if (inside) sn.add_xform(in_eps<T>(unit_norm_error(s)));
                const quat<T> gs = from_glm_q<T>(glm::slerp(xform::to_glm(q0), xform::to_glm(q1), t));
                se.add_glm(in_eps<T>(quat_error(ref, gs)));
                if (inside) sn.add_glm(in_eps<T>(unit_norm_error(gs)));

                const lquat lref = lq::slerp_arc_ld(l0, l1, tl);
                const quat<T> sl = xform::slerp_long(q0, q1, t);
                le.add_xform(in_eps<T>(quat_error(lref, sl)));
                if (inside) ln.add_xform(in_eps<T>(unit_norm_error(sl)));
                const quat<T> gm = from_glm_q<T>(glm::mix(xform::to_glm(q0), xform::to_glm(q1), t));
                le.add_glm(in_eps<T>(quat_error(lref, gm)));
                if (inside) ln.add_glm(in_eps<T>(unit_norm_error(gm)));

                // nlerp: its definition normalize((1 - t) q0 + t q1') in long double.
                const lquat nref = normalize(lq::add(lq::scaled(l0, 1 - tl), lq::scaled(lp, tl)));
                const quat<T> nl = xform::nlerp(q0, q1, t);
                ne.add_xform(in_eps<T>(quat_error(nref, nl)));
                nn.add_xform(in_eps<T>(unit_norm_error(nl)));
                if (t >= T(0) && t <= T(1)) {  // glm::lerp asserts t in [0, 1]
                    const quat<T> gn = from_glm_q<T>(glm::normalize(glm::lerp(xform::to_glm(q0), xform::to_glm(p), t)));
                    ne.add_glm(in_eps<T>(quat_error(nref, gn)));
                    nn.add_glm(in_eps<T>(unit_norm_error(gn)));
                }
            }
        }
    }
    // slerp_long near the antipode: q1 = -(q0 rotated by a small angle), the 4D angle near pi.
    {
        const std::string reg = "q1 near -q0 (4D angle pi - 1e-7 .. pi - 1e-2)";
        worst& le = add("slerp_long (no flip)", "quat error", 3, reg);
        worst& ln = add("slerp_long (no flip)", "|1 - |q||, t in [0, 1]", 2, reg);
        rng r(103);
        for (int i = 0; i < 1000; ++i) {
            quat<T> q0, q1;
            draw_pair<T>(r, std::exp(r.uniform(std::log(1e-7L), std::log(1e-2L))), q0, q1, true);
            const lquat l0 = xt::to_ld(q0), l1 = xt::to_ld(q1);
            for (const T t : ts) {
                const lquat lref = lq::slerp_arc_ld(l0, l1, static_cast<ld>(t));
                const quat<T> sl = xform::slerp_long(q0, q1, t);
                const bool inside = t >= T(0) && t <= T(1);
                le.add_xform(in_eps<T>(quat_error(lref, sl)));
                if (inside) ln.add_xform(in_eps<T>(unit_norm_error(sl)));
                const quat<T> gm = from_glm_q<T>(glm::mix(xform::to_glm(q0), xform::to_glm(q1), t));
                le.add_glm(in_eps<T>(quat_error(lref, gm)));
                if (inside) ln.add_glm(in_eps<T>(unit_norm_error(gm)));
            }
        }
    }

    // squad_intermediate and squad: keys q_{k+1} = q_k exp(step), steps of the regime's angle.
    // References: the defining formulas in long double on the rounded keys (and, for squad, on the
    // rounded intermediate points xform computed): s = q exp(-(log(q^-1 q_next) + log(q^-1 q_prev)) / 4),
    // squad = slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2 t (1 - t)) on the aligned arcs.
    // GLM: glm::intermediate and glm::squad on the same (sign-aligned) inputs.
    for (const pair_regime& g : pair_regimes()) {
        if (g.lo > 3) continue;  // keys pi apart: the intermediate point is ill-defined
        worst& ie = add("squad_intermediate", "quat error", 2, g.name);
        // squad = slerp(slerp(q0, q1, t), slerp(s0, s1, t), h = 2 t (1 - t)), each slerp within 3
        // eps (its bound above): the two inner slerps' errors pass through the outer one with
        // weights (1 - h) and h (to first order: the inner results are close, their arc short),
        // at most 3 eps, plus the outer slerp's own 3 eps; h's rounding (2 u relative) moves the
        // result by 2 u h |arc|, second order. Bound 6 (tests/test_spline.cpp and spline.hpp
        // agree; measured up to 3.01, float, GCC -O1 -ffp-contract=off, and 3.46 at other seeds)
        worst& qe = add("squad", "quat error", 6, g.name);
        worst& qn = add("squad", "|1 - |q||, t in [0, 1]", 3.5L, g.name);
        rng r(107);
        for (int i = 0; i < 600; ++i) {
            lquat k[4];
            k[0] = r.unit_quat();
            for (int j = 1; j < 4; ++j) k[j] = k[j - 1] * axis_angle_lquat(r.unit_vector(), std::fmin(draw_angle(r, g), 2.5L));
            quat<T> q[4];
            lquat ql[4];
            for (int j = 0; j < 4; ++j) {
                q[j] = from_ld<T>(k[j]);
                ql[j] = xt::to_ld(q[j]);
            }
            quat<T> s[2];
            lquat sl[2];
            for (int j = 0; j < 2; ++j) {
                s[j] = xform::squad_intermediate(q[j], q[j + 1], q[j + 2]);
                sl[j] = xt::to_ld(s[j]);
                const lquat& c = ql[j + 1];
                const lvec3 rn = log_ld(conj(c) * ql[j + 2]), rp = log_ld(conj(c) * ql[j]);
                const lquat ref = c * exp_lquat((rn + rp) * -0.25L);
                ie.add_xform(in_eps<T>(quat_error(ref, s[j])));
                const quat<T> gi =
                    from_glm_q<T>(glm::intermediate(xform::to_glm(q[j]), xform::to_glm(q[j + 1]), xform::to_glm(q[j + 2])));
                ie.add_glm(in_eps<T>(quat_distance_up_to_sign(ref, gi)));
            }
            // the segment from q[1] to q[2] with s[0] (of q[1]) and s[1] (of q[2])
            const lquat a0 = ql[1];
            const lquat p1 = lq::dot4(a0, ql[2]) < 0 ? lq::neg(ql[2]) : ql[2];
            const lquat b0 = lq::dot4(a0, sl[0]) < 0 ? lq::neg(sl[0]) : sl[0];
            const lquat b1 = lq::dot4(p1, sl[1]) < 0 ? lq::neg(sl[1]) : sl[1];
            const quat<T> gp1 = from_ld<T>(p1), gb0 = from_ld<T>(b0), gb1 = from_ld<T>(b1);  // exact sign flips
            for (const T t : ts) {
                const ld tl = static_cast<ld>(t);
                const ld h = static_cast<ld>(T(2) * t * (T(1) - t));  // the rounded weight xform computes
                const lquat ref = lq::slerp_arc_ld(lq::slerp_arc_ld(a0, p1, tl), lq::slerp_arc_ld(b0, b1, tl), h);
                const quat<T> x = xform::squad(q[1], s[0], s[1], q[2], t);
                const bool inside = t >= T(0) && t <= T(1);
                qe.add_xform(in_eps<T>(quat_error(ref, x)));
                if (inside) qn.add_xform(in_eps<T>(unit_norm_error(x)));
                const quat<T> gs = from_glm_q<T>(
                    glm::squad(xform::to_glm(q[1]), xform::to_glm(gp1), xform::to_glm(gb0), xform::to_glm(gb1), t));
                qe.add_glm(in_eps<T>(quat_distance_up_to_sign(ref, gs)));
                if (inside) qn.add_glm(in_eps<T>(unit_norm_error(gs)));
            }
        }
    }

    // The C2 rotation spline: evaluate(segment, t) against the long double evaluation of the
    // segment's formula q0 exp(r(tau)), r(tau) = c1 tau + c2 tau^2 + c3 tau^3, on the rounded
    // coefficients; error relative to 1 rad + |c1| tau + |c2| tau^2 + |c3| tau^3 (the scale of r).
    // GLM has no rotation spline.
    for (const ld step : {0.3L, 1.5L, 3.0L}) {
        const std::string reg = step < 1 ? "keys 0.3 rad apart" : (step < 2 ? "keys 1.5 rad apart" : "keys 3 rad apart");
        // tests/test_spline.cpp's bounds for the segment evaluation (the doc comment: 2 eps at the
        // last key)
        worst& er = add("rotation spline evaluate", "rotation error / (1 + |r| scale)", 2.5L, reg);
        worst& en = add("rotation spline evaluate", "|1 - |q||", 3, reg);
        rng r(109);
        constexpr std::size_t n = 8;
        for (int rep = 0; rep < 40; ++rep) {
            T times[n];
            quat<T> keys[n];
            lquat k = r.unit_quat();
            ld time = 0;
            for (std::size_t j = 0; j < n; ++j) {
                times[j] = static_cast<T>(time);
                keys[j] = from_ld<T>(k);
                time += r.uniform(0.5L, 2);
                k = k * axis_angle_lquat(r.unit_vector(), step * r.uniform(0.5L, 1));
            }
            xform::rotation_spline_segment<T> segs[n - 1];
            xform::rotation_spline_scratch<T> scratch[n];
            if (xform::build_rotation_spline(times, keys, n, segs, scratch) != xform::spline_status::ok) {
                er.add_xform(std::numeric_limits<ld>::quiet_NaN());  // a failed build fails the row
                continue;
            }
            for (const auto& seg : segs) {
                const lvec3 c1 = xt::to_ld(seg.c1), c2 = xt::to_ld(seg.c2), c3 = xt::to_ld(seg.c3);
                for (int j = 0; j <= 8; ++j) {
                    const T t = static_cast<T>(static_cast<ld>(seg.t0) + (static_cast<ld>(seg.t1) - static_cast<ld>(seg.t0)) * j / 8);
                    const ld tau = static_cast<ld>(t - seg.t0);  // xform's rounded tau (exact by Sterbenz for most)
                    const lvec3 rv = (c1 + (c2 + c3 * tau) * tau) * tau;
                    const lquat ref = xt::to_ld(seg.q0) * exp_lquat(rv);
                    const ld scale = 1 + (length(c1) + (length(c2) + length(c3) * std::fabs(tau)) * std::fabs(tau)) * std::fabs(tau);
                    const quat<T> x = xform::evaluate(seg, t).rotation;
                    er.add_xform(in_eps<T>(quat_rotation_distance(ref, x) / scale));
                    en.add_xform(in_eps<T>(unit_norm_error(x)));
                }
            }
        }
    }

    // Dual quaternions: ScLERP a * (a^-1 b')^t against the long double screw motion
    // a exp(t log(a^-1 b')) (SE(3) exp and log of lie_reference.hpp) on the rounded inputs;
    // blend normalize((1 - t) a + t b') against its long double definition (xform's normalize:
    // the dual part made orthogonal to the real one). GLM has no ScLERP; its nearest blend is
    // normalize(lerp(a, b, t)) (gtx/dual_quaternion.hpp), whose normalize only divides by |real|.
    struct dq_regime {
        const char* name;
        ld lo, hi;  // relative rotation angle
        bool extrapolate;
    };
    const ld pi = rng::pi();
    for (const dq_regime& g : {dq_regime{"generic, t in [0, 1]", 1e-2L, pi - 1e-2L, false},
                               dq_regime{"small angle (1e-6 .. 1e-2), t in [0, 1]", 1e-6L, 1e-2L, false},
                               dq_regime{"near pi (pi - 1e-2 .. pi - 1e-6), t in [0, 1]", pi - 1e-2L, pi - 1e-6L, false},
                               dq_regime{"generic, t in {-1, -0.5, 1.5, 2, 3}", 1e-2L, pi - 1e-2L, true}}) {
        // tests/test_dual_quat.cpp's bounds (the doc comment's measured figures: 5.7 and 3.5 for t
        // in [0, 1], 7.2 and 5.7 per max(1, |t|) over every regime)
        const bool near_pi = g.lo > 3;
        const ld rb = g.extrapolate ? 5.75L : (near_pi ? 7.5L : 6.25L), tb = g.extrapolate ? 4.25L : (near_pi ? 3.75L : 4);
        worst& sr = add("dual quat sclerp", g.extrapolate ? "rotation error / max(1, |t|)" : "rotation error", rb, g.name);
        worst& st = add("dual quat sclerp",
                        g.extrapolate ? "translation error / max(1, |t_a| + |t_b|) / max(1, |t|)" : "translation error / max(1, |t_a| + |t_b|)", tb, g.name);
        worst* be = nullptr;
        worst* bn = nullptr;
        if (!g.extrapolate) {
            // tests/test_dual_quat.cpp's bounds (first order in u = eps / 2, dual_quat.hpp's blend):
            // the sum s = (1 - t) a + t b': the rounding of 1 - t and the two products and the sum,
            // |err s|_2 <= u (2 (1 - t) + t + |s|) <= 3 u, divided by |s| >= 1/sqrt(2) (dot(a, b')
            // >= 0): 3 sqrt(2) u = 2.12 eps; normalize: |real|^2 (4 u), sqrt (u/2 of it, 2 u + u),
            // the reciprocal (u) and the product (u): 5 u = 2.5 eps; the dual part, of size
            // |t| / 2, takes the same relative error per max(1, |t_a| + |t_b|). Bound 4.75 (was 1,
            // exceeded: 1.25 measured without FMA, translations 1e-3); 1.75 for the norm (the
            // doc comment: unit within 1.4 measured)
            be = &add("dual quat blend (2 transforms)", "component error / max(1, |t_a| + |t_b|)", 4.75L, g.name);
            bn = &add("dual quat blend (2 transforms)", "|1 - |real||", 1.75L, g.name);
        }
        rng r(113);
        const std::vector<T> tv = g.extrapolate ? std::vector<T>{T(-1), T(-0.5), T(1.5), T(2), T(3)} : std::vector<T>{T(0), T(0.25), T(0.5), T(0.75), T(1), static_cast<T>(1.0L / 3)};
        for (int i = 0; i < 600; ++i) {
            const ld scale = i % 3 == 0 ? 1e-3L : (i % 3 == 1 ? 1 : 100);
            const xform::dual_quat<T> a = draw_dq<T>(r, scale);
            // b: a composed with a random screw of the regime's angle
            const ld ang = draw_angle(r, {"", g.lo, g.hi});
            const lrigid rel{axis_angle_lquat(r.unit_vector(), ang), r.unit_vector() * (scale * r.uniform(0.2L, 1))};
            const lrigid bl = to_lrigid(to_ldq(a)) * rel;
            xform::dual_quat<T> b = xform::to_dual_quat(xform::rigid<T>{from_ld<T>(bl.q), from_ld<T>(bl.t)});
            if (i % 2 == 1) b = -b;
            const ldq al = to_ldq(a), blq = to_ldq(b);
            const bool flip = xform::dot(a.real, b.real) < T(0);
            const ldq bp = flip ? ldq{lq::neg(blq.real), lq::neg(blq.dual)} : blq;
            const lrigid A = to_lrigid(al), B = to_lrigid(bp);
            const ltwist xi = se3_log_ld(inverse(A) * B);
            const ld tscale = std::fmax(1, length(A.t) + length(B.t));
            for (const T t : tv) {
                const ld tl = static_cast<ld>(t);
                const lrigid ref = A * se3_exp_ld(xi * tl);
                const lrigid x = to_lrigid(to_ldq(xform::sclerp(a, b, t)));
                const ld tdiv = g.extrapolate ? std::fmax(1, std::fabs(tl)) : 1;
                sr.add_xform(in_eps<T>(quat_rotation_distance(ref.q, x.q) / tdiv));
                st.add_xform(in_eps<T>(length(ref.t - x.t) / tscale / tdiv));
                if (be) {
                    const ldq sum{lq::add(lq::scaled(al.real, 1 - tl), lq::scaled(bp.real, tl)),
                                  lq::add(lq::scaled(al.dual, 1 - tl), lq::scaled(bp.dual, tl))};
                    const ldq bref = normalize_ldq(sum);
                    const xform::dual_quat<T> xb = xform::blend(a, b, t);
                    be->add_xform(in_eps<T>(max_component_diff(bref, to_ldq(xb)) / tscale));
                    bn->add_xform(in_eps<T>(unit_norm_error(xb.real)));
                    const auto gb = glm::normalize(glm::lerp(to_glm_dq(a), to_glm_dq(b), t));
                    // GLM's normalize leaves the dual part's component along real (invisible to
                    // points, of size t (1 - t) |t_a - t_b| theta): removed here in long double, so
                    // that the column compares the transform, not that policy
                    ldq gl{xt::to_ld(xform::from_glm(gb.real)), xt::to_ld(xform::from_glm(gb.dual))};
                    {
                        const lquat rn = normalize(gl.real);
                        gl.dual = lq::sub(gl.dual, lq::scaled(rn, lq::dot4(rn, gl.dual)));
                    }
                    be->add_glm(in_eps<T>(max_component_diff(bref, gl) / tscale));
                    bn->add_glm(in_eps<T>(std::fabs(1 - norm(gl.real))));
                }
            }
        }
    }
    // The weighted blend of 4 transforms (the skinning blend), weights in [0, 1] summing to 1.
    {
        const char* reg = "4 transforms, random weights, rotations within 1 rad";
        // Bound (first order in u = eps / 2; dual_quat.hpp's blend, tests/test_dual_quat.cpp): the
        // n-term weighted sum s = sum w_i s_i q_i, a product and n - 1 sums per component:
        // |err s|_2 <= n u sum |w_i| = 4 u (weights >= 0 summing to 1, unit q_i), divided by
        // |s| >= sqrt(cos 1) = 0.735 (rotations within 1 rad of a base: pairwise dots >= cos 1):
        // 2.72 eps; normalize: |real|^2 (4 u), sqrt (2 u + u), reciprocal (u), product (u): 5 u =
        // 2.5 eps; the dual part (size |t| / 2) takes the same relative error per max(1, sum
        // |t_i|). Bound 5.25 (was 0.75, exceeded with translations of 1e-3: 1.07 measured);
        // 1.5 for the norm (doc: 1.3)
        worst& be = add("dual quat blend (weighted)", "component error / max(1, sum |t_i|)", 5.25L, reg);
        worst& bn = add("dual quat blend (weighted)", "|1 - |real||", 1.5L, reg);
        rng r(127);
        for (int i = 0; i < 2000; ++i) {
            const ld scale = i % 3 == 0 ? 1e-3L : (i % 3 == 1 ? 1 : 100);
            const lquat base = r.unit_quat();
            xform::dual_quat<T> dq[4];
            T w[4];
            ld wsum = 0, tsum = 0;
            for (int j = 0; j < 4; ++j) {
                const xform::quat<T> q = from_ld<T>(base * axis_angle_lquat(r.unit_vector(), r.uniform(0, 1)));
                const xform::vec3<T> t = from_ld<T>(r.unit_vector() * (scale * r.uniform(0.5L, 1)));
                dq[j] = xform::to_dual_quat(xform::rigid<T>{q, t});
                if (j % 2 == 1) dq[j] = -dq[j];
                w[j] = static_cast<T>(r.uniform(0.05L, 1));
                wsum += static_cast<ld>(w[j]);
                tsum += length(xt::to_ld(t));
            }
            for (T& x : w) x = static_cast<T>(static_cast<ld>(x) / wsum);
            ldq s{{0, 0, 0, 0}, {0, 0, 0, 0}};
            for (int j = 0; j < 4; ++j) {
                const ldq l = to_ldq(dq[j]);
                const ld wj = (xform::dot(dq[0].real, dq[j].real) < T(0) ? -1 : 1) * static_cast<ld>(w[j]);
                s = {lq::add(s.real, lq::scaled(l.real, wj)), lq::add(s.dual, lq::scaled(l.dual, wj))};
            }
            const ldq ref = normalize_ldq(s);
            const xform::dual_quat<T> x = xform::blend(dq, w, 4);
            be.add_xform(in_eps<T>(max_component_diff(ref, to_ldq(x)) / std::fmax(1, tsum)));
            bn.add_xform(in_eps<T>(unit_norm_error(x.real)));
        }
    }
    return std::vector<row>(rows.begin(), rows.end());
}

} // namespace xt::acc

#endif // XFORM_TEST_INTERP_ACCURACY_HPP
