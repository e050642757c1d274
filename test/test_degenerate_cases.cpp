// test_degenerate_cases.cpp — degenerate inputs found untested in the session-2
// review: the clipper's last construction fallback, a closed flat part
// touching a solid at a vertex (the touching repair at huge and tiny
// coordinates is in test_repair.cpp, DICOM repeated points in
// test_dicom_roi.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "cmbg/brep.hpp"
#include "cmbg/clip.hpp"
#include "cmbg/predicates.hpp"
#include "test_clip_util.hpp"

using namespace cmbg;

namespace {

PolygonWithHoles ccw_polygon(Ring r) {
    if (ring_orientation(r) == Sign::Negative) r = cliptest::reversed(r);
    PolygonWithHoles p;
    p.outer = std::move(r);
    return p;
}

}  // namespace

TEST_SUITE("degenerate") {

TEST_CASE("clip: proper crossings whose rounded determinants fail along both edges") {
    // Each row: edges p0 p1 and q0 q1 on one line y = a x + b up to a few
    // ulps, found by a search (random a, b; y moved by up to 4 ulps) for
    // pairs that cross properly by the exact predicates while the rounded
    // determinants of both edges' ends against the other line lose their
    // opposite signs: the crossing cannot be constructed along either edge,
    // and the clipper places it at the centre of the two edges' common box
    // (clip_crossings.cpp, crossing_point). The regions: the triangle above
    // edge p and the one below edge q, whose overlap is the sliver between
    // the two lines on one side of the crossing.
    const double rows[][8] = {
        {0.060804287844456295, 0.43992548188612662, 0.82588117821109353, 0.90496203472942227,
         0.13975734748412019, 0.48791550635760883, 0.91135720292321187, 0.9569169119232992},
        {0.008546012498305014, 0.43684239967536981, 0.95892167022902164, 0.73881405785983889,
         0.20887700924795496, 0.50049542233241684, 0.85911711081700215, 0.70710223101025294},
        {0.14383189921011957, 0.13514172868463573, 0.75326238160703574, 0.41394209428895001,
         0.046578727040293554, 0.090650649323975221, 0.84229568529644017, 0.45467277372910181},
        {0.045119154958930541, 0.57015880295555521, 0.80599670047031879, 0.69422335636527299,
         0.28346422134694615, 0.60902205288753275, 0.70859002435716023, 0.67834075364898194},
        {0.27530730826889643, 0.29815479751425444, 0.77367258051635712, 0.62153279283318785,
         0.10925074035355582, 0.19040443240586624, 0.74522539492020023, 0.60307405511042167},
    };
    for (const auto& r : rows) {
        const Point2 p0{r[0], r[1]}, p1{r[2], r[3]}, q0{r[4], r[5]}, q1{r[6], r[7]};
        CAPTURE(p0.x);
        REQUIRE(orient2d(q0, q1, p0) == negate(orient2d(q0, q1, p1)));
        REQUIRE(orient2d(p0, p1, q0) == negate(orient2d(p0, p1, q1)));
        REQUIRE(orient2d(q0, q1, p0) != Sign::Zero);
        REQUIRE(orient2d(p0, p1, q0) != Sign::Zero);
        const PolygonWithHoles above = ccw_polygon({p0, p1, {0.5, 2.0}});
        const PolygonWithHoles below = ccw_polygon({q0, q1, {0.5, -1.0}});
        const Region a{above}, b{below};
        const Region both = intersect(a, b), either = unite(a, b);
        CHECK(cliptest::validate_result(both) == "");
        CHECK(cliptest::validate_result(either) == "");
        CHECK(check_clip_result(both) == "");
        CHECK(check_clip_result(either) == "");
        const double o = overlap_area(a, b);
        REQUIRE(std::isfinite(o));
        CHECK(o >= 0.0);
        // The sliver's true area is below 1e-15 (the lines are ulps apart over
        // a unit length); rounding of its corners may add a little, not more
        // than the common box's area times a few ulps.
        CHECK(o <= 1e-14);
        CHECK(std::fabs(o - area(both)) <= 1e-15);
        // Inclusion-exclusion: nothing was lost or counted twice.
        CHECK(area(either) + o == doctest::Approx(area(a) + area(b)).epsilon(1e-12));
    }
}

TEST_CASE("check: a closed flat double sheet touching a solid at a vertex is reported, not valid") {
    // The pipeline removes closed flat parts (remove_flat_parts in
    // reconstruct.cpp) only when they touch nothing: one that shares a
    // vertex with a solid part stays, and the check must then say the result
    // is no valid solid. The solid: the unit cube from z = 0 to 1. The sheet:
    // the square [1, 2] x [1, 2] in the plane z = 1, triangulated along one
    // diagonal facing up and along the other facing down (two caps of one
    // region from both sides that cap cancellation cannot pair), sharing
    // the cube's corner (1, 1, 1).
    TriangleMesh m;
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 2; ++x) m.vertices.push_back({double(x), double(y), double(z)});
    auto v = [](int x, int y, int z) { return static_cast<std::uint32_t>(x + 2 * y + 4 * z); };
    const std::uint32_t quads[6][4] = {{v(0, 0, 0), v(0, 1, 0), v(1, 1, 0), v(1, 0, 0)},   // bottom, -z
                                       {v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1)},   // top, +z
                                       {v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1)},   // y = 0
                                       {v(0, 1, 0), v(0, 1, 1), v(1, 1, 1), v(1, 1, 0)},   // y = 1
                                       {v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0)},   // x = 0
                                       {v(1, 0, 0), v(1, 1, 0), v(1, 1, 1), v(1, 0, 1)}};  // x = 1
    for (const auto& q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    const MeshReport cube = check(m);
    REQUIRE(cube.is_valid_solid());
    REQUIRE(cube.volume == doctest::Approx(1.0));
    const std::uint32_t c = v(1, 1, 1);
    const std::uint32_t a = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back({2, 1, 1});
    m.vertices.push_back({2, 2, 1});
    m.vertices.push_back({1, 2, 1});
    const std::uint32_t b = a + 1, d = a + 2;
    m.triangles.push_back({c, a, b});  // up, diagonal c-b
    m.triangles.push_back({c, b, d});
    m.triangles.push_back({c, d, a});  // down, diagonal a-d
    m.triangles.push_back({a, d, b});
    const MeshReport r = check(m);
    CHECK_FALSE(r.is_valid_solid());
    REQUIRE(r.self_intersections.computed);
    CHECK(r.self_intersections.intersecting_pairs > 0);  // the two sheets overlap in their plane
    CHECK(r.pinched_vertices == 1);                       // the cube and the sheet meet at one corner
}

}  // TEST_SUITE
