// reconstruct_assemble.cpp — the pipeline's assembly (reconstruct.hpp,
// detail::assemble_slabs): the slabs' triangles become one mesh.
//
//   1. cancel pairs of triangles with the same vertices and opposite
//      orientations (a region capped from both sides): in each group of
//      equal vertex sets, in the order of the slabs' concatenation, the
//      first "even" triangles cancel against the first "odd" ones (even:
//      with the smallest vertex rotated first, the other two ascend);
//   2. remove the connected parts (vertices shared) whose every triangle
//      lies in one slice plane: closed flat double sheets that step 1
//      missed because the two sides were triangulated differently;
//   3. renumber: the used vertices in global order (slice by slice), the
//      triangles in slab order.
//
// Locality. Slab k uses slices k - 1 and k only (global id g is in slice
// k - 1 when g < slice_begin[k]), so a triangle of slab k is "lateral"
// (vertices of both slices), "lower" (all in slice k - 1) or "upper" (all
// in slice k); slab 0 has only upper, slab n only lower triangles.
//   - Equal vertex sets are equal classes: lateral groups lie inside one
//     slab; the flat triangles of plane i come from slab i (upper) and
//     slab i + 1 (lower), in that concatenation order. So step 1 runs per
//     slab on its lateral triangles and per plane on its flat ones.
//   - A part with only flat triangles lies in one plane (a vertex is in
//     one slice). Starting at a flat triangle of plane i, a path through
//     shared vertices that leaves plane i's flat triangles does so through
//     a triangle with a vertex of slice i that is not flat in plane i: a
//     lateral triangle of slab i or i + 1. So a union-find over slice i's
//     vertices, joined by plane i's surviving flat triangles, with roots
//     marked by surviving lateral triangles' vertices, decides step 2 per
//     plane; it also finds slice i's used vertices for step 3.
// Every task writes only its own slots (a plane writes the flags of its
// flat triangles, a slab those of its lateral ones), so the mesh is the
// same bytes for any thread count, and the same as whole-mesh steps.
// Cost: per slab and plane a sort of its triangles' keys, O(T log(T / n))
// in all, and O(V + T) for the rest.
#include <algorithm>
#include <cassert>

#include "parallel.hpp"
#include "reconstruct_internal.hpp"

namespace cmbg::detail {
namespace {

using Tri = std::array<std::uint32_t, 3>;

/// One slab's triangles by class (positions in its triangle list,
/// ascending), and which of them are gone.
struct SlabParts {
    std::vector<std::uint32_t> lower, upper, lateral;
    std::vector<std::uint8_t> gone;  ///< per triangle; lateral: step 1 of its slab, flat: its plane
};

/// The order key of a triangle for pairing: its sorted vertices, its
/// orientation relative to that order, its place in the concatenation.
struct PairKey {
    std::uint32_t a, b, c;  ///< a < b < c (or equal for repeated indices)
    std::uint32_t odd;      ///< 1 when, smallest first, the other two descend
    std::uint32_t order;    ///< index into the list being cancelled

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
PairKey pair_key(Tri t, std::uint32_t order) {
    // Rotating the smallest index first keeps the orientation.
    const auto m = std::min_element(t.begin(), t.end()) - t.begin();
    std::rotate(t.begin(), t.begin() + m, t.end());
    return {t[0], std::min(t[1], t[2]), std::max(t[1], t[2]), t[1] > t[2] ? 1u : 0u, order};
}

/// Cancels opposite pairs among count triangles given in concatenation
/// order: tri(j) is the j-th, kill(j) removes it. Returns the pair count.
template <class TriAt, class Kill>
std::uint64_t cancel_pairs(std::size_t count, TriAt tri, Kill kill, std::vector<PairKey>& keys) {
    keys.clear();
    for (std::uint32_t j = 0; j < count; ++j) keys.push_back(pair_key(tri(j), j));
    std::sort(keys.begin(), keys.end());
    std::uint64_t pairs = 0;
    for (std::size_t i = 0; i < keys.size();) {
        std::size_t j = i, mid = i;
        while (j < keys.size() && keys[j].same_set(keys[i])) ++j;
        while (mid < j && !keys[mid].odd) ++mid;
        const std::size_t cancel = std::min(mid - i, j - mid);
        for (std::size_t k = 0; k < cancel; ++k) {
            kill(keys[i + k].order);
            kill(keys[mid + k].order);
        }
        pairs += cancel;
        i = j;
    }
    return pairs;
}

/// Step 1 for slab k's lateral triangles, after sorting its triangles into
/// classes (split = slice_begin[k]: ids below it are in slice k - 1).
std::uint64_t classify_and_cancel(const std::vector<Tri>& tris, std::uint32_t split, SlabParts& p) {
    p.gone.assign(tris.size(), 0);
    for (std::uint32_t j = 0; j < tris.size(); ++j) {
        const Tri& t = tris[j];
        const int below = (t[0] < split) + (t[1] < split) + (t[2] < split);
        (below == 3 ? p.lower : below == 0 ? p.upper : p.lateral).push_back(j);
    }
    std::vector<PairKey> keys;
    return cancel_pairs(
        p.lateral.size(), [&](std::uint32_t j) { return tris[p.lateral[j]]; },
        [&](std::uint32_t j) { p.gone[p.lateral[j]] = 1; }, keys);
}

/// Steps 1 and 2 for plane i (slice i's vertices are [first, end)), between
/// slab i (below: its upper triangles) and slab i + 1 (above: its lower
/// ones), then slice i's used vertices: rank[v - first] is the rank of a
/// used vertex among them, kNone when unused. Returns (pairs, flat removed).
std::pair<std::uint64_t, std::uint64_t> settle_plane(const std::vector<Tri>& below_tris,
                                                     SlabParts& below,
                                                     const std::vector<Tri>& above_tris,
                                                     SlabParts& above, std::uint32_t first,
                                                     std::uint32_t end, std::uint32_t* rank) {
    const std::size_t nb = below.upper.size(), na = above.lower.size();
    auto tri = [&](std::uint32_t j) -> const Tri& {
        return j < nb ? below_tris[below.upper[j]] : above_tris[above.lower[j - nb]];
    };
    auto gone = [&](std::uint32_t j) -> std::uint8_t& {
        return j < nb ? below.gone[below.upper[j]] : above.gone[above.lower[j - nb]];
    };
    std::vector<PairKey> keys;
    const std::uint64_t pairs = cancel_pairs(nb + na, tri, [&](std::uint32_t j) { gone(j) = 1; }, keys);

    // Union-find over the slice's vertices through the surviving flat triangles.
    const std::uint32_t m = end - first;
    std::vector<std::uint32_t> parent(m);
    for (std::uint32_t v = 0; v < m; ++v) parent[v] = v;
    auto find = [&parent](std::uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];  // path halving
        return v;
    };
    for (std::uint32_t j = 0; j < nb + na; ++j) {
        if (gone(j)) continue;
        const Tri& t = tri(j);
        const std::uint32_t r = find(t[0] - first);
        parent[find(t[1] - first)] = r;
        parent[find(t[2] - first)] = r;
    }
    // Roots reached by a surviving lateral triangle; kNone in rank marks them.
    std::vector<std::uint8_t> lateral(m, 0);
    auto mark = [&](const std::vector<Tri>& tris, const SlabParts& p) {
        for (std::uint32_t j : p.lateral) {
            if (p.gone[j]) continue;
            for (std::uint32_t v : tris[j])
                if (v >= first && v < end) {
                    lateral[find(v - first)] = 1;
                    rank[v - first] = 0;  // used
                }
        }
    };
    mark(below_tris, below);
    mark(above_tris, above);
    std::uint64_t flat = 0;
    for (std::uint32_t j = 0; j < nb + na; ++j) {
        if (gone(j)) continue;
        const Tri& t = tri(j);
        if (!lateral[find(t[0] - first)]) {
            gone(j) = 1;
            ++flat;
            continue;
        }
        for (std::uint32_t v : t) rank[v - first] = 0;
    }
    std::uint32_t used = 0;
    for (std::uint32_t v = 0; v < m; ++v)
        if (rank[v] != kNone) rank[v] = used++;
    return {pairs, flat};
}

}  // namespace

AssemblyCounts assemble_slabs(std::vector<std::vector<Tri>>& slab_tris,
                              const std::vector<std::vector<Point2>>& points,
                              const std::vector<double>& z, unsigned threads, TriangleMesh& mesh) {
    const std::size_t n = points.size();
    assert(slab_tris.size() == n + 1 && z.size() == n);
    std::vector<std::uint32_t> slice_begin(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
        slice_begin[i + 1] = slice_begin[i] + static_cast<std::uint32_t>(points[i].size());
    AssemblyCounts counts;
    mesh = TriangleMesh{};

    // Step 1 on the lateral triangles, per slab.
    std::vector<SlabParts> parts(n + 1);
    std::vector<std::uint64_t> lateral_pairs(n + 1, 0);
    parallel_for(n + 1, threads, [&](std::size_t k) {
        lateral_pairs[k] = classify_and_cancel(slab_tris[k], slice_begin[k], parts[k]);
    });
    // Steps 1 and 2 on the flat triangles, and the used vertices, per plane.
    std::vector<std::uint32_t> rank(slice_begin[n], kNone);  // per global id: rank in its slice
    std::vector<std::pair<std::uint64_t, std::uint64_t>> plane(n);
    parallel_for(n, threads, [&](std::size_t i) {
        plane[i] = settle_plane(slab_tris[i], parts[i], slab_tris[i + 1], parts[i + 1],
                                slice_begin[i], slice_begin[i + 1], rank.data() + slice_begin[i]);
    });
    for (std::uint64_t p : lateral_pairs) counts.cancelled_caps += p;
    for (const auto& p : plane) {
        counts.cancelled_caps += p.first;
        counts.flat_triangles += p.second;
    }

    // Step 3: vertex and triangle offsets by prefix sums, then per slice
    // and per slab copies into their own ranges.
    std::vector<std::uint32_t> vertex_first(n + 1, 0), tri_first(n + 2, 0);
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t used = 0;
        for (std::uint32_t g = slice_begin[i]; g < slice_begin[i + 1]; ++g) used += rank[g] != kNone;
        vertex_first[i + 1] = vertex_first[i] + used;
    }
    for (std::size_t k = 0; k <= n; ++k)
        tri_first[k + 1] = tri_first[k] + static_cast<std::uint32_t>(
            std::count(parts[k].gone.begin(), parts[k].gone.end(), std::uint8_t{0}));
    if (tri_first[n + 1] == 0) return counts;
    mesh.vertices.resize(vertex_first[n]);
    mesh.triangles.resize(tri_first[n + 1]);
    parallel_for(n + n + 1, threads, [&](std::size_t task) {
        if (task < n) {  // slice task: its used vertices
            const std::vector<Point2>& pts = points[task];
            for (std::uint32_t v = 0; v < pts.size(); ++v) {
                const std::uint32_t r = rank[slice_begin[task] + v];
                if (r != kNone) mesh.vertices[vertex_first[task] + r] = {pts[v].x, pts[v].y, z[task]};
            }
            return;
        }
        const std::size_t k = task - n;  // slab task: its surviving triangles, renumbered
        const std::vector<Tri>& tris = slab_tris[k];
        const std::uint32_t split = slice_begin[k];
        auto id = [&](std::uint32_t g) {
            return vertex_first[g < split ? k - 1 : k] + rank[g];
        };
        std::uint32_t w = tri_first[k];
        for (std::uint32_t j = 0; j < tris.size(); ++j)
            if (!parts[k].gone[j]) mesh.triangles[w++] = {id(tris[j][0]), id(tris[j][1]), id(tris[j][2])};
        assert(w == tri_first[k + 1]);
    });
    return counts;
}

}  // namespace cmbg::detail
