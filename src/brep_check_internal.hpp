// brep_check_internal.hpp — the pieces of check() (brep.hpp) shared by
// brep_check.cpp and brep_topology.cpp, and its threaded topology half for
// the pipeline (not installed, not part of the API).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "brep_internal.hpp"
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

/// What the topology pass knows beyond its report, for repairing the mesh
/// and updating the report without a second pass: the complete defect
/// lists, the stars of the repair's candidates, and per component the
/// flags before pinched vertices are taken into account.
struct TopologyDefects {
    std::vector<std::uint32_t> pinched;                        ///< all pinched vertices, ascending
    std::vector<std::array<std::uint32_t, 2>> nonmanifold_edges;  ///< all, in edge order
    /// Pinched vertices and endpoints of non-manifold edges (ascending), with
    /// their usable corners: every vertex repair_pinches can split.
    VertexStars candidates;
    std::vector<std::uint32_t> candidate_component;  ///< per candidates.corners entry: its face's component
    std::vector<std::uint8_t> edge_manifold;          ///< per component: no edge with > 2 faces
    std::vector<std::uint8_t> parity_consistent;      ///< per component: some face flips orient its two-face edges
    std::vector<std::uint32_t> pinched_touching;      ///< per component: pinched vertices with a corner in it
};

/// check_topology, filling *defects when given (same report).
[[nodiscard]] MeshReport check_topology(const TriangleMesh& mesh, unsigned threads, TopologyDefects* defects);

/// Turns the report `rep` = check_topology(mesh) into check_topology of
/// the mesh after apply_pinch_repair(mesh, plan), with plan made from
/// defects.candidates, without a pass over the mesh (brep_repair.cpp): the
/// same fields exactly. Returns false, leaving rep as it was, where it
/// cannot (a split vertex on an edge without exactly two faces, which can
/// split components and boundary loops, or invalid triangles, which the
/// new vertices can make valid): then check the repaired mesh again.
[[nodiscard]] bool update_report_after_repair(MeshReport& rep, const TopologyDefects& defects,
                                              const PinchPlan& plan);

}  // namespace cmbg::detail
