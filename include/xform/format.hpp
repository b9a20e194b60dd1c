// xform: std::format support. `std::formatter` specializations for the types io.hpp prints, in
// the same text: vectors as (x, y, z), quaternions as quat(x=.., y=.., z=.., w=..), matrices
// row by row as [r0; r1; ...], boxes as [lo .. hi], angles with their unit ("90 deg", "1.5 rad").
//
// Only where the standard library has <format>: C++20 with __cpp_lib_format (GCC 13's
// libstdc++, MSVC), or libc++ 16 and newer with its format library enabled (libc++ 16 needs
// -fexperimental-library and does not define __cpp_lib_format yet). Elsewhere (C++17, or
// libstdc++ 12, which has no <format>) this header declares nothing and XFORM_HAS_FORMAT is 0,
// so it can be included unconditionally. Not included by <xform/xform.hpp>: <format> is a costly
// header, so include <xform/format.hpp> where you format.
//
// The format spec is the standard one for a floating-point value and applies to each component
// (fill, alignment and width too, per component), with dynamic width and precision allowed:
//
//     std::format("{}", xform::vec3f{1, 2.5f, -3})        // "(1, 2.5, -3)"
//     std::format("{:.2f}", xform::vec3f{1, 2.5f, -3})    // "(1.00, 2.50, -3.00)"
//     std::format("{:.3}", xform::quatf())                // "quat(x=0, y=0, z=0, w=1)"
//
// An empty spec formats each component as `{:g}` (six significant digits), so
// `std::format("{}", x)` is exactly what `os << x` prints on a stream in its default state
// (precision 6, no flags); a stream with another precision or flags prints what `{:.Ng}` or `{:f}`
// would. (The standard `{}` of a bare float is the shortest round-trip form instead:
// std::format("{}", 1.0f / 3) is "0.33333334", xform's vec2f{1.0f / 3, 0} gives "(0.333333, 0)".)
// Both char and wchar_t format strings are supported.
#ifndef XFORM_FORMAT_HPP
#define XFORM_FORMAT_HPP

#include "config.hpp"

#if defined(__has_include)
#if __has_include(<version>)
#include <version>
#endif
#endif

/// 1 where this header defines the `std::formatter` specializations, 0 where it is empty.
#if defined(__cpp_lib_format) && __cpp_lib_format >= 201907L
#define XFORM_HAS_FORMAT 1
#elif defined(_LIBCPP_VERSION) && _LIBCPP_VERSION >= 160000 && __cplusplus >= 202002L &&            \
    !defined(_LIBCPP_HAS_NO_INCOMPLETE_FORMAT)
#define XFORM_HAS_FORMAT 1  // libc++ 16 with -fexperimental-library: <format> works, unannounced
#else
#define XFORM_HAS_FORMAT 0
#endif

#if XFORM_HAS_FORMAT

#include <format>
#include <string_view>

#include "angle.hpp"
#include "bounds.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "vec.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {

/// Writes the ASCII text `s` to `out` as CharT.
template <class CharT, class Out>
constexpr Out put_ascii(Out out, std::string_view s) {
    for (char c : s) *out++ = static_cast<CharT>(c);
    return out;
}

/// The per-component part of every xform formatter: a std::formatter<T, CharT> holding the
/// user's spec, or `g` where the spec is empty (operator<<'s default format).
template <class T, class CharT>
struct component_formatter {
    std::formatter<T, CharT> scalar;

    constexpr auto parse(std::basic_format_parse_context<CharT>& ctx) {
        auto it = ctx.begin();
        if (it == ctx.end() || *it == CharT('}')) {
            const CharT g_spec[] = {CharT('g'), CharT('}')};
            std::basic_format_parse_context<CharT> g_ctx(std::basic_string_view<CharT>(g_spec, 2));
            scalar.parse(g_ctx);
            return it;
        }
        return scalar.parse(ctx);
    }

    /// Formats `v` at `out` (which must be where `ctx` writes next) and returns the end.
    template <class Out, class Ctx>
    auto component(Out out, T v, Ctx& ctx) const {
        ctx.advance_to(out);
        return scalar.format(v, ctx);
    }

    /// (c0, c1, ...) for a vector.
    template <class V, class Ctx>
    auto components(typename Ctx::iterator out, const V& v, Ctx& ctx) const {
        out = put_ascii<CharT>(out, "(");
        for (int i = 0; i < V::size; ++i) {
            if (i) out = put_ascii<CharT>(out, ", ");
            out = component(out, v[i], ctx);
        }
        return put_ascii<CharT>(out, ")");
    }

    /// [m00, m01, ...; m10, ...] for a matrix, row by row.
    template <class M, class Ctx>
    auto rows(const M& m, Ctx& ctx) const {
        auto out = put_ascii<CharT>(ctx.out(), "[");
        for (int r = 0; r < M::size; ++r) {
            for (int c = 0; c < M::size; ++c) {
                if (c) out = put_ascii<CharT>(out, ", ");
                out = component(out, m.at(r, c), ctx);
            }
            if (r + 1 < M::size) out = put_ascii<CharT>(out, "; ");
        }
        return put_ascii<CharT>(out, "]");
    }

    /// [lo .. hi] for a box.
    template <class B, class Ctx>
    auto box(const B& b, Ctx& ctx) const {
        auto out = put_ascii<CharT>(ctx.out(), "[");
        out = components(out, b.lo, ctx);
        out = put_ascii<CharT>(out, " .. ");
        out = components(out, b.hi, ctx);
        return put_ascii<CharT>(out, "]");
    }
};

} // namespace detail

XFORM_NAMESPACE_END

/// `std::format` of a vec2: (x, y).
template <class T, class CharT>
struct std::formatter<xform::vec2<T>, CharT> : xform::detail::component_formatter<T, CharT> {
    template <class Ctx>
    auto format(const xform::vec2<T>& v, Ctx& ctx) const {
        return this->components(ctx.out(), v, ctx);
    }
};

/// `std::format` of a vec3: (x, y, z).
template <class T, class CharT>
struct std::formatter<xform::vec3<T>, CharT> : xform::detail::component_formatter<T, CharT> {
    template <class Ctx>
    auto format(const xform::vec3<T>& v, Ctx& ctx) const {
        return this->components(ctx.out(), v, ctx);
    }
};

/// `std::format` of a vec4: (x, y, z, w).
template <class T, class CharT>
struct std::formatter<xform::vec4<T>, CharT> : xform::detail::component_formatter<T, CharT> {
    template <class Ctx>
    auto format(const xform::vec4<T>& v, Ctx& ctx) const {
        return this->components(ctx.out(), v, ctx);
    }
};

/// `std::format` of a mat2: [m00, m01; m10, m11], row by row.
template <class T, class CharT>
struct std::formatter<xform::mat2<T>, CharT> : xform::detail::component_formatter<T, CharT> {
    template <class Ctx>
    auto format(const xform::mat2<T>& m, Ctx& ctx) const {
        return this->rows(m, ctx);
    }
};

/// `std::format` of a mat3: [r0; r1; r2], each row's elements separated by ", ".
template <class T, class CharT>
struct std::formatter<xform::mat3<T>, CharT> : xform::detail::component_formatter<T, CharT> {
    template <class Ctx>
    auto format(const xform::mat3<T>& m, Ctx& ctx) const {
        return this->rows(m, ctx);
    }
};

/// `std::format` of a mat4: [r0; r1; r2; r3], the translation in the last column.
template <class T, class CharT>
struct std::formatter<xform::mat4<T>, CharT> : xform::detail::component_formatter<T, CharT> {
    template <class Ctx>
    auto format(const xform::mat4<T>& m, Ctx& ctx) const {
        return this->rows(m, ctx);
    }
};

/// `std::format` of a quaternion: quat(x=.., y=.., z=.., w=..), in storage order.
template <class T, class CharT>
struct std::formatter<xform::quat<T>, CharT> : xform::detail::component_formatter<T, CharT> {
    template <class Ctx>
    auto format(const xform::quat<T>& q, Ctx& ctx) const {
        using xform::detail::put_ascii;
        auto out = put_ascii<CharT>(ctx.out(), "quat(x=");
        out = this->component(out, q.x, ctx);
        out = put_ascii<CharT>(out, ", y=");
        out = this->component(out, q.y, ctx);
        out = put_ascii<CharT>(out, ", z=");
        out = this->component(out, q.z, ctx);
        out = put_ascii<CharT>(out, ", w=");
        out = this->component(out, q.w, ctx);
        return put_ascii<CharT>(out, ")");
    }
};

/// `std::format` of a 3D box: [(lo) .. (hi)].
template <class T, class CharT>
struct std::formatter<xform::aabb<T>, CharT> : xform::detail::component_formatter<T, CharT> {
    template <class Ctx>
    auto format(const xform::aabb<T>& b, Ctx& ctx) const {
        return this->box(b, ctx);
    }
};

/// `std::format` of a 2D box: [(lo) .. (hi)].
template <class T, class CharT>
struct std::formatter<xform::aabb2<T>, CharT> : xform::detail::component_formatter<T, CharT> {
    template <class Ctx>
    auto format(const xform::aabb2<T>& b, Ctx& ctx) const {
        return this->box(b, ctx);
    }
};

/// `std::format` of an angle in radians: the value, then " rad".
template <class T, class CharT>
struct std::formatter<xform::rad<T>, CharT> : xform::detail::component_formatter<T, CharT> {
    template <class Ctx>
    auto format(const xform::rad<T>& a, Ctx& ctx) const {
        return xform::detail::put_ascii<CharT>(this->component(ctx.out(), a.value, ctx), " rad");
    }
};

/// `std::format` of an angle in degrees: the value, then " deg".
template <class T, class CharT>
struct std::formatter<xform::deg<T>, CharT> : xform::detail::component_formatter<T, CharT> {
    template <class Ctx>
    auto format(const xform::deg<T>& a, Ctx& ctx) const {
        return xform::detail::put_ascii<CharT>(this->component(ctx.out(), a.value, ctx), " deg");
    }
};

#endif // XFORM_HAS_FORMAT

#endif // XFORM_FORMAT_HPP
