#include "benchmarks/problem_registry.h"

#include <stdexcept>

#include "benchmarks/fitness.h"

namespace quadtune {

const std::vector<TuningProblemDefinition>& quadrotor_problem_definitions() {
  const std::vector<int> joint(std::begin(kJointFitnessLoops), std::end(kJointFitnessLoops));
  // The per-loop problems tune one triple of the shared layout on `step`, the other gains held at
  // the paper's values ("the evolution of the optimization algorithm was for each controller
  // separate").
  static const std::vector<TuningProblemDefinition> definitions = {
      {"step",
       "12 shared gains on the step scenario, J = J_x + J_y + J_z + J_psi (the default)",
       GainLayout::kShared12,
       {},
       joint,
       "step"},
      {"step18",
       "18 independent gains on the step scenario, J = J_x + J_y + J_z + J_psi",
       GainLayout::kIndependent18,
       {},
       joint,
       "step"},
      {"loop:position",
       "Kp_xy, Ki_xy, Kd_xy on step, J = J_x + J_y",
       GainLayout::kShared12,
       {0, 1, 2},
       {kLoopX, kLoopY},
       "step"},
      {"loop:altitude",
       "Kp_z, Ki_z, Kd_z on step, J = J_z",
       GainLayout::kShared12,
       {3, 4, 5},
       {kLoopZ},
       "step"},
      {"loop:attitude",
       "Kp_phitheta, Ki_phitheta, Kd_phitheta on step, J = J_phi + J_theta",
       GainLayout::kShared12,
       {6, 7, 8},
       {kLoopPhi, kLoopTheta},
       "step"},
      {"loop:yaw",
       "Kp_psi, Ki_psi, Kd_psi on step, J = J_psi",
       GainLayout::kShared12,
       {9, 10, 11},
       {kLoopPsi},
       "step"},
  };
  return definitions;
}

QuadrotorTuningProblem make_quadrotor_problem(std::string_view name,
                                              const ModelSettings& settings) {
  for (const TuningProblemDefinition& d : quadrotor_problem_definitions())
    if (d.name == name) return QuadrotorTuningProblem(d, settings);
  std::string valid;
  for (const TuningProblemDefinition& d : quadrotor_problem_definitions())
    valid += (valid.empty() ? "" : ", ") + d.name;
  throw std::invalid_argument("unknown problem '" + std::string(name) + "' (valid: " + valid + ")");
}

}  // namespace quadtune
