#pragma once

// The quadrotor closed loop under the decentralized PID: gains in, a simulation out. Templated on
// the scalar type, so that gradients (ceres::Jet) and SIMD batches run this same code.

#include <memory>
#include <stdexcept>
#include <type_traits>

#include "quadtune/controllers/decentralized_pid.h"
#include "quadtune/plant/flight_simulator.h"
#include "quadtune/plant/reference_stream.h"
#include "quadtune/plant/simulator.h"
#include "quadtune/problems/flight_conditions.h"
#include "quadtune/problems/model_settings.h"

namespace quadtune {

template <class T>
using QuadrotorLoop = ClosedLoop<DecentralizedPid<T>>;

// Whether the settings need the flight loop of docs/model.md section 9 (plant/flight_loop.h): a
// realism setting away from its default, or an effort in the fitness. Otherwise the idealised
// loop of sections 1-8 (ClosedLoop) flies, which gives the same results, bit for bit, faster.
inline bool needs_flight_loop(const ModelSettings& settings) {
  return !settings.plant.realism.idealised() || settings.effort_weight > 0.0;
}

// Calls fly(lagged, sampled) with the kind of FlightStepper that the settings call for, as two
// std::bool_constant: lagged rotors or not, a sampled or a continuous controller.
template <class Fly>
auto with_flight_kind(const PlantSettings& plant, Fly&& fly) {
  using Yes = std::true_type;
  using No = std::false_type;
  const bool sampled = control_schedule(plant).period > 0;
  if (plant.realism.lagged()) return sampled ? fly(Yes{}, Yes{}) : fly(Yes{}, No{});
  return sampled ? fly(No{}, Yes{}) : fly(No{}, No{});
}

// Runs `run(stepper)` on the FlightStepper that the settings call for. `table` is a
// ReferenceTable, or a ReferenceStream for a single flight (plant/reference_stream.h); either
// gives the same flight, bit for bit.
template <class Controller, class References, class Run>
auto with_flight_stepper(const ModelSettings& settings, const Controller& controller,
                         const References& table, Run&& run) {
  const PlantSettings& plant = settings.plant;
  const std::shared_ptr<const DisturbanceTable> disturbances =
      shared_disturbance_table(plant, table.steps());
  const ControlSchedule schedule = control_schedule(plant);
  return with_flight_kind(plant, [&](auto lagged, auto sampled) {
    FlightStepper<Controller, decltype(lagged)::value, decltype(sampled)::value, double, References>
        stepper(plant, controller, table, disturbances->view(), schedule);
    return run(stepper);
  });
}

// The flight loop, whatever the settings: `record(n, t, state, sample, reference)` at every node.
template <class T, class References, class Recorder = NoRecorder>
SimulationResult<T> simulate_flight(const ModelSettings& settings, const References& table,
                                    const LoopGains<T>& gains, Recorder&& record = Recorder{}) {
  const QuadrotorParameters& p = settings.plant.parameters;
  const DecentralizedPid<T> pid(gains, settings.pid, p.mass, p.gravity);
  return with_flight_stepper(settings, pid, table, [&](auto& stepper) {
    return run_flight(stepper, settings.plant.divergence_angle, hover_rotor_speed(p), record);
  });
}

// The closed loop under `gains`: the flight loop where the settings need it, else ClosedLoop.
// `record(n, t, state, node, reference)` gets a ClosedLoop::Evaluation or a FlightNode, whose
// `control` (commanded u1..u4, tracked errors, attitude commands) and `body` read alike.
// `table` is the shared ReferenceTable, or a ReferenceStream for a flight flown once.
template <class T, class References, class Recorder = NoRecorder>
SimulationResult<T> simulate_quadrotor(const ModelSettings& settings, const References& table,
                                       const LoopGains<T>& gains, Recorder&& record = Recorder{}) {
  if (needs_flight_loop(settings)) return simulate_flight(settings, table, gains, record);
  const QuadrotorParameters& p = settings.plant.parameters;
  const DecentralizedPid<T> pid(gains, settings.pid, p.mass, p.gravity);
  const QuadrotorLoop<T> loop(settings.plant, pid);
  return run_simulation(TableIntegrator<DecentralizedPid<T>, References>(loop, table),
                        settings.plant.divergence_angle, std::forward<Recorder>(record));
}

// The same run through the literal 38-state ODE of docs/model.md section 5 (slower; the reference
// of the idealised loop, so it refuses the realism settings).
template <class T, class Recorder = NoRecorder>
SimulationResult<T> simulate_quadrotor_full_ode(const ModelSettings& settings,
                                                const Trajectory& trajectory,
                                                const LoopGains<T>& gains,
                                                Recorder&& record = Recorder{}) {
  if (needs_flight_loop(settings))
    throw std::invalid_argument("the literal 38-state ODE flies the idealised loop only");
  const QuadrotorParameters& p = settings.plant.parameters;
  const DecentralizedPid<T> pid(gains, settings.pid, p.mass, p.gravity);
  const QuadrotorLoop<T> loop(settings.plant, pid);
  return run_simulation(FullOdeIntegrator<DecentralizedPid<T>>(
                            loop, trajectory, settings.plant.prefilter, settings.plant.dt),
                        settings.plant.divergence_angle, std::forward<Recorder>(record));
}

}  // namespace quadtune
