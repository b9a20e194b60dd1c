// Test support for the affine-transform suites (test_affine.cpp, test_affine_reflection.cpp):
// exact entry-by-entry checks of the lecture's matrices and seeded random inputs (unit axes,
// general 4x4 matrices, affine transforms), on top of core_support.hpp and ref4.hpp.
#ifndef XFORM_TEST_AFFINE_SUPPORT_HPP
#define XFORM_TEST_AFFINE_SUPPORT_HPP

#include <array>
#include <cstddef>

#include "core_support.hpp"
#include "ref4.hpp"
#include "xform_test.hpp"

namespace xt {

/// Expects every entry of m to equal rows[r][c] exactly (the lecture's matrices, in math order).
template <class M, std::size_t N>
void expect_rows(const M& m, const std::array<std::array<typename M::value_type, N>, N>& rows) {
    static_assert(M::size == static_cast<int>(N), "size");
    for (int r = 0; r < M::size; ++r)
        for (int c = 0; c < M::size; ++c)
            EXPECT_EQ(m.at(r, c), rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]) << "row " << r << ", column " << c << "\n" << m;
}

/// A uniformly distributed unit 3-vector, rounded to T.
template <class T>
xform::vec3<T> random_unit_vec3(rng& r) {
    return from_ld<T>(r.unit_vector());
}

/// A random 4x4 with every entry in [-2, 2] (a general, non-affine matrix), rounded to T.
template <class T>
xform::mat4<T> random_mat4(rng& r) {
    return from_lmatn<T, 4>(random_lmatn<4>(r) * 2);
}

/// translation * rotation * non-uniform scale * shear, rounded to T: translation in [-10, 10),
/// a uniform rotation, scales in [0.1, 10), shear factors xy, zx, yz in [-0.8, 0.8).
template <class T>
xform::mat4<T> random_affine(rng& r) {
    xform::shear_factors<T> h;
    h.xy = static_cast<T>(r.uniform(-0.8L, 0.8L));
    h.zx = static_cast<T>(r.uniform(-0.8L, 0.8L));
    h.yz = static_cast<T>(r.uniform(-0.8L, 0.8L));
    return xform::translation(random_vec3<T>(r, -10, 10)) * xform::to_mat4(from_ld<T>(r.unit_quat())) *
           xform::scaling(random_vec3<T>(r, 0.1L, 10)) * xform::shearing(h);
}

} // namespace xt

#endif // XFORM_TEST_AFFINE_SUPPORT_HPP
