// brep_topology.cpp — the topology half of check() (brep.hpp): every
// MeshReport field except the self-intersections (definitions in
// brep_check.cpp's header comment).
//
// Lean arrays, built once from the triangles (no HalfedgeMesh copy):
//   - per face a flag byte (in range, usable in the topology, degenerate);
//   - the halfedges of usable faces grouped by undirected edge (CSR, edges
//     in (min, max) vertex order, halfedges ascending: the grouping of
//     build_halfedges), by a counting sort on the lower endpoint and small
//     sorts of each bucket by the upper one (as 64-bit keys upper << 32 |
//     halfedge, so each upper endpoint is read once);
//   - the corners (= outgoing halfedges) of usable faces grouped by vertex,
//     in the edge grouping's two arrays once the edges are done (the same
//     sizes), and the faces' components in their union-find's array: no
//     fresh pages for them (page faults cost 10-20 us each on the project's
//     VMs and do not overlap across threads).
// Fans are found per vertex: two corners at v are in one fan when their
// faces share an edge at v, i.e. a neighbour w (a face with distinct
// vertices has the edge {v, w} when it has both), so a small union-find
// over the vertex's corners replaces one over all 3F corners; a star of at
// most kSmallStar corners compares its corners pair by pair (a bounded
// O(d^2), no sort), a larger one sorts its (neighbour, corner) keys:
// O(d log d) per vertex, O(F log F) at worst in all.
//
// Threads: the exact degeneracy tests, the bucket sorts, the coordinate
// sort, the fans and the vertices per component run over disjoint ranges,
// each writing its own slots or counts merged in range order; face and
// orientation union-finds, components and loops stay sequential. The
// report is the same for any thread count.
//
// On request the pass also returns what the pinch repair needs
// (TopologyDefects): the complete defect lists, the candidates' stars with
// their components, and per component its edge-only flags.
#include <algorithm>
#include <numeric>

#include "brep_check_internal.hpp"
#include "brep_internal.hpp"
#include "parallel.hpp"

namespace cmbg::detail {
namespace {

using Tri = std::array<std::uint32_t, 3>;

/// Face flag bits.
constexpr std::uint8_t kInRange = 1;     ///< every index < vertex count
constexpr std::uint8_t kUsable = 2;      ///< in range and three distinct indices
constexpr std::uint8_t kDegenerate = 4;  ///< zero area, exactly (is_degenerate)

/// Edge flag bits.
constexpr std::uint8_t kBoundary = 1;
constexpr std::uint8_t kNonmanifold = 2;
constexpr std::uint8_t kInconsistent = 4;
constexpr std::uint8_t kTwisted = 8;  ///< closes an odd cycle of the orientation parity

/// Appends x to a report list unless it is full.
template <class T>
void keep(std::vector<T>& list, const T& x) {
    if (list.size() < kReportListed) list.push_back(x);
}

/// Start vertex of halfedge h.
std::uint32_t source(const TriangleMesh& m, std::uint32_t h) { return m.triangles[h / 3][h % 3]; }
/// End vertex of halfedge h.
std::uint32_t target(const TriangleMesh& m, std::uint32_t h) {
    return m.triangles[h / 3][h % 3 == 2 ? 0 : h % 3 + 1];
}
/// Upper endpoint of halfedge h.
std::uint32_t upper(const TriangleMesh& m, std::uint32_t h) { return std::max(source(m, h), target(m, h)); }
/// Buckets of at most this many keys are insertion-sorted.
constexpr std::size_t kInsertionSortMax = 24;

/// Sorts v ascending: insertion sort when short (the common case: a few
/// edges per vertex), std::sort otherwise.
void sort_small(std::vector<std::uint64_t>& v) {
    if (v.size() > kInsertionSortMax) {
        std::sort(v.begin(), v.end());
        return;
    }
    for (std::size_t i = 1; i < v.size(); ++i) {
        const std::uint64_t x = v[i];
        std::size_t j = i;
        for (; j > 0 && v[j - 1] > x; --j) v[j] = v[j - 1];
        v[j] = x;
    }
}

/// Per face: kInRange, kUsable, kDegenerate.
std::vector<std::uint8_t> face_flags(const TriangleMesh& mesh, unsigned threads) {
    std::vector<std::uint8_t> flags(mesh.triangles.size(), 0);
    const std::size_t nv = mesh.vertices.size();
    run_ranges(flags.size(), threads, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t f = lo; f < hi; ++f) {
            const Tri& t = mesh.triangles[f];
            const bool distinct = t[0] != t[1] && t[1] != t[2] && t[2] != t[0];
            const bool in_range = t[0] < nv && t[1] < nv && t[2] < nv;
            std::uint8_t b = in_range ? kInRange : 0;
            if (in_range && distinct) b |= kUsable;
            if (!distinct || (in_range && is_degenerate(mesh, static_cast<std::uint32_t>(f)))) b |= kDegenerate;
            flags[f] = b;
        }
    });
    return flags;
}

/// Halfedges of the usable faces grouped by edge (see the header comment).
struct EdgeGroups {
    std::vector<std::uint32_t> begin;      ///< per edge + 1
    std::vector<std::uint32_t> halfedges;  ///< grouped, ascending within an edge
    std::vector<std::uint32_t> bucket;     ///< per vertex + 1: its first halfedge as lower endpoint
    std::uint32_t count() const { return begin.empty() ? 0 : static_cast<std::uint32_t>(begin.size() - 1); }
};

EdgeGroups group_edges(const TriangleMesh& mesh, const std::vector<std::uint8_t>& flags, unsigned threads) {
    const std::uint32_t nv = static_cast<std::uint32_t>(mesh.vertices.size());
    const std::uint32_t nf = static_cast<std::uint32_t>(mesh.triangles.size());
    EdgeGroups g;
    std::vector<std::uint32_t>& bucket = g.bucket;
    bucket.assign(std::size_t{nv} + 1, 0);
    for (std::uint32_t f = 0; f < nf; ++f) {
        if (!(flags[f] & kUsable)) continue;
        const Tri& t = mesh.triangles[f];
        for (std::uint32_t i = 0; i < 3; ++i) ++bucket[std::min(t[i], t[i == 2 ? 0 : i + 1]) + 1];
    }
    for (std::size_t v = 0; v < nv; ++v) bucket[v + 1] += bucket[v];
    g.halfedges.resize(bucket[nv]);
    {
        std::vector<std::uint32_t> fill(bucket.begin(), bucket.end() - 1);
        for (std::uint32_t f = 0; f < nf; ++f) {
            if (!(flags[f] & kUsable)) continue;
            const Tri& t = mesh.triangles[f];
            for (std::uint32_t i = 0; i < 3; ++i)
                g.halfedges[fill[std::min(t[i], t[i == 2 ? 0 : i + 1])]++] = 3 * f + i;
        }
    }
    // Each bucket by (upper endpoint, halfedge), as keys upper << 32 | h
    // (upper read once per halfedge); a byte marks each edge's first
    // halfedge, and each range of vertices counts its edges, so the edge
    // starts are written by the same ranges at offsets from those counts
    // into an array of the exact size (grown by push_back, its copies were
    // the check's fresh pages: 4 800 page faults of syn1's 1-thread check).
    std::vector<std::uint8_t> first(g.halfedges.size(), 0);
    const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, nv));
    std::vector<std::uint32_t> at(parts + 1, 0);
    run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t plo, std::size_t phi) {
        std::vector<std::uint64_t> keys;
        for (std::size_t p = plo; p < phi; ++p) {
            const std::size_t v_lo = nv * p / parts, v_hi = nv * (p + 1) / parts;
            for (std::size_t v = v_lo; v < v_hi; ++v) {
                const std::uint32_t b = bucket[v], e = bucket[v + 1];
                keys.clear();
                for (std::uint32_t k = b; k < e; ++k)
                    keys.push_back(std::uint64_t{upper(mesh, g.halfedges[k])} << 32 | g.halfedges[k]);
                sort_small(keys);
                for (std::uint32_t k = b; k < e; ++k) {
                    const std::uint64_t key = keys[k - b];
                    g.halfedges[k] = static_cast<std::uint32_t>(key);
                    first[k] = k == b || (key >> 32) != (keys[k - b - 1] >> 32);
                }
            }
            at[p + 1] = static_cast<std::uint32_t>(
                std::count(first.begin() + bucket[v_lo], first.begin() + bucket[v_hi], std::uint8_t{1}));
        }
    });
    for (std::size_t p = 0; p < parts; ++p) at[p + 1] += at[p];
    if (g.halfedges.empty()) return g;
    g.begin.resize(std::size_t{at[parts]} + 1);
    run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t plo, std::size_t phi) {
        for (std::size_t p = plo; p < phi; ++p) {
            std::uint32_t* out = g.begin.data() + at[p];
            const std::uint8_t* is_first = first.data();
            const std::uint32_t k_hi = bucket[nv * (p + 1) / parts];
            for (std::uint32_t k = bucket[nv * p / parts]; k < k_hi; ++k)
                if (is_first[k]) *out++ = k;
        }
    });
    g.begin.back() = static_cast<std::uint32_t>(g.halfedges.size());
    return g;
}

/// Corners of the usable faces grouped by vertex, ascending: vertex v's are
/// corners[begin[v] .. begin[v + 1]).
void corners_by_vertex(const TriangleMesh& mesh, const std::vector<std::uint8_t>& flags,
                       std::vector<std::uint32_t>& begin, std::vector<std::uint32_t>& corners) {
    const std::uint32_t nv = static_cast<std::uint32_t>(mesh.vertices.size());
    const std::uint32_t nf = static_cast<std::uint32_t>(mesh.triangles.size());
    begin.assign(std::size_t{nv} + 1, 0);
    for (std::uint32_t f = 0; f < nf; ++f)
        if (flags[f] & kUsable)
            for (std::uint32_t v : mesh.triangles[f]) ++begin[v + 1];
    for (std::size_t v = 0; v < nv; ++v) begin[v + 1] += begin[v];
    corners.assign(begin.back(), 0);
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
    for (std::uint32_t f = 0; f < nf; ++f)
        if (flags[f] & kUsable)
            for (std::uint32_t i = 0; i < 3; ++i) corners[fill[mesh.triangles[f][i]]++] = 3 * f + i;
}

/// Number of vertices equal in coordinates to a lower-indexed vertex: the
/// coordinates' order keys are sorted as plain integers, in ranges on the
/// threads, then merged.
std::uint32_t count_coincident(const TriangleMesh& mesh, unsigned threads) {
    struct Key {
        std::uint64_t x, y, z;
        bool operator<(const Key& o) const {
            return x != o.x ? x < o.x : y != o.y ? y < o.y : z < o.z;
        }
        bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
    };
    const std::size_t n = mesh.vertices.size();
    std::vector<Key> keys(n);
    const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, n));
    run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t plo, std::size_t phi) {
        for (std::size_t p = plo; p < phi; ++p) {
            const std::size_t lo = n * p / parts, hi = n * (p + 1) / parts;
            for (std::size_t i = lo; i < hi; ++i) {
                const Point3& q = mesh.vertices[i];
                keys[i] = {ordered_bits(q.x), ordered_bits(q.y), ordered_bits(q.z)};
            }
            std::sort(keys.begin() + static_cast<std::ptrdiff_t>(lo), keys.begin() + static_cast<std::ptrdiff_t>(hi));
        }
    });
    for (std::size_t p = 1; p < parts; ++p)
        std::inplace_merge(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(n * p / parts),
                           keys.begin() + static_cast<std::ptrdiff_t>(n * (p + 1) / parts));
    std::uint32_t c = 0;
    for (std::size_t i = 1; i < n; ++i)
        if (keys[i] == keys[i - 1]) ++c;
    return c;
}

/// The faces joined through edges: UnionFind (brep_internal.hpp: path
/// halving, the smaller index the root, so a parent is never above its
/// child) on an array that then becomes the faces' component numbers in
/// place, instead of a second array of F words beside it.
struct FaceSets {
    std::vector<std::uint32_t> parent;

    explicit FaceSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::uint32_t{0}); }
    std::uint32_t find(std::uint32_t x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    }
    void unite(std::uint32_t a, std::uint32_t b) {
        a = find(a);
        b = find(b);
        if (a == b) return;
        if (a < b) parent[b] = a; else parent[a] = b;
    }
};

/// Stars of at most this many corners are joined pair by pair (O(d^2),
/// cheaper than sorting for the few corners of a typical vertex).
constexpr std::uint32_t kSmallStar = 12;

/// Whether the corners star[b .. e) of vertex v form more than one fan:
/// corners sharing a neighbour (a face's next or previous vertex) are in
/// one fan (scratch: reused buffers).
bool is_pinched(const TriangleMesh& mesh, const std::uint32_t* star, std::uint32_t d,
                std::vector<std::uint64_t>& near, std::vector<std::uint32_t>& parent) {
    if (d < 2) return false;
    if (d <= kSmallStar) {  // every pair of corners compared: no sort
        std::uint32_t next[kSmallStar], prev[kSmallStar], up[kSmallStar];
        for (std::uint32_t j = 0; j < d; ++j) {
            const std::uint32_t c = star[j];
            next[j] = target(mesh, c);
            prev[j] = source(mesh, c % 3 == 0 ? c + 2 : c - 1);  // previous halfedge's start
            up[j] = j;
        }
        auto root = [&up](std::uint32_t x) {
            while (up[x] != x) x = up[x] = up[up[x]];
            return x;
        };
        std::uint32_t fans = d;
        for (std::uint32_t j = 1; j < d; ++j)
            for (std::uint32_t k = 0; k < j; ++k) {
                if (next[j] != next[k] && next[j] != prev[k] && prev[j] != next[k] && prev[j] != prev[k]) continue;
                const std::uint32_t a = root(j), b = root(k);
                if (a == b) continue;
                up[std::max(a, b)] = std::min(a, b);
                if (--fans == 1) return false;
            }
        return fans > 1;
    }
    near.clear();  // (neighbour, corner) as neighbour << 32 | corner
    for (std::uint32_t j = 0; j < d; ++j) {
        const std::uint32_t c = star[j];
        near.push_back(std::uint64_t{target(mesh, c)} << 32 | j);
        near.push_back(std::uint64_t{source(mesh, c % 3 == 0 ? c + 2 : c - 1)} << 32 | j);  // previous halfedge's start
    }
    sort_small(near);
    parent.resize(d);
    for (std::uint32_t j = 0; j < d; ++j) parent[j] = j;
    auto find = [&parent](std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    std::uint32_t fans = d;
    for (std::size_t k = 1; k < near.size(); ++k) {
        if ((near[k] >> 32) != (near[k - 1] >> 32)) continue;
        const std::uint32_t a = find(static_cast<std::uint32_t>(near[k - 1])), b = find(static_cast<std::uint32_t>(near[k]));
        if (a == b) continue;
        parent[std::max(a, b)] = std::min(a, b);
        --fans;
    }
    return fans > 1;
}

/// Per edge: valence and orientation; the components (faces joined through
/// edges, ordered by their smallest face) with their edge counts and
/// flags; the boundary loops; every non-manifold edge into *defects when
/// given. Returns each face's component (kNone for an unusable face). The
/// edge arrays and union-finds live only here, so they are freed before the
/// corners are grouped by vertex, except the halfedges' two arrays: handed
/// over as `spare_begin` and `spare` for the corners' grouping by vertex
/// (the same sizes: a vertex's slots, and one per corner of a usable face),
/// so those reuse the pages already touched instead of fresh ones.
std::vector<std::uint32_t> edge_pass(const TriangleMesh& mesh, const std::vector<std::uint8_t>& flags,
                                     unsigned threads, MeshReport& rep, TopologyDefects* defects,
                                     std::vector<std::uint32_t>& spare_begin, std::vector<std::uint32_t>& spare) {
    const std::uint32_t nv = static_cast<std::uint32_t>(mesh.vertices.size());
    const std::uint32_t nf = static_cast<std::uint32_t>(mesh.triangles.size());
    EdgeGroups eg = group_edges(mesh, flags, threads);
    const std::uint32_t ne = eg.count();
    rep.edges = ne;
    FaceSets faces(nf);
    std::vector<std::uint8_t> edge_flags(ne, 0);
    {
        ParityUnionFind flips(nf);  // orientability: which faces must flip to agree
        for (std::uint32_t e = 0; e < ne; ++e) {
            const std::uint32_t b = eg.begin[e], end = eg.begin[e + 1];
            const std::uint32_t h0 = eg.halfedges[b];
            const std::uint32_t v0 = source(mesh, h0), v1 = target(mesh, h0);
            std::uint32_t forward = 0;
            for (std::uint32_t k = b; k < end; ++k) {
                const std::uint32_t h = eg.halfedges[k];
                if (source(mesh, h) == v0) ++forward;
                if (k > b) faces.unite(h0 / 3, h / 3);
            }
            const std::uint32_t valence = end - b;
            std::uint8_t fl = 0;
            if (valence == 2) {
                const std::uint32_t h1 = eg.halfedges[b + 1];
                const std::uint8_t same_direction = source(mesh, h1) == v0 ? 1 : 0;
                if (!flips.unite(h0 / 3, h1 / 3, same_direction)) fl |= kTwisted;
            }
            if (valence == 1) {
                fl |= kBoundary;
                ++rep.boundary_edges;
            }
            if (valence > 2) {
                fl |= kNonmanifold;
                ++rep.nonmanifold_edges;
                keep(rep.first_nonmanifold_edges, {std::min(v0, v1), std::max(v0, v1)});
                if (defects) defects->nonmanifold_edges.push_back({std::min(v0, v1), std::max(v0, v1)});
            }
            if (valence >= 2 && 2 * forward != valence) {
                fl |= kInconsistent;
                ++rep.inconsistent_edges;
            }
            edge_flags[e] = fl;
        }
    }

    // Components, ordered by their smallest face (a root is its smallest
    // face), numbered in the union-find's array: in ascending order every
    // face's parent is already done, so one step points it at its root;
    // then a root takes the next number and a face its root's.
    std::vector<std::uint32_t> comp_of_face = std::move(faces.parent);
    for (std::uint32_t f = 0; f < nf; ++f) comp_of_face[f] = comp_of_face[comp_of_face[f]];
    for (std::uint32_t f = 0; f < nf; ++f) {
        if (!(flags[f] & kUsable)) {
            comp_of_face[f] = kNone;
            continue;
        }
        const std::uint32_t root = comp_of_face[f];
        if (root != f) {
            comp_of_face[f] = comp_of_face[root];
            continue;
        }
        comp_of_face[f] = static_cast<std::uint32_t>(rep.components.size());
        ComponentInfo c;
        c.first_face = f;
        c.closed = c.manifold = c.oriented = c.orientable = true;
        rep.components.push_back(c);
    }
    for (std::uint32_t e = 0; e < ne; ++e) {
        ComponentInfo& c = rep.components[comp_of_face[eg.halfedges[eg.begin[e]] / 3]];
        ++c.edges;
        if (edge_flags[e] & kBoundary) c.closed = false;
        if (edge_flags[e] & kNonmanifold) c.manifold = false;
        if (edge_flags[e] & kInconsistent) c.oriented = false;
        if (edge_flags[e] & kTwisted) c.orientable = false;
    }
    // Boundary loops: boundary edges joined at shared vertices, ordered by first edge.
    UnionFind loops(nv);
    for (std::uint32_t e = 0; e < ne; ++e) {
        if (!(edge_flags[e] & kBoundary)) continue;
        const std::uint32_t h = eg.halfedges[eg.begin[e]];
        loops.unite(source(mesh, h), target(mesh, h));
    }
    std::vector<std::uint32_t> loop_of_root(nv, kNone);
    for (std::uint32_t e = 0; e < ne; ++e) {
        if (!(edge_flags[e] & kBoundary)) continue;
        const std::uint32_t root = loops.find(source(mesh, eg.halfedges[eg.begin[e]]));
        if (loop_of_root[root] == kNone) {
            loop_of_root[root] = static_cast<std::uint32_t>(rep.boundary_loops.size());
            rep.boundary_loops.push_back(0);
        }
        ++rep.boundary_loops[loop_of_root[root]];
    }
    spare_begin = std::move(eg.bucket);
    spare = std::move(eg.halfedges);
    return comp_of_face;
}

/// The repair's candidates (pinched vertices and endpoints of non-manifold
/// edges, from defects' full lists) with their corners and the corners'
/// components, copied out of the grouping of all corners by vertex.
void candidate_stars(const std::vector<std::uint32_t>& star_begin, const std::vector<std::uint32_t>& star,
                     const std::vector<std::uint32_t>& comp_of_face, TopologyDefects& defects) {
    VertexStars& c = defects.candidates;
    c.vertices = defects.pinched;
    for (const auto& e : defects.nonmanifold_edges) {
        c.vertices.push_back(e[0]);
        c.vertices.push_back(e[1]);
    }
    std::sort(c.vertices.begin(), c.vertices.end());
    c.vertices.erase(std::unique(c.vertices.begin(), c.vertices.end()), c.vertices.end());
    c.begin.assign(1, 0);
    c.corners.clear();
    defects.candidate_component.clear();
    for (std::uint32_t v : c.vertices) {
        for (std::uint32_t k = star_begin[v]; k < star_begin[v + 1]; ++k) {
            c.corners.push_back(star[k]);
            defects.candidate_component.push_back(comp_of_face[star[k] / 3]);
        }
        c.begin.push_back(static_cast<std::uint32_t>(c.corners.size()));
    }
}

}  // namespace

MeshReport check_topology(const TriangleMesh& mesh, unsigned threads) {
    return check_topology(mesh, threads, nullptr);
}

MeshReport check_topology(const TriangleMesh& mesh, unsigned threads, TopologyDefects* defects) {
    MeshReport rep;
    if (defects) *defects = TopologyDefects{};
    threads = std::max(1u, threads);
    const std::uint32_t nv = static_cast<std::uint32_t>(mesh.vertices.size());
    const std::uint32_t nf = static_cast<std::uint32_t>(mesh.triangles.size());
    rep.vertices = nv;
    rep.triangles = nf;
    rep.coincident_vertices = count_coincident(mesh, threads);

    // Per triangle: validity, degeneracy, used vertices.
    const std::vector<std::uint8_t> flags = face_flags(mesh, threads);
    {
        std::vector<std::uint8_t> used(nv, 0);
        for (std::uint32_t f = 0; f < nf; ++f) {
            if (!(flags[f] & kInRange)) {
                ++rep.invalid_triangles;
                continue;
            }
            for (std::uint32_t v : mesh.triangles[f]) used[v] = 1;
            if (flags[f] & kDegenerate) {
                ++rep.degenerate_triangles;
                keep(rep.first_degenerate, f);
            }
        }
        rep.unused_vertices = static_cast<std::uint32_t>(std::count(used.begin(), used.end(), 0));
    }

    std::vector<std::uint32_t> star_begin, star;  // the edge pass's arrays, reused
    const std::vector<std::uint32_t> comp_of_face = edge_pass(mesh, flags, threads, rep, defects, star_begin, star);
    if (defects) {  // the components' edge flags, before the vertices count
        defects->edge_manifold.clear();
        defects->parity_consistent.clear();
        for (const ComponentInfo& c : rep.components) {
            defects->edge_manifold.push_back(c.manifold);
            defects->parity_consistent.push_back(c.orientable);
        }
    }

    const Point3 apex = volume_apex(mesh);
    for (std::uint32_t f = 0; f < nf; ++f) {
        if (!(flags[f] & kInRange)) continue;
        const Tri& tri = mesh.triangles[f];
        const double vol =
            cone_volume(apex, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
        rep.volume += vol;
        if (!(flags[f] & kUsable)) continue;
        ComponentInfo& c = rep.components[comp_of_face[f]];
        ++c.faces;
        c.volume += vol;
    }

    // Pinched vertices: more than one fan among a vertex's corners.
    corners_by_vertex(mesh, flags, star_begin, star);
    std::vector<std::uint8_t> vertex_pinched(nv, 0);
    {
        const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, nv));
        std::vector<std::vector<std::uint32_t>> first(parts), all(defects ? parts : 0);
        std::vector<std::uint32_t> count(parts, 0);
        run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t plo, std::size_t phi) {
            std::vector<std::uint64_t> near;
            std::vector<std::uint32_t> parent;
            for (std::size_t p = plo; p < phi; ++p)
                for (std::size_t v = nv * p / parts; v < nv * (p + 1) / parts; ++v) {
                    if (!is_pinched(mesh, star.data() + star_begin[v], star_begin[v + 1] - star_begin[v],
                                    near, parent))
                        continue;
                    vertex_pinched[v] = 1;
                    ++count[p];
                    keep(first[p], static_cast<std::uint32_t>(v));
                    if (defects) all[p].push_back(static_cast<std::uint32_t>(v));
                }
        });
        for (std::size_t p = 0; p < parts; ++p) {
            rep.pinched_vertices += count[p];
            for (std::uint32_t v : first[p]) keep(rep.first_pinched, v);
            if (defects) defects->pinched.insert(defects->pinched.end(), all[p].begin(), all[p].end());
        }
    }

    // Vertices per component: the distinct components among each vertex's
    // corners, counted per range and summed.
    {
        const std::size_t nc = rep.components.size();
        const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, nv));
        std::vector<std::vector<std::uint32_t>> vertices(parts, std::vector<std::uint32_t>(nc, 0));
        std::vector<std::vector<std::uint32_t>> pinched(parts, std::vector<std::uint32_t>(nc, 0));
        run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t plo, std::size_t phi) {
            std::vector<std::uint32_t> scratch;
            for (std::size_t p = plo; p < phi; ++p)
                for (std::size_t v = nv * p / parts; v < nv * (p + 1) / parts; ++v) {
                    scratch.clear();
                    const std::uint32_t b = star_begin[v], e = star_begin[v + 1];
                    bool one = true;  // the common case: every corner in one component
                    for (std::uint32_t k = b; k < e; ++k) {
                        scratch.push_back(comp_of_face[star[k] / 3]);
                        one = one && scratch.back() == scratch.front();
                    }
                    if (!one) {
                        std::sort(scratch.begin(), scratch.end());
                        scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
                    } else if (!scratch.empty()) {
                        scratch.resize(1);
                    }
                    for (std::uint32_t c : scratch) {
                        ++vertices[p][c];
                        if (vertex_pinched[v]) ++pinched[p][c];
                    }
                }
        });
        if (defects) defects->pinched_touching.assign(nc, 0);
        for (std::size_t p = 0; p < parts; ++p)
            for (std::size_t c = 0; c < nc; ++c) {
                rep.components[c].vertices += vertices[p][c];
                if (pinched[p][c]) rep.components[c].manifold = false;
                if (defects) defects->pinched_touching[c] += pinched[p][c];
            }
    }
    for (ComponentInfo& c : rep.components) {
        c.euler = static_cast<long long>(c.vertices) - static_cast<long long>(c.edges) +
                  static_cast<long long>(c.faces);
        if (!c.manifold) c.orientable = false;  // undefined across non-manifold edges
        if (c.closed && c.manifold && c.orientable) c.genus = static_cast<int>((2 - c.euler) / 2);
    }
    if (defects) candidate_stars(star_begin, star, comp_of_face, *defects);

    return rep;
}

}  // namespace cmbg::detail
