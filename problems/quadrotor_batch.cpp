#include "quadtune/problems/quadrotor_batch.h"

#include <algorithm>
#include <array>

#include "quadtune/plant/batch_simulator.h"
#include "quadtune/plant/flight_batch_simulator.h"
#include "quadtune/problems/lane_residuals.h"
#include "quadtune/problems/quadrotor_simulation.h"
#include "quadtune/problems/robust_problem.h"
#include "quadtune/problems/variant_batch.h"

namespace quadtune {
namespace {

using Batch = xsimd::batch<double>;
constexpr std::size_t kLanes = Batch::size;

// The gain sets in a batch's lanes, lane by lane.
class LaneGainSets {
 public:
  // gains[lane] in each lane; the last one in the lanes beyond gains.size().
  explicit LaneGainSets(std::span<const LoopGains<double>> gains) {
    for (std::size_t lane = 0; lane < kLanes; ++lane)
      set(lane, gains[std::min(lane, gains.size() - 1)]);
  }
  void set(std::size_t lane, const LoopGains<double>& g) {
    for (int loop = 0; loop < kLoopCount; ++loop) {
      kp_[loop][lane] = g[loop].kp;
      ki_[loop][lane] = g[loop].ki;
      kd_[loop][lane] = g[loop].kd;
    }
  }
  LoopGains<Batch> batches() const {
    LoopGains<Batch> out;
    for (int loop = 0; loop < kLoopCount; ++loop)
      out[loop] = {Batch::load_unaligned(kp_[loop].data()), Batch::load_unaligned(ki_[loop].data()),
                   Batch::load_unaligned(kd_[loop].data())};
    return out;
  }

 private:
  std::array<std::array<double, kLanes>, kLoopCount> kp_, ki_, kd_;
};

// The flight loop: every gain set through the lanes, a lane taking the next set as soon as its
// own has diverged or finished (run_refilling_flight_batch).
template <class Record>
std::vector<SimulationResult<double>> fly_refilling(const ModelSettings& settings,
                                                    const ReferenceTable& table,
                                                    std::span<const LoopGains<double>> gains,
                                                    Record&& record) {
  const QuadrotorParameters& p = settings.plant.parameters;
  LaneGainSets lanes(gains);
  DecentralizedPid<Batch> pid(lanes.batches(), settings.pid, p.mass, p.gravity);
  return with_flight_stepper(settings, pid, table, [&](auto& stepper) {
    return run_refilling_flight_batch(
        stepper, settings.plant.divergence_angle, hover_rotor_speed(p), gains.size(),
        [&](std::size_t lane, std::size_t candidate) {
          lanes.set(lane, gains[candidate]);
          pid.set_gains(lanes.batches());
        },
        nullptr, record);
  });
}

// The idealised loop: every gain set through the lanes, a lane taking the next set as soon as its
// own has diverged or finished (run_refilling_batch).
template <class Record>
std::vector<SimulationResult<double>> simulate_refilling(const ModelSettings& settings,
                                                         const ReferenceTable& table,
                                                         std::span<const LoopGains<double>> gains,
                                                         Record&& record) {
  const QuadrotorParameters& p = settings.plant.parameters;
  LaneGainSets lanes(gains);
  DecentralizedPid<Batch> pid(lanes.batches(), settings.pid, p.mass, p.gravity);
  const QuadrotorLoop<Batch> loop(settings.plant, pid);
  return run_refilling_batch(
      loop, table, settings.plant.divergence_angle, gains.size(),
      [&](std::size_t lane, std::size_t candidate) {
        lanes.set(lane, gains[candidate]);
        pid.set_gains(lanes.batches());
      },
      record);
}

template <class Record>
std::vector<SimulationResult<double>> simulate_batch(const ModelSettings& settings,
                                                     const ReferenceTable& table,
                                                     std::span<const LoopGains<double>> gains,
                                                     Record&& record, bool flight_metrics = false) {
  if (gains.empty()) return {};
  // The flight loop gives the idealised loop's runs bit for bit, and measures effort and
  // saturation too (docs/model.md section 9.6).
  if (!flight_metrics && !needs_flight_loop(settings))
    return simulate_refilling(settings, table, gains, record);
  return fly_refilling(settings, table, gains, record);
}

// The lane passes that one point's flights take with its variants side by side: per scenario,
// one per lanes' worth of each run of variants that can share lanes (simulate_variants_batch).
std::size_t variant_passes(const QuadrotorTuningProblem& problem) {
  const std::vector<ModelSettings>& flights = problem.flights();
  const std::size_t per_scenario = flights.size() / problem.definition().scenarios.size();
  std::size_t passes = 0;
  for (std::size_t first = 0; first < flights.size();) {
    const std::size_t scenario_end = (first / per_scenario + 1) * per_scenario;
    std::size_t end = first + 1;
    while (end < scenario_end && can_share_lanes(flights[first], flights[end])) ++end;
    passes += (end - first + kLanes - 1) / kLanes;
    first = end;
  }
  return passes;
}

// Of `count` points, how many (the last ones) fly with their variants side by side: the points
// beyond the last full lanes' worth, when their variant passes (each about 1.5 times a pass with
// shared settings) cost less than one more pass per flight.
std::size_t side_by_side_count(const QuadrotorTuningProblem& problem, std::size_t count) {
  const std::size_t flights = problem.flights().size();
  const std::size_t rest = count % kLanes;
  if (flights < 2 || rest == 0) return 0;
  return 3 * rest * variant_passes(problem) < 2 * flights ? rest : 0;
}

// The run of every point's every flight, runs[i * flights + f], through the lanes; with
// `targets` (one per point, or empty) each flight's residuals into its point's target.
std::vector<SimulationResult<double>> fly_points(const QuadrotorTuningProblem& problem,
                                                 std::span<const LoopGains<double>> gains,
                                                 std::span<const ResidualTarget> targets,
                                                 bool flight_metrics = false) {
  const std::vector<ModelSettings>& flights = problem.flights();
  const std::size_t flight_count = flights.size(), count = gains.size();
  std::vector<SimulationResult<double>> runs(count * flight_count);
  const bool residuals = !targets.empty();
  std::vector<FlightResidualLayout> layouts;
  if (residuals)
    for (std::size_t f = 0; f < flight_count; ++f)
      layouts.emplace_back(flights[f], problem.definition().fitness_loops,
                           static_cast<std::size_t>(problem.flight_table(f).steps()),
                           problem.flight_residual_scale());
  auto sink = [&](std::size_t i, std::size_t f) {
    const ResidualTarget& t = targets[i];
    return ResidualSink{t.data ? t.data + problem.flight_residual_offset(f) * t.stride : nullptr,
                        t.stride, &layouts[f]};
  };

  // The points side by side, one pass of the lanes per flight.
  const std::size_t side_by_side = side_by_side_count(problem, count);
  const std::span<const LoopGains<double>> together = gains.first(count - side_by_side);
  std::vector<ResidualSink> sinks(residuals ? together.size() : 0);
  for (std::size_t f = 0; f < flight_count && !together.empty(); ++f) {
    for (std::size_t i = 0; i < sinks.size(); ++i) sinks[i] = sink(i, f);
    std::vector<SimulationResult<double>> flown =
        residuals ? simulate_batch(flights[f], problem.flight_table(f), together,
                                   LaneResidualRecorder(sinks), flight_metrics)
                  : simulate_batch(flights[f], problem.flight_table(f), together, NoLaneRecorder{},
                                   flight_metrics);
    for (std::size_t i = 0; i < flown.size(); ++i) runs[i * flight_count + f] = std::move(flown[i]);
  }
  // The others with their variants side by side, one scenario at a time.
  const std::size_t per_scenario = flight_count / problem.definition().scenarios.size();
  for (std::size_t i = together.size(); i < count; ++i)
    for (std::size_t first = 0; first < flight_count; first += per_scenario) {
      sinks.resize(residuals ? per_scenario : 0);
      for (std::size_t v = 0; v < sinks.size(); ++v) sinks[v] = sink(i, first + v);
      std::vector<SimulationResult<double>> flown = simulate_variants_batch(
          std::span<const ModelSettings>(flights).subspan(first, per_scenario),
          problem.flight_table(first), gains[i], 0, sinks);
      for (std::size_t v = 0; v < flown.size(); ++v)
        runs[i * flight_count + first + v] = std::move(flown[v]);
    }
  return runs;
}

std::vector<LoopGains<double>> gains_of(const QuadrotorTuningProblem& problem,
                                        const PointSet& points) {
  std::vector<LoopGains<double>> gains;
  gains.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) gains.push_back(problem.loop_gains(points[i]));
  return gains;
}

// A point's J from its flights' runs: the mean of their J, as on the scalar path.
double fitness_of_point(const QuadrotorTuningProblem& problem,
                        std::span<const SimulationResult<double>> runs) {
  std::vector<double> j;
  j.reserve(runs.size());
  for (const SimulationResult<double>& run : runs) j.push_back(problem.fitness_of(run));
  return mean_fitness(j);
}

}  // namespace

std::size_t batch_lane_count() {
  return kLanes;
}

bool variants_side_by_side(const QuadrotorTuningProblem& problem, std::size_t points) {
  return points > 0 && side_by_side_count(problem, points) == points;
}

std::vector<SimulationResult<double>> simulate_quadrotor_batch(
    const ModelSettings& settings, const ReferenceTable& table,
    std::span<const LoopGains<double>> gains, bool flight_metrics) {
  return simulate_batch(settings, table, gains, NoLaneRecorder{}, flight_metrics);
}

std::vector<SimulationResult<double>> simulate_problem_batch(const QuadrotorTuningProblem& problem,
                                                             const PointSet& points,
                                                             bool flight_metrics) {
  return fly_points(problem, gains_of(problem, points), {}, flight_metrics);
}

void evaluate_quadrotor_batch(const QuadrotorTuningProblem& problem, const PointSet& points,
                              std::span<double> values) {
  const std::vector<LoopGains<double>> gains = gains_of(problem, points);
  const std::vector<SimulationResult<double>> runs = fly_points(problem, gains, {});
  const std::size_t flights = problem.flights().size();
  for (std::size_t i = 0; i < points.size(); ++i)
    values[i] = fitness_of_point(
        problem, std::span<const SimulationResult<double>>(runs).subspan(i * flights, flights));
}

void evaluate_quadrotor_residual_batch(const QuadrotorTuningProblem& problem,
                                       const PointSet& points,
                                       std::span<const ResidualTarget> targets,
                                       std::span<ResidualOutcome> outcomes) {
  const std::vector<LoopGains<double>> gains = gains_of(problem, points);
  if (gains.empty()) return;
  const std::vector<SimulationResult<double>> runs = fly_points(problem, gains, targets);
  const std::size_t flights = problem.flights().size();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::span<const SimulationResult<double>> own =
        std::span<const SimulationResult<double>>(runs).subspan(i * flights, flights);
    outcomes[i].objective = fitness_of_point(problem, own);
    outcomes[i].valid = std::none_of(own.begin(), own.end(),
                                     [](const SimulationResult<double>& r) { return r.diverged; });
  }
}

}  // namespace quadtune
