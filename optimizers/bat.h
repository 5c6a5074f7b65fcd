#pragma once

// `bat`: the bat algorithm of X.-S. Yang, "A New Metaheuristic Bat-Inspired Algorithm", in
// Nature Inspired Cooperative Strategies for Optimization (NICSO 2010), Studies in Computational
// Intelligence 284, Springer, 2010, pp. 65-74.
//
// Each bat i has a position x_i (its accepted solution), a velocity v_i, a loudness A_i and a
// pulse rate r_i. In generation t = 1, 2, ... every bat proposes a candidate:
//
//   f_i = f_min + (f_max - f_min) beta,  beta ~ U(0, 1)
//   v_i <- v_i + (x_best - x_i) f_i      (attraction toward the best; see bat_update_velocity)
//   candidate = x_i + v_i
//   if rand > r_i: candidate = x_best + walk_scale * eps * mean(A) * (upper - lower),
//                  eps ~ U(-1, 1) per component (the local walk around the best)
//
// The paper's walk is x_old + eps mean(A); here it is scaled by walk_scale and the box width so
// that it means the same on every box. The candidate replaces x_i if it improves on bat i's own
// value and rand < A_i (the paper's pseudo-code compares with f(x_best) instead; comparing with
// the bat's own value is the common reading, and Yang's demo code's); then A_i <- alpha A_i and
// r_i <- r0 (1 - exp(-gamma t)). x_best is the best point evaluated so far, accepted or not.
//
// Defaults are the paper's and its reference code's: alpha = gamma = 0.9, frequencies in [0, 2],
// loudness A0 = 1 (the paper allows [1, 2]; at 1, the first improvement of a bat is accepted
// with probability 1), pulse rate r0 = 0.5 (the paper allows [0, 1]). Velocities start at zero,
// positions uniform in the box.
//
// Deviations forced by batch evaluation: all candidates of a generation are formed from the best
// of the previous generations and evaluated as one batch (a synchronous bat algorithm; the
// paper's loop updates x_best bat by bat).
//
// Bounds: a candidate x_i + v_i that leaves the box is clamped to it and the offending component
// of v_i is zeroed (move_within_box in optimizers/population.h); a local walk is clamped to the
// box. Every evaluated point lies inside the box.

#include <cstddef>
#include <span>
#include <string>

#include "quadtune/optimizers/optimizer.h"

namespace quadtune {

struct BatOptions {
  std::size_t population = 20;
  double f_min = 0.0;        // lowest frequency
  double f_max = 2.0;        // highest frequency
  double alpha = 0.9;        // loudness decay, A <- alpha A on acceptance
  double gamma = 0.9;        // pulse rate growth, r = r0 (1 - exp(-gamma t))
  double loudness = 1.0;     // initial loudness A0
  double pulse_rate = 0.5;   // r0, the initial and limiting pulse rate
  double walk_scale = 0.01;  // local walk step, as a fraction of the box times mean loudness

  template <class Visitor>
  void visit(Visitor& v) {
    v("population", population, "number of bats");
    v("f_min", f_min, "lowest frequency f_min, at least 0");
    v("f_max", f_max, "highest frequency f_max, above 0 and at least f_min");
    v("alpha", alpha, "loudness decay on acceptance, A <- alpha A, in (0, 1]");
    v("gamma", gamma, "pulse rate growth, r = r0 (1 - exp(-gamma t)), above 0");
    v("loudness", loudness, "initial loudness A0, above 0");
    v("pulse_rate", pulse_rate, "initial and limiting pulse rate r0, in [0, 1]");
    v("walk_scale", walk_scale, "local walk around the best: scale * mean(A) * box width");
  }
  std::string validate() const;
};

// One bat's velocity update, in place: v <- v + (best - x) frequency. It attracts the bat toward
// the best. Eq. (2) of the paper is widely reproduced, and implemented in many public codes, as
// v <- v + (x - best) frequency, which with a non-negative frequency repels every bat from the
// best instead.
void bat_update_velocity(std::span<double> velocity, std::span<const double> position,
                         std::span<const double> best, double frequency);

class BatAlgorithm {
 public:
  static constexpr const char* kName = "bat";
  static constexpr const char* kDescription =
      "bat algorithm: frequency-tuned attraction plus loudness-gated local walk (Yang 2010)";
  using Options = BatOptions;

  explicit BatAlgorithm(const Options& options) : options_(options) {}
  const Options& options() const { return options_; }
  Outcome run(Context& context) const;

 private:
  Options options_;
};

}  // namespace quadtune
