// Instancing on the DAG scene graph (scene_graph.hpp, box_tree.hpp, docs/scene.md).
//
// One wheel subgraph (a wheel transform, rolled, over a hub and a spoke geometry) is instanced
// under the four axles of one car subgraph (body, cabin, four axles), and that car is instanced
// twice on a street: car_a as is, car_b moved and scaled by 0.75. Each car has its own
// headlight switch (low beam / high beam / off) beside the shared car, so a per-car state lives
// outside the shared part:
//
//   street
//   +- car_a --- car ---------- body, cabin, axle_fl, axle_fr, axle_rl, axle_rr
//   |        +- lights_a          (each axle) --- wheel --- hub, spoke
//   |              +- low_beam, high_beam
//   +- car_b --- car (the same node)
//            +- lights_b --- low_beam, high_beam (the same nodes)
//
// The program prints a traversal of car_a (pre-order enter, post-order leave, with each
// instance's path and world position), the geometry instances of the street (collect_instances:
// path and world box), and a box_tree query for the instances overlapping a box; it draws the
// side view (x right, y up) of the instances' world boxes, the query box and its hits to argv[1]
// (default: instancing.svg in the current directory). Exits non-zero when a check fails.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <xform/box_tree.hpp>
#include <xform/scene_graph.hpp>
#include <xform/xform.hpp>

namespace {

using namespace xform;
using graph = scene_graph<double>;  // payload: an index into `names`

int failures = 0;
void check(bool ok, const char* what) {
    if (!ok) {
        std::printf("FAILED: %s\n", what);
        ++failures;
    }
}

std::vector<const char*> names;

std::uint64_t name(const char* n) {
    names.push_back(n);
    return names.size() - 1;
}

struct scene {
    graph g;
    scene_node street, car_a, car_b, car, wheel, hub, spoke, lights_a, lights_b, low_beam, high_beam;
    scene_node geometry(const aabbd& b, const char* n) { return take(g.add_geometry(b, name(n))); }
    scene_node transform(const trsd& t, const char* n) { return take(g.add_transform(t, name(n))); }
    scene_node take(scene_result<scene_node> r) {
        check(r.ok(), "add a node");
        return r.value;
    }
    void edge(scene_node parent, scene_node child) { check(g.add_child(parent, child) == scene_status::ok, "add_child"); }

    void build() {
        street = take(g.add_node(scene_kind::group, name("street")));
        car_a = transform(trsd{}, "car_a");
        car_b = transform(trsd{vec3d(7.2, 0, 0), quatd(), vec3d(0.75)}, "car_b");
        car = take(g.add_node(scene_kind::group, name("car")));
        // The wheel: radius 0.42, rolled forward by 35 degrees (clockwise seen from +z).
        wheel = transform(trsd{vec3d(0), quat_from_axis_angle(vec3d::unit_z(), radians(-35.0)), vec3d(1)}, "wheel");
        hub = geometry(aabbd::from_center_half_size(vec3d(0), vec3d(0.13, 0.13, 0.1)), "hub");
        spoke = geometry(aabbd::from_center_half_size(vec3d(0), vec3d(0.42, 0.04, 0.04)), "spoke");
        edge(wheel, hub);
        edge(wheel, spoke);
        edge(car, geometry(aabbd::from_lo_hi(vec3d(-2.0, 0.3, -0.9), vec3d(2.0, 1.0, 0.9)), "body"));
        edge(car, geometry(aabbd::from_lo_hi(vec3d(-1.1, 1.0, -0.8), vec3d(0.9, 1.6, 0.8)), "cabin"));
        const char* axle_names[4] = {"axle_fl", "axle_fr", "axle_rl", "axle_rr"};
        for (int k = 0; k < 4; ++k) {
            const double x = k < 2 ? 1.3 : -1.3, z = k % 2 == 0 ? 0.85 : -0.85;
            const scene_node axle = transform(trsd{vec3d(x, 0.42, z), quatd(), vec3d(1)}, axle_names[k]);
            edge(car, axle);
            edge(axle, wheel);  // the one wheel, four instances per car
        }
        low_beam = geometry(aabbd::from_lo_hi(vec3d(2.0, 0.35, -0.8), vec3d(3.8, 0.8, 0.8)), "low_beam");
        high_beam = geometry(aabbd::from_lo_hi(vec3d(2.0, 0.5, -0.8), vec3d(5.0, 1.0, 0.8)), "high_beam");
        lights_a = take(g.add_switch(name("lights_a")));
        lights_b = take(g.add_switch(name("lights_b")));
        for (const scene_node s : {lights_a, lights_b}) {
            edge(s, low_beam);
            edge(s, high_beam);
        }
        edge(street, car_a);
        edge(street, car_b);
        edge(car_a, car);
        edge(car_a, lights_a);
        edge(car_b, car);  // the same car, a second instance
        edge(car_b, lights_b);
    }

    std::string path_name(const scene_node* path, std::size_t n) const {
        std::string s;
        for (std::size_t k = 0; k < n; ++k) {
            if (k) s += '/';
            s += names[*g.payload(path[k])];
        }
        return s;
    }
};

vec3d origin(const mat4d& m) { return transform_point(m, vec3d(0)); }

bool is_wheel_part(const scene& s, scene_node n) { return n == s.hub || n == s.spoke; }
bool is_beam(const scene& s, scene_node n) { return n == s.low_beam || n == s.high_beam; }

// The SVG: side view, world (x, y) to pixels with y up.
bool write_svg(const char* path, const scene& s, const scene_instances<double>& inst, const aabbd& query,
               const std::vector<std::uint32_t>& hits) {
    std::FILE* f = std::fopen(path, "w");
    if (!f) return false;
    const double scale = 62, w = 760, left = 40 + 2.2 * scale, ground = 175, hgt = 250;
    auto px = [&](double x) { return left + scale * x; };
    auto py = [&](double y) { return ground - scale * y; };
    auto rect = [&](const aabbd& b, const char* style) {
        std::fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" %s/>\n", px(b.lo.x), py(b.hi.y),
                     scale * (b.hi.x - b.lo.x), scale * (b.hi.y - b.lo.y), style);
    };
    std::fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                    "font-family=\"Helvetica, Arial, sans-serif\">\n", w, hgt, w, hgt);
    std::fprintf(f, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    std::fprintf(f, "<text x=\"%.0f\" y=\"24\" font-size=\"17\" text-anchor=\"middle\" font-weight=\"bold\">"
                    "scene_graph: one wheel, 8 instances; one car, 2 instances</text>\n", w / 2);
    std::fprintf(f, "<text x=\"%.0f\" y=\"43\" font-size=\"12\" text-anchor=\"middle\" fill=\"#555\">side view of the "
                    "%zu geometry instances' world boxes (collect_instances); near and far wheels coincide</text>\n",
                 w / 2, inst.size());
    std::fprintf(f, "<line x1=\"20\" y1=\"%.1f\" x2=\"%.0f\" y2=\"%.1f\" stroke=\"#999\" stroke-width=\"1\"/>\n", py(0),
                 w - 20, py(0));
    for (std::size_t i = 0; i < inst.size(); ++i) {
        if (is_wheel_part(s, inst.node(i))) continue;
        rect(inst.world_box(i), is_beam(s, inst.node(i)) ? "fill=\"#f9e79f\" fill-opacity=\"0.7\" stroke=\"#b7950b\" stroke-width=\"1\""
                                     : "fill=\"#aed6f1\" stroke=\"#2e86c1\" stroke-width=\"1\"");
    }
    for (std::size_t i = 0; i < inst.size(); ++i) {
        if (!is_wheel_part(s, inst.node(i))) continue;
        rect(inst.world_box(i), "fill=\"#fad7a0\" fill-opacity=\"0.5\" stroke=\"#d35400\" stroke-width=\"1.2\"");
        if (inst.node(i) == s.spoke) {  // the spoke itself: its local x axis through the instance's world matrix
            const vec3d a = transform_point(inst.world(i), vec3d(-0.42, 0, 0));
            const vec3d b = transform_point(inst.world(i), vec3d(0.42, 0, 0));
            std::fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#6e2c00\" stroke-width=\"3\"/>\n",
                         px(a.x), py(a.y), px(b.x), py(b.y));
        }
    }
    for (const std::uint32_t i : hits)
        rect(inst.world_box(i), "fill=\"#27ae60\" fill-opacity=\"0.25\" stroke=\"#1e8449\" stroke-width=\"2.5\"");
    rect(query, "fill=\"none\" stroke=\"#c0392b\" stroke-width=\"2\" stroke-dasharray=\"7 4\"");
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12\" fill=\"#c0392b\">query: %zu hits</text>\n",
                 px(query.lo.x) + 5, py(query.lo.y) - 6, hits.size());
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\" text-anchor=\"middle\">car_a: high beam</text>\n",
                 px(0), py(0) + 20);
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\" text-anchor=\"end\">car_b: the same car, "
                    "scale 0.75, lights off</text>\n", w - 12, py(0) + 20);
    // Legend.
    const double ly = hgt - 20;
    const char* legend[5][2] = {{"#aed6f1", "body, cabin"},
                                {"#fad7a0", "wheel instances (hub, spoke)"},
                                {"#f9e79f", "headlight beam"},
                                {"#27ae60", "box_tree hits"},
                                {"none", "query box"}};
    double x = 30;
    for (int k = 0; k < 5; ++k) {
        const bool dashed = k == 4;
        std::fprintf(f, "<rect x=\"%.0f\" y=\"%.0f\" width=\"14\" height=\"12\" fill=\"%s\" stroke=\"%s\"%s/>\n", x,
                     ly - 10, legend[k][0], dashed ? "#c0392b" : "#555", dashed ? " stroke-dasharray=\"3 2\"" : "");
        std::fprintf(f, "<text x=\"%.0f\" y=\"%.0f\" font-size=\"12\">%s</text>\n", x + 20, ly, legend[k][1]);
        x += 20 + 7.0 * static_cast<double>(std::strlen(legend[k][1])) + 24;
    }
    const bool ok = std::fprintf(f, "</svg>\n") > 0;
    return std::fclose(f) == 0 && ok;
}

} // namespace

int main(int argc, char** argv) {
    const char* svg_path = argc > 1 ? argv[1] : "instancing.svg";
    scene s;
    s.build();
    graph& g = s.g;
    check(g.select_child(s.lights_a, 1) == scene_status::ok, "select_child");         // car_a: high beam
    check(g.select_child(s.lights_b, no_index) == scene_status::ok, "select_child");  // car_b: off
    std::printf("scene graph: %zu nodes, %zu edges; car has %zu parents, wheel %zu, hub %zu\n", g.size(), g.edge_count(),
                g.parent_count(s.car), g.parent_count(s.wheel), g.parent_count(s.hub));
    std::printf("switches: lights_a selects high_beam, lights_b none (headlights off)\n");

    // 1. The traversal of car_a: '>' enter (pre-order), '<' leave (post-order), '=' a leaf (both).
    std::printf("\ntraverse(car_a): path and world position of each instance\n");
    std::size_t enters = 0, leaves = 0;
    const traverse_result tr = g.traverse(
        s.car_a,
        [&](const graph::visit_type& v) {
            ++enters;
            const vec3d p = origin(v.world());
            const bool leaf = v.kind == scene_kind::geometry;
            std::printf("%*s%c %-*s (%5.2f, %5.2f, %5.2f)\n", static_cast<int>(2 * v.depth()), "", leaf ? '=' : '>',
                        static_cast<int>(38 - 2 * v.depth()), s.path_name(v.path, v.path_length).c_str(), p.x, p.y, p.z);
            return leaf ? visit_action::skip_children : visit_action::proceed;
        },
        [&](const graph::visit_type& v) {
            ++leaves;
            if (v.kind == scene_kind::geometry) return;
            std::printf("%*s< %s\n", static_cast<int>(2 * v.depth()), "", s.path_name(v.path, v.path_length).c_str());
        });
    std::printf("visited %zu instances (%zu enters, %zu leaves)\n", tr.visited, enters, leaves);
    check(tr.status == scene_status::ok && !tr.stopped && tr.visited == enters && enters == leaves,
          "the traversal is balanced");

    // The wheel instances of the whole street: 2 cars x 4 axles, all at distinct world positions.
    std::vector<vec3d> wheels;
    (void)g.traverse(
        s.street,
        [&](const graph::visit_type& v) {
            if (v.node == s.wheel) wheels.push_back(origin(v.world()));
        },
        [](const graph::visit_type&) {});
    double closest = 1e300;
    for (std::size_t i = 0; i < wheels.size(); ++i)
        for (std::size_t j = i + 1; j < wheels.size(); ++j) closest = std::fmin(closest, distance(wheels[i], wheels[j]));
    std::printf("wheel instances on the street: %zu, closest two %.3f apart\n", wheels.size(), closest);
    check(wheels.size() == 8 && closest > 0.5, "8 wheel instances at distinct world positions");

    // 2. The geometry instances of the street, with their world boxes.
    scene_instances<double> inst;
    check(g.collect_instances(s.street, inst) == scene_status::ok, "collect_instances");
    std::printf("\ncollect_instances(street): %zu geometry instances (paths below street), world boxes\n", inst.size());
    bool paths_ok = true;
    aabbd all;
    std::size_t beams = 0;
    for (std::size_t i = 0; i < inst.size(); ++i) {
        const aabbd& b = inst.world_box(i);
        std::printf("  %2zu %-30s x [%5.2f, %5.2f] y [%4.2f, %4.2f] z [%5.2f, %5.2f]\n", i,
                    s.path_name(inst.path(i) + 1, inst.path_length(i) - 1).c_str(), b.lo.x, b.hi.x, b.lo.y, b.hi.y, b.lo.z,
                    b.hi.z);
        const std::optional<mat4d> w = g.world(inst.path(i), inst.path_length(i));
        paths_ok = paths_ok && w && max_abs(*w - inst.world(i)) <= 1e-12 &&
                   b == transform_box(inst.world(i), *g.local_bounds(inst.node(i)));
        all = merge(all, b);
        if (is_beam(s, inst.node(i))) ++beams;
    }
    check(inst.size() == 21, "2 cars x (body, cabin, 4 hubs, 4 spokes) + car_a's beam = 21 instances");
    check(beams == 1, "one beam: car_a's switch selects one, car_b's none");
    check(paths_ok, "world(path) and transform_box(world, local bounds) agree with collect_instances");
    // The cached bounds are boxes of boxes (each node's box through its transform): they contain
    // the instances' tight boxes, and are looser where a rotation meets a box of several parts.
    (void)g.update_bounds();
    const aabbd street_box = *g.world_bounds(&s.street, 1);
    std::printf("union of the instance boxes:    x [%5.2f, %5.2f] y [%4.2f, %4.2f] z [%5.2f, %5.2f]\n", all.lo.x, all.hi.x,
                all.lo.y, all.hi.y, all.lo.z, all.hi.z);
    std::printf("world_bounds(street), cached:   x [%5.2f, %5.2f] y [%4.2f, %4.2f] z [%5.2f, %5.2f]\n", street_box.lo.x,
                street_box.hi.x, street_box.lo.y, street_box.hi.y, street_box.lo.z, street_box.hi.z);
    check(contains(street_box, all), "the street's cached bounds contain every instance box");

    // 3. The box tree over the instances' world boxes, and a query.
    box_tree<double> tree;
    check(tree.build(inst.world_boxes(), inst.size()), "box_tree::build");
    const aabbd query = aabbd::from_lo_hi(vec3d(3.0, 0.0, -2.0), vec3d(6.2, 0.85, 2.0));
    std::vector<std::uint32_t> hits, brute;
    (void)tree.query(query, [&](std::uint32_t id) { hits.push_back(id); });
    std::sort(hits.begin(), hits.end());
    for (std::uint32_t i = 0; i < inst.size(); ++i)
        if (overlaps(query, inst.world_box(i))) brute.push_back(i);
    std::printf("\nbox_tree: %zu boxes, %zu nodes; query x [%.1f, %.1f] y [%.2f, %.2f] z [%.0f, %.0f]: %zu hits\n",
                tree.size(), tree.node_count(), query.lo.x, query.hi.x, query.lo.y, query.hi.y, query.lo.z, query.hi.z,
                hits.size());
    for (const std::uint32_t i : hits)
        std::printf("  %2u %s\n", i, s.path_name(inst.path(i) + 1, inst.path_length(i) - 1).c_str());
    std::printf("brute force over all %zu boxes: %s\n", inst.size(), hits == brute ? "the same hits" : "DIFFERENT");
    check(hits == brute && !hits.empty(), "box_tree hits == brute force");
    check(tree.bounds() == all, "box_tree bounds == union of the instance boxes");

    if (!write_svg(svg_path, s, inst, query, hits)) {
        std::printf("FAILED: could not write %s\n", svg_path);
        return 1;
    }
    std::printf("wrote %s\n", svg_path);
    if (failures != 0) std::printf("%d check(s) FAILED\n", failures);
    return failures == 0 ? 0 : 1;
}
