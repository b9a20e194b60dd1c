// xform benchmarks: the hierarchy adapter for GLM (plain and SIMD): the arrays a GLM user keeps
// for a flat hierarchy (parent indices, locals, worlds, a dirty flag per node) in std::vector,
// and the loops such a user writes over them. See impl_hierarchy.hpp for the interface.
//
//   full:  world[i] = parent[i] == root ? L(i) : world[parent[i]] * L(i), for i in order, where
//          L(i) is the local matrix, or, from TRS locals, the matrix GLM users build:
//          glm::translate(I, t) * glm::mat4_cast(q) * glm::scale(I, s).
//   dirty: a flag propagate pass (dirty[i] |= dirty[parent[i]], in order), then the full
//          loop's body for the flagged nodes only, clearing their flags.
#ifndef XFORM_BENCH_IMPL_GLM_HIERARCHY_HPP
#define XFORM_BENCH_IMPL_GLM_HIERARCHY_HPP

#include <cstring>
#include <type_traits>
#include <vector>

#include <glm/ext/matrix_transform.hpp>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "../impl_hierarchy.hpp"

namespace bench::impl {

/// A TRS as GLM users keep one.
template <class T>
struct glm_trs {
    glm::vec<3, T> t;
    glm::qua<T> q;
    glm::vec<3, T> s;
};

template <class T, hier_local K>
class hier_state {
public:
    using value_type = T;
    using matrix_type = glm::mat<4, 4, T>;
    using local_type = std::conditional_t<K == hier_local::trs, glm_trs<T>, matrix_type>;
    static constexpr bool has_bounds = false;

    static local_type to_local(const hier_trs_pod& p) noexcept {
        if constexpr (K == hier_local::trs) {
            local_type l;
            l.t = glm::vec<3, T>(c(p.t[0]), c(p.t[1]), c(p.t[2]));
            l.q.x = c(p.q.x);  // by named fields, never through GLM's w-first constructor
            l.q.y = c(p.q.y);
            l.q.z = c(p.q.z);
            l.q.w = c(p.q.w);
            l.s = glm::vec<3, T>(c(p.s[0]), c(p.s[1]), c(p.s[2]));
            return l;
        } else {
            const hier_m4_pod m = hier_matrix_of(p);
            local_type l(T(1));
            for (int k = 0; k < 4; ++k)
                for (int r = 0; r < 4; ++r) l[k][r] = c(m.c[k][r]);
            return l;
        }
    }

    const char* build(const std::uint32_t* parents, const local_type* locals, const hier_box_pod* /*boxes*/,
                      std::size_t n) {
        parent_.assign(parents, parents + n);
        local_.assign(locals, locals + n);
        world_.assign(n, matrix_type(T(1)));
        dirty_.assign(n, std::uint8_t{0});
        update_worlds_full();
        return nullptr;
    }

    XFORM_BENCH_INLINE bool set_local(std::size_t i, const local_type& l) noexcept {
        local_[i] = l;
        dirty_[i] = 1;
        return true;
    }
    XFORM_BENCH_INLINE std::size_t update_worlds_full() noexcept {
        return full_loop(parent_.data(), local_.data(), world_.data(), world_.size());
    }
    XFORM_BENCH_INLINE std::size_t update_worlds_dirty() noexcept {
        const std::size_t n = world_.size();
        const std::uint32_t* parent = parent_.data();
        const local_type* local = local_.data();
        matrix_type* world = world_.data();
        std::uint8_t* dirty = dirty_.data();
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t p = parent[i];
            if (p != kHierRoot && dirty[p]) dirty[i] = 1;
        }
        std::size_t count = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (!dirty[i]) continue;
            dirty[i] = 0;
            const std::uint32_t p = parent[i];
            const matrix_type l = matrix_of(local[i]);
            world[i] = p == kHierRoot ? l : world[p] * l;
            ++count;
        }
        return count;
    }
    std::size_t update_full() noexcept = delete;   // GLM computes no bounds
    std::size_t update_dirty() noexcept = delete;

    void poison_worlds() noexcept { poison(world_.data(), world_.size()); }
    void poison_bounds() noexcept {}

    const T* world(std::size_t i) const noexcept { return &world_[i][0][0]; }
    void bounds(std::size_t, T*) const noexcept {}
    const void* world_address() const noexcept { return world_.data(); }
    std::size_t size() const noexcept { return world_.size(); }

    /// The worlds against the full loop into a fresh array, bitwise.
    const char* verify(bool /*with_bounds*/) const {
        std::vector<matrix_type> fresh(world_.size());
        full_loop(parent_.data(), local_.data(), fresh.data(), fresh.size());
        if (std::memcmp(fresh.data(), world_.data(), fresh.size() * sizeof(matrix_type)) != 0)
            return "worlds differ from the full loop's";
        return nullptr;
    }

private:
    static T c(double v) noexcept { return static_cast<T>(v); }
    static XFORM_BENCH_INLINE matrix_type matrix_of(const glm_trs<T>& l) noexcept {
        const matrix_type I(T(1));
        return glm::translate(I, l.t) * glm::mat4_cast(l.q) * glm::scale(I, l.s);
    }
    static XFORM_BENCH_INLINE const matrix_type& matrix_of(const matrix_type& l) noexcept { return l; }
    static XFORM_BENCH_INLINE std::size_t full_loop(const std::uint32_t* parent, const local_type* local,
                                                    matrix_type* world, std::size_t n) noexcept {
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t p = parent[i];
            const matrix_type l = matrix_of(local[i]);
            world[i] = p == kHierRoot ? l : world[p] * l;
        }
        return n;
    }

    std::vector<std::uint32_t> parent_;
    std::vector<local_type> local_;
    std::vector<matrix_type> world_;
    std::vector<std::uint8_t> dirty_;
};

} // namespace bench::impl

#endif // XFORM_BENCH_IMPL_GLM_HIERARCHY_HPP
