// xform benchmarks: the scene-graph adapter for xform: one xform::scene_graph<float>, driven
// through its public API (add_node, add_transform, add_geometry, add_child, set_transform,
// traverse, collect_instances, update_bounds). See impl_scene_graph.hpp for the interface.
#ifndef XFORM_BENCH_IMPL_XFORM_SCENE_GRAPH_HPP
#define XFORM_BENCH_IMPL_XFORM_SCENE_GRAPH_HPP

#include <cstring>
#include <vector>

#include <xform/scene_graph.hpp>

#include "../impl_scene_graph.hpp"

namespace bench::impl {

class scene_state {
public:
    using graph_type = xform::scene_graph<float>;
    using matrix_type = xform::mat4<float>;
    using box_type = xform::aabb<float>;
    static constexpr bool has_scene_graph_ops = true;

    static matrix_type to_matrix(const m4& m) noexcept {
        matrix_type r(xform::uninit);
        for (int k = 0; k < 4; ++k) r[k] = {m.c[k][0], m.c[k][1], m.c[k][2], m.c[k][3]};
        return r;
    }

    const char* build(const scene_desc& d) {
        nodes_.clear();
        nodes_.reserve(d.nodes.size());
        for (const scene_node_pod& p : d.nodes) {
            xform::scene_result<xform::scene_node> r;
            if (p.kind == xform::scene_kind::geometry) {
                r = g_.add_geometry(box_type::from_lo_hi({p.lo.x, p.lo.y, p.lo.z}, {p.hi.x, p.hi.y, p.hi.z}));
                if (r && g_.set_transform(r.value, to_matrix(p.local)) != xform::scene_status::ok)
                    return "set_transform refused";
            } else if (p.kind == xform::scene_kind::transform) {
                r = g_.add_transform(to_matrix(p.local));
            } else {
                r = g_.add_node(p.kind);
                if (r && g_.set_transform(r.value, to_matrix(p.local)) != xform::scene_status::ok)
                    return "set_transform refused";
            }
            if (!r) return "add_node refused";
            nodes_.push_back(r.value);
        }
        for (std::size_t e = 0; e < d.edge_parent.size(); ++e)
            if (g_.add_child(nodes_[d.edge_parent[e]], nodes_[d.edge_child[e]]) != xform::scene_status::ok)
                return "add_child refused";
        (void)g_.update_bounds();
        return nullptr;
    }

    /// The traversal with the checksum visitor: every instance's world translation (column 3)
    /// summed in double.
    XFORM_BENCH_INLINE std::size_t traverse() noexcept {
        double acc[4] = {};
        const xform::traverse_result r = g_.traverse(
            nodes_[0],
            [&acc](const graph_type::visit_type& v) {
                const xform::vec4<float>& t = v.world()[3];
                acc[0] += static_cast<double>(t.x);
                acc[1] += static_cast<double>(t.y);
                acc[2] += static_cast<double>(t.z);
                acc[3] += static_cast<double>(t.w);
            },
            [](const graph_type::visit_type&) {});
        std::memcpy(sum_, acc, sizeof acc);
        return r.status == xform::scene_status::ok ? r.visited : 0;
    }
    const double* sum() const noexcept { return sum_; }

    XFORM_BENCH_INLINE std::size_t collect() noexcept {
        return g_.collect_instances(nodes_[0], inst_) == xform::scene_status::ok ? inst_.size() : 0;
    }
    XFORM_BENCH_INLINE std::size_t update_bounds() noexcept { return g_.update_bounds(); }

    bool set_transform(std::size_t k, const matrix_type& m) noexcept {
        return g_.set_transform(nodes_[k], m) == xform::scene_status::ok;
    }
    std::size_t node_count() const noexcept { return nodes_.size(); }

    // The poison is written behind scene_instances' back (it hands its arrays out const): only
    // before a collect, which clears and rewrites them.
    void poison_instances() noexcept {
        if (inst_.size() == 0) return;
        poison(const_cast<matrix_type*>(&inst_.world(0)), inst_.size());
        poison(const_cast<box_type*>(inst_.world_boxes()), inst_.size());
    }
    checksum instances_checksum(std::size_t& count) const {
        checksum c;
        count = inst_.size();
        for (std::size_t i = 0; i < inst_.size(); ++i) {
            c.add(inst_.world(i).data(), 16);
            c.add(inst_.world_box(i).data(), 6);
        }
        return c;
    }
    checksum bounds_checksum() const {
        checksum c;
        for (const xform::scene_node n : nodes_) {
            const box_type b = g_.subtree_bounds(n).value_or(box_type{});
            c.add(b.data(), 6);
        }
        return c;
    }
    /// The cached subtree boxes against a full recompute (every node stale), bitwise.
    const char* verify_bounds() {
        std::vector<box_type> cached;
        cached.reserve(nodes_.size());
        for (const xform::scene_node n : nodes_) cached.push_back(g_.subtree_bounds(n).value_or(box_type{}));
        if (g_.needs_bounds_update()) return "bounds stale after update_bounds";
        g_.mark_all_bounds_stale();
        if (g_.update_bounds() != nodes_.size()) return "full recompute did not recompute every node";
        for (std::size_t k = 0; k < nodes_.size(); ++k) {
            const box_type b = g_.subtree_bounds(nodes_[k]).value_or(box_type{});
            if (std::memcmp(&b, &cached[k], sizeof b) != 0) return "subtree bounds differ from a full recompute";
        }
        return nullptr;
    }

private:
    graph_type g_;
    std::vector<xform::scene_node> nodes_;  // by description index
    xform::scene_instances<float> inst_;
    double sum_[4] = {};
};

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_XFORM_SCENE_GRAPH_HPP
