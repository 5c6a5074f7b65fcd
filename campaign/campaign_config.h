#pragma once

// A campaign: the optimizer x problem x seed grid of docs/cli.md, from a JSON config.
//
//   {"optimizers": [{"name": "pso", "options": {"population": 40}}, {"name": "ga"}],
//    "problems": ["step"], "seeds": 10, "budget": 1000, "seed": 1}
//
// `seeds` is a count or a list. A count N gives N repetitions whose run seeds are derived from the
// campaign seed and the cell (optimizer, options, problem, repetition), so no two cells share a
// stream; a list gives the run seeds themselves, so any cell can be rerun with `quadtune tune
// --seed S`.
//
// An optional `name` (a string) titles the campaign's report; it does not change any cell.
//
// A problem may also be an object, {"name": "robust:step", "budget": 300, "seeds": 5}, whose
// `budget` and `seeds` (each optional, `seeds` a count or a list as above) replace the campaign's
// for that problem's cells.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/optimizers/registry.h"

namespace quadtune {

struct CampaignOptimizer {
  std::string name;
  std::vector<OptionAssignment> options;    // as given
  nlohmann::ordered_json resolved_options;  // every option's value, defaults included
  bool single_objective = true;             // the problems it solves (Optimizer)
  bool multi_objective = false;
};

// What a problem's entry sets for its own cells instead of the campaign's values.
struct ProblemOverrides {
  std::optional<std::size_t> budget;
  std::optional<std::size_t> seed_count;  // a count of repetitions, or
  std::vector<std::uint64_t> seed_list;   // explicit run seeds
};

struct CampaignConfig {
  std::string name;  // optional: the report's title; empty when not given
  std::vector<CampaignOptimizer> optimizers;
  std::vector<std::string> problems;
  std::size_t seed_count = 10;           // used when seed_list is empty
  std::vector<std::uint64_t> seed_list;  // explicit run seeds
  std::size_t budget = 1000;
  std::uint64_t seed = 1;  // the campaign seed
  // Keyed by problem name; only the problems given as objects with a budget or seeds.
  std::map<std::string, ProblemOverrides> problem_overrides;
};

// The budget and the number of repetitions of a problem's cells: its own, or the campaign's.
std::size_t problem_budget(const CampaignConfig& config, const std::string& problem);
std::size_t problem_repetitions(const CampaignConfig& config, const std::string& problem);

// One run of the grid.
struct CampaignCell {
  std::size_t optimizer = 0;  // index into CampaignConfig::optimizers
  std::string problem;
  std::size_t repetition = 0;
  std::uint64_t seed = 0;  // the run's seed
  std::size_t budget = 0;  // the run's budget (problem_budget)
};

// Parses and fully validates a config. Throws std::invalid_argument naming the offending key and
// value (malformed JSON, unknown keys, wrong types, a budget below 1 or above 10^12, an empty list,
// unknown optimizers, options or problems, duplicate cells, more than 10^6 cells, an optimizer
// that does not solve a problem's kind: single- or multi-objective), a problem's own budget and
// seeds included. Each problem is checked by making it once (problems/problem_registry.h;
// defined in campaign_config_problems.cpp, apart from the parser, which needs no plant).
CampaignConfig parse_campaign_config(const std::string& text, const OptimizerRegistry& registry);

// The same with the problem check given: it throws std::invalid_argument for a name that is not
// usable. Without the plant behind make_problem, the parser links alone (the fuzz target,
// tests/fuzz/fuzz_campaign_config.cpp).
using ProblemCheck = std::function<void(const std::string& name)>;
CampaignConfig parse_campaign_config(const std::string& text, const OptimizerRegistry& registry,
                                     const ProblemCheck& check_problem);

// The largest budget and number of cells a config may ask for.
inline constexpr std::uint64_t kMaxBudget = 1'000'000'000'000;
inline constexpr std::size_t kMaxCells = 1'000'000;

// The built-in default campaign (fpa, fpa-yang, ga, pso, bat, random, nlopt:LN_BOBYQA,
// nlopt:LN_SBPLX, nlopt:GN_CRS2_LM, ceres, cmaes, lshade, pagmo:de and pagmo:sade on `step`, 10
// seeds, budget 1000, and on the default robust problem with its own seeds and budget below),
// less the optimizers this build lacks.
inline constexpr const char* kDefaultRobustProblem = "robust:step+climb";
inline constexpr std::size_t kDefaultRobustBudget = 200;
inline constexpr std::size_t kDefaultRobustSeeds = 10;
CampaignConfig default_campaign_config(const OptimizerRegistry& registry);

// The resolved config, as written to campaign.json and compared on resume. A problem without
// overrides is written as its name alone, as before there were any.
nlohmann::ordered_json to_json(const CampaignConfig& config);

// Every cell, optimizers outermost, then problems, then repetitions.
std::vector<CampaignCell> campaign_cells(const CampaignConfig& config);

// The identity of a cell: optimizer, options, problem and seed, as record_cell_key
// (campaign/results_file.h) reads it from the cell's record.
std::string cell_key(const CampaignConfig& config, const CampaignCell& cell);

}  // namespace quadtune
