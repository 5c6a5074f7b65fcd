#pragma once

// `fpa`: the flower pollination algorithm exactly as the seed paper prints it (H.-E. Glida,
// L. Abdou, A. Chelihi, "Tuning decentralized PID controller for a quadrotor using flower
// pollination algorithm", section III.B, eq. 18-26; settings from its section IV: n = 10,
// P = 0.08, lambda = 1.5, step size 0.01). For each flower i, each generation:
//
//   global (eq. 18), when rand(0,1) > P:  x_i + gamma L (x_best - x_r),
//       L a Mantegna Lévy step drawn per coordinate (eq. 21-23, see optimizers/levy.h),
//       r a random flower other than i;
//   local (eq. 24-25), otherwise:         x_best + beta (x_p - x_q),   beta = U(0,1) (1 - F),
//       beta one draw per candidate, p and q two distinct random flowers, both other than i
//       (the convention of differential evolution's DE/best/1, which this move is).
//
// As printed, eq. 26 takes the global move when rand > P, so with P = 0.08 the global move is
// taken 92% of the time, although the paper's text says the switch is "slightly biased toward
// local pollination" (Yang's FPA, `fpa-yang`, is the other way round: global with probability
// p = 0.8; the "rand > P" test is that of Yang's reference code, whose p = 0.8 then gives 20%
// global moves). Kept as printed. The paper never defines the flower-constancy factor F of eq. 25;
// it is the option flower_constancy, 0 by default (beta uniform in [0, 1)). The paper calls the
// step scale gamma in eq. 18 and alpha in section IV.
//
// Selection ("the selection of the best current global depends on the fitness"), which the paper
// does not spell out, is greedy: a candidate replaces flower i when it is no worse
// (f_candidate <= f_i, as in Yang's reference code). Bounds: each candidate is clamped into the
// box. The loop is shared with fpa-yang (optimizers/pollination.h).

#include <cstddef>
#include <span>
#include <string>

#include "quadtune/optimizers/optimizer.h"
#include "quadtune/optimizers/pollination.h"

namespace quadtune {

struct FpaOptions {
  std::size_t population = 10;
  double switch_probability = 0.08;
  double lambda = 1.5;
  double gamma = 0.01;
  double flower_constancy = 0.0;

  template <class Visitor>
  void visit(Visitor& v) {
    v("population", population, "number of flowers n (at least 3)");
    v("switch_probability", switch_probability,
      "P of eq. 26: global move when rand > P, local otherwise");
    v("lambda", lambda, "Lévy index of the global move's steps, in (0, 2)");
    v("gamma", gamma, "step scale of the global move, eq. 18 (alpha in the paper's section IV)");
    v("flower_constancy", flower_constancy,
      "F of eq. 25 in [0, 1], undefined in the paper: beta = U(0,1) (1 - F)");
  }
  std::string validate() const {
    if (std::string error =
            validate_pollination_options(population, 3, switch_probability, lambda, gamma);
        !error.empty())
      return error;
    if (!(flower_constancy >= 0.0 && flower_constancy <= 1.0))
      return "flower_constancy must be in [0, 1]";
    return "";
  }
};

class Fpa {
 public:
  static constexpr const char* kName = "fpa";
  static constexpr const char* kDescription =
      "flower pollination as printed in the seed paper (Glida, Abdou, Chelihi; eq. 18-26)";
  using Options = FpaOptions;

  explicit Fpa(const Options& options);
  const Options& options() const { return options_; }
  Outcome run(Context& context) const;

  // Writes flower i's candidate (eq. 18 or 24-25, chosen by eq. 26), before clamping, given the
  // index of the best flower. Public so that the moves can be tested.
  void propose(Context& context, const Population& flowers, std::size_t best, std::size_t i,
               std::span<double> candidate) const;

 private:
  Options options_;
  double sigma_;  // Mantegna's sigma_u for options_.lambda
};

}  // namespace quadtune
