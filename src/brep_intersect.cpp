// brep_intersect.cpp — exact self-intersection test of a triangle mesh
// (brep.hpp, find_self_intersections).
//
// Candidates: a uniform grid. The cell edge is twice the mean bounding-box
// extent of the triangles, so a triangle covers a few cells and a cell holds
// a few triangles; (cell, triangle) entries are sorted by cell, and every
// pair in a cell whose boxes overlap is tested once: in the cell holding the
// lowest corner of the two boxes' intersection. Cell indices come from one
// monotone floating-point map, so closed boxes that overlap always share a
// cell; the grid only affects speed, never the answer.
//
// Bands: the cell layers along the axis with the most cells are cut into
// bands of about detail::kSelfIntersectionBandEntries entries, processed one
// after the other; a triangle takes part in every band its cells reach, with entries only for
// the band's layers, so a pair is still tested in exactly one cell. Only the
// band's boxes, cells and entries are held (the buffers are reused), plus
// one byte per triangle and the band lists (one index per triangle and band
// it reaches): memory follows the band, not the mesh, unless one layer
// holds most of the mesh.
//
// Keys number the band's cells (a * nb + b) * L + (k - k0) (a, b the other
// two axes, L layers from k0), so they need only log2 of the band's cell
// count bits; a band's entries are made in triangle order and sorted by a
// stable LSD radix sort on those bits, which gives (cell, triangle) order.
// The cell of the lowest corner of two boxes' intersection is the maximum of
// their low cells (the cell map is monotone): no floor() per pair.
//
// Threads (detail::find_self_intersections): the degeneracy tests and the
// sums that fix the grid run on fixed chunks of triangles combined in chunk
// order; in a band, the box and entry fill, the radix passes (per-range
// histograms and scatters to offsets from one prefix sum) and the pair tests
// run on disjoint index sets, each writing only its own slots; the cell runs
// are cut at run boundaries into blocks handed to whichever thread is free.
// The counts are sums and the listed pairs the smallest found, so the report
// is the same for any thread count and any band size.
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

/// Bits per axis of a cell index (3 * 21 = 63 bits of key at most).
constexpr int kCellBits = 21;
constexpr std::int64_t kCellsPerAxis = std::int64_t{1} << kCellBits;
/// Grid entries allowed per triangle on average: when a few huge triangles
/// would cover too many small cells, the cell is doubled until the total
/// fits (time stays O(n); crowded cells then cost time instead).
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
/// Triangles per chunk of the sums that fix the grid (fixed, so the sums
/// and the grid are the same for any thread count).
constexpr std::size_t kSumChunk = 8192;

/// Axis-aligned bounding box of a triangle, per axis (0 = x, 1 = y, 2 = z).
struct Box3 {
    double lo[3], hi[3];
};

/// The grid cells (per axis) of a box's corners.
struct CellBox {
    std::int32_t lo[3], hi[3];
};

/// The box of triangle t (whose indices are valid).
Box3 box_of(const TriangleMesh& mesh, std::uint32_t t) {
    const Point3& p = mesh.vertices[mesh.triangles[t][0]];
    const Point3& q = mesh.vertices[mesh.triangles[t][1]];
    const Point3& r = mesh.vertices[mesh.triangles[t][2]];
    return {{std::min({p.x, q.x, r.x}), std::min({p.y, q.y, r.y}), std::min({p.z, q.z, r.z})},
            {std::max({p.x, q.x, r.x}), std::max({p.y, q.y, r.y}), std::max({p.z, q.z, r.z})}};
}

/// Maps coordinates to grid cells (monotone in each coordinate).
struct Grid {
    double origin[3] = {0.0, 0.0, 0.0};
    double inv_cell = 1.0;
    std::int64_t n[3] = {1, 1, 1};  ///< cells spanned per axis
    int band = 2, a = 0, b = 1;     ///< the banded axis and the other two

    /// Cell index of coordinate x along axis `axis` (clamped).
    std::int32_t cell(double x, int axis) const {
        const double c = std::floor((x - origin[axis]) * inv_cell);
        if (!(c >= 0.0)) return 0;
        return c >= static_cast<double>(kCellsPerAxis - 1) ? static_cast<std::int32_t>(kCellsPerAxis - 1)
                                                           : static_cast<std::int32_t>(c);
    }
    /// The cells of box x's corners.
    CellBox cells(const Box3& x) const {
        return {{cell(x.lo[0], 0), cell(x.lo[1], 1), cell(x.lo[2], 2)},
                {cell(x.hi[0], 0), cell(x.hi[1], 1), cell(x.hi[2], 2)}};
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

/// Adds part's counts and pairs to rep (keeping rep's buffer bounded).
void merge_report(SelfIntersectionReport& rep, const SelfIntersectionReport& part) {
    rep.candidate_pairs += part.candidate_pairs;
    rep.intersecting_pairs += part.intersecting_pairs;
    rep.first_pairs.insert(rep.first_pairs.end(), part.first_pairs.begin(), part.first_pairs.end());
    if (rep.first_pairs.size() >= kPairBuffer) trim_pairs(rep.first_pairs);
}

/// One grid entry: a band cell key and a band triangle (local index) in it.
struct Entry {
    std::uint64_t key;
    std::uint32_t tri;
};

/// Sorts v by key, stably (LSD radix on the low `bits` bits, which hold
/// every key), with up to `threads` threads: per-range histograms, one
/// prefix sum over (digit, range), per-range scatters. tmp is scratch.
void radix_sort(std::vector<Entry>& v, std::vector<Entry>& tmp, int bits, unsigned threads) {
    const std::size_t n = v.size();
    const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, n / kMinEntriesPerBlock + 1));
    std::vector<std::size_t> at(parts + 1);
    for (std::size_t p = 0; p <= parts; ++p) at[p] = n * p / parts;
    tmp.resize(n);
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

/// One band: cell layers [k0, k1) of the banded axis, and its triangles
/// (ascending mesh indices) tris[0, nt).
struct Band {
    std::int32_t k0 = 0, k1 = 0;
    const std::uint32_t* tris = nullptr;
    std::size_t nt = 0;

    /// The key of cell (c[0], c[1], c[2]), whose layer c[grid.band] is in [k0, k1).
    std::uint64_t key(const Grid& g, std::int64_t ca, std::int64_t cb, std::int64_t ck) const {
        return static_cast<std::uint64_t>((ca * g.n[g.b] + cb) * (k1 - k0) + (ck - k0));
    }
};

/// A band's buffers, reused from band to band (their size follows the largest band).
struct BandBuffers {
    std::vector<Box3> boxes;
    std::vector<CellBox> cells;
    std::vector<std::size_t> first;
    std::vector<Entry> entries, tmp;

    /// Bytes held.
    std::size_t bytes() const {
        return boxes.capacity() * sizeof(Box3) + cells.capacity() * sizeof(CellBox) +
               first.capacity() * sizeof(std::size_t) + (entries.capacity() + tmp.capacity()) * sizeof(Entry);
    }
};

/// Tests every overlapping pair of the cell runs in buf.entries[lo, hi)
/// (which starts and ends at run boundaries) whose lowest common cell is
/// the run's, counting into rep.
void test_cells(const TriangleMesh& mesh, const Grid& grid, const Band& band, const BandBuffers& buf,
                std::size_t lo, std::size_t hi, SelfIntersectionReport& rep) {
    const std::vector<Entry>& entries = buf.entries;
    const int ax = grid.a, bx = grid.b, kx = grid.band;
    for (std::size_t run = lo; run < hi;) {
        std::size_t end = run;
        while (end < hi && entries[end].key == entries[run].key) ++end;
        for (std::size_t x = run; x < end; ++x) {
            const std::uint32_t lt = entries[x].tri;
            const Box3& bt = buf.boxes[lt];
            const CellBox& ct = buf.cells[lt];
            for (std::size_t y = x + 1; y < end; ++y) {
                const std::uint32_t lu = entries[y].tri;
                const Box3& bu = buf.boxes[lu];
                if (bt.lo[0] > bu.hi[0] || bu.lo[0] > bt.hi[0] || bt.lo[1] > bu.hi[1] ||
                    bu.lo[1] > bt.hi[1] || bt.lo[2] > bu.hi[2] || bu.lo[2] > bt.hi[2])
                    continue;
                // The cell of the lowest corner of the boxes' intersection:
                // tested here only if it is this run's cell.
                const CellBox& cu = buf.cells[lu];
                const std::int32_t low_k = std::max(ct.lo[kx], cu.lo[kx]);
                if (low_k < band.k0) continue;  // in an earlier band
                if (band.key(grid, std::max(ct.lo[ax], cu.lo[ax]), std::max(ct.lo[bx], cu.lo[bx]), low_k) !=
                    entries[run].key)
                    continue;
                ++rep.candidate_pairs;
                const std::uint32_t t = band.tris[lt], u = band.tris[lu];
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

/// Tests the pairs whose lowest common cell lies in `band`, counting into
/// rep, on up to `threads` threads (buf: the band's buffers, reused).
void test_band(const TriangleMesh& mesh, const Grid& grid, const Band& band, unsigned threads,
               BandBuffers& buf, SelfIntersectionReport& rep, detail::SelfIntersectionStats& stats) {
    const unsigned fill_threads = band.nt >= kMinEntriesPerBlock ? threads : 1;
    buf.boxes.resize(band.nt);
    buf.cells.resize(band.nt);
    run_ranges(band.nt, fill_threads, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t x = lo; x < hi; ++x) {
            buf.boxes[x] = box_of(mesh, band.tris[x]);
            buf.cells[x] = grid.cells(buf.boxes[x]);
        }
    });
    const int ax = grid.a, bx = grid.b, kx = grid.band;
    // (cell, triangle) entries of the band's layers, filled by ranges of
    // triangles at offsets from a prefix sum, in triangle order, then sorted
    // stably by cell: the same array for any thread count.
    buf.first.assign(band.nt + 1, 0);
    for (std::size_t x = 0; x < band.nt; ++x) {
        const CellBox& c = buf.cells[x];
        const std::int32_t k_lo = std::max(c.lo[kx], band.k0), k_hi = std::min(c.hi[kx], band.k1 - 1);
        buf.first[x + 1] = buf.first[x] + static_cast<std::size_t>(c.hi[ax] - c.lo[ax] + 1) *
                                              static_cast<std::size_t>(c.hi[bx] - c.lo[bx] + 1) *
                                              static_cast<std::size_t>(k_hi - k_lo + 1);
    }
    buf.entries.resize(buf.first.back());
    run_ranges(band.nt, fill_threads, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t x = lo; x < hi; ++x) {
            const CellBox& c = buf.cells[x];
            const std::int32_t k_lo = std::max(c.lo[kx], band.k0), k_hi = std::min(c.hi[kx], band.k1 - 1);
            std::size_t w = buf.first[x];
            for (std::int64_t i = c.lo[ax]; i <= c.hi[ax]; ++i)
                for (std::int64_t j = c.lo[bx]; j <= c.hi[bx]; ++j)
                    for (std::int64_t k = k_lo; k <= k_hi; ++k)
                        buf.entries[w++] = {band.key(grid, i, j, k), static_cast<std::uint32_t>(x)};
        }
    });
    const std::size_t ne = buf.entries.size();
    const std::uint64_t cells = static_cast<std::uint64_t>(grid.n[ax]) * static_cast<std::uint64_t>(grid.n[bx]) *
                                static_cast<std::uint64_t>(band.k1 - band.k0);
    int key_bits = 0;
    while (key_bits < 64 && (cells - 1) >> key_bits) ++key_bits;
    radix_sort(buf.entries, buf.tmp, key_bits, threads);
    stats.entries += ne;
    stats.peak_entries = std::max(stats.peak_entries, ne);

    // Runs of one cell, split at run boundaries into blocks; each block
    // counts and keeps its own smallest pairs, merged in block order.
    const std::size_t blocks = threads == 1 ? 1
        : std::max<std::size_t>(1, std::min<std::size_t>(ne / kMinEntriesPerBlock, kBlocksPerThread * threads));
    std::vector<std::size_t> cut(blocks + 1, ne);
    cut[0] = 0;
    for (std::size_t k = 1; k < blocks; ++k) {
        std::size_t c = std::max(cut[k - 1], ne * k / blocks);
        while (c > cut[k - 1] && c < ne && buf.entries[c].key == buf.entries[c - 1].key) ++c;
        cut[k] = c;
    }
    std::vector<SelfIntersectionReport> part(blocks);
    parallel_for(blocks, threads, [&](std::size_t k) {
        test_cells(mesh, grid, band, buf, cut[k], cut[k + 1], part[k]);
    });
    for (const SelfIntersectionReport& p : part) merge_report(rep, p);
}

/// A chunk's share of the sums that fix the grid.
struct ChunkSums {
    Box3 all{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
    double extent_sum = 0.0;
    std::size_t usable = 0;
};

}  // namespace

namespace detail {

SelfIntersectionReport find_self_intersections(const TriangleMesh& mesh, unsigned threads,
                                               std::size_t band_entries, SelfIntersectionStats* stats_out) {
    SelfIntersectionReport rep;
    rep.computed = true;
    SelfIntersectionStats stats;
    const std::uint32_t nf = static_cast<std::uint32_t>(mesh.triangles.size());
    threads = std::max(1u, threads);
    band_entries = std::max<std::size_t>(1, band_entries);

    // The valid, non-degenerate triangles (the exact degeneracy test is the
    // costly part) and their bounding box and extent sum, by fixed chunks
    // summed in chunk order: the same grid for any thread count.
    std::vector<std::uint8_t> usable(nf, 0);
    const std::size_t chunks = (std::size_t{nf} + kSumChunk - 1) / kSumChunk;
    std::vector<ChunkSums> sums(chunks);
    parallel_for(chunks, threads, [&](std::size_t c) {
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
    if (total.usable < 2) {
        if (stats_out) *stats_out = stats;
        return rep;
    }

    Grid grid;
    for (int i = 0; i < 3; ++i) grid.origin[i] = total.all.lo[i];
    const Box3& all = total.all;
    const double span = std::max({all.hi[0] - all.lo[0], all.hi[1] - all.lo[1], all.hi[2] - all.lo[2]});
    double cell = kCellPerMeanExtent * total.extent_sum / static_cast<double>(total.usable);
    cell = std::max(cell, span / static_cast<double>(kCellsPerAxis - 1));
    grid.inv_cell = cell > 0.0 && std::isfinite(1.0 / cell) ? 1.0 / cell : 1.0;
    std::vector<double> counts(chunks);
    for (;;) {  // ends: once every box spans at most 2 cells per axis, total <= 8 n
        parallel_for(chunks, threads, [&](std::size_t c) {
            double s = 0.0;
            for (std::size_t t = c * kSumChunk; t < std::min<std::size_t>(nf, (c + 1) * kSumChunk); ++t)
                if (usable[t]) s += cell_count(grid.cells(box_of(mesh, static_cast<std::uint32_t>(t))));
            counts[c] = s;
        });
        double entries = 0.0;
        for (double s : counts) entries += s;
        if (entries <= kMaxEntriesPerTriangle * static_cast<double>(total.usable)) break;
        grid.inv_cell *= 0.5;
    }
    const CellBox top = grid.cells(all);
    for (int i = 0; i < 3; ++i) grid.n[i] = std::int64_t{top.hi[i]} + 1;
    grid.band = 2;  // the axis with the most cells (z on ties)
    for (int i = 1; i >= 0; --i)
        if (grid.n[i] > grid.n[grid.band]) grid.band = i;
    grid.a = grid.band == 0 ? 1 : 0;
    grid.b = grid.band == 2 ? 1 : 2;
    const int kx = grid.band;
    const std::size_t layers = static_cast<std::size_t>(grid.n[kx]);

    // Entries per layer (a difference array), and triangles starting and
    // ending per layer; bands are runs of layers of at most band_entries
    // entries (or one layer), each with the triangles its layers reach.
    std::vector<std::uint64_t> layer_entries(layers + 1, 0);
    std::vector<std::uint32_t> starts(layers + 1, 0), ends(layers + 1, 0);
    for (std::uint32_t t = 0; t < nf; ++t) {
        if (!usable[t]) continue;
        const CellBox c = grid.cells(box_of(mesh, t));
        const std::uint64_t per_layer = static_cast<std::uint64_t>(c.hi[grid.a] - c.lo[grid.a] + 1) *
                                        static_cast<std::uint64_t>(c.hi[grid.b] - c.lo[grid.b] + 1);
        layer_entries[static_cast<std::size_t>(c.lo[kx])] += per_layer;
        layer_entries[static_cast<std::size_t>(c.hi[kx]) + 1] -= per_layer;  // mod 2^64, undone by the sum
        ++starts[static_cast<std::size_t>(c.lo[kx])];
        ++ends[static_cast<std::size_t>(c.hi[kx])];
    }
    stats.peak_bytes = std::max(stats.peak_bytes, fixed_bytes + layer_entries.capacity() * sizeof(std::uint64_t) +
                                                      (starts.capacity() + ends.capacity()) * sizeof(std::uint32_t));
    std::vector<std::int32_t> band_k0{0};  // first layer of each band, then `layers`
    std::uint64_t in_layer = 0, in_band = 0;
    for (std::size_t k = 0; k < layers; ++k) {
        in_layer += layer_entries[k];
        if (in_band > 0 && in_band + in_layer > band_entries) {
            band_k0.push_back(static_cast<std::int32_t>(k));
            in_band = 0;
        }
        in_band += in_layer;
    }
    band_k0.push_back(static_cast<std::int32_t>(layers));
    std::vector<std::uint64_t>().swap(layer_entries);
    const std::size_t nb = band_k0.size() - 1;
    // Triangles reaching layers [k0, k1): started before k1, not ended before k0.
    std::vector<std::size_t> band_first(nb + 1, 0);
    {
        std::size_t started = 0, ended = 0, k = 0;
        for (std::size_t band = 0; band < nb; ++band) {
            for (; k < static_cast<std::size_t>(band_k0[band]); ++k) ended += ends[k];
            std::size_t started_before_end = started;
            for (std::size_t j = static_cast<std::size_t>(band_k0[band]); j < static_cast<std::size_t>(band_k0[band + 1]); ++j)
                started_before_end += starts[j];
            band_first[band + 1] = band_first[band] + (started_before_end - ended);
            started = started_before_end;
        }
    }
    std::vector<std::uint32_t>().swap(starts);
    std::vector<std::uint32_t>().swap(ends);
    std::vector<std::uint32_t> band_tris(band_first.back());
    {
        std::vector<std::size_t> at(band_first.begin(), band_first.end() - 1);
        for (std::uint32_t t = 0; t < nf; ++t) {
            if (!usable[t]) continue;
            const Box3 b = box_of(mesh, t);
            const std::int32_t lo = grid.cell(b.lo[kx], kx), hi = grid.cell(b.hi[kx], kx);
            std::size_t band = static_cast<std::size_t>(
                std::upper_bound(band_k0.begin(), band_k0.end() - 1, lo) - band_k0.begin() - 1);
            for (; band < nb && band_k0[band] <= hi; ++band) band_tris[at[band]++] = t;
        }
    }
    std::vector<std::uint8_t>().swap(usable);
    const std::size_t list_bytes = sums.capacity() * sizeof(ChunkSums) + band_tris.capacity() * sizeof(std::uint32_t) +
                                   band_first.capacity() * sizeof(std::size_t) + band_k0.capacity() * sizeof(std::int32_t);

    stats.list_bytes = list_bytes;
    BandBuffers buf;
    for (std::size_t b = 0; b < nb; ++b) {
        Band band;
        band.k0 = band_k0[b];
        band.k1 = band_k0[b + 1];
        band.tris = band_tris.data() + band_first[b];
        band.nt = band_first[b + 1] - band_first[b];
        if (band.nt < 2) continue;
        test_band(mesh, grid, band, threads, buf, rep, stats);
        stats.peak_bytes = std::max(stats.peak_bytes, list_bytes + buf.bytes());
    }
    stats.bands = nb;
    stats.band_axis = kx;
    trim_pairs(rep.first_pairs);
    if (stats_out) *stats_out = stats;
    return rep;
}

SelfIntersectionReport find_self_intersections(const TriangleMesh& mesh, unsigned threads) {
    return find_self_intersections(mesh, threads, kSelfIntersectionBandEntries, nullptr);
}

}  // namespace detail

SelfIntersectionReport find_self_intersections(const TriangleMesh& mesh) {
    return detail::find_self_intersections(mesh, 1);
}

}  // namespace cmbg
