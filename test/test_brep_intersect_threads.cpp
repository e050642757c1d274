// test_brep_intersect_threads.cpp — the threaded self-intersection test
// (detail::find_self_intersections in brep_intersect.cpp) gives the public,
// single-threaded report field for field at every thread count, on a soup
// with thousands of crossing pairs (more than the pair buffer keeps) and on
// a clean closed mesh.
#include <doctest/doctest.h>

#include <cmath>

#include "../src/brep_internal.hpp"
#include "cmbg/brep.hpp"
#include "test_rng.hpp"
#include "test_selfx_util.hpp"

using namespace cmbg;

namespace {

/// n random triangles of edge about `size` in the unit cube (many cross).
TriangleMesh soup(std::uint32_t n, double size, std::uint64_t seed) {
    return selfxtest::random_soup(n, size, seed);
}

/// A closed octahedron-like sphere: latitude/longitude grid with poles.
TriangleMesh sphere(std::uint32_t rings, std::uint32_t sectors) {
    TriangleMesh m;
    const double pi = 3.14159265358979323846;
    m.vertices.push_back({0, 0, -1});
    for (std::uint32_t i = 1; i < rings; ++i)
        for (std::uint32_t j = 0; j < sectors; ++j) {
            const double a = pi * i / rings - pi / 2, b = 2 * pi * j / sectors;
            m.vertices.push_back({std::cos(a) * std::cos(b), std::cos(a) * std::sin(b), std::sin(a)});
        }
    m.vertices.push_back({0, 0, 1});
    const std::uint32_t top = static_cast<std::uint32_t>(m.vertices.size() - 1);
    auto id = [&](std::uint32_t i, std::uint32_t j) { return 1 + (i - 1) * sectors + j % sectors; };
    for (std::uint32_t j = 0; j < sectors; ++j) {
        m.triangles.push_back({0, id(1, j + 1), id(1, j)});
        m.triangles.push_back({top, id(rings - 1, j), id(rings - 1, j + 1)});
        for (std::uint32_t i = 1; i + 1 < rings; ++i) {
            m.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
            m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
        }
    }
    return m;
}

void same_report(const TriangleMesh& m) {
    selfxtest::check_report_at_threads(m, find_self_intersections(m));
}

}  // namespace

TEST_SUITE("brep") {

TEST_CASE("self-intersections: the threaded test gives the same report at every thread count") {
    const TriangleMesh crossing = soup(3000, 0.2, 17);
    const SelfIntersectionReport r = find_self_intersections(crossing);
    REQUIRE(r.intersecting_pairs > 1024);  // more than the pair buffer: trimming is exercised
    REQUIRE(r.first_pairs.size() == kReportListed);
    same_report(crossing);
    const TriangleMesh clean = sphere(40, 60);
    CHECK(find_self_intersections(clean).intersecting_pairs == 0);
    CHECK(check(clean).is_valid_solid());
    same_report(clean);
}

}  // TEST_SUITE
