// Fidelity regressions on the real fixtures (fixtures/real/, CGAL's CC0
// meshes; see fixtures/README.md): the committed stacks reconstructed by
// contour-map-BG and compared with the source mesh at the committed
// mid-planes. The floors are the values measured on 2026-12-13 (stated in
// each case, from `build/bench/bench_fidelity --table`, 20000 samples; the
// tests use fewer samples, so the distances get a margin) minus a small
// margin; direct BG's figures are printed, not asserted. Run from the
// repository root (make test).
#include <doctest/doctest.h>

#include <cstdio>
#include <string>

#include "cmbg/compare.hpp"
#include "cmbg/io.hpp"
#include "cmbg/mesh_io.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/slice.hpp"

using namespace cmbg;

namespace {

constexpr std::uint32_t kTestSamples = 4000;

struct Fidelity {
    ComparisonReport report;
    bool valid_solid = false;
};

/// Reconstructs fixtures/real/<stack>.cnt and compares it with <mesh>.off at <stack>_mid.cnt.
Fidelity run(const std::string& mesh, const std::string& stack, Method method,
             double threshold = kDefaultMappingThreshold) {
    const std::string dir = "fixtures/real/";
    const Result<TriangleMesh> truth = read_mesh_file(dir + mesh + ".off");
    const Result<Stack> s = read_cnt_file(dir + stack + ".cnt");
    const Result<Stack> mid = read_cnt_file(dir + stack + "_mid.cnt");
    REQUIRE_MESSAGE(truth.ok(), truth.error.to_string());
    REQUIRE_MESSAGE(s.ok(), s.error.to_string());
    REQUIRE_MESSAGE(mid.ok(), mid.error.to_string());
    ReconstructOptions ro;
    ro.threads = 1;
    ro.method = method;
    ro.threshold = threshold;
    const Result<Reconstruction> r = reconstruct(s.value, ro);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    CompareOptions co;
    co.samples = kTestSamples;
    const Result<ComparisonReport> c = compare(r.value.mesh, truth.value, mid.value, co);
    REQUIRE_MESSAGE(c.ok(), c.error.to_string());
    CHECK(check(c.value) == "");
    Fidelity f;
    f.report = c.value;
    f.valid_solid = r.value.report.mesh.is_valid_solid();
    return f;
}

/// Slices fixtures/real/<mesh>.off at N planes (and the N - 1 mid-planes),
/// reconstructs and compares, as bench_fidelity does: for densities whose
/// stacks are not committed.
Fidelity run_sliced(const std::string& mesh, int n, Method method) {
    const Result<TriangleMesh> truth = read_mesh_file("fixtures/real/" + mesh + ".off");
    REQUIRE_MESSAGE(truth.ok(), truth.error.to_string());
    SliceOptions so;
    so.count = n;
    const Result<Stack> s = slice_mesh(truth.value, so);
    so.mid = true;
    const Result<Stack> mid = slice_mesh(truth.value, so);
    REQUIRE_MESSAGE(s.ok(), s.error.to_string());
    REQUIRE_MESSAGE(mid.ok(), mid.error.to_string());
    ReconstructOptions ro;
    ro.threads = 1;
    ro.method = method;
    const Result<Reconstruction> r = reconstruct(s.value, ro);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    CompareOptions co;
    co.samples = kTestSamples;
    const Result<ComparisonReport> c = compare(r.value.mesh, truth.value, mid.value, co);
    REQUIRE_MESSAGE(c.ok(), c.error.to_string());
    Fidelity f;
    f.report = c.value;
    f.valid_solid = r.value.report.mesh.is_valid_solid();
    return f;
}

/// The figures of one run as one line.
std::string line(const char* what, const ComparisonReport& r) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s: topology %u/%zu, mean IoU %.4f, Hausdorff/diag %.4f, mean/diag %.5f, "
                  "volume ratio %.4f, genus %d (truth %d), %u component(s), closed %d",
                  what, r.topology_matches, r.planes.size(), r.mean_iou, r.hausdorff,
                  r.mean_distance, r.volume_ratio, r.recon.genus, r.truth.genus,
                  r.recon.components, r.recon.closed_manifold ? 1 : 0);
    return buf;
}

}  // namespace

TEST_SUITE("compare") {

TEST_CASE("real: pipe at N = 20, cmbg keeps the genus and the sections") {
    // Measured: 19/19 planes, mean IoU 0.9780, Hausdorff/diag 0.0117, volume ratio 0.9887.
    const Fidelity f = run("pipe", "pipe_z20", Method::ContourMapBG);
    const ComparisonReport& r = f.report;
    CHECK(f.valid_solid);
    CHECK(r.recon.closed_manifold);
    CHECK(r.recon.components == 1);
    CHECK(r.recon.genus == r.truth.genus);
    CHECK(r.truth.genus == 1);
    CHECK(r.topology_matches == 19);
    CHECK(r.mean_iou > 0.975);
    CHECK(r.hausdorff < 0.015);
    CHECK(r.volume_ratio > 0.98);
    CHECK(r.volume_ratio < 1.01);
    MESSAGE(line("pipe N=20 direct BG", run("pipe", "pipe_z20", Method::DirectBG).report));
}

TEST_CASE("real: eight at N = 40, cmbg keeps genus 2") {
    // Measured: 37/39 planes (the two mid-planes where a handle's hole opens
    // between the slices), mean IoU 0.9808, Hausdorff/diag 0.0224, volume ratio 0.9978.
    const Fidelity f = run("eight", "eight_z40", Method::ContourMapBG);
    const ComparisonReport& r = f.report;
    CHECK(f.valid_solid);
    CHECK(r.recon.components == 1);
    CHECK(r.truth.genus == 2);
    CHECK(r.recon.genus == 2);
    CHECK(r.topology_matches >= 37);
    CHECK(r.mean_iou > 0.977);
    CHECK(r.hausdorff < 0.027);
    CHECK(r.volume_ratio > 0.99);
    CHECK(r.volume_ratio < 1.01);
    MESSAGE(line("eight N=40 direct BG", run("eight", "eight_z40", Method::DirectBG).report));
}

TEST_CASE("real: femur at N = 20, cmbg gives a valid solid close to the bone") {
    // Measured: 14/19 planes, mean IoU 0.9420, Hausdorff/diag 0.0499, volume
    // ratio 0.9423; genus 0 against the truth's 2 (the femur's two tunnels are
    // thinner than the slice spacing of 1/20 of its length: not resolved).
    const Fidelity f = run("femur", "femur_z20", Method::ContourMapBG);
    const ComparisonReport& r = f.report;
    CHECK(f.valid_solid);
    CHECK(r.recon.closed_manifold);
    CHECK(r.truth.genus == 2);
    CHECK(r.topology_matches >= 13);
    CHECK(r.mean_iou > 0.935);
    CHECK(r.hausdorff < 0.06);
    CHECK(r.volume_ratio > 0.93);
    CHECK(r.volume_ratio < 1.0);
    MESSAGE(line("femur N=20 cmbg", r));
    MESSAGE(line("femur N=20 direct BG", run("femur", "femur_z20", Method::DirectBG).report));
}

TEST_CASE("real: femur at N = 40, crossing calls are merged and the result is a valid solid") {
    // docs/FIDELITY.md section 2: in slab 6 a hole tiled by rule (ii) and a
    // hole processed along its parent by rule (iii) are the same spot; their
    // calls crossed in 12 pairs on main 6f0c1f9 (8 components). Measured now
    // (bench_fidelity --table): valid solid, genus 1 (truth 2), 5
    // components, 28/39 planes, mean IoU 0.9687, Hausdorff/diag 0.0389,
    // volume ratio 0.9646; one merged call.
    const Fidelity f = run_sliced("femur", 40, Method::ContourMapBG);
    const ComparisonReport& r = f.report;
    CHECK(f.valid_solid);
    CHECK(r.recon.valid_solid);
    CHECK(r.recon.self_intersecting_pairs == 0);
    CHECK(r.recon.closed_manifold);
    CHECK(r.truth.genus == 2);
    CHECK(r.recon.genus >= 1);             // one of the two tunnels kept
    CHECK(r.recon.genus <= r.truth.genus); // no handle the bone does not have
    CHECK(r.recon.components < 8);         // the hole pieces of the crossing spot are gone
    CHECK(r.topology_matches >= 27);
    CHECK(r.mean_iou > 0.96);
    CHECK(r.hausdorff < 0.045);
    CHECK(r.volume_ratio > 0.955);
    CHECK(r.volume_ratio < 1.0);
    MESSAGE(line("femur N=40 cmbg", r));
}

TEST_CASE("real: femur at N = 100, a valid solid") {
    // On main 6f0c1f9: 10 self-intersecting pairs (slab 6, the same kind of
    // spot as at N = 40). Measured now: valid solid, genus 1, 24 components
    // (tiny closed cavities near the ends, |volume| < 1e-6), 75/99 planes,
    // mean IoU 0.9793, Hausdorff/diag 0.0138, volume ratio 0.9955.
    const Fidelity f = run_sliced("femur", 100, Method::ContourMapBG);
    const ComparisonReport& r = f.report;
    CHECK(f.valid_solid);
    CHECK(r.recon.self_intersecting_pairs == 0);
    CHECK(r.recon.genus >= 1);
    CHECK(r.recon.genus <= r.truth.genus);
    CHECK(r.topology_matches >= 72);
    CHECK(r.mean_iou > 0.97);
    CHECK(r.hausdorff < 0.02);
    CHECK(r.volume_ratio > 0.985);
    CHECK(r.volume_ratio < 1.005);
    MESSAGE(line("femur N=100 cmbg", r));
}

TEST_CASE("real: femur at N = 120, 150 and 300, contacts between adjacent slabs are settled") {
    // docs/FIDELITY.md, "contacts between adjacent slabs": on 6e6187a (the
    // in-slab fallback only) N = 120 had a non-manifold edge the pinch
    // repair could not split (a ridge on the other slab's cap edge), N = 150
    // and 300 had 6 and 24 self-intersecting pairs, all between two
    // adjacent slabs in their common slice plane. settle_plane unites the
    // calls involved on both sides. Measured now (bench_fidelity --table):
    // N = 120 valid, genus 2, 15 components, 92/119 planes, mean IoU
    // 0.9834, Hausdorff/diag 0.0158, volume ratio 0.9953; N = 150 valid, genus 2, 21 components, 117/149 planes, mean
    // IoU 0.9865, Hausdorff/diag 0.0160, volume ratio 0.9973; N = 300 valid,
    // genus 5, 36 components, 246/299, 0.9915, 0.0148, 0.9994.
    struct Floor {
        int n;
        std::uint32_t topology;
        double iou;
    };
    for (const Floor fl : {Floor{120, 89, 0.981}, Floor{150, 114, 0.984}, Floor{300, 240, 0.989}}) {
        CAPTURE(fl.n);
        const Fidelity f = run_sliced("femur", fl.n, Method::ContourMapBG);
        const ComparisonReport& r = f.report;
        CHECK(f.valid_solid);
        CHECK(r.recon.self_intersecting_pairs == 0);
        CHECK(r.recon.closed_manifold);
        CHECK(r.recon.genus >= 1);
        CHECK(r.topology_matches >= fl.topology);
        CHECK(r.mean_iou > fl.iou);
        CHECK(r.hausdorff < 0.02);
        CHECK(r.volume_ratio > 0.99);
        CHECK(r.volume_ratio < 1.005);
        MESSAGE(line(("femur N=" + std::to_string(fl.n) + " cmbg").c_str(), r));
    }
}

TEST_CASE("real: anchor at N = 40 with threshold 0.1 gets genus 4 in one piece") {
    // Measured at threshold 0.1: 33/39 planes, mean IoU 0.9623, genus 4, one
    // component. At the default 0.2 the mapping does not relate the shank to
    // the crown (overlap ratio 0.131, docs/FIDELITY.md): 5 components, genus 2.
    const Fidelity f = run("anchor", "anchor_z40", Method::ContourMapBG, 0.1);
    const ComparisonReport& r = f.report;
    CHECK(f.valid_solid);
    CHECK(r.truth.genus == 4);
    CHECK(r.recon.genus == 4);
    CHECK(r.recon.components == 1);
    CHECK(r.topology_matches >= 32);
    CHECK(r.mean_iou > 0.955);
    CHECK(r.volume_ratio > 0.99);
    CHECK(r.volume_ratio < 1.02);
    MESSAGE(line("anchor N=40 cmbg, threshold 0.2",
                 run("anchor", "anchor_z40", Method::ContourMapBG).report));
    MESSAGE(line("anchor N=40 direct BG", run("anchor", "anchor_z40", Method::DirectBG).report));
}

}  // TEST_SUITE
