// Fuzz harness: the rotation between two vectors (frame.hpp rotation_between,
// mat3_rotation_between) and the swing-twist decomposition (swing_twist.hpp).
//
// Invariants (the doc comments' demanded bounds, eps of T):
//  - rotation_between(a, b): NaN or an infinite component gives NaN in every component; a or b
//    zero gives the identity; otherwise w >= 0, |1 - |q|| <= 2 eps and q maps a_hat within
//    4 eps of b_hat; exactly antiparallel a, b (b = -2^k a) give w == 0 and an axis perpendicular
//    to a (with the documented axes for a along a coordinate axis); exactly parallel (b = 2^k a)
//    give the identity; scale-free bit for bit for powers of two away from under- and overflow;
//  - mat3_rotation_between: orthogonality <= 3 eps (demanded), det > 0, maps a_hat within
//    4 eps of b_hat (2.9 measured);
//  - swing_twist_decomposition(q, n): swing * twist == q within 8 eps of |q|; the twist is unit
//    (3 eps), canonical (w >= 0) and about n (its vector part parallel to n); swing.v . n is zero
//    to rounding; -q gives (-swing, twist) (twist bit for bit, swing
//    up to the sign of zeros); v . n == 0 exactly gives {q, identity};
//    NaN or inf in q or n gives NaN in every component of both;
//  - twist_angle(q, n) is in [-pi, pi], the same for q and -q bit for bit, and the angle of the
//    twist about n (within 12 eps: the twist's components are within 3 eps each).
#include <cstddef>
#include <cstdint>

#include <xform/frame.hpp>
#include <xform/angle.hpp>
#include <xform/swing_twist.hpp>

#include "fuzz_input.hpp"

namespace {

using fz::L;
using fz::ld;

// Components within 2^+-E: the quaternion's squared norm, of order (|a| |b|)^4 after the scalings by
// 2^+-4 below, then stays far from under- and overflow (a normalize on its rescaled path rounds
// differently), which is what "no under- or overflow is near" asks.
template <class T>
constexpr int mid_exponent() {
    return sizeof(T) == 4 ? 6 : 100;
}
template <class T>
bool mid_range(const xform::vec3<T>& v) {
    for (int k = 0; k < 3; ++k) {
        const T a = std::fabs(v[k]);
        if (a != T(0) && (a < std::ldexp(T(1), -mid_exponent<T>()) || a > std::ldexp(T(1), mid_exponent<T>())))
            return false;
    }
    return true;
}

template <class T>
xform::vec3<T> pick_vector(fz::reader& in) {
    switch (in.byte() % 4u) {
        case 0:
            return in.vec3_any<T>();
        case 1: {  // mid-range magnitudes (scale-freedom holds bit for bit there)
            const int e = mid_exponent<T>() - 1;
            const T x = in.boolean() ? T(0) : in.magnitude<T>(-e, e);
            const T y = in.boolean() ? T(0) : in.magnitude<T>(-e, e);
            const T z = in.boolean() ? T(0) : in.magnitude<T>(-e, e);
            return {x, y, z};
        }
        default:
            return in.vec3_bounded<T>(std::numeric_limits<T>::min_exponent - 20,
                                      std::numeric_limits<T>::max_exponent - 2);
    }
}

template <class T>
ld image_error(const xform::quat<T>& q, const xform::vec3<T>& a, const xform::vec3<T>& b) {
    // |R(q) a_hat - b_hat| in long double, R from the rounded q (normalized)
    const fz::lm3 r = fz::quat_lm3(q);
    const ld na = fz::length_ld(a), nb = fz::length_ld(b);
    const ld av[3] = {L(a.x) / na, L(a.y) / na, L(a.z) / na}, bv[3] = {L(b.x) / nb, L(b.y) / nb, L(b.z) / nb};
    ld e = 0;
    for (int i = 0; i < 3; ++i) {
        ld s = 0;
        for (int k = 0; k < 3; ++k) s += r.at(i, k) * av[k];
        e = std::fmax(e, std::fabs(s - bv[i]));
    }
    return e;
}

template <class T>
void between(fz::reader& in) {
    const xform::vec3<T> a = pick_vector<T>(in);
    xform::vec3<T> b;
    const int mode = in.byte() % 4u;
    const T k = std::ldexp(T(1), in.range(-8, 8));
    if (mode == 0)
        b = a * k;  // parallel (exactly, when no under- or overflow)
    else if (mode == 1)
        b = a * -k;  // antiparallel
    else
        b = pick_vector<T>(in);
    const xform::quat<T> q = xform::rotation_between(a, b);
    if (!fz::finite_v(a) || !fz::finite_v(b)) {
        FZ_CHECK(fz::all_nan(q));
        return;
    }
    const bool a_zero = a.x == T(0) && a.y == T(0) && a.z == T(0);
    const bool b_zero = b.x == T(0) && b.y == T(0) && b.z == T(0);
    if (a_zero || b_zero) {
        FZ_CHECK(fz::same_bits(q, xform::quat<T>()));
        return;
    }
    FZ_CHECK(fz::finite_q(q));
    FZ_CHECK(q.w >= T(0));
    FZ_CHECK(fz::unit_error(q) <= 2);
    FZ_CHECK(image_error(q, a, b) / fz::eps<T>() <= 4);

    const bool exact_multiple = (mode == 0 || mode == 1) && fz::finite_v(b) && b.x == a.x * (mode == 0 ? k : -k) &&
                                (b.x / (mode == 0 ? k : -k)) == a.x && (b.y / (mode == 0 ? k : -k)) == a.y &&
                                (b.z / (mode == 0 ? k : -k)) == a.z;
    if (exact_multiple && mode == 0) FZ_CHECK(fz::same_bits(q, xform::quat<T>()));
    if (exact_multiple && mode == 1) {
        FZ_CHECK(q.w == T(0));
        const ld d = L(q.x) * L(a.x) + L(q.y) * L(a.y) + L(q.z) * L(a.z);
        FZ_CHECK(std::fabs(d) / fz::length_ld(a) / fz::eps<T>() <= 4);
        if (a.y == T(0) && a.z == T(0)) FZ_CHECK(fz::same_bits(q, xform::quat<T>::from_xyzw(0, 1, 0, 0)));
        if (a.x == T(0) && a.z == T(0)) FZ_CHECK(fz::same_bits(q, xform::quat<T>::from_xyzw(1, 0, 0, 0)));
        if (a.x == T(0) && a.y == T(0)) FZ_CHECK(fz::same_bits(q, xform::quat<T>::from_xyzw(1, 0, 0, 0)));
    }
    if (mid_range(a) && mid_range(b)) {
        const T ka = std::ldexp(T(1), in.range(-4, 4)), kb = std::ldexp(T(1), in.range(-4, 4));
        const xform::quat<T> qs = xform::rotation_between(a * ka, b * kb);
        FZ_LOG("a %.9g %.9g %.9g b %.9g %.9g %.9g ka %g kb %g\nq %.9g %.9g %.9g %.9g\nqs %.9g %.9g %.9g %.9g\n",
               double(a.x), double(a.y), double(a.z), double(b.x), double(b.y), double(b.z), double(ka), double(kb),
               double(q.x), double(q.y), double(q.z), double(q.w), double(qs.x), double(qs.y), double(qs.z),
               double(qs.w));
        FZ_CHECK(fz::same_bits(qs, q));
    }
    const xform::mat3<T> m = xform::mat3_rotation_between(a, b);
    FZ_CHECK(fz::all_finite_m(m));
    FZ_CHECK(fz::orthogonality_error(m) <= 3);
    FZ_CHECK(fz::det_lm3(fz::to_lm3(m)) > 0);
    {
        const ld na = fz::length_ld(a), nb = fz::length_ld(b);
        ld e = 0;
        for (int i = 0; i < 3; ++i) {
            ld s = 0;
            for (int c = 0; c < 3; ++c) s += L(m[c][i]) * (L(a[c]) / na);
            e = std::fmax(e, std::fabs(s - L(b[i]) / nb));
        }
        FZ_CHECK(e / fz::eps<T>() <= 4);
    }
}

template <class T>
void swing_twist(fz::reader& in) {
    const bool wild = in.byte() % 5u == 0;
    xform::quat<T> q = wild ? in.quat_any<T>() : in.quat_bounded<T>(-30, 30);
    xform::vec3<T> n;
    switch (in.byte() % 4u) {
        case 0:
            n = xform::vec3<T>::unit_x();
            break;
        case 1:
            n = -xform::vec3<T>::unit_z();
            break;
        default:
            n = xform::normalize(in.vec3_bounded<T>(-10, 10));
            break;
    }
    if (in.byte() % 8u == 0) n.data()[in.index(3)] = in.any<T>();  // maybe NaN / inf in the axis
    if (in.byte() % 6u == 0) {  // v . n == 0 exactly: a vector part perpendicular to a coordinate axis
        n = xform::vec3<T>::unit_y();
        q.y = T(0);
    }
    const xform::swing_twist<T> st = xform::swing_twist_decomposition(q, n);
    FZ_LOG("st q %.9g %.9g %.9g %.9g n %.9g %.9g %.9g\nswing %.9g %.9g %.9g %.9g twist %.9g %.9g %.9g %.9g\n",
           double(q.x), double(q.y), double(q.z), double(q.w), double(n.x), double(n.y), double(n.z),
           double(st.swing.x), double(st.swing.y), double(st.swing.z), double(st.swing.w), double(st.twist.x),
           double(st.twist.y), double(st.twist.z), double(st.twist.w));
    if (!fz::finite_q(q) || !fz::finite_v(n)) {
        FZ_CHECK(fz::all_nan(st.swing) && fz::all_nan(st.twist));
        FZ_CHECK(fz::is_nan(xform::twist_angle(q, n)));
        return;
    }
    const ld nn = fz::length_ld(n);
    if (std::fabs(nn - 1) > 4 * fz::eps<T>()) return;                       // unit_axis must be unit
    if (fz::norm_ld(q) > fz::L(std::numeric_limits<T>::max()) / 4) return;  // |swing| = |q| (beyond: legitimately inf)
    FZ_CHECK(fz::finite_q(st.swing) && fz::finite_q(st.twist));
    // -q gives (-swing, twist), bit for bit
    const xform::swing_twist<T> sn = xform::swing_twist_decomposition(-q, n);
    FZ_LOG(
        "q %.17g %.17g %.17g %.17g n %.17g %.17g %.17g\nswing %.17g %.17g %.17g %.17g\n-q swing %.17g %.17g %.17g "
        "%.17g\n",
        double(q.x), double(q.y), double(q.z), double(q.w), double(n.x), double(n.y), double(n.z), double(st.swing.x),
        double(st.swing.y), double(st.swing.z), double(st.swing.w), double(sn.swing.x), double(sn.swing.y),
        double(sn.swing.z), double(sn.swing.w));
    FZ_CHECK(fz::same_bits(sn.twist, st.twist));
    // "bit for bit" up to the sign of zero components: q = (1, 0, 0, 0) about x gives swing (0, 0, 0, 1)
    // and, for -q, (0, 0, 0, -1) rather than (-0, -0, -0, -1)
    FZ_CHECK(sn.swing == -st.swing);
    const T ta = xform::twist_angle(q, n);
    FZ_CHECK(fz::same_bits(ta, xform::twist_angle(-q, n)));
    FZ_CHECK(std::fabs(L(ta)) <= L(xform::pi_v<T>));

    const ld vn = L(q.x) * L(n.x) + L(q.y) * L(n.y) + L(q.z) * L(n.z);
    const xform::vec3<T> v = q.vec();
    if (xform::dot(v, n) == T(0) && vn == 0) {
        FZ_CHECK(fz::same_bits(st.twist, xform::quat<T>()));
        FZ_CHECK(fz::same_bits(st.swing, q));
    }
    const ld nq = fz::norm_ld(q);
    if (nq == 0) return;
    // a q of subnormal magnitude: v . n underflows (the doc's "absent under- and overflow")
    if (nq < fz::L(std::numeric_limits<T>::min()) / fz::eps<T>()) return;
    // the bounds hold for a unit axis; a rounded one (|n| = 1 +- 4 eps) adds its deviation
    const ld axis_dev = std::fabs(nn - 1) / fz::eps<T>();
    FZ_CHECK(fz::unit_error(st.twist) <= 3 + axis_dev);
    FZ_CHECK(st.twist.w >= T(0));
    // twist about n: its vector part parallel to n
    {
        const ld cx = L(st.twist.y) * L(n.z) - L(st.twist.z) * L(n.y);
        const ld cy = L(st.twist.z) * L(n.x) - L(st.twist.x) * L(n.z);
        const ld cz = L(st.twist.x) * L(n.y) - L(st.twist.y) * L(n.x);
        FZ_CHECK(std::sqrt(cx * cx + cy * cy + cz * cz) / fz::eps<T>() <= 4);
    }
    // swing.v . n == 0 to rounding, relative to |swing|
    {
        const ld sdot = L(st.swing.x) * L(n.x) + L(st.swing.y) * L(n.y) + L(st.swing.z) * L(n.z);
        FZ_LOG("swing . n = %Lg eps of |swing|, |n| - 1 = %Lg eps\n",
               std::fabs(sdot) / (fz::norm_ld(st.swing) * fz::eps<T>()), (nn - 1) / fz::eps<T>());
        FZ_CHECK(std::fabs(sdot) / (fz::norm_ld(st.swing) * fz::eps<T>()) <= 4 + axis_dev);
    }
    // swing * twist == q
    {
        const xform::quat<T> p = st.swing * st.twist;
        const ld d = std::fmax(std::fmax(std::fabs(L(p.x) - L(q.x)), std::fabs(L(p.y) - L(q.y))),
                               std::fmax(std::fabs(L(p.z) - L(q.z)), std::fabs(L(p.w) - L(q.w))));
        FZ_CHECK(d / (nq * fz::eps<T>()) <= 8 + axis_dev);
    }
    // the twist angle is the twist's angle about n (unless the singular case, where both are 0 / identity)
    {
        const ld s = L(st.twist.x) * L(n.x) + L(st.twist.y) * L(n.y) + L(st.twist.z) * L(n.z);
        const ld ang = 2 * std::atan2(s, L(st.twist.w));
        ld diff = std::fabs(ang - L(ta));
        diff = std::fmin(diff, std::fabs(diff - 2 * 3.14159265358979323846264338327950288L));
        FZ_LOG("twist angle %.17g from twist %.20Lg diff %Lg eps\n", double(ta), ang, diff / fz::eps<T>());
        // the twist's components are within 3 eps (its unit bound), which moves its angle by up to
        // 2 sqrt(2) 3 eps: 8.5, and 12 with the rounding of twist_angle's own atan2
        FZ_CHECK(diff / fz::eps<T>() <= 12 + 2 * axis_dev);
    }
}

template <class T>
void run(fz::reader& in) {
    if (in.boolean())
        between<T>(in);
    else
        swing_twist<T>(in);
}

}  // namespace

FZ_FLOAT_AND_DOUBLE_ENTRY_POINT
