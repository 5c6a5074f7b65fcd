// The COCO export (reports/export.h): the bbob logger's files in data format bbob-new2
// (numbbo/coco-experiment src/logger_bbob.c), as cocopp reads them (pproc.DataSet):
//   <optimizer>/bbobexp_f<id>.info                      a 3-line block per dimension
//   <optimizer>/data_f<id>/bbobexp_f<id>_DIM<n>.dat     target-triggered: here every improvement
//   <optimizer>/data_f<id>/bbobexp_f<id>_DIM<n>.tdat    at the evaluations floor(10^(i/20)) and
//                                                       {1,2,5} n 10^k, and the last one
//   README.md                                           the funcId of every problem
// The funcIds lie in 1-92, which cocopp files as noiseless (it reads 101-130 as the noisy suite
// and drops any other id): coco_ids (reports/reference_optima.h). Every run is instance 1 repeated
// (cocopp accepts repeated instances without a warning), and the third column is the best-so-far f
// - f_opt with f_opt the problem's f_ref. The records keep the best-so-far only, so the "measured
// fitness" column holds it too: at an improvement the two are equal, elsewhere the evaluation's own
// value is not recorded.

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "quadtune/reports/export_runs.h"
#include "quadtune/reports/runtime_profiles.h"

namespace quadtune::reports {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSuite = "quadtune";

std::string header(const ExportFunction& f) {
  char fopt[64];
  std::snprintf(fopt, sizeof(fopt), "%13.12e", f.f_opt);
  // Fopt where f_ref is the proven minimum, Fref where it is the best known.
  return std::string("% f evaluations | g evaluations | best noise-free fitness - ") +
         (f.analytic ? "Fopt" : "Fref") + " (" + fopt +
         ") + sum g_i+ | measured fitness | best measured fitness or single-digit g-values\n";
}

// "%lu %lu %+10.9e %+10.9e %+10.9e": evaluations, constraint evaluations, best - f_opt, the
// measured f and the best f.
std::string data_line(double evaluations, double best, double f_opt) {
  char text[160];
  std::snprintf(text, sizeof(text), "%llu 0 %+10.9e %+10.9e %+10.9e\n", count(evaluations),
                best - f_opt, best, best);
  return text;
}

std::string dat_run(const RunRecord& r, const ExportFunction& f) {
  std::string text = header(f);
  const std::vector<std::pair<double, double>> points = logged_points(r);
  // cocopp needs the first line at evaluation 1; where it had no finite J, it is +inf.
  if (points.front().first > 1.0)
    text += data_line(1.0, std::numeric_limits<double>::infinity(), f.f_opt);
  for (const auto& [evaluations, best] : points) text += data_line(evaluations, best, f.f_opt);
  return text;
}

std::string tdat_run(const RunRecord& r, const ExportFunction& f) {
  std::string text = header(f);
  RunHistory run;
  run.improvements = r.history;
  for (unsigned long long e : tdat_evaluations(dimension_of(r), r.evaluations)) {
    const std::optional<double> best = best_so_far(run, static_cast<double>(e));
    text += data_line(static_cast<double>(e),
                      best ? *best : std::numeric_limits<double>::infinity(), f.f_opt);
  }
  return text;
}

// The funcId of each problem, and how it was given, for a person loading the export in cocopp.
std::string readme(const CampaignData& data, const ExportCatalogue& catalogue) {
  std::string text =
      "# COCO export of a quadtune campaign\n\n"
      "One folder per optimizer in cocopp's bbob-new2 format (suite 'quadtune'). cocopp 2.7 files "
      "a run by its funcId: 1-92 as noiseless, 101-130 as the noisy suite, any other id is "
      "dropped, so every problem has an id in 1-92. A catalogued quadrotor problem's id is its "
      "function_id in configs/reference_optima.json (1-40), a test-function family's its "
      "coco_function_id (41-50; every dimension of a family shares it, DIM tells them apart), "
      "and any other problem's FNV-1a (64-bit) hash of its name into 51-92 (see the file's "
      "\"coco\" object). The ids are stable across exports. f_opt is the problem's f_ref where "
      "the file lists one, else the campaign's best J.\n\n"
      "| funcId | problem | f_opt | f_opt from | id from |\n| ---: | --- | ---: | --- | --- |\n";
  for (const std::string& problem : data.problems) {
    const ExportFunction& f = catalogue.functions.at(problem);
    char fopt[64];
    std::snprintf(fopt, sizeof(fopt), "%.10g", f.f_opt);
    text +=
        "| " + std::to_string(f.coco_id) + " | " + problem + " | " + fopt + " | " +
        (f.analytic        ? "analytic minimum"
         : f.has_reference ? "reference optimum"
                           : "campaign's best J") +
        " | " +
        (f.has_reference ? (f.analytic ? "coco_function_id" : "function_id") : "hash of the name") +
        " |\n";
  }
  return text;
}

}  // namespace

std::size_t write_coco(const CampaignData& data, const ExportCatalogue& catalogue,
                       const fs::path& dir) {
  std::size_t files = 0;
  for (const OptimizerRuns& o : runs_by_optimizer(data)) {
    const std::string options = o.records.empty() ? "{}" : o.records.front()->options.dump();
    for (const auto& [id, runs] : runs_by_function(o, catalogue, true)) {
      const ExportFunction& f = *runs.function;
      const auto& by_dimension = runs.by_dimension;
      std::string fid = std::to_string(id);
      fid.insert(0, 1, 'f');
      std::string info;
      for (const auto& [dimension, records] : by_dimension) {
        const std::string stem =
            "data_" + fid + "/bbobexp_" + fid + "_DIM" + std::to_string(dimension);
        info += std::string(info.empty() ? "" : "\n") + "suite = " + quoted(kSuite) +
                ", funcId = " + std::to_string(id) + ", DIM = " + std::to_string(dimension) +
                ", Precision = 1.000e-08, algId = " + quoted(o.label) +
                ", coco_version = '2.7', logger = 'bbob', data_format = 'bbob-new2', "
                "settings = ''\n% " +
                f.name + ": quadtune " + o.label + " " + options + "\n" + stem + ".dat";
        std::string dat, tdat;
        for (const RunRecord* r : records) {
          char end[64];
          std::snprintf(end, sizeof(end), "|%.1e", *r->best_f - f.f_opt);
          info += ", 1:" + std::to_string(count(r->evaluations)) + end;
          dat += dat_run(*r, f);
          tdat += tdat_run(*r, f);
        }
        info += "\n";
        write_export_file(dir / o.folder / (stem + ".dat"), dat);
        write_export_file(dir / o.folder / (stem + ".tdat"), tdat);
        files += 2;
      }
      write_export_file(dir / o.folder / ("bbobexp_" + fid + ".info"), info);
      ++files;
    }
  }
  write_export_file(dir / "README.md", readme(data, catalogue));
  return files + 1;
}

}  // namespace quadtune::reports
