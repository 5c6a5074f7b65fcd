#pragma once

// The fitness of docs/model.md section 7 (paper eq. 28).

#include <span>
#include <stdexcept>

#include "quadtune/controllers/loops.h"
#include "quadtune/plant/simulator.h"

namespace quadtune {

// J = sum of J_i over `loops`, the RMS tracking errors; a diverged run of length T that failed at
// t_f scores penalty + (T - t_f) / T instead: finite, worse than any run that survives, and better
// the longer it survived.
inline double fitness(const SimulationResult<double>& r, std::span<const int> loops,
                      double divergence_penalty) {
  if (r.diverged) return divergence_penalty + (r.duration - r.failure_time) / r.duration;
  double j = 0.0;
  for (int loop : loops) j += r.rmse[static_cast<std::size_t>(loop)];
  return j;
}

// docs/model.md section 9.6: with an effort weight lambda > 0 the fitness is J + lambda effort,
// diverged runs included (their effort over the samples before the failure).
inline double fitness(const SimulationResult<double>& r, std::span<const int> loops,
                      double divergence_penalty, double effort_weight) {
  const double j = fitness(r, loops, divergence_penalty);
  if (!(effort_weight > 0.0)) return j;
  if (!r.has_flight_metrics)
    throw std::logic_error("an effort weight needs a run of the flight loop, which has the effort");
  return j + effort_weight * r.effort;
}

// The benchmark fitness for joint tuning: J = J_x + J_y + J_z + J_psi.
inline constexpr int kJointFitnessLoops[] = {kLoopX, kLoopY, kLoopZ, kLoopPsi};

}  // namespace quadtune
