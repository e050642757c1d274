// brep_report.cpp — the MeshReport summaries and its text and JSON forms
// (brep.hpp). Both forms are plain string builders with a fixed key order
// and shortest round-trip number formatting, so equal reports give equal bytes.
#include <charconv>
#include <cmath>

#include "cmbg/brep.hpp"

namespace cmbg {
namespace {

/// Shortest text that reads back to the same double; "null" when not
/// finite (JSON has no infinities; only an overflowing volume can be one).
std::string number(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[64];
    auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
    (void)ec;  // 64 bytes always suffice for a double
    return std::string(buf, p);
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }
std::string json_bool(bool b) { return b ? "true" : "false"; }

/// "[a, b, c]" of unsigned values, with ", ..." when the count exceeds the list.
template <class T>
std::string text_list(const std::vector<T>& list, std::uint64_t count) {
    std::string s = "[";
    for (std::size_t i = 0; i < list.size(); ++i) s += (i ? ", " : "") + std::to_string(list[i]);
    if (count > list.size()) s += list.empty() ? "..." : ", ...";
    return s + "]";
}

/// JSON array of unsigned values.
template <class T>
std::string json_list(const std::vector<T>& list) {
    std::string s = "[";
    for (std::size_t i = 0; i < list.size(); ++i) s += (i ? "," : "") + std::to_string(list[i]);
    return s + "]";
}

}  // namespace

bool MeshReport::is_closed_manifold() const {
    return invalid_triangles == 0 && boundary_edges == 0 && nonmanifold_edges == 0 &&
           pinched_vertices == 0;
}

bool MeshReport::is_valid_solid() const {
    return is_closed_manifold() && is_oriented() && degenerate_triangles == 0 && volume > 0.0 &&
           triangles > 0 && self_intersections.intersecting_pairs == 0;
}

std::string to_text(const MeshReport& r) {
    std::string s;
    s += "mesh: " + std::to_string(r.vertices) + " vertices, " + std::to_string(r.triangles) +
         " triangles, " + std::to_string(r.edges) + " edges\n";
    s += "closed manifold: " + yes_no(r.is_closed_manifold()) + "; oriented: " +
         yes_no(r.is_oriented()) + "; valid solid: " + yes_no(r.is_valid_solid()) + "\n";
    s += "signed volume: " + number(r.volume) + "\n";
    s += "boundary: " + std::to_string(r.boundary_edges) + " edges in " +
         std::to_string(r.boundary_loops.size()) + " loop(s)";
    if (!r.boundary_loops.empty()) s += " of lengths " + text_list(r.boundary_loops, r.boundary_loops.size());
    s += "\n";
    s += "non-manifold edges (> 2 faces): " + std::to_string(r.nonmanifold_edges);
    if (r.nonmanifold_edges) {
        s += " [";
        for (std::size_t i = 0; i < r.first_nonmanifold_edges.size(); ++i)
            s += (i ? ", " : "") + std::to_string(r.first_nonmanifold_edges[i][0]) + "-" +
                 std::to_string(r.first_nonmanifold_edges[i][1]);
        s += r.nonmanifold_edges > r.first_nonmanifold_edges.size() ? ", ...]" : "]";
    }
    s += "\n";
    s += "pinched vertices (> 1 fan): " + std::to_string(r.pinched_vertices);
    if (r.pinched_vertices) s += " " + text_list(r.first_pinched, r.pinched_vertices);
    s += "\n";
    s += "inconsistently oriented edges: " + std::to_string(r.inconsistent_edges) + "\n";
    s += "degenerate triangles: " + std::to_string(r.degenerate_triangles);
    if (r.degenerate_triangles) s += " " + text_list(r.first_degenerate, r.degenerate_triangles);
    s += "\n";
    if (r.invalid_triangles)
        s += "invalid triangles (index out of range): " + std::to_string(r.invalid_triangles) + "\n";
    s += "unused vertices: " + std::to_string(r.unused_vertices) +
         "; coincident vertices: " + std::to_string(r.coincident_vertices) + "\n";
    const SelfIntersectionReport& si = r.self_intersections;
    if (si.computed) {
        s += "self-intersecting triangle pairs: " + std::to_string(si.intersecting_pairs) + " (of " +
             std::to_string(si.candidate_pairs) + " candidates)";
        for (std::size_t i = 0; i < si.first_pairs.size(); ++i)
            s += (i ? ", " : " [") + std::to_string(si.first_pairs[i].first) + "/" +
                 std::to_string(si.first_pairs[i].second);
        if (!si.first_pairs.empty()) s += si.intersecting_pairs > si.first_pairs.size() ? ", ...]" : "]";
        s += "\n";
    } else {
        s += "self-intersections: not tested\n";
    }
    s += "components: " + std::to_string(r.components.size()) + "\n";
    for (std::size_t i = 0; i < r.components.size(); ++i) {
        const ComponentInfo& c = r.components[i];
        s += "  " + std::to_string(i) + ": " + std::to_string(c.faces) + " faces, " +
             std::to_string(c.edges) + " edges, " + std::to_string(c.vertices) +
             " vertices, euler " + std::to_string(c.euler) + ", genus " +
             (c.genus >= 0 ? std::to_string(c.genus) : std::string("n/a")) + ", volume " +
             number(c.volume) + (c.closed ? "" : ", open") + (c.manifold ? "" : ", non-manifold") +
             (c.oriented ? "" : ", inconsistent orientation") +
             (c.manifold && !c.orientable ? ", non-orientable" : "") + "\n";
    }
    return s;
}

std::string to_json(const RepairReport& r) {
    return "{\"edges_split\":" + std::to_string(r.edges_split) +
           ",\"edges_unpaired\":" + std::to_string(r.edges_unpaired) +
           ",\"edges_split_across_voids\":" + std::to_string(r.edges_split_across_voids) +
           ",\"vertices_split\":" + std::to_string(r.vertices_split) +
           ",\"vertices_added\":" + std::to_string(r.vertices_added) +
           ",\"first_split_vertices\":" + json_list(r.first_split_vertices) + "}";
}

std::string to_json(const MeshReport& r) {
    std::string s = "{";
    auto field = [&s](const char* key, const std::string& value) {
        if (s.size() > 1) s += ",";
        s += "\"";
        s += key;
        s += "\":" + value;
    };
    field("vertices", std::to_string(r.vertices));
    field("triangles", std::to_string(r.triangles));
    field("edges", std::to_string(r.edges));
    field("closed_manifold", json_bool(r.is_closed_manifold()));
    field("oriented", json_bool(r.is_oriented()));
    field("valid_solid", json_bool(r.is_valid_solid()));
    field("volume", number(r.volume));
    field("boundary_edges", std::to_string(r.boundary_edges));
    field("boundary_loops", json_list(r.boundary_loops));
    field("nonmanifold_edges", std::to_string(r.nonmanifold_edges));
    std::string edges = "[";
    for (std::size_t i = 0; i < r.first_nonmanifold_edges.size(); ++i)
        edges += std::string(i ? "," : "") + "[" + std::to_string(r.first_nonmanifold_edges[i][0]) +
                 "," + std::to_string(r.first_nonmanifold_edges[i][1]) + "]";
    field("first_nonmanifold_edges", edges + "]");
    field("pinched_vertices", std::to_string(r.pinched_vertices));
    field("first_pinched_vertices", json_list(r.first_pinched));
    field("inconsistent_edges", std::to_string(r.inconsistent_edges));
    field("degenerate_triangles", std::to_string(r.degenerate_triangles));
    field("first_degenerate_triangles", json_list(r.first_degenerate));
    field("invalid_triangles", std::to_string(r.invalid_triangles));
    field("unused_vertices", std::to_string(r.unused_vertices));
    field("coincident_vertices", std::to_string(r.coincident_vertices));
    const SelfIntersectionReport& si = r.self_intersections;
    std::string pairs = "[";
    for (std::size_t i = 0; i < si.first_pairs.size(); ++i)
        pairs += std::string(i ? "," : "") + "[" + std::to_string(si.first_pairs[i].first) + "," +
                 std::to_string(si.first_pairs[i].second) + "]";
    field("self_intersections",
          std::string("{\"computed\":") + json_bool(si.computed) +
              ",\"candidate_pairs\":" + std::to_string(si.candidate_pairs) +
              ",\"intersecting_pairs\":" + std::to_string(si.intersecting_pairs) +
              ",\"first_pairs\":" + pairs + "]}");
    std::string comps = "[";
    for (std::size_t i = 0; i < r.components.size(); ++i) {
        const ComponentInfo& c = r.components[i];
        comps += std::string(i ? "," : "") + "{\"first_face\":" + std::to_string(c.first_face) +
                 ",\"faces\":" + std::to_string(c.faces) + ",\"edges\":" + std::to_string(c.edges) +
                 ",\"vertices\":" + std::to_string(c.vertices) +
                 ",\"euler\":" + std::to_string(c.euler) + ",\"closed\":" + json_bool(c.closed) +
                 ",\"manifold\":" + json_bool(c.manifold) + ",\"oriented\":" + json_bool(c.oriented) +
                 ",\"orientable\":" + json_bool(c.orientable) +
                 ",\"genus\":" + (c.genus >= 0 ? std::to_string(c.genus) : std::string("null")) +
                 ",\"volume\":" + number(c.volume) + "}";
    }
    field("components", comps + "]");
    return s + "}";
}

}  // namespace cmbg
