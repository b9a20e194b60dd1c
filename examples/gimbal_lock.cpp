// Gimbal lock, shown with xform's Euler angles (the lecture, slides 15-17).
//
// intrinsic z-y-x (yaw, pitch, roll) is Rz(yaw) * Ry(pitch) * Rx(roll): the lecture's Rz Ry Rx.
// At pitch = 90 degrees the first and last axes line up: Rz(a) Ry(90) Rx(c) = Rz(a - c) Ry(90),
// so only yaw - roll is determined. This program prints two different triples with the same
// matrix, what extraction reports there (the lock measure, the flag, the split it chooses), and
// the lost degree of freedom: turning yaw and roll together leaves the rotation unchanged.
// Exits 0 when every statement it prints holds.
#include <cmath>
#include <cstdio>
#include <limits>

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

} // namespace

int main() {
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

    std::printf("\n%s\n", ok ? "all statements hold" : "SOMETHING DOES NOT HOLD");
    return ok ? 0 : 1;
}
