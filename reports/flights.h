#pragma once

// The best gains of each optimizer on one problem (its best record over seeds), and the paper's
// gains, flown once, nominally, on the training trajectory and the paper's others (docs/model.md
// section 6) for the table of the paper's trajectories and the paper's figures.

#include <map>
#include <string>
#include <vector>

#include "quadtune/reports/analysis.h"
#include "quadtune/reports/flight_traces.h"

namespace quadtune::reports {

// Every scenario of the generalisation table, and those of the paper's figures (Table II).
inline const std::vector<std::string> kGeneralisationTrajectories = {"step", "figure8", "helix",
                                                                     "square"};
inline const std::vector<std::string> kPaperTrajectories = {"figure8", "helix", "square"};

struct FlownGains {
  std::string label;   // the optimizer, or "paper gains"
  std::string colour;  // the optimizer's colour in every figure
  bool paper = false;
  unsigned long long seed = 0;                // of the best record
  std::map<std::string, FlightTrace> traces;  // by scenario, thinned for plotting

  // J on the paper's trajectories (all but step), flown once nominally, summed.
  double paper_trajectories_j() const;
  bool diverges_anywhere() const;
};

struct ProblemFlights {
  std::vector<FlownGains> flown;  // the optimizers in the campaign's order, then the paper's gains
  std::string note;               // why there is nothing to fly, when so
};

// Samples kept per trace for the figures.
inline constexpr std::size_t kPlotSamples = 600;

// Flies the best gains of every optimizer of `analysis` that recorded them. `colours` maps each
// optimizer to its colour; `paper` caches the paper's gains' flights across problems.
ProblemFlights fly_best_gains(const ProblemAnalysis& analysis, const FlightSimulator& simulator,
                              const std::map<std::string, std::string>& colours,
                              std::map<std::string, FlightTrace>& paper);

}  // namespace quadtune::reports
