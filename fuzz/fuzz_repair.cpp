// fuzz_repair.cpp — libFuzzer target: the touching-contour repair
// (repair.hpp) on one slice of up to kMaxContours grid rings decoded from the
// bytes (fuzz_util.hpp; a 16 x 16 grid, so vertices shared with other rings,
// vertices on edges and coincident edges are frequent). If the repair
// rewrites the slice, the result must pass validation (after the duplicate
// removal of normalize_and_validate) and check_forest,
// every repair must name a contour and vertex of the input, and a second
// repair must find nothing to do. If it declines, the slice is unchanged.
#include <cstddef>
#include <cstdint>

#include "cmbg/forest.hpp"
#include "cmbg/repair.hpp"
#include "fuzz_util.hpp"

namespace {
/// More rings than the other targets: touching needs company.
constexpr unsigned kRepairMaxContours = 4;

bool same(const cmbg::Slice& a, const cmbg::Slice& b) {
    if (a.contours.size() != b.contours.size()) return false;
    for (std::size_t c = 0; c < a.contours.size(); ++c)
        if (a.contours[c].points != b.contours[c].points) return false;
    return true;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::ByteReader in(data, size);
    const cmbg::Slice input = fuzz::decode_slice(in, 0.0, kRepairMaxContours);
    cmbg::Slice slice = input;
    std::vector<cmbg::Repair> repairs;
    if (!cmbg::repair_touching_slice(slice, 0, repairs)) {
        if (!same(slice, input) || !repairs.empty()) fuzz::fail();
        return 0;
    }
    if (repairs.empty()) fuzz::fail();
    for (const cmbg::Repair& r : repairs) {
        if (r.where.slice != 0 || r.where.contour < 0 ||
            static_cast<std::size_t>(r.where.contour) >= input.contours.size())
            fuzz::fail();
        const cmbg::Ring& ring = input.contours[static_cast<std::size_t>(r.where.contour)].points;
        if (r.where.vertex < 0 || static_cast<std::size_t>(r.where.vertex) >= ring.size()) fuzz::fail();
        if (r.message.empty()) fuzz::fail();
    }
    // Untouched contours keep their repeated vertices; normalisation (which
    // runs next in the pipeline) removes those, then the slice must be valid.
    cmbg::Stack stack;
    stack.slices.push_back(slice);
    if (!cmbg::normalize_and_validate(stack).error.ok()) fuzz::fail();
    slice = stack.slices[0];
    const cmbg::Forest forest = cmbg::build_forest(slice);
    if (!cmbg::check_forest(slice, forest).empty()) fuzz::fail();
    std::vector<cmbg::Repair> again;
    if (cmbg::repair_touching_slice(slice, 0, again) || !again.empty()) fuzz::fail();
    return 0;
}
