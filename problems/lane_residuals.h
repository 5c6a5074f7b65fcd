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
class LaneResidualRecorder {
 public:
  explicit LaneResidualRecorder(std::span<const ResidualSink> sinks) : sinks_(sinks) {}

  template <std::size_t kLanes, class Sample>
  void operator()(const LaneSamples<kLanes>& lanes, const Sample& sample) const {
    // Every candidate's layout has the same loops: the batch flies one problem.
    const FlightResidualLayout* any = nullptr;
    for (std::size_t lane = 0; lane < kLanes && !any; ++lane)
      if (lanes.counted[lane]) any = sinks_[lanes.candidate[lane]].layout;
    if (!any) return;
    const std::span<const int> loops = any->loops();
    std::array<std::array<double, kLanes>, kLoopCount> errors;  // loops.size() <= kLoopCount
    for (std::size_t g = 0; g < loops.size(); ++g)
      sample.control.error[loops[g]].store_unaligned(errors[g].data());
    std::array<std::array<double, kLanes>, 4> speeds;
    bool effort = false;
    if constexpr (requires { sample.speeds; }) {
      effort = any->has_effort();
      if (effort)
        for (std::size_t i = 0; i < 4; ++i) sample.speeds[i].store_unaligned(speeds[i].data());
    }
    // Lane after lane: its sample's residuals, loop after loop (FlightResidualLayout's indices).
    for (std::size_t lane = 0; lane < kLanes; ++lane) {
      if (!lanes.counted[lane]) continue;
      const ResidualSink& sink = sinks_[lanes.candidate[lane]];
      if (!sink.data) continue;
      const FlightResidualLayout& layout = *sink.layout;
      const std::size_t j = static_cast<std::size_t>(lanes.node[lane] - 1);
      for (std::size_t g = 0; g < loops.size(); ++g)
        sink.data[layout.error_index(g, j) * sink.stride] = layout.error_residual(errors[g][lane]);
      if (effort)
        for (std::size_t i = 0; i < 4; ++i)
          sink.data[layout.effort_index(j, i) * sink.stride] =
              layout.effort_residual(speeds[i][lane]);
    }
  }

 private:
  std::span<const ResidualSink> sinks_;
};

}  // namespace quadtune
