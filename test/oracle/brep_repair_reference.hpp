// brep_repair_reference.hpp — the whole-mesh pinch repair as it was before
// the repair became local (main 7271c0a: a full HalfedgeMesh, one
// union-find over all 3F corners), kept out of the library as the oracle
// of repair_pinches and of the pipeline's local repair; linked from
// build/liboracle.a into the tests.
#pragma once

#include "cmbg/brep.hpp"

namespace cmbg::detail {

/// repair_pinches by the whole-mesh algorithm (brep_repair_reference.cpp):
/// the same mesh changes and report the library must produce.
[[nodiscard]] RepairReport repair_pinches_reference(TriangleMesh& mesh);

}  // namespace cmbg::detail
