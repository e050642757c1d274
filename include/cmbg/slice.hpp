// slice.hpp — cutting a closed triangle mesh by parallel planes into a
// contour stack (the inverse of reconstruction: real meshes become test
// inputs, and the cross-sections between the planes become the ground truth
// a reconstruction never saw).
//
// Planes: with the mesh's extent [lo, hi] along the axis and N = count,
// plane k (0-based) is at lo + (k + 0.5) (hi - lo) / N (SliceOptions::mid =
// false), or, for the mid-planes between consecutive slices, at
// lo + (k + 1) (hi - lo) / N for k < N - 1 (mid = true). A plane that passes
// exactly through a vertex coordinate is moved up to the next representable
// double (std::nextafter towards +infinity), repeatedly, until no vertex lies
// on it; so every vertex is strictly above or below every plane (decided by
// exact comparison of doubles) and every crossing is proper: a crossed
// triangle has exactly two crossed edges.
//
// Linking: the segment of a crossed triangle joins the points on its two
// crossed edges; consecutive segments are linked through the mesh edge they
// share (the halfedge twins of brep.hpp), never by comparing coordinates.
// A crossed edge that does not have exactly two faces (a boundary or a
// non-manifold edge: the cross-section would be an open chain) is an error
// naming the plane and the edge's two vertices.
//
// Coordinate mapping (cyclic, so right-handed: slice x cross slice y = axis):
//   axis z: (x, y) = (x, y);  axis x: (x, y) = (y, z);  axis y: (x, y) = (z, x);
// the slice's z is the plane's coordinate along the axis. When the mesh is
// oriented outward, each contour runs counter-clockwise around the solid
// seen from +axis (holes clockwise); orientation is not needed downstream
// (forests re-derive it from nesting).
//
// Floating point only constructs the crossing points (linear interpolation
// along the edge from its lower to its upper endpoint, the same for both
// faces). Tiny triangles can produce consecutive equal points;
// normalize_and_validate removes them and reports it.
//
// Complexity: O(F log N + C) for F triangles, N planes and C crossings,
// plus O(V log V) to sort the vertex coordinates for the nudging; memory
// O(F + C).
#pragma once

#include <cstdint>

#include "cmbg/brep.hpp"
#include "cmbg/contour.hpp"
#include "cmbg/status.hpp"

namespace cmbg {

enum class SliceAxis : std::uint8_t { X, Y, Z };

/// Largest plane count slice_mesh accepts.
inline constexpr int kMaxSliceCount = 1 << 20;

struct SliceOptions {
    int count = 0;                ///< N, the number of slices (>= 1)
    SliceAxis axis = SliceAxis::Z;
    bool mid = false;             ///< the N - 1 mid-planes between the N slices instead
};

/// The plane heights (before nudging) that options give for the extent [lo, hi].
[[nodiscard]] std::vector<double> slice_heights(double lo, double hi, const SliceOptions& options);

/// Cuts a closed mesh into a stack of contours (see the file comment).
/// Errors: InvalidArgument for count out of [1, kMaxSliceCount] (mid: >= 2),
/// an empty or flat mesh, non-finite coordinates, an out-of-range index;
/// Unsupported for an open chain (a crossed edge without exactly two faces),
/// naming the plane (slice index) and the edge.
[[nodiscard]] Result<Stack> slice_mesh(const TriangleMesh& mesh, const SliceOptions& options);

/// Cuts a closed mesh at the given plane heights along axis (finite,
/// strictly increasing; each nudged off the vertices as above), e.g. another
/// mesh's mid-planes (compare.hpp). Same errors as slice_mesh; InvalidArgument
/// (naming the slice) for heights that are not finite or not increasing.
[[nodiscard]] Result<Stack> slice_mesh_at(const TriangleMesh& mesh,
                                          const std::vector<double>& heights, SliceAxis axis);

/// The stack's invariant: "" or the first violation — z strictly
/// increasing, every contour with at least 3 vertices, finite coordinates.
[[nodiscard]] std::string check_sliced(const Stack& stack);

}  // namespace cmbg
