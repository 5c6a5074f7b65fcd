#include "quadtune/reports/dfo_profiles.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quadtune::reports {
namespace {

// The steps of the fraction of problems whose value is <= x, over the finite values given
// (failures are left out but still count in the denominator).
std::vector<EcdfPoint> steps(std::vector<double> values, std::size_t problems) {
  std::sort(values.begin(), values.end());
  std::vector<EcdfPoint> out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i + 1 < values.size() && values[i + 1] == values[i]) continue;
    out.push_back({values[i], static_cast<double>(i + 1) / static_cast<double>(problems)});
  }
  return out;
}

double fraction_at(const std::vector<double>& values, std::size_t problems, double x) {
  if (problems == 0) return 0.0;
  const auto passed = std::count_if(values.begin(), values.end(), [x](double v) { return v <= x; });
  return static_cast<double>(passed) / static_cast<double>(problems);
}

// t_{p,s} / (n_p + 1) for the problems s passes.
std::vector<double> simplex_gradients(const ConvergenceTimes& t, std::size_t solver) {
  std::vector<double> out;
  for (std::size_t p = 0; p < t.times.size(); ++p)
    if (const auto& time = t.times[p].at(solver))
      out.push_back(*time / static_cast<double>(t.dimensions[p] + 1));
  return out;
}

// r_{p,s} = t_{p,s} / min_s' t_{p,s'} for the problems s passes.
std::vector<double> ratios(const ConvergenceTimes& t, std::size_t solver) {
  std::vector<double> out;
  for (const auto& row : t.times) {
    if (!row.at(solver)) continue;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& time : row)
      if (time) best = std::min(best, *time);
    out.push_back(*row[solver] / best);
  }
  return out;
}

}  // namespace

std::optional<double> first_value(const RunHistory& run) {
  if (run.improvements.empty()) return std::nullopt;
  return run.improvements.front().second;
}

std::optional<double> evaluations_to_converge(const RunHistory& run, double f_L, double tau) {
  const std::optional<double> f0 = first_value(run);
  if (!f0) return std::nullopt;
  // Moré & Wild eq. 2.2 as written; the history is best-so-far, so the first entry that passes is
  // the run's t.
  for (const auto& [evaluations, f] : run.improvements)
    if (*f0 - f >= (1.0 - tau) * (*f0 - f_L)) return evaluations;
  return std::nullopt;
}

ConvergenceTimes convergence_times(const std::vector<ProfileProblem>& problems, double tau) {
  ConvergenceTimes t;
  t.tau = tau;
  for (const ProfileProblem& p : problems) {
    double f_L = std::numeric_limits<double>::infinity();
    for (const auto& run : p.runs)
      if (run && !run->improvements.empty()) f_L = std::min(f_L, run->improvements.back().second);
    std::vector<std::optional<double>> row;
    for (const auto& run : p.runs)
      row.push_back(run && std::isfinite(f_L) ? evaluations_to_converge(*run, f_L, tau)
                                              : std::nullopt);
    t.dimensions.push_back(p.dimension);
    t.times.push_back(std::move(row));
  }
  return t;
}

std::vector<EcdfPoint> data_profile(const ConvergenceTimes& times, std::size_t solver) {
  return steps(simplex_gradients(times, solver), times.times.size());
}

std::vector<EcdfPoint> performance_profile(const ConvergenceTimes& times, std::size_t solver) {
  return steps(ratios(times, solver), times.times.size());
}

double data_profile_at(const ConvergenceTimes& times, std::size_t solver, double alpha) {
  return fraction_at(simplex_gradients(times, solver), times.times.size(), alpha);
}

double performance_profile_at(const ConvergenceTimes& times, std::size_t solver, double ratio) {
  return fraction_at(ratios(times, solver), times.times.size(), ratio);
}

}  // namespace quadtune::reports
