// report_view.cpp — the whole-stack parts of the teaching report
// (report.hpp): the 3D view of the mesh (data + a hand-written canvas-2D
// script: orbit, zoom, painter's order, colour by slab or by group) and the
// Reeb graph of the stack as SVG.
//
// The slab and call of each mesh triangle are found by looking up its
// vertices: z gives the slice (exact: mesh z values are the slices' z), the
// exact (x, y) gives the contour on that slice (mesh coordinates are copies
// of the slice points), the contour gives the surfacing call of the slab.
// Flat triangles (caps) lie on one slice and get neither. O(n log n).
#include <algorithm>
#include <cmath>
#include <tuple>

#include "report_internal.hpp"

namespace cmbg::detail {
namespace {

/// Reeb graph layout (px).
constexpr double kReebWidthPx = 720.0;
constexpr double kReebRowPx = 64.0;
constexpr double kReebMarginPx = 30.0;
constexpr double kReebNodePx = 9.0;
/// Canvas size of the 3D view (px).
constexpr int kCanvasW = 720, kCanvasH = 480;
/// Decimals of the normalised mesh coordinates written into the page.
constexpr int kMeshDecimals = 4;

/// Slice index of each z value (exact), -1 if none.
struct SliceLookup {
    std::vector<std::pair<double, int>> z;
    /// Per slice: (x, y, contour) sorted.
    std::vector<std::vector<std::tuple<double, double, std::uint32_t>>> points;

    explicit SliceLookup(const ReconstructTrace& t) {
        points.resize(t.slices.size());
        for (std::size_t i = 0; i < t.slices.size(); ++i) {
            const SliceTrace& s = t.slices[i];
            z.push_back({s.z, static_cast<int>(i)});
            for (std::uint32_t v = 0; v < s.sub.points.size(); ++v)
                points[i].emplace_back(s.sub.points[v].x, s.sub.points[v].y, s.sub.contour_of[v]);
            std::sort(points[i].begin(), points[i].end());
        }
        std::sort(z.begin(), z.end());
    }
    [[nodiscard]] int slice(double zv) const {
        const auto it = std::lower_bound(z.begin(), z.end(), std::make_pair(zv, -1));
        return it != z.end() && it->first == zv ? it->second : -1;
    }
    [[nodiscard]] std::uint32_t contour(int s, Point3 p) const {
        const auto& v = points[static_cast<std::size_t>(s)];
        const auto it = std::lower_bound(v.begin(), v.end(), std::make_tuple(p.x, p.y, 0u));
        return it != v.end() && std::get<0>(*it) == p.x && std::get<1>(*it) == p.y
                   ? std::get<2>(*it)
                   : kNone;
    }
};

/// The script of the 3D view (no external code). Reads the JSON in #mesh-data.
constexpr const char* kViewerScript = R"JS(
(function () {
  var data = JSON.parse(document.getElementById('mesh-data').textContent);
  var canvas = document.getElementById('view3d');
  var ctx = canvas.getContext('2d');
  var V = data.v, T = data.t, slab = data.slab, group = data.group;
  var yaw = 0.6, pitch = 0.45, zoom = 1.0, mode = 'slab';
  function hue(k) { return (20 + 137.50776405 * k) % 360; }
  function colour(i) {
    var k = mode === 'slab' ? slab[i] : mode === 'group' ? group[i] : -1;
    if (k < 0) return [0, 0, 72];
    return [hue(k), 70, 52];
  }
  function draw() {
    var w = canvas.width, h = canvas.height, s = 0.42 * Math.min(w, h) * zoom;
    var cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
    var n = V.length / 3, P = new Float64Array(3 * n);
    for (var i = 0; i < n; i++) {
      var x = V[3 * i], y = V[3 * i + 1], z = V[3 * i + 2];
      var x1 = cy * x - sy * y, y1 = sy * x + cy * y;
      var y2 = cp * y1 - sp * z, z2 = sp * y1 + cp * z;
      P[3 * i] = w / 2 + s * x1; P[3 * i + 1] = h / 2 - s * z2; P[3 * i + 2] = y2;
    }
    var m = T.length / 3, order = new Array(m), depth = new Float64Array(m);
    for (var t = 0; t < m; t++) {
      order[t] = t;
      depth[t] = P[3 * T[3 * t] + 2] + P[3 * T[3 * t + 1] + 2] + P[3 * T[3 * t + 2] + 2];
    }
    order.sort(function (a, b) { return depth[b] - depth[a] || a - b; });
    ctx.fillStyle = '#fafafa'; ctx.fillRect(0, 0, w, h);
    for (var k = 0; k < m; k++) {
      var f = order[k], a = 3 * T[3 * f], b = 3 * T[3 * f + 1], c = 3 * T[3 * f + 2];
      var ux = P[b] - P[a], uy = P[b + 1] - P[a + 1], uz = P[b + 2] - P[a + 2];
      var vx = P[c] - P[a], vy = P[c + 1] - P[a + 1], vz = P[c + 2] - P[a + 2];
      var nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      var len = Math.sqrt(nx * nx + ny * ny + nz * nz) || 1;
      var light = 0.35 + 0.65 * Math.abs((0.3 * nx - 0.5 * ny + 0.8 * nz) / (1.0 * len));
      var col = colour(f);
      var fill = 'hsl(' + col[0].toFixed(1) + ',' + col[1] + '%,' + (col[2] * light).toFixed(1) + '%)';
      ctx.fillStyle = fill; ctx.strokeStyle = fill;
      ctx.beginPath(); ctx.moveTo(P[a], P[a + 1]); ctx.lineTo(P[b], P[b + 1]); ctx.lineTo(P[c], P[c + 1]);
      ctx.closePath(); ctx.fill(); ctx.stroke();
    }
  }
  var dragging = false, lx = 0, ly = 0;
  canvas.addEventListener('mousedown', function (e) { dragging = true; lx = e.clientX; ly = e.clientY; });
  window.addEventListener('mouseup', function () { dragging = false; });
  window.addEventListener('mousemove', function (e) {
    if (!dragging) return;
    yaw += 0.01 * (e.clientX - lx); pitch += 0.01 * (e.clientY - ly);
    lx = e.clientX; ly = e.clientY; draw();
  });
  canvas.addEventListener('wheel', function (e) {
    e.preventDefault(); zoom *= e.deltaY < 0 ? 1.1 : 1 / 1.1; draw();
  }, { passive: false });
  var radios = document.querySelectorAll('input[name=colour]');
  for (var r = 0; r < radios.length; r++)
    radios[r].addEventListener('change', function (e) { mode = e.target.value; draw(); });
  draw();
  canvas.setAttribute('data-drawn', String(T.length / 3));
})();
)JS";

}  // namespace

std::string mesh_view(const Reconstruction& r, const ReconstructTrace& trace,
                      const ReportOptions& o) {
    const TriangleMesh& mesh = r.mesh;
    std::string out = "<section id=\"mesh\"><h2>The surface in 3D</h2>";
    if (mesh.triangles.size() > o.max_mesh_triangles) {
        return out + "<p class=\"skipped\">3D view not drawn: " +
               std::to_string(mesh.triangles.size()) + " triangles &gt; the limit of " +
               std::to_string(o.max_mesh_triangles) + ".</p></section>\n";
    }
    // Per slab: lower contour -> raw group of its surfacing call.
    const SliceLookup look(trace);
    std::vector<std::vector<std::uint32_t>> call_group(r.report.slabs.size());
    for (std::size_t k = 1; k + 1 < r.report.slabs.size(); ++k) {
        call_group[k].assign(trace.slices[k - 1].sub.contour_count(), 0);
        for (const SurfacingCall& c : r.report.slabs[k].mapping.calls)
            for (std::uint32_t a : c.lower) call_group[k][a] = c.group;
    }
    Box2 box;
    double zlo = 0.0, zhi = 0.0;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Point3 p = mesh.vertices[i];
        box.add(Point2{p.x, p.y});
        zlo = i ? std::min(zlo, p.z) : p.z;
        zhi = i ? std::max(zhi, p.z) : p.z;
    }
    const Point3 c{0.5 * (box.lo.x + box.hi.x), 0.5 * (box.lo.y + box.hi.y), 0.5 * (zlo + zhi)};
    double size = std::max({box.width(), box.height(), zhi - zlo});
    if (!(size > 0.0)) size = 1.0;
    std::string v = "{\"v\":[", t = "],\"t\":[", slab = "],\"slab\":[", group = "],\"group\":[";
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Point3 p = mesh.vertices[i];
        v += (i ? "," : "") + fmt((p.x - c.x) / size * 2, kMeshDecimals) + "," +
             fmt((p.y - c.y) / size * 2, kMeshDecimals) + "," +
             fmt((p.z - c.z) / size * 2, kMeshDecimals);
    }
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const auto& tri = mesh.triangles[f];
        int lo = 1 << 30, hi = -1;
        for (std::uint32_t x : tri) {
            const int s = look.slice(mesh.vertices[x].z);
            lo = std::min(lo, s);
            hi = std::max(hi, s);
        }
        long k = -1, g = -1;
        if (lo >= 0 && hi == lo + 1) {
            k = hi;
            for (std::uint32_t x : tri)
                if (look.slice(mesh.vertices[x].z) == lo) {
                    const std::uint32_t ct = look.contour(lo, mesh.vertices[x]);
                    if (ct != kNone) g = call_group[static_cast<std::size_t>(k)][ct];
                    break;
                }
        }
        const std::string sep = f ? "," : "";
        t += sep + std::to_string(tri[0]) + "," + std::to_string(tri[1]) + "," +
             std::to_string(tri[2]);
        slab += sep + std::to_string(k);
        group += sep + std::to_string(g);
    }
    out += "<p>Drag to orbit, wheel to zoom. Colour: "
           "<label><input type=\"radio\" name=\"colour\" value=\"slab\" checked=\"checked\"/> by slab</label> "
           "<label><input type=\"radio\" name=\"colour\" value=\"group\"/> by mapping group</label> "
           "<label><input type=\"radio\" name=\"colour\" value=\"plain\"/> plain</label>. "
           "Caps (flat triangles) are grey.</p>";
    out += "<canvas id=\"view3d\" width=\"" + std::to_string(kCanvasW) + "\" height=\"" +
           std::to_string(kCanvasH) + "\"></canvas>";
    out += "<script type=\"application/json\" id=\"mesh-data\">" + v + t + slab + group +
           "]}</script>";
    out += std::string("<script>") + kViewerScript + "</script></section>\n";
    return out;
}

std::string reeb_graph_svg(const ReconstructReport& report, const ReconstructTrace& trace) {
    const std::size_t n = trace.slices.size();
    const double h = 2 * kReebMarginPx + kReebRowPx * (n ? n - 1 : 0);
    // Node positions: per slice, contours ordered by the centre of their box.
    std::vector<std::vector<Point2>> at(n);
    for (std::size_t i = 0; i < n; ++i) {
        const SliceTrace& s = trace.slices[i];
        const std::uint32_t m = static_cast<std::uint32_t>(s.sub.contour_count());
        std::vector<std::pair<double, std::uint32_t>> order;
        for (std::uint32_t c = 0; c < m; ++c) {
            Box2 b;
            for (std::uint32_t k = s.sub.ring_offsets[c]; k < s.sub.ring_offsets[c + 1]; ++k)
                b.add(s.sub.points[s.sub.ring_vertices[k]]);
            order.push_back({0.5 * (b.lo.x + b.hi.x), c});
        }
        std::sort(order.begin(), order.end());
        at[i].resize(m);
        const double step = (kReebWidthPx - 2 * kReebMarginPx) / std::max(1u, m);
        for (std::uint32_t r = 0; r < m; ++r)
            at[i][order[r].second] = {kReebMarginPx + step * (r + 0.5),
                                      h - kReebMarginPx - kReebRowPx * static_cast<double>(i)};
    }
    std::string edges, marks;
    for (std::size_t k = 1; k < n; ++k) {
        const SlabMapping& m = report.slabs[k].mapping;
        for (std::size_t g = 0; g < m.groups.size(); ++g) {
            const MappingGroup& grp = m.groups[g];
            if (!m.screening[g].kept()) continue;
            for (std::uint32_t a : grp.lower)
                for (std::uint32_t b : grp.upper) {
                    const Point2 p = at[k - 1][a], q = at[k][b];
                    edges += "<line class=\"reeb-edge" + std::string(grp.holes ? " hole" : "") +
                             "\" x1=\"" + fmt(p.x) + "\" y1=\"" + fmt(p.y) + "\" x2=\"" +
                             fmt(q.x) + "\" y2=\"" + fmt(q.y) + "\"/>";
                }
        }
        for (const TopoEvent& e : m.events) {
            if (event_handle(e.kind) < 0) continue;
            Point2 c{0, 0};
            double cnt = 0;
            for (std::uint32_t a : e.lower) c = {c.x + at[k - 1][a].x, c.y + at[k - 1][a].y}, ++cnt;
            for (std::uint32_t b : e.upper) c = {c.x + at[k][b].x, c.y + at[k][b].y}, ++cnt;
            if (cnt == 0) continue;
            c = {c.x / cnt, c.y / cnt};
            if (e.lower.empty() || e.upper.empty())  // against Φ: beside the node, half a row off
                c.y += (e.lower.empty() ? 0.5 : -0.5) * kReebRowPx;
            else
                c.y = at[k][e.upper[0]].y + 0.5 * kReebRowPx;
            marks += "<text class=\"reeb-event\" x=\"" + fmt(c.x + 6) + "\" y=\"" + fmt(c.y) +
                     "\">" + event_kind_name(e.kind) + "</text>";
        }
    }
    std::string nodes;
    for (std::size_t i = 0; i < n; ++i) {
        nodes += "<text class=\"reeb-slice\" x=\"4\" y=\"" +
                 fmt(h - kReebMarginPx - kReebRowPx * static_cast<double>(i) + 4) + "\">" +
                 std::to_string(i) + "</text>";
        for (std::uint32_t c = 0; c < at[i].size(); ++c) {
            const bool solid = trace.slices[i].depth[c] % 2 == 0;
            nodes += "<g class=\"reeb-node\"><title>slice " + std::to_string(i) + ", contour " +
                     std::to_string(c) + (solid ? " (solid)" : " (hole)") + "</title><circle class=\"" +
                     std::string(solid ? "solid" : "hole") + "\" cx=\"" + fmt(at[i][c].x) +
                     "\" cy=\"" + fmt(at[i][c].y) + "\" r=\"" + fmt(kReebNodePx) + "\"/></g>";
        }
    }
    return "<section id=\"reeb\"><h2>Reeb graph of the stack</h2><p>One node per contour "
           "(rows = slices, bottom = slice 0; filled = solid, hollow = hole), one edge per pair "
           "of polygons in a kept mapping group (dashed: hole groups); events that add a handle "
           "are named.</p><svg class=\"reeb\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
           fmt(kReebWidthPx) + "\" height=\"" + fmt(h) + "\" viewBox=\"0 0 " + fmt(kReebWidthPx) +
           " " + fmt(h) + "\">" + edges + nodes + marks + "</svg></section>\n";
}

}  // namespace cmbg::detail
