// cmd_explain.cpp — `cmbg explain STACK.cnt --slab I`: the teaching report
// (report.hpp) of one slab, from a full reconstruction of the stack (so the
// page shows exactly what `cmbg reconstruct` computes there).
#include <cstdio>
#include <cstdlib>

#include "cli.hpp"
#include "cmbg/io.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/report.hpp"
#include "cmbg/trace.hpp"

namespace cmbg::cli {
namespace {

constexpr const char* kHelp =
    "usage: cmbg explain STACK.cnt --slab I [-o FILE.html] [options]\n"
    "\n"
    "Reconstructs the stack and writes one self-contained HTML page that walks\n"
    "through the paper's steps for the slab between slice I and slice I+1:\n"
    "contours and containment trees, overlaps and mapping groups, screening and\n"
    "surfacing calls, the conforming DTs with Voronoi duals, the kept tetrahedra,\n"
    "the events; plus the 3D view, Reeb graph and check of the whole result.\n"
    "I = -1 is the slab below the first slice, I = n-1 the one above the last.\n"
    "\n"
    "options:\n"
    "  --slab I           the slab's lower slice (required)\n"
    "  -o FILE            the page (default: standard output)\n"
    "  --method cmbg|bg   as for reconstruct\n"
    "  --threshold T      mapping relation threshold in [0, 1) (default 0.2)\n"
    "  --no-timings       leave the timings out (byte-identical pages)\n";

}  // namespace

int cmd_explain(Args& args) {
    if (args.flag("--help") || args.flag("-h")) {
        std::fputs(kHelp, stdout);
        return kExitOk;
    }
    ReconstructOptions options;
    std::string problem;
    const std::string out = args.value("-o");
    std::string method;
    options.method = method_option(args, method, problem);
    options.threshold = number_option(args, "--threshold", options.threshold, problem);
    const std::string slab_text = args.value("--slab");
    const bool timings = !args.flag("--no-timings");
    const std::vector<std::string> files = args.positional();
    if (problem.empty()) problem = args.problem();
    if (!problem.empty()) return usage_error("explain", problem);
    if (files.size() != 1) return usage_error("explain", "expected one STACK.cnt file");
    if (slab_text.empty()) return usage_error("explain", "missing --slab I (the slab's lower slice)");
    char* end = nullptr;
    const long slab = std::strtol(slab_text.c_str(), &end, 10);
    if (end == slab_text.c_str() || *end != '\0')
        return usage_error("explain", "--slab must be a whole number, got '" + slab_text + "'");

    Result<Stack> stack = read_cnt_file(files[0]);
    if (!stack.ok()) {
        std::fprintf(stderr, "%s\n", stack.error.to_string().c_str());
        return kExitBadInput;
    }
    const long n = static_cast<long>(stack.value.slices.size());
    if (slab < -1 || slab > n - 1)
        return usage_error("explain", "--slab must lie in [-1, " + std::to_string(n - 1) +
                                          "] for this stack of " + std::to_string(n) +
                                          " slices, got " + slab_text);
    ReconstructTrace trace;
    options.trace = &trace;
    Result<Reconstruction> r = reconstruct(std::move(stack.value), options);
    if (!r.ok()) {
        std::fprintf(stderr, "%s\n", r.error.to_string().c_str());
        return kExitBadInput;
    }
    ReportOptions ro;
    char threshold[32];
    std::snprintf(threshold, sizeof threshold, "%g", options.threshold);
    ro.title = "cmbg explain: slice " + std::to_string(slab) + " to slice " +
               std::to_string(slab + 1) + " of " + files[0];
    ro.subtitle = "method " + method + ", threshold " + threshold;
    ro.slab = static_cast<int>(slab);
    ro.timings = timings;
    const std::string page = report_html(r.value, trace, ro);
    if (out.empty()) {
        std::fwrite(page.data(), 1, page.size(), stdout);
        return kExitOk;
    }
    OutputFiles outputs;  // temporary file + rename: nothing partial on failure
    outputs.add(out, page);
    if (const int code = write_outputs(outputs); code != kExitOk) return code;
    std::printf("wrote %s\n", out.c_str());
    return kExitOk;
}

}  // namespace cmbg::cli
