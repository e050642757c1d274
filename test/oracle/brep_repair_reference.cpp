// brep_repair_reference.cpp — the oracle of repair_pinches: the whole-mesh
// algorithm of main 7271c0a, unchanged but for its name. Step 1 pairs the
// faces around each edge with more than two faces by their exact angular
// order (orient3d about the edge, see src/brep_repair.cpp); step 2 joins
// every mesh corner through paired halfedges in one union-find over all 3F
// corners and splits each vertex whose corners form more than one fan,
// appending copies in (vertex, fan by smallest corner) order.
#include "brep_repair_reference.hpp"

#include <algorithm>
#include <utility>

#include "../../src/brep_internal.hpp"
#include "cmbg/predicates.hpp"

namespace cmbg::detail {
namespace {

/// A face around an edge: its halfedge there, third vertex and angular class.
struct Wing {
    std::uint32_t halfedge = kNone;
    Point3 apex;   ///< the face's vertex off the edge
    int half = 0;  ///< 0: reference ray, 1: first half-turn, 2: opposite ray, 3: second half-turn
    bool forward = false;  ///< uses the edge as a->b
};

/// Pairs the faces around a non-manifold edge (see step 1); false when the
/// face directions do not alternate. pair[] is filled for matched faces.
bool pair_around_edge(const TriangleMesh& mesh, const HalfedgeMesh& hm, EdgeId e,
                      std::vector<std::uint32_t>& pair) {
    const std::uint32_t h0 = hm.edge_halfedges[hm.edge_begin[e.idx]];
    const std::uint32_t va = std::min(hm.source({h0}).idx, hm.target({h0}).idx);
    const std::uint32_t vb = std::max(hm.source({h0}).idx, hm.target({h0}).idx);
    const Point3& a = mesh.vertices[va];
    const Point3& b = mesh.vertices[vb];

    std::vector<Wing> wings;
    for (std::uint32_t k = hm.edge_begin[e.idx]; k < hm.edge_begin[e.idx + 1]; ++k) {
        Wing w;
        w.halfedge = hm.edge_halfedges[k];
        w.apex = mesh.vertices[hm.source(prev(HalfedgeId{w.halfedge})).idx];
        w.forward = hm.source({w.halfedge}).idx == va;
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
    const std::size_t n = wings.size();
    bool all = true;
    std::vector<char> matched(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        if (wings[i].forward || !wings[j].forward || matched[i] || matched[j]) continue;
        matched[i] = matched[j] = 1;
        pair[wings[i].halfedge] = wings[j].halfedge;
        pair[wings[j].halfedge] = wings[i].halfedge;
    }
    for (char m : matched) all = all && m;
    return all;
}

}  // namespace

RepairReport repair_pinches_reference(TriangleMesh& mesh) {
    RepairReport rep;
    HalfedgeMesh hm = build_halfedges(mesh);
    const std::uint32_t nf = hm.face_count();

    // The pairing starts from the twins; hm.twin is not read again, so it
    // is taken over instead of copied.
    std::vector<std::uint32_t> pair = std::move(hm.twin);
    for (std::uint32_t e = 0; e < hm.edge_count(); ++e) {
        if (hm.edge_valence({e}) <= 2) continue;
        if (pair_around_edge(mesh, hm, {e}, pair)) ++rep.edges_split;
        else ++rep.edges_unpaired;
    }

    UnionFind fans(3 * std::size_t{nf});
    for (std::uint32_t h = 0; h < 3 * nf; ++h) {
        const std::uint32_t g = pair[h];
        if (g == kNone || g < h) continue;
        const std::uint32_t s = hm.source({h}).idx, t = hm.target({h}).idx;
        fans.unite(corner_at(hm, h, s), corner_at(hm, g, s));
        fans.unite(corner_at(hm, h, t), corner_at(hm, g, t));
    }

    // Per vertex: its fans in order of their roots (smallest corners); the
    // first keeps the vertex, each further fan gets a new copy.
    std::vector<std::uint32_t> star_begin, star;
    corners_by_vertex(hm, star_begin, star);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> fan_corner;  // (root, corner)
    for (std::uint32_t v = 0; v < hm.vertex_count; ++v) {
        fan_corner.clear();
        for (std::uint32_t k = star_begin[v]; k < star_begin[v + 1]; ++k)
            fan_corner.emplace_back(fans.find(star[k]), star[k]);
        std::sort(fan_corner.begin(), fan_corner.end());
        std::uint32_t current = v;
        for (std::size_t i = 0; i < fan_corner.size(); ++i) {
            if (i > 0 && fan_corner[i].first != fan_corner[i - 1].first) {
                if (current == v) {  // its second fan
                    ++rep.vertices_split;
                    if (rep.first_split_vertices.size() < kReportListed)
                        rep.first_split_vertices.push_back(v);
                }
                current = static_cast<std::uint32_t>(mesh.vertices.size());
                const Point3 copy = mesh.vertices[v];
                mesh.vertices.push_back(copy);
                ++rep.vertices_added;
            }
            const std::uint32_t corner = fan_corner[i].second;
            mesh.triangles[corner / 3][corner % 3] = current;
        }
    }
    return rep;
}

}  // namespace cmbg::detail
