// report_page.cpp — assembly of the teaching report page (report.hpp): the
// style sheet, the summary, the per-slab sections, the 3D view, the Reeb
// graph, the check() summary (step (e)) and the timings; and the page
// checker the tests call.
#include <cassert>
#include <cctype>

#include "report_internal.hpp"

namespace cmbg {
namespace {

constexpr const char* kStyle = R"CSS(
body { font: 14px/1.4 sans-serif; margin: 1em 2em; color: #222; background: #fff; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 1.6em; } h3 { font-size: 1em; }
section.slab { border-top: 2px solid #ccc; }
.panels { display: flex; flex-wrap: wrap; gap: 10px; }
figure { margin: 0; width: 360px; }
figcaption { font-size: 12px; color: #555; }
svg.panel { background: #fcfcfc; border: 1px solid #ddd; }
svg text { font: 11px sans-serif; }
.contour { fill: none; stroke-width: 1.6; }
.contour.lower { stroke: #1f5fbf; } .contour.upper { stroke: #c8321e; }
.contour.hole { stroke-dasharray: 5 3; }
.lab { font-weight: bold; text-anchor: middle; }
text.lab.lower { fill: #1f5fbf; } text.lab.upper { fill: #c8321e; }
.lab.lower { transform: translate(0, -4px); } .lab.upper { transform: translate(0, 12px); }
.ghost { fill: none; stroke: #999; stroke-width: 0.8; }
.ghost.upper { stroke-dasharray: 3 2; }
.overlap { fill: #8a4fc0; fill-opacity: 0.45; fill-rule: evenodd; stroke: #5b2d86; stroke-width: 0.6; }
text.ratio { fill: #3a1a5a; text-anchor: middle; font-size: 10px; }
g.group .side, g.call .side { fill-rule: evenodd; stroke-width: 1.6; }
g.group .side.lower { fill-opacity: 0.4; }
g.group .side.upper { fill: none; stroke-dasharray: 5 3; stroke-width: 2.2; }
g.group.dropped { opacity: 0.3; }
g.call .side { fill: none; stroke-width: 2.4; }
g.call .side.upper { stroke-dasharray: 5 3; }
.tree-edge { stroke: #777; }
.tree-node.solid.lower { fill: #1f5fbf; } .tree-node.solid.upper { fill: #c8321e; }
.tree-node.hole { fill: #fff; stroke-width: 2; }
.tree-node.hole.lower { stroke: #1f5fbf; } .tree-node.hole.upper { stroke: #c8321e; }
.tree-lab { text-anchor: middle; font-size: 10px; fill: #222; } .tree-lab.solid { fill: #fff; }
.dt-edge { fill: none; stroke: #888; stroke-width: 0.5; }
.vor { fill: none; stroke: #2a9d8f; stroke-width: 0.6; stroke-dasharray: 2 2; }
.ring { fill: none; stroke-width: 1.4; } .ring.lower { stroke: #1f5fbf; } .ring.upper { stroke: #c8321e; }
.pt.input { fill: #222; } .pt.steiner { fill: #e63946; } .pt.interior { fill: #2a9d2a; }
.tet { stroke-width: 0.3; fill-opacity: 0.35; }
.tet.t1 { fill: #1f5fbf; stroke: #1f5fbf; } .tet.t2 { fill: #c8321e; stroke: #c8321e; }
.tet.t12 { fill: #2a9d2a; stroke: #2a9d2a; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 12px; }
td, th { border: 1px solid #ccc; padding: 2px 6px; text-align: left; vertical-align: top; }
tr.dropped { color: #999; }
.swatch { display: inline-block; width: 10px; height: 10px; margin-right: 4px; }
.skipped { color: #a05000; font-style: italic; }
canvas#view3d { border: 1px solid #ccc; cursor: grab; }
svg.reeb { background: #fcfcfc; border: 1px solid #ddd; }
.reeb-edge { stroke: #444; stroke-width: 1.5; } .reeb-edge.hole { stroke-dasharray: 4 3; }
.reeb-node .solid { fill: #444; } .reeb-node .hole { fill: #fff; stroke: #444; stroke-width: 2; }
.reeb-event { fill: #a03000; font-size: 10px; } .reeb-slice { fill: #888; }
pre { background: #f6f6f6; padding: 0.6em; }
)CSS";

/// Elements whose content the checker does not parse.
bool raw_text(const std::string& name) { return name == "script" || name == "style"; }

/// HTML void elements (never closed).
bool void_element(const std::string& name) {
    for (const char* v : {"meta", "br", "hr", "img", "input", "link", "col", "wbr", "source"})
        if (name == v) return true;
    return false;
}

std::string lower_case(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

std::string report_html(const Reconstruction& r, const ReconstructTrace& trace,
                        const ReportOptions& o) {
    const ReconstructReport& rep = r.report;
    assert(trace.slices.size() + 1 == rep.slabs.size() && trace.slabs.size() == rep.slabs.size());
    const int n = static_cast<int>(trace.slices.size());
    std::string page = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"/><title>" +
                       detail::escape_html(o.title) + "</title><style>" + kStyle +
                       "</style></head><body>\n";
    page += "<h1>" + detail::escape_html(o.title) + "</h1>";
    if (!o.subtitle.empty()) page += "<p>" + detail::escape_html(o.subtitle) + "</p>";
    std::size_t contours = 0, steiner = 0;
    for (const SliceTrace& s : trace.slices) {
        contours += s.sub.contour_count();
        steiner += s.sub.steiner_count();
    }
    page += "<p class=\"summary\">" + std::to_string(n) + " slices, " + std::to_string(contours) +
            " contours, " + std::to_string(steiner) + " Steiner points, " +
            std::to_string(rep.resampled_points) + " points on long edges, " +
            std::to_string(rep.input_repairs.size()) + " input repairs; " +
            std::to_string(r.mesh.vertices.size()) + " mesh vertices, " +
            std::to_string(r.mesh.triangles.size()) + " triangles.</p>";
    page += "<p>The paper's steps: (a) orientation and containment forests, (b) mapping groups "
            "from region overlaps, (c) their post-processing (screening and depuration), (d) one "
            "Boissonnat&ndash;Geiger call per surfacing call, (e) the B-Rep check. Each slab below "
            "shows (a)&ndash;(d); slab k lies between slice k&minus;1 and slice k, the first and "
            "last against the empty slice &Phi;. In each slab the lower slice's contours are "
            "lettered, the upper slice's numbered, as in the paper's figures.</p>\n";
    page += "<nav><p>Slabs: ";
    for (int k = 0; k <= n; ++k) {
        if (o.slab != kAllSlabs && o.slab != k - 1) continue;
        page += "<a href=\"#slab-" + std::to_string(k) + "\">" + std::to_string(k) + "</a> ";
    }
    page += "&middot; <a href=\"#mesh\">3D</a> &middot; <a href=\"#reeb\">Reeb graph</a> &middot; "
            "<a href=\"#check\">check</a></p></nav>\n";
    std::size_t drawn_dt_vertices = 0;
    for (int k = 0; k <= n; ++k) {
        if (o.slab != kAllSlabs && o.slab != k - 1) continue;
        detail::SlabView v;
        v.k = k;
        v.report = &rep.slabs[static_cast<std::size_t>(k)];
        v.trace = &trace.slabs[static_cast<std::size_t>(k)];
        v.lower = k > 0 ? &trace.slices[static_cast<std::size_t>(k - 1)] : nullptr;
        v.upper = k < n ? &trace.slices[static_cast<std::size_t>(k)] : nullptr;
        v.lower_index = k - 1;
        v.upper_index = k;
        std::size_t dt_vertices = 0;
        for (const SliceTrace* s : {v.lower, v.upper})
            if (s && s->sub.points.size() <= o.max_dt_vertices) dt_vertices += s->sub.points.size();
        v.over_budget = drawn_dt_vertices + dt_vertices > o.max_page_dt_vertices;
        if (!v.over_budget) drawn_dt_vertices += dt_vertices;
        page += detail::slab_section(v, o);
    }
    page += detail::mesh_view(r, trace, o);
    page += detail::reeb_graph_svg(rep, trace);
    page += "<section id=\"check\"><h2>(e) B-Rep check of the mesh</h2><p>pinch repairs: " +
            std::to_string(rep.pinch_repairs.total()) + "; cancelled flat caps: " +
            std::to_string(rep.cancelled_caps) + "; valid solid: " +
            (rep.mesh.is_valid_solid() ? "yes" : "no") + "</p><pre>" +
            detail::escape_html(to_text(rep.mesh)) + "</pre></section>\n";
    if (o.timings) {
        page += "<section id=\"timings\"><h2>Timings</h2><table><tr><th>stage</th><th>seconds</th></tr>";
        const std::pair<const char*, double> stages[] = {
            {"prepare (validate, forests, conforming DTs)", rep.seconds_prepare},
            {"slabs (mapping groups + BG, on threads)", rep.seconds_slabs},
            {"assemble (+ pinch repair)", rep.seconds_assemble},
            {"check", rep.seconds_check}};
        for (const auto& [name, s] : stages)
            page += std::string("<tr><td>") + name + "</td><td>" + detail::fmt(s, 4) + "</td></tr>";
        for (const SlabReport& s : rep.slabs)
            page += "<tr><td>slab " + std::to_string(s.lower + 1) + "</td><td>" +
                    detail::fmt(s.seconds, 4) + "</td></tr>";
        page += "</table></section>\n";
    }
    page += "</body></html>\n";
    return page;
}

std::string check_report_html(const std::string& page) {
    for (const char* bad : {"src=\"http", "href=\"http", "src='http", "href='http", "@import",
                            "url(http", "src=\"//", "href=\"//"})
        if (page.find(bad) != std::string::npos)
            return std::string("external reference: ") + bad;
    std::vector<std::string> open;
    std::size_t i = 0;
    while ((i = page.find('<', i)) != std::string::npos) {
        if (page.compare(i, 4, "<!--") == 0) {
            const std::size_t e = page.find("-->", i);
            if (e == std::string::npos) return "unterminated comment";
            i = e + 3;
            continue;
        }
        if (page.compare(i, 2, "<!") == 0) {  // doctype
            i = page.find('>', i);
            if (i == std::string::npos) return "unterminated <!";
            continue;
        }
        const std::size_t e = page.find('>', i);
        if (e == std::string::npos) return "unterminated tag at " + std::to_string(i);
        const bool closing = page[i + 1] == '/';
        std::size_t s = i + (closing ? 2 : 1), t = s;
        while (t < e && (std::isalnum(static_cast<unsigned char>(page[t])) || page[t] == '-')) ++t;
        const std::string name = lower_case(page.substr(s, t - s));
        if (name.empty()) return "a '<' that opens no tag at " + std::to_string(i);
        const bool self_closed = page[e - 1] == '/';
        if (closing) {
            if (open.empty() || open.back() != name)
                return "</" + name + "> at " + std::to_string(i) + " closes " +
                       (open.empty() ? std::string("nothing") : "<" + open.back() + ">");
            open.pop_back();
            i = e + 1;
            continue;
        }
        i = e + 1;
        if (self_closed || void_element(name)) continue;
        if (raw_text(name)) {
            const std::size_t end = page.find("</" + name + ">", i);
            if (end == std::string::npos) return "<" + name + "> not closed";
            i = end + name.size() + 3;
            continue;
        }
        open.push_back(name);
    }
    if (!open.empty()) return "<" + open.back() + "> not closed";
    return "";
}

}  // namespace cmbg
