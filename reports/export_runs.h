#pragma once

// What every export format needs of a campaign: each problem's function id, family and f_opt,
// each record's dimension and the points to write (reports/export.h).

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "quadtune/reports/campaign_data.h"
#include "quadtune/reports/reference_optima.h"

namespace quadtune::reports {

struct ExportFunction {
  int id = 0;          // from the reference file, or 1000 + the problem's place in the campaign
  int coco_id = 0;     // the COCO funcId, 1-92 (coco_ids, reports/reference_optima.h)
  std::string name;    // the family: "sphere" for "sphere:5", else the problem
  std::string slug;    // the name as a file name: letters, digits, '-' and '_'
  double f_opt = 0.0;  // f_ref, or the campaign's best J where the file lists none
  bool has_reference = false;
  bool analytic = false;
};

struct ExportCatalogue {
  std::map<std::string, ExportFunction> functions;  // by problem name
  std::vector<std::string> below_reference;         // a line per run below a (non-analytic) f_ref
  std::vector<std::string> without_reference;       // a line per problem the file does not list
};

ExportCatalogue export_catalogue(const CampaignData& data, const ReferenceOptima& optima);

// A name usable as a file or folder name: letters, digits, '-' and '_', others as '-', runs of
// '-' merged and trimmed ("pso (2)" -> "pso-2", "loop:yaw" -> "loop-yaw").
std::string file_slug(const std::string& name);

// The records of each optimizer, in the campaign's optimizer order, with a distinct folder name.
struct OptimizerRuns {
  std::string label, folder;
  std::vector<const RunRecord*> records;
};
std::vector<OptimizerRuns> runs_by_optimizer(const CampaignData& data);

// An optimizer's exportable records (those with a finite J) of one function, by dimension.
struct FunctionRuns {
  const ExportFunction* function = nullptr;
  std::map<std::size_t, std::vector<const RunRecord*>> by_dimension;
};
// Keyed by the IOHprofiler id, or with `coco` by the COCO funcId.
std::map<int, FunctionRuns> runs_by_function(const OptimizerRuns& optimizer,
                                             const ExportCatalogue& catalogue, bool coco = false);

// A record's dimension: the length of its best point.
std::size_t dimension_of(const RunRecord& record);

// The lines an improvement-triggered log writes for a run: (evaluations, best_f) at every
// improvement of the record's history, then its last evaluation with its best J if that one is
// not already there.
std::vector<std::pair<double, double>> logged_points(const RunRecord& record);

// A record's evaluation count as an integer.
unsigned long long count(double evaluations);

// The evaluations of COCO's .tdat lines: floor(10^(i/20)) and {1,2,5} n 10^k up to the run's
// evaluations, and the last one.
std::set<unsigned long long> tdat_evaluations(std::size_t dimension, double evaluations);

// A value inside the .info's single quotes.
std::string quoted(std::string text);

// Writes `text` to `path`, creating its folder; throws std::runtime_error if it cannot.
void write_export_file(const std::filesystem::path& path, const std::string& text);

// The writers, each into `dir`; they return the number of files written.
std::size_t write_ioh(const CampaignData& data, const ExportCatalogue& catalogue,
                      const std::filesystem::path& dir);
std::size_t write_coco(const CampaignData& data, const ExportCatalogue& catalogue,
                       const std::filesystem::path& dir);
std::size_t write_csv(const CampaignData& data, const std::filesystem::path& dir);
// The multi-objective records in bbob-biobj's format (reports/biobj_export.cpp); throws
// std::invalid_argument when the campaign has none.
std::size_t write_biobj(const CampaignData& data, const std::filesystem::path& dir);

}  // namespace quadtune::reports
