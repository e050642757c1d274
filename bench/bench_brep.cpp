// bench_brep.cpp — cost of the B-Rep stage on torus meshes of 10^4 .. 10^6
// triangles: check() without and with the self-intersection test, the
// self-intersection test alone (time, and its buffers' bytes per triangle
// at their largest), repair_pinches on a clean mesh, and a binary PLY / STL
// write + read. Growth exponents between consecutive sizes should stay near
// 1 (the stage is O(n log n)). With mesh file arguments (e.g. a
// reconstruction written by CMBG_BENCH_WRITE=... bench_reconstruct --run
// syn1 1), only the self-intersection rows for those meshes, at 1 and 2
// threads.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../src/brep_check_internal.hpp"
#include "../src/brep_internal.hpp"
#include "bench_util.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/mesh_io.hpp"

namespace {

/// Torus of n x m quads split in two triangles each (2 n m triangles), outward.
cmbg::TriangleMesh torus(std::uint32_t n, std::uint32_t m) {
    cmbg::TriangleMesh t;
    const double kTwoPi = 6.283185307179586, R = 2.0, r = 0.75;
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < m; ++j) {
            const double phi = kTwoPi * i / n, theta = kTwoPi * j / m;
            t.vertices.push_back({(R + r * std::cos(theta)) * std::cos(phi),
                                  (R + r * std::cos(theta)) * std::sin(phi), r * std::sin(theta)});
        }
    auto id = [&](std::uint32_t i, std::uint32_t j) { return (i % n) * m + (j % m); };
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < m; ++j) {
            t.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            t.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return t;
}

/// Rows of the self-intersection test on `mesh` (case `what`) at 1 and 2
/// threads: seconds, and the test's own buffers at their largest, in bytes
/// per triangle (the mesh itself not counted). False if the mesh is not clean.
bool self_intersection_rows(const std::string& what, const cmbg::TriangleMesh& mesh) {
    const double n = static_cast<double>(mesh.triangles.size());
    bool ok = true;
    for (const unsigned threads : {1u, 2u}) {
        cmbg::detail::SelfIntersectionStats st;
        const double t = bench::best_time([&] {
            const cmbg::SelfIntersectionReport r = cmbg::detail::find_self_intersections(mesh, threads, cmbg::detail::kSelfIntersectionBandEntries, &st);
            ok = ok && r.intersecting_pairs == 0;
        });
        const std::string th = threads == 1 ? ", 1 thread" : ", 2 threads";
        bench::row("brep", what + ": self-intersection" + th, n, "seconds", t);
        char note[160];
        std::snprintf(note, sizeof note, "%zu bands on axis %d, %.2f entries/triangle, largest band %zu entries, lists %.1f B/triangle",
                      st.bands, st.band_axis, static_cast<double>(st.entries) / n, st.peak_entries,
                      static_cast<double>(st.list_bytes) / n);
        bench::row("brep", what + ": self-intersection" + th, n, "buffer bytes/triangle",
                   static_cast<double>(st.peak_bytes) / n, note);
    }
    return ok;
}

/// Rows of the pipeline's check with its pinch repair on `mesh` (case
/// `what`), 1 thread: seconds of the topology pass with its defects plus
/// the local plan and report update, and of the plan and update alone;
/// then the mesh is repaired and the updated report is compared with a
/// second topology pass. False if they differ.
bool repair_rows(const std::string& what, cmbg::TriangleMesh& mesh) {
    namespace d = cmbg::detail;
    const double n = static_cast<double>(mesh.triangles.size());
    d::TopologyDefects defects;
    cmbg::MeshReport before, rep;
    d::PinchPlan plan;
    bool exact = false;
    const double t_all = bench::best_time([&] {
        before = d::check_topology(mesh, 1, &defects);
        rep = before;
        plan = d::plan_pinch_repair(mesh, defects.candidates);
        exact = d::update_report_after_repair(rep, defects, plan);
    });
    const double t_local = bench::best_time([&] {
        rep = before;
        plan = d::plan_pinch_repair(mesh, defects.candidates);
        exact = d::update_report_after_repair(rep, defects, plan);
    });
    char note[200];
    std::snprintf(note, sizeof note, "%u pinched, %u non-manifold edges, %zu candidates, %u split (+%u vertices), report %s",
                  before.pinched_vertices, before.nonmanifold_edges, defects.candidates.vertices.size(),
                  plan.report.vertices_split, plan.report.vertices_added, exact ? "updated" : "checked again");
    bench::row("brep", what + ": topology + local pinch repair, 1 thread", n, "seconds", t_all, note);
    bench::row("brep", what + ": local pinch repair (plan + report update)", n, "seconds", t_local, note);
    d::apply_pinch_repair(mesh, plan);
    const cmbg::MeshReport again = d::check_topology(mesh, 1);
    if (!exact) rep = again;
    bench::row("brep", what + ": peak RSS after the repair rows", n, "MiB",
               bench::peak_rss_bytes() / (1024.0 * 1024.0));
    return cmbg::to_json(rep) == cmbg::to_json(again);
}

struct Series {
    std::string what;
    std::vector<double> n, t;
};

}  // namespace

int main(int argc, char** argv) {
    if (argc > 1) {
        for (int i = 1; i < argc; ++i) {
            cmbg::Result<cmbg::TriangleMesh> m = cmbg::read_mesh_file(argv[i]);
            if (!m.ok() || !repair_rows(argv[i], m.value) || !self_intersection_rows(argv[i], m.value)) {
                bench::row("brep", std::string(argv[i]) + ": RESULT CHECK FAILED", 0, "ok", 0.0,
                           m.ok() ? "updated report differs, or not clean" : m.error.message);
                return 1;
            }
        }
        return 0;
    }
    // (n, m) with 2 n m = 10^4, 10^5, 10^6 triangles (m = n / 2).
    const std::uint32_t sizes[][2] = {{100, 50}, {317, 158}, {1000, 500}};
    Series s_check{"check (no self-intersection)", {}, {}};
    Series s_full{"check (with self-intersection)", {}, {}};
    Series s_si{"self-intersection", {}, {}};
    Series s_rep{"repair_pinches (clean)", {}, {}};
    Series s_io{"ply binary write+read", {}, {}};
    Series s_stl{"stl write+read (merge)", {}, {}};
    for (const auto& nm : sizes) {
        const cmbg::TriangleMesh mesh = torus(nm[0], nm[1]);
        const double n = static_cast<double>(mesh.triangles.size());
        cmbg::CheckOptions fast;
        fast.self_intersections = false;
        bool ok = true;
        std::uint64_t candidates = 0;
        auto add = [&](Series& s, double t) {
            s.n.push_back(n);
            s.t.push_back(t);
            bench::row("brep", "torus: " + s.what, n, "seconds", t);
        };
        add(s_check, bench::best_time([&] { ok = ok && cmbg::check(mesh, fast).is_closed_manifold(); }));
        add(s_full, bench::best_time([&] { ok = ok && cmbg::check(mesh).is_valid_solid(); }));
        add(s_si, bench::best_time([&] {
                const cmbg::SelfIntersectionReport r = cmbg::find_self_intersections(mesh);
                candidates = r.candidate_pairs;
                ok = ok && r.intersecting_pairs == 0;
            }));
        bench::row("brep", "torus: self-intersection", n, "candidate pairs per triangle",
                   static_cast<double>(candidates) / n);
        if (!self_intersection_rows("torus", mesh)) ok = false;
        add(s_rep, bench::best_time([&] {
                cmbg::TriangleMesh copy = mesh;
                ok = ok && cmbg::repair_pinches(copy).total() == 0;
            }));
        add(s_io, bench::best_time([&] {
                const cmbg::Result<cmbg::TriangleMesh> r = cmbg::read_ply(cmbg::write_ply(mesh));
                ok = ok && r.ok() && r.value.triangles.size() == mesh.triangles.size();
            }));
        add(s_stl, bench::best_time([&] {
                const cmbg::Result<cmbg::TriangleMesh> r = cmbg::read_stl(cmbg::write_stl(mesh));
                ok = ok && r.ok() && r.value.vertices.size() == mesh.vertices.size();
            }));
        if (!ok) {
            bench::row("brep", "torus: RESULT CHECK FAILED", n, "ok", 0.0, "a torus must pass");
            return 1;
        }
    }
    for (const Series* s : {&s_check, &s_full, &s_si, &s_rep, &s_io, &s_stl})
        for (std::size_t i = 1; i < s->n.size(); ++i)
            bench::row("brep", "torus: " + s->what, s->n[i], "growth exponent",
                       bench::growth(s->n[i - 1], s->t[i - 1], s->n[i], s->t[i]),
                       "vs n = " + std::to_string(static_cast<long>(s->n[i - 1])));
    bench::row("brep", "torus: peak RSS", 1e6, "MiB", bench::peak_rss_bytes() / (1024.0 * 1024.0));
    return 0;
}
