// Tests of the surfacing fallback (run_slab, reconstruct_slab.cpp): mapping
// calls of one slab whose triangles cross are rebuilt as one BG call.
//   * find_call_crossings on hand-placed triangles (crossing, touching in a
//     shared edge, opposite twins, far apart);
//   * a hand-made stack with the nested-hole disagreement of
//     docs/FIDELITY.md section 2: a tiny hole on one slice lies inside a much
//     larger hole on the next (area ratio 0.03, below the threshold: not
//     related); the large hole is tiled by rule (ii) (covered 0.93 by the
//     solid below) while the tiny one is processed along its parent by rule
//     (iii) (covered 0 by the solid above). Without the fallback the two
//     calls cut each other (34 self-intersecting pairs, measured on main
//     6f0c1f9); with it the slab is one call and the mesh a valid solid.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "../src/reconstruct_crossings.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/report.hpp"
#include "cmbg/trace.hpp"
#include "test_shapes.hpp"

using namespace cmbg;

namespace {

/// A contour from a list of points.
Contour ring(std::vector<Point2> pts) {
    Contour c;
    c.points = std::move(pts);
    return c;
}

/// The hand-made stack: slices 0..3, an outer square (half-diagonal 1);
/// slice 1 adds a tiny pentagon hole (area 0.0238), slices 2 and 3 a square
/// hole (area 0.26) around it. Holes are given clockwise.
Stack nested_hole_stack() {
    const Contour outer = ring({{0.955336, 0.295520}, {-0.295520, 0.955336},
                                {-0.955336, -0.295520}, {0.295520, -0.955336}});
    const Contour tiny = ring({{0.053710, -0.073454}, {-0.048430, -0.061743},
                               {-0.068855, 0.039016}, {0.020661, 0.089578},
                               {0.096411, 0.020067}});
    const Contour large = ring({{0.197573, -0.301589}, {-0.301589, -0.197573},
                                {-0.197573, 0.301589}, {0.301589, 0.197573}});
    Stack st;
    for (int s = 0; s < 4; ++s) {
        Slice sl;
        sl.z = s;
        sl.contours.push_back(outer);
        if (s == 1) sl.contours.push_back(tiny);
        if (s >= 2) sl.contours.push_back(large);
        st.slices.push_back(std::move(sl));
    }
    return st;
}

/// A mesh of loose triangles (three fresh vertices each).
TriangleMesh soup(const std::vector<std::array<Point3, 3>>& tris) {
    TriangleMesh m;
    for (const auto& t : tris) {
        const std::uint32_t b = static_cast<std::uint32_t>(m.vertices.size());
        m.vertices.insert(m.vertices.end(), t.begin(), t.end());
        m.triangles.push_back({b, b + 1, b + 2});
    }
    return m;
}

}  // namespace

TEST_SUITE("reconstruct") {

TEST_CASE("find_call_crossings: a crossing pair of different calls is found, its own call's are not") {
    // Triangle 0 (call 0) lies in z = 0; triangle 1 (call 1) stands upright
    // through its middle; triangle 2 (call 1 as well) crosses triangle 1.
    const TriangleMesh m = soup({{Point3{0, 0, 0}, Point3{2, 0, 0}, Point3{0, 2, 0}},
                                 {Point3{0.5, 0.5, -1}, Point3{0.6, 0.5, 1}, Point3{0.5, 0.6, 1}},
                                 {Point3{0.4, 0.55, 0.5}, Point3{0.7, 0.55, 0.5}, Point3{0.55, 0.56, 0.6}}});
    const detail::CallCrossings c = detail::find_call_crossings(m, {0, 1, 1}, 2);
    REQUIRE(c.calls.size() == 1);
    CHECK(c.calls[0] == std::pair<std::uint32_t, std::uint32_t>{0, 1});
    CHECK(c.crossing_pairs == 1);  // 0-1 crosses; 0-2 are apart; 1-2 is one call
    CHECK(c.tested_pairs >= 1);
}

TEST_CASE("find_call_crossings: a shared edge, opposite twins and far boxes do not count") {
    // Two triangles sharing edge (0,0,0)-(1,0,0) at an angle: touching only.
    const TriangleMesh edge = soup({{Point3{0, 0, 0}, Point3{1, 0, 0}, Point3{0, 1, 0}},
                                    {Point3{1, 0, 0}, Point3{0, 0, 0}, Point3{0, -1, 1}}});
    CHECK(detail::find_call_crossings(edge, {0, 1}, 2).calls.empty());
    // The same triangle twice in opposite orders: the assembly cancels it.
    TriangleMesh twins;
    twins.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    twins.triangles = {{0, 1, 2}, {0, 2, 1}};
    CHECK(detail::find_call_crossings(twins, {0, 1}, 2).calls.empty());
    // The same orientation twice is an overlap and counts.
    twins.triangles = {{0, 1, 2}, {1, 2, 0}};
    CHECK(detail::find_call_crossings(twins, {0, 1}, 2).calls.size() == 1);
    // Boxes apart: not a single exact test.
    const TriangleMesh far = soup({{Point3{0, 0, 0}, Point3{1, 0, 0}, Point3{0, 1, 0}},
                                   {Point3{5, 5, 0}, Point3{6, 5, 0}, Point3{5, 6, 1}}});
    const detail::CallCrossings c = detail::find_call_crossings(far, {0, 1}, 2);
    CHECK(c.calls.empty());
    CHECK(c.tested_pairs == 0);
}

TEST_CASE("nested holes: the (ii) and (iii) calls of one slab cross and are merged into one BG call") {
    ReconstructOptions o;
    o.threads = 1;
    const Result<Reconstruction> r = reconstruct(nested_hole_stack(), o);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    const ReconstructReport& rep = r.value.report;
    // Slab 1 -> 2 (report index 2): the disagreement, as the mapping decides it.
    const SlabReport& s = rep.slabs[2];
    REQUIRE(s.lower == 1);
    const SlabMapping& m = s.mapping;
    REQUIRE(m.groups.size() == 3);
    bool lower_iii = false, upper_ii = false;
    for (std::size_t g = 0; g < m.groups.size(); ++g) {
        if (!m.groups[g].holes) continue;
        if (m.groups[g].upper.empty()) lower_iii = m.screening[g].rule == ScreenRule::OneHandle;
        if (m.groups[g].lower.empty()) upper_ii = m.screening[g].rule == ScreenRule::TileHole;
    }
    CHECK(lower_iii);
    CHECK(upper_ii);
    CHECK(m.calls.size() == 2);
    // The calls as the mapping made them crossed; the fallback built one.
    CHECK(s.crossing_pairs > 0);
    REQUIRE(s.merges.size() == 1);
    CHECK(s.merges[0].calls == std::vector<std::uint32_t>{0, 1});
    CHECK(s.merges[0].lower == std::vector<std::uint32_t>{0, 1});
    CHECK(s.merges[0].upper == std::vector<std::uint32_t>{0, 1});
    CHECK(s.bg_calls == 1);
    CHECK(s.cap_calls == 0);
    for (std::size_t k = 0; k < rep.slabs.size(); ++k)
        if (k != 2) CHECK_MESSAGE(rep.slabs[k].merges.empty(), k);
    // The mesh: one valid solid (a block with a pit from the top whose
    // floor dips to the tiny hole: genus 0).
    const MeshReport& mesh = rep.mesh;
    CHECK_MESSAGE(mesh.is_valid_solid(), to_text(mesh));
    CHECK(mesh.self_intersections.intersecting_pairs == 0);
    CHECK(mesh.components.size() == 1);
    CHECK(mesh.components[0].genus == 0);
    // The JSON report names the merge.
    const std::string json = to_json(rep);
    CHECK(json.find("\"merges\":[{\"calls\":[0,1],\"lower\":[0,1],\"upper\":[0,1]}]") !=
          std::string::npos);
    // Same bytes on two threads (the fallback runs inside each slab).
    o.threads = 2;
    const Result<Reconstruction> r2 = reconstruct(nested_hole_stack(), o);
    REQUIRE(r2.ok());
    CHECK(r2.value.mesh.triangles == r.value.mesh.triangles);
}

TEST_CASE("fallback: slabs without crossing calls keep the mapping's calls") {
    // The same stack without the tiny hole: slab 1 -> 2 tiles the new hole
    // by rule (ii) next to its solid call, and nothing crosses.
    Stack st = nested_hole_stack();
    st.slices[1].contours.pop_back();
    ReconstructOptions o;
    o.threads = 1;
    const Result<Reconstruction> r = reconstruct(st, o);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    for (const SlabReport& s : r.value.report.slabs) {
        CHECK(s.crossing_pairs == 0);
        CHECK(s.merges.empty());
        CHECK(s.bg_calls + s.cap_calls == s.mapping.calls.size());
    }
    CHECK(r.value.report.mesh.is_valid_solid());
}

}  // TEST_SUITE

TEST_SUITE("reconstruct") {

TEST_CASE("fallback: nested shells at 16 slices become three valid shells (regression)") {
    // Three concentric spheres, 16 slices: on main 6f0c1f9 the ring-shaped
    // solid calls crossed the hole calls of the spheres inside them (308
    // self-intersecting pairs, 5 components). Measured now: 2 slabs merge one
    // pair of calls each; 3 components of genus 0.
    ReconstructOptions o;
    o.threads = 1;
    const Result<Reconstruction> r = reconstruct(shapes::nested_shells(16, 32), o);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    const MeshReport& m = r.value.report.mesh;
    CHECK_MESSAGE(m.is_valid_solid(), to_text(m));
    CHECK(m.self_intersections.intersecting_pairs == 0);
    REQUIRE(m.components.size() == 3);
    for (const ComponentInfo& c : m.components) CHECK(c.genus == 0);
    std::size_t merges = 0;
    for (const SlabReport& s : r.value.report.slabs) merges += s.merges.size();
    CHECK(merges >= 1);
}

TEST_CASE("fallback: the HTML report lists the merged call in its slab's section, and only there") {
    ReconstructOptions o;
    o.threads = 1;
    ReconstructTrace trace;
    o.trace = &trace;
    const Result<Reconstruction> r = reconstruct(nested_hole_stack(), o);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    ReportOptions ro;
    ro.timings = false;
    const std::string page = report_html(r.value, trace, ro);
    REQUIRE(check_report_html(page) == "");
    const std::vector<SlabReport>& slabs = r.value.report.slabs;
    for (std::size_t k = 0; k < slabs.size(); ++k) {
        const std::size_t at = page.find("<section class=\"slab\" id=\"slab-" + std::to_string(k) + "\"");
        REQUIRE_MESSAGE(at != std::string::npos, k);
        const std::string section = page.substr(at, page.find("</section>", at) - at);
        const SlabReport& s = slabs[k];
        CHECK_MESSAGE((section.find("class=\"fallback\"") != std::string::npos) ==
                          (!s.merges.empty() || s.crossing_pairs > 0 || s.contact_pairs > 0 || s.contact_edges > 0), k);
        CHECK_MESSAGE((section.find("<ol class=\"merges\">") != std::string::npos) == !s.merges.empty(), k);
        for (const CallMerge& m : s.merges) {
            std::string calls;
            for (std::uint32_t c : m.calls) calls += (calls.empty() ? "" : ", ") + std::to_string(c);
            CHECK(section.find("<li data-calls=\"" + calls + "\">") != std::string::npos);
        }
        if (s.crossing_pairs > 0)
            CHECK(section.find("Fallback: " + std::to_string(s.crossing_pairs) + " crossing") != std::string::npos);
    }
    REQUIRE(slabs[2].merges.size() == 1);  // the slab of the test above
}

}  // TEST_SUITE
