// Conformance: xform/scene_graph.hpp, the lecture's DAG scene graph (slide 40), over float and
// double, against an independent model of the graph kept by the test (nodes, ordered child lists
// with active flags) and long double references computed from it:
//   traversal    pre- and post-order callbacks on hand-built DAGs give exactly the expected
//                sequence of (pre/post, node, depth, path, kind, payload); skip_children skips
//                exactly the subtree and post-order still comes for the node (the header's rule);
//                stop from pre or post ends the traversal with no further callback, and
//                traverse_result reports visited / stopped; inactive children are not visited;
//                a switch's children are added active (a group until selected), select_child
//                leaves exactly one (or none) active. On random DAGs of 300 nodes (up to ~4000
//                instances, paths ~25 deep) the whole event sequence equals the model's
//                recursive walk.
//   stack        in every callback the matrix stack's depth is the path length (push on enter,
//                pop on leave), its base is the traversal's base, at(k) is the world of the
//                path's k-node prefix bit for bit, and post sees the same top as pre (the pop
//                is an exact undo); the last callback is the root's post at depth 1.
//   worlds       visit.world() and world(path) against the long double product
//                base * L(root) * ... * L(node) of the stored (rounded) locals; bitwise equal to
//                each other where the compiler cannot fuse (xt::kMayFuse false).
//   instancing   a subgraph under two and four parents gives two / four distinct worlds, each
//                its path's product; collect_instances lists every instance with local bounds
//                once per path, in traversal order, with its path, world and world box.
//   bounds       after update_bounds, every node's subtree_bounds and world_bounds(path) equal a
//                long double recompute (Arvo boxes of boxes) within the propagated rounding bound
//                and contain every transformed geometry corner; after random edits (set_transform
//                matrix / TRS, set_local_bounds, add_child, remove_child, set_child_active,
//                select_child, remove_node detach, new nodes) needs_bounds_update says exactly
//                whether something is stale, update_bounds recomputes exactly the edited nodes and
//                their ancestors through every parent (its count is predicted by the model), and
//                the result is bitwise the full recompute (mark_all_bounds_stale) and bitwise a
//                fresh graph built from the final model.
//   bad input    every refused edit (cycle: self-edge, two-cycle, 1000-long cycle, through an
//                inactive edge and through instancing; duplicate_edge; not_a_child;
//                index_out_of_range; still_referenced; invalid_handle for null, never issued,
//                removed and reused-slot handles, in every API that takes a handle) returns its
//                status and leaves the graph exactly as it was: size, edge_count,
//                needs_bounds_update and, for every handle ever issued, contains, kind, payload,
//                local matrix and TRS, local and subtree bounds, child and parent counts, the
//                ordered children and their active flags, compared bit for bit.
//   depth        a chain of 1,000,000 nodes (500,000 in double) traverses (pre and post),
//                computes bounds and world bounds, collects its instance and refuses a cycle
//                through the whole chain without recursion (run under ASan in CI, where a
//                recursive walk overflows), all exact (integer translations).
//   kinds        kinds from scene_kind::first_user (up to 65535) and a payload struct of the
//                user's round trip, visitors see them, and the kind changes no behaviour.
//
// Tolerances (units of T's epsilon; Higham, "Accuracy and Stability of Numerical Algorithms",
// 3.1 and 3.5). World matrices: a path of P nodes is P rounded products W L (the base is the
// first factor). Normwise, each product adds at most 3 gamma_3 (about 4.5 eps) of ||W|| ||L||
// to the linear part, and the translation column gamma_4 (2 eps) of ||W|| |t_L| + |t_W| plus the
// linear error carried through |t_L|, so the linear part is within 4.5 P eps of
// prod ||A_k||_2 (spectral norms of the locals' linear parts) and the translation within
// (6.5 P + 2) eps of sum_k prod_{m<k} ||A_m|| |t_k|; asserted: 9 P eps of each scale. Boxes: a
// rounded transform_box is within gamma_4 (2 eps) of sum |terms| per coordinate (the bounds.hpp
// contract), and an error e in a child's box reaches its parent's box as ||L||_inf e; the test
// carries that bound up the graph next to the long double recompute (2.5 eps per level, a margin
// for the terms' own errors) and asserts every coordinate within it; world boxes add the
// measured error of the world matrix times the box's magnitude. Measured worst cases, printed
// as [measured] (GCC 12 -O3 -march=x86-64-v3 and Clang 16 -ffp-contract=off, default seed and
// seeds 1-8): worlds 0.5 eps per product in float and double (of 9 allowed); subtree boxes 0.25,
// world boxes 0.8 of the propagated bound (of 1). Everything else (orders, paths, counts, statuses, snapshots, the
// incremental against the full recompute) is exact. Seeds: xt::rng streams 3001..3099
// (XFORM_TEST_SEED, printed).
#include <xform/scene_graph.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "ref4.hpp"
#include "xform_test.hpp"

namespace xf = xform;

namespace {

using xt::ld;
using xt::lmat4;
using handle = xf::scene_node;
using xf::scene_kind;
using xf::scene_status;
using xf::visit_action;

constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
constexpr ld kWorldTol = 9;    // eps per product, of the normwise scales (see the top)
constexpr ld kBoxRound = 2.5L;  // eps of sum |terms| per transform_box level (see the top)

// ---- small helpers ---------------------------------------------------------------------------

template <class T>
T uni(xt::rng& r, ld lo, ld hi) {
    return static_cast<T>(r.uniform(lo, hi));
}
// A random index in [0, n).
std::size_t pick(xt::rng& r, std::size_t n) {
    const std::size_t k = static_cast<std::size_t>(r.uniform(0, static_cast<ld>(n)));
    return k < n ? k : n - 1;
}

template <class X>
bool same_bits(const X& a, const X& b) {
    static_assert(std::is_trivially_copyable_v<X>, "bitwise comparison of trivially copyable values");
    return std::memcmp(&a, &b, sizeof(X)) == 0;
}
template <class X>
bool same_bits(const std::optional<X>& a, const std::optional<X>& b) {
    return a.has_value() == b.has_value() && (!a || same_bits(*a, *b));
}

std::uint64_t key(handle h) { return (std::uint64_t{h.slot} << 32) | h.generation; }

// A TRS: a uniform rotation, scale 1 (70%) or per-axis in [0.8, 1.25], translation in
// [-tmax, tmax]^3.
template <class T>
xf::trs<T> random_trs(xt::rng& r, ld tmax = 5) {
    xf::trs<T> t;
    t.rotation = xf::normalize(xt::from_ld<T>(r.unit_quat()));
    const bool scaled = r.uniform() < 0.3L;
    for (int i = 0; i < 3; ++i) t.scale[i] = scaled ? uni<T>(r, 0.8L, 1.25L) : T(1);
    for (int i = 0; i < 3; ++i) t.translation[i] = uni<T>(r, -tmax, tmax);
    return t;
}
// An affine matrix: a random TRS's matrix, in one case of ten times a small shear.
template <class T>
xf::mat4<T> random_affine(xt::rng& r, ld tmax = 5) {
    xf::mat4<T> m = xf::to_mat4(random_trs<T>(r, tmax));
    if (r.uniform() < 0.1L) m = m * xf::shearing_xy(uni<T>(r, -0.2L, 0.2L));
    return m;
}
// A box: center in [-3, 3]^3, half sizes in [0, 2] (one axis in ten flat).
template <class T>
xf::aabb<T> random_box(xt::rng& r) {
    xf::vec3<T> lo, hi;
    for (int i = 0; i < 3; ++i) {
        const T c = uni<T>(r, -3, 3);
        const T h = r.uniform() < 0.1L ? T(0) : uni<T>(r, 0, 2);
        lo[i] = c - h;
        hi[i] = c + h;
    }
    return xf::aabb<T>::from_lo_hi(lo, hi);
}
template <class T>
xf::aabb<T> cube(T x, T y, T z, T half) {
    return xf::aabb<T>::from_center_half_size({x, y, z}, xf::vec3<T>(half));
}

// ---- long double 4x4 matrices (xt::lmat4 of ref4.hpp: c[column][row], as xform) ----------------

template <class T>
lmat4 to_lmat4(const xf::mat4<T>& m) {
    return xt::to_lmatn(m);
}
// The length of the translation column.
ld translation_length(const lmat4& m) { return xt::length(xt::lvec3{m.c[3][0], m.c[3][1], m.c[3][2]}); }
// The spectral norm ||A||_2 of the linear part A (upper-left 3x3): the square root of the largest
// eigenvalue of the symmetric A^T A, from the trigonometric solution of its characteristic cubic
// (O. K. Smith, "Eigenvalues of a symmetric 3 x 3 matrix", CACM 1961).
ld linear_norm(const lmat4& m) {
    const xt::lmat3 a = xt::linear_block(m);
    const xt::lmat3 b = xt::transpose(a) * a;
    const ld p1 = b.at(0, 1) * b.at(0, 1) + b.at(0, 2) * b.at(0, 2) + b.at(1, 2) * b.at(1, 2);
    ld hi;
    if (p1 == 0) {
        hi = std::fmax(b.at(0, 0), std::fmax(b.at(1, 1), b.at(2, 2)));
    } else {
        const ld q = (b.at(0, 0) + b.at(1, 1) + b.at(2, 2)) / 3;
        const ld p2 = (b.at(0, 0) - q) * (b.at(0, 0) - q) + (b.at(1, 1) - q) * (b.at(1, 1) - q) +
                      (b.at(2, 2) - q) * (b.at(2, 2) - q) + 2 * p1;
        const ld p = std::sqrt(p2 / 6);
        xt::lmat3 c = b;
        for (int i = 0; i < 3; ++i) c.at(i, i) -= q;
        const ld r = std::fmax(-1.0L, std::fmin(1.0L, xt::det(c * (1 / p)) / 2));
        hi = q + 2 * p * std::cos(std::acos(r) / 3);
    }
    return std::sqrt(std::fmax(hi, 0.0L));
}

// ---- long double boxes -----------------------------------------------------------------------

struct lbox {
    ld lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    bool empty = true;
};
template <class T>
lbox to_lbox(const xf::aabb<T>& b) {
    lbox r;
    if (xf::is_empty(b)) return r;
    r.empty = false;
    for (int i = 0; i < 3; ++i) {
        r.lo[i] = static_cast<ld>(b.lo[i]);
        r.hi[i] = static_cast<ld>(b.hi[i]);
    }
    return r;
}
lbox merge(const lbox& a, const lbox& b) {
    if (a.empty) return b;
    if (b.empty) return a;
    lbox r = a;
    for (int i = 0; i < 3; ++i) {
        r.lo[i] = std::fmin(a.lo[i], b.lo[i]);
        r.hi[i] = std::fmax(a.hi[i], b.hi[i]);
    }
    return r;
}
// Arvo's box of the affine image, in long double.
lbox arvo(const lmat4& m, const lbox& b) {
    if (b.empty) return b;
    lbox r;
    r.empty = false;
    for (int i = 0; i < 3; ++i) {
        ld lo = m.c[3][i], hi = m.c[3][i];
        for (int j = 0; j < 3; ++j) {
            const ld a = m.c[j][i] * b.lo[j], c = m.c[j][i] * b.hi[j];
            lo += std::fmin(a, c);
            hi += std::fmax(a, c);
        }
        r.lo[i] = lo;
        r.hi[i] = hi;
    }
    return r;
}
ld max_abs(const lbox& b) {
    ld m = 0;
    if (b.empty) return m;
    for (int i = 0; i < 3; ++i) m = std::fmax(m, std::fmax(std::fabs(b.lo[i]), std::fabs(b.hi[i])));
    return m;
}
// Largest absolute row sum of the linear part, and the largest translation entry.
ld linear_inf_norm(const lmat4& m) {
    ld n = 0;
    for (int i = 0; i < 3; ++i) n = std::fmax(n, std::fabs(m.c[0][i]) + std::fabs(m.c[1][i]) + std::fabs(m.c[2][i]));
    return n;
}
ld max_abs_translation(const lmat4& m) {
    return std::fmax(std::fabs(m.c[3][0]), std::fmax(std::fabs(m.c[3][1]), std::fabs(m.c[3][2])));
}
xt::lvec3 apply(const lmat4& m, const xt::lvec3& p) {
    xt::lvec3 r;
    for (int i = 0; i < 3; ++i) r[i] = m.c[0][i] * p.x + m.c[1][i] * p.y + m.c[2][i] * p.z + m.c[3][i];
    return r;
}

// ---- the model -------------------------------------------------------------------------------

template <class T>
struct model {
    struct node {
        handle h;
        std::uint16_t kind = scene_kind::group;
        std::uint64_t payload = 0;
        xf::mat4<T> local{};
        xf::aabb<T> box{};
        bool live = true;
        std::vector<std::size_t> kids;
        std::vector<char> active;
    };
    std::vector<node> nodes;
    std::unordered_map<std::uint64_t, std::size_t> ids;
    std::size_t root = 0;

    std::size_t id(handle h) const {
        const auto it = ids.find(key(h));
        return it == ids.end() ? npos : it->second;
    }
    std::size_t edge_index(std::size_t p, std::size_t c) const {
        for (std::size_t k = 0; k < nodes[p].kids.size(); ++k)
            if (nodes[p].kids[k] == c) return k;
        return npos;
    }
    std::size_t live_count() const {
        std::size_t n = 0;
        for (const node& x : nodes) n += x.live ? 1 : 0;
        return n;
    }
    std::size_t edge_count() const {
        std::size_t n = 0;
        for (const node& x : nodes) n += x.live ? x.kids.size() : 0;
        return n;
    }
    // Every node with a path (any edges) to n, n excluded.
    std::set<std::size_t> ancestors(std::size_t n) const {
        std::vector<std::vector<std::size_t>> parents(nodes.size());
        for (std::size_t p = 0; p < nodes.size(); ++p)
            if (nodes[p].live)
                for (std::size_t c : nodes[p].kids) parents[c].push_back(p);
        std::set<std::size_t> out;
        std::vector<std::size_t> work{n};
        while (!work.empty()) {
            const std::size_t v = work.back();
            work.pop_back();
            for (std::size_t p : parents[v])
                if (out.insert(p).second) work.push_back(p);
        }
        return out;
    }
    // True when `to` is reachable from `from` along child edges (active or not).
    bool reaches(std::size_t from, std::size_t to) const {
        std::vector<char> seen(nodes.size(), 0);
        std::vector<std::size_t> work{from};
        while (!work.empty()) {
            const std::size_t v = work.back();
            work.pop_back();
            if (v == to) return true;
            if (seen[v]) continue;
            seen[v] = 1;
            for (std::size_t c : nodes[v].kids) work.push_back(c);
        }
        return false;
    }
    // The number of instances below (and of) n along every edge, active or not: an upper bound
    // on what a traversal from n visits. Saturates at 2^40.
    std::uint64_t instances_all(std::size_t n, std::vector<std::uint64_t>& memo) const {
        if (memo[n] != 0) return memo[n];
        std::uint64_t s = 1;
        for (std::size_t c : nodes[n].kids) s = std::min<std::uint64_t>(s + instances_all(c, memo), std::uint64_t{1} << 40);
        return memo[n] = s;
    }
    std::uint64_t instances_all(std::size_t n) const {
        std::vector<std::uint64_t> memo(nodes.size(), 0);
        return instances_all(n, memo);
    }
};

// A graph and its model, edited together.
template <class T>
struct scene {
    xf::scene_graph<T> g;
    model<T> m;

    std::size_t add(std::uint16_t kind, std::uint64_t payload) {
        const xf::scene_result<handle> r = g.add_node(kind, payload);
        EXPECT_TRUE(r.ok()) << to_string(r.status);
        typename model<T>::node n;
        n.h = r.value;
        n.kind = kind;
        n.payload = payload;
        m.ids[key(r.value)] = m.nodes.size();
        m.nodes.push_back(n);
        return m.nodes.size() - 1;
    }
    void set_matrix(std::size_t id, const xf::mat4<T>& local) {
        EXPECT_EQ(g.set_transform(m.nodes[id].h, local), scene_status::ok);
        m.nodes[id].local = local;
    }
    void set_trs(std::size_t id, const xf::trs<T>& t) {
        EXPECT_EQ(g.set_transform(m.nodes[id].h, t), scene_status::ok);
        m.nodes[id].local = *g.local_matrix(m.nodes[id].h);  // what the graph multiplies
    }
    void set_box(std::size_t id, const xf::aabb<T>& b) {
        EXPECT_EQ(g.set_local_bounds(m.nodes[id].h, b), scene_status::ok);
        m.nodes[id].box = b;
    }
    void link(std::size_t p, std::size_t c) {
        EXPECT_EQ(g.add_child(m.nodes[p].h, m.nodes[c].h), scene_status::ok);
        m.nodes[p].kids.push_back(c);
        m.nodes[p].active.push_back(1);
    }
    void set_active(std::size_t p, std::size_t k, bool on) {
        EXPECT_EQ(g.set_child_active(m.nodes[p].h, k, on), scene_status::ok);
        m.nodes[p].active[k] = on ? 1 : 0;
    }
    void select(std::size_t p, std::size_t k) {  // k == npos: none
        EXPECT_EQ(g.select_child(m.nodes[p].h, k == npos ? std::size_t{xf::no_index} : k), scene_status::ok);
        for (std::size_t j = 0; j < m.nodes[p].active.size(); ++j) m.nodes[p].active[j] = j == k ? 1 : 0;
    }
    handle h(std::size_t id) const { return m.nodes[id].h; }
};

// A random DAG of n nodes rooted at node 0. Every node after the first gets a parent among the
// earlier transform, group and user-kind nodes (70% one of the six latest, which makes long
// paths); geometry goes under a switch one time in five. Then one node in three gets a second
// parent among the earlier such nodes (instancing), while the traversal's instance count over all
// edges stays within `budget`. The edges are added in a shuffled order; switches select one child
// (none one time in ten), and one other edge in thirty is inactive. Kinds: transform (TRS or
// matrix locals), group, switch, geometry (boxes, some with a local transform) and user kinds (a
// transform and a box).
template <class T>
scene<T> random_dag(xt::rng& r, std::size_t n, std::uint64_t budget) {
    scene<T> s;
    s.m.root = s.add(scene_kind::transform, 1000);
    s.set_trs(0, random_trs<T>(r));
    std::vector<std::size_t> containers{0}, switches;
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    model<T> shape;  // the edges so far, for the instance budget
    shape.nodes.resize(n);
    for (std::size_t i = 1; i < n; ++i) {
        const ld u = r.uniform();
        const std::uint16_t kind = u < 0.35L   ? scene_kind::transform
                                   : u < 0.45L ? scene_kind::group
                                   : u < 0.50L ? scene_kind::switch_node
                                   : u < 0.90L ? scene_kind::geometry
                                               : static_cast<std::uint16_t>(scene_kind::first_user + pick(r, 8));
        const std::size_t id = s.add(kind, 1000 + i);
        if (kind == scene_kind::transform) {
            if (r.uniform() < 0.5L) {
                s.set_trs(id, random_trs<T>(r));
            } else {
                s.set_matrix(id, random_affine<T>(r));
            }
        } else if (kind == scene_kind::geometry) {
            if (r.uniform() < 0.3L) s.set_matrix(id, random_affine<T>(r, 1));
            s.set_box(id, random_box<T>(r));
        } else if (kind >= scene_kind::first_user) {
            s.set_matrix(id, random_affine<T>(r));
            s.set_box(id, random_box<T>(r));
        }
        const std::size_t nc = containers.size();
        std::size_t p = r.uniform() < 0.7L ? containers[nc - 1 - pick(r, std::min<std::size_t>(6, nc))] : containers[pick(r, nc)];
        if (kind == scene_kind::geometry && !switches.empty() && r.uniform() < 0.2L) p = switches[pick(r, switches.size())];
        edges.emplace_back(p, i);
        shape.nodes[p].kids.push_back(i);
        if (kind == scene_kind::switch_node) {
            switches.push_back(i);
        } else if (kind != scene_kind::geometry) {
            containers.push_back(i);
        }
    }
    // Second parents, checked against the budget on the final shape.
    for (std::size_t i = 2; i < n; ++i) {
        if (!(r.uniform() < 1.0L / 3)) continue;
        const std::size_t before = static_cast<std::size_t>(std::lower_bound(containers.begin(), containers.end(), i) - containers.begin());
        const std::size_t q = containers[pick(r, before)];
        if (std::find(shape.nodes[q].kids.begin(), shape.nodes[q].kids.end(), i) != shape.nodes[q].kids.end()) continue;
        shape.nodes[q].kids.push_back(i);
        if (shape.instances_all(0) <= budget) {
            edges.emplace_back(q, i);
        } else {
            shape.nodes[q].kids.pop_back();
        }
    }
    for (std::size_t k = edges.size(); k > 1; --k) std::swap(edges[k - 1], edges[pick(r, k)]);  // Fisher-Yates
    for (const auto& e : edges) s.link(e.first, e.second);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t nk = s.m.nodes[i].kids.size();
        if (nk == 0) continue;
        if (s.m.nodes[i].kind == scene_kind::switch_node) {
            s.select(i, r.uniform() < 0.1L ? npos : pick(r, nk));
        } else {
            for (std::size_t k = 0; k < nk; ++k)
                if (r.uniform() < 1.0L / 30) s.set_active(i, k, false);
        }
    }
    return s;
}

// ---- the reference walk ----------------------------------------------------------------------

struct ref_instance {
    std::vector<std::size_t> path;  // model ids, root ... node
    lmat4 world;                    // base * L(root) * ... * L(node), long double
    ld linear_scale = 1;            // prod ||A_k||_2 over base and the path
    ld translation_scale = 0;       // sum_k prod_{m<k} ||A_m||_2 |t_k|
};
struct ref_event {
    bool pre;
    std::size_t inst;
};
struct reference {
    std::vector<ref_instance> inst;
    std::vector<ref_event> events;
    std::size_t max_depth = 0;
};

template <class T>
void walk(const model<T>& m, std::size_t n, std::vector<std::size_t>& path, const lmat4& w, ld ls, ld ts, reference& out) {
    const lmat4 l = to_lmat4(m.nodes[n].local);
    path.push_back(n);
    ref_instance ri;
    ri.path = path;
    ri.world = w * l;
    ri.translation_scale = ts + ls * translation_length(l);
    ri.linear_scale = ls * linear_norm(l);
    const std::size_t me = out.inst.size();
    out.max_depth = std::max(out.max_depth, path.size() - 1);
    out.inst.push_back(ri);
    out.events.push_back({true, me});
    const lmat4 w2 = out.inst[me].world;
    const ld ls2 = out.inst[me].linear_scale, ts2 = out.inst[me].translation_scale;
    for (std::size_t k = 0; k < m.nodes[n].kids.size(); ++k)
        if (m.nodes[n].active[k]) walk(m, m.nodes[n].kids[k], path, w2, ls2, ts2, out);
    out.events.push_back({false, me});
    path.pop_back();
}
// The model's recursive depth-first walk from `root` (active edges, children in order).
template <class T>
reference walk(const model<T>& m, std::size_t root, const xf::mat4<T>& base) {
    reference out;
    std::vector<std::size_t> path;
    const lmat4 b = to_lmat4(base);
    walk(m, root, path, b, linear_norm(b), translation_length(b), out);
    return out;
}

// The error of a world matrix against its reference, in eps per product of the linear and the
// translation scale (a zero scale must be matched exactly); the last row must be exact.
struct world_error {
    ld linear = 0, translation = 0;
    bool last_row_exact = true;
    ld worst() const { return std::fmax(linear, translation); }
};
template <class T>
world_error world_err(const ref_instance& ri, const xf::mat4<T>& w) {
    world_error e;
    const ld products = static_cast<ld>(ri.path.size());
    auto rel = [](ld d, ld scale) {
        if (d == 0) return ld(0);
        return scale > 0 ? d / scale : std::numeric_limits<ld>::infinity();
    };
    for (int c = 0; c < 4; ++c)
        for (int i = 0; i < 4; ++i) {
            const ld d = std::fabs(static_cast<ld>(w[c][i]) - ri.world.c[c][i]);
            if (std::isnan(d)) e.last_row_exact = false;
            if (i == 3) {
                e.last_row_exact = e.last_row_exact && d == 0;
            } else if (c == 3) {
                e.translation = std::fmax(e.translation, rel(d, xt::eps<T>() * products * ri.translation_scale));
            } else {
                e.linear = std::fmax(e.linear, rel(d, xt::eps<T>() * products * ri.linear_scale));
            }
        }
    return e;
}

// ---- the bounds reference ----------------------------------------------------------------------

struct box_ref {
    lbox box;      // the long double subtree box in the node's frame
    ld mag = 0;    // a bound on sum |terms| of every coordinate of it
    ld err = 0;    // the bound on the rounded box's distance from it, per coordinate
    bool done = false;
};
template <class T>
const box_ref& bounds_ref(const model<T>& m, std::size_t n, std::vector<box_ref>& memo) {
    if (memo[n].done) return memo[n];
    box_ref b;
    b.box = to_lbox(m.nodes[n].box);
    b.mag = max_abs(b.box);
    for (std::size_t k = 0; k < m.nodes[n].kids.size(); ++k) {
        if (!m.nodes[n].active[k]) continue;
        const std::size_t c = m.nodes[n].kids[k];
        const box_ref& cb = bounds_ref(m, c, memo);
        if (cb.box.empty) continue;
        const lmat4 l = to_lmat4(m.nodes[c].local);
        const ld norm = linear_inf_norm(l), t = max_abs_translation(l);
        b.box = merge(b.box, arvo(l, cb.box));
        b.mag = std::fmax(b.mag, norm * cb.mag + t);
        b.err = std::fmax(b.err, norm * cb.err + kBoxRound * xt::eps<T>() * (norm * cb.mag + t));
    }
    b.done = true;
    memo[n] = b;
    return memo[n];
}

// The largest coordinate distance of b from ref, over the allowed `tol` (per coordinate); 0 when
// both are empty, infinity when only one is.
template <class T>
ld box_err(const xf::aabb<T>& b, const lbox& ref, const ld (&tol)[3]) {
    const bool e = xf::is_empty(b);
    if (e || ref.empty) return e == ref.empty ? ld(0) : std::numeric_limits<ld>::infinity();
    ld worst = 0;
    for (int i = 0; i < 3; ++i) {
        const ld d = std::fmax(std::fabs(static_cast<ld>(b.lo[i]) - ref.lo[i]), std::fabs(static_cast<ld>(b.hi[i]) - ref.hi[i]));
        if (d == 0) continue;
        worst = std::fmax(worst, tol[i] > 0 ? d / tol[i] : std::numeric_limits<ld>::infinity());
    }
    return worst;
}

// The reference of world_bounds(path) = transform_box(world(path), box(node)) and its tolerance:
// the node's box error and magnitude carried through the long double world, the rounding of the
// last transform_box, and the measured error of the rounded world matrix times the magnitude.
template <class T>
struct world_box_ref {
    lbox box;
    ld tol[3] = {0, 0, 0};
};
template <class T>
world_box_ref<T> world_box_reference(const lmat4& w, const xf::mat4<T>& w_rounded, const box_ref& b) {
    world_box_ref<T> r;
    r.box = arvo(w, b.box);
    for (int i = 0; i < 3; ++i) {
        ld row = 0, drow = 0;
        for (int j = 0; j < 3; ++j) {
            row += std::fabs(w.c[j][i]);
            drow += std::fabs(static_cast<ld>(w_rounded[j][i]) - w.c[j][i]);
        }
        const ld dt = std::fabs(static_cast<ld>(w_rounded[3][i]) - w.c[3][i]);
        r.tol[i] = row * b.err + drow * b.mag + dt + kBoxRound * xt::eps<T>() * (row * b.mag + std::fabs(w.c[3][i])) +
                   64 * std::numeric_limits<ld>::epsilon() * (row * b.mag + std::fabs(w.c[3][i]));
    }
    return r;
}
// True when the long double point p is inside b, each face moved out by tol.
template <class T>
bool contains_within(const xf::aabb<T>& b, const xt::lvec3& p, const ld (&tol)[3]) {
    for (int i = 0; i < 3; ++i)
        if (!(static_cast<ld>(b.lo[i]) - tol[i] <= p[i] && p[i] <= static_cast<ld>(b.hi[i]) + tol[i])) return false;
    return true;
}
// The magnitude of the terms transform_box(w, b) sums, over the output axes: the scale of the
// difference between two call sites of it that the compiler may contract differently.
template <class T>
T box_terms_scale(const xf::mat4<T>& w, const xf::aabb<T>& b) {
    T s = T(0);
    for (int i = 0; i < 3; ++i) {
        T row = std::fabs(w[3][i]);
        for (int j = 0; j < 3; ++j) row += std::fabs(w[j][i]) * std::fmax(std::fabs(b.lo[j]), std::fabs(b.hi[j]));
        s = std::fmax(s, row);
    }
    return s;
}
template <class T>
xt::lvec3 corner_ld(const xf::aabb<T>& b, int k) {
    return {static_cast<ld>((k & 1) ? b.hi.x : b.lo.x), static_cast<ld>((k & 2) ? b.hi.y : b.lo.y),
            static_cast<ld>((k & 4) ? b.hi.z : b.lo.z)};
}

// ---- snapshots -------------------------------------------------------------------------------

template <class T, class P>
struct node_snapshot {
    bool live = false;
    std::optional<std::uint16_t> kind;
    bool has_payload = false;
    P payload{};
    std::optional<xf::mat4<T>> local;
    std::optional<xf::trs<T>> trs;
    std::optional<xf::aabb<T>> local_bounds, subtree_bounds;
    std::size_t children = 0, parents = 0;
    std::vector<handle> kids;
    std::vector<std::optional<bool>> active;
    bool operator==(const node_snapshot& o) const {
        return live == o.live && kind == o.kind && has_payload == o.has_payload && same_bits(payload, o.payload) &&
               same_bits(local, o.local) && same_bits(trs, o.trs) && same_bits(local_bounds, o.local_bounds) &&
               same_bits(subtree_bounds, o.subtree_bounds) && children == o.children && parents == o.parents &&
               kids == o.kids && active == o.active;
    }
};
template <class T, class P>
struct graph_snapshot {
    std::size_t size = 0, edges = 0;
    bool needs_update = false;
    std::vector<node_snapshot<T, P>> nodes;
};
template <class T, class P>
graph_snapshot<T, P> snapshot(const xf::scene_graph<T, P>& g, const std::vector<handle>& hs) {
    graph_snapshot<T, P> s;
    s.size = g.size();
    s.edges = g.edge_count();
    s.needs_update = g.needs_bounds_update();
    for (handle h : hs) {
        node_snapshot<T, P> n;
        n.live = g.contains(h);
        n.kind = g.kind(h);
        const P* p = g.payload(h);
        n.has_payload = p != nullptr;
        if (p) n.payload = *p;
        n.local = g.local_matrix(h);
        n.trs = g.local_trs(h);
        n.local_bounds = g.local_bounds(h);
        n.subtree_bounds = g.subtree_bounds(h);
        n.children = g.child_count(h);
        n.parents = g.parent_count(h);
        for (std::size_t k = 0; k <= n.children; ++k) {  // one past the end: null / empty
            n.kids.push_back(g.child(h, k));
            n.active.push_back(g.is_child_active(h, k));
        }
        s.nodes.push_back(n);
    }
    return s;
}
template <class T, class P>
::testing::AssertionResult unchanged(const graph_snapshot<T, P>& a, const graph_snapshot<T, P>& b) {
    if (a.size != b.size) return ::testing::AssertionFailure() << "size " << a.size << " -> " << b.size;
    if (a.edges != b.edges) return ::testing::AssertionFailure() << "edge_count " << a.edges << " -> " << b.edges;
    if (a.needs_update != b.needs_update) return ::testing::AssertionFailure() << "needs_bounds_update changed";
    if (a.nodes.size() != b.nodes.size()) return ::testing::AssertionFailure() << "snapshot sizes differ";
    for (std::size_t i = 0; i < a.nodes.size(); ++i)
        if (!(a.nodes[i] == b.nodes[i])) return ::testing::AssertionFailure() << "node " << i << " changed";
    return ::testing::AssertionSuccess();
}
template <class T>
std::vector<handle> handles_of(const model<T>& m) {
    std::vector<handle> hs;
    for (const auto& n : m.nodes) hs.push_back(n.h);
    return hs;
}

// ---- recording traversals --------------------------------------------------------------------

struct event {
    bool pre;
    handle node;
    std::size_t depth;
    std::vector<handle> path;
    std::uint16_t kind;
    std::uint64_t payload;
    bool operator==(const event& o) const {
        return pre == o.pre && node == o.node && depth == o.depth && path == o.path && kind == o.kind && payload == o.payload;
    }
};
template <class V>
event record(bool pre, const V& v) {
    return {pre, v.node, v.depth(), std::vector<handle>(v.path, v.path + v.path_length), v.kind, v.payload};
}
std::string show(const std::vector<event>& es) {
    std::string s;
    for (const event& e : es) {
        s += e.pre ? " +" : " -";
        s += std::to_string(e.payload);
        s += "@" + std::to_string(e.depth);
    }
    return s;
}

} // namespace

template <class T>
class SceneGraph : public ::testing::Test {};
TYPED_TEST_SUITE(SceneGraph, xt::Scalars, xt::ScalarNames);

// ---- the hand-built DAG ----------------------------------------------------------------------
//
//   root (group, 100)
//   +- a (transform, 101)
//   |  +- c (transform, 103)      <- instanced: also under b
//   |  |  +- e (geometry, 105)
//   |  +- d (geometry, 104)
//   +- b (transform, 102)
//      +- c
namespace {
template <class T>
struct small_dag {
    scene<T> s;
    std::size_t root, a, b, c, d, e;
    small_dag() {
        root = s.add(scene_kind::group, 100);
        a = s.add(scene_kind::transform, 101);
        b = s.add(scene_kind::transform, 102);
        c = s.add(scene_kind::transform, 103);
        d = s.add(scene_kind::geometry, 104);
        e = s.add(scene_kind::geometry, 105);
        s.m.root = root;
        s.set_matrix(a, xf::translation(xf::vec3<T>(1, 0, 0)) * xf::rotation_z(T(0.5)));
        s.set_matrix(b, xf::translation(xf::vec3<T>(0, 2, 0)) * xf::scaling(xf::vec3<T>(2, 1, T(0.5))));
        s.set_matrix(c, xf::rotation_x(T(0.25)) * xf::translation(xf::vec3<T>(0, 0, 3)));
        s.set_box(d, cube<T>(1, 1, 1, T(0.5)));
        s.set_box(e, xf::aabb<T>::from_lo_hi({-1, -2, 0}, {1, 2, T(0.5)}));
        s.link(root, a);
        s.link(root, b);
        s.link(a, c);
        s.link(a, d);
        s.link(b, c);
        s.link(c, e);
    }
    handle h(std::size_t id) const { return s.h(id); }
    // The expected event for node `id` along the model ids `path`.
    event ev(bool pre, std::initializer_list<std::size_t> path) const {
        event x;
        x.pre = pre;
        for (std::size_t p : path) x.path.push_back(h(p));
        x.node = x.path.back();
        x.depth = x.path.size() - 1;
        x.kind = s.m.nodes[*(path.end() - 1)].kind;
        x.payload = s.m.nodes[*(path.end() - 1)].payload;
        return x;
    }
};
} // namespace

TYPED_TEST(SceneGraph, NewNodesHaveTheDocumentedDefaults) {
    using T = TypeParam;
    xt::rng r(3001);
    xf::scene_graph<T> g;
    EXPECT_EQ(g.size(), 0u);
    EXPECT_EQ(g.edge_count(), 0u);
    EXPECT_FALSE(g.needs_bounds_update());
    const handle n = g.add_node().value;
    EXPECT_FALSE(n.is_null());
    EXPECT_TRUE(g.contains(n));
    EXPECT_EQ(g.kind(n), std::optional<std::uint16_t>(scene_kind::group));
    EXPECT_EQ(*g.payload(n), 0u);
    EXPECT_TRUE(same_bits(*g.local_matrix(n), xf::mat4<T>{}));
    EXPECT_FALSE(g.local_trs(n).has_value());
    EXPECT_TRUE(xf::is_empty(*g.local_bounds(n)));
    EXPECT_EQ(g.child_count(n), 0u);
    EXPECT_EQ(g.parent_count(n), 0u);
    EXPECT_TRUE(g.needs_bounds_update());  // a new node's box is stale
    EXPECT_EQ(g.update_bounds(), 1u);
    EXPECT_FALSE(g.needs_bounds_update());
    EXPECT_TRUE(xf::is_empty(*g.subtree_bounds(n)));

    const xf::mat4<T> m = random_affine<T>(r);
    const handle t = g.add_transform(m, 7).value;
    EXPECT_EQ(g.kind(t), std::optional<std::uint16_t>(scene_kind::transform));
    EXPECT_EQ(*g.payload(t), 7u);
    EXPECT_TRUE(same_bits(*g.local_matrix(t), m));
    EXPECT_FALSE(g.local_trs(t).has_value());

    const xf::trs<T> q = random_trs<T>(r);
    const handle tq = g.add_transform(q, 8).value;
    ASSERT_TRUE(g.local_trs(tq).has_value());
    EXPECT_TRUE(same_bits(*g.local_trs(tq), q));  // kept as given
    const T s = std::max({std::fabs(q.scale.x), std::fabs(q.scale.y), std::fabs(q.scale.z)});
    XT_EXPECT_EQ_UP_TO_FMA(T, *g.local_matrix(tq), xf::to_mat4(q), s, 8);  // to_mat4 at another call site
    EXPECT_EQ(g.set_transform(tq, m), scene_status::ok);  // a matrix forgets the TRS
    EXPECT_FALSE(g.local_trs(tq).has_value());
    EXPECT_TRUE(same_bits(*g.local_matrix(tq), m));
    EXPECT_EQ(g.set_transform(tq, q), scene_status::ok);
    EXPECT_TRUE(same_bits(*g.local_trs(tq), q));

    const xf::aabb<T> box = random_box<T>(r);
    const handle geo = g.add_geometry(box, 9).value;
    EXPECT_EQ(g.kind(geo), std::optional<std::uint16_t>(scene_kind::geometry));
    EXPECT_TRUE(same_bits(*g.local_bounds(geo), box));
    EXPECT_TRUE(same_bits(*g.local_matrix(geo), xf::mat4<T>{}));
    EXPECT_EQ(*g.payload(geo), 9u);

    const handle sw = g.add_switch(10).value;
    EXPECT_EQ(g.kind(sw), std::optional<std::uint16_t>(scene_kind::switch_node));
    EXPECT_EQ(*g.payload(sw), 10u);
    EXPECT_EQ(g.size(), 5u);
    // Distinct handles.
    const std::set<std::uint64_t> keys{key(n), key(t), key(tq), key(geo), key(sw)};
    EXPECT_EQ(keys.size(), 5u);
    EXPECT_EQ(g.update_bounds(), 4u);
    EXPECT_TRUE(same_bits(*g.subtree_bounds(geo), box));
}

TYPED_TEST(SceneGraph, PreAndPostOrderVisitEveryInstanceInOrder) {
    using T = TypeParam;
    using V = typename xf::scene_graph<T>::visit_type;
    const small_dag<T> t;
    std::vector<event> got;
    const xf::traverse_result res = t.s.g.traverse(
        t.h(t.root),
        [&](const V& v) {
            got.push_back(record(true, v));
            return visit_action::proceed;
        },
        [&](const V& v) { got.push_back(record(false, v)); });
    const std::size_t R = t.root, A = t.a, B = t.b, C = t.c, D = t.d, E = t.e;
    const std::vector<event> want = {t.ev(true, {R}),           t.ev(true, {R, A}),        t.ev(true, {R, A, C}),
                                     t.ev(true, {R, A, C, E}),  t.ev(false, {R, A, C, E}), t.ev(false, {R, A, C}),
                                     t.ev(true, {R, A, D}),     t.ev(false, {R, A, D}),    t.ev(false, {R, A}),
                                     t.ev(true, {R, B}),        t.ev(true, {R, B, C}),     t.ev(true, {R, B, C, E}),
                                     t.ev(false, {R, B, C, E}), t.ev(false, {R, B, C}),    t.ev(false, {R, B}),
                                     t.ev(false, {R})};
    EXPECT_EQ(got, want) << "got" << show(got) << "\nwant" << show(want);
    EXPECT_EQ(res.status, scene_status::ok);
    EXPECT_EQ(res.visited, 8u);
    EXPECT_FALSE(res.stopped);

    // A callback returning void proceeds; a subtree root other than the graph's root works.
    got.clear();
    const xf::traverse_result res2 = t.s.g.traverse(
        t.h(C), [&](const V& v) { got.push_back(record(true, v)); }, [&](const V& v) { got.push_back(record(false, v)); });
    const std::vector<event> want2 = {t.ev(true, {C}), t.ev(true, {C, E}), t.ev(false, {C, E}), t.ev(false, {C})};
    EXPECT_EQ(got, want2) << "got" << show(got);
    EXPECT_EQ(res2.visited, 2u);
    EXPECT_FALSE(res2.stopped);
    // The visit carries the node's local bounds.
    std::vector<bool> bounds_ok;
    (void)t.s.g.traverse(
        t.h(R), [&](const V& v) { bounds_ok.push_back(same_bits(v.local_bounds, t.s.m.nodes[t.s.m.id(v.node)].box)); },
        [](const V&) {});
    EXPECT_EQ(bounds_ok, std::vector<bool>(8, true));
}

TYPED_TEST(SceneGraph, SkipChildrenSkipsExactlyTheSubtreeAndPostStillComes) {
    using T = TypeParam;
    using V = typename xf::scene_graph<T>::visit_type;
    const small_dag<T> t;
    const std::size_t R = t.root, A = t.a, B = t.b, C = t.c, D = t.d, E = t.e;
    auto run = [&](auto skip, std::size_t& visited) {
        std::vector<event> got;
        const xf::traverse_result res = t.s.g.traverse(
            t.h(R),
            [&](const V& v) {
                got.push_back(record(true, v));
                return skip(v) ? visit_action::skip_children : visit_action::proceed;
            },
            [&](const V& v) { got.push_back(record(false, v)); });
        EXPECT_EQ(res.status, scene_status::ok);
        EXPECT_FALSE(res.stopped);
        visited = res.visited;
        return got;
    };
    std::size_t visited = 0;
    // Skip at a: its subtree (c, e, d) is not entered; a's post comes; b's side is untouched.
    std::vector<event> got = run([&](const V& v) { return v.node == t.h(A); }, visited);
    std::vector<event> want = {t.ev(true, {R}),        t.ev(true, {R, A}),       t.ev(false, {R, A}),
                               t.ev(true, {R, B}),     t.ev(true, {R, B, C}),    t.ev(true, {R, B, C, E}),
                               t.ev(false, {R, B, C, E}), t.ev(false, {R, B, C}), t.ev(false, {R, B}),
                               t.ev(false, {R})};
    EXPECT_EQ(got, want) << "got" << show(got);
    EXPECT_EQ(visited, 5u);
    // Skip at one instance of c (the one under b): the other instance's subtree is still visited.
    got = run([&](const V& v) { return v.node == t.h(C) && v.path[1] == t.h(B); }, visited);
    want = {t.ev(true, {R}),           t.ev(true, {R, A}),     t.ev(true, {R, A, C}), t.ev(true, {R, A, C, E}),
            t.ev(false, {R, A, C, E}), t.ev(false, {R, A, C}), t.ev(true, {R, A, D}), t.ev(false, {R, A, D}),
            t.ev(false, {R, A}),       t.ev(true, {R, B}),     t.ev(true, {R, B, C}), t.ev(false, {R, B, C}),
            t.ev(false, {R, B}),       t.ev(false, {R})};
    EXPECT_EQ(got, want) << "got" << show(got);
    EXPECT_EQ(visited, 7u);
    // Skip at the root: pre and post of the root only.
    got = run([&](const V& v) { return v.depth() == 0; }, visited);
    want = {t.ev(true, {R}), t.ev(false, {R})};
    EXPECT_EQ(got, want) << "got" << show(got);
    EXPECT_EQ(visited, 1u);
    // Skip at a leaf changes nothing.
    got = run([&](const V& v) { return v.node == t.h(E) || v.node == t.h(D); }, visited);
    EXPECT_EQ(got.size(), 16u);
    EXPECT_EQ(visited, 8u);
}

TYPED_TEST(SceneGraph, StopEndsTheTraversalWithNoFurtherCallbacks) {
    using T = TypeParam;
    using V = typename xf::scene_graph<T>::visit_type;
    const small_dag<T> t;
    const std::size_t R = t.root, A = t.a, B = t.b, C = t.c, D = t.d, E = t.e;
    // From pre at the second instance of e: nothing after it, not even its own post.
    std::vector<event> got;
    xf::traverse_result res = t.s.g.traverse(
        t.h(R),
        [&](const V& v) {
            got.push_back(record(true, v));
            return v.node == t.h(E) && v.path[1] == t.h(B) ? visit_action::stop : visit_action::proceed;
        },
        [&](const V& v) { got.push_back(record(false, v)); });
    std::vector<event> want = {t.ev(true, {R}),           t.ev(true, {R, A}),     t.ev(true, {R, A, C}),
                               t.ev(true, {R, A, C, E}),  t.ev(false, {R, A, C, E}), t.ev(false, {R, A, C}),
                               t.ev(true, {R, A, D}),     t.ev(false, {R, A, D}), t.ev(false, {R, A}),
                               t.ev(true, {R, B}),        t.ev(true, {R, B, C}),  t.ev(true, {R, B, C, E})};
    EXPECT_EQ(got, want) << "got" << show(got);
    EXPECT_EQ(res.status, scene_status::ok);
    EXPECT_EQ(res.visited, 8u);
    EXPECT_TRUE(res.stopped);
    // From post of a.
    got.clear();
    res = t.s.g.traverse(
        t.h(R),
        [&](const V& v) {
            got.push_back(record(true, v));
            return visit_action::proceed;
        },
        [&](const V& v) {
            got.push_back(record(false, v));
            return v.node == t.h(A) ? visit_action::stop : visit_action::proceed;
        });
    want = {t.ev(true, {R}),           t.ev(true, {R, A}),     t.ev(true, {R, A, C}), t.ev(true, {R, A, C, E}),
            t.ev(false, {R, A, C, E}), t.ev(false, {R, A, C}), t.ev(true, {R, A, D}), t.ev(false, {R, A, D}),
            t.ev(false, {R, A})};
    EXPECT_EQ(got, want) << "got" << show(got);
    EXPECT_EQ(res.visited, 5u);
    EXPECT_TRUE(res.stopped);
    // From pre of the root: one callback.
    got.clear();
    res = t.s.g.traverse(
        t.h(R),
        [&](const V& v) {
            got.push_back(record(true, v));
            return visit_action::stop;
        },
        [&](const V& v) { got.push_back(record(false, v)); });
    EXPECT_EQ(got, std::vector<event>{t.ev(true, {R})}) << "got" << show(got);
    EXPECT_EQ(res.visited, 1u);
    EXPECT_TRUE(res.stopped);
    // From post of the root: the traversal is complete but reports the stop.
    got.clear();
    res = t.s.g.traverse(
        t.h(R), [&](const V& v) { got.push_back(record(true, v)); },
        [&](const V& v) {
            got.push_back(record(false, v));
            return v.depth() == 0 ? visit_action::stop : visit_action::proceed;
        });
    EXPECT_EQ(got.size(), 16u);
    EXPECT_EQ(res.visited, 8u);
    EXPECT_TRUE(res.stopped);
    // post returning skip_children is not a stop.
    res = t.s.g.traverse(
        t.h(R), [](const V&) {}, [](const V&) { return visit_action::skip_children; });
    EXPECT_EQ(res.visited, 8u);
    EXPECT_FALSE(res.stopped);
}

TYPED_TEST(SceneGraph, SwitchVisitsAndBoundsOnlyTheSelectedChild) {
    using T = TypeParam;
    using V = typename xf::scene_graph<T>::visit_type;
    scene<T> s;
    const std::size_t root = s.add(scene_kind::group, 1), sw = s.add(scene_kind::switch_node, 2);
    std::size_t kid[3];
    for (std::size_t k = 0; k < 3; ++k) {
        kid[k] = s.add(scene_kind::geometry, 10 + k);
        s.set_box(kid[k], cube<T>(T(10) * static_cast<T>(k), 0, 0, 1));
        s.link(sw, kid[k]);
    }
    s.link(root, sw);
    auto visited_payloads = [&]() {
        std::vector<std::uint64_t> p;
        (void)s.g.traverse(s.h(root), [&](const V& v) { p.push_back(v.payload); }, [](const V&) {});
        return p;
    };
    auto active = [&]() {
        std::vector<std::optional<bool>> a;
        for (std::size_t k = 0; k <= 3; ++k) a.push_back(s.g.is_child_active(s.h(sw), k));
        return a;
    };
    using flags = std::vector<std::optional<bool>>;
    for (std::size_t sel = 0; sel < 3; ++sel) {
        EXPECT_EQ(s.g.select_child(s.h(sw), sel), scene_status::ok);
        flags want(3, false);
        want[sel] = true;
        want.push_back(std::nullopt);  // one past the last child
        EXPECT_EQ(active(), want) << "selected " << sel;
        EXPECT_EQ(visited_payloads(), (std::vector<std::uint64_t>{1, 2, 10 + sel}));
        EXPECT_TRUE(s.g.needs_bounds_update());
        (void)s.g.update_bounds();
        EXPECT_TRUE(same_bits(*s.g.subtree_bounds(s.h(sw)), s.m.nodes[kid[sel]].box));
    }
    // None selected.
    EXPECT_EQ(s.g.select_child(s.h(sw), xf::no_index), scene_status::ok);
    EXPECT_EQ(active(), (flags{false, false, false, std::nullopt}));
    EXPECT_EQ(visited_payloads(), (std::vector<std::uint64_t>{1, 2}));
    (void)s.g.update_bounds();
    EXPECT_TRUE(xf::is_empty(*s.g.subtree_bounds(s.h(sw))));
    EXPECT_TRUE(xf::is_empty(*s.g.subtree_bounds(s.h(root))));
    // Out of range: refused, the flags stay.
    EXPECT_EQ(s.g.select_child(s.h(sw), 1), scene_status::ok);
    (void)s.g.update_bounds();
    const auto before = snapshot(s.g, handles_of(s.m));
    EXPECT_EQ(s.g.select_child(s.h(sw), 3), scene_status::index_out_of_range);
    EXPECT_EQ(s.g.select_child(s.h(sw), std::numeric_limits<std::size_t>::max()), scene_status::index_out_of_range);
    EXPECT_TRUE(unchanged(before, snapshot(s.g, handles_of(s.m))));
    // set_child_active sets single edges: children 0 and 2 on, 1 off.
    EXPECT_EQ(s.g.set_child_active(s.h(sw), 0, true), scene_status::ok);
    EXPECT_EQ(s.g.set_child_active(s.h(sw), 2, true), scene_status::ok);
    EXPECT_EQ(s.g.set_child_active(s.h(sw), 1, false), scene_status::ok);
    EXPECT_EQ(active(), (flags{true, false, true, std::nullopt}));
    EXPECT_EQ(visited_payloads(), (std::vector<std::uint64_t>{1, 2, 10, 12}));
    (void)s.g.update_bounds();
    EXPECT_TRUE(same_bits(*s.g.subtree_bounds(s.h(sw)), xf::merge(s.m.nodes[kid[0]].box, s.m.nodes[kid[2]].box)));
    // An inactive edge still counts as a child and a parent.
    EXPECT_EQ(s.g.child_count(s.h(sw)), 3u);
    EXPECT_EQ(s.g.parent_count(s.h(kid[1])), 1u);
    EXPECT_EQ(s.g.child(s.h(sw), 1), s.h(kid[1]));
}

// A switch is a group until you select: its children are added active, like any node's, and
// traversed and bounded all; select_child then leaves exactly one (or none) active.
TYPED_TEST(SceneGraph, SwitchChildrenAreAddedActiveUntilSelected) {
    using T = TypeParam;
    using V = typename xf::scene_graph<T>::visit_type;
    xf::scene_graph<T> g;
    const handle sw = g.add_switch(1).value;
    const handle x = g.add_geometry(cube<T>(0, 0, 0, 1), 2).value, y = g.add_geometry(cube<T>(5, 0, 0, 1), 3).value;
    ASSERT_EQ(g.add_child(sw, x), scene_status::ok);
    ASSERT_EQ(g.add_child(sw, y), scene_status::ok);
    EXPECT_EQ(g.is_child_active(sw, 0), std::optional<bool>(true));
    EXPECT_EQ(g.is_child_active(sw, 1), std::optional<bool>(true));
    std::vector<std::uint64_t> seen;
    (void)g.traverse(sw, [&](const V& v) { seen.push_back(v.payload); }, [](const V&) {});
    EXPECT_EQ(seen, (std::vector<std::uint64_t>{1, 2, 3}));
    (void)g.update_bounds();
    EXPECT_TRUE(same_bits(*g.subtree_bounds(sw), xf::merge(cube<T>(0, 0, 0, 1), cube<T>(5, 0, 0, 1))));
    EXPECT_EQ(g.select_child(sw, 1), scene_status::ok);
    EXPECT_EQ(g.is_child_active(sw, 0), std::optional<bool>(false));
    EXPECT_EQ(g.is_child_active(sw, 1), std::optional<bool>(true));
    // A child added after the selection is active too (select again to keep one).
    const handle z = g.add_node(scene_kind::group, 4).value;
    ASSERT_EQ(g.add_child(sw, z), scene_status::ok);
    EXPECT_EQ(g.is_child_active(sw, 2), std::optional<bool>(true));
    seen.clear();
    (void)g.traverse(sw, [&](const V& v) { seen.push_back(v.payload); }, [](const V&) {});
    EXPECT_EQ(seen, (std::vector<std::uint64_t>{1, 3, 4}));
}

// Random DAGs: the traversal's event sequence is the model's recursive walk; the stack is
// balanced and exact in every callback; worlds match the long double path products.
TYPED_TEST(SceneGraph, RandomDagTraversalMatchesTheReferenceWalk) {
    using T = TypeParam;
    using V = typename xf::scene_graph<T>::visit_type;
    SCOPED_TRACE(xt::seed_trace());
    world_error worst;
    std::size_t max_depth = 0, instances = 0;
    for (int trial = 0; trial < 4; ++trial) {
        xt::rng r(3010 + static_cast<std::uint64_t>(trial));
        const scene<T> s = random_dag<T>(r, 300, 4000);
        const xf::mat4<T> base = trial == 0 ? xf::mat4<T>{} : random_affine<T>(r);
        const reference ref = walk(s.m, s.m.root, base);
        max_depth = std::max(max_depth, ref.max_depth);
        instances += ref.inst.size();
        std::size_t k = 0, bad_order = 0, bad_stack = 0, bad_world = 0, bad_path_world = 0, bad_undo = 0;
        std::vector<xf::mat4<T>> worlds;  // worlds[d]: the pre-order world at depth d of the current path
        auto check = [&](bool pre, const V& v) {
            if (k >= ref.events.size() || ref.events[k].pre != pre) {
                ++bad_order;
                ++k;
                return;
            }
            const ref_instance& ri = ref.inst[ref.events[k].inst];
            ++k;
            bool same = v.path_length == ri.path.size() && v.node == s.h(ri.path.back()) &&
                        v.kind == s.m.nodes[ri.path.back()].kind && v.payload == s.m.nodes[ri.path.back()].payload;
            for (std::size_t j = 0; same && j < ri.path.size(); ++j) same = v.path[j] == s.h(ri.path[j]);
            if (!same) {
                ++bad_order;
                return;
            }
            // The stack: one level per path node, the traversal's base at the bottom, the prefixes'
            // worlds at the levels below the top, bit for bit.
            const std::size_t d = v.depth();
            if (v.stack.depth() != v.path_length || !same_bits(v.stack.base(), base) || &v.world() != &v.stack.top())
                ++bad_stack;
            if (pre) {
                worlds.resize(d + 1);
                worlds[d] = v.world();
                const world_error e = world_err(ri, v.world());
                worst.linear = std::fmax(worst.linear, e.linear);
                worst.translation = std::fmax(worst.translation, e.translation);
                if (!(e.worst() <= kWorldTol) || !e.last_row_exact) ++bad_world;
                const std::optional<xf::mat4<T>> pw = s.g.world(v.path, v.path_length, base);
                if (!pw) {
                    ++bad_path_world;
                } else {
                    const world_error e2 = world_err(ri, *pw);
                    if (!(e2.worst() <= kWorldTol) || !e2.last_row_exact) ++bad_path_world;
                    if (!xt::kMayFuse && !same_bits(*pw, v.world())) ++bad_path_world;
                }
            } else if (worlds.size() < d + 1 || !same_bits(worlds[d], v.world())) {
                ++bad_undo;  // post sees the top pre saw: the children's pops restored it exactly
            }
            for (std::size_t j = 1; j <= d && j < worlds.size(); ++j)
                if (!same_bits(v.stack.at(j), worlds[j - 1])) ++bad_stack;
        };
        const xf::traverse_result res = s.g.traverse(
            s.h(s.m.root),
            [&](const V& v) {
                check(true, v);
                return visit_action::proceed;
            },
            [&](const V& v) { check(false, v); }, base);
        EXPECT_EQ(res.status, scene_status::ok);
        EXPECT_FALSE(res.stopped);
        EXPECT_EQ(res.visited, ref.inst.size());
        EXPECT_EQ(k, ref.events.size());
        EXPECT_EQ(bad_order, 0u) << "trial " << trial;
        EXPECT_EQ(bad_stack, 0u) << "trial " << trial;
        EXPECT_EQ(bad_world, 0u) << "trial " << trial;
        EXPECT_EQ(bad_path_world, 0u) << "trial " << trial;
        EXPECT_EQ(bad_undo, 0u) << "trial " << trial;
        // The last callback was the root's post, at stack depth 1: its pop returns to the base.
        ASSERT_FALSE(ref.events.empty());
        EXPECT_FALSE(ref.events.back().pre);
        EXPECT_EQ(ref.events.back().inst, 0u);
    }
    std::printf("[measured] %s: %zu instances (max depth %zu), world vs long double path product: linear %.3Lf, "
                "translation %.3Lf eps per product of the normwise scales (tolerance %.0Lf)\n",
                xt::type_name<T>(), instances, max_depth, worst.linear, worst.translation, kWorldTol);
}

TYPED_TEST(SceneGraph, InstancesUnderTwoAndFourParentsHaveTheirOwnWorlds) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    ld worst = 0, worst_box = 0;
    for (std::size_t parents : {std::size_t{2}, std::size_t{4}}) {
        xt::rng r(3020 + parents);
        scene<T> s;
        const std::size_t root = s.add(scene_kind::group, 1);
        s.m.root = root;
        const std::size_t shared = s.add(scene_kind::transform, 2), geo = s.add(scene_kind::geometry, 3);
        s.set_matrix(shared, random_affine<T>(r));
        s.set_box(geo, random_box<T>(r));
        s.link(shared, geo);
        std::vector<std::size_t> ps;
        for (std::size_t k = 0; k < parents; ++k) {
            ps.push_back(s.add(scene_kind::transform, 10 + k));
            s.set_trs(ps.back(), random_trs<T>(r));
            s.link(root, ps.back());
            s.link(ps.back(), shared);
        }
        EXPECT_EQ(s.g.parent_count(s.h(shared)), parents);
        const xf::mat4<T> base = random_affine<T>(r);
        const reference ref = walk(s.m, root, base);
        xf::scene_instances<T> out;
        ASSERT_EQ(s.g.collect_instances(s.h(root), out, base), scene_status::ok);
        ASSERT_EQ(out.size(), parents);  // one geometry, one instance per parent
        std::vector<xf::mat4<T>> worlds;
        std::size_t i = 0;
        for (const ref_instance& ri : ref.inst) {
            if (ri.path.back() != geo) continue;
            ASSERT_LT(i, out.size());
            EXPECT_EQ(out.node(i), s.h(geo));
            ASSERT_EQ(out.path_length(i), 4u);
            EXPECT_EQ(out.path(i)[0], s.h(root));
            EXPECT_EQ(out.path(i)[1], s.h(ps[i]));
            EXPECT_EQ(out.path(i)[2], s.h(shared));
            EXPECT_EQ(out.path(i)[3], s.h(geo));
            const world_error e = world_err(ri, out.world(i));
            worst = std::fmax(worst, e.worst());
            EXPECT_LE(e.worst(), kWorldTol);
            EXPECT_TRUE(e.last_row_exact);
            // The world box is transform_box(world, local bounds) and holds the 8 corners.
            XT_EXPECT_EQ_UP_TO_FMA(T, out.world_box(i), xf::transform_box(out.world(i), s.m.nodes[geo].box),
                                   box_terms_scale(out.world(i), s.m.nodes[geo].box), 4);
            box_ref leaf;
            leaf.box = to_lbox(s.m.nodes[geo].box);
            leaf.mag = max_abs(leaf.box);
            const world_box_ref<T> wb = world_box_reference(ri.world, out.world(i), leaf);
            const ld be = box_err(out.world_box(i), wb.box, wb.tol);
            worst_box = std::fmax(worst_box, be);
            EXPECT_LE(be, 1);
            for (int c = 0; c < 8; ++c)
                EXPECT_TRUE(contains_within(out.world_box(i), apply(ri.world, corner_ld(s.m.nodes[geo].box, c)), wb.tol))
                    << "instance " << i << " corner " << c;
            worlds.push_back(out.world(i));
            ++i;
        }
        EXPECT_EQ(i, parents);
        for (std::size_t a = 0; a < worlds.size(); ++a)
            for (std::size_t b = a + 1; b < worlds.size(); ++b)
                EXPECT_FALSE(worlds[a] == worlds[b]) << "instances " << a << " and " << b << " share a world";
        // world(path) of each instance agrees.
        for (std::size_t k = 0; k < out.size(); ++k) {
            const std::optional<xf::mat4<T>> w = s.g.world(out.path(k), out.path_length(k), base);
            ASSERT_TRUE(w.has_value());
            if (!xt::kMayFuse) {
                EXPECT_TRUE(same_bits(*w, out.world(k)));
            }
        }
    }
    std::printf("[measured] %s: instanced worlds %.3Lf eps per product of the scales (tolerance %.0Lf), world boxes "
                "%.3Lf of the propagated bound (tolerance 1)\n",
                xt::type_name<T>(), worst, kWorldTol, worst_box);
}

// collect_instances on random DAGs: every instance with non-empty local bounds, once per path,
// in pre-order, with its path, world and world box.
TYPED_TEST(SceneGraph, CollectInstancesListsEveryBoundedInstanceOncePerPath) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    ld worst = 0, worst_box = 0;
    std::size_t total = 0;
    for (int trial = 0; trial < 3; ++trial) {
        xt::rng r(3030 + static_cast<std::uint64_t>(trial));
        const scene<T> s = random_dag<T>(r, 300, 4000);
        const xf::mat4<T> base = random_affine<T>(r);
        const reference ref = walk(s.m, s.m.root, base);
        xf::scene_instances<T> out;
        ASSERT_EQ(s.g.collect_instances(s.h(s.m.root), out, base), scene_status::ok);
        std::size_t i = 0, bad = 0;
        for (const ref_instance& ri : ref.inst) {
            const std::size_t n = ri.path.back();
            if (xf::is_empty(s.m.nodes[n].box)) continue;
            if (i >= out.size()) {
                ++bad;
                break;
            }
            bool same = out.node(i) == s.h(n) && out.path_length(i) == ri.path.size();
            for (std::size_t j = 0; same && j < ri.path.size(); ++j) same = out.path(i)[j] == s.h(ri.path[j]);
            if (!same) ++bad;
            const world_error e = world_err(ri, out.world(i));
            worst = std::fmax(worst, e.worst());
            if (!(e.worst() <= kWorldTol) || !e.last_row_exact) ++bad;
            box_ref leaf;
            leaf.box = to_lbox(s.m.nodes[n].box);
            leaf.mag = max_abs(leaf.box);
            const world_box_ref<T> wb = world_box_reference(ri.world, out.world(i), leaf);
            const ld be = box_err(out.world_box(i), wb.box, wb.tol);
            worst_box = std::fmax(worst_box, be);
            if (!(be <= 1)) ++bad;
            for (int c = 0; c < 8; ++c)
                if (!contains_within(out.world_box(i), apply(ri.world, corner_ld(s.m.nodes[n].box, c)), wb.tol)) ++bad;
            if (!same_bits(out.world_boxes()[i], out.world_box(i))) ++bad;
            ++i;
        }
        EXPECT_EQ(bad, 0u) << "trial " << trial;
        EXPECT_EQ(i, out.size());
        EXPECT_GT(out.size(), 100u);
        total += out.size();
        // A second call replaces the contents; a bad root is refused and leaves out empty.
        ASSERT_EQ(s.g.collect_instances(s.h(s.m.root), out, base), scene_status::ok);
        EXPECT_EQ(out.size(), i);
        EXPECT_EQ(s.g.collect_instances(handle{}, out), scene_status::invalid_handle);
        EXPECT_EQ(out.size(), 0u);
    }
    std::printf("[measured] %s: %zu collected instances, worlds %.3Lf eps per product (tolerance %.0Lf), world boxes "
                "%.3Lf of the propagated bound (tolerance 1)\n",
                xt::type_name<T>(), total, worst, kWorldTol, worst_box);
}

// The hand-built DAG: the cached boxes against the long double recompute, and every transformed
// corner of every geometry instance below each node inside that node's box.
TYPED_TEST(SceneGraph, CachedBoundsContainEveryTransformedCorner) {
    using T = TypeParam;
    small_dag<T> t;
    EXPECT_TRUE(t.s.g.needs_bounds_update());
    EXPECT_EQ(t.s.g.update_bounds(), 6u);
    EXPECT_FALSE(t.s.g.needs_bounds_update());
    EXPECT_EQ(t.s.g.update_bounds(), 0u);
    std::vector<box_ref> memo(t.s.m.nodes.size());
    ld worst = 0;
    for (std::size_t n = 0; n < t.s.m.nodes.size(); ++n) {
        const box_ref& b = bounds_ref(t.s.m, n, memo);
        const ld tol[3] = {b.err, b.err, b.err};
        const xf::aabb<T> got = *t.s.g.subtree_bounds(t.h(n));
        const ld e = box_err(got, b.box, tol);
        worst = std::fmax(worst, e);
        EXPECT_LE(e, 1) << "node " << n;
        // Every geometry instance below n: corners through the locals below n (n's own local is
        // outside its box).
        const reference below = walk(t.s.m, n, xf::mat4<T>{});
        for (const ref_instance& ri : below.inst) {
            const std::size_t g = ri.path.back();
            if (xf::is_empty(t.s.m.nodes[g].box)) continue;
            lmat4 w;  // L(path[1]) ... L(g)
            for (std::size_t j = 1; j < ri.path.size(); ++j) w = w * to_lmat4(t.s.m.nodes[ri.path[j]].local);
            for (int c = 0; c < 8; ++c)
                EXPECT_TRUE(contains_within(got, apply(w, corner_ld(t.s.m.nodes[g].box, c)), tol))
                    << "node " << n << " geometry " << g << " corner " << c;
        }
    }
    EXPECT_FALSE(xf::is_empty(*t.s.g.subtree_bounds(t.h(t.root))));
    // world_bounds(path) of the root and of each instance of c.
    const handle p_root[] = {t.h(t.root)};
    const handle p_ac[] = {t.h(t.root), t.h(t.a), t.h(t.c)};
    const handle p_bc[] = {t.h(t.root), t.h(t.b), t.h(t.c)};
    const xf::mat4<T> base = xf::translation(xf::vec3<T>(5, -5, 1));
    for (const auto& path : {std::vector<handle>(p_root, p_root + 1), std::vector<handle>(p_ac, p_ac + 3),
                             std::vector<handle>(p_bc, p_bc + 3)}) {
        lmat4 w = to_lmat4(base);
        for (handle h : path) w = w * to_lmat4(t.s.m.nodes[t.s.m.id(h)].local);
        const xf::mat4<T> wf = *t.s.g.world(path.data(), path.size(), base);
        const world_box_ref<T> ref = world_box_reference(w, wf, memo[t.s.m.id(path.back())]);
        const xf::aabb<T> got = *t.s.g.world_bounds(path.data(), path.size(), base);
        const ld e = box_err(got, ref.box, ref.tol);
        worst = std::fmax(worst, e);
        EXPECT_LE(e, 1);
        XT_EXPECT_EQ_UP_TO_FMA(T, got, xf::transform_box(wf, *t.s.g.subtree_bounds(path.back())),
                               box_terms_scale(wf, *t.s.g.subtree_bounds(path.back())), 4);
        const reference below = walk(t.s.m, t.s.m.id(path.back()), xf::mat4<T>{});
        for (const ref_instance& ri : below.inst) {
            const std::size_t g = ri.path.back();
            if (xf::is_empty(t.s.m.nodes[g].box)) continue;
            lmat4 wg = w;
            for (std::size_t j = 1; j < ri.path.size(); ++j) wg = wg * to_lmat4(t.s.m.nodes[ri.path[j]].local);
            for (int c = 0; c < 8; ++c)
                EXPECT_TRUE(contains_within(got, apply(wg, corner_ld(t.s.m.nodes[g].box, c)), ref.tol));
        }
    }
    // The two instances of c have different world boxes.
    EXPECT_FALSE(*t.s.g.world_bounds(p_ac, 3) == *t.s.g.world_bounds(p_bc, 3));
    std::printf("[measured] %s: hand-built DAG boxes %.3Lf of the propagated bound (tolerance 1)\n", xt::type_name<T>(),
                worst);
}

// Which nodes an edit makes stale: the node and its ancestors through every parent (a transform:
// only its ancestors); update_bounds recomputes exactly those, each once.
TYPED_TEST(SceneGraph, UpdateBoundsRecomputesExactlyTheStaleNodes) {
    using T = TypeParam;
    small_dag<T> t;
    auto& g = t.s.g;
    (void)g.update_bounds();
    // e: itself, c, a, b (c's two parents) and the root.
    EXPECT_EQ(g.set_local_bounds(t.h(t.e), cube<T>(0, 0, 0, 2)), scene_status::ok);
    EXPECT_TRUE(g.needs_bounds_update());
    EXPECT_EQ(g.update_bounds(), 5u);
    EXPECT_FALSE(g.needs_bounds_update());
    // c's transform enters a's and b's boxes, not its own: a, b, root.
    EXPECT_EQ(g.set_transform(t.h(t.c), xf::rotation_y(T(1))), scene_status::ok);
    EXPECT_TRUE(g.needs_bounds_update());
    EXPECT_EQ(g.update_bounds(), 3u);
    // The root's transform enters no cached box.
    EXPECT_EQ(g.set_transform(t.h(t.root), xf::translation(xf::vec3<T>(1, 2, 3))), scene_status::ok);
    EXPECT_FALSE(g.needs_bounds_update());
    EXPECT_EQ(g.update_bounds(), 0u);
    // d: itself, a, root.
    EXPECT_EQ(g.set_local_bounds(t.h(t.d), xf::aabb<T>{}), scene_status::ok);
    EXPECT_EQ(g.update_bounds(), 3u);
    // Two edits sharing ancestors: e and d -> e, c, a, b, d, root.
    EXPECT_EQ(g.set_local_bounds(t.h(t.e), cube<T>(0, 0, 0, 1)), scene_status::ok);
    EXPECT_EQ(g.set_local_bounds(t.h(t.d), cube<T>(0, 0, 0, 1)), scene_status::ok);
    EXPECT_EQ(g.update_bounds(), 6u);
    // set_child_active(b, 0): b and root; remove_child(a, c): a and root; add_child(a, c): a, root.
    EXPECT_EQ(g.set_child_active(t.h(t.b), 0, false), scene_status::ok);
    EXPECT_EQ(g.update_bounds(), 2u);
    EXPECT_EQ(g.remove_child(t.h(t.a), t.h(t.c)), scene_status::ok);
    EXPECT_EQ(g.update_bounds(), 2u);
    EXPECT_EQ(g.add_child(t.h(t.a), t.h(t.c)), scene_status::ok);
    EXPECT_EQ(g.update_bounds(), 2u);
    // set_kind and payload writes change no box.
    EXPECT_EQ(g.set_kind(t.h(t.e), scene_kind::first_user), scene_status::ok);
    *g.payload(t.h(t.e)) = 77;
    EXPECT_FALSE(g.needs_bounds_update());
    // mark_all_bounds_stale: every live node.
    g.mark_all_bounds_stale();
    EXPECT_TRUE(g.needs_bounds_update());
    EXPECT_EQ(g.update_bounds(), 6u);
}

// Random edits, valid and refused, against the model: statuses, snapshots of refused edits,
// which nodes become stale, and after each update the boxes against the long double recompute,
// the full recompute and (at the end) a fresh graph.
TYPED_TEST(SceneGraph, BoundsAfterRandomEditsEqualABruteForceRecompute) {
    using T = TypeParam;
    using V = typename xf::scene_graph<T>::visit_type;
    SCOPED_TRACE(xt::seed_trace());
    ld worst = 0, worst_world = 0;
    std::size_t edits = 0, refused = 0, updates = 0;
    for (int trial = 0; trial < 3; ++trial) {
        xt::rng r(3040 + static_cast<std::uint64_t>(trial));
        scene<T> s = random_dag<T>(r, 150, 3000);
        EXPECT_EQ(s.g.update_bounds(), s.m.live_count());
        std::set<std::size_t> stale;
        auto mark_up = [&](std::size_t n, bool self) {
            if (self) stale.insert(n);
            for (std::size_t a : s.m.ancestors(n)) stale.insert(a);
        };
        auto random_live = [&]() {
            for (;;) {
                const std::size_t n = pick(r, s.m.nodes.size());
                if (s.m.nodes[n].live) return n;
            }
        };
        std::vector<handle> dead;  // handles of removed nodes
        auto verify = [&]() {
            ++updates;
            EXPECT_EQ(s.g.needs_bounds_update(), !stale.empty());
            EXPECT_EQ(s.g.update_bounds(), stale.size());
            stale.clear();
            EXPECT_FALSE(s.g.needs_bounds_update());
            std::vector<box_ref> memo(s.m.nodes.size());
            std::vector<xf::aabb<T>> boxes(s.m.nodes.size());
            std::size_t bad = 0;
            for (std::size_t n = 0; n < s.m.nodes.size(); ++n) {
                if (!s.m.nodes[n].live) continue;
                const box_ref& b = bounds_ref(s.m, n, memo);
                const ld tol[3] = {b.err, b.err, b.err};
                boxes[n] = *s.g.subtree_bounds(s.h(n));
                const ld e = box_err(boxes[n], b.box, tol);
                worst = std::fmax(worst, e);
                if (!(e <= 1)) ++bad;
            }
            EXPECT_EQ(bad, 0u);
            // The full recompute gives the same bits.
            s.g.mark_all_bounds_stale();
            EXPECT_TRUE(s.g.needs_bounds_update());
            EXPECT_EQ(s.g.update_bounds(), s.m.live_count());
            for (std::size_t n = 0; n < s.m.nodes.size(); ++n)
                if (s.m.nodes[n].live && !same_bits(*s.g.subtree_bounds(s.h(n)), boxes[n])) ++bad;
            EXPECT_EQ(bad, 0u) << "incremental and full recompute differ";
            // world_bounds of the root and of every 7th instance.
            const xf::mat4<T> base = xf::translation(xf::vec3<T>(1, -2, 3));
            const reference ref = walk(s.m, s.m.root, base);
            for (std::size_t k = 0; k < ref.inst.size(); k += 7) {
                const ref_instance& ri = ref.inst[k];
                std::vector<handle> path;
                for (std::size_t id : ri.path) path.push_back(s.h(id));
                const std::optional<xf::mat4<T>> wf = s.g.world(path.data(), path.size(), base);
                const std::optional<xf::aabb<T>> wb = s.g.world_bounds(path.data(), path.size(), base);
                if (!wf || !wb) {
                    ++bad;
                    continue;
                }
                const world_box_ref<T> wr = world_box_reference(ri.world, *wf, memo[ri.path.back()]);
                const ld e = box_err(*wb, wr.box, wr.tol);
                worst_world = std::fmax(worst_world, e);
                if (!(e <= 1)) ++bad;
            }
            // The root's world box holds every transformed corner of every instance.
            const handle rp[] = {s.h(s.m.root)};
            const xf::aabb<T> root_box = *s.g.world_bounds(rp, 1, base);
            const world_box_ref<T> wr = world_box_reference(ref.inst[0].world, *s.g.world(rp, 1, base), memo[s.m.root]);
            for (const ref_instance& ri : ref.inst) {
                const xf::aabb<T>& lb = s.m.nodes[ri.path.back()].box;
                if (xf::is_empty(lb)) continue;
                for (int c = 0; c < 8; ++c)
                    if (!contains_within(root_box, apply(ri.world, corner_ld(lb, c)), wr.tol)) ++bad;
            }
            EXPECT_EQ(bad, 0u) << "world bounds";
        };
        for (int step = 0; step < 250; ++step) {
            const ld u = r.uniform();
            const auto before = snapshot(s.g, handles_of(s.m));
            scene_status want = scene_status::ok, got = scene_status::ok;
            if (u < 0.15L) {  // set_transform, matrix or TRS
                const std::size_t n = random_live();
                if (r.uniform() < 0.5L) {
                    s.set_matrix(n, random_affine<T>(r));
                } else {
                    s.set_trs(n, random_trs<T>(r));
                }
                mark_up(n, false);
            } else if (u < 0.30L) {  // set_local_bounds, sometimes to the empty box
                const std::size_t n = random_live();
                s.set_box(n, r.uniform() < 0.2L ? xf::aabb<T>{} : random_box<T>(r));
                mark_up(n, true);
            } else if (u < 0.50L) {  // add_child: valid, cycle or duplicate
                const std::size_t p = random_live(), c = random_live();
                if (p == c || s.m.reaches(c, p)) {
                    want = scene_status::cycle;
                } else if (s.m.edge_index(p, c) != npos) {
                    want = scene_status::duplicate_edge;
                } else {
                    s.m.nodes[p].kids.push_back(c);
                    const bool fits = s.m.instances_all(s.m.root) <= 3000;
                    s.m.nodes[p].kids.pop_back();
                    if (!fits) continue;
                }
                if (want == scene_status::ok) {
                    s.link(p, c);
                    mark_up(p, true);
                } else {
                    got = s.g.add_child(s.h(p), s.h(c));
                }
            } else if (u < 0.62L) {  // remove_child: an edge, or a random pair
                const std::size_t p = random_live();
                std::size_t c = random_live();
                if (!s.m.nodes[p].kids.empty() && r.uniform() < 0.6L) c = s.m.nodes[p].kids[pick(r, s.m.nodes[p].kids.size())];
                const std::size_t k = s.m.edge_index(p, c);
                got = s.g.remove_child(s.h(p), s.h(c));
                if (k == npos) {
                    want = scene_status::not_a_child;
                } else {
                    s.m.nodes[p].kids.erase(s.m.nodes[p].kids.begin() + static_cast<std::ptrdiff_t>(k));
                    s.m.nodes[p].active.erase(s.m.nodes[p].active.begin() + static_cast<std::ptrdiff_t>(k));
                    mark_up(p, true);
                }
            } else if (u < 0.74L) {  // set_child_active, index possibly one past the end
                const std::size_t n = random_live(), k = pick(r, s.m.nodes[n].kids.size() + 1);
                const bool on = r.uniform() < 0.5L;
                if (k == s.m.nodes[n].kids.size()) {
                    want = scene_status::index_out_of_range;
                    got = s.g.set_child_active(s.h(n), k, on);
                } else {
                    s.set_active(n, k, on);
                    mark_up(n, true);
                }
            } else if (u < 0.82L) {  // select_child: one, none, or out of range
                const std::size_t n = random_live(), nk = s.m.nodes[n].kids.size(), k = pick(r, nk + 2);
                if (k == nk + 1) {
                    want = scene_status::index_out_of_range;
                    got = s.g.select_child(s.h(n), nk + 5);
                } else {
                    s.select(n, k == nk ? npos : k);
                    mark_up(n, true);
                }
            } else if (u < 0.88L) {  // remove_node: refused while referenced, or detached
                const std::size_t n = random_live();
                if (n == s.m.root) continue;
                const std::set<std::size_t> anc = s.m.ancestors(n);
                if (!anc.empty() && r.uniform() < 0.5L) {
                    want = scene_status::still_referenced;
                    got = s.g.remove_node(s.h(n));
                } else {
                    EXPECT_EQ(s.g.remove_node(s.h(n), xf::scene_remove::detach), scene_status::ok);
                    for (std::size_t a : anc) stale.insert(a);
                    stale.erase(n);
                    for (auto& p : s.m.nodes) {
                        if (!p.live) continue;
                        for (std::size_t k = p.kids.size(); k-- > 0;)
                            if (p.kids[k] == n) {
                                p.kids.erase(p.kids.begin() + static_cast<std::ptrdiff_t>(k));
                                p.active.erase(p.active.begin() + static_cast<std::ptrdiff_t>(k));
                            }
                    }
                    s.m.nodes[n].live = false;
                    s.m.nodes[n].kids.clear();
                    s.m.nodes[n].active.clear();
                    dead.push_back(s.h(n));
                }
            } else if (u < 0.94L) {  // a new node under a random parent
                const std::size_t p = random_live();
                const std::size_t n = s.add(scene_kind::geometry, 5000 + static_cast<std::uint64_t>(step));
                s.set_box(n, random_box<T>(r));
                stale.insert(n);
                s.m.nodes[p].kids.push_back(n);
                const bool fits = s.m.instances_all(s.m.root) <= 3000;
                s.m.nodes[p].kids.pop_back();
                if (fits) {
                    s.link(p, n);
                    mark_up(p, true);
                }
            } else {  // an edit through a removed handle
                if (dead.empty()) continue;
                const handle h = dead[pick(r, dead.size())];
                want = scene_status::invalid_handle;
                got = r.uniform() < 0.5L ? s.g.set_local_bounds(h, random_box<T>(r)) : s.g.add_child(s.h(s.m.root), h);
            }
            ++edits;
            if (want != scene_status::ok) {
                ++refused;
                EXPECT_EQ(got, want) << "step " << step;
                EXPECT_TRUE(unchanged(before, snapshot(s.g, handles_of(s.m)))) << "step " << step << ": " << to_string(want);
            }
            EXPECT_EQ(s.g.size(), s.m.live_count());
            EXPECT_EQ(s.g.edge_count(), s.m.edge_count());
            EXPECT_EQ(s.g.needs_bounds_update(), !stale.empty()) << "step " << step;
            if (step % 10 == 9) verify();
        }
        verify();
        // The graph's structure is the model's.
        std::size_t bad = 0;
        for (std::size_t n = 0; n < s.m.nodes.size(); ++n) {
            const auto& x = s.m.nodes[n];
            if (s.g.contains(x.h) != x.live) ++bad;
            if (!x.live) continue;
            if (s.g.child_count(x.h) != x.kids.size()) ++bad;
            for (std::size_t k = 0; k < x.kids.size(); ++k)
                if (s.g.child(x.h, k) != s.h(x.kids[k]) || s.g.is_child_active(x.h, k) != std::optional<bool>(x.active[k] != 0)) ++bad;
        }
        EXPECT_EQ(bad, 0u);
        // A fresh graph of the final model computes the same bits.
        xf::scene_graph<T> fresh;
        std::vector<handle> fh(s.m.nodes.size());
        for (std::size_t n = 0; n < s.m.nodes.size(); ++n) {
            const auto& x = s.m.nodes[n];
            if (!x.live) continue;
            fh[n] = fresh.add_node(x.kind, x.payload).value;
            EXPECT_EQ(fresh.set_transform(fh[n], x.local), scene_status::ok);
            EXPECT_EQ(fresh.set_local_bounds(fh[n], x.box), scene_status::ok);
        }
        for (std::size_t n = 0; n < s.m.nodes.size(); ++n) {
            const auto& x = s.m.nodes[n];
            if (!x.live) continue;
            for (std::size_t k = 0; k < x.kids.size(); ++k) {
                EXPECT_EQ(fresh.add_child(fh[n], fh[x.kids[k]]), scene_status::ok);
                if (!x.active[k]) {
                    EXPECT_EQ(fresh.set_child_active(fh[n], k, false), scene_status::ok);
                }
            }
        }
        EXPECT_EQ(fresh.update_bounds(), s.m.live_count());
        for (std::size_t n = 0; n < s.m.nodes.size(); ++n)
            if (s.m.nodes[n].live && !same_bits(*fresh.subtree_bounds(fh[n]), *s.g.subtree_bounds(s.h(n)))) ++bad;
        EXPECT_EQ(bad, 0u) << "fresh graph";
        // And the same traversal.
        std::vector<std::uint64_t> a, b;
        (void)s.g.traverse(s.h(s.m.root), [&](const V& v) { a.push_back(v.payload); }, [](const V&) {});
        (void)fresh.traverse(fh[s.m.root], [&](const V& v) { b.push_back(v.payload); }, [](const V&) {});
        EXPECT_EQ(a, b);
    }
    std::printf("[measured] %s: %zu edits (%zu refused), %zu updates; subtree boxes %.3Lf and world boxes %.3Lf of "
                "the propagated bound (tolerance 1)\n",
                xt::type_name<T>(), edits, refused, updates, worst, worst_world);
}

// ---- bad input -------------------------------------------------------------------------------

TYPED_TEST(SceneGraph, AddChildClosingACycleIsRefusedAndChangesNothing) {
    using T = TypeParam;
    xt::rng r(3050);
    small_dag<T> t;
    auto& s = t.s;
    // A 1000-node chain under b.
    std::vector<std::size_t> chain;
    for (std::size_t k = 0; k < 1000; ++k) {
        const std::size_t parent = k == 0 ? t.b : chain.back();
        chain.push_back(s.add(scene_kind::transform, 2000 + k));
        s.set_matrix(chain.back(), random_affine<T>(r, 1));
        s.link(parent, chain.back());
    }
    s.set_active(t.c, 0, false);  // an inactive edge c -> e
    (void)s.g.update_bounds();
    const std::vector<handle> hs = handles_of(s.m);
    const auto before = snapshot(s.g, hs);
    struct attempt {
        std::size_t parent, child;
        const char* what;
    };
    const attempt attempts[] = {
        {t.a, t.a, "self-edge"},
        {chain.back(), chain.back(), "self-edge at the end of the chain"},
        {t.c, t.a, "two-cycle: a is c's parent"},
        {t.e, t.root, "through the instancing (e under c under a and b)"},
        {t.e, t.b, "e's ancestor through its second path"},
        {chain.back(), t.root, "a 1002-node cycle (root, b, the chain)"},
        {chain.back(), chain[0], "a 1000-node cycle"},
        {chain[500], t.b, "from the middle of the chain back to b"},
        {t.e, t.c, "through the inactive edge c -> e"},
    };
    for (const attempt& at : attempts) {
        EXPECT_EQ(s.g.add_child(s.h(at.parent), s.h(at.child)), scene_status::cycle) << at.what;
        EXPECT_TRUE(unchanged(before, snapshot(s.g, hs))) << at.what;
    }
    // The refused edits left no stale mark: nothing to update.
    EXPECT_FALSE(s.g.needs_bounds_update());
    EXPECT_EQ(s.g.update_bounds(), 0u);
    // Edges that close no cycle are still accepted afterwards (the walk left no marks behind).
    EXPECT_EQ(s.g.add_child(s.h(t.a), s.h(chain[10])), scene_status::ok);
    EXPECT_EQ(s.g.add_child(s.h(chain[999]), s.h(t.d)), scene_status::ok);
}

TYPED_TEST(SceneGraph, DuplicateEdgeIsRefusedAndChangesNothing) {
    using T = TypeParam;
    small_dag<T> t;
    (void)t.s.g.update_bounds();
    t.s.set_active(t.a, 1, false);
    const std::vector<handle> hs = handles_of(t.s.m);
    const auto before = snapshot(t.s.g, hs);
    EXPECT_EQ(t.s.g.add_child(t.h(t.a), t.h(t.c)), scene_status::duplicate_edge);
    EXPECT_EQ(t.s.g.add_child(t.h(t.b), t.h(t.c)), scene_status::duplicate_edge);
    EXPECT_EQ(t.s.g.add_child(t.h(t.a), t.h(t.d)), scene_status::duplicate_edge) << "an inactive edge is an edge";
    EXPECT_TRUE(unchanged(before, snapshot(t.s.g, hs)));
}

TYPED_TEST(SceneGraph, RemoveChildOfANonChildIsRefusedAndChangesNothing) {
    using T = TypeParam;
    small_dag<T> t;
    (void)t.s.g.update_bounds();
    const std::vector<handle> hs = handles_of(t.s.m);
    const auto before = snapshot(t.s.g, hs);
    EXPECT_EQ(t.s.g.remove_child(t.h(t.c), t.h(t.a)), scene_status::not_a_child) << "the reverse of an edge";
    EXPECT_EQ(t.s.g.remove_child(t.h(t.root), t.h(t.c)), scene_status::not_a_child) << "a grandchild";
    EXPECT_EQ(t.s.g.remove_child(t.h(t.a), t.h(t.a)), scene_status::not_a_child) << "itself";
    EXPECT_EQ(t.s.g.remove_child(t.h(t.b), t.h(t.d)), scene_status::not_a_child) << "a sibling's child";
    EXPECT_TRUE(unchanged(before, snapshot(t.s.g, hs)));
    // Removing an edge twice: the second is refused.
    EXPECT_EQ(t.s.g.remove_child(t.h(t.b), t.h(t.c)), scene_status::ok);
    const auto after_one = snapshot(t.s.g, hs);
    EXPECT_EQ(t.s.g.remove_child(t.h(t.b), t.h(t.c)), scene_status::not_a_child);
    EXPECT_TRUE(unchanged(after_one, snapshot(t.s.g, hs)));
    EXPECT_EQ(t.s.g.parent_count(t.h(t.c)), 1u);
    EXPECT_EQ(t.s.g.child_count(t.h(t.b)), 0u);
}

TYPED_TEST(SceneGraph, ChildIndexOutOfRangeIsRefusedAndChangesNothing) {
    using T = TypeParam;
    small_dag<T> t;
    (void)t.s.g.update_bounds();
    const std::vector<handle> hs = handles_of(t.s.m);
    const auto before = snapshot(t.s.g, hs);
    const std::size_t big = std::numeric_limits<std::size_t>::max();
    for (std::size_t k : {std::size_t{2}, std::size_t{3}, std::size_t{xf::no_index}, big}) {
        EXPECT_EQ(t.s.g.set_child_active(t.h(t.a), k, false), scene_status::index_out_of_range) << k;
        EXPECT_EQ(t.s.g.child(t.h(t.a), k), handle{}) << k;
        EXPECT_FALSE(t.s.g.is_child_active(t.h(t.a), k).has_value()) << k;
    }
    EXPECT_EQ(t.s.g.select_child(t.h(t.a), 2), scene_status::index_out_of_range);
    EXPECT_EQ(t.s.g.select_child(t.h(t.a), big), scene_status::index_out_of_range);
    EXPECT_EQ(t.s.g.set_child_active(t.h(t.e), 0, true), scene_status::index_out_of_range) << "a leaf";
    EXPECT_EQ(t.s.g.select_child(t.h(t.e), 0), scene_status::index_out_of_range) << "a leaf";
    EXPECT_TRUE(unchanged(before, snapshot(t.s.g, hs)));
    // The last valid index works.
    EXPECT_EQ(t.s.g.child(t.h(t.a), 1), t.h(t.d));
    EXPECT_EQ(t.s.g.set_child_active(t.h(t.a), 1, false), scene_status::ok);
}

TYPED_TEST(SceneGraph, RemoveNodeStillReferencedIsRefusedAndDetachUnlinks) {
    using T = TypeParam;
    using V = typename xf::scene_graph<T>::visit_type;
    small_dag<T> t;
    auto& g = t.s.g;
    (void)g.update_bounds();
    const std::vector<handle> hs = handles_of(t.s.m);
    const auto before = snapshot(g, hs);
    EXPECT_EQ(g.remove_node(t.h(t.c)), scene_status::still_referenced);
    EXPECT_EQ(g.remove_node(t.h(t.c), xf::scene_remove::if_unreferenced), scene_status::still_referenced);
    EXPECT_EQ(g.remove_node(t.h(t.e)), scene_status::still_referenced);
    EXPECT_TRUE(unchanged(before, snapshot(g, hs)));
    // Detach c: the edges a -> c, b -> c and c -> e go; a keeps d, in order; e stays, unreachable.
    EXPECT_EQ(g.remove_node(t.h(t.c), xf::scene_remove::detach), scene_status::ok);
    EXPECT_FALSE(g.contains(t.h(t.c)));
    EXPECT_EQ(g.size(), 5u);
    EXPECT_EQ(g.edge_count(), 3u);  // root -> a, root -> b, a -> d
    EXPECT_EQ(g.child_count(t.h(t.a)), 1u);
    EXPECT_EQ(g.child(t.h(t.a), 0), t.h(t.d));
    EXPECT_EQ(g.child_count(t.h(t.b)), 0u);
    EXPECT_TRUE(g.contains(t.h(t.e)));
    EXPECT_EQ(g.parent_count(t.h(t.e)), 0u);
    EXPECT_TRUE(same_bits(*g.local_bounds(t.h(t.e)), t.s.m.nodes[t.e].box));
    // a, b and root are stale; e, d are not.
    EXPECT_TRUE(g.needs_bounds_update());
    EXPECT_EQ(g.update_bounds(), 3u);
    EXPECT_TRUE(xf::is_empty(*g.subtree_bounds(t.h(t.b))));
    EXPECT_TRUE(same_bits(*g.subtree_bounds(t.h(t.a)), xf::transform_box(t.s.m.nodes[t.d].local, t.s.m.nodes[t.d].box)));
    std::vector<std::uint64_t> seen;
    (void)g.traverse(t.h(t.root), [&](const V& v) { seen.push_back(v.payload); }, [](const V&) {});
    EXPECT_EQ(seen, (std::vector<std::uint64_t>{100, 101, 104, 102}));
    // Now unreferenced, e goes without detach; removing a node removes its edges to its children.
    EXPECT_EQ(g.remove_node(t.h(t.e)), scene_status::ok);
    EXPECT_EQ(g.remove_node(t.h(t.a)), scene_status::still_referenced);
    EXPECT_EQ(g.remove_child(t.h(t.root), t.h(t.a)), scene_status::ok);
    EXPECT_EQ(g.remove_node(t.h(t.a)), scene_status::ok);
    EXPECT_EQ(g.parent_count(t.h(t.d)), 0u);
    EXPECT_TRUE(g.contains(t.h(t.d)));
    EXPECT_EQ(g.size(), 3u);
    EXPECT_EQ(g.edge_count(), 1u);
}

// A removed handle is refused by every function that takes a handle, also after its slot is
// reused; so are the null handle and handles never issued. Nothing changes, and the node now
// in the slot is untouched.
TYPED_TEST(SceneGraph, DanglingHandlesAreRefusedEverywhere) {
    using T = TypeParam;
    using V = typename xf::scene_graph<T>::visit_type;
    small_dag<T> t;
    auto& g = t.s.g;
    const handle live = t.h(t.a);
    const handle dead = g.add_geometry(cube<T>(0, 0, 0, 1), 55).value;
    ASSERT_EQ(g.add_child(live, dead), scene_status::ok);
    ASSERT_EQ(g.remove_node(dead, xf::scene_remove::detach), scene_status::ok);
    (void)g.update_bounds();
    auto check_refused = [&](handle bad, const char* what, const std::vector<handle>& hs) {
        SCOPED_TRACE(what);
        const auto before = snapshot(g, hs);
        EXPECT_FALSE(g.contains(bad));
        EXPECT_EQ(g.remove_node(bad), scene_status::invalid_handle);
        EXPECT_EQ(g.remove_node(bad, xf::scene_remove::detach), scene_status::invalid_handle);
        EXPECT_EQ(g.add_child(live, bad), scene_status::invalid_handle);
        EXPECT_EQ(g.add_child(bad, live), scene_status::invalid_handle);
        EXPECT_EQ(g.add_child(bad, bad), scene_status::invalid_handle);
        EXPECT_EQ(g.remove_child(live, bad), scene_status::invalid_handle);
        EXPECT_EQ(g.remove_child(bad, live), scene_status::invalid_handle);
        EXPECT_EQ(g.child_count(bad), 0u);
        EXPECT_EQ(g.parent_count(bad), 0u);
        EXPECT_EQ(g.child(bad, 0), handle{});
        EXPECT_FALSE(g.is_child_active(bad, 0).has_value());
        EXPECT_EQ(g.set_child_active(bad, 0, true), scene_status::invalid_handle);
        EXPECT_EQ(g.select_child(bad, 0), scene_status::invalid_handle);
        EXPECT_EQ(g.select_child(bad, xf::no_index), scene_status::invalid_handle);
        EXPECT_EQ(g.set_transform(bad, xf::translation(xf::vec3<T>(1, 2, 3))), scene_status::invalid_handle);
        EXPECT_EQ(g.set_transform(bad, xf::trs<T>{}), scene_status::invalid_handle);
        EXPECT_FALSE(g.local_matrix(bad).has_value());
        EXPECT_FALSE(g.local_trs(bad).has_value());
        EXPECT_EQ(g.set_local_bounds(bad, cube<T>(0, 0, 0, 1)), scene_status::invalid_handle);
        EXPECT_FALSE(g.local_bounds(bad).has_value());
        EXPECT_FALSE(g.kind(bad).has_value());
        EXPECT_EQ(g.set_kind(bad, scene_kind::first_user), scene_status::invalid_handle);
        EXPECT_EQ(g.payload(bad), nullptr);
        EXPECT_EQ(static_cast<const xf::scene_graph<T>&>(g).payload(bad), nullptr);
        EXPECT_FALSE(g.subtree_bounds(bad).has_value());
        const handle p1[] = {bad}, p2[] = {t.h(t.root), bad}, p3[] = {bad, live};
        EXPECT_FALSE(g.world(p1, 1).has_value());
        EXPECT_FALSE(g.world(p2, 2).has_value());
        EXPECT_FALSE(g.world(p3, 2).has_value());
        EXPECT_FALSE(g.world_bounds(p1, 1).has_value());
        EXPECT_FALSE(g.world_bounds(p2, 2).has_value());
        int callbacks = 0;
        const xf::traverse_result res = g.traverse(bad, [&](const V&) { ++callbacks; }, [&](const V&) { ++callbacks; });
        EXPECT_EQ(res.status, scene_status::invalid_handle);
        EXPECT_EQ(res.visited, 0u);
        EXPECT_FALSE(res.stopped);
        EXPECT_EQ(callbacks, 0);
        xf::scene_instances<T> out;
        EXPECT_EQ(g.collect_instances(bad, out), scene_status::invalid_handle);
        EXPECT_EQ(out.size(), 0u);
        EXPECT_TRUE(unchanged(before, snapshot(g, hs)));
    };
    std::vector<handle> hs = handles_of(t.s.m);
    hs.push_back(dead);
    check_refused(dead, "removed", hs);
    check_refused(handle{}, "null", hs);
    check_refused(handle{1000, 1}, "slot never issued", hs);
    check_refused(handle{t.h(t.a).slot, t.h(t.a).generation + 2}, "a generation not yet issued", hs);
    check_refused(handle{t.h(t.a).slot, t.h(t.a).generation + 1}, "an even (free) generation", hs);
    check_refused(handle{t.h(t.a).slot, 0}, "generation 0", hs);
    // Reuse the slot: the new node gets the same slot and another generation; the old handle is
    // still refused everywhere and touches nothing of the new node.
    const handle reused = g.add_geometry(cube<T>(3, 3, 3, 1), 66).value;
    ASSERT_EQ(g.add_child(t.h(t.b), reused), scene_status::ok);
    (void)g.update_bounds();
    EXPECT_EQ(reused.slot, dead.slot) << "the free slot is reused first";
    EXPECT_NE(reused, dead);
    hs.push_back(reused);
    check_refused(dead, "removed, slot reused", hs);
    EXPECT_EQ(*g.payload(reused), 66u);
    EXPECT_EQ(g.parent_count(reused), 1u);
    // Remove and reuse again: both old handles stay refused.
    ASSERT_EQ(g.remove_node(reused, xf::scene_remove::detach), scene_status::ok);
    const handle third = g.add_node(scene_kind::group, 77).value;
    EXPECT_EQ(third.slot, dead.slot);
    hs.push_back(third);
    (void)g.update_bounds();
    check_refused(reused, "removed twice over", hs);
    check_refused(dead, "removed thrice over", hs);
    EXPECT_EQ(*g.payload(third), 77u);
}

TYPED_TEST(SceneGraph, WorldOfABadPathIsEmpty) {
    using T = TypeParam;
    small_dag<T> t;
    const auto& g = t.s.g;
    const handle ok3[] = {t.h(t.root), t.h(t.a), t.h(t.c)};
    EXPECT_TRUE(g.world(ok3, 3).has_value());
    EXPECT_FALSE(g.world(ok3, 0).has_value()) << "count 0";
    EXPECT_FALSE(g.world_bounds(ok3, 0).has_value()) << "count 0";
    const handle skip[] = {t.h(t.root), t.h(t.c)};
    EXPECT_FALSE(g.world(skip, 2).has_value()) << "root -> c is not an edge";
    const handle reversed[] = {t.h(t.c), t.h(t.a)};
    EXPECT_FALSE(g.world(reversed, 2).has_value()) << "c -> a is not an edge";
    EXPECT_FALSE(g.world_bounds(reversed, 2).has_value());
    // A path need not start at a root, and an inactive edge still names an instance.
    t.s.set_active(t.a, 0, false);
    const handle sub[] = {t.h(t.a), t.h(t.c), t.h(t.e)};
    const std::optional<xf::mat4<T>> w = g.world(sub, 3);
    ASSERT_TRUE(w.has_value());
    const lmat4 ref = to_lmat4(t.s.m.nodes[t.a].local) * to_lmat4(t.s.m.nodes[t.c].local);
    ref_instance ri;
    ri.path = {t.a, t.c, t.e};
    ri.world = ref;
    ri.linear_scale = 1;
    ri.translation_scale = 4;
    EXPECT_LE(world_err(ri, *w).worst(), kWorldTol);
}

TYPED_TEST(SceneGraph, UserKindsAndPayloadsRoundTrip) {
    using T = TypeParam;
    struct mesh_ref {
        std::uint32_t mesh;
        std::uint16_t material;
        std::uint8_t flags;
        float lod_bias;
    };
    using G = xf::scene_graph<T, mesh_ref>;
    using V = typename G::visit_type;
    G g;
    const handle root = g.add_node(scene_kind::group, mesh_ref{0, 0, 0, 0.f}).value;
    std::vector<handle> kids;
    const std::uint16_t kinds[] = {scene_kind::first_user, static_cast<std::uint16_t>(scene_kind::first_user + 1),
                                   static_cast<std::uint16_t>(scene_kind::first_user + 999), 65535};
    for (std::uint16_t k : kinds) {
        const handle h = g.add_node().value;
        EXPECT_EQ(g.set_kind(h, k), scene_status::ok);
        *g.payload(h) = mesh_ref{static_cast<std::uint32_t>(k) * 3u, static_cast<std::uint16_t>(k ^ 0x5a5a), 7, 0.25f};
        EXPECT_EQ(g.set_transform(h, xf::translation(xf::vec3<T>(static_cast<T>(k), 0, 0))), scene_status::ok);
        EXPECT_EQ(g.set_local_bounds(h, cube<T>(0, 0, 0, 1)), scene_status::ok);
        EXPECT_EQ(g.add_child(root, h), scene_status::ok);
        kids.push_back(h);
    }
    const G& cg = g;
    for (std::size_t i = 0; i < kids.size(); ++i) {
        EXPECT_EQ(cg.kind(kids[i]), std::optional<std::uint16_t>(kinds[i]));
        const mesh_ref* p = cg.payload(kids[i]);
        ASSERT_NE(p, nullptr);
        EXPECT_EQ(p->mesh, static_cast<std::uint32_t>(kinds[i]) * 3u);
        EXPECT_EQ(p->material, static_cast<std::uint16_t>(kinds[i] ^ 0x5a5a));
        EXPECT_EQ(p->flags, std::uint8_t{7});
        EXPECT_EQ(p->lod_bias, 0.25f);
    }
    // Visitors see the kinds and payloads.
    std::vector<std::uint16_t> seen_kinds;
    std::vector<std::uint32_t> seen_mesh;
    (void)g.traverse(
        root,
        [&](const V& v) {
            seen_kinds.push_back(v.kind);
            seen_mesh.push_back(v.payload.mesh);
        },
        [](const V&) {});
    EXPECT_EQ(seen_kinds, (std::vector<std::uint16_t>{scene_kind::group, kinds[0], kinds[1], kinds[2], kinds[3]}));
    EXPECT_EQ(seen_mesh, (std::vector<std::uint32_t>{0, kinds[0] * 3u, kinds[1] * 3u, kinds[2] * 3u, kinds[3] * 3u}));
    // The kind changes no behaviour: user-kind nodes with bounds are instances and bounded like
    // geometry, and a node relabelled to any kind keeps its data and its boxes.
    (void)g.update_bounds();
    xf::scene_instances<T> out;
    ASSERT_EQ(g.collect_instances(root, out), scene_status::ok);
    ASSERT_EQ(out.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(out.node(i), kids[i]);
        EXPECT_EQ(out.world_box(i).lo.x, static_cast<T>(kinds[i]) - 1);
    }
    const xf::aabb<T> before = *g.subtree_bounds(root);
    EXPECT_EQ(before.lo.x, static_cast<T>(kinds[0]) - 1);
    EXPECT_EQ(before.hi.x, T(65536));
    for (std::uint16_t k : {scene_kind::geometry, scene_kind::switch_node, scene_kind::group, kinds[3]}) {
        EXPECT_EQ(g.set_kind(kids[0], k), scene_status::ok);
        EXPECT_FALSE(g.needs_bounds_update());
        EXPECT_EQ(cg.kind(kids[0]), std::optional<std::uint16_t>(k));
        EXPECT_EQ(cg.payload(kids[0])->mesh, static_cast<std::uint32_t>(kinds[0]) * 3u);
        xf::scene_instances<T> o2;
        ASSERT_EQ(g.collect_instances(root, o2), scene_status::ok);
        EXPECT_EQ(o2.size(), 4u);
    }
    // A kind given at add_node, and a payload given at add_geometry.
    const handle h = g.add_node(static_cast<std::uint16_t>(scene_kind::first_user + 5), mesh_ref{9, 8, 7, 6.f}).value;
    EXPECT_EQ(cg.kind(h), std::optional<std::uint16_t>(static_cast<std::uint16_t>(scene_kind::first_user + 5)));
    EXPECT_EQ(cg.payload(h)->material, std::uint16_t{8});
    const handle geo = g.add_geometry(cube<T>(0, 0, 0, 1), mesh_ref{1, 2, 3, 4.f}).value;
    EXPECT_EQ(cg.payload(geo)->lod_bias, 4.f);
}

TYPED_TEST(SceneGraph, MoveTransfersTheGraph) {
    using T = TypeParam;
    small_dag<T> t;
    (void)t.s.g.update_bounds();
    const std::vector<handle> hs = handles_of(t.s.m);
    const auto before = snapshot(t.s.g, hs);
    xf::scene_graph<T> moved(std::move(t.s.g));
    EXPECT_TRUE(unchanged(before, snapshot(moved, hs)));
    xf::scene_graph<T> assigned;
    (void)assigned.add_node();
    assigned = std::move(moved);
    EXPECT_TRUE(unchanged(before, snapshot(assigned, hs)));
    // The moved-from graphs can be used again.
    t.s.g = xf::scene_graph<T>();
    const handle n = t.s.g.add_node().value;
    EXPECT_TRUE(t.s.g.contains(n));
    EXPECT_EQ(t.s.g.size(), 1u);
}

// A chain of a million nodes (float; half a million in double, whose 336-byte nodes would take
// the double case past 3 s under ASan: the code walked is the same), each a translation by
// (1, 0, 0), ending in a unit-box geometry: integers below 2^24, so every world and box is exact
// in float and double alike.
TYPED_TEST(SceneGraph, MillionNodeChainNeedsNoRecursion) {
    using T = TypeParam;
    using V = typename xf::scene_graph<T>::visit_type;
    constexpr std::size_t kN = std::is_same_v<T, float> ? 1000000 : 500000;
    xf::scene_graph<T> g;
    std::vector<handle> chain;
    chain.reserve(kN);
    const xf::mat4<T> step = xf::translation(xf::vec3<T>(1, 0, 0));
    for (std::size_t k = 0; k + 1 < kN; ++k) chain.push_back(g.add_transform(step, k).value);
    chain.push_back(g.add_geometry(xf::aabb<T>::from_lo_hi(xf::vec3<T>(0), xf::vec3<T>(1)), kN - 1).value);
    std::size_t bad = 0;
    for (std::size_t k = 0; k + 1 < kN; ++k)
        if (g.add_child(chain[k], chain[k + 1]) != scene_status::ok) ++bad;
    ASSERT_EQ(bad, 0u);
    ASSERT_EQ(g.size(), kN);
    ASSERT_EQ(g.edge_count(), kN - 1);
    // Pre and post, in order, with exact worlds: translation by depth + 1 (the leaf: by kN - 1).
    std::size_t pre_calls = 0, post_calls = 0, max_depth = 0;
    const xf::traverse_result res = g.traverse(
        chain[0],
        [&](const V& v) {
            const std::size_t d = v.depth();
            const T x = static_cast<T>(d + 1 < kN ? d + 1 : kN - 1);
            if (d != pre_calls || v.node != chain[d] || v.payload != d || v.stack.depth() != d + 1 || v.world()[3][0] != x ||
                v.world()[0][0] != T(1) || v.path[0] != chain[0])
                ++bad;
            ++pre_calls;
            max_depth = std::max(max_depth, d);
        },
        [&](const V& v) {
            const std::size_t d = v.depth();
            if (d != kN - 1 - post_calls || v.node != chain[d] || v.stack.depth() != d + 1) ++bad;
            ++post_calls;
        });
    EXPECT_EQ(res.status, scene_status::ok);
    EXPECT_EQ(res.visited, kN);
    EXPECT_EQ(pre_calls, kN);
    EXPECT_EQ(post_calls, kN);
    EXPECT_EQ(max_depth, kN - 1);
    EXPECT_EQ(bad, 0u);
    // Bounds: box(k) = [kN - 2 - k, kN - 1 - k] x [0, 1]^2 for the transforms.
    EXPECT_EQ(g.update_bounds(), kN);
    const xf::aabb<T> unit = xf::aabb<T>::from_lo_hi(xf::vec3<T>(0), xf::vec3<T>(1));
    auto shifted = [&](std::size_t x) {
        return xf::aabb<T>::from_lo_hi(xf::vec3<T>(static_cast<T>(x), 0, 0), xf::vec3<T>(static_cast<T>(x + 1), 1, 1));
    };
    EXPECT_TRUE(same_bits(*g.subtree_bounds(chain[0]), shifted(kN - 2)));
    EXPECT_TRUE(same_bits(*g.subtree_bounds(chain[kN / 2]), shifted(kN - 2 - kN / 2)));
    EXPECT_TRUE(same_bits(*g.subtree_bounds(chain[kN - 1]), unit));
    EXPECT_TRUE(same_bits(*g.world_bounds(chain.data(), 1), shifted(kN - 1)));
    EXPECT_TRUE(same_bits(*g.world_bounds(chain.data(), kN), shifted(kN - 1)));
    EXPECT_TRUE(same_bits(*g.world(chain.data(), kN), xf::translation(xf::vec3<T>(static_cast<T>(kN - 1), 0, 0))));
    // An edit at the leaf makes the whole chain stale.
    EXPECT_EQ(g.set_local_bounds(chain[kN - 1], xf::aabb<T>::from_lo_hi(xf::vec3<T>(0), xf::vec3<T>(2))), scene_status::ok);
    EXPECT_EQ(g.update_bounds(), kN);
    EXPECT_EQ(g.subtree_bounds(chain[0])->hi.x, static_cast<T>(kN));
    // One instance, its path the whole chain.
    xf::scene_instances<T> out;
    ASSERT_EQ(g.collect_instances(chain[0], out), scene_status::ok);
    ASSERT_EQ(out.size(), 1u);
    ASSERT_EQ(out.path_length(0), kN);
    for (std::size_t k = 0; k < kN; ++k)
        if (out.path(0)[k] != chain[k]) ++bad;
    EXPECT_EQ(bad, 0u);
    EXPECT_TRUE(same_bits(out.world_box(0), xf::aabb<T>::from_lo_hi(xf::vec3<T>(static_cast<T>(kN - 1), 0, 0),
                                                                   xf::vec3<T>(static_cast<T>(kN + 1), 2, 2))));
    // A cycle through the whole chain is found and refused.
    EXPECT_EQ(g.add_child(chain[kN - 1], chain[0]), scene_status::cycle);
    EXPECT_EQ(g.edge_count(), kN - 1);
    EXPECT_EQ(g.parent_count(chain[0]), 0u);
    EXPECT_FALSE(g.needs_bounds_update());
    // Removing a node in the middle splits the chain.
    EXPECT_EQ(g.remove_node(chain[kN / 2], xf::scene_remove::detach), scene_status::ok);
    EXPECT_EQ(g.edge_count(), kN - 3);
    EXPECT_EQ(g.update_bounds(), kN / 2);
    EXPECT_TRUE(xf::is_empty(*g.subtree_bounds(chain[0])));
}

TEST(SceneStatus, ToStringNamesEveryStatusDistinctly) {
    const scene_status all[] = {scene_status::ok,
                                scene_status::invalid_handle,
                                scene_status::cycle,
                                scene_status::duplicate_edge,
                                scene_status::not_a_child,
                                scene_status::index_out_of_range,
                                scene_status::still_referenced,
                                scene_status::out_of_memory,
                                scene_status::too_many_nodes};
    std::set<std::string> names;
    for (scene_status s : all) {
        const char* n = xf::to_string(s);
        ASSERT_NE(n, nullptr);
        EXPECT_GT(std::strlen(n), 0u);
        names.insert(n);
    }
    EXPECT_EQ(names.size(), sizeof all / sizeof all[0]);
    EXPECT_STREQ(xf::to_string(scene_status::ok), "ok");
    EXPECT_STREQ(xf::to_string(scene_status::cycle), "cycle");
    static_assert(xf::to_string(scene_status::cycle)[0] == 'c', "to_string is constexpr");
    // scene_result: ok() and bool follow the status.
    constexpr xf::scene_result<handle> refused{handle{}, scene_status::cycle};
    static_assert(!refused.ok() && !static_cast<bool>(refused), "a refused result is false");
    static_assert(handle{}.is_null() && !(handle{0, 1}.is_null()), "the null handle");
}
