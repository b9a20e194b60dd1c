// xform: printing. `operator<<` for every xform type, so that test failures and logs show
// values: vectors as (x, y, z), quaternions as quat(x=.., y=.., z=.., w=..) to make the storage
// order unmistakable, matrices row by row as [r0; r1; ...]. Uses the stream's precision.
#ifndef XFORM_IO_HPP
#define XFORM_IO_HPP

#include <ostream>

#include "angle.hpp"
#include "bounds.hpp"
#include "mat.hpp"
#include "quat.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {
template <class Os, class V>
Os& print_components(Os& os, const V& v) {
    os << '(';
    for (int i = 0; i < V::size; ++i) os << (i ? ", " : "") << v[i];
    return os << ')';
}
template <class Os, class M>
Os& print_rows(Os& os, const M& m) {
    os << '[';
    for (int r = 0; r < M::size; ++r) {
        for (int c = 0; c < M::size; ++c) os << (c ? ", " : "") << m.at(r, c);
        if (r + 1 < M::size) os << "; ";
    }
    return os << ']';
}
} // namespace detail

template <class C, class Tr, class T>
std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const vec2<T>& v) { return detail::print_components(os, v); }
template <class C, class Tr, class T>
std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const vec3<T>& v) { return detail::print_components(os, v); }
template <class C, class Tr, class T>
std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const vec4<T>& v) { return detail::print_components(os, v); }
template <class C, class Tr, class T>
std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const mat2<T>& m) { return detail::print_rows(os, m); }
template <class C, class Tr, class T>
std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const mat3<T>& m) { return detail::print_rows(os, m); }
template <class C, class Tr, class T>
std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const mat4<T>& m) { return detail::print_rows(os, m); }
template <class C, class Tr, class T>
std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const quat<T>& q) {
    return os << "quat(x=" << q.x << ", y=" << q.y << ", z=" << q.z << ", w=" << q.w << ')';
}
/// Boxes print as [lo .. hi].
template <class C, class Tr, class T>
std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const aabb<T>& b) {
    return os << '[' << b.lo << " .. " << b.hi << ']';
}
template <class C, class Tr, class T>
std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const aabb2<T>& b) {
    return os << '[' << b.lo << " .. " << b.hi << ']';
}
template <class C, class Tr, class T>
std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const rad<T>& a) { return os << a.value << " rad"; }
template <class C, class Tr, class T>
std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const deg<T>& a) { return os << a.value << " deg"; }

XFORM_NAMESPACE_END

#endif // XFORM_IO_HPP
