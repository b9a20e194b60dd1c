// Test support: seeded generators and the input regimes of ../shared/ALGORITHMS.md.
//
// Every generator is seeded from XFORM_TEST_SEED when set, otherwise from a fixed default, and
// the seed is printed (once per process and in every failure message via `seed_trace()`), so
// any failure reproduces with `XFORM_TEST_SEED=<seed> ctest -R <name>`.
#ifndef XFORM_TEST_GENERATORS_HPP
#define XFORM_TEST_GENERATORS_HPP

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>
#include <xform/quat.hpp>

#include "reference.hpp"

namespace xt {

/// The suite's seed: XFORM_TEST_SEED from the environment, or 20261212.
inline std::uint64_t test_seed() {
    static const std::uint64_t seed = [] {
        const char* s = std::getenv("XFORM_TEST_SEED");
        const std::uint64_t v = s ? std::strtoull(s, nullptr, 10) : 20261212ull;
        std::printf("[xform] XFORM_TEST_SEED=%llu\n", static_cast<unsigned long long>(v));
        return v;
    }();
    return seed;
}

/// A string for SCOPED_TRACE so that every failure names the seed.
inline std::string seed_trace() { return "XFORM_TEST_SEED=" + std::to_string(test_seed()); }

/// Seeded generator; `stream` separates independent uses within one test.
class rng {
public:
    explicit rng(std::uint64_t stream = 0) : gen_(test_seed() * 0x9E3779B97F4A7C15ull + stream) {}
    /// Uniform in [lo, hi).
    ld uniform(ld lo = 0, ld hi = 1) { return lo + (hi - lo) * static_cast<ld>(u01_(gen_)); }
    /// Standard normal.
    ld normal() { return static_cast<ld>(n01_(gen_)); }
    /// Uniformly distributed unit vector (normalized Gaussian), in long double.
    lvec3 unit_vector() {
        for (;;) {
            lvec3 v{normal(), normal(), normal()};
            const ld n = length(v);
            if (n > 1e-3L) return v / n;
        }
    }
    /// Uniformly distributed unit quaternion (Shoemake 1992), in long double.
    lquat unit_quat() {
        const ld u1 = uniform(), u2 = uniform(0, 2 * pi()), u3 = uniform(0, 2 * pi());
        const ld a = std::sqrt(1 - u1), b = std::sqrt(u1);
        return {a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)};
    }
    std::mt19937_64& engine() { return gen_; }
    static constexpr ld pi() { return 3.141592653589793238462643383279502884L; }

private:
    std::mt19937_64 gen_;
    std::uniform_real_distribution<double> u01_{0.0, 1.0};
    std::normal_distribution<double> n01_{0.0, 1.0};
};

/// A T drawn uniformly from [lo, hi) (rounded from long double).
template <class T>
T uniform_t(rng& r, ld lo, ld hi) {
    return static_cast<T>(r.uniform(lo, hi));
}
/// A vec3<T> with coordinates drawn uniformly from [lo, hi), x first (one draw per statement:
/// a fixed order on every compiler).
template <class T>
xform::vec3<T> uniform_vec3(rng& r, ld lo, ld hi) {
    const T x = uniform_t<T>(r, lo, hi);
    const T y = uniform_t<T>(r, lo, hi);
    const T z = uniform_t<T>(r, lo, hi);
    return {x, y, z};
}

/// Rounds a long double vector to T and back: the exact input that T code sees.
template <class T>
lvec3 rounded(lvec3 v) {
    return to_ld(from_ld<T>(v));
}

/// Rotation angles of the regimes in ALGORITHMS.md, representable in T: 0, -0, the smallest
/// denormal, 1e-20, 1e-8, sqrt(eps), 1e-4, 1e-2, 1, pi/2, pi - 1e-2 ... pi - 1e-12 (those distinct
/// from pi in T), the T neighbours of pi, and pi itself.
template <class T>
std::vector<T> angle_regimes() {
    const T pi_t = static_cast<T>(rng::pi());
    std::vector<T> a = {T(0),
                        -T(0),
                        std::numeric_limits<T>::denorm_min(),
                        static_cast<T>(1e-20L),
                        static_cast<T>(1e-8L),
                        std::sqrt(std::numeric_limits<T>::epsilon()),
                        static_cast<T>(1e-4L),
                        static_cast<T>(1e-2L),
                        T(1),
                        static_cast<T>(rng::pi() / 2)};
    for (ld d : {1e-2L, 1e-4L, 1e-6L, 1e-8L, 1e-10L, 1e-12L}) {
        const T v = static_cast<T>(rng::pi() - d);
        if (v != pi_t) a.push_back(v);
    }
    a.push_back(std::nextafter(pi_t, T(0)));
    a.push_back(pi_t);
    a.push_back(std::nextafter(pi_t, T(4)));
    return a;
}

/// Axes worth testing: the coordinate axes (both signs), (1,1,1)/sqrt(3), and `n` random ones,
/// each rounded to T and renormalized in long double.
template <class T>
std::vector<lvec3> axis_regimes(rng& r, int n) {
    const ld s = 1 / std::sqrt(3.0L);
    std::vector<lvec3> axes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}, {s, s, s}, {-s, s, -s}};
    for (int i = 0; i < n; ++i) axes.push_back(r.unit_vector());
    return axes;
}

using Scalars = ::testing::Types<float, double>;

/// "float" or "double", for test names and measurement labels.
template <class T>
const char* type_name() {
    return std::is_same_v<T, float> ? "float" : "double";
}

/// Names typed-test instantiations "float" and "double" (`Rotation/float.ToMat3...`); also
/// gives TYPED_TEST_SUITE its third argument, which clang in C++17 -Wpedantic requires.
struct ScalarNames {
    template <class T>
    static std::string GetName(int) {
        return type_name<T>();
    }
};

} // namespace xt

#endif // XFORM_TEST_GENERATORS_HPP
