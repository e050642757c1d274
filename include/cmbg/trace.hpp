// trace.hpp — an optional record of what the pipeline computed, for the
// teaching report (report.hpp) and for debugging.
//
// reconstruct() fills a ReconstructTrace when ReconstructOptions::trace is
// non-null; with nullptr (the default) nothing is recorded and the pipeline
// does exactly what it does without this header (the tests compare the
// meshes). The trace only copies data the pipeline already has in hand: the
// slices after normalisation and conforming subdivision (rings with their
// Steiner points, the slice DT), the overlap areas the mapping stage asked
// the clipper for, and the kept tetrahedra of every BG call. The mapping
// groups, screening, calls and events are not copied: they are in
// SlabReport::mapping of the same run.
//
// Threads: every slab writes only its own slot slabs[k] (sized before the
// slabs run), every slice its own slices[i], so the trace is the same
// whatever the thread count.
//
// Numbering: slices[i] is slice i; slabs[k] is the slab between slice k - 1
// and slice k, like ReconstructReport::slabs (k = 0 and k = n are the
// virtual slabs against the empty slices below and above the stack).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "cmbg/bg.hpp"
#include "cmbg/delaunay.hpp"
#include "cmbg/geometry.hpp"
#include "cmbg/polygon.hpp"

namespace cmbg {

/// One slice as the slabs saw it.
struct SliceTrace {
    double z = 0.0;
    SubdividedSlice sub;                ///< rings with Steiner and interior points
    Triangulation dt;                   ///< the conforming slice DT over sub.points
    std::vector<std::uint32_t> parent;  ///< per contour: forest parent (kNone: a root)
    std::vector<std::uint32_t> depth;   ///< per contour: forest depth (even: solid)
    std::vector<double> area;           ///< per contour: area of its polygon with holes
};

/// One overlap area the mapping stage asked for, with the clipper's
/// intersection region when the area is positive.
struct OverlapTrace {
    std::uint32_t lower = kNone, upper = kNone;  ///< contour indices
    double area = 0.0;                           ///< Area(P_lower ∩ Q_upper)
    Region region;                               ///< intersect(P_lower, Q_upper)
};

/// The projection of one kept tetrahedron onto the slice plane.
struct TetFootprint {
    TetKind kind = TetKind::T1;
    std::uint32_t call = 0;                ///< index into the slab's surfacing calls
    std::array<Point2, 4> points{};        ///< T1/T2: 3 points (the 4th repeats the 3rd);
                                           ///< T12: lower edge a, b, upper edge c, d
};

/// One slab.
struct SlabTrace {
    std::vector<OverlapTrace> overlaps;     ///< sorted by (lower, upper), each pair once
    std::vector<TetFootprint> footprint;    ///< kept tetrahedra in call order
    std::uint64_t tetrahedra = 0;           ///< all tetrahedra built (kept or not)
};

struct ReconstructTrace {
    std::vector<SliceTrace> slices;
    std::vector<SlabTrace> slabs;
};

}  // namespace cmbg
