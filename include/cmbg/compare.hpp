// compare.hpp — how faithful is a reconstruction? A reconstructed mesh
// against the true surface it was sliced from (issue 8; the seed paper's
// claim of topological and geometric faithfulness, made measurable).
//
// Per mid-plane (the planes between the slices, which the reconstruction
// never saw): the reconstruction is cut there (slice_mesh_at) and its
// cross-section compared with the truth's (from a mid-plane stack written by
// `cmbg slice --mid`, or by cutting the truth mesh at the same heights):
//
//   * topology match. Both sections are validated and get containment
//     forests (forest.hpp). Each contour c has its disk D(c): the region its
//     ring bounds, holes ignored. A truth contour t and a reconstructed
//     contour r are partners when they have the same depth and r maximises
//     Area(D(t) ∩ D(r)) > 0 among the reconstructed contours of that depth
//     (ties: the smaller index), and t maximises it among the truth contours
//     of that depth. The plane matches when both sections have the same
//     number of contours, every contour has a partner (so partnership is a
//     bijection preserving depth), and it preserves the parent relation:
//     partner(parent(t)) = parent(partner(t)), roots to roots. That is "the
//     same contours with the same nesting", located where the truth has them.
//   * region IoU: Area(T ∩ R) / Area(T ∪ R) of the filled regions (solid
//     contours minus their holes) through the clipper; 1 when both are empty.
//   A section that fails validation (e.g. where the reconstruction intersects
//   itself) or cannot be cut (an open mesh: the cut meets a boundary edge)
//   does not match and has IoU 0; the plane records why.
//
// Surface distances: each mesh is sampled at its vertices plus
// CompareOptions::samples points drawn area-weighted (splitmix64 with a
// fixed seed: the same meshes give the same numbers), and every sample's
// distance to the nearest point of the other mesh's triangles is found
// through a uniform grid over that mesh (cell ≈ the mean triangle extent;
// rings of cells are searched outward until the nearest triangle found is
// closer than any unvisited cell). Hausdorff = the larger of the two
// directed maxima; mean distance = the mean of the two directed means; both
// divided by the truth's bounding-box diagonal. Sampling makes the
// Hausdorff distance a lower bound of the exact one (tight up to the sample
// spacing). Distances, areas and volumes are floating-point measurements,
// never decisions; the section topology is decided by the exact validation,
// forests and clipper.
//
// Whole meshes: volume ratio (signed volume of the reconstruction over the
// truth's), components, genus, closed/manifold/oriented of both from brep's
// check(). A reconstruction that is not closed is reported (closed = false)
// and its distances are still computed.
//
// Complexity: O(F log F + S (log F + k)) for F triangles, S samples and k
// triangles in the cells a query visits (small for evenly sized triangles;
// a query far from the other surface visits more cells); per plane the
// clipper's O(N log N); the sections are cut in O(F log P + C) for P planes
// (when the reconstruction cannot be cut at some plane, each plane is cut on
// its own to find which: O(F P) in that error case only).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cmbg/brep.hpp"
#include "cmbg/contour.hpp"
#include "cmbg/slice.hpp"
#include "cmbg/status.hpp"

namespace cmbg {

/// Default number of area-weighted samples per surface (besides its vertices).
inline constexpr std::uint32_t kDefaultCompareSamples = 20000;
/// Default sampling seed.
inline constexpr std::uint64_t kDefaultCompareSeed = 0x5eed5eedULL;

struct CompareOptions {
    SliceAxis axis = SliceAxis::Z;              ///< the slicing axis of the mid-planes
    std::uint32_t samples = kDefaultCompareSamples;
    std::uint64_t seed = kDefaultCompareSeed;
    bool self_intersections = true;             ///< run check()'s self-intersection test
};

/// One mid-plane's comparison.
struct PlaneComparison {
    double z = 0.0;                          ///< the plane's height along the axis
    std::uint32_t truth_contours = 0, recon_contours = 0;
    std::uint32_t truth_max_depth = 0, recon_max_depth = 0;
    bool topology_match = false;
    double truth_area = 0.0, recon_area = 0.0, intersection_area = 0.0;
    double iou = 0.0;
    std::string problem;                     ///< why a section could not be compared, or ""
};

/// One mesh's B-Rep figures.
struct SurfaceSummary {
    std::uint32_t vertices = 0, triangles = 0;
    bool closed_manifold = false, oriented = false;
    std::uint32_t components = 0;
    int genus = 0;               ///< sum over components; -1 if any component has none
    double volume = 0.0;         ///< signed
    std::uint64_t self_intersecting_pairs = 0;
    bool valid_solid = false;    ///< MeshReport::is_valid_solid()
};

struct ComparisonReport {
    std::vector<PlaneComparison> planes;
    std::uint32_t topology_matches = 0;
    double topology_match_fraction = 0.0;  ///< matches / planes (1 without planes)
    double mean_iou = 0.0, min_iou = 0.0;  ///< over the planes (1 without planes)
    double diagonal = 0.0;                 ///< of the truth's bounding box
    double hausdorff = 0.0;                ///< symmetric, divided by diagonal
    double mean_distance = 0.0;            ///< mean of both directed means, divided by diagonal
    double recon_to_truth_max = 0.0, truth_to_recon_max = 0.0;  ///< directed, divided by diagonal
    double volume_ratio = 0.0;             ///< recon volume / truth volume
    std::uint32_t recon_samples = 0, truth_samples = 0;
    SurfaceSummary recon, truth;
};

/// Compares recon with truth at the mid-planes given as a stack of the
/// truth's cross-sections (e.g. `cmbg slice --mid`): their z are the planes.
/// Errors: InvalidArgument for an empty mesh, non-finite coordinates, an
/// out-of-range index, a mid stack whose z is not strictly increasing.
[[nodiscard]] Result<ComparisonReport> compare(const TriangleMesh& recon,
                                               const TriangleMesh& truth, const Stack& mid,
                                               const CompareOptions& options = {});

/// Compares recon with truth at the given plane heights (strictly
/// increasing), cutting both meshes there. Errors as above, and the truth's
/// own slicing errors (an open truth mesh).
[[nodiscard]] Result<ComparisonReport> compare(const TriangleMesh& recon,
                                               const TriangleMesh& truth,
                                               const std::vector<double>& heights,
                                               const CompareOptions& options = {});

/// One plane's section comparison (the per-plane part of compare()). Either
/// section may be invalid: the result then says so in problem.
[[nodiscard]] PlaneComparison compare_sections(const Slice& truth, const Slice& recon);

/// Distance from p to the nearest point of triangle (a, b, c) (floating point).
[[nodiscard]] double point_triangle_distance(const Point3& p, const Point3& a, const Point3& b,
                                             const Point3& c);

/// The report's invariant: "" or the first violation (IoU in [0, 1], counts
/// and fractions consistent with the planes, distances finite and >= 0,
/// Hausdorff >= mean distance).
[[nodiscard]] std::string check(const ComparisonReport& report);

/// The report as readable text (one line per plane, then the totals).
[[nodiscard]] std::string to_text(const ComparisonReport& report);

/// The report as one JSON object (deterministic).
[[nodiscard]] std::string to_json(const ComparisonReport& report);

}  // namespace cmbg
