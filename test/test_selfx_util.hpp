// test_selfx_util.hpp — the self-intersection tests' shared check: the
// threaded test gives a wanted report, field for field, at 1, 2, 3 and 5
// threads.
#pragma once

#include <doctest/doctest.h>

#include "../src/brep_internal.hpp"
#include "cmbg/brep.hpp"

namespace selfxtest {

inline void check_report_at_threads(const cmbg::TriangleMesh& m,
                                    const cmbg::SelfIntersectionReport& want) {
    for (const unsigned threads : {1u, 2u, 3u, 5u}) {
        CAPTURE(threads);
        const cmbg::SelfIntersectionReport r = cmbg::detail::find_self_intersections(m, threads);
        CHECK(r.computed);
        CHECK(r.candidate_pairs == want.candidate_pairs);
        CHECK(r.intersecting_pairs == want.intersecting_pairs);
        CHECK(r.first_pairs == want.first_pairs);
    }
}

}  // namespace selfxtest
