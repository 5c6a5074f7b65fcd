#pragma once

// Classical fixed-step RK4 (docs/model.md section 5).

#include <array>
#include <cstddef>

namespace quadtune {

// RK4 stages inside one step. Stage 0 is the start of the step, and the end of the previous one.
enum Rk4Stage : int { kStageStart = 0, kStageHalfA = 1, kStageHalfB = 2, kStageEnd = 3 };

// Advances y by one step of dt. `k1` must hold the derivative at the start of the step: the
// caller evaluates it, because the fitness samples the controller at every state reached and that
// same evaluation starts the next step, so each step costs four right-hand sides, not five.
// `rhs(stage, y_stage, k)` evaluates the derivative at stage 1, 2 or 3.
template <class T, std::size_t N, class StageRhs>
void rk4_advance(std::array<T, N>& y, const std::array<T, N>& k1, double dt, StageRhs&& rhs) {
  const double half_dt = 0.5 * dt;
  const double sixth_dt = dt / 6.0;
  std::array<T, N> k2, k3, k4, stage;
  for (std::size_t i = 0; i < N; ++i) stage[i] = y[i] + k1[i] * half_dt;
  rhs(kStageHalfA, stage, k2);
  for (std::size_t i = 0; i < N; ++i) stage[i] = y[i] + k2[i] * half_dt;
  rhs(kStageHalfB, stage, k3);
  for (std::size_t i = 0; i < N; ++i) stage[i] = y[i] + k3[i] * dt;
  rhs(kStageEnd, stage, k4);
  for (std::size_t i = 0; i < N; ++i)
    y[i] = y[i] + (k1[i] + (k2[i] + k3[i]) * 2.0 + k4[i]) * sixth_dt;
}

// Time of a stage of step n: t_n, t_n + dt/2, t_n + dt/2, t_{n+1}. Computed from the step index,
// not accumulated, so the switching times of the trajectories fall where they should.
inline double rk4_stage_time(long step, int stage, double dt) {
  switch (stage) {
    case kStageStart:
      return static_cast<double>(step) * dt;
    case kStageEnd:
      return static_cast<double>(step + 1) * dt;
    default:
      return (static_cast<double>(step) + 0.5) * dt;
  }
}

}  // namespace quadtune
