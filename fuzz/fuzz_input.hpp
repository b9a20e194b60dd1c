// Shared support for the libFuzzer harnesses (fuzz/fuzz_*.cpp): a byte reader that turns the
// fuzzer's input into scalars (NaN, infinities, denormals, huge and tiny values, values near the
// special points and plain values in a range), integers in ranges and choices; a check macro
// that prints the violated invariant and aborts (libFuzzer then saves the input); and the long
// double metrics the invariants are stated in (units of eps of the tested type, as in
// docs/accuracy.md).
//
// The reader never fails: past the end of the input every byte reads as zero, so a short input
// is a valid input (all zeros: the simplest values).
#ifndef XFORM_FUZZ_INPUT_HPP
#define XFORM_FUZZ_INPUT_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include <xform/mat.hpp>
#include <xform/quat.hpp>
#include <xform/vec.hpp>

namespace fz {

using ld = long double;

/// Prints the violated invariant and aborts (libFuzzer saves the crashing input).
[[noreturn]] inline void fail(const char* file, int line, const char* what) {
    std::fprintf(stderr, "\n%s:%d: invariant violated: %s\n", file, line, what);
    std::fflush(stderr);
    std::abort();
}

}  // namespace fz

/// Checks an invariant of the documented contract; on violation prints it and aborts.
#define FZ_CHECK(...)                                                     \
    do {                                                                  \
        if (!(__VA_ARGS__)) ::fz::fail(__FILE__, __LINE__, #__VA_ARGS__); \
    } while (0)

/// The libFuzzer entry point of a harness whose `template <class T> void run(fz::reader&)` (in
/// the harness's own namespace scope) takes the input: the first byte picks float or double.
#define FZ_FLOAT_AND_DOUBLE_ENTRY_POINT                                                   \
    extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
        fz::reader in(data, size);                                                        \
        if (in.byte() & 1u)                                                               \
            run<double>(in);                                                              \
        else                                                                              \
            run<float>(in);                                                               \
        return 0;                                                                         \
    }

/// Debug output, compiled in only with -DFZ_TRACE (to read what a crashing input decodes to).
#ifdef FZ_TRACE
#define FZ_LOG(...) std::fprintf(stderr, __VA_ARGS__)
#else
#define FZ_LOG(...) ((void)0)
#endif

namespace fz {

/// The fuzzer's bytes as a stream of values.
class reader {
public:
    reader(const std::uint8_t* data, std::size_t size) noexcept : p_(data), n_(size) {}

    /// Bytes left.
    std::size_t left() const noexcept { return n_ - i_; }
    bool empty() const noexcept { return i_ >= n_; }

    std::uint8_t byte() noexcept { return i_ < n_ ? p_[i_++] : std::uint8_t{0}; }
    std::uint16_t u16() noexcept { return static_cast<std::uint16_t>(byte() | (byte() << 8)); }
    std::uint32_t u32() noexcept {
        return static_cast<std::uint32_t>(u16()) | (static_cast<std::uint32_t>(u16()) << 16);
    }
    std::uint64_t u64() noexcept {
        return static_cast<std::uint64_t>(u32()) | (static_cast<std::uint64_t>(u32()) << 32);
    }

    /// An integer in [lo, hi] (inclusive).
    int range(int lo, int hi) noexcept {
        const unsigned span = static_cast<unsigned>(hi - lo) + 1u;
        return lo + static_cast<int>(u16() % span);
    }
    /// An index in [0, n), n > 0.
    std::size_t index(std::size_t n) noexcept { return static_cast<std::size_t>(u16()) % n; }
    bool boolean() noexcept { return (byte() & 1u) != 0; }

    /// A value uniform in [lo, hi] from 16 bits.
    template <class T>
    T uniform(T lo, T hi) noexcept {
        const T f = static_cast<T>(u16()) / T(65535);
        return lo + (hi - lo) * f;
    }

    /// Any scalar: special values (0, -0, +-1, NaN, +-inf, denormals, min, max, eps, pi, pi/2...),
    /// raw bit patterns (every float), values near the special points (a few ulps away), plain
    /// values in [-4, 4], and values of any magnitude (sign * 2^k * mantissa).
    template <class T>
    T any() noexcept {
        const std::uint8_t tag = byte();
        switch (tag % 8u) {
            case 0:
                return special<T>(byte());
            case 1:
                return raw<T>();
            case 2: {  // near a special point
                T v = special<T>(byte());
                const int steps = static_cast<int>(byte() % 9u) - 4;
                for (int k = 0; k < (steps < 0 ? -steps : steps); ++k)
                    v = std::nextafter(
                        v, steps < 0 ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity());
                return v;
            }
            case 3:
                return magnitude<T>(std::numeric_limits<T>::min_exponent - 3, std::numeric_limits<T>::max_exponent - 1);
            default:
                return uniform<T>(T(-4), T(4));
        }
    }

    /// A finite scalar (NaN and infinities replaced by a plain value).
    template <class T>
    T finite() noexcept {
        const T v = any<T>();
        return std::isfinite(v) ? v : uniform<T>(T(-4), T(4));
    }

    /// A finite scalar whose magnitude is 0 or 2^k with k in [emin, emax], or a plain value in [-4, 4]
    /// (the regimes where results are representable).
    template <class T>
    T bounded(int emin, int emax) noexcept {
        const std::uint8_t tag = byte();
        switch (tag % 6u) {
            case 0:
                return T(0);
            case 1:
                return special_bounded<T>(byte());
            case 2:
                return magnitude<T>(emin, emax);
            default:
                return uniform<T>(T(-4), T(4));
        }
    }

    /// sign * 2^k * (1 + f), k in [emin, emax].
    template <class T>
    T magnitude(int emin, int emax) noexcept {
        const int k = range(emin, emax);
        const T m = T(1) + static_cast<T>(u16()) / T(65536);
        const T v = std::ldexp(m, k);
        return boolean() ? -v : v;
    }

    template <class T>
    T raw() noexcept {
        if constexpr (sizeof(T) == 4) {
            const std::uint32_t b = u32();
            T v;
            std::memcpy(&v, &b, sizeof v);
            return v;
        } else {
            const std::uint64_t b = u64();
            T v;
            std::memcpy(&v, &b, sizeof v);
            return v;
        }
    }

    template <class T>
    static T special(std::uint8_t k) noexcept {
        using L = std::numeric_limits<T>;
        const T pi = T(3.14159265358979323846264338327950288L);
        switch (k % 24u) {
            case 0:
                return T(0);
            case 1:
                return -T(0);
            case 2:
                return T(1);
            case 3:
                return T(-1);
            case 4:
                return L::quiet_NaN();
            case 5:
                return L::infinity();
            case 6:
                return -L::infinity();
            case 7:
                return L::denorm_min();
            case 8:
                return -L::denorm_min();
            case 9:
                return L::min();
            case 10:
                return L::max();
            case 11:
                return -L::max();
            case 12:
                return L::epsilon();
            case 13:
                return pi;
            case 14:
                return -pi;
            case 15:
                return pi / T(2);
            case 16:
                return -pi / T(2);
            case 17:
                return T(2) * pi;
            case 18:
                return std::sqrt(L::epsilon());
            case 19:
                return T(1e-8);
            case 20:
                return T(0.5);
            case 21:
                return T(1e-20);
            case 22:
                return T(1) / std::sqrt(T(2));
            default:
                return T(1e10);
        }
    }
    template <class T>
    static T special_bounded(std::uint8_t k) noexcept {
        const T pi = T(3.14159265358979323846264338327950288L);
        switch (k % 12u) {
            case 0:
                return -T(0);
            case 1:
                return T(1);
            case 2:
                return T(-1);
            case 3:
                return pi;
            case 4:
                return -pi;
            case 5:
                return pi / T(2);
            case 6:
                return -pi / T(2);
            case 7:
                return T(0.5);
            case 8:
                return std::sqrt(std::numeric_limits<T>::epsilon());
            case 9:
                return T(1) / std::sqrt(T(2));
            case 10:
                return T(2) * pi;
            default:
                return T(1e-3);
        }
    }

    template <class T>
    xform::vec3<T> vec3_any() noexcept {
        const T x = any<T>(), y = any<T>(), z = any<T>();
        return {x, y, z};
    }
    template <class T>
    xform::vec3<T> vec3_bounded(int emin, int emax) noexcept {
        const T x = bounded<T>(emin, emax), y = bounded<T>(emin, emax), z = bounded<T>(emin, emax);
        return {x, y, z};
    }
    template <class T>
    xform::quat<T> quat_any() noexcept {
        const T x = any<T>(), y = any<T>(), z = any<T>(), w = any<T>();
        return xform::quat<T>::from_xyzw(x, y, z, w);
    }
    /// A quaternion with components bounded as `bounded`.
    template <class T>
    xform::quat<T> quat_bounded(int emin, int emax) noexcept {
        const T x = bounded<T>(emin, emax), y = bounded<T>(emin, emax), z = bounded<T>(emin, emax),
                w = bounded<T>(emin, emax);
        return xform::quat<T>::from_xyzw(x, y, z, w);
    }
    /// A rounded unit quaternion (normalize of a bounded non-zero one; the identity for zero).
    template <class T>
    xform::quat<T> unit_quat() noexcept {
        return xform::normalize(quat_bounded<T>(-20, 20));
    }

private:
    const std::uint8_t* p_;
    std::size_t n_;
    std::size_t i_ = 0;
};

// ---- metrics, in long double --------------------------------------------------------------------

/// x as long double (explicit: -Wdouble-promotion).
template <class T>
constexpr ld L(T x) noexcept {
    return static_cast<ld>(x);
}

template <class T>
constexpr ld eps() noexcept {
    return static_cast<ld>(std::numeric_limits<T>::epsilon());
}

template <class T>
bool is_nan(T v) noexcept {
    return v != v;
}
template <class T>
bool any_nan(const xform::quat<T>& q) noexcept {
    return is_nan(q.x) || is_nan(q.y) || is_nan(q.z) || is_nan(q.w);
}
template <class T>
bool all_nan(const xform::quat<T>& q) noexcept {
    return is_nan(q.x) && is_nan(q.y) && is_nan(q.z) && is_nan(q.w);
}
template <class T>
bool any_nan(const xform::vec3<T>& v) noexcept {
    return is_nan(v.x) || is_nan(v.y) || is_nan(v.z);
}
template <class T>
bool all_nan(const xform::vec3<T>& v) noexcept {
    return is_nan(v.x) && is_nan(v.y) && is_nan(v.z);
}
template <class M>
bool any_nan_m(const M& m) noexcept {
    const auto* d = m.data();
    for (std::size_t i = 0; i < sizeof(M) / sizeof(d[0]); ++i)
        if (is_nan(d[i])) return true;
    return false;
}
template <class M>
bool all_finite_m(const M& m) noexcept {
    const auto* d = m.data();
    for (std::size_t i = 0; i < sizeof(M) / sizeof(d[0]); ++i)
        if (!std::isfinite(d[i])) return false;
    return true;
}
template <class T>
bool finite_v(const xform::vec3<T>& v) noexcept {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
template <class T>
bool finite_q(const xform::quat<T>& q) noexcept {
    return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

/// Bitwise equality of two objects (NaN payloads and signed zeros included).
template <class A>
bool same_bits(const A& a, const A& b) noexcept {
    return std::memcmp(&a, &b, sizeof(A)) == 0;
}

/// |q| in long double.
template <class T>
ld norm_ld(const xform::quat<T>& q) noexcept {
    const ld x = L(q.x), y = L(q.y), z = L(q.z), w = L(q.w);
    return std::sqrt(x * x + y * y + z * z + w * w);
}
/// |1 - |q|| in eps of T.
template <class T>
ld unit_error(const xform::quat<T>& q) noexcept {
    return std::fabs(1.0L - norm_ld(q)) / eps<T>();
}

/// A 3x3 long double matrix, m[c][r] as xform (column-major).
struct lm3 {
    ld m[3][3];
    ld at(int r, int c) const noexcept { return m[c][r]; }
};
template <class T>
lm3 to_lm3(const xform::mat3<T>& a) noexcept {
    lm3 r;
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) r.m[c][k] = static_cast<ld>(a[c][k]);
    return r;
}
/// The rotation matrix of q / |q| in long double.
template <class T>
lm3 quat_lm3(const xform::quat<T>& q0) noexcept {
    const ld n = norm_ld(q0);
    const ld x = L(q0.x) / n, y = L(q0.y) / n, z = L(q0.z) / n, w = L(q0.w) / n;
    lm3 r;
    r.m[0][0] = 1 - 2 * (y * y + z * z);
    r.m[0][1] = 2 * (x * y + w * z);
    r.m[0][2] = 2 * (x * z - w * y);
    r.m[1][0] = 2 * (x * y - w * z);
    r.m[1][1] = 1 - 2 * (x * x + z * z);
    r.m[1][2] = 2 * (y * z + w * x);
    r.m[2][0] = 2 * (x * z + w * y);
    r.m[2][1] = 2 * (y * z - w * x);
    r.m[2][2] = 1 - 2 * (x * x + y * y);
    return r;
}
/// max |(R^T R - I)_ij| in eps of T.
template <class T>
ld orthogonality_error(const xform::mat3<T>& a) noexcept {
    const lm3 r = to_lm3(a);
    ld e = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            ld s = 0;
            for (int k = 0; k < 3; ++k) s += r.at(k, i) * r.at(k, j);
            const ld d = std::fabs(s - (i == j ? 1.0L : 0.0L));
            if (!(d <= e)) e = d;
        }
    return e / eps<T>();
}
inline ld det_lm3(const lm3& r) noexcept {
    return r.at(0, 0) * (r.at(1, 1) * r.at(2, 2) - r.at(1, 2) * r.at(2, 1)) -
           r.at(0, 1) * (r.at(1, 0) * r.at(2, 2) - r.at(1, 2) * r.at(2, 0)) +
           r.at(0, 2) * (r.at(1, 0) * r.at(2, 1) - r.at(1, 1) * r.at(2, 0));
}
/// The angle of A^T B (robust near 0 and pi: atan2 of the skew and symmetric parts), in radians.
inline ld rotation_distance(const lm3& a, const lm3& b) noexcept {
    ld d[3][3];  // d[r][c] = (A^T B)_rc
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            ld s = 0;
            for (int k = 0; k < 3; ++k) s += a.at(k, r) * b.at(k, c);
            d[r][c] = s;
        }
    const ld sx = (d[2][1] - d[1][2]) / 2, sy = (d[0][2] - d[2][0]) / 2, sz = (d[1][0] - d[0][1]) / 2;
    const ld s = std::sqrt(sx * sx + sy * sy + sz * sz);
    const ld c = (d[0][0] + d[1][1] + d[2][2] - 1) / 2;
    return std::atan2(s, c);
}
/// Rotation distance in eps of T between two matrices of T.
template <class T>
ld rotation_distance_eps(const xform::mat3<T>& a, const xform::mat3<T>& b) noexcept {
    return rotation_distance(to_lm3(a), to_lm3(b)) / eps<T>();
}
/// The angle (radians) between the rotations of two quaternions (any non-zero norm, any sign).
template <class T>
ld quat_angle_between(const xform::quat<T>& a, const xform::quat<T>& b) noexcept {
    const ld na = norm_ld(a), nb = norm_ld(b);
    const ld ax = L(a.x) / na, ay = L(a.y) / na, az = L(a.z) / na, aw = L(a.w) / na;
    const ld bx = L(b.x) / nb, by = L(b.y) / nb, bz = L(b.z) / nb, bw = L(b.w) / nb;
    // conj(a) * b
    const ld w = aw * bw + ax * bx + ay * by + az * bz;
    const ld x = aw * bx - ax * bw - ay * bz + az * by;
    const ld y = aw * by - ay * bw - az * bx + ax * bz;
    const ld z = aw * bz - az * bw - ax * by + ay * bx;
    return 2 * std::atan2(std::sqrt(x * x + y * y + z * z), std::fabs(w));
}
/// min(max |a - b|, max |a + b|) in long double (quaternion distance up to sign).
template <class T>
ld quat_distance_up_to_sign(const xform::quat<T>& a, const xform::quat<T>& b) noexcept {
    const ld d1 = std::fmax(std::fmax(std::fabs(L(a.x) - L(b.x)), std::fabs(L(a.y) - L(b.y))),
                            std::fmax(std::fabs(L(a.z) - L(b.z)), std::fabs(L(a.w) - L(b.w))));
    const ld d2 = std::fmax(std::fmax(std::fabs(L(a.x) + L(b.x)), std::fabs(L(a.y) + L(b.y))),
                            std::fmax(std::fabs(L(a.z) + L(b.z)), std::fabs(L(a.w) + L(b.w))));
    return std::fmin(d1, d2);
}
template <class T>
ld length_ld(const xform::vec3<T>& v) noexcept {
    const ld x = L(v.x), y = L(v.y), z = L(v.z);
    return std::sqrt(x * x + y * y + z * z);
}
template <class T>
ld max_abs_diff_ld(const xform::vec3<T>& a, const xform::vec3<T>& b) noexcept {
    return std::fmax(std::fmax(std::fabs(L(a.x) - L(b.x)), std::fabs(L(a.y) - L(b.y))), std::fabs(L(a.z) - L(b.z)));
}

}  // namespace fz

#endif  // XFORM_FUZZ_INPUT_HPP
