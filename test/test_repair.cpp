// Tests of the touching-contour repair (repair.hpp) on contours traced from
// labelled voxel masks: a boundary tracer (pixel edges, foreground on the
// left) that resolves the diagonal "checkerboard" corners either 4-connected
// (the outline turns back into its own pixel) or 8-connected (it passes to
// the diagonal pixel), so the outlines touch themselves and each other
// exactly the way traced medical masks do; plus hand-made keyholes and
// T-junctions. Expected areas are pixel counts, independent of the repair.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "cmbg/forest.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/repair.hpp"

namespace {

using cmbg::Point2;

enum class Connectivity { Four, Eight };

/// Crack-following outlines of the '#' pixels of a mask (row r of the
/// strings is y = rows - 1 - r, pixel (x, y) is the unit square at (x, y)).
/// Collinear runs are merged, so outlines have only corner vertices.
std::vector<cmbg::Contour> trace(const std::vector<std::string>& mask, Connectivity conn) {
    const int rows = static_cast<int>(mask.size()), cols = static_cast<int>(mask[0].size());
    auto fg = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < cols && y < rows && mask[rows - 1 - y][x] == '#';
    };
    struct E {
        int x0, y0, x1, y1;
    };
    std::vector<E> edges;
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < cols; ++x) {
            if (!fg(x, y)) continue;
            if (!fg(x, y - 1)) edges.push_back({x, y, x + 1, y});
            if (!fg(x + 1, y)) edges.push_back({x + 1, y, x + 1, y + 1});
            if (!fg(x, y + 1)) edges.push_back({x + 1, y + 1, x, y + 1});
            if (!fg(x - 1, y)) edges.push_back({x, y + 1, x, y});
        }
    std::multimap<std::pair<int, int>, std::size_t> out;
    for (std::size_t i = 0; i < edges.size(); ++i) out.insert({{edges[i].x0, edges[i].y0}, i});
    std::vector<bool> used(edges.size(), false);
    std::vector<cmbg::Contour> contours;
    for (std::size_t s = 0; s < edges.size(); ++s) {
        if (used[s]) continue;
        std::vector<std::pair<int, int>> pts;
        std::size_t e = s;
        while (!used[e]) {
            used[e] = true;
            pts.push_back({edges[e].x0, edges[e].y0});
            const int dx = edges[e].x1 - edges[e].x0, dy = edges[e].y1 - edges[e].y0;
            std::size_t next = edges.size();
            const auto [lo, hi] = out.equal_range({edges[e].x1, edges[e].y1});
            for (auto it = lo; it != hi; ++it) {
                if (used[it->second] && it->second != s) continue;
                const E& f = edges[it->second];
                const int cross = dx * (f.y1 - f.y0) - dy * (f.x1 - f.x0);
                // 4-connected: turn left (stay in the pixel); 8-connected: right.
                const bool wanted = conn == Connectivity::Four ? cross > 0 : cross < 0;
                if (next == edges.size() || wanted) next = it->second;
            }
            if (next == edges.size() || next == s) break;
            e = next;
        }
        cmbg::Contour c;
        const std::size_t n = pts.size();
        for (std::size_t i = 0; i < n; ++i) {
            const auto p = pts[(i + n - 1) % n], q = pts[i], r = pts[(i + 1) % n];
            const bool straight = (q.first - p.first) * (r.second - q.second) ==
                                  (q.second - p.second) * (r.first - q.first);
            if (!straight) c.points.push_back({double(q.first), double(q.second)});
        }
        contours.push_back(std::move(c));
    }
    return contours;
}

cmbg::Slice slice_of(std::vector<cmbg::Contour> contours, double z = 0.0) {
    cmbg::Slice s;
    s.z = z;
    s.contours = std::move(contours);
    return s;
}

/// Areas of the solid regions (outer minus its holes), sorted; the slice
/// must be valid.
std::vector<double> region_areas(const cmbg::Slice& slice) {
    const cmbg::Forest f = cmbg::build_forest(slice);
    std::vector<double> areas;
    for (std::uint32_t c = 0; c < f.nodes.size(); ++c) {
        if (!f.nodes[c].solid()) continue;
        double a = std::fabs(cmbg::signed_area(slice.contours[c].points));
        for (const std::uint32_t h : f.nodes[c].children)
            a -= std::fabs(cmbg::signed_area(slice.contours[h].points));
        areas.push_back(a);
    }
    std::sort(areas.begin(), areas.end());
    return areas;
}

std::size_t count_kind(const std::vector<cmbg::Repair>& r, cmbg::Repair::Kind k) {
    return static_cast<std::size_t>(
        std::count_if(r.begin(), r.end(), [k](const cmbg::Repair& x) { return x.kind == k; }));
}

/// Repairs the slice and checks: it was rewritten, it validates, every
/// region's area is the expected pixel count within the bound the shift
/// allows (each of <= 2 * deg/2 moved corners per touch point changes the
/// area by at most delta * |a - b| / 2 <= delta * diam / 2, delta =
/// kTouchShiftFraction * the shortest edge at the point <= kTouchShiftFraction
/// * diam, or kTouchShiftUlps ulps of the coordinates if more), and the nesting
/// has the expected numbers of solids and holes.
void check_repaired(cmbg::Slice slice, std::vector<double> expected_areas, std::size_t solids,
                    std::size_t holes, double diameter) {
    REQUIRE_FALSE(cmbg::validate_slice(slice, 0).ok());
    std::vector<cmbg::Repair> repairs;
    REQUIRE(cmbg::repair_touching_slice(slice, 0, repairs));
    const cmbg::Error e = cmbg::validate_slice(slice, 0);
    REQUIRE_MESSAGE(e.ok(), e.to_string());
    CHECK(count_kind(repairs, cmbg::Repair::Kind::TouchRewritten) == 1);
    for (const cmbg::Repair& r : repairs) {
        CHECK(r.where.slice == 0);
        CHECK(r.where.contour >= 0);
        CHECK(r.where.vertex >= 0);
        CHECK_FALSE(r.message.empty());
    }
    const cmbg::Forest f = cmbg::build_forest(slice);
    CHECK(cmbg::check_forest(slice, f).empty());
    std::size_t s = 0;
    for (const cmbg::ForestNode& n : f.nodes) s += n.solid() ? 1 : 0;
    CHECK(s == solids);
    CHECK(f.nodes.size() - s == holes);
    const std::vector<double> areas = region_areas(slice);
    std::sort(expected_areas.begin(), expected_areas.end());
    REQUIRE(areas.size() == expected_areas.size());
    const std::size_t touches = count_kind(repairs, cmbg::Repair::Kind::TouchSeparated);
    double big = 0.0;  // the largest coordinate: the shift is at least kTouchShiftUlps of its ulps
    for (const cmbg::Contour& c : slice.contours)
        for (const Point2& p : c.points) big = std::max({big, std::fabs(p.x), std::fabs(p.y)});
    const double ulp = std::nextafter(big, 2.0 * big + 1.0) - big;
    const double delta = std::max(cmbg::kTouchShiftFraction * diameter, cmbg::kTouchShiftUlps * ulp);
    const double bound = static_cast<double>(touches) * 4.0 * delta * diameter;
    for (std::size_t i = 0; i < areas.size(); ++i) {
        CAPTURE(i);
        CHECK(std::fabs(areas[i] - expected_areas[i]) <= bound);
    }
}

/// A stack of `n` copies of the slice, 1 apart.
cmbg::Stack stack_of(const cmbg::Slice& s, int n) {
    cmbg::Stack st;
    for (int i = 0; i < n; ++i) {
        st.slices.push_back(s);
        st.slices.back().z = i;
    }
    return st;
}

}  // namespace

TEST_SUITE("repair") {

TEST_CASE("repair: the tracer gives the pixel counts on masks without touching") {
    const std::vector<std::string> corridor = {"#####", "..#..", "..#..", "#####"};
    for (const Connectivity c : {Connectivity::Four, Connectivity::Eight}) {
        cmbg::Slice s = slice_of(trace(corridor, c));
        CHECK(s.contours.size() == 1);
        CHECK(cmbg::validate_slice(s, 0).ok());
        CHECK(region_areas(s) == std::vector<double>{12.0});
        std::vector<cmbg::Repair> repairs;
        CHECK_FALSE(cmbg::repair_touching_slice(s, 0, repairs));  // a pixel-wide channel: nothing to do
        CHECK(repairs.empty());
    }
}

TEST_CASE("repair: two pixels meeting at a corner become two squares") {
    const std::vector<std::string> mask = {".#", "#."};
    const auto four = trace(mask, Connectivity::Four), eight = trace(mask, Connectivity::Eight);
    CHECK(four.size() == 2);   // two outlines sharing a vertex
    CHECK(eight.size() == 1);  // one outline touching itself
    for (const auto& cs : {four, eight}) {
        const cmbg::Error e = cmbg::validate_slice(slice_of(cs), 0);
        CHECK((e.code == cmbg::ErrorCode::ContoursIntersect || e.code == cmbg::ErrorCode::SelfIntersection));
        CHECK(e.where.contour >= 0);
        CHECK(e.where.vertex >= 0);
        check_repaired(slice_of(cs), {1.0, 1.0}, 2, 0, 3.0);
    }
}

TEST_CASE("repair: a ring whose hole touches the outer boundary stays a ring") {
    const std::vector<std::string> mask = {"#####", "#...#", "#...#", "#...#", "####."};
    for (const Connectivity c : {Connectivity::Four, Connectivity::Eight}) {
        CAPTURE(static_cast<int>(c));
        check_repaired(slice_of(trace(mask, c)), {15.0}, 1, 1, 8.0);
    }
}

TEST_CASE("repair: two holes meeting at a corner inside a frame stay two holes") {
    const std::vector<std::string> mask = {"####", "#.##", "##.#", "####"};
    for (const Connectivity c : {Connectivity::Four, Connectivity::Eight}) {
        CAPTURE(static_cast<int>(c));
        check_repaired(slice_of(trace(mask, c)), {14.0}, 1, 2, 6.0);
    }
}

TEST_CASE("repair: a chain of diagonal pixels and a blob with touching islands") {
    const std::vector<std::string> chain = {"#...", ".#..", "..#.", "...#"};
    for (const Connectivity c : {Connectivity::Four, Connectivity::Eight})
        check_repaired(slice_of(trace(chain, c)), {1, 1, 1, 1}, 4, 0, 6.0);
    // Two islands in a hole, touching each other diagonally.
    const std::vector<std::string> island = {"######", "#....#", "#.#..#", "#..#.#", "#....#",
                                             "######"};
    check_repaired(slice_of(trace(island, Connectivity::Four)), {1, 1, 20}, 3, 1, 9.0);
}

TEST_CASE("repair: an RT-STRUCT keyhole becomes outer + hole") {
    // Outer square 10 x 10, a cut from (5, 0) up to a 4 x 4 hole, back the same way.
    cmbg::Contour k;
    k.points = {{0, 0}, {5, 0}, {5, 3}, {3, 3}, {3, 7}, {7, 7}, {7, 3}, {5, 3}, {5, 0}, {10, 0}, {10, 10}, {0, 10}};
    cmbg::Slice s = slice_of({k});
    const cmbg::Error e = cmbg::validate_slice(s, 0);
    CHECK(e.code == cmbg::ErrorCode::SelfIntersection);
    std::vector<cmbg::Repair> repairs;
    check_repaired(s, {84.0}, 1, 1, 15.0);
    REQUIRE(cmbg::repair_touching_slice(s, 0, repairs));
    CHECK(count_kind(repairs, cmbg::Repair::Kind::ChannelRemoved) == 1);
    CHECK(count_kind(repairs, cmbg::Repair::Kind::TouchSeparated) == 0);  // nothing moved
    // Exact: no vertex moved, areas are exact.
    CHECK(region_areas(s) == std::vector<double>{84.0});
}

TEST_CASE("repair: a keyhole whose cut is split at different points on the way in and out") {
    // In along (5,0)-(5,3) directly, out via (5,1.5): the pieces still cancel.
    cmbg::Contour k;
    k.points = {{0, 0}, {5, 0}, {5, 3}, {3, 3}, {3, 7}, {7, 7}, {7, 3}, {5, 3}, {5, 1.5}, {5, 0}, {10, 0}, {10, 10}, {0, 10}};
    check_repaired(slice_of({k}), {84.0}, 1, 1, 15.0);
}

TEST_CASE("repair: a vertex on another contour's edge (T-junction)") {
    cmbg::Contour a, b;
    a.points = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    b.points = {{2, 1}, {4, 0}, {4, 2}};  // vertex 0 lies on a's edge 1-2
    const cmbg::Error e = cmbg::validate_slice(slice_of({a, b}), 0);
    CHECK(e.code == cmbg::ErrorCode::ContoursIntersect);
    check_repaired(slice_of({a, b}), {2.0, 4.0}, 2, 0, 5.0);
    // A hole touching its outer contour from inside at one point.
    cmbg::Contour h;
    h.points = {{2, 1}, {1, 0.5}, {1, 1.5}};
    check_repaired(slice_of({a, h}), {3.5}, 1, 1, 3.0);
}

TEST_CASE("repair: crossings and zero-area contours are left for validation to reject") {
    cmbg::Contour a, b;
    a.points = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    b.points = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
    cmbg::Slice s = slice_of({a, b});
    std::vector<cmbg::Repair> repairs;
    CHECK_FALSE(cmbg::repair_touching_slice(s, 0, repairs));
    CHECK(repairs.empty());
    // A crossing plus a touch elsewhere: unchanged, the crossing is reported.
    cmbg::Contour c;
    c.points = {{2, 0}, {3, -1}, {4, 0}, {3, 1}};  // touches a at (2, 0)
    s = slice_of({a, b, c});
    const cmbg::Slice before = s;
    CHECK_FALSE(cmbg::repair_touching_slice(s, 0, repairs));
    CHECK(s.contours.size() == before.contours.size());
    cmbg::Contour flat;
    flat.points = {{0, 0}, {1, 0}, {2, 0}};
    s = slice_of({flat, a});
    CHECK_FALSE(cmbg::repair_touching_slice(s, 0, repairs));
}

TEST_CASE("repair: reconstruct rejects touching by default and repairs it on request") {
    const std::vector<std::string> ring = {"#####", "#...#", "#...#", "#...#", "####."};
    const cmbg::Stack st = stack_of(slice_of(trace(ring, Connectivity::Eight)), 3);
    cmbg::ReconstructOptions o;
    o.threads = 1;
    const auto rejected = cmbg::reconstruct(st, o);
    REQUIRE_FALSE(rejected.ok());
    CHECK(rejected.error.where.slice == 0);
    CHECK(rejected.error.where.contour >= 0);
    CHECK(rejected.error.to_string().find("touch") != std::string::npos);
    o.repair_touching = true;
    const auto r = cmbg::reconstruct(st, o);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    CHECK(r.value.report.mesh.is_valid_solid());
    REQUIRE(r.value.report.mesh.components.size() == 1);
    CHECK(r.value.report.mesh.components[0].genus == 1);
    // Volume: 15 pixels, 2 units high. Not exact: next to the 2e-6 wide neck
    // at the repaired touch point the BG surface is not the vertical prism
    // wall (measured +0.013, 0.04%; without touching the same ring is exact).
    CHECK(r.value.report.mesh.volume == doctest::Approx(30.0).epsilon(1e-3));
    CHECK(count_kind(r.value.report.input_repairs, cmbg::Repair::Kind::TouchSeparated) == 3);

    const std::vector<std::string> diag = {".#", "#."};
    const auto r2 = cmbg::reconstruct(stack_of(slice_of(trace(diag, Connectivity::Four)), 2), o);
    REQUIRE_MESSAGE(r2.ok(), r2.error.to_string());
    CHECK(r2.value.report.mesh.is_valid_solid());
    CHECK(r2.value.report.mesh.components.size() == 2);
    CHECK(r2.value.report.mesh.volume == doctest::Approx(2.0).epsilon(1e-5));
}

TEST_CASE("repair: the same repairs at tiny and huge scales and far from the origin") {
    // The corner shift is a fraction (kTouchShiftFraction) of the shortest
    // edge at the touch point and every decision is exact, so scaling the
    // input by a power of two (exact) or moving it far away must give the
    // same repairs, the same nesting and areas that scale with it.
    const std::vector<std::string> ring = {"#####", "#...#", "#...#", "#...#", "####."};
    const std::vector<cmbg::Contour> traced = trace(ring, Connectivity::Eight);
    struct Placement {
        double scale, offset;
    };
    for (const Placement p : {Placement{0x1p-100, 0.0}, Placement{0x1p-20, 0.0}, Placement{0x1p40, 0.0},
                              Placement{0x1p100, 0.0}, Placement{1.0, 1e12}, Placement{0x1p-10, 1e6}}) {
        CAPTURE(p.scale);
        CAPTURE(p.offset);
        std::vector<cmbg::Contour> cs = traced;
        for (cmbg::Contour& c : cs)
            for (Point2& q : c.points) q = {q.x * p.scale + p.offset, q.y * p.scale - p.offset};
        check_repaired(slice_of(cs), {15.0 * p.scale * p.scale}, 1, 1, 8.0 * p.scale);
        std::vector<cmbg::Repair> repairs;
        cmbg::Slice s = slice_of(cs);
        REQUIRE(cmbg::repair_touching_slice(s, 0, repairs));
        CHECK(count_kind(repairs, cmbg::Repair::Kind::TouchSeparated) == 1);
        cmbg::ReconstructOptions o;
        o.threads = 1;
        o.repair_touching = true;
        const auto r = cmbg::reconstruct(stack_of(slice_of(cs), 3), o);
        REQUIRE_MESSAGE(r.ok(), r.error.to_string());
        CHECK(r.value.report.mesh.is_valid_solid());
        REQUIRE(r.value.report.mesh.components.size() == 1);
        CHECK(r.value.report.mesh.components[0].genus == 1);
        // 15 pixels of side `scale`, 2 units high; within the 1e-3 of the
        // unit-scale case above (the neck at the repaired point).
        CHECK(r.value.report.mesh.volume == doctest::Approx(30.0 * p.scale * p.scale).epsilon(1e-3));
    }
}

TEST_CASE("repair: every repair kind has a name") {
    for (const auto k : {cmbg::Repair::Kind::DuplicateVertex, cmbg::Repair::Kind::ClosingVertex,
                         cmbg::Repair::Kind::Reoriented, cmbg::Repair::Kind::TouchRewritten,
                         cmbg::Repair::Kind::TouchSeparated, cmbg::Repair::Kind::ChannelRemoved})
        CHECK(std::string(cmbg::repair_kind_name(k)) != "repair");
}

}  // TEST_SUITE
