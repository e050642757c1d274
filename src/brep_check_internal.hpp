// brep_check_internal.hpp — the pieces of check() (brep.hpp) shared by
// brep_check.cpp and brep_topology.cpp, and its threaded topology half for
// the pipeline (not installed, not part of the API).
#pragma once

#include <cstdint>

#include "cmbg/brep.hpp"

namespace cmbg::detail {

/// det[a - r; b - r; c - r] / 6: the signed volume of the cone from r.
[[nodiscard]] double cone_volume(const Point3& r, const Point3& a, const Point3& b, const Point3& c);

/// The centre of the vertices' bounding box: the cone apex for volumes
/// (closed volumes do not depend on it; a near apex keeps rounding small).
[[nodiscard]] Point3 volume_apex(const TriangleMesh& mesh);

/// Every field of check()'s report except the self-intersections, on up
/// to `threads` threads: the same report for any thread count
/// (brep_topology.cpp).
[[nodiscard]] MeshReport check_topology(const TriangleMesh& mesh, unsigned threads);

}  // namespace cmbg::detail
