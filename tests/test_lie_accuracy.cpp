// The accuracy bounds of the Lie tools (so3.hpp, se3.hpp) and of the quaternion exp / log / pow /
// sqrt of general quaternions (quat_exp.hpp), worst case per regime, float and double, against
// long double references. The same sweeps generate docs/accuracy.md
// (`cmake --build build --target accuracy_md`), so the table and these assertions agree.
#include <string>
#include <vector>

#include "lie_accuracy.hpp"
#include "xform_test.hpp"

namespace {

template <class T>
class LieAccuracy : public ::testing::Test {};

/// The sweep, run once per type and shared by the tests below.
template <class T>
const std::vector<xt::acc::row>& rows() {
    static const std::vector<xt::acc::row> r = xt::acc::measure_lie<T>();
    return r;
}
TYPED_TEST_SUITE(LieAccuracy, xt::Scalars, xt::ScalarNames);

TYPED_TEST(LieAccuracy, EveryFunctionWithinItsBoundInEveryRegime) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    ASSERT_GT(rows<T>().size(), 80u);
    for (const auto& r : rows<T>()) {
        EXPECT_LE(r.w.xform, r.bound_eps) << r.conversion << " [" << r.metric << "] in regime '" << r.regime
                                          << "': worst " << static_cast<double>(r.w.xform) << " eps";
    }
}

TYPED_TEST(LieAccuracy, TheSweepsCoverEveryRegime) {
    using T = TypeParam;
    const auto with_beyond = xt::acc::lie::lie_regimes<T>(true);
    const auto within_pi = xt::acc::lie::lie_regimes<T>(false);
    ASSERT_EQ(with_beyond.size(), 7u);
    ASSERT_EQ(within_pi.size(), 6u);
    for (const auto& g : with_beyond) EXPECT_FALSE(g.angles.empty()) << g.name;
    EXPECT_TRUE(xt::acc::lie::beyond_pi(with_beyond.back()));
    for (const auto& g : within_pi) EXPECT_FALSE(xt::acc::lie::beyond_pi(g)) << g.name;
    // Every function has a row in every regime of its domain: the inverse Jacobians and se3::log
    // in the six regimes up to pi, the others in the seven.
    const auto count = [](const std::string& conversion, const std::string& metric) {
        int n = 0;
        for (const auto& r : rows<T>()) n += (r.conversion == conversion && r.metric.rfind(metric, 0) == 0) ? 1 : 0;
        return n;
    };
    EXPECT_EQ(count("so3::left_jacobian", "max entry"), 7);
    EXPECT_EQ(count("so3::right_jacobian", "max entry"), 7);
    EXPECT_EQ(count("so3::left_jacobian_inverse", "max entry"), 6);
    EXPECT_EQ(count("so3::right_jacobian_inverse", "max entry"), 6);
    EXPECT_EQ(count("se3::exp", "rotation"), 7);
    EXPECT_EQ(count("se3::exp", "translation"), 7);
    EXPECT_EQ(count("se3::log", "twist"), 6);
    EXPECT_EQ(count("se3::left_jacobian", "max entry"), 7);
    EXPECT_EQ(count("se3::left_jacobian_inverse", "max entry"), 6);
    EXPECT_EQ(count("exp(quat) (general)", "component"), 7);
    EXPECT_EQ(count("log(quat) (general)", "vector"), 7);
    EXPECT_EQ(count("log(quat) (general)", "scalar"), 7);
    EXPECT_EQ(count("pow(quat, t) (general)", "component"), 7);
    EXPECT_EQ(count("sqrt(quat) (general)", "component"), 7);
}

// GLM's glm::log (the same principal logarithm) drops the vector part below |v| = eps, an
// absolute threshold (in float that is every angle at |q| = 1e-10), where xform keeps its
// relative accuracy.
TYPED_TEST(LieAccuracy, GlmLogLosesTinyVectorPartsWhereXformKeepsThem) {
    using T = TypeParam;
    bool checked = false;
    for (const auto& r : rows<T>()) {
        if (r.conversion != "log(quat) (general)" || r.metric.rfind("vector", 0) != 0) continue;
        ASSERT_TRUE(r.w.has_glm) << r.regime;
        if (r.regime.rfind("tiny", 0) == 0) {
            EXPECT_GT(r.w.glm * xt::eps<T>(), 0.5L) << "glm::log of a tiny vector part: relative error near 1";
            EXPECT_LE(r.w.xform, r.bound_eps);
            checked = true;
        }
    }
    EXPECT_TRUE(checked);
}

} // namespace
