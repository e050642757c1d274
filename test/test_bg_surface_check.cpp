// check_slab_surface (bg_surface.cpp: edges in rows per tail vertex)
// against its first version (a sort of all directed edges and binary
// searches), kept here as the oracle: the same verdict and the same first
// violation on valid slab surfaces and on corrupted ones (triangles
// dropped, doubled, flipped, added, vertices moved).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "cmbg/bg.hpp"
#include "cmbg/delaunay.hpp"
#include "test_bg_util.hpp"
#include "test_rng.hpp"

using namespace cmbg;

namespace {
namespace oracle {

std::string check_slab_surface_reference(const SliceTriangulation& lower, const SliceTriangulation& upper,
                               const SlabSurface& surface) {
    // Directed edges as sorted keys (a << 32 | b); a flat sort instead of a
    // map (this check runs on every BG call of the pipeline).
    auto key = [](std::uint32_t a, std::uint32_t b) {
        return (static_cast<std::uint64_t>(a) << 32) | b;
    };
    std::vector<std::uint64_t> uses;
    uses.reserve(3 * (surface.lateral.size() + surface.caps.size()));
    for (const auto* tris : {&surface.lateral, &surface.caps})
        for (const auto& t : *tris)
            for (int k = 0; k < 3; ++k) uses.push_back(key(t[k], t[(k + 1) % 3]));
    std::sort(uses.begin(), uses.end());
    // Expected border: contour halfedges, lower in the inside triangle's
    // direction, upper reversed.
    std::vector<std::uint64_t> border;
    const std::uint32_t nlo = static_cast<std::uint32_t>(lower.points.size());
    auto contour_edges = [&](const SliceTriangulation& t, std::uint32_t off, bool reverse) {
        for (std::uint32_t e = 0; e < t.triangles.size(); ++e) {
            if (!t.inside[e / 3]) continue;
            const std::uint32_t tw = t.halfedges[e];
            if (tw != kNone && t.inside[tw / 3]) continue;
            const std::uint32_t a = off + t.triangles[e];
            const std::uint32_t b = off + t.triangles[e % 3 == 2 ? e - 2 : e + 1];
            border.push_back(reverse ? key(b, a) : key(a, b));
        }
    };
    contour_edges(lower, 0, false);
    contour_edges(upper, nlo, true);
    std::sort(border.begin(), border.end());
    border.erase(std::unique(border.begin(), border.end()), border.end());
    auto count = [&uses](std::uint64_t e) {
        const auto r = std::equal_range(uses.begin(), uses.end(), e);
        return static_cast<int>(r.second - r.first);
    };
    auto is_border = [&border](std::uint64_t e) {
        return std::binary_search(border.begin(), border.end(), e);
    };
    auto reversed = [](std::uint64_t e) { return (e << 32) | (e >> 32); };
    auto name = [](std::uint64_t e) {
        return std::to_string(e >> 32) + "-" + std::to_string(e & 0xffffffffu);
    };
    for (std::size_t i = 0; i < uses.size();) {
        const std::uint64_t e = uses[i];
        std::size_t j = i;
        while (j < uses.size() && uses[j] == e) ++j;
        const int k = static_cast<int>(j - i);
        i = j;
        const std::uint64_t rev = reversed(e);
        const int back = count(rev);
        if (k > 1) return "edge " + name(e) + " is used " + std::to_string(k) + " times in one direction";
        if (is_border(e)) {
            if (back != 0) return "contour edge " + name(e) + " is not on the border";
        } else if (back != 1) {
            return is_border(rev) ? "contour edge " + name(rev) + " is used in the wrong direction"
                                  : "edge " + name(e) + " is on the border but is no contour edge";
        }
    }
    for (const std::uint64_t e : border)
        if (count(e) == 0) return "contour edge " + name(e) + " is missing from the surface";
    return "";
}

}  // namespace oracle

SliceTriangulation disk_slice(testrng::SplitMix64& rng, int n) {
    std::vector<Point2> p(n);
    for (Point2& v : p) v = {rng.uniform(), rng.uniform()};
    const Triangulation dt = triangulate(p);
    SliceTriangulation t = bgtest::as_slice(p, dt, 0);
    t.inside.clear();
    const double cx = rng.uniform(0.3, 0.7), cy = rng.uniform(0.3, 0.7), r = rng.uniform(0.15, 0.4);
    for (std::size_t k = 0; k < dt.triangle_count(); ++k) {
        double gx = 0, gy = 0;
        for (int c = 0; c < 3; ++c) {
            gx += p[t.triangles[3 * k + c]].x / 3;
            gy += p[t.triangles[3 * k + c]].y / 3;
        }
        t.inside.push_back((gx - cx) * (gx - cx) + (gy - cy) * (gy - cy) < r * r ? 1 : 0);
    }
    return t;
}

}  // namespace

TEST_SUITE("bg") {

TEST_CASE("check_slab_surface = its first version on valid and corrupted surfaces") {
    testrng::SplitMix64 rng(99);
    int valid = 0, caught = 0;
    for (int c = 0; c < 40; ++c) {
        const SliceTriangulation lo = disk_slice(rng, 40 + rng.below(300));
        const SliceTriangulation hi = disk_slice(rng, 40 + rng.below(300));
        const SlabSurface s = extract_slab_surface(lo, hi, build_slab_tetrahedra(lo, hi));
        const std::string verdict = check_slab_surface(lo, hi, s);
        CHECK(verdict == oracle::check_slab_surface_reference(lo, hi, s));
        valid += verdict.empty() ? 1 : 0;
        const std::uint32_t nv = static_cast<std::uint32_t>(lo.points.size() + hi.points.size());
        for (int m = 0; m < 10; ++m) {
            SlabSurface x = s;
            auto& list = (rng.below(3) == 0 || x.lateral.empty()) ? x.caps : x.lateral;
            if (list.empty()) continue;
            const std::size_t i = static_cast<std::size_t>(rng.below(static_cast<int>(list.size())));
            switch (rng.below(5)) {
                case 0: list.erase(list.begin() + static_cast<std::ptrdiff_t>(i)); break;
                case 1: list.push_back(list[i]); break;
                case 2: std::swap(list[i][1], list[i][2]); break;
                case 3: list.push_back({list[i][0], list[i][1], static_cast<std::uint32_t>(rng.below(static_cast<int>(nv)))}); break;
                default: list[i][rng.below(3)] = static_cast<std::uint32_t>(rng.below(static_cast<int>(nv))); break;
            }
            const std::string got = check_slab_surface(lo, hi, x);
            CHECK(got == oracle::check_slab_surface_reference(lo, hi, x));
            caught += got.empty() ? 0 : 1;
        }
    }
    CHECK(valid > 30);   // extract_slab_surface's output is valid
    CHECK(caught > 200);  // and most corruptions are found
}

}  // TEST_SUITE
