// brep_intersect.cpp — exact self-intersection test of a triangle mesh
// (brep.hpp, find_self_intersections).
//
// Candidates: a hashed uniform grid. The cell edge is twice the mean
// bounding-box extent of the triangles, so a triangle covers a few cells and
// a cell holds a few triangles; (cell, triangle) entries are sorted by cell, and every
// pair in a cell whose boxes overlap is tested once: in the cell holding the
// lowest corner of the two boxes' intersection. Cell indices come from one
// monotone floating-point map, so closed boxes that overlap always share a
// cell; the grid only affects speed, never the answer.
//
// Keys number the cells actually spanned, (i * nj + j) * nk + k, so they
// need only log2(ni nj nk) bits; the entries are made in triangle order and
// sorted by a stable LSD radix sort on those bits, which gives (cell,
// triangle) order. The cell of the lowest corner of two boxes' intersection
// is the maximum of their low cells (the cell map is monotone), kept per
// triangle: no floor() per pair.
//
// Threads (detail::find_self_intersections): the degeneracy tests, the
// entry fill, the radix passes (per-range histograms and scatters to offsets
// from one prefix sum) and the pair tests run on disjoint index sets, each
// writing only its own slots; the grid size comes from a sequential sum and
// the cell runs are cut at run boundaries into blocks handed to whichever
// thread is free, whose counts and pairs are merged in block order, so counts
// and listed pairs are the same for any thread count.
//
// Pair test: brep_intersect_pair.cpp (exact, orient3d / orient2d).
#include <algorithm>
#include <cmath>

#include "brep_internal.hpp"
#include "parallel.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/predicates.hpp"

namespace cmbg {
namespace {

using detail::parallel_for;
using detail::run_ranges;

/// Bits per axis of a packed cell key (3 * 21 = 63 bits).
constexpr int kCellBits = 21;
constexpr std::int64_t kCellsPerAxis = std::int64_t{1} << kCellBits;
/// Grid entries allowed per triangle on average: when a few huge triangles
/// would cover too many small cells, the cell is doubled until the total
/// fits (memory stays O(n); crowded cells then cost time instead).
constexpr double kMaxEntriesPerTriangle = 16.0;
/// Grid cell edge in mean triangle extents. Any cell size gives the same
/// pairs (each box-overlapping pair is tested once, in the cell of the
/// lowest corner of the boxes' intersection); 2 measured fastest on
/// reconstructed meshes and holds about 3 entries per triangle instead of 8.
constexpr double kCellPerMeanExtent = 2.0;
/// Found pairs kept before trimming to the kReportListed smallest.
constexpr std::size_t kPairBuffer = 1024;
/// Bits of the key sorted per radix pass (2048 buckets: fits L1 per thread).
constexpr int kRadixBits = 11;
constexpr std::size_t kRadixBuckets = std::size_t{1} << kRadixBits;
/// Entries per pair-test block at least (below, one block per thread would
/// not pay for the hand-out), and blocks per thread at most (enough for a
/// busy core to fall behind without stalling the others).
constexpr std::size_t kMinEntriesPerBlock = 2048;
constexpr std::size_t kBlocksPerThread = 16;

/// Axis-aligned bounding box of a triangle.
struct Box3 {
    Point3 lo, hi;
};

/// The grid cells (i, j, k) of a triangle's box corners.
struct CellBox {
    std::int32_t lo[3], hi[3];
};

/// Maps coordinates to grid cells (monotone in each coordinate).
struct Grid {
    Point3 origin;
    double inv_cell = 1.0;
    std::uint64_t nj = 1, nk = 1;  ///< cells spanned along y and z

    /// Cell index of coordinate x along an axis starting at o (clamped).
    std::int32_t cell(double x, double o) const {
        const double c = std::floor((x - o) * inv_cell);
        if (!(c >= 0.0)) return 0;
        return c >= static_cast<double>(kCellsPerAxis - 1) ? static_cast<std::int32_t>(kCellsPerAxis - 1)
                                                           : static_cast<std::int32_t>(c);
    }
    /// The cells of box b's corners.
    CellBox cells(const Box3& b) const {
        return {{cell(b.lo.x, origin.x), cell(b.lo.y, origin.y), cell(b.lo.z, origin.z)},
                {cell(b.hi.x, origin.x), cell(b.hi.y, origin.y), cell(b.hi.z, origin.z)}};
    }
    /// The dense key of cell (i, j, k).
    std::uint64_t key(std::uint64_t i, std::uint64_t j, std::uint64_t k) const {
        return (i * nj + j) * nk + k;
    }
};

/// Number of cells a box spans.
double cell_count(const CellBox& c) {
    return static_cast<double>(c.hi[0] - c.lo[0] + 1) * static_cast<double>(c.hi[1] - c.lo[1] + 1) *
           static_cast<double>(c.hi[2] - c.lo[2] + 1);
}

/// Keeps the kReportListed smallest pairs of a growing buffer.
void trim_pairs(std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
    std::sort(pairs.begin(), pairs.end());
    if (pairs.size() > kReportListed) pairs.resize(kReportListed);
}

/// One grid entry: a cell key and a triangle in it (sorted by key, then triangle).
struct Entry {
    std::uint64_t key;
    std::uint32_t tri;
};

/// Sorts v by key, stably (LSD radix on the low `bits` bits, which hold
/// every key), with up to `threads` threads: per-range histograms, one
/// prefix sum over (digit, range), per-range scatters.
void radix_sort(std::vector<Entry>& v, int bits, unsigned threads) {
    const std::size_t n = v.size();
    const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, n / kMinEntriesPerBlock + 1));
    std::vector<std::size_t> at(parts + 1);
    for (std::size_t p = 0; p <= parts; ++p) at[p] = n * p / parts;
    std::vector<Entry> tmp(n);
    std::vector<std::size_t> count(parts * kRadixBuckets);
    for (int shift = 0; shift < bits; shift += kRadixBits) {
        std::fill(count.begin(), count.end(), 0);
        auto digit = [shift](const Entry& e) { return static_cast<std::size_t>(e.key >> shift) & (kRadixBuckets - 1); };
        run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t lo, std::size_t hi) {
            for (std::size_t p = lo; p < hi; ++p)
                for (std::size_t x = at[p]; x < at[p + 1]; ++x) ++count[p * kRadixBuckets + digit(v[x])];
        });
        std::size_t sum = 0;  // offsets: digit-major, range-minor (stable)
        for (std::size_t d = 0; d < kRadixBuckets; ++d)
            for (std::size_t p = 0; p < parts; ++p) {
                const std::size_t c = count[p * kRadixBuckets + d];
                count[p * kRadixBuckets + d] = sum;
                sum += c;
            }
        run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t lo, std::size_t hi) {
            for (std::size_t p = lo; p < hi; ++p)
                for (std::size_t x = at[p]; x < at[p + 1]; ++x) tmp[count[p * kRadixBuckets + digit(v[x])]++] = v[x];
        });
        v.swap(tmp);
    }
}

/// Tests every overlapping pair of the cell runs in entries[lo, hi) (which
/// starts and ends at run boundaries), counting into rep.
void test_cells(const TriangleMesh& mesh, const Grid& grid, const std::vector<Box3>& boxes,
                const std::vector<CellBox>& cells, const std::vector<Entry>& entries,
                std::size_t lo, std::size_t hi, SelfIntersectionReport& rep) {
    for (std::size_t run = lo; run < hi;) {
        std::size_t end = run;
        while (end < hi && entries[end].key == entries[run].key) ++end;
        for (std::size_t x = run; x < end; ++x) {
            const std::uint32_t t = entries[x].tri;
            const Box3& bt = boxes[t];
            const CellBox& ct = cells[t];
            for (std::size_t y = x + 1; y < end; ++y) {
                const std::uint32_t u = entries[y].tri;
                const Box3& bu = boxes[u];
                if (bt.lo.x > bu.hi.x || bu.lo.x > bt.hi.x || bt.lo.y > bu.hi.y ||
                    bu.lo.y > bt.hi.y || bt.lo.z > bu.hi.z || bu.lo.z > bt.hi.z)
                    continue;
                // The cell of the lowest corner of the boxes' intersection.
                const CellBox& cu = cells[u];
                const std::uint64_t low = grid.key(static_cast<std::uint64_t>(std::max(ct.lo[0], cu.lo[0])),
                                                   static_cast<std::uint64_t>(std::max(ct.lo[1], cu.lo[1])),
                                                   static_cast<std::uint64_t>(std::max(ct.lo[2], cu.lo[2])));
                if (low != entries[run].key) continue;  // tested in another cell
                ++rep.candidate_pairs;
                Point3 pt[3], pu[3];
                for (int i = 0; i < 3; ++i) {
                    pt[i] = mesh.vertices[mesh.triangles[t][i]];
                    pu[i] = mesh.vertices[mesh.triangles[u][i]];
                }
                if (!detail::corners_intersect(pt, pu)) continue;
                ++rep.intersecting_pairs;
                rep.first_pairs.emplace_back(std::min(t, u), std::max(t, u));
                if (rep.first_pairs.size() >= kPairBuffer) trim_pairs(rep.first_pairs);
            }
        }
        run = end;
    }
}

}  // namespace

namespace detail {

SelfIntersectionReport find_self_intersections(const TriangleMesh& mesh, unsigned threads) {
    SelfIntersectionReport rep;
    rep.computed = true;
    const std::uint32_t nf = static_cast<std::uint32_t>(mesh.triangles.size());
    threads = std::max(1u, threads);

    // Boxes of the valid, non-degenerate triangles (the exact degeneracy
    // test is the costly part: in parallel, each range writing its own
    // slots); the extent sum stays sequential so the grid is the same for
    // any thread count.
    std::vector<Box3> boxes(nf);
    std::vector<std::uint8_t> usable(nf, 0);
    run_ranges(nf, threads, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t t = lo; t < hi; ++t) {
            bool ok = true;
            for (std::uint32_t v : mesh.triangles[t]) ok = ok && v < mesh.vertices.size();
            if (!ok || is_degenerate(mesh, static_cast<std::uint32_t>(t))) continue;
            Point3 p[3];
            for (int i = 0; i < 3; ++i) p[i] = mesh.vertices[mesh.triangles[t][i]];
            Box3& b = boxes[t];
            b.lo = {std::min({p[0].x, p[1].x, p[2].x}), std::min({p[0].y, p[1].y, p[2].y}),
                    std::min({p[0].z, p[1].z, p[2].z})};
            b.hi = {std::max({p[0].x, p[1].x, p[2].x}), std::max({p[0].y, p[1].y, p[2].y}),
                    std::max({p[0].z, p[1].z, p[2].z})};
            usable[t] = 1;
        }
    });
    std::vector<std::uint32_t> tris;  // valid, non-degenerate
    Box3 all{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
    double extent_sum = 0.0;
    for (std::uint32_t t = 0; t < nf; ++t) {
        if (!usable[t]) continue;
        const Box3& b = boxes[t];
        all.lo = {std::min(all.lo.x, b.lo.x), std::min(all.lo.y, b.lo.y), std::min(all.lo.z, b.lo.z)};
        all.hi = {std::max(all.hi.x, b.hi.x), std::max(all.hi.y, b.hi.y), std::max(all.hi.z, b.hi.z)};
        extent_sum += std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z});
        tris.push_back(t);
    }
    std::vector<std::uint8_t>().swap(usable);
    if (tris.size() < 2) return rep;

    Grid grid;
    grid.origin = all.lo;
    const double span = std::max({all.hi.x - all.lo.x, all.hi.y - all.lo.y, all.hi.z - all.lo.z});
    double cell = kCellPerMeanExtent * extent_sum / static_cast<double>(tris.size());
    cell = std::max(cell, span / static_cast<double>(kCellsPerAxis - 1));
    grid.inv_cell = cell > 0.0 && std::isfinite(1.0 / cell) ? 1.0 / cell : 1.0;
    for (;;) {  // ends: once every box spans at most 2 cells per axis, total <= 8 n
        double total = 0.0;
        for (std::uint32_t t : tris) total += cell_count(grid.cells(boxes[t]));
        if (total <= kMaxEntriesPerTriangle * static_cast<double>(tris.size())) break;
        grid.inv_cell *= 0.5;
    }
    std::vector<CellBox> cells(nf);
    run_ranges(tris.size(), threads, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t x = lo; x < hi; ++x) cells[tris[x]] = grid.cells(boxes[tris[x]]);
    });
    const CellBox top = grid.cells(all);
    const std::uint64_t ni = static_cast<std::uint64_t>(top.hi[0]) + 1;
    grid.nj = static_cast<std::uint64_t>(top.hi[1]) + 1;
    grid.nk = static_cast<std::uint64_t>(top.hi[2]) + 1;
    int key_bits = 0;
    while (key_bits < 64 && (ni * grid.nj * grid.nk - 1) >> key_bits) ++key_bits;

    // (cell, triangle) entries, filled by ranges of tris at offsets from a
    // prefix sum, in triangle order, then sorted stably by cell: the same
    // array for any thread count.
    std::vector<std::size_t> first(tris.size() + 1, 0);
    for (std::size_t i = 0; i < tris.size(); ++i)
        first[i + 1] = first[i] + static_cast<std::size_t>(cell_count(cells[tris[i]]));
    std::vector<Entry> entries(first.back());
    run_ranges(tris.size(), threads, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t x = lo; x < hi; ++x) {
            const std::uint32_t t = tris[x];
            const CellBox& c = cells[t];
            std::size_t w = first[x];
            for (std::uint64_t i = static_cast<std::uint64_t>(c.lo[0]); i <= static_cast<std::uint64_t>(c.hi[0]); ++i)
                for (std::uint64_t j = static_cast<std::uint64_t>(c.lo[1]); j <= static_cast<std::uint64_t>(c.hi[1]); ++j)
                    for (std::uint64_t k = static_cast<std::uint64_t>(c.lo[2]); k <= static_cast<std::uint64_t>(c.hi[2]); ++k)
                        entries[w++] = {grid.key(i, j, k), t};
        }
    });
    std::vector<std::size_t>().swap(first);
    std::vector<std::uint32_t>().swap(tris);
    radix_sort(entries, key_bits, threads);

    // Runs of one cell, split at run boundaries into blocks; each block
    // counts and keeps its own smallest pairs, merged in block order.
    const std::size_t blocks = threads == 1 ? 1
        : std::max<std::size_t>(1, std::min<std::size_t>(entries.size() / kMinEntriesPerBlock,
                                                          kBlocksPerThread * threads));
    std::vector<std::size_t> cut(blocks + 1, entries.size());
    cut[0] = 0;
    for (std::size_t b = 1; b < blocks; ++b) {
        std::size_t c = std::max(cut[b - 1], entries.size() * b / blocks);
        while (c > cut[b - 1] && c < entries.size() && entries[c].key == entries[c - 1].key) ++c;
        cut[b] = c;
    }
    std::vector<SelfIntersectionReport> part(blocks);
    parallel_for(blocks, threads, [&](std::size_t b) {
        test_cells(mesh, grid, boxes, cells, entries, cut[b], cut[b + 1], part[b]);
    });
    for (const SelfIntersectionReport& p : part) {
        rep.candidate_pairs += p.candidate_pairs;
        rep.intersecting_pairs += p.intersecting_pairs;
        rep.first_pairs.insert(rep.first_pairs.end(), p.first_pairs.begin(), p.first_pairs.end());
    }
    trim_pairs(rep.first_pairs);
    return rep;
}

}  // namespace detail

SelfIntersectionReport find_self_intersections(const TriangleMesh& mesh) {
    return detail::find_self_intersections(mesh, 1);
}

}  // namespace cmbg
