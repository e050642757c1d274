// test_clip_candidates.cpp — phase 1 of the clipper: the two candidate-pair
// paths (box sweep for small inputs, sparse grid for large ones) against a
// brute-force oracle, and the arrangement they lead to.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "../src/clip_internal.hpp"
#include "test_clip_util.hpp"

using namespace cmbg;
namespace dc = cmbg::detail::clip;

namespace {

/// All pairs of edges whose closed boxes meet, and of those the pairs whose
/// closed segments meet (exact), by testing every pair: O(n m), test only.
void brute_force(const dc::RingSet& a, const dc::RingSet& b, std::vector<std::uint64_t>& boxes,
                 std::vector<std::uint64_t>& touching) {
    for (dc::Index ea = 0; ea < a.pts.size(); ++ea)
        for (dc::Index eb = 0; eb < b.pts.size(); ++eb) {
            const Point2 p0 = a.pts[ea], p1 = a.pts[a.next(ea)], q0 = b.pts[eb], q1 = b.pts[b.next(eb)];
            const bool meet = std::min(p0.x, p1.x) <= std::max(q0.x, q1.x) &&
                              std::min(q0.x, q1.x) <= std::max(p0.x, p1.x) &&
                              std::min(p0.y, p1.y) <= std::max(q0.y, q1.y) &&
                              std::min(q0.y, q1.y) <= std::max(p0.y, p1.y);
            const std::uint64_t key = static_cast<std::uint64_t>(ea) << 32 | eb;
            if (meet) boxes.push_back(key);
            if (cliptest::segments_meet(p0, p1, q0, q1)) touching.push_back(key);
        }
}

/// The contacts classify_pair reports for a list of pairs, in list order.
std::vector<dc::Node> contacts(const dc::RingSet& a, const dc::RingSet& b,
                               const std::vector<std::uint64_t>& pairs) {
    std::vector<dc::Node> crossings, touches;
    for (const std::uint64_t key : pairs)
        dc::classify_pair(a, b, static_cast<dc::Index>(key >> 32), static_cast<dc::Index>(key & 0xffffffffu),
                          crossings, touches);
    crossings.insert(crossings.end(), touches.begin(), touches.end());
    return crossings;
}

bool same_nodes(const std::vector<dc::Node>& x, const std::vector<dc::Node>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
        for (int s = 0; s < 2; ++s)
            if (!(x[i].pos == y[i].pos) || x[i].vertex[s] != y[i].vertex[s] || x[i].edge[s] != y[i].edge[s])
                return false;
    return true;
}

/// Runs every check on one pair of regions.
void check_paths(const PolygonWithHoles& pa, const PolygonWithHoles& pb) {
    const dc::RingSet a = dc::flatten(dc::view(pa)), b = dc::flatten(dc::view(pb));
    std::vector<std::uint64_t> boxes, touching;
    brute_force(a, b, boxes, touching);
    const std::vector<std::uint64_t> sweep = dc::candidate_pairs_sweep(a, b);
    const std::vector<std::uint64_t> grid = dc::candidate_pairs_grid(a, b);
    // The sweep proposes exactly the pairs of meeting boxes, in order.
    CHECK(sweep == boxes);
    // The grid proposes sorted unique pairs of meeting boxes, among them
    // every pair of meeting segments.
    CHECK(std::is_sorted(grid.begin(), grid.end()));
    CHECK(std::adjacent_find(grid.begin(), grid.end()) == grid.end());
    CHECK(std::includes(boxes.begin(), boxes.end(), grid.begin(), grid.end()));
    CHECK(std::includes(grid.begin(), grid.end(), touching.begin(), touching.end()));
    // Hence the same contacts, in the same order, from either list.
    CHECK(same_nodes(contacts(a, b, sweep), contacts(a, b, grid)));
    CHECK(same_nodes(contacts(a, b, sweep), contacts(a, b, touching)));
}

}  // namespace

TEST_SUITE("clip") {

TEST_CASE("clip candidates: sweep and grid agree with brute force on random polygons") {
    cliptest::Rng rng(31);
    for (int k = 0; k < 60; ++k) {
        CAPTURE(k);
        const PolygonWithHoles pa = cliptest::random_polygon(rng, {0.0, 0.0}, 1.0, k % 3 == 0, 3);
        const Point2 c{rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2)};
        const PolygonWithHoles pb = cliptest::random_polygon(rng, c, rng.uniform(0.3, 1.5), k % 4 == 0, 3);
        check_paths(pa, pb);
        check_paths(pa, pa);  // every vertex shared, every edge on itself
    }
}

TEST_CASE("clip candidates: axis-parallel edges, shared corners and collinear overlaps") {
    // Degenerate boxes (zero width or height) and boxes that meet only at a
    // corner or along a side: closed tests must keep them all.
    PolygonWithHoles a{cliptest::rect(0, 0, 4, 4), {cliptest::reversed(cliptest::rect(1, 1, 2, 2))}};
    for (const Ring& rb : {cliptest::rect(4, 4, 6, 6), cliptest::rect(4, 0, 6, 4), cliptest::rect(2, 2, 3, 3),
                           cliptest::rect(0, 0, 4, 4), cliptest::rect(-1, 1, 5, 3), cliptest::rect(5, 5, 6, 6)}) {
        check_paths(a, PolygonWithHoles{rb, {}});
        check_paths(PolygonWithHoles{rb, {}}, a);
    }
    // A diamond touching the square's sides at their midpoints.
    check_paths(a, PolygonWithHoles{{{2, -2}, {6, 2}, {2, 6}, {-2, 2}}, {}});
}

TEST_CASE("clip candidates: overlap_area is the same on both sides of the size threshold") {
    // Regions just below and far above the sweep's size limit: the area of
    // a region with itself is its own area, and the two paths meet exactly.
    cliptest::Rng rng(5);
    for (const int n : {40, 300, 700, 1500}) {
        CAPTURE(n);
        PolygonWithHoles a{cliptest::star(rng, {0, 0}, n, 0.8, 1.0), {}};
        PolygonWithHoles b{cliptest::star(rng, {0.3, 0.1}, n, 0.8, 1.0), {}};
        check_paths(a, b);
        CHECK(overlap_area(a, a) == doctest::Approx(area(a)).epsilon(1e-12));
    }
}

}  // TEST_SUITE
