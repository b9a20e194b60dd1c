// Test support for the core types (vec, mat, quat, angle) and the transform tests built on them
// (affine, decompose, interpolate, rigid, trs): long double references of any size, seeded
// random values of the xform types, worst-case tracking, the [measured] / [glm defect] /
// [glm policy] records, GLM helpers.
//
// Everything here builds on reference.hpp (long double, eps units, nan_v, vec_t and mat_t) and
// generators.hpp (the seeded rng, type_name, ScalarNames); it adds what the core-type tests need
// beyond 3-vectors and 3x3 matrices.
#ifndef XFORM_TEST_CORE_SUPPORT_HPP
#define XFORM_TEST_CORE_SUPPORT_HPP

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>
#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/component_wise.hpp>
#include <glm/gtx/matrix_major_storage.hpp>
#include <glm/gtx/matrix_operation.hpp>
#include <glm/gtx/norm.hpp>
#include <glm/gtx/quaternion.hpp>

#include "xform_test.hpp"

namespace xt {

// ---- one test body for every size (vec_t, mat_t: reference.hpp) -----------------------------

/// Calls f(std::integral_constant<int, N>{}) for N = 2, 3, 4: one test body for every size.
template <class F>
void for_each_size(F&& f) {
    f(std::integral_constant<int, 2>{});
    f(std::integral_constant<int, 3>{});
    f(std::integral_constant<int, 4>{});
}

// ---- long double arrays: references for values of any size --------------------------------

template <std::size_t N>
using larr = std::array<ld, N>;
/// Column-major N x N long double matrix: m[c][r].
template <std::size_t N>
using lcolumns = std::array<larr<N>, N>;

/// The long double array for an xform vector or matrix column type.
template <class V>
using larr_of = larr<static_cast<std::size_t>(V::size)>;

template <class V>
larr<static_cast<std::size_t>(V::size)> to_arr(const V& v) {
    larr<static_cast<std::size_t>(V::size)> a{};
    for (int i = 0; i < V::size; ++i) a[static_cast<std::size_t>(i)] = static_cast<ld>(v[i]);
    return a;
}
template <class T>
larr<4> to_arr(const xform::quat<T>& q) {
    return {static_cast<ld>(q.x), static_cast<ld>(q.y), static_cast<ld>(q.z), static_cast<ld>(q.w)};
}
template <class M>
lcolumns<static_cast<std::size_t>(M::size)> to_larr_mat(const M& m) {
    lcolumns<static_cast<std::size_t>(M::size)> a{};
    for (int c = 0; c < M::size; ++c) a[static_cast<std::size_t>(c)] = to_arr(m[c]);
    return a;
}

template <std::size_t N>
ld at(const larr<N>& a, int i) {
    return a[static_cast<std::size_t>(i)];
}
template <std::size_t N>
ld at(const lcolumns<N>& m, int r, int c) {
    return m[static_cast<std::size_t>(c)][static_cast<std::size_t>(r)];
}

/// max_i |ref_i - v_i|.
template <std::size_t N, class V>
ld max_abs_diff_n(const larr<N>& ref, const V& v) {
    ld e = 0;
    for (int i = 0; i < static_cast<int>(N); ++i) {
        const ld d = std::fabs(at(ref, i) - static_cast<ld>(v[i]));
        if (!(d <= e)) e = d;  // NaN wins
    }
    return e;
}

// ---- seeded random values of the xform types -----------------------------------------------

/// A vector with components uniform in [lo, hi), rounded to T.
template <class V>
V random_vec(rng& r, ld lo = -1, ld hi = 1) {
    using T = typename V::value_type;
    V v;
    for (int i = 0; i < V::size; ++i) v[i] = static_cast<T>(r.uniform(lo, hi));
    return v;
}
/// A 3-vector with components uniform in [lo, hi), rounded to T; by default [-10, 10), the
/// size of the points and translations of the transform tests.
template <class T>
xform::vec3<T> random_vec3(rng& r, ld lo = -10, ld hi = 10) {
    return random_vec<xform::vec3<T>>(r, lo, hi);
}
/// A vector with components of random sign and magnitude 10^u, u uniform in [lo_exp, hi_exp).
template <class V>
V random_vec_log(rng& r, ld lo_exp, ld hi_exp) {
    using T = typename V::value_type;
    V v;
    for (int i = 0; i < V::size; ++i) {
        const ld s = r.uniform() < 0.5L ? -1 : 1;
        v[i] = static_cast<T>(s * std::pow(10.0L, r.uniform(lo_exp, hi_exp)));
    }
    return v;
}
/// A matrix with elements uniform in [lo, hi), rounded to T.
template <class M>
M random_mat(rng& r, ld lo = -1, ld hi = 1) {
    M m;
    for (int c = 0; c < M::size; ++c) m[c] = random_vec<typename M::col_type>(r, lo, hi);
    return m;
}
/// A quaternion with components uniform in [lo, hi), rounded to T (not unit).
template <class T>
xform::quat<T> random_quat(rng& r, ld lo = -1, ld hi = 1) {
    return xform::quat<T>::from_xyzw(static_cast<T>(r.uniform(lo, hi)), static_cast<T>(r.uniform(lo, hi)),
                                     static_cast<T>(r.uniform(lo, hi)), static_cast<T>(r.uniform(lo, hi)));
}
/// A uniformly distributed unit quaternion (Shoemake), rounded to T.
template <class T>
xform::quat<T> random_unit_quat(rng& r) {
    return from_ld<T>(r.unit_quat());
}

/// Magnitudes at which norms take different paths: ordinary ones, the squared norm just inside
/// and outside the safe range of xform's sq_norm_safe, far below (squares underflow) and far
/// above (squares overflow), and denormal. Each with a label for failure messages.
template <class T>
std::vector<std::pair<const char*, ld>> magnitude_regimes() {
    const bool f = std::is_same_v<T, float>;
    const ld lo_edge = std::sqrt(static_cast<ld>(std::numeric_limits<T>::min()) / eps<T>());
    const ld hi_edge = std::sqrt(static_cast<ld>(std::numeric_limits<T>::max()) * eps<T>());
    return {{"1e-3", 1e-3L},
            {"1", 1.0L},
            {"1e3", 1e3L},
            {"just above the small edge", lo_edge * 4},
            {"just below the small edge", lo_edge / 4},
            {"just below the large edge", hi_edge / 4},
            {"just above the large edge", hi_edge * 4},
            {"tiny (squares underflow)", f ? 1e-30L : 1e-200L},
            {"huge (squares overflow)", f ? 1e30L : 1e200L},
            {"near max", static_cast<ld>(std::numeric_limits<T>::max()) / 8},
            {"near min normal", static_cast<ld>(std::numeric_limits<T>::min()) * 8}};
}

// ---- worst case over many samples ------------------------------------------------------------

/// Keeps the largest error seen (NaN counts as worst) and a description of its input, so that
/// a test asserts once on the worst case and prints where it happened.
struct worst_case {
    ld err = 0;
    std::string where = "(no samples)";
    bool have = false;
    template <class F>
    void add(ld e, F&& describe) {
        if (!have || std::isnan(e) || (!std::isnan(err) && e > err)) {
            err = e;
            where = describe();
            have = true;
        }
    }
};

/// Full-precision text of any printable value (xform types print through io.hpp).
template <class X>
std::string str(const X& x) {
    std::ostringstream os;
    os << std::setprecision(std::numeric_limits<ld>::max_digits10) << x;
    return os.str();
}
template <class X, class Y>
std::string str(const X& x, const Y& y) {
    return str(x) + ", " + str(y);
}

/// Prints a measured GLM divergence (GLM 0.9.9.8) and records it as a test property, so that
/// the run's log and XML output keep the numbers quoted in docs/glm.md.
inline void record_glm_defect(const std::string& what, const std::string& observed) {
    std::printf("[glm defect] %s: %s\n", what.c_str(), observed.c_str());
    ::testing::Test::RecordProperty("glm_defect", what + ": " + observed);
}
/// Prints a policy difference from GLM (not a defect: a documented choice) and records it as a
/// test property.
inline void record_glm_policy(const std::string& what, const std::string& observed) {
    std::printf("[glm policy] %s: %s\n", what.c_str(), observed.c_str());
    ::testing::Test::RecordProperty("glm_policy", what + ": " + observed);
}
/// Prints a measured worst case, e.g. "[measured] dot float: 0.75 eps", and records it as a
/// test property.
inline void record_measured(const std::string& what, ld value_in_eps) {
    std::printf("[measured] %s: %.3Lg eps\n", what.c_str(), value_in_eps);
    ::testing::Test::RecordProperty("measured", what + ": " + str(static_cast<double>(value_in_eps)) + " eps");
}

/// Declares a fixture typed over float and double, instantiations named by xt::ScalarNames
/// (ctest: `VecDot/float.MatchesGlm`): `XT_TYPED_SUITE(VecDot);`.
#define XT_TYPED_SUITE(Suite)                                                                      \
    template <class T>                                                                             \
    class Suite : public ::testing::Test {};                                                       \
    TYPED_TEST_SUITE(Suite, ::xt::Scalars, ::xt::ScalarNames)

/// sqrt(sum a_i^2) in long double: no scaling needed, long double's range covers the squares
/// of every float and double.
template <std::size_t N>
ld ld_length(const larr<N>& a) {
    ld s = 0;
    for (const ld c : a) s += c * c;
    return std::sqrt(s);
}

/// |x - ref| / (eps * |ref|): relative error in eps; where ref == 0, 0 if x == 0 else inf.
template <class T>
ld rel_err_eps(T x, ld ref) {
    const ld d = std::fabs(static_cast<ld>(x) - ref);
    if (ref == 0) return d == 0 ? 0 : std::numeric_limits<ld>::infinity();
    return d / (eps<T>() * std::fabs(ref));
}

/// max_ij |a_ij - b_ij| / max(1, max_ij |a_ij|): the error in approx_equal's metric.
template <class T>
ld rel_mat_err(const xform::mat4<T>& a, const xform::mat4<T>& b) {
    ld e = 0, s = 1;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            e = std::fmax(e, std::fabs(static_cast<ld>(a[c][r]) - static_cast<ld>(b[c][r])));
            s = std::fmax(s, std::fabs(static_cast<ld>(a[c][r])));
        }
    return e / s;
}

/// Whether any component is NaN.
template <class T>
bool any_nan(const xform::vec3<T>& v) {
    return std::isnan(v.x) || std::isnan(v.y) || std::isnan(v.z);
}
template <class T>
bool any_nan(const xform::quat<T>& q) {
    return std::isnan(q.x) || std::isnan(q.y) || std::isnan(q.z) || std::isnan(q.w);
}

// ---- GLM helpers -------------------------------------------------------------------------------

/// Compares an xform vector with a GLM vector component by component, bit for bit (NaN equal
/// to NaN).
template <class V, class G>
bool same_bits(const V& v, const G& g) {
    for (int i = 0; i < V::size; ++i) {
        const auto a = v[i];
        const auto b = g[static_cast<typename G::length_type>(i)];
        if (!(a == b || (std::isnan(a) && std::isnan(b)))) return false;
        if (std::signbit(a) != std::signbit(b) && !std::isnan(a)) return false;
    }
    return true;
}

/// Compares an xform matrix with a GLM matrix column by column, bit for bit.
template <class M, class G>
bool same_bits_mat(const M& m, const G& g) {
    for (int c = 0; c < M::size; ++c)
        if (!same_bits(m[c], g[static_cast<typename G::length_type>(c)])) return false;
    return true;
}

/// Compares an xform quaternion with a GLM quaternion field by field (x, y, z, w), bit for bit.
template <class T, glm::qualifier Q>
bool same_bits_quat(const xform::quat<T>& q, const glm::qua<T, Q>& g) {
    return same_bits(q.xyzw(), glm::vec<4, T, glm::defaultp>(g.x, g.y, g.z, g.w));
}

// ---- long double matrix references -------------------------------------------------------------

/// Determinant by the Leibniz formula in long double, and the same sum with every term made
/// positive (the determinant's condition scale: perm(|M|)). Errors of determinant algorithms
/// are bounded by a multiple of eps * perm(|M|).
template <std::size_t N>
std::pair<ld, ld> leibniz_det(const lcolumns<N>& m) {
    std::array<int, N> p{};
    for (std::size_t i = 0; i < N; ++i) p[i] = static_cast<int>(i);
    ld det = 0, perm = 0;
    do {
        int inversions = 0;
        for (std::size_t i = 0; i < N; ++i)
            for (std::size_t j = i + 1; j < N; ++j) inversions += p[i] > p[j] ? 1 : 0;
        ld term = 1;
        for (std::size_t c = 0; c < N; ++c) term *= m[c][static_cast<std::size_t>(p[c])];
        det += (inversions % 2 == 0) ? term : -term;
        perm += std::fabs(term);
    } while (std::next_permutation(p.begin(), p.end()));
    return {det, perm};
}

/// Element (r, c) of a * b in long double and the scale sum_k |a_rk b_kc|.
template <std::size_t N>
std::pair<ld, ld> ld_product_element(const lcolumns<N>& a, const lcolumns<N>& b, std::size_t r, std::size_t c) {
    ld v = 0, s = 0;
    for (std::size_t k = 0; k < N; ++k) {
        const ld p = a[k][r] * b[c][k];
        v += p;
        s += std::fabs(p);
    }
    return {v, s};
}

} // namespace xt

#endif // XFORM_TEST_CORE_SUPPORT_HPP
