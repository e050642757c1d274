// cmd_render.cpp — `cmbg render MESH -o PICTURE.png`.
#include <cstdio>

#include "cli.hpp"
#include "cmbg/io.hpp"
#include "cmbg/mesh_io.hpp"
#include "cmbg/render.hpp"

namespace cmbg::cli {
namespace {

constexpr const char* kHelp =
    "usage: cmbg render MESH.{obj,off,ply,stl} -o PICTURE.png [options]\n"
    "\n"
    "A flat-shaded picture (software z-buffer); triangles seen from behind are\n"
    "red, so a correctly oriented closed mesh shows no red.\n"
    "\n"
    "options: --width W (800) --height H (600) --azimuth DEG (35) --elevation DEG (25)\n";

constexpr double kMaxPixels = 8192;  // per side: bounds the memory of the z-buffer

}  // namespace

int cmd_render(Args& args) {
    if (args.flag("--help") || args.flag("-h")) {
        std::fputs(kHelp, stdout);
        return kExitOk;
    }
    RenderOptions o;
    std::string problem;
    const std::string out = args.value("-o");
    const double w = number_option(args, "--width", o.width, problem);
    const double h = number_option(args, "--height", o.height, problem);
    o.azimuth_deg = number_option(args, "--azimuth", o.azimuth_deg, problem);
    o.elevation_deg = number_option(args, "--elevation", o.elevation_deg, problem);
    const std::vector<std::string> files = args.positional();
    if (problem.empty()) problem = args.problem();
    if (!problem.empty()) return usage_error("render", problem);
    if (files.size() != 1) return usage_error("render", "expected one mesh file");
    if (out.empty()) return usage_error("render", "missing -o PICTURE.png");
    if (!(w >= 1 && w <= kMaxPixels && h >= 1 && h <= kMaxPixels))
        return usage_error("render", "--width and --height must lie in [1, 8192]");
    o.width = static_cast<int>(w);
    o.height = static_cast<int>(h);
    Result<TriangleMesh> mesh = read_mesh_file(files[0]);
    if (!mesh.ok()) {
        std::fprintf(stderr, "%s\n", mesh.error.to_string().c_str());
        return kExitBadInput;
    }
    for (const auto& t : mesh.value.triangles)
        for (std::uint32_t v : t)
            if (v >= mesh.value.vertices.size()) {
                std::fprintf(stderr, "%s: a triangle refers to vertex %u of %zu\n", files[0].c_str(),
                             v, mesh.value.vertices.size());
                return kExitBadInput;
            }
    OutputFiles outputs;  // a temporary file renamed into place (output.cpp)
    outputs.add(out, encode_png(render(mesh.value.vertices, mesh.value.triangles, o)));
    return write_outputs(outputs);
}

}  // namespace cmbg::cli
