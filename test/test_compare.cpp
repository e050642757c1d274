// Tests of compare() (compare.hpp): the point-triangle distance against a
// brute-force oracle, known answers for translated cubes, compare(truth,
// truth), reconstructions of analytic shapes against their analytic meshes,
// section topology on hand-made slices, an open reconstruction, and the
// mesh_io vertex merge.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "cmbg/compare.hpp"
#include "cmbg/mesh_io.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/slice.hpp"
#include "test_brep_factories.hpp"
#include "test_rng.hpp"
#include "test_shapes.hpp"

using namespace cmbg;

namespace {

/// A UV sphere of radius r: n meridians, m parallels (poles as single vertices), outward.
TriangleMesh uv_sphere(double r, std::uint32_t n, std::uint32_t m) {
    TriangleMesh s;
    s.vertices.push_back({0, 0, -r});
    for (std::uint32_t j = 1; j < m; ++j) {
        const double th = -shapes::kPi / 2 + shapes::kPi * j / m;
        for (std::uint32_t i = 0; i < n; ++i) {
            const double ph = 2 * shapes::kPi * i / n;
            s.vertices.push_back({r * std::cos(th) * std::cos(ph), r * std::cos(th) * std::sin(ph),
                                  r * std::sin(th)});
        }
    }
    s.vertices.push_back({0, 0, r});
    const std::uint32_t top = static_cast<std::uint32_t>(s.vertices.size() - 1);
    auto id = [&](std::uint32_t j, std::uint32_t i) { return 1 + (j - 1) * n + i % n; };
    for (std::uint32_t i = 0; i < n; ++i) s.triangles.push_back({0, id(1, i + 1), id(1, i)});
    for (std::uint32_t j = 1; j + 1 < m; ++j)
        for (std::uint32_t i = 0; i < n; ++i) {
            s.triangles.push_back({id(j, i), id(j, i + 1), id(j + 1, i + 1)});
            s.triangles.push_back({id(j, i), id(j + 1, i + 1), id(j + 1, i)});
        }
    for (std::uint32_t i = 0; i < n; ++i) s.triangles.push_back({id(m - 1, i), id(m - 1, i + 1), top});
    return s;
}

/// Mid-planes between the slices of a stack.
std::vector<double> mids(const Stack& s) {
    std::vector<double> h;
    for (std::size_t k = 0; k + 1 < s.slices.size(); ++k)
        h.push_back(0.5 * (s.slices[k].z + s.slices[k + 1].z));
    return h;
}

ComparisonReport compare_ok(const TriangleMesh& r, const TriangleMesh& t,
                            const std::vector<double>& h, std::uint32_t samples = 4000) {
    CompareOptions o;
    o.samples = samples;
    const Result<ComparisonReport> c = compare(r, t, h, o);
    REQUIRE_MESSAGE(c.ok(), c.error.to_string());
    CHECK(check(c.value) == "");
    return c.value;
}

TriangleMesh reconstructed(const Stack& s, Method method = Method::ContourMapBG) {
    ReconstructOptions o;
    o.threads = 1;
    o.method = method;
    const Result<Reconstruction> r = reconstruct(s, o);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    return r.value.mesh;
}

/// A slice of the given contours at z.
Slice slice_of(std::vector<Contour> cs, double z = 0.0) {
    Slice s;
    s.z = z;
    s.contours = std::move(cs);
    return s;
}

}  // namespace

TEST_SUITE("compare") {

TEST_CASE("point-triangle distance agrees with a dense barycentric search") {
    testrng::SplitMix64 rng(17);
    constexpr int kSteps = 200;
    for (int trial = 0; trial < 40; ++trial) {
        Point3 v[3], p;
        for (Point3& q : v) q = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        p = {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
        double brute = 1e300, longest = 0;
        for (int a = 0; a < 3; ++a) {
            const Point3 &x = v[a], &y = v[(a + 1) % 3];
            longest = std::max(longest, std::hypot(x.x - y.x, x.y - y.y, x.z - y.z));
        }
        for (int i = 0; i <= kSteps; ++i)
            for (int j = 0; i + j <= kSteps; ++j) {
                const double u = double(i) / kSteps, w = double(j) / kSteps, t = 1 - u - w;
                const Point3 q{t * v[0].x + u * v[1].x + w * v[2].x,
                               t * v[0].y + u * v[1].y + w * v[2].y,
                               t * v[0].z + u * v[1].z + w * v[2].z};
                brute = std::min(brute, std::hypot(p.x - q.x, p.y - q.y, p.z - q.z));
            }
        const double d = point_triangle_distance(p, v[0], v[1], v[2]);
        CHECK(d <= brute + 1e-12);                    // the exact minimum is below any sample
        CHECK(d >= brute - longest / kSteps - 1e-12);  // and within the sample spacing of it
    }
}

TEST_CASE("a unit cube against itself moved by 0.1: Hausdorff 0.1, IoU 0.9 / 1.1") {
    const TriangleMesh a = testmesh::cube();
    TriangleMesh b = a;
    for (Point3& p : b.vertices) p.x += 0.1;
    const ComparisonReport r = compare_ok(b, a, {0.25, 0.5, 0.75});
    // Corners of either cube lie 0.1 from the other's x face; nothing is farther.
    CHECK(r.hausdorff * r.diagonal == doctest::Approx(0.1).epsilon(1e-9));
    CHECK(r.diagonal == doctest::Approx(std::sqrt(3.0)));
    CHECK(r.mean_distance > 0);
    CHECK(r.mean_distance < r.hausdorff);
    CHECK(r.volume_ratio == doctest::Approx(1.0));
    REQUIRE(r.planes.size() == 3);
    for (const PlaneComparison& p : r.planes) {
        CHECK(p.topology_match);
        CHECK(p.iou == doctest::Approx(0.9 / 1.1));
    }
    CHECK(r.topology_match_fraction == 1.0);
    CHECK(r.recon.genus == 0);
    CHECK(r.truth.components == 1);
}

TEST_CASE("compare(truth, truth): IoU 1, distance 0, every plane matches") {
    for (const TriangleMesh& m : {testmesh::torus(32, 16), testmesh::double_torus(),
                                  uv_sphere(1.0, 24, 12)}) {
        SliceOptions so;
        so.count = 9;
        so.mid = true;
        const Result<Stack> mid = slice_mesh(m, so);
        REQUIRE(mid.ok());
        CompareOptions o;
        o.samples = 3000;
        const Result<ComparisonReport> c = compare(m, m, mid.value, o);
        REQUIRE(c.ok());
        const ComparisonReport& r = c.value;
        CHECK(check(r) == "");
        CHECK(r.planes.size() == 8);
        CHECK(r.topology_match_fraction == 1.0);
        CHECK(r.mean_iou == doctest::Approx(1.0).epsilon(1e-12));
        CHECK(r.hausdorff < 1e-12);
        CHECK(r.volume_ratio == 1.0);
        CHECK(r.recon.genus == r.truth.genus);
        CHECK(r.recon.valid_solid);
    }
}

TEST_CASE("sphere and torus stacks reconstruct close to their analytic meshes") {
    struct Case {
        const char* name;
        Stack stack;
        TriangleMesh truth;
        int genus;
        double min_volume_ratio;
    };
    // The stacks cover z in [-(1 - 1/n), 1 - 1/n] of the truth's [-1, 1]: the
    // lost caps make the volume a little smaller and bound the Hausdorff
    // distance below by about the cap height (1/16 - 1/20 of the diagonal).
    Case cases[] = {
        {"sphere", shapes::sphere(1.0, 16, 48), uv_sphere(1.0, 96, 48), 0, 0.97},
        {"torus", shapes::torus(2.0, 1.0, 16, 48), testmesh::torus(96, 48), 1, 0.95},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        const TriangleMesh r = reconstructed(c.stack);
        const ComparisonReport rep = compare_ok(r, c.truth, mids(c.stack));
        CHECK(rep.recon.valid_solid);
        CHECK(rep.recon.genus == c.genus);
        CHECK(rep.truth.genus == c.genus);
        CHECK(rep.volume_ratio < 1.0);
        CHECK(rep.volume_ratio > c.min_volume_ratio);
        CHECK(rep.hausdorff < 0.05);
        CHECK(rep.mean_distance < 0.005);
        CHECK(rep.topology_match_fraction == 1.0);
        CHECK(rep.mean_iou > 0.97);
    }
}

TEST_CASE("sections: partners by overlap, nesting, counts, order does not matter") {
    const Contour big = shapes::circle(0, 0, 2.0, 32), hole = shapes::circle(0, 0, 1.0, 24);
    const Contour left = shapes::circle(-3, 0, 0.8, 16), right = shapes::circle(3, 0, 0.8, 16);
    // Same contours in another order: a match, IoU 1.
    PlaneComparison p = compare_sections(slice_of({big, hole, left}), slice_of({left, hole, big}));
    CHECK(p.topology_match);
    CHECK(p.iou == doctest::Approx(1.0));
    // An annulus against a disc: one contour short.
    p = compare_sections(slice_of({big, hole}), slice_of({big}));
    CHECK_FALSE(p.topology_match);
    const double disc = signed_area(big.points), inner = signed_area(hole.points);
    CHECK(p.iou == doctest::Approx((disc - inner) / disc));
    // Two discs against one disc covering both, plus an island far away: the
    // counts agree but the big disc is partner of only one of the two.
    const Contour cover = shapes::circle(0, 0, 4.5, 48), far = shapes::circle(20, 0, 0.5, 8);
    p = compare_sections(slice_of({left, right}), slice_of({cover, far}));
    CHECK_FALSE(p.topology_match);
    // A hole moved into the other of two solids: depths agree, parents do not.
    const Contour a = shapes::circle(-3, 0, 1.5, 32), b = shapes::circle(3, 0, 1.5, 32);
    const Contour ha = shapes::circle(-3, 0, 0.5, 16), hb = shapes::circle(3, 0, 0.5, 16);
    p = compare_sections(slice_of({a, b, ha}), slice_of({a, b, hb}));
    CHECK_FALSE(p.topology_match);
    p = compare_sections(slice_of({a, b, ha}), slice_of({b, ha, a}));
    CHECK(p.topology_match);
    // Empty against empty: a match of nothing, IoU 1; empty against a disc: IoU 0.
    p = compare_sections(slice_of({}), slice_of({}));
    CHECK(p.topology_match);
    CHECK(p.iou == 1.0);
    p = compare_sections(slice_of({}), slice_of({a}));
    CHECK_FALSE(p.topology_match);
    CHECK(p.iou == 0.0);
    // A self-crossing section cannot be compared: reported, no match.
    Contour bow;
    bow.points = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
    p = compare_sections(slice_of({a}), slice_of({bow}));
    CHECK_FALSE(p.topology_match);
    CHECK(p.problem.find("reconstructed section invalid") != std::string::npos);
}

TEST_CASE("a reconstruction with a hole: reported open, distances still measured") {
    const TriangleMesh t = testmesh::torus(32, 16);
    TriangleMesh r = t;
    r.triangles.erase(r.triangles.begin());  // spans z in [0, 0.38]
    const ComparisonReport rep = compare_ok(r, t, {-0.5, 0.125, 0.5});
    CHECK_FALSE(rep.recon.closed_manifold);
    CHECK(rep.truth.closed_manifold);
    REQUIRE(rep.planes.size() == 3);
    CHECK(rep.planes[0].topology_match);
    CHECK_FALSE(rep.planes[1].topology_match);
    CHECK(rep.planes[1].problem.find("cannot be cut") != std::string::npos);
    CHECK(rep.planes[2].topology_match);
    // Every point of the open mesh lies on the truth; the truth's points in
    // the missing triangle are within its size of the rest.
    CHECK(rep.recon_to_truth_max < 1e-12);
    CHECK(rep.truth_to_recon_max > 0);
    CHECK(rep.truth_to_recon_max < 0.1);
}

TEST_CASE("bad input: empty meshes, bad indices, heights not increasing") {
    const TriangleMesh c = testmesh::cube();
    CHECK(compare(TriangleMesh{}, c, std::vector<double>{0.5}).error.code ==
          ErrorCode::InvalidArgument);
    TriangleMesh bad = c;
    bad.triangles[0][1] = 99;
    CHECK_FALSE(compare(bad, c, std::vector<double>{0.5}).ok());
    CHECK_FALSE(compare(c, c, std::vector<double>{0.6, 0.4}).ok());
    Stack mid;
    mid.slices.resize(2);
    mid.slices[0].z = 0.5;
    mid.slices[1].z = 0.5;
    CHECK_FALSE(compare(c, c, mid).ok());
    // No planes at all: only the surfaces are compared.
    const Result<ComparisonReport> none = compare(c, c, std::vector<double>{});
    REQUIRE(none.ok());
    CHECK(none.value.planes.empty());
    CHECK(none.value.topology_match_fraction == 1.0);
}

TEST_CASE("the report is deterministic, and its JSON names every figure") {
    const TriangleMesh t = testmesh::torus(24, 12);
    TriangleMesh r = t;
    for (Point3& p : r.vertices) p.z *= 1.05;
    const ComparisonReport a = compare_ok(r, t, {-0.3, 0.3});
    const ComparisonReport b = compare_ok(r, t, {-0.3, 0.3});
    CHECK(to_json(a) == to_json(b));
    const std::string j = to_json(a);
    for (const char* k : {"\"planes\"", "\"topology_match_fraction\"", "\"mean_iou\"",
                          "\"hausdorff\"", "\"mean_distance\"", "\"volume_ratio\"", "\"genus\"",
                          "\"components\"", "\"closed_manifold\""})
        CHECK(j.find(k) != std::string::npos);
    CHECK(a.volume_ratio == doctest::Approx(1.05).epsilon(1e-9));  // scaling z scales volume
    CHECK(to_text(a).find("volume ratio") != std::string::npos);
}

TEST_CASE("slice_mesh_at: the same stack as slice_mesh at the same heights; bad heights") {
    const TriangleMesh t = testmesh::torus(24, 12);
    SliceOptions so;
    so.count = 7;
    const Result<Stack> a = slice_mesh(t, so);
    REQUIRE(a.ok());
    std::vector<double> h;
    for (const Slice& s : a.value.slices) h.push_back(s.z);
    const Result<Stack> b = slice_mesh_at(t, h, SliceAxis::Z);
    REQUIRE(b.ok());
    REQUIRE(b.value.slices.size() == a.value.slices.size());
    for (std::size_t k = 0; k < h.size(); ++k) {
        CHECK(b.value.slices[k].z == a.value.slices[k].z);
        REQUIRE(b.value.slices[k].contours.size() == a.value.slices[k].contours.size());
        for (std::size_t c = 0; c < a.value.slices[k].contours.size(); ++c)
            CHECK(b.value.slices[k].contours[c].points == a.value.slices[k].contours[c].points);
    }
    // A height on a vertex (z = 0 has a ring of them) is nudged off it.
    const Result<Stack> on = slice_mesh_at(t, {0.0}, SliceAxis::Z);
    REQUIRE(on.ok());
    CHECK(on.value.slices[0].z > 0.0);
    CHECK(slice_mesh_at(t, {0.5, 0.5}, SliceAxis::Z).error.code == ErrorCode::InvalidArgument);
    CHECK(slice_mesh_at(t, {}, SliceAxis::Z).error.code == ErrorCode::InvalidArgument);
    CHECK(slice_mesh_at(t, {std::nan("")}, SliceAxis::Z).error.where.slice == 0);
}

TEST_CASE("mesh_io: coincident vertices merge into the lowest index, order kept") {
    TriangleMesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {-0.0, 0, 0}, {0, 0, 1}};
    m.triangles = {{0, 1, 2}, {4, 2, 3}, {5, 3, 4}, {0, 1, 9}};
    CHECK(merge_coincident_vertices(m) == 2);
    REQUIRE(m.vertices.size() == 4);
    CHECK(m.vertices[3] == Point3{0, 0, 1});
    CHECK(m.triangles[1] == std::array<std::uint32_t, 3>{0, 2, 1});
    CHECK(m.triangles[2] == std::array<std::uint32_t, 3>{3, 1, 0});
    CHECK(m.triangles[3][2] == 9);  // out of range stays
    // A soup of a torus (every corner its own vertex) becomes the torus again.
    const TriangleMesh t = testmesh::torus(12, 8);
    TriangleMesh soup;
    for (const auto& tri : t.triangles) {
        const std::uint32_t base = static_cast<std::uint32_t>(soup.vertices.size());
        for (std::uint32_t v : tri) soup.vertices.push_back(t.vertices[v]);
        soup.triangles.push_back({base, base + 1, base + 2});
    }
    CHECK_FALSE(check(soup, {false}).is_closed_manifold());
    const std::size_t copies = 3 * t.triangles.size() - t.vertices.size();
    CHECK(merge_coincident_vertices(soup) == copies);
    CHECK(soup.vertices.size() == t.vertices.size());
    const MeshReport rep = check(soup, {false});
    CHECK(rep.is_closed_manifold());
    REQUIRE(rep.components.size() == 1);
    CHECK(rep.components[0].genus == 1);
}

}  // TEST_SUITE
