// xform benchmarks: the harness every benchmark binary shares.
//
// Three binaries (bench_xform, bench_glm, bench_glm_simd) are compiled from the same sources
// with the same compiler and flags; only the adapter in bench/impl/ differs (chosen by
// XFORM_BENCH_IMPL_*). So the inputs, the timed loops and the checks are identical:
//
//  * Inputs are generated here, in double from one seeded generator (splitmix64, seed kSeed,
//    one stream per op), rounded to float plain structs, then converted to each library's types.
//  * Each op has a pool of pool_blocks() (default 64) blocks of kBlock = 1024 items: 65536
//    inputs. Before each pass of the timed loop the next block is copied (untimed) into a
//    working buffer (64-byte aligned, as are the outputs: see cache_aligned_allocator), so the
//    timed code always reads cache-hot inputs but never sees the same
//    1024 items twice within 64 passes. The branch predictor cannot learn them: measured here, a
//    pool of ~7000 items that repeats is still learned (xform's mat3 -> quat: 6.8 ns per item
//    instead of 23), and the times level off from ~50000 items on.
//  * Each pass is timed by the steady clock (manual time, less the clock's own overhead), so
//    the copies stay out of the measurement; reported times are CPU-independent wall time of
//    the timed code.
//  * Outputs are poisoned (all bits set, a NaN) before each pass and checked after timing: every
//    output of the last pass must have been written and be finite, or the benchmark reports an
//    error. The checksum (and its scale) of the op over its whole pool is reported as counters,
//    so scripts/bench_table.py can compare the implementations.
//  * The timed loop of each op is one noinline (and, for GCC, noclone) function, so the code
//    generated for it depends only on the op and the compiler, not on the surrounding harness.
//  * Throughput: out[i] = f(a[i], b[i]) over independent items. Latency: acc = f(acc, a[i]), a
//    dependent chain. Both report the time per item (counters per_item and items_per_second).
#ifndef XFORM_BENCH_COMMON_HPP
#define XFORM_BENCH_COMMON_HPP

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#if defined(__AVX__)
#include <immintrin.h>
#endif

// The adapters (impl/) and the op function objects are always inlined, so that the timed loop
// calls the library's function directly, as user code would: without this, GCC 12 sees the
// library call inside the one-line adapter as "cold" and may keep it out of line.
#if defined(__GNUC__) || defined(__clang__)
#define XFORM_BENCH_INLINE inline __attribute__((always_inline))
#else
#define XFORM_BENCH_INLINE inline
#endif

#if defined(__clang__)
#define XFORM_BENCH_NOINLINE __attribute__((noinline))
#elif defined(__GNUC__)
#define XFORM_BENCH_NOINLINE __attribute__((noinline, noclone))
#else
#define XFORM_BENCH_NOINLINE
#endif

namespace bench {

/// The master seed; every op derives its own stream from it and the op's name.
inline constexpr std::uint64_t kSeed = 20240601u;
/// Items per pass of the timed loop.
inline constexpr std::size_t kBlock = 1024;

// ---- plain data: what the generators produce and what the checks read ----------------------

struct v3 { float x, y, z; };
struct v4 { float x, y, z, w; };
struct q4 { float x, y, z, w; };        // x, y, z, w (vector part, then scalar)
struct m3 { float c[3][3]; };           // c[column][row]
struct m4 { float c[4][4]; };           // c[column][row]
struct rv3 { float x, y, z; };          // a rotation vector: axis * angle (radians)
struct ang { float a; };                // an angle (radians)
struct e3 { float a, b, c; };           // Euler angles (first, second, third) in sequence order
struct par { float t; };                // an interpolation parameter
/// A rotation matrix handed to each library's Euler extraction in the type that function takes:
/// xform's euler_from_mat3 a mat3, GLM's extractEulerAngle* a mat4 (the rotation, with last row
/// and column (0, 0, 0, 1)). The same values either way.
struct rot3 { m3 m; };
/// A twist (an element of se(3)): linear part rho first, then angular part phi (a rotation vector).
struct tw6 { v3 rho, phi; };
/// A rigid transform: a unit quaternion and a translation (x -> R x + t).
struct rt7 { q4 q; v3 t; };
/// A result and a 3x3 Jacobian with it: a quaternion (exp with its Jacobian), a vector (log with
/// its inverse Jacobian).
struct q4m3 { q4 q; m3 m; };
struct v3m3 { v3 v; m3 m; };

// ---- generator ------------------------------------------------------------------------------

/// splitmix64: tiny, fast, and the same everywhere (no std distribution, whose results are
/// implementation-defined).
struct rng {
    std::uint64_t s;
    std::uint64_t next() noexcept {
        std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    /// Uniform in the open interval (lo, hi).
    double uniform(double lo, double hi) noexcept {
        const double u = (static_cast<double>(next() >> 11) + 0.5) * 0x1p-53;
        return lo + (hi - lo) * u;
    }
};

/// The generator for one op: the master seed mixed with the op name (FNV-1a).
inline rng rng_for(const char* op) noexcept {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const char* p = op; *p; ++p) h = (h ^ static_cast<unsigned char>(*p)) * 0x100000001b3ull;
    return rng{h ^ (kSeed * 0x9e3779b97f4a7c15ull)};
}

struct dq { double x, y, z, w; };

/// Uniformly distributed unit quaternion (rejection in the 4-ball), with w >= 0 if canonical.
inline dq gen_unit_quat_d(rng& r, bool canonical) noexcept {
    for (;;) {
        const double x = r.uniform(-1, 1), y = r.uniform(-1, 1), z = r.uniform(-1, 1), w = r.uniform(-1, 1);
        const double n2 = x * x + y * y + z * z + w * w;
        if (n2 > 1 || n2 < 1e-4) continue;
        const double s = (canonical && w < 0 ? -1.0 : 1.0) / std::sqrt(n2);
        return {x * s, y * s, z * s, w * s};
    }
}
inline float f(double d) noexcept { return static_cast<float>(d); }

inline q4 gen_unit_quat(rng& r) noexcept {
    const dq q = gen_unit_quat_d(r, false);
    return {f(q.x), f(q.y), f(q.z), f(q.w)};
}
/// Unit quaternion with w >= 0 (the form every library returns from its own conversions).
inline q4 gen_canonical_quat(rng& r) noexcept {
    const dq q = gen_unit_quat_d(r, true);
    return {f(q.x), f(q.y), f(q.z), f(q.w)};
}
/// A non-unit quaternion: a random direction with norm in (0.5, 2).
inline q4 gen_nonunit_quat(rng& r) noexcept {
    const dq q = gen_unit_quat_d(r, false);
    const double s = r.uniform(0.5, 2.0);
    return {f(q.x * s), f(q.y * s), f(q.z * s), f(q.w * s)};
}
inline v3 gen_vec3(rng& r) noexcept { return {f(r.uniform(-1, 1)), f(r.uniform(-1, 1)), f(r.uniform(-1, 1))}; }
inline v4 gen_vec4(rng& r) noexcept {
    return {f(r.uniform(-1, 1)), f(r.uniform(-1, 1)), f(r.uniform(-1, 1)), f(r.uniform(-1, 1))};
}

/// Rotation matrix of a unit quaternion, in double (column-major: R[c][r]).
inline void rotation_matrix_d(const dq& q, double R[3][3]) noexcept {
    const double n2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
    const double s = n2 > 0 ? 2.0 / n2 : 0.0;
    const double xx = q.x * q.x * s, yy = q.y * q.y * s, zz = q.z * q.z * s;
    const double xy = q.x * q.y * s, xz = q.x * q.z * s, yz = q.y * q.z * s;
    const double wx = q.w * q.x * s, wy = q.w * q.y * s, wz = q.w * q.z * s;
    R[0][0] = 1 - yy - zz; R[0][1] = xy + wz;     R[0][2] = xz - wy;
    R[1][0] = xy - wz;     R[1][1] = 1 - xx - zz; R[1][2] = yz + wx;
    R[2][0] = xz + wy;     R[2][1] = yz - wx;     R[2][2] = 1 - xx - yy;
}

/// A random rotation matrix (from a uniform unit quaternion, computed in double).
inline m3 gen_rotation_mat3(rng& r) noexcept {
    double R[3][3];
    rotation_matrix_d(gen_unit_quat_d(r, false), R);
    m3 m{};
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) m.c[c][k] = f(R[c][k]);
    return m;
}
/// A random rigid transform: rotation, translation in (-1, 1)^3, last row (0, 0, 0, 1). Products
/// of these stay bounded, so a dependent chain of 1024 of them stays finite.
inline m4 gen_rigid_mat4(rng& r) noexcept {
    double R[3][3];
    rotation_matrix_d(gen_unit_quat_d(r, false), R);
    m4 m{};
    for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < 3; ++k) m.c[c][k] = f(R[c][k]);
        m.c[c][3] = 0.0f;
    }
    for (int k = 0; k < 3; ++k) m.c[3][k] = f(r.uniform(-1, 1));
    m.c[3][3] = 1.0f;
    return m;
}
/// A random affine transform [L t; 0 1] with L = R * diag(s) * U: R a uniform rotation, s in
/// (0.5, 2)^3, U unit upper triangular with shear factors in (-0.5, 0.5) (so L is any
/// orientation-preserving linear map of bounded condition), t in (-1, 1)^3. Computed in double.
inline m4 gen_affine_mat4(rng& r) noexcept {
    double R[3][3];
    rotation_matrix_d(gen_unit_quat_d(r, false), R);
    const double s[3] = {r.uniform(0.5, 2.0), r.uniform(0.5, 2.0), r.uniform(0.5, 2.0)};
    double U[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // U[c][r]
    U[1][0] = r.uniform(-0.5, 0.5);
    U[2][0] = r.uniform(-0.5, 0.5);
    U[2][1] = r.uniform(-0.5, 0.5);
    m4 m{};
    for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < 3; ++k) {
            double v = 0;  // (R diag(s) U)[k][c] = sum_j R[k][j] s_j U[j][c]
            for (int j = 0; j < 3; ++j) v += R[j][k] * s[j] * U[c][j];
            m.c[c][k] = f(v);
        }
        m.c[c][3] = 0.0f;
    }
    for (int k = 0; k < 3; ++k) m.c[3][k] = f(r.uniform(-1, 1));
    m.c[3][3] = 1.0f;
    return m;
}
/// A random general (dense, projective) 4x4: entries uniform in (-1, 1), rejected unless
/// |det| >= 0.1 times the product of the column norms (Hadamard ratio; about 70% pass), so the
/// inverse is well conditioned and the implementations' results agree to rounding.
inline m4 gen_general_mat4(rng& r) noexcept {
    for (;;) {
        double a[4][4];
        for (auto& col : a)
            for (double& v : col) v = r.uniform(-1, 1);
        // determinant by Gaussian elimination with partial pivoting (on a copy)
        double g[4][4];
        std::memcpy(g, a, sizeof g);
        double det = 1;
        for (int k = 0; k < 4; ++k) {
            int p = k;
            for (int i = k + 1; i < 4; ++i)
                if (std::fabs(g[i][k]) > std::fabs(g[p][k])) p = i;
            if (p != k) {
                for (int j = 0; j < 4; ++j) std::swap(g[k][j], g[p][j]);
                det = -det;
            }
            det *= g[k][k];
            if (g[k][k] == 0) break;
            for (int i = k + 1; i < 4; ++i) {
                const double fct = g[i][k] / g[k][k];
                for (int j = k; j < 4; ++j) g[i][j] -= fct * g[k][j];
            }
        }
        double norms = 1;
        for (const auto& col : a) norms *= std::sqrt(col[0] * col[0] + col[1] * col[1] + col[2] * col[2] + col[3] * col[3]);
        if (!(std::fabs(det) >= 0.1 * norms)) continue;
        m4 m{};
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k) m.c[c][k] = f(a[c][k]);
        return m;
    }
}
/// An angle uniform in (-pi, pi).
inline ang gen_angle(rng& r) noexcept { return {f(r.uniform(-3.141592653589793, 3.141592653589793))}; }
/// Tait-Bryan angles in their canonical ranges: first and third uniform in (-pi, pi), middle
/// uniform in (-pi/2, pi/2).
inline e3 gen_tait_bryan(rng& r) noexcept {
    const double pi = 3.141592653589793;
    const double a = r.uniform(-pi, pi), b = r.uniform(-pi / 2, pi / 2), c = r.uniform(-pi, pi);
    return {f(a), f(b), f(c)};
}
/// A random rotation matrix (as gen_rotation_mat3) for the Euler extractions.
inline rot3 gen_rotation_for_euler(rng& r) noexcept { return {gen_rotation_mat3(r)}; }
/// A random rotation vector: uniform direction, angle uniform in (0, pi).
inline v3 gen_rotvec(rng& r) noexcept {
    for (;;) {
        const double x = r.uniform(-1, 1), y = r.uniform(-1, 1), z = r.uniform(-1, 1);
        const double n2 = x * x + y * y + z * z;
        if (n2 > 1 || n2 < 1e-4) continue;
        const double s = r.uniform(0, 3.141592653589793) / std::sqrt(n2);
        return {f(x * s), f(y * s), f(z * s)};
    }
}

/// A pure quaternion (v, 0), v a rotation vector as gen_rotvec (|v| in (0, pi)): where the
/// quaternion exponential of GLM, which ignores w, is the exponential.
inline q4 gen_pure_quat(rng& r) noexcept {
    const v3 v = gen_rotvec(r);
    return {v.x, v.y, v.z, 0.0f};
}
/// A non-unit quaternion with w >= 0: a random direction with norm in (0.5, 2).
inline q4 gen_nonunit_canonical_quat(rng& r) noexcept {
    const dq q = gen_unit_quat_d(r, true);
    const double s = r.uniform(0.5, 2.0);
    return {f(q.x * s), f(q.y * s), f(q.z * s), f(q.w * s)};
}
/// A twist: rho in (-1, 1)^3, phi a rotation vector as gen_rotvec.
inline tw6 gen_twist(rng& r) noexcept {
    const v3 rho = gen_vec3(r);
    return {rho, gen_rotvec(r)};
}
/// A rigid transform: a uniform unit quaternion (w of either sign), translation in (-1, 1)^3.
inline rt7 gen_rigid(rng& r) noexcept {
    const q4 q = gen_unit_quat(r);
    return {q, gen_vec3(r)};
}

// ---- checks ---------------------------------------------------------------------------------

/// A checksum of outputs: sum of (k + 1) * component k over every item (in double), and the
/// same sum of absolute values (its scale, for a relative comparison between implementations).
/// Quaternion results of conversions are compared as rotations (sign-free): through their
/// rotation matrix; rotation vectors likewise (so r and r - 2 pi r/|r| agree), and Euler angles
/// (so two triples of one rotation agree).
struct checksum {
    double sum = 0, scale = 0;
    bool finite = true;
    void add(const float* p, int n) noexcept {
        for (int k = 0; k < n; ++k) {
            if (!std::isfinite(p[k])) finite = false;
            sum += (k + 1) * static_cast<double>(p[k]);
            scale += (k + 1) * std::fabs(static_cast<double>(p[k]));
        }
    }
    void add_d(const double* p, int n) noexcept {
        for (int k = 0; k < n; ++k) {
            if (!std::isfinite(p[k])) finite = false;
            sum += (k + 1) * p[k];
            scale += (k + 1) * std::fabs(p[k]);
        }
    }
};

inline void check_add(checksum& c, const v3& v) noexcept { c.add(&v.x, 3); }
inline void check_add(checksum& c, const v4& v) noexcept { c.add(&v.x, 4); }
inline void check_add(checksum& c, const m3& m) noexcept { c.add(&m.c[0][0], 9); }
inline void check_add(checksum& c, const m4& m) noexcept { c.add(&m.c[0][0], 16); }
/// Quaternions: the raw components (products and normalizations are sign-deterministic).
inline void check_add(checksum& c, const q4& q) noexcept { c.add(&q.x, 4); }
inline void check_add(checksum& c, const tw6& t) noexcept {
    c.add(&t.rho.x, 3);
    c.add(&t.phi.x, 3);
}
inline void check_add(checksum& c, const rt7& t) noexcept {
    c.add(&t.q.x, 4);
    c.add(&t.t.x, 3);
}
inline void check_add(checksum& c, const q4m3& r) noexcept {
    c.add(&r.q.x, 4);
    c.add(&r.m.c[0][0], 9);
}
inline void check_add(checksum& c, const v3m3& r) noexcept {
    c.add(&r.v.x, 3);
    c.add(&r.m.c[0][0], 9);
}

/// A quaternion compared as a rotation (conversions may return q or -q).
struct rotq4 { q4 q; };
inline void check_add(checksum& c, const rotq4& r) noexcept {
    const float comps[4] = {r.q.x, r.q.y, r.q.z, r.q.w};
    bool ok = true;
    for (float v : comps) ok = ok && std::isfinite(v);
    if (!ok) {
        c.finite = false;
        return;
    }
    double R[3][3];
    rotation_matrix_d({static_cast<double>(r.q.x), static_cast<double>(r.q.y), static_cast<double>(r.q.z),
                       static_cast<double>(r.q.w)},
                      R);
    c.add_d(&R[0][0], 9);
}
/// A rotation vector compared as a rotation (Rodrigues, in double).
inline void check_add(checksum& c, const rv3& r) noexcept {
    if (!(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z))) {
        c.finite = false;
        return;
    }
    const double x = static_cast<double>(r.x), y = static_cast<double>(r.y), z = static_cast<double>(r.z);
    const double t = std::sqrt(x * x + y * y + z * z);
    const double h = 0.5 * t;
    const double s = t > 0 ? std::sin(h) / t : 0.5;
    double R[3][3];
    rotation_matrix_d({x * s, y * s, z * s, std::cos(h)}, R);
    c.add_d(&R[0][0], 9);
}

/// Euler angles compared as the rotation they stand for (in double), intrinsic x-y-z
/// Rx(a) Ry(b) Rz(c) or extrinsic x-y-z Rz(c) Ry(b) Rx(a): two triples of the same rotation agree
/// (a first or third angle of pi against -pi, another split of the angle at gimbal lock).
struct euler_xyz_rot {
    e3 e;
    bool extrinsic;
};
inline void check_add(checksum& c, const euler_xyz_rot& r) noexcept {
    if (!(std::isfinite(r.e.a) && std::isfinite(r.e.b) && std::isfinite(r.e.c))) {
        c.finite = false;
        return;
    }
    // unit quaternions of the three axis rotations, multiplied in double
    auto axis_q = [](int axis, double t) {
        dq q{0, 0, 0, std::cos(0.5 * t)};
        const double s = std::sin(0.5 * t);
        (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = s;
        return q;
    };
    auto mul = [](const dq& p, const dq& q) {
        return dq{p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y, p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
                  p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w, p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z};
    };
    const dq qa = axis_q(0, static_cast<double>(r.e.a)), qb = axis_q(1, static_cast<double>(r.e.b)),
             qc = axis_q(2, static_cast<double>(r.e.c));
    const dq q = r.extrinsic ? mul(mul(qc, qb), qa) : mul(mul(qa, qb), qc);
    double R[3][3];
    rotation_matrix_d(q, R);
    c.add_d(&R[0][0], 9);
}

// ---- timed loops: one noinline function per op and shape --------------------------------
//
// The trip count is a run-time value (see opaque()), as in user code over arrays: the compiler
// cannot specialize a loop for exactly 1024 items. (With a known multiple of the vector width,
// GCC 12's -O2 "very cheap" vectorizer would vectorize across items; with an unknown count it
// does so only from -O3 on, where it can add an epilogue.)

template <class A, class B, class O, class F>
XFORM_BENCH_NOINLINE void map2(const A* __restrict a, const B* __restrict b, O* __restrict o, std::size_t n, F fn) {
    for (std::size_t i = 0; i < n; ++i) o[i] = fn(a[i], b[i]);
}
template <class A, class O, class F>
XFORM_BENCH_NOINLINE void map1(const A* __restrict a, O* __restrict o, std::size_t n, F fn) {
    for (std::size_t i = 0; i < n; ++i) o[i] = fn(a[i]);
}
/// One fixed left operand (e.g. a matrix) applied to n items.
template <class M, class A, class O, class F>
XFORM_BENCH_NOINLINE void map_fixed(M m, const A* __restrict a, O* __restrict o, std::size_t n, F fn) {
    for (std::size_t i = 0; i < n; ++i) o[i] = fn(m, a[i]);
}
/// A dependent chain: acc = fn(acc, a[i]).
template <class Acc, class A, class F>
XFORM_BENCH_NOINLINE Acc chain(Acc acc, const A* __restrict a, std::size_t n, F fn) {
    for (std::size_t i = 0; i < n; ++i) acc = fn(acc, a[i]);
    return acc;
}

// ---- harness ------------------------------------------------------------------------------

/// Clears the upper halves of the AVX registers after setup code, so that SSE code in libm
/// (or in the timed loop) does not pay the dirty-upper-state penalty.
inline void clear_avx_upper() noexcept {
#if defined(__AVX__)
    _mm256_zeroupper();
#endif
}

/// Blocks of kBlock items in each op's source pool (default 64: 65536 items; --pool_blocks=N).
std::size_t& pool_blocks() noexcept;
/// The cost of one clock read, subtracted from each timed pass (measured at startup).
double timer_overhead_s() noexcept;
/// The cap on the fixed pass counts of the hierarchy and scene-graph ops (--max_passes=N; 0: none).
std::int64_t& max_passes() noexcept;
/// The passes per repetition of an op that runs a fixed number (`fixed`), capped by --max_passes.
inline std::int64_t fixed_passes(std::int64_t fixed) noexcept {
    return max_passes() > 0 && max_passes() < fixed ? max_passes() : fixed;
}

/// Bytes past a 64-byte boundary at which every working buffer starts (default 0;
/// --buffer_offset=N, N = 0, 16, 32 or 48): 16 to 48 give the alignments malloc returns.
std::size_t& buffer_offset() noexcept;

/// The allocator of the working buffers (what the timed loop reads and writes): each starts
/// buffer_offset() bytes past a 64-byte cache line boundary, the same in every run. Without it
/// the buffers' alignment is whatever malloc returns (16 bytes, at an offset in the cache line
/// that changes from one run to the next), and code with 64-byte (zmm) loads and stores changes
/// speed with it: xform's mat4 * mat4 took 1.1 ns per product with aligned buffers and 1.6 to
/// 2.7 ns in runs of the same binary with malloc's (zmm loads and stores of a mat4 split across
/// two cache lines).
template <class T>
struct cache_aligned_allocator {
    using value_type = T;
    static constexpr std::size_t kAlign = 64;
    cache_aligned_allocator() noexcept = default;
    template <class U>
    cache_aligned_allocator(const cache_aligned_allocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
        const std::size_t off = buffer_offset();
        char* base = static_cast<char*>(::operator new(n * sizeof(T) + kAlign, std::align_val_t(kAlign)));
        return reinterpret_cast<T*>(base + off);
    }
    void deallocate(T* p, std::size_t) noexcept {
        ::operator delete(reinterpret_cast<char*>(p) - buffer_offset(), std::align_val_t(kAlign));
    }
    template <class U>
    bool operator==(const cache_aligned_allocator<U>&) const noexcept { return true; }
    template <class U>
    bool operator!=(const cache_aligned_allocator<U>&) const noexcept { return false; }
};
/// A working buffer of the timed loop: cache-line aligned (see cache_aligned_allocator).
template <class T>
using work_vector = std::vector<T, cache_aligned_allocator<T>>;

template <class T>
void poison(T* p, std::size_t n) noexcept {
    std::memset(static_cast<void*>(p), 0xff, n * sizeof(T));
}

template <class Pod, class Gen, class ToImpl>
auto generate(rng& r, std::size_t n, Gen gen, ToImpl to_impl) {
    using T = decltype(to_impl(std::declval<const Pod&>()));
    std::vector<T> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) out.push_back(to_impl(gen(r)));
    return out;
}

/// What the timed loop measured: passes run, and passes the OS interrupted.
struct pass_stats {
    std::size_t passes = 0, interrupted = 0;
};

/// `n`, hidden from the optimizer: no call of a timed loop sees a constant trip count.
inline std::size_t opaque(std::size_t n) noexcept {
    benchmark::DoNotOptimize(n);
    return n;
}

/// The timed loop shared by every benchmark. Each pass: (untimed) `refresh(k)` copies source
/// block k of the op's pool into the working buffers (hot in L1/L2) and poisons the working
/// outputs; then (timed, by the steady clock, less its own overhead) `run()` processes the
/// working block. So the inputs are always cache-hot but never the same sequence twice within
/// pool_blocks() passes: the branch predictor cannot learn them.
///
/// A pass that takes more than 3 times the fastest pass so far plus 50 us was interrupted (the
/// OS ran something else: on a shared machine, another job); its time is replaced by the mean of
/// the uninterrupted passes so far, and the fraction of such passes is reported (counter
/// `interrupted`). Wall time is used because CPU-time clocks cost a system call per read.
template <class Refresh, class Run>
pass_stats timed_passes(benchmark::State& st, std::size_t nb, Refresh refresh, Run run) {
    using clock = std::chrono::steady_clock;
    const double overhead = timer_overhead_s();
    pass_stats ps;
    double fastest = 1e300, accepted_sum = 0;
    std::size_t accepted = 0;
    for (auto _ : st) {
        refresh(ps.passes % nb);
        clear_avx_upper();
        const clock::time_point t0 = clock::now();
        run();
        benchmark::ClobberMemory();
        const clock::time_point t1 = clock::now();
        double t = std::chrono::duration<double>(t1 - t0).count() - overhead;
        if (t < 0) t = 0;
        if (accepted > 0 && t > 3 * fastest + 50e-6) {
            ++ps.interrupted;
            t = accepted_sum / static_cast<double>(accepted);
        } else {
            if (t < fastest) fastest = t;
            accepted_sum += t;
            ++accepted;
        }
        st.SetIterationTime(t);
        ++ps.passes;
    }
    return ps;
}

/// Reports the per-item time and the output checks: `last` is the check of the working outputs
/// of the final timed pass (poisoned before it, so every output must have been written and be
/// finite), `all` the checksum of the op over its whole pool (the same for every run).
inline void finish(benchmark::State& st, const pass_stats& ps, const checksum& last, const checksum& all) {
    const std::size_t passes = ps.passes;
    const double items = static_cast<double>(passes * kBlock);
    st.SetItemsProcessed(static_cast<std::int64_t>(passes * kBlock));
    // Seconds (timed) per item; the console shows it with its unit, e.g. per_item=2.9ns.
    st.counters["per_item"] = benchmark::Counter(items, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    st.counters["checksum"] = benchmark::Counter(all.sum);
    st.counters["chk_scale"] = benchmark::Counter(all.scale);
    st.counters["interrupted"] =
        benchmark::Counter(passes ? static_cast<double>(ps.interrupted) / static_cast<double>(passes) : 0.0);
    if (passes > 0 && !last.finite) st.SkipWithError("timed outputs not finite: poison left unwritten, or NaN/inf computed");
    else if (!all.finite) st.SkipWithError("outputs over the pool not finite (NaN/inf computed)");
}

/// How an output is checked: as its components, or as the rotation it stands for.
struct as_is {
    template <class Pod>
    const Pod& operator()(const Pod& p) const noexcept { return p; }
};
struct as_rotation {
    rotq4 operator()(const q4& q) const noexcept { return {q}; }
    rv3 operator()(const v3& v) const noexcept { return {v.x, v.y, v.z}; }
};
/// Euler angles x-y-z (intrinsic, or extrinsic), as the rotation they stand for. Takes the
/// angles as e3 (xform's euler_angles) or as v3 (GLM returns them in a vec3, in sequence order).
struct as_euler_xyz_rotation {
    bool extrinsic;
    euler_xyz_rot operator()(const e3& e) const noexcept { return {e, extrinsic}; }
    euler_xyz_rot operator()(const v3& v) const noexcept { return {{v.x, v.y, v.z}, extrinsic}; }
};

template <class O, class ToPod, class Wrap>
checksum check_outputs(const O* o, std::size_t n, ToPod to_pod, Wrap wrap) {
    checksum c;
    for (std::size_t i = 0; i < n; ++i) check_add(c, wrap(to_pod(o[i])));
    return c;
}

/// Throughput of out = fn(a, b) over independent items.
/// ga, gb: generators of plain data; to_impl / to_pod convert; wrap adapts outputs for the check.
template <class ToImpl, class ToPod, class Wrap, class GA, class GB, class F>
void run_map2(benchmark::State& st, const char* op, GA ga, GB gb, F fn, ToImpl to_impl, ToPod to_pod, Wrap wrap) {
    using PA = decltype(ga(std::declval<rng&>()));
    using PB = decltype(gb(std::declval<rng&>()));
    using A = decltype(to_impl(std::declval<const PA&>()));
    using B = decltype(to_impl(std::declval<const PB&>()));
    using O = decltype(fn(std::declval<const A&>(), std::declval<const B&>()));
    const std::size_t nb = pool_blocks(), n = nb * kBlock;
    // The pool and its checksum, made once per process (per op: F is the op's own type).
    static const auto pool = [&] {
        rng r = rng_for(op);
        auto a = generate<PA>(r, n, ga, to_impl);
        auto b = generate<PB>(r, n, gb, to_impl);
        std::vector<O> o(n);
        poison(o.data(), n);
        for (std::size_t k = 0; k < nb; ++k) map2(a.data() + k * kBlock, b.data() + k * kBlock, o.data() + k * kBlock, opaque(kBlock), fn);
        return std::make_tuple(std::move(a), std::move(b), check_outputs(o.data(), n, to_pod, wrap));
    }();
    const auto& a = std::get<0>(pool);
    const auto& b = std::get<1>(pool);
    const checksum& all = std::get<2>(pool);
    work_vector<A> wa(a.begin(), a.begin() + kBlock);
    work_vector<B> wb(b.begin(), b.begin() + kBlock);
    work_vector<O> wo(kBlock);
    const pass_stats passes = timed_passes(
        st, nb,
        [&](std::size_t k) {
            std::memcpy(static_cast<void*>(wa.data()), a.data() + k * kBlock, kBlock * sizeof(A));
            std::memcpy(static_cast<void*>(wb.data()), b.data() + k * kBlock, kBlock * sizeof(B));
            poison(wo.data(), kBlock);
        },
        [&] { map2(wa.data(), wb.data(), wo.data(), opaque(kBlock), fn); });
    finish(st, passes, check_outputs(wo.data(), kBlock, to_pod, wrap), all);
}

/// Throughput of out = fn(a) over independent items.
template <class ToImpl, class ToPod, class Wrap, class GA, class F>
void run_map1(benchmark::State& st, const char* op, GA ga, F fn, ToImpl to_impl, ToPod to_pod, Wrap wrap) {
    using PA = decltype(ga(std::declval<rng&>()));
    using A = decltype(to_impl(std::declval<const PA&>()));
    using O = decltype(fn(std::declval<const A&>()));
    const std::size_t nb = pool_blocks(), n = nb * kBlock;
    static const auto pool = [&] {
        rng r = rng_for(op);
        auto a = generate<PA>(r, n, ga, to_impl);
        std::vector<O> o(n);
        poison(o.data(), n);
        for (std::size_t k = 0; k < nb; ++k) map1(a.data() + k * kBlock, o.data() + k * kBlock, opaque(kBlock), fn);
        return std::make_pair(std::move(a), check_outputs(o.data(), n, to_pod, wrap));
    }();
    const auto& a = pool.first;
    const checksum& all = pool.second;
    work_vector<A> wa(a.begin(), a.begin() + kBlock);
    work_vector<O> wo(kBlock);
    const pass_stats passes = timed_passes(
        st, nb,
        [&](std::size_t k) {
            std::memcpy(static_cast<void*>(wa.data()), a.data() + k * kBlock, kBlock * sizeof(A));
            poison(wo.data(), kBlock);
        },
        [&] { map1(wa.data(), wo.data(), opaque(kBlock), fn); });
    finish(st, passes, check_outputs(wo.data(), kBlock, to_pod, wrap), all);
}

/// Throughput of out = fn(m, a): one m per block of 1024 independent a (a batch transform).
template <class ToImpl, class ToPod, class GM, class GA, class F>
void run_map_fixed(benchmark::State& st, const char* op, GM gm, GA ga, F fn, ToImpl to_impl, ToPod to_pod) {
    using PM = decltype(gm(std::declval<rng&>()));
    using PA = decltype(ga(std::declval<rng&>()));
    using M = decltype(to_impl(std::declval<const PM&>()));
    using A = decltype(to_impl(std::declval<const PA&>()));
    using O = decltype(fn(std::declval<const M&>(), std::declval<const A&>()));
    const std::size_t nb = pool_blocks(), n = nb * kBlock;
    static const auto pool = [&] {
        rng r = rng_for(op);
        auto m = generate<PM>(r, nb, gm, to_impl);
        auto a = generate<PA>(r, n, ga, to_impl);
        std::vector<O> o(n);
        poison(o.data(), n);
        for (std::size_t k = 0; k < nb; ++k) map_fixed(m[k], a.data() + k * kBlock, o.data() + k * kBlock, opaque(kBlock), fn);
        return std::make_tuple(std::move(m), std::move(a), check_outputs(o.data(), n, to_pod, as_is{}));
    }();
    const auto& m = std::get<0>(pool);
    const auto& a = std::get<1>(pool);
    const checksum& all = std::get<2>(pool);
    M wm = m[0];
    work_vector<A> wa(a.begin(), a.begin() + kBlock);
    work_vector<O> wo(kBlock);
    const pass_stats passes = timed_passes(
        st, nb,
        [&](std::size_t k) {
            wm = m[k];
            std::memcpy(static_cast<void*>(wa.data()), a.data() + k * kBlock, kBlock * sizeof(A));
            poison(wo.data(), kBlock);
        },
        [&] { map_fixed(wm, wa.data(), wo.data(), opaque(kBlock), fn); });
    finish(st, passes, check_outputs(wo.data(), kBlock, to_pod, as_is{}), all);
}

/// Latency: a dependent chain acc = fn(acc, a[i]) over a block, from `init` each pass.
template <class ToImpl, class ToPod, class GA, class Acc, class F>
void run_chain(benchmark::State& st, const char* op, GA ga, Acc init, F fn, ToImpl to_impl, ToPod to_pod) {
    using PA = decltype(ga(std::declval<rng&>()));
    using A = decltype(to_impl(std::declval<const PA&>()));
    const std::size_t nb = pool_blocks(), n = nb * kBlock;
    static const auto pool = [&] {
        rng r = rng_for(op);
        auto a = generate<PA>(r, n, ga, to_impl);
        std::vector<Acc> o(nb);
        poison(o.data(), nb);
        for (std::size_t k = 0; k < nb; ++k) o[k] = chain(init, a.data() + k * kBlock, opaque(kBlock), fn);
        return std::make_pair(std::move(a), check_outputs(o.data(), nb, to_pod, as_is{}));
    }();
    const auto& a = pool.first;
    const checksum& all = pool.second;
    work_vector<A> wa(a.begin(), a.begin() + kBlock);
    Acc wo = init;
    const pass_stats passes = timed_passes(
        st, nb,
        [&](std::size_t k) {
            std::memcpy(static_cast<void*>(wa.data()), a.data() + k * kBlock, kBlock * sizeof(A));
            poison(&wo, 1);
        },
        [&] {
            wo = chain(init, wa.data(), opaque(kBlock), fn);
            benchmark::DoNotOptimize(wo);
        });
    finish(st, passes, check_outputs(&wo, 1, to_pod, as_is{}), all);
}

/// Registers `op/impl` with the harness's settings.
template <class Fn>
benchmark::internal::Benchmark* add(const std::string& op, const char* impl, Fn&& fn) {
    const std::string name = op + "/" + impl;
    return benchmark::RegisterBenchmark(name.c_str(), std::forward<Fn>(fn))->Unit(benchmark::kNanosecond)->UseManualTime();
}

/// The label of the ops only xform has (GLM has no equivalent): only bench_xform registers them,
/// through add_xform_only, and scripts/bench_table.py expects no GLM result for an op so labelled.
inline constexpr const char* kXformOnly = "xform only";

/// Registers `op/impl` as add does, for an op only xform has: labelled kXformOnly.
template <class Fn>
benchmark::internal::Benchmark* add_xform_only(const std::string& op, const char* impl, Fn fn) {
    return add(op, impl, [fn](benchmark::State& st) {
        st.SetLabel(kXformOnly);
        fn(st);
    });
}

/// Registration, one function per source file (called from main in this order).
void register_core();
void register_rotation();
void register_transforms();
void register_euler();
void register_lie();
void register_interpolate();
void register_hierarchy();
void register_scene_graph();
void register_batch();
/// Context printed with the results (compiler, flags, CPU, implementation, seed...).
void add_context();

} // namespace bench

#endif // XFORM_BENCH_COMMON_HPP
