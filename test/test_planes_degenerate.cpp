// Degenerate inputs for the plane settling (reconstruct_planes.cpp) and
// the assembly (reconstruct_assemble.cpp):
//   * identical consecutive slices on a grid (every point a multiple of
//     1/8, so the conforming DTs are full of cocircular quadruples decided
//     by the symbolic perturbation): both slabs of every plane split the
//     slice alike, so the crossing test is skipped there (same_split); the
//     final self-intersection test, which does not skip, finds nothing, the
//     result is the prism with its two tunnels, the same bytes at 1, 2, 3
//     threads;
//   * a slice repeated at the same z: a clear error value (SliceOrder,
//     naming the slice), the same at 1, 2, 3 threads, never a mesh;
//   * the assembly itself never reads z to decide: two slices at equal z
//     give the same triangles and counts as at distinct z.
#include <doctest/doctest.h>

#include <vector>

#include "../src/reconstruct_internal.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/reconstruct.hpp"
#include "test_brep_factories.hpp"

using namespace cmbg;

namespace {

/// Grid step of the snapped stack: every coordinate is a multiple of it.
constexpr double kGrid = 0.125;

/// A polygon through the grid points (i, j) * kGrid, in the order given.
Contour grid_contour(const std::vector<std::pair<int, int>>& ij) {
    Contour c;
    for (const auto& [i, j] : ij) c.points.push_back({i * kGrid, j * kGrid});
    return c;
}

/// One slice of the snapped stack: an L-shaped outline with two square
/// holes (clockwise), every edge along the grid.
Slice grid_slice(double z) {
    Slice s;
    s.z = z;
    s.contours.push_back(grid_contour({{0, 0}, {16, 0}, {16, 8}, {8, 8}, {8, 16}, {0, 16}}));
    s.contours.push_back(grid_contour({{2, 2}, {2, 5}, {5, 5}, {5, 2}}));
    s.contours.push_back(grid_contour({{10, 2}, {10, 6}, {14, 6}, {14, 2}}));
    return s;
}

using testmesh::same_mesh;

}  // namespace

TEST_SUITE("reconstruct") {

TEST_CASE("planes: identical grid-snapped slices skip the crossing test and stay a valid prism") {
    constexpr int kSlices = 5;
    std::vector<TriangleMesh> meshes;
    for (unsigned t : {1u, 2u, 3u}) {
        Stack st;
        for (int k = 0; k < kSlices; ++k) st.slices.push_back(grid_slice(0.5 * k));
        ReconstructOptions o;
        o.threads = t;
        const Result<Reconstruction> r = reconstruct(st, o);
        REQUIRE_MESSAGE(r.ok(), r.error.to_string());
        const ReconstructReport& rep = r.value.report;
        for (const SlabReport& s : rep.slabs) {
            CHECK(s.contact_pairs == 0);
            CHECK(s.contact_edges == 0);
            CHECK(s.merges.empty());
            CHECK(s.crossing_pairs == 0);
        }
        CHECK(rep.mesh.self_intersections.intersecting_pairs == 0);
        CHECK(rep.mesh.is_valid_solid());
        REQUIRE(rep.mesh.components.size() == 1);
        CHECK(rep.mesh.components[0].genus == 2);  // the two holes run through
        meshes.push_back(r.value.mesh);
    }
    CHECK(same_mesh(meshes[1], meshes[0]));
    CHECK(same_mesh(meshes[2], meshes[0]));
}

TEST_CASE("planes: a slice repeated at the same z is an error value naming it, at any thread count") {
    for (unsigned t : {1u, 2u, 3u}) {
        CAPTURE(t);
        Stack st;
        for (double z : {0.0, 0.5, 0.5, 1.0}) st.slices.push_back(grid_slice(z));
        ReconstructOptions o;
        o.threads = t;
        const Result<Reconstruction> r = reconstruct(st, o);
        REQUIRE(!r.ok());
        CHECK(r.error.code == ErrorCode::SliceOrder);
        CHECK(r.error.where.slice == 2);
        CHECK(r.error.message.find("repeats") != std::string::npos);
        CHECK(r.value.mesh.triangles.empty());
    }
}

TEST_CASE("assembly: two slices at equal z assemble as at distinct z (ids decide, not heights)") {
    using Tri = std::array<std::uint32_t, 3>;
    // A unit-square prism between slice 0 (ids 0..3) and slice 1 (4..7):
    // caps from the virtual end slabs, the sides from slab 1, and slab 1's
    // own caps of both slices (opposite to the end slabs': they cancel).
    const std::vector<Point2> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const std::vector<std::vector<Point2>> points = {sq, sq};
    std::vector<std::vector<Tri>> slabs(3);
    slabs[0] = {{0, 2, 1}, {0, 3, 2}};
    slabs[2] = {{4, 5, 6}, {4, 6, 7}};
    for (std::uint32_t i = 0; i < 4; ++i) {
        const std::uint32_t j = (i + 1) % 4;
        slabs[1].push_back({i, j, 4 + j});
        slabs[1].push_back({i, 4 + j, 4 + i});
    }
    slabs[1].push_back({0, 1, 2});  // cancels slab 0's {0, 2, 1}
    slabs[1].push_back({5, 4, 6});  // cancels slab 2's {4, 5, 6}
    TriangleMesh apart, equal;
    const detail::AssemblyCounts a = detail::assemble_slabs(slabs, points, {0.0, 1.0}, 2, apart);
    const detail::AssemblyCounts e = detail::assemble_slabs(slabs, points, {0.5, 0.5}, 2, equal);
    CHECK(a.cancelled_caps == 2);
    CHECK(e.cancelled_caps == a.cancelled_caps);
    CHECK(e.flat_triangles == a.flat_triangles);
    CHECK(equal.triangles == apart.triangles);
    REQUIRE(equal.vertices.size() == apart.vertices.size());
    CHECK(apart.triangles.size() == 14 - 2 * 2);  // two opposite pairs gone
    for (const Point3& p : equal.vertices) CHECK(p.z == 0.5);
}

}  // TEST_SUITE
