#include "quadtune/reports/export_runs.h"

#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "quadtune/reports/format.h"
#include "quadtune/util/file_text.h"

namespace quadtune::reports {

namespace fs = std::filesystem;

std::string file_slug(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    if (keep)
      out += c;
    else if (!out.empty() && out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "unnamed" : out;
}

unsigned long long count(double evaluations) {
  return static_cast<unsigned long long>(std::llround(evaluations));
}

std::set<unsigned long long> tdat_evaluations(std::size_t dimension, double evaluations) {
  const unsigned long long last = count(evaluations);
  std::set<unsigned long long> out;
  for (int i = 0;; ++i) {
    const auto e = static_cast<unsigned long long>(std::floor(std::pow(10.0, i / 20.0) + 1e-9));
    if (e > last) break;
    out.insert(e);
  }
  for (unsigned long long scale = 1; scale <= last; scale *= 10)
    for (unsigned long long base : {1ULL, 2ULL, 5ULL})
      if (const unsigned long long e = base * dimension * scale; e >= 1 && e <= last) out.insert(e);
  if (last >= 1) out.insert(last);
  return out;
}

std::string quoted(std::string text) {
  for (char& c : text)
    if (c == '\'' || c == '\n') c = '"';
  text.insert(0, 1, '\'');
  return text + '\'';
}

ExportCatalogue export_catalogue(const CampaignData& data, const ReferenceOptima& optima) {
  ExportCatalogue c;
  const std::map<std::string, int> coco = coco_ids(data.problems, optima);
  for (std::size_t i = 0; i < data.problems.size(); ++i) {
    const std::string& problem = data.problems[i];
    ExportFunction f;
    f.coco_id = coco.at(problem);
    double best = std::numeric_limits<double>::infinity();
    for (const RunRecord& r : data.records)
      if (r.problem == problem && r.best_f) best = std::min(best, *r.best_f);
    if (const std::optional<ReferenceOptimum> ref = optima.find(problem)) {
      f.id = ref->function_id;
      f.name = ref->family;
      f.f_opt = ref->f_ref;
      f.has_reference = true;
      f.analytic = ref->analytic;
      if (!ref->analytic)
        for (const RunRecord& r : data.records)
          if (r.problem == problem && r.best_f && *r.best_f < ref->f_ref)
            c.below_reference.push_back(r.optimizer + " with seed " + std::to_string(r.seed) +
                                        " on " + problem +
                                        " reached J = " + format_number(*r.best_f, 10) +
                                        ", below f_ref = " + format_number(ref->f_ref, 10) +
                                        ": update " + kReferenceOptimaFile);
    } else {
      f.id = 1000 + static_cast<int>(i);
      f.name = problem;
      f.f_opt = best;
      c.without_reference.push_back(
          problem + " has no reference optimum in " + kReferenceOptimaFile +
          ": its f_opt is the campaign's best J, " + format_number(best, 10) +
          ", its IOHprofiler id " + std::to_string(f.id) + " and its COCO funcId " +
          std::to_string(f.coco_id));
    }
    f.slug = file_slug(f.name);
    c.functions[problem] = f;
  }
  return c;
}

std::vector<OptimizerRuns> runs_by_optimizer(const CampaignData& data) {
  std::vector<OptimizerRuns> out;
  std::set<std::string> folders;
  for (const std::string& label : data.optimizers) {
    OptimizerRuns o;
    o.label = label;
    o.folder = file_slug(label);
    for (int n = 2; !folders.insert(o.folder).second; ++n)
      o.folder = file_slug(label) + "-" + std::to_string(n);
    for (const RunRecord& r : data.records)
      if (r.optimizer == label) o.records.push_back(&r);
    out.push_back(std::move(o));
  }
  return out;
}

std::map<int, FunctionRuns> runs_by_function(const OptimizerRuns& optimizer,
                                             const ExportCatalogue& catalogue, bool coco) {
  std::map<int, FunctionRuns> out;
  for (const RunRecord* r : optimizer.records) {
    if (!r->best_f || r->history.empty()) continue;
    const ExportFunction& f = catalogue.functions.at(r->problem);
    FunctionRuns& runs = out[coco ? f.coco_id : f.id];
    runs.function = &f;
    runs.by_dimension[dimension_of(*r)].push_back(r);
  }
  return out;
}

std::size_t dimension_of(const RunRecord& record) {
  return record.best_x.size();
}

std::vector<std::pair<double, double>> logged_points(const RunRecord& record) {
  std::vector<std::pair<double, double>> points = record.history;
  if (!points.empty() && points.back().first < record.evaluations)
    points.emplace_back(record.evaluations, points.back().second);
  return points;
}

void write_export_file(const fs::path& path, const std::string& text) {
  std::error_code error;
  fs::create_directories(path.parent_path(), error);
  if (error)
    throw std::runtime_error("cannot create " + path.parent_path().string() + ": " +
                             error.message());
  write_file_text(path, text);
}

}  // namespace quadtune::reports
