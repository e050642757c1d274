// brep_check.cpp — check(): the B-Rep report of a triangle mesh (brep.hpp).
//
// Definitions used (all combinatorial, on vertex indices):
//   - boundary edge: one face; non-manifold edge: more than two faces;
//   - inconsistent edge: used by two or more faces, but not equally often
//     in each direction (a two-face edge must be a->b once and b->a once);
//   - fans of a vertex: its corners, joined when their faces share an edge
//     at that vertex (any edge, also a non-manifold one, so that a vertex on
//     a non-manifold edge is not double-counted as pinched); a vertex whose
//     corners form more than one fan is pinched;
//   - components: faces joined through shared edges (two solids touching at
//     one vertex are two components; a vertex may belong to several);
//   - Euler characteristic V - E + F per component, counting the vertices
//     and edges its faces use; genus (2 - chi) / 2 for closed, manifold,
//     orientable components (orientable: the faces can be flipped so that
//     every two-face edge becomes consistent; decided by a union-find with
//     parity over the two-face edges).
// Degenerate triangles are decided exactly: repeated indices, or the three
// coordinate-plane projections (the components of the normal) all collinear.
#include <algorithm>
#include <cassert>

#include "brep_internal.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/predicates.hpp"

namespace cmbg {
namespace {

/// Projection of a point to the coordinate plane yz.
Point2 proj_yz(const Point3& p) { return {p.y, p.z}; }
/// Projection of a point to the coordinate plane zx.
Point2 proj_zx(const Point3& p) { return {p.z, p.x}; }
/// Projection of a point to the coordinate plane xy.
Point2 proj_xy(const Point3& p) { return {p.x, p.y}; }

/// Whether all indices of triangle t are valid vertex indices.
bool in_range(const TriangleMesh& mesh, std::uint32_t t) {
    for (std::uint32_t v : mesh.triangles[t])
        if (v >= mesh.vertices.size()) return false;
    return true;
}

/// det[a - r; b - r; c - r] / 6: the signed volume of the cone from r.
double cone_volume(const Point3& r, const Point3& a, const Point3& b, const Point3& c) {
    const double ax = a.x - r.x, ay = a.y - r.y, az = a.z - r.z;
    const double bx = b.x - r.x, by = b.y - r.y, bz = b.z - r.z;
    const double cx = c.x - r.x, cy = c.y - r.y, cz = c.z - r.z;
    return (ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx)) / 6.0;
}

/// The centre of the vertices' bounding box: the cone apex for volumes
/// (closed volumes do not depend on it; a near apex keeps rounding small).
Point3 volume_apex(const TriangleMesh& mesh) {
    if (mesh.vertices.empty()) return {};
    Point3 lo = mesh.vertices[0], hi = mesh.vertices[0];
    for (const Point3& p : mesh.vertices) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    return {0.5 * lo.x + 0.5 * hi.x, 0.5 * lo.y + 0.5 * hi.y, 0.5 * lo.z + 0.5 * hi.z};
}

/// Appends x to a report list unless it is full.
template <class T>
void keep(std::vector<T>& list, const T& x) {
    if (list.size() < kReportListed) list.push_back(x);
}

/// Number of vertices equal in coordinates to a lower-indexed vertex: the
/// coordinates' order keys are made once and sorted as plain integers (no
/// indirection, no key recomputed per comparison).
std::uint32_t count_coincident(const TriangleMesh& mesh) {
    struct Key {
        std::uint64_t x, y, z;
        bool operator<(const Key& o) const {
            return x != o.x ? x < o.x : y != o.y ? y < o.y : z < o.z;
        }
        bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
    };
    std::vector<Key> keys(mesh.vertices.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const Point3& p = mesh.vertices[i];
        keys[i] = {detail::ordered_bits(p.x), detail::ordered_bits(p.y), detail::ordered_bits(p.z)};
    }
    std::sort(keys.begin(), keys.end());
    std::uint32_t n = 0;
    for (std::size_t i = 1; i < keys.size(); ++i)
        if (keys[i] == keys[i - 1]) ++n;
    return n;
}

}  // namespace

bool is_degenerate(const TriangleMesh& mesh, std::uint32_t t) {
    const auto& tri = mesh.triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) return true;
    if (!in_range(mesh, t)) return false;  // invalid, reported separately
    const Point3& a = mesh.vertices[tri[0]];
    const Point3& b = mesh.vertices[tri[1]];
    const Point3& c = mesh.vertices[tri[2]];
    return orient2d(proj_yz(a), proj_yz(b), proj_yz(c)) == Sign::Zero &&
           orient2d(proj_zx(a), proj_zx(b), proj_zx(c)) == Sign::Zero &&
           orient2d(proj_xy(a), proj_xy(b), proj_xy(c)) == Sign::Zero;
}

double signed_volume(const TriangleMesh& mesh) {
    const Point3 r = volume_apex(mesh);
    double v = 0.0;
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        if (!in_range(mesh, t)) continue;
        const auto& tri = mesh.triangles[t];
        v += cone_volume(r, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
    }
    return v;
}

namespace {

/// Everything check() reports except the self-intersections; its halfedges
/// and per-edge arrays are freed on return, before the self-intersection
/// test allocates its grid (the two peaks do not add up).
void check_topology(const TriangleMesh& mesh, MeshReport& rep) {
    const HalfedgeMesh hm = build_halfedges(mesh);
    assert(check_halfedges(hm).empty());
    const std::uint32_t nv = hm.vertex_count, nf = hm.face_count(), ne = hm.edge_count();
    rep.vertices = nv;
    rep.triangles = nf;
    rep.edges = ne;

    // Per triangle: validity, degeneracy, used vertices.
    std::vector<char> used(nv, 0);
    for (std::uint32_t f = 0; f < nf; ++f) {
        if (!in_range(mesh, f)) {
            ++rep.invalid_triangles;
            continue;
        }
        for (std::uint32_t v : mesh.triangles[f]) used[v] = 1;
        if (is_degenerate(mesh, f)) {
            ++rep.degenerate_triangles;
            keep(rep.first_degenerate, f);
        }
    }
    rep.unused_vertices = static_cast<std::uint32_t>(std::count(used.begin(), used.end(), 0));
    rep.coincident_vertices = count_coincident(mesh);

    // Per edge: valence, orientation; fans and components through it.
    detail::UnionFind corners(3 * std::size_t{nf});
    detail::UnionFind faces(nf);
    detail::ParityUnionFind flips(nf);  // orientability: which faces must flip to agree
    std::vector<char> edge_boundary(ne, 0), edge_nonmanifold(ne, 0), edge_inconsistent(ne, 0),
        edge_twisted(ne, 0);
    for (std::uint32_t e = 0; e < ne; ++e) {
        const std::uint32_t b = hm.edge_begin[e], end = hm.edge_begin[e + 1];
        const std::uint32_t h0 = hm.edge_halfedges[b];
        const std::uint32_t v0 = hm.source({h0}).idx, v1 = hm.target({h0}).idx;
        std::uint32_t forward = 0;
        for (std::uint32_t k = b; k < end; ++k) {
            const std::uint32_t h = hm.edge_halfedges[k];
            if (hm.source({h}).idx == v0) ++forward;
            corners.unite(detail::corner_at(hm, h0, v0), detail::corner_at(hm, h, v0));
            corners.unite(detail::corner_at(hm, h0, v1), detail::corner_at(hm, h, v1));
            faces.unite(h0 / 3, h / 3);
        }
        const std::uint32_t valence = end - b;
        if (valence == 2) {
            const std::uint32_t h1 = hm.edge_halfedges[b + 1];
            const std::uint8_t same_direction = hm.source({h1}).idx == v0 ? 1 : 0;
            if (!flips.unite(h0 / 3, h1 / 3, same_direction)) edge_twisted[e] = 1;
        }
        if (valence == 1) {
            edge_boundary[e] = 1;
            ++rep.boundary_edges;
        }
        if (valence > 2) {
            edge_nonmanifold[e] = 1;
            ++rep.nonmanifold_edges;
            keep(rep.first_nonmanifold_edges, {std::min(v0, v1), std::max(v0, v1)});
        }
        if (valence >= 2 && 2 * forward != valence) {
            edge_inconsistent[e] = 1;
            ++rep.inconsistent_edges;
        }
    }

    // Pinched vertices: more than one fan root among a vertex's corners.
    std::vector<std::uint32_t> star_begin, star;
    detail::corners_by_vertex(hm, star_begin, star);
    std::vector<char> vertex_pinched(nv, 0);
    std::vector<std::uint32_t> scratch;
    for (std::uint32_t v = 0; v < nv; ++v) {
        if (star_begin[v + 1] == star_begin[v]) continue;
        const std::uint32_t root = corners.find(star[star_begin[v]]);
        for (std::uint32_t k = star_begin[v] + 1; k < star_begin[v + 1]; ++k)
            if (corners.find(star[k]) != root) {
                vertex_pinched[v] = 1;
                ++rep.pinched_vertices;
                keep(rep.first_pinched, v);
                break;
            }
    }

    // Components, ordered by their smallest face (a root is its smallest face).
    std::vector<std::uint32_t> comp_of_face(nf, kNone);
    for (std::uint32_t f = 0; f < nf; ++f) {
        if (!hm.face_used({f})) continue;
        const std::uint32_t root = faces.find(f);
        if (comp_of_face[root] == kNone) {
            comp_of_face[root] = static_cast<std::uint32_t>(rep.components.size());
            ComponentInfo c;
            c.first_face = f;
            c.closed = c.manifold = c.oriented = c.orientable = true;
            rep.components.push_back(c);
        }
        comp_of_face[f] = comp_of_face[root];
    }
    const Point3 apex = volume_apex(mesh);
    for (std::uint32_t f = 0; f < nf; ++f) {
        if (!in_range(mesh, f)) continue;
        const auto& tri = mesh.triangles[f];
        const double vol =
            cone_volume(apex, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
        rep.volume += vol;
        if (!hm.face_used({f})) continue;
        ComponentInfo& c = rep.components[comp_of_face[f]];
        ++c.faces;
        c.volume += vol;
    }
    for (std::uint32_t e = 0; e < ne; ++e) {
        ComponentInfo& c = rep.components[comp_of_face[hm.edge_halfedges[hm.edge_begin[e]] / 3]];
        ++c.edges;
        if (edge_boundary[e]) c.closed = false;
        if (edge_nonmanifold[e]) c.manifold = false;
        if (edge_inconsistent[e]) c.oriented = false;
        if (edge_twisted[e]) c.orientable = false;
    }
    // Vertices per component: the distinct components among each vertex's corners.
    for (std::uint32_t v = 0; v < nv; ++v) {
        scratch.clear();
        for (std::uint32_t k = star_begin[v]; k < star_begin[v + 1]; ++k)
            scratch.push_back(comp_of_face[star[k] / 3]);
        std::sort(scratch.begin(), scratch.end());
        scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
        for (std::uint32_t c : scratch) {
            ++rep.components[c].vertices;
            if (vertex_pinched[v]) rep.components[c].manifold = false;
        }
    }
    for (ComponentInfo& c : rep.components) {
        c.euler = static_cast<long long>(c.vertices) - static_cast<long long>(c.edges) +
                  static_cast<long long>(c.faces);
        if (!c.manifold) c.orientable = false;  // undefined across non-manifold edges
        if (c.closed && c.manifold && c.orientable) c.genus = static_cast<int>((2 - c.euler) / 2);
    }

    // Boundary loops: boundary edges joined at shared vertices, ordered by first edge.
    detail::UnionFind loops(nv);
    for (std::uint32_t e = 0; e < ne; ++e) {
        if (!edge_boundary[e]) continue;
        const std::uint32_t h = hm.edge_halfedges[hm.edge_begin[e]];
        loops.unite(hm.source({h}).idx, hm.target({h}).idx);
    }
    std::vector<std::uint32_t> loop_of_root(nv, kNone);
    for (std::uint32_t e = 0; e < ne; ++e) {
        if (!edge_boundary[e]) continue;
        const std::uint32_t root = loops.find(hm.source({hm.edge_halfedges[hm.edge_begin[e]]}).idx);
        if (loop_of_root[root] == kNone) {
            loop_of_root[root] = static_cast<std::uint32_t>(rep.boundary_loops.size());
            rep.boundary_loops.push_back(0);
        }
        ++rep.boundary_loops[loop_of_root[root]];
    }

}

}  // namespace

MeshReport check(const TriangleMesh& mesh, const CheckOptions& options) {
    MeshReport rep;
    check_topology(mesh, rep);
    if (options.self_intersections) rep.self_intersections = find_self_intersections(mesh);
    return rep;
}

}  // namespace cmbg
