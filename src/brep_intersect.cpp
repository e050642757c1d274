// brep_intersect.cpp — exact self-intersection test of a triangle mesh
// (brep.hpp, find_self_intersections).
//
// Candidates: a hashed uniform grid. The cell edge is twice the mean
// bounding-box extent of the triangles, so a triangle covers a few cells and
// a cell holds a few triangles; (cell, triangle) entries are sorted by cell, and every
// pair in a cell whose boxes overlap is tested once: in the cell holding the
// lowest corner of the two boxes' intersection. Cell indices come from one
// monotone floating-point map, so closed boxes that overlap always share a
// cell; the grid only affects speed, never the answer.
//
// Threads (detail::find_self_intersections): the degeneracy tests, the
// entry fill, the sort and the pair tests run on contiguous ranges, each
// writing only its own slots; the grid size comes from a sequential sum and
// the cell runs are cut at run boundaries, so counts and listed pairs are the
// same for any thread count.
//
// Pair test, exact (orient3d, and orient2d on a coordinate-plane projection
// for coplanar cases). Corners are shared when their coordinates are equal.
//   - no shared corner: the closed triangles meet iff an edge of one meets
//     the other (true in the coplanar case as well);
//   - one shared corner v, T = (v, a, b), U = (v, c, d): they meet beyond v
//     iff segment ab meets U or segment cd meets T. (T ∩ U is star-shaped
//     from v; along a ray from v the shorter of the two chords ends on ab or
//     cd inside the other triangle.)
//   - a shared edge ab, T = (a, b, p), U = (a, b, q): beyond ab iff the two
//     are coplanar and p, q lie on the same side of ab;
//   - three shared corners: the same triangle twice, which counts.
#include <algorithm>
#include <cmath>

#include "brep_internal.hpp"
#include "parallel.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/predicates.hpp"

namespace cmbg {
namespace {

using detail::run_ranges;

/// Bits per axis of a packed cell key (3 * 21 = 63 bits).
constexpr int kCellBits = 21;
constexpr std::int64_t kCellsPerAxis = std::int64_t{1} << kCellBits;
/// Grid entries allowed per triangle on average: when a few huge triangles
/// would cover too many small cells, the cell is doubled until the total
/// fits (memory stays O(n); crowded cells then cost time instead).
constexpr double kMaxEntriesPerTriangle = 16.0;
/// Grid cell edge in mean triangle extents. Any cell size gives the same
/// pairs (each box-overlapping pair is tested once, in the cell of the
/// lowest corner of the boxes' intersection); 2 measured fastest on
/// reconstructed meshes and holds about 3 entries per triangle instead of 8.
constexpr double kCellPerMeanExtent = 2.0;
/// Found pairs kept before trimming to the kReportListed smallest.
constexpr std::size_t kPairBuffer = 1024;

/// A projection in which triangle abc keeps nonzero area (-1 if none: degenerate).
int good_projection(const Point3& a, const Point3& b, const Point3& c) {
    for (int drop = 2; drop >= 0; --drop)
        if (orient2d(detail::project(a, drop), detail::project(b, drop), detail::project(c, drop)) != Sign::Zero)
            return drop;
    return -1;
}

/// Whether the closed segments pq and rs of the plane meet.
bool segments_meet_2d(Point2 p, Point2 q, Point2 r, Point2 s) {
    const Sign o1 = orient2d(p, q, r), o2 = orient2d(p, q, s);
    const Sign o3 = orient2d(r, s, p), o4 = orient2d(r, s, q);
    if (o1 != Sign::Zero && o1 == o2) return false;
    if (o3 != Sign::Zero && o3 == o4) return false;
    if (o1 != Sign::Zero || o2 != Sign::Zero) return true;  // proper or touching crossing
    // Collinear: do the extents overlap? Compare along the dominant axis.
    const bool use_x = std::fabs(q.x - p.x) + std::fabs(s.x - r.x) >=
                       std::fabs(q.y - p.y) + std::fabs(s.y - r.y);
    const double a0 = use_x ? p.x : p.y, a1 = use_x ? q.x : q.y;
    const double b0 = use_x ? r.x : r.y, b1 = use_x ? s.x : s.y;
    return std::max(std::min(a0, a1), std::min(b0, b1)) <= std::min(std::max(a0, a1), std::max(b0, b1));
}

/// Whether p lies in the closed triangle abc (any orientation, nonzero area).
bool point_in_triangle_2d(Point2 p, Point2 a, Point2 b, Point2 c) {
    const int s1 = to_int(orient2d(a, b, p)), s2 = to_int(orient2d(b, c, p)),
              s3 = to_int(orient2d(c, a, p));
    const bool neg = s1 < 0 || s2 < 0 || s3 < 0, pos = s1 > 0 || s2 > 0 || s3 > 0;
    return !(neg && pos);
}

/// Whether the closed segment pq meets the closed triangle abc, all in one plane.
bool segment_meets_triangle_coplanar(const Point3& p, const Point3& q, const Point3& a,
                                     const Point3& b, const Point3& c) {
    const int d = good_projection(a, b, c);
    const Point2 p2 = detail::project(p, d), q2 = detail::project(q, d);
    const Point2 a2 = detail::project(a, d), b2 = detail::project(b, d), c2 = detail::project(c, d);
    return point_in_triangle_2d(p2, a2, b2, c2) || point_in_triangle_2d(q2, a2, b2, c2) ||
           segments_meet_2d(p2, q2, a2, b2) || segments_meet_2d(p2, q2, b2, c2) ||
           segments_meet_2d(p2, q2, c2, a2);
}

/// Whether the closed segment pq meets the closed triangle abc (nonzero area).
bool segment_meets_triangle(const Point3& p, const Point3& q, const Point3& a, const Point3& b,
                            const Point3& c) {
    const Sign op = orient3d(a, b, c, p), oq = orient3d(a, b, c, q);
    if (op != Sign::Zero && op == oq) return false;
    if (op == Sign::Zero && oq == Sign::Zero) return segment_meets_triangle_coplanar(p, q, a, b, c);
    // The line pq leaves the plane: it passes through the closed triangle
    // iff it is not strictly on opposite sides of two of the edges.
    const int s1 = to_int(orient3d(p, q, a, b)), s2 = to_int(orient3d(p, q, b, c)),
              s3 = to_int(orient3d(p, q, c, a));
    const bool neg = s1 < 0 || s2 < 0 || s3 < 0, pos = s1 > 0 || s2 > 0 || s3 > 0;
    return !(neg && pos);
}

/// Whether all of q0, q1, q2 lie strictly on one side of the plane abc.
bool strictly_one_side(const Point3& a, const Point3& b, const Point3& c, const Point3& q0,
                       const Point3& q1, const Point3& q2) {
    const Sign s = orient3d(a, b, c, q0);
    return s != Sign::Zero && orient3d(a, b, c, q1) == s && orient3d(a, b, c, q2) == s;
}

/// The exact pair test on corner positions (see the file comment).
bool pair_intersects(const Point3 (&t)[3], const Point3 (&u)[3]) {
    int shared = 0, ti[3] = {-1, -1, -1}, uj[3] = {-1, -1, -1};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (detail::point_same(t[i], u[j])) {
                ti[shared] = i;
                uj[shared] = j;
                ++shared;
            }
    if (shared >= 3) return true;
    if (shared == 2) {
        const Point3& a = t[ti[0]];
        const Point3& b = t[ti[1]];
        const Point3& p = t[3 - ti[0] - ti[1]];
        const Point3& q = u[3 - uj[0] - uj[1]];
        if (orient3d(a, b, p, q) != Sign::Zero) return false;
        const int d = good_projection(a, b, p);
        return orient2d(detail::project(a, d), detail::project(b, d), detail::project(p, d)) ==
               orient2d(detail::project(a, d), detail::project(b, d), detail::project(q, d));
    }
    if (shared == 1) {
        const int i = ti[0], j = uj[0];
        const Point3& a = t[(i + 1) % 3];
        const Point3& b = t[(i + 2) % 3];
        const Point3& c = u[(j + 1) % 3];
        const Point3& d = u[(j + 2) % 3];
        if (strictly_one_side(t[0], t[1], t[2], c, d, d)) return false;
        if (strictly_one_side(u[0], u[1], u[2], a, b, b)) return false;
        return segment_meets_triangle(a, b, u[0], u[1], u[2]) ||
               segment_meets_triangle(c, d, t[0], t[1], t[2]);
    }
    if (strictly_one_side(t[0], t[1], t[2], u[0], u[1], u[2])) return false;
    if (strictly_one_side(u[0], u[1], u[2], t[0], t[1], t[2])) return false;
    for (int i = 0; i < 3; ++i) {
        if (segment_meets_triangle(t[i], t[(i + 1) % 3], u[0], u[1], u[2])) return true;
        if (segment_meets_triangle(u[i], u[(i + 1) % 3], t[0], t[1], t[2])) return true;
    }
    return false;
}

/// Axis-aligned bounding box of a triangle.
struct Box3 {
    Point3 lo, hi;
};

/// The corner positions of triangle t.
void corners(const TriangleMesh& mesh, std::uint32_t t, Point3 (&out)[3]) {
    for (int i = 0; i < 3; ++i) out[i] = mesh.vertices[mesh.triangles[t][i]];
}

/// Maps coordinates to grid cells (monotone in each coordinate).
struct Grid {
    Point3 origin;
    double inv_cell = 1.0;

    /// Cell index of coordinate x along an axis starting at o (clamped).
    std::int64_t cell(double x, double o) const {
        const double c = std::floor((x - o) * inv_cell);
        if (!(c >= 0.0)) return 0;
        return c >= static_cast<double>(kCellsPerAxis - 1) ? kCellsPerAxis - 1
                                                           : static_cast<std::int64_t>(c);
    }
    /// The packed key of cell (i, j, k).
    std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t k) const {
        return (static_cast<std::uint64_t>(i) << (2 * kCellBits)) |
               (static_cast<std::uint64_t>(j) << kCellBits) | static_cast<std::uint64_t>(k);
    }
    /// The key of the cell holding p.
    std::uint64_t key_of(const Point3& p) const {
        return key(cell(p.x, origin.x), cell(p.y, origin.y), cell(p.z, origin.z));
    }
};

/// Keeps the kReportListed smallest pairs of a growing buffer.
void trim_pairs(std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
    std::sort(pairs.begin(), pairs.end());
    if (pairs.size() > kReportListed) pairs.resize(kReportListed);
}

/// One grid entry: a cell key and a triangle in it (sorted by key, then triangle).
struct Entry {
    std::uint64_t key;
    std::uint32_t tri;
    bool operator<(const Entry& o) const { return key < o.key || (key == o.key && tri < o.tri); }
};

/// Sorts v (distinct elements, so the result is unique) with up to
/// `threads` threads: blocks sorted in parallel, then merged pairwise.
void parallel_sort(std::vector<Entry>& v, unsigned threads) {
    const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, v.size() / 4096 + 1));
    std::vector<std::size_t> at(parts + 1);
    for (std::size_t p = 0; p <= parts; ++p) at[p] = v.size() * p / parts;
    run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t lo, std::size_t hi) {
        for (std::size_t p = lo; p < hi; ++p) std::sort(v.begin() + at[p], v.begin() + at[p + 1]);
    });
    for (std::size_t width = 1; width < parts; width *= 2)
        for (std::size_t p = 0; p + width < parts; p += 2 * width)
            std::inplace_merge(v.begin() + at[p], v.begin() + at[p + width],
                               v.begin() + at[std::min(parts, p + 2 * width)]);
}

/// Tests every overlapping pair of the cell runs in entries[lo, hi) (which
/// starts and ends at run boundaries), counting into rep.
void test_cells(const TriangleMesh& mesh, const Grid& grid, const std::vector<Box3>& boxes,
                const std::vector<Entry>& entries, std::size_t lo, std::size_t hi,
                SelfIntersectionReport& rep) {
    for (std::size_t run = lo; run < hi;) {
        std::size_t end = run;
        while (end < hi && entries[end].key == entries[run].key) ++end;
        for (std::size_t x = run; x < end; ++x) {
            const Box3& bt = boxes[entries[x].tri];
            for (std::size_t y = x + 1; y < end; ++y) {
                const Box3& bu = boxes[entries[y].tri];
                if (bt.lo.x > bu.hi.x || bu.lo.x > bt.hi.x || bt.lo.y > bu.hi.y ||
                    bu.lo.y > bt.hi.y || bt.lo.z > bu.hi.z || bu.lo.z > bt.hi.z)
                    continue;
                const Point3 low{std::max(bt.lo.x, bu.lo.x), std::max(bt.lo.y, bu.lo.y),
                                 std::max(bt.lo.z, bu.lo.z)};
                if (grid.key_of(low) != entries[run].key) continue;  // tested in another cell
                ++rep.candidate_pairs;
                const std::uint32_t t = entries[x].tri, u = entries[y].tri;
                if (!triangles_intersect(mesh, t, u)) continue;
                ++rep.intersecting_pairs;
                rep.first_pairs.emplace_back(std::min(t, u), std::max(t, u));
                if (rep.first_pairs.size() >= kPairBuffer) trim_pairs(rep.first_pairs);
            }
        }
        run = end;
    }
}

}  // namespace

bool triangles_intersect(const TriangleMesh& mesh, std::uint32_t t, std::uint32_t u) {
    Point3 pt[3], pu[3];
    corners(mesh, t, pt);
    corners(mesh, u, pu);
    return pair_intersects(pt, pu);
}

namespace detail {

SelfIntersectionReport find_self_intersections(const TriangleMesh& mesh, unsigned threads) {
    SelfIntersectionReport rep;
    rep.computed = true;
    const std::uint32_t nf = static_cast<std::uint32_t>(mesh.triangles.size());
    threads = std::max(1u, threads);

    // Boxes of the valid, non-degenerate triangles (the exact degeneracy
    // test is the costly part: in parallel, each range writing its own
    // slots); the extent sum stays sequential so the grid, and with it the
    // candidate count, is the same for any thread count.
    std::vector<Box3> boxes(nf);
    std::vector<std::uint8_t> usable(nf, 0);
    run_ranges(nf, threads, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t t = lo; t < hi; ++t) {
            bool ok = true;
            for (std::uint32_t v : mesh.triangles[t]) ok = ok && v < mesh.vertices.size();
            if (!ok || is_degenerate(mesh, static_cast<std::uint32_t>(t))) continue;
            Point3 p[3];
            corners(mesh, static_cast<std::uint32_t>(t), p);
            Box3& b = boxes[t];
            b.lo = {std::min({p[0].x, p[1].x, p[2].x}), std::min({p[0].y, p[1].y, p[2].y}),
                    std::min({p[0].z, p[1].z, p[2].z})};
            b.hi = {std::max({p[0].x, p[1].x, p[2].x}), std::max({p[0].y, p[1].y, p[2].y}),
                    std::max({p[0].z, p[1].z, p[2].z})};
            usable[t] = 1;
        }
    });
    std::vector<std::uint32_t> tris;  // valid, non-degenerate
    Box3 all{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
    double extent_sum = 0.0;
    for (std::uint32_t t = 0; t < nf; ++t) {
        if (!usable[t]) continue;
        const Box3& b = boxes[t];
        all.lo = {std::min(all.lo.x, b.lo.x), std::min(all.lo.y, b.lo.y), std::min(all.lo.z, b.lo.z)};
        all.hi = {std::max(all.hi.x, b.hi.x), std::max(all.hi.y, b.hi.y), std::max(all.hi.z, b.hi.z)};
        extent_sum += std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z});
        tris.push_back(t);
    }
    std::vector<std::uint8_t>().swap(usable);
    if (tris.size() < 2) return rep;

    Grid grid;
    grid.origin = all.lo;
    const double span = std::max({all.hi.x - all.lo.x, all.hi.y - all.lo.y, all.hi.z - all.lo.z});
    double cell = kCellPerMeanExtent * extent_sum / static_cast<double>(tris.size());
    cell = std::max(cell, span / static_cast<double>(kCellsPerAxis - 1));
    grid.inv_cell = cell > 0.0 && std::isfinite(1.0 / cell) ? 1.0 / cell : 1.0;
    auto cells_of = [&](std::uint32_t t) {
        const Box3& b = boxes[t];
        return static_cast<double>(grid.cell(b.hi.x, grid.origin.x) - grid.cell(b.lo.x, grid.origin.x) + 1) *
               static_cast<double>(grid.cell(b.hi.y, grid.origin.y) - grid.cell(b.lo.y, grid.origin.y) + 1) *
               static_cast<double>(grid.cell(b.hi.z, grid.origin.z) - grid.cell(b.lo.z, grid.origin.z) + 1);
    };
    double total = 0.0;
    for (;;) {  // ends: once every box spans at most 2 cells per axis, total <= 8 n
        total = 0.0;
        for (std::uint32_t t : tris) total += cells_of(t);
        if (total <= kMaxEntriesPerTriangle * static_cast<double>(tris.size())) break;
        grid.inv_cell *= 0.5;
    }

    // (cell, triangle) entries, filled by ranges of tris at offsets from a
    // prefix sum, then sorted: the same array for any thread count.
    std::vector<std::size_t> first(tris.size() + 1, 0);
    for (std::size_t i = 0; i < tris.size(); ++i)
        first[i + 1] = first[i] + static_cast<std::size_t>(cells_of(tris[i]));
    std::vector<Entry> entries(first.back());
    run_ranges(tris.size(), threads, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t x = lo; x < hi; ++x) {
            const std::uint32_t t = tris[x];
            const Box3& b = boxes[t];
            const std::int64_t i0 = grid.cell(b.lo.x, grid.origin.x), i1 = grid.cell(b.hi.x, grid.origin.x);
            const std::int64_t j0 = grid.cell(b.lo.y, grid.origin.y), j1 = grid.cell(b.hi.y, grid.origin.y);
            const std::int64_t k0 = grid.cell(b.lo.z, grid.origin.z), k1 = grid.cell(b.hi.z, grid.origin.z);
            std::size_t w = first[x];
            for (std::int64_t i = i0; i <= i1; ++i)
                for (std::int64_t j = j0; j <= j1; ++j)
                    for (std::int64_t k = k0; k <= k1; ++k) entries[w++] = {grid.key(i, j, k), t};
        }
    });
    std::vector<std::size_t>().swap(first);
    std::vector<std::uint32_t>().swap(tris);
    parallel_sort(entries, threads);

    // Runs of one cell, split at run boundaries into one block per thread;
    // each block counts and keeps its own smallest pairs, merged in order.
    std::vector<std::size_t> cut(threads + 1, entries.size());
    cut[0] = 0;
    for (unsigned b = 1; b < threads; ++b) {
        std::size_t c = std::max(cut[b - 1], entries.size() * b / threads);
        while (c > cut[b - 1] && c < entries.size() && entries[c].key == entries[c - 1].key) ++c;
        cut[b] = c;
    }
    std::vector<SelfIntersectionReport> part(threads);
    run_ranges(threads, threads, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t b = lo; b < hi; ++b)
            test_cells(mesh, grid, boxes, entries, cut[b], cut[b + 1], part[b]);
    });
    for (const SelfIntersectionReport& p : part) {
        rep.candidate_pairs += p.candidate_pairs;
        rep.intersecting_pairs += p.intersecting_pairs;
        rep.first_pairs.insert(rep.first_pairs.end(), p.first_pairs.begin(), p.first_pairs.end());
    }
    trim_pairs(rep.first_pairs);
    return rep;
}

}  // namespace detail

SelfIntersectionReport find_self_intersections(const TriangleMesh& mesh) {
    return detail::find_self_intersections(mesh, 1);
}

}  // namespace cmbg
