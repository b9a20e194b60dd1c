// xform benchmarks: the hierarchy adapter for xform: one xform::hierarchy<trs<T>> or
// hierarchy<mat4<T>>, driven through its public API (assign, set_local_bounds, set_local_at,
// update_worlds, update, update_all). See impl_hierarchy.hpp for the interface.
#ifndef XFORM_BENCH_IMPL_XFORM_HIERARCHY_HPP
#define XFORM_BENCH_IMPL_XFORM_HIERARCHY_HPP

#include <cstring>
#include <type_traits>
#include <vector>

#include <xform/hierarchy.hpp>

#include "../impl_hierarchy.hpp"

namespace bench::impl {

template <class T, hier_local K>
class hier_state {
public:
    using value_type = T;
    using local_type = std::conditional_t<K == hier_local::trs, xform::trs<T>, xform::mat4<T>>;
    using matrix_type = xform::mat4<T>;
    using box_type = xform::aabb<T>;
    static constexpr bool has_bounds = true;

    static local_type to_local(const hier_trs_pod& p) noexcept {
        if constexpr (K == hier_local::trs) {
            local_type l;
            l.translation = {c(p.t[0]), c(p.t[1]), c(p.t[2])};
            l.rotation = xform::quat<T>::from_xyzw(c(p.q.x), c(p.q.y), c(p.q.z), c(p.q.w));
            l.scale = {c(p.s[0]), c(p.s[1]), c(p.s[2])};
            return l;
        } else {
            const hier_m4_pod m = hier_matrix_of(p);
            local_type l(xform::uninit);
            for (int k = 0; k < 4; ++k) l[k] = {c(m.c[k][0]), c(m.c[k][1]), c(m.c[k][2]), c(m.c[k][3])};
            return l;
        }
    }

    const char* build(const std::uint32_t* parents, const local_type* locals, const hier_box_pod* boxes,
                      std::size_t n) {
        std::vector<xform::node_handle> handles(n);
        if (h_.assign(parents, locals, n, handles.data()) != xform::hierarchy_status::ok) return "assign refused";
        for (std::size_t i = 0; i < n; ++i) {
            const hier_box_pod& b = boxes[i];
            const box_type box = box_type::from_lo_hi({c(b.lo[0]), c(b.lo[1]), c(b.lo[2])},
                                                      {c(b.hi[0]), c(b.hi[1]), c(b.hi[2])});
            if (h_.set_local_bounds(handles[i], box) != xform::hierarchy_status::ok) return "set_local_bounds refused";
        }
        // The input is parent-first, so assign stores it as given: dense index = input index.
        for (std::size_t i = 0; i < n; ++i)
            if (h_.index_of(handles[i]) != i || h_.parent_indices()[i] != parents[i]) return "assign reordered the nodes";
        h_.update_all();
        return nullptr;
    }

    XFORM_BENCH_INLINE bool set_local(std::size_t i, const local_type& l) noexcept {
        return h_.set_local_at(i, l) == xform::hierarchy_status::ok;
    }
    /// The full recompute of the worlds: mark_all_dirty, then update_worlds (no bounds).
    XFORM_BENCH_INLINE std::size_t update_worlds_full() noexcept {
        h_.mark_all_dirty();
        return h_.update_worlds();
    }
    XFORM_BENCH_INLINE std::size_t update_worlds_dirty() noexcept { return h_.update_worlds(); }
    XFORM_BENCH_INLINE std::size_t update_full() noexcept { return h_.update_all(); }
    XFORM_BENCH_INLINE std::size_t update_dirty() noexcept { return h_.update(); }

    // The poison is written behind the hierarchy's back (its arrays are handed out const): only
    // before a full pass, which rewrites every world and every subtree box.
    void poison_worlds() noexcept { poison(const_cast<matrix_type*>(h_.world_matrices()), h_.size()); }
    void poison_bounds() noexcept { poison(const_cast<box_type*>(h_.subtree_bounds_array()), h_.size()); }

    const T* world(std::size_t i) const noexcept { return h_.world_matrices()[i].data(); }
    void bounds(std::size_t i, T out[6]) const noexcept {
        const box_type& b = h_.subtree_bounds_array()[i];
        std::memcpy(out, b.data(), 6 * sizeof(T));
    }
    const void* world_address() const noexcept { return h_.world_matrices(); }
    std::size_t size() const noexcept { return h_.size(); }

    /// The cached worlds (and subtree bounds) against update_all on a copy, bitwise.
    const char* verify(bool with_bounds) const {
        xform::hierarchy<local_type> fresh;
        if (fresh.copy_from(h_) != xform::hierarchy_status::ok) return "copy_from refused";
        fresh.update_all();
        const std::size_t n = h_.size();
        if (std::memcmp(fresh.world_matrices(), h_.world_matrices(), n * sizeof(matrix_type)) != 0)
            return "worlds differ from update_all's";
        if (with_bounds && std::memcmp(fresh.subtree_bounds_array(), h_.subtree_bounds_array(), n * sizeof(box_type)) != 0)
            return "subtree bounds differ from update_all's";
        return nullptr;
    }

private:
    static T c(double v) noexcept { return static_cast<T>(v); }
    xform::hierarchy<local_type> h_;
};

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_XFORM_HIERARCHY_HPP
