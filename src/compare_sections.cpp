// compare_sections.cpp — one mid-plane of compare(): topology match of two
// cross-sections by maximal-overlap partners and equal forest shape, and the
// IoU of their filled regions (see compare.hpp for the definitions).
//
// Phases: (1) validate each section as a one-slice stack (duplicates removed,
// every rule of normalize_and_validate) and orient it by its forest; (2) the
// disks of both sides, candidate pairs from a sort-by-x scan of their boxes
// (never all pairs of edges: the clipper only sees pairs whose boxes meet),
// Area(D(t) ∩ D(r)) through the clipper's intersect(); (3) partners both ways, the
// bijection and parent checks; (4) the filled regions' overlap through the
// clipper. The box scan tests O(T R) box pairs at worst for T and R
// contours of one plane (contours, not edges: a few per plane on real data);
// the clipper runs only on pairs of the same depth whose boxes meet.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cmbg/clip.hpp"
#include "cmbg/compare.hpp"
#include "cmbg/forest.hpp"

namespace cmbg {
namespace {

/// A validated, oriented section with its forest.
struct Section {
    Slice slice;
    Forest forest;
    std::vector<PolygonWithHoles> disks;  ///< per contour: its ring, counter-clockwise, no holes
    std::vector<Box2> boxes;
    Region filled;                        ///< solid contours minus their holes
};

/// Validates and orients a section; "" or why it is not a valid section.
std::string prepare_section(const Slice& in, Section& out) {
    Stack one;
    one.slices.push_back(in);
    const ValidationReport rep = normalize_and_validate(one);
    if (!rep.error.ok()) return rep.error.message;
    out.slice = std::move(one.slices[0]);
    out.forest = build_forest(out.slice);
    std::vector<Repair> ignored;
    (void)normalize_orientation(out.slice, out.forest, 0, ignored);
    const std::size_t n = out.slice.contours.size();
    out.disks.resize(n);
    out.boxes.resize(n);
    for (std::size_t c = 0; c < n; ++c) {
        Ring r = out.slice.contours[c].points;
        if (ring_orientation(r) == Sign::Negative) std::reverse(r.begin(), r.end());
        out.boxes[c] = bounding_box(r);
        out.disks[c].outer = std::move(r);
        if (out.forest.nodes[c].solid())
            out.filled.push_back(
                polygon_with_holes(out.slice, out.forest, static_cast<std::uint32_t>(c)));
    }
    return "";
}

/// Area(a ∩ b) as the area of the clipper's intersection polygons (the same
/// polygons the IoU is reported from; overlap_area would skip the linking).
double overlap(const PolygonWithHoles& a, const PolygonWithHoles& b) {
    return area(intersect(a, b));
}

/// Per truth contour, the best reconstructed partner of the same depth, and
/// the reverse (kNone: no overlapping contour of that depth).
void partners(const Section& t, const Section& r, std::vector<std::uint32_t>& best_r,
              std::vector<std::uint32_t>& best_t) {
    const std::size_t nt = t.disks.size(), nr = r.disks.size();
    best_r.assign(nt, kNone);
    best_t.assign(nr, kNone);
    std::vector<double> area_r(nt, 0.0), area_t(nr, 0.0);
    std::vector<std::uint32_t> order(nr);
    for (std::uint32_t i = 0; i < nr; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return r.boxes[a].lo.x < r.boxes[b].lo.x || (r.boxes[a].lo.x == r.boxes[b].lo.x && a < b);
    });
    for (std::uint32_t i = 0; i < nt; ++i) {
        const Box2& bi = t.boxes[i];
        for (std::uint32_t j : order) {
            if (r.boxes[j].lo.x > bi.hi.x) break;  // sorted by lo.x: no later box reaches i
            if (!bi.overlaps(r.boxes[j])) continue;
            if (t.forest.nodes[i].depth != r.forest.nodes[j].depth) continue;
            const double a = overlap(t.disks[i], r.disks[j]);
            if (!(a > 0)) continue;
            // Candidates arrive in box order, so ties go to the smaller index explicitly.
            if (a > area_r[i] || (a == area_r[i] && j < best_r[i])) {
                area_r[i] = a;
                best_r[i] = j;
            }
            if (a > area_t[j] || (a == area_t[j] && i < best_t[j])) {
                area_t[j] = a;
                best_t[j] = i;
            }
        }
    }
}

/// Whether the partners form a depth- and parent-preserving bijection.
bool same_forest(const Section& t, const Section& r, const std::vector<std::uint32_t>& best_r,
                 const std::vector<std::uint32_t>& best_t) {
    if (best_r.size() != best_t.size()) return false;
    for (std::size_t i = 0; i < best_r.size(); ++i) {
        const std::uint32_t j = best_r[i];
        if (j == kNone || best_t[j] != i) return false;
        const std::uint32_t pt = t.forest.nodes[i].parent, pr = r.forest.nodes[j].parent;
        if ((pt == kNone) != (pr == kNone)) return false;
        if (pt != kNone && best_r[pt] != pr) return false;
    }
    return true;
}

}  // namespace

PlaneComparison compare_sections(const Slice& truth, const Slice& recon) {
    PlaneComparison pc;
    pc.z = truth.z;
    pc.truth_contours = static_cast<std::uint32_t>(truth.contours.size());
    pc.recon_contours = static_cast<std::uint32_t>(recon.contours.size());
    Section t, r;
    const std::string pt = prepare_section(truth, t);
    const std::string pr = prepare_section(recon, r);
    if (!pt.empty() || !pr.empty()) {
        pc.problem = !pt.empty() ? "truth section invalid: " + pt
                                 : "reconstructed section invalid: " + pr;
        return pc;
    }
    pc.truth_contours = static_cast<std::uint32_t>(t.disks.size());
    pc.recon_contours = static_cast<std::uint32_t>(r.disks.size());
    pc.truth_max_depth = t.disks.empty() ? 0 : t.forest.max_depth();
    pc.recon_max_depth = r.disks.empty() ? 0 : r.forest.max_depth();
    std::vector<std::uint32_t> best_r, best_t;
    partners(t, r, best_r, best_t);
    pc.topology_match = same_forest(t, r, best_r, best_t);
    pc.truth_area = area(t.filled);
    pc.recon_area = area(r.filled);
    pc.intersection_area =
        t.filled.empty() || r.filled.empty() ? 0.0 : area(intersect(t.filled, r.filled));
    if (!std::isfinite(pc.intersection_area)) {
        pc.problem = "the clipper's intersection area is not finite";
        pc.topology_match = false;
        pc.intersection_area = 0.0;
        return pc;
    }
    const double uni = pc.truth_area + pc.recon_area - pc.intersection_area;
    if (!(uni > 0)) {
        pc.iou = 1.0;  // both empty
    } else {
        pc.iou = std::min(1.0, std::max(0.0, pc.intersection_area / uni));
    }
    return pc;
}

}  // namespace cmbg
