// xform benchmarks: the batch APIs of include/xform/batch.hpp beside the loops a GLM user writes
// doing the same work over the same arrays (impl/glm_batch.hpp). Names are
// `batch_<what>_<size>[_d]/<impl>`; times are per element (per_item and items_per_second count
// elements: points, vectors, quaternions, matrices or products).
//
//   what                  xform                                  GLM (plain and SIMD)
//   transform_points      transform_points(m, in, out, n)        out[i] = vec3(m * vec4(in[i], 1))
//   transform_vectors     transform_vectors(m, in, out, n)       L = mat3(m); out[i] = L * in[i]
//   transform_vec4s       transform_vec4s(m, in, out, n)         out[i] = m * in[i]
//   transform_points_soa  transform_points_soa(m, x, y, z, ...)  vec3(m * vec4(vec3(x[i], y[i], z[i]), 1))
//                                                                into ox[i], oy[i], oz[i]
//   rotate_vectors        rotate_vectors(q, in, out, n)          R = mat3_cast(q); out[i] = R * in[i]
//   rotate_vectors_qmul   rotate_vectors(q, in, out, n)          out[i] = q * in[i]
//   to_mat3s              to_mat3s(in, out, n)                   out[i] = mat3_cast(in[i])
//   to_quats              to_quats(in, out, n)                   out[i] = quat_cast(in[i])
//   multiply              multiply(a, b, out, n)                 out[i] = a[i] * b[i]
//   multiply_fixed        multiply(a, b, out, n), one a          out[i] = a * b[i]
//   euler_to_mat3s        euler_to_mat3s(intrinsic_xyz, ...)     out[i] = mat3(eulerAngleXYZ(e.x, e.y, e.z))
//   euler_to_quats        euler_to_quats(extrinsic_xyz, ...)     out[i] = quat(e)
//   exp_quats             quats_from_rotation_vectors(in, out)   out[i] = angleAxis(|r|, r / |r|)
//   exp_mat3s             mat3s_from_rotation_vectors(in, out)   out[i] = mat3_cast(angleAxis(|r|, r / |r|))
//   log_quats             rotation_vectors(quats, out)           out[i] = axis(q) * angle(q)
//   log_mat3s             rotation_vectors(mats, out)            q = quat_cast(R), w >= 0; out[i] = axis(q) * angle(q)
//   slerp                 slerps(a, b, t, out, n), one t         out[i] = slerp(a[i], b[i], t)
//   (the last seven float only: xform's double overloads are the scalar functions in a loop)
//
// Sizes. `_1k`: 1024 elements per call, L1-resident, in the harness's scheme (bench_common.hpp):
// a pool of pool_blocks() blocks of 1024 inputs (one matrix or quaternion per block for the ops
// with a fixed operand), the next block copied (untimed) into 64-byte aligned working buffers
// before each pass, outputs poisoned, each pass timed by the steady clock, the checksum over the
// whole pool. `_16m` / `_8m_d`: transform_points over 16M float points (16M x 12 bytes = 192 MiB
// in and 192 MiB out for xform and GLM plain, 256 + 256 MiB for GLM SIMD's padded vec3) or 8M
// double points (the same bytes for xform and GLM plain; 256 + 256 MiB for GLM SIMD's dvec3):
// far beyond the caches, to compare against the memory-bandwidth floor. Each pass of those reads
// the whole input once, cold, and writes the whole output, poisoned (untimed) just before, so its
// pages are mapped and no page fault is timed; they report bytes_per_second (input plus output
// bytes of the implementation's own types, per second). Each repetition of a large op runs a
// fixed number of passes (kLargePasses; --max_passes=N caps them); its checksum is that of the
// first (untimed) pass, and the last timed pass must reproduce it bitwise.
//
// The floor (xform only: no library code in it, the same in every binary):
//   batch_copy_16m      std::memcpy of the 192 MiB input of batch_transform_points_16m to an
//                       output of the same size. glibc copies that much with non-temporal
//                       stores, so it reads 192 MiB and writes 192 MiB.
//   batch_copy_rw_16m   the same bytes copied by a loop of 32-byte (AVX; 16-byte SSE2) loads and
//                       ordinary stores: what a kernel that reads each input once and writes each
//                       output with ordinary stores cannot beat (each store's line is read first:
//                       read for ownership).
// Their bytes_per_second counts the input and output bytes, as for the transforms.
//   batch_transform_points_stream_16m, _stream_8m_d   transform_points(..., batch_store::streaming)
//                       on the inputs of batch_transform_points_16m / _8m_d: no read for
//                       ownership of the output lines.
//
// Inputs (splitmix64, one stream per op; the `_d` ops use the float op's stream, widened): affine
// matrices as for transform_point (gen_affine_mat4), points and vectors in (-1, 1)^3, vec4 in
// (-1, 1)^4, uniform unit quaternions, rotation matrices from uniform quaternions (all four
// Shepperd pivots), rigid matrices for the products (as mat4_mul). Quaternion outputs (to_quats)
// are checked as rotations (q and -q agree).
//
// The timed call is one noinline function per op (`bench::batch_pass<bench::ops::<op>, ...>`),
// which scripts/bench_table.py --calls disassembles, following the library functions it calls.
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "bench_common.hpp"
#include "impl_batch.hpp"

namespace bench {

/// No operand (the ops without a fixed operand or a second input).
struct no_arg {};

namespace ops {
// One function object per op and precision (the timed function's symbol names its op); `run`
// gets (fixed operand, first input, second input, output, n) and ignores what it does not take.
#define XFORM_BENCH_BATCH_OP(name_, body_)                                                                       \
    struct name_ {                                                                                               \
        static constexpr const char* name = #name_;                                                              \
        template <class B, class M, class A, class C, class O>                                                   \
        XFORM_BENCH_INLINE static void run(const M& m, const A* a, const C* b, O* o, std::size_t n) noexcept {   \
            (void)m;                                                                                             \
            (void)a;                                                                                             \
            (void)b;                                                                                             \
            (void)o;                                                                                             \
            body_;                                                                                               \
        }                                                                                                        \
    };
#define XFORM_BENCH_BATCH_OP_FD(name_, body_) XFORM_BENCH_BATCH_OP(name_, body_) XFORM_BENCH_BATCH_OP(name_##_d, body_)
XFORM_BENCH_BATCH_OP_FD(batch_transform_points_1k, B::transform_points(m, a, o, n))
XFORM_BENCH_BATCH_OP(batch_transform_points_16m, B::transform_points(m, a, o, n))
XFORM_BENCH_BATCH_OP(batch_transform_points_8m_d, B::transform_points(m, a, o, n))
// xform only: the same transforms written with batch_store::streaming (non-temporal stores).
XFORM_BENCH_BATCH_OP(batch_transform_points_stream_16m, B::transform_points_stream(m, a, o, n))
XFORM_BENCH_BATCH_OP(batch_transform_points_stream_8m_d, B::transform_points_stream(m, a, o, n))
XFORM_BENCH_BATCH_OP_FD(batch_transform_vectors_1k, B::transform_vectors(m, a, o, n))
XFORM_BENCH_BATCH_OP_FD(batch_transform_vec4s_1k, B::transform_vec4s(m, a, o, n))
// SoA: a holds x, y, z (n each, one after the other), o the three output streams likewise.
XFORM_BENCH_BATCH_OP_FD(batch_transform_points_soa_1k,
                        B::transform_points_soa(m, a, a + n, a + 2 * n, o, o + n, o + 2 * n, n))
XFORM_BENCH_BATCH_OP_FD(batch_rotate_vectors_1k, B::rotate_vectors(m, a, o, n))
XFORM_BENCH_BATCH_OP_FD(batch_rotate_vectors_qmul_1k, B::rotate_vectors_qmul(m, a, o, n))
XFORM_BENCH_BATCH_OP_FD(batch_to_mat3s_1k, B::to_mat3s(a, o, n))
XFORM_BENCH_BATCH_OP_FD(batch_to_quats_1k, B::to_quats(a, o, n))
XFORM_BENCH_BATCH_OP_FD(batch_multiply_1k, B::multiply(a, b, o, n))
XFORM_BENCH_BATCH_OP_FD(batch_multiply_fixed_1k, B::multiply_fixed(m, a, o, n))
XFORM_BENCH_BATCH_OP(batch_euler_to_mat3s_1k, B::euler_to_mat3s(a, o, n))
XFORM_BENCH_BATCH_OP(batch_euler_to_quats_1k, B::euler_to_quats(a, o, n))
XFORM_BENCH_BATCH_OP(batch_exp_quats_1k, B::exp_quats(a, o, n))
XFORM_BENCH_BATCH_OP(batch_exp_mat3s_1k, B::exp_mat3s(a, o, n))
XFORM_BENCH_BATCH_OP(batch_log_quats_1k, B::log_quats(a, o, n))
XFORM_BENCH_BATCH_OP(batch_log_mat3s_1k, B::log_mat3s(a, o, n))
XFORM_BENCH_BATCH_OP(batch_slerp_1k, B::slerps(a, b, m, o, n))
#undef XFORM_BENCH_BATCH_OP_FD
#undef XFORM_BENCH_BATCH_OP

/// The floors: a copy of n bytes, by memcpy, or by vector loads and ordinary stores.
struct batch_copy_16m {
    static constexpr const char* name = "batch_copy_16m";
    XFORM_BENCH_INLINE static void copy(const unsigned char* in, unsigned char* out, std::size_t bytes) noexcept {
        std::memcpy(out, in, bytes);
    }
};
struct batch_copy_rw_16m {
    static constexpr const char* name = "batch_copy_rw_16m";
    XFORM_BENCH_INLINE static void copy(const unsigned char* in, unsigned char* out, std::size_t bytes) noexcept {
        std::size_t i = 0;
#if defined(__AVX__)
        for (; i + 128 <= bytes; i += 128) {
            const __m256 r0 = _mm256_loadu_ps(reinterpret_cast<const float*>(in + i));
            const __m256 r1 = _mm256_loadu_ps(reinterpret_cast<const float*>(in + i + 32));
            const __m256 r2 = _mm256_loadu_ps(reinterpret_cast<const float*>(in + i + 64));
            const __m256 r3 = _mm256_loadu_ps(reinterpret_cast<const float*>(in + i + 96));
            _mm256_storeu_ps(reinterpret_cast<float*>(out + i), r0);
            _mm256_storeu_ps(reinterpret_cast<float*>(out + i + 32), r1);
            _mm256_storeu_ps(reinterpret_cast<float*>(out + i + 64), r2);
            _mm256_storeu_ps(reinterpret_cast<float*>(out + i + 96), r3);
        }
#elif defined(__SSE2__)
        for (; i + 64 <= bytes; i += 64) {
            const __m128 r0 = _mm_loadu_ps(reinterpret_cast<const float*>(in + i));
            const __m128 r1 = _mm_loadu_ps(reinterpret_cast<const float*>(in + i + 16));
            const __m128 r2 = _mm_loadu_ps(reinterpret_cast<const float*>(in + i + 32));
            const __m128 r3 = _mm_loadu_ps(reinterpret_cast<const float*>(in + i + 48));
            _mm_storeu_ps(reinterpret_cast<float*>(out + i), r0);
            _mm_storeu_ps(reinterpret_cast<float*>(out + i + 16), r1);
            _mm_storeu_ps(reinterpret_cast<float*>(out + i + 32), r2);
            _mm_storeu_ps(reinterpret_cast<float*>(out + i + 48), r3);
        }
#endif
        if (i < bytes) std::memcpy(out + i, in + i, bytes - i);
    }
};
} // namespace ops

/// The timed call: one batch of op Op (adapter B) over n elements. The fixed operand is taken by
/// value, as a local of this function (as a user's loop has it).
template <class Op, class B, class M, class A, class C, class O>
XFORM_BENCH_NOINLINE void batch_pass(M m, const A* a, const C* b, O* o, std::size_t n) noexcept {
    Op::template run<B>(m, a, b, o, n);
}
/// The timed call of a floor op.
template <class Op>
XFORM_BENCH_NOINLINE void batch_copy_pass(const unsigned char* in, unsigned char* out, std::size_t bytes) noexcept {
    Op::copy(in, out, bytes);
}

namespace {

constexpr std::size_t kLarge = std::size_t{1} << 24;  // 16M: the float large op and the floors
/// Timed passes per repetition of the large ops (fixed, whatever --benchmark_min_time says):
/// 20 to 100 ms a pass on the development machine.
constexpr std::int64_t kLargePasses = 10;

template <class Pod, class B>
auto convert(const Pod& p) {
    if constexpr (std::is_same_v<Pod, no_arg>) return no_arg{};
    else return B::from(p);
}
/// A generator of no operand.
inline no_arg gen_none(rng&) noexcept { return {}; }
/// An interpolation parameter uniform in (0, 1).
inline par gen_param(rng& r) noexcept { return {f(r.uniform(0, 1))}; }

inline void check_item(checksum& c, const v3& v) { check_add(c, v); }
inline void check_item(checksum& c, const v4& v) { check_add(c, v); }
inline void check_item(checksum& c, const m3& v) { check_add(c, v); }
inline void check_item(checksum& c, const m4& v) { check_add(c, v); }
/// Quaternions as rotations: conversions may return q or -q.
inline void check_item(checksum& c, const q4& q) { check_add(c, rotq4{q}); }

template <class B, class O>
checksum check_batch(const O* o, std::size_t n) {
    checksum c;
    for (std::size_t i = 0; i < n; ++i) check_item(c, B::pod(o[i]));
    return c;
}

/// The ops of 1024 elements in the harness's scheme: M one per block (or no_arg), A the inputs,
/// C a second input array (or no_arg), O the outputs.
template <class Op, class T, class GM, class GA, class GC, class GO>
void run_batch_1k(benchmark::State& st, const char* stream, GM gm, GA ga, GC gc, GO) {
    using B = impl::batch<T>;
    using PM = decltype(gm(std::declval<rng&>()));
    using PA = decltype(ga(std::declval<rng&>()));
    using PC = decltype(gc(std::declval<rng&>()));
    using M = decltype(convert<PM, B>(std::declval<const PM&>()));
    using A = decltype(convert<PA, B>(std::declval<const PA&>()));
    using C = decltype(convert<PC, B>(std::declval<const PC&>()));
    using O = typename GO::type;
    const std::size_t nb = pool_blocks(), n = nb * kBlock;
    auto cv = [](const auto& p) { return convert<std::decay_t<decltype(p)>, B>(p); };
    static const auto pool = [&] {
        rng r = rng_for(stream);
        auto m = generate<PM>(r, nb, gm, cv);
        auto a = generate<PA>(r, n, ga, cv);
        auto c = generate<PC>(r, std::is_same_v<PC, no_arg> ? 0 : n, gc, cv);
        std::vector<O> o(n);
        poison(o.data(), n);
        for (std::size_t k = 0; k < nb; ++k)
            batch_pass<Op, B>(m[k], a.data() + k * kBlock, c.empty() ? nullptr : c.data() + k * kBlock,
                              o.data() + k * kBlock, opaque(kBlock));
        return std::make_tuple(std::move(m), std::move(a), std::move(c), check_batch<B>(o.data(), n));
    }();
    const auto& m = std::get<0>(pool);
    const auto& a = std::get<1>(pool);
    const auto& c = std::get<2>(pool);
    const checksum& all = std::get<3>(pool);
    M wm = m[0];
    work_vector<A> wa(a.begin(), a.begin() + kBlock);
    work_vector<C> wc(c.empty() ? 0 : kBlock);
    work_vector<O> wo(kBlock);
    const pass_stats passes = timed_passes(
        st, nb,
        [&](std::size_t k) {
            wm = m[k];
            std::memcpy(static_cast<void*>(wa.data()), a.data() + k * kBlock, kBlock * sizeof(A));
            if (!c.empty()) std::memcpy(static_cast<void*>(wc.data()), c.data() + k * kBlock, kBlock * sizeof(C));
            poison(wo.data(), kBlock);
        },
        [&] { batch_pass<Op, B>(wm, wa.data(), c.empty() ? nullptr : wc.data(), wo.data(), opaque(kBlock)); });
    finish(st, passes, check_batch<B>(wo.data(), kBlock), all);
}

/// transform_points_soa over 1024 points: the harness's scheme with the points as three streams
/// (each block of the pool: x of its 1024 points, then y, then z; outputs likewise).
template <class Op, class T>
void run_batch_soa_1k(benchmark::State& st, const char* stream) {
    using B = impl::batch<T>;
    using M = typename B::Mat4;
    const std::size_t nb = pool_blocks(), n = nb * kBlock;
    auto check_soa = [](const T* o, std::size_t blocks) {
        checksum c;
        for (std::size_t k = 0; k < blocks; ++k) {
            const T* ob = o + 3 * k * kBlock;
            for (std::size_t i = 0; i < kBlock; ++i) {
                const v3 p{f(ob[i]), f(ob[kBlock + i]), f(ob[2 * kBlock + i])};
                check_add(c, p);
            }
        }
        return c;
    };
    static const auto pool = [&] {
        rng r = rng_for(stream);
        std::vector<M> m;
        for (std::size_t k = 0; k < nb; ++k) m.push_back(B::from(gen_affine_mat4(r)));
        std::vector<T> a(3 * n);
        for (std::size_t k = 0; k < nb; ++k)
            for (std::size_t i = 0; i < kBlock; ++i) {
                const v3 p = gen_vec3(r);
                T* ab = a.data() + 3 * k * kBlock;
                ab[i] = p.x, ab[kBlock + i] = p.y, ab[2 * kBlock + i] = p.z;
            }
        std::vector<T> o(3 * n);
        poison(o.data(), o.size());
        for (std::size_t k = 0; k < nb; ++k)
            batch_pass<Op, B>(m[k], a.data() + 3 * k * kBlock, static_cast<const no_arg*>(nullptr),
                              o.data() + 3 * k * kBlock, opaque(kBlock));
        return std::make_tuple(std::move(m), std::move(a), check_soa(o.data(), nb));
    }();
    const auto& m = std::get<0>(pool);
    const auto& a = std::get<1>(pool);
    const checksum& all = std::get<2>(pool);
    M wm = m[0];
    work_vector<T> wa(a.begin(), a.begin() + 3 * kBlock);
    work_vector<T> wo(3 * kBlock);
    const pass_stats passes = timed_passes(
        st, nb,
        [&](std::size_t k) {
            wm = m[k];
            std::memcpy(wa.data(), a.data() + 3 * k * kBlock, 3 * kBlock * sizeof(T));
            poison(wo.data(), wo.size());
        },
        [&] { batch_pass<Op, B>(wm, wa.data(), static_cast<const no_arg*>(nullptr), wo.data(), opaque(kBlock)); });
    finish(st, passes, check_soa(wo.data(), 1), all);
}

// ---- the large ops ------------------------------------------------------------------------------

/// The fixture of the large op being run, kept across its repetitions and released when another
/// large op starts: only one lives at a time (up to 512 MiB).
void (*&release_large())() {
    static void (*release)() = nullptr;
    return release;
}

template <class A, class O>
struct large_fixture {
    std::string op;
    std::vector<A, cache_aligned_allocator<A>> in;
    std::vector<O, cache_aligned_allocator<O>> out;
    checksum reference;
};

/// One large fixture per (Op, types): made on the op's first call, released by the next op's.
template <class Op, class A, class O, class Make>
large_fixture<A, O>& large_for(Make make) {
    static std::unique_ptr<large_fixture<A, O>> fx;
    if (fx && fx->op == Op::name) return *fx;
    if (release_large()) release_large()();
    release_large() = [] { fx.reset(); };
    fx = std::make_unique<large_fixture<A, O>>();
    fx->op = Op::name;
    make(*fx);
    return *fx;
}

inline void set_large_counters(benchmark::State& st, const pass_stats& ps, std::size_t n, std::size_t bytes_per_item,
                               const checksum& reference) {
    const double items = static_cast<double>(ps.passes) * static_cast<double>(n);
    st.SetItemsProcessed(static_cast<std::int64_t>(ps.passes * n));
    st.SetBytesProcessed(static_cast<std::int64_t>(ps.passes * n * bytes_per_item));
    st.counters["per_item"] = benchmark::Counter(items, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    st.counters["checksum"] = benchmark::Counter(reference.sum);
    st.counters["chk_scale"] = benchmark::Counter(reference.scale);
    st.counters["interrupted"] = benchmark::Counter(
        ps.passes ? static_cast<double>(ps.interrupted) / static_cast<double>(ps.passes) : 0.0);
    st.counters["elements"] = benchmark::Counter(static_cast<double>(n));
}

/// transform_points over n points (far beyond the caches): one affine matrix, inputs in
/// (-1, 1)^3 from the op's stream; each pass reads the input cold and writes the poisoned output.
template <class Op, class T>
void run_batch_large(benchmark::State& st, const char* stream, std::size_t n) {
    using B = impl::batch<T>;
    using M = typename B::Mat4;
    using V = typename B::Vec3;
    static M m = B::from(m4{});
    auto& fx = large_for<Op, V, V>([&](large_fixture<V, V>& x) {
        rng r = rng_for(stream);
        m = B::from(gen_affine_mat4(r));
        x.in.resize(n);
        for (std::size_t i = 0; i < n; ++i) x.in[i] = B::from(gen_vec3(r));
        x.out.resize(n);
        poison(x.out.data(), n);
        batch_pass<Op, B>(m, x.in.data(), static_cast<const no_arg*>(nullptr), x.out.data(), opaque(n));
        x.reference = check_batch<B>(x.out.data(), n);
    });
    const pass_stats ps = timed_passes(
        st, 1, [&](std::size_t) { poison(fx.out.data(), n); },
        [&] { batch_pass<Op, B>(m, fx.in.data(), static_cast<const no_arg*>(nullptr), fx.out.data(), opaque(n)); });
    set_large_counters(st, ps, n, 2 * sizeof(V), fx.reference);
    if (!fx.reference.finite) {
        st.SkipWithError("reference outputs not finite (NaN/inf computed)");
    } else if (ps.passes > 0) {
        const checksum last = check_batch<B>(fx.out.data(), n);
        if (!last.finite) st.SkipWithError("timed outputs not finite: poison left unwritten, or NaN/inf computed");
        else if (last.sum != fx.reference.sum || last.scale != fx.reference.scale)
            st.SkipWithError("timed outputs differ from the reference pass");
    }
}

/// A floor op: the bytes of batch_transform_points_16m's input (16M x 3 floats, its stream)
/// copied into an output of the same size.
template <class Op>
void run_batch_copy(benchmark::State& st, std::size_t n) {
    const std::size_t bytes = n * sizeof(v3);
    auto& fx = large_for<Op, unsigned char, unsigned char>([&](large_fixture<unsigned char, unsigned char>& x) {
        rng r = rng_for("batch_transform_points_16m");
        (void)gen_affine_mat4(r);
        x.in.resize(bytes);
        for (std::size_t i = 0; i < n; ++i) {
            const v3 p = gen_vec3(r);
            std::memcpy(x.in.data() + i * sizeof(v3), &p, sizeof p);
        }
        x.out.resize(bytes);
        checksum c;
        for (std::size_t i = 0; i < n; ++i) {
            v3 p;
            std::memcpy(&p, x.in.data() + i * sizeof(v3), sizeof p);
            check_add(c, p);
        }
        x.reference = c;
    });
    const pass_stats ps = timed_passes(
        st, 1, [&](std::size_t) { poison(fx.out.data(), bytes); },
        [&] { batch_copy_pass<Op>(fx.in.data(), fx.out.data(), opaque(bytes)); });
    set_large_counters(st, ps, n, 2 * sizeof(v3), fx.reference);
    if (ps.passes > 0 && std::memcmp(fx.in.data(), fx.out.data(), bytes) != 0)
        st.SkipWithError("the copy differs from its source");
}

template <class T>
struct out_of {
    using type = T;
};

/// Registers `op/impl` (float) and `op_d/impl` (double) over the inputs of the float op's stream.
template <class OpF, class OpD, class GM, class GA, class GC, class OutF, class OutD>
void add_batch_fd(GM gm, GA ga, GC gc, OutF of, OutD od) {
    const char* const name = impl::kName;
    add(OpF::name, name, [=](benchmark::State& st) { run_batch_1k<OpF, float>(st, OpF::name, gm, ga, gc, of); });
    add(OpD::name, name, [=](benchmark::State& st) { run_batch_1k<OpD, double>(st, OpF::name, gm, ga, gc, od); });
}

} // namespace

void register_batch() {
    using BF = impl::batch<float>;
    using BD = impl::batch<double>;
    const char* const name = impl::kName;
    // One affine matrix per block of 1024 points in (-1, 1)^3.
    add_batch_fd<ops::batch_transform_points_1k, ops::batch_transform_points_1k_d>(
        gen_affine_mat4, gen_vec3, gen_none, out_of<BF::Vec3>{}, out_of<BD::Vec3>{});
    // 16M float points (192 MiB in, 192 MiB out for xform), 8M double points (the same bytes).
    add(ops::batch_transform_points_16m::name, name, [](benchmark::State& st) {
        run_batch_large<ops::batch_transform_points_16m, float>(st, "batch_transform_points_16m", kLarge);
    })->Iterations(fixed_passes(kLargePasses));
    add(ops::batch_transform_points_8m_d::name, name, [](benchmark::State& st) {
        run_batch_large<ops::batch_transform_points_8m_d, double>(st, "batch_transform_points_16m", kLarge / 2);
    })->Iterations(fixed_passes(kLargePasses));
    // The floors (xform only: the same code in every binary).
#if defined(XFORM_BENCH_IMPL_XFORM)
    add_xform_only(ops::batch_copy_16m::name, name, [](benchmark::State& st) {
        run_batch_copy<ops::batch_copy_16m>(st, kLarge);
    })->Iterations(fixed_passes(kLargePasses));
    add_xform_only(ops::batch_copy_rw_16m::name, name, [](benchmark::State& st) {
        run_batch_copy<ops::batch_copy_rw_16m>(st, kLarge);
    })->Iterations(fixed_passes(kLargePasses));
    // The inputs of batch_transform_points_16m / _8m_d (their stream), the outputs written with
    // non-temporal stores.
    add_xform_only(ops::batch_transform_points_stream_16m::name, name, [](benchmark::State& st) {
        run_batch_large<ops::batch_transform_points_stream_16m, float>(st, "batch_transform_points_16m", kLarge);
    })->Iterations(fixed_passes(kLargePasses));
    add_xform_only(ops::batch_transform_points_stream_8m_d::name, name, [](benchmark::State& st) {
        run_batch_large<ops::batch_transform_points_stream_8m_d, double>(st, "batch_transform_points_16m", kLarge / 2);
    })->Iterations(fixed_passes(kLargePasses));
#endif
    add_batch_fd<ops::batch_transform_vectors_1k, ops::batch_transform_vectors_1k_d>(
        gen_affine_mat4, gen_vec3, gen_none, out_of<BF::Vec3>{}, out_of<BD::Vec3>{});
    // One rigid matrix per block of 1024 vectors in (-1, 1)^4 (as mat4_mul_vec4).
    add_batch_fd<ops::batch_transform_vec4s_1k, ops::batch_transform_vec4s_1k_d>(
        gen_rigid_mat4, gen_vec4, gen_none, out_of<BF::Vec4>{}, out_of<BD::Vec4>{});
    add(ops::batch_transform_points_soa_1k::name, name, [](benchmark::State& st) {
        run_batch_soa_1k<ops::batch_transform_points_soa_1k, float>(st, "batch_transform_points_soa_1k");
    });
    add(ops::batch_transform_points_soa_1k_d::name, name, [](benchmark::State& st) {
        run_batch_soa_1k<ops::batch_transform_points_soa_1k_d, double>(st, "batch_transform_points_soa_1k");
    });
    // One uniform unit quaternion per block of 1024 vectors in (-1, 1)^3.
    add_batch_fd<ops::batch_rotate_vectors_1k, ops::batch_rotate_vectors_1k_d>(
        gen_unit_quat, gen_vec3, gen_none, out_of<BF::Vec3>{}, out_of<BD::Vec3>{});
    add_batch_fd<ops::batch_rotate_vectors_qmul_1k, ops::batch_rotate_vectors_qmul_1k_d>(
        gen_unit_quat, gen_vec3, gen_none, out_of<BF::Vec3>{}, out_of<BD::Vec3>{});
    // Uniform unit quaternions; rotation matrices from uniform quaternions (in double).
    add_batch_fd<ops::batch_to_mat3s_1k, ops::batch_to_mat3s_1k_d>(gen_none, gen_unit_quat, gen_none,
                                                                   out_of<BF::Mat3>{}, out_of<BD::Mat3>{});
    add_batch_fd<ops::batch_to_quats_1k, ops::batch_to_quats_1k_d>(gen_none, gen_rotation_mat3, gen_none,
                                                                   out_of<BF::Quat>{}, out_of<BD::Quat>{});
    // Rigid transforms (as mat4_mul): a[i] * b[i], and one a per block times 1024 b.
    add_batch_fd<ops::batch_multiply_1k, ops::batch_multiply_1k_d>(gen_none, gen_rigid_mat4, gen_rigid_mat4,
                                                                   out_of<BF::Mat4>{}, out_of<BD::Mat4>{});
    add_batch_fd<ops::batch_multiply_fixed_1k, ops::batch_multiply_fixed_1k_d>(
        gen_rigid_mat4, gen_rigid_mat4, gen_none, out_of<BF::Mat4>{}, out_of<BD::Mat4>{});
    // Tait-Bryan angles as euler_to_mat3 / euler_to_quat (bench_euler.cpp); rotation vectors as
    // rotvec_to_quat (uniform direction, angle uniform in (0, pi)). Float only.
    add(ops::batch_euler_to_mat3s_1k::name, name, [](benchmark::State& st) {
        run_batch_1k<ops::batch_euler_to_mat3s_1k, float>(st, ops::batch_euler_to_mat3s_1k::name, gen_none, gen_tait_bryan,
                                                          gen_none, out_of<BF::Mat3>{});
    });
    add(ops::batch_euler_to_quats_1k::name, name, [](benchmark::State& st) {
        run_batch_1k<ops::batch_euler_to_quats_1k, float>(st, ops::batch_euler_to_quats_1k::name, gen_none, gen_tait_bryan,
                                                          gen_none, out_of<BF::Quat>{});
    });
    add(ops::batch_exp_quats_1k::name, name, [](benchmark::State& st) {
        run_batch_1k<ops::batch_exp_quats_1k, float>(st, ops::batch_exp_quats_1k::name, gen_none, gen_rotvec, gen_none,
                                                     out_of<BF::Quat>{});
    });
    add(ops::batch_exp_mat3s_1k::name, name, [](benchmark::State& st) {
        run_batch_1k<ops::batch_exp_mat3s_1k, float>(st, ops::batch_exp_mat3s_1k::name, gen_none, gen_rotvec, gen_none,
                                                     out_of<BF::Mat3>{});
    });
    // The log: unit quaternions with w >= 0 (GLM's angle is wrong for w < -cos(1/2), as
    // quat_to_rotvec), rotation matrices as to_quats (all four pivots; quat_cast's w >= 0).
    add(ops::batch_log_quats_1k::name, name, [](benchmark::State& st) {
        run_batch_1k<ops::batch_log_quats_1k, float>(st, ops::batch_log_quats_1k::name, gen_none, gen_canonical_quat, gen_none,
                                                     out_of<BF::Vec3>{});
    });
    add(ops::batch_log_mat3s_1k::name, name, [](benchmark::State& st) {
        run_batch_1k<ops::batch_log_mat3s_1k, float>(st, ops::batch_log_mat3s_1k::name, gen_none, gen_rotation_mat3, gen_none,
                                                     out_of<BF::Vec3>{});
    });
    // slerp of independent uniform unit quaternion pairs (either sign of the dot: both libraries
    // take the short path), one parameter uniform in (0, 1) per block of 1024 pairs.
    add(ops::batch_slerp_1k::name, name, [](benchmark::State& st) {
        run_batch_1k<ops::batch_slerp_1k, float>(st, ops::batch_slerp_1k::name, gen_param, gen_unit_quat, gen_unit_quat,
                                                 out_of<BF::Quat>{});
    });
}

} // namespace bench
