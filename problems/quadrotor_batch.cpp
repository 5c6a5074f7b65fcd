#include "problems/quadrotor_batch.h"

#include <algorithm>
#include <array>

#include "problems/quadrotor_simulation.h"
#include "problems/robust_problem.h"
#include "plant/batch_simulator.h"
#include "plant/flight_batch_simulator.h"

namespace quadtune {
namespace {

using Batch = xsimd::batch<double>;
constexpr std::size_t kLanes = Batch::size;

// One gain set per lane: gains[lane] for lane < gains.size(), and the last one in the lanes after.
LoopGains<Batch> lane_gains(std::span<const LoopGains<double>> gains) {
  LoopGains<Batch> out;
  for (int loop = 0; loop < kLoopCount; ++loop) {
    std::array<double, kLanes> kp, ki, kd;
    for (std::size_t lane = 0; lane < kLanes; ++lane) {
      const PidGains<double>& g = gains[std::min(lane, gains.size() - 1)][loop];
      kp[lane] = g.kp;
      ki[lane] = g.ki;
      kd[lane] = g.kd;
    }
    out[loop] = {Batch::load_unaligned(kp.data()), Batch::load_unaligned(ki.data()),
                 Batch::load_unaligned(kd.data())};
  }
  return out;
}

// Runs up to kLanes gain sets through one batch and appends their results.
void simulate_group(const ModelSettings& settings, const ReferenceTable& table,
                    std::span<const LoopGains<double>> gains,
                    std::vector<SimulationResult<double>>& out) {
  const QuadrotorParameters& p = settings.plant.parameters;
  const DecentralizedPid<Batch> pid(lane_gains(gains), settings.pid, p.mass, p.gravity);
  std::array<SimulationResult<double>, kLanes> results;
  if (needs_flight_loop(settings)) {
    results = with_flight_stepper(settings, pid, table, [&](auto& stepper) {
      return run_flight_batch(stepper, settings.plant.divergence_angle, hover_rotor_speed(p));
    });
  } else {
    const QuadrotorLoop<Batch> loop(settings.plant, pid);
    results = run_batch_simulation(TableIntegrator<DecentralizedPid<Batch>>(loop, table),
                                   settings.plant.divergence_angle);
  }
  for (std::size_t lane = 0; lane < gains.size(); ++lane) out.push_back(std::move(results[lane]));
}

}  // namespace

std::size_t batch_lane_count() {
  return kLanes;
}

std::vector<SimulationResult<double>> simulate_quadrotor_batch(
    const ModelSettings& settings, const ReferenceTable& table,
    std::span<const LoopGains<double>> gains) {
  std::vector<SimulationResult<double>> out;
  out.reserve(gains.size());
  for (std::size_t first = 0; first < gains.size(); first += kLanes)
    simulate_group(settings, table, gains.subspan(first, std::min(kLanes, gains.size() - first)),
                   out);
  return out;
}

void evaluate_quadrotor_batch(const QuadrotorTuningProblem& problem, const PointSet& points,
                              std::span<double> values) {
  std::vector<LoopGains<double>> gains;
  gains.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) gains.push_back(problem.loop_gains(points[i]));
  // One pass of the lanes per flight (a robust problem's variants); a point's J is the mean of its
  // flights', as on the scalar path.
  const std::vector<ModelSettings>& flights = problem.flights();
  std::vector<double> j(points.size() * flights.size());
  for (std::size_t f = 0; f < flights.size(); ++f) {
    const std::vector<SimulationResult<double>> runs =
        simulate_quadrotor_batch(flights[f], problem.reference_table(), gains);
    for (std::size_t i = 0; i < runs.size(); ++i)
      j[i * flights.size() + f] = problem.fitness_of(runs[i]);
  }
  for (std::size_t i = 0; i < points.size(); ++i)
    values[i] =
        mean_fitness(std::span<const double>(j).subspan(i * flights.size(), flights.size()));
}

}  // namespace quadtune
