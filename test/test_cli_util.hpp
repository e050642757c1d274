// test_cli_util.hpp — running the cmbg program from tests. `make test`
// passes its path in CMBG_CLI; without it the CLI tests say so and check
// nothing.
#pragma once

#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/wait.h>

namespace clitest {

struct Run {
    int code = -1;
    std::string out;  ///< stdout and stderr together
};

/// Runs a shell command line; out is what it writes to stdout.
inline Run shell(const std::string& command) {
    Run r;
    FILE* p = popen(command.c_str(), "r");
    if (!p) return r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    const int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

/// Runs the program with a shell-quoted argument string (tests run from the
/// repository root); code -1 when CMBG_CLI is unset or the shell failed.
inline Run cli(const std::string& args) {
    const char* exe = std::getenv("CMBG_CLI");
    if (!exe) return Run{};
    return shell(std::string(exe) + " " + args + " 2>&1");
}

/// A scratch path next to the program (inside the build folder).
inline std::string scratch(const std::string& name) {
    const char* exe = std::getenv("CMBG_CLI");
    const std::string dir = exe ? exe : "";
    return dir.substr(0, dir.find_last_of('/') + 1) + name;
}

/// Whether CMBG_CLI is set; a message when it is not.
inline bool have_cli() {
    if (std::getenv("CMBG_CLI")) return true;
    MESSAGE("CMBG_CLI is not set (run through make test): CLI tests skipped");
    return false;
}

}  // namespace clitest
