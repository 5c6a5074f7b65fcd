#pragma once

// One Summary out of every run (docs/design.md section 3, after Ceres): why it stopped, the best
// point, what it cost and how it got there. A run never throws for a numerical failure; it says so
// here.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace quadtune {

enum class Termination {
  kConverged,          // the algorithm's own convergence test held
  kBudgetExhausted,    // every allowed evaluation was spent, or what is left cannot pay for the
                       // algorithm's next step (`ceres` leaves less than a difference Jacobian)
  kStoppedByObserver,  // an observer asked to stop (target reached, time limit, ...)
  kFailed,             // the algorithm failed; best_x is still the best point seen
};

const char* termination_name(Termination t);

// (evaluations so far, best f so far), recorded at every improvement.
using HistoryPoint = std::pair<std::size_t, double>;

struct Summary {
  std::string optimizer;
  nlohmann::ordered_json options = nlohmann::ordered_json::object();  // resolved values
  std::string problem;
  std::uint64_t seed = 0;
  std::size_t budget = 0;

  Termination termination = Termination::kBudgetExhausted;
  std::string message;         // what the algorithm said, or why it failed
  std::vector<double> best_x;  // empty when nothing was evaluated
  double best_f = std::numeric_limits<double>::infinity();
  std::size_t evaluations = 0;
  std::size_t gradient_evaluations = 0;
  std::size_t restarts = 0;
  std::size_t generations = 0;
  double wall_seconds = 0.0;
  std::vector<HistoryPoint> history;
};

}  // namespace quadtune
