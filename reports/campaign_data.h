#pragma once

// A campaign directory as the report reads it: DIR/campaign.json (the resolved config and its
// provenance) and DIR/results.jsonl (one result record per line, docs/cli.md). Fields the
// report does not know are ignored.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/reports/held_out_data.h"
#include "quadtune/reports/mo_data.h"

namespace quadtune::reports {

// docs/model.md section 7: a diverged run scores this penalty plus (T - t_f) / T, so any J at or
// above it marks a diverged point.
inline constexpr double kDivergencePenalty = 1e3;

// A record's cost (campaign/result_record.h): the optimizer's own CPU time outside evaluations and
// the points it sent down each evaluation path. Absent in records of older campaigns.
struct RecordCost {
  double optimizer_cpu_s = 0.0;
  double objective = 0.0, batch_points = 0.0, batch_calls = 0.0, residuals = 0.0,
         residual_jacobian = 0.0, gradient = 0.0;
  // Of objective and batch_points, those answered from the run's memory, not flown (the record's
  // cost.calls.repeated; 0 in records written before it).
  double repeated_objective = 0.0, repeated_batch_points = 0.0;
};

struct RunRecord {
  std::string optimizer;  // the report's label for the optimizer (see CampaignData::optimizers)
  nlohmann::json options = nlohmann::json::object();  // the resolved options, as recorded
  std::string problem;
  unsigned long long seed = 0;
  std::optional<unsigned long long> repetition;  // the cell's repetition, where recorded
  double budget = 0.0;
  double evaluations = 0.0;
  std::optional<double> best_f;  // nullopt where the record holds null
  std::vector<double> best_x;    // the problem's point (its dimension is the problem's)
  std::vector<double> best_gains;
  std::vector<std::pair<double, double>> history;  // (evaluations, best_f), finite entries only
  double wall_s = 0.0;
  std::string termination;
  std::map<std::string, double> generalisation;
  std::optional<HeldOut>
      held_out;  // the test set (reports/held_out_data.h); absent in older records
  std::optional<RecordCost> cost;  // absent in older records
  // A multi-objective run's front, hypervolume and points (reports/mo_data.h); absent otherwise.
  std::optional<MultiObjectiveRecord> multi_objective;

  // The run's best point is diverged: no finite J, or J at the divergence penalty.
  bool diverged() const;
  // best_f, or +infinity where there is none.
  double final_j() const;
};

struct Provenance {
  std::string version, compiler, host, started;
};

struct CampaignData {
  std::filesystem::path directory;
  nlohmann::ordered_json config;  // campaign.json's "config"
  std::string name;               // the config's optional "name", else empty
  Provenance provenance;
  std::vector<std::string> optimizers;  // labels in the config's order
  std::vector<std::string> problems;    // in the config's order, those with records
  std::vector<RunRecord> records;
  std::vector<std::string> warnings;  // one line each, e.g. a corrupt line skipped

  std::vector<const RunRecord*> runs(const std::string& optimizer,
                                     const std::string& problem) const;
};

// Reads DIR. Throws std::invalid_argument with one line for a missing or malformed campaign.json,
// a missing results.jsonl or one without a single usable record. A line that is not a record is
// skipped with a warning naming its line number. A record of a cell (optimizer, options, problem,
// seed) that an earlier line holds already, which only a writer that ignored the campaign lock
// can leave, is not counted, with one warning naming the lines.
CampaignData load_campaign(const std::filesystem::path& directory);

// The two halves of load_campaign, on the files' text (`where` names the file in messages); also
// the entry points of the fuzz targets (tests/fuzz/). read_manifest fills config, provenance and
// optimizers; read_results then the records, problems and warnings.
void read_manifest(CampaignData& data, const std::string& text, const std::string& where);
void read_results(CampaignData& data, const std::string& text, const std::string& where);

}  // namespace quadtune::reports
