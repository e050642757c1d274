// test_reconstruct_assemble.cpp — the per-slab / per-plane assembly
// (reconstruct_assemble.cpp) against the whole-mesh steps it replaced,
// written here plainly: concatenate the slabs, cancel opposite pairs
// (grouped by vertex set in a std::map, in concatenation order), remove
// the vertex-connected parts without a lateral triangle (a union-find over
// all vertices), renumber the used vertices in global order. Random slab
// soups with caps of one plane from both slabs (opposite, same orientation,
// rotated, repeated), lateral duplicates, and flat islands, at 1, 2 and 3
// threads: the same mesh, the same counts.
#include <doctest/doctest.h>

#include <map>
#include <numeric>

#include "../src/reconstruct_internal.hpp"
#include "test_rng.hpp"

using namespace cmbg;

namespace {

using Tri = std::array<std::uint32_t, 3>;
using Slabs = std::vector<std::vector<Tri>>;

/// The whole-mesh assembly (the reference).
detail::AssemblyCounts reference(Slabs slabs, const std::vector<std::vector<Point2>>& points,
                                 const std::vector<double>& z, TriangleMesh& mesh) {
    std::vector<std::uint32_t> slice_begin(points.size() + 1, 0);
    for (std::size_t i = 0; i < points.size(); ++i)
        slice_begin[i + 1] = slice_begin[i] + static_cast<std::uint32_t>(points[i].size());
    std::vector<Tri> tris;
    for (const auto& s : slabs) tris.insert(tris.end(), s.begin(), s.end());
    detail::AssemblyCounts counts;
    // Cancellation: per vertex set, evens and odds in index order.
    std::map<Tri, std::pair<std::vector<std::size_t>, std::vector<std::size_t>>> groups;
    for (std::size_t i = 0; i < tris.size(); ++i) {
        Tri t = tris[i];
        while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};  // smallest first, same turn
        const bool odd = t[1] > t[2];
        Tri key = tris[i];
        std::sort(key.begin(), key.end());
        (odd ? groups[key].second : groups[key].first).push_back(i);
    }
    std::vector<bool> gone(tris.size(), false);
    for (const auto& g : groups) {
        const std::size_t c = std::min(g.second.first.size(), g.second.second.size());
        for (std::size_t k = 0; k < c; ++k) gone[g.second.first[k]] = gone[g.second.second[k]] = true;
        counts.cancelled_caps += c;
    }
    // Flat parts: components (shared vertices) without a lateral triangle.
    const std::uint32_t nv = slice_begin.back();
    std::vector<std::uint32_t> parent(nv);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t v) {
        while (parent[v] != v) v = parent[v];
        return v;
    };
    auto slice_of = [&](std::uint32_t v) {
        return std::upper_bound(slice_begin.begin(), slice_begin.end(), v) - slice_begin.begin() - 1;
    };
    for (std::size_t i = 0; i < tris.size(); ++i)
        if (!gone[i])
            for (std::uint32_t v : tris[i]) parent[find(v)] = find(tris[i][0]);
    std::vector<bool> lateral(nv, false);
    for (std::size_t i = 0; i < tris.size(); ++i) {
        const Tri& t = tris[i];
        if (!gone[i] && (slice_of(t[1]) != slice_of(t[0]) || slice_of(t[2]) != slice_of(t[0])))
            lateral[find(t[0])] = true;
    }
    for (std::size_t i = 0; i < tris.size(); ++i)
        if (!gone[i] && !lateral[find(tris[i][0])]) {
            gone[i] = true;
            ++counts.flat_triangles;
        }
    // Renumbering.
    std::vector<std::uint32_t> id(nv, kNone);
    for (std::size_t i = 0; i < tris.size(); ++i)
        if (!gone[i])
            for (std::uint32_t v : tris[i]) id[v] = 0;
    mesh = TriangleMesh{};
    for (std::uint32_t g = 0; g < nv; ++g) {
        if (id[g] == kNone) continue;
        id[g] = static_cast<std::uint32_t>(mesh.vertices.size());
        const auto s = static_cast<std::size_t>(slice_of(g));
        const Point2 p = points[s][g - slice_begin[s]];
        mesh.vertices.push_back({p.x, p.y, z[s]});
    }
    for (std::size_t i = 0; i < tris.size(); ++i)
        if (!gone[i]) mesh.triangles.push_back({id[tris[i][0]], id[tris[i][1]], id[tris[i][2]]});
    return counts;
}

/// A random stack of slab soups: n slices of random sizes; each slab gets
/// lateral triangles, flat ones in its planes (the last kIsland vertices
/// of a slice only in flat triangles: islands), and copies of earlier
/// triangles of the same class (rotated, some reversed).
void random_case(std::uint64_t seed, std::vector<std::vector<Point2>>& points, std::vector<double>& z,
                 Slabs& slabs) {
    constexpr int kIsland = 4;
    testrng::SplitMix64 rng(seed);
    const int n = rng.integer(1, 7);
    points.assign(static_cast<std::size_t>(n), {});
    z.assign(static_cast<std::size_t>(n), 0.0);
    std::vector<std::uint32_t> begin(static_cast<std::size_t>(n) + 1, 0);
    for (int i = 0; i < n; ++i) {
        const int m = rng.integer(kIsland + 3, 24);
        for (int v = 0; v < m; ++v) points[static_cast<std::size_t>(i)].push_back({rng.uniform(), rng.uniform()});
        z[static_cast<std::size_t>(i)] = i;
        begin[static_cast<std::size_t>(i) + 1] = begin[static_cast<std::size_t>(i)] + static_cast<std::uint32_t>(m);
    }
    auto vertex = [&](int slice, bool island) {
        const int m = static_cast<int>(points[static_cast<std::size_t>(slice)].size());
        const int v = island ? rng.integer(m - kIsland, m - 1) : rng.below(m - kIsland);
        return begin[static_cast<std::size_t>(slice)] + static_cast<std::uint32_t>(v);
    };
    auto flat = [&](int slice, bool island) {
        Tri t;
        do t = {vertex(slice, island), vertex(slice, island), vertex(slice, island)};
        while (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]);
        return t;
    };
    slabs.assign(static_cast<std::size_t>(n) + 1, {});
    std::vector<Tri> plane_upper;  // the flat triangles slab k made in plane k
    for (int k = 0; k <= n; ++k) {
        std::vector<Tri>& out = slabs[static_cast<std::size_t>(k)];
        // Copies of plane k - 1's triangles from the slab below: a cap from both sides.
        for (const Tri& t : plane_upper) {
            const int r = rng.below(4);
            if (r == 0) continue;
            Tri c = r == 1 ? Tri{t[0], t[2], t[1]} : r == 2 ? Tri{t[2], t[1], t[0]} : Tri{t[1], t[2], t[0]};
            out.push_back(c);
            if (rng.below(3) == 0) out.push_back(c);  // a repeat
        }
        plane_upper.clear();
        const int count = rng.integer(0, 12);
        for (int j = 0; j < count; ++j) {
            const int kind = rng.below(5);
            const bool island = rng.below(3) == 0;
            if (kind <= 1 && k > 0 && k < n) {  // lateral: both slices
                const bool two_low = rng.below(2) == 0;
                Tri t = {vertex(k - 1, false), vertex(k, false), vertex(two_low ? k - 1 : k, false)};
                if (t[2] == t[0] || t[2] == t[1]) continue;
                out.push_back(t);
                if (rng.below(3) == 0) out.push_back({t[1], t[0], t[2]});  // opposite, same slab
            } else if (kind == 2 && k > 0) {
                out.push_back(flat(k - 1, island));
            } else if (k < n) {
                const Tri t = flat(k, island);
                out.push_back(t);
                plane_upper.push_back(t);
                if (rng.below(4) == 0) out.push_back({t[2], t[1], t[0]});  // cancels within the slab
            }
        }
        // Shuffle a little so classes interleave in the slab's order.
        for (std::size_t j = 1; j < out.size(); ++j)
            if (rng.below(3) == 0) std::swap(out[j], out[static_cast<std::size_t>(rng.below(static_cast<int>(j)))]);
    }
}

}  // namespace

TEST_SUITE("reconstruct") {

TEST_CASE("assembly: per-slab and per-plane steps give the whole-mesh result at 1, 2, 3 threads") {
    std::uint64_t cancelled = 0, flat = 0;
    for (std::uint64_t seed = 1; seed <= 300; ++seed) {
        std::vector<std::vector<Point2>> points;
        std::vector<double> z;
        Slabs slabs;
        random_case(seed, points, z, slabs);
        TriangleMesh want;
        const detail::AssemblyCounts ref = reference(slabs, points, z, want);
        cancelled += ref.cancelled_caps;
        flat += ref.flat_triangles;
        for (unsigned threads : {1u, 2u, 3u}) {
            Slabs copy = slabs;
            TriangleMesh got;
            const detail::AssemblyCounts c = detail::assemble_slabs(copy, points, z, threads, got);
            INFO("seed " << seed << ", threads " << threads);
            CHECK(c.cancelled_caps == ref.cancelled_caps);
            CHECK(c.flat_triangles == ref.flat_triangles);
            CHECK(got.triangles == want.triangles);
            REQUIRE(got.vertices.size() == want.vertices.size());
            for (std::size_t v = 0; v < want.vertices.size(); ++v) {
                CHECK(got.vertices[v].x == want.vertices[v].x);
                CHECK(got.vertices[v].y == want.vertices[v].y);
                CHECK(got.vertices[v].z == want.vertices[v].z);
            }
        }
    }
    // The cases exercise both removals.
    CHECK(cancelled > 100);
    CHECK(flat > 100);
}

TEST_CASE("assembly: a closed flat double sheet between two slabs is removed, a lateral part kept") {
    // Slice 0: square 0..3 with a centre 4 only the upper slab triangulates.
    // Slab 0 caps it (fan around 4), slab 1 caps it the other way (two
    // triangles): no pair cancels, the part is flat and goes.
    std::vector<std::vector<Point2>> points = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}}};
    std::vector<double> z = {2.0};
    Slabs slabs(2);
    slabs[0] = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    slabs[1] = {{0, 2, 1}, {0, 3, 2}};
    TriangleMesh mesh;
    detail::AssemblyCounts c = detail::assemble_slabs(slabs, points, z, 2, mesh);
    CHECK(c.cancelled_caps == 0);
    CHECK(c.flat_triangles == 6);
    CHECK(mesh.triangles.empty());
    // Two slices with one lateral triangle touching slice 0's sheet: kept,
    // and renumbered without the unused vertex 4 of slice 1.
    points = {{{0, 0}, {1, 0}, {1, 1}}, {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {9, 9}}};
    z = {0.0, 1.0};
    slabs.assign(3, {});
    slabs[0] = {{0, 2, 1}};
    slabs[1] = {{0, 1, 3}, {1, 2, 0}};  // lateral, then a cap that cancels slab 0's
    slabs[2] = {};
    c = detail::assemble_slabs(slabs, points, z, 3, mesh);
    CHECK(c.cancelled_caps == 1);
    CHECK(c.flat_triangles == 0);
    REQUIRE(mesh.triangles.size() == 1);
    CHECK(mesh.triangles[0] == Tri{0, 1, 2});
    REQUIRE(mesh.vertices.size() == 3);
    CHECK(mesh.vertices[2].z == 1.0);
}

}  // TEST_SUITE
