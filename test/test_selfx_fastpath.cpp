// test_selfx_fastpath.cpp — the fast paths of the self-intersection pair
// test (brep_intersect_pair.cpp) against the general ones:
//   - plane_side (orient3d against a triangle's cached plane minors, with
//     the filter of brep_intersect_pair.cpp's header) against orient3d on
//     random, exactly coplanar, one-ulp-off and coordinate-plane points, at
//     scales 2^-60 .. 2^60 and far from the origin;
//   - the shared-edge, shared-vertex and no-shared-corner branches against
//     the straightforward reference (test/oracle/brep_intersect_reference.cpp)
//     and against answers known by construction: coplanar triangles on one
//     edge folded onto each other or not, a shared vertex with the other
//     triangle touching, crossing or coplanar beside, a corner on the other's
//     edge, shared corners given as copies with another index and with -0 for
//     +0, all at scales 2^-60, 1, 2^60 and under corner rotation;
//   - random jittered, folded surfaces (mostly shared-corner pairs) where
//     the grid's report and every candidate's answer equal the reference.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "../src/brep_intersect_grid.hpp"
#include "../src/brep_internal.hpp"
#include "oracle/brep_intersect_reference.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/predicates.hpp"
#include "test_rng.hpp"
#include "test_selfx_util.hpp"

using namespace cmbg;

namespace {

using Rng = testrng::SplitMix64;

/// Scales of the constructed cases: power-of-two factors (exact).
constexpr double kScales[] = {0x1p-60, 1.0, 0x1p60};

Point3 scaled(const Point3& p, double s) { return {p.x * s, p.y * s, p.z * s}; }

/// plane_side of triangle abc at d equals orient3d, returning the sign.
int checked_side(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    const int want = to_int(orient3d(a, b, c, d));
    const int got = detail::selfx::plane_side(detail::selfx::make_pair_triangle(a, b, c), d);
    CHECK(got == want);
    return want;
}

/// The answer of the pair test on corners t and u (each given in all three
/// rotations, both orders, and with u's corners copied under new indices),
/// checked against the reference; returns it.
bool pair_answer(const Point3 (&t)[3], const Point3 (&u)[3]) {
    TriangleMesh m;
    for (const Point3& p : t) m.vertices.push_back(p);
    for (const Point3& p : u) m.vertices.push_back(p);
    bool first = false;
    for (int rt = 0; rt < 3; ++rt)
        for (int ru = 0; ru < 3; ++ru) {
            m.triangles = {{std::uint32_t(rt), std::uint32_t((rt + 1) % 3), std::uint32_t((rt + 2) % 3)},
                           {std::uint32_t(3 + ru), std::uint32_t(3 + (ru + 1) % 3), std::uint32_t(3 + (ru + 2) % 3)}};
            REQUIRE_FALSE(is_degenerate(m, 0));
            REQUIRE_FALSE(is_degenerate(m, 1));
            const bool ref = detail::triangles_intersect_reference(m, 0, 1);
            CHECK(triangles_intersect(m, 0, 1) == ref);
            CHECK(triangles_intersect(m, 1, 0) == ref);
            if (rt == 0 && ru == 0) first = ref;
            CHECK(ref == first);  // the reference, too, ignores the corner order
        }
    return first;
}

/// pair_answer with u's corners mirrored (orientation reversed) as well.
bool pair_answer_both(const Point3 (&t)[3], const Point3 (&u)[3]) {
    const bool r = pair_answer(t, u);
    const Point3 v[3] = {u[0], u[2], u[1]};
    CHECK(pair_answer(t, v) == r);
    return r;
}

/// A point of the plane through a, b, c: a + i (b - a) + j (c - a), exact for small integer inputs.
Point3 in_plane(const Point3& a, const Point3& b, const Point3& c, double i, double j) {
    return {a.x + i * (b.x - a.x) + j * (c.x - a.x), a.y + i * (b.y - a.y) + j * (c.y - a.y),
            a.z + i * (b.z - a.z) + j * (c.z - a.z)};
}

}  // namespace

TEST_SUITE("brep") {

TEST_CASE("selfx fast path: plane_side is orient3d on random, coplanar, one-ulp-off and tiny/huge points") {
    Rng rng{606};
    int zeros = 0, near = 0, total = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        const double s = kScales[trial % 3];
        const double offset = trial % 7 == 3 ? 0x1p40 * s : 0.0;  // a small triangle far from the origin
        auto coord = [&](int range) { return offset + s * rng.integer(-range, range); };
        const int range = trial % 2 ? 4 : 1000;
        Point3 a{coord(range), coord(range), coord(range)}, b{coord(range), coord(range), coord(range)},
            c{coord(range), coord(range), coord(range)};
        if (trial % 5 == 0) b.z = c.z = a.z;  // a triangle in a plane z = const
        if (trial % 5 == 1) b.x = c.x = a.x;  // or x = const
        if (to_int(orient2d({a.x, a.y}, {b.x, b.y}, {c.x, c.y})) == 0 &&
            to_int(orient2d({a.y, a.z}, {b.y, b.z}, {c.y, c.z})) == 0 &&
            to_int(orient2d({a.z, a.x}, {b.z, b.x}, {c.z, c.x})) == 0)
            continue;  // degenerate: never prepared
        for (int q = 0; q < 8; ++q) {
            Point3 d{coord(range), coord(range), coord(range)};
            if (q >= 2) d = in_plane(a, b, c, rng.integer(-3, 3), rng.integer(-3, 3));  // exactly in the plane
            if (q == 4) d.z = std::nextafter(d.z, HUGE_VAL);                            // one ulp off
            if (q == 5) d.x = std::nextafter(d.x, -HUGE_VAL);
            if (q == 6) d.y = std::nextafter(d.y, HUGE_VAL);
            if (q == 7 && trial % 5 == 0) d = {coord(range), coord(range), a.z};  // in the coordinate plane
            const int side = checked_side(a, b, c, d);
            zeros += side == 0;
            near += side != 0 && q >= 4 && q <= 6;
            ++total;
        }
    }
    CHECK(total > 20000);
    CHECK(zeros > 5000);  // many exact zeros, which the filter must leave to the exact stage
    CHECK(near > 1000);   // and many one-ulp decisions
}

TEST_CASE("selfx fast path: shared-edge pairs, coplanar folded or not, at scales 2^-60 .. 2^60") {
    for (const double s : kScales) {
        CAPTURE(s);
        const Point3 a = scaled({0, 0, 0}, s), b = scaled({4, 0, 0}, s), p = scaled({1, 3, 0}, s);
        // Coplanar, q on p's side of ab: the two overlap beyond the edge.
        CHECK(pair_answer_both({a, b, p}, {b, a, scaled({3, 1, 0}, s)}));
        CHECK(pair_answer_both({a, b, p}, {a, b, scaled({9, 5, 0}, s)}));
        // Coplanar, q on the other side: adjacent, no intersection.
        CHECK_FALSE(pair_answer_both({a, b, p}, {b, a, scaled({2, -3, 0}, s)}));
        // A dihedral angle, and one just off the plane (2^-40 relative).
        CHECK_FALSE(pair_answer_both({a, b, p}, {b, a, scaled({2, 1, 1}, s)}));
        CHECK_FALSE(pair_answer_both({a, b, p}, {b, a, scaled({2, 1, 0x1p-40}, s)}));
        // A slanted plane (not a coordinate plane): folded flat and not.
        const Point3 c = scaled({1, 2, 3}, s), d = scaled({5, 1, 2}, s), e = scaled({2, 5, 1}, s);
        CHECK(pair_answer_both({c, d, e}, {d, c, in_plane(c, d, e, 1, 1)}));  // 2 (d - c) + ... same side
        CHECK_FALSE(pair_answer_both({c, d, e}, {d, c, in_plane(c, d, e, 1, -1)}));
        // The shared edge given as copies with new indices and -0 for +0.
        const Point3 a2{-0.0, -0.0, -0.0};
        CHECK(pair_answer_both({a, b, p}, {b, a2, scaled({3, 1, 0}, s)}));
        CHECK_FALSE(pair_answer_both({a, b, p}, {b, a2, scaled({2, -3, 0}, s)}));
    }
}

TEST_CASE("selfx fast path: shared-vertex pairs touching, crossing, coplanar, at scales 2^-60 .. 2^60") {
    for (const double s : kScales) {
        CAPTURE(s);
        const Point3 v = scaled({0, 0, 0}, s), a = scaled({4, 0, 0}, s), b = scaled({0, 4, 0}, s);
        // Above the plane, and with the opposite edge straddling it beside T.
        CHECK_FALSE(pair_answer_both({v, a, b}, {v, scaled({1, 1, 2}, s), scaled({2, 1, 3}, s)}));
        CHECK_FALSE(pair_answer_both({v, a, b}, {v, scaled({-1, -1, 2}, s), scaled({-2, -1, -3}, s)}));
        // U's edge cd pierces T's interior.
        CHECK(pair_answer_both({v, a, b}, {v, scaled({1, 1, 2}, s), scaled({1, 1, -2}, s)}));
        // U's corner c on T's edge ab (touching), or on T's interior.
        CHECK(pair_answer_both({v, a, b}, {v, scaled({2, 2, 0}, s), scaled({3, 3, 5}, s)}));
        CHECK(pair_answer_both({v, a, b}, {v, scaled({1, 1, 0}, s), scaled({3, 3, 5}, s)}));
        // T's edge ab touches U's edge cd at one point.
        CHECK(pair_answer_both({v, a, b}, {v, scaled({2, 2, 2}, s), scaled({2, 2, -2}, s)}));
        // U touches T only along the ray v -> a (U's edge vc lies on T's edge va).
        CHECK(pair_answer_both({v, a, b}, {v, scaled({2, 0, 0}, s), scaled({1, 0, 3}, s)}));
        // Coplanar: sectors overlapping, sharing a bounding ray, apart.
        CHECK(pair_answer_both({v, a, b}, {v, scaled({3, 1, 0}, s), scaled({5, 5, 0}, s)}));
        CHECK(pair_answer_both({v, a, b}, {v, scaled({7, 0, 0}, s), scaled({1, -3, 0}, s)}));
        CHECK_FALSE(pair_answer_both({v, a, b}, {v, scaled({1, -3, 0}, s), scaled({-3, -1, 0}, s)}));
        CHECK_FALSE(pair_answer_both({v, a, b}, {v, scaled({-1, 1, 0}, s), scaled({-3, -1, 0}, s)}));
        // The same in a slanted plane through v.
        const Point3 c = scaled({4, 1, 2}, s), d = scaled({1, 3, 5}, s);
        CHECK(pair_answer_both({v, c, d}, {v, in_plane(v, c, d, 1, 1), in_plane(v, c, d, 2, -1)}));
        CHECK_FALSE(pair_answer_both({v, c, d}, {v, in_plane(v, c, d, -1, 0), in_plane(v, c, d, -1, -1)}));
        // The shared vertex as a copy holding -0.
        CHECK_FALSE(pair_answer_both({v, a, b}, {{-0.0, 0.0, -0.0}, scaled({1, 1, 2}, s), scaled({2, 1, 3}, s)}));
        CHECK(pair_answer_both({v, a, b}, {{-0.0, -0.0, 0.0}, scaled({1, 1, 2}, s), scaled({1, 1, -2}, s)}));
    }
}

TEST_CASE("selfx fast path: no shared corner, a corner on the other's edge or face, coplanar, at 2^-60 .. 2^60") {
    for (const double s : kScales) {
        CAPTURE(s);
        const Point3 a = scaled({0, 0, 0}, s), b = scaled({4, 0, 0}, s), c = scaled({0, 4, 0}, s);
        CHECK(pair_answer_both({a, b, c}, {scaled({2, 0, 0}, s), scaled({2, -1, 1}, s), scaled({2, -1, -1}, s)}));
        CHECK(pair_answer_both({a, b, c}, {scaled({2, 2, 0}, s), scaled({5, 5, 1}, s), scaled({6, 5, -1}, s)}));
        CHECK(pair_answer_both({a, b, c}, {scaled({1, 1, 0}, s), scaled({5, 5, 5}, s), scaled({6, 5, 7}, s)}));
        CHECK_FALSE(pair_answer_both({a, b, c}, {scaled({3, 3, 0}, s), scaled({5, 5, 1}, s), scaled({6, 5, -1}, s)}));
        CHECK(pair_answer_both({a, b, c}, {scaled({1, 1, -1}, s), scaled({1, 1, 1}, s), scaled({5, 5, 5}, s)}));
        // Coplanar: overlapping, nested, touching corner to edge, apart.
        CHECK(pair_answer_both({a, b, c}, {scaled({1, 1, 0}, s), scaled({5, 1, 0}, s), scaled({1, 5, 0}, s)}));
        CHECK(pair_answer_both({a, b, c}, {scaled({1, 1, 0}, s), scaled({2, 1, 0}, s), scaled({1, 2, 0}, s)}));
        CHECK(pair_answer_both({a, b, c}, {scaled({2, 2, 0}, s), scaled({5, 3, 0}, s), scaled({3, 5, 0}, s)}));
        CHECK_FALSE(pair_answer_both({a, b, c}, {scaled({3, 3, 0}, s), scaled({5, 3, 0}, s), scaled({3, 5, 0}, s)}));
    }
}

TEST_CASE("selfx fast path: random jittered, folded surfaces agree with the reference pair for pair") {
    Rng rng{77};
    std::uint64_t candidates = 0, hits = 0;
    for (int round = 0; round < 9; ++round) {
        CAPTURE(round);
        const double s = kScales[round % 3];
        const int k = 10;
        TriangleMesh m;
        // A jittered height field, then a second sheet through it; some
        // vertices flattened onto z = 0 (coplanar contacts), a few copied.
        for (int i = 0; i <= k; ++i)
            for (int j = 0; j <= k; ++j) {
                double z = rng.integer(-8, 8) * 0.125;
                if (rng.below(4) == 0) z = 0.0;
                m.vertices.push_back(scaled({i + rng.integer(0, 3) * 0.125, double(j), z}, s));
            }
        auto id = [&](int i, int j) { return std::uint32_t(i * (k + 1) + j); };
        for (int i = 0; i < k; ++i)
            for (int j = 0; j < k; ++j) {
                if (rng.below(2)) {
                    m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
                    m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
                } else {
                    m.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
                    m.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
                }
            }
        const std::uint32_t base = std::uint32_t(m.vertices.size());
        for (int i = 0; i <= k; ++i)
            for (int j = 0; j <= k; ++j)
                m.vertices.push_back(scaled({double(i), 0.5 * j, rng.integer(-4, 4) * 0.25}, s));
        for (int i = 0; i < k; ++i)
            for (int j = 0; j < k; ++j) {
                m.triangles.push_back({base + id(i, j), base + id(i + 1, j), base + id(i + 1, j + 1)});
                m.triangles.push_back({base + id(i, j), base + id(i + 1, j + 1), base + id(i, j + 1)});
            }
        for (int c = 0; c < 10; ++c) {  // a corner copied under a new index
            auto& tri = m.triangles[rng.below(int(m.triangles.size()))];
            m.vertices.push_back(m.vertices[tri[0]]);
            tri[0] = std::uint32_t(m.vertices.size() - 1);
        }
        const SelfIntersectionReport ref = detail::find_self_intersections_reference(m);
        selfxtest::check_report_at_threads(m, ref);
        candidates += ref.candidate_pairs;
        hits += ref.intersecting_pairs;
        for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
            if (is_degenerate(m, t)) continue;
            for (std::uint32_t u = t + 1; u < m.triangles.size(); ++u)
                if (!is_degenerate(m, u) && detail::triangles_intersect_reference(m, t, u) != triangles_intersect(m, t, u)) {
                    CAPTURE(t);
                    CAPTURE(u);
                    FAIL("pair answer differs from the reference");
                }
        }
    }
    CHECK(candidates > 10000);
    CHECK(hits > 200);
}

TEST_CASE("selfx fast path: nearly coplanar neighbours, as a sliced mesh gives, agree with the reference") {
    // A finely cut slanted plane with rounded (non-dyadic) coordinates: most
    // neighbours are coplanar up to rounding, so the plane-side filter is
    // often uncertain and the pair test first tries its projection
    // certificates (brep_intersect_pair.cpp, "apart in projection") before
    // the exact stage. Some vertices lie exactly on the grid's plane
    // z = 0 rows, some triangles are folded back over their neighbour, a
    // second sheet crosses the first: every pair must answer as the
    // reference does, with both answers present.
    Rng rng{2027};
    std::uint64_t uncertain = 0, hits = 0, pairs = 0;
    for (int round = 0; round < 6; ++round) {
        CAPTURE(round);
        const double s = kScales[round % 3];
        const int k = 9;
        TriangleMesh m;
        auto height = [](double x, double y) { return 0.3 * x + 0.7 * y + 0.1; };
        for (int i = 0; i <= k; ++i)
            for (int j = 0; j <= k; ++j) {
                const double x = (i + 0.1 * rng.uniform(0, 1)) / 3.0, y = (j + 0.1 * rng.uniform(0, 1)) / 7.0;
                m.vertices.push_back(scaled({x, y, height(x, y)}, s));
            }
        auto id = [&](int i, int j) { return std::uint32_t(i * (k + 1) + j); };
        for (int i = 0; i < k; ++i)
            for (int j = 0; j < k; ++j) {
                m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
                if (rng.below(6) == 0)  // folded back over its neighbour: coplanar, one side
                    m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
                else
                    m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
            }
        // A second sheet, nearly the same plane lifted by a few ulps of z, crossing it where it tilts.
        const std::uint32_t base = std::uint32_t(m.vertices.size());
        for (int i = 0; i <= 4; ++i)
            for (int j = 0; j <= 4; ++j) {
                const double x = (2 * i + 0.5) / 3.0, y = (2 * j + 0.5) / 7.0;
                const double z = height(x, y) + (i - 2) * 1e-15 * (1 + x + y);
                m.vertices.push_back(scaled({x, y, z}, s));
            }
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                auto b = [&](int a, int c) { return base + std::uint32_t(a * 5 + c); };
                m.triangles.push_back({b(i, j), b(i + 1, j), b(i + 1, j + 1)});
                m.triangles.push_back({b(i, j), b(i + 1, j + 1), b(i, j + 1)});
            }
        for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
            if (is_degenerate(m, t)) continue;
            const auto& tt = m.triangles[t];
            for (std::uint32_t u = t + 1; u < m.triangles.size(); ++u) {
                if (is_degenerate(m, u)) continue;
                const bool want = detail::triangles_intersect_reference(m, t, u);
                if (want != triangles_intersect(m, t, u)) {
                    CAPTURE(t);
                    CAPTURE(u);
                    FAIL("pair answer differs from the reference");
                }
                ++pairs;
                hits += want;
                PredicateCounters c;
                for (std::uint32_t v : m.triangles[u])
                    (void)orient3d(m.vertices[tt[0]], m.vertices[tt[1]], m.vertices[tt[2]], m.vertices[v], &c);
                uncertain += c.orient3d_exact > 0;
            }
        }
    }
    CHECK(pairs > 50000);
    CHECK(hits > 100);
    CHECK(uncertain > pairs / 4);  // the filter is often uncertain: the certificates are exercised
}

TEST_CASE("selfx fast path: a NaN corner beside nearly coplanar neighbours answers as the reference") {
    // The projection certificates are skipped when a corner is a NaN (its
    // projection proves nothing); the pair then goes to the exact signs as
    // before. Shared edge, shared corner and no shared corner, each with the
    // NaN in either triangle, next to a nearly coplanar partner (the filter
    // uncertain, where the certificates would otherwise run).
    const double nan = std::nan("");
    const Point3 a{0.1, 0.2, 0.3}, b{1.3, 0.25, 0.3 + 1e-17}, c{0.7, 1.1, 0.3};
    const Point3 q{0.75, -0.9, 0.3 + 3e-17}, far{2.5, 2.5, 0.3};
    const Point3 bad{nan, 0.4, 0.3};
    const Point3 cases[][6] = {
        {a, b, c, b, a, q},      // shared edge, nearly coplanar
        {a, b, c, b, a, bad},    // shared edge, NaN in U
        {a, b, bad, b, a, q},    // shared edge, NaN in T
        {a, b, c, a, q, far},    // shared corner
        {a, b, c, a, bad, far},  // shared corner, NaN in U
        {a, bad, c, a, q, far},  // shared corner, NaN in T
        {a, b, c, q, far, {3.1, -0.2, 0.3}},    // apart
        {a, b, c, q, far, bad},                  // apart, NaN in U
    };
    for (const auto& k : cases) {
        TriangleMesh m;
        for (const Point3& p : k) m.vertices.push_back(p);
        m.triangles = {{0, 1, 2}, {3, 4, 5}};
        const bool ref = detail::triangles_intersect_reference(m, 0, 1);
        CHECK(triangles_intersect(m, 0, 1) == ref);
        CHECK(triangles_intersect(m, 1, 0) == ref);
    }
}

}  // TEST_SUITE
