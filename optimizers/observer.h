#pragma once

// Observers watch a run through four hooks (docs/design.md section 3, after ensmallen's callbacks).
// A hook that returns true stops the run, which then ends with Termination::kStoppedByObserver.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "quadtune/optimizers/summary.h"

namespace quadtune {

struct RunInfo {
  std::string optimizer;
  std::string problem;
  std::size_t dimension = 0;
  std::size_t budget = 0;
  std::uint64_t seed = 0;
};

struct Progress {
  std::size_t evaluations = 0;
  std::size_t budget = 0;
  std::size_t generation = 0;  // generations completed
  double best_f = 0.0;
  double elapsed_seconds = 0.0;
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_begin(const RunInfo&) {}
  // After every evaluation, with the point and its value.
  virtual bool on_evaluation(std::span<const double> /*x*/, double /*f*/, const Progress&) {
    return false;
  }
  // After every generation of a population method (or iteration of a local one).
  virtual bool on_generation(const Progress&) { return false; }
  virtual void on_end(const Summary&) {}
};

}  // namespace quadtune
