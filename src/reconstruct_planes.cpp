// reconstruct_planes.cpp — contacts between the two slabs of one slice
// plane (reconstruct_planes.hpp), settled by uniting the calls involved;
// the test that finds them is reconstruct_contacts.cpp.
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

namespace cmbg::detail {
namespace {

using Tri = std::array<std::uint32_t, 3>;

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
