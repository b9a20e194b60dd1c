// Test support: the accuracy sweeps of the Lie tools (include/xform/so3.hpp, se3.hpp) and of the
// quaternion exp / log / pow / sqrt of general quaternions (include/xform/quat_exp.hpp), shared by
// the conformance test that asserts the bounds (tests/test_lie_accuracy.cpp) and the generator of
// docs/accuracy.md (tests/accuracy_report.cpp), so the table and the assertions can never disagree.
//
// The design is that of rotation_accuracy.hpp, whose regimes and samples are reused: every sweep
// measures xform on rounded inputs against a long double reference computed from those inputs
// (lie_reference.hpp for SO(3) and SE(3); the defining formulas below for the quaternion
// functions), worst case per regime, in units of the tested type's epsilon.
//
// Metrics:
//   Jacobians            max |J - J_ref| / max(1, max |J_ref|) over the entries (matrix_error_eps)
//   se3::exp             rotation distance (radians); translation max error / max(1, |t_ref|)
//                        (beyond pi / max(1, |rho|): see measure_lie)
//   se3::log             twist max component error / max(1, |xi_ref|); at exactly pi against
//                        the log of the same sign of phi as so3::log's (both are logs)
//   exp, pow, sqrt       max component error / |ref| (the reference's norm: e^w, |q|^t, |q|^(1/2))
//   log                  vector part: max error / max(|vec ref|, T's smallest normal) (relative:
//                        the half angle and axis);
//                        scalar part ln|q|: error / max(1, |ln|q||)
#ifndef XFORM_TEST_LIE_ACCURACY_HPP
#define XFORM_TEST_LIE_ACCURACY_HPP

#include <cmath>
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include <xform/quat_exp.hpp>
#include <xform/se3.hpp>
#include <xform/so3.hpp>

#include <glm/ext/quaternion_exponential.hpp>

#include "lie_reference.hpp"
#include "rotation_accuracy.hpp"

namespace xt::acc {

namespace lie {

/// The rotation core's regimes (rotation_regimes<T>) and, where `with_beyond_pi`, angles beyond
/// pi (where exp and the Jacobians are still defined and smooth; quaternions with w < 0).
template <class T>
std::vector<regime> lie_regimes(bool with_beyond_pi) {
    std::vector<regime> r = rotation_regimes<T>();
    if (with_beyond_pi) r.push_back({"beyond pi (4, 2 pi - 0.1)", {4.0L, 2 * rng::pi() - 0.1L}});
    return r;
}

/// Whether a regime's angles are beyond pi (those of lie_regimes<T>(true) only).
inline bool beyond_pi(const regime& g) { return !g.angles.empty() && g.angles.front() > rng::pi() + 0.5L; }

/// The regime's name for rotation-vector inputs: "exactly pi" is pi times the axis, rounded to T.
inline std::string vector_regime_name(const regime& g) { return g.exact_pi ? "exactly pi (pi * axis, rounded)" : g.name; }

/// The rounded rotation vector of a sample.
template <class T>
xform::vec3<T> rotation_vector_of(const sample& s) {
    return from_ld<T>(s.axis * s.angle);
}

/// Translation-like vectors of magnitude about 1e-3, 1 and 1e3 in turn, rounded to T; every
/// other one perpendicular to `axis` (where J_l(phi) rho is smallest beside rho near 2 pi).
template <class T>
xform::vec3<T> translation(rng& r, int i, lvec3 axis) {
    static const ld mags[] = {1e-3L, 1, 1e3L};
    lvec3 u = r.unit_vector();
    if (i % 2 == 1) u = normalize(u - axis * dot(axis, u));
    if (!(length(u) > 0.5L)) u = r.unit_vector();  // u was along the axis (NaN after normalize)
    return from_ld<T>(u * (r.uniform(0.5L, 2) * mags[i % 3]));
}

inline lquat scaled(const lquat& q, ld s) { return {q.x * s, q.y * s, q.z * s, q.w * s}; }
inline lquat flip_to_nonnegative_w(const lquat& q) { return q.w < 0 ? scaled(q, -1) : q; }

// ---- long double references for quat_exp.hpp, from the defining formulas -------------------

/// e^q = e^w (sin(a)/a v, cos a), a = |v|.
inline lquat qexp_ld(const lquat& q) {
    const ld a = length(q.vec());
    const ld s = a > 0 ? std::sin(a) / a : 1;
    const ld e = std::exp(q.w);
    return make_lquat(q.vec() * (e * s), e * std::cos(a));
}
/// The principal logarithm (atan2(a, w)/a v, ln|q|); (pi, 0, 0) as vector part for a negative real.
inline lquat qlog_ld(const lquat& q) {
    const ld a = length(q.vec());
    const ld ln = std::log(norm(q));
    if (a > 0) return make_lquat(q.vec() * (std::atan2(a, q.w) / a), ln);
    if (q.w < 0) return {rng::pi(), 0, 0, ln};
    return {0, 0, 0, ln};
}
/// q^t along the shortest path: q's sign chosen so that w >= 0, then |q|^t (sin(t alpha) v/a,
/// cos(t alpha)), alpha = atan2(a, w).
inline lquat qpow_ld(const lquat& q0, ld t) {
    const lquat q = flip_to_nonnegative_w(q0);
    const ld a = length(q.vec());
    const ld m = std::pow(norm(q), t);
    if (a == 0) return {0, 0, 0, m};
    const ld phi = t * std::atan2(a, q.w);
    return make_lquat(q.vec() * (m * std::sin(phi) / a), m * std::cos(phi));
}

/// max |ref_i - q_i| over the four components.
template <class T>
ld quat_max_abs_diff(const lquat& ref, const xform::quat<T>& q) {
    const lquat g = to_ld(q);
    return max_nan(max_nan(std::fabs(ref.x - g.x), std::fabs(ref.y - g.y)), max_nan(std::fabs(ref.z - g.z), std::fabs(ref.w - g.w)));
}
/// max |ref_i - q_i| / |ref|.
template <class T>
ld quat_relative_error(const lquat& ref, const xform::quat<T>& q) {
    return quat_max_abs_diff(ref, q) / norm(ref);
}
/// The vector part's max error relative to |vec(ref)|, floored at T's smallest normal: a denormal
/// result has absolute precision denorm_min whatever the algorithm (half of it is eps / 2 of the
/// floor), and a zero reference then asks for an error below eps * min.
template <class T>
ld vector_part_relative_error(const lquat& ref, const xform::quat<T>& q) {
    const ld d = max_abs_diff(ref.vec(), q.vec());
    return d / std::fmax(length(ref.vec()), static_cast<ld>(std::numeric_limits<T>::min()));
}
/// The scalar part's error relative to max(1, |w_ref|).
template <class T>
ld scalar_part_error(const lquat& ref, const xform::quat<T>& q) {
    return std::fabs(ref.w - static_cast<ld>(q.w)) / std::fmax(1.0L, std::fabs(ref.w));
}

/// The norms of the general quaternions of the quat_exp sweeps.
inline const std::vector<ld>& quat_scales() {
    static const std::vector<ld> s = {1, 1 - 1e-3L, 1 + 1e-3L, 1e-10L, 1e10L};
    return s;
}
/// The exponents of the pow sweep (rounded to T).
inline const std::vector<ld>& pow_exponents() {
    static const std::vector<ld> t = {-1, 1.0L / 3, 0.5L, 2, 0.1L, -0.7L};
    return t;
}

} // namespace lie

/// Every accuracy row of so3.hpp, se3.hpp and quat_exp.hpp for type T.
///
/// Beyond pi (exp and the Jacobians) two effects are the functions' own. |phi| is computed in T
/// (relative error eps / 2: an absolute error that grows with |phi|, the rotation of exp). And
/// near 2 pi, J_l(phi) = (sin t / t) I + (1 - sin t / t) n n^T + a hat(n) nearly loses rank: at
/// 2 pi - 0.1, for rho perpendicular to the axis, |J_l rho| = 0.016 |rho| and the relative
/// condition number of J_l(phi) rho with respect to |phi| is about 62, so an error of eps / 2 in
/// |phi| alone moves the translation of se3::exp by about 30 eps of |t|; measured up to 160 eps
/// of |t|, 3 eps of |rho|, so that row is relative to max(1, |rho|). The Q block of
/// se3::left_jacobian there is about 0.1 |rho| while its terms are about |rho| / 2: within 1 eps of
/// |rho|, up to 15 eps of |J|.
template <class T>
std::vector<row> measure_lie() {
    using xform::quat;
    using xform::vec3;
    std::deque<row> rows;  // a deque: `add` hands out references that must stay valid
    auto add = [&rows](const char* conv, const char* metric, double bound, const std::string& reg) -> worst& {
        rows.push_back({conv, metric, static_cast<ld>(bound), reg, {}});
        return rows.back().w;
    };
    const char* jmetric = "max entry error / max(1, |J|)";

    // ---- SO(3) Jacobians: input phi = axis * angle rounded to T --------------------------------
    for (const regime& g : lie::lie_regimes<T>(true)) {
        const std::string name = lie::vector_regime_name(g);
        worst& jl = add("so3::left_jacobian", jmetric, 2.5, name);
        worst& jr = add("so3::right_jacobian", jmetric, 2.5, name);
        for (const sample& s : samples_of<T>(g)) {
            const vec3<T> phi = lie::rotation_vector_of<T>(s);
            const lvec3 p = to_ld(phi);
            jl.add_xform(matrix_error_eps<T>(so3_left_jacobian_ld(p), xform::so3::left_jacobian(phi)));
            jr.add_xform(matrix_error_eps<T>(so3_right_jacobian_ld(p), xform::so3::right_jacobian(phi)));
        }
    }
    // The inverses on their documented domain, |phi| <= pi (the range of log).
    for (const regime& g : lie::lie_regimes<T>(false)) {
        const std::string name = lie::vector_regime_name(g);
        worst& jl = add("so3::left_jacobian_inverse", jmetric, 2.5, name);
        worst& jr = add("so3::right_jacobian_inverse", jmetric, 2.5, name);
        for (const sample& s : samples_of<T>(g)) {
            const vec3<T> phi = lie::rotation_vector_of<T>(s);
            const lvec3 p = to_ld(phi);
            jl.add_xform(matrix_error_eps<T>(so3_left_jacobian_inverse_ld(p), xform::so3::left_jacobian_inverse(phi)));
            jr.add_xform(matrix_error_eps<T>(so3_right_jacobian_inverse_ld(p), xform::so3::right_jacobian_inverse(phi)));
        }
    }

    // ---- SE(3) exp and left Jacobian: twist (rho, phi), |rho| about 1e-3, 1, 1e3 in turn ----------
    for (const regime& g : lie::lie_regimes<T>(true)) {
        const std::string name = lie::vector_regime_name(g);
        const bool past_pi = lie::beyond_pi(g);
        worst& er = add("se3::exp", "rotation distance", past_pi ? 7 : 3, name);
        // beyond pi relative to |rho|: J_l(phi) rho is ill-conditioned there (see above)
        worst& et = add("se3::exp", past_pi ? "translation error / max(1, |rho|)" : "translation error / max(1, |t|)", past_pi ? 4 : 5, name);
        worst& ej = add("se3::left_jacobian", jmetric, past_pi ? 18 : 6, name);
        rng vr(23);
        int i = 0;
        for (const sample& s : samples_of<T>(g)) {
            const xform::twist<T> xi{lie::translation<T>(vr, i++, s.axis), lie::rotation_vector_of<T>(s)};
            const ltwist xl = to_ld(xi);
            const lrigid ref = se3_exp_ld(xl);
            const xform::rigid<T> x = xform::se3::exp(xi);
            er.add_xform(in_eps<T>(quat_rotation_distance(ref.q, x.rotation)));
            et.add_xform(in_eps<T>(max_abs_diff(ref.t, x.translation) / std::fmax(1.0L, length(past_pi ? xl.rho : ref.t))));
            ej.add_xform(matrix_error_eps<T>(se3_left_jacobian_ld(xl), xform::se3::left_jacobian(xi)));
        }
    }
    // ---- SE(3) log and the inverse left Jacobian, |phi| <= pi -------------------------------------
    for (const regime& g : lie::lie_regimes<T>(false)) {
        worst& el = add("se3::log", "twist error / max(1, |xi|)", 3, g.name);
        worst& ej = add("se3::left_jacobian_inverse", jmetric, 9, lie::vector_regime_name(g));
        rng vr(29);
        int i = 0;
        for (const sample& s : samples_of<T>(g)) {
            // log: the rotation is the sample's exact quaternion rounded to T (exactly pi: w == 0)
            const xform::rigid<T> x{from_ld<T>(s.q), lie::translation<T>(vr, i, s.axis)};
            const lrigid xl{normalize(to_ld(x.rotation)), to_ld(x.translation)};
            const ltwist ref = se3_log_ld(xl);
            const ld scale = std::fmax(1.0L, std::sqrt(dot(ref.rho, ref.rho) + dot(ref.phi, ref.phi)));
            const xform::twist<T> lg = xform::se3::log(x);
            ld e = max_abs_diff(ref, lg);
            if (g.exact_pi) {
                // at exactly pi, phi and -phi are both logs (with their own rho): so3::log picks one
                const ltwist other{so3_left_jacobian_inverse_ld(-ref.phi) * xl.t, -ref.phi};
                e = std::fmin(e, max_abs_diff(other, lg));
            }
            el.add_xform(in_eps<T>(e / scale));

            const xform::twist<T> xi{lie::translation<T>(vr, i++, s.axis), lie::rotation_vector_of<T>(s)};
            ej.add_xform(matrix_error_eps<T>(se3_left_jacobian_inverse_ld(to_ld(xi)), xform::se3::left_jacobian_inverse(xi)));
        }
    }

    // ---- quat_exp.hpp: general quaternions |q| * (the regime's rotation), |q| in quat_scales; exp
    // of their logarithms (axis * angle / 2, ln |q|). GLM's glm::log is the same principal log.
    for (const regime& g : lie::lie_regimes<T>(true)) {
        worst& ex = add("exp(quat) (general)", "component error / |e^q|", 3.5, g.name);
        worst& lv = add("log(quat) (general)", "vector part error / |vec(log q)|", 2, g.name);
        worst& lw = add("log(quat) (general)", "scalar part error / max(1, |ln|q||)", 1.5, g.name);
        worst& pw = add("pow(quat, t) (general)", "component error / |q|^t", 3.5, g.name);
        worst& sq = add("sqrt(quat) (general)", "component error / |q|^(1/2)", 2, g.name);
        for (const sample& s : samples_of<T>(g)) {
            for (const ld k : lie::quat_scales()) {
                const quat<T> e_in = from_ld<T>(make_lquat(s.axis * (s.angle / 2), std::log(k)));
                ex.add_xform(in_eps<T>(lie::quat_relative_error(lie::qexp_ld(to_ld(e_in)), xform::exp(e_in))));

                const quat<T> q = from_ld<T>(lie::scaled(s.q, k));
                const lquat ql = to_ld(q);
                const lquat lref = lie::qlog_ld(ql);
                const quat<T> lg = xform::log(q);
                lv.add_xform(in_eps<T>(lie::vector_part_relative_error(lref, lg)));
                lw.add_xform(in_eps<T>(lie::scalar_part_error(lref, lg)));
                const quat<T> glg = xform::from_glm(glm::log(xform::to_glm(q)));
                lv.add_glm(in_eps<T>(lie::vector_part_relative_error(lref, glg)));
                lw.add_glm(in_eps<T>(lie::scalar_part_error(lref, glg)));

                for (const ld t0 : lie::pow_exponents()) {
                    const T t = static_cast<T>(t0);
                    pw.add_xform(in_eps<T>(lie::quat_relative_error(lie::qpow_ld(ql, static_cast<ld>(t)), xform::pow(q, t))));
                }
                sq.add_xform(in_eps<T>(lie::quat_relative_error(lie::qpow_ld(ql, 0.5L), xform::sqrt(q))));
            }
        }
    }
    return std::vector<row>(rows.begin(), rows.end());
}

} // namespace xt::acc

#endif // XFORM_TEST_LIE_ACCURACY_HPP
