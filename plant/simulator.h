#pragma once

// Runs a closed loop over a scenario and samples the fitness (docs/model.md sections 5 and 7).
//
// The templated step (ClosedLoop::derivative, rk4_advance) has no branch on a state value; the
// divergence check and the early stop live here, outside it, and read values through
// ScalarTraits. The batched driver (plant/batch_simulator.h) freezes diverged lanes instead.

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "quadtune/plant/closed_loop.h"

namespace quadtune {

template <class T>
struct SimulationResult {
  // RMS of each tracked error over the samples j = 1..K (docs/model.md section 7). For a diverged
  // run, over the samples before the failing step (empty when it failed at the first step).
  std::vector<T> rmse;
  bool diverged = false;
  double failure_time = 0.0;  // t_f: the time of the step that diverged, s
  long steps = 0;             // RK4 steps completed (the failing one included)
  long planned_steps = 0;     // K = T / dt
  double duration = 0.0;      // T, s
  // docs/model.md section 9.6, over the same samples as rmse; only the flight loop
  // (plant/flight_simulator.h) measures them, and says so in has_flight_metrics.
  bool has_flight_metrics = false;
  T effort = T(0.0);        // RMS over samples and rotors of (W_i - W_h) / W_h
  double saturation = 0.0;  // share of samples with a commanded W_i^2 outside [0, W_max^2]
};

// Called at every node: n, t_n, the closed-loop state, its evaluation and the filtered reference.
struct NoRecorder {
  template <class... Args>
  void operator()(const Args&...) const {}
};

// Whether a closed-loop state has diverged (docs/model.md section 5).
template <class State>
bool has_diverged(const State& y, double divergence_angle) {
  using Traits = ScalarTraits<typename State::value_type>;
  for (const auto& v : y)
    if (!std::isfinite(Traits::value(v))) return true;
  return std::abs(Traits::value(y[kPhi])) > divergence_angle ||
         std::abs(Traits::value(y[kTheta])) > divergence_angle;
}

// The bookkeeping shared by run_simulation and the batched driver (plant/batch_simulator.h).

// A result that has run no step yet: K and T of the integrator's scenario.
template <class T, class Integrator>
SimulationResult<T> planned_result(const Integrator& integrator) {
  SimulationResult<T> result;
  result.planned_steps = integrator.steps();
  result.duration = static_cast<double>(integrator.steps()) * integrator.dt();
  return result;
}

// Step n (the one from t_n to t_{n+1}) diverged: t_f = t_{n+1}.
template <class T>
void mark_diverged(SimulationResult<T>& result, long n, double dt) {
  result.diverged = true;
  result.steps = n + 1;
  result.failure_time = static_cast<double>(n + 1) * dt;
}

// The RMS of each tracked error from its sum of squares over `samples` samples (none if 0).
template <class T, std::size_t N>
void set_rmse(SimulationResult<T>& result, const std::array<T, N>& sum_of_squares, long samples) {
  if (samples == 0) return;
  using std::sqrt;
  const double inv_samples = 1.0 / static_cast<double>(samples);
  for (const T& s : sum_of_squares) result.rmse.push_back(sqrt(s * inv_samples));
}

template <class Integrator, class Recorder = NoRecorder>
auto run_simulation(const Integrator& integrator, double divergence_angle,
                    Recorder&& record = Recorder{}) {
  using State = typename Integrator::State;
  using T = typename State::value_type;
  constexpr int kTracked = Integrator::Loop::kTrackedCount;

  SimulationResult<T> result = planned_result<T>(integrator);

  State y{};  // every state starts at zero (docs/model.md section 5)
  State k1;
  auto evaluation = integrator.evaluate_node(0, y, k1);
  record(0L, 0.0, Integrator::closed_loop_part(y), evaluation, integrator.reference_at_node(0, y));

  std::array<T, kTracked> sum_of_squares;
  sum_of_squares.fill(T(0.0));
  long samples = 0;
  for (long n = 0; n < integrator.steps(); ++n) {
    integrator.advance(n, y, k1);
    evaluation = integrator.evaluate_node(n + 1, y, k1);
    result.steps = n + 1;
    if (has_diverged(y, divergence_angle)) {
      mark_diverged(result, n, integrator.dt());
      break;
    }
    // The sample at t_{n+1} uses the state just reached, and for phi and theta the commands the
    // controller computes from it.
    for (int i = 0; i < kTracked; ++i)
      sum_of_squares[i] =
          sum_of_squares[i] + evaluation.control.error[i] * evaluation.control.error[i];
    ++samples;
    record(n + 1, static_cast<double>(n + 1) * integrator.dt(), Integrator::closed_loop_part(y),
           evaluation, integrator.reference_at_node(n + 1, y));
  }

  set_rmse(result, sum_of_squares, samples);
  return result;
}

}  // namespace quadtune
