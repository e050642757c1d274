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

namespace {

struct Run {
    int code = -1;
    std::string out;  ///< stdout and stderr together
};

/// Runs the program with a shell-quoted argument string.
Run cli(const std::string& args) {
    Run r;
    const std::string cmd = std::string(std::getenv("CMBG_CLI")) + " " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    const int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

/// A scratch path next to the program (inside the build folder).
std::string scratch(const std::string& name) {
    std::string dir = std::getenv("CMBG_CLI");
    return dir.substr(0, dir.find_last_of('/') + 1) + "test_report_cli_" + name;
}

bool have_cli() {
    if (std::getenv("CMBG_CLI")) return true;
    MESSAGE("CMBG_CLI is not set (run through make test): report CLI tests skipped");
    return false;
}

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
