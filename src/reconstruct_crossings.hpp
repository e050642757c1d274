// reconstruct_crossings.hpp — which surfacing calls of one slab cross each
// other (reconstruct_crossings.cpp; not installed). Used by run_slab's
// fallback (reconstruct_slab.cpp): the seed paper builds a slab's surface
// as independent BG calls, one per screened mapping group, and nothing in
// the method keeps the faces of one call out of another's.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "cmbg/brep.hpp"

namespace cmbg::detail {

/// What find_call_crossings found.
struct CallCrossings {
    /// Pairs of calls (a < b) with at least one pair of crossing triangles, sorted.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> calls;
    std::uint64_t tested_pairs = 0;    ///< triangle pairs of different calls given the exact test
    std::uint64_t crossing_pairs = 0;  ///< of those, the ones that intersect
};

/// Which pairs find_call_crossings considers (default: every pair of calls).
struct CrossingFilter {
    /// When non-null, the side (0 or 1) of every call: only calls of
    /// different sides are paired (the two slabs of one plane, settle_plane).
    const std::vector<std::uint8_t>* side = nullptr;
    /// Skip pairs of two triangles that both lie in one z plane: caps of
    /// one region from both slabs, which the assembly cancels or removes
    /// as flat parts.
    bool skip_flat_pairs = false;
    /// When non-null, the xy box of every triangle to filter with instead
    /// of its own: it must hold every point where the triangle can meet a
    /// triangle of another call (settle_plane: the triangle's part in the
    /// slice plane, since the two slabs lie on either side of it).
    const std::vector<Box2>* xy = nullptr;
    /// When set, the calls of the two sides lie on either side of the
    /// plane z = plane_z and meet only in it: a pair where one triangle's
    /// part in the plane is an edge whose two corners are corners of the
    /// other's part there (a contour edge both slabs use, a ridge on a cap
    /// edge) meets only in that edge and is not tested.
    bool in_plane = false;
    double plane_z = 0.0;
};

/// The pairs of calls of one slab whose triangles intersect beyond shared
/// corners and edges (triangles_intersect, exact). mesh holds the slab's
/// triangles, call_of[t] the call of triangle t (< call_count). Two
/// triangles with the same vertices in opposite orders are not counted: the
/// assembly cancels such pairs (a region capped from both sides). Only
/// triangles of different calls are paired, and only those inside the box
/// of the other call: boxes of calls first, then boxes of triangles against
/// overlapping call boxes, then boxes of triangles of two calls against
/// each other (sweeps, candidate_pairs). O((n + k) log n) for n triangles
/// and k box-overlapping pairs; nothing beyond the call boxes when no two
/// calls' boxes overlap.
[[nodiscard]] CallCrossings find_call_crossings(const TriangleMesh& mesh,
                                                const std::vector<std::uint32_t>& call_of,
                                                std::uint32_t call_count,
                                                const CrossingFilter& filter = {});

}  // namespace cmbg::detail
