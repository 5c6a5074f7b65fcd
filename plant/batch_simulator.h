#pragma once

// Runs one closed loop for several candidates at once, one per SIMD lane (DESIGN.md section 8):
// the same templated step as run_simulation (ClosedLoop::derivative, rk4_advance) with the scalar
// an xsimd::batch<double>, whose lanes never mix.
//
// Every lane advances the same RK4 steps. A lane whose state diverges (MODEL.md section 5) is
// frozen: its failing step is recorded, its later samples are not counted, and its state is put
// back at rest after every step, so that it does not carry infinities or NaNs from step to step;
// its result is already decided. The run stops early when every lane has diverged. Each lane's
// result is the one run_simulation gives for that lane's candidate, bit for bit, with the same
// failing step: the lanes run the scalar path's floating-point operations, sin and cos included
// (plant/sincos.h), whatever the lane count.

#include <array>
#include <cstddef>

#include "plant/simd.h"
#include "plant/simulator.h"

namespace quadtune {

// Lanes whose closed-loop state has diverged: a state not finite, or |phi| or |theta| beyond the
// divergence angle (has_diverged, lane by lane).
template <class State>
auto diverged_lanes(const State& y, double divergence_angle) {
  using Batch = typename State::value_type;
  auto diverged =
      (abs(y[kPhi]) > Batch(divergence_angle)) | (abs(y[kTheta]) > Batch(divergence_angle));
  for (const Batch& v : y) diverged = diverged | !isfinite(v);
  return diverged;
}

// run_simulation for Batch::size candidates at once: one result per lane. Nothing is recorded.
template <class Integrator>
auto run_batch_simulation(const Integrator& integrator, double divergence_angle) {
  using State = typename Integrator::State;
  using Batch = typename State::value_type;
  using Mask = typename Batch::batch_bool_type;
  constexpr std::size_t kLanes = Batch::size;
  constexpr int kTracked = Integrator::Loop::kTrackedCount;

  std::array<SimulationResult<double>, kLanes> results;
  results.fill(planned_result<double>(integrator));

  State y;
  y.fill(Batch(0.0));  // every state starts at zero (MODEL.md section 5)
  State k1;
  integrator.evaluate_node(0, y, k1);

  std::array<Batch, kTracked> sum_of_squares;
  sum_of_squares.fill(Batch(0.0));
  Mask running(true);  // the lanes that have not diverged
  for (long n = 0; n < integrator.steps(); ++n) {
    integrator.advance(n, y, k1);
    const Mask failed = running & diverged_lanes(y, divergence_angle);
    if (any(failed)) {
      for (std::size_t lane = 0; lane < kLanes; ++lane)
        if (failed.get(lane)) mark_diverged(results[lane], n, integrator.dt());
      running = running & !failed;
      if (none(running)) break;
    }
    // Frozen lanes restart from rest.
    if (!all(running))
      for (Batch& v : y) v = select(running, v, Batch(0.0));
    const auto evaluation = integrator.evaluate_node(n + 1, y, k1);
    // The sample at t_{n+1}, as in run_simulation; a frozen lane adds zero.
    for (int i = 0; i < kTracked; ++i) {
      const Batch& e = evaluation.control.error[i];
      sum_of_squares[i] = sum_of_squares[i] + select(running, e * e, Batch(0.0));
    }
  }

  for (std::size_t lane = 0; lane < kLanes; ++lane) {
    SimulationResult<double>& r = results[lane];
    if (!r.diverged) r.steps = integrator.steps();
    std::array<double, kTracked> lane_sums;
    for (int i = 0; i < kTracked; ++i) lane_sums[i] = sum_of_squares[i].get(lane);
    // A diverged run counts the samples before its failing step.
    set_rmse(r, lane_sums, r.diverged ? r.steps - 1 : r.steps);
  }
  return results;
}

}  // namespace quadtune
