#include "quadtune/cli/report_flights.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "quadtune/optimizers/test_functions.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/flight_recording.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/quadrotor_batch.h"
#include "quadtune/util/thread_cpu.h"

namespace quadtune {

namespace {

// CPU seconds per call of `call`, after one call to warm up.
template <class Call>
double seconds_per_call(double at_least, Call&& call) {
  call();
  const double start = thread_cpu_seconds();
  double elapsed = 0.0;
  int calls = 0;
  while (calls < 2 || elapsed < at_least) {
    call();
    ++calls;
    elapsed = thread_cpu_seconds() - start;
  }
  return elapsed / calls;
}

}  // namespace

reports::FlightTrace QuadrotorFlights::fly(const std::string& problem,
                                           std::span<const double> best_gains,
                                           const std::string& scenario) const {
  // Any quadrotor problem the registry names (robust:S1+S2+... included); a test function or an
  // unknown name is not one.
  GainLayout layout{};
  try {
    layout = quadrotor_problem_definition(problem).layout;
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("problem '" + problem + "' is not a quadrotor problem");
  }
  return fly_layout(layout, best_gains, scenario);
}

std::string ProblemTimer::method() const {
  char text[96];
  std::snprintf(text, sizeof(text), "thread CPU time over at least %.2g s a path", seconds_);
  return text;
}

reports::PathSeconds ProblemTimer::time(const std::string& name,
                                        const reports::EvaluationPaths& paths) const {
  std::vector<double> point;
  Problem problem;
  if (is_test_function_name(name)) {
    problem = make_test_function(name);
    for (std::size_t i = 0; i < problem.dimension(); ++i)
      point.push_back(0.5 * (problem.lower[i] + problem.upper[i]));
  } else {
    const auto quadrotor =
        std::make_shared<const QuadrotorTuningProblem>(make_quadrotor_problem(name, settings_));
    point = quadrotor->paper_point();
    problem = as_generic_problem(quadrotor);
  }
  reports::PathSeconds out;
  if (paths.objective && problem.objective)
    out.objective = seconds_per_call(seconds_, [&] { return problem.objective(point); });
  if (paths.batch && problem.batch_objective) {
    const std::size_t width = batch_lane_count();
    std::vector<double> points;
    for (std::size_t k = 0; k < width; ++k)
      for (std::size_t i = 0; i < point.size(); ++i) {
        const double scale = 0.9 + 0.2 * static_cast<double>(k) / static_cast<double>(width);
        points.push_back(std::clamp(point[i] * scale, problem.lower[i], problem.upper[i]));
      }
    std::vector<double> values(width);
    out.batch = seconds_per_call(seconds_,
                                 [&] {
                                   problem.batch_objective(PointSet{points, point.size()}, values);
                                 }) /
                static_cast<double>(width);
    out.batch_points = width;
  }
  if (paths.residual_jacobian && problem.residual_jacobian) {
    std::vector<double> r(problem.residual_count), jacobian(problem.residual_count * point.size());
    double f = 0.0;
    out.residual_jacobian = seconds_per_call(
        seconds_, [&] { return problem.residual_jacobian(point, r, jacobian, f); });
  }
  if (paths.gradient && problem.gradient) {
    std::vector<double> g(point.size());
    out.gradient = seconds_per_call(seconds_, [&] { return problem.gradient(point, g); });
  }
  return out;
}

reports::FlightTrace QuadrotorFlights::fly_paper_gains(const std::string& scenario) const {
  const std::vector<double> gains = paper_gains(GainLayout::kShared12);
  return fly_layout(GainLayout::kShared12, gains, scenario);
}

reports::FlightTrace QuadrotorFlights::fly_layout(GainLayout layout, std::span<const double> gains,
                                                  const std::string& scenario) const {
  if (gains.size() != static_cast<std::size_t>(gain_count(layout)))
    throw std::invalid_argument("a gain vector of " + std::to_string(gains.size()) +
                                " values, where the layout has " +
                                std::to_string(gain_count(layout)));
  for (double g : gains)
    if (!std::isfinite(g)) throw std::invalid_argument("a gain that is not finite");
  // One flight flown once: no table (plant/reference_stream.h).
  const ReferenceStream references(make_scenario(scenario), settings_.plant.prefilter,
                                   settings_.plant.dt);
  reports::FlightTrace trace;
  trace.scenario = scenario;
  const SimulationResult<double> run = simulate_recorded(
      settings_, references, expand_gains(layout, gains), [&trace](const FlightSample& s) {
        trace.t.push_back(s.t);
        trace.u1.push_back(s.body.u1);
        trace.u2.push_back(s.body.u2);
        trace.u3.push_back(s.body.u3);
        trace.u4.push_back(s.body.u4);
        trace.phi.push_back(s.state[kPhi]);
        trace.theta.push_back(s.state[kTheta]);
        trace.psi.push_back(s.state[kPsi]);
        trace.phi_c.push_back(s.phi_command);
        trace.theta_c.push_back(s.theta_command);
        trace.psi_ref.push_back(s.filtered[3]);
        trace.x.push_back(s.state[kX]);
        trace.y.push_back(s.state[kY]);
        trace.z.push_back(s.state[kZ]);
        trace.x_ref.push_back(s.filtered[0]);
        trace.y_ref.push_back(s.filtered[1]);
        trace.z_ref.push_back(s.filtered[2]);
      });
  trace.j = fitness(run, kJointFitnessLoops, settings_.divergence_penalty, settings_.effort_weight);
  trace.diverged = run.diverged;
  trace.failure_time = run.failure_time;
  return trace;
}

}  // namespace quadtune
