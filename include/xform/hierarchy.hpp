// xform: the flat transform hierarchy engines update every frame (the lecture's scene graph,
// slide 40, in its data-oriented form). `hierarchy<Local>` keeps nodes in parallel arrays in
// topological order (every parent before its children), each with a local transform of type
// Local (`trs<T>`, `rigid<T>` or `mat4<T>`), optional local bounds, and its world matrix
//     world(i) = world(parent(i)) * local(i)        (a root's world is its local matrix),
// computed in one forward pass over the arrays: no recursion anywhere, so a chain a million nodes
// deep is as cheap as a million roots.
//
// Handles. `add` returns a `node_handle`: a slot (a small integer that stays the node's for its
// whole life, so callers can index arrays of their own by it) and the slot's generation. A
// handle stays valid across every edit of other nodes (adds, removes, reparenting, reordering)
// until its node is removed; after that it is refused (`invalid_handle`) even when the slot is
// reused. Dense indices (positions in the arrays: `index_of`, `world_matrices()`) change when
// nodes are removed, reparented below a later node, or reordered; handles do not.
//
// Updates. Edits only mark nodes dirty; world matrices and bounds are those of the last
// `update()` (`needs_update()` says whether that is stale). `update()` recomputes the worlds of
// the dirty nodes and their descendants, then the cached subtree bounds of the nodes whose
// subtree changed and of their ancestors. The dirty update runs the same code on the same inputs
// as a full recompute (`update_all`), so the two agree bitwise. `update_worlds()` skips the
// bounds (they are brought up to date by the next `update()`).
//
// Bounds. A node's own world box is `transform_box(world, local_bounds)` (Arvo; an empty local
// box, the default, means "no geometry"); its subtree box is the union of the own boxes of the
// node and all its descendants, cached per node and recomputed only where something below
// changed.
//
// Composition. With TRS or rigid locals, world = parent * to_mat4(local) with the product's
// zero terms (the local's last row) skipped; with mat4 locals it is the full 4x4 product, so
// projective locals are composed exactly as matrices. NaN in a local poisons its subtree's worlds
// and boxes (NaN in, NaN out).
//
// Bad input. Every edit either succeeds or returns an error value (`hierarchy_status`) and
// leaves the hierarchy exactly as it was: a null or removed handle (`invalid_handle`), a parent
// index out of range or a removed parent (`invalid_parent`), an edit that would make a node its
// own ancestor (`cycle`), a world-keeping edit whose local the Local type cannot hold
// (`not_representable`: a TRS cannot hold shear) or under a singular parent (`singular`), memory
// exhausted (`out_of_memory`: storage is malloc'd and failure is returned, never thrown), more
// than max_size() nodes (`too_many_nodes`). Queries with a bad handle return an empty optional
// (or `no_index` / the null handle).
//
// Costs. add O(1) amortized; set_local O(1); update O(n - first dirty index) scanning plus the
// recomputed nodes; remove O(n - index); reparent O(1) when the new parent comes before the node
// in the arrays, else O(n - index(node)) (its subtree moves after the new parent), plus O(depth)
// for the cycle check; world-keeping edits with updates pending compose the paths from the roots
// (the worlds an update would give) and change nothing else.
#ifndef XFORM_HIERARCHY_HPP
#define XFORM_HIERARCHY_HPP

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>

#include "affine.hpp"
#include "bounds.hpp"
#include "detail/pod_array.hpp"
#include "inverse.hpp"
#include "mat.hpp"
#include "rigid.hpp"
#include "trs.hpp"

XFORM_NAMESPACE_BEGIN

/// The index that means "none": the parent index of a root, the dense index of a bad handle.
inline constexpr std::uint32_t no_index = 0xffffffffu;

/// A hierarchy node's handle: a slot (stable for the node's life; index your own per-node data
/// by it) and a generation (so a handle to a removed node is refused even when its slot is reused).
/// Default construction gives the null handle, which names no node (as a parent: "a root").
struct node_handle {
    std::uint32_t slot = no_index;
    std::uint32_t generation = 0;
    /// True for the null handle (default constructed).
    [[nodiscard]] constexpr bool is_null() const noexcept { return slot == no_index; }
    [[nodiscard]] friend constexpr bool operator==(node_handle a, node_handle b) noexcept {
        return a.slot == b.slot && a.generation == b.generation;
    }
    [[nodiscard]] friend constexpr bool operator!=(node_handle a, node_handle b) noexcept { return !(a == b); }
};

/// What an edit did: `ok`, or why it was refused (the hierarchy is then unchanged).
enum class hierarchy_status : std::uint8_t {
    ok,
    invalid_handle,     ///< the node handle is null, was never issued, or its node was removed
    invalid_parent,     ///< the parent handle is not a live node, or a parent index is out of range
    cycle,              ///< the edit would make a node its own ancestor
    not_representable,  ///< a world-keeping edit needs a local the Local type cannot hold (TRS: shear)
    singular,           ///< a world-keeping edit under a parent whose world matrix has no inverse
    out_of_memory,      ///< an allocation failed
    too_many_nodes,     ///< the edit would exceed max_size() nodes
};

/// The status's name ("ok", "invalid_handle", ...).
[[nodiscard]] constexpr const char* to_string(hierarchy_status s) noexcept {
    switch (s) {
    case hierarchy_status::ok: return "ok";
    case hierarchy_status::invalid_handle: return "invalid_handle";
    case hierarchy_status::invalid_parent: return "invalid_parent";
    case hierarchy_status::cycle: return "cycle";
    case hierarchy_status::not_representable: return "not_representable";
    case hierarchy_status::singular: return "singular";
    case hierarchy_status::out_of_memory: return "out_of_memory";
    case hierarchy_status::too_many_nodes: return "too_many_nodes";
    }
    return "unknown";
}

/// A value and the status of the edit that made it; `value` is meaningful only when ok().
template <class V>
struct hierarchy_result {
    V value{};
    hierarchy_status status = hierarchy_status::ok;
    [[nodiscard]] constexpr bool ok() const noexcept { return status == hierarchy_status::ok; }
    [[nodiscard]] constexpr explicit operator bool() const noexcept { return ok(); }
};

/// What `remove` does with the node's descendants.
enum class remove_policy : std::uint8_t {
    subtree,        ///< remove the node and all its descendants
    lift_children,  ///< remove only the node; its children move to its parent keeping their world
                    ///< transforms (new local = removed local * child local)
};

/// What `reparent` keeps.
enum class reparent_policy : std::uint8_t {
    keep_world,  ///< the node's world transform (its local becomes inverse(new parent world) * world)
    keep_local,  ///< the node's local transform (its world moves with the new parent)
};

namespace detail {

template <class L>
struct is_hierarchy_local : std::false_type {};
template <class T>
struct is_hierarchy_local<trs<T>> : std::true_type {};
template <class T>
struct is_hierarchy_local<rigid<T>> : std::true_type {};
template <class T>
struct is_hierarchy_local<mat4<T>> : std::true_type {};

/// parent * [c0 c1 c2 t; 0 0 0 1] for an affine right factor given by its columns: the terms of
/// the last row (zeros and the one) are skipped, so a projective parent composes exactly too.
template <class T>
XFORM_INLINE mat4<T> mul_affine_columns(const mat4<T>& p, const vec3<T>& c0, const vec3<T>& c1, const vec3<T>& c2,
                                        const vec3<T>& t) noexcept {
    return {p[0] * c0.x + p[1] * c0.y + p[2] * c0.z, p[0] * c1.x + p[1] * c1.y + p[2] * c1.z,
            p[0] * c2.x + p[1] * c2.y + p[2] * c2.z, p[0] * t.x + p[1] * t.y + p[2] * t.z + p[3]};
}

template <class T>
XFORM_INLINE mat4<T> world_of(const mat4<T>& parent, const trs<T>& l) noexcept {
    const mat3<T> r = to_mat3(l.rotation);
    return mul_affine_columns(parent, r[0] * l.scale.x, r[1] * l.scale.y, r[2] * l.scale.z, l.translation);
}
template <class T>
XFORM_INLINE mat4<T> world_of(const mat4<T>& parent, const rigid<T>& l) noexcept {
    const mat3<T> r = to_mat3(l.rotation);
    return mul_affine_columns(parent, r[0], r[1], r[2], l.translation);
}
template <class T>
XFORM_INLINE mat4<T> world_of(const mat4<T>& parent, const mat4<T>& l) noexcept {
    return parent * l;
}
template <class T>
XFORM_INLINE mat4<T> root_world(const trs<T>& l) noexcept { return to_mat4(l); }
template <class T>
XFORM_INLINE mat4<T> root_world(const rigid<T>& l) noexcept { return to_mat4(l); }
template <class T>
XFORM_INLINE mat4<T> root_world(const mat4<T>& l) noexcept { return l; }

/// The local that a matrix m (= inverse(new parent world) * world) is, if Local can hold it.
template <class T>
inline bool local_from_matrix(const mat4<T>& m, T tol_eps, trs<T>& out) noexcept {
    const trs_result<T> r = to_trs(m, reflection_policy::negate_z, tol_eps);
    // A zero scale (status singular) is a TRS too when the parts give the matrix back.
    const bool holds = r.exact() || (r.status == decompose_status::singular && !r.sheared &&
                                     approx_equal(to_mat4(r.value), m, tol_eps));
    if (!holds) return false;
    out = r.value;
    return true;
}
template <class T>
inline bool local_from_matrix(const mat4<T>& m, T /*tol_eps*/, rigid<T>& out) noexcept {
    out = to_rigid(m);
    return is_finite(m);
}
template <class T>
inline bool local_from_matrix(const mat4<T>& m, T /*tol_eps*/, mat4<T>& out) noexcept {
    out = m;
    return true;
}

/// a * b as a Local (lifting a child over its removed parent), if Local can hold it.
template <class T>
inline bool compose_locals(const trs<T>& a, const trs<T>& b, T tol_eps, trs<T>& out) noexcept {
    const trs_compose_result<T> r = compose_approx(a, b, tol_eps);
    if (!r.exact) return false;
    out = r.value;
    return true;
}
template <class T>
inline bool compose_locals(const rigid<T>& a, const rigid<T>& b, T /*tol_eps*/, rigid<T>& out) noexcept {
    out = normalize(a * b);
    return true;
}
template <class T>
inline bool compose_locals(const mat4<T>& a, const mat4<T>& b, T /*tol_eps*/, mat4<T>& out) noexcept {
    out = a * b;
    return true;
}

// Scratch capacity the hierarchy's edits reserve (before they change anything) for rebuilding m
// nodes: the gathers use the widest node element (`widest` bytes: a world matrix).
[[nodiscard]] inline bool reserve_rebuild_scratch(std::size_t m, std::size_t widest, pod_array<std::uint32_t>& order,
                                                  pod_array<std::uint32_t>& map, pod_array<unsigned char>& scratch) noexcept {
    return order.try_reserve(m) && map.try_reserve(m) && m <= PTRDIFF_MAX / widest && scratch.try_reserve(m * widest);
}

} // namespace detail

/// The batch kernel: worlds[i] = worlds[parents[i]] * locals[i] (or the local's matrix for a root,
/// parents[i] == no_index) for i in [first, last), in order. Every parent index must be below its
/// child (topological order) and its world already current; the first i whose parent index is
/// not (parents[i] >= i, other than no_index) stops the pass with `invalid_parent`, leaving
/// worlds[i..last) unwritten. Use it to update a range, or arrays of your own.
template <class Local>
[[nodiscard]] inline hierarchy_status compute_world_matrices(const std::uint32_t* parents, const Local* locals,
                                                             mat4<typename Local::value_type>* worlds, std::size_t first,
                                                             std::size_t last) noexcept {
    static_assert(detail::is_hierarchy_local<Local>::value, "xform: Local must be trs<T>, rigid<T> or mat4<T>");
    for (std::size_t i = first; i < last; ++i) {
        const std::uint32_t p = parents[i];
        if (p == no_index) {
            worlds[i] = detail::root_world(locals[i]);
        } else if (p < i) {
            worlds[i] = detail::world_of(worlds[p], locals[i]);
        } else {
            return hierarchy_status::invalid_parent;
        }
    }
    return hierarchy_status::ok;
}

/// A flat transform hierarchy over local transforms of type Local (trs<T>, rigid<T> or mat4<T>,
/// T float or double). See the top of hierarchy.hpp for the model, the update rules and the
/// bad-input contract. Move-only (`copy_from` copies and reports memory exhaustion).
template <class Local>
class hierarchy {
    static_assert(detail::is_hierarchy_local<Local>::value, "xform: Local must be trs<T>, rigid<T> or mat4<T>");

public:
    using local_type = Local;
    using value_type = typename Local::value_type;
    using matrix_type = mat4<value_type>;
    using box_type = aabb<value_type>;
    using vec_type = vec3<value_type>;

    /// The most nodes a hierarchy holds (indices and slots are 32-bit, no_index reserved).
    [[nodiscard]] static constexpr std::size_t max_size() noexcept { return std::size_t{0xfffffffeu}; }

    hierarchy() noexcept = default;
    hierarchy(hierarchy&& o) noexcept { move_from(o); }
    hierarchy& operator=(hierarchy&& o) noexcept {
        if (this != &o) move_from(o);
        return *this;
    }
    hierarchy(const hierarchy&) = delete;
    hierarchy& operator=(const hierarchy&) = delete;
    ~hierarchy() = default;

    /// Makes this a copy of `other` (handles of `other` are valid in the copy); out_of_memory
    /// leaves this unchanged.
    [[nodiscard]] hierarchy_status copy_from(const hierarchy& other) noexcept {
        if (this == &other) return hierarchy_status::ok;
        hierarchy tmp;
        const bool ok = tmp.parent_.try_copy_from(other.parent_) && tmp.local_.try_copy_from(other.local_) &&
                        tmp.world_.try_copy_from(other.world_) && tmp.local_box_.try_copy_from(other.local_box_) &&
                        tmp.box_.try_copy_from(other.box_) && tmp.flags_.try_copy_from(other.flags_) &&
                        tmp.pass_.try_copy_from(other.pass_) && tmp.slot_.try_copy_from(other.slot_) &&
                        tmp.slot_index_.try_copy_from(other.slot_index_) &&
                        tmp.slot_generation_.try_copy_from(other.slot_generation_);
        if (!ok) return hierarchy_status::out_of_memory;
        tmp.free_head_ = other.free_head_;
        tmp.first_dirty_ = other.first_dirty_;
        tmp.first_bounds_dirty_ = other.first_bounds_dirty_;
        tmp.epoch_ = other.epoch_;
        *this = static_cast<hierarchy&&>(tmp);
        return hierarchy_status::ok;
    }

    // ---- size ---------------------------------------------------------------------------------

    /// Number of nodes.
    [[nodiscard]] std::size_t size() const noexcept { return parent_.size(); }
    /// True when there are no nodes.
    [[nodiscard]] bool empty() const noexcept { return parent_.size() == 0; }
    /// Number of slots ever used: every handle's slot is below it (size arrays of your own by it).
    [[nodiscard]] std::size_t slot_count() const noexcept { return slot_index_.size(); }

    /// Room for n nodes without reallocation; out_of_memory / too_many_nodes change nothing
    /// visible (some arrays may have grown).
    [[nodiscard]] hierarchy_status reserve(std::size_t n) noexcept {
        if (n > max_size()) return hierarchy_status::too_many_nodes;
        const bool ok = parent_.try_reserve(n) && local_.try_reserve(n) && world_.try_reserve(n) &&
                        local_box_.try_reserve(n) && box_.try_reserve(n) && flags_.try_reserve(n) &&
                        pass_.try_reserve(n) && slot_.try_reserve(n) && slot_index_.try_reserve(n) &&
                        slot_generation_.try_reserve(n);
        return ok ? hierarchy_status::ok : hierarchy_status::out_of_memory;
    }

    /// Removes every node (all handles become invalid; slots are kept for reuse, so old handles
    /// stay refused). Keeps the memory.
    void clear() noexcept {
        for (std::size_t i = 0; i < slot_.size(); ++i) free_slot(slot_[i]);
        parent_.clear();
        local_.clear();
        world_.clear();
        local_box_.clear();
        box_.clear();
        flags_.clear();
        pass_.clear();
        slot_.clear();
        first_dirty_ = first_bounds_dirty_ = clean;
    }

    // ---- building -----------------------------------------------------------------------------

    /// Adds a node with the given local transform under `parent` (the null handle: a new root), at
    /// the end of the arrays. Refused: a parent that is not a live node (`invalid_parent`),
    /// `out_of_memory`, `too_many_nodes`.
    [[nodiscard]] hierarchy_result<node_handle> add(const Local& local, node_handle parent = node_handle{}) noexcept {
        std::uint32_t p = no_index;
        if (!parent.is_null()) {
            p = index_of(parent);
            if (p == no_index) return {node_handle{}, hierarchy_status::invalid_parent};
        }
        const std::size_t n = size();
        if (n >= max_size() || (free_head_ == no_index && slot_count() >= max_size()))
            return {node_handle{}, hierarchy_status::too_many_nodes};
        if (reserve(n + 1) != hierarchy_status::ok ||
            (free_head_ == no_index &&
             !(slot_index_.try_reserve(slot_count() + 1) && slot_generation_.try_reserve(slot_count() + 1))))
            return {node_handle{}, hierarchy_status::out_of_memory};
        const node_handle h = allocate_slot(static_cast<std::uint32_t>(n));
        push_node(p, local, h.slot);
        return {h, hierarchy_status::ok};
    }

    /// Replaces the contents with `count` nodes given by parent indices into the same arrays (any
    /// order; no_index for a root) and local transforms. The nodes are stored in a topological
    /// order that keeps the given order wherever it already is one (input already parent-first is
    /// stored as given). handles_out, when not null, receives the handle of input node k at k.
    /// Refused, unchanged: a parent index out of range (`invalid_parent`), a node that is its own
    /// ancestor (`cycle`, a parent index equal to the node's own included), `out_of_memory`,
    /// `too_many_nodes`.
    [[nodiscard]] hierarchy_status assign(const std::uint32_t* parents, const Local* locals, std::size_t count,
                                          node_handle* handles_out = nullptr) noexcept {
        if (count > max_size()) return hierarchy_status::too_many_nodes;
        for (std::size_t k = 0; k < count; ++k)
            if (parents[k] != no_index && parents[k] >= count) return hierarchy_status::invalid_parent;
        // Order: for each input node, emit its not-yet-emitted ancestors top down, then it. A walk
        // that meets a node of its own chain has found a cycle.
        detail::pod_array<std::uint32_t> order, chain, position;
        detail::pod_array<std::uint8_t> state;  // 0 new, 1 on the current chain, 2 emitted
        if (!(order.try_reserve(count) && chain.try_reserve(count) && position.try_assign(count, no_index) &&
              state.try_assign(count, std::uint8_t{0})))
            return hierarchy_status::out_of_memory;
        for (std::size_t k = 0; k < count; ++k) {
            std::uint32_t c = static_cast<std::uint32_t>(k);
            while (c != no_index && state[c] == 0) {
                state[c] = 1;
                (void)chain.try_push_back(c);
                c = parents[c];
            }
            if (c != no_index && state[c] == 1) return hierarchy_status::cycle;
            while (chain.size() != 0) {
                const std::uint32_t e = chain[chain.size() - 1];
                chain.pop_back();
                state[e] = 2;
                position[e] = static_cast<std::uint32_t>(order.size());
                (void)order.try_push_back(e);
            }
        }
        // Commit: clear() frees every slot (old handles are refused from here on, also once their
        // slots are reused) and the nodes reuse the memory reserved here.
        const hierarchy_status reserved = reserve(count);
        if (reserved != hierarchy_status::ok) return reserved;
        clear();
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint32_t k = order[i];
            const node_handle h = allocate_slot(static_cast<std::uint32_t>(i));
            push_node(parents[k] == no_index ? no_index : position[parents[k]], locals[k], h.slot);
            if (handles_out) handles_out[k] = h;
        }
        return hierarchy_status::ok;
    }

    // ---- edits --------------------------------------------------------------------------------

    /// Sets the node's local transform and marks it dirty. Refused: `invalid_handle`.
    [[nodiscard]] hierarchy_status set_local(node_handle h, const Local& local) noexcept {
        return set_local_at(index_of(h), local);
    }
    /// As set_local, by dense index (the hot path for animation written in array order).
    /// Refused: an index >= size() (`invalid_handle`).
    [[nodiscard]] hierarchy_status set_local_at(std::size_t index, const Local& local) noexcept {
        if (index >= size()) return hierarchy_status::invalid_handle;
        local_[index] = local;
        mark_dirty(index);
        return hierarchy_status::ok;
    }
    /// Sets the node's local bounds (in its own coordinates; the empty box: no geometry).
    /// Refused: `invalid_handle`.
    [[nodiscard]] hierarchy_status set_local_bounds(node_handle h, const box_type& local_bounds) noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return hierarchy_status::invalid_handle;
        local_box_[i] = local_bounds;
        mark_bounds_dirty(i);
        return hierarchy_status::ok;
    }

    /// Removes the node: with `subtree` its descendants too, with `lift_children` only the node,
    /// its children moving to its parent (or becoming roots) with their world transforms kept
    /// (local = removed local * child local; for TRS refused with `not_representable`, unchanged,
    /// when a product has shear above tol_eps * eps). Handles of removed nodes become invalid.
    /// Refused: `invalid_handle`, `not_representable`, `out_of_memory`.
    [[nodiscard]] hierarchy_status remove(node_handle h, remove_policy policy = remove_policy::subtree,
                                          value_type tol_eps = value_type(64)) noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return hierarchy_status::invalid_handle;
        const std::size_t n = size();
        detail::pod_array<std::uint32_t> order, map;
        detail::pod_array<unsigned char> scratch;
        detail::pod_array<Local> lifted;
        if (!reserve_rebuild(n - i, order, map, scratch)) return hierarchy_status::out_of_memory;
        if (policy == remove_policy::lift_children) {
            std::size_t children = 0;
            for (std::size_t k = i + 1; k < n; ++k) children += parent_[k] == i ? std::size_t{1} : std::size_t{0};
            if (!lifted.try_reserve(children)) return hierarchy_status::out_of_memory;
            for (std::size_t k = i + 1; k < n; ++k) {
                if (parent_[k] != i) continue;
                Local l;
                if (!detail::compose_locals(local_[i], local_[k], tol_eps, l)) return hierarchy_status::not_representable;
                (void)lifted.try_push_back(l);
            }
        }
        // Commit. Mark what goes: the node, and with `subtree` every node whose parent goes.
        flags_[i] |= kMark;
        if (policy == remove_policy::subtree)
            for (std::size_t k = i + 1; k < n; ++k)
                if (parent_[k] != no_index && parent_[k] >= i && (flags_[parent_[k]] & kMark)) flags_[k] |= kMark;
        const std::uint32_t grandparent = parent_[i];
        if (grandparent != no_index) mark_bounds_dirty(grandparent);
        std::size_t next_lifted = 0;
        for (std::size_t k = i + 1; k < n && policy == remove_policy::lift_children; ++k) {
            if (parent_[k] != i) continue;
            parent_[k] = grandparent;
            local_[k] = lifted[next_lifted++];
            mark_dirty(k);
        }
        for (std::size_t k = i; k < n; ++k) {
            if (flags_[k] & kMark) {
                free_slot(slot_[k]);
            } else {
                (void)order.try_push_back(static_cast<std::uint32_t>(k));
            }
        }
        rebuild_range(i, n, order, map, scratch);
        return hierarchy_status::ok;
    }

    /// Moves the node (with its subtree) under `new_parent` (the null handle: makes it a root),
    /// keeping its world transform (`keep_world`: local = inverse(new parent world) * world, the
    /// worlds first brought up to date; for TRS refused with `not_representable` when that has
    /// shear above tol_eps * eps) or its local transform (`keep_local`). When the new parent comes
    /// after the node in the arrays, the node's subtree moves after it (handles stay valid, dense
    /// indices change). Refused, unchanged: `invalid_handle` (the node), `invalid_parent`,
    /// `cycle` (the new parent is the node or one of its descendants), `singular` (keep_world
    /// under a parent whose world has no inverse), `not_representable`, `out_of_memory`.
    [[nodiscard]] hierarchy_status reparent(node_handle h, node_handle new_parent,
                                            reparent_policy policy = reparent_policy::keep_world,
                                            value_type tol_eps = value_type(64)) noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return hierarchy_status::invalid_handle;
        std::uint32_t j = no_index;
        if (!new_parent.is_null()) {
            j = index_of(new_parent);
            if (j == no_index) return hierarchy_status::invalid_parent;
            if (j == i) return hierarchy_status::cycle;
            if (j > i) {  // j is a descendant of i exactly when walking up from j meets i
                std::uint32_t q = j;
                while (q != no_index && q > i) q = parent_[q];
                if (q == i) return hierarchy_status::cycle;
            }
        }
        detail::pod_array<std::uint32_t> order, map;
        detail::pod_array<unsigned char> scratch;
        const std::size_t moved = (j != no_index && j > i) ? std::size_t{j} - i + 1 : 0;
        if (!reserve_rebuild(moved, order, map, scratch)) return hierarchy_status::out_of_memory;
        Local new_local = local_[i];
        if (policy == reparent_policy::keep_world) {
            const std::optional<matrix_type> world_i = current_world(i);
            if (!world_i) return hierarchy_status::out_of_memory;
            if (j != no_index) {
                const std::optional<matrix_type> world_j = current_world(j);
                if (!world_j) return hierarchy_status::out_of_memory;
                const std::optional<matrix_type> inv = try_inverse(*world_j);
                if (!inv) return hierarchy_status::singular;
                if (!detail::local_from_matrix(*inv * *world_i, tol_eps, new_local))
                    return hierarchy_status::not_representable;
            } else if (!detail::local_from_matrix(*world_i, tol_eps, new_local)) {
                return hierarchy_status::not_representable;
            }
        }
        // Commit.
        if (parent_[i] != no_index) mark_bounds_dirty(parent_[i]);
        parent_[i] = j;
        local_[i] = new_local;
        mark_dirty(i);
        if (moved != 0) {
            // Stable partition of [i, j]: the nodes outside i's subtree first, then its subtree
            // (descendants after j stay where they are: their parents still come first).
            flags_[i] |= kMark;
            for (std::size_t k = i + 1; k <= j; ++k)
                if (parent_[k] != no_index && parent_[k] >= i && (flags_[parent_[k]] & kMark)) flags_[k] |= kMark;
            for (std::size_t k = i; k <= j; ++k)
                if (!(flags_[k] & kMark)) (void)order.try_push_back(static_cast<std::uint32_t>(k));
            for (std::size_t k = i; k <= j; ++k)
                if (flags_[k] & kMark) {
                    flags_[k] &= static_cast<std::uint8_t>(~kMark);
                    (void)order.try_push_back(static_cast<std::uint32_t>(k));
                }
            rebuild_range(i, std::size_t{j} + 1, order, map, scratch);
        }
        return hierarchy_status::ok;
    }

    /// Reorders the arrays depth first (pre-order: each node followed by its whole subtree,
    /// children and roots in their current relative order), so every subtree is a contiguous
    /// range. Handles stay valid; world matrices and bounds move with their nodes unchanged.
    /// Refused: `out_of_memory` (unchanged).
    [[nodiscard]] hierarchy_status reorder_depth_first() noexcept {
        const std::size_t n = size();
        detail::pod_array<std::uint32_t> first_child, next_sibling, last_child, order, stack, map;
        detail::pod_array<unsigned char> scratch;
        if (!(first_child.try_assign(n, no_index) && next_sibling.try_assign(n, no_index) &&
              last_child.try_assign(n, no_index) && stack.try_reserve(n) && reserve_rebuild(n, order, map, scratch)))
            return hierarchy_status::out_of_memory;
        std::uint32_t first_root = no_index, last_root = no_index;
        for (std::size_t k = 0; k < n; ++k) {
            const std::uint32_t p = parent_[k];
            std::uint32_t& head = p == no_index ? first_root : first_child[p];
            std::uint32_t& tail = p == no_index ? last_root : last_child[p];
            if (head == no_index) {
                head = static_cast<std::uint32_t>(k);
            } else {
                next_sibling[tail] = static_cast<std::uint32_t>(k);
            }
            tail = static_cast<std::uint32_t>(k);
        }
        // Iterative pre-order: the stack holds the next node to visit at each open level.
        for (std::uint32_t r = first_root; r != no_index; r = next_sibling[r]) {
            (void)stack.try_push_back(r);
            while (stack.size() != 0) {
                const std::uint32_t v = stack[stack.size() - 1];
                stack.pop_back();
                (void)order.try_push_back(v);
                if (next_sibling[v] != no_index && v != r) (void)stack.try_push_back(next_sibling[v]);
                if (first_child[v] != no_index) (void)stack.try_push_back(first_child[v]);
            }
        }
        rebuild_range(0, n, order, map, scratch);
        return hierarchy_status::ok;
    }

    // ---- handles and indices ------------------------------------------------------------------

    /// True when h names a live node.
    [[nodiscard]] bool contains(node_handle h) const noexcept { return index_of(h) != no_index; }
    /// The node's dense index (its position in the arrays), or no_index for a bad handle.
    [[nodiscard]] std::uint32_t index_of(node_handle h) const noexcept {
        if (h.slot >= slot_index_.size() || (h.generation & 1u) == 0 || slot_generation_[h.slot] != h.generation)
            return no_index;
        return slot_index_[h.slot];
    }
    /// The handle of the node at a dense index; the null handle for index >= size().
    [[nodiscard]] node_handle handle_at(std::size_t index) const noexcept {
        if (index >= size()) return node_handle{};
        return {slot_[index], slot_generation_[slot_[index]]};
    }
    /// The node's parent (the null handle for a root or a bad handle).
    [[nodiscard]] node_handle parent(node_handle h) const noexcept {
        const std::uint32_t i = index_of(h);
        return i == no_index || parent_[i] == no_index ? node_handle{} : handle_at(parent_[i]);
    }
    /// The number of ancestors (0 for a root); empty for a bad handle. O(depth).
    [[nodiscard]] std::optional<std::size_t> depth(node_handle h) const noexcept {
        std::uint32_t i = index_of(h);
        if (i == no_index) return std::nullopt;
        std::size_t d = 0;
        for (i = parent_[i]; i != no_index; i = parent_[i]) ++d;
        return d;
    }
    /// True when `ancestor` is `node` or one of its ancestors (false for bad handles). O(depth).
    [[nodiscard]] bool is_ancestor_or_self(node_handle ancestor, node_handle node) const noexcept {
        const std::uint32_t a = index_of(ancestor);
        std::uint32_t i = index_of(node);
        if (a == no_index || i == no_index) return false;
        while (i != no_index && i > a) i = parent_[i];
        return i == a;
    }

    // ---- node state ---------------------------------------------------------------------------

    /// The node's local transform; empty for a bad handle.
    [[nodiscard]] std::optional<Local> local(node_handle h) const noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return std::nullopt;
        return local_[i];
    }
    /// The node's local bounds (empty box: none set); empty optional for a bad handle.
    [[nodiscard]] std::optional<box_type> local_bounds(node_handle h) const noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return std::nullopt;
        return local_box_[i];
    }
    /// The node's world matrix as of the last update; empty for a bad handle.
    [[nodiscard]] std::optional<matrix_type> world(node_handle h) const noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return std::nullopt;
        return world_[i];
    }
    /// The inverse of the world matrix (try_inverse: Gauss-Jordan, affine-aware); empty for a bad
    /// handle or a singular world (a zero scale somewhere on the path).
    [[nodiscard]] std::optional<matrix_type> inverse_world(node_handle h) const noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return std::nullopt;
        return try_inverse(world_[i]);
    }

    /// A point in the node's space taken to world space: transform_point(world, p).
    [[nodiscard]] std::optional<vec_type> local_to_world_point(node_handle h, const vec_type& p) const noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return std::nullopt;
        return transform_point(world_[i], p);
    }
    /// A direction in the node's space taken to world space: transform_vector(world, v).
    [[nodiscard]] std::optional<vec_type> local_to_world_vector(node_handle h, const vec_type& v) const noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return std::nullopt;
        return transform_vector(world_[i], v);
    }
    /// A normal in the node's space taken to world space: the inverse transpose of the world's
    /// linear part times n, not normalized; empty for a bad handle or a singular world.
    [[nodiscard]] std::optional<vec_type> local_to_world_normal(node_handle h, const vec_type& n) const noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return std::nullopt;
        const std::optional<mat3<value_type>> inv = try_inverse(linear_part(world_[i]));
        if (!inv) return std::nullopt;
        return mul_transpose(*inv, n);
    }
    /// A world point taken into the node's space: inverse(world) applied to p; empty for a bad
    /// handle or a singular world.
    [[nodiscard]] std::optional<vec_type> world_to_local_point(node_handle h, const vec_type& p) const noexcept {
        const std::optional<matrix_type> inv = inverse_world(h);
        if (!inv) return std::nullopt;
        return transform_point(*inv, p);
    }
    /// A world direction taken into the node's space; empty for a bad handle or a singular world.
    [[nodiscard]] std::optional<vec_type> world_to_local_vector(node_handle h, const vec_type& v) const noexcept {
        const std::optional<matrix_type> inv = inverse_world(h);
        if (!inv) return std::nullopt;
        return transform_vector(*inv, v);
    }
    /// A world normal taken into the node's space: the transpose of the world's linear part times
    /// n (the inverse transpose of its inverse: no inversion, defined even for a singular world),
    /// not normalized; empty for a bad handle.
    [[nodiscard]] std::optional<vec_type> world_to_local_normal(node_handle h, const vec_type& n) const noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return std::nullopt;
        return mul_transpose(linear_part(world_[i]), n);
    }

    /// The node's own local bounds in world space: transform_box(world, local_bounds), with the
    /// world of the last update and the local bounds as they are now (set_local_bounds shows at
    /// once; a moved node's box moves at the next update); the empty box when it has none, an
    /// empty optional for a bad handle. subtree_bounds, a cached union, changes only at update.
    [[nodiscard]] std::optional<box_type> world_bounds(node_handle h) const noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return std::nullopt;
        return own_box(i);
    }
    /// The union of the world bounds of the node and all its descendants, cached, as of the last
    /// update() (not update_worlds()); empty optional for a bad handle.
    [[nodiscard]] std::optional<box_type> subtree_bounds(node_handle h) const noexcept {
        const std::uint32_t i = index_of(h);
        if (i == no_index) return std::nullopt;
        return box_[i];
    }

    // ---- updates ------------------------------------------------------------------------------

    /// True when an edit since the last update() left world matrices or bounds stale.
    [[nodiscard]] bool needs_update() const noexcept { return first_dirty_ != clean || first_bounds_dirty_ != clean; }

    /// Brings world matrices and subtree bounds up to date, recomputing only the dirty nodes,
    /// their descendants, and the bounds above them. Returns the number of world matrices
    /// recomputed. The result equals update_all() bitwise.
    std::size_t update() noexcept {
        const std::size_t count = update_worlds();
        update_bounds();
        return count;
    }
    /// Brings the world matrices up to date (not the bounds). Returns how many were recomputed.
    std::size_t update_worlds() noexcept {
        if (first_dirty_ == clean) return 0;
        const std::size_t n = size();
        next_epoch();
        const std::uint32_t e = epoch_;
        std::size_t count = 0;
        for (std::size_t i = first_dirty_; i < n; ++i) {
            const std::uint32_t p = parent_[i];
            if ((flags_[i] & kLocalDirty) || (p != no_index && pass_[p] == e)) {
                world_[i] = p == no_index ? detail::root_world(local_[i]) : detail::world_of(world_[p], local_[i]);
                pass_[i] = e;
                flags_[i] = static_cast<std::uint8_t>((flags_[i] & ~kLocalDirty) | kBoundsDirty);
                if (first_bounds_dirty_ == clean || i < first_bounds_dirty_) first_bounds_dirty_ = i;
                ++count;
            }
        }
        first_dirty_ = clean;
        return count;
    }
    /// Marks every node dirty and updates: the full recompute.
    std::size_t update_all() noexcept {
        mark_all_dirty();
        return update();
    }
    /// Marks every node dirty (the next update recomputes everything).
    void mark_all_dirty() noexcept {
        const std::size_t n = size();
        for (std::size_t i = 0; i < n; ++i) flags_[i] |= kLocalDirty;
        if (n != 0) first_dirty_ = 0;
    }

    // ---- arrays (dense order, size() elements each) --------------------------------------------

    /// Parent indices (no_index for roots); every parent index is below its child's.
    [[nodiscard]] const std::uint32_t* parent_indices() const noexcept { return parent_.data(); }
    /// Local transforms.
    [[nodiscard]] const Local* local_transforms() const noexcept { return local_.data(); }
    /// World matrices as of the last update: one contiguous array (upload it as is).
    [[nodiscard]] const matrix_type* world_matrices() const noexcept { return world_.data(); }
    /// Cached subtree bounds as of the last update().
    [[nodiscard]] const box_type* subtree_bounds_array() const noexcept { return box_.data(); }
    /// Slots of the nodes (the stable identities behind handles).
    [[nodiscard]] const std::uint32_t* slots() const noexcept { return slot_.data(); }

private:
    static constexpr std::size_t clean = std::numeric_limits<std::size_t>::max();
    static constexpr std::uint8_t kLocalDirty = 1;   // the local changed: recompute the world
    static constexpr std::uint8_t kBoundsDirty = 2;  // own box or subtree changed: rebuild boxes up to the root
    static constexpr std::uint8_t kStale = 4;        // within update_bounds: the subtree box is being rebuilt
    static constexpr std::uint8_t kMark = 8;         // within an edit: the node is being removed or moved

    // Takes o's state; o is left empty (and usable).
    void move_from(hierarchy& o) noexcept {
        parent_ = static_cast<detail::pod_array<std::uint32_t>&&>(o.parent_);
        local_ = static_cast<detail::pod_array<Local>&&>(o.local_);
        world_ = static_cast<detail::pod_array<matrix_type>&&>(o.world_);
        local_box_ = static_cast<detail::pod_array<box_type>&&>(o.local_box_);
        box_ = static_cast<detail::pod_array<box_type>&&>(o.box_);
        flags_ = static_cast<detail::pod_array<std::uint8_t>&&>(o.flags_);
        pass_ = static_cast<detail::pod_array<std::uint32_t>&&>(o.pass_);
        slot_ = static_cast<detail::pod_array<std::uint32_t>&&>(o.slot_);
        slot_index_ = static_cast<detail::pod_array<std::uint32_t>&&>(o.slot_index_);
        slot_generation_ = static_cast<detail::pod_array<std::uint32_t>&&>(o.slot_generation_);
        free_head_ = o.free_head_;
        epoch_ = o.epoch_;
        first_dirty_ = o.first_dirty_;
        first_bounds_dirty_ = o.first_bounds_dirty_;
        o.free_head_ = no_index;
        o.epoch_ = 0;
        o.first_dirty_ = o.first_bounds_dirty_ = clean;
    }

    // The world matrix of node i as update_worlds would compute it now, without changing
    // anything: the cached one when nothing is dirty, else the product down the path from the
    // root (the same compositions in the same order). Empty when the path scratch cannot be had.
    std::optional<matrix_type> current_world(std::uint32_t i) const noexcept {
        if (first_dirty_ == clean) return world_[i];
        detail::pod_array<std::uint32_t> path;
        std::size_t d = 0;
        for (std::uint32_t q = i; q != no_index; q = parent_[q]) ++d;
        if (!path.try_reserve(d)) return std::nullopt;
        for (std::uint32_t q = i; q != no_index; q = parent_[q]) (void)path.try_push_back(q);
        matrix_type w = detail::root_world(local_[path[d - 1]]);
        for (std::size_t k = d - 1; k-- > 0;) w = detail::world_of(w, local_[path[k]]);
        return w;
    }

    box_type own_box(std::size_t i) const noexcept { return transform_box(world_[i], local_box_[i]); }

    void mark_dirty(std::size_t i) noexcept {
        flags_[i] |= kLocalDirty;
        if (first_dirty_ == clean || i < first_dirty_) first_dirty_ = i;
    }
    void mark_bounds_dirty(std::size_t i) noexcept {
        flags_[i] |= kBoundsDirty;
        if (first_bounds_dirty_ == clean || i < first_bounds_dirty_) first_bounds_dirty_ = i;
    }
    void next_epoch() noexcept {
        if (epoch_ == 0xffffffffu) {
            for (std::size_t i = 0; i < pass_.size(); ++i) pass_[i] = 0;
            epoch_ = 0;
        }
        ++epoch_;
    }

    // The subtree boxes of the nodes with kBoundsDirty and of all their ancestors are rebuilt:
    // forward, each such node and each ancestor not yet marked is reset to its own box (kStale);
    // backward (children come after parents), each node is merged into a stale parent.
    void update_bounds() noexcept {
        if (first_bounds_dirty_ == clean) return;
        const std::size_t n = size();
        std::size_t lowest = n;
        for (std::size_t i = first_bounds_dirty_; i < n; ++i) {
            if (!(flags_[i] & kBoundsDirty)) continue;
            flags_[i] = static_cast<std::uint8_t>((flags_[i] & ~kBoundsDirty) | kStale);
            box_[i] = own_box(i);
            if (i < lowest) lowest = i;
            for (std::uint32_t q = parent_[i]; q != no_index && !(flags_[q] & kStale); q = parent_[q]) {
                flags_[q] |= kStale;
                box_[q] = own_box(q);
                if (q < lowest) lowest = q;
            }
        }
        for (std::size_t i = n; i-- > lowest;) {
            const std::uint32_t p = parent_[i];
            if (p != no_index && (flags_[p] & kStale)) box_[p] = merge(box_[p], box_[i]);
            flags_[i] &= static_cast<std::uint8_t>(~kStale);
        }
        first_bounds_dirty_ = clean;
    }

    node_handle allocate_slot(std::uint32_t index) noexcept {
        std::uint32_t s;
        if (free_head_ != no_index) {
            s = free_head_;
            free_head_ = slot_index_[s];
        } else {
            s = static_cast<std::uint32_t>(slot_index_.size());
            (void)slot_index_.try_push_back(no_index);
            (void)slot_generation_.try_push_back(0);
        }
        slot_index_[s] = index;
        slot_generation_[s] += 1;  // even (free) -> odd (live)
        return {s, slot_generation_[s]};
    }
    void free_slot(std::uint32_t s) noexcept {
        if (slot_generation_[s] == 0xffffffffu) {  // retired: its generations are used up
            slot_generation_[s] = 0;
            slot_index_[s] = no_index;
            return;
        }
        slot_generation_[s] += 1;  // odd (live) -> even (free)
        slot_index_[s] = free_head_;
        free_head_ = s;
    }
    void push_node(std::uint32_t p, const Local& local, std::uint32_t slot) noexcept {
        const std::size_t n = size();
        (void)parent_.try_push_back(p);
        (void)local_.try_push_back(local);
        (void)world_.try_push_back(matrix_type{});
        (void)local_box_.try_push_back(box_type{});
        (void)box_.try_push_back(box_type{});
        (void)flags_.try_push_back(std::uint8_t{0});
        (void)pass_.try_push_back(0u);
        (void)slot_.try_push_back(slot);
        mark_dirty(n);
    }

    static bool reserve_rebuild(std::size_t m, detail::pod_array<std::uint32_t>& order, detail::pod_array<std::uint32_t>& map,
                                detail::pod_array<unsigned char>& scratch) noexcept {
        return detail::reserve_rebuild_scratch(m, sizeof(matrix_type), order, map, scratch);
    }

    // The nodes at [first, old_end) become the nodes order[0..m) (old indices, in their new order)
    // at [first, first + m); when m < old_end - first (a removal) old_end must be size() and the
    // others are dropped. Parent indices, slots and the dirty starts follow. map and scratch come
    // from reserve_rebuild(old_end - first), so nothing here allocates or fails.
    void rebuild_range(std::size_t first, std::size_t old_end, const detail::pod_array<std::uint32_t>& order,
                       detail::pod_array<std::uint32_t>& map, detail::pod_array<unsigned char>& scratch) noexcept {
        const std::size_t n = size();
        const std::size_t m = order.size();
        map.resize_within_capacity(old_end - first);
        for (std::size_t k = 0; k < old_end - first; ++k) map[k] = no_index;
        for (std::size_t k = 0; k < m; ++k) map[order[k] - first] = static_cast<std::uint32_t>(first + k);
        gather(parent_, first, order, scratch);
        gather(local_, first, order, scratch);
        gather(world_, first, order, scratch);
        gather(local_box_, first, order, scratch);
        gather(box_, first, order, scratch);
        gather(flags_, first, order, scratch);
        gather(pass_, first, order, scratch);
        gather(slot_, first, order, scratch);
        const std::size_t new_n = m == old_end - first ? n : first + m;
        resize_all(new_n);
        for (std::size_t k = first; k < new_n; ++k) {
            std::uint32_t& p = parent_[k];
            if (p != no_index && p >= first && p < old_end) p = map[p - first];
            slot_index_[slot_[k]] = static_cast<std::uint32_t>(k);
        }
        if (first_dirty_ != clean && first_dirty_ > first) first_dirty_ = first;
        if (first_bounds_dirty_ != clean && first_bounds_dirty_ > first) first_bounds_dirty_ = first;
        if (first_dirty_ != clean && first_dirty_ >= new_n) first_dirty_ = clean;
        if (first_bounds_dirty_ != clean && first_bounds_dirty_ >= new_n) first_bounds_dirty_ = clean;
    }
    template <class E>
    static void gather(detail::pod_array<E>& a, std::size_t first, const detail::pod_array<std::uint32_t>& order,
                       detail::pod_array<unsigned char>& scratch) noexcept {
        unsigned char* s = scratch.data();
        const std::size_t m = order.size();
        for (std::size_t k = 0; k < m; ++k) std::memcpy(s + k * sizeof(E), &a[order[k]], sizeof(E));
        if (m != 0) std::memcpy(static_cast<void*>(a.data() + first), s, m * sizeof(E));
    }
    void resize_all(std::size_t n) noexcept {
        parent_.resize_within_capacity(n);
        local_.resize_within_capacity(n);
        world_.resize_within_capacity(n);
        local_box_.resize_within_capacity(n);
        box_.resize_within_capacity(n);
        flags_.resize_within_capacity(n);
        pass_.resize_within_capacity(n);
        slot_.resize_within_capacity(n);
    }

    detail::pod_array<std::uint32_t> parent_;
    detail::pod_array<Local> local_;
    detail::pod_array<matrix_type> world_;
    detail::pod_array<box_type> local_box_;
    detail::pod_array<box_type> box_;
    detail::pod_array<std::uint8_t> flags_;
    detail::pod_array<std::uint32_t> pass_;  // epoch of the update pass that last recomputed the world
    detail::pod_array<std::uint32_t> slot_;
    detail::pod_array<std::uint32_t> slot_index_;       // per slot: dense index (live) or next free slot
    detail::pod_array<std::uint32_t> slot_generation_;  // per slot: odd while live, even while free
    std::uint32_t free_head_ = no_index;
    std::uint32_t epoch_ = 0;
    std::size_t first_dirty_ = clean;
    std::size_t first_bounds_dirty_ = clean;
};

template <class T>
using trs_hierarchy = hierarchy<trs<T>>;
template <class T>
using rigid_hierarchy = hierarchy<rigid<T>>;
template <class T>
using matrix_hierarchy = hierarchy<mat4<T>>;

XFORM_NAMESPACE_END

#endif // XFORM_HIERARCHY_HPP
