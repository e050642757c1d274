// test_bg_util.hpp — a brute-force oracle for the BG tests: the perturbed
// 2D Delaunay triangulation of a small point set, built independently of the
// delaunay module (every counter-clockwise triple with no point inside its
// circle under incircle_sos, rank = index), as a SliceTriangulation with all
// triangles inside; and the same structure around the delaunay module's
// triangulation, for the tests (and bench_bg) that need larger slices.
#pragma once

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "cmbg/bg.hpp"
#include "cmbg/delaunay.hpp"

namespace bgtest {

/// The points' Delaunay triangulation dt as a SliceTriangulation (rank =
/// index), every triangle labelled `inside` (1 or 0).
inline cmbg::SliceTriangulation as_slice(const std::vector<cmbg::Point2>& p,
                                         const cmbg::Triangulation& dt, std::uint8_t inside) {
    cmbg::SliceTriangulation t;
    t.points = p;
    for (std::uint32_t i = 0; i < p.size(); ++i) t.rank.push_back(i);
    t.triangles = dt.triangles;
    t.halfedges = dt.halfedges;
    t.inside.assign(dt.triangle_count(), inside);
    return t;
}

/// as_slice of triangulate(p).
inline cmbg::SliceTriangulation as_slice(const std::vector<cmbg::Point2>& p, std::uint8_t inside) {
    return as_slice(p, cmbg::triangulate(p), inside);
}

/// O(n^4): for tests on a few dozen points.
inline cmbg::SliceTriangulation brute_dt(const std::vector<cmbg::Point2>& pts) {
    using namespace cmbg;
    SliceTriangulation t;
    t.points = pts;
    const std::uint32_t n = static_cast<std::uint32_t>(pts.size());
    for (std::uint32_t i = 0; i < n; ++i) t.rank.push_back(i);
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = i + 1; j < n; ++j)
            for (std::uint32_t k = j + 1; k < n; ++k) {
                std::uint32_t a = i, b = j, c = k;
                const Sign o = orient2d(pts[a], pts[b], pts[c]);
                if (o == Sign::Zero) continue;
                if (o == Sign::Negative) std::swap(b, c);
                bool empty = true;
                for (std::uint32_t d = 0; d < n && empty; ++d)
                    if (d != a && d != b && d != c)
                        empty = incircle_sos(pts[a], pts[b], pts[c], pts[d], a, b, c, d) !=
                                Sign::Positive;
                if (empty) t.triangles.insert(t.triangles.end(), {a, b, c});
            }
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> he;
    for (std::uint32_t e = 0; e < t.triangles.size(); ++e)
        he[{t.triangles[e], t.triangles[e % 3 == 2 ? e - 2 : e + 1]}] = e;
    t.halfedges.assign(t.triangles.size(), kNone);
    for (const auto& [ab, e] : he) {
        auto it = he.find({ab.second, ab.first});
        if (it != he.end()) t.halfedges[e] = it->second;
    }
    t.inside.assign(t.triangles.size() / 3, 1);
    return t;
}

}  // namespace bgtest
