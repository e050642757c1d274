// brep_repair.cpp — repair_pinches (brep.hpp): separate the sheets that
// meet at a non-manifold edge or a pinched vertex, the defects a
// Boissonnat–Geiger slab surface can leave where two T1 fans touch.
//
// Step 1, edges with more than two faces. Looking along the edge from its
// lower-indexed endpoint a to b, the faces are sorted by the angle of their
// third vertex about the axis a->b (right-handed), exactly: a reference face
// splits the turn into the ray (0), the open half-turn where
// orient3d(a, b, c_ref, c) < 0, the opposite ray (pi), and the other
// half-turn; inside a half-turn orient3d(a, b, c1, c2) < 0 puts c2 after c1.
//
//          b->a face (interior at larger angles)
//              \   solid wedge
//               \________  a->b face (interior at smaller angles)
//              axis a->b, seen from its tip
//
// With outward orientation a face using the edge as b->a has the solid on
// its counter-clockwise side, a face using a->b on its clockwise side, so
// each b->a face is paired with the next face counter-clockwise, which must
// be a->b. When the directions do not alternate this way the edge is
// counted as unpaired and its unmatched faces stay unpaired.
//
// Step 1b, two voids along an edge. Around an edge of 2k alternating
// faces there are exactly two pairings that keep the orientation: across
// the solid wedges (step 1) and across the void wedges (each a->b face
// with the next face counter-clockwise). Step 1 seals each solid wedge on
// its own copy of the edge: it separates SOLIDS that touch along the edge
// (two cubes sharing an edge) and keeps the void connected through it. At
// an end vertex the faces' link is a curve on a small sphere with the edge
// as a node; two solids touching there are two loops through the node
// bounding solid lobes, and step 1 keeps the two loops apart (two fans, the
// vertex splits). When VOIDS touch along the edge (a block with two
// cavities sharing an edge; two hole tubes closing onto one interior edge
// of a slice), the loops bound void lobes and step 1 joins them into one
// loop: one fan, no split, and the edge keeps its faces. The other
// smoothing of that node cuts the one loop at the node into two (an
// oriented loop reconnected at two points in the orientation-keeping way
// is two loops), so pairing across the voids separates the voids: each
// keeps its own copy of the edge, the solid stays connected across it
// (as a sliver of zero width) and the volume, faces and points are
// unchanged. So: an edge between listed vertices whose step-1 pairing
// leaves more than two faces on one copy (one pair of fans of its two
// ends) is paired across its voids instead, in edge order, when that
// leaves at most two faces on every copy and keeps every other such edge
// at its two ends separated that was. Every decision reads the stars of
// the edge's two ends and the exact angular order; an edge step 1
// separates is never changed. plan_pinch_repair (the pipeline's final
// repair) and repair_pinches with PinchPairing::SeparateVoids do step 1b;
// with SolidWedgesOnly it does not (the plane settling asks that which
// in-plane edges the old rule cannot split, and unites the calls there:
// see docs/FIDELITY.md).
// Cost: nothing more where no edge has more than two faces; per such edge
// one join of each end's star; per edge step 1 leaves, a few more joins
// of its ends and of the ends of the other such edges there (O(k d log d)
// at a vertex of d corners with k of them), and one more plan of the
// listed vertices when some edge changes.
//
// Step 2, vertices. The corners at a vertex are joined through paired
// halfedges (two-face edges are paired with their twin); every vertex whose
// corners form k > 1 fans keeps the fan with the smallest corner and gives
// each other fan a new copy of itself (same coordinates), appended in
// (vertex, fan) order. Step 1's pairing turns into vertex splits at the
// edge's endpoints here, which separates the edge.
//
// Locality: every face around an edge at v has v, so v's fans are decided
// by v's star alone (its corners, the halfedges into and out of v grouped
// by their other endpoint, which are exactly the edges at v with all their
// faces; an edge between two listed vertices is paired from each end, with
// the same halfedges in the same order, so the same way). plan_pinch_repair
// decides the listed vertices this way without changing the mesh,
// apply_pinch_repair carries the plan out, and repair_pinches lists every
// vertex. The pipeline lists only the topology check's pinched vertices and
// endpoints of non-manifold edges (at any other vertex every edge has at
// most two faces, so its fans are the check's fans: one) and updates the
// check's report instead of checking again (update_report_after_repair, at
// the end).
#include <algorithm>
#include <cassert>
#include <iterator>
#include <numeric>
#include <utility>

#include "brep_check_internal.hpp"
#include "brep_internal.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/predicates.hpp"

namespace cmbg {
namespace detail {
namespace {

/// Start vertex of halfedge h.
std::uint32_t source(const TriangleMesh& m, std::uint32_t h) { return m.triangles[h / 3][h % 3]; }
/// End vertex of halfedge h.
std::uint32_t target(const TriangleMesh& m, std::uint32_t h) { return source(m, next(HalfedgeId{h}).idx); }

/// A face around an edge: its halfedge there, third vertex and angular class.
struct Wing {
    std::uint32_t halfedge = kNone;
    std::uint32_t pos = 0;  ///< index of the halfedge in the edge's list
    Point3 apex;            ///< the face's vertex off the edge
    int half = 0;           ///< 0: reference ray, 1: first half-turn, 2: opposite ray, 3: second half-turn
    bool forward = false;   ///< uses the edge as a->b
};

/// Pairs the faces around an edge with more than two faces (see step 1),
/// given its halfedges[0 .. n) in ascending order; each matched pair of
/// positions in that list goes to `pairs`. Across the solid wedges (each
/// b->a face with the next face counter-clockwise) or, with `voids`, across
/// the void wedges (each a->b face with the next). False when the face
/// directions do not alternate (some face stays unmatched).
bool pair_around_edge(const TriangleMesh& mesh, const std::uint32_t* halfedges, std::size_t n, bool voids,
                      std::vector<Wing>& wings, std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
    const std::uint32_t h0 = halfedges[0];
    const std::uint32_t va = std::min(source(mesh, h0), target(mesh, h0));
    const std::uint32_t vb = std::max(source(mesh, h0), target(mesh, h0));
    const Point3& a = mesh.vertices[va];
    const Point3& b = mesh.vertices[vb];

    wings.clear();
    for (std::size_t k = 0; k < n; ++k) {
        Wing w;
        w.halfedge = halfedges[k];
        w.pos = static_cast<std::uint32_t>(k);
        w.apex = mesh.vertices[source(mesh, prev(HalfedgeId{w.halfedge}).idx)];
        w.forward = source(mesh, w.halfedge) == va;
        wings.push_back(w);
    }
    // Reference: the first face with nonzero area; a projection where it keeps its area.
    int drop = -1;
    std::size_t ref = 0;
    for (; ref < wings.size() && drop < 0; ++ref)
        for (int d = 2; d >= 0 && drop < 0; --d)
            if (orient2d(project(a, d), project(b, d), project(wings[ref].apex, d)) != Sign::Zero)
                drop = d;
    if (drop < 0) return false;  // every face degenerate: no angles to sort by
    const Point3 c_ref = wings[ref - 1].apex;
    const Sign ref_side = orient2d(project(a, drop), project(b, drop), project(c_ref, drop));
    for (Wing& w : wings) {
        const Sign s = orient3d(a, b, c_ref, w.apex);
        if (s == Sign::Negative) {
            w.half = 1;
        } else if (s == Sign::Positive) {
            w.half = 3;
        } else {
            const Sign side = orient2d(project(a, drop), project(b, drop), project(w.apex, drop));
            w.half = side == negate(ref_side) ? 2 : 0;  // on the line ab (degenerate): ray 0
        }
    }
    std::sort(wings.begin(), wings.end(), [&](const Wing& p, const Wing& q) {
        if (p.half != q.half) return p.half < q.half;
        if (p.half == 1 || p.half == 3) {
            const Sign s = orient3d(a, b, p.apex, q.apex);
            if (s != Sign::Zero) return s == Sign::Negative;
        }
        return p.halfedge < q.halfedge;
    });
    std::size_t matched = 0;
    std::vector<char> used(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        // Solid wedge: b->a then a->b counter-clockwise; void wedge: the reverse.
        if (wings[i].forward != voids || wings[j].forward == voids || used[i] || used[j]) continue;
        used[i] = used[j] = 1;
        matched += 2;
        pairs.emplace_back(wings[i].pos, wings[j].pos);
    }
    return matched == n;
}

/// A halfedge into or out of the vertex being decided.
struct Incident {
    std::uint32_t other;     ///< its endpoint other than the vertex
    std::uint32_t halfedge;
    std::uint32_t local;     ///< its face's corner at the vertex, as an index into the star
};

/// A non-manifold edge whose two endpoints are listed, and its pairing.
struct EdgePairing {
    std::uint32_t lo = kNone, hi = kNone;  ///< endpoints, lo < hi
    bool complete = false;  ///< the solid-wedge pairing matches every face
    bool voids = false;     ///< paired across the void wedges instead
};

/// The pairing chosen for the edge (lo, hi): across voids or not (solid
/// wedges for every edge not listed).
bool across_voids(const std::vector<EdgePairing>& pairings, std::uint32_t lo, std::uint32_t hi) {
    const auto it = std::lower_bound(pairings.begin(), pairings.end(), std::make_pair(lo, hi),
                                     [](const EdgePairing& e, const std::pair<std::uint32_t, std::uint32_t>& k) {
                                         return std::make_pair(e.lo, e.hi) < k;
                                     });
    return it != pairings.end() && it->lo == lo && it->hi == hi && it->voids;
}

/// Reused buffers of join_corners and plan_vertex.
struct Scratch {
    std::vector<Incident> incident;
    std::vector<std::uint32_t> halfedges;
    std::vector<Wing> wings;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<std::uint32_t> parent;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> fan_corner;  ///< (fan root, corner index)

    /// Root of corner x's fan (path halving).
    std::uint32_t find(std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    /// Joins the fans of corners x and y; the smaller corner index is the root.
    void unite(std::uint32_t x, std::uint32_t y) {
        x = find(x);
        y = find(y);
        if (x != y) parent[std::max(x, y)] = std::min(x, y);
    }
};

/// Joins vertex v's corners star[0 .. d) into fans: through the twins of
/// two-face edges and the pairs of each edge with more than two faces
/// (paired as `pairings` says). Leaves the halfedges at v in s.incident
/// (by other endpoint, then halfedge) and the fans in s.parent. With
/// `plan`, counts each edge with more than two faces at its lower
/// endpoint; with `found`, lists those towards a listed higher endpoint
/// (`listed`, ascending). Returns whether every edge at v has two faces.
bool join_corners(const TriangleMesh& mesh, std::uint32_t v, const std::uint32_t* star, std::uint32_t d,
                  const std::vector<EdgePairing>& pairings, Scratch& s, PinchPlan* plan,
                  const std::vector<std::uint32_t>* listed, std::vector<EdgePairing>* found) {
    s.incident.clear();
    for (std::uint32_t j = 0; j < d; ++j) {
        const std::uint32_t c = star[j], p = prev(HalfedgeId{c}).idx;
        s.incident.push_back({target(mesh, c), c, j});
        s.incident.push_back({source(mesh, p), p, j});
    }
    std::sort(s.incident.begin(), s.incident.end(), [](const Incident& x, const Incident& y) {
        return x.other != y.other ? x.other < y.other : x.halfedge < y.halfedge;
    });
    s.parent.resize(d);
    std::iota(s.parent.begin(), s.parent.end(), std::uint32_t{0});
    bool plain = true;  // every edge at v has two faces
    for (std::size_t a = 0, b = 0; a < s.incident.size(); a = b) {
        while (b < s.incident.size() && s.incident[b].other == s.incident[a].other) ++b;
        const std::size_t n = b - a;
        if (n != 2) plain = false;
        if (n == 2) {
            s.unite(s.incident[a].local, s.incident[a + 1].local);  // twins
        } else if (n > 2) {
            const std::uint32_t w = s.incident[a].other;
            const bool voids = across_voids(pairings, std::min(v, w), std::max(v, w));
            s.halfedges.clear();
            for (std::size_t k = a; k < b; ++k) s.halfedges.push_back(s.incident[k].halfedge);
            s.pairs.clear();
            const bool all = pair_around_edge(mesh, s.halfedges.data(), n, voids, s.wings, s.pairs);
            if (v < w && plan) {  // counted once, at the lower endpoint
                if (all) ++plan->report.edges_split;
                else ++plan->report.edges_unpaired;
                if (voids) ++plan->report.edges_split_across_voids;
            }
            if (v < w && found && std::binary_search(listed->begin(), listed->end(), w))
                found->push_back({v, w, all, false});
            for (const auto& [p, q] : s.pairs) s.unite(s.incident[a + p].local, s.incident[a + q].local);
        }
    }
    return plain;
}

/// Decides vertex v from its corners star[0 .. d) (ascending; at position
/// offset of the stars given): joins the corners into fans and adds v's
/// split, if any, to the plan.
void plan_vertex(const TriangleMesh& mesh, std::uint32_t v, const std::uint32_t* star, std::uint32_t d,
                 std::uint32_t offset, const std::vector<EdgePairing>& pairings, Scratch& s, PinchPlan& plan,
                 const std::vector<std::uint32_t>* listed, std::vector<EdgePairing>* found) {
    const bool plain = join_corners(mesh, v, star, d, pairings, s, &plan, listed, found);

    // Fans in order of their roots (smallest corners); the first keeps v,
    // each further fan gets a new copy.
    s.fan_corner.clear();
    for (std::uint32_t j = 0; j < d; ++j) s.fan_corner.emplace_back(s.find(j), j);
    std::sort(s.fan_corner.begin(), s.fan_corner.end());
    const std::uint32_t nv = static_cast<std::uint32_t>(mesh.vertices.size());
    std::uint32_t current = v;
    for (std::size_t i = 0; i < s.fan_corner.size(); ++i) {
        if (i > 0 && s.fan_corner[i].first != s.fan_corner[i - 1].first) {
            if (current == v) {  // its second fan
                ++plan.report.vertices_split;
                if (plan.report.first_split_vertices.size() < kReportListed)
                    plan.report.first_split_vertices.push_back(v);
                if (!plain) plan.plain = false;
                plan.fans.push_back({v, v, offset + s.fan_corner[0].second});
            }
            current = nv + static_cast<std::uint32_t>(plan.copied.size());
            plan.copied.push_back(v);
            ++plan.report.vertices_added;
            plan.fans.push_back({v, current, offset + s.fan_corner[i].second});
        }
        if (current != v) plan.rewrites.emplace_back(star[s.fan_corner[i].second], current);
    }
}

/// Every listed vertex decided with the given pairings, in order.
PinchPlan plan_all(const TriangleMesh& mesh, const VertexStars& stars, const std::vector<EdgePairing>& pairings,
                   Scratch& scratch, std::vector<EdgePairing>* found) {
    PinchPlan plan;
    for (std::size_t i = 0; i < stars.vertices.size(); ++i) {
        const std::uint32_t b = stars.begin[i], e = stars.begin[i + 1];
        plan_vertex(mesh, stars.vertices[i], stars.corners.data() + b, e - b, b, pairings, scratch, plan,
                    &stars.vertices, found);
    }
    return plan;
}

/// The fan of each face on the edge (v, w) at v (by halfedge, ascending),
/// with the pairings given; v is listed.
void fans_on_edge(const TriangleMesh& mesh, const VertexStars& stars, std::uint32_t v, std::uint32_t w,
                  const std::vector<EdgePairing>& pairings, Scratch& s, std::vector<std::uint32_t>& out) {
    const std::size_t i = static_cast<std::size_t>(
        std::lower_bound(stars.vertices.begin(), stars.vertices.end(), v) - stars.vertices.begin());
    assert(i < stars.vertices.size() && stars.vertices[i] == v);
    const std::uint32_t b = stars.begin[i], e = stars.begin[i + 1];
    (void)join_corners(mesh, v, stars.corners.data() + b, e - b, pairings, s, nullptr, nullptr, nullptr);
    out.clear();
    for (const Incident& x : s.incident)
        if (x.other == w) out.push_back(s.find(x.local));
}

/// Whether edge `e` keeps at most two faces on each copy (pair of fans of
/// its two ends) with the pairings given.
bool edge_separated(const TriangleMesh& mesh, const VertexStars& stars, const EdgePairing& e,
                    const std::vector<EdgePairing>& pairings, Scratch& s) {
    std::vector<std::uint32_t> at_lo, at_hi;
    fans_on_edge(mesh, stars, e.lo, e.hi, pairings, s, at_lo);
    fans_on_edge(mesh, stars, e.hi, e.lo, pairings, s, at_hi);
    assert(at_lo.size() == at_hi.size());  // the same faces, in halfedge order from both ends
    std::vector<std::pair<std::uint32_t, std::uint32_t>> copies;
    for (std::size_t k = 0; k < at_lo.size(); ++k) copies.emplace_back(at_lo[k], at_hi[k]);
    std::sort(copies.begin(), copies.end());
    for (std::size_t k = 0; k + 2 < copies.size(); ++k)
        if (copies[k] == copies[k + 2]) return false;
    return true;
}

/// The second pairing (file comment, step 1b): in edge order, each edge
/// whose solid-wedge pairing leaves more than two faces on a copy is paired
/// across its void wedges when that separates it and keeps separated every
/// other listed edge at its two ends that was separated. Returns whether
/// any edge changed.
bool choose_void_pairings(const TriangleMesh& mesh, const VertexStars& stars, std::vector<EdgePairing>& pairings,
                          Scratch& s) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> at;  // (endpoint, edge index)
    for (std::uint32_t k = 0; k < pairings.size(); ++k) {
        at.emplace_back(pairings[k].lo, k);
        at.emplace_back(pairings[k].hi, k);
    }
    std::sort(at.begin(), at.end());
    bool changed = false;
    std::vector<std::uint32_t> neighbours;
    for (std::uint32_t k = 0; k < pairings.size(); ++k) {
        if (!pairings[k].complete || edge_separated(mesh, stars, pairings[k], pairings, s)) continue;
        neighbours.clear();
        for (std::uint32_t x : {pairings[k].lo, pairings[k].hi})
            for (auto it = std::lower_bound(at.begin(), at.end(), std::make_pair(x, std::uint32_t{0}));
                 it != at.end() && it->first == x; ++it)
                if (it->second != k && edge_separated(mesh, stars, pairings[it->second], pairings, s))
                    neighbours.push_back(it->second);
        pairings[k].voids = true;
        bool keep = edge_separated(mesh, stars, pairings[k], pairings, s);
        for (std::size_t j = 0; j < neighbours.size() && keep; ++j)
            keep = edge_separated(mesh, stars, pairings[neighbours[j]], pairings, s);
        if (keep) changed = true;
        else pairings[k].voids = false;
    }
    return changed;
}

}  // namespace

namespace {

/// plan_pinch_repair, with or without the second pairing.
PinchPlan plan_repair(const TriangleMesh& mesh, const VertexStars& stars, bool across_voids) {
    // Solid wedges everywhere first; the edges with more than two faces
    // between listed vertices are found on the way. Only where some edge is
    // then paired across its voids is the plan made again.
    Scratch scratch;
    std::vector<EdgePairing> pairings;  // in (lo, hi) order: found at lo, listed vertices ascending
    PinchPlan plan = plan_all(mesh, stars, {}, scratch, &pairings);
    if (!across_voids || pairings.empty() || !choose_void_pairings(mesh, stars, pairings, scratch)) return plan;
    return plan_all(mesh, stars, pairings, scratch, nullptr);
}

}  // namespace

PinchPlan plan_pinch_repair(const TriangleMesh& mesh, const VertexStars& stars) {
    return plan_repair(mesh, stars, true);
}

std::vector<Point3> vertices_after_repair(const TriangleMesh& mesh, const PinchPlan& plan) {
    std::vector<Point3> out;
    out.reserve(mesh.vertices.size() + plan.copied.size());
    out.insert(out.end(), mesh.vertices.begin(), mesh.vertices.end());
    for (std::uint32_t v : plan.copied) out.push_back(mesh.vertices[v]);
    return out;
}

void apply_pinch_repair(TriangleMesh& mesh, const PinchPlan& plan, std::vector<Point3>&& vertices) {
    assert(vertices.size() == mesh.vertices.size() + plan.copied.size());
    mesh.vertices = std::move(vertices);
    for (const auto& [corner, id] : plan.rewrites) mesh.triangles[corner / 3][corner % 3] = id;
}

void apply_pinch_repair(TriangleMesh& mesh, const PinchPlan& plan) {
    if (plan.copied.empty()) return;
    apply_pinch_repair(mesh, plan, vertices_after_repair(mesh, plan));
}

bool update_report_after_repair(MeshReport& rep, const TopologyDefects& defects, const PinchPlan& plan) {
    if (plan.copied.empty()) return true;  // nothing changed
    if (rep.invalid_triangles != 0 || !plan.plain) return false;
    // Every edge at a split vertex keeps its two faces (they are twins, so
    // one fan, so one copy): edges, boundary, orientation and the
    // components' faces, edges and volumes stay. The split vertices were
    // pinched (their fans are the check's fans) and none is now, nor any
    // copy (one fan each); a neighbour's corners stay joined through the
    // same edges, so nothing else changes.
    const std::uint32_t added = static_cast<std::uint32_t>(plan.copied.size());
    rep.vertices += added;
    rep.coincident_vertices += added;  // each copy repeats its vertex's point

    std::vector<std::uint32_t> split;
    for (const PinchFan& f : plan.fans)
        if (f.id == f.vertex) split.push_back(f.vertex);
    std::vector<std::uint32_t> pinched;
    std::set_difference(defects.pinched.begin(), defects.pinched.end(), split.begin(), split.end(),
                        std::back_inserter(pinched));
    assert(pinched.size() + split.size() == defects.pinched.size());
    rep.pinched_vertices = static_cast<std::uint32_t>(pinched.size());
    rep.first_pinched.assign(pinched.begin(),
                             pinched.begin() + static_cast<std::ptrdiff_t>(std::min(pinched.size(), kReportListed)));

    // Per split vertex: each fan lies in one component; a component with m
    // of its fans gains m - 1 vertices and loses one pinched vertex.
    std::vector<std::uint32_t> touching = defects.pinched_touching;
    std::vector<std::uint32_t> comps, touched;
    for (std::size_t a = 0, b = 0; a < plan.fans.size(); a = b) {
        comps.clear();
        while (b < plan.fans.size() && plan.fans[b].vertex == plan.fans[a].vertex)
            comps.push_back(defects.candidate_component[plan.fans[b++].star_pos]);
        std::sort(comps.begin(), comps.end());
        for (std::size_t i = 0; i < comps.size(); ++i) {
            ComponentInfo& c = rep.components[comps[i]];
            if (i > 0 && comps[i] == comps[i - 1]) {
                ++c.vertices;
            } else {
                --touching[comps[i]];
                touched.push_back(comps[i]);
            }
        }
    }
    for (std::uint32_t k : touched) {
        ComponentInfo& c = rep.components[k];
        c.manifold = defects.edge_manifold[k] && touching[k] == 0;
        c.orientable = c.manifold && defects.parity_consistent[k];
        c.euler = static_cast<long long>(c.vertices) - static_cast<long long>(c.edges) +
                  static_cast<long long>(c.faces);
        c.genus = c.closed && c.manifold && c.orientable ? static_cast<int>((2 - c.euler) / 2) : -1;
    }
    return true;
}

}  // namespace detail

RepairReport repair_pinches(TriangleMesh& mesh, PinchPairing pairing) {
    // Every vertex with its usable corners (counting sort by vertex).
    const std::uint32_t nv = static_cast<std::uint32_t>(mesh.vertices.size());
    const std::uint32_t nf = static_cast<std::uint32_t>(mesh.triangles.size());
    auto usable = [&](const std::array<std::uint32_t, 3>& t) {
        return t[0] < nv && t[1] < nv && t[2] < nv && t[0] != t[1] && t[1] != t[2] && t[2] != t[0];
    };
    detail::VertexStars all;
    all.vertices.resize(nv);
    std::iota(all.vertices.begin(), all.vertices.end(), std::uint32_t{0});
    all.begin.assign(std::size_t{nv} + 1, 0);
    for (const auto& t : mesh.triangles)
        if (usable(t))
            for (std::uint32_t v : t) ++all.begin[v + 1];
    for (std::size_t v = 0; v < nv; ++v) all.begin[v + 1] += all.begin[v];
    all.corners.resize(all.begin[nv]);
    {
        std::vector<std::uint32_t> fill(all.begin.begin(), all.begin.end() - 1);
        for (std::uint32_t f = 0; f < nf; ++f)
            if (usable(mesh.triangles[f]))
                for (std::uint32_t i = 0; i < 3; ++i) all.corners[fill[mesh.triangles[f][i]]++] = 3 * f + i;
    }
    const detail::PinchPlan plan =
        detail::plan_repair(mesh, all, pairing == PinchPairing::SeparateVoids);
    detail::apply_pinch_repair(mesh, plan);
    return plan.report;
}

}  // namespace cmbg
