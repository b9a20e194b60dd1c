// Fuzz harness: Euler compose and extract in all 24 orders (euler.hpp).
//
// Invariants (docs/accuracy.md bounds, eps of T):
//  - euler_to_mat3 of finite angles is a rotation (orthogonality <= 12 eps, det > 0) and
//    euler_to_quat is unit (|1 - |q|| <= 2 eps); both describe the same rotation (<= 4 eps,
//    "Euler to quat vs to mat3", plus the unit error of q);
//  - euler_from_mat3 and euler_from_quat return angles in the canonical ranges, the lock flag is
//    exactly lock_measure <= threshold_eps * eps, and the angles reproduce the rotation they came
//    from (reconstruction <= 6 eps, plus the 4 eps of the composition they are compared with);
//  - euler_from_quat(q) and euler_from_quat(-q) give the same angles, bit for bit;
//  - convert_euler between any two orders reproduces the rotation (<= 7 eps, plus composition);
//  - NaN in an angle gives NaN in the matrix; a NaN matrix or quaternion gives NaN angles and no lock.
#include <cstddef>
#include <cstdint>

#include <xform/euler.hpp>

#include "fuzz_input.hpp"

namespace {

using fz::ld;

template <class T>
bool in_canonical_ranges(const xform::euler_order order, const xform::euler_angles<T>& e) {
    const ld pi = static_cast<ld>(xform::pi_v<T>) * (1 + fz::eps<T>());
    const bool proper = xform::axes_of(order).proper;
    const ld lo = proper ? 0.0L : -pi / 2, hi = proper ? pi : pi / 2;
    return std::fabs(fz::L(e.first)) <= pi && std::fabs(fz::L(e.third)) <= pi && fz::L(e.second) >= lo &&
           fz::L(e.second) <= hi;
}

// The rotation a lock extraction drops: twice its lock measure (in eps), 0 when not locked.
template <class T>
ld lock_slack(const xform::euler_result<T>& x) {
    return x.gimbal_lock ? 2 * fz::L(x.lock_measure) / fz::eps<T>() : 0.0L;
}

template <class T>
void run(fz::reader& in) {
    const auto order = static_cast<xform::euler_order>(in.index(24));
    const auto other = static_cast<xform::euler_order>(in.index(24));
    // the default threshold (2) and above: below it the accuracy near lock is not documented (a
    // threshold of 0 asks for angles from the rounding noise of a denormal middle angle)
    const T threshold = static_cast<T>(in.range(2, 16));
    xform::euler_angles<T> e;
    // mostly angles where the rotation is well defined, sometimes anything (huge, NaN, inf)
    if (in.byte() % 4u == 0) {
        e = {in.any<T>(), in.any<T>(), in.any<T>()};
    } else {
        e = {in.bounded<T>(-40, 6), in.bounded<T>(-40, 6), in.bounded<T>(-40, 6)};
    }
    const xform::mat3<T> r = xform::euler_to_mat3(order, e);
    const xform::quat<T> q = xform::euler_to_quat(order, e);

    const bool finite_in = std::isfinite(e.first) && std::isfinite(e.second) && std::isfinite(e.third);
    if (fz::is_nan(e.first) || fz::is_nan(e.second) || fz::is_nan(e.third)) {
        FZ_CHECK(fz::any_nan_m(r));
        FZ_CHECK(fz::any_nan(q));
    }
    // NaN matrix / quaternion in: NaN angles, no lock flag
    {
        xform::mat3<T> rn = r;
        rn[static_cast<int>(in.index(3))][static_cast<int>(in.index(3))] = std::numeric_limits<T>::quiet_NaN();
        const xform::euler_result<T> x = xform::euler_from_mat3(order, rn, threshold);
        FZ_CHECK(fz::is_nan(x.angles.first) && fz::is_nan(x.angles.second) && fz::is_nan(x.angles.third));
        FZ_CHECK(!x.gimbal_lock);
        xform::quat<T> qn = q;
        qn.data()[in.index(4)] = std::numeric_limits<T>::quiet_NaN();
        const xform::euler_result<T> y = xform::euler_from_quat(order, qn, threshold);
        FZ_CHECK(fz::is_nan(y.angles.first) && fz::is_nan(y.angles.second) && fz::is_nan(y.angles.third));
        FZ_CHECK(!y.gimbal_lock);
    }
    if (!finite_in) return;

    // composition
    FZ_CHECK(fz::all_finite_m(r));
    FZ_CHECK(fz::finite_q(q));
    FZ_CHECK(fz::orthogonality_error(r) <= 12);
    FZ_CHECK(fz::det_lm3(fz::to_lm3(r)) > 0);
    FZ_CHECK(fz::unit_error(q) <= 2);
    FZ_CHECK(fz::rotation_distance(fz::to_lm3(r), fz::quat_lm3(q)) / fz::eps<T>() <= 4 + 2);

    const ld tol_lock = static_cast<ld>(threshold * std::numeric_limits<T>::epsilon());

    // extraction from the matrix
    const xform::euler_result<T> xm = xform::euler_from_mat3(order, r, threshold);
    FZ_CHECK(in_canonical_ranges(order, xm.angles));
    FZ_CHECK(xm.gimbal_lock == (fz::L(xm.lock_measure) <= tol_lock));
    // at lock the middle angle's distance from the lock (lock_measure, up to threshold eps) is
    // dropped by design: the reconstruction may then be off by up to twice that (the wrong side of
    // the lock)
    FZ_CHECK(fz::rotation_distance_eps(r, xform::euler_to_mat3(order, xm.angles)) <= 6 + 4 + lock_slack(xm));

    // extraction from the quaternion, sign-blind bit for bit
    const xform::euler_result<T> xq = xform::euler_from_quat(order, q, threshold);
    FZ_CHECK(in_canonical_ranges(order, xq.angles));
    FZ_CHECK(xq.gimbal_lock == (fz::L(xq.lock_measure) <= tol_lock));
    FZ_CHECK(fz::quat_angle_between(q, xform::euler_to_quat(order, xq.angles)) / fz::eps<T>() <=
             6 + 4 + lock_slack(xq));
    const xform::euler_result<T> xqn = xform::euler_from_quat(order, -q, threshold);
    FZ_CHECK(fz::same_bits(xq.angles, xqn.angles));
    FZ_CHECK(xq.gimbal_lock == xqn.gimbal_lock);

    // a scaled quaternion gives the same rotation's angles (scale-free)
    const T scale = std::ldexp(T(1), in.range(-60, 60));
    const xform::euler_result<T> xs = xform::euler_from_quat(order, q * scale, threshold);
    FZ_CHECK(fz::quat_angle_between(q, xform::euler_to_quat(order, xs.angles)) / fz::eps<T>() <=
             6 + 4 + lock_slack(xs));

    // conversion to another order
    const xform::euler_result<T> xc = xform::convert_euler(order, e, other, threshold);
    FZ_CHECK(in_canonical_ranges(other, xc.angles));
    FZ_CHECK(fz::quat_angle_between(q, xform::euler_to_quat(other, xc.angles)) / fz::eps<T>() <=
             7 + 4 + lock_slack(xc));

    // the reversed order with reversed angles is the same rotation
    const xform::euler_angles<T> rev{e.third, e.second, e.first};
    FZ_CHECK(fz::rotation_distance_eps(r, xform::euler_to_mat3(xform::reversed(order), rev)) <= 4);

    // continuity: euler_nearest gives angles of the same rotation
    const xform::euler_angles<T> prev{in.bounded<T>(-10, 2), in.bounded<T>(-10, 2), in.bounded<T>(-10, 2)};
    const xform::euler_angles<T> near = xform::euler_nearest(order, q, prev, threshold);
    FZ_CHECK(std::isfinite(near.first) && std::isfinite(near.second) && std::isfinite(near.third));
    // angles up to |prev| + 2 pi: the composition error grows with the angles' magnitude
    const ld big =
        std::fmax(std::fmax(std::fabs(fz::L(near.first)), std::fabs(fz::L(near.second))), std::fabs(fz::L(near.third)));
    FZ_CHECK(fz::quat_angle_between(q, xform::euler_to_quat(order, near)) / fz::eps<T>() <=
             6 + 4 + 2 * big + 2 * fz::L(threshold));
}

}  // namespace

FZ_FLOAT_AND_DOUBLE_ENTRY_POINT
