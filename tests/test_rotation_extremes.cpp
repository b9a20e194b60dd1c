// Conformance: the log map, angle and axis of quaternions at the ends of the floating-point range,
// and the exponential map of huge rotation vectors (fuzz findings exp_log-*, fuzz/findings/).
// rotation_vector, so3::log, angle and axis are scale-free for every finite q: a vector part
// whose length overflows (components near the largest T) or is subnormal gives the rotation of
// q scaled by a power of two, against a long double reference of the same rotation; a NaN w
// with a zero vector part gives NaN. quat_from_rotation_vector stays unit within 2 eps for
// |r| up to the largest T, where sin(theta/2) / theta would be subnormal.
#include "xform_test.hpp"

#include <xform/so3.hpp>

#include <cstring>

namespace {

using xt::ld;

template <class T>
class RotationExtremes : public ::testing::Test {};
TYPED_TEST_SUITE(RotationExtremes, xt::Scalars, xt::ScalarNames);

// The long double rotation vector of q (canonical: w >= 0), from its normalized components.
template <class T>
xt::lvec3 ref_rotation_vector(const xform::quat<T>& q) {
    xt::lquat l = xt::normalize(xt::to_ld(q));
    if (l.w < 0) l = {-l.x, -l.y, -l.z, -l.w};
    const xt::lvec3 v = l.vec();
    const ld n = xt::length(v);
    return v * (2 * std::atan2(n, l.w) / n);
}

// Bit for bit equal (the objects are plain floats, no padding).
template <class A>
bool same_bits(const A& a, const A& b) {
    return std::memcmp(&a, &b, sizeof(A)) == 0;
}

template <class T>
ld max_err(const xform::vec3<T>& got, xt::lvec3 want) {
    return std::fmax(std::fabs(ld(got.x) - want.x), std::fmax(std::fabs(ld(got.y) - want.y), std::fabs(ld(got.z) - want.z)));
}

TYPED_TEST(RotationExtremes, LogOfAVectorPartWhoseLengthOverflows) {
    using T = TypeParam;
    const T M = std::numeric_limits<T>::max();
    for (const auto& q : {xform::quat<T>::from_xyzw(M, M, 0, 0), xform::quat<T>::from_xyzw(M, -M, M, M),
                          xform::quat<T>::from_xyzw(M, M * T(0.5), 0, -M), xform::quat<T>::from_xyzw(-M, M, M, 1)}) {
        const xform::vec3<T> v = xform::rotation_vector(q);
        const xt::lvec3 want = ref_rotation_vector(q);
        EXPECT_LE(max_err(v, want) / xt::eps<T>(), 8) << q;  // the log's bound (docs/accuracy.md)
        EXPECT_TRUE(same_bits(xform::so3::log(q), v)) << q;
        EXPECT_LE(std::fabs(ld(xform::angle(q)) - xt::length(want)) / xt::eps<T>(), 4) << q;
        const xform::vec3<T> a = xform::axis(q);
        EXPECT_LE(max_err(a, want / xt::length(want)) / xt::eps<T>(), 2) << q;
    }
}

TYPED_TEST(RotationExtremes, LogOfASubnormalQuaternion) {
    using T = TypeParam;
    const T d = std::numeric_limits<T>::denorm_min();
    // (-1, -1, 0, -3) d: exact, |v| = sqrt(2) d is not representable; the angle is 2 atan2(sqrt 2, 3).
    for (const auto& q : {xform::quat<T>::from_xyzw(-d, -d, 0, -3 * d), xform::quat<T>::from_xyzw(5 * d, 0, -7 * d, d),
                          xform::quat<T>::from_xyzw(d, d, d, 0), xform::quat<T>::from_xyzw(3 * d, 0, 0, T(1e-30))}) {
        const xform::vec3<T> v = xform::rotation_vector(q);
        const xt::lvec3 want = ref_rotation_vector(q);
        EXPECT_LE(max_err(v, want) / xt::eps<T>(), 8) << q;
        EXPECT_TRUE(same_bits(xform::so3::log(q), v)) << q;
        EXPECT_LE(std::fabs(ld(xform::angle(q)) - xt::length(want)) / xt::eps<T>(), 4) << q;
        EXPECT_LE(max_err(xform::axis(q), want / xt::length(want)) / xt::eps<T>(), 2) << q;
    }
    const ld want_angle = 2 * std::atan2(std::sqrt(2.0L), 3.0L);
    EXPECT_LE(std::fabs(ld(xform::angle(xform::quat<T>::from_xyzw(-d, -d, 0, -3 * d))) - want_angle) / xt::eps<T>(), 4);
}

TYPED_TEST(RotationExtremes, NaNWithAZeroVectorPartGivesNaN) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN();
    for (const auto& q : {xform::quat<T>::from_xyzw(0, 0, 0, nan), xform::quat<T>::from_xyzw(-0.0, 0, 0, nan)}) {
        const xform::vec3<T> v = xform::rotation_vector(q);
        EXPECT_TRUE(std::isnan(v.x) && std::isnan(v.y) && std::isnan(v.z)) << v;
        const xform::vec3<T> s = xform::so3::log(q);
        EXPECT_TRUE(std::isnan(s.x) && std::isnan(s.y) && std::isnan(s.z)) << s;
        EXPECT_TRUE(std::isnan(xform::angle(q)));
    }
    // The identity and the zero quaternion still give +0 exactly.
    for (const auto& q : {xform::quat<T>(), xform::quat<T>::from_xyzw(0, 0, 0, 0), xform::quat<T>::from_xyzw(0, 0, 0, -5)}) {
        const xform::vec3<T> v = xform::rotation_vector(q);
        EXPECT_TRUE(same_bits(v, xform::vec3<T>())) << q;
    }
}

TYPED_TEST(RotationExtremes, InfiniteVectorPartGivesNaNLogAndTheLimitAngle) {
    using T = TypeParam;
    const T inf = std::numeric_limits<T>::infinity();
    const xform::quat<T> q = xform::quat<T>::from_xyzw(inf, 0, 0, 1);
    const xform::vec3<T> v = xform::rotation_vector(q);
    EXPECT_TRUE(std::isnan(v.x)) << v;
    EXPECT_EQ(xform::angle(q), T(2) * std::atan2(inf, T(1)));  // pi, the limit
    EXPECT_TRUE(std::isnan(xform::axis(q).x));
}

TYPED_TEST(RotationExtremes, ExpOfHugeRotationVectorsStaysUnit) {
    using T = TypeParam;
    const T M = std::numeric_limits<T>::max();
    const T big = T(1) / std::numeric_limits<T>::min();  // sin(theta/2) / theta subnormal above this
    xt::rng g(20261224u);
    for (int i = 0; i < 2000; ++i) {
        const T s = i == 0 ? M : static_cast<T>(xt::uniform_t<double>(g, static_cast<ld>(big), static_cast<ld>(M)));
        const xt::lvec3 dir = xt::normalize(xt::lvec3{xt::uniform_t<ld>(g, -1, 1), xt::uniform_t<ld>(g, -1, 1), xt::uniform_t<ld>(g, -1, 1)});
        const ld sl = static_cast<ld>(s) * ld(0.57);
        const xform::vec3<T> r(T(dir.x * sl), T(dir.y * sl), T(dir.z * sl));
        const xform::quat<T> q = xform::quat_from_rotation_vector(r);
        // The angle of a huge r is ill-conditioned (|r| rounded by 1/2 ulp moves sin(|r|/2) by up
        // to |r| eps / 4 radians): the reference takes T's rounded |r| = length(r), exactly as
        // the tested code does, and evaluates the formula from there in long double.
        const ld t = ld(xform::length(r));
        const xt::lquat want = xt::make_lquat(xt::to_ld(r) * (std::sin(t / 2) / t), std::cos(t / 2));
        EXPECT_LE(std::fabs(1 - xt::norm(xt::to_ld(q))) / xt::eps<T>(), 2) << r;
        EXPECT_LE(std::fabs(ld(q.w) - want.w) / xt::eps<T>(), 4) << r;
        EXPECT_LE(max_err(q.vec(), want.vec()) / xt::eps<T>(), 4) << r;
        EXPECT_TRUE(same_bits(xform::so3::exp(r), q)) << r;
        const xform::mat3<T> m = xform::mat3_from_rotation_vector(r);
        const xt::lmat3 mw = xt::to_lmat3(want);
        for (int c = 0; c < 3; ++c) EXPECT_LE(max_err(m[c], mw.c[c]) / xt::eps<T>(), 8) << r;
    }
    // Beyond the largest T: NaN.
    const xform::quat<T> q = xform::quat_from_rotation_vector(xform::vec3<T>(M, M, 0));
    EXPECT_TRUE(std::isnan(q.w) && std::isnan(q.x));
}

} // namespace

namespace {

// The inverse at the ends of the range (fuzz finding: the rescaled path took the reciprocal of a
// tiny largest component, which overflowed, and formed dot(s, s) * m for a huge one).
TYPED_TEST(RotationExtremes, InverseWhereTheSquaredNormUnderOrOverflows) {
    using T = TypeParam;
    const T M = std::numeric_limits<T>::max();
    const T tiny = std::ldexp(T(1.5), std::numeric_limits<T>::min_exponent - 2);  // 1/tiny overflows
    for (const auto& q : {xform::quat<T>::from_xyzw(tiny, tiny, tiny, tiny), xform::quat<T>::from_xyzw(tiny, -tiny, 0, tiny * T(0.5)),
                          xform::quat<T>::from_xyzw(M, M, 0, 0), xform::quat<T>::from_xyzw(M, 0, -M * T(0.25), M * T(0.5)),
                          xform::quat<T>::from_xyzw(T(1e-30), 0, 0, std::numeric_limits<T>::denorm_min())}) {
        const xform::quat<T> inv = xform::inverse(q);
        const xt::lquat l = xt::to_ld(q);
        const ld n2 = xt::norm(l) * xt::norm(l);
        const ld want[4] = {-l.x / n2, -l.y / n2, -l.z / n2, l.w / n2};
        const ld got[4] = {ld(inv.x), ld(inv.y), ld(inv.z), ld(inv.w)};
        const ld scale = 1 / xt::norm(l);  // |1/q|
        for (int k = 0; k < 4; ++k) {
            // relative to |1/q|, and to the subnormal spacing where 1/q is that small
            const ld tol = 3 * xt::eps<T>() * scale + ld(std::numeric_limits<T>::denorm_min());
            EXPECT_LE(std::fabs(got[k] - want[k]), tol) << q << " component " << k;
        }
    }
}

} // namespace

namespace {

// decompose of a linear part with a column of subnormal length (fuzz finding
// decompose-denormal-column-rotation-not-unit): the rotation stays unit, a rank-deficient linear
// part is `singular`, and an `ok` result recomposes to m. Double: the columns of the finding.
TEST(RotationExtremes, DecomposeWithSubnormalColumns) {
    const double dm = std::numeric_limits<double>::denorm_min();
    {
        xform::mat4d m = xform::mat4d::identity();
        m[0] = xform::vec4d(0, 6.2831853071795862, -3.2757457846952009, 0);
        m[1] = xform::vec4d(0, -5 * dm, 0, 0);
        m[2] = xform::vec4d(0, 0, 0, 0);
        const xform::decomposition<double> d = xform::decompose(m);
        EXPECT_EQ(d.status, xform::decompose_status::singular);
        EXPECT_LE(xt::unit_norm_error(d.rotation) / xt::eps<double>(), 4) << d.rotation;
    }
    {
        xform::mat4d m = xform::mat4d::identity();  // all columns in the y-z plane: rank 2
        m[0] = xform::vec4d(0, 4, 4, 0);
        m[1] = xform::vec4d(0, 0.5, 0, 0);
        m[2] = xform::vec4d(0, 0, dm, 0);
        const xform::decomposition<double> d = xform::decompose(m);
        EXPECT_EQ(d.status, xform::decompose_status::singular);
        EXPECT_LE(xt::unit_norm_error(d.rotation) / xt::eps<double>(), 4) << d.rotation;
    }
    {
        // A proper scale of 2^-1060 on z, in general position: ok, unit, and recomposes.
        const xform::quatd q = xform::normalize(xform::quatd::from_xyzw(0.3, -0.2, 0.5, 0.7));
        const xform::mat3d r = xform::to_mat3(q);
        xform::mat4d m = xform::mat4d::identity();
        m[0] = xform::vec4d(r[0] * 2.0, 0);
        m[1] = xform::vec4d(r[1] * 0.5, 0);
        m[2] = xform::vec4d(r[2] * std::ldexp(1.0, -1060), 0);
        const xform::decomposition<double> d = xform::decompose(m);
        EXPECT_EQ(d.status, xform::decompose_status::ok);
        EXPECT_LE(xt::unit_norm_error(d.rotation) / xt::eps<double>(), 4) << d.rotation;
        EXPECT_NEAR(d.scale.z / std::ldexp(1.0, -1060), 1.0, 1e-3);  // subnormal: 12 bits left
        const xform::mat4d back = xform::recompose(d);
        for (int c = 0; c < 2; ++c)
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[c][k], m[c][k], 8 * xt::eps<double>() * 2) << c << k;
    }
}

} // namespace
