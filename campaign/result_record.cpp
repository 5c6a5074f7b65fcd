#include "quadtune/campaign/result_record.h"

#include <unistd.h>

#include <cmath>

#include "quadtune/campaign/version.h"

namespace quadtune {
namespace {

nlohmann::ordered_json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json cost_json(const OptimizerCost& c) {
  return {{"optimizer_cpu_s", c.optimizer_cpu_s},
          {"clock", "thread CPU time outside the problem's callbacks"},
          {"calls",
           {{"objective", c.objective_calls},
            {"batch", c.batch_calls},
            {"batch_points", c.batch_points},
            {"residuals", c.residual_calls},
            {"residual_jacobian", c.jacobian_calls},
            {"gradient", c.gradient_calls},
            {"repeated",
             {{"objective", c.repeated_objective}, {"batch_points", c.repeated_batch_points}}}}}};
}

}  // namespace

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "unknown";
  return name;
}

nlohmann::ordered_json result_record(const Summary& s, const RecordExtras& extras) {
  nlohmann::ordered_json history = nlohmann::ordered_json::array();
  for (const auto& [evaluations, best] : s.history)
    history.push_back({evaluations, finite_or_null(best)});
  nlohmann::ordered_json r = {
      {"optimizer", s.optimizer},
      {"options", s.options},
      {"problem", s.problem},
      {"seed", s.seed},
      {"budget", s.budget},
      {"evaluations", s.evaluations},
      {"gradient_evaluations", s.gradient_evaluations},
  };
  // The cost next to the evaluation counts, for a person reading the line.
  if (extras.cost) r["cost"] = cost_json(*extras.cost);
  r["best_f"] = finite_or_null(s.best_f);
  r["best_x"] = s.best_x;
  r["termination"] = termination_name(s.termination);
  r["wall_s"] = s.wall_seconds;
  r["history"] = history;
  if (!extras.generalisation.empty()) {
    nlohmann::ordered_json g = nlohmann::ordered_json::object();
    for (const auto& [scenario, j] : extras.generalisation) g[scenario] = finite_or_null(j);
    r["generalisation"] = g;
  }
  if (!extras.held_out.is_null()) r["held_out"] = extras.held_out;
  if (!extras.best_gains.empty()) r["best_gains"] = extras.best_gains;
  if (!extras.multi_objective.is_null()) r["mo"] = extras.multi_objective;
  r["restarts"] = s.restarts;
  r["generations"] = s.generations;
  if (!s.message.empty()) r["message"] = s.message;
  r["version"] = git_revision();
  r["host"] = host_name();
  return r;
}

}  // namespace quadtune
