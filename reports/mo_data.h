#pragma once

// A result record's `mo` object as the report reads it (the record of a multi-objective run,
// docs/multi-objective.md): the front's objective vectors, the hypervolume frame and history, and
// the three points of the front with their held-out tests. Unknown fields are ignored.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/reports/held_out_data.h"

namespace quadtune::reports {

// The frame the run's hypervolume was measured in.
struct HypervolumeFrame {
  std::string source;
  std::array<double, 2> ideal{}, nadir{};
  std::optional<double> front_hypervolume;  // the reference front's, where known
  std::optional<int> function_id;           // the problem's id in the bbob-biobj export

  bool operator==(const HypervolumeFrame&) const = default;
  // (f - ideal) / (nadir - ideal).
  std::array<double, 2> normalise(const std::array<double, 2>& f) const;
};

struct FrontPointRecord {
  std::string name;  // "best_J", "best_effort", "knee"
  std::array<double, 2> f{};
  std::optional<HeldOut> held_out;
};

struct MultiObjectiveRecord {
  std::vector<std::string> objectives;       // two
  std::vector<std::array<double, 2>> front;  // objective vectors, null read as +infinity
  std::optional<HypervolumeFrame> frame;
  std::optional<double> hypervolume;
  std::vector<std::pair<double, double>> hypervolume_history;  // (evaluations, hypervolume)
  std::vector<FrontPointRecord> points;

  const FrontPointRecord* point(const std::string& name) const;
  // The hypervolume after `evaluations` (0 before the first entry).
  double hypervolume_at(double evaluations) const;
};

// The record's `mo`: nullopt where there is none. Throws std::invalid_argument for a malformed
// one (not two objectives, a front entry without a pair of numbers, a frame whose nadir is not
// above its ideal, a history that is not increasing, a held_out as parse_held_out refuses it),
// which makes the line not a record.
std::optional<MultiObjectiveRecord> parse_multi_objective(const nlohmann::json& record);

}  // namespace quadtune::reports
