#pragma once

// Box constraints for CMA-ES by repair and penalty, as N. Hansen, S. P. N. Niederberger,
// L. Guzzella and P. Koumoutsakos, "A Method for Handling Uncertainty in Evolutionary Optimization
// With an Application to Feedback Control of Combustion", IEEE Trans. Evolutionary Computation
// 13(1):180-197, 2009 (section IV-B, "Boundary handling") give it, and as Hansen's reference
// implementation cmaes.m (version 3.61) does it:
//
//  - each sample x is repaired to its projection x_b onto the box, and f(x_b) is what is
//    evaluated (so every evaluated point lies in the box);
//  - selection ranks f(x_b) + sum_i gamma_i (x_b,i - x_i)^2, the unrepaired x entering the update;
//  - the weights gamma_i are 0 until the mean first leaves the box; then (and until the third
//    generation with a sensible fitness spread) they are set to 2 delta_fit / (C_ii / mean C_jj),
//    delta_fit the median over the last 20 + 3n/lambda generations of the interquartile range of
//    the values divided by n mean(C_jj) sigma^2;
//  - a coordinate where the mean lies outside the box by more than 3 max(1, sqrt(n) / mueff)
//    sigma sqrt(C_ii), and still moving away, has its weight raised by 1.2^min(1, mueff / (10 n)).
//
// It works in the box scaled to [0, 1]^n, where `cmaes` runs.

#include <cstddef>
#include <span>
#include <vector>

#include "quadtune/optimizers/cmaes_state.h"

namespace quadtune {

class CmaesBoundaryPenalty {
 public:
  explicit CmaesBoundaryPenalty(const CmaesParameters& parameters);

  // Once per generation, before selection, from its raw values and the state that sampled it.
  void adapt(std::span<const double> values, const CmaesState& state);
  // The penalty of x, which is repaired to its projection onto [0, 1]^n.
  double penalty(std::span<const double> x) const;

  const std::vector<double>& weights() const { return weights_; }

 private:
  std::size_t n_;
  double mueff_;
  std::size_t history_length_;       // 20 + 3 n / lambda, at least
  std::vector<double> fit_spreads_;  // delta_fit per generation, the newest last
  std::vector<double> weights_;
  bool initial_phase_ = true;
  bool valid_spread_ = false;
  std::size_t generation_ = 0;
};

// x projected onto [0, 1]^n.
double unit_repair(double x);

}  // namespace quadtune
