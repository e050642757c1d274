// The slab builder's insphere on lifted points (bg_internal.hpp:
// lifted_insphere_filter / lifted_insphere_sos) against the general exact
// predicates: on random, grid, cocircular, coincident-in-projection,
// translated and 2^-500 .. 2^500 scaled inputs, in every argument order and
// lower / upper pattern, the filter's sign (when it gives one) is the exact
// insphere's, and lifted_insphere_sos decides exactly as insphere_sos
// (ties included).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "../src/bg_internal.hpp"
#include "oracle/bg_lifted_filter_reference.hpp"
#include "test_rng.hpp"

using namespace cmbg;

namespace {

/// Outcome counts of one family of cases.
struct Tally {
    int cases = 0;
    int decided = 0;   ///< by the lifted filter
    int mismatch = 0;  ///< filter sign != exact sign (must stay 0)
    int sos_mismatch = 0;
    int ties = 0;  ///< exact insphere == 0
};

/// Runs one case: five 2D points, the lower / upper pattern (bit i: point i
/// lower), distinct ranks.
void run_case(const Point2 (&q)[5], unsigned lower_bits, const std::uint32_t (&rank)[5],
              Tally& t) {
    Point3 p[5];
    for (int i = 0; i < 5; ++i) p[i] = {q[i].x, q[i].y, ((lower_bits >> i) & 1u) ? 0.0 : 1.0};
    const Point3* const pp[5] = {&p[0], &p[1], &p[2], &p[3], &p[4]};
    ++t.cases;
    const Sign exact = insphere(p[0], p[1], p[2], p[3], p[4]);
    if (exact == Sign::Zero) ++t.ties;
    const detail::LiftedInsphereCase& k = detail::kLiftedInsphere.entry[detail::lifted_pattern(pp)];
    Sign s;
    if (k.sign != 0 && detail::lifted_insphere_filter(pp, k, s)) {
        ++t.decided;
        if (s != exact) ++t.mismatch;
    }
    const Sign a = detail::lifted_insphere_sos(p[0], p[1], p[2], p[3], p[4], rank[0], rank[1],
                                               rank[2], rank[3], rank[4], lower_bits, nullptr);
    const Sign b = insphere_sos(p[0], p[1], p[2], p[3], p[4], rank[0], rank[1], rank[2], rank[3],
                                rank[4]);
    if (a != b) ++t.sos_mismatch;
}

void report(const char* family, const Tally& t) {
    MESSAGE(std::string(family) << ": " << t.cases << " cases, " << t.decided << " decided by the lifted filter, "
                   << t.ties << " exact ties");
}

/// Points of pattern m on the lower plane (bit i set: point i is there).
int lower_count(unsigned m) {
    int n = 0;
    for (int i = 0; i < 5; ++i) n += (m >> i) & 1u;
    return n;
}

/// A random 3 + 2 pattern (sometimes 4 + 1, which takes the general path).
unsigned random_pattern(testrng::SplitMix64& rng) {
    for (;;) {
        const unsigned m = static_cast<unsigned>(rng.below(32));
        const int n = lower_count(m);
        if (n == 2 || n == 3 || (n != 0 && n != 5 && rng.below(8) == 0)) return m;
    }
}

void random_ranks(testrng::SplitMix64& rng, std::uint32_t (&rank)[5]) {
    for (int i = 0; i < 5; ++i) rank[i] = static_cast<std::uint32_t>(i * 7 + rng.below(7));
    for (int i = 4; i > 0; --i) std::swap(rank[i], rank[rng.below(i + 1)]);
}

void shuffle(testrng::SplitMix64& rng, Point2 (&q)[5]) {
    for (int i = 4; i > 0; --i) std::swap(q[i], q[rng.below(i + 1)]);
}

/// Moves a coordinate by a few ulps (or not).
double jiggle(testrng::SplitMix64& rng, double v) {
    const int steps = rng.integer(-2, 2);
    for (int i = 0; i < std::abs(steps); ++i) v = std::nextafter(v, steps > 0 ? INFINITY : -INFINITY);
    return v;
}

constexpr int kCasesPerFamily = 17000;  // 6 families: >= 10^5 cases

/// Checks a family: no wrong sign, same SoS decisions, and (when asked)
/// that the filter decided and passed some of its cases.
void expect_family(const Tally& t, bool expect_some_decided, bool expect_some_undecided) {
    CHECK(t.cases == kCasesPerFamily);
    CHECK(t.mismatch == 0);
    CHECK(t.sos_mismatch == 0);
    if (expect_some_decided) CHECK(t.decided > 0);
    if (expect_some_undecided) CHECK(t.decided < t.cases);
}

}  // namespace

TEST_SUITE("bg") {

TEST_CASE("lifted insphere: the permutation table matches insphere's row order") {
    // Every 3 + 2 pattern and argument order of one generic configuration.
    const Point2 q[5] = {{0.1, 0.2}, {0.9, 0.15}, {0.45, 0.8}, {0.3, 0.55}, {0.7, 0.6}};
    const std::uint32_t rank[5] = {0, 1, 2, 3, 4};
    Tally t;
    for (unsigned m = 0; m < 32; ++m) run_case(q, m, rank, t);
    CHECK(t.mismatch == 0);
    CHECK(t.sos_mismatch == 0);
    CHECK(t.decided == 20);  // the C(5,2) + C(5,3) patterns with a 3 + 2 split
}

TEST_CASE("lifted insphere: random points in the unit square") {
    testrng::SplitMix64 rng(101);
    Tally t;
    for (int c = 0; c < kCasesPerFamily; ++c) {
        Point2 q[5];
        for (Point2& v : q) v = {rng.uniform(), rng.uniform()};
        std::uint32_t rank[5];
        random_ranks(rng, rank);
        run_case(q, random_pattern(rng), rank, t);
    }
    report("random", t);
    expect_family(t, true, false);
    CHECK(t.decided > kCasesPerFamily * 3 / 4);
}

TEST_CASE("lifted insphere: integer grids at scales 2^-500 .. 2^500 (many exact ties)") {
    testrng::SplitMix64 rng(202);
    Tally t;
    for (int c = 0; c < kCasesPerFamily; ++c) {
        const double scale = std::ldexp(1.0, rng.integer(-500, 500));
        const double ox = rng.below(2) ? 0.0 : scale * rng.integer(-1000, 1000);
        Point2 q[5];
        for (Point2& v : q) v = {ox + scale * rng.integer(0, 3), scale * rng.integer(0, 3)};
        std::uint32_t rank[5];
        random_ranks(rng, rank);
        run_case(q, random_pattern(rng), rank, t);
    }
    report("grids", t);
    expect_family(t, true, true);
    CHECK(t.ties > 0);
}

TEST_CASE("lifted insphere: cocircular points, exact and a few ulps off") {
    // Integer points on the circle of radius 5 (and 25), rescaled and moved.
    const Point2 circle[] = {{5, 0},  {4, 3},  {3, 4},  {0, 5},  {-3, 4}, {-4, 3},
                             {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
    testrng::SplitMix64 rng(303);
    Tally t;
    for (int c = 0; c < kCasesPerFamily; ++c) {
        const double scale = std::ldexp(1.0, rng.integer(-60, 60));
        const double r = rng.below(2) ? 1.0 : 5.0;
        const Point2 center = {rng.below(3) == 0 ? 0.0 : std::ldexp(rng.uniform(), rng.integer(-8, 30)),
                               rng.below(3) == 0 ? 0.0 : std::ldexp(rng.uniform(), rng.integer(-8, 30))};
        Point2 q[5];
        for (Point2& v : q) {
            const Point2 u = circle[rng.below(12)];
            v = {center.x + scale * r * u.x, center.y + scale * r * u.y};
            if (rng.below(3) == 0) v = {jiggle(rng, v.x), jiggle(rng, v.y)};
        }
        // Also points on a rounded unit circle (nearly cocircular).
        if (rng.below(4) == 0)
            for (Point2& v : q) {
                const double a = 2 * M_PI * rng.uniform();
                v = {center.x + scale * std::cos(a), center.y + scale * std::sin(a)};
            }
        std::uint32_t rank[5];
        random_ranks(rng, rank);
        run_case(q, random_pattern(rng), rank, t);
    }
    report("cocircular", t);
    expect_family(t, true, true);
    CHECK(t.ties > 0);
}

TEST_CASE("lifted insphere: coincident in projection (identical slices)") {
    testrng::SplitMix64 rng(404);
    Tally t;
    for (int c = 0; c < kCasesPerFamily; ++c) {
        Point2 q[5];
        const bool grid = rng.below(2) == 0;
        for (int i = 0; i < 3; ++i)
            q[i] = grid ? Point2{static_cast<double>(rng.integer(0, 2)), static_cast<double>(rng.integer(0, 2))}
                        : Point2{rng.uniform(), rng.uniform()};
        q[3] = q[rng.below(3)];  // upper copies of lower points
        q[4] = rng.below(2) ? q[rng.below(3)] : Point2{jiggle(rng, q[0].x), jiggle(rng, q[1].y)};
        // Lower: the first three; upper: the copies. Then shuffle positions
        // together with the pattern.
        int order[5] = {0, 1, 2, 3, 4};
        for (int i = 4; i > 0; --i) std::swap(order[i], order[rng.below(i + 1)]);
        Point2 s[5];
        unsigned pattern = 0;
        for (int i = 0; i < 5; ++i) {
            s[i] = q[order[i]];
            if (order[i] < 3) pattern |= 1u << i;
        }
        if (rng.below(2)) pattern = ~pattern & 31u;  // or the other way up
        std::uint32_t rank[5];
        random_ranks(rng, rank);
        run_case(s, pattern, rank, t);
    }
    report("coincident", t);
    expect_family(t, true, true);
    CHECK(t.ties > 0);
}

TEST_CASE("lifted insphere: far from the origin (cancellation) and tiny spreads") {
    testrng::SplitMix64 rng(505);
    Tally t;
    for (int c = 0; c < kCasesPerFamily; ++c) {
        const double base = std::ldexp(1.0, rng.integer(0, 60));
        const double spread = std::ldexp(1.0, rng.integer(-40, 0)) * base;
        Point2 q[5];
        for (Point2& v : q) v = {base + spread * rng.uniform(), -base + spread * rng.uniform()};
        if (rng.below(2)) q[4] = {jiggle(rng, q[0].x), jiggle(rng, q[1].y)};
        shuffle(rng, q);
        std::uint32_t rank[5];
        random_ranks(rng, rank);
        run_case(q, random_pattern(rng), rank, t);
    }
    report("translated", t);
    expect_family(t, true, true);
}

TEST_CASE("lifted insphere: random points at scales 2^-500 .. 2^500, subnormal and huge") {
    testrng::SplitMix64 rng(606);
    Tally t;
    for (int c = 0; c < kCasesPerFamily; ++c) {
        // kind 0-4: one scale for all five; 5: each point its own (rare: such
        // wide calls take the exact stage's big-integer path); 6: subnormal;
        // 7: near the top of the double range.
        const int kind = rng.below(8);
        const int common = rng.integer(-500, 500);
        Point2 q[5];
        for (Point2& v : q) {
            v = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
            int e = common;
            if (kind == 5) e = rng.below(4) == 0 ? rng.integer(-500, 500) : rng.integer(-100, 100);
            if (kind == 6) e = -1060;
            if (kind == 7) e = 1020;
            v = {std::ldexp(v.x, e), std::ldexp(v.y, e)};
        }
        std::uint32_t rank[5];
        random_ranks(rng, rank);
        run_case(q, random_pattern(rng), rank, t);
    }
    report("scaled", t);
    expect_family(t, true, true);
}

TEST_CASE("lifted insphere: one LiftedSphereFilter, many fifth points (the builder's apex sphere)") {
    // Four points fixed (a face and its apex on a grid or random), the fifth
    // in the two-point plane varying: the reused filter (with or without the
    // box bound) is certain wherever the first version (one whole
    // evaluation per five points, test/oracle) is, with its sign, and
    // whenever it is certain, its sign is the exact insphere's.
    testrng::SplitMix64 rng(909);
    int decided = 0, undecided = 0, calls = 0;
    for (int c = 0; c < kCasesPerFamily / 16; ++c) {
        const bool grid = rng.below(2) == 0;
        const double scale = std::ldexp(1.0, rng.integer(-40, 40));
        auto point = [&]() -> Point2 {
            if (grid) return {scale * rng.integer(0, 3), scale * rng.integer(0, 3)};
            return {scale * rng.uniform(), scale * rng.uniform()};
        };
        // A 3 + 2 pattern with point 4 in the minority plane.
        unsigned m;
        for (;;) {
            m = static_cast<unsigned>(rng.below(32));
            const int lower = lower_count(m);
            const bool four_lower = (m >> 4) & 1u;
            if ((lower == 2 && four_lower) || (lower == 3 && !four_lower)) break;
        }
        Point3 p[5];
        for (int i = 0; i < 4; ++i) {
            const Point2 q = point();
            p[i] = {q.x, q.y, ((m >> i) & 1u) ? 0.0 : 1.0};
        }
        const detail::LiftedInsphereCase& k = detail::kLiftedInsphere.entry[m];
        REQUIRE(k.sign != 0);
        REQUIRE(k.pos[3] == 4);
        // Half the cases with the box bound of the builder (all points in [0, 3 scale]^2).
        Box2 box;
        box.add(Point2{0.0, 0.0});
        box.add(Point2{3 * scale, 3 * scale});
        const double box_err = c % 2 ? detail::lifted_insphere_box_err(box) : std::numeric_limits<double>::infinity();
        const detail::LiftedSphereFilter sphere(p[k.pos[0]], p[k.pos[1]], p[k.pos[2]], p[k.pos[4]], k.sign, box_err);
        for (int j = 0; j < 16; ++j) {
            const Point2 q = point();
            p[4] = {q.x, q.y, ((m >> 4) & 1u) ? 0.0 : 1.0};
            const Point3* const pp[5] = {&p[0], &p[1], &p[2], &p[3], &p[4]};
            Sign once = Sign::Zero, whole = Sign::Zero;
            const bool a = sphere.sign(p[4], once);
            const bool b = detail::lifted_insphere_filter_reference(pp, k, whole);
            ++calls;
            if (b) {  // the first version certain: so is the new one, with its sign
                CHECK(a);
                CHECK(once == whole);
            }
            if (!a) {
                ++undecided;
                continue;
            }
            ++decided;
            CHECK(once == insphere(p[0], p[1], p[2], p[3], p[4]));
        }
    }
    MESSAGE("apex sphere: " << calls << " calls, " << decided << " decided, " << undecided << " left to the exact stage");
    CHECK(decided > 0);
    CHECK(undecided > 0);  // the grids' exact ties
}

}  // TEST_SUITE
