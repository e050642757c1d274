// reconstruct_contacts.cpp — the test of one slice plane for contacts
// between its two slabs (find_plane_contacts, reconstruct_planes.hpp):
// triangles of the two slabs crossing in the plane, and shared in-plane
// edges the pinch repair would leave with more than two faces. Why these
// are contacts and how they are settled: reconstruct_planes.cpp.
#include "reconstruct_planes.hpp"

#include <algorithm>
#include <cassert>

#include "reconstruct_crossings.hpp"

namespace cmbg::detail {
namespace {

using Tri = std::array<std::uint32_t, 3>;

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

/// The shared edges that repair_pinches, pairing across the solid wedges
/// only, would leave with more than two faces (two voids touching along
/// the edge are such a contact: uniting the calls there gives fewer
/// spurious pieces than the final repair's separating of the voids; see
/// PinchPairing). The repair decides at each endpoint from the faces around it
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
        (void)repair_pinches(star, PinchPairing::SolidWedgesOnly);  // see PinchPairing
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

}  // namespace cmbg::detail
