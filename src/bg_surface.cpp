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

namespace {

/// Directed edges grouped by tail vertex (compressed rows), each row sorted
/// by head: iterating rows in order visits the edges in the order of their
/// keys (tail << 32 | head) without a sort of the whole list.
struct EdgeRows {
    std::vector<std::uint32_t> start;  ///< per tail vertex + 1
    std::vector<std::uint32_t> head;

    /// Rows of the edges tails[i] -> heads[i]; all vertices below n.
    void build(const std::vector<std::uint32_t>& tails, const std::vector<std::uint32_t>& heads,
               std::uint32_t n) {
        start.assign(n + 1, 0);
        for (std::uint32_t t : tails) ++start[t + 1];
        for (std::uint32_t v = 0; v < n; ++v) start[v + 1] += start[v];
        head.resize(heads.size());
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < tails.size(); ++i) head[fill[tails[i]]++] = heads[i];
        // Rows are vertex degrees: a few entries mostly, but a vertex of a
        // small contour facing a large one has a degree near the large
        // one's size, so each row is sorted (O(d log d)), never
        // insertion-sorted (O(d^2)).
        // Most rows are a few entries: insertion sort up to kShortRow.
        for (std::uint32_t v = 0; v < n; ++v) {
            const std::uint32_t lo = start[v], hi = start[v + 1];
            if (hi - lo > kShortRow) {
                std::sort(head.begin() + lo, head.begin() + hi);
                continue;
            }
            for (std::uint32_t i = lo + 1; i < hi; ++i) {
                const std::uint32_t x = head[i];
                std::uint32_t j = i;
                for (; j > lo && head[j - 1] > x; --j) head[j] = head[j - 1];
                head[j] = x;
            }
        }
    }
    /// How often a -> b occurs (a scan of a short row, else a binary search).
    int count(std::uint32_t a, std::uint32_t b) const {
        const std::uint32_t lo = start[a], hi = start[a + 1];
        if (hi - lo <= kShortRow) {
            int k = 0;
            for (std::uint32_t i = lo; i < hi; ++i) k += head[i] == b ? 1 : 0;
            return k;
        }
        const auto r = std::equal_range(head.begin() + lo, head.begin() + hi, b);
        return static_cast<int>(r.second - r.first);
    }
    /// Rows up to this long are insertion-sorted and scanned (a vertex has
    /// about six surface edges; O(d^2) stays below std::sort's overhead there).
    static constexpr std::uint32_t kShortRow = 16;
};

/// Appends the expected border of a slab surface to tails / heads: the
/// contour halfedges (between an inside triangle and an outside one or the
/// hull), lower ones in the inside triangle's direction, upper ones
/// reversed; reversed again when `flip`.
void append_contour_edges(const SliceTriangulation& lower, const SliceTriangulation& upper, bool flip,
                          std::vector<std::uint32_t>& tails, std::vector<std::uint32_t>& heads) {
    const std::uint32_t nlo = static_cast<std::uint32_t>(lower.points.size());
    auto contour_edges = [&](const SliceTriangulation& t, std::uint32_t off, bool reverse) {
        for (std::uint32_t e = 0; e < t.triangles.size(); ++e) {
            if (!t.inside[e / 3]) continue;
            const std::uint32_t tw = t.halfedges[e];
            if (tw != kNone && t.inside[tw / 3]) continue;
            const std::uint32_t a = off + t.triangles[e];
            const std::uint32_t b = off + t.triangles[e % 3 == 2 ? e - 2 : e + 1];
            tails.push_back(reverse != flip ? b : a);
            heads.push_back(reverse != flip ? a : b);
        }
    };
    contour_edges(lower, 0, false);
    contour_edges(upper, nlo, true);
}

/// check_slab_surface's verdict in full: the first violation in key order.
std::string first_violation(const SliceTriangulation& lower, const SliceTriangulation& upper,
                            const SlabSurface& surface) {
    // Directed edges in rows per tail vertex, each row sorted: O(n log d)
    // for vertex degrees d, cheaper than one sort of all edges. Edges are
    // examined in the order of their keys (tail << 32 | head), so the first
    // violation reported is the same.
    const std::uint32_t nlo = static_cast<std::uint32_t>(lower.points.size());
    const std::uint32_t nv = nlo + static_cast<std::uint32_t>(upper.points.size());
    std::vector<std::uint32_t> tails, heads;
    tails.reserve(3 * (surface.lateral.size() + surface.caps.size()));
    heads.reserve(tails.capacity());
    for (const auto* tris : {&surface.lateral, &surface.caps})
        for (const auto& t : *tris)
            for (int k = 0; k < 3; ++k) {
                if (t[k] >= nv) return "surface vertex " + std::to_string(t[k]) + " is out of range";
                tails.push_back(t[k]);
                heads.push_back(t[(k + 1) % 3]);
            }
    EdgeRows uses;
    uses.build(tails, heads, nv);
    // Expected border: contour halfedges, lower in the inside triangle's
    // direction, upper reversed.
    tails.clear();
    heads.clear();
    append_contour_edges(lower, upper, false, tails, heads);
    EdgeRows border;
    border.build(tails, heads, nv);
    auto name = [](std::uint32_t a, std::uint32_t b) {
        return std::to_string(a) + "-" + std::to_string(b);
    };
    for (std::uint32_t a = 0; a < nv; ++a) {
        for (std::uint32_t i = uses.start[a]; i < uses.start[a + 1];) {
            const std::uint32_t b = uses.head[i];
            std::uint32_t j = i;
            while (j < uses.start[a + 1] && uses.head[j] == b) ++j;
            const int k = static_cast<int>(j - i);
            i = j;
            const int back = uses.count(b, a);
            if (k > 1) return "edge " + name(a, b) + " is used " + std::to_string(k) + " times in one direction";
            if (border.count(a, b) > 0) {
                if (back != 0) return "contour edge " + name(a, b) + " is not on the border";
            } else if (back != 1) {
                return border.count(b, a) > 0
                           ? "contour edge " + name(b, a) + " is used in the wrong direction"
                           : "edge " + name(a, b) + " is on the border but is no contour edge";
            }
        }
    }
    for (std::uint32_t a = 0; a < nv; ++a)
        for (std::uint32_t i = border.start[a]; i < border.start[a + 1]; ++i)
            if (uses.count(a, border.head[i]) == 0)
                return "contour edge " + name(a, border.head[i]) + " is missing from the surface";
    return "";
}

}  // namespace

std::string check_slab_surface(const SliceTriangulation& lower, const SliceTriangulation& upper,
                               const SlabSurface& surface) {
    // The check runs on every BG call of the pipeline until one fails, so a
    // pass is decided on one edge set: M = the surface's directed edges plus
    // the expected border reversed. The surface is as stated (every edge
    // once in each direction, contour edges once in theirs) exactly when
    // every edge of M occurs once and its reverse once: a contour edge a->b
    // meets its reverse b->a from the border, an inner edge its twin, and a
    // duplicate, a missing twin, a contour edge used backwards or not at
    // all each leave an edge of M without its single reverse (the border
    // never holds both directions of an edge: they would need two inside
    // triangles at one contour halfedge). One row build and one lookup per
    // edge instead of two builds and up to four lookups (syn0: 153 M -> 134 M
    // instructions); a failure is then named by first_violation, which
    // examines the two sets apart, in key order, as before.
    const std::uint32_t nv =
        static_cast<std::uint32_t>(lower.points.size() + upper.points.size());
    std::vector<std::uint32_t> tails, heads;
    const std::size_t surface_edges = 3 * (surface.lateral.size() + surface.caps.size());
    tails.reserve(surface_edges + surface_edges / 4);
    heads.reserve(tails.capacity());
    for (const auto* tris : {&surface.lateral, &surface.caps})
        for (const auto& t : *tris)
            for (int k = 0; k < 3; ++k) {
                if (t[k] >= nv) return first_violation(lower, upper, surface);
                tails.push_back(t[k]);
                heads.push_back(t[(k + 1) % 3]);
            }
    append_contour_edges(lower, upper, true, tails, heads);
    EdgeRows m;
    m.build(tails, heads, nv);
    for (std::uint32_t a = 0; a < nv; ++a)
        for (std::uint32_t i = m.start[a]; i < m.start[a + 1]; ++i) {
            const std::uint32_t b = m.head[i];
            if ((i > m.start[a] && m.head[i - 1] == b) || m.count(b, a) != 1)
                return first_violation(lower, upper, surface);
        }
    return "";
}

}  // namespace cmbg
