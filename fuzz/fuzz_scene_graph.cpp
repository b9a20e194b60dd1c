// Fuzz harness: the scene graph's edits (scene_graph.hpp), over scene_graph<float> and
// scene_graph<double>.
//
// The input is a sequence of edits (add_node / add_transform (matrix or TRS) / add_geometry /
// add_switch, remove_node with either policy, add_child, remove_child, set_child_active,
// select_child, set_transform (matrix or TRS), set_local_bounds, set_kind, update_bounds,
// traverse) on handles drawn from every handle issued plus forged ones. A model of the graph
// (nodes, ordered child edges with their active flags) is kept beside it. Invariants:
//  - after every edit the graph equals the model: contains, size, edge_count, and for each live
//    node its children in order, their active flags, its parent count, local matrix (and TRS),
//    local bounds, kind and payload;
//  - statuses: invalid_handle for a dead or forged handle, cycle for an edge from a node to itself
//    or to one of its ancestors, duplicate_edge, not_a_child, index_out_of_range,
//    still_referenced, exactly where the model predicts them, and ok otherwise;
//  - a refused edit changes nothing: the model is not edited, the graph still equals it, and the
//    cached subtree boxes and needs_bounds_update are bit for bit as before;
//  - after update_bounds: each live node's subtree box is exactly its local bounds merged with
//    transform_box(L(child), box(child)) over its active children (the model's recursion);
//  - traverse from a live root: visits exactly the model's instances (paths along active edges),
//    each world matrix within 8 (depth + 1) eps of the long double product of the locals' norms
//    along the path, and world(path) agrees with the visit's matrix bit for bit; pre and post calls
//    balance.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include <xform/scene_graph.hpp>

#include "fuzz_input.hpp"

namespace {

using fz::L;
using fz::ld;
using xform::scene_node;
using xform::scene_status;

template <class T>
struct model_node {
    scene_node handle;
    bool live = true;
    xform::mat4<T> local;
    bool has_trs = false;
    xform::trs<T> t;
    xform::aabb<T> box = xform::aabb<T>::empty();
    std::uint16_t kind = 0;
    std::uint64_t payload = 0;
    std::vector<std::size_t> children;  // model indices, in order
    std::vector<bool> active;
};

template <class T>
struct harness {
    xform::scene_graph<T> g;
    std::vector<model_node<T>> m;  // one per issued handle

    std::size_t index_of(scene_node h) const {
        for (std::size_t k = 0; k < m.size(); ++k)
            if (m[k].handle == h) return k;
        return m.size();
    }
    bool live(scene_node h) const {
        const std::size_t k = index_of(h);
        return k < m.size() && m[k].live;
    }
    scene_node pick(fz::reader& in) {
        const int k = in.byte() % 16u;
        if (k == 0 || m.empty()) return scene_node{};
        if (k == 1) return scene_node{static_cast<std::uint32_t>(in.range(0, 40)), in.u16()};
        if (k == 2) {
            scene_node x = m[in.index(m.size())].handle;
            x.generation += 1u;
            return x;
        }
        return m[in.index(m.size())].handle;
    }
    // is `a` reachable from `from` through child edges (active or not), `from` included
    bool reaches(std::size_t from, std::size_t a) const {
        std::vector<std::size_t> stack{from};
        std::vector<bool> seen(m.size(), false);
        while (!stack.empty()) {
            const std::size_t u = stack.back();
            stack.pop_back();
            if (u == a) return true;
            if (seen[u]) continue;
            seen[u] = true;
            for (const std::size_t c : m[u].children) stack.push_back(c);
        }
        return false;
    }
    std::size_t parent_count(std::size_t k) const {
        std::size_t n = 0;
        for (const model_node<T>& u : m)
            if (u.live)
                for (const std::size_t c : u.children) n += c == k ? 1u : 0u;
        return n;
    }
    void unlink_all_of(std::size_t k, bool parents) {
        m[k].children.clear();
        m[k].active.clear();
        if (!parents) return;
        for (model_node<T>& u : m) {
            for (std::size_t e = 0; e < u.children.size();) {
                if (u.children[e] == k) {
                    u.children.erase(u.children.begin() + static_cast<std::ptrdiff_t>(e));
                    u.active.erase(u.active.begin() + static_cast<std::ptrdiff_t>(e));
                } else {
                    ++e;
                }
            }
        }
    }

    void check_equal() {
        std::size_t nlive = 0, nedges = 0;
        for (std::size_t k = 0; k < m.size(); ++k) {
            const model_node<T>& u = m[k];
            FZ_CHECK(g.contains(u.handle) == u.live);
            if (!u.live) {
                FZ_CHECK(!g.local_matrix(u.handle).has_value());
                FZ_CHECK(g.child_count(u.handle) == 0);
                continue;
            }
            ++nlive;
            nedges += u.children.size();
            FZ_CHECK(g.child_count(u.handle) == u.children.size());
            for (std::size_t e = 0; e < u.children.size(); ++e) {
                FZ_CHECK(g.child(u.handle, e) == m[u.children[e]].handle);
                FZ_CHECK(g.is_child_active(u.handle, e) == std::optional<bool>(u.active[e]));
            }
            FZ_CHECK(g.child(u.handle, u.children.size()).is_null());
            FZ_CHECK(g.parent_count(u.handle) == parent_count(k));
            FZ_CHECK(fz::same_bits(*g.local_matrix(u.handle), u.local));
            FZ_CHECK(g.local_trs(u.handle).has_value() == u.has_trs);
            if (u.has_trs) FZ_CHECK(fz::same_bits(*g.local_trs(u.handle), u.t));
            FZ_CHECK(fz::same_bits(*g.local_bounds(u.handle), u.box));
            FZ_CHECK(*g.kind(u.handle) == u.kind);
            FZ_CHECK(*g.payload(u.handle) == u.payload);
        }
        FZ_CHECK(g.size() == nlive);
        FZ_CHECK(g.edge_count() == nedges);
    }

    std::vector<unsigned char> cached_boxes() const {
        std::vector<unsigned char> b;
        for (const model_node<T>& u : m) {
            if (!u.live) continue;
            const xform::aabb<T> x = *g.subtree_bounds(u.handle);
            const auto* p = reinterpret_cast<const unsigned char*>(&x);
            b.insert(b.end(), p, p + sizeof x);
        }
        b.push_back(g.needs_bounds_update() ? 1 : 0);
        return b;
    }

    // the model's subtree box, memoized
    xform::aabb<T> model_box(std::size_t k, std::vector<int>& done, std::vector<xform::aabb<T>>& memo) const {
        if (done[k]) return memo[k];
        xform::aabb<T> b = m[k].box;
        for (std::size_t e = 0; e < m[k].children.size(); ++e) {
            if (!m[k].active[e]) continue;
            const std::size_t c = m[k].children[e];
            b = xform::merge(b, xform::transform_box(m[c].local, model_box(c, done, memo)));
        }
        done[k] = 1;
        memo[k] = b;
        return b;
    }
    void check_bounds() {
        g.update_bounds();
        FZ_CHECK(!g.needs_bounds_update());
        std::vector<int> done(m.size(), 0);
        std::vector<xform::aabb<T>> memo(m.size());
        for (std::size_t k = 0; k < m.size(); ++k) {
            if (!m[k].live) continue;
            const xform::aabb<T> want = model_box(k, done, memo);
            const xform::aabb<T> got = *g.subtree_bounds(m[k].handle);
            if (xform::has_nan(want) || xform::has_nan(got)) continue;
            FZ_CHECK(want == got);
        }
    }

    // number of instances below k (active edges), capped
    std::size_t instances(std::size_t k, std::size_t cap) const {
        std::size_t n = 1;
        for (std::size_t e = 0; e < m[k].children.size() && n <= cap; ++e)
            if (m[k].active[e]) n += instances(m[k].children[e], cap);
        return n;
    }

    void check_traverse(std::size_t root) {
        const std::size_t cap = 512;
        const std::size_t expected = instances(root, cap);
        std::size_t pre = 0, post = 0;
        bool ok = true;
        auto on_pre = [&](const typename xform::scene_graph<T>::visit_type& v) {
            ++pre;
            if (pre > cap) return xform::visit_action::stop;
            // the path follows edges, starts at the root, ends at the node
            if (!(v.path[0] == m[root].handle && v.path[v.path_length - 1] == v.node)) ok = false;
            const std::optional<xform::mat4<T>> w = g.world(v.path, v.path_length);
            if (!w || !fz::same_bits(*w, v.world())) ok = false;
            // long double product along the path
            ld ref[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
            ld scale = 1;
            bool nan = false;
            for (std::size_t d = 0; d < v.path_length; ++d) {
                const xform::mat4<T>& a = m[index_of(v.path[d])].local;
                nan = nan || fz::any_nan_m(a);
                ld out[16];
                ld nm = 0;
                for (int r = 0; r < 4; ++r) {
                    ld s = 0;
                    for (int c = 0; c < 4; ++c) s += std::fabs(L(a[c][r]));
                    nm = std::fmax(nm, s);
                }
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r) {
                        ld s = 0;
                        for (int k = 0; k < 4; ++k) s += ref[k * 4 + r] * L(a[c][k]);
                        out[c * 4 + r] = s;
                    }
                std::memcpy(ref, out, sizeof ref);
                scale *= std::fmax(nm, 1.0L);
            }
            if (nan) {
                if (!fz::any_nan_m(v.world())) ok = false;
            } else {
                const ld tol = 8 * L(v.path_length) * fz::eps<T>() * scale;
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r)
                        if (!(std::fabs(L(v.world()[c][r]) - ref[c * 4 + r]) <= tol)) ok = false;
            }
            return xform::visit_action::proceed;
        };
        auto on_post = [&](const typename xform::scene_graph<T>::visit_type&) { ++post; };
        const xform::traverse_result r = g.traverse(m[root].handle, on_pre, on_post);
        FZ_CHECK(r.status == scene_status::ok);
        FZ_CHECK(ok);
        if (expected <= cap) {
            FZ_CHECK(!r.stopped);
            FZ_CHECK(r.visited == expected);
            FZ_CHECK(pre == expected && post == expected);
        }
    }

    xform::mat4<T> any_matrix(fz::reader& in) {
        xform::mat4<T> a;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r) a[c][r] = in.byte() % 3u == 0 ? T(0) : in.uniform<T>(T(-2), T(2));
        if (in.byte() % 32u == 0) a[in.range(0, 3)][in.range(0, 3)] = std::numeric_limits<T>::quiet_NaN();
        return a;
    }
    xform::trs<T> any_trs(fz::reader& in) {
        xform::trs<T> t;
        t.translation = in.vec3_bounded<T>(-6, 6);
        t.rotation = in.unit_quat<T>();
        t.scale = xform::vec3<T>(in.uniform<T>(T(-2), T(2)), in.uniform<T>(T(-2), T(2)), in.uniform<T>(T(-2), T(2)));
        return t;
    }
    xform::aabb<T> any_box(fz::reader& in) {
        if (in.byte() % 4u == 0) return xform::aabb<T>::empty();
        const xform::vec3<T> c = in.vec3_bounded<T>(-6, 6);
        const xform::vec3<T> e = in.vec3_bounded<T>(-6, 3);
        return xform::aabb<T>::from_center_half_size(c, xform::cwise_abs(e));
    }

    void added(const xform::scene_result<scene_node>& r, const model_node<T>& u) {
        FZ_CHECK(r.ok());
        FZ_CHECK(index_of(r.value) == m.size());  // a fresh handle (never issued before)
        model_node<T> v = u;
        v.handle = r.value;
        m.push_back(v);
    }

    void step(fz::reader& in) {
        const int op = in.byte() % 16u;
        const std::vector<unsigned char> boxes_before = cached_boxes();
        scene_status st = scene_status::ok;
        switch (op) {
            case 0:
            case 1: {
                const int kind = in.byte() % 5u;
                const std::uint64_t payload = in.u32();
                model_node<T> u;
                u.payload = payload;
                if (kind == 0) {
                    const std::uint16_t k = static_cast<std::uint16_t>(in.u16() % 300u);
                    u.kind = k;
                    added(g.add_node(k, payload), u);
                } else if (kind == 1) {
                    u.local = any_matrix(in);
                    u.kind = xform::scene_kind::transform;
                    added(g.add_transform(u.local, payload), u);
                } else if (kind == 2) {
                    u.t = any_trs(in);
                    u.has_trs = true;
                    u.local = xform::to_mat4(u.t);
                    u.kind = xform::scene_kind::transform;
                    added(g.add_transform(u.t, payload), u);
                } else if (kind == 3) {
                    u.box = any_box(in);
                    u.kind = xform::scene_kind::geometry;
                    added(g.add_geometry(u.box, payload), u);
                } else {
                    u.kind = xform::scene_kind::switch_node;
                    added(g.add_switch(payload), u);
                }
                break;
            }
            case 2: {  // remove_node
                const scene_node x = pick(in);
                const auto policy = in.boolean() ? xform::scene_remove::detach : xform::scene_remove::if_unreferenced;
                st = g.remove_node(x, policy);
                const std::size_t k = index_of(x);
                if (!live(x)) {
                    FZ_CHECK(st == scene_status::invalid_handle);
                } else if (parent_count(k) != 0 && policy == xform::scene_remove::if_unreferenced) {
                    FZ_CHECK(st == scene_status::still_referenced);
                } else {
                    FZ_CHECK(st == scene_status::ok);
                    unlink_all_of(k, true);
                    m[k].live = false;
                }
                break;
            }
            case 3:
            case 4:
            case 5: {  // add_child
                const scene_node p = pick(in), c = pick(in);
                st = g.add_child(p, c);
                if (!live(p) || !live(c)) {
                    FZ_CHECK(st == scene_status::invalid_handle);
                } else {
                    const std::size_t kp = index_of(p), kc = index_of(c);
                    bool dup = false;
                    for (const std::size_t e : m[kp].children) dup = dup || e == kc;
                    if (reaches(kc, kp)) {
                        FZ_CHECK(st == scene_status::cycle);
                    } else if (dup) {
                        FZ_CHECK(st == scene_status::duplicate_edge);
                    } else {
                        FZ_CHECK(st == scene_status::ok);
                        m[kp].children.push_back(kc);
                        m[kp].active.push_back(true);
                    }
                }
                break;
            }
            case 6: {  // remove_child
                const scene_node p = pick(in);
                scene_node c = pick(in);
                if (live(p) && !m[index_of(p)].children.empty() && in.boolean())
                    c = m[m[index_of(p)].children[in.index(m[index_of(p)].children.size())]].handle;
                st = g.remove_child(p, c);
                if (!live(p) || !live(c)) {
                    FZ_CHECK(st == scene_status::invalid_handle);
                } else {
                    model_node<T>& u = m[index_of(p)];
                    const std::size_t kc = index_of(c);
                    std::size_t e = 0;
                    while (e < u.children.size() && u.children[e] != kc) ++e;
                    if (e == u.children.size()) {
                        FZ_CHECK(st == scene_status::not_a_child);
                    } else {
                        FZ_CHECK(st == scene_status::ok);
                        u.children.erase(u.children.begin() + static_cast<std::ptrdiff_t>(e));
                        u.active.erase(u.active.begin() + static_cast<std::ptrdiff_t>(e));
                    }
                }
                break;
            }
            case 7:
            case 8: {  // set_child_active / select_child
                const scene_node x = pick(in);
                const std::size_t count = live(x) ? m[index_of(x)].children.size() : 0;
                const bool none = op == 8 && in.byte() % 5u == 0;
                const std::size_t i = none ? std::size_t{xform::no_index} : in.index(count + 2);
                const bool a = in.boolean();
                st = op == 7 ? g.set_child_active(x, i, a) : g.select_child(x, i);
                if (!live(x)) {
                    FZ_CHECK(st == scene_status::invalid_handle);
                } else if (!none && i >= count) {
                    FZ_CHECK(st == scene_status::index_out_of_range);
                } else {
                    FZ_CHECK(st == scene_status::ok);
                    model_node<T>& u = m[index_of(x)];
                    if (op == 7) {
                        u.active[i] = a;
                    } else {
                        for (std::size_t e = 0; e < u.active.size(); ++e) u.active[e] = !none && e == i;
                    }
                }
                break;
            }
            case 9:
            case 10: {  // set_transform
                const scene_node x = pick(in);
                const bool with_trs = in.boolean();
                const xform::mat4<T> a = any_matrix(in);
                const xform::trs<T> t = any_trs(in);
                st = with_trs ? g.set_transform(x, t) : g.set_transform(x, a);
                FZ_CHECK((st == scene_status::ok) == live(x));
                if (st == scene_status::ok) {
                    model_node<T>& u = m[index_of(x)];
                    u.has_trs = with_trs;
                    u.t = t;
                    u.local = with_trs ? xform::to_mat4(t) : a;
                }
                break;
            }
            case 11: {  // set_local_bounds
                const scene_node x = pick(in);
                const xform::aabb<T> b = any_box(in);
                st = g.set_local_bounds(x, b);
                FZ_CHECK((st == scene_status::ok) == live(x));
                if (st == scene_status::ok) m[index_of(x)].box = b;
                break;
            }
            case 12: {  // set_kind
                const scene_node x = pick(in);
                const std::uint16_t k = in.u16();
                st = g.set_kind(x, k);
                FZ_CHECK((st == scene_status::ok) == live(x));
                if (st == scene_status::ok) m[index_of(x)].kind = k;
                break;
            }
            case 13:
                check_bounds();
                break;
            default: {
                const scene_node x = pick(in);
                if (live(x)) {
                    check_traverse(index_of(x));
                } else {
                    const xform::traverse_result r = g.traverse(
                        x, [](const auto&) {}, [](const auto&) {});
                    FZ_CHECK(r.status == scene_status::invalid_handle && r.visited == 0);
                }
                break;
            }
        }
        if (st != scene_status::ok) FZ_CHECK(cached_boxes() == boxes_before);
        check_equal();
    }
};

template <class T>
void run(fz::reader& in) {
    harness<T> s;
    for (int k = 0; k < 80 && !in.empty(); ++k) s.step(in);
    s.check_bounds();
}

}  // namespace

FZ_FLOAT_AND_DOUBLE_ENTRY_POINT
