#include "quadtune/reports/flights.h"

#include <stdexcept>

#include "quadtune/reports/figures.h"

namespace quadtune::reports {

double FlownGains::paper_trajectories_j() const {
  double sum = 0.0;
  for (const auto& [scenario, trace] : traces)
    if (scenario != "step") sum += trace.j;
  return sum;
}

bool FlownGains::diverges_anywhere() const {
  for (const auto& [scenario, trace] : traces)
    if (trace.diverged) return true;
  return false;
}

ProblemFlights fly_best_gains(const ProblemAnalysis& analysis, const FlightSimulator& simulator,
                              const std::map<std::string, std::string>& colours,
                              std::map<std::string, FlightTrace>& paper) {
  ProblemFlights flights;
  try {
    for (const OptimizerResults& o : analysis.optimizers) {
      if (!o.best_record || o.best_record->best_gains.empty()) continue;
      FlownGains flown;
      flown.label = o.optimizer;
      flown.colour = colours.at(o.optimizer);
      flown.seed = o.best_record->seed;
      for (const std::string& scenario : kGeneralisationTrajectories)
        flown.traces[scenario] = thin_trace(
            simulator.fly(analysis.problem, o.best_record->best_gains, scenario), kPlotSamples);
      flights.flown.push_back(std::move(flown));
    }
  } catch (const std::invalid_argument& e) {
    flights.flown.clear();
    flights.note = std::string("The best gains could not be flown: ") + e.what() + ".";
    return flights;
  }
  if (flights.flown.empty()) {
    flights.note = "No record of this problem holds gains (it is not a quadrotor problem).";
    return flights;
  }
  FlownGains paper_gains;
  paper_gains.label = "paper gains";
  paper_gains.colour = kPaperColour;
  paper_gains.paper = true;
  for (const std::string& scenario : kGeneralisationTrajectories) {
    if (!paper.count(scenario))
      paper[scenario] = thin_trace(simulator.fly_paper_gains(scenario), kPlotSamples);
    paper_gains.traces[scenario] = paper[scenario];
  }
  flights.flown.push_back(std::move(paper_gains));
  return flights;
}

}  // namespace quadtune::reports
