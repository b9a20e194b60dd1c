// Fuzz harness: exponential and log maps (rotation.hpp rotation vectors, so3.hpp, se3.hpp,
// quat_exp.hpp).
//
// Invariants (docs/accuracy.md bounds, eps of T):
//  - quat_from_rotation_vector(r) of finite r is unit (|1 - |q|| <= 2 eps); mat3_from_rotation_vector
//    is a rotation (orthogonality <= 12 eps, det > 0) and the rotation of that quaternion (entries
//    <= 8 eps each from the reference: <= 16 apart); r == 0 gives the identity exactly; NaN or an
//    infinite component gives NaN (every component);
//  - rotation_vector(q) (= so3::log) of finite non-zero q has angle in [0, pi] and
//    exp(log(q)) is q's rotation (log 8 + exp 4 eps); q and -q give the same vector; the zero
//    quaternion gives (0, 0, 0); NaN gives NaN;
//  - log(exp(r)) == r for |r| <= 3 (away from the pi shell, where the sign flips): within
//    (8 + 4) eps of max(1, |r|);
//  - so3::log(mat3) agrees with so3::log(quat) of the same rotation;
//  - se3::exp of a finite twist is finite with a unit rotation; se3::log(se3::exp(xi)) == xi for
//    |phi| <= 3 within 16 eps of max(1, |xi|) (exp 5, log 3, both relative to max(1, |.|), and
//    J_l^-1 of norm at most 1.6 there);
//  - quaternion exp and log: exp(log(q)) == q within (5.5 + 1.5 max(1, |ln|q||) + 1) eps of |q|
//    (exp 3.5, log 2 for the vector part and 1.5 of max(1, |ln|q||) for the scalar part); log of a
//    real negative q is (pi, 0, 0, ln|w|); log(0) = (0, 0, 0, -inf); pow(q, 0) is the identity,
//    pow(q, 1) is q or -q with w >= 0; sqrt(q)^2 is q (w >= 0) or -q within 4 eps of |q|.
#include <cstddef>
#include <cstdint>

#include <xform/quat_exp.hpp>
#include <xform/rotation.hpp>
#include <xform/se3.hpp>
#include <xform/so3.hpp>

#include "fuzz_input.hpp"

namespace {

using fz::ld;

template <class T>
void rotation_vectors(fz::reader& in) {
    const bool wild = in.byte() % 4u == 0;
    const xform::vec3<T> r = wild ? in.vec3_any<T>() : in.vec3_bounded<T>(-60, 3);
    const xform::quat<T> q = xform::quat_from_rotation_vector(r);
    const xform::mat3<T> m = xform::mat3_from_rotation_vector(r);
    // NaN, an infinite component or |r| beyond the largest finite T (once rounded to T): NaN;
    // within a few ulps of the largest T either may happen (the scaled norm rounds)
    const ld rlen = fz::length_ld(r);
    const ld tmax = fz::L(std::numeric_limits<T>::max());
    if (fz::finite_v(r) && rlen > tmax * (1 - 4 * fz::eps<T>()) && rlen < tmax * (1 + 4 * fz::eps<T>())) return;
    if (!fz::finite_v(r) || rlen > tmax) {
        FZ_CHECK(fz::all_nan(q));
        FZ_CHECK(fz::any_nan_m(m));
        return;
    }
    FZ_CHECK(fz::finite_q(q) && fz::all_finite_m(m));
    FZ_CHECK(fz::unit_error(q) <= 2);
    FZ_CHECK(fz::orthogonality_error(m) <= 12);
    FZ_CHECK(fz::det_lm3(fz::to_lm3(m)) > 0);
    {
        const xform::mat3<T> mq = xform::to_mat3(q);
        ld d = 0;
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) d = std::fmax(d, std::fabs(fz::L(mq[c][k]) - fz::L(m[c][k])));
        FZ_CHECK(d / fz::eps<T>() <= 16);
    }
    if (r.x == T(0) && r.y == T(0) && r.z == T(0)) {
        FZ_CHECK(q.w == T(1) && q.x == T(0) && q.y == T(0) && q.z == T(0));
        FZ_CHECK(m == xform::mat3<T>::identity());
    }
    // so3::exp is quat_from_rotation_vector
    FZ_CHECK(fz::same_bits(xform::so3::exp(r), q));

    // log(exp(r)) == r away from the pi shell
    const ld theta = fz::length_ld(r);
    if (theta <= 3) {
        const xform::vec3<T> back = xform::rotation_vector(q);
        FZ_CHECK(fz::max_abs_diff_ld(back, r) / fz::eps<T>() <= 12 * std::fmax(1.0L, theta));
        const xform::vec3<T> back_m = xform::so3::log(m);
        FZ_CHECK(fz::max_abs_diff_ld(back_m, r) / fz::eps<T>() <= 16 * std::fmax(1.0L, theta));
    }
}

template <class T>
void logs(fz::reader& in) {
    const bool wild = in.byte() % 4u == 0;
    const xform::quat<T> q = wild ? in.quat_any<T>() : in.quat_bounded<T>(-60, 60);
    const xform::vec3<T> v = xform::rotation_vector(q);
    if (fz::any_nan(q)) {
        FZ_CHECK(fz::any_nan(v));
        return;
    }
    if (!fz::finite_q(q)) return;  // infinite components: not documented for rotation_vector
    FZ_CHECK(fz::finite_v(v));
    const ld angle = fz::length_ld(v);
    FZ_CHECK(angle <= static_cast<ld>(xform::pi_v<T>) * (1 + 2 * fz::eps<T>()));
    FZ_CHECK(fz::same_bits(xform::rotation_vector(-q), v));  // canonical: q and -q alike, bit for bit
    if (q.x == T(0) && q.y == T(0) && q.z == T(0)) {
        FZ_CHECK(v.x == T(0) && v.y == T(0) && v.z == T(0));
        return;
    }
    // exp(log(q)) is q's rotation: log 8 eps, exp 4 eps (rotation angle)
    const xform::quat<T> e = xform::quat_from_rotation_vector(v);
    FZ_CHECK(fz::quat_angle_between(q, e) / fz::eps<T>() <= 8 + 4 + 2);
    FZ_CHECK(fz::same_bits(xform::so3::log(q), v));
}

template <class T>
void twists(fz::reader& in) {
    const xform::vec3<T> rho = in.vec3_bounded<T>(-30, 30);
    const xform::vec3<T> phi = in.vec3_bounded<T>(-60, 3);
    const xform::twist<T> xi{rho, phi};
    const xform::rigid<T> x = xform::se3::exp(xi);
    FZ_CHECK(fz::finite_q(x.rotation) && fz::finite_v(x.translation));
    FZ_CHECK(fz::unit_error(x.rotation) <= 2);
    const ld th = fz::length_ld(phi);
    if (th <= 3) {
        const xform::twist<T> back = xform::se3::log(x);
        const ld scale = std::fmax(1.0L, std::fmax(fz::length_ld(rho), th));
        FZ_CHECK(fz::max_abs_diff_ld(back.angular, phi) / fz::eps<T>() <= 16 * scale);
        FZ_CHECK(fz::max_abs_diff_ld(back.linear, rho) / fz::eps<T>() <= 16 * scale);
    }
    // NaN in the twist gives NaN
    xform::twist<T> bad = xi;
    bad.data()[in.index(6)] = std::numeric_limits<T>::quiet_NaN();
    const xform::rigid<T> xb = xform::se3::exp(bad);
    FZ_CHECK(fz::any_nan(xb.rotation) || fz::any_nan(xb.translation));
}

template <class T>
void quaternion_exp_log(fz::reader& in) {
    const xform::quat<T> q = in.quat_bounded<T>(-30, 30);
    const xform::quat<T> l = xform::log(q);
    const ld nq = fz::norm_ld(q);
    if (nq == 0) {
        FZ_CHECK(l.x == T(0) && l.y == T(0) && l.z == T(0) && l.w == -std::numeric_limits<T>::infinity());
        return;
    }
    FZ_CHECK(fz::finite_q(l));
    const ld vlen = std::sqrt(fz::L(l.x) * fz::L(l.x) + fz::L(l.y) * fz::L(l.y) + fz::L(l.z) * fz::L(l.z));
    FZ_CHECK(vlen <= static_cast<ld>(xform::pi_v<T>) * (1 + 2 * fz::eps<T>()));
    if (q.x == T(0) && q.y == T(0) && q.z == T(0) && q.w < T(0)) {
        FZ_CHECK(l.x == xform::pi_v<T> && l.y == T(0) && l.z == T(0));
    }
    const xform::quat<T> e = xform::exp(l);
    {
        const ld d = std::fmax(std::fmax(std::fabs(fz::L(e.x) - fz::L(q.x)), std::fabs(fz::L(e.y) - fz::L(q.y))),
                               std::fmax(std::fabs(fz::L(e.z) - fz::L(q.z)), std::fabs(fz::L(e.w) - fz::L(q.w))));
        // exp 3.5 and log's vector part 2, relative to |q|; log's scalar part ln|q| is within 1.5 eps
        // of max(1, |ln|q||) absolute, which exp turns into a relative error of |q|
        const ld lnq = std::fabs(std::log(nq));
        FZ_CHECK(d / (nq * fz::eps<T>()) <= 3.5L + 2 + 1.5L * std::fmax(1.0L, lnq) + 1);
    }
    // pow at 0 and 1
    const xform::quat<T> p0 = xform::pow(q, T(0));
    FZ_CHECK(p0.x == T(0) && p0.y == T(0) && p0.z == T(0) && p0.w == T(1));
    const xform::quat<T> p1 = xform::pow(q, T(1));
    const xform::quat<T> qc = q.w < T(0) ? -q : q;
    FZ_CHECK(fz::quat_distance_up_to_sign(p1, qc) / (nq * fz::eps<T>()) <= 4);
    // w >= 0 up to rounding: at w == 0 the result's w is cos(rounded pi / 2) |q|, -0.4 eps of |q| in float
    FZ_CHECK(fz::L(p1.w) >= -nq * fz::eps<T>());
    // sqrt(q)^2 == +-q (the sign of w)
    const xform::quat<T> s = xform::sqrt(q);
    const xform::quat<T> s2 = s * s;
    {
        const ld d = std::fmax(std::fmax(std::fabs(fz::L(s2.x) - fz::L(qc.x)), std::fabs(fz::L(s2.y) - fz::L(qc.y))),
                               std::fmax(std::fabs(fz::L(s2.z) - fz::L(qc.z)), std::fabs(fz::L(s2.w) - fz::L(qc.w))));
        FZ_CHECK(d / (nq * fz::eps<T>()) <= 6);
    }
    // NaN in, NaN out
    xform::quat<T> bad = q;
    bad.data()[in.index(4)] = std::numeric_limits<T>::quiet_NaN();
    FZ_CHECK(fz::any_nan(xform::exp(bad)));
    FZ_CHECK(fz::any_nan(xform::log(bad)));
    FZ_CHECK(fz::any_nan(xform::sqrt(bad)));
}

template <class T>
void run(fz::reader& in) {
    switch (in.byte() % 4u) {
        case 0:
            rotation_vectors<T>(in);
            break;
        case 1:
            logs<T>(in);
            break;
        case 2:
            twists<T>(in);
            break;
        default:
            quaternion_exp_log<T>(in);
            break;
    }
}

}  // namespace

FZ_FLOAT_AND_DOUBLE_ENTRY_POINT
