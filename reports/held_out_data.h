#pragma once

// A result record's `held_out` object (docs/model.md section 10; the schema agreed in the
// campaign's record writer): the run's best gains flown on the test set, 32 variants of the
// distribution `flight` on step, figure8, helix and square. The report's robustness part reads only
// this.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace quadtune::reports {

// The test-set trajectories in the order the record writer flies them.
inline const std::vector<std::string> kHeldOutTrajectories = {"step", "figure8", "helix", "square"};

// One trajectory of the test set. The J statistics, effort and saturation are over the variants
// that did not diverge (the survivors), nullopt where none survived.
struct HeldOutTrajectory {
  std::string name;
  unsigned long long flights = 0, failures = 0;
  double failure_rate = 0.0;
  std::optional<double> mean_j, worst_j, cvar_j, mean_effort, mean_saturation;
};

struct HeldOut {
  std::string distribution;
  unsigned long long set_seed = 0, variants = 0, flights = 0, failures = 0;
  double failure_rate = 0.0;     // over all flights
  std::optional<double> mean_j;  // the mean of the trajectories' mean_j; nullopt if any is
  std::vector<HeldOutTrajectory> trajectories;  // kHeldOutTrajectories first, in that order
  double seconds = 0.0;                         // wall time of the test (not deterministic)

  const HeldOutTrajectory* find(const std::string& trajectory) const;
};

// The record's held_out: nullopt where the field is absent or null (a record of an older
// campaign, or of a problem that is not a quadrotor one). Throws std::invalid_argument for a
// malformed one (a count that is not a non-negative integer, more failures than flights, a rate
// outside [0, 1], a J that is neither a finite number nor null), which makes the line not a record,
// as a malformed history or seed does (reports/campaign_data.h).
std::optional<HeldOut> parse_held_out(const nlohmann::json& record);

}  // namespace quadtune::reports
