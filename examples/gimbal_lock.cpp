// Gimbal lock, shown with xform's Euler angles (the lecture, slides 15-17).
//
// intrinsic z-y-x (yaw, pitch, roll) is Rz(yaw) * Ry(pitch) * Rx(roll): the lecture's Rz Ry Rx.
// At pitch = 90 degrees the first and last axes line up: Rz(a) Ry(90) Rx(c) = Rz(a - c) Ry(90),
// so only yaw - roll is determined. This program prints two different triples with the same
// matrix, what extraction reports there (the lock measure, the flag, the split it chooses), and
// the lost degree of freedom: turning yaw and roll together leaves the rotation unchanged.
// It draws (SVG to argv[1], default: gimbal_lock.svg in the current directory) what the lock does
// to a smooth motion: the rotation Rx(d) Ry(theta), theta from 0 to 180 degrees, turns at
// constant speed about one fixed axis, its nose (body x) passing d from the lock; its Euler
// angles (made continuous by euler_unwrap) swing yaw and roll by 180 degrees within about 2 d
// of theta = 90, while its quaternion components stay sinusoids. Exits 0 when every statement it
// prints holds.
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <xform/euler.hpp>
#include <xform/xform.hpp>

namespace {

using xform::euler_angles;
using xform::euler_order;

constexpr euler_order order = euler_order::intrinsic_zyx;

double deg(double radians) { return xform::degrees(radians); }
double rad(double degrees) { return xform::radians(degrees); }

euler_angles<double> from_degrees(double a, double b, double c) { return {rad(a), rad(b), rad(c)}; }

void print_matrix(const char* name, const xform::mat3d& m) {
    std::printf("%s =\n", name);
    for (int r = 0; r < 3; ++r) std::printf("    [% .6f % .6f % .6f]\n", m.at(r, 0), m.at(r, 1), m.at(r, 2));
}

double difference(const xform::mat3d& a, const xform::mat3d& b) { return xform::max_abs(a - b); }

// ---- the SVG: Euler angles of a smooth path past the lock ---------------------------------------

// The path: Rx(d) Ry(theta), a rotation at constant speed about the fixed axis Rx(d) y.
xform::quatd path_rotation(double d, double theta) {
    return xform::quat_from_axis_angle(xform::vec3d::unit_x(), d) * xform::quat_from_axis_angle(xform::vec3d::unit_y(), theta);
}

// theta samples in degrees: every 2 degrees, every 0.25 degrees within 20 of the lock.
std::vector<double> path_samples() {
    std::vector<double> t;
    for (int k = 0; k < 35; ++k) t.push_back(2.0 * k);
    for (int k = 0; k <= 160; ++k) t.push_back(70.0 + 0.25 * k);
    for (int k = 1; k <= 35; ++k) t.push_back(110.0 + 2.0 * k);
    return t;
}

struct panel {
    double x0, y0, w, h, vmin, vmax;
    double px(double theta) const { return x0 + w * theta / 180; }
    double py(double v) const { return y0 + h - h * (v - vmin) / (vmax - vmin); }
};

void draw_frame(std::FILE* f, const panel& p, const char* title, double step, const char* unit) {
    std::fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#999\"/>\n", p.x0, p.y0,
                 p.w, p.h);
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\" font-weight=\"bold\">%s</text>\n", p.x0, p.y0 - 8, title);
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" fill=\"#555\" text-anchor=\"end\">%s</text>\n", p.x0 + p.w,
                 p.y0 - 8, unit);
    for (double v = p.vmin; v <= p.vmax + 1e-9; v += step) {
        std::fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\"/>\n", p.x0, p.py(v), p.x0 + p.w,
                     p.py(v), std::fabs(v) < 1e-9 ? "#ccc" : "#eee");
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" fill=\"#555\" text-anchor=\"end\">%g</text>\n", p.x0 - 4,
                     p.py(v) + 3.5, v);
    }
    for (int k = 0; k <= 180; k += 30) {
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" fill=\"#555\" text-anchor=\"middle\">%d</text>\n",
                     p.px(k), p.y0 + p.h + 13, k);
    }
    std::fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n",
                 p.px(90), p.y0, p.px(90), p.y0 + p.h);
}

void draw_curve(std::FILE* f, const panel& p, const std::vector<double>& theta, const std::vector<double>& v,
                const char* color, double width, const char* dash) {
    std::fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"%.1f\" stroke-linejoin=\"round\"%s%s%s points=\"",
                 color, width, *dash ? " stroke-dasharray=\"" : "", dash, *dash ? "\"" : "");
    for (std::size_t k = 0; k < theta.size(); ++k) std::fprintf(f, "%.1f,%.1f ", p.px(theta[k]), p.py(v[k]));
    std::fprintf(f, "\"/>\n");
}

bool write_svg(const char* path) {
    std::FILE* f = std::fopen(path, "w");
    if (!f) return false;
    const std::vector<double> theta = path_samples();
    const double misses[3] = {2, 10, 30};  // d, degrees
    const char* colors[3] = {"#D55E00", "#0072B2", "#009E73"};
    const double width = 820, height = 640;
    std::fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                    "font-family=\"Helvetica, Arial, sans-serif\">\n", width, height, width, height);
    std::fprintf(f, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    std::fprintf(f, "<text x=\"%.0f\" y=\"26\" font-size=\"18\" text-anchor=\"middle\" font-weight=\"bold\">"
                    "Gimbal lock: Euler angles of a smooth rotation past the lock</text>\n", width / 2);
    std::fprintf(f, "<text x=\"%.0f\" y=\"46\" font-size=\"12\" text-anchor=\"middle\" fill=\"#555\">R(\xCE\xB8) = "
                    "Rx(d) Ry(\xCE\xB8): constant speed about one fixed axis; at \xCE\xB8 = 90\xC2\xB0 the nose (body x) "
                    "passes d from the lock (pitch = 90\xC2\xB0)</text>\n", width / 2);
    std::fprintf(f, "<text x=\"%.0f\" y=\"63\" font-size=\"12\" text-anchor=\"middle\" fill=\"#555\">intrinsic z-y-x "
                    "(yaw, pitch, roll) by euler_from_quat, made continuous by euler_unwrap; x axes: \xCE\xB8 in "
                    "degrees</text>\n", width / 2);

    const panel yaw{70, 100, 320, 200, -180, 180}, pitch{470, 100, 320, 200, -90, 90}, roll{70, 370, 320, 200, -180, 180},
        qp{470, 370, 320, 200, -1, 1};
    draw_frame(f, yaw, "yaw (first angle)", 90, "degrees");
    draw_frame(f, pitch, "pitch (middle angle)", 45, "degrees");
    draw_frame(f, roll, "roll (third angle)", 90, "degrees");
    draw_frame(f, qp, "its quaternion (d = 2\xC2\xB0): smooth", 0.5, "components");
    double rates[3] = {};
    for (int i = 2; i >= 0; --i) {
        const double d = rad(misses[i]);
        std::vector<euler_angles<double>> e;
        for (const double t : theta) e.push_back(xform::euler_from_quat(order, path_rotation(d, rad(t))).angles);
        xform::euler_unwrap(order, e.data(), e.size());
        std::vector<double> a, b, c;
        for (const euler_angles<double>& x : e) {
            a.push_back(deg(x.first));
            b.push_back(deg(x.second));
            c.push_back(deg(x.third));
        }
        const double w = i == 0 ? 2.2 : 1.8;
        draw_curve(f, yaw, theta, a, colors[i], w, "");
        draw_curve(f, pitch, theta, b, colors[i], w, "");
        draw_curve(f, roll, theta, c, colors[i], w, "");
        // The steepest yaw, at theta = 90 degrees (central difference), against the body's rate 1.
        const double step = 1e-4;
        euler_angles<double> three[3] = {{}, {}, {}};
        for (int k = 0; k < 3; ++k)
            three[k] = xform::euler_from_quat(order, path_rotation(d, xform::half_pi_v<double> + (k - 1) * step)).angles;
        xform::euler_unwrap(order, three, 3);
        rates[i] = std::fabs(three[2].first - three[0].first) / (2 * step);
    }
    std::fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"252\" height=\"70\" fill=\"white\" fill-opacity=\"0.92\" "
                    "stroke=\"#ddd\"/>\n", yaw.x0 + yaw.w - 258, yaw.py(-90) - 33);
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11.5\" fill=\"#555\" text-anchor=\"end\">at \xCE\xB8 = "
                    "90\xC2\xB0 (the body turns 1\xC2\xB0 per degree):</text>\n", yaw.x0 + yaw.w - 6, yaw.py(-90) - 18);
    for (int i = 0; i < 3; ++i)
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11.5\" fill=\"%s\" text-anchor=\"end\">d = %.0f\xC2\xB0: "
                        "yaw turns %.1f\xC2\xB0 per degree</text>\n", yaw.x0 + yaw.w - 6, yaw.py(-90) + 18.0 * i, colors[i],
                     misses[i], rates[i]);
    // The quaternion components of the closest path: smooth.
    const char* comp_colors[4] = {"#E69F00", "#56B4E9", "#CC79A7", "#222"};
    const char* comp_dash[4] = {"", "", "6 3", "2 3"};
    for (int j = 0; j < 4; ++j) {
        std::vector<double> v;
        for (const double t : theta) v.push_back(path_rotation(rad(misses[0]), rad(t)).xyzw()[j]);
        draw_curve(f, qp, theta, v, comp_colors[j], 2, comp_dash[j]);
    }
    // Legends.
    for (int i = 0; i < 3; ++i) {
        const double lx = 70 + 150.0 * i, ly = 612;
        std::fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2.2\"/>\n", lx,
                     ly, lx + 30, ly, colors[i]);
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12.5\" fill=\"#222\">d = %.0f\xC2\xB0</text>\n", lx + 37,
                     ly + 4, misses[i]);
    }
    const char* comp_names[4] = {"x", "y", "z", "w"};
    for (int j = 0; j < 4; ++j) {
        const double lx = 470 + 80.0 * j, ly = 612;
        std::fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"%s%s%s/>\n", lx,
                     ly, lx + 30, ly, comp_colors[j], *comp_dash[j] ? " stroke-dasharray=\"" : "", comp_dash[j],
                     *comp_dash[j] ? "\"" : "");
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12.5\" fill=\"#222\">%s</text>\n", lx + 37, ly + 4,
                     comp_names[j]);
    }
    const bool ok = std::fprintf(f, "</svg>\n") > 0;
    return std::fclose(f) == 0 && ok;
}

} // namespace

int main(int argc, char** argv) {
    const char* svg_path = argc > 1 ? argv[1] : "gimbal_lock.svg";
    bool ok = true;
    const double tiny = 8 * std::numeric_limits<double>::epsilon();

    std::printf("Order intrinsic_zyx (yaw, pitch, roll) = Rz(yaw) Ry(pitch) Rx(roll)\n\n");

    // 1. Two different triples, one matrix.
    const euler_angles<double> e1 = from_degrees(30, 90, 10);
    const euler_angles<double> e2 = from_degrees(50, 90, 30);
    const xform::mat3d m1 = xform::euler_to_mat3(order, e1);
    const xform::mat3d m2 = xform::euler_to_mat3(order, e2);
    std::printf("(yaw, pitch, roll) = (30, 90, 10) degrees and (50, 90, 30) degrees:\n");
    print_matrix("R1", m1);
    print_matrix("R2", m2);
    std::printf("max |R1 - R2| = %.3g: the same rotation (yaw - roll = 20 degrees in both)\n\n", difference(m1, m2));
    ok = ok && difference(m1, m2) <= tiny;

    // 2. What extraction reports at the lock.
    const xform::euler_result<double> x = xform::euler_from_mat3(order, m1);
    std::printf("euler_from_mat3(R1): (%.6f, %.6f, %.6f) degrees\n", deg(x.angles.first), deg(x.angles.second),
                deg(x.angles.third));
    std::printf("    lock_measure = |cos pitch| = %.3g, gimbal_lock = %s\n", x.lock_measure, x.gimbal_lock ? "true" : "false");
    std::printf("    the split: first angle 0, the third carries the rest: (0, 90, -20) degrees\n");
    const double rebuilt = difference(xform::euler_to_mat3(order, x.angles), m1);
    std::printf("    rebuilt from those angles: max |R - R1| = %.3g\n\n", rebuilt);
    ok = ok && x.gimbal_lock && x.angles.first == 0 && std::fabs(deg(x.angles.third) + 20) < 1e-9 && rebuilt <= tiny;

    // 3. The lost degree of freedom: yaw and roll turned together change nothing.
    std::printf("Turning yaw and roll together by t at pitch = 90 degrees:\n");
    for (const double t : {0.0, 15.0, 45.0, 90.0, 170.0}) {
        const xform::mat3d mt = xform::euler_to_mat3(order, from_degrees(30 + t, 90, 10 + t));
        std::printf("    t = %5.1f: (yaw, roll) = (%5.1f, %5.1f), max |R(t) - R1| = %.3g\n", t, 30 + t, 10 + t, difference(mt, m1));
        ok = ok && difference(mt, m1) <= tiny;
    }
    const double yaw_only = difference(xform::euler_to_mat3(order, from_degrees(45, 90, 10)), m1);
    std::printf("    turning yaw alone by 15 degrees does change it: max |R - R1| = %.3f\n\n", yaw_only);
    ok = ok && yaw_only > 0.1;

    // 4. Away from the lock nothing is lost: 1e-6 rad short of 90 degrees the angles come back.
    const euler_angles<double> near{rad(30), xform::half_pi_v<double> - 1e-6, rad(10)};
    const xform::euler_result<double> y = xform::euler_from_quat(order, xform::euler_to_quat(order, near));
    std::printf("pitch = 90 degrees - 1e-6 rad: euler_from_quat gives (%.6f, 90 - %.3g rad, %.6f) degrees,\n", deg(y.angles.first),
                xform::half_pi_v<double> - y.angles.second, deg(y.angles.third));
    std::printf("    lock_measure = %.3g, gimbal_lock = %s\n", y.lock_measure, y.gimbal_lock ? "true" : "false");
    ok = ok && !y.gimbal_lock && std::fabs(y.lock_measure - 1e-6) < 1e-12;

    const bool drawn = write_svg(svg_path);
    std::printf("%s %s (Euler angles of a smooth path past the lock)\n", drawn ? "wrote" : "FAILED: could not write", svg_path);
    ok = ok && drawn;

    std::printf("\n%s\n", ok ? "all statements hold" : "SOMETHING DOES NOT HOLD");
    return ok ? 0 : 1;
}
