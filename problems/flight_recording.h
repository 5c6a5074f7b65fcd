#pragma once

// One closed-loop flight sample by sample: the time series that `quadtune simulate --csv` writes
// and that the report's figures plot (cli/report_flights.h).

#include <array>
#include <functional>

#include "quadtune/controllers/gains.h"
#include "quadtune/plant/plant_state.h"
#include "quadtune/plant/reference_stream.h"
#include "quadtune/plant/reference_table.h"
#include "quadtune/plant/simulator.h"
#include "quadtune/plant/trajectory.h"
#include "quadtune/problems/model_settings.h"

namespace quadtune {

struct FlightSample {
  double t = 0.0;
  PlantState<double> state{};
  RawReference raw;                                   // the reference before the prefilter
  std::array<double, kReferenceChannels> filtered{};  // x_f, y_f, z_f, psi_f
  double phi_command = 0.0, theta_command = 0.0;      // the attitude commands phi_d, theta_d
  BodyInputs<double> body{};                          // u1..u4 as they act on the body
  // docs/model.md section 9: the rotor speeds (the actual ones when lagged, else the commanded
  // ones, sqrt(max(W_i^2, 0))), the air's velocity, and the plant state the controller measured.
  std::array<double, 4> rotor_speeds{};
  std::array<double, 3> wind{};
  PlantState<double> measured{};
};

using FlightSampleSink = std::function<void(const FlightSample&)>;

// Simulates the quadrotor under `gains` on `table`'s scenario, handing every sample from t = 0 to
// `sink` (the last one is the state where a diverging run stopped being sampled). It flies the
// flight loop of docs/model.md section 9 whatever the settings, so the result has the flight
// metrics; at the default settings its J is the idealised loop's, bit for bit.
SimulationResult<double> simulate_recorded(const ModelSettings& settings,
                                           const ReferenceTable& table,
                                           const LoopGains<double>& gains,
                                           const FlightSampleSink& sink);
// The same flight, sample for sample and bit for bit, on a single flight's ReferenceStream
// (plant/reference_stream.h): no table is built.
SimulationResult<double> simulate_recorded(const ModelSettings& settings,
                                           const ReferenceStream& stream,
                                           const LoopGains<double>& gains,
                                           const FlightSampleSink& sink);

}  // namespace quadtune
