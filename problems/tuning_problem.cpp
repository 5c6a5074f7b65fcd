#include "quadtune/problems/tuning_problem.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "quadtune/plant/reference_table_cache.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/quadrotor_residuals.h"
#include "quadtune/problems/quadrotor_simulation.h"
#include "quadtune/problems/robust_problem.h"
#include "quadtune/problems/variant_batch.h"

namespace quadtune {

QuadrotorTuningProblem::QuadrotorTuningProblem(TuningProblemDefinition definition,
                                               const ModelSettings& settings)
    : definition_(std::move(definition)), settings_(settings) {
  if (const std::string error = validate(settings_); !error.empty())
    throw std::invalid_argument(error);
  if (definition_.scenarios.empty())
    throw std::invalid_argument("problem " + definition_.name + " flies no scenario");
  const std::vector<ModelSettings> variants =
      definition_.variants ? variant_flights(settings_, *definition_.variants)
                           : std::vector<ModelSettings>{settings_};
  // Flights scenario after scenario; each scenario's variants in the set's order.
  residual_offsets_.push_back(0);
  for (const std::string& scenario : definition_.scenarios) {
    tables_.push_back(
        shared_reference_table(scenario, settings_.plant.prefilter, settings_.plant.dt));
    const std::size_t count = residual_count_of(settings_, definition_.fitness_loops.size(),
                                                static_cast<std::size_t>(tables_.back()->steps()));
    for (const ModelSettings& flight : variants) {
      flights_.push_back(flight);
      flight_tables_.push_back(tables_.back().get());
      residual_offsets_.push_back(residual_offsets_.back() + count);
    }
  }
  const int count = gain_count(definition_.layout);
  if (definition_.tuned_gains.empty()) {
    definition_.tuned_gains.resize(static_cast<std::size_t>(count));
    std::iota(definition_.tuned_gains.begin(), definition_.tuned_gains.end(), 0);
  }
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
  return simulate_quadrotor(settings_, reference_table(), loop_gains(x));
}

SimulationResult<double> QuadrotorTuningProblem::simulate(std::span<const double> x,
                                                          std::size_t flight) const {
  return simulate_quadrotor(flights_.at(flight), flight_table(flight), loop_gains(x));
}

std::size_t QuadrotorTuningProblem::flight_residual_count(std::size_t flight) const {
  return residual_offsets_.at(flight + 1) - residual_offsets_.at(flight);
}

std::size_t QuadrotorTuningProblem::flight_residual_offset(std::size_t flight) const {
  return residual_offsets_.at(flight);
}

std::size_t QuadrotorTuningProblem::residual_count() const {
  return residual_offsets_.back();
}

std::vector<std::size_t> QuadrotorTuningProblem::residual_groups() const {
  std::vector<std::size_t> groups;
  for (std::size_t f = 0; f < flights_.size(); ++f) {
    const std::size_t samples = static_cast<std::size_t>(flight_tables_[f]->steps());
    groups.insert(groups.end(), definition_.fitness_loops.size(), samples);
    if (settings_.effort_weight > 0.0) groups.push_back(4 * samples);  // the effort's
  }
  return groups;
}

bool QuadrotorTuningProblem::residuals(std::span<const double> x, std::span<double> r,
                                       double& objective) const {
  const LoopGains<double> gains = loop_gains(x);
  const double scale = flight_residual_scale();
  std::vector<double> j(flights_.size());
  bool valid = true;
  for (std::size_t f = 0; f < flights_.size(); ++f) {
    const std::span<double> part = r.subspan(flight_residual_offset(f), flight_residual_count(f));
    const SimulationResult<double> run = simulate_residuals(flights_[f], flight_table(f), gains,
                                                            definition_.fitness_loops, part, scale);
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

std::vector<SimulationResult<double>> QuadrotorTuningProblem::flight_runs(
    std::span<const double> x, bool flight_metrics) const {
  const LoopGains<double> gains = loop_gains(x);
  if (flights_.size() > 1) {
    // A robust problem's variants side by side in SIMD lanes (problems/variant_batch.h), one
    // scenario at a time: 16 training variants are 2 passes of 8 lanes instead of 16 flights.
    std::vector<SimulationResult<double>> runs;
    runs.reserve(flights_.size());
    const std::size_t per_scenario = flights_.size() / tables_.size();
    for (std::size_t s = 0; s < tables_.size(); ++s) {
      const std::span<const ModelSettings> variants =
          std::span<const ModelSettings>(flights_).subspan(s * per_scenario, per_scenario);
      for (SimulationResult<double>& run : simulate_variants_batch(variants, *tables_[s], gains))
        runs.push_back(std::move(run));
    }
    return runs;
  }
  if (flight_metrics) return {simulate_flight(flights_.front(), reference_table(), gains)};
  return {simulate_quadrotor(flights_.front(), reference_table(), gains)};
}

std::vector<double> QuadrotorTuningProblem::flight_fitness(std::span<const double> x) const {
  std::vector<double> j;
  for (const SimulationResult<double>& run : flight_runs(x)) j.push_back(fitness_of(run));
  return j;
}

double QuadrotorTuningProblem::operator()(std::span<const double> x) const {
  return mean_fitness(flight_fitness(x));
}

}  // namespace quadtune
