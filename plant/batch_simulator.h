#pragma once

// Runs one closed loop for several candidates at once, one per SIMD lane (docs/design.md
// section 5.4): the same templated step as run_simulation (ClosedLoop::derivative, rk4_advance)
// with the scalar an xsimd::batch<double>, whose lanes never mix.
//
// A lane whose state diverges (docs/model.md section 5) has its failing step recorded and its later
// samples not counted; it takes the next pending candidate, from rest, or, with none left, is
// put back at rest after every step, so that it carries no infinity or NaN from step to step. A
// lane whose candidate finishes takes the next one too (run_refilling_batch), so no lane idles
// while candidates wait. The run ends when no lane has a candidate. Each candidate's result is
// the one run_simulation gives it alone, bit for bit, with the same failing step, in whatever
// lane and beside whatever companions: the lanes run the scalar path's floating-point operations,
// sin and cos included (plant/sincos.h), whatever the lane count. (The flight loop's batched
// driver, plant/flight_batch_simulator.h, refills its lanes the same way; both keep their lanes'
// candidates in a LaneScheduler, plant/lane_scheduler.h.)

#include <array>
#include <cstddef>
#include <vector>

#include "quadtune/plant/lane_scheduler.h"
#include "quadtune/plant/simd.h"
#include "quadtune/plant/simulator.h"

namespace quadtune {

// Lanes whose closed-loop state has diverged: a state not finite, or |phi| or |theta| beyond the
// divergence angle (has_diverged, lane by lane).
// v - v is +0 for a finite v and NaN for an infinite or NaN one, so the sum of v - v over the
// state is +0 exactly when every value is finite, and it cannot overflow: one comparison then
// replaces one isfinite test (and its mask merge) per value, the same lanes either way. Two
// partial sums keep the additions' chain short.
template <class State>
auto diverged_lanes(const State& y, double divergence_angle) {
  using Batch = typename State::value_type;
  Batch even(0.0), odd(0.0);
  std::size_t i = 0;
  for (; i + 1 < y.size(); i += 2) {
    even = even + (y[i] - y[i]);
    odd = odd + (y[i + 1] - y[i + 1]);
  }
  if (i < y.size()) even = even + (y[i] - y[i]);
  return (abs(y[kPhi]) > Batch(divergence_angle)) | (abs(y[kTheta]) > Batch(divergence_angle)) |
         !(even + odd == Batch(0.0));
}

// run_simulation (along the shared table) for `count` candidates through the Batch::size lanes of
// `loop`, one result per candidate, each the one run_simulation gives that candidate alone, bit
// for bit. `load(lane, candidate)` puts a candidate's gains into a lane of the loop's controller.
// A lane whose candidate has diverged or finished takes the next pending candidate at once, from
// rest, instead of idling (refill): lanes then run at different steps, each reading its own
// step's references (lane_reference), until they meet again. Lanes with no candidate left stay
// at rest. `record(samples, evaluation)`, when given, sees every counted sample
// (LaneSamples).
template <class Loop, class Load, class Record = NoLaneRecorder>
std::vector<SimulationResult<double>> run_refilling_batch(const Loop& loop,
                                                          const ReferenceTable& table,
                                                          double divergence_angle,
                                                          std::size_t count, Load&& load,
                                                          Record&& record = Record{}) {
  using State = typename Loop::State;
  using Batch = typename State::value_type;
  using Mask = typename Batch::batch_bool_type;
  constexpr std::size_t kLanes = Batch::size;
  constexpr int kTracked = Loop::kTrackedCount;
  const long steps = table.steps();
  const double dt = table.dt();

  std::vector<SimulationResult<double>> results(count, planned_result<double>(table));
  if (count == 0) return results;
  LaneScheduler<Batch> lanes(count);
  std::array<long, kLanes> step{};  // each lane's node: t_step
  // Puts the next candidate, if any, into `lane`, at node 0; true if it did.
  auto refill = [&](std::size_t lane) {
    if (!lanes.load_next(lane, load)) return false;
    step[lane] = 0;
    return true;
  };
  lanes.fill_idle(load);  // every lane at node 0

  // While every running lane is at the same step, they share the table's broadcast references;
  // the other lanes follow that step, so that every lane's step is one the table holds.
  bool in_step = true;
  auto align = [&](const Mask& active) {
    long common = -1;
    in_step = true;
    for (std::size_t lane = 0; lane < kLanes; ++lane)
      if (active.get(lane)) {
        if (common < 0) common = step[lane];
        in_step = in_step && step[lane] == common;
      }
    for (std::size_t lane = 0; lane < kLanes; ++lane)
      if (!active.get(lane)) step[lane] = common < 0 ? 0 : common;
  };
  State y;
  y.fill(Batch(0.0));  // every state starts at zero (docs/model.md section 5)
  State k1;
  auto evaluate_nodes = [&] {
    return in_step ? loop.flat_derivative(table.node(step[0]), y, k1)
                   : loop.flat_derivative(lane_reference<Batch>(table, step, kStageStart), y, k1);
  };
  auto advance = [&] {
    rk4_advance(y, k1, dt, [&](int stage, const State& ys, State& k) {
      if (in_step)
        loop.rates(table.at(step[0], stage), ys, k);
      else
        loop.rates(lane_reference<Batch>(table, step, stage), ys, k);
    });
  };
  std::array<Batch, kTracked> sum_of_squares;
  sum_of_squares.fill(Batch(0.0));
  // The lane's candidate is done after `samples` samples: its RMS errors, and the lane is free.
  auto finish = [&](std::size_t lane, long samples) {
    std::array<double, kTracked> lane_sums;
    for (int i = 0; i < kTracked; ++i) lane_sums[i] = sum_of_squares[i].get(lane);
    set_rmse(results[lanes.finish(lane)], lane_sums, samples);
  };
  // Lanes not running restart from rest, with no sums: a diverged lane carries no infinity or
  // NaN from step to step, and a refilled one starts as its candidate would alone.
  auto rest_others = [&](const Mask& keep) {
    for (Batch& v : y) v = select(keep, v, Batch(0.0));
    for (Batch& v : sum_of_squares) v = select(keep, v, Batch(0.0));
  };

  evaluate_nodes();
  while (any(lanes.running())) {
    advance();  // step n = step[lane] of each lane, from t_n to t_{n+1}
    const Mask failed = lanes.running() & diverged_lanes(y, divergence_angle);
    Mask refilled(false);
    if (any(failed))
      for (std::size_t lane = 0; lane < kLanes; ++lane)
        if (failed.get(lane)) {
          mark_diverged(results[lanes.candidate(lane)], step[lane], dt);
          finish(lane, step[lane]);  // a diverged run counts the samples before its failing step
          if (refill(lane)) refilled = refilled | lanes.only(lane);
        }
    if (all(lanes.running())) {
      for (long& n : step) ++n;
    } else {
      for (std::size_t lane = 0; lane < kLanes; ++lane)
        if (lanes.running().get(lane)) ++step[lane];
      rest_others(lanes.running());
      align(lanes.running() | refilled);
    }
    // The sample at t_{n+1}, as in run_simulation; other lanes add nothing, and a refilled lane
    // gets its first derivative (node 0).
    const auto evaluation = evaluate_nodes();
    for (int i = 0; i < kTracked; ++i) {
      const Batch& e = evaluation.control.error[i];
      sum_of_squares[i] = sum_of_squares[i] + select(lanes.running(), e * e, Batch(0.0));
    }
    if constexpr (records_lanes<Record>)
      record(lanes.samples(lanes.running(), [&](std::size_t lane) { return step[lane]; }),
             evaluation);
    lanes.start(refilled);
    // Candidates at their last node are done, and their lanes take the next ones at node 0.
    Mask finished(false);
    if (!in_step || step[0] == steps)
      for (std::size_t lane = 0; lane < kLanes; ++lane)
        if (lanes.running().get(lane) && step[lane] == steps)
          finished = finished | lanes.only(lane);
    if (any(finished)) {
      Mask restarted(false);
      for (std::size_t lane = 0; lane < kLanes; ++lane)
        if (finished.get(lane)) {
          results[lanes.candidate(lane)].steps = steps;
          finish(lane, steps);
          if (refill(lane)) restarted = restarted | lanes.only(lane);
        }
      rest_others(lanes.running());
      lanes.start(restarted);
      align(lanes.running());
      if (any(restarted)) evaluate_nodes();  // the others' derivatives come out the same
    }
  }
  return results;
}

}  // namespace quadtune
