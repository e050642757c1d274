// cmd_slice.cpp — `cmbg slice MESH -n N`: cut a closed mesh into a contour
// stack (and optionally the mid-plane cross-sections, the ground truth).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli.hpp"
#include "cmbg/io.hpp"
#include "cmbg/mesh_io.hpp"
#include "cmbg/slice.hpp"

namespace cmbg::cli {
namespace {

constexpr const char* kHelp =
    "usage: cmbg slice MESH.{obj,off,ply,stl} -n N [--axis x|y|z] -o STACK.cnt\n"
    "                  [--mid MID.cnt]\n"
    "\n"
    "Cuts a closed triangle mesh by N parallel planes, evenly spaced inside its\n"
    "extent along the axis (plane k at (k + 0.5) / N of it), into a contour stack.\n"
    "Planes through a vertex are moved up to the next double until none is.\n"
    "Segments are linked through the mesh edges they cross. Slice coordinates:\n"
    "axis z -> (x, y), axis x -> (y, z), axis y -> (z, x) (right-handed).\n"
    "  -n N          number of slices (>= 1)\n"
    "  --axis A      x, y or z (default z)\n"
    "  -o FILE       the stack (.cnt)\n"
    "  --mid FILE    also the N - 1 cross-sections midway between the slices\n"
    "Exit 1 when the mesh cannot be read or is open/non-manifold along a plane.\n";

}  // namespace

int cmd_slice(Args& args) {
    if (args.flag("--help") || args.flag("-h")) {
        std::fputs(kHelp, stdout);
        return kExitOk;
    }
    std::string problem;
    const double n = number_option(args, "-n", 0.0, problem);
    const std::string axis_name = args.value("--axis", "z");
    const std::string out = args.value("-o");
    const std::string mid = args.value("--mid");
    const std::vector<std::string> files = args.positional();
    if (!problem.empty()) return usage_error("slice", problem);
    if (!args.problem().empty()) return usage_error("slice", args.problem());
    if (files.size() != 1) return usage_error("slice", "expected one mesh file");
    if (out.empty()) return usage_error("slice", "missing -o STACK.cnt");
    if (!(n >= 1) || n > kMaxSliceCount || n != static_cast<double>(static_cast<int>(n)))
        return usage_error("slice", "-n needs an integer in [1, " +
                                        std::to_string(kMaxSliceCount) + "]");
    SliceOptions options;
    options.count = static_cast<int>(n);
    if (axis_name == "x") options.axis = SliceAxis::X;
    else if (axis_name == "y") options.axis = SliceAxis::Y;
    else if (axis_name == "z") options.axis = SliceAxis::Z;
    else return usage_error("slice", "--axis must be x, y or z");
    if (!mid.empty() && options.count < 2)
        return usage_error("slice", "--mid needs at least 2 slices");

    Result<TriangleMesh> mesh = read_mesh_file(files[0]);
    if (!mesh.ok()) {
        std::fprintf(stderr, "%s\n", mesh.error.to_string().c_str());
        return kExitBadInput;
    }
    Result<Stack> stack = slice_mesh(mesh.value, options);
    if (!stack.ok()) {
        std::fprintf(stderr, "%s: %s\n", files[0].c_str(), stack.error.to_string().c_str());
        return kExitBadInput;
    }
    OutputFiles outputs;  // both stacks or neither (output.cpp)
    outputs.add(out, write_cnt(stack.value));
    Result<Stack> m;
    if (!mid.empty()) {
        options.mid = true;
        m = slice_mesh(mesh.value, options);
        if (!m.ok()) {
            std::fprintf(stderr, "%s: mid-planes: %s\n", files[0].c_str(),
                         m.error.to_string().c_str());
            return kExitBadInput;
        }
        outputs.add(mid, write_cnt(m.value));
    }
    if (const int code = write_outputs(outputs); code != kExitOk) return code;
    std::size_t contours = 0;
    for (const Slice& s : stack.value.slices) contours += s.contours.size();
    std::printf("%s: %zu slices, %zu contours, %zu vertices\n", out.c_str(),
                stack.value.slices.size(), contours, vertex_count(stack.value));
    if (!mid.empty())
        std::printf("%s: %zu mid-plane slices, %zu vertices\n", mid.c_str(),
                    m.value.slices.size(), vertex_count(m.value));
    return kExitOk;
}

}  // namespace cmbg::cli
