#pragma once

// Percentiles of a sample, as Hansen's cmaes.m computes them (myprctile): the sorted values sit at
// percentiles 100 (i - 0.5) / N, linearly interpolated between and clamped at the ends. The median
// is the usual one.

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace quadtune {

inline double percentile(std::span<const double> sample, double p) {
  std::vector<double> values(sample.begin(), sample.end());
  std::sort(values.begin(), values.end());
  const double count = static_cast<double>(values.size());
  const double position = p / 100.0 * count - 0.5;  // index in the sorted values
  if (position <= 0.0) return values.front();
  if (position >= count - 1.0) return values.back();
  const std::size_t i = static_cast<std::size_t>(position);
  const double t = position - static_cast<double>(i);
  return values[i] + t * (values[i + 1] - values[i]);
}

inline double median(std::span<const double> sample) {
  return percentile(sample, 50.0);
}

}  // namespace quadtune
