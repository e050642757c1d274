// test_reconstruct_threads.cpp — the streamed pipeline (reconstruct.cpp)
// writes the same bytes whatever the thread count: the bundled demo stack and
// a real sliced mesh (more slices than the stream prepares ahead at every
// thread count tried: 20 against 6 per thread), reconstructed with 1, 2
// and 3 threads, give the same OBJ text and the same report (timings
// zeroed); the threaded validation gives the sequential repairs and first
// error.
#include <doctest/doctest.h>

#include <string>

#include "../src/validate_internal.hpp"
#include "cmbg/io.hpp"
#include "cmbg/mesh_io.hpp"
#include "cmbg/reconstruct.hpp"

using namespace cmbg;

namespace {

/// A square ring of side 2 r around (cx, cy) with a repeated vertex and a
/// repeated closing vertex (two repairs).
Contour square_with_repeats(double cx, double cy, double r) {
    Contour c;
    c.points = {{cx - r, cy - r}, {cx + r, cy - r}, {cx + r, cy - r}, {cx + r, cy + r},
                {cx - r, cy + r}, {cx - r, cy - r}};
    return c;
}

/// Everything a validation report says, as one comparable string.
std::string describe(const ValidationReport& v) {
    std::string s = std::to_string(static_cast<int>(v.error.code)) + "|" + v.error.message + "|" +
                    std::to_string(v.error.where.slice) + "," + std::to_string(v.error.where.contour) +
                    "," + std::to_string(v.error.where.vertex) + "," + v.error.where.file + "\n";
    for (const Repair& r : v.repairs)
        s += std::to_string(static_cast<int>(r.kind)) + " " + std::to_string(r.where.slice) + " " +
             std::to_string(r.where.contour) + " " + r.message + "\n";
    return s;
}

/// The report as JSON with every timing set to zero (the only fields that
/// may differ between runs).
std::string timeless_json(ReconstructReport r) {
    r.seconds_prepare = r.seconds_slabs = r.seconds_assemble = r.seconds_check = 0.0;
    for (SlabReport& s : r.slabs) s.seconds = 0.0;
    return to_json(r);
}

/// Reconstructs the stack at `path` with the given thread count; the OBJ
/// bytes and the timeless report.
void run(const std::string& path, unsigned threads, std::string& obj, std::string& report) {
    Result<Stack> s = read_cnt_file(path);
    REQUIRE_MESSAGE(s.ok(), s.error.message);
    ReconstructOptions o;
    o.threads = threads;
    Result<Reconstruction> r = reconstruct(std::move(s.value), o);
    REQUIRE_MESSAGE(r.ok(), r.error.message);
    CHECK(r.value.report.mesh.is_valid_solid());
    obj = write_obj(r.value.mesh);
    report = timeless_json(r.value.report);
}

}  // namespace

TEST_SUITE("reconstruct") {

TEST_CASE("reconstruct: the written mesh and the report do not depend on the thread count") {
    for (const char* path : {"fixtures/demo.cnt", "fixtures/real/femur_z20.cnt"}) {
        CAPTURE(path);
        std::string obj1, rep1;
        run(path, 1, obj1, rep1);
        REQUIRE(obj1.size() > 1000);
        for (const unsigned t : {2u, 3u}) {
            CAPTURE(t);
            std::string obj, rep;
            run(path, t, obj, rep);
            CHECK(obj.size() == obj1.size());
            CHECK(obj == obj1);
            CHECK(rep == rep1);
        }
    }
}

TEST_CASE("validation on threads: the same repairs and the same first error as sequentially") {
    for (int bad : {-1, 3, 7}) {  // no error; crossing contours in slice 3; z repeated at slice 7
        CAPTURE(bad);
        Stack st;
        st.file = "t.cnt";
        for (int i = 0; i < 10; ++i) {
            Slice sl;
            sl.z = i;
            sl.contours.push_back(square_with_repeats(0, 0, 1));
            sl.contours.push_back(square_with_repeats(5, 0, 1));
            if (i == 3 && bad == 3) sl.contours.push_back(square_with_repeats(0.5, 0.5, 1));
            if (i == 5 && bad == 3) sl.contours.push_back(square_with_repeats(5.5, 0.5, 1));
            st.slices.push_back(sl);
        }
        if (bad == 7) st.slices[7].z = st.slices[6].z;
        Stack ref = st;
        const ValidationReport one = normalize_and_validate(ref);
        CHECK(one.repairs.size() >= 40);
        CHECK(one.error.ok() == (bad < 0));
        if (bad >= 0) CHECK(one.error.where.slice == bad);
        for (const unsigned t : {1u, 2u, 3u}) {
            CAPTURE(t);
            Stack copy = st;
            const ValidationReport r = detail::normalize_and_validate(copy, t);
            CHECK(describe(r) == describe(one));
            CHECK(copy.slices.size() == ref.slices.size());
            for (std::size_t i = 0; i < copy.slices.size(); ++i)
                for (std::size_t c = 0; c < copy.slices[i].contours.size(); ++c)
                    CHECK(copy.slices[i].contours[c].points == ref.slices[i].contours[c].points);
        }
    }
}

}  // TEST_SUITE
