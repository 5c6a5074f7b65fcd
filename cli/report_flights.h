#pragma once

// The report's FlightSimulator (reports/flight_simulator.h) on the quadtune model: a record's best
// gains, in its problem's gain layout, flown on a scenario with the simulation the tuning problems
// use, J the joint fitness of MODEL.md section 7.

#include "problems/model_settings.h"
#include "reports/flight_simulator.h"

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

}  // namespace quadtune
