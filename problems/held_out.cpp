#include "quadtune/problems/held_out.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "quadtune/plant/reference_table_cache.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/variant_batch.h"
#include "quadtune/util/remembered.h"

namespace quadtune {
namespace {

double mean_of(std::span<const double> values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

HeldOutFlight outcome(const SimulationResult<double>& run) {
  HeldOutFlight f;
  f.diverged = run.diverged;
  if (run.diverged) return f;
  for (int loop : kJointFitnessLoops) f.j += run.rmse[static_cast<std::size_t>(loop)];
  f.effort = run.effort;
  f.saturation = run.saturation;
  return f;
}

nlohmann::ordered_json value_or_null(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

TrajectoryStatistics trajectory_statistics(std::string trajectory,
                                           std::span<const HeldOutFlight> flights) {
  TrajectoryStatistics t;
  t.trajectory = std::move(trajectory);
  t.flights = flights.size();
  std::vector<double> j, effort, saturation;
  for (const HeldOutFlight& f : flights) {
    if (f.diverged) {
      ++t.failures;
      continue;
    }
    j.push_back(f.j);
    effort.push_back(f.effort);
    saturation.push_back(f.saturation);
  }
  t.failure_rate = static_cast<double>(t.failures) / static_cast<double>(t.flights);
  if (j.empty()) return t;
  std::sort(j.begin(), j.end(), std::greater<>());
  const std::size_t tail = static_cast<std::size_t>(std::ceil(0.2 * static_cast<double>(j.size())));
  t.mean_j = mean_of(j);
  t.worst_j = j.front();
  t.cvar_j = mean_of(std::span<const double>(j).first(tail));
  t.mean_effort = mean_of(effort);
  t.mean_saturation = mean_of(saturation);
  return t;
}

HeldOut combine_trajectories(std::vector<TrajectoryStatistics> trajectories) {
  HeldOut h;
  h.trajectories = std::move(trajectories);
  double sum = 0.0;
  bool every_mean = true;
  for (const TrajectoryStatistics& t : h.trajectories) {
    h.flights += t.flights;
    h.failures += t.failures;
    if (t.mean_j)
      sum += *t.mean_j;
    else
      every_mean = false;
  }
  if (h.flights > 0)
    h.failure_rate = static_cast<double>(h.failures) / static_cast<double>(h.flights);
  if (every_mean && !h.trajectories.empty())
    h.mean_j = sum / static_cast<double>(h.trajectories.size());
  return h;
}

HeldOut held_out_test(std::span<const ModelSettings> variants, const LoopGains<double>& gains,
                      const std::vector<std::string>& trajectories) {
  const auto started = std::chrono::steady_clock::now();
  if (variants.empty()) throw std::invalid_argument("a held-out test needs variants");
  const PlantSettings& plant = variants.front().plant;
  for (const ModelSettings& v : variants)
    if (!(v.plant.dt == plant.dt && v.plant.prefilter == plant.prefilter))
      throw std::invalid_argument("the held-out variants must share dt and the prefilter");
  std::vector<std::shared_ptr<const ReferenceTable>> tables;
  long longest = 0;
  for (const std::string& name : trajectories) {
    tables.push_back(shared_reference_table(name, plant.prefilter, plant.dt));
    longest = std::max(longest, tables.back()->steps());
  }
  std::vector<TrajectoryStatistics> statistics;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    std::vector<HeldOutFlight> flights;
    for (const SimulationResult<double>& run :
         simulate_variants_batch(variants, *tables[i], gains, longest))
      flights.push_back(outcome(run));
    statistics.push_back(trajectory_statistics(trajectories[i], flights));
  }
  HeldOut h = combine_trajectories(std::move(statistics));
  h.variants = variants.size();
  h.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return h;
}

HeldOut held_out_test(const ModelSettings& base, const VariantSet& set,
                      const LoopGains<double>& gains,
                      const std::vector<std::string>& trajectories) {
  const auto started = std::chrono::steady_clock::now();
  std::vector<ModelSettings> variants;
  for (const Variant& v : set.variants) variants.push_back(apply_variant(base, v));
  HeldOut h = held_out_test(variants, gains, trajectories);
  h.distribution = set.distribution;
  h.set_seed = set.set_seed;
  h.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return h;
}

nlohmann::ordered_json to_json(const HeldOut& h) {
  nlohmann::ordered_json trajectories = nlohmann::ordered_json::object();
  for (const TrajectoryStatistics& t : h.trajectories)
    trajectories[t.trajectory] = {{"flights", t.flights},
                                  {"failures", t.failures},
                                  {"failure_rate", t.failure_rate},
                                  {"mean_J", value_or_null(t.mean_j)},
                                  {"worst_J", value_or_null(t.worst_j)},
                                  {"cvar_J", value_or_null(t.cvar_j)},
                                  {"mean_effort", value_or_null(t.mean_effort)},
                                  {"mean_saturation", value_or_null(t.mean_saturation)}};
  return {{"distribution", h.distribution},
          {"set_seed", h.set_seed},
          {"variants", h.variants},
          {"flights", h.flights},
          {"failures", h.failures},
          {"failure_rate", h.failure_rate},
          {"mean_J", value_or_null(h.mean_j)},
          {"trajectories", trajectories},
          {"seconds", h.seconds}};
}

HeldOut remembered_held_out_test(const ModelSettings& base, const LoopGains<double>& gains) {
  static Remembered<HeldOut> tests(4096);  // a few kB each
  double values[3 * kLoopCount];
  for (std::size_t loop = 0; loop < gains.size(); ++loop) {
    values[3 * loop] = gains[loop].kp;
    values[3 * loop + 1] = gains[loop].ki;
    values[3 * loop + 2] = gains[loop].kd;
  }
  const auto started = std::chrono::steady_clock::now();
  bool flown = false;
  HeldOut h = tests.get(bits_key(to_json(base).dump(), values), [&] {
    flown = true;
    return held_out_test(base, test_set(), gains);
  });
  // A remembered test's time is the lookup's.
  if (!flown)
    h.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return h;
}

nlohmann::ordered_json held_out_record(const QuadrotorTuningProblem& problem,
                                       std::span<const double> x) {
  return to_json(remembered_held_out_test(problem.settings(), problem.loop_gains(x)));
}

}  // namespace quadtune
