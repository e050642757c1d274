// validate_internal.hpp — internal: normalize_and_validate (contour.hpp) on
// several threads, for the pipeline (not installed).
#pragma once

#include "cmbg/contour.hpp"

namespace cmbg::detail {

/// normalize_and_validate with the slices spread over up to `threads`
/// threads: the same repairs (in the same order) and the same first error.
[[nodiscard]] ValidationReport normalize_and_validate(Stack& stack, unsigned threads);

}  // namespace cmbg::detail
