// xform benchmarks: selects the implementation adapter of this binary (one per binary).
#ifndef XFORM_BENCH_IMPL_HPP
#define XFORM_BENCH_IMPL_HPP

#if defined(XFORM_BENCH_IMPL_XFORM)
#include "impl/xform.hpp"
#elif defined(XFORM_BENCH_IMPL_GLM) || defined(XFORM_BENCH_IMPL_GLM_SIMD)
#include "impl/glm.hpp"
#else
#error "define one of XFORM_BENCH_IMPL_XFORM, XFORM_BENCH_IMPL_GLM, XFORM_BENCH_IMPL_GLM_SIMD"
#endif

namespace bench {
/// Conversions as function objects, for the harness templates.
struct to_impl_fn {
    template <class P>
    auto operator()(const P& p) const noexcept { return impl::to_impl(p); }
};
struct to_pod_fn {
    template <class T>
    auto operator()(const T& t) const noexcept { return impl::to_pod(t); }
};
} // namespace bench

#endif // XFORM_BENCH_IMPL_HPP
