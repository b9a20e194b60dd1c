// Transform accuracy bounds, worst case per regime, float and double, against long double
// evaluations of the defining formulas: rotation_between, swing-twist, nearest rotation and
// Gram-Schmidt, the rotation axis, the quaternion means, the general, affine and rigid inverses,
// decompose and recompose, TRS matrices, points and normals, dual quaternions to and from rigid
// transforms. The same sweeps generate docs/accuracy.md (`cmake --build build --target
// accuracy_md`), so the table and these assertions agree.
#include <string>

#include "transform_accuracy.hpp"
#include "xform_test.hpp"

namespace {

template <class T>
class TransformAccuracy : public ::testing::Test {};
TYPED_TEST_SUITE(TransformAccuracy, xt::Scalars, xt::ScalarNames);

TYPED_TEST(TransformAccuracy, EveryConversionWithinItsBoundInEveryRegime) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    const auto rows = xt::acc::measure_transform<T>();
    ASSERT_GT(rows.size(), 60u);
    for (const auto& r : rows) {
        // A row whose sweep ran no sample would pass vacuously: every metric has rounding, so the
        // worst case of each row is positive (NaN fails both checks).
        EXPECT_GT(r.w.xform, 0) << r.conversion << " [" << r.metric << "] in regime '" << r.regime << "': no sample";
        EXPECT_LE(r.w.xform, r.bound_eps) << r.conversion << " [" << r.metric << "] in regime '" << r.regime
                                          << "': worst " << static_cast<double>(r.w.xform) << " eps";
    }
}

} // namespace
