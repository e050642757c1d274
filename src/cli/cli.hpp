// cli.hpp — shared pieces of the cmbg program's subcommands.
//
// Exit codes: 0 ok, 1 bad input (the input was read but is invalid, or a
// file could not be read/written), 2 usage (unknown command or option).
#pragma once

#include <string>
#include <vector>

namespace cmbg::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUsage = 2;

/// Command-line words after the subcommand, with small helpers to take
/// options from them. Unknown options are left for unknown() to report.
class Args {
public:
    Args(int argc, char** argv, int first);
    /// True (and consumed) if the flag is present.
    bool flag(const std::string& name);
    /// The value after name (consumed), or fallback; missing value sets an error.
    std::string value(const std::string& name, const std::string& fallback = "");
    /// The remaining words that do not start with '-'.
    std::vector<std::string> positional() const;
    /// A description of the first unconsumed option or missing value, or "".
    std::string problem() const;

private:
    std::vector<std::string> words_;
    std::vector<bool> used_;
    std::string problem_;
};

int cmd_info(Args& args);
int cmd_reconstruct(Args& args);
int cmd_check(Args& args);
int cmd_groups(Args& args);
int cmd_explain(Args& args);
int cmd_render(Args& args);
int cmd_slice(Args& args);

/// The result failed the B-Rep check (the mesh is still written).
inline constexpr int kExitInvalidResult = 3;

/// Parses a number option; on failure sets problem and returns fallback.
double number_option(Args& args, const std::string& name, double fallback, std::string& problem);

/// Prints "cmbg <cmd>: <message>" to stderr and returns kExitUsage.
int usage_error(const std::string& cmd, const std::string& message);

}  // namespace cmbg::cli
