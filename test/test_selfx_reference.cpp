// test_selfx_reference.cpp — the fast self-intersection test
// (brep_intersect.cpp with the shortcut pair test of brep_intersect_pair.cpp)
// against the straightforward reference (brep_intersect_reference.cpp: every
// orient3d evaluated, all pairs of overlapping boxes): the same pair answers
// and the same report, field for field, at 1, 2, 3 and 5 threads, on small
// meshes full of the degenerate contacts the shortcuts are about — shared
// corners and edges, coplanar caps in one z plane and in x / y planes,
// touching at a vertex, duplicated triangles, coincident vertex copies.
#include <doctest/doctest.h>

#include <cstdint>

#include "../src/brep_internal.hpp"
#include "oracle/brep_intersect_reference.hpp"
#include "cmbg/brep.hpp"
#include "test_rng.hpp"
#include "test_selfx_util.hpp"

using namespace cmbg;

namespace {

using Rng = testrng::SplitMix64;

/// A soup on a small integer lattice: vertices are reused by index (shared
/// corners and edges), copied with a new index (coincident vertices), many
/// triangles lie in one plane z = const (or x / y = const), some repeat.
TriangleMesh lattice_soup(Rng& rng, int triangles, int range, int z_range, int copies) {
    TriangleMesh m;
    auto coord = [&](int r) { return static_cast<double>(rng.below(static_cast<std::uint64_t>(r))); };
    const int nv = triangles;  // about 3 uses per vertex
    for (int i = 0; i < nv; ++i) m.vertices.push_back({coord(range), coord(range), coord(z_range)});
    for (int i = 0; i < copies; ++i) m.vertices.push_back(m.vertices[rng.below(static_cast<std::uint64_t>(nv))]);
    auto pick = [&]() { return static_cast<std::uint32_t>(rng.below(m.vertices.size())); };
    for (int t = 0; t < triangles; ++t) {
        const std::uint32_t a = pick();
        std::uint32_t b = pick(), c = pick();
        const int kind = static_cast<int>(rng.below(4));
        if (kind == 1 && !m.triangles.empty()) {  // share an edge with an earlier triangle
            const auto& o = m.triangles[rng.below(m.triangles.size())];
            b = o[0];
            c = o[1];
        } else if (kind == 2) {  // a cap: three vertices in a's plane of some axis
            const int axis = static_cast<int>(rng.below(3));
            Point3 p = m.vertices[a], q = m.vertices[a];
            p.x = coord(range), p.y = coord(range), q.x = coord(range), q.y = coord(range);
            if (axis == 0) p = {m.vertices[a].x, p.y, coord(z_range)}, q = {m.vertices[a].x, q.y, coord(z_range)};
            if (axis == 1) p = {p.x, m.vertices[a].y, coord(z_range)}, q = {q.x, m.vertices[a].y, coord(z_range)};
            m.vertices.push_back(p);
            m.vertices.push_back(q);
            b = static_cast<std::uint32_t>(m.vertices.size() - 2);
            c = static_cast<std::uint32_t>(m.vertices.size() - 1);
        }
        m.triangles.push_back({a, b, c});
        if (rng.below(20) == 0) m.triangles.push_back({b, c, a});  // a duplicate
    }
    return m;
}

/// The fast report equals the reference at several thread counts.
void same_as_reference(const TriangleMesh& m) {
    selfxtest::check_report_at_threads(m, detail::find_self_intersections_reference(m));
}

}  // namespace

TEST_SUITE("brep") {

TEST_CASE("selfx: the fast pair test answers as the reference on degenerate-rich lattice soups") {
    Rng rng{4242};
    std::uint64_t tested = 0, hits = 0, shared = 0, coplanar = 0;
    for (int round = 0; round < 40; ++round) {
        const TriangleMesh m = lattice_soup(rng, 60, round % 2 ? 4 : 6, round % 3 ? 3 : 1, 6);
        for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
            if (is_degenerate(m, t)) continue;
            for (std::uint32_t u = t + 1; u < m.triangles.size(); ++u) {
                if (is_degenerate(m, u)) continue;
                const bool ref = detail::triangles_intersect_reference(m, t, u);
                CAPTURE(round);
                CAPTURE(t);
                CAPTURE(u);
                REQUIRE(triangles_intersect(m, t, u) == ref);
                REQUIRE(triangles_intersect(m, u, t) == ref);
                ++tested;
                hits += ref;
                int same = 0, flat = 0;
                for (std::uint32_t i : m.triangles[t])
                    for (std::uint32_t j : m.triangles[u]) {
                        const Point3 &p = m.vertices[i], &q = m.vertices[j];
                        same += p.x == q.x && p.y == q.y && p.z == q.z;
                    }
                for (std::uint32_t i : m.triangles[u]) flat += m.vertices[i].z == m.vertices[m.triangles[t][0]].z;
                for (std::uint32_t i : m.triangles[t]) flat += m.vertices[i].z == m.vertices[m.triangles[t][0]].z;
                shared += same > 0;
                coplanar += flat == 6;
            }
        }
    }
    // The soups exercise what they are meant to: many contacts of each kind.
    CHECK(tested > 20000);
    CHECK(hits > 2000);
    CHECK(tested - hits > 2000);
    CHECK(shared > 2000);
    CHECK(coplanar > 500);
}

TEST_CASE("selfx: the fast report equals the all-pairs reference at 1, 2, 3 and 5 threads") {
    Rng rng{99};
    for (int round = 0; round < 12; ++round) {
        CAPTURE(round);
        same_as_reference(lattice_soup(rng, round < 6 ? 80 : 400, round % 2 ? 5 : 8, round % 3 ? 4 : 1, 10));
    }
    // A fine grid of caps in one plane next to a slanted sheet: thousands of
    // coplanar shared-corner and shared-edge pairs, and crossings.
    TriangleMesh grid;
    const std::uint32_t n = 24;
    for (std::uint32_t i = 0; i <= n; ++i)
        for (std::uint32_t j = 0; j <= n; ++j) grid.vertices.push_back({double(i), double(j), 0.0});
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < n; ++j) {
            const std::uint32_t a = i * (n + 1) + j, b = a + n + 1;
            grid.triangles.push_back({a, b, b + 1});
            grid.triangles.push_back({a, b + 1, a + 1});
        }
    const std::uint32_t s = static_cast<std::uint32_t>(grid.vertices.size());
    grid.vertices.push_back({-1, 3.5, -2});
    grid.vertices.push_back({n + 1.0, 3.5, -2});
    grid.vertices.push_back({3.5, 5.5, 2});
    grid.triangles.push_back({s, s + 1, s + 2});
    grid.triangles.push_back(grid.triangles[7]);  // a duplicate cap
    const SelfIntersectionReport ref = detail::find_self_intersections_reference(grid);
    CHECK(ref.intersecting_pairs > 10);
    same_as_reference(grid);
}

}  // TEST_SUITE
