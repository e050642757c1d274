// delaunay_kernel.hpp — private to the delaunay module: the incremental
// Delaunay kernel shared by point-set triangulation (delaunay_build.cpp) and
// conforming subdivision (delaunay_conform.cpp).
//
// During construction the triangulation is closed into a topological sphere
// by ghost triangles: every hull edge u -> v of the real triangulation (real
// interior on its left) has a twin v -> u in the ghost triangle (v, u, G),
// G = kGhost a symbolic vertex at infinity. A ghost triangle (x, y, G)
// "contains" the points strictly left of x -> y (outside the hull, seeing
// that edge), and its "circumcircle" is that open half-plane. So every
// halfedge has a twin, a point outside the hull is inserted by splitting a
// ghost triangle, and wrapping the hull around it is plain Lawson flipping.
// finish() drops the ghosts and compacts the arrays.
//
// Locality: the kernel works on LOCAL vertex numbers (insertion order) with
// its own copy of the coordinates, so that consecutive insertions along the
// Hilbert curve touch neighbouring memory; the caller's ids (gid_) are kept
// for the symbolic perturbation and for the output. This alone halves the
// time for 10^6 random points against indexing the caller's array.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "cmbg/delaunay.hpp"

namespace cmbg {
namespace detail {

/// Filters of orient2d and incircle for points of one box (a static
/// filter, as CGAL's): with D the larger rounded side of the box, every
/// rounded coordinate difference of two points in it is at most D, so the
/// permanents that orient2d's and incircle's filters compute are at most
/// 2 D^2 and 12 D^4 (each step of the permanent's evaluation rounded
/// monotonically from these maxima, see set()), and their error bounds
/// times those maxima bound the error of any call in the box: when the
/// determinant exceeds that, its sign is certain without the permanent.
/// The underflow terms are bounded the same way (the filters' "mass" at
/// most 1 + 12 D^2 rounded upwards the same way). Otherwise (or when the
/// box is too large, too small or not finite) the bound is infinite and
/// every call takes the full filter. Only decides what the full filter
/// would decide (the same signs, never a tie).
struct BoxFilter {
    static constexpr double kInfinity = std::numeric_limits<double>::infinity();
    double orient2d_err = kInfinity;
    double incircle_err = kInfinity;

    /// Bounds for points in box.
    void set(const Box2& box);
    /// orient2d(a, b, c) for a, b, c in the box.
    [[nodiscard]] Sign orient2d(Point2 a, Point2 b, Point2 c, PredicateCounters* counters) const {
        const double detleft = (a.x - c.x) * (b.y - c.y);
        const double detright = (a.y - c.y) * (b.x - c.x);
        const double det = detleft - detright;
        if (det > orient2d_err || -det > orient2d_err) {
            if (counters) ++counters->orient2d_calls;
            return det > 0 ? Sign::Positive : Sign::Negative;
        }
        return cmbg::orient2d(a, b, c, counters);
    }
    /// dot2d(a, b, c) for a, b, c in the box: two products of coordinate
    /// differences and their sum, orient2d's evaluation up to the sign of
    /// one product, so orient2d's bound holds (as predicates.cpp's dot2d
    /// uses orient2d's filter).
    [[nodiscard]] Sign dot2d(Point2 a, Point2 b, Point2 c, PredicateCounters* counters) const {
        const double l = (a.x - c.x) * (b.x - c.x);
        const double r = (a.y - c.y) * (b.y - c.y);
        const double det = l + r;
        if (det > orient2d_err || -det > orient2d_err) {
            if (counters) ++counters->orient2d_calls;
            return det > 0 ? Sign::Positive : Sign::Negative;
        }
        return cmbg::dot2d(a, b, c, counters);
    }
    /// incircle(a, b, c, d) for a, b, c, d in the box.
    [[nodiscard]] Sign incircle(Point2 a, Point2 b, Point2 c, Point2 d, PredicateCounters* counters) const {
        const double adx = a.x - d.x, ady = a.y - d.y;
        const double bdx = b.x - d.x, bdy = b.y - d.y;
        const double cdx = c.x - d.x, cdy = c.y - d.y;
        const double alift = adx * adx + ady * ady;
        const double blift = bdx * bdx + bdy * bdy;
        const double clift = cdx * cdx + cdy * cdy;
        const double det = alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
                           clift * (adx * bdy - bdx * ady);
        if (det > incircle_err || -det > incircle_err) {
            if (counters) ++counters->incircle_calls;
            return det > 0 ? Sign::Positive : Sign::Negative;
        }
        return cmbg::incircle(a, b, c, d, counters);
    }
};

/// The symbolic vertex at infinity of the ghost triangles.
inline constexpr VertexIndex kGhost = 0xfffffffeu;

/// What insert() did with a point.
struct InsertResult {
    bool inserted = false;
    VertexIndex duplicate_of = kNone;  ///< when not inserted: the equal vertex
};

/// Incremental Delaunay triangulation with ghost triangles (see above).
class DelaunayKernel {
public:
    /// point_count: the size of the caller's id space (vertex_edge of the
    /// result); tracking: keep vertex_edge and removed edges up to date and
    /// allow find_edge (conforming mode).
    DelaunayKernel(std::size_t point_count, bool tracking);

    /// Starts from the first three non-collinear points of order (duplicates
    /// of order[0] before them are merged); the rest of order, including the
    /// skipped points, is inserted afterwards. Returns false (and leaves the
    /// kernel empty) when all points are collinear or equal.
    bool build(const std::vector<Point2>& points, const std::vector<VertexIndex>& order);

    /// Starts from a finished triangulation dt of points (caller ids =
    /// indices into points, every point a vertex, at least one triangle):
    /// takes over dt's arrays and closes the hull with ghost triangles, so
    /// that insert() continues where the build that made dt stopped. O(n).
    void adopt(const std::vector<Point2>& points, Triangulation&& dt);

    /// Inserts the caller's vertex v at p; the walk starts in the triangle of
    /// halfedge hint (kNone: the last created triangle).
    InsertResult insert(VertexIndex v, Point2 p, HalfedgeIndex hint = kNone);

    /// The halfedge a -> b (caller ids), or kNone. Tracking mode only.
    [[nodiscard]] HalfedgeIndex find_edge(VertexIndex a, VertexIndex b) const;
    /// A halfedge leaving caller vertex v (kNone if not a vertex). Tracking.
    [[nodiscard]] HalfedgeIndex edge_of(VertexIndex v) const {
        if (v >= lid_.size() || lid_[v] == kNone) return kNone;
        return vertex_edge_[lid_[v]];
    }
    /// Caller id of the vertex where halfedge e starts (kGhost for the ghost).
    [[nodiscard]] VertexIndex vertex(HalfedgeIndex e) const { return tri_[e] == kGhost ? kGhost : gid_[tri_[e]]; }
    [[nodiscard]] HalfedgeIndex twin(HalfedgeIndex e) const { return twin_[e]; }

    /// What the walk along a missing segment found.
    struct Crossing {
        VertexIndex encroacher = kNone;  ///< vertex seeing ab under the largest angle
        VertexIndex on_segment = kNone;  ///< a vertex exactly on the open segment ab
        VertexIndex cross_a = kNone, cross_b = kNone;  ///< a crossed edge that is constrained
    };

    /// For a segment a -> b that is not an edge (tracking mode): walks the
    /// triangles it crosses. Stops early at a vertex exactly on the open
    /// segment, or at a crossed edge u-w with next[u] == w or next[w] == u
    /// (caller ids: two contour subsegments cross). Otherwise returns the
    /// vertex of the crossed triangles that sees ab under the largest angle
    /// (the strongest encroacher).
    [[nodiscard]] Crossing walk_segment(VertexIndex a, VertexIndex b, const std::vector<VertexIndex>& next);

    /// Appends the edges opposite v in the triangles around v (pairs of
    /// caller ids, ghost edges skipped): the edges whose triangles v's
    /// insertion changed. Tracking mode.
    void link_edges(VertexIndex v, std::vector<VertexIndex>& out) const;

    /// Edges removed by the last insert (pairs of caller ids), tracking mode
    /// unless switched off.
    [[nodiscard]] const std::vector<VertexIndex>& removed_edges() const { return removed_; }
    /// Whether insert() lists the edges it removes (default: in tracking mode).
    void record_removed(bool on) { record_removed_ = on && track_; }

    /// Moves the real triangles into out (compacted, hull and vertex_edge
    /// filled); the kernel is empty afterwards.
    void finish(Triangulation& out);

    DelaunayCounters counters;
    std::vector<Duplicate> duplicates;

private:
    [[nodiscard]] bool is_ghost(TriangleIndex t) const {
        return tri_[3 * t] == kGhost || tri_[3 * t + 1] == kGhost || tri_[3 * t + 2] == kGhost;
    }
    /// Appends triangle (a, b, c) with no twins yet. The arrays are kept at their capacity and used_
    /// counts the halfedges in use, so that a new triangle is three stores
    /// instead of six push_backs (split_triangle makes two per point).
    TriangleIndex new_triangle(VertexIndex a, VertexIndex b, VertexIndex c) {
        if (used_ + 3 > tri_.size()) grow();
        const auto t = static_cast<TriangleIndex>(used_ / 3);
        VertexIndex* v = tri_.data() + used_;
        v[0] = a;
        v[1] = b;
        v[2] = c;
        HalfedgeIndex* h = twin_.data() + used_;
        h[0] = h[1] = h[2] = kNone;
        used_ += 3;
        return t;
    }
    /// Appends k triangles whose slots the caller fills (vertices and twins).
    TriangleIndex add_triangles(std::size_t k) {
        while (used_ + 3 * k > tri_.size()) grow();
        const auto t = static_cast<TriangleIndex>(used_ / 3);
        used_ += 3 * k;
        return t;
    }
    /// Doubles the arrays (at least 24 halfedges).
    void grow();
    void link(HalfedgeIndex a, HalfedgeIndex b) {
        twin_[a] = b;
        twin_[b] = a;
    }
    void set_vertex_edge(VertexIndex v, HalfedgeIndex e) {
        if (track_ && v != kGhost) vertex_edge_[v] = e;
    }
    /// Grows box_ (and filter_) to hold p.
    void cover(Point2 p) {
        if (box_.contains(p)) return;
        box_.add(p);
        filter_.set(box_);
    }
    /// Appends a local vertex for caller id v (inline: once per insertion).
    VertexIndex add_local(VertexIndex v, Point2 p) {
        const auto l = static_cast<VertexIndex>(pts_.size());
        pts_.push_back(p);
        gid_.push_back(v);
        if (v >= point_count_) point_count_ = static_cast<std::size_t>(v) + 1;
        if (track_) {
            if (lid_.size() <= v) lid_.resize(v + 1, kNone);
            lid_[v] = l;
            vertex_edge_.push_back(kNone);
        }
        return l;
    }
    /// The split and the flips of an insertion at `at` (a triangle's first
    /// halfedge, or the halfedge p lies on), with or without the tracking
    /// (kTrack == track_: no per-flip test of the mode).
    template <bool kTrack>
    void place(bool on_edge, HalfedgeIndex at, VertexIndex p);
    /// Each returns how many edges it queued (the first n pairs of stack_).
    template <bool kTrack>
    std::size_t split_triangle(TriangleIndex t, VertexIndex p);
    template <bool kTrack>
    std::size_t split_edge(HalfedgeIndex e, VertexIndex p);
    /// Lawson flips from the `queued` edges in stack_ (apex p each).
    template <bool kTrack>
    void legalize(VertexIndex p, std::size_t queued);
    /// Lawson's test of legalize() for T2 = (b, a, q) and apex p when the
    /// box filter leaves it undecided: a or b the ghost (orient2d), else
    /// incircle.
    [[nodiscard]] bool must_flip_hull(VertexIndex a, VertexIndex b, VertexIndex q, VertexIndex p);
    [[nodiscard]] bool must_flip_exact(VertexIndex a, VertexIndex b, VertexIndex q, VertexIndex p);

    std::size_t point_count_;
    bool track_;
    bool record_removed_;
    std::vector<Point2> pts_;   ///< local vertex -> coordinates
    std::vector<VertexIndex> gid_; ///< local vertex -> caller id (perturbation index)
    std::vector<VertexIndex> lid_; ///< caller id -> local vertex (tracking mode)
    std::vector<VertexIndex> tri_;     ///< [0, used_): 3 per triangle; sized to capacity
    std::vector<HalfedgeIndex> twin_;  ///< same size as tri_
    std::size_t used_ = 0;             ///< halfedges in use
    std::vector<HalfedgeIndex> vertex_edge_;
    std::vector<HalfedgeIndex> stack_;  ///< legalize's queue: (halfedge, next) pairs; sized to capacity
    std::vector<VertexIndex> removed_;
    TriangleIndex last_ = kNone;
    Box2 box_;         ///< holds every point the predicates see (pts_ and the point being inserted)
    BoxFilter filter_;  ///< for box_
};

/// Arrays at least this large are worth transparent huge pages.
constexpr std::size_t kHugePageMinBytes = std::size_t{8} << 20;
/// Transparent huge page size on x86-64 and arm64 Linux.
constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

/// Asks the kernel for transparent huge pages under a reserved but not yet
/// touched vector buffer: the kernel's arrays are accessed all over, and
/// with 4 KiB pages the TLB misses and page faults cost a fifth of the run
/// for 10^6 points. Only a hint (ignored where unsupported); no effect on
/// results.
template <class T>
inline void advise_huge_pages(const std::vector<T>& v) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const std::size_t bytes = v.capacity() * sizeof(T);
    if (bytes < kHugePageMinBytes) return;
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t first = (begin + kHugePageBytes - 1) & ~(kHugePageBytes - 1);
    const std::uintptr_t last = (begin + bytes) & ~(kHugePageBytes - 1);
    if (last > first) (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
    (void)v;
#endif
}


/// locate_triangle (delaunay.hpp) with orient(a, b, c) as orient2d: the
/// same visibility walk for any orient that gives orient2d's signs (e.g. a
/// BoxFilter's over a box holding the points and p), so the same answer.
template <class Orient>
[[nodiscard]] TriangleIndex locate_with(const std::vector<Point2>& points, const Triangulation& dt, Point2 p,
                                        TriangleIndex hint, Orient orient) {
    const std::size_t nt = dt.triangle_count();
    if (nt == 0) return kNone;
    TriangleIndex t = hint < nt ? hint : 0;
    HalfedgeIndex entry = kNone;
    // A walk in a Delaunay triangulation never cycles; the bound only
    // guards against a corrupted triangulation.
    for (std::size_t steps = 0; steps <= nt; ++steps) {
        bool moved = false;
        for (int k = 0; k < 3; ++k) {
            const HalfedgeIndex e = 3 * t + k;
            if (e == entry) continue;
            if (orient(points[dt.triangles[e]], points[dt.triangles[next_halfedge(e)]], p) == Sign::Negative) {
                if (dt.halfedges[e] == kNone) return kNone;  // beyond a hull edge
                entry = dt.halfedges[e];
                t = triangle_of(entry);
                moved = true;
                break;
            }
        }
        if (!moved) return t;
    }
    return kNone;
}

/// Ids of points in insertion order: BRIO rounds, each sorted along a
/// Hilbert curve over the bounding box (ties by id), for short walks.
[[nodiscard]] std::vector<VertexIndex> insertion_order(const std::vector<Point2>& points,
                                                  std::vector<VertexIndex> ids);

}  // namespace detail
}  // namespace cmbg
