// clip_internal.hpp — the data shared by the phases of the clipper
// (clip_*.cpp); not installed, not part of the public API.
//
// Numbering. The two inputs are the two "sides" (kSideA = 0, kSideB = 1).
// All rings of one side are flattened into one point array (RingSet, SoA of
// ring offsets + AoS points): vertex v of ring r is pts[v] with
// ring_begin[r] <= v < ring_begin[r + 1]; edge v runs from vertex v to
// next(v). The interior of the side's region is left of every edge.
//
//        ring r:  v0 ──e0──► v1 ──e1──► v2 ... v(k-1) ──e(k-1)──► v0
//
// A node is a point on both boundaries. On each side it sits either AT a
// vertex (vertex[s] != kNone) or strictly INSIDE an edge (edge[s] != kNone).
// A node inside edges of both sides is a proper crossing: its position is
// constructed and used for output only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cmbg/polygon.hpp"

namespace cmbg::detail::clip {

using Index = std::uint32_t;
inline constexpr int kSideA = 0;
inline constexpr int kSideB = 1;
[[nodiscard]] inline int other(int side) { return 1 - side; }

/// A read-only view of polygons with holes: a whole Region, or one polygon
/// (so the single-polygon entry points copy nothing).
struct Polys {
    const PolygonWithHoles* data = nullptr;
    std::size_t size = 0;
    [[nodiscard]] const PolygonWithHoles* begin() const { return data; }
    [[nodiscard]] const PolygonWithHoles* end() const { return data + size; }
};
[[nodiscard]] inline Polys view(const Region& r) { return {r.data(), r.size()}; }
[[nodiscard]] inline Polys view(const PolygonWithHoles& p) { return {&p, 1}; }

/// orient2d, answering Zero at once when c coincides with a or b. Exact (a
/// repeated point makes the determinant exactly zero) and it spares the
/// exact stage, which the filter cannot avoid for a zero determinant —
/// shared vertices and identical edges are the common degeneracy here.
[[nodiscard]] inline Sign orient(Point2 a, Point2 b, Point2 c) {
    if (c == a || c == b) return Sign::Zero;
    return orient2d(a, b, c);
}

/// All rings of one region, flattened.
struct RingSet {
    std::vector<Point2> pts;
    std::vector<Index> ring_begin;  ///< size rings + 1
    std::vector<Index> ring_of;     ///< vertex -> ring
    Box2 box;

    [[nodiscard]] Index rings() const { return static_cast<Index>(ring_begin.size() - 1); }
    [[nodiscard]] Index next(Index v) const {
        return v + 1 == ring_begin[ring_of[v] + 1] ? ring_begin[ring_of[v]] : v + 1;
    }
    [[nodiscard]] Index prev(Index v) const {
        return v == ring_begin[ring_of[v]] ? ring_begin[ring_of[v] + 1] - 1 : v - 1;
    }
};

/// Flattens a region (outer, then holes, polygon by polygon).
[[nodiscard]] RingSet flatten(Polys r);

struct Node {
    Point2 pos;                      ///< exact for vertex nodes, constructed for crossings
    Index vertex[2] = {kNone, kNone};
    Index edge[2] = {kNone, kNone};
};

/// A ray from a node along an original edge: direction t - s, the node lies
/// on the line (s, t) and t is strictly ahead of it, s and t original
/// vertices. Hence the sign of cross(dir r1, dir r2) is
/// orient2d(r1.s, r1.t, r2.t): one exact predicate on original points.
struct Ray {
    Point2 s, t;
};

/// Nodes of two regions, inserted into both boundaries.
struct Arrangement {
    RingSet side[2];
    std::vector<Node> nodes;
    std::vector<Index> vertex_node[2];  ///< per vertex: node at it, or kNone
    std::vector<Index> edge_begin[2];   ///< CSR over edges: size vertices + 1
    std::vector<Index> edge_nodes[2];   ///< nodes strictly inside each edge, in edge order
    std::uint64_t candidate_pairs = 0;  ///< edge pairs tested exactly (for the bench)
};

/// Phase 1: candidate edge pairs (a_edge << 32 | b_edge), sorted, unique:
/// every pair of edges that share a point, and possibly some that do not
/// (classify_pair decides, exactly; a pair that does not meet adds nothing,
/// so any such superset in this order gives the same arrangement). Small
/// inputs (kSweepMaxEdges edges in all, the mapping's overlap areas) take
/// candidate_pairs_sweep, larger ones candidate_pairs_grid.
[[nodiscard]] std::vector<std::uint64_t> candidate_pairs(const RingSet& a, const RingSet& b);

/// Exactly the pairs whose closed edge boxes meet, by a sweep over the
/// boxes sorted by left end: O(n log n + k) for k pairs of boxes whose x
/// ranges overlap, which can be quadratic (many edges over one x range), so
/// only used below a fixed input size, where that bound is a constant; no
/// grid set-up, which dominates for rings of a few hundred edges.
[[nodiscard]] std::vector<std::uint64_t> candidate_pairs_sweep(const RingSet& a, const RingSet& b);

/// The pairs of edge boxes that meet within a cell of a sparse grid
/// (clip_crossings.cpp): O((n + k) log n) for edges of similar lengths.
[[nodiscard]] std::vector<std::uint64_t> candidate_pairs_grid(const RingSet& a, const RingSet& b);

/// Phase 1, exact: appends the contacts of edge ea of a with edge eb of b.
/// Proper crossings go to `crossings` (one node each, positions
/// constructed); a vertex of one side on the other's boundary goes to
/// `touches`, reported by one pair only (phase 2 still merges repeats).
void classify_pair(const RingSet& a, const RingSet& b, Index ea, Index eb,
                   std::vector<Node>& crossings, std::vector<Node>& touches);

/// Phases 1+2: contacts of every candidate pair, nodes, insertion and
/// ordering along edges.
[[nodiscard]] Arrangement build_arrangement(Polys a, Polys b);

/// Exact: is the crossing of segment (s, t) with line (u1, w1) strictly
/// before its crossing with line (u2, w2), walking from s to t? Both lines
/// must cross the open segment properly and at distinct points.
[[nodiscard]] bool crossing_before(Point2 s, Point2 t, Point2 u1, Point2 w1, Point2 u2,
                                   Point2 w2);

/// Ray leaving the node along side s's boundary / pointing back along it.
[[nodiscard]] Ray ray_out(const Arrangement& g, int s, Index node);
[[nodiscard]] Ray ray_back(const Arrangement& g, int s, Index node);
/// Exact sign of cross(dir r1, dir r2).
[[nodiscard]] Sign cross_sign(const Ray& r1, const Ray& r2);
/// Exact strict angular order of ray directions, counter-clockwise from +x.
[[nodiscard]] bool angle_less(const Ray& r1, const Ray& r2);
[[nodiscard]] bool same_direction(const Ray& r1, const Ray& r2);

enum class Status : std::uint8_t { Outside, Inside, SharedSame, SharedOpposite };

/// A point of a boundary after insertion: an original vertex or a node.
struct Item {
    Point2 pos;
    Index node = kNone;
};

/// A boundary piece of one side from a node to the next node.
struct Run {
    int side = kSideA;
    Index start_node = kNone, end_node = kNone;
    Index item_begin = 0, item_count = 0;  ///< items[item_begin ...] cyclic in its ring
    Index ring = 0;
    Status status = Status::Outside;
};

/// Phase 3: each side's boundary as items, its runs, and for rings with no
/// node their status (Inside / Outside the other region, by an exact batch
/// point-in-region test of their first vertices).
struct Classified {
    std::vector<Item> items[2];
    std::vector<Index> ring_item_begin[2];  ///< size rings + 1
    std::vector<Index> ring_nodes[2];       ///< nodes per ring
    std::vector<Status> ring_status[2];     ///< meaningful when ring_nodes == 0
    std::vector<Run> runs;
};

[[nodiscard]] Classified classify(const Arrangement& g);

enum class Op { Intersection, Union, Difference };

/// Whether the boolean op keeps a piece of `side` with `status`, and
/// whether it is traversed backwards.
[[nodiscard]] bool keeps(Op op, int side, Status status, bool& reversed);

/// Phase 4: the result rings (unordered, oriented: interior on the left).
[[nodiscard]] std::vector<Ring> walk(const Arrangement& g, const Classified& c, Op op);

/// Area of the result of op from the kept pieces, without walking.
[[nodiscard]] double kept_area(const Arrangement& g, const Classified& c, Op op);

/// Phase 5: oriented rings into polygons with holes.
[[nodiscard]] Region assemble(std::vector<Ring> rings);

}  // namespace cmbg::detail::clip
