// Norm drift of long chains of quaternion products (ALGORITHMS.md, "drift"): 1e6 products of
// uniformly random unit quaternions (xform::random_rotation, a fixed seed) drift measurably from
// unit length without renormalization, and stay within 2 eps of it with the documented
// renormalizations: `normalize` after each product (quat.hpp), or `so3::plus`, which
// renormalizes (so3.hpp). |1 - |q|| is computed in long double after every step, so the bound
// holds for the worst step of the chain, not just the last one.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <xform/quat.hpp>
#include <xform/random.hpp>
#include <xform/so3.hpp>

#include "core_support.hpp"
#include "xform_test.hpp"

namespace {

using xt::ld;
using xt::record_measured, xt::type_name;

template <class T>
using Q = xform::quat<T>;

template <class T>
class QuatDrift : public ::testing::Test {};
TYPED_TEST_SUITE(QuatDrift, xt::Scalars, xt::ScalarNames);

constexpr int kSteps = 1000000;

// Without renormalization the norm takes a random walk of about one rounding per product: over
// 1e6 products |1 - |q|| reaches a hundred eps and more (this seed: 194 eps at worst in float,
// 181 in double, 102 and 109 at the end; ALGORITHMS.md quotes 5.6e3 for its chain). Asserted
// above 50 eps at worst, 25 times the bound the renormalized chains below keep.
TYPED_TEST(QuatDrift, UnnormalizedProductsDrift) {
    using T = TypeParam;
    std::mt19937_64 g(60001);
    Q<T> q;
    ld worst = 0;
    for (int i = 0; i < kSteps; ++i) {
        q = q * xform::random_rotation<T>(g);
        worst = std::fmax(worst, xt::unit_norm_error(q));
    }
    const ld last = xt::unit_norm_error(q) / xt::eps<T>();
    record_measured(std::string("|1 - |q|| after 1e6 unnormalized products, ") + type_name<T>(), last);
    record_measured(std::string("|1 - |q|| worst over 1e6 unnormalized products, ") + type_name<T>(), worst / xt::eps<T>());
    EXPECT_GT(worst / xt::eps<T>(), 50);  // measured 194 f, 181 d
}

// normalize(q * r) after every product: within 2 eps of unit length at every step.
TYPED_TEST(QuatDrift, NormalizedProductsStayUnit) {
    using T = TypeParam;
    std::mt19937_64 g(60001);
    Q<T> q;
    ld worst = 0;
    for (int i = 0; i < kSteps; ++i) {
        q = xform::normalize(q * xform::random_rotation<T>(g));
        worst = std::fmax(worst, xt::unit_norm_error(q));
    }
    record_measured(std::string("|1 - |q|| worst over 1e6 normalized products, ") + type_name<T>(), worst / xt::eps<T>());
    XT_EXPECT_EPS(T, worst, 2);  // measured 1.43 f, 1.41 d
}

// so3::plus(q, tau) = normalize(q exp(tau)) for random tau up to 1 rad: within 2 eps at every
// step.
TYPED_TEST(QuatDrift, So3PlusStaysUnit) {
    using T = TypeParam;
    std::mt19937_64 g(60002);
    Q<T> q;
    ld worst = 0;
    for (int i = 0; i < kSteps; ++i) {
        const xform::vec3<T> tau = xform::random_unit_vector<T>(g) * xform::random_canonical<T>(g);
        q = xform::so3::plus(q, tau);
        worst = std::fmax(worst, xt::unit_norm_error(q));
    }
    record_measured(std::string("|1 - |q|| worst over 1e6 so3::plus steps, ") + type_name<T>(), worst / xt::eps<T>());
    XT_EXPECT_EPS(T, worst, 2);  // measured 1.39 f, 1.40 d
}

} // namespace
