#pragma once

// Sines and cosines of the Euler angles, computed once per right-hand side and shared by the
// controller (eq. 16 and gravity compensation) and the plant (eq. 1).

#include <cmath>

#include "quadtune/plant/sincos.h"

namespace quadtune {

// sin and cos of one angle: the C library's, through argument-dependent lookup, for a scalar type
// such as a dual number. Specialised for double here, and for a SIMD batch (plant/simd.h) and a
// ceres::Jet (problems/quadrotor_derivative_kernels.h), wherever it lives: found at instantiation.
template <class T>
struct SinCos {
  static void of(const T& angle, T& sin_angle, T& cos_angle) {
    using std::cos;
    using std::sin;
    sin_angle = sin(angle);
    cos_angle = cos(angle);
  }
};

// The scalar path runs the same operations as the SIMD lanes (plant/sincos.h), so that a
// candidate's J does not depend on the path that evaluates it.
template <>
struct SinCos<double> {
  static void of(double angle, double& sin_angle, double& cos_angle) {
    quadtune::sincos(angle, sin_angle, cos_angle);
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
