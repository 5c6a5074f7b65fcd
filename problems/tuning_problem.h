#pragma once

// A tuning problem: gains in, J out (MODEL.md section 7). It owns the scenario's shared reference
// table, so evaluations cost only the 18-state closed loop.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "problems/model_settings.h"
#include "plant/reference_table.h"
#include "plant/simulator.h"
#include "plant/trajectory.h"

namespace quadtune {

struct TuningProblemDefinition {
  std::string name;
  std::string description;
  GainLayout layout = GainLayout::kShared12;
  // Indices into the layout's gain vector that the optimizer tunes; empty means all of them. The
  // others stay at the paper's values.
  std::vector<int> tuned_gains;
  std::vector<int> fitness_loops;  // J = sum of J_i over these loops
  std::string scenario = "step";
};

class QuadrotorTuningProblem {
 public:
  // Throws std::invalid_argument if the settings are invalid or the scenario is unknown.
  QuadrotorTuningProblem(TuningProblemDefinition definition, const ModelSettings& settings);

  const std::string& name() const { return definition_.name; }
  const TuningProblemDefinition& definition() const { return definition_; }
  const ModelSettings& settings() const { return settings_; }
  std::size_t dimension() const { return lower_.size(); }
  const std::vector<double>& lower_bounds() const { return lower_; }
  const std::vector<double>& upper_bounds() const { return upper_; }

  // J at x (dimension() values); never NaN, a diverged run gets the finite penalty. Throws
  // std::invalid_argument for a wrong dimension or a non-finite gain.
  double operator()(std::span<const double> x) const;

  // The closed-loop run behind J at x.
  SimulationResult<double> simulate(std::span<const double> x) const;

  // The residual form (problems/quadrotor_residuals.h): residual_count() values whose groups'
  // norms add up to J. Returns false for a diverged run; `objective` is J (the penalty) either way.
  std::size_t residual_count() const;
  std::vector<std::size_t> residual_groups() const;
  bool residuals(std::span<const double> x, std::span<double> r, double& objective) const;

  // The gains x completed with the untuned ones, as one triple per loop.
  LoopGains<double> loop_gains(std::span<const double> x) const;
  const ReferenceTable& reference_table() const { return *table_; }

  // The fitness of a run of this problem.
  double fitness_of(const SimulationResult<double>& run) const;

  // x completed with the untuned gains, in the problem's layout.
  std::vector<double> full_gains(std::span<const double> x) const;

  // The paper's gains restricted to the tuned ones: the paper's point in this problem's space.
  std::vector<double> paper_point() const;

 private:
  TuningProblemDefinition definition_;
  ModelSettings settings_;
  std::shared_ptr<const ReferenceTable> table_;
  std::vector<double> base_gains_;
  std::vector<double> lower_, upper_;
};

}  // namespace quadtune
