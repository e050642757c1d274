// brep_intersect_reference.hpp — the straightforward self-intersection test,
// kept out of the library as the oracle of the fast one (brep_intersect.cpp,
// brep_intersect_pair.cpp); linked from build/liboracle.a into the tests.
#pragma once

#include <cstdint>

#include "cmbg/brep.hpp"

namespace cmbg::detail {

/// The straightforward pair test that triangles_intersect is checked against
/// (brep_intersect_reference.cpp: every orient3d evaluated, no shortcuts).
[[nodiscard]] bool triangles_intersect_reference(const TriangleMesh& mesh, std::uint32_t t,
                                                 std::uint32_t u);

/// The self-intersection report by testing all pairs of overlapping boxes
/// with the reference pair test: O(n^2), the tests' oracle for
/// find_self_intersections.
[[nodiscard]] SelfIntersectionReport find_self_intersections_reference(const TriangleMesh& mesh);

}  // namespace cmbg::detail
