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
// The flags and union-find live in flat arrays over all triangles and
// vertices (few allocations per task); every task writes only its own
// slots (a plane the flags of its flat triangles and its slice's vertex
// entries, a slab those of its lateral triangles), so the mesh is the same
// bytes for any thread count, and the same as the whole-mesh steps.
// Cost: per slab and plane a sort of its triangles' keys, O(T log(T / n))
// in all, and O(V + T) for the rest.
#include <algorithm>
#include <cassert>

#include "parallel.hpp"
#include "reconstruct_internal.hpp"

namespace cmbg::detail {
namespace {

using Tri = std::array<std::uint32_t, 3>;

/// Tasks that allocate and first touch the big arrays: the per-triangle
/// and the per-vertex ones (and the mesh's vertices and triangles, 24 and
/// 12 bytes each for about twice as many triangles) are of similar size.
constexpr std::size_t kFirstTouchTasks = 2;

/// Triangle classes (see the header comment).
constexpr std::uint8_t kLower = 0, kUpper = 1, kLateral = 2;

/// The assembly's flat arrays over all triangles (global index = place in
/// the slabs' concatenation) and all slice vertices, so that the tasks
/// allocate little: each task writes only its own slots.
struct Soup {
    const std::vector<std::vector<Tri>>& slabs;
    const std::vector<std::uint32_t>& slice_begin;  ///< per slice + 1: first global vertex id
    std::vector<std::uint32_t> tri_begin;           ///< per slab + 1: first global triangle index
    std::vector<std::uint8_t> cls;                  ///< per triangle: kLower, kUpper, kLateral
    std::vector<std::uint8_t> gone;                 ///< per triangle: cancelled or flat
    std::vector<std::uint32_t> parent;              ///< per vertex: union-find of its plane
    std::vector<std::uint8_t> lateral;              ///< per vertex root: reached by a lateral triangle
    std::vector<std::uint32_t> rank;                ///< per vertex: rank among its slice's used ones, or kNone
};

/// Step 1 for slab k's lateral triangles, after classifying its
/// triangles (ids below slice_begin[k] are in slice k - 1).
std::uint64_t classify_and_cancel(Soup& s, std::size_t k) {
    const std::vector<Tri>& tris = s.slabs[k];
    const std::uint32_t split = s.slice_begin[k], base = s.tri_begin[k];
    std::vector<PairKey> keys;
    for (std::uint32_t j = 0; j < tris.size(); ++j) {
        const Tri& t = tris[j];
        const int below = (t[0] < split) + (t[1] < split) + (t[2] < split);
        s.cls[base + j] = below == 3 ? kLower : below == 0 ? kUpper : kLateral;
        if (s.cls[base + j] == kLateral) keys.push_back(pair_key(t, base + j));
    }
    return cancel_pairs(keys, s.gone);
}

/// Calls f(global index, triangle) for plane i's flat triangles in
/// concatenation order: slab i's upper ones, then slab i + 1's lower ones.
template <class F>
void for_flat(const Soup& s, std::size_t i, F f) {
    for (std::size_t k = i; k <= i + 1; ++k) {
        const std::uint8_t want = k == i ? kUpper : kLower;
        const std::vector<Tri>& tris = s.slabs[k];
        for (std::uint32_t j = 0; j < tris.size(); ++j)
            if (s.cls[s.tri_begin[k] + j] == want) f(s.tri_begin[k] + j, tris[j]);
    }
}

/// Steps 1 and 2 for plane i, then slice i's used vertices and their
/// ranks. Returns (pairs, flat triangles removed).
std::pair<std::uint64_t, std::uint64_t> settle_plane(Soup& s, std::size_t i) {
    std::vector<PairKey> keys;
    for_flat(s, i, [&](std::uint32_t g, const Tri& t) { keys.push_back(pair_key(t, g)); });
    const std::uint64_t pairs = cancel_pairs(keys, s.gone);
    std::vector<PairKey>().swap(keys);

    // Union-find over the slice's vertices through the surviving flat triangles.
    const std::uint32_t first = s.slice_begin[i], end = s.slice_begin[i + 1];
    std::uint32_t* parent = s.parent.data();
    for (std::uint32_t v = first; v < end; ++v) parent[v] = v;
    auto find = [parent](std::uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];  // path halving
        return v;
    };
    for_flat(s, i, [&](std::uint32_t g, const Tri& t) {
        if (s.gone[g]) return;
        const std::uint32_t r = find(t[0]);
        parent[find(t[1])] = r;
        parent[find(t[2])] = r;
    });
    // Roots reached by a surviving lateral triangle of slab i or i + 1.
    for (std::size_t k = i; k <= i + 1; ++k) {
        const std::vector<Tri>& tris = s.slabs[k];
        for (std::uint32_t j = 0; j < tris.size(); ++j) {
            const std::uint32_t g = s.tri_begin[k] + j;
            if (s.cls[g] != kLateral || s.gone[g]) continue;
            for (std::uint32_t v : tris[j])
                if (v >= first && v < end) {
                    s.lateral[find(v)] = 1;
                    s.rank[v] = 0;  // used
                }
        }
    }
    std::uint64_t flat = 0;
    for_flat(s, i, [&](std::uint32_t g, const Tri& t) {
        if (s.gone[g]) return;
        if (!s.lateral[find(t[0])]) {
            s.gone[g] = 1;
            ++flat;
            return;
        }
        for (std::uint32_t v : t) s.rank[v] = 0;
    });
    std::uint32_t used = 0;
    for (std::uint32_t v = first; v < end; ++v)
        if (s.rank[v] != kNone) s.rank[v] = used++;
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
    Soup s{slab_tris, slice_begin, std::vector<std::uint32_t>(n + 2, 0), {}, {}, {}, {}, {}};
    for (std::size_t k = 0; k <= n; ++k)
        s.tri_begin[k + 1] = s.tri_begin[k] + static_cast<std::uint32_t>(slab_tris[k].size());
    // Fresh arrays cost a page fault per 4 KB page on first touch (about
    // 15 us each on a virtual machine, kFirstTouchTasks): the per-triangle
    // and the per-vertex arrays are filled on two threads.
    parallel_for(kFirstTouchTasks, threads, [&](std::size_t task) {
        if (task == 0) {
            s.cls.assign(s.tri_begin[n + 1], 0);
            s.gone.assign(s.tri_begin[n + 1], 0);
            s.lateral.assign(slice_begin[n], 0);
        } else {
            s.parent.assign(slice_begin[n], 0);
            s.rank.assign(slice_begin[n], kNone);
        }
    });

    // Step 1 on the lateral triangles, per slab; steps 1 and 2 on the flat
    // ones and the used vertices, per plane.
    std::vector<std::uint64_t> lateral_pairs(n + 1, 0);
    parallel_for(n + 1, threads, [&](std::size_t k) { lateral_pairs[k] = classify_and_cancel(s, k); });
    std::vector<std::pair<std::uint64_t, std::uint64_t>> plane(n);
    parallel_for(n, threads, [&](std::size_t i) { plane[i] = settle_plane(s, i); });
    for (std::uint64_t p : lateral_pairs) counts.cancelled_caps += p;
    for (const auto& p : plane) {
        counts.cancelled_caps += p.first;
        counts.flat_triangles += p.second;
    }
    std::vector<std::uint32_t>().swap(s.parent);
    std::vector<std::uint8_t>().swap(s.lateral);
    std::vector<std::uint8_t>().swap(s.cls);

    // Step 3: vertex and triangle offsets by prefix sums, then per slice
    // and per slab copies into their own ranges.
    std::vector<std::uint32_t> vertex_first(n + 1, 0), tri_first(n + 2, 0);
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t used = 0;
        for (std::uint32_t g = slice_begin[i]; g < slice_begin[i + 1]; ++g) used += s.rank[g] != kNone;
        vertex_first[i + 1] = vertex_first[i] + used;
    }
    for (std::size_t k = 0; k <= n; ++k)
        tri_first[k + 1] = tri_first[k] + static_cast<std::uint32_t>(std::count(
            s.gone.begin() + s.tri_begin[k], s.gone.begin() + s.tri_begin[k + 1], std::uint8_t{0}));
    if (tri_first[n + 1] == 0) return counts;
    parallel_for(kFirstTouchTasks, threads, [&](std::size_t task) {  // same sizes in bytes, about
        if (task == 0) mesh.vertices.resize(vertex_first[n]);
        else mesh.triangles.resize(tri_first[n + 1]);
    });
    parallel_for(n + n + 1, threads, [&](std::size_t task) {
        if (task < n) {  // slice task: its used vertices
            const std::vector<Point2>& pts = points[task];
            for (std::uint32_t v = 0; v < pts.size(); ++v) {
                const std::uint32_t r = s.rank[slice_begin[task] + v];
                if (r != kNone) mesh.vertices[vertex_first[task] + r] = {pts[v].x, pts[v].y, z[task]};
            }
            return;
        }
        const std::size_t k = task - n;  // slab task: its surviving triangles, renumbered
        const std::vector<Tri>& tris = slab_tris[k];
        const std::uint32_t split = slice_begin[k];
        auto id = [&](std::uint32_t g) { return vertex_first[g < split ? k - 1 : k] + s.rank[g]; };
        std::uint32_t w = tri_first[k];
        for (std::uint32_t j = 0; j < tris.size(); ++j)
            if (!s.gone[s.tri_begin[k] + j])
                mesh.triangles[w++] = {id(tris[j][0]), id(tris[j][1]), id(tris[j][2])};
        assert(w == tri_first[k + 1]);
    });
    return counts;
}

std::uint64_t cancel_pairs(std::vector<PairKey>& keys, std::vector<std::uint8_t>& gone) {
    std::sort(keys.begin(), keys.end());
    std::uint64_t pairs = 0;
    for (std::size_t i = 0; i < keys.size();) {
        std::size_t j = i, mid = i;
        while (j < keys.size() && keys[j].same_set(keys[i])) ++j;
        while (mid < j && !keys[mid].odd) ++mid;
        const std::size_t cancel = std::min(mid - i, j - mid);
        for (std::size_t k = 0; k < cancel; ++k) {
            gone[keys[i + k].order] = 1;
            gone[keys[mid + k].order] = 1;
        }
        pairs += cancel;
        i = j;
    }
    return pairs;
}

}  // namespace cmbg::detail
