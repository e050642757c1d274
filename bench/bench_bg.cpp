// bench_bg.cpp — the BG slab: tetrahedra of two slices from their 2D
// Delaunay triangulations, and elimination + surface, against the time of
// the two DTs they start from (measured in the same run), at 10^3 .. 10^6
// points per slice (uniform random points, all inside: the tetrahedra
// count is that of a full slab). The first builder
// (detail::build_slab_tetrahedra_reference, the tests' oracle) is timed
// next to the current one, once per size, as the "before" figure.
#include <string>
#include <vector>

#include "../test/test_bg_util.hpp"
#include "bench_util.hpp"
#include "cmbg/bg.hpp"
#include "cmbg/delaunay.hpp"
#include "../test/oracle/bg_tetra_reference.hpp"

using namespace cmbg;

namespace {

SliceTriangulation as_slice(const std::vector<Point2>& p, const Triangulation& dt) {
    return bgtest::as_slice(p, dt, 1);
}

std::string ratio_note(double t, double t_dt) {
    return "ratio to DTs " + std::to_string(t / t_dt).substr(0, 4);
}

}  // namespace

int main() {
    bench::Rng rng(2026);
    double prev_n = 0, prev_t = 0, prev_ref = 0;
    for (int n : {1000, 10000, 100000, 1000000}) {
        std::vector<Point2> a(n), b(n);
        for (Point2& p : a) p = {rng.uniform(), rng.uniform()};
        for (Point2& p : b) p = {rng.uniform(), rng.uniform()};
        Triangulation da, db;
        const int runs = n >= 1000000 ? 2 : 3;
        const double t_dt = bench::best_cpu([&] { da = triangulate(a); db = triangulate(b); }, runs);
        const SliceTriangulation lo = as_slice(a, da), hi = as_slice(b, db);
        SlabTetrahedra slab;
        const double t_tet = bench::best_cpu([&] { slab = build_slab_tetrahedra(lo, hi); }, runs);
        const double t_ref =
            bench::best_cpu([&] { (void)detail::build_slab_tetrahedra_reference(lo, hi); }, 1);
        SlabSurface surf;
        const double t_surf = bench::best_cpu([&] { surf = extract_slab_surface(lo, hi, slab); }, runs);
        const double tets = static_cast<double>(slab.tets.size());
        bench::row("bg", "uniform slab", n, "two DTs, s (cpu)", t_dt);
        bench::row("bg", "uniform slab", n, "tetrahedra, s (cpu)", t_tet, ratio_note(t_tet, t_dt));
        bench::row("bg", "uniform slab", n, "tetrahedra/s", tets / t_tet,
                   std::to_string(slab.tets.size()) + " tetrahedra");
        bench::row("bg", "uniform slab", n, "reference builder, s (cpu)", t_ref, ratio_note(t_ref, t_dt));
        bench::row("bg", "uniform slab", n, "elimination+surface, s (cpu)", t_surf);
        if (prev_n > 0) {
            bench::row("bg", "uniform slab", n, "growth exponent (tetrahedra)",
                       bench::growth(prev_n, prev_t, n, t_tet));
            bench::row("bg", "uniform slab", n, "growth exponent (reference)",
                       bench::growth(prev_n, prev_ref, n, t_ref));
        }
        prev_n = n;
        prev_t = t_tet;
        prev_ref = t_ref;
    }
    return 0;
}
