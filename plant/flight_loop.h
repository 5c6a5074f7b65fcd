#pragma once

// The closed loop under the flight-realism settings of docs/model.md section 9, generic over the
// controller and templated on the scalar (double, ceres::Jet, xsimd::batch), like ClosedLoop:
//   9.1  rotor lag: four rotor speed states behind the saturated commands (kLagged);
//   9.2  a sampled-data controller with a zero-order hold and a delay (kSampled), stepped here,
//        between RK4 steps: control instants and delays are whole dt steps, so no RK4 stage
//        branches on time;
//   9.3  measurement noise, 9.4 drag against wind and turbulence: tabulated sequences indexed
//        by the step (FlightDisturbances), the same for every candidate and every lane;
//   9.5  model error: the plant's parameters scaled, the controller's nominal.
// Nothing here branches on a state value; the settings choose the code (if constexpr, or a
// branch on a setting).
//
// The lane type P (plant/lanes.h) says what the lanes of a batched flight share. With P = double
// (the default) they share everything but the controller: one flight, or candidates side by side.
// With P the batch itself, lane i flies settings of its own (a variant, docs/model.md section 10):
// its model error, motor_tau, drag, control delay, and noise and wind tables; the reference table,
// the controller and every other setting are shared. Each lane's parameters are computed with
// the double arithmetic of a single flight, and the step does the same operations on them, so a
// lane computes what the single flight of its settings computes. With every setting at its default,
// the continuous loop computes exactly what ClosedLoop computes, bit for bit
// (tests/test_realism.cpp).
//
// A FlightStepper is one flight: node(n) processes node n (the controller, continuous or at a
// control instant, and any command taking effect) and returns the fitness sample there;
// advance(n) integrates step n. In a refilled batch (run_refilling_flight_batch) n is the batch's
// tick and each lane flies its own candidate from a tick of its own (restart): lane l's node is
// then n - start_l, and it reads its own step's references, noise and wind, so that it computes
// what the candidate's flight alone computes. A Controller provides, besides ClosedLoop's
// interface,
//   void tracking_errors(const FilteredReference&, const Scalar* x, const Scalar& phi_command,
//                        const Scalar& theta_command, Scalar* error) const;
// and its Output has phi_command and theta_command.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

#include "quadtune/plant/closed_loop.h"
#include "quadtune/plant/lanes.h"

namespace quadtune {

// The tabulated disturbances a flight reads (common random numbers).
struct FlightDisturbances {
  // 12 draws, one per plant state, per noise instant: per node n (continuous controller) or per
  // control instant k (sampled); null without noise.
  const double* noise = nullptr;
  // The air's velocity v_w (3 components) during step n, for n = 0..K; null without drag.
  const double* wind = nullptr;
};

// When the controller runs, in whole dt steps (docs/model.md section 9.2).
struct ControlSchedule {
  long period = 0;  // steps between control instants; 0 = continuous
  long delay = 0;   // steps from a control instant to its command taking effect
};

// The plant's parameters under the model error of 9.5.
inline QuadrotorParameters scaled_parameters(const QuadrotorParameters& p,
                                             const RealismSettings& r) {
  QuadrotorParameters a = p;
  a.mass *= r.mass_scale;
  a.Ixx *= r.Ixx_scale;
  a.Iyy *= r.Iyy_scale;
  a.Izz *= r.Izz_scale;
  a.thrust_factor *= r.thrust_scale;
  a.drag_factor *= r.torque_scale;
  return a;
}

// W_h = sqrt(m g / (4 b)), nominal: 213.4 rad/s (docs/model.md section 9).
inline double hover_rotor_speed(const QuadrotorParameters& p) {
  return std::sqrt(p.mass * p.gravity / (4.0 * p.thrust_factor));
}

// The plant of eq. (1) with rotors (9.1, 2), drag (9.4) and model error (9.5). Its state is the
// 12 plant states, then the rotor speeds W1..W4 when lagged. P: the lane type of its parameters.
template <class T, bool kLagged, class P = double>
class FlightPlant {
 public:
  static constexpr int kRotorStates = kLagged ? 4 : 0;
  static constexpr int kStateSize = kPlantStateSize + kRotorStates;

  // One command from the controller as it drives the plant while it is in effect.
  struct Drive {
    BodyInputs<T> body;               // ideal, saturated: the inputs acting on the body
    std::array<T, 4> speed_command;   // lagged: W_c,i
    RotorSpeedsSquared<T> commanded;  // the commanded squared speeds, before clamping (9.6)
  };

  explicit FlightPlant(const PlantSettings& s)
      : FlightPlant(std::span<const PlantSettings>(&s, 1)) {}

  // Lane i under lanes[i]'s model error, motor_tau and drag; the nominal parameters and the rotor
  // model are lanes[0]'s, which every lane must share.
  explicit FlightPlant(std::span<const PlantSettings> lanes)
      : nominal_(lanes[0].parameters),
        constants_(actual_constants(lanes)),
        thrust_factor_(
            per_lane<P>(lanes,
                        [](const PlantSettings& s) {
                          return scaled_parameters(s.parameters, s.realism).thrust_factor;
                        })),
        drag_factor_(per_lane<P>(lanes,
                                 [](const PlantSettings& s) {
                                   return scaled_parameters(s.parameters, s.realism).drag_factor;
                                 })),
        model_(lanes[0].rotor_model),
        thrust_scale_(
            per_lane<P>(lanes, [](const PlantSettings& s) { return s.realism.thrust_scale; })),
        torque_scale_(
            per_lane<P>(lanes, [](const PlantSettings& s) { return s.realism.torque_scale; })),
        inv_tau_(per_lane<P>(
            lanes,
            [](const PlantSettings& s) { return kLagged ? 1.0 / s.realism.motor_tau : 0.0; })),
        drag_over_mass_(per_lane<P>(lanes,
                                    [](const PlantSettings& s) {
                                      return s.realism.drag /
                                             scaled_parameters(s.parameters, s.realism).mass;
                                    })),
        w2_max_(lanes[0].parameters.max_rotor_speed * lanes[0].parameters.max_rotor_speed) {}

  // The controller's u1..u4 turned into what drives the plant: the mixer inverted with the
  // nominal b and d (the controller's), then the rotor model.
  Drive drive(const T& u1, const T& u2, const T& u3, const T& u4) const {
    const T zero(0.0);
    Drive d{
        {zero, zero, zero, zero, zero}, {zero, zero, zero, zero}, unmix(nominal_, u1, u2, u3, u4)};
    if constexpr (kLagged) {
      for (int i = 0; i < 4; ++i)
        d.speed_command[i] = rotor_speed(clamp_to_range(d.commanded[i], w2_max_));
    } else if (model_ == RotorModel::kIdeal) {
      // 9.5: the body receives (b_s u1, b_s u2, b_s u3, d_s u4); a scale of 1 changes no bit.
      d.body = {u1 * thrust_scale_, u2 * thrust_scale_, u3 * thrust_scale_, u4 * torque_scale_,
                rotor_speed_sum(d.commanded)};
    } else {
      RotorSpeedsSquared<T> w2 = d.commanded;
      for (T& w : w2) w = clamp_to_range(w, w2_max_);
      const std::array<T, 4> u = mix(thrust_factor_, drag_factor_, w2);
      d.body = {u[0], u[1], u[2], u[3], rotor_speed_sum(w2)};
    }
    return d;
  }

  // The inputs acting on the body at plant state x: from the rotor speed states when lagged
  // (the mixer with the plant's b and d), from the command otherwise.
  BodyInputs<T> body(const T* x, const Drive& d) const {
    if constexpr (kLagged) {
      const T* w = x + kPlantStateSize;
      const RotorSpeedsSquared<T> w2 = {w[0] * w[0], w[1] * w[1], w[2] * w[2], w[3] * w[3]};
      const std::array<T, 4> u = mix(thrust_factor_, drag_factor_, w2);
      return {u[0], u[1], u[2], u[3], w[0] - w[1] + w[2] - w[3]};
    } else {
      return d.body;
    }
  }

  // The rotor speeds of 9.6's effort: the actual ones (lagged), else sqrt(max(W_i^2, 0)) of the
  // commanded squared speeds.
  std::array<T, 4> speeds(const T* x, const Drive& d) const {
    std::array<T, 4> w;
    for (int i = 0; i < 4; ++i) {
      if constexpr (kLagged)
        w[i] = x[kPlantStateSize + i];
      else
        w[i] = rotor_speed(d.commanded[i]);
    }
    return w;
  }

  // d/dt of the plant state; `wind` is the air's velocity (3 values, of type P, or T when the
  // lanes read their own rows) or null without drag.
  template <class Wind>
  void derivative(const T* x, const AttitudeTrig<T>& trig, const Drive& d, const Wind* wind,
                  T* dx) const {
    plant_derivative(constants_, x, trig, body(x, d), dx);
    if (wind) {  // F = -drag (v - v_w), x'' += F / m (9.4)
      dx[kVx] = dx[kVx] - (x[kVx] - T(wind[0])) * drag_over_mass_;
      dx[kVy] = dx[kVy] - (x[kVy] - T(wind[1])) * drag_over_mass_;
      dx[kVz] = dx[kVz] - (x[kVz] - T(wind[2])) * drag_over_mass_;
    }
    if constexpr (kLagged)
      for (int i = 0; i < 4; ++i)
        dx[kPlantStateSize + i] = (d.speed_command[i] - x[kPlantStateSize + i]) * inv_tau_;
  }

  double max_squared_speed() const { return w2_max_; }
  const QuadrotorParameters& nominal() const { return nominal_; }

 private:
  static PlantConstantsOf<P> actual_constants(std::span<const PlantSettings> lanes) {
    std::vector<PlantConstants> constants;
    for (const PlantSettings& s : lanes)
      constants.emplace_back(scaled_parameters(s.parameters, s.realism));
    return PlantConstantsOf<P>(std::span<const PlantConstants>(constants));
  }

  QuadrotorParameters nominal_;
  PlantConstantsOf<P> constants_;  // of the actual parameters (9.5)
  P thrust_factor_, drag_factor_;  // the actual b and d
  RotorModel model_;
  P thrust_scale_, torque_scale_;
  P inv_tau_;
  P drag_over_mass_;
  double w2_max_;
};

// One fitness sample of a flight, and what `quadtune simulate --csv` records of it. Its control
// and body are those of ClosedLoop::Evaluation, so that a recorder reads either alike.
template <class T, int kTracked, class P = double>
struct FlightNode {
  struct Control {
    T u1, u2, u3, u4;               // the commanded inputs in effect
    std::array<T, kTracked> error;  // the tracked errors against the true state
    T phi_command, theta_command;   // the attitude commands in effect
  };
  Control control;
  BodyInputs<T> body;                       // the inputs acting on the body
  RotorSpeedsSquared<T> commanded;          // commanded squared speeds in effect, before clamping
  std::array<T, 4> speeds;                  // the rotor speeds of the effort (FlightPlant::speeds)
  std::array<T, kPlantStateSize> measured;  // the state the controller last read
  std::array<P, 3> wind;                    // the air's velocity over the next step
};

// `P` is the lane type of the plant's parameters (plant/lanes.h). `References` is the shared
// ReferenceTable, or a single flight's ReferenceStream (plant/reference_stream.h), which reads
// alike.
template <class Controller, bool kLagged, bool kSampled, class P = double,
          class References = ReferenceTable>
class FlightStepper {
 public:
  using Scalar = typename Controller::Scalar;
  using T = Scalar;
  using Plant = FlightPlant<T, kLagged, P>;
  using Drive = typename Plant::Drive;
  static constexpr int kTrackedCount = Controller::kStateSize;
  static constexpr int kPlantPart = Plant::kStateSize;
  // The plant, then (continuous controller only) the controller's integrators.
  static constexpr int kStateSize = kPlantPart + (kSampled ? 0 : kTrackedCount);
  using State = std::array<T, kStateSize>;
  using Sample = FlightNode<T, kTrackedCount, P>;
  // A SIMD batch (lanes that may run at different steps once refilled), or one flight.
  static constexpr bool kLaneBatch = requires { typename T::batch_bool_type; };
  static constexpr std::size_t kLanes = [] {
    if constexpr (kLaneBatch)
      return T::size;
    else
      return std::size_t{1};
  }();

  FlightStepper(const PlantSettings& settings, const Controller& controller,
                const References& table, FlightDisturbances disturbances, ControlSchedule schedule)
      : FlightStepper(std::span<const PlantSettings>(&settings, 1), controller, table,
                      std::span<const FlightDisturbances>(&disturbances, 1),
                      std::span<const ControlSchedule>(&schedule, 1)) {}

  // Lane i flies lanes[i] (FlightPlant) under disturbances[i] and schedules[i]'s delay; the
  // control period and every setting but the plant's per-lane ones are lanes[0]'s, and every lane
  // has noise, or wind, if lane 0 has.
  FlightStepper(std::span<const PlantSettings> lanes, const Controller& controller,
                const References& table, std::span<const FlightDisturbances> disturbances,
                std::span<const ControlSchedule> schedules)
      : plant_(lanes),
        controller_(controller),
        table_(table),
        noise_(lane_tables(disturbances, &FlightDisturbances::noise)),
        wind_(lane_tables(disturbances, &FlightDisturbances::wind)),
        period_(schedules[0].period),
        delays_(per_lane<P>(schedules,
                            [](const ControlSchedule& c) { return static_cast<double>(c.delay); })),
        min_delay_(extreme_delay(schedules, false)),
        max_delay_(extreme_delay(schedules, true)),
        control_period_s_(static_cast<double>(period_) * table.dt()),
        hover_(hover_command(lanes[0])),
        active_(hover_) {
    const PlantSettings& settings = lanes[0];
    if constexpr (!std::is_floating_point_v<P>)
      for (std::size_t lane = 0; lane < kLanes; ++lane) {
        lane_settings_[lane] = lanes[std::min(lane, lanes.size() - 1)];
        lane_schedules_[lane] = schedules[std::min(lane, schedules.size() - 1)];
      }
    hover_speed_ = hover_rotor_speed(settings.parameters);
    y_.fill(T(0.0));  // docs/model.md section 5; the rotors start at the hover speed (9.1)
    if constexpr (kLagged)
      for (int i = 0; i < 4; ++i) y_[kPlantStateSize + i] = T(hover_speed_);
    if constexpr (kSampled) {
      integral_.fill(T(0.0));
      // Commands in flight: those of the instants within the longest delay, and none that would
      // take effect after the last node (control_instant queues none of those).
      const long in_flight = std::min(max_delay_, table.steps()) / period_ + 2;
      pending_.assign(static_cast<std::size_t>(in_flight), hover_);
    }
  }

  const State& state() const { return y_; }
  long steps() const { return table_.steps(); }
  double dt() const { return table_.dt(); }
  const FilteredReference& reference(long n) const { return table_.node(n); }
  double max_squared_speed() const { return plant_.max_squared_speed(); }

  // Node n (t_n): runs the controller where it runs, applies a command taking effect, and returns
  // the fitness sample at t_n (docs/model.md section 5, 9.2).
  Sample node(long n) {
    Sample s;
    s.wind = wind_at(n - start_[0]);  // lane 0's, for recorders (a single flight's)
    if constexpr (kSampled) {
      if (n % period_ == 0) control_instant(n);
      s.measured = last_measured_;
      take_effect(n);
      fill_sample(n, active_, s);
    } else {
      const auto out = with_reference(
          n, kStageStart, [&](const auto& ref) { return evaluate(n, ref, y_, k1_, &s); });
      const auto& u = out.control;
      fill_sample(n, {n, out.drive, u.u1, u.u2, u.u3, u.u4, u.phi_command, u.theta_command}, s);
    }
    return s;
  }

  // Integrates step n, from t_n to t_{n+1}.
  void advance(long n) {
    if constexpr (kSampled) {
      State k1;
      plant_rates(n, y_, k1);
      rk4_advance(y_, k1, table_.dt(),
                  [&](int, const State& ys, State& k) { plant_rates(n, ys, k); });
    } else {
      rk4_advance(y_, k1_, table_.dt(), [&](int stage, const State& ys, State& k) {
        with_reference(n, stage, [&](const auto& ref) { rates(n, ref, ys, k); });
      });
    }
  }

  // Batched runs: the lanes not `running` restart from rest, with the hover command, so that a
  // diverged lane carries no infinity or NaN from step to step.
  template <class Mask>
  void freeze(const Mask& running) {
    put_at_rest(!running, T(0.0));
  }

  // Refilled batches: the lanes of `lanes` start a flight of their own at tick n, from the state a
  // flight starts from (docs/model.md section 5, the rotors at the hover speed, 9.1) under the
  // hover command, with no command in flight: tick n is their node 0. With a sampled controller n
  // must be a control instant (a multiple of the period), so that every lane's instants fall on the
  // same ticks.
  template <class Mask>
  void restart(const Mask& lanes, long n) requires kLaneBatch {
    set_clock(lanes, n);
    put_at_rest(lanes, T(hover_speed_));
  }

  // Refilled batches: the lanes of `lanes` count their steps from tick `start`. Idle lanes take a
  // running lane's clock, so that what they read stays within the tables (and the lanes stay in
  // step where they can).
  template <class Mask>
  void set_clock(const Mask& lanes, long start) requires kLaneBatch {
    for (std::size_t lane = 0; lane < kLanes; ++lane)
      if (lanes.get(lane)) start_[lane] = start;
    aligned_ = std::all_of(start_.begin(), start_.end(), [&](long s) { return s == start_[0]; });
  }
  long start_of(std::size_t lane) const { return start_[lane]; }

  // Refilled variant batches (P the batch): lane `lane` flies `settings` under `disturbances` and
  // `schedule`'s delay from its next restart: what the lanes may hold of their own (the
  // constructor's model error, motor_tau, drag, delay and tables).
  void retarget(std::size_t lane, const PlantSettings& settings,
                const FlightDisturbances& disturbances,
                const ControlSchedule& schedule) requires(!std::is_floating_point_v<P>) {
    lane_settings_[lane] = settings;
    lane_schedules_[lane] = schedule;
    plant_ = Plant(std::span<const PlantSettings>(lane_settings_));
    noise_.tables[lane] = disturbances.noise;
    wind_.tables[lane] = disturbances.wind;
    air_step_ = -1;
    lane_air_tick_ = -1;
    const std::span<const ControlSchedule> schedules(lane_schedules_);
    delays_ = per_lane<P>(schedules,
                          [](const ControlSchedule& c) { return static_cast<double>(c.delay); });
    min_delay_ = extreme_delay(schedules, false);
    max_delay_ = extreme_delay(schedules, true);
    hover_ = hover_command(lane_settings_[0]);
    if constexpr (kSampled) {
      // A longer delay keeps more commands in flight: the ring grows, its order kept.
      const auto in_flight =
          static_cast<std::size_t>(std::min(max_delay_, table_.steps()) / period_ + 2);
      if (in_flight > pending_.size()) {
        std::vector<Command> ring;
        for (std::size_t j = 0; j < pending_count_; ++j)
          ring.push_back(pending_[(pending_head_ + j) % pending_.size()]);
        ring.resize(in_flight, hover_);
        pending_ = std::move(ring);
        pending_head_ = 0;
      }
    }
  }
  long control_period() const { return period_; }

 private:
  struct Command {
    long instant;  // the step of the control instant that computed it
    Drive drive;
    T u1, u2, u3, u4;
    T phi_command, theta_command;
  };
  struct Evaluation {
    decltype(std::declval<const Controller&>().evaluate(
        std::declval<const FilteredReference&>(), nullptr, nullptr,
        std::declval<const AttitudeTrig<T>&>())) control;
    Drive drive;
  };

  // The lanes of `lanes` at rest: every state 0 but the rotor speeds (lagged), which take
  // `rotor_speed`; no integral, and the hover command in effect and in flight.
  template <class Mask>
  void put_at_rest(const Mask& lanes, const T& rotor_speed) {
    for (T& v : y_) v = select(lanes, T(0.0), v);
    if constexpr (kLagged)
      for (int i = 0; i < 4; ++i)
        y_[kPlantStateSize + i] = select(lanes, rotor_speed, y_[kPlantStateSize + i]);
    if constexpr (kSampled) {
      for (T& v : integral_) v = select(lanes, T(0.0), v);
      blend(lanes, hover_, active_);
      for (Command& c : pending_) blend(lanes, hover_, c);
    }
  }

  // Each lane's node at tick n.
  std::array<long, kLanes> lane_steps(long n) const {
    std::array<long, kLanes> steps;
    for (std::size_t lane = 0; lane < kLanes; ++lane) steps[lane] = n - start_[lane];
    return steps;
  }

  // f(the references of every lane at stage `stage` of tick n's step): the table's own entry
  // while the lanes run in step, else each lane's own step's, gathered (a refilled batch).
  template <class F>
  decltype(auto) with_reference(long n, int stage, F&& f) const {
    if constexpr (kLaneBatch && std::is_same_v<References, ReferenceTable>)
      if (!aligned_) return f(lane_reference<T>(table_, lane_steps(n), stage));
    return f(table_.at(n - start_[0], stage));
  }

  // Noise instant of node `step`: the node itself, or its control instant (9.2, 9.3).
  long noise_instant(long step) const {
    if constexpr (kSampled)
      return step / period_;
    else
      return step;
  }
  // Draw i (0..11) of each lane's noise instant at tick n.
  T noise_draw(long n, int i) const {
    if constexpr (kLaneBatch)
      if (!aligned_) {
        std::array<long, kLanes> index = lane_steps(n);
        for (long& k : index) k = kPlantStateSize * noise_instant(k) + i;
        return noise_.template at_lanes<T>(index);
      }
    return T(noise_.at(kPlantStateSize * noise_instant(n - start_[0]) + i));
  }

  // The plant's derivative during tick n's step, under each lane's own wind.
  void plant_derivative(long n, const T* x, const AttitudeTrig<T>& trig, const Drive& drive,
                        T* dx) const {
    if constexpr (kLaneBatch)
      if (!aligned_ && wind_.present()) {
        if (lane_air_tick_ != n) {
          const std::array<long, kLanes> steps = lane_steps(n);
          for (int c = 0; c < 3; ++c) {
            std::array<long, kLanes> index;
            for (std::size_t lane = 0; lane < kLanes; ++lane) index[lane] = 3 * steps[lane] + c;
            lane_air_[c] = wind_.template at_lanes<T>(index);
          }
          lane_air_tick_ = n;
        }
        return plant_.derivative(x, trig, drive, lane_air_.data(), dx);
      }
    plant_.derivative(x, trig, drive, air(n - start_[0]), dx);
  }

  // The command before any other: u = (m g, 0, 0, 0) with the nominal mass, phi_d = theta_d = 0
  // (9.2), as the plant takes it in each lane.
  Command hover_command(const PlantSettings& first) const {
    const T thrust(hover_thrust(first));
    const T zero(0.0);
    return {0, plant_.drive(thrust, zero, zero, zero), thrust, zero, zero, zero, zero, zero};
  }

  // m g with the nominal mass: the hover command (9.2).
  static double hover_thrust(const PlantSettings& s) {
    return s.parameters.mass * s.parameters.gravity;
  }
  static LaneTables<P> lane_tables(std::span<const FlightDisturbances> disturbances,
                                   const double* FlightDisturbances::*table) {
    LaneTables<P> lanes;
    for (std::size_t lane = 0; lane < lanes.tables.size(); ++lane)
      lanes.tables[lane] = disturbances[std::min(lane, disturbances.size() - 1)].*table;
    return lanes;
  }
  static long extreme_delay(std::span<const ControlSchedule> schedules, bool longest) {
    long d = schedules[0].delay;
    for (const ControlSchedule& c : schedules)
      d = longest ? std::max(d, c.delay) : std::min(d, c.delay);
    return d;
  }

  // The air's velocity during step n (3 values), or null without drag: the table's own row when
  // the lanes share it, else the lanes' rows gathered once per step.
  const P* air(long n) const {
    if (!wind_.present()) return nullptr;
    if constexpr (std::is_floating_point_v<P>) {
      return wind_.tables[0] + 3 * n;
    } else {
      if (air_step_ != n) {
        for (int c = 0; c < 3; ++c) air_[c] = wind_.at(3 * n + c);
        air_step_ = n;
      }
      return air_.data();
    }
  }
  std::array<P, 3> wind_at(long n) const {
    const P* w = air(n);
    if (!w) return {P(0.0), P(0.0), P(0.0)};
    return {w[0], w[1], w[2]};
  }

  // The measured plant state (9.3): x + n with the draws of tick n's noise instant.
  void measured_into(Sample& s, const T* x, long n) const {
    for (int i = 0; i < kPlantStateSize; ++i)
      s.measured[i] = noise_.present() ? x[i] + noise_draw(n, i) : x[i];
  }

  // The controller at the state x under reference ref, reading the measured state of tick n's
  // noise instant; `s`, when given, receives the measured state.
  template <class Reference>
  auto control(const Reference& ref, const T* x, const T* integral, const AttitudeTrig<T>& trig,
               long n, Sample* s) const {
    if (!noise_.present()) {
      if (s) measured_into(*s, x, n);
      return controller_.evaluate(ref, x, integral, trig);
    }
    std::array<T, kPlantStateSize> measured;
    for (int i = 0; i < kPlantStateSize; ++i) measured[i] = x[i] + noise_draw(n, i);
    if (s) s->measured = measured;
    // Gravity compensation and eq. (16) use the measured angles too.
    const AttitudeTrig<T> measured_trig =
        AttitudeTrig<T>::from_angles(measured[kPhi], measured[kTheta], measured[kPsi]);
    return controller_.evaluate(ref, measured.data(), integral, measured_trig);
  }

  // The continuous closed loop's right-hand side at tick n's stage with reference ref.
  template <class Reference>
  Evaluation evaluate(long n, const Reference& ref, const State& s, State& ds,
                      Sample* sample) const {
    const T* x = s.data();
    const AttitudeTrig<T> trig = AttitudeTrig<T>::from_angles(x[kPhi], x[kTheta], x[kPsi]);
    const auto out = control(ref, x, x + kPlantPart, trig, n, sample);
    const Drive drive = plant_.drive(out.u1, out.u2, out.u3, out.u4);
    plant_derivative(n, x, trig, drive, ds.data());
    for (int i = 0; i < kTrackedCount; ++i) ds[kPlantPart + i] = out.error[i];
    return {out, drive};
  }
  template <class Reference>
  [[gnu::flatten]] void rates(long n, const Reference& ref, const State& s, State& ds) const {
    evaluate(n, ref, s, ds, nullptr);
  }

  // The sampled-data loop's plant under the command in effect, during step n.
  [[gnu::flatten]] void plant_rates(long n, const State& s, State& ds) const {
    const T* x = s.data();
    const AttitudeTrig<T> trig = AttitudeTrig<T>::from_angles(x[kPhi], x[kTheta], x[kPsi]);
    plant_derivative(n, x, trig, active_.drive, ds.data());
  }

  // 9.2: control instant k = n / period reads the measured state and the filtered reference at
  // t_n, outputs with I_k, steps I_{k+1} = I_k + T_c e1, and queues its command to take effect
  // each lane's `delay` steps later.
  void control_instant(long n) {
    const T* x = y_.data();
    const AttitudeTrig<T> trig = AttitudeTrig<T>::from_angles(x[kPhi], x[kTheta], x[kPsi]);
    Sample read;
    const auto out = with_reference(n, kStageStart, [&](const auto& ref) {
      return control(ref, x, integral_.data(), trig, n, &read);
    });
    last_measured_ = read.measured;
    for (int i = 0; i < kTrackedCount; ++i)
      integral_[i] = integral_[i] + out.error[i] * control_period_s_;
    // It would never take effect, in any lane: not even in the one that started last.
    if (n - *std::max_element(start_.begin(), start_.end()) + min_delay_ > table_.steps()) return;
    const std::size_t slot = (pending_head_ + pending_count_) % pending_.size();
    pending_[slot] = {n,
                      plant_.drive(out.u1, out.u2, out.u3, out.u4),
                      out.u1,
                      out.u2,
                      out.u3,
                      out.u4,
                      out.phi_command,
                      out.theta_command};
    ++pending_count_;
  }

  // The queued commands whose delay ends at node n take effect (in the lanes with that delay);
  // those every lane has taken leave the queue.
  void take_effect(long n) {
    for (std::size_t j = 0; j < pending_count_; ++j) {
      const Command& c = pending_[(pending_head_ + j) % pending_.size()];
      const long age = n - c.instant;
      if (age < min_delay_ || age > max_delay_) continue;
      if constexpr (std::is_floating_point_v<P>) {
        active_ = c;  // one delay: age is it
      } else {
        // No lane may have this delay (delays of whole control periods skip the ages between).
        const auto taking = delays_ == P(static_cast<double>(age));
        if (any(taking)) blend(taking, c, active_);
      }
    }
    while (pending_count_ > 0 && n - pending_[pending_head_].instant >= max_delay_) {
      pending_head_ = (pending_head_ + 1) % pending_.size();
      --pending_count_;
    }
  }

  // The sample at node n under command c.
  void fill_sample(long n, const Command& c, Sample& s) const {
    with_reference(n, kStageStart, [&](const auto& ref) {
      controller_.tracking_errors(ref, y_.data(), c.phi_command, c.theta_command,
                                  s.control.error.data());
    });
    s.control.u1 = c.u1;
    s.control.u2 = c.u2;
    s.control.u3 = c.u3;
    s.control.u4 = c.u4;
    s.control.phi_command = c.phi_command;
    s.control.theta_command = c.theta_command;
    s.commanded = c.drive.commanded;
    s.speeds = plant_.speeds(y_.data(), c.drive);
    s.body = plant_.body(y_.data(), c.drive);
  }

  // `into` takes `from`'s values in the lanes of `mask`.
  template <class Mask>
  static void blend(const Mask& mask, const Command& from, Command& into) {
    auto take = [&](T& v, const T& other) { v = select(mask, other, v); };
    take(into.drive.body.u1, from.drive.body.u1);
    take(into.drive.body.u2, from.drive.body.u2);
    take(into.drive.body.u3, from.drive.body.u3);
    take(into.drive.body.u4, from.drive.body.u4);
    take(into.drive.body.rotor_speed_sum, from.drive.body.rotor_speed_sum);
    for (int i = 0; i < 4; ++i) {
      take(into.drive.speed_command[i], from.drive.speed_command[i]);
      take(into.drive.commanded[i], from.drive.commanded[i]);
    }
    take(into.u1, from.u1);
    take(into.u2, from.u2);
    take(into.u3, from.u3);
    take(into.u4, from.u4);
    take(into.phi_command, from.phi_command);
    take(into.theta_command, from.theta_command);
  }

  Plant plant_;
  const Controller& controller_;
  const References& table_;
  LaneTables<P> noise_;
  LaneTables<P> wind_;
  long period_;  // steps between control instants (9.2), shared by the lanes
  P delays_;     // each lane's delay in steps, as a double
  long min_delay_, max_delay_;
  double control_period_s_;
  mutable std::array<P, 3> air_{};  // lane-wise wind: the air's velocity during step air_step_
  mutable long air_step_ = -1;
  double hover_speed_;  // W_h, nominal (9.1)
  // Refilled batches: the tick at which each lane's flight started, and whether they all agree.
  std::array<long, kLanes> start_{};
  bool aligned_ = true;
  // Refilled variant batches: each lane's settings and schedule (retarget).
  std::array<PlantSettings, std::is_floating_point_v<P> ? 0 : kLanes> lane_settings_{};
  std::array<ControlSchedule, std::is_floating_point_v<P> ? 0 : kLanes> lane_schedules_{};
  mutable std::array<T, 3> lane_air_{};  // the lanes' own wind rows during tick lane_air_tick_
  mutable long lane_air_tick_ = -1;
  Command hover_;   // u = (m g, 0, 0, 0), phi_d = theta_d = 0, before any command (9.2)
  Command active_;  // the command in effect (sampled)
  State y_;
  State k1_;  // continuous: the derivative at the current node, which starts the next step
  std::array<T, kTrackedCount> integral_;         // sampled: I_k
  std::array<T, kPlantStateSize> last_measured_;  // sampled: the state the controller last read
  std::vector<Command> pending_;                  // sampled: queued commands, a ring
  std::size_t pending_head_ = 0, pending_count_ = 0;
};

}  // namespace quadtune
