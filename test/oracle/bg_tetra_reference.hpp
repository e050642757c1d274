// bg_tetra_reference.hpp — the first (session 1) slab builder, kept out of
// the library as the oracle of cmbg::build_slab_tetrahedra: tests compare
// the two builders' tetrahedra, bench_bg times both. Linked from
// build/liboracle.a (Makefile, ORACLE_SRC).
#pragma once

#include "cmbg/bg.hpp"

namespace cmbg::detail {

/// The same gift-wrap as build_slab_tetrahedra, breadth first, with orient3d /
/// insphere_sos on lifted points for every decision and a hash map for the
/// T12. The same tetrahedra in another order.
[[nodiscard]] SlabTetrahedra build_slab_tetrahedra_reference(const SliceTriangulation& lower,
                                                             const SliceTriangulation& upper);

}  // namespace cmbg::detail
