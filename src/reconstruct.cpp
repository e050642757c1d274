// reconstruct.cpp — the pipeline of reconstruct.hpp: prepare every slice,
// run the slabs (in parallel), assemble, repair, check.
#include "cmbg/reconstruct.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <chrono>
#include <thread>

#include "brep_check_internal.hpp"
#include "brep_internal.hpp"
#include "cmbg/repair.hpp"
#include "parallel.hpp"
#include "reconstruct_internal.hpp"
#include "reconstruct_planes.hpp"
#include "validate_internal.hpp"

namespace cmbg {
namespace {

using Tri = std::array<std::uint32_t, 3>;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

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

/// Step (a) and the conforming DT of one slice.
Error prepare_slice(Slice& slice, int index, const ReconstructOptions& options,
                    std::vector<Repair>& repairs, detail::PreparedSlice& out) {
    out.slice = &slice;
    out.forest = build_forest(slice);
    (void)normalize_orientation(slice, out.forest, index, repairs);
    out.polygons.reserve(slice.contours.size());
    for (std::uint32_t c = 0; c < slice.contours.size(); ++c)
        out.polygons.push_back(polygon_with_holes(slice, out.forest, c));
    out.regions = slice_regions(out.forest, out.polygons);
    ConformOptions co = options.conform;
    co.interior_points = options.interior_points;
    Result<ConformingSlice> conf = subdivide_slice(slice, index, co);
    if (!conf.ok()) return conf.error;
    out.conforming = std::move(conf.value);
    if (options.trace) {
        // The teaching report draws the slice DT's edges in triangle order;
        // add_interior_points numbers them by incremental insertion, the
        // report was made from a rebuild (same triangles): keep its bytes.
        if (out.conforming.stats.interior_points > 0)
            out.conforming.dt = triangulate(out.conforming.sub.points);
        detail::trace_slice(out, options.trace->slices[static_cast<std::size_t>(index)]);
    }
    // The slabs triangulate subsets of the slice (triangulate_subset); the
    // whole slice's DT is not used again.
    out.conforming.dt = Triangulation{};
    return Error{};
}

/// How many slices each chunk of the stream holds, per thread: a step runs
/// the slabs of one chunk while the next chunk is prepared, so about
/// 2 * kChunkPerThread * threads + 1 prepared slices are alive at once;
/// more per chunk means fewer barriers (idle threads) but more memory.
constexpr std::size_t kChunkPerThread = 6;

/// How many settled slice planes below the one being settled may be
/// settled again when a rebuild changed their slab above (a cascade goes
/// one plane further down only when the rebuild there changed the slab's
/// lower plane too; femur N = 20 .. 500: one plane re-tested at most, no
/// contact found there). A fixed depth, so that the result does not depend
/// on the chunking; the stream keeps that many more per-call slab builds
/// and slices alive (syn1, 1 thread: peak +0.5 MB at 2, +13 MB at 4).
constexpr std::size_t kResettleDepth = 2;

/// Frees what a slice's two slabs needed, keeping only its subdivided
/// points for the assembly; the input contours go too (polygons hold copies
/// and nothing downstream reads them).
void drop_slice(detail::PreparedSlice& s, Slice& input, std::vector<Point2>& keep) {
    keep = std::move(s.conforming.sub.points);
    s = detail::PreparedSlice{};
    std::vector<Contour>().swap(input.contours);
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
        if (diag > 0.0)
            for (Slice& sl : stack.slices)
                report.resampled_points += resample_long_edges(sl, diag * options.max_edge_fraction);
    }
    const std::size_t n = stack.slices.size();
    report.seconds_prepare = since(t0);
    if (options.trace) detail::trace_begin(n, *options.trace);  // report.hpp only

    // The stream. Slab k = 0 .. n lies between slice k - 1 and slice k
    // (virtual empty slices at both ends give the end caps); slice i is
    // needed only by slabs i and i + 1. The slices are cut into chunks
    // [a, b); step s prepares chunk s while it runs the slabs k in [a, b) of
    // chunk s - 1 (and slab n after the last), one parallel_for over both
    // kinds of task; then slices no later slab needs are dropped. Every
    // task writes only its own slot, and errors and repairs are taken in
    // slice order, so the result is the same for any thread count and the
    // same as preparing everything first: the first slice error wins over
    // any slab error, then the first slab error.
    t0 = Clock::now();
    const std::size_t chunk = std::max<std::size_t>(1, kChunkPerThread * threads);
    const std::size_t chunks = (n + chunk - 1) / chunk;
    std::vector<detail::PreparedSlice> slices(n);
    std::vector<std::vector<Point2>> points(n);  // subdivided points of dropped slices
    std::vector<std::vector<Repair>> slice_repairs(n);
    std::vector<Error> slice_errors(n);
    report.slabs.assign(n + 1, SlabReport{});
    std::vector<std::vector<Tri>> slab_tris(n + 1);
    std::vector<detail::SlabBuild> slab_calls(n + 1);  // per call, until both planes are settled
    std::size_t next_plane = 0;  // slice planes below it are settled (settle_plane)
    std::vector<Error> slab_errors(n + 1);
    std::vector<double> task_seconds(n + n + 1, 0.0);  // prepare i, then slab k at n + k
    bool slab_failed = false;
    std::uint32_t offset = 0;
    // Slice i, and the slice below slice (or slab) i; null past either end
    // (the virtual empty slices of the end slabs).
    auto slice_at = [&](std::size_t i) { return i < n ? &slices[i] : nullptr; };
    auto below = [&](std::size_t i) { return i > 0 ? &slices[i - 1] : nullptr; };
    std::size_t next_flat = 0;  // slabs below it are flattened into slab_tris
    std::size_t next_drop = 0;  // slices below it are dropped (or never prepared: an error)
    // The test of plane p on its two slabs as they are now.
    auto test_plane = [&](std::size_t p) {
        return detail::find_plane_contacts(below(p), &slices[p], slice_at(p + 1), options,
                                           slab_calls[p], slab_calls[p + 1]);
    };
    // Settles plane p (first test `found`, recorded in the report), then,
    // lowest first, every plane q in [p - kResettleDepth, p] whose slabs a
    // rebuild since changed in it (slab q + 1 rebuilt by plane q + 1 in its
    // lower plane, slab q by plane q - 1), until none is left: each
    // settling that rebuilds unites calls, so this ends. Returns whether
    // slab p + 1 was rebuilt (plane p + 1's test is then stale).
    auto settle_down = [&](std::size_t p, detail::PlaneContacts found) {
        report.slabs[p].contact_pairs = found.crossing_pairs;
        report.slabs[p].contact_edges = found.stuck_edges;
        const std::size_t lowest = p - std::min(p, kResettleDepth);
        std::vector<std::uint8_t> again(p + 1 - lowest, 0);  // plane lowest + j to settle again
        bool above_rebuilt = false;
        for (std::size_t q = p;;) {
            const detail::PlaneSettled r = detail::settle_plane(
                below(q), &slices[q], slice_at(q + 1), options, std::move(found),
                report.slabs[q], slab_calls[q], report.slabs[q + 1], slab_calls[q + 1]);
            if (q == p) above_rebuilt |= r.above_rebuilt;
            else if (r.above_rebuilt) again[q + 1 - lowest] = 1;
            if (r.below_lower_changed && q > lowest) again[q - 1 - lowest] = 1;
            const auto next = std::find(again.begin(), again.end(), std::uint8_t{1});
            if (next == again.end()) return above_rebuilt;
            *next = 0;
            q = lowest + static_cast<std::size_t>(next - again.begin());
            found = test_plane(q);
        }
    };
    for (std::size_t step = 0; step <= chunks; ++step) {
        const std::size_t pa = std::min(n, step * chunk), pb = std::min(n, pa + chunk);
        const std::size_t sa = step == 0 ? 0 : std::min(n, (step - 1) * chunk);
        const std::size_t sb = step == chunks ? n + 1 : (step == 0 ? 0 : pa);
        const std::size_t slab_tasks = slab_failed ? 0 : sb - sa;
        detail::parallel_for(slab_tasks + (pb - pa), threads, [&](std::size_t t) {
            const auto ts = Clock::now();
            if (t < slab_tasks) {  // slabs first: they free memory soonest
                const std::size_t k = sa + t;
                slab_errors[k] = detail::run_slab(below(k), slice_at(k), static_cast<int>(k) - 1,
                                                  options, report.slabs[k], slab_calls[k]);
                task_seconds[n + k] = since(ts);
                return;
            }
            const std::size_t i = pa + (t - slab_tasks);
            slice_errors[i] = prepare_slice(stack.slices[i], static_cast<int>(i), options,
                                            slice_repairs[i], slices[i]);
            task_seconds[i] = since(ts);
        });
        for (std::size_t k = sa; k < sa + slab_tasks && !slab_failed; ++k)
            slab_failed = !slab_errors[k].ok();
        for (std::size_t i = pa; i < pb; ++i) {
            if (!slice_errors[i].ok()) {
                result.error = slice_errors[i];
                if (result.error.where.file.empty()) result.error.where.file = stack.file;
                return result;
            }
            report.input_repairs.insert(report.input_repairs.end(), slice_repairs[i].begin(),
                                        slice_repairs[i].end());
            std::vector<Repair>().swap(slice_repairs[i]);
            report.conform.push_back(slices[i].conforming.stats);
            slices[i].mesh_offset = offset;
            offset += static_cast<std::uint32_t>(slices[i].conforming.sub.points.size());
        }
        // Plane p (slice p) joins slab p (below) and slab p + 1 (above): once
        // both are done, their contacts in the plane are settled, in plane
        // order (a plane may rebuild both its slabs). The ready planes are
        // first tested on the threads (the test reads only its two slabs);
        // a plane whose slab below was just rebuilt by the plane under it
        // is tested again when its turn comes, and the settled planes down
        // to p - kResettleDepth whose slab above a rebuild changed are
        // tested and settled again (settle_down). Same result as testing
        // each plane in turn, hence for any chunking and thread count.
        if (!slab_failed && next_plane < n && next_plane + 1 < sb) {
            const std::size_t p0 = next_plane, p1 = std::min(n, sb - 1);
            std::vector<detail::PlaneContacts> found(p1 - p0);
            detail::parallel_for(p1 - p0, threads, [&](std::size_t t) {
                found[t] = test_plane(p0 + t);
            });
            bool stale = false;  // slab next_plane changed since its plane was tested
            for (; next_plane < p1; ++next_plane) {
                const std::size_t p = next_plane;
                if (stale) found[p - p0] = test_plane(p);
                stale = settle_down(p, std::move(found[p - p0]));
                // No later plane's settling reaches slab p - kResettleDepth.
                for (; next_flat + kResettleDepth <= p; ++next_flat)
                    detail::flatten(slab_calls[next_flat], slab_tris[next_flat]);
            }
        }
        if (next_plane == n && sb == n + 1)
            for (; next_flat <= n; ++next_flat) detail::flatten(slab_calls[next_flat], slab_tris[next_flat]);
        // Slabs up to sb - 1 are done and planes below next_plane settled:
        // slice i is needed by slabs i, i + 1 and planes i - 1 .. i + 1, and
        // planes from next_plane - kResettleDepth on may be settled again,
        // so slices below min(sb, next_plane - kResettleDepth) - 1 are not
        // needed again (below sb - 1 once every plane is settled), nor any
        // once a slab failed.
        const std::size_t reach = next_plane - std::min(next_plane, kResettleDepth);
        const std::size_t settled = next_plane == n ? sb : std::min(sb, reach);
        const std::size_t done = slab_failed ? pb : (settled == 0 ? 0 : settled - 1);
        for (; next_drop < std::min(done, n); ++next_drop)
            if (points[next_drop].empty())
                drop_slice(slices[next_drop], stack.slices[next_drop], points[next_drop]);
    }
    for (const Error& e : slab_errors)
        if (!e.ok()) {
            result.error = e;
            return result;
        }
    // Prepare and slab tasks overlap: the stream's wall time is split
    // between them in proportion to their summed task times.
    {
        const double wall = since(t0);
        double prep = 0.0, all = 0.0;
        for (std::size_t i = 0; i < task_seconds.size(); ++i) {
            all += task_seconds[i];
            if (i < n) prep += task_seconds[i];
        }
        const double share = all > 0.0 ? prep / all : 0.0;
        report.seconds_prepare += wall * share;
        report.seconds_slabs = wall * (1.0 - share);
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
    // check runs first and the repair (on a copy, then the check again) only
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
    TriangleMesh repaired;
    bool was_repaired = false;
    auto check_and_repair = [&](unsigned topology_threads) {
        report.mesh = detail::check_topology(mesh, topology_threads);
        if (!options.repair_pinches ||
            (report.mesh.nonmanifold_edges == 0 && report.mesh.pinched_vertices == 0))
            return;
        repaired = mesh;
        report.pinch_repairs = repair_pinches(repaired);
        report.mesh = detail::check_topology(repaired, topology_threads);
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
    if (options.self_intersections) report.mesh.self_intersections = std::move(si);
    if (was_repaired) mesh = std::move(repaired);
    report.seconds_check = since(t0);
    return result;
}

}  // namespace cmbg
