// bg_surface.cpp — the slab surface (bg.hpp): every face between a kept
// tetrahedron and a removed one (or the hull) that does not lie in a slice
// plane, plus caps: the inside triangles of each slice that no kept
// tetrahedron covers. The elimination itself is in bg_eliminate.cpp.
#include <algorithm>
#include <string>
#include <vector>

#include "bg_internal.hpp"

namespace cmbg {

SlabSurface extract_slab_surface(const SliceTriangulation& lower, const SliceTriangulation& upper,
                                 const SlabTetrahedra& slab) {
    SlabSurface out;
    detail::eliminate(lower, upper, slab, out);
    const std::uint32_t n = static_cast<std::uint32_t>(slab.tets.size());
    const std::uint32_t nlo = static_cast<std::uint32_t>(lower.points.size());
    const std::vector<std::uint8_t>& kept = out.kept;
    for (std::uint32_t i = 0; i < n; ++i) {
        if (!kept[i]) continue;
        const SlabTet& t = slab.tets[i];
        for (int f = 0; f < 4; ++f) {
            const std::uint32_t j = t.nbr[f];
            if (j != kNone && kept[j]) continue;
            const std::array<std::uint32_t, 3> tri = detail::outward_face(t, f);
            if (!detail::planar_face(tri, nlo)) out.lateral.push_back(tri);
        }
    }
    // Caps: lower triangles are counter-clockwise from above (facing +z);
    // upper ones are reversed to face -z.
    out.lower_covered.assign(lower.triangles.size() / 3, 0);
    out.upper_covered.assign(upper.triangles.size() / 3, 0);
    for (std::uint32_t k = 0; k < out.lower_covered.size(); ++k) {
        out.lower_covered[k] = kept[slab.t1_of_lower[k]];
        if (lower.inside[k] && !out.lower_covered[k])
            out.caps.push_back({lower.triangles[3 * k], lower.triangles[3 * k + 1],
                                lower.triangles[3 * k + 2]});
    }
    for (std::uint32_t k = 0; k < out.upper_covered.size(); ++k) {
        out.upper_covered[k] = kept[slab.t2_of_upper[k]];
        if (upper.inside[k] && !out.upper_covered[k])
            out.caps.push_back({nlo + upper.triangles[3 * k], nlo + upper.triangles[3 * k + 2],
                                nlo + upper.triangles[3 * k + 1]});
    }
    return out;
}

std::string check_slab_surface(const SliceTriangulation& lower, const SliceTriangulation& upper,
                               const SlabSurface& surface) {
    // Directed edges as sorted keys (a << 32 | b); a flat sort instead of a
    // map (this check runs on every BG call of the pipeline).
    auto key = [](std::uint32_t a, std::uint32_t b) {
        return (static_cast<std::uint64_t>(a) << 32) | b;
    };
    std::vector<std::uint64_t> uses;
    uses.reserve(3 * (surface.lateral.size() + surface.caps.size()));
    for (const auto* tris : {&surface.lateral, &surface.caps})
        for (const auto& t : *tris)
            for (int k = 0; k < 3; ++k) uses.push_back(key(t[k], t[(k + 1) % 3]));
    std::sort(uses.begin(), uses.end());
    // Expected border: contour halfedges, lower in the inside triangle's
    // direction, upper reversed.
    std::vector<std::uint64_t> border;
    const std::uint32_t nlo = static_cast<std::uint32_t>(lower.points.size());
    auto contour_edges = [&](const SliceTriangulation& t, std::uint32_t off, bool reverse) {
        for (std::uint32_t e = 0; e < t.triangles.size(); ++e) {
            if (!t.inside[e / 3]) continue;
            const std::uint32_t tw = t.halfedges[e];
            if (tw != kNone && t.inside[tw / 3]) continue;
            const std::uint32_t a = off + t.triangles[e];
            const std::uint32_t b = off + t.triangles[e % 3 == 2 ? e - 2 : e + 1];
            border.push_back(reverse ? key(b, a) : key(a, b));
        }
    };
    contour_edges(lower, 0, false);
    contour_edges(upper, nlo, true);
    std::sort(border.begin(), border.end());
    border.erase(std::unique(border.begin(), border.end()), border.end());
    auto count = [&uses](std::uint64_t e) {
        const auto r = std::equal_range(uses.begin(), uses.end(), e);
        return static_cast<int>(r.second - r.first);
    };
    auto is_border = [&border](std::uint64_t e) {
        return std::binary_search(border.begin(), border.end(), e);
    };
    auto reversed = [](std::uint64_t e) { return (e << 32) | (e >> 32); };
    auto name = [](std::uint64_t e) {
        return std::to_string(e >> 32) + "-" + std::to_string(e & 0xffffffffu);
    };
    for (std::size_t i = 0; i < uses.size();) {
        const std::uint64_t e = uses[i];
        std::size_t j = i;
        while (j < uses.size() && uses[j] == e) ++j;
        const int k = static_cast<int>(j - i);
        i = j;
        const std::uint64_t rev = reversed(e);
        const int back = count(rev);
        if (k > 1) return "edge " + name(e) + " is used " + std::to_string(k) + " times in one direction";
        if (is_border(e)) {
            if (back != 0) return "contour edge " + name(e) + " is not on the border";
        } else if (back != 1) {
            return is_border(rev) ? "contour edge " + name(rev) + " is used in the wrong direction"
                                  : "edge " + name(e) + " is on the border but is no contour edge";
        }
    }
    for (const std::uint64_t e : border)
        if (count(e) == 0) return "contour edge " + name(e) + " is missing from the surface";
    return "";
}

}  // namespace cmbg
