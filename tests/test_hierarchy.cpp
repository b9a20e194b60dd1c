// Conformance: xform/hierarchy.hpp, the flat parent-index transform hierarchy, typed over its
// six Local types (trs, rigid and mat4 locals, float and double). What is proved:
//   - world matrices equal the product of the locals down each node's path, multiplied by hand in
//     long double (tests/support/hierarchy_reference.hpp), for random trees of 3000 nodes (roots,
//     long chains and bushy parts mixed) and chains 256 deep; the free kernel
//     compute_world_matrices over a range is the member update (bitwise where the compiler cannot
//     fuse, else up to FMA contraction) and writes nothing outside its range;
//   - a dirty update() equals a full recompute (mark_all_dirty + update_all on a copy) bitwise,
//     after set_local / set_local_at / set_local_bounds edits and after structural edits; it
//     returns the number of nodes below (or at) an edited local; needs_update and update_worlds;
//   - reparent keep_world keeps the world of the node and its subtree (against the long double
//     reference, with updates pending or not), keep_local keeps the local; reorder_depth_first
//     keeps every world, bound and handle and gives the pre-order the test computes itself;
//     remove of a subtree invalidates its handles and nothing else, remove with lift_children
//     keeps the children's worlds under the grandparent;
//   - world_bounds / subtree_bounds contain every transformed corner and interior point of every
//     local box below, subtree_bounds is exactly the union of the world_bounds below, a single
//     box is tight (the box of its 8 transformed corners), and edits invalidate cached bounds;
//   - points, vectors and normals (inverse transpose) against the world and its inverse applied
//     in long double, and their round trips; singular worlds give empty optionals where documented;
//   - every refused edit (stale, null or never-issued handles, no_index, out-of-range parents,
//     cycles in reparent and assign, not_representable, singular, too_many_nodes) returns its
//     documented status and leaves every array, the size, the slot handles and the pending dirty
//     state exactly as they were (bitwise, and the next update() does what it would have done);
//   - a removed node's handle is refused after its slot is reused (generations), after clear()
//     and after assign();
//   - a chain of 1,000,000 nodes builds, updates, refuses a cycle, reparents its deepest node,
//     lifts a node out of its middle, reorders and bounds its root without recursion.
//
// Seeds: xt::rng streams 7001..7060 (XFORM_TEST_SEED, printed once per run); the tolerances were
// checked against 80 seeds (GCC -O3 -march=x86-64-v3, FMA) and 10 (Clang ASan, no FMA).
//
// Tolerances, in eps of the scalar type, 1.6 to 3 times the worst measured over those seeds
// (printed as "[measured] ..." and recorded as test properties), and why:
//   world matrices   kWorldPerLevel (d + 1), d the node's depth, normwise: the linear part
//                    relative to prod ||A_k||_2 and the translation relative to
//                    sum_k (prod_{m<k} ||A_m||_2) |t_k| (tests/support/hierarchy_reference.hpp).
//                    Each level rounds the local's matrix (the quaternion's rotation: about 1 eps)
//                    and one 4x4-by-affine product (sums of 3 products: 1.5 eps of the norms).
//                    Worst measured per level: 1.65 (trs, rigid), 0.43 (mat4, whose products are
//                    well below the product of the norms).
//   world-keeping    kKeepWorldPerLevel (d_node + d_new_parent + 2) cond(W_new_parent): the local
//   edits            goes through inverse(new parent world) (Gauss-Jordan, error cond eps) and a
//                    TRS / rigid decomposition, then back down the new path; worst 1.34.
//                    lift_children: kWorldPerLevel (d + 1) of the old path (the composed local
//                    is rounded once more, the path is one shorter); worst 0.90.
//   boxes / points   kApplyEps of sum_j |m_ij p_j| + |t_i| per coordinate: three products and
//                    three sums, gamma_3 plus half an eps; worst 1.47.
//   normals, inverse kInverseEps of cond(L) ||L^-1|| |n| for normals, of cond(L) (times
//                    1 + ||L^-1|| |t| in the translation column) for inverse_world * world - I,
//                    of cond(L) |p| + ||L^-1|| |t| for round trips: Gauss-Jordan's forward error
//                    (cond eps) and the rounding of the forward map carried back; worst 2.51.
//   kernel vs member bitwise without FMA; under FMA kFmaEps of |W_parent| |A| per entry (and the
//   / update boxes   face scale for boxes from two call sites): the rotation entries are sums of up
//                    to three terms of magnitude 2 (1/2 + 2 eps each side), the product sums three
//                    more (1/2 + 2), so 8 eps; measured 0 with GCC (both sites contract alike).
//
// Not tested: out_of_memory (no allocation hook; an allocation big enough to fail aborts under
// ASan) and the retirement of a slot after 2^31 reuses.
#include <xform/hierarchy.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <iterator>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "core_support.hpp"
#include "hierarchy_reference.hpp"
#include "xform_test.hpp"

namespace xf = xform;

namespace {

using xf::hierarchy_status;
using xf::no_index;
using xf::node_handle;
using xf::remove_policy;
using xf::reparent_policy;
using xt::ld;
using xt::lmat4;
using xt::lvec3;

constexpr ld kWorldPerLevel = 4;
constexpr ld kKeepWorldPerLevel = 4;
constexpr ld kApplyEps = 3;
constexpr ld kInverseEps = 4;
constexpr ld kFmaEps = 8;

// ---- the six Local types ------------------------------------------------------------------------

template <class L>
struct local_kind;
template <class T>
struct local_kind<xf::trs<T>> {
    static constexpr const char* name = "trs";
};
template <class T>
struct local_kind<xf::rigid<T>> {
    static constexpr const char* name = "rigid";
};
template <class T>
struct local_kind<xf::mat4<T>> {
    static constexpr const char* name = "mat4";
};
template <class L>
std::string local_name() {
    return std::string(local_kind<L>::name) + "<" + xt::type_name<typename L::value_type>() + ">";
}

using Locals = ::testing::Types<xf::trs<float>, xf::trs<double>, xf::rigid<float>, xf::rigid<double>, xf::mat4<float>,
                                xf::mat4<double>>;
struct LocalNames {
    template <class L>
    static std::string GetName(int) {
        return std::string(local_kind<L>::name) + "_" + xt::type_name<typename L::value_type>();
    }
};

#define HIER_TYPED_SUITE(Suite)              \
    template <class L>                       \
    class Suite : public ::testing::Test {}; \
    TYPED_TEST_SUITE(Suite, Locals, LocalNames)

HIER_TYPED_SUITE(HierarchyWorld);
HIER_TYPED_SUITE(HierarchyUpdate);
HIER_TYPED_SUITE(HierarchyEdit);
HIER_TYPED_SUITE(HierarchyBounds);
HIER_TYPED_SUITE(HierarchyTransform);
HIER_TYPED_SUITE(HierarchyBadInput);
HIER_TYPED_SUITE(HierarchyHandles);
XT_TYPED_SUITE(HierarchyScalar);  // float and double: TRS- and mat4-only edges

// ---- generators ---------------------------------------------------------------------------------

std::size_t pick(xt::rng& r, std::size_t n) {
    const std::size_t k = static_cast<std::size_t>(r.uniform(0, static_cast<ld>(n)));
    return k < n ? k : n - 1;
}

/// How random locals are drawn. `similarity`: a uniform scale and no shear, so that products and
/// inverses of worlds stay TRS (world-keeping edits are then representable for every Local).
struct local_opts {
    bool similarity = false;
    ld scale_lo = 0.8L, scale_hi = 1.25L;  // log-uniform per axis
    ld shear = 0.25L;                      // mat4: shear factors uniform in [-shear, shear]
    ld translation = 2;                    // components uniform in [-translation, translation]
};
local_opts chain_opts() {
    local_opts o;
    o.scale_lo = 0.9L;
    o.scale_hi = 1.1L;
    o.shear = 0.05L;
    return o;
}
local_opts similarity_opts() {
    local_opts o;
    o.similarity = true;
    return o;
}

template <class T>
T log_uniform(xt::rng& r, ld lo, ld hi) {
    return static_cast<T>(std::exp(r.uniform(std::log(lo), std::log(hi))));
}
template <class T>
xf::quat<T> positive_w(xf::quat<T> q) {
    return q.w < T(0) ? -q : q;
}

template <class L>
struct maker;
template <class T>
struct maker<xf::trs<T>> {
    static xf::trs<T> make(xt::rng& r, const local_opts& o) {
        xf::trs<T> a;
        a.translation = xt::uniform_vec3<T>(r, -o.translation, o.translation);
        a.rotation = positive_w(xt::random_unit_quat<T>(r));
        if (o.similarity) {
            a.scale = xf::vec3<T>(log_uniform<T>(r, o.scale_lo, o.scale_hi));
        } else {
            const T sx = log_uniform<T>(r, o.scale_lo, o.scale_hi);
            const T sy = log_uniform<T>(r, o.scale_lo, o.scale_hi);
            const T sz = log_uniform<T>(r, o.scale_lo, o.scale_hi);
            a.scale = {sx, sy, sz};
        }
        return a;
    }
};
template <class T>
struct maker<xf::rigid<T>> {
    static xf::rigid<T> make(xt::rng& r, const local_opts& o) {
        xf::rigid<T> a;
        a.rotation = positive_w(xt::random_unit_quat<T>(r));
        a.translation = xt::uniform_vec3<T>(r, -o.translation, o.translation);
        return a;
    }
};
template <class T>
struct maker<xf::mat4<T>> {
    static xf::mat4<T> make(xt::rng& r, const local_opts& o) {
        const xf::trs<T> a = maker<xf::trs<T>>::make(r, o);
        if (o.similarity) return xf::to_mat4(a);
        xf::shear_factors<T> h;
        h.xy = xt::uniform_t<T>(r, -o.shear, o.shear);
        h.xz = xt::uniform_t<T>(r, -o.shear, o.shear);
        h.yx = xt::uniform_t<T>(r, -o.shear, o.shear);
        h.yz = xt::uniform_t<T>(r, -o.shear, o.shear);
        h.zx = xt::uniform_t<T>(r, -o.shear, o.shear);
        h.zy = xt::uniform_t<T>(r, -o.shear, o.shear);
        return xf::to_mat4(a) * xf::shearing(h);
    }
};
template <class L>
L make_local(xt::rng& r, const local_opts& o) {
    return maker<L>::make(r, o);
}

/// A random box: center in [-1, 1]^3, half sizes in [0, 0.6], one axis flat now and then.
template <class T>
xf::aabb<T> random_box(xt::rng& r) {
    const xf::vec3<T> c = xt::uniform_vec3<T>(r, -1, 1);
    xf::vec3<T> e = xt::uniform_vec3<T>(r, 0, 0.6L);
    if (r.uniform() < 0.15L) e[static_cast<int>(pick(r, 3))] = T(0);
    return xf::aabb<T>::from_lo_hi(c - e, c + e);
}

/// Parent indices of a random forest: node k is a root with probability p_root, the child of
/// node k - 1 (growing a chain) with probability p_chain, else the child of a uniform earlier node.
std::vector<std::uint32_t> random_parents(xt::rng& r, std::size_t n, ld p_root, ld p_chain) {
    std::vector<std::uint32_t> p(n, no_index);
    for (std::size_t k = 1; k < n; ++k) {
        const ld u = r.uniform();
        if (u < p_root) continue;
        p[k] = static_cast<std::uint32_t>(u < p_root + p_chain ? k - 1 : pick(r, k));
    }
    return p;
}

/// A hierarchy built by add() in the order given (parents first), with the handles by input index.
template <class L>
struct tree {
    xf::hierarchy<L> h;
    std::vector<node_handle> nodes;
};
template <class L>
tree<L> build(const std::vector<std::uint32_t>& parents, const std::vector<L>& locals) {
    tree<L> t;
    EXPECT_EQ(t.h.reserve(parents.size()), hierarchy_status::ok);
    for (std::size_t k = 0; k < parents.size(); ++k) {
        const node_handle p = parents[k] == no_index ? node_handle{} : t.nodes[parents[k]];
        const xf::hierarchy_result<node_handle> r = t.h.add(locals[k], p);
        EXPECT_TRUE(r.ok()) << "add " << k << ": " << xf::to_string(r.status);
        t.nodes.push_back(r.value);
    }
    return t;
}
/// A random tree of n nodes; each node gets a random local box with probability p_box.
template <class L>
tree<L> random_tree(xt::rng& r, std::size_t n, const local_opts& o, ld p_root = 0.01L, ld p_chain = 0.5L,
                    ld p_box = 0) {
    using T = typename L::value_type;
    const std::vector<std::uint32_t> parents = random_parents(r, n, p_root, p_chain);
    std::vector<L> locals;
    for (std::size_t k = 0; k < n; ++k) locals.push_back(make_local<L>(r, o));
    tree<L> t = build(parents, locals);
    for (std::size_t k = 0; k < n; ++k)
        if (r.uniform() < p_box) {
            EXPECT_EQ(t.h.set_local_bounds(t.nodes[k], random_box<T>(r)), hierarchy_status::ok);
        }
    return t;
}

template <class X>
bool same_bytes(const X& a, const X& b) {
    return std::memcmp(static_cast<const void*>(&a), static_cast<const void*>(&b), sizeof(X)) == 0;
}
template <class X>
bool same_bytes(const X* a, const X* b, std::size_t n) {
    return n == 0 || std::memcmp(static_cast<const void*>(a), static_cast<const void*>(b), n * sizeof(X)) == 0;
}

/// Every parent index is below its child's (the arrays' topological order).
template <class L>
bool parents_first(const xf::hierarchy<L>& h) {
    for (std::size_t i = 0; i < h.size(); ++i) {
        const std::uint32_t p = h.parent_indices()[i];
        if (p != no_index && p >= i) return false;
    }
    return true;
}

/// A fresh full recompute of h: a copy with every node marked dirty and updated.
template <class L>
xf::hierarchy<L> full_recompute(const xf::hierarchy<L>& h) {
    xf::hierarchy<L> c;
    EXPECT_EQ(c.copy_from(h), hierarchy_status::ok);
    c.mark_all_dirty();
    EXPECT_EQ(c.update_all(), c.size());
    return c;
}
/// Worlds and subtree bounds of a and b equal bitwise (same dense order).
template <class L>
::testing::AssertionResult same_worlds_and_bounds(const xf::hierarchy<L>& a, const xf::hierarchy<L>& b) {
    if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes " << a.size() << " != " << b.size();
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!same_bytes(a.world_matrices()[i], b.world_matrices()[i]))
            return ::testing::AssertionFailure() << "world " << i << ":\n"
                                                 << a.world_matrices()[i] << "\n"
                                                 << b.world_matrices()[i];
        if (!same_bytes(a.subtree_bounds_array()[i], b.subtree_bounds_array()[i]))
            return ::testing::AssertionFailure() << "subtree bounds " << i << ": " << a.subtree_bounds_array()[i]
                                                 << " vs " << b.subtree_bounds_array()[i];
    }
    return ::testing::AssertionSuccess();
}

// ---- world errors against the long double paths ----------------------------------------------------

/// Error of one world matrix against the long double product of its path, in eps of T.
template <class L>
ld world_error_eps(const std::uint32_t* parents, const L* locals, const xf::mat4<typename L::value_type>& w,
                   std::size_t i, std::size_t* depth = nullptr) {
    using T = typename L::value_type;
    const xt::path_reference ref = xt::reference_world(parents, locals, i);
    if (depth) *depth = ref.depth;
    return xt::affine_rel_err(ref.world, ref.linear_scale, ref.translation_scale, w) / xt::eps<T>();
}
/// The worst world error per level, e / (depth + 1), over worlds[0 .. n) of the given arrays.
template <class L>
xt::worst_case worst_world_per_level(const std::uint32_t* parents, const L* locals,
                                     const xf::mat4<typename L::value_type>* worlds, std::size_t n,
                                     std::size_t* max_depth = nullptr) {
    xt::worst_case w;
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t d = 0;
        const ld e = world_error_eps(parents, locals, worlds[i], i, &d);
        if (max_depth) *max_depth = std::max(*max_depth, d);
        w.add(e / static_cast<ld>(d + 1), [&] {
            return "node " + std::to_string(i) + " at depth " + std::to_string(d) + ": " + xt::str(e) + " eps";
        });
    }
    return w;
}
template <class L>
xt::worst_case worst_world_per_level(const xf::hierarchy<L>& h, std::size_t* max_depth = nullptr) {
    return worst_world_per_level(h.parent_indices(), h.local_transforms(), h.world_matrices(), h.size(), max_depth);
}

/// The reference of every node by handle slot (so that it survives reordering edits).
template <class L>
std::vector<xt::path_reference> references_by_slot(const xf::hierarchy<L>& h) {
    std::vector<xt::path_reference> r(h.slot_count());
    for (std::size_t i = 0; i < h.size(); ++i)
        r[h.slots()[i]] = xt::reference_world(h.parent_indices(), h.local_transforms(), i);
    return r;
}

// ---- snapshots for the bad-input contract -------------------------------------------------------------

template <class E>
std::vector<unsigned char> bytes_of(const E* p, std::size_t n) {
    std::vector<unsigned char> v(n * sizeof(E));
    if (n != 0) std::memcpy(v.data(), static_cast<const void*>(p), n * sizeof(E));
    return v;
}
/// Everything a caller can observe of a hierarchy, as bytes: the arrays, the size, the slot
/// count, the handles by dense index, the local bounds, needs_update, and index_of of a list of
/// probe handles (live and stale).
struct snapshot {
    std::size_t size = 0, slot_count = 0;
    bool needs_update = false;
    std::vector<unsigned char> parents, locals, worlds, boxes, slots, handles, local_boxes, probes;
};
template <class L>
snapshot take(const xf::hierarchy<L>& h, const std::vector<node_handle>& probes) {
    snapshot s;
    s.size = h.size();
    s.slot_count = h.slot_count();
    s.needs_update = h.needs_update();
    s.parents = bytes_of(h.parent_indices(), h.size());
    s.locals = bytes_of(h.local_transforms(), h.size());
    s.worlds = bytes_of(h.world_matrices(), h.size());
    s.boxes = bytes_of(h.subtree_bounds_array(), h.size());
    s.slots = bytes_of(h.slots(), h.size());
    std::vector<node_handle> hs;
    std::vector<xf::aabb<typename L::value_type>> lb;
    for (std::size_t i = 0; i < h.size(); ++i) {
        hs.push_back(h.handle_at(i));
        lb.push_back(h.local_bounds(h.handle_at(i)).value_or(xf::aabb<typename L::value_type>::infinite()));
    }
    s.handles = bytes_of(hs.data(), hs.size());
    s.local_boxes = bytes_of(lb.data(), lb.size());
    std::vector<std::uint32_t> idx;
    for (const node_handle p : probes) idx.push_back(h.index_of(p));
    s.probes = bytes_of(idx.data(), idx.size());
    return s;
}
::testing::AssertionResult same(const snapshot& a, const snapshot& b) {
    std::string diff;
    if (a.size != b.size) diff += " size";
    if (a.slot_count != b.slot_count) diff += " slot_count";
    if (a.needs_update != b.needs_update) diff += " needs_update";
    if (a.parents != b.parents) diff += " parent_indices";
    if (a.locals != b.locals) diff += " local_transforms";
    if (a.worlds != b.worlds) diff += " world_matrices";
    if (a.boxes != b.boxes) diff += " subtree_bounds_array";
    if (a.slots != b.slots) diff += " slots";
    if (a.handles != b.handles) diff += " handles";
    if (a.local_boxes != b.local_boxes) diff += " local_bounds";
    if (a.probes != b.probes) diff += " index_of(probes)";
    if (diff.empty()) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "changed:" << diff;
}

/// Runs a refused edit on h: it must return `expected` and change nothing, neither now nor in
/// what the next update() does (compared with a copy taken before, updated the same way). One
/// out-of-line body per local type, the edit passed as a std::function: a template per edit
/// lambda inlined the copies, updates and snapshots into every call site (about 40 of them),
/// which took Clang's and GCC's optimizers minutes on this file under the sanitizers.
template <class L>
XT_ONE_SITE void expect_refused_impl(xf::hierarchy<L>& h, const std::vector<node_handle>& probes, hierarchy_status expected,
                                     const char* what, const std::function<hierarchy_status(xf::hierarchy<L>&)>& edit) {
    SCOPED_TRACE(what);
    xf::hierarchy<L> before;
    ASSERT_EQ(before.copy_from(h), hierarchy_status::ok);
    const snapshot s0 = take(h, probes);
    const hierarchy_status got = edit(h);
    EXPECT_EQ(got, expected) << what << ": got " << xf::to_string(got) << ", expected " << xf::to_string(expected);
    EXPECT_TRUE(same(s0, take(h, probes))) << what;
    xf::hierarchy<L> a, b;
    ASSERT_EQ(a.copy_from(h), hierarchy_status::ok);
    ASSERT_EQ(b.copy_from(before), hierarchy_status::ok);
    EXPECT_EQ(a.update(), b.update()) << what << ": the pending update changed";
    EXPECT_TRUE(same(take(a, probes), take(b, probes))) << what << ": after update()";
}
template <class L, class F>
void expect_refused(xf::hierarchy<L>& h, const std::vector<node_handle>& probes, hierarchy_status expected,
                    const char* what, F&& edit) {
    expect_refused_impl<L>(h, probes, expected, what, std::function<hierarchy_status(xf::hierarchy<L>&)>(std::forward<F>(edit)));
}

// =====================================================================================================
// 1. World matrices against long double paths
// =====================================================================================================

TYPED_TEST(HierarchyWorld, RandomTreesMatchLongDoublePaths) {
    using L = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7001);
    tree<L> t = random_tree<L>(r, 3000, local_opts{}, 0.01L, 0.5L);
    EXPECT_EQ(t.h.size(), 3000u);
    EXPECT_TRUE(parents_first(t.h));
    EXPECT_TRUE(t.h.needs_update());
    EXPECT_EQ(t.h.update(), 3000u);
    EXPECT_FALSE(t.h.needs_update());
    std::size_t max_depth = 0;
    const xt::worst_case w = worst_world_per_level(t.h, &max_depth);
    xt::record_measured("world per level, random tree, " + local_name<L>(), w.err);
    EXPECT_LE(w.err, kWorldPerLevel) << w.where;
    EXPECT_GE(max_depth, 10u);  // the tree has real depth
    // Every node's world by handle is the array's entry at the index add() gave it.
    for (std::size_t k = 0; k < t.nodes.size(); ++k) {
        const std::uint32_t i = t.h.index_of(t.nodes[k]);
        ASSERT_EQ(i, k);
        ASSERT_TRUE(same_bytes(*t.h.world(t.nodes[k]), t.h.world_matrices()[i]));
    }
}

TYPED_TEST(HierarchyWorld, ChainsMatchLongDoublePaths) {
    using L = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7002);
    // Four chains of 256 nodes each, interleaved in the arrays (parent index k - 4).
    constexpr std::size_t chains = 4, len = 256;
    std::vector<std::uint32_t> parents(chains * len, no_index);
    std::vector<L> locals;
    for (std::size_t k = 0; k < chains * len; ++k) {
        if (k >= chains) parents[k] = static_cast<std::uint32_t>(k - chains);
        locals.push_back(make_local<L>(r, chain_opts()));
    }
    tree<L> t = build(parents, locals);
    EXPECT_EQ(t.h.update(), chains * len);
    std::size_t max_depth = 0;
    const xt::worst_case w = worst_world_per_level(t.h, &max_depth);
    xt::record_measured("world per level, chains of 256, " + local_name<L>(), w.err);
    EXPECT_LE(w.err, kWorldPerLevel) << w.where;
    EXPECT_EQ(max_depth, len - 1);
    EXPECT_EQ(t.h.depth(t.nodes.back()), len - 1);
}

TYPED_TEST(HierarchyWorld, AssignStoresAnyOrderParentsFirst) {
    using L = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7003);
    constexpr std::size_t n = 1500;
    const std::vector<std::uint32_t> topo = random_parents(r, n, 0.02L, 0.4L);
    // Shuffle the nodes: input position perm[k] holds node k.
    std::vector<std::uint32_t> perm(n);
    for (std::size_t k = 0; k < n; ++k) perm[k] = static_cast<std::uint32_t>(k);
    for (std::size_t k = n; k-- > 1;) std::swap(perm[k], perm[pick(r, k + 1)]);
    std::vector<std::uint32_t> parents(n);
    std::vector<L> locals(n);
    for (std::size_t k = 0; k < n; ++k) {
        parents[perm[k]] = topo[k] == no_index ? no_index : perm[topo[k]];
        locals[perm[k]] = make_local<L>(r, local_opts{});
    }
    xf::hierarchy<L> h;
    std::vector<node_handle> hs(n);
    ASSERT_EQ(h.assign(parents.data(), locals.data(), n, hs.data()), hierarchy_status::ok);
    EXPECT_EQ(h.size(), n);
    EXPECT_TRUE(parents_first(h));
    for (std::size_t k = 0; k < n; ++k) {
        ASSERT_TRUE(h.contains(hs[k])) << k;
        EXPECT_TRUE(same_bytes(*h.local(hs[k]), locals[k])) << k;
        EXPECT_EQ(h.parent(hs[k]), parents[k] == no_index ? node_handle{} : hs[parents[k]]) << k;
    }
    EXPECT_EQ(h.update(), n);
    const xt::worst_case w = worst_world_per_level(h);
    EXPECT_LE(w.err, kWorldPerLevel) << w.where;
    // Input already parents-first is stored as given.
    xf::hierarchy<L> g;
    std::vector<L> topo_locals(n);
    for (std::size_t k = 0; k < n; ++k) topo_locals[k] = locals[perm[k]];
    ASSERT_EQ(g.assign(topo.data(), topo_locals.data(), n, hs.data()), hierarchy_status::ok);
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(g.index_of(hs[k]), k);
    EXPECT_TRUE(same_bytes(g.parent_indices(), topo.data(), n));
    EXPECT_TRUE(same_bytes(g.local_transforms(), topo_locals.data(), n));
    // The same tree built by add() updates to the same worlds, bitwise.
    tree<L> t = build(topo, topo_locals);
    EXPECT_EQ(g.update(), n);
    EXPECT_EQ(t.h.update(), n);
    EXPECT_TRUE(same_worlds_and_bounds(g, t.h));
}

TYPED_TEST(HierarchyWorld, KernelEqualsMemberUpdate) {
    using L = TypeParam;
    using T = typename L::value_type;
    using M = xf::mat4<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7004);
    tree<L> t = random_tree<L>(r, 2000, local_opts{});
    t.h.update();
    const std::size_t n = t.h.size();
    const std::uint32_t* P = t.h.parent_indices();
    const L* A = t.h.local_transforms();
    const M* W = t.h.world_matrices();
    M sentinel;
    for (int c = 0; c < 4; ++c) sentinel[c] = xf::vec4<T>(std::numeric_limits<T>::quiet_NaN());

    // The whole range.
    std::vector<M> w(n, sentinel);
    EXPECT_EQ(xf::compute_world_matrices(P, A, w.data(), 0, n), hierarchy_status::ok);
    if (!xt::kMayFuse) {
        EXPECT_TRUE(same_bytes(w.data(), W, n));
    } else {
        const xt::worst_case e = worst_world_per_level(P, A, w.data(), n);
        EXPECT_LE(e.err, kWorldPerLevel) << e.where;
    }
    // A middle range [first, last): worlds below first are its input, nothing at or past last is written.
    const std::size_t first = n / 3, last = 2 * n / 3;
    std::vector<M> v(W, W + n);
    for (std::size_t i = first; i < n; ++i) v[i] = sentinel;
    EXPECT_EQ(xf::compute_world_matrices(P, A, v.data(), first, last), hierarchy_status::ok);
    EXPECT_TRUE(same_bytes(v.data(), W, first));
    for (std::size_t i = last; i < n; ++i) ASSERT_TRUE(same_bytes(v[i], sentinel)) << "wrote past the range at " << i;
    if (!xt::kMayFuse) {
        EXPECT_TRUE(same_bytes(v.data() + first, W + first, last - first));
    }
    // Node by node from the member's parent worlds: the same expression at another call site.
    std::vector<M> u(n, sentinel);
    ld worst_fma = 0;
    for (std::size_t i = 0; i < n; ++i) {
        lmat4 s = xt::abs_of(xt::local_lmat4(A[i]));
        if (P[i] != no_index) {
            u[P[i]] = W[P[i]];
            s = xt::abs_of(xt::to_lmat4(W[P[i]])) * s;
        }
        ASSERT_EQ(xf::compute_world_matrices(P, A, u.data(), i, i + 1), hierarchy_status::ok);
        std::array<ld, 16> scale{};
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k) {
                scale[static_cast<std::size_t>(c * 4 + k)] = s.c[c][k];
                const ld d = std::fabs(static_cast<ld>(u[i][c][k]) - static_cast<ld>(W[i][c][k]));
                if (d != 0) worst_fma = std::max(worst_fma, d / (s.c[c][k] * xt::eps<T>()));
            }
        XT_EXPECT_EQ_UP_TO_FMA(T, u[i], W[i], scale, kFmaEps);
    }
    xt::record_measured("kernel vs member, one step, " + local_name<L>(), worst_fma);
}

TYPED_TEST(HierarchyWorld, NanPoisonsItsSubtreeOnly) {
    using L = TypeParam;
    using T = typename L::value_type;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7005);
    tree<L> t = random_tree<L>(r, 400, local_opts{}, 0.02L, 0.4L, 0.8L);
    t.h.update();
    const xf::hierarchy<L> clean = full_recompute(t.h);
    const node_handle x = t.h.handle_at(pick(r, 40));  // a node with a subtree, most likely
    L bad = *t.h.local(x);
    if constexpr (std::is_same_v<L, xf::mat4<T>>) {
        bad[3].x = std::numeric_limits<T>::quiet_NaN();
    } else {
        bad.translation.x = std::numeric_limits<T>::quiet_NaN();
    }
    ASSERT_EQ(t.h.set_local(x, bad), hierarchy_status::ok);
    t.h.update();
    bool box_below = false;  // some node of x's subtree has geometry
    for (std::size_t i = 0; i < t.h.size(); ++i) {
        const node_handle y = t.h.handle_at(i);
        box_below = box_below || (t.h.is_ancestor_or_self(x, y) && !xf::is_empty(*t.h.local_bounds(y)));
    }
    EXPECT_TRUE(box_below);
    for (std::size_t i = 0; i < t.h.size(); ++i) {
        const node_handle y = t.h.handle_at(i);
        const bool below = t.h.is_ancestor_or_self(x, y), above = t.h.is_ancestor_or_self(y, x);
        const xf::mat4<T> w = *t.h.world(y);
        if (below) {
            EXPECT_TRUE(std::isnan(w[3].x)) << i;  // NaN in, NaN out
        } else {
            EXPECT_TRUE(same_bytes(w, clean.world_matrices()[i])) << i;
        }
        if (below && !xf::is_empty(*t.h.local_bounds(y))) {
            EXPECT_TRUE(xf::has_nan(*t.h.world_bounds(y))) << i;
        }
        // The subtree boxes of x's ancestors are poisoned too; those of unrelated nodes are not.
        EXPECT_EQ(xf::has_nan(*t.h.subtree_bounds(y)),
                  (above && box_below) || (below && xf::has_nan(*t.h.subtree_bounds(y))))
            << i;
        if (!below && !above) {
            EXPECT_FALSE(xf::has_nan(*t.h.subtree_bounds(y))) << i;
        }
    }
    // A finite local again: everything as before, bitwise.
    ASSERT_EQ(t.h.set_local(x, *clean.local(x)), hierarchy_status::ok);
    t.h.update();
    EXPECT_TRUE(same_worlds_and_bounds(t.h, clean));
}

// =====================================================================================================
// 2. Dirty updates
// =====================================================================================================

/// The number of nodes at or below a node flagged in `edited` (by dense index), walking each
/// node's path up (not the header's forward pass).
template <class L>
std::size_t count_below_edited(const xf::hierarchy<L>& h, const std::vector<char>& edited) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
        for (std::uint32_t q = static_cast<std::uint32_t>(i); q != no_index; q = h.parent_indices()[q]) {
            if (edited[q]) {
                ++count;
                break;
            }
        }
    }
    return count;
}

TYPED_TEST(HierarchyUpdate, DirtyUpdateEqualsFullRecomputeBitwise) {
    using L = TypeParam;
    using T = typename L::value_type;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7010);
    tree<L> t = random_tree<L>(r, 2000, local_opts{}, 0.01L, 0.5L, 0.5L);
    const std::size_t n = t.h.size();
    EXPECT_EQ(t.h.update(), n);
    EXPECT_TRUE(same_worlds_and_bounds(t.h, full_recompute(t.h)));
    for (int round = 0; round < 30; ++round) {
        SCOPED_TRACE("round " + std::to_string(round));
        std::vector<char> edited(n, 0);
        const std::size_t edits = round == 0 ? 0 : 1 + pick(r, round < 15 ? 5 : 60);
        bool any = false;
        for (std::size_t e = 0; e < edits; ++e) {
            const std::size_t i = pick(r, n);
            const ld u = r.uniform();
            if (u < 0.4L) {
                ASSERT_EQ(t.h.set_local(t.h.handle_at(i), make_local<L>(r, local_opts{})), hierarchy_status::ok);
                edited[i] = 1;
            } else if (u < 0.7L) {
                ASSERT_EQ(t.h.set_local_at(i, make_local<L>(r, local_opts{})), hierarchy_status::ok);
                edited[i] = 1;
            } else {
                const xf::aabb<T> b = r.uniform() < 0.2L ? xf::aabb<T>::empty() : random_box<T>(r);
                ASSERT_EQ(t.h.set_local_bounds(t.h.handle_at(i), b), hierarchy_status::ok);
            }
            any = true;
        }
        EXPECT_EQ(t.h.needs_update(), any);
        const xf::hierarchy<L> full = full_recompute(t.h);
        EXPECT_EQ(t.h.update(), count_below_edited(t.h, edited));
        EXPECT_FALSE(t.h.needs_update());
        EXPECT_TRUE(same_worlds_and_bounds(t.h, full));
        EXPECT_EQ(t.h.update(), 0u);  // nothing left
    }
}

TYPED_TEST(HierarchyUpdate, DirtyUpdateAfterStructuralEditsEqualsFullRecompute) {
    using L = TypeParam;
    using T = typename L::value_type;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7011);
    tree<L> t = random_tree<L>(r, 800, similarity_opts(), 0.02L, 0.5L, 0.6L);
    t.h.update();
    for (int round = 0; round < 40; ++round) {
        SCOPED_TRACE("round " + std::to_string(round));
        const std::size_t edits = 1 + pick(r, 4);
        for (std::size_t e = 0; e < edits; ++e) {
            const std::size_t n = t.h.size();
            const node_handle x = t.h.handle_at(pick(r, n));
            const ld u = r.uniform();
            if (u < 0.2L) {
                const xf::hierarchy_result<node_handle> a = t.h.add(make_local<L>(r, similarity_opts()), x);
                ASSERT_TRUE(a.ok());
                ASSERT_EQ(t.h.set_local_bounds(a.value, random_box<T>(r)), hierarchy_status::ok);
            } else if (u < 0.35L && n > 100) {
                ASSERT_EQ(t.h.remove(x, remove_policy::subtree), hierarchy_status::ok);
            } else if (u < 0.5L && n > 100) {
                ASSERT_EQ(t.h.remove(x, remove_policy::lift_children), hierarchy_status::ok);
            } else if (u < 0.8L) {
                node_handle p = t.h.handle_at(pick(r, n));
                if (t.h.is_ancestor_or_self(x, p)) p = node_handle{};
                const reparent_policy policy =
                    r.uniform() < 0.5L ? reparent_policy::keep_world : reparent_policy::keep_local;
                ASSERT_EQ(t.h.reparent(x, p, policy), hierarchy_status::ok);
            } else if (u < 0.9L) {
                ASSERT_EQ(t.h.reorder_depth_first(), hierarchy_status::ok);
            } else {
                ASSERT_EQ(t.h.set_local(x, make_local<L>(r, similarity_opts())), hierarchy_status::ok);
            }
        }
        ASSERT_TRUE(parents_first(t.h));
        const xf::hierarchy<L> full = full_recompute(t.h);
        t.h.update();
        EXPECT_FALSE(t.h.needs_update());
        ASSERT_TRUE(same_worlds_and_bounds(t.h, full));
    }
}

TYPED_TEST(HierarchyUpdate, NeedsUpdateAndCounts) {
    using L = TypeParam;
    using T = typename L::value_type;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7012);
    xf::hierarchy<L> h;
    EXPECT_TRUE(h.empty());
    EXPECT_FALSE(h.needs_update());
    EXPECT_EQ(h.update(), 0u);
    const node_handle a = h.add(make_local<L>(r, local_opts{})).value;
    EXPECT_TRUE(h.needs_update());
    EXPECT_EQ(h.update(), 1u);
    EXPECT_FALSE(h.needs_update());
    const node_handle b = h.add(make_local<L>(r, local_opts{}), a).value;
    const node_handle c = h.add(make_local<L>(r, local_opts{}), b).value;
    const node_handle d = h.add(make_local<L>(r, local_opts{}), a).value;
    EXPECT_EQ(h.update(), 3u);  // only the new nodes
    EXPECT_EQ(h.update(), 0u);
    // Bounds alone: no world is recomputed, but an update is pending.
    ASSERT_EQ(h.set_local_bounds(c, random_box<T>(r)), hierarchy_status::ok);
    EXPECT_TRUE(h.needs_update());
    EXPECT_EQ(h.update(), 0u);
    EXPECT_FALSE(h.needs_update());
    EXPECT_TRUE(same_bytes(*h.subtree_bounds(a), *h.world_bounds(c)));
    // A local: the node and its subtree.
    ASSERT_EQ(h.set_local(b, make_local<L>(r, local_opts{})), hierarchy_status::ok);
    EXPECT_EQ(h.update(), 2u);
    ASSERT_EQ(h.set_local(d, make_local<L>(r, local_opts{})), hierarchy_status::ok);
    ASSERT_EQ(h.set_local(c, make_local<L>(r, local_opts{})), hierarchy_status::ok);
    EXPECT_EQ(h.update(), 2u);
    ASSERT_EQ(h.set_local(a, make_local<L>(r, local_opts{})), hierarchy_status::ok);
    ASSERT_EQ(h.set_local(c, make_local<L>(r, local_opts{})), hierarchy_status::ok);  // below a: counted once
    EXPECT_EQ(h.update(), 4u);
    h.mark_all_dirty();
    EXPECT_TRUE(h.needs_update());
    EXPECT_EQ(h.update(), 4u);
    EXPECT_EQ(h.update_all(), 4u);
    EXPECT_FALSE(h.needs_update());
    // clear(): nothing pending.
    h.clear();
    EXPECT_TRUE(h.empty());
    EXPECT_FALSE(h.needs_update());
    EXPECT_EQ(h.update(), 0u);
}

TYPED_TEST(HierarchyUpdate, UpdateWorldsLeavesBoundsToTheNextUpdate) {
    using L = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7013);
    tree<L> t = random_tree<L>(r, 600, local_opts{}, 0.01L, 0.5L, 0.7L);
    const std::size_t n = t.h.size();
    EXPECT_EQ(t.h.update(), n);
    const std::vector<unsigned char> boxes0 = bytes_of(t.h.subtree_bounds_array(), n);
    std::vector<char> edited(n, 0);
    for (int e = 0; e < 10; ++e) {
        const std::size_t i = pick(r, n);
        ASSERT_EQ(t.h.set_local_at(i, make_local<L>(r, local_opts{})), hierarchy_status::ok);
        edited[i] = 1;
    }
    const xf::hierarchy<L> full = full_recompute(t.h);
    EXPECT_EQ(t.h.update_worlds(), count_below_edited(t.h, edited));
    EXPECT_TRUE(same_bytes(t.h.world_matrices(), full.world_matrices(), n));
    EXPECT_TRUE(t.h.needs_update());                             // bounds pending
    EXPECT_EQ(bytes_of(t.h.subtree_bounds_array(), n), boxes0);  // as of the last update()
    EXPECT_EQ(t.h.update_worlds(), 0u);
    EXPECT_EQ(t.h.update(), 0u);
    EXPECT_FALSE(t.h.needs_update());
    EXPECT_TRUE(same_worlds_and_bounds(t.h, full));
}

// =====================================================================================================
// 3. Reparent, reorder, remove
// =====================================================================================================

/// The handles of the nodes in x's subtree (x included), in dense order.
template <class L>
std::vector<node_handle> subtree_of(const xf::hierarchy<L>& h, node_handle x) {
    std::vector<node_handle> s;
    for (std::size_t i = 0; i < h.size(); ++i)
        if (h.is_ancestor_or_self(x, h.handle_at(i))) s.push_back(h.handle_at(i));
    return s;
}
/// The error of a kept world against the reference of the node's old path, with the scale of the
/// new parent's path added to the translation's (its translation is part of the new product),
/// in eps of T.
template <class T>
ld kept_world_error_eps(const xt::path_reference& old_ref, const xt::path_reference* new_parent, ld linear_ratio,
                        const xf::mat4<T>& w) {
    const ld ts = old_ref.translation_scale + (new_parent ? new_parent->translation_scale * linear_ratio : 0);
    return xt::affine_rel_err(old_ref.world, old_ref.linear_scale, ts, w) / xt::eps<T>();
}

TYPED_TEST(HierarchyEdit, ReparentKeepWorldKeepsTheWorldsOfTheSubtree) {
    using L = TypeParam;
    using T = typename L::value_type;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7020);
    tree<L> base = random_tree<L>(r, 1200, similarity_opts(), 0.02L, 0.3L, 0.3L);
    base.h.update();
    xt::worst_case worst;
    int moved_later = 0;
    for (int trial = 0; trial < 120; ++trial) {
        SCOPED_TRACE("trial " + std::to_string(trial));
        xf::hierarchy<L> h;
        ASSERT_EQ(h.copy_from(base.h), hierarchy_status::ok);
        const std::size_t n = h.size();
        const node_handle x = h.handle_at(pick(r, n));
        node_handle p = h.handle_at(pick(r, n));
        for (int tries = 0; tries < 50 && h.is_ancestor_or_self(x, p); ++tries) p = h.handle_at(pick(r, n));
        if (trial % 10 == 0 || h.is_ancestor_or_self(x, p)) p = node_handle{};
        // Every other trial with updates pending, on the paths of both the node and the new parent:
        // the world-keeping edit must then compose the paths, not read the stale worlds.
        if (trial % 2 == 1) {
            const node_handle xa = h.parent(x).is_null() ? x : h.parent(x);
            ASSERT_EQ(h.set_local(xa, make_local<L>(r, similarity_opts())), hierarchy_status::ok);
            if (!p.is_null()) {
                ASSERT_EQ(h.set_local(p, make_local<L>(r, similarity_opts())), hierarchy_status::ok);
            }
            for (int e = 0; e < 3; ++e)
                ASSERT_EQ(h.set_local_at(pick(r, n), make_local<L>(r, similarity_opts())), hierarchy_status::ok);
        }
        if (!p.is_null() && h.index_of(p) > h.index_of(x)) ++moved_later;
        const std::vector<node_handle> sub = subtree_of(h, x);
        std::vector<xt::path_reference> ref(h.slot_count());  // of the edited state, by slot
        for (const node_handle y : sub)
            ref[y.slot] = xt::reference_world(h.parent_indices(), h.local_transforms(), h.index_of(y));
        if (!p.is_null()) ref[p.slot] = xt::reference_world(h.parent_indices(), h.local_transforms(), h.index_of(p));
        const xf::hierarchy<L> full_before = full_recompute(h);  // the worlds outside the subtree
        const std::vector<node_handle> order_before = [&] {
            std::vector<node_handle> v;
            for (std::size_t i = 0; i < n; ++i) v.push_back(h.handle_at(i));
            return v;
        }();
        const hierarchy_status s = h.reparent(x, p, reparent_policy::keep_world);
        ASSERT_EQ(s, hierarchy_status::ok) << xf::to_string(s);
        EXPECT_EQ(h.parent(x), p);
        EXPECT_EQ(h.size(), n);
        EXPECT_TRUE(parents_first(h));
        h.update();
        // The moved node and its subtree keep their worlds.
        const xt::path_reference* pref = p.is_null() ? nullptr : &ref[p.slot];
        const ld cond = pref ? xt::linear_condition(pref->world) : 1;
        const ld dp = pref ? static_cast<ld>(pref->depth) : 0;
        for (const node_handle y : sub) {
            const xt::path_reference& ry = ref[y.slot];
            const ld e = kept_world_error_eps<T>(ry, pref, ry.linear_scale / ref[x.slot].linear_scale, *h.world(y));
            const ld per = e / ((static_cast<ld>(ry.depth) + dp + 2) * cond);
            worst.add(per, [&] {
                return "trial " + std::to_string(trial) + " slot " + std::to_string(y.slot) + ": " + xt::str(e) +
                       " eps";
            });
        }
        // Every other node: the same world as a full recompute before the edit, bitwise; every
        // handle valid, the others' locals and parents unchanged.
        for (std::size_t k = 0; k < n; ++k) {
            const node_handle y = order_before[k];
            ASSERT_TRUE(h.contains(y));
            if (h.is_ancestor_or_self(x, y)) continue;
            EXPECT_TRUE(same_bytes(*h.world(y), full_before.world_matrices()[k])) << k;
            EXPECT_TRUE(same_bytes(*h.local(y), full_before.local_transforms()[k])) << k;
            EXPECT_EQ(h.parent(y), full_before.parent(y)) << k;
        }
        EXPECT_TRUE(same_worlds_and_bounds(h, full_recompute(h)));
    }
    EXPECT_GE(moved_later, 20);  // the subtree-moving path ran
    xt::record_measured("reparent keep_world per level, " + local_name<L>(), worst.err);
    EXPECT_LE(worst.err, kKeepWorldPerLevel) << worst.where;
}

TYPED_TEST(HierarchyEdit, ReparentKeepLocalKeepsTheLocal) {
    using L = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7021);
    tree<L> t = random_tree<L>(r, 1000, local_opts{}, 0.02L, 0.4L, 0.3L);
    t.h.update();
    // Locals by slot, kept by every keep_local edit.
    std::vector<L> local_by_slot(t.h.slot_count());
    for (std::size_t i = 0; i < t.h.size(); ++i) local_by_slot[t.h.slots()[i]] = t.h.local_transforms()[i];
    for (int trial = 0; trial < 150; ++trial) {
        SCOPED_TRACE("trial " + std::to_string(trial));
        const std::size_t n = t.h.size();
        const node_handle x = t.h.handle_at(pick(r, n));
        node_handle p = t.h.handle_at(pick(r, n));
        for (int tries = 0; tries < 50 && t.h.is_ancestor_or_self(x, p); ++tries) p = t.h.handle_at(pick(r, n));
        if (trial % 10 == 0 || t.h.is_ancestor_or_self(x, p)) p = node_handle{};
        ASSERT_EQ(t.h.reparent(x, p, reparent_policy::keep_local), hierarchy_status::ok);
        EXPECT_EQ(t.h.parent(x), p);
        EXPECT_TRUE(t.h.is_ancestor_or_self(p, x) || p.is_null());
        ASSERT_TRUE(parents_first(t.h));
        if (trial % 15 == 14) {
            t.h.update();
            const xt::worst_case w = worst_world_per_level(t.h);
            EXPECT_LE(w.err, kWorldPerLevel) << w.where;
        }
    }
    for (std::size_t i = 0; i < t.h.size(); ++i)
        EXPECT_TRUE(same_bytes(t.h.local_transforms()[i], local_by_slot[t.h.slots()[i]])) << i;
    t.h.update();
    const xt::worst_case w = worst_world_per_level(t.h);
    xt::record_measured("world per level after 150 keep_local reparents, " + local_name<L>(), w.err);
    EXPECT_LE(w.err, kWorldPerLevel) << w.where;
}

/// The pre-order of h's nodes as handles: roots and children in their dense order, each node
/// followed by its whole subtree (an explicit stack, independent of the header's).
template <class L>
std::vector<node_handle> pre_order(const xf::hierarchy<L>& h) {
    const std::size_t n = h.size();
    std::vector<std::vector<std::uint32_t>> children(n);
    std::vector<std::uint32_t> roots;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t p = h.parent_indices()[i];
        (p == no_index ? roots : children[p]).push_back(static_cast<std::uint32_t>(i));
    }
    std::vector<node_handle> out;
    std::vector<std::uint32_t> stack(roots.rbegin(), roots.rend());
    while (!stack.empty()) {
        const std::uint32_t v = stack.back();
        stack.pop_back();
        out.push_back(h.handle_at(v));
        for (auto it = children[v].rbegin(); it != children[v].rend(); ++it) stack.push_back(*it);
    }
    return out;
}

TYPED_TEST(HierarchyEdit, ReorderDepthFirstKeepsWorldsAndHandles) {
    using L = TypeParam;
    using T = typename L::value_type;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7022);
    tree<L> t = random_tree<L>(r, 1500, local_opts{}, 0.02L, 0.3L, 0.5L);
    // Scramble the dense order a little more: subtrees moved below later nodes.
    for (int k = 0; k < 50; ++k) {
        const node_handle x = t.h.handle_at(pick(r, t.h.size()));
        const node_handle p = t.h.handle_at(pick(r, t.h.size()));
        if (!t.h.is_ancestor_or_self(x, p)) {
            ASSERT_EQ(t.h.reparent(x, p, reparent_policy::keep_local), hierarchy_status::ok);
        }
    }
    t.h.update();
    const std::size_t n = t.h.size();
    const std::vector<node_handle> expected = pre_order(t.h);
    ASSERT_EQ(expected.size(), n);
    struct node_state {
        node_handle handle, parent;
        xf::mat4<T> world;
        xf::aabb<T> box;
        L local;
    };
    std::vector<node_state> before;
    for (std::size_t i = 0; i < n; ++i) {
        const node_handle y = t.h.handle_at(i);
        before.push_back({y, t.h.parent(y), *t.h.world(y), *t.h.subtree_bounds(y), *t.h.local(y)});
    }
    ASSERT_EQ(t.h.reorder_depth_first(), hierarchy_status::ok);
    EXPECT_FALSE(t.h.needs_update());
    EXPECT_EQ(t.h.size(), n);
    EXPECT_TRUE(parents_first(t.h));
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(t.h.handle_at(k), expected[k]) << "pre-order at " << k;
    for (const node_state& s : before) {
        ASSERT_TRUE(t.h.contains(s.handle));
        EXPECT_EQ(t.h.parent(s.handle), s.parent);
        EXPECT_TRUE(same_bytes(*t.h.world(s.handle), s.world));
        EXPECT_TRUE(same_bytes(*t.h.subtree_bounds(s.handle), s.box));
        EXPECT_TRUE(same_bytes(*t.h.local(s.handle), s.local));
    }
    // Every subtree is now the contiguous range after its root.
    std::vector<std::size_t> size_below(n, 1);
    for (std::size_t i = n; i-- > 0;)
        if (t.h.parent_indices()[i] != no_index) size_below[t.h.parent_indices()[i]] += size_below[i];
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = i + 1; k < i + size_below[i]; ++k)
            ASSERT_TRUE(t.h.is_ancestor_or_self(t.h.handle_at(i), t.h.handle_at(k)));
    // A full recompute in the new order gives the same worlds, bitwise.
    EXPECT_EQ(t.h.update_all(), n);
    for (const node_state& s : before) EXPECT_TRUE(same_bytes(*t.h.world(s.handle), s.world));
    // Pending edits move with their nodes: scramble again, edit, reorder, update; then the same
    // edits updated without the reorder give the same worlds and bounds per handle, bitwise.
    for (int k = 0; k < 50; ++k) {
        const node_handle x = t.h.handle_at(pick(r, n));
        const node_handle p = t.h.handle_at(pick(r, n));
        if (!t.h.is_ancestor_or_self(x, p)) {
            ASSERT_EQ(t.h.reparent(x, p, reparent_policy::keep_local), hierarchy_status::ok);
        }
    }
    for (int e = 0; e < 20; ++e)
        ASSERT_EQ(t.h.set_local_at(pick(r, n), make_local<L>(r, local_opts{})), hierarchy_status::ok);
    for (int e = 0; e < 20; ++e)
        ASSERT_EQ(t.h.set_local_bounds(t.h.handle_at(pick(r, n)), random_box<T>(r)), hierarchy_status::ok);
    xf::hierarchy<L> c;
    ASSERT_EQ(c.copy_from(t.h), hierarchy_status::ok);
    ASSERT_EQ(t.h.reorder_depth_first(), hierarchy_status::ok);
    EXPECT_TRUE(t.h.needs_update());
    const std::vector<node_handle> expected2 = pre_order(c);
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(t.h.handle_at(k), expected2[k]) << "pre-order at " << k;
    t.h.update();
    c.update();
    for (std::size_t i = 0; i < n; ++i) {
        const node_handle y = c.handle_at(i);
        ASSERT_TRUE(same_bytes(*t.h.world(y), *c.world(y))) << i;
        ASSERT_TRUE(same_bytes(*t.h.subtree_bounds(y), *c.subtree_bounds(y))) << i;
    }
}

TYPED_TEST(HierarchyEdit, RemoveSubtreeInvalidatesItsHandlesOnly) {
    using L = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7023);
    tree<L> base = random_tree<L>(r, 800, local_opts{}, 0.02L, 0.4L, 0.5L);
    base.h.update();
    for (int trial = 0; trial < 40; ++trial) {
        SCOPED_TRACE("trial " + std::to_string(trial));
        xf::hierarchy<L> h;
        ASSERT_EQ(h.copy_from(base.h), hierarchy_status::ok);
        const std::size_t n = h.size();
        const node_handle x = h.handle_at(pick(r, n));
        const std::vector<node_handle> sub = subtree_of(h, x);
        std::vector<node_handle> kept;
        for (std::size_t i = 0; i < n; ++i)
            if (!h.is_ancestor_or_self(x, h.handle_at(i))) kept.push_back(h.handle_at(i));
        ASSERT_EQ(h.remove(x, remove_policy::subtree), hierarchy_status::ok);
        EXPECT_EQ(h.size(), n - sub.size());
        for (const node_handle y : sub) {
            EXPECT_FALSE(h.contains(y));
            EXPECT_EQ(h.index_of(y), no_index);
            EXPECT_FALSE(h.world(y).has_value());
            EXPECT_EQ(h.set_local(y, L{}), hierarchy_status::invalid_handle);
        }
        // The rest keep their order, parents, locals and worlds; no world is recomputed.
        for (std::size_t k = 0; k < kept.size(); ++k) {
            ASSERT_EQ(h.handle_at(k), kept[k]);
            EXPECT_EQ(h.parent(kept[k]), base.h.parent(kept[k]));
            EXPECT_TRUE(same_bytes(*h.local(kept[k]), *base.h.local(kept[k])));
            EXPECT_TRUE(same_bytes(*h.world(kept[k]), *base.h.world(kept[k])));
        }
        EXPECT_TRUE(parents_first(h));
        EXPECT_EQ(h.update(), 0u);
        EXPECT_TRUE(same_worlds_and_bounds(h, full_recompute(h)));  // the ancestors' bounds shrank
    }
}

TYPED_TEST(HierarchyEdit, RemoveLiftChildrenKeepsTheirWorlds) {
    using L = TypeParam;
    using T = typename L::value_type;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7024);
    tree<L> base = random_tree<L>(r, 800, similarity_opts(), 0.02L, 0.3L, 0.5L);
    base.h.update();
    const std::vector<xt::path_reference> ref = references_by_slot(base.h);
    xt::worst_case worst;
    int lifted = 0;
    for (int trial = 0; trial < 60; ++trial) {
        SCOPED_TRACE("trial " + std::to_string(trial));
        xf::hierarchy<L> h;
        ASSERT_EQ(h.copy_from(base.h), hierarchy_status::ok);
        const std::size_t n = h.size();
        node_handle x = h.handle_at(pick(r, n));
        for (int tries = 0; tries < 20; ++tries) {  // prefer a node with children
            bool has_child = false;
            for (std::size_t i = 0; i < n && !has_child; ++i) has_child = h.parent(h.handle_at(i)) == x;
            if (has_child) break;
            x = h.handle_at(pick(r, n));
        }
        const node_handle gp = h.parent(x);
        const std::vector<node_handle> sub = subtree_of(h, x);
        std::vector<node_handle> children;
        for (const node_handle y : sub)
            if (h.parent(y) == x) children.push_back(y);
        lifted += static_cast<int>(children.size());
        ASSERT_EQ(h.remove(x, remove_policy::lift_children), hierarchy_status::ok);
        EXPECT_EQ(h.size(), n - 1);
        EXPECT_FALSE(h.contains(x));
        for (const node_handle c : children) EXPECT_EQ(h.parent(c), gp);
        EXPECT_TRUE(parents_first(h));
        h.update();
        // The descendants keep their worlds (one more rounded local on their path than before).
        for (const node_handle y : sub) {
            if (y == x) continue;
            const ld e = kept_world_error_eps<T>(ref[y.slot], nullptr, 1, *h.world(y));
            worst.add(e / (static_cast<ld>(ref[y.slot].depth) + 1),
                      [&] { return "slot " + std::to_string(y.slot) + ": " + xt::str(e) + " eps"; });
        }
        // The others keep theirs bitwise.
        for (std::size_t i = 0; i < h.size(); ++i) {
            const node_handle y = h.handle_at(i);
            if (!base.h.is_ancestor_or_self(x, y)) {
                EXPECT_TRUE(same_bytes(*h.world(y), *base.h.world(y)));
            }
        }
        EXPECT_TRUE(same_worlds_and_bounds(h, full_recompute(h)));
    }
    EXPECT_GE(lifted, 40);
    xt::record_measured("remove lift_children per level, " + local_name<L>(), worst.err);
    EXPECT_LE(worst.err, kWorldPerLevel) << worst.where;
}

// =====================================================================================================
// 4. Bounds
// =====================================================================================================

/// The corners and `interior` random points of b.
template <class T>
std::vector<xf::vec3<T>> box_points(xt::rng& r, const xf::aabb<T>& b, int interior) {
    std::vector<xf::vec3<T>> pts;
    for (int k = 0; k < 8; ++k)
        pts.push_back({(k & 1) ? b.hi.x : b.lo.x, (k & 2) ? b.hi.y : b.lo.y, (k & 4) ? b.hi.z : b.lo.z});
    for (int k = 0; k < interior; ++k) {
        xf::vec3<T> p;
        for (int a = 0; a < 3; ++a)
            p[a] = std::min(b.hi[a], std::max(b.lo[a], xt::uniform_t<T>(r, static_cast<ld>(b.lo[a]), static_cast<ld>(b.hi[a]))));
        pts.push_back(p);
    }
    return pts;
}
/// How far (in eps of the per-coordinate rounding scale) the exact image of p under m lies
/// outside `box`: 0 when inside.
template <class T>
ld outside_eps(const xf::aabb<T>& box, const lmat4& m, lvec3 p, lvec3 face_scale) {
    const lvec3 q = xt::apply(m, p, 1);
    ld e = 0;
    for (int a = 0; a < 3; ++a) {
        const ld below = static_cast<ld>(box.lo[a]) - q[a], above = q[a] - static_cast<ld>(box.hi[a]);
        const ld out = std::max(below, above);
        if (out > 0)
            e = std::max(
                e, face_scale[a] > 0 ? out / (face_scale[a] * xt::eps<T>()) : std::numeric_limits<ld>::infinity());
        if (!(q[a] == q[a])) e = std::numeric_limits<ld>::quiet_NaN();
    }
    return e;
}
/// The rounding scale of the faces of transform_box(m, b): sum_j |m_ij| max(|lo_j|, |hi_j|) + |t_i|.
template <class T>
lvec3 face_scale(const lmat4& m, const xf::aabb<T>& b) {
    const lvec3 big = {std::max(std::fabs(static_cast<ld>(b.lo.x)), std::fabs(static_cast<ld>(b.hi.x))),
                       std::max(std::fabs(static_cast<ld>(b.lo.y)), std::fabs(static_cast<ld>(b.hi.y))),
                       std::max(std::fabs(static_cast<ld>(b.lo.z)), std::fabs(static_cast<ld>(b.hi.z)))};
    return xt::apply_scale(m, big, 1);
}
/// The per-coordinate scale of a box for XT_EXPECT_EQ_UP_TO_FMA (lo then hi, each the face scale).
inline std::array<ld, 6> box_fma_scale(lvec3 fs) { return {fs.x, fs.y, fs.z, fs.x, fs.y, fs.z}; }
inline lvec3 max_of(lvec3 a, lvec3 b) { return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)}; }

TYPED_TEST(HierarchyBounds, SubtreeBoundsContainEveryPointBelow) {
    using L = TypeParam;
    using T = typename L::value_type;
    using B = xf::aabb<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7030);
    tree<L> t = random_tree<L>(r, 1000, local_opts{}, 0.02L, 0.4L, 0.7L);
    t.h.update();
    const std::size_t n = t.h.size();
    const std::uint32_t* P = t.h.parent_indices();
    // The union of the own world boxes below each node, accumulated by walking every node's path up.
    std::vector<B> expected(n);
    std::vector<lvec3> expected_scale(n);
    xt::worst_case worst;
    std::size_t points = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const node_handle y = t.h.handle_at(i);
        const B own = *t.h.world_bounds(y);
        const B local = *t.h.local_bounds(y);
        const xf::mat4<T> w = t.h.world_matrices()[i];
        const lmat4 lw = xt::to_lmat4(w);
        const lvec3 fs = face_scale(lw, local);
        XT_EXPECT_EQ_UP_TO_FMA(T, own, xf::transform_box(w, local), box_fma_scale(fs), kFmaEps);
        for (std::uint32_t q = static_cast<std::uint32_t>(i); q != no_index; q = P[q]) {
            expected[q] = xf::merge(expected[q], own);
            expected_scale[q] = max_of(expected_scale[q], fs);
        }
        if (xf::is_empty(local)) {
            EXPECT_TRUE(xf::is_empty(own));
            continue;
        }
        for (const xf::vec3<T>& p : box_points(r, local, 6)) {
            const xf::vec3<T> img = xf::transform_point(w, p);
            for (std::uint32_t q = static_cast<std::uint32_t>(i); q != no_index; q = P[q]) {
                const B& sb = t.h.subtree_bounds_array()[q];
                const ld e = outside_eps(sb, lw, xt::to_ld(p), fs);
                worst.add(e, [&] { return "node " + std::to_string(i) + " in the box of " + std::to_string(q); });
                if (!xt::kMayFuse) {  // the float images are inside exactly: Arvo sums as transform_point does
                    ASSERT_TRUE(xf::contains(sb, img)) << "node " << i << " point " << img << " box " << sb;
                }
                ++points;
            }
        }
    }
    // Exactly the union of the world boxes below (merge is exact; the own boxes of update() and of
    // world_bounds() are one expression at two call sites, so equal up to FMA contraction).
    for (std::size_t i = 0; i < n; ++i)
        XT_EXPECT_EQ_UP_TO_FMA(T, t.h.subtree_bounds_array()[i], expected[i], box_fma_scale(expected_scale[i]),
                               kFmaEps);
    EXPECT_GT(points, 10000u);
    xt::record_measured("subtree bounds, exact image outside the box, " + local_name<L>(), worst.err);
    EXPECT_LE(worst.err, kApplyEps) << worst.where;
}

TYPED_TEST(HierarchyBounds, SingleBoxIsTight) {
    using L = TypeParam;
    using T = typename L::value_type;
    using B = xf::aabb<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7031);
    ld worst = 0;
    for (int trial = 0; trial < 300; ++trial) {
        xf::hierarchy<L> h;
        node_handle p{};
        const int depth = 1 + trial % 6;
        for (int d = 0; d < depth; ++d) p = h.add(make_local<L>(r, local_opts{}), p).value;
        const node_handle root = h.handle_at(0);
        const B local = random_box<T>(r);
        ASSERT_EQ(h.set_local_bounds(p, local), hierarchy_status::ok);
        h.update();
        const B own = *h.world_bounds(p);
        const lmat4 lw = xt::to_lmat4(*h.world(p));
        const lvec3 fs = face_scale(lw, local);
        EXPECT_TRUE(same_bytes(*h.subtree_bounds(root), *h.subtree_bounds(p)));
        XT_EXPECT_EQ_UP_TO_FMA(T, *h.subtree_bounds(p), own, box_fma_scale(fs), kFmaEps);
        lvec3 lo{std::numeric_limits<ld>::infinity(), std::numeric_limits<ld>::infinity(),
                 std::numeric_limits<ld>::infinity()};
        lvec3 hi = -lo;
        for (const xf::vec3<T>& c : box_points(r, local, 0)) {
            const lvec3 q = xt::apply(lw, xt::to_ld(c), 1);
            for (int a = 0; a < 3; ++a) {
                lo[a] = std::min(lo[a], q[a]);
                hi[a] = std::max(hi[a], q[a]);
            }
        }
        for (int a = 0; a < 3; ++a) {
            worst = xt::max_nan(worst, std::fabs(static_cast<ld>(own.lo[a]) - lo[a]) / (fs[a] * xt::eps<T>()));
            worst = xt::max_nan(worst, std::fabs(static_cast<ld>(own.hi[a]) - hi[a]) / (fs[a] * xt::eps<T>()));
        }
    }
    xt::record_measured("single box vs box of its 8 exact corners, " + local_name<L>(), worst);
    EXPECT_LE(worst, kApplyEps);
}

TYPED_TEST(HierarchyBounds, EditsInvalidateCachedBounds) {
    using L = TypeParam;
    using T = typename L::value_type;
    using B = xf::aabb<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7032);
    tree<L> t = random_tree<L>(r, 500, local_opts{}, 0.0L, 0.4L, 0.6L);  // one root
    t.h.update();
    const node_handle root = t.h.handle_at(0);
    const B root0 = *t.h.subtree_bounds(root);
    const node_handle leaf = t.h.handle_at(t.h.size() - 1);
    const B leaf_local = *t.h.local_bounds(leaf);
    // A far box on the last node grows the root's bounds to contain it.
    B far = B::from_lo_hi(xf::vec3<T>(T(900)), xf::vec3<T>(T(901)));
    ASSERT_EQ(t.h.set_local_bounds(leaf, far), hierarchy_status::ok);
    EXPECT_TRUE(same_bytes(*t.h.subtree_bounds(root), root0));  // cached: as of the last update
    t.h.update();
    const B grown = *t.h.subtree_bounds(root), leaf_box = *t.h.world_bounds(leaf);
    for (int a = 0; a < 3; ++a) {  // contains it (up to FMA contraction between the two call sites)
        const ld tol = xt::fma_tol<T>(
            kFmaEps, std::fabs(static_cast<ld>(leaf_box.hi[a])) + std::fabs(static_cast<ld>(leaf_box.lo[a])));
        EXPECT_LE(static_cast<ld>(grown.lo[a]), static_cast<ld>(leaf_box.lo[a]) + tol);
        EXPECT_GE(static_cast<ld>(grown.hi[a]), static_cast<ld>(leaf_box.hi[a]) - tol);
    }
    EXPECT_FALSE(xf::contains(root0, leaf_box));
    EXPECT_TRUE(same_worlds_and_bounds(t.h, full_recompute(t.h)));
    // Putting the old box back restores the old bounds exactly.
    ASSERT_EQ(t.h.set_local_bounds(leaf, leaf_local), hierarchy_status::ok);
    t.h.update();
    EXPECT_TRUE(same_bytes(*t.h.subtree_bounds(root), root0));
    EXPECT_TRUE(same_worlds_and_bounds(t.h, full_recompute(t.h)));
    // A moved ancestor moves the boxes below it; a removed node takes its box away.
    for (int k = 0; k < 20; ++k) {
        const node_handle y = t.h.handle_at(pick(r, t.h.size()));
        const ld u = r.uniform();
        if (u < 0.4L) {
            L l = make_local<L>(r, local_opts{});
            ASSERT_EQ(t.h.set_local(y, l), hierarchy_status::ok);
        } else if (u < 0.6L && y != root) {
            const remove_policy pol = r.uniform() < 0.5L ? remove_policy::subtree : remove_policy::lift_children;
            const hierarchy_status s = t.h.remove(y, pol);
            // A TRS with unequal scales cannot hold most products of two locals (lift_children).
            const bool may_refuse = std::is_same_v<L, xf::trs<T>> && pol == remove_policy::lift_children;
            ASSERT_TRUE(s == hierarchy_status::ok || (may_refuse && s == hierarchy_status::not_representable))
                << xf::to_string(s);
        } else if (u < 0.8L && y != root) {
            const node_handle p = t.h.handle_at(pick(r, t.h.size()));
            if (!t.h.is_ancestor_or_self(y, p)) {
                ASSERT_EQ(t.h.reparent(y, p, reparent_policy::keep_local), hierarchy_status::ok);
            }
        } else {
            ASSERT_EQ(t.h.set_local_bounds(y, random_box<T>(r)), hierarchy_status::ok);
        }
        t.h.update();
        ASSERT_TRUE(same_worlds_and_bounds(t.h, full_recompute(t.h))) << "edit " << k;
    }
}

// =====================================================================================================
// 5. Points, vectors and normals
// =====================================================================================================

TYPED_TEST(HierarchyTransform, PointsVectorsAndNormals) {
    using L = TypeParam;
    using T = typename L::value_type;
    using V = xf::vec3<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7040);
    tree<L> t = random_tree<L>(r, 400, local_opts{}, 0.02L, 0.4L);
    t.h.update();
    ld w_fwd = 0, w_inv = 0, w_nrm = 0, w_trip = 0, w_inv_nrm = 0;
    for (std::size_t i = 0; i < t.h.size(); ++i) {
        const node_handle y = t.h.handle_at(i);
        const lmat4 W = xt::to_lmat4(*t.h.world(y));
        const std::optional<xf::mat4<T>> inv = t.h.inverse_world(y);
        ASSERT_TRUE(inv.has_value()) << i;
        const lmat4 IW = xt::to_lmat4(*inv);
        const xt::lmat3 lin = xt::linear_of(W);
        const xt::lmat3 lin_inv = xt::inverse_of(lin);
        const xt::singular_range sv = xt::singular_values(lin);
        const ld cond = sv.max / sv.min, inv_norm = 1 / sv.min;
        // The inverse world times the world is the identity to within cond eps.
        const lmat4 prod = IW * W;
        const ld t_norm = xt::length(xt::translation_of(W));
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k)
                w_inv = xt::max_nan(w_inv, std::fabs(prod.c[c][k] - (c == k ? 1 : 0)) /
                                               (cond * (c < 3 ? 1 : 1 + inv_norm * t_norm) * xt::eps<T>()));
        for (int s = 0; s < 3; ++s) {
            const V p = xt::uniform_vec3<T>(r, -3, 3), v = xt::uniform_vec3<T>(r, -1, 1), nn = xt::uniform_vec3<T>(r, -1, 1);
            const lvec3 lp = xt::to_ld(p), lv = xt::to_ld(v), ln = xt::to_ld(nn);
            // local -> world: the world matrix applied in long double.
            const V wp = *t.h.local_to_world_point(y, p), wv = *t.h.local_to_world_vector(y, v);
            w_fwd =
                xt::max_nan(w_fwd, xt::vec_rel_err(xt::apply(W, lp, 1), xt::apply_scale(W, lp, 1), wp) / xt::eps<T>());
            w_fwd =
                xt::max_nan(w_fwd, xt::vec_rel_err(xt::apply(W, lv, 0), xt::apply_scale(W, lv, 0), wv) / xt::eps<T>());
            // world -> local: inverse_world applied in long double.
            const V lp2 = *t.h.world_to_local_point(y, p), lv2 = *t.h.world_to_local_vector(y, v);
            w_fwd = xt::max_nan(w_fwd,
                                xt::vec_rel_err(xt::apply(IW, lp, 1), xt::apply_scale(IW, lp, 1), lp2) / xt::eps<T>());
            w_fwd = xt::max_nan(w_fwd,
                                xt::vec_rel_err(xt::apply(IW, lv, 0), xt::apply_scale(IW, lv, 0), lv2) / xt::eps<T>());
            // Round trips: back to p and v within cond eps of the magnitudes on the way.
            const V back_p = *t.h.world_to_local_point(y, wp), back_v = *t.h.world_to_local_vector(y, wv);
            const ld sp = cond * xt::length(lp) + inv_norm * xt::length(xt::translation_of(W)),
                     sv_ = cond * xt::length(lv);
            w_trip = xt::max_nan(w_trip, xt::max_abs_diff(lp, back_p) / (sp * xt::eps<T>()));
            w_trip = xt::max_nan(w_trip, xt::max_abs_diff(lv, back_v) / (sv_ * xt::eps<T>()));
            // Normals: the inverse transpose of the linear part (local -> world), its transpose
            // (world -> local); a normal stays perpendicular to the transformed tangents.
            const V wn = *t.h.local_to_world_normal(y, nn);
            const lvec3 ref_n = xt::transpose(lin_inv) * ln;
            w_nrm = xt::max_nan(w_nrm, xt::max_abs_diff(ref_n, wn) / (cond * inv_norm * xt::length(ln) * xt::eps<T>()));
            const V ln2 = *t.h.world_to_local_normal(y, nn);
            const lvec3 abs_n{std::fabs(ln.x), std::fabs(ln.y), std::fabs(ln.z)};
            const lvec3 nscale = xt::transpose(xt::linear_of(xt::abs_of(W))) * abs_n;  // |L|^T |n|
            w_inv_nrm = xt::max_nan(w_inv_nrm, xt::vec_rel_err(xt::transpose(lin) * ln, nscale, ln2) / xt::eps<T>());
        }
    }
    xt::record_measured("local_to_world / world_to_local vs long double, " + local_name<L>(), w_fwd);
    xt::record_measured("inverse_world * world - I (cond eps), " + local_name<L>(), w_inv);
    xt::record_measured("round trips (cond eps), " + local_name<L>(), w_trip);
    xt::record_measured("local_to_world_normal (cond eps), " + local_name<L>(), w_nrm);
    xt::record_measured("world_to_local_normal, " + local_name<L>(), w_inv_nrm);
    EXPECT_LE(w_fwd, kApplyEps);
    EXPECT_LE(w_inv, kInverseEps);
    EXPECT_LE(w_trip, kInverseEps);
    EXPECT_LE(w_nrm, kInverseEps);
    EXPECT_LE(w_inv_nrm, kApplyEps);
}

/// A local that flattens space (a zero scale): TRS and matrix locals; rigid has none.
template <class T>
xf::trs<T> singular_trs() {
    xf::trs<T> a;
    a.scale = {T(2), T(0), T(1)};
    a.translation = {T(1), T(2), T(3)};
    return a;
}
template <class L>
L singular_local() {
    if constexpr (std::is_same_v<L, xf::trs<typename L::value_type>>) {
        return singular_trs<typename L::value_type>();
    } else {
        return xf::to_mat4(singular_trs<typename L::value_type>());
    }
}
template <class L>
void check_singular_world() {
    using T = typename L::value_type;
    using V = xf::vec3<T>;
    xf::hierarchy<L> h;
    const node_handle a = h.add(singular_local<L>()).value;
    const node_handle b = h.add(L{}, a).value;
    h.update();
    const V p(T(1), T(1), T(1));
    for (const node_handle y : {a, b}) {
        EXPECT_FALSE(h.inverse_world(y).has_value());
        EXPECT_FALSE(h.world_to_local_point(y, p).has_value());
        EXPECT_FALSE(h.world_to_local_vector(y, p).has_value());
        EXPECT_FALSE(h.local_to_world_normal(y, p).has_value());
        // Defined without an inverse: the forward maps and the transpose.
        EXPECT_EQ(*h.local_to_world_point(y, p), V(T(3), T(2), T(4)));
        EXPECT_EQ(*h.local_to_world_vector(y, p), V(T(2), T(0), T(1)));
        EXPECT_EQ(*h.world_to_local_normal(y, p), V(T(2), T(0), T(1)));
    }
    // keep_world under a singular parent is refused; keep_local is not.
    const node_handle c = h.add(L{}).value;
    h.update();
    const std::vector<node_handle> probes = {a, b, c};
    expect_refused(h, probes, hierarchy_status::singular, "reparent keep_world under a singular parent",
                   [&](xf::hierarchy<L>& g) { return g.reparent(c, a, reparent_policy::keep_world); });
    EXPECT_EQ(h.reparent(c, a, reparent_policy::keep_local), hierarchy_status::ok);
}
TYPED_TEST(HierarchyScalar, SingularWorldsHaveNoInverseMaps) {
    SCOPED_TRACE(xt::seed_trace());
    {
        SCOPED_TRACE("trs");
        check_singular_world<xf::trs<TypeParam>>();
    }
    {
        SCOPED_TRACE("mat4");
        check_singular_world<xf::mat4<TypeParam>>();
    }
}

// =====================================================================================================
// 6. Bad input: refused edits change nothing
// =====================================================================================================

/// A hierarchy with some removed nodes (stale handles), boxes, and optionally pending edits.
template <class L>
struct bad_input_fixture {
    tree<L> t;
    std::vector<node_handle> stale, probes;
};
template <class L>
bad_input_fixture<L> make_bad_input_fixture(xt::rng& r, bool pending) {
    bad_input_fixture<L> f;
    f.t = random_tree<L>(r, 300, local_opts{}, 0.02L, 0.5L, 0.5L);
    for (int k = 0; k < 5; ++k) {
        const node_handle x = f.t.h.handle_at(f.t.h.size() - 1 - pick(r, 20));
        for (const node_handle y : subtree_of(f.t.h, x)) f.stale.push_back(y);
        EXPECT_EQ(f.t.h.remove(x, remove_policy::subtree), hierarchy_status::ok);
    }
    f.t.h.update();
    if (pending) {
        for (int k = 0; k < 10; ++k)
            EXPECT_EQ(f.t.h.set_local_at(pick(r, f.t.h.size()), make_local<L>(r, local_opts{})), hierarchy_status::ok);
        EXPECT_EQ(f.t.h.set_local_bounds(f.t.h.handle_at(pick(r, f.t.h.size())), random_box<typename L::value_type>(r)),
                  hierarchy_status::ok);
    }
    f.probes = f.stale;
    for (std::size_t i = 0; i < f.t.h.size(); ++i) f.probes.push_back(f.t.h.handle_at(i));
    return f;
}

TYPED_TEST(HierarchyBadInput, RefusedEditsChangeNothing) {
    using L = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7050);
    for (const bool pending : {false, true}) {
        SCOPED_TRACE(pending ? "with updates pending" : "updated");
        bad_input_fixture<L> f = make_bad_input_fixture<L>(r, pending);
        xf::hierarchy<L>& h = f.t.h;
        ASSERT_FALSE(f.stale.empty());
        const node_handle stale = f.stale[0];
        const node_handle root = h.handle_at(0);
        const node_handle live = h.handle_at(h.size() / 2);
        const node_handle never{static_cast<std::uint32_t>(h.slot_count() + 3), 1};
        const node_handle even_gen{live.slot, live.generation + 1};  // generations of free slots are even
        const node_handle future{live.slot, live.generation + 2};    // not issued yet
        const node_handle zero_gen{0, 0};
        const node_handle no_index_slot{no_index, 1};  // as null as the null handle
        const L l = make_local<L>(r, local_opts{});
        const auto& P = f.probes;
        // Handles that name no live node.
        for (const node_handle bad : {stale, never, even_gen, future, zero_gen, no_index_slot, node_handle{}}) {
            const std::string s = "handle {" + std::to_string(bad.slot) + ", " + std::to_string(bad.generation) + "}";
            SCOPED_TRACE(s);
            EXPECT_FALSE(h.contains(bad));
            EXPECT_EQ(h.index_of(bad), no_index);
            expect_refused(h, P, hierarchy_status::invalid_handle, "set_local",
                           [&](xf::hierarchy<L>& g) { return g.set_local(bad, l); });
            expect_refused(h, P, hierarchy_status::invalid_handle, "set_local_bounds", [&](xf::hierarchy<L>& g) {
                return g.set_local_bounds(bad, xf::aabb<typename L::value_type>::infinite());
            });
            expect_refused(h, P, hierarchy_status::invalid_handle, "remove subtree",
                           [&](xf::hierarchy<L>& g) { return g.remove(bad, remove_policy::subtree); });
            expect_refused(h, P, hierarchy_status::invalid_handle, "remove lift_children",
                           [&](xf::hierarchy<L>& g) { return g.remove(bad, remove_policy::lift_children); });
            for (const reparent_policy pol : {reparent_policy::keep_world, reparent_policy::keep_local}) {
                expect_refused(h, P, hierarchy_status::invalid_handle, "reparent bad node",
                               [&](xf::hierarchy<L>& g) { return g.reparent(bad, live, pol); });
                if (!bad.is_null())
                    expect_refused(h, P, hierarchy_status::invalid_parent, "reparent under a bad parent",
                                   [&](xf::hierarchy<L>& g) { return g.reparent(live, bad, pol); });
            }
            if (!bad.is_null()) {
                expect_refused(h, P, hierarchy_status::invalid_parent, "add under a bad parent",
                               [&](xf::hierarchy<L>& g) {
                                   const xf::hierarchy_result<node_handle> a = g.add(l, bad);
                                   EXPECT_TRUE(a.value.is_null());
                                   EXPECT_FALSE(a.ok());
                                   EXPECT_FALSE(static_cast<bool>(a));
                                   return a.status;
                               });
            }
        }
        // Dense indices out of range.
        for (const std::size_t i :
             {h.size(), h.size() + 1, std::size_t{no_index}, std::numeric_limits<std::size_t>::max()})
            expect_refused(h, P, hierarchy_status::invalid_handle, "set_local_at out of range",
                           [&](xf::hierarchy<L>& g) { return g.set_local_at(i, l); });
        // Cycles: a node under itself or under any of its descendants, before or after it in the arrays.
        std::size_t proper_descendants = 0;
        for (const node_handle x : {root, live, h.handle_at(1), h.parent(h.handle_at(h.size() - 1))}) {
            if (x.is_null()) continue;                              // the last node may be a root
            const std::vector<node_handle> sub = subtree_of(h, x);  // x first, the deepest-last node last
            std::vector<node_handle> targets = {sub.front(), sub.back()};
            if (sub.size() > 1) targets.push_back(sub[1]);
            for (int k = 0; k < 6; ++k) targets.push_back(sub[pick(r, sub.size())]);
            for (const node_handle d : targets) {
                proper_descendants += d == x ? 0u : 1u;
                for (const reparent_policy pol : {reparent_policy::keep_world, reparent_policy::keep_local})
                    expect_refused(h, P, hierarchy_status::cycle, "reparent under a descendant or itself",
                                   [&](xf::hierarchy<L>& g) { return g.reparent(x, d, pol); });
            }
        }
        EXPECT_GE(proper_descendants, 10u);
        // Too many nodes.
        expect_refused(h, P, hierarchy_status::too_many_nodes, "reserve beyond max_size",
                       [&](xf::hierarchy<L>& g) { return g.reserve(xf::hierarchy<L>::max_size() + 1); });
    }
}

TYPED_TEST(HierarchyBadInput, AssignRefusalsChangeNothing) {
    using L = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7051);
    bad_input_fixture<L> f = make_bad_input_fixture<L>(r, true);
    xf::hierarchy<L>& h = f.t.h;
    constexpr std::size_t n = 50;
    const std::vector<std::uint32_t> good = [&] {
        std::vector<std::uint32_t> g = random_parents(r, n, 0.1L, 0.5L);
        g[1] = 0;  // node 0 has a descendant
        return g;
    }();
    std::vector<L> locals;
    for (std::size_t k = 0; k < n; ++k) locals.push_back(make_local<L>(r, local_opts{}));
    struct bad_case {
        const char* what;
        std::vector<std::uint32_t> parents;
        hierarchy_status expected;
    };
    std::vector<bad_case> cases;
    auto with = [&](std::initializer_list<std::pair<std::size_t, std::uint32_t>> changes) {
        std::vector<std::uint32_t> p = good;
        for (const auto& c : changes) p[c.first] = c.second;
        return p;
    };
    cases.push_back(
        {"parent index == count", with({{7, static_cast<std::uint32_t>(n)}}), hierarchy_status::invalid_parent});
    cases.push_back({"parent index far out of range", with({{n - 1, 1000000u}}), hierarchy_status::invalid_parent});
    cases.push_back({"parent index no_index - 1", with({{0, no_index - 1}}), hierarchy_status::invalid_parent});
    cases.push_back({"node its own parent", with({{10, 10u}}), hierarchy_status::cycle});
    cases.push_back({"root its own parent", with({{0, 0u}}), hierarchy_status::cycle});
    cases.push_back({"two-cycle", with({{20, 21u}, {21, 20u}}), hierarchy_status::cycle});
    cases.push_back({"three-cycle at the end",
                     with({{n - 3, static_cast<std::uint32_t>(n - 1)},
                           {n - 1, static_cast<std::uint32_t>(n - 2)},
                           {n - 2, static_cast<std::uint32_t>(n - 3)}}),
                     hierarchy_status::cycle});
    {
        // Node 0 under the deepest node of its own tree.
        std::size_t deepest = 0, best = 0;
        for (std::size_t k = 1; k < n; ++k) {
            std::size_t d = 0;
            std::uint32_t q = static_cast<std::uint32_t>(k);
            while (q != 0 && q != no_index) q = good[q], ++d;
            if (q == 0 && d > best) best = d, deepest = k;
        }
        ASSERT_GE(best, 1u);
        cases.push_back({"a root under the deepest node of its own tree",
                         with({{0, static_cast<std::uint32_t>(deepest)}}), hierarchy_status::cycle});
    }
    {
        std::vector<std::uint32_t> all(n);  // every node the parent of the previous one: one big cycle
        for (std::size_t k = 0; k < n; ++k) all[k] = static_cast<std::uint32_t>((k + 1) % n);
        cases.push_back({"one cycle through every node", all, hierarchy_status::cycle});
    }
    for (const bad_case& c : cases) {
        std::vector<node_handle> out(n, node_handle{});
        expect_refused(h, f.probes, c.expected, c.what,
                       [&](xf::hierarchy<L>& g) { return g.assign(c.parents.data(), locals.data(), n, out.data()); });
        for (const node_handle o : out) EXPECT_TRUE(o.is_null()) << c.what << ": handles_out written";
    }
    // The good input is taken: it replaces the contents and every old handle is refused.
    std::vector<node_handle> out(n);
    ASSERT_EQ(h.assign(good.data(), locals.data(), n, out.data()), hierarchy_status::ok);
    EXPECT_EQ(h.size(), n);
    for (const node_handle p : f.probes) {
        bool reissued = false;
        for (const node_handle o : out) reissued = reissued || o == p;
        EXPECT_FALSE(reissued);
        EXPECT_FALSE(h.contains(p));
    }
    // Zero nodes: an empty hierarchy.
    ASSERT_EQ(h.assign(nullptr, nullptr, 0), hierarchy_status::ok);
    EXPECT_TRUE(h.empty());
}

TYPED_TEST(HierarchyBadInput, QueriesWithBadHandlesAreEmpty) {
    using L = TypeParam;
    using T = typename L::value_type;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7052);
    bad_input_fixture<L> f = make_bad_input_fixture<L>(r, false);
    const xf::hierarchy<L>& h = f.t.h;
    const node_handle live = h.handle_at(1);
    const xf::vec3<T> v(T(1), T(2), T(3));
    for (const node_handle bad : {f.stale[0], f.stale.back(), node_handle{}, node_handle{no_index, 1},
                                  node_handle{0, 0}, node_handle{static_cast<std::uint32_t>(h.slot_count()), 1}}) {
        EXPECT_FALSE(h.contains(bad));
        EXPECT_EQ(h.index_of(bad), no_index);
        EXPECT_EQ(h.parent(bad), node_handle{});
        EXPECT_FALSE(h.depth(bad).has_value());
        EXPECT_FALSE(h.is_ancestor_or_self(bad, live));
        EXPECT_FALSE(h.is_ancestor_or_self(live, bad));
        EXPECT_FALSE(h.is_ancestor_or_self(bad, bad));
        EXPECT_FALSE(h.local(bad).has_value());
        EXPECT_FALSE(h.local_bounds(bad).has_value());
        EXPECT_FALSE(h.world(bad).has_value());
        EXPECT_FALSE(h.inverse_world(bad).has_value());
        EXPECT_FALSE(h.local_to_world_point(bad, v).has_value());
        EXPECT_FALSE(h.local_to_world_vector(bad, v).has_value());
        EXPECT_FALSE(h.local_to_world_normal(bad, v).has_value());
        EXPECT_FALSE(h.world_to_local_point(bad, v).has_value());
        EXPECT_FALSE(h.world_to_local_vector(bad, v).has_value());
        EXPECT_FALSE(h.world_to_local_normal(bad, v).has_value());
        EXPECT_FALSE(h.world_bounds(bad).has_value());
        EXPECT_FALSE(h.subtree_bounds(bad).has_value());
    }
    EXPECT_EQ(h.handle_at(h.size()), node_handle{});
    EXPECT_EQ(h.handle_at(no_index), node_handle{});
    EXPECT_TRUE(h.handle_at(no_index).is_null());
    EXPECT_EQ(h.parent(h.handle_at(0)), node_handle{});  // a root's parent: the null handle
    EXPECT_TRUE(h.is_ancestor_or_self(live, live));
    for (std::size_t i = 0; i < h.size(); ++i) ASSERT_EQ(h.index_of(h.handle_at(i)), i);
}

TYPED_TEST(HierarchyBadInput, KernelStopsAtAParentNotBelow) {
    using L = TypeParam;
    using T = typename L::value_type;
    using M = xf::mat4<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7053);
    constexpr std::size_t n = 10;
    std::vector<L> locals;
    for (std::size_t k = 0; k < n; ++k) locals.push_back(make_local<L>(r, local_opts{}));
    M sentinel;
    for (int c = 0; c < 4; ++c) sentinel[c] = xf::vec4<T>(T(-7));
    for (const std::uint32_t bad :
         {std::uint32_t{6}, std::uint32_t{7}, std::uint32_t{9}, std::uint32_t{10}, no_index - 1}) {
        std::vector<std::uint32_t> parents = {no_index, 0, 1, 1, no_index, 4, bad, 6, 7, 0};
        std::vector<M> w(n, sentinel);
        EXPECT_EQ(xf::compute_world_matrices(parents.data(), locals.data(), w.data(), 0, n),
                  hierarchy_status::invalid_parent)
            << "parent " << bad << " of node 6";
        for (std::size_t i = 0; i < 6; ++i) EXPECT_FALSE(same_bytes(w[i], sentinel)) << i;
        for (std::size_t i = 6; i < n; ++i)
            EXPECT_TRUE(same_bytes(w[i], sentinel)) << i << " written after the refusal";
    }
    // An empty range does nothing and succeeds.
    std::vector<M> w(n, sentinel);
    const std::vector<std::uint32_t> parents(n, 3);
    EXPECT_EQ(xf::compute_world_matrices(parents.data(), locals.data(), w.data(), 2, 2), hierarchy_status::ok);
    for (const M& m : w) EXPECT_TRUE(same_bytes(m, sentinel));
}

TEST(HierarchyStatus, ToStringNamesEveryStatus) {
    const std::pair<hierarchy_status, const char*> all[] = {
        {hierarchy_status::ok, "ok"},
        {hierarchy_status::invalid_handle, "invalid_handle"},
        {hierarchy_status::invalid_parent, "invalid_parent"},
        {hierarchy_status::cycle, "cycle"},
        {hierarchy_status::not_representable, "not_representable"},
        {hierarchy_status::singular, "singular"},
        {hierarchy_status::out_of_memory, "out_of_memory"},
        {hierarchy_status::too_many_nodes, "too_many_nodes"},
    };
    std::set<std::string> names;
    for (const auto& s : all) {
        const char* name = xf::to_string(s.first);
        ASSERT_NE(name, nullptr);
        EXPECT_STRNE(name, "");
        EXPECT_STREQ(name, s.second);
        names.insert(name);
    }
    EXPECT_EQ(names.size(), std::size(all));
    static_assert(xf::to_string(hierarchy_status::cycle)[0] == 'c', "to_string is constexpr");
    const xf::hierarchy_result<int> ok{3, hierarchy_status::ok}, bad{0, hierarchy_status::cycle};
    EXPECT_TRUE(ok.ok());
    EXPECT_TRUE(static_cast<bool>(ok));
    EXPECT_FALSE(bad.ok());
    EXPECT_FALSE(static_cast<bool>(bad));
}

// TRS-only refusals: world-keeping edits whose local would be sheared.
TYPED_TEST(HierarchyScalar, TrsRefusesShearedWorldKeepingEdits) {
    using T = TypeParam;
    using L = xf::trs<T>;
    SCOPED_TRACE(xt::seed_trace());
    xf::hierarchy<L> h;
    L stretched;  // scale (1, 3, 1): a rotated child under it is sheared in its frame
    stretched.scale = {T(1), T(3), T(1)};
    stretched.translation = {T(1), T(0), T(0)};
    L turned;
    turned.rotation = xf::quat_from_axis_angle(xf::vec3<T>(T(0), T(0), T(1)), T(0.7));
    turned.translation = {T(0), T(1), T(0)};
    const node_handle a = h.add(stretched).value;
    const node_handle b = h.add(turned).value;
    const node_handle c = h.add(turned, a).value;
    const node_handle d = h.add(L{}, c).value;
    h.update();
    const std::vector<node_handle> probes = {a, b, c, d};
    for (const bool pending : {false, true}) {
        if (pending) {
            ASSERT_EQ(h.set_local(d, turned), hierarchy_status::ok);
        }
        expect_refused(h, probes, hierarchy_status::not_representable, "reparent keep_world, sheared local",
                       [&](xf::hierarchy<L>& g) { return g.reparent(b, a, reparent_policy::keep_world); });
        expect_refused(h, probes, hierarchy_status::not_representable, "reparent keep_world to a root, sheared world",
                       [&](xf::hierarchy<L>& g) { return g.reparent(c, node_handle{}, reparent_policy::keep_world); });
        expect_refused(h, probes, hierarchy_status::not_representable, "remove lift_children, sheared product",
                       [&](xf::hierarchy<L>& g) { return g.remove(a, remove_policy::lift_children); });
    }
    // Without the shear, the same edits are taken.
    xf::hierarchy<L> g;
    L uniform = stretched;
    uniform.scale = xf::vec3<T>(T(3));
    const node_handle ga = g.add(uniform).value;
    const node_handle gb = g.add(turned).value;
    const node_handle gc = g.add(turned, ga).value;
    g.update();
    EXPECT_EQ(g.reparent(gb, ga, reparent_policy::keep_world), hierarchy_status::ok);
    EXPECT_EQ(g.remove(ga, remove_policy::lift_children), hierarchy_status::ok);
    EXPECT_TRUE(g.parent(gc).is_null());
    EXPECT_TRUE(g.parent(gb).is_null());
}

// A zero scale is a TRS too: a flattened node (scale (2, 0, 1)) moves with keep_world, to a root
// and under a turned parent, and keeps its world (the decomposition reports `singular`, but its
// parts give the matrix back); its flattened world stays flat. A sheared singular world is still
// refused.
TYPED_TEST(HierarchyScalar, TrsZeroScaleWorldKeepingEditsAreTaken) {
    using T = TypeParam;
    using L = xf::trs<T>;
    SCOPED_TRACE(xt::seed_trace());
    xf::hierarchy<L> h;
    L turned;
    turned.rotation = xf::quat_from_axis_angle(xf::vec3<T>(T(0), T(0), T(1)), T(0.5));
    turned.translation = {T(1), T(2), T(0)};
    L flat;
    flat.scale = {T(2), T(0), T(1)};
    flat.translation = {T(1), T(2), T(3)};
    const node_handle p = h.add(L{}).value;
    const node_handle q = h.add(turned).value;
    const node_handle a = h.add(flat, p).value;
    h.update();
    const xf::mat4<T> before = *h.world(a);
    ASSERT_EQ(h.reparent(a, node_handle{}, reparent_policy::keep_world), hierarchy_status::ok);
    h.update();
    EXPECT_TRUE(xf::approx_equal(*h.world(a), before, 8)) << "to a root";
    EXPECT_EQ(h.local(a)->scale.y, T(0));
    ASSERT_EQ(h.reparent(a, q, reparent_policy::keep_world), hierarchy_status::ok);
    h.update();
    EXPECT_TRUE(xf::approx_equal(*h.world(a), before, 8)) << "under a turned parent";
    EXPECT_EQ(h.world(a)->operator[](1).x, T(0));  // the y column of a flattened world stays 0
    // Sheared and singular: scale (2, 1, 0), turned, under a non-uniform parent: the world's
    // x and y columns are not perpendicular (a zero column alone would be a TRS); refused.
    L stretched;
    stretched.scale = {T(1), T(3), T(1)};
    L flat_turned = flat;
    flat_turned.scale = {T(2), T(1), T(0)};
    flat_turned.rotation = turned.rotation;
    const node_handle s = h.add(stretched).value;
    const node_handle b = h.add(flat_turned, s).value;
    h.update();
    expect_refused(h, {p, q, a, s, b}, hierarchy_status::not_representable, "reparent keep_world, sheared singular world",
                   [&](xf::hierarchy<L>& g) { return g.reparent(b, node_handle{}, reparent_policy::keep_world); });
}

// =====================================================================================================
// 8. Handles and generations
// =====================================================================================================

TYPED_TEST(HierarchyHandles, RemovedHandlesStayRefusedAfterReuse) {
    using L = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(7060);
    xf::hierarchy<L> h;
    const node_handle root = h.add(make_local<L>(r, local_opts{})).value;
    std::vector<node_handle> dead;
    node_handle x = h.add(make_local<L>(r, local_opts{}), root).value;
    const std::uint32_t slot = x.slot;
    for (int cycle = 0; cycle < 1000; ++cycle) {
        ASSERT_EQ(h.remove(x), hierarchy_status::ok);
        dead.push_back(x);
        const node_handle y = h.add(make_local<L>(r, local_opts{}), root).value;
        ASSERT_EQ(y.slot, slot) << "the freed slot is reused";
        ASSERT_NE(y.generation, x.generation);
        ASSERT_TRUE(h.contains(y));
        x = y;
    }
    EXPECT_EQ(h.slot_count(), 2u);
    h.update();
    const std::vector<node_handle> probes = {root, x};
    for (std::size_t k = 0; k < dead.size(); k += 97) {
        const node_handle d = dead[k];
        EXPECT_FALSE(h.contains(d));
        EXPECT_FALSE(h.world(d).has_value());
        expect_refused(h, probes, hierarchy_status::invalid_handle, "set_local on a reused slot's old handle",
                       [&](xf::hierarchy<L>& g) { return g.set_local(d, L{}); });
        expect_refused(h, probes, hierarchy_status::invalid_handle, "remove on a reused slot's old handle",
                       [&](xf::hierarchy<L>& g) { return g.remove(d); });
        expect_refused(h, probes, hierarchy_status::invalid_parent, "add under a reused slot's old handle",
                       [&](xf::hierarchy<L>& g) { return g.add(L{}, d).status; });
    }
    // clear(): every handle refused, also once the slots are reused.
    const node_handle before_clear = x;
    h.clear();
    EXPECT_FALSE(h.contains(root));
    EXPECT_FALSE(h.contains(before_clear));
    const node_handle n1 = h.add(L{}).value;
    const node_handle n2 = h.add(L{}, n1).value;
    EXPECT_TRUE(h.contains(n1) && h.contains(n2));
    EXPECT_LE(h.slot_count(), 2u);  // slots reused
    EXPECT_FALSE(h.contains(root));
    EXPECT_FALSE(h.contains(before_clear));
    EXPECT_EQ(h.set_local(root, L{}), hierarchy_status::invalid_handle);
    // Subtree removal frees many slots: none of their old handles comes back to life.
    std::vector<node_handle> sub;
    node_handle p = n2;
    for (int k = 0; k < 50; ++k) sub.push_back(p = h.add(L{}, p).value);
    ASSERT_EQ(h.remove(n2), hierarchy_status::ok);
    std::vector<node_handle> fresh;
    for (int k = 0; k < 60; ++k) fresh.push_back(h.add(L{}, n1).value);
    for (const node_handle s : sub) EXPECT_FALSE(h.contains(s));
    EXPECT_FALSE(h.contains(n2));
    for (const node_handle s : fresh) EXPECT_TRUE(h.contains(s));
    // Handles name the same nodes in copies and after moves.
    xf::hierarchy<L> c;
    ASSERT_EQ(c.copy_from(h), hierarchy_status::ok);
    for (const node_handle s : fresh) EXPECT_EQ(c.index_of(s), h.index_of(s));
    xf::hierarchy<L> m(static_cast<xf::hierarchy<L>&&>(c));
    for (const node_handle s : fresh) EXPECT_EQ(m.index_of(s), h.index_of(s));
    EXPECT_TRUE(c.empty());  // the moved-from hierarchy is empty and usable
    EXPECT_FALSE(c.contains(fresh[0]));
    EXPECT_TRUE(c.add(L{}).ok());
}

// =====================================================================================================
// 7. Depth is unbounded: a chain of a million nodes, no recursion anywhere
// =====================================================================================================

TEST(HierarchyDeep, MillionNodeChain) {
    using L = xf::trs<float>;
    using B = xf::aabb<float>;
    constexpr std::size_t n = 1000000;
    xf::hierarchy<L> h;
    ASSERT_EQ(h.reserve(n), hierarchy_status::ok);
    L step;  // translation (1, 0, 0): world k is the translation by k, exact in float up to 2^24
    step.translation = {1.0f, 0.0f, 0.0f};
    node_handle prev{};
    for (std::size_t k = 0; k < n; ++k) {
        const xf::hierarchy_result<node_handle> a = h.add(k == 0 ? L{} : step, prev);
        if (!a.ok()) FAIL() << "add " << k << ": " << xf::to_string(a.status);
        prev = a.value;
    }
    const B small = B::from_lo_hi(xf::vec3<float>(-0.25f), xf::vec3<float>(0.25f));
    for (std::size_t k = 0; k < n; ++k)
        if (h.set_local_bounds(h.handle_at(k), small) != hierarchy_status::ok) FAIL() << k;
    const std::size_t mid = n / 2;
    const node_handle root = h.handle_at(0), m = h.handle_at(mid), after_m = h.handle_at(mid + 1),
                      before_m = h.handle_at(mid - 1), last = h.handle_at(n - 1), last_chain = h.handle_at(n - 2);
    ASSERT_EQ(h.set_local_bounds(m, B::from_lo_hi({-0.25f, -5.0f, -0.25f}, {0.25f, 5.0f, 0.25f})),
              hierarchy_status::ok);
    EXPECT_EQ(h.update(), n);
    EXPECT_EQ((*h.world(last))[3].x, static_cast<float>(n - 1));
    EXPECT_EQ((*h.world(m))[3].x, static_cast<float>(mid));
    B expect = B::from_lo_hi({-0.25f, -5.0f, -0.25f}, {static_cast<float>(n - 1) + 0.25f, 5.0f, 0.25f});
    EXPECT_TRUE(same_bytes(*h.subtree_bounds(root), expect)) << *h.subtree_bounds(root);
    EXPECT_EQ(h.depth(last), n - 1);
    EXPECT_TRUE(h.is_ancestor_or_self(root, last));
    // A cycle through the whole chain is found by walking it, and refused.
    const std::vector<std::uint32_t> parents0(h.parent_indices(), h.parent_indices() + n);
    EXPECT_EQ(h.reparent(root, last, reparent_policy::keep_world), hierarchy_status::cycle);
    EXPECT_EQ(h.reparent(m, last, reparent_policy::keep_local), hierarchy_status::cycle);
    EXPECT_TRUE(same_bytes(h.parent_indices(), parents0.data(), n));
    EXPECT_FALSE(h.needs_update());
    // The deepest node moves under the root, keeping its world.
    ASSERT_EQ(h.reparent(last, root, reparent_policy::keep_world), hierarchy_status::ok);
    EXPECT_EQ(h.update(), 1u);
    EXPECT_EQ((*h.world(last))[3].x, static_cast<float>(n - 1));
    EXPECT_EQ(h.depth(last), 1u);
    // The middle node goes; its child is lifted to its parent keeping its world.
    ASSERT_EQ(h.remove(m, remove_policy::lift_children), hierarchy_status::ok);
    EXPECT_EQ(h.size(), n - 1);
    EXPECT_EQ(h.parent(after_m), before_m);
    EXPECT_EQ(h.update(), n - 2 - (mid + 1) + 1);  // the lifted child and the chain below it
    EXPECT_EQ((*h.world(after_m))[3].x, static_cast<float>(mid + 1));
    EXPECT_EQ((*h.world(last_chain))[3].x, static_cast<float>(n - 2));
    EXPECT_EQ(h.depth(last_chain), n - 3);
    expect = B::from_lo_hi(xf::vec3<float>(-0.25f), {static_cast<float>(n - 1) + 0.25f, 0.25f, 0.25f});
    EXPECT_TRUE(same_bytes(*h.subtree_bounds(root), expect)) << *h.subtree_bounds(root);
    // Depth-first order of a million-deep tree (already in pre-order: nothing moves).
    ASSERT_EQ(h.reorder_depth_first(), hierarchy_status::ok);
    EXPECT_EQ(h.index_of(last_chain), n - 3);
    EXPECT_EQ(h.index_of(last), n - 2);
    EXPECT_FALSE(h.needs_update());
    EXPECT_TRUE(same_bytes(*h.subtree_bounds(root), expect));
}

}  // namespace
