#pragma once

// The Jet-templated derivative kernels behind quadrotor_derivatives.h. Each Jet size is
// instantiated in its own translation unit (quadrotor_derivatives_<N>.cpp): one simulation on
// Jet<18> takes minutes to compile under the sanitizers, and separate files build in parallel.

#include <ceres/jet.h>

#include <algorithm>
#include <span>
#include <vector>

#include "quadtune/plant/attitude_trig.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/quadrotor_residuals.h"
#include "quadtune/problems/robust_problem.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune {

template <class T, int N>
struct ScalarTraits<ceres::Jet<T, N>> {
  static double value(const ceres::Jet<T, N>& x) { return x.a; }
};

// One sincos per angle, on the Jet's value: the scalar path's (plant/sincos.h), with the
// derivative parts from it (d sin = cos dx, d cos = -sin dx). ceres's sin and cos of a Jet would
// call the C library's sin and cos twice each. (A Jet's value still differs from the double run's
// in the last bits: ceres divides as f * (1 / g).)
template <int N>
struct SinCos<ceres::Jet<double, N>> {
  using Jet = ceres::Jet<double, N>;
  static void of(const Jet& angle, Jet& sin_angle, Jet& cos_angle) {
    double s = 0.0, c = 0.0;
    quadtune::sincos(angle.a, s, c);
    sin_angle.a = s;
    sin_angle.v = c * angle.v;
    cos_angle.a = c;
    cos_angle.v = -s * angle.v;
  }
};

// The problem's gains at x as Jets: tuned gain i carries the unit dual part e_i.
namespace derivatives_detail {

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
  values.has_flight_metrics = run.has_flight_metrics;
  values.effort = run.effort.a;
  values.saturation = run.saturation;
  return values;
}

// Each flight's residuals and Jacobian rows, one flight after another, scaled as
// QuadrotorTuningProblem::residuals scales them.
template <int N>
bool residual_jacobian_n(const QuadrotorTuningProblem& problem, std::span<const double> x,
                         std::span<double> residuals, std::span<double> jacobian,
                         double& objective) {
  using Jet = ceres::Jet<double, N>;
  const LoopGains<Jet> gains = jet_gains<N>(problem, x);
  const std::vector<ModelSettings>& flights = problem.flights();
  const double scale = flights.size() > 1 ? problem.flight_residual_scale() : 1.0;
  std::vector<double> j(flights.size());
  bool valid = true;
  std::vector<Jet> r;
  for (std::size_t f = 0; f < flights.size(); ++f) {
    const std::size_t count = problem.flight_residual_count(f);
    r.assign(count, Jet(0.0));
    const auto run = simulate_residuals(flights[f], problem.flight_table(f), gains,
                                        problem.definition().fitness_loops, std::span<Jet>(r));
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t row = problem.flight_residual_offset(f) + i;
      residuals[row] = scale * r[i].a;
      for (int k = 0; k < N; ++k)
        jacobian[row * N + static_cast<std::size_t>(k)] = scale * r[i].v[k];
    }
    j[f] = problem.fitness_of(values_of<N>(run));
    valid = valid && !run.diverged;
  }
  objective = mean_fitness(j);
  return valid;
}

// The gradient of the mean of the flights' J: the mean of their gradients, each summed over the
// fitness loops (a diverged flight's penalty is flat), plus the effort term's.
template <int N>
double gradient_n(const QuadrotorTuningProblem& problem, std::span<const double> x,
                  std::span<double> gradient) {
  const auto gains = jet_gains<N>(problem, x);
  const std::vector<ModelSettings>& flights = problem.flights();
  const double effort_weight = problem.settings().effort_weight;
  std::vector<double> j(flights.size());
  std::vector<double> sum(N, 0.0);
  for (std::size_t f = 0; f < flights.size(); ++f) {
    const auto run = simulate_quadrotor(flights[f], problem.flight_table(f), gains);
    if (!run.diverged)
      for (int loop : problem.definition().fitness_loops)
        for (int k = 0; k < N; ++k) sum[static_cast<std::size_t>(k)] += run.rmse[loop].v[k];
    // docs/model.md section 9.6: the effort term, diverged runs included.
    if (effort_weight > 0.0)
      for (int k = 0; k < N; ++k)
        sum[static_cast<std::size_t>(k)] += effort_weight * run.effort.v[k];
    j[f] = problem.fitness_of(values_of<N>(run));
  }
  const double flight_count = static_cast<double>(flights.size());
  for (int k = 0; k < N; ++k)
    gradient[static_cast<std::size_t>(k)] = sum[static_cast<std::size_t>(k)] / flight_count;
  return mean_fitness(j);
}

}  // namespace derivatives_detail
}  // namespace quadtune

// Instantiates both kernels for one Jet size; the dispatcher declares them extern.
#define QUADTUNE_DERIVATIVE_KERNELS(N)                                           \
  template bool quadtune::derivatives_detail::residual_jacobian_n<N>(            \
      const QuadrotorTuningProblem&, std::span<const double>, std::span<double>, \
      std::span<double>, double&);                                               \
  template double quadtune::derivatives_detail::gradient_n<N>(                   \
      const QuadrotorTuningProblem&, std::span<const double>, std::span<double>)
