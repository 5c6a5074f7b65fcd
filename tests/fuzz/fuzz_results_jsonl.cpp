// results.jsonl, read by the campaign on resume (campaign/results_file.h) and by the report
// (reports/campaign_data.h).

#include "quadtune/campaign/results_file.h"
#include "quadtune/reports/campaign_data.h"
#include "tests/fuzz/fuzz_target.h"

QUADTUNE_FUZZ_TARGET(results_jsonl) {
  using namespace quadtune;
  const ResultsScan scan = scan_results(input);
  fuzz::require(scan.kept_bytes <= input.size(), "kept_bytes within the text");
  fuzz::require(scan.kept_bytes == input.size() || scan.partial_last_line || scan.bad_line > 0,
                "only a cut last line or a bad line ends the records early");
  std::size_t previous = 0;
  for (const auto& [key, line] : scan.records) {
    fuzz::require(line > previous, "records in line order");
    previous = line;
  }

  reports::CampaignData data;
  reports::read_manifest(data,
                         R"({"config": {"optimizers": [{"name": "pso", "options": {}}],
                             "problems": ["step"]}})",
                         "campaign.json");
  try {
    reports::read_results(data, std::string(input), "results.jsonl");
  } catch (const std::invalid_argument&) {
    return;
  }
  for (const reports::RunRecord& r : data.records) {
    bool labelled = false, listed = false;
    for (const std::string& o : data.optimizers) labelled = labelled || o == r.optimizer;
    for (const std::string& p : data.problems) listed = listed || p == r.problem;
    fuzz::require(labelled && listed, "every record's optimizer and problem are listed");
  }
}
