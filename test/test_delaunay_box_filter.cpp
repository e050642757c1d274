// The Delaunay kernel's box filter (src/delaunay_kernel.hpp, BoxFilter):
// for points of one box it decides orient2d and incircle only where the
// full predicates give the same sign, never on an exact tie, and it leaves
// boxes it cannot bound (empty, one point, huge, tiny, infinite) to the full
// filter entirely. Inputs: random points in boxes at scales 2^-300 .. 2^300
// (and translated far from the origin), integer grids (many exact ties),
// nearly cocircular points a few ulps off a circle. The walk through the
// box filter (locate_with, as add_interior_points uses it) finds the
// triangle locate_triangle finds, also for points on edges and vertices.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "../src/delaunay_kernel.hpp"
#include "test_rng.hpp"

using namespace cmbg;

namespace {

/// Calls per family.
constexpr int kCalls = 20000;

/// How often the box filter decided, and how often it disagreed with the full predicates.
struct Outcome {
    int incircle_decided = 0, mismatch = 0;
    int orient_ties = 0, incircle_ties = 0;
};

/// Checks one call of each predicate on points of pts (all inside f's box).
void check_calls(const detail::BoxFilter& f, const std::vector<Point2>& pts, testrng::SplitMix64& rng,
                 Outcome& out) {
    const auto pick = [&]() { return pts[static_cast<std::size_t>(rng.below(static_cast<int>(pts.size())))]; };
    const Point2 a = pick(), b = pick(), c = pick(), d = pick();
    PredicateCounters fast, full;
    const Sign o = f.orient2d(a, b, c, &fast), o_full = orient2d(a, b, c, &full);
    const Sign i = f.incircle(a, b, c, d, &fast), i_full = incircle(a, b, c, d, &full);
    if (o != o_full || i != i_full) ++out.mismatch;
    // One call counted, whichever filter decided; the box never adds an exact stage.
    if (fast.orient2d_calls != 1 || fast.incircle_calls != 1 || fast.orient2d_exact > full.orient2d_exact ||
        fast.incircle_exact > full.incircle_exact)
        ++out.mismatch;
    if (o_full == Sign::Zero) ++out.orient_ties;
    if (i_full == Sign::Zero) ++out.incircle_ties;
    // Did the box decide? (the determinant as the filter evaluates it)
    const double adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y;
    const double cdx = c.x - d.x, cdy = c.y - d.y;
    const double det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                       (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                       (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
    if (std::fabs(det) > f.incircle_err) ++out.incircle_decided;
}

Box2 box_of(const std::vector<Point2>& pts) {
    Box2 b;
    for (const Point2 p : pts) b.add(p);
    return b;
}

}  // namespace

TEST_SUITE("delaunay") {

TEST_CASE("box filter: random points at scales 2^-300 .. 2^300, translated") {
    testrng::SplitMix64 rng(5151);
    Outcome out;
    for (int round = 0; round < kCalls / 100; ++round) {
        const double scale = std::ldexp(1.0, rng.integer(-300, 300));
        const double ox = rng.below(2) ? 0.0 : scale * std::ldexp(rng.uniform(), rng.integer(0, 40));
        std::vector<Point2> pts(16);
        for (Point2& p : pts) p = {ox + scale * rng.uniform(), scale * rng.uniform(-1.0, 1.0)};
        detail::BoxFilter f;
        f.set(box_of(pts));
        for (int k = 0; k < 100; ++k) check_calls(f, pts, rng, out);
    }
    CHECK(out.mismatch == 0);
    CHECK(out.incircle_decided > kCalls / 4);  // it does decide most generic calls
}

TEST_CASE("box filter: integer grids and cocircular points (exact ties stay with the full predicates)") {
    const Point2 circle[] = {{5, 0},  {4, 3},  {3, 4},  {0, 5},  {-3, 4}, {-4, 3},
                             {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
    testrng::SplitMix64 rng(6262);
    Outcome out;
    for (int round = 0; round < kCalls / 100; ++round) {
        const double scale = std::ldexp(1.0, rng.integer(-200, 200));
        std::vector<Point2> pts;
        if (round % 2 == 0) {
            for (int x = 0; x < 4; ++x)
                for (int y = 0; y < 4; ++y) pts.push_back({scale * x, scale * y});
        } else {
            for (const Point2 c : circle) {
                Point2 p{scale * c.x, scale * c.y};
                if (rng.below(3) == 0) p.x = std::nextafter(p.x, rng.below(2) ? 1e300 : -1e300);
                pts.push_back(p);
            }
        }
        detail::BoxFilter f;
        f.set(box_of(pts));
        for (int k = 0; k < 100; ++k) check_calls(f, pts, rng, out);
    }
    CHECK(out.mismatch == 0);
    CHECK(out.orient_ties > 0);
    CHECK(out.incircle_ties > 0);
}

TEST_CASE("box filter: boxes it cannot bound give infinite bounds") {
    const double inf = std::numeric_limits<double>::infinity();
    detail::BoxFilter f;
    f.set(Box2{});  // empty
    CHECK(f.orient2d_err == inf);
    CHECK(f.incircle_err == inf);
    Box2 one;
    one.add(Point2{3.0, 4.0});  // a single point: no extent
    f.set(one);
    CHECK(f.incircle_err == inf);
    Box2 huge;
    huge.add(Point2{-1e300, 0.0});
    huge.add(Point2{1e300, 1.0});  // 12 d^4 overflows
    f.set(huge);
    CHECK(f.incircle_err == inf);
    Box2 tiny;
    tiny.add(Point2{0.0, 0.0});
    tiny.add(Point2{1e-240, 1e-240});  // 12 d^4 below the filters' smallest permanent
    f.set(tiny);
    CHECK(f.incircle_err == inf);
    CHECK(f.orient2d_err == inf);  // 2 d^2 = 2e-480 underflows too
    Box2 unit;
    unit.add(Point2{0.0, 0.0});
    unit.add(Point2{1.0, 1.0});
    f.set(unit);
    CHECK(f.orient2d_err > 0.0);
    CHECK(f.orient2d_err < 1e-14);
    CHECK(f.incircle_err > 0.0);
    CHECK(f.incircle_err < 1e-13);
}

TEST_CASE("box filter: the filtered walk finds the triangle of locate_triangle (on edges and vertices too)") {
    testrng::SplitMix64 rng(31);
    for (const double scale : {1.0, 0x1p-40, 0x1p60}) {
        CAPTURE(scale);
        // An integer grid (cocircular quadruples, collinear rows) jittered on
        // half of its points: queries on grid points hit vertices and edges.
        std::vector<Point2> pts;
        for (int i = 0; i < 20; ++i)
            for (int j = 0; j < 20; ++j) {
                const double jx = rng.below(2) ? rng.uniform(-0.3, 0.3) : 0.0;
                pts.push_back({(i + jx) * scale, j * scale});
            }
        const Triangulation dt = triangulate(pts);
        REQUIRE(check(pts, dt).empty());
        const Box2 box = box_of(pts);
        detail::BoxFilter f;
        f.set(box);
        const auto filtered = [&f](Point2 a, Point2 b, Point2 c) { return f.orient2d(a, b, c, nullptr); };
        int inside = 0;
        for (int k = 0; k < 4000; ++k) {
            // Grid points, midpoints of grid edges, and random points in the box.
            Point2 q;
            const int kind = k % 3;
            const double x = rng.below(20), y = rng.below(20);
            if (kind == 0) q = {x * scale, y * scale};
            else if (kind == 1) q = {(x + 0.5) * scale, y * scale};
            else q = {rng.uniform(box.lo.x, box.hi.x), rng.uniform(box.lo.y, box.hi.y)};
            if (!box.contains(q)) continue;
            const auto hint = static_cast<TriangleIndex>(rng.below(static_cast<int>(dt.triangle_count())));
            const TriangleIndex want = locate_triangle(pts, dt, q, hint);
            CHECK(detail::locate_with(pts, dt, q, hint, filtered) == want);
            inside += want != kNone;
        }
        CHECK(inside > 3000);
    }
}

}  // TEST_SUITE
