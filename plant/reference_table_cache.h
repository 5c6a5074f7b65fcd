#pragma once

// Building a scenario's ReferenceTable (the prefilter integrated at every RK4 stage) costs more
// than one closed-loop simulation on it, and a campaign needs the same table in every cell that
// tunes on its scenario. Tables depend only on (scenario, prefilter, dt), so one process-wide
// cache serves them all. Flights flown once (the generalisation scores, `simulate`, the report's
// figures) build none: they read a ReferenceStream (plant/reference_stream.h).

#include <memory>
#include <string_view>

#include "quadtune/plant/prefilter.h"
#include "quadtune/plant/reference_table.h"

namespace quadtune {

// The table of the named scenario (make_scenario) for this prefilter and step, built on first
// use and shared afterwards. Thread-safe. Throws what make_scenario or ReferenceTable throw.
std::shared_ptr<const ReferenceTable> shared_reference_table(std::string_view scenario,
                                                             const PrefilterSettings& filter,
                                                             double dt);

}  // namespace quadtune
