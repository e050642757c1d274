// validate.cpp — the paper's precondition on its input: every slice holds
// closed, simple, pairwise disjoint Jordan curves, and slices have strictly
// increasing z.
//
// normalize_and_validate repairs what can be repaired without guessing
// (consecutive duplicate vertices, a repeated closing vertex), reporting each
// repair, then checks every rule and returns the FIRST problem:
//   per slice, in slice order:  z finite, z greater than the previous z;
//   per contour, in order:      coordinates finite; >= 3 distinct vertices;
//                               not all collinear (zero area); no zero-length
//                               edge; no spike (adjacent edges folding back
//                               onto each other);
//   per slice:                  no vertex shared by two places (sort);
//                               no edge meeting another edge except adjacent
//                               edges at their common vertex (sweep).
// The sweep is Shamos–Hoey (1976) on the lexicographic sweep line of
// sweep.hpp: O(n log n), exact orient2d in every comparison, stopping at the
// first contact. Why that suffices: let q be the lexicographically smallest
// forbidden contact point. If q is a vertex, the offending edge contains q
// in its interior and is active when q is the event: the vertex-on-edge
// query at each event finds it. Otherwise two interiors cross at q; just
// before q the active segments between them all pass through q, so some
// pair of them meeting at q was adjacent in the status and was tested when
// it became adjacent. Until that first contact the status order is valid.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>

#include "cmbg/contour.hpp"
#include "parallel.hpp"
#include "sweep.hpp"
#include "validate_internal.hpp"

namespace cmbg {
namespace {

using detail::Contact;
using detail::ContactKind;
using detail::SweepInput;

/// Location of vertex v (or the contour if v < 0) of contour c in a slice.
Location where_in(const Slice& slice, int s, int c, int v) {
    Location w;
    w.slice = s;
    w.contour = c;
    w.vertex = v;
    if (slice.line) w.line = slice.line;
    if (c >= 0 && static_cast<std::size_t>(c) < slice.contours.size()) {
        const Contour& k = slice.contours[static_cast<std::size_t>(c)];
        if (k.line) w.line = k.line;
        if (v >= 0 && static_cast<std::size_t>(v) < k.lines.size())
            w.line = k.lines[static_cast<std::size_t>(v)];
    }
    return w;
}

/// "17-18": the edge from vertex i to its successor in a ring of n.
std::string edge_name(std::size_t i, std::size_t n) {
    return std::to_string(i) + "-" + std::to_string((i + 1) % n);
}

/// A double for a message (shortest round-trip form is not needed here).
std::string num(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

bool finite(Point2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

/// Per-contour rules; precondition of the sweep. O(n log n) for contour c.
Error check_contour(const Slice& slice, int s, int c) {
    const Ring& r = slice.contours[static_cast<std::size_t>(c)].points;
    const std::size_t n = r.size();
    for (std::size_t v = 0; v < n; ++v)
        if (!finite(r[v]))
            return make_error(
                ErrorCode::NonFinite, where_in(slice, s, c, static_cast<int>(v)),
                "vertex " + std::to_string(v) + " is (" + num(r[v].x) + ", " + num(r[v].y) + ")");
    if (n < 3)
        return make_error(ErrorCode::TooFewVertices, where_in(slice, s, c, -1),
                          "the contour has " + std::to_string(n) +
                              " vertices; a contour needs at least 3 distinct vertices");
    // All collinear? Find one vertex off the line through r[0] and the first
    // vertex different from it.
    std::size_t k = 1;
    while (k < n && r[k] == r[0]) ++k;
    bool collinear = true;
    for (std::size_t v = k + 1; k < n && v < n && collinear; ++v)
        collinear = orient2d(r[0], r[k], r[v]) == Sign::Zero;
    if (collinear) {
        Ring sorted = r;
        std::sort(sorted.begin(), sorted.end(), lex_less);
        const std::size_t distinct =
            static_cast<std::size_t>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
        if (distinct < 3)
            return make_error(ErrorCode::TooFewVertices, where_in(slice, s, c, -1),
                              "the contour has only " + std::to_string(distinct) +
                                  " distinct vertices; at least 3 are needed");
        return make_error(
            ErrorCode::ZeroArea, where_in(slice, s, c, -1),
            "all " + std::to_string(n) + " vertices are collinear, the contour encloses no area");
    }
    for (std::size_t v = 0; v < n; ++v) {
        const std::size_t u = (v + n - 1) % n, w = (v + 1) % n;
        if (r[v] == r[u])
            return make_error(
                ErrorCode::SelfIntersection, where_in(slice, s, c, static_cast<int>(v)),
                "vertex " + std::to_string(v) + " repeats vertex " + std::to_string(u) +
                    " (zero-length edge " + edge_name(u, n) + ")");
        // A spike: u, v, w collinear with u and w on the same side of v, so
        // edges u-v and v-w overlap. Same side = both lexicographically
        // greater or both smaller (exact, no arithmetic).
        if (r[w] != r[v] && orient2d(r[u], r[v], r[w]) == Sign::Zero &&
            lex_less(r[v], r[u]) == lex_less(r[v], r[w]))
            return make_error(ErrorCode::SelfIntersection,
                              where_in(slice, s, c, static_cast<int>(v)),
                              "edges " + edge_name(u, n) + " and " + edge_name(v, n) +
                                  " overlap: the contour folds back at vertex " +
                                  std::to_string(v) + " (collinear spike)");
    }
    return {};
}

/// The error for a forbidden contact between edges e and f of the slice.
Error contact_error(const Slice& slice, int s, const SweepInput& in, const Contact& k,
                    std::uint32_t e, std::uint32_t f) {
    if (e > f) std::swap(e, f);  // report from the lower (contour, edge)
    const std::uint32_t ce = in.contour_of[e], cf = in.contour_of[f];
    const bool same = ce == cf;
    const ErrorCode code = same ? ErrorCode::SelfIntersection : ErrorCode::ContoursIntersect;
    auto of = [&](std::uint32_t c) {
        return (c == ce && same) ? std::string() : " of contour " + std::to_string(c);
    };
    auto edge = [&](std::uint32_t g) { return edge_name(in.local(g), in.ring_size(g)); };
    if (k.kind == ContactKind::Touch) {
        const std::uint32_t cv = in.contour_of[k.vertex];
        return make_error(
            code, where_in(slice, s, static_cast<int>(cv), static_cast<int>(in.local(k.vertex))),
            "vertex " + std::to_string(in.local(k.vertex)) + " touches edge " + edge(k.segment) +
                of(in.contour_of[k.segment]) + (same ? " of the same contour" : "") +
                " (lies on it)");
    }
    const char* verb = k.kind == ContactKind::Cross ? " crosses edge " : " overlaps edge ";
    const char* tail = k.kind == ContactKind::Cross ? "" : " (collinear overlap)";
    return make_error(code, where_in(slice, s, static_cast<int>(ce), static_cast<int>(in.local(e))),
                      "edge " + edge(e) + verb + edge(f) + of(cf) + tail);
}

/// Edges e and f, both active and now neighbours: error if they meet
/// anywhere except the common vertex of adjacent edges.
Error test_pair(const Slice& slice, int s, const SweepInput& in, std::uint32_t e, std::uint32_t f) {
    if (in.adjacent(e, f)) return {};  // spikes were rejected per contour
    const Contact k = detail::segment_contact(in.segments[e], e, in.segments[f], f);
    if (k.kind == ContactKind::None) return {};
    return contact_error(slice, s, in, k, e, f);
}

/// Two places of the slice at the same point (sorted events make it O(n)).
Error check_shared_vertices(const Slice& slice, int s, const SweepInput& in) {
    for (std::size_t i = 1; i < in.events.size(); ++i) {
        const std::uint32_t g = in.events[i - 1], h = in.events[i];
        if (in.points[g] != in.points[h]) continue;
        const std::uint32_t cg = in.contour_of[g], ch = in.contour_of[h];
        std::string msg = "vertex " + std::to_string(in.local(g)) + " coincides with vertex " +
                          std::to_string(in.local(h));
        if (cg != ch)
            msg += " of contour " + std::to_string(ch) + " (the contours touch)";
        else
            msg += " (the contour touches itself)";
        return make_error(cg == ch ? ErrorCode::SelfIntersection : ErrorCode::ContoursIntersect,
                          where_in(slice, s, static_cast<int>(cg), static_cast<int>(in.local(g))),
                          msg);
    }
    return {};
}

/// Shamos–Hoey over all edges of the slice; see the file comment.
Error sweep_slice(const Slice& slice, int s, const SweepInput& in) {
    detail::SweepStatus status(in.segments);
    for (const std::uint32_t g : in.events) {
        const Point2 p = in.points[g];
        const std::uint32_t ein = in.edge_in(g), eout = in.edge_out(g);
        // 1. Does p lie on an active edge other than its own?
        for (auto it = status.first_not_below(p); it != status.end(); ++it) {
            // (p at an endpoint is on the segment: no exact orient2d of a zero)
            if (p != it->a && p != it->b && orient2d(it->a, it->b, p) != Sign::Zero) break;
            if (it->id == ein || it->id == eout) continue;
            const detail::SweepSegment& t = in.segments[it->id];
            // Name a collinear overlap as such (an incident edge lying along t).
            for (const std::uint32_t e : {ein, eout}) {
                const Contact k = detail::segment_contact(in.segments[e], e, t, it->id);
                if (k.kind == ContactKind::Overlap) return contact_error(slice, s, in, k, e, it->id);
            }
            return contact_error(slice, s, in, Contact{ContactKind::Touch, g, it->id}, g, it->id);
        }
        // 2. Edges ending at p leave; their former neighbours meet.
        bool removed = false;
        for (const std::uint32_t e : {ein, eout})
            if (in.segments[e].vb == g) {
                status.erase(e);
                removed = true;
            }
        // 3. Edges starting at p enter and meet their neighbours.
        bool inserted = false;
        for (const std::uint32_t e : {ein, eout}) {
            if (in.segments[e].va != g) continue;
            inserted = true;
            const auto it = status.insert(e);
            if (it != status.begin())
                if (Error err = test_pair(slice, s, in, std::prev(it)->id, e)) return err;
            if (std::next(it) != status.end())
                if (Error err = test_pair(slice, s, in, e, std::next(it)->id)) return err;
        }
        if (removed && !inserted) {
            const auto it = status.first_not_below(p);
            if (it != status.begin() && it != status.end())
                if (Error err = test_pair(slice, s, in, std::prev(it)->id, it->id)) return err;
        }
    }
    return {};
}

}  // namespace

Error validate_slice(const Slice& slice, int slice_index) {
    if (!std::isfinite(slice.z))
        return make_error(ErrorCode::NonFinite, where_in(slice, slice_index, -1, -1),
                          "z is " + num(slice.z));
    for (std::size_t c = 0; c < slice.contours.size(); ++c)
        if (Error e = check_contour(slice, slice_index, static_cast<int>(c))) return e;
    if (slice.contours.empty()) return {};
    const SweepInput in = detail::make_sweep_input(slice);
    if (Error e = check_shared_vertices(slice, slice_index, in)) return e;
    return sweep_slice(slice, slice_index, in);
}

namespace {

/// Removes consecutive duplicates and a repeated closing vertex of one
/// contour, keeping `lines` parallel; reports each removal (input numbering).
void repair_contour(const Stack& stack, int s, int c, Contour& k, std::vector<Repair>& out) {
    const Ring& r = k.points;
    const bool has_lines = k.lines.size() == r.size();
    Ring pts;
    std::vector<std::uint32_t> lines;
    std::vector<std::size_t> origin;  // input index of each kept vertex
    for (std::size_t v = 0; v < r.size(); ++v) {
        if (!pts.empty() && r[v] == pts.back()) {
            out.push_back({Repair::Kind::DuplicateVertex,
                           locate_vertex(stack, s, c, static_cast<int>(v)),
                           "vertex " + std::to_string(v) + " repeats vertex " +
                               std::to_string(origin.back()) + "; removed"});
            continue;
        }
        pts.push_back(r[v]);
        origin.push_back(v);
        if (has_lines) lines.push_back(k.lines[v]);
    }
    if (pts.size() >= 2 && pts.back() == pts.front()) {
        out.push_back({Repair::Kind::ClosingVertex,
                       locate_vertex(stack, s, c, static_cast<int>(origin.back())),
                       "last vertex " + std::to_string(origin.back()) +
                           " repeats vertex 0 (a closing vertex); removed"});
        pts.pop_back();
        if (has_lines) lines.pop_back();
    }
    if (pts.size() == r.size()) return;
    k.points = std::move(pts);
    if (has_lines) k.lines = std::move(lines);
}

}  // namespace

namespace detail {

ValidationReport normalize_and_validate(Stack& stack, unsigned threads) {
    // Each slice is repaired and checked on its own (in parallel; a task
    // touches only its slice's contours, repair list and error slot); then
    // the repairs are joined and the first problem is taken in slice order,
    // the z order first at each slice: the sequential definition's result.
    const std::size_t n = stack.slices.size();
    std::vector<std::vector<Repair>> repairs(n);
    std::vector<Error> errors(n);
    parallel_for(n, threads, [&](std::size_t s) {
        Slice& slice = stack.slices[s];
        for (std::size_t c = 0; c < slice.contours.size(); ++c)
            repair_contour(stack, static_cast<int>(s), static_cast<int>(c), slice.contours[c],
                           repairs[s]);
        errors[s] = validate_slice(slice, static_cast<int>(s));
    });
    ValidationReport report;
    for (std::vector<Repair>& r : repairs)
        report.repairs.insert(report.repairs.end(), std::make_move_iterator(r.begin()),
                              std::make_move_iterator(r.end()));
    for (std::size_t s = 0; s < n; ++s) {
        const Slice& slice = stack.slices[s];
        const int si = static_cast<int>(s);
        if (std::isfinite(slice.z) && s > 0 && std::isfinite(stack.slices[s - 1].z) &&
            !(slice.z > stack.slices[s - 1].z)) {
            const double prev = stack.slices[s - 1].z;
            report.error =
                make_error(ErrorCode::SliceOrder, locate_vertex(stack, si, -1, -1),
                           "z = " + num(slice.z) + (slice.z == prev ? " repeats" : " is below") +
                               " z = " + num(prev) + " of slice " + std::to_string(s - 1) +
                               " (z must increase strictly)");
            return report;
        }
        report.error = errors[s];
        if (!report.error.ok()) {
            report.error.where.file = stack.file;
            return report;
        }
    }
    return report;
}

}  // namespace detail

ValidationReport normalize_and_validate(Stack& stack) {
    return detail::normalize_and_validate(stack, 1);
}

}  // namespace cmbg
