// cmd_rois.cpp — `cmbg rois`: the ROIs of a DICOM RT Structure Set; and the
// DICOM side of `cmbg reconstruct` (one ROI selected by --roi, or every ROI
// with --all-rois), which cmd_reconstruct.cpp calls (issue 12; dicom.hpp).
#include <cctype>
#include <cstdio>
#include <sys/stat.h>

#include "cli.hpp"
#include "cmbg/io.hpp"
#include "cmbg/mesh_io.hpp"

namespace cmbg::cli {
namespace {

constexpr const char* kHelp =
    "usage: cmbg rois PLAN.dcm\n"
    "\n"
    "Lists the ROIs (structures) of a DICOM RT Structure Set: number, name,\n"
    "contour counts per geometric type, the slices the CLOSED_PLANAR contours\n"
    "make (z range and smallest spacing, patient frame mm), and every contour\n"
    "that reconstruction would skip, with the reason. Reconstruct one with\n"
    "  cmbg reconstruct PLAN.dcm --roi NAME|NUMBER -o OUT.stl\n"
    "or all of them with\n"
    "  cmbg reconstruct PLAN.dcm --all-rois -o DIR/\n"
    "See docs/DICOM.md for what is supported.\n";

std::string num(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

/// "3 CLOSED_PLANAR, 1 POINT" from a ROI's contours.
std::string type_counts(const DicomRoi& roi) {
    constexpr ContourGeometry kAll[] = {ContourGeometry::ClosedPlanar, ContourGeometry::OpenPlanar,
                                        ContourGeometry::OpenNonplanar, ContourGeometry::Point,
                                        ContourGeometry::Other};
    std::string out;
    for (ContourGeometry g : kAll) {
        std::size_t n = 0;
        for (const DicomContour& c : roi.contours) n += c.geometry == g;
        if (n == 0) continue;
        if (!out.empty()) out += ", ";
        out += std::to_string(n) + " " + geometry_name(g);
    }
    return out.empty() ? "no contours" : out;
}

/// Prints the reader's file-level warnings to stderr.
void print_file_warnings(const RtStruct& rt) {
    for (const std::string& w : rt.warnings) std::fprintf(stderr, "%s: warning: %s\n", rt.file.c_str(), w.c_str());
}

}  // namespace

bool is_dicom_input(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f) {
        char head[kDicomPreambleSize + 4];
        const std::size_t n = std::fread(head, 1, sizeof head, f);
        std::fclose(f);
        if (is_dicom_part10(std::string_view(head, n))) return true;
    }
    std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".dcm";
}

Result<Stack> load_dicom_roi(const std::string& path, const std::string& selector, DicomInput& keep) {
    Result<Stack> out;
    Result<RtStruct> rt = read_rtstruct_file(path);
    if (!rt.ok()) {
        out.error = rt.error;
        return out;
    }
    keep.rt = std::move(rt.value);
    print_file_warnings(keep.rt);
    Location where;
    where.file = path;
    if (selector.empty()) {
        std::string names;
        for (const DicomRoi& r : keep.rt.rois) names += " " + std::to_string(r.number) + " '" + r.name + "'";
        out.error = make_error(ErrorCode::InvalidArgument, where,
                               "a DICOM structure set needs --roi NAME|NUMBER or --all-rois; ROIs:" + names);
        return out;
    }
    const int index = find_roi(keep.rt, selector);
    if (index < 0) {
        out.error = make_error(ErrorCode::InvalidArgument, where, "no ROI named or numbered '" + selector + "'");
        return out;
    }
    Result<RoiStack> rs = roi_to_stack(keep.rt, index);
    for (const std::string& w : rs.value.warnings) std::fprintf(stderr, "%s: warning: %s\n", path.c_str(), w.c_str());
    if (!rs.ok()) {
        out.error = rs.error;
        return out;
    }
    keep.rs = std::move(rs.value);
    out.value = keep.rs.stack;
    return out;
}

int reconstruct_all_rois(const std::string& path, const std::string& dir, const std::string& format,
                         const ReconstructOptions& options, const MeshWriteOptions& write_options) {
    if (Result<MeshFormat> f = mesh_format_for_path("x." + format); !f.ok())
        return usage_error("reconstruct", "--format: " + f.error.message);
    if (dir.empty()) return usage_error("reconstruct", "missing -o DIR (the folder for the meshes)");
    Result<RtStruct> rt = read_rtstruct_file(path);
    if (!rt.ok()) {
        std::fprintf(stderr, "%s\n", rt.error.to_string().c_str());
        return kExitBadInput;
    }
    print_file_warnings(rt.value);
    struct stat st {};
    if (stat(dir.c_str(), &st) != 0 && mkdir(dir.c_str(), 0777) != 0) {
        std::fprintf(stderr, "cmbg reconstruct: cannot create the folder %s\n", dir.c_str());
        return kExitBadInput;
    }
    const std::string prefix = dir.empty() || dir.back() == '/' ? dir : dir + "/";
    int failed = 0, invalid = 0, written = 0;
    for (std::size_t i = 0; i < rt.value.rois.size(); ++i) {
        const DicomRoi& roi = rt.value.rois[i];
        const std::string label = "ROI " + std::to_string(roi.number) + " '" + roi.name + "'";
        Result<RoiStack> rs = roi_to_stack(rt.value, static_cast<int>(i));
        for (const std::string& w : rs.value.warnings) std::fprintf(stderr, "%s: warning: %s\n", path.c_str(), w.c_str());
        if (!rs.ok()) {
            const bool nothing_closed = rs.value.closed == 0;
            std::printf("%s: %s: %s\n", label.c_str(), nothing_closed ? "skipped" : "FAILED",
                        rs.error.message.c_str());
            failed += !nothing_closed;
            continue;
        }
        Result<Reconstruction> r = reconstruct(rs.value.stack, options);
        if (!r.ok()) {
            std::printf("%s: FAILED: %s\n", label.c_str(), annotate(r.error, rt.value, rs.value).to_string().c_str());
            ++failed;
            continue;
        }
        const std::string out = prefix + roi_file_stem(roi) + "." + format;
        OutputFiles outputs;  // temporary file + rename: nothing partial on failure
        outputs.add(out, write_mesh(r.value.mesh, mesh_format_for_path(out).value, write_options));
        if (Error e = outputs.commit(); !e.ok()) {
            std::printf("%s: FAILED: %s\n", label.c_str(), e.to_string().c_str());
            ++failed;
            continue;
        }
        ++written;
        const bool valid = r.value.report.mesh.is_valid_solid();
        invalid += !valid;
        std::printf("%s: %zu slices, %zu triangles, %s -> %s\n", label.c_str(), rs.value.stack.slices.size(),
                    r.value.mesh.triangles.size(), valid ? "valid closed solid" : "NOT a valid solid", out.c_str());
    }
    std::printf("%d meshes written, %d ROIs failed, %d invalid\n", written, failed, invalid);
    return failed ? kExitBadInput : invalid ? kExitInvalidResult : kExitOk;
}

int cmd_rois(Args& args) {
    if (args.flag("--help") || args.flag("-h")) {
        std::fputs(kHelp, stdout);
        return kExitOk;
    }
    const std::vector<std::string> files = args.positional();
    if (const std::string p = args.problem(); !p.empty()) return usage_error("rois", p);
    if (files.size() != 1) return usage_error("rois", "expected one PLAN.dcm file");
    Result<RtStruct> rt = read_rtstruct_file(files[0]);
    if (!rt.ok()) {
        std::fprintf(stderr, "%s\n", rt.error.to_string().c_str());
        return kExitBadInput;
    }
    const RtStruct& s = rt.value;
    std::printf("%s: %zu ROIs (transfer syntax %s)\n", files[0].c_str(), s.rois.size(),
                s.transfer_syntax.empty() ? "none: a raw data set" : s.transfer_syntax.c_str());
    for (const std::string& w : s.warnings) std::printf("  warning: %s\n", w.c_str());
    for (std::size_t i = 0; i < s.rois.size(); ++i) {
        const DicomRoi& roi = s.rois[i];
        std::printf("ROI %ld '%s': %zu contours (%s)", roi.number, roi.name.c_str(), roi.contours.size(),
                    type_counts(roi).c_str());
        Result<RoiStack> rs = roi_to_stack(s, static_cast<int>(i));
        if (rs.ok())
            std::printf("; %zu slices, z %s .. %s mm, spacing %s mm\n", rs.value.stack.slices.size(),
                        num(rs.value.z_min).c_str(), num(rs.value.z_max).c_str(),
                        rs.value.min_spacing > 0 ? num(rs.value.min_spacing).c_str() : "- (one slice)");
        else
            std::printf("; not reconstructible: %s\n", rs.error.message.c_str());
        for (const std::string& w : rs.value.warnings) std::printf("  warning: %s\n", w.c_str());
    }
    return kExitOk;
}

}  // namespace cmbg::cli
