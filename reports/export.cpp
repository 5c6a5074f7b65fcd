#include "quadtune/reports/export.h"

#include <stdexcept>

#include "quadtune/reports/campaign_data.h"
#include "quadtune/reports/export_runs.h"
#include "quadtune/reports/staging_dir.h"

namespace quadtune::reports {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFormats[] = {"ioh", "coco", "csv", "bbob-biobj"};

void check_format(const std::string& format) {
  for (const char* f : kFormats)
    if (format == f) return;
  throw std::invalid_argument("unknown export format '" + format +
                              "' (valid: " + export_format_names() + ")");
}

// OUTDIR may be missing or an empty folder, nothing else.
void check_out_dir(const fs::path& dir) {
  if (!fs::exists(dir)) return;
  if (!fs::is_directory(dir))
    throw std::invalid_argument("--out " + dir.string() + " exists and is not a directory");
  if (fs::directory_iterator(dir) != fs::directory_iterator())
    throw std::invalid_argument("--out " + dir.string() +
                                " is not empty; choose a new or empty directory");
}

}  // namespace

std::string export_format_names() {
  std::string out;
  for (const char* f : kFormats) out += (out.empty() ? "" : ", ") + std::string(f);
  return out;
}

ExportOutcome export_campaign(const ExportOptions& options, const ReferenceOptima& optima) {
  check_format(options.format);
  if (options.campaign_dir.empty())
    throw std::invalid_argument("the campaign directory DIR is missing");
  if (options.out_dir.empty()) throw std::invalid_argument("--out OUTDIR is required");
  const fs::path target = normal_target(options.out_dir);
  check_out_dir(target);
  const CampaignData data = load_campaign(options.campaign_dir);
  const ExportCatalogue catalogue = export_catalogue(data, optima);

  ExportOutcome outcome;
  outcome.out_dir = target;
  outcome.warnings = data.warnings;
  outcome.warnings.insert(outcome.warnings.end(), catalogue.below_reference.begin(),
                          catalogue.below_reference.end());
  if (options.format == "coco")
    outcome.warnings.insert(outcome.warnings.end(), catalogue.without_reference.begin(),
                            catalogue.without_reference.end());
  for (const RunRecord& r : data.records) {
    if (options.format == "bbob-biobj")
      outcome.runs += r.multi_objective ? 1 : 0;
    else if (r.best_f && !r.history.empty())
      ++outcome.runs;
    else if (options.format != "csv")
      outcome.warnings.push_back(r.optimizer + " with seed " + std::to_string(r.seed) + " on " +
                                 r.problem + " has no finite J; left out");
  }

  fs::create_directories(target.parent_path());
  StagingDir staging(staging_path(target));
  if (options.format == "ioh")
    outcome.files = write_ioh(data, catalogue, staging.path());
  else if (options.format == "coco")
    outcome.files = write_coco(data, catalogue, staging.path());
  else if (options.format == "bbob-biobj")
    outcome.files = write_biobj(data, staging.path());
  else
    outcome.files = write_csv(data, staging.path());
  staging.commit(target);
  return outcome;
}

}  // namespace quadtune::reports
