#pragma once

// The repeatable `name=value` flags (`--set name=value`, `--option optimizer.key=value`): each
// name at most once, since a second value would replace the first silently.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "quadtune/cli/command.h"
#include "quadtune/problems/model_settings.h"

namespace quadtune::cli {

// The part of "name=value" before its '=' (all of it without one).
inline std::string_view assignment_name(std::string_view assignment) {
  return assignment.substr(0, assignment.find('='));
}

// Throws UsageError when two of `assignments` (the values of `flag`) give the same name.
inline void refuse_repeated_names(const std::vector<std::string>& assignments,
                                  const std::string& flag) {
  std::map<std::string_view, std::string_view> first;
  for (const std::string& assignment : assignments) {
    const auto [earlier, inserted] = first.emplace(assignment_name(assignment), assignment);
    if (!inserted)
      throw UsageError(flag + " " + std::string(earlier->first) + " is given twice ('" +
                       std::string(earlier->second) + "' and '" + assignment + "'): give it once");
  }
}

// The model settings of `--set` assignments, each name at most once.
inline ModelSettings settings_of(const std::vector<std::string>& assignments) {
  refuse_repeated_names(assignments, "--set");
  ModelSettings settings;
  for (const std::string& assignment : assignments) apply_setting_assignment(settings, assignment);
  return settings;
}

}  // namespace quadtune::cli
