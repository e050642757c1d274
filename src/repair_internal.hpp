// repair_internal.hpp — internal: the planar graph of one slice's touching
// contours (repair_graph.cpp) consumed by the loop re-tracing
// (repair_touching.cpp). See repair.hpp for the method.
//
// Conventions: points are the slice's distinct vertex positions (id = rank
// in lexicographic order). The graph holds only the contours marked
// touched; every undirected edge appears once (odd multiplicity). The
// adjacency is CSR: the neighbours of point p are nbr[offset[p] ..
// offset[p + 1]) in counter-clockwise order starting from the direction +x;
// position h in nbr is also the id of the half-edge p -> nbr[h].
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cmbg/contour.hpp"

namespace cmbg::detail {

/// Where a point first occurs in the input: contour and vertex index.
struct Occurrence {
    std::uint32_t contour = kNone, vertex = kNone;
};

/// A repair event found while building the graph, for the report.
struct GraphNote {
    Occurrence at;       ///< input place (contour, vertex)
    std::string message;
};

struct TouchGraph {
    std::vector<Point2> points;             ///< distinct points, lexicographic
    std::vector<Occurrence> first;          ///< first occurrence of each point
    std::vector<std::uint32_t> line;        ///< source line of each point (0 unknown)
    std::vector<bool> contour_touched;      ///< per input contour
    std::vector<std::uint32_t> offset, nbr; ///< CCW adjacency (CSR)
    std::vector<std::uint32_t> twin;        ///< half-edge -> reverse half-edge
    std::vector<std::uint32_t> face;        ///< half-edge -> face walk (face on its left)
    /// Points where touching happened (shared or on an edge), each with the
    /// input contours meeting there (sorted, unique).
    std::vector<std::uint32_t> touch_points;
    std::vector<std::vector<std::uint32_t>> touch_contours;
    std::vector<GraphNote> channels;        ///< cancelled coincident edge pieces
    bool consistent = true;                 ///< false: give up (e.g. crossing input)

    [[nodiscard]] std::uint32_t degree(std::uint32_t p) const { return offset[p + 1] - offset[p]; }
};

/// Builds the graph of the slice's touching contours; an empty
/// contour_touched (all false) when nothing touches. Precondition: finite
/// coordinates, every contour with >= 3 distinct, non-collinear vertices.
[[nodiscard]] TouchGraph build_touch_graph(const Slice& slice);

}  // namespace cmbg::detail
