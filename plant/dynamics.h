#pragma once

// The Newton-Euler quadrotor of eq. (1) (docs/model.md section 2). Eq. (5)-(10) of the paper drop
// the 1/I and 1/m factors; eq. (1) is authoritative.

#include "quadtune/plant/attitude_trig.h"
#include "quadtune/plant/parameters.h"
#include "quadtune/plant/plant_state.h"

namespace quadtune {

// Writes d/dt of the 12 plant states into `dx`.
template <class T, class P>
void plant_derivative(const PlantConstantsOf<P>& c, const T* x, const AttitudeTrig<T>& a,
                      const BodyInputs<T>& in, T* dx) {
  const T specific_thrust = in.u1 * c.inv_mass;  // u1 / m
  const T& p = x[kPhiRate];
  const T& q = x[kThetaRate];
  const T& r = x[kPsiRate];

  dx[kX] = x[kVx];
  dx[kY] = x[kVy];
  dx[kZ] = x[kVz];
  dx[kVx] = (a.cos_psi * a.sin_theta * a.cos_phi + a.sin_psi * a.sin_phi) * specific_thrust;
  dx[kVy] = (a.sin_psi * a.sin_theta * a.cos_phi - a.cos_psi * a.sin_phi) * specific_thrust;
  dx[kVz] = (a.cos_theta * a.cos_phi) * specific_thrust - c.gravity;
  dx[kPhi] = p;
  dx[kTheta] = q;
  dx[kPsi] = r;
  // (Iyy - Izz) theta' psi' / Ixx - Jr Wr theta' / Ixx + l u2 / Ixx
  dx[kPhiRate] = q * r * c.roll_inertia_coupling - in.rotor_speed_sum * q * c.roll_gyro +
                 in.u2 * c.roll_torque_gain;
  // (Izz - Ixx) phi' psi' / Iyy + Jr Wr phi' / Iyy + l u3 / Iyy
  dx[kThetaRate] = p * r * c.pitch_inertia_coupling + in.rotor_speed_sum * p * c.pitch_gyro +
                   in.u3 * c.pitch_torque_gain;
  // ((Ixx - Iyy) phi' theta' + u4) / Izz
  dx[kPsiRate] = p * q * c.yaw_inertia_coupling + in.u4 * c.inv_Izz;
}

}  // namespace quadtune
