// brep_internal.hpp — small helpers shared by the brep*.cpp files (not
// installed, not part of the API): a union-find over flat indices, an
// exact total order on coordinates, and the threaded self-intersection test
// with its pair test and reference.
#pragma once

#include <cstdint>
#include <cstring>
#include <numeric>
#include <utility>
#include <vector>

#include "cmbg/brep.hpp"
#include "cmbg/geometry.hpp"

namespace cmbg {
namespace detail {

/// Disjoint sets over 0..n-1 with path halving and union by index (the
/// smaller index becomes the root, so roots are deterministic).
class UnionFind {
public:
    explicit UnionFind(std::size_t n) : parent_(n) {
        std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
    }
    /// Root of x's set: the smallest index in it.
    std::uint32_t find(std::uint32_t x) {
        while (parent_[x] != x) {
            parent_[x] = parent_[parent_[x]];
            x = parent_[x];
        }
        return x;
    }
    /// Merges the sets of a and b.
    void unite(std::uint32_t a, std::uint32_t b) {
        a = find(a);
        b = find(b);
        if (a == b) return;
        if (a < b) parent_[b] = a; else parent_[a] = b;
    }

private:
    std::vector<std::uint32_t> parent_;
};

/// Disjoint sets whose members carry a parity relative to their root (for
/// orientability: the parity says whether a face must be flipped to agree
/// with its root). unite() reports a contradiction instead of merging.
class ParityUnionFind {
public:
    explicit ParityUnionFind(std::size_t n) : parent_(n), parity_(n, 0) {
        std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
    }
    /// Root of x, and x's parity relative to it.
    std::uint32_t find(std::uint32_t x, std::uint8_t& parity) {
        std::uint8_t p = 0;
        std::uint32_t r = x;
        while (parent_[r] != r) {
            p ^= parity_[r];
            r = parent_[r];
        }
        // Path compression: point every node on the path at the root.
        std::uint8_t q = p;
        while (parent_[x] != x) {
            const std::uint32_t up = parent_[x];
            const std::uint8_t old = parity_[x];
            parent_[x] = r;
            parity_[x] = q;
            q ^= old;
            x = up;
        }
        parity = p;
        return r;
    }
    /// Requires parity(a) ^ parity(b) == rel; false if that contradicts what is known.
    bool unite(std::uint32_t a, std::uint32_t b, std::uint8_t rel) {
        std::uint8_t pa, pb;
        const std::uint32_t ra = find(a, pa), rb = find(b, pb);
        if (ra == rb) return (pa ^ pb) == rel;
        if (ra < rb) {
            parent_[rb] = ra;
            parity_[rb] = static_cast<std::uint8_t>(pa ^ pb ^ rel);
        } else {
            parent_[ra] = rb;
            parity_[ra] = static_cast<std::uint8_t>(pa ^ pb ^ rel);
        }
        return true;
    }

private:
    std::vector<std::uint32_t> parent_;
    std::vector<std::uint8_t> parity_;
};

/// A key whose unsigned order is the numeric order of doubles (-0 == +0;
/// NaNs at the ends): lets coordinates be sorted without an invalid comparator.
inline std::uint64_t ordered_bits(double x) {
    if (x == 0.0) x = 0.0;  // fold -0 into +0
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return (u >> 63) ? ~u : (u | (std::uint64_t{1} << 63));
}

/// Lexicographic exact comparison of points through ordered_bits.
inline bool point_less(const Point3& a, const Point3& b) {
    const std::uint64_t ax = ordered_bits(a.x), bx = ordered_bits(b.x);
    if (ax != bx) return ax < bx;
    const std::uint64_t ay = ordered_bits(a.y), by = ordered_bits(b.y);
    if (ay != by) return ay < by;
    return ordered_bits(a.z) < ordered_bits(b.z);
}

/// Whether a and b have equal coordinates in the sense of point_less.
inline bool point_same(const Point3& a, const Point3& b) {
    return !point_less(a, b) && !point_less(b, a);
}

/// p with coordinate `drop` (0 = x, 1 = y, 2 = z) removed, keeping a
/// right-handed order (yz, zx, xy).
inline Point2 project(const Point3& p, int drop) {
    if (drop == 0) return {p.y, p.z};
    if (drop == 1) return {p.z, p.x};
    return {p.x, p.y};
}

/// The corner (= outgoing halfedge) of h's face at vertex v of h.
inline std::uint32_t corner_at(const HalfedgeMesh& hm, std::uint32_t h, std::uint32_t v) {
    return hm.source({h}).idx == v ? h : next(HalfedgeId{h}).idx;
}

/// Corners (= outgoing halfedges) of the used faces grouped by vertex, in
/// ascending order within a vertex: corners of v are
/// corners[begin[v] .. begin[v + 1]). A counting sort, O(V + F).
inline void corners_by_vertex(const HalfedgeMesh& hm, std::vector<std::uint32_t>& begin,
                              std::vector<std::uint32_t>& corners) {
    begin.assign(std::size_t{hm.vertex_count} + 1, 0);
    const std::uint32_t nh = 3 * hm.face_count();
    for (std::uint32_t h = 0; h < nh; ++h)
        if (hm.edge[h] != kNone) ++begin[hm.source({h}).idx + 1];
    for (std::size_t v = 0; v < hm.vertex_count; ++v) begin[v + 1] += begin[v];
    corners.assign(begin.back(), 0);
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
    for (std::uint32_t h = 0; h < nh; ++h)
        if (hm.edge[h] != kNone) corners[fill[hm.source({h}).idx]++] = h;
}

/// One fan of a split vertex in a PinchPlan.
struct PinchFan {
    std::uint32_t vertex = kNone;    ///< the vertex split
    std::uint32_t id = kNone;        ///< the fan's vertex after the repair (vertex itself for the first)
    std::uint32_t star_pos = kNone;  ///< position of the fan's smallest corner in the stars given
};

/// What repair_pinches does to a mesh, decided without changing it
/// (brep_repair.cpp): the report, the copies to append and the corners to
/// point at them. Only vertices whose stars were given can split.
struct PinchPlan {
    RepairReport report;
    std::vector<std::uint32_t> copied;  ///< per new vertex, in append order: the vertex it copies
    std::vector<std::pair<std::uint32_t, std::uint32_t>> rewrites;  ///< (corner 3f + i, new vertex)
    std::vector<PinchFan> fans;         ///< every fan of every split vertex, by (vertex, fan)
    bool plain = true;                  ///< every edge at a split vertex has exactly two faces
};

/// Some vertices with their usable corners (faces of three distinct
/// in-range indices): corners[begin[i] .. begin[i + 1]) are those of
/// vertices[i], ascending; vertices ascending.
struct VertexStars {
    std::vector<std::uint32_t> vertices;
    std::vector<std::uint32_t> begin;    ///< per listed vertex + 1
    std::vector<std::uint32_t> corners;
};

/// What repair_pinches (PinchPairing::SeparateVoids) does to the mesh,
/// deciding each listed vertex from its star alone: exactly its copies,
/// order and report when
/// every vertex it would split is listed (pinched vertices and endpoints
/// of edges with more than two faces are enough; an edge with more than
/// two faces is counted at its lower endpoint). O(star sizes x log).
[[nodiscard]] PinchPlan plan_pinch_repair(const TriangleMesh& mesh, const VertexStars& stars);

/// Applies a plan made on this mesh: appends the copies, rewrites the corners.
void apply_pinch_repair(TriangleMesh& mesh, const PinchPlan& plan);

/// The mesh's vertices followed by the plan's copies, as a new array: the
/// one large allocation of a repair (the vertex array is full), which can
/// be made while others still read the mesh.
[[nodiscard]] std::vector<Point3> vertices_after_repair(const TriangleMesh& mesh, const PinchPlan& plan);

/// apply_pinch_repair with the vertices already made by vertices_after_repair.
void apply_pinch_repair(TriangleMesh& mesh, const PinchPlan& plan, std::vector<Point3>&& vertices);

/// find_self_intersections (brep.hpp) on up to `threads` threads: the same
/// report, field for field, for any thread count (brep_intersect.cpp).
[[nodiscard]] SelfIntersectionReport find_self_intersections(const TriangleMesh& mesh,
                                                             unsigned threads);

/// What one run of the self-intersection test held (for the bench and the tests).
struct SelfIntersectionStats {
    std::size_t bands = 0;         ///< bands of cell layers
    int band_axis = -1;            ///< the banded axis (0 = x, 1 = y, 2 = z), -1 if no grid was made
    std::size_t entries = 0;       ///< (cell, triangle) entries over all bands
    std::size_t peak_entries = 0;  ///< entries of the largest band
    std::size_t peak_bytes = 0;    ///< the test's own buffers at their largest (capacities)
    std::size_t list_bytes = 0;    ///< of which the per-triangle band lists
    bool wide_entries = false;     ///< keys too long to pack with the triangle in 64 bits
};

/// Grid entries per band of the self-intersection test (a band closes
/// before the layer that would pass this): 2^17 entries and their triangles
/// hold about 7 MB of buffers, a small part of any mesh worth banding, and
/// leave enough work per band to keep threads busy (halving it saves 3 MB
/// on a 10^6-vertex reconstruction and costs no instructions).
inline constexpr std::size_t kSelfIntersectionBandEntries = std::size_t{1} << 17;

/// find_self_intersections on up to `threads` threads with bands of about
/// `band_entries` grid entries (the two-argument form uses
/// kSelfIntersectionBandEntries; tests use tiny bands to put pairs at band
/// edges), filling *stats when given. The report does not depend on the
/// band size.
[[nodiscard]] SelfIntersectionReport find_self_intersections(const TriangleMesh& mesh, unsigned threads,
                                                             std::size_t band_entries,
                                                             SelfIntersectionStats* stats);

/// The exact pair test on corner positions (brep_intersect_pair.cpp): what
/// triangles_intersect (brep.hpp) answers, for corners already loaded.
[[nodiscard]] bool corners_intersect(const Point3 (&t)[3], const Point3 (&u)[3]);

}  // namespace detail
}  // namespace cmbg
