#pragma once

// Small helpers for the tests of single optimizers: when a run first reached a value, and the
// size of each generation it evaluated.

#include <cstddef>
#include <limits>
#include <vector>

#include "quadtune/optimizers/observers.h"
#include "quadtune/optimizers/summary.h"

namespace quadtune::testing {

// The evaluation at which the best-so-far value first fell below `target`, or SIZE_MAX.
inline std::size_t first_below(const Summary& s, double target) {
  for (const HistoryPoint& h : s.history)
    if (h.second < target) return h.first;
  return std::numeric_limits<std::size_t>::max();
}

// The evaluations of each generation the trace saw (its first one counted from 0).
inline std::vector<std::size_t> generation_sizes(const TraceRecorder& trace) {
  std::vector<std::size_t> sizes;
  std::size_t before = 0;
  for (const TraceRecorder::Generation& g : trace.generations()) {
    sizes.push_back(g.evaluations - before);
    before = g.evaluations;
  }
  return sizes;
}

}  // namespace quadtune::testing
