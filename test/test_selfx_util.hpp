// test_selfx_util.hpp — the self-intersection tests' shared check: the
// threaded test gives a wanted report, field for field, at 1, 2, 3 and 5
// threads, with the default bands and with tiny ones (one or a few cell
// layers per band, so that pairs meet at band edges).
#pragma once

#include <doctest/doctest.h>

#include <cstddef>

#include "../src/brep_internal.hpp"
#include "cmbg/brep.hpp"

namespace selfxtest {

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
