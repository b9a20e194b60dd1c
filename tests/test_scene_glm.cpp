// Conformance: the world matrices of xform/hierarchy.hpp, xform/scene_graph.hpp and
// xform/matrix_stack.hpp against what a GLM user writes for the same structure (GLM 0.9.9.8 has
// no hierarchy, scene graph or matrix stack of its own): the loop
//     world[i] = world[parent[i]] * L(i)
// in glm::mat4 / glm::dmat4, with L(i) = glm::translate(I, t) * glm::mat4_cast(q) * glm::scale(I, s)
// for a TRS local (as in tests/test_trs.cpp), glm::translate(I, t) * glm::mat4_cast(q) for a
// rigid one and the matrix itself for a mat4 local; a recursive glm::mat4 product along each
// path of the scene graph; and a running glm::mat4 product for the matrix stack. World boxes are
// checked against the box of the 8 box corners pushed through GLM's world matrix.
//
// Both sides compute the same products in a different order of rounding (xform composes TRS and
// rigid locals in its own affine kernel; the rigid hierarchy composes quaternions and
// renormalizes), so they agree to within the forward error of a product chain: each of the d
// levels of a path adds a few eps of the world's scale (Higham 3.5, normwise). The tolerance is
// 8 (d + 1) eps of max(1, max |world entry|), elementwise. Measured worst cases (printed as
// [measured], in units of (d + 1) eps of that scale; GCC 12, -O2 -march=x86-64-v3): TRS 1.8 /
// 3.3 (float / double), rigid 2.0 / 2.0, mat4 locals and the scene graph 0 (the same products
// summed in the same order as GLM's), world boxes 1.3 / 3.0 (of 16 allowed). A wrong factor
// or order (W L against L W) is an error of O(1) and fails.
// Locals: rotations uniform, translations in (-1, 1)^3, scales in (0.5, 2)^3 for TRS; trees with
// parent uniform in [0, i) (depth about ln n, at most ~20 here). Seeds: xt::rng streams 2101..2105
// (XFORM_TEST_SEED, printed).
#include <xform/hierarchy.hpp>
#include <xform/glm.hpp>
#include <xform/matrix_stack.hpp>
#include <xform/scene_graph.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "xform_test.hpp"

namespace xf = xform;

namespace {

using xt::ld;

template <class T>
using gmat4 = glm::mat<4, 4, T, glm::defaultp>;

template <class T>
xf::quat<T> uquat(xt::rng& r) {
    return xf::normalize(xt::from_ld<T>(r.unit_quat()));
}

template <class T>
void make_local(xt::rng& r, xf::trs<T>& out) {
    out.translation = xt::uniform_vec3<T>(r, -1, 1);
    out.rotation = uquat<T>(r);
    out.scale = xt::uniform_vec3<T>(r, 0.5L, 2);
}
template <class T>
void make_local(xt::rng& r, xf::rigid<T>& out) {
    out.translation = xt::uniform_vec3<T>(r, -1, 1);
    out.rotation = uquat<T>(r);
}
template <class T>
void make_local(xt::rng& r, xf::mat4<T>& out) {
    xf::trs<T> a;
    make_local(r, a);
    out = xf::to_mat4(a);
}

template <class T>
gmat4<T> glm_local(const xf::trs<T>& a) {
    const gmat4<T> i(T(1));
    return glm::scale(glm::translate(i, xf::to_glm(a.translation)) * glm::mat4_cast(xf::to_glm(a.rotation)), xf::to_glm(a.scale));
}
template <class T>
gmat4<T> glm_local(const xf::rigid<T>& a) {
    return glm::translate(gmat4<T>(T(1)), xf::to_glm(a.translation)) * glm::mat4_cast(xf::to_glm(a.rotation));
}
template <class T>
gmat4<T> glm_local(const xf::mat4<T>& a) {
    return xf::to_glm(a);
}

/// Largest elementwise |x - g| over the 16 entries, in units of eps of max(1, max |g|).
template <class T>
ld diff_eps(const xf::mat4<T>& x, const gmat4<T>& g) {
    ld d = 0, s = 1;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) {
            d = xt::max_nan(d, std::fabs(static_cast<ld>(x[c][k]) - static_cast<ld>(g[c][k])));
            s = xt::max_nan(s, std::fabs(static_cast<ld>(g[c][k])));
        }
    return d / (s * static_cast<ld>(std::numeric_limits<T>::epsilon()));
}

template <class T>
struct worst_case {
    ld value = 0;  // in units of (d + 1) eps of the scale
    void add(ld e_eps, std::size_t depth) { value = xt::max_nan(value, e_eps / static_cast<ld>(depth + 1)); }
};

template <class T>
class SceneGlm : public ::testing::Test {};
TYPED_TEST_SUITE(SceneGlm, xt::Scalars, xt::ScalarNames);

template <class Local>
void check_hierarchy_against_glm_loop(std::uint64_t stream, const char* what) {
    using T = typename Local::value_type;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(stream);
    const std::size_t n = 3000;
    std::vector<std::uint32_t> parents(n);
    std::vector<Local> locals(n);
    for (std::size_t i = 0; i < n; ++i) {
        parents[i] = i == 0 ? xf::no_index : static_cast<std::uint32_t>(std::min<ld>(r.uniform(0, static_cast<ld>(i)), static_cast<ld>(i - 1)));
        make_local(r, locals[i]);
    }
    xf::hierarchy<Local> h;
    ASSERT_EQ(h.assign(parents.data(), locals.data(), n, nullptr), xf::hierarchy_status::ok);
    h.update_all();
    ASSERT_EQ(h.size(), n);

    // The GLM user's loop over the same arrays (assign keeps a parent-first input in place).
    std::vector<gmat4<T>> g(n);
    std::vector<std::size_t> depth(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t p = parents[i];
        g[i] = p == xf::no_index ? glm_local(locals[i]) : g[p] * glm_local(locals[i]);
        depth[i] = p == xf::no_index ? 0 : depth[p] + 1;
    }
    const std::uint32_t* hp = h.parent_indices();
    worst_case<T> worst;
    std::size_t deepest = 0;
    for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(hp[i], parents[i]) << "node " << i;
        const ld e = diff_eps(h.world_matrices()[i], g[i]);
        EXPECT_LE(e, 8.0L * static_cast<ld>(depth[i] + 1)) << what << " node " << i << " depth " << depth[i];
        worst.add(e, depth[i]);
        deepest = std::max(deepest, depth[i]);
    }
    std::printf("[measured] hierarchy<%s<%s>> vs the GLM loop: %zu nodes, depth <= %zu, worst %.3Lf (d + 1) eps\n", what,
                xt::type_name<T>(), n, deepest, worst.value);
}

// hierarchy<Local>::update_all (world_matrices) equals the GLM loop over the same parent array.
TYPED_TEST(SceneGlm, HierarchyWorldsEqualTheGlmLoop) {
    using T = TypeParam;
    check_hierarchy_against_glm_loop<xf::trs<T>>(2101, "trs");
    check_hierarchy_against_glm_loop<xf::rigid<T>>(2102, "rigid");
    check_hierarchy_against_glm_loop<xf::mat4<T>>(2103, "mat4");
}

// The hierarchy's world box of a node (transform_box by Arvo's method) against the box of the 8
// corners of its local box pushed through GLM's world matrix: equal within the rounding of the
// corner sums (16 eps of the box's magnitude, plus the world's own difference).
TYPED_TEST(SceneGlm, HierarchyWorldBoundsEqualTheGlmCornerBox) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(2104);
    const std::size_t n = 500;
    xf::hierarchy<xf::trs<T>> h;
    std::vector<xf::node_handle> handles;
    std::vector<gmat4<T>> g;
    std::vector<xf::aabb<T>> boxes;
    ld worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
        xf::trs<T> a;
        make_local(r, a);
        const std::size_t p = i == 0 ? 0 : std::min<std::size_t>(static_cast<std::size_t>(r.uniform(0, static_cast<ld>(i))), i - 1);
        const auto added = h.add(a, i == 0 ? xf::node_handle{} : handles[p]);
        ASSERT_TRUE(added.ok());
        handles.push_back(added.value);
        g.push_back(i == 0 ? glm_local(a) : g[p] * glm_local(a));
        const xf::vec3<T> c = xt::uniform_vec3<T>(r, -0.5L, 0.5L);
        const xf::vec3<T> hs = xt::uniform_vec3<T>(r, 0.01L, 0.5L);
        boxes.push_back(xf::aabb<T>::from_center_half_size(c, hs));
        ASSERT_EQ(h.set_local_bounds(added.value, boxes.back()), xf::hierarchy_status::ok);
    }
    h.update();
    for (std::size_t i = 0; i < n; ++i) {
        const auto wb = h.world_bounds(handles[i]);
        ASSERT_TRUE(wb.has_value());
        ld lo[3], hi[3];
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::numeric_limits<ld>::infinity();
            hi[k] = -std::numeric_limits<ld>::infinity();
        }
        ld mag = 1;
        for (int corner = 0; corner < 8; ++corner) {
            const xf::vec3<T> pc((corner & 1) ? boxes[i].hi.x : boxes[i].lo.x, (corner & 2) ? boxes[i].hi.y : boxes[i].lo.y,
                                 (corner & 4) ? boxes[i].hi.z : boxes[i].lo.z);
            const glm::vec<4, T, glm::defaultp> q = g[i] * glm::vec<4, T, glm::defaultp>(pc.x, pc.y, pc.z, T(1));
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], static_cast<ld>(q[k]));
                hi[k] = std::max(hi[k], static_cast<ld>(q[k]));
                mag = std::max(mag, std::fabs(static_cast<ld>(q[k])));
            }
        }
        const ld e = static_cast<ld>(std::numeric_limits<T>::epsilon()) * mag;
        const xt::lvec3 wlo = xt::to_ld(wb->lo), whi = xt::to_ld(wb->hi);
        const ld got_lo[3] = {wlo.x, wlo.y, wlo.z}, got_hi[3] = {whi.x, whi.y, whi.z};
        const ld depth = static_cast<ld>(h.depth(handles[i]).value_or(0));
        for (int k = 0; k < 3; ++k) {
            const ld d = std::max(std::fabs(got_lo[k] - lo[k]), std::fabs(got_hi[k] - hi[k])) / e;
            EXPECT_LE(d, 16.0L * (depth + 1)) << "node " << i << " axis " << k;
            worst = xt::max_nan(worst, d / (depth + 1));
        }
    }
    std::printf("[measured] hierarchy<trs<%s>>::world_bounds vs GLM corner boxes: worst %.3Lf (d + 1) eps\n", xt::type_name<T>(),
                worst);
}

// The scene graph's world matrix at every visited path (traverse: the stack's top) and
// world(path) equal a GLM product along the path; instancing gives one product per path.
TYPED_TEST(SceneGlm, SceneTraversalWorldsEqualGlmPathProducts) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(2105);
    xf::scene_graph<T> sg;
    // A layered DAG: 6 layers of 4 transform nodes; each node of a layer is a child of 2 nodes of
    // the layer above (so 2^5 = 32 paths reach each bottom node), a geometry leaf under each
    // bottom node.
    std::vector<std::vector<xf::scene_node>> layers(6);
    const auto root = sg.add_node();
    ASSERT_TRUE(root.ok());
    for (std::size_t l = 0; l < layers.size(); ++l) {
        for (int k = 0; k < 4; ++k) {
            xf::trs<T> a;
            make_local(r, a);
            const auto t = sg.add_transform(a);
            ASSERT_TRUE(t.ok());
            layers[l].push_back(t.value);
            if (l == 0) {
                ASSERT_EQ(sg.add_child(root.value, t.value), xf::scene_status::ok);
            } else {
                ASSERT_EQ(sg.add_child(layers[l - 1][static_cast<std::size_t>(k)], t.value), xf::scene_status::ok);
                ASSERT_EQ(sg.add_child(layers[l - 1][static_cast<std::size_t>((k + 1) % 4)], t.value), xf::scene_status::ok);
            }
        }
    }
    for (const xf::scene_node b : layers.back()) {
        const auto geo = sg.add_geometry(xf::aabb<T>::from_center_half_size(xf::vec3<T>(T(0)), xf::vec3<T>(T(0.25))));
        ASSERT_TRUE(geo.ok());
        ASSERT_EQ(sg.add_child(b, geo.value), xf::scene_status::ok);
    }
    std::size_t visits = 0, geometry_visits = 0;
    ld worst = 0;
    const auto result = sg.traverse(
        root.value,
        [&](const auto& v) {
            ++visits;
            gmat4<T> g(T(1));
            for (std::size_t k = 0; k < v.path_length; ++k) g = g * xf::to_glm(*sg.local_matrix(v.path[k]));
            const ld e = diff_eps(v.world(), g);
            EXPECT_LE(e, 8.0L * static_cast<ld>(v.path_length)) << "depth " << v.depth();
            worst = xt::max_nan(worst, e / static_cast<ld>(v.path_length));
            const auto w = sg.world(v.path, v.path_length);
            EXPECT_TRUE(w.has_value());
            if (w) {
                EXPECT_LE(diff_eps(*w, g), 8.0L * static_cast<ld>(v.path_length));
            }
            if (v.kind == xf::scene_kind::geometry) ++geometry_visits;
        },
        [](const auto&) {});
    ASSERT_EQ(result.status, xf::scene_status::ok);
    // 1 root + 4 + 8 + 16 + 32 + 64 + 128 transform instances + 128 geometry instances.
    EXPECT_EQ(visits, std::size_t{1 + 4 + 8 + 16 + 32 + 64 + 128 + 128});
    EXPECT_EQ(geometry_visits, std::size_t{128});
    EXPECT_EQ(result.visited, visits);
    std::printf("[measured] scene_graph<%s> traversal vs GLM path products: %zu visits, worst %.3Lf (d + 1) eps\n",
                xt::type_name<T>(), visits, worst);
}

// matrix_stack: every top equals the running GLM product of what was pushed, within 4 eps per
// level (the two libraries sum each entry's four products in their own order), and pop returns
// to the earlier top bit for bit.
TYPED_TEST(SceneGlm, MatrixStackTopsEqualTheGlmRunningProduct) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(2106);
    xf::matrix_stack<T> s;
    std::vector<gmat4<T>> g = {gmat4<T>(T(1))};
    for (int k = 0; k < 12; ++k) {
        xf::mat4<T> m;
        make_local(r, m);
        ASSERT_TRUE(s.push(m));
        g.push_back(g.back() * xf::to_glm(m));
        EXPECT_LE(diff_eps(s.top(), g.back()), 4.0L * static_cast<ld>(k + 1)) << "level " << k + 1;
    }
    const std::vector<xf::mat4<T>> tops = [&] {
        std::vector<xf::mat4<T>> t;
        for (std::size_t k = 0; k <= s.depth(); ++k) t.push_back(s.at(k));
        return t;
    }();
    for (std::size_t k = s.depth(); k > 0; --k) {
        ASSERT_TRUE(s.pop());
        EXPECT_EQ(std::memcmp(&s.top(), &tops[k - 1], sizeof(xf::mat4<T>)), 0) << "after pop to " << k - 1;
    }
    EXPECT_FALSE(s.pop());
}

}  // namespace
