#pragma once

// The quadrotor closed loop under the decentralized PID: gains in, a simulation out. Templated on
// the scalar type, so that gradients (ceres::Jet) and SIMD batches run this same code.

#include "benchmarks/model_settings.h"
#include "controllers/decentralized_pid.h"
#include "plant/simulator.h"

namespace quadtune {

template <class T>
using QuadrotorLoop = ClosedLoop<DecentralizedPid<T>>;

template <class T, class Recorder = NoRecorder>
SimulationResult<T> simulate_quadrotor(const ModelSettings& settings, const ReferenceTable& table,
                                       const LoopGains<T>& gains, Recorder&& record = Recorder{}) {
  const QuadrotorParameters& p = settings.plant.parameters;
  const DecentralizedPid<T> pid(gains, settings.pid, p.mass, p.gravity);
  const QuadrotorLoop<T> loop(settings.plant, pid);
  return run_simulation(TableIntegrator<DecentralizedPid<T>>(loop, table),
                        settings.plant.divergence_angle, std::forward<Recorder>(record));
}

// The same run through the literal 38-state ODE of MODEL.md section 5 (slower; the reference).
template <class T, class Recorder = NoRecorder>
SimulationResult<T> simulate_quadrotor_full_ode(const ModelSettings& settings,
                                                const Trajectory& trajectory,
                                                const LoopGains<T>& gains,
                                                Recorder&& record = Recorder{}) {
  const QuadrotorParameters& p = settings.plant.parameters;
  const DecentralizedPid<T> pid(gains, settings.pid, p.mass, p.gravity);
  const QuadrotorLoop<T> loop(settings.plant, pid);
  return run_simulation(FullOdeIntegrator<DecentralizedPid<T>>(
                            loop, trajectory, settings.plant.prefilter, settings.plant.dt),
                        settings.plant.divergence_angle, std::forward<Recorder>(record));
}

}  // namespace quadtune
