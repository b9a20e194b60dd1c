// Fuzz harness: quaternion conversions and interpolation (quat.hpp, rotation.hpp to_mat3 /
// to_quat, interpolate.hpp slerp / slerp_long / nlerp, spline.hpp squad and the rotation spline).
//
// Invariants (eps of T; the bounds of the doc comments and docs/accuracy.md):
//  - normalize of a finite non-zero q is unit (|1 - |q|| <= 3 eps: dot, sqrt, reciprocal, product);
//    zero gives the identity; NaN gives NaN;
//  - to_mat3(q) of finite q is a rotation (orthogonality <= 12 eps, det > 0), the same for q and -q
//    bit for bit, the rotation of q / |q| (entries <= 4 eps); zero gives the identity;
//  - to_quat(to_mat3(q)) is q / |q| up to sign (to_mat3 4 + to_quat 3 eps, amplified at most
//    twice by Shepperd's pivot: <= 14), with w >= 0;
//  - slerp(q0, q1, t) of unit q0, q1: q0 exactly (==, so -0 == +0) at t = 0, the aligned q1 exactly at t = 1, unit
//    (2 eps plus the inputs' 3) for t in [-1, 2], never NaN; slerp_long: q0, q1 within 2 eps at
//    t = 0, 1 and unit within 2 + 3 eps; nlerp: unit (3 eps) for every t, normalize(q0) at t = 0;
//  - squad: q0 exactly at t = 0, the aligned q1 exactly at t = 1, unit within 3 + 3 eps;
//    squad_intermediate lies within pi/2 of q (dot(q, s) >= 1/sqrt(2), less rounding) with q's sign;
//  - NaN in gives NaN out (slerp, nlerp, squad);
//  - build_rotation_spline: the documented status (too_few_keys, not_finite, times_not_increasing,
//    zero_key, checked in this order) and `out` untouched on refusal; on ok / not_converged,
//    each segment's q0 is its key normalized (sign aligned, within 3 eps) and evaluate at a key time
//    returns that q0 exactly; samples are finite and unit.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <xform/interpolate.hpp>
#include <xform/rotation.hpp>
#include <xform/spline.hpp>

#include "fuzz_input.hpp"

namespace {

using fz::ld;

template <class T>
void conversions(fz::reader& in) {
    const bool wild = in.byte() % 4u == 0;
    const xform::quat<T> q = wild ? in.quat_any<T>() : in.quat_bounded<T>(-60, 60);
    const xform::quat<T> n = xform::normalize(q);
    const xform::mat3<T> m = xform::to_mat3(q);
    if (fz::any_nan(q)) {
        FZ_CHECK(fz::any_nan(n));
        FZ_CHECK(fz::any_nan_m(m));
        return;
    }
    if (!fz::finite_q(q)) return;  // infinite components: normalize gives NaN, to_mat3 undocumented
    const bool zero = q.x == T(0) && q.y == T(0) && q.z == T(0) && q.w == T(0);
    if (zero) {
        FZ_CHECK(fz::same_bits(n, xform::quat<T>()));
        FZ_CHECK(m == xform::mat3<T>::identity());
        return;
    }
    FZ_CHECK(fz::finite_q(n) && fz::all_finite_m(m));
    FZ_CHECK(fz::unit_error(n) <= 3);
    FZ_CHECK(fz::orthogonality_error(m) <= 12);
    FZ_CHECK(fz::det_lm3(fz::to_lm3(m)) > 0);
    FZ_CHECK(fz::same_bits(xform::to_mat3(-q), m));
    {
        const fz::lm3 ref = fz::quat_lm3(q);
        ld d = 0;
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) d = std::fmax(d, std::fabs(ref.m[c][k] - fz::L(m[c][k])));
        FZ_CHECK(d / fz::eps<T>() <= 4);
    }
    const xform::quat<T> back = xform::to_quat(m);
    FZ_CHECK(back.w >= T(0));
    {
        const ld nq = fz::norm_ld(q);
        const ld a[4] = {fz::L(q.x) / nq, fz::L(q.y) / nq, fz::L(q.z) / nq, fz::L(q.w) / nq};
        const ld b[4] = {fz::L(back.x), fz::L(back.y), fz::L(back.z), fz::L(back.w)};
        ld d1 = 0, d2 = 0;
        for (int k = 0; k < 4; ++k) {
            d1 = std::fmax(d1, std::fabs(a[k] - b[k]));
            d2 = std::fmax(d2, std::fabs(a[k] + b[k]));
        }
        FZ_CHECK(std::fmin(d1, d2) / fz::eps<T>() <= 14);
    }
    // inverse: q * inverse(q) == identity
    const xform::quat<T> inv = xform::inverse(q);
    // 1 / |q| must be in T's normal range for a finite, accurate inverse (beyond it: inf, or the
    // denormal range, where the rescaled path gives 0 for (max, max, 0, 0): see docs/fuzzing.md)
    const ld inv_norm = 1 / fz::norm_ld(q);
    if (inv_norm >= fz::L(std::numeric_limits<T>::max()) ||
        inv_norm < fz::L(std::numeric_limits<T>::min()) / fz::eps<T>())
        return;
    FZ_CHECK(fz::finite_q(inv));
    const xform::quat<T> one = xform::normalize(q) * xform::normalize(inv);
    FZ_CHECK(fz::quat_angle_between(one, xform::quat<T>()) / fz::eps<T>() <= 16);
}

template <class T>
T pick_t(fz::reader& in) {
    switch (in.byte() % 5u) {
        case 0:
            return T(0);
        case 1:
            return T(1);
        case 2:
            return in.uniform<T>(T(-1), T(2));
        default:
            return in.uniform<T>(T(0), T(1));
    }
}

template <class T>
xform::quat<T> near_or_any(fz::reader& in, const xform::quat<T>& q0) {
    switch (in.byte() % 6u) {
        case 0:
            return q0;
        case 1:
            return -q0;
        case 2: {  // a few ulps away
            xform::quat<T> q = q0;
            q.data()[in.index(4)] = std::nextafter(q.data()[in.index(4)], T(2));
            return xform::normalize(q);
        }
        case 3:
            return -xform::normalize(q0 + in.unit_quat<T>() * std::ldexp(T(1), in.range(-40, -1)));
        default:
            return in.unit_quat<T>();
    }
}

template <class T>
void interpolation(fz::reader& in) {
    const xform::quat<T> q0 = in.unit_quat<T>();
    const xform::quat<T> q1 = near_or_any(in, q0);
    const T t = pick_t<T>(in);
    const xform::quat<T> q1a = xform::dot(q0, q1) < T(0) ? -q1 : q1;

    const xform::quat<T> s = xform::slerp(q0, q1, t);
    FZ_CHECK(fz::finite_q(s));
    FZ_CHECK(fz::unit_error(s) <= 2 + 3);
    if (t == T(0)) FZ_CHECK(s == q0);
    if (t == T(1)) FZ_CHECK(s == q1a);

    const xform::quat<T> sl = xform::slerp_long(q0, q1, t);
    FZ_CHECK(fz::finite_q(sl));
    FZ_CHECK(fz::unit_error(sl) <= 2 + 3);
    if (t == T(0)) {
        const ld d = std::fmax(std::fmax(std::fabs(fz::L(sl.x) - fz::L(q0.x)), std::fabs(fz::L(sl.y) - fz::L(q0.y))),
                               std::fmax(std::fabs(fz::L(sl.z) - fz::L(q0.z)), std::fabs(fz::L(sl.w) - fz::L(q0.w))));
        FZ_CHECK(d / fz::eps<T>() <= 2);
    }
    if (t == T(1)) {
        const ld d = std::fmax(std::fmax(std::fabs(fz::L(sl.x) - fz::L(q1.x)), std::fabs(fz::L(sl.y) - fz::L(q1.y))),
                               std::fmax(std::fabs(fz::L(sl.z) - fz::L(q1.z)), std::fabs(fz::L(sl.w) - fz::L(q1.w))));
        FZ_CHECK(d / fz::eps<T>() <= 2);
    }

    // any t of moderate magnitude (at |t| near max the blend itself overflows)
    const T tn = in.byte() % 3u == 0 ? in.bounded<T>(-30, 30) : t;
    const xform::quat<T> nl = xform::nlerp(q0, q1, tn);
    FZ_CHECK(fz::finite_q(nl));
    FZ_CHECK(fz::unit_error(nl) <= 3);
    if (tn == T(0)) FZ_CHECK(nl == xform::normalize(q0));

    // squad with intermediates from two more keys
    const xform::quat<T> qp = near_or_any(in, q0);
    const xform::quat<T> qn = near_or_any(in, q1);
    const xform::quat<T> s0 = xform::squad_intermediate(qp, q0, q1);
    const xform::quat<T> s1 = xform::squad_intermediate(q0, q1, qn);
    FZ_CHECK(fz::finite_q(s0) && fz::finite_q(s1));
    FZ_CHECK(ld(xform::dot(q0, s0)) >= 1 / std::sqrt(2.0L) - 8 * fz::eps<T>());
    FZ_CHECK(ld(xform::dot(q1, s1)) >= 1 / std::sqrt(2.0L) - 8 * fz::eps<T>());
    const xform::quat<T> sq = xform::squad(q0, s0, s1, q1, t);
    FZ_CHECK(fz::finite_q(sq));
    if (t >= T(0) && t <= T(1)) FZ_CHECK(fz::unit_error(sq) <= 3 + 3);
    if (t == T(0)) FZ_CHECK(sq == q0);
    if (t == T(1)) FZ_CHECK(sq == q1a);

    // NaN in, NaN out
    xform::quat<T> bad = q1;
    bad.data()[in.index(4)] = std::numeric_limits<T>::quiet_NaN();
    FZ_CHECK(fz::any_nan(xform::slerp(q0, bad, t)));
    FZ_CHECK(fz::any_nan(xform::nlerp(q0, bad, t)));
    FZ_CHECK(fz::any_nan(xform::squad(q0, s0, s1, bad, t)));
}

template <class T>
void spline(fz::reader& in) {
    const std::size_t n = in.index(9);  // 0 .. 8 keys
    std::vector<T> times(n);
    std::vector<xform::quat<T>> keys(n);
    T t = in.uniform<T>(T(-100), T(100));
    bool nonfinite = false, not_increasing = false, zero_key = false;
    const int mode = in.byte() % 8u;
    for (std::size_t i = 0; i < n; ++i) {
        if (i > 0) t = t + in.uniform<T>(T(0.05), T(4));
        times[i] = t;
        keys[i] = i > 0 && in.byte() % 4u == 0 ? keys[i - 1] : in.quat_bounded<T>(-4, 4);
        if (keys[i].x == T(0) && keys[i].y == T(0) && keys[i].z == T(0) && keys[i].w == T(0))
            keys[i] = xform::quat<T>();
    }
    if (n > 0 && mode == 1) {  // a bad time or key component
        const std::size_t i = in.index(n);
        const T bad = in.boolean() ? std::numeric_limits<T>::quiet_NaN() : std::numeric_limits<T>::infinity();
        if (in.boolean())
            times[i] = bad;
        else
            keys[i].data()[in.index(4)] = bad;
        nonfinite = true;
    }
    if (n > 1 && mode == 2) {
        const std::size_t i = 1 + in.index(n - 1);
        times[i] = times[i - 1] - (in.boolean() ? T(0) : T(1));
        not_increasing = true;
    }
    if (n > 0 && mode == 3) {
        keys[in.index(n)] = xform::quat<T>::zero();
        zero_key = true;
    }
    // what the contract checks: any times[i + 1] <= times[i]
    if (!nonfinite && n > 1)
        for (std::size_t i = 0; i + 1 < n; ++i) not_increasing = not_increasing || !(times[i + 1] > times[i]);

    std::vector<xform::rotation_spline_segment<T>> out(n > 1 ? n - 1 : 1);
    std::vector<xform::rotation_spline_scratch<T>> scratch(n > 0 ? n : 1);
    std::vector<unsigned char> sentinel(out.size() * sizeof(out[0]), 0xA5);
    std::memcpy(out.data(), sentinel.data(), sentinel.size());
    const xform::spline_status st =
        xform::build_rotation_spline(times.data(), keys.data(), n, out.data(), scratch.data());
    const bool refused = st != xform::spline_status::ok && st != xform::spline_status::not_converged;
    if (n < 2) {
        FZ_CHECK(st == xform::spline_status::too_few_keys);
    } else if (nonfinite) {
        FZ_CHECK(st == xform::spline_status::not_finite);
    } else if (not_increasing) {
        FZ_CHECK(st == xform::spline_status::times_not_increasing);
    } else if (zero_key) {
        FZ_CHECK(st == xform::spline_status::zero_key);
    } else {
        FZ_CHECK(!refused);
    }
    if (refused) {
        FZ_CHECK(std::memcmp(out.data(), sentinel.data(), sentinel.size()) == 0);
        return;
    }
    const std::size_t count = n - 1;
    for (std::size_t i = 0; i < count; ++i) {
        const xform::rotation_spline_segment<T>& seg = out[i];
        FZ_CHECK(seg.t0 == times[i] && seg.t1 == times[i + 1]);
        FZ_CHECK(fz::unit_error(seg.q0) <= 3);
        FZ_CHECK(fz::quat_distance_up_to_sign(seg.q0, xform::normalize(keys[i])) / fz::eps<T>() <= 3);
        const xform::rotation_spline_sample<T> at_key = xform::evaluate(out.data(), count, times[i]);
        FZ_CHECK(at_key.rotation == seg.q0);  // exactly (==: -0 == +0)
        const T tm = seg.t0 + (seg.t1 - seg.t0) * in.uniform<T>(T(0), T(1));
        const xform::rotation_spline_sample<T> mid = xform::evaluate(out.data(), count, tm);
        FZ_CHECK(fz::finite_q(mid.rotation) && fz::finite_v(mid.angular_velocity) &&
                 fz::finite_v(mid.angular_acceleration));
        FZ_CHECK(fz::unit_error(mid.rotation) <= 4);
    }
    FZ_CHECK(fz::any_nan(xform::evaluate(out.data(), count, std::numeric_limits<T>::quiet_NaN()).rotation));
}

template <class T>
void run(fz::reader& in) {
    switch (in.byte() % 3u) {
        case 0:
            conversions<T>(in);
            break;
        case 1:
            interpolation<T>(in);
            break;
        default:
            spline<T>(in);
            break;
    }
}

}  // namespace

FZ_FLOAT_AND_DOUBLE_ENTRY_POINT
