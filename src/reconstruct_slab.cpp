// reconstruct_slab.cpp — one slab of the pipeline: its surfacing calls
// (mapping groups or the direct baseline) and, for each, BG or a cap,
// producing mesh triangles with global vertex ids; then the surfacing
// fallback: calls whose triangles cross are rebuilt as one BG call (see
// the section above run_slab, and docs/FIDELITY.md). A call's subset
// triangulation of a slice (make_side) goes through the slice's SideCache
// (side_of): the other slab at the slice and the rebuilds reuse it.
#include <algorithm>
#include <cassert>
#include <tuple>

#include "cmbg/bg.hpp"
#include "cmbg/clip.hpp"
#include "reconstruct_crossings.hpp"
#include "reconstruct_internal.hpp"
#include "reconstruct_planes.hpp"

namespace cmbg::detail {

std::shared_ptr<const CallSide> SideCache::find(const std::vector<std::uint32_t>& contours) {
    const std::lock_guard<std::mutex> lock(mu_);
    const auto it = sides_.find(contours);
    if (it == sides_.end()) return nullptr;
    ++hits_;
    return it->second;
}

std::shared_ptr<const CallSide> SideCache::keep(const std::vector<std::uint32_t>& contours,
                                                std::shared_ptr<const CallSide> side) {
    const std::lock_guard<std::mutex> lock(mu_);
    if (done_ == (kBelow | kAbove)) return side;
    return sides_.emplace(contours, std::move(side)).first->second;
}

void SideCache::slab_done(Slab slab) {
    const std::lock_guard<std::mutex> lock(mu_);
    done_ |= slab;
    if (done_ == (kBelow | kAbove)) sides_.clear();
}

std::size_t SideCache::size() const {
    const std::lock_guard<std::mutex> lock(mu_);
    return sides_.size();
}

std::size_t SideCache::hits() const {
    const std::lock_guard<std::mutex> lock(mu_);
    return hits_;
}

CallSide make_side(const ConformingSlice& cs, const std::vector<std::uint32_t>& contours,
                   std::vector<std::uint32_t>& local_of) {
    CallSide side;
    const SubdividedSlice& sub = cs.sub;
    for (std::uint32_t c : contours)
        for (std::uint32_t k = sub.ring_offsets[c]; k < sub.ring_offsets[c + 1]; ++k) {
            const std::uint32_t g = sub.ring_vertices[k];
            local_of[g] = static_cast<std::uint32_t>(side.global.size());
            side.global.push_back(g);
        }
    if (!sub.interior_offsets.empty())
        for (std::uint32_t c : contours)
            for (std::uint32_t k = sub.interior_offsets[c]; k < sub.interior_offsets[c + 1]; ++k) {
                const std::uint32_t g = sub.interior_vertices[k];
                local_of[g] = static_cast<std::uint32_t>(side.global.size());
                side.global.push_back(g);
            }
    Triangulation dt = triangulate_subset(sub, contours);
    side.tri.inside = label_triangles(sub, dt, contours);
    side.tri.points.reserve(side.global.size());
    for (std::uint32_t g : side.global) side.tri.points.push_back(sub.points[g]);
    side.tri.rank = side.global;  // slice ids: the order the 2D perturbation used
    // dt's arrays become the side's (renumbered in place, not copied).
    for (std::uint32_t& v : dt.triangles) v = local_of[v];
    side.tri.triangles = std::move(dt.triangles);
    side.tri.halfedges = std::move(dt.halfedges);
    for (std::uint32_t g : side.global) local_of[g] = kNone;
    return side;
}

std::shared_ptr<const CallSide> side_of(const PreparedSlice& s, const std::vector<std::uint32_t>& contours,
                                        std::vector<std::uint32_t>& local_of) {
    if (std::shared_ptr<const CallSide> kept = s.sides.find(contours)) return kept;
    return s.sides.keep(contours, std::make_shared<const CallSide>(make_side(s.conforming, contours, local_of)));
}

namespace {

using Tri = std::array<std::uint32_t, 3>;

/// Depth of the outermost contours of a call: even = a solid call, odd = a hole call.
std::uint32_t call_depth(const PreparedSlice* s, const std::vector<std::uint32_t>& contours) {
    std::uint32_t d = ~0u;
    for (std::uint32_t c : contours) d = std::min(d, s->forest.nodes[c].depth);
    return d;
}

void append(std::vector<Tri>& out, Tri t, bool reverse) {
    if (reverse) std::swap(t[1], t[2]);
    out.push_back(t);
}

/// The key of (lower contour a, upper contour b) in SlabScratch::overlap.
std::uint64_t overlap_key(std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(a) << 32) | b;
}

/// Do the filled regions of lower contour a and upper contour b overlap in
/// projection (area > 0)? Memoised per slab (the mapping's own overlap
/// areas seed it where they are the same question).
bool regions_overlap(const PreparedSlice* lo, const PreparedSlice* hi, std::uint32_t a,
                     std::uint32_t b, SlabScratch& scratch) {
    const std::uint64_t key = overlap_key(a, b);
    const auto it = scratch.overlap.find(key);
    if (it != scratch.overlap.end()) return it->second;
    PolygonWithHoles pa, pb;
    pa.outer = lo->polygons[a].outer;  // the contour as a filled ring (holes ignored)
    pb.outer = hi->polygons[b].outer;
    const bool ov = overlap_area(pa, pb) > 0.0;
    scratch.overlap.emplace(key, ov);
    return ov;
}

/// Counts the lateral triangles that join contours whose regions do not overlap.
std::uint64_t count_bridges(const PreparedSlice* lo, const PreparedSlice* hi, const CallSide& a,
                            const CallSide& b, const std::vector<Tri>& lateral,
                            SlabScratch& scratch) {
    const std::uint32_t na = static_cast<std::uint32_t>(a.global.size());
    std::uint64_t bridges = 0;
    for (const Tri& t : lateral) {
        bool bridge = false;
        for (std::uint32_t u : t)
            for (std::uint32_t v : t) {
                if (u >= na || v < na) continue;  // u lower, v upper
                const std::uint32_t cu = lo->conforming.sub.contour_of[a.global[u]];
                const std::uint32_t cv = hi->conforming.sub.contour_of[b.global[v - na]];
                if (!regions_overlap(lo, hi, cu, cv, scratch)) bridge = true;
            }
        bridges += bridge;
    }
    return bridges;
}

/// One surfacing call: BG when both sides have contours, else a cap.
void surface_call(const PreparedSlice* lo, const PreparedSlice* hi,
                  const std::vector<std::uint32_t>& lower, const std::vector<std::uint32_t>& upper,
                  SlabScratch& scratch, SlabReport& report, std::vector<Tri>& out,
                  SlabTrace* trace, std::uint32_t call_index) {
    const bool hole = (lower.empty() ? call_depth(hi, upper) : call_depth(lo, lower)) % 2 == 1;
    if (!lower.empty() && !upper.empty()) {
        ++report.bg_calls;
        const std::shared_ptr<const CallSide> pa = side_of(*lo, lower, scratch.local_lower);
        const std::shared_ptr<const CallSide> pb = side_of(*hi, upper, scratch.local_upper);
        const CallSide& a = *pa;
        const CallSide& b = *pb;
        const SlabTetrahedra tets = build_slab_tetrahedra(a.tri, b.tri);
        const SlabSurface surf = extract_slab_surface(a.tri, b.tri, tets);
        if (report.slab_check.empty()) report.slab_check = check_slab_surface(a.tri, b.tri, surf);
        if (trace) trace_footprint(a.tri, b.tri, tets, surf, call_index, *trace);
        report.tetrahedra += tets.tets.size();
        report.lateral_triangles += surf.lateral.size();
        report.cap_triangles += surf.caps.size();
        report.removed_outside += surf.removed_outside;
        report.removed_non_solid += surf.removed_non_solid;
        report.removed_no_t12 += surf.removed_no_t12;
        report.removed_pinch += surf.removed_pinch;
        report.bridges += count_bridges(lo, hi, a, b, surf.lateral, scratch);
        const std::uint32_t na = static_cast<std::uint32_t>(a.global.size());
        auto mesh_id = [&](std::uint32_t v) {
            return v < na ? lo->mesh_offset + a.global[v] : hi->mesh_offset + b.global[v - na];
        };
        for (const auto* list : {&surf.lateral, &surf.caps})
            for (const Tri& t : *list) append(out, {mesh_id(t[0]), mesh_id(t[1]), mesh_id(t[2])}, hole);
        return;
    }
    // A cap against Φ: nothing above a lower region (facing +z), or nothing
    // below an upper region (facing -z).
    ++report.cap_calls;
    const bool on_lower = !lower.empty();
    const PreparedSlice* s = on_lower ? lo : hi;
    const std::shared_ptr<const CallSide> kept =
        side_of(*s, on_lower ? lower : upper, on_lower ? scratch.local_lower : scratch.local_upper);
    const CallSide& side = *kept;
    for (std::size_t k = 0; k < side.tri.inside.size(); ++k) {
        if (!side.tri.inside[k]) continue;
        ++report.cap_triangles;
        const Tri t = {s->mesh_offset + side.global[side.tri.triangles[3 * k]],
                       s->mesh_offset + side.global[side.tri.triangles[3 * k + 1]],
                       s->mesh_offset + side.global[side.tri.triangles[3 * k + 2]]};
        append(out, t, on_lower == hole);
    }
}

std::vector<std::uint32_t> all_contours(const PreparedSlice* s) {
    std::vector<std::uint32_t> c(s ? s->slice->contours.size() : 0);
    for (std::uint32_t i = 0; i < c.size(); ++i) c[i] = i;
    return c;
}

// ---- the surfacing fallback: calls whose triangles cross become one call
//
// The seed paper builds a slab's surface M_{i,i+1} as the union of
// independent BG calls, one per screened and depurated mapping group
// (3.2.5, Table 2). Nothing keeps the faces of one call out of the space
// another call fills: when two screening rules describe different
// topologies of one spot (docs/FIDELITY.md, femur N = 40: a hole tiled by
// rule (ii) inside a hole processed along its parent by rule (iii)), the
// two calls' triangles cut each other and the union is no solid. The
// paper's own remedy for contours that must be seen together is one BG
// call over all of them (direct BG is correct for a merged group: its
// tetrahedra fill one region without overlap). So, after a slab's calls
// are built, calls whose triangles cross (exactly, triangles_intersect)
// are united and rebuilt as one call, until no two calls cross; at worst
// the slab becomes direct BG. Slabs without crossings keep their output
// unchanged.

using BuiltCall = SlabCall;

/// The triangles of all built calls as one mesh (vertices deduplicated, at
/// their slice heights) and the call of every triangle. Uses scratch's
/// local_lower / local_upper (kNone on entry and on exit).
TriangleMesh slab_mesh(const PreparedSlice* lo, const PreparedSlice* hi,
                       const std::vector<BuiltCall>& built, SlabScratch& scratch,
                       std::vector<std::uint32_t>& call_of) {
    TriangleMesh mesh;
    call_of.clear();
    const std::uint32_t nlo = static_cast<std::uint32_t>(lo->conforming.sub.points.size());
    std::vector<std::uint32_t> touched[2];
    auto local = [&](std::uint32_t g) {
        const bool lower = g >= lo->mesh_offset && g - lo->mesh_offset < nlo;
        const PreparedSlice* s = lower ? lo : hi;
        const std::uint32_t v = g - s->mesh_offset;
        std::uint32_t& id = (lower ? scratch.local_lower : scratch.local_upper)[v];
        if (id == kNone) {
            id = static_cast<std::uint32_t>(mesh.vertices.size());
            const Point2 p = s->conforming.sub.points[v];
            mesh.vertices.push_back({p.x, p.y, s->slice->z});
            touched[lower ? 0 : 1].push_back(v);
        }
        return id;
    };
    for (std::uint32_t c = 0; c < built.size(); ++c)
        for (const Tri& t : built[c].tris) {
            mesh.triangles.push_back({local(t[0]), local(t[1]), local(t[2])});
            call_of.push_back(c);
        }
    for (std::uint32_t v : touched[0]) scratch.local_lower[v] = kNone;
    for (std::uint32_t v : touched[1]) scratch.local_upper[v] = kNone;
    return mesh;
}

/// Closes the classes of built calls upwards until each class is a region
/// of the forests: every contour of a class whose parent lies outside the
/// class (a root of the class) has the class's smallest root depth. A root
/// deeper than that is joined with the call owning its parent. Then the
/// even-odd region of the class's contours (label_triangles) is the true
/// solid (or, at odd depth, the true hole) and one orientation fits all of
/// it, as for a mapping call (a root plus some of its children). Returns
/// whether anything was joined.
bool close_upwards(const PreparedSlice* lo, const PreparedSlice* hi,
                   const std::vector<BuiltCall>& built, const std::vector<std::uint32_t> (&owner)[2],
                   std::vector<std::uint32_t>& parent) {
    const Forest* forest[2] = {&lo->forest, &hi->forest};
    bool joined = false;
    for (std::uint32_t c = 0; c < built.size(); ++c) {
        const std::uint32_t root = call_root(parent, c);
        if (root != c) continue;  // each class once, from its smallest call
        std::uint32_t d0 = kNone;
        std::vector<std::pair<int, std::uint32_t>> roots;  // (side, contour)
        for (std::uint32_t k = c; k < built.size(); ++k) {
            if (call_root(parent, k) != root) continue;
            for (int side = 0; side < 2; ++side)
                for (std::uint32_t x : side == 0 ? built[k].lower : built[k].upper) {
                    const std::uint32_t p = forest[side]->nodes[x].parent;
                    // Mapping invariant: every contour is in exactly one call.
                    assert(p == kNone || owner[side][p] != kNone);
                    if (p != kNone && call_root(parent, owner[side][p]) == root) continue;
                    roots.push_back({side, x});
                    d0 = std::min(d0, forest[side]->nodes[x].depth);
                }
        }
        for (const auto& [side, x] : roots)
            if (forest[side]->nodes[x].depth > d0) {
                assert(owner[side][forest[side]->nodes[x].parent] != kNone);
                joined |= unite_calls(parent, root, owner[side][forest[side]->nodes[x].parent]);
            }
    }
    return joined;
}


/// Which built call owns each contour of each slice (kNone: none).
void owners(const PreparedSlice* lo, const PreparedSlice* hi, const std::vector<BuiltCall>& built,
            std::vector<std::uint32_t> (&owner)[2]) {
    owner[0].assign(lo ? lo->forest.nodes.size() : 0, kNone);
    owner[1].assign(hi ? hi->forest.nodes.size() : 0, kNone);
    for (std::uint32_t c = 0; c < built.size(); ++c) {
        for (std::uint32_t x : built[c].lower) owner[0][x] = c;
        for (std::uint32_t x : built[c].upper) owner[1][x] = c;
    }
}

/// Closes the classes of `parent` upwards (close_upwards until stable).
bool close_all(const PreparedSlice* lo, const PreparedSlice* hi, const std::vector<BuiltCall>& built,
               std::vector<std::uint32_t>& parent) {
    const PreparedSlice none;
    std::vector<std::uint32_t> owner[2];
    owners(lo, hi, built, owner);
    // A virtual side has no contours: close_upwards never reads its forest.
    const PreparedSlice* l = lo ? lo : &none;
    const PreparedSlice* h = hi ? hi : &none;
    bool any = false;
    while (close_upwards(l, h, built, owner, parent)) any = true;
    return any;
}

/// Replaces the built calls by the classes of `parent` (in the order of
/// their smallest call: the output keeps the mapping's call order),
/// rebuilding each class of two or more calls as one call. Returns whether
/// any calls were united.
bool apply_classes(const PreparedSlice* lo, const PreparedSlice* hi, std::vector<BuiltCall>& built,
                   std::vector<std::uint32_t>& parent, SlabScratch& scratch) {
    std::vector<BuiltCall> next;
    std::vector<std::uint32_t> slot(built.size(), kNone), joined;
    for (std::uint32_t c = 0; c < built.size(); ++c) {
        const std::uint32_t r = call_root(parent, c);
        if (slot[r] == kNone) {
            slot[r] = static_cast<std::uint32_t>(next.size());
            next.push_back(BuiltCall{});
            joined.push_back(0);
        }
        BuiltCall& into = next[slot[r]];
        if (joined[slot[r]]++ == 0) into.tris = std::move(built[c].tris);
        into.lower.insert(into.lower.end(), built[c].lower.begin(), built[c].lower.end());
        into.upper.insert(into.upper.end(), built[c].upper.begin(), built[c].upper.end());
        into.members.insert(into.members.end(), built[c].members.begin(), built[c].members.end());
    }
    if (next.size() == built.size()) {
        built = std::move(next);
        return false;
    }
    SlabReport discard;  // counters of trial builds; the final pass counts
    for (std::uint32_t k = 0; k < next.size(); ++k) {
        if (joined[k] == 1) continue;  // as built
        BuiltCall& b = next[k];
        for (auto* v : {&b.lower, &b.upper, &b.members}) std::sort(v->begin(), v->end());
        b.tris.clear();
        surface_call(lo, hi, b.lower, b.upper, scratch, discard, b.tris, nullptr, b.members[0]);
    }
    built = std::move(next);
    return true;
}

/// The in-slab fallback: while calls of the slab cross, unite the crossing
/// calls (closed upwards) and rebuild them. Virtual slabs hold caps of one
/// slice only: regions of different calls have disjoint interiors there,
/// nothing can cross. first_crossings receives the crossing triangle pairs
/// of the calls as given. Returns whether any calls were united.
bool settle_slab(const PreparedSlice* lo, const PreparedSlice* hi, std::vector<BuiltCall>& built,
                 SlabScratch& scratch, std::uint64_t* first_crossings) {
    if (!lo || !hi || built.size() < 2) return false;
    bool merged = false;
    std::vector<std::uint32_t> call_of;
    for (bool first = true;; first = false) {
        const TriangleMesh mesh = slab_mesh(lo, hi, built, scratch, call_of);
        const CallCrossings cr =
            find_call_crossings(mesh, call_of, static_cast<std::uint32_t>(built.size()));
        if (first && first_crossings) *first_crossings = cr.crossing_pairs;
        if (cr.calls.empty()) break;
        std::vector<std::uint32_t> parent(built.size());
        for (std::uint32_t c = 0; c < built.size(); ++c) parent[c] = c;
        for (const auto& [a, b] : cr.calls) (void)unite_calls(parent, a, b);
        (void)close_all(lo, hi, built, parent);
        merged |= apply_classes(lo, hi, built, parent, scratch);
    }
    return merged;
}

/// The fields of a slab's report that building its calls produces
/// (surface_call's counters and check, the merges). recount sets exactly
/// these anew; every other field (the slice, the mapping, what was found
/// as built, the timing) is kept as it is, so a field added to SlabReport
/// survives a rebuild unless it is listed here.
auto built_fields(SlabReport& r) {
    return std::tie(r.bg_calls, r.cap_calls, r.tetrahedra, r.lateral_triangles, r.cap_triangles,
                    r.removed_outside, r.removed_non_solid, r.removed_no_t12, r.removed_pinch,
                    r.bridges, r.merges, r.slab_check);
}

/// Rebuilds every call with the report's counters and the trace, as if the
/// mapping had made them; the merges are listed from the calls' members.
void recount(const PreparedSlice* lo, const PreparedSlice* hi, const ReconstructOptions& options,
             SlabScratch& scratch, SlabReport& report, SlabBuild& build) {
    SlabReport fresh;
    built_fields(report) = built_fields(fresh);
    SlabTrace* trace = options.trace ? &options.trace->slabs[report.lower + 1] : nullptr;
    if (trace) {
        trace->footprint.resize(build.trace_footprints);
        trace->tetrahedra = build.trace_tetrahedra;
    }
    for (BuiltCall& b : build.calls) {
        b.tris.clear();
        surface_call(lo, hi, b.lower, b.upper, scratch, report, b.tris, trace, b.members[0]);
        if (b.members.size() > 1) report.merges.push_back({b.members, b.lower, b.upper});
    }
}

/// Scratch arrays sized for the slab's slices.
SlabScratch make_scratch(const PreparedSlice* lo, const PreparedSlice* hi) {
    SlabScratch scratch;
    if (lo) scratch.local_lower.assign(lo->conforming.sub.points.size(), kNone);
    if (hi) scratch.local_upper.assign(hi->conforming.sub.points.size(), kNone);
    return scratch;
}

}  // namespace

namespace {

/// Tells the two slices of a slab, when it goes out of scope, that the
/// slab has run (SideCache::slab_done).
struct SlabRun {
    const PreparedSlice* lo;
    const PreparedSlice* hi;
    SlabRun(const PreparedSlice* l, const PreparedSlice* h) : lo(l), hi(h) {}
    SlabRun(const SlabRun&) = delete;
    SlabRun& operator=(const SlabRun&) = delete;
    ~SlabRun() {
        if (lo) lo->sides.slab_done(SideCache::kAbove);
        if (hi) hi->sides.slab_done(SideCache::kBelow);
    }
};

}  // namespace

Error run_slab(const PreparedSlice* lo, const PreparedSlice* hi, int lower_index,
               const ReconstructOptions& options, SlabReport& report, SlabBuild& out) {
    const Clock::time_point t0 = Clock::now();
    const SlabRun run(lo, hi);
    report.lower = lower_index;
    out = SlabBuild{};
    SlabScratch scratch = make_scratch(lo, hi);
    SlabTrace* trace = options.trace ? &options.trace->slabs[lower_index + 1] : nullptr;
    if (options.method == Method::DirectBG) {
        const std::vector<std::uint32_t> a = all_contours(lo), b = all_contours(hi);
        if (!a.empty() || !b.empty()) {
            out.calls.push_back(BuiltCall{a, b, {0}, {}});
            surface_call(lo, hi, a, b, scratch, report, out.calls[0].tris, trace, 0);
        }
        report.seconds = since(t0);
        return Error{};
    }
    const SliceRegions empty_regions;
    const Forest empty_forest;
    SliceRegions lr = lo ? lo->regions : empty_regions, ur = hi ? hi->regions : empty_regions;
    if (!lo) lr.forest = &empty_forest;
    if (!hi) ur.forest = &empty_forest;
    std::vector<OverlapTrace>* asked = trace ? &trace->overlaps : nullptr;
    auto overlap = [lo, hi, asked, &scratch](std::uint32_t a, std::uint32_t b) {
        const double v = overlap_area(lo->polygons[a], hi->polygons[b]);
        if (asked) asked->push_back({a, b, v, {}});  // trace only
        // Without holes both are the filled rings that count_bridges asks
        // about (regions_overlap): the same clipper call, so its answer too.
        if (lo->polygons[a].holes.empty() && hi->polygons[b].holes.empty())
            scratch.overlap.emplace(overlap_key(a, b), v > 0.0);
        return v;
    };
    MappingOptions mo;
    mo.threshold = options.threshold;
    mo.lower_slice = lower_index;
    Result<SlabMapping> m = map_slab(lr, ur, make_overlap_oracle(overlap), mo);
    if (!m.ok()) return m.error;
    if (trace) trace_overlaps(lo, hi, *trace);
    // The trace before any call, to rebuild from if calls are merged.
    out.trace_footprints = trace ? trace->footprint.size() : 0;
    out.trace_tetrahedra = trace ? trace->tetrahedra : 0;
    report.mapping = std::move(m.value);
    const std::vector<SurfacingCall>& calls = report.mapping.calls;
    std::vector<BuiltCall>& built = out.calls;
    built.resize(calls.size());
    for (std::uint32_t c = 0; c < calls.size(); ++c) {
        built[c].lower = calls[c].lower;
        built[c].upper = calls[c].upper;
        built[c].members = {c};
        surface_call(lo, hi, calls[c].lower, calls[c].upper, scratch, report, built[c].tris, trace, c);
    }
    if (settle_slab(lo, hi, built, scratch, &report.crossing_pairs))
        recount(lo, hi, options, scratch, report, out);
    report.seconds = since(t0);
    return Error{};
}

bool close_classes(const PreparedSlice* lo, const PreparedSlice* hi, const SlabBuild& build,
                   std::vector<std::uint32_t>& parent) {
    return close_all(lo, hi, build.calls, parent);
}

bool rebuild_slab(const PreparedSlice* lo, const PreparedSlice* hi, const ReconstructOptions& options,
                  std::vector<std::uint32_t> parent, SlabReport& report, SlabBuild& build) {
    SlabScratch scratch = make_scratch(lo, hi);
    (void)close_all(lo, hi, build.calls, parent);
    if (!apply_classes(lo, hi, build.calls, parent, scratch)) return false;
    (void)settle_slab(lo, hi, build.calls, scratch, nullptr);
    recount(lo, hi, options, scratch, report, build);
    return true;
}

void flatten(SlabBuild& build, std::vector<std::array<std::uint32_t, 3>>& out) {
    std::size_t total = 0;
    for (const SlabCall& c : build.calls) total += c.tris.size();
    out.clear();
    out.reserve(total);
    for (const SlabCall& c : build.calls) out.insert(out.end(), c.tris.begin(), c.tris.end());
    build = SlabBuild{};
}

}  // namespace cmbg::detail
