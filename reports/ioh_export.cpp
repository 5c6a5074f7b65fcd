// The IOHprofiler export (reports/export.h): the Analyzer logger's format of IOHexperimenter
// v0.3 (include/ioh/logger/analyzer.hpp), as the fixture in tests/fixtures/ioh-analyzer shows
// it, for IOHanalyzer's reader (R/readFiles.R, read_IOH_v1plus):
//   <optimizer>/IOHprofiler_f<id>_<name>.json                  one per problem (function)
//   <optimizer>/data_f<id>_<name>/IOHprofiler_f<id>_DIM<n>.dat   one per (problem, dimension)
// One folder per optimizer, since the JSON holds one algorithm and its file name does not name
// it; IOHanalyzer reads every JSON below the folder (or zip) it is given, so the optimizers load
// side by side. The JSON is laid out as the logger's fmt code writes it (tabs, ", " endings).

#include <cmath>
#include <cstdio>
#include <map>

#include "quadtune/reports/export_runs.h"

namespace quadtune::reports {
namespace {

namespace fs = std::filesystem;

// The logger's version: IOHanalyzer takes the v0.3 reader only for a version >= 0.3.3.
constexpr const char* kIohVersion = "0.3.23";
constexpr const char* kSuite = "quadtune";

std::string json(const nlohmann::json& value) {
  return value.dump();
}

// A list as the logger writes it: "[a, b, c]".
std::string json_list(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    out += json(values[i]);
  }
  out += ']';
  return out;
}

unsigned long long count(double evaluations) {
  return static_cast<unsigned long long>(std::llround(evaluations));
}

// raw_y as the logger writes it: {:.10f}.
std::string dat_line(double evaluations, double y) {
  char text[96];
  std::snprintf(text, sizeof(text), "%llu %.10f\n", count(evaluations), y);
  return text;
}

std::string run_json(const RunRecord& r, std::size_t instance) {
  const double best_evaluations = r.history.empty() ? r.evaluations : r.history.back().first;
  return "{\"instance\": " + std::to_string(instance) +
         ", \"evals\": " + std::to_string(count(r.evaluations)) +
         ", \"best\": {\"evals\": " + std::to_string(count(best_evaluations)) +
         ", \"y\": " + json(*r.best_f) + ", \"x\": " + json_list(r.best_x) +
         "}, \"seed\": " + std::to_string(r.seed) + "}";
}

}  // namespace

std::size_t write_ioh(const CampaignData& data, const ExportCatalogue& catalogue,
                      const fs::path& dir) {
  std::size_t files = 0;
  for (const OptimizerRuns& o : runs_by_optimizer(data)) {
    const std::string info = o.records.empty() ? "{}" : json(o.records.front()->options);
    for (const auto& [id, runs] : runs_by_function(o, catalogue)) {
      const ExportFunction& f = *runs.function;
      const auto& by_dimension = runs.by_dimension;
      // (GCC 12 warns falsely on a one-letter literal + std::string.)
      std::string stem = std::to_string(id);
      stem.insert(0, 1, 'f');
      stem += "_" + f.slug;
      std::string text =
          "{\n\t\"version\": " + json(kIohVersion) + ", \n\t\"suite\": " + json(kSuite) +
          ", \n\t\"function_id\": " + std::to_string(id) +
          ", \n\t\"function_name\": " + json(f.name) +
          ", \n\t\"maximization\": false, \n\t\"algorithm\": {\"name\": " + json(o.label) +
          ", \"info\": " + json(info) +
          "},\n\t\"run_attributes\": [\"seed\"],\n\t\"attributes\": "
          "[\"evaluations\", \"raw_y\"],\n\t\"scenarios\": [\n";
      bool first_scenario = true;
      for (const auto& [dimension, records] : by_dimension) {
        const std::string path = "data_" + stem + "/IOHprofiler_f" + std::to_string(id) + "_DIM" +
                                 std::to_string(dimension) + ".dat";
        text += std::string(first_scenario ? "" : ",\n") +
                "\t\t{\"dimension\": " + std::to_string(dimension) +
                ",\n\t\t\"path\": " + json(path) + ",\n\t\t\"runs\": [\n";
        first_scenario = false;
        std::string dat;
        for (std::size_t i = 0; i < records.size(); ++i) {
          const RunRecord& r = *records[i];
          // Instances number the repetitions from 1, as the logger's runs do.
          const std::size_t instance = r.repetition ? *r.repetition + 1 : i + 1;
          text += "\t\t\t" + run_json(r, instance) + (i + 1 < records.size() ? ",\n" : "\n");
          dat += "evaluations raw_y\n";
          for (const auto& [evaluations, y] : logged_points(r)) dat += dat_line(evaluations, y);
        }
        text += "\t\t]}";
        write_export_file(dir / o.folder / path, dat);
        ++files;
      }
      text += "\n\t]\n}\n";
      write_export_file(dir / o.folder / ("IOHprofiler_" + stem + ".json"), text);
      ++files;
    }
  }
  return files;
}

}  // namespace quadtune::reports
