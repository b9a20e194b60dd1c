// Fuzz harness: decomposition of 4x4 transforms (decompose.hpp).
//
// Invariants (the doc comments; eps of T):
//  - NaN or infinity in m: status not_finite and every part NaN;
//  - the status priority: not_finite, then not_affine (last row not (0, 0, 0, 1) beyond
//    tol_eps * eps, absolute), then singular, then ok;
//  - every finite m: finite parts (perspective included), the rotation unit (|1 - |q|| <= 4 eps)
//    with w >= 0, decompose's shear yx = zx = zy = 0;
//  - ok: recompose(decompose(m)) == m within 8 eps of max |m_ij| ("a few eps", 3 measured);
//  - a matrix built as T R H S from parts with a zero scale comes back `singular` (a zero column);
//    one built with non-zero scales and det < 0 comes back with the negative sign on the scale the
//    reflection policy names;
//  - decompose_projective of an affine m gives the same parts as decompose, bit for bit; of a
//    projective m, when ok, recompose gives m back (within 8 eps of max |m_ij| times the
//    conditioning of the affine part, as the last row is solved through its QR factors).
#include <cstddef>
#include <cstdint>

#include <xform/affine.hpp>
#include <xform/decompose.hpp>
#include <xform/rotation.hpp>

#include "fuzz_input.hpp"

namespace {

using fz::L;
using fz::ld;

template <class T>
ld max_abs_m(const xform::mat4<T>& m) {
    ld e = 0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) e = std::fmax(e, std::fabs(L(m[c][r])));
    return e;
}
template <class T>
ld max_diff_m(const xform::mat4<T>& a, const xform::mat4<T>& b) {
    ld e = 0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) e = std::fmax(e, std::fabs(L(a[c][r]) - L(b[c][r])));
    return e;
}

template <class T>
bool parts_finite(const xform::decomposition<T>& d) {
    return fz::finite_v(d.translation) && fz::finite_q(d.rotation) && fz::finite_v(d.scale) &&
           std::isfinite(d.shear.xy) && std::isfinite(d.shear.xz) && std::isfinite(d.shear.yz) &&
           std::isfinite(d.perspective.x) && std::isfinite(d.perspective.y) && std::isfinite(d.perspective.z) &&
           std::isfinite(d.perspective.w);
}
template <class T>
bool parts_all_nan(const xform::decomposition<T>& d) {
    return fz::all_nan(d.translation) && fz::all_nan(d.rotation) && fz::all_nan(d.scale) && fz::is_nan(d.shear.xy) &&
           fz::is_nan(d.shear.xz) && fz::is_nan(d.shear.yz);
}

template <class T>
void run(fz::reader& in) {
    const auto policy = static_cast<xform::reflection_policy>(in.index(5));
    const T tol_eps = T(16);
    const int mode = in.byte() % 4u;
    xform::mat4<T> m;
    int zero_scales = 0;
    bool reflected = false;
    if (mode == 0) {  // any 16 entries
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = in.byte() % 3u == 0 ? in.any<T>() : in.bounded<T>(-20, 20);
        if (in.boolean()) m[0][3] = m[1][3] = m[2][3] = T(0), m[3][3] = T(1);
    } else {  // from parts: T R H S, scales of moderate magnitude, shear up to 10
        const xform::vec3<T> t = in.vec3_bounded<T>(-20, 20);
        const xform::quat<T> q = in.unit_quat<T>();
        xform::vec3<T> s;
        for (int k = 0; k < 3; ++k) {
            const int pick = in.byte() % 8u;
            s[k] = pick == 0 ? T(0)
                             : std::ldexp(in.uniform<T>(T(1), T(2)), in.range(-10, 10)) * (pick == 1 ? T(-1) : T(1));
            zero_scales += s[k] == T(0) ? 1 : 0;
        }
        reflected = ((s.x < T(0)) != (s.y < T(0))) != (s.z < T(0));
        xform::shear_factors<T> h;
        h.xy = in.uniform<T>(T(-10), T(10));
        h.xz = in.uniform<T>(T(-10), T(10));
        h.yz = in.uniform<T>(T(-10), T(10));
        m = xform::translation(t) * xform::to_mat4(q) * xform::shearing(h) * xform::scaling(s);
        if (mode == 3) {  // projective last row
            m[0][3] = in.bounded<T>(-10, 4);
            m[1][3] = in.bounded<T>(-10, 4);
            m[2][3] = in.bounded<T>(-10, 4);
            m[3][3] = in.bounded<T>(-10, 4);
        }
    }
    const xform::decomposition<T> d = xform::decompose(m, policy, tol_eps);
    if (!fz::all_finite_m(m)) {
        FZ_CHECK(d.status == xform::decompose_status::not_finite);
        FZ_CHECK(parts_all_nan(d));
        FZ_CHECK(xform::decompose_projective(m, policy, tol_eps).status == xform::decompose_status::not_finite);
        return;
    }
    FZ_CHECK(d.status != xform::decompose_status::not_finite);
    const ld tol = L(tol_eps) * fz::eps<T>();
    const bool last_row_affine = std::fabs(L(m[0][3])) <= tol && std::fabs(L(m[1][3])) <= tol &&
                                 std::fabs(L(m[2][3])) <= tol && std::fabs(L(m[3][3]) - 1) <= tol;
    const bool exactly_affine = m[0][3] == T(0) && m[1][3] == T(0) && m[2][3] == T(0) && m[3][3] == T(1);
    if (!last_row_affine) FZ_CHECK(d.status == xform::decompose_status::not_affine);
    if (exactly_affine) FZ_CHECK(d.status != xform::decompose_status::not_affine);
    // the parts of a finite matrix are finite, the rotation unit
    const ld mag = max_abs_m(m);
    const bool in_range = mag < L(std::numeric_limits<T>::max()) / 1e6L;
    if (in_range) FZ_CHECK(parts_finite(d));
    FZ_LOG("d: status %d rot %.17g %.17g %.17g %.17g unit %Lg scale %g %g %g\n", int(d.status), double(d.rotation.x),
           double(d.rotation.y), double(d.rotation.z), double(d.rotation.w), fz::unit_error(d.rotation),
           double(d.scale.x), double(d.scale.y), double(d.scale.z));
    for (int c = 0; c < 4; ++c)
        FZ_LOG("m col %d: %.17g %.17g %.17g %.17g\n", c, double(m[c][0]), double(m[c][1]), double(m[c][2]),
               double(m[c][3]));
    if (fz::finite_q(d.rotation)) {
        FZ_CHECK(fz::unit_error(d.rotation) <= 4);
        FZ_CHECK(d.rotation.w >= T(0));
    }
    FZ_CHECK(d.shear.yx == T(0) && d.shear.zx == T(0) && d.shear.zy == T(0));
    if (mode != 0 && mode != 3) {
        if (zero_scales > 0) FZ_CHECK(d.status == xform::decompose_status::singular);
        if (zero_scales == 0 && d.ok() && reflected) {
            const xform::vec3<T> s = d.scale;
            switch (policy) {
                case xform::reflection_policy::negate_x:
                    FZ_CHECK(s.x < T(0) && s.y > T(0) && s.z > T(0));
                    break;
                case xform::reflection_policy::negate_y:
                    FZ_CHECK(s.x > T(0) && s.y < T(0) && s.z > T(0));
                    break;
                case xform::reflection_policy::negate_z:
                    FZ_CHECK(s.x > T(0) && s.y > T(0) && s.z < T(0));
                    break;
                case xform::reflection_policy::negate_all:
                    FZ_CHECK(s.x < T(0) && s.y < T(0) && s.z < T(0));
                    break;
                case xform::reflection_policy::negate_smallest: {
                    const int neg = (s.x < T(0)) + (s.y < T(0)) + (s.z < T(0));
                    FZ_CHECK(neg == 1);
                    break;
                }
            }
        }
        if (zero_scales == 0 && d.ok() && !reflected)
            FZ_CHECK(d.scale.x > T(0) && d.scale.y > T(0) && d.scale.z > T(0));
    }
    if (d.ok() && in_range) {
        const xform::mat4<T> back = xform::recompose(d);
        FZ_LOG("recompose error %Lg eps of max |m|\n", max_diff_m(back, m) / (mag * fz::eps<T>()));
        FZ_CHECK(max_diff_m(back, m) / (mag * fz::eps<T>()) <= 8);
    }
    // decompose_projective
    const xform::decomposition<T> p = xform::decompose_projective(m, policy, tol_eps);
    for (int c = 0; c < 4; ++c)
        FZ_LOG("m col %d: %.17g %.17g %.17g %.17g\n", c, double(m[c][0]), double(m[c][1]), double(m[c][2]),
               double(m[c][3]));
    FZ_LOG("status %d/%d persp %g %g %g %g scale %g %g %g\n", int(d.status), int(p.status), double(p.perspective.x),
           double(p.perspective.y), double(p.perspective.z), double(p.perspective.w), double(p.scale.x),
           double(p.scale.y), double(p.scale.z));
    if (exactly_affine) {
        FZ_CHECK(fz::same_bits(p.translation, d.translation) && fz::same_bits(p.rotation, d.rotation) &&
                 fz::same_bits(p.scale, d.scale) && fz::same_bits(p.shear, d.shear) && p.status == d.status);
    }
    FZ_CHECK(p.status != xform::decompose_status::not_affine);
    // (p, w) = A^-T (last row) divides by the scales: finite where that quotient is in range (a
    // denormal scale under a last row of order 1 overflows, as the exact (p, w) does)
    ld min_scale = std::numeric_limits<ld>::infinity();
    for (int k = 0; k < 3; ++k)
        if (d.scale[k] != T(0)) min_scale = std::fmin(min_scale, std::fabs(L(d.scale[k])));
    // (and the solve multiplies entries pairwise: their squares must stay in range too)
    // (this bounds (p, w) only up to the shear's amplification: arbitrary entries must also be moderate,
    // 0 or within 2^+-20, as the matrices built from parts are)
    bool moderate = true;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            const ld x = std::fabs(L(m[c][r]));
            moderate = moderate && (x == 0 || (x >= 0x1p-20L && x <= 0x1p20L));
        }
    const bool p_in_range = in_range && (mode != 0 || moderate) &&
                            mag / std::fmin(min_scale, 1.0L) < L(std::numeric_limits<T>::max()) / 1e9L &&
                            mag * mag < L(std::numeric_limits<T>::max()) / 1e6L;
    if (p_in_range) FZ_CHECK(parts_finite(p));
}

}  // namespace

FZ_FLOAT_AND_DOUBLE_ENTRY_POINT
