#pragma once

// One sin and cos for every path of the simulation: the scalar one (double, and the value part
// of a ceres::Jet) and the SIMD lanes (xsimd::batch, plant/simd.h) run exactly these
// floating-point operations, so that a candidate's J is the same to the last bit whichever way it
// is evaluated (docs/design.md section 5.3, "one arithmetic"). No fast-math, no FMA contraction
// (CMakeLists.txt): an addition, a multiplication and nearbyint round the same way in a register
// and in a lane.
//
// x = r + n pi/2, n = nearbyint(x 2/pi), r = (x - n pio2_head) - n pio2_tail (fdlibm's two-part
// pi/2: n pio2_head is exact for |n| < 2^20), then fdlibm's minimax polynomials at r and the
// quadrant n mod 4. Within sincos_library_beyond, within 1 ulp of the C library (pi/4) or 2 ulps
// (tests/test_batch_fitness.cpp, BatchTrig). Beyond it (a yaw that has wound up over many turns),
// and for infinities and NaN, the C library's sin and cos, lane by lane: the same function of the
// same double on both paths.
//
// The polynomials are those of fdlibm's __kernel_sin and __kernel_cos (FreeBSD's evaluation
// order, error under 1 ulp):
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunSoft, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely granted, provided
//   that this notice is preserved.

#include <cmath>
#include <cstddef>
#include <numbers>
#include <type_traits>

namespace quadtune {

// |x| up to here is reduced by the two-part pi/2; beyond, the C library (1024 quarter turns).
inline constexpr double sincos_library_beyond = 1024.0 * (std::numbers::pi / 2);

namespace sincos_detail {

// What the kernel needs of a scalar, for double; a SIMD batch brings its own through
// argument-dependent lookup (xsimd::select, xsimd::all, xsimd::any).
inline double select(bool condition, double if_true, double if_false) {
  return condition ? if_true : if_false;
}
inline bool all(bool condition) {
  return condition;
}
inline bool any(bool condition) {
  return condition;
}

// sin and cos of r, |r| <= pi/4 (and a little beyond: the reduction's rounding).
template <class T>
void quarter_pi_polynomials(const T& x, T& sin_x, T& cos_x) {
  const double s1 = -1.66666666666666324348e-01, s2 = 8.33333333332248946124e-03,
               s3 = -1.98412698298579493134e-04, s4 = 2.75573137070700676789e-06,
               s5 = -2.50507602534068634195e-08, s6 = 1.58969099521155010221e-10;
  const double c1 = 4.16666666666666019037e-02, c2 = -1.38888888888741095749e-03,
               c3 = 2.48015872894767294178e-05, c4 = -2.75573143513906633035e-07,
               c5 = 2.08757232129817482790e-09, c6 = -1.13596475577881948265e-11;
  const T z = x * x;
  const T w = z * z;
  const T rs = (T(s2) + z * (T(s3) + z * s4)) + z * w * (T(s5) + z * s6);
  sin_x = x + z * x * (T(s1) + z * rs);
  const T rc = z * (T(c1) + z * (T(c2) + z * c3)) + w * w * (T(c4) + z * (T(c5) + z * c6));
  const T hz = z * 0.5;
  const T one_minus_hz = T(1.0) - hz;
  cos_x = one_minus_hz + (((T(1.0) - one_minus_hz) - hz) + z * rc);
}

// The C library's sin and cos where |x| is beyond sincos_library_beyond or x is not finite.
template <class T>
void library_beyond(const T& x, T& sin_x, T& cos_x) {
  if constexpr (std::is_floating_point_v<T>) {
    sin_x = std::sin(x);
    cos_x = std::cos(x);
  } else {
    constexpr std::size_t kLanes = T::size;
    double xs[kLanes], s[kLanes], c[kLanes];
    x.store_unaligned(xs);
    sin_x.store_unaligned(s);
    cos_x.store_unaligned(c);
    for (std::size_t lane = 0; lane < kLanes; ++lane)
      if (!(std::abs(xs[lane]) <= sincos_library_beyond)) {
        s[lane] = std::sin(xs[lane]);
        c[lane] = std::cos(xs[lane]);
      }
    sin_x = T::load_unaligned(s);
    cos_x = T::load_unaligned(c);
  }
}

// x = r + n pi/2 for n != 0 somewhere: the polynomials at r, then the quadrant; beyond
// sincos_library_beyond, and for infinities and NaN, the C library. Out of line, so that the
// common case (sincos below) inlines into the right-hand side.
template <class T>
[[gnu::noinline]] void reduced(const T& x, const T& n, T& sin_x, T& cos_x) {
  const double pio2_head = 1.57079632673412561417e+00;  // the first 33 bits of pi/2
  const double pio2_tail = 6.07710050650619224932e-11;  // pi/2 - pio2_head
  const T r = (x - n * pio2_head) - n * pio2_tail;
  T sin_r, cos_r;
  quarter_pi_polynomials(r, sin_r, cos_r);
  using std::floor;
  // q = n mod 4 in {0, 1, 2, 3}, exact for these n. sin(r + q pi/2): sin r, cos r, -sin r,
  // -cos r; cos(r + q pi/2): cos r, -sin r, -cos r, sin r.
  const T q = n - floor(n * 0.25) * 4.0;
  const auto odd = (q == T(1.0)) | (q == T(3.0));
  const T s = select(odd, cos_r, sin_r);
  const T c = select(odd, sin_r, cos_r);
  sin_x = select(q >= T(2.0), -s, s);
  cos_x = select((q == T(1.0)) | (q == T(2.0)), -c, c);
  using std::abs;
  if (any(!(abs(x) <= T(sincos_library_beyond)))) library_beyond(x, sin_x, cos_x);
}

}  // namespace sincos_detail

// sin and cos of x, lane by lane for a SIMD batch: the same bits for a double and for each lane.
template <class T>
[[gnu::always_inline]] inline void sincos(const T& x, T& sin_x, T& cos_x) {
  using sincos_detail::all;
  using std::nearbyint;
  const T n = nearbyint(x * (2.0 / std::numbers::pi));
  // With n = 0 everywhere, r = x exactly and the quadrant is 0: the polynomials alone give what
  // reduced() would, so skipping it changes no bit. It is the common case (|x| < pi/4), and it
  // leaves no lane beyond sincos_library_beyond (a NaN has n = NaN).
  if (all(n == T(0.0)))
    sincos_detail::quarter_pi_polynomials(x, sin_x, cos_x);
  else
    sincos_detail::reduced(x, n, sin_x, cos_x);
}

}  // namespace quadtune
