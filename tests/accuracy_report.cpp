// Writes docs/accuracy.md: the worst case per regime of every conversion (the rotation core,
// Euler angles, Lie tools, interpolation, two-vector rotations, rotation matrices, means and
// transforms), for xform and GLM, float and double, from the same sweeps that
// tests/test_{rotation,euler,lie,interp,transform}_accuracy.cpp assert.
// Run: cmake --build build --target accuracy_md
// The committed docs/accuracy.md is generated from a plain default configure (`cmake -S . -B build
// -G Ninja`, no flags: the default compiler, no optimization or -march flags, so no FMA
// contraction); other configurations give slightly different figures, all within the bounds.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "euler_accuracy.hpp"
#include "interp_accuracy.hpp"
#include "lie_accuracy.hpp"
#include "rotation_accuracy.hpp"
#include "transform_accuracy.hpp"

namespace {

std::string fmt(const xt::acc::worst& w, bool glm, long double bound = -1) {
    const long double v = glm ? w.glm : w.xform;
    if (glm && !w.has_glm) return "n/a";
    if (v != v) return "**NaN**";
    char buf[64];
    if (v < 1e4L)
        std::snprintf(buf, sizeof buf, "%.2f", static_cast<double>(v));
    else
        std::snprintf(buf, sizeof buf, "%.2g", static_cast<double>(v));
    // an xform figure above its bound: a known violation (its assertion disabled, see the test)
    if (!glm && bound >= 0 && v > bound) return std::string("**") + buf + " (over)**";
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
std::vector<xt::acc::row> rotation_rows() {
    std::vector<xt::acc::row> rows = xt::acc::measure_rotation_core<T>();
    const std::vector<xt::acc::row> euler = xt::acc::measure_euler<T>();
    rows.insert(rows.end(), euler.begin(), euler.end());
    const std::vector<xt::acc::row> lie = xt::acc::measure_lie<T>();
    rows.insert(rows.end(), lie.begin(), lie.end());
    return rows;
}

// One table: the float rows f and the double rows d of the same sweeps, in the same order.
void table(std::ostream& os, const std::vector<xt::acc::row>& f, const std::vector<xt::acc::row>& d) {
    os << "| conversion | metric | bound | regime | float | double | GLM float | GLM double |\n"
          "|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < f.size() && i < d.size(); ++i) {
        os << "| " << cell(f[i].conversion) << " | " << cell(f[i].metric) << " | " << static_cast<double>(f[i].bound_eps) << " | "
           << cell(f[i].regime) << " | " << fmt(f[i].w, false, f[i].bound_eps) << " | " << fmt(d[i].w, false, d[i].bound_eps)
           << " | " << fmt(f[i].w, true) << " | " << fmt(d[i].w, true) << " |\n";
    }
}

} // namespace

int main(int argc, char** argv) {
    const auto f = rotation_rows<float>();
    const auto d = rotation_rows<double>();
    std::ostringstream os;
    os << 
          "# Accuracy\n"
          "\n"
          "The measured worst case of every conversion, per input regime, for xform and for GLM 0.9.9.8,\n"
          "in float and in double. This file is generated from the same seeded sweeps that the conformance suite asserts\n"
          "(tests/test_rotation_accuracy.cpp, tests/test_euler_accuracy.cpp, tests/test_lie_accuracy.cpp,\n"
          "tests/test_interp_accuracy.cpp, tests/test_transform_accuracy.cpp); do not edit it by hand.\n"
          "\n"
          "Regenerate: `cmake --build build --target accuracy_md` (tests/accuracy_report.cpp writes this file)\n"
          "from a plain default configure (`cmake -S . -B build -G Ninja`, no flags: the default compiler\n"
          "without optimization or -march flags, so no FMA contraction), the configuration the committed\n"
          "file comes from; other configurations give slightly different figures, all within the bounds.\n"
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
          "\n";
    table(os, f, d);
    os << "\n"
          "### Interpolation\n"
          "\n"
          "Interpolation (tests/support/interp_accuracy.hpp, asserted by tests/test_interp_accuracy.cpp).\n"
          "Pairs: q0 random, q1 = q0 times a rotation by an angle of the regime about a random axis, every other\n"
          "one negated (both sides of the shortest-path flip), both rounded; t in {0, 1, 1/2, 1/4, 3/4, 1/3, 0.9,\n"
          "-0.1, 1.1}; the norm rows for t in [0, 1] only (an extrapolated result inherits the inputs' own\n"
          "norm error, amplified by |1 - t| + |t|). References, in long double on the rounded inputs: slerp\n"
          "and slerp_long, the slerp of the aligned (slerp) or given (slerp_long) arc (tests/support/slerp_reference.hpp);\n"
          "nlerp, its definition normalize((1 - t) q0 + t q1'); squad_intermediate,\n"
          "q exp(-(log(q^-1 q_next) + log(q^-1 q_prev)) / 4), and squad, slerp(slerp(q0, q1, t), slerp(s0, s1, t),\n"
          "2 t (1 - t)) on the aligned arcs with xform's rounded intermediate points, on chains of keys whose steps\n"
          "have the regime's angle (at most 2.5 rad); the C2 rotation spline, 8 keys 0.5 to 2 s apart, each\n"
          "segment evaluated at 9 times against q0 exp(c1 tau + c2 tau^2 + c3 tau^3) on its rounded coefficients,\n"
          "relative to 1 + |c1| tau + |c2| tau^2 + |c3| tau^3 (the doc comment's scale); ScLERP, the screw\n"
          "a exp(t log(a^-1 b')) (SE(3) exp and log of tests/support/lie_reference.hpp), translations of 1e-3,\n"
          "1 and 100; the blends, normalize of the (weighted) sum with xform's normalize (the dual part made\n"
          "orthogonal to the real one). The bound is the one the function's own conformance test asserts (the\n"
          "doc comments give measured figures, a little lower, named in the support header), else one from\n"
          "the formula (nlerp; stated in the support header).\n"
          "GLM: `glm::slerp` (which flips too); `glm::mix` (which does not: against slerp_long's reference);\n"
          "`normalize(lerp(q0, q1', t))` for nlerp (t in [0, 1]: `glm::lerp` asserts it); `glm::intermediate`\n"
          "and `glm::squad` on the same sign-aligned inputs, up to sign; `normalize(lerp(a, b, t))` of\n"
          "gtx/dual_quaternion for the blend, whose normalize only divides by |real| (the dual part's\n"
          "component along real, which no point sees, is removed in long double before comparing); GLM has\n"
          "no ScLERP and no rotation spline. A figure marked (over) would exceed its bound: the tests fail\n"
          "on it (none is).\n"
          "\n";
    table(os, xt::acc::measure_interp<float>(), xt::acc::measure_interp<double>());
    os << "\n"
          "### Two-vector rotations, swing-twist, rotation matrices, means and transforms\n"
          "\n"
          "Sweeps in tests/support/transform_accuracy.hpp, asserted by tests/test_transform_accuracy.cpp. References in\n"
          "long double on the rounded inputs. `rotation_between(a, b)`: b is a turned by the regime's angle\n"
          "about a perpendicular axis, |a| and |b| in 0.5 .. 2 (or 1e-10 .. 1e10); against a_hat, b_hat and\n"
          "atan2(|a x b|, a . b); GLM `glm::rotation(normalize(a), normalize(b))`. Swing-twist: against its\n"
          "definition, twist = ((v . n) n, w) / |(v . n, w)| with w >= 0 and swing = q conj(twist); the parts'\n"
          "errors times h = |(v . n, w)| / |q| (1 / h conditions the split; tests/test_swing_twist.cpp).\n"
          "`nearest_rotation`: against the long double polar factor (Newton's iteration; for det < 0 the\n"
          "least-stretched direction flipped), the distance in units of its condition number\n"
          "kappa = 2 sigma_1 / (sigma_2 +- sigma_3); GLM's nearest equivalent, `glm::orthonormalize`, is a one-pass\n"
          "Gram-Schmidt and not the nearest rotation (its distance column is that method's error, not\n"
          "rounding; for reflections it keeps det = -1, so only its orthogonality is shown, in the Gram-Schmidt\n"
          "row). `rotation_axis`: the rotation core's regimes and axes (the identity left out: it has no axis),\n"
          "against the axis of the long double Shepperd quaternion of the rounded matrix (up to sign near and at\n"
          "pi), the axis error weighted by sin(theta / 2), which conditions it; GLM: the axis of `axisAngle`.\n"
          "Means of 8 rotations with normal spread per axis and random weights: `mean_rotation` against the top\n"
          "eigenvector of sum w_i q_i q_i^T (long double Jacobi), times the gap (lambda_1 - lambda_2) / trace;\n"
          "`mean_rotation_geodesic` against a long double Karcher iteration. Inverses: forward error and\n"
          "residual in units of cond_inf(A) eps against the long double Gauss-Jordan inverse of the rounded matrix\n"
          "(tests/support/ref4.hpp); the ill-conditioned class through `try_inverse` (Gauss-Jordan with\n"
          "pivoting): `inverse` is the adjugate, as `glm::inverse` (GLM's column there), and documented only to\n"
          "cond 1e3; GLM `glm::affineInverse` for the affine and rigid inverses (GLM has no rigid inverse).\n"
          "`decompose`: random TRS + shear (half with det < 0), against the long double two-pass Gram-Schmidt\n"
          "of the rounded linear part; scale and shear per kappa = max_j |column j| / |scale j|; GLM\n"
          "`glm::decompose` on the det > 0 half (|scale|, the magnitudes of its skew (yz, xz, xy)), samples where\n"
          "it returns false (its absolute |det| < eps test, docs/glm.md) left out; GLM has no recompose. TRS:\n"
          "[R diag(s), t; 0 1], points t + R (s p) and normals R (n / s); GLM translate * mat4_cast * scale, that\n"
          "matrix times (p, 1), and transpose(inverse(mat3(M))) n. Dual quaternions: from a rigid transform\n"
          "against (q, (t, 0) q / 2), back against normalize(real) and 2 vec(dual conj(real)) / |real|^2 of the\n"
          "rounded dual quaternion; GLM `tdualquat(q, t)` and `dq * p`. Bounds: those the function's own\n"
          "conformance test asserts (tests/test_frame.cpp, test_swing_twist.cpp, test_average.cpp,\n"
          "test_inverse.cpp, test_decompose.cpp, test_dual_quat.cpp; the doc comments give measured figures,\n"
          "a little lower, named in the support header), ALGORITHMS.md's demanded bounds (rotation_between,\n"
          "orthogonality), else from the formula (rotation_axis, affine and rigid inverses, TRS; stated in\n"
          "the support header).\n"
          "\n";
    table(os, xt::acc::measure_transform<float>(), xt::acc::measure_transform<double>());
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
