#pragma once

// run_flight (plant/flight_simulator.h) for any number of candidates through the SIMD lanes, one
// per lane at a time: a lane whose candidate has diverged or finished takes the next one, as
// run_refilling_batch does for the idealised loop (plant/batch_simulator.h). The candidates are
// gain sets under one flight's settings (problems/quadrotor_batch.h), or one gain set under the
// settings of a variant set, each lane its own (problems/variant_batch.h).

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "quadtune/plant/batch_simulator.h"
#include "quadtune/plant/flight_simulator.h"
#include "quadtune/plant/lane_scheduler.h"

namespace quadtune {

// run_flight for `count` candidates through the Batch::size lanes of `stepper`, one result per
// candidate, each the one run_flight gives that candidate alone, bit for bit. `load(lane,
// candidate)` puts a candidate into a lane: its gains into the stepper's controller, or its
// settings into the stepper (FlightStepper::retarget). A lane whose
// candidate has diverged or finished takes the next pending candidate (refill), from the flight's
// start (FlightStepper::restart), at the next tick, or with a sampled controller at the next
// control instant; lanes then run at different steps, each reading its own step's references,
// noise and wind. Lanes with no candidate left stay at rest. `ticks`, when given, receives the
// steps the batch took. `record(samples, sample)`, when given, sees every counted sample
// (LaneSamples, plant/lane_scheduler.h).
template <class Stepper, class Load, class Record = NoLaneRecorder>
std::vector<SimulationResult<double>> run_refilling_flight_batch(
    Stepper& stepper, double divergence_angle, double hover_speed, std::size_t count, Load&& load,
    long* ticks = nullptr, Record&& record = Record{}) {
  using Batch = typename Stepper::Scalar;
  using Mask = typename Batch::batch_bool_type;
  constexpr std::size_t kLanes = Batch::size;
  constexpr int kTracked = Stepper::kTrackedCount;
  const long steps = stepper.steps();
  const long period = stepper.control_period();

  std::vector<SimulationResult<double>> results(count);
  for (SimulationResult<double>& r : results) {
    r.planned_steps = steps;
    r.duration = static_cast<double>(steps) * stepper.dt();
  }
  if (count == 0) return results;
  const Batch zero(0.0);
  const Batch upper(stepper.max_squared_speed());
  FlightSums<Batch, Batch, kTracked> sums;
  sums.squared_error.fill(zero);
  sums.squared_effort = zero;
  sums.saturated = zero;
  LaneScheduler<Batch> lanes(count);
  // The lanes not running take the next candidates, from tick n.
  auto refill = [&](long n) {
    const Mask started = lanes.fill_idle(load);
    if (none(started)) return;
    for (Batch& v : sums.squared_error) v = select(started, zero, v);
    sums.squared_effort = select(started, zero, sums.squared_effort);
    sums.saturated = select(started, zero, sums.saturated);
    stepper.restart(started, n);
  };

  // The lane's candidate is done after `samples` samples; its lane is free.
  auto finish = [&](std::size_t lane, long samples) {
    SimulationResult<double>& r = results[lanes.finish(lane)];
    FlightSums<double, double, kTracked> lane_sums;
    for (int i = 0; i < kTracked; ++i) lane_sums.squared_error[i] = sums.squared_error[i].get(lane);
    set_flight_metrics(r, lane_sums, sums.saturated.get(lane), sums.squared_effort.get(lane),
                       samples);
  };

  // After the running lanes changed at tick n: the lanes with no candidate take the clock of a
  // running lane, or tick n's (all of them: one may have followed a lane that just finished, and
  // must not step past the tables' end); and first_end, the first tick at which a running lane
  // reaches its last node, is found again (the lanes are checked for their end only then).
  long first_end = 0;
  auto running_changed = [&](long n) {
    long start = n;
    first_end = std::numeric_limits<long>::max();
    for (std::size_t lane = 0; lane < kLanes; ++lane)
      if (lanes.running().get(lane)) {
        if (first_end == std::numeric_limits<long>::max()) start = stepper.start_of(lane);
        first_end = std::min(first_end, stepper.start_of(lane) + steps);
      }
    stepper.set_clock(!lanes.running(), start);
  };

  refill(0);
  running_changed(0);
  stepper.node(0);
  long n = 0;  // the tick: lane l is at its node n - start_l
  for (;;) {
    stepper.advance(n);  // every running lane's step n - start_l
    const Mask failed = lanes.running() & diverged_lanes(stepper.state(), divergence_angle);
    if (any(failed)) {
      for (std::size_t lane = 0; lane < kLanes; ++lane)
        if (failed.get(lane)) {
          const long step = n - stepper.start_of(lane);
          mark_diverged(results[lanes.candidate(lane)], step, stepper.dt());
          finish(lane, step);  // the samples before its failing step
        }
      running_changed(n + 1);
    }
    if (!all(lanes.running())) stepper.freeze(lanes.running());
    ++n;
    Mask fresh(false);  // lanes starting at tick n: node n is their node 0, no sample
    if (!all(lanes.running()) && lanes.pending() && (period == 0 || n % period == 0)) {
      const Mask before = lanes.running();
      refill(n);
      fresh = lanes.running() & !before;
      running_changed(n);  // lanes still idle may have had no running lane to follow
    }
    if (lanes.done()) break;  // else lanes wait for a control instant
    const auto sample = stepper.node(n);
    const Mask counted = lanes.running() & !fresh;
    for (int i = 0; i < kTracked; ++i) {
      const Batch& e = sample.control.error[i];
      sums.squared_error[i] = sums.squared_error[i] + select(counted, e * e, zero);
    }
    sums.squared_effort = sums.squared_effort +
                          select(counted, relative_speed_squares(sample.speeds, hover_speed), zero);
    Mask outside(false);
    for (const Batch& w : sample.commanded) outside = outside | (w < zero) | (w > upper);
    sums.saturated = sums.saturated + select(counted & outside, Batch(1.0), zero);
    if constexpr (records_lanes<Record>)
      record(lanes.samples(counted, [&](std::size_t lane) { return n - stepper.start_of(lane); }),
             sample);
    // Candidates at their last node are done.
    if (n >= first_end) {
      for (std::size_t lane = 0; lane < kLanes; ++lane)
        if (counted.get(lane) && n - stepper.start_of(lane) == steps) {
          results[lanes.candidate(lane)].steps = steps;
          finish(lane, steps);
        }
      if (lanes.done()) break;
      running_changed(n);
    }
  }
  if (ticks) *ticks = n;
  return results;
}

}  // namespace quadtune
