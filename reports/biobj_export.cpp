// The bbob-biobj export (reports/export.h): the multi-objective runs as COCO's bi-objective logger
// writes them (numbbo/coco-experiment src/logger_biobj.c), as cocopp reads them (pproc.DataSet,
// bi-objective data):
//   <optimizer>/quadtune-biobj_hyp.info                    one block per (function, dimension)
//   <optimizer>/quadtune-biobj/quadtune-biobj_f<id>_d<n>_hyp.dat    at evaluation 1, at every
//                                                          increase of the hypervolume, and at the
//                                                          last evaluation
//   <optimizer>/quadtune-biobj/quadtune-biobj_f<id>_d<n>_hyp.tdat   at the evaluations
//                                                          floor(10^(i/20)), {1,2,5} n 10^k, last
//   README.txt                                             the ids, frames and reference values
// The indicator is bbob-biobj's: the reference hypervolume minus the run's, both normalised by the
// problem's ideal and nadir points with the nadir as the reference point (so it is at most 1, and
// negative where a run beats the reference front). The reference hypervolume is the reference
// front's (configs/mo_reference.json), or the campaign's best final hypervolume where the frame
// has none. bbob-biobj adds the distance to the region of interest while no point is inside it;
// the records do not keep that distance, so the indicator is then the reference hypervolume
// itself. Every run is instance 1 repeated. The suite is 'quadtune-biobj', which
// scripts/cocopp_quadtune.py registers with cocopp.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "quadtune/reports/export_runs.h"
#include "quadtune/reports/format.h"

namespace quadtune::reports {
namespace {

constexpr const char* kSuite = "quadtune-biobj";

struct BiobjFunction {
  int id = 0;
  std::string problem;
  std::optional<HypervolumeFrame> frame;
  double reference = 0.0;  // the indicator's reference hypervolume
  bool campaign_best = false;
};

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.10e", v);
  return text;
}

// The largest target of 10 a decade (from 10^0) at or above `gap`: the target the line hits.
double target_hit(double gap) {
  if (!(gap > 0.0)) return 0.0;
  return std::pow(10.0, std::ceil(std::log10(gap) * 10.0 - 1e-9) / 10.0);
}

std::string header(const BiobjFunction& f, bool targets) {
  return "%\n% index = " + std::to_string(f.id - 1) + ", name = " + f.problem +
         "\n% instance = 1, reference value = " + number(f.reference) + "\n" +
         (targets ? "% function evaluation | indicator value | target hit\n"
                  : "% function evaluation | indicator value\n");
}

std::string dat_run(const RunRecord& r, const BiobjFunction& f) {
  const MultiObjectiveRecord& mo = *r.multi_objective;
  std::string text = header(f, true);
  auto line = [&](double evaluations) {
    const double gap = f.reference - mo.hypervolume_at(evaluations);
    text += std::to_string(count(evaluations)) + "\t" + number(gap) + "\t" +
            number(target_hit(gap)) + "\n";
  };
  line(1.0);
  for (const auto& [evaluations, volume] : mo.hypervolume_history)
    if (evaluations > 1.0) line(evaluations);
  if (mo.hypervolume_history.empty() || mo.hypervolume_history.back().first < r.evaluations)
    line(r.evaluations);
  return text;
}

std::string tdat_run(const RunRecord& r, const BiobjFunction& f, std::size_t dimension) {
  std::string text = header(f, false);
  for (unsigned long long e : tdat_evaluations(dimension, r.evaluations))
    text += std::to_string(e) + "\t" +
            number(f.reference - r.multi_objective->hypervolume_at(static_cast<double>(e))) + "\n";
  return text;
}

// The multi-objective problems in campaign order, with their ids: the frame's function_id, or
// 100 + the problem's place among them.
std::map<std::string, BiobjFunction> biobj_functions(const CampaignData& data) {
  std::map<std::string, BiobjFunction> out;
  int place = 0;
  for (const std::string& problem : data.problems) {
    BiobjFunction f;
    f.problem = problem;
    double best = 0.0;
    bool any = false;
    for (const RunRecord& r : data.records) {
      if (r.problem != problem || !r.multi_objective) continue;
      any = true;
      if (!f.frame) f.frame = r.multi_objective->frame;
      best = std::max(best, r.multi_objective->hypervolume.value_or(0.0));
    }
    if (!any) continue;
    ++place;
    f.id = f.frame && f.frame->function_id ? *f.frame->function_id : 100 + place;
    f.campaign_best = !(f.frame && f.frame->front_hypervolume);
    f.reference = f.campaign_best ? best : *f.frame->front_hypervolume;
    out.emplace(problem, f);
  }
  return out;
}

std::string readme(const std::map<std::string, BiobjFunction>& functions) {
  std::string text =
      "quadtune's multi-objective runs in COCO's bbob-biobj format (suite 'quadtune-biobj'); "
      "post-process with\n  python3 scripts/cocopp_quadtune.py OUT/<optimizer> ...\n\n"
      "Indicator: the reference hypervolume minus the run's, both normalised as in bbob-biobj, "
      "f' = (f - ideal) / (nadir - ideal), the reference point the nadir ((1, 1) normalised).\n"
      "Objectives: (J, effort) of mo:P (docs/multi-objective.md); every run is instance 1.\n\n";
  for (const auto& [problem, f] : functions) {
    // Appended piece by piece: GCC 12 warns falsely on "f" + std::to_string(...).
    text += 'f';
    text += std::to_string(f.id);
    text += ": " + problem;
    if (f.frame)
      text += ", ideal (" + format_number(f.frame->ideal[0], 10) + ", " +
              format_number(f.frame->ideal[1], 10) + "), nadir (" +
              format_number(f.frame->nadir[0], 10) + ", " + format_number(f.frame->nadir[1], 10) +
              ") from " + f.frame->source;
    text += ", reference hypervolume " + format_number(f.reference, 10) +
            (f.campaign_best ? " (the campaign's best final hypervolume)"
                             : " (the reference front's)") +
            "\n";
  }
  return text;
}

}  // namespace

std::size_t write_biobj(const CampaignData& data, const std::filesystem::path& dir) {
  const std::map<std::string, BiobjFunction> functions = biobj_functions(data);
  if (functions.empty())
    throw std::invalid_argument(
        "the campaign has no multi-objective runs (mo:P, zdt1:N) to export "
        "in the bbob-biobj format");
  std::size_t files = 0;
  for (const OptimizerRuns& o : runs_by_optimizer(data)) {
    // (function id, dimension) -> its records, in the campaign's order.
    std::map<std::pair<int, std::size_t>, std::vector<const RunRecord*>> blocks;
    for (const RunRecord* r : o.records)
      if (r->multi_objective) blocks[{functions.at(r->problem).id, dimension_of(*r)}].push_back(r);
    if (blocks.empty()) continue;
    const std::string options = o.records.front()->options.dump();
    std::string info = "suite = " + quoted(kSuite) + ", algorithm = " + quoted(o.label) +
                       ", indicator = 'hyp', folder = " + quoted(kSuite) +
                       ", coco_version = '2.6', settings = '' \n% quadtune " + o.label + " " +
                       options;
    for (const auto& [key, records] : blocks) {
      const auto& [id, dimension] = key;
      const BiobjFunction& f = functions.at(records.front()->problem);
      char stem[96];
      std::snprintf(stem, sizeof(stem), "%s_f%02d_d%02zu_hyp", kSuite, id, dimension);
      info += "\nfunction = " + std::to_string(id) + ", dim = " + std::to_string(dimension) + ", " +
              stem + ".dat";
      std::string dat, tdat;
      for (const RunRecord* r : records) {
        char end[64];
        std::snprintf(end, sizeof(end), "|%.1e",
                      f.reference - r->multi_objective->hypervolume.value_or(0.0));
        info += ", 1:" + std::to_string(count(r->evaluations)) + end;
        dat += dat_run(*r, f);
        tdat += tdat_run(*r, f, dimension);
      }
      write_export_file(dir / o.folder / kSuite / (std::string(stem) + ".dat"), dat);
      write_export_file(dir / o.folder / kSuite / (std::string(stem) + ".tdat"), tdat);
      files += 2;
    }
    write_export_file(dir / o.folder / (std::string(kSuite) + "_hyp.info"), info + "\n");
    ++files;
  }
  write_export_file(dir / "README.txt", readme(functions));
  return files + 1;
}

}  // namespace quadtune::reports
