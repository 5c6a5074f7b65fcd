#pragma once

// glibc serves an allocation above its mmap threshold (128 KiB, adapting up to 32 MiB) with fresh
// pages from mmap and gives them back at free. The large buffers that an evaluation allocates
// and frees (a `step` flight's 40000 residuals, Ceres's 40000 x 12 Jacobian and the QR solver's
// copy of it, a reference table) then cost a page fault per 4 KiB and the kernel's zeroing, every
// time: a third of a `ceres` run's time was in the kernel. Serving them from the heap, and
// keeping up to 128 MiB of freed memory instead of trimming it, halves the CPU time of
// `quadtune tune --optimizer ceres --problem step --budget 300` (2.9 s to 1.45 s, user + sys).
// Allocation only: no result changes.

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace quadtune {

inline void keep_large_allocations_in_the_heap() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest (DEFAULT_MMAP_THRESHOLD_MAX)
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
#endif
}

}  // namespace quadtune
