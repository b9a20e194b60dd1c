// ctest case format.libcxx (tests/extra_tests.cmake, run by tests/standalone/check_format.cmake):
// <xform/format.hpp> with clang++-16 -stdlib=libc++ -fexperimental-library -std=c++20, where
// <format> exists. Asserts exact strings for each type, that a floating-point spec applies to
// every component, and that an empty spec gives exactly what operator<< (io.hpp) prints on a
// default-state stream. Prints each mismatch and returns 1 if there is any.
#include <xform/format.hpp>
#include <xform/io.hpp>

#include <cstdio>
#include <format>
#include <limits>
#include <sstream>
#include <string>

static_assert(XFORM_HAS_FORMAT == 1, "xform/format.hpp should be enabled with libc++ 16 and C++20");

namespace {

int failures = 0;

void expect_eq(const std::string& got, const std::string& want, const char* what) {
    if (got != want) {
        std::printf("MISMATCH %s\n    got:  \"%s\"\n    want: \"%s\"\n", what, got.c_str(), want.c_str());
        ++failures;
    }
}

void expect_eq(const std::wstring& got, const std::wstring& want, const char* what) {
    if (got != want) {
        std::printf("MISMATCH %s (wide)\n    got:  \"%ls\"\n    want: \"%ls\"\n", what, got.c_str(), want.c_str());
        ++failures;
    }
}

template <class X>
std::string streamed(const X& x) {
    std::ostringstream os;
    os << x;
    return os.str();
}

/// std::format("{}", x) equals operator<<.
template <class X>
void expect_like_stream(const X& x, const char* what) {
    expect_eq(std::format("{}", x), streamed(x), what);
}

template <class T>
void like_stream_for() {
    using namespace xform;
    const T inf = std::numeric_limits<T>::infinity();
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const T third = T(1) / T(3);
    expect_like_stream(vec2<T>(T(1), T(-2.5)), "vec2 vs operator<<");
    expect_like_stream(vec3<T>(T(0.1), T(-0.25), T(1e10)), "vec3 vs operator<<");
    expect_like_stream(vec4<T>(T(0.5), -T(0), third, T(1234567)), "vec4 vs operator<<");
    expect_like_stream(vec3<T>(inf, -inf, nan), "vec3 inf/nan vs operator<<");
    expect_like_stream(vec3<T>(T(1e-7), T(123456), T(-2)), "vec3 small/large vs operator<<");
    expect_like_stream(mat2<T>::from_rows({T(1), T(2)}, {T(3), third}), "mat2 vs operator<<");
    expect_like_stream(mat3<T>::from_columns({T(1), T(2), T(3)}, {T(4), T(5), T(6)}, {T(7), T(8), T(9)}),
                       "mat3 vs operator<<");
    mat4<T> m;
    m[3] = vec4<T>(T(5), T(6), T(7), T(1));
    expect_like_stream(m, "mat4 vs operator<<");
    expect_like_stream(quat<T>::from_wxyz(third, T(1), T(2), T(3)), "quat vs operator<<");
    expect_like_stream(aabb<T>::from_lo_hi(vec3<T>(T(-1), T(-2), T(-3)), vec3<T>(T(1), T(2), T(3))), "aabb vs operator<<");
    expect_like_stream(aabb<T>(), "empty aabb vs operator<<");
    expect_like_stream(aabb2<T>::from_lo_hi(vec2<T>(T(0), T(0)), vec2<T>(T(0.5), T(2))), "aabb2 vs operator<<");
    expect_like_stream(deg<T>{T(90)}, "deg vs operator<<");
    expect_like_stream(rad<T>{third}, "rad vs operator<<");
}

} // namespace

int main() {
    using namespace xform;
    using namespace xform::literals;

    // Default spec: operator<<'s text.
    expect_eq(std::format("{}", vec3f{1, 2.5f, -3}), "(1, 2.5, -3)", "{} vec3f");
    expect_eq(std::format("{}", vec2d{1, -2.5}), "(1, -2.5)", "{} vec2d");
    expect_eq(std::format("{}", vec4f{0.5f, -0.0f, 1.0f / 3.0f, 4}), "(0.5, -0, 0.333333, 4)", "{} vec4f");
    expect_eq(std::format("{}", quatf::from_wxyz(4, 1, 2, 3)), "quat(x=1, y=2, z=3, w=4)", "{} quatf");
    expect_eq(std::format("{}", quatd()), "quat(x=0, y=0, z=0, w=1)", "{} identity quatd");
    expect_eq(std::format("{}", mat3f::from_columns({1, 2, 3}, {4, 5, 6}, {7, 8, 9})),
              "[1, 4, 7; 2, 5, 8; 3, 6, 9]", "{} mat3f (rows printed)");
    expect_eq(std::format("{}", mat2d::from_rows({1, 2}, {3, 4})), "[1, 2; 3, 4]", "{} mat2d");
    expect_eq(std::format("{}", mat4d()), "[1, 0, 0, 0; 0, 1, 0, 0; 0, 0, 1, 0; 0, 0, 0, 1]", "{} mat4d");
    expect_eq(std::format("{}", aabbf::from_lo_hi(vec3f(0, 0, 0), vec3f(1, 2, 3))), "[(0, 0, 0) .. (1, 2, 3)]", "{} aabbf");
    expect_eq(std::format("{}", aabb2d()), "[(inf, inf) .. (-inf, -inf)]", "{} empty aabb2d");
    expect_eq(std::format("{}", 90_deg), "90 deg", "{} deg");
    expect_eq(std::format("{}", 1.5_radf), "1.5 rad", "{} rad");
    expect_eq(std::format("{}", vec3d(1e10, 1e-5, 1234567)), "(1e+10, 1e-05, 1.23457e+06)", "{} exponents");

    // A floating-point spec applies to each component.
    expect_eq(std::format("{:.2f}", vec3f{1, 2.5f, -3}), "(1.00, 2.50, -3.00)", "{:.2f} vec3f");
    expect_eq(std::format("{:.3f}", quatf::from_wxyz(0.5f, 0.5f, -0.5f, 0.5f)),
              "quat(x=0.500, y=-0.500, z=0.500, w=0.500)", "{:.3f} quatf");
    expect_eq(std::format("{:.3}", quatf()), "quat(x=0, y=0, z=0, w=1)", "{:.3} quatf");
    expect_eq(std::format("{}", vec2f{1.0f / 3, 0}), "(0.333333, 0)", "{} vec2f third");
    expect_eq(std::format("{:.1f}", mat3d()), "[1.0, 0.0, 0.0; 0.0, 1.0, 0.0; 0.0, 0.0, 1.0]", "{:.1f} mat3d");
    expect_eq(std::format("{:6.2f}", vec2f{1, -2}), "(  1.00,  -2.00)", "{:6.2f} width per component");
    expect_eq(std::format("{:*<5}", vec2d{1, 2}), "(1****, 2****)", "{:*<5} fill and align");
    expect_eq(std::format("{:+.1e}", vec2d{1500, -0.25}), "(+1.5e+03, -2.5e-01)", "{:+.1e}");
    expect_eq(std::format("{:.{}f}", vec2d{1, 2}, 3), "(1.000, 2.000)", "{:.{}f} dynamic precision");
    expect_eq(std::format("{:.0f}", 90_deg), "90 deg", "{:.0f} deg");
    expect_eq(std::format("{:.2f}", aabb2f::from_lo_hi(vec2f(0, 0), vec2f(1, 1))), "[(0.00, 0.00) .. (1.00, 1.00)]", "{:.2f} aabb2f");
    expect_eq(std::format("{:g}", vec3f{1, 2.5f, -3}), std::format("{}", vec3f{1, 2.5f, -3}), "{:g} == {}");
    expect_eq(std::format("v = {} and q = {:.1f}!", vec2f{1, 2}, quatf()), "v = (1, 2) and q = quat(x=0.0, y=0.0, z=0.0, w=1.0)!",
              "two arguments in one string");

    // Wide format strings.
    expect_eq(std::format(L"{}", vec3f{1, 2.5f, -3}), std::wstring(L"(1, 2.5, -3)"), "{} vec3f");
    expect_eq(std::format(L"{:.1f}", quatd()), std::wstring(L"quat(x=0.0, y=0.0, z=0.0, w=1.0)"), "{:.1f} quatd");

    // std::format_to and formatted_size go through the same formatter.
    std::string buf;
    std::format_to(std::back_inserter(buf), "{:.1f}", vec2f{1, 2});
    expect_eq(buf, "(1.0, 2.0)", "format_to");
    if (std::formatted_size("{}", mat3f()) != std::string("[1, 0, 0; 0, 1, 0; 0, 0, 1]").size()) {
        std::printf("MISMATCH formatted_size of mat3f\n");
        ++failures;
    }

    like_stream_for<float>();
    like_stream_for<double>();

    if (failures) {
        std::printf("format_libcxx: %d mismatches\n", failures);
        return 1;
    }
    std::printf("format_libcxx: all checks passed\n");
    return 0;
}
