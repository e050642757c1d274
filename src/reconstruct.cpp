// reconstruct.cpp — the pipeline of reconstruct.hpp: prepare every slice,
// run the slabs (in parallel), assemble, repair, check.
#include "cmbg/reconstruct.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <thread>

#include "reconstruct_internal.hpp"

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
    return Error{};
}

/// Runs f(k) for k in [0, n) on up to `threads` threads; f must write only
/// to its own k's slot, so the result does not depend on the schedule.
template <class F>
void parallel_for(std::size_t n, unsigned threads, F&& f) {
    if (threads <= 1 || n <= 1) {
        for (std::size_t k = 0; k < n; ++k) f(k);
        return;
    }
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
        for (std::size_t k; (k = next.fetch_add(1)) < n;) f(k);
    };
    std::vector<std::thread> pool;
    const unsigned extra = static_cast<unsigned>(std::min<std::size_t>(threads, n)) - 1;
    for (unsigned t = 0; t < extra; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
}

/// Removes pairs of triangles with the same vertices and opposite
/// orientations (caps of one region from both sides); returns the pair count.
std::uint64_t cancel_opposite_pairs(std::vector<Tri>& tris) {
    struct Key {
        std::array<std::uint32_t, 3> sorted;
        bool odd;  ///< orientation relative to the sorted order
        std::uint32_t index;
    };
    std::vector<Key> keys(tris.size());
    for (std::uint32_t i = 0; i < tris.size(); ++i) {
        Tri t = tris[i];
        // Rotate the smallest index first: orientation is kept; then it is
        // "even" when the other two ascend.
        const int m = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
        std::rotate(t.begin(), t.begin() + m, t.end());
        keys[i] = {{t[0], std::min(t[1], t[2]), std::max(t[1], t[2])}, t[1] > t[2], i};
    }
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
        if (a.sorted != b.sorted) return a.sorted < b.sorted;
        if (a.odd != b.odd) return a.odd < b.odd;
        return a.index < b.index;
    });
    std::vector<std::uint8_t> gone(tris.size(), 0);
    std::uint64_t pairs = 0;
    for (std::size_t i = 0; i < keys.size();) {
        std::size_t j = i, mid = i;
        while (j < keys.size() && keys[j].sorted == keys[i].sorted) ++j;
        while (mid < j && !keys[mid].odd) ++mid;
        const std::size_t cancel = std::min(mid - i, j - mid);
        for (std::size_t k = 0; k < cancel; ++k) {
            gone[keys[i + k].index] = 1;
            gone[keys[mid + k].index] = 1;
        }
        pairs += cancel;
        i = j;
    }
    std::size_t w = 0;
    for (std::size_t i = 0; i < tris.size(); ++i)
        if (!gone[i]) tris[w++] = tris[i];
    tris.resize(w);
    return pairs;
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
    auto t0 = Clock::now();
    ValidationReport validation = normalize_and_validate(stack);
    report.input_repairs = std::move(validation.repairs);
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
    const unsigned threads =
        options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    const std::size_t n = stack.slices.size();
    std::vector<detail::PreparedSlice> slices(n);
    std::vector<std::vector<Repair>> slice_repairs(n);
    std::vector<Error> slice_errors(n);
    parallel_for(n, threads, [&](std::size_t i) {
        slice_errors[i] = prepare_slice(stack.slices[i], static_cast<int>(i), options,
                                        slice_repairs[i], slices[i]);
    });
    std::uint32_t offset = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!slice_errors[i].ok()) {
            result.error = slice_errors[i];
            if (result.error.where.file.empty()) result.error.where.file = stack.file;
            return result;
        }
        report.input_repairs.insert(report.input_repairs.end(), slice_repairs[i].begin(),
                                    slice_repairs[i].end());
        report.conform.push_back(slices[i].conforming.stats);
        slices[i].mesh_offset = offset;
        offset += static_cast<std::uint32_t>(slices[i].conforming.sub.points.size());
    }
    report.seconds_prepare = since(t0);
    if (options.trace) detail::trace_slices(slices, *options.trace);  // report.hpp only

    // Slabs k = 0 .. n: slab k lies between slice k - 1 and slice k (virtual
    // empty slices at both ends give the end caps).
    t0 = Clock::now();
    report.slabs.assign(n + 1, SlabReport{});
    std::vector<std::vector<Tri>> slab_tris(n + 1);
    std::vector<Error> slab_errors(n + 1);
    parallel_for(n + 1, threads, [&](std::size_t k) {
        const detail::PreparedSlice* lo = k > 0 ? &slices[k - 1] : nullptr;
        const detail::PreparedSlice* hi = k < n ? &slices[k] : nullptr;
        slab_errors[k] = detail::run_slab(lo, hi, static_cast<int>(k) - 1, options,
                                          report.slabs[k], slab_tris[k]);
    });
    for (const Error& e : slab_errors)
        if (!e.ok()) {
            result.error = e;
            return result;
        }
    report.seconds_slabs = since(t0);

    // Assemble: global vertices, all triangles in slab order.
    t0 = Clock::now();
    std::vector<Tri> tris;
    for (std::vector<Tri>& s : slab_tris) {
        tris.insert(tris.end(), s.begin(), s.end());
        std::vector<Tri>().swap(s);
    }
    report.cancelled_caps = cancel_opposite_pairs(tris);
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
    for (std::size_t i = 0; i < n; ++i) {
        const SubdividedSlice& sub = slices[i].conforming.sub;
        for (std::uint32_t v = 0; v < sub.points.size(); ++v) {
            const std::uint32_t g = slices[i].mesh_offset + v;
            if (new_id[g] == kNone) continue;
            new_id[g] = static_cast<std::uint32_t>(mesh.vertices.size());
            mesh.vertices.push_back({sub.points[v].x, sub.points[v].y, stack.slices[i].z});
        }
    }
    mesh.triangles.reserve(tris.size());
    for (const Tri& t : tris) mesh.triangles.push_back({new_id[t[0]], new_id[t[1]], new_id[t[2]]});
    if (options.repair_pinches) report.pinch_repairs = repair_pinches(mesh);
    report.seconds_assemble = since(t0);

    t0 = Clock::now();
    CheckOptions co;
    co.self_intersections = options.self_intersections;
    report.mesh = check(mesh, co);
    report.seconds_check = since(t0);
    return result;
}

}  // namespace cmbg
