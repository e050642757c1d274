// reconstruct_planes.cpp — contacts between the two slabs of one slice
// plane (reconstruct_planes.hpp), settled by uniting the calls involved.
//
// Why. The seed paper builds every slab on its own (3.2.5): each call
// triangulates its subset of each slice's contours. Two slabs meeting at
// slice p need not split slice p alike: e.g. femur N = 150, slice 1 has an
// outer contour 0 and holes 1..4; slab (0, 1) caps the region with the
// triangulation of {0, 1, 2, 3, 4}, while slab (1, 2) tiles the holes by
// rule (ii) and builds its solid call over {0} alone, whose tube of slice
// 2's new hole closes with a ridge edge of DT({0}) lying in plane 1, right
// through the other slab's cap triangles. Each slab is consistent; the
// union is not a solid. When both slabs see one subset T of slice p's
// contours in one call each, both triangulate T the same way
// (triangulate_subset is deterministic) and their in-plane edges and
// triangles meet only in shared faces: a ridge on a cap edge is a shared
// (non-manifold) edge, never a crossing.
//
// The same contact where the two triangulations agree already: a ridge of
// one slab on an edge of the other's caps (or ridge), four faces at one
// in-plane edge. repair_pinches splits most of these (the two sheets get
// separate copies of the edge); where it cannot (its pairing at the
// endpoints leaves the edge with more than two faces: femur N = 120, slice
// 1), the edge counts as a contact too and its calls are united the same
// way. Whether the repair can is decided by running it on the star of the
// edge's endpoints, so edges it splits keep their output unchanged.
//
// How. The triangles of both slabs with an edge in the plane go into one
// mesh, tagged with their call; find_call_crossings pairs only calls of
// different slabs and skips flat-flat pairs (caps of one region from both
// sides: cancelled or removed by the assembly). The crossing calls (and
// those at unrepairable shared edges), plus
// every call of either slab that shares a slice-p contour with them
// (transitively), plus what close_classes needs so that each slab's part
// is a region of the forests, become one call in each slab; both slabs are
// rebuilt (rebuild_slab, with the in-slab fallback) and the plane tested
// again, until nothing crosses or no call can be united any more.
// Planes without a contact (almost all) keep both slabs' output as built.
//
// When a round can unite nothing (each side holds the touched contours in
// one call already) and the contact remains, uniting the touching calls
// cannot help: both slabs see one subset and triangulate it alike, yet
// touch. E.g. femur N = 350, plane 29: the solid call of each slab
// processes a hole of the far slice along its parent (rule (iii)), the
// two holes lie at the same place, and both tubes close with a ridge on
// the same interior edge of DT({outer contour}) of slice 29: four lateral
// faces, two voids touching along the edge, which the pinch repair (it
// pairs faces across the solid wedges) cannot split. Then every call of
// either slab with contours on the plane is united once (direct BG at
// that plane: one subset of all slice-p contours, another triangulation,
// other ridges) and the plane tested again; what still touches after that
// is left to the final check (direct BG itself can touch this way:
// femur N = 300 with --method bg has one such edge).
//
// A rebuilt slab below can touch its lower plane differently than before;
// that plane was settled already and is not tested again (stream order:
// plane p - 1 before plane p). The unions there are of calls sharing
// slice-p contours; their other side changes only when those calls had
// contours of slice p - 1 too.
#include "reconstruct_planes.hpp"

#include <algorithm>
#include <cassert>

#include "reconstruct_crossings.hpp"

namespace cmbg::detail {
namespace {

using Tri = std::array<std::uint32_t, 3>;

/// The slices of the two slabs and where their global vertex ids start.
struct PlaneSlices {
    const PreparedSlice* s[3];  ///< lo, mid, hi (lo or hi may be null)
    /// Which of the three slices holds global vertex g.
    int slice_of(std::uint32_t g) const {
        for (int k = 0; k < 3; ++k) {
            if (!s[k]) continue;
            const std::uint32_t n = static_cast<std::uint32_t>(s[k]->conforming.sub.points.size());
            if (g >= s[k]->mesh_offset && g - s[k]->mesh_offset < n) return k;
        }
        assert(false && "vertex of no slice of the plane's slabs");
        return 1;
    }
};

/// The triangles of both slabs with at least two corners on slice mid, as
/// one mesh at the slices' heights, the call of every triangle (calls of
/// the slab below first, then those of the slab above), the global id of
/// every vertex and the xy box of every triangle's part in the plane.
TriangleMesh plane_mesh(const PlaneSlices& ps, const SlabBuild& below, const SlabBuild& above,
                        std::vector<std::uint32_t>& call_of, std::vector<std::uint32_t>& global,
                        std::vector<Box2>& in_plane) {
    TriangleMesh mesh;
    call_of.clear();
    global.clear();
    in_plane.clear();
    std::vector<std::uint32_t> local[3];
    for (int k = 0; k < 3; ++k)
        if (ps.s[k]) local[k].assign(ps.s[k]->conforming.sub.points.size(), kNone);
    auto vertex = [&](std::uint32_t g, int k) {
        const std::uint32_t v = g - ps.s[k]->mesh_offset;
        std::uint32_t& id = local[k][v];
        if (id == kNone) {
            id = static_cast<std::uint32_t>(mesh.vertices.size());
            const Point2 p = ps.s[k]->conforming.sub.points[v];
            mesh.vertices.push_back({p.x, p.y, ps.s[k]->slice->z});
            global.push_back(g);
        }
        return id;
    };
    const std::uint32_t nb = static_cast<std::uint32_t>(below.calls.size());
    for (int side = 0; side < 2; ++side) {
        const SlabBuild& b = side == 0 ? below : above;
        for (std::uint32_t c = 0; c < b.calls.size(); ++c)
            for (const Tri& t : b.calls[c].tris) {
                int k[3], on_mid = 0;
                for (int j = 0; j < 3; ++j) on_mid += (k[j] = ps.slice_of(t[j])) == 1;
                if (on_mid < 2) continue;  // touches the plane at a corner at most
                const Tri m = {vertex(t[0], k[0]), vertex(t[1], k[1]), vertex(t[2], k[2])};
                mesh.triangles.push_back(m);
                call_of.push_back(side == 0 ? c : nb + c);
                // The two slabs lie on either side of the plane: they can
                // meet only in it, in this triangle's edge or face there.
                Box2 box;
                for (int j = 0; j < 3; ++j)
                    if (k[j] == 1) box.add(Point2{mesh.vertices[m[j]].x, mesh.vertices[m[j]].y});
                in_plane.push_back(box);
            }
    }
    return mesh;
}

/// An in-plane edge (global vertex ids a < b) with more than two faces from
/// both slabs, and the calls of those faces.
struct SharedEdge {
    std::uint32_t a, b;
    std::vector<std::uint32_t> calls;  ///< combined call indices
};

/// The point of global vertex g.
Point3 point_of(const PlaneSlices& ps, std::uint32_t g) {
    const PreparedSlice* s = ps.s[ps.slice_of(g)];
    const Point2 p = s->conforming.sub.points[g - s->mesh_offset];
    return {p.x, p.y, s->slice->z};
}

/// Removes pairs of triangles with the same vertices in opposite
/// orientations with the assembly's own rule (cancel_pairs); the order of
/// the rest is kept.
void cancel_twins(std::vector<Tri>& tris) {
    std::vector<PairKey> keys;
    keys.reserve(tris.size());
    for (std::uint32_t i = 0; i < tris.size(); ++i) keys.push_back(pair_key(tris[i], i));
    std::vector<std::uint8_t> gone(tris.size(), 0);
    (void)cancel_pairs(keys, gone);
    std::size_t w = 0;
    for (std::size_t i = 0; i < tris.size(); ++i)
        if (!gone[i]) tris[w++] = tris[i];
    tris.resize(w);
}

/// The shared edges that repair_pinches would leave with more than two
/// faces. The repair decides at each endpoint from the faces around it
/// (their angles about the edge, and the fans they form), all of which
/// come from the two slabs: so it is run on the star of both endpoints
/// (every triangle of the two slabs at a or b) and the edge's faces are
/// counted after it. One pass over the slabs' triangles for all edges.
std::vector<SharedEdge> unrepairable(const PlaneSlices& ps, const SlabBuild& below,
                                     const SlabBuild& above, std::vector<SharedEdge> edges) {
    if (edges.empty()) return edges;
    std::vector<std::uint32_t> ends;
    for (const SharedEdge& e : edges) ends.insert(ends.end(), {e.a, e.b});
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    std::vector<std::pair<std::uint32_t, Tri>> at;  // (endpoint, triangle at it)
    for (const SlabBuild* b : {&below, &above})
        for (const SlabCall& c : b->calls)
            for (const Tri& t : c.tris)
                for (std::uint32_t v : t)
                    if (std::binary_search(ends.begin(), ends.end(), v)) at.push_back({v, t});
    std::sort(at.begin(), at.end());
    auto range = [&](std::uint32_t v) {
        return std::equal_range(at.begin(), at.end(), std::pair<std::uint32_t, Tri>{v, Tri{0, 0, 0}},
                                [](const auto& x, const auto& y) { return x.first < y.first; });
    };
    std::vector<SharedEdge> out;
    for (SharedEdge& e : edges) {
        // The star as the assembled mesh will have it: every triangle at a,
        // then those at b without a (a triangle on the edge once), minus
        // the opposite twins the assembly cancels (caps of one region from
        // both slabs), which would otherwise join fans that the assembled
        // mesh keeps apart.
        std::vector<Tri> tris;
        for (std::uint32_t v : {e.a, e.b}) {
            const auto r = range(v);
            for (auto it = r.first; it != r.second; ++it) {
                const Tri& t = it->second;
                if (v == e.b && (t[0] == e.a || t[1] == e.a || t[2] == e.a)) continue;
                tris.push_back(t);
            }
        }
        cancel_twins(tris);
        TriangleMesh star;
        std::vector<std::uint32_t> ids;  // star vertex -> global id, sorted after the pass
        for (const Tri& t : tris) ids.insert(ids.end(), t.begin(), t.end());
        std::sort(ids.begin(), ids.end());
        ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
        auto id = [&](std::uint32_t g) {
            return static_cast<std::uint32_t>(std::lower_bound(ids.begin(), ids.end(), g) - ids.begin());
        };
        for (std::uint32_t g : ids) star.vertices.push_back(point_of(ps, g));
        for (const Tri& t : tris) star.triangles.push_back({id(t[0]), id(t[1]), id(t[2])});
        const std::uint32_t sa = id(e.a), sb = id(e.b);
        const Point3 pa = star.vertices[sa], pb = star.vertices[sb];
        (void)repair_pinches(star);
        // The repair gives further fans of a vertex new copies (same point,
        // appended): the edge is split when no pair of copies of a and b
        // (the originals included) keeps more than two faces. Points are
        // distinct within a slice, so a copy of a is a vertex at a's point.
        std::vector<std::pair<std::uint32_t, std::uint32_t>> on_edge;  // (copy of a, copy of b)
        auto at_point = [&](std::uint32_t v, const Point3& p) {
            const Point3& q = star.vertices[v];
            return q.x == p.x && q.y == p.y && q.z == p.z;
        };
        for (const Tri& t : star.triangles) {
            std::uint32_t ca = kNone, cb = kNone;
            for (std::uint32_t v : t) {
                if (at_point(v, pa)) ca = v;
                else if (at_point(v, pb)) cb = v;
            }
            if (ca != kNone && cb != kNone) on_edge.push_back({ca, cb});
        }
        std::sort(on_edge.begin(), on_edge.end());
        std::uint32_t faces = 0;  // the most faces on one copy of the edge
        for (std::size_t i = 0; i < on_edge.size();) {
            std::size_t j = i;
            while (j < on_edge.size() && on_edge[j] == on_edge[i]) ++j;
            faces = std::max(faces, static_cast<std::uint32_t>(j - i));
            i = j;
        }
        if (faces > 2) out.push_back(std::move(e));
    }
    return out;
}

/// The triangles of both slabs with at least two corners on slice mid, in
/// global vertex ids, and the call of each (below's calls first, then
/// above's at nb + c): the part of the two slabs in the plane, in the
/// order plane_mesh takes them.
void plane_triangles(const PlaneSlices& ps, const SlabBuild& below, const SlabBuild& above,
                     std::vector<Tri>& tris, std::vector<std::uint32_t>& call_of) {
    tris.clear();
    call_of.clear();
    const std::uint32_t first = ps.s[1]->mesh_offset;
    const std::uint32_t n = static_cast<std::uint32_t>(ps.s[1]->conforming.sub.points.size());
    const std::uint32_t nb = static_cast<std::uint32_t>(below.calls.size());
    for (int side = 0; side < 2; ++side) {
        const SlabBuild& b = side == 0 ? below : above;
        for (std::uint32_t c = 0; c < b.calls.size(); ++c)
            for (const Tri& t : b.calls[c].tris) {
                int on_mid = 0;
                for (std::uint32_t v : t) on_mid += v >= first && v - first < n;
                if (on_mid < 2) continue;
                tris.push_back(t);
                call_of.push_back(side == 0 ? c : nb + c);
            }
    }
}

/// The in-plane edges with more than two faces from both slabs: e.g. a
/// ridge of one slab on a cap or ridge edge of the other (the contact when
/// both triangulations agree there), once pairs of opposite
/// twin triangles (caps of one region from both sides, cancelled by the
/// assembly) are left out. `tris` / `call_of` as plane_triangles makes
/// them. O(n + V) for the n triangles and the V vertices of slice mid
/// (plus small sorts per vertex).
std::vector<SharedEdge> shared_edges(const PlaneSlices& ps, const std::vector<Tri>& tris,
                                     const std::vector<std::uint32_t>& call_of, std::uint32_t nb) {
    // In-plane edges (both ends on slice mid), bucketed by their smaller
    // endpoint (a counting sort over mid's vertices), each bucket sorted by
    // the other end.
    const std::uint32_t n = static_cast<std::uint32_t>(tris.size());
    const std::uint32_t first = ps.s[1]->mesh_offset;
    const std::uint32_t vertex_count = static_cast<std::uint32_t>(ps.s[1]->conforming.sub.points.size());
    auto on_mid = [&](std::uint32_t g) { return g >= first && g - first < vertex_count; };
    auto each_edge = [&](std::uint32_t t, auto&& f) {
        const Tri& v = tris[t];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = v[k], b = v[(k + 1) % 3];
            if (on_mid(a) && on_mid(b)) f(std::min(a, b) - first, std::max(a, b) - first);
        }
    };
    std::vector<std::uint32_t> begin(vertex_count + 1, 0);
    for (std::uint32_t t = 0; t < n; ++t)
        each_edge(t, [&](std::uint32_t a, std::uint32_t) { ++begin[a + 1]; });
    for (std::size_t v = 0; v < vertex_count; ++v) begin[v + 1] += begin[v];
    std::vector<std::pair<std::uint32_t, std::uint32_t>> other(begin.back());  // (other end, triangle)
    {
        std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
        for (std::uint32_t t = 0; t < n; ++t)
            each_edge(t, [&](std::uint32_t a, std::uint32_t b) { other[fill[a]++] = {b, t}; });
    }
    // Whether u is t with the opposite orientation (same vertex ids).
    auto twins = [&](std::uint32_t t, std::uint32_t u) {
        const Tri& a = tris[t];
        const Tri& b = tris[u];
        for (int r = 0; r < 3; ++r)
            if (a[0] == b[r] && a[1] == b[(r + 2) % 3] && a[2] == b[(r + 1) % 3]) return true;
        return false;
    };
    std::vector<SharedEdge> out;
    std::vector<std::uint32_t> faces;
    for (std::uint32_t v = 0; v < vertex_count; ++v) {
        const auto b0 = other.begin() + begin[v], b1 = other.begin() + begin[v + 1];
        if (b1 - b0 < 3) continue;
        std::sort(b0, b1);
        for (auto i = b0; i != b1;) {
            auto j = i;
            while (j != b1 && j->first == i->first) ++j;
            if (j - i > 2) {
                // Opposite twins of the two slabs (caps of one region from
                // both sides) cancel in the assembly: leave them out.
                faces.clear();
                for (auto k = i; k != j; ++k) faces.push_back(k->second);
                std::vector<std::uint8_t> gone(faces.size(), 0);
                for (std::size_t x = 0; x < faces.size(); ++x)
                    for (std::size_t y = x + 1; y < faces.size() && !gone[x]; ++y)
                        if (!gone[y] && (call_of[faces[x]] < nb) != (call_of[faces[y]] < nb) &&
                            twins(faces[x], faces[y]))
                            gone[x] = gone[y] = 1;
                SharedEdge e{first + v, first + i->first, {}};
                bool sides[2] = {false, false};
                for (std::size_t x = 0; x < faces.size(); ++x)
                    if (!gone[x]) {
                        e.calls.push_back(call_of[faces[x]]);
                        sides[call_of[faces[x]] < nb ? 0 : 1] = true;
                    }
                if (e.calls.size() > 2 && sides[0] && sides[1]) out.push_back(std::move(e));
            }
            i = j;
        }
    }
    return out;
}

/// Grows the classes of the crossing calls (combined index: below's calls,
/// then above's at nb + c) until each holds, on each side, every call that
/// owns a slice-mid contour of the class, and each side's part is closed
/// upwards (close_classes). Classes without a crossing stay single calls.
void grow_classes(const PlaneSlices& ps, const SlabBuild& below, const SlabBuild& above,
                  std::vector<std::uint32_t>& parent) {
    const std::uint32_t nb = static_cast<std::uint32_t>(below.calls.size());
    const std::size_t contours = ps.s[1]->forest.nodes.size();
    std::vector<std::uint32_t> own_below(contours, kNone), own_above(contours, kNone);
    for (std::uint32_t c = 0; c < nb; ++c)
        for (std::uint32_t x : below.calls[c].upper) own_below[x] = c;
    for (std::uint32_t c = 0; c < above.calls.size(); ++c)
        for (std::uint32_t x : above.calls[c].lower) own_above[x] = nb + c;
    const std::uint32_t total = static_cast<std::uint32_t>(parent.size());
    std::vector<std::uint8_t> active(total, 0);  // per root: holds a crossing
    for (std::uint32_t c = 0; c < total; ++c)
        if (call_root(parent, c) != c) active[c] = active[call_root(parent, c)] = 1;
    auto unite_active = [&](std::uint32_t a, std::uint32_t b) {
        if (!unite_calls(parent, a, b)) return false;
        active[call_root(parent, a)] = 1;
        return true;
    };
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t x = 0; x < contours; ++x) {
            // Mapping invariant: every contour is in exactly one call of each slab.
            assert(own_below[x] != kNone && own_above[x] != kNone);
            const std::uint32_t a = call_root(parent, own_below[x]), b = call_root(parent, own_above[x]);
            if (a != b && (active[a] || active[b])) changed |= unite_active(a, b);
        }
        for (int side = 0; side < 2; ++side) {
            const SlabBuild& build = side == 0 ? below : above;
            const std::uint32_t base = side == 0 ? 0 : nb;
            const std::uint32_t n = static_cast<std::uint32_t>(build.calls.size());
            std::vector<std::uint32_t> local(n), first(total, kNone);
            for (std::uint32_t c = 0; c < n; ++c) {
                std::uint32_t& f = first[call_root(parent, base + c)];
                if (f == kNone) f = c;
                local[c] = f;  // a class's calls point to its first call of this side
            }
            if (!close_classes(side == 0 ? ps.s[0] : ps.s[1], side == 0 ? ps.s[1] : ps.s[2], build,
                               local))
                continue;
            for (std::uint32_t c = 0; c < n; ++c)
                changed |= unite_active(base + c, base + call_root(local, c));
        }
    }
}

/// Unites every call of either slab that has contours on slice mid (the
/// upper side of below's, the lower side of above's) into one class.
void unite_plane_calls(const SlabBuild& below, const SlabBuild& above,
                       std::vector<std::uint32_t>& parent) {
    const std::uint32_t nb = static_cast<std::uint32_t>(below.calls.size());
    std::uint32_t first = kNone;
    auto join = [&](std::uint32_t c) {
        if (first == kNone) first = c;
        else (void)unite_calls(parent, first, c);
    };
    for (std::uint32_t c = 0; c < nb; ++c)
        if (!below.calls[c].upper.empty()) join(c);
    for (std::uint32_t c = 0; c < above.calls.size(); ++c)
        if (!above.calls[c].lower.empty()) join(nb + c);
}

/// The classes of `parent` restricted to one side, as a union-find over
/// that side's calls; whether any class has two or more of them.
bool side_classes(std::vector<std::uint32_t>& parent, std::uint32_t base, std::uint32_t n,
                  std::vector<std::uint32_t>& local) {
    local.assign(n, 0);
    std::vector<std::uint32_t> first(parent.size(), kNone);
    bool any = false;
    for (std::uint32_t c = 0; c < n; ++c) {
        std::uint32_t& f = first[call_root(parent, base + c)];
        if (f == kNone) f = c;
        else any = true;
        local[c] = f;
    }
    return any;
}

/// Whether both slabs split slice mid's contours into the same subsets
/// (the non-empty upper sets of below's calls equal the non-empty lower
/// sets of above's). Then every in-plane triangle and edge of both slabs
/// is one of the same few subset triangulations (triangulate_subset with
/// the symbolic perturbation by slice ids: one triangulation per subset),
/// each call's part lying in its own subset's region, and regions of
/// different subsets meet only on their boundary: the two sides can share
/// faces but not cross, and the crossing test is skipped (the shared-edge
/// test still runs). The final self-intersection check is the guard.
bool same_split(const SlabBuild& below, const SlabBuild& above) {
    std::vector<const std::vector<std::uint32_t>*> a, b;
    for (const SlabCall& c : below.calls)
        if (!c.upper.empty()) a.push_back(&c.upper);
    for (const SlabCall& c : above.calls)
        if (!c.lower.empty()) b.push_back(&c.lower);
    if (a.size() != b.size()) return false;
    const auto by_first = [](const std::vector<std::uint32_t>* x,
                             const std::vector<std::uint32_t>* y) { return x->front() < y->front(); };
    std::sort(a.begin(), a.end(), by_first);  // the subsets are disjoint: first contours differ
    std::sort(b.begin(), b.end(), by_first);
    for (std::size_t i = 0; i < a.size(); ++i)
        if (*a[i] != *b[i]) return false;
    return true;
}

/// What a test of the plane of slice lo reads of the slab above it: the
/// slab's triangles with a corner on lo (the in-plane ones and the stars
/// of in-plane edges), sorted, and the partition of lo's contours into its
/// calls. Empty for a null (virtual) slice.
struct LowerPart {
    std::vector<Tri> tris;
    std::vector<std::vector<std::uint32_t>> subsets;  ///< non-empty, sorted
    bool operator!=(const LowerPart& o) const { return tris != o.tris || subsets != o.subsets; }
};

/// The LowerPart of `build`, a slab whose lower slice is lo.
LowerPart lower_part(const SlabBuild& build, const PreparedSlice* lo) {
    LowerPart out;
    if (!lo) return out;
    const std::uint32_t first = lo->mesh_offset;
    const std::uint32_t n = static_cast<std::uint32_t>(lo->conforming.sub.points.size());
    auto on_lo = [&](std::uint32_t v) { return v >= first && v - first < n; };
    for (const SlabCall& c : build.calls) {
        if (!c.lower.empty()) out.subsets.push_back(c.lower);
        for (const Tri& t : c.tris)
            if (std::any_of(t.begin(), t.end(), on_lo)) out.tris.push_back(t);
    }
    std::sort(out.tris.begin(), out.tris.end());
    std::sort(out.subsets.begin(), out.subsets.end());
    return out;
}

}  // namespace

PlaneContacts find_plane_contacts(const PreparedSlice* lo, const PreparedSlice* mid,
                                  const PreparedSlice* hi, const ReconstructOptions& options,
                                  const SlabBuild& below, const SlabBuild& above) {
    PlaneContacts out;
    if (options.method != Method::ContourMapBG || !mid) return out;
    const PlaneSlices ps{{lo, mid, hi}};
    const std::uint32_t nb = static_cast<std::uint32_t>(below.calls.size());
    const std::uint32_t total = nb + static_cast<std::uint32_t>(above.calls.size());
    if (!same_split(below, above)) {
        // The crossing test needs the plane's triangles as a mesh at the
        // slices' heights; with the same split it is skipped (same_split).
        std::vector<std::uint32_t> call_of, global;
        std::vector<Box2> in_plane;
        const TriangleMesh mesh = plane_mesh(ps, below, above, call_of, global, in_plane);
        std::vector<std::uint8_t> side(total, 0);
        for (std::uint32_t c = nb; c < total; ++c) side[c] = 1;
        CrossingFilter filter;
        filter.side = &side;
        filter.skip_flat_pairs = true;
        filter.xy = &in_plane;
        filter.in_plane = true;
        filter.plane_z = mid->slice->z;
        const CallCrossings cr = find_call_crossings(mesh, call_of, total, filter);
        out.joins = cr.calls;
        out.crossing_pairs = cr.crossing_pairs;
    }
    // Shared edges the pinch repair splits are left to it (no output
    // changes there); the others are contacts like crossings.
    std::vector<Tri> tris;
    std::vector<std::uint32_t> call_of;
    plane_triangles(ps, below, above, tris, call_of);
    const std::vector<SharedEdge> stuck =
        unrepairable(ps, below, above, shared_edges(ps, tris, call_of, nb));
    out.stuck_edges = stuck.size();
    for (const SharedEdge& e : stuck)
        for (std::uint32_t c : e.calls) out.joins.emplace_back(e.calls[0], c);
    return out;
}

PlaneSettled settle_plane(const PreparedSlice* lo, const PreparedSlice* mid,
                          const PreparedSlice* hi, const ReconstructOptions& options,
                          PlaneContacts found, SlabReport& below_report, SlabBuild& below,
                          SlabReport& above_report, SlabBuild& above) {
    PlaneSettled out;
    if (found.joins.empty()) return out;
    const PlaneSlices ps{{lo, mid, hi}};
    const LowerPart lower_before = lower_part(below, lo);
    bool below_rebuilt = false;
    bool whole_plane = false;  // unite every call at the plane (see below)
    while (!found.joins.empty()) {
        const std::uint32_t nb = static_cast<std::uint32_t>(below.calls.size());
        const std::uint32_t total = nb + static_cast<std::uint32_t>(above.calls.size());
        std::vector<std::uint32_t> parent(total);
        for (std::uint32_t c = 0; c < total; ++c) parent[c] = c;
        for (const auto& [a, b] : found.joins) (void)unite_calls(parent, a, b);
        if (whole_plane) unite_plane_calls(below, above, parent);
        grow_classes(ps, below, above, parent);
        std::vector<std::uint32_t> local;
        bool changed = false;
        if (side_classes(parent, 0, nb, local)) {
            const bool rebuilt = rebuild_slab(lo, mid, options, local, below_report, below);
            changed |= rebuilt;
            below_rebuilt |= rebuilt;
        }
        if (side_classes(parent, nb, total - nb, local)) {
            const bool rebuilt = rebuild_slab(mid, hi, options, local, above_report, above);
            changed |= rebuilt;
            out.above_rebuilt |= rebuilt;
        }
        // Nothing left to unite: both slabs hold the touched contours in one
        // call each and still touch (e.g. two hole tubes closing onto one
        // edge of the same subset triangulation from both sides). Then every
        // call at the plane is united once: both slabs become direct BG
        // there, whose subset triangulation is another one. What still
        // touches after that is left to the final check.
        if (!changed) {
            if (whole_plane) break;
            whole_plane = true;
            continue;
        }
        found = find_plane_contacts(lo, mid, hi, options, below, above);
    }
    out.below_lower_changed = below_rebuilt && lower_part(below, lo) != lower_before;
    return out;
}

}  // namespace cmbg::detail
