// reconstruct.hpp — the whole contour-map-BG pipeline as one call (the
// paper's steps (a)–(e)):
//
//   validate + normalise  ─►  per slice: forest F_i (a), conforming DT_i
//   per slab (i, i+1), independent, on threads:
//        mapping groups (b) + post-processing (c)   [--method cmbg]
//        or one call over all contours               [--method bg, the baseline]
//        for each surfacing call: BG(G_i, G_{i+1}) or a cap (d)
//        calls whose triangles cross: rebuilt as one BG call (the fallback)
//   per slice plane, once both its slabs are built: calls of the two slabs
//        that touch in the plane are united on both sides (settle_plane)
//   assemble, cancel coincident opposite caps, repair pinches, check (e)
//
// End caps come from two virtual empty slices below the first and above the
// last slice: against Φ every region gets a cap, like any region with
// nothing above or below it.
//
// Orientation. A call whose outermost contours are holes (odd depth) builds
// the tube of empty space (the hole); its triangles are reversed so that the
// normals of the final mesh point out of the solid.
//
// Streaming: slice i is needed only by slabs i and i + 1, so slices are
// prepared in chunks while the slabs of the previous chunk run, and dropped
// (all but their subdivided points) once both their slabs are done; peak
// memory is a few chunks of slices plus the output, not every slice's DT.
//
// The library call does no I/O, throws nothing, keeps no global state; the
// result is the same bytes whatever the thread count.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cmbg/brep.hpp"
#include "cmbg/contour.hpp"
#include "cmbg/delaunay.hpp"
#include "cmbg/mapping.hpp"
#include "cmbg/status.hpp"

namespace cmbg {

struct ReconstructTrace;  // trace.hpp

enum class Method : std::uint8_t {
    ContourMapBG,  ///< mapping groups decide what BG may connect (the paper)
    DirectBG,      ///< one BG call per slab over all contours (the baseline)
};

struct ReconstructOptions {
    Method method = Method::ContourMapBG;
    double threshold = kDefaultMappingThreshold;  ///< mapping-group relation threshold
    unsigned threads = 0;                         ///< 0: the hardware's cores
    ConformOptions conform;                       ///< Steiner-point policy per slice
    /// In-plane points inside the regions (ConformOptions::interior_points):
    /// spread BG's circumcentres so that branches of near-regular contours
    /// stay connected.
    bool interior_points = true;
    /// Contour edges longer than this fraction of the stack's bounding-box
    /// diagonal (in the slice planes) are split evenly before anything else
    /// (0: never). BG connects Delaunay neighbours; with only the corners of
    /// long straight edges its faces span whole regions and the surfaces of
    /// neighbouring calls can cross (the paper's Examples A and B drawn as
    /// bare rectangles). The points lie on the edges up to rounding, like
    /// every Steiner point, and are counted in the report.
    double max_edge_fraction = 1.0 / 32.0;
    bool repair_pinches = true;                   ///< split pinched vertices / edges
    bool self_intersections = true;               ///< run the self-intersection test
    /// Rewrite touching contours (keyholes, voxel outlines meeting at a
    /// corner) into simple, non-touching ones before validation
    /// (repair_touching, repair.hpp); each change is in input_repairs.
    bool repair_touching = false;
    /// When non-null, reconstruct() records what each slice and slab
    /// computed into it (trace.hpp; for the HTML report). nullptr: nothing
    /// recorded, same output either way.
    ReconstructTrace* trace = nullptr;
};

/// One call of the surfacing fallback (run_slab): mapping calls whose
/// triangles crossed (in the slab, or those of the adjacent slab in the
/// common slice plane), rebuilt as one BG call over the union of their
/// contours (closed upwards so that the union is a region of the forests:
/// see reconstruct_slab.cpp).
struct CallMerge {
    std::vector<std::uint32_t> calls;  ///< indices into SlabReport::mapping.calls, sorted, >= 2
    std::vector<std::uint32_t> lower;  ///< contours of the merged call on slice lower (sorted)
    std::vector<std::uint32_t> upper;  ///< and on slice lower + 1
};

/// What happened in one slab (between slice lower and lower + 1; lower = -1
/// is the virtual slab below the first slice, lower = n - 1 the one above the last).
struct SlabReport {
    int lower = -1;
    SlabMapping mapping;             ///< ContourMapBG only
    std::uint32_t bg_calls = 0;      ///< calls with contours on both slices
    std::uint32_t cap_calls = 0;     ///< calls against Φ
    std::uint64_t tetrahedra = 0;
    std::uint64_t lateral_triangles = 0;
    std::uint64_t cap_triangles = 0;
    std::uint64_t removed_outside = 0, removed_non_solid = 0, removed_no_t12 = 0,
                  removed_pinch = 0;
    /// Lateral triangles joining a lower and an upper contour whose filled
    /// regions do not overlap in projection (the paper's over-stretched
    /// connections; the seed's claim is that mapping groups avoid them).
    std::uint64_t bridges = 0;
    /// Triangle pairs of different mapping calls that crossed as the
    /// mapping built them (before the fallback); 0 in almost every slab.
    std::uint64_t crossing_pairs = 0;
    /// Triangle pairs of this slab and the slab above that crossed in
    /// their common slice plane as built (before settle_plane united the
    /// calls involved on both sides; see reconstruct_planes.hpp); 0 in
    /// almost every slab.
    std::uint64_t contact_pairs = 0;
    /// In-plane edges there with faces of both slabs that the pinch repair
    /// could not split (a ridge on the other slab's cap edge), as built.
    std::uint64_t contact_edges = 0;
    /// The merged calls the fallback built instead (empty: every call as
    /// the mapping made it). Counters above count the calls actually built.
    std::vector<CallMerge> merges;
    std::string slab_check;          ///< first violation of a call's slab check, "" if none
    double seconds = 0.0;
};

struct ReconstructReport {
    std::vector<Repair> input_repairs;  ///< touching repaired, duplicates removed, contours reoriented
    std::uint64_t resampled_points = 0; ///< points added on long edges (max_edge_fraction)
    std::vector<ConformStats> conform;  ///< per slice
    std::vector<SlabReport> slabs;      ///< slabs[k] has lower = k - 1
    /// Pairs of coincident opposite cap triangles removed: parts of a slice
    /// region that neither the slab below nor the one above fills (a region
    /// of zero thickness). Such parts drop out of the cross-section.
    std::uint64_t cancelled_caps = 0;
    /// Triangles removed as closed flat pieces: connected parts (through
    /// shared vertices) with every triangle in one slice plane. They are caps
    /// of a region from both sides that were built on different
    /// triangulations, so they did not cancel pairwise; zero volume either way.
    std::uint64_t flat_triangles = 0;
    RepairReport pinch_repairs;
    MeshReport mesh;                    ///< check() of the written mesh
    /// Wall seconds per stage. Preparing slices and running slabs overlap
    /// (the stream): their shared wall time is split by their summed task times.
    double seconds_prepare = 0.0, seconds_slabs = 0.0, seconds_assemble = 0.0,
           seconds_check = 0.0;
};

struct Reconstruction {
    TriangleMesh mesh;
    ReconstructReport report;
};

/// Runs the pipeline on a stack (taken by value: it is normalised in place).
/// Errors are those of validation (with file line, slice, contour, vertex)
/// and of the conforming subdivision; Unsupported when no solid is left (every
/// region capped from both sides, e.g. a single slice).
[[nodiscard]] Result<Reconstruction> reconstruct(Stack stack, const ReconstructOptions& options = {});

/// The report as JSON (deterministic; timings included).
[[nodiscard]] std::string to_json(const ReconstructReport& report);

}  // namespace cmbg
