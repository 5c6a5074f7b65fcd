#pragma once

// Extension API: an out-of-tree optimizer includes this as <quadtune/optimizers/random.h>
// (docs/optimizers.md).
//
// The generator each run owns (docs/design.md section 4: no global RNG). The distributions are
// written here rather than taken from <random>, whose distributions differ between standard
// libraries, so that a seed gives the same run everywhere.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace quadtune {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed), seed_(seed) {}

  std::uint64_t seed() const { return seed_; }

  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in [low, high).
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // Uniform integer in [0, n), n > 0, without modulo bias.
  std::size_t index(std::size_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t r;
    do r = engine_();
    while (r >= limit);
    return static_cast<std::size_t>(r % n);
  }
  // Standard normal, by the Box-Muller transform (one draw per call; no cached state, so a run's
  // stream does not depend on whether a previous call used the spare).
  double normal() {
    const double u1 = 1.0 - uniform();  // in (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  // A raw 64-bit draw, for seeding child generators.
  std::uint64_t next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
  std::uint64_t seed_;
};

}  // namespace quadtune
