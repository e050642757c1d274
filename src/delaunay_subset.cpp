// delaunay_subset.cpp — what one mapping group needs from a conforming
// slice: the Delaunay triangulation of some of its subdivided contours, and
// the inside / outside labels of triangles for a set of contours.
//
// Cost (callgrind, session 7): triangulate_subset on syn0, 1 203 calls and
// 109 000 points, 264.9 -> 220.1 M (about 2 000 instructions a point: the
// kernel's build 161 M, finish 27 M, insertion order 23 M, the debug check
// of the subsegments below 6 M); on femur500 (971 calls of ~80 points)
// 192.6 -> 161.2 M. label_triangles on syn0 18.0 -> 12.5 M once its label
// is also the visited mark. The per-call fixed part (allocations, the kernel's
// zero-filled arrays, vertex_edge over the whole slice) is about 7 %.
#include <cassert>

#include "cmbg/delaunay.hpp"

namespace cmbg {

Triangulation triangulate_subset(const SubdividedSlice& sub, const std::vector<std::uint32_t>& contours) {
    std::vector<VertexIndex> ids;
    std::size_t count = 0;
    for (const std::uint32_t c : contours) {
        count += sub.ring_offsets[c + 1] - sub.ring_offsets[c];
        if (!sub.interior_offsets.empty()) count += sub.interior_offsets[c + 1] - sub.interior_offsets[c];
    }
    ids.reserve(count);
    for (const std::uint32_t c : contours)
        for (std::uint32_t i = sub.ring_offsets[c]; i < sub.ring_offsets[c + 1]; ++i) ids.push_back(sub.ring_vertices[i]);
    if (!sub.interior_offsets.empty())
        for (const std::uint32_t c : contours)
            for (std::uint32_t i = sub.interior_offsets[c]; i < sub.interior_offsets[c + 1]; ++i)
                ids.push_back(sub.interior_vertices[i]);
    Triangulation dt = triangulate(sub.points, ids);
#ifndef NDEBUG
    // An empty circle stays empty when points are removed (decision 2).
    if (dt.triangle_count() > 0)
        for (const VertexIndex v : ids) assert(sub.next[v] == kNone || dt.find_edge(v, sub.next[v]) != kNone);
#endif
    return dt;
}

std::vector<std::uint8_t> label_triangles(const SubdividedSlice& sub, const Triangulation& dt,
                                          const std::vector<std::uint32_t>& contours) {
    const std::size_t nt = dt.triangle_count();
    // label doubles as the visited mark (kUnset until reached); the parity
    // of a triangle does not depend on the order it is reached in, and the
    // triangles are connected, so every one is reached.
    constexpr std::uint8_t kUnset = 0xff;
    std::vector<std::uint8_t> label(nt, kUnset);
    if (nt == 0) return label;
    std::vector<std::uint8_t> selected(sub.contour_count(), 0);
    for (const std::uint32_t c : contours) selected[c] = 1;
    // Crossing a subsegment of a selected contour toggles the parity.
    const auto boundary = [&](HalfedgeIndex e) {
        const VertexIndex a = dt.triangles[e], b = dt.triangles[next_halfedge(e)];
        return selected[sub.contour_of[a]] && sub.is_subsegment(a, b);
    };
    // Seed: a hull triangle, whose outside is outside every contour.
    HalfedgeIndex seed = kNone;
    for (HalfedgeIndex e = 0; e < dt.halfedges.size() && seed == kNone; ++e)
        if (dt.halfedges[e] == kNone) seed = e;
    assert(seed != kNone);
    std::vector<TriangleIndex> stack;
    stack.reserve(nt);
    const TriangleIndex t0 = triangle_of(seed);
    label[t0] = boundary(seed) ? 1 : 0;
    stack.push_back(t0);
    const HalfedgeIndex* twin = dt.halfedges.data();
    while (!stack.empty()) {
        const TriangleIndex t = stack.back();
        stack.pop_back();
        const std::uint8_t lt = label[t];
        const auto cross = [&](HalfedgeIndex e, HalfedgeIndex next_e) {
            const HalfedgeIndex f = twin[e];
            if (f == kNone) return;
            const TriangleIndex u = triangle_of(f);
            if (label[u] != kUnset) return;
            const VertexIndex a = dt.triangles[e], b = dt.triangles[next_e];
            const bool wall = selected[sub.contour_of[a]] && sub.is_subsegment(a, b);
            label[u] = static_cast<std::uint8_t>(lt ^ (wall ? 1 : 0));
            stack.push_back(u);
        };
        cross(3 * t, 3 * t + 1);
        cross(3 * t + 1, 3 * t + 2);
        cross(3 * t + 2, 3 * t);
    }
    return label;
}

}  // namespace cmbg
