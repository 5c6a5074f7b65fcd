#include "quadtune/reports/mo_data.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace quadtune::reports {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("'mo' " + what);
}

double number_or_infinity(const nlohmann::json& v, const std::string& what) {
  if (v.is_null()) return std::numeric_limits<double>::infinity();
  if (!v.is_number()) fail(what + " is not a number");
  return v.get<double>();
}

std::array<double, 2> pair_of(const nlohmann::json& v, const std::string& what) {
  if (!v.is_array() || v.size() != 2) fail(what + " is not a pair");
  return {number_or_infinity(v[0], what), number_or_infinity(v[1], what)};
}

std::optional<HypervolumeFrame> parse_frame(const nlohmann::json& r) {
  if (r.is_null()) return std::nullopt;
  if (!r.is_object()) fail("reference is not an object");
  HypervolumeFrame frame;
  frame.source = r.value("source", "");
  frame.ideal = pair_of(r.value("ideal", nlohmann::json()), "reference.ideal");
  frame.nadir = pair_of(r.value("nadir", nlohmann::json()), "reference.nadir");
  for (int k = 0; k < 2; ++k)
    if (!std::isfinite(frame.ideal[k]) || !std::isfinite(frame.nadir[k]) ||
        !(frame.nadir[k] > frame.ideal[k]))
      fail("reference has a nadir not above its ideal");
  if (const nlohmann::json h = r.value("front_hypervolume", nlohmann::json()); !h.is_null()) {
    if (!h.is_number()) fail("reference.front_hypervolume is not a number");
    frame.front_hypervolume = h.get<double>();
  }
  if (const nlohmann::json id = r.value("function_id", nlohmann::json()); !id.is_null()) {
    if (!id.is_number_integer()) fail("reference.function_id is not an integer");
    frame.function_id = id.get<int>();
  }
  return frame;
}

}  // namespace

std::array<double, 2> HypervolumeFrame::normalise(const std::array<double, 2>& f) const {
  return {(f[0] - ideal[0]) / (nadir[0] - ideal[0]), (f[1] - ideal[1]) / (nadir[1] - ideal[1])};
}

const FrontPointRecord* MultiObjectiveRecord::point(const std::string& name) const {
  for (const FrontPointRecord& p : points)
    if (p.name == name) return &p;
  return nullptr;
}

double MultiObjectiveRecord::hypervolume_at(double evaluations) const {
  double volume = 0.0;
  for (const auto& [e, v] : hypervolume_history) {
    if (e > evaluations) break;
    volume = v;
  }
  return volume;
}

std::optional<MultiObjectiveRecord> parse_multi_objective(const nlohmann::json& record) {
  if (!record.is_object() || !record.contains("mo") || record["mo"].is_null()) return std::nullopt;
  const nlohmann::json& mo = record["mo"];
  if (!mo.is_object()) fail("is not an object");
  MultiObjectiveRecord out;
  const nlohmann::json objectives = mo.value("objectives", nlohmann::json());
  if (!objectives.is_array() || objectives.size() != 2 || !objectives[0].is_string() ||
      !objectives[1].is_string())
    fail("objectives is not a list of two names");
  out.objectives = {objectives[0].get<std::string>(), objectives[1].get<std::string>()};
  out.frame = parse_frame(mo.value("reference", nlohmann::json()));
  if (const nlohmann::json h = mo.value("hypervolume", nlohmann::json()); !h.is_null()) {
    if (!h.is_number()) fail("hypervolume is not a number");
    out.hypervolume = h.get<double>();
  }
  const nlohmann::json history = mo.value("hypervolume_history", nlohmann::json::array());
  if (!history.is_array()) fail("hypervolume_history is not a list");
  for (const nlohmann::json& entry : history) {
    const std::array<double, 2> p = pair_of(entry, "hypervolume_history entry");
    if (!out.hypervolume_history.empty() && !(p[0] > out.hypervolume_history.back().first &&
                                              p[1] >= out.hypervolume_history.back().second))
      fail("hypervolume_history is not increasing");
    out.hypervolume_history.emplace_back(p[0], p[1]);
  }
  const nlohmann::json front = mo.value("front", nlohmann::json::array());
  if (!front.is_array()) fail("front is not a list");
  for (const nlohmann::json& p : front) {
    if (!p.is_object()) fail("front entry is not an object");
    out.front.push_back(pair_of(p.value("f", nlohmann::json()), "front entry's f"));
  }
  const nlohmann::json points = mo.value("points", nlohmann::json::object());
  if (!points.is_object()) fail("points is not an object");
  for (const auto& [name, p] : points.items()) {
    if (!p.is_object()) fail("point " + name + " is not an object");
    FrontPointRecord point{name, pair_of(p.value("f", nlohmann::json()), "point's f"), {}};
    point.held_out = parse_held_out(p);
    out.points.push_back(std::move(point));
  }
  return out;
}

}  // namespace quadtune::reports
