#pragma once

// Every setting of the benchmark model in one place: the plant, the controller, the search box and
// the fitness. Each [resolved] choice of MODEL.md is a named setting with the document's value as
// its default, settable by name (`--set name=value` on the command line).

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "controllers/decentralized_pid.h"
#include "controllers/gains.h"
#include "plant/closed_loop.h"

namespace quadtune {

struct ModelSettings {
  PlantSettings plant;
  PidSettings pid;
  GainBox box;
  // MODEL.md section 7: a diverged run scores penalty + (T - t_f) / T.
  double divergence_penalty = 1e3;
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

// An empty string when the settings are usable, or a one-line reason why not.
std::string validate(const ModelSettings& settings);

}  // namespace quadtune
