// bg.hpp — the Boissonnat–Geiger slab construction (the paper's BG()):
// tetrahedra between two consecutive slices, built from their 2D Delaunay
// triangulations, then the elimination of non-solid tetrahedra and the
// extraction of the slab surface M_{i,i+1}.
//
// Geometry (ARCHITECTURE.md decision 3). The points of the lower slice are
// lifted to z = 0 and those of the upper slice to z = 1 (the construction
// does not depend on the spacing). The 3D Delaunay triangulation of the
// union consists of exactly three kinds of tetrahedra:
//   T1  = a triangle of DT(lower) + the upper point nearest its circumcenter
//   T2  = a triangle of DT(upper) + the lower point nearest its circumcenter
//   T12 = an edge of DT(lower) + an edge of DT(upper) whose Voronoi edges
//         cross in projection.
// They are found by gift-wrapping across faces, starting from one T1: the
// tetrahedron on the other side of a face with two lower vertices (an edge
// e of DT(lower)) and one upper vertex q is either a T1 over a triangle next
// to e or a T12 over e and an edge of DT(upper) at q — so only those O(deg)
// candidates are examined, and every decision is insphere_sos on the lifted
// points. The whole build is O(n + m + k) after the two 2D triangulations.
//
// Ties. The 2D triangulations must have been built with incircle_sos on the
// same ranks that SliceTriangulation::rank holds; the slab uses insphere_sos
// with lower ranks as given and upper ranks offset above all lower ranks.
// The restriction of the perturbed 3D triangulation to each plane is then
// exactly the given perturbed 2D triangulation, so the tetrahedra always
// tile the convex hull of both point sets, even on grids and identical
// slices.
//
// Numbering. Slab vertex v < lower.points.size() is lower point v; otherwise
// upper point v - lower.points.size(). Tetrahedra are stored positively
// oriented: orient3d(v0, v1, v2, v3) > 0 on the lifted points.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cmbg/geometry.hpp"
#include "cmbg/predicates.hpp"

namespace cmbg {

/// One slice's triangulation as the slab builder consumes it (a flat,
/// delaunator-style view: halfedge e = 3t + k runs from triangles[e] to
/// triangles[3t + (k+1)%3]; halfedges[e] is its twin or kNone on the hull).
struct SliceTriangulation {
    std::vector<Point2> points;
    std::vector<std::uint32_t> rank;       ///< symbolic-perturbation rank per point (distinct)
    std::vector<std::uint32_t> triangles;  ///< 3 per triangle, counter-clockwise
    std::vector<std::uint32_t> halfedges;  ///< twin per halfedge, kNone on the convex hull
    std::vector<std::uint8_t> inside;      ///< per triangle: 1 inside the call's region
};

enum class TetKind : std::uint8_t { T1, T2, T12 };

struct SlabTet {
    std::array<std::uint32_t, 4> v{};    ///< slab vertices, positively oriented
    std::array<std::uint32_t, 4> nbr{};  ///< tetrahedron across the face opposite v[i]; kNone
                                         ///< on the convex hull or in a slice plane
    TetKind kind = TetKind::T1;
    std::uint32_t lower = kNone;  ///< T1: lower triangle; T12: lower halfedge (canonical)
    std::uint32_t upper = kNone;  ///< T2: upper triangle; T12: upper halfedge (canonical)
};

struct SlabTetrahedra {
    std::vector<SlabTet> tets;
    std::vector<std::uint32_t> t1_of_lower;  ///< per lower triangle: its T1
    std::vector<std::uint32_t> t2_of_upper;  ///< per upper triangle: its T2
    PredicateCounters counters;             ///< predicate calls made while building
};

/// The 3D Delaunay tetrahedra of the slab. Both triangulations must have at
/// least one triangle.
[[nodiscard]] SlabTetrahedra build_slab_tetrahedra(const SliceTriangulation& lower,
                                                   const SliceTriangulation& upper);

/// Invariant checker: every tetrahedron positively oriented (exact), each
/// neighbour relation symmetric across the same three vertices, each lower
/// (upper) triangle carried by exactly one T1 (T2), faces off the slice
/// planes without a neighbour lie on the convex hull, and the volumes sum to
/// the volume of the convex hull of both point sets (prismatoid formula,
/// floating point, relative tolerance). With empty_sphere = true also the
/// O(k n) check that no point lies inside any circumsphere (tests only).
/// Returns the first violation, or "".
[[nodiscard]] std::string check_slab(const SliceTriangulation& lower,
                                     const SliceTriangulation& upper,
                                     const SlabTetrahedra& slab, bool empty_sphere = false);

/// Lifted coordinates of slab vertex v (lower at z = 0, upper at z = 1).
[[nodiscard]] Point3 lifted(const SliceTriangulation& lower, const SliceTriangulation& upper,
                            std::uint32_t v);

}  // namespace cmbg

namespace cmbg {

/// The solid part of a slab and its surface (ARCHITECTURE.md decision 4).
struct SlabSurface {
    std::vector<std::uint8_t> kept;           ///< per tetrahedron: part of the solid
    std::vector<std::uint8_t> lower_covered;  ///< per lower triangle: its T1 is kept
    std::vector<std::uint8_t> upper_covered;  ///< per upper triangle: its T2 is kept
    /// Faces between kept and other tetrahedra (or the hull) off the slice
    /// planes, slab vertex ids, counter-clockwise seen from outside the solid.
    std::vector<std::array<std::uint32_t, 3>> lateral;
    /// Inside triangles of either slice not covered by a kept tetrahedron:
    /// lower ones facing +z, upper ones facing -z. With them the border of
    /// lateral + caps is exactly the call's contours: lower contours
    /// counter-clockwise seen from above, upper ones clockwise.
    std::vector<std::array<std::uint32_t, 3>> caps;
    std::uint32_t removed_outside = 0;    ///< rule 1: over a triangle / edge outside the region
    std::uint32_t removed_non_solid = 0;  ///< rule 2: T12 not joining two kept fans
    std::uint32_t removed_no_t12 = 0;     ///< rule 3: components without a T12
    std::uint32_t removed_pinch = 0;      ///< rule 4: T12 breaking a manifold fan at a slice edge
};

/// Elimination (rules 1–4 of bg_surface.cpp, to a fixed point) and surface extraction.
[[nodiscard]] SlabSurface extract_slab_surface(const SliceTriangulation& lower,
                                               const SliceTriangulation& upper,
                                               const SlabTetrahedra& slab);

/// Invariant checker of a slab surface: every edge of lateral + caps is used
/// by exactly two of its triangles in opposite directions except the contour
/// edges (between an inside and an outside triangle, or an inside triangle
/// and the hull), each of which is used exactly once and in the direction
/// stated above. Returns the first violation, or "".
[[nodiscard]] std::string check_slab_surface(const SliceTriangulation& lower,
                                             const SliceTriangulation& upper,
                                             const SlabSurface& surface);

}  // namespace cmbg
