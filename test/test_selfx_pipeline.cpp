// test_selfx_pipeline.cpp — reconstruct()'s check stage (reconstruct.cpp)
// folds the pinch repair into the topology check and runs the
// self-intersection test beside it on the unrepaired mesh. These tests hold
// it to the plain sequence it replaces: reconstruct without the repair, then
// repair_pinches, then check() with the self-intersection test, give the same
// mesh and the same reports, at 1, 2 and 3 threads, on real stacks that need
// edge and vertex splits and on one that needs none.
#include <doctest/doctest.h>

#include <string>

#include "cmbg/brep.hpp"
#include "cmbg/io.hpp"
#include "cmbg/reconstruct.hpp"

using namespace cmbg;

namespace {

/// Reconstructs the stack at `path` (must succeed).
Reconstruction rebuild(const std::string& path, unsigned threads, bool repair) {
    Result<Stack> s = read_cnt_file(path);
    REQUIRE_MESSAGE(s.ok(), s.error.message);
    ReconstructOptions o;
    o.threads = threads;
    o.repair_pinches = repair;
    Result<Reconstruction> r = reconstruct(std::move(s.value), o);
    REQUIRE_MESSAGE(r.ok(), r.error.message);
    return std::move(r.value);
}

}  // namespace

TEST_SUITE("brep") {

TEST_CASE("selfx: the folded repair and check equal repair_pinches then check()") {
    for (const char* path : {"fixtures/real/femur_z40.cnt", "fixtures/real/eight_z20.cnt",
                             "fixtures/real/pipe_z20.cnt"}) {
        CAPTURE(path);
        // The plain sequence, on one thread.
        TriangleMesh plain = rebuild(path, 1, false).mesh;
        const RepairReport repairs = repair_pinches(plain);
        const MeshReport expected = check(plain);
        if (std::string(path).find("pipe") == std::string::npos)
            CHECK(repairs.total() > 0);  // these stacks do need the repair
        else
            CHECK(repairs.total() == 0);
        for (const unsigned threads : {1u, 2u, 3u}) {
            CAPTURE(threads);
            const Reconstruction r = rebuild(path, threads, true);
            CHECK(r.mesh.vertices == plain.vertices);
            CHECK(r.mesh.triangles == plain.triangles);
            CHECK(to_json(r.report.pinch_repairs) == to_json(repairs));
            CHECK(to_json(r.report.mesh) == to_json(expected));
        }
    }
}

}  // TEST_SUITE
