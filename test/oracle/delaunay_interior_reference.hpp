// delaunay_interior_reference.hpp — the session 6 selection of interior
// points (src/delaunay_interior.cpp before session 7: every candidate walked
// from its own triangle, the cavity test reading sub.next and calling the
// full predicates), kept out of the library as the oracle of
// detail::add_interior_points: the same points must be taken, in the same
// order, under the same owners. The triangulation is rebuilt from scratch
// (triangulate()) instead of inserted into: the same set of triangles.
// Linked from build/liboracle.a (Makefile, ORACLE_SRC).
#pragma once

#include "cmbg/delaunay.hpp"

namespace cmbg::detail {

/// add_interior_points' rules, written the first way; cs as subdivide_slice
/// leaves it without the interior_points option.
void add_interior_points_reference(const Slice& slice, ConformingSlice& cs);

}  // namespace cmbg::detail
