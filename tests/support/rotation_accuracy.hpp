// Test support: the accuracy sweeps of the rotation core, shared by the conformance test that
// asserts the bounds (tests/test_rotation_accuracy.cpp) and the generator of docs/accuracy.md
// (tests/accuracy_report.cpp), so the table and the assertions can never disagree.
//
// Every sweep measures xform and GLM on the same rounded inputs against a long double reference
// computed from those inputs, worst case per regime, in units of the tested type's epsilon.
#ifndef XFORM_TEST_ROTATION_ACCURACY_HPP
#define XFORM_TEST_ROTATION_ACCURACY_HPP

#include <cmath>
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include <xform/glm.hpp>
#include <xform/rotation.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_interpolation.hpp>

#include "generators.hpp"
#include "reference.hpp"
#include "rotation_reference.hpp"

namespace xt::acc {

/// A named set of rotation angles (radians, long double) swept over a fixed set of axes.
struct regime {
    std::string name;
    std::vector<ld> angles;
    bool exact_pi = false;  // samples are exactly pi: quaternions with w == 0
};

/// The regimes of ALGORITHMS.md, for type T.
template <class T>
std::vector<regime> rotation_regimes() {
    const ld pi = rng::pi();
    const T pi_t = static_cast<T>(pi);
    rng r(7);
    std::vector<ld> generic = {1, pi / 2, 0.1L, 2, 3};
    for (int i = 0; i < 40; ++i) generic.push_back(r.uniform(0.01L, pi - 0.01L));
    std::vector<ld> near_pi;
    for (ld d : {1e-2L, 1e-3L, 1e-4L, 1e-6L, 1e-8L, 1e-10L, 1e-12L})
        if (static_cast<T>(pi - d) != pi_t) near_pi.push_back(pi - d);
    near_pi.push_back(static_cast<ld>(std::nextafter(pi_t, T(0))));
    near_pi.push_back(static_cast<ld>(pi_t));  // the T value nearest pi (below or above pi)
    return {
        {"0 and -0", {0.0L, -0.0L}},
        {"tiny (denormal .. 1e-8)",
         {static_cast<ld>(std::numeric_limits<T>::denorm_min()) * 8, static_cast<ld>(std::numeric_limits<T>::min()),
          1e-30L, 1e-20L, 1e-12L, 1e-8L}},
        {"small (sqrt(eps) .. 1e-2)", {static_cast<ld>(std::sqrt(std::numeric_limits<T>::epsilon())), 1e-4L, 1e-3L, 1e-2L}},
        {"generic (1e-2 .. pi - 1e-2)", generic},
        {"near pi (pi - 1e-2 .. nearest T to pi)", near_pi},
        {"exactly pi (w == 0)", {pi}, true},
    };
}

/// Worst errors of one metric over one regime, for xform and for GLM's nearest equivalent.
struct worst {
    ld xform = 0;
    ld glm = 0;
    bool has_glm = false;
    void add_xform(ld e) { xform = (e != e || xform != xform) ? std::numeric_limits<ld>::quiet_NaN() : std::fmax(xform, e); }
    void add_glm(ld e) {
        has_glm = true;
        glm = (e != e || glm != glm) ? std::numeric_limits<ld>::quiet_NaN() : std::fmax(glm, e);
    }
};

/// One row of the accuracy table for one type T.
struct row {
    std::string conversion;
    std::string metric;
    ld bound_eps;
    std::string regime;
    worst w;  // in eps of T
};

/// Samples of a regime: exact rotations in long double (as quaternions) over the axes.
struct sample {
    lvec3 axis;
    ld angle;
    lquat q;  // exact, long double
};
template <class T>
std::vector<sample> samples_of(const regime& g) {
    rng r(11);
    const std::vector<lvec3> axes = axis_regimes<T>(r, 24);
    std::vector<sample> out;
    for (const ld a : g.angles)
        for (const lvec3& u : axes) {
            const lvec3 ur = normalize(rounded<T>(u));
            lquat q = axis_angle_lquat(ur, a);
            if (g.exact_pi) q = make_lquat(ur, 0);
            out.push_back({ur, a, q});
        }
    return out;
}

template <class T>
ld in_eps(ld e) {
    return e / eps<T>();
}

namespace detail {
template <class T>
glm::qua<T, glm::defaultp> glm_exp(const glm::vec<3, T, glm::defaultp>& r) {
    const T t = glm::length(r);
    return glm::angleAxis(t, r / t);  // GLM has no exp of a rotation vector: its nearest
}
template <class T>
glm::vec<3, T, glm::defaultp> glm_log(const glm::qua<T, glm::defaultp>& q) {
    return glm::axis(q) * glm::angle(q);
}
// GLM's glm::angle returns values in [0, 2 pi): fold to the rotation angle in [0, pi].
template <class T>
ld fold_angle(ld a) {
    const ld two_pi = 2 * rng::pi();
    a = std::fmod(a, two_pi);
    if (a < 0) a += two_pi;
    return a > rng::pi() ? two_pi - a : a;
}
// Rotation error of a rotation vector against a reference rotation, in radians.
inline ld rotvec_error(lvec3 r, const lquat& ref) { return quat_rotation_distance(ref, exp_lquat(r)); }
} // namespace detail

/// Every accuracy row of the rotation core for type T.
template <class T>
std::vector<row> measure_rotation_core() {
    using xform::quat;
    using xform::vec3;
    std::deque<row> rows;  // a deque: `add` hands out references that must stay valid
    const auto regimes = rotation_regimes<T>();
    auto add = [&rows](const char* conv, const char* metric, ld bound, const std::string& reg) -> worst& {
        rows.push_back({conv, metric, bound, reg, {}});
        return rows.back().w;
    };

    for (const regime& g : regimes) {
        const std::vector<sample> ss = samples_of<T>(g);

        // exp: rotation vector -> quaternion and -> matrix. Input: r rounded to T.
        if (!g.exact_pi) {
            worst& eq = add("exp: rotation vector -> quat", "quat error up to sign", 4, g.name);
            worst& en = add("exp: rotation vector -> quat", "|1 - |q||", 2, g.name);
            worst& em = add("exp: rotation vector -> mat3", "max entry error", 8, g.name);
            worst& eo = add("exp: rotation vector -> mat3", "orthogonality |R^T R - I|", 12, g.name);
            for (const sample& s : ss) {
                const vec3<T> r = from_ld<T>(s.axis * s.angle);
                const lquat ref = exp_lquat(to_ld(r));
                const quat<T> q = xform::quat_from_rotation_vector(r);
                eq.add_xform(in_eps<T>(quat_distance_up_to_sign(ref, q)));
                en.add_xform(in_eps<T>(unit_norm_error(q)));
                const xform::mat3<T> m = xform::mat3_from_rotation_vector(r);
                em.add_xform(in_eps<T>(max_abs_diff(to_lmat3(ref), m)));
                eo.add_xform(in_eps<T>(orthogonality_error(m)));
                if (length(to_ld(r)) > 0) {  // GLM's angleAxis(|r|, r/|r|) is NaN at 0
                    const quat<T> gq = xform::from_glm(detail::glm_exp(xform::to_glm(r)));
                    eq.add_glm(in_eps<T>(quat_distance_up_to_sign(ref, gq)));
                    en.add_glm(in_eps<T>(unit_norm_error(gq)));
                    const xform::mat3<T> gm = xform::from_glm(glm::mat3_cast(detail::glm_exp(xform::to_glm(r))));
                    em.add_glm(in_eps<T>(max_abs_diff(to_lmat3(ref), gm)));
                    eo.add_glm(in_eps<T>(orthogonality_error(gm)));
                }
            }
        }

        // log of a quaternion. Input: the exact rotation's quaternion rounded to T.
        {
            worst& er = add("log: quat -> rotation vector", "rotation error", 8, g.name);
            worst& ea = add("log: quat -> rotation vector", "angle error", 6, g.name);
            for (const sample& s : ss) {
                const quat<T> q = from_ld<T>(s.q);
                const lquat ref = normalize(to_ld(q));
                const ld ref_angle = angle_ld(ref);
                const lvec3 r = to_ld(xform::rotation_vector(q));
                er.add_xform(in_eps<T>(detail::rotvec_error(r, ref)));
                ea.add_xform(in_eps<T>(std::fabs(length(r) - ref_angle)));
                const lvec3 gr = to_ld(xform::from_glm(detail::glm_log(xform::to_glm(q))));
                er.add_glm(in_eps<T>(detail::rotvec_error(gr, ref)));
                ea.add_glm(in_eps<T>(std::fabs(detail::fold_angle<T>(length(gr)) - ref_angle)));
            }
        }

        // Matrix inputs: the exact rotation's matrix rounded to T.
        {
            worst& er = add("log: mat3 -> rotation vector", "rotation error", 8, g.name);
            worst& ea = add("log: mat3 -> rotation vector", "angle error", 6, g.name);
            worst& qq = add("mat3 -> quat (Shepperd)", "quat error up to sign", 3, g.name);
            worst& qn = add("mat3 -> quat (Shepperd)", "|1 - |q||", 2, g.name);
            worst& aa = add("mat3 -> axis-angle", "angle error", 6, g.name);
            for (const sample& s : ss) {
                const xform::mat3<T> m = from_ld<T>(to_lmat3(s.q));
                const lquat ref = lquat_from_lmat3(to_ld(m));
                const ld ref_angle = angle_ld(ref);
                const lvec3 r = to_ld(xform::rotation_vector(m));
                er.add_xform(in_eps<T>(detail::rotvec_error(r, ref)));
                ea.add_xform(in_eps<T>(std::fabs(length(r) - ref_angle)));
                const quat<T> q = xform::to_quat(m);
                qq.add_xform(in_eps<T>(quat_distance_up_to_sign(ref, q)));
                qn.add_xform(in_eps<T>(unit_norm_error(q)));
                aa.add_xform(in_eps<T>(std::fabs(static_cast<ld>(xform::to_axis_angle(m).angle) - ref_angle)));

                const auto gm = xform::to_glm(m);
                const quat<T> gq = xform::from_glm(glm::quat_cast(gm));
                qq.add_glm(in_eps<T>(quat_distance_up_to_sign(ref, gq)));
                qn.add_glm(in_eps<T>(unit_norm_error(gq)));
                const lvec3 gr = to_ld(xform::from_glm(detail::glm_log(glm::quat_cast(gm))));
                er.add_glm(in_eps<T>(detail::rotvec_error(gr, ref)));
                ea.add_glm(in_eps<T>(std::fabs(detail::fold_angle<T>(length(gr)) - ref_angle)));
                glm::vec<3, T, glm::defaultp> gaxis;
                T gangle;
                glm::axisAngle(glm::mat<4, 4, T, glm::defaultp>(gm), gaxis, gangle);
                aa.add_glm(in_eps<T>(std::fabs(detail::fold_angle<T>(static_cast<ld>(gangle)) - ref_angle)));
            }
        }

        // Quaternion angle.
        {
            worst& ab = add("quat angle", "absolute error", 2, g.name);
            worst& rl = add("quat angle", "relative error", 2, g.name);
            for (const sample& s : ss) {
                const quat<T> q = from_ld<T>(s.q);
                const ld ref = angle_ld(to_ld(q));
                const ld a = static_cast<ld>(xform::angle(q));
                ab.add_xform(in_eps<T>(std::fabs(a - ref)));
                // Relative error is meaningful only for a normal-range result: a denormal angle
                // has absolute precision denorm_min whatever the algorithm.
                const bool normal = ref >= static_cast<ld>(std::numeric_limits<T>::min());
                if (normal) rl.add_xform(in_eps<T>(std::fabs(a - ref) / ref));
                const ld ga = detail::fold_angle<T>(static_cast<ld>(glm::angle(xform::to_glm(q))));
                ab.add_glm(in_eps<T>(std::fabs(ga - ref)));
                if (normal) rl.add_glm(in_eps<T>(std::fabs(ga - ref) / ref));
            }
        }

        // Rotating a vector by a (rounded) unit quaternion.
        {
            worst& ev = add("rotate vec3 by quat", "error / |v|", 4, g.name);
            rng vr(13);
            for (const sample& s : ss) {
                const quat<T> q = from_ld<T>(s.q);
                const vec3<T> v = from_ld<T>(vr.unit_vector() * vr.uniform(0.5L, 2));
                const lvec3 ref = rotate(normalize(to_ld(q)), to_ld(v));
                const ld nv = length(to_ld(v));
                ev.add_xform(in_eps<T>(max_abs_diff(ref, xform::rotate(q, v)) / nv));
                const vec3<T> gv = xform::from_glm(xform::to_glm(q) * xform::to_glm(v));
                ev.add_glm(in_eps<T>(max_abs_diff(ref, gv) / nv));
            }
        }
    }

    // Quaternion to matrix for slightly non-unit quaternions, |q| = 1 +- 1e-3.
    for (const ld scale : {1 - 1e-3L, 1 + 1e-3L}) {
        worst& em = add("quat -> mat3", "max entry error", 4, scale < 1 ? "|q| = 1 - 1e-3" : "|q| = 1 + 1e-3");
        rng r(17);
        for (int i = 0; i < 400; ++i) {
            lquat u = r.unit_quat();
            const quat<T> q = from_ld<T>(lquat{u.x * scale, u.y * scale, u.z * scale, u.w * scale});
            const lmat3 ref = to_lmat3(to_ld(q));  // normalizes in long double
            em.add_xform(in_eps<T>(max_abs_diff(ref, xform::to_mat3(q))));
            em.add_glm(in_eps<T>(max_abs_diff(ref, xform::from_glm(glm::mat3_cast(xform::to_glm(q))))));
        }
    }
    {
        worst& em = add("quat -> mat3", "max entry error", 4, "unit (rounded) quaternions");
        rng r(19);
        for (int i = 0; i < 400; ++i) {
            const quat<T> q = from_ld<T>(r.unit_quat());
            const lmat3 ref = to_lmat3(to_ld(q));
            em.add_xform(in_eps<T>(max_abs_diff(ref, xform::to_mat3(q))));
            em.add_glm(in_eps<T>(max_abs_diff(ref, xform::from_glm(glm::mat3_cast(xform::to_glm(q))))));
        }
    }
    return std::vector<row>(rows.begin(), rows.end());
}

} // namespace xt::acc

#endif // XFORM_TEST_ROTATION_ACCURACY_HPP
