// test_brep_topology_threads.cpp — the threaded topology half of check()
// (brep_topology.cpp) gives check()'s (one-thread) report, field for field, at 1, 2, 3
// and 5 threads, on the factories' solids, touching and non-manifold
// unions of them, and random soups with invalid, repeated, duplicated and
// coincident entries (every branch of the report); and its fan test
// agrees with pinches known by construction.
#include <doctest/doctest.h>

#include "../src/brep_check_internal.hpp"
#include "test_brep_factories.hpp"
#include "test_rng.hpp"

using namespace cmbg;
using namespace testmesh;

namespace {

/// A soup of n triangles over m random vertices, some of them copies of
/// others (coincident), with a few out-of-range and repeated indices.
TriangleMesh random_soup(std::uint64_t seed, int m, int n) {
    testrng::SplitMix64 rng(seed);
    TriangleMesh mesh;
    for (int v = 0; v < m; ++v)
        mesh.vertices.push_back(v > 0 && rng.below(8) == 0 ? mesh.vertices[static_cast<std::size_t>(rng.below(v))]
                                                            : Point3{rng.uniform(), rng.uniform(), rng.uniform()});
    for (int t = 0; t < n; ++t) {
        std::array<std::uint32_t, 3> tri;
        for (std::uint32_t& v : tri) v = static_cast<std::uint32_t>(rng.below(m + (rng.below(40) == 0 ? 3 : 0)));
        if (rng.below(30) == 0) tri[2] = tri[0];
        mesh.triangles.push_back(tri);
        if (rng.below(6) == 0) mesh.triangles.push_back({tri[0], tri[2], tri[1]});  // a two-face edge pair
    }
    return mesh;
}

/// Checks the threaded topology report against check()'s at several thread counts.
void same_at_all_threads(const TriangleMesh& mesh) {
    CheckOptions co;
    co.self_intersections = false;
    const std::string want = to_json(check(mesh, co));
    for (unsigned threads : {1u, 2u, 3u, 5u}) {
        INFO("threads " << threads);
        CHECK(to_json(detail::check_topology(mesh, threads)) == want);
    }
}

}  // namespace

TEST_SUITE("brep") {

TEST_CASE("topology on threads: the same report as check() for solids, unions and soups") {
    same_at_all_threads(TriangleMesh{});
    same_at_all_threads(tetrahedron());
    same_at_all_threads(torus(12, 8));
    same_at_all_threads(double_torus());
    // Two cubes sharing an edge (non-manifold edge, pinched ends) and a corner.
    same_at_all_threads(voxels({{0, 0, 0}, {1, 1, 0}}));
    same_at_all_threads(voxels({{0, 0, 0}, {1, 1, 1}}));
    for (std::uint64_t seed = 1; seed <= 40; ++seed) same_at_all_threads(random_soup(seed, 30, 60));
}

TEST_CASE("topology on threads: pinched vertices found per vertex") {
    // Two tetrahedra sharing one vertex (index 0): one pinched vertex, two components.
    TriangleMesh m = tetrahedron();
    TriangleMesh b = tetrahedron({-1, -1, -1});
    for (auto& t : b.triangles)
        for (std::uint32_t& v : t) v = v == 0 ? 0 : v + 3;  // b's apex 0 becomes a's 0
    b.vertices.erase(b.vertices.begin());
    m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
    m.triangles.insert(m.triangles.end(), b.triangles.begin(), b.triangles.end());
    for (unsigned threads : {1u, 2u}) {
        const MeshReport r = detail::check_topology(m, threads);
        CHECK(r.pinched_vertices == 1);
        REQUIRE(r.first_pinched.size() == 1);
        CHECK(r.first_pinched[0] == 0);
        CHECK(r.components.size() == 2);
        CHECK(r.nonmanifold_edges == 0);
        CHECK(r.boundary_edges == 0);
    }
    same_at_all_threads(m);
}

}  // TEST_SUITE
