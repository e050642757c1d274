// bench_reconstruct.cpp — end-to-end `reconstruct` (cmbg::reconstruct, the
// default options: mapping groups, interior points, pinch repair, the B-Rep
// check with the self-intersection test) on
//   * synthetic stacks of about 10^5, 10^6 and 10^7 input vertices: S slices
//     of a k x k grid of smooth noisy blobs, one in three with a hole that is
//     born and dies inside the stack, one in three branching into two
//     (generated deterministically here, see make_synthetic);
//   * a real mesh (CGAL's femur.off, see fixtures/README.md) sliced at three
//     densities, or, when the mesh is not at hand, the committed stacks
//     fixtures/real/*.cnt.
// Beside each stack, the voxel route people use instead (voxel_route.hpp:
// rasterize every slice, marching tetrahedra; pixel = 1 and 1/2 mean
// contour edge) is timed on the same stack, and on the sliced femur both
// outputs are compared with the truth (Hausdorff, mean distance, IoU,
// components, genus at up to 20 mid-planes).
// Every (stack, threads) run happens in a fresh child process (this program
// re-executed with --run), so the peak resident memory (getrusage
// ru_maxrss) belongs to that one reconstruction. The child prints one line
// of figures; the parent prints the table rows: input vertices/s (wall),
// the per-stage seconds of ReconstructReport, peak RSS per input vertex
// (whole process, and minus the output mesh's own bytes), 1 vs 2 threads,
// a hash of the mesh (same for both thread counts, or the row says so), and
// growth exponents of the wall time between consecutive sizes.
//
// Environment: CMBG_BENCH_WRITE=out.ply writes the child's mesh (format
// by extension) to profile the B-Rep stage alone; CMBG_BENCH_MESH=path/to/femur.off
// (default: the committed fixtures/real/femur.off);
// CMBG_BENCH_MAX=N skips synthetic stacks above N vertices (default 10^7;
// the largest needs several GB and a minute or two).
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "voxel_route.hpp"
#include "cmbg/allocator.hpp"
#include "cmbg/compare.hpp"
#include "cmbg/io.hpp"
#include "cmbg/mesh_io.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/slice.hpp"

namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kBlobRadius = 0.33;     ///< mean outer radius in a unit grid cell
constexpr double kRadiusSwing = 0.25;    ///< relative change of the radius along z
constexpr double kWave3 = 0.07, kWave7 = 0.035;  ///< smooth boundary waves (3 and 7 lobes)
constexpr double kJitter = 0.004;        ///< per-vertex radial noise (relative)
constexpr double kHoleRadius = 0.4;      ///< hole radius relative to the blob's
constexpr double kTrunkRadius = 0.3;     ///< constant radius of a blob that branches
constexpr double kBranchRadius = 0.2;    ///< radius of each branch (absolute, cell units)
constexpr double kBranchOffset = 0.23;   ///< branch centres at +-offset in x (rings stay apart)
constexpr double kDefaultMax = 1e7;      ///< largest synthetic stack run by default

/// A synthetic size: S slices, a k x k grid of blobs, v vertices per outer ring.
struct SyntheticSize {
    int slices, grid, ring;
};

/// Sizes for about 10^5, 10^6, 10^7 input vertices (100 .. 1000 slices).
constexpr SyntheticSize kSizes[] = {{100, 3, 96}, {300, 6, 80}, {1000, 10, 87}};

/// A star-shaped smooth noisy ring around (cx, cy): simple by construction
/// (angles increase, radius > 0).
cmbg::Contour blob_ring(double cx, double cy, double r, int n, double u, double phase,
                        bench::Rng& rng) {
    cmbg::Contour c;
    c.points.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double t = kTwoPi * i / n;
        const double w = 1.0 + kWave3 * std::sin(3 * t + 4 * u + phase) +
                         kWave7 * std::sin(7 * t - 9 * u + 2 * phase) +
                         kJitter * (rng.uniform() - 0.5);
        c.points.push_back({cx + r * w * std::cos(t), cy + r * w * std::sin(t)});
    }
    return c;
}

/// The synthetic stack described at the top of the file.
cmbg::Stack make_synthetic(const SyntheticSize& sz) {
    bench::Rng rng(static_cast<std::uint64_t>(sz.slices) * 1000003u + sz.grid);
    cmbg::Stack st;
    for (int s = 0; s < sz.slices; ++s) {
        const double u = (s + 0.5) / sz.slices;
        cmbg::Slice sl;
        sl.z = u * sz.slices * 0.05;
        for (int i = 0; i < sz.grid; ++i)
            for (int j = 0; j < sz.grid; ++j) {
                const int b = i * sz.grid + j;
                const double phase = 0.7 * b;
                const int type = b % 3;
                // A branching blob keeps its radius so that both branches overlap it.
                const double r = type == 2 ? kTrunkRadius
                                           : kBlobRadius * (1.0 + kRadiusSwing *
                                                                      std::sin(kTwoPi * (1.3 * u) + phase));
                if (type == 2 && u >= 0.5) {  // a branch: two blobs above the middle
                    for (const double dx : {-kBranchOffset, kBranchOffset})
                        sl.contours.push_back(
                            blob_ring(i + dx, j, kBranchRadius, sz.ring / 2, u, phase, rng));
                    continue;
                }
                sl.contours.push_back(blob_ring(i, j, r, sz.ring, u, phase, rng));
                if (type == 1 && u > 0.25 && u < 0.75) {  // a hole in the middle of the stack
                    cmbg::Contour h = blob_ring(i, j, kHoleRadius * r, sz.ring / 2, u, -phase, rng);
                    sl.contours.push_back(std::move(h));
                }
            }
        st.slices.push_back(std::move(sl));
    }
    return st;
}

/// FNV-1a over the mesh's vertex and triangle bytes (thread-count independence).
std::uint64_t mesh_hash(const cmbg::TriangleMesh& m) {
    std::uint64_t h = 1469598103934665603ull;
    auto eat = [&h](const void* p, std::size_t n) {
        const unsigned char* b = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    };
    eat(m.vertices.data(), m.vertices.size() * sizeof(m.vertices[0]));
    eat(m.triangles.data(), m.triangles.size() * sizeof(m.triangles[0]));
    return h;
}

std::string mesh_path() {
    const char* env = std::getenv("CMBG_BENCH_MESH");
    return env ? env : "fixtures/real/femur.off";  // CGAL's femur (fixtures/README.md)
}

/// The stack of case `name`: "syn0".."syn2", "femurN" (N planes) or a .cnt path.
bool load_case(const std::string& name, cmbg::Stack& out) {
    if (name.rfind("syn", 0) == 0) {
        out = make_synthetic(kSizes[std::atoi(name.c_str() + 3)]);
        return true;
    }
    if (name.rfind("femur", 0) == 0) {
        cmbg::Result<cmbg::TriangleMesh> m = cmbg::read_mesh_file(mesh_path());
        if (!m.ok()) return false;
        cmbg::SliceOptions so;
        so.count = std::atoi(name.c_str() + 5);
        cmbg::Result<cmbg::Stack> s = cmbg::slice_mesh(m.value, so);
        if (!s.ok()) return false;
        out = std::move(s.value);
        return true;
    }
    cmbg::Result<cmbg::Stack> s = cmbg::read_cnt_file(name);
    if (!s.ok()) return false;
    out = std::move(s.value);
    return true;
}

/// Child: one reconstruction; prints "ok <figures>" or "fail <message>".
/// The allocator is set as the cmbg program sets it (allocator.hpp) unless
/// CMBG_BENCH_PLAIN_MALLOC is set (to measure what the setting buys).
int run_child(const std::string& name, unsigned threads) {
    if (!std::getenv("CMBG_BENCH_PLAIN_MALLOC")) (void)cmbg::tune_allocator_for_reconstruct();
    cmbg::Stack stack;
    if (!load_case(name, stack)) {
        std::printf("fail cannot load %s\n", name.c_str());
        return 0;
    }
    const double n = static_cast<double>(cmbg::vertex_count(stack));
    const double slices = static_cast<double>(stack.slices.size());
    const double rss_input = bench::peak_rss_bytes();
    cmbg::ReconstructOptions o;
    o.threads = threads;
    const double w0 = bench::now(), c0 = bench::cpu_now();
    cmbg::Result<cmbg::Reconstruction> r = cmbg::reconstruct(std::move(stack), o);
    const double wall = bench::now() - w0, cpu = bench::cpu_now() - c0;
    if (!r.ok()) {
        std::printf("fail %s\n", r.error.message.c_str());
        return 0;
    }
    const cmbg::TriangleMesh& m = r.value.mesh;
    const cmbg::ReconstructReport& rep = r.value.report;
    if (const char* out = std::getenv("CMBG_BENCH_WRITE"))  // the mesh, for profiling a stage alone
        if (!cmbg::write_mesh_file(out, m).ok())
            std::fprintf(stderr, "bench_reconstruct: cannot write %s\n", out);
    const double mesh_bytes = static_cast<double>(m.vertices.size() * sizeof(m.vertices[0]) +
                                                  m.triangles.size() * sizeof(m.triangles[0]));
    std::printf("ok %.0f %.0f %.6f %.6f %.6f %.6f %.6f %.6f %.0f %.0f %.0f %d %016" PRIx64 " %zu\n", n,
                slices, wall, cpu, rep.seconds_prepare, rep.seconds_slabs, rep.seconds_assemble,
                rep.seconds_check, bench::peak_rss_bytes(), rss_input, mesh_bytes,
                rep.mesh.is_valid_solid() ? 1 : 0, mesh_hash(m), m.triangles.size());
    return 0;
}

/// Figures of one child run.
struct Run {
    bool ok = false;
    double n = 0, slices = 0, wall = 0, cpu = 0, prepare = 0, slabs = 0, assemble = 0, check = 0,
           rss = 0, rss_input = 0, mesh_bytes = 0, triangles = 0;
    int valid = 0;
    std::string hash, message;
};

/// Re-executes this program for one (case, threads) run and parses its line.
Run spawn(const std::string& self, const std::string& name, unsigned threads) {
    Run r;
    const std::string cmd = "'" + self + "' --run '" + name + "' " + std::to_string(threads);
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) {
        r.message = "popen failed";
        return r;
    }
    char line[1024] = {0};
    if (!std::fgets(line, sizeof line, p)) line[0] = 0;
    pclose(p);
    char hash[32] = {0};
    if (std::strncmp(line, "ok ", 3) == 0 &&
        std::sscanf(line + 3, "%lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %d %31s %lf", &r.n,
                    &r.slices, &r.wall, &r.cpu, &r.prepare, &r.slabs, &r.assemble, &r.check,
                    &r.rss, &r.rss_input, &r.mesh_bytes, &r.valid, hash, &r.triangles) == 14) {
        r.ok = true;
        r.hash = hash;
    } else {
        r.message = line;
        while (!r.message.empty() && r.message.back() == '\n') r.message.pop_back();
    }
    return r;
}

/// Rows of one case at 1 and 2 threads; returns the 2-thread run (and the
/// 1-thread one in *one_out).
Run measure(const std::string& self, const std::string& family, const std::string& name,
            Run* one_out = nullptr) {
    const Run one = spawn(self, name, 1), two = spawn(self, name, 2);
    if (one_out) *one_out = one;
    if (!one.ok || !two.ok) {
        bench::row("reconstruct", family + " " + name, 0, "failed", 0,
                   one.ok ? two.message : one.message);
        return two;
    }
    const std::string what = family + " (" + std::to_string(static_cast<long>(one.slices)) +
                             " slices)";
    const double n = two.n;
    bench::row("reconstruct", what, n, "input vertices/s, 2 threads", n / two.wall, "wall");
    bench::row("reconstruct", what, n, "input vertices/s, 1 thread", n / one.wall, "wall");
    bench::row("reconstruct", what, n, "speedup 2 vs 1 threads", one.wall / two.wall,
               two.hash == one.hash ? "same mesh bytes" : "MESH DIFFERS");
    for (const Run* r : {&one, &two}) {
        const std::string t = r == &one ? "1 thread" : "2 threads";
        char note[160];
        std::snprintf(note, sizeof note, "prepare %.3g, slabs %.3g, assemble %.3g, check %.3g",
                      r->prepare, r->slabs, r->assemble, r->check);
        bench::row("reconstruct", what, n, "seconds, " + t, r->wall, note);
    }
    bench::row("reconstruct", what, n, "cpu seconds, 1 thread", one.cpu);
    bench::row("reconstruct", what, n, "cpu seconds, 2 threads", two.cpu, "both threads' time");
    bench::row("reconstruct", what, n, "input vertices per cpu second, 1 thread", n / one.cpu,
               "load-independent throughput");
    char note[96];
    std::snprintf(note, sizeof note, "peak %.0f MB; minus mesh: %.0f B/vertex", two.rss / 1e6,
                  (two.rss - two.mesh_bytes) / n);
    bench::row("reconstruct", what, n, "peak RSS bytes/input vertex, 2 threads", two.rss / n, note);
    bench::row("reconstruct", what, n, "peak RSS bytes/input vertex, 1 thread", one.rss / n);
    if (!two.valid) bench::row("reconstruct", what, n, "valid solid", 0, "NOT a valid solid");
    return two;
}

/// Fidelity of a mesh against the truth at up to kFidelityPlanes mid-planes
/// between the stack's slices: Hausdorff and mean distance over the truth's
/// diagonal, mean IoU, topology matches, components and genus.
void fidelity_row(const std::string& stage, const std::string& what, double n,
                  const std::string& label, const cmbg::TriangleMesh& mesh,
                  const cmbg::TriangleMesh& truth, const cmbg::Stack& stack) {
    constexpr std::size_t kFidelityPlanes = 20;
    std::vector<double> heights;
    const std::size_t gaps = stack.slices.size() > 1 ? stack.slices.size() - 1 : 0;
    for (std::size_t k = 0; k < gaps; k += std::max<std::size_t>(1, gaps / kFidelityPlanes))
        heights.push_back(0.5 * (stack.slices[k].z + stack.slices[k + 1].z));
    cmbg::CompareOptions co;
    co.self_intersections = false;
    const cmbg::Result<cmbg::ComparisonReport> c = cmbg::compare(mesh, truth, heights, co);
    if (!c.ok()) {
        bench::row(stage, what, n, "fidelity, " + label, 0, c.error.message);
        return;
    }
    char note[200];
    std::snprintf(note, sizeof note,
                  "mean distance %.2e, mean IoU %.4f, topology %u/%zu planes, %u components, genus %d (truth %u, %d)",
                  c.value.mean_distance, c.value.mean_iou, c.value.topology_matches, c.value.planes.size(),
                  c.value.recon.components, c.value.recon.genus, c.value.truth.components, c.value.truth.genus);
    bench::row(stage, what, n, "fidelity, " + label + ": Hausdorff / diagonal", c.value.hausdorff, note);
}

/// The voxel route (voxel_route.hpp) on the same stack at pixel sizes of
/// 1 and 1/2 mean contour edge: CPU seconds (one thread, best of runs),
/// output size, whether the result is a closed oriented manifold, and the
/// ratio to cmbg's one-thread CPU seconds.
void voxel_rows(const std::string& name, const std::string& what, const Run& cmbg_one) {
    cmbg::Stack stack;
    if (!cmbg_one.ok || !load_case(name, stack)) return;
    const double n = static_cast<double>(cmbg::vertex_count(stack));
    // With the truth at hand (the sliced femur), both outputs are compared with it.
    cmbg::Result<cmbg::TriangleMesh> truth_mesh;
    const cmbg::TriangleMesh* truth = nullptr;
    if (name.rfind("femur", 0) == 0) {
        truth_mesh = cmbg::read_mesh_file(mesh_path());
        if (truth_mesh.ok()) truth = &truth_mesh.value;
    }
    if (truth) {
        cmbg::ReconstructOptions o;
        o.threads = 1;
        cmbg::Result<cmbg::Reconstruction> r = cmbg::reconstruct(stack, o);
        if (r.ok()) fidelity_row("reconstruct", what, n, "cmbg", r.value.mesh, *truth, stack);
    }
    const double edge = bench::mean_edge_length(stack);
    for (const double f : {1.0, 0.5}) {
        bench::VoxelResult v;
        const double cpu = bench::best_cpu([&] { v = bench::voxel_route(stack, edge * f); }, 2);
        cmbg::CheckOptions co;
        co.self_intersections = false;  // marching tetrahedra's surface is embedded by construction
        const cmbg::MeshReport rep = cmbg::check(v.mesh, co);
        char note[200];
        std::snprintf(note, sizeof note,
                      "pixel %.3g x mean edge: %d x %d x %d voxels, %zu triangles (cmbg: %.0f), %s; "
                      "cmbg 1-thread cpu / this = %.3g",
                      f, v.nx, v.ny, v.layers, v.mesh.triangles.size(), cmbg_one.triangles,
                      rep.is_closed_manifold() && rep.is_oriented() ? "closed oriented manifold" : "NOT a closed oriented manifold",
                      cmbg_one.cpu / cpu);
        bench::row("voxel route", what, n, "cpu seconds (raster + marching tetrahedra)", cpu, note);
        if (truth) fidelity_row("voxel route", what, n, "pixel " + std::to_string(f).substr(0, 3) + " x mean edge", v.mesh, *truth, stack);
    }
}

/// Growth rows of a series of 2-thread runs.
void growth_rows(const std::string& family, const std::vector<Run>& runs) {
    for (std::size_t i = 1; i < runs.size(); ++i) {
        if (!runs[i - 1].ok || !runs[i].ok) continue;
        bench::row("reconstruct", family, runs[i].n, "growth exponent (wall, 2 threads)",
                   bench::growth(runs[i - 1].n, runs[i - 1].wall, runs[i].n, runs[i].wall),
                   "vs previous size");
    }
    for (std::size_t i = 1; i < runs.size(); ++i) {
        if (!runs[i - 1].ok || !runs[i].ok) continue;
        bench::row("reconstruct", family, runs[i].n, "growth exponent (cpu, 2 threads)",
                   bench::growth(runs[i - 1].n, runs[i - 1].cpu, runs[i].n, runs[i].cpu),
                   "vs previous size");
    }
    if (runs.size() > 2 && runs.front().ok && runs.back().ok)
        bench::row("reconstruct", family, runs.back().n, "growth exponent first..last",
                   bench::growth(runs.front().n, runs.front().wall, runs.back().n, runs.back().wall));
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 4 && std::strcmp(argv[1], "--run") == 0)
        return run_child(argv[2], static_cast<unsigned>(std::atoi(argv[3])));
    const std::string self = "/proc/self/exe";
    char buf[4096];
    const ssize_t len = readlink(self.c_str(), buf, sizeof buf - 1);
    const std::string exe = len > 0 ? std::string(buf, static_cast<std::size_t>(len)) : argv[0];
    const char* max_env = std::getenv("CMBG_BENCH_MAX");
    const double max_n = max_env ? std::atof(max_env) : kDefaultMax;

    double load[1] = {0.0};
    if (getloadavg(load, 1) == 1)
        bench::row("reconstruct", "machine", static_cast<double>(sysconf(_SC_NPROCESSORS_ONLN)),
                   "load average (1 min) at start", load[0],
                   std::getenv("CMBG_BENCH_PLAIN_MALLOC")
                       ? "n = cores; wall figures need load < cores to mean anything; default malloc"
                       : "n = cores; wall figures need load < cores to mean anything; malloc as "
                         "the cmbg program sets it (allocator.hpp)");
    std::vector<Run> syn;
    for (int i = 0; i < 3; ++i) {
        const SyntheticSize& sz = kSizes[i];
        const double approx = static_cast<double>(sz.slices) * sz.grid * sz.grid * sz.ring;
        if (approx > max_n * 1.2) {
            bench::row("reconstruct", "synthetic blobs", approx, "skipped", 0, "CMBG_BENCH_MAX");
            continue;
        }
        Run one;
        syn.push_back(measure(exe, "synthetic blobs", "syn" + std::to_string(i), &one));
        if (i < 2) voxel_rows("syn" + std::to_string(i), "synthetic blobs", one);
    }
    growth_rows("synthetic blobs", syn);

    std::vector<Run> real;
    FILE* f = std::fopen(mesh_path().c_str(), "rb");
    if (f) {
        std::fclose(f);
        for (const char* n : {"femur20", "femur100", "femur500"}) {
            Run one;
            real.push_back(measure(exe, "femur sliced", n, &one));
            voxel_rows(n, "femur sliced", one);
        }
        growth_rows("femur sliced", real);
    } else {
        for (const char* n : {"fixtures/real/pipe_z20.cnt", "fixtures/real/eight_z40.cnt",
                              "fixtures/real/femur_z20.cnt"}) {
            Run one;
            const std::string what = std::string("fixture ") + (std::strrchr(n, '/') + 1);
            real.push_back(measure(exe, what, n, &one));
            voxel_rows(n, what, one);
        }
    }
    return 0;
}
