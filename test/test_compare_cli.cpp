// Tests of `cmbg compare` (the program): the three ways to give the
// mid-planes, --json, usage errors. `make test` passes the program's path in
// CMBG_CLI; without it these tests say so and check nothing.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/wait.h>

#include "test_cli_util.hpp"

namespace {

using clitest::Run;

/// Runs the program (the tests run from the repository root).
Run cmbg_run(const std::string& args) { return clitest::cli(args); }

}  // namespace

TEST_SUITE("compare") {

TEST_CASE("cli: cmbg compare with --mid, --slices and derived planes") {
    if (!std::getenv("CMBG_CLI")) {
        MESSAGE("CMBG_CLI is not set (run through make test): CLI tests skipped");
        return;
    }
    const std::string pipe = "fixtures/real/pipe.off";
    // The truth against itself, mid-planes from the committed mid stack.
    Run r = cmbg_run("compare " + pipe + " " + pipe + " --mid fixtures/real/pipe_z20_mid.cnt --samples 500");
    CHECK(r.code == 0);
    CHECK(r.out.find("19/19 topology matches (100%)") != std::string::npos);
    CHECK(r.out.find("mean IoU 1") != std::string::npos);
    // --slices 20 recomputes the same planes: the same report.
    const Run s = cmbg_run("compare " + pipe + " " + pipe + " --slices 20 --samples 500");
    CHECK(s.code == 0);
    CHECK(s.out == r.out);
    // JSON.
    r = cmbg_run("compare " + pipe + " " + pipe + " --slices 4 --samples 100 --json");
    CHECK(r.code == 0);
    CHECK(r.out.front() == '{');
    CHECK(r.out.find("\"topology_matches\":3") != std::string::npos);
    // Without planes given, the first mesh's distinct vertex heights give the
    // slice planes and the mid-planes lie halfway between them.
    r = cmbg_run("compare " + pipe + " " + pipe + " --samples 100");
    CHECK(r.code == 0);
    CHECK(r.out.find("topology matches (100%)") != std::string::npos);
    // Usage errors.
    CHECK(cmbg_run("compare " + pipe).code == 2);
    CHECK(cmbg_run("compare " + pipe + " " + pipe + " --slices 1").code == 2);
    CHECK(cmbg_run("compare " + pipe + " " + pipe + " --slices 5 --mid x.cnt").code == 2);
    CHECK(cmbg_run("compare " + pipe + " " + pipe + " --axis w").code == 2);
    // Unreadable input.
    r = cmbg_run("compare no_such_file.off " + pipe + " --slices 3");
    CHECK(r.code == 1);
    CHECK(r.out.find("no_such_file.off") != std::string::npos);
    CHECK(cmbg_run("compare --help").code == 0);
}

}  // TEST_SUITE
