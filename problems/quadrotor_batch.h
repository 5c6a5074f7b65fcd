#pragma once

// The quadrotor fitness for many candidates at once: the templated closed loop on
// xsimd::batch<double>, one candidate per SIMD lane (plant/batch_simulator.h, docs/design.md
// section 5.4). The problems' Problem::batch_objective (problems/problem_registry.cpp).
//
// Any number of candidates, streamed through the batch_lane_count() lanes: a lane whose candidate
// has diverged or finished takes the next one (refill): at once in the idealised loop
// (run_refilling_batch), at the next step or control instant in the flight loop (realism
// settings, run_refilling_flight_batch). A batch of 8 lanes costs about 2 ms for
// `step`, less than one scalar evaluation (2.6 ms), so the lanes beat the scalar path even for a
// single candidate. A candidate's result does not depend on its lane, its group or the other
// candidates.
//
// Each lane's J is the scalar path's (QuadrotorTuningProblem::operator()) bit for bit, nominal and
// under every realism setting, with the same failing step and so the same penalty for a diverged
// run: the lanes and the scalar path run the same floating-point operations, one sin and cos
// (plant/sincos.h) included, at any lane count (tests/test_one_arithmetic.cpp).

#include <cstddef>
#include <span>
#include <vector>

#include "quadtune/optimizers/problem.h"
#include "quadtune/plant/reference_table.h"
#include "quadtune/plant/simulator.h"
#include "quadtune/problems/model_settings.h"
#include "quadtune/problems/tuning_problem.h"

namespace quadtune {

// Candidates per SIMD batch: 8 with AVX-512, 4 with AVX2, 2 with SSE2.
std::size_t batch_lane_count();

// simulate_quadrotor for each set of gains, the sets side by side in SIMD lanes. With
// `flight_metrics`, settings that would fly the idealised loop fly the flight loop, which gives
// the same runs bit for bit and measures the effort and saturation (docs/model.md section 9.6).
std::vector<SimulationResult<double>> simulate_quadrotor_batch(
    const ModelSettings& settings, const ReferenceTable& table,
    std::span<const LoopGains<double>> gains, bool flight_metrics = false);

// The run of every flight of `problem` (QuadrotorTuningProblem::flights()) at every point, point
// after point (runs[i * flights + f]), through the lanes as evaluate_quadrotor_batch flies them.
// Throws std::invalid_argument, as the problem does, for a wrong dimension or a non-finite gain,
// before anything is simulated.
std::vector<SimulationResult<double>> simulate_problem_batch(const QuadrotorTuningProblem& problem,
                                                             const PointSet& points,
                                                             bool flight_metrics = false);

// values[i] = problem(points[i]) for every point, through the lanes. Throws
// std::invalid_argument, as the problem does, for a wrong dimension or a non-finite gain, before
// anything is simulated.
//
// A robust problem's flights go through the lanes one of two ways, whichever takes fewer passes
// of the lanes (variants_side_by_side): the points side by side, one pass per flight (8 points
// fill the lanes), or each point's variants side by side, one pass per point and scenario (its
// 16 variants fill them; a pass with a lane's own settings costs about 1.5 times one with shared
// settings, BM_RobustStepPoint against BM_RobustStepBatch). So a few points, a partial batch
// of the shared lanes or a single point, do not each take a pass per flight.
void evaluate_quadrotor_batch(const QuadrotorTuningProblem& problem, const PointSet& points,
                              std::span<double> values);

// QuadrotorTuningProblem::residuals at every point, through the lanes, bit for bit: targets[i]
// receives point i's residuals unless its data is null, outcomes[i] its J and whether no flight
// diverged. For a diverged flight the samples from its failing step on are left as they were.
// Throws as evaluate_quadrotor_batch.
void evaluate_quadrotor_residual_batch(const QuadrotorTuningProblem& problem,
                                       const PointSet& points,
                                       std::span<const ResidualTarget> targets,
                                       std::span<ResidualOutcome> outcomes);

// Whether evaluate_quadrotor_batch flies `points` points of `problem` with each point's variants
// side by side rather than the points side by side.
bool variants_side_by_side(const QuadrotorTuningProblem& problem, std::size_t points);

}  // namespace quadtune
