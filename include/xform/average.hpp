// xform: the mean of a set of rotations. `mean_rotation`: the weighted chordal L2 mean by
// Markley's eigenvector method (Markley, Cheng, Crassidis and Oshman 2007, "Averaging
// quaternions", J. Guidance, Control, and Dynamics 30(4)); `mean_rotation_geodesic`: the
// geodesic (Karcher, Riemannian L2) mean, by Newton's method started from it.
//
// Markley's mean. M = sum_i w_i q_i q_i^T is a 4x4 symmetric positive semidefinite matrix, the
// same for q_i and -q_i (so the signs of the inputs do not matter, exactly); the mean is the unit
// eigenvector q of its largest eigenvalue lambda_1. It maximizes
//   q^T M q = sum_i w_i (q . q_i)^2 = sum_i w_i cos^2(theta_i / 2),
// theta_i the angle from q to q_i, that is it minimizes the chordal cost
//   sum_i w_i |R(q) - R(q_i)|_F^2 = 8 sum_i w_i sin^2(theta_i / 2):
// it is the chordal L2 mean, the rotation nearest (the polar factor of) sum_i w_i R(q_i). It is
// bi-invariant (mean(a q_i b) = a mean(q_i) b), needs no starting point and no iteration, and
// is defined unless lambda_1 is a repeated eigenvalue (rotations spread so evenly that no
// rotation is closest to all of them: two of equal weight pi apart, or the identity and the
// three half turns about x, y and z). For rotations about one axis it is the circular mean of
// the angles, atan2(sum w_i sin theta_i, sum w_i cos theta_i); for two of equal weight it is
// slerp(q0, q1, 1/2).
//
// The geodesic mean minimizes sum_i w_i theta_i^2 instead (the squared angles, not the squared
// chords 4 sin^2(theta_i / 2)): for rotations about one axis it is the weighted arithmetic mean
// of the angles. The two agree to second order in the spread and differ at third: about one axis
// by -E[d^3] / 6 for angle deviations d from the mean, at most sigma^3 / 62 for rotations within
// sigma radians of each other (1.6e-5 rad at sigma = 0.1); for data symmetric about its mean they
// coincide. The chordal mean is the cheap one (one pass, no iteration, no logarithms); the
// geodesic one is the minimizer of the squared angles, as filters and estimators define it.
//
// Numerics: M is accumulated with compensated (Neumaier) sums and the weights scaled by a power
// of two, so its entries are accurate to a few eps of its trace for any count and any weight
// magnitude; its eigenvectors come from cyclic Jacobi rotations, accurate to a few eps of the
// trace for every eigenvalue distribution (power iteration alone would converge arbitrarily
// slowly near a repeated eigenvalue), and one power step with M then damps the rounding of the
// rotations. The mean is accurate to about eps / gap radians, gap = (lambda_1 - lambda_2) /
// trace(M): measured within 2 eps of a long double Markley mean for gap >= 0.5, and error * gap
// up to 3.5 eps for every spread (tests/test_average.cpp and the accuracy sweep assert 4).
#ifndef XFORM_AVERAGE_HPP
#define XFORM_AVERAGE_HPP

#include <cmath>
#include <cstddef>
#include <limits>

#include "mat.hpp"
#include "quat.hpp"
#include "so3.hpp"

XFORM_NAMESPACE_BEGIN

/// What `mean_rotation` found about its input.
enum class mean_status : unsigned char {
    ok,              ///< a well-defined mean: eigenvalue_gap >= sqrt(eps)
    ill_defined,     ///< eigenvalue_gap < sqrt(eps): lambda_1 is (nearly) repeated, the mean is (nearly) arbitrary
    empty,           ///< no rotations (count 0): the mean is the identity
    zero_weight,     ///< the weights times |q_i|^2 sum to zero: the mean is the identity
    invalid_weight,  ///< a weight is negative, NaN or infinite: the mean is the identity
    not_finite,      ///< a rotation has a NaN or infinite component (or M overflows): the mean is NaN
};

/// The result of `mean_rotation`. Default: the identity with status `empty`.
template <class T>
struct mean_rotation_result {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    /// The mean: unit, canonical (w >= 0; see `canonical`).
    quat<T> mean{};
    /// (lambda_1 - lambda_2) / trace(M) in [0, 1]: 0 when the mean is arbitrary, 1 when all q_i
    /// are the same rotation. The mean is accurate to about eps / eigenvalue_gap radians.
    T eigenvalue_gap = T(0);
    /// lambda_1 / trace(M) in [1/4, 1]: the weighted mean of cos^2(theta_i / 2), theta_i the angle
    /// from the mean to q_i (1 - largest_eigenvalue = the chordal cost / (8 sum w_i)).
    T largest_eigenvalue = T(0);
    mean_status status = mean_status::empty;

    /// True when status is `ok`.
    [[nodiscard]] XFORM_HD constexpr bool ok() const noexcept { return status == mean_status::ok; }
};

/// The result of `mean_rotation_geodesic`. Default: the identity with status `empty`.
template <class T>
struct geodesic_mean_result {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    quat<T> mean{};      ///< unit, canonical (w >= 0)
    T last_step = T(0);  ///< radians: the last Newton step computed (below 8 eps, or 0, once converged)
    int iterations = 0;  ///< updates taken
    mean_status status = mean_status::empty;  ///< that of the chordal start, `mean_rotation` of the same input

    /// True when status is `ok`.
    [[nodiscard]] XFORM_HD constexpr bool ok() const noexcept { return status == mean_status::ok; }
};

namespace detail {

// Neumaier's compensated sum (Kahan-Babuska): the running sum and the rounding errors lost.
template <class T>
struct compensated_sum {
    T s = T(0), c = T(0);
    XFORM_HD XFORM_INLINE void add(T y) noexcept {
        const T t = s + y;
        c += (std::fabs(s) >= std::fabs(y)) ? (s - t) + y : (y - t) + s;
        s = t;
    }
    [[nodiscard]] XFORM_HD XFORM_INLINE T value() const noexcept { return s + c; }
};

// The 10 distinct entries of M = sum w q q^T, in (x, y, z, w) index order.
template <class T>
struct quat_outer_sum {
    compensated_sum<T> e[10];  // 00 01 02 03 11 12 13 22 23 33
    XFORM_HD XFORM_INLINE void add(const quat<T>& q, T w) noexcept {
        const T v[4] = {q.x, q.y, q.z, q.w};
        int k = 0;
        for (int i = 0; i < 4; ++i)
            for (int j = i; j < 4; ++j) e[k++].add(w * (v[i] * v[j]));
    }
};

// Two powers of two whose product s has wmax * s in [1/2, 1) for finite wmax > 0 (two, so that
// neither overflows for a denormal wmax): scaling the weights by them, w * s1 * s2, is exact
// (short of underflow of weights 2^-P below the largest, which do not count anyway).
template <class T>
struct weight_scale {
    T s1 = T(0), s2 = T(0);
    weight_scale() noexcept = default;
    XFORM_HD explicit weight_scale(T wmax) noexcept {
        int e = 0;
        static_cast<void>(std::frexp(wmax, &e));
        const int e1 = -e / 2;
        s1 = std::ldexp(T(1), e1);
        s2 = std::ldexp(T(1), -e - e1);
    }
    XFORM_HD XFORM_INLINE T operator()(T w) const noexcept { return w * s1 * s2; }
};

// Cyclic Jacobi eigenvalue iteration for the symmetric 4x4 matrix a (Golub and Van Loan,
// "Matrix Computations", 8.5.2): each rotation zeroes one off-diagonal pair; off-diagonal
// entries at most `tol` count as zero. On return a is diagonal (its eigenvalues) and the
// columns of v are the eigenvectors: v[r][c] is row r of eigenvector c. Converges
// quadratically: 5 or 6 sweeps; at most 16.
template <class T>
XFORM_HD inline void jacobi_eigen_sym4(T (&a)[4][4], T (&v)[4][4], T tol) noexcept {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) v[r][c] = r == c ? T(1) : T(0);
    const T big = T(1) / detail::limits<T>::epsilon();
    for (int sweep = 0; sweep < 16; ++sweep) {
        bool rotated = false;
        for (int p = 0; p < 3; ++p)
            for (int q = p + 1; q < 4; ++q) {
                const T apq = a[p][q];
                if (!(std::fabs(apq) > tol)) {
                    a[p][q] = a[q][p] = T(0);
                    continue;
                }
                rotated = true;
                // t = tan(phi), the smaller root of t^2 + 2 theta t - 1 = 0
                const T theta = (a[q][q] - a[p][p]) / (T(2) * apq);
                const T at = std::fabs(theta);
                const T t = at > big ? T(0.5) / theta : std::copysign(T(1), theta) / (at + std::sqrt(at * at + T(1)));
                const T c = T(1) / std::sqrt(t * t + T(1));
                const T s = t * c;
                a[p][p] -= t * apq;
                a[q][q] += t * apq;
                a[p][q] = a[q][p] = T(0);
                for (int r = 0; r < 4; ++r) {
                    if (r == p || r == q) continue;
                    const T arp = a[r][p], arq = a[r][q];
                    a[r][p] = a[p][r] = c * arp - s * arq;
                    a[r][q] = a[q][r] = s * arp + c * arq;
                }
                for (int r = 0; r < 4; ++r) {
                    const T vrp = v[r][p], vrq = v[r][q];
                    v[r][p] = c * vrp - s * vrq;
                    v[r][q] = s * vrp + c * vrq;
                }
            }
        if (!rotated) break;
    }
}

template <class T>
XFORM_HD inline mean_rotation_result<T> mean_fallback(mean_status status) noexcept {
    mean_rotation_result<T> r;
    r.status = status;
    if (status == mean_status::not_finite) {
        const T nan = detail::limits<T>::quiet_NaN();
        r.mean = quat<T>::from_xyzw(nan, nan, nan, nan);
        r.eigenvalue_gap = r.largest_eigenvalue = nan;
    }
    return r;
}

// The top eigenvector of the accumulated M, its gap and status.
template <class T>
XFORM_HD inline mean_rotation_result<T> markley_mean(const quat_outer_sum<T>& m) noexcept {
    T a[4][4];
    int k = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = i; j < 4; ++j) {
            const T x = m.e[k++].value();
            if (!std::isfinite(x)) return mean_fallback<T>(mean_status::not_finite);
            a[i][j] = a[j][i] = x;
        }
    const T tr = (a[0][0] + a[1][1]) + (a[2][2] + a[3][3]);
    if (!(tr > T(0))) return mean_fallback<T>(mean_status::zero_weight);
    const T e = detail::limits<T>::epsilon();
    T m0[4][4];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m0[i][j] = a[i][j];
    T v[4][4];
    jacobi_eigen_sym4(a, v, e * e * tr);
    int i1 = 0;
    for (int i = 1; i < 4; ++i)
        if (a[i][i] > a[i1][i1]) i1 = i;
    T l2 = -detail::limits<T>::infinity();
    for (int i = 0; i < 4; ++i)
        if (i != i1 && a[i][i] > l2) l2 = a[i][i];
    const T l1 = a[i1][i1];
    mean_rotation_result<T> r;
    // one power step with M as accumulated: damps the rounding of the Jacobi rotations along
    // eigenvector j by lambda_j / lambda_1 (it halves the worst error for concentrated data)
    T u[4];
    for (int i = 0; i < 4; ++i)
        u[i] = (m0[i][0] * v[0][i1] + m0[i][1] * v[1][i1]) + (m0[i][2] * v[2][i1] + m0[i][3] * v[3][i1]);
    r.mean = canonical(normalize(quat<T>::from_xyzw(u[0], u[1], u[2], u[3])));
    r.eigenvalue_gap = std::fmin(T(1), (l1 - l2) / tr);
    r.largest_eigenvalue = std::fmin(T(1), l1 / tr);
    r.status = r.eigenvalue_gap >= std::sqrt(e) ? mean_status::ok : mean_status::ill_defined;
    return r;
}

// Validates the weights: the power-of-two scale for them, or a zero scale with the failing
// status.
template <class T>
XFORM_HD inline weight_scale<T> checked_weight_scale(const T* w, std::size_t count, mean_status& status) noexcept {
    T wmax = T(0);
    for (std::size_t i = 0; i < count; ++i) {
        if (!(w[i] >= T(0) && w[i] <= detail::limits<T>::max())) {
            status = mean_status::invalid_weight;
            return {};
        }
        if (w[i] > wmax) wmax = w[i];
    }
    if (wmax == T(0)) {
        status = mean_status::zero_weight;
        return {};
    }
    status = mean_status::ok;
    return weight_scale<T>(wmax);
}

// The weight of q[i] for the geodesic iteration: w[i] scaled, or 1.
template <class T>
struct scaled_weight {
    const T* w;
    weight_scale<T> scale;
    XFORM_HD XFORM_INLINE T operator()(std::size_t i) const noexcept { return scale(w[i]); }
};
template <class T>
struct unit_weight {
    XFORM_HD XFORM_INLINE T operator()(std::size_t) const noexcept { return T(1); }
};

// Newton's method for the geodesic mean from the chordal start: the root of
// F(m) = sum_i w_i r_i, r_i = log(m^-1 q_i). With m <- m exp(d), r_i moves by -J_l^-1(r_i) d to
// first order, so d = H^-1 sum w_i r_i, H = sum w_i J_l^-1(r_i). Only the symmetric part of H is
// kept: the antisymmetric part is -hat(F) / 2, so dropping it changes d by O(|F|^2) and keeps the
// convergence quadratic, and the symmetric part is positive definite for angles below pi (its
// eigenvalues per term: 1 along r_i, (theta_i / 2) cot(theta_i / 2) across). Where it is nearly
// singular (det(H / sum w_i) < 1/64: rotations near pi from m) the step falls back to the mean
// log, d = F / sum w_i (Gauss-Newton). weight(i) gives the
// (scaled) weight of q[i].
template <class T, class Weight>
XFORM_HD inline geodesic_mean_result<T> karcher_mean(const quat<T>* q, std::size_t count, Weight weight,
                                                     const mean_rotation_result<T>& start, int max_iterations) noexcept {
    geodesic_mean_result<T> r;
    r.mean = start.mean;
    r.status = start.status;
    if (start.status != mean_status::ok && start.status != mean_status::ill_defined) return r;
    const T e = detail::limits<T>::epsilon();
    quat<T> m = start.mean;
    for (int it = 0; it < max_iterations; ++it) {
        compensated_sum<T> g[3], wsum;
        mat3<T> h = mat3<T>::zero();
        for (std::size_t i = 0; i < count; ++i) {
            if (q[i] == quat<T>::zero()) continue;  // no rotation: does not count (as in M)
            const T wi = weight(i);
            const so3::log_and_jacobian<T> lj = so3::log_with_jacobian(conjugate(m) * q[i]);
            g[0].add(wi * lj.tangent.x);
            g[1].add(wi * lj.tangent.y);
            g[2].add(wi * lj.tangent.z);
            wsum.add(wi);
            h = h + (lj.right_jacobian_inverse + transpose(lj.right_jacobian_inverse)) * (wi * T(0.5));
        }
        const T ws = wsum.value();
        const vec3<T> f(g[0].value() / ws, g[1].value() / ws, g[2].value() / ws);
        // d = (h / ws)^-1 f by the adjugate: rows of the inverse are c1 x c2, c2 x c0, c0 x c1
        const mat3<T> hn = h * (T(1) / ws);
        const vec3<T> k0 = cross(hn[1], hn[2]), k1 = cross(hn[2], hn[0]), k2 = cross(hn[0], hn[1]);
        const T det = dot(hn[0], k0);
        const vec3<T> step = det >= T(1) / T(64) ? vec3<T>(dot(k0, f), dot(k1, f), dot(k2, f)) / det : f;
        r.last_step = length(step);
        if (!(r.last_step > T(0))) break;  // converged exactly (or NaN: stop)
        m = so3::plus(m, step);
        r.iterations = it + 1;
        if (r.last_step <= T(8) * e) break;  // at the rounding level of the sums
    }
    r.mean = canonical(m);
    return r;
}

} // namespace detail

/// The weighted mean rotation of q[0..count) with weights w[0..count), by Markley's eigenvector
/// method (Markley et al. 2007): the unit eigenvector of the largest eigenvalue of
/// M = sum_i w_i q_i q_i^T, made canonical (w >= 0). The chordal L2 mean: it minimizes
/// sum_i w_i |R - R(q_i)|_F^2 (see average.hpp for its relation to the geodesic mean). The
/// signs of the q_i do not matter (bit for bit, within one compiled call), nor does a common
/// factor of the weights (bit for bit for a power of two, else to rounding), and a common
/// rotation on either side commutes with it to rounding: mean(a q_i b) = a mean(q_i) b.
/// Expects unit q_i: a non-unit q_i counts with weight w_i |q_i|^2, a zero one not at all.
/// Edges, reported in `status`: count == 0 gives the identity (`empty`); a weight negative, NaN
/// or infinite gives the identity (`invalid_weight`, checked first); weights (times |q_i|^2)
/// summing to zero give the identity (`zero_weight`); a NaN or infinite component in any q_i,
/// whatever its weight, gives a NaN mean (`not_finite`); a top eigenvalue repeated to within
/// sqrt(eps) of the trace gives a unit but (nearly) arbitrary member of its eigenspace, with
/// `ill_defined` (two rotations of equal weight pi apart, four mutually pi apart). The result is
/// accurate to about eps / eigenvalue_gap radians (up to 3.5 eps / gap measured, 4 asserted).
/// Weights of any magnitude (denormal to the largest finite) are scaled exactly by a power of two; `w` may be
/// null when count is 0. O(count), no allocation.
template <class T>
[[nodiscard]] XFORM_HD inline mean_rotation_result<T> mean_rotation(const quat<T>* q, const type_identity_t<T>* w,
                                                                    std::size_t count) noexcept {
    if (count == 0) return detail::mean_fallback<T>(mean_status::empty);
    mean_status status = mean_status::ok;
    const detail::weight_scale<T> scale = detail::checked_weight_scale(w, count, status);
    if (status != mean_status::ok) return detail::mean_fallback<T>(status);
    detail::quat_outer_sum<T> m;
    for (std::size_t i = 0; i < count; ++i) m.add(q[i], scale(w[i]));
    return detail::markley_mean(m);
}

/// The unweighted mean rotation of q[0..count): `mean_rotation` with every weight 1 (the same
/// result, to rounding where the compiler fuses multiply-adds). Edges as the weighted form:
/// count == 0 gives the identity (`empty`); all q_i zero give the identity (`zero_weight`).
template <class T>
[[nodiscard]] XFORM_HD inline mean_rotation_result<T> mean_rotation(const quat<T>* q, std::size_t count) noexcept {
    if (count == 0) return detail::mean_fallback<T>(mean_status::empty);
    detail::quat_outer_sum<T> m;
    for (std::size_t i = 0; i < count; ++i) m.add(q[i], T(1));
    return detail::markley_mean(m);
}

/// The weighted geodesic (Karcher) mean of q[0..count): the rotation m minimizing
/// sum_i w_i angle(m, q_i)^2, where sum_i w_i log(m^-1 q_i) = 0. Newton's method from the chordal
/// mean (`mean_rotation`): m <- m exp(H^-1 sum_i w_i log(m^-1 q_i)), H = sum_i w_i times the
/// symmetric part of the inverse Jacobian of the log at log(m^-1 q_i) (`so3::log_with_jacobian`,
/// `so3::plus`); where H is nearly singular (rotations near pi from m) the plain mean of the logs
/// is the step. At most `max_iterations` updates, stopping once one is below 8 eps radians. The
/// chordal start is within O(sigma^3) of the answer for rotations spread sigma radians and the
/// convergence is quadratic: at most 3 updates in float and 4 in double reach full precision for
/// clusters of normal spread 0.6 rad per axis, 5 and 7 at 1 rad (tests/test_average.cpp; within
/// 2.5 eps of a long double Karcher mean, asserted, up to 2.2 measured). Unique only for
/// rotations within a ball of radius pi/2 (Manton 2004); beyond it the iteration ends at a stationary point near the chordal mean,
/// and a q_i exactly pi from the current m takes the direction `log` gives it. `last_step` is the
/// length of the last step (radians): the convergence measure. Signs of the q_i do not matter;
/// the logs ignore |q_i| (a non-unit q_i counts as its rotation with weight w_i), and a zero q_i
/// does not count. Edges as `mean_rotation` (its status is reported and its fallback returned,
/// with 0 iterations); an `ill_defined` start is still iterated (two rotations pi apart end at
/// one of the rotations pi/2 from both). max_iterations <= 0 returns the chordal mean. Each
/// iteration is O(count) with one log per q_i; no allocation.
template <class T>
[[nodiscard]] XFORM_HD inline geodesic_mean_result<T> mean_rotation_geodesic(const quat<T>* q, const type_identity_t<T>* w,
                                                                             std::size_t count, int max_iterations = 8) noexcept {
    const mean_rotation_result<T> start = mean_rotation(q, w, count);
    mean_status s = mean_status::empty;
    const detail::weight_scale<T> scale =
        count == 0 ? detail::weight_scale<T>() : detail::checked_weight_scale(w, count, s);
    return detail::karcher_mean(q, count, detail::scaled_weight<T>{w, scale}, start, max_iterations);
}

/// The unweighted geodesic (Karcher) mean of q[0..count): `mean_rotation_geodesic` with every
/// weight 1. Edges as the weighted form.
template <class T>
[[nodiscard]] XFORM_HD inline geodesic_mean_result<T> mean_rotation_geodesic(const quat<T>* q, std::size_t count,
                                                                             int max_iterations = 8) noexcept {
    return detail::karcher_mean(q, count, detail::unit_weight<T>{}, mean_rotation(q, count), max_iterations);
}

XFORM_NAMESPACE_END

#endif // XFORM_AVERAGE_HPP
