// xform: optional conversions to and from GLM types. Include only where GLM is available;
// xform itself never needs GLM.
//
// Conversions go through named fields (x, y, z, w; m[c][r]), never through GLM's w-first
// quaternion constructor, so they are right whatever GLM's quaternion storage order is.
// GLM's matrices are column-major like xform's: `to_glm(m)[c][r] == m[c][r]`.
#ifndef XFORM_GLM_HPP
#define XFORM_GLM_HPP

#include <glm/gtc/quaternion.hpp>
#include <glm/mat2x2.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "mat.hpp"
#include "quat.hpp"

XFORM_NAMESPACE_BEGIN

template <class T>
[[nodiscard]] inline glm::vec<2, T, glm::defaultp> to_glm(const vec2<T>& v) noexcept { return {v.x, v.y}; }
template <class T>
[[nodiscard]] inline glm::vec<3, T, glm::defaultp> to_glm(const vec3<T>& v) noexcept { return {v.x, v.y, v.z}; }
template <class T>
[[nodiscard]] inline glm::vec<4, T, glm::defaultp> to_glm(const vec4<T>& v) noexcept { return {v.x, v.y, v.z, v.w}; }

template <class T, glm::qualifier Q>
[[nodiscard]] inline vec2<T> from_glm(const glm::vec<2, T, Q>& v) noexcept { return {v.x, v.y}; }
template <class T, glm::qualifier Q>
[[nodiscard]] inline vec3<T> from_glm(const glm::vec<3, T, Q>& v) noexcept { return {v.x, v.y, v.z}; }
template <class T, glm::qualifier Q>
[[nodiscard]] inline vec4<T> from_glm(const glm::vec<4, T, Q>& v) noexcept { return {v.x, v.y, v.z, v.w}; }

/// To a GLM quaternion by named fields: to_glm(q).x == q.x, ..., to_glm(q).w == q.w.
template <class T>
[[nodiscard]] inline glm::qua<T, glm::defaultp> to_glm(const quat<T>& q) noexcept {
    glm::qua<T, glm::defaultp> g;
    g.x = q.x;
    g.y = q.y;
    g.z = q.z;
    g.w = q.w;
    return g;
}
template <class T, glm::qualifier Q>
[[nodiscard]] inline quat<T> from_glm(const glm::qua<T, Q>& g) noexcept { return quat<T>::from_xyzw(g.x, g.y, g.z, g.w); }

template <class T>
[[nodiscard]] inline glm::mat<2, 2, T, glm::defaultp> to_glm(const mat2<T>& m) noexcept {
    glm::mat<2, 2, T, glm::defaultp> g;
    for (int c = 0; c < 2; ++c) g[c] = to_glm(m[c]);
    return g;
}
template <class T>
[[nodiscard]] inline glm::mat<3, 3, T, glm::defaultp> to_glm(const mat3<T>& m) noexcept {
    glm::mat<3, 3, T, glm::defaultp> g;
    for (int c = 0; c < 3; ++c) g[c] = to_glm(m[c]);
    return g;
}
template <class T>
[[nodiscard]] inline glm::mat<4, 4, T, glm::defaultp> to_glm(const mat4<T>& m) noexcept {
    glm::mat<4, 4, T, glm::defaultp> g;
    for (int c = 0; c < 4; ++c) g[c] = to_glm(m[c]);
    return g;
}
template <class T, glm::qualifier Q>
[[nodiscard]] inline mat2<T> from_glm(const glm::mat<2, 2, T, Q>& g) noexcept { return {from_glm(g[0]), from_glm(g[1])}; }
template <class T, glm::qualifier Q>
[[nodiscard]] inline mat3<T> from_glm(const glm::mat<3, 3, T, Q>& g) noexcept {
    return {from_glm(g[0]), from_glm(g[1]), from_glm(g[2])};
}
template <class T, glm::qualifier Q>
[[nodiscard]] inline mat4<T> from_glm(const glm::mat<4, 4, T, Q>& g) noexcept {
    return {from_glm(g[0]), from_glm(g[1]), from_glm(g[2]), from_glm(g[3])};
}

XFORM_NAMESPACE_END

#endif // XFORM_GLM_HPP
