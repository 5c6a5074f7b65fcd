#include "quadtune/optimizers/cmaes.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "quadtune/optimizers/cmaes_boundary.h"
#include "quadtune/optimizers/cmaes_state.h"
#include "quadtune/optimizers/cmaes_termination.h"
#include "quadtune/optimizers/population.h"

namespace quadtune {

std::string CmaesOptions::validate() const {
  if (population == 1 || population > 1000000)
    return "population must be 0 (the default) or in [2, 1000000]";
  if (!(sigma0 > 0.0 && sigma0 <= 1.0)) return "sigma0 must lie in (0, 1]";
  if (!(population_increase >= 1.0 && population_increase <= 10.0))
    return "population_increase must lie in [1, 10]";
  if (!(tolfun >= 0.0) || !(tolx >= 0.0)) return "tolfun and tolx must be non-negative";
  if (!(max_condition > 1.0)) return "max_condition must exceed 1";
  return "";
}

namespace {

// The population and step size of each run, IPOP or BIPOP (see cmaes.h).
class RestartSchedule {
 public:
  RestartSchedule(const CmaesOptions& options, std::size_t default_lambda)
      : options_(options), default_lambda_(default_lambda), large_lambda_(default_lambda) {}

  struct Start {
    std::size_t lambda;
    double sigma;
    bool small;
  };

  Start next(Random& random) {
    if (runs_++ == 0) return {default_lambda_, options_.sigma0, false};
    const double ratio = static_cast<double>(large_lambda_) / (2.0 * default_lambda_);
    if (options_.restarts == CmaesRestarts::kBipop && ratio >= 1.0 && small_spent_ < large_spent_) {
      const double u = random.uniform(), v = random.uniform();
      const auto lambda = static_cast<std::size_t>(
          std::floor(static_cast<double>(default_lambda_) * std::pow(ratio, u * u)));
      return {std::max(lambda, default_lambda_), options_.sigma0 * std::pow(10.0, -2.0 * v), true};
    }
    large_lambda_ = static_cast<std::size_t>(
        std::round(static_cast<double>(large_lambda_) * options_.population_increase));
    return {large_lambda_, options_.sigma0, false};
  }
  void spent(const Start& start, std::size_t evaluations) {
    (start.small ? small_spent_ : large_spent_) += evaluations;
  }

 private:
  const CmaesOptions& options_;
  std::size_t default_lambda_;
  std::size_t large_lambda_;
  std::size_t runs_ = 0;
  std::size_t small_spent_ = 0, large_spent_ = 0;
};

}  // namespace

Outcome Cmaes::run(Context& context) const {
  const double n = static_cast<double>(context.dimension());
  const std::size_t default_lambda =
      options_.population > 0 ? options_.population
                              : 4 + static_cast<std::size_t>(std::floor(3.0 * std::log(n)));
  RestartSchedule schedule(options_, default_lambda);
  while (true) {
    const RestartSchedule::Start start = schedule.next(context.random());
    const std::size_t before = context.evaluations();
    const std::string reason = run_once(context, start.lambda, start.sigma);
    if (options_.restarts == CmaesRestarts::kNone)
      return {Termination::kConverged, "cmaes: " + reason};
    schedule.spent(start, context.evaluations() - before);
    context.add_restart();
  }
}

std::string Cmaes::run_once(Context& context, std::size_t lambda, double sigma) const {
  const std::size_t n = context.dimension();
  const CmaesParameters parameters =
      cmaes_parameters(n, lambda, options_.covariance == Covariance::kDiagonal);
  std::vector<double> mean(n);
  for (double& m : mean) m = context.random().uniform();
  CmaesState state(parameters, std::move(mean), sigma,
                   options_.covariance == Covariance::kDiagonal);
  CmaesBoundaryPenalty boundary(parameters);
  CmaesTermination termination(options_, parameters, sigma);

  // A generation larger than the budget left is drawn only as far as it can be evaluated (plus
  // one point, so that the context ends the run): the points evaluated are the same.
  const std::size_t size = std::min(lambda, context.remaining() + 1);
  std::vector<double> unit(size * n);  // the samples in [0, 1]^n coordinates, unrepaired
  std::vector<double> fitness(size);
  Population batch(size, n);
  const std::vector<double> width = box_widths(context);
  while (true) {
    state.sample(context.random(), unit);
    for (std::size_t k = 0; k < size; ++k) {
      const std::span<double> x = batch.point(k);
      for (std::size_t j = 0; j < n; ++j)
        x[j] = context.lower()[j] + width[j] * unit_repair(unit[k * n + j]);
      clamp_to_box(context, x);
    }
    batch.evaluate(context);
    std::vector<double> values(size);
    for (std::size_t k = 0; k < size; ++k) values[k] = batch.value(k);
    boundary.adapt(values, state);
    for (std::size_t k = 0; k < size; ++k)
      fitness[k] = values[k] + boundary.penalty(std::span<const double>(unit).subspan(k * n, n));
    state.update(unit, fitness);
    context.end_generation();
    if (std::string reason = termination.check(state, values); !reason.empty()) return reason;
  }
}

}  // namespace quadtune
