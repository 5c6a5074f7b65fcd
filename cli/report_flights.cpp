#include "cli/report_flights.h"

#include <cmath>
#include <stdexcept>

#include "problems/fitness.h"
#include "problems/flight_recording.h"
#include "problems/problem_registry.h"

namespace quadtune {

reports::FlightTrace QuadrotorFlights::fly(const std::string& problem,
                                           std::span<const double> best_gains,
                                           const std::string& scenario) const {
  return fly_layout(quadrotor_problem_definition(problem).layout, best_gains, scenario);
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
