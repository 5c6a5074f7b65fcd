#pragma once

// Variants and variant sets (docs/model.md section 10): a variant is one set of realism settings
// (section 9) plus a disturbance_seed, drawn from the distribution `flight`; a variant set is N of
// them drawn deterministically from a set seed. The training set is what `robust:step` averages
// over; the test set is what the held-out check flies, and no optimizer ever sees it.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "quadtune/problems/model_settings.h"

namespace quadtune {

// One draw of docs/model.md section 10's distribution `flight`.
struct Variant {
  std::size_t index = 0;  // 0-based within its set
  // Every setting the variant changes, disturbance_seed included, as `--set name=value` text.
  // Doubles are printed so that they parse back to the same double (shortest round-trip);
  // `quadtune simulate --set` with exactly these reproduces the flight.
  std::vector<std::pair<std::string, std::string>> assignments;
};

struct VariantSet {
  std::string distribution;  // "flight"
  std::uint64_t set_seed = 0;
  std::vector<Variant> variants;
};

// N variants of `flight` drawn deterministically from set_seed (the same on every machine: the
// project's own generator, optimizers/random.h, never a <random> distribution).
VariantSet draw_flight_variants(std::size_t count, std::uint64_t set_seed);

inline constexpr std::size_t kTrainingVariants = 16;
inline constexpr std::uint64_t kTrainingSetSeed = 1;
inline constexpr std::size_t kTestVariants = 32;
inline constexpr std::uint64_t kTestSetSeed = 2;

const VariantSet& training_set();  // N = 16, set seed 1 (robust:step)
const VariantSet& test_set();      // N = 32, set seed 2 (held_out)

// `base` with the variant's assignments applied (set_setting each, then validate()). Throws
// std::invalid_argument if the result is not usable together with `base`.
ModelSettings apply_variant(ModelSettings base, const Variant& variant);

}  // namespace quadtune
