// xform benchmarks: the interpolation and construction ops of this binary's implementation
// (slerp, nlerp, dual quaternions, rotation_between, squad, the rotation spline), the plain data they
// take and return, their generators and checks, and the conversions bench_interpolate.cpp uses.
#ifndef XFORM_BENCH_IMPL_INTERPOLATE_HPP
#define XFORM_BENCH_IMPL_INTERPOLATE_HPP

#include <cmath>

#include "bench_common.hpp"
#include "impl.hpp"

namespace bench {

// ---- plain data ---------------------------------------------------------------------------------

/// Two quaternions and a parameter: the arguments of slerp and nlerp.
struct qqt { q4 q0, q1; float t; };
/// A dual quaternion: real (x, y, z, w), then dual (x, y, z, w).
struct dq8 { q4 real, dual; };
/// Two dual quaternions and a parameter: the arguments of sclerp and blend.
struct dqdqt { dq8 a, b; float t; };

/// squad's arguments: keys q0, q1, their intermediate points s0, s1, and t.
struct sq5 { q4 q0, s0, s1, q1; float t; };
/// Three consecutive keys: squad_intermediate's arguments.
struct qqq { q4 prev, q, next; };
/// Two vectors: rotation_between's arguments.
struct vv { v3 a, b; };
/// Keys of the rotation spline benchmark, and a time on it.
inline constexpr int kSplineKeys = 16;
struct spline_keys { float times[kSplineKeys]; q4 keys[kSplineKeys]; };
struct spline_time { float t; };
/// A point of a rotation spline: rotation, angular velocity, angular acceleration.
struct q4v3v3 { q4 q; v3 w, a; };

/// The arguments of a two-point interpolation in a library's types (Q: its quaternion or dual
/// quaternion, S: its scalar), built by the adapters' to_impl from qqt and dqdqt.
template <class Q, class S>
struct interp_args { Q a, b; S t; };
template <class Q, class S>
struct squad_args { Q q0, s0, s1, q1; S t; };
template <class Q>
struct triple_args { Q prev, q, next; };
template <class V>
struct pair_args { V a, b; };

// ---- generators ---------------------------------------------------------------------------------

/// Two uniform unit quaternions with q0 . q1 >= 1e-3 (q1 negated where the dot is negative; pairs
/// closer to perpendicular than that are drawn again, so no float rounding can flip the sign of
/// the dot, which both libraries test), and t uniform in (0, 1). The 4D angle between them is
/// generic (the rotation angle spreads over (0, pi)).
inline qqt gen_slerp_args(rng& r) noexcept {
    for (;;) {
        const dq a = gen_unit_quat_d(r, false);
        dq b = gen_unit_quat_d(r, false);
        double d = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
        if (d < 0) b = {-b.x, -b.y, -b.z, -b.w}, d = -d;
        if (d < 1e-3) continue;
        const double t = r.uniform(0, 1);
        return {{f(a.x), f(a.y), f(a.z), f(a.w)}, {f(b.x), f(b.y), f(b.z), f(b.w)}, f(t)};
    }
}

/// A unit dual quaternion: a uniform unit quaternion r (w of either sign) and a translation t in
/// (-1, 1)^3, dual = 1/2 (t, 0) * r, computed in double and rounded.
inline dq8 gen_unit_dual_quat(rng& r) noexcept {
    const dq q = gen_unit_quat_d(r, false);
    const double hx = 0.5 * r.uniform(-1, 1), hy = 0.5 * r.uniform(-1, 1), hz = 0.5 * r.uniform(-1, 1);
    const double dx = hx * q.w + hy * q.z - hz * q.y, dy = -hx * q.z + hy * q.w + hz * q.x,
                 dz = hx * q.y - hy * q.x + hz * q.w, dw = -(hx * q.x + hy * q.y + hz * q.z);
    return {{f(q.x), f(q.y), f(q.z), f(q.w)}, {f(dx), f(dy), f(dz), f(dw)}};
}

/// Two independent unit dual quaternions (as gen_unit_dual_quat: the real parts' dot of either
/// sign) and t uniform in (0, 1).
inline dqdqt gen_dq_interp_args(rng& r) noexcept {
    const dq8 a = gen_unit_dual_quat(r);
    const dq8 b = gen_unit_dual_quat(r);
    return {a, b, f(r.uniform(0, 1))};
}

/// Two uniform unit vectors (in double, rounded) at a generic angle: |a . b| <= 0.999 (the
/// pairs within 2.6 degrees of parallel or antiparallel are drawn again).
inline vv gen_rotation_between_args(rng& r) noexcept {
    auto unit = [&r] {
        for (;;) {
            const double x = r.uniform(-1, 1), y = r.uniform(-1, 1), z = r.uniform(-1, 1);
            const double n2 = x * x + y * y + z * z;
            if (n2 > 1 || n2 < 1e-4) continue;
            const double s = 1 / std::sqrt(n2);
            return dq{x * s, y * s, z * s, 0};
        }
    };
    for (;;) {
        const dq a = unit(), b = unit();
        if (std::fabs(a.x * b.x + a.y * b.y + a.z * b.z) > 0.999) continue;
        return {{f(a.x), f(a.y), f(a.z)}, {f(b.x), f(b.y), f(b.z)}};
    }
}

// Keyframe runs, in double: q_{i+1} = q_i exp(v_i), v_i a uniform direction with angle uniform in
// (0.1, 1.5) rad (so consecutive keys have q_i . q_{i+1} > 0: the signs are aligned), and
// Shoemake's intermediate points of them.
inline dq qmul_d(const dq& p, const dq& q) noexcept {
    return {p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y, p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
            p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w, p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z};
}
inline dq qconj_d(const dq& q) noexcept { return {-q.x, -q.y, -q.z, q.w}; }
/// The unit quaternion of rotation vector (x, y, z).
inline dq qexp_rotvec_d(double x, double y, double z) noexcept {
    const double t = std::sqrt(x * x + y * y + z * z);
    const double s = t > 0 ? std::sin(0.5 * t) / t : 0.5;
    return {x * s, y * s, z * s, std::cos(0.5 * t)};
}
/// The rotation vector of a unit quaternion, the short way (angle <= pi).
inline dq qlog_rotvec_d(dq q) noexcept {
    if (q.w < 0) q = {-q.x, -q.y, -q.z, -q.w};
    const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    const double s = n > 0 ? 2 * std::atan2(n, q.w) / n : 2.0;
    return {q.x * s, q.y * s, q.z * s, 0};
}
/// The next key of a run: q exp(v), |v| uniform in (0.1, 1.5) rad.
inline dq next_key_d(rng& r, const dq& q) noexcept {
    for (;;) {
        const double x = r.uniform(-1, 1), y = r.uniform(-1, 1), z = r.uniform(-1, 1);
        const double n2 = x * x + y * y + z * z;
        if (n2 > 1 || n2 < 1e-4) continue;
        const double s = r.uniform(0.1, 1.5) / std::sqrt(n2);
        return qmul_d(q, qexp_rotvec_d(x * s, y * s, z * s));
    }
}
/// Shoemake's intermediate point q exp(-(log(q^-1 next) + log(q^-1 prev)) / 4) (rotation vectors:
/// the half-angle logs are half of them).
inline dq intermediate_d(const dq& prev, const dq& q, const dq& next) noexcept {
    const dq a = qlog_rotvec_d(qmul_d(qconj_d(q), next)), b = qlog_rotvec_d(qmul_d(qconj_d(q), prev));
    return qmul_d(q, qexp_rotvec_d(-0.25 * (a.x + b.x), -0.25 * (a.y + b.y), -0.25 * (a.z + b.z)));
}
inline q4 to_q4(const dq& q) noexcept { return {f(q.x), f(q.y), f(q.z), f(q.w)}; }

/// A squad segment of a keyframe run q_prev, q0, q1, q_next (q_prev uniform): keys q0, q1, their
/// intermediate points s0, s1 (from the neighbours, in double), t uniform in (0, 1). All signs
/// aligned (q0 . q1 > 0, s_i . q_i > 0), where GLM's squad (no sign alignment) is xform's.
inline sq5 gen_squad_args(rng& r) noexcept {
    const dq qp = gen_unit_quat_d(r, false);
    const dq q0 = next_key_d(r, qp);
    const dq q1 = next_key_d(r, q0);
    const dq qn = next_key_d(r, q1);
    return {to_q4(q0), to_q4(intermediate_d(qp, q0, q1)), to_q4(intermediate_d(q0, q1, qn)), to_q4(q1), f(r.uniform(0, 1))};
}
/// Three consecutive keys of a run (the first uniform).
inline qqq gen_squad_intermediate_args(rng& r) noexcept {
    const dq qp = gen_unit_quat_d(r, false);
    const dq q = next_key_d(r, qp);
    return {to_q4(qp), to_q4(q), to_q4(next_key_d(r, q))};
}
/// 16 keys of a run (the first uniform) at times 0, 1 +- 0.3, ..., 14 +- 0.3, 15 (durations in
/// (0.4, 1.6)).
inline spline_keys gen_spline_keys(rng& r) noexcept {
    spline_keys k{};
    dq q = gen_unit_quat_d(r, false);
    for (int i = 0; i < kSplineKeys; ++i) {
        if (i > 0) q = next_key_d(r, q);
        k.keys[i] = to_q4(q);
        k.times[i] = i == 0 || i == kSplineKeys - 1 ? float(i) : f(i + r.uniform(-0.3, 0.3));
    }
    return k;
}
/// A time uniform in (0, 15): on the spline of gen_spline_keys.
inline spline_time gen_spline_time(rng& r) noexcept { return {f(r.uniform(0, kSplineKeys - 1))}; }

// ---- checks -------------------------------------------------------------------------------------

/// Dual quaternions: the raw components (products and sign-aligned interpolations are
/// sign-deterministic).
inline void check_add(checksum& c, const dq8& q) noexcept {
    c.add(&q.real.x, 4);
    c.add(&q.dual.x, 4);
}

/// A dual quaternion compared as the rigid transform it stands for (in double): the rotation
/// matrix of real / |real| and t = 2 vec(dual conj(real)) / |real|^2. Scale- and sign-free, and
/// blind to a dual part along real (which no point action sees): xform's normalize removes it,
/// GLM's keeps it.
struct dq_rigid { dq8 q; };
inline void check_add(checksum& c, const dq_rigid& r) noexcept {
    const float* p = &r.q.real.x;
    for (int k = 0; k < 8; ++k)
        if (!std::isfinite(p[k])) {
            c.finite = false;
            return;
        }
    const dq a{r.q.real.x, r.q.real.y, r.q.real.z, r.q.real.w};
    const dq d{r.q.dual.x, r.q.dual.y, r.q.dual.z, r.q.dual.w};
    double R[3][3];
    rotation_matrix_d(a, R);
    // vec(d * conj(a)) = -d.w a.v + a.w d.v - d.v x a.v
    const double n2 = a.x * a.x + a.y * a.y + a.z * a.z + a.w * a.w;
    const double t[3] = {2 * (-d.w * a.x + a.w * d.x - (d.y * a.z - d.z * a.y)) / n2,
                         2 * (-d.w * a.y + a.w * d.y - (d.z * a.x - d.x * a.z)) / n2,
                         2 * (-d.w * a.z + a.w * d.z - (d.x * a.y - d.y * a.x)) / n2};
    c.add_d(&R[0][0], 9);
    c.add_d(t, 3);
}
inline void check_add(checksum& c, const q4v3v3& s) noexcept {
    c.add(&s.q.x, 4);
    c.add(&s.w.x, 3);
    c.add(&s.a.x, 3);
}

struct as_dq_rigid {
    dq_rigid operator()(const dq8& q) const noexcept { return {q}; }
};

} // namespace bench

#if defined(XFORM_BENCH_IMPL_XFORM)
#include "impl/xform_interpolate.hpp"
#else
#include "impl/glm_interpolate.hpp"
#endif

namespace bench {
/// Conversions as function objects, declared after the interpolation adapter's own overloads
/// (the function objects of impl.hpp and impl_lie.hpp see only the overloads declared before
/// them): to_impl / to_pod, and to_impl_d, the double precision types of the same inputs.
struct interp_to_impl_fn {
    template <class P>
    auto operator()(const P& p) const noexcept { return impl::to_impl(p); }
};
struct interp_to_impl_d_fn {
    template <class P>
    auto operator()(const P& p) const noexcept { return impl::to_impl_d(p); }
};
struct interp_to_pod_fn {
    template <class T>
    auto operator()(const T& t) const noexcept { return impl::to_pod(t); }
};
} // namespace bench

#endif // XFORM_BENCH_IMPL_INTERPOLATE_HPP
