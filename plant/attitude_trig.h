#pragma once

// Sines and cosines of the Euler angles, computed once per right-hand side and shared by the
// controller (eq. 16 and gravity compensation) and the plant (eq. 1).

namespace quadtune {

template <class T>
struct AttitudeTrig {
  T sin_phi, cos_phi, sin_theta, cos_theta, sin_psi, cos_psi;

  static AttitudeTrig from_angles(const T& phi, const T& theta, const T& psi) {
    using std::cos;
    using std::sin;
    return {sin(phi), cos(phi), sin(theta), cos(theta), sin(psi), cos(psi)};
  }
};

}  // namespace quadtune
