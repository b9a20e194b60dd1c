// xform benchmarks: the Euler angle conversions of this binary's implementation.
#ifndef XFORM_BENCH_IMPL_EULER_HPP
#define XFORM_BENCH_IMPL_EULER_HPP

#include "impl.hpp"

#if defined(XFORM_BENCH_IMPL_XFORM)
#include "impl/xform_euler.hpp"
#else
#include "impl/glm_euler.hpp"
#endif

#endif // XFORM_BENCH_IMPL_EULER_HPP
