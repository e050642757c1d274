// fuzz_read_dicom.cpp — libFuzzer target: the DICOM RT-STRUCT reader and the
// ROI conversion (dicom.hpp) on arbitrary bytes. Reading must return a model
// or an error value, never crash, read past the input or allocate from a
// declared length; an accepted model must pass check(); every ROI must
// convert to a stack (or an error) whose slices are strictly increasing and
// whose origins match its contours.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "cmbg/dicom.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const cmbg::Result<cmbg::RtStruct> rt = cmbg::read_rtstruct(bytes, "fuzz.dcm");
    if (!rt.ok()) {
        if (rt.error.message.find("byte ") != 0) fuzz::fail();  // every structural error names its offset
        return 0;
    }
    if (!cmbg::check(rt.value).empty()) fuzz::fail();
    for (std::size_t r = 0; r < rt.value.rois.size(); ++r) {
        const cmbg::Result<cmbg::RoiStack> rs = cmbg::roi_to_stack(rt.value, static_cast<int>(r));
        if (!rs.ok()) {
            if (rs.error.to_string().empty()) fuzz::fail();
            continue;
        }
        const cmbg::Stack& s = rs.value.stack;
        if (s.slices.empty() || rs.value.origins.size() != s.slices.size()) fuzz::fail();
        for (std::size_t i = 0; i < s.slices.size(); ++i) {
            if (i > 0 && !(s.slices[i].z > s.slices[i - 1].z)) fuzz::fail();
            if (rs.value.origins[i].size() != s.slices[i].contours.size()) fuzz::fail();
            cmbg::Location where;
            where.slice = static_cast<int>(i);
            where.contour = 0;
            if (cmbg::describe_origin(rt.value, rs.value, where).empty()) fuzz::fail();
        }
    }
    return 0;
}
