// reconstruct_internal.hpp — pieces shared by the pipeline's files (not installed).
#pragma once

#include <array>
#include <unordered_map>
#include <vector>

#include "cmbg/bg.hpp"
#include "cmbg/forest.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/trace.hpp"

namespace cmbg::detail {

/// Everything computed once per slice and shared by the two slabs at it.
struct PreparedSlice {
    const Slice* slice = nullptr;
    Forest forest;
    std::vector<PolygonWithHoles> polygons;  ///< per contour (forest.hpp)
    SliceRegions regions;                    ///< areas and boxes for the mapping groups
    ConformingSlice conforming;              ///< Steiner points and the slice DT
    std::uint32_t mesh_offset = 0;           ///< mesh id of the slice's vertex 0
};

/// Per-slab scratch: slice vertex -> local id of the current call, kNone between calls.
struct SlabScratch {
    std::vector<std::uint32_t> local_lower, local_upper;
    /// (lower contour << 32 | upper contour) -> filled regions overlap;
    /// looked up only, never iterated.
    std::unordered_map<std::uint64_t, bool> overlap;
};

// ---- trace hooks (reconstruct_trace.cpp; called only when options.trace is set)

/// Sizes trace.slices (n) and trace.slabs (n + 1) before the stream starts.
void trace_begin(std::size_t slice_count, ReconstructTrace& trace);
/// Copies one prepared slice (with its whole-slice DT) into its slot.
void trace_slice(const PreparedSlice& slice, SliceTrace& trace);
/// Sorts the overlap areas a slab asked for, drops repeats, and adds the
/// clipper's intersection region of each positive one.
void trace_overlaps(const PreparedSlice* lo, const PreparedSlice* hi, SlabTrace& trace);
/// The projections of the kept tetrahedra of one BG call.
void trace_footprint(const SliceTriangulation& lower, const SliceTriangulation& upper,
                     const SlabTetrahedra& tets, const SlabSurface& surface, std::uint32_t call,
                     SlabTrace& trace);

// run_slab (the triangles of one slab, per call) is in reconstruct_planes.hpp.

// ---- the assembly (reconstruct_assemble.cpp)

/// What the assembly removed.
struct AssemblyCounts {
    std::uint64_t cancelled_caps = 0;  ///< pairs of opposite triangles on equal vertices
    std::uint64_t flat_triangles = 0;  ///< triangles of parts lying in one slice plane
};

/// The slabs' triangles (slab_tris[k], k = 0 .. n, in global vertex ids:
/// slice i's vertex v is the sum of the earlier slices' point counts plus
/// v) as one mesh: opposite pairs cancelled, flat parts removed, used
/// vertices (points[i] at height z[i]) renumbered in global order,
/// triangles in slab order. The mesh is empty when no triangle is left.
/// The same bytes for any thread count.
[[nodiscard]] AssemblyCounts assemble_slabs(std::vector<std::vector<std::array<std::uint32_t, 3>>>& slab_tris,
                                            const std::vector<std::vector<Point2>>& points,
                                            const std::vector<double>& z, unsigned threads,
                                            TriangleMesh& mesh);

}  // namespace cmbg::detail
