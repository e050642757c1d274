// cmd_compare.cpp — `cmbg compare RECON TRUTH`: fidelity of a reconstruction
// against the mesh it was sliced from (compare.hpp), at the mid-planes.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "cli.hpp"
#include "cmbg/compare.hpp"
#include "cmbg/io.hpp"
#include "cmbg/mesh_io.hpp"

namespace cmbg::cli {
namespace {

/// Most mid-planes derived from the reconstruction's own vertex heights.
constexpr std::size_t kMaxDerivedPlanes = 4096;

constexpr const char* kHelp =
    "usage: cmbg compare RECON.mesh TRUTH.mesh [--mid MID.cnt | --slices N]\n"
    "                    [--axis x|y|z] [--samples S] [--no-self-check] [--json]\n"
    "\n"
    "Compares a reconstructed mesh with the true surface, per mid-plane (the\n"
    "planes between the slices, which the reconstruction never saw): same\n"
    "contours and nesting (topology match), region IoU; over the surfaces:\n"
    "symmetric Hausdorff and mean distance / the truth's bounding-box diagonal\n"
    "(vertices + S area-weighted samples per surface, fixed seed), volume\n"
    "ratio, genus and components of both. A reconstruction that is not closed\n"
    "is reported and still measured. Coincident vertices of TRUTH are merged\n"
    "(those of RECON are kept: the pipeline splits pinches into such copies).\n"
    "Mid-planes: --mid MID.cnt takes them and the truth's sections from a\n"
    "  `cmbg slice --mid` file; --slices N recomputes them as `cmbg slice -n N`\n"
    "  does (N - 1 planes at (k + 1) / N of the truth's extent) and cuts the\n"
    "  truth there; with neither, the reconstruction's distinct vertex heights\n"
    "  along the axis are taken as the slice planes (cmbg reconstruct puts every\n"
    "  vertex on a slice) and the mid-planes lie halfway between them.\n"
    "  --axis A      slicing axis (default z)\n"
    "  --samples S   area-weighted samples per surface (default 20000)\n"
    "  --no-self-check  skip the self-intersection test of both meshes\n"
    "  --json        the report as JSON\n"
    "Exit 1 when a file cannot be read or a mesh is unusable.\n";

/// The mesh coordinate along axis.
double along(const Point3& p, SliceAxis axis) {
    return axis == SliceAxis::X ? p.x : axis == SliceAxis::Y ? p.y : p.z;
}

/// Halfway between consecutive distinct vertex heights of m (empty if too many).
std::vector<double> derived_mid_planes(const TriangleMesh& m, SliceAxis axis) {
    std::vector<double> z;
    for (const Point3& p : m.vertices) z.push_back(along(p, axis));
    std::sort(z.begin(), z.end());
    z.erase(std::unique(z.begin(), z.end()), z.end());
    std::vector<double> mid;
    if (z.size() > kMaxDerivedPlanes) return mid;
    for (std::size_t k = 0; k + 1 < z.size(); ++k) mid.push_back(0.5 * (z[k] + z[k + 1]));
    return mid;
}

}  // namespace

int cmd_compare(Args& args) {
    if (args.flag("--help") || args.flag("-h")) {
        std::fputs(kHelp, stdout);
        return kExitOk;
    }
    const bool json = args.flag("--json");
    std::string problem;
    const double slices = number_option(args, "--slices", 0.0, problem);
    const double samples = number_option(args, "--samples", kDefaultCompareSamples, problem);
    const std::string mid = args.value("--mid");
    const std::string axis_name = args.value("--axis", "z");
    CompareOptions options;
    options.self_intersections = !args.flag("--no-self-check");
    const std::vector<std::string> files = args.positional();
    if (!problem.empty()) return usage_error("compare", problem);
    if (!args.problem().empty()) return usage_error("compare", args.problem());
    if (files.size() != 2) return usage_error("compare", "expected RECON and TRUTH mesh files");
    if (axis_name == "x") options.axis = SliceAxis::X;
    else if (axis_name == "y") options.axis = SliceAxis::Y;
    else if (axis_name == "z") options.axis = SliceAxis::Z;
    else return usage_error("compare", "--axis must be x, y or z");
    if (!mid.empty() && slices != 0) return usage_error("compare", "give --mid or --slices, not both");
    if (slices != 0 && (!(slices >= 2) || slices > kMaxSliceCount ||
                        slices != static_cast<double>(static_cast<int>(slices))))
        return usage_error("compare", "--slices needs an integer in [2, " +
                                          std::to_string(kMaxSliceCount) + "]");
    constexpr double kMaxSamples = 1e8;
    if (!(samples >= 0) || samples > kMaxSamples ||
        samples != static_cast<double>(static_cast<std::uint32_t>(samples)))
        return usage_error("compare", "--samples needs an integer in [0, 1e8]");
    options.samples = static_cast<std::uint32_t>(samples);

    Result<TriangleMesh> recon = read_mesh_file(files[0]);
    if (!recon.ok()) {
        std::fprintf(stderr, "%s\n", recon.error.to_string().c_str());
        return kExitBadInput;
    }
    Result<TriangleMesh> truth = read_mesh_file(files[1]);
    if (!truth.ok()) {
        std::fprintf(stderr, "%s\n", truth.error.to_string().c_str());
        return kExitBadInput;
    }
    // The truth comes from other tools: exactly coincident vertices are one
    // point of the surface (the reconstruction's copies are kept: they are
    // its pinch repairs).
    (void)merge_coincident_vertices(truth.value);
    Result<ComparisonReport> report;
    if (!mid.empty()) {
        Result<Stack> m = read_cnt_file(mid);
        if (!m.ok()) {
            std::fprintf(stderr, "%s\n", m.error.to_string().c_str());
            return kExitBadInput;
        }
        report = compare(recon.value, truth.value, m.value, options);
    } else {
        std::vector<double> heights;
        if (slices != 0) {
            SliceOptions so;
            so.count = static_cast<int>(slices);
            so.mid = true;
            double lo = along(truth.value.vertices.empty() ? Point3{} : truth.value.vertices[0],
                              options.axis);
            double hi = lo;
            for (const Point3& p : truth.value.vertices) {
                lo = std::min(lo, along(p, options.axis));
                hi = std::max(hi, along(p, options.axis));
            }
            heights = slice_heights(lo, hi, so);
        } else {
            heights = derived_mid_planes(recon.value, options.axis);
            if (heights.empty())
                return usage_error("compare", files[0] + " has more than " +
                                                  std::to_string(kMaxDerivedPlanes) +
                                                  " vertex heights (or one): give --mid or --slices");
        }
        report = compare(recon.value, truth.value, heights, options);
    }
    if (!report.ok()) {
        std::fprintf(stderr, "%s\n", report.error.to_string().c_str());
        return kExitBadInput;
    }
    std::fputs(json ? (to_json(report.value) + "\n").c_str() : to_text(report.value).c_str(),
               stdout);
    return kExitOk;
}

}  // namespace cmbg::cli
