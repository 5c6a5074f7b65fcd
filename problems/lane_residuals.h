#pragma once

// The residual form in the SIMD lanes: a sample recorder for the batched drivers
// (LaneSamples, plant/lane_scheduler.h) that writes each lane's residual samples where its
// candidate's go, with the scalar path's arithmetic (FlightResidualLayout), so that a point's
// residuals are the same bits in any lane as on the scalar path (simulate_residuals).

#include <array>
#include <cstddef>
#include <span>

#include "quadtune/plant/lane_scheduler.h"
#include "quadtune/problems/quadrotor_residuals.h"

namespace quadtune {

// Where one candidate flight's residuals go: its first residual at data, residual i at
// data[i * stride], laid out and scaled by `layout`. No data: the flight's residuals are not
// wanted (the candidate's objective only).
struct ResidualSink {
  double* data = nullptr;
  std::size_t stride = 1;
  const FlightResidualLayout* layout = nullptr;
};

// Records the counted lanes' samples into sinks[candidate]. For a diverged flight the samples
// from its failing step on are left as they were, as on the scalar path.
//
// Each lane's addresses are worked out once per candidate it takes, not at every sample, and the
// residuals are scaled as whole batches with the layout the lanes share (a batch flies one
// problem, whose flights' layouts its points share): the batch's operations are the scalar
// path's, lane by lane. A lane whose layout is another's is scaled alone.
class LaneResidualRecorder {
 public:
  explicit LaneResidualRecorder(std::span<const ResidualSink> sinks) : sinks_(sinks) {}

  template <std::size_t kLanes, class Sample>
  void operator()(const LaneSamples<kLanes>& lanes, const Sample& sample) const {
    static_assert(kLanes <= kMaxLanes);
    const FlightResidualLayout* shared = nullptr;
    for (std::size_t lane = 0; lane < kLanes; ++lane)
      if (lanes.counted[lane]) {
        const LaneTarget& t = target(lane, lanes.candidate[lane]);
        if (!shared) shared = t.layout;
      }
    if (!shared) return;
    const std::span<const int> loops = shared->loops();
    // The samples as they are (for a lane with a layout of its own), and scaled by the shared one.
    alignas(64) std::array<std::array<double, kLanes>, kLoopCount> errors, scaled;
    for (std::size_t g = 0; g < loops.size(); ++g) {
      const auto& e = sample.control.error[loops[g]];
      e.store_aligned(errors[g].data());
      shared->error_residual(e).store_aligned(scaled[g].data());
    }
    alignas(64) std::array<std::array<double, kLanes>, 4> speeds, effort;
    bool with_effort = false;
    if constexpr (requires { sample.speeds; }) {
      with_effort = shared->has_effort();
      if (with_effort)
        for (std::size_t i = 0; i < 4; ++i) {
          sample.speeds[i].store_aligned(speeds[i].data());
          shared->effort_residual(sample.speeds[i]).store_aligned(effort[i].data());
        }
    }
    // Lane after lane: its sample's residuals, loop after loop (FlightResidualLayout's indices).
    for (std::size_t lane = 0; lane < kLanes; ++lane) {
      if (!lanes.counted[lane]) continue;
      const LaneTarget& t = targets_[lane];
      if (!t.data) continue;
      const std::size_t j = static_cast<std::size_t>(lanes.node[lane] - 1);
      double* const row = t.data + j * t.stride;
      double* const effort_row = t.data + 4 * j * t.stride;
      if (t.layout == shared) {
        for (std::size_t g = 0; g < loops.size(); ++g) row[t.error_offset[g]] = scaled[g][lane];
        if (with_effort)
          for (std::size_t i = 0; i < 4; ++i) effort_row[t.effort_offset[i]] = effort[i][lane];
      } else {
        for (std::size_t g = 0; g < loops.size(); ++g)
          row[t.error_offset[g]] = t.layout->error_residual(errors[g][lane]);
        if (with_effort)
          for (std::size_t i = 0; i < 4; ++i)
            effort_row[t.effort_offset[i]] = t.layout->effort_residual(speeds[i][lane]);
      }
    }
  }

 private:
  static constexpr std::size_t kMaxLanes = 16;

  // Where a lane's candidate's residuals go: sample j's of group g at
  // data + j * stride + error_offset[g], its effort residual of rotor i at
  // data + 4 j * stride + effort_offset[i] (FlightResidualLayout's indices times the stride).
  struct LaneTarget {
    std::size_t candidate = static_cast<std::size_t>(-1);
    double* data = nullptr;
    std::size_t stride = 1;
    const FlightResidualLayout* layout = nullptr;
    std::array<std::size_t, kLoopCount> error_offset{};
    std::array<std::size_t, 4> effort_offset{};
  };

  // The lane's target, worked out when it takes a new candidate.
  const LaneTarget& target(std::size_t lane, std::size_t candidate) const {
    LaneTarget& t = targets_[lane];
    if (t.candidate == candidate) return t;
    const ResidualSink& sink = sinks_[candidate];
    t.candidate = candidate;
    t.data = sink.data;
    t.stride = sink.stride;
    t.layout = sink.layout;
    if (!sink.layout) return t;  // no residuals wanted
    for (std::size_t g = 0; g < sink.layout->loops().size(); ++g)
      t.error_offset[g] = sink.layout->error_index(g, 0) * sink.stride;
    for (std::size_t i = 0; i < 4; ++i)
      t.effort_offset[i] = sink.layout->effort_index(0, i) * sink.stride;
    return t;
  }

  std::span<const ResidualSink> sinks_;
  mutable std::array<LaneTarget, kMaxLanes> targets_{};
};

}  // namespace quadtune
