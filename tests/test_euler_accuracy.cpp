// Euler angles' accuracy bounds (issue 5), worst case per regime, float and double, against long
// double references: middle angle within 3 eps and reconstruction within 6 eps for extraction
// from matrices and quaternions in every regime (exact lock and inputs computed in T included),
// composition and conversion between orders. The same sweeps generate docs/accuracy.md, so the
// table and these assertions agree.
#include "euler_accuracy.hpp"
#include "xform_test.hpp"

namespace {

template <class T>
class EulerAccuracy : public ::testing::Test {};

/// The sweep, run once per type and shared by the tests below.
template <class T>
const std::vector<xt::acc::row>& rows() {
    static const std::vector<xt::acc::row> r = xt::acc::measure_euler<T>();
    return r;
}
TYPED_TEST_SUITE(EulerAccuracy, xt::Scalars, xt::ScalarNames);

TYPED_TEST(EulerAccuracy, EveryConversionWithinItsBoundInEveryRegime) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    ASSERT_GT(rows<T>().size(), 60u);
    for (const auto& r : rows<T>()) {
        EXPECT_LE(r.w.xform, r.bound_eps) << r.conversion << " [" << r.metric << "] in regime '" << r.regime
                                          << "': worst " << static_cast<double>(r.w.xform) << " eps";
    }
}

TYPED_TEST(EulerAccuracy, TheSweepsCoverEveryRegimeAndEveryOrder) {
    using T = TypeParam;
    const auto regimes = xt::euler::extraction_regimes<T>(15);
    ASSERT_EQ(regimes.size(), 16u);  // 15 + the band just under the lock threshold
    for (const auto& g : regimes) {
        bool seen[24] = {};
        for (const auto& k : g.cases) seen[k.order] = true;
        for (int o = 0; o < 24; ++o) EXPECT_TRUE(seen[o]) << g.name << " misses " << xt::euler::order_specs()[static_cast<std::size_t>(o)].name;
    }
    // the GLM column is filled where GLM has an equivalent: its 12 extractors and eulerAngles
    int glm_rows = 0;
    for (const auto& r : rows<T>()) glm_rows += r.w.has_glm ? 1 : 0;
    EXPECT_GT(glm_rows, 40);
}

// GLM's defects, measured by the same sweep: its extractors (extractEulerAngleXYZ ...) are as
// accurate as xform's everywhere, lock included; glm::eulerAngles is not.
TYPED_TEST(EulerAccuracy, GlmEulerAnglesIsFarOutsideTheBoundsNearLockWhereXformIsWithin) {
    using T = TypeParam;
    bool checked = false;
    for (const auto& r : rows<T>()) {
        if (r.conversion.rfind("Euler from mat3", 0) == 0 && r.w.has_glm) {
            EXPECT_LE(r.w.glm, r.bound_eps) << "GLM extractor, " << r.metric << " in " << r.regime;
        }
        if (r.conversion.rfind("Euler from quat", 0) == 0 && r.regime == "exact lock" && r.metric.rfind("reconstruction", 0) == 0) {
            ASSERT_TRUE(r.w.has_glm);
            EXPECT_GT(r.w.glm * xt::eps<T>(), 1.0L) << "glm::eulerAngles at exact lock: the rebuilt rotation is more than 1 rad off";
            EXPECT_LE(r.w.xform, r.bound_eps);
            checked = true;
        }
    }
    EXPECT_TRUE(checked);
}

} // namespace
