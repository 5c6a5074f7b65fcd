#include "quadtune/optimizers/cmaes_boundary.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "quadtune/optimizers/order_statistics.h"

namespace quadtune {

double unit_repair(double x) {
  return std::clamp(x, 0.0, 1.0);
}

CmaesBoundaryPenalty::CmaesBoundaryPenalty(const CmaesParameters& parameters)
    : n_(parameters.n),
      mueff_(parameters.mueff),
      history_length_(20 + (3 * parameters.n + parameters.lambda - 1) / parameters.lambda),
      fit_spreads_{1.0},
      weights_(parameters.n, 0.0) {}

void CmaesBoundaryPenalty::adapt(std::span<const double> values, const CmaesState& state) {
  ++generation_;
  const double dim = static_cast<double>(n_);
  double mean_c = 0.0;
  for (std::size_t i = 0; i < n_; ++i) mean_c += state.covariance(i) / dim;
  const double sigma = state.sigma();

  // The fitness spread per unit of squared step, with cmaes.m's fallbacks.
  double spread =
      (percentile(values, 75.0) - percentile(values, 25.0)) / dim / mean_c / (sigma * sigma);
  if (!std::isfinite(spread)) {
    spread = *std::max_element(fit_spreads_.begin(), fit_spreads_.end());
  } else if (spread == 0.0) {
    double smallest = 0.0;
    for (double s : fit_spreads_)
      if (s > 0.0 && (smallest == 0.0 || s < smallest)) smallest = s;
    spread = smallest;
  } else if (!valid_spread_) {
    fit_spreads_.clear();
    valid_spread_ = true;
  }
  if (fit_spreads_.size() >= history_length_) fit_spreads_.erase(fit_spreads_.begin());
  fit_spreads_.push_back(spread);

  const std::vector<double>& m = state.mean();
  bool outside = false;
  for (double mi : m) outside = outside || unit_repair(mi) != mi;
  if (!outside) return;

  if (initial_phase_) {
    const double start = 2.0002 * median(fit_spreads_);
    for (std::size_t i = 0; i < n_; ++i) weights_[i] = start / (state.covariance(i) / mean_c);
    if (valid_spread_ && generation_ > 2) initial_phase_ = false;
  }
  const double threshold = 3.0 * std::max(1.0, std::sqrt(dim) / mueff_) * sigma;
  const double raise = std::pow(1.2, std::min(1.0, mueff_ / 10.0 / dim));
  for (std::size_t i = 0; i < n_; ++i) {
    const double distance = m[i] - unit_repair(m[i]);
    const double moving = m[i] - state.previous_mean()[i];
    const bool away = (distance > 0.0 && moving > 0.0) || (distance < 0.0 && moving < 0.0);
    if (away && std::abs(distance) > threshold * std::sqrt(state.covariance(i)))
      weights_[i] *= raise;
  }
}

double CmaesBoundaryPenalty::penalty(std::span<const double> x) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    const double d = unit_repair(x[i]) - x[i];
    sum += weights_[i] * d * d;
  }
  return sum;
}

}  // namespace quadtune
