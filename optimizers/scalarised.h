#pragma once

// `scalarised:<optimizer>`: any single-objective optimizer on a multi-objective problem, run on a
// sequence of scalarised problems with random weight vectors (ParEGO's scheme: J. Knowles,
// "ParEGO: a hybrid algorithm with on-line landscape approximation for expensive multiobjective
// optimization problems", IEEE TEVC 10(1), 2006). It is the baseline that lets every existing
// optimizer be compared on a front: each of its points enters the run's archive, so its front is
// the non-dominated set of everything the single-objective runs evaluated.
//
// The budget B is cut into runs of ceil(B / weight_vectors) evaluations (the last one what is
// left; a run that stops by itself early leaves its rest to the next). Each run draws a weight
// vector uniformly on the simplex from the run's generator (w_1 ~ U[0, 1), w_2 = 1 - w_1 for two
// objectives), and a seed for the inner optimizer, and minimises
//
//   tchebycheff:   max_k w_k f'_k + rho sum_k w_k f'_k   (augmented Tchebycheff, ParEGO's)
//   weighted_sum:  sum_k w_k f'_k                        (finds only the convex part of a front)
//
// with f' the objectives normalised by the problem's hypervolume reference (ideal 0, nadir 1), or
// the objectives as they are where the problem has none. The inner optimizer's own options are
// set as this one's: `--option scalarised:cmaes.population=20`; the three of its own are below.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "quadtune/optimizers/optimizer.h"
#include "quadtune/optimizers/registry.h"

namespace quadtune {

struct ScalarisedOptions {
  std::size_t weight_vectors = 10;
  std::string scalarisation = "tchebycheff";
  double rho = 0.05;

  template <class Visitor>
  void visit(Visitor& v) {
    v("weight_vectors", weight_vectors,
      "weight vectors per budget: each runs the inner optimizer on ceil(budget / this) "
      "evaluations");
    v("scalarisation", scalarisation, "tchebycheff (augmented, ParEGO's) or weighted_sum");
    v("rho", rho, "the augmented Tchebycheff's weight of the weighted sum, in [0, 1]");
  }
  std::string validate() const;
};

class Scalarised {
 public:
  static constexpr const char* kPrefix = "scalarised:";
  static constexpr const char* kName = "scalarised:<optimizer>";
  static constexpr const char* kDescription =
      "the baseline: any single-objective optimizer on random weight vectors, augmented "
      "Tchebycheff (Knowles 2006)";
  using Options = ScalarisedOptions;

  Scalarised(Optimizer inner, const Options& options)
      : inner_(std::move(inner)), options_(options) {}

  std::string name() const { return kPrefix + inner_.name(); }
  const Options& options() const { return options_; }
  // Its own options, then the inner optimizer's resolved ones.
  nlohmann::ordered_json options_json() const;
  std::string check(const MultiObjectiveProblem& problem) const;
  Outcome run(MultiObjectiveContext& context) const;

  // scalarised:<inner>: the assignments of this optimizer's own keys configure it, the others the
  // inner optimizer, made by `registry`. Throws std::invalid_argument for an unknown or
  // multi-objective inner optimizer, or a bad option.
  static Optimizer make(const OptimizerRegistry& registry, std::string_view inner,
                        std::span<const OptionAssignment> assignments);

 private:
  Optimizer inner_;
  Options options_;
};

}  // namespace quadtune
