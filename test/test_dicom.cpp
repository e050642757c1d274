// Tests of the DICOM reader (dicom.hpp, byte level and RT-STRUCT model) on
// synthetic files of known content made by test_dicom_writer.hpp.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cmbg/dicom.hpp"
#include "test_dicom_writer.hpp"

namespace {

using cmbg::ErrorCode;

/// Two ROIs: a box of three squares and a ring slice, plus a POINT ROI.
std::vector<dcmw::Roi> sample_rois() {
    dcmw::Roi a;
    a.number = 7;
    a.name = "Bladder wall";
    a.contours = {dcmw::square(1.25, -3.5, 10.0, -2.5), dcmw::square(1.25, -3.5, 10.0, 0.0),
                  dcmw::square(1.25, -3.5, 4.0, 0.0), dcmw::square(1.25, -3.5, 10.0, 2.5)};
    a.contours[0].points[1].x = 0.1 + 0.2;  // not a short decimal: exercises exact round trip
    dcmw::Roi b;
    b.number = 12;
    b.name = "Iso";
    dcmw::Contour p;
    p.type = "POINT";
    p.points = {{0.0, -0.0, 1e-7}};
    b.contours = {p};
    return {a, b};
}

/// The reader's model equals what the writer was given.
void check_same(const cmbg::RtStruct& rt, const std::vector<dcmw::Roi>& rois) {
    CHECK(cmbg::check(rt) == "");
    REQUIRE(rt.rois.size() == rois.size());
    for (std::size_t r = 0; r < rois.size(); ++r) {
        CHECK(rt.rois[r].number == rois[r].number);
        CHECK(rt.rois[r].name == rois[r].name);
        REQUIRE(rt.rois[r].contours.size() == rois[r].contours.size());
        for (std::size_t c = 0; c < rois[r].contours.size(); ++c) {
            const cmbg::DicomContour& k = rt.rois[r].contours[c];
            CHECK(k.problem.ok());
            CHECK(k.item == static_cast<int>(c));
            CHECK(k.geometry_name == rois[r].contours[c].type);
            REQUIRE(k.points.size() == rois[r].contours[c].points.size());
            for (std::size_t v = 0; v < k.points.size(); ++v) CHECK(k.points[v] == rois[r].contours[c].points[v]);
        }
    }
}

std::string tiny_file(bool explicit_vr, bool undefined) {
    dcmw::Roi r;
    r.number = 3;
    r.name = "A";
    r.contours = {dcmw::square(0, 0, 1, 0)};
    dcmw::Style st;
    st.explicit_vr = explicit_vr;
    st.undefined = undefined;
    return dcmw::rtstruct_file({r}, st);
}

}  // namespace

TEST_SUITE("dicom") {

TEST_CASE("dicom: explicit and implicit VR, defined and undefined lengths read back exactly") {
    for (bool ex : {true, false})
        for (bool undef : {false, true})
            for (bool deco : {true, false}) {
                CAPTURE(ex);
                CAPTURE(undef);
                CAPTURE(deco);
                dcmw::Style st{ex, undef, deco};
                const std::string file = dcmw::rtstruct_file(sample_rois(), st);
                CHECK(cmbg::is_dicom_part10(file));
                const cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(file, "t.dcm");
                REQUIRE_MESSAGE(rt.ok(), rt.error.to_string());
                CHECK(rt.value.transfer_syntax == (ex ? dcmw::kExplicitLE : dcmw::kImplicitLE));
                check_same(rt.value, sample_rois());
                CHECK(rt.value.rois[0].contours[0].geometry == cmbg::ContourGeometry::ClosedPlanar);
                CHECK(rt.value.rois[1].contours[0].geometry == cmbg::ContourGeometry::Point);
            }
}

TEST_CASE("dicom: a raw data set without preamble (pydicom's test file style) is read") {
    for (bool ex : {true, false}) {
        CAPTURE(ex);
        dcmw::Style st;
        st.explicit_vr = ex;
        const std::string body = dcmw::rtstruct_data_set(sample_rois(), st);
        CHECK_FALSE(cmbg::is_dicom_part10(body));
        const cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(body);
        REQUIRE_MESSAGE(rt.ok(), rt.error.to_string());
        CHECK(rt.value.transfer_syntax.empty());
        check_same(rt.value, sample_rois());
    }
}

TEST_CASE("dicom: no DICM and no data set at byte 0 is rejected") {
    std::string junk = std::string(128, 'X') + "DICX" + tiny_file(true, false).substr(132);
    cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(junk, "j.dcm");
    CHECK(rt.error.code == ErrorCode::Syntax);
    CHECK(rt.error.to_string().find("DICM") != std::string::npos);
    CHECK(rt.error.to_string().find("j.dcm") != std::string::npos);
    CHECK(cmbg::read_rtstruct("").error.code == ErrorCode::Syntax);
}

TEST_CASE("dicom: big-endian, deflated and compressed transfer syntaxes are a clear error") {
    const std::string body = dcmw::rtstruct_data_set(sample_rois(), {});
    for (const char* ts : {"1.2.840.10008.1.2.2", "1.2.840.10008.1.2.1.99", "1.2.840.10008.1.2.4.50"}) {
        CAPTURE(ts);
        const cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(dcmw::part10(body, ts));
        CHECK(rt.error.code == ErrorCode::Unsupported);
        CHECK(rt.error.message.find(ts) != std::string::npos);
    }
}

TEST_CASE("dicom: truncated at every byte offset is an error, or a clean cut between top-level elements") {
    for (bool ex : {true, false})
        for (bool undef : {false, true}) {
            CAPTURE(ex);
            CAPTURE(undef);
            std::vector<std::size_t> cuts;
            const std::string file = dcmw::rtstruct_file(sample_rois(), {ex, undef, true}, &cuts);
            std::size_t clean = 0;
            for (std::size_t n = 0; n < file.size(); ++n) {
                const cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(file.substr(0, n), "cut.dcm");
                const bool boundary = std::find(cuts.begin(), cuts.end(), n) != cuts.end();
                if (rt.ok()) {
                    CAPTURE(n);
                    CHECK(boundary);
                    CHECK(cmbg::check(rt.value) == "");
                    ++clean;
                } else {
                    CHECK(rt.error.message.find("byte ") == 0);
                }
            }
            CHECK(clean <= cuts.size());
        }
}

TEST_CASE("dicom: lengths past the end, huge lengths, odd lengths name byte and tag") {
    dcmw::Writer w(true);
    w.element(0x00080060u, "CS", "RTSTRUCT");
    w.header(0x30060026u, "LO", 0x40);  // 64 declared, 4 present
    w.out += "ABCD";
    cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(dcmw::part10(w.out, dcmw::kExplicitLE), "p.dcm");
    CHECK(rt.error.code == ErrorCode::Truncated);
    CHECK(rt.error.message.find("(3006,0026)") != std::string::npos);
    CHECK(rt.error.message.find("byte 2") == 0);

    for (bool ex : {true, false}) {
        dcmw::Writer h(ex);
        h.header(0x30060050u, "UN", 0xFFFFFFF0u);
        h.out += "1\\2\\3\\";
        rt = cmbg::read_rtstruct(dcmw::part10(h.out, ex ? dcmw::kExplicitLE : dcmw::kImplicitLE));
        CHECK(rt.error.code == ErrorCode::LimitExceeded);
        CHECK(rt.error.message.find("4294967280") != std::string::npos);
    }

    dcmw::Writer o(true);
    o.header(0x30060026u, "LO", 3);
    o.out += "ABC";
    rt = cmbg::read_rtstruct(dcmw::part10(o.out, dcmw::kExplicitLE));
    CHECK(rt.error.code == ErrorCode::Syntax);
    CHECK(rt.error.message.find("odd length") != std::string::npos);

    // An item longer than its sequence.
    dcmw::Writer s(true);
    s.header(0x30060020u, "SQ", 8);
    dcmw::put32(s.out, 0xE000FFFEu);
    dcmw::put32(s.out, 16);
    s.out += std::string(16, '\0');
    rt = cmbg::read_rtstruct(dcmw::part10(s.out, dcmw::kExplicitLE));
    CHECK(rt.error.code == ErrorCode::Truncated);
    CHECK(rt.error.message.find("enclosing item") != std::string::npos);
}

TEST_CASE("dicom: nesting up to kDicomMaxDepth is read, one deeper is LimitExceeded") {
    for (bool undef : {true, false})
        for (int depth : {cmbg::kDicomMaxDepth, cmbg::kDicomMaxDepth + 1}) {
            CAPTURE(undef);
            CAPTURE(depth);
            dcmw::Writer w(true);
            for (int d = 0; d < depth; ++d) {
                w.begin_sequence(0x00081115u, undef);
                w.begin_item(undef);
            }
            w.element(0x00081150u, "UI", "1.2", '\0');
            while (w.depth() > 0) w.end();
            const cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(dcmw::part10(w.out, dcmw::kExplicitLE));
            if (depth <= cmbg::kDicomMaxDepth) {
                CHECK_MESSAGE(rt.ok(), rt.error.to_string());
            } else {
                CHECK(rt.error.code == ErrorCode::LimitExceeded);
            }
        }
    // Implicit VR: unknown tags of undefined length are sequences, also bounded.
    dcmw::Writer w(false);
    for (int d = 0; d <= cmbg::kDicomMaxDepth; ++d) {
        w.begin_sequence(0x00091001u, true);
        w.begin_item(true);
    }
    while (w.depth() > 0) w.end();
    CHECK(cmbg::read_rtstruct(dcmw::part10(w.out, dcmw::kImplicitLE)).error.code == ErrorCode::LimitExceeded);
}

TEST_CASE("dicom: misplaced delimiters and non-items in a sequence are syntax errors") {
    dcmw::Writer a(true);
    dcmw::put32(a.out, 0xE00DFFFEu);  // item delimiter at top level
    dcmw::put32(a.out, 0);
    CHECK(cmbg::read_rtstruct(dcmw::part10(a.out, dcmw::kExplicitLE)).error.code == ErrorCode::Syntax);
    dcmw::Writer b(true);
    b.begin_sequence(0x30060020u, true);
    b.element(0x30060022u, "IS", "1");  // an element where an item must be
    CHECK(cmbg::read_rtstruct(dcmw::part10(b.out, dcmw::kExplicitLE)).error.message.find("expected an item") !=
          std::string::npos);
    dcmw::Writer c(true);
    c.begin_sequence(0x30060020u, false);
    dcmw::put32(c.out, 0xE0DDFFFEu);  // sequence delimiter in a defined-length sequence
    dcmw::put32(c.out, 0);
    c.end();
    CHECK(cmbg::read_rtstruct(dcmw::part10(c.out, dcmw::kExplicitLE)).error.code == ErrorCode::Syntax);
    dcmw::Writer d(true);
    d.header(0x7FE00010u, "OB", 0xFFFFFFFFu);  // encapsulated pixel data
    CHECK(cmbg::read_rtstruct(dcmw::part10(d.out, dcmw::kExplicitLE)).error.code == ErrorCode::Unsupported);
}

TEST_CASE("dicom: contour values: count mismatch, bad numbers, missing count, trailing separator") {
    dcmw::Roi r;
    r.number = 5;
    r.name = "R";
    r.contours = {dcmw::square(0, 0, 1, 0), dcmw::square(0, 0, 1, 1), dcmw::square(0, 0, 1, 2),
                  dcmw::square(0, 0, 1, 3), dcmw::square(0, 0, 1, 4), dcmw::square(0, 0, 1, 5)};
    r.contours[0].declared = 5;
    r.contours[1].data = "1\\2\\x\\4\\5\\6\\7\\8\\9";
    r.contours[2].declared = -1;
    r.contours[3].data = " +1.5 \\ 2e0\\3\\4\\5\\6\\7\\8\\9\\";
    r.contours[4].data = "1\\2\\3\\4";
    r.contours[5].data = "1\\2\\nan\\4\\5\\6\\7\\8\\9";
    const cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(dcmw::rtstruct_file({r}), "v.dcm");
    REQUIRE(rt.ok());
    CHECK(cmbg::check(rt.value) == "");
    const std::vector<cmbg::DicomContour>& c = rt.value.rois[0].contours;
    CHECK(c[0].problem.code == ErrorCode::CountMismatch);
    CHECK(c[0].problem.message.find("is 5 but Contour Data holds 4") != std::string::npos);
    CHECK(c[0].problem.message.find("(3006,0046)") != std::string::npos);
    CHECK(c[1].problem.code == ErrorCode::Syntax);
    CHECK(c[1].problem.message.find("value 2 'x'") != std::string::npos);
    CHECK(c[1].problem.message.find("contour item 1") != std::string::npos);
    CHECK(c[2].problem.ok());
    CHECK(c[2].declared_points == -1);
    CHECK(c[2].points.size() == 4);
    CHECK(c[3].problem.code == ErrorCode::Syntax);  // trailing '\'
    CHECK(c[4].problem.code == ErrorCode::CountMismatch);  // 4 values
    CHECK(c[5].problem.code == ErrorCode::Syntax);  // nan is not a finite DS
}

TEST_CASE("dicom: a DS with spaces and '+' parses; ROI numbers and names are matched") {
    dcmw::Roi r;
    r.number = 42;
    r.name = "PTV 1";
    dcmw::Contour c;
    c.data = " +1.5 \\ 2e0\\-3\\4\\5\\6\\7\\8\\9 ";
    c.declared = 3;
    r.contours = {c};
    const cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(dcmw::rtstruct_file({r}));
    REQUIRE(rt.ok());
    const cmbg::DicomContour& k = rt.value.rois[0].contours[0];
    REQUIRE(k.problem.ok());
    REQUIRE(k.points.size() == 3);
    CHECK(k.points[0] == cmbg::Point3{1.5, 2.0, -3.0});
    CHECK(k.points[2] == cmbg::Point3{7.0, 8.0, 9.0});
    CHECK(cmbg::find_roi(rt.value, "42") == 0);
    CHECK(cmbg::find_roi(rt.value, "PTV 1") == 0);
    CHECK(cmbg::find_roi(rt.value, "41") == -1);
    CHECK(cmbg::find_roi(rt.value, "") == -1);
}

TEST_CASE("dicom: duplicate ROI numbers are an error; contours of undeclared ROIs a warning") {
    dcmw::Roi a;
    a.number = 1;
    a.contours = {dcmw::square(0, 0, 1, 0)};
    cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(dcmw::rtstruct_file({a, a}));
    CHECK(rt.error.code == ErrorCode::Syntax);
    CHECK(rt.error.message.find("declared twice") != std::string::npos);

    // A ROI Contour item referencing ROI 9 with no Structure Set entry.
    std::string body = dcmw::rtstruct_data_set({a}, {});
    const std::string ref = std::string("\x06\x30\x84\x00IS\x02\x00", 8) + "1 ";
    const std::size_t at = body.rfind(ref);
    REQUIRE(at != std::string::npos);
    body[at + 8] = '9';
    rt = cmbg::read_rtstruct(dcmw::part10(body, dcmw::kExplicitLE));
    REQUIRE(rt.ok());
    REQUIRE(rt.value.warnings.size() == 1);
    CHECK(rt.value.warnings[0].find("ROI Number 9") != std::string::npos);
    CHECK(rt.value.rois[0].contours.empty());
}

}  // TEST_SUITE

TEST_SUITE("dicom") {

TEST_CASE("dicom: the fuzz seeds (fixtures/fuzz/read_dicom) read to their known content") {
    dcmw::Roi box;
    box.number = 1;
    box.name = "box";
    box.contours = {dcmw::square(0, 0, 2, 0), dcmw::square(0, 0, 2, 2.5), dcmw::square(0, 0, 1, 2.5)};
    dcmw::Contour p;
    p.type = "POINT";
    p.points = {{0, 0, 0}};
    dcmw::Roi pt;
    pt.number = 2;
    pt.name = "pt";
    pt.contours = {p};
    for (const char* name : {"explicit_defined", "explicit_undefined", "implicit_defined", "implicit_undefined",
                             "raw_implicit"}) {
        CAPTURE(name);
        const cmbg::Result<cmbg::RtStruct> rt =
            cmbg::read_rtstruct_file(std::string("fixtures/fuzz/read_dicom/") + name + ".dcm");
        REQUIRE_MESSAGE(rt.ok(), rt.error.to_string());
        if (std::string(name) == "raw_implicit")
            check_same(rt.value, {box});
        else
            check_same(rt.value, {box, pt});
    }
}

}  // TEST_SUITE
