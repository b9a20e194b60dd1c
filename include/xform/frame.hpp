// xform: frames. Rotations from bases and from an aimed axis plus a hint, the right-handed
// look-at view matrix and look rotation, the rotation of least angle taking one direction to
// another (rotation_between), and the nearest rotation to a general 3x3 matrix: the
// polar factor by Newton's iteration (Higham 1986), a 3x3 SVD by one-sided Jacobi (Hestenes
// 1958), the polar decomposition, and Gram-Schmidt orthonormalization for comparison.
//
// Conventions. A basis matrix has the axes' images as columns. The camera of a view matrix looks
// down its -z axis with +y up (as GLM's lookAtRH and every right-handed graphics API); the look
// rotation is the camera-to-world rotation of that camera: it takes -z to the forward direction
// and +y to the up direction made perpendicular to forward (as GLM's quatLookAtRH), and
// look_at(eye, target, up) == [R^T, -R^T eye; 0 1] with R = look_rotation(target - eye, up).
//
// Degenerate input. A hint (up) parallel to the aimed direction to working precision (sin of
// the angle between them at most 16 eps), or zero, is replaced by the image of the local hint
// axis under the rotation of least angle that takes the local aimed axis to the aimed
// direction: for look_rotation with up = +y, looking straight down (forward -y) gives camera up
// -z and straight up gives +z, the limits reached by tilting a camera that looks down -z. A zero
// aimed direction (eye == target) gives the identity rotation. A NaN or infinite component in
// any argument gives NaN in every element. Matrix functions: the zero matrix gives the identity
// rotation; rank-deficient matrices go through the SVD, whose basis is completed, so finite input
// never gives NaN.
//
// Accuracy (measured against long double, see tests/test_frame.cpp): orthogonality of every
// rotation returned, max |(R^T R - I)_ij|, within 1.5 eps (1.6 for mat3_rotation_between; 3
// demanded); nearest_rotation within 1 eps times its condition number 2 sigma_1 / (sigma_2 +
// sigma_3) of the long double nearest rotation, and nearest_rotation_svd within 1.6 eps times it
// of nearest_rotation; rotation_between (tests/test_rotation_between.cpp) maps a within 3.1 eps
// of b with |1 - |q|| within 1.6 eps in every regime, near-antiparallel included.
#ifndef XFORM_FRAME_HPP
#define XFORM_FRAME_HPP

#include <cmath>
#include <limits>

#include "mat.hpp"
#include "quat.hpp"
#include "rotation.hpp"

XFORM_NAMESPACE_BEGIN

// ---- results -----------------------------------------------------------------------------------

/// A singular value decomposition m = u * diag(sigma) * transpose(v) of a 3x3 matrix.
template <class T>
struct svd_result {
    mat3<T> u;      ///< orthogonal; left singular vectors as columns; det u = sign(det m), +1 when m is singular
    vec3<T> sigma;  ///< singular values, sigma.x >= sigma.y >= sigma.z >= 0
    mat3<T> v;      ///< a proper rotation (det +1); right singular vectors as columns
};

/// A polar decomposition m = rotation * stretch.
template <class T>
struct polar_result {
    mat3<T> rotation;  ///< the proper rotation nearest to m (det +1)
    mat3<T> stretch;   ///< symmetric; positive semidefinite when det m >= 0
};

namespace detail {

template <class T>
XFORM_HD constexpr mat3<T> frame_nan_mat3() noexcept {
    const T n = detail::limits<T>::quiet_NaN();
    return {vec3<T>(n), vec3<T>(n), vec3<T>(n)};
}

// One Newton-Schulz step X <- X (3 I - X^T X) / 2 = X - X F / 2 with F = X^T X - I, for X
// orthogonal to within a few eps: F is formed directly (its entries are small, so their rounding
// is too), which brings the orthogonality error of X down to the rounding of its own entries.
// Keeps the sign of det X and, to first order, the polar factor.
template <class T>
XFORM_HD constexpr mat3<T> frame_polish_orthogonal(const mat3<T>& x) noexcept {
    const T f00 = dot(x[0], x[0]) - T(1), f11 = dot(x[1], x[1]) - T(1), f22 = dot(x[2], x[2]) - T(1);
    const T f01 = dot(x[0], x[1]), f02 = dot(x[0], x[2]), f12 = dot(x[1], x[2]);
    const T h = T(0.5);
    return {x[0] - (x[0] * f00 + x[1] * f01 + x[2] * f02) * h,  //
            x[1] - (x[0] * f01 + x[1] * f11 + x[2] * f12) * h,  //
            x[2] - (x[0] * f02 + x[1] * f12 + x[2] * f22) * h};
}

// Below this sine of the angle between a unit direction and a unit hint the hint carries no
// information: the computed cross product is then mostly rounding (about 3.5 eps).
template <class T>
XFORM_HD constexpr T frame_parallel_tolerance() noexcept {
    return T(16) * detail::limits<T>::epsilon();
}

// R s for the rotation R of least angle taking the unit vector a to the unit vector b, where s is
// a unit vector perpendicular to a. Rodrigues with v = a x b, c = a . b and |v|^2 = (1 - c)(1 + c):
// R s = c s + v x s + v (v . s) / (1 + c). For c < 0 the last term is v_hat (v_hat . s) (1 - c),
// free of the cancellation in 1 + c. b == -a exactly (v == 0) gives s: the rotation by pi about s.
template <class T>
XFORM_HD inline vec3<T> frame_least_rotation_apply(const vec3<T>& a, const vec3<T>& b, const vec3<T>& s) noexcept {
    const vec3<T> v = cross(a, b);
    const T c = dot(a, b);
    if (c >= T(0)) return s * c + cross(v, s) + v * (dot(v, s) / (T(1) + c));
    const T n = length(v);
    if (n == T(0)) return s;
    const vec3<T> vh = v / n;
    return s * c + cross(v, s) + vh * (dot(vh, s) * (T(1) - c));
}

// The rotation whose column P is the unit vector p, whose column S is the unit vector
// perpendicular to p in the plane of p and hint (on hint's side), and whose remaining column
// completes a right-handed basis. A hint parallel to p (or zero) is replaced as the header
// comment says. p must be unit and finite; hint finite.
template <int P, int S, class T>
XFORM_HD inline mat3<T> frame_aim_unit(const vec3<T>& p, const vec3<T>& hint) noexcept {
    static_assert(P >= 0 && P < 3 && S >= 0 && S < 3 && P != S, "xform: two different axes");
    constexpr int Q = 3 - P - S;
    // (P, S, Q) cyclic: column Q = p x s and s = q x p; otherwise column Q = s x p and s = p x q.
    constexpr bool cyclic = S == (P + 1) % 3;
    const vec3<T> h = normalize(hint);
    vec3<T> q = cyclic ? cross(p, h) : cross(h, p);
    if (!(length(q) > frame_parallel_tolerance<T>())) {
        vec3<T> ep, es;
        ep[P] = T(1);
        es[S] = T(1);
        const vec3<T> h2 = frame_least_rotation_apply(ep, p, es);
        q = cyclic ? cross(p, h2) : cross(h2, p);
    }
    q = normalize(q - p * dot(p, q));  // |p . q| ~ eps, however small the angle to the hint was
    const vec3<T> s = cyclic ? cross(q, p) : cross(p, q);
    mat3<T> r;
    r[P] = p;
    r[S] = s;
    r[Q] = q;
    return frame_polish_orthogonal(r);  // the norms of p, s and q carry 1 to 2 eps each
}

// The edges shared by every aimed frame: NaN or infinity anywhere gives NaN, a zero direction
// gives the identity, then frame_aim_unit on the normalized direction.
template <int P, int S, class T>
XFORM_HD inline mat3<T> frame_aim(const vec3<T>& dir, const vec3<T>& hint) noexcept {
    if (!is_finite(dir) || !is_finite(hint)) return frame_nan_mat3<T>();
    const vec3<T> p = normalize(dir);
    if (p.x == T(0) && p.y == T(0) && p.z == T(0)) return mat3<T>::identity();
    return frame_aim_unit<P, S>(p, hint);
}

// Squared Frobenius norm (entries of moderate size: no scaling).
template <class T>
XFORM_HD constexpr T frame_fro2(const mat3<T>& m) noexcept {
    return dot(m[0], m[0]) + dot(m[1], m[1]) + dot(m[2], m[2]);
}

// m * 2^-e, exact, with e chosen so that the largest |entry| lies in [1, 2). Precondition: m
// finite and not zero.
template <class T>
XFORM_HD inline mat3<T> frame_scale_pow2(const mat3<T>& m, int& e) noexcept {
    mat3<T> n = m;
    int k = std::ilogb(max_abs(m));
    e = k;
    if (k < std::numeric_limits<T>::min_exponent - 1) {  // subnormal: 2^-k is not representable
        n = n * std::ldexp(T(1), std::numeric_limits<T>::digits);
        k += std::numeric_limits<T>::digits;
    }
    return n * std::ldexp(T(1), -k);
}

// The cofactor matrix det(x) x^-T: columns c1 x c2, c2 x c0, c0 x c1.
template <class T>
XFORM_HD constexpr mat3<T> frame_cofactor(const mat3<T>& x) noexcept {
    return {cross(x[1], x[2]), cross(x[2], x[0]), cross(x[0], x[1])};
}

/// The result of Newton's polar iteration: the iterate, the iterations taken, and whether it
/// converged (false: the determinant did not stay positive, or the iteration limit was reached).
template <class T>
struct polar_newton_result {
    mat3<T> x;
    int iterations;
    bool converged;
};

/// The largest number of Newton steps `polar_newton` takes. With Higham's scaling 9 steps
/// suffice for condition numbers up to 1e16; measured (tests/test_frame.cpp): 2 for scaled
/// rotations, at most 3 at noise 1e-3, 5 at noise 0.1, 6 for sheared, anisotropically scaled or
/// nearly singular matrices.
inline constexpr int polar_newton_max_iterations = 16;

// The orthogonal polar factor of n by Newton's iteration X <- (g X + X^-T / g) / 2 with Higham's
// (1986) Frobenius-norm scaling g = (|X^-1|_F / |X|_F)^(1/2), switched off once a step changes X
// by less than 1e-2 so that the last steps converge quadratically. Stops after the step that
// changes X by at most sqrt(eps) (max norm): the error of the next iterate is about the square
// of that, below eps / 2. Precondition: det n > 0 and n well scaled (entries about 1).
template <class T>
XFORM_HD inline polar_newton_result<T> polar_newton(const mat3<T>& n) noexcept {
    const T stop = std::sqrt(detail::limits<T>::epsilon());
    mat3<T> x = n;
    bool scaled = true;
    for (int k = 1; k <= polar_newton_max_iterations; ++k) {
        const mat3<T> cof = frame_cofactor(x);
        const T det = dot(x[0], cof[0]);
        if (!(det > T(0))) return {x, k, false};
        const T g = scaled ? std::sqrt(std::sqrt(frame_fro2(cof) / frame_fro2(x)) / det) : T(1);
        const mat3<T> next = x * (T(0.5) * g) + cof * (T(0.5) / (g * det));
        const T change = max_abs(next - x);
        x = next;
        if (change <= stop) return {x, k, true};
        if (change < T(1e-2)) scaled = false;
    }
    return {x, polar_newton_max_iterations, false};
}

// True when Newton's iteration applies to n (well scaled): det n > 0 beyond doubt (above 16 eps
// |n|_F |adj n|_F, its rounding error being about eps |n|_F |adj n|_F), and sigma_2 / sigma_1,
// estimated by |adj n|_F / |n|_F^2, above 1e-3. Newton's first step carries an error of about
// eps sigma_1 / sigma_2 into every direction, the well-determined image of the first singular
// vector included; the SVD keeps that one to eps, which matters for matrices near rank 1.
template <class T>
XFORM_HD inline bool frame_newton_applicable(const mat3<T>& n) noexcept {
    const mat3<T> cof = frame_cofactor(n);
    const T det = dot(n[0], cof[0]);
    const T n2 = frame_fro2(n), c2 = frame_fro2(cof);
    return det > T(16) * detail::limits<T>::epsilon() * std::sqrt(n2 * c2) && c2 > T(1e-6) * (n2 * n2);
}

// A unit vector perpendicular to the unit vector u: the coordinate axis least aligned with u (the
// first of x, y, z on ties) made perpendicular to u, so that u = +x gives +y.
template <class T>
XFORM_HD inline vec3<T> frame_any_perpendicular(const vec3<T>& u) noexcept {
    const T ax = std::fabs(u.x), ay = std::fabs(u.y), az = std::fabs(u.z);
    const vec3<T> e = (ax <= ay && ax <= az) ? vec3<T>::unit_x() : (ay <= az ? vec3<T>::unit_y() : vec3<T>::unit_z());
    const vec3<T> r = e - u * dot(u, e);
    return normalize(r - u * dot(u, r));
}

/// The largest number of one-sided Jacobi sweeps `svd` takes (3 rotations each); measured: at most
/// 5 before no pair needs a rotation.
inline constexpr int svd_max_sweeps = 12;

template <class T>
XFORM_HD inline void frame_swap_columns(mat3<T>& a, mat3<T>& v, vec3<T>& s, int i, int j) noexcept {
    // Swapping two columns of both a and v and negating one keeps a = n v and det v = +1.
    const vec3<T> ai = a[i], vi = v[i];
    const T si = s[i];
    a[i] = a[j];
    a[j] = -ai;
    v[i] = v[j];
    v[j] = -vi;
    s[i] = s[j];
    s[j] = si;
}

} // namespace detail

// ---- bases --------------------------------------------------------------------------------------

/// The matrix with columns x_axis, y_axis, z_axis: the linear map taking the coordinate axes to
/// them (columns are the images of the axes). No orthonormalization: any three vectors, a
/// singular or left-handed set included, are taken as they are; see `rotation_from_basis`.
template <class T>
[[nodiscard]] XFORM_HD constexpr mat3<T> basis(const vec3<T>& x_axis, const vec3<T>& y_axis, const vec3<T>& z_axis) noexcept {
    return {x_axis, y_axis, z_axis};
}

/// The rotation whose column 0 is x_dir normalized and whose column 1 is y_hint made
/// perpendicular to it (Gram-Schmidt, on y_hint's side); column 2 = column 0 x column 1. A y_hint
/// parallel to x_dir (sin of the angle at most 16 eps) or zero is replaced by the image of +y
/// under the least-angle rotation taking +x to x_dir (+y itself when x_dir is -x). A zero x_dir
/// gives the identity; a NaN or infinite component gives NaN. Orthogonality within 3 eps.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> rotation_from_xy(const vec3<T>& x_dir, const vec3<T>& y_hint) noexcept {
    return detail::frame_aim<0, 1>(x_dir, y_hint);
}

/// The rotation whose column 0 is x_dir normalized and whose column 2 is z_hint made
/// perpendicular to it; column 1 = column 2 x column 0 (the x-forward, z-up frame of robotics and
/// aerospace). Degenerate input as for `rotation_from_xy`, with +z the replaced hint axis.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> rotation_from_xz(const vec3<T>& x_dir, const vec3<T>& z_hint) noexcept {
    return detail::frame_aim<0, 2>(x_dir, z_hint);
}

/// The rotation whose column 2 is z_dir normalized and whose column 1 is y_hint made
/// perpendicular to it; column 0 = column 1 x column 2 (the +z-forward, y-up object frame).
/// Degenerate input as for `rotation_from_xy`: a parallel y_hint is replaced by the image of +y
/// under the least-angle rotation taking +z to z_dir (+y itself when z_dir is -z).
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> rotation_from_zy(const vec3<T>& z_dir, const vec3<T>& y_hint) noexcept {
    return detail::frame_aim<2, 1>(z_dir, y_hint);
}

// ---- look-at ------------------------------------------------------------------------------------

/// The camera-to-world rotation of a camera looking along `forward` with `up` as its up hint:
/// column 2 is -forward normalized (the camera looks down its -z), column 0 (right) is
/// forward x up normalized, column 1 = column 2 x column 0; so R (0, 0, -1) = forward / |forward|
/// and R (0, 1, 0) is up made perpendicular to forward. Equals GLM's quatLookAtRH(forward, up)
/// for unit forward and up not near forward (GLM needs forward unit; xform does not).
/// `up` parallel to forward (sin of the angle at most 16 eps; GLM gives NaN or a non-rotation) or
/// zero: the least-angle rotation taking -z to forward (the rotation by pi about y when forward
/// is +z), so with up = +y looking straight down gives camera up -z and straight up gives +z.
/// Zero forward gives the identity; a NaN or infinite component gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> look_rotation(const vec3<T>& forward, const vec3<T>& up) noexcept {
    return detail::frame_aim<2, 1>(-forward, up);
}

/// The unit quaternion of `look_rotation(forward, up)` (w >= 0), with the same edges: NaN in
/// gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> quat_look_rotation(const vec3<T>& forward, const vec3<T>& up) noexcept {
    return to_quat(look_rotation(forward, up));
}

/// The right-handed view matrix of a camera at `eye` looking at `target`, with `up` as its up
/// hint: [R^T, -R^T eye; 0 1] with R = look_rotation(target - eye, up); world to camera space,
/// where the camera looks down -z with +y up. Equals GLM's lookAtRH for up not near the view
/// direction. Edges as for `look_rotation`: up parallel to the view direction or zero uses its
/// fallback (GLM gives NaN); eye == target gives translation(-eye) (identity rotation); a NaN or
/// infinite component, or target - eye overflowing, gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline mat4<T> look_at(const vec3<T>& eye, const vec3<T>& target, const vec3<T>& up) noexcept {
    const mat3<T> r = look_rotation(target - eye, up);
    return {vec4<T>(r[0].x, r[1].x, r[2].x, T(0)), vec4<T>(r[0].y, r[1].y, r[2].y, T(0)),
            vec4<T>(r[0].z, r[1].z, r[2].z, T(0)), vec4<T>(-dot(r[0], eye), -dot(r[1], eye), -dot(r[2], eye), T(1))};
}

// ---- singular value decomposition ---------------------------------------------------------------

/// The singular value decomposition m = u diag(sigma) v^T by one-sided Jacobi (Hestenes 1958):
/// plane rotations applied on the right orthogonalize the columns of m (scaled by a power of two)
/// until every pair is orthogonal to eps relative to their lengths (at most `detail::svd_max_sweeps`
/// sweeps); v is their product, orthonormalized by one Newton-Schulz step; sigma are the lengths
/// of the columns of m v and u their directions, orthonormalized (Gram-Schmidt, cross product,
/// Newton-Schulz). Singular values accurate to about eps * sigma.x absolutely, without the
/// squaring of the condition number that an eigen-decomposition of m^T m costs (Demmel & Veselic
/// 1992). Measured: reconstruction within 2.1 eps * sigma.x, orthogonality of u and v within 1.5
/// eps, sigma within 1.6 eps * sigma.x. sigma sorted descending, non-negative; v a proper rotation;
/// u orthogonal with det u = sign(det m). Rank-deficient m (sigma.y or sigma.z zero to working
/// precision) gets u completed to a right-handed orthonormal basis (det u = +1 when sigma.z is at
/// most eps * sigma.x), so finite input never gives NaN; the zero matrix gives u = v = identity,
/// sigma = 0. sigma.x may overflow to infinity for entries within a factor 3 of the largest finite
/// T. NaN or infinity in any entry gives NaN everywhere.
template <class T>
[[nodiscard]] XFORM_HD inline svd_result<T> svd(const mat3<T>& m) noexcept {
    if (!is_finite(m)) {
        const mat3<T> n = detail::frame_nan_mat3<T>();
        return {n, vec3<T>(detail::limits<T>::quiet_NaN()), n};
    }
    if (max_abs(m) == T(0)) return {mat3<T>::identity(), vec3<T>(), mat3<T>::identity()};
    const T eps = detail::limits<T>::epsilon();
    int e = 0;
    const mat3<T> n = detail::frame_scale_pow2(m, e);
    mat3<T> a = n;
    mat3<T> v;
    for (int sweep = 0; sweep < detail::svd_max_sweeps; ++sweep) {
        bool rotated = false;
        for (int pair = 0; pair < 3; ++pair) {
            const int p = pair == 2 ? 1 : 0;
            const int q = pair == 0 ? 1 : 2;
            const T np = length(a[p]), nq = length(a[q]), gamma = dot(a[p], a[q]);
            // Skip pairs already orthogonal to eps relative to their lengths, and pairs whose
            // product of lengths is below eps^2 (|n| >= 1): a column that small is rounding, and
            // rotating it changes nothing of n at working precision.
            if (!(np * nq > eps * eps) || !(std::fabs(gamma) > eps * (np * nq))) continue;
            rotated = true;
            // t = tan of the angle that zeroes a_p . a_q: the smaller root of t^2 + 2 zeta t - 1,
            // sign(zeta) / (|zeta| + sqrt(1 + zeta^2)), which is 1 / (2 zeta) to working precision
            // once |zeta| > 1 / eps (and zeta^2 could overflow).
            const T zeta = (nq - np) * (nq + np) / (T(2) * gamma);
            const T az = std::fabs(zeta);
            const T t = (zeta >= T(0) ? T(1) : T(-1)) / (az > T(1) / eps ? az + az : az + std::sqrt(T(1) + zeta * zeta));
            const T c = T(1) / std::sqrt(T(1) + t * t);
            const T s = c * t;
            const vec3<T> ap = a[p], aq = a[q], vp = v[p], vq = v[q];
            a[p] = ap * c - aq * s;
            a[q] = ap * s + aq * c;
            v[p] = vp * c - vq * s;
            v[q] = vp * s + vq * c;
        }
        if (!rotated) break;
    }
    // v is a product of plane rotations: one Newton-Schulz step takes its accumulated rounding out.
    // Then the columns n v afresh, so that u diag(sigma) v^T reproduces n to the rounding of v.
    v = detail::frame_polish_orthogonal(v);
    a = n * v;
    vec3<T> sigma(length(a[0]), length(a[1]), length(a[2]));
    if (sigma.x < sigma.y) detail::frame_swap_columns(a, v, sigma, 0, 1);
    if (sigma.y < sigma.z) detail::frame_swap_columns(a, v, sigma, 1, 2);
    if (sigma.x < sigma.y) detail::frame_swap_columns(a, v, sigma, 0, 1);
    // u: column 0 normalized; column 1 by Gram-Schmidt against it, twice, completed when what is
    // left is rounding (a[1] in the span of u[0] to working precision: rank 1); column 2 by the
    // cross product, its sign from a[2] unless sigma.z is rounding (then det u = +1).
    mat3<T> u;
    u[0] = a[0] / sigma.x;  // sigma.x >= 1 after scaling
    const vec3<T> r1 = a[1] - u[0] * dot(u[0], a[1]);
    const vec3<T> r2 = r1 - u[0] * dot(u[0], r1);
    u[1] = length(r2) > T(16) * eps * sigma.y ? normalize(r2) : detail::frame_any_perpendicular(u[0]);
    u[2] = cross(u[0], u[1]);
    if (sigma.z > eps * sigma.x && dot(u[2], a[2]) < T(0)) u[2] = -u[2];
    u = detail::frame_polish_orthogonal(u);
    sigma = vec3<T>(std::ldexp(sigma.x, e), std::ldexp(sigma.y, e), std::ldexp(sigma.z, e));
    return {u, sigma, v};
}

// ---- nearest rotation ---------------------------------------------------------------------------

/// The proper rotation nearest to m in the Frobenius norm through the SVD: u diag(1, 1, d) v^T
/// with d = det(u v^T) (the sign fix: for det m < 0 the direction of least stretch is flipped).
/// Unique when sigma.y > sigma.z, or det m > 0 and sigma.z > 0; otherwise (rank 1, or a
/// reflection with a repeated smallest singular value) one of the nearest, chosen
/// deterministically. The zero matrix gives the identity; NaN or infinity gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> nearest_rotation_svd(const mat3<T>& m) noexcept {
    const svd_result<T> d = svd(m);
    const T s = determinant(d.u) * determinant(d.v) < T(0) ? T(-1) : T(1);
    const vec3<T> u2 = d.u[2] * s;
    return detail::frame_polish_orthogonal(mat3<T>(d.u[0] * d.v[0].x + d.u[1] * d.v[1].x + u2 * d.v[2].x,  //
                                                   d.u[0] * d.v[0].y + d.u[1] * d.v[1].y + u2 * d.v[2].y,  //
                                                   d.u[0] * d.v[0].z + d.u[1] * d.v[1].z + u2 * d.v[2].z));
}

/// The proper rotation nearest to m in the Frobenius norm (the orthogonal polar factor when
/// det m > 0). m is scaled by a power of two. When det m > 0 beyond rounding (reciprocal
/// condition number in the Frobenius norm above 16 eps) and sigma_2 / sigma_1 is above about
/// 1e-3, Newton's iteration X <- (g X + X^-T / g) / 2 with Higham's scaling (Higham 1986,
/// "Computing the polar decomposition, with applications") converges within
/// `detail::polar_newton_max_iterations` steps (measured: 2 for scaled rotations, 3 at noise
/// 1e-3, 5 at noise 0.1, 6 for sheared or nearly singular matrices), followed by one
/// Newton-Schulz step. Otherwise (det m <= 0: reflections; singular, rank-deficient and near
/// rank-1 m) the result is `nearest_rotation_svd(m)`: the nearest proper rotation to a
/// reflection needs the SVD's sign fix (its polar factor is itself a reflection), which flips the
/// direction of least stretch. Scale-free: nearest_rotation(c m) == nearest_rotation(m) for c > 0
/// (bit for bit when c is a power of two). Orthogonality within 3 eps (measured 1.5); within 3 eps
/// * kappa (measured 1.0) of the long double nearest rotation, kappa = 2 sigma_1 / (sigma_2 +-
/// sigma_3) its condition number (- for det m < 0) (tests/test_transform_accuracy.cpp). The zero matrix gives the identity; NaN or infinity in any
/// entry gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> nearest_rotation(const mat3<T>& m) noexcept {
    if (!is_finite(m)) return detail::frame_nan_mat3<T>();
    if (max_abs(m) == T(0)) return mat3<T>::identity();
    int e = 0;
    const mat3<T> n = detail::frame_scale_pow2(m, e);
    if (detail::frame_newton_applicable(n)) {
        const detail::polar_newton_result<T> r = detail::polar_newton(n);
        if (r.converged) return detail::frame_polish_orthogonal(r.x);
    }
    return nearest_rotation_svd(n);
}

/// The polar decomposition m = rotation * stretch with rotation = nearest_rotation(m), a proper
/// rotation, and stretch = rotation^T m symmetrized (exactly symmetric). For det m >= 0 stretch
/// is positive semidefinite (the right stretch tensor (m^T m)^(1/2)); for det m < 0 a proper
/// rotation cannot leave it so: stretch then has one negative eigenvalue, -sigma_min, along the
/// direction of least stretch. Measured: |m - rotation * stretch| within 2.3 eps of max |m_ij|.
/// stretch can overflow only for entries within a factor 3 of the largest finite T. The zero
/// matrix gives (identity, zero); NaN or infinity gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline polar_result<T> polar_decomposition(const mat3<T>& m) noexcept {
    const mat3<T> r = nearest_rotation(m);
    const mat3<T> p = transpose(r) * m;
    return {r, (p + transpose(p)) * T(0.5)};
}

/// The rotation nearest to the basis (x_axis, y_axis, z_axis): nearest_rotation(basis(...)).
/// Treats the three axes alike (unlike Gram-Schmidt); edges as for `nearest_rotation`.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> rotation_from_basis(const vec3<T>& x_axis, const vec3<T>& y_axis,
                                                          const vec3<T>& z_axis) noexcept {
    return nearest_rotation(basis(x_axis, y_axis, z_axis));
}

/// The unit quaternion (w >= 0) of the rotation nearest to a scaled, sheared or noisy matrix:
/// to_quat(nearest_rotation(m)). `to_quat` itself assumes a rotation and is silently wrong
/// otherwise. Edges as for `nearest_rotation`: zero gives the identity, NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> quat_from_matrix_nearest(const mat3<T>& m) noexcept {
    return to_quat(nearest_rotation(m));
}

/// `quat_from_matrix_nearest` of the linear part of a 4x4 transform (translation and the last
/// row ignored): the rotation of a TRS model matrix, whatever its scale.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> quat_from_matrix_nearest(const mat4<T>& m) noexcept {
    return quat_from_matrix_nearest(linear_part(m));
}

/// Gram-Schmidt orthonormalization of the columns in order (modified Gram-Schmidt, each
/// projection repeated once: "twice is enough"): column 0 is normalized, column 1 made
/// perpendicular to it, column 2 to both. Order-dependent and NOT the nearest rotation (that is
/// `nearest_rotation`): it keeps column 0's direction exactly and puts all the correction in the
/// later columns (measured at Gaussian noise 0.1 per entry: 0.11 rad from the nearest rotation on
/// average, 0.28 rad at worst in 2000 samples; the error is about the noise). The result is
/// orthonormal with det = sign(det m): a reflection stays a reflection. Equals GLM's
/// orthonormalize (gtx/orthonormalize.hpp, classical Gram-Schmidt) for well-conditioned m.
/// Columns that are zero or dependent on the earlier ones to working precision (residual at
/// most 16 eps of the column) are completed: column 0 by +x, column 1 by a unit vector
/// perpendicular to column 0, column 2 by column 0 x column 1. NaN or infinity gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> orthonormalize_gram_schmidt(const mat3<T>& m) noexcept {
    if (!is_finite(m)) return detail::frame_nan_mat3<T>();
    const T tol = T(16) * detail::limits<T>::epsilon();
    mat3<T> r;
    r[0] = normalize(m[0]);
    if (r[0].x == T(0) && r[0].y == T(0) && r[0].z == T(0)) r[0] = vec3<T>::unit_x();
    vec3<T> c1 = m[1] - r[0] * dot(r[0], m[1]);
    c1 = c1 - r[0] * dot(r[0], c1);
    r[1] = length(c1) > tol * length(m[1]) ? normalize(c1) : detail::frame_any_perpendicular(r[0]);
    vec3<T> c2 = m[2] - r[0] * dot(r[0], m[2]);
    c2 = c2 - r[1] * dot(r[1], c2);
    c2 = c2 - r[0] * dot(r[0], c2);
    c2 = c2 - r[1] * dot(r[1], c2);
    r[2] = length(c2) > tol * length(m[2]) ? normalize(c2) : cross(r[0], r[1]);
    return r;
}

// ---- rotation between two directions ------------------------------------------------------------

namespace detail {

// v * 2^-k, exact, with k chosen so that the largest |component| lies in [1, 2) (components far
// below the largest may lose bits to underflow, below eps of it). Precondition: v finite, not zero.
template <class T>
XFORM_HD inline vec3<T> frame_scale_pow2_vec(const vec3<T>& v) noexcept {
    vec3<T> n = v;
    int k = std::ilogb(max_abs(v));
    if (k < std::numeric_limits<T>::min_exponent - 1) {  // subnormal: 2^-k is not representable
        n = n * std::ldexp(T(1), std::numeric_limits<T>::digits);
        k += std::numeric_limits<T>::digits;
    }
    return n * std::ldexp(T(1), -k);
}

// rotation_between for a and b whose squared lengths aa, bb and their product aa * bb neither
// under- nor overflow. With c = a x b made perpendicular to a and b (projected out twice: its
// rounding, eps |a| |b|, is mostly along a and b when a and b are nearly parallel or antiparallel),
// s = |c|, d = a . b and r = sqrt(s^2 + d^2) = |a| |b|, the half-angle quaternion of the rotation
// by theta = atan2(s, d) about c / s is (c, r + d) / |(c, r + d)|; for d < 0, where r + d cancels,
// the same quaternion is (c / s (r - d), s) / |(c / s (r - d), s)| (multiply by (r - d) / s and use
// (r + d)(r - d) = s^2). Neither form loses accuracy in its range, and they agree at d = 0.
template <class T>
XFORM_HD inline quat<T> rotation_between_scaled(const vec3<T>& a, const vec3<T>& b, T aa, T bb) noexcept {
    vec3<T> c = cross(a, b);
    const T ia = T(1) / aa, ib = T(1) / bb;
    for (int k = 0; k < 2; ++k) {
        c = c - a * (dot(a, c) * ia);
        c = c - b * (dot(b, c) * ib);
    }
    const T d = dot(a, b);
    const T cc = dot(c, c);  // |a x b|^2, safe: at most aa * bb
    if (cc == T(0)) {
        if (d >= T(0)) return quat<T>();                                   // parallel: the identity, exactly
        return quat<T>(frame_any_perpendicular(normalize(a)), T(0));       // antiparallel
    }
    // The half-angle quaternion is proportional to (c, r + d), r = |a||b| = sqrt(cc + d^2); for
    // d < 0, where r + d cancels, to (c (r - d), cc), the same since (r + d)(r - d) = cc. With
    // u = r + |d| both are (c k, w): selects, no branch on the sign of d (random signs mispredict).
    const T u = std::sqrt(cc + d * d) + std::fabs(d);
    const bool neg = d < T(0);
    return normalize(quat<T>(c * (neg ? u : T(1)), neg ? cc : u));
}

// The rare path of rotation_between: NaN or infinity, a zero, tiny or huge vector.
template <class T>
XFORM_HD XFORM_COLD quat<T> rotation_between_rescaled(const vec3<T>& a, const vec3<T>& b) noexcept {
    const T nan = detail::limits<T>::quiet_NaN();
    if (!is_finite(a) || !is_finite(b)) return quat<T>(vec3<T>(nan), nan);
    if (max_abs(a) == T(0) || max_abs(b) == T(0)) return quat<T>();
    const vec3<T> as = frame_scale_pow2_vec(a), bs = frame_scale_pow2_vec(b);
    return rotation_between_scaled(as, bs, dot(as, as), dot(bs, bs));
}

} // namespace detail

/// The unit quaternion (w >= 0) of the rotation of least angle taking the direction of `a` to the
/// direction of `b` (neither needs to be unit): the rotation by theta = atan2(|a x b|, a . b) in
/// [0, pi] about a x b, with the axis made perpendicular to a and b (twice) and the half-angle
/// quaternion formed without trigonometry: (c, |a||b| + a . b), normalized, for a . b >= 0, and
/// (c_hat (|a||b| - a . b), |c|), normalized, for a . b < 0, so that neither 1 + cos(theta) near
/// antiparallel nor the direction of the rounded a x b near parallel and antiparallel costs
/// accuracy (unlike GLM's rotation, which forms sqrt(2 (1 + a . b)): see docs/glm.md). Measured
/// against long double (tests/test_rotation_between.cpp, GCC and Clang, with and without FMA):
/// the image of a_hat within 3.1 eps of b_hat (4 demanded), |1 - |q|| within 1.6 eps (2
/// demanded) and the angle within 2.5 eps of atan2(|a x b|, a . b), in every regime: generic,
/// parallel, antiparallel and 1e-3 ... 1e-12 rad from either, magnitudes from denormal to near
/// overflow, in any mix (tiny and huge inputs are first scaled by powers of two, exactly).
/// Scale-free: rotation_between(k a, m b) == rotation_between(a, b) for k, m > 0 (bit for bit for
/// powers of two when no under- or overflow is near). Edges: a x b exactly zero (after the
/// projections) with a . b > 0 (parallel) gives the identity exactly; with a . b < 0 (exactly
/// antiparallel) the rotation by pi about the unit vector perpendicular to a built from the
/// coordinate axis least aligned with a (the first of x, y, z on ties) made perpendicular to a, so
/// a = +-x gives (0, 1, 0, 0) (pi about +y) and a = +-y or +-z gives (1, 0, 0, 0) (pi about +x).
/// Where FMA contraction leaves a rounding-level a x b for exactly (anti)parallel input, the
/// result is instead a rotation within the bounds above (about a perpendicular axis given by the
/// rounding, when antiparallel). a or b zero gives the identity. A NaN or infinite component in
/// either gives NaN in every component.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> rotation_between(const vec3<T>& a, const vec3<T>& b) noexcept {
    const T aa = dot(a, a), bb = dot(b, b);
    if (detail::sq_norm_safe(aa) && detail::sq_norm_safe(bb) && detail::sq_norm_safe(aa * bb))
        return detail::rotation_between_scaled(a, b, aa, bb);
    return detail::rotation_between_rescaled(a, b);
}

/// The rotation matrix of `rotation_between(a, b)`: to_mat3 of it, with one Newton-Schulz step
/// that brings its orthogonality (4 eps from to_mat3 alone) down to that of the other rotations
/// this header returns (1.6 eps measured); the image of a_hat within 2.9 eps of b_hat. Same
/// edges: the identity for parallel or zero input,
/// pi about the documented perpendicular for exactly antiparallel input, NaN for a NaN or infinite
/// component.
template <class T>
[[nodiscard]] XFORM_HD inline mat3<T> mat3_rotation_between(const vec3<T>& a, const vec3<T>& b) noexcept {
    return detail::frame_polish_orthogonal(to_mat3(rotation_between(a, b)));
}

XFORM_NAMESPACE_END

#endif // XFORM_FRAME_HPP
