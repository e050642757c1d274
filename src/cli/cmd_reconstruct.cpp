// cmd_reconstruct.cpp — `cmbg reconstruct`: the pipeline from a .cnt stack to a mesh file.
#include <cstdio>
#include <unistd.h>

#include "cli.hpp"
#include "cmbg/io.hpp"
#include "cmbg/mesh_io.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/render.hpp"
#include "cmbg/report.hpp"
#include "cmbg/trace.hpp"

namespace cmbg::cli {
namespace {

constexpr const char* kHelp =
    "usage: cmbg reconstruct STACK.cnt -o OUT.{obj,off,ply,stl} [options]\n"
    "       cmbg reconstruct PLAN.dcm --roi NAME|NUMBER -o OUT.stl [options]\n"
    "       cmbg reconstruct PLAN.dcm --all-rois -o DIR/ [options]\n"
    "\n"
    "Builds the closed surface through the stack's contours: mapping groups\n"
    "decide which regions of consecutive slices connect, Boissonnat-Geiger\n"
    "tetrahedra build each connection, a halfedge B-Rep checks the result.\n"
    "\n"
    "options:\n"
    "  -o FILE            output mesh; the format follows the extension\n"
    "  --method cmbg|bg   cmbg (default): mapping groups; bg: one BG call per slab\n"
    "  --threshold T      mapping relation threshold in [0, 1) (default 0.2)\n"
    "  --threads N        slabs in parallel (default: all cores); same output for any N\n"
    "  --report FILE      the full report as JSON (groups, events, repairs, check, timings)\n"
    "  --png FILE         also render a picture of the result\n"
    "  --html FILE        the teaching report: one self-contained page, every step per slab\n"
    "  --no-timings       leave the timings out of the --html page (byte-identical pages)\n"
    "  --ply-ascii        PLY as text instead of binary\n"
    "  --repair           rewrite touching contours (keyholes, outlines meeting at a\n"
    "                     point) into separate simple ones; each repair on stderr\n"
    "  --no-repair        do not split pinched vertices and edges\n"
    "  --no-self-check    skip the self-intersection test\n"
    "  --roi NAME|NUMBER  DICOM RT-STRUCT input: the ROI to reconstruct\n"
    "  --all-rois         DICOM RT-STRUCT input: every ROI, one DIR/NUMBER_NAME.stl each\n"
    "  --format EXT       with --all-rois: obj, off, ply or stl (default stl)\n"
    "\n"
    "Exit 0 when the result is a closed, oriented, manifold solid without\n"
    "self-intersections; 1 on bad input; 2 on usage errors; 3 when the mesh was\n"
    "written but fails that check (the report says why).\n";

}  // namespace

int cmd_reconstruct(Args& args) {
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
    const double threads = number_option(args, "--threads", 0, problem);
    const std::string report_path = args.value("--report");
    const std::string png_path = args.value("--png");
    const std::string html_path = args.value("--html");
    const bool html_timings = !args.flag("--no-timings");
    MeshWriteOptions write_options;
    write_options.ply_ascii = args.flag("--ply-ascii");
    options.repair_pinches = !args.flag("--no-repair");
    options.repair_touching = args.flag("--repair");
    options.self_intersections = !args.flag("--no-self-check");
    const std::string roi = args.value("--roi");
    const bool all_rois = args.flag("--all-rois");
    const std::string all_format = args.value("--format", "stl");
    const std::vector<std::string> files = args.positional();
    if (problem.empty()) problem = args.problem();
    if (!problem.empty()) return usage_error("reconstruct", problem);
    if (files.size() != 1) return usage_error("reconstruct", "expected one STACK.cnt file");
    if (out.empty()) return usage_error("reconstruct", "missing -o OUT (the mesh to write)");
    if (!(threads >= 0 && threads <= 1024 && threads == static_cast<unsigned>(threads)))
        return usage_error("reconstruct", "--threads must be a whole number from 0 to 1024");
    options.threads = static_cast<unsigned>(threads);
    const bool dicom = is_dicom_input(files[0]);
    if ((all_rois || !roi.empty()) && !dicom)
        return usage_error("reconstruct", "--roi and --all-rois need a DICOM RT-STRUCT input");
    if (all_rois) return reconstruct_all_rois(files[0], out, all_format, options, write_options);
    if (Result<MeshFormat> f = mesh_format_for_path(out); !f.ok())
        return usage_error("reconstruct", f.error.message);

    DicomInput dicom_input;
    Result<Stack> stack = dicom ? load_dicom_roi(files[0], roi, dicom_input) : read_cnt_file(files[0]);
    if (!stack.ok()) {
        std::fprintf(stderr, "%s\n", stack.error.to_string().c_str());
        return kExitBadInput;
    }
    const bool tty = isatty(STDERR_FILENO) != 0;
    if (tty) std::fprintf(stderr, "reconstructing %s ...\r", files[0].c_str());
    const Stack input = options.repair_touching ? Stack{} : stack.value;  // for the hint
    ReconstructTrace trace;  // filled only for --html
    if (!html_path.empty()) options.trace = &trace;
    Result<Reconstruction> r = reconstruct(std::move(stack.value), options);
    if (tty) std::fprintf(stderr, "%*s\r", 60, "");
    if (!r.ok()) {
        if (dicom) r.error = annotate(r.error, dicom_input.rt, dicom_input.rs);
        std::fprintf(stderr, "%s\n", r.error.to_string().c_str());
        if (!options.repair_touching) print_repair_hint(input, r.error);
        return kExitBadInput;
    }
    const ReconstructReport& rep = r.value.report;
    if (options.repair_touching) print_repairs_stderr("reconstruct", rep.input_repairs);
    // Every output is complete before any is renamed into place (output.cpp).
    OutputFiles outputs;
    outputs.add(out, write_mesh(r.value.mesh, mesh_format_for_path(out).value, write_options));
    if (!report_path.empty()) outputs.add(report_path, to_json(rep) + "\n");
    if (!png_path.empty())
        outputs.add(png_path, encode_png(render(r.value.mesh.vertices, r.value.mesh.triangles)));
    if (!html_path.empty()) {
        ReportOptions ro;
        char threshold[32];
        std::snprintf(threshold, sizeof threshold, "%g", options.threshold);
        ro.subtitle = files[0] + " - method " + method + ", threshold " + threshold;
        ro.timings = html_timings;
        outputs.add(html_path, report_html(r.value, trace, ro));
    }
    if (const int code = write_outputs(outputs); code != kExitOk) return code;
    std::uint64_t steiner = 0, bg_calls = 0, caps = 0, events = 0, bridges = 0;
    for (const ConformStats& c : rep.conform) steiner += c.steiner_delaunay + c.steiner_gabriel;
    for (const SlabReport& s : rep.slabs) {
        bg_calls += s.bg_calls;
        caps += s.cap_calls;
        bridges += s.bridges;
        for (const TopoEvent& e : s.mapping.events) events += event_handle(e.kind) >= 0;
    }
    std::printf("input: %zu slices; repairs: %zu; points on long edges: %llu; Steiner points: %llu\n",
                rep.conform.size(), rep.input_repairs.size(),
                static_cast<unsigned long long>(rep.resampled_points),
                static_cast<unsigned long long>(steiner));
    std::printf("surfacing: %llu BG calls, %llu caps, %llu topological events (%s)\n",
                static_cast<unsigned long long>(bg_calls), static_cast<unsigned long long>(caps),
                static_cast<unsigned long long>(events), method.c_str());
    std::printf("bridges (triangles joining non-overlapping contours): %llu\n",
                static_cast<unsigned long long>(bridges));
    std::printf("pinch repairs: %u (edges split %u, %u of them between touching voids; "
                "vertices split %u); cancelled flat caps: %llu\n",
                rep.pinch_repairs.total(), rep.pinch_repairs.edges_split,
                rep.pinch_repairs.edges_split_across_voids, rep.pinch_repairs.vertices_split,
                static_cast<unsigned long long>(rep.cancelled_caps));
    std::fputs(to_text(rep.mesh).c_str(), stdout);
    std::printf("time: prepare %.3f s, slabs %.3f s, assemble %.3f s, check %.3f s\n",
                rep.seconds_prepare, rep.seconds_slabs, rep.seconds_assemble, rep.seconds_check);
    std::printf("wrote %s\n", out.c_str());
    if (!rep.mesh.is_valid_solid()) {
        std::fprintf(stderr, "cmbg reconstruct: the result is not a valid closed solid (see above)\n");
        return kExitInvalidResult;
    }
    return kExitOk;
}

}  // namespace cmbg::cli
