// xform: the matrix stack of the lecture's scene-graph traversal (slide 40: "apply node, draw
// children, undo node"; "requires a stack to implement undo"), as OpenGL's glPushMatrix /
// glPopMatrix kept it. `matrix_stack<T>` holds the current matrix on top of the saved ones:
// `push(m)` saves the top and makes it top * m (m applies first, in the frame of what is below),
// `pop()` restores the saved one: the undo. The bottom entry is the base (identity by default,
// `reset(base)` sets it) and is never popped.
//
// Storage grows on the heap through malloc; a push that cannot get memory returns false and
// changes nothing (no exceptions). pop() on the base returns false and changes nothing.
#ifndef XFORM_MATRIX_STACK_HPP
#define XFORM_MATRIX_STACK_HPP

#include <cstddef>

#include "detail/pod_array.hpp"
#include "mat.hpp"

XFORM_NAMESPACE_BEGIN

/// A stack of 4x4 matrices whose top is the product of everything pushed onto the base.
template <class T>
class matrix_stack {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");

public:
    using value_type = T;
    using matrix_type = mat4<T>;

    /// A stack holding only the identity base (allocates on the first push).
    matrix_stack() noexcept = default;

    /// The current matrix: base * m1 * m2 * ... of the matrices pushed and not popped.
    [[nodiscard]] const matrix_type& top() const noexcept { return depth_ == 0 ? base_ : levels_[depth_ - 1]; }
    /// The base, the bottom of the stack.
    [[nodiscard]] const matrix_type& base() const noexcept { return base_; }
    /// The number of pushes not yet popped (0: only the base).
    [[nodiscard]] std::size_t depth() const noexcept { return depth_; }
    /// The matrix at level k (0: the base, depth(): the top); the base for k > depth().
    [[nodiscard]] const matrix_type& at(std::size_t k) const noexcept {
        return k == 0 || k > depth_ ? base_ : levels_[k - 1];
    }

    /// Saves the top and makes it top * m (m applies first). False when memory runs out (the
    /// stack is then unchanged).
    [[nodiscard]] XFORM_INLINE bool push(const matrix_type& m) noexcept {
        if (depth_ == levels_.size() && !grow()) return false;
        levels_[depth_] = top() * m;
        ++depth_;
        return true;
    }
    /// Saves the top and makes it m itself (a precomputed product). False when memory runs out.
    [[nodiscard]] XFORM_INLINE bool push_replace(const matrix_type& m) noexcept {
        if (depth_ == levels_.size() && !grow()) return false;
        levels_[depth_] = m;
        ++depth_;
        return true;
    }
    /// Restores the matrix saved by the last push (the undo). False, with nothing changed, when
    /// only the base is left.
    bool pop() noexcept {
        if (depth_ == 0) return false;
        --depth_;
        return true;
    }
    /// Drops every push and sets the base.
    void reset(const matrix_type& base = matrix_type{}) noexcept {
        base_ = base;
        depth_ = 0;
    }
    /// Room for n pushes without allocating; false when memory runs out.
    [[nodiscard]] bool reserve(std::size_t n) noexcept {
        if (!levels_.try_reserve(n)) return false;
        if (levels_.size() < n) levels_.resize_within_capacity(n);
        return true;
    }

private:
    // One more level of storage: the rarely taken growth path of push and push_replace.
    bool grow() noexcept { return levels_.try_push_back(matrix_type{}); }

    matrix_type base_{};
    detail::pod_array<matrix_type> levels_;  // levels_[k] is level k + 1; size() is the high-water mark
    std::size_t depth_ = 0;
};

XFORM_NAMESPACE_END

#endif // XFORM_MATRIX_STACK_HPP
