// xform benchmarks: the scene-graph adapters (bench_scene_graph.cpp) and the plain description
// of the graph they are built from. Each adapter is a class `impl::scene_state` holding one graph
// (xform: an xform::scene_graph<float>; GLM: the arrays a GLM user keeps for a DAG, locals as
// glm::mat4 and the child lists in one array, and the explicit-stack loop over them), with:
//
//   build(desc)              nullptr on success, else what failed
//   traverse()               the pre-order traversal from the root; the visitor reads every
//                            instance's world matrix and sums its translation (column 3, in
//                            double) into sum(); returns the instances visited          [timed]
//   sum()                    the 4 sums of the last traverse() (x, y, z, w)
//
// and, in the xform adapter only (GLM has no counterpart; has_scene_graph_ops):
//
//   collect()                collect_instances from the root; returns the instances listed [timed]
//   update_bounds()          update_bounds(); returns the nodes recomputed                 [timed]
//   set_transform(k, m)      set_transform on desc node k
//   poison_instances()       all bits set in the worlds and boxes of the last collect()
//   instances_checksum()     checksum of the last collect()'s worlds and boxes, and its count
//   bounds_checksum()        checksum of every node's cached subtree box
//   verify_bounds()          nullptr when the cached boxes equal a full recompute bitwise
#ifndef XFORM_BENCH_IMPL_SCENE_GRAPH_HPP
#define XFORM_BENCH_IMPL_SCENE_GRAPH_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bench_common.hpp"

namespace bench {

/// A node of the plain description: a kind (0 group, 1 transform, 3 geometry: xform's
/// scene_kind values), a local matrix (float, column-major) and, for geometry, a local box.
struct scene_node_pod {
    std::uint16_t kind;
    m4 local;
    v3 lo, hi;
};
/// The graph: nodes (node 0 the root) and edges parent -> child, in each parent's child order.
struct scene_desc {
    std::vector<scene_node_pod> nodes;
    std::vector<std::uint32_t> edge_parent, edge_child;
};

} // namespace bench

#if defined(XFORM_BENCH_IMPL_XFORM)
#include "impl/xform_scene_graph.hpp"
#else
#include "impl/glm_scene_graph.hpp"
#endif

#endif // XFORM_BENCH_IMPL_SCENE_GRAPH_HPP
