// Tests of the interior points of a conforming slice (delaunay_interior.cpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "cmbg/delaunay.hpp"
#include "cmbg/forest.hpp"
#include "test_shapes.hpp"
#include "test_triangle_set.hpp"

using namespace cmbg;

namespace {

ConformingSlice conform_with_interior(const Slice& s) {
    ConformOptions o;
    o.interior_points = true;
    Result<ConformingSlice> r = subdivide_slice(s, 0, o);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    return std::move(r.value);
}

/// The region of contour c alone: its polygon with holes.
PolygonWithHoles region_of(const Slice& s, std::uint32_t c) {
    const Forest f = build_forest(s);
    return polygon_with_holes(s, f, c);
}

using testtri::triangle_set;

}  // namespace

TEST_SUITE("delaunay") {

TEST_CASE("interior points: the incremental triangulation is the one a rebuild gives") {
    // add_interior_points inserts its points into the ring triangulation;
    // the result must be the Delaunay triangulation of all the points, the
    // same triangles as triangulate() from scratch (and a valid one).
    std::vector<Slice> slices(4);
    slices[0].contours.push_back(shapes::circle(0, 0, 1.0, 32));
    slices[1].contours.push_back(shapes::wobbly_circle(0, 0, 2.0, 200, 0.05, 7));
    slices[1].contours.push_back(shapes::circle(0.2, 0.1, 0.8, 60, 0.3));
    slices[2].contours.push_back(shapes::circle(0, 0, 3.0, 40));
    slices[2].contours.push_back(shapes::circle(0, 0, 2.0, 40, 0.05));
    slices[2].contours.push_back(shapes::circle(0, 0, 1.0, 24, 0.1));
    for (int k = 0; k < 5; ++k) slices[3].contours.push_back(shapes::wobbly_circle(3.0 * k, 0, 1.0, 90, 0.1, 11 + k));
    for (Slice& s : slices) {
        std::vector<Repair> repairs;
        const Forest f = build_forest(s);
        (void)normalize_orientation(s, f, 0, repairs);
        const ConformingSlice cs = conform_with_interior(s);
        REQUIRE(cs.sub.interior_count() > 0);
        CHECK(check(cs.sub.points, cs.dt) == "");
        CHECK(check_conforming(cs.sub, cs.dt) == "");
        const Triangulation rebuilt = triangulate(cs.sub.points);
        CHECK(rebuilt.duplicates.empty());
        CHECK(triangle_set(cs.dt) == triangle_set(rebuilt));
        CHECK(cs.dt.hull.size() == rebuilt.hull.size());
    }
}

TEST_CASE("interior points: a regular polygon gets points inside, the rings stay conforming") {
    Slice s;
    s.contours.push_back(shapes::circle(0, 0, 1.0, 32));
    const ConformingSlice cs = conform_with_interior(s);
    CHECK(cs.sub.interior_count() >= 1);
    CHECK(cs.sub.interior_count() <= cs.sub.ring_point_count / 4);
    CHECK(cs.stats.interior_points == cs.sub.interior_count());
    CHECK(check_conforming(cs.sub, cs.dt) == "");
    CHECK(check(cs.sub.points, cs.dt) == "");
    const PolygonWithHoles region = region_of(s, 0);
    for (VertexIndex v = cs.sub.ring_point_count; v < cs.sub.points.size(); ++v) {
        CHECK(cs.sub.next[v] == kNone);
        CHECK(cs.sub.contour_of[v] == 0);
        CHECK(locate(region, cs.sub.points[v]) == Location2::Inside);
    }
    // Without the option nothing is added.
    const Result<ConformingSlice> plain = subdivide_slice(s, 0, {});
    REQUIRE(plain.ok());
    CHECK(plain.value.sub.interior_count() == 0);
}

TEST_CASE("interior points: owners follow the nesting, subsets keep them and their subsegments") {
    // A ring (outer circle, hole) and an island in the hole: points in the
    // annulus belong to the outer contour, points in the island to the island.
    Slice s;
    s.contours.push_back(shapes::circle(0, 0, 3.0, 40));
    s.contours.push_back(shapes::circle(0, 0, 2.0, 40, 0.05));
    s.contours.push_back(shapes::circle(0, 0, 1.0, 24, 0.1));
    std::vector<Repair> repairs;
    const Forest f = build_forest(s);
    (void)normalize_orientation(s, f, 0, repairs);
    const ConformingSlice cs = conform_with_interior(s);
    REQUIRE(cs.sub.interior_count() > 0);
    CHECK(check_conforming(cs.sub, cs.dt) == "");
    for (VertexIndex v = cs.sub.ring_point_count; v < cs.sub.points.size(); ++v) {
        const std::uint32_t c = cs.sub.contour_of[v];
        CAPTURE(c);
        CHECK(locate(polygon_with_holes(s, f, c), cs.sub.points[v]) == Location2::Inside);
    }
    // The CSR lists every interior point once, under its owner.
    std::size_t listed = 0;
    for (std::uint32_t c = 0; c < 3; ++c)
        for (std::uint32_t k = cs.sub.interior_offsets[c]; k < cs.sub.interior_offsets[c + 1]; ++k) {
            CHECK(cs.sub.contour_of[cs.sub.interior_vertices[k]] == c);
            ++listed;
        }
    CHECK(listed == cs.sub.interior_count());
    for (const std::vector<std::uint32_t>& group : {std::vector<std::uint32_t>{0, 1}, {2}, {1, 2}}) {
        const Triangulation dt = triangulate_subset(cs.sub, group);
        CHECK(check_conforming(cs.sub, dt, group) == "");
    }
}

}  // TEST_SUITE
