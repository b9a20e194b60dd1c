// Test support: the accuracy sweeps of two-vector rotations, swing-twist, rotation matrices
// (nearest rotation, Gram-Schmidt, the rotation axis), the quaternion mean, and transforms (the
// general, affine and rigid inverses, decompose and recompose, TRS matrices and their action on
// points and normals, dual quaternions to and from rigid transforms), shared by the conformance
// test that asserts the bounds (tests/test_transform_accuracy.cpp) and the generator of
// docs/accuracy.md (tests/accuracy_report.cpp).
//
// Every sweep measures xform and GLM on the same rounded inputs against a long double evaluation
// of the defining formula on those inputs, worst case per regime, in eps of the tested type.
#ifndef XFORM_TEST_TRANSFORM_ACCURACY_HPP
#define XFORM_TEST_TRANSFORM_ACCURACY_HPP

#include <cmath>
#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include <xform/average.hpp>
#include <xform/decompose.hpp>
#include <xform/dual_quat.hpp>
#include <xform/frame.hpp>
#include <xform/glm.hpp>
#include <xform/inverse.hpp>
#include <xform/rigid.hpp>
#include <xform/rotation.hpp>
#include <xform/swing_twist.hpp>
#include <xform/trs.hpp>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/dual_quaternion.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <glm/gtx/matrix_interpolation.hpp>
#include <glm/gtx/orthonormalize.hpp>
#include <glm/gtx/quaternion.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "generators.hpp"
#include "lie_reference.hpp"
#include "ref4.hpp"
#include "reference.hpp"
#include "rotation_accuracy.hpp"
#include "rotation_reference.hpp"
#include "slerp_reference.hpp"

namespace xt::acc {

namespace xfm {

inline ld qdiff(const lquat& a, const lquat& b) {
    return max_nan(max_nan(std::fabs(a.x - b.x), std::fabs(a.y - b.y)), max_nan(std::fabs(a.z - b.z), std::fabs(a.w - b.w)));
}
inline ld vdiff(lvec3 a, lvec3 b) {
    const lvec3 d = a - b;
    return max_nan(max_nan(std::fabs(d.x), std::fabs(d.y)), std::fabs(d.z));
}

/// Eigen-decomposition of a symmetric N x N long double matrix by cyclic Jacobi rotations:
/// eigenvalues descending, eigenvectors the columns of `v`.
template <int N>
struct leigen {
    ld value[dim<N>];
    lmatn<N> v;
};
template <int N>
leigen<N> jacobi_eigen(lmatn<N> a) {
    lmatn<N> v;
    for (int sweep = 0; sweep < 60; ++sweep) {
        ld off = 0;
        for (int p = 0; p < N; ++p)
            for (int q = p + 1; q < N; ++q) off += a.at(p, q) * a.at(p, q);
        if (off == 0) break;
        for (int p = 0; p < N; ++p)
            for (int q = p + 1; q < N; ++q) {
                if (a.at(p, q) == 0) continue;
                const ld theta = (a.at(q, q) - a.at(p, p)) / (2 * a.at(p, q));
                const ld t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
                const ld c = 1 / std::sqrt(t * t + 1), s = t * c;
                for (int k = 0; k < N; ++k) {  // a <- a J (columns p, q)
                    const ld akp = a.at(k, p), akq = a.at(k, q);
                    a.at(k, p) = c * akp - s * akq;
                    a.at(k, q) = s * akp + c * akq;
                }
                for (int k = 0; k < N; ++k) {  // a <- J^T a (rows p, q)
                    const ld apk = a.at(p, k), aqk = a.at(q, k);
                    a.at(p, k) = c * apk - s * aqk;
                    a.at(q, k) = s * apk + c * aqk;
                }
                for (int k = 0; k < N; ++k) {
                    const ld vkp = v.at(k, p), vkq = v.at(k, q);
                    v.at(k, p) = c * vkp - s * vkq;
                    v.at(k, q) = s * vkp + c * vkq;
                }
            }
    }
    leigen<N> out;
    int idx[dim<N>];
    for (int i = 0; i < N; ++i) idx[i] = i;
    for (int i = 0; i < N; ++i)
        for (int j = i + 1; j < N; ++j)
            if (a.at(idx[j], idx[j]) > a.at(idx[i], idx[i])) {
                const int t = idx[i];
                idx[i] = idx[j];
                idx[j] = t;
            }
    for (int i = 0; i < N; ++i) {
        out.value[i] = a.at(idx[i], idx[i]);
        for (int k = 0; k < N; ++k) out.v.at(k, i) = v.at(k, idx[i]);
    }
    return out;
}

/// The nearest proper rotation to m in long double and its condition number
/// kappa = 2 sigma_1 / (sigma_2 +- sigma_3) (- for det m < 0): the polar factor by Newton's
/// iteration X <- (X + X^-T) / 2, with the direction of least stretch flipped for det m < 0.
struct lnearest {
    lmat3 r;
    ld kappa;
};
inline lnearest nearest_rotation_ld(const lmat3& m) {
    const lmatn<3> mn = to_lmatn(m);
    const leigen<3> e = jacobi_eigen<3>(transpose(mn) * mn);  // m^T m = V S^2 V^T
    const ld s1 = std::sqrt(std::fmax(e.value[0], 0)), s2 = std::sqrt(std::fmax(e.value[1], 0)),
             s3 = std::sqrt(std::fmax(e.value[2], 0));
    const ld d = det(m);
    lmat3 x = d < 0 ? m * -1.0L : m;  // the polar factor of -m, a rotation, then flip back below
    for (int k = 0; k < 100; ++k) {
        const lmat3 xi = to_lmat3(inverse(to_lmatn(x)));
        const lmat3 next = (x + transpose(xi)) * 0.5L;
        ld ch = 0;
        for (int j = 0; j < 3; ++j) ch = std::fmax(ch, length(next.c[j] - x.c[j]));
        x = next;
        if (ch < 1e-19L) break;
    }
    if (d < 0) {
        // m = P H with P = -X (det -1); the nearest rotation is P (I - 2 v3 v3^T) = -X (I - 2 v3 v3^T)
        const lvec3 v3 = {e.v.at(0, 2), e.v.at(1, 2), e.v.at(2, 2)};
        lmat3 h;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) h.at(i, j) = (i == j ? 1 : 0) - 2 * v3[i] * v3[j];
        x = (x * -1.0L) * h;
    }
    return {x, 2 * s1 / (d < 0 ? s2 - s3 : s2 + s3)};
}

/// The long double Gram-Schmidt QR of the linear part (two passes, z scale taking the sign of a
/// negative determinant): the reference of `decompose`.
struct ld_parts {
    lquat rotation;
    lvec3 scale;
    ld xy = 0, xz = 0, yz = 0;
};
template <class T>
ld_parts ld_decompose(const xform::mat4<T>& m) {
    lvec3 q[3];
    ld u[3][3] = {};  // u[r][c]
    for (int c = 0; c < 3; ++c) {
        lvec3 v = to_ld(m[c].xyz());
        for (int pass = 0; pass < 2; ++pass)
            for (int r = 0; r < c; ++r) {
                const ld dd = dot(q[r], v);
                u[r][c] += dd;
                v = v - q[r] * dd;
            }
        u[c][c] = length(v);
        q[c] = v / u[c][c];
    }
    if (dot(q[0], cross(q[1], q[2])) < 0) {
        q[2] = -q[2];
        u[2][2] = -u[2][2];
    }
    lmat3 qm;
    for (int c = 0; c < 3; ++c) qm.c[c] = q[c];
    ld_parts p;
    p.rotation = lquat_from_lmat3(qm);
    p.scale = {u[0][0], u[1][1], u[2][2]};
    p.xy = u[0][1] / u[1][1];
    p.xz = u[0][2] / u[2][2];
    p.yz = u[1][2] / u[2][2];
    return p;
}

template <class T>
xform::mat4<T> mat4_from_glm(const glm::mat<4, 4, T, glm::defaultp>& g) {
    xform::mat4<T> m;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = g[c][r];
    return m;
}
template <class T>
glm::mat<4, 4, T, glm::defaultp> glm_of(const xform::mat4<T>& m) {
    glm::mat<4, 4, T, glm::defaultp> g;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) g[c][r] = m[c][r];
    return g;
}

/// An affine 4x4 long double matrix [L t; 0 1] rounded to T.
template <class T>
xform::mat4<T> affine_t(const lmat3& l, lvec3 t) {
    return from_lmatn<T, 4>(affine_lmat4(l, t));
}

} // namespace xfm

/// Every accuracy row of the two-vector rotation, swing-twist, rotation matrices, the mean and
/// transforms for type T.
template <class T>
std::vector<row> measure_transform() {
    using namespace xfm;
    using xform::quat;
    using xform::vec3;
    std::deque<row> rows;
    auto add = [&rows](const char* conv, const char* metric, ld bound, const std::string& reg) -> worst& {
        rows.push_back({conv, metric, bound, reg, {}});
        return rows.back().w;
    };
    const ld pi = rng::pi();

    // ---- rotation_between(a, b): a random, b = a turned by delta (or pi - delta) ----------------
    {
        struct reg {
            const char* name;
            ld lo, hi;  // angle between a and b (log-uniform for small ranges near 0 or pi)
            bool near_pi;
            bool mixed;  // magnitudes 1e-10 .. 1e10
        };
        for (const reg g : {reg{"generic (1e-2 .. pi - 1e-2)", 1e-2L, pi - 1e-2L, false, false},
                            reg{"near parallel (1e-12 .. 1e-3 rad)", 1e-12L, 1e-3L, false, false},
                            reg{"near antiparallel (pi - 1e-3 .. pi - 1e-12)", 1e-12L, 1e-3L, true, false},
                            reg{"generic, |a|, |b| in 1e-10 .. 1e10", 1e-2L, pi - 1e-2L, false, true}}) {
            worst& em = add("rotation_between(a, b)", "|R(q) a_hat - b_hat|", 4, g.name);
            worst& en = add("rotation_between(a, b)", "|1 - |q||", 2, g.name);
            worst& ea = add("rotation_between(a, b)", "angle error vs atan2(|a x b|, a . b)", 3, g.name);
            rng r(201);
            for (int i = 0; i < 1200; ++i) {
                const lvec3 u = r.unit_vector();
                const lvec3 axis = normalize(cross(u, r.unit_vector()));
                const ld small = g.hi / g.lo > 100 ? std::exp(r.uniform(std::log(g.lo), std::log(g.hi))) : r.uniform(g.lo, g.hi);
                const ld ang = g.near_pi ? pi - small : small;
                const lvec3 w = rotate(axis_angle_lquat(axis, ang), u);
                const ld ma = g.mixed ? std::pow(10.0L, r.uniform(-10, 10)) : r.uniform(0.5L, 2);
                const ld mb = g.mixed ? std::pow(10.0L, r.uniform(-10, 10)) : r.uniform(0.5L, 2);
                const vec3<T> a = from_ld<T>(u * ma), b = from_ld<T>(w * mb);
                const lvec3 ah = normalize(to_ld(a)), bh = normalize(to_ld(b));
                const ld ref_angle = std::atan2(length(cross(ah, bh)), dot(ah, bh));
                const quat<T> q = xform::rotation_between(a, b);
                em.add_xform(in_eps<T>(vdiff(rotate(normalize(to_ld(q)), ah), bh)));
                en.add_xform(in_eps<T>(unit_norm_error(q)));
                ea.add_xform(in_eps<T>(std::fabs(angle_ld(to_ld(q)) - ref_angle)));
                const quat<T> gq = xform::from_glm(glm::rotation(glm::normalize(xform::to_glm(a)), glm::normalize(xform::to_glm(b))));
                em.add_glm(in_eps<T>(vdiff(rotate(normalize(to_ld(gq)), ah), bh)));
                en.add_glm(in_eps<T>(unit_norm_error(gq)));
                ea.add_glm(in_eps<T>(std::fabs(angle_ld(to_ld(gq)) - ref_angle)));
            }
        }
    }

    // ---- swing_twist_decomposition(q, n) ------------------------------------------------------
    // Reference (tests/test_swing_twist.cpp): twist = sigma ((v . n) n, w) / |(v . n, w)|, sign
    // sigma making twist.w >= 0, swing = q conj(twist), h = |(v . n, w)| / |q| (1 / h conditions the
    // split). q = swing(psi about an axis perpendicular to n) * twist(phi about n).
    {
        struct reg {
            const char* name;
            int kind;  // 0 random q; 1 near the singular half-turn swing; 2 small swing
        };
        for (const reg g : {reg{"random rotations and axes", 0}, reg{"near the 180-degree swing (h = 1e-7 .. 1e-2)", 1},
                            reg{"mostly twist (swing 1e-8 .. 1e-2 rad)", 2}}) {
            // tests/test_swing_twist.cpp's bounds (the header's measured figures: 2.2, 1.7, 1.3,
            // 1.4, 2.6 and 2.0)
            worst& ep = add("swing_twist_decomposition", "|swing twist - q| / |q|", 2.5L, g.name);
            worst& en = add("swing_twist_decomposition", "|1 - |twist||", 2, g.name);
            worst& es = add("swing_twist_decomposition", "|swing.v . n| / |q|", 1.5L, g.name);
            worst& et = add("swing_twist_decomposition", "twist error * h", 1.75L, g.name);
            worst& ew = add("swing_twist_decomposition", "swing error / |q| * h", 3, g.name);
            worst& ea = add("twist_angle", "angle error * h", 2.25L, g.name);
            rng r(203);
            for (int i = 0; i < 1500; ++i) {
                const lvec3 n0 = r.unit_vector();
                lquat ql;
                if (g.kind == 0) {
                    ql = r.unit_quat();
                } else {
                    const lvec3 perp = normalize(cross(n0, r.unit_vector()));
                    const ld h = std::exp(r.uniform(std::log(1e-7L), std::log(1e-2L)));
                    if (g.kind == 1) {
                        // swing by pi - 2 asin-ish about perp, twist phi: |(v . n, w)| = cos(swing / 2) = h
                        const ld psi = 2 * std::acos(h);
                        ql = axis_angle_lquat(perp, psi) * axis_angle_lquat(n0, r.uniform(-pi, pi));
                    } else {
                        const ld psi = std::exp(r.uniform(std::log(1e-8L), std::log(1e-2L)));
                        ql = axis_angle_lquat(perp, psi) * axis_angle_lquat(n0, r.uniform(-pi, pi));
                    }
                }
                const quat<T> q = from_ld<T>(ql);
                const vec3<T> n = from_ld<T>(n0);
                const lquat qr = to_ld(q);
                const lvec3 nl = normalize(to_ld(n));
                const ld a = dot(qr.vec(), nl), w = qr.w;
                const ld hh = std::hypot(a, w), qn = norm(qr);
                if (hh == 0) continue;
                const ld sg = (w < 0 || (w == 0 && a < 0)) ? -1 : 1;
                const lquat tw = make_lquat(nl * (sg * a / hh), sg * w / hh);
                const lquat sw = qr * conj(tw);
                const ld h = hh / qn, ref_angle = 2 * std::atan2(sg * a, sg * w);
                const xform::swing_twist<T> st = xform::swing_twist_decomposition(q, n);
                const lquat sl = to_ld(st.swing), tl = to_ld(st.twist);
                ep.add_xform(in_eps<T>(qdiff(sl * tl, qr) / qn));
                en.add_xform(in_eps<T>(unit_norm_error(st.twist)));
                es.add_xform(in_eps<T>(std::fabs(dot(sl.vec(), nl)) / qn));
                et.add_xform(in_eps<T>(qdiff(tl, tw) * h));
                ew.add_xform(in_eps<T>(qdiff(sl, sw) / qn * h));
                ea.add_xform(in_eps<T>(std::fabs(static_cast<ld>(xform::twist_angle(q, n)) - ref_angle) * h));
            }
        }
    }

    // ---- nearest rotation and Gram-Schmidt ----------------------------------------------------
    // Reference: the long double polar factor (sign-fixed for det < 0), kappa = 2 sigma_1 /
    // (sigma_2 +- sigma_3). GLM's nearest equivalent is gtx/orthonormalize (classical Gram-Schmidt,
    // one pass), which is not the nearest rotation: its distance column shows how far it is.
    {
        for (int kind = 0; kind < 4; ++kind) {
            const char* name = kind == 0   ? "rotation + noise 1e-3"
                               : kind == 1 ? "rotation + noise 0.1"
                               : kind == 2 ? "random, det > 0 (scaled, sheared)"
                                           : "random, det < 0 (reflections)";
            worst& eo = add("nearest_rotation(mat3)", "orthogonality |R^T R - I|", 3, name);
            // tests/test_frame.cpp asserts 3 (the doc comment: 1 measured)
            worst& ed = add("nearest_rotation(mat3)", "rotation distance to nearest / kappa", 3, name);
            worst& go = add("orthonormalize_gram_schmidt(mat3)", "orthogonality |R^T R - I|", 3, name);
            rng r(207);
            for (int i = 0; i < 1000; ++i) {
                lmat3 ml;
                if (kind < 2) {
                    ml = to_lmat3(r.unit_quat());
                    const ld s = kind == 0 ? 1e-3L : 0.1L;
                    for (int j = 0; j < 3; ++j) ml.c[j] = ml.c[j] + lvec3{r.normal(), r.normal(), r.normal()} * s;
                } else {
                    for (;;) {
                        for (int j = 0; j < 3; ++j) ml.c[j] = {r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)};
                        const ld d = det(ml);
                        if (std::fabs(d) > 1e-2L && (d > 0) == (kind == 2)) break;
                    }
                }
                const xform::mat3<T> m = from_ld<T>(ml);
                const lnearest ref = nearest_rotation_ld(to_ld(m));
                const xform::mat3<T> x = xform::nearest_rotation(m);
                eo.add_xform(in_eps<T>(orthogonality_error(x)));
                ed.add_xform(in_eps<T>(rotation_distance(ref.r, x) / ref.kappa));
                const xform::mat3<T> gs = xform::orthonormalize_gram_schmidt(m);
                go.add_xform(in_eps<T>(orthogonality_error(gs)));
                const xform::mat3<T> gm = xform::from_glm(glm::orthonormalize(xform::to_glm(m)));
                go.add_glm(in_eps<T>(orthogonality_error(gm)));
                if (kind != 3) {  // GLM keeps a reflection a reflection: no rotation distance
                    eo.add_glm(in_eps<T>(orthogonality_error(gm)));
                    ed.add_glm(in_eps<T>(rotation_distance(ref.r, gm) / ref.kappa));
                }
            }
        }
    }

    // ---- the rotation axis (the real eigenvector) of rotation matrices --------------------------
    // Over the rotation core's regimes and axes. Reference: the axis of the long double Shepperd
    // quaternion of the rounded matrix. The axis is conditioned by sin(theta / 2) = |v|: its error
    // is measured times |v_ref| (bound: the mat3 -> quat bound, 3 eps, plus the normalization, from
    // the formula axis = v / |v|), and the eigen-residual |R a - a| in long double on the rounded R
    // (bound: 2 * 3 eps through |R - I| <= 2 on the axis error, plus the rounding of R).
    {
        for (const regime& g : rotation_regimes<T>()) {
            if (g.angles.front() == 0) continue;  // the identity has no axis (documented: (1, 0, 0))
            worst& ea = add("rotation_axis(mat3)", "axis error * sin(theta / 2)", 5, g.name);
            worst& er = add("rotation_axis(mat3)", "eigen-residual |R a - a|", 8, g.name);
            const bool sign_free = g.exact_pi || g.name.find("near pi") != std::string::npos;
            for (const sample& s : samples_of<T>(g)) {
                const xform::mat3<T> m = from_ld<T>(to_lmat3(s.q));
                const lmat3 ml = to_ld(m);
                const lquat ref = lquat_from_lmat3(ml);
                const ld vn = length(ref.vec());
                const lvec3 ra = vn > 0 ? ref.vec() / vn : lvec3{1, 0, 0};
                auto axis_err = [&](lvec3 a) {
                    const ld e = vdiff(a, ra);
                    return (sign_free ? std::fmin(e, vdiff(-a, ra)) : e) * vn;
                };
                const lvec3 a = to_ld(xform::rotation_axis(m));
                ea.add_xform(in_eps<T>(axis_err(a)));
                er.add_xform(in_eps<T>(length(ml * a - a)));
                glm::vec<3, T, glm::defaultp> gaxis;
                T gangle;
                glm::axisAngle(glm::mat<4, 4, T, glm::defaultp>(xform::to_glm(m)), gaxis, gangle);
                const lvec3 ga = to_ld(xform::from_glm(gaxis));
                // GLM's axis may come with angle in (pi, 2 pi): the same rotation about -axis
                const ld gfold = std::fmod(static_cast<ld>(gangle), 2 * pi);
                const lvec3 gs = (gfold > pi || gfold < -pi || (gfold < 0 && gfold > -pi)) ? -ga : ga;
                ea.add_glm(in_eps<T>(axis_err(gs)));
                er.add_glm(in_eps<T>(length(ml * gs - gs)));
            }
        }
    }

    // ---- the quaternion mean ------------------------------------------------------------------
    // mean_rotation (Markley): the top eigenvector of M = sum w_i q_i q_i^T of the rounded inputs in
    // long double (Jacobi); error in radians times gap = (lambda_1 - lambda_2) / trace M.
    // mean_rotation_geodesic: the long double Karcher mean by fixed-point iteration
    // m <- m exp(sum w_i log(m^-1 q_i) / sum w_i) from the long double chordal mean. GLM has none.
    for (const ld spread : {0.1L, 0.6L, 1.5L}) {
        const std::string name = spread < 0.5L ? "8 rotations, spread 0.1 rad" : (spread < 1 ? "8 rotations, spread 0.6 rad" : "8 rotations, spread 1.5 rad");
        // tests/test_average.cpp's bounds (the doc comments' measured figures: 2.1 and 1.6)
        worst& em = add("mean_rotation (Markley)", "rotation error * gap", 4, name);
        worst* eg = spread < 1 ? &add("mean_rotation_geodesic (Karcher)", "rotation error", 2.5L, name) : nullptr;
        rng r(211);
        for (int i = 0; i < 400; ++i) {
            constexpr std::size_t n = 8;
            const lquat c = r.unit_quat();
            quat<T> q[n];
            T w[n];
            lmatn<4> mm = lmatn<4>::zero();
            ld tr = 0;
            for (std::size_t j = 0; j < n; ++j) {
                const lvec3 d = {r.normal() * spread, r.normal() * spread, r.normal() * spread};
                q[j] = from_ld<T>(c * exp_lquat(d));
                if (j % 3 == 1) q[j] = -q[j];
                w[j] = static_cast<T>(r.uniform(0.2L, 1));
                const lquat l = to_ld(q[j]);
                const ld v[4] = {l.x, l.y, l.z, l.w};
                for (int a = 0; a < 4; ++a)
                    for (int b = 0; b < 4; ++b) mm.at(a, b) += static_cast<ld>(w[j]) * v[a] * v[b];
                tr += static_cast<ld>(w[j]) * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
            }
            const leigen<4> e = jacobi_eigen<4>(mm);
            const lquat ref = normalize(lquat{e.v.at(0, 0), e.v.at(1, 0), e.v.at(2, 0), e.v.at(3, 0)});
            const ld gap = (e.value[0] - e.value[1]) / tr;
            const xform::mean_rotation_result<T> x = xform::mean_rotation(q, w, n);
            em.add_xform(in_eps<T>(quat_rotation_distance(ref, x.mean) * gap));
            if (eg) {
                lquat m = ref;
                ld wsum = 0;
                for (std::size_t j = 0; j < n; ++j) wsum += static_cast<ld>(w[j]);
                for (int it = 0; it < 400; ++it) {
                    lvec3 step{};
                    for (std::size_t j = 0; j < n; ++j) step = step + log_ld(conj(m) * to_ld(q[j])) * static_cast<ld>(w[j]);
                    step = step / wsum;
                    m = normalize(m * exp_lquat(step));
                    if (length(step) < 1e-21L) break;
                }
                const xform::geodesic_mean_result<T> xg = xform::mean_rotation_geodesic(q, w, n);
                eg->add_xform(in_eps<T>(quat_rotation_distance(m, xg.mean)));
            }
        }
    }

    // ---- inverses -----------------------------------------------------------------------------
    // Forward error max |X - X_ref| / max |X_ref| against the long double Gauss-Jordan inverse of
    // the rounded matrix, in units of cond_inf(A) eps (tests/test_inverse.cpp's metric and bound).
    {
        const bool is_float = sizeof(T) == 4;
        worst& wf = add("inverse(mat4) (adjugate)", "forward error / (cond_inf eps)", 4, "random entries in [-1, 1]");
        worst& wr = add("inverse(mat4) (adjugate)", "|A X - I| / (cond_inf eps)", 4, "random entries in [-1, 1]");
        worst& wc = add("inverse(mat4) (adjugate)", "forward error / (cond_inf eps)", 4, "U S V^T, cond 10 .. 1e3");
        worst& wi = add("try_inverse(mat4) (Gauss-Jordan)", "forward error / (cond_inf eps)", 4,
                        is_float ? "ill-conditioned: U S V^T, cond 1e3 .. 1e5" : "ill-conditioned: U S V^T, cond 1e6 .. 1e12");
        worst& wa = add("affine_inverse(mat4)", "forward error / (cond_inf eps)", 4, "random L in [-1, 1], |t| up to 10");
        worst& wg = add("rigid_inverse(mat4)", "max |X - [R^T, -R^T t]| / max(1, |t|)", 2, "random rotation, |t| up to 100");
        rng r(213);
        for (int i = 0; i < 1000; ++i) {
            auto measure = [](worst& w, const xform::mat4<T>& m, const xform::mat4<T>& x, const xform::mat4<T>& g) {
                const lmat4 a = to_lmatn(m);
                const ld k = cond_inf(a) * eps<T>();
                const lmat4 ref = inverse(a);
                w.add_xform(rel_error(ref, x) / k);
                w.add_glm(rel_error(ref, g) / k);
            };
            xform::mat4<T> m;
            do {
                m = from_lmatn<T, 4>(random_lmatn<4>(r));
            } while (!(cond_inf(to_lmatn(m)) * eps<T>() <= 1e-3L));
            measure(wf, m, xform::inverse(m), mat4_from_glm(glm::inverse(glm_of(m))));
            const ld k = cond_inf(to_lmatn(m)) * eps<T>();
            wr.add_xform(inverse_residual<4>(m, xform::inverse(m)) / k);
            wr.add_glm(inverse_residual<4>(m, mat4_from_glm(glm::inverse(glm_of(m)))) / k);

            const xform::mat4<T> mc = from_lmatn<T, 4>(matrix_with_condition<4>(r, std::pow(10.0L, r.uniform(1, 3))));
            measure(wc, mc, xform::inverse(mc), mat4_from_glm(glm::inverse(glm_of(mc))));

            const ld ce = is_float ? r.uniform(3, 5) : r.uniform(6, 12);
            const xform::mat4<T> mi = from_lmatn<T, 4>(matrix_with_condition<4>(r, std::pow(10.0L, ce)));
            const auto ti = xform::try_inverse(mi);
            const xform::mat4<T> nanm = xform::mat4<T>(xform::vec4<T>(nan_v<T>()), xform::vec4<T>(nan_v<T>()),
                                                       xform::vec4<T>(nan_v<T>()), xform::vec4<T>(nan_v<T>()));
            measure(wi, mi, ti ? *ti : nanm, mat4_from_glm(glm::inverse(glm_of(mi))));

            lmat3 l;
            for (int j = 0; j < 3; ++j) l.c[j] = {r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)};
            const xform::mat4<T> ma = affine_t<T>(l, r.unit_vector() * r.uniform(0, 10));
            if (cond_inf(to_lmatn(ma)) * eps<T>() <= 1e-3L)
                measure(wa, ma, xform::affine_inverse(ma), mat4_from_glm(glm::affineInverse(glm_of(ma))));

            const xform::mat4<T> mr = affine_t<T>(to_lmat3(r.unit_quat()), r.unit_vector() * r.uniform(0, 100));
            const lmat4 rl = to_lmatn(mr);
            lmat4 rref;
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) rref.at(a, b) = rl.at(b, a);
            for (int a = 0; a < 3; ++a) {
                ld s = 0;
                for (int b = 0; b < 3; ++b) s -= rl.at(b, a) * rl.at(b, 3);
                rref.at(a, 3) = s;
            }
            const ld ts = std::fmax(1, length(lvec3{rl.at(0, 3), rl.at(1, 3), rl.at(2, 3)}));
            wg.add_xform(in_eps<T>(max_abs_diff(rref, xform::rigid_inverse(mr)) / ts));
            wg.add_glm(in_eps<T>(max_abs_diff(rref, mat4_from_glm(glm::affineInverse(glm_of(mr)))) / ts));
        }
    }

    // ---- decompose and recompose --------------------------------------------------------------
    // m = recompose(T R H S) of random parts, rounded; reference: the long double Gram-Schmidt QR of
    // the rounded linear part. Scale and shear errors are divided by kappa = max_j |column j| /
    // |scale j| (their conditioning). GLM: glm::decompose (det > 0 inputs only: it negates all three
    // scales for det < 0); GLM has no recompose.
    {
        struct reg {
            const char* name;
            ld shear, scale_exp;
        };
        for (const reg g : {reg{"shear up to 1, scales 0.1 .. 10", 1, 1}, reg{"shear up to 10, scales 0.1 .. 10", 10, 1},
                            reg{"no shear, scales 1e-3 .. 1e3", 0, 3}}) {
            // tests/test_decompose.cpp's bounds: rotation 8 (the doc comment: 2.2 eps measured for
            // shears up to 1, 5 up to 10), scale and shear (4 + 2 h) kappa for shears up to h. The
            // 2 h term (first order in u = eps / 2): Gram-Schmidt's axis q_j is tilted out of the
            // span of columns 0..j by the rounding of its first pass, the product q_i d_i and the
            // subtraction, each <= u |column j| in 2-norm: 2 u kappa_j radians (the second pass
            // removes only the part inside the span). Column k's component along q_j, U_jk =
            // h_jk s_k, then leaks 2 u kappa_j |h_jk| s_k into its perpendicular part: the scale
            // s_k moves by 2 u kappa (|h_xz| + |h_yz|) <= 4 u h kappa = 2 h eps kappa relative, and
            // the shears U_jk / s_k with it. 24 for shears up to 10 (was 4, exceeded: 4.64 scale,
            // 4.05 shear measured), 6 up to 1, 4 without shear
            const ld sk = 4 + 2 * g.shear;
            worst& er = add("decompose(mat4)", "rotation error", 8, g.name);
            worst& es = add("decompose(mat4)", "scale relative error / kappa", sk, g.name);
            worst& eh = add("decompose(mat4)", "shear error / max(1, |h|) / kappa", sk, g.name);
            // "a few eps (3 measured)" (decompose.hpp); asserted 8 by tests/test_decompose.cpp
            worst& ec = add("recompose(decompose(m))", "max |m' - m| / max |m_ij|", 8, g.name);
            rng r(217);
            for (int i = 0; i < 1500; ++i) {
                xform::decomposition<T> p;
                p.translation = from_ld<T>(r.unit_vector() * r.uniform(0, 10));
                p.rotation = from_ld<T>(r.unit_quat());
                for (int k = 0; k < 3; ++k) p.scale[k] = static_cast<T>(std::pow(10.0L, r.uniform(-g.scale_exp, g.scale_exp)));
                if (i % 2 == 1) p.scale.z = -p.scale.z;
                p.shear.xy = static_cast<T>(r.uniform(-g.shear, g.shear));
                p.shear.xz = static_cast<T>(r.uniform(-g.shear, g.shear));
                p.shear.yz = static_cast<T>(r.uniform(-g.shear, g.shear));
                const xform::mat4<T> m = xform::recompose(p);
                const ld_parts ref = ld_decompose(m);
                const xform::decomposition<T> d = xform::decompose(m);
                ld kappa = 1;
                for (int k = 0; k < 3; ++k) kappa = std::fmax(kappa, length(to_ld(m[k].xyz())) / std::fabs(ref.scale[k]));
                er.add_xform(in_eps<T>(quat_rotation_distance(ref.rotation, d.rotation)));
                ld es_x = 0;
                for (int k = 0; k < 3; ++k) es_x = max_nan(es_x, std::fabs(ref.scale[k] - static_cast<ld>(d.scale[k])) / std::fabs(ref.scale[k]));
                es.add_xform(in_eps<T>(es_x / kappa));
                const ld hs = std::fmax(1, std::fmax(std::fabs(ref.xy), std::fmax(std::fabs(ref.xz), std::fabs(ref.yz))));
                const ld ehx = max_nan(std::fabs(ref.xy - static_cast<ld>(d.shear.xy)),
                                       max_nan(std::fabs(ref.xz - static_cast<ld>(d.shear.xz)), std::fabs(ref.yz - static_cast<ld>(d.shear.yz))));
                eh.add_xform(in_eps<T>(ehx / hs / kappa));
                const lmat4 ml = to_lmatn(m);
                ec.add_xform(in_eps<T>(max_abs_diff(ml, xform::recompose(d)) / max_abs(ml)));
                if (i % 2 == 0) {
                    glm::vec<3, T, glm::defaultp> gs, gt, gk;
                    glm::qua<T, glm::defaultp> gq;
                    glm::vec<4, T, glm::defaultp> gp;
                    if (glm::decompose(glm_of(m), gs, gq, gt, gk, gp)) {
                        er.add_glm(in_eps<T>(quat_rotation_distance(ref.rotation, xform::from_glm(gq))));
                        ld eg = 0;
                        for (int k = 0; k < 3; ++k) eg = max_nan(eg, std::fabs(std::fabs(ref.scale[k]) - std::fabs(static_cast<ld>(gs[k]))) / std::fabs(ref.scale[k]));
                        es.add_glm(in_eps<T>(eg / kappa));
                        // GLM's skew: (yz, xz, xy) in its own convention; compare the magnitudes
                        // of the shear factors it reports against ours
                        const ld ge = max_nan(std::fabs(std::fabs(ref.xy) - std::fabs(static_cast<ld>(gk.z))),
                                              max_nan(std::fabs(std::fabs(ref.xz) - std::fabs(static_cast<ld>(gk.y))),
                                                      std::fabs(std::fabs(ref.yz) - std::fabs(static_cast<ld>(gk.x)))));
                        eh.add_glm(in_eps<T>(ge / hs / kappa));
                    }  // false (its absolute |det| < eps test, docs/glm.md): left out
                }
            }
        }
    }

    // ---- TRS matrices and their action --------------------------------------------------------
    // Reference: [R diag(s), t; 0 1] with R = to_lmat3(q) (normalized) in long double. Bounds from
    // the formula: quat -> mat3 (4 eps) times each column's scale plus its rounding (0.5); points
    // t + R (s p): rotate (4 eps of |s p|) plus the products and the sum (1 eps); normals R (n / s):
    // rotate plus the division. GLM: translate * mat4_cast(q) * scale and the matrix's action;
    // normals through transpose(inverse(mat3(M))).
    {
        const char* name = "random rotation, scales +-(0.1 .. 10), |t| up to 100";
        worst& em = add("to_mat4(trs)", "max column error / |s_i|", 5, name);
        worst& ep = add("transform_point(trs, p)", "error / (|t| + |s p|)", 5, name);
        worst& en = add("transform_normal(trs, n)", "error / |n / s|", 5, name);
        rng r(219);
        for (int i = 0; i < 2000; ++i) {
            xform::trs<T> x;
            x.translation = from_ld<T>(r.unit_vector() * r.uniform(0, 100));
            x.rotation = from_ld<T>(r.unit_quat());
            for (int k = 0; k < 3; ++k) x.scale[k] = static_cast<T>((r.uniform() < 0.5L ? -1 : 1) * std::pow(10.0L, r.uniform(-1, 1)));
            const lmat3 rl = to_lmat3(to_ld(x.rotation));
            const lvec3 s = to_ld(x.scale), t = to_ld(x.translation);
            const xform::mat4<T> m = xform::to_mat4(x);
            const auto gm = glm::translate(glm::mat<4, 4, T, glm::defaultp>(T(1)), xform::to_glm(x.translation)) *
                            glm::mat4_cast(xform::to_glm(x.rotation)) * glm::scale(glm::mat<4, 4, T, glm::defaultp>(T(1)), xform::to_glm(x.scale));
            ld e = 0, ge = 0;
            for (int c = 0; c < 3; ++c) {
                const lvec3 col = rl.c[c] * s[c];
                e = max_nan(e, vdiff(col, to_ld(m[c].xyz())) / std::fabs(s[c]));
                ge = max_nan(ge, vdiff(col, lvec3{static_cast<ld>(gm[c][0]), static_cast<ld>(gm[c][1]), static_cast<ld>(gm[c][2])}) / std::fabs(s[c]));
            }
            e = max_nan(e, vdiff(t, to_ld(m[3].xyz())));
            em.add_xform(in_eps<T>(e));
            em.add_glm(in_eps<T>(ge));

            const vec3<T> p = from_ld<T>(r.unit_vector() * r.uniform(0, 10));
            const lvec3 sp = {s.x * static_cast<ld>(p.x), s.y * static_cast<ld>(p.y), s.z * static_cast<ld>(p.z)};
            const lvec3 pref = t + rl * sp;
            const ld pscale = length(t) + length(sp);
            ep.add_xform(in_eps<T>(vdiff(pref, to_ld(xform::transform_point(x, p))) / pscale));
            const auto gp = gm * glm::vec<4, T, glm::defaultp>(xform::to_glm(p), T(1));
            ep.add_glm(in_eps<T>(vdiff(pref, lvec3{static_cast<ld>(gp.x), static_cast<ld>(gp.y), static_cast<ld>(gp.z)}) / pscale));

            const vec3<T> nv = from_ld<T>(r.unit_vector());
            const lvec3 ns = {static_cast<ld>(nv.x) / s.x, static_cast<ld>(nv.y) / s.y, static_cast<ld>(nv.z) / s.z};
            const lvec3 nref = rl * ns;
            en.add_xform(in_eps<T>(vdiff(nref, to_ld(xform::transform_normal(x, nv))) / length(ns)));
            const auto gn = glm::transpose(glm::inverse(glm::mat<3, 3, T, glm::defaultp>(gm))) * xform::to_glm(nv);
            en.add_glm(in_eps<T>(vdiff(nref, to_ld(xform::from_glm(gn))) / length(ns)));
        }
    }

    // ---- dual quaternions and rigid transforms -----------------------------------------------
    // Reference: real = q, dual = (t, 0) q / 2 of the rounded rigid transform; back, rotation
    // normalize(real) and translation 2 vec(dual conj(real)) / |real|^2 of the rounded dual
    // quaternion; errors relative to max(1, |t|) (points: max(1, |p| + |t|)). GLM: tdualquat(q, t), dq * p; no to_rigid or to_mat4 of its own
    // that returns a 4x4 (mat3x4_cast is transposed), so n/a there.
    {
        const char* name = "random rotation, |t| 1e-3 .. 1e3";
        // tests/test_dual_quat.cpp's bounds (the doc comments' measured figures: 0.6, 0.6, 2.1, 2.9).
        // transform_point: 9.5, a rounding count (first order in u = eps / 2, 2-norms, s = |rv| <=
        // 1, c = |w|, P = max(1, |p| + |t|)): x = rv x p + w p + dv: the cross (1 + sqrt 2) u s P,
        // the product u c P, two sums 2 u P; rv x x: its own (1 + sqrt 2) u s P plus s |err x|;
        // z = rv x x + w dv - dw rv: two sums 2 u s P; p + 2 z: u P; the rounded unit input
        // (|r|^2 = 1 + d, |d| <= 2 u) turns p by 2 d s |p| <= 4 u s P (the |t| terms are
        // smaller). Total u P (1 + 4 s + 2 (4.41 s + 2.41 s^2 + s c)) <= 18.64 u P (at s = 1) =
        // 9.32 eps (was 3.25, exceeded: 3.82 measured, double, Clang -O1 -ffp-contract=off, |p|
        // about 100)
        worst& ef = add("to_dual_quat(rigid)", "component error / max(1, |t|)", 0.75L, name);
        worst& er = add("to_rigid(dual_quat)", "rotation error", 0.75L, name);
        worst& et = add("to_rigid(dual_quat)", "translation error / max(1, |t|)", 2.5L, name);
        worst& em = add("to_mat4(dual_quat)", "max entry error / max(1, |t|)", 3.25L, name);
        worst& ep = add("transform_point(dual_quat, p)", "error / max(1, |p| + |t|)", 9.5L, name);
        rng r(223);
        for (int i = 0; i < 2000; ++i) {
            const xform::rigid<T> x{from_ld<T>(r.unit_quat()), from_ld<T>(r.unit_vector() * std::pow(10.0L, r.uniform(-3, 3)))};
            const lquat ql = to_ld(x.rotation);
            const lvec3 tl = to_ld(x.translation);
            const ld ts = std::fmax(1, length(tl));
            const lquat dref = lq::scaled(make_lquat(tl, 0) * ql, 0.5L);
            const xform::dual_quat<T> dq = xform::to_dual_quat(x);
            ef.add_xform(in_eps<T>(std::fmax(qdiff(ql, to_ld(dq.real)), qdiff(dref, to_ld(dq.dual))) / ts));
            const glm::tdualquat<T, glm::defaultp> gd(xform::to_glm(x.rotation), xform::to_glm(x.translation));
            ef.add_glm(in_eps<T>(std::fmax(qdiff(ql, to_ld(xform::from_glm(gd.real))), qdiff(dref, to_ld(xform::from_glm(gd.dual)))) / ts));

            // back, from the rounded dual quaternion
            const lquat rr = to_ld(dq.real), dd = to_ld(dq.dual);
            const ld n2 = norm(rr) * norm(rr);
            const lquat rn = normalize(rr);
            const lvec3 tref = (dd * conj(rr)).vec() * (2 / n2);
            const ld ts2 = std::fmax(1, length(tref));
            const xform::rigid<T> back = xform::to_rigid(dq);
            er.add_xform(in_eps<T>(quat_rotation_distance(rn, back.rotation)));
            et.add_xform(in_eps<T>(vdiff(tref, to_ld(back.translation)) / ts2));
            const xform::mat4<T> m = xform::to_mat4(dq);
            const lmat3 rm = to_lmat3(rr);
            ld e = vdiff(tref, to_ld(m[3].xyz()));
            for (int c = 0; c < 3; ++c) e = max_nan(e, vdiff(rm.c[c], to_ld(m[c].xyz())));
            em.add_xform(in_eps<T>(e / ts2));
            const vec3<T> p = from_ld<T>(r.unit_vector() * std::pow(10.0L, r.uniform(-3, 3)));
            const lvec3 pref = rotate(rn, to_ld(p)) + tref;
            const ld ps = std::fmax(1, length(to_ld(p)) + length(tref));
            ep.add_xform(in_eps<T>(vdiff(pref, to_ld(xform::transform_point(dq, p))) / ps));
            const glm::tdualquat<T, glm::defaultp> gd2(xform::to_glm(dq.real), xform::to_glm(dq.dual));
            ep.add_glm(in_eps<T>(vdiff(pref, to_ld(xform::from_glm(gd2 * xform::to_glm(p)))) / ps));
        }
    }
    return std::vector<row>(rows.begin(), rows.end());
}

} // namespace xt::acc

#endif // XFORM_TEST_TRANSFORM_ACCURACY_HPP
