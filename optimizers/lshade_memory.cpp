#include "quadtune/optimizers/lshade_memory.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace quadtune {
namespace {

constexpr double kTerminal = -1.0;
constexpr double kScale = 0.1;  // of both the normal and the Cauchy draws

}  // namespace

double weighted_lehmer_mean(const std::vector<double>& values, const std::vector<double>& weights) {
  double squares = 0.0, sum = 0.0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    squares += weights[k] * values[k] * values[k];
    sum += weights[k] * values[k];
  }
  return sum > 0.0 ? squares / sum : 0.0;
}

SuccessHistory::SuccessHistory(std::size_t size) : f_(size, 0.5), cr_(size, 0.5) {}

SuccessHistory::Parameters SuccessHistory::draw(Random& random) const {
  const std::size_t r = random.index(f_.size());
  Parameters p;
  p.cr = cr_[r] == kTerminal ? 0.0 : std::clamp(random.normal(cr_[r], kScale), 0.0, 1.0);
  do p.f = f_[r] + kScale * std::tan(std::numbers::pi * (random.uniform() - 0.5));
  while (!(p.f > 0.0));
  p.f = std::min(p.f, 1.0);
  return p;
}

void SuccessHistory::record_success(const Parameters& parameters, double improvement) {
  success_f_.push_back(parameters.f);
  success_cr_.push_back(parameters.cr);
  improvement_.push_back(improvement);
}

void SuccessHistory::end_generation() {
  if (success_f_.empty()) return;
  // Infinite improvements (a parent at +inf) weigh equally among themselves, the others nothing.
  std::vector<double> weights = improvement_;
  const bool infinite =
      std::any_of(weights.begin(), weights.end(), [](double w) { return std::isinf(w); });
  for (double& w : weights) w = infinite ? (std::isinf(w) ? 1.0 : 0.0) : w;
  double total = 0.0;
  for (double w : weights) total += w;
  for (double& w : weights) w = total > 0.0 ? w / total : 1.0 / static_cast<double>(weights.size());

  f_[next_] = weighted_lehmer_mean(success_f_, weights);
  const double largest_cr = *std::max_element(success_cr_.begin(), success_cr_.end());
  cr_[next_] = cr_[next_] == kTerminal || largest_cr == 0.0
                   ? kTerminal
                   : weighted_lehmer_mean(success_cr_, weights);
  next_ = (next_ + 1) % f_.size();
  success_f_.clear();
  success_cr_.clear();
  improvement_.clear();
}

}  // namespace quadtune
