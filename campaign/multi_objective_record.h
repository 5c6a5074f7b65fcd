#pragma once

// The `mo` field of a multi-objective run's result record (docs/multi-objective.md): the objective
// names, the hypervolume frame (with its source and the reference front's hypervolume), the final
// hypervolume and its history against evaluations, the final non-dominated set (each point's
// objective vector, coordinates and the evaluation that found it), and three points of the front
// with the held-out test of each for a quadrotor problem (docs/model.md section 10):
//
//   best_<objective 0>  the front's lowest first objective (best_J)
//   best_<objective 1>  its lowest second objective (best_effort)
//   knee                the point farthest from the line between those two, in normalised
//                       objectives, on the ideal's side (optimizers/pareto.h, front_points)
//
// The three are chosen among the front's points inside the reference box (those the hypervolume
// counts: a diverged flight's penalty puts a point outside it), or from the whole front where
// none is inside. The rest of the record (best_f, best_x, history, generalisation, held_out) is
// the first objective's, as in a single-objective record.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/optimizers/multi_objective_summary.h"

namespace quadtune {

// One of the front's three points: its name, its index into the summary's front.
struct FrontPoint {
  std::string name;
  std::size_t index = 0;
};
// The three points of a non-empty front, in the order above.
std::vector<FrontPoint> representative_points(const MultiObjectiveSummary& summary);

// What a point of the front adds for a quadrotor problem: its full gain vector and held-out test
// (null where there is none).
struct PointExtras {
  std::vector<double> gains;
  nlohmann::ordered_json held_out;
};
using PointExtrasOf = std::function<PointExtras(const std::vector<double>& x)>;

// The `mo` object; `extras` (may be empty) is called once per distinct point of the three.
nlohmann::ordered_json multi_objective_record(const MultiObjectiveSummary& summary,
                                              const PointExtrasOf& extras,
                                              std::optional<int> function_id);

}  // namespace quadtune
