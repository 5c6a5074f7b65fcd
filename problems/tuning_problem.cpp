#include "problems/tuning_problem.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "problems/fitness.h"
#include "problems/quadrotor_residuals.h"
#include "problems/quadrotor_simulation.h"
#include "problems/robust_problem.h"
#include "plant/reference_table_cache.h"

namespace quadtune {

QuadrotorTuningProblem::QuadrotorTuningProblem(TuningProblemDefinition definition,
                                               const ModelSettings& settings)
    : definition_(std::move(definition)), settings_(settings) {
  if (const std::string error = validate(settings_); !error.empty())
    throw std::invalid_argument(error);
  flights_ = definition_.variants ? variant_flights(settings_, *definition_.variants)
                                  : std::vector<ModelSettings>{settings_};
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

SimulationResult<double> QuadrotorTuningProblem::simulate(std::span<const double> x,
                                                          std::size_t flight) const {
  return simulate_quadrotor(flights_.at(flight), *table_, loop_gains(x));
}

std::size_t QuadrotorTuningProblem::flight_residual_count() const {
  return residual_count_of(settings_, definition_.fitness_loops.size(),
                           static_cast<std::size_t>(table_->steps()));
}

std::size_t QuadrotorTuningProblem::residual_count() const {
  return flights_.size() * flight_residual_count();
}

std::vector<std::size_t> QuadrotorTuningProblem::residual_groups() const {
  const std::size_t samples = static_cast<std::size_t>(table_->steps());
  std::vector<std::size_t> flight(definition_.fitness_loops.size(), samples);
  if (settings_.effort_weight > 0.0) flight.push_back(4 * samples);  // the effort's
  std::vector<std::size_t> groups;
  for (std::size_t f = 0; f < flights_.size(); ++f)
    groups.insert(groups.end(), flight.begin(), flight.end());
  return groups;
}

bool QuadrotorTuningProblem::residuals(std::span<const double> x, std::span<double> r,
                                       double& objective) const {
  const LoopGains<double> gains = loop_gains(x);
  const std::size_t count = flight_residual_count();
  const double scale = flight_residual_scale();
  std::vector<double> j(flights_.size());
  bool valid = true;
  for (std::size_t f = 0; f < flights_.size(); ++f) {
    const std::span<double> part = r.subspan(f * count, count);
    const SimulationResult<double> run =
        simulate_residuals(flights_[f], *table_, gains, definition_.fitness_loops, part);
    if (flights_.size() > 1)
      for (double& v : part) v *= scale;
    j[f] = fitness_of(run);
    valid = valid && !run.diverged;
  }
  objective = mean_fitness(j);
  return valid;
}

double QuadrotorTuningProblem::flight_residual_scale() const {
  return 1.0 / std::sqrt(static_cast<double>(flights_.size()));
}

double QuadrotorTuningProblem::fitness_of(const SimulationResult<double>& run) const {
  return fitness(run, definition_.fitness_loops, settings_.divergence_penalty,
                 settings_.effort_weight);
}

std::vector<double> QuadrotorTuningProblem::flight_fitness(std::span<const double> x) const {
  const LoopGains<double> gains = loop_gains(x);
  std::vector<double> j;
  j.reserve(flights_.size());
  for (const ModelSettings& flight : flights_)
    j.push_back(fitness_of(simulate_quadrotor(flight, *table_, gains)));
  return j;
}

double QuadrotorTuningProblem::operator()(std::span<const double> x) const {
  return mean_fitness(flight_fitness(x));
}

}  // namespace quadtune
