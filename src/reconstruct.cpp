// reconstruct.cpp — the pipeline of reconstruct.hpp: prepare every slice,
// run the slabs (in parallel), assemble, repair, check.
#include "cmbg/reconstruct.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <chrono>
#include <thread>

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

/// Removes the connected parts (vertices shared) of the mesh whose every
/// triangle lies in one slice plane (its three vertices from one slice;
/// slice_begin[i] is slice i's first global vertex id, size n + 1): closed
/// flat double sheets that pairwise cancellation missed because the two
/// sides were triangulated differently. A part with any lateral triangle is
/// kept. Returns the number of triangles removed. O(V + T α).
std::uint64_t remove_flat_parts(std::vector<Tri>& tris, const std::vector<std::uint32_t>& slice_begin) {
    const std::uint32_t vertex_count = slice_begin.back();
    std::vector<std::uint32_t> parent(vertex_count);
    for (std::uint32_t v = 0; v < vertex_count; ++v) parent[v] = v;
    auto find = [&parent](std::uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];  // path halving
        return v;
    };
    for (const Tri& t : tris) {
        const std::uint32_t a = find(t[0]), b = find(t[1]), c = find(t[2]);
        parent[b] = a;
        parent[find(c)] = a;
    }
    auto slice_of = [&slice_begin](std::uint32_t v) {
        return std::upper_bound(slice_begin.begin(), slice_begin.end(), v) - slice_begin.begin() - 1;
    };
    std::vector<bool> lateral(vertex_count, false);  // per root: has a lateral triangle
    for (const Tri& t : tris) {
        const auto s0 = slice_of(t[0]);
        if (slice_of(t[1]) != s0 || slice_of(t[2]) != s0) lateral[find(t[0])] = true;
    }
    const std::size_t before = tris.size();
    tris.erase(std::remove_if(tris.begin(), tris.end(),
                              [&](const Tri& t) { return !lateral[find(t[0])]; }),
               tris.end());
    return before - tris.size();
}

/// Removes pairs of triangles with the same vertices and opposite
/// orientations (caps of one region from both sides); returns the pair count.
/// In each group of equal vertex sets the first (by index) "even" triangles
/// cancel against the first "odd" ones. Keys are bucketed by their smallest
/// vertex (a counting sort over vertex_count ids, stable, so indices ascend
/// in a bucket) and each small bucket is sorted: O(n) for mesh-like input.
std::uint64_t cancel_opposite_pairs(std::vector<Tri>& tris, std::uint32_t vertex_count) {
    struct Key {
        std::uint64_t rest;   ///< (middle << 32 | largest) of the sorted vertices
        std::uint32_t odd;    ///< orientation relative to the sorted order
        std::uint32_t index;
    };
    std::vector<std::uint32_t> begin(std::size_t{vertex_count} + 1, 0);
    std::vector<std::uint32_t> smallest(tris.size());
    for (std::uint32_t i = 0; i < tris.size(); ++i) {
        smallest[i] = *std::min_element(tris[i].begin(), tris[i].end());
        ++begin[smallest[i] + 1];
    }
    for (std::size_t v = 0; v < vertex_count; ++v) begin[v + 1] += begin[v];
    std::vector<Key> keys(tris.size());
    {
        std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
        for (std::uint32_t i = 0; i < tris.size(); ++i) {
            Tri t = tris[i];
            // Rotate the smallest index first: orientation is kept; then it is
            // "even" when the other two ascend.
            const int m = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
            std::rotate(t.begin(), t.begin() + m, t.end());
            const std::uint64_t lo = std::min(t[1], t[2]), hi = std::max(t[1], t[2]);
            keys[fill[smallest[i]]++] = {(lo << 32) | hi, t[1] > t[2] ? 1u : 0u, i};
        }
    }
    std::vector<std::uint32_t>().swap(smallest);
    const auto less = [](const Key& a, const Key& b) {
        if (a.rest != b.rest) return a.rest < b.rest;
        if (a.odd != b.odd) return a.odd < b.odd;
        return a.index < b.index;
    };
    std::vector<std::uint8_t> gone(tris.size(), 0);
    std::uint64_t pairs = 0;
    for (std::size_t v = 0; v < vertex_count; ++v) {
        const std::size_t b0 = begin[v], b1 = begin[v + 1];
        if (b1 - b0 < 2) continue;
        std::sort(keys.begin() + static_cast<std::ptrdiff_t>(b0),
                  keys.begin() + static_cast<std::ptrdiff_t>(b1), less);
        for (std::size_t i = b0; i < b1;) {
            std::size_t j = i, mid = i;
            while (j < b1 && keys[j].rest == keys[i].rest) ++j;
            while (mid < j && !keys[mid].odd) ++mid;
            const std::size_t cancel = std::min(mid - i, j - mid);
            for (std::size_t k = 0; k < cancel; ++k) {
                gone[keys[i + k].index] = 1;
                gone[keys[mid + k].index] = 1;
            }
            pairs += cancel;
            i = j;
        }
    }
    std::size_t w = 0;
    for (std::size_t i = 0; i < tris.size(); ++i)
        if (!gone[i]) tris[w++] = tris[i];
    tris.resize(w);
    return pairs;
}

/// How many slices each chunk of the stream holds, per thread: a step runs
/// the slabs of one chunk while the next chunk is prepared, so about
/// 2 * kChunkPerThread * threads + 1 prepared slices are alive at once;
/// more per chunk means fewer barriers (idle threads) but more memory.
constexpr std::size_t kChunkPerThread = 6;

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
    for (std::size_t step = 0; step <= chunks; ++step) {
        const std::size_t pa = std::min(n, step * chunk), pb = std::min(n, pa + chunk);
        const std::size_t sa = step == 0 ? 0 : std::min(n, (step - 1) * chunk);
        const std::size_t sb = step == chunks ? n + 1 : (step == 0 ? 0 : pa);
        const std::size_t slab_tasks = slab_failed ? 0 : sb - sa;
        detail::parallel_for(slab_tasks + (pb - pa), threads, [&](std::size_t t) {
            const auto ts = Clock::now();
            if (t < slab_tasks) {  // slabs first: they free memory soonest
                const std::size_t k = sa + t;
                const detail::PreparedSlice* lo = k > 0 ? &slices[k - 1] : nullptr;
                const detail::PreparedSlice* hi = k < n ? &slices[k] : nullptr;
                slab_errors[k] = detail::run_slab(lo, hi, static_cast<int>(k) - 1, options,
                                                  report.slabs[k], slab_calls[k]);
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
        // order (a plane may rebuild both its slabs), on this thread; then
        // slab p is final. Same result for any chunking, hence thread count.
        for (; !slab_failed && next_plane < n && next_plane + 1 < sb; ++next_plane) {
            const std::size_t p = next_plane;
            detail::settle_plane(p > 0 ? &slices[p - 1] : nullptr, &slices[p],
                                 p + 1 < n ? &slices[p + 1] : nullptr, options, report.slabs[p],
                                 slab_calls[p], report.slabs[p + 1], slab_calls[p + 1]);
            detail::flatten(slab_calls[p], slab_tris[p]);
        }
        if (next_plane == n && sb == n + 1) detail::flatten(slab_calls[n], slab_tris[n]);
        // Slabs up to sb - 1 are done and planes below next_plane settled:
        // slice i is needed by slabs i, i + 1 and planes i - 1 .. i + 1, so
        // slices below min(sb, next_plane) - 1 are not needed again (below
        // sb - 1 once every plane is settled), nor any once a slab failed.
        const std::size_t settled = next_plane == n ? sb : std::min(sb, next_plane);
        const std::size_t done = slab_failed ? pb : (settled == 0 ? 0 : settled - 1);
        for (std::size_t i = sa < 2 ? 0 : sa - 2; i < std::min(done, n); ++i)
            if (points[i].empty())
                drop_slice(slices[i], stack.slices[i], points[i]);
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

    // Assemble: global vertices, all triangles in slab order.
    t0 = Clock::now();
    std::vector<Tri> tris;
    {
        std::size_t total = 0;
        for (const std::vector<Tri>& s : slab_tris) total += s.size();
        tris.reserve(total);
    }
    for (std::vector<Tri>& s : slab_tris) {
        tris.insert(tris.end(), s.begin(), s.end());
        std::vector<Tri>().swap(s);
    }
    report.cancelled_caps = cancel_opposite_pairs(tris, offset);
    {
        std::vector<std::uint32_t> slice_begin(n + 1, 0);
        for (std::size_t i = 0; i < n; ++i)
            slice_begin[i + 1] = slice_begin[i] + static_cast<std::uint32_t>(points[i].size());
        assert(slice_begin[n] == offset);
        report.flat_triangles = remove_flat_parts(tris, slice_begin);
    }
    if (tris.empty()) {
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
    std::vector<std::uint32_t> new_id(offset, kNone);
    for (const Tri& t : tris)
        for (std::uint32_t v : t) new_id[v] = 0;
    TriangleMesh& mesh = result.value.mesh;
    std::uint32_t first = 0;  // mesh id of slice i's vertex 0
    for (std::size_t i = 0; i < n; ++i) {
        const std::vector<Point2>& pts = points[i];
        for (std::uint32_t v = 0; v < pts.size(); ++v) {
            const std::uint32_t g = first + v;
            if (new_id[g] == kNone) continue;
            new_id[g] = static_cast<std::uint32_t>(mesh.vertices.size());
            mesh.vertices.push_back({pts[v].x, pts[v].y, stack.slices[i].z});
        }
        first += static_cast<std::uint32_t>(pts.size());
        std::vector<Point2>().swap(points[i]);
    }
    for (Tri& t : tris) t = {new_id[t[0]], new_id[t[1]], new_id[t[2]]};
    std::vector<std::uint32_t>().swap(new_id);
    mesh.triangles = std::move(tris);
    report.seconds_assemble = since(t0);

    // Check, with the pinch repair folded in. repair_pinches changes nothing
    // exactly when the topology check finds no non-manifold edge and no
    // pinched vertex (both join corners through the two-face edges), so the
    // check runs first and the repair (on a copy, then the check again) only
    // when needed. The self-intersection test does not depend on the repair
    // (it moves no point and keeps the triangles' order; shared corners are
    // equal coordinates), so it runs beside on the unrepaired mesh and its
    // pair blocks go to whichever thread is free. Each task writes only its
    // own result: the same report for any thread count.
    t0 = Clock::now();
    CheckOptions co;
    co.self_intersections = false;  // run below on the pipeline's threads, same report
    TriangleMesh repaired;
    bool was_repaired = false;
    auto check_and_repair = [&]() {
        report.mesh = check(mesh, co);
        if (!options.repair_pinches ||
            (report.mesh.nonmanifold_edges == 0 && report.mesh.pinched_vertices == 0))
            return;
        repaired = mesh;
        report.pinch_repairs = repair_pinches(repaired);
        report.mesh = check(repaired, co);
        was_repaired = true;
    };
    SelfIntersectionReport si;
    const bool beside = options.self_intersections && threads > 1;
    detail::parallel_for(beside ? 2 : 1, beside ? 2 : 1, [&](std::size_t task) {
        if (task == 0) check_and_repair();
        else si = detail::find_self_intersections(mesh, threads);
    });
    if (options.self_intersections && !beside) si = detail::find_self_intersections(mesh, threads);
    if (options.self_intersections) report.mesh.self_intersections = std::move(si);
    if (was_repaired) mesh = std::move(repaired);
    report.seconds_check = since(t0);
    return result;
}

}  // namespace cmbg
