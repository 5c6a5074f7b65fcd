#pragma once

// The flight-realism settings of docs/model.md section 9. With every one at its default the loop is
// the idealised one of sections 1-8, and section 8 holds exactly.

#include <cstdint>

namespace quadtune {

// MIL-F-8785C low-altitude turbulence levels (docs/model.md section 9.4).
enum class Turbulence { kNone, kLight, kModerate };

// The Dryden parameters of one level, h clipped to 10 ft = 3.05 m (docs/model.md section 9.4
// table).
struct DrydenLevel {
  double sigma_horizontal;   // sigma_u = sigma_v, m/s
  double sigma_vertical;     // sigma_w, m/s
  double length_horizontal;  // L_u = L_v, m
  double length_vertical;    // L_w, m
};

inline DrydenLevel dryden_level(Turbulence t) {
  switch (t) {
    case Turbulence::kLight:
      return {1.515, 0.772, 23.05, 3.05};
    case Turbulence::kModerate:
      return {3.030, 1.543, 23.05, 3.05};
    default:
      return {0.0, 0.0, 23.05, 3.05};
  }
}

struct RealismSettings {
  // 9.1: first-order rotor speed lag, s; > 0 makes the rotor model `lagged`.
  double motor_tau = 0.0;
  // 9.2: sampled-data controller, Hz (0 = continuous), and its delay, s.
  double control_rate = 0.0;
  double control_delay = 0.0;
  // 9.3: standard deviations of the measurement noise.
  double noise_position = 0.0;  // m
  double noise_velocity = 0.0;  // m/s
  double noise_angle = 0.0;     // rad
  double noise_rate = 0.0;      // rad/s
  std::uint64_t disturbance_seed = 1;
  // 9.4: linear drag, N s/m, against the air: mean wind and Dryden turbulence.
  double drag = 0.0;
  double wind_speed = 0.0;      // m/s
  double wind_direction = 0.0;  // rad, the mean wind blows along (cos, sin, 0)
  Turbulence turbulence = Turbulence::kNone;
  // 9.5: the plant's m, Ixx, Iyy, Izz, b and d are the nominal ones times these.
  double mass_scale = 1.0;
  double Ixx_scale = 1.0;
  double Iyy_scale = 1.0;
  double Izz_scale = 1.0;
  double thrust_scale = 1.0;
  double torque_scale = 1.0;

  bool operator==(const RealismSettings&) const = default;
  bool lagged() const { return motor_tau > 0.0; }
  bool sampled() const { return control_rate > 0.0; }
  bool has_noise() const {
    return noise_position > 0.0 || noise_velocity > 0.0 || noise_angle > 0.0 || noise_rate > 0.0;
  }
  bool has_drag() const { return drag > 0.0; }
  bool has_scales() const {
    return mass_scale != 1.0 || Ixx_scale != 1.0 || Iyy_scale != 1.0 || Izz_scale != 1.0 ||
           thrust_scale != 1.0 || torque_scale != 1.0;
  }
  // Whether every setting that changes the flight is at its default (the seed alone changes
  // nothing without noise or turbulence; wind changes nothing without drag).
  bool idealised() const {
    return !lagged() && !sampled() && !has_noise() && !has_drag() && !has_scales();
  }
};

}  // namespace quadtune
