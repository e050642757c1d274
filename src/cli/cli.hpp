// cli.hpp — shared pieces of the cmbg program's subcommands.
//
// Exit codes: 0 ok, 1 bad input (the input was read but is invalid, or a
// file could not be read/written), 2 usage (unknown command or option).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cmbg/contour.hpp"
#include "cmbg/dicom.hpp"
#include "cmbg/mesh_io.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/status.hpp"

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
int cmd_compare(Args& args);
int cmd_rois(Args& args);

// ---- DICOM RT-STRUCT input (cmd_rois.cpp, issue 12) ----
/// A loaded structure set and the stack of the selected ROI (for messages).
struct DicomInput {
    RtStruct rt;
    RoiStack rs;
};
/// Whether a path is DICOM: "DICM" at byte 128, or the extension .dcm.
bool is_dicom_input(const std::string& path);
/// The stack of the ROI named or numbered selector (warnings to stderr).
Result<Stack> load_dicom_roi(const std::string& path, const std::string& selector, DicomInput& keep);
/// --all-rois: one mesh per ROI in dir (format: a mesh file extension), a
/// summary line each; the exit code.
int reconstruct_all_rois(const std::string& path, const std::string& dir, const std::string& format,
                         const ReconstructOptions& options, const MeshWriteOptions& write_options);

/// The result failed the B-Rep check (the mesh is still written).
inline constexpr int kExitInvalidResult = 3;

/// Parses a number option; on failure sets problem and returns fallback.
double number_option(Args& args, const std::string& name, double fallback, std::string& problem);

/// --method cmbg|bg (default cmbg): the method, its name in `name`; on an
/// unknown name sets problem and returns ContourMapBG.
Method method_option(Args& args, std::string& name, std::string& problem);

/// Prints "cmbg <cmd>: <message>" to stderr and returns kExitUsage.
int usage_error(const std::string& cmd, const std::string& message);

/// Output files written all or nothing (output.cpp): each goes to a
/// temporary file in its directory, renamed into place only when every file
/// was written; on failure no output file is created or replaced.
class OutputFiles {
public:
    /// Queues bytes for path.
    void add(const std::string& path, std::string bytes);
    /// Writes and renames every queued file; the first error, nothing left behind.
    [[nodiscard]] Error commit();

private:
    std::vector<std::pair<std::string, std::string>> files_;
};

/// commit(); on failure prints the error and returns kExitBadInput, else kExitOk.
[[nodiscard]] int write_outputs(OutputFiles& files);

/// After a validation error: if the stack's contours touch and --repair
/// would rewrite them, says so on stderr.
void print_repair_hint(const Stack& stack, const Error& error);

/// One stderr line per repair: "cmbg CMD: repair: LOCATION KIND: MESSAGE".
void print_repairs_stderr(const char* cmd, const std::vector<Repair>& repairs);

}  // namespace cmbg::cli
