#pragma once

// Shared pieces of the population methods: a population stored as one contiguous block (so a
// generation is evaluated as one batch), uniform sampling, and the bound handling they share.

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "quadtune/optimizers/context.h"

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

// One vector of `dimension` numbers per member, stored as one block and zero to start (a swarm's
// velocities).
class MemberVectors {
 public:
  MemberVectors(std::size_t size, std::size_t dimension)
      : dimension_(dimension), data_(size * dimension, 0.0) {}
  std::span<double> operator[](std::size_t i) {
    return {data_.data() + i * dimension_, dimension_};
  }

 private:
  std::size_t dimension_;
  std::vector<double> data_;
};

// Fills x with a point drawn uniformly in the box (of a Context or a MultiObjectiveContext).
template <class AnyContext>
void sample_uniform(AnyContext& context, std::span<double> x) {
  for (std::size_t j = 0; j < x.size(); ++j)
    x[j] = context.random().uniform(context.lower()[j], context.upper()[j]);
}

// Clamps x into the box, coordinate by coordinate.
inline void clamp_to_box(const Context& context, std::span<double> x) {
  for (std::size_t j = 0; j < x.size(); ++j)
    x[j] = std::clamp(x[j], context.lower()[j], context.upper()[j]);
}

// Fills every point of the population uniformly in the box.
inline void sample_uniform(Context& context, Population& population) {
  for (std::size_t i = 0; i < population.size(); ++i) sample_uniform(context, population.point(i));
}

// The box's width in each coordinate, upper - lower.
inline std::vector<double> box_widths(const Context& context) {
  std::vector<double> width(context.dimension());
  for (std::size_t j = 0; j < width.size(); ++j) width[j] = context.upper()[j] - context.lower()[j];
  return width;
}

// Moves x by the velocity v, x <- x + v, and handles the bounds by "absorbing walls" (Robinson &
// Rahmat-Samii, IEEE Trans. Antennas Propag. 52(2), 2004): a coordinate that leaves the box is
// clamped to the bound it crossed and that component of v is zeroed, so the next step does not
// push straight back out.
inline void move_within_box(std::span<double> x, std::span<double> v, std::span<const double> lower,
                            std::span<const double> upper) {
  for (std::size_t j = 0; j < x.size(); ++j) {
    x[j] += v[j];
    if (x[j] < lower[j] || x[j] > upper[j]) {
      x[j] = std::clamp(x[j], lower[j], upper[j]);
      v[j] = 0.0;
    }
  }
}

}  // namespace quadtune
