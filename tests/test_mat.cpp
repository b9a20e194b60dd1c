// Conformance: xform/mat.hpp. mat2/3/4 over float and double, checked against GLM 0.9.9.8
// (through xform/glm.hpp) and against long double references from the same rounded inputs.
// Tolerances in units of eps: an element of a product is a sum of N products, within (N/2) eps
// of sum_k |a_rk b_kc|; a determinant is within a small multiple of eps * perm(|M|), the
// Leibniz sum with every term made positive.
#include "core_support.hpp"

#include <glm/ext/matrix_transform.hpp>

namespace xf = xform;

namespace {

constexpr int kSamples = 1000;
constexpr xt::ld kRefSlack = 1 + 1.0L / 1024;

template <class M>
using glm_mat_t = decltype(xf::to_glm(std::declval<M>()));

/// The GLM matrix built by GLM's own column constructor from the columns of m.
template <class M>
glm_mat_t<M> glm_from_columns(const M& m) {
    if constexpr (M::size == 2) {
        return glm_mat_t<M>(xf::to_glm(m[0]), xf::to_glm(m[1]));
    } else if constexpr (M::size == 3) {
        return glm_mat_t<M>(xf::to_glm(m[0]), xf::to_glm(m[1]), xf::to_glm(m[2]));
    } else {
        return glm_mat_t<M>(xf::to_glm(m[0]), xf::to_glm(m[1]), xf::to_glm(m[2]), xf::to_glm(m[3]));
    }
}

/// The xform matrix built by the column constructor from the columns of m.
template <class M>
M xf_from_columns(const M& m) {
    if constexpr (M::size == 2) {
        return M(m[0], m[1]);
    } else if constexpr (M::size == 3) {
        return M(m[0], m[1], m[2]);
    } else {
        return M(m[0], m[1], m[2], m[3]);
    }
}

} // namespace

// ==== construction and access ===================================================================

XT_TYPED_SUITE(MatConstruct);

TYPED_TEST(MatConstruct, ColumnConstructorStoresColumnsAsGlmDoes) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(101);
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        const M m = xt::random_mat<M>(r);
        const M built = xf_from_columns(m);
        for (int c = 0; c < N; ++c) EXPECT_EQ(built.cols[c], m[c]);
        EXPECT_TRUE(xt::same_bits_mat(built, glm_from_columns(m))) << m;
    });
    const xf::vec3<T> c0(T(1), T(2), T(3)), c1(T(4), T(5), T(6)), c2(T(7), T(8), T(9));
    const xf::mat3<T> m(c0, c1, c2);
    EXPECT_EQ(m[0], c0);
    EXPECT_EQ(m[1], c1);
    EXPECT_EQ(m[2], c2);
}

TYPED_TEST(MatConstruct, ColumnIndexReturnsTheStoredColumn) {
    using T = TypeParam;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        M m;
        const M& cm = m;
        for (int c = 0; c < N; ++c) {
            EXPECT_EQ(&m[c], &m.cols[c]);
            EXPECT_EQ(&cm[c], &m.cols[c]);
        }
        m[1][0] = T(7);  // writes through: column 1, row 0
        EXPECT_EQ(m.at(0, 1), T(7));
    });
}

TYPED_TEST(MatConstruct, IdentityAndZeroMatchGlm) {
    using T = TypeParam;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        using G = glm_mat_t<M>;
        EXPECT_TRUE(xt::same_bits_mat(M::identity(), G(T(1))));
        EXPECT_TRUE(xt::same_bits_mat(M::identity(), glm::identity<G>()));
        EXPECT_TRUE(xt::same_bits_mat(M::zero(), G(T(0))));
        EXPECT_EQ(M::identity(), M());
    });
}

TYPED_TEST(MatConstruct, DiagonalMatchesGlmDiagonal) {
    using T = TypeParam;
    const xf::vec2<T> d2(T(2), T(-3));
    const xf::vec3<T> d3(T(2), T(-3), T(0.5));
    const xf::vec4<T> d4(T(2), T(-3), T(0.5), T(7));
    EXPECT_TRUE(xt::same_bits_mat(xf::mat2<T>::diagonal(d2), glm::diagonal2x2(xf::to_glm(d2))));
    EXPECT_TRUE(xt::same_bits_mat(xf::mat3<T>::diagonal(d3), glm::diagonal3x3(xf::to_glm(d3))));
    EXPECT_TRUE(xt::same_bits_mat(xf::mat4<T>::diagonal(d4), glm::diagonal4x4(xf::to_glm(d4))));
    EXPECT_EQ(xf::mat3<T>::diagonal(d3).at(1, 1), T(-3));
    EXPECT_EQ(xf::mat3<T>::diagonal(d3).at(0, 1), T(0));
}

TYPED_TEST(MatConstruct, FromColumnsMatchesGlmColumnConstructor) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(102);
    const auto c = xt::random_mat<xf::mat4<T>>(r);
    EXPECT_TRUE(xt::same_bits_mat(xf::mat4<T>::from_columns(c[0], c[1], c[2], c[3]), glm_from_columns(c)));
    const auto m3 = xt::random_mat<xf::mat3<T>>(r);
    EXPECT_TRUE(xt::same_bits_mat(xf::mat3<T>::from_columns(m3[0], m3[1], m3[2]), glm_from_columns(m3)));
    const auto m2 = xt::random_mat<xf::mat2<T>>(r);
    EXPECT_TRUE(xt::same_bits_mat(xf::mat2<T>::from_columns(m2[0], m2[1]), glm_from_columns(m2)));
}

TYPED_TEST(MatConstruct, FromRowsMatchesGlmRowMajor) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(103);
    const auto a = xt::random_mat<xf::mat2<T>>(r);
    const auto b = xt::random_mat<xf::mat3<T>>(r);
    const auto c = xt::random_mat<xf::mat4<T>>(r);
    // The columns of `a` are passed as the rows.
    EXPECT_TRUE(xt::same_bits_mat(xf::mat2<T>::from_rows(a[0], a[1]), glm::rowMajor2(xf::to_glm(a[0]), xf::to_glm(a[1]))));
    EXPECT_TRUE(xt::same_bits_mat(xf::mat3<T>::from_rows(b[0], b[1], b[2]),
                                  glm::rowMajor3(xf::to_glm(b[0]), xf::to_glm(b[1]), xf::to_glm(b[2]))));
    EXPECT_TRUE(xt::same_bits_mat(xf::mat4<T>::from_rows(c[0], c[1], c[2], c[3]),
                                  glm::rowMajor4(xf::to_glm(c[0]), xf::to_glm(c[1]), xf::to_glm(c[2]), xf::to_glm(c[3]))));
    const auto m = xf::mat3<T>::from_rows({T(1), T(2), T(3)}, {T(4), T(5), T(6)}, {T(7), T(8), T(9)});
    EXPECT_EQ(m.at(0, 2), T(3));
    EXPECT_EQ(m.at(2, 0), T(7));
    EXPECT_EQ(m[0], xf::vec3<T>(T(1), T(4), T(7)));
}

TYPED_TEST(MatConstruct, AtReadsRowThenColumnAsGlmIndexesColumnThenRow) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(104);
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        const M m = xt::random_mat<M>(r);
        const auto g = xf::to_glm(m);
        for (int row = 0; row < N; ++row)
            for (int col = 0; col < N; ++col) {
                EXPECT_EQ(m.at(row, col), m[col][row]);
                EXPECT_EQ(m.at(row, col), g[col][row]);
            }
    });
}

TYPED_TEST(MatConstruct, RowMatchesGlmRow) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(105);
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        const M m = xt::random_mat<M>(r);
        for (int row = 0; row < N; ++row) EXPECT_TRUE(xt::same_bits(m.row(row), glm::row(xf::to_glm(m), row))) << "row " << row;
    });
}

TYPED_TEST(MatConstruct, UninitTagCompilesAndIsExplicit) {
    using T = TypeParam;
    static_assert(std::is_constructible_v<xf::mat2<T>, xf::uninit_t>);
    static_assert(std::is_constructible_v<xf::mat3<T>, xf::uninit_t>);
    static_assert(std::is_constructible_v<xf::mat4<T>, xf::uninit_t>);
    static_assert(!std::is_convertible_v<xf::uninit_t, xf::mat4<T>>);
    xf::mat4<T> m(xf::uninit);  // written before it is read
    m = xf::mat4<T>::zero();
    EXPECT_EQ(m, xf::mat4<T>::zero());
}

TYPED_TEST(MatConstruct, FloatAndDoubleConvertOnlyExplicitly) {
    using T = TypeParam;
    using U = std::conditional_t<std::is_same_v<T, float>, double, float>;
    static_assert(!std::is_convertible_v<xf::mat2<U>, xf::mat2<T>>);
    static_assert(!std::is_convertible_v<xf::mat3<U>, xf::mat3<T>>);
    static_assert(!std::is_convertible_v<xf::mat4<U>, xf::mat4<T>>);
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(106);
    const auto u = xt::random_mat<xf::mat3<U>>(r);
    const xf::mat3<T> t(u);
    for (int c = 0; c < 3; ++c)
        for (int row = 0; row < 3; ++row) EXPECT_EQ(t[c][row], static_cast<T>(u[c][row]));
    EXPECT_EQ(xf::mat2<T>(xf::mat2<U>()), xf::mat2<T>());
    EXPECT_EQ(xf::mat4<T>(xf::mat4<U>::zero()), xf::mat4<T>::zero());
}

TYPED_TEST(MatConstruct, Mat4FromMat3EmbedsTheLinearMapAsGlmDoes) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(107);
    static_assert(!std::is_convertible_v<xf::mat3<T>, xf::mat4<T>>, "the embedding is explicit");
    const auto m3 = xt::random_mat<xf::mat3<T>>(r);
    const xf::mat4<T> m4(m3);
    EXPECT_TRUE(xt::same_bits_mat(m4, glm::mat<4, 4, T>(xf::to_glm(m3))));
    EXPECT_EQ(m4[3], xf::vec4<T>(T(0), T(0), T(0), T(1)));
    EXPECT_EQ(m4.row(3), xf::vec4<T>(T(0), T(0), T(0), T(1)));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(m4[c], xf::vec4<T>(m3[c], T(0)));
}

TYPED_TEST(MatConstruct, LinearPartIsTheUpperLeftBlockAsGlmTruncation) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(108);
    const auto m4 = xt::random_mat<xf::mat4<T>>(r);
    const xf::mat3<T> l = xf::linear_part(m4);
    EXPECT_TRUE(xt::same_bits_mat(l, glm::mat<3, 3, T>(xf::to_glm(m4))));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(l[c], m4[c].xyz());
    const auto m3 = xt::random_mat<xf::mat3<T>>(r);
    EXPECT_EQ(xf::linear_part(xf::mat4<T>(m3)), m3);
}

// ==== element-wise arithmetic ====================================================================

XT_TYPED_SUITE(MatArithmetic);

TYPED_TEST(MatArithmetic, AddMatchesGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(111);
    xt::for_each_size([&](auto n) {
        using M = xt::mat_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const M a = xt::random_mat<M>(r), b = xt::random_mat<M>(r);
            ASSERT_TRUE(xt::same_bits_mat(a + b, xf::to_glm(a) + xf::to_glm(b))) << a << " + " << b;
        }
    });
}

TYPED_TEST(MatArithmetic, SubtractMatchesGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(112);
    xt::for_each_size([&](auto n) {
        using M = xt::mat_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const M a = xt::random_mat<M>(r), b = xt::random_mat<M>(r);
            ASSERT_TRUE(xt::same_bits_mat(a - b, xf::to_glm(a) - xf::to_glm(b))) << a << " - " << b;
        }
    });
}

TYPED_TEST(MatArithmetic, NegateMatchesGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(113);
    xt::for_each_size([&](auto n) {
        using M = xt::mat_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const M a = xt::random_mat<M>(r);
            ASSERT_TRUE(xt::same_bits_mat(-a, -xf::to_glm(a))) << a;
        }
    });
}

TYPED_TEST(MatArithmetic, ScalarMultiplyMatchesGlmExactlyOnBothSides) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(114);
    xt::for_each_size([&](auto n) {
        using M = xt::mat_t<T, decltype(n)::value>;
        for (int k = 0; k < kSamples; ++k) {
            const M a = xt::random_mat<M>(r);
            const T s = static_cast<T>(r.uniform(-10, 10));
            ASSERT_TRUE(xt::same_bits_mat(a * s, xf::to_glm(a) * s)) << a << " * " << s;
            ASSERT_TRUE(xt::same_bits_mat(s * a, s * xf::to_glm(a))) << s << " * " << a;
        }
    });
}

TYPED_TEST(MatArithmetic, EqualityIsExactIeeeComparison) {
    using T = TypeParam;
    xf::mat3<T> a;
    EXPECT_TRUE(a == xf::mat3<T>::identity());
    EXPECT_FALSE(a != xf::mat3<T>::identity());
    xf::mat3<T> b = a;
    b[2][1] = -T(0);
    a[2][1] = T(0);
    EXPECT_TRUE(a == b);  // -0 == +0
    b[0][2] = std::numeric_limits<T>::denorm_min();
    EXPECT_TRUE(a != b);
    b[0][2] = xt::nan_v<T>();
    EXPECT_FALSE(b == b);  // NaN != NaN
}

// ==== products =====================================================================================

XT_TYPED_SUITE(MatProduct);

TYPED_TEST(MatProduct, MatrixTimesVectorMatchesGlm) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(121);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const M m = xt::random_mat<M>(r);
            const V v = xt::random_vec<V>(r);
            const V x = m * v, g = xf::from_glm(xf::to_glm(m) * xf::to_glm(v));
            for (int row = 0; row < N; ++row) {
                xt::ld scale = 0;
                for (int c = 0; c < N; ++c) scale += std::fabs(static_cast<xt::ld>(m[c][row]) * static_cast<xt::ld>(v[c]));
                w.add(std::fabs(static_cast<xt::ld>(x[row]) - static_cast<xt::ld>(g[row])) / (scale * xt::eps<T>() * N),
                      [&] { return xt::str(m, v); });
            }
        }
    });
    // Both within (N/2) eps of sum |m_rc v_c|: within N eps of each other.
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 1) << " (per N eps of sum |m_rc v_c|) at " << w.where;
}

TYPED_TEST(MatProduct, MatrixTimesVectorErrorWithinHalfNEps) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(122);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        using V = xt::vec_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const M m = xt::random_mat<M>(r);
            const V v = xt::random_vec_log<V>(r, -2, 2);
            const V x = m * v;
            for (int row = 0; row < N; ++row) {
                xt::ld ref = 0, scale = 0;
                for (int c = 0; c < N; ++c) {
                    const xt::ld p = static_cast<xt::ld>(m[c][row]) * static_cast<xt::ld>(v[c]);
                    ref += p;
                    scale += std::fabs(p);
                }
                w.add(std::fabs(static_cast<xt::ld>(x[row]) - ref) / (scale * xt::eps<T>() * (N / 2.0L)), [&] { return xt::str(m, v); });
            }
        }
    });
    xt::record_measured(std::string("mat*vec ") + xt::type_name<T>() + " (per (N/2) eps sum|m_rc v_c|)", w.err);
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), kRefSlack) << " at " << w.where;
}

TYPED_TEST(MatProduct, MatrixTimesMatrixMatchesGlm) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(123);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const M a = xt::random_mat<M>(r), b = xt::random_mat<M>(r);
            const M x = a * b, g = xf::from_glm(xf::to_glm(a) * xf::to_glm(b));
            const auto la = xt::to_larr_mat(a), lb = xt::to_larr_mat(b);
            for (std::size_t c = 0; c < N; ++c)
                for (std::size_t row = 0; row < N; ++row) {
                    const xt::ld scale = xt::ld_product_element(la, lb, row, c).second;
                    const int ci = static_cast<int>(c), ri = static_cast<int>(row);
                    w.add(std::fabs(static_cast<xt::ld>(x[ci][ri]) - static_cast<xt::ld>(g[ci][ri])) / (scale * xt::eps<T>() * N),
                          [&] { return xt::str(a, b); });
                }
        }
    });
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 1) << " (per N eps of sum |a_rk b_kc|) at " << w.where;
}

TYPED_TEST(MatProduct, MatrixTimesMatrixErrorWithinHalfNEps) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(124);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const M a = xt::random_mat<M>(r), b = xt::random_mat<M>(r, -100, 100);
            const M x = a * b;
            const auto la = xt::to_larr_mat(a), lb = xt::to_larr_mat(b);
            for (std::size_t c = 0; c < N; ++c)
                for (std::size_t row = 0; row < N; ++row) {
                    const auto [ref, scale] = xt::ld_product_element(la, lb, row, c);
                    const xt::ld got = static_cast<xt::ld>(x[static_cast<int>(c)][static_cast<int>(row)]);
                    w.add(std::fabs(got - ref) / (scale * xt::eps<T>() * (N / 2.0L)), [&] { return xt::str(a, b); });
                }
        }
    });
    xt::record_measured(std::string("mat*mat ") + xt::type_name<T>() + " (per (N/2) eps sum|a_rk b_kc|)", w.err);
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), kRefSlack) << " at " << w.where;
}

TYPED_TEST(MatProduct, CompoundMultiplyEqualsTheProduct) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(125);
    xt::for_each_size([&](auto n) {
        using M = xt::mat_t<T, decltype(n)::value>;
        const M a = xt::random_mat<M>(r), b = xt::random_mat<M>(r);
        M c = a;
        c *= b;
        EXPECT_EQ(c, a * b);
    });
}

TYPED_TEST(MatProduct, ProductWithTheIdentityIsExact) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(126);
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        using V = xt::vec_t<T, N>;
        const M a = xt::random_mat<M>(r);
        const V v = xt::random_vec<V>(r);
        EXPECT_EQ(a * M::identity(), a);
        EXPECT_EQ(M::identity() * a, a);
        EXPECT_EQ(M::identity() * v, v);
    });
}

TYPED_TEST(MatProduct, MulTransposeIsRowVectorTimesMatrixAsGlm) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(127);
    xt::worst_case w;
    for (int k = 0; k < kSamples; ++k) {
        const auto m = xt::random_mat<xf::mat3<T>>(r);
        const auto v = xt::random_vec<xf::vec3<T>>(r);
        const xf::vec3<T> x = xf::mul_transpose(m, v);
        const xf::vec3<T> g = xf::from_glm(xf::to_glm(v) * xf::to_glm(m));  // GLM: row vector times matrix
        const xf::vec3<T> t = xf::transpose(m) * v;
        for (int i = 0; i < 3; ++i) {
            xt::ld scale = 0;
            for (int j = 0; j < 3; ++j) scale += std::fabs(static_cast<xt::ld>(m[i][j]) * static_cast<xt::ld>(v[j]));
            w.add(std::fmax(std::fabs(static_cast<xt::ld>(x[i]) - static_cast<xt::ld>(g[i])),
                            std::fabs(static_cast<xt::ld>(x[i]) - static_cast<xt::ld>(t[i]))) /
                      (scale * xt::eps<T>() * 3),
                  [&] { return xt::str(m, v); });
        }
    }
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), 1) << " (per 3 eps of sum |m_ji v_j|) at " << w.where;
}

// ==== transpose, trace, determinant ==============================================================

XT_TYPED_SUITE(MatTranspose);

TYPED_TEST(MatTranspose, MatchesGlmExactly) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(131);
    xt::for_each_size([&](auto n) {
        using M = xt::mat_t<T, decltype(n)::value>;
        for (int k = 0; k < 100; ++k) {
            const M m = xt::random_mat<M>(r);
            ASSERT_TRUE(xt::same_bits_mat(xf::transpose(m), glm::transpose(xf::to_glm(m)))) << m;
        }
    });
}

TYPED_TEST(MatTranspose, SwapsRowsAndColumns) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(132);
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        const M m = xt::random_mat<M>(r);
        const M t = xf::transpose(m);
        for (int row = 0; row < N; ++row) {
            EXPECT_EQ(t[row], m.row(row));
            for (int c = 0; c < N; ++c) EXPECT_EQ(t.at(row, c), m.at(c, row));
        }
        EXPECT_EQ(xf::transpose(t), m);
    });
}

XT_TYPED_SUITE(MatTrace);

TYPED_TEST(MatTrace, IsTheSumOfTheDiagonal) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(133);
    xt::worst_case w;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        for (int k = 0; k < kSamples; ++k) {
            const M m = xt::random_mat<M>(r);
            xt::ld ref = 0, scale = 0;
            for (int i = 0; i < N; ++i) {
                ref += static_cast<xt::ld>(m[i][i]);
                scale += std::fabs(static_cast<xt::ld>(m[i][i]));
            }
            w.add(std::fabs(static_cast<xt::ld>(xf::trace(m)) - ref) / (scale * xt::eps<T>() * ((N - 1) / 2.0L)), [&] { return xt::str(m); });
        }
    });
    // No GLM counterpart. N - 1 additions: ((N - 1)/2) eps of sum |m_ii|.
    XT_EXPECT_EPS(T, w.err * xt::eps<T>(), kRefSlack) << " at " << w.where;
    EXPECT_EQ(xf::trace(xf::mat4<T>::identity()), T(4));
    EXPECT_EQ(xf::trace(xf::mat3<T>::diagonal({T(1), T(2), T(3)})), T(6));
}

XT_TYPED_SUITE(MatDeterminant);

TYPED_TEST(MatDeterminant, MatchesGlm) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(141);
    xt::ld bounds[5] = {0, 0, 2, 5, 12};  // both within (1, 2.5, 6) eps perm|M| of the exact value
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        xt::worst_case w;
        for (int k = 0; k < kSamples; ++k) {
            const M m = xt::random_mat<M>(r);
            const xt::ld perm = xt::leibniz_det(xt::to_larr_mat(m)).second;
            const xt::ld d = std::fabs(static_cast<xt::ld>(xf::determinant(m)) - static_cast<xt::ld>(glm::determinant(xf::to_glm(m))));
            w.add(d / (perm * xt::eps<T>()), [&] { return xt::str(m); });
        }
        XT_EXPECT_EPS(T, w.err * xt::eps<T>(), bounds[N]) << " (per eps perm|M|), N=" << N << " at " << w.where;
    });
}

TYPED_TEST(MatDeterminant, ErrorWithinBoundOfPermanentScale) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(142);
    // mat2: one difference of two products (1 eps); mat3: the triple product c0 . (c1 x c2)
    // (1 eps for the cross product, 1.5 for the dot); mat4: six 2x2 minors of each column pair
    // (1 eps each), their products (0.5) and a six-term sum (2.5).
    const xt::ld bounds[5] = {0, 0, 1, 2.5L, 6};
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        xt::worst_case w;
        for (int k = 0; k < kSamples; ++k) {
            const M m = xt::random_mat<M>(r);
            const auto [ref, perm] = xt::leibniz_det(xt::to_larr_mat(m));
            w.add(std::fabs(static_cast<xt::ld>(xf::determinant(m)) - ref) / (perm * xt::eps<T>()), [&] { return xt::str(m); });
        }
        xt::record_measured(std::string("determinant mat") + std::to_string(N) + " " + xt::type_name<T>() + " (per eps perm|M|)", w.err);
        XT_EXPECT_EPS(T, w.err * xt::eps<T>(), bounds[N] * kRefSlack) << " (per eps perm|M|), N=" << N << " at " << w.where;
    });
}

TYPED_TEST(MatDeterminant, SmallIntegerMatricesAreExact) {
    using T = TypeParam;
    // Every product and sum of small integers is exact, whatever the evaluation order or
    // contraction: the determinant must be exactly the integer, 0 for singular matrices.
    const xf::mat2<T> a = xf::mat2<T>::from_rows({T(3), T(8)}, {T(4), T(6)});
    EXPECT_EQ(xf::determinant(a), T(-14));
    const xf::mat3<T> b = xf::mat3<T>::from_rows({T(6), T(1), T(1)}, {T(4), T(-2), T(5)}, {T(2), T(8), T(7)});
    EXPECT_EQ(xf::determinant(b), T(-306));
    const xf::mat4<T> c = xf::mat4<T>::from_rows({T(1), T(0), T(2), T(-1)}, {T(3), T(0), T(0), T(5)}, {T(2), T(1), T(4), T(-3)},
                                                 {T(1), T(0), T(5), T(0)});
    EXPECT_EQ(xf::determinant(c), T(30));
    const xf::mat3<T> singular = xf::mat3<T>::from_rows({T(1), T(2), T(3)}, {T(4), T(5), T(6)}, {T(7), T(8), T(9)});
    EXPECT_EQ(xf::determinant(singular), T(0));
    const xf::mat4<T> rank2(xf::vec4<T>(T(1), T(2), T(3), T(4)), xf::vec4<T>(T(2), T(4), T(6), T(8)), xf::vec4<T>(T(0), T(1), T(0), T(1)),
                            xf::vec4<T>(T(1), T(3), T(3), T(5)));
    EXPECT_EQ(xf::determinant(rank2), T(0));
    EXPECT_EQ(xf::determinant(xf::mat4<T>::identity()), T(1));
    EXPECT_EQ(xf::determinant(xf::mat3<T>::diagonal({T(2), T(3), T(-4)})), T(-24));
}

TYPED_TEST(MatDeterminant, SwappingTwoColumnsFlipsTheSign) {
    using T = TypeParam;
    const xf::mat3<T> b = xf::mat3<T>::from_rows({T(6), T(1), T(1)}, {T(4), T(-2), T(5)}, {T(2), T(8), T(7)});
    EXPECT_EQ(xf::determinant(xf::mat3<T>(b[1], b[0], b[2])), -xf::determinant(b));
}

TYPED_TEST(MatDeterminant, NaNPropagates) {
    using T = TypeParam;
    xf::mat4<T> m;
    m[2][3] = xt::nan_v<T>();
    EXPECT_TRUE(std::isnan(xf::determinant(m)));
    xf::mat3<T> m3;
    m3[0][0] = xt::nan_v<T>();
    EXPECT_TRUE(std::isnan(xf::determinant(m3)));
    xf::mat2<T> m2;
    m2[1][0] = xt::nan_v<T>();
    EXPECT_TRUE(std::isnan(xf::determinant(m2)));
}

// ==== comparisons and predicates ===================================================================

XT_TYPED_SUITE(MatPredicates);

TYPED_TEST(MatPredicates, MaxAbsIsTheLargestMagnitude) {
    using T = TypeParam;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        M m;
        m[N - 1][0] = T(-9);
        EXPECT_EQ(xf::max_abs(m), T(9));
        m[0][N - 1] = xt::nan_v<T>();
        EXPECT_TRUE(std::isnan(xf::max_abs(m)));
    });
}

TYPED_TEST(MatPredicates, ApproxEqualIsRelativeToTheLargestElement) {
    using T = TypeParam;
    const T e = std::numeric_limits<T>::epsilon();
    xf::mat3<T> a = xf::mat3<T>::diagonal({T(1024), T(1), T(1)});
    xf::mat3<T> b = a;
    b[1][2] = T(1024) * 4 * e;  // far from the element, within 4 eps of the matrix's scale
    EXPECT_TRUE(xf::approx_equal(a, b));
    b[1][2] = T(1024) * 6 * e;
    EXPECT_FALSE(xf::approx_equal(a, b));
    EXPECT_TRUE(xf::approx_equal(a, b, T(8)));
}

TYPED_TEST(MatPredicates, ApproxEqualIsAbsoluteNearZero) {
    using T = TypeParam;
    const T e = std::numeric_limits<T>::epsilon();
    xf::mat4<T> z = xf::mat4<T>::zero(), b = z;
    b[3][3] = 4 * e;
    EXPECT_TRUE(xf::approx_equal(z, b));
    b[3][3] = 5 * e;
    EXPECT_FALSE(xf::approx_equal(z, b));
}

TYPED_TEST(MatPredicates, ApproxEqualIsFalseForNaN) {
    using T = TypeParam;
    xf::mat2<T> a;
    a[0][1] = xt::nan_v<T>();
    EXPECT_FALSE(xf::approx_equal(a, a));
    EXPECT_FALSE(xf::approx_equal(a, xf::mat2<T>(), T(1e30)));
}

TYPED_TEST(MatPredicates, IsFiniteDetectsNaNAndInfinity) {
    using T = TypeParam;
    xt::for_each_size([&](auto n) {
        constexpr int N = decltype(n)::value;
        using M = xt::mat_t<T, N>;
        EXPECT_TRUE(xf::is_finite(M()));
        for (int c = 0; c < N; ++c) {
            M a, b;
            a[c][N - 1 - c] = xt::nan_v<T>();
            b[c][c] = xt::inf_v<T>();
            EXPECT_FALSE(xf::is_finite(a));
            EXPECT_FALSE(xf::is_finite(b));
        }
    });
}

// ==== header bug (reported, pending a fix in include/xform/vec.hpp and mat.hpp) =================
// approx_equal of matrices is not reflexive where an element is infinite (inf - inf = NaN).

TYPED_TEST(MatPredicates, ApproxEqualIsReflexiveForInfiniteElements) {
    using T = TypeParam;
    xf::mat3<T> m;
    m[1][2] = xt::inf_v<T>();
    ASSERT_TRUE(m == m);
    EXPECT_TRUE(xf::approx_equal(m, m)) << m;
}
