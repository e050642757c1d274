// sweep.hpp — internal: the lexicographic sweep line over the edges of one
// slice, shared by validation (Shamos–Hoey intersection test, validate.cpp)
// and by the containment forest (forest.cpp).
//
// Conventions.
//   * Vertices of all contours are numbered globally (one flat array of
//     Point2): vertex v of contour c has id first[c] + v. Edge v of
//     contour c runs from vertex v to vertex v+1 (mod n) and has the SAME id
//     as its first vertex, so vertex ids and edge ids share one index space.
//   * The sweep visits vertices in lexicographic order (x, then y). This is a
//     vertical sweep line rotated by an infinitesimal angle: it never holds
//     two vertices at once and vertical edges need no special case. A
//     segment is stored with a <lex b; it is "active" between its events.
//   * The status orders active segments from bottom to top along the tilted
//     sweep line. Every comparison is an exact orient2d sign. Moving up along
//     the sweep line from segment t, one enters the region LEFT of t directed
//     a -> b (for any t, vertical included): forest.cpp relies on this.
//   * The status is a std::set of ActiveSegment (AoS: endpoints copied
//     into each node with the id) so that a search reads one node per level.
//   * Precondition of the status: no two active segments touch except
//     adjacent edges at their shared vertex (validation stops at the first
//     violation before it could break the order; the forest requires a
//     validated slice).
#pragma once

#include <cstdint>
#include <set>
#include <vector>

#include "cmbg/contour.hpp"

namespace cmbg::detail {

/// One contour edge, endpoints in lexicographic order.
struct SweepSegment {
    Point2 a, b;                           ///< a <lex b
    std::uint32_t va = kNone, vb = kNone;  ///< global vertex ids of a and b
    std::uint32_t contour = kNone;
    std::uint32_t edge = kNone;  ///< index of the edge within its contour
    bool forward = true;         ///< contour order runs a -> b
};

/// The slice flattened for a sweep: points, segments and the event order.
struct SweepInput {
    std::vector<std::uint32_t> first;       ///< first[c]: id of vertex 0 of contour c; first[m] = n
    std::vector<std::uint32_t> contour_of;  ///< vertex id -> contour
    std::vector<Point2> points;             ///< vertex id -> point
    std::vector<SweepSegment> segments;     ///< edge id -> segment
    std::vector<std::uint32_t> events;      ///< vertex ids, lexicographic (ties by id)

    /// Index of vertex g within its contour.
    [[nodiscard]] std::uint32_t local(std::uint32_t g) const { return g - first[contour_of[g]]; }
    /// Size of the contour holding vertex g.
    [[nodiscard]] std::uint32_t ring_size(std::uint32_t g) const {
        const std::uint32_t c = contour_of[g];
        return first[c + 1] - first[c];
    }
    /// Id of the edge ending at vertex g (from its predecessor).
    [[nodiscard]] std::uint32_t edge_in(std::uint32_t g) const {
        const std::uint32_t c = contour_of[g];
        return g == first[c] ? first[c + 1] - 1 : g - 1;
    }
    /// Id of the edge leaving vertex g (to its successor).
    [[nodiscard]] std::uint32_t edge_out(std::uint32_t g) const { return g; }
    /// Are edges e and f consecutive edges of one contour (sharing a vertex)?
    [[nodiscard]] bool adjacent(std::uint32_t e, std::uint32_t f) const;
};

/// Flattens a slice whose contours all have at least 3 vertices. O(n log n).
[[nodiscard]] SweepInput make_sweep_input(const Slice& slice);

/// Exact: is segment xa-xb below segment ya-yb on the sweep line (each
/// given a <lex b)? Both must be active at the current event and must not
/// touch except at a shared left endpoint (then the far endpoints decide).
[[nodiscard]] bool segment_below(Point2 xa, Point2 xb, Point2 ya, Point2 yb);

/// An active segment as the status stores it: its endpoints copied next to
/// its id, so a tree search touches one node per level and no other memory.
struct ActiveSegment {
    Point2 a, b;  ///< as in SweepSegment (a <lex b)
    std::uint32_t id = kNone;
};

/// Strict-weak order of active segments and heterogeneous lookup by a point:
/// "segment below point" iff the point lies strictly left of a -> b. A point
/// at an endpoint is on the segment (exactly: a zero determinant) without
/// orient2d, whose filter cannot certify a zero and would take the exact
/// stage: the lookup at an event meets the edge ending there every time.
struct SegmentOrder {
    using is_transparent = void;
    bool operator()(const ActiveSegment& x, const ActiveSegment& y) const {
        return segment_below(x.a, x.b, y.a, y.b);
    }
    bool operator()(const ActiveSegment& x, Point2 p) const {
        return p != x.a && p != x.b && orient2d(x.a, x.b, p) == Sign::Positive;
    }
    bool operator()(Point2 p, const ActiveSegment& x) const {
        return p != x.a && p != x.b && orient2d(x.a, x.b, p) == Sign::Negative;
    }
};

/// The sweep status: active segments bottom to top (a balanced tree).
class SweepStatus {
public:
    using Tree = std::set<ActiveSegment, SegmentOrder>;
    using Iter = Tree::const_iterator;

    /// An empty status over these segments (which must outlive it).
    explicit SweepStatus(const std::vector<SweepSegment>& segments);

    /// Inserts active segment s; returns its position.
    Iter insert(std::uint32_t s);
    /// Removes segment s (which must be active).
    void erase(std::uint32_t s);
    /// First active segment not strictly below p.
    [[nodiscard]] Iter first_not_below(Point2 p) const { return tree_.lower_bound(p); }
    [[nodiscard]] Iter begin() const { return tree_.begin(); }
    [[nodiscard]] Iter end() const { return tree_.end(); }
    [[nodiscard]] std::size_t size() const { return tree_.size(); }

private:
    const std::vector<SweepSegment>& segments_;
    Tree tree_;
    std::vector<Iter> where_;  ///< segment id -> position while active
};

/// How two closed segments meet.
enum class ContactKind {
    None,     ///< disjoint
    Cross,    ///< interiors cross at one point
    Touch,    ///< an endpoint of one lies on the other (not a crossing)
    Overlap,  ///< collinear, sharing more than one point
};

struct Contact {
    ContactKind kind = ContactKind::None;
    std::uint32_t vertex = kNone;   ///< Touch: the vertex id lying on the other segment
    std::uint32_t segment = kNone;  ///< Touch: the segment (edge id) it lies on
};

/// Exact contact of segments s and t (edge ids sid, tid). O(1), orient2d only.
[[nodiscard]] Contact segment_contact(const SweepSegment& s, std::uint32_t sid,
                                      const SweepSegment& t, std::uint32_t tid);

}  // namespace cmbg::detail
