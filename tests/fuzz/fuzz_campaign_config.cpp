// The campaign config parser (campaign/campaign_config.h): accepted configs resolve to a
// config that parses back to itself, within the limits on cells.

#include "quadtune/campaign/campaign_config.h"
#include "quadtune/optimizers/test_functions.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

// The test functions stand for every problem: the quadrotor ones need the plant, which the fuzz
// build leaves out (the parser treats both alike).
void check_test_function(const std::string& name) {
  quadtune::make_test_function(name);
}

}  // namespace

QUADTUNE_FUZZ_TARGET(campaign_config) {
  using namespace quadtune;
  static const OptimizerRegistry registry = builtin_optimizers();
  CampaignConfig config;
  try {
    config = parse_campaign_config(std::string(input), registry, check_test_function);
  } catch (const std::invalid_argument&) {
    return;
  }
  const nlohmann::ordered_json resolved = to_json(config);
  const CampaignConfig again =
      parse_campaign_config(resolved.dump(), registry, check_test_function);
  fuzz::require(to_json(again) == resolved, "the resolved config parses back to itself");
  const std::vector<CampaignCell> cells = campaign_cells(config);
  fuzz::require(cells.size() <= kMaxCells, "at most kMaxCells cells");
  fuzz::require(config.budget >= 1 && config.budget <= kMaxBudget, "a budget in [1, kMaxBudget]");
  for (const CampaignCell& cell : cells)
    fuzz::require(cell.budget >= 1 && cell.budget <= kMaxBudget &&
                      cell.budget == problem_budget(config, cell.problem),
                  "every cell's budget is its problem's, in [1, kMaxBudget]");
}
