#pragma once

// `lshade`: L-SHADE, R. Tanabe and A. Fukunaga, "Improving the Search Performance of SHADE Using
// Linear Population Size Reduction", IEEE CEC 2014, pp. 1658-1665 (the CEC 2014 competition's
// winner), with the paper's parameters: N_init = round(18 D), N_min = 4, H = 6, archive rate 2.6,
// p = 0.11.
//
//  - current-to-pbest/1/bin with an external archive (JADE, J. Zhang and A. C. Sanderson, IEEE
//    Trans. Evol. Comput. 13(5), 2009): v = x_i + F (x_pbest - x_i) + F (x_r1 - x_r2), x_pbest
//    drawn from the best max(2, round(p N)) members, x_r1 from the population (r1 != i) and x_r2
//    from the population and the archive together (r2 != i, r1); binomial crossover with CR and
//    one coordinate j_rand always from v.
//  - F and CR from the success-history memory (optimizers/lshade_memory.h).
//  - Bounds: a coordinate of the trial outside the box is set to the midpoint between the bound
//    and the parent's coordinate (the repair of Tanabe and Fukunaga's code, after JADE), so every
//    evaluated point lies in the box.
//  - Selection: the trial replaces its parent when it is no worse; a parent beaten strictly goes to
//    the archive (a random archive member is replaced once it holds round(2.6 N)), and its F, CR
//    and improvement are a success.
//  - Linear population size reduction: after each generation, N = round(N_init + (N_min - N_init)
//    NFE / MAX_NFE), NFE the evaluations spent and MAX_NFE the run's budget (Context::budget()),
//    so the schedule is exactly the budget's; the worst members are removed, and the archive is cut
//    (randomly) to its new capacity.
//
// Each generation's trials are evaluated as one batch. It runs until the budget is spent.

#include <cstddef>
#include <string>

#include "quadtune/optimizers/optimizer.h"

namespace quadtune {

struct LshadeOptions {
  double population_factor = 18.0;  // r^N_init: N_init = round(population_factor * D)
  std::size_t min_population = 4;   // N_min
  std::size_t memory_size = 6;      // H
  double archive_rate = 2.6;        // r^arc: the archive holds round(archive_rate * N)
  double pbest_rate = 0.11;         // p

  template <class Visitor>
  void visit(Visitor& v) {
    v("population_factor", population_factor,
      "initial population per dimension: N_init = round(population_factor * D)");
    v("min_population", min_population, "final population N_min, reached as the budget ends");
    v("memory_size", memory_size, "entries H of the success-history memory of F and CR");
    v("archive_rate", archive_rate, "archive capacity per member of the population");
    v("pbest_rate", pbest_rate, "p: x_pbest is drawn from the best max(2, round(p N))");
  }
  std::string validate() const;
};

class Lshade {
 public:
  static constexpr const char* kName = "lshade";
  static constexpr const char* kDescription =
      "L-SHADE: success-history DE with linear population size reduction over the budget "
      "(Tanabe & Fukunaga 2014)";
  using Options = LshadeOptions;

  explicit Lshade(const Options& options) : options_(options) {}
  const Options& options() const { return options_; }
  Outcome run(Context& context) const;

 private:
  Options options_;
};

}  // namespace quadtune
