#pragma once

// Runs a FlightStepper (plant/flight_loop.h) over its scenario: the fitness samples of
// docs/model.md section 7 and the flight metrics of 9.6 (effort, saturation). run_flight is the
// scalar path (double, ceres::Jet), which stops at the failing step; run_refilling_flight_batch
// (plant/flight_batch_simulator.h) runs one candidate per SIMD lane.

#include <array>
#include <cstddef>

#include "quadtune/plant/flight_loop.h"
#include "quadtune/plant/simulator.h"

namespace quadtune {

// Sums over a flight's samples.
template <class T, class Count, int kTracked>
struct FlightSums {
  std::array<T, kTracked> squared_error;
  T squared_effort;  // sum over rotors of ((W_i - W_h) / W_h)^2
  Count saturated;   // samples with a commanded W_i^2 outside [0, W_max^2]
};

// Whether some commanded squared speed lies outside [0, upper] (9.6); read from the values.
template <class T>
double outside_rotor_range(const RotorSpeedsSquared<T>& w2, double upper) {
  for (const T& w : w2) {
    const double v = ScalarTraits<T>::value(w);
    if (v < 0.0 || v > upper) return 1.0;
  }
  return 0.0;
}

template <class T>
T relative_speed_squares(const std::array<T, 4>& speeds, double hover_speed) {
  const double inv = 1.0 / hover_speed;
  T sum(0.0);
  for (const T& w : speeds) {
    const T r = (w - hover_speed) * inv;
    sum = sum + r * r;
  }
  return sum;
}

// The RMS errors, effort and saturation from the sums over `samples` samples.
template <class T, class Sums>
void set_flight_metrics(SimulationResult<T>& result, const Sums& sums, double saturated,
                        const T& squared_effort, long samples) {
  set_rmse(result, sums.squared_error, samples);
  result.has_flight_metrics = true;
  if (samples == 0) return;
  using std::sqrt;
  result.effort = sqrt(squared_effort * (1.0 / (4.0 * static_cast<double>(samples))));
  result.saturation = saturated / static_cast<double>(samples);
}

// Called at every node with n, t_n, the state, the sample and the filtered reference.
template <class Stepper, class Recorder = NoRecorder>
auto run_flight(Stepper& stepper, double divergence_angle, double hover_speed,
                Recorder&& record = Recorder{}) {
  using T = typename Stepper::Scalar;
  constexpr int kTracked = Stepper::kTrackedCount;
  SimulationResult<T> result;
  result.planned_steps = stepper.steps();
  result.duration = static_cast<double>(stepper.steps()) * stepper.dt();

  auto sample = stepper.node(0);
  record(0L, 0.0, stepper.state(), sample, stepper.reference(0));
  FlightSums<T, double, kTracked> sums;
  sums.squared_error.fill(T(0.0));
  sums.squared_effort = T(0.0);
  sums.saturated = 0.0;
  long samples = 0;
  for (long n = 0; n < stepper.steps(); ++n) {
    stepper.advance(n);
    result.steps = n + 1;
    if (has_diverged(stepper.state(), divergence_angle)) {
      mark_diverged(result, n, stepper.dt());
      break;
    }
    sample = stepper.node(n + 1);
    for (int i = 0; i < kTracked; ++i)
      sums.squared_error[i] =
          sums.squared_error[i] + sample.control.error[i] * sample.control.error[i];
    sums.squared_effort = sums.squared_effort + relative_speed_squares(sample.speeds, hover_speed);
    sums.saturated += outside_rotor_range(sample.commanded, stepper.max_squared_speed());
    ++samples;
    record(n + 1, static_cast<double>(n + 1) * stepper.dt(), stepper.state(), sample,
           stepper.reference(n + 1));
  }
  set_flight_metrics(result, sums, sums.saturated, sums.squared_effort, samples);
  return result;
}

}  // namespace quadtune
