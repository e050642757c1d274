// test_side_cache.cpp — the per-slice cache of subset triangulations
// (SideCache in reconstruct_internal.hpp, side_of in reconstruct_slab.cpp):
// a kept side is the side make_side builds afresh (every array, bit for
// bit), asked again it is the same object, lists that differ by one
// contour (or only in order) are different sides, threads asking for one
// list at once all get one side equal to a fresh build, and a slab that
// finds its sides kept by the slab below gives the triangles of one that
// builds them all; once both slabs of a slice ran, its sides are dropped.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "../src/reconstruct_internal.hpp"
#include "../src/reconstruct_planes.hpp"
#include "cmbg/forest.hpp"
#include "cmbg/mapping.hpp"
#include "test_shapes.hpp"

using namespace cmbg;
using shapes::circle;
using shapes::wobbly_circle;

namespace {

/// A slice of five contours: a disc with two holes (the second holding an
/// island), and a separate wobbly disc; counter-clockwise outers,
/// clockwise holes (as normalize_orientation leaves them).
Slice five_contours(double z, double shift) {
    Slice s;
    s.z = z;
    s.contours.push_back(circle(0, 0, 10, 48));
    Contour h1 = circle(-4 + shift, 0, 3, 24);
    std::reverse(h1.points.begin(), h1.points.end());
    s.contours.push_back(h1);
    Contour h2 = circle(4, shift, 2.5, 20);
    std::reverse(h2.points.begin(), h2.points.end());
    s.contours.push_back(h2);
    s.contours.push_back(circle(4, shift, 1, 12));
    s.contours.push_back(wobbly_circle(25, 0, 6 + shift, 40, 0.05, 7));
    return s;
}

/// Fills p in place as the stream's prepare step does (p's regions point
/// at p's forest: p must not move afterwards).
void prepare(const Slice& s, std::uint32_t mesh_offset, detail::PreparedSlice& p) {
    p.slice = &s;
    p.forest = build_forest(s);
    for (std::uint32_t c = 0; c < s.contours.size(); ++c) p.polygons.push_back(polygon_with_holes(s, p.forest, c));
    p.regions = slice_regions(p.forest, p.polygons);
    ConformOptions co;
    co.interior_points = true;
    Result<ConformingSlice> conf = subdivide_slice(s, 0, co);
    REQUIRE_MESSAGE(conf.ok(), conf.error.message);
    p.conforming = std::move(conf.value);
    p.conforming.dt = Triangulation{};  // as the stream: the slabs never read it
    p.mesh_offset = mesh_offset;
}

/// Every array of two sides equal, bit for bit.
void check_same(const detail::CallSide& a, const detail::CallSide& b) {
    CHECK(a.global == b.global);
    REQUIRE(a.tri.points.size() == b.tri.points.size());
    for (std::size_t i = 0; i < a.tri.points.size(); ++i) CHECK(a.tri.points[i] == b.tri.points[i]);
    CHECK(a.tri.rank == b.tri.rank);
    CHECK(a.tri.triangles == b.tri.triangles);
    CHECK(a.tri.halfedges == b.tri.halfedges);
    CHECK(a.tri.inside == b.tri.inside);
}

/// A fresh build of the side of `contours` (scratch array of its own).
detail::CallSide fresh(const detail::PreparedSlice& p, const std::vector<std::uint32_t>& contours) {
    std::vector<std::uint32_t> local(p.conforming.sub.points.size(), kNone);
    return detail::make_side(p.conforming, contours, local);
}

}  // namespace

TEST_SUITE("reconstruct_sides") {

TEST_CASE("side cache: a kept side is the fresh build, and asking again returns it") {
    const Slice s = five_contours(0.0, 0.0);
    detail::PreparedSlice p;
    prepare(s, 0, p);
    REQUIRE(p.conforming.sub.interior_count() > 0);  // interior points take part
    std::vector<std::uint32_t> local(p.conforming.sub.points.size(), kNone);
    const std::vector<std::vector<std::uint32_t>> lists = {
        {0, 1, 2, 3, 4}, {0, 1, 2}, {3}, {4}, {0, 1, 2, 3}};
    std::vector<std::shared_ptr<const detail::CallSide>> kept;
    for (const auto& l : lists) {
        CAPTURE(l.size());
        kept.push_back(detail::side_of(p, l, local));
        CHECK(p.sides.size() == kept.size());
        const detail::CallSide f = fresh(p, l);
        REQUIRE(f.tri.triangles.size() > 0);
        check_same(*kept.back(), f);
        for (std::uint32_t v : local) REQUIRE(v == kNone);  // scratch left clean
    }
    // Asked again (in another order): the same objects, nothing rebuilt.
    for (std::size_t k = lists.size(); k-- > 0;) CHECK(detail::side_of(p, lists[k], local).get() == kept[k].get());
    CHECK(p.sides.size() == lists.size());
}

TEST_CASE("side cache: lists that differ by one contour or in order are different sides") {
    const Slice s = five_contours(0.0, 0.3);
    detail::PreparedSlice p;
    prepare(s, 0, p);
    std::vector<std::uint32_t> local(p.conforming.sub.points.size(), kNone);
    // Every non-empty subset of the five contours (as sorted lists), then
    // two reorderings: 31 + 2 keys, each its own side.
    std::vector<std::vector<std::uint32_t>> lists;
    for (std::uint32_t mask = 1; mask < 32; ++mask) {
        std::vector<std::uint32_t> l;
        for (std::uint32_t c = 0; c < 5; ++c)
            if (mask >> c & 1u) l.push_back(c);
        lists.push_back(l);
    }
    lists.push_back({4, 0});
    lists.push_back({2, 1, 0});
    std::vector<std::shared_ptr<const detail::CallSide>> kept;
    for (const auto& l : lists) kept.push_back(detail::side_of(p, l, local));
    CHECK(p.sides.size() == lists.size());
    for (std::size_t k = 0; k < lists.size(); ++k) {
        CAPTURE(k);
        check_same(*detail::side_of(p, lists[k], local), fresh(p, lists[k]));
        // The side's vertices are exactly its contours' rings and interior points.
        std::size_t n = 0;
        for (std::uint32_t c : lists[k])
            n += p.conforming.sub.ring_offsets[c + 1] - p.conforming.sub.ring_offsets[c] +
                 p.conforming.sub.interior_offsets[c + 1] - p.conforming.sub.interior_offsets[c];
        CHECK(kept[k]->global.size() == n);
        for (std::uint32_t g : kept[k]->global) {
            const std::uint32_t c = p.conforming.sub.contour_of[g];
            CHECK(std::find(lists[k].begin(), lists[k].end(), c) != lists[k].end());
        }
    }
    // {0, 4} and {4, 0}: the same points, numbered in list order.
    const std::size_t i04 = 16, i40 = 31;  // masks 0b10001 (index 16) and the first reordering
    REQUIRE(lists[i04] == std::vector<std::uint32_t>{0, 4});
    CHECK(kept[i40].get() != kept[i04].get());
    CHECK(kept[i40]->global != kept[i04]->global);
    CHECK(kept[i40]->global.size() == kept[i04]->global.size());
}

TEST_CASE("side cache: threads asking for one list at once get one side, the fresh build") {
    const Slice s = five_contours(0.0, 0.1);
    constexpr int kRounds = 8;
    constexpr int kThreads = 4;
    const std::vector<std::uint32_t> all = {0, 1, 2, 3, 4}, some = {0, 1, 2};
    for (int round = 0; round < kRounds; ++round) {
        CAPTURE(round);
        detail::PreparedSlice p;
        prepare(s, 0, p);
        const detail::CallSide want_all = fresh(p, all), want_some = fresh(p, some);
        std::atomic<int> ready{0};
        std::vector<std::shared_ptr<const detail::CallSide>> got(2 * kThreads);
        std::vector<std::thread> threads;
        for (int t = 0; t < kThreads; ++t)
            threads.emplace_back([&, t]() {
                std::vector<std::uint32_t> local(p.conforming.sub.points.size(), kNone);
                ++ready;
                while (ready.load() < kThreads) std::this_thread::yield();  // start together
                // Half the threads ask for `all` first, half for `some` first.
                const bool flip = t % 2 == 1;
                got[2 * t + (flip ? 1 : 0)] = detail::side_of(p, flip ? some : all, local);
                got[2 * t + (flip ? 0 : 1)] = detail::side_of(p, flip ? all : some, local);
            });
        for (std::thread& th : threads) th.join();
        CHECK(p.sides.size() == 2);
        for (int t = 0; t < kThreads; ++t) {
            CHECK(got[2 * t].get() == got[0].get());
            CHECK(got[2 * t + 1].get() == got[1].get());
        }
        CHECK(got[0].get() != got[1].get());
        check_same(*got[0], want_all);
        check_same(*got[1], want_some);
    }
}

TEST_CASE("side cache: a slab that finds its sides kept gives the triangles of one that builds them") {
    // Three slices whose contours map one to one (shifted a little): BG
    // calls and caps. Slab 0 (slices 0, 1) keeps slice 1's sides; slab 1
    // (slices 1, 2) finds them there; the same slab on fresh copies of
    // slices 1 and 2 builds every side itself.
    const Slice s0 = five_contours(0.0, 0.0), s1 = five_contours(1.0, 0.2), s2 = five_contours(2.0, 0.4);
    detail::PreparedSlice p0, p1, p2, q1, q2;
    prepare(s0, 0, p0);
    const auto off1 = static_cast<std::uint32_t>(p0.conforming.sub.points.size());
    prepare(s1, off1, p1);
    const auto off2 = off1 + static_cast<std::uint32_t>(p1.conforming.sub.points.size());
    prepare(s2, off2, p2);
    prepare(s1, off1, q1);
    prepare(s2, off2, q2);
    ReconstructOptions o;
    SlabReport r01, r12, fresh12;
    detail::SlabBuild b01, b12, c12;
    REQUIRE(detail::run_slab(&p0, &p1, 0, o, r01, b01).ok());
    const std::size_t kept1 = p1.sides.size();
    REQUIRE(kept1 > 0);
    CHECK(p1.sides.hits() == 0);
    REQUIRE(detail::run_slab(&p1, &p2, 1, o, r12, b12).ok());
    CHECK(p1.sides.hits() > 0);          // slab 1 found slab 0's sides of slice 1
    CHECK(p1.sides.size() == 0);          // both slabs of slice 1 ran: dropped
    CHECK(p2.sides.size() > 0);           // slice 2 waits for its slab above
    REQUIRE(detail::run_slab(&q1, &q2, 1, o, fresh12, c12).ok());
    CHECK(q1.sides.hits() == 0);
    REQUIRE(c12.calls.size() == b12.calls.size());
    REQUIRE(!b12.calls.empty());
    for (std::size_t c = 0; c < b12.calls.size(); ++c) {
        CHECK(b12.calls[c].lower == c12.calls[c].lower);
        CHECK(b12.calls[c].upper == c12.calls[c].upper);
        CHECK(b12.calls[c].tris == c12.calls[c].tris);
    }
    CHECK(r12.tetrahedra == fresh12.tetrahedra);
    // A slice whose two slabs ran keeps nothing more (a later rebuild builds).
    std::vector<std::uint32_t> local(p1.conforming.sub.points.size(), kNone);
    const auto side = detail::side_of(p1, {0, 1, 2}, local);
    check_same(*side, fresh(p1, {0, 1, 2}));
    CHECK(p1.sides.size() == 0);
}

}  // TEST_SUITE
