// The rotation core's accuracy bounds (issue 3), worst case per regime, float and double,
// against long double references. The same sweeps generate docs/accuracy.md
// (`cmake --build build --target accuracy_md`), so the table and these assertions agree.
#include "rotation_accuracy.hpp"
#include "xform_test.hpp"

namespace {

template <class T>
class RotationAccuracy : public ::testing::Test {};
TYPED_TEST_SUITE(RotationAccuracy, xt::Scalars, xt::ScalarNames);

TYPED_TEST(RotationAccuracy, EveryConversionWithinItsBoundInEveryRegime) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    const auto rows = xt::acc::measure_rotation_core<T>();
    ASSERT_GT(rows.size(), 40u);
    for (const auto& r : rows) {
        EXPECT_LE(r.w.xform, r.bound_eps) << r.conversion << " [" << r.metric << "] in regime '" << r.regime
                                          << "': worst " << static_cast<double>(r.w.xform) << " eps";
    }
}

TYPED_TEST(RotationAccuracy, TheSweepsCoverEveryRegime) {
    using T = TypeParam;
    const auto regimes = xt::acc::rotation_regimes<T>();
    ASSERT_EQ(regimes.size(), 6u);
    for (const auto& g : regimes) EXPECT_FALSE(g.angles.empty()) << g.name;
    // The near-pi regime reaches the T neighbours of pi.
    const T pi_t = static_cast<T>(xt::rng::pi());
    bool has_pi_t = false;
    for (auto a : regimes[4].angles) has_pi_t = has_pi_t || static_cast<T>(a) == pi_t;
    EXPECT_TRUE(has_pi_t);
}

} // namespace
