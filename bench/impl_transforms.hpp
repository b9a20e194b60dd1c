// xform benchmarks: the homogeneous transforms (products, inverses, point transform, axis
// rotations) of this binary's implementation.
#ifndef XFORM_BENCH_IMPL_TRANSFORMS_HPP
#define XFORM_BENCH_IMPL_TRANSFORMS_HPP

#include "impl.hpp"

#if defined(XFORM_BENCH_IMPL_XFORM)
#include "impl/xform_transforms.hpp"
#else
#include "impl/glm_transforms.hpp"
#endif

#endif // XFORM_BENCH_IMPL_TRANSFORMS_HPP
