#include "quadtune/reports/mo_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "quadtune/reports/statistics.h"

namespace quadtune::reports {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The points whose held-out test the report summarises, in its order.
const std::vector<std::string> kTestedPoints = {"best_J", "best_effort", "knee"};

// A run's final hypervolume: the record's, or 0 where it has none.
double final_hypervolume(const RunRecord& r) {
  return r.multi_objective->hypervolume.value_or(0.0);
}

// The run's hypervolume gap to `reference` at each increase, as a history of improvements (the
// gap decreasing), so that the single-objective runtime ECDF applies.
RunHistory gap_history(const RunRecord& r, double reference) {
  RunHistory run;
  run.evaluations = r.evaluations;
  run.seconds = r.wall_s;
  for (const auto& [evaluations, volume] : r.multi_objective->hypervolume_history)
    run.improvements.emplace_back(evaluations, reference - volume);
  return run;
}

std::size_t median_size(std::vector<std::size_t> sizes) {
  if (sizes.empty()) return 0;
  std::sort(sizes.begin(), sizes.end());
  return sizes[(sizes.size() - 1) / 2];
}

PointTestSummary summarise_point(const std::string& point,
                                 const std::vector<const RunRecord*>& runs) {
  PointTestSummary s{point, 0, 0.0, std::nullopt, 0, 0.0, 0.0};
  std::vector<double> failure, survivors, j, effort;
  for (const RunRecord* r : runs) {
    const FrontPointRecord* p = r->multi_objective->point(point);
    if (!p) continue;
    j.push_back(p->f[0]);
    effort.push_back(p->f[1]);
    if (!p->held_out) continue;
    ++s.runs;
    failure.push_back(p->held_out->failure_rate);
    if (p->held_out->mean_j)
      survivors.push_back(*p->held_out->mean_j);
    else
      ++s.runs_without_survivors;
  }
  if (!failure.empty()) s.median_failure_rate = median(failure);
  if (!survivors.empty()) s.median_survivor_j = median(survivors);
  if (!j.empty()) {
    s.median_j = median(j);
    s.median_effort = median(effort);
  }
  return s;
}

}  // namespace

std::size_t attaining_runs(double p, std::size_t n) {
  const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(n) - 1e-12));
  return std::clamp<std::size_t>(k, 1, std::max<std::size_t>(n, 1));
}

Staircase attainment_surface(const std::vector<std::vector<std::array<double, 2>>>& fronts,
                             std::size_t k) {
  if (k == 0 || k > fronts.size()) throw std::invalid_argument("attainment_surface: bad k");
  // Each front's finite points by the first objective, and the levels to look at.
  std::vector<std::vector<std::array<double, 2>>> sorted;
  std::vector<double> levels;
  for (const auto& front : fronts) {
    std::vector<std::array<double, 2>> finite;
    for (const auto& p : front)
      if (std::isfinite(p[0]) && std::isfinite(p[1])) {
        finite.push_back(p);
        levels.push_back(p[0]);
      }
    std::sort(finite.begin(), finite.end());
    sorted.push_back(std::move(finite));
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  // m_r(x): the lowest second objective of front r among its points with first objective <= x.
  std::vector<std::size_t> next(sorted.size(), 0);
  std::vector<double> lowest(sorted.size(), kInfinity), order(sorted.size());
  Staircase surface;
  for (double x : levels) {
    for (std::size_t r = 0; r < sorted.size(); ++r)
      for (; next[r] < sorted[r].size() && sorted[r][next[r]][0] <= x; ++next[r])
        lowest[r] = std::min(lowest[r], sorted[r][next[r]][1]);
    order = lowest;
    std::nth_element(order.begin(), order.begin() + static_cast<long>(k - 1), order.end());
    const double y = order[k - 1];
    if (std::isfinite(y) && (surface.empty() || y < surface.back()[1])) surface.push_back({x, y});
  }
  return surface;
}

std::vector<double> hypervolume_gap_targets() {
  std::vector<double> targets;
  for (int k = 0; k <= 15; ++k) targets.push_back(std::pow(10.0, -k / 5.0));
  return targets;
}

bool is_multi_objective(const CampaignData& data, const std::string& problem) {
  for (const RunRecord& r : data.records)
    if (r.problem == problem && r.multi_objective) return true;
  return false;
}

const MultiObjectiveOptimizerResults* MultiObjectiveAnalysis::find(
    const std::string& optimizer) const {
  for (const MultiObjectiveOptimizerResults& o : optimizers)
    if (o.optimizer == optimizer) return &o;
  return nullptr;
}

MultiObjectiveAnalysis analyse_multi_objective(const CampaignData& data, const std::string& problem,
                                               const std::string& baseline) {
  MultiObjectiveAnalysis a;
  a.problem = problem;
  double best_final = 0.0;
  for (const std::string& optimizer : data.optimizers) {
    MultiObjectiveOptimizerResults o;
    o.optimizer = optimizer;
    for (const RunRecord* r : data.runs(optimizer, problem))
      if (r->multi_objective) o.runs.push_back(r);
    if (o.runs.empty()) continue;
    for (const RunRecord* r : o.runs) {
      const MultiObjectiveRecord& mo = *r->multi_objective;
      if (a.objectives.empty()) a.objectives = mo.objectives;
      if (!a.frame) {
        a.frame = mo.frame;
      } else if (mo.frame && !(*mo.frame == *a.frame) && a.notes.size() < 1) {  // said once
        a.notes.push_back("Warning: the records of " + problem +
                          " measure their hypervolumes in different frames; the report uses the "
                          "first one's (" +
                          a.frame->source + ").");
      }
      o.final_hypervolume.push_back(final_hypervolume(*r));
      best_final = std::max(best_final, o.final_hypervolume.back());
      a.max_evaluations = std::max(a.max_evaluations, r->evaluations);
    }
    o.median_hypervolume = median(o.final_hypervolume);
    o.iqr_hypervolume = interquartile_range(o.final_hypervolume);
    std::vector<std::size_t> sizes;
    std::vector<std::vector<std::array<double, 2>>> fronts;
    for (const RunRecord* r : o.runs) {
      sizes.push_back(r->multi_objective->front.size());
      fronts.push_back(r->multi_objective->front);
    }
    o.median_front_size = median_size(sizes);
    const std::size_t n = fronts.size();
    o.best_surface = attainment_surface(fronts, attaining_runs(0.25, n));
    o.median_surface = attainment_surface(fronts, attaining_runs(0.5, n));
    o.worst_surface = attainment_surface(fronts, attaining_runs(0.75, n));
    for (const std::string& point : kTestedPoints) {
      PointTestSummary s = summarise_point(point, o.runs);
      if (s.runs > 0) o.tests.push_back(std::move(s));
    }
    a.optimizers.push_back(std::move(o));
  }
  if (a.optimizers.empty())
    throw std::invalid_argument("problem " + problem + " has no multi-objective records");
  if (a.frame && a.frame->front_hypervolume) {
    a.reference_hypervolume = *a.frame->front_hypervolume;
    if (best_final > a.reference_hypervolume)
      a.notes.push_back("Above the reference front: a run on " + problem + " reached hypervolume " +
                        std::to_string(best_final) + ", above the reference front's " +
                        std::to_string(a.reference_hypervolume) +
                        "; add its front to configs/mo_reference.json and rebuild.");
  } else {
    a.reference_hypervolume = best_final;
    a.reference_is_campaign_best = true;
  }
  const std::vector<double> targets = hypervolume_gap_targets();
  for (MultiObjectiveOptimizerResults& o : a.optimizers) {
    std::vector<RunHistory> runs;
    for (const RunRecord* r : o.runs) runs.push_back(gap_history(*r, a.reference_hypervolume));
    o.gap_ecdf = runtime_ecdf(runs, targets, RuntimeUnit::evaluations);
  }
  std::stable_sort(a.optimizers.begin(), a.optimizers.end(), [](const auto& x, const auto& y) {
    return x.median_hypervolume > y.median_hypervolume;
  });
  a.baseline = a.optimizers.front().optimizer;
  if (!baseline.empty() && a.find(baseline)) {
    a.baseline = baseline;
  } else if (!baseline.empty()) {
    a.notes.push_back("The baseline " + baseline + " did not run on " + problem + ", so " +
                      a.baseline + ", the best by median hypervolume, is the baseline here.");
  }
  const MultiObjectiveOptimizerResults* reference = a.find(a.baseline);
  // Higher hypervolume is better: the tests compare the negated volumes, so that "won" means a
  // larger hypervolume than the baseline's.
  std::vector<PairedSamples> tests;
  auto negated = [](const std::vector<double>& v) {
    std::vector<double> out;
    for (double x : v) out.push_back(-x);
    return out;
  };
  for (const MultiObjectiveOptimizerResults& o : a.optimizers)
    if (o.optimizer != a.baseline)
      tests.push_back({o.optimizer, a.baseline, negated(o.final_hypervolume),
                       negated(reference->final_hypervolume)});
  // Too few seeds for any test to be significant: said in one line, and no winner named.
  if (const std::string floor = rank_sum_floor(tests).sentence("the final hypervolumes");
      !floor.empty())
    a.notes.push_back(floor);
  const std::vector<Comparison> comparisons = rank_sum_comparisons(tests);
  for (const Comparison& c : comparisons)
    for (MultiObjectiveOptimizerResults& o : a.optimizers)
      if (o.optimizer == c.optimizer) o.against_baseline = c;
  return a;
}

}  // namespace quadtune::reports
