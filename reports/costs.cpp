#include "quadtune/reports/costs.h"

#include <stdexcept>

#include "quadtune/reports/statistics.h"

namespace quadtune::reports {
namespace {

// The quadtune-bench benchmarks (benchmarks/quadtune_bench.cpp) that time one problem's paths, each
// with a counter s_per_eval in seconds per point.
struct Benchmarked {
  const char* problem;
  const char* objective;
  const char* batch;
  std::size_t batch_points;
  const char* residual_jacobian;
  const char* gradient;
};
constexpr Benchmarked kBenchmarked[] = {
    {"step", "BM_StepEvaluation", "BM_StepBatch/8", 8, "BM_StepResidualJacobianAutodiff",
     "BM_StepGradientAutodiff"},
    {"robust:step", "BM_RobustStepPoint", "BM_RobustStepBatch/8", 8, nullptr, nullptr},
};

const Benchmarked* benchmarked(const std::string& problem) {
  for (const Benchmarked& b : kBenchmarked)
    if (problem == b.problem) return &b;
  return nullptr;
}

double points_of(const RecordCost& c) {
  return c.objective + c.residuals + c.batch_points + c.residual_jacobian + c.gradient;
}

}  // namespace

std::optional<double> ProblemCosts::evaluation_seconds(const RecordCost& c) const {
  double total = 0.0;
  const auto add = [&total](double points, const std::optional<double>& each) {
    if (points == 0.0) return true;
    if (!each) return false;
    total += points * *each;
    return true;
  };
  // Residuals cost what the objective does: the same flight, its residuals kept. A point answered
  // from the run's memory costs no flight.
  if (!add(c.objective - c.repeated_objective + c.residuals, seconds.objective) ||
      !add(c.batch_points - c.repeated_batch_points, seconds.batch) ||
      !add(c.residual_jacobian, seconds.residual_jacobian) || !add(c.gradient, seconds.gradient))
    return std::nullopt;
  return total;
}

EvaluationPaths paths_used(const std::vector<const RunRecord*>& records) {
  EvaluationPaths p;
  for (const RunRecord* r : records) {
    if (!r->cost) continue;
    p.objective = p.objective || r->cost->objective + r->cost->residuals > 0;
    p.batch = p.batch || r->cost->batch_points > 0;
    p.residual_jacobian = p.residual_jacobian || r->cost->residual_jacobian > 0;
    p.gradient = p.gradient || r->cost->gradient > 0;
  }
  return p;
}

ProblemCosts problem_costs(const std::string& problem, const EvaluationPaths& used,
                           const BenchmarkFile* bench, const EvaluationTimer* timer) {
  ProblemCosts c;
  c.problem = problem;
  EvaluationPaths to_time;
  const Benchmarked* names = bench ? benchmarked(problem) : nullptr;
  const auto from_bench = [&](bool wanted, const char* path, const char* name,
                              std::optional<double>& out, bool& time_it) {
    if (!wanted) return;
    if (names && name)
      if (const auto s = bench->counter(name, "s_per_eval")) {
        out = *s;
        c.sources.push_back(std::string(path) + ": Google Benchmark " + name);
        return;
      }
    time_it = true;
  };
  from_bench(used.objective, "objective", names ? names->objective : nullptr, c.seconds.objective,
             to_time.objective);
  from_bench(used.batch, "batch", names ? names->batch : nullptr, c.seconds.batch, to_time.batch);
  if (c.seconds.batch) c.seconds.batch_points = names->batch_points;
  from_bench(used.residual_jacobian, "residual Jacobian",
             names ? names->residual_jacobian : nullptr, c.seconds.residual_jacobian,
             to_time.residual_jacobian);
  from_bench(used.gradient, "gradient", names ? names->gradient : nullptr, c.seconds.gradient,
             to_time.gradient);
  if (!(to_time.objective || to_time.batch || to_time.residual_jacobian || to_time.gradient))
    return c;
  if (!timer) {
    c.missing = "no Google Benchmark number for some path of " + problem + ", and no timing";
    return c;
  }
  try {
    const PathSeconds timed = timer->time(problem, to_time);
    const auto take = [&](bool wanted, const char* path, const std::optional<double>& from,
                          std::optional<double>& out) {
      if (!wanted || !from) return;
      out = from;
      c.sources.push_back(std::string(path) + ": timed by the report, " + timer->method());
    };
    take(to_time.objective, "objective", timed.objective, c.seconds.objective);
    take(to_time.batch, "batch", timed.batch, c.seconds.batch);
    if (to_time.batch && timed.batch) c.seconds.batch_points = timed.batch_points;
    take(to_time.residual_jacobian, "residual Jacobian", timed.residual_jacobian,
         c.seconds.residual_jacobian);
    take(to_time.gradient, "gradient", timed.gradient, c.seconds.gradient);
  } catch (const std::invalid_argument& e) {
    c.missing = std::string("the report cannot time ") + problem + ": " + e.what();
  }
  return c;
}

std::optional<double> modelled_run_seconds(const RunRecord& r, const ProblemCosts& problem) {
  if (!r.cost) return std::nullopt;
  const std::optional<double> evaluations = problem.evaluation_seconds(*r.cost);
  if (!evaluations) return std::nullopt;
  return r.cost->optimizer_cpu_s + *evaluations;
}

OptimizerCosts optimizer_costs(const std::vector<const RunRecord*>& records,
                               const ProblemCosts& problem) {
  OptimizerCosts c;
  c.runs = records.size();
  std::vector<double> overhead, per_evaluation, per_run, wall, wall_per_evaluation;
  double points = 0.0, scalar = 0.0, batch = 0.0, derivative = 0.0, evaluations = 0.0;
  for (const RunRecord* r : records) {
    evaluations += r->evaluations;
    wall.push_back(r->wall_s);
    if (r->evaluations > 0) wall_per_evaluation.push_back(r->wall_s / r->evaluations);
    if (!r->cost) continue;
    ++c.costed_runs;
    const RecordCost& k = *r->cost;
    const double n = points_of(k);
    points += n;
    scalar += k.objective + k.residuals;
    batch += k.batch_points;
    derivative += k.residual_jacobian + k.gradient;
    if (r->evaluations > 0) overhead.push_back(k.optimizer_cpu_s / r->evaluations);
    if (const auto e = problem.evaluation_seconds(k)) {
      if (n > 0) per_evaluation.push_back(*e / n);
      per_run.push_back(k.optimizer_cpu_s + *e);
    }
  }
  if (!records.empty()) c.mean_evaluations = evaluations / static_cast<double>(records.size());
  if (points > 0) {
    c.scalar_share = scalar / points;
    c.batch_share = batch / points;
    c.derivative_share = derivative / points;
  }
  if (!overhead.empty()) c.overhead_per_evaluation_s = median(overhead);
  // Only where every costed run has the problem's numbers, so that the medians compare.
  if (!per_run.empty() && per_run.size() == c.costed_runs) {
    c.per_run_s = median(per_run);
    if (!per_evaluation.empty()) c.problem_per_evaluation_s = median(per_evaluation);
  }
  if (!wall.empty()) c.median_wall_s = median(wall);
  if (!wall_per_evaluation.empty()) c.median_wall_per_evaluation_s = median(wall_per_evaluation);
  return c;
}

}  // namespace quadtune::reports
