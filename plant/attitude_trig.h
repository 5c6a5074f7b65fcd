#pragma once

// Sines and cosines of the Euler angles, computed once per right-hand side and shared by the
// controller (eq. 16 and gravity compensation) and the plant (eq. 1).

#include <cmath>

namespace quadtune {

// sin and cos of one angle. Specialise it for a scalar type with a cheaper joint sincos (a SIMD
// batch, plant/simd.h); a specialisation is found at instantiation, wherever it lives.
template <class T>
struct SinCos {
  static void of(const T& angle, T& sin_angle, T& cos_angle) {
    using std::cos;
    using std::sin;
    sin_angle = sin(angle);
    cos_angle = cos(angle);
  }
};

template <class T>
struct AttitudeTrig {
  T sin_phi, cos_phi, sin_theta, cos_theta, sin_psi, cos_psi;

  static AttitudeTrig from_angles(const T& phi, const T& theta, const T& psi) {
    AttitudeTrig a;
    SinCos<T>::of(phi, a.sin_phi, a.cos_phi);
    SinCos<T>::of(theta, a.sin_theta, a.cos_theta);
    SinCos<T>::of(psi, a.sin_psi, a.cos_psi);
    return a;
  }
};

}  // namespace quadtune
