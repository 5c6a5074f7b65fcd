// campaign.json as the report reads it (reports/campaign_data.h), with a record to label by it.

#include "quadtune/reports/campaign_data.h"
#include "tests/fuzz/fuzz_target.h"

QUADTUNE_FUZZ_TARGET(campaign_json) {
  using namespace quadtune;
  reports::CampaignData data;
  try {
    reports::read_manifest(data, std::string(input), "campaign.json");
  } catch (const std::invalid_argument&) {
    return;
  }
  fuzz::require(data.config.is_object(), "the config is an object");
  reports::read_results(data,
                        R"({"optimizer": "pso", "options": {}, "problem": "step", "seed": 1, )"
                        R"("budget": 10, "evaluations": 10, "wall_s": 0.1, "best_f": 0.5, )"
                        R"("history": [[1, 0.5]]})"
                        "\n",
                        "results.jsonl");
  fuzz::require(
      data.records.size() == 1 && data.optimizers.size() == 1 && data.problems.size() == 1,
      "one record, labelled and listed");
}
