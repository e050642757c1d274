// The bad-input table of docs/BAD_INPUT.md, run: every row's command, exit
// code and stderr lines (so the document cannot drift from the program);
// and the all-or-nothing output files of the CLI (src/cli/output.cpp).
// `make test` passes the program's path in CMBG_CLI and runs from the
// repository root; without CMBG_CLI these tests say so and check nothing.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <vector>

#include "cmbg/io.hpp"

#include "test_cli_util.hpp"

namespace {

constexpr const char* kTablePath = "docs/BAD_INPUT.md";
constexpr const char* kBegin = "<!-- bad-input-table -->";
constexpr const char* kEnd = "<!-- end-bad-input-table -->";

struct Row {
    std::string what, command, stderr_text;
    int exit_code = -1;
    std::vector<std::string> lines;  ///< expected first stderr lines; empty: none
};

std::string trim(const std::string& s) {
    const std::size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

/// "`x`" -> "x".
std::string unquote(const std::string& s) {
    const std::string t = trim(s);
    return t.size() >= 2 && t.front() == '`' && t.back() == '`' ? t.substr(1, t.size() - 2) : t;
}

std::vector<std::string> split(const std::string& s, const std::string& sep) {
    std::vector<std::string> out;
    std::size_t from = 0;
    for (std::size_t at; (at = s.find(sep, from)) != std::string::npos; from = at + sep.size())
        out.push_back(s.substr(from, at - from));
    out.push_back(s.substr(from));
    return out;
}

/// The rows between the markers (header and separator rows skipped).
std::vector<Row> parse_table(const std::string& doc) {
    std::vector<Row> rows;
    const std::size_t b = doc.find(kBegin), e = doc.find(kEnd);
    if (b == std::string::npos || e == std::string::npos) return rows;
    for (const std::string& line : split(doc.substr(b, e - b), "\n")) {
        if (line.size() < 2 || line[0] != '|' || line.find("|---") == 0) continue;
        std::vector<std::string> cells = split(line.substr(1, line.size() - 2), " | ");
        if (cells.size() != 5 || trim(cells[0]) == "Bad input") continue;
        Row r;
        r.what = trim(cells[0]);
        r.command = unquote(cells[1]);
        r.exit_code = std::atoi(trim(cells[2]).c_str());
        if (trim(cells[3]) != "(none)")
            for (const std::string& l : split(trim(cells[3]), "<br>")) r.lines.push_back(unquote(l));
        rows.push_back(r);
    }
    return rows;
}

struct Run {
    int code = -1;
    std::string err;
};

/// Runs "cmbg ARGS" with stdout discarded, capturing stderr.
Run run_stderr(const std::string& exe, const std::string& args) {
    const clitest::Run r = clitest::shell(exe + " " + args + " 2>&1 >/dev/null");
    return Run{r.code, r.out};
}

/// Names in a directory (without . and ..).
std::vector<std::string> listing(const std::string& dir) {
    std::vector<std::string> names;
    if (DIR* d = opendir(dir.c_str())) {
        while (const dirent* e = readdir(d)) {
            const std::string n = e->d_name;
            if (n != "." && n != "..") names.push_back(n);
        }
        closedir(d);
    }
    return names;
}

}  // namespace

TEST_SUITE("bad_input") {

TEST_CASE("bad input: every row of docs/BAD_INPUT.md gives its exit code and message") {
    const char* exe = std::getenv("CMBG_CLI");
    if (!exe) {
        MESSAGE("CMBG_CLI is not set (run through make test): bad-input table skipped");
        return;
    }
    std::string doc;
    REQUIRE_MESSAGE(cmbg::read_file(kTablePath, doc).ok(), "run from the repository root");
    const std::vector<Row> rows = parse_table(doc);
    CHECK(rows.size() >= 20);
    for (const Row& row : rows) {
        CAPTURE(row.what);
        CAPTURE(row.command);
        REQUIRE(row.command.rfind("cmbg ", 0) == 0);
        const Run r = run_stderr(exe, row.command.substr(5));
        CHECK(r.code == row.exit_code);
        std::vector<std::string> got = split(r.err, "\n");
        if (!got.empty() && got.back().empty()) got.pop_back();
        if (row.lines.empty()) CHECK(got.empty());
        CHECK(got.size() >= row.lines.size());
        for (std::size_t i = 0; i < row.lines.size() && i < got.size(); ++i) {
            CAPTURE(i);
            CHECK(got[i] == row.lines[i]);
        }
    }
}

TEST_CASE("bad input: a failing run leaves no output file and no temporary file") {
    const char* exe = std::getenv("CMBG_CLI");
    if (!exe) return;
    std::string dir = exe;
    dir = dir.substr(0, dir.find_last_of('/') + 1) + "test_bad_input_outputs";
    (void)std::system(("rm -rf '" + dir + "'").c_str());
    REQUIRE(mkdir(dir.c_str(), 0755) == 0);
    // The mesh could be written, the report cannot: neither may appear.
    Run r = run_stderr(exe, "reconstruct fixtures/bad/two_squares.cnt -o " + dir +
                                "/out.obj --report /nonexistent/report.json");
    CHECK(r.code == 1);
    CHECK(r.err.find("/nonexistent/report.json") != std::string::npos);
    CHECK(listing(dir).empty());
    // Bad input: nothing written either.
    r = run_stderr(exe, "reconstruct fixtures/bad/one_slice.cnt -o " + dir + "/out.obj");
    CHECK(r.code == 1);
    CHECK(listing(dir).empty());
    // A good run writes exactly its files; a later failing run keeps them as they were.
    r = run_stderr(exe, "reconstruct fixtures/bad/two_squares.cnt -o " + dir + "/out.obj --report " +
                            dir + "/report.json");
    REQUIRE(r.code == 0);
    CHECK(listing(dir).size() == 2);
    std::string before, after;
    REQUIRE(cmbg::read_file(dir + "/out.obj", before).ok());
    r = run_stderr(exe, "reconstruct fixtures/bad/two_squares.cnt -o " + dir +
                            "/out.obj --png /nonexistent/x.png --method bg");
    CHECK(r.code == 1);
    REQUIRE(cmbg::read_file(dir + "/out.obj", after).ok());
    CHECK(before == after);
    CHECK(listing(dir).size() == 2);
    // slice with --mid: both stacks or neither.
    r = run_stderr(exe, "slice fixtures/bad/open.obj -n 3 -o " + dir + "/s.cnt");
    CHECK(r.code == 1);
    CHECK(listing(dir).size() == 2);
}

}  // TEST_SUITE
