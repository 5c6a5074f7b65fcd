// The gains of `simulate --gains` (controllers/gains.h): 12 or 18 finite numbers, or "paper".

#include <cmath>

#include "quadtune/controllers/gains.h"
#include "tests/fuzz/fuzz_target.h"

QUADTUNE_FUZZ_TARGET(gains) {
  using namespace quadtune;
  for (const GainLayout layout : {GainLayout::kShared12, GainLayout::kIndependent18}) {
    std::vector<double> k;
    try {
      k = parse_gains(input, layout);
    } catch (const std::invalid_argument&) {
      continue;
    }
    fuzz::require(k.size() == static_cast<std::size_t>(gain_count(layout)), "the layout's count");
    for (double v : k) fuzz::require(std::isfinite(v), "finite gains");
  }
}
