// main.cpp — the cmbg program: subcommand dispatch.
#include <cstdio>
#include <cstring>
#include <string>

#include "cli.hpp"
#include "cmbg/allocator.hpp"

namespace {

constexpr const char* kUsage =
    "usage: cmbg <command> [options]\n"
    "\n"
    "Reconstructs closed surfaces from stacks of parallel planar contours\n"
    "(contour-map-BG: mapping groups + Boissonnat-Geiger + B-Rep check).\n"
    "\n"
    "commands:\n"
    "  info STACK.cnt                 slices, contours, vertices, nesting, validation\n"
    "  reconstruct STACK.cnt -o M     the closed surface (OBJ, OFF, PLY, STL by extension)\n"
    "  groups STACK.cnt               mapping groups, surfacing calls, topological events\n"
    "  explain STACK.cnt --slab I     one slab's steps as a self-contained HTML page\n"
    "  check MESH                     B-Rep report: closed, oriented, manifold, genus\n"
    "  render MESH -o PICTURE.png     a shaded picture of a mesh\n"
    "  slice MESH -n N -o STACK.cnt   cut a closed mesh into a contour stack\n"
    "  compare RECON TRUTH            fidelity: mid-plane topology and IoU, distances\n"
    "  rois PLAN.dcm                  the ROIs of a DICOM RT Structure Set\n"
    "                                 (reconstruct PLAN.dcm --roi NAME|NUMBER -o M)\n"
    "\n"
    "Run 'cmbg <command> --help' for a command's options.\n"
    "Exit codes: 0 ok, 1 bad input, 2 usage, 3 result failed its check.\n";

}  // namespace

int main(int argc, char** argv) {
    using namespace cmbg::cli;
    (void)cmbg::tune_allocator_for_reconstruct();  // a program's choice (allocator.hpp)
    if (argc < 2) {
        std::fputs(kUsage, stderr);
        return kExitUsage;
    }
    const std::string cmd = argv[1];
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
        std::fputs(kUsage, stdout);
        return kExitOk;
    }
    if (cmd == "--version") {
        std::puts("cmbg 0.1.0");
        return kExitOk;
    }
    Args args(argc, argv, 2);
    if (cmd == "info") return cmd_info(args);
    if (cmd == "reconstruct") return cmd_reconstruct(args);
    if (cmd == "check") return cmd_check(args);
    if (cmd == "groups") return cmd_groups(args);
    if (cmd == "explain") return cmd_explain(args);
    if (cmd == "render") return cmd_render(args);
    if (cmd == "slice") return cmd_slice(args);
    if (cmd == "compare") return cmd_compare(args);
    if (cmd == "rois") return cmd_rois(args);
    std::fprintf(stderr, "cmbg: unknown command '%s' (try cmbg --help)\n", cmd.c_str());
    return kExitUsage;
}
