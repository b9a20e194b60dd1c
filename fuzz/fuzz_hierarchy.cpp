// Fuzz harness: the flat transform hierarchy's edits (hierarchy.hpp), over trs<float>,
// rigid<double>, mat4<double> and mat4<float> locals.
//
// The input is a sequence of edits (add, assign, set_local, set_local_at, set_local_bounds,
// remove with either policy, reparent with either policy, reorder_depth_first, clear, update,
// update_worlds, update_all) on handles drawn from every handle issued so far plus forged ones
// (null, never issued, stale generation). Invariants:
//  - handles: contains(h) is true exactly for the handles of live nodes (a model tracks which
//    edits kill which nodes: remove subtree, remove lift_children, clear, assign);
//  - statuses: an edit on a dead handle is refused with invalid_handle, under a dead parent with
//    invalid_parent, a reparent under the node itself or a descendant with cycle; assign with a
//    parent index out of range with invalid_parent, with a cycle with cycle;
//  - a refused edit (status != ok) leaves the hierarchy exactly as it was: parent indices,
//    locals, worlds, cached subtree boxes, slots, local bounds and needs_update compared bit for
//    bit with a snapshot taken before;
//  - structure: every parent index is below its child's; index_of / handle_at agree;
//  - after update(): the worlds equal update_all() on a copy bit for bit (documented), and an
//    independent recomputation (the path from the root multiplied in long double) within
//    8 (depth + 1) eps of the product of the locals' norms along the path (normwise error of a
//    product chain); a NaN local gives NaN in the worlds of its whole subtree; each cached subtree
//    box is exactly the union of the node's own world box and its children's subtree boxes.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include <xform/hierarchy.hpp>

#include "fuzz_input.hpp"

namespace {

using fz::L;
using fz::ld;
using xform::node_handle;

template <class T>
xform::mat4<T> matrix_of(const xform::mat4<T>& m) {
    return m;
}
template <class T>
xform::mat4<T> matrix_of(const xform::trs<T>& a) {
    return xform::to_mat4(a);
}
template <class T>
xform::mat4<T> matrix_of(const xform::rigid<T>& a) {
    return xform::to_mat4(a);
}

template <class T>
void make_local(fz::reader& in, xform::trs<T>& a) {
    a.translation = in.vec3_bounded<T>(-8, 8);
    a.rotation = in.unit_quat<T>();
    for (int k = 0; k < 3; ++k) {
        const int pick = in.byte() % 8u;
        a.scale[k] =
            pick == 0 ? T(0) : std::ldexp(in.uniform<T>(T(1), T(2)), in.range(-3, 2)) * (pick == 1 ? T(-1) : T(1));
    }
    if (in.byte() % 2u == 0) a.scale = xform::vec3<T>(a.scale.x);  // uniform: products stay TRS
}
template <class T>
void make_local(fz::reader& in, xform::rigid<T>& a) {
    a.translation = in.vec3_bounded<T>(-8, 8);
    a.rotation = in.unit_quat<T>();
}
template <class T>
void make_local(fz::reader& in, xform::mat4<T>& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) m[c][r] = in.byte() % 3u == 0 ? T(0) : in.uniform<T>(T(-2), T(2));
    m[0][3] = m[1][3] = m[2][3] = T(0);
    m[3][3] = T(1);
    if (in.byte() % 8u == 0) m[0][3] = in.uniform<T>(T(-1), T(1));  // projective
}

// NaN anywhere in a local (all its members are T)
template <class Local>
bool nan_in(const Local& a) {
    using T = typename Local::value_type;
    T d[sizeof(Local) / sizeof(T)];
    std::memcpy(d, &a, sizeof d);
    for (const T v : d)
        if (v != v) return true;
    return false;
}

template <class Local>
Local local_from(fz::reader& in) {
    Local a{};
    make_local(in, a);
    if (in.byte() % 32u == 0) {  // poison
        using T = typename Local::value_type;
        T d[sizeof(Local) / sizeof(T)];
        std::memcpy(d, &a, sizeof d);
        d[in.index(sizeof(Local) / sizeof(T))] = std::numeric_limits<T>::quiet_NaN();
        std::memcpy(&a, d, sizeof d);
    }
    return a;
}

template <class T>
void put(std::vector<unsigned char>& b, const T& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    b.insert(b.end(), p, p + sizeof(T));
}

template <class H>
std::vector<unsigned char> take(const H& h) {
    std::vector<unsigned char> b;
    const std::size_t n = h.size();
    put(b, n);
    put(b, h.slot_count());
    put(b, h.needs_update());
    for (std::size_t i = 0; i < n; ++i) {
        put(b, h.parent_indices()[i]);
        put(b, h.local_transforms()[i]);
        put(b, h.world_matrices()[i]);
        put(b, h.subtree_bounds_array()[i]);
        put(b, h.slots()[i]);
        const node_handle hd = h.handle_at(i);
        put(b, hd);
        put(b, *h.local_bounds(hd));
    }
    return b;
}

template <class Local>
struct harness {
    using T = typename Local::value_type;
    using H = xform::hierarchy<Local>;
    H h;
    std::vector<node_handle> pool;  // every handle issued
    std::vector<bool> alive;        // model: is pool[k] a live node

    node_handle pick(fz::reader& in) {
        const int k = in.byte() % 16u;
        if (k == 0 || pool.empty()) return node_handle{};
        if (k == 1) return node_handle{static_cast<std::uint32_t>(in.range(0, 70)), in.u16()};  // forged
        if (k == 2) {  // a stale generation of an issued slot
            node_handle x = pool[in.index(pool.size())];
            x.generation += 1u + in.byte() % 3u;
            return x;
        }
        return pool[in.index(pool.size())];
    }
    bool model_alive(node_handle x) const {
        for (std::size_t k = 0; k < pool.size(); ++k)
            if (pool[k] == x) return alive[k];
        return false;
    }
    void issue(node_handle x) {
        for (std::size_t k = 0; k < pool.size(); ++k)
            if (pool[k] == x) {
                FZ_CHECK(!alive[k]);  // a handle is never issued twice while live
                alive[k] = true;
                return;
            }
        pool.push_back(x);
        alive.push_back(true);
    }
    void kill_all() {
        for (std::size_t k = 0; k < alive.size(); ++k) alive[k] = false;
    }

    void check_structure() {
        const std::size_t n = h.size();
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t p = h.parent_indices()[i];
            FZ_CHECK(p == xform::no_index || p < i);
            const node_handle x = h.handle_at(i);
            FZ_CHECK(!x.is_null());
            FZ_CHECK(h.index_of(x) == i);
            FZ_CHECK(h.contains(x));
        }
        FZ_CHECK(h.handle_at(n).is_null());
        std::size_t live = 0;
        for (std::size_t k = 0; k < pool.size(); ++k) {
            FZ_CHECK(h.contains(pool[k]) == alive[k]);
            live += alive[k] ? 1u : 0u;
        }
        FZ_CHECK(live == n);
    }

    void check_update() {
        const std::size_t n = h.size();
        // update() equals update_all() bitwise
        H copy;
        if (copy.copy_from(h) != xform::hierarchy_status::ok) return;
        copy.update_all();
        FZ_CHECK(copy.size() == n);
        if (n > 0) {
            FZ_CHECK(std::memcmp(copy.world_matrices(), h.world_matrices(), n * sizeof(xform::mat4<T>)) == 0);
            FZ_CHECK(std::memcmp(copy.subtree_bounds_array(), h.subtree_bounds_array(), n * sizeof(xform::aabb<T>)) ==
                     0);
        }
        FZ_CHECK(!h.needs_update());
        // independent recomputation in long double
        std::vector<ld> ref(n * 16);
        std::vector<ld> scale(n);
        std::vector<std::size_t> depth(n);
        std::vector<bool> poisoned(n);
        for (std::size_t i = 0; i < n; ++i) {
            const xform::mat4<T> m = matrix_of(h.local_transforms()[i]);
            const std::uint32_t p = h.parent_indices()[i];
            ld nm = 0;  // infinity norm of the local
            for (int r = 0; r < 4; ++r) {
                ld s = 0;
                for (int c = 0; c < 4; ++c) s += std::fabs(L(m[c][r]));
                nm = std::fmax(nm, s);
            }
            const bool nan_here = nan_in(h.local_transforms()[i]) || fz::any_nan_m(m);
            ld* w = &ref[i * 16];  // w[c * 4 + r]
            if (p == xform::no_index) {
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r) w[c * 4 + r] = L(m[c][r]);
                scale[i] = nm;
                depth[i] = 0;
                poisoned[i] = nan_here;
            } else {
                const ld* pw = &ref[p * 16];
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r) {
                        ld s = 0;
                        for (int k = 0; k < 4; ++k) s += pw[k * 4 + r] * L(m[c][k]);
                        w[c * 4 + r] = s;
                    }
                scale[i] = scale[p] * nm;
                depth[i] = depth[p] + 1;
                poisoned[i] = poisoned[p] || nan_here;
            }
            const xform::mat4<T>& got = h.world_matrices()[i];
            if (poisoned[i]) {
                FZ_CHECK(fz::any_nan_m(got));
                continue;
            }
            const ld tol = 8 * L(depth[i] + 1) * fz::eps<T>() * std::fmax(scale[i], 1.0L);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) FZ_CHECK(std::fabs(L(got[c][r]) - w[c * 4 + r]) <= tol);
        }
        // cached subtree boxes: the own world box merged with the children's boxes, exactly
        std::vector<xform::aabb<T>> box(n);
        bool any_nan_box = false;
        for (std::size_t i = 0; i < n; ++i) {
            box[i] = *h.world_bounds(h.handle_at(i));
            any_nan_box = any_nan_box || xform::has_nan(box[i]);
        }
        if (any_nan_box) return;
        for (std::size_t i = n; i-- > 0;) {
            const std::uint32_t p = h.parent_indices()[i];
            if (p != xform::no_index) box[p] = xform::merge(box[p], box[i]);
        }
        for (std::size_t i = 0; i < n; ++i)
            FZ_CHECK(fz::same_bits(box[i], h.subtree_bounds_array()[i]) || box[i] == h.subtree_bounds_array()[i]);
    }

    void step(fz::reader& in) {
        const int op = in.byte() % 14u;
        const std::vector<unsigned char> before = take(h);
        xform::hierarchy_status st = xform::hierarchy_status::ok;
        switch (op) {
            case 0:
            case 1:
            case 2: {  // add
                const node_handle parent = in.boolean() ? node_handle{} : pick(in);
                const Local a = local_from<Local>(in);
                const xform::hierarchy_result<node_handle> r = h.add(a, parent);
                st = r.status;
                if (!parent.is_null() && !model_alive(parent)) FZ_CHECK(st == xform::hierarchy_status::invalid_parent);
                if (r.ok()) {
                    FZ_CHECK(!parent.is_null() ? model_alive(parent) : true);
                    issue(r.value);
                    FZ_CHECK(h.parent(r.value) == parent);
                    FZ_CHECK(fz::same_bits(*h.local(r.value), a));
                }
                break;
            }
            case 3: {  // set_local
                const node_handle x = pick(in);
                const Local a = local_from<Local>(in);
                st = h.set_local(x, a);
                FZ_CHECK((st == xform::hierarchy_status::ok) == model_alive(x));
                if (st == xform::hierarchy_status::ok) FZ_CHECK(fz::same_bits(*h.local(x), a));
                break;
            }
            case 4: {  // set_local_at
                const std::size_t i = in.index(h.size() + 2);
                const Local a = local_from<Local>(in);
                st = h.set_local_at(i, a);
                FZ_CHECK((st == xform::hierarchy_status::ok) == (i < h.size()));
                break;
            }
            case 5: {  // set_local_bounds
                const node_handle x = pick(in);
                const xform::vec3<T> c = in.vec3_bounded<T>(-6, 6);
                const xform::vec3<T> e = in.vec3_bounded<T>(-6, 3);
                const xform::aabb<T> b = in.boolean() ? xform::aabb<T>::empty()
                                                      : xform::aabb<T>::from_center_half_size(c, xform::cwise_abs(e));
                st = h.set_local_bounds(x, b);
                FZ_CHECK((st == xform::hierarchy_status::ok) == model_alive(x));
                break;
            }
            case 6:
            case 7: {  // remove
                const node_handle x = pick(in);
                const auto policy = in.boolean() ? xform::remove_policy::subtree : xform::remove_policy::lift_children;
                std::vector<bool> doomed(pool.size(), false);
                for (std::size_t k = 0; k < pool.size(); ++k)
                    doomed[k] = alive[k] && (policy == xform::remove_policy::subtree ? h.is_ancestor_or_self(x, pool[k])
                                                                                     : pool[k] == x);
                st = h.remove(x, policy);
                if (!model_alive(x)) FZ_CHECK(st == xform::hierarchy_status::invalid_handle);
                if (st == xform::hierarchy_status::ok)
                    for (std::size_t k = 0; k < pool.size(); ++k)
                        if (doomed[k]) alive[k] = false;
                break;
            }
            case 8:
            case 9: {  // reparent
                const node_handle x = pick(in);
                const node_handle np = in.byte() % 4u == 0 ? node_handle{} : pick(in);
                const auto policy =
                    in.boolean() ? xform::reparent_policy::keep_world : xform::reparent_policy::keep_local;
                const bool cyc = model_alive(x) && model_alive(np) && h.is_ancestor_or_self(x, np);
                const Local old_local = model_alive(x) ? *h.local(x) : Local{};
                st = h.reparent(x, np, policy);
                if (!model_alive(x))
                    FZ_CHECK(st == xform::hierarchy_status::invalid_handle);
                else if (!np.is_null() && !model_alive(np))
                    FZ_CHECK(st == xform::hierarchy_status::invalid_parent);
                else if (cyc)
                    FZ_CHECK(st == xform::hierarchy_status::cycle);
                if (st == xform::hierarchy_status::ok) {
                    FZ_CHECK(h.parent(x) == np);
                    if (policy == xform::reparent_policy::keep_local) FZ_CHECK(fz::same_bits(*h.local(x), old_local));
                }
                break;
            }
            case 10: {  // assign
                const std::size_t count = in.index(12);
                std::vector<std::uint32_t> parents(count);
                std::vector<Local> locals(count);
                bool out_of_range = false;
                for (std::size_t k = 0; k < count; ++k) {
                    const int p = in.range(-1, static_cast<int>(count));
                    parents[k] = p < 0 ? xform::no_index : static_cast<std::uint32_t>(p);
                    out_of_range = out_of_range || (p >= static_cast<int>(count));
                    locals[k] = local_from<Local>(in);
                }
                bool cycle = false;
                if (!out_of_range)
                    for (std::size_t k = 0; k < count && !cycle; ++k) {
                        std::uint32_t u = parents[k];
                        for (std::size_t steps = 0; u != xform::no_index; ++steps) {
                            if (u == k || steps > count) {
                                cycle = true;
                                break;
                            }
                            u = parents[u];
                        }
                    }
                std::vector<node_handle> out(count);
                st = h.assign(parents.data(), locals.data(), count, out.data());
                if (out_of_range) FZ_CHECK(st == xform::hierarchy_status::invalid_parent);
                if (!out_of_range && cycle) FZ_CHECK(st == xform::hierarchy_status::cycle);
                if (!out_of_range && !cycle) FZ_CHECK(st == xform::hierarchy_status::ok);
                if (st == xform::hierarchy_status::ok) {
                    kill_all();
                    for (std::size_t k = 0; k < count; ++k) issue(out[k]);
                    for (std::size_t k = 0; k < count; ++k) {
                        FZ_CHECK(fz::same_bits(*h.local(out[k]), locals[k]));
                        FZ_CHECK(h.parent(out[k]) == (parents[k] == xform::no_index ? node_handle{} : out[parents[k]]));
                    }
                }
                break;
            }
            case 11:
                st = h.reorder_depth_first();
                break;
            case 12:
                if (in.byte() % 8u == 0) {
                    h.clear();
                    kill_all();
                }
                break;
            default: {
                const int u = in.byte() % 3u;
                if (u == 0) h.update();
                if (u == 1) h.update_worlds();
                if (u == 2) h.update_all();
                if (u != 1) check_update();
                break;
            }
        }
        if (st != xform::hierarchy_status::ok) {
            const std::vector<unsigned char> after = take(h);
            FZ_CHECK(before == after);
        }
        check_structure();
    }
};

template <class Local>
void run(fz::reader& in) {
    harness<Local> s;
    for (int k = 0; k < 96 && !in.empty(); ++k) s.step(in);
    s.h.update();
    s.check_update();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fz::reader in(data, size);
    switch (in.byte() % 4u) {
        case 0:
            run<xform::trs<float>>(in);
            break;
        case 1:
            run<xform::rigid<double>>(in);
            break;
        case 2:
            run<xform::mat4<double>>(in);
            break;
        default:
            run<xform::mat4<float>>(in);
            break;
    }
    return 0;
}
