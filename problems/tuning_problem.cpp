#include "problems/tuning_problem.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "problems/fitness.h"
#include "problems/quadrotor_residuals.h"
#include "problems/quadrotor_simulation.h"
#include "plant/reference_table_cache.h"

namespace quadtune {

QuadrotorTuningProblem::QuadrotorTuningProblem(TuningProblemDefinition definition,
                                               const ModelSettings& settings)
    : definition_(std::move(definition)), settings_(settings) {
  if (const std::string error = validate(settings_); !error.empty())
    throw std::invalid_argument(error);
  const int count = gain_count(definition_.layout);
  if (definition_.tuned_gains.empty()) {
    definition_.tuned_gains.resize(static_cast<std::size_t>(count));
    std::iota(definition_.tuned_gains.begin(), definition_.tuned_gains.end(), 0);
  }
  table_ =
      shared_reference_table(definition_.scenario, settings_.plant.prefilter, settings_.plant.dt);
  base_gains_ = paper_gains(definition_.layout);
  const std::vector<double> upper = gain_upper_bounds(definition_.layout, settings_.box);
  for (int index : definition_.tuned_gains) {
    lower_.push_back(0.0);
    upper_.push_back(upper[static_cast<std::size_t>(index)]);
  }
}

std::vector<double> QuadrotorTuningProblem::full_gains(std::span<const double> x) const {
  if (x.size() != dimension())
    throw std::invalid_argument("problem " + name() + " takes " + std::to_string(dimension()) +
                                " gains, got " + std::to_string(x.size()));
  // An infinite gain would turn 0 * inf into a NaN that the tilt limit's fmin/fmax then hides.
  for (double v : x)
    if (!std::isfinite(v))
      throw std::invalid_argument("problem " + name() + ": gains must be finite");
  std::vector<double> k = base_gains_;
  for (std::size_t i = 0; i < x.size(); ++i)
    k[static_cast<std::size_t>(definition_.tuned_gains[i])] = x[i];
  return k;
}

std::vector<double> QuadrotorTuningProblem::paper_point() const {
  std::vector<double> x;
  for (int index : definition_.tuned_gains)
    x.push_back(base_gains_[static_cast<std::size_t>(index)]);
  return x;
}

LoopGains<double> QuadrotorTuningProblem::loop_gains(std::span<const double> x) const {
  const std::vector<double> k = full_gains(x);
  return expand_gains(definition_.layout, std::span<const double>(k));
}

SimulationResult<double> QuadrotorTuningProblem::simulate(std::span<const double> x) const {
  return simulate_quadrotor(settings_, *table_, loop_gains(x));
}

std::size_t QuadrotorTuningProblem::residual_count() const {
  return residual_count_of(settings_, definition_.fitness_loops.size(),
                           static_cast<std::size_t>(table_->steps()));
}

std::vector<std::size_t> QuadrotorTuningProblem::residual_groups() const {
  const std::size_t samples = static_cast<std::size_t>(table_->steps());
  std::vector<std::size_t> groups(definition_.fitness_loops.size(), samples);
  if (settings_.effort_weight > 0.0) groups.push_back(4 * samples);  // the effort's
  return groups;
}

bool QuadrotorTuningProblem::residuals(std::span<const double> x, std::span<double> r,
                                       double& objective) const {
  const SimulationResult<double> run =
      simulate_residuals(settings_, *table_, loop_gains(x), definition_.fitness_loops, r);
  objective = fitness_of(run);
  return !run.diverged;
}

double QuadrotorTuningProblem::fitness_of(const SimulationResult<double>& run) const {
  return fitness(run, definition_.fitness_loops, settings_.divergence_penalty,
                 settings_.effort_weight);
}

double QuadrotorTuningProblem::operator()(std::span<const double> x) const {
  return fitness_of(simulate(x));
}

}  // namespace quadtune
