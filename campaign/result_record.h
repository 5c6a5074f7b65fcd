#pragma once

// The result record of DESIGN.md section 6: one JSON object per run, one line in results.jsonl.
// Readers must ignore fields they do not know; the required ones are
//   optimizer, options, problem, seed, budget, evaluations, gradient_evaluations, best_f, best_x,
//   termination, wall_s, history, generalisation (quadrotor problems only), version, host;
// quadrotor problems also have held_out (their best point on the test set, MODEL.md section 10),
// and multi-objective problems `mo` (campaign/multi_objective_record.h).

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "optimizers/summary.h"

namespace quadtune {

using ScenarioScores = std::vector<std::pair<std::string, double>>;

struct RecordExtras {
  ScenarioScores generalisation;  // empty for test functions: the field is then omitted
  // The held-out test of the best point (problems/held_out.h, INTERFACES.md section 2); null for
  // test functions: the field is then omitted.
  nlohmann::ordered_json held_out;
  std::vector<double> best_gains;  // the full gain vector, for quadrotor problems
  // A multi-objective run's front, hypervolume and three points
  // (campaign/multi_objective_record.h); null for a single-objective run: the field `mo` is then
  // omitted.
  nlohmann::ordered_json multi_objective;
};

nlohmann::ordered_json result_record(const Summary& summary, const RecordExtras& extras = {});

// This machine's host name, for provenance.
std::string host_name();

}  // namespace quadtune
