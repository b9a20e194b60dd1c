// A CUDA kernel that uses xform in device code: one thread per input, each thread runs a chain
// of the library's families (matrix builders, products and inverses, quaternion conversions,
// rotation, Euler angles in all 24 orders, SO(3)/SE(3) exp and log, interpolation, TRS
// composition, decomposition, two-vector rotation, swing-twist, dual quaternions, boxes,
// projection) and writes one float, so that nothing is optimized away. Compiled for the device
// only (nvcc -c, or clang++ -x cuda --cuda-device-only), never run: the check is that every
// XFORM_HD function the kernel instantiates is device-callable and warning-free.
#include <xform/xform.hpp>

namespace {

template <class T>
__device__ T sum(const xform::mat4<T>& m) {
    T s = 0;
    for (int c = 0; c < 4; ++c) s += m[c].x + m[c].y + m[c].z + m[c].w;
    return s;
}

template <class T>
__device__ T exercise(T a, T b, T c) {
    using namespace xform;
    const vec3<T> v{a, b, c};
    const quat<T> q = normalize(quat<T>(v, T(1)));
    const mat3<T> r = to_mat3(q);
    const quat<T> q2 = to_quat(r);
    const mat4<T> m = translation(v) * to_mat4(q2) * scaling(vec3<T>(T(2), T(2), T(2)));
    const mat4<T> mi = inverse(m);
    const mat4<T> ai = affine_inverse(m);
    T s = sum(mi) + sum(ai) + dot(rotate(q, v), transform_point(m, v));
    for (int k = 0; k < 24; ++k) {  // all_euler_orders is a host array: the enumerators by value
        const euler_order order = static_cast<euler_order>(k);
        const mat3<T> e = euler_to_mat3(order, euler_angles<T>{a, b, c});
        const euler_result<T> back = euler_from_mat3(order, e);
        s += back.angles.first + euler_to_quat(order, back.angles).w;
    }
    s += so3::log(so3::exp(v)).x + se3::log(se3::exp(twist<T>{v, v})).angular.y;
    s += slerp(q, q2, T(0.25)).x + nlerp(q, q2, T(0.5)).y;
    const trs<T> t{v, q, vec3<T>(T(1), T(2), T(3))};
    s += sum(compose(t, t));
    const decomposition<T> d = decompose(m);
    s += d.translation.x + sum(recompose(d));
    s += rotation_between(v, vec3<T>(T(0), T(0), T(1))).z;
    s += swing_twist_decomposition(q, vec3<T>(T(0), T(1), T(0))).twist.w;
    const dual_quat<T> dq = to_dual_quat(rigid<T>{q, v});
    s += transform_point(sclerp(dq, dq, T(0.5)), v).x;
    s += transform_box(m, aabb<T>::from_lo_hi(-v, v)).hi.x;
    s += sum(perspective(radians<T>(T(1)), T(1.5), T(0.1), T(100)));
    vec3<T> pts[2] = {v, -v};
    transform_points(m, pts, pts, 2);  // the batch kernels run per thread too
    rotate_vectors(q, pts, pts, 2);
    transform_points(m, pts, pts, 2, batch_store::streaming);  // ordinary stores on the device
    quat<T> qs[2] = {q, q};
    mat3<T> rs[2];
    to_mat3s(qs, rs, 2);
    to_quats(rs, qs, 2);
    rotation_vectors(qs, pts, 2);
    rotation_vectors(rs, pts, 2);
    const T ts[2] = {T(0.25), T(0.75)};
    slerps(qs, qs, ts, qs, 2);  // in place
    slerps(qs, qs, T(0.5), qs, 2);
    s += pts[0].x + pts[1].y + qs[1].w + rs[0][0].x;
    return s;
}

// The global thread index. Without the CUDA headers (clang -nocudainc) there is no blockIdx:
// clang's NVPTX builtins give the same registers.
__device__ int thread_index() {
#if defined(XFORM_CUDA_NO_HEADERS)
    return static_cast<int>(__nvvm_read_ptx_sreg_ctaid_x() * __nvvm_read_ptx_sreg_ntid_x() +
                            __nvvm_read_ptx_sreg_tid_x());
#else
    return static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
#endif
}

} // namespace

__global__ void xform_kernel(const float* in, float* out, int n) {
    const int i = thread_index();
    if (i < n) out[i] = exercise(in[3 * i], in[3 * i + 1], in[3 * i + 2]);
}

__global__ void xform_kernel_double(const double* in, double* out, int n) {
    const int i = thread_index();
    if (i < n) out[i] = exercise(in[3 * i], in[3 * i + 1], in[3 * i + 2]);
}
