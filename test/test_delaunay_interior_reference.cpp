// add_interior_points (src/delaunay_interior.cpp) against its first version
// (test/oracle/delaunay_interior_reference.cpp): the walk from the point
// taken last, the per-halfedge subsegment flags and the box-filtered
// diametral test must take exactly the same points (bit for bit, in the
// same order, under the same owners) on slices with many exact ties
// (regular polygons, whose slivers share one circumcircle; lattice
// rectangles) and on generic ones, and the incremental triangulation must
// be the rebuild's.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cstring>

#include "cmbg/delaunay.hpp"
#include "cmbg/forest.hpp"
#include "oracle/delaunay_interior_reference.hpp"
#include "test_rng.hpp"
#include "test_shapes.hpp"
#include "test_triangle_set.hpp"

using namespace cmbg;

namespace {

using testtri::triangle_set;

bool same_bits(const std::vector<Point2>& a, const std::vector<Point2>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Point2)) == 0);
}

/// A rectangle [x0, x1] x [y0, y1] with n points per side (lattice: many
/// collinear and cocircular quadruples).
Contour lattice_rectangle(double x0, double y0, double x1, double y1, int n) {
    Contour c;
    for (int k = 0; k < n; ++k) c.points.push_back({x0 + (x1 - x0) * k / n, y0});
    for (int k = 0; k < n; ++k) c.points.push_back({x1, y0 + (y1 - y0) * k / n});
    for (int k = 0; k < n; ++k) c.points.push_back({x1 - (x1 - x0) * k / n, y1});
    for (int k = 0; k < n; ++k) c.points.push_back({x0, y1 - (y1 - y0) * k / n});
    return c;
}

/// Compares the library's interior points of s with the oracle's; returns
/// how many points the library took.
std::size_t compare_with_reference(Slice s) {
    std::vector<Repair> repairs;
    const Forest f = build_forest(s);
    (void)normalize_orientation(s, f, 0, repairs);
    ConformOptions with;
    with.interior_points = true;
    const Result<ConformingSlice> fast = subdivide_slice(s, 0, with);
    Result<ConformingSlice> ref = subdivide_slice(s, 0, {});
    REQUIRE(fast.ok());
    REQUIRE(ref.ok());
    detail::add_interior_points_reference(s, ref.value);
    const SubdividedSlice& a = fast.value.sub;
    const SubdividedSlice& b = ref.value.sub;
    CHECK(a.ring_point_count == b.ring_point_count);
    CHECK(same_bits(a.points, b.points));
    CHECK(a.contour_of == b.contour_of);
    CHECK(a.next == b.next);
    CHECK(a.interior_offsets == b.interior_offsets);
    CHECK(a.interior_vertices == b.interior_vertices);
    CHECK(fast.value.stats.interior_points == ref.value.stats.interior_points);
    CHECK(check(a.points, fast.value.dt) == "");
    CHECK(check_conforming(a, fast.value.dt) == "");
    CHECK(triangle_set(fast.value.dt) == triangle_set(ref.value.dt));
    return a.interior_count();
}

}  // namespace

TEST_SUITE("delaunay") {

TEST_CASE("interior points: the same points as the first selection, regular polygons and lattices") {
    std::size_t taken = 0;
    for (const int n : {3, 4, 6, 8, 12, 17, 32, 64, 100, 257}) {
        Slice s;
        s.contours.push_back(shapes::circle(0, 0, 1.0, n));
        taken += compare_with_reference(s);
    }
    {
        // Nested and side by side regular polygons: regions with holes, several owners.
        Slice s;
        s.contours.push_back(shapes::circle(0, 0, 3.0, 40));
        s.contours.push_back(shapes::circle(0, 0, 2.0, 40, 0.05));
        s.contours.push_back(shapes::circle(0, 0, 1.0, 24, 0.1));
        s.contours.push_back(shapes::circle(8, 0, 1.0, 24));
        s.contours.push_back(shapes::circle(11, 0, 1.0, 24));
        taken += compare_with_reference(s);
    }
    for (const int n : {2, 5, 16, 40}) {
        Slice s;
        s.contours.push_back(lattice_rectangle(0, 0, 4, 1, n));
        s.contours.push_back(lattice_rectangle(5, -2, 6, 2, n));
        taken += compare_with_reference(s);
    }
    CHECK(taken > 100);  // the comparisons are about points actually taken
}

TEST_CASE("interior points: the same points as the first selection, wobbly and random slices") {
    std::size_t taken = 0;
    for (unsigned seed = 1; seed <= 6; ++seed) {
        Slice s;
        s.contours.push_back(shapes::wobbly_circle(0, 0, 2.0, 150 + 20 * static_cast<int>(seed), 0.08, seed));
        s.contours.push_back(shapes::wobbly_circle(0.1, 0, 1.0, 60, 0.2, seed + 10));
        for (int k = 0; k < 4; ++k)
            s.contours.push_back(shapes::wobbly_circle(5.0 + 2.5 * k, 0, 1.0, 40 + 10 * k, 0.15, seed + 20 + k));
        taken += compare_with_reference(s);
    }
    // Star-shaped polygons with random radii: long thin wedges, big empty circles.
    testrng::SplitMix64 rng(77);
    for (int round = 0; round < 20; ++round) {
        Slice s;
        Contour c;
        const int n = 8 + static_cast<int>(rng.below(120));
        for (int k = 0; k < n; ++k) {
            const double t = 2 * shapes::kPi * k / n;
            const double r = rng.uniform(0.3, 1.0);
            c.points.push_back({r * std::cos(t), r * std::sin(t)});
        }
        s.contours.push_back(c);
        taken += compare_with_reference(s);
    }
    // Every slice of the shape stacks of the pipeline tests.
    for (const Stack& st : {shapes::sphere(2.0, 6, 48), shapes::torus(3.0, 1.0, 6, 40), shapes::plate_with_holes(3, 4, 32),
                            shapes::y_branch(6, 40), shapes::nested_shells(4, 36)})
        for (const Slice& s : st.slices) taken += compare_with_reference(s);
    CHECK(taken > 1000);
}

}  // TEST_SUITE
