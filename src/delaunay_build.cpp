// delaunay_build.cpp — Delaunay triangulation of a point set: insertion
// order (BRIO rounds, each along a Hilbert curve), then the incremental
// kernel (delaunay_kernel.cpp); the all-collinear case; point location and
// edge lookup on the finished triangulation.
//
// Cost (syn0, callgrind, session 7): insertion_order for the 1 203 subset
// triangulations (109 000 points) 33.7 -> 23.0 M, about 210 instructions a
// point: the Hilbert table indexed by the coordinates' nibbles (the bit
// interleaving and the table loop were two thirds), and keys for small
// sets computed as 16-bit prefixes first, the rest only where two points
// share one (rare below 4096 points).
#include <algorithm>
#include <cmath>

#include "delaunay_kernel.hpp"

namespace cmbg {
namespace detail {
namespace {

/// Bits per axis of the Hilbert grid: 2 x 24 bits = a 48-bit key. Cells of
/// 6e-8 of the extent keep even tightly clustered inputs apart; points that
/// share a cell follow in id order.
constexpr int kHilbertBits = 24;
constexpr double kHilbertCells = 16777215.0;  // 2^24 - 1
/// The first sorting pass buckets by the top bits of the key: about one
/// bucket per point, at most 2^16. (A fixed 2^16 buckets cost more than the
/// whole triangulation for the many small point sets of the mapping groups:
/// 37% of `cmbg reconstruct` on femur_z20.cnt went to clearing and copying
/// them.) Any bucket width gives the same order: buckets are ranges of keys.
constexpr int kBucketBits = 16;

/// One level of the Hilbert curve as a state machine: the state is the
/// symmetry (bit 0: swap of the axes, bit 1: complement of both) that the
/// levels above impose on this one; (bx, by) are the cell's bits here.
/// Returns the curve's base-4 digit; updates the state.
constexpr std::uint32_t hilbert_level(std::uint32_t bx, std::uint32_t by, std::uint32_t& state) {
    const std::uint32_t swap = state & 1u, flip = state >> 1;
    bx ^= flip;
    by ^= flip;
    const std::uint32_t t = (bx ^ by) & swap;
    bx ^= t;
    by ^= t;
    const std::uint32_t low = by ^ 1u;  // the lower quadrants rotate the levels below
    state = ((flip ^ (low & bx)) << 1) | (swap ^ low);
    return (3u * bx) ^ by;
}

/// Levels of the curve one table step consumes.
constexpr int kTableLevels = 4;
constexpr std::uint32_t kTableInputs = 1u << (2 * kTableLevels);  // (x, y) bits of 4 levels

/// kTableLevels levels at once: entry [state * 256 + (x3 x2 x1 x0 y3 y2 y1
/// y0 bits)] holds the four digits (low 8 bits) and the next state (bits
/// 8-9). Indexed by the four bits of each coordinate side by side, so that
/// no bit interleaving is needed (the digits are those of the interleaved
/// curve all the same).
struct HilbertTable {
    std::uint16_t step[4 * kTableInputs] = {};
    constexpr HilbertTable() {
        for (std::uint32_t st = 0; st < 4; ++st) {
            for (std::uint32_t in = 0; in < kTableInputs; ++in) {
                std::uint32_t s2 = st, digits = 0;
                for (int level = kTableLevels - 1; level >= 0; --level) {
                    const std::uint32_t bx = (in >> (kTableLevels + level)) & 1u, by = (in >> level) & 1u;
                    digits = (digits << 2) | hilbert_level(bx, by, s2);
                }
                step[st * kTableInputs + in] = static_cast<std::uint16_t>((s2 << 8) | digits);
            }
        }
    }
};
constexpr HilbertTable kHilbertTable{};
static_assert(kHilbertBits == 6 * kTableLevels, "hilbert_key takes six table steps");

/// One table step of the curve at bit `shift` of the cell coordinates:
/// appends four digits to d, updates state.
inline void hilbert_step(std::uint32_t x, std::uint32_t y, int shift, std::uint64_t& d, std::uint32_t& state) {
    const std::uint32_t in = (((x >> shift) & 15u) << kTableLevels) | ((y >> shift) & 15u);
    const std::uint32_t e = kHilbertTable.step[state * kTableInputs + in];
    d = (d << (2 * kTableLevels)) | (e & 0xffu);
    state = e >> 8;
}

/// Distance along the Hilbert curve of cell (x, y) of a 2^kHilbertBits grid
/// (x above y at every level): the state machine four levels per table
/// step, most significant first, written out (the loop and the bit
/// interleaving were two thirds of insertion_order).
std::uint64_t hilbert_key(std::uint32_t x, std::uint32_t y) {
    std::uint64_t d = 0;
    std::uint32_t state = 0;
    hilbert_step(x, y, 20, d, state);
    hilbert_step(x, y, 16, d, state);
    hilbert_step(x, y, 12, d, state);
    hilbert_step(x, y, 8, d, state);
    hilbert_step(x, y, 4, d, state);
    hilbert_step(x, y, 0, d, state);
    return d;
}

/// The top 16 bits of hilbert_key(x, y) (its first two table steps).
std::uint64_t hilbert_prefix(std::uint32_t x, std::uint32_t y) {
    std::uint64_t d = 0;
    std::uint32_t state = 0;
    hilbert_step(x, y, 20, d, state);
    hilbert_step(x, y, 16, d, state);
    return d;
}

/// Bits of hilbert_key below its prefix.
constexpr int kPrefixShift = 2 * kHilbertBits - 16;
/// Up to this many points the keys start as prefixes (a 256 x 256 grid):
/// few points share a prefix cell, and only those get the rest of the key.
constexpr std::size_t kPrefixMaxPoints = 4096;

/// Biased randomized insertion order (Amenta, Choi, Rote 2003): rounds of
/// geometrically growing size, each in Hilbert order. A point's round comes
/// from a hash of its id (deterministic): about half the points are in the
/// last round, a quarter in the one before, and so on. Inputs that are
/// sorted along curves (contours!) otherwise make the incremental
/// construction flip long fans: 27 flips per point instead of 4 on nested
/// rings.
constexpr int kBrioRounds = 7;     // rounds 0 .. kBrioRounds
constexpr int kBrioRoundBits = 3;  // bits to hold a round number
std::uint64_t brio_round(VertexIndex id) {
    std::uint64_t h = (static_cast<std::uint64_t>(id) + 1) * 0x9e3779b97f4a7c15ull;
    h = (h ^ (h >> 31)) * 0xbf58476d1ce4e5b9ull;
    h ^= h >> 29;
    // The trailing ones of h, at most kBrioRounds: the bit kBrioRounds of
    // the mask stops the count there.
    const int trailing_ones = __builtin_ctzll(~h | (std::uint64_t{1} << kBrioRounds));
    return static_cast<std::uint64_t>(kBrioRounds - trailing_ones);
}

/// Grid cell of a coordinate, clamped to the grid.
std::uint32_t cell(double v, double lo, double scale) {
    const double c = (v - lo) * scale;
    if (!(c > 0.0)) return 0;
    if (c >= kHilbertCells) return static_cast<std::uint32_t>(kHilbertCells);
    return static_cast<std::uint32_t>(c);
}

}  // namespace

std::vector<VertexIndex> insertion_order(const std::vector<Point2>& points, std::vector<VertexIndex> ids) {
    Box2 box;
    for (const VertexIndex v : ids) box.add(points[v]);
    const double extent = std::max(box.width(), box.height());
    if (!(extent > 0.0)) return ids;
    const double scale = kHilbertCells / extent;
    struct Keyed {
        std::uint64_t key;
        VertexIndex id;
    };
    // Bucket pass on the top bits (counting sort), then each bucket by
    // (key, id): O(n) for spread-out points, O(n log n) at worst.
    const std::size_t n = ids.size();
    int bucket_bits = 1;
    while (bucket_bits < kBucketBits && (std::size_t{1} << bucket_bits) < n) ++bucket_bits;
    const int shift = 2 * kHilbertBits + kBrioRoundBits - bucket_bits;
    std::vector<Keyed> raw, keyed;
    raw.reserve(n);
    keyed.reserve(n);
    advise_huge_pages(raw);
    advise_huge_pages(keyed);
    raw.resize(n);
    keyed.resize(n);
    std::vector<std::uint32_t> start((std::size_t{1} << bucket_bits) + 1, 0);
    // Small sets (every mapping group's slice side): keys with the prefix
    // only, the rest computed below for the points whose (round, prefix)
    // another point shares. The order is the same: (round, prefix, rest, id)
    // lexicographically is (key, id). The buckets only see the prefix
    // (shift >= kPrefixShift).
    const bool prefix_first = n <= kPrefixMaxPoints;
    static_assert(2 * kHilbertBits + kBrioRoundBits - kBucketBits >= kPrefixShift, "buckets within the prefix");
    const auto cell_of = [&](VertexIndex v, std::uint32_t& x, std::uint32_t& y) {
        const Point2 p = points[v];
        x = cell(p.x, box.lo.x, scale);
        y = cell(p.y, box.lo.y, scale);
    };
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t x, y;
        cell_of(ids[i], x, y);
        const std::uint64_t h = prefix_first ? hilbert_prefix(x, y) << kPrefixShift : hilbert_key(x, y);
        raw[i] = {(brio_round(ids[i]) << (2 * kHilbertBits)) | h, ids[i]};
        ++start[(raw[i].key >> shift) + 1];
    }
    for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
    // The scatter advances start[b] to the end of bucket b (the old start[b + 1]).
    for (std::size_t i = 0; i < n; ++i) keyed[start[raw[i].key >> shift]++] = raw[i];
    const auto less = [](const Keyed& l, const Keyed& r) {
        return l.key < r.key || (l.key == r.key && l.id < r.id);
    };
    for (std::size_t b = 0, begin = 0; b + 1 < start.size(); begin = start[b++])
        if (start[b] - begin > 1) std::sort(keyed.begin() + begin, keyed.begin() + start[b], less);
    if (prefix_first) {
        // Runs of one (round, prefix): the rest of their keys, then (key, id).
        constexpr std::uint64_t kRest = (std::uint64_t{1} << kPrefixShift) - 1;
        for (std::size_t i = 0; i < n;) {
            std::size_t j = i + 1;
            while (j < n && keyed[j].key == keyed[i].key) ++j;
            if (j - i > 1) {
                for (std::size_t k = i; k < j; ++k) {
                    std::uint32_t x, y;
                    cell_of(keyed[k].id, x, y);
                    keyed[k].key |= hilbert_key(x, y) & kRest;
                }
                std::sort(keyed.begin() + i, keyed.begin() + j, less);
            }
            i = j;
        }
    }
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = keyed[i].id;
    return ids;
}

}  // namespace detail

namespace {

/// The degenerate result for all-collinear (or all-equal) points: no
/// triangles, the distinct points sorted along the line as the hull,
/// duplicates merged into their first occurrence by id.
Triangulation collinear_result(const std::vector<Point2>& points, std::vector<VertexIndex> ids) {
    Triangulation out;
    std::sort(ids.begin(), ids.end(), [&](VertexIndex l, VertexIndex r) {
        return lex_less(points[l], points[r]) || (points[l] == points[r] && l < r);
    });
    for (std::size_t i = 0; i < ids.size(); ++i) {
        if (i > 0 && points[ids[i]] == points[out.hull.back()]) {
            out.duplicates.push_back({ids[i], out.hull.back()});
            continue;
        }
        out.hull.push_back(ids[i]);
    }
    std::sort(out.duplicates.begin(), out.duplicates.end(),
              [](const Duplicate& l, const Duplicate& r) { return l.vertex < r.vertex; });
    out.vertex_edge.assign(points.size(), kNone);
    return out;
}

}  // namespace

Triangulation triangulate(const std::vector<Point2>& points, const std::vector<VertexIndex>& ids) {
    const std::vector<VertexIndex> order = detail::insertion_order(points, ids);
    detail::DelaunayKernel kernel(points.size(), false);
    if (!kernel.build(points, order)) return collinear_result(points, ids);
    Triangulation out;
    kernel.finish(out);
    return out;
}

Triangulation triangulate(const std::vector<Point2>& points) {
    std::vector<VertexIndex> ids(points.size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<VertexIndex>(i);
    return triangulate(points, ids);
}

TriangleIndex locate_triangle(const std::vector<Point2>& points, const Triangulation& dt, Point2 p,
                           TriangleIndex hint) {
    return detail::locate_with(points, dt, p, hint,
                               [](Point2 a, Point2 b, Point2 c) { return orient2d(a, b, c); });
}

HalfedgeIndex Triangulation::find_edge(VertexIndex a, VertexIndex b) const {
    if (a >= vertex_edge.size() || vertex_edge[a] == kNone) return kNone;
    // Counter-clockwise around a from its first (hull) halfedge.
    const HalfedgeIndex start = vertex_edge[a];
    HalfedgeIndex e = start;
    for (;;) {
        if (triangles[next_halfedge(e)] == b) return e;
        const HalfedgeIndex p = prev_halfedge(e);
        const HalfedgeIndex t = halfedges[p];
        if (t == kNone) return triangles[p] == b ? p : kNone;  // hull edge b -> a
        if (t == start) return kNone;
        e = t;
    }
}

}  // namespace cmbg
