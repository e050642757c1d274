// test_reconstruct_threads.cpp — the streamed pipeline (reconstruct.cpp)
// writes the same bytes whatever the thread count: the bundled demo stack and
// a real sliced mesh (more slices than one chunk of the stream at every
// thread count tried), reconstructed with 1, 2 and 3 threads, give the same
// OBJ text and the same report (timings zeroed).
#include <doctest/doctest.h>

#include <string>

#include "cmbg/io.hpp"
#include "cmbg/mesh_io.hpp"
#include "cmbg/reconstruct.hpp"

using namespace cmbg;

namespace {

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

}  // TEST_SUITE
