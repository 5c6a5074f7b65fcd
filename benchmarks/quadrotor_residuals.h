#pragma once

// The quadrotor problems' residual form (for least-squares methods): the per-sample tracking
// errors of the fitness loops, each scaled by 1/sqrt(K). Group g holds loop fitness_loops[g] over
// the samples j = 1..K, so its sum of squares is J_loop^2 (MODEL.md section 7), and the objective
// J = sum_g ||r_g||. Templated on the scalar, so ceres::Jet gives the Jacobian.

#include <cmath>
#include <span>

#include "benchmarks/quadrotor_simulation.h"

namespace quadtune {

// Runs the closed loop and writes the residuals (loops.size() * K values, group after group).
// For a diverged run, the samples after the failure are left as they were.
template <class T>
SimulationResult<T> simulate_residuals(const ModelSettings& settings, const ReferenceTable& table,
                                       const LoopGains<T>& gains, std::span<const int> loops,
                                       std::span<T> residuals) {
  const std::size_t samples = static_cast<std::size_t>(table.steps());
  const double scale = 1.0 / std::sqrt(static_cast<double>(samples));
  return simulate_quadrotor(settings, table, gains,
                            [&](long n, double, const auto&, const auto& evaluation, const auto&) {
                              if (n == 0) return;
                              const std::size_t j = static_cast<std::size_t>(n - 1);
                              for (std::size_t g = 0; g < loops.size(); ++g)
                                residuals[g * samples + j] =
                                    evaluation.control.error[loops[g]] * scale;
                            });
}

}  // namespace quadtune
