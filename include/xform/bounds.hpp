// xform: axis-aligned boxes. `aabb<T>` (3D) and `aabb2<T>` (2D) for T in {float, double}:
// construction (from corners, points, a center and half size), union (`merge`), `expand`,
// `intersection`, `inflate`, the predicates `contains` and `overlaps`, measures, corners, and
// the box of a transformed box: Arvo's method for affine maps (`transform_box`), and the box of
// the projected corners for projective maps (`project_box`, `project_box_clipped`).
//
// Layout: two vectors `lo` then `hi` (the low and high corners), no padding: aabb<float> is 24
// bytes, trivially copyable and standard layout; `data()` gives lo.x, lo.y, lo.z, hi.x, hi.y,
// hi.z. Default construction gives the empty box.
//
// Policies (each is held to by tests/test_bounds.cpp):
//   closed     a box is the closed set [lo.x, hi.x] x [lo.y, hi.y] (x [lo.z, hi.z]). Points on a
//              face are contained; boxes that touch (share a face, an edge or a corner) overlap,
//              and their intersection is the flat box of what they share.
//   empty      a box is empty when lo > hi in some axis and no coordinate is NaN. The canonical
//              empty box, `empty()` and the default, is lo = +inf, hi = -inf. Every empty box
//              (canonical or not) is the identity of `merge` and `expand`, contains no point,
//              overlaps nothing, is contained in every box without NaN, equals every other empty
//              box under ==, and has zero size, half size, center, volume and area. Every xform
//              function that returns an empty box returns the canonical one (except from_lo_hi
//              and the float/double conversions, which keep the coordinates they are given);
//              transforms and projections of an empty box are empty.
//   NaN        NaN poisons, it is never dropped (NaN in gives NaN out): a NaN coordinate in a
//              point or box makes the result's coordinates NaN (on that axis for expand, merge,
//              intersection and from_points; on every axis for the transforms). A box with a
//              NaN coordinate (`has_nan`) is not empty, contains nothing, overlaps nothing, is
//              contained in nothing, compares unequal to every box, and its measures are NaN.
//   infinity   coordinates may be infinite: `infinite()` is all of space, and half-spaces and
//              slabs are boxes. Measures and `transform_box` treat an exact zero (a zero size,
//              a zero matrix entry) as exactly zero against an infinity, so a flat box has zero
//              volume and a translated half-space is a half-space; other inf - inf follows IEEE.
//   projection w is the last row of the matrix times (p, 1): for xform::perspective it is -z in
//              view space, the distance in front of the camera plane. Points with w <= 0 are
//              behind the camera or on its plane and have no image. `project_box` bounds the
//              image of the whole part with w > 0: it is the infinite box when the box reaches
//              w <= 0 anywhere but is not wholly behind. `project_box_clipped` bounds the image
//              of the part with w >= w_min (clipping at a near plane), which is always finite.
#ifndef XFORM_BOUNDS_HPP
#define XFORM_BOUNDS_HPP

#include <array>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "mat.hpp"

XFORM_NAMESPACE_BEGIN

/// A 3D axis-aligned box: the closed set of points p with lo <= p <= hi in every axis.
template <class T>
struct aabb {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    using vec_type = vec3<T>;
    static constexpr int dim = 3;
    vec3<T> lo;  ///< the low corner: the minimum of each coordinate
    vec3<T> hi;  ///< the high corner: the maximum of each coordinate

    /// The canonical empty box: lo = +inf, hi = -inf.
    XFORM_HD constexpr aabb() noexcept
        : lo(detail::limits<T>::infinity()), hi(-detail::limits<T>::infinity()) {}
    /// Leaves the coordinates uninitialized (for large arrays filled later).
    XFORM_HD explicit aabb(uninit_t) noexcept : lo(uninit), hi(uninit) {}
    /// Explicit conversion between float and double: each coordinate rounded to nearest, so a
    /// float box of double data can be smaller by half an ulp on a face (and an empty box stays
    /// empty, a finite double beyond float's range becomes an infinite face).
    template <class U>
    XFORM_HD explicit constexpr aabb(const aabb<U>& b) noexcept : lo(b.lo), hi(b.hi) {}

    /// The canonical empty box (lo = +inf, hi = -inf); the same as `aabb()`.
    [[nodiscard]] XFORM_HD static constexpr aabb empty() noexcept { return {}; }
    /// All of space: lo = -inf, hi = +inf.
    [[nodiscard]] XFORM_HD static constexpr aabb infinite() noexcept {
        return from_lo_hi(vec3<T>(-detail::limits<T>::infinity()), vec3<T>(detail::limits<T>::infinity()));
    }
    /// The box with exactly these corners, stored as given: lo > hi in some axis gives an empty
    /// (not canonical) box, a NaN gives a NaN box.
    [[nodiscard]] XFORM_HD static constexpr aabb from_lo_hi(const vec3<T>& lo_, const vec3<T>& hi_) noexcept {
        aabb b;
        b.lo = lo_;
        b.hi = hi_;
        return b;
    }
    /// The flat box of one point: lo = hi = p. A NaN coordinate gives NaN on that axis.
    [[nodiscard]] XFORM_HD static constexpr aabb from_point(const vec3<T>& p) noexcept { return from_lo_hi(p, p); }
    /// The box with opposite corners a and b in any order: lo = min(a, b), hi = max(a, b)
    /// component-wise; never empty. A NaN coordinate gives NaN on that axis.
    [[nodiscard]] XFORM_HD static constexpr aabb from_corners(const vec3<T>& a, const vec3<T>& b) noexcept {
        return from_lo_hi(cwise_min(a, b), cwise_max(a, b));
    }
    /// The box center - half_size .. center + half_size. A negative half size in any axis gives
    /// the (canonical) empty box; a NaN gives a NaN box.
    [[nodiscard]] XFORM_HD static constexpr aabb from_center_half_size(const vec3<T>& center, const vec3<T>& half_size) noexcept {
        const aabb b = from_lo_hi(center - half_size, center + half_size);
        return b.hi.x < b.lo.x || b.hi.y < b.lo.y || b.hi.z < b.lo.z ? aabb() : b;
    }
    /// The smallest box containing points[0 .. count): each face holds at least one point
    /// (tight, exactly). count == 0 or a null pointer gives the empty box. A NaN coordinate in
    /// any point gives NaN on that axis.
    [[nodiscard]] XFORM_HD static constexpr aabb from_points(const vec3<T>* points, std::size_t count) noexcept {
        if (points == nullptr || count == 0) return {};
        vec3<T> l = points[0], h = points[0];
        for (std::size_t k = 1; k < count; ++k) {
            l = cwise_min(l, points[k]);
            h = cwise_max(h, points[k]);
        }
        return from_lo_hi(l, h);
    }

    /// The six coordinates lo.x, lo.y, lo.z, hi.x, hi.y, hi.z, contiguous.
    [[nodiscard]] XFORM_HD T* data() noexcept { return lo.data(); }
    [[nodiscard]] XFORM_HD const T* data() const noexcept { return lo.data(); }
};

/// A 2D axis-aligned box (rectangle): the closed set of p with lo <= p <= hi. Everything said
/// of `aabb` holds with two axes; area and perimeter take the place of volume and surface area.
template <class T>
struct aabb2 {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    using value_type = T;
    using vec_type = vec2<T>;
    static constexpr int dim = 2;
    vec2<T> lo;  ///< the low corner
    vec2<T> hi;  ///< the high corner

    /// The canonical empty box: lo = +inf, hi = -inf.
    XFORM_HD constexpr aabb2() noexcept
        : lo(detail::limits<T>::infinity()), hi(-detail::limits<T>::infinity()) {}
    /// Leaves the coordinates uninitialized (for large arrays filled later).
    XFORM_HD explicit aabb2(uninit_t) noexcept : lo(uninit), hi(uninit) {}
    /// Explicit conversion between float and double (rounded to nearest, see aabb).
    template <class U>
    XFORM_HD explicit constexpr aabb2(const aabb2<U>& b) noexcept : lo(b.lo), hi(b.hi) {}

    /// The canonical empty box; the same as `aabb2()`.
    [[nodiscard]] XFORM_HD static constexpr aabb2 empty() noexcept { return {}; }
    /// The whole plane: lo = -inf, hi = +inf.
    [[nodiscard]] XFORM_HD static constexpr aabb2 infinite() noexcept {
        return from_lo_hi(vec2<T>(-detail::limits<T>::infinity()), vec2<T>(detail::limits<T>::infinity()));
    }
    /// The box with exactly these corners, stored as given (see aabb::from_lo_hi).
    [[nodiscard]] XFORM_HD static constexpr aabb2 from_lo_hi(const vec2<T>& lo_, const vec2<T>& hi_) noexcept {
        aabb2 b;
        b.lo = lo_;
        b.hi = hi_;
        return b;
    }
    /// The flat box of one point (see aabb::from_point).
    [[nodiscard]] XFORM_HD static constexpr aabb2 from_point(const vec2<T>& p) noexcept { return from_lo_hi(p, p); }
    /// The box with opposite corners a and b in any order (see aabb::from_corners).
    [[nodiscard]] XFORM_HD static constexpr aabb2 from_corners(const vec2<T>& a, const vec2<T>& b) noexcept {
        return from_lo_hi(cwise_min(a, b), cwise_max(a, b));
    }
    /// center -/+ half_size; a negative half size gives the empty box (see aabb).
    [[nodiscard]] XFORM_HD static constexpr aabb2 from_center_half_size(const vec2<T>& center, const vec2<T>& half_size) noexcept {
        const aabb2 b = from_lo_hi(center - half_size, center + half_size);
        return b.hi.x < b.lo.x || b.hi.y < b.lo.y ? aabb2() : b;
    }
    /// The smallest box containing points[0 .. count) (see aabb::from_points).
    [[nodiscard]] XFORM_HD static constexpr aabb2 from_points(const vec2<T>* points, std::size_t count) noexcept {
        if (points == nullptr || count == 0) return {};
        vec2<T> l = points[0], h = points[0];
        for (std::size_t k = 1; k < count; ++k) {
            l = cwise_min(l, points[k]);
            h = cwise_max(h, points[k]);
        }
        return from_lo_hi(l, h);
    }

    /// The four coordinates lo.x, lo.y, hi.x, hi.y, contiguous.
    [[nodiscard]] XFORM_HD T* data() noexcept { return lo.data(); }
    [[nodiscard]] XFORM_HD const T* data() const noexcept { return lo.data(); }
};

using aabbf = aabb<float>;
using aabbd = aabb<double>;
using aabb2f = aabb2<float>;
using aabb2d = aabb2<double>;

namespace detail {
template <class B>
struct is_box : std::false_type {};
template <class T>
struct is_box<aabb<T>> : std::true_type {};
template <class T>
struct is_box<aabb2<T>> : std::true_type {};
// Enables a function template for the box types aabb<T> and aabb2<T> only.
template <class B>
using if_box = std::enable_if_t<is_box<B>::value, int>;

template <class T>
XFORM_HD constexpr bool any_nan(const vec2<T>& v) noexcept { return v.x != v.x || v.y != v.y; }
template <class T>
XFORM_HD constexpr bool any_nan(const vec3<T>& v) noexcept { return v.x != v.x || v.y != v.y || v.z != v.z; }
template <class T>
XFORM_HD constexpr bool any_nan(const vec4<T>& v) noexcept { return v.x != v.x || v.y != v.y || v.z != v.z || v.w != v.w; }
// a <= b in every component (false where either is NaN).
template <class T>
XFORM_HD constexpr bool all_le(const vec2<T>& a, const vec2<T>& b) noexcept { return a.x <= b.x && a.y <= b.y; }
template <class T>
XFORM_HD constexpr bool all_le(const vec3<T>& a, const vec3<T>& b) noexcept { return a.x <= b.x && a.y <= b.y && a.z <= b.z; }
// a < b in some component (NaN compares false).
template <class T>
XFORM_HD constexpr bool any_lt(const vec2<T>& a, const vec2<T>& b) noexcept { return a.x < b.x || a.y < b.y; }
template <class T>
XFORM_HD constexpr bool any_lt(const vec3<T>& a, const vec3<T>& b) noexcept { return a.x < b.x || a.y < b.y || a.z < b.z; }

// a * b where an exact zero wins over an infinity (0 * inf = 0); NaN still gives NaN.
template <class T>
XFORM_HD constexpr T mul_zero_wins(T a, T b) noexcept {
    return (a == T(0) && b == b) || (b == T(0) && a == a) ? T(0) : a * b;
}
// lo / 2 + hi / 2: no overflow for huge finite faces; an axis infinite both ways has midpoint 0.
template <class T>
XFORM_HD constexpr T midpoint(T lo, T hi) noexcept {
    return lo == -hi ? T(0) : T(0.5) * lo + T(0.5) * hi;
}
template <class T>
XFORM_HD constexpr vec2<T> midpoint(const vec2<T>& lo, const vec2<T>& hi) noexcept {
    return {midpoint(lo.x, hi.x), midpoint(lo.y, hi.y)};
}
template <class T>
XFORM_HD constexpr vec3<T> midpoint(const vec3<T>& lo, const vec3<T>& hi) noexcept {
    return {midpoint(lo.x, hi.x), midpoint(lo.y, hi.y), midpoint(lo.z, hi.z)};
}

// The box with every coordinate NaN: the result of a transform of a NaN box.
template <class B>
XFORM_HD constexpr B nan_box() noexcept {
    using V = typename B::vec_type;
    return B::from_lo_hi(V(detail::limits<typename B::value_type>::quiet_NaN()),
                         V(detail::limits<typename B::value_type>::quiet_NaN()));
}

// Homogeneous helpers shared by the 3D (mat4, vec4) and 2D (mat3, vec3) projections.
template <class T>
XFORM_HD constexpr vec3<T> hom_head(const vec4<T>& h) noexcept { return h.xyz(); }
template <class T>
XFORM_HD constexpr vec2<T> hom_head(const vec3<T>& h) noexcept { return h.xy(); }
template <class T>
XFORM_HD constexpr T hom_w(const vec4<T>& h) noexcept { return h.w; }
template <class T>
XFORM_HD constexpr T hom_w(const vec3<T>& h) noexcept { return h.z; }
} // namespace detail

// ---- predicates ---------------------------------------------------------------------------------

/// True when some coordinate of b is NaN (a NaN box: see the NaN policy at the top).
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr bool has_nan(const B& b) noexcept {
    return detail::any_nan(b.lo) || detail::any_nan(b.hi);
}

/// True when b contains no point: lo > hi in some axis and no coordinate is NaN. The
/// canonical empty box is empty; a flat box (lo == hi in an axis) is not; a NaN box is not.
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr bool is_empty(const B& b) noexcept {
    return detail::any_lt(b.hi, b.lo) && !has_nan(b);
}

/// True when the closed box b holds p: lo <= p <= hi in every axis, so points on a face or a
/// corner are contained. An empty box contains nothing; NaN in b or p gives false.
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr bool contains(const B& b, const typename B::vec_type& p) noexcept {
    return detail::all_le(b.lo, p) && detail::all_le(p, b.hi);
}

/// True when every point of `inner` is in `outer` (closed: shared faces count). An empty
/// inner box is contained in every box without NaN, an empty outer box contains only empty
/// boxes, and NaN in either gives false.
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr bool contains(const B& outer, const B& inner) noexcept {
    return is_empty(inner) ? !has_nan(outer) : detail::all_le(outer.lo, inner.lo) && detail::all_le(inner.hi, outer.hi);
}

/// True when the closed boxes a and b share at least one point: touching boxes (a shared face,
/// edge or corner) overlap. Equivalent to !is_empty(intersection(a, b)) for boxes without NaN.
/// An empty box overlaps nothing (not even itself); NaN in either gives false.
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr bool overlaps(const B& a, const B& b) noexcept {
    return detail::all_le(a.lo, a.hi) && detail::all_le(b.lo, b.hi) && detail::all_le(a.lo, b.hi) &&
           detail::all_le(b.lo, a.hi);
}

/// Set equality: all empty boxes are equal (whatever their stored coordinates); otherwise the
/// coordinates are compared exactly (-0 == +0). A NaN box equals nothing, itself included.
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr bool operator==(const B& a, const B& b) noexcept {
    return (is_empty(a) && is_empty(b)) || (a.lo == b.lo && a.hi == b.hi);
}
/// !(a == b).
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr bool operator!=(const B& a, const B& b) noexcept {
    return !(a == b);
}

// ---- combining ------------------------------------------------------------------------------------

/// The smallest box containing b and p (tight). Expanding an empty box gives the flat box of
/// p; a NaN coordinate of p (or b) gives NaN on that axis.
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr B expand(const B& b, const typename B::vec_type& p) noexcept {
    return is_empty(b) ? B::from_point(p) : B::from_lo_hi(cwise_min(b.lo, p), cwise_max(b.hi, p));
}

/// The union bound: the smallest box containing a and b (tight). An empty box is the identity
/// (merge of two empty boxes is the canonical empty box); NaN in either gives NaN on that axis.
/// Commutative and associative.
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr B merge(const B& a, const B& b) noexcept {
    if (is_empty(a)) return is_empty(b) ? B::empty() : b;
    if (is_empty(b)) return a;
    return B::from_lo_hi(cwise_min(a.lo, b.lo), cwise_max(a.hi, b.hi));
}

/// The intersection of the closed boxes a and b, exact: lo = max(a.lo, b.lo), hi = min(a.hi,
/// b.hi). Touching boxes give the flat box of what they share; disjoint boxes, or an empty one,
/// give the canonical empty box; NaN in either gives NaN on that axis.
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr B intersection(const B& a, const B& b) noexcept {
    const B r = B::from_lo_hi(cwise_max(a.lo, b.lo), cwise_min(a.hi, b.hi));
    return is_empty(r) ? B::empty() : r;
}

/// b grown by `margin` on every face: lo - margin, hi + margin (rounded). A negative margin
/// shrinks it and gives the empty box once a face pair crosses; an empty box stays empty. NaN
/// margin gives a NaN box; an infinite margin on an infinite face is inf - inf (IEEE: NaN).
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr B inflate(const B& b, typename B::value_type margin) noexcept {
    using V = typename B::vec_type;
    if (is_empty(b) && margin == margin) return B::empty();
    const B r = B::from_lo_hi(b.lo - V(margin), b.hi + V(margin));
    return is_empty(r) ? B::empty() : r;
}

// ---- measures -------------------------------------------------------------------------------------

/// The midpoint (lo + hi) / 2, computed as lo / 2 + hi / 2 so that huge finite boxes do not
/// overflow. An empty box gives the zero vector; an axis infinite both ways gives 0 on that
/// axis, infinite one way gives that infinity; NaN gives NaN.
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr typename B::vec_type center(const B& b) noexcept {
    return is_empty(b) ? typename B::vec_type() : detail::midpoint(b.lo, b.hi);
}

/// The edge lengths hi - lo (rounded; overflows to inf for faces more than max apart). An
/// empty box gives the zero vector; NaN gives NaN.
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr typename B::vec_type size(const B& b) noexcept {
    return is_empty(b) ? typename B::vec_type() : b.hi - b.lo;
}

/// Half the edge lengths, hi / 2 - lo / 2 (equal to size(b) / 2 wherever size does not
/// overflow): center(b) -/+ half_size(b) are the faces. Empty gives zero; NaN gives NaN.
template <class B, detail::if_box<B> = 0>
[[nodiscard]] XFORM_HD constexpr typename B::vec_type half_size(const B& b) noexcept {
    using T = typename B::value_type;
    return is_empty(b) ? typename B::vec_type() : b.hi * T(0.5) - b.lo * T(0.5);
}

/// Volume size.x * size.y * size.z. Empty gives 0; a flat box gives 0 even where another axis
/// is infinite (0 * inf = 0 here); NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD constexpr T volume(const aabb<T>& b) noexcept {
    const vec3<T> s = size(b);
    return detail::mul_zero_wins(detail::mul_zero_wins(s.x, s.y), s.z);
}

/// Surface area 2 (sx sy + sy sz + sz sx) (the cost of the surface area heuristic). Empty
/// gives 0; a flat box gives twice the area of its face; 0 * inf = 0 as in `volume`; NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD constexpr T surface_area(const aabb<T>& b) noexcept {
    const vec3<T> s = size(b);
    return T(2) * (detail::mul_zero_wins(s.x, s.y) + detail::mul_zero_wins(s.y, s.z) + detail::mul_zero_wins(s.z, s.x));
}

/// Area size.x * size.y of a 2D box. Empty gives 0; a flat box gives 0 (0 * inf = 0); NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD constexpr T area(const aabb2<T>& b) noexcept {
    const vec2<T> s = size(b);
    return detail::mul_zero_wins(s.x, s.y);
}

/// Perimeter 2 (size.x + size.y) of a 2D box. Empty gives 0; NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD constexpr T perimeter(const aabb2<T>& b) noexcept {
    const vec2<T> s = size(b);
    return T(2) * (s.x + s.y);
}

// ---- corners --------------------------------------------------------------------------------------

/// Corner i in [0, 8): bit 0 of i picks x (0: lo.x, 1: hi.x), bit 1 picks y, bit 2 picks z, so
/// corner 0 is lo, corner 7 is hi and corner 1 is (hi.x, lo.y, lo.z). Out of range is a
/// precondition failure (asserted in debug; otherwise the low three bits are used). An empty
/// box has no corners: the stored coordinates are read as they are (+-inf for the canonical one).
template <class T>
[[nodiscard]] XFORM_HD constexpr vec3<T> corner(const aabb<T>& b, int i) noexcept {
    XFORM_ASSERT(i >= 0 && i < 8, "aabb corner index out of range");
    const unsigned u = static_cast<unsigned>(i);
    return {(u & 1u) ? b.hi.x : b.lo.x, (u & 2u) ? b.hi.y : b.lo.y, (u & 4u) ? b.hi.z : b.lo.z};
}
/// Corner i in [0, 4) of a 2D box: bit 0 picks x, bit 1 picks y (0: lo, 3: hi; see aabb).
template <class T>
[[nodiscard]] XFORM_HD constexpr vec2<T> corner(const aabb2<T>& b, int i) noexcept {
    XFORM_ASSERT(i >= 0 && i < 4, "aabb2 corner index out of range");
    const unsigned u = static_cast<unsigned>(i);
    return {(u & 1u) ? b.hi.x : b.lo.x, (u & 2u) ? b.hi.y : b.lo.y};
}

/// The eight corners in the order of `corner`: element i is corner(b, i).
template <class T>
[[nodiscard]] XFORM_HD constexpr std::array<vec3<T>, 8> corners(const aabb<T>& b) noexcept {
    return {{corner(b, 0), corner(b, 1), corner(b, 2), corner(b, 3), corner(b, 4), corner(b, 5), corner(b, 6), corner(b, 7)}};
}
/// The four corners of a 2D box in the order of `corner`.
template <class T>
[[nodiscard]] XFORM_HD constexpr std::array<vec2<T>, 4> corners(const aabb2<T>& b) noexcept {
    return {{corner(b, 0), corner(b, 1), corner(b, 2), corner(b, 3)}};
}

// ---- transforms -----------------------------------------------------------------------------------

namespace detail {
// Arvo's method (J. Arvo, "Transforming Axis-Aligned Bounding Boxes", Graphics Gems, 1990):
// out.lo_i = sum_j min(m_ij lo_j, m_ij hi_j) + t_i, out.hi_i likewise with max. Summed in the
// order transform_point sums (columns 0, 1, 2, then the translation), so in the absence of
// fused multiply-add each bound equals, exactly, the transformed coordinate of one corner. A
// zero entry contributes exactly zero (also against an infinite face). A NaN product (a NaN
// entry, or an infinite one against a zero coordinate) makes its row's bounds NaN.
//
// Two paths with the same results. The fast one has no branch on the entries (their signs are
// random for a rotated matrix, and branches on them mispredict: this kernel runs once per node
// in every bounds update): plain compare-selects (minss / maxss), zero entries included, which
// is exact while everything is finite (0 * x = +-0 leaves a sum that starts at +0 unchanged).
// When a bound comes out infinite or NaN, the careful path recomputes the box with the zero
// entries skipped and NaN products kept.
template <class B, class M>
XFORM_HD constexpr B transform_box_arvo_careful(const M& m, const B& b) noexcept {
    using T = typename B::value_type;
    using V = typename B::vec_type;
    constexpr int n = B::dim;
    V lo, hi;
    for (int i = 0; i < n; ++i) {
        T s_lo = T(0), s_hi = T(0);
        for (int j = 0; j < n; ++j) {
            const T mij = m[j][i];
            if (mij == T(0)) continue;
            const T a = mij * b.lo[j], c = mij * b.hi[j];
            s_lo += min_nan(a, c);
            s_hi += max_nan(a, c);
        }
        lo[i] = s_lo + m[n][i];
        hi[i] = s_hi + m[n][i];
    }
    return B::from_lo_hi(lo, hi);
}
template <class T>
XFORM_HD XFORM_INLINE constexpr void arvo_term(T mij, T lo, T hi, T& s_lo, T& s_hi) noexcept {
    const T a = mij * lo, c = mij * hi;
    s_lo += c < a ? c : a;
    s_hi += a < c ? c : a;
}
template <class B, class M>
XFORM_HD XFORM_INLINE constexpr B transform_box_arvo(const M& m, const B& b) noexcept {
    using T = typename B::value_type;
    using V = typename B::vec_type;
    constexpr int n = B::dim;
    if (has_nan(b)) return nan_box<B>();
    if (is_empty(b)) return B::empty();
    V lo, hi;
    T residue = T(0);  // 0 while every bound is finite; x - x is NaN for an infinite or NaN x
    for (int i = 0; i < n; ++i) {
        T s_lo = T(0), s_hi = T(0);
        arvo_term(m[0][i], b.lo[0], b.hi[0], s_lo, s_hi);
        arvo_term(m[1][i], b.lo[1], b.hi[1], s_lo, s_hi);
        if constexpr (n == 3) arvo_term(m[2][i], b.lo[2], b.hi[2], s_lo, s_hi);
        lo[i] = s_lo + m[n][i];
        hi[i] = s_hi + m[n][i];
        residue += (lo[i] - lo[i]) + (hi[i] - hi[i]);
    }
    if (!(residue == T(0))) return transform_box_arvo_careful(m, b);
    return B::from_lo_hi(lo, hi);
}

template <class B, class M>
struct projected_corners {
    typename M::col_type h[1 << B::dim];
    bool nan;
};
template <class B, class M>
XFORM_HD constexpr projected_corners<B, M> homogeneous_corners(const M& m, const B& b) noexcept {
    using T = typename B::value_type;
    using H = typename M::col_type;
    projected_corners<B, M> r{};
    r.nan = false;
    for (int k = 0; k < (1 << B::dim); ++k) {
        r.h[k] = m * H(corner(b, k), T(1));
        r.nan = r.nan || any_nan(r.h[k]);
    }
    return r;
}

template <class B, class M>
XFORM_HD constexpr B project_box_impl(const M& m, const B& b) noexcept {
    constexpr int nc = 1 << B::dim;
    using T = typename B::value_type;
    if (has_nan(b)) return nan_box<B>();
    if (is_empty(b)) return B::empty();
    const projected_corners<B, M> c = homogeneous_corners(m, b);
    if (c.nan) return nan_box<B>();
    int front = 0;
    for (int k = 0; k < nc; ++k) front += hom_w(c.h[k]) > T(0) ? 1 : 0;
    if (front == 0) return B::empty();
    if (front < nc) return B::infinite();
    typename B::vec_type lo = hom_head(c.h[0]) / hom_w(c.h[0]), hi = lo;
    for (int k = 1; k < nc; ++k) {
        const typename B::vec_type p = hom_head(c.h[k]) / hom_w(c.h[k]);
        lo = cwise_min(lo, p);
        hi = cwise_max(hi, p);
    }
    return B::from_lo_hi(lo, hi);
}

template <class B, class M>
XFORM_HD constexpr B project_box_clipped_impl(const M& m, const B& b, typename B::value_type w_min) noexcept {
    constexpr int nc = 1 << B::dim;
    using T = typename B::value_type;
    using V = typename B::vec_type;
    if (!(w_min >= detail::limits<T>::min())) w_min = detail::limits<T>::min();
    if (has_nan(b)) return nan_box<B>();
    if (is_empty(b)) return B::empty();
    const projected_corners<B, M> c = homogeneous_corners(m, b);
    if (c.nan) return nan_box<B>();
    B r;
    for (int k = 0; k < nc; ++k)
        if (hom_w(c.h[k]) >= w_min) r = expand(r, hom_head(c.h[k]) / hom_w(c.h[k]));
    // Edges k -- k | bit that cross the plane w = w_min: the crossing point, in homogeneous
    // coordinates (the map is linear there), divided by w_min.
    for (int d = 0; d < B::dim; ++d) {
        const int bit = 1 << d;
        for (int k = 0; k < nc; ++k) {
            if (k & bit) continue;
            const bool in_a = hom_w(c.h[k]) >= w_min, in_b = hom_w(c.h[k | bit]) >= w_min;
            if (in_a == in_b) continue;
            const auto& f = in_a ? c.h[k] : c.h[k | bit];  // the corner in front
            const auto& g = in_a ? c.h[k | bit] : c.h[k];  // the corner behind
            const T t = (hom_w(f) - w_min) / (hom_w(f) - hom_w(g));  // in [0, 1]
            const V head = hom_head(f) + (hom_head(g) - hom_head(f)) * t;
            r = expand(r, head / w_min);
        }
    }
    return r;
}
} // namespace detail

/// The box of the box b transformed by the affine m (Arvo 1990): for each output axis i,
/// lo'_i = t_i + sum_j min(m_ij lo_j, m_ij hi_j) and hi'_i with max. Exact (tight) for affine
/// maps: every face of the result holds the image of a corner of b, so it equals the box of the
/// eight transformed corners (bitwise equal to the box of their transform_point images when the
/// compiler does not contract those into fused multiply-adds; each bound is within 2 eps of
/// sum |terms| of the exact one either way). The last row of m is not read (use `project_box` for projective
/// matrices). An empty box gives the empty box; a NaN box, or NaN in m, gives NaN; a zero entry
/// of m contributes exactly zero, so infinite boxes map as sets (a translated half-space is a
/// half-space); an infinite entry of m times a zero coordinate is NaN (IEEE).
template <class T>
[[nodiscard]] XFORM_HD constexpr aabb<T> transform_box(const mat4<T>& m, const aabb<T>& b) noexcept {
    return detail::transform_box_arvo(m, b);
}

/// The box of the image of b under the projective m, divided by w: the box of the eight
/// projected corners (m (p, 1)).xyz / w, tight, when every corner has w > 0 (then all of b is in
/// front and its image is convex). When every corner has w <= 0 (all of b behind the camera or
/// on its plane) the result is the empty box. When b reaches w <= 0 but not wholly, its image is
/// unbounded and the result is the infinite box: conservative, never NaN; use
/// `project_box_clipped` for a finite, near-plane-clipped box. An empty box gives empty; NaN in
/// b or m gives a NaN box. Meant for finite boxes: infinite coordinates follow IEEE (may give NaN).
template <class T>
[[nodiscard]] XFORM_HD constexpr aabb<T> project_box(const mat4<T>& m, const aabb<T>& b) noexcept {
    return detail::project_box_impl(m, b);
}

/// The box of the image, divided by w, of the part of b with w >= w_min (b clipped by the plane
/// w = w_min, e.g. w_min = z_near for xform::perspective: what lies beyond the near plane): the
/// box of the projected corners with w >= w_min and of the points where the 12 edges cross
/// w = w_min (projected with w = w_min exactly). Tight for that clipped part (its image is
/// convex), always finite for finite input, and equal to `project_box` when no corner is
/// clipped. The image of points with 0 < w < w_min is not bounded by it. All of b below w_min
/// gives the empty box. A w_min below the smallest positive normal T (zero, negative or NaN)
/// is raised to it. An empty box gives empty; NaN in b or m gives a NaN box.
template <class T>
[[nodiscard]] XFORM_HD constexpr aabb<T> project_box_clipped(const mat4<T>& m, const aabb<T>& b, type_identity_t<T> w_min) noexcept {
    return detail::project_box_clipped_impl(m, b, w_min);
}

namespace h2d {

/// The box of the 2D box b transformed by the affine 2D homogeneous m (Arvo 1990; the 2D form
/// of xform::transform_box, with the same edges). The last row of m is not read.
template <class T>
[[nodiscard]] XFORM_HD constexpr aabb2<T> transform_box(const mat3<T>& m, const aabb2<T>& b) noexcept {
    return detail::transform_box_arvo(m, b);
}

/// The box of the image of the 2D box b under the projective 2D homogeneous m, divided by w
/// (w = the last row of m times (p, 1)): the 2D form of xform::project_box, with the same edges
/// (empty when every corner has w <= 0, infinite when some but not all do).
template <class T>
[[nodiscard]] XFORM_HD constexpr aabb2<T> project_box(const mat3<T>& m, const aabb2<T>& b) noexcept {
    return detail::project_box_impl(m, b);
}

/// The 2D form of xform::project_box_clipped: the box of the image of the part of b with
/// w >= w_min (the 4 corners and the crossings of the 4 edges), with the same edges.
template <class T>
[[nodiscard]] XFORM_HD constexpr aabb2<T> project_box_clipped(const mat3<T>& m, const aabb2<T>& b, type_identity_t<T> w_min) noexcept {
    return detail::project_box_clipped_impl(m, b, w_min);
}

} // namespace h2d

XFORM_NAMESPACE_END

#endif // XFORM_BOUNDS_HPP
