// test_brep_expect.hpp — doctest checks shared by the brep tests.
#pragma once

#include <doctest/doctest.h>

#include "cmbg/brep.hpp"

namespace testmesh {

using cmbg::ComponentInfo;
using cmbg::MeshReport;

/// Field-by-field equality of two topology reports (volumes exactly).
inline void expect_same_report(const MeshReport& a, const MeshReport& b) {
    CHECK(a.vertices == b.vertices);
    CHECK(a.triangles == b.triangles);
    CHECK(a.edges == b.edges);
    CHECK(a.invalid_triangles == b.invalid_triangles);
    CHECK(a.unused_vertices == b.unused_vertices);
    CHECK(a.coincident_vertices == b.coincident_vertices);
    CHECK(a.degenerate_triangles == b.degenerate_triangles);
    CHECK(a.first_degenerate == b.first_degenerate);
    CHECK(a.boundary_edges == b.boundary_edges);
    CHECK(a.boundary_loops == b.boundary_loops);
    CHECK(a.nonmanifold_edges == b.nonmanifold_edges);
    CHECK(a.first_nonmanifold_edges == b.first_nonmanifold_edges);
    CHECK(a.pinched_vertices == b.pinched_vertices);
    CHECK(a.first_pinched == b.first_pinched);
    CHECK(a.inconsistent_edges == b.inconsistent_edges);
    CHECK(a.volume == b.volume);
    REQUIRE(a.components.size() == b.components.size());
    for (std::size_t i = 0; i < a.components.size(); ++i) {
        const ComponentInfo &p = a.components[i], &q = b.components[i];
        CAPTURE(i);
        CHECK(p.first_face == q.first_face);
        CHECK(p.faces == q.faces);
        CHECK(p.edges == q.edges);
        CHECK(p.vertices == q.vertices);
        CHECK(p.euler == q.euler);
        CHECK(p.closed == q.closed);
        CHECK(p.manifold == q.manifold);
        CHECK(p.oriented == q.oriented);
        CHECK(p.orientable == q.orientable);
        CHECK(p.genus == q.genus);
        CHECK(p.volume == q.volume);
    }
}

}  // namespace testmesh
