// test_triangle_set.hpp — a triangulation's triangles as a comparable set,
// for the tests that check two ways of building one triangulation agree.
#pragma once

#include <algorithm>
#include <array>
#include <vector>

#include "cmbg/delaunay.hpp"

namespace testtri {

/// The triangles of dt as vertex triples rotated to start at the smallest
/// id (orientation kept), sorted: equal for equal triangulations.
inline std::vector<std::array<cmbg::VertexIndex, 3>> triangle_set(const cmbg::Triangulation& dt) {
    std::vector<std::array<cmbg::VertexIndex, 3>> out;
    for (cmbg::TriangleIndex t = 0; t < dt.triangle_count(); ++t) {
        std::array<cmbg::VertexIndex, 3> v{dt.triangles[3 * t], dt.triangles[3 * t + 1], dt.triangles[3 * t + 2]};
        std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
        out.push_back(v);
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace testtri
