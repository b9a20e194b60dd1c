// xform benchmarks: the scene-graph adapter for GLM (plain and SIMD): the arrays a GLM user keeps
// for a DAG with instancing (a glm::mat4 local per node, each node's children as a range of one
// child array) and the explicit-stack pre-order loop such a user writes over them, with a
// glm::mat4 stack: world(child) = world(parent) * local(child), the visitor called on every
// instance. GLM has no bounds and no instance lists: only the traversal. See
// impl_scene_graph.hpp for the interface.
#ifndef XFORM_BENCH_IMPL_GLM_SCENE_GRAPH_HPP
#define XFORM_BENCH_IMPL_GLM_SCENE_GRAPH_HPP

#include <cstring>
#include <vector>

#include <glm/glm.hpp>

#include "../impl_scene_graph.hpp"

namespace bench::impl {

class scene_state {
public:
    static constexpr bool has_scene_graph_ops = false;

    const char* build(const scene_desc& d) {
        const std::size_t n = d.nodes.size();
        local_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < 4; ++k)
                for (int r = 0; r < 4; ++r) local_[i][k][r] = d.nodes[i].local.c[k][r];
        // Children in one array, each node's as the range [first_[i], first_[i + 1]), in edge order.
        first_.assign(n + 1, 0u);
        for (const std::uint32_t p : d.edge_parent) ++first_[p + 1];
        for (std::size_t i = 0; i < n; ++i) first_[i + 1] += first_[i];
        child_.resize(d.edge_child.size());
        std::vector<std::uint32_t> fill(first_.begin(), first_.end() - 1);
        for (std::size_t e = 0; e < d.edge_child.size(); ++e) child_[fill[d.edge_parent[e]]++] = d.edge_child[e];
        // A path has at most n nodes (the graph is acyclic): stacks that never grow.
        world_.assign(n, glm::mat4(1.0f));
        frame_.assign(n, frame{0, 0});
        return nullptr;
    }

    /// The traversal with the checksum visitor: every instance's world translation (column 3)
    /// summed in double.
    XFORM_BENCH_INLINE std::size_t traverse() noexcept {
        double acc[4] = {};
        auto visit = [&acc](const glm::mat4& w) {
            const glm::vec4& t = w[3];
            acc[0] += static_cast<double>(t.x);
            acc[1] += static_cast<double>(t.y);
            acc[2] += static_cast<double>(t.z);
            acc[3] += static_cast<double>(t.w);
        };
        const glm::mat4* local = local_.data();
        const std::uint32_t* first = first_.data();
        const std::uint32_t* child = child_.data();
        glm::mat4* world = world_.data();
        frame* f = frame_.data();
        world[0] = local[0];  // the root (base: the identity)
        visit(world[0]);
        f[0] = frame{first[0], first[1]};
        std::size_t visited = 1, depth = 1;
        while (depth != 0) {
            frame& top = f[depth - 1];
            if (top.next == top.end) {
                --depth;
                continue;
            }
            const std::uint32_t c = child[top.next++];
            world[depth] = world[depth - 1] * local[c];
            visit(world[depth]);
            ++visited;
            f[depth] = frame{first[c], first[c + 1]};
            ++depth;
        }
        std::memcpy(sum_, acc, sizeof acc);
        return visited;
    }
    const double* sum() const noexcept { return sum_; }

private:
    struct frame {
        std::uint32_t next, end;  // the next child slot to visit, the end of the node's children
    };
    std::vector<glm::mat4> local_;
    std::vector<std::uint32_t> first_, child_;
    std::vector<glm::mat4> world_;  // the matrix stack
    std::vector<frame> frame_;
    double sum_[4] = {};
};

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_GLM_SCENE_GRAPH_HPP
