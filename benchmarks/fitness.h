#pragma once

// The fitness of MODEL.md section 7 (paper eq. 28).

#include <span>

#include "controllers/loops.h"
#include "plant/simulator.h"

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

// The benchmark fitness for joint tuning: J = J_x + J_y + J_z + J_psi.
inline constexpr int kJointFitnessLoops[] = {kLoopX, kLoopY, kLoopZ, kLoopPsi};

}  // namespace quadtune
