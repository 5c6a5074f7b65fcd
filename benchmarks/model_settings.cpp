#include "benchmarks/model_settings.h"
#include "util/join.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace quadtune {
namespace {

struct Setting {
  SettingInfo info;
  std::function<void(ModelSettings&, std::string_view)> set;
  std::function<nlohmann::json(const ModelSettings&)> get;
};

double parse_number(std::string_view name, std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    throw std::invalid_argument("setting " + std::string(name) + ": '" + std::string(text) +
                                "' is not a number");
  if (!std::isfinite(value))
    throw std::invalid_argument("setting " + std::string(name) + " must be finite");
  return value;
}

template <class Access>
Setting number(const char* name, const char* description, Access access) {
  return {{name, description},
          [name, access](ModelSettings& s, std::string_view text) {
            access(s) = parse_number(name, text);
          },
          [access](const ModelSettings& s) { return nlohmann::json(access(s)); }};
}

template <class Access>
Setting flag(const char* name, const char* description, Access access) {
  return {{name, description},
          [name, access](ModelSettings& s, std::string_view text) {
            if (text == "true" || text == "on" || text == "1")
              access(s) = true;
            else if (text == "false" || text == "off" || text == "0")
              access(s) = false;
            else
              throw std::invalid_argument("setting " + std::string(name) +
                                          " must be true or false, got '" + std::string(text) +
                                          "'");
          },
          [access](const ModelSettings& s) { return nlohmann::json(access(s)); }};
}

const char* rotor_model_name(RotorModel m) {
  return m == RotorModel::kIdeal ? "ideal" : "saturated";
}

const std::vector<Setting>& settings_table() {
  static const std::vector<Setting> table = {
      number(
          "Ixx", "roll inertia, kg m^2", [](auto& s) -> auto& { return s.plant.parameters.Ixx; }),
      number(
          "Iyy", "pitch inertia, kg m^2", [](auto& s) -> auto& { return s.plant.parameters.Iyy; }),
      number(
          "Izz", "yaw inertia, kg m^2", [](auto& s) -> auto& { return s.plant.parameters.Izz; }),
      number(
          "Jr", "rotor inertia, kg m^2", [](auto& s) -> auto& { return s.plant.parameters.Jr; }),
      number(
          "arm_length", "l, m", [](auto& s) -> auto& { return s.plant.parameters.arm_length; }),
      number(
          "thrust_factor", "b, N s^2",
          [](auto& s) -> auto& { return s.plant.parameters.thrust_factor; }),
      number(
          "drag_factor", "d, N m s^2",
          [](auto& s) -> auto& { return s.plant.parameters.drag_factor; }),
      number(
          "mass", "m, kg [resolved: OS4's 0.65]",
          [](auto& s) -> auto& { return s.plant.parameters.mass; }),
      number(
          "gravity", "g, m/s^2", [](auto& s) -> auto& { return s.plant.parameters.gravity; }),
      number(
          "max_rotor_speed", "W_max, rad/s, saturated rotor model only [resolved]",
          [](auto& s) -> auto& { return s.plant.parameters.max_rotor_speed; }),
      {{"rotor_model", "ideal or saturated [resolved: ideal]"},
       [](ModelSettings& s, std::string_view text) {
         if (text == "ideal")
           s.plant.rotor_model = RotorModel::kIdeal;
         else if (text == "saturated")
           s.plant.rotor_model = RotorModel::kSaturated;
         else
           throw std::invalid_argument("setting rotor_model must be ideal or saturated, got '" +
                                       std::string(text) + "'");
       },
       [](const ModelSettings& s) {
         return nlohmann::json(rotor_model_name(s.plant.rotor_model));
       }},
      number(
          "prefilter_pole", "pole of the reference prefilter, rad/s",
          [](auto& s) -> auto& { return s.plant.prefilter.pole; }),
      number(
          "prefilter_dc_gain", "DC gain of the prefilter [resolved: 1, the paper prints 1e-10]",
          [](auto& s) -> auto& { return s.plant.prefilter.dc_gain; }),
      number(
          "dt", "RK4 step, s", [](auto& s) -> auto& { return s.plant.dt; }),
      number(
          "divergence_angle", "|phi| or |theta| beyond which a run diverges, rad",
          [](auto& s) -> auto& { return s.plant.divergence_angle; }),
      number(
          "tilt_limit", "bound on phi_d and theta_d, rad [resolved: pi/4]",
          [](auto& s) -> auto& { return s.pid.tilt_limit; }),
      flag(
          "gravity_compensation", "u1 = m (g + Uz) / (cos phi cos theta) [resolved: true]",
          [](auto& s) -> auto& { return s.pid.gravity_compensation; }),
      number(
          "kp_max", "upper bound of every Kp in the search box [resolved: 40]",
          [](auto& s) -> auto& { return s.box.kp_max; }),
      number(
          "ki_max", "upper bound of every Ki in the search box [resolved: 10]",
          [](auto& s) -> auto& { return s.box.ki_max; }),
      number(
          "kd_max", "upper bound of every Kd in the search box [resolved: 20]",
          [](auto& s) -> auto& { return s.box.kd_max; }),
      number(
          "divergence_penalty", "J of a diverged run is this + (T - t_f) / T",
          [](auto& s) -> auto& { return s.divergence_penalty; }),
  };
  return table;
}

}  // namespace

const std::vector<SettingInfo>& setting_infos() {
  static const std::vector<SettingInfo> infos = [] {
    std::vector<SettingInfo> all;
    for (const Setting& s : settings_table()) all.push_back(s.info);
    return all;
  }();
  return infos;
}

void set_setting(ModelSettings& settings, std::string_view name, std::string_view value) {
  for (const Setting& s : settings_table()) {
    if (s.info.name != name) continue;
    ModelSettings candidate = settings;
    s.set(candidate, value);
    if (const std::string error = validate(candidate); !error.empty())
      throw std::invalid_argument(error);
    settings = candidate;
    return;
  }
  const std::string valid =
      join_names(settings_table(), [](const Setting& s) { return s.info.name; });
  throw std::invalid_argument("unknown setting '" + std::string(name) + "' (valid: " + valid + ")");
}

void apply_setting_assignment(ModelSettings& settings, std::string_view assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw std::invalid_argument("expected name=value, got '" + std::string(assignment) + "'");
  set_setting(settings, assignment.substr(0, eq), assignment.substr(eq + 1));
}

nlohmann::json to_json(const ModelSettings& settings) {
  nlohmann::json out = nlohmann::json::object();
  for (const Setting& s : settings_table()) out[s.info.name] = s.get(settings);
  return out;
}

std::string validate(const ModelSettings& s) {
  const QuadrotorParameters& p = s.plant.parameters;
  const std::pair<const char*, double> positives[] = {
      {"Ixx", p.Ixx},
      {"Iyy", p.Iyy},
      {"Izz", p.Izz},
      {"arm_length", p.arm_length},
      {"thrust_factor", p.thrust_factor},
      {"drag_factor", p.drag_factor},
      {"mass", p.mass},
      {"gravity", p.gravity},
      {"max_rotor_speed", p.max_rotor_speed},
      {"prefilter_pole", s.plant.prefilter.pole},
      {"dt", s.plant.dt},
      {"divergence_angle", s.plant.divergence_angle},
      {"kp_max", s.box.kp_max},
      {"ki_max", s.box.ki_max},
      {"kd_max", s.box.kd_max},
      {"divergence_penalty", s.divergence_penalty}};
  for (const auto& [name, value] : positives)
    if (!(value > 0.0) || !std::isfinite(value))
      return std::string("setting ") + name + " must be a positive number";
  if (!(p.Jr >= 0.0)) return "setting Jr must not be negative";
  if (!(s.pid.tilt_limit > 0.0 && s.pid.tilt_limit < 1.5707963267948966))
    return "setting tilt_limit must lie in (0, pi/2)";
  return "";
}

}  // namespace quadtune
