// parse_campaign_config with the problems' own check (campaign/campaign_config.h): each problem
// is made once. Apart from campaign_config.cpp, which needs no plant, so that the fuzz targets'
// parsers link without one (tests/fuzz/CMakeLists.txt).

#include <string>

#include "quadtune/campaign/campaign_config.h"
#include "quadtune/problems/multi_objective_names.h"
#include "quadtune/problems/multi_objective_problems.h"
#include "quadtune/problems/problem_registry.h"

namespace quadtune {

CampaignConfig parse_campaign_config(const std::string& text, const OptimizerRegistry& registry) {
  return parse_campaign_config(text, registry, [](const std::string& name) {
    if (is_multi_objective_problem_name(name))
      make_multi_objective_problem(name);
    else
      make_problem(name);
  });
}

}  // namespace quadtune
