#pragma once

// The result record (docs/cli.md): one JSON object per run, one line in results.jsonl.
// Readers must ignore fields they do not know; the required ones are
//   optimizer, options, problem, seed, budget, evaluations, gradient_evaluations, best_f, best_x,
//   termination, wall_s, history, generalisation (quadrotor problems only), version, host;
// quadrotor problems also have held_out (their best point on the test set, docs/model.md section
// 10), and multi-objective problems `mo` (campaign/multi_objective_record.h). Single-objective runs
// through run_tuning (campaign/tuning_run.h) also have cost: the optimizer's own CPU time outside
// evaluations, and the calls of each evaluation path, next to the evaluation counts.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/optimizers/summary.h"

namespace quadtune {

using ScenarioScores = std::vector<std::pair<std::string, double>>;

// What a run cost its optimizer, as docs/cli.md, result record "cost" asks: the CPU time of the
// run's thread outside the problem's callbacks (so not the evaluations, nor the waits inside them
// for lanes shared with other cells), and how many points went through each evaluation path, so
// that a reader can add the problem's own cost per evaluation on each path.
struct OptimizerCost {
  double optimizer_cpu_s = 0.0;
  std::size_t objective_calls = 0;  // the scalar path, one point a call
  std::size_t batch_calls = 0;      // the batch path, and the points it evaluated
  std::size_t batch_points = 0;
  std::size_t residual_calls = 0;  // residuals (the scalar path, in residual form)
  std::size_t jacobian_calls = 0;  // residuals with their exact Jacobian (autodiff)
  std::size_t gradient_calls = 0;  // the objective with its exact gradient (autodiff)
  // Of objective_calls and batch_points, those answered from the run's memory of points it had
  // already evaluated, without a flight (optimizers/evaluation_memory.h).
  std::size_t repeated_objective = 0;
  std::size_t repeated_batch_points = 0;
};

struct RecordExtras {
  ScenarioScores generalisation;  // empty for test functions: the field is then omitted
  // The held-out test of the best point (problems/held_out.h, docs/cli.md, result record); null for
  // test functions: the field is then omitted.
  nlohmann::ordered_json held_out;
  std::vector<double> best_gains;     // the full gain vector, for quadrotor problems
  std::optional<OptimizerCost> cost;  // the field is omitted without it
  // A multi-objective run's front, hypervolume and three points
  // (campaign/multi_objective_record.h); null for a single-objective run: the field `mo` is then
  // omitted.
  nlohmann::ordered_json multi_objective;
};

nlohmann::ordered_json result_record(const Summary& summary, const RecordExtras& extras = {});

// This machine's host name, for provenance.
std::string host_name();

}  // namespace quadtune
