// TRS transforms (include/xform/trs.hpp): the matrix and its decomposition, points, vectors and
// normals, the exact and the TRS inverse, exact and approximate composition, interpolation,
// against long double references and GLM (translate * mat4_cast * scale, inverse, decompose).
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <xform/trs.hpp>

#include "core_support.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lquat;
using xt::lvec3;
using xt::nan_v, xt::random_unit_quat, xt::random_vec3, xt::record_measured, xt::rel_mat_err, xt::str, xt::type_name,
    xt::worst_case;

template <class T>
class Trs : public ::testing::Test {};
TYPED_TEST_SUITE(Trs, xt::Scalars, xt::ScalarNames);

/// Positive scales of magnitude 10^[-1, 1).
template <class T>
xform::vec3<T> rscale(xt::rng& r) {
    return {static_cast<T>(std::pow(10.0L, r.uniform(-1, 1))), static_cast<T>(std::pow(10.0L, r.uniform(-1, 1))),
            static_cast<T>(std::pow(10.0L, r.uniform(-1, 1)))};
}

template <class T>
xform::trs<T> random_trs(xt::rng& r) {
    xform::quat<T> q = random_unit_quat<T>(r);
    if (q.w < T(0)) q = -q;
    return {random_vec3<T>(r), q, rscale<T>(r)};
}

/// t + R (s (*) p) in long double, from the rounded parts.
template <class T>
lvec3 ld_point(const xform::trs<T>& a, const xform::vec3<T>& p) {
    const lvec3 sp = {static_cast<ld>(a.scale.x) * static_cast<ld>(p.x), static_cast<ld>(a.scale.y) * static_cast<ld>(p.y),
                      static_cast<ld>(a.scale.z) * static_cast<ld>(p.z)};
    return xt::rotate(xt::normalize(xt::to_ld(a.rotation)), sp) + xt::to_ld(a.translation);
}

template <class T>
glm::mat<4, 4, T, glm::defaultp> glm_trs(const xform::trs<T>& a) {
    const glm::mat<4, 4, T, glm::defaultp> i(T(1));
    return glm::scale(glm::translate(i, xform::to_glm(a.translation)) * glm::mat4_cast(xform::to_glm(a.rotation)), xform::to_glm(a.scale));
}

// ---- the type and the matrix -----------------------------------------------------------------------

TEST(TrsApi, LayoutDefaultAndConstexpr) {
    static_assert(sizeof(xform::trsf) == 10 * sizeof(float));
    static_assert(std::is_trivially_copyable_v<xform::trsd>);
    static_assert(std::is_standard_layout_v<xform::trsf>);
    static_assert(std::is_aggregate_v<xform::trsf>);
    constexpr xform::trsd id{};
    static_assert(id.scale.x == 1 && id.scale.z == 1 && id.rotation.w == 1 && id.translation.y == 0);
    constexpr xform::trsd a{{1, 2, 3}, xform::quatd::from_xyzw(0, 0, 1, 0), {2, 3, 4}};  // scale, pi about z, move
    static_assert(xform::transform_point(a, xform::vec3d(1, 1, 1)).x == -1);
    static_assert(xform::transform_point(a, xform::vec3d(1, 1, 1)).y == -1);
    static_assert(xform::transform_point(a, xform::vec3d(1, 1, 1)).z == 7);
    static_assert(xform::transform_vector(a, xform::vec3d(1, 0, 0)).x == -2);
    static_assert(xform::transform_normal(a, xform::vec3d(0, 0, 4)).z == 1);
    static_assert(xform::trsd::identity().scale.y == 1);
}

TYPED_TEST(Trs, ToMat4IsTranslateRotateScaleAsGlmBuildsIt) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(401);
    worst_case w;
    for (int i = 0; i < 500; ++i) {
        const xform::trs<T> a = random_trs<T>(r);
        const xform::mat4<T> m = xform::to_mat4(a);
        EXPECT_EQ(m.row(3), xform::vec4<T>(0, 0, 0, 1));
        EXPECT_TRUE(xform::approx_equal(m, xform::from_glm(glm_trs(a)), 8));
        // Against long double: columns s_i R e_i.
        const xt::lmat3 rl = xt::to_lmat3(xt::to_ld(a.rotation));
        ld e = 0;
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k)
                e = std::fmax(e, std::fabs(rl.at(k, c) * static_cast<ld>(a.scale[c]) - static_cast<ld>(m[c][k])) / static_cast<ld>(a.scale[c]));
        w.add(e / xt::eps<T>(), [&] { return str(i); });
        EXPECT_EQ(m[3].xyz(), a.translation);
    }
    record_measured(std::string("to_mat4(trs) columns vs long double (relative to s_i), ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 4);
}

TYPED_TEST(Trs, PointsVectorsAndNormals) {
    using T = TypeParam;
    xt::rng r(402);
    worst_case wp;
    for (int i = 0; i < 500; ++i) {
        const xform::trs<T> a = random_trs<T>(r);
        const xform::mat4<T> m = xform::to_mat4(a);
        const xform::vec3<T> p = random_vec3<T>(r);
        const ld scale = xt::length(xt::to_ld(p)) * static_cast<ld>(xform::max_abs(a.scale)) + xt::length(xt::to_ld(a.translation));
        wp.add(xt::max_abs_diff(ld_point(a, p), xform::transform_point(a, p)) / std::fmax(1, scale) / xt::eps<T>(), [&] { return str(i); });
        EXPECT_TRUE(xform::approx_equal(xform::transform_point(a, p), xform::transform_point(m, p), 64));
        EXPECT_TRUE(xform::approx_equal(xform::transform_vector(a, p), xform::transform_vector(m, p), 64));
        // Normals stay perpendicular to transformed tangents.
        const xform::vec3<T> n = xform::normalize(random_vec3<T>(r));
        const xform::vec3<T> tangent = xform::cross(n, random_vec3<T>(r));
        const xform::vec3<T> nt = xform::normalize(xform::transform_normal(a, n));
        const xform::vec3<T> tt = xform::normalize(xform::transform_vector(a, tangent));
        EXPECT_LE(std::fabs(xform::dot(nt, tt)), 256 * std::numeric_limits<T>::epsilon());
        EXPECT_TRUE(xform::approx_equal(xform::transform_normal(a, n), xform::normal_matrix(m) * n, 256));
    }
    record_measured(std::string("transform_point(trs) vs long double, ") + type_name<T>(), wp.err);
    EXPECT_LE(wp.err, 4);
}

// ---- from a matrix ----------------------------------------------------------------------------------

TYPED_TEST(Trs, ToTrsInvertsToMat4) {
    using T = TypeParam;
    xt::rng r(403);
    for (int i = 0; i < 500; ++i) {
        xform::trs<T> a = random_trs<T>(r);
        if (i % 2) a.scale.z = -a.scale.z;  // the default policy keeps a negative z scale
        const xform::trs_result<T> b = xform::to_trs(xform::to_mat4(a));
        EXPECT_TRUE(b.exact());
        EXPECT_TRUE(xform::approx_equal(b.value, a, 32)) << b.value.scale << a.scale;
        EXPECT_EQ(b.value.translation, a.translation);
    }
}

TYPED_TEST(Trs, ToTrsFlagsShearSingularNotAffineAndNan) {
    using T = TypeParam;
    xt::rng r(404);
    const xform::trs<T> a = random_trs<T>(r);
    xform::shear_factors<T> h;
    h.xy = T(0.2);
    const xform::mat4<T> sheared = xform::to_mat4(a) * xform::shearing(h);
    const xform::trs_result<T> s = xform::to_trs(sheared);
    EXPECT_EQ(s.status, xform::decompose_status::ok);
    EXPECT_TRUE(s.sheared);
    EXPECT_FALSE(s.exact());
    // The x axis is mapped exactly, and the volume is kept.
    EXPECT_TRUE(xform::approx_equal(xform::transform_vector(s.value, xform::vec3<T>(1, 0, 0)), xform::transform_vector(sheared, xform::vec3<T>(1, 0, 0)), 16));
    EXPECT_NEAR(xform::determinant(xform::to_mat4(s.value)), xform::determinant(sheared), 64 * std::numeric_limits<T>::epsilon() * std::fabs(xform::determinant(sheared)));
    xform::trs<T> z = a;
    z.scale.y = T(0);
    const xform::trs_result<T> zs = xform::to_trs(xform::to_mat4(z));
    EXPECT_EQ(zs.status, xform::decompose_status::singular);
    EXPECT_FALSE(zs.sheared);
    EXPECT_TRUE(xform::same_rotation(zs.value.rotation, z.rotation, 16));
    xform::mat4<T> p = xform::to_mat4(a);
    p[2].w = T(0.5);
    EXPECT_EQ(xform::to_trs(p).status, xform::decompose_status::not_affine);
    xform::mat4<T> n = xform::to_mat4(a);
    n[1].y = nan_v<T>();
    const xform::trs_result<T> nr = xform::to_trs(n);
    EXPECT_EQ(nr.status, xform::decompose_status::not_finite);
    EXPECT_TRUE(std::isnan(nr.value.scale.x) && std::isnan(nr.value.rotation.w));
    EXPECT_FALSE(nr.exact());
}

TYPED_TEST(Trs, ToTrsMatchesGlmDecomposeForPositiveScales) {
    using T = TypeParam;
    xt::rng r(405);
    for (int i = 0; i < 200; ++i) {
        const xform::trs<T> a = random_trs<T>(r);
        glm::vec<3, T, glm::defaultp> s, t, k;
        glm::qua<T, glm::defaultp> q;
        glm::vec<4, T, glm::defaultp> p;
        ASSERT_TRUE(glm::decompose(glm_trs(a), s, q, t, k, p));
        const xform::trs_result<T> b = xform::to_trs(xform::to_mat4(a));
        EXPECT_TRUE(xform::approx_equal(xform::from_glm(s), b.value.scale, 16));
        EXPECT_TRUE(xform::same_rotation(xform::from_glm(q), b.value.rotation, 16));
        EXPECT_TRUE(xform::approx_equal(xform::from_glm(t), b.value.translation, 4));
    }
}

// ---- inverse --------------------------------------------------------------------------------------

TYPED_TEST(Trs, InverseMat4IsExactForAnyScale) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(406);
    worst_case w;
    for (int i = 0; i < 500; ++i) {
        const xform::trs<T> a = random_trs<T>(r);
        const xform::mat4<T> inv = xform::inverse_mat4(a);
        EXPECT_EQ(inv.row(3), xform::vec4<T>(0, 0, 0, 1));
        const xform::vec3<T> p = random_vec3<T>(r);
        const xform::vec3<T> back = xform::transform_point(inv, xform::transform_point(a, p));
        const ld scale = xt::length(xt::to_ld(p)) + xt::length(xt::to_ld(a.translation)) / static_cast<ld>(std::fmin(a.scale.x, std::fmin(a.scale.y, a.scale.z)));
        w.add(xt::max_abs_diff(xt::to_ld(p), back) / std::fmax(1, scale) / xt::eps<T>(), [&] { return str(i); });
        EXPECT_TRUE(xform::approx_equal(inv, xform::from_glm(glm::inverse(glm_trs(a))), 64));
        EXPECT_TRUE(xform::approx_equal(inv, xform::affine_inverse(xform::to_mat4(a)), 64));
    }
    record_measured(std::string("inverse_mat4(a) * (a p) vs p, ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 16);
    xform::trs<T> z;
    z.scale.x = T(0);
    EXPECT_FALSE(xform::is_finite(xform::inverse_mat4(z)));
}

TYPED_TEST(Trs, TryInverseExistsForUniformOrAlignedScale) {
    using T = TypeParam;
    xt::rng r(407);
    for (int i = 0; i < 200; ++i) {
        xform::trs<T> a = random_trs<T>(r);
        a.scale = xform::vec3<T>(a.scale.x);
        const std::optional<xform::trs<T>> b = xform::try_inverse(a);
        ASSERT_TRUE(b.has_value());
        EXPECT_EQ(b->scale, xform::vec3<T>(T(1) / a.scale.x));
        EXPECT_TRUE(xform::approx_equal(xform::to_mat4(*b), xform::inverse_mat4(a), 32));
        const xform::vec3<T> p = random_vec3<T>(r);
        const ld scale = xt::length(xt::to_ld(p)) + xt::length(xt::to_ld(a.translation)) / static_cast<ld>(a.scale.x);
        EXPECT_LE(xt::max_abs_diff(xt::to_ld(p), xform::transform_point(*b, xform::transform_point(a, p))) / scale / xt::eps<T>(), 16);
        // Non-uniform scale under a generic rotation: the inverse is sheared.
        xform::trs<T> c = random_trs<T>(r);
        c.scale = xform::vec3<T>(1, 2, 3);
        EXPECT_FALSE(xform::try_inverse(c).has_value());
    }
    // A quarter turn about z maps x to y: S^-1 R^-1 = R^-1 S' with S' = diag(1/3, 1/2, 1/4).
    const T h = static_cast<T>(xt::rng::pi() / 4);
    const xform::trs<T> q{{1, 2, 3}, xform::quat<T>(xform::vec3<T>(0, 0, std::sin(h)), std::cos(h)), {2, 3, 4}};
    const std::optional<xform::trs<T>> qi = xform::try_inverse(q);
    ASSERT_TRUE(qi.has_value());
    EXPECT_TRUE(xform::approx_equal(qi->scale, xform::vec3<T>(T(1) / 3, T(0.5), T(0.25)), 8)) << qi->scale;
    EXPECT_TRUE(xform::approx_equal(xform::to_mat4(*qi), xform::inverse_mat4(q), 16));
    xform::trs<T> z;
    z.scale.y = T(0);
    EXPECT_FALSE(xform::try_inverse(z).has_value());
    xform::trs<T> n;
    n.translation.x = nan_v<T>();
    EXPECT_FALSE(xform::try_inverse(n).has_value());
}

// ---- composition ----------------------------------------------------------------------------------

TYPED_TEST(Trs, ComposeIsTheMatrixProduct) {
    using T = TypeParam;
    xt::rng r(408);
    for (int i = 0; i < 200; ++i) {
        const xform::trs<T> a = random_trs<T>(r), b = random_trs<T>(r);
        const xform::mat4<T> m = xform::compose(a, b);
        EXPECT_TRUE(xform::approx_equal(m, xform::from_glm(glm_trs(a) * glm_trs(b)), 32));
        const xform::vec3<T> p = random_vec3<T>(r);
        EXPECT_TRUE(xform::approx_equal(xform::transform_point(m, p), xform::transform_point(a, xform::transform_point(b, p)), 128));
    }
}

TYPED_TEST(Trs, ComposeApproxIsExactForUniformOrAlignedScaleAndFlagsTheRest) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(409);
    worst_case approx;
    for (int i = 0; i < 200; ++i) {
        xform::trs<T> a = random_trs<T>(r);
        const xform::trs<T> b = random_trs<T>(r);
        // Uniform outer scale: always a TRS.
        xform::trs<T> u = a;
        u.scale = xform::vec3<T>(a.scale.y);
        const xform::trs_compose_result<T> cu = xform::compose_approx(u, b);
        EXPECT_TRUE(cu.exact);
        EXPECT_TRUE(xform::approx_equal(xform::to_mat4(cu.value), xform::compose(u, b), 64));
        EXPECT_TRUE(xform::approx_equal(cu.value.rotation, u.rotation * b.rotation, 1));
        // Non-uniform outer scale under a generic rotation: sheared, flagged, decompose's TRS.
        const xform::trs_compose_result<T> cn = xform::compose_approx(a, b);
        EXPECT_FALSE(cn.exact);
        const xform::trs_result<T> d = xform::to_trs(xform::compose(a, b));
        EXPECT_TRUE(d.sheared);
        // The same computation twice (bitwise equal unless multiply-adds are contracted differently).
        EXPECT_TRUE(xform::approx_equal(cn.value.translation, d.value.translation, 1));
        EXPECT_TRUE(xform::approx_equal(cn.value.rotation, d.value.rotation, 1));
        EXPECT_TRUE(xform::approx_equal(cn.value.scale, d.value.scale, 1));
        EXPECT_TRUE(xform::approx_equal(cn.value.translation, xform::compose(a, b)[3].xyz(), 1));
        approx.add(rel_mat_err(xform::compose(a, b), xform::to_mat4(cn.value)), [&] { return str(i); });
    }
    // What dropping the shear costs: the largest entry error relative to max(1, max |m_ij|).
    std::printf("[measured] compose_approx of random non-uniform TRS pairs, dropped shear, %s: relative matrix error %.3Lg\n",
                type_name<T>(), approx.err);
    ::testing::Test::RecordProperty("compose_approx_error", str(static_cast<double>(approx.err)));
    // Aligned: the inner rotation maps axes onto axes (a quarter turn about z swaps x and y scales).
    const T h = static_cast<T>(xt::rng::pi() / 4);
    const xform::trs<T> a{{1, 2, 3}, xform::quat<T>(), {2, 3, 5}};
    const xform::trs<T> b{{1, 1, 1}, xform::quat<T>(xform::vec3<T>(0, 0, std::sin(h)), std::cos(h)), {1, 1, 1}};
    const xform::trs_compose_result<T> c = xform::compose_approx(a, b);
    EXPECT_TRUE(c.exact);
    EXPECT_TRUE(xform::approx_equal(c.value.scale, xform::vec3<T>(3, 2, 5), 8)) << c.value.scale;
    EXPECT_TRUE(xform::approx_equal(xform::to_mat4(c.value), xform::compose(a, b), 16));
    // Negative scales are kept where they are.
    const xform::trs<T> neg{{0, 0, 0}, xform::quat<T>(), {-1, -1, -1}};
    const xform::trs_compose_result<T> cneg = xform::compose_approx(neg, b);
    EXPECT_TRUE(cneg.exact);
    EXPECT_EQ(cneg.value.scale, xform::vec3<T>(-1, -1, -1));
}

// ---- interpolation and comparison -----------------------------------------------------------------

TYPED_TEST(Trs, InterpolateLerpsTranslationAndScaleAndSlerpsRotation) {
    using T = TypeParam;
    xt::rng r(410);
    for (int i = 0; i < 200; ++i) {
        const xform::trs<T> a = random_trs<T>(r), b = random_trs<T>(r);
        const xform::trs<T> z = xform::interpolate(a, b, T(0));
        EXPECT_EQ(z.translation, a.translation);
        EXPECT_EQ(z.rotation, a.rotation);
        EXPECT_EQ(z.scale, a.scale);
        EXPECT_TRUE(xform::approx_equal(xform::interpolate(a, b, T(1)), b, 4));
        const xform::trs<T> m = xform::interpolate(a, b, T(0.4));
        EXPECT_TRUE(xform::approx_equal(m.scale, xform::lerp(a.scale, b.scale, T(0.4)), 1));
        EXPECT_TRUE(xform::approx_equal(m.translation, xform::lerp(a.translation, b.translation, T(0.4)), 1));
        EXPECT_TRUE(xform::approx_equal(m.rotation, xform::slerp(a.rotation, b.rotation, T(0.4)), 1));
    }
}

TYPED_TEST(Trs, ApproxEqualComparesParts) {
    using T = TypeParam;
    const xform::trs<T> a{{1, 2, 3}, xform::normalize(xform::quat<T>::from_xyzw(1, 2, 3, 4)), {1, 2, 3}};
    EXPECT_TRUE(xform::approx_equal(a, xform::trs<T>{a.translation, -a.rotation, a.scale}));
    EXPECT_FALSE(xform::approx_equal(a, xform::trs<T>{a.translation, a.rotation, {1, 2, T(3.01)}}));
    // Same matrix, different parts: (-1, -1, 1) and a half turn about z.
    const xform::trs<T> m1{{}, xform::quat<T>(), {-1, -1, 1}};
    const xform::trs<T> m2{{}, xform::quat<T>::from_xyzw(0, 0, 1, 0), {1, 1, 1}};
    EXPECT_TRUE(xform::approx_equal(xform::to_mat4(m1), xform::to_mat4(m2), 1));
    EXPECT_FALSE(xform::approx_equal(m1, m2));
    EXPECT_FALSE(xform::approx_equal(a, xform::trs<T>{a.translation, a.rotation, {nan_v<T>(), 2, 3}}));
}

} // namespace
