#include "quadtune/problems/flight_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace quadtune {

StepResponse step_response(std::span<const double> t, std::span<const double> y, double start,
                           double target) {
  StepResponse r;
  const double step = target - start;
  if (step == 0.0 || y.empty()) return r;
  const double size = std::abs(step), direction = step > 0.0 ? 1.0 : -1.0;
  double peak = 0.0;
  for (double v : y) peak = std::max(peak, direction * (v - target));
  r.overshoot_percent = peak / size * 100.0;

  // The first sample at or past a fraction of the step.
  auto first_past = [&](double fraction) -> std::optional<double> {
    for (std::size_t k = 0; k < y.size(); ++k)
      if (direction * (y[k] - start) >= fraction * size) return t[k];
    return std::nullopt;
  };
  const std::optional<double> t10 = first_past(0.1), t90 = first_past(0.9);
  if (t10 && t90) r.rise_time = *t90 - *t10;

  std::size_t settled = y.size();  // the first sample of the final run within the band
  while (settled > 0 && std::abs(y[settled - 1] - target) <= 0.02 * size) --settled;
  if (settled < y.size()) r.settling_time = t[settled];
  return r;
}

}  // namespace quadtune
