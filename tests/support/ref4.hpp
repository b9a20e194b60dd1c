// Test support: long double N x N matrices (N = 2, 3, 4) for the transform, inverse and
// projection suites: products, transpose, norms, determinant and the inverse by Gauss-Jordan
// elimination with partial pivoting, all in long double, plus conversions from xform's
// mat2/mat3/mat4 and the error metrics those suites state in units of epsilon.
//
// `lmatn<N>` is column-major like xform (`c[j][i]` is row i of column j; `at(i, j)` reads it in
// math order). `lmat4` is `lmatn<4>`. The 3x3 `xt::lmat3` of reference.hpp converts with
// `to_lmatn`.
//
// Accuracy of the reference: Gauss-Jordan with partial pivoting in long double (64-bit mantissa)
// has a forward error of a small multiple of cond(A) * 2^-64, 2^11 times smaller than the
// double result it checks, so for cond(A) * eps(double) well below 1 the reference is exact to
// the precision of the comparison.
#ifndef XFORM_TEST_REF4_HPP
#define XFORM_TEST_REF4_HPP

#include <cmath>
#include <cstddef>
#include <limits>
#include <ostream>

#include <xform/mat.hpp>

#include "reference.hpp"

namespace xt {

/// N as an array bound (int template parameters keep the loops free of sign conversions).
template <int N>
inline constexpr std::size_t dim = static_cast<std::size_t>(N);

/// Long double vector of N components.
template <int N>
struct lvecn {
    ld v[dim<N>] = {};
    ld operator[](int i) const { return v[i]; }
    ld& operator[](int i) { return v[i]; }
};
using lvec4 = lvecn<4>;

/// Long double N x N matrix, column-major, default identity.
template <int N>
struct lmatn {
    ld c[dim<N>][dim<N>];
    lmatn() {
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) c[j][i] = i == j ? 1 : 0;
    }
    ld at(int i, int j) const { return c[j][i]; }
    ld& at(int i, int j) { return c[j][i]; }
    static lmatn zero() {
        lmatn m;
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) m.c[j][i] = 0;
        return m;
    }
};
using lmat4 = lmatn<4>;

template <int N>
lmatn<N> operator*(const lmatn<N>& a, const lmatn<N>& b) {
    lmatn<N> r = lmatn<N>::zero();
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) {
            ld s = 0;
            for (int k = 0; k < N; ++k) s += a.at(i, k) * b.at(k, j);
            r.at(i, j) = s;
        }
    return r;
}
template <int N>
lvecn<N> operator*(const lmatn<N>& a, const lvecn<N>& x) {
    lvecn<N> r;
    for (int i = 0; i < N; ++i) {
        ld s = 0;
        for (int k = 0; k < N; ++k) s += a.at(i, k) * x[k];
        r[i] = s;
    }
    return r;
}
template <int N>
lmatn<N> operator-(const lmatn<N>& a, const lmatn<N>& b) {
    lmatn<N> r;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) r.c[j][i] = a.c[j][i] - b.c[j][i];
    return r;
}
template <int N>
lmatn<N> operator*(const lmatn<N>& a, ld s) {
    lmatn<N> r;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) r.c[j][i] = a.c[j][i] * s;
    return r;
}
template <int N>
lmatn<N> transpose(const lmatn<N>& a) {
    lmatn<N> r;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) r.at(i, j) = a.at(j, i);
    return r;
}

/// Largest absolute entry.
template <int N>
ld max_abs(const lmatn<N>& a) {
    ld m = 0;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) m = std::fmax(m, std::fabs(a.c[j][i]));
    return m;
}
/// Frobenius norm (scaled, so tiny and huge matrices neither under- nor overflow).
template <int N>
ld frobenius(const lmatn<N>& a) {
    const ld m = max_abs(a);
    if (!(m > 0) || !std::isfinite(m)) return m;
    ld s = 0;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) s += (a.c[j][i] / m) * (a.c[j][i] / m);
    return m * std::sqrt(s);
}
/// Infinity norm: the largest absolute row sum.
template <int N>
ld norm_inf(const lmatn<N>& a) {
    ld m = 0;
    for (int i = 0; i < N; ++i) {
        ld s = 0;
        for (int j = 0; j < N; ++j) s += std::fabs(a.at(i, j));
        m = std::fmax(m, s);
    }
    return m;
}

/// Result of the long double Gauss-Jordan inverse.
template <int N>
struct linverse {
    lmatn<N> inv;
    ld det = 0;            ///< product of the pivots with the permutation's sign
    bool singular = true;  ///< a pivot was exactly zero (or NaN)
};

/// Inverse by Gauss-Jordan elimination with partial pivoting (row swaps), in long double.
template <int N>
linverse<N> gauss_jordan(const lmatn<N>& m) {
    ld a[dim<N>][2 * dim<N>];
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) {
            a[i][j] = m.at(i, j);
            a[i][N + j] = i == j ? 1 : 0;
        }
    linverse<N> r;
    ld det = 1;
    for (int k = 0; k < N; ++k) {
        int p = k;
        for (int i = k + 1; i < N; ++i)
            if (std::fabs(a[i][k]) > std::fabs(a[p][k])) p = i;
        if (!(std::fabs(a[p][k]) > 0)) {
            r.det = 0;
            r.singular = true;
            return r;
        }
        if (p != k) {
            for (int j = 0; j < 2 * N; ++j) {
                const ld t = a[k][j];
                a[k][j] = a[p][j];
                a[p][j] = t;
            }
            det = -det;
        }
        const ld piv = a[k][k];
        det *= piv;
        for (int j = 0; j < 2 * N; ++j) a[k][j] /= piv;
        for (int i = 0; i < N; ++i) {
            if (i == k) continue;
            const ld f = a[i][k];
            if (f == 0) continue;
            for (int j = 0; j < 2 * N; ++j) a[i][j] -= f * a[k][j];
        }
    }
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) r.inv.at(i, j) = a[i][N + j];
    r.det = det;
    r.singular = false;
    return r;
}
template <int N>
lmatn<N> inverse(const lmatn<N>& m) {
    return gauss_jordan(m).inv;
}
/// Determinant through the pivots of the elimination.
template <int N>
ld determinant(const lmatn<N>& m) {
    return gauss_jordan(m).det;
}

/// Condition number in the Frobenius norm, |A|_F |A^-1|_F (the measure try_inverse thresholds),
/// from the long double inverse; infinity for an exactly singular matrix.
template <int N>
ld cond_frobenius(const lmatn<N>& m) {
    const linverse<N> g = gauss_jordan(m);
    if (g.singular) return std::numeric_limits<ld>::infinity();
    return frobenius(m) * frobenius(g.inv);
}
/// Condition number in the infinity norm.
template <int N>
ld cond_inf(const lmatn<N>& m) {
    const linverse<N> g = gauss_jordan(m);
    if (g.singular) return std::numeric_limits<ld>::infinity();
    return norm_inf(m) * norm_inf(g.inv);
}

// ---- conversions -------------------------------------------------------------------------------

template <class T>
lmatn<2> to_lmatn(const xform::mat2<T>& m) {
    lmatn<2> r;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) r.c[j][i] = static_cast<ld>(m[j][i]);
    return r;
}
template <class T>
lmatn<3> to_lmatn(const xform::mat3<T>& m) {
    lmatn<3> r;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) r.c[j][i] = static_cast<ld>(m[j][i]);
    return r;
}
template <class T>
lmatn<4> to_lmatn(const xform::mat4<T>& m) {
    lmatn<4> r;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) r.c[j][i] = static_cast<ld>(m[j][i]);
    return r;
}
inline lmatn<3> to_lmatn(const lmat3& m) {
    lmatn<3> r;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) r.c[j][i] = m.at(i, j);
    return r;
}
inline lmat3 to_lmat3(const lmatn<3>& m) {
    lmat3 r;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) r.at(i, j) = m.at(i, j);
    return r;
}
/// The 4x4 homogeneous embedding of a 3x3 linear map plus a translation.
inline lmat4 affine_lmat4(const lmat3& l, lvec3 t = {}) {
    lmat4 r;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) r.at(i, j) = l.at(i, j);
    r.at(0, 3) = t.x;
    r.at(1, 3) = t.y;
    r.at(2, 3) = t.z;
    return r;
}
/// The upper-left 3x3 block.
inline lmat3 linear_block(const lmat4& m) {
    lmat3 r;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) r.at(i, j) = m.at(i, j);
    return r;
}

/// A long double matrix rounded to xform's mat<N> of T (mat_t: reference.hpp).
template <class T, int N>
mat_t<T, N> from_lmatn(const lmatn<N>& m) {
    mat_t<T, N> r;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) r[j][i] = static_cast<T>(m.at(i, j));
    return r;
}

// ---- metrics ----------------------------------------------------------------------------------

/// max |ref_ij - m_ij| for an xform matrix of the same size.
template <int N, class M>
ld max_abs_diff(const lmatn<N>& ref, const M& m) {
    static_assert(M::size == N, "sizes differ");
    ld e = 0;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) {
            const ld d = std::fabs(ref.at(i, j) - static_cast<ld>(m[j][i]));
            e = (d != d) ? d : std::fmax(e, d);
            if (e != e) return e;
        }
    return e;
}
/// max |ref_ij - m_ij| / max |ref_ij|: the normwise relative error in the max norm.
template <int N, class M>
ld rel_error(const lmatn<N>& ref, const M& m) {
    return max_abs_diff(ref, m) / max_abs(ref);
}
/// max |(A X - I)_ij| in long double, for A and X rounded: the residual of an inverse X.
template <int N, class M>
ld inverse_residual(const M& a, const M& x) {
    const lmatn<N> p = to_lmatn(a) * to_lmatn(x);
    return max_abs(p - lmatn<N>());
}

template <int N>
std::ostream& operator<<(std::ostream& os, const lmatn<N>& m) {
    os << '[';
    for (int i = 0; i < N; ++i) {
        for (int j = 0; j < N; ++j) os << (j ? ", " : "") << m.at(i, j);
        if (i + 1 < N) os << "; ";
    }
    return os << ']';
}

// ---- generators ---------------------------------------------------------------------------------

/// A random N x N matrix with entries uniform in [-1, 1), as long double (round it to T).
template <int N, class Rng>
lmatn<N> random_lmatn(Rng& r) {
    lmatn<N> m;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) m.c[j][i] = r.uniform(-1, 1);
    return m;
}

/// A random orthogonal N x N matrix (Gram-Schmidt of Gaussian columns, in long double).
template <int N, class Rng>
lmatn<N> random_orthogonal(Rng& r) {
    lmatn<N> q;
    for (int j = 0; j < N; ++j) {
        for (;;) {
            ld col[dim<N>];
            for (int i = 0; i < N; ++i) col[i] = r.normal();
            for (int pass = 0; pass < 2; ++pass)
                for (int k = 0; k < j; ++k) {
                    ld d = 0;
                    for (int i = 0; i < N; ++i) d += col[i] * q.c[k][i];
                    for (int i = 0; i < N; ++i) col[i] -= d * q.c[k][i];
                }
            ld n = 0;
            for (int i = 0; i < N; ++i) n += col[i] * col[i];
            n = std::sqrt(n);
            if (n < 1e-3L) continue;
            for (int i = 0; i < N; ++i) q.c[j][i] = col[i] / n;
            break;
        }
    }
    return q;
}

/// U diag(sigma) V^T with random orthogonal U, V and singular values log-spaced from 1 down to
/// 1 / cond: a matrix of 2-norm condition number `cond` (before rounding to T).
template <int N, class Rng>
lmatn<N> matrix_with_condition(Rng& r, ld cond) {
    const lmatn<N> u = random_orthogonal<N>(r), v = random_orthogonal<N>(r);
    lmatn<N> s = lmatn<N>::zero();
    for (int i = 0; i < N; ++i) s.at(i, i) = N == 1 ? 1 : std::pow(cond, -static_cast<ld>(i) / (N - 1));
    return u * s * transpose(v);
}

// ---- entry classification of xform matrices ------------------------------------------------------

/// Number of NaN entries of an xform matrix.
template <class M>
int count_nan(const M& m) {
    int n = 0;
    for (int j = 0; j < M::size; ++j)
        for (int i = 0; i < M::size; ++i) n += std::isnan(m[j][i]) ? 1 : 0;
    return n;
}
/// Number of infinite or NaN entries of an xform matrix.
template <class M>
int count_nonfinite(const M& m) {
    int n = 0;
    for (int j = 0; j < M::size; ++j)
        for (int i = 0; i < M::size; ++i) n += std::isfinite(m[j][i]) ? 0 : 1;
    return n;
}

} // namespace xt

#endif // XFORM_TEST_REF4_HPP
