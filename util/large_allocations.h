#pragma once

// glibc serves an allocation above its mmap threshold (128 KiB, adapting up to 32 MiB) with fresh
// pages from mmap and gives them back at free. The large buffers that an evaluation allocates
// and frees (a `step` flight's 40000 residuals, Ceres's 40000 x 12 Jacobian and the QR solver's
// copy of it, a reference table) then cost a page fault per 4 KiB and the kernel's zeroing, every
// time. So mmap is not used at all (M_MMAP_MAX 0), every thread allocates from the main heap
// (M_ARENA_MAX 1: a thread's own arena puts a block of 32 to 64 MiB in a heap of its own, which
// it unmaps at free), and up to 1 GiB of freed memory is kept instead of trimmed. Small blocks
// still come from each thread's cache without a lock. Measured, user + sys:
// - `quadtune tune --optimizer ceres --problem step --budget 300`: 2.9 s to 1.45 s (with the mmap
//   threshold at its 32 MiB maximum, the first version of this);
// - `quadtune tune --optimizer ceres --problem robust:step --budget 200`: 42.4 s to 16.3 s, at
//   374 MB peak instead of 328 MB. Its 16 flights make Ceres's Jacobian and scratch 61 MB each,
//   beyond any threshold, and with IRLS every LM iteration is a new Solve that allocates them.
// - the default campaign (`quadtune campaign --jobs 2`, 182 cells): 185 s to 107 s of wall time,
//   sys 76 s to 5 s, peak 1.36 GB to 1.43 GB (133 s with M_MMAP_MAX alone).
// Allocation only: no result changes (the campaign's records are identical).

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace quadtune {

inline void keep_large_allocations_in_the_heap() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace quadtune
