// test_brep_repair_local.cpp — the local pinch repair (brep_repair.cpp)
// against the whole-mesh algorithm it replaced (test/oracle/
// brep_repair_reference.cpp): repair_pinches, and the pipeline's path
// (check_topology's defects -> plan_pinch_repair -> apply_pinch_repair),
// make the same vertices and triangles and the same RepairReport on random
// meshes full of pinches and non-manifold edges: voxel sets (edges of 4
// faces, vertices of 3+ fans, pinches next to each other), closed meshes
// glued at vertices and edges, and random identifications with flipped,
// duplicated, degenerate and unusable faces (unpaired edges, degenerate
// faces around an edge). The report update (update_report_after_repair)
// equals check_topology of the repaired mesh field by field wherever it
// claims to be exact, and the tests make sure it does so on most meshes.
// The oracle is the old rule (solid wedges only): where the second pairing
// (across the void wedges, two voids along an edge) acts, the meshes are
// not compared with it; there the old result must keep an edge of more
// than two faces that the new one splits (test_brep_repair_voids.cpp has
// the hand-built cases).
#include <doctest/doctest.h>

#include <set>
#include <tuple>

#include "../src/brep_check_internal.hpp"
#include "../src/brep_internal.hpp"
#include "oracle/brep_repair_reference.hpp"
#include "test_brep_expect.hpp"
#include "test_brep_factories.hpp"
#include "test_rng.hpp"

using namespace cmbg;
using namespace testmesh;

namespace {

/// Equality of two repair reports.
void expect_same_repair(const RepairReport& a, const RepairReport& b) {
    CHECK(a.edges_split == b.edges_split);
    CHECK(a.edges_unpaired == b.edges_unpaired);
    CHECK(a.vertices_split == b.vertices_split);
    CHECK(a.vertices_added == b.vertices_added);
    CHECK(a.first_split_vertices == b.first_split_vertices);
}

/// The mesh with every index w replaced by u (w stays, unused).
void identify(TriangleMesh& m, std::uint32_t u, std::uint32_t w) {
    for (auto& t : m.triangles)
        for (auto& v : t)
            if (v == w) v = u;
}

/// A random set of unit voxels in a small box: edges shared by two
/// diagonal cubes, corners shared by up to eight, pinches side by side.
TriangleMesh random_voxels(testrng::SplitMix64& rng) {
    std::set<std::tuple<int, int, int>> cells;
    const int nx = rng.integer(2, 4), ny = rng.integer(2, 3), nz = rng.integer(1, 3);
    const int percent = rng.integer(25, 60);
    for (int x = 0; x < nx; ++x)
        for (int y = 0; y < ny; ++y)
            for (int z = 0; z < nz; ++z)
                if (rng.below(100) < percent) cells.insert({x, y, z});
    if (cells.empty()) cells.insert({0, 0, 0});
    return voxels(cells);
}

/// Closed meshes glued at random vertices (plain pinches, several fans at
/// one vertex) and, sometimes, at an edge of each.
TriangleMesh glued(testrng::SplitMix64& rng) {
    TriangleMesh m;
    const int parts = rng.integer(2, 5);
    std::vector<std::uint32_t> start;
    for (int p = 0; p < parts; ++p) {
        start.push_back(static_cast<std::uint32_t>(m.vertices.size()));
        const Point3 o{double(rng.integer(-3, 3)), double(rng.integer(-3, 3)), double(rng.integer(-3, 3))};
        switch (rng.below(4)) {
            case 0: append(m, tetrahedron(o, rng.integer(1, 2))); break;
            case 1: append(m, torus(static_cast<std::uint32_t>(rng.integer(3, 5)), 3, 2.0, 1.0, o)); break;
            case 2: append(m, voxels({{int(o.x), int(o.y), int(o.z)}, {int(o.x) + 1, int(o.y), int(o.z)}})); break;
            default: {
                TriangleMesh oct = octahedron();
                for (Point3& q : oct.vertices) q = {q.x + o.x, q.y + o.y, q.z + o.z};
                append(m, oct);
            }
        }
    }
    start.push_back(static_cast<std::uint32_t>(m.vertices.size()));
    auto pick = [&](int p) {
        return start[p] + static_cast<std::uint32_t>(rng.below(static_cast<int>(start[p + 1] - start[p])));
    };
    const int glues = rng.integer(1, 4);
    for (int g = 0; g < glues; ++g) {
        const int p = rng.below(parts), q = rng.below(parts);
        if (p == q) continue;
        identify(m, pick(p), pick(q));
    }
    if (rng.below(3) == 0) {  // an edge of part 0 onto an edge of part 1
        const auto& t0 = m.triangles[static_cast<std::size_t>(rng.below(4))];
        std::size_t f1 = 0;
        while (f1 + 1 < m.triangles.size() && m.triangles[f1][0] < start[1]) ++f1;
        const auto t1 = m.triangles[f1];
        if (t1[0] >= start[1] && t1[1] >= start[1] && t1[0] != t0[0] && t1[1] != t0[1]) {
            const std::uint32_t a = t0[0], b = t0[1];
            identify(m, a, t1[0]);
            identify(m, b, t1[1]);
        }
    }
    return m;
}

/// Anything: a glued or voxel mesh with random identifications of nearby
/// vertices, flipped faces (unpaired edges), duplicated faces, a vertex
/// moved onto a face's edge (degenerate faces around an edge), faces with a
/// repeated index and, rarely, an out-of-range index.
TriangleMesh chaos(testrng::SplitMix64& rng) {
    TriangleMesh m = rng.below(2) ? glued(rng) : random_voxels(rng);
    const std::uint32_t nv = static_cast<std::uint32_t>(m.vertices.size());
    const int ops = rng.integer(1, 6);
    for (int k = 0; k < ops; ++k) {
        auto& t = m.triangles[static_cast<std::size_t>(rng.below(static_cast<int>(m.triangles.size())))];
        switch (rng.below(6)) {
            case 0: {  // identify two vertices of neighbouring faces
                const auto& u = m.triangles[static_cast<std::size_t>(rng.below(static_cast<int>(m.triangles.size())))];
                if (u[0] != t[2]) identify(m, t[2], u[0]);
                break;
            }
            case 1: std::swap(t[0], t[1]); break;  // flipped
            case 2: {
                const std::array<std::uint32_t, 3> copy = t;
                m.triangles.push_back(rng.below(2) ? copy : std::array<std::uint32_t, 3>{copy[0], copy[2], copy[1]});
                break;
            }
            case 3: {  // t's third corner onto the midpoint of its first edge
                const Point3 a = m.vertices[t[0]], b = m.vertices[t[1]];
                m.vertices[t[2]] = {0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.z + b.z)};
                break;
            }
            case 4: t[2] = t[0]; break;  // repeated index: unusable
            default:
                if (rng.below(4) == 0) t[1] = nv + static_cast<std::uint32_t>(rng.below(3));  // invalid
        }
    }
    return m;
}

/// Counts of what the comparisons met, so the tests can ask that each
/// path was taken.
struct Seen {
    int meshes = 0, repaired = 0;
    int derived = 0, rechecked = 0;  ///< repaired meshes whose report was updated / checked again
    int edges_split = 0, edges_unpaired = 0, many_fans = 0;
    int void_paired = 0;  ///< meshes where the second pairing acted (not compared with the oracle)
};

/// One mesh: repair_pinches and the pipeline's path against the oracle,
/// and the updated report against a second check.
void compare(const TriangleMesh& input, Seen& seen) {
    ++seen.meshes;
    TriangleMesh want = input;
    const RepairReport want_rep = detail::repair_pinches_reference(want);

    TriangleMesh old = input;  // SolidWedgesOnly is the old rule exactly
    expect_same_repair(repair_pinches(old, PinchPairing::SolidWedgesOnly), want_rep);
    CHECK(old.vertices == want.vertices);
    CHECK(old.triangles == want.triangles);
    TriangleMesh got = input;
    const RepairReport got_rep = repair_pinches(got);
    // The oracle is the old rule (solid wedges only): compared exactly
    // where the second pairing (across voids) does not act; where it acts,
    // the old rule must have left an edge of more than two faces that the
    // new one does not, with the same faces at the same points.
    const bool voids = got_rep.edges_split_across_voids != 0;
    if (!voids) {
        expect_same_repair(got_rep, want_rep);
        CHECK(got.vertices == want.vertices);
        CHECK(got.triangles == want.triangles);
    } else {
        ++seen.void_paired;
        CHECK(detail::check_topology(got, 1).nonmanifold_edges < detail::check_topology(want, 1).nonmanifold_edges);
        CHECK(got_rep.edges_split == want_rep.edges_split);
        CHECK(got_rep.edges_unpaired == want_rep.edges_unpaired);
        REQUIRE(got.triangles.size() == input.triangles.size());
        for (std::size_t f = 0; f < input.triangles.size(); ++f)
            for (int k = 0; k < 3; ++k)
                if (input.triangles[f][k] < input.vertices.size())
                    CHECK(got.vertices[got.triangles[f][k]] == input.vertices[input.triangles[f][k]]);
    }

    // The pipeline: plan on the defects' stars only, then update the report.
    detail::TopologyDefects defects;
    MeshReport rep = detail::check_topology(input, 1, &defects);
    {
        detail::TopologyDefects other;  // the defects do not depend on the thread count
        const MeshReport rep3 = detail::check_topology(input, 3, &other);
        CHECK(other.pinched == defects.pinched);
        CHECK(other.nonmanifold_edges == defects.nonmanifold_edges);
        CHECK(other.candidates.corners == defects.candidates.corners);
        CHECK(other.pinched_touching == defects.pinched_touching);
        CHECK(rep3.pinched_vertices == rep.pinched_vertices);
    }
    CHECK(defects.pinched.size() == rep.pinched_vertices);
    CHECK(defects.nonmanifold_edges.size() == rep.nonmanifold_edges);
    const detail::PinchPlan plan = detail::plan_pinch_repair(input, defects.candidates);
    expect_same_repair(plan.report, got_rep);  // the pipeline's path is repair_pinches(m)
    CHECK(plan.report.edges_split_across_voids == got_rep.edges_split_across_voids);
    TriangleMesh local = input;
    detail::apply_pinch_repair(local, plan);
    CHECK(local.vertices == got.vertices);
    CHECK(local.triangles == got.triangles);

    if (!plan.copied.empty()) ++seen.repaired;
    seen.edges_split += want_rep.edges_split != 0;
    seen.edges_unpaired += want_rep.edges_unpaired != 0;
    seen.many_fans += want_rep.vertices_added > want_rep.vertices_split;
    const MeshReport after = detail::check_topology(got, 1);
    if (detail::update_report_after_repair(rep, defects, plan)) {
        if (!plan.copied.empty()) ++seen.derived;
        expect_same_report(rep, after);
    } else {
        ++seen.rechecked;
    }
}

}  // namespace

TEST_SUITE("brep_repair") {

TEST_CASE("local repair: same as the whole-mesh repair on the shapes of test_brep_repair.cpp") {
    Seen seen;
    compare(TriangleMesh{}, seen);
    compare(torus(8, 6), seen);
    compare(voxels({{0, 0, 0}, {1, 1, 0}}), seen);            // an edge of four faces
    compare(voxels({{0, 0, 0}, {1, 1, 1}}), seen);            // a vertex of two fans
    compare(voxels({{0, 0, 0}, {1, 1, 0}, {1, 0, 1}}), seen);  // three such edges at one vertex
    compare(voxels({{0, 0, 0}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}}), seen);
    TriangleMesh fin;  // three faces on one edge, not alternating: unpaired
    fin.vertices = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, -1, 0}};
    fin.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    compare(fin, seen);
    TriangleMesh flat = fin;  // every face around the edge degenerate: no angles
    flat.vertices = {{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {0, 0, -1}};
    compare(flat, seen);
    CHECK(seen.edges_split >= 3);
    CHECK(seen.edges_unpaired >= 2);

    // Pinches next to each other, and three fans at one vertex, on
    // two-face edges only: the report is updated, not checked again.
    TriangleMesh two = octahedron();
    TriangleMesh other = octahedron();
    for (Point3& q : other.vertices) q = {q.x + 3, q.y, q.z};
    append(two, other);
    identify(two, 0, 6);  // +x of the first onto +x of the second
    identify(two, 2, 7);  // +y (next to +x) onto -x (opposite +x)
    seen = Seen{};
    compare(two, seen);
    CHECK(seen.derived == 1);
    TriangleMesh three = tetrahedron();
    append(three, tetrahedron({2, 0, 0}));
    append(three, tetrahedron({0, 2, 0}));
    identify(three, 0, 4);
    identify(three, 0, 8);
    seen = Seen{};
    compare(three, seen);
    CHECK(seen.derived == 1);
    CHECK(seen.many_fans == 1);
    TriangleMesh self = torus(8, 4);  // a pinch inside one component: two far vertices of a torus
    identify(self, 0, 4 * 4 + 2);
    seen = Seen{};
    compare(self, seen);
    CHECK(seen.derived == 1);
}

TEST_CASE("local repair: same as the whole-mesh repair on random voxel sets") {
    testrng::SplitMix64 rng(0x7a11);
    Seen seen;
    for (int i = 0; i < 150; ++i) {
        CAPTURE(i);
        compare(random_voxels(rng), seen);
    }
    CHECK(seen.repaired > 75);
    CHECK(seen.edges_split > 50);
    CHECK(seen.many_fans > 10);
    CHECK(seen.rechecked > 50);  // split vertices on edges of four faces: checked again
    CHECK(seen.void_paired >= 1);  // two voxel voids along an edge, split by the second pairing
}

TEST_CASE("local repair: same as the whole-mesh repair on glued closed meshes") {
    testrng::SplitMix64 rng(0x61ed);
    Seen seen;
    for (int i = 0; i < 150; ++i) {
        CAPTURE(i);
        compare(glued(rng), seen);
    }
    CHECK(seen.repaired > 100);
    CHECK(seen.derived > 60);  // mostly plain pinches: the report is updated
    CHECK(seen.many_fans > 5);
}

TEST_CASE("local repair: same as the whole-mesh repair on chaotic identifications") {
    testrng::SplitMix64 rng(0xc4a05);
    Seen seen;
    for (int i = 0; i < 300; ++i) {
        CAPTURE(i);
        compare(chaos(rng), seen);
    }
    CHECK(seen.repaired > 150);
    CHECK(seen.edges_unpaired > 10);
    CHECK(seen.derived > 20);
    CHECK(seen.rechecked > 50);
}

}  // TEST_SUITE
