// Tests of the cmbg program: exit codes, messages, and the files it writes.
// `make test` passes the program's path in CMBG_CLI; without it these tests
// say so and check nothing.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/wait.h>

#include "cmbg/io.hpp"

#include "test_cli_util.hpp"

namespace {

using clitest::cli;
using clitest::Run;

/// A scratch path next to the program (inside the build folder).
std::string scratch(const std::string& name) { return clitest::scratch("test_cli_" + name); }

using clitest::have_cli;

}  // namespace

TEST_SUITE("cli") {

TEST_CASE("cli: help, unknown command and unknown option") {
    if (!have_cli()) return;
    const Run help = cli("--help");
    CHECK(help.code == 0);
    CHECK(help.out.find("reconstruct") != std::string::npos);
    for (const char* sub : {"info", "reconstruct", "groups", "check", "render"}) {
        CAPTURE(sub);
        const Run h = cli(std::string(sub) + " --help");
        CHECK(h.code == 0);
        CHECK(h.out.find("usage: cmbg") != std::string::npos);
    }
    CHECK(cli("frobnicate").code == 2);
    CHECK(cli("").code == 2);
    const Run bad = cli("info fixtures/demo.cnt --no-such-option");
    CHECK(bad.code == 2);
    CHECK(bad.out.find("--no-such-option") != std::string::npos);
    CHECK(cli("reconstruct fixtures/demo.cnt").code == 2);  // no -o
    CHECK(cli("reconstruct fixtures/demo.cnt -o x.obj --method magic").code == 2);
    CHECK(cli("reconstruct fixtures/demo.cnt -o x.obj --threshold abc").code == 2);
    CHECK(cli("reconstruct fixtures/demo.cnt -o x.unknown").code == 2);
}

TEST_CASE("cli: reconstruct the demo, check it, render it, list its groups") {
    if (!have_cli()) return;
    const std::string obj = scratch("demo.ply"), report = scratch("demo.json"), png = scratch("demo.png");
    const Run r = cli("reconstruct fixtures/demo.cnt -o " + obj + " --report " + report + " --png " + png);
    CHECK_MESSAGE(r.code == 0, r.out);
    CHECK(r.out.find("valid solid: yes") != std::string::npos);
    const Run c = cli("check " + obj);
    CHECK(c.code == 0);
    CHECK(c.out.find("genus 1") != std::string::npos);
    std::string text;
    REQUIRE(cmbg::read_file(report, text).ok());
    CHECK(text.rfind("{\"input_repairs\":", 0) == 0);
    REQUIRE(cmbg::read_file(png, text).ok());
    CHECK(text.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) == 0);
    const Run g = cli("groups fixtures/demo.cnt --json");
    CHECK(g.code == 0);
    CHECK(g.out.find("\"slabs\"") != std::string::npos);
    const Run gt = cli("groups fixtures/demo.cnt");
    CHECK(gt.out.find("hole closes") != std::string::npos);  // the demo's 1-handle
}

TEST_CASE("cli: bad input is exit 1 with the file, line and place") {
    if (!have_cli()) return;
    const std::string bad = scratch("crossing.cnt");
    // Two squares crossing on slice 0.
    REQUIRE(cmbg::write_file(bad, "s 2\nv 8 z 0\n{\n0 0\n2 0\n2 2\n0 2\n}\n{\n1 1\n3 1\n3 3\n1 3\n}\n"
                                  "v 4 z 1\n{\n0 0\n2 0\n2 2\n0 2\n}\n")
                .ok());
    for (const char* sub : {"info", "reconstruct", "groups"}) {
        CAPTURE(sub);
        const Run r = cli(std::string(sub) + " " + bad + (std::string(sub) == "reconstruct" ? " -o " + scratch("x.obj") : ""));
        CHECK(r.code == 1);
        CHECK(r.out.find(bad + ":") != std::string::npos);
        CHECK(r.out.find("slice 0") != std::string::npos);
    }
    const Run missing = cli("check " + scratch("does_not_exist.obj"));
    CHECK(missing.code == 1);
    // A mesh that is not closed: check reports and exits 3.
    const std::string open = scratch("open.obj");
    REQUIRE(cmbg::write_file(open, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").ok());
    const Run o = cli("check " + open);
    CHECK(o.code == 3);
    CHECK(o.out.find("closed manifold: no") != std::string::npos);
}

}  // TEST_SUITE
