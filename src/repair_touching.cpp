// repair_touching.cpp — step 2 and 3 of repair.hpp: choose at every touch
// point which sectors keep their loop corner, trace the loops, move each
// corner's copy of a touch point into its sector, validate, report.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cmbg/repair.hpp"
#include "repair_internal.hpp"

namespace cmbg {
namespace {

using detail::TouchGraph;

/// A loop vertex: the graph point and the sector (index within the point's
/// CCW adjacency, sector i between neighbours i and i + 1) its copy moves
/// into; kNone at a point of degree 2 (the copy stays).
struct Corner {
    std::uint32_t point, sector;
};

/// Finite coordinates, >= 3 distinct vertices, not all collinear: what the
/// repair needs; the other contour rules are validation's.
bool eligible(const Contour& c) {
    const Ring& r = c.points;
    for (const Point2 p : r)
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
    std::size_t k = 1;
    while (k < r.size() && r[k] == r[0]) ++k;
    for (std::size_t v = k + 1; v < r.size(); ++v)
        if (orient2d(r[0], r[k], r[v]) != Sign::Zero) return true;
    return false;
}

/// The class (0: even sectors, 1: odd) whose sectors keep a loop corner at
/// point p: the one whose complement's sectors all lie in one face.
std::uint32_t corner_class(const TouchGraph& g, std::uint32_t p) {
    const std::uint32_t d = g.degree(p), o = g.offset[p];
    bool even_one_face = true, odd_one_face = true;
    for (std::uint32_t i = 2; i < d; ++i) {
        const bool same = g.face[o + i] == g.face[o + i - 2];
        (i % 2 == 0 ? even_one_face : odd_one_face) &= same;
    }
    if (even_one_face && !odd_one_face) return 1;  // even sectors join, odd keep corners
    if (odd_one_face && !even_one_face) return 0;
    return 0;
}

/// The loops of the graph, each a cycle of corners; marks nothing in g.
std::vector<std::vector<Corner>> trace_loops(const TouchGraph& g) {
    const std::uint32_t np = static_cast<std::uint32_t>(g.points.size());
    std::vector<std::uint32_t> cls(np, 0);
    for (std::uint32_t p = 0; p < np; ++p)
        if (g.degree(p) >= 4) cls[p] = corner_class(g, p);
    std::vector<bool> used(g.nbr.size(), false);
    std::vector<std::vector<Corner>> loops;
    for (std::uint32_t h0 = 0; h0 < g.nbr.size(); ++h0) {
        if (used[h0]) continue;
        std::vector<Corner> loop;
        std::uint32_t h = h0;
        do {
            used[h] = used[g.twin[h]] = true;
            const std::uint32_t b = g.nbr[h], d = g.degree(b);
            const std::uint32_t k = g.twin[h] - g.offset[b];
            std::uint32_t partner = 1 - k, sector = kNone;
            if (d > 2) {
                if (k % 2 == cls[b]) {
                    partner = (k + 1) % d;
                    sector = k;
                } else {
                    partner = (k + d - 1) % d;
                    sector = partner;
                }
            }
            loop.push_back({b, sector});
            h = g.offset[b] + partner;
        } while (h != h0 && !used[h]);
        loops.push_back(std::move(loop));
    }
    return loops;
}

double length(Point2 a, Point2 b) { return std::hypot(b.x - a.x, b.y - a.y); }

/// The copy of point p moved into sector s by the repair's shift (scaled by
/// `scale`); false if it cannot be placed strictly inside the sector.
bool moved_copy(const TouchGraph& g, std::uint32_t p, std::uint32_t s, double scale, Point2& out,
                double& delta) {
    const std::uint32_t o = g.offset[p], d = g.degree(p);
    const Point2 v = g.points[p], a = g.points[g.nbr[o + s]], b = g.points[g.nbr[o + (s + 1) % d]];
    double shortest = std::numeric_limits<double>::infinity();
    for (std::uint32_t h = o; h < o + d; ++h) shortest = std::min(shortest, length(v, g.points[g.nbr[h]]));
    const double big = std::max(std::fabs(v.x), std::fabs(v.y));
    const double ulp = std::nextafter(big, std::numeric_limits<double>::infinity()) - big;
    delta = std::max(kTouchShiftFraction * scale * shortest, kTouchShiftUlps * ulp);
    if (!(delta < shortest / 4.0) || !std::isfinite(delta)) return false;
    const double la = length(v, a), lb = length(v, b);
    const double ux = (a.x - v.x) / la + (b.x - v.x) / lb, uy = (a.y - v.y) / la + (b.y - v.y) / lb;
    const Sign turn = orient2d(v, a, b);
    double dx = ux, dy = uy;
    if (turn == Sign::Negative) dx = -ux, dy = -uy;
    if (turn == Sign::Zero) dx = -(a.y - v.y) / la, dy = (a.x - v.x) / la;  // a straight angle
    const double len = std::hypot(dx, dy);
    if (!(len > 0.0)) return false;
    out = {v.x + delta * dx / len, v.y + delta * dy / len};
    // Strictly inside the CCW sector from a to b (exact).
    const Sign sa = orient2d(v, a, out), sb = orient2d(v, b, out);
    if (turn == Sign::Positive) return sa == Sign::Positive && sb == Sign::Negative;
    if (turn == Sign::Zero) return sa == Sign::Positive;
    return !(to_int(sb) >= 0 && to_int(sa) <= 0);
}

/// Location of vertex v of contour c of the slice (input numbering).
Location where(const Slice& slice, int s, std::uint32_t c, std::uint32_t v) {
    Location w;
    w.slice = s;
    w.contour = static_cast<int>(c);
    w.vertex = static_cast<int>(v);
    const Contour& k = slice.contours[c];
    if (slice.line) w.line = slice.line;
    if (k.line) w.line = k.line;
    if (v < k.lines.size()) w.line = k.lines[v];
    return w;
}

std::string list(const std::vector<std::uint32_t>& xs) {
    std::string s;
    for (std::size_t i = 0; i < xs.size(); ++i)
        s += (i == 0 ? "" : (i + 1 == xs.size() ? " and " : ", ")) + std::to_string(xs[i]);
    return s;
}

std::string num(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return buf;
}

std::string point_text(Point2 p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.17g, %.17g)", p.x, p.y);
    return buf;
}

/// A copy without consecutive (circular) duplicate vertices: what
/// validation will see once normalize_and_validate has removed them.
Slice without_duplicates(const Slice& slice) {
    Slice s = slice;
    for (Contour& c : s.contours) {
        Ring r;
        for (const Point2 p : c.points)
            if (r.empty() || p != r.back()) r.push_back(p);
        while (r.size() > 1 && r.back() == r.front()) r.pop_back();
        c.points = std::move(r);
        c.lines.clear();
    }
    return s;
}

}  // namespace

bool repair_touching_slice(Slice& slice, int slice_index, std::vector<Repair>& repairs) {
    for (const Contour& c : slice.contours)
        if (!eligible(c)) return false;
    const TouchGraph g = detail::build_touch_graph(slice);
    if (g.touch_points.empty() || !g.consistent) return false;
    const std::vector<std::vector<Corner>> loops = trace_loops(g);
    bool with_lines = false;
    for (const Contour& c : slice.contours) with_lines = with_lines || !c.lines.empty();

    std::vector<Repair> found;
    Slice out;
    double scale = 1.0;
    for (int attempt = 0; attempt <= kTouchShiftRetries; ++attempt, scale *= kTouchShiftRetryFactor) {
        out = Slice{};
        out.z = slice.z;
        out.line = slice.line;
        for (std::size_t c = 0; c < slice.contours.size(); ++c)
            if (!g.contour_touched[c]) out.contours.push_back(slice.contours[c]);
        const std::size_t first_new = out.contours.size();
        bool placed = true;
        double max_delta = 0.0;
        for (const std::vector<Corner>& loop : loops) {
            Contour k;
            for (const Corner& cr : loop) {
                Point2 q = g.points[cr.point];
                if (cr.sector != kNone) {
                    double delta = 0.0;
                    placed = placed && moved_copy(g, cr.point, cr.sector, scale, q, delta);
                    max_delta = std::max(max_delta, delta);
                }
                k.points.push_back(q);
                if (with_lines) k.lines.push_back(g.line[cr.point]);
            }
            if (with_lines && !k.lines.empty()) k.line = k.lines.front();
            out.contours.push_back(std::move(k));
        }
        if (!placed) return false;
        if (!validate_slice(without_duplicates(out), slice_index).ok()) continue;

        std::vector<std::uint32_t> touched;
        for (std::uint32_t c = 0; c < g.contour_touched.size(); ++c)
            if (g.contour_touched[c]) touched.push_back(c);
        const std::size_t n_new = out.contours.size() - first_new;
        found.push_back(
            {Repair::Kind::TouchRewritten, where(slice, slice_index, touched.front(), 0),
             std::string(touched.size() == 1 ? "contour " : "contours ") + list(touched) +
                 " (touching) rewritten as " + std::to_string(n_new) + " simple contour" +
                 (n_new == 1 ? "" : "s") +
                 (n_new ? " " + std::to_string(first_new) + (n_new > 1 ? ".." + std::to_string(out.contours.size() - 1) : "") : "") +
                 " of the slice (untouched contours keep their order first)"});
        for (const detail::GraphNote& note : g.channels)
            found.push_back({Repair::Kind::ChannelRemoved,
                             where(slice, slice_index, note.at.contour, note.at.vertex), note.message});
        for (std::size_t i = 0; i < g.touch_points.size(); ++i) {
            const std::uint32_t p = g.touch_points[i];
            if (g.degree(p) < 4) continue;
            const std::vector<std::uint32_t>& cs = g.touch_contours[i];
            found.push_back(
                {Repair::Kind::TouchSeparated, where(slice, slice_index, g.first[p].contour, g.first[p].vertex),
                 std::string(cs.size() == 1 ? "contour " + list(cs) + " touches itself"
                                            : "contours " + list(cs) + " touch") +
                     " at " + point_text(g.points[p]) + " (" + std::to_string(g.degree(p)) +
                     " edges meet): the " + std::to_string(g.degree(p) / 2) +
                     " loop corners there were moved apart, each by at most " + num(max_delta) +
                     " into its own side"});
        }
        slice = std::move(out);
        repairs.insert(repairs.end(), found.begin(), found.end());
        return true;
    }
    return false;
}

TouchRepairStats repair_touching(Stack& stack, std::vector<Repair>& repairs) {
    TouchRepairStats stats;
    for (std::size_t s = 0; s < stack.slices.size(); ++s) {
        Slice& slice = stack.slices[s];
        if (validate_slice(slice, static_cast<int>(s)).ok()) continue;  // nothing to repair
        const std::size_t before = repairs.size();
        if (repair_touching_slice(slice, static_cast<int>(s), repairs)) {
            ++stats.slices_rewritten;
            for (std::size_t i = before; i < repairs.size(); ++i) repairs[i].where.file = stack.file;
        }
    }
    return stats;
}

const char* repair_kind_name(Repair::Kind kind) {
    switch (kind) {
        case Repair::Kind::DuplicateVertex: return "duplicate_vertex";
        case Repair::Kind::ClosingVertex: return "closing_vertex";
        case Repair::Kind::Reoriented: return "reoriented";
        case Repair::Kind::TouchRewritten: return "touch_rewritten";
        case Repair::Kind::TouchSeparated: return "touch_separated";
        case Repair::Kind::ChannelRemoved: return "channel_removed";
    }
    return "repair";
}

}  // namespace cmbg
