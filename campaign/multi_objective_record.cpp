#include "quadtune/campaign/multi_objective_record.h"

#include <cmath>
#include <map>

namespace quadtune {
namespace {

nlohmann::ordered_json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json values_json(const std::vector<double>& f) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (double v : f) out.push_back(finite_or_null(v));
  return out;
}

// Whether f lies inside the reference box, where it adds to the hypervolume.
bool inside(const std::vector<double>& f, const HypervolumeReference& reference) {
  for (std::size_t k = 0; k < f.size(); ++k)
    if (!(f[k] < reference.nadir[k])) return false;
  return true;
}

}  // namespace

std::vector<FrontPoint> representative_points(const MultiObjectiveSummary& s) {
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < s.front.size(); ++i)
    if (!s.reference || inside(s.front[i].f, *s.reference)) candidates.push_back(i);
  if (candidates.empty())
    for (std::size_t i = 0; i < s.front.size(); ++i) candidates.push_back(i);
  std::vector<double> values;
  for (std::size_t i : candidates)
    values.insert(values.end(), s.front[i].f.begin(), s.front[i].f.begin() + 2);
  const FrontPoints p = front_points(values, s.reference);
  return {{"best_" + s.objective_names[0], candidates[p.best_first]},
          {"best_" + s.objective_names[1], candidates[p.best_second]},
          {"knee", candidates[p.knee]}};
}

nlohmann::ordered_json multi_objective_record(const MultiObjectiveSummary& s,
                                              const PointExtrasOf& extras,
                                              std::optional<int> function_id) {
  nlohmann::ordered_json out;
  out["objectives"] = s.objective_names;
  if (s.reference) {
    const HypervolumeReference& r = *s.reference;
    out["reference"] = {
        {"source", r.source},
        {"ideal", r.ideal},
        {"nadir", r.nadir},
        {"normalised_point", {1.0, 1.0}},
        {"front_hypervolume", r.front_hypervolume ? nlohmann::ordered_json(*r.front_hypervolume)
                                                  : nlohmann::ordered_json(nullptr)},
        {"function_id",
         function_id ? nlohmann::ordered_json(*function_id) : nlohmann::ordered_json(nullptr)}};
    out["hypervolume"] = s.hypervolume ? *s.hypervolume : 0.0;
    nlohmann::ordered_json history = nlohmann::ordered_json::array();
    for (const auto& [evaluations, volume] : s.hypervolume_history)
      history.push_back({evaluations, volume});
    out["hypervolume_history"] = history;
  } else {
    out["reference"] = nullptr;
    out["hypervolume"] = nullptr;
  }
  nlohmann::ordered_json front = nlohmann::ordered_json::array();
  for (const ParetoPoint& p : s.front)
    front.push_back({{"f", values_json(p.f)}, {"x", p.x}, {"evaluation", p.evaluation}});
  out["front"] = front;
  nlohmann::ordered_json points = nlohmann::ordered_json::object();
  if (!s.front.empty() && s.objective_names.size() == 2) {
    std::map<std::size_t, PointExtras> flown;  // each distinct point's test, once
    for (const FrontPoint& point : representative_points(s)) {
      const ParetoPoint& p = s.front[point.index];
      nlohmann::ordered_json entry = {{"index", point.index}, {"f", values_json(p.f)}, {"x", p.x}};
      if (extras) {
        auto it = flown.find(point.index);
        if (it == flown.end()) it = flown.emplace(point.index, extras(p.x)).first;
        if (!it->second.gains.empty()) entry["gains"] = it->second.gains;
        if (!it->second.held_out.is_null()) entry["held_out"] = it->second.held_out;
      }
      points[point.name] = entry;
    }
  }
  out["points"] = points;
  return out;
}

}  // namespace quadtune
