#pragma once

// `fpa-yang`: X.-S. Yang's canonical flower pollination algorithm (X.-S. Yang, "Flower
// pollination algorithm for global optimization", Unconventional Computation and Natural
// Computation (UCNC 2012), LNCS 7445, pp. 240-249), with the defaults of Yang's reference MATLAB
// code (fpa_demo.m, revised Sept 2012: para = [20 0.8]): n = 20, p = 0.8, and Mantegna Lévy
// steps with lambda = 1.5 scaled by 0.01 (`L = 0.01*step`). For each flower i, each generation:
//
//   global, with probability p:  x_i + gamma L (g* - x_i),
//       L a Mantegna Lévy step per coordinate (optimizers/levy.h), symmetric, so the flower moves
//       along g* - x_i in either direction; g* the best flower; gamma = 0.01 as in the code;
//   local, otherwise:            x_i + eps (x_j - x_k),   eps ~ U(0, 1), one draw per candidate,
//       j and k two distinct random flowers, either of which may be i (the reference code takes
//       the first two entries of randperm(n)).
//
// The switch follows the paper's pseudocode (global when rand < p). The reference code tests
// rand > p instead, which with p = 0.8 makes the local move the frequent one (20% global); it
// writes the global step as L (x_i - g*), the same in distribution since L is symmetric; and it
// starts the local move from the previous candidate S(i) rather than from x_i. The switch and the
// local move's start are not copied here.
//
// Selection is greedy, as in the reference code: a candidate replaces flower i when it is no
// worse (Fnew <= Fitness(i)). Bounds: each candidate is clamped into the box (the reference
// code's simplebounds). The loop is shared with fpa (optimizers/pollination.h); the best flower
// is updated once per generation, where the reference code updates it after every evaluation.

#include <cstddef>
#include <span>
#include <string>

#include "quadtune/optimizers/optimizer.h"
#include "quadtune/optimizers/pollination.h"

namespace quadtune {

struct FpaYangOptions {
  std::size_t population = 20;
  double switch_probability = 0.8;
  double lambda = 1.5;
  double gamma = 0.01;

  template <class Visitor>
  void visit(Visitor& v) {
    v("population", population, "number of flowers n (at least 2)");
    v("switch_probability", switch_probability, "p: probability of the global (Lévy) move");
    v("lambda", lambda, "Lévy index of the global move's steps, in (0, 2)");
    v("gamma", gamma, "step scale of the global move");
  }
  std::string validate() const {
    return validate_pollination_options(population, 2, switch_probability, lambda, gamma);
  }
};

class FpaYang {
 public:
  static constexpr const char* kName = "fpa-yang";
  static constexpr const char* kDescription =
      "Yang's canonical flower pollination algorithm (UCNC 2012)";
  using Options = FpaYangOptions;

  explicit FpaYang(const Options& options);
  const Options& options() const { return options_; }
  Outcome run(Context& context) const;

  // Writes flower i's candidate, before clamping, given the index of the best flower. Public so
  // that the moves can be tested.
  void propose(Context& context, const Population& flowers, std::size_t best, std::size_t i,
               std::span<double> candidate) const;

 private:
  Options options_;
  double sigma_;  // Mantegna's sigma_u for options_.lambda
};

}  // namespace quadtune
