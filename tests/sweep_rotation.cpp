// Long sweep (ctest label `sweep`, not run by default; `ctest -L sweep` runs it): millions of
// seeded random rotations, in every angle regime, through the rotation core's round trips,
// held to the same bounds as tests/test_rotation_accuracy.cpp. XFORM_SWEEP_SAMPLES sets the
// number of samples per type and regime (default 1000000).
#include <cstdlib>

#include "rotation_reference.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;

std::size_t samples() {
    const char* s = std::getenv("XFORM_SWEEP_SAMPLES");
    return s ? static_cast<std::size_t>(std::strtoull(s, nullptr, 10)) : 1000000u;
}

template <class T>
class RotationSweep : public ::testing::Test {};
TYPED_TEST_SUITE(RotationSweep, xt::Scalars, xt::ScalarNames);

// Angles: log-uniform from 1e-30 to 1, uniform over (0, pi), and pi - log-uniform(1e-12 .. 1e-1).
template <class T>
ld draw_angle(xt::rng& r, int regime) {
    const ld pi = xt::rng::pi();
    switch (regime) {
        case 0: return std::pow(10.0L, r.uniform(-30, 0));
        case 1: return r.uniform(0, pi);
        default: return pi - std::pow(10.0L, r.uniform(-12, -1));
    }
}

TYPED_TEST(RotationSweep, ExpLogAndMatrixRoundTripsStayWithinTheirBounds) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    const std::size_t n = samples();
    for (int regime = 0; regime < 3; ++regime) {
        xt::rng r(static_cast<std::uint64_t>(1000 + regime));
        ld w_exp = 0, w_norm = 0, w_mat = 0, w_orth = 0, w_logq = 0, w_logm = 0, w_toq = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const xform::vec3<T> v = xt::from_ld<T>(r.unit_vector() * draw_angle<T>(r, regime));
            const xt::lquat ref = xt::exp_lquat(xt::to_ld(v));
            const xform::quat<T> q = xform::quat_from_rotation_vector(v);
            w_exp = std::fmax(w_exp, xt::quat_distance_up_to_sign(ref, q));
            w_norm = std::fmax(w_norm, xt::unit_norm_error(q));
            const xform::mat3<T> m = xform::mat3_from_rotation_vector(v);
            w_mat = std::fmax(w_mat, xt::max_abs_diff(xt::to_lmat3(ref), m));
            w_orth = std::fmax(w_orth, xt::orthogonality_error(m));
            // log of the rounded quaternion and of the rounded matrix, against their own rotation
            const xt::lquat qr = xt::normalize(xt::to_ld(q));
            w_logq = std::fmax(w_logq, xt::quat_rotation_distance(qr, xt::exp_lquat(xt::to_ld(xform::rotation_vector(q)))));
            const xt::lquat mr = xt::lquat_from_lmat3(xt::to_ld(m));
            w_logm = std::fmax(w_logm, xt::quat_rotation_distance(mr, xt::exp_lquat(xt::to_ld(xform::rotation_vector(m)))));
            w_toq = std::fmax(w_toq, xt::quat_distance_up_to_sign(mr, xform::to_quat(m)));
        }
        SCOPED_TRACE("regime " + std::to_string(regime));
        XT_EXPECT_EPS(T, w_exp, 4);
        XT_EXPECT_EPS(T, w_norm, 2);
        XT_EXPECT_EPS(T, w_mat, 8);
        XT_EXPECT_EPS(T, w_orth, 12);
        XT_EXPECT_EPS(T, w_logq, 8);
        XT_EXPECT_EPS(T, w_logm, 8);
        XT_EXPECT_EPS(T, w_toq, 3);
        std::printf("[sweep] %s regime %d, %zu samples: exp %.2f |1-|q|| %.2f mat %.2f orth %.2f log(q) %.2f log(R) %.2f to_quat %.2f eps\n",
                    sizeof(T) == 4 ? "float" : "double", regime, n, static_cast<double>(w_exp / xt::eps<T>()),
                    static_cast<double>(w_norm / xt::eps<T>()), static_cast<double>(w_mat / xt::eps<T>()),
                    static_cast<double>(w_orth / xt::eps<T>()), static_cast<double>(w_logq / xt::eps<T>()),
                    static_cast<double>(w_logm / xt::eps<T>()), static_cast<double>(w_toq / xt::eps<T>()));
    }
}

} // namespace
