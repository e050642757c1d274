// brep_intersect_grid.hpp — the grid and the bands of the self-intersection
// test (not installed): the pieces shared by brep_intersect_plan.cpp, which
// fixes the grid and cuts its cell layers into bands, and brep_intersect.cpp,
// which sorts each band's (cell, triangle) entries and tests the pairs; and
// the pair test's view of a triangle (brep_intersect_pair.cpp), made once
// per triangle and band instead of once per candidate pair.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "brep_internal.hpp"
#include "cmbg/brep.hpp"

namespace cmbg::detail::selfx {

/// Bits per axis of a cell index (3 * 21 = 63 bits of key at most).
inline constexpr int kCellBits = 21;
inline constexpr std::int64_t kCellsPerAxis = std::int64_t{1} << kCellBits;

/// Axis-aligned bounding box of a triangle, per axis (0 = x, 1 = y, 2 = z).
struct Box3 {
    double lo[3], hi[3];
};

/// The grid cells (per axis) of a box's corners.
struct CellBox {
    std::int32_t lo[3], hi[3];
};

/// Coordinate `axis` of p (0 = x, 1 = y, 2 = z).
inline double coord(const Point3& p, int axis) { return axis == 0 ? p.x : (axis == 1 ? p.y : p.z); }

/// The box of triangle t (whose indices are valid). The lowest and highest
/// of three as std::min({...}) and std::max({...}) take them (the first
/// strictly smaller or larger value wins, NaNs included), on values: GCC
/// inlines it at every call and keeps it in registers (the initializer-list
/// form was not inlined everywhere; pairwise std::min on references was
/// inlined but made the plan's passes 25 % slower on syn1, with fewer
/// instructions).
inline Box3 box_of(const TriangleMesh& mesh, std::uint32_t t) {
    const Point3& p = mesh.vertices[mesh.triangles[t][0]];
    const Point3& q = mesh.vertices[mesh.triangles[t][1]];
    const Point3& r = mesh.vertices[mesh.triangles[t][2]];
    auto lo = [](double a, double b, double c) {
        double m = a;
        if (b < m) m = b;
        if (c < m) m = c;
        return m;
    };
    auto hi = [](double a, double b, double c) {
        double m = a;
        if (m < b) m = b;
        if (m < c) m = c;
        return m;
    };
    return {{lo(p.x, q.x, r.x), lo(p.y, q.y, r.y), lo(p.z, q.z, r.z)},
            {hi(p.x, q.x, r.x), hi(p.y, q.y, r.y), hi(p.z, q.z, r.z)}};
}

/// Maps coordinates to grid cells (monotone in each coordinate).
struct Grid {
    double origin[3] = {0.0, 0.0, 0.0};
    double inv_cell = 1.0;
    std::int64_t n[3] = {1, 1, 1};  ///< cells spanned per axis
    int band = 2, a = 0, b = 1;     ///< the banded axis and the other two

    /// Cell index of coordinate x along axis `axis`: floor((x - origin) /
    /// cell), clamped to [0, kCellsPerAxis - 1] (NaN to 0); the cast
    /// truncates, which is floor on the non-negative values it sees.
    std::int32_t cell(double x, int axis) const {
        const double c = (x - origin[axis]) * inv_cell;
        if (!(c >= 0.0)) return 0;
        return c >= static_cast<double>(kCellsPerAxis - 1) ? static_cast<std::int32_t>(kCellsPerAxis - 1)
                                                           : static_cast<std::int32_t>(c);
    }
    /// The cells of box x's corners.
    CellBox cells(const Box3& x) const {
        return {{cell(x.lo[0], 0), cell(x.lo[1], 1), cell(x.lo[2], 2)},
                {cell(x.hi[0], 0), cell(x.hi[1], 1), cell(x.hi[2], 2)}};
    }
};

/// Bits needed to number values 0 .. count - 1.
inline int bits_for(std::uint64_t count) {
    int bits = 0;
    while (bits < 64 && (count - 1) >> bits) ++bits;
    return bits;
}

/// The bands: their first layers (then the layer count), entries and
/// triangle lists (triangles of band b: tris[first[b], first[b + 1]),
/// ascending).
struct BandPlan {
    std::vector<std::int32_t> k0;
    std::vector<std::uint64_t> ne;
    std::vector<std::size_t> first;
    std::vector<std::uint32_t> tris;

    /// Bytes held.
    std::size_t bytes() const {
        return k0.capacity() * sizeof(std::int32_t) + ne.capacity() * sizeof(std::uint64_t) +
               first.capacity() * sizeof(std::size_t) + tris.capacity() * sizeof(std::uint32_t);
    }
};

/// What the test needs before its bands: the grid, the band plan, and
/// whether two or more triangles are usable (valid and of nonzero area).
struct GridPlan {
    Grid grid;
    BandPlan plan;
    bool testable = false;  ///< at least two usable triangles
};

/// Fixes the grid (cell size from the mean triangle extent, coarsened
/// until the entries fit) and cuts its layers into bands of about
/// band_entries entries, on up to `threads` threads; records the bytes it
/// held and the lists' bytes in stats. The same plan for any thread count.
[[nodiscard]] GridPlan plan_grid(const TriangleMesh& mesh, unsigned threads, std::size_t band_entries,
                                 SelfIntersectionStats& stats);

/// A triangle as the pair test reads it: its corners and its plane, for a
/// filtered orient3d(p0, p1, p2, d) against many points d (plane_side).
struct PairTriangle {
    Point3 p[3];
    double n[3];     ///< (p1 - p0) x (p2 - p0), rounded: the minors of rows p1 - p0, p2 - p0
    double perm[3];  ///< per minor, the sum of its two products' magnitudes (the filter's permanent)
    std::uint64_t xkey[3];  ///< coord_key of each corner's x
    bool nan = false;       ///< some coordinate is a NaN (then y and z are compared by coord_key too)
};

/// An integer equal for two coordinates iff they are the same in the sense
/// of point_same (-0 == +0; a NaN equals only the same NaN bits): the bits,
/// with both zeros folded to 0.
inline std::uint64_t coord_key(double x) {
    if (x == 0.0) return 0;
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

/// Makes t the PairTriangle of corners a, b, c (in place).
void prepare_pair_triangle(const Point3& a, const Point3& b, const Point3& c, PairTriangle& t);

/// The PairTriangle of corners a, b, c.
[[nodiscard]] PairTriangle make_pair_triangle(const Point3& a, const Point3& b, const Point3& c);

/// orient3d(t.p[0], t.p[1], t.p[2], d) as an int (the same sign, exactly):
/// a filter with the cached minors, else the full predicate.
[[nodiscard]] int plane_side(const PairTriangle& t, const Point3& d);

/// The exact pair test (detail::corners_intersect) on prepared triangles.
[[nodiscard]] bool pair_intersect(const PairTriangle& t, const PairTriangle& u);

}  // namespace cmbg::detail::selfx
