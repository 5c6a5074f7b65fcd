#include "quadtune/optimizers/cmaes_termination.h"

#include <algorithm>
#include <cmath>

#include "quadtune/optimizers/order_statistics.h"

namespace quadtune {
namespace {

constexpr std::size_t kMaxHistory = 20000;
constexpr double kTolUpSigma = 1e20;

}  // namespace

CmaesTermination::CmaesTermination(const CmaesOptions& options, const CmaesParameters& parameters,
                                   double sigma0)
    : options_(options),
      n_(parameters.n),
      window_(10 + (30 * parameters.n + parameters.lambda - 1) / parameters.lambda),
      stagnation_minimum_(120 + 30 * parameters.n / parameters.lambda),
      sigma0_(sigma0) {}

std::string CmaesTermination::check(const CmaesState& state, std::span<const double> values) {
  best_.push_back(*std::min_element(values.begin(), values.end()));
  median_.push_back(median(values));
  if (best_.size() > kMaxHistory) {
    best_.erase(best_.begin());
    median_.erase(median_.begin());
  }
  std::string reason = check_steps(state);
  return reason.empty() ? check_values(values) : reason;
}

std::string CmaesTermination::check_values(std::span<const double> values) const {
  if (best_.size() >= window_) {
    const auto recent = std::span<const double>(best_).last(window_);
    const auto [low, high] = std::minmax_element(recent.begin(), recent.end());
    if (*low == *high) return "equalfunvalues";
    const auto [vlow, vhigh] = std::minmax_element(values.begin(), values.end());
    if (std::max(*high, *vhigh) - std::min(*low, *vlow) < options_.tolfun) return "tolfun";
  }
  const std::size_t generations = best_.size();
  const std::size_t length = std::min(
      kMaxHistory, std::max(stagnation_minimum_,
                            static_cast<std::size_t>(0.2 * static_cast<double>(generations))));
  if (generations >= length) {
    const std::size_t part = std::max<std::size_t>(1, length * 3 / 10);
    auto stalled = [&](const std::vector<double>& history) {
      const auto window = std::span<const double>(history).last(length);
      return median(window.last(part)) >= median(window.first(part));
    };
    if (stalled(best_) && stalled(median_)) return "stagnation";
  }
  return "";
}

std::string CmaesTermination::check_steps(const CmaesState& state) const {
  const std::vector<double>& eig = state.eigenvalues();
  const auto [low, high] = std::minmax_element(eig.begin(), eig.end());
  if (!(*low > 0.0) || !(*high <= options_.max_condition * *low)) return "condition";

  const double sigma = state.sigma();
  if (sigma * std::sqrt(*high) > kTolUpSigma * sigma0_) return "tolupsigma";
  bool small = true;
  for (std::size_t i = 0; i < n_ && small; ++i)
    small = sigma * std::abs(state.evolution_path()[i]) < options_.tolx &&
            sigma * std::sqrt(state.covariance(i)) < options_.tolx;
  if (small) return "tolx";

  const std::vector<double>& m = state.mean();
  const std::size_t axis = state.generation() % n_;
  bool moved = false;
  for (std::size_t i = 0; i < n_ && !moved; ++i)
    moved = m[i] + 0.1 * sigma * std::sqrt(eig[axis]) * state.eigenvector(i, axis) != m[i];
  if (!moved) return "noeffectaxis";
  for (std::size_t i = 0; i < n_; ++i)
    if (m[i] + 0.2 * sigma * std::sqrt(state.covariance(i)) == m[i]) return "noeffectcoord";
  return "";
}

}  // namespace quadtune
