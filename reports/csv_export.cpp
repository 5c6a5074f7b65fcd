// The CSV export (reports/export.h): runs.csv, one row per (run, improvement), with the columns
//   optimizer,options,problem,dimension,seed,evaluations,seconds,best_f
// (RFC 4180 quoting; options is the resolved options as JSON). The history records no time, so
// `seconds` is the improvement's evaluations times the run's mean wall time per evaluation
// (wall_s / evaluations), the same estimate as the report's ECDF on seconds.

#include <cstdio>
#include <cstdlib>

#include "quadtune/reports/export_runs.h"

namespace quadtune::reports {
namespace {

std::string field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The shortest form that reads back as the same double.
std::string number(double value) {
  char text[64];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(text, sizeof(text), "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

}  // namespace

std::size_t write_csv(const CampaignData& data, const std::filesystem::path& dir) {
  std::string text = "optimizer,options,problem,dimension,seed,evaluations,seconds,best_f\n";
  for (const RunRecord& r : data.records) {
    const double per_evaluation = r.evaluations > 0 ? r.wall_s / r.evaluations : 0.0;
    const std::string run = field(r.optimizer) + "," + field(r.options.dump()) + "," +
                            field(r.problem) + "," + std::to_string(dimension_of(r)) + "," +
                            std::to_string(r.seed) + ",";
    for (const auto& [evaluations, best] : r.history)
      text += run + number(evaluations) + "," + number(evaluations * per_evaluation) + "," +
              number(best) + "\n";
  }
  write_export_file(dir / "runs.csv", text);
  return 1;
}

}  // namespace quadtune::reports
