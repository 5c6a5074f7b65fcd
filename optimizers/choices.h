#pragma once

// The choice options that several optimizers share (optimizers/options.h, ChoiceOption), so that
// each name means one thing everywhere.

#include <span>

#include "quadtune/optimizers/options.h"

namespace quadtune {

// Where a local method starts (`ceres`, nlopt:*): centre is Context::start(), the problem's start
// or else the box centre, the same point for every seed; random is a uniform point in the box
// from the run's generator, another one for each seed.
enum class Start { kCentre, kRandom };
inline constexpr OptionName<Start> kStartNames[] = {{Start::kCentre, "centre"},
                                                    {Start::kRandom, "random"}};
constexpr std::span<const OptionName<Start>> option_names(Start) {
  return kStartNames;
}

// What a run does when its algorithm stops by itself before the budget is spent (`ceres`,
// nlopt:*, pagmo:*): none ends the run there, as converged; random starts again from a uniform
// random point (or a fresh random population), counting a restart, until the budget. `cmaes` has
// restarts of its own kind, which grow the population (CmaesRestarts, optimizers/cmaes_options.h).
// true and false, what this option was before it was a choice, still mean random and none.
enum class Restarts { kNone, kRandom };
inline constexpr OptionName<Restarts> kRestartsNames[] = {{Restarts::kNone, "none"},
                                                          {Restarts::kRandom, "random"},
                                                          {Restarts::kNone, "false", false},
                                                          {Restarts::kRandom, "true", false}};
constexpr std::span<const OptionName<Restarts>> option_names(Restarts) {
  return kRestartsNames;
}

}  // namespace quadtune
