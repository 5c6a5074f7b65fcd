#pragma once

// The success-history memory of SHADE and L-SHADE (R. Tanabe and A. Fukunaga, "Success-History
// Based Parameter Adaptation for Differential Evolution", CEC 2013; "Improving the Search
// Performance of SHADE Using Linear Population Size Reduction", CEC 2014, section III): H pairs
// (M_F, M_CR), all 0.5 at first. Each trial vector draws an entry r uniformly and
//
//   CR = randn(M_CR,r, 0.1) clipped to [0, 1], or 0 once M_CR,r is terminal;
//   F  = randc(M_F,r, 0.1), drawn again while F <= 0, and cut to 1 above 1.
//
// After a generation with successes (trials strictly better than their parents), entry k (cycling
// 0, 1, ..., H-1) becomes the weighted Lehmer means of the successful F and CR, weighted by the
// improvements |f(u) - f(x)|; M_CR,k becomes terminal (and stays so) when it was, or when every
// successful CR was 0 (L-SHADE's rule, which keeps CR at 0 for separable functions).

#include <cstddef>
#include <vector>

#include "quadtune/optimizers/random.h"

namespace quadtune {

class SuccessHistory {
 public:
  explicit SuccessHistory(std::size_t size);

  struct Parameters {
    double f;
    double cr;
  };
  Parameters draw(Random& random) const;
  void record_success(const Parameters& parameters, double improvement);
  // Updates the next entry from this generation's successes, if any, and forgets them.
  void end_generation();

  double f_memory(std::size_t i) const { return f_[i]; }
  // A negative value stands for the terminal value.
  double cr_memory(std::size_t i) const { return cr_[i]; }

 private:
  std::vector<double> f_, cr_;
  std::size_t next_ = 0;
  std::vector<double> success_f_, success_cr_, improvement_;
};

// sum w_k s_k^2 / sum w_k s_k with w_k = improvement_k / sum improvements.
double weighted_lehmer_mean(const std::vector<double>& values, const std::vector<double>& weights);

}  // namespace quadtune
