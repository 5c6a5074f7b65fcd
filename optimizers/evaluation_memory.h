#pragma once

// A run's memory of the points it has evaluated. An optimizer that has converged often asks for
// the same point again, bit for bit: a swarm or a population collapsed onto a corner of the box,
// where every move is clamped back to the same bound, or a local method re-polling its centre.
// On the paper's per-loop problems (configs/paper.json) 14 % of all requested points were such
// repeats, up to 98 % for pso on loop:altitude, whose optimum is the corner [40, 0, 20]
// (docs/benchmarks.md). A deterministic objective gives the same bits again, so the memory
// answers a repeat without flying it: every value, trace and budget count is what it would be
// without the memory; only the time differs. The run's cost record says how many points were
// answered from memory (docs/cli.md, `cost.calls.repeated`).
//
// Only for an objective whose value depends on the point alone (every quadrotor problem: its
// variants, noise and disturbances are fixed by their seeds), and which costs far more than a
// hash of the point (about 0.1 us against 0.2 ms for a `step` flight): campaign/tuning_run.cpp
// uses it for the quadrotor problems, not for test functions. The residual paths are not
// remembered: a residual vector is 40,000 values.

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "quadtune/optimizers/problem.h"

namespace quadtune {

class EvaluationMemory {
 public:
  // Points answered from memory, by the path that was asked.
  struct Repeats {
    std::size_t objective = 0;     // scalar calls
    std::size_t batch_points = 0;  // points of batch calls
  };

  // At most `capacity` points are kept (the first ones); later new points are evaluated and not
  // kept. 2^16 points of 12 coordinates are about 12 MB.
  explicit EvaluationMemory(std::size_t capacity = std::size_t{1} << 16);

  // `problem` with its objective and batch objective answering the points this memory holds, and
  // keeping the new ones. Both callbacks share this memory, which must outlive them.
  Problem remembering(Problem problem);

  Repeats repeats() const;

 private:
  void batch(const Problem::BatchObjective& evaluate, const PointSet& points,
             std::span<double> values);
  static std::string key_of(std::span<const double> x);

  std::size_t capacity_;
  mutable std::mutex mutex_;  // a run's callbacks come from one thread; this keeps it safe if not
  std::unordered_map<std::string, double> values_;
  Repeats repeats_;
};

}  // namespace quadtune
