#pragma once

// What a flight under the realism settings of docs/model.md section 9 reads besides its reference
// table: the control schedule in whole dt steps (9.2), and the measurement noise (9.3) and the
// air's velocity (9.4) tabulated once per (settings, seed, scenario length) and shared, as the
// reference tables are (plant/reference_table_cache.h): every candidate, in every lane and on
// every thread, reads the same values (common random numbers).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "quadtune/plant/closed_loop.h"
#include "quadtune/plant/flight_loop.h"

namespace quadtune {

// `seconds` as a whole number of dt steps (to 1e-9 relative), or nothing.
std::optional<long> whole_steps(double seconds, double dt);

// The control period and delay of the settings in steps; the settings must be valid.
ControlSchedule control_schedule(const PlantSettings& settings);

struct DisturbanceTable {
  // 9.3: 12 draws n ~ N(0, sigma^2) per noise instant (per node, or per control instant), empty
  // without noise. Drawn from disturbance_seed's noise stream: all 12 channels at each instant,
  // so that turning one channel off leaves the others' draws alone.
  std::vector<double> noise;
  // 9.4: the mean wind plus Dryden turbulence (3 components) during each step n = 0..K, empty
  // without drag. From disturbance_seed's turbulence stream.
  std::vector<double> wind;

  FlightDisturbances view() const {
    return {noise.empty() ? nullptr : noise.data(), wind.empty() ? nullptr : wind.data()};
  }
};

// Builds the tables for a flight of `steps` dt steps.
DisturbanceTable make_disturbance_table(const PlantSettings& settings, long steps);

// The same, built on first use and shared afterwards. Thread-safe.
std::shared_ptr<const DisturbanceTable> shared_disturbance_table(const PlantSettings& settings,
                                                                 long steps);

}  // namespace quadtune
