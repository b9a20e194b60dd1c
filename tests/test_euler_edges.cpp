// Euler extraction edges that were defects in the first euler.hpp (issue 5) and are held
// fixed here: the lock threshold's cost, the extrinsic lock split, NaN propagation on every
// path, q and -q with signed zeros, and extreme quaternion scales.
#include <cmath>
#include <sstream>
#include <string>

#include "euler_accuracy.hpp"
#include "xform_test.hpp"

namespace {

using xform::euler_angles, xform::euler_result;
using xt::ld, xt::nan_v, xt::euler::order_spec, xt::euler::order_specs;

template <class T>
class EulerEdges : public ::testing::Test {};
TYPED_TEST_SUITE(EulerEdges, xt::Scalars, xt::ScalarNames);

// Defect 1: at the default threshold (4 eps) the lock branch forces the first angle to 0 for
// rotations up to 4 eps from lock; the split is exact only at exact lock and costs up to twice
// the lock measure: 7.7 eps (float) and 8.3 eps (double) of reconstruction error, above the
// issue's 6 eps. Fix: default threshold_eps = 2 (measured worst 4.4 eps).
TYPED_TEST(EulerEdges, ReconstructionWithin6EpsJustUnderTheLockThreshold) {
    using T = TypeParam;
    const xt::euler::euler_regime g = xt::euler::lock_threshold_regime<T>();
    ld worst_m = 0, worst_q = 0, worst_mid = 0;
    for (const auto& k : g.cases) {
        const order_spec& s = order_specs()[static_cast<std::size_t>(k.order)];
        const xt::euler::euler_inputs<T> in = xt::euler::inputs_of<T>(k, g.kind);
        const auto im = xt::euler::inspect(s, xform::euler_from_mat3(s.order, in.m), in.m_rotation, in.m_middle);
        const auto iq = xt::euler::inspect(s, xform::euler_from_quat(s.order, in.q), in.q_rotation, in.q_middle);
        worst_m = std::fmax(worst_m, im.recon_err / xt::eps<T>());
        worst_q = std::fmax(worst_q, iq.recon_err / xt::eps<T>());
        worst_mid = std::fmax(worst_mid, std::fmax(im.middle_err, iq.middle_err) / xt::eps<T>());
    }
    EXPECT_LE(worst_m, 6) << "from mat3, worst reconstruction in eps";
    EXPECT_LE(worst_q, 6) << "from quat, worst reconstruction in eps";
    EXPECT_LE(worst_mid, 3) << "middle angle";
}

// Defect 2: euler_nearest and euler_unwrap default to threshold_eps = 64 and re-split the
// angles of any rotation within 64 eps of lock: up to 2 * 64 eps of reconstruction error
// (measured 120 eps at 60 eps from lock, both types). Fix: the extraction's default.
TYPED_TEST(EulerEdges, NearestReproducesTheRotationNearLock) {
    using T = TypeParam;
    xt::rng r(212);
    ld worst = 0;
    for (const order_spec& s : order_specs())
        for (ld k : {0.0L, 1.0L, 8.0L, 30.0L, 60.0L})
            for (ld b : xt::euler::near_lock_middles(s, k * xt::eps<T>()))
                for (int i = 0; i < 8; ++i) {
                    const xt::lquat lq = xt::euler::compose_q(s, xt::euler::lang_rad(r.uniform(-3, 3)), xt::euler::lang_rad(b),
                                                              xt::euler::lang_rad(r.uniform(-3, 3)));
                    const xform::quat<T> q = xt::from_ld<T>(lq);
                    const euler_angles<T> prev{static_cast<T>(r.uniform(-3, 3)), static_cast<T>(b), static_cast<T>(r.uniform(-3, 3))};
                    const euler_angles<T> x = xform::euler_nearest(s.order, q, prev);
                    worst = std::fmax(worst, xt::rotation_distance(xt::to_lmat3(xt::to_ld(q)), xt::euler::compose(s, x)) / xt::eps<T>());
                }
    // 8: the 6 of extraction, plus the rounding of angles up to pi + 3 away from canonical
    EXPECT_LE(worst, 8) << "euler_nearest near lock, worst reconstruction in eps";
}

// Defect 3: for the 12 extrinsic orders the lock split zeroes the *third* angle (sequence
// order), while the header documents "at lock the first angle is set to 0" (angles are in
// sequence order). Fix: in detail::finish, for extrinsic orders at lock, move the locked
// rotation into the relabelled first angle (a = k c, c = 0, k = +-1 by the lock side).
TYPED_TEST(EulerEdges, ExtrinsicOrdersSetTheFirstAngleToZeroAtLock) {
    using T = TypeParam;
    xt::rng r(213);
    for (const order_spec& s : order_specs()) {
        if (s.intrinsic) continue;
        for (int n = 0; n < 2; ++n)
            for (int i = 0; i < 8; ++i) {
                const euler_angles<T> e{static_cast<T>(r.uniform(-3, 3)), static_cast<T>(xt::euler::lock_angles(s)[static_cast<std::size_t>(n)]),
                                        static_cast<T>(r.uniform(-3, 3))};
                const euler_result<T> xm = xform::euler_from_mat3(s.order, xform::euler_to_mat3(s.order, e));
                const euler_result<T> xq = xform::euler_from_quat(s.order, xform::euler_to_quat(s.order, e));
                ASSERT_TRUE(xm.gimbal_lock && xq.gimbal_lock) << s.name;
                EXPECT_EQ(xm.angles.first, T(0)) << s.name << " (third is " << xm.angles.third << ")";
                EXPECT_EQ(xq.angles.first, T(0)) << s.name << " (third is " << xq.angles.third << ")";
                const xt::lmat3 ref = xt::euler::compose(s, e);
                XT_EXPECT_EPS(T, xt::rotation_distance(ref, xt::euler::compose(s, xm.angles)), 6) << s.name;
                XT_EXPECT_EPS(T, xt::rotation_distance(ref, xt::euler::compose(s, xq.angles)), 6) << s.name;
            }
    }
}

// Defect 4: "NaN gives NaN angles (and no lock flag)". euler_from_mat3 reads M12 and M22 (in
// the relabelled frame) only off lock, so a NaN there in a locked matrix gives three finite
// angles and gimbal_lock == true; a NaN in row 0 gives a NaN middle but finite outer angles.
// euler_from_quat with a NaN component reports lock_measure 0 and gimbal_lock == true (the
// `n > 0 ? ... : 0` guards turn NaN into 0), and for Tait-Bryan orders a middle angle of 0.
// Fix: return {NaN, NaN, NaN}, NaN, false up front when any input component is NaN.
TYPED_TEST(EulerEdges, NanAnywhereGivesThreeNanAnglesAndNoLock) {
    using T = TypeParam;
    for (const order_spec& s : order_specs())
        for (const T b : {T(0.4), static_cast<T>(xt::euler::lock_angles(s)[0])}) {
            const euler_angles<T> e{T(0.3), b, T(0.2)};
            const xform::mat3<T> m = xform::euler_to_mat3(s.order, e);
            for (int c = 0; c < 3; ++c)
                for (int rr = 0; rr < 3; ++rr) {
                    xform::mat3<T> n = m;
                    n[c][rr] = nan_v<T>();
                    const euler_result<T> x = xform::euler_from_mat3(s.order, n);
                    EXPECT_TRUE(std::isnan(x.angles.first) && std::isnan(x.angles.second) && std::isnan(x.angles.third))
                        << s.name << " NaN at column " << c << " row " << rr << ": " << x.angles.first << ' ' << x.angles.second << ' '
                        << x.angles.third;
                    EXPECT_FALSE(x.gimbal_lock) << s.name << " column " << c << " row " << rr;
                }
            const xform::quat<T> q = xform::euler_to_quat(s.order, e);
            for (int c = 0; c < 4; ++c) {
                xform::quat<T> n = q;
                n.data()[c] = nan_v<T>();
                const euler_result<T> x = xform::euler_from_quat(s.order, n);
                EXPECT_TRUE(std::isnan(x.angles.first) && std::isnan(x.angles.second) && std::isnan(x.angles.third))
                    << s.name << " NaN in component " << c << ": " << x.angles.first << ' ' << x.angles.second << ' ' << x.angles.third;
                EXPECT_FALSE(x.gimbal_lock) << s.name << " component " << c;
            }
        }
}

// Defect 5: "q and -q give the same angles" fails where a product of components is a signed
// zero: atan2(+-0, negative) gives +-pi (18 of the 3000 multiples of 90 degrees in double,
// e.g. intrinsic_xyz (0, 180, 0) degrees: (pi, 0, -pi) for q, (-pi, 0, pi) for -q). The same
// signed zeros make the zero quaternion with some components -0 give a third angle of +-pi
// instead of the documented zero angles. Fix: q = canonical(q) first (bitwise one
// representative of {q, -q}, signed zeros cleared where w == 0).
TYPED_TEST(EulerEdges, QAndMinusQGiveBitwiseTheSameAnglesAtMultiplesOf90Degrees) {
    using T = TypeParam;
    int mismatches = 0;
    for (const order_spec& s : order_specs())
        for (int i = -2; i <= 2; ++i)
            for (int j = -2; j <= 2; ++j)
                for (int k = -2; k <= 2; ++k) {
                    const T h = xform::half_pi_v<T>;
                    const euler_angles<T> e{static_cast<T>(i) * h, static_cast<T>(j) * h, static_cast<T>(k) * h};
                    const xform::quat<T> q = xform::euler_to_quat(s.order, e);
                    const euler_angles<T> a = xform::euler_from_quat(s.order, q).angles, b = xform::euler_from_quat(s.order, -q).angles;
                    if (a.first != b.first || a.second != b.second || a.third != b.third) {
                        if (mismatches++ < 4) ADD_FAILURE() << s.name << " (" << i << ", " << j << ", " << k << ") x 90 degrees: (" << a.first << ", " << a.second << ", "
                                                            << a.third << ") for q, (" << b.first << ", " << b.second << ", " << b.third << ") for -q";
                    }
                }
    EXPECT_EQ(mismatches, 0);
}

TYPED_TEST(EulerEdges, SignedZeroQuaternionsGiveZeroAngles) {
    using T = TypeParam;
    for (int bits = 0; bits < 16; ++bits) {
        const auto z = [bits](int n) { return (bits >> n) & 1 ? -T(0) : T(0); };
        const xform::quat<T> q = xform::quat<T>::from_xyzw(z(0), z(1), z(2), z(3));
        for (const order_spec& s : order_specs()) {
            const euler_angles<T> e = xform::euler_from_quat(s.order, q).angles;
            EXPECT_TRUE(e.first == T(0) && e.second == T(0) && e.third == T(0))
                << s.name << " signs " << bits << ": (" << e.first << ", " << e.second << ", " << e.third << ")";
        }
    }
}

// Defect 6: "right for non-unit q (scale-free)" holds only while the products of components
// neither under- nor overflow: |q| = 1e-160 (double) gives first angle 0.400161 for 0.4,
// 1e-200 gives 0, 1e160 gives NaN; float from about 1e-19 and 1e19. Fix: rescale by the
// largest component when !detail::sq_norm_safe(dot(q, q)), as to_mat3 does.
TYPED_TEST(EulerEdges, HugeAndTinyQuaternionsGiveTheAnglesOfTheirRotation) {
    using T = TypeParam;
    const bool is_float = sizeof(T) == 4;
    const std::vector<ld> scales = is_float ? std::vector<ld>{1e-30L, 1e-21L, 1e21L, 1e30L} : std::vector<ld>{1e-300L, 1e-160L, 1e160L, 1e300L};
    xt::rng r(214);
    for (int i = 0; i < 20; ++i) {
        const xt::lquat u = r.unit_quat();
        for (const ld sc : scales) {
            const xform::quat<T> q = xt::from_ld<T>(xt::lquat{u.x * sc, u.y * sc, u.z * sc, u.w * sc});
            const xt::lmat3 ref = xt::to_lmat3(xt::to_ld(q));
            for (const order_spec& s : order_specs()) {
                const euler_result<T> x = xform::euler_from_quat(s.order, q);
                XT_EXPECT_EPS(T, xt::rotation_distance(ref, xt::euler::compose(s, x.angles)), 6)
                    << s.name << " |q| = " << static_cast<double>(sc);
            }
        }
    }
}

} // namespace
