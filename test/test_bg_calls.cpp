// Issue 6: with the mapping groups (Method::ContourMapBG) no surface
// triangle joins contours that are not in the same surfacing call. Every
// output vertex is mapped back to its slice (exact z) and contour (exact
// x, y among the slice's subdivided points, recomputed here with the same
// public steps as the pipeline: normalise + validate, forest, orientation,
// conforming subdivision with interior points); then each triangle's
// contours must lie in one call of its slab's depurated mapping: a lateral
// triangle in one call of the slab between its two slices, a cap triangle in
// one call of the slab below or above on its side. A call is one the slab
// built: a mapping call, or a merged call of the surfacing fallback
// (SlabReport::merges, calls whose triangles crossed). Long edges are split
// here, before the pipeline (which is told not to), so the subdivided points
// are reproduced exactly. Direct BG (one call over everything) is checked
// against the same calls as a control: it must join contours of different
// calls somewhere on the paper's examples.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cmbg/clip.hpp"
#include "cmbg/delaunay.hpp"
#include "cmbg/forest.hpp"
#include "cmbg/io.hpp"
#include "cmbg/reconstruct.hpp"
#include "test_paper_examples.hpp"
#include "test_shapes.hpp"

using namespace cmbg;
using namespace shapes;

namespace {

/// Edges longer than max_len split evenly (the test's own densification).
void densify(Stack& st, double max_len) {
    for (Slice& s : st.slices)
        for (Contour& c : s.contours) {
            Ring out;
            const std::size_t n = c.points.size();
            for (std::size_t i = 0; i < n; ++i) {
                const Point2 a = c.points[i], b = c.points[(i + 1) % n];
                out.push_back(a);
                const int parts = static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / max_len));
                for (int j = 1; j < parts; ++j) {
                    const double t = static_cast<double>(j) / parts;
                    out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
                }
            }
            c.points = out;
            c.lines.clear();
        }
}

/// A rectangle slice of the paper's examples: each contour the union of its tiles.
Slice rect_slice(const maptest::RectSlice& rs, double z) {
    Slice s;
    s.z = z;
    for (const maptest::RectContour& c : rs.contours) {
        Region u;
        for (const maptest::Rect& r : c.tiles) {
            PolygonWithHoles p;
            p.outer = {{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}};
            u = u.empty() ? Region{p} : unite(u, Region{p});
        }
        REQUIRE(u.size() == 1);
        Contour k;
        k.points = u[0].outer;
        s.contours.push_back(k);
    }
    return s;
}

/// Per slice: exact (x, y) -> contour, over the points the pipeline will use.
std::vector<std::map<std::pair<double, double>, std::uint32_t>> provenance(
    Stack st, const ReconstructOptions& options) {
    const ValidationReport v = normalize_and_validate(st);
    REQUIRE_MESSAGE(v.error.ok(), v.error.to_string());
    std::vector<std::map<std::pair<double, double>, std::uint32_t>> out(st.slices.size());
    for (std::size_t i = 0; i < st.slices.size(); ++i) {
        Slice& s = st.slices[i];
        const Forest f = build_forest(s);
        std::vector<Repair> repairs;
        (void)normalize_orientation(s, f, static_cast<int>(i), repairs);
        ConformOptions co = options.conform;
        co.interior_points = options.interior_points;
        const Result<ConformingSlice> cs = subdivide_slice(s, static_cast<int>(i), co);
        REQUIRE(cs.ok());
        const SubdividedSlice& sub = cs.value.sub;
        for (std::uint32_t p = 0; p < sub.points.size(); ++p) {
            const auto key = std::make_pair(sub.points[p].x, sub.points[p].y);
            const auto it = out[i].find(key);
            REQUIRE((it == out[i].end() || it->second == sub.contour_of[p]));
            out[i][key] = sub.contour_of[p];
        }
    }
    return out;
}

bool includes(const std::vector<std::uint32_t>& sorted, const std::set<std::uint32_t>& want) {
    return std::all_of(want.begin(), want.end(), [&](std::uint32_t c) {
        return std::binary_search(sorted.begin(), sorted.end(), c);
    });
}

/// The calls slab s built as (lower, upper) contour sets: the mapping's
/// calls, except those the surfacing fallback merged, and the merged calls.
std::vector<std::pair<std::vector<std::uint32_t>, std::vector<std::uint32_t>>> built_calls(
    const SlabReport& s) {
    std::vector<bool> merged(s.mapping.calls.size(), false);
    std::vector<std::pair<std::vector<std::uint32_t>, std::vector<std::uint32_t>>> out;
    for (const CallMerge& m : s.merges) {
        for (std::uint32_t c : m.calls) merged[c] = true;
        out.push_back({m.lower, m.upper});
    }
    for (std::size_t c = 0; c < s.mapping.calls.size(); ++c)
        if (!merged[c]) out.push_back({s.mapping.calls[c].lower, s.mapping.calls[c].upper});
    return out;
}

struct Tally {
    std::size_t lateral = 0, caps = 0, violations = 0, calls = 0;
};

/// Checks mesh (from any method) against the depurated calls in `calls_of`
/// (a ContourMapBG report of the same stack).
Tally tally(const Stack& st, const TriangleMesh& mesh, const ReconstructReport& calls_of,
            const std::vector<std::map<std::pair<double, double>, std::uint32_t>>& prov) {
    Tally t;
    for (const SlabReport& s : calls_of.slabs) t.calls += s.mapping.calls.size();
    std::vector<std::pair<std::uint32_t, std::uint32_t>> where;  // vertex -> (slice, contour)
    for (const Point3& p : mesh.vertices) {
        std::uint32_t slice = kNone;
        for (std::uint32_t i = 0; i < st.slices.size(); ++i)
            if (st.slices[i].z == p.z) slice = i;
        REQUIRE(slice != kNone);
        const auto it = prov[slice].find({p.x, p.y});
        REQUIRE_MESSAGE(it != prov[slice].end(), "vertex not among the subdivided points");
        where.push_back({slice, it->second});
    }
    const auto& slabs = calls_of.slabs;  // slabs[k]: lower slice k - 1, upper slice k
    for (const auto& tri : mesh.triangles) {
        std::uint32_t lo = kNone;
        for (std::uint32_t v : tri) lo = std::min(lo, where[v].first);
        std::set<std::uint32_t> lower, upper;
        for (std::uint32_t v : tri) (where[v].first == lo ? lower : upper).insert(where[v].second);
        bool ok = false;
        if (!upper.empty()) {
            ++t.lateral;
            for (const auto& c : built_calls(slabs[lo + 1]))
                ok |= includes(c.first, lower) && includes(c.second, upper);
        } else {
            ++t.caps;
            for (const auto& c : built_calls(slabs[lo])) ok |= includes(c.second, lower);
            for (const auto& c : built_calls(slabs[lo + 1])) ok |= includes(c.first, lower);
        }
        t.violations += ok ? 0 : 1;
    }
    return t;
}

/// Reconstructs st both ways; returns (contour-map-BG tally, direct-BG tally).
std::pair<Tally, Tally> run(Stack st, double max_len) {
    if (max_len > 0) densify(st, max_len);
    ReconstructOptions o;
    o.max_edge_fraction = 0.0;  // done above, so that the points are known
    const auto prov = provenance(st, o);
    const Result<Reconstruction> cm = reconstruct(st, o);
    REQUIRE_MESSAGE(cm.ok(), cm.error.to_string());
    o.method = Method::DirectBG;
    const Result<Reconstruction> bg = reconstruct(st, o);
    REQUIRE_MESSAGE(bg.ok(), bg.error.to_string());
    Stack norm = st;
    (void)normalize_and_validate(norm);
    return {tally(norm, cm.value.mesh, cm.value.report, prov),
            tally(norm, bg.value.mesh, cm.value.report, prov)};
}

}  // namespace

TEST_SUITE("bg") {

TEST_CASE("mapping groups: no surface triangle joins contours of different calls (paper examples)") {
    using namespace maptest;
    struct Example {
        const char* name;
        RectSlice lo, up;
    };
    const Example examples[] = {{"A", example_a_lower(), example_a_upper()},
                                {"B", example_b_lower(), example_b_upper()},
                                {"C", example_c_lower(), example_c_upper()}};
    std::size_t direct_violations = 0;
    for (const Example& e : examples) {
        const std::string name = e.name;
        CAPTURE(name);
        Stack st;
        st.slices = {rect_slice(e.lo, 0.0), rect_slice(e.up, 40.0)};
        const std::pair<Tally, Tally> both = run(st, 8.0);  // about 1/32 of the examples' diagonal
        const Tally& cm = both.first;
        const Tally& bg = both.second;
        MESSAGE("Example " << name << ": " << cm.calls << " calls, " << cm.lateral
                           << " lateral triangles; direct BG joins contours of different calls in "
                           << bg.violations << " triangles");
        CHECK(cm.calls > 2);
        CHECK(cm.lateral > 0);
        CHECK(cm.violations == 0);
        direct_violations += bg.violations;
    }
    CHECK(direct_violations > 0);  // the check can fail: direct BG does it
}

TEST_CASE("mapping groups: no surface triangle joins contours of different calls (demo, shapes)") {
    std::vector<std::pair<std::string, Stack>> stacks;
    const Result<Stack> demo = read_cnt_file("fixtures/demo.cnt");
    REQUIRE_MESSAGE(demo.ok(), demo.error.to_string());
    stacks.push_back({"demo.cnt", demo.value});
    stacks.push_back({"y branch", y_branch(5, 24)});
    stacks.push_back({"y branch reversed", y_branch(5, 24, true)});
    stacks.push_back({"two bodies", two_bodies(4, 24)});
    stacks.push_back({"nested shells", nested_shells(4, 24)});
    stacks.push_back({"plate with holes", plate_with_holes(3, 4, 24)});
    stacks.push_back({"cup", cup(5, 24)});
    for (const auto& entry : stacks) {
        const std::string& name = entry.first;
        CAPTURE(name);
        const Tally cm = run(entry.second, 0.0).first;
        CHECK(cm.lateral > 0);
        CHECK(cm.violations == 0);
    }
}

}  // TEST_SUITE
