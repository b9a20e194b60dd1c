// A tiny program that uses xform the way a consumer project does: through xform::xform only.
// Built by the packaging ctest cases against an installed package (consumer/) and through
// add_subdirectory (subdir_consumer/). Exits non-zero if a convention does not hold.
#include <xform/xform.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace {
bool near(double a, double b) { return std::fabs(a - b) <= 1e-12; }
}  // namespace

int main() {
    using namespace xform::literals;
    using xform::mat4d;
    using xform::quatd;
    using xform::vec3d;
    using xform::vec4d;

    // 90 degrees about z, built from its components (x, y, z, w): rotates x onto y.
    const double h = std::sqrt(0.5);
    const quatd q = quatd::from_xyzw(0.0, 0.0, h, h);
    const vec3d r = q * vec3d(1.0, 0.0, 0.0);

    // Column-major: column 3 of a translation is the translation; column vectors, M * v.
    mat4d m = mat4d::identity();
    m[3] = vec4d(1.0, 2.0, 3.0, 1.0);
    const vec4d p = m * vec4d(1.0, 0.0, 0.0, 1.0);

    const double right_angle = 90_deg;  // an angle is a plain double in radians

    std::cout << "xform " << XFORM_VERSION_MAJOR << '.' << XFORM_VERSION_MINOR << '.' << XFORM_VERSION_PATCH
              << " (" << xform::simd_level_name << ")\n"
              << "q = " << q << "\nq * x = " << r << "\nm * (1,0,0,1) = " << p << '\n';

    const bool ok = near(r.x, 0.0) && near(r.y, 1.0) && near(r.z, 0.0) && near(p.x, 2.0) && near(p.y, 2.0) &&
                    near(p.z, 3.0) && near(p.w, 1.0) && near(right_angle, std::acos(-1.0) / 2);
    std::puts(ok ? "xform consumer: OK" : "xform consumer: FAILED");
    return ok ? 0 : 1;
}
