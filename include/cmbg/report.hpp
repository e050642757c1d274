// report.hpp — the teaching report: one self-contained HTML page (inline
// SVG, CSS and a small canvas-2D script; no external scripts, fonts or
// network) that walks through the seed paper's steps (a)–(e) for every slab
// of a reconstruction.
//
// The page is a thin layer over what the pipeline computed: the slices,
// overlaps and kept tetrahedra come from a ReconstructTrace (trace.hpp)
// filled by the same reconstruct() call, the groups, screening, calls,
// events, check and timings from its ReconstructReport. The writer only
// draws; the one thing it derives is which slab and surfacing call each
// mesh triangle came from (for colouring the 3D view), by looking up the
// vertex coordinates, which are copied exactly from the slices.
//
// Per slab (report numbering: slab k between slice k - 1 and slice k):
//   (a) both slices' contours over each other (lower solid blue, upper
//       solid red, holes dashed; labels as in the paper: letters for the
//       lower slice, numbers for the upper) and their containment trees;
//   (b) the overlaps the mapping stage measured, shaded, with both area
//       ratios, and the raw mapping groups, one colour each;
//   (c) the screening (rule, why) and the depurated surfacing calls;
//   (d) both slices' conforming DTs with Steiner and interior points and
//       the Voronoi duals, and the footprint of the kept tetrahedra;
//   the topological events.
// Whole stack: a 3D view (orbit, zoom, colour by slab or by group), the
// Reeb graph (contours per slice, joined by the kept groups), the check()
// summary (step (e)) and the timings.
//
// Size: drawings of a slice DT with more than max_dt_vertices vertices, of
// more than max_footprint kept tetrahedra, meshes with more than
// max_mesh_triangles triangles, and the DT and footprint drawings of the
// slabs after max_page_dt_vertices drawn DT vertices are left out, and the
// page says so.
// Output is deterministic (fixed number formatting, no maps iterated by
// address) except the timing numbers, which ReportOptions::timings omits.
#pragma once

#include <cstddef>
#include <string>

#include "cmbg/reconstruct.hpp"
#include "cmbg/trace.hpp"

namespace cmbg {

/// Draw every slab.
inline constexpr int kAllSlabs = -2;
/// Default drawing limits (see the file comment).
inline constexpr std::size_t kReportMaxDtVertices = 4000;
inline constexpr std::size_t kReportMaxFootprint = 20000;
inline constexpr std::size_t kReportMaxMeshTriangles = 60000;
/// Slice-DT vertices drawn over the whole page; later slabs skip their DT
/// and footprint drawings (long stacks stay a few megabytes).
inline constexpr std::size_t kReportMaxPageDtVertices = 200000;

struct ReportOptions {
    std::string title = "cmbg reconstruction";
    std::string subtitle;           ///< e.g. input file, method, threshold (escaped)
    bool timings = true;            ///< false: no timing numbers (byte-identical pages)
    /// kAllSlabs, or the slice index of one slab's lower slice (-1 .. n-1).
    int slab = kAllSlabs;
    std::size_t max_dt_vertices = kReportMaxDtVertices;
    std::size_t max_footprint = kReportMaxFootprint;
    std::size_t max_mesh_triangles = kReportMaxMeshTriangles;
    std::size_t max_page_dt_vertices = kReportMaxPageDtVertices;
};

/// The HTML page for a reconstruction and the trace of the same run.
/// trace.slices.size() + 1 must equal r.report.slabs.size() (asserted).
[[nodiscard]] std::string report_html(const Reconstruction& r, const ReconstructTrace& trace,
                                      const ReportOptions& options = {});

/// Checks that a page is well formed enough for the report's own output:
/// every element it opens (html, head, body, section, div, figure, svg, g,
/// table, tr, ul, ol, li, script, style, ...) is closed in order, void and
/// self-closed elements aside, and that it references nothing outside
/// itself (no src= / href= to a URL, no @import, no url(http...)).
/// Returns a description of the first problem, or "".
[[nodiscard]] std::string check_report_html(const std::string& page);

}  // namespace cmbg
