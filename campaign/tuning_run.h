#pragma once

// One optimizer on one named problem, with what its result record needs beyond the Summary: for
// quadrotor problems, the full gain vector, the generalisation scores and the held-out test
// (problems/held_out.h; not for a run stopped by an observer); for multi-objective problems (mo:P,
// zdt1:N) the `mo` field (campaign/multi_objective_record.h). `quadtune tune` and the campaign
// runner both run cells through here.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "quadtune/campaign/result_record.h"
#include "quadtune/optimizers/minimize.h"
#include "quadtune/problems/model_settings.h"

namespace quadtune {

struct TuningRun {
  Summary summary;
  RecordExtras extras;
};

class SharedEvaluator;

// Whether a campaign shares `problem`'s evaluations in lanes: the quadrotor problems do. A test
// function costs nanoseconds a point, which a batch cannot save, and its points would queue for a
// core behind other problems' flights (a sphere cell beside step cells went at the step batches'
// pace); such a cell runs alone on a core (SharedEvaluator::run_on_core).
bool shares_lanes(std::string_view problem);

// Throws std::invalid_argument for an unknown problem or one the optimizer cannot run on. With
// `lanes`, the run's objective evaluations share SIMD lanes with other cells' (a campaign's
// --lane-sharing, campaign/shared_evaluator.h; the campaign passes them for the problems that
// shares_lanes); the run is the same either way.
TuningRun run_tuning(const Optimizer& optimizer, std::string_view problem,
                     const ModelSettings& settings, std::size_t budget, std::uint64_t seed,
                     std::vector<Observer*> observers = {}, SharedEvaluator* lanes = nullptr);

}  // namespace quadtune
