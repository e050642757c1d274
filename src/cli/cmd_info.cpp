// cmd_info.cpp — `cmbg info STACK.cnt`: what a stack holds and whether it is valid.
#include <algorithm>
#include <cstdio>

#include "cli.hpp"
#include "cmbg/forest.hpp"
#include "cmbg/io.hpp"
#include "cmbg/repair.hpp"

namespace cmbg::cli {
namespace {

constexpr const char* kHelp =
    "usage: cmbg info STACK.cnt [--repair]\n"
    "\n"
    "Reads a NUAGES .cnt stack, repairs what is safe to repair (duplicate\n"
    "vertices, repeated closing vertices, orientation) and reports every\n"
    "repair, validates it (simple, non-touching contours, increasing z) and\n"
    "prints per slice: z, contours, vertices, solids, holes, nesting depth.\n"
    "Exit 1 with the first problem (file:line, slice, contour, vertex) if invalid.\n"
    "\n"
    "  --repair   first rewrite touching contours (keyholes, outlines meeting at a\n"
    "             point) into separate simple ones, each repair reported\n";

const char* repair_name(Repair::Kind k) {
    switch (k) {
        case Repair::Kind::DuplicateVertex: return "removed duplicate vertex";
        case Repair::Kind::ClosingVertex: return "removed repeated closing vertex";
        case Repair::Kind::Reoriented: return "reversed orientation";
        case Repair::Kind::TouchRewritten: return "rewrote touching contours";
        case Repair::Kind::TouchSeparated: return "separated a touch point";
        case Repair::Kind::ChannelRemoved: return "removed a zero-width channel";
    }
    return "repair";
}

void print_repairs(const std::vector<Repair>& repairs) {
    std::printf("repairs: %zu\n", repairs.size());
    for (const Repair& r : repairs)
        std::printf("  %s%s%s%s\n", format_location(r.where).c_str(), repair_name(r.kind),
                    r.message.empty() ? "" : ": ", r.message.c_str());
}

}  // namespace

int cmd_info(Args& args) {
    if (args.flag("--help") || args.flag("-h")) {
        std::fputs(kHelp, stdout);
        return kExitOk;
    }
    const bool repair = args.flag("--repair");
    const std::vector<std::string> files = args.positional();
    if (!args.problem().empty()) return usage_error("info", args.problem());
    if (files.size() != 1) return usage_error("info", "expected one STACK.cnt file");

    Result<Stack> read = read_cnt_file(files[0]);
    if (!read.ok()) {
        std::fprintf(stderr, "%s\n", read.error.to_string().c_str());
        return kExitBadInput;
    }
    Stack& stack = read.value;
    const Stack input = repair ? Stack{} : stack;  // for the --repair hint
    std::vector<Repair> touch;
    if (repair) {
        (void)repair_touching(stack, touch);
        print_repairs_stderr("info", touch);
    }
    ValidationReport report = normalize_and_validate(stack);
    report.repairs.insert(report.repairs.begin(), touch.begin(), touch.end());
    std::printf("file: %s\n", files[0].c_str());
    std::size_t contours = 0;
    for (const Slice& s : stack.slices) contours += s.contours.size();
    std::printf("slices: %zu  contours: %zu  vertices: %zu\n", stack.slices.size(), contours,
                vertex_count(stack));
    if (!report.error.ok()) {
        print_repairs(report.repairs);
        std::printf("validation: FAILED\n");
        std::fprintf(stderr, "%s\n", report.error.to_string().c_str());
        if (!repair) print_repair_hint(input, report.error);
        return kExitBadInput;
    }
    std::printf("%-6s %-12s %-9s %-9s %-7s %-6s %-6s\n", "slice", "z", "contours", "vertices",
                "solids", "holes", "depth");
    std::uint32_t stack_depth = 0;
    for (std::size_t i = 0; i < stack.slices.size(); ++i) {
        Slice& s = stack.slices[i];
        const Forest forest = build_forest(s);
        (void)normalize_orientation(s, forest, static_cast<int>(i), report.repairs);
        std::size_t solids = 0;
        for (const ForestNode& n : forest.nodes) solids += n.solid() ? 1 : 0;
        const std::uint32_t depth = forest.max_depth();
        stack_depth = std::max(stack_depth, depth);
        std::printf("%-6zu %-12g %-9zu %-9zu %-7zu %-6zu %-6u\n", i, s.z, s.contours.size(),
                    vertex_count(s), solids, s.contours.size() - solids,
                    s.contours.empty() ? 0u : depth);
    }
    std::printf("max nesting depth: %u\n", stack_depth);
    print_repairs(report.repairs);
    std::printf("validation: ok\n");
    return kExitOk;
}

}  // namespace cmbg::cli
