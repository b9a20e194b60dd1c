// Test support for tests/test_hierarchy.cpp: long double 4x4 matrices, the long double matrix of
// each Local type (trs, rigid, mat4) from its rounded parts, and the reference world of a node
// of a flat hierarchy: the path from the root walked by hand, its locals multiplied in long
// double, together with the scales that the rounding errors of the float / double products
// along the path are relative to. Normwise (Higham, "Accuracy and Stability of Numerical
// Algorithms", 3.5): each product W_p A_k adds an error of a few eps of ||W_p|| ||A_k||, which
// the later factors carry on multiplied by their norms, so after d levels the error is within
// c (d + 1) eps of prod_k ||A_k||_2 (spectral norms: a rotation contributes 1, a scale its
// largest factor; element-wise absolute products would grow like 1.6^d for rotations alone).
// Also: the long double 3x3 inverse and condition number, and matrices applied to points and
// directions with the scales of their rounding errors.
#ifndef XFORM_TEST_HIERARCHY_REFERENCE_HPP
#define XFORM_TEST_HIERARCHY_REFERENCE_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <xform/hierarchy.hpp>

#include "reference.hpp"

namespace xt {

/// 4x4 long double matrix, column-major as xform: c[col][row].
struct lmat4 {
    ld c[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    ld at(int r, int col) const { return c[col][r]; }
    ld& at(int r, int col) { return c[col][r]; }
    static lmat4 zero() {
        lmat4 m;
        for (auto& col : m.c)
            for (ld& x : col) x = 0;
        return m;
    }
};
inline lmat4 operator*(const lmat4& a, const lmat4& b) {
    lmat4 r = lmat4::zero();
    for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k)
            for (int i = 0; i < 4; ++i) r.c[j][i] += a.c[k][i] * b.c[j][k];
    return r;
}
/// The element-wise absolute value |m|.
inline lmat4 abs_of(const lmat4& m) {
    lmat4 r;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) r.c[j][i] = std::fabs(m.c[j][i]);
    return r;
}
/// Infinity norm (largest absolute row sum).
inline ld norm_inf(const lmat4& m) {
    ld n = 0;
    for (int i = 0; i < 4; ++i) {
        ld s = 0;
        for (int j = 0; j < 4; ++j) s += std::fabs(m.c[j][i]);
        n = max_nan(n, s);
    }
    return n;
}

template <class T>
lmat4 to_lmat4(const xform::mat4<T>& m) {
    lmat4 r;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) r.c[j][i] = static_cast<ld>(m[j][i]);
    return r;
}

/// The matrix a local stands for, in long double from its rounded parts: a TRS is
/// [R(q) diag(s), t; 0 1] with R the rotation of the normalized quaternion, a rigid transform
/// [R(q), t; 0 1], a matrix itself.
template <class T>
lmat4 local_lmat4(const xform::trs<T>& a) {
    const lmat3 r = to_lmat3(to_ld(a.rotation));
    lmat4 m;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) m.c[j][i] = r.at(i, j) * static_cast<ld>(a.scale[j]);
    for (int i = 0; i < 3; ++i) m.c[3][i] = static_cast<ld>(a.translation[i]);
    return m;
}
template <class T>
lmat4 local_lmat4(const xform::rigid<T>& a) {
    const lmat3 r = to_lmat3(to_ld(a.rotation));
    lmat4 m;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) m.c[j][i] = r.at(i, j);
    for (int i = 0; i < 3; ++i) m.c[3][i] = static_cast<ld>(a.translation[i]);
    return m;
}
template <class T>
lmat4 local_lmat4(const xform::mat4<T>& a) {
    return to_lmat4(a);
}

/// The linear part (upper-left 3x3) and the translation (last column, rows 0-2).
inline lmat3 linear_of(const lmat4& m) {
    lmat3 r;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) r.at(i, j) = m.c[j][i];
    return r;
}
inline lvec3 translation_of(const lmat4& m) { return {m.c[3][0], m.c[3][1], m.c[3][2]}; }

/// The largest and smallest singular values of a 3x3 matrix: square roots of the extreme
/// eigenvalues of the symmetric A^T A (Smith 1961, the trigonometric solution of its cubic).
struct singular_range {
    ld max = 0, min = 0;
};
inline singular_range singular_values(const lmat3& a) {
    const lmat3 b = transpose(a) * a;
    const ld p1 = b.at(0, 1) * b.at(0, 1) + b.at(0, 2) * b.at(0, 2) + b.at(1, 2) * b.at(1, 2);
    ld hi, lo;
    if (p1 == 0) {
        hi = std::fmax(b.at(0, 0), std::fmax(b.at(1, 1), b.at(2, 2)));
        lo = std::fmin(b.at(0, 0), std::fmin(b.at(1, 1), b.at(2, 2)));
    } else {
        const ld q = (b.at(0, 0) + b.at(1, 1) + b.at(2, 2)) / 3;
        const ld p2 = (b.at(0, 0) - q) * (b.at(0, 0) - q) + (b.at(1, 1) - q) * (b.at(1, 1) - q) +
                      (b.at(2, 2) - q) * (b.at(2, 2) - q) + 2 * p1;
        const ld p = std::sqrt(p2 / 6);
        lmat3 c = b;
        for (int i = 0; i < 3; ++i) c.at(i, i) -= q;
        const ld r = std::fmax(-1.0L, std::fmin(1.0L, det(c * (1 / p)) / 2));
        const ld phi = std::acos(r) / 3;
        const ld two_thirds_pi = 2.0943951023931954923084289221863352561L;
        hi = q + 2 * p * std::cos(phi);
        lo = q + 2 * p * std::cos(phi + two_thirds_pi);
    }
    return {std::sqrt(std::fmax(hi, 0.0L)), std::sqrt(std::fmax(lo, 0.0L))};
}
/// The spectral norm ||A||_2 of the linear part of m.
inline ld linear_norm(const lmat4& m) { return singular_values(linear_of(m)).max; }

/// The inverse of a 3x3 matrix by the adjugate over the determinant, in long double (the test
/// matrices are well conditioned; long double's 11 extra bits keep it far more accurate than the
/// float / double inverses it checks).
inline lmat3 inverse_of(const lmat3& m) {
    const lvec3 r0 = cross(m.c[1], m.c[2]), r1 = cross(m.c[2], m.c[0]), r2 = cross(m.c[0], m.c[1]);
    const ld d = dot(m.c[0], r0);
    lmat3 inv;  // rows of the inverse are r0, r1, r2 over det
    for (int j = 0; j < 3; ++j) {
        inv.at(0, j) = r0[j] / d;
        inv.at(1, j) = r1[j] / d;
        inv.at(2, j) = r2[j] / d;
    }
    return inv;
}
/// The 2-norm condition number ||A||_2 ||A^-1||_2 of the linear part of m (infinity if singular).
inline ld linear_condition(const lmat4& m) {
    const singular_range s = singular_values(linear_of(m));
    return s.min > 0 ? s.max / s.min : std::numeric_limits<ld>::infinity();
}

/// m applied to the point p (w = 1) or the direction p (w = 0), exactly as far as long double
/// goes: the last row is not read (affine m).
inline lvec3 apply(const lmat4& m, lvec3 p, ld w) {
    lvec3 r;
    for (int i = 0; i < 3; ++i) r[i] = m.c[0][i] * p.x + m.c[1][i] * p.y + m.c[2][i] * p.z + m.c[3][i] * w;
    return r;
}
/// The magnitudes the rounding errors of computing apply(m, p, w) are relative to: per row,
/// sum_j |m_ij p_j| (+ |t_i| for a point).
inline lvec3 apply_scale(const lmat4& m, lvec3 p, ld w) {
    lvec3 r;
    for (int i = 0; i < 3; ++i)
        r[i] = std::fabs(m.c[0][i] * p.x) + std::fabs(m.c[1][i] * p.y) + std::fabs(m.c[2][i] * p.z) +
               std::fabs(m.c[3][i] * w);
    return r;
}
/// max_i |got_i - ref_i| / scale_i (a zero scale must be exact: infinity otherwise); NaN gives NaN.
template <class T>
ld vec_rel_err(lvec3 ref, lvec3 scale, const xform::vec3<T>& got) {
    ld e = 0;
    for (int i = 0; i < 3; ++i) {
        const ld d = std::fabs(static_cast<ld>(got[i]) - ref[i]);
        if (d == 0) continue;
        e = max_nan(e, scale[i] > 0 ? d / scale[i] : std::numeric_limits<ld>::infinity());
    }
    return e;
}

/// A node's world by hand: the product of the locals from the root down to the node, with the
/// scales its rounding errors are relative to.
struct path_reference {
    lmat4 world;
    /// prod_k ||A_k||_2 over the linear parts A_k of the locals on the path: a bound on the norm
    /// of the world's linear part and of every partial product, the scale of its errors.
    ld linear_scale = 1;
    /// sum_k (prod_{m<k} ||A_m||_2) |t_k|: the same for the world's translation column (the
    /// translation of local k is carried to world space by the linear parts above it).
    ld translation_scale = 0;
    std::size_t depth = 0;  ///< number of ancestors
};

/// Walks the parent indices from node i up to its root, then multiplies the locals from the
/// root down in long double (no recursion, no caching: every node's path on its own).
template <class L>
path_reference reference_world(const std::uint32_t* parents, const L* locals, std::size_t i) {
    std::vector<std::size_t> path;
    for (std::size_t q = i; q != xform::no_index; q = parents[q]) path.push_back(q);
    path_reference r;
    r.depth = path.size() - 1;
    for (std::size_t k = path.size(); k-- > 0;) {
        const lmat4 l = local_lmat4(locals[path[k]]);
        r.world = r.world * l;
        r.translation_scale += r.linear_scale * length(translation_of(l));
        r.linear_scale *= linear_norm(l);
    }
    return r;
}

/// The error of the affine matrix m against ref: the largest entry error of the linear part over
/// linear_scale, of the translation over translation_scale (a zero scale must be exact), and the
/// last row must be exactly ref's (infinity otherwise); NaN anywhere gives NaN.
template <class T>
ld affine_rel_err(const lmat4& ref, ld linear_scale, ld translation_scale, const xform::mat4<T>& m) {
    ld e = 0;
    auto add = [&e](ld d, ld scale) {
        if (d == 0) return;
        e = max_nan(e, scale > 0 ? d / scale : std::numeric_limits<ld>::infinity());
    };
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const ld d = std::fabs(static_cast<ld>(m[j][i]) - ref.c[j][i]);
            add(d, i == 3 ? 0 : (j == 3 ? translation_scale : linear_scale));
        }
    return e;
}

/// max_ij |m_ij - ref_ij| / scale_ij (an entry with zero scale must be exact: infinity
/// otherwise); NaN anywhere gives NaN.
template <class T>
ld max_rel_err(const lmat4& ref, const lmat4& scale, const xform::mat4<T>& m) {
    ld e = 0;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const ld d = std::fabs(static_cast<ld>(m[j][i]) - ref.c[j][i]);
            if (d == 0) continue;
            e = max_nan(e, scale.c[j][i] > 0 ? d / scale.c[j][i] : std::numeric_limits<ld>::infinity());
        }
    return e;
}

}  // namespace xt

#endif  // XFORM_TEST_HIERARCHY_REFERENCE_HPP
