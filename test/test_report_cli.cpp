// Tests of `cmbg reconstruct --html` and `cmbg explain` (the teaching
// report through the program). `make test` passes the program's path in
// CMBG_CLI; without it these tests say so and check nothing.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/wait.h>

#include "cmbg/io.hpp"
#include "cmbg/report.hpp"

#include "test_cli_util.hpp"

namespace {

using clitest::cli;
using clitest::Run;

/// A scratch path next to the program (inside the build folder).
std::string scratch(const std::string& name) { return clitest::scratch("test_report_cli_" + name); }

using clitest::have_cli;

std::size_t count(const std::string& hay, const std::string& needle) {
    std::size_t n = 0;
    for (std::size_t i = hay.find(needle); i != std::string::npos; i = hay.find(needle, i + 1)) ++n;
    return n;
}

std::string slurp(const std::string& path) {
    std::string s;
    REQUIRE(cmbg::read_file(path, s).ok());
    return s;
}

}  // namespace

TEST_SUITE("report") {

TEST_CASE("report cli: reconstruct --html writes one section per slab, same bytes for any thread count") {
    if (!have_cli()) return;
    cmbg::Result<cmbg::Stack> stack = cmbg::read_cnt_file("fixtures/demo.cnt");
    REQUIRE(stack.ok());
    const std::string a = scratch("a.html"), b = scratch("b.html"), mesh = scratch("m.obj");
    REQUIRE(cli("reconstruct fixtures/demo.cnt -o " + mesh + " --html " + a +
                " --no-timings --threads 1").code == 0);
    REQUIRE(cli("reconstruct fixtures/demo.cnt -o " + mesh + " --html " + b +
                " --no-timings --threads 2").code == 0);
    const std::string page = slurp(a);
    CHECK(page == slurp(b));
    CHECK(cmbg::check_report_html(page) == "");
    CHECK(count(page, "<section class=\"slab\"") == stack.value.slices.size() + 1);
    std::remove(a.c_str());
    std::remove(b.c_str());
    std::remove(mesh.c_str());
}

TEST_CASE("report cli: explain writes one slab; bad --slab is a usage error") {
    if (!have_cli()) return;
    const std::string out = scratch("explain.html");
    const Run ok = cli("explain fixtures/demo.cnt --slab 2 -o " + out);
    CHECK(ok.code == 0);
    const std::string page = slurp(out);
    CHECK(cmbg::check_report_html(page) == "");
    CHECK(count(page, "<section class=\"slab\"") == 1);
    CHECK(page.find("id=\"slab-3\"") != std::string::npos);  // slices 2 -> 3
    std::remove(out.c_str());
    CHECK(cli("explain fixtures/demo.cnt -o " + out).code == 2);            // no --slab
    CHECK(cli("explain fixtures/demo.cnt --slab 99 -o " + out).code == 2);  // out of range
    CHECK(cli("explain fixtures/demo.cnt --slab x -o " + out).code == 2);
    CHECK(cli("explain --help").code == 0);
    const Run help = cli("--help");
    CHECK(help.out.find("explain") != std::string::npos);
}

}  // TEST_SUITE
