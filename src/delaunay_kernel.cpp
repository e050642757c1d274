// delaunay_kernel.cpp — the incremental kernel: visibility walk, 1->3 and
// 2->4 splits, Lawson flips, over a triangulation closed by ghost triangles
// (conventions in delaunay_kernel.hpp and delaunay.hpp).
//
// Every decision is exact: orient2d for the walk and the ghost "circles",
// incircle_sos (vertex ids as perturbation indices) for real flips. Both go
// through the box filter first (BoxFilter, delaunay_kernel.hpp: one error
// bound for all the points of the kernel's box instead of a permanent per
// call), which decides only where the full filter would decide the same.
//
// Cost (syn0, callgrind, session 7; the conforming slices, their interior
// points and the subset triangulations, 221 000 insertions): legalize
// 435 -> 277 M inclusive (2.24 M flip tests, 0.79 M flips before the
// interior points were shuffled), once the box-filtered incircle and the
// flip are written out in its loop (the call to must_flip and the copies of
// its points were a third of a test); a new triangle is three stores into
// arrays kept at their capacity instead of six push_backs (split_triangle
// 66 -> 41 M); finish 97 -> 86 M. Then, for the 1 203 subset
// triangulations (triangulate_subset, 109 000 insertions, 420 000 walk
// steps, 811 000 flip tests, 242 000 flips; same steps and triangles): the
// walk keeps each corner's difference to p and carries the crossed edge's
// two into the next triangle (one difference and one remainder per step,
// the ghost test on the apex alone), split and legalize are specialised on
// the tracking mode, the ghost-T2 flip test goes through the box filter in
// the loop (must_flip_hull cost 98 instructions a call) and the decided
// tests run in an inner loop without calls (fewer spills), finish compacts
// three halfedges at a time: DelaunayKernel::insert there 176.8 -> 150.1 M
// inclusive, split_triangle 19.4 -> 11.3 M, finish 32.3 -> 27.3 M. What is
// left is mostly the incircle arithmetic (~50 of ~115 instructions a flip
// test) and the per-halfedge work of finish.
#include "delaunay_kernel.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace cmbg {
namespace detail {
namespace {

/// Where the walk found a point.
enum class Where { Inside, OnEdge, OnVertex, Outside };

/// The next corner (and edge) of a triangle, counter-clockwise: (k + 1) % 3.
constexpr int kNextCorner[3] = {1, 2, 0};

}  // namespace

void BoxFilter::set(const Box2& box) {
    orient2d_err = incircle_err = kInfinity;
    if (box.empty()) return;
    // The larger side, rounded: no rounded difference of two points in the box exceeds it.
    const double d = std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
    const double d2 = d * d;  // bounds every rounded product of two differences
    // orient2d: permanent |l| + |r| <= d2 + d2; underflow mass 1.
    const double p2 = 2.0 * d2;
    if (std::isfinite(p2) && p2 >= detail::kMinPermanent && detail::kUnderflowMassScale <= p2)
        orient2d_err = detail::kOrient2dBound * p2;
    // incircle: each lift and each (|x| + |y|) of a minor <= 2 d2, a term
    // <= 4 d2^2, the permanent <= (4 + 4) d2^2 + 4 d2^2 = 12 d2^2 rounded;
    // mass = (1 + lifts) + |minors| <= (1 + 6 d2) + 6 d2, rounded as that.
    const double p4 = 12.0 * (d2 * d2);
    const double six = 6.0 * d2;
    const double mass = (1.0 + six) + six;
    if (std::isfinite(p4) && p4 >= detail::kMinPermanent && mass * detail::kUnderflowMassScale <= p4)
        incircle_err = detail::kIncircleBound * p4;
}

DelaunayKernel::DelaunayKernel(std::size_t point_count, bool tracking)
    : point_count_(point_count), track_(tracking), record_removed_(tracking), stack_(32) {}

void DelaunayKernel::grow() {
    const std::size_t size = std::max<std::size_t>(24, 2 * tri_.size());
    tri_.resize(size);
    twin_.resize(size);
}

bool DelaunayKernel::build(const std::vector<Point2>& points, const std::vector<VertexIndex>& order) {
    const std::size_t n = order.size();
    if (n < 3) return false;
    const Point2 p0 = points[order[0]];
    std::size_t j = 1;
    while (j < n && points[order[j]] == p0) ++j;
    if (j >= n) return false;
    const Point2 p1 = points[order[j]];
    std::size_t k = j + 1;
    while (k < n && orient2d(p0, p1, points[order[k]], &counters.predicates) == Sign::Zero) ++k;
    if (k >= n) return false;

    box_ = Box2{};
    for (const VertexIndex v : order) box_.add(points[v]);
    filter_.set(box_);
    pts_.reserve(n);
    gid_.reserve(n);
    // 2 (n + 1) - 4 triangles close n points and the ghost into a sphere.
    tri_.reserve(6 * n + 12);
    twin_.reserve(6 * n + 12);
    advise_huge_pages(pts_);
    advise_huge_pages(tri_);
    advise_huge_pages(twin_);
    tri_.resize(tri_.capacity());
    twin_.resize(twin_.capacity());
    used_ = 0;
    VertexIndex a = add_local(order[0], points[order[0]]);
    VertexIndex b = add_local(order[j], points[order[j]]);
    VertexIndex c = add_local(order[k], points[order[k]]);
    if (orient2d(p0, p1, pts_[c], &counters.predicates) == Sign::Negative) std::swap(b, c);
    const TriangleIndex t = new_triangle(a, b, c);
    const TriangleIndex g0 = new_triangle(b, a, kGhost);  // ghost of a -> b
    const TriangleIndex g1 = new_triangle(c, b, kGhost);  // ghost of b -> c
    const TriangleIndex g2 = new_triangle(a, c, kGhost);  // ghost of c -> a
    link(3 * t, 3 * g0);
    link(3 * t + 1, 3 * g1);
    link(3 * t + 2, 3 * g2);
    link(3 * g0 + 1, 3 * g2 + 2);  // a -> G  /  G -> a
    link(3 * g1 + 1, 3 * g0 + 2);  // b -> G  /  G -> b
    link(3 * g2 + 1, 3 * g1 + 2);  // c -> G  /  G -> c
    set_vertex_edge(a, 3 * t);
    set_vertex_edge(b, 3 * t + 1);
    set_vertex_edge(c, 3 * t + 2);
    last_ = t;
    for (std::size_t i = 1; i < n; ++i) {
        if (i == j || i == k) continue;
        (void)insert(order[i], points[order[i]]);
    }
    return true;
}

void DelaunayKernel::adopt(const std::vector<Point2>& points, Triangulation&& dt) {
    assert(dt.triangle_count() > 0 && dt.vertex_edge.size() == points.size());
    const std::size_t n = points.size();
    pts_ = points;
    box_ = Box2{};
    for (const Point2 p : points) box_.add(p);
    filter_.set(box_);
    gid_.resize(n);
    for (std::size_t v = 0; v < n; ++v) gid_[v] = static_cast<VertexIndex>(v);
    if (n > point_count_) point_count_ = n;
    if (track_) {
        lid_ = gid_;
        vertex_edge_ = std::move(dt.vertex_edge);
    }
    tri_ = std::move(dt.triangles);
    twin_ = std::move(dt.halfedges);
    used_ = tri_.size();
    // Room for the ghosts (one per hull edge) and two triangles per point
    // still to come in the caller's id space.
    const std::size_t hull_edges = dt.hull.size();
    const std::size_t room = used_ + 3 * hull_edges + 6 * (point_count_ > n ? point_count_ - n : 0);
    dt = Triangulation{};
    tri_.resize(room);
    twin_.resize(room);
    // Every hull halfedge u -> v gets its ghost (v, u, G); ghost_from[u] is
    // the ghost of the hull edge leaving u, whose G -> v side meets the
    // v -> G side of the ghost of the next hull edge.
    const auto real_halfedges = static_cast<HalfedgeIndex>(used_);
    std::vector<TriangleIndex> ghost_from(n, kNone);
    for (HalfedgeIndex e = 0; e < real_halfedges; ++e) {
        if (twin_[e] != kNone) continue;
        const VertexIndex u = tri_[e], v = tri_[next_halfedge(e)];
        const TriangleIndex g = new_triangle(v, u, kGhost);
        link(e, 3 * g);
        ghost_from[u] = g;
    }
    for (TriangleIndex g = real_halfedges / 3; g < used_ / 3; ++g) {
        const VertexIndex v = tri_[3 * g];  // the hull edge is u -> v
        assert(ghost_from[v] != kNone);
        link(3 * g + 2, 3 * ghost_from[v] + 1);
    }
    last_ = 0;
}

InsertResult DelaunayKernel::insert(VertexIndex gv, Point2 p, HalfedgeIndex hint) {
    removed_.clear();
    PredicateCounters* pc = &counters.predicates;
    cover(p);
    const VertexIndex* tri = tri_.data();
    const HalfedgeIndex* twin = twin_.data();
    const Point2* pts = pts_.data();
    const double err = filter_.orient2d_err;

    // Visibility walk. Start in a real triangle.
    TriangleIndex t = hint == kNone ? last_ : triangle_of(hint);
    if (is_ghost(t)) {
        for (int k = 0; k < 3; ++k) {
            const HalfedgeIndex e = 3 * t + k;
            if (tri[e] != kGhost && tri[next_halfedge(e)] != kGhost) {
                t = triangle_of(twin[e]);
                break;
            }
        }
    }
    // orient2d(pts[a], pts[b], p) from the corners' differences to p: the
    // box filter's determinant exactly as BoxFilter::orient2d evaluates it
    // ((a - p).x (b - p).y - (a - p).y (b - p).x), so the same signs; each
    // corner's difference is computed once per walk step and the two of the
    // edge crossed are carried into the next triangle.
    struct Diff {
        double x, y;
    };
    const auto diff = [&](VertexIndex v) { return Diff{pts[v].x - p.x, pts[v].y - p.y}; };
    const auto orient = [&](VertexIndex a, Diff da, VertexIndex b, Diff db) {
        const double det = da.x * db.y - da.y * db.x;
        if (std::fabs(det) > err) {  // det > err || -det > err
            ++pc->orient2d_calls;
            return det > 0 ? Sign::Positive : Sign::Negative;
        }
        return cmbg::orient2d(pts[a], pts[b], p, pc);
    };
    std::uint64_t steps = 1;
    Sign s[3] = {Sign::Positive, Sign::Positive, Sign::Positive};
    HalfedgeIndex base = 3 * t;
    Where where = Where::Inside;
    HalfedgeIndex at = kNone;
    {
        // The first triangle: its three edges from corner 0 on.
        const VertexIndex v[3] = {tri[base], tri[base + 1], tri[base + 2]};
        const Diff d[3] = {diff(v[0]), diff(v[1]), diff(v[2])};
        int k = 0;
        for (; k < 3; ++k) {
            const int k1 = kNextCorner[k];
            s[k] = orient(v[k], d[k], v[k1], d[k1]);
            if (s[k] == Sign::Negative) break;
        }
        if (k < 3) {
            // Across v[k] -> v[k1]: its twin entry runs a -> b = v[k1] -> v[k].
            HalfedgeIndex entry = twin[base + k];
            VertexIndex a = v[kNextCorner[k]], b = v[k];
            Diff da = d[kNextCorner[k]], db = d[k];
            for (;;) {
                const HalfedgeIndex ce = entry % 3;
                base = entry - ce;
                const int c1 = kNextCorner[ce], c2 = kNextCorner[c1];
                const VertexIndex x = tri[base + c2];  // the apex; a and b are real
                if (x == kGhost) {
                    where = Where::Outside;
                    at = entry;
                    break;
                }
                ++steps;
                const Diff dx = diff(x);
                // The entry edge is strictly behind p; then b -> x, x -> a.
                s[ce] = Sign::Positive;
                s[c1] = orient(b, db, x, dx);
                if (s[c1] == Sign::Negative) {
                    entry = twin[base + c1];  // x -> b
                    a = x;
                    da = dx;
                    continue;
                }
                s[c2] = orient(x, dx, a, da);
                if (s[c2] == Sign::Negative) {
                    entry = twin[base + c2];  // a -> x
                    b = x;
                    db = dx;
                    continue;
                }
                break;
            }
        }
    }
    counters.walk_steps += steps;
    if (where != Where::Outside) {
        int zeros = 0, zk = -1;
        for (int k = 0; k < 3; ++k)
            if (s[k] == Sign::Zero) ++zeros, zk = (zk < 0 ? k : zk);
        if (zeros == 0) {
            at = base;
        } else if (zeros == 1) {
            where = Where::OnEdge;
            at = base + zk;
        } else {
            assert(zeros == 2);
            // The vertex shared by the two zero edges: the end of the first.
            const int k2 = (s[(zk + 1) % 3] == Sign::Zero) ? zk : (zk + 2) % 3;
            where = Where::OnVertex;
            at = next_halfedge(base + k2);
        }
    }

    if (where == Where::OnVertex) {
        duplicates.push_back({gv, gid_[tri[at]]});
        return {false, gid_[tri[at]]};
    }
    const VertexIndex v = add_local(gv, p);
    if (where == Where::OnEdge) ++counters.edge_splits;
    if (track_)
        place<true>(where == Where::OnEdge, at, v);
    else
        place<false>(where == Where::OnEdge, at, v);
    return {true, kNone};
}

template <bool kTrack>
void DelaunayKernel::place(bool on_edge, HalfedgeIndex at, VertexIndex v) {
    if (on_edge)
        legalize<kTrack>(v, split_edge<kTrack>(at, v));
    else
        legalize<kTrack>(v, split_triangle<kTrack>(triangle_of(at), v));
}

template <bool kTrack>
std::size_t DelaunayKernel::split_triangle(TriangleIndex t, VertexIndex p) {
    //        c                    1->3 split: t keeps a -> b and becomes
    //       /|\                   (a, b, p); t1 = (b, c, p), t2 = (c, a, p).
    //      / p \                  The edges opposite p are queued for
    //     /_/ \_\                 legalisation.
    //    a ----- b
    const TriangleIndex t1 = add_triangles(2), t2 = t1 + 1;  // every slot written below
    VertexIndex* tri = tri_.data();
    HalfedgeIndex* twin = twin_.data();
    const HalfedgeIndex e0 = 3 * t, e1 = e0 + 1, e2 = e0 + 2;
    const VertexIndex a = tri[e0], b = tri[e1], c = tri[e2];
    const HalfedgeIndex h1 = twin[e1], h2 = twin[e2];
    const HalfedgeIndex n1 = 3 * t1, n2 = 3 * t2;
    tri[n1] = b;
    tri[n1 + 1] = c;
    tri[n1 + 2] = p;
    tri[n2] = c;
    tri[n2 + 1] = a;
    tri[n2 + 2] = p;
    tri[e2] = p;
    twin[e1] = n1 + 2, twin[n1 + 2] = e1;
    twin[e2] = n2 + 1, twin[n2 + 1] = e2;
    twin[n1] = h1, twin[h1] = n1;
    twin[n1 + 1] = n2 + 2, twin[n2 + 2] = n1 + 1;
    twin[n2] = h2, twin[h2] = n2;
    if (kTrack) {
        set_vertex_edge(p, e2);
        set_vertex_edge(a, e0);
        set_vertex_edge(b, n1);
        set_vertex_edge(c, n2);
    }
    HalfedgeIndex* queue = stack_.data();  // (halfedge, its next) pairs
    queue[0] = e0, queue[1] = e1;
    queue[2] = n1, queue[3] = n1 + 1;
    queue[4] = n2, queue[5] = n2 + 1;
    last_ = t;
    return 3;
}

template <bool kTrack>
std::size_t DelaunayKernel::split_edge(HalfedgeIndex e, VertexIndex p) {
    //          c                 p on edge a -> b of T1 = (a, b, c), whose
    //         / \                twin b -> a is in T2 = (b, a, d) (d may be
    //        /   \               the ghost vertex). 2->4 split:
    //       a--p--b              T1 = (a, p, c), N1 = (p, b, c),
    //        \   /               T2 = (b, p, d), N2 = (p, a, d).
    //         \ /
    //          d
    const HalfedgeIndex f = twin_[e];
    const HalfedgeIndex e1 = next_halfedge(e), e2 = prev_halfedge(e);
    const HalfedgeIndex f1 = next_halfedge(f), f2 = prev_halfedge(f);
    const VertexIndex a = tri_[e], b = tri_[e1], c = tri_[e2], d = tri_[f2];
    const HalfedgeIndex he1 = twin_[e1], hf1 = twin_[f1];
    const TriangleIndex n1 = new_triangle(p, b, c);
    const TriangleIndex n2 = new_triangle(p, a, d);
    tri_[e1] = p;
    tri_[f1] = p;
    link(e, 3 * n2);
    link(f, 3 * n1);
    link(e1, 3 * n1 + 2);
    link(f1, 3 * n2 + 2);
    link(3 * n1 + 1, he1);
    link(3 * n2 + 1, hf1);
    if (kTrack) {
        if (record_removed_) {
            removed_.push_back(gid_[a]);
            removed_.push_back(gid_[b]);
        }
        set_vertex_edge(a, e);
        set_vertex_edge(b, f);
        set_vertex_edge(c, e2);
        set_vertex_edge(d, f2);
        set_vertex_edge(p, e1);
    }
    HalfedgeIndex* queue = stack_.data();  // (halfedge, its next) pairs
    queue[0] = e2, queue[1] = e;
    queue[2] = 3 * n1 + 1, queue[3] = 3 * n1 + 2;
    queue[4] = f2, queue[5] = f;
    queue[6] = 3 * n2 + 1, queue[7] = 3 * n2 + 2;
    last_ = triangle_of(e);
    return 4;
}

bool DelaunayKernel::must_flip_hull(VertexIndex a, VertexIndex b, VertexIndex q, VertexIndex p) {
    // Points exactly on the hull line but outside the hull edge keep that
    // edge (collinear hull vertices); a point on the edge itself was split
    // into it by the walk, so "strictly beyond" is the whole test.
    // legalize tries the box filter first; this is the full predicate.
    PredicateCounters* pc = &counters.predicates;
    if (a == kGhost) return cmbg::orient2d(pts_[q], pts_[b], pts_[p], pc) == Sign::Positive;
    return cmbg::orient2d(pts_[a], pts_[q], pts_[p], pc) == Sign::Positive;
}

bool DelaunayKernel::must_flip_exact(VertexIndex a, VertexIndex b, VertexIndex q, VertexIndex p) {
    // incircle_sos split in two: the full filter (and exact stage), then
    // the perturbation only for an exact tie.
    PredicateCounters* pc = &counters.predicates;
    const Point2 pb = pts_[b], pa = pts_[a], pq = pts_[q], pp = pts_[p];
    const Sign s = cmbg::incircle(pb, pa, pq, pp, pc);
    if (s != Sign::Zero) return s == Sign::Positive;
    return incircle_tiebreak(pb, pa, pq, pp, gid_[b], gid_[a], gid_[q], gid_[p], pc) == Sign::Positive;
}

template <bool kTrack>
void DelaunayKernel::legalize(VertexIndex p, std::size_t queued) {
    // Every queued halfedge e = a -> b has apex p; its twin f lies in
    // T2 = (b, a, q). Flip iff p is inside T2's circle (for a ghost T2:
    // strictly beyond its hull edge). The common case, a real T2 whose sign
    // the box filter settles, is written out here (the incircle of
    // BoxFilter::incircle(pb, pa, pq, pp)); the hull and the undecided calls
    // go out of line. Nothing here reallocates the arrays read in place;
    // the queue (stack_, kept at its capacity) is LIFO as before and holds
    // each halfedge with its next one (known where it is queued).
    //
    //        p                       p
    //      /   \                   / | \ .
    //     / T1  \    flip a-b     /  |  \       T1' = (a, q, p)
    //    a ----- b   ======>     a T1'|T2' b     T2' = (b, p, q)
    //     \ T2  /                 \  |  /
    //      \   /                   \ | /
    //        q                       q       (halfedge e keeps vertex a)
    const Point2 pp = pts_[p];
    const Point2* pts = pts_.data();
    VertexIndex* tri = tri_.data();
    HalfedgeIndex* twin = twin_.data();
    HalfedgeIndex* vertex_edge = vertex_edge_.data();
    HalfedgeIndex* queue = stack_.data();
    std::size_t top = queued, room = stack_.size() / 2;
    const double err = filter_.incircle_err, orient_err = filter_.orient2d_err;
    std::uint64_t flips = 0, decided = 0, orient_decided = 0;
    const bool record = kTrack && record_removed_;
    // The flip of a-b (the queue has room for two more).
    const auto flip_edge = [&](HalfedgeIndex e, HalfedgeIndex e1, HalfedgeIndex f, HalfedgeIndex f2, VertexIndex a,
                               VertexIndex b, VertexIndex q) {
        const HalfedgeIndex f1 = next_halfedge(f);
        const HalfedgeIndex he1 = twin[e1], hf1 = twin[f1];
        tri[e1] = q;
        tri[f1] = p;
        twin[e] = hf1, twin[hf1] = e;
        twin[f] = he1, twin[he1] = f;
        twin[e1] = f1, twin[f1] = e1;
        if (kTrack) {
            if (a != kGhost) vertex_edge[a] = e;
            if (b != kGhost) vertex_edge[b] = f;
            vertex_edge[p] = f1;
            vertex_edge[q] = e1;
        }
        ++flips;
        queue[2 * top] = e, queue[2 * top + 1] = e1;  // T1' = (a, q, p): e = a -> q, e1 = q -> p
        queue[2 * top + 2] = f2, queue[2 * top + 3] = f;  // T2' = (b, p, q): f2 = q -> b, f = b -> p
        top += 2;
    };
    // The inner loop makes no calls (so that its values stay in registers):
    // a test the filters leave undecided, a flip when the queue is full or
    // the removed edges are listed, leave it for the code after it, which
    // then resumes with the same queue.
    enum class Stop { Empty, Undecided, Flip };
    for (;;) {
        Stop stop = Stop::Empty;
        HalfedgeIndex e = 0, e1 = 0, f = 0, f2 = 0;
        VertexIndex a = 0, b = 0, q = 0;
        while (top > 0) {
            --top;
            e = queue[2 * top], e1 = queue[2 * top + 1];  // e1 == next_halfedge(e)
            f = twin[e];
            f2 = prev_halfedge(f);
            a = tri[e], b = tri[e1], q = tri[f2];  // and tri[prev_halfedge(e)] == p
            if (q == kGhost) continue;  // T1 = (a, b, p) is real: p is inside the hull
            bool flip;
            if (a == kGhost || b == kGhost) {
                // T2 is a ghost: flip iff p is strictly beyond its hull edge
                // (see must_flip_hull), orient2d(u, w, p) > 0 through the box
                // filter (BoxFilter::orient2d's evaluation).
                const Point2 u = a == kGhost ? pts[q] : pts[a], w = a == kGhost ? pts[b] : pts[q];
                const double det = (u.x - pp.x) * (w.y - pp.y) - (u.y - pp.y) * (w.x - pp.x);
                if (!(std::fabs(det) > orient_err)) {
                    stop = Stop::Undecided;
                    break;
                }
                ++orient_decided;
                flip = det > 0;
            } else {
                const double adx = pts[b].x - pp.x, ady = pts[b].y - pp.y;
                const double bdx = pts[a].x - pp.x, bdy = pts[a].y - pp.y;
                const double cdx = pts[q].x - pp.x, cdy = pts[q].y - pp.y;
                const double alift = adx * adx + ady * ady;
                const double blift = bdx * bdx + bdy * bdy;
                const double clift = cdx * cdx + cdy * cdy;
                const double det = alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
                                   clift * (adx * bdy - bdx * ady);
                if (!(std::fabs(det) > err)) {
                    stop = Stop::Undecided;
                    break;
                }
                ++decided;
                flip = det > 0;
            }
            if (!flip) continue;
            if (record || top + 2 > room) {
                stop = Stop::Flip;
                break;
            }
            flip_edge(e, e1, f, f2, a, b, q);
        }
        if (stop == Stop::Empty) break;
        if (stop == Stop::Undecided &&
            !(a == kGhost || b == kGhost ? must_flip_hull(a, b, q, p) : must_flip_exact(a, b, q, p)))
            continue;
        if (record) {
            removed_.push_back(a == kGhost ? kGhost : gid_[a]);
            removed_.push_back(b == kGhost ? kGhost : gid_[b]);
        }
        if (top + 2 > room) {
            stack_.resize(4 * room);
            queue = stack_.data();
            room = stack_.size() / 2;
        }
        flip_edge(e, e1, f, f2, a, b, q);
    }
    counters.flips += flips;
    counters.predicates.incircle_calls += decided;
    counters.predicates.orient2d_calls += orient_decided;
}

HalfedgeIndex DelaunayKernel::find_edge(VertexIndex a, VertexIndex b) const {
    assert(track_);
    const HalfedgeIndex start = edge_of(a);
    if (start == kNone || b >= lid_.size() || lid_[b] == kNone) return kNone;
    const VertexIndex lb = lid_[b];
    HalfedgeIndex e = start;
    do {
        if (tri_[next_halfedge(e)] == lb) return e;
        e = twin_[prev_halfedge(e)];
    } while (e != start);
    return kNone;
}

DelaunayKernel::Crossing DelaunayKernel::walk_segment(VertexIndex ga, VertexIndex gb,
                                                      const std::vector<VertexIndex>& next) {
    Crossing out;
    const auto constrained = [&](VertexIndex u, VertexIndex w) {
        const VertexIndex gu = gid_[u], gw = gid_[w];
        if (next[gu] == gw || next[gw] == gu) {
            out.cross_a = gu;
            out.cross_b = gw;
            return true;
        }
        return false;
    };
    PredicateCounters* pc = &counters.predicates;
    const VertexIndex a = lid_[ga], b = lid_[gb];
    const Point2 pa = pts_[a], pb = pts_[b];
    // The triangle (a, u, w) around a whose wedge holds b.
    const HalfedgeIndex start = vertex_edge_[a];
    HalfedgeIndex e = start;
    VertexIndex right = kNone, left = kNone;
    do {
        const VertexIndex u = tri_[next_halfedge(e)], w = tri_[prev_halfedge(e)];
        if (u != kGhost && w != kGhost) {
            const Sign su = orient2d(pa, pts_[u], pb, pc), sw = orient2d(pa, pts_[w], pb, pc);
            if (su == Sign::Zero || sw == Sign::Zero) {
                // b is on the line of an edge at a; that vertex is between a
                // and b (ab is not an edge) exactly when it is on the segment.
                const VertexIndex z = su == Sign::Zero ? u : w;
                if (dot2d(pa, pb, pts_[z], pc) == Sign::Negative) {
                    out.on_segment = gid_[z];
                    return out;
                }
            } else if (su == Sign::Positive && sw == Sign::Negative) {
                right = u;
                left = w;
                break;
            }
        }
        e = twin_[prev_halfedge(e)];
    } while (e != start);
    if (right == kNone) return out;  // not reached for a segment inside the hull
    if (constrained(right, left)) return out;
    // Score: the angle at c, by its cotangent (smaller = larger angle). A
    // construction that only chooses where to split, never topology.
    VertexIndex best = kNone;
    double best_cot = 0.0;
    const auto consider = [&](VertexIndex c) {
        const Point2 pcv = pts_[c];
        const double ux = pa.x - pcv.x, uy = pa.y - pcv.y, vx = pb.x - pcv.x, vy = pb.y - pcv.y;
        const double cross = std::fabs(ux * vy - uy * vx);
        const double cot = (ux * vx + uy * vy) / cross;
        if (best == kNone || cot < best_cot) best = c, best_cot = cot;
    };
    consider(right);
    consider(left);
    // Cross edge right -> left; the next triangle is across its twin.
    HalfedgeIndex h = twin_[next_halfedge(e)];  // left -> right in the next triangle
    for (;;) {
        const VertexIndex x = tri_[prev_halfedge(h)];
        if (x == b) break;
        assert(x != kGhost);
        const Sign sx = orient2d(pa, pb, pts_[x], pc);
        if (sx == Sign::Zero) {  // x on the open segment
            out.on_segment = gid_[x];
            return out;
        }
        consider(x);
        // Triangle (left, right, x): halfedges h = left -> right, right -> x, x -> left.
        if (sx == Sign::Positive) {  // x is left: the segment leaves across right -> x
            left = x;
            h = twin_[next_halfedge(h)];
        } else {  // x is right: it leaves across x -> left
            right = x;
            h = twin_[prev_halfedge(h)];
        }
        if (constrained(right, left)) return out;
    }
    out.encroacher = gid_[best];
    return out;
}

void DelaunayKernel::link_edges(VertexIndex gv, std::vector<VertexIndex>& out) const {
    const HalfedgeIndex start = edge_of(gv);
    HalfedgeIndex e = start;
    do {
        const VertexIndex u = tri_[next_halfedge(e)], w = tri_[prev_halfedge(e)];
        if (u != kGhost && w != kGhost) {
            out.push_back(gid_[u]);
            out.push_back(gid_[w]);
        }
        e = twin_[prev_halfedge(e)];
    } while (e != start);
}

void DelaunayKernel::finish(Triangulation& out) {
    const std::size_t nt = used_ / 3;
    VertexIndex* tri = tri_.data();
    HalfedgeIndex* twin = twin_.data();
    // first[t]: the first halfedge of triangle t once the ghosts are
    // dropped, kNone for a ghost.
    std::vector<HalfedgeIndex> first(nt);
    HalfedgeIndex count3 = 0;
    for (TriangleIndex t = 0; t < nt; ++t) {
        const VertexIndex* v = tri + 3 * t;
        const bool ghost = (v[0] == kGhost) | (v[1] == kGhost) | (v[2] == kGhost);
        first[t] = ghost ? kNone : count3;
        count3 += ghost ? 0 : 3;
    }
    const TriangleIndex count = count3 / 3;
    // Compact in place (a triangle only moves down, and first is separate);
    // on the way, vertex_edge[v] = the hull halfedge leaving v if any, else
    // the first halfedge leaving v, and the smallest hull vertex.
    out.vertex_edge.assign(point_count_, kNone);
    HalfedgeIndex* vertex_edge = out.vertex_edge.data();
    const VertexIndex* gid = gid_.data();
    VertexIndex hull_start = kNone;
    std::size_t hull_edges = 0;
    const HalfedgeIndex* first_of = first.data();
    const auto moved = [first_of](HalfedgeIndex old) {  // old's index once compacted, kNone for a ghost's
        const TriangleIndex old_t = triangle_of(old);
        const HalfedgeIndex across = first_of[old_t];
        return across == kNone ? kNone : across + (old - 3 * old_t);
    };
    const auto leave = [&](VertexIndex v, HalfedgeIndex ne, HalfedgeIndex tw) {
        if (tw == kNone) {
            vertex_edge[v] = ne;
            hull_start = std::min(hull_start, v);
            ++hull_edges;
        } else if (vertex_edge[v] == kNone) {
            vertex_edge[v] = ne;
        }
    };
    for (TriangleIndex t = 0; t < nt; ++t) {
        const HalfedgeIndex f0 = first_of[t];
        if (f0 == kNone) continue;
        // The three halfedges written out; all read before any is written
        // (f0 <= 3t, so the writes land on this triangle or earlier ones).
        const HalfedgeIndex e0 = 3 * t;
        const VertexIndex v0 = gid[tri[e0]], v1 = gid[tri[e0 + 1]], v2 = gid[tri[e0 + 2]];
        const HalfedgeIndex w0 = moved(twin[e0]), w1 = moved(twin[e0 + 1]), w2 = moved(twin[e0 + 2]);
        tri[f0] = v0;
        tri[f0 + 1] = v1;
        tri[f0 + 2] = v2;
        twin[f0] = w0;
        twin[f0 + 1] = w1;
        twin[f0 + 2] = w2;
        leave(v0, f0, w0);
        leave(v1, f0 + 1, w1);
        leave(v2, f0 + 2, w2);
    }
    tri_.resize(3 * static_cast<std::size_t>(count));
    twin_.resize(3 * static_cast<std::size_t>(count));
    out.triangles = std::move(tri_);
    out.halfedges = std::move(twin_);
    out.hull.clear();
    out.hull.reserve(hull_edges);
    if (hull_start != kNone) {
        VertexIndex v = hull_start;
        do {
            out.hull.push_back(v);
            v = out.triangles[next_halfedge(out.vertex_edge[v])];
        } while (v != hull_start && out.hull.size() <= point_count_);
    }
    std::sort(duplicates.begin(), duplicates.end(),
              [](const Duplicate& l, const Duplicate& r) { return l.vertex < r.vertex; });
    out.duplicates = std::move(duplicates);
    out.counters = counters;
    tri_.clear();
    twin_.clear();
    used_ = 0;
    vertex_edge_.clear();
    pts_.clear();
    gid_.clear();
    lid_.clear();
    duplicates.clear();
    last_ = kNone;
}

}  // namespace detail
}  // namespace cmbg
