// xform benchmarks: the rotation conversions of this binary's implementation.
#ifndef XFORM_BENCH_IMPL_ROTATION_HPP
#define XFORM_BENCH_IMPL_ROTATION_HPP

#include "impl.hpp"

#if defined(XFORM_BENCH_IMPL_XFORM)
#include "impl/xform_rotation.hpp"
#else
#include "impl/glm_rotation.hpp"
#endif

#endif // XFORM_BENCH_IMPL_ROTATION_HPP
