// Test support: long double references for the Lie tools (include/xform/so3.hpp, se3.hpp) and
// finite-difference Jacobians in long double.
//
// The references are the defining formulas written with hat(phi) (not the unit-axis form the
// library uses), their coefficients evaluated by long double Taylor series to convergence below
// t = 1 (or 1.5) and by the closed forms above, where long double's 11 extra bits leave at most a
// few hundredths of a double eps of cancellation. The finite differences are central differences
// with one Richardson step (error O(h^4) plus rounding / h): with h = 3e-4 (SO(3)) or 1e-3
// (SE(3)) their error is a few 1e-15 in long double (up to 22 and 7.5 double eps measured), far
// below float eps but not below double eps, so a double Jacobian is asserted against the
// closed-form reference and the reference against the finite differences (tests/test_so3.cpp,
// test_se3.cpp). At h = 1e-4 rounding dominates (45 double eps for SE(3)).
#ifndef XFORM_TEST_LIE_REFERENCE_HPP
#define XFORM_TEST_LIE_REFERENCE_HPP

#include <cmath>

#include <xform/se3.hpp>

#include "reference.hpp"
#include "rotation_reference.hpp"

namespace xt {

// ---- coefficients (long double) -------------------------------------------------------------

/// (1 - cos t) / t^2, as 2 sin^2(t/2) / t^2 (no cancellation); 1/2 at t == 0.
inline ld lie_a(ld t) {
    if (t == 0) return 0.5L;
    const ld s = std::sin(t / 2);
    return 2 * s * s / (t * t);
}
/// (t - sin t) / t^3: sum (-1)^k t^2k / (2k + 3)! below t = 1.5, the closed form above.
inline ld lie_b(ld t) {
    if (t < 1.5L) {
        const ld s = t * t;
        ld term = 1.0L / 6, sum = 0;
        for (int k = 0; k < 40; ++k) {
            sum += term;
            term *= -s / ((2 * k + 4) * (2 * k + 5));
        }
        return sum;
    }
    return (t - std::sin(t)) / (t * t * t);
}
/// (1 - (t/2) cot(t/2)) / t^2 = 1/t^2 - (1 + cos t) / (2 t sin t): sum |B_{2k+2}| / (2k+2)! t^2k
/// below t = 1, the closed form above. Poles at t = 2 pi k, k >= 1.
inline ld lie_c(ld t) {
    static const ld c[] = {
        8.3333333333333333333333333e-2L,  1.3888888888888888888888889e-3L,  3.3068783068783068783068783e-5L,
        8.2671957671957671957671958e-7L,  2.0876756987868098979210090e-8L,  5.2841901386874931848476822e-10L,
        1.3382536530684678832826981e-11L, 3.3896802963225828668301954e-13L, 8.5860620562778445641359055e-15L,
        2.1748686985580618730415164e-16L, 5.5090028283602295152026526e-18L, 1.3954464685812523340707686e-19L,
        3.5347070396294674716932300e-21L, 8.9535174270375468504026113e-23L, 2.2679524523376830603109507e-24L,
        5.7447906688722024452638820e-26L, 1.4551724756148649018662649e-27L, 3.6859949406653101781817825e-29L};
    if (t < 1) {
        const ld s = t * t;
        ld sum = 0, p = 1;
        for (const ld ck : c) {
            sum += ck * p;
            p *= s;
        }
        return sum;
    }
    return (1 - (t / 2) * std::cos(t / 2) / std::sin(t / 2)) / (t * t);
}
/// (t^2 + 2 cos t - 2) / (2 t^4): sum (-1)^k t^2k / (2k + 4)! below t = 1.5, closed form above.
inline ld lie_d(ld t) {
    if (t < 1.5L) {
        const ld s = t * t;
        ld term = 1.0L / 24, sum = 0;
        for (int k = 0; k < 40; ++k) {
            sum += term;
            term *= -s / ((2 * k + 5) * (2 * k + 6));
        }
        return sum;
    }
    return (t * t + 2 * std::cos(t) - 2) / (2 * t * t * t * t);
}
/// (2t - 3 sin t + t cos t) / (2 t^5): sum (-1)^k (k + 1) t^2k / (2k + 5)! below t = 1.5.
inline ld lie_e(ld t) {
    if (t < 1.5L) {
        const ld s = t * t;
        ld f = 1.0L / 120, sum = 0;  // f = (-1)^k s^k / (2k + 5)!
        for (int k = 0; k < 40; ++k) {
            sum += (k + 1) * f;
            f *= -s / ((2 * k + 6) * (2 * k + 7));
        }
        return sum;
    }
    return (2 * t - 3 * std::sin(t) + t * std::cos(t)) / (2 * t * t * t * t * t);
}

inline lmat3 lmat3_zero() {
    lmat3 z;
    z.c[0] = z.c[1] = z.c[2] = {0, 0, 0};
    return z;
}
inline lmat3 operator-(const lmat3& a, const lmat3& b) { return a + b * -1.0L; }

// ---- SO(3) ----------------------------------------------------------------------------------

/// J_l(phi) = I + a hat(phi) + b hat(phi)^2.
inline lmat3 so3_left_jacobian_ld(lvec3 phi) {
    const ld t = length(phi);
    const lmat3 p = hat(phi);
    return lmat3{} + p * lie_a(t) + (p * p) * lie_b(t);
}
inline lmat3 so3_right_jacobian_ld(lvec3 phi) { return so3_left_jacobian_ld(-phi); }
/// J_l^-1(phi) = I - hat(phi)/2 + c hat(phi)^2.
inline lmat3 so3_left_jacobian_inverse_ld(lvec3 phi) {
    const ld t = length(phi);
    const lmat3 p = hat(phi);
    return lmat3{} + p * -0.5L + (p * p) * lie_c(t);
}
inline lmat3 so3_right_jacobian_inverse_ld(lvec3 phi) { return so3_left_jacobian_inverse_ld(-phi); }

// ---- SE(3) ----------------------------------------------------------------------------------

struct ltwist {
    lvec3 rho, phi;
    ld operator[](int i) const { return i < 3 ? rho[i] : phi[i - 3]; }
    ld& operator[](int i) { return i < 3 ? rho[i] : phi[i - 3]; }
};
inline ltwist operator+(const ltwist& a, const ltwist& b) { return {a.rho + b.rho, a.phi + b.phi}; }
inline ltwist operator-(const ltwist& a, const ltwist& b) { return {a.rho - b.rho, a.phi - b.phi}; }
inline ltwist operator*(const ltwist& a, ld s) { return {a.rho * s, a.phi * s}; }

struct lrigid {
    lquat q;  // unit
    lvec3 t;
};
inline lrigid operator*(const lrigid& a, const lrigid& b) { return {a.q * b.q, rotate(a.q, b.t) + a.t}; }
inline lrigid inverse(const lrigid& a) { return {conj(a.q), -rotate(conj(a.q), a.t)}; }

/// Row-major 6x6, tangent order (linear, angular).
struct lmat6 {
    ld m[6][6] = {};
    static lmat6 identity() {
        lmat6 r;
        for (int i = 0; i < 6; ++i) r.m[i][i] = 1;
        return r;
    }
    /// The block matrix [a b; c d].
    static lmat6 from_blocks(const lmat3& a, const lmat3& b, const lmat3& c, const lmat3& d) {
        lmat6 r;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                r.m[i][j] = a.at(i, j);
                r.m[i][j + 3] = b.at(i, j);
                r.m[i + 3][j] = c.at(i, j);
                r.m[i + 3][j + 3] = d.at(i, j);
            }
        return r;
    }
};
inline lmat6 operator*(const lmat6& a, const lmat6& b) {
    lmat6 r;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
            ld s = 0;
            for (int k = 0; k < 6; ++k) s += a.m[i][k] * b.m[k][j];
            r.m[i][j] = s;
        }
    return r;
}
inline ltwist operator*(const lmat6& a, const ltwist& x) {
    ltwist r;
    for (int i = 0; i < 6; ++i) {
        ld s = 0;
        for (int k = 0; k < 6; ++k) s += a.m[i][k] * x[k];
        r[i] = s;
    }
    return r;
}

inline lrigid se3_exp_ld(const ltwist& xi) { return {exp_lquat(xi.phi), so3_left_jacobian_ld(xi.phi) * xi.rho}; }
/// log with phi = log_ld(q) (angle in [0, pi]) and rho = J_l^-1(phi) t.
inline ltwist se3_log_ld(const lrigid& x) {
    const lvec3 phi = log_ld(x.q);
    return {so3_left_jacobian_inverse_ld(phi) * x.t, phi};
}
/// Barfoot's Q(rho, phi), written with P = hat(phi) and R = hat(rho).
inline lmat3 se3_q_ld(lvec3 rho, lvec3 phi) {
    const ld t = length(phi);
    const lmat3 p = hat(phi), r = hat(rho);
    const lmat3 pr = p * r, rp = r * p, prp = pr * p, pp = p * p;
    return r * 0.5L + (pr + rp + prp) * lie_b(t) + (pp * r + r * pp - prp * 3.0L) * lie_d(t) + (prp * p + pp * rp) * lie_e(t);
}
inline lmat6 se3_left_jacobian_ld(const ltwist& xi) {
    const lmat3 j = so3_left_jacobian_ld(xi.phi);
    return lmat6::from_blocks(j, se3_q_ld(xi.rho, xi.phi), lmat3_zero(), j);
}
inline lmat6 se3_right_jacobian_ld(const ltwist& xi) { return se3_left_jacobian_ld({-xi.rho, -xi.phi}); }
inline lmat6 se3_left_jacobian_inverse_ld(const ltwist& xi) {
    const lmat3 ji = so3_left_jacobian_inverse_ld(xi.phi);
    return lmat6::from_blocks(ji, (ji * se3_q_ld(xi.rho, xi.phi) * ji) * -1.0L, lmat3_zero(), ji);
}
inline lmat6 se3_right_jacobian_inverse_ld(const ltwist& xi) { return se3_left_jacobian_inverse_ld({-xi.rho, -xi.phi}); }
/// Ad = [R, hat(t) R; 0, R].
inline lmat6 se3_adjoint_ld(const lrigid& x) {
    const lmat3 r = to_lmat3(x.q);
    return lmat6::from_blocks(r, hat(x.t) * r, lmat3_zero(), r);
}

// ---- finite differences ---------------------------------------------------------------------

/// The Jacobian (columns d f / d x_i) of f: R^3 -> R^3 at x by central differences with one
/// Richardson step: (4 D(h/2) - D(h)) / 3, D(h) = (f(x + h e_i) - f(x - h e_i)) / (2h).
template <class F>
lmat3 fd_jacobian3(F f, lvec3 x, ld h = 1e-4L) {
    lmat3 j;
    for (int i = 0; i < 3; ++i) {
        auto d = [&](ld s) {
            lvec3 a = x, b = x;
            a[i] += s;
            b[i] -= s;
            return (f(a) - f(b)) / (2 * s);
        };
        j.c[i] = (d(h / 2) * 4.0L - d(h)) / 3.0L;
    }
    return j;
}
/// The same for f: R^6 -> R^6 (twists), row-major result.
template <class F>
lmat6 fd_jacobian6(F f, const ltwist& x, ld h = 1e-4L) {
    lmat6 j;
    for (int i = 0; i < 6; ++i) {
        auto d = [&](ld s) {
            ltwist a = x, b = x;
            a[i] += s;
            b[i] -= s;
            return (f(a) - f(b)) * (1 / (2 * s));
        };
        const ltwist col = (d(h / 2) * 4.0L - d(h)) * (1.0L / 3);
        for (int r = 0; r < 6; ++r) j.m[r][i] = col[r];
    }
    return j;
}

// ---- conversions and metrics ----------------------------------------------------------------

template <class T>
ltwist to_ld(const xform::twist<T>& x) {
    return {to_ld(x.linear), to_ld(x.angular)};
}
template <class T>
lrigid to_ld(const xform::rigid<T>& x) {
    return {to_ld(x.rotation), to_ld(x.translation)};
}
template <class T>
xform::twist<T> from_ld(const ltwist& x) {
    return {from_ld<T>(x.rho), from_ld<T>(x.phi)};
}
template <class T>
xform::rigid<T> from_ld(const lrigid& x) {
    return {from_ld<T>(x.q), from_ld<T>(x.t)};
}

inline ld max_abs(const lmat3& m) {
    ld r = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r = max_nan(r, std::fabs(m.at(i, j)));
    return r;
}
inline ld max_abs(const lmat6& m) {
    ld r = 0;
    for (const auto& row : m.m)
        for (const ld v : row) r = max_nan(r, std::fabs(v));
    return r;
}
inline ld max_abs_diff(const lmat3& a, const lmat3& b) {
    ld r = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r = max_nan(r, std::fabs(a.at(i, j) - b.at(i, j)));
    return r;
}
inline ld max_abs_diff(const lmat6& a, const lmat6& b) {
    ld r = 0;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) r = max_nan(r, std::fabs(a.m[i][j] - b.m[i][j]));
    return r;
}
template <class T>
ld max_abs_diff(const lmat6& ref, const xform::mat6<T>& m) {
    ld r = 0;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
            r = max_nan(r, std::fabs(ref.m[i][j] - static_cast<ld>(m.at(i, j))));
        }
    return r;
}
/// Matrix error in eps of T relative to the matrix's scale: max |M - M_ref| / max(1, max |M_ref|).
template <class T, class M, class R>
ld matrix_error_eps(const R& ref, const M& m) {
    return max_abs_diff(ref, m) / std::fmax(1.0L, max_abs(ref)) / eps<T>();
}
template <class T>
ld max_abs_diff(const ltwist& ref, const xform::twist<T>& x) {
    return max_nan(max_abs_diff(ref.rho, x.linear), max_abs_diff(ref.phi, x.angular));
}

} // namespace xt

#endif // XFORM_TEST_LIE_REFERENCE_HPP
