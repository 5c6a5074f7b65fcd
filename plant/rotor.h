#pragma once

// The rotor mixer of eq. (3), its inverse, and the rotor models of docs/model.md section 2.

#include <array>
#include <cmath>
#include <limits>

#include "quadtune/plant/parameters.h"
#include "quadtune/plant/plant_state.h"
#include "quadtune/plant/scalar.h"

namespace quadtune {

// How the commanded u1..u4 reach the body.
enum class RotorModel {
  kIdeal,      // u acts exactly as commanded; rotor speeds only feed Wr (the default)
  kSaturated,  // squared speeds clamped to [0, W_max^2], u recomputed from the clamped speeds
  kLagged,     // docs/model.md section 9.1: saturated commands reach four first-order rotor speed
               // states
};

template <class T>
using RotorSpeedsSquared = std::array<T, 4>;

// Eq. (3) with the last row corrected to `d -d d -d` [resolved]:
//   u1 = b (W1^2 + W2^2 + W3^2 + W4^2),  u2 = b (W3^2 - W1^2),
//   u3 = b (W4^2 - W2^2),                u4 = d (W1^2 - W2^2 + W3^2 - W4^2).
// b and d are doubles, or batches holding each lane's (plant/lanes.h).
template <class T, class P>
std::array<T, 4> mix(const P& b, const P& d, const RotorSpeedsSquared<T>& w2) {
  return {(w2[0] + w2[1] + w2[2] + w2[3]) * b, (w2[2] - w2[0]) * b, (w2[3] - w2[1]) * b,
          (w2[0] - w2[1] + w2[2] - w2[3]) * d};
}
template <class T>
std::array<T, 4> mix(const QuadrotorParameters& p, const RotorSpeedsSquared<T>& w2) {
  return mix(p.thrust_factor, p.drag_factor, w2);
}

// The inverse of eq. (3): squared rotor speeds that produce u1..u4. With A = u1/b and
// B = u4/d, W1^2 + W3^2 = (A + B)/2 and W2^2 + W4^2 = (A - B)/2; u2 and u3 split each pair.
template <class T>
RotorSpeedsSquared<T> unmix(const QuadrotorParameters& p, const T& u1, const T& u2, const T& u3,
                            const T& u4) {
  const double inv_b = 1.0 / p.thrust_factor;
  const double inv_d = 1.0 / p.drag_factor;
  const T odd_pair = (u1 * inv_b + u4 * inv_d) * 0.5;   // W1^2 + W3^2
  const T even_pair = (u1 * inv_b - u4 * inv_d) * 0.5;  // W2^2 + W4^2
  const T roll_split = u2 * inv_b;                      // W3^2 - W1^2
  const T pitch_split = u3 * inv_b;                     // W4^2 - W2^2
  return {(odd_pair - roll_split) * 0.5, (even_pair - pitch_split) * 0.5,
          (odd_pair + roll_split) * 0.5, (even_pair + pitch_split) * 0.5};
}

// Wi = sqrt(max(Wi^2, 0)), with the floor at the smallest normal double instead of 0: a stopped
// rotor then spins at 1.5e-154 rad/s, which changes no result, but sqrt's derivative stays finite,
// so a Jet or dual number gets the true derivative 0 there instead of 0 * inf = NaN.
template <class T>
T rotor_speed(const T& speed_squared) {
  using std::fmax;
  using std::sqrt;
  return sqrt(fmax(speed_squared, T(std::numeric_limits<double>::min())));
}

// Eq. (4): Wr = W1 - W2 + W3 - W4.
template <class T>
T rotor_speed_sum(const RotorSpeedsSquared<T>& w2) {
  return rotor_speed(w2[0]) - rotor_speed(w2[1]) + rotor_speed(w2[2]) - rotor_speed(w2[3]);
}

// Turns commanded inputs into the inputs that act on the body, under the chosen rotor model.
// The model is a setting, not a state value, so selecting it is not a branch on the state.
template <class T>
BodyInputs<T> apply_rotor_model(const QuadrotorParameters& p, RotorModel model, const T& u1,
                                const T& u2, const T& u3, const T& u4) {
  RotorSpeedsSquared<T> w2 = unmix(p, u1, u2, u3, u4);
  if (model == RotorModel::kIdeal) return {u1, u2, u3, u4, rotor_speed_sum(w2)};
  // kSaturated (kLagged runs on the flight loop, plant/flight_loop.h).
  const double w2_max = p.max_rotor_speed * p.max_rotor_speed;
  for (T& w : w2) w = clamp_to_range(w, w2_max);
  const std::array<T, 4> u = mix(p, w2);
  return {u[0], u[1], u[2], u[3], rotor_speed_sum(w2)};
}

}  // namespace quadtune
