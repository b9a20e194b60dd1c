// xform: TRS transforms, as engines keep them. `trs<T>` is a translation, a unit quaternion and
// a per-axis scale: x -> T R S x, scale first, then rotation, then translation (the 4x4
// [R diag(s), t; 0 1]).
//
// TRS transforms are not closed under composition: T_a R_a S_a T_b R_b S_b has the linear part
// R_a S_a R_b S_b, which is R S only when S_a commutes with R_b (S_a uniform, or R_b mapping the
// axes onto axes, up to sign, where S_a's factors are unequal); otherwise it is sheared. So
// there is no `operator*`: `compose` returns the exact product as a matrix, and `compose_approx`
// a TRS with a flag that says whether it is exact. Likewise the inverse S^-1 R^-1 T^-1 is a TRS
// only when S^-1 commutes with R^-1: `inverse_mat4` is always exact, `try_inverse` returns a TRS
// when one exists.
//
// Layout: translation, rotation (x, y, z, w), scale, no padding; trivially copyable, standard
// layout, an aggregate: `trs<float>{t, q, s}`. Default construction gives the identity
// (scale (1, 1, 1)).
#ifndef XFORM_TRS_HPP
#define XFORM_TRS_HPP

#include <cmath>
#include <limits>
#include <optional>

#include "decompose.hpp"
#include "interpolate.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "rotation.hpp"

XFORM_NAMESPACE_BEGIN

/// Translation, rotation and scale: x -> translation + rotation * (scale (*) x).
template <class T>
struct trs {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    vec3<T> translation{};
    quat<T> rotation{};  ///< unit quaternion
    vec3<T> scale = vec3<T>(T(1));

    /// The identity: no translation, no rotation, scale (1, 1, 1).
    [[nodiscard]] XFORM_HD static constexpr trs identity() noexcept { return {}; }
};

using trsf = trs<float>;
using trsd = trs<double>;

/// The result of `to_trs`: the TRS, the status of the decomposition it came from, and whether the
/// matrix had shear, which a TRS cannot hold and `value` drops.
template <class T>
struct trs_result {
    trs<T> value;
    decompose_status status = decompose_status::ok;
    bool sheared = false;
    /// True when value reproduces the matrix: status `ok` and no shear.
    [[nodiscard]] XFORM_HD constexpr bool exact() const noexcept { return status == decompose_status::ok && !sheared; }
};

/// The result of `compose_approx`: a TRS, and whether it is the exact product.
template <class T>
struct trs_compose_result {
    trs<T> value;
    bool exact = true;
};

// ---- applying -------------------------------------------------------------------------------

/// The point p transformed: t + R (s (*) p).
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> transform_point(const trs<T>& a, const vec3<T>& p) noexcept {
    return rotate(a.rotation, cwise_mul(a.scale, p)) + a.translation;
}

/// The direction v transformed: R (s (*) v); translation does not apply.
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> transform_vector(const trs<T>& a, const vec3<T>& v) noexcept {
    return rotate(a.rotation, cwise_mul(a.scale, v));
}

/// The normal n transformed by the inverse transpose of R S: R (n / s), so it stays
/// perpendicular to transformed tangents. Not normalized. A zero scale divides by zero (IEEE:
/// infinities or NaN): such a transform flattens space and has no normal matrix.
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> transform_normal(const trs<T>& a, const vec3<T>& n) noexcept {
    return rotate(a.rotation, cwise_div(n, a.scale));
}

// ---- matrices -------------------------------------------------------------------------------

/// The 4x4 matrix [R diag(s), t; 0 1]: column i is s_i times column i of R = to_mat3(rotation)
/// (a slightly non-unit quaternion still gives a rotation; the zero quaternion gives R = I).
template <class T>
[[nodiscard]] XFORM_HD inline mat4<T> to_mat4(const trs<T>& a) noexcept {
    const mat3<T> r = to_mat3(a.rotation);
    return {vec4<T>(r[0] * a.scale.x, T(0)), vec4<T>(r[1] * a.scale.y, T(0)), vec4<T>(r[2] * a.scale.z, T(0)),
            vec4<T>(a.translation, T(1))};
}

/// The TRS of an affine matrix through `decompose` (decompose.hpp: Gram-Schmidt, with its
/// reflection policy, by default the z scale takes the sign of a negative determinant). The
/// result carries decompose's status (`singular` for a zero scale, with a unit rotation;
/// `not_affine`; `not_finite` with NaN parts), and `sheared` when a shear factor exceeds
/// tol_eps * eps in magnitude: the shear is dropped, and value is then the TRS that maps the
/// x axis exactly, the y axis within the xy plane, and keeps the volume.
template <class T>
[[nodiscard]] XFORM_HD inline trs_result<T> to_trs(const mat4<T>& m, reflection_policy policy = reflection_policy::negate_z,
                                                   type_identity_t<T> tol_eps = 16) noexcept {
    const decomposition<T> d = decompose(m, policy, tol_eps);
    const T tol = tol_eps * detail::limits<T>::epsilon();
    trs_result<T> r;
    r.value = trs<T>{d.translation, d.rotation, d.scale};
    r.status = d.status;
    r.sheared = !(std::fabs(d.shear.xy) <= tol && std::fabs(d.shear.xz) <= tol && std::fabs(d.shear.yz) <= tol) &&
                d.status != decompose_status::not_finite;
    return r;
}

/// The exact inverse as a matrix: [S^-1 R^T, -S^-1 R^T t; 0 1], for any nonzero scale, uniform
/// or not. A zero scale divides by zero (IEEE: infinities or NaN). For a unit quaternion.
template <class T>
[[nodiscard]] XFORM_HD inline mat4<T> inverse_mat4(const trs<T>& a) noexcept {
    const mat3<T> rt = transpose(to_mat3(a.rotation));
    const vec3<T> inv_s = cwise_div(vec3<T>(T(1)), a.scale);
    const mat3<T> l(cwise_mul(inv_s, rt[0]), cwise_mul(inv_s, rt[1]), cwise_mul(inv_s, rt[2]));  // S^-1 R^T
    return {vec4<T>(l[0], T(0)), vec4<T>(l[1], T(0)), vec4<T>(l[2], T(0)), vec4<T>(-(l * a.translation), T(1))};
}

namespace detail {
// The diagonal of R^T diag(s) R when that matrix is diagonal to within tol * max|s| off the
// diagonal (diag(s) commutes with R up to the permutation R makes), else nothing. Uniform s
// (exactly equal factors) gives s itself.
template <class T>
XFORM_HD inline std::optional<vec3<T>> conjugated_diagonal(const mat3<T>& r, const vec3<T>& s, T tol) noexcept {
    if (s.x == s.y && s.y == s.z) return s;
    // m = R^T diag(s) R: m_ij = sum_k r_ki r_kj s_k (r_ki is row k, column i: r[i][k]).
    T m[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[i][j] = r[i].x * r[j].x * s.x + r[i].y * r[j].y * s.y + r[i].z * r[j].z * s.z;
    const T bound = tol * max_abs(s);
    if (!(std::fabs(m[0][1]) <= bound && std::fabs(m[0][2]) <= bound && std::fabs(m[1][2]) <= bound)) return std::nullopt;
    return vec3<T>(m[0][0], m[1][1], m[2][2]);
}
} // namespace detail

/// The inverse as a TRS, when there is one: with R' = R^-1, S^-1 R^-1 = R' S' needs
/// S' = R S^-1 R^T diagonal, which holds when the scale is uniform (then S' = S^-1 exactly) or
/// when R maps the axes of unequal scale onto axes (S' is S^-1 permuted), to within tol_eps * eps
/// relative. Then (t', q', s') = (-S^-1 R^T t, conj(q), diag(S')), the exact inverse up to
/// rounding. Otherwise (the inverse is sheared), a zero scale, or NaN or infinity: an empty
/// optional; `inverse_mat4` gives the exact inverse as a matrix. For a unit quaternion.
template <class T>
[[nodiscard]] XFORM_HD inline std::optional<trs<T>> try_inverse(const trs<T>& a, type_identity_t<T> tol_eps = 16) noexcept {
    if (!is_finite(a.translation) || !is_finite(a.rotation) || !is_finite(a.scale)) return std::nullopt;
    if (a.scale.x == T(0) || a.scale.y == T(0) || a.scale.z == T(0)) return std::nullopt;
    const vec3<T> inv_s = cwise_div(vec3<T>(T(1)), a.scale);
    const quat<T> c = conjugate(a.rotation);
    // S' = R S^-1 R^T = R'^T S^-1 R' with R' = R^T.
    const std::optional<vec3<T>> d = detail::conjugated_diagonal(to_mat3(c), inv_s, tol_eps * detail::limits<T>::epsilon());
    if (!d) return std::nullopt;
    return trs<T>{-cwise_mul(inv_s, rotate(c, a.translation)), c, *d};
}

// ---- composition ----------------------------------------------------------------------------

/// The exact composition as a matrix, b applied first: to_mat4(a) * to_mat4(b). Always exact (a
/// TRS product is sheared in general, see trs.hpp), for any scales.
template <class T>
[[nodiscard]] XFORM_HD inline mat4<T> compose(const trs<T>& a, const trs<T>& b) noexcept {
    return to_mat4(a) * to_mat4(b);
}

/// The composition as a TRS, b applied first, with `exact` saying whether it is the product.
/// Exact when S_a commutes with R_b up to a permutation, i.e. R_b^T S_a R_b is diagonal within
/// tol_eps * eps * max|s_a| (uniform s_a, or R_b mapping axes of unequal scale onto axes): then
/// (t_a + R_a (s_a (*) t_b), q_a q_b, diag(R_b^T S_a R_b) (*) s_b), signs of the scales kept.
/// Otherwise `exact` is false and value is `to_trs(compose(a, b)).value`: the exact translation,
/// and the rotation and scale of the product's decomposition with its shear dropped (it maps the
/// x axis of b exactly; points elsewhere move by up to the shear times their distance). NaN in
/// gives NaN parts.
template <class T>
[[nodiscard]] XFORM_HD inline trs_compose_result<T> compose_approx(const trs<T>& a, const trs<T>& b,
                                                                  type_identity_t<T> tol_eps = 16) noexcept {
    const std::optional<vec3<T>> d =
        detail::conjugated_diagonal(to_mat3(b.rotation), a.scale, tol_eps * detail::limits<T>::epsilon());
    if (d) {
        return {trs<T>{a.translation + rotate(a.rotation, cwise_mul(a.scale, b.translation)), a.rotation * b.rotation,
                       cwise_mul(*d, b.scale)},
                true};
    }
    return {to_trs(compose(a, b), reflection_policy::negate_z, tol_eps).value, false};
}

// ---- interpolation and comparison ------------------------------------------------------------

/// Interpolation from a (t = 0) to b (t = 1): lerp of translation and scale, slerp of the rotation
/// (shortest path), each on its own. Scale is interpolated linearly (a scale through zero
/// flattens on the way); t outside [0, 1] extrapolates. Edges as for `slerp` and `lerp`.
template <class T>
[[nodiscard]] XFORM_HD inline trs<T> interpolate(const trs<T>& a, const trs<T>& b, type_identity_t<T> t) noexcept {
    return {lerp(a.translation, b.translation, t), slerp(a.rotation, b.rotation, t), lerp(a.scale, b.scale, t)};
}

/// True when the parts agree to within tol_eps epsilons: the same rotation up to sign
/// (`same_rotation`), translations and scales `approx_equal`. Compares parts, not matrices: a
/// scale of (-1, -1, 1) with a rotation differs from (1, 1, 1) with that rotation turned by pi
/// about z although the matrices are equal. NaN gives false.
template <class T>
[[nodiscard]] XFORM_HD inline bool approx_equal(const trs<T>& a, const trs<T>& b, type_identity_t<T> tol_eps = 4) noexcept {
    return same_rotation(a.rotation, b.rotation, tol_eps) && approx_equal(a.translation, b.translation, tol_eps) &&
           approx_equal(a.scale, b.scale, tol_eps);
}

XFORM_NAMESPACE_END

#endif // XFORM_TRS_HPP
