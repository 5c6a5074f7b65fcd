#pragma once

// One optimizer on one named problem, with what its result record needs beyond the Summary: for
// quadrotor problems, the full gain vector, the generalisation scores and the held-out test
// (problems/held_out.h; not for a run stopped by an observer). `quadtune tune` and the campaign
// runner both run cells through here.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "problems/model_settings.h"
#include "campaign/result_record.h"
#include "optimizers/minimize.h"

namespace quadtune {

struct TuningRun {
  Summary summary;
  RecordExtras extras;
};

// Throws std::invalid_argument for an unknown problem or one the optimizer cannot run on.
TuningRun run_tuning(const Optimizer& optimizer, std::string_view problem,
                     const ModelSettings& settings, std::size_t budget, std::uint64_t seed,
                     std::vector<Observer*> observers = {});

}  // namespace quadtune
