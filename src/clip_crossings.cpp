// clip_crossings.cpp — phase 1 of the clipper (see clip.hpp): which edge of
// one region meets which edge of the other, and how.
//
// Candidate pairs come from a sparse uniform grid over the common bounding
// box of the two regions (only there can edges of both meet). The cell side
// is the mean extent of the edges involved, so a typical edge touches O(1)
// cells; an edge is registered in every cell its segment passes through
// (column by column), not in every cell of its box, so a long diagonal edge
// costs O(length / cell) entries. Entries are (cell, edge) pairs sorted by
// cell — no dense array, memory O(entries). Within each cell the edges of
// side A are paired with those of side B (box test first); pairs are then
// sorted and made unique. The grid only proposes pairs: the cell
// computation is in floating point but deliberately conservative (a margin
// of kGridMargin cells on every side), and every proposed pair is decided by
// exact orient2d signs in classify_pair.
//
// Small inputs (up to kSweepMaxEdges edges; the mapping asks for the
// overlaps of many regions of a few hundred vertices, where setting up the
// grid cost more than the exact tests) sweep the edge boxes by their left
// ends instead and propose exactly the pairs of boxes that meet. Either set
// holds every pair of edges with a common point, and classify_pair adds
// nothing for the others, so the arrangement does not depend on the path.
#include <algorithm>
#include <cassert>
#include <cmath>

#include "clip_internal.hpp"

namespace cmbg::detail::clip {
namespace {

/// At most this many cells per axis, so that a cell key fits 64 bits and a
/// region with one huge edge among tiny ones does not make the grid explode.
constexpr double kMaxCellsPerAxis = 1 << 20;
/// Cells are never smaller than this fraction of the largest coordinate
/// magnitude: keeps the conservative margin below far above rounding error.
constexpr double kMinCellRelative = 0x1p-40;
/// Margin (in cells) added around each edge's cell span: floating-point
/// errors of the span computation are below 2^-40 cells, so an edge is never
/// left out of a cell it touches.
constexpr double kGridMargin = 1.0 / 64.0;
/// Up to this many edges (both sides together) candidate_pairs sweeps the
/// edge boxes instead of building the grid (see clip_internal.hpp).
constexpr std::size_t kSweepMaxEdges = 1024;

/// One grid entry: a cell and an edge of one side (side in the top bit).
struct Entry {
    std::uint64_t cell;
    Index tagged_edge;
};
constexpr Index kSideBit = 0x80000000u;

struct Grid {
    Point2 origin;
    double cell = 1.0;
    std::int64_t nx = 1, ny = 1;

    /// Column of x, clamped to the grid.
    [[nodiscard]] std::int64_t col(double x) const {
        const double c = std::floor((x - origin.x) / cell);
        return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::max(c, -1.0)), 0, nx - 1);
    }
    /// Row of y, clamped to the grid.
    [[nodiscard]] std::int64_t row(double y) const {
        const double c = std::floor((y - origin.y) / cell);
        return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::max(c, -1.0)), 0, ny - 1);
    }
};

/// Intersection of two boxes (empty when they miss).
Box2 intersection(const Box2& a, const Box2& b) {
    Box2 r;
    r.lo = {std::max(a.lo.x, b.lo.x), std::max(a.lo.y, b.lo.y)};
    r.hi = {std::min(a.hi.x, b.hi.x), std::min(a.hi.y, b.hi.y)};
    return r;
}

/// Bounding box of edge e.
Box2 edge_box(const RingSet& r, Index e) {
    Box2 b;
    b.add(r.pts[e]);
    b.add(r.pts[r.next(e)]);
    return b;
}

/// Do two closed boxes share a point?
bool boxes_meet(const Box2& a, const Box2& b) {
    return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y;
}

/// Appends the cells the part of edge e inside `clip` passes through.
void register_edge(const RingSet& r, Index e, Index tag, const Box2& clip, const Grid& g,
                   std::vector<Entry>& out) {
    const Point2 p = r.pts[e], q = r.pts[r.next(e)];
    const Box2 b = intersection(edge_box(r, e), clip);
    if (b.empty()) return;
    const double margin = kGridMargin * g.cell;
    const std::int64_t c0 = g.col(b.lo.x - margin), c1 = g.col(b.hi.x + margin);
    for (std::int64_t c = c0; c <= c1; ++c) {
        double ylo = b.lo.y, yhi = b.hi.y;
        if (p.x != q.x) {
            // y of the edge's line at the column's sides (widened by the margin).
            const double xl = std::max(b.lo.x, g.origin.x + static_cast<double>(c) * g.cell) - margin;
            const double xr =
                std::min(b.hi.x, g.origin.x + static_cast<double>(c + 1) * g.cell) + margin;
            const double slope = (q.y - p.y) / (q.x - p.x);
            const double y1 = p.y + (xl - p.x) * slope, y2 = p.y + (xr - p.x) * slope;
            ylo = std::max(ylo, std::min(y1, y2) - margin);
            yhi = std::min(yhi, std::max(y1, y2) + margin);
            if (ylo > yhi) {  // the widened column missed the clipped edge: keep the box span
                ylo = b.lo.y;
                yhi = b.hi.y;
            }
        }
        const std::int64_t r0 = g.row(ylo - margin), r1 = g.row(yhi + margin);
        for (std::int64_t rr = r0; rr <= r1; ++rr)
            out.push_back({static_cast<std::uint64_t>(c * g.ny + rr), e | tag});
    }
}

}  // namespace

RingSet flatten(Polys region) {
    RingSet r;
    std::size_t total = 0, rings = 0;
    for (const PolygonWithHoles& poly : region) {
        total += poly.outer.size();
        rings += 1 + poly.holes.size();
        for (const Ring& h : poly.holes) total += h.size();
    }
    r.pts.reserve(total);
    r.ring_of.reserve(total);
    r.ring_begin.reserve(rings + 1);
    r.ring_begin.push_back(0);
    auto add = [&r](const Ring& ring) {
        const Index id = r.rings();
        for (std::size_t i = 0; i < ring.size(); ++i)
            assert(ring[i] != ring[(i + 1) % ring.size()]);  // no zero-length edge
        for (const Point2& p : ring) {
            r.pts.push_back(p);
            r.ring_of.push_back(id);
            r.box.add(p);
        }
        r.ring_begin.push_back(static_cast<Index>(r.pts.size()));
    };
    for (const PolygonWithHoles& poly : region) {
        assert(poly.outer.size() >= 3 && ring_orientation(poly.outer) == Sign::Positive);
        add(poly.outer);
        for (const Ring& h : poly.holes) {
            assert(h.size() >= 3 && ring_orientation(h) == Sign::Negative);
            add(h);
        }
    }
    assert(r.pts.size() < kSideBit);
    return r;
}

std::vector<std::uint64_t> candidate_pairs(const RingSet& a, const RingSet& b) {
    if (a.pts.size() + b.pts.size() <= kSweepMaxEdges) return candidate_pairs_sweep(a, b);
    return candidate_pairs_grid(a, b);
}

std::vector<std::uint64_t> candidate_pairs_sweep(const RingSet& a, const RingSet& b) {
    std::vector<std::uint64_t> pairs;
    const Box2 common = intersection(a.box, b.box);
    if (common.empty()) return pairs;
    // Per side: every edge's box, and the edges whose box reaches the common
    // box (only those can meet a box of the other side) by left end.
    struct Start {
        double x;
        Index edge;
    };
    std::vector<Box2> boxes[2];
    std::vector<Start> starts[2];
    const RingSet* sides[2] = {&a, &b};
    for (int s = 0; s < 2; ++s) {
        const RingSet& r = *sides[s];
        boxes[s].resize(r.pts.size());
        starts[s].reserve(r.pts.size());
        for (Index ring = 0; ring < r.rings(); ++ring)
            for (Index e = r.ring_begin[ring]; e < r.ring_begin[ring + 1]; ++e) {
                Box2& eb = boxes[s][e];
                eb.add(r.pts[e]);
                eb.add(r.pts[e + 1 < r.ring_begin[ring + 1] ? e + 1 : r.ring_begin[ring]]);
                if (boxes_meet(eb, common)) starts[s].push_back({eb.lo.x, e});
            }
        std::sort(starts[s].begin(), starts[s].end(), [](const Start& x, const Start& y) {
            return x.x < y.x || (x.x == y.x && x.edge < y.edge);
        });
    }
    // Merge both lists by left end; a box entering meets, of the other
    // side's active boxes (entered, right end not left of this left end),
    // those whose y ranges overlap. A box whose right end is left of the
    // current left end can meet no later box: it leaves.
    std::vector<Index> active[2];  // edges
    std::size_t next[2] = {0, 0};
    while (next[0] < starts[0].size() || next[1] < starts[1].size()) {
        const int s = next[1] >= starts[1].size() ||
                              (next[0] < starts[0].size() && starts[0][next[0]].x <= starts[1][next[1]].x)
                          ? kSideA
                          : kSideB;
        const Index ex = starts[s][next[s]++].edge;
        const Box2& x = boxes[s][ex];
        const int o = other(s);
        std::vector<Index>& act = active[o];
        std::size_t kept = 0;
        for (const Index ey : act) {
            const Box2& y = boxes[o][ey];
            if (y.hi.x < x.lo.x) continue;
            act[kept++] = ey;
            if (y.lo.y <= x.hi.y && x.lo.y <= y.hi.y) {
                const Index ea = s == kSideA ? ex : ey, eb = s == kSideA ? ey : ex;
                pairs.push_back(static_cast<std::uint64_t>(ea) << 32 | eb);
            }
        }
        act.resize(kept);
        active[s].push_back(ex);
    }
    // Each pair was found once; into (a edge, b edge) order by a counting
    // sort on the a edge, then the few b edges of each a edge.
    std::vector<Index> begin(a.pts.size() + 1, 0);
    for (const std::uint64_t key : pairs) ++begin[(key >> 32) + 1];
    for (std::size_t e = 0; e < a.pts.size(); ++e) begin[e + 1] += begin[e];
    std::vector<std::uint64_t> sorted(pairs.size());
    for (const std::uint64_t key : pairs) sorted[begin[key >> 32]++] = key;
    // begin[e] is now the end of edge e's bucket, the start of edge e + 1's.
    for (std::size_t e = 0, lo = 0; e < a.pts.size(); lo = begin[e++])
        if (begin[e] - lo > 1) std::sort(sorted.begin() + static_cast<std::ptrdiff_t>(lo), sorted.begin() + begin[e]);
    return sorted;
}

std::vector<std::uint64_t> candidate_pairs_grid(const RingSet& a, const RingSet& b) {
    std::vector<std::uint64_t> pairs;
    const Box2 common = intersection(a.box, b.box);
    if (common.empty()) return pairs;
    const RingSet* sides[2] = {&a, &b};
    // Cell side: mean extent of the edges that reach the common box.
    double extent_sum = 0.0;
    std::size_t count = 0;
    for (const RingSet* r : sides)
        for (Index e = 0; e < r->pts.size(); ++e) {
            const Box2 eb = edge_box(*r, e);
            if (!boxes_meet(eb, common)) continue;
            extent_sum += std::max(eb.width(), eb.height());
            ++count;
        }
    if (count == 0) return pairs;
    const double magnitude = std::max({std::fabs(common.lo.x), std::fabs(common.lo.y), std::fabs(common.hi.x),
                          std::fabs(common.hi.y)});
    Grid g;
    g.origin = common.lo;
    const double span = std::max(common.width(), common.height());
    g.cell = std::max({extent_sum / static_cast<double>(count), span / kMaxCellsPerAxis,
                       magnitude * kMinCellRelative});
    if (!(g.cell > 0.0)) g.cell = 1.0;  // everything meets in one point: one cell
    g.nx = static_cast<std::int64_t>(std::floor(common.width() / g.cell)) + 1;
    g.ny = static_cast<std::int64_t>(std::floor(common.height() / g.cell)) + 1;

    std::vector<Entry> entries;
    entries.reserve(2 * count);
    for (int s = 0; s < 2; ++s)
        for (Index e = 0; e < sides[s]->pts.size(); ++e)
            register_edge(*sides[s], e, s == kSideB ? kSideBit : 0u, common, g, entries);
    std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
        return x.cell < y.cell || (x.cell == y.cell && x.tagged_edge < y.tagged_edge);
    });
    // Within a cell the A entries come first (no side bit), then the B ones.
    for (std::size_t i = 0; i < entries.size();) {
        std::size_t j = i;
        while (j < entries.size() && entries[j].cell == entries[i].cell) ++j;
        std::size_t mid = i;
        while (mid < j && !(entries[mid].tagged_edge & kSideBit)) ++mid;
        for (std::size_t x = i; x < mid; ++x) {
            const Index ea = entries[x].tagged_edge;
            const Box2 ba = edge_box(a, ea);
            for (std::size_t y = mid; y < j; ++y) {
                const Index eb = entries[y].tagged_edge & ~kSideBit;
                if (boxes_meet(ba, edge_box(b, eb)))
                    pairs.push_back(static_cast<std::uint64_t>(ea) << 32 | eb);
            }
        }
        i = j;
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return pairs;
}

namespace {

/// Records "vertex v of side s lies on segment (q0, q1) = edge f of side o".
void touch(const RingSet& rs, int s, Index v, const RingSet& ro, Index f,
           std::vector<Node>& touches) {
    Node n;
    n.pos = rs.pts[v];
    n.vertex[s] = v;
    const int o = other(s);
    if (n.pos == ro.pts[f])
        n.vertex[o] = f;
    else if (n.pos == ro.pts[ro.next(f)])
        n.vertex[o] = ro.next(f);
    else
        n.edge[o] = f;
    touches.push_back(n);
}

/// Where the line (u0, u1) meets segment (s0, s1), as a parameter along
/// s: d0 / (d0 - d1) from the rounded determinants; false when rounding
/// has lost their opposite signs (both zero, equal, one of them of the
/// wrong sign: nearly collinear segments), when the quotient is NaN or
/// outside [0, 1].
bool crossing_parameter(Point2 s0, Point2 s1, Point2 u0, Point2 u1, double& t) {
    const double d0 = (u0.x - s0.x) * (u1.y - s0.y) - (u0.y - s0.y) * (u1.x - s0.x);
    const double d1 = (u0.x - s1.x) * (u1.y - s1.y) - (u0.y - s1.y) * (u1.x - s1.x);
    if (!((d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0))) return false;
    t = d0 / (d0 - d1);
    return t >= 0.0 && t <= 1.0;
}

/// The crossing point of segments (p0, p1) and (q0, q1), which the exact
/// predicates found to cross properly. Constructed along p, or along q when
/// p's rounded determinants are unusable, or the centre of the common box
/// when both are (the segments are then collinear up to rounding and the
/// crossing lies anywhere in that box as far as doubles can tell); always
/// clamped into the common box of the two segments, so finite and between
/// both segments' ends.
Point2 crossing_point(Point2 p0, Point2 p1, Point2 q0, Point2 q1, const Box2& box) {
    double t = 0.0;
    Point2 x{0.5 * (box.lo.x + box.hi.x), 0.5 * (box.lo.y + box.hi.y)};
    if (crossing_parameter(p0, p1, q0, q1, t))
        x = Point2{p0.x + t * (p1.x - p0.x), p0.y + t * (p1.y - p0.y)};
    else if (crossing_parameter(q0, q1, p0, p1, t))
        x = Point2{q0.x + t * (q1.x - q0.x), q0.y + t * (q1.y - q0.y)};
    x.x = std::clamp(x.x, box.lo.x, box.hi.x);
    x.y = std::clamp(x.y, box.lo.y, box.hi.y);
    return x;
}

/// Closed-box test for a point already known to be on the segment's line.
bool within(Point2 p, Point2 q0, Point2 q1) {
    return std::min(q0.x, q1.x) <= p.x && p.x <= std::max(q0.x, q1.x) &&
           std::min(q0.y, q1.y) <= p.y && p.y <= std::max(q0.y, q1.y);
}

}  // namespace

void classify_pair(const RingSet& a, const RingSet& b, Index ea, Index eb,
                   std::vector<Node>& crossings, std::vector<Node>& touches) {
    const Index a1 = a.next(ea), b1 = b.next(eb);
    const Point2 p0 = a.pts[ea], p1 = a.pts[a1], q0 = b.pts[eb], q1 = b.pts[b1];
    const int op0 = to_int(orient(q0, q1, p0)), op1 = to_int(orient(q0, q1, p1));
    const int oq0 = to_int(orient(p0, p1, q0)), oq1 = to_int(orient(p0, p1, q1));
    if (op0 * op1 < 0 && oq0 * oq1 < 0) {
        // Proper crossing: construct the point (output only).
        Node n;
        n.pos = crossing_point(p0, p1, q0, q1, intersection(edge_box(a, ea), edge_box(b, eb)));
        n.edge[kSideA] = ea;
        n.edge[kSideB] = eb;
        crossings.push_back(n);
        return;
    }
    // Each contact point is reported by exactly one pair: a vertex by the
    // pair of the edge it starts (that pair is always a candidate, both
    // boxes contain the point); a shared vertex by the pair of the two edges
    // it starts. The end points p1, q1 are the next pairs' business.
    if (op0 == 0 && p0 != q1 && within(p0, q0, q1)) touch(a, kSideA, ea, b, eb, touches);
    if (oq0 == 0 && q0 != p0 && q0 != p1 && within(q0, p0, p1)) touch(b, kSideB, eb, a, ea, touches);
}

}  // namespace cmbg::detail::clip
