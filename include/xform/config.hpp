// xform: configuration. Version, the versioned inline namespace, host/device annotation,
// the replaceable precondition hook, SIMD level detection and the fast-math warning.
//
// Every other xform header includes this one first.
#ifndef XFORM_CONFIG_HPP
#define XFORM_CONFIG_HPP

#define XFORM_VERSION_MAJOR 0
#define XFORM_VERSION_MINOR 1
#define XFORM_VERSION_PATCH 0
#define XFORM_VERSION (XFORM_VERSION_MAJOR * 10000 + XFORM_VERSION_MINOR * 100 + XFORM_VERSION_PATCH)

// ---------------------------------------------------------------------------------------------
// SIMD level. Chosen here and only here (the DirectXMath `_XM_NO_INTRINSICS_` pattern):
// define XFORM_NO_SIMD to force the scalar reference path. The level is part of the inline
// namespace, so translation units built with different flags link without ODR violations.
// ---------------------------------------------------------------------------------------------
#if defined(XFORM_NO_SIMD) || defined(__CUDACC__) || defined(__CUDA__) || defined(__CUDA_ARCH__)
#define XFORM_SIMD_LEVEL 0
#define XFORM_SIMD_NAME scalar
#elif defined(__AVX512F__) && defined(__AVX512VL__) && defined(__FMA__)
#define XFORM_SIMD_LEVEL 4
#define XFORM_SIMD_NAME avx512
#elif defined(__AVX2__) && defined(__FMA__)
#define XFORM_SIMD_LEVEL 3
#define XFORM_SIMD_NAME avx2
#elif defined(__SSE4_1__)
#define XFORM_SIMD_LEVEL 2
#define XFORM_SIMD_NAME sse4
#elif defined(__SSE2__) || defined(_M_X64)
#define XFORM_SIMD_LEVEL 1
#define XFORM_SIMD_NAME sse2
#elif defined(__ARM_NEON)
#define XFORM_SIMD_LEVEL 1
#define XFORM_SIMD_NAME neon
#else
#define XFORM_SIMD_LEVEL 0
#define XFORM_SIMD_NAME scalar
#endif

// XFORM_SIMD_X86: the level is one of the x86 ones (sse2, sse4, avx2, avx512), so the kernels of
// detail/simd*.hpp (SSE2 intrinsics from <emmintrin.h>) are compiled. XFORM_IS_CONSTANT_EVALUATED()
// routes constant evaluation to the scalar reference path (GCC 9+ and Clang 9+ accept the builtin
// in C++17 too); where it is unknown it is true, so only the scalar path is ever taken.
#if XFORM_SIMD_LEVEL >= 1 && !defined(__ARM_NEON) && (defined(__SSE2__) || defined(_M_X64))
#define XFORM_SIMD_X86 1
#else
#define XFORM_SIMD_X86 0
#endif
// XFORM_VECTOR_SHUFFLE: the compiler has GCC's vector extensions and __builtin_shufflevector
// (Clang, GCC 12 and later), in which the kernels that need no intrinsics header are written: the
// aarch64 set, and on x86 the 256-bit product, the 512-bit inverse, the quaternion product,
// rotation and quaternion-to-matrix kernels. Where it is 0 (GCC 11 and older, MSVC) those
// operations take the scalar path or, on x86, the SSE2 intrinsics kernel of the same operation.
#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 12)
#define XFORM_VECTOR_SHUFFLE 1
#else
#define XFORM_VECTOR_SHUFFLE 0
#endif
// XFORM_VECTOR_KERNELS: kernels in vector extensions may be compiled: a SIMD level (never with
// XFORM_NO_SIMD or in CUDA) and XFORM_VECTOR_SHUFFLE. Every such kernel's selection requires it.
#if XFORM_SIMD_LEVEL >= 1 && XFORM_VECTOR_SHUFFLE
#define XFORM_VECTOR_KERNELS 1
#else
#define XFORM_VECTOR_KERNELS 0
#endif
// XFORM_SIMD_NEON: the level is neon on 64-bit Arm with GCC 12+ or Clang, so the aarch64 kernels
// of detail/simd_neon.hpp (the compilers' vector extensions, no <arm_neon.h>) are compiled.
// XFORM_SIMD_KERNELS: either; the kernels both sets provide (mat4 * vec4, mat4 * mat4, the rigid
// inverse, the general 4x4 inverse) are called. The affine inverse has an x86 kernel only.
#if XFORM_VECTOR_KERNELS && defined(__ARM_NEON) && defined(__aarch64__)
#define XFORM_SIMD_NEON 1
#else
#define XFORM_SIMD_NEON 0
#endif
#if XFORM_SIMD_X86 || XFORM_SIMD_NEON
#define XFORM_SIMD_KERNELS 1
#else
#define XFORM_SIMD_KERNELS 0
#endif
#if defined(__GNUC__) || defined(__clang__)
#define XFORM_IS_CONSTANT_EVALUATED() __builtin_is_constant_evaluated()
#else
#define XFORM_IS_CONSTANT_EVALUATED() true
#endif

#define XFORM_PP_CAT_(a, b) a##b
#define XFORM_PP_CAT(a, b) XFORM_PP_CAT_(a, b)
#define XFORM_PP_STR_(a) #a
#define XFORM_PP_STR(a) XFORM_PP_STR_(a)

/// The inline namespace: version and SIMD level, e.g. `xform::v0_1_avx2`.
#define XFORM_ABI_NAMESPACE                                                                        \
    XFORM_PP_CAT(XFORM_PP_CAT(XFORM_PP_CAT(v, XFORM_VERSION_MAJOR), XFORM_PP_CAT(_, XFORM_VERSION_MINOR)), \
                 XFORM_PP_CAT(_, XFORM_SIMD_NAME))

#define XFORM_NAMESPACE_BEGIN                                                                      \
    namespace xform {                                                                              \
    inline namespace XFORM_ABI_NAMESPACE {
#define XFORM_NAMESPACE_END                                                                        \
    }                                                                                              \
    }

// ---------------------------------------------------------------------------------------------
// Host/device annotation for CUDA (nvcc, or clang -x cuda).
// ---------------------------------------------------------------------------------------------
// Spelled as attributes (what CUDA's __host__ __device__ expand to), so that no CUDA header is
// needed: nvcc, and clang -x cuda with or without the CUDA headers (-nocudainc).
#if defined(__CUDACC__) || defined(__CUDA__) || defined(__HIP__)
#define XFORM_HD __attribute__((host)) __attribute__((device))
#else
#define XFORM_HD
#endif

// ---------------------------------------------------------------------------------------------
// XFORM_INLINE forces inlining of the small hot operators (vector arithmetic, matrix and
// quaternion products), which GCC at -O2 and Clang otherwise keep out of line inside larger
// products (XFORM_INLINE_LAMBDA, after a lambda's parameter list, does the same for the
// helper lambdas of a loop). XFORM_COLD marks rarely taken fallbacks (under/overflow
// rescaling) so they stay out of the hot path.
// ---------------------------------------------------------------------------------------------
#if defined(__CUDACC__) || defined(__CUDA__)
#define XFORM_INLINE inline __attribute__((always_inline))
#define XFORM_COLD __attribute__((noinline))
#define XFORM_INLINE_LAMBDA
#elif defined(__GNUC__) || defined(__clang__)
#define XFORM_INLINE inline __attribute__((always_inline))
#define XFORM_COLD __attribute__((cold, noinline))
#define XFORM_INLINE_LAMBDA __attribute__((always_inline))
#else
#define XFORM_INLINE inline
#define XFORM_COLD
#define XFORM_INLINE_LAMBDA
#endif

// ---------------------------------------------------------------------------------------------
// XFORM_VECTORIZE marks the batch kernels' loops (batch.hpp) for GCC's loop vectorizer with its
// dynamic cost model, which -O3 uses: at -O2 GCC's "very cheap" model refuses any loop that
// needs a runtime alias check, and a batch kernel that allows out == in always does (measured:
// transform_points on 1024 float points, 1.07 ns a point without, 0.29 with; the results are the
// same bits, the vector loop running only where the arrays do not overlap). Clang vectorizes
// such loops at -O2 already; elsewhere it is empty.
// ---------------------------------------------------------------------------------------------
#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__) && !defined(__INTEL_COMPILER)
#define XFORM_VECTORIZE __attribute__((optimize("-fvect-cost-model=dynamic")))
#else
#define XFORM_VECTORIZE
#endif

// XFORM_NO_LOOP_VECTORIZE, written before a loop: keeps Clang's loop vectorizer off it. For the
// batch loops over whole mat3 and mat4 elements (9 and 16 components), which Clang vectorizes
// across elements with gathers and scatters, slower than one element at a time (measured with
// clang++-16 -O2 -march=native on 1024 elements: multiply<double> 22.6 against 8.2 ns a product).
// Elsewhere it is empty.
#if defined(__clang__) && !defined(__CUDA__)
#define XFORM_NO_LOOP_VECTORIZE _Pragma("clang loop vectorize(disable)")
#else
#define XFORM_NO_LOOP_VECTORIZE
#endif

// ---------------------------------------------------------------------------------------------
// Fast math breaks the NaN and infinity guarantees documented throughout xform.
// ---------------------------------------------------------------------------------------------
#if defined(__FAST_MATH__) && !defined(XFORM_ALLOW_FAST_MATH)
#if defined(__GNUC__) || defined(__clang__)
#pragma GCC warning "xform: compiled with -ffast-math; NaN, infinity and accuracy guarantees do not hold (define XFORM_ALLOW_FAST_MATH to silence)"
#endif
#endif

// ---------------------------------------------------------------------------------------------
// Precondition hook. Preconditions (an index in range, a documented unit-length argument that
// is grossly not unit) are checked in debug builds (NDEBUG not defined) or when XFORM_ENABLE_ASSERT
// is defined, and never when XFORM_DISABLE_ASSERT is defined. A failed check calls the handler
// installed with xform::set_assert_handler (default: print to stderr and abort). Define
// XFORM_ASSERT yourself before including xform to replace the mechanism entirely.
// Bad *data* (NaN, singular matrices, zero quaternions) is never a precondition: it has a
// documented result. No exceptions are thrown anywhere.
// ---------------------------------------------------------------------------------------------
#if !defined(XFORM_ASSERT)
#if (!defined(NDEBUG) || defined(XFORM_ENABLE_ASSERT)) && !defined(XFORM_DISABLE_ASSERT) &&         \
    !defined(__CUDA_ARCH__)
#include <cstdio>
#include <cstdlib>
namespace xform {
/// Signature of a precondition-failure handler: the failed expression, a message, file, line.
using assert_handler_t = void (*)(const char* expr, const char* msg, const char* file, int line);

namespace assert_detail {
inline void default_assert_handler(const char* expr, const char* msg, const char* file, int line) {
    std::fprintf(stderr, "xform: precondition failed: %s (%s) at %s:%d\n", expr, msg, file, line);
    std::abort();
}
inline assert_handler_t& assert_handler_slot() noexcept {
    static assert_handler_t handler = &default_assert_handler;
    return handler;
}
inline void assert_fail(const char* expr, const char* msg, const char* file, int line) noexcept {
    assert_handler_slot()(expr, msg, file, line);
}
} // namespace assert_detail

/// Installs `handler` for failed preconditions and returns the previous one. A null handler
/// restores the default (print and abort). A handler that returns lets execution continue.
inline assert_handler_t set_assert_handler(assert_handler_t handler) noexcept {
    assert_handler_t previous = assert_detail::assert_handler_slot();
    assert_detail::assert_handler_slot() = handler ? handler : &assert_detail::default_assert_handler;
    return previous;
}
} // namespace xform
#define XFORM_ASSERT(cond, msg)                                                                    \
    ((cond) ? static_cast<void>(0) : ::xform::assert_detail::assert_fail(#cond, msg, __FILE__, __LINE__))
#define XFORM_ASSERTS_ENABLED 1
#else
#define XFORM_ASSERT(cond, msg) static_cast<void>(0)
#define XFORM_ASSERTS_ENABLED 0
#endif
#elif !defined(XFORM_ASSERTS_ENABLED)
#define XFORM_ASSERTS_ENABLED 1  // a user-defined XFORM_ASSERT may return
#endif

#include <type_traits>

XFORM_NAMESPACE_BEGIN

/// The scalar types xform is instantiated for. Every class template static_asserts this.
template <class T>
inline constexpr bool is_scalar_v = std::is_same_v<T, float> || std::is_same_v<T, double>;

/// Name of the compiled SIMD level ("scalar", "sse2", "sse4", "avx2", "avx512", "neon").
inline constexpr const char* simd_level_name = XFORM_PP_STR(XFORM_SIMD_NAME);

/// Tag for constructors that leave storage uninitialized (large arrays filled later).
struct uninit_t {
    explicit constexpr uninit_t() noexcept = default;
};
inline constexpr uninit_t uninit{};

/// Brings `T` into a non-deduced context, so an argument converts to it (e.g. a `deg<T>`).
template <class T>
struct type_identity {
    using type = T;
};
template <class T>
using type_identity_t = typename type_identity<T>::type;

XFORM_NAMESPACE_END

#endif // XFORM_CONFIG_HPP
