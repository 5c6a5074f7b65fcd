#pragma once

#include <array>

// The 12 plant states of eq. (1), in the order of docs/model.md section 2.

namespace quadtune {

enum PlantIndex : int {
  kX = 0,
  kY,
  kZ,
  kVx,
  kVy,
  kVz,
  kPhi,
  kTheta,
  kPsi,
  kPhiRate,
  kThetaRate,
  kPsiRate,
  kPlantStateSize
};

template <class T>
using PlantState = std::array<T, kPlantStateSize>;

// The control inputs u1..u4 as they act on the body, and the overall rotor speed Wr of eq. (4).
template <class T>
struct BodyInputs {
  T u1, u2, u3, u4;
  T rotor_speed_sum;  // Wr = W1 - W2 + W3 - W4
};

}  // namespace quadtune
