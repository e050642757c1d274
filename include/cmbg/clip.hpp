// clip.hpp — boolean operations on regions (polygons with holes) by a
// Weiler–Atherton clipper, and the overlap area the mapping groups need
// (seed paper, Table 1 line 17: Area(p ∩ q); section 3.2.4: Area(B ∩ Q)).
//
// Algorithm (Weiler & Atherton 1977, with every decision made exactly):
//   1. crossings  (clip_crossings.cpp): candidate edge pairs from a sparse
//      uniform grid over the edges inside the common bounding box, then an
//      exact orient2d classification of each pair: proper crossing, a vertex
//      on the other's edge, shared vertices, collinear overlaps.
//   2. insertion  (clip_insert.cpp): every contact point becomes a node;
//      nodes are inserted into both boundaries, ordered along each edge by
//      exact predicates on the ORIGINAL vertices (clip_exact.cpp).
//   3. classification (clip_classify.cpp): the boundary pieces between two
//      consecutive nodes ("runs") are inside, outside, or on the other
//      boundary in the same or opposite direction. The status is decided at
//      the run's first node by exact orient2d signs of original vertices:
//      each boundary near a node is two rays, each ray lies on an original
//      edge, so every angular comparison is one orient2d of original points.
//      Rings without nodes are placed by exact point-in-region tests of
//      one vertex (orient2d crossing parity, locate()'s rule, batched).
//   4. walking    (clip_walk.cpp): the selected runs are linked at nodes
//      (each incoming run continues with the first selected outgoing run
//      clockwise from it, so no ring crosses itself; a ring that passes a
//      pinch point twice is split there into two rings that touch).
//   5. assembly   (clip.cpp): rings are sorted into outers (CCW) and holes
//      (CW), each hole goes to the innermost outer containing it.
// Constructed intersection points are only written to the output; no
// decision of steps 1–4 reads them. Step 5 decides orientation and nesting
// of the OUTPUT rings with exact predicates on the output coordinates, so
// the result is consistent with itself.
//
// Output: polygons with holes, outer rings CCW, holes CW, every ring simple
// (a walked ring that passes one node twice is split there). Rings of the
// result may touch each other at isolated vertices — a hole touching its
// outer, two polygons meeting at a corner — where the inputs touched; they
// never cross or share an edge. Consecutive collinear vertices are kept
// (e.g. where two inputs' edges continue each other). Crossing points are
// rounded to doubles: an output edge may therefore deviate from the exact
// one by an ulp, and two crossings closer than an ulp collapse into one
// vertex (the topology was still decided exactly).
//
// Preconditions (asserted cheaply in debug builds: orientation, no
// zero-length edge):
//   * every ring has >= 3 vertices, no two consecutive equal, is simple
//     (consecutive collinear vertices are fine), and is oriented as
//     polygon.hpp says: outer counter-clockwise, holes clockwise — the
//     interior of the region is always to the LEFT of a ring;
//   * within one Region the rings are pairwise disjoint (they neither
//     cross nor touch), as the forest stage produces them. The clipper's
//     own output may contain rings touching at an isolated vertex; such a
//     result is valid output but not a valid input to another call.
//   * coordinates are finite, with magnitudes in about [1e-60, 1e60] within
//     one call (exact stages rescale by powers of two; see clip_exact.cpp).
// Caller contract (mapping groups): region pairs of two slices are
// pre-filtered by bounding boxes (a sweep over boxes, never all pairs);
// for disjoint boxes these functions return after one pass over the outer
// rings (no arrangement is built), but they are meant for overlapping
// candidates.
//
// Cost: O(N log N + P + k) for N = vertices of both inputs, P = candidate
// pairs from the grid (O(N) for edges of comparable length, worse for
// long edges crossing many cells or many edges piled in one cell), k
// contacts; plus O((N + u) log u + I) to place u rings without contacts
// (I = number of (query, edge) pairs where the edge straddles the query's
// horizontal line — small for real contours), and O(h · o · size) for
// nesting h output holes among o output outers (boxes filter first).
#pragma once

#include <string>

#include "cmbg/polygon.hpp"

namespace cmbg {

/// Intersection a ∩ b as polygons with holes (outer CCW, holes CW).
[[nodiscard]] Region intersect(const Region& a, const Region& b);
/// Intersection of two polygons with holes.
[[nodiscard]] Region intersect(const PolygonWithHoles& a, const PolygonWithHoles& b);
/// Union a ∪ b.
[[nodiscard]] Region unite(const Region& a, const Region& b);
/// Difference a \ b.
[[nodiscard]] Region subtract(const Region& a, const Region& b);

/// Area(a ∩ b), computed from the selected boundary pieces (Green's
/// theorem) without linking them into rings; equals area(intersect(a, b))
/// up to rounding, and is never negative (a sliver's sum that rounds below
/// zero is returned as 0).
[[nodiscard]] double overlap_area(const PolygonWithHoles& a, const PolygonWithHoles& b);
/// Area(a ∩ b) for regions.
[[nodiscard]] double overlap_area(const Region& a, const Region& b);

/// Invariant checker for a clipper result: every polygon has an outer ring
/// of >= 3 vertices, counter-clockwise; every hole >= 3 vertices, clockwise,
/// not outside its outer; no two consecutive equal vertices; holes of one
/// polygon not inside each other. Returns a description of the first
/// violation, or an empty string. O(sum over polygons of holes^2 · size):
/// meant for tests, not hot paths. Ring simplicity is the foundation
/// validator's job and is not checked here.
[[nodiscard]] std::string check_clip_result(const Region& r);

}  // namespace cmbg
