#include "problems/quadrotor_batch.h"

#include <algorithm>
#include <array>

#include "plant/batch_simulator.h"
#include "plant/flight_batch_simulator.h"
#include "problems/quadrotor_simulation.h"
#include "problems/robust_problem.h"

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
std::vector<SimulationResult<double>> fly_refilling(const ModelSettings& settings,
                                                    const ReferenceTable& table,
                                                    std::span<const LoopGains<double>> gains) {
  const QuadrotorParameters& p = settings.plant.parameters;
  LaneGainSets lanes(gains);
  DecentralizedPid<Batch> pid(lanes.batches(), settings.pid, p.mass, p.gravity);
  return with_flight_stepper(settings, pid, table, [&](auto& stepper) {
    return run_refilling_flight_batch(stepper, settings.plant.divergence_angle,
                                      hover_rotor_speed(p), gains.size(),
                                      [&](std::size_t lane, std::size_t candidate) {
                                        lanes.set(lane, gains[candidate]);
                                        pid.set_gains(lanes.batches());
                                      });
  });
}

// The idealised loop: every gain set through the lanes, a lane taking the next set as soon as its
// own has diverged or finished (run_refilling_batch).
std::vector<SimulationResult<double>> simulate_refilling(const ModelSettings& settings,
                                                         const ReferenceTable& table,
                                                         std::span<const LoopGains<double>> gains) {
  const QuadrotorParameters& p = settings.plant.parameters;
  LaneGainSets lanes(gains);
  DecentralizedPid<Batch> pid(lanes.batches(), settings.pid, p.mass, p.gravity);
  const QuadrotorLoop<Batch> loop(settings.plant, pid);
  return run_refilling_batch(loop, table, settings.plant.divergence_angle, gains.size(),
                             [&](std::size_t lane, std::size_t candidate) {
                               lanes.set(lane, gains[candidate]);
                               pid.set_gains(lanes.batches());
                             });
}

}  // namespace

std::size_t batch_lane_count() {
  return kLanes;
}

std::vector<SimulationResult<double>> simulate_quadrotor_batch(
    const ModelSettings& settings, const ReferenceTable& table,
    std::span<const LoopGains<double>> gains, bool flight_metrics) {
  if (gains.empty()) return {};
  if (!flight_metrics && !needs_flight_loop(settings))
    return simulate_refilling(settings, table, gains);
  return fly_refilling(settings, table, gains);
}

std::vector<SimulationResult<double>> simulate_problem_batch(const QuadrotorTuningProblem& problem,
                                                             const PointSet& points,
                                                             bool flight_metrics) {
  std::vector<LoopGains<double>> gains;
  gains.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) gains.push_back(problem.loop_gains(points[i]));
  // One pass of the lanes per flight (a robust problem's variants and scenarios).
  const std::vector<ModelSettings>& flights = problem.flights();
  std::vector<SimulationResult<double>> out(points.size() * flights.size());
  for (std::size_t f = 0; f < flights.size(); ++f) {
    std::vector<SimulationResult<double>> runs =
        simulate_quadrotor_batch(flights[f], problem.flight_table(f), gains, flight_metrics);
    for (std::size_t i = 0; i < runs.size(); ++i) out[i * flights.size() + f] = std::move(runs[i]);
  }
  return out;
}

void evaluate_quadrotor_batch(const QuadrotorTuningProblem& problem, const PointSet& points,
                              std::span<double> values) {
  // A point's J is the mean of its flights', as on the scalar path.
  const std::size_t flights = problem.flights().size();
  const std::vector<SimulationResult<double>> runs = simulate_problem_batch(problem, points);
  std::vector<double> j(runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) j[k] = problem.fitness_of(runs[k]);
  for (std::size_t i = 0; i < points.size(); ++i)
    values[i] = mean_fitness(std::span<const double>(j).subspan(i * flights, flights));
}

}  // namespace quadtune
