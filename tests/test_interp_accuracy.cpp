// Interpolation accuracy bounds, worst case per regime, float and double, against long double
// evaluations of the same defining formulas: slerp, slerp_long, nlerp, squad and its
// intermediate points, the C2 rotation spline's evaluation, dual-quaternion ScLERP and blending.
// The same sweeps generate docs/accuracy.md (`cmake --build build --target accuracy_md`), so the
// table and these assertions agree.
#include <string>

#include "interp_accuracy.hpp"
#include "xform_test.hpp"

namespace {

template <class T>
class InterpAccuracy : public ::testing::Test {};
TYPED_TEST_SUITE(InterpAccuracy, xt::Scalars, xt::ScalarNames);

TYPED_TEST(InterpAccuracy, EveryInterpolationWithinItsBoundInEveryRegime) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    const auto rows = xt::acc::measure_interp<T>();
    ASSERT_GT(rows.size(), 40u);
    for (const auto& r : rows) {
        // A row whose sweep ran no sample would pass vacuously: every metric has rounding, so the
        // worst case of each row is positive (NaN fails both checks).
        EXPECT_GT(r.w.xform, 0) << r.conversion << " [" << r.metric << "] in regime '" << r.regime << "': no sample";
        EXPECT_LE(r.w.xform, r.bound_eps) << r.conversion << " [" << r.metric << "] in regime '" << r.regime
                                          << "': worst " << static_cast<double>(r.w.xform) << " eps";
    }
}

} // namespace
