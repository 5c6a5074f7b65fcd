#include "quadtune/problems/problem_registry.h"

#include <stdexcept>

#include "quadtune/problems/fitness.h"
#include "quadtune/problems/quadrotor_batch.h"
#ifdef QUADTUNE_HAVE_CERES
#include "quadtune/problems/quadrotor_derivatives.h"
#endif
#include "quadtune/optimizers/test_functions.h"
#include "quadtune/problems/quadrotor_simulation.h"
#include "quadtune/problems/robust_problem.h"
#include "quadtune/util/join.h"

namespace quadtune {

const std::vector<TuningProblemDefinition>& quadrotor_problem_definitions() {
  const std::vector<int> joint(std::begin(kJointFitnessLoops), std::end(kJointFitnessLoops));
  // The per-loop problems tune one triple of the shared layout on `step`, the other gains held at
  // the paper's values ("the evolution of the optimization algorithm was for each controller
  // separate").
  static const std::vector<TuningProblemDefinition> nominal = {
      {"step",
       "12 shared gains on the step scenario, J = J_x + J_y + J_z + J_psi (the default)",
       GainLayout::kShared12,
       {},
       joint,
       {"step"}},
      {"step18",
       "18 independent gains on the step scenario, J = J_x + J_y + J_z + J_psi",
       GainLayout::kIndependent18,
       {},
       joint,
       {"step"}},
      {"loop:position",
       "Kp_xy, Ki_xy, Kd_xy on step, J = J_x + J_y",
       GainLayout::kShared12,
       {0, 1, 2},
       {kLoopX, kLoopY},
       {"step"}},
      {"loop:altitude",
       "Kp_z, Ki_z, Kd_z on step, J = J_z",
       GainLayout::kShared12,
       {3, 4, 5},
       {kLoopZ},
       {"step"}},
      {"loop:attitude",
       "Kp_phitheta, Ki_phitheta, Kd_phitheta on step, J = J_phi + J_theta",
       GainLayout::kShared12,
       {6, 7, 8},
       {kLoopPhi, kLoopTheta},
       {"step"}},
      {"loop:yaw",
       "Kp_psi, Ki_psi, Kd_psi on step, J = J_psi",
       GainLayout::kShared12,
       {9, 10, 11},
       {kLoopPsi},
       {"step"}},
  };
  // Then the named robust problems of docs/model.md sections 10-11 (problems/robust_problem.h); any
  // other robust:S1+S2+... is made on demand.
  static const std::vector<TuningProblemDefinition> definitions = [] {
    std::vector<TuningProblemDefinition> all = nominal;
    for (const TuningProblemDefinition& d : robust_problem_definitions()) all.push_back(d);
    return all;
  }();
  return definitions;
}

TuningProblemDefinition quadrotor_problem_definition(std::string_view name) {
  for (const TuningProblemDefinition& d : quadrotor_problem_definitions())
    if (d.name == name) return d;
  if (is_robust_problem_name(name)) return robust_problem_definition(name);
  const std::string valid = join_names(quadrotor_problem_definitions(),
                                       [](const TuningProblemDefinition& d) { return d.name; });
  throw std::invalid_argument("unknown problem '" + std::string(name) + "' (valid: " + valid +
                              ", robust:S1+S2+..., sphere:N, rosenbrock:N, rastrigin:N, "
                              "ackley:N, ellipsoid:N, ellipsoid_rotated:N)");
}

QuadrotorTuningProblem make_quadrotor_problem(std::string_view name,
                                              const ModelSettings& settings) {
  return QuadrotorTuningProblem(quadrotor_problem_definition(name), settings);
}

Problem as_generic_problem(std::shared_ptr<const QuadrotorTuningProblem> problem) {
  Problem p;
  p.name = problem->name();
  p.lower = problem->lower_bounds();
  p.upper = problem->upper_bounds();
  p.objective = [problem](std::span<const double> x) { return (*problem)(x); };
  p.batch_objective = [problem](const PointSet& points, std::span<double> values) {
    evaluate_quadrotor_batch(*problem, points, values);
  };
  // A single flight leaves the lanes to the points; a robust problem's point fills them with its
  // variants.
  p.lanes = problem->flights().size() == 1 ? batch_lane_count() : 1;
  p.residual_count = problem->residual_count();
  p.residual_groups = problem->residual_groups();
  p.residuals = [problem](std::span<const double> x, std::span<double> r, double& f) {
    return problem->residuals(x, r, f);
  };
  p.batch_residuals = [problem](const PointSet& points, std::span<const ResidualTarget> targets,
                                std::span<ResidualOutcome> outcomes) {
    evaluate_quadrotor_residual_batch(*problem, points, targets, outcomes);
  };
#ifdef QUADTUNE_HAVE_CERES
  p.residual_jacobian = [problem](std::span<const double> x, std::span<double> r,
                                  std::span<double> jacobian, double& f) {
    return quadrotor_residual_jacobian(*problem, x, r, jacobian, f);
  };
  p.gradient = [problem](std::span<const double> x, std::span<double> gradient) {
    return quadrotor_gradient(*problem, x, gradient);
  };
#endif
  return p;
}

NamedProblem make_named_problem(std::string_view name, const ModelSettings& settings) {
  if (is_test_function_name(name)) return {make_test_function(name), nullptr};
  auto quadrotor =
      std::make_shared<const QuadrotorTuningProblem>(make_quadrotor_problem(name, settings));
  return {as_generic_problem(quadrotor), quadrotor};
}

Problem make_problem(std::string_view name, const ModelSettings& settings) {
  return make_named_problem(name, settings).problem;
}

std::vector<std::pair<std::string, double>> generalisation(
    const QuadrotorTuningProblem& problem, std::span<const double> x,
    const std::vector<std::string>& scenarios) {
  const std::vector<double> k = problem.full_gains(x);
  const LoopGains<double> gains =
      expand_gains(problem.definition().layout, std::span<const double>(k));
  const ModelSettings& settings = problem.settings();
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& scenario : scenarios) {
    // One flight per scenario and run: a stream, not a shared table that every process would
    // hold (60 MB for the three scenarios) for a few flights (plant/reference_stream.h).
    const ReferenceStream references(make_scenario(scenario), settings.plant.prefilter,
                                     settings.plant.dt);
    out.emplace_back(scenario,
                     fitness(simulate_quadrotor(settings, references, gains), kJointFitnessLoops,
                             settings.divergence_penalty, settings.effort_weight));
  }
  return out;
}

}  // namespace quadtune
