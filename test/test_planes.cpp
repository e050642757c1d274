// Tests of settle_plane (reconstruct_planes.cpp): contacts between the two
// slabs of one slice plane are settled by uniting the calls involved.
//   * a hand-made stack with the contact of docs/FIDELITY.md ("contacts
//     between adjacent slabs"): a square with a large hole H0 on slice 0
//     and, on slice 1, a small hole H1 half over H0's edge. H0 and H1 are
//     not related (overlap 0.08 of H0's area), H0 is tiled by rule (ii)
//     (0.92 of it lies over slice 1's solid), H1 is processed along its
//     parent by rule (iii) (only 0.5 over slice 0's solid). So the virtual
//     slab below slice 0 caps slice 0 with the triangulation of {outer,
//     H0}, while slab (0, 1) builds its solid call over {outer} alone, and
//     the tube of H1 closes with a ridge whose edge, an edge of that other
//     triangulation, lies in plane 0 across the cap: measured on 6e6187a
//     (before settle_plane) 50 self-intersecting pairs. The crossing
//     triangles of both slabs, as built, are the report's contact_pairs;
//     the result is a valid solid, the same for 1, 2 and 3 threads;
//   * two hole tubes closing onto one edge from both sides: slice 1 has a
//     large hole B (tiled by rule (ii) from both sides), slices 0 and 2 a
//     small hole A at the same place half over B's edge, processed along
//     its parent by rule (iii) in both slabs. Both slabs split slice 1
//     into {outer}, {B}; both tubes of A close with a ridge on the same
//     edge of the outer contour's triangulation, so that edge has four
//     lateral faces (two voids touching along it), which the pinch repair
//     cannot split and uniting the touching calls cannot change (they are
//     one call on each side already). On 7271c0a: one non-manifold edge;
//     now every call at the plane is united (direct BG there): a valid
//     solid, the same for 1, 2 and 3 threads;
//   * a five-slice stack (found by a random search over squares with
//     holes) where plane 1 has two such tubes on one edge, whose first
//     ends on the outer contour: the pinch repair there gives both ends
//     new copies and moves all four faces to them, which the contact test
//     counted as split (it looked for faces left on the original ids);
//     and settling plane 1 rebuilds slab 1 so that it then touches the
//     virtual slab 0 in plane 0, settled before. On 7271c0a: 2
//     non-manifold edges; with the copies counted but plane 0 not settled
//     again (kResettleDepth 0): 1; now a valid solid;
//   * a stack without any contact keeps every call as the mapping made it;
//   * both contact stacks at huge and tiny coordinates: scaled by 2^60 and
//     2^-60 (exact in binary floating point, and every predicate is
//     scale-invariant) the triangles are the same as unscaled and the
//     points the scaled ones; moved by 1e9 (the coordinates keep about 7
//     digits of the unit square) valid solids, the same bytes at 1, 2 and
//     3 threads.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "cmbg/brep.hpp"
#include "cmbg/reconstruct.hpp"
#include "test_brep_factories.hpp"

using namespace cmbg;

namespace {

/// An axis-aligned square of half-size h about (cx, cy); clockwise for a hole.
Contour square(double cx, double cy, double h, bool hole) {
    Contour c;
    if (hole) c.points = {{cx - h, cy - h}, {cx - h, cy + h}, {cx + h, cy + h}, {cx + h, cy - h}};
    else c.points = {{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}};
    return c;
}

/// The hand-made stack of the file comment: three slices of the unit
/// square (half-size 1), slice 0 with hole H0 (half-size 0.2 about (0.1,
/// 0.1)), slice 1 with hole H1 (half-size 0.08 about (0.3, 0.1); overlap
/// with H0 0.0128 = 0.5 of H1, 0.08 of H0), slice 2 without holes.
Stack contact_stack() {
    Stack st;
    for (int s = 0; s < 3; ++s) {
        Slice sl;
        sl.z = 0.3 * s;
        sl.contours.push_back(square(0.0, 0.0, 1.0, false));
        if (s == 0) sl.contours.push_back(square(0.1, 0.1, 0.2, true));
        if (s == 1) sl.contours.push_back(square(0.3, 0.1, 0.08, true));
        st.slices.push_back(std::move(sl));
    }
    return st;
}

/// The stack of the second case of the file comment: the unit square
/// (half-size 1) on three slices, slices 0 and 2 with hole A (half-size
/// 0.05 about (0.3, 0.1)), slice 1 with hole B (half-size 0.2 about (0.1,
/// 0.1)); A lies half over B (overlap 0.005 = 0.5 of A, 0.03 of B).
Stack touching_tubes_stack() {
    Stack st;
    for (int s = 0; s < 3; ++s) {
        Slice sl;
        sl.z = 0.3 * s;
        sl.contours.push_back(square(0.0, 0.0, 1.0, false));
        if (s == 1) sl.contours.push_back(square(0.1, 0.1, 0.2, true));
        else sl.contours.push_back(square(0.3, 0.1, 0.05, true));
        st.slices.push_back(std::move(sl));
    }
    return st;
}

/// The stack of the third case of the file comment: five slices of the
/// unit square (half-size 1) with holes of half-sizes 0.04 .. 0.2.
Stack cascade_stack() {
    struct Hole {
        double cx, cy, h;
    };
    const std::vector<std::vector<Hole>> holes = {
        {{-0.45, -0.5, 0.05}, {0.5, -0.35, 0.15}},
        {{0.3, 0.1, 0.05}, {-0.65, -0.5, 0.2}, {0.5, -0.55, 0.04}},
        {{0.1, 0.1, 0.2}, {-0.45, -0.5, 0.05}, {0.5, -0.35, 0.15}},
        {{0.3, 0.1, 0.05}, {-0.45, -0.5, 0.05}, {0.5, -0.35, 0.15}},
        {{0.1, 0.1, 0.2}, {-0.45, -0.5, 0.05}, {0.5, -0.35, 0.15}}};
    Stack st;
    for (std::size_t s = 0; s < holes.size(); ++s) {
        Slice sl;
        sl.z = 0.3 * static_cast<double>(s);
        sl.contours.push_back(square(0.0, 0.0, 1.0, false));
        for (const Hole& h : holes[s]) sl.contours.push_back(square(h.cx, h.cy, h.h, true));
        st.slices.push_back(std::move(sl));
    }
    return st;
}

using testmesh::same_mesh;

/// The stack with every point mapped by (x, y) -> (s x + d, s y + d) and
/// every z by z -> s z + d.
Stack transformed(Stack st, double s, double d) {
    for (Slice& sl : st.slices) {
        sl.z = s * sl.z + d;
        for (Contour& c : sl.contours)
            for (Point2& p : c.points) p = {s * p.x + d, s * p.y + d};
    }
    return st;
}

/// Reconstructs `st` at 1, 2 and 3 threads, runs `check` on each run's
/// report, and checks that every run wrote the first run's mesh bytes.
void same_at_thread_counts(const Stack& st,
                           const std::function<void(const ReconstructReport&)>& check) {
    std::vector<TriangleMesh> meshes;
    for (unsigned t : {1u, 2u, 3u}) {
        CAPTURE(t);
        ReconstructOptions o;
        o.threads = t;
        const Result<Reconstruction> r = reconstruct(st, o);
        REQUIRE_MESSAGE(r.ok(), r.error.to_string());
        check(r.value.report);
        meshes.push_back(r.value.mesh);
    }
    for (std::size_t k = 1; k < meshes.size(); ++k) CHECK(same_mesh(meshes[k], meshes[0]));
}

/// The screening rule of the hole group of one slab (the only one with
/// `lower_side` contours only or upper ones only).
ScreenRule hole_rule(const SlabReport& slab, bool lower_side) {
    const SlabMapping& m = slab.mapping;
    for (std::size_t g = 0; g < m.groups.size(); ++g)
        if (m.groups[g].holes && m.groups[g].lower.empty() != lower_side) return m.screening[g].rule;
    return ScreenRule::Solid;
}

}  // namespace

TEST_SUITE("reconstruct") {

TEST_CASE("planes: a ridge of one slab across the other slab's cap is settled into a valid solid") {
    ReconstructOptions o;
    o.threads = 1;
    const Result<Reconstruction> r = reconstruct(contact_stack(), o);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    const ReconstructReport& rep = r.value.report;
    REQUIRE(rep.slabs.size() == 4);
    // The mapping as designed: H0 tiled by (ii), H1 along its parent by (iii).
    CHECK(hole_rule(rep.slabs[1], true) == ScreenRule::TileHole);
    CHECK(hole_rule(rep.slabs[1], false) == ScreenRule::OneHandle);
    // As built, the two slabs at plane 0 crossed; nothing crossed inside a slab.
    CHECK(rep.slabs[0].contact_pairs > 0);
    for (const SlabReport& s : rep.slabs) CHECK(s.crossing_pairs == 0);
    for (std::size_t k = 1; k < rep.slabs.size(); ++k) CHECK(rep.slabs[k].contact_pairs == 0);
    // Settled: slab (0, 1) holds the outer contour and H0 of slice 0 in one call.
    REQUIRE(rep.slabs[1].merges.size() == 1);
    CHECK(rep.slabs[1].merges[0].lower == std::vector<std::uint32_t>{0, 1});
    CHECK(rep.mesh.is_valid_solid());
    CHECK(rep.mesh.self_intersections.intersecting_pairs == 0);
    CHECK(rep.mesh.nonmanifold_edges == 0);
    // The JSON report carries the plane's contact count with slab 0.
    const std::string json = to_json(rep);
    const std::string first = "\"contact_pairs\":" + std::to_string(rep.slabs[0].contact_pairs) +
                              ",\"contact_edges\":" + std::to_string(rep.slabs[0].contact_edges);
    const std::size_t at = json.find("\"contact_pairs\":");
    REQUIRE(at != std::string::npos);
    CHECK(json.compare(at, first.size(), first) == 0);
}

TEST_CASE("planes: the settled contact gives the same bytes for 1, 2 and 3 threads") {
    same_at_thread_counts(contact_stack(), [](const ReconstructReport& rep) {
        CHECK(rep.slabs[0].contact_pairs > 0);
        CHECK(rep.mesh.is_valid_solid());
    });
}

TEST_CASE("planes: two hole tubes closing onto one edge from both sides are settled") {
    same_at_thread_counts(touching_tubes_stack(), [](const ReconstructReport& rep) {
        REQUIRE(rep.slabs.size() == 4);
        // The mapping as designed: A along its parent by (iii) in both
        // slabs, B tiled by (ii) from both sides.
        CHECK(hole_rule(rep.slabs[1], true) == ScreenRule::OneHandle);
        CHECK(hole_rule(rep.slabs[1], false) == ScreenRule::TileHole);
        CHECK(hole_rule(rep.slabs[2], true) == ScreenRule::TileHole);
        CHECK(hole_rule(rep.slabs[2], false) == ScreenRule::OneHandle);
        // As built, the slabs at plane 1 split slice 1 alike, so nothing
        // crossed; they shared an edge the pinch repair cannot split.
        CHECK(rep.slabs[1].contact_pairs == 0);
        CHECK(rep.slabs[1].contact_edges == 1);
        // Settled: both slabs hold slice 1's outer contour and B in one call.
        REQUIRE(rep.slabs[1].merges.size() == 1);
        CHECK(rep.slabs[1].merges[0].upper == std::vector<std::uint32_t>{0, 1});
        REQUIRE(rep.slabs[2].merges.size() == 1);
        CHECK(rep.slabs[2].merges[0].lower == std::vector<std::uint32_t>{0, 1});
        CHECK(rep.mesh.nonmanifold_edges == 0);
        CHECK(rep.mesh.self_intersections.intersecting_pairs == 0);
        CHECK(rep.mesh.is_valid_solid());
    });
}

TEST_CASE("planes: an edge split onto copies is a contact, and a plane changed by a rebuild above is settled again") {
    same_at_thread_counts(cascade_stack(), [](const ReconstructReport& rep) {
        REQUIRE(rep.slabs.size() == 6);
        // Plane 1 as built: the two tubes on one edge, found.
        CHECK(rep.slabs[1].contact_edges == 1);
        // Plane 0 as built had no contact; slab 1 was rebuilt for plane 1,
        // and its calls at slice 0 were united when plane 0 was settled again.
        CHECK(rep.slabs[0].contact_pairs == 0);
        CHECK(rep.slabs[0].contact_edges == 0);
        REQUIRE(rep.slabs[1].merges.size() == 1);
        CHECK(rep.slabs[1].merges[0].lower == std::vector<std::uint32_t>{0, 1, 2});
        CHECK(rep.mesh.nonmanifold_edges == 0);
        CHECK(rep.mesh.self_intersections.intersecting_pairs == 0);
        CHECK(rep.mesh.is_valid_solid());
    });
}

TEST_CASE("planes: without a contact every call stays as the mapping made it") {
    // The same square with one hole through all three slices: one hole
    // group per slab, (iv) direct; the two slabs at each plane see the
    // same subsets.
    Stack st;
    for (int s = 0; s < 3; ++s) {
        Slice sl;
        sl.z = 0.3 * s;
        sl.contours.push_back(square(0.0, 0.0, 1.0, false));
        sl.contours.push_back(square(0.1, 0.1, 0.2, true));
        st.slices.push_back(std::move(sl));
    }
    ReconstructOptions o;
    o.threads = 2;
    const Result<Reconstruction> r = reconstruct(st, o);
    REQUIRE(r.ok());
    for (const SlabReport& s : r.value.report.slabs) {
        CHECK(s.contact_pairs == 0);
        CHECK(s.merges.empty());
    }
    CHECK(r.value.report.mesh.is_valid_solid());
    REQUIRE(r.value.report.mesh.components.size() == 1);
    CHECK(r.value.report.mesh.components[0].genus == 1);
}

TEST_CASE("planes: the contact stacks at 2^60 and 2^-60 give the same triangles") {
    const std::function<Stack()> stacks[] = {contact_stack, touching_tubes_stack};
    for (const auto& make : stacks) {
        ReconstructOptions o;
        o.threads = 2;
        const Result<Reconstruction> ref = reconstruct(make(), o);
        REQUIRE(ref.ok());
        REQUIRE(ref.value.report.mesh.is_valid_solid());
        for (const int e : {60, -60}) {
            CAPTURE(e);
            const double s = std::ldexp(1.0, e);
            const Result<Reconstruction> r = reconstruct(transformed(make(), s, 0.0), o);
            REQUIRE_MESSAGE(r.ok(), r.error.to_string());
            CHECK(r.value.report.mesh.is_valid_solid());
            CHECK(r.value.mesh.triangles == ref.value.mesh.triangles);
            REQUIRE(r.value.mesh.vertices.size() == ref.value.mesh.vertices.size());
            bool scaled = true;
            for (std::size_t v = 0; v < r.value.mesh.vertices.size(); ++v) {
                const Point3 a = r.value.mesh.vertices[v], b = ref.value.mesh.vertices[v];
                scaled = scaled && a.x == s * b.x && a.y == s * b.y && a.z == s * b.z;
            }
            CHECK(scaled);
            // The plane settling did the same there.
            for (std::size_t k = 0; k < r.value.report.slabs.size(); ++k) {
                CHECK(r.value.report.slabs[k].contact_pairs == ref.value.report.slabs[k].contact_pairs);
                CHECK(r.value.report.slabs[k].contact_edges == ref.value.report.slabs[k].contact_edges);
                CHECK(r.value.report.slabs[k].merges.size() == ref.value.report.slabs[k].merges.size());
            }
        }
    }
}

TEST_CASE("planes: the contact stacks moved by 1e9 are valid solids, the same for 1, 2, 3 threads") {
    constexpr double kOffset = 1e9;
    const std::function<Stack()> stacks[] = {contact_stack, touching_tubes_stack};
    // Measured: both are valid solids there, settled as unmoved (the
    // tubes stack's stuck edge is found and the plane united).
    for (const auto& make : stacks)
        same_at_thread_counts(transformed(make(), 1.0, kOffset),
                              [](const ReconstructReport& rep) { CHECK(rep.mesh.is_valid_solid()); });
}

}  // TEST_SUITE
