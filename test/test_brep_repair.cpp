// Tests of repair_pinches: the three pinch shapes BG can leave (two solids
// sharing a vertex, sharing an edge, a bow-tie of two cones) come out as
// closed oriented manifolds with the right components, and each repair is
// counted; a clean mesh is left untouched.
#include <doctest/doctest.h>

#include <cmath>

#include "cmbg/brep.hpp"
#include "test_brep_factories.hpp"

using namespace cmbg;
using namespace testmesh;

namespace {

/// A closed cone: apex, a ring of k points around the z axis at height h, and a cap.
TriangleMesh cone(Point3 apex, double h, std::uint32_t k) {
    TriangleMesh m;
    m.vertices.push_back(apex);
    const double kTwoPi = 6.283185307179586;
    for (std::uint32_t i = 0; i < k; ++i)
        m.vertices.push_back({apex.x + std::cos(kTwoPi * i / k), apex.y + std::sin(kTwoPi * i / k),
                              apex.z + h});
    m.vertices.push_back({apex.x, apex.y, apex.z + h});
    const std::uint32_t centre = k + 1;
    for (std::uint32_t i = 0; i < k; ++i) {
        const std::uint32_t a = 1 + i, b = 1 + (i + 1) % k;
        if (h > 0) {  // apex below the ring: side faces a b apex would face inward
            m.triangles.push_back({0, b, a});
            m.triangles.push_back({centre, a, b});
        } else {
            m.triangles.push_back({0, a, b});
            m.triangles.push_back({centre, b, a});
        }
    }
    return m;
}

/// Checks the repaired mesh: a valid solid of `components` genus-0 parts.
void expect_solid(const TriangleMesh& m, std::size_t components) {
    const MeshReport r = check(m);
    INFO(to_text(r));
    CHECK(r.is_valid_solid());
    CHECK(r.nonmanifold_edges == 0);
    CHECK(r.pinched_vertices == 0);
    REQUIRE(r.components.size() == components);
    for (const ComponentInfo& c : r.components) {
        CHECK(c.genus == 0);
        CHECK(c.volume > 0.0);
    }
}

}  // namespace

TEST_SUITE("brep") {

TEST_CASE("repair: two tetrahedra sharing one vertex") {
    TriangleMesh m = tetrahedron();
    append(m, tetrahedron({-1, -1, -1}));
    for (auto& t : m.triangles)
        for (auto& v : t)
            if (v == 7) v = 0;  // the second apex (-1,-1,0) becomes (0,0,0), shared
    REQUIRE(check(m).pinched_vertices == 1);
    const RepairReport rep = repair_pinches(m);
    CHECK(rep.vertices_split == 1);
    CHECK(rep.vertices_added == 1);
    CHECK(rep.edges_split == 0);
    CHECK(rep.total() == 1);
    CHECK(m.vertices.size() == 9);
    CHECK(m.vertices[8] == m.vertices[0]);  // the copy sits at the same point
    CHECK(rep.first_split_vertices == std::vector<std::uint32_t>{0});
    CHECK(to_json(rep) == "{\"edges_split\":0,\"edges_unpaired\":0,\"edges_split_across_voids\":0,"
                          "\"vertices_split\":1,\"vertices_added\":1,\"first_split_vertices\":[0]}");
    expect_solid(m, 2);
}

TEST_CASE("repair: two cubes sharing an edge are paired by their material wedges") {
    for (int variant = 0; variant < 4; ++variant) {
        // The four diagonal arrangements around the z axis edge at (1, 1).
        const int dx = variant & 1 ? 1 : -1, dy = variant & 2 ? 1 : -1;
        TriangleMesh m = voxels({{1, 1, 0}, {1 + dx, 1 + dy, 0}});
        CAPTURE(variant);
        const MeshReport before = check(m);
        REQUIRE(before.nonmanifold_edges == 1);
        const RepairReport rep = repair_pinches(m);
        CHECK(rep.edges_split == 1);
        CHECK(rep.edges_unpaired == 0);
        CHECK(rep.vertices_split == 2);  // the edge's two endpoints
        CHECK(rep.vertices_added == 2);
        expect_solid(m, 2);
        const MeshReport after = check(m);
        for (const ComponentInfo& c : after.components) {
            CHECK(c.faces == 12);  // each cube whole: its own two faces at the edge
            CHECK(c.volume == doctest::Approx(1.0));
        }
    }
}

TEST_CASE("repair: cubes pinched at a vertex, and a bow-tie of two cones") {
    TriangleMesh m = voxels({{0, 0, 0}, {1, 1, 1}});
    RepairReport rep = repair_pinches(m);
    CHECK(rep.vertices_split == 1);
    CHECK(rep.edges_split == 0);
    expect_solid(m, 2);

    TriangleMesh bow = cone({0, 0, 0}, 1.0, 9);
    TriangleMesh lower = cone({0, 0, 0}, -1.0, 9);
    append(bow, lower);
    for (auto& t : bow.triangles)
        for (auto& v : t)
            if (v == 11) v = 0;  // the lower cone's apex is the upper's
    REQUIRE(check(bow).pinched_vertices == 1);
    rep = repair_pinches(bow);
    CHECK(rep.vertices_split == 1);
    CHECK(rep.vertices_added == 1);
    expect_solid(bow, 2);

    // Three cubes, each pair sharing one edge (three edges meeting at (1,1,1)).
    TriangleMesh many = voxels({{0, 0, 0}, {1, 1, 0}, {1, 0, 1}});
    const MeshReport b = check(many);
    CHECK(b.nonmanifold_edges == 3);
    rep = repair_pinches(many);
    CHECK(rep.edges_split == 3);
    expect_solid(many, 3);
}

TEST_CASE("repair: a clean mesh is untouched; an unpairable fin is counted") {
    TriangleMesh t = torus(8, 6);
    const TriangleMesh before = t;
    const RepairReport rep = repair_pinches(t);
    CHECK(rep.total() == 0);
    CHECK(t.vertices.size() == before.vertices.size());
    CHECK(t.triangles == before.triangles);

    TriangleMesh fin;
    fin.vertices = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, -1, 0}};
    fin.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    const RepairReport r2 = repair_pinches(fin);
    CHECK(r2.edges_unpaired == 1);
    CHECK(r2.edges_split == 0);
}

}  // TEST_SUITE
