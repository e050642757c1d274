// repair.hpp — opt-in repair of TOUCHING contours (`--repair`,
// ReconstructOptions::repair_touching): the most common defect of real
// contour data (keyholes of RT-STRUCT files, outlines traced from voxel masks
// whose pixels meet diagonally). Crossing contours are not repaired: a
// proper crossing stays a validation error.
//
// What counts as touching (one slice, all contours together): two vertices
// at the same point (of one contour or of two), a vertex lying on the
// interior of an edge, collinear edges sharing a piece (a zero-width channel).
//
// Method (one slice; contours read by the even-odd rule, as nesting does —
// input orientation means nothing):
//   1. the planar graph: coincident vertices merged (sort), every edge split
//      at the vertices lying on its interior (exact orient2d; candidates from
//      a sparse grid of cells one mean edge long), and every edge piece
//      kept once if it occurs an odd number of times, dropped if even (a
//      keyhole's in-and-out cut, a spike, a shared edge of two adjacent
//      regions: the region is the same on both sides, it is no boundary);
//   2. the faces of that graph (edges sorted by exact angle around each
//      vertex, face walks); at a vertex where 2k >= 4 boundary edges meet,
//      the 2k sectors alternate between two classes X and Y (the solid and
//      the empty side). The loops are re-paired so that each keeps ONE sector
//      of a class C, and that loop's copy of the vertex moves into its sector
//      (along its bisector) by
//          delta = kTouchShiftFraction * (shortest edge at the vertex)
//      (at least kTouchShiftUlps units in the last place of the coordinates).
//      The other class's sectors join through the vertex. C is chosen so that
//      nothing that is separate elsewhere gets joined: if the sectors of X all
//      lie in one face, they may join (C = Y), and vice versa; if neither
//      (or both), C is the class of the sector after the first edge
//      counter-clockwise from +x. Consequences: two pixels meeting at a
//      corner become two squares, each with its corner moved into itself; a
//      ring whose hole touches the outer boundary stays a ring (outer + hole,
//      the forest nests them); a keyhole becomes outer + hole;
//   3. the loops traced, the candidate slice (untouched contours first, in
//      their order, then the new loops) checked with validate_slice. If it
//      fails, delta is reduced (kTouchShiftRetries times by kTouchShiftRetryFactor);
//      if it still fails (a crossing, say), the slice is left unchanged so that
//      validation reports the original problem in the input's numbering.
//
// Geometric change: only moved vertex copies change the regions; replacing a
// corner v (neighbours a, b) by v' changes the area by at most
// delta * |a - b| / 2, and the moved copy stays within delta of v.
//
// Complexity: O(n log n) — sorts, plus the grid: each edge enters the
// cells along it (O(1 + length / mean length) of them), each point tests the
// edges of its cell; O(n) entries in all, and few edges per cell unless many
// edges crowd into one mean-edge-sized cell (then up to quadratic). Slices
// without touching are left as they are after the detection.
#pragma once

#include <cstddef>
#include <vector>

#include "cmbg/contour.hpp"

namespace cmbg {

/// Relative size of the shift that separates loops at a touch point:
/// 2^-20 (about 1e-6) of the shortest edge at the point.
inline constexpr double kTouchShiftFraction = 1.0 / 1048576.0;
/// The shift is at least this many units in the last place of the point's
/// largest coordinate, so that the moved copy differs from the point.
inline constexpr double kTouchShiftUlps = 16.0;
/// Further attempts with a smaller shift when the candidate fails validation.
inline constexpr int kTouchShiftRetries = 2;
/// Each retry multiplies the shift by this factor.
inline constexpr double kTouchShiftRetryFactor = 1.0 / 256.0;

/// What repair_touching did to one stack.
struct TouchRepairStats {
    std::size_t slices_rewritten = 0;  ///< slices whose contours were re-traced
};

/// Rewrites the touching contours of one slice into simple, non-touching
/// contours (see the file comment); appends one Repair per change (slice,
/// contour and vertex in the input's numbering). Returns true if the slice
/// was changed. A slice with non-finite coordinates, a contour of fewer than
/// 3 distinct vertices or of zero area, or touching that cannot be repaired
/// (crossings) is left unchanged.
[[nodiscard]] bool repair_touching_slice(Slice& slice, int slice_index, std::vector<Repair>& repairs);

/// repair_touching_slice on every slice; the repairs carry stack.file.
[[nodiscard]] TouchRepairStats repair_touching(Stack& stack, std::vector<Repair>& repairs);

/// Short snake_case name of a repair kind ("duplicate_vertex", "touch_separated", ...).
[[nodiscard]] const char* repair_kind_name(Repair::Kind kind);

}  // namespace cmbg
