#pragma once

// Physical parameters of the quadrotor (docs/model.md section 1, paper Table I).

#include <span>

#include "quadtune/plant/lanes.h"

namespace quadtune {

struct QuadrotorParameters {
  double Ixx = 7.5e-3;            // kg m^2
  double Iyy = 7.5e-3;            // kg m^2
  double Izz = 1.3e-2;            // kg m^2
  double Jr = 6e-5;               // kg m^2, rotor inertia
  double arm_length = 0.23;       // l, m
  double thrust_factor = 3.5e-5;  // b, N s^2
  double drag_factor = 7.5e-7;    // d, N m s^2
  // [resolved] The paper gives no mass; 0.65 kg is the OS4 quadrotor's (docs/model.md section 1).
  double mass = 0.65;     // kg
  double gravity = 9.81;  // m/s^2
  // [resolved] Rotor speed limit, used only by the `saturated` rotor model.
  double max_rotor_speed = 400.0;  // rad/s

  bool operator==(const QuadrotorParameters&) const = default;
};

// Constants of eq. (1) derived once from the parameters, so that the right-hand side multiplies
// where the equation divides. P is the lane type (plant/lanes.h): a double, or a batch holding
// each lane's constants.
template <class P>
struct PlantConstantsOf {
  explicit PlantConstantsOf(const QuadrotorParameters& p)
      : inv_mass(1.0 / p.mass),
        roll_inertia_coupling((p.Iyy - p.Izz) / p.Ixx),
        pitch_inertia_coupling((p.Izz - p.Ixx) / p.Iyy),
        yaw_inertia_coupling((p.Ixx - p.Iyy) / p.Izz),
        roll_gyro(p.Jr / p.Ixx),
        pitch_gyro(p.Jr / p.Iyy),
        roll_torque_gain(p.arm_length / p.Ixx),
        pitch_torque_gain(p.arm_length / p.Iyy),
        inv_Izz(1.0 / p.Izz),
        gravity(p.gravity) {}
  // Lane i's constants are lanes[i]'s.
  explicit PlantConstantsOf(std::span<const PlantConstantsOf<double>> lanes)
      : inv_mass(per_lane<P>(lanes, &PlantConstantsOf<double>::inv_mass)),
        roll_inertia_coupling(per_lane<P>(lanes, &PlantConstantsOf<double>::roll_inertia_coupling)),
        pitch_inertia_coupling(
            per_lane<P>(lanes, &PlantConstantsOf<double>::pitch_inertia_coupling)),
        yaw_inertia_coupling(per_lane<P>(lanes, &PlantConstantsOf<double>::yaw_inertia_coupling)),
        roll_gyro(per_lane<P>(lanes, &PlantConstantsOf<double>::roll_gyro)),
        pitch_gyro(per_lane<P>(lanes, &PlantConstantsOf<double>::pitch_gyro)),
        roll_torque_gain(per_lane<P>(lanes, &PlantConstantsOf<double>::roll_torque_gain)),
        pitch_torque_gain(per_lane<P>(lanes, &PlantConstantsOf<double>::pitch_torque_gain)),
        inv_Izz(per_lane<P>(lanes, &PlantConstantsOf<double>::inv_Izz)),
        gravity(per_lane<P>(lanes, &PlantConstantsOf<double>::gravity)) {}

  P inv_mass;
  P roll_inertia_coupling;   // (Iyy - Izz) / Ixx
  P pitch_inertia_coupling;  // (Izz - Ixx) / Iyy
  P yaw_inertia_coupling;    // (Ixx - Iyy) / Izz
  P roll_gyro;               // Jr / Ixx
  P pitch_gyro;              // Jr / Iyy
  P roll_torque_gain;        // l / Ixx
  P pitch_torque_gain;       // l / Iyy
  P inv_Izz;
  P gravity;
};

using PlantConstants = PlantConstantsOf<double>;

}  // namespace quadtune
