// reconstruct_trace.cpp — the pipeline's optional trace (trace.hpp): copies of
// what the slices and slabs computed, recorded only when
// ReconstructOptions::trace is set. Nothing here feeds back into the result.
#include <algorithm>

#include "cmbg/clip.hpp"
#include "reconstruct_internal.hpp"

namespace cmbg::detail {

void trace_begin(std::size_t slice_count, ReconstructTrace& trace) {
    trace.slices.assign(slice_count, SliceTrace{});
    trace.slabs.assign(slice_count + 1, SlabTrace{});
}

void trace_slice(const PreparedSlice& p, SliceTrace& t) {
    t.z = p.slice->z;
    t.sub = p.conforming.sub;
    t.dt = p.conforming.dt;
    for (const ForestNode& node : p.forest.nodes) {
        t.parent.push_back(node.parent);
        t.depth.push_back(node.depth);
    }
    t.area = p.regions.area;
}

void trace_overlaps(const PreparedSlice* lo, const PreparedSlice* hi, SlabTrace& trace) {
    std::vector<OverlapTrace>& v = trace.overlaps;
    std::sort(v.begin(), v.end(), [](const OverlapTrace& a, const OverlapTrace& b) {
        return a.lower != b.lower ? a.lower < b.lower : a.upper < b.upper;
    });
    v.erase(std::unique(v.begin(), v.end(),
                        [](const OverlapTrace& a, const OverlapTrace& b) {
                            return a.lower == b.lower && a.upper == b.upper;
                        }),
            v.end());
    for (OverlapTrace& o : v)
        if (o.area > 0.0) o.region = intersect(lo->polygons[o.lower], hi->polygons[o.upper]);
}

void trace_footprint(const SliceTriangulation& lower, const SliceTriangulation& upper,
                     const SlabTetrahedra& tets, const SlabSurface& surface, std::uint32_t call,
                     SlabTrace& trace) {
    trace.tetrahedra += tets.tets.size();
    const std::uint32_t nl = static_cast<std::uint32_t>(lower.points.size());
    for (std::size_t k = 0; k < tets.tets.size(); ++k) {
        if (!surface.kept[k]) continue;
        const SlabTet& t = tets.tets[k];
        TetFootprint f;
        f.kind = t.kind;
        f.call = call;
        // Lower vertices first, each side in the tetrahedron's vertex order.
        std::size_t w = 0;
        for (int side = 0; side < 2; ++side)
            for (std::uint32_t v : t.v) {
                if ((v < nl) != (side == 0)) continue;
                f.points[w++] = v < nl ? lower.points[v] : upper.points[v - nl];
            }
        trace.footprint.push_back(f);
    }
}

}  // namespace cmbg::detail
