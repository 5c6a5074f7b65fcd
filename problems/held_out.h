#pragma once

// The held-out test of docs/model.md section 10: one gain vector flown under every variant of a
// test set on each of `step`, `figure8`, `helix` and `square`, and per trajectory the failure rate
// and, over the variants that survived, the mean, worst and CVaR of J and the mean effort and
// saturation (9.6). J is the trajectory's plain J (section 7: J_x + J_y + J_z + J_psi, no effort
// term, no penalty): a mean with the divergence penalty in it would only count divergences.
//
// The variants fly side by side in SIMD lanes (problems/variant_batch.h), 32 variants in 4
// passes per trajectory, each variant's disturbance tables built once for the longest trajectory
// and shared (plant/flight_loop.h reads a shorter flight's from their start).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/controllers/gains.h"
#include "quadtune/problems/model_settings.h"
#include "quadtune/problems/tuning_problem.h"
#include "quadtune/problems/variants.h"

namespace quadtune {

// The trajectories of the held-out test, in the order of the record.
inline const std::vector<std::string> kHeldOutTrajectories = {"step", "figure8", "helix", "square"};

// What the statistics read of one flight.
struct HeldOutFlight {
  bool diverged = false;
  double j = 0.0;  // the plain J (survivors only)
  double effort = 0.0;
  double saturation = 0.0;
};

struct TrajectoryStatistics {
  std::string trajectory;
  std::size_t flights = 0;
  std::size_t failures = 0;  // diverged flights
  double failure_rate = 0.0;
  // Over the n survivors, none when n = 0. CVaR: the mean of the worst ceil(0.2 n) J.
  std::optional<double> mean_j, worst_j, cvar_j, mean_effort, mean_saturation;
};

// The statistics of one trajectory's flights (at least one).
TrajectoryStatistics trajectory_statistics(std::string trajectory,
                                           std::span<const HeldOutFlight> flights);

struct HeldOut {
  std::string distribution;  // of the test set, "flight"
  std::uint64_t set_seed = 0;
  std::size_t variants = 0;
  std::size_t flights = 0;   // variants x trajectories
  std::size_t failures = 0;  // over every flight
  double failure_rate = 0.0;
  // The mean over the trajectories of their survivors' mean J; none if one has no survivor.
  std::optional<double> mean_j;
  std::vector<TrajectoryStatistics> trajectories;
  double seconds = 0.0;  // the test's wall time
};

// The overall figures from the per-trajectory statistics.
HeldOut combine_trajectories(std::vector<TrajectoryStatistics> trajectories);

// The held-out test of `gains` under each of `variants` (full settings, the variant applied on
// top of the run's own) on each trajectory; distribution and set_seed are left to the caller.
// The variants must share the first one's dt and prefilter (the reference tables').
HeldOut held_out_test(std::span<const ModelSettings> variants, const LoopGains<double>& gains,
                      const std::vector<std::string>& trajectories = kHeldOutTrajectories);

// The held-out test of `gains` on a variant set (the record's: test_set(), problems/variants.h),
// each variant applied on top of `base`.
HeldOut held_out_test(const ModelSettings& base, const VariantSet& set,
                      const LoopGains<double>& gains,
                      const std::vector<std::string>& trajectories = kHeldOutTrajectories);

// The record's `held_out` object (docs/cli.md, result record): none-valued statistics are null.
nlohmann::ordered_json to_json(const HeldOut& held_out);

// held_out_test(base, test_set(), gains), remembered for the process's life: the same settings
// and gains (bit for bit) again give the first test's result without flying it, its `seconds`
// then the lookup's. The test is deterministic, so nothing else differs.
HeldOut remembered_held_out_test(const ModelSettings& base, const LoopGains<double>& gains);

// The record's `held_out` of a quadrotor problem's point x: the test set (test_set()) flown on
// top of the problem's settings, under x completed with the untuned gains.
nlohmann::ordered_json held_out_record(const QuadrotorTuningProblem& problem,
                                       std::span<const double> x);

}  // namespace quadtune
