// delaunay_conform.cpp — conforming Delaunay subdivision of a slice
// (ARCHITECTURE.md decision 2): split contour subsegments with Steiner points
// until every subsegment is an edge of the Delaunay triangulation of all the
// slice's vertices, optionally (within a budget) until it is Gabriel.
//
// Algorithm. Triangulate the input vertices; queue every subsegment. Pop
// a -> b: if ab is not an edge of the current DT (or, in the Gabriel phase,
// its diametral circle holds an apex of its triangles), find its strongest
// encroacher c (the vertex of the crossed triangles seeing ab under the
// largest angle, or the Gabriel-violating apex) and split ab at
//   * the projection of c onto ab, when c is not on a neighbouring input
//     edge of the same contour and the projection is not too near an end:
//     on nearly parallel contours this pairs the vertices of the two sides
//     into a ladder of small empty rectangles, so the count does not grow
//     as the gap shrinks (midpoints would need ~ sqrt(length / gap) each);
//   * else a concentric shell point when exactly one endpoint is an input vertex
//     v: at distance 2^k from v, the largest power of two not above half the
//     length (Ruppert; Shewchuk's "concentric shells"), so the pieces of two
//     segments meeting at a sharp corner end up on common circles around it
//     and stop encroaching on each other;
//   * the midpoint otherwise;
// insert the point with the incremental kernel (walk from a), queue the two
// halves and every subsegment whose edge the insertion flipped away. Every
// split segment is encroached (a missing edge has a vertex in its diametral
// circle) and no piece is shorter than a fixed fraction of the distance to
// its encroacher, so the termination argument and the local-feature-size
// bound on the number of points of Ruppert-style segment splitting apply; only
// missing segments are split in the Delaunay phase, which is what keeps the
// count low on nearly touching contours (a Gabriel conformer must split such
// segments down to the gap width, a Delaunay one mostly need not).
//
// Split points are rounded to doubles: a Steiner point lies on its segment up
// to one rounding, and the conformity that check_conforming verifies is exact
// for the rounded points (the subdivided rings are what every later stage
// uses). Shells are powers of two in absolute units, so the result is
// invariant under scaling by powers of two.
//
// Cost (syn0, callgrind, session 7; 100 slices, 93 600 input vertices, no
// Steiner point needed): subdivide_slice 871 -> 658 M inclusive, of which
// the kernel's build 273 -> 212 M (delaunay_kernel.cpp) and
// add_interior_points 498 -> 357 M (delaunay_interior.cpp); the Gabriel
// count's diametral tests go through the slice's box filter instead of
// 183 000 calls of dot2d (12 M).
#include <algorithm>
#include <cmath>

#include "delaunay_kernel.hpp"

namespace cmbg {
namespace {

/// A projection split is used only when it falls at least this fraction of
/// the segment's length away from both endpoints (otherwise midpoint or
/// shell), so that no piece is much shorter than the distance to its
/// encroacher.
constexpr double kMinProjectionFraction = 0.1;

/// How many one-ulp nudges settle_split_point tries before giving up (the
/// sign of orient2d changes after a couple of ulps on any segment).
constexpr int kMaxNudges = 16;

/// Steiner points allowed beyond max_steiner_per_vertex * n, so that tiny
/// slices (a triangle with a sharp corner) are not refused.
constexpr double kSteinerSlack = 1024.0;

/// Is the Delaunay edge e (kernel halfedge a -> b) Gabriel: no apex of its
/// two triangles strictly inside the circle with diameter ab?
/// Returns kNone if it is, else the apex that encroaches most.
VertexIndex gabriel_encroacher(const detail::DelaunayKernel& k, const std::vector<Point2>& pts, HalfedgeIndex e,
                            PredicateCounters* pc) {
    const Point2 a = pts[k.vertex(e)], b = pts[k.vertex(next_halfedge(e))];
    const VertexIndex p = k.vertex(prev_halfedge(e));
    const VertexIndex q = k.vertex(prev_halfedge(k.twin(e)));
    const bool ep = p != detail::kGhost && dot2d(a, b, pts[p], pc) == Sign::Negative;
    const bool eq = q != detail::kGhost && dot2d(a, b, pts[q], pc) == Sign::Negative;
    if (ep && eq) {
        // The one nearer the segment's line (a larger angle); construction only.
        const auto height = [&](Point2 c) {
            return std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
        };
        return height(pts[p]) <= height(pts[q]) ? p : q;
    }
    return ep ? p : (eq ? q : kNone);
}

/// The state of one subdivision run.
struct Conformer {
    SubdividedSlice& sub;
    ConformStats& stats;
    detail::DelaunayKernel kernel;
    std::vector<VertexIndex> queue;
    std::size_t head = 0;
    std::vector<std::uint8_t> queued;
    std::vector<VertexIndex> input_edge;  ///< vertex -> input vertex starting its input edge
    std::uint64_t cap = 0;
    bool gabriel_phase = false;
    std::vector<VertexIndex> link;  ///< scratch for link_edges

    Conformer(SubdividedSlice& s, ConformStats& st)
        : sub(s), stats(st), kernel(s.points.size(), true) {}

    void push(VertexIndex v) {
        if (queued[v]) return;
        queued[v] = 1;
        queue.push_back(v);
    }

    /// The input vertex after / before input vertex v on its contour.
    VertexIndex input_next(VertexIndex v) const {
        const std::uint32_t c = sub.contour_of[v];
        return v + 1 < sub.input_offsets[c + 1] ? v + 1 : sub.input_offsets[c];
    }
    VertexIndex input_prev(VertexIndex v) const {
        const std::uint32_t c = sub.contour_of[v];
        return v > sub.input_offsets[c] ? v - 1 : sub.input_offsets[c + 1] - 1;
    }

    /// Does c lie on an input edge that shares a corner with a's input edge
    /// (the sharp-corner case that concentric shells handle)?
    bool near_corner(VertexIndex a, VertexIndex c) const {
        if (sub.contour_of[a] != sub.contour_of[c]) return false;
        const VertexIndex e = input_edge[a], ec = input_edge[c];
        return ec == e || ec == input_next(e) || ec == input_prev(e);
    }

    /// Where to split subsegment a -> b, encroached by c (see the file comment).
    Point2 split_point(VertexIndex a, VertexIndex b, VertexIndex c) {
        const Point2 pa = sub.points[a], pb = sub.points[b];
        if (c != kNone && !near_corner(a, c)) {
            const Point2 pc = sub.points[c];
            const double dx = pb.x - pa.x, dy = pb.y - pa.y;
            const double t = ((pc.x - pa.x) * dx + (pc.y - pa.y) * dy) / (dx * dx + dy * dy);
            if (t >= kMinProjectionFraction && t <= 1.0 - kMinProjectionFraction) {
                ++stats.projection_splits;
                return {pa.x + t * dx, pa.y + t * dy};
            }
        }
        const bool ia = !sub.is_steiner(a), ib = !sub.is_steiner(b);
        if (ia == ib) return {0.5 * pa.x + 0.5 * pb.x, 0.5 * pa.y + 0.5 * pb.y};
        ++stats.shell_splits;
        const Point2 o = ia ? pa : pb, t = ia ? pb : pa;
        // r = 2^k with (len/2)^2 in [4^k, 4^k * 4): r in (len/4, len/2]. Only
        // ilogb and sqrt (correctly rounded everywhere), so the shells are
        // the same bits on every platform.
        const double len2 = (t.x - o.x) * (t.x - o.x) + (t.y - o.y) * (t.y - o.y);
        const int e = std::ilogb(0.25 * len2);
        const int k = e >= 0 ? e / 2 : -((1 - e) / 2);  // floor(e / 2)
        const double f = std::ldexp(1.0, k) / std::sqrt(len2);
        return {o.x + (t.x - o.x) * f, o.y + (t.y - o.y) * f};
    }

    Location where(int slice_index, VertexIndex v) const {
        Location loc;
        loc.slice = slice_index;
        const VertexIndex iv = input_edge[v];
        loc.contour = static_cast<int>(sub.contour_of[iv]);
        loc.vertex = static_cast<int>(iv - sub.input_offsets[sub.contour_of[iv]]);
        return loc;
    }

    /// Would inserting m (id) next to the DT edge a -> b (kernel halfedge e)
    /// keep that edge, leaving a sliver triangle (a, b, m) outside the new
    /// ring? That happens when rounding puts m strictly on one side and the
    /// triangle on the other side does not have m in its circle (always on
    /// a hull edge, whose far side is the ghost).
    bool makes_sliver(HalfedgeIndex e, VertexIndex a, VertexIndex b, Point2 m, VertexIndex id) {
        PredicateCounters* pc = &kernel.counters.predicates;
        const Point2 pa = sub.points[a], pb = sub.points[b];
        const Sign side = orient2d(pa, pb, m, pc);
        if (side == Sign::Zero) return false;
        // The triangle NOT on m's side: (b, a, q) across e when m is left.
        const VertexIndex far = side == Sign::Positive ? kernel.vertex(prev_halfedge(kernel.twin(e)))
                                                    : kernel.vertex(prev_halfedge(e));
        if (far == detail::kGhost) return true;
        const Point2 pf = sub.points[far];
        const Sign in = side == Sign::Positive ? incircle_sos(pb, pa, pf, m, b, a, far, id, pc)
                                               : incircle_sos(pa, pb, pf, m, a, b, far, id, pc);
        return in != Sign::Positive;
    }

    /// Moves a rounded split point of the DT edge a -> b by single ulps
    /// across the segment's line until inserting it removes the old edge
    /// (no sliver); gives up silently after kMaxNudges (a sliver is still a
    /// valid Delaunay triangle, only an ugly one). Both positions are within
    /// rounding of the exact point on the segment.
    Point2 settle_split_point(VertexIndex a, VertexIndex b, Point2 m, VertexIndex id) {
        const HalfedgeIndex e = kernel.find_edge(a, b);
        if (e == kNone || !makes_sliver(e, a, b, m, id)) return m;
        const Point2 pa = sub.points[a], pb = sub.points[b];
        const Sign side = orient2d(pa, pb, m);
        // Step against the left normal (-(dy), dx) when m is left, along it otherwise.
        const double nx = -(pb.y - pa.y), ny = pb.x - pa.x;
        const double dir = side == Sign::Positive ? -1.0 : 1.0;
        const bool use_x = std::fabs(nx) >= std::fabs(ny);
        const double toward = dir * (use_x ? nx : ny) > 0 ? HUGE_VAL : -HUGE_VAL;
        Point2 q = m;
        for (int k = 0; k < kMaxNudges; ++k) {
            if (use_x)
                q.x = std::nextafter(q.x, toward);
            else
                q.y = std::nextafter(q.y, toward);
            if (!makes_sliver(e, a, b, q, id)) {
                ++stats.nudged_splits;
                return q;
            }
        }
        return m;
    }

    /// Splits a -> next[a]; returns an error when the point cannot be made.
    Error split(VertexIndex a, VertexIndex encroacher, int slice_index, bool for_gabriel) {
        const VertexIndex b = sub.next[a];
        const auto id = static_cast<VertexIndex>(sub.points.size());
        const Point2 m = settle_split_point(a, b, split_point(a, b, encroacher), id);
        if (m == sub.points[a] || m == sub.points[b])
            return make_error(ErrorCode::Unsupported, where(slice_index, a),
                              "contour edge too short to split (contours within a few ulps of each other)");
        if (sub.points.size() - sub.input_vertex_count >= cap)  // ring points only exist yet
            return make_error(ErrorCode::LimitExceeded, where(slice_index, a),
                              "conforming subdivision exceeded its Steiner point cap");
        const detail::InsertResult r = kernel.insert(id, m, kernel.edge_of(a));
        if (!r.inserted)
            return make_error(ErrorCode::Unsupported, where(slice_index, a),
                              "a split point rounds onto an existing vertex");
        sub.points.push_back(m);
        sub.next[a] = id;
        sub.next.push_back(b);
        sub.contour_of.push_back(sub.contour_of[a]);
        input_edge.push_back(input_edge[a]);
        queued.push_back(0);
        ++(for_gabriel ? stats.steiner_gabriel : stats.steiner_delaunay);
        push(a);
        push(id);
        // Subsegments whose edge the insertion flipped away must be
        // recovered; in the Gabriel phase also those whose triangles changed
        // (the new point may now be an encroaching apex of theirs).
        const auto requeue = [&](const std::vector<VertexIndex>& pairs) {
            for (std::size_t i = 0; i + 1 < pairs.size(); i += 2) {
                const VertexIndex u = pairs[i], w = pairs[i + 1];
                if (u == detail::kGhost || w == detail::kGhost) continue;
                if (sub.next[u] == w) push(u);
                if (sub.next[w] == u) push(w);
            }
        };
        requeue(kernel.removed_edges());
        if (gabriel_phase) {
            link.clear();
            kernel.link_edges(id, link);
            requeue(link);
        }
        return {};
    }

    /// Drains the queue; Gabriel splits while budget lasts when gabriel.
    Error run(int slice_index, bool gabriel, std::uint64_t budget) {
        PredicateCounters* pc = &kernel.counters.predicates;
        gabriel_phase = gabriel;
        while (head < queue.size()) {
            const VertexIndex a = queue[head++];
            queued[a] = 0;
            const VertexIndex b = sub.next[a];
            const HalfedgeIndex e = kernel.find_edge(a, b);
            bool for_gabriel = false;
            VertexIndex c = kNone;
            if (e != kNone) {
                if (!gabriel || stats.steiner_gabriel >= budget) continue;
                c = gabriel_encroacher(kernel, sub.points, e, pc);
                if (c == kNone) continue;
                for_gabriel = true;
            } else {
                const detail::DelaunayKernel::Crossing x = kernel.walk_segment(a, b, sub.next);
                if (x.on_segment != kNone)
                    return make_error(ErrorCode::ContoursIntersect, where(slice_index, x.on_segment),
                                      "a contour vertex lies on a contour edge (validate the slice first)");
                if (x.cross_a != kNone)
                    return make_error(ErrorCode::ContoursIntersect, where(slice_index, x.cross_a),
                                      "two contour edges cross (validate the slice first)");
                c = x.encroacher;
            }
            if (Error err = split(a, c, slice_index, for_gabriel)) return err;
        }
        queue.clear();
        head = 0;
        return {};
    }
};

}  // namespace

Result<ConformingSlice> subdivide_slice(const Slice& slice, int slice_index, const ConformOptions& options) {
    Result<ConformingSlice> result;
    ConformingSlice& out = result.value;
    SubdividedSlice& sub = out.sub;
    const std::size_t nc = slice.contours.size();
    sub.input_offsets.assign(nc + 1, 0);
    for (std::size_t c = 0; c < nc; ++c) {
        const Ring& ring = slice.contours[c].points;
        const auto first = static_cast<VertexIndex>(sub.points.size());
        sub.input_offsets[c] = first;
        for (std::size_t v = 0; v < ring.size(); ++v) {
            sub.points.push_back(ring[v]);
            sub.contour_of.push_back(static_cast<std::uint32_t>(c));
            sub.next.push_back(v + 1 < ring.size() ? static_cast<VertexIndex>(sub.points.size()) : first);
        }
    }
    const std::size_t n = sub.points.size();
    sub.input_offsets[nc] = static_cast<std::uint32_t>(n);
    sub.input_vertex_count = static_cast<std::uint32_t>(n);
    out.stats.input_vertices = n;

    if (n > 0) {
        Conformer conf(sub, out.stats);
        std::vector<VertexIndex> ids(n);
        for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<VertexIndex>(i);
        conf.input_edge = ids;
        conf.queued.assign(n, 0);
        conf.cap = static_cast<std::uint64_t>(options.max_steiner_per_vertex * static_cast<double>(n) + kSteinerSlack);
        if (!conf.kernel.build(sub.points, detail::insertion_order(sub.points, ids))) {
            result.error = make_error(ErrorCode::ZeroArea, Location{{}, -1, slice_index, -1, -1},
                                      "all vertices of the slice are collinear");
            return result;
        }
        if (!conf.kernel.duplicates.empty()) {
            result.error = make_error(ErrorCode::ContoursIntersect, conf.where(slice_index, conf.kernel.duplicates[0].vertex),
                                      "two contour vertices coincide (validate the slice first)");
            return result;
        }
        for (std::size_t i = 0; i < n; ++i) conf.push(static_cast<VertexIndex>(i));
        if (Error err = conf.run(slice_index, false, 0)) {
            result.error = err;
            return result;
        }
        const double budget = options.gabriel_budget * static_cast<double>(n);
        if (budget >= 1.0) {
            for (VertexIndex v = 0; v < sub.points.size(); ++v) conf.push(v);
            if (Error err = conf.run(slice_index, true, static_cast<std::uint64_t>(std::min(budget, 1e18)))) {
                result.error = err;
                return result;
            }
        }
        conf.kernel.finish(out.dt);
    } else {
        out.dt.vertex_edge.clear();
    }

    // Rings in contour order, Steiner points in place.
    sub.ring_offsets.assign(nc + 1, 0);
    sub.ring_vertices.clear();
    sub.ring_vertices.reserve(sub.points.size());
    for (std::size_t c = 0; c < nc; ++c) {
        sub.ring_offsets[c] = static_cast<std::uint32_t>(sub.ring_vertices.size());
        const VertexIndex first = sub.input_offsets[c];
        if (first == sub.input_offsets[c + 1]) continue;
        VertexIndex v = first;
        do {
            sub.ring_vertices.push_back(v);
            v = sub.next[v];
        } while (v != first);
    }
    sub.ring_offsets[nc] = static_cast<std::uint32_t>(sub.ring_vertices.size());

    out.stats.subsegments = sub.points.size();
    // The diametral tests through the box filter of the slice's points (the
    // same signs as dot2d).
    Box2 box;
    for (const Point2 p : sub.points) box.add(p);
    detail::BoxFilter filter;
    filter.set(box);
    for (VertexIndex v = 0; v < sub.points.size(); ++v) {
        const VertexIndex w = sub.next[v];
        const HalfedgeIndex h = out.dt.find_edge(v, w);
        if (h == kNone) continue;
        const Point2 pv = sub.points[v], pw = sub.points[w];
        bool g = filter.dot2d(pv, pw, sub.points[out.dt.triangles[prev_halfedge(h)]], nullptr) != Sign::Negative;
        if (out.dt.halfedges[h] != kNone)
            g = g && filter.dot2d(pv, pw, sub.points[out.dt.triangles[prev_halfedge(out.dt.halfedges[h])]], nullptr) !=
                         Sign::Negative;
        out.stats.gabriel_subsegments += g;
    }
    sub.ring_point_count = static_cast<std::uint32_t>(sub.points.size());
    if (options.interior_points) detail::add_interior_points(slice, out);
    return result;
}

}  // namespace cmbg
