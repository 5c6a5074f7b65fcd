#include "benchmarks/quadrotor_derivatives.h"

#include <ceres/jet.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "benchmarks/fitness.h"
#include "benchmarks/quadrotor_residuals.h"

namespace quadtune {

template <class T, int N>
struct ScalarTraits<ceres::Jet<T, N>> {
  static double value(const ceres::Jet<T, N>& x) { return x.a; }
};

namespace {

// The problem's gains at x as Jets: tuned gain i carries the unit dual part e_i.
template <int N>
LoopGains<ceres::Jet<double, N>> jet_gains(const QuadrotorTuningProblem& problem,
                                           std::span<const double> x) {
  using Jet = ceres::Jet<double, N>;
  const std::vector<double> k = problem.full_gains(x);
  std::vector<Jet> jets(k.begin(), k.end());
  const std::vector<int>& tuned = problem.definition().tuned_gains;
  for (std::size_t i = 0; i < tuned.size(); ++i)
    jets[static_cast<std::size_t>(tuned[i])].v[static_cast<int>(i)] = 1.0;
  return expand_gains(problem.definition().layout, std::span<const Jet>(jets));
}

// The values behind a run on Jets.
template <int N>
SimulationResult<double> values_of(const SimulationResult<ceres::Jet<double, N>>& run) {
  SimulationResult<double> values{{},        run.diverged,      run.failure_time,
                                  run.steps, run.planned_steps, run.duration};
  for (const auto& v : run.rmse) values.rmse.push_back(v.a);
  return values;
}

template <int N>
bool residual_jacobian_n(const QuadrotorTuningProblem& problem, std::span<const double> x,
                         std::span<double> residuals, std::span<double> jacobian,
                         double& objective) {
  using Jet = ceres::Jet<double, N>;
  std::vector<Jet> r(problem.residual_count(), Jet(0.0));
  const auto run =
      simulate_residuals(problem.settings(), problem.reference_table(), jet_gains<N>(problem, x),
                         problem.definition().fitness_loops, std::span<Jet>(r));
  for (std::size_t i = 0; i < r.size(); ++i) {
    residuals[i] = r[i].a;
    for (int j = 0; j < N; ++j) jacobian[i * N + static_cast<std::size_t>(j)] = r[i].v[j];
  }
  objective = problem.fitness_of(values_of<N>(run));
  return !run.diverged;
}

template <int N>
double gradient_n(const QuadrotorTuningProblem& problem, std::span<const double> x,
                  std::span<double> gradient) {
  const auto run =
      simulate_quadrotor(problem.settings(), problem.reference_table(), jet_gains<N>(problem, x));
  std::fill(gradient.begin(), gradient.end(), 0.0);
  if (!run.diverged)
    for (int loop : problem.definition().fitness_loops)
      for (int j = 0; j < N; ++j) gradient[static_cast<std::size_t>(j)] += run.rmse[loop].v[j];
  return problem.fitness_of(values_of<N>(run));
}

// Jets have a compile-time size: one instantiation per problem dimension.
template <class Visit>
auto with_dimension(std::size_t dimension, Visit&& visit) {
  switch (dimension) {
    case 3:
      return visit(std::integral_constant<int, 3>{});
    case 12:
      return visit(std::integral_constant<int, 12>{});
    case 18:
      return visit(std::integral_constant<int, 18>{});
  }
  throw std::invalid_argument("no automatic derivatives for a problem of dimension " +
                              std::to_string(dimension));
}

}  // namespace

bool quadrotor_residual_jacobian(const QuadrotorTuningProblem& problem, std::span<const double> x,
                                 std::span<double> residuals, std::span<double> jacobian,
                                 double& objective) {
  return with_dimension(problem.dimension(), [&](auto n) {
    return residual_jacobian_n<decltype(n)::value>(problem, x, residuals, jacobian, objective);
  });
}

double quadrotor_gradient(const QuadrotorTuningProblem& problem, std::span<const double> x,
                          std::span<double> gradient) {
  return with_dimension(problem.dimension(), [&](auto n) {
    return gradient_n<decltype(n)::value>(problem, x, gradient);
  });
}

}  // namespace quadtune
