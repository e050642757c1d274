// brep_intersect_plan.cpp — the grid and the bands of the exact
// self-intersection test (brep_intersect.cpp has the entries and the pair
// tests; brep_intersect_grid.hpp the shared pieces).
//
// Grid: the cell edge is twice the mean bounding-box extent of the
// triangles, so a triangle covers a few cells and a cell holds a few
// triangles. Cell indices come from one monotone floating-point map, so
// closed boxes that overlap always share a cell; the grid only affects
// speed, never the answer. When a few huge triangles would cover too many
// small cells, the cell is doubled until the entries fit.
//
// Bands: the cell layers along the axis with the most cells are cut into
// bands of about detail::kSelfIntersectionBandEntries entries, from per-layer
// entry counts (in groups of layers, so the counts stay O(n) on sparse
// grids); a triangle takes part in every band its cells reach, and each
// band lists its triangles in ascending order.
//
// Threads: the degeneracy tests and the box and extent sums that fix the
// grid run on fixed chunks of triangles combined in chunk order; the layer
// counts run on one range of triangles per thread (from 2 * kSumChunk
// triangles on), summed group by group (integers, so in any order), and the
// band lists are filled by the same ranges, each at offsets from its own
// counts of triangles starting and ending per group, so each band keeps its
// triangles in ascending order. The same plan for any thread count
// (test_selfx_plan_threads.cpp). On syn0's mesh the plan is 105 M of the
// test's 838 M instructions at 1 thread, the serial part (the sums and
// offsets over the groups) a few M.
#include <algorithm>
#include <cassert>
#include <cmath>

#include "brep_intersect_grid.hpp"
#include "parallel.hpp"

namespace cmbg::detail::selfx {
namespace {

/// Grid entries allowed per triangle on average: when a few huge triangles
/// would cover too many small cells, the cell is doubled until the total
/// fits (time stays O(n); crowded cells then cost time instead).
constexpr double kMaxEntriesPerTriangle = 16.0;
/// Grid cell edge in mean triangle extents. Any cell size gives the same
/// pairs (each box-overlapping pair is tested once, in the cell of the
/// lowest corner of the boxes' intersection); 2 measured fastest on
/// reconstructed meshes and holds about 3 entries per triangle instead of 8.
constexpr double kCellPerMeanExtent = 2.0;
/// Triangles per chunk of the sums that fix the grid (fixed, so the sums
/// and the grid are the same for any thread count).
constexpr std::size_t kSumChunk = 8192;

/// A chunk's share of the sums that fix the grid.
struct ChunkSums {
    Box3 all{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
    double extent_sum = 0.0;
    std::size_t usable = 0;
};

/// Sets the grid's cell counts from the box of all triangles, and the
/// banded axis: the one with the most cells (z on ties).
void set_extent(Grid& grid, const Box3& all) {
    const CellBox top = grid.cells(all);
    for (int i = 0; i < 3; ++i) grid.n[i] = std::int64_t{top.hi[i]} + 1;
    grid.band = 2;
    for (int i = 1; i >= 0; --i)
        if (grid.n[i] > grid.n[grid.band]) grid.band = i;
    grid.a = grid.band == 0 ? 1 : 0;
    grid.b = grid.band == 2 ? 1 : 2;
}

/// The grid entries along the banded axis, in groups of 2^shift layers
/// (shift the least keeping the groups no more than the triangles, so the
/// histograms stay O(n) on sparse grids): per group, the entries of
/// triangles whose first or last group it is (direct) and of triangles
/// passing through (middle, a difference array); triangles starting and
/// ending per group; and the total. Counted over `parts` contiguous ranges
/// of triangles, part p's triangles starting and ending per group kept
/// apart (part_starts[p], part_ends[p], when parts > 1) for the band lists.
struct LayerCounts {
    int shift = 0;
    std::size_t groups = 0;
    std::vector<std::uint64_t> direct, middle;
    std::vector<std::uint32_t> starts, ends;
    std::uint64_t total = 0;  ///< all entries, saturating at 2^64 - 1
    std::size_t held = 0;     ///< bytes at their largest (the ranges' arrays before they are summed)
    std::size_t parts = 1;
    std::vector<std::vector<std::uint32_t>> part_starts, part_ends;

    /// Bytes held.
    std::size_t bytes() const {
        std::size_t b = (direct.capacity() + middle.capacity()) * sizeof(std::uint64_t) +
                        (starts.capacity() + ends.capacity()) * sizeof(std::uint32_t);
        for (std::size_t p = 0; p < part_starts.size(); ++p)
            b += (part_starts[p].capacity() + part_ends[p].capacity()) * sizeof(std::uint32_t);
        return b;
    }
};

/// a + b, or 2^64 - 1 if that does not fit.
std::uint64_t add_saturating(std::uint64_t a, std::uint64_t b) {
    const std::uint64_t s = a + b;
    return s < a ? ~std::uint64_t{0} : s;
}

/// One range's share of the layer counts (arrays of lc.groups, middle + 1).
struct PartCounts {
    std::vector<std::uint64_t> direct, middle;
    std::vector<std::uint32_t> starts, ends;
    std::uint64_t total = 0;
};

/// Counts the usable triangles of [lo, hi) into pc (groups of 2^s layers of g_len).
void count_range(const TriangleMesh& mesh, const Grid& grid, const std::vector<std::uint8_t>& usable,
                 std::size_t lo_t, std::size_t hi_t, int s, std::size_t groups, PartCounts& pc) {
    const int kx = grid.band;
    const std::size_t g_len = std::size_t{1} << s;
    pc.direct.assign(groups, 0);
    pc.middle.assign(groups + 1, 0);
    pc.starts.assign(groups, 0);
    pc.ends.assign(groups, 0);
    std::uint64_t *direct = pc.direct.data(), *middle = pc.middle.data();
    std::uint32_t *starts = pc.starts.data(), *ends = pc.ends.data();
    std::uint64_t total = 0;
    for (std::size_t t = lo_t; t < hi_t; ++t) {
        if (!usable[t]) continue;
        const CellBox c = grid.cells(box_of(mesh, static_cast<std::uint32_t>(t)));
        // At most 2^21 cells per axis: a box's count fits 63 bits.
        total = add_saturating(total, static_cast<std::uint64_t>(c.hi[0] - c.lo[0] + 1) *
                                          static_cast<std::uint64_t>(c.hi[1] - c.lo[1] + 1) *
                                          static_cast<std::uint64_t>(c.hi[2] - c.lo[2] + 1));
        // Wraps mod 2^64 only when the total is too large to use (the
        // grid is then coarsened and counted again).
        const std::uint64_t per_layer = static_cast<std::uint64_t>(c.hi[grid.a] - c.lo[grid.a] + 1) *
                                        static_cast<std::uint64_t>(c.hi[grid.b] - c.lo[grid.b] + 1);
        const std::size_t lo = static_cast<std::size_t>(c.lo[kx]), hi = static_cast<std::size_t>(c.hi[kx]);
        const std::size_t glo = lo >> s, ghi = hi >> s;
        ++starts[glo];
        ++ends[ghi];
        if (glo == ghi) {
            direct[glo] += per_layer * (hi - lo + 1);
            continue;
        }
        direct[glo] += per_layer * ((glo + 1) * g_len - lo);
        direct[ghi] += per_layer * (hi - ghi * g_len + 1);
        middle[glo + 1] += per_layer * g_len;
        middle[ghi] -= per_layer * g_len;  // mod 2^64, undone by the running sum
    }
    pc.total = total;
}

/// The LayerCounts of the usable triangles, over one range of triangles
/// per thread (at most one per kSumChunk triangles), summed group by group:
/// sums mod 2^64 and a saturating total, so the same counts for any
/// thread count.
LayerCounts count_layers(const TriangleMesh& mesh, const Grid& grid, const std::vector<std::uint8_t>& usable,
                         std::size_t n_usable, unsigned threads) {
    const std::size_t layers = static_cast<std::size_t>(grid.n[grid.band]);
    const std::size_t nf = usable.size();
    LayerCounts lc;
    while (((layers - 1) >> lc.shift) + 1 > std::max<std::size_t>(n_usable, 1)) ++lc.shift;
    const int s = lc.shift;
    const std::size_t groups = lc.groups = ((layers - 1) >> s) + 1;
    const std::size_t parts = lc.parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, nf / kSumChunk));
    std::vector<PartCounts> pc(parts);
    run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t plo, std::size_t phi) {
        for (std::size_t p = plo; p < phi; ++p)
            count_range(mesh, grid, usable, nf * p / parts, nf * (p + 1) / parts, s, groups, pc[p]);
    });
    if (parts == 1) {
        lc.direct = std::move(pc[0].direct);
        lc.middle = std::move(pc[0].middle);
        lc.starts = std::move(pc[0].starts);
        lc.ends = std::move(pc[0].ends);
        lc.total = pc[0].total;
        lc.held = lc.bytes();
        return lc;
    }
    lc.direct.assign(groups, 0);
    lc.middle.assign(groups + 1, 0);
    lc.starts.assign(groups, 0);
    lc.ends.assign(groups, 0);
    run_ranges(groups + 1, threads, [&](std::size_t lo, std::size_t hi) {
        for (const PartCounts& q : pc)
            for (std::size_t g = lo; g < hi; ++g) {
                lc.middle[g] += q.middle[g];
                if (g == groups) continue;
                lc.direct[g] += q.direct[g];
                lc.starts[g] += q.starts[g];
                lc.ends[g] += q.ends[g];
            }
    });
    lc.held = lc.bytes();
    for (const PartCounts& q : pc)
        lc.held += (q.direct.capacity() + q.middle.capacity()) * sizeof(std::uint64_t) +
                   (q.starts.capacity() + q.ends.capacity()) * sizeof(std::uint32_t);
    for (PartCounts& q : pc) {
        lc.total = add_saturating(lc.total, q.total);
        lc.part_starts.push_back(std::move(q.starts));
        lc.part_ends.push_back(std::move(q.ends));
    }
    return lc;
}

/// Cuts the layers of the banded axis into bands of at most band_entries
/// entries (or one group of layers) and lists each band's triangles (those
/// whose cells reach its layers), each of lc's ranges of triangles at its
/// own offsets: the same lists for any thread count.
BandPlan plan_bands(const TriangleMesh& mesh, const Grid& grid, const std::vector<std::uint8_t>& usable,
                    const LayerCounts& lc, std::size_t band_entries) {
    const int kx = grid.band;
    const std::size_t nf = usable.size();
    const std::size_t layers = static_cast<std::size_t>(grid.n[kx]);
    const std::size_t groups = lc.groups, g_len = std::size_t{1} << lc.shift;
    const std::vector<std::uint64_t>&direct = lc.direct, &middle = lc.middle;
    const std::vector<std::uint32_t>&starts = lc.starts, &ends = lc.ends;

    // Bands: runs of groups, closed before the group that would pass
    // band_entries; band b reaches groups [gb, ge): its triangles started
    // before ge and did not end before gb.
    BandPlan plan;
    plan.k0.push_back(0);
    plan.first.push_back(0);
    std::vector<std::size_t> g_cut(1, 0);  // per band its first group, then the group count
    std::uint64_t running = 0, in_band = 0;
    std::size_t started = 0, ended_before = 0, band_g0 = 0;
    for (std::size_t g = 0; g <= groups; ++g) {
        const std::uint64_t in_group = g < groups ? (running += middle[g]) + direct[g] : 0;
        if (g == groups || (in_band > 0 && in_band + in_group > band_entries)) {
            plan.ne.push_back(in_band);
            plan.first.push_back(plan.first.back() + (started - ended_before));
            plan.k0.push_back(static_cast<std::int32_t>(std::min(layers, g * g_len)));
            g_cut.push_back(g);
            for (; band_g0 < g; ++band_g0) ended_before += ends[band_g0];
            in_band = 0;
        }
        if (g == groups) break;
        in_band += in_group;
        started += starts[g];
    }
    // The lists, in triangle order: range p of lc's ranges writes band b's
    // triangles from the band's start plus the earlier ranges' counts in b.
    const std::size_t nb = plan.ne.size(), parts = lc.parts;
    plan.tris.resize(plan.first.back());
    std::vector<std::size_t> at(parts * nb);  // range-major
    if (parts == 1) {
        std::copy(plan.first.begin(), plan.first.end() - 1, at.begin());
    } else {
        run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t plo, std::size_t phi) {
            for (std::size_t p = plo; p < phi; ++p) {  // range p's triangles per band
                const std::vector<std::uint32_t>&ps = lc.part_starts[p], &pe = lc.part_ends[p];
                std::size_t s = 0, e = 0, g = 0, ge = 0;
                for (std::size_t b = 0; b < nb; ++b) {
                    for (; g < g_cut[b]; ++g) e += pe[g];  // ended before the band
                    for (; ge < g_cut[b + 1]; ++ge) s += ps[ge];  // started before its end
                    at[p * nb + b] = s - e;
                }
            }
        });
        for (std::size_t b = 0; b < nb; ++b) {
            std::size_t w = plan.first[b];
            for (std::size_t p = 0; p < parts; ++p) {
                const std::size_t c = at[p * nb + b];
                at[p * nb + b] = w;
                w += c;
            }
            assert(w == plan.first[b + 1]);
        }
    }
    run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t plo, std::size_t phi) {
        for (std::size_t p = plo; p < phi; ++p) {
            std::size_t* band_at = at.data() + p * nb;
            for (std::size_t t = nf * p / parts; t < nf * (p + 1) / parts; ++t) {
                if (!usable[t]) continue;
                const auto& tri = mesh.triangles[t];
                const double z0 = coord(mesh.vertices[tri[0]], kx);
                const double z1 = coord(mesh.vertices[tri[1]], kx);
                const double z2 = coord(mesh.vertices[tri[2]], kx);
                const std::int32_t lo = grid.cell(std::min({z0, z1, z2}), kx), hi = grid.cell(std::max({z0, z1, z2}), kx);
                std::size_t band = static_cast<std::size_t>(
                    std::upper_bound(plan.k0.begin(), plan.k0.end() - 1, lo) - plan.k0.begin() - 1);
                for (; band < nb && plan.k0[band] <= hi; ++band) plan.tris[band_at[band]++] = static_cast<std::uint32_t>(t);
            }
        }
    });
    return plan;
}
}  // namespace

GridPlan plan_grid(const TriangleMesh& mesh, unsigned threads, std::size_t band_entries,
                   SelfIntersectionStats& stats) {
    GridPlan out;
    const std::uint32_t nf = static_cast<std::uint32_t>(mesh.triangles.size());

    // The valid, non-degenerate triangles (the exact degeneracy test is the
    // costly part) and their bounding box and extent sum, by fixed chunks
    // summed in chunk order: the same grid for any thread count.
    std::vector<std::uint8_t> usable(nf, 0);
    const std::size_t chunks = (std::size_t{nf} + kSumChunk - 1) / kSumChunk;
    std::vector<ChunkSums> sums(chunks);
    detail::parallel_for(chunks, threads, [&](std::size_t c) {
        ChunkSums& s = sums[c];
        for (std::size_t t = c * kSumChunk; t < std::min<std::size_t>(nf, (c + 1) * kSumChunk); ++t) {
            bool ok = true;
            for (std::uint32_t v : mesh.triangles[t]) ok = ok && v < mesh.vertices.size();
            if (!ok || is_degenerate(mesh, static_cast<std::uint32_t>(t))) continue;
            const Box3 b = box_of(mesh, static_cast<std::uint32_t>(t));
            for (int i = 0; i < 3; ++i) {
                s.all.lo[i] = std::min(s.all.lo[i], b.lo[i]);
                s.all.hi[i] = std::max(s.all.hi[i], b.hi[i]);
            }
            s.extent_sum += std::max({b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]});
            ++s.usable;
            usable[t] = 1;
        }
    });
    ChunkSums total;
    for (const ChunkSums& s : sums) {
        for (int i = 0; i < 3; ++i) {
            total.all.lo[i] = std::min(total.all.lo[i], s.all.lo[i]);
            total.all.hi[i] = std::max(total.all.hi[i], s.all.hi[i]);
        }
        total.extent_sum += s.extent_sum;
        total.usable += s.usable;
    }
    const std::size_t fixed_bytes = usable.capacity() + sums.capacity() * sizeof(ChunkSums);
    stats.peak_bytes = fixed_bytes;
    if (total.usable < 2) return out;

    Grid& grid = out.grid;
    for (int i = 0; i < 3; ++i) grid.origin[i] = total.all.lo[i];
    const Box3& all = total.all;
    const double span = std::max({all.hi[0] - all.lo[0], all.hi[1] - all.lo[1], all.hi[2] - all.lo[2]});
    double cell = kCellPerMeanExtent * total.extent_sum / static_cast<double>(total.usable);
    cell = std::max(cell, span / static_cast<double>(kCellsPerAxis - 1));
    grid.inv_cell = cell > 0.0 && std::isfinite(1.0 / cell) ? 1.0 / cell : 1.0;
    LayerCounts lc;
    for (;;) {  // ends: once every box spans at most 2 cells per axis, total <= 8 n
        set_extent(grid, all);
        lc = count_layers(mesh, grid, usable, total.usable, threads);
        if (static_cast<double>(lc.total) <= kMaxEntriesPerTriangle * static_cast<double>(total.usable)) break;
        grid.inv_cell *= 0.5;
    }
    stats.peak_bytes = std::max(stats.peak_bytes, fixed_bytes + lc.held);
    out.plan = plan_bands(mesh, grid, usable, lc, band_entries);
    stats.list_bytes = out.plan.bytes();
    out.testable = true;
    return out;
}

}  // namespace cmbg::detail::selfx
