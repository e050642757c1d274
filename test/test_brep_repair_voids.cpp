// Tests of the pinch repair's second pairing (src/brep_repair.cpp, step
// 1b): around an edge where two or three VOIDS touch (cavities of a block
// sharing an edge), the solid-wedge pairing leaves the edge's faces on one
// copy; the repair pairs them across the voids instead. Hand-built meshes
// for solids and voids along an edge, at 4 and 6 faces, with a further
// pinch at an end; each repaired mesh is checked by the library's checker
// (closed, manifold, oriented, same volume, same faces at the same points),
// and the old rule (the frozen oracle) is shown to leave the edge.
// Coordinates scaled by 2^60 and 2^-60 make the same decisions.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "../src/brep_check_internal.hpp"
#include "../src/brep_internal.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/mesh_io.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/slice.hpp"
#include "oracle/brep_repair_reference.hpp"
#include "test_brep_expect.hpp"
#include "test_brep_factories.hpp"

using namespace cmbg;
using namespace testmesh;

namespace {

/// Builds meshes whose vertices are shared by exact coordinates.
struct Builder {
    TriangleMesh m;
    std::map<std::tuple<double, double, double>, std::uint32_t> index;
    /// The index of point p (new if unseen).
    std::uint32_t at(Point3 p) {
        auto [it, fresh] = index.emplace(std::make_tuple(p.x, p.y, p.z), 0u);
        if (fresh) {
            it->second = static_cast<std::uint32_t>(m.vertices.size());
            m.vertices.push_back(p);
        }
        return it->second;
    }
    /// Triangle a b c, or c b a when `inward` (a cavity's boundary).
    void tri(Point3 a, Point3 b, Point3 c, bool inward) {
        if (inward) std::swap(a, c);
        m.triangles.push_back({at(a), at(b), at(c)});
    }
    /// The prism over a convex counter-clockwise polygon from z0 to z1.
    void prism(const std::vector<Point2>& poly, double z0, double z1, bool inward) {
        const std::size_t n = poly.size();
        auto lo = [&](std::size_t i) { return Point3{poly[i % n].x, poly[i % n].y, z0}; };
        auto hi = [&](std::size_t i) { return Point3{poly[i % n].x, poly[i % n].y, z1}; };
        for (std::size_t i = 1; i + 1 < n; ++i) {
            tri(lo(0), lo(i + 1), lo(i), inward);  // bottom, facing -z
            tri(hi(0), hi(i), hi(i + 1), inward);  // top, facing +z
        }
        for (std::size_t i = 0; i < n; ++i) {
            tri(lo(i), lo(i + 1), hi(i + 1), inward);
            tri(lo(i), hi(i + 1), hi(i), inward);
        }
    }
    /// The pyramid from apex (0, 0, z0) to the square of half side s at z1 > z0.
    void pyramid(double z0, double z1, double s, bool inward) {
        const Point3 apex{0, 0, z0};
        const Point3 q[4] = {{-s, -s, z1}, {s, -s, z1}, {s, s, z1}, {-s, s, z1}};
        for (int i = 0; i < 4; ++i) tri(apex, q[(i + 1) % 4], q[i], inward);
        tri(q[0], q[1], q[2], inward);
        tri(q[0], q[2], q[3], inward);
    }
};

/// The wedge of the unit disk between angles t0 < t1 (degrees) as a triangle at the origin.
std::vector<Point2> wedge(double t0, double t1) {
    const double kRad = 3.14159265358979323846 / 180.0;
    return {{0, 0}, {std::cos(t0 * kRad), std::sin(t0 * kRad)}, {std::cos(t1 * kRad), std::sin(t1 * kRad)}};
}

/// Wedge prisms along the edge (0,0,0)-(0,0,1) at the given angle ranges:
/// solids, or cavities of the block [-2, 2]^2 x [-1, 2]; with `cap`, also a
/// pyramid (solid or cavity like the wedges) with its apex at the edge's top
/// end, a second pinch there.
TriangleMesh wedges(const std::vector<std::pair<double, double>>& angles, bool cavities, bool cap) {
    Builder b;
    if (cavities) b.prism({{-2, -2}, {2, -2}, {2, 2}, {-2, 2}}, -1, 2, false);
    for (const auto& [t0, t1] : angles) b.prism(wedge(t0, t1), 0, 1, cavities);
    if (cap) b.pyramid(1, 1.5, 0.25, cavities);
    return b.m;
}

/// The mesh with every coordinate multiplied by s (a power of two: exact).
TriangleMesh scaled(TriangleMesh m, double s) {
    for (Point3& p : m.vertices) p = {p.x * s, p.y * s, p.z * s};
    return m;
}

/// repair_pinches on `input`, checked: the same faces at the same points, a
/// closed oriented manifold with the same signed volume, and the pipeline's
/// local path (defects -> plan -> apply, report updated or checked again)
/// the same mesh and report. Returns the repair's report.
RepairReport repair_and_check(const TriangleMesh& input, std::size_t components) {
    const MeshReport before = check(input);
    REQUIRE(before.nonmanifold_edges + before.pinched_vertices > 0);
    TriangleMesh got = input;
    const RepairReport rep = repair_pinches(got);
    const MeshReport after = check(got);
    INFO(to_text(after));
    CHECK(after.is_closed_manifold());
    CHECK(after.is_oriented());
    CHECK(after.is_valid_solid());
    CHECK(after.nonmanifold_edges == 0);
    CHECK(after.pinched_vertices == 0);
    CHECK(after.components.size() == components);
    CHECK(after.volume == doctest::Approx(before.volume).epsilon(1e-12));
    REQUIRE(got.triangles.size() == input.triangles.size());
    for (std::size_t f = 0; f < got.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) CHECK(got.vertices[got.triangles[f][k]] == input.vertices[input.triangles[f][k]]);
    CHECK(got.vertices.size() == input.vertices.size() + rep.vertices_added);

    // The pipeline's path: planned on the check's defects only.
    detail::TopologyDefects defects;
    MeshReport topo = detail::check_topology(input, 1, &defects);
    const detail::PinchPlan plan = detail::plan_pinch_repair(input, defects.candidates);
    CHECK(plan.report.edges_split == rep.edges_split);
    CHECK(plan.report.edges_split_across_voids == rep.edges_split_across_voids);
    CHECK(plan.report.vertices_added == rep.vertices_added);
    TriangleMesh local = input;
    detail::apply_pinch_repair(local, plan);
    CHECK(local.vertices == got.vertices);
    CHECK(local.triangles == got.triangles);
    if (detail::update_report_after_repair(topo, defects, plan)) {
        CHECK(topo.nonmanifold_edges == 0);
        CHECK(topo.pinched_vertices == 0);
    }
    return rep;
}

/// Edges with more than two faces that the old rule (solid wedges only) leaves.
std::uint32_t left_by_old_rule(const TriangleMesh& input) {
    TriangleMesh old = input;
    (void)detail::repair_pinches_reference(old);
    return check(old).nonmanifold_edges;
}

}  // namespace

TEST_SUITE("brep_repair") {

TEST_CASE("void pairing: two voxel cavities sharing an edge inside a block") {
    std::set<std::tuple<int, int, int>> cells;
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 4; ++y)
            for (int z = 0; z < 4; ++z) cells.insert({x, y, z});
    cells.erase({1, 1, 2});
    cells.erase({2, 2, 2});  // touches (1, 1, 2) along x = y = 2, z in [2, 3]
    const TriangleMesh m = voxels(cells);
    REQUIRE(check(m).nonmanifold_edges == 1);
    CHECK(left_by_old_rule(m) == 1);  // the solid wedges' pairing splits no end
    const RepairReport rep = repair_and_check(m, 3);  // the block and the two cavities
    CHECK(rep.edges_split == 1);
    CHECK(rep.edges_split_across_voids == 1);
    CHECK(rep.vertices_split == 2);  // both ends: one copy per cavity
    CHECK(rep.vertices_added == 2);
    TriangleMesh got = m;
    (void)repair_pinches(got);
    const MeshReport r = check(got);
    CHECK(r.volume == doctest::Approx(62.0));
    int cavities = 0;
    for (const ComponentInfo& c : r.components) {
        CHECK(c.genus == 0);
        if (c.volume < 0) {
            ++cavities;
            CHECK(c.volume == doctest::Approx(-1.0));
            CHECK(c.faces == 12);
        }
    }
    CHECK(cavities == 2);

    // Three cavities pairwise along three edges that meet at (2, 2, 2): at
    // that end the solid wedges' pairing already splits every edge (the
    // cavities join through the corner into one cavity of genus 0), so the
    // second pairing does not act and the old rule's mesh is kept.
    cells.erase({1, 2, 1});
    const TriangleMesh three = voxels(cells);
    REQUIRE(check(three).nonmanifold_edges == 3);
    CHECK(left_by_old_rule(three) == 0);
    const RepairReport r3 = repair_and_check(three, 2);
    CHECK(r3.edges_split == 3);
    CHECK(r3.edges_split_across_voids == 0);
    TriangleMesh old = three, now = three;
    (void)detail::repair_pinches_reference(old);
    (void)repair_pinches(now);
    CHECK(now.vertices == old.vertices);
    CHECK(now.triangles == old.triangles);
}

TEST_CASE("void pairing: solids along an edge keep the solid-wedge pairing") {
    // Two cubes sharing an edge: the old rule separates them, the new one never acts.
    const TriangleMesh cubes = voxels({{0, 0, 0}, {1, 1, 0}});
    CHECK(left_by_old_rule(cubes) == 0);
    const RepairReport rep = repair_and_check(cubes, 2);
    CHECK(rep.edges_split == 1);
    CHECK(rep.edges_split_across_voids == 0);
    // Wedge prisms: 4 faces (two), 6 faces (three) around the edge, with
    // and without a pyramid pinched at the top end.
    for (bool cap : {false, true}) {
        CAPTURE(cap);
        const TriangleMesh two = wedges({{10, 80}, {190, 260}}, false, cap);
        REQUIRE(check(two).nonmanifold_edges == 1);
        CHECK(left_by_old_rule(two) == 0);
        RepairReport r = repair_and_check(two, cap ? 3 : 2);
        CHECK(r.edges_split_across_voids == 0);
        const TriangleMesh three = wedges({{0, 60}, {120, 180}, {240, 300}}, false, cap);
        CHECK(left_by_old_rule(three) == 0);
        r = repair_and_check(three, cap ? 4 : 3);
        CHECK(r.edges_split_across_voids == 0);
        CHECK(r.vertices_added == (cap ? 5u : 4u));  // two more copies per end (+1 for the pyramid)
    }
}

TEST_CASE("void pairing: cavities along an edge at 4 and 6 faces, with a pinch at an end") {
    for (bool cap : {false, true}) {
        CAPTURE(cap);
        const TriangleMesh two = wedges({{10, 80}, {190, 260}}, true, cap);
        REQUIRE(check(two).nonmanifold_edges == 1);
        CHECK(left_by_old_rule(two) == 1);
        RepairReport r = repair_and_check(two, cap ? 4 : 3);
        CHECK(r.edges_split_across_voids == 1);
        CHECK(r.vertices_added == (cap ? 3u : 2u));

        const TriangleMesh three = wedges({{0, 60}, {120, 180}, {240, 300}}, true, cap);
        REQUIRE(check(three).nonmanifold_edges == 1);
        CHECK(left_by_old_rule(three) == 1);
        r = repair_and_check(three, cap ? 5 : 4);
        CHECK(r.edges_split_across_voids == 1);
        CHECK(r.vertices_added == (cap ? 5u : 4u));
    }
}

TEST_CASE("void pairing: the same decisions at coordinates scaled by 2^60 and 2^-60") {
    const std::vector<TriangleMesh> meshes = {
        wedges({{10, 80}, {190, 260}}, true, true), wedges({{0, 60}, {120, 180}, {240, 300}}, true, false),
        wedges({{0, 60}, {120, 180}, {240, 300}}, false, true)};
    for (const TriangleMesh& m : meshes) {
        TriangleMesh plain = m;
        const RepairReport want = repair_pinches(plain);
        for (double s : {std::ldexp(1.0, 60), std::ldexp(1.0, -60)}) {
            CAPTURE(s);
            TriangleMesh big = scaled(m, s);
            const RepairReport got = repair_pinches(big);
            CHECK(got.edges_split == want.edges_split);
            CHECK(got.edges_split_across_voids == want.edges_split_across_voids);
            CHECK(got.vertices_added == want.vertices_added);
            CHECK(got.first_split_vertices == want.first_split_vertices);
            CHECK(big.triangles == plain.triangles);
            CHECK(big.vertices == scaled(plain, s).vertices);
            const MeshReport r = check(big);
            CHECK(r.is_valid_solid());
        }
    }
}

TEST_CASE("void pairing: the report update at huge and tiny coordinates equals a fresh check") {
    // Pinches on two-face edges only (the report is updated, not checked
    // again): two octahedra glued at two vertices, and cubes at a corner.
    TriangleMesh two = octahedron();
    TriangleMesh other = octahedron();
    for (Point3& q : other.vertices) q = {q.x + 3, q.y, q.z};
    append(two, other);
    for (auto& t : two.triangles)
        for (auto& v : t) v = v == 6 ? 0 : v == 7 ? 2 : v;
    const std::vector<TriangleMesh> meshes = {two, voxels({{0, 0, 0}, {1, 1, 1}})};
    int derived = 0;
    for (const TriangleMesh& m0 : meshes)
        for (double s : {1.0, std::ldexp(1.0, 60), std::ldexp(1.0, -60)}) {
            CAPTURE(s);
            const TriangleMesh m = scaled(m0, s);
            detail::TopologyDefects defects;
            MeshReport rep = detail::check_topology(m, 1, &defects);
            const detail::PinchPlan plan = detail::plan_pinch_repair(m, defects.candidates);
            TriangleMesh fixed = m;
            detail::apply_pinch_repair(fixed, plan);
            const MeshReport fresh = detail::check_topology(fixed, 1);
            if (!detail::update_report_after_repair(rep, defects, plan)) continue;
            ++derived;
            expect_same_report(rep, fresh);
        }
    CHECK(derived == 6);
}

TEST_CASE("void pairing: the femur at 300 planes, slices 13 and 14, direct BG") {
    // Two slices of `cmbg slice fixtures/real/femur.off -n 300`: direct BG
    // leaves an edge of four faces in slice 14's plane where a hole tube
    // closes onto an edge of the top cap's triangulation (two voids on one
    // edge, as in the whole stack at slice 14, see docs/FIDELITY.md).
    const Result<TriangleMesh> femur = read_mesh_file("fixtures/real/femur.off");
    REQUIRE_MESSAGE(femur.ok(), femur.error.to_string());
    SliceOptions so;
    so.count = 300;
    Result<Stack> stack = slice_mesh(femur.value, so);
    REQUIRE_MESSAGE(stack.ok(), stack.error.to_string());
    Stack piece = stack.value;
    piece.slices.assign(stack.value.slices.begin() + 13, stack.value.slices.begin() + 15);
    ReconstructOptions ro;
    ro.threads = 1;
    ro.method = Method::DirectBG;
    ro.repair_pinches = false;
    const Result<Reconstruction> raw = reconstruct(piece, ro);
    REQUIRE_MESSAGE(raw.ok(), raw.error.to_string());
    CHECK(raw.value.report.mesh.nonmanifold_edges == 1);
    CHECK(left_by_old_rule(raw.value.mesh) == 1);
    ro.repair_pinches = true;
    const Result<Reconstruction> r = reconstruct(piece, ro);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    INFO(to_text(r.value.report.mesh));
    CHECK(r.value.report.mesh.is_valid_solid());
    CHECK(r.value.report.pinch_repairs.edges_split_across_voids == 1);
    CHECK(check(r.value.mesh).is_valid_solid());
    const RepairReport rep = repair_and_check(raw.value.mesh, r.value.report.mesh.components.size());
    CHECK(rep.edges_split_across_voids == 1);
    TriangleMesh same = raw.value.mesh;
    (void)repair_pinches(same);
    CHECK(same.vertices == r.value.mesh.vertices);  // the pipeline's repair is repair_pinches
    CHECK(same.triangles == r.value.mesh.triangles);
    TriangleMesh old = raw.value.mesh;  // SolidWedgesOnly is the old rule
    (void)repair_pinches(old, PinchPairing::SolidWedgesOnly);
    CHECK(check(old).nonmanifold_edges == 1);
}

}  // TEST_SUITE
