// xform internals: a growable array of trivially copyable elements whose allocation failure is a
// return value, not an exception (std::malloc / std::free underneath), for the containers
// (hierarchy.hpp, scene_graph.hpp) that promise "errors are return values" and must work with
// -fno-exceptions. Not a public API.
#ifndef XFORM_DETAIL_POD_ARRAY_HPP
#define XFORM_DETAIL_POD_ARRAY_HPP

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <type_traits>

#include "../config.hpp"

XFORM_NAMESPACE_BEGIN
namespace detail {

/// A vector of trivially copyable T with fallible growth: `try_reserve` and `try_push_back`
/// return false (and change nothing) when memory runs out. Elements past size() are
/// uninitialized. Move-only; `try_copy_from` copies.
template <class T>
class pod_array {
    static_assert(std::is_trivially_copyable_v<T>, "xform: pod_array holds trivially copyable types");
    static_assert(alignof(T) <= alignof(std::max_align_t), "xform: pod_array relies on malloc's alignment");

public:
    pod_array() noexcept = default;
    ~pod_array() { std::free(data_); }
    pod_array(const pod_array&) = delete;
    pod_array& operator=(const pod_array&) = delete;
    pod_array(pod_array&& o) noexcept : data_(o.data_), size_(o.size_), capacity_(o.capacity_) {
        o.data_ = nullptr;
        o.size_ = o.capacity_ = 0;
    }
    pod_array& operator=(pod_array&& o) noexcept {
        if (this != &o) {
            std::free(data_);
            data_ = o.data_;
            size_ = o.size_;
            capacity_ = o.capacity_;
            o.data_ = nullptr;
            o.size_ = o.capacity_ = 0;
        }
        return *this;
    }

    [[nodiscard]] std::size_t size() const noexcept { return size_; }
    [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
    [[nodiscard]] T* data() noexcept { return data_; }
    [[nodiscard]] const T* data() const noexcept { return data_; }
    [[nodiscard]] T& operator[](std::size_t i) noexcept { return data_[i]; }
    [[nodiscard]] const T& operator[](std::size_t i) const noexcept { return data_[i]; }

    /// Capacity for at least n elements (growing geometrically); false when memory runs out,
    /// with the array unchanged.
    [[nodiscard]] bool try_reserve(std::size_t n) noexcept {
        // No object is larger than PTRDIFF_MAX bytes.
        constexpr std::size_t max_elements = static_cast<std::size_t>(std::numeric_limits<std::ptrdiff_t>::max()) / sizeof(T);
        if (n <= capacity_) return true;
        if (n > max_elements) return false;
        std::size_t grown = capacity_ + capacity_ / 2;
        if (grown < 8) grown = 8;
        if (grown > max_elements) grown = max_elements;
        const std::size_t target = grown > n ? grown : n;
        // malloc, copy, free rather than realloc: the old block stays owned until the new one is
        // filled, and GCC 12's -Wuse-after-free (at -O3) does not misread realloc's failure path.
        std::size_t cap = target;
        void* p = std::malloc(cap * sizeof(T));
        if (!p && target != n) {
            cap = n;
            p = std::malloc(cap * sizeof(T));
        }
        if (!p) return false;
        if (size_ != 0) std::memcpy(p, static_cast<const void*>(data_), size_ * sizeof(T));
        std::free(data_);
        data_ = static_cast<T*>(p);
        capacity_ = cap;
        return true;
    }
    /// Appends x; false when memory runs out, with the array unchanged.
    [[nodiscard]] bool try_push_back(const T& x) noexcept {
        if (size_ == capacity_ && !try_reserve(size_ + 1)) return false;
        std::memcpy(static_cast<void*>(data_ + size_), &x, sizeof(T));
        ++size_;
        return true;
    }
    /// Sets the size to n, which must not exceed capacity(); new elements are uninitialized.
    void resize_within_capacity(std::size_t n) noexcept {
        XFORM_ASSERT(n <= capacity_, "pod_array: resize beyond capacity");
        size_ = n <= capacity_ ? n : capacity_;
    }
    /// Sets the size to n and every element to x; false when memory runs out (array unchanged).
    [[nodiscard]] bool try_assign(std::size_t n, const T& x) noexcept {
        if (!try_reserve(n)) return false;
        for (std::size_t i = 0; i < n; ++i) std::memcpy(static_cast<void*>(data_ + i), &x, sizeof(T));
        size_ = n;
        return true;
    }
    /// A copy of o's elements; false when memory runs out (array unchanged).
    [[nodiscard]] bool try_copy_from(const pod_array& o) noexcept {
        if (this == &o) return true;
        if (!try_reserve(o.size_)) return false;
        if (o.size_ != 0) std::memcpy(static_cast<void*>(data_), o.data_, o.size_ * sizeof(T));
        size_ = o.size_;
        return true;
    }
    void pop_back() noexcept {
        if (size_ != 0) --size_;
    }
    void clear() noexcept { size_ = 0; }
    /// Releases the memory.
    void reset() noexcept {
        std::free(data_);
        data_ = nullptr;
        size_ = capacity_ = 0;
    }

private:
    T* data_ = nullptr;
    std::size_t size_ = 0;
    std::size_t capacity_ = 0;
};

} // namespace detail
XFORM_NAMESPACE_END

#endif // XFORM_DETAIL_POD_ARRAY_HPP
