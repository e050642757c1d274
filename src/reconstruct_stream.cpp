// reconstruct_stream.cpp — the stream of reconstruct(): every slice
// prepared (step (a) and its conforming DT), every slab built
// (reconstruct_slab.cpp), every slice plane tested and settled
// (reconstruct_planes.cpp), on the threads, without barriers.
//
// Slab k = 0 .. n lies between slice k - 1 and slice k (virtual empty
// slices at both ends give the end caps); slice i is needed only by slabs i
// and i + 1 and the planes i - 1 .. i + 1 (and their settling again from up
// to kResettleDepth planes higher). The threads take tasks as they become
// ready (Stream::pick): prepare slice i (at most `ahead` slices past the
// oldest unsettled plane), then in slice order register it (repairs,
// stats, mesh offset); slab k once slices k - 1 and k are registered; the
// test of plane p once slabs p and p + 1 are done; the settling of plane p
// (planes down to p - kResettleDepth settled again where a rebuild changed
// them; slab p - kResettleDepth final, slice p - kResettleDepth - 1
// dropped) in plane order. A thread waits only when nothing is ready.
// Every task writes only its own slots, registration and settling go in
// slice order, so the result is the same for any thread count and the same
// as preparing everything first: the first slice error wins over any slab
// error, then the first slab error (after a slab fails, the slabs below it
// still run, the slices are all prepared, the planes are not settled).
#include "reconstruct_stream.hpp"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "cmbg/repair.hpp"
#include "reconstruct_planes.hpp"

namespace cmbg::detail {
namespace {

using Tri = std::array<std::uint32_t, 3>;

/// Step (a) and the conforming DT of one slice.
Error prepare_slice(Slice& slice, int index, const ReconstructOptions& options,
                    std::vector<Repair>& repairs, PreparedSlice& out) {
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
        trace_slice(out, options.trace->slices[static_cast<std::size_t>(index)]);
    }
    // The slabs triangulate subsets of the slice (triangulate_subset); the
    // whole slice's DT is not used again.
    out.conforming.dt = Triangulation{};
    return Error{};
}

/// How many slices, per thread, may be prepared ahead of the oldest plane
/// not yet settled (about that many plus two prepared slices are alive at
/// once): enough ready tasks for every thread, bounded memory.
constexpr std::size_t kAheadPerThread = 6;
/// At least this many ahead (plane p's settling needs slice p + 1).
constexpr std::size_t kMinAhead = 3;

/// How many settled slice planes below the one being settled may be
/// settled again when a rebuild changed their slab above (a cascade goes
/// one plane further down only when the rebuild there changed the slab's
/// lower plane too; femur N = 20 .. 500: one plane re-tested at most, no
/// contact found there). A fixed depth, so that the result does not depend
/// on the order the threads take tasks in; the stream keeps that many more
/// per-call slab builds and slices alive (syn1, 1 thread: peak +0.5 MB at
/// 2, +13 MB at 4).
constexpr std::size_t kResettleDepth = 2;

/// Frees what a slice's two slabs needed, keeping only its subdivided
/// points for the assembly; the input contours go too (polygons hold copies
/// and nothing downstream reads them). The points are copied, not moved:
/// moved, the array stays where it was allocated, among the slice's scratch,
/// and these arrays live until the assembly, so every slice pinned a hole
/// the allocator could not hand out again; a copy made now lands after the
/// scratch is freed, at its exact size (syn1, 1 thread: peak 173 -> 148 MB,
/// 2 threads 219 -> 207 MB; the peak heap in use was the same, heaptrack).
void drop_slice(PreparedSlice& s, Slice& input, std::vector<Point2>& keep) {
    const std::vector<Point2>& points = s.conforming.sub.points;
    keep.assign(points.begin(), points.end());
    s = PreparedSlice{};
    std::vector<Contour>().swap(input.contours);
}

/// The stream's tasks, in the order a free thread prefers them: the
/// plane settling is a chain in plane order (the critical path), then the
/// plane tests it can use, then slabs, then slices.
enum class Job : std::uint8_t { None, Settle, Test, Slab, Prepare };

/// The stream's outputs and its bookkeeping, shared by the threads; every
/// field below `mu` is read and written only under it.
struct Stream {
    Stack& stack;
    const ReconstructOptions& options;
    ReconstructReport& report;
    std::size_t n = 0, ahead = 0;
    std::vector<PreparedSlice> slices;
    std::vector<std::vector<Point2>> points;  ///< subdivided points of dropped slices
    std::vector<std::vector<Repair>> slice_repairs;
    std::vector<Error> slice_errors, slab_errors;
    std::vector<std::vector<Tri>> slab_tris;
    std::vector<SlabBuild> slab_calls;  ///< per call, until both planes are settled
    std::vector<PlaneContacts> found;   ///< plane tests run ahead of their settling
    std::vector<double> seconds;                ///< per task: prepare i, slab n + k, planes after
    std::uint32_t offset = 0;                   ///< mesh id of the next registered slice's vertex 0

    std::mutex mu;
    std::condition_variable wake;
    std::size_t next_prepare = 0, registered = 0, next_slab = 0, next_test = 0, next_settle = 0;
    std::vector<std::uint8_t> prepared, slab_done, test_state;  ///< test: 0 not run, 1 running, 2 done
    std::vector<std::uint8_t> stale;     ///< plane test ran before its slab below was rebuilt
    bool settling = false;               ///< a settle task is running (plane next_settle)
    std::size_t running = 0;             ///< tasks running
    std::size_t first_failed = kNoSlab;  ///< smallest failed slab
    std::size_t slice_error = kNoSlab;   ///< the slice whose error ends the stream
    static constexpr std::size_t kNoSlab = ~std::size_t{0};

    Stream(Stack& st, const ReconstructOptions& o, ReconstructReport& r, unsigned threads)
        : stack(st), options(o), report(r), n(st.slices.size()),
          ahead(std::max(kMinAhead, kAheadPerThread * threads)), slices(n), points(n),
          slice_repairs(n), slice_errors(n), slab_errors(n + 1), slab_tris(n + 1),
          slab_calls(n + 1), found(n), seconds(n + (n + 1) + n + n, 0.0), prepared(n, 0),
          slab_done(n + 1, 0), test_state(n, 0), stale(n, 0) {}

    /// Slice i, and the slice below slice (or slab) i; null past either end
    /// (the virtual empty slices of the end slabs).
    PreparedSlice* slice_at(std::size_t i) { return i < n ? &slices[i] : nullptr; }
    PreparedSlice* below(std::size_t i) { return i > 0 ? &slices[i - 1] : nullptr; }
    bool failed() const { return first_failed != kNoSlab; }

    /// The next task a free thread takes, marked as started (under mu).
    std::pair<Job, std::size_t> pick() {
        if (slice_error != kNoSlab) return {Job::None, 0};
        const std::size_t p = next_settle;
        if (!failed() && !settling && p < n && slab_done[p] && slab_done[p + 1] &&
            test_state[p] != 1) {
            settling = true;
            return {Job::Settle, p};
        }
        next_test = std::max(next_test, next_settle + (settling ? 1 : 0));
        const std::size_t t = next_test;
        // A test reads slabs t and t + 1; settling plane t - 1 may rebuild slab t
        // (and settling planes below it again touches only slabs up to t).
        if (!failed() && t < n && slab_done[t] && slab_done[t + 1] && test_state[t] == 0 &&
            !(settling && next_settle + 1 == t)) {
            test_state[t] = 1;
            ++next_test;
            return {Job::Test, t};
        }
        const std::size_t k = next_slab;
        if (k <= n && k < first_failed && registered >= std::min(k + 1, n)) {
            ++next_slab;
            return {Job::Slab, k};
        }
        const std::size_t i = next_prepare;
        if (i < n && (failed() || i < next_settle + ahead)) {
            ++next_prepare;
            return {Job::Prepare, i};
        }
        return {Job::None, 0};
    }

    /// Whether nothing is left to start or to wait for (under mu).
    bool finished() const {
        if (running > 0) return false;
        if (slice_error != kNoSlab) return true;
        return registered == n && (failed() || (next_slab == n + 1 && next_settle == n));
    }

    /// Registers the prepared slices in slice order: their repairs, stats
    /// and mesh offsets; the first slice error ends the stream (under mu).
    void register_prepared() {
        for (; registered < n && prepared[registered]; ++registered) {
            const std::size_t i = registered;
            if (!slice_errors[i].ok()) {
                slice_error = i;
                return;
            }
            report.input_repairs.insert(report.input_repairs.end(), slice_repairs[i].begin(),
                                        slice_repairs[i].end());
            std::vector<Repair>().swap(slice_repairs[i]);
            report.conform.push_back(slices[i].conforming.stats);
            slices[i].mesh_offset = offset;
            offset += static_cast<std::uint32_t>(slices[i].conforming.sub.points.size());
        }
    }

    /// The test of plane p on its two slabs as they are now.
    PlaneContacts test_plane(std::size_t p) {
        return find_plane_contacts(below(p), &slices[p], slice_at(p + 1), options,
                                           slab_calls[p], slab_calls[p + 1]);
    }

    /// Settles plane p (its first test found[p], recorded in the report),
    /// then, lowest first, every plane q in [p - kResettleDepth, p) whose
    /// slabs a rebuild since changed in it (slab q + 1 rebuilt by plane
    /// q + 1 in its lower plane, slab q by plane q - 1), until none is
    /// left: each settling that rebuilds unites calls, so this ends.
    /// Returns whether slab p + 1 was rebuilt (plane p + 1's test is then
    /// stale). Touches slabs p - kResettleDepth .. p + 1 and slices
    /// p - kResettleDepth - 1 .. p + 1 only.
    bool settle_down(std::size_t p) {
        report.slabs[p].contact_pairs = found[p].crossing_pairs;
        report.slabs[p].contact_edges = found[p].stuck_edges;
        const std::size_t lowest = p - std::min(p, kResettleDepth);
        std::vector<std::uint8_t> again(p + 1 - lowest, 0);  // plane lowest + j to settle again
        PlaneContacts current = std::move(found[p]);
        bool above_rebuilt = false;
        for (std::size_t q = p;;) {
            const PlaneSettled r = settle_plane(
                below(q), &slices[q], slice_at(q + 1), options, std::move(current),
                report.slabs[q], slab_calls[q], report.slabs[q + 1], slab_calls[q + 1]);
            if (q == p) above_rebuilt |= r.above_rebuilt;
            else if (r.above_rebuilt) again[q + 1 - lowest] = 1;
            if (r.below_lower_changed && q > lowest) again[q - 1 - lowest] = 1;
            const auto next = std::find(again.begin(), again.end(), std::uint8_t{1});
            if (next == again.end()) return above_rebuilt;
            *next = 0;
            q = lowest + static_cast<std::size_t>(next - again.begin());
            current = test_plane(q);
        }
    }

    /// Runs one task (outside mu); each writes only its own slots. Returns
    /// whether a settling rebuilt the slab above its plane.
    bool run(Job job, std::size_t x) {
        bool above_rebuilt = false;
        const auto ts = Clock::now();
        switch (job) {
        case Job::Prepare:
            slice_errors[x] = prepare_slice(stack.slices[x], static_cast<int>(x), options,
                                            slice_repairs[x], slices[x]);
            seconds[x] = since(ts);
            return false;
        case Job::Slab:
            slab_errors[x] = run_slab(below(x), slice_at(x), static_cast<int>(x) - 1,
                                              options, report.slabs[x], slab_calls[x]);
            break;
        case Job::Test:
            found[x] = test_plane(x);
            break;
        case Job::Settle: {
            // Plane x (slice x) joins slab x (below) and slab x + 1 (above):
            // their contacts are settled in plane order (a plane may rebuild
            // both its slabs, and settle_down may settle the planes down to
            // x - kResettleDepth again); then slab x - kResettleDepth is
            // final and slice x - kResettleDepth - 1 is not needed again.
            // A test run before the plane below rebuilt slab x is run again:
            // the same result as testing each plane in turn.
            if (test_state[x] != 2 || stale[x]) found[x] = test_plane(x);
            above_rebuilt = settle_down(x);
            if (x >= kResettleDepth)
                flatten(slab_calls[x - kResettleDepth], slab_tris[x - kResettleDepth]);
            if (x >= kResettleDepth + 1) {
                const std::size_t d = x - kResettleDepth - 1;
                drop_slice(slices[d], stack.slices[d], points[d]);
            }
            break;
        }
        case Job::None:
            break;
        }
        seconds[job == Job::Slab ? n + x : job == Job::Test ? 2 * n + 1 + x : 3 * n + 1 + x] += since(ts);
        return above_rebuilt;
    }

    /// What finishing a task changes (under mu); above_rebuilt is run()'s result.
    void finish(Job job, std::size_t x, bool above_rebuilt) {
        switch (job) {
        case Job::Prepare:
            prepared[x] = 1;
            register_prepared();
            break;
        case Job::Slab:
            slab_done[x] = 1;
            if (!slab_errors[x].ok()) first_failed = std::min(first_failed, x);
            break;
        case Job::Test:
            test_state[x] = 2;
            break;
        case Job::Settle:
            // Plane x + 1's test cannot run while plane x settles: it ran
            // before (stale now) or runs on the rebuilt slab.
            if (above_rebuilt && x + 1 < n && test_state[x + 1] == 2) stale[x + 1] = 1;
            settling = false;
            ++next_settle;
            break;
        case Job::None:
            break;
        }
    }

    /// One thread's loop: take the preferred ready task, run it, record it.
    void work() {
        std::unique_lock<std::mutex> lock(mu);
        for (;;) {
            const auto [job, x] = pick();
            if (job == Job::None) {
                if (finished()) {
                    wake.notify_all();
                    return;
                }
                wake.wait(lock);
                continue;
            }
            ++running;
            lock.unlock();
            const bool above_rebuilt = run(job, x);
            lock.lock();
            --running;
            finish(job, x, above_rebuilt);
            wake.notify_all();
        }
    }
};

}  // namespace

StreamOutput run_stream(Stack& stack, const ReconstructOptions& options, ReconstructReport& report,
                        unsigned threads) {
    const std::size_t n = stack.slices.size();
    report.slabs.assign(n + 1, SlabReport{});
    Stream stream(stack, options, report, threads);
    {
        std::vector<std::thread> pool;
        for (unsigned t = 1; t < threads; ++t) pool.emplace_back([&stream] { stream.work(); });
        stream.work();
        for (std::thread& t : pool) t.join();
    }
    StreamOutput out;
    if (stream.slice_error != Stream::kNoSlab) {
        out.error = stream.slice_errors[stream.slice_error];
        if (out.error.where.file.empty()) out.error.where.file = stack.file;
        return out;
    }
    for (const Error& e : stream.slab_errors)
        if (!e.ok()) {
            out.error = e;
            return out;
        }
    for (std::size_t k = n - std::min(n, kResettleDepth); k <= n; ++k)  // not flattened by a settling
        flatten(stream.slab_calls[k], stream.slab_tris[k]);
    for (std::size_t i = 0; i < n; ++i)
        if (stream.points[i].empty()) drop_slice(stream.slices[i], stack.slices[i], stream.points[i]);
    double prep = 0.0, all = 0.0;
    for (std::size_t i = 0; i < stream.seconds.size(); ++i) {
        all += stream.seconds[i];
        if (i < n) prep += stream.seconds[i];
    }
    out.prepare_share = all > 0.0 ? prep / all : 0.0;
    out.slab_tris = std::move(stream.slab_tris);
    out.points = std::move(stream.points);
    return out;
}

}  // namespace cmbg::detail
