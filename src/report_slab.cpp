// report_slab.cpp — one slab's section of the teaching report
// (report.hpp): the paper's steps (a)–(d) drawn from the trace and the
// slab's report. Nothing is recomputed except the Voronoi dual of the slice
// DT (build_voronoi, the library's own) and the drawing geometry.
#include <algorithm>
#include <cmath>

#include "report_internal.hpp"

namespace cmbg::detail {
namespace {

/// Tree drawing: vertical distance between depths and horizontal slot width (px).
constexpr double kTreeRowPx = 44.0;
constexpr double kTreeTopPx = 40.0;
constexpr double kTreeNodePx = 11.0;
/// Voronoi rays are drawn this many world-box diagonals long.
constexpr double kRayLengthDiagonals = 2.0;
/// Dot radii (px): input vertices small (contours are dense), added points larger.
constexpr double kInputDotPx = 1.0;
constexpr double kAddedDotPx = 2.6;
/// Text baseline offset (px) that centres a tree label in its node.
constexpr double kTreeLabelBaselinePx = 4.0;

/// The ids of contour c's ring.
const std::uint32_t* ring_ids(const SliceTrace& s, std::uint32_t c, std::size_t& n) {
    n = s.sub.ring_offsets[c + 1] - s.sub.ring_offsets[c];
    return s.sub.ring_vertices.data() + s.sub.ring_offsets[c];
}

std::uint32_t contour_count(const SliceTrace* s) {
    return s ? static_cast<std::uint32_t>(s->sub.contour_count()) : 0u;
}

/// Bounding box of both slices' rings.
Box2 slab_box(const SlabView& v) {
    Box2 b;
    for (const SliceTrace* s : {v.lower, v.upper})
        if (s)
            for (std::uint32_t i = 0; i < s->sub.ring_point_count; ++i) b.add(s->sub.points[i]);
    return b;
}

/// Path of contour c's polygon with holes (c and its immediate children), even-odd.
std::string polygon_path(const SvgPanel& p, const SliceTrace& s, std::uint32_t c) {
    std::size_t n = 0;
    const std::uint32_t* ids = ring_ids(s, c, n);
    std::string d = p.id_ring_path(s.sub.points, ids, n);
    for (std::uint32_t k = 0; k < s.parent.size(); ++k)
        if (s.parent[k] == c) {
            ids = ring_ids(s, k, n);
            d += p.id_ring_path(s.sub.points, ids, n);
        }
    return d;
}

/// The topmost ring point of contour c (first one on ties): where its label goes.
Point2 label_point(const SliceTrace& s, std::uint32_t c) {
    std::size_t n = 0;
    const std::uint32_t* ids = ring_ids(s, c, n);
    Point2 best = s.sub.points[ids[0]];
    for (std::size_t i = 1; i < n; ++i)
        if (s.sub.points[ids[i]].y > best.y) best = s.sub.points[ids[i]];
    return best;
}

/// Faint outlines of both slices, for panels that draw something over them.
void ghosts(SvgPanel& p, const SlabView& v) {
    for (const SliceTrace* s : {v.lower, v.upper}) {
        if (!s) continue;
        std::string d;
        for (std::uint32_t c = 0; c < contour_count(s); ++c) {
            std::size_t n = 0;
            const std::uint32_t* ids = ring_ids(*s, c, n);
            d += p.id_ring_path(s->sub.points, ids, n);
        }
        p.raw("<path class=\"ghost " + std::string(s == v.lower ? "lower" : "upper") +
              "\" d=\"" + d + "\"/>");
    }
}

std::string labels_of(const std::vector<std::uint32_t>& cs, bool lower) {
    if (cs.empty()) return "&Phi;";
    std::string s = "{";
    for (std::size_t i = 0; i < cs.size(); ++i) s += (i ? ", " : "") + contour_label(cs[i], lower);
    return s + "}";
}

std::string figure(const std::string& svg, const std::string& caption) {
    return "<figure>" + svg + "<figcaption>" + caption + "</figcaption></figure>";
}

/// (a) both slices' contours over each other, labelled.
std::string contours_panel(const SlabView& v, const Box2& box) {
    SvgPanel p(box, "panel contours");
    for (const SliceTrace* s : {v.lower, v.upper}) {
        if (!s) continue;
        const bool lower = s == v.lower;
        for (std::uint32_t c = 0; c < contour_count(s); ++c) {
            std::size_t n = 0;
            const std::uint32_t* ids = ring_ids(*s, c, n);
            const bool solid = s->depth[c] % 2 == 0;
            p.raw("<path class=\"contour " + std::string(lower ? "lower" : "upper") +
                  (solid ? " solid" : " hole") + "\" data-c=\"" + std::to_string(c) + "\" d=\"" +
                  p.id_ring_path(s->sub.points, ids, n) + "\"><title>" +
                  contour_label(c, lower) + (solid ? ": solid" : ": hole") + ", area " +
                  fmt(s->area[c], 4) + "</title></path>");
        }
        for (std::uint32_t c = 0; c < contour_count(s); ++c)
            p.label(label_point(*s, c), contour_label(c, lower), lower ? "lab lower" : "lab upper");
    }
    return figure(p.finish(),
                  "(a) contours: lower slice blue (A, B, &hellip;), upper red (1, 2, &hellip;); "
                  "solid lines solids, dashed holes");
}

/// Draws one forest as a tree (leaves in slots, parents centred over children).
void draw_forest(std::string& out, const SliceTrace* s, bool lower, double x0, double width) {
    const std::uint32_t n = contour_count(s);
    if (n == 0) {
        out += "<text class=\"lab\" x=\"" + fmt(x0 + width / 2) + "\" y=\"" + fmt(kTreeTopPx) +
               "\">&Phi;</text>";
        return;
    }
    std::vector<std::vector<std::uint32_t>> children(n);
    std::vector<std::uint32_t> roots;
    for (std::uint32_t c = 0; c < n; ++c)
        (s->parent[c] == kNone ? roots : children[s->parent[c]]).push_back(c);
    std::vector<double> x(n, 0.0);
    double slot = 0.0;
    // Post-order without recursion: leaves take the next slot, parents the mean of their children.
    std::vector<std::pair<std::uint32_t, std::size_t>> stack;
    for (std::uint32_t r : roots) {
        stack.push_back({r, 0});
        while (!stack.empty()) {
            auto& [c, i] = stack.back();
            if (i < children[c].size()) {
                const std::uint32_t child = children[c][i++];
                stack.push_back({child, 0});
                continue;
            }
            if (children[c].empty()) {
                x[c] = slot++;
            } else {
                x[c] = 0.5 * (x[children[c].front()] + x[children[c].back()]);
            }
            stack.pop_back();
        }
    }
    const double step = width / std::max(1.0, slot);
    auto X = [&](std::uint32_t c) { return x0 + step * (x[c] + 0.5); };
    auto Y = [&](std::uint32_t c) { return kTreeTopPx + kTreeRowPx * s->depth[c]; };
    for (std::uint32_t c = 0; c < n; ++c)
        if (s->parent[c] != kNone)
            out += "<line class=\"tree-edge\" x1=\"" + fmt(X(s->parent[c])) + "\" y1=\"" +
                   fmt(Y(s->parent[c])) + "\" x2=\"" + fmt(X(c)) + "\" y2=\"" + fmt(Y(c)) + "\"/>";
    for (std::uint32_t c = 0; c < n; ++c) {
        const bool solid = s->depth[c] % 2 == 0;
        out += "<circle class=\"tree-node " + std::string(lower ? "lower" : "upper") +
               (solid ? " solid" : " hole") + "\" cx=\"" + fmt(X(c)) + "\" cy=\"" + fmt(Y(c)) +
               "\" r=\"" + fmt(kTreeNodePx) + "\"/>";
        out += "<text class=\"tree-lab" + std::string(solid ? " solid" : "") + "\" x=\"" +
               fmt(X(c)) + "\" y=\"" + fmt(Y(c) + kTreeLabelBaselinePx) + "\">" + contour_label(c, lower) + "</text>";
    }
}

/// (a) the containment trees F_i and F_{i+1}.
std::string trees_panel(const SlabView& v) {
    std::uint32_t depth = 0;
    for (const SliceTrace* s : {v.lower, v.upper})
        if (s)
            for (std::uint32_t d : s->depth) depth = std::max(depth, d);
    const double h = kTreeTopPx + kTreeRowPx * (depth + 1);
    std::string out = "<svg class=\"panel trees\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                      fmt(kPanelPx) + "\" height=\"" + fmt(h) + "\" viewBox=\"0 0 " +
                      fmt(kPanelPx) + " " + fmt(h) + "\">";
    out += "<text class=\"lab lower\" x=\"" + fmt(kPanelPx / 4) + "\" y=\"14\">F lower</text>";
    out += "<text class=\"lab upper\" x=\"" + fmt(3 * kPanelPx / 4) + "\" y=\"14\">F upper</text>";
    draw_forest(out, v.lower, true, 0.0, kPanelPx / 2);
    draw_forest(out, v.upper, false, kPanelPx / 2, kPanelPx / 2);
    out += "</svg>";
    return figure(out, "(a) containment forests: filled = solid (even depth), hollow = hole");
}

/// (b) the overlaps the mapping stage measured, shaded, with ratios.
std::string overlaps_panel(const SlabView& v, const Box2& box, std::string& table) {
    SvgPanel p(box, "panel overlaps");
    ghosts(p, v);
    const double t = v.report->mapping.threshold;
    table = "<table class=\"overlaps\"><tr><th>pair</th><th>area</th><th>/ lower</th>"
            "<th>/ upper</th><th>related (min &gt; " + fmt(t, 3) + ")</th></tr>";
    for (const OverlapTrace& o : v.trace->overlaps) {
        const double rl = o.area / v.lower->area[o.lower], ru = o.area / v.upper->area[o.upper];
        const std::string name = contour_label(o.lower, true) + "&cap;" + contour_label(o.upper, false);
        table += "<tr><td>" + name + "</td><td>" + fmt(o.area, 4) + "</td><td>" + fmt(rl, 3) +
                 "</td><td>" + fmt(ru, 3) + "</td><td>" + (std::min(rl, ru) > t ? "yes" : "no") +
                 "</td></tr>";
        if (o.region.empty()) continue;
        std::string d;
        Box2 b;
        for (const PolygonWithHoles& poly : o.region) {
            d += p.ring_path(poly.outer);
            for (const Ring& h : poly.holes) d += p.ring_path(h);
            b.add(bounding_box(poly.outer));
        }
        p.raw("<path class=\"overlap\" d=\"" + d + "\"><title>" + name + "</title></path>");
        p.label({0.5 * (b.lo.x + b.hi.x), 0.5 * (b.lo.y + b.hi.y)}, fmt(rl, 2) + "/" + fmt(ru, 2),
                "ratio");
    }
    table += "</table>";
    return figure(p.finish(), "(b) overlaps Area(P&cap;Q) from the clipper; ratios to the lower "
                              "and to the upper polygon");
}

/// (b) raw mapping groups, one colour each; or (c) the depurated calls.
std::string groups_panel(const SlabView& v, const Box2& box, bool calls) {
    SvgPanel p(box, calls ? "panel calls" : "panel groups");
    ghosts(p, v);
    const SlabMapping& m = v.report->mapping;
    const std::size_t n = calls ? m.calls.size() : m.groups.size();
    for (std::size_t k = 0; k < n; ++k) {
        const std::vector<std::uint32_t>& lo = calls ? m.calls[k].lower : m.groups[k].lower;
        const std::vector<std::uint32_t>& up = calls ? m.calls[k].upper : m.groups[k].upper;
        const std::uint32_t colour = calls ? m.calls[k].group : static_cast<std::uint32_t>(k);
        const bool kept = calls || m.screening[k].kept();
        p.raw("<g class=\"" + std::string(calls ? "call" : "group") + (kept ? "" : " dropped") +
              "\" data-" + (calls ? "call" : "group") + "=\"" + std::to_string(k) +
              "\" style=\"fill:" + group_colour(colour) + ";stroke:" + group_colour(colour) +
              "\"><title>" + (calls ? "call " : "group ") + std::to_string(k) + ": " +
              labels_of(lo, true) + " vs " + labels_of(up, false) + "</title>");
        // A call lists plain contours (drawn as rings); a group lists polygons with holes.
        for (std::uint32_t c : lo) {
            std::size_t nr = 0;
            const std::uint32_t* ids = ring_ids(*v.lower, c, nr);
            p.raw("<path class=\"side lower\" d=\"" +
                  (calls ? p.id_ring_path(v.lower->sub.points, ids, nr)
                         : polygon_path(p, *v.lower, c)) + "\"/>");
        }
        for (std::uint32_t c : up) {
            std::size_t nr = 0;
            const std::uint32_t* ids = ring_ids(*v.upper, c, nr);
            p.raw("<path class=\"side upper\" d=\"" +
                  (calls ? p.id_ring_path(v.upper->sub.points, ids, nr)
                         : polygon_path(p, *v.upper, c)) + "\"/>");
        }
        p.raw("</g>");
    }
    for (const SliceTrace* s : {v.lower, v.upper})
        if (s)
            for (std::uint32_t c = 0; c < contour_count(s); ++c)
                p.label(label_point(*s, c), contour_label(c, s == v.lower),
                        s == v.lower ? "lab lower" : "lab upper");
    return figure(p.finish(), calls ? "(c) depurated surfacing calls, coloured by the group "
                                      "each came from (rings: outline only)"
                                    : "(b) raw mapping groups: lower polygons filled, upper "
                                      "dashed; dropped groups faded");
}

/// Why a group was kept or dropped, in words.
std::string why(const SlabMapping& m, std::size_t k) {
    const MappingGroup& g = m.groups[k];
    const Screening& s = m.screening[k];
    const double t = m.threshold;
    const bool lower_side = !g.lower.empty();
    const std::string cover =
        s.cover == kNone ? "none" : contour_label(s.cover, !lower_side);
    switch (s.rule) {
        case ScreenRule::Solid:
            return g.lower.empty() || g.upper.empty() ? "a solid group against &Phi;: a cap"
                                                      : "a solid group: BG call";
        case ScreenRule::DiscardParents:
            return "the holes' parent solids are not in one solid group: dropped";
        case ScreenRule::TileHole:
            return "hole vs &Phi;; opposite solid " + cover + " covers " + fmt(s.coverage, 3) +
                   " &ge; 1 &minus; " + fmt(t, 3) + " of it: tiled on its own (0-/2-handle)";
        case ScreenRule::OneHandle:
            return "hole vs &Phi;; best opposite solid: " + cover + ", coverage " +
                   fmt(s.coverage, 3) + " &lt; 1 &minus; " +
                   fmt(t, 3) + ": dropped, the hole stays in its parent's call (1-handle)" +
                   (s.ambiguous ? "; ambiguous: coverage above the threshold" : "");
        case ScreenRule::Direct:
            return "holes on both sides whose parents map: BG call";
    }
    return "?";
}

/// The surfacing fallback's work in the slab: the crossings and plane
/// contacts it found among the calls as the mapping made them, and the
/// merged calls it built instead (reconstruct.hpp, CallMerge). Empty when
/// every call was built as listed above.
std::string merges_list(const SlabReport& r) {
    if (r.merges.empty() && r.crossing_pairs == 0 && r.contact_pairs == 0 && r.contact_edges == 0)
        return "";
    std::string out = "<p class=\"fallback\">Fallback: " + std::to_string(r.crossing_pairs) +
                      " crossing triangle pairs between calls of this slab, " +
                      std::to_string(r.contact_pairs) + " pairs and " + std::to_string(r.contact_edges) +
                      " unsplittable edges in contact with the slab above, as the calls were "
                      "first built; ";
    if (r.merges.empty()) return out + "no call merged.</p>";
    out += std::to_string(r.merges.size()) + (r.merges.size() == 1 ? " merged call" : " merged calls") +
           " built instead (each one BG call over the union of its calls' contours):</p>"
           "<ol class=\"merges\">";
    for (const CallMerge& m : r.merges) {
        std::string calls;
        for (std::uint32_t c : m.calls) calls += (calls.empty() ? "" : ", ") + std::to_string(c);
        out += "<li data-calls=\"" + calls + "\">calls " + calls + " &rarr; BG(" + labels_of(m.lower, true) +
               ", " + labels_of(m.upper, false) + ")</li>";
    }
    return out + "</ol>";
}

/// (c) the screening table, the list of calls and the fallback's merges; the events.
std::string decisions(const SlabView& v) {
    const SlabMapping& m = v.report->mapping;
    std::string out = "<table class=\"screening\"><tr><th>group</th><th>lower</th><th>upper</th>"
                      "<th>kind</th><th>rule</th><th>why</th></tr>";
    for (std::size_t k = 0; k < m.groups.size(); ++k) {
        const MappingGroup& g = m.groups[k];
        out += "<tr class=\"" + std::string(m.screening[k].kept() ? "kept" : "dropped") +
               "\"><td><span class=\"swatch\" style=\"background:" +
               group_colour(static_cast<std::uint32_t>(k)) + "\"></span>" + std::to_string(k) +
               "</td><td>" + labels_of(g.lower, true) + "</td><td>" + labels_of(g.upper, false) +
               "</td><td>" + (g.holes ? "holes" : "solids") + "</td><td>" +
               escape_html(screen_rule_name(m.screening[k].rule)) + "</td><td>" + why(m, k) +
               "</td></tr>";
    }
    out += "</table><ol class=\"calls\" start=\"0\">";
    for (const SurfacingCall& c : m.calls)
        out += std::string("<li>") + (c.cap() ? "cap(" : "BG(") + labels_of(c.lower, true) + ", " +
               labels_of(c.upper, false) + ") &mdash; group " + std::to_string(c.group) +
               ", level " + std::to_string(c.level) + "</li>";
    out += "</ol>";
    out += merges_list(*v.report);
    out += "<ul class=\"events\">";
    for (const TopoEvent& e : m.events) {
        const int h = event_handle(e.kind);
        out += std::string("<li class=\"event\" data-kind=\"") + event_kind_name(e.kind) + "\">" +
               event_kind_name(e.kind) + " " + labels_of(e.lower, true) + " &rarr; " +
               labels_of(e.upper, false) +
               (h >= 0 ? " (adds a " + std::to_string(h) + "-handle)" : std::string(" (no event)")) +
               "</li>";
    }
    if (m.events.empty()) out += "<li>no events</li>";
    out += "</ul>";
    return out;
}

/// (d) one slice's conforming DT with Steiner / interior points and the Voronoi dual.
std::string dt_panel(const SliceTrace* s, bool lower, const Box2& box, const ReportOptions& o) {
    if (!s) return "";
    const std::string which = lower ? "lower" : "upper";
    if (s->sub.points.size() > o.max_dt_vertices)
        return "<p class=\"skipped\">DT of the " + which + " slice not drawn: " +
               std::to_string(s->sub.points.size()) + " vertices &gt; the limit of " +
               std::to_string(o.max_dt_vertices) + ".</p>";
    SvgPanel p(box, "panel dt " + which);
    const std::vector<Point2>& pts = s->sub.points;
    const Triangulation& dt = s->dt;
    const Voronoi vd = build_voronoi(pts, dt);
    const double diag = std::hypot(box.width(), box.height());
    std::string d;
    for (const VoronoiEdge& e : vd.edges) {
        const Point2 a = vd.vertices[e.from];
        Point2 b;
        if (e.to != kNone) {
            b = vd.vertices[e.to];
        } else {
            const double len = std::hypot(e.direction.x, e.direction.y);
            if (!(len > 0.0)) continue;
            const double f = kRayLengthDiagonals * diag / len;
            b = {a.x + f * e.direction.x, a.y + f * e.direction.y};
        }
        d += "M" + p.xy(a) + "L" + p.xy(b);
    }
    p.raw("<path class=\"vor\" d=\"" + d + "\"/>");
    d.clear();
    for (std::size_t e = 0; e < dt.halfedges.size(); ++e)
        if (dt.halfedges[e] == kNone || e < dt.halfedges[e])
            d += "M" + p.xy(pts[dt.triangles[e]]) +
                 "L" + p.xy(pts[dt.triangles[next_halfedge(static_cast<HalfedgeIndex>(e))]]);
    p.raw("<path class=\"dt-edge\" d=\"" + d + "\"/>");
    d.clear();
    for (std::uint32_t c = 0; c < contour_count(s); ++c) {
        std::size_t n = 0;
        const std::uint32_t* ids = ring_ids(*s, c, n);
        d += p.id_ring_path(pts, ids, n);
    }
    p.raw("<path class=\"ring " + which + "\" d=\"" + d + "\"/>");
    std::size_t steiner = 0, interior = 0;
    for (std::uint32_t v = 0; v < pts.size(); ++v) {
        const bool is_interior = v >= s->sub.ring_point_count;
        const bool is_steiner = !is_interior && s->sub.is_steiner(v);
        steiner += is_steiner;
        interior += is_interior;
        p.dot(pts[v], is_steiner || is_interior ? kAddedDotPx : kInputDotPx,
              is_interior ? "pt interior" : is_steiner ? "pt steiner" : "pt input");
    }
    return figure(p.finish(), "(d) conforming DT of the " + which + " slice (" +
                                  std::to_string(dt.triangle_count()) + " triangles; " +
                                  std::to_string(steiner) + " Steiner points red, " +
                                  std::to_string(interior) +
                                  " interior points green), Voronoi dual dashed");
}

/// The points of a footprint in drawing order (by angle around their
/// centroid: constructed for drawing only, no decision of the algorithm).
std::vector<Point2> footprint_polygon(const TetFootprint& f) {
    std::vector<Point2> pts;
    if (f.kind == TetKind::T1) pts = {f.points[0], f.points[1], f.points[2]};
    else if (f.kind == TetKind::T2) pts = {f.points[1], f.points[2], f.points[3]};
    else pts = {f.points[0], f.points[1], f.points[2], f.points[3]};
    Point2 c{0, 0};
    for (Point2 q : pts) c = {c.x + q.x / pts.size(), c.y + q.y / pts.size()};
    std::sort(pts.begin(), pts.end(), [c](Point2 a, Point2 b) {
        return std::atan2(a.y - c.y, a.x - c.x) < std::atan2(b.y - c.y, b.x - c.x);
    });
    return pts;
}

/// (d) the footprint of the kept tetrahedra.
std::string footprint_panel(const SlabView& v, const Box2& box, const ReportOptions& o) {
    const std::vector<TetFootprint>& fp = v.trace->footprint;
    std::size_t count[3] = {0, 0, 0};
    for (const TetFootprint& f : fp) ++count[static_cast<int>(f.kind)];
    const std::string counts = "kept: " + std::to_string(count[0]) + " T1 (blue), " +
                               std::to_string(count[1]) + " T2 (red), " + std::to_string(count[2]) +
                               " T12 (green) of " + std::to_string(v.trace->tetrahedra) +
                               " tetrahedra";
    if (fp.size() > o.max_footprint)
        return "<p class=\"skipped\">Footprint not drawn: " + std::to_string(fp.size()) +
               " kept tetrahedra &gt; the limit of " + std::to_string(o.max_footprint) + "; " +
               counts + ".</p>";
    if (v.trace->tetrahedra == 0) return "<p>No BG call in this slab (caps only).</p>";
    SvgPanel p(box, "panel footprint");
    static constexpr const char* kKind[3] = {"t1", "t2", "t12"};
    // T12 first: they are the most and the largest; T1 and T2 stay visible over them.
    for (int kind : {2, 0, 1}) {
        std::string d;
        for (const TetFootprint& f : fp)
            if (static_cast<int>(f.kind) == kind) d += p.ring_path(footprint_polygon(f));
        p.raw("<path class=\"tet " + std::string(kKind[kind]) + "\" d=\"" + d + "\"/>");
    }
    ghosts(p, v);
    return figure(p.finish(), "(d) kept tetrahedra projected on the plane; " + counts);
}

}  // namespace

std::string slab_section(const SlabView& v, const ReportOptions& o) {
    const SlabReport& r = *v.report;
    const std::uint32_t nl = contour_count(v.lower), nu = contour_count(v.upper);
    std::string out = "<section class=\"slab\" id=\"slab-" + std::to_string(v.k) +
                      "\" data-lower=\"" + std::to_string(v.lower_index) + "\" data-contours=\"" +
                      std::to_string(nl + nu) + "\" data-groups=\"" +
                      std::to_string(r.mapping.groups.size()) + "\" data-calls=\"" +
                      std::to_string(r.mapping.calls.size()) + "\">";
    auto slice_name = [](const SliceTrace* s, int i) {
        return s ? "slice " + std::to_string(i) + " (z = " + fmt(s->z, 4) + ")"
                 : std::string("&Phi; (the empty slice ") + (i < 0 ? "below)" : "above)");
    };
    out += "<h2>Slab " + std::to_string(v.k) + ": " + slice_name(v.lower, v.lower_index) +
           " &rarr; " + slice_name(v.upper, v.upper_index) + "</h2>";
    out += "<p class=\"facts\">" + std::to_string(nl) + " + " + std::to_string(nu) +
           " contours; " + std::to_string(r.mapping.groups.size()) + " mapping groups, " +
           std::to_string(r.bg_calls) + " BG calls, " + std::to_string(r.cap_calls) +
           " caps; " + std::to_string(r.tetrahedra) + " tetrahedra, " +
           std::to_string(r.lateral_triangles) + " lateral and " + std::to_string(r.cap_triangles) +
           " cap triangles; removed " + std::to_string(r.removed_outside) + " outside, " +
           std::to_string(r.removed_non_solid) + " non-solid, " + std::to_string(r.removed_no_t12) +
           " without T12, " + std::to_string(r.removed_pinch) + " pinching; bridges " +
           std::to_string(r.bridges) +
           (r.slab_check.empty() ? "; slab check ok"
                                 : "; slab check: " + escape_html(r.slab_check)) +
           "</p>";
    const Box2 box = slab_box(v);
    out += "<div class=\"panels\">";
    out += contours_panel(v, box);
    out += trees_panel(v);
    std::string overlap_table;
    const bool mapped = !r.mapping.groups.empty();
    if (mapped && v.lower && v.upper) out += overlaps_panel(v, box, overlap_table);
    if (mapped) {
        out += groups_panel(v, box, false);
        out += groups_panel(v, box, true);
    }
    if (v.over_budget) {
        out += "<p class=\"skipped\">DTs and tetrahedra of this slab not drawn: the page "
               "already holds " + std::to_string(o.max_page_dt_vertices) +
               " DT vertices (ReportOptions::max_page_dt_vertices).</p>";
    } else {
        out += dt_panel(v.lower, true, box, o);
        out += dt_panel(v.upper, false, box, o);
        out += footprint_panel(v, box, o);
    }
    out += "</div>";
    if (mapped) {
        out += "<h3>(b) overlaps, (c) screening, calls and events</h3>" + overlap_table +
               decisions(v);
    } else {
        out += "<p>Method bg: no mapping groups; one BG call over all contours of both slices.</p>";
    }
    out += "</section>\n";
    return out;
}

}  // namespace cmbg::detail
