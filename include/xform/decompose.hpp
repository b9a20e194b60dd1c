// xform: decomposition of a 4x4 transform into translation, rotation, scale, shear and
// perspective, and its exact inverse, recomposition.
//
// The factorization, for column vectors (applied right to left, S first):
//
//     M = P * T * R * H * S
//
//   S  scale        diag(scale.x, scale.y, scale.z)
//   H  shear        upper unit triangular, rows [1 xy xz; 0 1 yz; 0 0 1]: `shear_factors` of
//                   affine.hpp (slide 6: xy adds xy * y to x) with yx = zx = zy = 0
//   R  rotation     a unit quaternion
//   T  translation  the last column
//   P  perspective  rows [I 0; p^T w] with (p, w) = `perspective`; (0, 0, 0, 1) for affine M
//
// The linear part L = R H S is factored as L = Q U, Q orthonormal and U upper triangular, by
// Gram-Schmidt over the columns of L in the order x, y, z: Thomas, "Decomposing a matrix into
// simple transformations", Graphics Gems II (1991), the algorithm of GLM's `decompose`, with a
// second orthogonalization pass ("twice is enough": Q stays orthonormal to a few eps however
// sheared L is) and a defined result for zero scale. The scale of axis i is the length of the
// part of column i perpendicular to the earlier columns; the shear factors are U's off-diagonal
// entries divided by the scale of their column (H = U S^-1).
//
// Policies (each tested, tests/test_decompose.cpp; the GLM differences are in
// docs/glm.md (its decompose.hpp section)):
//  - Negative determinant: a reflection cannot be a rotation, so one scale takes the sign.
//    `reflection_policy` says which; the default is the z scale (the last axis of the
//    Gram-Schmidt order, so x and y keep their directions). GLM negates all three scales
//    (`reflection_policy::negate_all`). A TRS built with scale (1, 1, -1) comes back as it was;
//    one built with (-1, 1, 1) comes back as (1, 1, -1) with a rotation by pi more: the same
//    matrix, as every policy gives.
//  - Zero scale: a column that is zero, or that lies in the span of the earlier columns to within
//    tol_eps * eps of its own length, gets scale 0, shear factors 0 in its column, and status
//    `singular`. The rotation is still a unit quaternion: the missing axes complete a
//    right-handed orthonormal basis (the cross product of the other two; with two missing, a
//    fixed perpendicular). A TRS with one zero scale keeps its rotation exactly; with two or
//    three zero scales the rotation is not recoverable. recompose gives M back when the singular
//    columns are zero (what a zero scale makes); a nonzero column parallel to others has no
//    R H S form and loses its part along them.
//  - Status priority: not_finite, then not_affine, then singular, then ok.
#ifndef XFORM_DECOMPOSE_HPP
#define XFORM_DECOMPOSE_HPP

#include <cmath>
#include <limits>

#include "affine.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "rotation.hpp"

XFORM_NAMESPACE_BEGIN

/// What a decomposition found about its matrix.
enum class decompose_status : unsigned char {
    ok,          ///< every part exact; recompose(parts) == m to within rounding
    singular,    ///< a zero scale (a column zero or dependent on earlier ones): see decompose.hpp
    not_affine,  ///< `decompose` only: the last row is not (0, 0, 0, 1); parts are of the top rows
    not_finite,  ///< NaN or infinity in m: every part is NaN
};

/// Which scale takes the sign of a negative determinant (see decompose.hpp).
enum class reflection_policy : unsigned char {
    negate_z,         ///< the z scale (default)
    negate_x,         ///< the x scale
    negate_y,         ///< the y scale
    negate_smallest,  ///< the scale of smallest magnitude; ties go to the later axis (z, then y)
    negate_all,       ///< all three, with the rotation by pi more (GLM's `decompose`)
};

/// The parts of M = P * T * R * H * S (see decompose.hpp). Default: the identity.
template <class T>
struct decomposition {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    vec3<T> translation{};
    quat<T> rotation{};                      ///< unit; w >= 0
    vec3<T> scale = vec3<T>(T(1));           ///< signed as the reflection policy says
    shear_factors<T> shear{};                ///< xy, xz, yz; yx = zx = zy = 0 from decompose
    vec4<T> perspective{T(0), T(0), T(0), T(1)};  ///< the last row of P: (p, w)
    decompose_status status = decompose_status::ok;

    /// True when status is `ok`.
    [[nodiscard]] XFORM_HD constexpr bool ok() const noexcept { return status == decompose_status::ok; }
};

namespace detail {
// L = Q U by Gram-Schmidt over the columns, two passes. q[c] is column c of Q; u[c][r] is
// U's element in row r, column c (column-major, as mat3). A dependent column c has u[c][c] == 0,
// and is left out of the later projections; the basis is completed afterwards.
template <class T>
struct gram_schmidt_qr {
    mat3<T> q;
    mat3<T> u = mat3<T>::zero();
    bool dependent[3] = {false, false, false};
    int n_dependent = 0;
};

// A unit vector perpendicular to the unit vector n: n crossed with the axis of n's smallest
// component (the best conditioned choice), normalized.
template <class T>
XFORM_HD inline vec3<T> any_perpendicular(const vec3<T>& n) noexcept {
    const vec3<T> a = cwise_abs(n);
    const vec3<T> e = (a.x <= a.y && a.x <= a.z) ? vec3<T>::unit_x() : (a.y <= a.z ? vec3<T>::unit_y() : vec3<T>::unit_z());
    return normalize(cross(n, e));
}

template <class T>
XFORM_HD inline gram_schmidt_qr<T> qr_decompose(const mat3<T>& l, T tol) noexcept {
    gram_schmidt_qr<T> f;
    for (int c = 0; c < 3; ++c) {
        // A column whose squared length under- or overflows is scaled by a power of two (exact)
        // so that its largest entry is in [1/2, 1): the projections of a column of subnormal
        // length would round away its bits, and Q would not be orthonormal. U's column c is
        // scaled back below. Other columns take no scaling (e == 0), bitwise as before.
        vec3<T> v = l[c];
        int e = 0;
        if (!detail::sq_norm_safe(dot(v, v))) {
            const T m = max_abs(v);
            if (m > T(0) && m <= detail::limits<T>::max()) {
                static_cast<void>(std::frexp(m, &e));
                v = vec3<T>(std::ldexp(v.x, -e), std::ldexp(v.y, -e), std::ldexp(v.z, -e));
            }
        }
        const T n = length(v);
        for (int pass = 0; pass < 2; ++pass)
            for (int r = 0; r < c; ++r) {
                if (f.dependent[r]) continue;
                const T d = dot(f.q[r], v);
                f.u[c][r] += d;
                v -= f.q[r] * d;
            }
        const T s = length(v);
        T scale = s;
        if (e != 0) {
            for (int r = 0; r < c; ++r) f.u[c][r] = std::ldexp(f.u[c][r], e);
            scale = std::ldexp(s, e);  // 0 where the column's own scale underflows T
        }
        if (s > tol * n && scale > T(0)) {
            f.q[c] = normalize(v);
            f.u[c][c] = scale;
        } else {
            f.dependent[c] = true;
            ++f.n_dependent;
        }
    }
    // Complete a right-handed orthonormal basis: (i, j, k) cyclic, q_i = q_j x q_k.
    if (f.n_dependent == 1) {
        const int i = f.dependent[0] ? 0 : (f.dependent[1] ? 1 : 2);
        f.q[i] = normalize(cross(f.q[(i + 1) % 3], f.q[(i + 2) % 3]));
    } else if (f.n_dependent == 2) {
        const int j = !f.dependent[0] ? 0 : (!f.dependent[1] ? 1 : 2);
        const int k1 = (j + 1) % 3, k2 = (j + 2) % 3;
        f.q[k1] = any_perpendicular(f.q[j]);
        f.q[k2] = cross(f.q[j], f.q[k1]);
    } else if (f.n_dependent == 3) {
        f.q = mat3<T>::identity();
    }
    return f;
}

// Applies the reflection policy to a QR with det(Q) < 0 and no dependent column: negates the
// chosen columns of Q and rows of U (Q D D U == Q U with D = D^-1 a sign matrix).
template <class T>
XFORM_HD inline void apply_reflection_policy(gram_schmidt_qr<T>& f, reflection_policy policy) noexcept {
    bool flip[3] = {false, false, false};
    switch (policy) {
    case reflection_policy::negate_x: flip[0] = true; break;
    case reflection_policy::negate_y: flip[1] = true; break;
    case reflection_policy::negate_all: flip[0] = flip[1] = flip[2] = true; break;
    case reflection_policy::negate_smallest: {
        int i = 2;
        if (f.u[1][1] < f.u[i][i]) i = 1;
        if (f.u[0][0] < f.u[i][i]) i = 0;
        flip[i] = true;
        break;
    }
    case reflection_policy::negate_z:
    default: flip[2] = true; break;
    }
    for (int i = 0; i < 3; ++i) {
        if (!flip[i]) continue;
        f.q[i] = -f.q[i];
        for (int c = i; c < 3; ++c) f.u[c][i] = -f.u[c][i];
    }
}

// Fills the rotation, scale and shear of `d` from the linear part l; returns the QR used (after
// the reflection policy), for the perspective solve.
template <class T>
XFORM_HD inline gram_schmidt_qr<T> decompose_linear(const mat3<T>& l, reflection_policy policy, T tol,
                                                    decomposition<T>& d) noexcept {
    gram_schmidt_qr<T> f = qr_decompose(l, tol);
    if (f.n_dependent == 0 && dot(f.q[0], cross(f.q[1], f.q[2])) < T(0)) apply_reflection_policy(f, policy);
    d.rotation = to_quat(f.q);
    d.scale = vec3<T>(f.u[0][0], f.u[1][1], f.u[2][2]);
    d.shear = shear_factors<T>{};
    if (!f.dependent[1]) d.shear.xy = f.u[1][0] / f.u[1][1];
    if (!f.dependent[2]) {
        d.shear.xz = f.u[2][0] / f.u[2][2];
        d.shear.yz = f.u[2][1] / f.u[2][2];
    }
    if (f.n_dependent > 0) d.status = decompose_status::singular;
    return f;
}

template <class T>
XFORM_HD inline decomposition<T> nan_decomposition() noexcept {
    const T n = detail::limits<T>::quiet_NaN();
    decomposition<T> d;
    d.translation = vec3<T>(n);
    d.rotation = quat<T>(vec3<T>(n), n);
    d.scale = vec3<T>(n);
    d.shear.xy = d.shear.xz = d.shear.yz = n;
    d.perspective = vec4<T>(n);
    d.status = decompose_status::not_finite;
    return d;
}

// True when the last row of m is (0, 0, 0, 1) to within tol in each entry (absolute).
template <class T>
XFORM_HD inline bool last_row_is_affine(const mat4<T>& m, T tol) noexcept {
    return std::fabs(m[0].w) <= tol && std::fabs(m[1].w) <= tol && std::fabs(m[2].w) <= tol && std::fabs(m[3].w - T(1)) <= tol;
}
} // namespace detail

/// Decomposes an affine transform: m = T * R * H * S (translation, rotation, shear, scale; see
/// decompose.hpp for the factorization, the reflection policy and the zero-scale policy).
/// perspective is (0, 0, 0, 1). `tol_eps` (in eps of T) is the relative tolerance for a column
/// to count as dependent (zero scale), and the absolute one for the last row to count as
/// (0, 0, 0, 1). Status: `not_finite` (every part NaN) for NaN or infinity in m; `not_affine`
/// when the last row is not (0, 0, 0, 1), the parts then describing the top three rows with the
/// last row read as (0, 0, 0, 1) (use `decompose_projective` to keep it); `singular` for a zero
/// scale; otherwise `ok`, and recompose(decompose(m)) == m to within a few eps of max |m_ij| (3
/// measured). The rotation is within 8 eps of a long double factorization (asserted; up to 2.5
/// measured for shears up to 1 and for unsheared scales 1e-3 .. 1e3, 5 for shears up to 10);
/// scale and shear within (4 + 2 h) eps times kappa = max_j |column j| / |scale j| for shears up
/// to h (asserted): the earlier axes are tilted out of their span by 2 u kappa_j (the first
/// Gram-Schmidt pass's rounding, u = eps / 2), which a column's component along them, |h| times
/// its scale, turns into error (1.4 measured without shear, 4.64 at h = 10).
template <class T>
[[nodiscard]] XFORM_HD inline decomposition<T> decompose(const mat4<T>& m, reflection_policy policy = reflection_policy::negate_z,
                                                         type_identity_t<T> tol_eps = 16) noexcept {
    if (!is_finite(m)) return detail::nan_decomposition<T>();
    const T tol = tol_eps * detail::limits<T>::epsilon();
    decomposition<T> d;
    d.translation = m[3].xyz();
    detail::decompose_linear(linear_part(m), policy, tol, d);
    if (!detail::last_row_is_affine(m, tol)) d.status = decompose_status::not_affine;
    return d;
}

/// Decomposes a projective transform: m = P * T * R * H * S, where P = [I 0; p^T w] holds the
/// last row of m as seen through the affine part A = T R H S (the top three rows of m, last row
/// (0, 0, 0, 1)): (p, w) = A^-T (last row of m), solved through the QR factors. No division by
/// m33 (GLM divides m by m33 first, so it fails for every perspective projection, where
/// m33 == 0, and its parts describe m / m33). An affine m gives the same parts as `decompose`.
/// Status: `not_finite` as for `decompose`; `singular` for a zero scale, when (p, w) keeps only
/// the part of the last row that A can reproduce; otherwise `ok` and recompose gives m back.
template <class T>
[[nodiscard]] XFORM_HD inline decomposition<T> decompose_projective(const mat4<T>& m,
                                                                    reflection_policy policy = reflection_policy::negate_z,
                                                                    type_identity_t<T> tol_eps = 16) noexcept {
    if (!is_finite(m)) return detail::nan_decomposition<T>();
    const T tol = tol_eps * detail::limits<T>::epsilon();
    decomposition<T> d;
    d.translation = m[3].xyz();
    const detail::gram_schmidt_qr<T> f = detail::decompose_linear(linear_part(m), policy, tol, d);
    // L^T p = r with L = Q U: U^T y = r by forward substitution, then p = Q y.
    const vec3<T> r(m[0].w, m[1].w, m[2].w);
    vec3<T> y;
    for (int c = 0; c < 3; ++c) {
        if (f.dependent[c]) continue;  // y_c = 0: the part of r that A cannot reproduce is lost
        T s = r[c];
        for (int k = 0; k < c; ++k) s -= f.u[c][k] * y[k];
        y[c] = s / f.u[c][c];
    }
    const vec3<T> p = f.q * y;
    d.perspective = vec4<T>(p, m[3].w - dot(p, d.translation));
    return d;
}

/// The matrix P * T * R * H * S of `parts` (see decompose.hpp): the inverse of `decompose` and
/// `decompose_projective`. Reads all six shear factors (decompose returns yx = zx = zy = 0), and
/// rotates by to_mat3(rotation), so a non-unit quaternion is normalized and the zero quaternion
/// is the identity. With perspective (0, 0, 0, 1) the last row is exactly (0, 0, 0, 1).
/// NaN in any part gives NaN in the entries it reaches.
template <class T>
[[nodiscard]] XFORM_HD inline mat4<T> recompose(const decomposition<T>& parts) noexcept {
    const mat3<T> h = linear::shearing(parts.shear);
    const mat3<T> l = to_mat3(parts.rotation) * mat3<T>(h[0] * parts.scale.x, h[1] * parts.scale.y, h[2] * parts.scale.z);
    const vec3<T>& t = parts.translation;
    const vec4<T>& p = parts.perspective;
    if (p.x == T(0) && p.y == T(0) && p.z == T(0) && p.w == T(1))
        return {vec4<T>(l[0], T(0)), vec4<T>(l[1], T(0)), vec4<T>(l[2], T(0)), vec4<T>(t, T(1))};
    const vec3<T> pv = p.xyz();
    return {vec4<T>(l[0], dot(pv, l[0])), vec4<T>(l[1], dot(pv, l[1])), vec4<T>(l[2], dot(pv, l[2])),
            vec4<T>(t, dot(pv, t) + p.w)};
}

XFORM_NAMESPACE_END

#endif // XFORM_DECOMPOSE_HPP
