// A small animated solar system on the flat transform hierarchy (hierarchy.hpp, docs/scene.md).
//
// Every body is a node with a TRS local; an orbit is a pivot node at its parent's centre that
// turns (rotation about z), with the planet's anchor translated along the pivot's x axis. The
// anchor turns back by the orbit angle, so what hangs under it keeps its orientation in space
// (Earth's tilted axis, Saturn's ring) and its moons' orbit angles are measured in the sun's
// frame. The bodies (spinning, scaled spheres given as unit boxes) are leaves under the anchors:
//
//   system
//   +- sun                                        spin
//   +- mercury.orbit - mercury                    orbit angle; offset + spin
//   +- earth.orbit - earth.anchor - earth         orbit angle; offset, orbit angle undone; tilt * spin
//   |                            +- moon.orbit - moon
//   +- mars.orbit - mars
//   +- saturn.orbit - saturn.anchor - saturn, saturn.ring (tilted, never edited)
//                                  +- titan.orbit - titan
//
// Each frame sets the animated locals (set_local) and calls update(); the program prints the
// world positions of the bodies at 6 of the frames, the world bounds of the whole system, and a
// one-node edit showing what the dirty update recomputes. It draws the top view (x right, y up):
// the bodies' paths over all the frames, the bodies at the last frame, the system's world
// bounds, to argv[1] (default: solar_system.svg in the current directory). Exits non-zero when
// an invariant it checks fails.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include <xform/hierarchy.hpp>
#include <xform/xform.hpp>

namespace {

using namespace xform;

int failures = 0;
void check(bool ok, const char* what) {
    if (!ok) {
        std::printf("FAILED: %s\n", what);
        ++failures;
    }
}

constexpr double tau = two_pi_v<double>;

quatd turn_z(double angle) { return quat_from_axis_angle(vec3d::unit_z(), angle); }

// A body: a leaf with a unit-box shape scaled to its radius, spinning about its own z axis.
struct body {
    const char* name;
    const char* color;
    double radius;       // the scale of its unit box
    double spin_period;  // years, in its parent's frame (0: no spin)
    node_handle node;
    node_handle center;  // the node whose origin is the centre it orbits (null for the sun)
    double orbit_radius; // distance to that centre
    double orbit_period; // years
    double phase;        // orbit angle at t = 0
    bool offset;         // hangs under a plain pivot: its local carries the orbit offset
    double label_clearance = radius;  // how far from its centre the label goes (world units)
    std::vector<vec3d> path{};
};

// An orbit: the pivot that turns and the anchor (or body) it carries.
struct orbit {
    node_handle pivot;
    node_handle anchor;  // null when the body hangs directly under the pivot
    double period;
    double phase;
    double radius;
};

double orbit_angle(double t, double period, double phase) { return phase + tau * t / period; }

struct solar_system {
    trs_hierarchy<double> h;
    node_handle system, ring;
    std::vector<body> bodies;
    std::vector<orbit> orbits;
    quatd earth_tilt = quat_from_axis_angle(vec3d::unit_x(), radians(23.44));
    quatd ring_tilt = quat_from_axis_angle(vec3d::unit_x(), radians(27.0));
    double ring_radius = 2.3;
    std::size_t earth = 0;  // index in bodies

    node_handle add(const trsd& local, node_handle parent) {
        const hierarchy_result<node_handle> r = h.add(local, parent);
        check(r.ok(), "hierarchy::add");
        return r.value;
    }
    // A body under `parent`, orbiting the origin of `center` (null: nothing) at orbit_radius.
    std::size_t add_body(const char* name, const char* color, double radius, double spin_period, node_handle parent,
                         node_handle center, double orbit_radius, double orbit_period, double phase, bool offset) {
        const node_handle n = add(trsd{vec3d(0), quatd(), vec3d(radius)}, parent);
        check(h.set_local_bounds(n, aabbd::from_center_half_size(vec3d(0), vec3d(1))) == hierarchy_status::ok,
              "set_local_bounds");
        bodies.push_back(body{name, color, radius, spin_period, n, center, orbit_radius, orbit_period, phase, offset});
        return bodies.size() - 1;
    }

    void build() {
        system = add(trsd{}, node_handle{});
        (void)add_body("sun", "#f5b301", 2.0, 0.3, system, node_handle{}, 0, 1, 0, false);
        // A planet with no satellites: pivot - body (the body carries the offset and the spin).
        auto simple_planet = [&](const char* name, const char* color, double radius, double spin, double r, double period,
                                 double phase) {
            const node_handle pivot = add(trsd{}, system);
            orbits.push_back(orbit{pivot, node_handle{}, period, phase, r});
            (void)add_body(name, color, radius, spin, pivot, system, r, period, phase, true);
        };
        // A planet with satellites: pivot - anchor (offset, orbit angle undone) - body.
        auto anchored_planet = [&](const char* name, const char* color, double radius, double spin, double r, double period,
                                   double phase) {
            const node_handle pivot = add(trsd{}, system);
            const node_handle anchor = add(trsd{vec3d(r, 0, 0), quatd(), vec3d(1)}, pivot);
            orbits.push_back(orbit{pivot, anchor, period, phase, r});
            (void)add_body(name, color, radius, spin, anchor, system, r, period, phase, false);
            return anchor;
        };
        auto moon_of = [&](node_handle anchor, const char* name, const char* color, double radius, double r, double period,
                           double phase) {
            const node_handle pivot = add(trsd{}, anchor);
            orbits.push_back(orbit{pivot, node_handle{}, period, phase, r});
            (void)add_body(name, color, radius, 0, pivot, anchor, r, period, phase, true);  // tidally locked: turns with its pivot
        };
        simple_planet("mercury", "#9a7b5b", 0.35, 0.16, 4.0, 0.24, 0.3);
        const node_handle earth_anchor = anchored_planet("earth", "#2a7de1", 0.6, 0.05, 8.0, 1.0, 1.9);
        earth = bodies.size() - 1;
        moon_of(earth_anchor, "moon", "#707070", 0.2, 1.6, 1.0 / 6.0, 0.0);
        simple_planet("mars", "#d1495b", 0.45, 0.052, 12.0, 1.88, 4.0);
        const node_handle saturn_anchor = anchored_planet("saturn", "#c9a227", 1.1, 0.045, 18.0, 4.0, 2.6);
        ring = add(trsd{vec3d(0), ring_tilt, vec3d(ring_radius, ring_radius, 0.02)}, saturn_anchor);
        check(h.set_local_bounds(ring, aabbd::from_center_half_size(vec3d(0), vec3d(1))) == hierarchy_status::ok,
              "set_local_bounds");
        bodies.back().label_clearance = ring_radius;
        moon_of(saturn_anchor, "titan", "#d2691e", 0.25, 3.2, 0.25, 1.0);
    }

    // Sets every animated local for time t (years). Returns false if an edit is refused.
    bool animate(double t) {
        bool ok = true;
        for (const orbit& o : orbits) {
            const double a = orbit_angle(t, o.period, o.phase);
            ok = ok && h.set_local(o.pivot, trsd{vec3d(0), turn_z(a), vec3d(1)}) == hierarchy_status::ok;
            if (!o.anchor.is_null())
                ok = ok && h.set_local(o.anchor, trsd{vec3d(o.radius, 0, 0), turn_z(-a), vec3d(1)}) == hierarchy_status::ok;
        }
        for (std::size_t i = 0; i < bodies.size(); ++i) {
            const body& b = bodies[i];
            // Spin in the pivot's turning frame or in the anchor's fixed one; Earth's axis tilted.
            const quatd spin = b.spin_period == 0 ? quatd() : turn_z(tau * t / b.spin_period);
            const quatd r = i == earth ? earth_tilt * spin : spin;
            const vec3d at = b.offset ? vec3d(b.orbit_radius, 0, 0) : vec3d(0);
            ok = ok && h.set_local(b.node, trsd{at, r, vec3d(b.radius)}) == hierarchy_status::ok;
        }
        return ok;
    }
    vec3d position(node_handle n) const { return transform_point(*h.world(n), vec3d(0)); }
};

// The SVG: top view, world (x, y) to pixels with y up.
struct view {
    double scale, x0, y0;
    double px(double x) const { return x0 + scale * x; }
    double py(double y) const { return y0 - scale * y; }
};

// `all`: the union of the system's bounds over all frames (what the picture must hold).
bool write_svg(const char* path, const solar_system& s, const aabbd& all) {
    std::FILE* f = std::fopen(path, "w");
    if (!f) return false;
    const aabbd wb = *s.h.subtree_bounds(s.system);
    const double w = 640, margin = 30, top = 60;
    const double scale = std::floor((w - 2 * margin) / (all.hi.x - all.lo.x) * 10) / 10;
    const double hgt = std::ceil(top + scale * (all.hi.y - all.lo.y) + margin);
    const view v{scale, margin - scale * all.lo.x, top + scale * all.hi.y};
    std::fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                    "font-family=\"Helvetica, Arial, sans-serif\">\n", w, hgt, w, hgt);
    std::fprintf(f, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    std::fprintf(f, "<text x=\"%.0f\" y=\"24\" font-size=\"17\" text-anchor=\"middle\" font-weight=\"bold\">"
                    "hierarchy&lt;trs&gt;: a solar system, top view</text>\n", w / 2);
    std::fprintf(f, "<text x=\"%.0f\" y=\"43\" font-size=\"12\" text-anchor=\"middle\" fill=\"#555\">paths over one year "
                    "(%zu frames of set_local + update), bodies at the last frame</text>\n", w / 2,
                 s.bodies[0].path.size());
    // The world bounds of the system.
    std::fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#444\" "
                    "stroke-width=\"1\" stroke-dasharray=\"6 4\"/>\n", v.px(wb.lo.x), v.py(wb.hi.y),
                 scale * (wb.hi.x - wb.lo.x), scale * (wb.hi.y - wb.lo.y));
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" fill=\"#444\">subtree_bounds(system), last frame</text>\n",
                 v.px(wb.lo.x), v.py(wb.hi.y) - 6);
    // Paths.
    for (const body& b : s.bodies) {
        if (b.center.is_null()) continue;
        std::fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-opacity=\"0.6\" stroke-width=\"1.3\" points=\"",
                     b.color);
        for (const vec3d& p : b.path) std::fprintf(f, "%.1f,%.1f ", v.px(p.x), v.py(p.y));
        std::fprintf(f, "\"/>\n");
    }
    // Saturn's ring: the unit circle through the ring's world matrix (an ellipse seen from above).
    const mat4d rw = *s.h.world(s.ring);
    std::fprintf(f, "<polygon fill=\"none\" stroke=\"#bfa76a\" stroke-width=\"2.5\" points=\"");
    for (int k = 0; k < 48; ++k) {
        const double a = tau * k / 48;
        const vec3d p = transform_point(rw, vec3d(std::cos(a), std::sin(a), 0));
        std::fprintf(f, "%.1f,%.1f ", v.px(p.x), v.py(p.y));
    }
    std::fprintf(f, "\"/>\n");
    // Bodies at the last frame, labelled on the side away from what they orbit (clear of rings).
    for (const body& b : s.bodies) {
        const vec3d p = s.position(b.node);
        const double r = std::fmax(2.5, scale * b.radius);
        std::fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"%s\" stroke=\"#222\" stroke-width=\"0.6\"/>\n",
                     v.px(p.x), v.py(p.y), r, b.color);
        const vec3d away = b.center.is_null() ? normalize(vec3d(1, -1, 0)) : normalize(p - s.position(b.center));
        const double clear = std::fmax(r, scale * b.label_clearance) + 5;
        const double lx = v.px(p.x) + away.x * clear, ly = v.py(p.y) - away.y * clear + 4 - 4 * away.y;
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12\" fill=\"#222\" text-anchor=\"%s\">%s</text>\n", lx,
                     ly, away.x >= 0 ? "start" : "end", b.name);
    }
    const bool ok = std::fprintf(f, "</svg>\n") > 0;
    return std::fclose(f) == 0 && ok;
}

} // namespace

int main(int argc, char** argv) {
    const char* svg_path = argc > 1 ? argv[1] : "solar_system.svg";
    solar_system s;
    s.build();
    std::printf("solar system: %zu nodes, %zu bodies (hierarchy<trs<double>>)\n", s.h.size(), s.bodies.size());

    // Animate one year in 240 frames; print 6 of them.
    const int frames = 240, every = 48;
    std::vector<std::size_t> recomputed;
    std::vector<std::vector<vec3d>> table;  // [printed frame][body]
    double worst_radius = 0, worst_angle = 0, worst_z = 0;
    aabbd all;  // the system's bounds over all frames
    for (int k = 0; k <= frames; ++k) {
        const double t = static_cast<double>(k) / frames;
        check(s.animate(t), "set_local");
        const std::size_t n = s.h.update();
        all = merge(all, *s.h.subtree_bounds(s.system));
        std::vector<vec3d> row;
        for (body& b : s.bodies) {
            const vec3d p = s.position(b.node);
            b.path.push_back(p);
            row.push_back(p);
            worst_z = std::fmax(worst_z, std::fabs(p.z));
            if (b.center.is_null()) continue;
            const vec3d c = s.position(b.center);
            // A body is at its orbit radius from its centre, at its orbit angle.
            worst_radius = std::fmax(worst_radius, std::fabs(distance(p, c) - b.orbit_radius));
            const double a = orbit_angle(t, b.orbit_period, b.phase);
            const vec3d expected = c + vec3d(std::cos(a), std::sin(a), 0) * b.orbit_radius;
            worst_angle = std::fmax(worst_angle, distance(p, expected));
        }
        if (k % every == 0) {
            recomputed.push_back(n);
            table.push_back(row);
        }
    }

    std::printf("\nworld positions (x, y; z = 0) at 6 of %d frames over one year:\n", frames + 1);
    std::printf("%-8s", "frame");
    for (std::size_t j = 0; j < table.size(); ++j) std::printf("  %13zu", j * every);
    std::printf("\n%-8s", "t (yr)");
    for (std::size_t j = 0; j < table.size(); ++j) std::printf("  %13.2f", static_cast<double>(j * every) / frames);
    std::printf("\n");
    for (std::size_t i = 0; i < s.bodies.size(); ++i) {
        std::printf("%-8s", s.bodies[i].name);
        for (const std::vector<vec3d>& row : table) std::printf("  %6.2f,%6.2f", row[i].x, row[i].y);
        std::printf("\n");
    }
    std::printf("%-8s", "update()");
    for (const std::size_t n : recomputed) std::printf("  %13zu", n);
    std::printf("   world matrices recomputed\n");

    // Bounds: the system's cached subtree box is the union of every node's own world box.
    const aabbd wb = *s.h.subtree_bounds(s.system);
    aabbd own;
    for (std::size_t i = 0; i < s.h.size(); ++i) own = merge(own, *s.h.world_bounds(s.h.handle_at(i)));
    std::printf("\nworld bounds of the system (subtree_bounds, last frame): x [%.3f, %.3f]  y [%.3f, %.3f]  z [%.3f, %.3f]\n", wb.lo.x, wb.hi.x,
                wb.lo.y, wb.hi.y, wb.lo.z, wb.hi.z);
    const aabbd earth_sys = *s.h.subtree_bounds(s.h.parent(s.bodies[s.earth].node));
    std::printf("union over all frames:     x [%.3f, %.3f]  y [%.3f, %.3f]\n", all.lo.x, all.hi.x, all.lo.y,
                all.hi.y);
    std::printf("world bounds of earth.anchor (earth and moon): x [%.3f, %.3f]  y [%.3f, %.3f]\n", earth_sys.lo.x,
                earth_sys.hi.x, earth_sys.lo.y, earth_sys.hi.y);
    check(wb == own, "subtree_bounds(system) == union of the world_bounds of all nodes");
    bool inside = true;
    for (const body& b : s.bodies) inside = inside && contains(wb, s.position(b.node));
    check(inside, "every body inside the system's bounds");

    // The dirty update: an edit of the moon's orbit alone recomputes two worlds (its pivot, the moon).
    const node_handle moon_pivot = s.h.parent(s.bodies[s.earth + 1].node);
    check(s.h.set_local(moon_pivot, trsd{vec3d(0), turn_z(0.5), vec3d(1)}) == hierarchy_status::ok, "set_local");
    const std::size_t moved = s.h.update();
    trs_hierarchy<double> full;
    check(full.copy_from(s.h) == hierarchy_status::ok, "copy_from");
    (void)full.update_all();
    bool same = true;
    for (std::size_t i = 0; i < s.h.size(); ++i)
        same = same && std::memcmp(&s.h.world_matrices()[i], &full.world_matrices()[i], sizeof(mat4d)) == 0;
    std::printf("\nset_local(moon.orbit) alone: update() recomputed %zu of %zu world matrices; "
                "bitwise equal to update_all(): %s\n", moved, s.h.size(), same ? "yes" : "no");
    check(moved == 2, "a moon-orbit edit recomputes exactly the pivot and the moon");
    check(same, "dirty update == update_all bitwise");

    std::printf("\nchecks over all %d frames: |distance to centre - orbit radius| <= %.2g, "
                "|position - (cos, sin) * radius| <= %.2g, |z| <= %.2g\n", frames + 1, worst_radius, worst_angle, worst_z);
    check(worst_radius <= 1e-4, "each body (moons included) at its orbit radius from its centre, within 1e-4");
    check(worst_angle <= 1e-9, "each body at its orbit angle");
    check(worst_z <= 1e-12, "everything in the plane z = 0");

    // The picture shows the last animation frame: undo the moon edit.
    check(s.animate(1.0), "set_local");
    (void)s.h.update();
    if (!write_svg(svg_path, s, all)) {
        std::printf("FAILED: could not write %s\n", svg_path);
        return 1;
    }
    std::printf("wrote %s\n", svg_path);
    if (failures != 0) std::printf("%d check(s) FAILED\n", failures);
    return failures == 0 ? 0 : 1;
}
