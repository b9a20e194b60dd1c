// Frames (include/xform/frame.hpp): bases, aimed frames, look-at and look rotation against GLM's
// lookAtRH and quatLookAtRH, the parallel-up fallback where GLM fails, and the nearest rotation
// (Newton polar iteration, SVD, polar decomposition, Gram-Schmidt against GLM's orthonormalize),
// each against a long double reference computed from the rounded input.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/orthonormalize.hpp>

#include <xform/frame.hpp>

#include "rotation_reference.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lmat3;
using xt::lvec3;
using xt::inf_v, xt::nan_v, xt::type_name;

template <class T>
class Frame : public ::testing::Test {};
TYPED_TEST_SUITE(Frame, xt::Scalars, xt::ScalarNames);

template <class T>
bool all_nan(const xform::mat3<T>& m) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (!std::isnan(m[c][r])) return false;
    return true;
}
template <class T>
bool all_nan(const xform::vec3<T>& v) {
    return std::isnan(v.x) && std::isnan(v.y) && std::isnan(v.z);
}
template <class T>
bool any_nan(const xform::mat4<T>& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (std::isnan(m[c][r])) return true;
    return false;
}
template <class T>
bool any_nan(const xform::quat<T>& q) {
    return std::isnan(q.x) || std::isnan(q.y) || std::isnan(q.z) || std::isnan(q.w);
}
template <class T>
bool any_nan(const glm::qua<T, glm::defaultp>& q) {
    return std::isnan(q.x) || std::isnan(q.y) || std::isnan(q.z) || std::isnan(q.w);
}

// ---- long double references ------------------------------------------------------------------

lmat3 ldiag(ld a, ld b, ld c) {
    lmat3 d;
    d.c[0] = {a, 0, 0};
    d.c[1] = {0, b, 0};
    d.c[2] = {0, 0, c};
    return d;
}
ld fro2(const lmat3& m) { return dot(m.c[0], m.c[0]) + dot(m.c[1], m.c[1]) + dot(m.c[2], m.c[2]); }
ld max_abs(const lmat3& m) {
    ld e = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) e = std::fmax(e, std::fabs(m.c[c][r]));
    return e;
}
ld trace(const lmat3& m) { return m.at(0, 0) + m.at(1, 1) + m.at(2, 2); }
lmat3 inverse_transpose(const lmat3& x) {
    lmat3 r;
    r.c[0] = cross(x.c[1], x.c[2]);
    r.c[1] = cross(x.c[2], x.c[0]);
    r.c[2] = cross(x.c[0], x.c[1]);
    return r * (1 / dot(x.c[0], r.c[0]));
}
lmat3 sym(const lmat3& p) { return (p + transpose(p)) * 0.5L; }

/// The orthogonal polar factor of a nonsingular m: Newton's iteration in long double, scaled
/// (Higham 1986), run to convergence. An improper factor (det -1) when det m < 0.
lmat3 polar_factor_ld(const lmat3& m) {
    lmat3 x = m * (1 / max_abs(m));
    bool scaled = true;
    for (int k = 0; k < 100; ++k) {
        const lmat3 y = inverse_transpose(x);
        const ld g = scaled ? std::sqrt(std::sqrt(fro2(y) / fro2(x))) : 1;
        const lmat3 next = (x * g + y * (1 / g)) * 0.5L;
        const ld change = max_abs(next + x * -1);
        x = next;
        if (change < 1e-2L) scaled = false;
        if (change < 1e-30L) break;
    }
    return x;
}

/// Eigenvalues (descending) and unit eigenvectors (columns) of a symmetric matrix: cyclic Jacobi
/// in long double.
struct leigen {
    lvec3 values;
    lmat3 vectors;
};
leigen eigen_sym(const lmat3& s) {
    ld a[3][3], v[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            a[i][j] = s.at(i, j);
            v[i][j] = i == j ? 1 : 0;
        }
    for (int sweep = 0; sweep < 60; ++sweep) {
        const ld off = std::fabs(a[0][1]) + std::fabs(a[0][2]) + std::fabs(a[1][2]);
        const ld diag = std::fabs(a[0][0]) + std::fabs(a[1][1]) + std::fabs(a[2][2]);
        if (off <= 1e-40L * diag || off == 0) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (a[p][q] == 0) continue;
                const ld theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
                const ld t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
                const ld c = 1 / std::sqrt(t * t + 1), sn = t * c;
                for (int k = 0; k < 3; ++k) {  // A J
                    const ld akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - sn * akq;
                    a[k][q] = sn * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {  // J^T A
                    const ld apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - sn * aqk;
                    a[q][k] = sn * apk + c * aqk;
                }
                for (int k = 0; k < 3; ++k) {
                    const ld vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - sn * vkq;
                    v[k][q] = sn * vkp + c * vkq;
                }
            }
    }
    int idx[3] = {0, 1, 2};
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (a[idx[j]][idx[j]] > a[idx[i]][idx[i]]) std::swap(idx[i], idx[j]);
    leigen e;
    for (int i = 0; i < 3; ++i) {
        e.values[i] = a[idx[i]][idx[i]];
        e.vectors.c[i] = {v[0][idx[i]], v[1][idx[i]], v[2][idx[i]]};
    }
    return e;
}

/// The proper rotation nearest to a nonsingular m: the polar factor, with the SVD sign fix
/// (the reflection of the direction of least stretch) when det m < 0.
lmat3 nearest_rotation_ld(const lmat3& m) {
    const lmat3 u = polar_factor_ld(m);
    if (xt::det(m) > 0) return u;
    const leigen e = eigen_sym(sym(transpose(u) * m));
    const lvec3 v = e.vectors.c[2];
    lmat3 h;  // I - 2 v v^T
    for (int c = 0; c < 3; ++c) h.c[c] = lmat3{}.c[c] + v * (-2 * v[c]);
    return u * h;
}

/// Singular values, descending: |m v_i| for the eigenvectors v_i of m^T m (the lengths, unlike the
/// square roots of the eigenvalues, stay accurate to eps * sigma_1 for small sigma_i).
lvec3 singular_values_ld(const lmat3& m) {
    const leigen e = eigen_sym(transpose(m) * m);
    ld s[3] = {xt::length(m * e.vectors.c[0]), xt::length(m * e.vectors.c[1]), xt::length(m * e.vectors.c[2])};
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (s[j] > s[i]) std::swap(s[i], s[j]);
    return {s[0], s[1], s[2]};
}

/// The condition number of the nearest rotation (relative to |m|): 2 l1 / (l2 + l3) with l the
/// signed eigenvalues of R^T m, descending.
ld nearest_condition(const lmat3& m, const lmat3& r) {
    const leigen e = eigen_sym(sym(transpose(r) * m));
    return 2 * e.values.x / (e.values.y + e.values.z);
}

lmat3 noisy(xt::rng& r, const lmat3& m, ld sigma) {
    lmat3 out = m;
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) out.c[c][k] += sigma * r.normal();
    return out;
}
lmat3 random_rotation(xt::rng& r) { return xt::to_lmat3(r.unit_quat()); }

/// The right-handed frame with column P the normalized p and column S the hint made perpendicular,
/// in long double from the definition (hint not parallel to p).
lmat3 aim_frame_ld(int P, int S, lvec3 p, lvec3 hint) {
    const int Q = 3 - P - S;
    const bool cyclic = S == (P + 1) % 3;
    const lvec3 ph = xt::normalize(p);
    const lvec3 s = xt::normalize(hint + ph * -dot(ph, hint));
    lmat3 m;
    m.c[P] = ph;
    m.c[S] = s;
    m.c[Q] = cyclic ? cross(ph, s) : cross(s, ph);
    return m;
}

/// The least-angle rotation taking the unit a to the unit b (not antiparallel), long double.
lmat3 least_rotation_ld(lvec3 a, lvec3 b) {
    const lvec3 v = cross(a, b);
    const ld s = xt::length(v), c = dot(a, b);
    if (s == 0) return lmat3{};
    return xt::rodrigues(v / s, std::atan2(s, c));
}

ld frobenius_distance2(const lmat3& a, const lmat3& b) { return fro2(a + b * -1); }

template <class T>
lvec3 rounded_unit(xt::rng& r) {
    return xt::rounded<T>(r.unit_vector());
}

// ---- bases -----------------------------------------------------------------------------------

TYPED_TEST(Frame, BasisPutsTheAxesInTheColumnsAndIsConstexpr) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    constexpr xform::mat3<T> b = xform::basis(V(1, 2, 3), V(4, 5, 6), V(7, 8, 9));
    static_assert(b[0].x == T(1) && b[1].y == T(5) && b[2].z == T(9), "columns are the axes");
    static_assert(b.at(0, 1) == T(4), "row 0, column 1 is y_axis.x");
    EXPECT_EQ(b * V::unit_x(), V(1, 2, 3));
    EXPECT_EQ(b * V::unit_y(), V(4, 5, 6));
    EXPECT_EQ(b * V::unit_z(), V(7, 8, 9));
    // GLM's column constructor builds the same matrix
    EXPECT_EQ(xform::from_glm(glm::mat<3, 3, T, glm::defaultp>(xform::to_glm(V(1, 2, 3)), xform::to_glm(V(4, 5, 6)), xform::to_glm(V(7, 8, 9)))), b);
    // no orthonormalization: a singular, left-handed set is kept as it is
    const xform::mat3<T> s = xform::basis(V(1, 0, 0), V(1, 0, 0), V(0, 0, -2));
    EXPECT_EQ(s[1], V(1, 0, 0));
    EXPECT_EQ(s[2], V(0, 0, -2));
}

TYPED_TEST(Frame, RotationFromBasisIsTheNearestRotationOfTheBasis) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1);
    for (int i = 0; i < 200; ++i) {
        const xform::mat3<T> m = xt::from_ld<T>(noisy(r, random_rotation(r), 0.05L));
        const xform::mat3<T> b = xform::rotation_from_basis(m[0], m[1], m[2]);
        EXPECT_EQ(b, xform::nearest_rotation(m));
        XT_EXPECT_EPS(T, xt::rotation_distance(nearest_rotation_ld(xt::to_ld(m)), b), 4);
    }
}

// ---- aimed frames ----------------------------------------------------------------------------

template <class T>
struct aimed {
    const char* name;
    int primary, secondary;
    std::function<xform::mat3<T>(const xform::vec3<T>&, const xform::vec3<T>&)> fn;
};
template <class T>
std::vector<aimed<T>> aimed_frames() {
    using V = xform::vec3<T>;
    return {{"rotation_from_xy", 0, 1, [](const V& p, const V& h) { return xform::rotation_from_xy(p, h); }},
            {"rotation_from_xz", 0, 2, [](const V& p, const V& h) { return xform::rotation_from_xz(p, h); }},
            {"rotation_from_zy", 2, 1, [](const V& p, const V& h) { return xform::rotation_from_zy(p, h); }}};
}

TYPED_TEST(Frame, AimedFramesKeepTheAimedAxisAndPutTheHintInThePlane) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(2);
    for (const aimed<T>& f : aimed_frames<T>()) {
        for (int i = 0; i < 300; ++i) {
            const lvec3 p = xt::rounded<T>(r.unit_vector() * r.uniform(0.01L, 100));
            lvec3 h = xt::rounded<T>(r.unit_vector() * r.uniform(0.01L, 100));
            if (xt::length(cross(xt::normalize(p), xt::normalize(h))) < 0.1L) continue;
            const xform::mat3<T> m = f.fn(xt::from_ld<T>(p), xt::from_ld<T>(h));
            const lmat3 ref = aim_frame_ld(f.primary, f.secondary, p, h);
            XT_EXPECT_EPS(T, xt::max_abs_diff(ref, m), 4) << f.name;
            XT_EXPECT_EPS(T, xt::orthogonality_error(m), 3) << f.name;
            EXPECT_NEAR(static_cast<double>(xt::det(xt::to_ld(m))), 1.0, 8 * static_cast<double>(xt::eps<T>())) << f.name;
            EXPECT_GT(dot(xt::to_ld(m[f.secondary]), h), 0) << f.name;
        }
    }
}

TYPED_TEST(Frame, AimedFramesHaveTheDocumentedEdges) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    for (const aimed<T>& f : aimed_frames<T>()) {
        EXPECT_EQ(f.fn(V(), V(0, 1, 1)), xform::mat3<T>::identity()) << f.name;
        EXPECT_TRUE(all_nan(f.fn(V(nan_v<T>(), 0, 1), V(0, 1, 0)))) << f.name;
        EXPECT_TRUE(all_nan(f.fn(V(1, 0, 0), V(0, nan_v<T>(), 0)))) << f.name;
        EXPECT_TRUE(all_nan(f.fn(V(), V(0, nan_v<T>(), 0)))) << f.name;
        EXPECT_TRUE(all_nan(f.fn(V(inf_v<T>(), 0, 0), V(0, 1, 0)))) << f.name;
        EXPECT_TRUE(all_nan(f.fn(V(1, 2, 3), V(0, -inf_v<T>(), 0)))) << f.name;
        // the aimed axis itself: identity, whatever the hint's magnitude, and with a parallel hint
        V axis, hint_axis;
        axis[f.primary] = T(1);
        hint_axis[f.secondary] = T(1);
        EXPECT_EQ(f.fn(axis * T(7), hint_axis * T(0.25)), xform::mat3<T>::identity()) << f.name;
        EXPECT_EQ(f.fn(axis, axis), xform::mat3<T>::identity()) << f.name;
        EXPECT_EQ(f.fn(axis, V()), xform::mat3<T>::identity()) << f.name;
        // the exact antipode with a parallel hint: the rotation by pi about the hint axis
        const xform::mat3<T> anti = f.fn(-axis, axis);
        EXPECT_EQ(anti[f.secondary], hint_axis) << f.name;
        EXPECT_EQ(anti[f.primary], -axis) << f.name;
    }
}

TYPED_TEST(Frame, AimedFramesWithAParallelHintUseTheLeastAngleRotation) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(3);
    for (const aimed<T>& f : aimed_frames<T>()) {
        lvec3 axis;
        axis[f.primary] = 1;
        for (int i = 0; i < 200; ++i) {
            const lvec3 p = rounded_unit<T>(r);
            if (dot(p, axis) < -0.999L) continue;  // the reference is ill-conditioned at the antipode
            for (const ld k : {ld(1), ld(-3), ld(0)}) {
                const xform::mat3<T> m = f.fn(xt::from_ld<T>(p), xt::from_ld<T>(p * k));
                XT_EXPECT_EPS(T, xt::orthogonality_error(m), 3) << f.name;
                XT_EXPECT_EPS(T, xt::rotation_distance(least_rotation_ld(axis, xt::normalize(p)), m), 16) << f.name;
                XT_EXPECT_EPS(T, xt::max_abs_diff(xt::normalize(p), m[f.primary]), 2) << f.name;
            }
        }
    }
}

// ---- look rotation and look-at -----------------------------------------------------------------

TYPED_TEST(Frame, LookRotationTakesMinusZToForwardAndYTowardsUp) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(4);
    for (int i = 0; i < 300; ++i) {
        const V f = xt::from_ld<T>(r.unit_vector() * r.uniform(0.1L, 10));
        const V up = xt::from_ld<T>(r.unit_vector());
        if (length(cross(normalize(f), up)) < T(0.1)) continue;
        const xform::mat3<T> m = xform::look_rotation(f, up);
        const V fh = normalize(f);
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_ld(fh), m * V(0, 0, -1)), 2);
        EXPECT_GT(dot(m * V(0, 1, 0), up), T(0));
        EXPECT_LT(std::fabs(dot(m * V(1, 0, 0), up)), 4 * std::numeric_limits<T>::epsilon());
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::normalize(xt::cross(xt::to_ld(f), xt::to_ld(up))), m[0]), 4);  // right = forward x up
        XT_EXPECT_EPS(T, xt::orthogonality_error(m), 3);
        // the camera-to-world rotation: the transpose of look_at's rotation, the same
        // look_rotation at another call site; bitwise equal unless the compiler contracts the two
        // differently. The right axis is (forward x up) / |forward x up|: a difference of eps in
        // the cross product's components (one fused product each, and those of the normalized
        // inputs) is one of eps / sin(forward, up) after the division, so that is the scale:
        // 2 of it (measured 1.48, one side fully contracted, the other not).
        const xt::ld inv_sin = 1 / xt::length(xt::cross(xt::normalize(xt::to_ld(f)), xt::normalize(xt::to_ld(up))));
        XT_EXPECT_EQ_UP_TO_FMA(T, transpose(m), xform::linear_part(xform::look_at(V(), f, up)), inv_sin, 2);
        // quat_look_rotation is to_quat(look_rotation) at another call site: its matrix differs
        // from m as above, which moves Shepperd's quaternion by about as much, and to_quat's
        // own sums may fuse too: 2.5 eps / sin (measured 1.49).
        const xform::quat<T> q = xform::quat_look_rotation(f, up);
        XT_EXPECT_EQ_UP_TO_FMA(T, q, xform::to_quat(m), inv_sin, 2.5);
        EXPECT_GE(q.w, T(0));
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_ld(fh), xform::rotate(q, V(0, 0, -1))), 6);
    }
}

TYPED_TEST(Frame, LookRotationMatchesGlmQuatLookAtRHForUnitForward) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(5);
    ld worst = 0;
    for (int i = 0; i < 500; ++i) {
        // GLM needs a unit direction (its documented precondition); up need not be unit.
        const xform::vec3<T> f = normalize(xt::from_ld<T>(r.unit_vector()));
        const xform::vec3<T> up = xt::from_ld<T>(r.unit_vector() * r.uniform(0.5L, 4));
        if (length(cross(f, normalize(up))) < T(0.1)) continue;
        const xform::quat<T> q = xform::quat_look_rotation(f, up);
        const xform::quat<T> g = xform::from_glm(glm::quatLookAtRH(xform::to_glm(f), xform::to_glm(up)));
        worst = std::fmax(worst, xt::quat_distance_up_to_sign(xt::to_ld(g), q));
        XT_EXPECT_EPS(T, xt::quat_distance_up_to_sign(xt::to_ld(g), q), 6) << f << " " << up;
        const lmat3 ref = aim_frame_ld(2, 1, -xt::to_ld(f), xt::to_ld(up));
        XT_EXPECT_EPS(T, xt::quat_distance_up_to_sign(xt::lquat_from_lmat3(ref), q), 3);
    }
    std::printf("[measured] %s: quat_look_rotation vs glm::quatLookAtRH, worst %.2Lf eps\n", type_name<T>(), worst / xt::eps<T>());
}

TYPED_TEST(Frame, LookAtMatchesGlmLookAtRH) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(6);
    ld worst = 0;
    for (int i = 0; i < 500; ++i) {
        const V eye = xt::from_ld<T>(r.unit_vector() * r.uniform(0, 50));
        const V target = xt::from_ld<T>(r.unit_vector() * r.uniform(0, 50));
        const V up = xt::from_ld<T>(r.unit_vector() * r.uniform(0.5L, 2));
        if (length(target - eye) < T(0.1) || length(cross(normalize(target - eye), normalize(up))) < T(0.1)) continue;
        const xform::mat4<T> v = xform::look_at(eye, target, up);
        const xform::mat4<T> g = xform::from_glm(glm::lookAtRH(xform::to_glm(eye), xform::to_glm(target), xform::to_glm(up)));
        EXPECT_TRUE(xform::approx_equal(v, g, 12)) << v << "\n" << g;
        worst = std::fmax(worst, static_cast<ld>(max_abs(v - g)) / static_cast<ld>(std::fmax(T(1), max_abs(g))));
        EXPECT_EQ(v.row(3), xform::vec4<T>(0, 0, 0, 1));
        // the eye goes to the origin and the target onto -z at its distance
        const xform::vec4<T> e = v * xform::vec4<T>(eye, 1);
        const xform::vec4<T> t = v * xform::vec4<T>(target, 1);
        const T scale = std::fmax(T(1), std::fmax(max_abs(eye), max_abs(target)));
        EXPECT_LE(max_abs(e.xyz()), 8 * std::numeric_limits<T>::epsilon() * scale) << e;
        EXPECT_LE(std::fabs(t.x) + std::fabs(t.y), 16 * std::numeric_limits<T>::epsilon() * scale) << t;
        EXPECT_NEAR(static_cast<double>(t.z), -static_cast<double>(xt::length(xt::to_ld(target) - xt::to_ld(eye))),
                    16 * static_cast<double>(std::numeric_limits<T>::epsilon() * scale));
    }
    std::printf("[measured] %s: look_at vs glm::lookAtRH, worst %.2Lf eps of max(1, max |entry|)\n", type_name<T>(), worst / xt::eps<T>());
}

TYPED_TEST(Frame, LookRotationDoesNotNeedUnitForwardWhereGlmDoes) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    const V f(0, 0, -3), up(0, 1, 0);
    EXPECT_EQ(xform::look_rotation(f, up), xform::mat3<T>::identity());
    EXPECT_EQ(xform::quat_look_rotation(f, up), xform::quat<T>());
    // GLM's quatLookAtRH puts -direction in the matrix unnormalized: (0, 0, 0, sqrt 2) here.
    const xform::quat<T> g = xform::from_glm(glm::quatLookAtRH(xform::to_glm(f), xform::to_glm(up)));
    EXPECT_NEAR(static_cast<double>(g.w), std::sqrt(2.0), 1e-6);
    // magnitudes do not matter to xform, tiny and huge included
    for (const T s : {T(1e-30), T(1e30), std::numeric_limits<T>::denorm_min() * T(4)}) {
        const V f2 = V(1, 2, -3) * s;
        const V u2 = V(0, 1, 0) * s;
        EXPECT_TRUE(xform::approx_equal(xform::look_rotation(f2, u2), xform::look_rotation(V(1, 2, -3), V(0, 1, 0)), 4))
            << static_cast<double>(s);
    }
}

TYPED_TEST(Frame, LookRotationWithParallelUpHasTheDocumentedFallbackWhereGlmFails) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    // y-up world, looking straight down and straight up: camera up is -z and +z, the limits of
    // tilting a camera that looks down -z.
    const xform::mat3<T> down = xform::look_rotation(V(0, -1, 0), V(0, 1, 0));
    EXPECT_TRUE(xform::approx_equal(down, xform::mat3<T>(V(1, 0, 0), V(0, 0, -1), V(0, 1, 0)), 1)) << down;
    const xform::mat3<T> up = xform::look_rotation(V(0, 2, 0), V(0, 1, 0));
    EXPECT_TRUE(xform::approx_equal(up, xform::mat3<T>(V(1, 0, 0), V(0, 0, 1), V(0, -1, 0)), 1)) << up;
    // a zero up is the same fallback; looking along +z (the antipode of -z): pi about y
    EXPECT_EQ(xform::look_rotation(V(0, -1, 0), V()), down);
    EXPECT_EQ(xform::look_rotation(V(0, 0, 1), V(0, 0, 1)), xform::mat3<T>(V(-1, 0, 0), V(0, 1, 0), V(0, 0, -1)));
    // continuity along the tilt: down - delta toward -z approaches the fallback
    for (const T d : {T(1e-2), T(1e-3), T(1e-4)}) {
        const xform::mat3<T> tilt = xform::look_rotation(V(0, -std::cos(d), -std::sin(d)), V(0, 1, 0));
        EXPECT_LE(xt::rotation_distance(xt::to_ld(down), tilt), 1.01L * static_cast<ld>(d)) << static_cast<double>(d);
    }
    // look_at with eye straight above the target
    const xform::mat4<T> view = xform::look_at(V(0, 10, 0), V(0, 0, 0), V(0, 1, 0));
    EXPECT_FALSE(any_nan(view));
    EXPECT_TRUE(xform::approx_equal(xform::linear_part(view), transpose(down), 1));
    EXPECT_TRUE(xform::approx_equal(view[3], xform::vec4<T>(0, 0, -10, 1), 4)) << view[3];

    // GLM: lookAtRH gives NaN; quatLookAtRH gives a non-unit quaternion, |q| = sqrt(1/2), whose
    // rotation takes -z 0.707 away from forward (a silently wrong result, not NaN).
    EXPECT_TRUE(any_nan(xform::from_glm(glm::lookAtRH(glm::vec<3, T>(0, 10, 0), glm::vec<3, T>(0), glm::vec<3, T>(0, 1, 0)))));
    const glm::qua<T, glm::defaultp> g = glm::quatLookAtRH(glm::vec<3, T>(0, -1, 0), glm::vec<3, T>(0, 1, 0));
    EXPECT_FALSE(any_nan(g));
    EXPECT_NEAR(static_cast<double>(glm::length(g)), std::sqrt(0.5), 1e-6);
    const glm::vec<3, T> gf = glm::mat3_cast(g) * glm::vec<3, T>(0, 0, -1);
    EXPECT_NEAR(static_cast<double>(glm::length(gf - glm::vec<3, T>(0, -1, 0))), std::sqrt(0.5), 1e-6);
    std::printf("[glm defect] %s up parallel to forward: glm::lookAtRH gives NaN; glm::quatLookAtRH gives |q| = %.6f, "
                "|R(-z) - forward| = %.6f\n",
                type_name<T>(), static_cast<double>(glm::length(g)), static_cast<double>(glm::length(gf - glm::vec<3, T>(0, -1, 0))));
}

TYPED_TEST(Frame, LookRotationNearParallelUpStaysOrthogonalWhereGlmDoesNot) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(16);
    std::vector<ld> deltas = {3e-3L, 1e-3L, 1e-4L, 1e-5L, 1e-6L};
    if (sizeof(T) == 8) deltas.insert(deltas.end(), {1e-8L, 1e-10L, 1e-12L, 1e-14L});
    for (const ld d : deltas) {
        // forward at angle d from up (and from -up), in general position so that the products round
        ld worst = 0, worst_glm = 0, worst_ref = 0;
        for (int i = 0; i < 100; ++i) {
            const lvec3 u = r.unit_vector();
            const lvec3 w = xt::normalize(cross(u, r.unit_vector()));
            const lvec3 fl = xt::rodrigues(w, (i % 2) ? d : xt::rng::pi() - d) * u;
            const V f = xt::from_ld<T>(fl), up = xt::from_ld<T>(u * 3);
            const xform::mat3<T> m = xform::look_rotation(f, up);
            worst = std::fmax(worst, xt::orthogonality_error(m));
            XT_EXPECT_EPS(T, xt::orthogonality_error(m), 3) << static_cast<double>(d);
            XT_EXPECT_EPS(T, xt::max_abs_diff(xt::normalize(xt::to_ld(f)), m * V(0, 0, -1)), 2);
            // against the definition on the rounded input: the problem's own condition is 1 / delta.
            // At 16 eps and below the documented fallback replaces the hint (float at 1e-6).
            if (d > 32 * xt::eps<T>()) {
                const lmat3 ref = aim_frame_ld(2, 1, -xt::to_ld(f), xt::to_ld(up));
                const ld dist = xt::rotation_distance(ref, m);
                worst_ref = std::fmax(worst_ref, dist * d);
                XT_EXPECT_EPS(T, dist, 4 / d + 4) << static_cast<double>(d);
            }
            const glm::mat<4, 4, T, glm::defaultp> gl = glm::lookAtRH(glm::vec<3, T>(0), xform::to_glm(f), xform::to_glm(up));
            worst_glm = std::fmax(worst_glm, xt::orthogonality_error(xform::linear_part(xform::from_glm(gl))));
        }
        std::printf("[measured] %s look_rotation, up %.0Le rad from forward: orthogonality %.2Lf eps, to reference %.2Lf eps / delta\n",
                    type_name<T>(), d, worst / xt::eps<T>(), worst_ref / xt::eps<T>());
        std::printf("[glm defect] %s glm::lookAtRH, up %.0Le rad from forward: orthogonality %.3Lg eps\n", type_name<T>(), d,
                    worst_glm / xt::eps<T>());
        // GLM's quatLookAtRH clamps |up x dir|^2 at 1e-5: below 3.2e-3 rad it is not a rotation
        const V f(0, -static_cast<T>(std::cos(d)), -static_cast<T>(std::sin(d)));
        const glm::qua<T, glm::defaultp> g = glm::quatLookAtRH(xform::to_glm(f), glm::vec<3, T>(0, 1, 0));
        const ld gnorm = xt::norm(xt::to_ld(xform::from_glm(g)));
        const glm::vec<3, T> gf = glm::mat3_cast(g) * glm::vec<3, T>(0, 0, -1);
        std::printf("[glm defect] %s glm::quatLookAtRH, up %.0Le rad from forward: |q| = %.6Lf, |R(-z) - forward| = %.3g\n", type_name<T>(), d, gnorm,
                    static_cast<double>(glm::length(gf - xform::to_glm(f))));
        if (d <= 1e-3L) {
            EXPECT_LT(gnorm, 0.82L) << "GLM's quatLookAtRH defect no longer reproduces";
        }
        const xform::mat3<T> m = xform::look_rotation(f, V(0, 1, 0));
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::normalize(xt::to_ld(f)), m * V(0, 0, -1)), 2);
    }
    // tiny up vectors: GLM's clamp also breaks a perpendicular up shorter than 3.2e-3
    const glm::qua<T, glm::defaultp> g = glm::quatLookAtRH(glm::vec<3, T>(1, 0, 0), glm::vec<3, T>(0, T(1e-3), 0));
    EXPECT_LT(static_cast<double>(glm::length(g)), 0.82);
    EXPECT_TRUE(xform::approx_equal(xform::look_rotation(V(1, 0, 0), V(0, T(1e-3), 0)), xform::look_rotation(V(1, 0, 0), V(0, 1, 0)), 2));
}

TYPED_TEST(Frame, LookEdgesZeroForwardAndNan) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    EXPECT_EQ(xform::look_rotation(V(), V(0, 1, 0)), xform::mat3<T>::identity());
    EXPECT_EQ(xform::quat_look_rotation(V(), V(0, 1, 0)), xform::quat<T>());
    const V eye(1, -2, 3);
    const xform::mat4<T> v = xform::look_at(eye, eye, V(0, 1, 0));
    EXPECT_EQ(v, xform::mat4<T>(xform::vec4<T>(1, 0, 0, 0), xform::vec4<T>(0, 1, 0, 0), xform::vec4<T>(0, 0, 1, 0),
                                xform::vec4<T>(-1, 2, -3, 1)));
    EXPECT_TRUE(all_nan(xform::look_rotation(V(nan_v<T>(), 0, -1), V(0, 1, 0))));
    EXPECT_TRUE(all_nan(xform::look_rotation(V(0, 0, -1), V(0, nan_v<T>(), 0))));
    EXPECT_TRUE(all_nan(xform::look_rotation(V(0, 0, -1), V(inf_v<T>(), 1, 0))));
    EXPECT_TRUE(any_nan(xform::quat_look_rotation(V(0, 0, -1), V(0, nan_v<T>(), 0))));
    EXPECT_TRUE(any_nan(xform::look_at(V(nan_v<T>(), 0, 0), V(0, 0, -1), V(0, 1, 0))));
    EXPECT_TRUE(any_nan(xform::look_at(V(0, 0, 0), V(0, 0, -1), V(0, 1, nan_v<T>()))));
    const T big = std::numeric_limits<T>::max();
    EXPECT_TRUE(any_nan(xform::look_at(V(-big, 0, 0), V(big, 0, 0), V(0, 1, 0))));  // target - eye overflows
}

// ---- nearest rotation ----------------------------------------------------------------------------

struct regime {
    std::string name;
    std::function<lmat3(xt::rng&)> make;
};
std::vector<regime> nonsingular_regimes(bool is_float) {
    std::vector<regime> v = {
        {"rotation", [](xt::rng& r) { return random_rotation(r); }},
        {"scaled x2.5", [](xt::rng& r) { return random_rotation(r) * 2.5L; }},
        {"scaled x1e-3", [](xt::rng& r) { return random_rotation(r) * 1e-3L; }},
        {"noise 1e-3", [](xt::rng& r) { return noisy(r, random_rotation(r), 1e-3L); }},
        {"noise 1e-1", [](xt::rng& r) { return noisy(r, random_rotation(r), 1e-1L); }},
        {"scaled x2.5 noise 1e-1", [](xt::rng& r) { return noisy(r, random_rotation(r) * 2.5L, 0.25L); }},
        {"sheared", [](xt::rng& r) {
             lmat3 s;
             s.c[1] = {r.uniform(-2, 2), 1, 0};
             s.c[2] = {r.uniform(-2, 2), r.uniform(-2, 2), 1};
             return random_rotation(r) * s;
         }},
        {"anisotropic scale", [](xt::rng& r) {
             return random_rotation(r) * ldiag(r.uniform(0.1L, 10), r.uniform(0.1L, 10), r.uniform(0.1L, 10)) * transpose(random_rotation(r));
         }},
        {"near-singular 1e-3", [](xt::rng& r) { return random_rotation(r) * ldiag(1, r.uniform(0.3L, 1), 1e-3L) * transpose(random_rotation(r)); }},
        {"near-singular 1e-5", [](xt::rng& r) { return random_rotation(r) * ldiag(1, r.uniform(0.3L, 1), 1e-5L) * transpose(random_rotation(r)); }},
        {"reflection noise 1e-1", [](xt::rng& r) { return noisy(r, random_rotation(r) * ldiag(1, 1, -1), 0.1L); }},
        {"reflection diag(2, 1, -0.5)", [](xt::rng& r) { return random_rotation(r) * ldiag(2, 1, -0.5L) * transpose(random_rotation(r)); }},
        {"gaussian", [](xt::rng& r) { return noisy(r, ldiag(0, 0, 0), 1); }},
    };
    if (!is_float) {
        v.push_back({"near-singular 1e-10", [](xt::rng& r) { return random_rotation(r) * ldiag(1, r.uniform(0.3L, 1), 1e-10L) * transpose(random_rotation(r)); }});
        v.push_back({"near-singular 1e-14", [](xt::rng& r) { return random_rotation(r) * ldiag(1, r.uniform(0.3L, 1), 1e-14L) * transpose(random_rotation(r)); }});
    }
    return v;
}

TYPED_TEST(Frame, NearestRotationIsOrthogonalProperAndNearestAcrossRegimes) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7);
    for (const regime& g : nonsingular_regimes(sizeof(T) == 4)) {
        ld worst_orth = 0, worst_ref = 0, worst_svd = 0, worst_kappa = 0;
        int max_iterations = 0, newton = 0;
        const int n = 400;
        for (int i = 0; i < n; ++i) {
            const xform::mat3<T> m = xt::from_ld<T>(g.make(r));
            const lmat3 ml = xt::to_ld(m);
            const xform::mat3<T> q = xform::nearest_rotation(m);
            const lmat3 ref = nearest_rotation_ld(ml);
            const ld kappa = nearest_condition(ml, ref);
            const ld orth = xt::orthogonality_error(q);
            const ld to_ref = xt::rotation_distance(ref, q) / kappa;
            const ld to_svd = xt::rotation_distance(xt::to_ld(xform::nearest_rotation_svd(m)), q) / kappa;
            worst_orth = std::fmax(worst_orth, orth);
            worst_ref = std::fmax(worst_ref, to_ref);
            worst_svd = std::fmax(worst_svd, to_svd);
            worst_kappa = std::fmax(worst_kappa, kappa);
            XT_EXPECT_EPS(T, orth, 3) << g.name;
            XT_EXPECT_EPS(T, to_ref, 3) << g.name << " kappa " << static_cast<double>(kappa);
            XT_EXPECT_EPS(T, to_svd, 4) << g.name << " kappa " << static_cast<double>(kappa);
            EXPECT_NEAR(static_cast<double>(xt::det(xt::to_ld(q))), 1.0, 8 * static_cast<double>(xt::eps<T>())) << g.name;
            int e = 0;
            const xform::mat3<T> scaled = xform::detail::frame_scale_pow2(m, e);
            if (xform::detail::frame_newton_applicable(scaled)) {
                const xform::detail::polar_newton_result<T> it = xform::detail::polar_newton(scaled);
                EXPECT_TRUE(it.converged) << g.name;
                max_iterations = std::max(max_iterations, it.iterations);
                ++newton;
            }
        }
        std::printf("[measured] %s %-28s orthogonality %.2Lf eps, to reference %.2Lf eps*kappa, to SVD route %.2Lf eps*kappa (kappa <= %.3Lg), "
                    "Newton %d/%d, iterations <= %d\n",
                    type_name<T>(), g.name.c_str(), worst_orth / xt::eps<T>(), worst_ref / xt::eps<T>(), worst_svd / xt::eps<T>(),
                    worst_kappa, newton, n, max_iterations);
        EXPECT_LE(max_iterations, 8) << g.name;
    }
}

TYPED_TEST(Frame, NearestRotationIsNoFartherThanNearbyRotations) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(8);
    std::vector<regime> regimes = nonsingular_regimes(sizeof(T) == 4);
    regimes.push_back({"rank 2", [](xt::rng& g) { return random_rotation(g) * ldiag(1, 0.5L, 0) * transpose(random_rotation(g)); }});
    regimes.push_back({"rank 1", [](xt::rng& g) { return random_rotation(g) * ldiag(1, 0, 0) * transpose(random_rotation(g)); }});
    for (const regime& g : regimes) {
        for (int i = 0; i < 60; ++i) {
            const xform::mat3<T> m = xt::from_ld<T>(g.make(r));
            const lmat3 ml = xt::to_ld(m);
            const lmat3 q = xt::to_ld(xform::nearest_rotation(m));
            const ld best = trace(transpose(q) * ml);  // |m - R|_F^2 = |m|^2 + 3 - 2 tr(R^T m)
            const ld slack = 8 * xt::eps<T>() * std::sqrt(fro2(ml));
            for (const ld size : {1e-1L, 1e-2L, 1e-3L}) {
                for (int k = 0; k < 8; ++k) {
                    const lmat3 other = q * xt::rodrigues(r.unit_vector(), size);
                    EXPECT_GE(best + slack, trace(transpose(other) * ml)) << g.name << " size " << static_cast<double>(size);
                }
            }
        }
    }
}

TYPED_TEST(Frame, NearestRotationOfAScaledRotationIsTheRotationAtAnyScale) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(9);
    const std::vector<ld> scales = {2.5L, 1e-3L, 1e3L, 1e-30L, 1e30L, static_cast<ld>(std::numeric_limits<T>::min()) * 4,
                                    static_cast<ld>(std::numeric_limits<T>::denorm_min()) * 1e6L, static_cast<ld>(std::numeric_limits<T>::max()) / 8};
    for (int i = 0; i < 100; ++i) {
        const xform::mat3<T> rot = xt::from_ld<T>(random_rotation(r));
        const xform::mat3<T> base = xform::nearest_rotation(rot);
        XT_EXPECT_EPS(T, xt::rotation_distance(nearest_rotation_ld(xt::to_ld(rot)), base), 3);
        for (const ld s : scales) {
            const xform::mat3<T> m = xt::from_ld<T>(xt::to_ld(rot) * s);
            const xform::mat3<T> q = xform::nearest_rotation(m);
            XT_EXPECT_EPS(T, xt::orthogonality_error(q), 3) << static_cast<double>(s);
            XT_EXPECT_EPS(T, xt::rotation_distance(nearest_rotation_ld(xt::to_ld(m)), q), 3) << static_cast<double>(s);
        }
        // scaling by a power of two changes nothing at all
        EXPECT_EQ(xform::nearest_rotation(rot * T(0.125)), base);
        EXPECT_EQ(xform::nearest_rotation(rot * T(1024)), base);
    }
}

TYPED_TEST(Frame, NearestRotationOfSingularMatricesIsDefined) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(10);
    EXPECT_EQ(xform::nearest_rotation(xform::mat3<T>::zero()), xform::mat3<T>::identity());
    EXPECT_EQ(xform::nearest_rotation_svd(xform::mat3<T>::zero()), xform::mat3<T>::identity());
    for (int i = 0; i < 300; ++i) {
        const lmat3 a = random_rotation(r), b = random_rotation(r);
        // rank 2: the nearest rotation is unique, a b^T, with condition 2 / sigma_2
        const ld s2 = r.uniform(0.2L, 1);
        const xform::mat3<T> m2 = xt::from_ld<T>(a * ldiag(1, s2, 0) * transpose(b));
        const xform::mat3<T> q2 = xform::nearest_rotation(m2);
        XT_EXPECT_EPS(T, xt::orthogonality_error(q2), 3);
        XT_EXPECT_EPS(T, xt::rotation_distance(a * transpose(b), q2), 8 / s2);
        // rank 1 and the exact coordinate forms: finite, a rotation, v1 taken to u1
        const xform::mat3<T> m1 = xt::from_ld<T>(a * ldiag(1, 0, 0) * transpose(b));
        const xform::mat3<T> q1 = xform::nearest_rotation(m1);
        XT_EXPECT_EPS(T, xt::orthogonality_error(q1), 3);
        EXPECT_NEAR(static_cast<double>(xt::det(xt::to_ld(q1))), 1.0, 8 * static_cast<double>(xt::eps<T>()));
        EXPECT_GT(static_cast<double>(dot(xt::to_ld(q1) * b.c[0], a.c[0])), 1 - 1e-3);
    }
    for (const xform::mat3<T>& m : {xform::mat3<T>::diagonal(V(1, 0, 0)), xform::mat3<T>::diagonal(V(0, 0, 3)),
                                     xform::mat3<T>::diagonal(V(1, 1, 0)), xform::mat3<T>::diagonal(V(0, -1, 0)),
                                     xform::mat3<T>(V(1, 1, 1), V(1, 1, 1), V(1, 1, 1)), xform::mat3<T>(V(0, 0, 0), V(0, 0, 0), V(0, 0, T(1e-30)))}) {
        const xform::mat3<T> q = xform::nearest_rotation(m);
        XT_EXPECT_EPS(T, xt::orthogonality_error(q), 3) << m;
        EXPECT_NEAR(static_cast<double>(xt::det(xt::to_ld(q))), 1.0, 8 * static_cast<double>(xt::eps<T>())) << m;
    }
    EXPECT_EQ(xform::nearest_rotation(xform::mat3<T>::diagonal(V(1, 1, 0))), xform::mat3<T>::identity());
    EXPECT_TRUE(xform::approx_equal(xform::nearest_rotation(xform::mat3<T>::diagonal(V(1, 1, -T(1e-30)))), xform::mat3<T>::identity(), 1));
}

TYPED_TEST(Frame, NearestRotationOfAReflectionFlipsTheLeastStretchedDirection) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    // diag(3, 2, -1): flip z
    EXPECT_TRUE(xform::approx_equal(xform::nearest_rotation(xform::mat3<T>::diagonal(V(3, 2, -1))), xform::mat3<T>::identity(), 2));
    // diag(-1, 2, 3): the least stretched is x, flipped: the identity again
    EXPECT_TRUE(xform::approx_equal(xform::nearest_rotation(xform::mat3<T>::diagonal(V(-1, 2, 3))), xform::mat3<T>::identity(), 2));
    // diag(-3, 2, 1): the x reflection costs most; the nearest rotation is pi about y: diag(-1, 1, -1)
    EXPECT_TRUE(xform::approx_equal(xform::nearest_rotation(xform::mat3<T>::diagonal(V(-3, 2, 1))),
                                    xform::mat3<T>::diagonal(V(-1, 1, -1)), 2));
    // a pure reflection: one of the nearest (ties), but a rotation at distance 2
    const xform::mat3<T> q = xform::nearest_rotation(xform::mat3<T>::diagonal(V(1, 1, -1)));
    XT_EXPECT_EPS(T, xt::orthogonality_error(q), 3);
    EXPECT_NEAR(static_cast<double>(frobenius_distance2(xt::to_ld(q), ldiag(1, 1, -1))), 4.0, 1e-5);
}

TYPED_TEST(Frame, NearestRotationEdgesNanAndInfinity) {
    using T = TypeParam;
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k)
            for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
                xform::mat3<T> m = xform::mat3<T>::identity() * T(2);
                m[c][k] = bad;
                EXPECT_TRUE(all_nan(xform::nearest_rotation(m)));
                EXPECT_TRUE(all_nan(xform::nearest_rotation_svd(m)));
                EXPECT_TRUE(all_nan(xform::orthonormalize_gram_schmidt(m)));
                EXPECT_TRUE(any_nan(xform::quat_from_matrix_nearest(m)));
                const xform::polar_result<T> p = xform::polar_decomposition(m);
                EXPECT_TRUE(all_nan(p.rotation));
                EXPECT_TRUE(all_nan(p.stretch));
                const xform::svd_result<T> s = xform::svd(m);
                EXPECT_TRUE(all_nan(s.u) && all_nan(s.v) && all_nan(s.sigma));
            }
}

// ---- polar decomposition ---------------------------------------------------------------------------

TYPED_TEST(Frame, PolarDecompositionReconstructsWithASymmetricStretch) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(11);
    std::vector<regime> regimes = nonsingular_regimes(sizeof(T) == 4);
    regimes.push_back({"rank 2", [](xt::rng& g) { return random_rotation(g) * ldiag(1, 0.5L, 0) * transpose(random_rotation(g)); }});
    regimes.push_back({"rank 1", [](xt::rng& g) { return random_rotation(g) * ldiag(1, 0, 0) * transpose(random_rotation(g)); }});
    for (const regime& g : regimes) {
        ld worst = 0;
        for (int i = 0; i < 200; ++i) {
            const xform::mat3<T> m = xt::from_ld<T>(g.make(r));
            const lmat3 ml = xt::to_ld(m);
            const xform::polar_result<T> p = xform::polar_decomposition(m);
            EXPECT_EQ(p.rotation, xform::nearest_rotation(m));
            EXPECT_EQ(p.stretch, transpose(p.stretch)) << g.name;
            const ld scale = max_abs(ml);
            const ld rec = max_abs(xt::to_ld(p.rotation) * xt::to_ld(p.stretch) + ml * -1) / scale;
            worst = std::fmax(worst, rec);
            XT_EXPECT_EPS(T, rec, 4) << g.name;
            const leigen e = eigen_sym(xt::to_ld(p.stretch));
            const lvec3 sv = singular_values_ld(ml);
            if (xt::det(ml) >= 0 || g.name.rfind("rank", 0) == 0) {
                EXPECT_GE(e.values.z, -8 * xt::eps<T>() * scale) << g.name;  // positive semidefinite
            } else {
                // one negative eigenvalue, -sigma_min
                EXPECT_GT(e.values.y, 0) << g.name;
                EXPECT_NEAR(static_cast<double>(e.values.z), -static_cast<double>(sv.z), 8 * static_cast<double>(xt::eps<T>() * scale)) << g.name;
            }
        }
        std::printf("[measured] %s polar %-28s |m - R S| <= %.2Lf eps |m|\n", type_name<T>(), g.name.c_str(), worst / xt::eps<T>());
    }
    const xform::polar_result<T> z = xform::polar_decomposition(xform::mat3<T>::zero());
    EXPECT_EQ(z.rotation, xform::mat3<T>::identity());
    EXPECT_EQ(z.stretch, xform::mat3<T>::zero());
}

// ---- SVD --------------------------------------------------------------------------------------------

TYPED_TEST(Frame, SvdReconstructsWithOrthogonalFactorsAndSortedValues) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(12);
    std::vector<regime> regimes = nonsingular_regimes(sizeof(T) == 4);
    regimes.push_back({"rank 2", [](xt::rng& g) { return random_rotation(g) * ldiag(1, 0.5L, 0) * transpose(random_rotation(g)); }});
    regimes.push_back({"rank 1", [](xt::rng& g) { return random_rotation(g) * ldiag(1, 0, 0) * transpose(random_rotation(g)); }});
    regimes.push_back({"near rank 1", [](xt::rng& g) { return random_rotation(g) * ldiag(1, 1e-5L, 1e-6L) * transpose(random_rotation(g)); }});
    for (const regime& g : regimes) {
        ld worst_rec = 0, worst_u = 0, worst_v = 0, worst_sigma = 0;
        for (int i = 0; i < 300; ++i) {
            const xform::mat3<T> m = xt::from_ld<T>(g.make(r));
            const lmat3 ml = xt::to_ld(m);
            const xform::svd_result<T> s = xform::svd(m);
            const lmat3 rec = xt::to_ld(s.u) * ldiag(static_cast<ld>(s.sigma.x), static_cast<ld>(s.sigma.y), static_cast<ld>(s.sigma.z)) * transpose(xt::to_ld(s.v));
            const ld s1 = static_cast<ld>(s.sigma.x);
            const ld e_rec = xt::max_abs_diff(rec, m) / s1;
            const ld e_u = xt::orthogonality_error(s.u), e_v = xt::orthogonality_error(s.v);
            const ld e_sigma = xt::max_abs_diff(singular_values_ld(ml), s.sigma) / s1;
            worst_rec = std::fmax(worst_rec, e_rec);
            worst_u = std::fmax(worst_u, e_u);
            worst_v = std::fmax(worst_v, e_v);
            worst_sigma = std::fmax(worst_sigma, e_sigma);
            XT_EXPECT_EPS(T, e_rec, 4) << g.name;
            XT_EXPECT_EPS(T, e_u, 3) << g.name;
            XT_EXPECT_EPS(T, e_v, 3) << g.name;
            XT_EXPECT_EPS(T, e_sigma, 4) << g.name;
            EXPECT_GE(s.sigma.x, s.sigma.y) << g.name;
            EXPECT_GE(s.sigma.y, s.sigma.z) << g.name;
            EXPECT_GE(s.sigma.z, T(0)) << g.name;
            EXPECT_GT(xt::det(xt::to_ld(s.v)), 0) << g.name;
            if (g.name.rfind("rank", 0) != 0 && g.name.rfind("near rank", 0) != 0 &&
                s.sigma.z > T(1000) * std::numeric_limits<T>::epsilon() * s.sigma.x) {
                EXPECT_EQ(xt::det(xt::to_ld(s.u)) > 0, xt::det(ml) > 0) << g.name;
            }
        }
        std::printf("[measured] %s svd %-28s reconstruction %.2Lf eps sigma_1, U %.2Lf eps, V %.2Lf eps, sigma %.2Lf eps sigma_1\n",
                    type_name<T>(), g.name.c_str(), worst_rec / xt::eps<T>(), worst_u / xt::eps<T>(), worst_v / xt::eps<T>(),
                    worst_sigma / xt::eps<T>());
    }
}

TYPED_TEST(Frame, SvdEdgesZeroRankDeficientAndScale) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    const xform::svd_result<T> z = xform::svd(xform::mat3<T>::zero());
    EXPECT_EQ(z.u, xform::mat3<T>::identity());
    EXPECT_EQ(z.v, xform::mat3<T>::identity());
    EXPECT_EQ(z.sigma, V());
    // exact rank deficiency: u completed to a right-handed basis
    for (const xform::mat3<T>& m : {xform::mat3<T>::diagonal(V(0, 2, 0)), xform::mat3<T>::diagonal(V(0, 0, -3)),
                                     xform::mat3<T>::diagonal(V(1, -1, 0)), xform::mat3<T>(V(1, 2, 3), V(2, 4, 6), V(-1, -2, -3))}) {
        const xform::svd_result<T> s = xform::svd(m);
        EXPECT_TRUE(is_finite(s.u) && is_finite(s.v) && is_finite(s.sigma)) << m;
        XT_EXPECT_EPS(T, xt::orthogonality_error(s.u), 3) << m;
        XT_EXPECT_EPS(T, xt::orthogonality_error(s.v), 3) << m;
        EXPECT_GT(xt::det(xt::to_ld(s.u)), 0) << m;
        const lmat3 rec = xt::to_ld(s.u) * ldiag(static_cast<ld>(s.sigma.x), static_cast<ld>(s.sigma.y), static_cast<ld>(s.sigma.z)) * transpose(xt::to_ld(s.v));
        XT_EXPECT_EPS(T, xt::max_abs_diff(rec, m) / static_cast<ld>(s.sigma.x), 4) << m;
    }
    EXPECT_EQ(xform::svd(xform::mat3<T>::diagonal(V(1, 3, 2))).sigma, V(3, 2, 1));
    EXPECT_EQ(xform::svd(xform::mat3<T>::diagonal(V(-1, 3, -2))).sigma, V(3, 2, 1));
    // scale: sigma follows exactly for powers of two, huge and subnormal included
    const xform::mat3<T> m(V(1, 2, 0), V(-1, 1, 3), V(2, 0, 1));
    const xform::svd_result<T> base = xform::svd(m);
    for (const int k : {-140, -100, -60, 60, 100}) {
        const T f = std::ldexp(T(1), k);
        if (!(f > T(0)) || !std::isfinite(f)) continue;
        const xform::svd_result<T> s = xform::svd(m * f);
        EXPECT_EQ(s.u, base.u) << k;
        EXPECT_EQ(s.v, base.v) << k;
        if (std::fabs(f) >= std::numeric_limits<T>::min()) {
            EXPECT_EQ(s.sigma, base.sigma * f) << k;
        }
    }
}

// ---- Gram-Schmidt ------------------------------------------------------------------------------------

TYPED_TEST(Frame, GramSchmidtMatchesGlmOrthonormalize) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(13);
    ld worst = 0;
    for (int i = 0; i < 500; ++i) {
        const xform::mat3<T> m = xt::from_ld<T>(noisy(r, random_rotation(r) * r.uniform(0.5L, 2), 0.1L));
        const xform::mat3<T> gs = xform::orthonormalize_gram_schmidt(m);
        const xform::mat3<T> g = xform::from_glm(glm::orthonormalize(xform::to_glm(m)));
        worst = std::fmax(worst, xt::max_abs_diff(xt::to_ld(g), gs));
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::to_ld(g), gs), 8);
        XT_EXPECT_EPS(T, xt::orthogonality_error(gs), 3);
        XT_EXPECT_EPS(T, xt::max_abs_diff(xt::normalize(xt::to_ld(m[0])), gs[0]), 2);  // column 0 kept
        EXPECT_EQ(xt::det(xt::to_ld(gs)) > 0, xt::det(xt::to_ld(m)) > 0);
    }
    std::printf("[measured] %s: orthonormalize_gram_schmidt vs glm::orthonormalize, worst %.2Lf eps\n", type_name<T>(), worst / xt::eps<T>());
}

TYPED_TEST(Frame, GramSchmidtIsNotTheNearestRotation) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(14);
    for (const ld noise : {1e-3L, 1e-2L, 1e-1L}) {
        ld sum = 0, worst = 0;
        const int n = 2000;
        for (int i = 0; i < n; ++i) {
            const xform::mat3<T> m = xt::from_ld<T>(noisy(r, random_rotation(r), noise));
            if (xt::det(xt::to_ld(m)) <= 0) continue;
            const lmat3 ml = xt::to_ld(m);
            const lmat3 gs = xt::to_ld(xform::orthonormalize_gram_schmidt(m));
            const lmat3 q = xt::to_ld(xform::nearest_rotation(m));
            const ld d = xt::rotation_distance(q, gs);
            sum += d;
            worst = std::fmax(worst, d);
            EXPECT_LE(frobenius_distance2(ml, q), frobenius_distance2(ml, gs) + 8 * xt::eps<T>());
        }
        std::printf("[measured] %s: Gram-Schmidt vs nearest rotation at noise %.0Le: mean %.4Lf rad, worst %.4Lf rad\n", type_name<T>(), noise,
                    sum / n, worst);
        EXPECT_GT(sum / n, noise / 4);  // GS's error is of the order of the noise itself
    }
}

TYPED_TEST(Frame, GramSchmidtEdgesCompleteDependentColumnsWhereGlmGivesNan) {
    using T = TypeParam;
    using V = xform::vec3<T>;
    EXPECT_EQ(xform::orthonormalize_gram_schmidt(xform::mat3<T>::zero()), xform::mat3<T>::identity());
    EXPECT_TRUE(all_nan(xform::from_glm(glm::orthonormalize(xform::to_glm(xform::mat3<T>::zero())))));
    std::printf("[glm defect] %s glm::orthonormalize: the zero matrix and dependent columns give NaN\n", type_name<T>());
    for (const xform::mat3<T>& m : {xform::mat3<T>(V(1, 2, 3), V(2, 4, 6), V(0, 0, 0)), xform::mat3<T>(V(0, 0, 0), V(0, 1, 0), V(0, 1, 0)),
                                     xform::mat3<T>(V(0, 0, 2), V(0, 0, 0), V(1, 0, 0))}) {
        const xform::mat3<T> gs = xform::orthonormalize_gram_schmidt(m);
        XT_EXPECT_EPS(T, xt::orthogonality_error(gs), 3) << m;
        const glm::mat<3, 3, T, glm::defaultp> g = glm::orthonormalize(xform::to_glm(m));
        EXPECT_TRUE(std::isnan(g[1][0]) || std::isnan(g[2][0])) << "GLM's orthonormalize on a dependent set";
    }
    // a dependent column 2 is completed as column 0 x column 1: a rotation
    const xform::mat3<T> c = xform::orthonormalize_gram_schmidt(xform::mat3<T>(V(2, 0, 0), V(1, 3, 0), V(1, 1, 0)));
    EXPECT_EQ(c, xform::mat3<T>::identity());
}

// ---- quaternion of the nearest rotation -------------------------------------------------------------

TYPED_TEST(Frame, QuatFromMatrixNearestRecoversTheRotationOfAScaledMatrix) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(15);
    ld worst = 0, worst_glm_norm = 0;
    for (int i = 0; i < 300; ++i) {
        const xt::lquat ref = r.unit_quat();
        const lmat3 rot = xt::to_lmat3(ref);
        for (const ld s : {2.5L, 1e-3L, 40.0L}) {
            const xform::mat3<T> m = xt::from_ld<T>(rot * s);
            const xform::quat<T> q = xform::quat_from_matrix_nearest(m);
            const xt::lquat exact = xt::lquat_from_lmat3(nearest_rotation_ld(xt::to_ld(m)));
            worst = std::fmax(worst, xt::quat_distance_up_to_sign(exact, q));
            XT_EXPECT_EPS(T, xt::quat_distance_up_to_sign(exact, q), 4) << static_cast<double>(s);
            XT_EXPECT_EPS(T, xt::unit_norm_error(q), 2);
            EXPECT_GE(q.w, T(0));
            XT_EXPECT_EPS(T, xt::quat_rotation_distance(ref, q), 6) << static_cast<double>(s);
        }
        // to_quat assumes a rotation: on 2.5 R it is silently non-unit
        const xform::quat<T> wrong = xform::to_quat(xt::from_ld<T>(rot * 2.5L));
        EXPECT_GT(xt::unit_norm_error(wrong), 0.3L);
        // and so is GLM's quat_cast (it has no nearest-rotation variant)
        const xform::quat<T> gwrong = xform::from_glm(glm::quat_cast(xform::to_glm(xt::from_ld<T>(rot * 2.5L))));
        EXPECT_GT(xt::unit_norm_error(gwrong), 0.3L);
        worst_glm_norm = std::fmax(worst_glm_norm, xt::unit_norm_error(gwrong));
        // the mat4 overload: a TRS model matrix
        xform::mat4<T> trs(xt::from_ld<T>(rot * ldiag(2, 3, 0.5L)));
        trs[3] = xform::vec4<T>(5, -6, 7, 1);
        const xform::quat<T> q4 = xform::quat_from_matrix_nearest(trs);
        EXPECT_EQ(q4, xform::quat_from_matrix_nearest(xform::linear_part(trs)));
    }
    std::printf("[measured] %s: quat_from_matrix_nearest of scaled rotations, worst %.2Lf eps; glm::quat_cast(2.5 R): |1 - |q|| up to %.3Lf\n",
                type_name<T>(), worst / xt::eps<T>(), worst_glm_norm);
    EXPECT_EQ(xform::quat_from_matrix_nearest(xform::mat3<T>::zero()), xform::quat<T>());
}

} // namespace
