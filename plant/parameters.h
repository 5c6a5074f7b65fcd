#pragma once

// Physical parameters of the quadrotor (MODEL.md section 1, paper Table I).

namespace quadtune {

struct QuadrotorParameters {
  double Ixx = 7.5e-3;            // kg m^2
  double Iyy = 7.5e-3;            // kg m^2
  double Izz = 1.3e-2;            // kg m^2
  double Jr = 6e-5;               // kg m^2, rotor inertia
  double arm_length = 0.23;       // l, m
  double thrust_factor = 3.5e-5;  // b, N s^2
  double drag_factor = 7.5e-7;    // d, N m s^2
  // [resolved] The paper gives no mass; 0.65 kg is the OS4 quadrotor's (MODEL.md section 1).
  double mass = 0.65;     // kg
  double gravity = 9.81;  // m/s^2
  // [resolved] Rotor speed limit, used only by the `saturated` rotor model.
  double max_rotor_speed = 400.0;  // rad/s
};

// Constants of eq. (1) derived once from the parameters, so that the right-hand side multiplies
// where the equation divides.
struct PlantConstants {
  explicit PlantConstants(const QuadrotorParameters& p)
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

  double inv_mass;
  double roll_inertia_coupling;   // (Iyy - Izz) / Ixx
  double pitch_inertia_coupling;  // (Izz - Ixx) / Iyy
  double yaw_inertia_coupling;    // (Ixx - Iyy) / Izz
  double roll_gyro;               // Jr / Ixx
  double pitch_gyro;              // Jr / Iyy
  double roll_torque_gain;        // l / Ixx
  double pitch_torque_gain;       // l / Iyy
  double inv_Izz;
  double gravity;
};

}  // namespace quadtune
