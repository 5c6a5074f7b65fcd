#pragma once

// The quadrotor problems' residual form (for least-squares methods): the per-sample tracking
// errors of the fitness loops, each scaled by 1/sqrt(K). Group g holds loop fitness_loops[g] over
// the samples j = 1..K, so its sum of squares is J_loop^2 (MODEL.md section 7), and the objective
// J = sum_g ||r_g||. Templated on the scalar, so ceres::Jet gives the Jacobian.

#include <cmath>
#include <span>

#include "problems/quadrotor_simulation.h"

namespace quadtune {

// The residual count of `loops` over `samples` samples: one group per loop, and with an effort
// weight lambda > 0 a last group of 4 per sample, lambda (W_i - W_h) / W_h / sqrt(4 K), whose norm
// is lambda effort (MODEL.md 9.6), so that J + lambda effort is again the sum of the groups' norms.
inline std::size_t residual_count_of(const ModelSettings& settings, std::size_t loops,
                                     std::size_t samples) {
  return (loops + (settings.effort_weight > 0.0 ? 4 : 0)) * samples;
}

// Runs the closed loop and writes the residuals (residual_count_of values, group after group).
// For a diverged run, the samples after the failure are left as they were.
template <class T>
SimulationResult<T> simulate_residuals(const ModelSettings& settings, const ReferenceTable& table,
                                       const LoopGains<T>& gains, std::span<const int> loops,
                                       std::span<T> residuals) {
  const std::size_t samples = static_cast<std::size_t>(table.steps());
  const double scale = 1.0 / std::sqrt(static_cast<double>(samples));
  const double hover = hover_rotor_speed(settings.plant.parameters);
  const double effort_scale =
      settings.effort_weight / hover / std::sqrt(4.0 * static_cast<double>(samples));
  T* effort = residuals.data() + loops.size() * samples;
  return simulate_quadrotor(settings, table, gains,
                            [&](long n, double, const auto&, const auto& node, const auto&) {
                              if (n == 0) return;
                              const std::size_t j = static_cast<std::size_t>(n - 1);
                              for (std::size_t g = 0; g < loops.size(); ++g)
                                residuals[g * samples + j] = node.control.error[loops[g]] * scale;
                              if constexpr (requires { node.speeds; })
                                if (settings.effort_weight > 0.0)
                                  for (std::size_t i = 0; i < 4; ++i)
                                    effort[4 * j + i] = (node.speeds[i] - hover) * effort_scale;
                            });
}

}  // namespace quadtune
