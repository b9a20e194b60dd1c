// Writes docs/accuracy.md: the worst case per regime of every rotation-core conversion, for
// xform and GLM, float and double, from the same sweeps that tests/test_rotation_accuracy.cpp
// asserts. Run: cmake --build build --target accuracy_md
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "euler_accuracy.hpp"
#include "lie_accuracy.hpp"
#include "rotation_accuracy.hpp"

namespace {

std::string fmt(const xt::acc::worst& w, bool glm) {
    const long double v = glm ? w.glm : w.xform;
    if (glm && !w.has_glm) return "n/a";
    if (v != v) return "**NaN**";
    char buf[64];
    if (v < 1e4L)
        std::snprintf(buf, sizeof buf, "%.2f", static_cast<double>(v));
    else
        std::snprintf(buf, sizeof buf, "%.2g", static_cast<double>(v));
    return buf;
}

// A table cell: '|' escaped so metric names such as |1 - |q|| keep the columns.
std::string cell(const std::string& text) {
    std::string out;
    for (const char c : text) {
        if (c == '|') out += '\\';
        out += c;
    }
    return out;
}

template <class T>
std::vector<xt::acc::row> all_rows() {
    std::vector<xt::acc::row> rows = xt::acc::measure_rotation_core<T>();
    const std::vector<xt::acc::row> euler = xt::acc::measure_euler<T>();
    rows.insert(rows.end(), euler.begin(), euler.end());
    const std::vector<xt::acc::row> lie = xt::acc::measure_lie<T>();
    rows.insert(rows.end(), lie.begin(), lie.end());
    return rows;
}

} // namespace

int main(int argc, char** argv) {
    const auto f = all_rows<float>();
    const auto d = all_rows<double>();
    std::ostringstream os;
    os << 
          "# Accuracy\n"
          "\n"
          "The measured worst case of every conversion, per input regime, for xform and for GLM 0.9.9.8,\n"
          "in float and in double. This file is generated from the same seeded sweeps that the conformance suite asserts\n"
          "(tests/test_rotation_accuracy.cpp, tests/test_euler_accuracy.cpp, tests/test_lie_accuracy.cpp); do not edit it by\n"
          "hand.\n"
          "\n"
          "Regenerate: `cmake --build build --target accuracy_md` (tests/accuracy_report.cpp writes this file)\n"
          "\n"
          "## How the figures are measured\n"
          "\n"
          "- **Units.** Every figure is in units of the tested type's epsilon: 2^-23 for float, 2^-52 for\n"
          "  double. A bound of 4 means 4 eps of the type in that column.\n"
          "- **Reference.** The same computation in long double (`__float128` where long double is not\n"
          "  enough), from the defining formula, evaluated on the *rounded* inputs: the float or double\n"
          "  values the tested code actually received. The figures measure the algorithm, not the rounding\n"
          "  of its input.\n"
          "- **Metrics** (each conversion states which it uses, in the `metric` column):\n"
          "  - *rotation distance*: the angle of `R_ref^T R`, computed robustly (atan2 of the skew and\n"
          "    symmetric parts, accurate near 0 and near pi);\n"
          "  - *quaternion distance up to sign*: `min(max|q_ref - q|, max|q_ref + q|)` (q and -q are the\n"
          "    same rotation);\n"
          "  - *unit norm error*: `|1 - |q||`;\n"
          "  - *orthogonality*: `max |(R^T R - I)_ij|`;\n"
          "  - *angle error*: the absolute error of a rotation angle, in radians / eps;\n"
          "  - *max entry error*: `max |R_ref - R|` over the entries.\n"
          "- **Regimes** are those of ALGORITHMS.md: angles 0, -0, denormal, 1e-20, 1e-8, sqrt(eps), 1e-4,\n"
          "  1e-2, generic, pi/2, pi - 1e-2 down to the T neighbours of pi, pi, beyond pi; coordinate,\n"
          "  diagonal and random axes; non-unit quaternions; NaN and infinity where a conversion documents\n"
          "  them. Each row is the worst case over one regime.\n"
          "- **bound** is the figure the conformance suite asserts (a test fails above it); the measured\n"
          "  columns are what the seeded sweep found. GLM columns use GLM's nearest equivalent function\n"
          "  (named in docs/glm.md, with the defects behind large figures); `n/a` where it has none.\n"
          "\n"
          "## Table\n"
          "\n"
          "Rotation core (tests/support/rotation_accuracy.hpp): each regime over 32 axes (the six signed\n"
          "coordinate axes, two diagonals, 24 random). GLM's nearest equivalents: exp is\n"
          "`angleAxis(|r|, r/|r|)` (NaN at 0, so not measured there), log is `axis(q) * angle(q)`,\n"
          "mat3 -> quat is `quat_cast`, mat3 -> axis-angle is `gtx/matrix_interpolation` `axisAngle`,\n"
          "quat -> mat3 is `mat3_cast`, rotate is `q * v`. Euler angles (tests/support/euler_accuracy.hpp):\n"
          "all 24 orders; GLM's column is its 12 `extractEulerAngle*` extractors and `eulerAngles(quat)`.\n"
          "Lie tools and quaternion exp / log / pow / sqrt (tests/support/lie_accuracy.hpp): the rotation\n"
          "core's regimes and axes, plus angles 4 and 2 pi - 0.1 beyond pi (quaternions with w < 0 for log,\n"
          "pow and sqrt) except for the inverse Jacobians and se3::log (domain up to pi); Jacobians as\n"
          "`max |J - J_ref| / max(1, max |J_ref|)`; SE(3) twists with |rho| about 1e-3, 1 and 1e3, every other\n"
          "one perpendicular to the axis (beyond pi, where J_l(phi) rho is ill-conditioned, the translation of\n"
          "se3::exp is relative to |rho|); quaternions of norm 1, 1 +- 1e-3, 1e-10 and 1e10 (exp: their\n"
          "logarithms), pow with t in {-1, 1/3, 1/2, 2, 0.1, -0.7}. GLM has no SO(3) or SE(3) Jacobians; its\n"
          "`glm::log(quat)` (ext/quaternion_exponential.hpp) is the same principal logarithm; its `exp` ignores\n"
          "w and its `pow` takes the long way for w < 0, so they are not compared.\n"
          "\n"
          "\n"
          "| conversion | metric | bound | regime | float | double | GLM float | GLM double |\n"
          "|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < f.size() && i < d.size(); ++i) {
        os << "| " << cell(f[i].conversion) << " | " << cell(f[i].metric) << " | " << static_cast<double>(f[i].bound_eps) << " | "
           << cell(f[i].regime) << " | " << fmt(f[i].w, false) << " | " << fmt(d[i].w, false) << " | " << fmt(f[i].w, true)
           << " | " << fmt(d[i].w, true) << " |\n";
    }
    const std::string text = os.str();
    if (argc > 1) {
        std::ofstream out(argv[1]);
        out << text;
        if (!out) {
            std::cerr << "cannot write " << argv[1] << "\n";
            return 1;
        }
        std::cout << "wrote " << argv[1] << "\n";
    } else {
        std::cout << text;
    }
    return 0;
}
