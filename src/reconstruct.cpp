// reconstruct.cpp — the pipeline of reconstruct.hpp: validate and resample
// the stack, run the stream (prepare every slice, build and settle every
// slab: reconstruct_stream.cpp), assemble, check, repair.
#include "cmbg/reconstruct.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <thread>

#include "brep_check_internal.hpp"
#include "brep_internal.hpp"
#include "cmbg/repair.hpp"
#include "parallel.hpp"
#include "reconstruct_internal.hpp"
#include "reconstruct_stream.hpp"
#include "validate_internal.hpp"

namespace cmbg {
namespace {

using Tri = std::array<std::uint32_t, 3>;
using detail::Clock;
using detail::since;

/// Splits every contour edge longer than max_len into equal parts; returns
/// how many points it added. New points carry the source line of the edge's
/// first vertex.
std::uint64_t resample_long_edges(Slice& slice, double max_len) {
    std::uint64_t added = 0;
    for (Contour& c : slice.contours) {
        const std::size_t n = c.points.size();
        Ring out;
        std::vector<std::uint32_t> lines;
        for (std::size_t i = 0; i < n; ++i) {
            const Point2 a = c.points[i], b = c.points[(i + 1) % n];
            out.push_back(a);
            if (!c.lines.empty()) lines.push_back(c.lines[i]);
            const double len = std::hypot(b.x - a.x, b.y - a.y);
            const double parts = std::ceil(len / max_len);
            if (!(parts > 1.0)) continue;
            const int k = static_cast<int>(std::min(parts, 1e6));  // bounded: finite input
            for (int j = 1; j < k; ++j) {
                const double t = static_cast<double>(j) / k;
                out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
                if (!c.lines.empty()) lines.push_back(c.lines[i]);
                ++added;
            }
        }
        c.points.swap(out);
        c.lines.swap(lines);
    }
    return added;
}

}  // namespace

Result<Reconstruction> reconstruct(Stack stack, const ReconstructOptions& options) {
    Result<Reconstruction> result;
    ReconstructReport& report = result.value.report;
    if (!(options.threshold >= 0.0 && options.threshold < 1.0)) {
        result.error = make_error(ErrorCode::InvalidArgument, Location{},
                                  "the mapping threshold must lie in [0, 1), got " +
                                      std::to_string(options.threshold));
        return result;
    }
    const unsigned threads =
        options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    auto t0 = Clock::now();
    if (options.repair_touching) (void)repair_touching(stack, report.input_repairs);
    ValidationReport validation = detail::normalize_and_validate(stack, threads);
    report.input_repairs.insert(report.input_repairs.end(), validation.repairs.begin(),
                                validation.repairs.end());
    if (!validation.error.ok()) {
        result.error = validation.error;
        return result;
    }
    if (options.max_edge_fraction > 0.0) {
        Box2 box;
        for (const Slice& sl : stack.slices)
            for (const Contour& c : sl.contours) box.add(bounding_box(c.points));
        const double diag = std::hypot(box.width(), box.height());
        if (diag > 0.0) {  // per slice on the threads, counts summed in slice order
            std::vector<std::uint64_t> added(stack.slices.size(), 0);
            detail::parallel_for(stack.slices.size(), threads, [&](std::size_t i) {
                added[i] = resample_long_edges(stack.slices[i], diag * options.max_edge_fraction);
            });
            for (std::uint64_t a : added) report.resampled_points += a;
        }
    }
    const std::size_t n = stack.slices.size();
    report.seconds_prepare = since(t0);
    if (options.trace) detail::trace_begin(n, *options.trace);  // report.hpp only

    // The stream (reconstruct_stream.cpp): every slice prepared, every slab
    // built and every slice plane settled, on the threads. Prepare and slab
    // tasks overlap: the stream's wall time is split between them in
    // proportion to their summed task times.
    t0 = Clock::now();
    detail::StreamOutput stream = detail::run_stream(stack, options, report, threads);
    if (!stream.error.ok()) {
        result.error = stream.error;
        return result;
    }
    std::vector<std::vector<Tri>>& slab_tris = stream.slab_tris;
    std::vector<std::vector<Point2>>& points = stream.points;
    {
        const double wall = since(t0);
        report.seconds_prepare += wall * stream.prepare_share;
        report.seconds_slabs = wall * (1.0 - stream.prepare_share);
    }

    // Assemble (reconstruct_assemble.cpp): per slab and per slice plane,
    // on the threads.
    t0 = Clock::now();
    {
        std::vector<double> z(n);
        for (std::size_t i = 0; i < n; ++i) z[i] = stack.slices[i].z;
        const detail::AssemblyCounts counts =
            detail::assemble_slabs(slab_tris, points, z, threads, result.value.mesh);
        report.cancelled_caps = counts.cancelled_caps;
        report.flat_triangles = counts.flat_triangles;
        std::vector<std::vector<Tri>>().swap(slab_tris);
        std::vector<std::vector<Point2>>().swap(points);
    }
    TriangleMesh& mesh = result.value.mesh;
    if (mesh.triangles.empty()) {
        // Every region was capped from both sides and cancelled: no region
        // overlaps one of an adjacent slice (one slice only, or contours no
        // neighbour maps to). An empty mesh is no solid; say so as a value.
        Location where;
        where.file = stack.file;
        result.error = make_error(ErrorCode::Unsupported, where,
                                  "the stack defines no solid: no region of a slice maps to a "
                                  "region of an adjacent slice, so every region has zero thickness");
        return result;
    }
    report.seconds_assemble = since(t0);

    // Check, with the pinch repair folded in. repair_pinches changes nothing
    // exactly when the topology check finds no non-manifold edge and no
    // pinched vertex (both join corners through the two-face edges), so the
    // check runs first and the repair (planned on the defects' stars) only
    // when needed. The self-intersection test does not depend on the repair
    // (it moves no point and keeps the triangles' order; shared corners are
    // equal coordinates), so it runs on the unrepaired mesh. With threads
    // the topology check (one thread) runs beside the test (all threads;
    // its pair blocks go to whichever thread is free, so it takes both
    // cores once the topology is done): syn1 at 2 threads, check 1.2 s
    // beside against 1.6 s one after the other, and with the test's bands
    // (brep_intersect.cpp) and the lean topology pass (brep_topology.cpp)
    // the two peaks together stay under 180 MB. Alone, the test goes first,
    // so the topology's arrays reuse the heap it freed. Each writes only
    // its own result: the same report for any thread count.
    t0 = Clock::now();
    detail::PinchPlan pinch;
    std::vector<Point3> repaired_vertices;
    bool was_repaired = false, recheck = false;
    auto check_and_repair = [&](unsigned topology_threads) {
        // The repair is planned on the stars of the check's defects, its
        // vertex array made here and the mesh changed after the
        // self-intersection test (which reads it); the check's report is
        // updated to the repaired mesh's where that is exact, else the
        // repaired mesh is checked again.
        detail::TopologyDefects defects;
        report.mesh = detail::check_topology(mesh, topology_threads, &defects);
        if (!options.repair_pinches ||
            (report.mesh.nonmanifold_edges == 0 && report.mesh.pinched_vertices == 0))
            return;
        pinch = detail::plan_pinch_repair(mesh, defects.candidates);
        report.pinch_repairs = pinch.report;
        recheck = !detail::update_report_after_repair(report.mesh, defects, pinch);
        if (pinch.copied.empty()) return;  // no vertex splits: nothing changes
        repaired_vertices = detail::vertices_after_repair(mesh, pinch);
        was_repaired = true;
    };
    SelfIntersectionReport si;
    const bool beside = options.self_intersections && threads > 1;
    if (beside) {
        detail::parallel_for(2, 2, [&](std::size_t task) {
            if (task == 0) check_and_repair(1);
            else si = detail::find_self_intersections(mesh, threads);
        });
    } else {
        if (options.self_intersections) si = detail::find_self_intersections(mesh, threads);
        check_and_repair(threads);
    }
    if (was_repaired) detail::apply_pinch_repair(mesh, pinch, std::move(repaired_vertices));
    if (recheck) report.mesh = detail::check_topology(mesh, threads);
    if (options.self_intersections) report.mesh.self_intersections = std::move(si);
    report.seconds_check = since(t0);
    return result;
}

}  // namespace cmbg
