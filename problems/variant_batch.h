#pragma once

// One set of gains flown under several settings at once, one setting per SIMD lane: the flights
// of a variant set (docs/model.md section 10), which differ in model error, motor_tau, drag,
// control delay and their noise and wind tables, side by side (plant/flight_loop.h with the lane
// type the batch itself). The reference trajectory and the controller are shared.
//
// Each lane's result is the one simulate_quadrotor gives for its settings alone, bit for bit (the
// same failing step for a diverged flight): every lane's parameters are computed as the single
// flight computes them, and the step does the same operations on them, one sin and cos
// (plant/sincos.h) included.

#include <cstddef>
#include <span>
#include <vector>

#include "quadtune/controllers/gains.h"
#include "quadtune/plant/reference_table.h"
#include "quadtune/plant/simulator.h"
#include "quadtune/problems/lane_residuals.h"
#include "quadtune/problems/model_settings.h"

namespace quadtune {

// Whether flights under settings a and b can share a batch: they differ at most in what each
// lane holds for itself (docs/model.md section 9.1 motor_tau but not whether the rotors lag, 9.2
// control_delay, 9.3-9.4 the noise levels, disturbance_seed, drag, wind and turbulence but not
// whether there is noise or drag, 9.5 the scales).
bool can_share_lanes(const ModelSettings& a, const ModelSettings& b);

// simulate_quadrotor(settings[i], table, gains) for every i, through the flight loop. Each run of
// consecutive settings that can share lanes streams through the batch_lane_count() lanes: a lane
// whose flight has diverged or finished takes the next settings (refill), at the next step or
// control instant. The disturbance tables read are those of flights of
// `table_steps` steps (at least table.steps(); 0 means table.steps()): a longer flight's tables
// begin with a shorter one's, so flights of several lengths can share one table per settings.
// With `residuals` (one per settings, or empty), each flight's residual samples go to its sink
// (problems/lane_residuals.h).
std::vector<SimulationResult<double>> simulate_variants_batch(
    std::span<const ModelSettings> settings, const ReferenceTable& table,
    const LoopGains<double>& gains, long table_steps = 0,
    std::span<const ResidualSink> residuals = {});

}  // namespace quadtune
