#include "quadtune/problems/mo_reference.h"

#include <cmath>
#include <stdexcept>

namespace quadtune {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::invalid_argument(std::string(kMultiObjectiveReferenceFile) + ": " + where + " " +
                              what);
}

std::vector<double> pair_of(const nlohmann::json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number())
    fail(where, "must be a pair of numbers");
  return {value[0].get<double>(), value[1].get<double>()};
}

}  // namespace

MultiObjectiveReferences MultiObjectiveReferences::parse(const std::string& text) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    fail("is", std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("version") || !doc["version"].is_number_integer() ||
      !doc.contains("problems") || !doc["problems"].is_object())
    fail("must be an object", "with an integer version and an object of problems");
  MultiObjectiveReferences out;
  out.version_ = doc["version"].get<int>();
  const std::string source =
      std::string(kMultiObjectiveReferenceFile) + " version " + std::to_string(out.version_);
  for (const auto& [name, entry] : doc["problems"].items()) {
    const std::string where = "problems." + name;
    if (!entry.is_object() || !entry.contains("function_id") ||
        !entry["function_id"].is_number_integer())
      fail(where, "must be an object with an integer function_id");
    MultiObjectiveReferenceEntry e;
    e.problem = name;
    e.function_id = entry["function_id"].get<int>();
    e.reference.ideal = pair_of(entry.value("ideal", nlohmann::json()), where + ".ideal");
    e.reference.nadir = pair_of(entry.value("nadir", nlohmann::json()), where + ".nadir");
    e.reference.source = source;
    if (const std::string error = e.reference.validate(); !error.empty()) fail(where, error);
    const nlohmann::json front = entry.value("front", nlohmann::json::array());
    if (!front.is_array() || front.empty()) fail(where + ".front", "must be a non-empty list");
    std::vector<double> values;
    for (std::size_t i = 0; i < front.size(); ++i) {
      const std::vector<double> p = pair_of(front[i], where + ".front[" + std::to_string(i) + "]");
      e.front.push_back({p[0], p[1]});
      values.insert(values.end(), p.begin(), p.end());
    }
    if (non_dominated_indices(values, 2).size() != e.front.size())
      fail(where + ".front", "must be non-dominated, without repeated points");
    for (std::size_t i = 1; i < e.front.size(); ++i)
      if (!(e.front[i][0] > e.front[i - 1][0])) fail(where + ".front", "must be sorted by J");
    const double volume = e.reference.hypervolume(values);
    if (!entry.contains("front_hypervolume") || !entry["front_hypervolume"].is_number() ||
        std::abs(entry["front_hypervolume"].get<double>() - volume) > 1e-12)
      fail(where + ".front_hypervolume",
           "must be the front's normalised hypervolume, " + std::to_string(volume));
    e.reference.front_hypervolume = volume;
    out.entries_.push_back(std::move(e));
  }
  return out;
}

const MultiObjectiveReferences& MultiObjectiveReferences::builtin() {
  static const MultiObjectiveReferences references = parse(mo_reference_json());
  return references;
}

std::optional<MultiObjectiveReferenceEntry> MultiObjectiveReferences::find(
    std::string_view problem) const {
  for (const MultiObjectiveReferenceEntry& e : entries_)
    if (e.problem == problem) return e;
  return std::nullopt;
}

HypervolumeReference fallback_reference(double j_at_zero_gains) {
  return {{0.0, 0.0},
          {j_at_zero_gains, 1.0},
          "the rule for a problem " + std::string(kMultiObjectiveReferenceFile) +
              " does not list: ideal (0, 0), nadir (J at zero gains, effort 1)",
          std::nullopt};
}

}  // namespace quadtune
