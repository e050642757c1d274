// Tests of the teaching report (report.hpp) and the pipeline trace
// (trace.hpp): tracing changes nothing, the page is self-contained and well
// formed, and what it draws per slab matches what the pipeline reported.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "cmbg/io.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/report.hpp"
#include "cmbg/trace.hpp"
#include "test_shapes.hpp"

using namespace cmbg;

namespace {

/// Occurrences of needle in hay.
std::size_t count(const std::string& hay, const std::string& needle) {
    std::size_t n = 0;
    for (std::size_t i = hay.find(needle); i != std::string::npos; i = hay.find(needle, i + 1)) ++n;
    return n;
}

/// The text of slab k's section ("" if missing).
std::string section(const std::string& page, std::size_t k) {
    const std::size_t a = page.find("<section class=\"slab\" id=\"slab-" + std::to_string(k) + "\"");
    if (a == std::string::npos) return "";
    return page.substr(a, page.find("</section>", a) - a);
}

Stack demo() {
    Result<Stack> s = read_cnt_file("fixtures/demo.cnt");
    REQUIRE(s.ok());
    return s.value;
}

struct Traced {
    Reconstruction r;
    ReconstructTrace trace;
};

Traced run(const Stack& stack, unsigned threads = 1) {
    Traced t;
    ReconstructOptions o;
    o.threads = threads;
    o.trace = &t.trace;
    Result<Reconstruction> r = reconstruct(stack, o);
    REQUIRE(r.ok());
    t.r = std::move(r.value);
    return t;
}

ReportOptions no_timings() {
    ReportOptions o;
    o.timings = false;
    return o;
}

}  // namespace

TEST_SUITE("report") {

TEST_CASE("report: tracing leaves the mesh and the mapping unchanged") {
    for (const Stack& stack : {demo(), shapes::plate_with_holes(2, 4, 24)}) {
        ReconstructOptions plain;
        plain.threads = 1;
        Result<Reconstruction> a = reconstruct(stack, plain);
        REQUIRE(a.ok());
        const Traced b = run(stack);
        CHECK(a.value.mesh.vertices == b.r.mesh.vertices);
        CHECK(a.value.mesh.triangles == b.r.mesh.triangles);
        REQUIRE(a.value.report.slabs.size() == b.r.report.slabs.size());
        for (std::size_t k = 0; k < a.value.report.slabs.size(); ++k)
            CHECK(describe_slab(a.value.report.slabs[k].mapping) ==
                  describe_slab(b.r.report.slabs[k].mapping));
        // The trace is sized like the report and counts the same tetrahedra.
        REQUIRE(b.trace.slices.size() == stack.slices.size());
        REQUIRE(b.trace.slabs.size() == b.r.report.slabs.size());
        for (std::size_t k = 0; k < b.trace.slabs.size(); ++k)
            CHECK(b.trace.slabs[k].tetrahedra == b.r.report.slabs[k].tetrahedra);
    }
}

TEST_CASE("report: the page is self-contained, well formed, and the same for any thread count") {
    const Stack stack = demo();
    const Traced one = run(stack, 1), two = run(stack, 2);
    const std::string page = report_html(one.r, one.trace, no_timings());
    CHECK(check_report_html(page) == "");
    CHECK(page == report_html(two.r, two.trace, no_timings()));
    CHECK(page.find("<script src") == std::string::npos);
    CHECK(page.find("<link") == std::string::npos);
    CHECK(page.find("id=\"timings\"") == std::string::npos);
    CHECK(report_html(one.r, one.trace).find("id=\"timings\"") != std::string::npos);
}

TEST_CASE("report: the page checker finds unbalanced tags and external references") {
    CHECK(check_report_html("<html><body><div></div></body></html>") == "");
    CHECK(check_report_html("<div><script>if (a < b) x = '</div>';</script></div>") == "");
    CHECK(check_report_html("<div><span></div>") != "");
    CHECK(check_report_html("<div>") != "");
    CHECK(check_report_html("<img src=\"http://example.org/x.png\"/>") != "");
    CHECK(check_report_html("<style>@import 'x.css';</style>") != "");
    CHECK(check_report_html("<a href=\"https://example.org\">x</a>") != "");
}

TEST_CASE("report: each slab section draws what the pipeline reported") {
    for (const Stack& stack : {demo(), shapes::plate_with_holes(2, 4, 24)}) {
        const Traced t = run(stack);
        const ReconstructReport& rep = t.r.report;
        const std::string page = report_html(t.r, t.trace, no_timings());
        REQUIRE(check_report_html(page) == "");
        CHECK(count(page, "<section class=\"slab\"") == rep.slabs.size());
        std::size_t contours = 0;
        for (const Slice& s : stack.slices) contours += s.contours.size();
        CHECK(count(page, "<g class=\"reeb-node\">") == contours);
        const std::size_t n = stack.slices.size();
        for (std::size_t k = 0; k <= n; ++k) {
            CAPTURE(k);
            const std::string sec = section(page, k);
            REQUIRE(!sec.empty());
            const SlabMapping& m = rep.slabs[k].mapping;
            const std::size_t nl = k > 0 ? stack.slices[k - 1].contours.size() : 0;
            const std::size_t nu = k < n ? stack.slices[k].contours.size() : 0;
            CHECK(count(sec, "<path class=\"contour ") == nl + nu);
            CHECK(count(sec, "<g class=\"group") == m.groups.size());
            CHECK(count(sec, "<g class=\"group dropped") ==
                  m.groups.size() - static_cast<std::size_t>(std::count_if(
                                        m.screening.begin(), m.screening.end(),
                                        [](const Screening& s) { return s.kept(); })));
            CHECK(count(sec, "<g class=\"call\"") == m.calls.size());
            CHECK(count(sec, "<li class=\"event\"") == m.events.size());
            // Steiner points drawn = those the conforming step counted on both slices.
            std::uint64_t steiner = 0;
            if (k > 0) steiner += rep.conform[k - 1].steiner_delaunay + rep.conform[k - 1].steiner_gabriel;
            if (k < n) steiner += rep.conform[k].steiner_delaunay + rep.conform[k].steiner_gabriel;
            CHECK(count(sec, "class=\"pt steiner\"") == steiner);
            std::uint64_t interior = 0;
            if (k > 0) interior += rep.conform[k - 1].interior_points;
            if (k < n) interior += rep.conform[k].interior_points;
            CHECK(count(sec, "class=\"pt interior\"") == interior);
            // One DT panel per real slice of the slab.
            CHECK(count(sec, "<svg class=\"panel dt ") == (k > 0) + (k < n));
            // Every positive overlap of a related pair is drawn.
            if (k > 0 && k < n) CHECK(count(sec, "<path class=\"overlap\"") > 0);
        }
    }
}

TEST_CASE("report: the 3D view carries every mesh triangle, tagged by slab") {
    const Traced t = run(demo());
    const std::string page = report_html(t.r, t.trace, no_timings());
    const std::size_t a = page.find("\"slab\":["), b = page.find(']', a);
    REQUIRE(a != std::string::npos);
    const std::string tags = page.substr(a + 8, b - a - 8);
    CHECK(count(tags, ",") + 1 == t.r.mesh.triangles.size());
    // Lateral triangles (between two slices) exist in every real slab.
    for (std::size_t k = 1; k < t.trace.slices.size(); ++k)
        CHECK(count("," + tags + ",", "," + std::to_string(k) + ",") > 0);
    CHECK(page.find("<canvas id=\"view3d\"") != std::string::npos);
}

TEST_CASE("report: the direct-BG baseline traces one call per slab and no groups") {
    const Stack stack = demo();
    ReconstructOptions plain;
    plain.method = Method::DirectBG;
    plain.threads = 1;
    Result<Reconstruction> a = reconstruct(stack, plain);
    REQUIRE(a.ok());
    ReconstructTrace trace;
    ReconstructOptions traced = plain;
    traced.trace = &trace;
    Result<Reconstruction> b = reconstruct(stack, traced);
    REQUIRE(b.ok());
    CHECK(a.value.mesh.triangles == b.value.mesh.triangles);
    const std::string page = report_html(b.value, trace, no_timings());
    CHECK(check_report_html(page) == "");
    CHECK(count(page, "<g class=\"group") == 0);
    for (std::size_t k = 1; k < stack.slices.size(); ++k) {
        CAPTURE(k);
        CHECK(trace.slabs[k].tetrahedra == b.value.report.slabs[k].tetrahedra);
        CHECK(!trace.slabs[k].footprint.empty());
        CHECK(std::all_of(trace.slabs[k].footprint.begin(), trace.slabs[k].footprint.end(),
                          [](const TetFootprint& f) { return f.call == 0; }));
        CHECK(count(section(page, k), "<svg class=\"panel footprint") == 1);
    }
}

TEST_CASE("report: limits leave drawings out and say so; one slab only") {
    const Traced t = run(demo());
    ReportOptions o = no_timings();
    o.max_dt_vertices = 10;
    o.max_mesh_triangles = 10;
    o.max_footprint = 10;
    const std::string small = report_html(t.r, t.trace, o);
    CHECK(check_report_html(small) == "");
    CHECK(small.find("<svg class=\"panel dt") == std::string::npos);
    CHECK(small.find("<svg class=\"panel footprint") == std::string::npos);
    CHECK(small.find("<canvas") == std::string::npos);
    CHECK(count(small, "not drawn") >= 2 * t.trace.slices.size());
    CHECK(small.size() < report_html(t.r, t.trace, no_timings()).size() / 3);

    // A page budget of two slabs' DTs: the rest say so and draw no DT.
    o = no_timings();
    o.max_page_dt_vertices = t.trace.slices[0].sub.points.size() * 2 + t.trace.slices[1].sub.points.size();
    const std::string budget = report_html(t.r, t.trace, o);
    CHECK(check_report_html(budget) == "");
    CHECK(count(budget, "<svg class=\"panel dt ") == 3);  // slab 0: one slice; slab 1: two
    CHECK(count(budget, "max_page_dt_vertices") == t.trace.slices.size() + 1 - 2);

    o = no_timings();
    o.slab = 2;  // slices 2 and 3: report slab 3
    const std::string one = report_html(t.r, t.trace, o);
    CHECK(check_report_html(one) == "");
    CHECK(count(one, "<section class=\"slab\"") == 1);
    CHECK(!section(one, 3).empty());
}

}  // TEST_SUITE
