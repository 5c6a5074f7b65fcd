#pragma once

// Shared pieces of the population methods: a population stored as one contiguous block (so a
// generation is evaluated as one batch), uniform sampling, and the bound handling they share.

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "optimizers/context.h"

namespace quadtune {

class Population {
 public:
  Population(std::size_t size, std::size_t dimension)
      : dimension_(dimension), coordinates_(size * dimension), values_(size) {}

  std::size_t size() const { return values_.size(); }
  std::size_t dimension() const { return dimension_; }
  std::span<double> point(std::size_t i) {
    return {coordinates_.data() + i * dimension_, dimension_};
  }
  std::span<const double> point(std::size_t i) const {
    return {coordinates_.data() + i * dimension_, dimension_};
  }
  double& value(std::size_t i) { return values_[i]; }
  double value(std::size_t i) const { return values_[i]; }
  std::size_t best() const {
    return static_cast<std::size_t>(std::min_element(values_.begin(), values_.end()) -
                                    values_.begin());
  }

  // Evaluates every point as one batch through the context (which may throw BudgetExhausted).
  void evaluate(Context& context) { context.evaluate(PointSet{coordinates_, dimension_}, values_); }

 private:
  std::size_t dimension_;
  std::vector<double> coordinates_;
  std::vector<double> values_;
};

// Fills x with a point drawn uniformly in the box.
inline void sample_uniform(Context& context, std::span<double> x) {
  for (std::size_t j = 0; j < x.size(); ++j)
    x[j] = context.random().uniform(context.lower()[j], context.upper()[j]);
}

// Clamps x into the box, coordinate by coordinate.
inline void clamp_to_box(const Context& context, std::span<double> x) {
  for (std::size_t j = 0; j < x.size(); ++j)
    x[j] = std::clamp(x[j], context.lower()[j], context.upper()[j]);
}

}  // namespace quadtune
