#pragma once

// The step-response metrics of docs/model.md section 9.6, per channel against the raw target:
// overshoot (% of the step), rise time (from the first sample at or past 10 % of the step to the
// first at or past 90 %, no interpolation) and settling time (the time of the first sample from
// which every later sample lies within 2 % of the step). Effort and saturation come with the run
// itself (SimulationResult, plant/flight_simulator.h).

#include <optional>
#include <span>

namespace quadtune {

struct StepResponse {
  std::optional<double> overshoot_percent;  // none for a step of zero size
  std::optional<double> rise_time;          // none unless both 10 % and 90 % were reached
  std::optional<double> settling_time;      // none unless the last sample is within 2 %
};

// The metrics of samples y at times t (the same size) for a step from `start` to `target`.
StepResponse step_response(std::span<const double> t, std::span<const double> y, double start,
                           double target);

}  // namespace quadtune
