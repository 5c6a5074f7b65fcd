#pragma once

// The quadrotor problems' residual form (for least-squares methods): the per-sample tracking
// errors of the fitness loops, each scaled by 1/sqrt(K). Group g holds loop fitness_loops[g] over
// the samples j = 1..K, so its sum of squares is J_loop^2 (docs/model.md section 7), and the
// objective J = sum_g ||r_g||. Templated on the scalar, so ceres::Jet gives the Jacobian.

#include <cmath>
#include <span>

#include "quadtune/problems/quadrotor_simulation.h"

namespace quadtune {

// The residual count of `loops` over `samples` samples: one group per loop, and with an effort
// weight lambda > 0 a last group of 4 per sample, lambda (W_i - W_h) / W_h / sqrt(4 K), whose norm
// is lambda effort (docs/model.md section 9.6), so that J + lambda effort is again the sum of the
// groups' norms.
inline std::size_t residual_count_of(const ModelSettings& settings, std::size_t loops,
                                     std::size_t samples) {
  return (loops + (settings.effort_weight > 0.0 ? 4 : 0)) * samples;
}

// How one flight's samples make its residuals: where each goes and its arithmetic, written once
// for the scalar path (simulate_residuals) and the lanes (problems/lane_residuals.h), so that
// both give the same bits. `flight_scale` multiplies every residual of the flight (a robust
// problem's 1/sqrt(flights); 1 for a single flight, which changes no bit).
class FlightResidualLayout {
 public:
  FlightResidualLayout(const ModelSettings& settings, std::span<const int> loops,
                       std::size_t samples, double flight_scale = 1.0)
      : loops_(loops),
        samples_(samples),
        scale_(1.0 / std::sqrt(static_cast<double>(samples))),
        flight_scale_(flight_scale),
        effort_(settings.effort_weight > 0.0),
        hover_(hover_rotor_speed(settings.plant.parameters)),
        effort_scale_(settings.effort_weight / hover_ /
                      std::sqrt(4.0 * static_cast<double>(samples))) {}

  std::span<const int> loops() const { return loops_; }
  bool has_effort() const { return effort_; }
  // Where sample j's (j = 0..K-1, the sample at node j + 1) residual of group g goes, and the
  // effort residual of rotor i.
  std::size_t error_index(std::size_t g, std::size_t j) const { return g * samples_ + j; }
  std::size_t effort_index(std::size_t j, std::size_t i) const {
    return loops_.size() * samples_ + 4 * j + i;
  }
  template <class T>
  T error_residual(const T& error) const {
    return error * scale_ * flight_scale_;
  }
  template <class T>
  T effort_residual(const T& speed) const {
    return (speed - hover_) * effort_scale_ * flight_scale_;
  }

 private:
  std::span<const int> loops_;
  std::size_t samples_;
  double scale_, flight_scale_;
  bool effort_;
  double hover_, effort_scale_;
};

// Runs the closed loop and writes the residuals (residual_count_of values, group after group).
// For a diverged run, the samples from the failing step on are left as they were.
template <class T>
SimulationResult<T> simulate_residuals(const ModelSettings& settings, const ReferenceTable& table,
                                       const LoopGains<T>& gains, std::span<const int> loops,
                                       std::span<T> residuals, double flight_scale = 1.0) {
  const FlightResidualLayout layout(settings, loops, static_cast<std::size_t>(table.steps()),
                                    flight_scale);
  return simulate_quadrotor(
      settings, table, gains, [&](long n, double, const auto&, const auto& node, const auto&) {
        if (n == 0) return;
        const std::size_t j = static_cast<std::size_t>(n - 1);
        for (std::size_t g = 0; g < loops.size(); ++g)
          residuals[layout.error_index(g, j)] = layout.error_residual(node.control.error[loops[g]]);
        if constexpr (requires { node.speeds; })
          if (layout.has_effort())
            for (std::size_t i = 0; i < 4; ++i)
              residuals[layout.effort_index(j, i)] = layout.effort_residual(node.speeds[i]);
      });
}

}  // namespace quadtune
