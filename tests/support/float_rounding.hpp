// Helpers for the claims "each float component is the exact value rounded once" of the float
// paths that compute in double (the exponential maps, the SO(3) Jacobians, se3::exp): the float
// spacing, the error beyond a slack in ulps, |r|^2 as those paths form it, and rotation vectors
// over their polynomial domain |r|^2 <= 40.
#ifndef XFORM_TEST_FLOAT_ROUNDING_HPP
#define XFORM_TEST_FLOAT_ROUNDING_HPP

#include <cmath>
#include <vector>

#include <xform/vec.hpp>

#include "core_support.hpp"

namespace xt {

// The float spacing at |ref|: 2^(e - 24) for |ref| in [2^(e-1), 2^e), at least 2^-149.
inline ld float_ulp(ld ref) {
    int e = 0;
    static_cast<void>(std::frexp(ref, &e));
    return std::ldexp(1.0L, e - 24 < -149 ? -149 : e - 24);
}
// How far got is from ref beyond the slack, in ulps of ref: at most 0.5 when got is a value
// within `slack` of ref rounded once to float.
inline ld rounded_once_error(float got, ld ref, ld slack) {
    if (std::isnan(got)) return 1e30L;
    return (std::fabs(static_cast<ld>(got) - ref) - slack) / float_ulp(ref);
}
// |r|^2 as the functions form it: the float components in double, ((x^2 + y^2) + z^2).
inline double square_in_double(const xform::vec3f& r) {
    const double x = static_cast<double>(r.x), y = static_cast<double>(r.y), z = static_cast<double>(r.z);
    return (x * x + y * y) + z * z;
}
// Random directions times angles in [0, sqrt(40)]: uniform; 10^-k down to 1e-44 (subnormal
// components); pi (1 +- 2^-k) and 2 pi (1 +- 2^-k), and the floats nearest them; sqrt(40)
// (1 - 2^-k) and sqrt(40). Only those whose |r|^2 (formed in double) is at most 40 are kept:
// the polynomial path's domain.
inline std::vector<xform::vec3f> small_rotation_vectors(xt::rng& r) {
    std::vector<ld> angles;
    const ld top = std::sqrt(40.0L);
    for (int i = 0; i < 20000; ++i) angles.push_back(r.uniform(0, top));
    for (int k = 1; k <= 44; ++k) angles.push_back(std::pow(10.0L, -k));
    for (int k = 1; k <= 60; ++k) {
        angles.push_back(xt::rng::pi() * (1 + std::ldexp(1.0L, -k)));
        angles.push_back(xt::rng::pi() * (1 - std::ldexp(1.0L, -k)));
        angles.push_back(2 * xt::rng::pi() * (1 + std::ldexp(1.0L, -k)));
        angles.push_back(2 * xt::rng::pi() * (1 - std::ldexp(1.0L, -k)));
        angles.push_back(top * (1 - std::ldexp(1.0L, -k)));
    }
    angles.push_back(static_cast<ld>(static_cast<float>(xt::rng::pi())));
    angles.push_back(static_cast<ld>(static_cast<float>(2 * xt::rng::pi())));
    angles.push_back(top);
    std::vector<xform::vec3f> out;
    for (const ld a : angles)
        for (int j = 0; j < 6; ++j) {
            const lvec3 axis = j < 3 ? r.unit_vector() : lvec3{j == 3 ? 1.0L : 0.0L, j == 4 ? 1.0L : 0.0L, j == 5 ? 1.0L : 0.0L};
            const xform::vec3f v = xt::from_ld<float>(axis * a);
            if (square_in_double(v) <= 40.0) out.push_back(v);
        }
    return out;
}

} // namespace xt

#endif
