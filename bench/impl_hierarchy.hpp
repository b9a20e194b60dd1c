// xform benchmarks: the hierarchy adapters (bench_hierarchy.cpp) and the plain data they are
// built from. Each adapter is a class template `impl::hier_state<T, hier_local>` holding one
// hierarchy (xform: xform::hierarchy<trs<T>> or <mat4<T>>; GLM: the arrays a GLM user keeps,
// parents, locals, worlds and dirty flags, and the loops over them), with the same interface:
//
//   to_local(pod)           the local transform of the adapter's type, from the plain data
//   build(parents, locals, boxes, n)   nullptr on success, else what failed
//   set_local(i, local)     writes node i's local and marks it dirty; false if refused
//   update_worlds_full()    every world recomputed (GLM: the plain loop)           [timed]
//   update_worlds_dirty()   the worlds of the dirty nodes and their descendants    [timed]
//   update_full(), update_dirty()  the same, with the subtree bounds (xform only)  [timed]
//   poison_worlds(), poison_bounds()   all bits set (NaN) in the outputs (before a full pass)
//   world(i), bounds(i, out)   node i's world matrix (16 values, column-major), subtree box
//   verify(with_bounds)     nullptr when the cached results equal a full recompute bitwise
#ifndef XFORM_BENCH_IMPL_HIERARCHY_HPP
#define XFORM_BENCH_IMPL_HIERARCHY_HPP

#include <cstddef>
#include <cstdint>

#include "bench_common.hpp"

namespace bench {

/// Which local transforms a hierarchy holds.
enum class hier_local { trs, mat4 };

/// A root's parent index (xform::no_index).
inline constexpr std::uint32_t kHierRoot = 0xffffffffu;

/// A local TRS in double: x -> t + R(q) (s (*) x), q = (x, y, z, w) a unit quaternion.
struct hier_trs_pod {
    double t[3];
    dq q;
    double s[3];
};
/// A 4x4 matrix in double, c[column][row].
struct hier_m4_pod {
    double c[4][4];
};
/// A local box in double.
struct hier_box_pod {
    double lo[3], hi[3];
};

/// The matrix of a TRS, [R diag(s), t; 0 1], computed in double (rounded once by the adapters).
inline hier_m4_pod hier_matrix_of(const hier_trs_pod& l) noexcept {
    double R[3][3];
    rotation_matrix_d(l.q, R);
    hier_m4_pod m{};
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) m.c[c][r] = R[c][r] * l.s[c];
        m.c[c][3] = 0.0;
    }
    for (int r = 0; r < 3; ++r) m.c[3][r] = l.t[r];
    m.c[3][3] = 1.0;
    return m;
}

} // namespace bench

#if defined(XFORM_BENCH_IMPL_XFORM)
#include "impl/xform_hierarchy.hpp"
#else
#include "impl/glm_hierarchy.hpp"
#endif

#endif // XFORM_BENCH_IMPL_HIERARCHY_HPP
