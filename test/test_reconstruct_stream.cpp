// test_reconstruct_stream.cpp — the stream's scheduler (reconstruct.cpp,
// Stream): threads take prepare, slab, plane-test and plane-settling tasks
// as they become ready, with no barrier. Its result must not depend on the
// thread count nor on which thread ran what:
//   * a tall stack of many thin slices whose planes have contacts between
//     their two slabs (test_planes.cpp's hand-made contact, repeated along
//     z), so that settling rebuilds slabs and tests run ahead of their
//     plane go stale: the same OBJ bytes and the same report (timings
//     zeroed) at 1, 2, 3, 5 and 8 threads, and contacts really settled;
//   * a stack with fewer slices than threads, one slice, and a slice error
//     in a tall stack (the same first error at every count, naming it).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "cmbg/io.hpp"
#include "cmbg/mesh_io.hpp"
#include "cmbg/reconstruct.hpp"

using namespace cmbg;

namespace {

/// Thread counts tried: sequential, the bench's, odd, more than the cores.
constexpr unsigned kThreadCounts[] = {1, 2, 3, 5, 8};

/// An axis-aligned square of half-size h about (cx, cy); clockwise for a hole.
Contour square(double cx, double cy, double h, bool hole) {
    Contour c;
    if (hole) c.points = {{cx - h, cy - h}, {cx - h, cy + h}, {cx + h, cy + h}, {cx + h, cy - h}};
    else c.points = {{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}};
    return c;
}

/// `units` copies of test_planes.cpp's contact stack, copy j at x = 3 j on
/// slices 3 j .. 3 j + 2 (a square with hole H0, the square with a small
/// hole H1 half over H0's edge, the plain square): plane 3 j holds copy
/// j's contact (the cap of slice 3 j from below against the ridge of H1's
/// tube), settled by rebuilding the slab above it.
Stack contact_tower(int units) {
    Stack st;
    for (int s = 0; s < 3 * units; ++s) {
        Slice sl;
        sl.z = 0.3 * s;
        const double x = 3.0 * (s / 3);
        sl.contours.push_back(square(x, 0.0, 1.0, false));
        if (s % 3 == 0) sl.contours.push_back(square(x + 0.1, 0.1, 0.2, true));
        if (s % 3 == 1) sl.contours.push_back(square(x + 0.3, 0.1, 0.08, true));
        st.slices.push_back(std::move(sl));
    }
    return st;
}

/// Options for contact_tower(units): long edges resampled at the length
/// one copy alone gets (the default fraction of its box diagonal, 2 sqrt 2),
/// so that every copy has the contact of test_planes.cpp's stack.
ReconstructOptions tower_options(int units, unsigned threads) {
    ReconstructOptions o;
    o.threads = threads;
    const double width = 3.0 * (units - 1) + 2.0, height = 2.0;
    o.max_edge_fraction *= std::sqrt(8.0) / std::hypot(width, height);
    return o;
}

/// The report as JSON with every timing set to zero.
std::string timeless_json(ReconstructReport r) {
    r.seconds_prepare = r.seconds_slabs = r.seconds_assemble = r.seconds_check = 0.0;
    for (SlabReport& s : r.slabs) s.seconds = 0.0;
    return to_json(r);
}

/// What a reconstruction says: the OBJ text and the timeless report, or the error.
std::string outcome(const Stack& st, const ReconstructOptions& o) {
    const Result<Reconstruction> r = reconstruct(st, o);
    if (!r.ok())
        return "error " + std::to_string(static_cast<int>(r.error.code)) + " slice " +
               std::to_string(r.error.where.slice) + ": " + r.error.message;
    return write_obj(r.value.mesh) + timeless_json(r.value.report);
}

}  // namespace

TEST_SUITE("reconstruct") {

TEST_CASE("stream: plane contacts settled on many planes give the same bytes at any thread count") {
    constexpr int kUnits = 16;
    const Stack st = contact_tower(kUnits);
    const Result<Reconstruction> ref = reconstruct(st, tower_options(kUnits, 1));
    REQUIRE(ref.ok());
    CHECK(ref.value.report.mesh.is_valid_solid());
    std::size_t planes_with_contacts = 0;
    for (const SlabReport& s : ref.value.report.slabs)
        planes_with_contacts += s.contact_pairs > 0 || s.contact_edges > 0;
    CHECK(planes_with_contacts == kUnits);  // the settling path runs on every copy's plane
    const std::string one = outcome(st, tower_options(kUnits, 1));
    for (const unsigned t : kThreadCounts) {
        CAPTURE(t);
        CHECK(outcome(st, tower_options(kUnits, t)) == one);
    }
}

TEST_CASE("stream: fewer slices than threads, and a single slice") {
    for (const int units : {1, 2}) {
        CAPTURE(units);
        const Stack st = contact_tower(units);
        const std::string one = outcome(st, tower_options(units, 1));
        CHECK(one.rfind("error", 0) != 0);
        for (const unsigned t : kThreadCounts) {
            CAPTURE(t);
            CHECK(outcome(st, tower_options(units, t)) == one);
        }
    }
    Stack single;
    single.slices.resize(1);
    single.slices[0].contours.push_back(square(0.0, 0.0, 1.0, false));
    const std::string one = outcome(single, tower_options(1, 1));  // no solid: an error value
    CHECK(one.rfind("error", 0) == 0);
    for (const unsigned t : kThreadCounts) CHECK(outcome(single, tower_options(1, t)) == one);
}

TEST_CASE("stream: an error in one slice of a tall stack is the same first error at any thread count") {
    // A slice's conforming subdivision fails when it needs more Steiner
    // points than its cap (kSteinerSlack = 1024 with no allowance per
    // vertex): a comb whose 1200 teeth almost touch a square's edge needs
    // a split near every tooth; the other slices need none.
    for (const int bad : {0, 17, 35}) {
        CAPTURE(bad);
        Stack st = contact_tower(36);
        Slice& sl = st.slices[static_cast<std::size_t>(bad)];
        constexpr double kGap = 1e-6, kX = 200.0;  // 1e-4 needs only 123 splits
        constexpr int kTeeth = 1200;
        sl.contours.push_back(square(kX - 1.0, 0.0, 1.0, false));  // its edge x = kX
        Contour comb;
        comb.points = {{kX + kGap, -1.0}, {kX + 1.0, -1.0}, {kX + 1.0, 1.0}};
        for (int t = 0; t < 2 * kTeeth; ++t)  // down the left side, teeth on even t
            comb.points.push_back({t % 2 == 0 ? kX + kGap : kX + 0.5, 1.0 - t * (1.0 / kTeeth)});
        sl.contours.push_back(comb);
        std::string one;
        for (const unsigned t : kThreadCounts) {
            CAPTURE(t);
            ReconstructOptions o;
            o.threads = t;
            o.conform.max_steiner_per_vertex = 0.0;
            const Result<Reconstruction> r = reconstruct(st, o);
            REQUIRE(!r.ok());
            const std::string what = std::to_string(r.error.where.slice) + " " + r.error.message;
            if (t == 1) one = what;
            CHECK(r.error.where.slice == bad);
            CHECK(what == one);
        }
    }
}

}  // TEST_SUITE
