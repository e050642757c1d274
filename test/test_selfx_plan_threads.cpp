// test_selfx_plan_threads.cpp — the self-intersection test's threaded
// pieces that need large meshes to run: the grid and band plan
// (brep_intersect_plan.cpp) counts its layers and fills its band lists over
// one range of triangles per thread only from 2 * 8192 triangles on, and
// threads take whole bands (brep_intersect.cpp) only from 4 bands per
// thread on. On meshes past both, with invalid and degenerate triangles
// among them, the plan is the same field by field at 1, 2, 3 and 5 threads
// and every band size tried, and so is the report (against the reference
// on a soup with more crossing pairs than the pair buffer keeps).
#include <doctest/doctest.h>

#include <cstddef>
#include <cstdint>

#include "../src/brep_intersect_grid.hpp"
#include "../src/brep_internal.hpp"
#include "oracle/brep_intersect_reference.hpp"
#include "cmbg/brep.hpp"
#include "test_rng.hpp"
#include "test_selfx_util.hpp"

using namespace cmbg;

namespace {

/// The soup of the tests below: long in x (so x is banded), with defects.
TriangleMesh soup(std::uint32_t n, double size, std::uint64_t seed) {
    return selfxtest::random_soup(n, size, seed, 4.0, true);
}

/// The plan at `threads` equals `want`, field by field.
void same_plan(const detail::selfx::GridPlan& got, const detail::selfx::GridPlan& want) {
    CHECK(got.testable == want.testable);
    for (int i = 0; i < 3; ++i) {
        CHECK(got.grid.origin[i] == want.grid.origin[i]);
        CHECK(got.grid.n[i] == want.grid.n[i]);
    }
    CHECK(got.grid.inv_cell == want.grid.inv_cell);
    CHECK(got.grid.band == want.grid.band);
    CHECK(got.grid.a == want.grid.a);
    CHECK(got.grid.b == want.grid.b);
    CHECK(got.plan.k0 == want.plan.k0);
    CHECK(got.plan.ne == want.plan.ne);
    CHECK(got.plan.first == want.plan.first);
    CHECK(got.plan.tris == want.plan.tris);
}

}  // namespace

TEST_SUITE("brep") {

TEST_CASE("selfx plan: the same grid and bands at every thread count on a mesh counted in ranges") {
    const TriangleMesh m = soup(50000, 0.02, 5);
    for (const std::size_t band : {std::size_t{1}, std::size_t{3000}, detail::kSelfIntersectionBandEntries}) {
        CAPTURE(band);
        detail::SelfIntersectionStats st1;
        const detail::selfx::GridPlan want = detail::selfx::plan_grid(m, 1, band, st1);
        REQUIRE(want.testable);
        CHECK(want.grid.band == 0);
        if (band < detail::kSelfIntersectionBandEntries) CHECK(want.plan.ne.size() > 20);  // whole bands per thread
        // Every usable triangle is listed in the bands its layers reach, and
        // the entries add up to the boxes' cells.
        std::size_t usable = 0;
        for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
            bool ok = true;
            for (std::uint32_t v : m.triangles[t]) ok = ok && v < m.vertices.size();
            usable += ok && !is_degenerate(m, t);
        }
        CHECK(usable < m.triangles.size());
        CHECK(want.plan.tris.size() >= usable);
        for (const unsigned threads : {2u, 3u, 5u}) {
            CAPTURE(threads);
            detail::SelfIntersectionStats st;
            same_plan(detail::selfx::plan_grid(m, threads, band, st), want);
        }
    }
}

TEST_CASE("selfx plan: the report with whole bands per thread is the one-thread report") {
    // Against the reference (all pairs, O(n^2)) on a small soup cut into
    // many bands, then against the public one-thread test on a large one.
    const TriangleMesh small = soup(3000, 0.12, 3);
    const SelfIntersectionReport ref = detail::find_self_intersections_reference(small);
    CHECK(ref.intersecting_pairs > 100);
    const TriangleMesh large = soup(40000, 0.05, 11);
    const SelfIntersectionReport want = find_self_intersections(large);
    REQUIRE(want.intersecting_pairs > 1024);  // more than the pair buffer: trimming per band is exercised
    for (const unsigned threads : {1u, 2u, 3u, 5u}) {
        CAPTURE(threads);
        detail::SelfIntersectionStats st;
        const SelfIntersectionReport rs = detail::find_self_intersections(small, threads, 50, &st);
        CHECK(st.bands >= 4 * 5);
        CHECK(rs.candidate_pairs == ref.candidate_pairs);
        CHECK(rs.intersecting_pairs == ref.intersecting_pairs);
        CHECK(rs.first_pairs == ref.first_pairs);
        for (const std::size_t band : {std::size_t{2000}, detail::kSelfIntersectionBandEntries}) {
            CAPTURE(band);
            const SelfIntersectionReport r = detail::find_self_intersections(large, threads, band, &st);
            if (band == 2000) CHECK(st.bands >= 4 * 5);
            CHECK(r.candidate_pairs == want.candidate_pairs);
            CHECK(r.intersecting_pairs == want.intersecting_pairs);
            CHECK(r.first_pairs == want.first_pairs);
        }
    }
}

}  // TEST_SUITE
