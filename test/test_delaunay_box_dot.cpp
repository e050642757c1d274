// BoxFilter::dot2d (src/delaunay_kernel.hpp), the diametral-circle test of
// add_interior_points' cavities: for points of the filter's box it gives
// dot2d's sign, decides no exact tie itself, and leaves boxes it cannot
// bound to the full predicate.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "../src/delaunay_kernel.hpp"
#include "test_rng.hpp"

using namespace cmbg;

TEST_SUITE("delaunay") {

TEST_CASE("box filter: dot2d agrees with dot2d at scales 2^-300 .. 2^300, on lattices and right angles") {
    testrng::SplitMix64 rng(4242);
    int mismatch = 0, ties = 0, decided = 0;
    for (int round = 0; round < 300; ++round) {
        const double scale = std::ldexp(1.0, rng.integer(-300, 300));
        const bool lattice = round % 3 == 0;
        std::vector<Point2> pts(12);
        for (Point2& p : pts) {
            if (lattice)
                p = {scale * rng.integer(-4, 4), scale * rng.integer(-4, 4)};
            else
                p = {scale * rng.uniform(-1.0, 1.0), scale * rng.uniform(-1.0, 1.0)};
        }
        Box2 box;
        for (const Point2 p : pts) box.add(p);
        detail::BoxFilter f;
        f.set(box);
        for (int k = 0; k < 100; ++k) {
            const Point2 a = pts[static_cast<std::size_t>(rng.below(12))], b = pts[static_cast<std::size_t>(rng.below(12))];
            const Point2 c = pts[static_cast<std::size_t>(rng.below(12))];
            PredicateCounters fast, full;
            const Sign s = f.dot2d(a, b, c, &fast), s_full = dot2d(a, b, c, &full);
            if (s != s_full || fast.orient2d_calls != 1 || fast.orient2d_exact > full.orient2d_exact) ++mismatch;
            ties += s_full == Sign::Zero;
            const double det = (a.x - c.x) * (b.x - c.x) + (a.y - c.y) * (b.y - c.y);
            decided += std::fabs(det) > f.orient2d_err;
        }
    }
    CHECK(mismatch == 0);
    CHECK(ties > 1000);      // lattices: right angles and repeated points
    CHECK(decided > 10000);  // and it does decide the generic calls
    // A box it cannot bound: every call goes to the full predicate.
    detail::BoxFilter none;
    none.set(Box2{});
    CHECK(none.dot2d({0, 0}, {1, 0}, {0.5, 0.5}, nullptr) == dot2d({0, 0}, {1, 0}, {0.5, 0.5}));
}

}  // TEST_SUITE
