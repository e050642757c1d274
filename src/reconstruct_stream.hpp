// reconstruct_stream.hpp — the stream of reconstruct() (reconstruct_stream.cpp;
// not installed): slices prepared, slabs built, planes settled on the threads.
#pragma once

#include <vector>

#include "reconstruct_internal.hpp"

namespace cmbg::detail {

/// What the stream leaves for the assembly.
struct StreamOutput {
    Error error;  ///< the first slice error (with the stack's file), else the first slab error
    std::vector<std::vector<std::array<std::uint32_t, 3>>> slab_tris;  ///< per slab k = 0 .. n
    std::vector<std::vector<Point2>> points;  ///< per slice: its subdivided points
    double prepare_share = 0.0;  ///< fraction of the summed task time spent preparing slices
};

/// Prepares every slice of the normalized, validated stack and builds and
/// settles every slab on `threads` threads (report.slabs sized and filled,
/// slice repairs and conforming stats appended in slice order); the same
/// output for any thread count. The stack's contours are freed as slices
/// are dropped.
[[nodiscard]] StreamOutput run_stream(Stack& stack, const ReconstructOptions& options,
                                      ReconstructReport& report, unsigned threads);

}  // namespace cmbg::detail
