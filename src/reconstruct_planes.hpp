// reconstruct_planes.hpp — contacts between the two slabs of one slice
// plane (reconstruct_planes.cpp; not installed), and the per-call form of
// a slab's output that settling them needs (built by run_slab,
// reconstruct_slab.cpp).
//
// Slab p lies between slices p - 1 and p, slab p + 1 between p and p + 1:
// plane p is their common slice. Each slab triangulates subsets of slice
// p's contours, one subset per surfacing call. When the two slabs split
// the slice differently, an edge of one slab's triangulation (e.g. the
// ridge where a hole's tube closes in the plane) can run through the cap
// triangles or ridge edges of the other slab's triangulation: the two
// surfaces touch in the plane along a segment or at a crossing point, and
// the mesh self-intersects (docs/FIDELITY.md, "contacts between adjacent
// slabs"). settle_plane finds such pairs and unites the calls involved, on
// both sides, until both slabs see the touched contours as one subset:
// then both sides use the same subset triangulation there, whose edges
// and triangles meet only in shared faces. A shared in-plane edge with
// faces of both slabs that the pinch repair could not split is such a
// contact too.
#pragma once

#include <array>
#include <cassert>
#include <cstdint>
#include <utility>
#include <vector>

#include "reconstruct_internal.hpp"

namespace cmbg::detail {

/// Union-find over calls, shared by the in-slab fallback and the plane
/// settling: the root of call c (path halving).
inline std::uint32_t call_root(std::vector<std::uint32_t>& parent, std::uint32_t c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
}

/// Unites the classes of calls a and b (the smaller root wins:
/// deterministic); whether they were apart.
inline bool unite_calls(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) {
    a = call_root(parent, a);
    b = call_root(parent, b);
    if (a == b) return false;
    parent[a < b ? b : a] = a < b ? a : b;
    return true;
}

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

/// One surfacing call as built: its contours, the mapping calls it stands
/// for, its triangles (global vertex ids).
struct SlabCall {
    std::vector<std::uint32_t> lower, upper;  ///< contours of each slice, sorted
    std::vector<std::uint32_t> members;       ///< indices into the mapping's calls, sorted
    std::vector<std::array<std::uint32_t, 3>> tris;
};

/// A slab's output kept per call until both its planes are settled.
struct SlabBuild {
    std::vector<SlabCall> calls;  ///< in the order of their smallest member
    std::size_t trace_footprints = 0;  ///< the slab trace's sizes before any call
    std::uint64_t trace_tetrahedra = 0;
};

/// The triangles of slab (lo, hi), per call; either slice may be null (a
/// virtual empty slice). The mapping's calls, with the in-slab fallback
/// (calls whose triangles cross become one call) applied.
[[nodiscard]] Error run_slab(const PreparedSlice* lo, const PreparedSlice* hi, int lower_index,
                             const ReconstructOptions& options, SlabReport& report, SlabBuild& out);

/// Rebuilds a slab with its calls united by the union-find `parent` (over
/// build.calls; each class closed upwards to a region of the forests), then
/// the in-slab fallback again; the report's counters, merges and trace are
/// recounted as if run_slab had built these calls. Returns whether any
/// calls were united.
[[nodiscard]] bool rebuild_slab(const PreparedSlice* lo, const PreparedSlice* hi,
                                const ReconstructOptions& options,
                                std::vector<std::uint32_t> parent, SlabReport& report,
                                SlabBuild& build);

/// Extends the union-find `parent` over build.calls until every class is a
/// region of the forests (reconstruct_slab.cpp's close_upwards); whether it joined any.
[[nodiscard]] bool close_classes(const PreparedSlice* lo, const PreparedSlice* hi,
                                 const SlabBuild& build, std::vector<std::uint32_t>& parent);

/// What one test of a plane found: the calls to unite (combined index:
/// below's calls, then above's at nb + c).
struct PlaneContacts {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> joins;  ///< crossing or stuck call pairs
    std::uint64_t crossing_pairs = 0;  ///< crossing triangle pairs of the two slabs
    std::uint64_t stuck_edges = 0;     ///< in-plane edges the pinch repair cannot split
};

/// Tests plane `mid` between slab `below` (slices lo, mid) and slab
/// `above` (slices mid, hi) once, changing nothing: safe to run for many
/// planes at once on threads (each reads only its two slabs and three
/// slices). O((n + k) log n) for the n triangles of the two slabs with an
/// edge in the plane and k box-overlapping pairs (plus one pass over both
/// slabs' triangles when some in-plane edge has more than two faces, and
/// the repair on each such edge's star). Empty for direct BG or mid null.
[[nodiscard]] PlaneContacts find_plane_contacts(const PreparedSlice* lo, const PreparedSlice* mid,
                                                const PreparedSlice* hi,
                                                const ReconstructOptions& options,
                                                const SlabBuild& below, const SlabBuild& above);

/// What settling one plane changed beyond it.
struct PlaneSettled {
    bool above_rebuilt = false;  ///< slab above rebuilt: its upper plane's test is stale
    /// Slab below rebuilt with other triangles in its lower plane (slice
    /// lo): that plane, settled before, must be tested again.
    bool below_lower_changed = false;
};

/// Settles the contacts at plane `mid` (slabs below and above as in
/// find_plane_contacts); lo or hi may be null (virtual end slabs). `found`
/// is find_plane_contacts' answer on the two slabs as they are now (the
/// stream records a plane's first answer, on the slabs as built, in
/// below_report.contact_pairs / contact_edges). Mapping method
/// only (direct BG sees whole slices on both sides). A round that finds a
/// contact unites at least two calls, so there are at most C + 1 rounds
/// for C calls of the two slabs (1 or 2 on the femur), each rebuilding the
/// two slabs (as the in-slab fallback does) and testing again; a contact
/// that uniting the touching calls cannot change makes one more round
/// with every call at the plane united (direct BG there).
[[nodiscard]] PlaneSettled settle_plane(const PreparedSlice* lo, const PreparedSlice* mid,
                                        const PreparedSlice* hi, const ReconstructOptions& options,
                                        PlaneContacts found, SlabReport& below_report,
                                        SlabBuild& below, SlabReport& above_report,
                                        SlabBuild& above);

/// The slab's triangles in call order (run_slab's output order); empties build.
void flatten(SlabBuild& build, std::vector<std::array<std::uint32_t, 3>>& out);

}  // namespace cmbg::detail
