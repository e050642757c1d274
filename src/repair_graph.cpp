// repair_graph.cpp — step 1 and 2 of repair.hpp: the planar graph of a
// slice's touching contours (coincident vertices merged, edges split at
// vertices on their interior, coincident edge pieces cancelled in pairs),
// its counter-clockwise adjacency and its face walks. Every decision is an
// exact comparison or orient2d; the grid only proposes candidates.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "repair_internal.hpp"

namespace cmbg::detail {
namespace {

/// Cells of the sparse grid are at most the edges' mean length (at least this many
/// units in the last place of the largest coordinate, so rounding stays far
/// below a cell).
constexpr double kMinCellUlps = 64.0;
/// Columns and rows are clamped to this index range (keys pack two of them).
constexpr double kMaxCellIndex = 2147483647.0;

struct Record {
    Point2 p;
    std::uint32_t contour, vertex;
};

struct Edge {
    std::uint32_t a, b;  ///< point ids, in contour order
    Occurrence at;       ///< contour and input index of the first vertex
};

/// A point id lying on the interior of edge e.
struct OnEdge {
    std::uint32_t edge, point;
};

/// A sparse uniform grid of square cells about one mean edge long: each
/// edge is entered into the cells along it (column by column, one cell of
/// margin for rounding), each point looks up its own cell. Cell indices are
/// monotone in the coordinates, so a point on an edge falls into a column
/// of that edge; the margin covers the rounding of the edge's y-range in
/// that column. O(n + total length / cell) entries: O(n) for any outline.
class Grid {
public:
    Grid(const std::vector<Point2>& pts, double mean_length) {
        lo_ = pts.front();
        double big = 0.0;
        for (const Point2 p : pts) {
            lo_.x = std::min(lo_.x, p.x), lo_.y = std::min(lo_.y, p.y);
            big = std::max({big, std::fabs(p.x), std::fabs(p.y)});
        }
        const double ulp = std::nextafter(big, std::numeric_limits<double>::infinity()) - big;
        cell_ = std::max(mean_length, kMinCellUlps * ulp);
        if (!(cell_ > 0.0) || !std::isfinite(cell_)) cell_ = 1.0;
    }
    std::int64_t cx(double x) const { return index((x - lo_.x) / cell_); }
    std::int64_t cy(double y) const { return index((y - lo_.y) / cell_); }
    /// The lower x of column c.
    double column_x(std::int64_t c) const { return lo_.x + static_cast<double>(c) * cell_; }
    static std::uint64_t key(std::int64_t x, std::int64_t y) {
        return (static_cast<std::uint64_t>(x) << 32) | static_cast<std::uint64_t>(y);
    }

private:
    static std::int64_t index(double t) {
        if (!(t > 0.0)) return 0;  // also NaN from overflowing extents
        return static_cast<std::int64_t>(std::floor(std::min(t, kMaxCellIndex)));
    }
    Point2 lo_;
    double cell_ = 1.0;
};

/// Does point p lie on the open segment a-b? Exact.
bool on_open_segment(Point2 a, Point2 b, Point2 p) {
    if (p == a || p == b) return false;
    if (orient2d(a, b, p) != Sign::Zero) return false;
    const Point2 lo = lex_less(a, b) ? a : b, hi = lex_less(a, b) ? b : a;
    return lex_less(lo, p) && lex_less(p, hi);
}

/// Every (edge, point) with the point on the edge's interior.
std::vector<OnEdge> find_points_on_edges(const std::vector<Point2>& pts,
                                         const std::vector<Edge>& edges) {
    double total = 0.0;
    for (const Edge& e : edges) total += std::hypot(pts[e.b].x - pts[e.a].x, pts[e.b].y - pts[e.a].y);
    // Cells one mean edge long, but no larger than the bounding box split
    // into about sqrt(n) x sqrt(n) cells (many long edges, e.g. nested rings).
    Box2 box;
    for (const Point2 p : pts) box.add(p);
    const double split = std::max(box.width(), box.height()) / std::sqrt(static_cast<double>(pts.size()));
    const double mean = edges.empty() ? 1.0 : total / static_cast<double>(edges.size());
    const Grid grid(pts, split > 0.0 ? std::min(mean, split) : mean);
    std::vector<std::pair<std::uint64_t, std::uint32_t>> cells;  // (cell key, edge)
    for (std::uint32_t i = 0; i < edges.size(); ++i) {
        Point2 a = pts[edges[i].a], b = pts[edges[i].b];
        if (b.x < a.x) std::swap(a, b);
        const std::int64_t c0 = grid.cx(a.x), c1 = grid.cx(b.x);
        for (std::int64_t c = c0; c <= c1; ++c) {
            // The edge's y-range within column c (rounded; one cell of margin).
            double ya = a.y, yb = b.y;
            if (b.x > a.x) {
                const double xl = std::max(a.x, grid.column_x(c)), xr = std::min(b.x, grid.column_x(c + 1));
                const double slope = (b.y - a.y) / (b.x - a.x);
                ya = a.y + slope * (xl - a.x);
                yb = a.y + slope * (xr - a.x);
            }
            const std::int64_t r0 = grid.cy(std::min(ya, yb)), r1 = grid.cy(std::max(ya, yb));
            for (std::int64_t r = std::max<std::int64_t>(r0 - 1, 0); r <= r1 + 1; ++r)
                cells.push_back({Grid::key(c, r), i});
        }
    }
    std::sort(cells.begin(), cells.end());
    std::vector<OnEdge> found;
    for (std::uint32_t p = 0; p < pts.size(); ++p) {
        const std::uint64_t k = Grid::key(grid.cx(pts[p].x), grid.cy(pts[p].y));
        auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(k, std::uint32_t{0}));
        for (; it != cells.end() && it->first == k; ++it) {
            const Edge& e = edges[it->second];
            if (on_open_segment(pts[e.a], pts[e.b], pts[p])) found.push_back({it->second, p});
        }
    }
    std::sort(found.begin(), found.end(), [](const OnEdge& x, const OnEdge& y) {
        return x.edge != y.edge ? x.edge < y.edge : x.point < y.point;
    });
    found.erase(std::unique(found.begin(), found.end(),
                            [](const OnEdge& x, const OnEdge& y) {
                                return x.edge == y.edge && x.point == y.point;
                            }),
                found.end());
    return found;
}

/// "(x, y)" for a message.
std::string pt(Point2 p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.17g, %.17g)", p.x, p.y);
    return buf;
}

/// Sorts the neighbours of point p counter-clockwise from +x; false if two
/// leave p in the same direction (overlapping edges: inconsistent graph).
bool sort_around(const std::vector<Point2>& pts, std::uint32_t p, std::uint32_t* first,
                 std::uint32_t* last) {
    const Point2 v = pts[p];
    auto half = [v](Point2 q) { return (q.y > v.y || (q.y == v.y && q.x > v.x)) ? 0 : 1; };
    std::sort(first, last, [&](std::uint32_t a, std::uint32_t b) {
        const int ha = half(pts[a]), hb = half(pts[b]);
        if (ha != hb) return ha < hb;
        return orient2d(v, pts[a], pts[b]) == Sign::Positive;
    });
    const std::ptrdiff_t n = last - first;  // no pointer arithmetic on an empty (null) range
    for (std::ptrdiff_t i = 0; i + 1 < n; ++i)
        if (half(pts[first[i]]) == half(pts[first[i + 1]]) &&
            orient2d(v, pts[first[i]], pts[first[i + 1]]) == Sign::Zero)
            return false;
    return true;
}

}  // namespace

TouchGraph build_touch_graph(const Slice& slice) {
    TouchGraph g;
    const std::size_t m = slice.contours.size();
    g.contour_touched.assign(m, false);
    // Occurrences without consecutive (circular) duplicates.
    std::vector<Record> rec;
    std::vector<std::uint32_t> rec_first(m + 1, 0);
    for (std::uint32_t c = 0; c < m; ++c) {
        const Ring& r = slice.contours[c].points;
        const std::size_t before = rec.size();
        for (std::uint32_t v = 0; v < r.size(); ++v)
            if (rec.size() == before || r[v] != rec.back().p) rec.push_back({r[v], c, v});
        while (rec.size() > before + 1 && rec.back().p == rec[before].p) rec.pop_back();
        rec_first[c + 1] = static_cast<std::uint32_t>(rec.size());
    }
    if (rec.empty()) return g;
    std::vector<std::uint32_t> order(rec.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) {
        if (lex_less(rec[i].p, rec[j].p)) return true;
        if (lex_less(rec[j].p, rec[i].p)) return false;
        return i < j;
    });
    std::vector<std::uint32_t> pid(rec.size());
    std::vector<std::uint32_t> id_first(1, 0);  // CSR over `order`: occurrences of each id
    for (std::size_t k = 0; k < order.size(); ++k) {
        if (k > 0 && rec[order[k]].p != rec[order[k - 1]].p) id_first.push_back(static_cast<std::uint32_t>(k));
        if (k == 0 || rec[order[k]].p != rec[order[k - 1]].p) {
            const Record& r = rec[order[k]];
            g.points.push_back(r.p);
            g.first.push_back({r.contour, r.vertex});
            const Contour& ct = slice.contours[r.contour];
            g.line.push_back(r.vertex < ct.lines.size() ? ct.lines[r.vertex] : ct.line);
        }
        pid[order[k]] = static_cast<std::uint32_t>(g.points.size() - 1);
    }
    id_first.push_back(static_cast<std::uint32_t>(order.size()));
    const std::uint32_t np = static_cast<std::uint32_t>(g.points.size());

    std::vector<Edge> edges;
    for (std::uint32_t c = 0; c < m; ++c)
        for (std::uint32_t k = rec_first[c]; k < rec_first[c + 1]; ++k) {
            const std::uint32_t next = k + 1 < rec_first[c + 1] ? k + 1 : rec_first[c];
            if (next != k) edges.push_back({pid[k], pid[next], {c, rec[k].vertex}});
        }
    const std::vector<OnEdge> on = find_points_on_edges(g.points, edges);

    // Touch points and the contours meeting at each.
    std::vector<std::vector<std::uint32_t>> meet(np);
    std::vector<bool> is_touch(np, false);
    for (std::uint32_t p = 0; p < np; ++p)
        if (id_first[p + 1] - id_first[p] > 1) {
            is_touch[p] = true;
            for (std::uint32_t k = id_first[p]; k < id_first[p + 1]; ++k)
                meet[p].push_back(rec[order[k]].contour);
        }
    for (const OnEdge& o : on) {
        if (!is_touch[o.point]) {
            is_touch[o.point] = true;
            for (std::uint32_t k = id_first[o.point]; k < id_first[o.point + 1]; ++k)
                meet[o.point].push_back(rec[order[k]].contour);
        }
        meet[o.point].push_back(edges[o.edge].at.contour);
    }
    for (std::uint32_t p = 0; p < np; ++p) {
        if (!is_touch[p]) continue;
        std::vector<std::uint32_t>& cs = meet[p];
        std::sort(cs.begin(), cs.end());
        cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
        for (const std::uint32_t c : cs) g.contour_touched[c] = true;
        g.touch_points.push_back(p);
        g.touch_contours.push_back(cs);
    }
    if (g.touch_points.empty()) return g;

    // Edges of touched contours split at the points on them; pieces as
    // (min id, max id) so that coincident pieces sort together.
    struct Piece {
        std::uint32_t u, w;
        Occurrence at;
    };
    std::vector<Piece> pieces;
    std::size_t oi = 0;
    std::vector<std::uint32_t> inner;
    for (std::uint32_t e = 0; e < edges.size(); ++e) {
        inner.clear();
        for (; oi < on.size() && on[oi].edge == e; ++oi) inner.push_back(on[oi].point);
        const Edge& ed = edges[e];
        if (!g.contour_touched[ed.at.contour]) continue;
        const bool up = lex_less(g.points[ed.a], g.points[ed.b]);
        std::sort(inner.begin(), inner.end(),
                  [up](std::uint32_t x, std::uint32_t y) { return up ? x < y : x > y; });
        std::uint32_t from = ed.a;
        for (std::size_t i = 0; i <= inner.size(); ++i) {
            const std::uint32_t to = i < inner.size() ? inner[i] : ed.b;
            pieces.push_back({std::min(from, to), std::max(from, to), ed.at});
            from = to;
        }
    }
    std::sort(pieces.begin(), pieces.end(), [](const Piece& x, const Piece& y) {
        if (x.u != y.u) return x.u < y.u;
        if (x.w != y.w) return x.w < y.w;
        return x.at.contour != y.at.contour ? x.at.contour < y.at.contour : x.at.vertex < y.at.vertex;
    });
    std::vector<std::pair<std::uint32_t, std::uint32_t>> kept;
    for (std::size_t i = 0; i < pieces.size();) {
        std::size_t j = i;
        while (j < pieces.size() && pieces[j].u == pieces[i].u && pieces[j].w == pieces[i].w) ++j;
        const std::size_t count = j - i;
        if (count % 2 == 1) kept.push_back({pieces[i].u, pieces[i].w});
        if (count >= 2)
            g.channels.push_back(
                {pieces[i].at, "the edge piece " + pt(g.points[pieces[i].u]) + "-" +
                                   pt(g.points[pieces[i].w]) + " occurs " + std::to_string(count) +
                                   " times (a zero-width channel, keyhole cut or spike); " +
                                   (count % 2 ? "kept once" : "removed")});
        i = j;
    }

    // CCW adjacency.
    g.offset.assign(np + 1, 0);
    for (const auto& [u, w] : kept) ++g.offset[u + 1], ++g.offset[w + 1];
    for (std::uint32_t p = 0; p < np; ++p) g.offset[p + 1] += g.offset[p];
    g.nbr.resize(g.offset[np]);
    std::vector<std::uint32_t> fill(g.offset.begin(), g.offset.end() - 1);
    for (const auto& [u, w] : kept) g.nbr[fill[u]++] = w, g.nbr[fill[w]++] = u;
    for (std::uint32_t p = 0; p < np; ++p) {
        if (g.degree(p) % 2 != 0) g.consistent = false;
        if (!sort_around(g.points, p, g.nbr.data() + g.offset[p], g.nbr.data() + g.offset[p + 1]))
            g.consistent = false;
    }
    if (!g.consistent) return g;

    // Twins: half-edge h = p -> q; sort (from, to) keys.
    const std::uint32_t nh = static_cast<std::uint32_t>(g.nbr.size());
    std::vector<std::uint32_t> from(nh);
    for (std::uint32_t p = 0; p < np; ++p)
        for (std::uint32_t h = g.offset[p]; h < g.offset[p + 1]; ++h) from[h] = p;
    std::vector<std::uint32_t> by_key(nh);
    for (std::uint32_t h = 0; h < nh; ++h) by_key[h] = h;
    auto key_less = [&](std::uint32_t x, std::uint32_t y) {
        return from[x] != from[y] ? from[x] < from[y] : g.nbr[x] < g.nbr[y];
    };
    std::sort(by_key.begin(), by_key.end(), key_less);
    g.twin.assign(nh, kNone);
    for (std::uint32_t h = 0; h < nh; ++h) {
        const std::uint32_t q = g.nbr[h], p = from[h];
        const auto it = std::lower_bound(by_key.begin(), by_key.end(), p,
                                         [&](std::uint32_t x, std::uint32_t pp) {
                                             return from[x] != q ? from[x] < q : g.nbr[x] < pp;
                                         });
        if (it == by_key.end() || from[*it] != q || g.nbr[*it] != p) {
            g.consistent = false;
            return g;
        }
        g.twin[h] = *it;
    }
    // Face walks: next(p -> q) leaves q towards the neighbour just clockwise
    // of p, keeping the face on the left.
    g.face.assign(nh, kNone);
    std::uint32_t faces = 0;
    for (std::uint32_t h0 = 0; h0 < nh; ++h0) {
        if (g.face[h0] != kNone) continue;
        for (std::uint32_t h = h0; g.face[h] == kNone;) {
            g.face[h] = faces;
            const std::uint32_t t = g.twin[h], q = g.nbr[h];
            const std::uint32_t k = t - g.offset[q], d = g.degree(q);
            h = g.offset[q] + (k + d - 1) % d;
        }
        ++faces;
    }
    return g;
}

}  // namespace cmbg::detail
