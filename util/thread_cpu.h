#pragma once

// The calling thread's CPU time (CLOCK_THREAD_CPUTIME_ID): what the thread ran, whatever else the
// machine ran beside it, so that a measurement does not depend on its neighbours.

#include <time.h>

namespace quadtune {

// Seconds of CPU time the calling thread has used.
inline double thread_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace quadtune
