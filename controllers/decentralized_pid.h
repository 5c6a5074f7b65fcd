#pragma once

// The six-loop decentralized PID of docs/model.md section 4 (paper eq. 11-17).
//
// Each loop: e1 = r_f - x1, e2 = r_f' - x2, I' = e1, output Kp e1 + Ki I + Kd e2.
//   Ux, Uy, Uz = PID_x, PID_y, PID_z                       virtual accelerations
//   u1 = m (g + Uz) / (cos phi cos theta)                  [resolved] gravity compensation
//   phi_d   = (m / u1) (Ux sin psi - Uy cos psi)           eq. (16)
//   theta_d = (m / u1) (Ux cos psi + Uy sin psi)
//   phi_d, theta_d clamped to [-tilt_limit, +tilt_limit]
//   u2 = PID_phi(phi_d - phi, -phi'),  u3 = PID_theta(theta_d - theta, -theta')
//   u4 = PID_psi(psi_f - psi, psi_f' - psi')
// The attitude loops differentiate the measurement only, since phi_d' and theta_d' are not
// available.

#include <numbers>

#include "quadtune/controllers/gains.h"
#include "quadtune/controllers/loops.h"
#include "quadtune/plant/attitude_trig.h"
#include "quadtune/plant/plant_state.h"
#include "quadtune/plant/reference_table.h"
#include "quadtune/plant/scalar.h"

namespace quadtune {

struct PidSettings {
  // [resolved] Bound on phi_d and theta_d, inside the paper's (-pi/2, pi/2) (Assumption 3), so
  // that 1 / (cos phi cos theta) stays finite.
  double tilt_limit = std::numbers::pi / 4;
  // [resolved] u1 carries the weight, m g. Without it the paper's small Ki_z cannot hover.
  bool gravity_compensation = true;

  bool operator==(const PidSettings&) const = default;
};

// What one evaluation of the controller produces.
template <class T>
struct PidOutput {
  T u1, u2, u3, u4;              // commanded inputs
  T error[kLoopCount];           // e1 of each loop: the integrators' rates and the fitness samples
  T phi_command, theta_command;  // phi_d and theta_d after the tilt limit
};

template <class T>
class DecentralizedPid {
 public:
  using Scalar = T;
  static constexpr int kStateSize = kLoopCount;  // one integrator per loop

  DecentralizedPid(const LoopGains<T>& gains, const PidSettings& settings, double mass,
                   double gravity)
      : gains_(gains),
        tilt_limit_(settings.tilt_limit),
        mass_(mass),
        hover_acceleration_(settings.gravity_compensation ? gravity : 0.0) {}

  const LoopGains<T>& gains() const { return gains_; }
  // New gains (a batched run puts the next candidate in a lane: plant/batch_simulator.h).
  void set_gains(const LoopGains<T>& gains) { gains_ = gains; }

  // `x` is the plant state, `integral` the controller's kStateSize integrator states. `ref` is a
  // FilteredReference, or one whose values are of type T (each SIMD lane its own step's).
  template <class Reference>
  PidOutput<T> evaluate(const Reference& ref, const T* x, const T* integral,
                        const AttitudeTrig<T>& a) const {
    PidOutput<T> out;
    const T ex = T(ref.value[0]) - x[kX];
    const T ey = T(ref.value[1]) - x[kY];
    const T ez = T(ref.value[2]) - x[kZ];
    const T ux = pid(kLoopX, ex, integral[kLoopX], T(ref.rate[0]) - x[kVx]);
    const T uy = pid(kLoopY, ey, integral[kLoopY], T(ref.rate[1]) - x[kVy]);
    const T uz = pid(kLoopZ, ez, integral[kLoopZ], T(ref.rate[2]) - x[kVz]);

    // u1 / m = (g + Uz) / (cos phi cos theta), and m / u1 is its reciprocal.
    const T tilt = a.cos_phi * a.cos_theta;
    const T lift = uz + hover_acceleration_;
    const T mass_over_thrust = tilt / lift;
    out.u1 = lift / tilt * mass_;
    out.phi_command =
        clamp_symmetric((ux * a.sin_psi - uy * a.cos_psi) * mass_over_thrust, tilt_limit_);
    out.theta_command =
        clamp_symmetric((ux * a.cos_psi + uy * a.sin_psi) * mass_over_thrust, tilt_limit_);

    const T ephi = out.phi_command - x[kPhi];
    const T etheta = out.theta_command - x[kTheta];
    const T epsi = T(ref.value[3]) - x[kPsi];
    out.u2 = pid(kLoopPhi, ephi, integral[kLoopPhi], -x[kPhiRate]);
    out.u3 = pid(kLoopTheta, etheta, integral[kLoopTheta], -x[kThetaRate]);
    out.u4 = pid(kLoopPsi, epsi, integral[kLoopPsi], T(ref.rate[3]) - x[kPsiRate]);

    out.error[kLoopX] = ex;
    out.error[kLoopY] = ey;
    out.error[kLoopZ] = ez;
    out.error[kLoopPhi] = ephi;
    out.error[kLoopTheta] = etheta;
    out.error[kLoopPsi] = epsi;
    return out;
  }

  // The fitness samples' errors (docs/model.md sections 7 and 9.2-9.3) at the true state `x`,
  // against the filtered references and the attitude commands in effect: the same expressions as
  // evaluate()'s, which they equal when the controller reads the true state.
  template <class Reference>
  void tracking_errors(const Reference& ref, const T* x, const T& phi_command,
                       const T& theta_command, T* error) const {
    error[kLoopX] = T(ref.value[0]) - x[kX];
    error[kLoopY] = T(ref.value[1]) - x[kY];
    error[kLoopZ] = T(ref.value[2]) - x[kZ];
    error[kLoopPhi] = phi_command - x[kPhi];
    error[kLoopTheta] = theta_command - x[kTheta];
    error[kLoopPsi] = T(ref.value[3]) - x[kPsi];
  }

 private:
  // Eq. (14): Kp e1 + Ki int(e1) + Kd e2.
  T pid(int loop, const T& e1, const T& integral, const T& e2) const {
    const PidGains<T>& g = gains_[loop];
    return g.kp * e1 + g.ki * integral + g.kd * e2;
  }

  LoopGains<T> gains_;
  double tilt_limit_;
  double mass_;
  double hover_acceleration_;
};

}  // namespace quadtune
