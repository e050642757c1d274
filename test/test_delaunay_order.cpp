// The Delaunay construction's insertion order (detail::insertion_order,
// src/delaunay_kernel.hpp): BRIO rounds from a hash of the id, each sorted
// along the Hilbert curve of 2^24 x 2^24 cells over the points' box, ties by
// id. The order fixes the triangle numbering, so every output byte
// downstream: here it is compared with a plain evaluation of the same
// definition (the curve one level and one bit at a time, the round by
// counting trailing ones, one std::sort by (key, id)) on random, clustered
// (many points sharing the top levels of the curve), duplicated, lattice
// and shuffled inputs, below and above the size where the keys start as
// 16-bit prefixes.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "../src/delaunay_kernel.hpp"
#include "test_rng.hpp"

using namespace cmbg;

namespace {

/// One level of the curve: the symmetry state (bit 0 swap, bit 1
/// complement) and the cell's bits at this level give the digit.
std::uint32_t level_digit(std::uint32_t bx, std::uint32_t by, std::uint32_t& state) {
    const std::uint32_t swap = state & 1u, flip = state >> 1;
    bx ^= flip;
    by ^= flip;
    if (swap) std::swap(bx, by);
    const std::uint32_t low = by ^ 1u;
    state = ((flip ^ (low & bx)) << 1) | (swap ^ low);
    return (3u * bx) ^ by;
}

std::uint64_t reference_hilbert(std::uint32_t x, std::uint32_t y) {
    std::uint64_t d = 0;
    std::uint32_t state = 0;
    for (int level = 23; level >= 0; --level) d = (d << 2) | level_digit((x >> level) & 1u, (y >> level) & 1u, state);
    return d;
}

std::uint64_t reference_round(VertexIndex id) {
    std::uint64_t h = (static_cast<std::uint64_t>(id) + 1) * 0x9e3779b97f4a7c15ull;
    h = (h ^ (h >> 31)) * 0xbf58476d1ce4e5b9ull;
    h ^= h >> 29;
    int ones = 0;
    while (ones < 7 && ((h >> ones) & 1u)) ++ones;
    return static_cast<std::uint64_t>(7 - ones);
}

std::vector<VertexIndex> reference_order(const std::vector<Point2>& points, std::vector<VertexIndex> ids) {
    Box2 box;
    for (const VertexIndex v : ids) box.add(points[v]);
    const double extent = std::max(box.width(), box.height());
    if (!(extent > 0.0)) return ids;
    const double cells = 16777215.0;
    const double scale = cells / extent;
    const auto cell = [&](double v, double lo) -> std::uint32_t {
        const double c = (v - lo) * scale;
        if (!(c > 0.0)) return 0;
        if (c >= cells) return 16777215u;
        return static_cast<std::uint32_t>(c);
    };
    struct Keyed {
        std::uint64_t key;
        VertexIndex id;
    };
    std::vector<Keyed> keyed;
    for (const VertexIndex v : ids)
        keyed.push_back({(reference_round(v) << 48) |
                             reference_hilbert(cell(points[v].x, box.lo.x), cell(points[v].y, box.lo.y)),
                         v});
    std::sort(keyed.begin(), keyed.end(), [](const Keyed& l, const Keyed& r) {
        return l.key < r.key || (l.key == r.key && l.id < r.id);
    });
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = keyed[i].id;
    return ids;
}

/// ids 0 .. n-1 in a shuffled order.
std::vector<VertexIndex> shuffled_ids(std::size_t n, testrng::SplitMix64& rng) {
    std::vector<VertexIndex> ids(n);
    for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<VertexIndex>(i);
    for (std::size_t i = n; i > 1; --i) std::swap(ids[i - 1], ids[static_cast<std::size_t>(rng.below(static_cast<int>(i)))]);
    return ids;
}

void check_order(const std::vector<Point2>& points, const std::vector<VertexIndex>& ids) {
    const std::vector<VertexIndex> got = detail::insertion_order(points, ids);
    const std::vector<VertexIndex> want = reference_order(points, ids);
    REQUIRE(got.size() == want.size());
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < got.size(); ++i) mismatches += got[i] != want[i] ? 1 : 0;
    CHECK(mismatches == 0);
}

}  // namespace

TEST_CASE("insertion order: random points, every size class") {
    testrng::SplitMix64 rng(20261225);
    for (const std::size_t n : {3u, 4u, 17u, 100u, 300u, 1000u, 4096u, 4097u, 20000u}) {
        std::vector<Point2> points(n);
        for (Point2& p : points) p = {rng.uniform(-3.0, 5.0), rng.uniform(1e3, 1e3 + 2.0)};
        check_order(points, shuffled_ids(n, rng));
    }
}

TEST_CASE("insertion order: clustered points share the curve's top levels") {
    testrng::SplitMix64 rng(7);
    for (const std::size_t n : {50u, 600u, 3000u, 9000u}) {
        // Most points inside 1e-5 of the extent around a few centres (one
        // prefix cell each), a few far away to set the box.
        std::vector<Point2> points;
        for (std::size_t i = 0; i < n; ++i) {
            const double cx = static_cast<double>(i % 3), cy = static_cast<double>(i % 5);
            points.push_back({cx + rng.uniform(0.0, 1e-5), cy + rng.uniform(0.0, 1e-5)});
        }
        points.push_back({-10.0, -10.0});
        points.push_back({10.0, 10.0});
        check_order(points, shuffled_ids(points.size(), rng));
    }
}

TEST_CASE("insertion order: duplicates and lattices tie by id") {
    testrng::SplitMix64 rng(11);
    std::vector<Point2> points;
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j) points.push_back({static_cast<double>(i), static_cast<double>(j)});
    const std::size_t lattice = points.size();
    for (std::size_t k = 0; k < 500; ++k) points.push_back(points[static_cast<std::size_t>(rng.below(static_cast<int>(lattice)))]);  // exact duplicates
    check_order(points, shuffled_ids(points.size(), rng));
    // A subset in a non-increasing id order, as triangulate_subset passes.
    std::vector<VertexIndex> some;
    for (VertexIndex v = static_cast<VertexIndex>(points.size()); v-- > 0;)
        if (v % 3 != 1) some.push_back(v);
    check_order(points, some);
    // All equal: no box, the ids as given.
    const std::vector<Point2> same(10, Point2{2.0, 2.0});
    CHECK(detail::insertion_order(same, shuffled_ids(10, rng)).size() == 10);
    check_order(same, shuffled_ids(10, rng));
}
