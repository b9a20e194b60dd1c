// Five ways to interpolate the same keyframe rotations, drawn as the paths they make a body
// vector trace on the unit sphere (interpolate.hpp, spline.hpp, euler.hpp; docs/interpolation.md).
//
// Five keys q0..q4 at times 0, 1, 2, 3, 4. Between them:
//   slerp   piecewise slerp(q_i, q_i+1, u): a great arc per segment at constant angular speed;
//   nlerp   piecewise nlerp: the same arcs (so the same path of the vector), at a varying speed;
//   squad   squad with squad_intermediate control points (s = q at the two ends): C1;
//   spline  the C2 rotation spline of build_rotation_spline (natural ends): C2;
//   euler   the keys' intrinsic z-y-x Euler angles (made continuous by euler_unwrap),
//           interpolated linearly: passes through the keys, follows no arc.
// Each rotation turns the fixed body vector b = (1, 0.3, 0.2) / |.|; the picture is the sphere
// seen (orthographically) from the mean direction of the paths, with |omega(t)| and |alpha(t)|
// plotted beside it. The program prints per method the length of b's path, the angle turned,
// and the largest jumps of the angular velocity and acceleration at the interior keys (one-sided
// finite differences), and checks: every interpolant passes through the keys within 1e-5 rad;
// slerp turns at constant angular speed within a segment (1e-4 relative); nlerp stays on the
// slerp arcs; squad is C1 and the spline C2 at the keys; the spline's own angular velocity and
// acceleration agree with the finite differences. SVG to argv[1] (default:
// interpolation_paths.svg in the current directory). Exits non-zero when a check fails.
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <vector>

#include <xform/euler.hpp>
#include <xform/spline.hpp>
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

constexpr std::size_t key_count = 5;
constexpr std::size_t segment_count = key_count - 1;
constexpr euler_order order = euler_order::intrinsic_zyx;

enum method { m_slerp, m_nlerp, m_squad, m_spline, m_euler, method_count };

struct method_style {
    const char* name;
    const char* legend;
    const char* color;
    double width;
    const char* dash;  // stroke-dasharray, or "" for a solid line
};

// Okabe-Ito colours (distinguishable with the common colour-vision deficiencies).
const method_style styles[method_count] = {
    {"slerp", "slerp (piecewise): great arcs, constant speed", "#56B4E9", 5.0, ""},
    {"nlerp", "nlerp (piecewise): the same arcs, varying speed", "#0072B2", 1.6, "5 4"},
    {"squad", "squad (Shoemake): C1", "#009E73", 2.2, ""},
    {"spline", "C2 rotation spline (build_rotation_spline)", "#D55E00", 2.2, ""},
    {"euler", "linear in Euler angles (intrinsic z-y-x)", "#CC79A7", 2.2, ""},
};

struct interpolants {
    quatd keys[key_count];
    quatd inner[key_count];  // squad's intermediate control points
    rotation_spline_segment<double> segs[segment_count];
    euler_angles<double> angles[key_count];

    // The rotation of method m in segment i at local parameter u in [0, 1] (time i + u).
    quatd at(int m, std::size_t i, double u) const {
        const quatd& a = keys[i];
        const quatd& b = keys[i + 1];
        switch (m) {
        case m_slerp: return slerp(a, b, u);
        case m_nlerp: return nlerp(a, b, u);
        case m_squad: return squad(a, inner[i], inner[i + 1], b, u);
        case m_spline: return evaluate(segs[i], segs[i].t0 + u * (segs[i].t1 - segs[i].t0)).rotation;
        default: {
            const euler_angles<double>& e0 = angles[i];
            const euler_angles<double>& e1 = angles[i + 1];
            const euler_angles<double> e{e0.first + (e1.first - e0.first) * u, e0.second + (e1.second - e0.second) * u,
                                         e0.third + (e1.third - e0.third) * u};
            return euler_to_quat(order, e);
        }
        }
    }
};

// Step of the finite differences, in units of time (one segment = 1).
constexpr double h = 1e-4;

// Body-frame angular velocity and acceleration of method m in segment i at u, from
// r(s) = minus(q(u + s), q(u)) (r(0) = 0, r'(0) = omega, r''(0) = alpha): central differences
// inside the segment; side = +1 or -1 for one-sided differences into the segment from u = 0 or 1.
struct rates {
    vec3d omega, alpha;
};
rates rates_at(const interpolants& ip, int m, std::size_t i, double u, int side = 0) {
    const quatd q = ip.at(m, i, u);
    auto r = [&](double s) { return so3::minus(ip.at(m, i, u + s), q); };
    if (side == 0) {
        const vec3d rp = r(h), rm = r(-h);
        return {(rp - rm) / (2 * h), (rp + rm) / (h * h)};
    }
    const double sd = side;
    const vec3d r1 = r(sd * h), r2 = r(sd * 2 * h), r3 = r(sd * 3 * h);
    return {(r1 * 4.0 - r2) / (2 * h * sd), (r2 * 4.0 - r1 * 5.0 - r3) / (h * h)};
}

double sphere_angle(const vec3d& a, const vec3d& b) { return std::atan2(length(cross(a, b)), dot(a, b)); }

// ---- the SVG ---------------------------------------------------------------------------------

struct camera {
    vec3d toward, right, up;  // toward the viewer; screen right and up
    double cx, cy, radius;
    double sx(const vec3d& p) const { return cx + radius * dot(p, right); }
    double sy(const vec3d& p) const { return cy - radius * dot(p, up); }
    double depth(const vec3d& p) const { return dot(p, toward); }
};

// A polyline on the sphere, split into its front (depth >= 0) and back runs.
void sphere_polyline(std::FILE* f, const camera& c, const std::vector<vec3d>& pts, const char* front_style,
                     const char* back_style) {
    std::size_t k = 0;
    while (k < pts.size()) {
        const bool front = c.depth(pts[k]) >= 0;
        std::size_t e = k;
        while (e + 1 < pts.size() && (c.depth(pts[e + 1]) >= 0) == front) ++e;
        // Runs overlap by one point so that the front and back parts meet.
        const std::size_t last = e + 1 < pts.size() ? e + 1 : e;
        if (back_style != nullptr || front) {
            std::fprintf(f, "<polyline %s points=\"", front ? front_style : back_style);
            for (std::size_t j = k; j <= last; ++j) std::fprintf(f, "%.1f,%.1f ", c.sx(pts[j]), c.sy(pts[j]));
            std::fprintf(f, "\"/>\n");
        }
        k = e + 1;
    }
}

struct plot {
    double x0, y0, w, hgt;  // the frame, pixels
    double tmax, vmax;
    double px(double t) const { return x0 + w * t / tmax; }
    double py(double v) const { return y0 + hgt - hgt * std::fmin(v, vmax) / vmax; }
};

double nice_ceiling(double v) {
    const double p = std::pow(10.0, std::floor(std::log10(v)));
    for (const double m : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0})
        if (m * p >= v) return m * p;
    return 10 * p;
}

// samples[m][i]: |value| at u = j / n for segment i.
void draw_plot(std::FILE* f, const plot& p, const char* title, const char* unit,
               const std::vector<std::vector<std::vector<double>>>& samples, std::size_t n, bool clipped_note) {
    std::fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#999\"/>\n", p.x0,
                 p.y0, p.w, p.hgt);
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\" font-weight=\"bold\">%s</text>\n", p.x0, p.y0 - 8, title);
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" fill=\"#555\" text-anchor=\"end\">%s</text>\n",
                 p.x0 + p.w, p.y0 - 8, unit);
    for (int k = 0; k <= 4; ++k) {
        const double v = p.vmax * k / 4;
        std::fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#eee\"/>\n", p.x0, p.py(v),
                     p.x0 + p.w, p.py(v));
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" fill=\"#555\" text-anchor=\"end\">%g</text>\n",
                     p.x0 - 4, p.py(v) + 3.5, v);
    }
    for (std::size_t k = 0; k < key_count; ++k) {
        const double t = static_cast<double>(k);
        std::fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ccc\" stroke-dasharray=\"3 3\"/>\n",
                     p.px(t), p.y0, p.px(t), p.y0 + p.hgt);
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" fill=\"#555\" text-anchor=\"middle\">q%zu</text>\n",
                     p.px(t), p.y0 + p.hgt + 13, k);
    }
    for (int m = 0; m < method_count; ++m) {
        const method_style& s = styles[m];
        for (std::size_t i = 0; i < segment_count; ++i) {
            std::fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"%.1f\"%s%s%s points=\"", s.color,
                         m == m_slerp ? 3.5 : s.width, *s.dash ? " stroke-dasharray=\"" : "", s.dash, *s.dash ? "\"" : "");
            for (std::size_t j = 0; j <= n; ++j) {
                const double t = static_cast<double>(i) + static_cast<double>(j) / static_cast<double>(n);
                std::fprintf(f, "%.1f,%.1f ", p.px(t), p.py(samples[static_cast<std::size_t>(m)][i][j]));
            }
            std::fprintf(f, "\"/>\n");
        }
    }
    if (clipped_note)
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" fill=\"#555\" text-anchor=\"end\">(clipped)</text>\n",
                     p.x0 + p.w - 4, p.y0 + 12);
}

bool write_svg(const char* path, const interpolants& ip, const vec3d& body) {
    std::FILE* f = std::fopen(path, "w");
    if (!f) return false;
    const std::size_t per_segment = 36;  // samples per segment in the picture

    // b's path per method, and the view: from the mean direction of all the paths.
    std::vector<std::vector<vec3d>> paths(method_count);
    vec3d mean;
    for (int m = 0; m < method_count; ++m) {
        for (std::size_t i = 0; i < segment_count; ++i)
            for (std::size_t j = i == 0 ? 0 : 1; j <= per_segment; ++j) {
                const vec3d p = rotate(ip.at(m, i, static_cast<double>(j) / per_segment), body);
                paths[static_cast<std::size_t>(m)].push_back(p);
                mean = mean + p;
            }
    }
    camera c{};
    c.toward = normalize(mean);
    c.up = normalize(vec3d::unit_z() - c.toward * dot(vec3d::unit_z(), c.toward));
    c.right = cross(c.up, c.toward);
    c.cx = 270;
    c.cy = 330;
    c.radius = 235;

    const double width = 1000, height = 620;
    std::fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                    "font-family=\"Helvetica, Arial, sans-serif\">\n", width, height, width, height);
    std::fprintf(f, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    std::fprintf(f, "<text x=\"%.0f\" y=\"26\" font-size=\"18\" text-anchor=\"middle\" font-weight=\"bold\">"
                    "Five interpolations through the same five keyframe rotations</text>\n", width / 2);
    std::fprintf(f, "<text x=\"%.0f\" y=\"46\" font-size=\"12\" text-anchor=\"middle\" fill=\"#555\">the path of the "
                    "body vector b = (1, 0.3, 0.2)/|.| on the unit sphere (orthographic, back half dashed), keys at "
                    "t = 0, 1, 2, 3, 4</text>\n", width / 2);

    // The sphere: outline, a faint latitude/longitude grid about world z (back half omitted).
    std::fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"#fafafa\" stroke=\"#888\" stroke-width=\"1.2\"/>\n",
                 c.cx, c.cy, c.radius);
    const char* grid = "fill=\"none\" stroke=\"#ddd\" stroke-width=\"0.8\"";
    for (int lat = -60; lat <= 60; lat += 30) {
        std::vector<vec3d> ring;
        const double phi = radians(static_cast<double>(lat));
        for (int k = 0; k <= 72; ++k) {
            const double a = two_pi_v<double> * k / 72;
            ring.push_back(vec3d(std::cos(phi) * std::cos(a), std::cos(phi) * std::sin(a), std::sin(phi)));
        }
        sphere_polyline(f, c, ring, lat == 0 ? "fill=\"none\" stroke=\"#c8c8c8\" stroke-width=\"1\"" : grid, nullptr);
    }
    for (int lon = 0; lon < 360; lon += 30) {
        std::vector<vec3d> meridian;
        const double a = radians(static_cast<double>(lon));
        for (int k = 0; k <= 36; ++k) {
            const double phi = -half_pi_v<double> + pi_v<double> * k / 36;
            meridian.push_back(vec3d(std::cos(phi) * std::cos(a), std::cos(phi) * std::sin(a), std::sin(phi)));
        }
        sphere_polyline(f, c, meridian, grid, nullptr);
    }
    // The world axes where they pierce the front of the sphere.
    const char* axis_names[6] = {"+x", "+y", "+z", "-x", "-y", "-z"};
    for (int k = 0; k < 6; ++k) {
        vec3d a;
        a[k % 3] = k < 3 ? 1.0 : -1.0;
        if (c.depth(a) < 0.15) continue;
        std::fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2\" fill=\"#aaa\"/>\n", c.sx(a), c.sy(a));
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" fill=\"#999\">%s</text>\n", c.sx(a) + 4,
                     c.sy(a) - 4, axis_names[k]);
    }

    // The paths, slerp (wide, light) under nlerp (dashed, dark): the same curve.
    const int draw_order[method_count] = {m_euler, m_spline, m_squad, m_slerp, m_nlerp};
    for (const int m : draw_order) {
        const method_style& s = styles[m];
        char front[200], back[200];
        std::snprintf(front, sizeof front,
                      "fill=\"none\" stroke=\"%s\" stroke-width=\"%.1f\" stroke-linejoin=\"round\"%s%s%s", s.color,
                      s.width, *s.dash ? " stroke-dasharray=\"" : "", s.dash, *s.dash ? "\"" : "");
        std::snprintf(back, sizeof back,
                      "fill=\"none\" stroke=\"%s\" stroke-width=\"%.1f\" stroke-opacity=\"0.45\" stroke-dasharray=\"2 3\"",
                      s.color, s.width);
        sphere_polyline(f, c, paths[static_cast<std::size_t>(m)], front, back);
    }
    // The keys: b under each key, labelled away from the centre of the keys.
    vec3d key_mean;
    for (const quatd& q : ip.keys) key_mean = key_mean + rotate(q, body);
    key_mean = key_mean / static_cast<double>(key_count);
    for (std::size_t k = 0; k < key_count; ++k) {
        const vec3d p = rotate(ip.keys[k], body);
        double dx = c.sx(p) - c.sx(key_mean), dy = c.sy(p) - c.sy(key_mean);
        const double dl = std::hypot(dx, dy);
        dx = dl > 1 ? dx / dl : 1;
        dy = dl > 1 ? dy / dl : 0;
        std::fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"#222\" stroke=\"white\" stroke-width=\"1.5\"/>\n",
                     c.sx(p), c.sy(p));
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"15\" font-weight=\"bold\" fill=\"#222\" "
                        "text-anchor=\"middle\">q%zu</text>\n", c.sx(p) + 17 * dx, c.sy(p) + 17 * dy + 5, k);
    }

    // The rate plots: |omega| and |alpha| over time, per method (one polyline per segment: the
    // gaps at the keys are the jumps).
    const std::size_t n = 40;
    std::vector<std::vector<std::vector<double>>> speed(method_count), accel(method_count);
    double vmax = 0, amax = 0, amax_smooth = 0;
    for (int m = 0; m < method_count; ++m) {
        for (std::size_t i = 0; i < segment_count; ++i) {
            std::vector<double> sv, av;
            for (std::size_t j = 0; j <= n; ++j) {
                const double u = static_cast<double>(j) / static_cast<double>(n);
                const rates r = rates_at(ip, m, i, u, j == 0 ? 1 : j == n ? -1 : 0);
                sv.push_back(length(r.omega));
                av.push_back(length(r.alpha));
                vmax = std::fmax(vmax, sv.back());
                amax = std::fmax(amax, av.back());
                if (m != m_euler) amax_smooth = std::fmax(amax_smooth, av.back());
            }
            speed[static_cast<std::size_t>(m)].push_back(sv);
            accel[static_cast<std::size_t>(m)].push_back(av);
        }
    }
    const double ax = 590, aw = 380;
    const plot ps{ax, 90, aw, 150, 4, nice_ceiling(vmax)};
    draw_plot(f, ps, "angular speed |\xCF\x89(t)|", "rad per unit of time", speed, n, false);
    // The Euler curve's acceleration can dwarf the others: clip it at twice theirs.
    const double acap = nice_ceiling(std::fmin(amax, 2 * amax_smooth));
    const plot pa{ax, 295, aw, 150, 4, acap};
    draw_plot(f, pa, "angular acceleration |\xCE\xB1(t)|", "rad per unit of time\xC2\xB2", accel, n, amax > acap);

    // The legend.
    double ly = 490;
    for (const int m : {m_slerp, m_nlerp, m_squad, m_spline, m_euler}) {
        const method_style& s = styles[m];
        std::fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"%.1f\"%s%s%s/>\n",
                     ax, ly, ax + 34, ly, s.color, m == m_slerp ? 4.0 : s.width, *s.dash ? " stroke-dasharray=\"" : "",
                     s.dash, *s.dash ? "\"" : "");
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12.5\" fill=\"#222\">%s</text>\n", ax + 42, ly + 4, s.legend);
        ly += 21;
    }
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" fill=\"#555\">a break in a rate curve at a key is "
                    "a jump: slerp, nlerp and Euler</text>\n", ax, ly + 6);
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" fill=\"#555\">are C0 (|\xCF\x89| jumps), squad C1 "
                    "(|\xCE\xB1| jumps), the spline C2</text>\n", ax, ly + 21);
    const bool ok = std::fprintf(f, "</svg>\n") > 0;
    return std::fclose(f) == 0 && ok;
}

} // namespace

int main(int argc, char** argv) {
    const char* svg_path = argc > 1 ? argv[1] : "interpolation_paths.svg";

    // The keys, from intrinsic z-y-x (yaw, pitch, roll) angles in degrees.
    const double key_degrees[key_count][3] = {{0, 0, 0}, {70, 30, 20}, {150, -5, 80}, {110, -55, 150}, {-60, -60, 260}};
    interpolants ip{};
    for (std::size_t k = 0; k < key_count; ++k)
        ip.keys[k] = euler_to_quat(order, euler_angles<double>{radians(key_degrees[k][0]), radians(key_degrees[k][1]),
                                                               radians(key_degrees[k][2])});
    // squad's control points; at the ends s = q (the end segment's own rate).
    for (std::size_t k = 0; k < key_count; ++k)
        ip.inner[k] = k == 0 || k + 1 == key_count ? ip.keys[k] : squad_intermediate(ip.keys[k - 1], ip.keys[k], ip.keys[k + 1]);
    // The C2 spline, keys one unit of time apart.
    const double times[key_count] = {0, 1, 2, 3, 4};
    std::vector<rotation_spline_scratch<double>> scratch(rotation_spline_scratch_size(key_count));
    const spline_status st = build_rotation_spline(times, ip.keys, key_count, ip.segs, scratch.data());
    check(st == spline_status::ok, "build_rotation_spline returns ok");
    // The keys' Euler angles, as extraction gives them, made continuous.
    for (std::size_t k = 0; k < key_count; ++k) ip.angles[k] = euler_from_quat(order, ip.keys[k]).angles;
    euler_unwrap(order, ip.angles, key_count);

    const vec3d body = normalize(vec3d(1, 0.3, 0.2));
    std::printf("5 keys at t = 0..4, intrinsic z-y-x (yaw, pitch, roll) degrees; turn between keys:\n   ");
    for (std::size_t k = 0; k < key_count; ++k) {
        std::printf(" q%zu (%.0f, %.0f, %.0f)", k, key_degrees[k][0], key_degrees[k][1], key_degrees[k][2]);
        if (k + 1 < key_count) std::printf(" %.1f ->", degrees(angular_distance(ip.keys[k], ip.keys[k + 1])));
    }
    std::printf("\nbody vector b = (1, 0.3, 0.2)/|.|; rates in rad per unit of time, jumps at the keys q1..q3\n\n");
    std::printf("%-7s %11s %12s %14s %14s %14s\n", "method", "b path (rad)", "turned (rad)", "max jump |w|",
                "max jump |a|", "at keys (rad)");

    const std::size_t fine = 2000;  // samples per segment for lengths and speeds
    double worst_slerp_speed = 0, worst_nlerp_arc = 0, worst_spline_rate = 0, worst_spline_accel = 0;
    double jump_w[method_count] = {}, jump_a[method_count] = {};
    for (int m = 0; m < method_count; ++m) {
        double b_length = 0, turned = 0, key_error = 0;
        for (std::size_t i = 0; i < segment_count; ++i) {
            const double seg_angle = angular_distance(ip.keys[i], ip.keys[i + 1]);
            key_error = std::fmax(key_error, angular_distance(ip.at(m, i, 0), ip.keys[i]));
            key_error = std::fmax(key_error, angular_distance(ip.at(m, i, 1), ip.keys[i + 1]));
            quatd prev = ip.at(m, i, 0);
            for (std::size_t j = 1; j <= fine; ++j) {
                const double u = static_cast<double>(j) / fine;
                const quatd q = ip.at(m, i, u);
                b_length += sphere_angle(rotate(prev, body), rotate(q, body));
                turned += angular_distance(prev, q);
                prev = q;
                if (m == m_slerp && j < fine) {
                    const double speed = length(rates_at(ip, m, i, u).omega);
                    worst_slerp_speed = std::fmax(worst_slerp_speed, std::fabs(speed - seg_angle) / seg_angle);
                }
                if (m == m_nlerp) {
                    const double off = angular_distance(ip.keys[i], q) + angular_distance(q, ip.keys[i + 1]) - seg_angle;
                    worst_nlerp_arc = std::fmax(worst_nlerp_arc, std::fabs(off));
                }
            }
        }
        // The jumps at the interior keys: one-sided rates from the segment before and after.
        for (std::size_t k = 1; k < segment_count; ++k) {
            const rates left = rates_at(ip, m, k - 1, 1.0, -1), right = rates_at(ip, m, k, 0.0, 1);
            jump_w[m] = std::fmax(jump_w[m], length(right.omega - left.omega));
            jump_a[m] = std::fmax(jump_a[m], length(right.alpha - left.alpha));
        }
        if (m == m_spline) {
            // The spline's own rates against the finite differences, at the keys and mid-segment.
            for (std::size_t i = 0; i < segment_count; ++i)
                for (const double u : {0.0, 0.5}) {
                    const rotation_spline_sample<double> s = evaluate(ip.segs[i], ip.segs[i].t0 + u);
                    const rates r = rates_at(ip, m, i, u, u == 0.0 ? 1 : 0);
                    worst_spline_rate = std::fmax(worst_spline_rate, length(s.angular_velocity - r.omega));
                    worst_spline_accel = std::fmax(worst_spline_accel, length(s.angular_acceleration - r.alpha));
                }
        }
        std::printf("%-7s %11.4f %12.4f %14.3g %14.3g %14.2g\n", styles[m].name, b_length, turned, jump_w[m], jump_a[m],
                    key_error);
        check(key_error <= 1e-5, "the interpolant passes through every key within 1e-5 rad");
    }

    std::printf("\nchecks:\n");
    std::printf("  slerp: |omega| within a segment = its angle, worst relative deviation %.2g (<= 1e-4)\n", worst_slerp_speed);
    check(worst_slerp_speed <= 1e-4, "slerp: constant angular speed within each segment");
    std::printf("  nlerp: on the slerp arcs, |d(q_i, q) + d(q, q_i+1) - d(q_i, q_i+1)| <= %.2g rad (<= 1e-9)\n", worst_nlerp_arc);
    check(worst_nlerp_arc <= 1e-9, "nlerp: on the slerp arcs");
    std::printf("  C0: jumps of |w| for slerp, nlerp, Euler %.3g, %.3g, %.3g rad/time (>= 0.1)\n", jump_w[m_slerp],
                jump_w[m_nlerp], jump_w[m_euler]);
    check(jump_w[m_slerp] >= 0.1 && jump_w[m_nlerp] >= 0.1 && jump_w[m_euler] >= 0.1, "C0 methods: angular velocity jumps");
    std::printf("  C1: squad's |w| jump %.2g (<= 1e-5), its |a| jump %.3g (>= 0.1)\n", jump_w[m_squad], jump_a[m_squad]);
    check(jump_w[m_squad] <= 1e-5 && jump_a[m_squad] >= 0.1, "squad: C1, not C2");
    std::printf("  C2: spline's |w| and |a| jumps %.2g, %.2g (<= 1e-5, 1e-3)\n", jump_w[m_spline], jump_a[m_spline]);
    check(jump_w[m_spline] <= 1e-5 && jump_a[m_spline] <= 1e-3, "spline: C2");
    std::printf("  spline's evaluate() rates vs finite differences: |w| %.2g, |a| %.2g (<= 1e-5, 1e-3)\n",
                worst_spline_rate, worst_spline_accel);
    check(worst_spline_rate <= 1e-5 && worst_spline_accel <= 1e-3, "spline: evaluate's rates match the rotation's derivatives");

    if (!write_svg(svg_path, ip, body)) {
        std::printf("FAILED: could not write %s\n", svg_path);
        return 1;
    }
    std::printf("\nwrote %s\n", svg_path);
    if (failures != 0) std::printf("%d check(s) FAILED\n", failures);
    return failures == 0 ? 0 : 1;
}
