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

#include "quadtune/plant/attitude_trig.h"

namespace quadtune {

// One sincos per angle for a SIMD batch: plant/sincos.h's, which the scalar path runs too, so
// that each lane's bits are those of the same angle alone.
template <class T, class A>
struct SinCos<xsimd::batch<T, A>> {
  using Batch = xsimd::batch<T, A>;
  static void of(const Batch& angle, Batch& sin_angle, Batch& cos_angle) {
    quadtune::sincos(angle, sin_angle, cos_angle);
  }
};

}  // namespace quadtune
