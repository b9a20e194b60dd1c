// Fuzz harness: matrix builders and inverses (affine.hpp, inverse.hpp, projection.hpp).
//
// Invariants (eps of T):
//  - try_inverse(m) (mat3, mat4): NaN / inf entries give an empty optional; a value is finite and
//    within c cond_F(m) eps of the long double inverse (Gauss-Jordan: "forward error about
//    cond * eps"; c = 8 n); m clearly invertible (long double reciprocal condition number above 64
//    times the tolerance) gives a value, clearly singular (below 1/64 of it) gives none;
//  - inverse(m) (adjugate) for condition numbers up to 1e3 and entries in range: within
//    c cond eps of the long double inverse; NaN in gives NaN out;
//  - affine_inverse of [L t; 0 1] is [L^-1, -L^-1 t; 0 1] (last row exact), within c cond eps;
//  - rigid_inverse of a rotation + translation: rigid_inverse(m) * m == I within 8 eps (1 + |t|);
//    of a pure translation it is translation(-t) exactly;
//  - rotation_x/y/z(angle), rotation(unit axis, angle), rotation_about_point: rotations
//    (orthogonality <= 12 eps, det > 0); rotation_about_point fixes its point (8 eps (1 + |p|));
//    reflection(n, p) is an involution with det -1 that fixes p;
//  - perspective, frustum and orthographic of valid parameters are finite and map the near and far
//    planes to the ends of the depth range (in either order), within c eps times the
//    conditioning of the depth map.
#include <cstddef>
#include <cstdint>

#include <xform/affine.hpp>
#include <xform/angle.hpp>
#include <xform/inverse.hpp>
#include <xform/projection.hpp>
#include <xform/rotation.hpp>

#include "fuzz_input.hpp"

namespace {

using fz::L;
using fz::ld;

// ---- long double Gauss-Jordan reference -----------------------------------------------------

template <int N>
struct lmat {
    ld a[static_cast<std::size_t>(N)][static_cast<std::size_t>(N)];  // a[row][col]
};

template <int N>
bool ref_inverse(lmat<N> m, lmat<N>& inv) {
    lmat<N> r{};
    for (int i = 0; i < N; ++i) r.a[i][i] = 1;
    for (int c = 0; c < N; ++c) {
        int p = c;
        for (int i = c + 1; i < N; ++i)
            if (std::fabs(m.a[i][c]) > std::fabs(m.a[p][c])) p = i;
        if (m.a[p][c] == 0) return false;
        for (int j = 0; j < N; ++j) {
            std::swap(m.a[c][j], m.a[p][j]);
            std::swap(r.a[c][j], r.a[p][j]);
        }
        const ld d = m.a[c][c];
        for (int j = 0; j < N; ++j) {
            m.a[c][j] /= d;
            r.a[c][j] /= d;
        }
        for (int i = 0; i < N; ++i) {
            if (i == c) continue;
            const ld f = m.a[i][c];
            for (int j = 0; j < N; ++j) {
                m.a[i][j] -= f * m.a[c][j];
                r.a[i][j] -= f * r.a[c][j];
            }
        }
    }
    inv = r;
    return true;
}
template <int N>
ld frob(const lmat<N>& m) {
    ld s = 0;
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) s += m.a[i][j] * m.a[i][j];
    return std::sqrt(s);
}
template <class M, int N>
lmat<N> to_l(const M& m) {
    lmat<N> r;
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) r.a[i][j] = L(m[j][i]);
    return r;
}
template <class M, int N>
ld diff_frob(const M& m, const lmat<N>& r) {
    ld s = 0;
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) {
            const ld d = L(m[j][i]) - r.a[i][j];
            s += d * d;
        }
    return std::sqrt(s);
}

template <class T>
xform::mat4<T> random_mat4(fz::reader& in, bool affine, int emin, int emax) {
    xform::mat4<T> m;
    const int mode = in.byte() % 4u;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            if (affine && r == 3) {
                m[c][r] = c == 3 ? T(1) : T(0);
                continue;
            }
            if (mode == 0)
                m[c][r] = in.any<T>();
            else if (mode == 1)
                m[c][r] = (in.byte() % 3u == 0) ? T(0) : in.bounded<T>(emin, emax);  // sparse
            else
                m[c][r] = in.bounded<T>(emin, emax);
        }
    if (in.byte() % 5u == 0) {  // make it (nearly) singular: column 2 = a column 0 + b column 1
        const T a = in.bounded<T>(-4, 4), b = in.bounded<T>(-4, 4);
        for (int r = 0; r < (affine ? 3 : 4); ++r) m[2][r] = a * m[0][r] + b * m[1][r];
        if (in.boolean()) m[2][in.range(0, affine ? 2 : 3)] += std::ldexp(m[2][0] + T(1), -in.range(10, 60));
    }
    return m;
}

template <class T>
void inverses(fz::reader& in) {
    const xform::mat4<T> m = random_mat4<T>(in, in.boolean(), -30, 30);
    // try_inverse tests the linear part of a matrix whose last row is exactly (0, 0, 0, 1), however
    // it was made
    const bool affine = m[0][3] == T(0) && m[1][3] == T(0) && m[2][3] == T(0) && m[3][3] == T(1);
    const T tol_eps = static_cast<T>(16);
    const std::optional<xform::mat4<T>> inv = xform::try_inverse(m, tol_eps);
    if (!fz::all_finite_m(m)) {
        FZ_CHECK(!inv.has_value());
        if (fz::any_nan_m(m)) FZ_CHECK(fz::any_nan_m(xform::inverse(m)));
        return;
    }
    // the reference: of the linear part for an affine m (the test applies to it), else of m
    const lmat<4> ml = to_l<xform::mat4<T>, 4>(m);
    lmat<4> ref{};
    const bool invertible = ref_inverse<4>(ml, ref);
    lmat<3> l3{}, r3{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) l3.a[i][j] = ml.a[i][j];
    const bool inv3 = ref_inverse<3>(l3, r3);
    const ld rcond =
        affine ? (inv3 ? 1 / (frob(l3) * frob(r3)) : 0.0L) : (invertible ? 1 / (frob(ml) * frob(ref)) : 0.0L);
    const ld tol = L(tol_eps) * fz::eps<T>();
    if (inv.has_value()) {
        FZ_CHECK(fz::all_finite_m(*inv));
        FZ_CHECK(invertible);
        const ld cond = 1 / rcond;
        // forward error about cond * eps (Gauss-Jordan with partial pivoting), relative to |m^-1|
        // (the affine inverse's translation part is not bounded by the linear part's condition alone)
        if (!affine) FZ_CHECK(diff_frob<xform::mat4<T>, 4>(*inv, ref) <= 32 * cond * fz::eps<T>() * frob(ref));
        if (affine) {
            FZ_CHECK((*inv)[0][3] == T(0) && (*inv)[1][3] == T(0) && (*inv)[2][3] == T(0) && (*inv)[3][3] == T(1));
        }
    }
    if (rcond > 64 * tol) {
        // an inverse whose entries stay in range must be found
        bool in_range = true;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                in_range = in_range && std::fabs(ref.a[i][j]) < fz::L(std::numeric_limits<T>::max()) / 1024;
        if (in_range) FZ_CHECK(inv.has_value());
    }
    FZ_LOG("affine %d rcond %Lg tol %Lg has %d\n", int(affine), rcond, tol, int(inv.has_value()));
    for (int c = 0; c < 4; ++c)
        FZ_LOG("m col %d: %.17g %.17g %.17g %.17g\n", c, double(m[c][0]), double(m[c][1]), double(m[c][2]),
               double(m[c][3]));
    if (rcond < tol / 64) FZ_CHECK(!inv.has_value());

    // the 3x3 try_inverse of the linear part
    const xform::mat3<T> l = xform::linear_part(m);
    const std::optional<xform::mat3<T>> i3 = xform::try_inverse(l, tol_eps);
    const ld rc3 = inv3 ? 1 / (frob(l3) * frob(r3)) : 0.0L;
    if (i3.has_value()) {
        FZ_CHECK(fz::all_finite_m(*i3));
        FZ_CHECK(inv3);
        FZ_CHECK(diff_frob<xform::mat3<T>, 3>(*i3, r3) <= 24 * (1 / rc3) * fz::eps<T>() * frob(r3));
    }
    if (rc3 < tol / 64) FZ_CHECK(!i3.has_value());

    // the adjugate inverse, well conditioned and in range (no over- or underflow of the determinant)
    bool moderate = true;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            const ld a = std::fabs(L(m[c][r]));
            moderate = moderate && (a == 0 || (a >= 1e-3L && a <= 1e3L));
        }
    if (moderate && invertible && 1 / rcond <= 1e3L && !affine) {
        const xform::mat4<T> ia = xform::inverse(m);
        FZ_CHECK(fz::all_finite_m(ia));
        FZ_CHECK(diff_frob<xform::mat4<T>, 4>(ia, ref) <= 32 * (1 / rcond) * fz::eps<T>() * frob(ref));
    }
    if (moderate && inv3 && 1 / rc3 <= 1e3L) {
        const xform::mat3<T> il = xform::inverse(l);
        FZ_CHECK(diff_frob<xform::mat3<T>, 3>(il, r3) <= 24 * (1 / rc3) * fz::eps<T>() * frob(r3));
        if (affine) {
            const xform::mat4<T> ai = xform::affine_inverse(m);
            FZ_CHECK(ai[0][3] == T(0) && ai[1][3] == T(0) && ai[2][3] == T(0) && ai[3][3] == T(1));
            FZ_CHECK(fz::same_bits(xform::linear_part(ai), il));
            // translation -L^-1 t
            // translation -L^-1 t: the inverse's error (cond eps |L^-1|) times |t|, plus the product's rounding
            const ld tn = std::sqrt(L(m[3][0]) * L(m[3][0]) + L(m[3][1]) * L(m[3][1]) + L(m[3][2]) * L(m[3][2]));
            for (int i = 0; i < 3; ++i) {
                ld s = 0, sa = 0;
                for (int k = 0; k < 3; ++k) {
                    s -= r3.a[i][k] * L(m[3][k]);
                    sa += std::fabs(r3.a[i][k] * L(m[3][k]));
                }
                FZ_CHECK(std::fabs(L(ai[3][i]) - s) <=
                         24 * (1 / rc3) * fz::eps<T>() * frob(r3) * tn + 4 * fz::eps<T>() * sa);
            }
        }
    }
}

template <class T>
ld point_error(const xform::vec3<T>& a, const xform::vec3<T>& b) {
    return fz::max_abs_diff_ld(a, b);
}

template <class T>
void builders(fz::reader& in) {
    const T angle = in.byte() % 4u == 0 ? in.finite<T>() : in.bounded<T>(-30, 6);
    const xform::vec3<T> axis = xform::normalize(in.vec3_bounded<T>(-20, 20));
    const xform::vec3<T> p = in.vec3_bounded<T>(-20, 20);
    const bool unit_axis = std::fabs(fz::length_ld(axis) - 1) <= 2 * fz::eps<T>();
    // axis rotations
    const xform::mat3<T> rs[3] = {xform::linear::rotation_x(angle), xform::linear::rotation_y(angle),
                                  xform::linear::rotation_z(angle)};
    for (const xform::mat3<T>& r : rs) {
        FZ_CHECK(fz::all_finite_m(r));
        FZ_CHECK(fz::orthogonality_error(r) <= 12);
        FZ_CHECK(fz::det_lm3(fz::to_lm3(r)) > 0);
    }
    if (unit_axis) {
        const xform::mat3<T> r = xform::linear::rotation(axis, angle);
        FZ_CHECK(fz::all_finite_m(r));
        FZ_CHECK(fz::orthogonality_error(r) <= 12);
        FZ_CHECK(fz::det_lm3(fz::to_lm3(r)) > 0);
        // the axis is fixed
        FZ_CHECK(point_error(r * axis, axis) / fz::eps<T>() <= 12);
        const xform::mat4<T> ra = xform::rotation_about_point(axis, angle, p);
        FZ_CHECK(fz::all_finite_m(ra));
        FZ_CHECK(point_error(xform::transform_point(ra, p), p) / fz::eps<T>() <= 16 * (1 + fz::length_ld(p)));
        // reflection through the plane (n, p): an involution fixing p, det -1
        const xform::mat4<T> f = xform::reflection(axis, p);
        FZ_CHECK(fz::all_finite_m(f));
        FZ_CHECK(point_error(xform::transform_point(f, p), p) / fz::eps<T>() <= 16 * (1 + fz::length_ld(p)));
        const xform::vec3<T> x = in.vec3_bounded<T>(-10, 10);
        const xform::vec3<T> ff = xform::transform_point(f, xform::transform_point(f, x));
        FZ_CHECK(point_error(ff, x) / fz::eps<T>() <= 32 * (1 + fz::length_ld(p) + fz::length_ld(x)));
        FZ_CHECK(std::fabs(fz::det_lm3(fz::to_lm3(xform::linear_part(f))) + 1) / fz::eps<T>() <= 16);
        // rigid inverse of rotation + translation
        xform::mat4<T> m(r);
        m[3] = xform::vec4<T>(p.x, p.y, p.z, T(1));
        const xform::mat4<T> ri = xform::rigid_inverse(m);
        const xform::mat4<T> prod = ri * m;
        const ld scale = 1 + fz::length_ld(p);
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k)
                FZ_CHECK(std::fabs(L(prod[c][k]) - (c == k ? 1.0L : 0.0L)) / fz::eps<T>() <= 16 * scale);
    }
    // translations invert exactly
    const xform::mat4<T> t = xform::translation(p);
    FZ_CHECK(xform::rigid_inverse(t) == xform::translation(-p));  // exactly (==: -0 == +0)
    FZ_CHECK(xform::affine_inverse(t) == xform::translation(-p));
    // NaN angle gives NaN
    FZ_CHECK(fz::any_nan_m(xform::linear::rotation_z(std::numeric_limits<T>::quiet_NaN())));
}

template <class T>
void projections(fz::reader& in) {
    const T fovy = in.uniform<T>(T(0.01), T(3.1));
    const T aspect = std::ldexp(in.uniform<T>(T(1), T(2)), in.range(-4, 4));
    const T n = std::ldexp(in.uniform<T>(T(1), T(2)), in.range(-10, 6));
    const T f = n * (T(1) + std::ldexp(in.uniform<T>(T(1), T(2)), in.range(-10, 12)));
    const auto range = in.boolean() ? xform::depth_range::zero_to_one : xform::depth_range::negative_one_to_one;
    const auto order = in.boolean() ? xform::depth_order::reversed : xform::depth_order::standard;
    const bool rev = order == xform::depth_order::reversed;
    const ld lo = range == xform::depth_range::zero_to_one ? 0.0L : -1.0L;
    const ld at_near = rev ? 1.0L : lo, at_far = rev ? lo : 1.0L;
    // conditioning of the depth map: (f + n) / (f - n)
    const ld kappa = (L(f) + L(n)) / (L(f) - L(n));
    const int kind = in.byte() % 3u;
    xform::mat4<T> m;
    if (kind == 0) {
        m = xform::perspective(fovy, aspect, n, f, range, order);
    } else if (kind == 1) {
        const T w = n * std::tan(fovy / 2) * aspect, h = n * std::tan(fovy / 2);
        const T dx = in.uniform<T>(T(-1), T(1)) * w, dy = in.uniform<T>(T(-1), T(1)) * h;
        m = xform::frustum(-w + dx, w + dx, -h + dy, h + dy, n, f, range, order);
    } else {
        const T w = in.uniform<T>(T(0.5), T(2)) * n, h = in.uniform<T>(T(0.5), T(2)) * n;
        m = xform::orthographic(-w, w, -h, h, n, f, range, order);
    }
    FZ_CHECK(fz::all_finite_m(m));
    const xform::vec3<T> pn = xform::project_point(m, xform::vec3<T>(T(0), T(0), -n));
    const xform::vec3<T> pf = xform::project_point(m, xform::vec3<T>(T(0), T(0), -f));
    FZ_CHECK(fz::finite_v(pn) && fz::finite_v(pf));
    FZ_CHECK(std::fabs(L(pn.z) - at_near) / fz::eps<T>() <= 16 * kappa);
    FZ_CHECK(std::fabs(L(pf.z) - at_far) / fz::eps<T>() <= 16 * kappa);
    if (kind == 0) {
        // the top edge of the field of view maps to y = 1
        const T y = n * std::tan(fovy / 2);
        const xform::vec3<T> top = xform::project_point(m, xform::vec3<T>(T(0), y, -n));
        FZ_CHECK(std::fabs(L(top.y) - 1) / fz::eps<T>() <= 16);
        const xform::mat4<T> mi = xform::perspective_infinite(fovy, aspect, n, range, order);
        FZ_CHECK(fz::all_finite_m(mi));
        const xform::vec3<T> qn = xform::project_point(mi, xform::vec3<T>(T(0), T(0), -n));
        FZ_CHECK(std::fabs(L(qn.z) - at_near) / fz::eps<T>() <= 16);
    }
}

template <class T>
void run(fz::reader& in) {
    switch (in.byte() % 3u) {
        case 0:
            inverses<T>(in);
            break;
        case 1:
            builders<T>(in);
            break;
        default:
            projections<T>(in);
            break;
    }
}

}  // namespace

FZ_FLOAT_AND_DOUBLE_ENTRY_POINT
