#pragma once

// run_flight (plant/flight_simulator.h) for Batch::size candidates at once, one per SIMD lane:
// a diverged lane is frozen with its failing step, as run_batch_simulation does
// (plant/batch_simulator.h), and every lane reads the same tabulated disturbances.

#include <array>
#include <cstddef>

#include "plant/batch_simulator.h"
#include "plant/flight_simulator.h"

namespace quadtune {

// run_flight for Batch::size candidates at once, one result per lane. Nothing is recorded.
template <class Stepper>
auto run_flight_batch(Stepper& stepper, double divergence_angle, double hover_speed) {
  using Batch = typename Stepper::Scalar;
  using Mask = typename Batch::batch_bool_type;
  constexpr std::size_t kLanes = Batch::size;
  constexpr int kTracked = Stepper::kTrackedCount;

  std::array<SimulationResult<double>, kLanes> results;
  for (SimulationResult<double>& r : results) {
    r.planned_steps = stepper.steps();
    r.duration = static_cast<double>(stepper.steps()) * stepper.dt();
  }
  stepper.node(0);
  FlightSums<Batch, Batch, kTracked> sums;
  sums.squared_error.fill(Batch(0.0));
  sums.squared_effort = Batch(0.0);
  sums.saturated = Batch(0.0);
  const Batch upper(stepper.max_squared_speed());
  Mask running(true);
  for (long n = 0; n < stepper.steps(); ++n) {
    stepper.advance(n);
    const Mask failed = running & diverged_lanes(stepper.state(), divergence_angle);
    if (any(failed)) {
      for (std::size_t lane = 0; lane < kLanes; ++lane)
        if (failed.get(lane)) mark_diverged(results[lane], n, stepper.dt());
      running = running & !failed;
      if (none(running)) break;
    }
    if (!all(running)) stepper.freeze(running);
    const auto sample = stepper.node(n + 1);
    const Batch zero(0.0);
    for (int i = 0; i < kTracked; ++i) {
      const Batch& e = sample.control.error[i];
      sums.squared_error[i] = sums.squared_error[i] + select(running, e * e, zero);
    }
    sums.squared_effort = sums.squared_effort +
                          select(running, relative_speed_squares(sample.speeds, hover_speed), zero);
    Mask outside(false);
    for (const Batch& w : sample.commanded) outside = outside | (w < zero) | (w > upper);
    sums.saturated = sums.saturated + select(running & outside, Batch(1.0), zero);
  }

  for (std::size_t lane = 0; lane < kLanes; ++lane) {
    SimulationResult<double>& r = results[lane];
    if (!r.diverged) r.steps = stepper.steps();
    FlightSums<double, double, kTracked> lane_sums;
    for (int i = 0; i < kTracked; ++i) lane_sums.squared_error[i] = sums.squared_error[i].get(lane);
    set_flight_metrics(r, lane_sums, sums.saturated.get(lane), sums.squared_effort.get(lane),
                       r.diverged ? r.steps - 1 : r.steps);
  }
  return results;
}

}  // namespace quadtune
