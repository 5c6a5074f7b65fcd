#pragma once

// The report's FlightSimulator (reports/flight_traces.h) on the quadtune model: a record's best
// gains, in its problem's gain layout, flown on a scenario with the simulation the tuning problems
// use, J the joint fitness of docs/model.md section 7. And its EvaluationTimer
// (reports/evaluation_timer.h): a problem's own cost per evaluation on each path, timed here.

#include "quadtune/problems/model_settings.h"
#include "quadtune/reports/evaluation_timer.h"
#include "quadtune/reports/flight_traces.h"

namespace quadtune {

class QuadrotorFlights : public reports::FlightSimulator {
 public:
  explicit QuadrotorFlights(ModelSettings settings = {}) : settings_(std::move(settings)) {}

  reports::FlightTrace fly(const std::string& problem, std::span<const double> best_gains,
                           const std::string& scenario) const override;
  reports::FlightTrace fly_paper_gains(const std::string& scenario) const override;

 private:
  reports::FlightTrace fly_layout(GainLayout layout, std::span<const double> gains,
                                  const std::string& scenario) const;

  ModelSettings settings_;
};

// Times each asked-for path of a problem (any make_problem name) on this thread: thread CPU time
// over repeated calls at a stable point (a quadrotor problem's paper gains, scaled by up to +-10%
// across a batch; a test function's box centre), after one call to warm up, until at least
// `seconds` have passed and at least two calls were made.
class ProblemTimer : public reports::EvaluationTimer {
 public:
  explicit ProblemTimer(double seconds = 0.2, ModelSettings settings = {})
      : seconds_(seconds), settings_(std::move(settings)) {}
  reports::PathSeconds time(const std::string& problem,
                            const reports::EvaluationPaths& paths) const override;
  std::string method() const override;

 private:
  double seconds_;
  ModelSettings settings_;
};

}  // namespace quadtune
