// xform: header-only C++17 library of 3D (and 2D) transforms and rotations.
//
// ============================================================================================
// CONVENTIONS (fixed; each is tested in tests/test_conventions.cpp, see docs/conventions.md)
// --------------------------------------------------------------------------------------------
//  handedness    right-handed: cross(x, y) == z.
//  vectors       column vectors, transformed as M * v.
//  storage       column-major: m[c] is column c, m[c][r] the element in row r (as GLM and
//                OpenGL); the columns of a linear map are the images of the basis vectors.
//  composition   a * b applies b first, for matrices, quaternions and rigid transforms alike:
//                Rz * Ry * Rx applies Rx first.
//  quaternions   Hamilton, i*j = k; stored x, y, z, w (vector part then scalar, the lecture's
//                q = (z, s)); unit quaternions rotate actively: x' = q x q*.
//  construction  quat has no positional four-scalar constructor: quat::from_xyzw,
//                quat::from_wxyz, quat(vec3 v, T w). Defaults: vec zero, mat identity, quat
//                identity; the xform::uninit tag leaves storage uninitialized.
//  angles        an angle parameter is a plain T in radians; deg<T>/rad<T> and the literals
//                90_deg (double), 90_degf (float), 1.5_rad, 1.5_radf convert to radians of
//                their own type only: no silent float/double mixing.
//  scalars       T is float or double (static_assert); float and double never mix implicitly.
//  errors        no exceptions: bad data gets a documented result (a fallback, NaN for NaN, or
//                an optional from a try_ function); preconditions are checked in debug builds
//                by a replaceable hook (xform::set_assert_handler, or define XFORM_ASSERT).
//  constexpr     every function that needs no <cmath> is constexpr; all are noexcept and the
//                pure ones [[nodiscard]].
//  Lie groups    so3::plus(x, tau) is the right plus x * exp(tau) (plus_left: exp(tau) * x);
//                minus(y, x) = log(x^-1 y); a twist (se3.hpp) is (linear, angular), rho then phi,
//                and the rows and columns of every 6x6 matrix follow that order.
//  hierarchies   world = world(parent) * local, parents stored before children; edits return
//                a status and a refused edit changes nothing; handles outlive other nodes' edits.
// ============================================================================================
#ifndef XFORM_XFORM_HPP
#define XFORM_XFORM_HPP

#include "config.hpp"
#include "angle.hpp"
#include "vec.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "inverse.hpp"
#include "affine.hpp"
#include "projection.hpp"
#include "frame.hpp"
#include "decompose.hpp"
#include "rigid.hpp"
#include "trs.hpp"
#include "bounds.hpp"
#include "euler.hpp"
#include "interpolate.hpp"
#include "quat_exp.hpp"
#include "so3.hpp"
#include "se3.hpp"
#include "dual_quat.hpp"
#include "average.hpp"
#include "random.hpp"
#include "swing_twist.hpp"
#include "spline.hpp"
#include "hierarchy.hpp"
#include "matrix_stack.hpp"
#include "box_tree.hpp"
#include "scene_graph.hpp"
#include "batch.hpp"
#include "io.hpp"

#endif // XFORM_XFORM_HPP
