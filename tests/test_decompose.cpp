// Decomposition (include/xform/decompose.hpp): M = P * T * R * H * S. Round trips both ways,
// a long double Gram-Schmidt reference, the reflection and zero-scale policies, non-affine,
// projective and non-finite input, and GLM's `decompose` (gtx/matrix_decompose.hpp): agreement
// where the policies agree, and its defects and policy differences recorded.
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <xform/decompose.hpp>

#include "core_support.hpp"
#include "rotation_reference.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::lquat;
using xt::lvec3;
using xt::any_nan, xt::nan_v, xt::random_unit_quat, xt::record_glm_defect, xt::record_glm_policy, xt::record_measured,
    xt::rel_mat_err, xt::str, xt::type_name, xt::worst_case;

template <class T>
class Decompose : public ::testing::Test {};
TYPED_TEST_SUITE(Decompose, xt::Scalars, xt::ScalarNames);

template <class T>
bool any_nan(const xform::decomposition<T>& d) {
    return any_nan(d.translation) || any_nan(d.rotation) || any_nan(d.scale) || std::isnan(d.shear.xy) ||
           std::isnan(d.shear.xz) || std::isnan(d.shear.yz) || std::isnan(d.perspective.x) || std::isnan(d.perspective.w);
}
template <class T>
bool all_nan(const xform::mat4<T>& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isnan(m[c][r])) return false;
    return true;
}

/// Random parts: translation in [-10, 10), a uniform rotation, scales of magnitude 10^[-1, 1)
/// (positive, or z negative when `negative_z`), shear factors in [-shear, shear).
template <class T>
xform::decomposition<T> random_parts(xt::rng& r, ld shear = 1, bool negative_z = false) {
    xform::decomposition<T> d;
    d.translation = xform::vec3<T>(static_cast<T>(r.uniform(-10, 10)), static_cast<T>(r.uniform(-10, 10)),
                                   static_cast<T>(r.uniform(-10, 10)));
    d.rotation = random_unit_quat<T>(r);
    if (d.rotation.w < T(0)) d.rotation = -d.rotation;
    for (int i = 0; i < 3; ++i) d.scale[i] = static_cast<T>(std::pow(10.0L, r.uniform(-1, 1)));
    if (negative_z) d.scale.z = -d.scale.z;
    d.shear.xy = static_cast<T>(r.uniform(-shear, shear));
    d.shear.xz = static_cast<T>(r.uniform(-shear, shear));
    d.shear.yz = static_cast<T>(r.uniform(-shear, shear));
    return d;
}

// ---- long double reference: Gram-Schmidt of the rounded linear part -----------------------------

struct ld_parts {
    lquat rotation;
    lvec3 scale;
    ld xy = 0, xz = 0, yz = 0;
};

/// The QR of the linear part by Gram-Schmidt in long double, two passes, z scale taking the sign.
template <class T>
ld_parts ld_decompose(const xform::mat4<T>& m) {
    lvec3 q[3];
    ld u[3][3] = {};  // u[r][c]
    for (int c = 0; c < 3; ++c) {
        lvec3 v = xt::to_ld(m[c].xyz());
        for (int pass = 0; pass < 2; ++pass)
            for (int r = 0; r < c; ++r) {
                const ld d = xt::dot(q[r], v);
                u[r][c] += d;
                v = v - q[r] * d;
            }
        u[c][c] = xt::length(v);
        q[c] = v / u[c][c];
    }
    if (xt::dot(q[0], xt::cross(q[1], q[2])) < 0) {
        q[2] = -q[2];
        u[2][2] = -u[2][2];
    }
    xt::lmat3 qm;
    for (int c = 0; c < 3; ++c) qm.c[c] = q[c];
    ld_parts p;
    p.rotation = xt::lquat_from_lmat3(qm);
    p.scale = {u[0][0], u[1][1], u[2][2]};
    p.xy = u[0][1] / u[1][1];
    p.xz = u[0][2] / u[2][2];
    p.yz = u[1][2] / u[2][2];
    return p;
}

template <class T>
ld max_rel_diff(lvec3 ref, const xform::vec3<T>& v) {
    ld e = 0;
    for (int i = 0; i < 3; ++i) e = std::fmax(e, std::fabs(ref[i] - static_cast<ld>(v[i])) / std::fabs(ref[i]));
    return e;
}

// ---- the factorization ------------------------------------------------------------------------

TYPED_TEST(Decompose, RecomposeIsTranslationRotationShearScaleInThatOrder) {
    using T = TypeParam;
    xt::rng r(201);
    const xform::decomposition<T> d = random_parts<T>(r);
    const xform::mat4<T> expected = xform::translation(d.translation) * xform::to_mat4(d.rotation) *
                                    xform::shearing(d.shear) * xform::scaling(d.scale);
    EXPECT_TRUE(xform::approx_equal(xform::recompose(d), expected, 8)) << xform::recompose(d) << "\n" << expected;
    EXPECT_EQ(xform::recompose(d).row(3), xform::vec4<T>(0, 0, 0, 1));
    // The shear factors mean what slide 6 says: xy adds xy * y to x.
    xform::decomposition<T> s;
    s.shear.xy = T(0.5);
    EXPECT_EQ(xform::recompose(s).at(0, 1), T(0.5));
    EXPECT_EQ(xform::recompose(xform::decomposition<T>{}), xform::mat4<T>::identity());
}

TYPED_TEST(Decompose, PureShearAndScaleComeBackExactly) {
    using T = TypeParam;
    // (Built through shear_factors: affine.hpp's single-pair builders do not compile, see the report.)
    xform::shear_factors<T> hxy;
    hxy.xy = T(0.5);
    const xform::decomposition<T> a = xform::decompose(xform::shearing(hxy));
    EXPECT_TRUE(a.ok());
    EXPECT_EQ(a.shear.xy, T(0.5));
    EXPECT_EQ(a.scale, xform::vec3<T>(1));
    EXPECT_EQ(a.rotation, xform::quat<T>());
    const xform::decomposition<T> b = xform::decompose(xform::translation(xform::vec3<T>(1, 2, 3)) * xform::scaling(xform::vec3<T>(2, 3, 4)));
    EXPECT_EQ(b.scale, xform::vec3<T>(2, 3, 4));
    EXPECT_EQ(b.translation, xform::vec3<T>(1, 2, 3));
    EXPECT_EQ(b.rotation, xform::quat<T>());
    EXPECT_EQ(b.perspective, xform::vec4<T>(0, 0, 0, 1));
    // A lower shear (yx) is not in the form: it becomes a rotation, an upper shear and scales.
    xform::shear_factors<T> hyx;
    hyx.yx = T(0.5);
    const xform::mat4<T> m = xform::shearing(hyx);
    const xform::decomposition<T> c = xform::decompose(m);
    EXPECT_TRUE(c.ok());
    EXPECT_EQ(c.shear.yx, T(0));
    EXPECT_GT(xform::angle(c.rotation), T(0.1));
    EXPECT_TRUE(xform::approx_equal(xform::recompose(c), m, 8));
}

TYPED_TEST(Decompose, DecomposeOfRecomposeGivesThePartsBack) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(202);
    worst_case rot, scl, shr;
    for (int i = 0; i < 2000; ++i) {
        const xform::decomposition<T> x = random_parts<T>(r, 1, i % 2 == 1);
        const xform::decomposition<T> y = xform::decompose(xform::recompose(x));
        ASSERT_TRUE(y.ok()) << i;
        EXPECT_EQ(y.translation, x.translation);
        EXPECT_EQ(y.perspective, xform::vec4<T>(0, 0, 0, 1));
        EXPECT_GE(y.rotation.w, T(0));
        rot.add(static_cast<ld>(xform::angular_distance(x.rotation, y.rotation)) / xt::eps<T>(), [&] { return str(i); });
        ld es = 0;
        for (int k = 0; k < 3; ++k) es = std::fmax(es, std::fabs(static_cast<ld>(y.scale[k]) / static_cast<ld>(x.scale[k]) - 1));
        scl.add(es / xt::eps<T>(), [&] { return str(i); });
        const ld eh = std::fmax(std::fabs(static_cast<ld>(y.shear.xy - x.shear.xy)),
                                std::fmax(std::fabs(static_cast<ld>(y.shear.xz - x.shear.xz)), std::fabs(static_cast<ld>(y.shear.yz - x.shear.yz))));
        shr.add(eh / xt::eps<T>(), [&] { return str(i); });
    }
    record_measured(std::string("decompose(recompose(x)) rotation angle, ") + type_name<T>(), rot.err);
    record_measured(std::string("decompose(recompose(x)) scale relative, ") + type_name<T>(), scl.err);
    record_measured(std::string("decompose(recompose(x)) shear absolute, ") + type_name<T>(), shr.err);
    EXPECT_LE(rot.err, 24) << rot.where;
    EXPECT_LE(scl.err, 24) << scl.where;
    EXPECT_LE(shr.err, 32) << shr.where;
}

TYPED_TEST(Decompose, RecomposeOfDecomposeGivesTheMatrixBack) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(203);
    worst_case w;
    for (int i = 0; i < 2000; ++i) {
        xform::mat4<T> m;
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 3; ++k) m[c][k] = static_cast<T>(r.uniform(-1, 1));
        for (const auto policy : {xform::reflection_policy::negate_z, xform::reflection_policy::negate_x, xform::reflection_policy::negate_y,
                                  xform::reflection_policy::negate_smallest, xform::reflection_policy::negate_all}) {
            const xform::decomposition<T> d = xform::decompose(m, policy);
            if (d.status != xform::decompose_status::ok) continue;  // a random matrix singular to 16 eps: vanishingly rare
            w.add(rel_mat_err(m, xform::recompose(d)) / xt::eps<T>(), [&] { return str(m); });
            EXPECT_EQ(xform::recompose(d).row(3), xform::vec4<T>(0, 0, 0, 1));
        }
    }
    record_measured(std::string("recompose(decompose(m)) for random affine m, relative to max |m_ij|, ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 8) << w.where;
}

TYPED_TEST(Decompose, AccuracyAgainstTheLongDoubleGramSchmidt) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(204);
    struct regime {
        const char* name;
        ld shear;
        ld scale_exp;  // scales 10^[-e, e)
    };
    for (const regime g : {regime{"shear 1, scales 0.1 .. 10", 1, 1}, regime{"shear 10, scales 0.1 .. 10", 10, 1},
                           regime{"shear 0, scales 1e-3 .. 1e3", 0, 3}}) {
        // Scale and shear are conditioned by kappa = max_j |column j| / |scale j| (the part of a
        // column that Gram-Schmidt keeps): their errors are measured raw and divided by kappa.
        worst_case rot, scl, shr, scl_k, shr_k, glm_rot;
        for (int i = 0; i < 1000; ++i) {
            xform::decomposition<T> x = random_parts<T>(r, g.shear, i % 2 == 1);
            for (int k = 0; k < 3; ++k) x.scale[k] = static_cast<T>(std::copysign(std::pow(10.0L, r.uniform(-g.scale_exp, g.scale_exp)), static_cast<ld>(x.scale[k])));
            const xform::mat4<T> m = xform::recompose(x);
            const ld_parts ref = ld_decompose(m);
            const xform::decomposition<T> d = xform::decompose(m);
            ld kappa = 1;
            for (int k = 0; k < 3; ++k) kappa = std::fmax(kappa, xt::length(xt::to_ld(m[k].xyz())) / std::fabs(ref.scale[k]));
            rot.add(xt::quat_rotation_distance(ref.rotation, d.rotation) / xt::eps<T>(), [&] { return str(m); });
            if (i % 2 == 0) {  // positive determinant: GLM's policy agrees
                glm::vec<3, T, glm::defaultp> gs, gt, gk;
                glm::qua<T, glm::defaultp> gq;
                glm::vec<4, T, glm::defaultp> gp;
                if (glm::decompose(xform::to_glm(m), gs, gq, gt, gk, gp))
                    glm_rot.add(xt::quat_rotation_distance(ref.rotation, xform::from_glm(gq)) / xt::eps<T>(), [&] { return str(m); });
            }
            const ld es = max_rel_diff(ref.scale, d.scale) / xt::eps<T>();
            scl.add(es, [&] { return str(m); });
            scl_k.add(es / kappa, [&] { return str(m); });
            const ld hs = std::fmax(1, std::fmax(std::fabs(ref.xy), std::fmax(std::fabs(ref.xz), std::fabs(ref.yz))));
            const ld eh = std::fmax(std::fabs(ref.xy - static_cast<ld>(d.shear.xy)),
                                    std::fmax(std::fabs(ref.xz - static_cast<ld>(d.shear.xz)), std::fabs(ref.yz - static_cast<ld>(d.shear.yz)))) /
                          hs / xt::eps<T>();
            shr.add(eh, [&] { return str(m); });
            shr_k.add(eh / kappa, [&] { return str(m); });
        }
        const std::string tail = std::string(", ") + g.name + ", " + type_name<T>();
        record_measured("decompose rotation vs long double" + tail, rot.err);
        record_measured("glm::decompose rotation vs long double" + tail, glm_rot.err);
        if (glm_rot.err > 8)  // one Gram-Schmidt pass: Q loses orthogonality in proportion to the shear
            record_glm_defect("glm::decompose rotation" + tail, str(static_cast<double>(glm_rot.err)) + " eps (xform " + str(static_cast<double>(rot.err)) + " eps)");
        record_measured("decompose scale vs long double (relative)" + tail, scl.err);
        record_measured("decompose scale vs long double (relative) / kappa" + tail, scl_k.err);
        record_measured("decompose shear vs long double (relative to max(1, |h|))" + tail, shr.err);
        record_measured("decompose shear vs long double (relative to max(1, |h|)) / kappa" + tail, shr_k.err);
        EXPECT_LE(rot.err, 8) << g.name << rot.where;
        // (4 + 2 h) kappa eps for shears up to h: the earlier axes' tilt out of their span (2 u
        // kappa_j, the first pass's rounding) times the column's component along them (|h| s_k);
        // derivation in tests/support/transform_accuracy.hpp. 4.64 (scale) and 4.05 (shear)
        // measured for h = 10 (GCC -O1 -ffp-contract=off -DXFORM_NO_SIMD, double)
        const ld bound_k = 4 + 2 * g.shear;
        EXPECT_LE(scl_k.err, bound_k) << g.name << scl_k.where;
        EXPECT_LE(shr_k.err, bound_k) << g.name << shr_k.where;
    }
}

// ---- negative determinant -----------------------------------------------------------------------

TYPED_TEST(Decompose, NegativeDeterminantPutsTheSignWhereThePolicySays) {
    using T = TypeParam;
    xt::rng r(205);
    xform::decomposition<T> x = random_parts<T>(r, 0);
    x.scale = xform::vec3<T>(2, 3, -4);
    const xform::mat4<T> m = xform::recompose(x);
    using P = xform::reflection_policy;
    const auto sign = [](const xform::vec3<T>& s) { return xform::vec3<T>(std::copysign(T(1), s.x), std::copysign(T(1), s.y), std::copysign(T(1), s.z)); };
    const xform::decomposition<T> z = xform::decompose(m);
    EXPECT_EQ(sign(z.scale), xform::vec3<T>(1, 1, -1));
    EXPECT_TRUE(xform::same_rotation(z.rotation, x.rotation, 8));
    EXPECT_EQ(sign(xform::decompose(m, P::negate_x).scale), xform::vec3<T>(-1, 1, 1));
    EXPECT_EQ(sign(xform::decompose(m, P::negate_y).scale), xform::vec3<T>(1, -1, 1));
    EXPECT_EQ(sign(xform::decompose(m, P::negate_smallest).scale), xform::vec3<T>(-1, 1, 1));  // |2| is smallest
    EXPECT_EQ(sign(xform::decompose(m, P::negate_all).scale), xform::vec3<T>(-1, -1, -1));
    // Ties go to the later axis: uniform -1 puts the sign on z.
    EXPECT_EQ(sign(xform::decompose(xform::scaling(xform::vec3<T>(-1, -1, -1)), P::negate_smallest).scale), xform::vec3<T>(1, 1, -1));
    // Every policy recomposes to the same matrix, with a proper rotation (w >= 0).
    for (const P p : {P::negate_z, P::negate_x, P::negate_y, P::negate_smallest, P::negate_all}) {
        const xform::decomposition<T> d = xform::decompose(m, p);
        EXPECT_TRUE(d.ok());
        EXPECT_GE(d.rotation.w, T(0));
        EXPECT_TRUE(xform::approx_equal(xform::recompose(d), m, 8)) << static_cast<int>(p);
    }
    // A TRS with x negative comes back with z negative and the rotation turned by pi about y.
    x.scale = xform::vec3<T>(-2, 3, 4);
    const xform::decomposition<T> n = xform::decompose(xform::recompose(x));
    EXPECT_TRUE(xform::approx_equal(n.scale, xform::vec3<T>(2, 3, -4), 16)) << n.scale;
    const xform::quat<T> half_y = xform::quat<T>::from_xyzw(0, 1, 0, 0);
    EXPECT_TRUE(xform::same_rotation(n.rotation, x.rotation * half_y, 16));
}

TYPED_TEST(Decompose, NegativeDeterminantWithShearRoundTripsUnderEveryPolicy) {
    using T = TypeParam;
    xt::rng r(206);
    using P = xform::reflection_policy;
    for (int i = 0; i < 200; ++i) {
        const xform::decomposition<T> x = random_parts<T>(r, 1, true);
        const xform::mat4<T> m = xform::recompose(x);
        for (const P p : {P::negate_z, P::negate_x, P::negate_y, P::negate_smallest, P::negate_all}) {
            const xform::decomposition<T> d = xform::decompose(m, p);
            EXPECT_TRUE(xform::approx_equal(xform::recompose(d), m, 16)) << static_cast<int>(p);
            EXPECT_LT(d.scale.x * d.scale.y * d.scale.z, T(0));
            // Idempotent: the parts a policy returns come back under it.
            const xform::decomposition<T> e = xform::decompose(xform::recompose(d), p);
            EXPECT_TRUE(xform::approx_equal(e.scale, d.scale, 64)) << static_cast<int>(p) << e.scale << d.scale;
        }
    }
}

// ---- zero scale -----------------------------------------------------------------------------------

TYPED_TEST(Decompose, OneZeroScaleKeepsTheRotation) {
    using T = TypeParam;
    xt::rng r(207);
    for (int axis = 0; axis < 3; ++axis)
        for (int i = 0; i < 50; ++i) {
            xform::decomposition<T> x = random_parts<T>(r, 0);
            x.scale[axis] = T(0);
            const xform::mat4<T> m = xform::recompose(x);
            const xform::decomposition<T> d = xform::decompose(m);
            EXPECT_EQ(d.status, xform::decompose_status::singular);
            EXPECT_FALSE(any_nan(d));
            EXPECT_NEAR(xform::norm(d.rotation), T(1), 2 * std::numeric_limits<T>::epsilon());
            EXPECT_TRUE(xform::same_rotation(d.rotation, x.rotation, 16)) << axis << " " << d.rotation << x.rotation;
            EXPECT_EQ(d.scale[axis], T(0));
            EXPECT_TRUE(xform::approx_equal(xform::recompose(d), m, 8)) << axis;
        }
}

TYPED_TEST(Decompose, TwoOrThreeZeroScalesGiveAUnitRotationAndTheSameMatrix) {
    using T = TypeParam;
    xt::rng r(208);
    for (int good = 0; good < 3; ++good) {
        xform::decomposition<T> x = random_parts<T>(r, 0);
        for (int k = 0; k < 3; ++k)
            if (k != good) x.scale[k] = T(0);
        const xform::mat4<T> m = xform::recompose(x);
        const xform::decomposition<T> d = xform::decompose(m);
        EXPECT_EQ(d.status, xform::decompose_status::singular);
        EXPECT_FALSE(any_nan(d));
        EXPECT_NEAR(xform::norm(d.rotation), T(1), 2 * std::numeric_limits<T>::epsilon());
        // The one axis that survives is mapped right; the others are not recoverable.
        const xform::vec3<T> e = xform::vec3<T>(good == 0 ? 1 : 0, good == 1 ? 1 : 0, good == 2 ? 1 : 0);
        EXPECT_TRUE(xform::approx_equal(xform::rotate(d.rotation, e), xform::rotate(x.rotation, e), 8));
        EXPECT_TRUE(xform::approx_equal(xform::recompose(d), m, 8)) << good;
    }
    const xform::mat4<T> z = xform::translation(xform::vec3<T>(1, 2, 3)) * xform::scaling(xform::vec3<T>(0));
    const xform::decomposition<T> d = xform::decompose(z);
    EXPECT_EQ(d.status, xform::decompose_status::singular);
    EXPECT_EQ(d.rotation, xform::quat<T>());
    EXPECT_EQ(d.scale, xform::vec3<T>(0));
    EXPECT_EQ(d.translation, xform::vec3<T>(1, 2, 3));
    EXPECT_EQ(xform::recompose(d), z);
}

TYPED_TEST(Decompose, ADependentNonzeroColumnIsSingularAndLosesItsDependentPart) {
    using T = TypeParam;
    // Column y = 2 * column x: no R H S form. Scale y is 0 and the column recomposes as zero.
    const xform::mat4<T> m({1, 0, 0, 0}, {2, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1});
    const xform::decomposition<T> d = xform::decompose(m);
    EXPECT_EQ(d.status, xform::decompose_status::singular);
    EXPECT_FALSE(any_nan(d));
    EXPECT_EQ(d.scale, xform::vec3<T>(1, 0, 1));
    EXPECT_EQ(d.shear.xy, T(0));
    EXPECT_EQ(xform::recompose(d)[1], xform::vec4<T>(0, 0, 0, 0));
    // Nearly dependent (beyond the tolerance) is not singular: a large shear, exact recomposition.
    const T tiny = 1024 * std::numeric_limits<T>::epsilon();
    const xform::mat4<T> n({1, 0, 0, 0}, {1, tiny, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1});
    const xform::decomposition<T> e = xform::decompose(n);
    EXPECT_TRUE(e.ok());
    EXPECT_EQ(e.scale.y, tiny);
    EXPECT_EQ(e.shear.xy, T(1) / tiny);
    EXPECT_TRUE(xform::approx_equal(xform::recompose(e), n, 4));
}

TYPED_TEST(Decompose, TinyAndHugeScalesAreNotSingular) {
    using T = TypeParam;
    xt::rng r(209);
    const bool f = std::is_same_v<T, float>;
    for (const ld s : {f ? 1e-30L : 1e-200L, f ? 1e-6L : 1e-15L, f ? 1e30L : 1e200L}) {
        xform::decomposition<T> x = random_parts<T>(r, 0);
        x.scale = xform::vec3<T>(1, static_cast<T>(s), 1);
        const xform::decomposition<T> d = xform::decompose(xform::recompose(x));
        EXPECT_TRUE(d.ok()) << static_cast<double>(s);
        EXPECT_LE(std::fabs(static_cast<ld>(d.scale.y) / s - 1) / xt::eps<T>(), 16) << static_cast<double>(s);
        EXPECT_TRUE(xform::same_rotation(d.rotation, x.rotation, 16)) << static_cast<double>(s);
        const xform::decomposition<T> u = xform::decompose(xform::scaling(static_cast<T>(s)));
        EXPECT_TRUE(u.ok());
        EXPECT_EQ(u.scale, xform::vec3<T>(static_cast<T>(s)));
        EXPECT_EQ(u.rotation, xform::quat<T>());
    }
}

// ---- bad input ------------------------------------------------------------------------------------

TYPED_TEST(Decompose, NanOrInfinityGivesNotFiniteAndNanParts) {
    using T = TypeParam;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k)
            for (const T bad : {nan_v<T>(), std::numeric_limits<T>::infinity()}) {
                xform::mat4<T> m;
                m[c][k] = bad;
                for (const xform::decomposition<T>& d : {xform::decompose(m), xform::decompose_projective(m)}) {
                    EXPECT_EQ(d.status, xform::decompose_status::not_finite);
                    EXPECT_TRUE(std::isnan(d.translation.x) && std::isnan(d.rotation.w) && std::isnan(d.scale.z) &&
                                std::isnan(d.shear.yz) && std::isnan(d.perspective.w));
                    EXPECT_TRUE(all_nan(xform::recompose(d)));
                }
            }
}

TYPED_TEST(Decompose, NotAffineDecomposesTheTopRowsAndProjectiveKeepsTheLastRow) {
    using T = TypeParam;
    xt::rng r(210);
    const xform::decomposition<T> x = random_parts<T>(r);
    xform::mat4<T> m = xform::recompose(x);
    m[0].w = T(0.1);  // last row (0.1, 0, 0, 1)
    const xform::decomposition<T> a = xform::decompose(m);
    EXPECT_EQ(a.status, xform::decompose_status::not_affine);
    EXPECT_EQ(a.perspective, xform::vec4<T>(0, 0, 0, 1));
    EXPECT_TRUE(xform::approx_equal(xform::recompose(a), xform::recompose(x), 16));
    const xform::decomposition<T> p = xform::decompose_projective(m);
    EXPECT_TRUE(p.ok());
    EXPECT_TRUE(xform::approx_equal(xform::recompose(p), m, 16)) << xform::recompose(p) << "\n" << m;
    // Within tol_eps of (0, 0, 0, 1) counts as affine; the noise is dropped.
    xform::mat4<T> n = xform::recompose(x);
    n[3].w = T(1) + 4 * std::numeric_limits<T>::epsilon();
    n[1].w = 2 * std::numeric_limits<T>::epsilon();
    EXPECT_TRUE(xform::decompose(n).ok());
    EXPECT_EQ(xform::recompose(xform::decompose(n)).row(3), xform::vec4<T>(0, 0, 0, 1));
    // An overall factor in m33 is not affine (GLM divides it out, see below).
    EXPECT_EQ(xform::decompose(xform::mat4<T>::identity() * T(2)).status, xform::decompose_status::not_affine);
}

TYPED_TEST(Decompose, ProjectiveRoundTripsIncludingPerspectiveProjections) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(211);
    worst_case w;
    for (int i = 0; i < 500; ++i) {
        xform::decomposition<T> x = random_parts<T>(r);
        x.perspective = xform::vec4<T>(static_cast<T>(r.uniform(-1, 1)), static_cast<T>(r.uniform(-1, 1)), static_cast<T>(r.uniform(-1, 1)),
                                       static_cast<T>(r.uniform(0.5L, 2)));
        const xform::mat4<T> m = xform::recompose(x);
        const xform::decomposition<T> d = xform::decompose_projective(m);
        ASSERT_TRUE(d.ok());
        w.add(rel_mat_err(m, xform::recompose(d)) / xt::eps<T>(), [&] { return str(m); });
    }
    record_measured(std::string("recompose(decompose_projective(m)), relative to max |m_ij|, ") + type_name<T>(), w.err);
    EXPECT_LE(w.err, 64) << w.where;
    // Right-handed perspective projections: m33 == 0.
    for (const T fovy : {T(0.5), T(1), T(2)}) {
        const xform::mat4<T> m = xform::from_glm(glm::perspectiveRH_NO(fovy, T(1.5), T(0.1), T(100)));
        const xform::decomposition<T> d = xform::decompose_projective(m);
        EXPECT_TRUE(d.ok());
        EXPECT_EQ(d.rotation, xform::quat<T>());
        EXPECT_LT(d.scale.z, T(0));  // the projection flips z: the default policy puts the sign there
        EXPECT_LE(rel_mat_err(m, xform::recompose(d)) / xt::eps<T>(), 8) << m << "\n" << xform::recompose(d);
        EXPECT_EQ(xform::decompose(m).status, xform::decompose_status::not_affine);
    }
}

TYPED_TEST(Decompose, ProjectiveWithAZeroScaleIsSingularAndFinite) {
    using T = TypeParam;
    xform::mat4<T> m = xform::scaling(xform::vec3<T>(1, 0, 1));
    m[0].w = T(0.5);
    m[1].w = T(0.25);  // cannot be reproduced through the zero column
    const xform::decomposition<T> d = xform::decompose_projective(m);
    EXPECT_EQ(d.status, xform::decompose_status::singular);
    EXPECT_FALSE(any_nan(d));
    EXPECT_EQ(xform::recompose(d).at(3, 0), T(0.5));
}

// ---- GLM ---------------------------------------------------------------------------------------------

template <class T>
struct glm_parts {
    bool ok;
    glm::vec<3, T, glm::defaultp> scale, translation, skew;
    glm::qua<T, glm::defaultp> rotation;
    glm::vec<4, T, glm::defaultp> perspective;
};
template <class T>
glm_parts<T> glm_decompose(const xform::mat4<T>& m) {
    glm_parts<T> g{};
    g.ok = glm::decompose(xform::to_glm(m), g.scale, g.rotation, g.translation, g.skew, g.perspective);
    return g;
}

TYPED_TEST(Decompose, MatchesGlmWhereThePoliciesAgree) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(212);
    worst_case rot, scl, shr;
    for (int i = 0; i < 1000; ++i) {
        const xform::decomposition<T> x = random_parts<T>(r, 1, false);
        const xform::mat4<T> m = xform::recompose(x);
        const xform::decomposition<T> d = xform::decompose(m);
        const glm_parts<T> g = glm_decompose(m);
        ASSERT_TRUE(g.ok);
        EXPECT_EQ(xform::from_glm(g.translation), d.translation);
        EXPECT_EQ(xform::from_glm(g.perspective), d.perspective);
        rot.add(static_cast<ld>(xform::angular_distance(xform::from_glm(g.rotation), d.rotation)) / xt::eps<T>(), [&] { return str(m); });
        scl.add(max_rel_diff(xt::to_ld(d.scale), xform::from_glm(g.scale)) / xt::eps<T>(), [&] { return str(m); });
        // GLM's Skew is (yz, xz, xy).
        const ld eh = std::fmax(std::fabs(static_cast<ld>(g.skew.x - d.shear.yz)),
                                std::fmax(std::fabs(static_cast<ld>(g.skew.y - d.shear.xz)), std::fabs(static_cast<ld>(g.skew.z - d.shear.xy))));
        shr.add(eh / xt::eps<T>(), [&] { return str(m); });
    }
    record_measured(std::string("xform vs glm::decompose rotation, ") + type_name<T>(), rot.err);
    record_measured(std::string("xform vs glm::decompose scale (relative), ") + type_name<T>(), scl.err);
    record_measured(std::string("xform vs glm::decompose shear, ") + type_name<T>(), shr.err);
    EXPECT_LE(rot.err, 16);
    EXPECT_LE(scl.err, 8);
    EXPECT_LE(shr.err, 32);
}

TYPED_TEST(Decompose, GlmNegatesAllThreeScales) {
    using T = TypeParam;
    xt::rng r(213);
    int agree = 0;
    for (int i = 0; i < 200; ++i) {
        const xform::decomposition<T> x = random_parts<T>(r, 1, true);
        const xform::mat4<T> m = xform::recompose(x);
        const glm_parts<T> g = glm_decompose(m);
        ASSERT_TRUE(g.ok);
        const xform::decomposition<T> all = xform::decompose(m, xform::reflection_policy::negate_all);
        EXPECT_TRUE(xform::approx_equal(xform::from_glm(g.scale), all.scale, 16)) << xform::from_glm(g.scale) << all.scale;
        EXPECT_TRUE(xform::same_rotation(xform::from_glm(g.rotation), all.rotation, 16));
        const xform::decomposition<T> z = xform::decompose(m);
        EXPECT_LT(z.scale.z, T(0));
        EXPECT_GT(z.scale.x, T(0));
        agree += g.scale.x < T(0) && g.scale.y < T(0) && g.scale.z < T(0);
    }
    EXPECT_EQ(agree, 200);
    const xform::mat4<T> m = xform::rotation_z(T(0.5)) * xform::scaling(xform::vec3<T>(1, 2, -3));
    const glm_parts<T> g = glm_decompose(m);
    const xform::decomposition<T> d = xform::decompose(m);
    record_glm_policy(std::string("decompose of Rz(0.5) * scale(1, 2, -3), ") + type_name<T>(),
                      "GLM scale " + str(xform::from_glm(g.scale)) + " rotation " + str(xform::from_glm(g.rotation)) + "; xform scale " +
                          str(d.scale) + " rotation " + str(d.rotation));
}

TYPED_TEST(Decompose, GlmDefectsAndPolicyDifferences) {
    using T = TypeParam;
    const bool f = std::is_same_v<T, float>;
    // 1. Perspective projections (m33 == 0): GLM divides by m33 and returns false.
    const xform::mat4<T> proj = xform::from_glm(glm::perspectiveRH_NO(T(1), T(1.5), T(0.1), T(100)));
    EXPECT_FALSE(glm_decompose(proj).ok);
    EXPECT_TRUE(xform::decompose_projective(proj).ok());
    record_glm_defect(std::string("glm::decompose(perspectiveRH_NO(1, 1.5, 0.1, 100)), ") + type_name<T>(),
                      "returns false (it divides by m33 == 0); xform::decompose_projective recomposes it within " +
                          str(static_cast<double>(rel_mat_err(proj, xform::recompose(xform::decompose_projective(proj))) / xt::eps<T>())) + " eps");
    // 2. An absolute determinant test: a uniform scale below eps^(1/3) fails.
    const T cbrt_eps = std::cbrt(std::numeric_limits<T>::epsilon());
    const T below = cbrt_eps * T(0.9), above = cbrt_eps * T(1.1);
    EXPECT_FALSE(glm_decompose(xform::scaling(below)).ok);
    EXPECT_TRUE(glm_decompose(xform::scaling(above)).ok);
    const xform::decomposition<T> small = xform::decompose(xform::scaling(below));
    EXPECT_TRUE(small.ok());
    EXPECT_EQ(small.scale, xform::vec3<T>(below));
    record_glm_defect(std::string("glm::decompose of a uniform scale s, ") + type_name<T>(),
                      "returns false for s below eps^(1/3) = " + str(cbrt_eps) + " (|det| < eps, an absolute test): fails at " +
                          str(below) + ", succeeds at " + str(above) + "; xform returns s exactly");
    // 3. Overflow: columns longer than sqrt(max) (float 1e20) give infinite scales and a non-unit quaternion.
    const T big = f ? T(1e20f) : T(1e160);
    const glm_parts<T> gb = glm_decompose(xform::rotation_z(T(0.5)) * xform::scaling(big));
    const xform::decomposition<T> db = xform::decompose(xform::rotation_z(T(0.5)) * xform::scaling(big));
    EXPECT_TRUE(db.ok());
    EXPECT_LE(std::fabs(static_cast<ld>(db.scale.x) / static_cast<ld>(big) - 1) / xt::eps<T>(), 4);
    EXPECT_LE(std::fabs(static_cast<ld>(xform::angle(db.rotation)) - static_cast<ld>(T(0.5))) / xt::eps<T>(), 4);
    const bool glm_broke = !std::isfinite(gb.scale.x) || std::fabs(glm::length(gb.rotation) - T(1)) > T(0.01);
    EXPECT_TRUE(glm_broke);
    record_glm_defect(std::string("glm::decompose of Rz(0.5) * scale(") + str(big) + "), " + type_name<T>(),
                      "ok = " + str(gb.ok) + ", scale " + str(xform::from_glm(gb.scale)) + ", |q| = " + str(glm::length(gb.rotation)) +
                          " (squares overflow); xform: scale " + str(db.scale) + ", angle " + str(xform::angle(db.rotation)));
    // 4. NaN input: GLM returns true with NaN parts; xform says not_finite.
    xform::mat4<T> n;
    n[0].x = nan_v<T>();
    EXPECT_TRUE(glm_decompose(n).ok);
    EXPECT_EQ(xform::decompose(n).status, xform::decompose_status::not_finite);
    record_glm_defect(std::string("glm::decompose with NaN in m[0][0], ") + type_name<T>(), "returns true (NaN scale and rotation)");
    // 5. Zero scale: GLM returns false; xform reports singular with a unit rotation (policy).
    const xform::mat4<T> zs = xform::rotation_z(T(0.5)) * xform::scaling(xform::vec3<T>(0, 1, 1));
    EXPECT_FALSE(glm_decompose(zs).ok);
    EXPECT_EQ(xform::decompose(zs).status, xform::decompose_status::singular);
    EXPECT_LE(std::fabs(static_cast<ld>(xform::angle(xform::decompose(zs).rotation)) - static_cast<ld>(T(0.5))) / xt::eps<T>(), 4);
    record_glm_policy(std::string("zero scale, ") + type_name<T>(), "GLM returns false; xform: status singular, rotation kept (angle " +
                                                                         str(xform::angle(xform::decompose(zs).rotation)) + ")");
    // 6. m33 != 1: GLM divides m by m33 (parts of m / m33); xform keeps m's parts and the factor in perspective.
    const xform::mat4<T> two = xform::mat4<T>::identity() * T(2);
    const glm_parts<T> g2 = glm_decompose(two);
    EXPECT_TRUE(g2.ok);
    EXPECT_EQ(xform::from_glm(g2.scale), xform::vec3<T>(1));
    const xform::decomposition<T> d2 = xform::decompose_projective(two);
    EXPECT_EQ(d2.scale, xform::vec3<T>(2));
    EXPECT_EQ(d2.perspective, xform::vec4<T>(0, 0, 0, 2));
    EXPECT_EQ(xform::recompose(d2), two);
    record_glm_policy(std::string("decompose of 2 I, ") + type_name<T>(),
                      "GLM: scale (1, 1, 1), perspective (0, 0, 0, 1) (of m / m33); xform decompose: not_affine; decompose_projective: scale (2, 2, 2), perspective (0, 0, 0, 2)");
    // 7. The sign of the quaternion: GLM's may have w < 0; xform's has w >= 0.
    int glm_negative_w = 0;
    xt::rng r(214);
    for (int i = 0; i < 200; ++i) {
        const xform::decomposition<T> x = random_parts<T>(r);
        const glm_parts<T> g = glm_decompose(xform::recompose(x));
        glm_negative_w += g.rotation.w < T(0);
        EXPECT_GE(xform::decompose(xform::recompose(x)).rotation.w, T(0));
    }
    record_glm_policy(std::string("quaternion sign, ") + type_name<T>(),
                      "GLM returned w < 0 for " + std::to_string(glm_negative_w) + " of 200 random TRS+shear matrices; xform always w >= 0");
}

TYPED_TEST(Decompose, ProjectiveMatchesGlmWhereM33IsOne) {
    using T = TypeParam;
    xt::rng r(215);
    worst_case w;
    for (int i = 0; i < 200; ++i) {
        xform::decomposition<T> x = random_parts<T>(r);
        const xform::vec3<T> p(static_cast<T>(r.uniform(-0.5L, 0.5L)), static_cast<T>(r.uniform(-0.5L, 0.5L)), static_cast<T>(r.uniform(-0.5L, 0.5L)));
        x.perspective = xform::vec4<T>(p, T(1) - xform::dot(p, x.translation));
        xform::mat4<T> m = xform::recompose(x);
        m[3].w = T(1);  // exactly, so that GLM's division by m33 changes nothing
        const glm_parts<T> g = glm_decompose(m);
        const xform::decomposition<T> d = xform::decompose_projective(m);
        ASSERT_TRUE(g.ok);
        ASSERT_TRUE(d.ok());
        EXPECT_TRUE(xform::approx_equal(xform::from_glm(g.perspective), d.perspective, 32)) << xform::from_glm(g.perspective) << d.perspective;
        const xform::vec4<T> gp = xform::from_glm(g.perspective);
        w.add(static_cast<ld>(xform::max_abs(gp - d.perspective)) / std::fmax(1, static_cast<ld>(xform::max_abs(d.perspective))) / xt::eps<T>(),
              [&] { return str(m); });
        EXPECT_TRUE(xform::approx_equal(xform::from_glm(g.scale), d.scale, 16));
        EXPECT_TRUE(xform::same_rotation(xform::from_glm(g.rotation), d.rotation, 16));
        EXPECT_TRUE(xform::approx_equal(xform::recompose(d), m, 64));
    }
    record_measured(std::string("xform vs glm::decompose perspective (m33 == 1), ") + type_name<T>(), w.err);
}

// ---- API ---------------------------------------------------------------------------------------------

TEST(DecomposeApi, DefaultPartsAreTheIdentityAndTheTypesAreSimple) {
    constexpr xform::decomposition<double> d{};
    static_assert(d.ok());
    static_assert(d.scale.x == 1 && d.perspective.w == 1 && d.shear.xy == 0);
    static_assert(std::is_trivially_copyable_v<xform::decomposition<float>>);
    static_assert(std::is_standard_layout_v<xform::decomposition<float>>);
    EXPECT_EQ(xform::recompose(xform::decomposition<float>{}), xform::mat4f::identity());
}

} // namespace
