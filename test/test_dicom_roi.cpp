// Tests of the RT-STRUCT ROI -> Stack conversion (dicom.hpp), reconstruction
// of synthetic ROIs with known volume, the real samples fetched by
// test/fetch_dicom_samples.sh (CMBG_DICOM_SAMPLES; skipped when missing), and
// the `cmbg rois` / `cmbg reconstruct --roi|--all-rois` commands (CMBG_CLI).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/wait.h>
#include <utility>
#include <vector>

#include "cmbg/dicom.hpp"
#include "cmbg/io.hpp"
#include "cmbg/reconstruct.hpp"
#include "test_dicom_writer.hpp"

#include "test_cli_util.hpp"

namespace {

using cmbg::ErrorCode;

cmbg::RtStruct parse(const std::vector<dcmw::Roi>& rois, const std::string& file = "plan.dcm") {
    cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(dcmw::rtstruct_file(rois), file);
    REQUIRE_MESSAGE(rt.ok(), rt.error.to_string());
    return rt.value;
}

/// A 20 x 20 box from z = -2.5 to 2.5 (volume 2000), three squares in file order 1, 0, 2.
dcmw::Roi box() {
    dcmw::Roi r;
    r.number = 7;
    r.name = "Bladder wall";
    r.contours = {dcmw::square(1.25, -3.5, 10, 0.0), dcmw::square(1.25, -3.5, 10, -2.5),
                  dcmw::square(1.25, -3.5, 10, 2.5)};
    return r;
}

/// Rotates p about the x axis by angle a (radians).
cmbg::Point3 rot_x(cmbg::Point3 p, double a) {
    return {p.x, p.y * std::cos(a) - p.z * std::sin(a), p.y * std::sin(a) + p.z * std::cos(a)};
}

using clitest::cli;
using clitest::Run;

/// A scratch path next to the program (inside the build folder).
std::string scratch(const std::string& name) { return clitest::scratch("test_dicom_" + name); }

/// The fetched sample, or "" (with a message) when it is not there.
std::string sample(const char* sub) {
    const char* dir = std::getenv("CMBG_DICOM_SAMPLES");
    const std::string path = dir ? std::string(dir) + "/" + sub + "/rtstruct.dcm" : "";
    std::string bytes;
    if (!dir || !cmbg::read_file(path, bytes).ok()) {
        MESSAGE("DICOM sample " << sub << " not found (CMBG_DICOM_SAMPLES="
                                << (dir ? dir : "unset") << "; run test/fetch_dicom_samples.sh): skipped");
        return "";
    }
    return path;
}

/// Reconstructs a stack; the self-intersection test only on small inputs
/// (it dominates the time on the 3329-point sample contour).
cmbg::Result<cmbg::Reconstruction> build(const cmbg::Stack& s) {
    cmbg::ReconstructOptions o;
    o.self_intersections = cmbg::vertex_count(s) < 1000;
    return cmbg::reconstruct(s, o);
}

}  // namespace

TEST_SUITE("dicom") {

TEST_CASE("dicom roi: axial slices in patient mm, file order kept, origins recorded, box volume") {
    const cmbg::RtStruct rt = parse({box()});
    const cmbg::Result<cmbg::RoiStack> rs = cmbg::roi_to_stack(rt, 0);
    REQUIRE_MESSAGE(rs.ok(), rs.error.to_string());
    const cmbg::Stack& s = rs.value.stack;
    REQUIRE(s.slices.size() == 3);
    CHECK(s.slices[0].z == -2.5);
    CHECK(s.slices[1].z == 0.0);
    CHECK(s.slices[2].z == 2.5);
    CHECK(rs.value.min_spacing == 2.5);
    CHECK(rs.value.z_min == -2.5);
    CHECK(rs.value.z_max == 2.5);
    CHECK(rs.value.warnings.empty());
    CHECK(s.file == "plan.dcm");
    CHECK(s.slices[0].contours[0].points[0] == cmbg::Point2{-8.75, -13.5});
    CHECK(rs.value.origins[0][0].contour_item == 1);  // z = -2.5 was item 1
    CHECK(rs.value.origins[1][0].contour_item == 0);
    CHECK(rs.value.origins[2][0].roi_number == 7);
    const cmbg::Result<cmbg::Reconstruction> r = build(s);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    CHECK(r.value.report.mesh.is_valid_solid());
    CHECK(r.value.report.mesh.volume == doctest::Approx(2000.0).epsilon(1e-9));
    for (const cmbg::Point3& p : r.value.mesh.vertices) {
        CHECK(p.x >= -8.75);
        CHECK(p.x <= 11.25);
        CHECK((p.z == -2.5 || p.z == 0.0 || p.z == 2.5));
    }
}

TEST_CASE("dicom roi: repeated points (closing copy, consecutive duplicates) are removed and reported per slice") {
    // Planning systems often close a contour by repeating its first point,
    // and export repeated consecutive points; each is a repair with the
    // slice (file order sorted by z), contour and vertex, and the volume is
    // the box's. The duplicate sits at a different place in each slice.
    dcmw::Roi r = box();
    r.contours[0].points.push_back(r.contours[0].points[0]);             // z = 0: closing copy
    r.contours[1].points.insert(r.contours[1].points.begin() + 2,
                                r.contours[1].points[1]);                 // z = -2.5: vertex 2 repeats 1
    r.contours[2].points.insert(r.contours[2].points.begin() + 1, r.contours[2].points[0]);
    r.contours[2].points.push_back(r.contours[2].points[0]);             // z = 2.5: both
    const cmbg::Result<cmbg::RoiStack> rs = cmbg::roi_to_stack(parse({r}), 0);
    REQUIRE_MESSAGE(rs.ok(), rs.error.to_string());
    const cmbg::Result<cmbg::Reconstruction> m = build(rs.value.stack);
    REQUIRE_MESSAGE(m.ok(), m.error.to_string());
    CHECK(m.value.report.mesh.is_valid_solid());
    CHECK(m.value.report.mesh.volume == doctest::Approx(2000.0).epsilon(1e-9));
    using Kind = cmbg::Repair::Kind;
    std::vector<std::pair<int, Kind>> seen;
    for (const cmbg::Repair& rep : m.value.report.input_repairs) {
        CHECK(rep.where.contour == 0);
        CHECK(rep.where.vertex >= 0);
        CHECK_FALSE(rep.message.empty());
        seen.push_back({rep.where.slice, rep.kind});
    }
    std::sort(seen.begin(), seen.end());
    const std::vector<std::pair<int, Kind>> want = {{0, Kind::DuplicateVertex},
                                                    {1, Kind::ClosingVertex},
                                                    {2, Kind::DuplicateVertex},
                                                    {2, Kind::ClosingVertex}};
    CHECK(seen == want);
    for (const cmbg::Slice& sl : rs.value.stack.slices) CHECK(sl.contours[0].points.size() >= 4);
}

TEST_CASE("dicom roi: a ring (hole in every slice) gives the ring's volume; nesting from cmbg") {
    dcmw::Roi r;
    r.number = 2;
    r.name = "ring";
    for (double z : {0.0, 3.0, 6.0}) {
        r.contours.push_back(dcmw::square(0, 0, 4, z));  // hole first: order means nothing
        r.contours.push_back(dcmw::square(0, 0, 10, z));
    }
    const cmbg::Result<cmbg::RoiStack> rs = cmbg::roi_to_stack(parse({r}), 0);
    REQUIRE(rs.ok());
    REQUIRE(rs.value.stack.slices.size() == 3);
    CHECK(rs.value.stack.slices[1].contours.size() == 2);
    const cmbg::Result<cmbg::Reconstruction> m = build(rs.value.stack);
    REQUIRE_MESSAGE(m.ok(), m.error.to_string());
    CHECK(m.value.report.mesh.is_valid_solid());
    CHECK(m.value.report.mesh.volume == doctest::Approx((400.0 - 64.0) * 6.0).epsilon(1e-9));
}

TEST_CASE("dicom roi: POINT, OPEN_* and defective contours are reported and skipped, never silently") {
    dcmw::Roi r = box();
    dcmw::Contour p;
    p.type = "POINT";
    p.points = {{0, 0, 0}};
    dcmw::Contour open = dcmw::square(0, 0, 1, 0);
    open.type = "OPEN_PLANAR";
    dcmw::Contour open3 = dcmw::square(0, 0, 1, 0);
    open3.type = "OPEN_NONPLANAR";
    dcmw::Contour bad = dcmw::square(0, 0, 1, 0);
    bad.declared = 9;
    dcmw::Contour two;
    two.points = {{0, 0, 0}, {1, 0, 0}};
    r.contours.insert(r.contours.end(), {p, open, open3, bad, two});
    const cmbg::Result<cmbg::RoiStack> rs = cmbg::roi_to_stack(parse({r}), 0);
    REQUIRE(rs.ok());
    CHECK(rs.value.closed == 5);
    CHECK(rs.value.point == 1);
    CHECK(rs.value.open == 2);
    CHECK(rs.value.defective == 2);
    REQUIRE(rs.value.warnings.size() == 5);
    CHECK(rs.value.warnings[0].find("contour item 3: POINT") != std::string::npos);
    CHECK(rs.value.warnings[1].find("OPEN_PLANAR") != std::string::npos);
    CHECK(rs.value.warnings[3].find("count mismatch") != std::string::npos);
    CHECK(rs.value.warnings[4].find("2 points") != std::string::npos);
    CHECK(rs.value.stack.slices.size() == 3);

    dcmw::Roi only;
    only.number = 3;
    only.contours = {p};
    const cmbg::Result<cmbg::RoiStack> none = cmbg::roi_to_stack(parse({only}), 0);
    CHECK(none.error.code == ErrorCode::Unsupported);
    CHECK(none.value.warnings.size() == 1);
    CHECK(cmbg::roi_to_stack(parse({only}), 1).error.code == ErrorCode::InvalidArgument);
}

TEST_CASE("dicom roi: a multi-z 'planar' contour is skipped with a warning; tiny z jitter is accepted") {
    dcmw::Roi r = box();
    dcmw::Contour wavy = dcmw::square(1.25, -3.5, 5, 0.0);
    wavy.points[2].z = 1.0;  // spans 0 .. 1 mm with 2.5 mm spacing: > 0.1 * 2.5
    dcmw::Contour jitter = dcmw::square(1.25, -3.5, 10, 5.0);
    jitter.points[1].z = 5.0 + 1e-4;  // within tolerance: slice z = 5 (the flat plane? none: own z)
    r.contours.push_back(wavy);
    r.contours.push_back(jitter);
    const cmbg::Result<cmbg::RoiStack> rs = cmbg::roi_to_stack(parse({r}), 0);
    REQUIRE(rs.ok());
    CHECK(rs.value.nonplanar == 1);
    REQUIRE(rs.value.warnings.size() == 1);
    CHECK(rs.value.warnings[0].find("contour item 3: not planar") != std::string::npos);
    CHECK(rs.value.warnings[0].find("from 0 to 1 mm") != std::string::npos);
    REQUIRE(rs.value.stack.slices.size() == 4);
    CHECK(rs.value.stack.slices[3].z == doctest::Approx(5.0).epsilon(1e-4));
    CHECK(rs.value.stack.slices[1].contours.size() == 1);
}

TEST_CASE("dicom roi: oblique parallel planes, non-parallel planes and mixed planes are clear errors") {
    const double tilt = 0.5;  // radians
    dcmw::Roi oblique;
    oblique.number = 4;
    oblique.name = "obl";
    for (double d : {0.0, 2.0, 4.0}) {
        dcmw::Contour c = dcmw::square(0, 0, 10, d);
        for (cmbg::Point3& p : c.points) p = rot_x(p, tilt);
        oblique.contours.push_back(c);
    }
    cmbg::Result<cmbg::RoiStack> rs = cmbg::roi_to_stack(parse({oblique}), 0);
    CHECK(rs.error.code == ErrorCode::Unsupported);
    CHECK(rs.error.message.find("oblique parallel planes") != std::string::npos);

    dcmw::Roi fan = oblique;
    for (cmbg::Point3& p : fan.contours[2].points) p = rot_x(p, 0.3);
    rs = cmbg::roi_to_stack(parse({fan}), 0);
    CHECK(rs.error.code == ErrorCode::InvalidArgument);
    CHECK(rs.error.message.find("not parallel") != std::string::npos);

    dcmw::Roi mixed = box();
    mixed.contours.push_back(oblique.contours[1]);
    rs = cmbg::roi_to_stack(parse({mixed}), 0);
    CHECK(rs.error.code == ErrorCode::InvalidArgument);
    CHECK(rs.error.message.find("mixed planes: ROI 7 'Bladder wall', contour item 3") != std::string::npos);
}

TEST_CASE("dicom roi: a validation error names the DICOM ROI and contour item") {
    dcmw::Roi r = box();
    r.contours[0].points = {{0, 0, 0}, {10, 10, 0}, {10, 0, 0}, {0, 10, 0}};  // a bow tie at z = 0
    const cmbg::RtStruct rt = parse({r});
    const cmbg::Result<cmbg::RoiStack> rs = cmbg::roi_to_stack(rt, 0);
    REQUIRE(rs.ok());
    const cmbg::Result<cmbg::Reconstruction> m = build(rs.value.stack);
    REQUIRE_FALSE(m.ok());
    CHECK(m.error.code == ErrorCode::SelfIntersection);
    const cmbg::Error e = cmbg::annotate(m.error, rt, rs.value);
    CHECK(e.to_string().find("plan.dcm") == 0);
    CHECK(e.message.find("[DICOM ROI 7 'Bladder wall', contour item 0 (byte ") != std::string::npos);
    CHECK(e.message.find("z = 0 mm]") != std::string::npos);
    CHECK(cmbg::annotate(cmbg::Error{}, rt, rs.value).ok());
}

TEST_CASE("dicom roi: file stems are sanitised and carry the number") {
    cmbg::DicomRoi r;
    r.number = 12;
    r.name = "PTV 70/2 ü";
    CHECK(cmbg::roi_file_stem(r) == "12_PTV_70_2___");
    r.name = "";
    CHECK(cmbg::roi_file_stem(r) == "12_roi");
}

TEST_CASE("dicom samples: octave-dicom's prostate plan, every closed ROI a valid solid") {
    const std::string path = sample("octave-dicom");
    if (path.empty()) return;
    const cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct_file(path);
    REQUIRE_MESSAGE(rt.ok(), rt.error.to_string());
    CHECK(cmbg::check(rt.value) == "");
    CHECK(rt.value.transfer_syntax == "1.2.840.10008.1.2.1");
    REQUIRE(rt.value.rois.size() == 4);
    const char* names[] = {"Rectum", "Prostate irm", "Urethra", "Prostate"};
    const long numbers[] = {2, 3, 1, 0};
    const std::size_t contours[] = {8, 10, 8, 8};
    for (int i = 0; i < 4; ++i) {
        const cmbg::DicomRoi& roi = rt.value.rois[static_cast<std::size_t>(i)];
        CAPTURE(roi.name);
        CHECK(roi.name == names[i]);
        CHECK(roi.number == numbers[i]);
        CHECK(roi.contours.size() == contours[i]);
        const cmbg::Result<cmbg::RoiStack> rs = cmbg::roi_to_stack(rt.value, i);
        REQUIRE_MESSAGE(rs.ok(), rs.error.to_string());
        CHECK(rs.value.warnings.empty());
        CHECK(rs.value.min_spacing == 5.0);
        CHECK(rs.value.stack.slices.size() == contours[i]);  // one contour per 5 mm slice
        const cmbg::Result<cmbg::Reconstruction> m = build(rs.value.stack);
        REQUIRE_MESSAGE(m.ok(), cmbg::annotate(m.error, rt.value, rs.value).to_string());
        CHECK(m.value.report.mesh.is_valid_solid());
    }
}

TEST_CASE("dicom samples: a multi-z contour injected into the octave sample is reported, not fatal") {
    const std::string path = sample("octave-dicom");
    if (path.empty()) return;
    std::string bytes;
    REQUIRE(cmbg::read_file(path, bytes).ok());
    const cmbg::Result<cmbg::RtStruct> before = cmbg::read_rtstruct(bytes, path);
    REQUIRE(before.ok());
    // Rectum, contour item 1 (16 points at z = -30): one point moved to z = -10.
    const std::size_t item = before.value.rois[0].contours[1].offset;
    const std::size_t at = bytes.find("\\-30", item);
    REQUIRE(at != std::string::npos);
    bytes.replace(at, 4, "\\-10");
    const cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(bytes, path);
    REQUIRE(rt.ok());
    const cmbg::Result<cmbg::RoiStack> rs = cmbg::roi_to_stack(rt.value, 0);
    REQUIRE(rs.ok());
    CHECK(rs.value.nonplanar == 1);
    REQUIRE(rs.value.warnings.size() == 1);
    CHECK(rs.value.warnings[0].find("ROI 2 'Rectum', contour item 1: not planar") != std::string::npos);
    CHECK(rs.value.stack.slices.size() == 7);
}

TEST_CASE("dicom samples: pydicom's rtstruct.dcm (a raw implicit-VR data set)") {
    const std::string path = sample("pydicom");
    if (path.empty()) return;
    const cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct_file(path);
    REQUIRE_MESSAGE(rt.ok(), rt.error.to_string());
    REQUIRE(rt.value.rois.size() == 3);
    CHECK(rt.value.rois[0].name == "patient");
    CHECK(rt.value.rois[1].name == "Isocenter 1");
    CHECK(rt.value.rois[2].name == "Isocenter 2");
    const cmbg::Result<cmbg::RoiStack> patient = cmbg::roi_to_stack(rt.value, 0);
    REQUIRE(patient.ok());
    CHECK(patient.value.stack.slices.size() == 3);
    CHECK(patient.value.z_min == -200.0);
    CHECK(patient.value.z_max == -180.0);
    const cmbg::Result<cmbg::Reconstruction> m = build(patient.value.stack);
    REQUIRE_MESSAGE(m.ok(), m.error.to_string());
    CHECK(m.value.report.mesh.is_valid_solid());
    for (int i : {1, 2}) {
        const cmbg::Result<cmbg::RoiStack> iso = cmbg::roi_to_stack(rt.value, i);
        CHECK(iso.error.code == ErrorCode::Unsupported);
        REQUIRE(iso.value.warnings.size() == 1);
        CHECK(iso.value.warnings[0].find("POINT") != std::string::npos);
    }
}

TEST_CASE("dicom cli: rois, reconstruct --roi, --all-rois with one failing ROI, DICM detection") {
    if (!std::getenv("CMBG_CLI")) {
        MESSAGE("CMBG_CLI is not set (run through make test): CLI tests skipped");
        return;
    }
    dcmw::Roi bow = box();
    bow.number = 9;
    bow.name = "bow tie";
    bow.contours[0].points = {{0, 0, 0}, {10, 10, 0}, {10, 0, 0}, {0, 10, 0}};
    dcmw::Roi iso;
    iso.number = 3;
    iso.name = "Iso";
    dcmw::Contour p;
    p.type = "POINT";
    p.points = {{0, 0, 0}};
    iso.contours = {p};
    const std::string plan = scratch("plan.bin");  // no .dcm: found by the DICM magic
    REQUIRE(cmbg::write_file(plan, dcmw::rtstruct_file({box(), bow, iso})).ok());

    Run r = cli("rois " + plan);
    CHECK(r.code == 0);
    CHECK(r.out.find("3 ROIs") != std::string::npos);
    CHECK(r.out.find("ROI 7 'Bladder wall': 3 contours (3 CLOSED_PLANAR); 3 slices, z -2.5 .. 2.5 mm, spacing 2.5 mm") !=
          std::string::npos);
    CHECK(r.out.find("ROI 3 'Iso': 1 contours (1 POINT); not reconstructible") != std::string::npos);
    CHECK(r.out.find("warning: ROI 3 'Iso', contour item 0: POINT") != std::string::npos);

    const std::string stl = scratch("bladder.obj");  // STL's float32 makes resampled edge points degenerate
    r = cli("reconstruct " + plan + " --roi 'Bladder wall' -o " + stl);
    CHECK(r.code == 0);
    CHECK(cli("check " + stl).code == 0);
    r = cli("reconstruct " + plan + " --roi 9 -o " + stl);
    CHECK(r.code == 1);
    CHECK(r.out.find("[DICOM ROI 9 'bow tie', contour item 0") != std::string::npos);
    r = cli("reconstruct " + plan + " --roi 99 -o " + stl);
    CHECK(r.code == 1);
    CHECK(r.out.find("no ROI named or numbered '99'") != std::string::npos);
    r = cli("reconstruct " + plan + " -o " + stl);
    CHECK(r.code == 1);
    CHECK(r.out.find("needs --roi") != std::string::npos);

    const std::string dir = scratch("all");
    std::remove((dir + "/7_Bladder_wall.off").c_str());
    r = cli("reconstruct " + plan + " --all-rois --format off -o " + dir);
    CHECK(r.code == 1);  // ROI 9 fails
    CHECK(r.out.find("ROI 7 'Bladder wall': 3 slices") != std::string::npos);
    CHECK(r.out.find("ROI 9 'bow tie': FAILED") != std::string::npos);
    CHECK(r.out.find("ROI 3 'Iso': skipped") != std::string::npos);
    CHECK(r.out.find("1 meshes written, 1 ROIs failed") != std::string::npos);
    CHECK(cli("check " + dir + "/7_Bladder_wall.off").code == 0);
    CHECK(cli("reconstruct " + plan + " --all-rois --format xyz -o " + dir).code == 2);

    std::string cnt = "s 1\nv 3 z 0\n{\n0 0\n1 0\n0 1\n}\n";
    REQUIRE(cmbg::write_file(scratch("x.cnt"), cnt).ok());
    CHECK(cli("reconstruct " + scratch("x.cnt") + " --roi 1 -o " + stl).code == 2);
    CHECK(cli("rois " + scratch("x.cnt")).code == 1);
}

}  // TEST_SUITE
