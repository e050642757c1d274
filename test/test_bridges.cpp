// The seed's claim made measurable: surface triangles that join a lower and
// an upper contour whose regions do not overlap in projection ("bridges",
// the over-stretched branches of direct BG), counted on the paper's Examples
// A, B and C reconstructed both ways.
#include <doctest/doctest.h>

#include <cstdio>
#include <string>

#include "cmbg/clip.hpp"
#include "cmbg/reconstruct.hpp"
#include "test_paper_examples.hpp"

using namespace cmbg;
using namespace maptest;

namespace {

/// A rectangle slice as contours: each contour the union of its tiles.
Slice to_slice(const RectSlice& rs, double z) {
    Slice s;
    s.z = z;
    for (const RectContour& c : rs.contours) {
        Region u;
        for (const Rect& r : c.tiles) {
            PolygonWithHoles p;
            p.outer = {{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}};
            u = u.empty() ? Region{p} : unite(u, Region{p});
        }
        REQUIRE(u.size() == 1);
        REQUIRE(u[0].holes.empty());
        Contour k;
        k.points = u[0].outer;
        s.contours.push_back(k);
    }
    return s;
}

struct Counts {
    std::uint64_t bridges = 0;
    bool valid = false;
    std::size_t components = 0;
    std::uint64_t crossing_pairs = 0;  ///< between calls as the mapping made them
    std::size_t merges = 0;            ///< calls the surfacing fallback built from crossing ones
};

Counts run(const RectSlice& lo, const RectSlice& up, Method method, double max_edge_fraction) {
    Stack st;
    st.slices = {to_slice(lo, 0.0), to_slice(up, 40.0)};
    ReconstructOptions o;
    o.method = method;
    o.max_edge_fraction = max_edge_fraction;
    const Result<Reconstruction> r = reconstruct(st, o);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    Counts c;
    for (const SlabReport& s : r.value.report.slabs) {
        c.bridges += s.bridges;
        c.crossing_pairs += s.crossing_pairs;
        c.merges += s.merges.size();
    }
    c.valid = r.value.report.mesh.is_valid_solid();
    c.components = r.value.report.mesh.components.size();
    return c;
}

}  // namespace

TEST_SUITE("reconstruct") {

TEST_CASE("bridges: direct BG against contour-map-BG on the paper's Examples A, B, C") {
    struct Example {
        const char* name;
        RectSlice lo, up;
    };
    const Example examples[] = {{"A", example_a_lower(), example_a_upper()},
                                {"B", example_b_lower(), example_b_upper()},
                                {"C", example_c_lower(), example_c_upper()}};
    std::uint64_t total_bg = 0, total_cmbg = 0;
    for (const Example& e : examples) {
        const std::string name = e.name;
        CAPTURE(name);
        const double fraction = ReconstructOptions{}.max_edge_fraction;
        const Counts bg = run(e.lo, e.up, Method::DirectBG, fraction);
        const Counts cm = run(e.lo, e.up, Method::ContourMapBG, fraction);
        MESSAGE("Example " << std::string(e.name) << ": bridges direct BG " << bg.bridges
                           << ", contour-map-BG " << cm.bridges << "; valid solid " << bg.valid
                           << " / " << cm.valid << "; components " << bg.components << " / "
                           << cm.components);
        CHECK(cm.valid);
        CHECK(bg.valid);
        total_bg += bg.bridges;
        total_cmbg += cm.bridges;
    }
    // Measured, not tuned: the groups must not build more bridges than BG alone.
    CHECK(total_cmbg <= total_bg);
}

TEST_CASE("bridges: with only the rectangles' corners, separate calls' surfaces cross (regression)") {
    // Without resampling the long edges, the 1-handle call of Example B,
    // BG({A}, {1, 2}), spans the U's bay with faces that cut through the
    // column C -> 3 of another call. The surfacing fallback sees the
    // crossing and builds the crossing calls as one call (run_slab); before
    // it (main 6f0c1f9) the B-Rep check found the crossing in the output.
    const Counts raw = run(example_b_lower(), example_b_upper(), Method::ContourMapBG, 0.0);
    CHECK(raw.crossing_pairs > 0);
    CHECK(raw.merges >= 1);
    CHECK(raw.valid);
    const Counts fine = run(example_b_lower(), example_b_upper(), Method::ContourMapBG,
                            ReconstructOptions{}.max_edge_fraction);
    CHECK(fine.crossing_pairs == 0);
    CHECK(fine.merges == 0);
    CHECK(fine.valid);
}

}  // TEST_SUITE
