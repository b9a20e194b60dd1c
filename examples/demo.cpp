// xform demo: a short tour of the conventions, printed. Built with warnings as errors and run by
// ctest (label `example`) and by scripts/bench.sh; it checks what it prints and exits non-zero
// if any check fails.
//
//   - angles are plain radians; 90_deg converts to them;
//   - quaternions compose like matrices: a * b applies b first;
//   - a quaternion rotates a vector actively (x' = q x q*);
//   - its matrix has the images of the axes as its columns (column-major, m[c] is column c);
//   - rotation vectors (axis * angle) go to quaternions and matrices and back (exp and log).
#include <xform/xform.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>

namespace {

int failures = 0;

void check(bool ok, const char* what) {
    std::cout << (ok ? "  [ok] " : "  [FAILED] ") << what << '\n';
    if (!ok) ++failures;
}

// For printing only: round-off below 1e-12 shown as 0 (so -1e-17 does not print as -0.000000).
double clean(double v) { return std::fabs(v) < 1e-12 ? 0.0 : v; }
xform::vec3d clean(const xform::vec3d& v) { return {clean(v.x), clean(v.y), clean(v.z)}; }
xform::mat3d clean(const xform::mat3d& m) { return {clean(m[0]), clean(m[1]), clean(m[2])}; }

} // namespace

int main() {
    using namespace xform::literals;
    using xform::mat3d;
    using xform::quatd;
    using xform::vec3d;

    std::cout << std::fixed << std::setprecision(6);

    // ---- angles -------------------------------------------------------------------------------
    const double right = 90_deg;  // a deg<double> converts to radians, and only to double
    std::cout << "90_deg is " << right << " rad (pi/2 = " << xform::half_pi_v<double> << ")\n";
    check(right == xform::half_pi_v<double>, "90_deg == pi/2 in double");

    // ---- composing rotations with quaternions ------------------------------------------------
    const vec3d x = vec3d::unit_x(), y = vec3d::unit_y(), z = vec3d::unit_z();
    const quatd about_x = xform::quat_from_axis_angle(x, 90_deg);
    const quatd about_z = xform::quat_from_axis_angle(z, 90_deg);
    const quatd both = about_z * about_x;  // applies about_x first, then about_z
    std::cout << "\nqz(90) = " << about_z << "\nqx(90) = " << about_x << "\nqz * qx = " << both << '\n';

    // ---- rotating a vector -----------------------------------------------------------------------
    // y --(x by 90)--> z --(z by 90)--> z.  x --(x by 90)--> x --(z by 90)--> y.
    const vec3d y_image = xform::rotate(both, y);
    const vec3d x_image = both * x;  // operator* is the group action, the same as rotate
    std::cout << "\n(qz * qx) rotates y to " << clean(y_image) << " and x to " << clean(x_image) << '\n';
    check(xform::approx_equal(y_image, z), "qz * qx takes y to z (x first: y -> z, then z stays)");
    check(xform::approx_equal(x_image, y), "qz * qx takes x to y (x stays, then x -> y)");
    check(xform::approx_equal(xform::rotate(about_x * about_z, x), z), "qx * qz takes x to z: order matters");

    // ---- to a matrix: the columns are the images of the axes -------------------------------
    const mat3d r = xform::to_mat3(both);
    std::cout << "\nto_mat3(qz * qx) = " << clean(r) << "  (printed row by row)\n";
    std::cout << "  column 0 = " << clean(r[0]) << " = image of x\n";
    std::cout << "  column 1 = " << clean(r[1]) << " = image of y\n";
    std::cout << "  column 2 = " << clean(r[2]) << " = image of z\n";
    check(xform::approx_equal(r[0], xform::rotate(both, x)) && xform::approx_equal(r[1], xform::rotate(both, y)) &&
              xform::approx_equal(r[2], xform::rotate(both, z)),
          "column c of to_mat3(q) is q applied to axis c");
    check(xform::approx_equal(r * vec3d(1, 2, 3), xform::rotate(both, vec3d(1, 2, 3))), "R * v == rotate(q, v)");
    check(xform::approx_equal(xform::to_mat3(about_z), xform::linear::rotation_z(90_deg)),
          "to_mat3(qz(90)) == linear::rotation_z(90_deg)");
    check(xform::approx_equal(xform::to_mat3(about_z) * xform::to_mat3(about_x), r),
          "matrices compose like the quaternions: R(qz) R(qx) == R(qz qx)");

    // ---- and back: matrix to quaternion ------------------------------------------------------
    const quatd back = xform::to_quat(r);
    std::cout << "\nto_quat(R) = " << back << "  (Shepperd; w >= 0)\n";
    check(xform::same_rotation(back, both), "to_quat(to_mat3(q)) is the same rotation as q");

    // ---- rotation vectors: exp and log ---------------------------------------------------------
    const vec3d rv = xform::rotation_vector(both);  // axis * angle
    std::cout << "\nrotation_vector(qz * qx) = " << rv << ", angle " << xform::length(rv) << " rad = "
              << xform::degrees(xform::length(rv)) << " deg about " << xform::normalize(rv) << '\n';
    check(std::fabs(xform::length(rv) - xform::radians(120.0)) < 1e-12,
          "qz(90) * qx(90) is a rotation by 120 deg (about (1, 1, 1)/sqrt 3)");
    check(xform::same_rotation(xform::quat_from_rotation_vector(rv), both), "exp(log(q)) == q");
    check(xform::approx_equal(xform::mat3_from_rotation_vector(rv), r), "mat3_from_rotation_vector(log(q)) == R(q)");

    std::cout << '\n' << (failures == 0 ? "demo: all checks passed\n" : "demo: CHECKS FAILED\n");
    return failures == 0 ? 0 : 1;
}
