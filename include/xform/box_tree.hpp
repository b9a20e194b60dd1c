// xform: a bounding-box tree (a BVH) over a set of axis-aligned boxes, answering which boxes
// overlap a query box: the lecture's "these trees later for bounding box trees" (slide 40). The
// scene graph (scene_graph.hpp) builds one over its instances' world boxes; it works on any
// array of boxes.
//
// Build: top down, each node split at the median of its boxes' centers along the longest axis of
// their centers' extent (so the depth is at most about log2(n) + 1), leaves of up to
// `leaf_size` boxes; iterative, O(n log n). Empty boxes and boxes with NaN are left out: they
// overlap nothing (bounds.hpp's policies). Query: `overlaps` as in bounds.hpp (closed boxes:
// touching counts), an explicit fixed stack (no recursion, no allocation), results in no
// particular order. The tree keeps copies of the boxes: rebuild it after they change.
//
// Memory: build allocates through malloc and returns false (tree unchanged) when it runs out.
#ifndef XFORM_BOX_TREE_HPP
#define XFORM_BOX_TREE_HPP

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "bounds.hpp"
#include "detail/pod_array.hpp"

XFORM_NAMESPACE_BEGIN

/// A bounding-box tree over boxes identified by their position in the array given to build().
template <class T>
class box_tree {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");

public:
    using value_type = T;
    using box_type = aabb<T>;
    /// Most boxes per leaf.
    static constexpr std::uint32_t leaf_size = 4;

    box_tree() noexcept = default;

    /// Builds the tree over boxes[0..count) (ids are positions). False when memory runs out or
    /// count exceeds 2^32 - 2; the tree is then unchanged.
    [[nodiscard]] bool build(const box_type* boxes, std::size_t count) noexcept {
        if (count > std::size_t{0xfffffffeu}) return false;
        detail::pod_array<node> nodes;
        detail::pod_array<std::uint32_t> ids;
        detail::pod_array<box_type> copy;
        if (!ids.try_reserve(count) || !copy.try_reserve(count)) return false;
        for (std::size_t i = 0; i < count; ++i) {
            (void)copy.try_push_back(boxes[i]);
            if (!is_empty(boxes[i]) && !has_nan(boxes[i])) (void)ids.try_push_back(static_cast<std::uint32_t>(i));
        }
        const std::size_t m = ids.size();
        // A binary tree whose leaves hold >= 1 box has at most 2m - 1 nodes.
        if (!nodes.try_reserve(m == 0 ? 1 : 2 * m - 1)) return false;
        if (m != 0) {
            (void)nodes.try_push_back(node{});
            // Explicit stack of (node, begin, end): median splits keep the depth <= log2(m) + 2.
            struct task {
                std::uint32_t n, begin, end;
            };
            task stack[72];
            std::size_t top = 0;
            stack[top++] = {0, 0, static_cast<std::uint32_t>(m)};
            while (top != 0) {
                const task t = stack[--top];
                box_type b;
                box_type centers;
                for (std::uint32_t k = t.begin; k < t.end; ++k) {
                    b = merge(b, copy[ids[k]]);
                    centers = expand(centers, split_key(copy[ids[k]]));
                }
                nodes[t.n].box = b;
                if (t.end - t.begin <= leaf_size) {
                    nodes[t.n].first = t.begin;
                    nodes[t.n].count = t.end - t.begin;
                    continue;
                }
                const vec3<T> extent = centers.hi - centers.lo;
                const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
                const std::uint32_t mid = t.begin + (t.end - t.begin) / 2;
                const box_type* c = copy.data();
                std::nth_element(ids.data() + t.begin, ids.data() + mid, ids.data() + t.end,
                                 [c, axis](std::uint32_t x, std::uint32_t y) noexcept {
                                     return split_key(c[x])[axis] < split_key(c[y])[axis];
                                 });
                const std::uint32_t left = static_cast<std::uint32_t>(nodes.size());
                (void)nodes.try_push_back(node{});
                (void)nodes.try_push_back(node{});
                nodes[t.n].first = left;
                nodes[t.n].count = 0;
                stack[top++] = {left, t.begin, mid};
                stack[top++] = {left + 1, mid, t.end};
            }
        }
        nodes_ = static_cast<detail::pod_array<node>&&>(nodes);
        ids_ = static_cast<detail::pod_array<std::uint32_t>&&>(ids);
        boxes_ = static_cast<detail::pod_array<box_type>&&>(copy);
        return true;
    }

    /// Number of boxes in the tree (those of build's input that are neither empty nor NaN).
    [[nodiscard]] std::size_t size() const noexcept { return ids_.size(); }
    /// Number of tree nodes (internal and leaves).
    [[nodiscard]] std::size_t node_count() const noexcept { return nodes_.size(); }
    /// The box of everything in the tree (empty for an empty tree).
    [[nodiscard]] box_type bounds() const noexcept { return nodes_.size() == 0 ? box_type{} : nodes_[0].box; }

    /// Calls f(id) for every box that overlaps q (closed: touching counts). f returns void, or
    /// bool: false stops the query. An empty or NaN q overlaps nothing. Returns the number of
    /// calls made.
    template <class F>
    std::size_t query(const box_type& q, F&& f) const noexcept {
        std::size_t calls = 0;
        if (nodes_.size() == 0 || !overlaps(q, nodes_[0].box)) return 0;
        std::uint32_t stack[72];
        std::size_t top = 0;
        stack[top++] = 0;
        while (top != 0) {
            const node& n = nodes_[stack[--top]];
            if (n.count != 0) {
                for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
                    if (!overlaps(q, boxes_[ids_[k]])) continue;
                    ++calls;
                    if constexpr (std::is_same_v<decltype(f(ids_[k])), bool>) {
                        if (!f(ids_[k])) return calls;
                    } else {
                        f(ids_[k]);
                    }
                }
                continue;
            }
            if (overlaps(q, nodes_[n.first].box)) stack[top++] = n.first;
            if (overlaps(q, nodes_[n.first + 1].box)) stack[top++] = n.first + 1;
        }
        return calls;
    }
    /// The number of boxes that overlap q.
    [[nodiscard]] std::size_t count_overlaps(const box_type& q) const noexcept {
        return query(q, [](std::uint32_t) {});
    }

private:
    struct node {
        box_type box{};
        std::uint32_t first = 0;  // leaf: first box; internal: left child (right is first + 1)
        std::uint32_t count = 0;  // leaf: number of boxes (>= 1); internal: 0
    };

    // The point a box is sorted by: its center, with the NaN of an infinite extent (inf - inf)
    // taken as 0 so the ordering stays a strict weak order.
    static vec3<T> split_key(const box_type& b) noexcept {
        vec3<T> c = b.lo * T(0.5) + b.hi * T(0.5);
        for (int k = 0; k < 3; ++k)
            if (!(c[k] == c[k])) c[k] = T(0);
        return c;
    }

    detail::pod_array<node> nodes_;
    detail::pod_array<std::uint32_t> ids_;
    detail::pod_array<box_type> boxes_;
};

XFORM_NAMESPACE_END

#endif // XFORM_BOX_TREE_HPP
