#pragma once

// The closed loop of docs/model.md section 5: plant (12 states) + controller integrators, driven by
// the filtered references. Generic over the controller, so the plant layer knows none.
//
// A Controller provides:
//   using Scalar;                       the scalar type of its gains and of the state
//   static constexpr int kStateSize;    its integrator states
//   Output evaluate(const FilteredReference&, const Scalar* plant_state,
//                   const Scalar* integrators, const AttitudeTrig<Scalar>&) const;
// where Output has u1..u4 and error[kStateSize]: the tracked errors, which are both the
// integrators' rates (I' = e1) and the fitness samples.

#include <array>

#include "quadtune/plant/attitude_trig.h"
#include "quadtune/plant/dynamics.h"
#include "quadtune/plant/parameters.h"
#include "quadtune/plant/prefilter.h"
#include "quadtune/plant/realism.h"
#include "quadtune/plant/reference_table.h"
#include "quadtune/plant/rk4.h"
#include "quadtune/plant/rotor.h"
#include "quadtune/plant/scalar.h"
#include "quadtune/plant/trajectory.h"

namespace quadtune {

struct PlantSettings {
  QuadrotorParameters parameters;
  RotorModel rotor_model = RotorModel::kIdeal;  // [resolved] the paper shows no saturation
  PrefilterSettings prefilter;
  double dt = 1e-3;  // RK4 step, s
  // docs/model.md section 5: a run diverges when a state is not finite or |phi| or |theta| exceeds
  // this.
  double divergence_angle = 1.5;  // rad
  // docs/model.md section 9; at its defaults the loop is this file's (plant/flight_loop.h
  // otherwise).
  RealismSettings realism;

  bool operator==(const PlantSettings&) const = default;
};

template <class Controller>
class ClosedLoop {
 public:
  using Scalar = typename Controller::Scalar;
  static constexpr int kTrackedCount = Controller::kStateSize;
  static constexpr int kStateSize = kPlantStateSize + Controller::kStateSize;
  using State = std::array<Scalar, kStateSize>;
  using ControllerOutput = decltype(std::declval<const Controller&>().evaluate(
      std::declval<const FilteredReference&>(), nullptr, nullptr,
      std::declval<const AttitudeTrig<Scalar>&>()));

  // One right-hand side: the controller's output and the inputs that reach the body.
  struct Evaluation {
    ControllerOutput control;
    BodyInputs<Scalar> body;
  };

  ClosedLoop(const PlantSettings& settings, const Controller& controller)
      : parameters_(settings.parameters),
        constants_(settings.parameters),
        rotor_model_(settings.rotor_model),
        controller_(controller) {}

  // d/dt of the closed-loop state under reference `ref` (a FilteredReference, or per-lane
  // references for a SIMD batch: plant/batch_simulator.h). Branch-free in the state.
  template <class Reference>
  Evaluation derivative(const Reference& ref, const State& s, State& ds) const {
    const Scalar* x = s.data();
    const Scalar* integral = s.data() + kPlantStateSize;
    const AttitudeTrig<Scalar> trig =
        AttitudeTrig<Scalar>::from_angles(x[kPhi], x[kTheta], x[kPsi]);
    // Explicit zeros for e.body, set just below: `{}` would value-initialise it, which for a SIMD
    // batch is a call to memset in the middle of the right-hand side.
    Evaluation e{controller_.evaluate(ref, x, integral, trig),
                 {Scalar(0.0), Scalar(0.0), Scalar(0.0), Scalar(0.0), Scalar(0.0)}};
    e.body = apply_rotor_model(parameters_, rotor_model_, e.control.u1, e.control.u2, e.control.u3,
                               e.control.u4);
    plant_derivative(constants_, x, trig, e.body, ds.data());
    for (int i = 0; i < kTrackedCount; ++i) ds[kPlantStateSize + i] = e.control.error[i];
    return e;
  }

  // The derivative alone, for the RK4 stages, which sample nothing. Flattened, so that the
  // stages store no Evaluation: for a SIMD batch that is 17 vectors per stage (12% of a batched
  // `step` evaluation).
  // derivative() flattened, for the batched driver, which inlines it: a call left inside would
  // spill the whole state, since no SIMD register survives a call.
  template <class Reference>
  [[gnu::flatten]] Evaluation flat_derivative(const Reference& ref, const State& s,
                                              State& ds) const {
    return derivative(ref, s, ds);
  }

  template <class Reference>
  [[gnu::flatten]] void rates(const Reference& ref, const State& s, State& ds) const {
    derivative(ref, s, ds);
  }

 private:
  QuadrotorParameters parameters_;
  PlantConstants constants_;
  RotorModel rotor_model_;
  const Controller& controller_;
};

// Advances the closed loop along the filtered references of a shared ReferenceTable, or of a
// single flight's ReferenceStream (plant/reference_stream.h), which reads alike: 18 states per
// step.
template <class Controller, class References = ReferenceTable>
class TableIntegrator {
 public:
  using Loop = ClosedLoop<Controller>;
  using State = typename Loop::State;

  TableIntegrator(const Loop& loop, const References& table) : loop_(loop), table_(table) {}

  long steps() const { return table_.steps(); }
  double dt() const { return table_.dt(); }
  const FilteredReference& reference_at_node(long n, const State&) const { return table_.node(n); }

  // The derivative at node n, into k1.
  typename Loop::Evaluation evaluate_node(long n, const State& y, State& k1) const {
    return loop_.derivative(table_.node(n), y, k1);
  }
  void advance(long n, State& y, const State& k1) const {
    rk4_advance(y, k1, table_.dt(), [&](int stage, const State& ys, State& k) {
      loop_.rates(table_.at(n, stage), ys, k);
    });
  }
  static const State& closed_loop_part(const State& y) { return y; }

 private:
  const Loop& loop_;
  const References& table_;
};

// The literal 38-state ODE of docs/model.md section 5: closed loop + the 20 prefilter states, with
// the raw references evaluated at each stage's own time. It is the specification's definition;
// TableIntegrator computes the same thing faster, and a test holds the two together.
template <class Controller>
class FullOdeIntegrator {
 public:
  using Loop = ClosedLoop<Controller>;
  using Scalar = typename Loop::Scalar;
  using LoopState = typename Loop::State;
  static constexpr int kStateSize = Loop::kStateSize + kPrefilterStateSize;
  using State = std::array<Scalar, kStateSize>;

  FullOdeIntegrator(const Loop& loop, const Trajectory& trajectory, const PrefilterSettings& filter,
                    double dt)
      : loop_(loop),
        trajectory_(trajectory),
        filter_(filter),
        dt_(dt),
        steps_(step_count(trajectory.duration(), dt)) {}

  long steps() const { return steps_; }
  double dt() const { return dt_; }
  FilteredReference reference_at_node(long, const State& y) const { return reference_at(y); }
  FilteredReference reference_at(const State& y) const {
    double q[kPrefilterStateSize];
    for (int i = 0; i < kPrefilterStateSize; ++i)
      q[i] = ScalarTraits<Scalar>::value(y[Loop::kStateSize + i]);
    return filtered_reference_of(filter_, q);
  }

  typename Loop::Evaluation evaluate_node(long n, const State& y, State& k1) const {
    return derivative(rk4_stage_time(n, kStageStart, dt_), y, k1);
  }
  void advance(long n, State& y, const State& k1) const {
    rk4_advance(y, k1, dt_, [&](int stage, const State& ys, State& k) {
      derivative(rk4_stage_time(n, stage, dt_), ys, k);
    });
  }
  static LoopState closed_loop_part(const State& y) {
    LoopState s;
    for (int i = 0; i < Loop::kStateSize; ++i) s[i] = y[i];
    return s;
  }

 private:
  typename Loop::Evaluation derivative(double t, const State& y, State& dy) const {
    const RawReference raw = trajectory_.at(t);
    const double channels[kReferenceChannels] = {raw.x, raw.y, raw.z, raw.psi};
    for (int c = 0; c < kReferenceChannels; ++c) {
      const int offset = Loop::kStateSize + c * kPrefilterOrder;
      prefilter_derivative(filter_, y.data() + offset, channels[c], dy.data() + offset);
    }
    LoopState dloop;
    const auto e = loop_.derivative(reference_at(y), closed_loop_part(y), dloop);
    for (int i = 0; i < Loop::kStateSize; ++i) dy[i] = dloop[i];
    return e;
  }

  const Loop& loop_;
  const Trajectory& trajectory_;
  PrefilterSettings filter_;
  double dt_;
  long steps_;
};

}  // namespace quadtune
