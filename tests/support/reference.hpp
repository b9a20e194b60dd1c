// Test support: long double reference types and the error metrics of the conformance suite.
//
// A reference is the defining formula evaluated in long double (64-bit mantissa on x86, 11 bits
// more than double) from the *rounded* inputs, so a test measures the algorithm, not the
// rounding of its input. Every metric returns long double; divide by `eps<T>()` to get units
// of the tested type's epsilon.
#ifndef XFORM_TEST_REFERENCE_HPP
#define XFORM_TEST_REFERENCE_HPP

#include <cmath>
#include <limits>
#include <ostream>

#include <xform/mat.hpp>
#include <xform/quat.hpp>

namespace xt {

using ld = long double;

template <class T>
constexpr ld eps() {
    return static_cast<ld>(std::numeric_limits<T>::epsilon());
}
/// A quiet NaN and infinity of T, for the edge-case inputs.
template <class T>
T nan_v() {
    return std::numeric_limits<T>::quiet_NaN();
}
template <class T>
T inf_v() {
    return std::numeric_limits<T>::infinity();
}

// ---- the xform type of a given size ---------------------------------------------------------

template <class T, int N>
struct vec_of;
template <class T>
struct vec_of<T, 2> {
    using type = xform::vec2<T>;
};
template <class T>
struct vec_of<T, 3> {
    using type = xform::vec3<T>;
};
template <class T>
struct vec_of<T, 4> {
    using type = xform::vec4<T>;
};
template <class T, int N>
using vec_t = typename vec_of<T, N>::type;

template <class T, int N>
struct mat_of;
template <class T>
struct mat_of<T, 2> {
    using type = xform::mat2<T>;
};
template <class T>
struct mat_of<T, 3> {
    using type = xform::mat3<T>;
};
template <class T>
struct mat_of<T, 4> {
    using type = xform::mat4<T>;
};
template <class T, int N>
using mat_t = typename mat_of<T, N>::type;

// ---- long double vectors, matrices and quaternions -----------------------------------------

struct lvec3 {
    ld x = 0, y = 0, z = 0;
    ld operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    ld& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};
inline lvec3 operator+(lvec3 a, lvec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline lvec3 operator-(lvec3 a, lvec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline lvec3 operator-(lvec3 a) { return {-a.x, -a.y, -a.z}; }
inline lvec3 operator*(lvec3 a, ld s) { return {a.x * s, a.y * s, a.z * s}; }
inline lvec3 operator*(ld s, lvec3 a) { return a * s; }
inline lvec3 operator/(lvec3 a, ld s) { return {a.x / s, a.y / s, a.z / s}; }
inline ld dot(lvec3 a, lvec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline lvec3 cross(lvec3 a, lvec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
/// Euclidean length, scaled so that tiny and huge vectors do not under- or overflow.
inline ld length(lvec3 a) {
    const ld m = std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z)));
    if (!(m > 0) || !std::isfinite(m)) return m;
    const lvec3 s = a / m;
    return m * std::sqrt(dot(s, s));
}
inline lvec3 normalize(lvec3 a) { return a / length(a); }

/// 3x3 matrix, column-major like xform: c[j] is column j.
struct lmat3 {
    lvec3 c[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    ld at(int r, int col) const { return c[col][r]; }
    ld& at(int r, int col) { return c[col][r]; }
};
inline lvec3 operator*(const lmat3& m, lvec3 v) { return m.c[0] * v.x + m.c[1] * v.y + m.c[2] * v.z; }
inline lmat3 operator*(const lmat3& a, const lmat3& b) {
    lmat3 r;
    for (int j = 0; j < 3; ++j) r.c[j] = a * b.c[j];
    return r;
}
inline lmat3 transpose(const lmat3& m) {
    lmat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.at(i, j) = m.at(j, i);
    return r;
}
inline lmat3 operator+(const lmat3& a, const lmat3& b) {
    lmat3 r;
    for (int j = 0; j < 3; ++j) r.c[j] = a.c[j] + b.c[j];
    return r;
}
inline lmat3 operator*(const lmat3& a, ld s) {
    lmat3 r;
    for (int j = 0; j < 3; ++j) r.c[j] = a.c[j] * s;
    return r;
}
/// The skew-symmetric cross-product matrix: hat(a) * v == cross(a, v).
inline lmat3 hat(lvec3 a) {
    lmat3 r;
    r.c[0] = {0, a.z, -a.y};
    r.c[1] = {-a.z, 0, a.x};
    r.c[2] = {a.y, -a.x, 0};
    return r;
}
inline ld det(const lmat3& m) { return dot(m.c[0], cross(m.c[1], m.c[2])); }

/// Quaternion (x, y, z, w), Hamilton convention.
struct lquat {
    ld x = 0, y = 0, z = 0, w = 1;
    lvec3 vec() const { return {x, y, z}; }
};
inline lquat make_lquat(lvec3 v, ld w) { return {v.x, v.y, v.z, w}; }
inline lquat operator*(const lquat& a, const lquat& b) {
    const lvec3 v = b.vec() * a.w + a.vec() * b.w + cross(a.vec(), b.vec());
    return make_lquat(v, a.w * b.w - dot(a.vec(), b.vec()));
}
inline lquat conj(const lquat& q) { return {-q.x, -q.y, -q.z, q.w}; }
inline ld norm(const lquat& q) {
    const ld m = std::fmax(std::fmax(std::fabs(q.x), std::fabs(q.y)), std::fmax(std::fabs(q.z), std::fabs(q.w)));
    if (!(m > 0) || !std::isfinite(m)) return m;
    const ld a = q.x / m, b = q.y / m, c = q.z / m, d = q.w / m;
    return m * std::sqrt(a * a + b * b + c * c + d * d);
}
inline lquat normalize(const lquat& q) {
    const ld n = norm(q);
    return {q.x / n, q.y / n, q.z / n, q.w / n};
}
/// Rotation matrix of a (not necessarily unit) quaternion: the sandwich divided by |q|^2.
inline lmat3 to_lmat3(const lquat& q0) {
    const lquat q = normalize(q0);
    const ld x = q.x, y = q.y, z = q.z, w = q.w;
    lmat3 r;
    r.c[0] = {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
    r.c[1] = {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)};
    r.c[2] = {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
    return r;
}
/// The rotation by `angle` radians about the unit `axis` (long double Rodrigues, slide 30).
inline lmat3 rodrigues(lvec3 unit_axis, ld angle) {
    const lmat3 k = hat(unit_axis);
    return lmat3{} + k * std::sin(angle) + (k * k) * (1 - std::cos(angle));
}
/// The quaternion of the rotation by `angle` about the unit `axis`.
inline lquat axis_angle_lquat(lvec3 unit_axis, ld angle) {
    return make_lquat(unit_axis * std::sin(angle / 2), std::cos(angle / 2));
}
/// The quaternion of a rotation vector r = axis * angle.
inline lquat exp_lquat(lvec3 r) {
    const ld t = length(r);
    if (t == 0) return make_lquat(r * 0.5L, 1);
    return make_lquat(r * (std::sin(t / 2) / t), std::cos(t / 2));
}
/// Rotates v by the unit quaternion q (the sandwich q v q*).
inline lvec3 rotate(const lquat& q, lvec3 v) { return (q * make_lquat(v, 0) * conj(q)).vec(); }

// ---- conversions from xform types -----------------------------------------------------------

template <class T>
lvec3 to_ld(const xform::vec3<T>& v) {
    return {static_cast<ld>(v.x), static_cast<ld>(v.y), static_cast<ld>(v.z)};
}
template <class T>
lquat to_ld(const xform::quat<T>& q) {
    return {static_cast<ld>(q.x), static_cast<ld>(q.y), static_cast<ld>(q.z), static_cast<ld>(q.w)};
}
template <class T>
lmat3 to_ld(const xform::mat3<T>& m) {
    lmat3 r;
    for (int j = 0; j < 3; ++j) r.c[j] = to_ld(m[j]);
    return r;
}
template <class T>
xform::vec3<T> from_ld(lvec3 v) {
    return {static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z)};
}
template <class T>
xform::quat<T> from_ld(const lquat& q) {
    return xform::quat<T>::from_xyzw(static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z), static_cast<T>(q.w));
}
template <class T>
xform::mat3<T> from_ld(const lmat3& m) {
    return {from_ld<T>(m.c[0]), from_ld<T>(m.c[1]), from_ld<T>(m.c[2])};
}

// ---- error metrics (long double, in radians or absolute units) -------------------------------

/// The larger of a and b, NaN if either is NaN (std::fmax drops a NaN: a metric must not).
inline ld max_nan(ld a, ld b) {
    if (a != a || b != b) return std::numeric_limits<ld>::quiet_NaN();
    return a > b ? a : b;
}

/// Angle of the rotation R_ref^T * R in [0, pi]: atan2 of |vee(M - M^T)| / 2 and (tr M - 1) / 2,
/// accurate for small and large differences alike. Meaningful when both are rotations.
inline ld rotation_distance(const lmat3& ref, const lmat3& test) {
    const lmat3 m = transpose(ref) * test;
    const lvec3 s = {m.at(2, 1) - m.at(1, 2), m.at(0, 2) - m.at(2, 0), m.at(1, 0) - m.at(0, 1)};
    const ld c = (m.at(0, 0) + m.at(1, 1) + m.at(2, 2) - 1) / 2;
    return std::atan2(length(s) / 2, c);
}
template <class T>
ld rotation_distance(const lmat3& ref, const xform::mat3<T>& test) {
    return rotation_distance(ref, to_ld(test));
}

/// Rotation angle between two quaternions, sign-safe: 2 atan2(|vec(a* b)|, |w(a* b)|).
inline ld quat_rotation_distance(const lquat& a, const lquat& b) {
    const lquat r = conj(a) * b;
    return 2 * std::atan2(length(r.vec()), std::fabs(r.w));
}
template <class T>
ld quat_rotation_distance(const lquat& ref, const xform::quat<T>& test) {
    return quat_rotation_distance(ref, to_ld(test));
}

/// Component distance up to sign: min(max|ref - q|, max|ref + q|).
template <class T>
ld quat_distance_up_to_sign(const lquat& ref, const xform::quat<T>& test) {
    const lquat q = to_ld(test);
    const ld d1 = max_nan(max_nan(std::fabs(ref.x - q.x), std::fabs(ref.y - q.y)),
                          max_nan(std::fabs(ref.z - q.z), std::fabs(ref.w - q.w)));
    const ld d2 = max_nan(max_nan(std::fabs(ref.x + q.x), std::fabs(ref.y + q.y)),
                          max_nan(std::fabs(ref.z + q.z), std::fabs(ref.w + q.w)));
    return std::fmin(d1, d2);
}

/// |1 - |q||, computed in long double.
template <class T>
ld unit_norm_error(const xform::quat<T>& q) {
    return std::fabs(1 - norm(to_ld(q)));
}

/// max |(R^T R - I)_ij|, computed in long double.
template <class T>
ld orthogonality_error(const xform::mat3<T>& r) {
    const lmat3 m = to_ld(r);
    const lmat3 p = transpose(m) * m;
    ld e = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) e = max_nan(e, std::fabs(p.at(i, j) - (i == j ? 1 : 0)));
    return e;
}

/// max |ref_ij - m_ij|.
template <class T>
ld max_abs_diff(const lmat3& ref, const xform::mat3<T>& m) {
    ld e = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) e = max_nan(e, std::fabs(ref.at(i, j) - static_cast<ld>(m[j][i])));
    return e;
}

/// max |ref_i - v_i|.
template <class T>
ld max_abs_diff(lvec3 ref, const xform::vec3<T>& v) {
    const lvec3 d = ref - to_ld(v);
    return max_nan(max_nan(std::fabs(d.x), std::fabs(d.y)), std::fabs(d.z));
}

inline std::ostream& operator<<(std::ostream& os, lvec3 v) { return os << '(' << v.x << ", " << v.y << ", " << v.z << ')'; }
inline std::ostream& operator<<(std::ostream& os, const lquat& q) {
    return os << "lquat(x=" << q.x << ", y=" << q.y << ", z=" << q.z << ", w=" << q.w << ')';
}

} // namespace xt

#endif // XFORM_TEST_REFERENCE_HPP
