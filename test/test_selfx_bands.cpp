// test_selfx_bands.cpp — the self-intersection test's bands of cell layers
// (brep_intersect.cpp): a pair is tested in exactly one band whatever the
// band size, so the report is the reference's (test/oracle) with the
// default bands, with one layer per band and with a few, at 1, 2, 3 and 5
// threads. The meshes put pairs where bands meet: boxes overlapping only in
// a thin slab swept across the layer edges, a sliver through every layer
// crossing one small triangle per layer, a mesh inside one layer, and
// triangles at the corners of a huge sparse grid (keys too long to pack).
#include <doctest/doctest.h>

#include <cstdint>

#include "../src/brep_internal.hpp"
#include "oracle/brep_intersect_reference.hpp"
#include "cmbg/brep.hpp"
#include "test_rng.hpp"
#include "test_selfx_util.hpp"

using namespace cmbg;

namespace {

/// Adds triangle (a, b, c) with its own vertices; returns its index.
std::uint32_t add(TriangleMesh& m, Point3 a, Point3 b, Point3 c) {
    const std::uint32_t v = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), {a, b, c});
    m.triangles.push_back({v, v + 1, v + 2});
    return static_cast<std::uint32_t>(m.triangles.size() - 1);
}

/// `count` small disjoint triangles stacked along z at x in [6, 7], one per unit of z.
void add_fillers(TriangleMesh& m, int count) {
    for (int i = 0; i < count; ++i) add(m, {6, 0, double(i)}, {7, 0, double(i)}, {6, 1, i + 0.5});
}

/// The report with one layer per band, and its stats.
SelfIntersectionReport one_layer_bands(const TriangleMesh& m, detail::SelfIntersectionStats& st) {
    return detail::find_self_intersections(m, 1, 1, &st);
}

}  // namespace

TEST_SUITE("brep") {

TEST_CASE("selfx bands: boxes meeting only in a thin slab swept across the band edges") {
    int crossing = 0, touching = 0, apart = 0;
    for (double h = 8.0; h < 24.0; h += 0.37) {
        for (const double gap : {0.3, 0.0, -0.2}) {
            CAPTURE(h);
            CAPTURE(gap);
            TriangleMesh m;
            add_fillers(m, 40);
            // T stands in the plane x = 1 with its apex (1, 2, h); U lies in
            // the plane y = 2 from z = h - gap up. They meet along x = 1,
            // y = 2, z in [h - gap, h] (a point at gap 0), and their boxes
            // only in that slab, which the sweep moves across the layers.
            const std::uint32_t t = add(m, {1, 0, 0}, {1, 4, 0}, {1, 2, h});
            const std::uint32_t u = add(m, {0, 2, h - gap}, {3, 2, h - gap}, {1.5, 2, 30});
            detail::SelfIntersectionStats st;
            const SelfIntersectionReport r = one_layer_bands(m, st);
            REQUIRE(st.band_axis == 2);
            REQUIRE(st.bands > 4);  // T and U each reach several bands
            if (gap >= 0.0) {
                CHECK(r.intersecting_pairs == 1);
                CHECK(r.first_pairs == std::vector<std::pair<std::uint32_t, std::uint32_t>>{{t, u}});
                crossing += gap > 0.0;
                touching += gap == 0.0;
            } else {
                CHECK(r.intersecting_pairs == 0);
                ++apart;
            }
            selfxtest::check_report_at_threads(m, detail::find_self_intersections_reference(m));
        }
    }
    CHECK(crossing > 40);
    CHECK(touching > 40);
    CHECK(apart > 40);
}

TEST_CASE("selfx bands: a sliver through every layer crosses one small triangle per layer") {
    TriangleMesh m;
    add_fillers(m, 40);
    // Its edge x = 6.5, y = 0.25 from z = -1 to 41 pierces every filler.
    const std::uint32_t s = add(m, {6.5, 0.25, -1}, {6.5, 0.25, 41}, {6.55, 0.3, 20});
    detail::SelfIntersectionStats st;
    const SelfIntersectionReport r = one_layer_bands(m, st);
    CHECK(st.bands > 4);
    CHECK(r.intersecting_pairs == 40);
    REQUIRE(r.first_pairs.size() == kReportListed);
    for (std::uint32_t i = 0; i < kReportListed; ++i) CHECK(r.first_pairs[i] == std::make_pair(i, s));
    const SelfIntersectionReport ref = detail::find_self_intersections_reference(m);
    CHECK(ref.intersecting_pairs == 40);
    selfxtest::check_report_at_threads(m, ref);
}

TEST_CASE("selfx bands: a mesh inside one layer is one band at any band size") {
    testrng::SplitMix64 rng(7);
    TriangleMesh m;
    for (int i = 0; i < 60; ++i) {  // triangles of extent near 1 in a unit cube: one cell
        Point3 p[3];
        for (Point3& q : p) q = {rng.uniform(), rng.uniform(), rng.uniform()};
        add(m, p[0], p[1], p[2]);
    }
    detail::SelfIntersectionStats st;
    const SelfIntersectionReport r = one_layer_bands(m, st);
    CHECK(st.bands == 1);
    CHECK(st.entries == 60);
    const SelfIntersectionReport ref = detail::find_self_intersections_reference(m);
    CHECK(ref.intersecting_pairs > 100);
    CHECK(r.intersecting_pairs == ref.intersecting_pairs);
    selfxtest::check_report_at_threads(m, ref);
}

TEST_CASE("selfx bands: crossing pairs at the corners of a huge sparse grid (wide keys)") {
    // Triangles of extent 1e-8 at the corners of the unit cube: the cell is
    // the smallest the 2^21 cells per axis allow, so one band's keys need
    // about 63 bits and cannot share a word with the triangle index.
    TriangleMesh m;
    const double e = 1e-8;
    for (int corner = 0; corner < 8; ++corner) {
        const Point3 c{double(corner & 1), double((corner >> 1) & 1), double((corner >> 2) & 1)};
        add(m, {c.x, c.y, c.z}, {c.x + e, c.y, c.z}, {c.x, c.y + e, c.z + e});
        add(m, {c.x + e / 4, c.y - e, c.z + e / 4}, {c.x + e / 4, c.y + e, c.z + e / 4},
            {c.x + e / 4, c.y + e / 4, c.z - e});
    }
    detail::SelfIntersectionStats st;
    const SelfIntersectionReport r = detail::find_self_intersections(m, 1, detail::kSelfIntersectionBandEntries, &st);
    CHECK(st.wide_entries);
    const SelfIntersectionReport ref = detail::find_self_intersections_reference(m);
    CHECK(ref.intersecting_pairs == 8);
    CHECK(r.intersecting_pairs == 8);
    selfxtest::check_report_at_threads(m, ref);
    // The band histograms stay small although the banded axis has 2^21 layers.
    CHECK(st.peak_bytes < 100000);
}

}  // TEST_SUITE
