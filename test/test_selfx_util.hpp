// test_selfx_util.hpp — the self-intersection tests' shared check: the
// threaded test gives a wanted report, field for field, at 1, 2, 3 and 5
// threads, with the default bands and with tiny ones (one or a few cell
// layers per band, so that pairs meet at band edges).
#pragma once

#include <doctest/doctest.h>

#include <array>
#include <cstddef>
#include <cstdint>

#include "../src/brep_internal.hpp"
#include "cmbg/brep.hpp"
#include "test_rng.hpp"

namespace selfxtest {

/// n random triangles of edge about `size` in the box [0, x_extent] x [0, 1]
/// x [0, 1] (many cross). With `defects`, every 97th triangle is degenerate
/// (a repeated corner position), every 89th has an index out of range and
/// every 83rd a repeated index.
inline cmbg::TriangleMesh random_soup(std::uint32_t n, double size, std::uint64_t seed,
                                      double x_extent = 1.0, bool defects = false) {
    testrng::SplitMix64 rng(seed);
    cmbg::TriangleMesh m;
    for (std::uint32_t t = 0; t < n; ++t) {
        const cmbg::Point3 c{x_extent * rng.uniform(), rng.uniform(), rng.uniform()};
        const std::uint32_t v = static_cast<std::uint32_t>(m.vertices.size());
        for (int k = 0; k < 3; ++k)
            m.vertices.push_back({c.x + size * (rng.uniform() - 0.5), c.y + size * (rng.uniform() - 0.5),
                                  c.z + size * (rng.uniform() - 0.5)});
        std::array<std::uint32_t, 3> tri{v, v + 1, v + 2};
        if (defects) {
            if (t % 97 == 0) m.vertices.back() = m.vertices[v];
            if (t % 89 == 0) tri[1] = 4 * n;
            if (t % 83 == 0) tri[2] = tri[0];
        }
        m.triangles.push_back(tri);
    }
    return m;
}

/// Band sizes (grid entries per band) checked besides the default: every
/// layer its own band, and bands of a few layers.
constexpr std::size_t kTinyBands[] = {1, 40};

/// The report at (threads, band size) equals `want`, for every combination checked.
inline void check_report_at_threads(const cmbg::TriangleMesh& m,
                                    const cmbg::SelfIntersectionReport& want) {
    auto same = [&](const cmbg::SelfIntersectionReport& r) {
        CHECK(r.computed);
        CHECK(r.candidate_pairs == want.candidate_pairs);
        CHECK(r.intersecting_pairs == want.intersecting_pairs);
        CHECK(r.first_pairs == want.first_pairs);
    };
    for (const unsigned threads : {1u, 2u, 3u, 5u}) {
        CAPTURE(threads);
        same(cmbg::detail::find_self_intersections(m, threads));
        for (const std::size_t band : kTinyBands) {
            CAPTURE(band);
            same(cmbg::detail::find_self_intersections(m, threads, band, nullptr));
        }
    }
}

}  // namespace selfxtest
