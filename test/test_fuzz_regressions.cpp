// test_fuzz_regressions.cpp — every finding of the libFuzzer targets (fuzz/,
// `make fuzz`) as a named test, with the minimized input inline. Binary
// inputs are decoded exactly as the fuzz target decodes them (fuzz_util.hpp).
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "../fuzz/fuzz_util.hpp"
#include "cmbg/forest.hpp"
#include "cmbg/io.hpp"
#include "cmbg/reconstruct.hpp"
#include "cmbg/repair.hpp"

TEST_SUITE("fuzz") {

// fuzz_reconstruct: a triangle on slice 0 and a pentagon on slice 1 that no
// mapping group joins. Each region got a cap from below and one from above,
// the coincident opposite caps cancelled, and reconstruct() returned an empty
// mesh (not a valid solid) with no error. Fixed in src/reconstruct.cpp: an
// empty result is the error value Unsupported.
TEST_CASE("fuzz reconstruct: unmapped contours on two slices are an error, not an empty mesh") {
    const std::vector<std::uint8_t> bytes = {0x00, 0x01, 0x00, 0x01, 0x22, 0x2a, 0x00, 0x00, 0x00,
                                             0x32, 0xaa, 0xa2, 0x00, 0x01, 0x33, 0x3b, 0xbb, 0x33};
    fuzz::ByteReader in(bytes.data(), bytes.size());
    (void)in.next();  // the target's flags byte (0: contour-map-BG)
    cmbg::Stack stack = fuzz::decode_stack(in);
    REQUIRE(stack.slices.size() == 2);
    cmbg::ReconstructOptions options;
    options.threads = 1;
    const cmbg::Result<cmbg::Reconstruction> r = cmbg::reconstruct(stack, options);
    if (r.ok()) {
        CHECK_MESSAGE(r.value.report.mesh.is_valid_solid(), "accepted input gave an invalid mesh");
    } else {
        CHECK(r.error.code == cmbg::ErrorCode::Unsupported);
        CHECK(r.error.to_string().find("no solid") != std::string::npos);
    }
}

// fuzz_reconstruct (CI pass, merged tree), touching repair on: after the
// repair, slice 0's region (a polygon with a hole) and slice 1's region are
// related to nothing, so each is capped from below and from above. The caps
// from the two sides were triangulated differently (slab 0 caps {0, 1}
// together, slab 1 caps them one by one), did not cancel pairwise, and left
// a closed flat double sheet of volume 0 with self-intersecting pairs: not a
// valid solid, and no error. Fixed in src/reconstruct.cpp: closed parts whose
// every triangle lies in one slice plane are removed (flat_triangles), so the
// stack is the error value "defines no solid".
TEST_CASE("fuzz reconstruct: caps of both sides on different triangulations leave no flat sheet") {
    const std::vector<std::uint8_t> bytes = {0x02, 0x01, 0x01, 0xff, 0xff, 0xff, 0xff, 0xff,
                                             0xff, 0xff, 0xff, 0x22, 0x21, 0x01, 0x01, 0x60,
                                             0x01, 0x11, 0xff, 0x00, 0x63, 0xff, 0x22, 0x21};
    fuzz::ByteReader in(bytes.data(), bytes.size());
    const std::uint8_t flags = in.next();
    cmbg::Stack stack = fuzz::decode_stack(in);
    REQUIRE(stack.slices.size() == 2);
    cmbg::ReconstructOptions options;
    options.threads = 1;
    options.repair_touching = (flags & 2) != 0;
    const cmbg::Result<cmbg::Reconstruction> r = cmbg::reconstruct(stack, options);
    if (r.ok()) {
        CHECK_MESSAGE(r.value.report.mesh.is_valid_solid(), "accepted input gave an invalid mesh");
    } else {
        CHECK(r.error.code == cmbg::ErrorCode::Unsupported);
        CHECK(r.error.to_string().find("no solid") != std::string::npos);
    }
}

// The same cause in its simplest form: one slice only.
TEST_CASE("fuzz reconstruct: a single slice is an error value") {
    const cmbg::Result<cmbg::Stack> s = cmbg::read_cnt("s 1\nv 3 z 0\n{\n0 0\n1 0\n0 1\n}\n");
    REQUIRE(s.ok());
    const cmbg::Result<cmbg::Reconstruction> r = cmbg::reconstruct(s.value);
    CHECK(!r.ok());
    CHECK(r.error.code == cmbg::ErrorCode::Unsupported);
}

// fuzz_validate (a harness finding, kept as a test of the contract it
// exposed): normalize_and_validate removes the repeated closing vertex but
// does not orient; normalize_orientation does, once, and the forest stays valid.
TEST_CASE("fuzz validate: a clockwise triangle with its closing vertex repeated") {
    cmbg::Result<cmbg::Stack> s = cmbg::read_cnt("s 1\nv 4 z 0 # bowTie\n{\n0 1\n1 1\n1 0\n0 1\n}\n");
    REQUIRE(s.ok());
    const cmbg::ValidationReport v = cmbg::normalize_and_validate(s.value);
    REQUIRE(v.error.ok());
    cmbg::Slice& slice = s.value.slices[0];
    CHECK(slice.contours[0].points.size() == 3);
    const cmbg::Forest forest = cmbg::build_forest(slice);
    CHECK(cmbg::check_forest(slice, forest) == "");
    std::vector<cmbg::Repair> repairs;
    CHECK(cmbg::normalize_orientation(slice, forest, 0, repairs) == 1);
    CHECK(repairs.size() == 1);
    CHECK(cmbg::normalize_orientation(slice, forest, 0, repairs) == 0);
    CHECK(cmbg::ring_orientation(slice.contours[0].points) == cmbg::Sign::Positive);
    CHECK(cmbg::check_forest(slice, forest) == "");
}

// fuzz_repair: one contour (7,0) (0,0) (5,7) (0,0) (0,0) — after removing the
// repeated vertex, every edge occurs twice (a spike out and back), so every
// piece cancels and a point is left with no edge. Sorting its empty
// adjacency did pointer arithmetic on a null pointer (UBSan). Fixed in
// src/repair_graph.cpp (index loop). The even-odd region is empty: the
// repair removes the contour and reports it.
TEST_CASE("fuzz repair: a contour that is all spike cancels to an empty slice") {
    const std::vector<std::uint8_t> bytes = {0x00, 0x32, 0x07, 0x00, 0x75, 0x00, 0x00, 0x00, 0x01, 0x0a};
    fuzz::ByteReader in(bytes.data(), bytes.size());
    cmbg::Slice slice = fuzz::decode_slice(in, 0.0, 4);
    REQUIRE(slice.contours.size() == 1);
    std::vector<cmbg::Repair> repairs;
    REQUIRE(cmbg::repair_touching_slice(slice, 0, repairs));
    CHECK(slice.contours.empty());
    CHECK(cmbg::validate_slice(slice, 0).ok());
    CHECK_FALSE(repairs.empty());
}

//@@NEXT@@
}  // TEST_SUITE("fuzz")
