// brep_intersect.cpp — exact self-intersection test of a triangle mesh
// (brep.hpp, find_self_intersections).
//
// Candidates: a uniform grid cut into bands of cell layers
// (brep_intersect_plan.cpp). Per band, (cell, triangle) entries are sorted
// by cell, and every pair in a cell whose boxes overlap is tested once: in
// the cell holding the lowest corner of the two boxes' intersection. A
// triangle takes part in every band its cells reach, with entries only for
// the band's layers, so a pair is still tested in exactly one cell. Only
// the band's boxes, cells and entries are held (the buffers are reserved
// once for the largest band, per thread when threads take whole bands),
// plus the band lists: memory follows the band,
// not the mesh, unless one layer holds most of it.
//
// Keys number the band's cells (a * nb + b) * L + (k - k0) (a, b the other
// two axes, L layers from k0), so they need only log2 of the band's cell
// count bits; with the band's triangle index below them they make one
// 64-bit word (or, on huge sparse grids where they do not fit, a key and an
// index side by side). A band's entries are made in triangle order and
// sorted by a stable LSD radix sort on the key bits, which gives (cell,
// triangle) order. The cell of the lowest corner of two boxes' intersection
// is the maximum of their low cells (the cell map is monotone): no cell
// computation per pair.
//
// Threads (detail::find_self_intersections): with at least kBandsPerThread
// bands per thread (about 5 * 10^5 triangles and up at 2 threads: syn1's
// mesh has 34 bands, syn0's and the femur's 2-3), each thread takes the
// next untested band whole, with its own buffers (at 2 threads syn1's
// buffers peak at 43 MB instead of 26 MB), and writes the band's own
// report; nothing waits until the last band. Fewer bands are
// tested one after another on all threads: in a band, the box and entry
// fill, the radix passes (per-range histograms and scatters to offsets from
// one prefix sum) and the pair tests run on disjoint index sets, each
// writing only its own slots; the cell runs are cut at run boundaries into
// blocks handed to whichever thread is free. The counts are sums and the
// listed pairs the smallest found, so the report is the same for any thread
// count and any band size.
//
// Cost: O(n) for the plan and the entries (kMaxEntriesPerTriangle of
// brep_intersect_plan.cpp per triangle on average), a radix sort per band,
// and per cell the pairs of its entries: O(n + pairs in shared cells),
// which on meshes whose triangles are of similar size is O(n) (a few
// triangles per cell).
//
// Pair test: brep_intersect_pair.cpp (exact, orient3d / orient2d), on
// triangles prepared once per band (selfx::PairTriangle: corners, rounded
// plane minors for a filtered orient3d against each triangle's plane, x keys
// for the shared-corner test).
#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>

#include "brep_intersect_grid.hpp"
#include "brep_internal.hpp"
#include "parallel.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/predicates.hpp"

namespace cmbg {
namespace {

using detail::parallel_for;
using detail::run_ranges;
using namespace detail::selfx;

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
/// Bands per thread at least for the threads to take whole bands (fewer
/// would leave a thread idle for much of the last band).
constexpr std::size_t kBandsPerThread = 4;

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

/// One wide grid entry: a band cell key and a band triangle (local index) in it.
struct WideEntry {
    std::uint64_t key;
    std::uint32_t tri;
};

/// Entries packed in one word: the key above `shift` bits of local
/// triangle index (when both fit 64 bits, as they do unless the band spans
/// a huge sparse grid), so the word order is (cell, triangle) order.
struct Packed {
    using Entry = std::uint64_t;
    int shift = 0;
    std::uint64_t mask = 0;  ///< (1 << shift) - 1

    explicit Packed(int tri_bits) : shift(tri_bits), mask((std::uint64_t{1} << tri_bits) - 1) {}
    Entry make(std::uint64_t key, std::uint32_t tri) const { return key << shift | tri; }
    std::uint64_t key(Entry e) const { return e >> shift; }
    std::uint32_t tri(Entry e) const { return static_cast<std::uint32_t>(e & mask); }
};

/// Wide entries: the key and the local triangle index side by side.
struct Wide {
    using Entry = WideEntry;
    Entry make(std::uint64_t key, std::uint32_t tri) const { return {key, tri}; }
    std::uint64_t key(const Entry& e) const { return e.key; }
    std::uint32_t tri(const Entry& e) const { return e.tri; }
};

/// Sorts v by key (codec.key), stably (LSD radix on the low `bits` bits of
/// the key, which hold every key), with up to `threads` threads: per-range
/// histograms, one prefix sum over (digit, range), per-range scatters. tmp
/// is scratch of v's size.
template <class Codec>
void radix_sort(const Codec& codec, std::vector<typename Codec::Entry>& v,
                std::vector<typename Codec::Entry>& tmp, int bits, unsigned threads) {
    const std::size_t n = v.size();
    const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, n / kMinEntriesPerBlock + 1));
    std::vector<std::size_t> at(parts + 1);
    for (std::size_t p = 0; p <= parts; ++p) at[p] = n * p / parts;
    tmp.resize(n);
    std::vector<std::size_t> count(parts * kRadixBuckets);
    for (int shift = 0; shift < bits; shift += kRadixBits) {
        std::fill(count.begin(), count.end(), 0);
        auto digit = [&codec, shift](const typename Codec::Entry& e) {
            return static_cast<std::size_t>(codec.key(e) >> shift) & (kRadixBuckets - 1);
        };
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
/// (ascending mesh indices) tris[0, nt) with ne grid entries in the band.
struct Band {
    std::int32_t k0 = 0, k1 = 0;
    const std::uint32_t* tris = nullptr;
    std::size_t nt = 0, ne = 0;

    /// The key of cell (ca, cb, ck) (axes grid.a, grid.b, grid.band), ck in [k0, k1).
    std::uint64_t key(const Grid& g, std::int64_t ca, std::int64_t cb, std::int64_t ck) const {
        return static_cast<std::uint64_t>((ca * g.n[g.b] + cb) * (k1 - k0) + (ck - k0));
    }
    /// Bits of the largest key.
    int key_bits(const Grid& g) const {
        return bits_for(static_cast<std::uint64_t>(g.n[g.a]) * static_cast<std::uint64_t>(g.n[g.b]) *
                        static_cast<std::uint64_t>(k1 - k0));
    }
    /// The band's entries of a triangle with cells c.
    std::size_t entries_of(const Grid& g, const CellBox& c) const {
        const std::int32_t k_lo = std::max(c.lo[g.band], k0), k_hi = std::min(c.hi[g.band], k1 - 1);
        return static_cast<std::size_t>(c.hi[g.a] - c.lo[g.a] + 1) * static_cast<std::size_t>(c.hi[g.b] - c.lo[g.b] + 1) *
               static_cast<std::size_t>(k_hi - k_lo + 1);
    }
};

/// A band's buffers, reserved once for the largest band and reused.
template <class Codec>
struct BandBuffers {
    std::vector<Box3> boxes;
    std::vector<CellBox> cells;
    std::vector<PairTriangle> tris;  ///< the pair test's view of each band triangle
    std::vector<typename Codec::Entry> entries, tmp;

    /// Room for nt triangles and ne entries.
    void reserve(std::size_t nt, std::size_t ne) {
        boxes.reserve(nt);
        cells.reserve(nt);
        tris.reserve(nt);
        entries.reserve(ne);
        tmp.reserve(ne);
    }
    /// Bytes held.
    std::size_t bytes() const {
        return boxes.capacity() * sizeof(Box3) + cells.capacity() * sizeof(CellBox) +
               tris.capacity() * sizeof(PairTriangle) +
               (entries.capacity() + tmp.capacity()) * sizeof(typename Codec::Entry);
    }
};

/// Tests every overlapping pair of the cell runs in buf.entries[lo, hi)
/// (which starts and ends at run boundaries) whose lowest common cell is
/// the run's, counting into rep.
template <class Codec>
void test_cells(const Grid& grid, const Band& band, const Codec& codec, const BandBuffers<Codec>& buf, std::size_t lo, std::size_t hi, SelfIntersectionReport& rep) {
    const auto& entries = buf.entries;
    const int ax = grid.a, bx = grid.b, kx = grid.band;
    const std::uint64_t layers = static_cast<std::uint64_t>(band.k1 - band.k0);
    const std::uint64_t nb = static_cast<std::uint64_t>(grid.n[bx]);
    for (std::size_t run = lo; run < hi;) {
        const std::uint64_t key = codec.key(entries[run]);
        std::size_t end = run + 1;
        while (end < hi && codec.key(entries[end]) == key) ++end;
        if (end - run < 2) {
            run = end;
            continue;
        }
        // The run's cell (band.key inverted).
        const std::int32_t rk = band.k0 + static_cast<std::int32_t>(key % layers);
        const std::int32_t rb = static_cast<std::int32_t>(key / layers % nb);
        const std::int32_t ra = static_cast<std::int32_t>(key / layers / nb);
        for (std::size_t x = run; x < end; ++x) {
            const std::uint32_t lt = codec.tri(entries[x]);
            const Box3& bt = buf.boxes[lt];
            const CellBox& ct = buf.cells[lt];
            const std::uint32_t t = band.tris[lt];
            const PairTriangle& pt = buf.tris[lt];
            for (std::size_t y = x + 1; y < end; ++y) {
                const std::uint32_t lu = codec.tri(entries[y]);
                const Box3& bu = buf.boxes[lu];
                if (bt.lo[0] > bu.hi[0] || bu.lo[0] > bt.hi[0] || bt.lo[1] > bu.hi[1] ||
                    bu.lo[1] > bt.hi[1] || bt.lo[2] > bu.hi[2] || bu.lo[2] > bt.hi[2])
                    continue;
                // The cell of the lowest corner of the boxes' intersection:
                // tested here only if it is this run's cell.
                // Both contain the run's cell, so their low cells are at most it.
                const CellBox& cu = buf.cells[lu];
                if (std::max(ct.lo[kx], cu.lo[kx]) != rk || std::max(ct.lo[ax], cu.lo[ax]) != ra ||
                    std::max(ct.lo[bx], cu.lo[bx]) != rb)
                    continue;
                ++rep.candidate_pairs;
                if (!pair_intersect(pt, buf.tris[lu])) continue;
                const std::uint32_t u = band.tris[lu];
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
template <class Codec>
void test_band(const TriangleMesh& mesh, const Grid& grid, const Band& band, const Codec& codec,
               unsigned threads, BandBuffers<Codec>& buf, SelfIntersectionReport& rep) {
    // Boxes and cells, then (cell, triangle) entries of the band's
    // layers, filled by fixed ranges of triangles at offsets from the
    // ranges' counts, in triangle order, then sorted stably by cell: the
    // same array for any thread count.
    const std::size_t parts = band.ne >= kMinEntriesPerBlock ? std::min<std::size_t>(threads, band.nt) : 1;
    buf.boxes.resize(band.nt);
    buf.cells.resize(band.nt);
    buf.tris.resize(band.nt);
    buf.entries.resize(band.ne);
    std::vector<std::size_t> at(parts + 1, 0);
    run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t plo, std::size_t phi) {
        for (std::size_t p = plo; p < phi; ++p) {
            std::size_t count = 0;
            for (std::size_t x = band.nt * p / parts; x < band.nt * (p + 1) / parts; ++x) {
                const auto& tri = mesh.triangles[band.tris[x]];
                buf.boxes[x] = box_of(mesh, band.tris[x]);
                buf.cells[x] = grid.cells(buf.boxes[x]);
                prepare_pair_triangle(mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]], buf.tris[x]);
                count += band.entries_of(grid, buf.cells[x]);
            }
            at[p + 1] = count;
        }
    });
    for (std::size_t p = 0; p < parts; ++p) at[p + 1] += at[p];
    assert(at[parts] == band.ne);
    const int ax = grid.a, bx = grid.b, kx = grid.band;
    run_ranges(parts, static_cast<unsigned>(parts), [&](std::size_t plo, std::size_t phi) {
        for (std::size_t p = plo; p < phi; ++p) {
            std::size_t w = at[p];
            for (std::size_t x = band.nt * p / parts; x < band.nt * (p + 1) / parts; ++x) {
                const CellBox& c = buf.cells[x];
                const std::int32_t k_lo = std::max(c.lo[kx], band.k0), k_hi = std::min(c.hi[kx], band.k1 - 1);
                for (std::int64_t i = c.lo[ax]; i <= c.hi[ax]; ++i)
                    for (std::int64_t j = c.lo[bx]; j <= c.hi[bx]; ++j)
                        for (std::int64_t k = k_lo; k <= k_hi; ++k)
                            buf.entries[w++] = codec.make(band.key(grid, i, j, k), static_cast<std::uint32_t>(x));
            }
        }
    });
    radix_sort(codec, buf.entries, buf.tmp, band.key_bits(grid), threads);

    // Runs of one cell, split at run boundaries into blocks; each block
    // counts and keeps its own smallest pairs, merged in block order.
    const std::size_t ne = band.ne;
    const std::size_t blocks = threads == 1 ? 1
        : std::max<std::size_t>(1, std::min<std::size_t>(ne / kMinEntriesPerBlock, kBlocksPerThread * threads));
    std::vector<std::size_t> cut(blocks + 1, ne);
    cut[0] = 0;
    for (std::size_t k = 1; k < blocks; ++k) {
        std::size_t c = std::max(cut[k - 1], ne * k / blocks);
        while (c > cut[k - 1] && c < ne && codec.key(buf.entries[c]) == codec.key(buf.entries[c - 1])) ++c;
        cut[k] = c;
    }
    std::vector<SelfIntersectionReport> part(blocks);
    parallel_for(blocks, threads, [&](std::size_t k) {
        test_cells(grid, band, codec, buf, cut[k], cut[k + 1], part[k]);
    });
    for (const SelfIntersectionReport& p : part) merge_report(rep, p);
}

/// Tests every band with entries of kind Codec, counting into rep; returns
/// the bytes of the band buffers. With kBandsPerThread bands per thread or
/// more, each thread takes whole bands (the next untested one when it is
/// free) with its own buffers and one thread per band: no waits inside a
/// band, which with two threads beside the topology check (three threads
/// on two cores) would each wait for a thread the scheduler put aside.
/// Fewer bands are tested one after another on all threads. Each band
/// counts into its own report, merged in band order: the same report
/// either way.
template <class Codec>
std::size_t test_bands(const TriangleMesh& mesh, const Grid& grid, const std::vector<Band>& bands,
                       const Codec& codec, unsigned threads, SelfIntersectionReport& rep) {
    std::size_t nt = 0, ne = 0;
    for (const Band& band : bands) {
        nt = std::max(nt, band.nt);
        ne = std::max(ne, band.ne);
    }
    const std::size_t nb = bands.size();
    const bool whole = threads > 1 && nb >= kBandsPerThread * threads;
    const std::size_t workers = whole ? threads : 1;
    std::vector<BandBuffers<Codec>> buf(workers);
    std::vector<SelfIntersectionReport> part(whole ? nb : 0);
    std::atomic<std::size_t> next{0};
    run_ranges(workers, static_cast<unsigned>(workers), [&](std::size_t lo, std::size_t hi) {
        for (std::size_t w = lo; w < hi; ++w) {  // one worker per range, its buffers filled in its thread
            buf[w].reserve(nt, ne);
            for (std::size_t b; (b = next.fetch_add(1)) < nb;) {
                if (bands[b].nt < 2) continue;
                test_band(mesh, grid, bands[b], codec, whole ? 1 : threads, buf[w], whole ? part[b] : rep);
                if (whole) trim_pairs(part[b].first_pairs);
            }
        }
    });
    for (const SelfIntersectionReport& p : part) merge_report(rep, p);
    std::size_t bytes = 0;
    for (const BandBuffers<Codec>& b : buf) bytes += b.bytes();
    return bytes;
}

}  // namespace

namespace detail {

SelfIntersectionReport find_self_intersections(const TriangleMesh& mesh, unsigned threads,
                                               std::size_t band_entries, SelfIntersectionStats* stats_out) {
    SelfIntersectionReport rep;
    rep.computed = true;
    SelfIntersectionStats stats;
    threads = std::max(1u, threads);
    band_entries = std::max<std::size_t>(1, band_entries);

    const GridPlan gp = plan_grid(mesh, threads, band_entries, stats);
    if (!gp.testable) {
        if (stats_out) *stats_out = stats;
        return rep;
    }
    const Grid& grid = gp.grid;
    const BandPlan& plan = gp.plan;
    const std::size_t nb = plan.ne.size();
    std::vector<Band> bands(nb);
    int key_bits = 0, tri_bits = 0;
    for (std::size_t b = 0; b < nb; ++b) {
        Band& band = bands[b];
        band.k0 = plan.k0[b];
        band.k1 = plan.k0[b + 1];
        band.tris = plan.tris.data() + plan.first[b];
        band.nt = plan.first[b + 1] - plan.first[b];
        band.ne = static_cast<std::size_t>(plan.ne[b]);
        key_bits = std::max(key_bits, band.key_bits(grid));
        tri_bits = std::max(tri_bits, bits_for(band.nt));
        stats.entries += band.ne;
        stats.peak_entries = std::max(stats.peak_entries, band.ne);
    }
    std::size_t buffer_bytes;
    if (key_bits + tri_bits <= 64) {
        buffer_bytes = test_bands(mesh, grid, bands, Packed(tri_bits), threads, rep);
    } else {
        buffer_bytes = test_bands(mesh, grid, bands, Wide{}, threads, rep);
        stats.wide_entries = true;
    }
    stats.peak_bytes = std::max(stats.peak_bytes, stats.list_bytes + buffer_bytes + bands.capacity() * sizeof(Band));
    stats.bands = nb;
    stats.band_axis = grid.band;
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
