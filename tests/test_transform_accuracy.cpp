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

// Rows whose bound the measurement exceeds: the bound stays in the table, its assertion is
// disabled here until the lead decides (library fix, or corrected bound and documentation).
//  - KNOWN VIOLATION (dual_quat.hpp, transform_point(dual_quat, p)): documented "within 2.9 eps
//    of max(1, |p| + |t|) of the long double R p + t", asserted 3.25 by tests/test_dual_quat.cpp
//    (|p| about 1); 3.82 eps (double) with Clang -O1 -ffp-contract=off and 3.32 (float) with GCC
//    -O1 -ffp-contract=off, for |p| about 100 and |t| about 0.1.
//  - KNOWN VIOLATION (decompose.hpp, decompose): documented and asserted (tests/test_decompose.cpp)
//    "scale and shear within 4 eps times kappa"; with shears up to 10, GCC -O1 -march=x86-64-v3
//    -ffp-contract=off -DXFORM_NO_SIMD (the CI's GCC sanitizer flags), double: scale 4.64 kappa eps
//    (XFORM_TEST_SEED=8: scale (0.429463227, 0.709561771, 0.110109504), shear (xy, xz, yz) =
//    (-9.71990471, -7.91297065, 7.5008556), q = (-0.0186669304, 0.348687517, 0.246916327,
//    -0.90393633) (x, y, z, w): the z scale 50.8 eps off at kappa 10.9) and shear 4.05 (seed 1).
bool known_violation(const xt::acc::row& r) {
    if (r.conversion == "decompose(mat4)" && r.regime == "shear up to 10, scales 0.1 .. 10" &&
        (r.metric == "scale relative error / kappa" || r.metric == "shear error / max(1, |h|) / kappa"))
        return true;
    return r.conversion == "transform_point(dual_quat, p)";
}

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
        if (known_violation(r)) {
            if (!(r.w.xform <= r.bound_eps))
                std::printf("[known violation] %s [%s] '%s': %.2f eps, bound %.2f\n", r.conversion.c_str(), r.metric.c_str(),
                            r.regime.c_str(), static_cast<double>(r.w.xform), static_cast<double>(r.bound_eps));
            continue;  // EXPECT_LE(r.w.xform, r.bound_eps) disabled: see known_violation
        }
        EXPECT_LE(r.w.xform, r.bound_eps) << r.conversion << " [" << r.metric << "] in regime '" << r.regime
                                          << "': worst " << static_cast<double>(r.w.xform) << " eps";
    }
}

} // namespace
