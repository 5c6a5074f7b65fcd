#pragma once

// `cmaes`: the (mu/mu_w, lambda)-CMA-ES of N. Hansen, "The CMA Evolution Strategy: A Tutorial",
// arXiv:1604.00772, 2016, with its default parameters and CSA (optimizers/cmaes_state.h), or with
// covariance=diagonal sep-CMA-ES (Ros & Hansen 2008).
//
// The search runs in the box scaled to [0, 1]^n: sigma0 is a fraction of every coordinate's range,
// and C = I at the start is the box's own shape. Each run starts from a mean drawn uniformly in the
// box. A whole generation of lambda points is evaluated as one batch (the batch objective).
//
// Bounds: Hansen's repair and penalty (optimizers/cmaes_boundary.h): every evaluated point is the
// sample's projection onto the box, and selection adds a penalty on the repair distance.
//
// Restarts, when a run meets one of the criteria of optimizers/cmaes_termination.h:
//   none   the optimization ends there, as converged;
//   ipop   a new run with lambda multiplied by population_increase (A. Auger and N. Hansen, "A
//          Restart CMA Evolution Strategy With Increasing Population Size", CEC 2005);
//   bipop  N. Hansen, "Benchmarking a BI-Population CMA-ES on the BBOB-2009 Function Testbed",
//          GECCO 2009 workshops: after the first run (default lambda and sigma0, counted in the
//          large regime) and one large restart, a run is from the small regime whenever it has
//          spent fewer evaluations than the large one: lambda_s = floor(lambda_def (lambda_l /
//          (2 lambda_def))^(u^2)), sigma_s = sigma0 10^(-2 u'), u and u' uniform in [0, 1),
//          lambda_l the last large population; otherwise a large run with lambda_l multiplied by
//          population_increase and sigma0.
// With restarts it runs until the budget is spent.

#include <string>

#include "quadtune/optimizers/cmaes_options.h"
#include "quadtune/optimizers/optimizer.h"

namespace quadtune {

class Cmaes {
 public:
  static constexpr const char* kName = "cmaes";
  static constexpr const char* kDescription =
      "CMA-ES, Hansen's defaults and CSA, IPOP/BIPOP restarts, full or diagonal covariance "
      "(Hansen 2016; Auger & Hansen 2005)";
  using Options = CmaesOptions;

  explicit Cmaes(const Options& options) : options_(options) {}
  const Options& options() const { return options_; }
  Outcome run(Context& context) const;

 private:
  // One run from a uniform random mean with population lambda and step sigma: the criterion
  // that ended it.
  std::string run_once(Context& context, std::size_t lambda, double sigma) const;

  Options options_;
};

}  // namespace quadtune
