// bench_fidelity.cpp — the fidelity table of docs/FIDELITY.md: real meshes
// (fixtures/real/*.off, CGAL's CC0 data) sliced at N = 20, 40, 80 along z
// (the femur also at 100, 150, 300, 350 and 500, where the surfacing fallback
// and the plane settling matter),
// reconstructed by contour-map-BG and by direct BG, and compared with the
// mesh at the N - 1 mid-planes (compare.hpp).
//
//   build/bench/bench_fidelity            bench rows (| stage | case | n | metric | value | note |)
//   build/bench/bench_fidelity --table    one wide Markdown row per fixture, N and method
//   ... [--threshold T] [--samples S] [--only NAME] [--n N (any N)] [--method cmbg|bg]
//
// Run from the repository root (the fixture paths are relative). Times are
// wall seconds of reconstruct() on one thread (slicing and comparing not
// included).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "cmbg/compare.hpp"
#include "cmbg/mesh_io.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/slice.hpp"

using namespace cmbg;

namespace {

constexpr const char* kFixtures[] = {"pipe", "eight", "femur", "anchor"};
constexpr int kCounts[] = {20, 40, 80};
/// Extra densities for the femur: its sections have many small holes, and
/// crossing surfacing calls (docs/FIDELITY.md section 2) and contacts
/// between adjacent slabs (settle_plane) show up there.
constexpr int kFemurCounts[] = {100, 150, 300, 350, 500};

/// "yes"/"no" for the table.
const char* yn(bool b) { return b ? "yes" : "no"; }

}  // namespace

int main(int argc, char** argv) {
    bool table = false;
    double threshold = kDefaultMappingThreshold;
    std::uint32_t samples = kDefaultCompareSamples;
    std::string only;
    int only_n = 0;
    std::string only_method;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--table") table = true;
        else if (a == "--threshold" && i + 1 < argc) threshold = std::atof(argv[++i]);
        else if (a == "--samples" && i + 1 < argc) samples = static_cast<std::uint32_t>(std::atol(argv[++i]));
        else if (a == "--only" && i + 1 < argc) only = argv[++i];
        else if (a == "--n" && i + 1 < argc) only_n = std::atoi(argv[++i]);
        else if (a == "--method" && i + 1 < argc) only_method = argv[++i];
        else {
            std::fprintf(stderr, "unknown argument %s\n", a.c_str());
            return 2;
        }
    }
    if (table) {
        std::printf("| mesh | N | method | time s | closed manifold | valid solid | genus truth/result"
                    " | components | self-int. pairs | mid-plane topology match | mean IoU | min IoU"
                    " | Hausdorff/diag | mean dist/diag | volume ratio | merged calls |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    }
    for (const char* name : kFixtures) {
        if (!only.empty() && only != name) continue;
        const std::string path = std::string("fixtures/real/") + name + ".off";
        Result<TriangleMesh> truth = read_mesh_file(path);
        if (!truth.ok()) {
            std::fprintf(stderr, "%s\n", truth.error.to_string().c_str());
            return 1;
        }
        std::vector<int> counts(std::begin(kCounts), std::end(kCounts));
        if (std::strcmp(name, "femur") == 0)
            counts.insert(counts.end(), std::begin(kFemurCounts), std::end(kFemurCounts));
        if (only_n != 0) counts = {only_n};
        for (int n : counts) {
            SliceOptions so;
            so.count = n;
            const Result<Stack> stack = slice_mesh(truth.value, so);
            so.mid = true;
            const Result<Stack> mid = slice_mesh(truth.value, so);
            if (!stack.ok() || !mid.ok()) {
                std::fprintf(stderr, "%s: slicing failed\n", name);
                return 1;
            }
            for (Method method : {Method::ContourMapBG, Method::DirectBG}) {
                const char* mname = method == Method::ContourMapBG ? "cmbg" : "direct BG";
                if (!only_method.empty() && only_method != (method == Method::ContourMapBG ? "cmbg" : "bg"))
                    continue;
                ReconstructOptions ro;
                ro.threads = 1;
                ro.method = method;
                ro.threshold = threshold;
                const double t0 = bench::now();
                const Result<Reconstruction> r = reconstruct(stack.value, ro);
                const double seconds = bench::now() - t0;
                const std::string what = std::string(name) + " N=" + std::to_string(n) + " " + mname;
                if (!r.ok()) {
                    if (table)
                        std::printf("| %s | %d | %s | %.2f | failed: %s ||||||||||||\n", name, n,
                                    mname, seconds, r.error.message.c_str());
                    else
                        bench::row("fidelity", what, n, "failed", 1, r.error.message);
                    continue;
                }
                CompareOptions co;
                co.samples = samples;
                const Result<ComparisonReport> c = compare(r.value.mesh, truth.value, mid.value, co);
                if (!c.ok()) {
                    std::fprintf(stderr, "%s: %s\n", what.c_str(), c.error.to_string().c_str());
                    return 1;
                }
                const ComparisonReport& cr = c.value;
                std::size_t merged = 0;  // calls the surfacing fallback built from crossing ones
                for (const SlabReport& sr : r.value.report.slabs) merged += sr.merges.size();
                if (table) {
                    std::printf("| %s | %d | %s | %.2f | %s | %s | %d / %d | %u | %llu | %u/%zu (%.0f%%)"
                                " | %.4f | %.4f | %.4f | %.5f | %.4f | %zu |\n",
                                name, n, mname, seconds, yn(cr.recon.closed_manifold),
                                yn(cr.recon.valid_solid), cr.truth.genus, cr.recon.genus,
                                cr.recon.components,
                                static_cast<unsigned long long>(cr.recon.self_intersecting_pairs),
                                cr.topology_matches, cr.planes.size(),
                                100 * cr.topology_match_fraction, cr.mean_iou, cr.min_iou,
                                cr.hausdorff, cr.mean_distance, cr.volume_ratio, merged);
                    std::fflush(stdout);
                } else {
                    bench::row("fidelity", what, n, "seconds", seconds);
                    bench::row("fidelity", what, n, "topology match %", 100 * cr.topology_match_fraction);
                    bench::row("fidelity", what, n, "mean IoU", cr.mean_iou);
                    bench::row("fidelity", what, n, "Hausdorff/diag", cr.hausdorff);
                    bench::row("fidelity", what, n, "mean dist/diag", cr.mean_distance);
                    bench::row("fidelity", what, n, "volume ratio", cr.volume_ratio);
                    bench::row("fidelity", what, n, "merged calls", static_cast<double>(merged));
                    bench::row("fidelity", what, n, "genus", cr.recon.genus,
                               "truth " + std::to_string(cr.truth.genus) + ", " +
                                   std::to_string(cr.recon.components) + " component(s), " +
                                   (cr.recon.valid_solid ? "valid solid" : "NOT a valid solid"));
                }
            }
        }
    }
    return 0;
}
