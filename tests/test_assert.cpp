// Conformance: the replaceable precondition hook of include/xform/config.hpp.
//
// The suite builds in Release (NDEBUG), where preconditions are not checked; this translation
// unit turns them on with XFORM_ENABLE_ASSERT before the first xform include, installs a
// handler that records the call, and checks that a failed precondition reaches it with the
// expression, the message, the file and the line.
#define XFORM_ENABLE_ASSERT 1

#include <xform/xform.hpp>

#include <csetjmp>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

namespace xf = xform;

static_assert(XFORM_ASSERTS_ENABLED == 1, "XFORM_ENABLE_ASSERT turns the checks on under NDEBUG");

namespace {

struct assert_record {
    int calls = 0;
    std::string expr, msg, file;
    int line = 0;
};
assert_record g_record;

// A handler may return (execution continues) or leave by longjmp; mat::operator[] would index
// out of bounds after a returning handler, so those tests leave by longjmp before that.
std::jmp_buf g_jump;
bool g_jump_armed = false;

void recording_handler(const char* expr, const char* msg, const char* file, int line) {
    ++g_record.calls;
    g_record.expr = expr ? expr : "";
    g_record.msg = msg ? msg : "";
    g_record.file = file ? file : "";
    g_record.line = line;
    if (g_jump_armed) {
        g_jump_armed = false;
        std::longjmp(g_jump, 1);
    }
}

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

class AssertHook : public ::testing::Test {
protected:
    void SetUp() override {
        g_record = {};
        previous_ = xf::set_assert_handler(&recording_handler);
    }
    void TearDown() override { xf::set_assert_handler(previous_); }
    xf::assert_handler_t previous_ = nullptr;
};

} // namespace

TEST_F(AssertHook, Vec3IndexOutOfRangeCallsTheHandlerWithAMessage) {
    xf::vec3f v(1.0f, 2.0f, 3.0f);
    (void)v[3];
    EXPECT_EQ(g_record.calls, 1);
    EXPECT_EQ(g_record.msg, "vec3 index out of range");
    EXPECT_NE(g_record.expr.find("i < 3"), std::string::npos) << g_record.expr;
    EXPECT_TRUE(ends_with(g_record.file, "vec.hpp")) << g_record.file;
    EXPECT_GT(g_record.line, 0);
}

TEST_F(AssertHook, EveryVectorSizeAndConstnessChecksItsIndex) {
    xf::vec2d a;
    const xf::vec4f b;
    const xf::vec3d c;
    (void)a[2];
    EXPECT_EQ(g_record.msg, "vec2 index out of range");
    (void)b[-1];
    EXPECT_EQ(g_record.msg, "vec4 index out of range");
    (void)c[3];
    EXPECT_EQ(g_record.msg, "vec3 index out of range");
    EXPECT_EQ(g_record.calls, 3);
}

TEST_F(AssertHook, InRangeIndexDoesNotCallTheHandler) {
    xf::vec4d v(1.0, 2.0, 3.0, 4.0);
    double s = 0;
    for (int i = 0; i < 4; ++i) s += v[i];
    xf::mat4f m;
    for (int c = 0; c < 4; ++c) s += static_cast<double>(m[c][c]);
    EXPECT_EQ(s, 14.0);
    EXPECT_EQ(g_record.calls, 0);
}

TEST_F(AssertHook, ReturningHandlerLetsVectorIndexingContinueOnAMember) {
    xf::vec3f v(1.0f, 2.0f, 3.0f);
    const float& r = v[7];  // the handler returns: the documented result is a valid component
    EXPECT_EQ(g_record.calls, 1);
    EXPECT_TRUE(&r >= &v.x && &r <= &v.z);
}

TEST_F(AssertHook, MatColumnOutOfRangeCallsTheHandler) {
    xf::mat3d m;
    if (setjmp(g_jump) == 0) {
        g_jump_armed = true;
        (void)m[3];
        ADD_FAILURE() << "the handler was not called";
    }
    g_jump_armed = false;
    EXPECT_EQ(g_record.calls, 1);
    EXPECT_EQ(g_record.msg, "mat3 column out of range");
    EXPECT_TRUE(ends_with(g_record.file, "mat.hpp")) << g_record.file;
}

TEST_F(AssertHook, AssertMacroPassesExpressionMessageFileAndLine) {
    const int line = __LINE__ + 1;
    XFORM_ASSERT(1 + 1 == 3, "arithmetic still works");
    EXPECT_EQ(g_record.calls, 1);
    EXPECT_EQ(g_record.expr, "1 + 1 == 3");
    EXPECT_EQ(g_record.msg, "arithmetic still works");
    EXPECT_TRUE(ends_with(g_record.file, "test_assert.cpp")) << g_record.file;
    EXPECT_EQ(g_record.line, line);
    XFORM_ASSERT(2 + 2 == 4, "not called");
    EXPECT_EQ(g_record.calls, 1);
}

TEST_F(AssertHook, SetAssertHandlerReturnsThePreviousAndNullRestoresTheDefault) {
    const xf::assert_handler_t mine = xf::set_assert_handler(nullptr);
    EXPECT_EQ(mine, &recording_handler);
    const xf::assert_handler_t def = xf::set_assert_handler(&recording_handler);
    EXPECT_NE(def, nullptr);
    EXPECT_NE(def, &recording_handler);
    EXPECT_EQ(xf::set_assert_handler(&recording_handler), &recording_handler);
}

TEST_F(AssertHook, DefaultHandlerPrintsAndAborts) {
    // threadsafe (re-exec the binary) unless the environment asks for another style: under
    // qemu-user without binfmt_misc the binary cannot exec itself (scripts/test-aarch64.sh sets
    // GTEST_DEATH_TEST_STYLE=fast).
    if (std::getenv("GTEST_DEATH_TEST_STYLE") == nullptr) GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH(
        {
            xf::set_assert_handler(nullptr);
            xf::vec3f v;
            (void)v[5];
        },
        "xform: precondition failed: .*vec3 index out of range");
}

TEST_F(AssertHook, ConstantExpressionsStillCompileWithChecksOn) {
    static_assert(xf::vec3f(1.0f, 2.0f, 3.0f)[2] == 3.0f);
    static_assert(xf::mat3d()[1][1] == 1.0);
    EXPECT_EQ(g_record.calls, 0);
}

// ==== header bug (reported, pending a fix in include/xform/mat.hpp) ============================
// config.hpp: "A handler that returns lets execution continue." vec's operator[] then returns a
// valid member (z or w), but mat's operator[] returns cols[c] with c out of range: undefined
// behaviour (UBSan: index 3 out of bounds for type 'vec3<double>[3]'). Fix: clamp the index
// when asserts are enabled, e.g. `return cols[(c >= 0 && c < 3) ? c : 0];`.
TEST_F(AssertHook, ReturningHandlerLetsMatrixIndexingContinueOnAColumn) {
    xf::mat3d m;
    const xf::vec3d& c = m[3];
    EXPECT_EQ(g_record.calls, 1);
    EXPECT_TRUE(&c >= &m.cols[0] && &c <= &m.cols[2]) << "mat3::operator[](3) refers outside the matrix";
}
