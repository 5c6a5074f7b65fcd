#pragma once

// xsimd, for the batched fitness (plant/batch_simulator.h).
//
// GCC 12's AVX-512 intrinsics start some results from _mm512_undefined_pd(), which it then
// reports as uninitialized wherever xsimd inlines them (GCC bug 105593, fixed in GCC 13). The
// warnings point into the intrinsics' header, so they are silenced for it only, which works as
// long as this is where it is first included.

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <xsimd/xsimd.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include <cmath>
#include <numbers>

#include "plant/attitude_trig.h"

namespace quadtune {

// sin and cos of a batch whose lanes all lie in [-pi/4, pi/4], with the minimax polynomials of
// fdlibm's __kernel_sin and __kernel_cos (FreeBSD's evaluation order, error under 1 ulp):
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunSoft, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely granted, provided
//   that this notice is preserved.
template <class B>
void sincos_quarter_pi(const B& x, B& sin_x, B& cos_x) {
  const double s1 = -1.66666666666666324348e-01, s2 = 8.33333333332248946124e-03,
               s3 = -1.98412698298579493134e-04, s4 = 2.75573137070700676789e-06,
               s5 = -2.50507602534068634195e-08, s6 = 1.58969099521155010221e-10;
  const double c1 = 4.16666666666666019037e-02, c2 = -1.38888888888741095749e-03,
               c3 = 2.48015872894767294178e-05, c4 = -2.75573143513906633035e-07,
               c5 = 2.08757232129817482790e-09, c6 = -1.13596475577881948265e-11;
  const B z = x * x;
  const B w = z * z;
  const B rs = (B(s2) + z * (B(s3) + z * s4)) + z * w * (B(s5) + z * s6);
  sin_x = x + z * x * (B(s1) + z * rs);
  const B rc = z * (B(c1) + z * (B(c2) + z * c3)) + w * w * (B(c4) + z * (B(c5) + z * c6));
  const B hz = z * 0.5;
  const B one_minus_hz = B(1.0) - hz;
  cos_x = one_minus_hz + (((B(1.0) - one_minus_hz) - hz) + z * rc);
}

// One sincos per angle for a SIMD batch. When every lane is within pi/4, as the attitude mostly
// is, the polynomials above. Otherwise, within 3 pi/4, x = r + n pi/2 with n in {-1, 0, 1} and
// |r| <= pi/4 (fdlibm's two-part pi/2, exact for these n), and the polynomials at r. Beyond that,
// xsimd::sincos, with its full range reduction.
template <class T, class A>
struct SinCos<xsimd::batch<T, A>> {
  using Batch = xsimd::batch<T, A>;
  static void of(const Batch& angle, Batch& sin_angle, Batch& cos_angle) {
    if (xsimd::all(xsimd::abs(angle) <= Batch(std::numbers::pi / 4)))
      sincos_quarter_pi(angle, sin_angle, cos_angle);
    else
      reduced(angle, sin_angle, cos_angle);
  }

 private:
  // Out of line, so that the common case above inlines.
  [[gnu::noinline]] static void reduced(const Batch& angle, Batch& sin_angle, Batch& cos_angle) {
    if (!xsimd::all(xsimd::abs(angle) <= Batch(0.75 * std::numbers::pi))) {
      const auto sc = xsimd::sincos(angle);
      sin_angle = sc.first;
      cos_angle = sc.second;
      return;
    }
    const double pio2_head = 1.57079632673412561417e+00;  // the first 33 bits of pi/2
    const double pio2_tail = 6.07710050650619224932e-11;  // pi/2 - pio2_head
    const Batch n = xsimd::nearbyint(angle * Batch(2.0 / std::numbers::pi));
    const auto in_quarter = n == Batch(0.0);
    const Batch r = xsimd::select(in_quarter, angle, (angle - n * pio2_head) - n * pio2_tail);
    Batch sin_r, cos_r;
    sincos_quarter_pi(r, sin_r, cos_r);
    // sin(r + n pi/2) = n cos r and cos(r + n pi/2) = -n sin r for n = +-1.
    sin_angle = xsimd::select(in_quarter, sin_r, n * cos_r);
    cos_angle = xsimd::select(in_quarter, cos_r, -(n * sin_r));
  }
};

}  // namespace quadtune
