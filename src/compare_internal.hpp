// compare_internal.hpp — internals of compare() shared by its files:
// surface sampling and the nearest-triangle grid (compare_distance.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "cmbg/compare.hpp"

namespace cmbg::detail {

/// Area of triangle (a, b, c).
[[nodiscard]] double triangle_area(const Point3& a, const Point3& b, const Point3& c);

/// The mesh's vertices followed by count points drawn area-weighted (seeded splitmix64).
[[nodiscard]] std::vector<Point3> sample_surface(const TriangleMesh& mesh, std::uint32_t count,
                                                 std::uint64_t seed);

/// Nearest-triangle distance queries over one mesh (see compare_distance.cpp).
/// Keeps a reference to the mesh; not thread-safe (a per-query stamp array).
class TriangleGrid {
public:
    explicit TriangleGrid(const TriangleMesh& mesh);
    /// Distance from p to the nearest triangle (infinity for a mesh without triangles).
    [[nodiscard]] double nearest(const Point3& p);

private:
    static double coord(const Point3& p, int axis);
    void triangle_cells(const std::array<std::uint32_t, 3>& tri, int axis, int& a, int& b) const;
    std::size_t cell_index(int x, int y, int z) const;
    void visit(const Point3& p, std::size_t cell, double& best);

    const TriangleMesh& mesh_;
    double lo_[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
    double hi_[3] = {-std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()};
    double h_ = 1.0;
    int n_[3] = {1, 1, 1};
    std::vector<std::uint32_t> begin_;  ///< per cell + 1: CSR offsets into items_
    std::vector<std::uint32_t> items_;  ///< triangle indices grouped by cell
    std::vector<std::uint32_t> seen_;   ///< per triangle: the last query that tested it
    std::uint32_t query_ = 0;
};

struct DirectedDistance {
    double max = 0.0, mean = 0.0;
};

/// Max and mean over samples of the distance to target's surface.
[[nodiscard]] DirectedDistance directed_distance(const std::vector<Point3>& samples,
                                                 TriangleGrid& target);

}  // namespace cmbg::detail
