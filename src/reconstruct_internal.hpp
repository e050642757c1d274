// reconstruct_internal.hpp — pieces shared by the pipeline's files (not installed).
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "cmbg/bg.hpp"
#include "cmbg/forest.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/trace.hpp"

namespace cmbg::detail {

using Clock = std::chrono::steady_clock;

/// Seconds from t0 to now (the pipeline's stage and slab timings).
inline double since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// A call's contours of one slice, triangulated, as BG's SliceTriangulation,
/// with the slice vertex id of every local vertex (make_side).
struct CallSide {
    SliceTriangulation tri;
    std::vector<std::uint32_t> global;  ///< local vertex -> slice vertex id
};

/// The call sides that the slabs of one slice built, by contour list: the
/// two slabs at a slice often triangulate the same subset of it (femur at
/// 500 planes: half the subsets are the whole slice), and a slab that
/// settles its calls rebuilds them. A side depends only on the slice and
/// the list (make_side is deterministic), so whichever thread builds it
/// first, every caller gets the same side. The key is the list itself
/// (exact comparison: no hash, no collisions; the order matters, it numbers
/// the side's vertices). Thread-safe: slabs x - 1 and x ask concurrently; a
/// side is built outside the lock, and when two threads built the same side
/// the first one kept wins (the other is equal). Memory: once both slabs of
/// the slice have run (slab_done for each), the sides are dropped and no
/// more are kept (later rebuilds of a settled plane build again), so only
/// slices with one slab done hold sides.
class SideCache {
public:
    /// The slab that uses the slice: the one below it (the slice is its
    /// upper side) or the one above it (its lower side).
    enum Slab : std::uint8_t { kBelow = 1, kAbove = 2 };

    SideCache() = default;
    /// Moves (of a PreparedSlice, while no slab uses it) take the state, not the lock.
    SideCache(SideCache&& o) noexcept : sides_(std::move(o.sides_)), done_(o.done_), hits_(o.hits_) {}
    SideCache& operator=(SideCache&& o) noexcept {
        sides_ = std::move(o.sides_);
        done_ = o.done_;
        hits_ = o.hits_;
        return *this;
    }

    /// The side kept for contours, or null.
    [[nodiscard]] std::shared_ptr<const CallSide> find(const std::vector<std::uint32_t>& contours);
    /// Keeps side for contours unless a side is kept already (or both slabs
    /// are done: then nothing is kept); returns the kept one (or side).
    std::shared_ptr<const CallSide> keep(const std::vector<std::uint32_t>& contours,
                                         std::shared_ptr<const CallSide> side);
    /// Slab `slab` of the slice has run; after both, the sides are dropped.
    void slab_done(Slab slab);
    /// How many sides are kept.
    [[nodiscard]] std::size_t size() const;
    /// How many finds returned a kept side.
    [[nodiscard]] std::size_t hits() const;

private:
    mutable std::mutex mu_;
    std::map<std::vector<std::uint32_t>, std::shared_ptr<const CallSide>> sides_;
    std::uint8_t done_ = 0;  ///< Slab bits
    std::size_t hits_ = 0;
};

/// Everything computed once per slice and shared by the two slabs at it.
struct PreparedSlice {
    const Slice* slice = nullptr;
    Forest forest;
    std::vector<PolygonWithHoles> polygons;  ///< per contour (forest.hpp)
    SliceRegions regions;                    ///< areas and boxes for the mapping groups
    ConformingSlice conforming;              ///< Steiner points and the slice DT
    std::uint32_t mesh_offset = 0;           ///< mesh id of the slice's vertex 0
    /// Subset triangulations built for the slabs (side_of, reconstruct_slab.cpp);
    /// mutable: filled through the const slices the slabs see (it locks itself).
    mutable SideCache sides;
};

/// Subset DT of the listed contours of cs, compacted to local ids (ring
/// vertices of the contours in list order, then their interior points).
/// local_of is a scratch array over the slice's vertices, all kNone on entry
/// and on exit. Always builds (reconstruct_slab.cpp).
[[nodiscard]] CallSide make_side(const ConformingSlice& cs, const std::vector<std::uint32_t>& contours,
                                 std::vector<std::uint32_t>& local_of);

/// make_side(s.conforming, contours, local_of) through s.sides (built only
/// when not kept there).
[[nodiscard]] std::shared_ptr<const CallSide> side_of(const PreparedSlice& s,
                                                      const std::vector<std::uint32_t>& contours,
                                                      std::vector<std::uint32_t>& local_of);

/// Per-slab scratch: slice vertex -> local id of the current call, kNone between calls.
struct SlabScratch {
    std::vector<std::uint32_t> local_lower, local_upper;
    /// (lower contour << 32 | upper contour) -> filled regions overlap;
    /// looked up only, never iterated.
    std::unordered_map<std::uint64_t, bool> overlap;
};

// ---- trace hooks (reconstruct_trace.cpp; called only when options.trace is set)

/// Sizes trace.slices (n) and trace.slabs (n + 1) before the stream starts.
void trace_begin(std::size_t slice_count, ReconstructTrace& trace);
/// Copies one prepared slice (with its whole-slice DT) into its slot.
void trace_slice(const PreparedSlice& slice, SliceTrace& trace);
/// Sorts the overlap areas a slab asked for, drops repeats, and adds the
/// clipper's intersection region of each positive one.
void trace_overlaps(const PreparedSlice* lo, const PreparedSlice* hi, SlabTrace& trace);
/// The projections of the kept tetrahedra of one BG call.
void trace_footprint(const SliceTriangulation& lower, const SliceTriangulation& upper,
                     const SlabTetrahedra& tets, const SlabSurface& surface, std::uint32_t call,
                     SlabTrace& trace);

// run_slab (the triangles of one slab, per call) is in reconstruct_planes.hpp.

// ---- the assembly (reconstruct_assemble.cpp)

/// What the assembly removed.
struct AssemblyCounts {
    std::uint64_t cancelled_caps = 0;  ///< pairs of opposite triangles on equal vertices
    std::uint64_t flat_triangles = 0;  ///< triangles of parts lying in one slice plane
};

/// The order key of a triangle for pairing: its sorted vertices, its
/// orientation relative to that order, its place in the concatenation.
struct PairKey {
    std::uint32_t a, b, c;  ///< a < b < c (or equal for repeated indices)
    std::uint32_t odd;      ///< 1 when, smallest first, the other two descend
    std::uint32_t order;    ///< global triangle index

    bool operator<(const PairKey& o) const {
        if (a != o.a) return a < o.a;
        if (b != o.b) return b < o.b;
        if (c != o.c) return c < o.c;
        if (odd != o.odd) return odd < o.odd;
        return order < o.order;
    }
    /// Same vertex set.
    bool same_set(const PairKey& o) const { return a == o.a && b == o.b && c == o.c; }
};

/// The pairing key of triangle t at place `order`.
inline PairKey pair_key(std::array<std::uint32_t, 3> t, std::uint32_t order) {
    // Rotating the smallest index first keeps the orientation.
    const auto m = std::min_element(t.begin(), t.end()) - t.begin();
    std::rotate(t.begin(), t.begin() + m, t.end());
    return {t[0], std::min(t[1], t[2]), std::max(t[1], t[2]), t[1] > t[2] ? 1u : 0u, order};
}

/// Cancels opposite pairs among the keyed triangles (order = index into
/// gone; index order is the concatenation order), marking them in gone:
/// per vertex set, the first min(even, odd) of each orientation. Returns
/// the pair count. Used by the assembly and by the plane test's local
/// mesh (reconstruct_planes.cpp), so both cancel alike.
std::uint64_t cancel_pairs(std::vector<PairKey>& keys, std::vector<std::uint8_t>& gone);

/// The slabs' triangles (slab_tris[k], k = 0 .. n, in global vertex ids:
/// slice i's vertex v is the sum of the earlier slices' point counts plus
/// v) as one mesh: opposite pairs cancelled, flat parts removed, used
/// vertices (points[i] at height z[i]) renumbered in global order,
/// triangles in slab order. The mesh is empty when no triangle is left.
/// The same bytes for any thread count.
[[nodiscard]] AssemblyCounts assemble_slabs(std::vector<std::vector<std::array<std::uint32_t, 3>>>& slab_tris,
                                            const std::vector<std::vector<Point2>>& points,
                                            const std::vector<double>& z, unsigned threads,
                                            TriangleMesh& mesh);

}  // namespace cmbg::detail
