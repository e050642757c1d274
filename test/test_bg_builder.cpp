// The optimised slab builder (bg_tetra.cpp) against the first one, kept as
// detail::build_slab_tetrahedra_reference: the same tetrahedra (as sorted
// vertex quadruples; the order differs, the new builder wraps depth first),
// the same T1 / T2 on every slice triangle, and a valid slab (check_slab)
// on random
// sets, grids, identical polygons, concentric circles, tiny and nearly
// collinear sets. The 2D triangulations come from triangulate() (vertex ids
// are the perturbation ranks, as BG requires).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <vector>

#include "cmbg/bg.hpp"
#include "cmbg/delaunay.hpp"
#include "oracle/bg_tetra_reference.hpp"
#include "test_bg_util.hpp"
#include "test_rng.hpp"

using namespace cmbg;

namespace {

using Quad = std::array<std::uint32_t, 4>;

SliceTriangulation slice(const std::vector<Point2>& p) { return bgtest::as_slice(p, 1); }

std::set<Quad> quads(const SlabTetrahedra& s) {
    std::set<Quad> out;
    for (const SlabTet& t : s.tets) {
        Quad q = t.v;
        std::sort(q.begin(), q.end());
        out.insert(q);
    }
    return out;
}

void expect_same(const SliceTriangulation& lo, const SliceTriangulation& hi) {
    REQUIRE(!lo.triangles.empty());
    REQUIRE(!hi.triangles.empty());
    const SlabTetrahedra fast = build_slab_tetrahedra(lo, hi);
    const SlabTetrahedra ref = detail::build_slab_tetrahedra_reference(lo, hi);
    CHECK(check_slab(lo, hi, fast) == "");
    CHECK(check_slab(lo, hi, ref) == "");
    CHECK(fast.tets.size() == ref.tets.size());
    CHECK(quads(fast) == quads(ref));
    // Each slice triangle carries the same T1 / T2 in both.
    auto sorted = [](const SlabTet& t) {
        Quad q = t.v;
        std::sort(q.begin(), q.end());
        return q;
    };
    REQUIRE(fast.t1_of_lower.size() == ref.t1_of_lower.size());
    REQUIRE(fast.t2_of_upper.size() == ref.t2_of_upper.size());
    bool same_carriers = true;
    for (std::size_t k = 0; k < fast.t1_of_lower.size(); ++k)
        same_carriers &= sorted(fast.tets[fast.t1_of_lower[k]]) == sorted(ref.tets[ref.t1_of_lower[k]]);
    for (std::size_t k = 0; k < fast.t2_of_upper.size(); ++k)
        same_carriers &= sorted(fast.tets[fast.t2_of_upper[k]]) == sorted(ref.tets[ref.t2_of_upper[k]]);
    CHECK(same_carriers);
}

void expect_same(const std::vector<Point2>& a, const std::vector<Point2>& b) {
    expect_same(slice(a), slice(b));
}

std::vector<Point2> random_points(testrng::SplitMix64& rng, int n, double scale, double dx) {
    std::vector<Point2> p;
    for (int i = 0; i < n; ++i) p.push_back({dx + scale * rng.uniform(), scale * rng.uniform()});
    return p;
}

std::vector<Point2> grid(int nx, int ny, double step, double ox, double oy) {
    std::vector<Point2> p;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) p.push_back({ox + i * step, oy + j * step});
    return p;
}

std::vector<Point2> ngon(double cx, double cy, double r, int n, double phase) {
    std::vector<Point2> p;
    for (int k = 0; k < n; ++k) {
        const double t = phase + 2 * M_PI * k / n;
        p.push_back({cx + r * std::cos(t), cy + r * std::sin(t)});
    }
    return p;
}

std::vector<Point2> rings(int count, int n, double phase) {
    std::vector<Point2> p;
    for (int k = 1; k <= count; ++k) {
        const std::vector<Point2> r = ngon(0, 0, k, n, phase);
        p.insert(p.end(), r.begin(), r.end());
    }
    return p;
}

}  // namespace

TEST_SUITE("bg") {

TEST_CASE("slab builder = reference builder: random point sets") {
    testrng::SplitMix64 rng(4242);
    for (int trial = 0; trial < 30; ++trial) {
        CAPTURE(trial);
        const int n = 3 + rng.below(300), m = 3 + rng.below(300);
        expect_same(random_points(rng, n, 1.0, 0.0),
                    random_points(rng, m, 0.5 + rng.uniform(), rng.uniform(-0.5, 0.5)));
    }
}

TEST_CASE("slab builder = reference builder: grids, the same grid on both slices") {
    expect_same(grid(12, 12, 1.0, 0, 0), grid(12, 12, 1.0, 0, 0));
    expect_same(grid(10, 7, 1.0, 0, 0), grid(10, 7, 1.0, 0.5, 0.5));
    expect_same(grid(9, 9, 1.0, 0, 0), grid(5, 5, 2.0, 0, 0));  // every other point above
    expect_same(grid(8, 3, 1.0, 0, 0), grid(8, 3, 1.0, 20, 0));  // far apart
}

TEST_CASE("slab builder = reference builder: identical polygons and concentric circles") {
    expect_same(ngon(0, 0, 1, 64, 0), ngon(0, 0, 1, 64, 0));
    expect_same(ngon(0, 0, 1, 40, 0), ngon(0.1, -0.2, 1.3, 40, 0.05));
    expect_same(rings(6, 32, 0), rings(6, 32, 0));
    expect_same(rings(5, 24, 0), rings(4, 24, M_PI / 24));
    // Cocircular on one slice, random on the other.
    testrng::SplitMix64 rng(99);
    expect_same(rings(4, 20, 0), random_points(rng, 80, 6.0, -3.0));
}

TEST_CASE("slab builder = reference builder: tiny and nearly collinear sets") {
    const std::vector<Point2> tri = {{0, 0}, {1, 0}, {0, 1}};
    expect_same(tri, tri);
    expect_same(tri, std::vector<Point2>{{5, 5}, {6, 5}, {5, 7}});
    expect_same(std::vector<Point2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, tri);
    // Many collinear points and one off the line, on each slice.
    std::vector<Point2> line, cross_line;
    for (int k = 0; k < 20; ++k) line.push_back({static_cast<double>(k), 0.0});
    line.push_back({7.5, 1.0});
    for (int k = 0; k < 15; ++k) cross_line.push_back({3.0, static_cast<double>(k) - 7.0});
    cross_line.push_back({2.0, 0.25});
    expect_same(line, line);
    expect_same(line, cross_line);
    // The brute-force triangulation as input, as in test_bg_tetra.cpp.
    expect_same(bgtest::brute_dt(grid(3, 3, 1.0, 0, 0)), bgtest::brute_dt(grid(3, 3, 1.0, 0, 0)));
}

}  // TEST_SUITE

TEST_SUITE("bg") {

TEST_CASE("check_slab_surface: a valid prism passes, each corruption is reported") {
    const std::vector<Point2> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.4}};
    const SliceTriangulation lo = slice(sq), hi = slice(sq);
    const SlabSurface s = extract_slab_surface(lo, hi, build_slab_tetrahedra(lo, hi));
    REQUIRE(check_slab_surface(lo, hi, s) == "");
    REQUIRE(!s.lateral.empty());
    SlabSurface dropped = s;
    dropped.lateral.pop_back();
    CHECK(check_slab_surface(lo, hi, dropped) != "");
    SlabSurface doubled = s;
    doubled.lateral.push_back(s.lateral.front());
    CHECK(check_slab_surface(lo, hi, doubled).find("times in one direction") != std::string::npos);
    SlabSurface flipped = s;
    std::swap(flipped.lateral.front()[1], flipped.lateral.front()[2]);
    CHECK(check_slab_surface(lo, hi, flipped) != "");
    // Everything covered by kept tetrahedra: no caps. Add one: its edges are
    // then used twice or on the wrong side.
    SlabSurface capped = s;
    capped.caps.push_back({lo.triangles[0], lo.triangles[1], lo.triangles[2]});
    CHECK(check_slab_surface(lo, hi, capped) != "");
}

}  // TEST_SUITE
