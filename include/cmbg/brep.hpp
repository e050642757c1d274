// brep.hpp — the pipeline's output mesh, its halfedge B-Rep, and the checks
// and repairs of the paper's step (e): is the assembled surface a closed,
// consistently oriented 2-manifold without self-intersections?
//
// Data layout (flat arrays, SoA per concept, like mapbox/delaunator):
//   - a TriangleMesh is an indexed triangle soup: vertices (AoS Point3) and
//     triangles (three vertex indices each, counter-clockwise seen from
//     outside when the mesh is oriented outward);
//   - halfedge h = 3*f + i of face f runs from corner i to corner i+1 (mod 3):
//
//              v2
//             /  ^
//      3f+2  /    \  3f+1
//           v      \    (v0, v1, v2 counter-clockwise from outside)
//          v0 ----> v1
//              3f+0
//
//     so face(h) = h / 3 and next(h) = the following halfedge of the same face;
//   - every undirected edge {a, b} has an id; its halfedges (one per face
//     using it, in either direction) are listed contiguously (CSR arrays);
//   - twin(h) is the other halfedge of h's edge when that edge has exactly
//     two faces, kNone otherwise (boundary edge: one face; non-manifold edge:
//     more than two). Twins need not run in opposite directions: an edge used
//     twice in the same direction is manifold but inconsistently oriented.
// This makes the structure total: any soup, however non-manifold, builds
// without failing, which is how check() sees bad meshes. Triangles with an
// out-of-range index or a repeated index take no part in the topology
// (their halfedges have edge kNone); check() counts them.
//
// Exactness: degenerate (zero-area) triangles are decided exactly (all three
// coordinate-plane projections collinear, by orient2d), and the
// self-intersection test decides with orient3d / orient2d only. Volumes are
// floating-point values, never decisions.
//
// Complexity: building, check() and repair_pinches() are O(n) counting sorts
// by vertex plus sorts inside each vertex's star (O(n log n) at worst);
// the self-intersection test uses a uniform grid whose cell is twice the
// mean triangle extent (grown until the entries fit 16 per triangle), cut
// along its longest axis into bands of cell layers of about 2^17 (cell,
// triangle) entries; each band's entries are packed into 64-bit words and
// radix-sorted (O(entries) per pass, band key bits / 11 passes), then the
// pairs in each cell are tested: O(n) for meshes of evenly sized triangles,
// degrading only where many triangles crowd one cell (e.g. huge triangles
// next to tiny ones). Memory beyond the mesh: one byte per triangle, then
// one index per triangle and band it reaches, plus the largest band's
// buffers (about 72 bytes per band triangle and 16 per entry); so about
// 8 bytes per triangle on large reconstructions, and O(n) at worst (a
// mesh whose entries crowd one layer is one band).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cmbg/geometry.hpp"

namespace cmbg {

/// An indexed triangle mesh: the reconstruction's result and the checker's input.
struct TriangleMesh {
    std::vector<Point3> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// Typed handles: one index each (kNone = no element).
struct VertexId { std::uint32_t idx = kNone; };
struct FaceId { std::uint32_t idx = kNone; };
struct HalfedgeId { std::uint32_t idx = kNone; };
struct EdgeId { std::uint32_t idx = kNone; };

/// The face a halfedge belongs to.
[[nodiscard]] inline FaceId face_of(HalfedgeId h) { return {h.idx / 3}; }
/// The next halfedge around the same face.
[[nodiscard]] inline HalfedgeId next(HalfedgeId h) {
    return {h.idx % 3 == 2 ? h.idx - 2 : h.idx + 1};
}
/// The previous halfedge around the same face.
[[nodiscard]] inline HalfedgeId prev(HalfedgeId h) {
    return {h.idx % 3 == 0 ? h.idx + 2 : h.idx - 1};
}
/// Halfedge i (0..2) of face f.
[[nodiscard]] inline HalfedgeId halfedge_of(FaceId f, std::uint32_t i) { return {3 * f.idx + i}; }

/// Halfedge connectivity over a TriangleMesh (see the layout above). It
/// copies the triangles so it stays valid on its own.
struct HalfedgeMesh {
    std::uint32_t vertex_count = 0;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::uint32_t> edge;        ///< per halfedge: its edge, kNone if its face is skipped
    std::vector<std::uint32_t> twin;        ///< per halfedge: see above
    std::vector<std::uint32_t> edge_begin;  ///< per edge + 1: CSR offsets into edge_halfedges
    std::vector<std::uint32_t> edge_halfedges;  ///< halfedges grouped by edge, ascending within

    [[nodiscard]] std::uint32_t face_count() const {
        return static_cast<std::uint32_t>(triangles.size());
    }
    [[nodiscard]] std::uint32_t edge_count() const {
        return edge_begin.empty() ? 0 : static_cast<std::uint32_t>(edge_begin.size() - 1);
    }
    /// Number of faces using edge e.
    [[nodiscard]] std::uint32_t edge_valence(EdgeId e) const {
        return edge_begin[e.idx + 1] - edge_begin[e.idx];
    }
    /// Start vertex of halfedge h.
    [[nodiscard]] VertexId source(HalfedgeId h) const { return {triangles[h.idx / 3][h.idx % 3]}; }
    /// End vertex of halfedge h.
    [[nodiscard]] VertexId target(HalfedgeId h) const { return source(next(h)); }
    /// Whether face f takes part in the topology (valid, distinct indices).
    [[nodiscard]] bool face_used(FaceId f) const { return edge[3 * f.idx] != kNone; }
};

/// Builds the halfedge structure of any triangle soup (never fails).
[[nodiscard]] HalfedgeMesh build_halfedges(const TriangleMesh& mesh);

/// Internal-consistency check of a built structure: "" or the first violation.
[[nodiscard]] std::string check_halfedges(const HalfedgeMesh& hm);

/// How many items of each list the reports keep (counts are always complete).
inline constexpr std::size_t kReportListed = 8;

/// One face-connected component (faces joined through shared edges).
struct ComponentInfo {
    std::uint32_t first_face = 0;  ///< smallest face index in it (components are ordered by it)
    std::uint32_t faces = 0, edges = 0, vertices = 0;
    long long euler = 0;           ///< V - E + F of the component alone
    bool closed = false;           ///< no boundary edge
    bool manifold = false;         ///< no edge with > 2 faces, no pinched vertex
    bool oriented = false;         ///< every two-face edge used once in each direction
    bool orientable = false;       ///< manifold, and some choice of face flips would orient it
    int genus = -1;                ///< (2 - euler) / 2 when closed, manifold, orientable; else -1
    double volume = 0.0;           ///< signed volume (positive = outward normals)
};

/// Result of the self-intersection test.
struct SelfIntersectionReport {
    bool computed = false;               ///< false when the test was not run
    std::uint64_t candidate_pairs = 0;   ///< pairs with overlapping boxes that were tested
    std::uint64_t intersecting_pairs = 0;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> first_pairs;  ///< (t, u), t < u, ascending
};

/// Everything check() finds. Counts are complete; lists keep the first
/// kReportListed items in index order.
struct MeshReport {
    std::uint32_t vertices = 0, triangles = 0, edges = 0;
    std::uint32_t invalid_triangles = 0;    ///< an index >= vertex count (skipped)
    std::uint32_t unused_vertices = 0;      ///< referenced by no valid triangle
    std::uint32_t coincident_vertices = 0;  ///< same coordinates as a lower-indexed vertex
    std::uint32_t degenerate_triangles = 0; ///< zero area, exactly (incl. repeated indices)
    std::vector<std::uint32_t> first_degenerate;
    std::uint32_t boundary_edges = 0;
    std::vector<std::uint32_t> boundary_loops;  ///< edge count of each loop (all loops)
    std::uint32_t nonmanifold_edges = 0;        ///< edges with more than two faces
    std::vector<std::array<std::uint32_t, 2>> first_nonmanifold_edges;  ///< vertex pairs
    std::uint32_t pinched_vertices = 0;         ///< vertices whose faces form more than one fan
    std::vector<std::uint32_t> first_pinched;
    std::uint32_t inconsistent_edges = 0;       ///< edges not used equally often in each direction
    double volume = 0.0;                        ///< signed volume, positive = outward
    std::vector<ComponentInfo> components;
    SelfIntersectionReport self_intersections;

    /// No boundary, no non-manifold edge or vertex, no invalid triangle.
    [[nodiscard]] bool is_closed_manifold() const;
    /// Every edge used equally often in both directions.
    [[nodiscard]] bool is_oriented() const { return inconsistent_edges == 0; }
    /// Closed oriented manifold, positive volume, no degenerate triangle and
    /// (when the test ran) no self-intersection: what the pipeline promises.
    [[nodiscard]] bool is_valid_solid() const;
};

struct CheckOptions {
    bool self_intersections = true;  ///< run the (more costly) self-intersection test
};

/// The B-Rep report of any triangle mesh.
[[nodiscard]] MeshReport check(const TriangleMesh& mesh, const CheckOptions& options = {});

/// Whether triangle t has zero area, decided exactly (repeated or collinear vertices).
[[nodiscard]] bool is_degenerate(const TriangleMesh& mesh, std::uint32_t t);

/// Signed volume (positive when the normals point outward) of the valid triangles.
[[nodiscard]] double signed_volume(const TriangleMesh& mesh);

/// Readable multi-line summary of a report (deterministic).
[[nodiscard]] std::string to_text(const MeshReport& report);

/// The report as one JSON object (deterministic key order and number format).
[[nodiscard]] std::string to_json(const MeshReport& report);

// ---- self-intersection ----------------------------------------------------

/// Pairs of triangles that intersect other than in shared corners or a
/// shared edge. Two triangles "share" a corner when they have a vertex of
/// equal coordinates (the same index, or a copy made by repair_pinches), so
/// that legitimately adjacent triangles and split pinches do not count; they
/// count when they meet anywhere beyond those shared points and segment.
/// Pairs with three shared corners (duplicate faces) count. Triangles of
/// zero area or with invalid indices are skipped (check() reports them).
[[nodiscard]] SelfIntersectionReport find_self_intersections(const TriangleMesh& mesh);

/// Whether triangles t and u of the mesh intersect beyond their shared part
/// (the exact pair test used above; both must be valid and non-degenerate).
[[nodiscard]] bool triangles_intersect(const TriangleMesh& mesh, std::uint32_t t,
                                       std::uint32_t u);

// ---- repair ---------------------------------------------------------------

/// What repair_pinches changed.
struct RepairReport {
    std::uint32_t edges_split = 0;      ///< edges with > 2 faces separated into two-face edges
    std::uint32_t edges_unpaired = 0;   ///< such edges whose faces could not all be paired
    /// Of edges_split, those paired across their void wedges (two voids
    /// touching along the edge; PinchPairing::SeparateVoids).
    std::uint32_t edges_split_across_voids = 0;
    std::uint32_t vertices_split = 0;   ///< vertices whose faces formed more than one fan
    std::uint32_t vertices_added = 0;   ///< new vertex copies created by the splits
    std::vector<std::uint32_t> first_split_vertices;  ///< the first kReportListed split, ascending

    /// Edges plus vertices split (an edge split also splits its two endpoints).
    [[nodiscard]] std::uint32_t total() const { return edges_split + vertices_split; }
};

/// How repair_pinches pairs the faces around an edge with more than two.
enum class PinchPairing : std::uint8_t {
    /// Across the solid wedges, except where that leaves more than two
    /// faces on a copy of the edge (two voids touching along it: that
    /// pairing joins the voids' fans at both ends); there across the void
    /// wedges, which separates the voids and splits the ends
    /// (brep_repair.cpp, step 1b). What reconstruct() does.
    SeparateVoids,
    /// Across the solid wedges only. The plane settling of the
    /// reconstruction asks what this leaves: where two voids touch there,
    /// uniting the slabs' calls gives fewer spurious pieces than separating
    /// the voids (femur at 350 and 500 planes: 34 and 59 components against
    /// 35 and 62).
    SolidWedgesOnly,
};

/// Splits non-manifold edges and pinched vertices in place. Around an edge
/// with more than two faces the faces are sorted by angle (exactly) and
/// paired with a neighbour (`pairing`: the one bounding the same solid
/// wedge given the faces' orientations, or where that cannot make the edge
/// manifold, the same void wedge); then every vertex whose faces form k > 1
/// fans (through paired or two-face edges) becomes k vertices at the same
/// point. New vertices are appended in a deterministic order (by vertex,
/// then by each fan's smallest corner 3f + i); triangles keep their order
/// and orientation. Each vertex is decided from its own star (every face
/// around an edge at v has v), so no whole-mesh structure is built: memory
/// is the corners grouped by vertex, 4 bytes per corner and per vertex.
[[nodiscard]] RepairReport repair_pinches(TriangleMesh& mesh,
                                          PinchPairing pairing = PinchPairing::SeparateVoids);

/// The repair counts as one JSON object (deterministic).
[[nodiscard]] std::string to_json(const RepairReport& report);

}  // namespace cmbg
