// xform benchmarks: the scene graph (include/xform/scene_graph.hpp) on a DAG whose traversal
// visits about a million node instances through instancing, beside the explicit-stack loop a
// GLM user writes over the same adjacency. Names are `scene_<what>/<impl>`.
//
// The graph (one for every op and implementation; float): a root group with kInstances = 1000
// transform children T_k, each of which has one child, the shared subgraph S: a transform with
// kGroups = 10 transform children A_j, each with kLeaves = 100 geometry leaves G (a local box:
// centre in (-0.25, 0.25)^3, half sizes in (0.05, 0.5)^3). 2012 nodes and 2011 edges; the
// traversal visits 1 + 1000 * (1 + 1 + 10 + 1000) = 1012001 instances, 1000000 of them leaves.
// Every node but the root has its own rigid local (a uniform rotation, translation in
// (-1, 1)^3, computed in double, rounded once); the root's is the identity.
//
//   op                  xform                                  GLM (plain and SIMD)
//   scene_traverse_1m   traverse(root, pre, post): pre reads   the same pre-order with an explicit
//                       visit.world() and sums its translation stack of (next child, end) and a
//                       column (in double); post does nothing  glm::mat4 stack: world(child) =
//                                                              world(parent) * local(child); the
//                                                              same visitor on every instance
//   scene_collect_1m    collect_instances(root, out): path,    - (xform only)
//                       world and world box of the 1M leaves
//   scene_bounds_edit   update_bounds() after set_transform on - (xform only)
//                       one leaf of S (a new rigid local)
//
// Times: traverse and collect per visited instance (1012001 per pass); bounds_edit per node
// recomputed: an edit of a leaf below A_j makes A_j, S, the 1000 T_k and the root stale (1003
// nodes, counter `recomputed` = 1003 / 2012 of the graph), and update_bounds merges 100 + 10 +
// 1000 + 1000 child boxes through their transforms (transform_box) for them.
//
// The visitor reads the translation only. A visitor that summed all 16 entries (in double) cost
// GLM SIMD 17 ns per instance against 4.3 with this one and 4.2 with none (a scratch copy of the
// loop): GCC compiles that sum to one 64-byte load of the world GLM SIMD has just written as four
// 16-byte stores, which store-to-load forwarding cannot serve. xform writes the world with one
// 64-byte store, which forwards to either visitor.
//
// Checks. traverse: every pass must visit 1012001 instances; the sums of the last pass must
// equal those of the first traversal (untimed) bitwise, and the w sum be exactly 1012001; the
// reported checksum is that of the x, y and z sums, compared across the implementations.
// collect: before each pass (untimed) the previous pass's worlds and boxes are
// poisoned (all bits set); after timing the last pass must list 1000000 instances whose worlds
// and boxes have the checksum of the first collect (untimed) exactly. bounds_edit: before each
// pass (untimed) set_transform on a random leaf of S with a random local from a pool of 4096;
// after timing the cached boxes of every node must equal a full recompute (every node stale)
// bitwise; the reported checksum is that of every node's box after 4 seeded edits from the
// start. Every op runs a fixed number of passes per repetition (kPasses* below; --max_passes=N
// caps them).
//
// The timed call is one noinline function per op (`bench::scene_pass<bench::ops::<op>, ...>`),
// which scripts/bench_table.py --calls disassembles (with the library functions it calls).
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "bench_common.hpp"
#include "impl.hpp"
#include "impl_scene_graph.hpp"

namespace bench {

namespace ops {
#define XFORM_BENCH_SCENE_OP(name_, method_)                                                                      \
    struct name_ {                                                                                                \
        static constexpr const char* name = #name_;                                                               \
        template <class S>                                                                                        \
        XFORM_BENCH_INLINE static std::size_t run(S& s) noexcept {                                                \
            return s.method_();                                                                                   \
        }                                                                                                         \
    };
XFORM_BENCH_SCENE_OP(scene_traverse_1m, traverse)
XFORM_BENCH_SCENE_OP(scene_collect_1m, collect)
XFORM_BENCH_SCENE_OP(scene_bounds_edit, update_bounds)
#undef XFORM_BENCH_SCENE_OP
} // namespace ops

/// The timed call: one pass of op Op on the graph s; returns the instances visited or listed, or
/// the nodes recomputed.
template <class Op, class S>
XFORM_BENCH_NOINLINE std::size_t scene_pass(S& s) noexcept {
    return Op::run(s);
}

namespace {

constexpr std::size_t kInstances = 1000, kGroups = 10, kLeaves = 100;
constexpr std::size_t kFirstLeaf = 1 + kInstances + 1 + kGroups;  // node index of the first leaf
constexpr std::size_t kNodes = kFirstLeaf + kGroups * kLeaves;    // 2012
constexpr std::size_t kVisits = 1 + kInstances * (1 + 1 + kGroups + kGroups * kLeaves);  // 1012001
constexpr std::size_t kLeafInstances = kInstances * kGroups * kLeaves;                   // 1000000
constexpr std::size_t kReplacements = 4096;  // the pool of new leaf locals for the edits
constexpr int kReferenceEdits = 4;           // the edits behind bounds_edit's checksum
// Passes per repetition: 0.1 to 0.3 s of timed passes each on the development machine.
constexpr std::int64_t kPassesTraverse = 10, kPassesCollect = 4, kPassesBoundsEdit = 2000;

scene_desc make_scene() {
    scene_desc d;
    rng r = rng_for("scene.locals"), rb = rng_for("scene.boxes");
    m4 identity{};
    for (int k = 0; k < 4; ++k) identity.c[k][k] = 1.0f;
    auto node = [&](std::uint16_t kind) {
        scene_node_pod p{};
        p.kind = kind;
        p.local = d.nodes.empty() ? identity : gen_rigid_mat4(r);
        if (kind == 3) {  // geometry
            const double c[3] = {rb.uniform(-0.25, 0.25), rb.uniform(-0.25, 0.25), rb.uniform(-0.25, 0.25)};
            const double h[3] = {rb.uniform(0.05, 0.5), rb.uniform(0.05, 0.5), rb.uniform(0.05, 0.5)};
            p.lo = {f(c[0] - h[0]), f(c[1] - h[1]), f(c[2] - h[2])};
            p.hi = {f(c[0] + h[0]), f(c[1] + h[1]), f(c[2] + h[2])};
        }
        d.nodes.push_back(p);
        return static_cast<std::uint32_t>(d.nodes.size() - 1);
    };
    auto edge = [&](std::uint32_t p, std::uint32_t c) {
        d.edge_parent.push_back(p);
        d.edge_child.push_back(c);
    };
    const std::uint32_t root = node(0);
    std::vector<std::uint32_t> t(kInstances);
    for (std::uint32_t& k : t) k = node(1);
    const std::uint32_t shared = node(1);
    std::vector<std::uint32_t> a(kGroups);
    for (std::uint32_t& j : a) j = node(1);
    std::vector<std::uint32_t> leaves(kGroups * kLeaves);
    for (std::uint32_t& g : leaves) g = node(3);
    // Edges top down (add_child's cycle check walks the child's subgraph: empty so far).
    for (const std::uint32_t k : t) edge(root, k);
    for (const std::uint32_t k : t) edge(k, shared);
    for (const std::uint32_t j : a) edge(shared, j);
    for (std::size_t j = 0; j < kGroups; ++j)
        for (std::size_t l = 0; l < kLeaves; ++l) edge(a[j], leaves[j * kLeaves + l]);
    return d;
}

const scene_desc& scene() {
    static const scene_desc d = make_scene();
    return d;
}

template <class S>
struct scene_fixture {
    S s;
    std::vector<m4> replacements;
    rng edit_rng{0};
    checksum reference;
    std::size_t reference_count = 0;
    double reference_sum[4] = {};
    const char* error = nullptr;
};

/// The fixture of op Op: its own graph (bounds_edit changes it), built on first use.
template <class Op, class S>
scene_fixture<S>& fixture_for() {
    static const std::unique_ptr<scene_fixture<S>> fx = [] {
        auto p = std::make_unique<scene_fixture<S>>();
        p->error = p->s.build(scene());
        return p;
    }();
    return *fx;
}

/// The checksum of a traversal's sums: x, y and z (w, the count of instances, is checked exactly).
checksum sums_checksum(const double* sum) {
    checksum c;
    c.add_d(sum, 3);
    return c;
}

void set_counters(benchmark::State& st, const pass_stats& ps, double items, const checksum& ref, double recomputed) {
    st.SetItemsProcessed(static_cast<std::int64_t>(items));
    st.counters["per_item"] = benchmark::Counter(items, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    st.counters["checksum"] = benchmark::Counter(ref.sum);
    st.counters["chk_scale"] = benchmark::Counter(ref.scale);
    st.counters["interrupted"] = benchmark::Counter(
        ps.passes ? static_cast<double>(ps.interrupted) / static_cast<double>(ps.passes) : 0.0);
    st.counters["recomputed"] = benchmark::Counter(recomputed);
    st.counters["nodes"] = benchmark::Counter(static_cast<double>(kNodes));
    st.counters["instances"] = benchmark::Counter(static_cast<double>(kVisits));
}

template <class S>
void run_traverse(benchmark::State& st) {
    using Op = ops::scene_traverse_1m;
    scene_fixture<S>& fx = fixture_for<Op, S>();
    if (fx.error) {
        st.SkipWithError(fx.error);
        return;
    }
    S& s = fx.s;
    if (fx.reference_count == 0) {
        fx.reference_count = s.traverse();
        std::memcpy(fx.reference_sum, s.sum(), sizeof fx.reference_sum);
        fx.reference = sums_checksum(fx.reference_sum);
    }
    std::size_t visited = 0;
    const pass_stats ps = timed_passes(st, 1, [](std::size_t) {}, [&] { visited += scene_pass<Op>(s); });
    set_counters(st, ps, static_cast<double>(ps.passes * kVisits), fx.reference, 1.0);
    const double* sum = s.sum();
    if (fx.reference_count != kVisits) {
        st.SkipWithError("the traversal did not visit every instance");
    } else if (!fx.reference.finite) {
        st.SkipWithError("world matrices not finite (NaN/inf computed)");
    } else if (sum[3] != static_cast<double>(kVisits)) {
        st.SkipWithError("world translations' w is not 1");
    } else if (ps.passes != 0 &&
               (visited != ps.passes * kVisits || std::memcmp(sum, fx.reference_sum, sizeof fx.reference_sum) != 0)) {
        st.SkipWithError("timed traversal differs from the reference traversal");
    }
}

template <class S>
void run_collect(benchmark::State& st) {
    using Op = ops::scene_collect_1m;
    scene_fixture<S>& fx = fixture_for<Op, S>();
    if (fx.error) {
        st.SkipWithError(fx.error);
        return;
    }
    S& s = fx.s;
    if (fx.reference_count == 0) {
        (void)s.collect();
        fx.reference = s.instances_checksum(fx.reference_count);
    }
    std::size_t listed = 0;
    const pass_stats ps = timed_passes(
        st, 1, [&](std::size_t) { s.poison_instances(); }, [&] { listed += scene_pass<Op>(s); });
    set_counters(st, ps, static_cast<double>(ps.passes * kVisits), fx.reference, 1.0);
    st.counters["listed"] = benchmark::Counter(static_cast<double>(fx.reference_count));
    std::size_t count = 0;
    const checksum last = s.instances_checksum(count);
    if (fx.reference_count != kLeafInstances) {
        st.SkipWithError("collect_instances did not list every leaf instance");
    } else if (!fx.reference.finite) {
        st.SkipWithError("instance worlds or boxes not finite (NaN/inf computed)");
    } else if (ps.passes != 0 && (listed != ps.passes * kLeafInstances || count != kLeafInstances || !last.finite ||
                                  last.sum != fx.reference.sum || last.scale != fx.reference.scale)) {
        st.SkipWithError("timed collect differs from the reference (poison left unwritten?)");
    }
}

template <class S>
bool apply_edit(scene_fixture<S>& fx, rng& r) {
    const std::size_t leaf = kFirstLeaf + static_cast<std::size_t>(r.next() % (kGroups * kLeaves));
    const m4& m = fx.replacements[static_cast<std::size_t>(r.next() % fx.replacements.size())];
    return fx.s.set_transform(leaf, S::to_matrix(m));
}

template <class S>
void run_bounds_edit(benchmark::State& st) {
    using Op = ops::scene_bounds_edit;
    scene_fixture<S>& fx = fixture_for<Op, S>();
    if (fx.error) {
        st.SkipWithError(fx.error);
        return;
    }
    S& s = fx.s;
    if (fx.replacements.empty()) {
        rng rr = rng_for("scene.replacements");
        for (std::size_t i = 0; i < kReplacements; ++i) fx.replacements.push_back(gen_rigid_mat4(rr));
        rng ref = rng_for("scene.reference_edits");
        for (int k = 0; k < kReferenceEdits; ++k) {
            if (!apply_edit(fx, ref)) {
                fx.error = "set_transform refused";
                st.SkipWithError(fx.error);
                return;
            }
            (void)s.update_bounds();
        }
        fx.reference = s.bounds_checksum();
        fx.edit_rng = rng_for("scene.edits");
    }
    std::size_t recomputed = 0;
    bool refused = false;
    const pass_stats ps = timed_passes(
        st, 1, [&](std::size_t) { refused = !apply_edit(fx, fx.edit_rng) || refused; },
        [&] { recomputed += scene_pass<Op>(s); });
    const double nodes = static_cast<double>(ps.passes * kNodes);
    set_counters(st, ps, static_cast<double>(recomputed), fx.reference,
                 nodes > 0 ? static_cast<double>(recomputed) / nodes : 0.0);
    st.counters["recomputed_nodes"] =
        benchmark::Counter(ps.passes ? static_cast<double>(recomputed) / static_cast<double>(ps.passes) : 0.0);
    if (refused) {
        st.SkipWithError("set_transform refused");
    } else if (!fx.reference.finite) {
        st.SkipWithError("subtree bounds not finite (NaN/inf computed)");
    } else if (ps.passes != 0) {
        if (const char* why = s.verify_bounds()) st.SkipWithError(why);
    }
}

template <class S>
void add_scene() {
    add(ops::scene_traverse_1m::name, impl::kName, run_traverse<S>)->Iterations(fixed_passes(kPassesTraverse));
    if constexpr (S::has_scene_graph_ops) {
        add_xform_only(ops::scene_collect_1m::name, impl::kName, run_collect<S>)
            ->Iterations(fixed_passes(kPassesCollect));
        add_xform_only(ops::scene_bounds_edit::name, impl::kName, run_bounds_edit<S>)
            ->Iterations(fixed_passes(kPassesBoundsEdit));
    }
}

} // namespace

void register_scene_graph() { add_scene<impl::scene_state>(); }

} // namespace bench
