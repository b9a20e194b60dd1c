// xform: uniformly distributed random rotations and directions, reproducible everywhere.
//
// `random_rotation(u1, u2, u3)` maps three numbers in [0, 1) to a unit quaternion by Shoemake's
// subgroup algorithm (Shoemake, "Uniform random rotations", Graphics Gems III, 1992):
//   q = (sqrt(1 - u1) sin(2 pi u2), sqrt(1 - u1) cos(2 pi u2), sqrt(u1) sin(2 pi u3), sqrt(u1) cos(2 pi u3))
// in storage order (x, y, z, w). For independent uniform u1, u2, u3 the quaternion is uniform on
// the unit 3-sphere, so the rotation is uniform on SO(3) (Haar measure): its angle theta has
// density (1 - cos theta) / pi on [0, pi], and it takes any fixed vector to a uniform direction.
// `random_unit_vector(u1, u2)` maps two to a uniform direction on the unit sphere (Archimedes:
// z = 1 - 2 u1 is uniform on [-1, 1]).
//
// The overloads taking a uniform random bit generator `gen` (`std::mt19937_64`, `std::mt19937`,
// `pcg64`, ...) draw the numbers with `random_canonical<T>(gen)`, which builds each one from the
// generator's bits by a fixed recipe instead of `std::uniform_real_distribution` or
// `std::generate_canonical`, whose algorithms (and so whose outputs for the same seed) differ
// between standard libraries. The standard fixes the output of its engines for a given seed, so
// the same seed gives the same numbers u (bit for bit) with every compiler and library, and the
// same rotations to within the platform's sin, cos and sqrt (sqrt is correctly rounded
// everywhere; the sines and cosines are taken of angles reduced to [-pi/4, pi/4], where the
// common math libraries agree to within an ulp, and quarter turns are exact).
#ifndef XFORM_RANDOM_HPP
#define XFORM_RANDOM_HPP

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "angle.hpp"
#include "detail/sin_cos.hpp"
#include "quat.hpp"
#include "vec.hpp"

XFORM_NAMESPACE_BEGIN

namespace detail {

// k where m == 2^k - 1 (k in [1, 64]), otherwise 0.
constexpr int low_mask_bits(std::uint64_t m) noexcept {
    int k = 0;
    while ((m & 1u) != 0u) {
        m >>= 1;
        ++k;
    }
    return m == 0u ? k : 0;
}

// sin(2 pi u) and cos(2 pi u), with u reduced by whole and quarter turns first: u = n + k / 4 + r
// exactly (n an integer, |r| <= 1/8), so sin and cos are taken of 2 pi r in [-pi/4, pi/4] and
// the quadrant k mod 4 swaps and negates them; exact at multiples of a quarter turn. Any finite
// u; NaN or infinite u gives NaN.
template <class T>
XFORM_HD inline sin_cos_pair<T> sin_cos_turns(T u) noexcept {
    if (!(std::fabs(u) <= detail::limits<T>::max())) {
        const T nan = detail::limits<T>::quiet_NaN();
        return {nan, nan};
    }
    T whole;
    const T f = std::modf(u, &whole);  // exact: the fraction of u, in (-1, 1)
    const T k = std::round(T(4) * f);  // exact, in [-4, 4]
    const T r = f - k * T(0.25);       // exact: a multiple of ulp(f), |r| <= min(1/8, |f|)
    const T x = two_pi_v<T> * r;
    const auto [s, c] = detail::sin_cos(x);
    switch ((static_cast<int>(k) + 4) % 4) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
    }
}

} // namespace detail

/// A number in [0, 1) from the uniform random bit generator `gen`, the same on every platform
/// for the same generator state: the top P bits of one or more draws, P = 24 for float and 53
/// for double, times 2^-P (an exact conversion), so every multiple of 2^-P in [0, 1) is equally
/// likely. The generator's range must be [0, 2^k - 1] for some k (every standard engine but
/// `minstd_rand`/`minstd_rand0`/`knuth_b`, and pcg, xoshiro, splitmix...; checked at compile
/// time). Draws are concatenated high bits first, each taking its top bits: for a 64-bit
/// generator (`mt19937_64`) one draw per number, `gen() >> 11` for double, `gen() >> 40` for
/// float; for a 32-bit one (`mt19937`) a double is `(a << 21) | (b >> 11)` from draws a then b, a
/// float `a >> 8`; for a 24-bit one (`ranlux24`) a double takes 24 + 24 + 5 bits of three draws.
/// The portable counterpart of `std::generate_canonical<T, P>(gen)`, whose algorithm varies by
/// library.
template <class T, class URBG, std::enable_if_t<std::is_invocable_v<URBG&>, int> = 0>
[[nodiscard]] XFORM_HD inline T random_canonical(URBG& gen) noexcept(noexcept(gen())) {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    static_assert(std::is_unsigned_v<typename URBG::result_type>, "xform: the generator must give unsigned integers");
    static_assert((URBG::min)() == 0, "xform: the generator's range must start at 0");
    constexpr int k = detail::low_mask_bits(static_cast<std::uint64_t>((URBG::max)()));
    static_assert(k > 0, "xform: the generator's range must be [0, 2^k - 1]");
    constexpr int p = std::numeric_limits<T>::digits;
    constexpr T scale = T(1) / static_cast<T>(std::uint64_t(1) << p);
    std::uint64_t bits = 0;
    for (int have = 0; have < p;) {
        const int take = p - have < k ? p - have : k;
        const std::uint64_t v = static_cast<std::uint64_t>(gen());
        bits = (bits << take) | (v >> (k - take));
        have += take;
    }
    return static_cast<T>(bits) * scale;
}

/// The rotation of three numbers u1, u2, u3 in [0, 1) by Shoemake's subgroup algorithm
/// (Graphics Gems III, 1992): (sqrt(1 - u1) sin(2 pi u2), sqrt(1 - u1) cos(2 pi u2),
/// sqrt(u1) sin(2 pi u3), sqrt(u1) cos(2 pi u3)) as (x, y, z, w). Uniform on the unit 3-sphere
/// (so on SO(3); either sign of w) for independent uniform u1, u2, u3. Deterministic: the same
/// u give the same quaternion. Each component within 2 eps of the exact formula of the same u,
/// unit to within 2 eps (1 measured); exact at quarter turns of u2 and u3 (u1 = 1 with u3 = 0
/// gives the identity). u1 in [0, 1] (1 included); u1 outside it gives
/// NaN components; u2 and u3 may be any finite number (period 1); NaN or infinite u gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline quat<T> random_rotation(T u1, type_identity_t<T> u2, type_identity_t<T> u3) noexcept {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    const T a = std::sqrt(T(1) - u1), b = std::sqrt(u1);
    const detail::sin_cos_pair<T> p = detail::sin_cos_turns(u2), r = detail::sin_cos_turns(u3);
    return quat<T>::from_xyzw(a * p.s, a * p.c, b * r.s, b * r.c);
}

/// A uniformly distributed random rotation: `random_rotation(u1, u2, u3)` of three numbers drawn
/// in that order by `random_canonical<T>(gen)`. The same seed gives the same rotations on every
/// platform (to within an ulp of its sin and cos). T must be given: `random_rotation<float>(gen)`.
template <class T, class URBG, std::enable_if_t<std::is_invocable_v<URBG&>, int> = 0>
[[nodiscard]] XFORM_HD inline quat<T> random_rotation(URBG& gen) noexcept(noexcept(gen())) {
    const T u1 = random_canonical<T>(gen);
    const T u2 = random_canonical<T>(gen);
    const T u3 = random_canonical<T>(gen);
    return random_rotation<T>(u1, u2, u3);
}

/// The direction of two numbers u1, u2 in [0, 1) on the unit sphere: z = 1 - 2 u1 and, at
/// longitude 2 pi u2, radius 2 sqrt(u1 (1 - u1)) (= sqrt(1 - z^2) without its cancellation near
/// the poles). Uniform on the sphere for independent uniform u1, u2 (Archimedes: equal bands of
/// z have equal area). Unit to within 2 eps; u1 = 0 gives (0, 0, 1) exactly, u1 = 1/2 a point of
/// the equator. u1 outside [0, 1] gives NaN; u2 any finite number (period 1); NaN gives NaN.
template <class T>
[[nodiscard]] XFORM_HD inline vec3<T> random_unit_vector(T u1, type_identity_t<T> u2) noexcept {
    static_assert(is_scalar_v<T>, "xform: T must be float or double");
    const T z = T(1) - T(2) * u1;
    const T r = T(2) * std::sqrt(u1 * (T(1) - u1));
    const detail::sin_cos_pair<T> p = detail::sin_cos_turns(u2);
    return {r * p.c, r * p.s, z};
}

/// A uniformly distributed random direction: `random_unit_vector(u1, u2)` of two numbers drawn in
/// that order by `random_canonical<T>(gen)`; reproducible as `random_rotation(gen)`.
template <class T, class URBG, std::enable_if_t<std::is_invocable_v<URBG&>, int> = 0>
[[nodiscard]] XFORM_HD inline vec3<T> random_unit_vector(URBG& gen) noexcept(noexcept(gen())) {
    const T u1 = random_canonical<T>(gen);
    const T u2 = random_canonical<T>(gen);
    return random_unit_vector<T>(u1, u2);
}

XFORM_NAMESPACE_END

#endif // XFORM_RANDOM_HPP
