// xform benchmarks: the Lie group and quaternion exp/log/pow ops of this binary's
// implementation, and the conversions bench_lie.cpp uses.
#ifndef XFORM_BENCH_IMPL_LIE_HPP
#define XFORM_BENCH_IMPL_LIE_HPP

#include "impl.hpp"

#if defined(XFORM_BENCH_IMPL_XFORM)
#include "impl/xform_lie.hpp"
#else
#include "impl/glm_lie.hpp"
#endif

namespace bench {
/// Conversions as function objects, declared after the Lie adapter's own overloads (to_impl_fn
/// and to_pod_fn of impl.hpp see only the core adapter's): to_impl / to_pod, and to_impl_d, the
/// double precision types of the same inputs.
struct lie_to_impl_fn {
    template <class P>
    auto operator()(const P& p) const noexcept { return impl::to_impl(p); }
};
struct lie_to_impl_d_fn {
    template <class P>
    auto operator()(const P& p) const noexcept { return impl::to_impl_d(p); }
};
struct lie_to_pod_fn {
    template <class T>
    auto operator()(const T& t) const noexcept { return impl::to_pod(t); }
};
} // namespace bench

#endif // XFORM_BENCH_IMPL_LIE_HPP
