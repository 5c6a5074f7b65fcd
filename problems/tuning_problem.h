#pragma once

// A tuning problem: gains in, J out (docs/model.md section 7). It owns its scenarios' shared
// reference tables, so evaluations cost only the 18-state closed loop. A robust problem
// (docs/model.md sections 10 and 11, problems/robust_problem.h) flies one flight per variant of its
// variant set on each of its scenarios, and its J is their mean; every other problem flies one
// flight, under its settings, on its one scenario.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "quadtune/plant/reference_table.h"
#include "quadtune/plant/simulator.h"
#include "quadtune/plant/trajectory.h"
#include "quadtune/problems/model_settings.h"
#include "quadtune/problems/variants.h"

namespace quadtune {

struct TuningProblemDefinition {
  std::string name;
  std::string description;
  GainLayout layout = GainLayout::kShared12;
  // Indices into the layout's gain vector that the optimizer tunes; empty means all of them. The
  // others stay at the paper's values.
  std::vector<int> tuned_gains;
  std::vector<int> fitness_loops;  // J = sum of J_i over these loops
  // The scenarios flown; more than one only for a robust problem (docs/model.md section 11).
  std::vector<std::string> scenarios = {"step"};
  // docs/model.md section 10: with a variant set, the fitness is the mean J over its variants on
  // each scenario, each flown with its assignments applied on top of the problem's settings.
  const VariantSet* variants = nullptr;
};

class QuadrotorTuningProblem {
 public:
  // Throws std::invalid_argument if the settings are invalid or the scenario is unknown.
  QuadrotorTuningProblem(TuningProblemDefinition definition, const ModelSettings& settings);

  const std::string& name() const { return definition_.name; }
  const TuningProblemDefinition& definition() const { return definition_; }
  // The problem's own settings (for a robust problem, the base its variants are applied to).
  const ModelSettings& settings() const { return settings_; }
  // The settings of each flight whose J the fitness averages: the settings themselves, or for a
  // robust problem one per variant and scenario, scenario after scenario (definition().scenarios'
  // order), each scenario's variants in the variant set's order.
  const std::vector<ModelSettings>& flights() const { return flights_; }
  // The reference table that flight `flight` flies (its scenario's).
  const ReferenceTable& flight_table(std::size_t flight) const {
    return *flight_tables_.at(flight);
  }
  std::size_t dimension() const { return lower_.size(); }
  const std::vector<double>& lower_bounds() const { return lower_; }
  const std::vector<double>& upper_bounds() const { return upper_; }

  // J at x (dimension() values): the mean of flight_fitness(x). Never NaN, a diverged run gets the
  // finite penalty. Throws std::invalid_argument for a wrong dimension or a non-finite gain.
  double operator()(std::span<const double> x) const;

  // The J of each flight at x (one value unless the problem is robust: then one per variant,
  // the variants side by side in SIMD lanes, each its scalar flight's J to about 1e-13).
  std::vector<double> flight_fitness(std::span<const double> x) const;

  // The run of each flight at x, in flights()' order, as flight_fitness flies them. With
  // `flight_metrics`, a flight whose settings would fly the idealised loop flies the flight loop
  // instead, which gives the same run bit for bit and measures the effort and saturation
  // (docs/model.md section 9.6; a robust problem's flights always do).
  std::vector<SimulationResult<double>> flight_runs(std::span<const double> x,
                                                    bool flight_metrics = false) const;

  // The closed-loop run of flight `flight` at x; without one, the run under settings() on the
  // first scenario, which for a robust problem is its nominal flight (not part of its fitness).
  SimulationResult<double> simulate(std::span<const double> x) const;
  SimulationResult<double> simulate(std::span<const double> x, std::size_t flight) const;

  // The residual form (problems/quadrotor_residuals.h): residual_count() values. Each flight's
  // residuals, one after another, scaled by 1/sqrt(flights().size()): so their sum of squares is
  // the flights' mean of sum_loops J_loop^2, and the groups' norms add up to
  // sqrt(flights().size()) J, which is J for a single flight. Returns false when a flight
  // diverged; `objective` is J (the penalty in it) either way.
  std::size_t residual_count() const;
  std::size_t flight_residual_count(std::size_t flight) const;   // of that flight
  std::size_t flight_residual_offset(std::size_t flight) const;  // where its residuals begin
  double flight_residual_scale() const;                          // 1/sqrt(flights().size())
  std::vector<std::size_t> residual_groups() const;
  bool residuals(std::span<const double> x, std::span<double> r, double& objective) const;

  // The gains x completed with the untuned ones, as one triple per loop.
  LoopGains<double> loop_gains(std::span<const double> x) const;
  // The first scenario's table: the nominal flight's (simulate(x)).
  const ReferenceTable& reference_table() const { return *tables_.front(); }

  // The fitness of a run of this problem.
  double fitness_of(const SimulationResult<double>& run) const;

  // x completed with the untuned gains, in the problem's layout.
  std::vector<double> full_gains(std::span<const double> x) const;

  // The paper's gains restricted to the tuned ones: the paper's point in this problem's space.
  std::vector<double> paper_point() const;

 private:
  TuningProblemDefinition definition_;
  ModelSettings settings_;
  std::vector<ModelSettings> flights_;
  std::vector<std::shared_ptr<const ReferenceTable>> tables_;  // one per scenario
  std::vector<const ReferenceTable*> flight_tables_;           // one per flight
  std::vector<std::size_t> residual_offsets_;                  // one per flight, and the end
  std::vector<double> base_gains_;
  std::vector<double> lower_, upper_;
};

}  // namespace quadtune
