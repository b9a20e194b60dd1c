// Conformance: the layout contract of the core types. Trivially copyable, standard layout, no
// padding, members in order, quat not an aggregate, documented default construction.
//
// Not testable in-process: `xform::vec3<int>` (or any T other than float and double) must fail
// to compile with "xform: T must be float or double". The static_assert is in every class
// template; `is_scalar_v` below is the predicate it uses.
#include "core_support.hpp"

#include <cstddef>
#include <cstring>

namespace xf = xform;

// ---- the contract at namespace scope: it holds wherever the headers compile ----------------

static_assert(sizeof(xf::vec2f) == 8 && sizeof(xf::vec2d) == 16);
static_assert(sizeof(xf::vec3f) == 12 && sizeof(xf::vec3d) == 24);
static_assert(sizeof(xf::vec4f) == 16 && sizeof(xf::vec4d) == 32);
static_assert(sizeof(xf::mat2f) == 16 && sizeof(xf::mat2d) == 32);
static_assert(sizeof(xf::mat3f) == 36 && sizeof(xf::mat3d) == 72);
static_assert(sizeof(xf::mat4f) == 64 && sizeof(xf::mat4d) == 128);
static_assert(sizeof(xf::quatf) == 16 && sizeof(xf::quatd) == 32);
static_assert(sizeof(xf::deg<float>) == 4 && sizeof(xf::rad<double>) == 8);

static_assert(xf::is_scalar_v<float> && xf::is_scalar_v<double>);
static_assert(!xf::is_scalar_v<int> && !xf::is_scalar_v<long double> && !xf::is_scalar_v<unsigned>);
static_assert(!xf::is_scalar_v<const float> && !xf::is_scalar_v<float&>, "exactly float or double");

namespace {

template <class X>
constexpr bool is_plain() {
    return std::is_trivially_copyable_v<X> && std::is_standard_layout_v<X> && std::is_trivially_destructible_v<X> &&
           std::is_nothrow_default_constructible_v<X> && std::is_nothrow_copy_constructible_v<X>;
}

} // namespace

XT_TYPED_SUITE(Layout);

TYPED_TEST(Layout, EveryTypeIsTriviallyCopyableAndStandardLayout) {
    using T = TypeParam;
    static_assert(is_plain<xf::vec2<T>>() && is_plain<xf::vec3<T>>() && is_plain<xf::vec4<T>>());
    static_assert(is_plain<xf::mat2<T>>() && is_plain<xf::mat3<T>>() && is_plain<xf::mat4<T>>());
    static_assert(is_plain<xf::quat<T>>() && is_plain<xf::deg<T>>() && is_plain<xf::rad<T>>());
    SUCCEED();
}

TYPED_TEST(Layout, SizesAreTheComponentsWithoutPadding) {
    using T = TypeParam;
    EXPECT_EQ(sizeof(xf::vec2<T>), 2 * sizeof(T));
    EXPECT_EQ(sizeof(xf::vec3<T>), 3 * sizeof(T));
    EXPECT_EQ(sizeof(xf::vec4<T>), 4 * sizeof(T));
    EXPECT_EQ(sizeof(xf::mat2<T>), 4 * sizeof(T));
    EXPECT_EQ(sizeof(xf::mat3<T>), 9 * sizeof(T));
    EXPECT_EQ(sizeof(xf::mat4<T>), 16 * sizeof(T));
    EXPECT_EQ(sizeof(xf::quat<T>), 4 * sizeof(T));
    EXPECT_EQ(sizeof(xf::vec3<T>[5]), 15 * sizeof(T));  // arrays pack: AoS buffers are plain
    EXPECT_EQ(alignof(xf::vec3<T>), alignof(T));
}

TYPED_TEST(Layout, MembersAreInOrderXyzw) {
    using T = TypeParam;
    constexpr std::size_t s = sizeof(T);
    EXPECT_EQ(offsetof(xf::vec2<T>, x), 0 * s);
    EXPECT_EQ(offsetof(xf::vec2<T>, y), 1 * s);
    EXPECT_EQ(offsetof(xf::vec3<T>, x), 0 * s);
    EXPECT_EQ(offsetof(xf::vec3<T>, y), 1 * s);
    EXPECT_EQ(offsetof(xf::vec3<T>, z), 2 * s);
    EXPECT_EQ(offsetof(xf::vec4<T>, x), 0 * s);
    EXPECT_EQ(offsetof(xf::vec4<T>, y), 1 * s);
    EXPECT_EQ(offsetof(xf::vec4<T>, z), 2 * s);
    EXPECT_EQ(offsetof(xf::vec4<T>, w), 3 * s);
    EXPECT_EQ(offsetof(xf::quat<T>, x), 0 * s);
    EXPECT_EQ(offsetof(xf::quat<T>, y), 1 * s);
    EXPECT_EQ(offsetof(xf::quat<T>, z), 2 * s);
    EXPECT_EQ(offsetof(xf::quat<T>, w), 3 * s);
    EXPECT_EQ(offsetof(xf::mat3<T>, cols), 0 * s);
    EXPECT_EQ(offsetof(xf::mat4<T>, cols), 0 * s);
    EXPECT_EQ(offsetof(xf::deg<T>, value), 0 * s);
}

TYPED_TEST(Layout, DataPointsAtTheFirstMemberAndIsContiguous) {
    using T = TypeParam;
    xf::vec4<T> v;
    EXPECT_EQ(v.data(), &v.x);
    EXPECT_EQ(v.data() + 3, &v.w);
    xf::quat<T> q;
    EXPECT_EQ(q.data(), &q.x);
    EXPECT_EQ(q.data() + 3, &q.w);
    xf::mat3<T> m;
    EXPECT_EQ(m.data(), &m[0].x);
    EXPECT_EQ(reinterpret_cast<const unsigned char*>(m.data()) + 3 * sizeof(T), reinterpret_cast<const unsigned char*>(&m[1].x));
    const xf::mat4<T>& cm = xf::mat4<T>::identity();
    EXPECT_EQ(cm.data()[15], T(1));
}

TYPED_TEST(Layout, BytesMatchGlmTypes) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(501);
    static_assert(sizeof(glm::vec<3, T>) == sizeof(xf::vec3<T>));
    static_assert(sizeof(glm::mat<4, 4, T>) == sizeof(xf::mat4<T>));
    static_assert(sizeof(glm::qua<T>) == sizeof(xf::quat<T>));
    const auto m = xt::random_mat<xf::mat4<T>>(r);
    glm::mat<4, 4, T> g;
    std::memcpy(static_cast<void*>(&g), &m, sizeof m);  // GLM keeps its columns private: copy bytes
    EXPECT_TRUE(xt::same_bits_mat(m, g));
    const auto q = xt::random_quat<T>(r);
    glm::qua<T> gq;
    std::memcpy(static_cast<void*>(&gq), &q, sizeof q);
    EXPECT_TRUE(xt::same_bits_quat(q, gq));
}

TYPED_TEST(Layout, QuatIsNotAnAggregate) {
    using T = TypeParam;
    static_assert(!std::is_aggregate_v<xf::quat<T>>);
    SUCCEED();
}

TYPED_TEST(Layout, QuatHasNoFourScalarConstructor) {
    using T = TypeParam;
    static_assert(!std::is_constructible_v<xf::quat<T>, T, T, T, T>);
    static_assert(!std::is_constructible_v<xf::quat<T>, int, int, int, int>);
    static_assert(std::is_constructible_v<xf::quat<T>, xf::vec3<T>, T>, "quat(vec3 v, T w) is the positional form");
    SUCCEED();
}

TYPED_TEST(Layout, AngleTypesAreAggregatesOfOneScalar) {
    using T = TypeParam;
    static_assert(std::is_aggregate_v<xf::deg<T>> && std::is_aggregate_v<xf::rad<T>>);
    constexpr xf::deg<T> d{T(90)};
    static_assert(d.value == T(90));
    SUCCEED();
}

TYPED_TEST(Layout, DefaultVectorIsZero) {
    using T = TypeParam;
    EXPECT_EQ(xf::vec2<T>(), xf::vec2<T>(T(0), T(0)));
    EXPECT_EQ(xf::vec3<T>(), xf::vec3<T>(T(0), T(0), T(0)));
    EXPECT_EQ(xf::vec4<T>(), xf::vec4<T>(T(0), T(0), T(0), T(0)));
    const xf::vec3<T> a[2] = {};
    EXPECT_EQ(a[1], xf::vec3<T>(T(0)));
}

TYPED_TEST(Layout, DefaultMatrixIsIdentity) {
    using T = TypeParam;
    xt::for_each_size([](auto n) {
        constexpr int N = decltype(n)::value;
        const xt::mat_t<T, N> m;
        for (int c = 0; c < N; ++c)
            for (int r = 0; r < N; ++r) EXPECT_EQ(m[c][r], c == r ? T(1) : T(0)) << "N=" << N << " (" << r << ", " << c << ")";
    });
}

TYPED_TEST(Layout, DefaultQuaternionIsIdentity) {
    using T = TypeParam;
    const xf::quat<T> q;
    EXPECT_EQ(q.x, T(0));
    EXPECT_EQ(q.y, T(0));
    EXPECT_EQ(q.z, T(0));
    EXPECT_EQ(q.w, T(1));
}

TYPED_TEST(Layout, DefaultConstructionInitializesUnlessTaggedUninit) {
    using T = TypeParam;
    // The defaults do work (zero, identity), so they are not trivial; the uninit tag is the
    // way to skip it for large arrays.
    static_assert(!std::is_trivially_default_constructible_v<xf::vec3<T>>);
    static_assert(!std::is_trivially_default_constructible_v<xf::mat4<T>>);
    static_assert(!std::is_trivially_default_constructible_v<xf::quat<T>>);
    static_assert(std::is_nothrow_constructible_v<xf::mat4<T>, xf::uninit_t>);
    static_assert(std::is_nothrow_constructible_v<xf::quat<T>, xf::uninit_t>);
    SUCCEED();
}
