// test_clip.cpp — the clipper on hand-made inputs whose answers are known
// by construction: every degeneracy of issue 3 has its own named case.
// Areas are small dyadic numbers, so they are compared exactly.
#include <doctest/doctest.h>

#include "cmbg/clip.hpp"
#include "test_clip_util.hpp"

using namespace cmbg;
using cliptest::rect;
using cliptest::reversed;
using cliptest::validate_result;

namespace {

PolygonWithHoles poly(Ring outer, std::vector<Ring> holes = {}) {
    return PolygonWithHoles{std::move(outer), std::move(holes)};
}

std::size_t hole_count(const Region& r) {
    std::size_t n = 0;
    for (const PolygonWithHoles& p : r) n += p.holes.size();
    return n;
}

/// Runs all four entry points on (a, b) and checks what holds for every
/// input: valid results, overlap_area == area(intersect), symmetry,
/// inclusion–exclusion, difference = a - (a ∩ b). Returns the intersection.
Region all_ops(const PolygonWithHoles& a, const PolygonWithHoles& b) {
    const Region ra{a}, rb{b};
    const Region ab = intersect(a, b), ba = intersect(b, a);
    const Region u = unite(ra, rb), d = subtract(ra, rb);
    CHECK(validate_result(ab) == "");
    CHECK(validate_result(ba) == "");
    CHECK(validate_result(u) == "");
    CHECK(validate_result(d) == "");
    const double i = area(ab);
    CHECK(overlap_area(a, b) == doctest::Approx(i).epsilon(1e-12));
    CHECK(area(ba) == doctest::Approx(i).epsilon(1e-12));
    CHECK(area(u) + i == doctest::Approx(area(a) + area(b)).epsilon(1e-12));
    CHECK(area(d) == doctest::Approx(area(a) - i).epsilon(1e-12));
    return ab;
}

}  // namespace

TEST_SUITE("clip") {

TEST_CASE("clip: two overlapping squares") {
    const Region r = all_ops(poly(rect(0, 0, 2, 2)), poly(rect(1, 1, 3, 3)));
    REQUIRE(r.size() == 1);
    CHECK(area(r) == 1.0);
    CHECK(r[0].outer.size() == 4);
    CHECK(area(unite({poly(rect(0, 0, 2, 2))}, {poly(rect(1, 1, 3, 3))})) == 7.0);
}

TEST_CASE("clip: disjoint boxes give empty intersection, union keeps both") {
    const PolygonWithHoles a = poly(rect(0, 0, 1, 1)), b = poly(rect(5, 5, 6, 6));
    CHECK(intersect(a, b).empty());
    CHECK(overlap_area(a, b) == 0.0);
    CHECK(unite({a}, {b}).size() == 2);
    CHECK(area(subtract({a}, {b})) == 1.0);
}

TEST_CASE("clip: shared vertices") {
    SUBCASE("all vertices of a triangle are vertices of the square") {
        const Region r = all_ops(poly(rect(0, 0, 2, 2)), poly({{0, 0}, {2, 0}, {0, 2}}));
        REQUIRE(r.size() == 1);
        CHECK(area(r) == 2.0);
    }
    SUBCASE("one shared corner, edges crossing the square") {
        // Wedge between slopes 1/4 and 4 from the corner: square minus two
        // triangles of area 1/2.
        const Region r = all_ops(poly(rect(0, 0, 2, 2)), poly({{0, 0}, {4, 1}, {1, 4}}));
        REQUIRE(r.size() == 1);
        CHECK(area(r) == 3.0);
        CHECK(r[0].outer.size() == 4);
    }
    SUBCASE("a diamond whose vertices are the square's edge midpoints") {
        const Region r = all_ops(poly(rect(0, 0, 2, 2)), poly({{1, 0}, {2, 1}, {1, 2}, {0, 1}}));
        CHECK(area(r) == 2.0);
    }
}

TEST_CASE("clip: a vertex on the other's edge") {
    SUBCASE("apex on the bottom edge, triangle leaving through the top") {
        const Region r = all_ops(poly(rect(0, 0, 4, 2)), poly({{2, 0}, {4, 4}, {0, 4}}));
        REQUIRE(r.size() == 1);
        CHECK(area(r) == 2.0);  // triangle (2,0) (3,2) (1,2)
    }
    SUBCASE("the square's corner on the triangle's edge") {
        const Region r = all_ops(poly(rect(0, 0, 2, 2)), poly({{-2, 0}, {2, -4}, {2, 4}}));
        // The triangle's upper edge runs from (2,4) to (-2,0) through the
        // corner (0,2); its right edge contains the square's right edge.
        CHECK(area(r) == 4.0);
    }
}

TEST_CASE("clip: collinear overlapping edges") {
    SUBCASE("partial: two edges overlap on part of their length") {
        const Region r = all_ops(poly(rect(0, 0, 2, 2)), poly(rect(1, 0, 3, 2)));
        REQUIRE(r.size() == 1);
        CHECK(area(r) == 2.0);
    }
    SUBCASE("full: one edge entirely on the other's") {
        const Region r = all_ops(poly(rect(0, 0, 4, 2)), poly(rect(1, 0, 3, 1)));
        REQUIRE(r.size() == 1);
        CHECK(area(r) == 2.0);
    }
    SUBCASE("equal edges, same direction") {
        const Region r = all_ops(poly(rect(0, 0, 2, 2)), poly(rect(0, 0, 2, 1)));
        CHECK(area(r) == 2.0);
    }
    SUBCASE("several in a row: comb teeth on one edge") {
        const Ring comb{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 0}, {3, 0}, {3, 1},
                        {4, 1}, {4, 0}, {5, 0}, {5, 3}, {0, 3}};
        const Region r = all_ops(poly(rect(0, 0, 5, 2)), poly(comb));
        REQUIRE(r.size() == 1);
        CHECK(area(r) == 8.0);
    }
    SUBCASE("several in a row: collinear vertices along a shared edge") {
        const Ring b{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {0, 1}};
        const Region r = all_ops(poly(rect(0, 0, 3, 2)), poly(b));
        CHECK(area(r) == 3.0);
    }
    SUBCASE("opposite directions: squares sharing an edge from outside") {
        const Region r = all_ops(poly(rect(0, 0, 2, 2)), poly(rect(2, 0, 4, 2)));
        CHECK(r.empty());
        const Region u = unite({poly(rect(0, 0, 2, 2))}, {poly(rect(2, 0, 4, 2))});
        REQUIRE(u.size() == 1);
        CHECK(u[0].holes.empty());
        CHECK(area(u) == 8.0);
    }
}

TEST_CASE("clip: touching at one point from outside") {
    SUBCASE("corner to corner") {
        const Region r = all_ops(poly(rect(0, 0, 2, 2)), poly(rect(2, 2, 4, 4)));
        CHECK(r.empty());
        CHECK(unite({poly(rect(0, 0, 2, 2))}, {poly(rect(2, 2, 4, 4))}).size() == 2);
    }
    SUBCASE("a vertex on an edge") {
        const Region r = all_ops(poly(rect(0, 0, 2, 2)), poly({{1, 2}, {2, 3}, {0, 3}}));
        CHECK(r.empty());
        CHECK(overlap_area(poly(rect(0, 0, 2, 2)), poly({{1, 2}, {2, 3}, {0, 3}})) == 0.0);
    }
}

TEST_CASE("clip: touching at one point from inside") {
    SUBCASE("a triangle inside with its apex on the edge") {
        const Ring tri{{1, 0}, {1.5, 1}, {0.5, 1}};
        const Region r = all_ops(poly(rect(0, 0, 2, 2)), poly(tri));
        REQUIRE(r.size() == 1);
        CHECK(area(r) == 0.5);
        CHECK(r[0].outer.size() == 3);
        // The difference is the square with a hole that touches its outer
        // ring at (1, 0): two simple rings, not one ring passing (1, 0) twice.
        const Region d = subtract({poly(rect(0, 0, 2, 2))}, {poly(tri)});
        CHECK(validate_result(d) == "");
        REQUIRE(d.size() == 1);
        CHECK(d[0].holes.size() == 1);
        CHECK(area(d) == 3.5);
    }
    SUBCASE("a triangle reaching both side edges cuts the square in three") {
        const Region d = subtract({poly(rect(0, 0, 2, 2))}, {poly({{1, 0}, {2, 1}, {0, 1}})});
        CHECK(validate_result(d) == "");
        CHECK(d.size() == 3);
        CHECK(area(d) == 3.0);
    }
    SUBCASE("a corner of the inner square on the outer's corner") {
        const Region r = all_ops(poly(rect(0, 0, 4, 4)), poly(rect(0, 0, 1, 1)));
        CHECK(area(r) == 1.0);
    }
    SUBCASE("an island touching a hole from inside the hole") {
        // Hole [1,3]^2 in [0,4]^2; b is a triangle in the hole touching the
        // hole's edge at (2, 1): disjoint interiors.
        const PolygonWithHoles a = poly(rect(0, 0, 4, 4), {reversed(rect(1, 1, 3, 3))});
        const Region r = all_ops(a, poly({{2, 1}, {2.5, 2}, {1.5, 2}}));
        CHECK(r.empty());
    }
}

TEST_CASE("clip: identical regions") {
    const PolygonWithHoles a = poly(rect(0, 0, 4, 4), {reversed(rect(1, 1, 2, 2))});
    const Region r = all_ops(a, a);
    REQUIRE(r.size() == 1);
    CHECK(r[0].holes.size() == 1);
    CHECK(area(r) == 15.0);
    CHECK(area(unite({a}, {a})) == 15.0);
    CHECK(subtract({a}, {a}).empty());
}

TEST_CASE("clip: a hole of one exactly matching a hole of the other") {
    const PolygonWithHoles a = poly(rect(0, 0, 4, 4), {reversed(rect(1, 1, 3, 3))});
    const PolygonWithHoles b = poly(rect(-1, -1, 5, 5), {reversed(rect(1, 1, 3, 3))});
    const Region r = all_ops(a, b);
    REQUIRE(r.size() == 1);
    CHECK(r[0].holes.size() == 1);
    CHECK(area(r) == 12.0);
    SUBCASE("and outers crossing") {
        const PolygonWithHoles c = poly(rect(0.5, -1, 3.5, 5), {reversed(rect(1, 1, 3, 3))});
        const Region rc = all_ops(a, c);
        CHECK(area(rc) == 3.0 * 4.0 - 4.0);
        CHECK(hole_count(rc) == 1);
    }
}

TEST_CASE("clip: one region strictly inside the other's hole") {
    const PolygonWithHoles a = poly(rect(0, 0, 10, 10), {reversed(rect(2, 2, 8, 8))});
    const PolygonWithHoles b = poly(rect(4, 4, 6, 6));
    const Region r = all_ops(a, b);
    CHECK(r.empty());
    const Region u = unite({a}, {b});
    CHECK(u.size() == 2);
    CHECK(area(u) == 100.0 - 36.0 + 4.0);
    CHECK(area(subtract({b}, {a})) == 4.0);
}

TEST_CASE("clip: region inside another, with islands in holes") {
    // a has a hole with an island (a second polygon); b covers everything.
    const Region a{poly(rect(0, 0, 10, 10), {reversed(rect(2, 2, 8, 8))}), poly(rect(4, 4, 6, 6))};
    const Region b{poly(rect(-1, -1, 11, 11))};
    const Region r = intersect(a, b);
    CHECK(validate_result(r) == "");
    CHECK(r.size() == 2);
    CHECK(area(r) == 68.0);
    CHECK(overlap_area(a, b) == 68.0);
    // b minus a: the ring [-1,11]^2 minus [0,10]^2, plus the hole minus the island.
    const Region d = subtract(b, a);
    CHECK(validate_result(d) == "");
    CHECK(area(d) == 144.0 - 68.0);
    CHECK(d.size() == 2);
    CHECK(hole_count(d) == 2);
}

TEST_CASE("clip: many rings without contact, placed in one batch") {
    // [0,21]^2 with 100 unit-square holes at odd coordinates (none touching
    // the outer ring); b an integer rectangle. Oracle: unit cells.
    std::vector<Ring> holes;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j) holes.push_back(reversed(rect(2 * i + 1, 2 * j + 1, 2 * i + 2, 2 * j + 2)));
    const PolygonWithHoles a = poly(rect(0, 0, 21, 21), holes);
    cliptest::Rng rng(5);
    for (int k = 0; k < 40; ++k) {
        const int x0 = rng.integer(-2, 19), y0 = rng.integer(-2, 19);
        const int x1 = rng.integer(x0 + 1, 23), y1 = rng.integer(y0 + 1, 23);
        double cells = 0;
        for (int i = std::max(x0, 0); i < std::min(x1, 21); ++i)
            for (int j = std::max(y0, 0); j < std::min(y1, 21); ++j) cells += !(i % 2 == 1 && j % 2 == 1);
        const PolygonWithHoles b = poly(rect(x0, y0, x1, y1));
        CAPTURE(k);
        const Region r = intersect(a, b);
        CHECK(validate_result(r) == "");
        CHECK(area(r) == cells);
        CHECK(overlap_area(a, b) == cells);
        CHECK(area(subtract({b}, {a})) == (x1 - x0) * (y1 - y0) - cells);
    }
}

TEST_CASE("clip: zero-area result") {
    SUBCASE("shared edge") {
        CHECK(all_ops(poly(rect(0, 0, 2, 2)), poly(rect(2, 0, 4, 2))).empty());
    }
    SUBCASE("a sliver hole exactly covering the other region") {
        const PolygonWithHoles a = poly(rect(0, 0, 4, 4), {reversed(rect(1, 1, 3, 3))});
        CHECK(all_ops(a, poly(rect(1, 1, 3, 3))).empty());
    }
    SUBCASE("touching along a zig-zag boundary") {
        const Ring lower{{0, 0}, {4, 0}, {4, 1}, {3, 2}, {2, 1}, {1, 2}, {0, 1}};
        const Ring upper{{0, 1}, {1, 2}, {2, 1}, {3, 2}, {4, 1}, {4, 3}, {0, 3}};
        CHECK(all_ops(poly(lower), poly(upper)).empty());
    }
}

TEST_CASE("clip: difference makes a hole, union fills it") {
    const PolygonWithHoles a = poly(rect(0, 0, 4, 4));
    const Region d = subtract({a}, {poly(rect(1, 1, 3, 3))});
    REQUIRE(d.size() == 1);
    CHECK(d[0].holes.size() == 1);
    CHECK(area(d) == 12.0);
    // Two C shapes whose union encloses a hole.
    const Ring c1{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {3, 3}, {3, 4}, {0, 4}};
    const Ring c2{{2, 0}, {5, 0}, {5, 4}, {2, 4}, {2, 3}, {4, 3}, {4, 1}, {2, 1}};
    const Region u = unite({poly(c1)}, {poly(c2)});
    CHECK(validate_result(u) == "");
    REQUIRE(u.size() == 1);
    CHECK(u[0].holes.size() == 1);
    CHECK(area(u) == 20.0 - 6.0);
}

TEST_CASE("clip: crossing order along one edge is exact") {
    // A long thin edge of a crosses many edges of a zig-zag b; the crossings
    // are 2^-40 apart in parameter, far below what rounded points order.
    const double eps = 0x1p-40;
    Ring zig;
    const int teeth = 6;
    for (int i = 0; i < teeth; ++i) {
        zig.push_back({i * eps, -1.0});
        zig.push_back({(i + 0.5) * eps, 1.0});
    }
    zig.push_back({teeth * eps, -1.0});
    zig.push_back({teeth * eps, -2.0});
    zig.push_back({0.0, -2.0});
    // zig is clockwise? orient it counter-clockwise for the precondition.
    if (ring_orientation(zig) == Sign::Negative) zig = reversed(zig);
    const PolygonWithHoles a = poly(rect(-1, 0.0, 1, 0.5));
    const PolygonWithHoles b = poly(zig);
    const Region r = intersect(a, b);
    CHECK(validate_result(r) == "");
    CHECK(r.size() == static_cast<std::size_t>(teeth));
    CHECK(overlap_area(a, b) == doctest::Approx(area(r)));
}

TEST_CASE("clip: a sliver 2^-52 wide between two crossings") {
    // b is a parallelogram 2^-52 wide; a's horizontal edges cross its two
    // long edges at points 2^-52 apart. The exact order of those crossings
    // (not their rounded positions) decides which piece is inside.
    const double a1 = 0.5, a2 = 0.5 + 0x1p-52, p = 0x1p-4;
    const PolygonWithHoles b = poly({{a1 - p, -1}, {a2 - p, -1}, {a2 + p, 1}, {a1 + p, 1}});
    const PolygonWithHoles a = poly(rect(0, -0.5, 1, 0.5));
    const Region r = intersect(a, b);
    REQUIRE(r.size() == 1);
    CHECK(r[0].outer.size() == 4);
    CHECK(area(r) == doctest::Approx(0x1p-52).epsilon(1e-9));
    CHECK(overlap_area(a, b) == doctest::Approx(0x1p-52).epsilon(1e-9));
    CHECK(area(subtract({a}, {b})) == doctest::Approx(1.0 - 0x1p-52).epsilon(1e-15));
}

TEST_CASE("clip: nearly collinear crossing edges whose rounded determinants cancel") {
    // Two edges of real sections (the eight sliced at 40 planes, mid-plane 3,
    // against its reconstruction) that cross properly by the exact
    // predicates while the rounded distance determinants of p0, p1 to the
    // line q0 q1 do not have opposite signs: the constructed crossing was
    // 0 / 0 = NaN, overlap_area returned NaN and intersect() dropped the ring.
    const Point2 p0{-0.13354063862108098, 0.07045173149099164};
    const Point2 p1{-0.18400140596402234, 0.046601839387764063};
    const Point2 q0{-0.17066367515520989, 0.052905814880847182};
    const Point2 q1{-0.17736575066740209, 0.049738130633258597};
    REQUIRE(orient2d(q0, q1, p0) == negate(orient2d(q0, q1, p1)));
    REQUIRE(orient2d(p0, p1, q0) == negate(orient2d(p0, p1, q1)));
    REQUIRE(orient2d(q0, q1, p0) != Sign::Zero);
    REQUIRE(orient2d(p0, p1, q0) != Sign::Zero);
    for (const double off : {0.001, 0.01, 0.05}) {
        Ring ra{p0, p1, {-0.16, p0.y + off}}, rb{q0, q1, {-0.17, q1.y - off}};
        if (ring_orientation(ra) == Sign::Negative) ra = reversed(ra);
        if (ring_orientation(rb) == Sign::Negative) rb = reversed(rb);
        const PolygonWithHoles a = poly(ra), b = poly(rb);
        const Region r = intersect(a, b);
        CHECK(validate_result(r) == "");
        const double o = overlap_area(a, b);
        REQUIRE(std::isfinite(o));
        CHECK(o == doctest::Approx(area(r)).epsilon(1e-9));
        double bound = 0.0;
        const Box2 ba = bounding_box(ra), bb = bounding_box(rb);
        const Point2 lo{std::max(ba.lo.x, bb.lo.x), std::max(ba.lo.y, bb.lo.y)};
        const Point2 hi{std::min(ba.hi.x, bb.hi.x), std::min(ba.hi.y, bb.hi.y)};
        const double raster = cliptest::raster_overlap({a}, {b}, lo, hi, 400, 400, bound);
        CHECK(std::fabs(raster - o) <= bound);
        CHECK(o >= 0.0);  // a sliver: its true area is below the rounding of its corners
    }
}

TEST_CASE("clip: result checker reports violations") {
    CHECK(check_clip_result({poly(reversed(rect(0, 0, 1, 1)))}) != "");
    CHECK(check_clip_result({poly(rect(0, 0, 4, 4), {rect(1, 1, 2, 2)})}) != "");
    CHECK(check_clip_result({poly(rect(0, 0, 4, 4), {reversed(rect(5, 5, 6, 6))})}) != "");
    CHECK(check_clip_result({poly({{0, 0}, {1, 0}})}) != "");
    CHECK(check_clip_result({poly(rect(0, 0, 4, 4), {reversed(rect(1, 1, 3, 3))})}) == "");
}

}  // TEST_SUITE
