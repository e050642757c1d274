// delaunay_interior.cpp — interior points of a conforming slice.
//
// Why: BG's T1 tetrahedron over a slice triangle takes the upper vertex
// nearest the triangle's circumcentre. When all triangles of a region share
// (nearly) one circumcentre — a contour close to a regular polygon is
// triangulated as a fan of slivers around one empty circle — every T1 leans
// to the same upper vertex, and a branch of a split can lose its volume
// connection to the trunk. A few points strictly inside the regions, at the
// centres of the largest empty circles (on the medial axis, as in Ruppert's
// refinement), spread the circumcentres over the region.
//
// Rules. Candidates are the circumcentres of inside triangles whose
// circumradius exceeds kSkinnyRatio times their shortest edge, largest
// circle first. A candidate is taken when it lies in the same region as its
// triangle, no other candidate was taken in the triangle containing it, it
// lies strictly outside the diametral circle of every subsegment of its
// Delaunay cavity (so it cannot encroach on a contour), and the budget
// kMaxInteriorFraction is not spent. The points are then inserted into the
// slice's triangulation (the incremental kernel, in a shuffled order,
// walking from the triangle that held each one; O(k) expected for k points
// instead of rebuilding all n) and every subsegment is checked to still be
// an edge. If one was lost, or two points coincide, the old way takes over:
// triangulate again, drop the interior points near a lost subsegment,
// repeat (the rings and their Steiner points never change). Both ways end
// with the same set of triangles (the Delaunay triangulation under
// incircle_sos is unique).
//
// Cost (syn0, callgrind; 100 slices, 97 295 candidates, 82 652 located,
// 18 638 taken, 552 640 cavity triangles): add_interior_points 498 -> 357 M
// inclusive in session 7. Three candidates in four land in a triangle
// already taken (a fan's slivers share their circle): their walk now
// starts at the point taken last whose cavity held the candidate's
// triangle, one triangle away, and is kept only when strictly inside (else
// the walk from the candidate's own triangle, as the first version). The
// cavities read one subsegment flag per halfedge and decide the diametral
// test through the box filter (BoxFilter::dot2d). The insertion: 163 -> 81 M
// (the kernel's written-out Lawson loop, no removed-edge list, shuffled
// order). Left: the cavities (~100 M), the insertion, finish (29 M).
// test/oracle/delaunay_interior_reference.cpp keeps the first version.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include "delaunay_kernel.hpp"

namespace cmbg::detail {
namespace {

/// A triangle is skinny when its circumradius exceeds this many shortest
/// edges (ratio 1 is a smallest angle of 30 degrees).
constexpr double kSkinnyRatio = 1.0;
/// Interior points per ring point at most: they serve BG's circumcentres,
/// not mesh quality, and every one costs a vertex in each subset DT.
constexpr double kMaxInteriorFraction = 0.25;
/// Cavity triangles examined per candidate before giving up on it.
constexpr std::size_t kMaxCavity = 64;
/// Rounds of "drop the points near a lost subsegment, triangulate again".
constexpr int kMaxRepairRounds = 4;

/// Per halfedge of dt: 1 when its edge is a subsegment (either way round),
/// read by the region flood and by every cavity instead of sub.next twice.
std::vector<std::uint8_t> subsegment_flags(const SubdividedSlice& sub, const Triangulation& dt) {
    std::vector<std::uint8_t> seg(dt.triangles.size());
    for (HalfedgeIndex e = 0; e < seg.size(); e += 3) {
        const VertexIndex a = dt.triangles[e], b = dt.triangles[e + 1], c = dt.triangles[e + 2];
        seg[e] = sub.is_subsegment(a, b);
        seg[e + 1] = sub.is_subsegment(b, c);
        seg[e + 2] = sub.is_subsegment(c, a);
    }
    return seg;
}

/// Per triangle: the contour whose polygon with holes holds it, kNone outside.
std::vector<std::uint32_t> triangle_owners(const SubdividedSlice& sub, const Triangulation& dt,
                                           const std::vector<std::uint8_t>& seg,
                                           const std::vector<std::uint8_t>& ccw) {
    const std::size_t nt = dt.triangle_count();
    std::vector<std::uint32_t> region(nt, kNone), owner_of_region;
    std::vector<TriangleIndex> stack;
    for (TriangleIndex s = 0; s < nt; ++s) {
        if (region[s] != kNone) continue;
        const std::uint32_t r = static_cast<std::uint32_t>(owner_of_region.size());
        owner_of_region.push_back(kNone);
        region[s] = r;
        stack.push_back(s);
        while (!stack.empty()) {
            const TriangleIndex t = stack.back();
            stack.pop_back();
            for (HalfedgeIndex e = 3 * t; e < 3 * t + 3; ++e) {
                if (seg[e]) {
                    // The triangle lies left of a -> b: inside a counter-
                    // clockwise ring followed forwards, or a clockwise one backwards.
                    const VertexIndex a = dt.triangles[e], b = dt.triangles[next_halfedge(e)];
                    const bool forwards = sub.next[a] == b;
                    const std::uint32_t c = sub.contour_of[a];
                    if (forwards == (ccw[c] != 0)) owner_of_region[r] = c;
                    continue;
                }
                const HalfedgeIndex f = dt.halfedges[e];
                if (f != kNone && region[triangle_of(f)] == kNone) {
                    region[triangle_of(f)] = r;
                    stack.push_back(triangle_of(f));
                }
            }
        }
    }
    std::vector<std::uint32_t> owner(nt);
    for (TriangleIndex t = 0; t < nt; ++t) owner[t] = owner_of_region[region[t]];
    return owner;
}

double dist2(Point2 a, Point2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

/// Does c stay clear of every subsegment's diametral circle in its cavity
/// (the triangles whose circumcircle holds c), starting from triangle u?
/// in_cavity (per triangle, all zero) marks the cavity's triangles while
/// it grows and is all zero again on return; cavity holds them (all of
/// them when the answer is yes). seg: subsegment_flags. filter: for a box
/// holding sub.points and c.
bool clear_of_subsegments(const SubdividedSlice& sub, const Triangulation& dt, const std::vector<std::uint8_t>& seg,
                          const BoxFilter& filter, Point2 c, TriangleIndex u, std::vector<TriangleIndex>& cavity,
                          std::vector<std::uint8_t>& in_cavity) {
    constexpr int kNext[3] = {1, 2, 0};
    const VertexIndex* tri = dt.triangles.data();
    const HalfedgeIndex* twin = dt.halfedges.data();
    const Point2* pts = sub.points.data();
    cavity.clear();
    cavity.reserve(kMaxCavity + 3);  // one triangle past the limit adds at most two
    cavity.push_back(u);
    in_cavity[u] = 1;
    bool clear = true;
    for (std::size_t k = 0; k < cavity.size() && clear; ++k) {
        if (cavity.size() > kMaxCavity) {
            clear = false;
            break;
        }
        const HalfedgeIndex e0 = 3 * cavity[k];
        const VertexIndex v[3] = {tri[e0], tri[e0 + 1], tri[e0 + 2]};
        for (int i = 0; i < 3; ++i) {
            const HalfedgeIndex e = e0 + static_cast<HalfedgeIndex>(i);
            if (seg[e]) {
                if (filter.dot2d(pts[v[i]], pts[v[kNext[i]]], c, nullptr) != Sign::Positive) {
                    clear = false;
                    break;
                }
                continue;
            }
            const HalfedgeIndex f = twin[e];
            if (f == kNone) continue;
            const TriangleIndex g = triangle_of(f);
            if (in_cavity[g]) continue;
            if (filter.incircle(pts[tri[3 * g]], pts[tri[3 * g + 1]], pts[tri[3 * g + 2]], c, nullptr) !=
                Sign::Negative) {  // on the circle counts
                cavity.push_back(g);
                in_cavity[g] = 1;
            }
        }
    }
    for (const TriangleIndex t : cavity) in_cavity[t] = 0;
    return clear;
}

/// locate_with(points, dt, p, start, filter's orient2d), p in the filter's
/// box, edge by edge in the same order; strict: p lies strictly inside the
/// triangle found, which then every walk finds, wherever it starts.
TriangleIndex walk_to(const std::vector<Point2>& points, const Triangulation& dt, const BoxFilter& filter, Point2 p,
                      TriangleIndex start, bool& strict) {
    const std::size_t nt = dt.triangle_count();
    strict = false;
    TriangleIndex t = start;
    HalfedgeIndex entry = kNone;  // p is strictly left of its twin, so strictly inside across it
    for (std::size_t steps = 0; steps <= nt; ++steps) {
        bool moved = false, zero = false;
        for (int k = 0; k < 3; ++k) {
            const HalfedgeIndex e = 3 * t + k;
            if (e == entry) continue;
            const Sign s = filter.orient2d(points[dt.triangles[e]], points[dt.triangles[next_halfedge(e)]], p, nullptr);
            if (s == Sign::Negative) {
                if (dt.halfedges[e] == kNone) return kNone;  // beyond a hull edge
                entry = dt.halfedges[e];
                t = triangle_of(entry);
                moved = true;
                break;
            }
            zero |= s == Sign::Zero;
        }
        if (!moved) {
            strict = !zero;
            return t;
        }
    }
    return kNone;
}

/// An interior point taken: where, its owner contour, and the triangle of
/// the first triangulation that holds it (a walk start).
struct Accepted {
    Point2 point;
    std::uint32_t owner;
    TriangleIndex at;
};

/// Inserts the accepted points (ids from sub.ring_point_count on, in order)
/// into dt, the Delaunay triangulation of the ring points, with the
/// incremental kernel. Returns true with dt the Delaunay triangulation of all
/// the points when none coincides with another and every subsegment is still
/// an edge; false otherwise (dt is then consumed). The triangulation equals
/// triangulate() of all the points as a set of triangles (incircle_sos makes
/// it unique), only numbered differently.
bool insert_into(const SubdividedSlice& sub, const std::vector<Accepted>& accepted, Triangulation& dt) {
    assert(sub.points.size() == sub.ring_point_count);
    DelaunayKernel kernel(sub.ring_point_count + accepted.size(), true);
    kernel.record_removed(false);  // only find_edge is needed
    kernel.adopt(sub.points, std::move(dt));
    // In a shuffled order (a hash of the index, deterministic): the points
    // of one region were taken largest circle first, and inserted that way
    // each one re-flips the fans the previous ones left (syn0: 14.3 flips
    // per point in order; add_interior_points 374 -> 357 M shuffled). The
    // ids, hence the perturbation and the triangulation, do not depend on it.
    std::vector<std::pair<std::uint64_t, std::uint32_t>> order(accepted.size());
    for (std::size_t i = 0; i < accepted.size(); ++i) {
        std::uint64_t h = (static_cast<std::uint64_t>(i) + 1) * 0x9e3779b97f4a7c15ull;
        h = (h ^ (h >> 31)) * 0xbf58476d1ce4e5b9ull;
        order[i] = {h ^ (h >> 29), static_cast<std::uint32_t>(i)};
    }
    std::sort(order.begin(), order.end());
    for (const auto& [key, i] : order) {
        const auto id = static_cast<VertexIndex>(sub.ring_point_count + i);
        if (!kernel.insert(id, accepted[i].point, 3 * accepted[i].at).inserted) return false;
    }
    for (VertexIndex v = 0; v < sub.ring_point_count; ++v)
        if (sub.next[v] != kNone && kernel.find_edge(v, sub.next[v]) == kNone) return false;
    kernel.finish(dt);
    return true;
}

/// Appends the accepted points to sub as interior vertices of their owners.
void append_interior(SubdividedSlice& sub, const std::vector<Accepted>& accepted, std::size_t nc) {
    sub.points.resize(sub.ring_point_count);
    for (const Accepted& a : accepted) {
        sub.points.push_back(a.point);
        sub.contour_of.push_back(a.owner);
        sub.next.push_back(kNone);
        ++sub.interior_offsets[a.owner + 1];
    }
    for (std::size_t c = 0; c < nc; ++c) sub.interior_offsets[c + 1] += sub.interior_offsets[c];
    for (VertexIndex v = sub.ring_point_count; v < sub.points.size(); ++v) sub.interior_vertices.push_back(v);
}

}  // namespace

void add_interior_points(const Slice& slice, ConformingSlice& cs) {
    SubdividedSlice& sub = cs.sub;
    const std::size_t nc = sub.contour_count();
    sub.ring_point_count = static_cast<std::uint32_t>(sub.points.size());
    sub.interior_offsets.assign(nc + 1, 0);
    sub.interior_vertices.clear();
    const Triangulation& dt0 = cs.dt;
    if (dt0.triangle_count() == 0) return;
    std::vector<std::uint8_t> ccw(nc);
    for (std::size_t c = 0; c < nc; ++c)
        ccw[c] = ring_orientation(slice.contours[c].points) == Sign::Positive;
    const std::vector<std::uint8_t> seg = subsegment_flags(sub, dt0);
    const std::vector<std::uint32_t> owner = triangle_owners(sub, dt0, seg, ccw);

    struct Candidate {
        double radius2;
        TriangleIndex t;
    };
    std::vector<Candidate> cands;
    std::vector<Point2> centre(dt0.triangle_count());  // of the candidates' triangles
    for (TriangleIndex t = 0; t < dt0.triangle_count(); ++t) {
        if (owner[t] == kNone) continue;
        const Point2 a = sub.points[dt0.triangles[3 * t]], b = sub.points[dt0.triangles[3 * t + 1]],
                     c = sub.points[dt0.triangles[3 * t + 2]];
        const double shortest = std::min({dist2(a, b), dist2(b, c), dist2(c, a)});
        const Point2 m = circumcenter(sub.points, dt0, t);
        const double r2 = dist2(m, a);
        if (r2 > kSkinnyRatio * kSkinnyRatio * shortest) {
            cands.push_back({r2, t});
            centre[t] = m;
        }
    }
    std::sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) {
        return x.radius2 > y.radius2 || (x.radius2 == y.radius2 && x.t < y.t);
    });
    const std::size_t budget =
        static_cast<std::size_t>(kMaxInteriorFraction * static_cast<double>(sub.ring_point_count));
    std::vector<std::uint8_t> taken(dt0.triangle_count(), 0);
    std::vector<TriangleIndex> cavity;
    std::vector<std::uint8_t> in_cavity(dt0.triangle_count(), 0);
    // Per triangle: the triangle holding the last point taken whose cavity
    // it was in. A fan of slivers around one empty circle gives one
    // candidate per sliver, all at (nearly) the centre taken first: the walk
    // from there is one triangle, from the sliver several.
    std::vector<TriangleIndex> near(dt0.triangle_count(), kNone);
    std::vector<Accepted> accepted;
    // The walk and the cavity test decide through the box filter of the
    // points' box (the same signs as the full predicates: the same points
    // accepted); a candidate outside the box is outside the hull, which
    // the unfiltered walk reports.
    Box2 box;
    for (const Point2 p : sub.points) box.add(p);
    BoxFilter filter;
    filter.set(box);
    for (const Candidate& k : cands) {
        if (accepted.size() >= budget) break;
        const Point2 c = centre[k.t];
        if (!std::isfinite(c.x) || !std::isfinite(c.y)) continue;
        // The triangle that the walk from k.t finds: the same one from
        // anywhere when c is strictly inside it, else walk from k.t.
        TriangleIndex u;
        if (box.contains(c)) {
            bool strict = false;
            u = kNone;
            if (near[k.t] != kNone) u = walk_to(sub.points, dt0, filter, c, near[k.t], strict);
            if (!strict) u = walk_to(sub.points, dt0, filter, c, k.t, strict);
        } else {
            u = locate_triangle(sub.points, dt0, c, k.t);
        }
        if (u == kNone || owner[u] != owner[k.t] || taken[u]) continue;
        assert(box.contains(c));  // in a triangle of dt0
        bool at_vertex = false;
        for (int i = 0; i < 3; ++i) at_vertex |= sub.points[dt0.triangles[3 * u + i]] == c;
        if (at_vertex || !clear_of_subsegments(sub, dt0, seg, filter, c, u, cavity, in_cavity)) continue;
        taken[u] = 1;
        for (const TriangleIndex t : cavity) near[t] = u;
        accepted.push_back({c, owner[k.t], u});
    }
    if (accepted.empty()) return;
    // Interior ids grouped by owner, in acceptance order within an owner.
    std::stable_sort(accepted.begin(), accepted.end(),
                     [](const Accepted& x, const Accepted& y) { return x.owner < y.owner; });
    if (insert_into(sub, accepted, cs.dt)) {
        append_interior(sub, accepted, nc);
        cs.stats.interior_points = accepted.size();
        return;
    }

    // Triangulate again with the interior points; drop those that cost a
    // subsegment its edge (not expected after the diametral test, but a
    // merely Delaunay subsegment may lose its last empty circle).
    Triangulation dt;
    for (int round = 0; round <= kMaxRepairRounds; ++round) {
        sub.points.resize(sub.ring_point_count);
        sub.points.reserve(sub.ring_point_count + accepted.size());
        for (const Accepted& a : accepted) sub.points.push_back(a.point);
        dt = triangulate(sub.points);
        std::vector<std::pair<Point2, Point2>> lost;  // diametral discs of lost subsegments
        for (VertexIndex v = 0; v < sub.ring_point_count; ++v)
            if (sub.next[v] != kNone && dt.find_edge(v, sub.next[v]) == kNone)
                lost.push_back({sub.points[v], sub.points[sub.next[v]]});
        if (lost.empty() && dt.duplicates.empty()) break;
        if (round == kMaxRepairRounds) {
            accepted.clear();
            sub.points.resize(sub.ring_point_count);
            dt = triangulate(sub.points);
            break;
        }
        // Drop the interior points within a few subsegment lengths of a lost
        // one, and any that coincided with another point.
        std::vector<std::uint8_t> drop(accepted.size(), 0);
        for (const Duplicate& d : dt.duplicates)
            if (d.vertex >= sub.ring_point_count) drop[d.vertex - sub.ring_point_count] = 1;
        for (std::size_t i = 0; i < accepted.size(); ++i)
            for (const auto& [a, b] : lost) {
                const Point2 m{(a.x + b.x) / 2, (a.y + b.y) / 2};
                if (dist2(accepted[i].point, m) <= 4.0 * dist2(a, b)) drop[i] = 1;
            }
        std::vector<Accepted> kept;
        for (std::size_t i = 0; i < accepted.size(); ++i)
            if (!drop[i]) kept.push_back(accepted[i]);
        if (kept.size() == accepted.size()) kept.clear();  // nothing identified: give all up
        accepted.swap(kept);
    }
    append_interior(sub, accepted, nc);
    cs.dt = std::move(dt);  // verified above for exactly these points
    cs.stats.interior_points = accepted.size();
}

}  // namespace cmbg::detail
