#pragma once

// Helpers that keep the templated simulation generic over its scalar type: double, a dual number,
// ceres::Jet or a SIMD batch. Every math call is unqualified so that argument-dependent lookup
// finds the overloads of the scalar's own namespace, and nothing here branches on a value.

#include <cmath>

namespace quadtune {

// x clamped to [-limit, +limit] with min and max, never with a branch.
template <class T>
T clamp_symmetric(const T& x, double limit) {
  using std::fmax;
  using std::fmin;
  return fmin(fmax(x, T(-limit)), T(limit));
}

// x clamped to [0, upper].
template <class T>
T clamp_to_range(const T& x, double upper) {
  using std::fmax;
  using std::fmin;
  return fmin(fmax(x, T(0.0)), T(upper));
}

}  // namespace quadtune

namespace quadtune {

// How the simulator reads a scalar's value. Specialise it for a scalar type (a Jet, a dual number)
// whose value is not a double; a specialisation is found at instantiation, wherever it lives.
template <class T>
struct ScalarTraits {
  static double value(const T& x) { return static_cast<double>(x); }
};

}  // namespace quadtune
