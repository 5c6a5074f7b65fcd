#pragma once

// Every setting of the benchmark model in one place: the plant, the controller, the search box and
// the fitness. Each [resolved] choice of docs/model.md is a named setting with the document's value
// as its default, settable by name (`--set name=value` on the command line).

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/controllers/decentralized_pid.h"
#include "quadtune/controllers/gains.h"
#include "quadtune/plant/closed_loop.h"

namespace quadtune {

struct ModelSettings {
  PlantSettings plant;
  PidSettings pid;
  GainBox box;
  // docs/model.md section 7: a diverged run scores penalty + (T - t_f) / T.
  double divergence_penalty = 1e3;
  // docs/model.md section 9.6: the fitness is J + effort_weight * effort.
  double effort_weight = 0.0;

  bool operator==(const ModelSettings&) const = default;
};

struct SettingInfo {
  std::string name;
  std::string description;  // with the unit
};

// The names and descriptions of all settings, in a stable order.
const std::vector<SettingInfo>& setting_infos();

// Sets one setting from text. Throws std::invalid_argument with a one-line message for an unknown
// name or a bad value.
void set_setting(ModelSettings& settings, std::string_view name, std::string_view value);

// Parses "name=value" and applies it.
void apply_setting_assignment(ModelSettings& settings, std::string_view assignment);

// Every setting by name, for provenance (bench context, result records).
nlohmann::json to_json(const ModelSettings& settings);

// An empty string when each setting's value is in its range, or a one-line reason why not.
// set_setting checks this after every assignment.
std::string validate_values(const ModelSettings& settings);

// An empty string when the settings are usable together, or a one-line reason why not: the
// value ranges, and what depends on several settings (docs/model.md section 9.1-9.2: the lagged
// rotor model and motor_tau, control periods and delays in whole dt steps), which is checked once
// all are set, so that their order on the command line does not matter.
std::string validate(const ModelSettings& settings);

}  // namespace quadtune
