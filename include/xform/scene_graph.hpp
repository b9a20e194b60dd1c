// xform: the lecture's scene graph (slide 40): a directed acyclic graph of nodes drawn by a pre-
// and post-order traversal that applies a node, draws its children and undoes the node with a
// matrix stack; instancing (one node under several parents) makes it a DAG, not a tree; node
// kinds are the application's; nodes cache what they know of their children (their bounds); and
// the leaves' world boxes go into a bounding-box tree (box_tree.hpp).
//
// Nodes. Every node has a kind (a label for your visitor: scene_kind::group, transform,
// switch_node, geometry, or any value of your own from scene_kind::first_user), a local transform
// (a matrix, or a TRS kept as such; the identity by default: a group), local bounds (the empty
// box by default; geometry sets them), a payload of your own (the Payload template parameter:
// any trivially copyable type, e.g. an index into your data; the kind says how to read it), and an
// ordered list of children, each edge active or not (edges are added active; a switch is a
// node whose edges you choose: `select_child` makes one active, or none, `set_child_active` sets
// one edge). What the graph does depends only on this data, never on the kind, so a switch is
// a group until you select, and new kinds need no subclassing: give them a kind value and a
// payload.
//
// Instances and paths. A node reachable through several parents is drawn once per path: each
// instance is identified by its path from the traversal's root (the nodes root ... node; an
// edge from a parent to the same child twice is refused, so the nodes name the path). The world
// matrix of an instance is base * L(root) * ... * L(node): a node's transform applies to itself
// (its bounds) and its whole subtree.
//
// Traversal (`traverse`). Depth first, children in order, only active edges: pre(visit) when a
// node is entered (after its transform was pushed on the matrix stack: visit.world() is the
// instance's world matrix), post(visit) when it is left, before the pop (the undo). pre returns
// visit_action::proceed, skip_children (post still comes, balanced) or stop (ends at once: no
// more callbacks); post may return stop. Iterative: the stacks are on the heap, so a graph a
// million levels deep does not overflow the call stack.
//
// Bounds. Each node caches its subtree box in its own frame (inside its transform): its local
// bounds merged with transform_box(L(child), box(child)) over its active children (Arvo's box of
// a box at every level: it contains every transformed geometry box, and each level is the tight
// box of the one below). Edits mark the node and all its ancestors (through every parent) stale;
// `update_bounds` recomputes only those, children first. The world box of an instance is
// transform_box(world(path), box(node)). `collect_instances` lists every instance with local
// bounds (its path, world matrix and world box: tight, straight from the local box); build a
// box_tree over their boxes to ask which instances overlap a box.
//
// Bad input. Every edit either succeeds or returns a scene_status and changes nothing: a null,
// never issued or removed handle (`invalid_handle`), an edge that would close a cycle (`cycle`:
// a node under itself or under one of its descendants), the same edge twice (`duplicate_edge`),
// removing an edge that does not exist (`not_a_child`), a child index out of range
// (`index_out_of_range`), removing a node that still has parents without asking to detach it
// (`still_referenced`), memory exhausted (`out_of_memory`), more than max_size() nodes
// (`too_many_nodes`). Removing a node removes its edges to its children (they stay, possibly
// unreachable, until removed themselves). Queries with a bad handle give an empty optional, a
// null pointer or a null handle.
#ifndef XFORM_SCENE_GRAPH_HPP
#define XFORM_SCENE_GRAPH_HPP

#include <cstddef>
#include <cstdint>
#include <optional>
#include <type_traits>

#include "bounds.hpp"
#include "detail/pod_array.hpp"
#include "hierarchy.hpp"
#include "mat.hpp"
#include "matrix_stack.hpp"
#include "trs.hpp"

XFORM_NAMESPACE_BEGIN

/// A scene-graph node's handle: its slot and the slot's generation (a handle to a removed node is
/// refused even when the slot is reused). Default construction gives the null handle.
struct scene_node {
    std::uint32_t slot = no_index;
    std::uint32_t generation = 0;
    /// True for the null handle.
    [[nodiscard]] constexpr bool is_null() const noexcept { return slot == no_index; }
    [[nodiscard]] friend constexpr bool operator==(scene_node a, scene_node b) noexcept {
        return a.slot == b.slot && a.generation == b.generation;
    }
    [[nodiscard]] friend constexpr bool operator!=(scene_node a, scene_node b) noexcept { return !(a == b); }
};

/// Node kinds: labels for visitors. Values from first_user on are the application's.
struct scene_kind {
    static constexpr std::uint16_t group = 0;        ///< children only (identity transform)
    static constexpr std::uint16_t transform = 1;    ///< a local transform for its subtree
    static constexpr std::uint16_t switch_node = 2;  ///< children chosen by select_child
    static constexpr std::uint16_t geometry = 3;     ///< local bounds and a payload to draw
    static constexpr std::uint16_t first_user = 256; ///< the first value for kinds of your own
};

/// What a scene-graph edit did: `ok`, or why it was refused (the graph is then unchanged).
enum class scene_status : std::uint8_t {
    ok,
    invalid_handle,      ///< a node handle is null, was never issued, or its node was removed
    cycle,               ///< the edge would make a node its own descendant
    duplicate_edge,      ///< the parent already has this child
    not_a_child,         ///< no such edge
    index_out_of_range,  ///< a child index >= the node's number of children
    still_referenced,    ///< the node has parents (remove with scene_remove::detach)
    out_of_memory,       ///< an allocation failed
    too_many_nodes,      ///< the edit would exceed max_size() nodes or edges
};

/// The status's name ("ok", "cycle", ...).
[[nodiscard]] constexpr const char* to_string(scene_status s) noexcept {
    switch (s) {
    case scene_status::ok: return "ok";
    case scene_status::invalid_handle: return "invalid_handle";
    case scene_status::cycle: return "cycle";
    case scene_status::duplicate_edge: return "duplicate_edge";
    case scene_status::not_a_child: return "not_a_child";
    case scene_status::index_out_of_range: return "index_out_of_range";
    case scene_status::still_referenced: return "still_referenced";
    case scene_status::out_of_memory: return "out_of_memory";
    case scene_status::too_many_nodes: return "too_many_nodes";
    }
    return "unknown";
}

/// A value and the status of the edit that made it; `value` is meaningful only when ok().
template <class V>
struct scene_result {
    V value{};
    scene_status status = scene_status::ok;
    [[nodiscard]] constexpr bool ok() const noexcept { return status == scene_status::ok; }
    [[nodiscard]] constexpr explicit operator bool() const noexcept { return ok(); }
};

/// What `remove_node` does with a node that still has parents.
enum class scene_remove : std::uint8_t {
    if_unreferenced,  ///< refuse with still_referenced
    detach,           ///< remove the edges from its parents too
};

/// What a pre-order callback asks of the traversal.
enum class visit_action : std::uint8_t {
    proceed,        ///< visit the children
    skip_children,  ///< do not visit the children (post-order still comes)
    stop,           ///< end the traversal now (no more callbacks)
};

/// How a traversal ended.
struct traverse_result {
    scene_status status = scene_status::ok;  ///< invalid_handle (bad root), out_of_memory (stopped midway)
    std::size_t visited = 0;                 ///< pre-order callbacks made
    bool stopped = false;                    ///< a callback returned visit_action::stop
};

/// What a traversal callback sees of the instance being visited.
template <class T, class Payload>
struct scene_visit {
    scene_node node;                   ///< the node
    std::uint16_t kind;                ///< its kind
    const Payload& payload;            ///< its payload
    const aabb<T>& local_bounds;       ///< its local bounds (in its own frame)
    const matrix_stack<T>& stack;      ///< the matrix stack: top() is this instance's world matrix
    const scene_node* path;            ///< the instance's path: path[0] the root ... path[depth()] the node
    std::size_t path_length;           ///< depth() + 1
    /// The instance's world matrix: base * L(root) * ... * L(node).
    [[nodiscard]] const mat4<T>& world() const noexcept { return stack.top(); }
    /// The number of edges from the root (0 at the root).
    [[nodiscard]] std::size_t depth() const noexcept { return path_length - 1; }
};

/// The instances of a traversal that have local bounds, as `collect_instances` lists them: for
/// instance i its path (root ... node), node, world matrix and tight world box.
template <class T>
class scene_instances {
public:
    /// Number of instances.
    [[nodiscard]] std::size_t size() const noexcept { return node_.size(); }
    /// The node of instance i.
    [[nodiscard]] scene_node node(std::size_t i) const noexcept { return node_[i]; }
    /// The path of instance i: path_length(i) handles from the root to the node.
    [[nodiscard]] const scene_node* path(std::size_t i) const noexcept { return path_.data() + offset_[i]; }
    /// The number of nodes on the path of instance i (its depth + 1).
    [[nodiscard]] std::size_t path_length(std::size_t i) const noexcept { return offset_[i + 1] - offset_[i]; }
    /// The world matrix of instance i.
    [[nodiscard]] const mat4<T>& world(std::size_t i) const noexcept { return world_[i]; }
    /// The world box of instance i: transform_box(world(i), local bounds of node(i)).
    [[nodiscard]] const aabb<T>& world_box(std::size_t i) const noexcept { return box_[i]; }
    /// The world boxes of all instances, contiguous (build a box_tree over them).
    [[nodiscard]] const aabb<T>* world_boxes() const noexcept { return box_.data(); }
    /// Forgets the instances (keeps the memory).
    void clear() noexcept {
        node_.clear();
        world_.clear();
        box_.clear();
        path_.clear();
        offset_.clear();
    }

private:
    template <class, class>
    friend class scene_graph;
    detail::pod_array<scene_node> node_;
    detail::pod_array<mat4<T>> world_;
    detail::pod_array<aabb<T>> box_;
    detail::pod_array<scene_node> path_;
    detail::pod_array<std::size_t> offset_;  // size() + 1 entries once filled
};

/// The scene graph over scalar T (float or double) with a payload of type Payload per node. See
/// the top of scene_graph.hpp for the model, traversal, bounds and the bad-input contract.
/// Move-only.
template <class T, class Payload = std::uint64_t>
class scene_graph {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    static_assert(std::is_trivially_copyable_v<Payload> && std::is_default_constructible_v<Payload>,
                  "xform: a scene-graph payload is trivially copyable and default constructible (store an index "
                  "or handle into your own data)");

public:
    using value_type = T;
    using payload_type = Payload;
    using matrix_type = mat4<T>;
    using box_type = aabb<T>;
    using visit_type = scene_visit<T, Payload>;

    /// The most nodes (and the most edges) a graph holds.
    [[nodiscard]] static constexpr std::size_t max_size() noexcept { return std::size_t{0xfffffffeu}; }

    scene_graph() noexcept = default;
    scene_graph(scene_graph&& o) noexcept { move_from(o); }
    scene_graph& operator=(scene_graph&& o) noexcept {
        if (this != &o) move_from(o);
        return *this;
    }
    scene_graph(const scene_graph&) = delete;
    scene_graph& operator=(const scene_graph&) = delete;
    ~scene_graph() = default;

    // ---- nodes --------------------------------------------------------------------------------

    /// Adds a node with no parents and no children: identity transform, no bounds. Refused:
    /// out_of_memory, too_many_nodes.
    [[nodiscard]] scene_result<scene_node> add_node(std::uint16_t kind = scene_kind::group,
                                                    const Payload& payload = Payload{}) noexcept {
        if (live_ >= max_size()) return {scene_node{}, scene_status::too_many_nodes};
        // Keep the scratch stacks as long as the node count, so the edits that walk the graph never allocate.
        if (!(scratch_.try_reserve(live_ + 1) && bounds_stack_.try_reserve(live_ + 1)))
            return {scene_node{}, scene_status::out_of_memory};
        std::uint32_t s;
        if (free_head_ != no_index) {
            s = free_head_;
            free_head_ = nodes_[s].first_child;
        } else {
            if (!(nodes_.try_reserve(nodes_.size() + 1) && generation_.try_reserve(generation_.size() + 1)))
                return {scene_node{}, scene_status::out_of_memory};
            s = static_cast<std::uint32_t>(nodes_.size());
            (void)nodes_.try_push_back(node_record{});
            (void)generation_.try_push_back(0u);
        }
        node_record& r = nodes_[s];
        r = node_record{};
        r.kind = kind;
        r.payload = payload;
        r.flags = kLive | kStale;
        generation_[s] += 1;  // even (free) -> odd (live)
        ++live_;
        ++stale_;
        return {scene_node{s, generation_[s]}, scene_status::ok};
    }
    /// A transform node with local matrix m.
    [[nodiscard]] scene_result<scene_node> add_transform(const matrix_type& m, const Payload& payload = Payload{}) noexcept {
        const scene_result<scene_node> r = add_node(scene_kind::transform, payload);
        if (r) nodes_[r.value.slot].local = m;
        return r;
    }
    /// A transform node with a TRS local (kept: `local_trs` returns it).
    [[nodiscard]] scene_result<scene_node> add_transform(const trs<T>& t, const Payload& payload = Payload{}) noexcept {
        const scene_result<scene_node> r = add_node(scene_kind::transform, payload);
        if (r) set_trs_unchecked(r.value.slot, t);
        return r;
    }
    /// A geometry node with local bounds and a payload.
    [[nodiscard]] scene_result<scene_node> add_geometry(const box_type& local_bounds, const Payload& payload = Payload{}) noexcept {
        const scene_result<scene_node> r = add_node(scene_kind::geometry, payload);
        if (r) nodes_[r.value.slot].local_box = local_bounds;
        return r;
    }
    /// A switch node: a group of kind switch_node. Its children are added active, like any
    /// node's; select_child(n, k) then leaves only child k active (select_child(n, no_index):
    /// none).
    [[nodiscard]] scene_result<scene_node> add_switch(const Payload& payload = Payload{}) noexcept {
        return add_node(scene_kind::switch_node, payload);
    }

    /// Removes the node and its edges to its children (they stay, with one parent fewer). With
    /// parents it is refused (`still_referenced`) unless policy is `detach`, which removes those
    /// edges too (the parents' bounds become stale). Its handle becomes invalid. Refused:
    /// invalid_handle, still_referenced.
    [[nodiscard]] scene_status remove_node(scene_node n, scene_remove policy = scene_remove::if_unreferenced) noexcept {
        const std::uint32_t s = slot_of(n);
        if (s == no_index) return scene_status::invalid_handle;
        if (nodes_[s].parent_count != 0 && policy != scene_remove::detach) return scene_status::still_referenced;
        while (nodes_[s].first_parent != no_index) {
            const std::uint32_t e = nodes_[s].first_parent;
            unlink_edge(e);
        }
        while (nodes_[s].first_child != no_index) unlink_edge(nodes_[s].first_child);
        node_record& r = nodes_[s];
        if (r.flags & kStale) --stale_;
        r.flags = 0;
        --live_;
        if (generation_[s] == 0xffffffffu) {  // retired: its generations are used up
            generation_[s] = 0;
        } else {
            generation_[s] += 1;  // odd -> even
            r.first_child = free_head_;
            free_head_ = s;
        }
        return scene_status::ok;
    }

    /// True when n names a live node.
    [[nodiscard]] bool contains(scene_node n) const noexcept { return slot_of(n) != no_index; }
    /// Number of live nodes.
    [[nodiscard]] std::size_t size() const noexcept { return live_; }
    /// Number of edges.
    [[nodiscard]] std::size_t edge_count() const noexcept { return edge_live_; }

    // ---- edges --------------------------------------------------------------------------------

    /// Appends child to parent's children (active). Refused: invalid_handle (either), cycle
    /// (child is parent or one of parent's ancestors), duplicate_edge, out_of_memory,
    /// too_many_nodes (edges).
    [[nodiscard]] scene_status add_child(scene_node parent, scene_node child) noexcept {
        const std::uint32_t p = slot_of(parent), c = slot_of(child);
        if (p == no_index || c == no_index) return scene_status::invalid_handle;
        if (p == c || reaches(c, p)) return scene_status::cycle;
        for (std::uint32_t e = nodes_[p].first_child; e != no_index; e = edges_[e].next_child)
            if (edges_[e].child == c) return scene_status::duplicate_edge;
        if (edge_live_ >= max_size()) return scene_status::too_many_nodes;
        std::uint32_t e;
        if (edge_free_ != no_index) {
            e = edge_free_;
            edge_free_ = edges_[e].next_child;
        } else {
            if (!edges_.try_push_back(edge_record{})) return scene_status::out_of_memory;
            e = static_cast<std::uint32_t>(edges_.size() - 1);
        }
        edges_[e] = edge_record{p, c, no_index, nodes_[c].first_parent, 1};
        nodes_[c].first_parent = e;
        nodes_[c].parent_count += 1;
        if (nodes_[p].last_child == no_index) {
            nodes_[p].first_child = e;
        } else {
            edges_[nodes_[p].last_child].next_child = e;
        }
        nodes_[p].last_child = e;
        nodes_[p].child_count += 1;
        ++edge_live_;
        mark_stale_up(p);
        return scene_status::ok;
    }
    /// Removes the edge parent -> child. Refused: invalid_handle, not_a_child.
    [[nodiscard]] scene_status remove_child(scene_node parent, scene_node child) noexcept {
        const std::uint32_t p = slot_of(parent), c = slot_of(child);
        if (p == no_index || c == no_index) return scene_status::invalid_handle;
        for (std::uint32_t e = nodes_[p].first_child; e != no_index; e = edges_[e].next_child) {
            if (edges_[e].child == c) {
                unlink_edge(e);
                return scene_status::ok;
            }
        }
        return scene_status::not_a_child;
    }
    /// The number of children (active or not); 0 for a bad handle.
    [[nodiscard]] std::size_t child_count(scene_node n) const noexcept {
        const std::uint32_t s = slot_of(n);
        return s == no_index ? 0 : nodes_[s].child_count;
    }
    /// The number of parents (edges into the node); 0 for a bad handle.
    [[nodiscard]] std::size_t parent_count(scene_node n) const noexcept {
        const std::uint32_t s = slot_of(n);
        return s == no_index ? 0 : nodes_[s].parent_count;
    }
    /// Child number `index` (in order); the null handle for a bad handle or index.
    [[nodiscard]] scene_node child(scene_node n, std::size_t index) const noexcept {
        const std::uint32_t e = edge_at(slot_of(n), index);
        return e == no_index ? scene_node{} : handle_of(edges_[e].child);
    }
    /// Whether child number `index` is active; empty for a bad handle or index.
    [[nodiscard]] std::optional<bool> is_child_active(scene_node n, std::size_t index) const noexcept {
        const std::uint32_t e = edge_at(slot_of(n), index);
        if (e == no_index) return std::nullopt;
        return edges_[e].active != 0;
    }
    /// Activates or deactivates child number `index` (inactive children are neither traversed
    /// nor in the bounds). Refused: invalid_handle, index_out_of_range.
    [[nodiscard]] scene_status set_child_active(scene_node n, std::size_t index, bool active) noexcept {
        const std::uint32_t s = slot_of(n);
        if (s == no_index) return scene_status::invalid_handle;
        const std::uint32_t e = edge_at(s, index);
        if (e == no_index) return scene_status::index_out_of_range;
        edges_[e].active = active ? 1 : 0;
        mark_stale_up(s);
        return scene_status::ok;
    }
    /// The switch: makes child number `index` the only active child (no_index: none active).
    /// Refused: invalid_handle, index_out_of_range (nothing changes).
    [[nodiscard]] scene_status select_child(scene_node n, std::size_t index) noexcept {
        const std::uint32_t s = slot_of(n);
        if (s == no_index) return scene_status::invalid_handle;
        if (index != no_index && index >= nodes_[s].child_count) return scene_status::index_out_of_range;
        std::size_t k = 0;
        for (std::uint32_t e = nodes_[s].first_child; e != no_index; e = edges_[e].next_child, ++k)
            edges_[e].active = k == index ? 1 : 0;
        mark_stale_up(s);
        return scene_status::ok;
    }

    // ---- node data ----------------------------------------------------------------------------

    /// Sets the local matrix (forgetting any TRS). Refused: invalid_handle.
    [[nodiscard]] scene_status set_transform(scene_node n, const matrix_type& m) noexcept {
        const std::uint32_t s = slot_of(n);
        if (s == no_index) return scene_status::invalid_handle;
        nodes_[s].local = m;
        nodes_[s].flags &= static_cast<std::uint8_t>(~kHasTrs);
        transform_changed(s);
        return scene_status::ok;
    }
    /// Sets the local transform from a TRS (kept: local_trs returns it). Refused: invalid_handle.
    [[nodiscard]] scene_status set_transform(scene_node n, const trs<T>& t) noexcept {
        const std::uint32_t s = slot_of(n);
        if (s == no_index) return scene_status::invalid_handle;
        set_trs_unchecked(s, t);
        transform_changed(s);
        return scene_status::ok;
    }
    /// The local matrix; empty for a bad handle.
    [[nodiscard]] std::optional<matrix_type> local_matrix(scene_node n) const noexcept {
        const std::uint32_t s = slot_of(n);
        if (s == no_index) return std::nullopt;
        return nodes_[s].local;
    }
    /// The TRS the local matrix was set from; empty for a bad handle or a matrix-set node.
    [[nodiscard]] std::optional<trs<T>> local_trs(scene_node n) const noexcept {
        const std::uint32_t s = slot_of(n);
        if (s == no_index || !(nodes_[s].flags & kHasTrs)) return std::nullopt;
        return nodes_[s].local_trs;
    }
    /// Sets the local bounds (the empty box: none). Refused: invalid_handle.
    [[nodiscard]] scene_status set_local_bounds(scene_node n, const box_type& b) noexcept {
        const std::uint32_t s = slot_of(n);
        if (s == no_index) return scene_status::invalid_handle;
        nodes_[s].local_box = b;
        mark_stale_up(s);
        return scene_status::ok;
    }
    /// The local bounds; empty for a bad handle.
    [[nodiscard]] std::optional<box_type> local_bounds(scene_node n) const noexcept {
        const std::uint32_t s = slot_of(n);
        if (s == no_index) return std::nullopt;
        return nodes_[s].local_box;
    }
    /// The kind; empty for a bad handle.
    [[nodiscard]] std::optional<std::uint16_t> kind(scene_node n) const noexcept {
        const std::uint32_t s = slot_of(n);
        if (s == no_index) return std::nullopt;
        return nodes_[s].kind;
    }
    /// Sets the kind. Refused: invalid_handle.
    [[nodiscard]] scene_status set_kind(scene_node n, std::uint16_t k) noexcept {
        const std::uint32_t s = slot_of(n);
        if (s == no_index) return scene_status::invalid_handle;
        nodes_[s].kind = k;
        return scene_status::ok;
    }
    /// The payload, writable; null for a bad handle.
    [[nodiscard]] Payload* payload(scene_node n) noexcept {
        const std::uint32_t s = slot_of(n);
        return s == no_index ? nullptr : &nodes_[s].payload;
    }
    [[nodiscard]] const Payload* payload(scene_node n) const noexcept {
        const std::uint32_t s = slot_of(n);
        return s == no_index ? nullptr : &nodes_[s].payload;
    }

    // ---- paths --------------------------------------------------------------------------------

    /// The world matrix of the instance at path[0] ... path[count - 1] (each an edge, active or
    /// not, of the one before): base * L(path[0]) * ... * L(path[count - 1]). Empty for a bad
    /// handle, a missing edge or count == 0.
    [[nodiscard]] std::optional<matrix_type> world(const scene_node* path, std::size_t count,
                                                   const matrix_type& base = matrix_type{}) const noexcept {
        if (count == 0) return std::nullopt;
        matrix_type w = base;
        std::uint32_t prev = no_index;
        for (std::size_t k = 0; k < count; ++k) {
            const std::uint32_t s = slot_of(path[k]);
            if (s == no_index || (prev != no_index && !has_edge(prev, s))) return std::nullopt;
            w = w * nodes_[s].local;
            prev = s;
        }
        return w;
    }
    /// The world box of the instance at the path: transform_box(world(path), subtree_bounds of
    /// its last node), as of the last update_bounds. Empty as for world().
    [[nodiscard]] std::optional<box_type> world_bounds(const scene_node* path, std::size_t count,
                                                       const matrix_type& base = matrix_type{}) const noexcept {
        const std::optional<matrix_type> w = world(path, count, base);
        if (!w) return std::nullopt;
        return transform_box(*w, nodes_[path[count - 1].slot].box);
    }

    // ---- bounds -------------------------------------------------------------------------------

    /// True when an edit since the last update_bounds left cached bounds stale.
    [[nodiscard]] bool needs_bounds_update() const noexcept { return stale_ != 0; }
    /// The node's cached subtree box in its own frame (its local bounds and its active children's
    /// boxes through their transforms), as of the last update_bounds; empty for a bad handle.
    [[nodiscard]] std::optional<box_type> subtree_bounds(scene_node n) const noexcept {
        const std::uint32_t s = slot_of(n);
        if (s == no_index) return std::nullopt;
        return nodes_[s].box;
    }
    /// Recomputes the stale subtree boxes, children first (never recursing). Returns how many.
    std::size_t update_bounds() noexcept {
        std::size_t count = 0;
        for (std::uint32_t s0 = 0; s0 < nodes_.size() && stale_ != 0; ++s0) {
            if ((nodes_[s0].flags & (kLive | kStale)) != (kLive | kStale)) continue;
            // Post-order over the stale part below s0: (node, next child edge) frames.
            bounds_stack_.clear();
            (void)bounds_stack_.try_push_back(frame{s0, nodes_[s0].first_child});
            while (bounds_stack_.size() != 0) {
                frame& f = bounds_stack_[bounds_stack_.size() - 1];
                if (f.edge != no_index) {
                    const edge_record& e = edges_[f.edge];
                    f.edge = e.next_child;
                    if (e.active && (nodes_[e.child].flags & kStale))
                        (void)bounds_stack_.try_push_back(frame{e.child, nodes_[e.child].first_child});
                    continue;
                }
                const std::uint32_t s = f.slot;
                bounds_stack_.pop_back();
                if (!(nodes_[s].flags & kStale)) continue;  // reached twice through instancing
                box_type b = nodes_[s].local_box;
                for (std::uint32_t e = nodes_[s].first_child; e != no_index; e = edges_[e].next_child) {
                    if (!edges_[e].active) continue;
                    const node_record& c = nodes_[edges_[e].child];
                    b = merge(b, transform_box(c.local, c.box));
                }
                nodes_[s].box = b;
                nodes_[s].flags &= static_cast<std::uint8_t>(~kStale);
                --stale_;
                ++count;
            }
        }
        return count;
    }
    /// Marks every node stale (the next update_bounds recomputes all).
    void mark_all_bounds_stale() noexcept {
        for (std::uint32_t s = 0; s < nodes_.size(); ++s) {
            if ((nodes_[s].flags & (kLive | kStale)) == kLive) {
                nodes_[s].flags |= kStale;
                ++stale_;
            }
        }
    }

    // ---- traversal ----------------------------------------------------------------------------

    /// Depth-first traversal from root with the matrix stack: pre(visit) on entering each
    /// instance (returns visit_action, or void for proceed), post(visit) on leaving it (returns
    /// void, or visit_action::stop to end). See the top of the header. Refused: invalid_handle
    /// (bad root: no callbacks); out_of_memory ends the traversal midway (stopped stays false).
    template <class Pre, class Post>
    traverse_result traverse(scene_node root, Pre&& pre, Post&& post, const matrix_type& base = matrix_type{}) const noexcept {
        traverse_result result;
        const std::uint32_t r = slot_of(root);
        if (r == no_index) {
            result.status = scene_status::invalid_handle;
            return result;
        }
        matrix_stack<T> stack;
        stack.reset(base);
        detail::pod_array<frame> frames;
        detail::pod_array<scene_node> path;
        auto enter = [&](std::uint32_t s) XFORM_INLINE_LAMBDA -> int {  // 0 proceed, 1 skip children, 2 stop, 3 oom
            const std::size_t d = stack.depth();  // == frames.size() == path.size()
            if (!(frames.try_push_back(frame{s, nodes_[s].first_child}) && path.try_push_back(handle_of(s)) &&
                  stack.push(nodes_[s].local))) {
                frames.resize_within_capacity(d);
                path.resize_within_capacity(d);
                return 3;
            }
            ++result.visited;
            const visit_type v{path[path.size() - 1], nodes_[s].kind, nodes_[s].payload, nodes_[s].local_box,
                               stack, path.data(), path.size()};
            if constexpr (std::is_void_v<decltype(pre(v))>) {
                pre(v);
                return 0;
            } else {
                const visit_action a = pre(v);
                return a == visit_action::proceed ? 0 : a == visit_action::skip_children ? 1 : 2;
            }
        };
        auto leave = [&]() XFORM_INLINE_LAMBDA -> bool {  // false: stop
            const std::uint32_t s = frames[frames.size() - 1].slot;
            const visit_type v{path[path.size() - 1], nodes_[s].kind, nodes_[s].payload, nodes_[s].local_box,
                               stack, path.data(), path.size()};
            bool go_on = true;
            if constexpr (std::is_void_v<decltype(post(v))>) {
                post(v);
            } else {
                go_on = post(v) != visit_action::stop;
            }
            frames.pop_back();
            path.pop_back();
            (void)stack.pop();
            return go_on;
        };
        int a = enter(r);
        if (a == 3) {
            result.status = scene_status::out_of_memory;
            return result;
        }
        if (a == 2) {
            result.stopped = true;
            return result;
        }
        if (a == 1) frames[0].edge = no_index;
        while (frames.size() != 0) {
            frame& f = frames[frames.size() - 1];
            if (f.edge == no_index) {
                if (!leave()) {
                    result.stopped = true;
                    return result;
                }
                continue;
            }
            const edge_record& e = edges_[f.edge];
            f.edge = e.next_child;
            if (!e.active) continue;
            a = enter(e.child);
            if (a == 3) {
                result.status = scene_status::out_of_memory;
                return result;
            }
            if (a == 2) {
                result.stopped = true;
                return result;
            }
            if (a == 1) frames[frames.size() - 1].edge = no_index;
        }
        return result;
    }
    /// Lists every instance reachable from root (active edges) whose node has non-empty local
    /// bounds: its path, node, world matrix and world box (transform_box of its local bounds).
    /// Replaces out's contents. Refused: invalid_handle, out_of_memory (out then holds a prefix).
    [[nodiscard]] scene_status collect_instances(scene_node root, scene_instances<T>& out,
                                                 const matrix_type& base = matrix_type{}) const noexcept {
        out.clear();
        bool oom = !out.offset_.try_push_back(0);
        const traverse_result r = traverse(
            root,
            [&](const visit_type& v) {
                if (oom) return visit_action::stop;
                if (is_empty(v.local_bounds)) return visit_action::proceed;
                bool ok = out.node_.try_reserve(out.node_.size() + 1) && out.world_.try_reserve(out.world_.size() + 1) &&
                          out.box_.try_reserve(out.box_.size() + 1) &&
                          out.offset_.try_reserve(out.offset_.size() + 1) &&
                          out.path_.try_reserve(out.path_.size() + v.path_length);
                if (!ok) {
                    oom = true;
                    return visit_action::stop;
                }
                (void)out.node_.try_push_back(v.node);
                (void)out.world_.try_push_back(v.world());
                (void)out.box_.try_push_back(transform_box(v.world(), v.local_bounds));
                for (std::size_t k = 0; k < v.path_length; ++k) (void)out.path_.try_push_back(v.path[k]);
                (void)out.offset_.try_push_back(out.path_.size());
                return visit_action::proceed;
            },
            [](const visit_type&) {}, base);
        if (r.status != scene_status::ok) return r.status;
        return oom ? scene_status::out_of_memory : scene_status::ok;
    }

private:
    static constexpr std::uint8_t kLive = 1;
    static constexpr std::uint8_t kStale = 2;   // the cached subtree box must be recomputed
    static constexpr std::uint8_t kHasTrs = 4;  // local_trs holds what local was set from
    static constexpr std::uint8_t kMark = 8;    // within a graph walk: already reached

    struct node_record {
        matrix_type local{};
        trs<T> local_trs{};
        box_type local_box{};
        box_type box{};  // cached subtree box in the node's frame
        Payload payload{};
        std::uint32_t first_child = no_index;  // edge; for a free slot: the next free slot
        std::uint32_t last_child = no_index;
        std::uint32_t first_parent = no_index;  // edge whose child is this node
        std::uint32_t child_count = 0;
        std::uint32_t parent_count = 0;
        std::uint16_t kind = scene_kind::group;
        std::uint8_t flags = 0;
    };
    struct edge_record {
        std::uint32_t parent = no_index;
        std::uint32_t child = no_index;
        std::uint32_t next_child = no_index;   // next edge of the parent's children (free list when free)
        std::uint32_t next_parent = no_index;  // next edge into the same child
        std::uint8_t active = 0;
    };
    struct frame {
        std::uint32_t slot;
        std::uint32_t edge;  // the next child edge to look at
    };

    std::uint32_t slot_of(scene_node n) const noexcept {
        if (n.slot >= nodes_.size() || (n.generation & 1u) == 0 || generation_[n.slot] != n.generation) return no_index;
        return n.slot;
    }
    scene_node handle_of(std::uint32_t s) const noexcept { return {s, generation_[s]}; }
    std::uint32_t edge_at(std::uint32_t s, std::size_t index) const noexcept {
        if (s == no_index) return no_index;
        std::uint32_t e = nodes_[s].first_child;
        for (std::size_t k = 0; k < index && e != no_index; ++k) e = edges_[e].next_child;
        return e;
    }
    bool has_edge(std::uint32_t p, std::uint32_t c) const noexcept {
        for (std::uint32_t e = nodes_[p].first_child; e != no_index; e = edges_[e].next_child)
            if (edges_[e].child == c) return true;
        return false;
    }
    void set_trs_unchecked(std::uint32_t s, const trs<T>& t) noexcept {
        nodes_[s].local = to_mat4(t);
        nodes_[s].local_trs = t;
        nodes_[s].flags |= kHasTrs;
    }
    // A node's transform enters its parents' boxes, not its own.
    void transform_changed(std::uint32_t s) noexcept {
        for (std::uint32_t e = nodes_[s].first_parent; e != no_index; e = edges_[e].next_parent) mark_stale_up(edges_[e].parent);
    }

    // Marks s and every ancestor stale, through all parents. Invariant: a stale node's ancestors
    // are all stale, so the walk stops at stale nodes and each node is pushed at most once
    // (scratch_ has the capacity: add_node keeps it >= the node count).
    void mark_stale_up(std::uint32_t s) noexcept {
        if (nodes_[s].flags & kStale) return;
        scratch_.clear();
        nodes_[s].flags |= kStale;
        ++stale_;
        (void)scratch_.try_push_back(s);
        while (scratch_.size() != 0) {
            const std::uint32_t v = scratch_[scratch_.size() - 1];
            scratch_.pop_back();
            for (std::uint32_t e = nodes_[v].first_parent; e != no_index; e = edges_[e].next_parent) {
                const std::uint32_t p = edges_[e].parent;
                if (nodes_[p].flags & kStale) continue;
                nodes_[p].flags |= kStale;
                ++stale_;
                (void)scratch_.try_push_back(p);
            }
        }
    }
    // True when `to` is reachable from `from` along child edges (active or not). Each node is
    // pushed at most once (kMark), then the marks are cleared.
    bool reaches(std::uint32_t from, std::uint32_t to) noexcept {
        scratch_.clear();
        bool found = false;
        std::size_t marked_end = 0;
        nodes_[from].flags |= kMark;
        (void)scratch_.try_push_back(from);
        // scratch_ is both the work list (from `next` on) and the record of marked nodes.
        for (std::size_t next = 0; next < scratch_.size() && !found; ++next) {
            const std::uint32_t v = scratch_[next];
            for (std::uint32_t e = nodes_[v].first_child; e != no_index; e = edges_[e].next_child) {
                const std::uint32_t c = edges_[e].child;
                if (c == to) {
                    found = true;
                    break;
                }
                if (nodes_[c].flags & kMark) continue;
                nodes_[c].flags |= kMark;
                (void)scratch_.try_push_back(c);
            }
        }
        marked_end = scratch_.size();
        for (std::size_t k = 0; k < marked_end; ++k) nodes_[scratch_[k]].flags &= static_cast<std::uint8_t>(~kMark);
        scratch_.clear();
        return found;
    }
    // Unlinks edge e from its parent's child list and its child's parent list and frees it.
    void unlink_edge(std::uint32_t e) noexcept {
        const edge_record ed = edges_[e];
        node_record& p = nodes_[ed.parent];
        std::uint32_t prev = no_index;
        for (std::uint32_t x = p.first_child; x != e; x = edges_[x].next_child) prev = x;
        if (prev == no_index) {
            p.first_child = ed.next_child;
        } else {
            edges_[prev].next_child = ed.next_child;
        }
        if (p.last_child == e) p.last_child = prev;
        p.child_count -= 1;
        node_record& c = nodes_[ed.child];
        prev = no_index;
        for (std::uint32_t x = c.first_parent; x != e; x = edges_[x].next_parent) prev = x;
        if (prev == no_index) {
            c.first_parent = ed.next_parent;
        } else {
            edges_[prev].next_parent = ed.next_parent;
        }
        c.parent_count -= 1;
        edges_[e] = edge_record{};
        edges_[e].next_child = edge_free_;
        edge_free_ = e;
        --edge_live_;
        mark_stale_up(ed.parent);
    }
    void move_from(scene_graph& o) noexcept {
        nodes_ = static_cast<detail::pod_array<node_record>&&>(o.nodes_);
        generation_ = static_cast<detail::pod_array<std::uint32_t>&&>(o.generation_);
        edges_ = static_cast<detail::pod_array<edge_record>&&>(o.edges_);
        scratch_ = static_cast<detail::pod_array<std::uint32_t>&&>(o.scratch_);
        bounds_stack_ = static_cast<detail::pod_array<frame>&&>(o.bounds_stack_);
        free_head_ = o.free_head_;
        edge_free_ = o.edge_free_;
        live_ = o.live_;
        edge_live_ = o.edge_live_;
        stale_ = o.stale_;
        o.free_head_ = o.edge_free_ = no_index;
        o.live_ = o.edge_live_ = o.stale_ = 0;
    }

    detail::pod_array<node_record> nodes_;       // by slot
    detail::pod_array<std::uint32_t> generation_;  // by slot: odd while live, even while free
    detail::pod_array<edge_record> edges_;
    detail::pod_array<std::uint32_t> scratch_;   // capacity >= live nodes
    detail::pod_array<frame> bounds_stack_;      // capacity >= live nodes
    std::uint32_t free_head_ = no_index;
    std::uint32_t edge_free_ = no_index;
    std::size_t live_ = 0;
    std::size_t edge_live_ = 0;
    std::size_t stale_ = 0;
};

XFORM_NAMESPACE_END

#endif // XFORM_SCENE_GRAPH_HPP
