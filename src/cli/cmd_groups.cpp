// cmd_groups.cpp — `cmbg groups STACK.cnt`: the mapping groups of every slab.
#include <cstdio>

#include "cli.hpp"
#include "cmbg/clip.hpp"
#include "cmbg/forest.hpp"
#include "cmbg/io.hpp"
#include "cmbg/mapping.hpp"

namespace cmbg::cli {
namespace {

constexpr const char* kHelp =
    "usage: cmbg groups STACK.cnt [--threshold T] [--json] [--dot GRAPH.dot]\n"
    "\n"
    "For every pair of consecutive slices: the raw mapping groups (Table 1 of\n"
    "the paper), the screening of hole groups (rules i-iv), the depurated\n"
    "surfacing calls (Table 2) and the topological events. --json prints it\n"
    "for programs; --dot writes the Reeb-style graph for Graphviz.\n";

}  // namespace

int cmd_groups(Args& args) {
    if (args.flag("--help") || args.flag("-h")) {
        std::fputs(kHelp, stdout);
        return kExitOk;
    }
    std::string problem;
    MappingOptions mo;
    mo.threshold = number_option(args, "--threshold", mo.threshold, problem);
    const bool json = args.flag("--json");
    const std::string dot = args.value("--dot");
    const std::vector<std::string> files = args.positional();
    if (problem.empty()) problem = args.problem();
    if (!problem.empty()) return usage_error("groups", problem);
    if (files.size() != 1) return usage_error("groups", "expected one STACK.cnt file");
    Result<Stack> read = read_cnt_file(files[0]);
    if (!read.ok()) {
        std::fprintf(stderr, "%s\n", read.error.to_string().c_str());
        return kExitBadInput;
    }
    Stack& stack = read.value;
    ValidationReport report = normalize_and_validate(stack);
    if (!report.error.ok()) {
        std::fprintf(stderr, "%s\n", report.error.to_string().c_str());
        return kExitBadInput;
    }
    const std::size_t n = stack.slices.size();
    std::vector<Forest> forests(n);
    std::vector<std::vector<PolygonWithHoles>> polygons(n);
    std::vector<SliceRegions> regions(n);
    for (std::size_t i = 0; i < n; ++i) {
        forests[i] = build_forest(stack.slices[i]);
        (void)normalize_orientation(stack.slices[i], forests[i], static_cast<int>(i), report.repairs);
        for (std::uint32_t c = 0; c < stack.slices[i].contours.size(); ++c)
            polygons[i].push_back(polygon_with_holes(stack.slices[i], forests[i], c));
        regions[i] = slice_regions(forests[i], polygons[i]);
    }
    std::vector<SlabMapping> slabs;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        auto overlap = [&](std::uint32_t a, std::uint32_t b) {
            return overlap_area(polygons[i][a], polygons[i + 1][b]);
        };
        mo.lower_slice = static_cast<int>(i);
        Result<SlabMapping> m = map_slab(regions[i], regions[i + 1], make_overlap_oracle(overlap), mo);
        if (!m.ok()) {
            std::fprintf(stderr, "%s\n", m.error.to_string().c_str());
            return kExitBadInput;
        }
        slabs.push_back(std::move(m.value));
    }
    std::vector<const Forest*> fp;
    for (const Forest& f : forests) fp.push_back(&f);
    if (json) {
        Result<std::string> j = mapping_json(fp, slabs);
        if (!j.ok()) {
            std::fprintf(stderr, "%s\n", j.error.to_string().c_str());
            return kExitBadInput;
        }
        std::printf("%s\n", j.value.c_str());
    } else {
        for (std::size_t i = 0; i < slabs.size(); ++i)
            std::printf("== slab %zu (slice %zu -> %zu)\n%s\n", i, i, i + 1,
                        describe_slab(slabs[i]).c_str());
    }
    if (!dot.empty()) {
        Result<std::string> d = reeb_graph_dot(fp, slabs);
        if (!d.ok()) {
            std::fprintf(stderr, "%s\n", d.error.to_string().c_str());
            return kExitBadInput;
        }
        OutputFiles outputs;  // a temporary file renamed into place (output.cpp)
        outputs.add(dot, std::move(d.value));
        if (const int code = write_outputs(outputs); code != kExitOk) return code;
    }
    return kExitOk;
}

}  // namespace cmbg::cli
