// allocator.hpp — an opt-in, process-wide malloc setting for programs that
// run cmbg::reconstruct on large stacks (the cmbg program and the benchmark
// call it first thing; the library itself never does: it keeps no global
// state and changes none).
//
// Why. A reconstruction allocates and frees many mid-sized arrays (slice
// DTs, subset DTs, a slab's tetrahedra, the check's bands). glibc's default
// returns freed heap tops to the system and serves arrays above its
// (adaptive) mmap threshold with fresh mappings, so the same memory is
// faulted in again and again; with two threads both cores fault at once
// (about 15-19 microseconds per page fault on this project's 2-core VMs).
// Keeping freed heap for reuse cut syn1 at 2 threads from 5.2-6.1 s to
// 4.9-5.2 s in one sitting (bench/README.md, session 6), for a few MB more
// peak RSS (syn2: +80 MB of 1.7 GB). Elsewhere than glibc: nothing.
#pragma once

#include <cstdlib>  // defines __GLIBC__ on glibc
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace cmbg {

/// Bytes of free heap top kept instead of returned to the system.
inline constexpr int kKeepFreedHeap = 1 << 30;
/// Arrays below this come from the (reused) heap, above it from mmap.
inline constexpr int kMmapAbove = 32 << 20;
/// Extra bytes requested each time the heap grows.
inline constexpr int kHeapGrowth = 64 << 20;

/// Sets malloc to keep and reuse freed memory (see above); returns whether
/// the platform's allocator took the setting. Process-wide: call it from
/// main(), before any thread starts, and only if that suits the program.
inline bool tune_allocator_for_reconstruct() {
#if defined(__GLIBC__)
    return mallopt(M_TRIM_THRESHOLD, kKeepFreedHeap) == 1 &&
           mallopt(M_MMAP_THRESHOLD, kMmapAbove) == 1 && mallopt(M_TOP_PAD, kHeapGrowth) == 1;
#else
    return false;
#endif
}

}  // namespace cmbg
