// The README's API tour, compiled and run by ctest (example.tour): every snippet in the
// README's "API tour" section is here, and each checks what the README says it does.
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include <xform/xform.hpp>

namespace {
int failures = 0;
void check(bool ok, const char* what) {
    std::printf("%-64s %s\n", what, ok ? "ok" : "FAILED");
    if (!ok) ++failures;
}
}  // namespace

int main() {
    using namespace xform;
    using namespace xform::literals;

    // --- Vectors, matrices, quaternions, angles -------------------------------------------
    const vec3d v(1, 2, 3);
    const mat3d m = mat3d::from_rows({1, 2, 0}, {0, 1, 0}, {0, 0, 1});  // m[c] is column c
    const quatd q = quatd::from_wxyz(1, 0, 0, 0);                     // never a positional ctor
    check(m * vec3d::unit_y() == m[1], "columns are the images of the axes");
    check(q == quatd::identity() && dot(v, v) == 14, "named constructors, dot");
    check(normalize(vec3d(1e-200, 0, 0)) == vec3d(1, 0, 0), "normalize is right for tiny vectors");
    const double a = 90_deg;  // radians
    check(a == pi_v<double> / 2, "90_deg is pi/2 radians");

    // --- Rotations ---------------------------------------------------------------------------
    const quatd r = quat_from_axis_angle(vec3d::unit_z(), 90_deg);
    check(approx_equal(rotate(r, vec3d::unit_x()), vec3d::unit_y()), "rotations are active: z-90 maps x to y");
    const mat3d rm = to_mat3(r);
    check(same_rotation(to_quat(rm), r), "to_mat3 / to_quat (Shepperd) round trip");
    const vec3d rv = rotation_vector(rm);  // log map, exact at 0 and pi
    check(approx_equal(rv, vec3d(0, 0, pi_v<double> / 2)), "rotation_vector is axis * angle");
    check(approx_equal(mat3_from_rotation_vector(rv), rm), "exp map back to the matrix");
    check(angle(r) == pi_v<double> / 2 && axis(r) == vec3d::unit_z(), "angle and axis of a quaternion");
    const quatd tiny = quat_from_rotation_vector(vec3d(1e-300, 0, 0));
    check(tiny.x == 5e-301, "a tiny rotation vector is kept, not rounded to identity");

    // --- Transforms ----------------------------------------------------------------------------
    const mat4d model = translation(vec3d(1, 0, 0)) * rotation_z(90_deg) * scaling(vec3d(2));
    check(approx_equal(transform_point(model, vec3d(1, 0, 0)), vec3d(1, 2, 0)), "a * b applies b first");
    check(approx_equal(transform_vector(model, vec3d(1, 0, 0)), vec3d(0, 2, 0)), "vectors ignore translation");
    const std::optional<mat4d> inv = try_inverse(model);
    check(inv && approx_equal(*inv * model, mat4d::identity()), "try_inverse");
    check(!try_inverse(scaling(vec3d(1, 1, 0))), "try_inverse refuses a singular matrix");
    check(approx_equal(rigid_inverse(translation(vec3d(1, 2, 3)) * rotation_x(0.3)),
                       inverse(translation(vec3d(1, 2, 3)) * rotation_x(0.3))),
          "rigid inverse");
    const mat4d proj = perspective(60_deg, 16.0 / 9.0, 0.1, 100.0, depth_range::zero_to_one, depth_order::reversed);
    check(approx_equal(project_point(proj, vec3d(0, 0, -0.1)).z, 1.0), "reversed-Z: near maps to 1");
    const mat4d view = look_at(vec3d(0, 0, 5), vec3d(0, 0, 0), vec3d(0, 1, 0));
    check(approx_equal(transform_point(view, vec3d(0, 0, 0)), vec3d(0, 0, -5)), "look_at: the camera looks down -z");
    const mat4d straight_down = look_at(vec3d(0, 5, 0), vec3d(0, 0, 0), vec3d(0, 1, 0));
    check(is_finite(straight_down), "look_at with up parallel to the view direction is defined");
    const decomposition<double> parts = decompose(model);
    check(parts.ok() && approx_equal(parts.scale, vec3d(2)), "decompose into T R H S");
    check(approx_equal(recompose(parts), model), "recompose");
    const mat3d noisy = to_mat3(r) * 1.1 + mat3d::diagonal({1e-3, 0, 0});
    check(is_rotation(nearest_rotation(noisy)), "nearest rotation (polar factor)");
    const aabbd box = transform_box(model, aabbd::from_corners(vec3d(-1), vec3d(1)));  // Arvo
    check(contains(box, vec3d(1, 0, 0)) && approx_equal(box.hi, vec3d(3, 2, 2)), "tight box of a transformed box");

    // --- Euler angles ---------------------------------------------------------------------------
    const euler_angles<double> e{0.1, 0.2, 0.3};  // sequence order: (x, y, z)
    const mat3d ex = euler_to_mat3(euler_order::intrinsic_xyz, e);
    check(approx_equal(ex, linear::rotation_x(0.1) * linear::rotation_y(0.2) * linear::rotation_z(0.3)),
          "intrinsic_xyz is Rx(a) Ry(b) Rz(c)");
    const euler_result<double> back = euler_from_mat3(euler_order::intrinsic_xyz, ex);
    check(!back.gimbal_lock && std::abs(back.angles.second - 0.2) < 1e-15, "extraction, lock reported");
    const euler_result<double> locked = euler_from_quat(euler_order::extrinsic_zyx, euler_to_quat(euler_order::extrinsic_zyx, euler_angles<double>{0.5, 90_deg, 0.25}));
    check(locked.gimbal_lock && locked.angles.first == 0, "at gimbal lock: flagged, first angle 0");

    // --- Rigid and TRS transforms, interpolation ---------------------------------------------------
    const rigid<double> pose{r, vec3d(0, 0, 1)};
    check(approx_equal(transform_point(inverse(pose) * pose, v), v), "rigid transforms compose and invert");
    const trs<double> node{vec3d(1, 2, 3), r, vec3d(2)};
    check(approx_equal(to_mat4(node), translation(vec3d(1, 2, 3)) * to_mat4(r) * scaling(vec3d(2))), "trs is T R S");
    const quatd half = slerp(quatd::identity(), r, 0.5);
    check(approx_equal(angle(half), pi_v<double> / 4), "slerp halfway");

    // --- Lie groups ------------------------------------------------------------------------------
    const vec3d phi(0.1, -0.2, 0.3);
    check(approx_equal(so3::log(so3::exp(phi)), phi), "so3::log(so3::exp(phi)) == phi");
    const vec3d d(1e-7, -2e-7, 3e-7);
    const vec3d step = so3::minus(so3::exp(phi + d), so3::exp(phi));  // ~= J_r(phi) d
    check(length(step - so3::right_jacobian(phi) * d) < 1e-12, "exp(phi + d) ~= exp(phi) exp(J_r d)");
    check(approx_equal(so3::right_jacobian_inverse(phi) * so3::right_jacobian(phi), mat3d::identity()), "J_r^-1 J_r == I");
    const quatd r2 = so3::plus(r, phi);
    check(same_rotation(r2, r * so3::exp(phi)) && approx_equal(so3::minus(r2, r), phi), "plus is r exp(phi), minus undoes it");
    check(approx_equal(so3::canonical(vec3d(0, 0, 7)), vec3d(0, 0, 7 - 2 * pi_v<double>)), "canonical: into the pi-ball");
    check(approx_equal(so3::nearest(vec3d(0, 0, -3), vec3d(0, 0, 3)), vec3d(0, 0, 2 * pi_v<double> - 3)), "nearest: continuous across pi");
    const twistd xi{vec3d(1, 0, 0), vec3d(0, 0, pi_v<double> / 2)};
    const rigid<double> screw = se3::exp(xi);
    check(approx_equal(screw.translation, vec3d(2 / pi_v<double>, 2 / pi_v<double>, 0)), "se3::exp: translation J_l(phi) rho");
    const twistd back_xi = se3::log(screw);
    check(approx_equal(back_xi.linear, xi.linear) && approx_equal(back_xi.angular, xi.angular), "se3::log(se3::exp(xi)) == xi");
    check(approx_equal(transform_point(screw * se3::exp(xi) * inverse(screw), v), transform_point(se3::exp(se3::adjoint(screw) * xi), v)),
          "x exp(xi) x^-1 == exp(Ad_x xi)");
    check(same_rotation(exp(quatd::pure(phi / 2.0)), so3::exp(phi)), "quaternion exp of phi/2 is the rotation exp(phi)");
    check(same_rotation(pow(r, 0.5) * pow(r, 0.5), r) && same_rotation(sqrt(r), pow(r, 0.5)), "pow and sqrt: half the rotation");

    // --- Construction, averaging, dual quaternions -----------------------------------------
    const quatd xy = rotation_between(vec3d::unit_x(), vec3d(0, 2, 0));
    check(approx_equal(rotate(xy, vec3d::unit_x()), vec3d::unit_y()), "rotation_between takes x to y");
    const quatd rz = quat_from_axis_angle(vec3d::unit_z(), 0.7), rx = quat_from_axis_angle(vec3d::unit_x(), 0.4);
    const swing_twist<double> st = swing_twist_decomposition(rx * rz, vec3d::unit_z());
    check(same_rotation(st.swing * st.twist, rx * rz) && same_rotation(st.twist, rz) && std::abs(twist_angle(rx * rz, vec3d::unit_z()) - 0.7) < 1e-15,
          "swing * twist == q, the twist about the axis");
    const quatd pair[2] = {rz, rx};
    const double weights[2] = {1, 1};
    const mean_rotation_result<double> mean = mean_rotation(pair, weights, 2);
    check(mean.ok() && same_rotation(mean.mean, slerp(rz, rx, 0.5)), "the mean of two is slerp halfway");
    std::mt19937_64 gen(7);
    const quatd random = random_rotation<double>(gen);
    check(std::abs(norm(random) - 1) < 1e-15, "random rotations are unit quaternions");
    const dual_quatd dq = to_dual_quat(pose);
    check(approx_equal(transform_point(dq, v), transform_point(pose, v)), "a dual quaternion moves points as its rigid transform");
    check(approx_equal(to_rigid(sclerp(dq, dq * to_dual_quat(rigid<double>{rz, vec3d(1, 0, 0)}), 1.0)), pose * rigid<double>{rz, vec3d(1, 0, 0)}),
          "sclerp ends at the second transform");

    const double times[3] = {0, 1, 2.5};
    const quatd keys[3] = {quatd::identity(), rz, rx * rz};
    rotation_spline_segment<double> segs[2];
    rotation_spline_scratch<double> scratch[3];
    check(build_rotation_spline(times, keys, 3, segs, scratch) == spline_status::ok, "a C2 spline through three timed keys");
    const rotation_spline_sample<double> at_key = evaluate(segs, 2, 1.0);
    check(same_rotation(at_key.rotation, rz), "the spline passes through its keys");
    const rotation_spline_sample<double> before = evaluate(segs, 2, 1.0 - 1e-9), after = evaluate(segs, 2, 1.0 + 1e-9);
    check(length(before.angular_acceleration - after.angular_acceleration) < 1e-6, "angular acceleration is continuous at a key");
    const quatd s0 = squad_intermediate(keys[0], keys[0], keys[1]), s1 = squad_intermediate(keys[0], keys[1], keys[2]);
    check(same_rotation(squad(keys[0], s0, s1, keys[1], 1.0), keys[1]), "squad ends at its key");

    // --- Hierarchies and scene graphs --------------------------------------------------------
    hierarchy<trsf> h;
    const node_handle sun = h.add(trsf{}).value;
    const node_handle earth = h.add(trsf{vec3f(10, 0, 0), quatf(), vec3f(1)}, sun).value;
    check(h.set_local_bounds(earth, aabbf::from_center_half_size(vec3f(0), vec3f(1))) == hierarchy_status::ok, "set_local_bounds");
    check(h.update() == 2 && transform_point(*h.world(earth), vec3f(0)) == vec3f(10, 0, 0), "update computes the worlds");
    check(h.subtree_bounds(sun)->hi == vec3f(11, 1, 1), "the sun's subtree box holds the earth");
    check(h.set_local(earth, trsf{vec3f(0, 10, 0), quatf(), vec3f(1)}) == hierarchy_status::ok && h.update() == 1,
          "a dirty update recomputes only the changed subtree");
    check(h.reparent(sun, earth) == hierarchy_status::cycle && h.size() == 2, "an edit that would make a cycle is refused");

    scene_graph<float> g;
    const scene_node car = g.add_node(scene_kind::group).value;
    const scene_node wheel = g.add_geometry(aabbf::from_center_half_size(vec3f(0), vec3f(0.3f)), 42).value;
    for (float x : {-1.f, 1.f}) {
        const scene_node axle = g.add_transform(translation(vec3f(x, 0, 0))).value;
        check(g.add_child(car, axle) == scene_status::ok && g.add_child(axle, wheel) == scene_status::ok, "add_child");
    }
    check(g.add_child(wheel, car) == scene_status::cycle, "an edge that closes a cycle is refused");
    std::size_t wheels = 0;
    const traverse_result visited = g.traverse(
        car,
        [&](const scene_graph<float>::visit_type& visit) {
            if (visit.kind == scene_kind::geometry) ++wheels;
            return visit_action::proceed;
        },
        [](const scene_graph<float>::visit_type&) {});
    check(visited.visited == 5 && wheels == 2, "one wheel, two instances");
    scene_instances<float> inst;
    check(g.collect_instances(car, inst) == scene_status::ok && inst.size() == 2, "collect_instances lists the leaves");
    box_tree<float> tree;
    check(tree.build(inst.world_boxes(), inst.size()), "box_tree::build");
    std::uint32_t hit = no_index;
    tree.query(aabbf::from_center_half_size(vec3f(1, 0, 0), vec3f(0.1f)), [&](std::uint32_t i) { hit = i; });
    check(hit != no_index && inst.path_length(hit) == 3 && transform_point(inst.world(hit), vec3f(0)) == vec3f(1, 0, 0),
          "the box tree finds the right wheel by its path");

    // ---- batch kernels ----
    const mat4f move = translation(vec3f(1, 2, 3)) * rotation_z(0.5f);
    std::vector<vec3f> pts = {vec3f(1, 0, 0), vec3f(0, 1, 0), vec3f(0, 0, 1)};
    std::vector<vec3f> moved(pts.size());
    transform_points(move, pts.data(), moved.data(), pts.size());  // out[i] = transform_point(m, in[i])
    check(approx_equal(moved[1], transform_point(move, pts[1])), "transform_points is transform_point per element");
    rotate_vectors(quat_from_axis_angle(vec3f(0, 0, 1), 0.5f), pts.data(), pts.data(), pts.size());  // in place
    check(approx_equal(pts[0], vec3f(std::cos(0.5f), std::sin(0.5f), 0)), "rotate_vectors, in place");
    const std::vector<euler_angles<float>> angles = {{0.1f, 0.2f, 0.3f}, {-1.0f, 0.5f, 2.0f}};
    std::vector<mat3f> mats(angles.size());
    euler_to_mat3s(euler_order::intrinsic_xyz, angles.data(), mats.data(), angles.size());  // vectorized sincos
    check(approx_equal(mats[1], euler_to_mat3(euler_order::intrinsic_xyz, angles[1]), 3), "euler_to_mat3s within 3 eps");
    std::vector<quatf> qs(pts.size());
    quats_from_rotation_vectors(pts.data(), qs.data(), pts.size());  // the exponential map, per element
    check(approx_equal(qs[2], quat_from_rotation_vector(pts[2]), 2), "quats_from_rotation_vectors within 2 eps");

    std::printf("%s\n", failures ? "tour: FAILED" : "tour: all claims hold");
    return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
