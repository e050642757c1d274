// fuzz_reconstruct.cpp — libFuzzer target: the whole pipeline
// (reconstruct.hpp) on small stacks decoded from the bytes on a 16 x 16 grid
// (fuzz_util.hpp). reconstruct() must either return an error value or a mesh
// whose B-Rep report is a valid solid. Flag bit 1 turns on the touching
// repair (ReconstructOptions::repair_touching): the grid makes touching
// contours common. At exit the target prints how many stacks were accepted
// and how many of those gave a valid solid (must be all: a non-solid traps).
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "cmbg/reconstruct.hpp"
#include "fuzz_util.hpp"

namespace {
/// Accepted stacks and valid solids, printed at exit (fuzz code, not library).
struct Tally {
    unsigned long long runs = 0, accepted = 0, valid = 0, repaired = 0;
    ~Tally() {
        std::fprintf(stderr, "fuzz_reconstruct: %llu runs, %llu accepted, %llu valid solids (%.1f%%), %llu with touching repaired\n",
                     runs, accepted, valid, accepted ? 100.0 * static_cast<double>(valid) / static_cast<double>(accepted) : 100.0,
                     repaired);
    }
};
Tally tally;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::ByteReader in(data, size);
    const std::uint8_t flags = in.next();
    cmbg::Stack stack = fuzz::decode_stack(in);
    cmbg::ReconstructOptions options;
    options.threads = 1;
    options.method = (flags & 1) != 0 ? cmbg::Method::DirectBG : cmbg::Method::ContourMapBG;
    options.repair_touching = (flags & 2) != 0;
    ++tally.runs;
    const cmbg::Result<cmbg::Reconstruction> r = cmbg::reconstruct(std::move(stack), options);
    if (!r.ok()) {
        if (r.error.to_string().empty()) fuzz::fail();
        return 0;
    }
    ++tally.accepted;
    for (const cmbg::Repair& rep : r.value.report.input_repairs)
        if (rep.kind == cmbg::Repair::Kind::TouchRewritten) {
            ++tally.repaired;
            break;
        }
    if (!r.value.report.mesh.is_valid_solid()) fuzz::fail();
    ++tally.valid;
    return 0;
}
