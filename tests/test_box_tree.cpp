// Conformance: xform/box_tree.hpp. box_tree<T> over float and double against the brute force it
// replaces: for every query box, the ids the tree reports are exactly the i with
// overlaps(q, boxes[i]) (bounds.hpp's closed-box predicate), each once. Box sets of 0, 1, 4
// (one leaf), 5 (the first split), 100 and 10000 boxes, spread and clustered, flat (lo == hi in
// one or more axes), all identical, all sharing one center, on an integer grid (touching and equal
// faces everywhere), and with infinite faces (half-spaces, slabs, all of space); empty and NaN
// boxes in the input are left out; empty and NaN queries find nothing; a callback returning false
// stops the query; bounds() is the merge of the kept boxes; node_count() <= 2 size() - 1; a
// million boxes build and answer queries (a query of all of space walks every node, so a depth
// beyond the fixed traversal stack would show, under ASan, as a stack overflow); rebuilding
// replaces the old content and a refused build keeps it.
//
// Everything here is exact: the tree answers with the same predicate as the brute force, so the
// id sets must be equal, not close. Seeds: xt::rng streams 1001..1011 (XFORM_TEST_SEED, printed).
#include <xform/box_tree.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "xform_test.hpp"

namespace xf = xform;

namespace {

using xt::ld;

template <class T>
constexpr T inf_v = std::numeric_limits<T>::infinity();
template <class T>
constexpr T nan_v = std::numeric_limits<T>::quiet_NaN();

// A random index in [0, n).
std::size_t pick(xt::rng& r, std::size_t n) {
    const std::size_t k = static_cast<std::size_t>(r.uniform(0, static_cast<ld>(n)));
    return k < n ? k : n - 1;
}

template <class T>
std::string show(const xf::aabb<T>& b) {
    char s[256];
    std::snprintf(s, sizeof s, "[(%.9g, %.9g, %.9g) .. (%.9g, %.9g, %.9g)]", static_cast<double>(b.lo.x),
                  static_cast<double>(b.lo.y), static_cast<double>(b.lo.z), static_cast<double>(b.hi.x),
                  static_cast<double>(b.hi.y), static_cast<double>(b.hi.z));
    return s;
}

// The input regimes.
enum class regime { spread, clustered, flat, identical, same_center, grid, infinite };
constexpr regime all_regimes[] = {regime::spread, regime::clustered, regime::flat,    regime::identical,
                                  regime::same_center, regime::grid, regime::infinite};
const char* name(regime g) {
    switch (g) {
    case regime::spread: return "spread";
    case regime::clustered: return "clustered";
    case regime::flat: return "flat";
    case regime::identical: return "identical";
    case regime::same_center: return "same_center";
    case regime::grid: return "grid";
    case regime::infinite: return "infinite";
    }
    return "?";
}

// A box of the regime (the identical regime's box is the caller's `first`).
template <class T>
xf::aabb<T> regime_box(xt::rng& r, regime g, const std::vector<xf::vec3<T>>& clusters) {
    using V = xf::vec3<T>;
    switch (g) {
    case regime::spread:
    case regime::identical: {
        const V c = xt::uniform_vec3<T>(r, -1000, 1000);
        return xf::aabb<T>::from_center_half_size(c, xt::uniform_vec3<T>(r, 0, 30));
    }
    case regime::clustered: {
        const V k = clusters[pick(r, clusters.size())];
        const T dx = static_cast<T>(5 * r.normal());
        const T dy = static_cast<T>(5 * r.normal());
        const T dz = static_cast<T>(5 * r.normal());
        return xf::aabb<T>::from_center_half_size(k + V(dx, dy, dz), xt::uniform_vec3<T>(r, 0, 3));
    }
    case regime::flat: {  // flat in one axis; one in five a segment, one in ten a point
        const V c = xt::uniform_vec3<T>(r, -100, 100);
        V h = xt::uniform_vec3<T>(r, 0, 10);
        const ld u = r.uniform();
        if (u < 0.1L) {
            h = V(T(0));
        } else {
            const std::size_t a = pick(r, 3);
            h[static_cast<int>(a)] = T(0);
            if (u < 0.3L) h[static_cast<int>((a + 1) % 3)] = T(0);
        }
        return xf::aabb<T>::from_lo_hi(c - h, c + h);
    }
    case regime::same_center: return xf::aabb<T>::from_center_half_size(V(1, 2, 3), xt::uniform_vec3<T>(r, 0, 50));
    case regime::grid: {  // integer faces in [-8, 8]: shared faces, edges and corners everywhere
        V lo, hi;
        for (int i = 0; i < 3; ++i) {
            const T a = std::floor(xt::uniform_t<T>(r, -8, 9));
            const T b = std::floor(xt::uniform_t<T>(r, -8, 9));
            lo[i] = std::min(a, b);
            hi[i] = std::max(a, b);
        }
        return xf::aabb<T>::from_lo_hi(lo, hi);
    }
    case regime::infinite: {  // a spread box whose faces go to infinity with probability 0.3 each
        if (r.uniform() < 0.02L) return xf::aabb<T>::infinite();
        xf::aabb<T> b = xf::aabb<T>::from_center_half_size(xt::uniform_vec3<T>(r, -100, 100), xt::uniform_vec3<T>(r, 0, 10));
        for (int i = 0; i < 3; ++i) {
            if (r.uniform() < 0.3L) b.lo[i] = -inf_v<T>;
            if (r.uniform() < 0.3L) b.hi[i] = inf_v<T>;
        }
        return b;
    }
    }
    return {};
}

template <class T>
std::vector<xf::vec3<T>> make_clusters(xt::rng& r) {
    std::vector<xf::vec3<T>> c;
    for (int k = 0; k < 8; ++k) c.push_back(xt::uniform_vec3<T>(r, -1000, 1000));
    return c;
}

template <class T>
std::vector<xf::aabb<T>> make_boxes(xt::rng& r, regime g, std::size_t n) {
    const std::vector<xf::vec3<T>> clusters = make_clusters<T>(r);
    std::vector<xf::aabb<T>> boxes;
    boxes.reserve(n);
    const xf::aabb<T> first = regime_box<T>(r, g, clusters);
    for (std::size_t i = 0; i < n; ++i) boxes.push_back(g == regime::identical ? first : regime_box<T>(r, g, clusters));
    return boxes;
}

// A query box for the regime: mostly boxes of the regime's scale grown by a random margin,
// then flat boxes, points, exact copies of an input box, half-spaces and all of space.
template <class T>
xf::aabb<T> make_query(xt::rng& r, regime g, const std::vector<xf::aabb<T>>& boxes) {
    using V = xf::vec3<T>;
    const ld u = r.uniform();
    const ld range = g == regime::grid ? 9 : (g == regime::flat || g == regime::infinite) ? 120 : 1100;
    if (u < 0.05L) return xf::aabb<T>::infinite();
    if (u < 0.15L && !boxes.empty()) return boxes[pick(r, boxes.size())];  // an exact copy: touching at every face
    if (u < 0.25L) {  // a half-space or a slab
        xf::aabb<T> q = xf::aabb<T>::infinite();
        const int a = static_cast<int>(pick(r, 3));
        const T c = g == regime::grid ? std::floor(xt::uniform_t<T>(r, -9, 10)) : xt::uniform_t<T>(r, -range, range);
        if (r.uniform() < 0.5L) q.lo[a] = c;
        if (r.uniform() < 0.5L) q.hi[a] = c;  // both: the plane coordinate a == c
        if (q.lo[a] == -inf_v<T> && q.hi[a] == inf_v<T>) q.hi[a] = c;
        return q;
    }
    if (g == regime::grid) {  // integer faces: touching decides most answers
        V lo, hi;
        for (int i = 0; i < 3; ++i) {
            const T a = std::floor(xt::uniform_t<T>(r, -9, 10));
            const T b = std::floor(xt::uniform_t<T>(r, -9, 10));
            lo[i] = std::min(a, b);
            hi[i] = std::max(a, b);
        }
        return xf::aabb<T>::from_lo_hi(lo, hi);
    }
    const V c = xt::uniform_vec3<T>(r, -range, range);
    if (u < 0.35L) return xf::aabb<T>::from_point(c);
    // Half sizes log-uniform from 1e-3 to range / 3; one query in ten flat in one axis.
    V h;
    for (int i = 0; i < 3; ++i) h[i] = static_cast<T>(std::exp(r.uniform(std::log(1e-3L), std::log(range / 3))));
    if (u < 0.45L) h[static_cast<int>(pick(r, 3))] = T(0);
    return xf::aabb<T>::from_center_half_size(c, h);
}

template <class T>
std::vector<std::uint32_t> brute_force(const std::vector<xf::aabb<T>>& boxes, const xf::aabb<T>& q) {
    std::vector<std::uint32_t> ids;
    for (std::size_t i = 0; i < boxes.size(); ++i)
        if (xf::overlaps(q, boxes[i])) ids.push_back(static_cast<std::uint32_t>(i));
    return ids;
}

// The ids the tree reports (sorted; duplicates kept, so a double report fails the comparison),
// checking that the returned count is the number of calls.
template <class T>
std::vector<std::uint32_t> tree_ids(const xf::box_tree<T>& tree, const xf::aabb<T>& q) {
    std::vector<std::uint32_t> ids;
    const std::size_t calls = tree.query(q, [&ids](std::uint32_t id) { ids.push_back(id); });
    EXPECT_EQ(calls, ids.size());
    std::sort(ids.begin(), ids.end());
    return ids;
}

// The merge of the boxes that are neither empty nor NaN, and how many there are.
template <class T>
std::pair<xf::aabb<T>, std::size_t> merge_kept(const std::vector<xf::aabb<T>>& boxes) {
    xf::aabb<T> m;
    std::size_t n = 0;
    for (const xf::aabb<T>& b : boxes) {
        if (xf::is_empty(b) || xf::has_nan(b)) continue;
        m = xf::merge(m, b);
        ++n;
    }
    return {m, n};
}

// Replaces about one box in `every` with an empty or NaN box of one of several shapes.
template <class T>
void spoil(xt::rng& r, std::vector<xf::aabb<T>>& boxes, std::size_t every) {
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (pick(r, every) != 0) continue;
        xf::aabb<T>& b = boxes[i];
        switch (pick(r, 6)) {
        case 0: b = xf::aabb<T>::empty(); break;
        case 1: b.lo.y = T(1), b.hi.y = T(0); break;  // non-canonical empty: lo.y > hi.y
        case 2: b.lo.x = nan_v<T>; break;
        case 3: b.hi.z = nan_v<T>; break;
        case 4: b = xf::aabb<T>::from_lo_hi(xf::vec3<T>(nan_v<T>), xf::vec3<T>(nan_v<T>)); break;
        default: b.lo.z = inf_v<T>, b.hi.z = inf_v<T>, b.lo.x = T(1), b.hi.x = T(0); break;  // empty with infinities
        }
    }
}

template <class T>
class BoxTree : public ::testing::Test {};
TYPED_TEST_SUITE(BoxTree, xt::Scalars, xt::ScalarNames);

} // namespace

// A default tree and a tree built over nothing hold nothing and answer nothing.
TYPED_TEST(BoxTree, EmptyTreeAnswersNothing) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    xf::box_tree<T> tree;
    EXPECT_EQ(tree.size(), 0u);
    EXPECT_EQ(tree.node_count(), 0u);
    EXPECT_TRUE(xf::is_empty(tree.bounds()));
    int calls = 0;
    EXPECT_EQ(tree.query(B::infinite(), [&calls](std::uint32_t) { ++calls; }), 0u);
    EXPECT_EQ(calls, 0);
    EXPECT_EQ(tree.count_overlaps(B::infinite()), 0u);

    const B one = B::from_lo_hi({0, 0, 0}, {1, 1, 1});
    ASSERT_TRUE(tree.build(&one, 0));
    EXPECT_EQ(tree.size(), 0u);
    EXPECT_EQ(tree.node_count(), 0u);
    EXPECT_EQ(tree.count_overlaps(B::infinite()), 0u);
    EXPECT_EQ(tree.count_overlaps(one), 0u);
}

// The central property: for every regime and size, every query reports exactly the brute-force set.
TYPED_TEST(BoxTree, QueriesEqualBruteForce) {
    using T = TypeParam;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1001);
    std::size_t queries = 0, hits = 0, empty_answers = 0;
    for (const regime g : all_regimes) {
        for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{4}, std::size_t{5}, std::size_t{100},
                                    std::size_t{10000}}) {
            SCOPED_TRACE(std::string(name(g)) + ", n = " + std::to_string(n));
            const std::vector<xf::aabb<T>> boxes = make_boxes<T>(r, g, n);
            xf::box_tree<T> tree;
            ASSERT_TRUE(tree.build(boxes.data(), boxes.size()));
            ASSERT_EQ(tree.size(), n);
            const int nq = n >= 10000 ? 300 : 600;
            for (int k = 0; k < nq; ++k) {
                const xf::aabb<T> q = make_query<T>(r, g, boxes);
                const std::vector<std::uint32_t> want = brute_force(boxes, q);
                const std::vector<std::uint32_t> got = tree_ids(tree, q);
                ASSERT_EQ(got, want) << "query " << show(q);
                ASSERT_EQ(tree.count_overlaps(q), want.size()) << "query " << show(q);
                ++queries;
                hits += want.size();
                if (want.empty()) ++empty_answers;
            }
        }
    }
    std::printf("[measured] box_tree<%s>: %zu queries equal brute force (%zu ids reported, %zu empty answers)\n",
                xt::type_name<T>(), queries, hits, empty_answers);
}

// Empty boxes (canonical or not) and boxes with a NaN coordinate are not in the tree: size()
// counts the rest, no query reports them (not even all of space), and the other ids stay the
// positions in the input array.
TYPED_TEST(BoxTree, EmptyAndNanBoxesAreLeftOut) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    SCOPED_TRACE(xt::seed_trace());
    {
        const std::vector<B> boxes = {B::empty(),
                                      B::from_lo_hi({0, 0, 0}, {1, 1, 1}),
                                      B::from_lo_hi({0, 2, 0}, {1, 1, 1}),  // lo.y > hi.y: empty, not canonical
                                      B::from_lo_hi({nan_v<T>, 0, 0}, {1, 1, 1}),
                                      B::from_lo_hi({2, 2, 2}, {3, 3, nan_v<T>}),
                                      B::from_lo_hi({5, 5, 5}, {6, 6, 6}),
                                      B::from_lo_hi(xf::vec3<T>(nan_v<T>), xf::vec3<T>(nan_v<T>))};
        xf::box_tree<T> tree;
        ASSERT_TRUE(tree.build(boxes.data(), boxes.size()));
        EXPECT_EQ(tree.size(), 2u);
        EXPECT_EQ(tree_ids(tree, B::infinite()), (std::vector<std::uint32_t>{1, 5}));
        EXPECT_EQ(tree_ids(tree, B::from_lo_hi({0, 0, 0}, {3, 3, 3})), (std::vector<std::uint32_t>{1}));
        EXPECT_EQ(tree.bounds(), B::from_lo_hi({0, 0, 0}, {6, 6, 6}));
    }
    xt::rng r(1002);
    for (const regime g : all_regimes) {
        for (const std::size_t n : {std::size_t{1}, std::size_t{5}, std::size_t{100}, std::size_t{10000}}) {
            SCOPED_TRACE(std::string(name(g)) + ", n = " + std::to_string(n));
            std::vector<B> boxes = make_boxes<T>(r, g, n);
            spoil(r, boxes, n == 1 ? 1 : 4);
            xf::box_tree<T> tree;
            ASSERT_TRUE(tree.build(boxes.data(), boxes.size()));
            EXPECT_EQ(tree.size(), merge_kept(boxes).second);
            const std::vector<std::uint32_t> all = tree_ids(tree, B::infinite());
            EXPECT_EQ(all.size(), tree.size());
            for (const std::uint32_t id : all) EXPECT_TRUE(!xf::is_empty(boxes[id]) && !xf::has_nan(boxes[id])) << id;
            for (int k = 0; k < 200; ++k) {
                const B q = make_query<T>(r, g, boxes);
                ASSERT_EQ(tree_ids(tree, q), brute_force(boxes, q)) << "query " << show(q);
            }
        }
    }
    // Nothing but bad boxes: an empty tree.
    const std::vector<B> bad = {B::empty(), B::from_lo_hi({nan_v<T>, 0, 0}, {1, 1, 1}), B::from_lo_hi({1, 0, 0}, {0, 1, 1})};
    xf::box_tree<T> tree;
    ASSERT_TRUE(tree.build(bad.data(), bad.size()));
    EXPECT_EQ(tree.size(), 0u);
    EXPECT_EQ(tree.node_count(), 0u);
    EXPECT_TRUE(xf::is_empty(tree.bounds()));
    EXPECT_EQ(tree.count_overlaps(B::infinite()), 0u);
}

// An empty query (canonical or not) and a query with a NaN anywhere overlap nothing: no callback.
TYPED_TEST(BoxTree, EmptyAndNanQueriesReturnNothing) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1003);
    std::vector<B> boxes = make_boxes<T>(r, regime::infinite, 1000);
    boxes.push_back(B::infinite());
    xf::box_tree<T> tree;
    ASSERT_TRUE(tree.build(boxes.data(), boxes.size()));
    std::vector<B> queries = {B::empty(),
                              B::from_lo_hi({0, 0, 0}, {-1, 1, 1}),
                              B::from_lo_hi({-inf_v<T>, 1, -inf_v<T>}, {inf_v<T>, 0, inf_v<T>}),
                              B::from_lo_hi({inf_v<T>, inf_v<T>, inf_v<T>}, {-inf_v<T>, -inf_v<T>, -inf_v<T>}),
                              B::from_lo_hi(xf::vec3<T>(nan_v<T>), xf::vec3<T>(nan_v<T>))};
    for (int i = 0; i < 6; ++i) {  // all of space with one NaN coordinate
        B q = B::infinite();
        (i < 3 ? q.lo : q.hi)[i % 3] = nan_v<T>;
        queries.push_back(q);
    }
    for (const B& q : queries) {
        int calls = 0;
        EXPECT_EQ(tree.query(q, [&calls](std::uint32_t) { ++calls; }), 0u) << show(q);
        EXPECT_EQ(calls, 0) << show(q);
        EXPECT_EQ(tree.count_overlaps(q), 0u) << show(q);
    }
    EXPECT_EQ(tree.count_overlaps(B::infinite()), boxes.size());
}

// Closed boxes: a shared face, edge or corner counts, at +0 and -0 alike; one ulp apart does not.
TYPED_TEST(BoxTree, TouchingBoxesCount) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    using V = xf::vec3<T>;
    // A 3 x 3 x 3 grid of unit cubes sharing faces, edges and corners.
    std::vector<B> boxes;
    for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y)
            for (int z = 0; z < 3; ++z) boxes.push_back(B::from_lo_hi(V(T(x), T(y), T(z)), V(T(x + 1), T(y + 1), T(z + 1))));
    xf::box_tree<T> tree;
    ASSERT_TRUE(tree.build(boxes.data(), boxes.size()));
    EXPECT_EQ(tree.count_overlaps(B::from_point(V(1, 1, 1))), 8u);   // a corner shared by 8 cubes
    EXPECT_EQ(tree.count_overlaps(B::from_point(V(1, 1, T(0.5)))), 4u);  // an edge shared by 4
    EXPECT_EQ(tree.count_overlaps(B::from_point(V(1, T(0.5), T(0.5)))), 2u);  // a face shared by 2
    EXPECT_EQ(tree.count_overlaps(B::from_point(V(0, 0, 0))), 1u);  // the outer corner
    EXPECT_EQ(tree.count_overlaps(B::from_lo_hi(V(3, 0, 0), V(4, 3, 3))), 9u);  // touching the x = 3 face
    EXPECT_EQ(tree.count_overlaps(B::from_lo_hi(V(-1, -1, -1), V(T(-0.0), T(-0.0), T(-0.0)))), 1u);  // -0 touches +0
    const T above = std::nextafter(T(3), T(4));
    EXPECT_EQ(tree.count_overlaps(B::from_lo_hi(V(above, 0, 0), V(4, 3, 3))), 0u);  // one ulp off
    EXPECT_EQ(tree.count_overlaps(B::from_lo_hi(V(T(1.5), T(1.5), T(1.5)), V(T(1.5), T(1.5), T(1.5)))), 1u);
    // The plane x = 1 as a flat infinite box: the 18 cubes on either side.
    EXPECT_EQ(tree.count_overlaps(B::from_lo_hi(V(1, -inf_v<T>, -inf_v<T>), V(1, inf_v<T>, inf_v<T>))), 18u);
    EXPECT_EQ(tree_ids(tree, B::from_point(V(1, 1, 1))), brute_force(boxes, B::from_point(V(1, 1, 1))));
}

// A callback returning false ends the query at once; query returns the number of calls made,
// the last (false) one included. A bool callback that keeps returning true sees everything.
TYPED_TEST(BoxTree, CallbackReturningFalseStopsEarly) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1004);
    const std::vector<B> boxes = make_boxes<T>(r, regime::spread, 5000);
    xf::box_tree<T> tree;
    ASSERT_TRUE(tree.build(boxes.data(), boxes.size()));
    ASSERT_EQ(tree.count_overlaps(B::infinite()), 5000u);
    for (const std::size_t stop_at : {std::size_t{1}, std::size_t{2}, std::size_t{5}, std::size_t{100}, std::size_t{4999},
                                      std::size_t{5000}}) {
        std::size_t calls = 0;
        std::vector<std::uint32_t> seen;
        const std::size_t ret = tree.query(B::infinite(), [&](std::uint32_t id) {
            seen.push_back(id);
            return ++calls < stop_at;
        });
        EXPECT_EQ(calls, stop_at);
        EXPECT_EQ(ret, stop_at);
        std::sort(seen.begin(), seen.end());
        EXPECT_TRUE(std::adjacent_find(seen.begin(), seen.end()) == seen.end()) << "an id reported twice";
    }
    std::size_t calls = 0;
    EXPECT_EQ(tree.query(B::infinite(), [&calls](std::uint32_t) { return ++calls != 0; }), 5000u);
    EXPECT_EQ(calls, 5000u);
    // On random queries: stopping after k calls gives a prefix of min(k, answer) of the full answer's ids.
    for (int k = 0; k < 200; ++k) {
        const B q = make_query<T>(r, regime::spread, boxes);
        const std::vector<std::uint32_t> want = brute_force(boxes, q);
        const std::size_t stop_at = 1 + pick(r, 8);
        std::vector<std::uint32_t> seen;
        const std::size_t ret = tree.query(q, [&](std::uint32_t id) {
            seen.push_back(id);
            return seen.size() < stop_at;
        });
        EXPECT_EQ(ret, std::min(stop_at, want.size()));
        EXPECT_EQ(seen.size(), ret);
        for (const std::uint32_t id : seen) EXPECT_TRUE(std::binary_search(want.begin(), want.end(), id)) << id;
    }
}

// bounds() is the merge of every kept box (exact: merge is min and max), for every regime.
TYPED_TEST(BoxTree, BoundsIsTheMergeOfTheKeptBoxes) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1005);
    for (const regime g : all_regimes) {
        for (const std::size_t n : {std::size_t{1}, std::size_t{4}, std::size_t{5}, std::size_t{100}, std::size_t{10000}}) {
            SCOPED_TRACE(std::string(name(g)) + ", n = " + std::to_string(n));
            std::vector<B> boxes = make_boxes<T>(r, g, n);
            if (n >= 100) spoil(r, boxes, 10);
            xf::box_tree<T> tree;
            ASSERT_TRUE(tree.build(boxes.data(), boxes.size()));
            const B want = merge_kept(boxes).first;
            EXPECT_EQ(tree.bounds(), want) << show(tree.bounds()) << " vs " << show(want);
            EXPECT_FALSE(xf::has_nan(tree.bounds()));
        }
    }
}

// A binary tree whose leaves hold at least one box: node_count() <= 2 size() - 1; up to leaf_size
// boxes are one leaf; more are split.
TYPED_TEST(BoxTree, NodeCountIsAtMostTwiceTheSizeMinusOne) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1006);
    for (const regime g : all_regimes) {
        for (std::size_t n = 1; n <= 300; n += (n < 20 ? std::size_t{1} : std::size_t{37})) {
            const std::vector<B> boxes = make_boxes<T>(r, g, n);
            xf::box_tree<T> tree;
            ASSERT_TRUE(tree.build(boxes.data(), boxes.size()));
            ASSERT_EQ(tree.size(), n);
            EXPECT_LE(tree.node_count(), 2 * n - 1) << name(g) << ", n = " << n;
            EXPECT_GE(tree.node_count(), 1u);
            if (n <= xf::box_tree<T>::leaf_size) {
                EXPECT_EQ(tree.node_count(), 1u) << name(g) << ", n = " << n;
            } else {
                EXPECT_GE(tree.node_count(), 3u) << name(g) << ", n = " << n;
            }
        }
    }
}

// A million boxes build, answer a thousand queries, and agree with brute force on a sample; all
// of space visits every node (the deepest path included) and finds every box. The same holds for
// sets built to unbalance a spatial split: every center equal, and centers spread geometrically.
TYPED_TEST(BoxTree, MillionBoxesBuildAndQuery) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1007);
    const std::size_t n = 1000000;
    std::vector<B> boxes = make_boxes<T>(r, regime::spread, n);
    xf::box_tree<T> tree;
    ASSERT_TRUE(tree.build(boxes.data(), boxes.size()));
    ASSERT_EQ(tree.size(), n);
    EXPECT_LE(tree.node_count(), 2 * n - 1);
    EXPECT_EQ(tree.count_overlaps(B::infinite()), n);
    std::size_t total = 0;
    for (int k = 0; k < 200; ++k) {
        const B q = make_query<T>(r, regime::spread, boxes);
        const std::size_t c = tree.count_overlaps(q);
        total += c;
        if (k % 50 == 0) {
            const std::vector<std::uint32_t> want = brute_force(boxes, q);
            EXPECT_EQ(c, want.size()) << "query " << show(q);
            if (k % 100 == 0) {
                EXPECT_EQ(tree_ids(tree, q), want) << "query " << show(q);
            }
        }
    }
    std::printf("[measured] box_tree<%s>: 1e6 boxes, %zu nodes, 200 queries reported %zu ids\n", xt::type_name<T>(),
                tree.node_count(), total);

    // Adversarial sets (100000 boxes each).
    const std::size_t m = 100000;
    for (int set = 0; set < 2; ++set) {
        std::vector<B> adv;
        adv.reserve(m);
        for (std::size_t i = 0; i < m; ++i) {
            if (set == 0) {
                adv.push_back(B::from_center_half_size(xf::vec3<T>(7, -7, 7), xf::vec3<T>(static_cast<T>(i % 1000 + 1))));
            } else {
                const T c = std::ldexp(T(1), static_cast<int>(i % 100)) - T(1);  // 0, 1, 3, ..., 2^99 - 1
                adv.push_back(B::from_center_half_size(xf::vec3<T>(c, T(0), T(-1) * c), xf::vec3<T>(T(0.25))));
            }
        }
        ASSERT_TRUE(tree.build(adv.data(), adv.size()));
        EXPECT_EQ(tree.size(), m);
        EXPECT_LE(tree.node_count(), 2 * m - 1);
        EXPECT_EQ(tree.count_overlaps(B::infinite()), m);
        for (int k = 0; k < 20; ++k) {
            const T h = static_cast<T>(std::exp(r.uniform(0, 40)));
            const B q = B::from_center_half_size(xt::uniform_vec3<T>(r, -1000, 1000), xf::vec3<T>(h));
            EXPECT_EQ(tree.count_overlaps(q), brute_force(adv, q).size()) << "set " << set << ", query " << show(q);
        }
    }
}

// build replaces the whole content; the tree keeps copies (editing the input afterwards changes
// nothing); a refused build (count beyond 2^32 - 2) leaves the tree as it was.
TYPED_TEST(BoxTree, RebuildingReplacesTheOldContent) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    SCOPED_TRACE(xt::seed_trace());
    xt::rng r(1008);
    const std::vector<B> a = make_boxes<T>(r, regime::spread, 3000);
    std::vector<B> b = make_boxes<T>(r, regime::clustered, 700);
    xf::box_tree<T> tree;
    ASSERT_TRUE(tree.build(a.data(), a.size()));
    ASSERT_EQ(tree.size(), 3000u);
    ASSERT_TRUE(tree.build(b.data(), b.size()));
    EXPECT_EQ(tree.size(), 700u);
    EXPECT_EQ(tree.bounds(), merge_kept(b).first);
    const std::vector<B> b_before = b;
    std::vector<B> queries;
    for (int k = 0; k < 300; ++k) queries.push_back(make_query<T>(r, regime::clustered, b));
    for (const B& q : queries) ASSERT_EQ(tree_ids(tree, q), brute_force(b_before, q)) << "query " << show(q);
    // Copies: the input may change or go away.
    for (B& x : b) x = B::from_lo_hi(x.lo + xf::vec3<T>(5000), x.hi + xf::vec3<T>(5000));
    for (const B& q : queries) ASSERT_EQ(tree_ids(tree, q), brute_force(b_before, q)) << "query " << show(q);
    // Rebuilding to nothing.
    ASSERT_TRUE(tree.build(a.data(), 0));
    EXPECT_EQ(tree.size(), 0u);
    EXPECT_EQ(tree.count_overlaps(B::infinite()), 0u);
    // A refused build: the count is checked before any box is read, so a short array stands for it.
    ASSERT_TRUE(tree.build(a.data(), 10));
    if constexpr (sizeof(std::size_t) > 4) {
        EXPECT_FALSE(tree.build(a.data(), std::size_t{0xffffffffu}));
        EXPECT_FALSE(tree.build(a.data(), std::numeric_limits<std::size_t>::max()));
        EXPECT_EQ(tree.size(), 10u);
        const std::vector<B> first10(a.begin(), a.begin() + 10);
        EXPECT_EQ(tree_ids(tree, B::infinite()), brute_force(first10, B::infinite()));
    }
    // A moved tree answers as the original did.
    xf::box_tree<T> moved(std::move(tree));
    EXPECT_EQ(moved.size(), 10u);
    EXPECT_EQ(moved.count_overlaps(B::infinite()), 10u);
}

// Ids are positions in the array given to build, bad boxes counted: the tree never renumbers.
TYPED_TEST(BoxTree, IdsArePositionsInTheInput) {
    using T = TypeParam;
    using B = xf::aabb<T>;
    using V = xf::vec3<T>;
    std::vector<B> boxes;
    for (int i = 0; i < 40; ++i) {
        if (i % 3 == 1) {
            boxes.push_back(B::empty());
        } else {
            boxes.push_back(B::from_lo_hi(V(T(10 * i), 0, 0), V(T(10 * i + 1), 1, 1)));
        }
    }
    xf::box_tree<T> tree;
    ASSERT_TRUE(tree.build(boxes.data(), boxes.size()));
    for (int i = 0; i < 40; ++i) {
        const std::vector<std::uint32_t> got = tree_ids(tree, B::from_point(V(T(10 * i) + T(0.5), T(0.5), T(0.5))));
        if (i % 3 == 1) {
            EXPECT_TRUE(got.empty()) << i;
        } else {
            EXPECT_EQ(got, (std::vector<std::uint32_t>{static_cast<std::uint32_t>(i)})) << i;
        }
    }
}
