// xform benchmarks: the world update of a flat transform hierarchy (include/xform/hierarchy.hpp)
// of 100k and 1M nodes, beside the loop a GLM user writes over the same arrays. Names are
// `hier_<local>_<what>_<size>[_d]/<impl>`; times are per node of the hierarchy (per_item and
// items_per_second count nodes, also for the dirty updates, which recompute only some).
//
// The hierarchy (one for every op, implementation and precision; the 100k one is the first 100k
// nodes of the 1M one): node 0 is the only root, and node i > 0 has the parent
//     parent[i] = i - 1 - (r % min(i, 64))          (r from the seeded splitmix64 stream)
// so every parent is among the 64 nodes before its child: parent-first order with the locality
// of a depth-first layout, and depth about i / 32 (3000 at 100k nodes, 30000 at 1M). Locals:
// TRS with a uniform rotation, translation in (-1, 1)^3, scale in (0.995, 1.005)^3 (so products
// 30000 deep stay well scaled); the mat4 ops use the same TRS as matrices (computed in double,
// rounded once). xform nodes also have a local box (centre in (-0.25, 0.25)^3, half sizes in
// (0.05, 0.5)^3), for the ops with bounds.
//
// On this hierarchy a 1% edit dirties nearly everything: each node has a parent among the 64
// before it, so once a few early nodes are dirty almost every later window holds one, and 97%
// (100k) or 99.7% (1M) of the worlds are recomputed (counter `recomputed`). The `_shallow` ops
// (dirty updates, float, 1M nodes) use a second hierarchy where an edit stays local: parent
// uniform in [0, i) (a random recursive tree: depth about 30 at most, subtrees of ln(n) nodes on
// average), stored depth first (pre-order, as hierarchy::reorder_depth_first does), so that about
// 94% of the parents are still among the 64 nodes before their child; there 1% recomputes about
// 10%.
//
//   what           xform                                      GLM (plain and SIMD)
//   worlds         mark_all_dirty(); update_worlds()          world[i] = world[parent[i]] * L(i)
//   full           update_all() (worlds and subtree bounds)   - (xform only: GLM has no bounds)
//   dirty_worlds   update_worlds() after set_local on 1%      the dirty-flag loop (propagate
//                                                             pass, then the flagged nodes)
//   dirty          update() after set_local on 1%             - (xform only)
//
// With TRS locals GLM's L(i) is glm::translate(I, t) * glm::mat4_cast(q) * glm::scale(I, s);
// with mat4 locals the local itself (impl/glm_hierarchy.hpp).
//
// Each timed pass is one update of the whole hierarchy; before it (untimed) the full ops poison
// every world (and subtree box): all bits set, NaN; the dirty ops call set_local (GLM: write the
// local, set its flag) on n / 100 nodes drawn at random with replacement (new locals from a pool
// of 65536), a new draw every pass. After timing: the full ops' outputs must be finite and
// their checksum equal the reference's (the first update, untimed); the dirty ops' outputs must
// equal a full recompute bitwise (xform: update_all on a copy; GLM: the full loop into a fresh
// array). The reported checksum of a dirty op is that of 4 seeded dirty passes from the start,
// the same for every implementation; the float ops set their own cross-implementation tolerance
// (counter `chk_tol`, 1e-3: see kFloatChecksumTolerance). Counters: `recomputed` (worlds
// recomputed per node and pass: 1 for the full ops) and `world_offset` (the world array's address
// modulo 64: both libraries' arrays come from malloc; when each op runs in a process of its own,
// as scripts/bench.sh runs them, 16 for every op but GLM SIMD's double ones, 0: its dmat4 is
// over-aligned).
//
// Each repetition runs a fixed number of passes (kPasses* below; --benchmark_min_time does not
// apply, --max_passes=N caps them), so that the 1M-node ops, whose setup (building the hierarchy,
// the reference passes, the checks) takes longer than their passes, keep the run short.
//
// The timed call is one noinline function per op (`bench::hier_pass<bench::ops::<op>, ...>`),
// which scripts/bench_table.py --calls disassembles (with the library functions it calls).
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "bench_common.hpp"
#include "impl.hpp"
#include "impl_hierarchy.hpp"

namespace bench {

namespace ops {
// One function object per op and precision (the timed function's symbol names its op).
#define XFORM_BENCH_HIER_OP_SHAPE(name_, method_, dirty_, bounds_, shallow_)                                      \
    struct name_ {                                                                                                \
        static constexpr const char* name = #name_;                                                               \
        static constexpr bool dirty = dirty_;                                                                     \
        static constexpr bool with_bounds = bounds_;                                                              \
        static constexpr bool shallow = shallow_;                                                                 \
        template <class S>                                                                                        \
        XFORM_BENCH_INLINE static std::size_t run(S& s) noexcept {                                                \
            return s.method_();                                                                                   \
        }                                                                                                         \
    };
#define XFORM_BENCH_HIER_OP(name_, method_, dirty_, bounds_) XFORM_BENCH_HIER_OP_SHAPE(name_, method_, dirty_, bounds_, false)
#define XFORM_BENCH_HIER_OPS(local_, size_)                                                                       \
    XFORM_BENCH_HIER_OP(hier_##local_##_worlds_##size_, update_worlds_full, false, false)                         \
    XFORM_BENCH_HIER_OP(hier_##local_##_worlds_##size_##_d, update_worlds_full, false, false)                     \
    XFORM_BENCH_HIER_OP(hier_##local_##_full_##size_, update_full, false, true)                                   \
    XFORM_BENCH_HIER_OP(hier_##local_##_full_##size_##_d, update_full, false, true)                               \
    XFORM_BENCH_HIER_OP(hier_##local_##_dirty_worlds_##size_, update_worlds_dirty, true, false)                   \
    XFORM_BENCH_HIER_OP(hier_##local_##_dirty_worlds_##size_##_d, update_worlds_dirty, true, false)               \
    XFORM_BENCH_HIER_OP(hier_##local_##_dirty_##size_, update_dirty, true, true)                                  \
    XFORM_BENCH_HIER_OP(hier_##local_##_dirty_##size_##_d, update_dirty, true, true)
XFORM_BENCH_HIER_OPS(trs, 100k)
XFORM_BENCH_HIER_OPS(mat4, 100k)
XFORM_BENCH_HIER_OPS(trs, 1m)
XFORM_BENCH_HIER_OPS(mat4, 1m)
// The dirty updates on the shallow hierarchy (see the top of this file), float, 1M nodes.
XFORM_BENCH_HIER_OP_SHAPE(hier_trs_dirty_worlds_1m_shallow, update_worlds_dirty, true, false, true)
XFORM_BENCH_HIER_OP_SHAPE(hier_trs_dirty_1m_shallow, update_dirty, true, true, true)
XFORM_BENCH_HIER_OP_SHAPE(hier_mat4_dirty_worlds_1m_shallow, update_worlds_dirty, true, false, true)
XFORM_BENCH_HIER_OP_SHAPE(hier_mat4_dirty_1m_shallow, update_dirty, true, true, true)
#undef XFORM_BENCH_HIER_OPS
#undef XFORM_BENCH_HIER_OP
#undef XFORM_BENCH_HIER_OP_SHAPE
} // namespace ops

/// The timed call: one update pass of op Op on the hierarchy s; returns the worlds recomputed.
template <class Op, class S>
XFORM_BENCH_NOINLINE std::size_t hier_pass(S& s) noexcept {
    return Op::run(s);
}

namespace {

constexpr std::size_t kReplacements = 65536;  // the pool of new locals for the dirty passes
constexpr int kReferencePasses = 4;           // the dirty passes behind a dirty op's checksum
/// Timed passes per repetition (fixed, whatever --benchmark_min_time says): one pass updates the
/// whole hierarchy, on the development machine 0.3 to 6 ms at 100k nodes and 3 to 60 ms at 1M for
/// the worlds alone, 6 to 12 ms and 60 to 120 ms with the bounds.
constexpr std::int64_t kPasses100k = 50, kPasses1m = 8, kPassesBounds100k = 20, kPassesBounds1m = 4;
/// The checksum tolerance of the float ops across implementations (counter chk_tol; the default,
/// 1e-4, holds for double): worlds 30000 levels deep compound each library's rounding, and xform's
/// float TRS matrices carry a small bias in their scale (docs/performance.md), so at 1M nodes
/// xform's and GLM's float checksums differ by about 1e-4 of their scale. A wrong product order
/// or a missed node changes them by far more.
constexpr double kFloatChecksumTolerance = 1e-3;

/// The parent indices (see the top of this file): parent-first, node 0 the only root.
std::vector<std::uint32_t> hier_parents(std::size_t n) {
    rng r = rng_for("hierarchy.parents");
    std::vector<std::uint32_t> p(n);
    if (n != 0) p[0] = kHierRoot;
    for (std::size_t i = 1; i < n; ++i) {
        const std::uint64_t window = i < 64 ? i : 64;
        p[i] = static_cast<std::uint32_t>(i - 1 - static_cast<std::size_t>(r.next() % window));
    }
    return p;
}

/// The shallow hierarchy: parent uniform in [0, i) (a random recursive tree), then stored depth
/// first (pre-order, children in index order, as hierarchy::reorder_depth_first would).
std::vector<std::uint32_t> hier_parents_shallow(std::size_t n) {
    rng r = rng_for("hierarchy.parents_shallow");
    std::vector<std::uint32_t> parent(n, kHierRoot), first_child(n, kHierRoot), next_sibling(n, kHierRoot),
        last_child(n, kHierRoot);
    for (std::size_t i = 1; i < n; ++i) {
        const std::uint32_t p = static_cast<std::uint32_t>(r.next() % i);
        parent[i] = p;
        if (first_child[p] == kHierRoot) first_child[p] = static_cast<std::uint32_t>(i);
        else next_sibling[last_child[p]] = static_cast<std::uint32_t>(i);
        last_child[p] = static_cast<std::uint32_t>(i);
    }
    std::vector<std::uint32_t> position(n, kHierRoot), out(n, kHierRoot), stack;
    std::size_t next = 0;
    if (n != 0) stack.push_back(0);
    while (!stack.empty()) {
        const std::uint32_t v = stack.back();
        stack.pop_back();
        position[v] = static_cast<std::uint32_t>(next);
        out[next++] = parent[v] == kHierRoot ? kHierRoot : position[parent[v]];
        if (next_sibling[v] != kHierRoot) stack.push_back(next_sibling[v]);
        if (first_child[v] != kHierRoot) stack.push_back(first_child[v]);
    }
    return out;
}

hier_trs_pod gen_hier_local(rng& r) {
    hier_trs_pod l{};
    for (double& t : l.t) t = r.uniform(-1, 1);
    l.q = gen_unit_quat_d(r, false);
    for (double& s : l.s) s = r.uniform(0.995, 1.005);
    return l;
}

hier_box_pod gen_hier_box(rng& r) {
    hier_box_pod b{};
    for (int k = 0; k < 3; ++k) {
        const double c = r.uniform(-0.25, 0.25), h = r.uniform(0.05, 0.5);
        b.lo[k] = c - h;
        b.hi[k] = c + h;
    }
    return b;
}

inline void add_values(checksum& c, const float* p, int k) noexcept { c.add(p, k); }
inline void add_values(checksum& c, const double* p, int k) noexcept { c.add_d(p, k); }

template <class S>
checksum checksum_of(const S& s, bool with_bounds) {
    checksum c;
    const std::size_t n = s.size();
    typename S::value_type box[6];
    for (std::size_t i = 0; i < n; ++i) {
        add_values(c, s.world(i), 16);
        if (with_bounds) {
            s.bounds(i, box);
            add_values(c, box, 6);
        }
    }
    return c;
}

template <class S>
struct hier_fixture {
    std::string op;
    S s;
    std::vector<typename S::local_type> replacements;
    rng dirty_rng{0};
    checksum reference;
    const char* error = nullptr;
};

/// set_local on n / 100 random nodes (with replacement), new locals from the pool.
template <class S>
bool apply_dirty(hier_fixture<S>& fx, rng& r) {
    const std::size_t n = fx.s.size(), m = n / 100 ? n / 100 : 1, pool = fx.replacements.size();
    bool ok = true;
    for (std::size_t k = 0; k < m; ++k) {
        const std::size_t i = static_cast<std::size_t>(r.next() % n);
        const std::size_t j = static_cast<std::size_t>(r.next() % pool);
        ok = fx.s.set_local(i, fx.replacements[j]) && ok;
    }
    return ok;
}

// The fixture of the op being run, kept across the calls Google Benchmark makes of one
// benchmark (it calls it more than once to size the iteration count) and released when another
// op starts: only one hierarchy of 1M nodes lives at a time.
void (*&release_fixture())() {
    static void (*release)() = nullptr;
    return release;
}

template <class Op, class S>
hier_fixture<S>& fixture_for(std::size_t n) {
    static std::unique_ptr<hier_fixture<S>> fx;
    if (fx && fx->op == Op::name) return *fx;
    if (release_fixture()) release_fixture()();
    fx.reset();
    release_fixture() = [] { fx.reset(); };
    fx = std::make_unique<hier_fixture<S>>();
    fx->op = Op::name;
    using L = typename S::local_type;
    const std::vector<std::uint32_t> parents = Op::shallow ? hier_parents_shallow(n) : hier_parents(n);
    std::vector<L> locals;
    std::vector<hier_box_pod> boxes;
    locals.reserve(n);
    boxes.reserve(n);
    rng rl = rng_for("hierarchy.locals"), rb = rng_for("hierarchy.boxes"), rr = rng_for("hierarchy.replacements");
    for (std::size_t i = 0; i < n; ++i) locals.push_back(S::to_local(gen_hier_local(rl)));
    for (std::size_t i = 0; i < n; ++i) boxes.push_back(gen_hier_box(rb));
    fx->replacements.reserve(kReplacements);
    for (std::size_t i = 0; i < kReplacements; ++i) fx->replacements.push_back(S::to_local(gen_hier_local(rr)));
    fx->error = fx->s.build(parents.data(), locals.data(), boxes.data(), n);
    if (fx->error) return *fx;
    if (Op::dirty) {
        rng ref = rng_for("hierarchy.reference_dirty");
        for (int k = 0; k < kReferencePasses; ++k) {
            if (!apply_dirty(*fx, ref)) {
                fx->error = "set_local refused";
                return *fx;
            }
            (void)Op::run(fx->s);
        }
    }
    fx->reference = checksum_of(fx->s, Op::with_bounds);
    fx->dirty_rng = rng_for("hierarchy.dirty");
    return *fx;
}

template <class Op, class S>
void run_hier(benchmark::State& st, std::size_t n) {
    hier_fixture<S>& fx = fixture_for<Op, S>(n);
    if (fx.error) {
        st.SkipWithError(fx.error);
        return;
    }
    S& s = fx.s;
    std::size_t recomputed = 0;
    bool refused = false;
    const pass_stats ps = timed_passes(
        st, 1,
        [&](std::size_t) {
            if (Op::dirty) {
                refused = !apply_dirty(fx, fx.dirty_rng) || refused;
            } else {
                s.poison_worlds();
                if (Op::with_bounds) s.poison_bounds();
            }
        },
        [&] { recomputed += hier_pass<Op>(s); });

    const double nodes = static_cast<double>(ps.passes) * static_cast<double>(n);
    st.SetItemsProcessed(static_cast<std::int64_t>(ps.passes * n));
    st.counters["per_item"] = benchmark::Counter(nodes, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    st.counters["checksum"] = benchmark::Counter(fx.reference.sum);
    st.counters["chk_scale"] = benchmark::Counter(fx.reference.scale);
    st.counters["interrupted"] = benchmark::Counter(
        ps.passes ? static_cast<double>(ps.interrupted) / static_cast<double>(ps.passes) : 0.0);
    st.counters["recomputed"] = benchmark::Counter(nodes > 0 ? static_cast<double>(recomputed) / nodes : 0.0);
    st.counters["world_offset"] =
        benchmark::Counter(static_cast<double>(reinterpret_cast<std::uintptr_t>(s.world_address()) % 64));
    st.counters["nodes"] = benchmark::Counter(static_cast<double>(n));
    if (std::is_same_v<typename S::value_type, float>)
        st.counters["chk_tol"] = benchmark::Counter(kFloatChecksumTolerance);

    if (refused) {
        st.SkipWithError("set_local refused");
        return;
    }
    if (!fx.reference.finite) {
        st.SkipWithError("reference outputs not finite (NaN/inf computed)");
        return;
    }
    if (ps.passes == 0) return;
    const checksum last = checksum_of(s, Op::with_bounds);
    if (!last.finite) {
        st.SkipWithError("timed outputs not finite: poison left unwritten, or NaN/inf computed");
    } else if (!Op::dirty && (last.sum != fx.reference.sum || last.scale != fx.reference.scale)) {
        st.SkipWithError("timed outputs differ from the reference update");
    } else if (Op::dirty) {
        if (const char* why = s.verify(Op::with_bounds)) st.SkipWithError(why);
    }
}

template <class Op, class T, hier_local K>
void add_hier(std::size_t n) {
    using S = impl::hier_state<T, K>;
    const std::int64_t passes = fixed_passes(Op::with_bounds ? (n > 100000 ? kPassesBounds1m : kPassesBounds100k)
                                                             : (n > 100000 ? kPasses1m : kPasses100k));
    if constexpr (!Op::with_bounds) {
        add(Op::name, impl::kName, [n](benchmark::State& st) { run_hier<Op, S>(st, n); })->Iterations(passes);
    } else if constexpr (S::has_bounds) {
        add_xform_only(Op::name, impl::kName, [n](benchmark::State& st) { run_hier<Op, S>(st, n); })
            ->Iterations(passes);
    }
}

} // namespace

void register_hierarchy() {
    // In table order: per size and local type, worlds, full, dirty_worlds, dirty; float, then double.
#define XFORM_BENCH_HIER_ADD(local_, size_, n_)                                                                   \
    add_hier<ops::hier_##local_##_worlds_##size_, float, hier_local::local_>(n_);                                 \
    add_hier<ops::hier_##local_##_worlds_##size_##_d, double, hier_local::local_>(n_);                            \
    add_hier<ops::hier_##local_##_full_##size_, float, hier_local::local_>(n_);                                   \
    add_hier<ops::hier_##local_##_full_##size_##_d, double, hier_local::local_>(n_);                              \
    add_hier<ops::hier_##local_##_dirty_worlds_##size_, float, hier_local::local_>(n_);                           \
    add_hier<ops::hier_##local_##_dirty_worlds_##size_##_d, double, hier_local::local_>(n_);                      \
    add_hier<ops::hier_##local_##_dirty_##size_, float, hier_local::local_>(n_);                                  \
    add_hier<ops::hier_##local_##_dirty_##size_##_d, double, hier_local::local_>(n_);
    XFORM_BENCH_HIER_ADD(trs, 100k, 100000)
    XFORM_BENCH_HIER_ADD(mat4, 100k, 100000)
    XFORM_BENCH_HIER_ADD(trs, 1m, 1000000)
    XFORM_BENCH_HIER_ADD(mat4, 1m, 1000000)
#undef XFORM_BENCH_HIER_ADD
    add_hier<ops::hier_trs_dirty_worlds_1m_shallow, float, hier_local::trs>(1000000);
    add_hier<ops::hier_trs_dirty_1m_shallow, float, hier_local::trs>(1000000);
    add_hier<ops::hier_mat4_dirty_worlds_1m_shallow, float, hier_local::mat4>(1000000);
    add_hier<ops::hier_mat4_dirty_1m_shallow, float, hier_local::mat4>(1000000);
}

} // namespace bench
