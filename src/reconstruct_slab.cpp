// reconstruct_slab.cpp — one slab of the pipeline: its surfacing calls
// (mapping groups or the direct baseline) and, for each, BG or a cap,
// producing mesh triangles with global vertex ids.
#include <algorithm>
#include <chrono>

#include "cmbg/bg.hpp"
#include "cmbg/clip.hpp"
#include "reconstruct_internal.hpp"

namespace cmbg::detail {
namespace {

using Tri = std::array<std::uint32_t, 3>;

/// A call's contours of one slice, triangulated, as BG's SliceTriangulation,
/// with the slice vertex id of every local vertex.
struct CallSide {
    SliceTriangulation tri;
    std::vector<std::uint32_t> global;  ///< local vertex -> slice vertex id
};

/// Subset DT of the listed contours, compacted to local ids. local_of is a
/// scratch array over the slice's vertices, all kNone on entry and on exit.
CallSide make_side(const ConformingSlice& cs, const std::vector<std::uint32_t>& contours,
                   std::vector<std::uint32_t>& local_of) {
    CallSide side;
    const SubdividedSlice& sub = cs.sub;
    for (std::uint32_t c : contours)
        for (std::uint32_t k = sub.ring_offsets[c]; k < sub.ring_offsets[c + 1]; ++k) {
            const std::uint32_t g = sub.ring_vertices[k];
            local_of[g] = static_cast<std::uint32_t>(side.global.size());
            side.global.push_back(g);
        }
    if (!sub.interior_offsets.empty())
        for (std::uint32_t c : contours)
            for (std::uint32_t k = sub.interior_offsets[c]; k < sub.interior_offsets[c + 1]; ++k) {
                const std::uint32_t g = sub.interior_vertices[k];
                local_of[g] = static_cast<std::uint32_t>(side.global.size());
                side.global.push_back(g);
            }
    const Triangulation dt = triangulate_subset(sub, contours);
    side.tri.inside = label_triangles(sub, dt, contours);
    side.tri.points.reserve(side.global.size());
    for (std::uint32_t g : side.global) {
        side.tri.points.push_back(sub.points[g]);
        side.tri.rank.push_back(g);  // slice ids: the order the 2D perturbation used
    }
    side.tri.triangles.reserve(dt.triangles.size());
    for (std::uint32_t v : dt.triangles) side.tri.triangles.push_back(local_of[v]);
    side.tri.halfedges = dt.halfedges;
    for (std::uint32_t g : side.global) local_of[g] = kNone;
    return side;
}

/// Depth of the outermost contours of a call: even = a solid call, odd = a hole call.
std::uint32_t call_depth(const PreparedSlice* s, const std::vector<std::uint32_t>& contours) {
    std::uint32_t d = ~0u;
    for (std::uint32_t c : contours) d = std::min(d, s->forest.nodes[c].depth);
    return d;
}

void append(std::vector<Tri>& out, Tri t, bool reverse) {
    if (reverse) std::swap(t[1], t[2]);
    out.push_back(t);
}

/// Do the filled regions of lower contour a and upper contour b overlap in
/// projection (area > 0)? Memoised per slab.
bool regions_overlap(const PreparedSlice* lo, const PreparedSlice* hi, std::uint32_t a,
                     std::uint32_t b, SlabScratch& scratch) {
    const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | b;
    const auto it = scratch.overlap.find(key);
    if (it != scratch.overlap.end()) return it->second;
    PolygonWithHoles pa, pb;
    pa.outer = lo->polygons[a].outer;  // the contour as a filled ring (holes ignored)
    pb.outer = hi->polygons[b].outer;
    const bool ov = overlap_area(pa, pb) > 0.0;
    scratch.overlap.emplace(key, ov);
    return ov;
}

/// Counts the lateral triangles that join contours whose regions do not overlap.
std::uint64_t count_bridges(const PreparedSlice* lo, const PreparedSlice* hi, const CallSide& a,
                            const CallSide& b, const std::vector<Tri>& lateral,
                            SlabScratch& scratch) {
    const std::uint32_t na = static_cast<std::uint32_t>(a.global.size());
    std::uint64_t bridges = 0;
    for (const Tri& t : lateral) {
        bool bridge = false;
        for (std::uint32_t u : t)
            for (std::uint32_t v : t) {
                if (u >= na || v < na) continue;  // u lower, v upper
                const std::uint32_t cu = lo->conforming.sub.contour_of[a.global[u]];
                const std::uint32_t cv = hi->conforming.sub.contour_of[b.global[v - na]];
                if (!regions_overlap(lo, hi, cu, cv, scratch)) bridge = true;
            }
        bridges += bridge;
    }
    return bridges;
}

/// One surfacing call: BG when both sides have contours, else a cap.
void surface_call(const PreparedSlice* lo, const PreparedSlice* hi,
                  const std::vector<std::uint32_t>& lower, const std::vector<std::uint32_t>& upper,
                  SlabScratch& scratch, SlabReport& report, std::vector<Tri>& out,
                  SlabTrace* trace, std::uint32_t call_index) {
    const bool hole = (lower.empty() ? call_depth(hi, upper) : call_depth(lo, lower)) % 2 == 1;
    if (!lower.empty() && !upper.empty()) {
        ++report.bg_calls;
        const CallSide a = make_side(lo->conforming, lower, scratch.local_lower);
        const CallSide b = make_side(hi->conforming, upper, scratch.local_upper);
        const SlabTetrahedra tets = build_slab_tetrahedra(a.tri, b.tri);
        const SlabSurface surf = extract_slab_surface(a.tri, b.tri, tets);
        if (report.slab_check.empty()) report.slab_check = check_slab_surface(a.tri, b.tri, surf);
        if (trace) trace_footprint(a.tri, b.tri, tets, surf, call_index, *trace);
        report.tetrahedra += tets.tets.size();
        report.lateral_triangles += surf.lateral.size();
        report.cap_triangles += surf.caps.size();
        report.removed_outside += surf.removed_outside;
        report.removed_non_solid += surf.removed_non_solid;
        report.removed_no_t12 += surf.removed_no_t12;
        report.removed_pinch += surf.removed_pinch;
        report.bridges += count_bridges(lo, hi, a, b, surf.lateral, scratch);
        const std::uint32_t na = static_cast<std::uint32_t>(a.global.size());
        auto mesh_id = [&](std::uint32_t v) {
            return v < na ? lo->mesh_offset + a.global[v] : hi->mesh_offset + b.global[v - na];
        };
        for (const auto* list : {&surf.lateral, &surf.caps})
            for (const Tri& t : *list) append(out, {mesh_id(t[0]), mesh_id(t[1]), mesh_id(t[2])}, hole);
        return;
    }
    // A cap against Φ: nothing above a lower region (facing +z), or nothing
    // below an upper region (facing -z).
    ++report.cap_calls;
    const bool on_lower = !lower.empty();
    const PreparedSlice* s = on_lower ? lo : hi;
    const CallSide side = make_side(s->conforming, on_lower ? lower : upper,
                                    on_lower ? scratch.local_lower : scratch.local_upper);
    for (std::size_t k = 0; k < side.tri.inside.size(); ++k) {
        if (!side.tri.inside[k]) continue;
        ++report.cap_triangles;
        const Tri t = {s->mesh_offset + side.global[side.tri.triangles[3 * k]],
                       s->mesh_offset + side.global[side.tri.triangles[3 * k + 1]],
                       s->mesh_offset + side.global[side.tri.triangles[3 * k + 2]]};
        append(out, t, on_lower == hole);
    }
}

std::vector<std::uint32_t> all_contours(const PreparedSlice* s) {
    std::vector<std::uint32_t> c(s ? s->slice->contours.size() : 0);
    for (std::uint32_t i = 0; i < c.size(); ++i) c[i] = i;
    return c;
}

}  // namespace

Error run_slab(const PreparedSlice* lo, const PreparedSlice* hi, int lower_index,
               const ReconstructOptions& options, SlabReport& report, std::vector<Tri>& out) {
    const auto t0 = std::chrono::steady_clock::now();
    report.lower = lower_index;
    SlabScratch scratch;
    SlabTrace* trace = options.trace ? &options.trace->slabs[lower_index + 1] : nullptr;
    if (lo) scratch.local_lower.assign(lo->conforming.sub.points.size(), kNone);
    if (hi) scratch.local_upper.assign(hi->conforming.sub.points.size(), kNone);
    if (options.method == Method::DirectBG) {
        const std::vector<std::uint32_t> a = all_contours(lo), b = all_contours(hi);
        if (!a.empty() || !b.empty()) surface_call(lo, hi, a, b, scratch, report, out, trace, 0);
    } else {
        const SliceRegions empty_regions;
        const Forest empty_forest;
        SliceRegions lr = lo ? lo->regions : empty_regions, ur = hi ? hi->regions : empty_regions;
        if (!lo) lr.forest = &empty_forest;
        if (!hi) ur.forest = &empty_forest;
        std::vector<OverlapTrace>* asked = trace ? &trace->overlaps : nullptr;
        auto overlap = [lo, hi, asked](std::uint32_t a, std::uint32_t b) {
            const double v = overlap_area(lo->polygons[a], hi->polygons[b]);
            if (asked) asked->push_back({a, b, v, {}});  // trace only
            return v;
        };
        MappingOptions mo;
        mo.threshold = options.threshold;
        mo.lower_slice = lower_index;
        Result<SlabMapping> m = map_slab(lr, ur, make_overlap_oracle(overlap), mo);
        if (!m.ok()) return m.error;
        report.mapping = std::move(m.value);
        if (trace) trace_overlaps(lo, hi, *trace);
        const std::vector<SurfacingCall>& calls = report.mapping.calls;
        for (std::uint32_t c = 0; c < calls.size(); ++c)
            surface_call(lo, hi, calls[c].lower, calls[c].upper, scratch, report, out, trace, c);
    }
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return Error{};
}

}  // namespace cmbg::detail
