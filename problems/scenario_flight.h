#pragma once

// One flight of a scenario under a gain vector, as `quadtune simulate` flies it: what its --json
// prints and the columns its --csv writes, shared with the Python package's simulate()
// (python/src/flight_bindings.cpp), so that both give the same numbers.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/controllers/gains.h"
#include "quadtune/problems/flight_recording.h"
#include "quadtune/problems/model_settings.h"

namespace quadtune {

inline constexpr std::size_t kFlightColumnCount = 46;

// The --csv columns in order: t, the state, the raw (_d) and prefiltered (_f) references, the
// attitude commands (_c), the acting inputs u1..u4, the rotor speeds W1..W4, the wind and the
// measured state (_m).
const std::array<const char*, kFlightColumnCount>& flight_columns();
// A sample's values in the order of flight_columns().
std::array<double, kFlightColumnCount> flight_column_values(const FlightSample& sample);

// A gain vector to fly: 12 values in the shared layout, or 18 in the independent one (step18's).
struct FlightGains {
  GainLayout layout = GainLayout::kShared12;
  std::vector<double> values;
};

// `--gains`' text: "paper", or 12 or 18 comma-separated gains. Throws std::invalid_argument with
// one line otherwise (parse_gains' messages for a bad number).
FlightGains parse_flight_gains(const std::string& text);
// 12 or 18 values; throws std::invalid_argument for another count.
FlightGains flight_gains(std::span<const double> values);

// Flies `scenario` under `gains` with `settings` (valid, validate() of problems/model_settings.h),
// handing every sample to `sink` (if set), and returns the --json object but its `version`:
// scenario, J, rmse, diverged, t_fail, steps, planned_steps, T, dt, gains and metrics
// (docs/model.md section 9.6; for `step` also each channel's step response). Throws
// std::invalid_argument for an unknown scenario.
nlohmann::ordered_json fly_scenario(const std::string& scenario, const FlightGains& gains,
                                    const ModelSettings& settings, const FlightSampleSink& sink);

}  // namespace quadtune
