#include "quadtune/problems/model_settings.h"
#include "quadtune/problems/flight_conditions.h"
#include "quadtune/util/closest_name.h"
#include "quadtune/util/join.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>

namespace quadtune {
namespace {

struct Setting {
  SettingInfo info;
  std::function<void(ModelSettings&, std::string_view)> set;
  std::function<nlohmann::json(const ModelSettings&)> get;
};

std::string format_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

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

// A setting that takes one of a few names: `names[i]` is `values[i]`.
template <class Value, std::size_t N, class Access>
Setting choice(const char* name, const char* description, const char* const (&names)[N],
               const Value (&values)[N], Access access) {
  return {{name, description},
          [name, &names, &values, access](ModelSettings& s, std::string_view text) {
            for (std::size_t i = 0; i < N; ++i)
              if (text == names[i]) {
                access(s) = values[i];
                return;
              }
            std::string valid;
            for (std::size_t i = 0; i < N; ++i)
              valid += std::string(i == 0 ? "" : i + 1 == N ? " or " : ", ") + names[i];
            throw std::invalid_argument("setting " + std::string(name) + " must be " + valid +
                                        ", got '" + std::string(text) + "'");
          },
          [&names, &values, access](const ModelSettings& s) {
            for (std::size_t i = 0; i < N; ++i)
              if (access(s) == values[i]) return nlohmann::json(names[i]);
            return nlohmann::json(nullptr);
          }};
}

constexpr const char* kRotorModelNames[] = {"ideal", "saturated", "lagged"};
constexpr RotorModel kRotorModels[] = {RotorModel::kIdeal, RotorModel::kSaturated,
                                       RotorModel::kLagged};
constexpr const char* kTurbulenceNames[] = {"none", "light", "moderate"};
constexpr Turbulence kTurbulences[] = {Turbulence::kNone, Turbulence::kLight,
                                       Turbulence::kModerate};

// A whole number >= 0, such as a seed.
Setting seed(const char* name, const char* description, std::uint64_t RealismSettings::*member) {
  return {{name, description},
          [name, member](ModelSettings& s, std::string_view text) {
            std::uint64_t value = 0;
            const auto [end, error] =
                std::from_chars(text.data(), text.data() + text.size(), value);
            if (text.empty() || error != std::errc() || end != text.data() + text.size())
              throw std::invalid_argument("setting " + std::string(name) +
                                          " must be a whole number >= 0, got '" +
                                          std::string(text) + "'");
            s.plant.realism.*member = value;
          },
          [member](const ModelSettings& s) { return nlohmann::json(s.plant.realism.*member); }};
}

// A number of docs/model.md section 9.
Setting realism(const char* name, const char* description, double RealismSettings::*member) {
  return number(
      name, description, [member](auto& s) -> auto& { return s.plant.realism.*member; });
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
          "max_rotor_speed",
          "W_max, rad/s, saturated and lagged rotor models, saturation [resolved]",
          [](auto& s) -> auto& { return s.plant.parameters.max_rotor_speed; }),
      choice(
          "rotor_model",
          "ideal, saturated or lagged (9.1: needs motor_tau > 0, which implies it) "
          "[resolved: ideal]",
          kRotorModelNames, kRotorModels, [](auto& s) -> auto& { return s.plant.rotor_model; }),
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
      // docs/model.md section 9: flight realism; every default keeps sections 1-8 exact.
      realism("motor_tau", "9.1 rotor speed lag, s; > 0 makes the rotors lagged (0 = none)",
              &RealismSettings::motor_tau),
      realism("control_rate",
              "9.2 sampled-data controller rate, Hz, a whole number of dt steps per period "
              "(0 = continuous)",
              &RealismSettings::control_rate),
      realism("control_delay",
              "9.2 delay of each command, s, a whole number of dt steps (needs control_rate)",
              &RealismSettings::control_delay),
      realism("noise_position", "9.3 measurement noise std of x, y, z, m",
              &RealismSettings::noise_position),
      realism("noise_velocity", "9.3 measurement noise std of x', y', z', m/s",
              &RealismSettings::noise_velocity),
      realism("noise_angle", "9.3 measurement noise std of phi, theta, psi, rad",
              &RealismSettings::noise_angle),
      realism("noise_rate", "9.3 measurement noise std of phi', theta', psi', rad/s",
              &RealismSettings::noise_rate),
      seed("disturbance_seed", "9.3-9.4 seed of the noise and turbulence sequences",
           &RealismSettings::disturbance_seed),
      realism("drag", "9.4 linear drag against the air, N s/m (suggested 0.15)",
              &RealismSettings::drag),
      realism("wind_speed", "9.4 mean horizontal wind, m/s", &RealismSettings::wind_speed),
      realism("wind_direction", "9.4 the mean wind blows along (cos, sin, 0) of this, rad",
              &RealismSettings::wind_direction),
      choice(
          "turbulence", "9.4 Dryden turbulence (MIL-F-8785C): none, light or moderate",
          kTurbulenceNames, kTurbulences,
          [](auto& s) -> auto& { return s.plant.realism.turbulence; }),
      realism("mass_scale", "9.5 the plant's m is the nominal one times this",
              &RealismSettings::mass_scale),
      realism("Ixx_scale", "9.5 the plant's Ixx is the nominal one times this",
              &RealismSettings::Ixx_scale),
      realism("Iyy_scale", "9.5 the plant's Iyy is the nominal one times this",
              &RealismSettings::Iyy_scale),
      realism("Izz_scale", "9.5 the plant's Izz is the nominal one times this",
              &RealismSettings::Izz_scale),
      realism("thrust_scale", "9.5 the plant's b is the nominal one times this",
              &RealismSettings::thrust_scale),
      realism("torque_scale", "9.5 the plant's d is the nominal one times this",
              &RealismSettings::torque_scale),
      number(
          "effort_weight", "9.6 the fitness is J + this * effort (0 = J alone)",
          [](auto& s) -> auto& { return s.effort_weight; }),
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
    if (const std::string error = validate_values(candidate); !error.empty())
      throw std::invalid_argument(error);
    settings = candidate;
    return;
  }
  std::vector<std::string> names;
  for (const Setting& s : settings_table()) names.push_back(s.info.name);
  throw std::invalid_argument("unknown setting '" + std::string(name) + "'" +
                              did_you_mean(name, names) + " (valid: " + join_names(names) + ")");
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

namespace {

// A setting's range of values, with its unit for the message.
struct Range {
  const char* name;
  double value;
  double low, high;
  bool low_open, high_open;  // (low, ...] rather than [low, ...]; [..., high) rather than ]
  const char* unit;          // as `quadtune list` writes it; "" for a pure number
  const char* unit_words;    // the unit in words, for the message; "" for a pure number
  // A unit a user may have meant, and how many of this unit one of it is: 25 for a
  // motor_tau of 25 ms is 0.025 s.
  const char* other_unit = "";
  double other_factor = 0.0;
  const char* interval = "";  // the interval in words, "(0, pi/2)", where numbers would round
};

bool in_range(const Range& r, double v) {
  return (r.low_open ? v > r.low : v >= r.low) && (r.high_open ? v < r.high : v <= r.high);
}

// "setting motor_tau must be a number in [0, 1] s, got 25: its unit is seconds (25 ms would be
// 0.025)". A value below a lower bound of 0 is "must not be negative", and a non-positive value
// where the bound is above 0 "must be positive".
std::string out_of_range(const Range& r) {
  const std::string interval = *r.interval
                                   ? r.interval
                                   : std::string(r.low_open ? "(" : "[") + format_number(r.low) +
                                         ", " + format_number(r.high) + (r.high_open ? ")" : "]");
  const std::string unit = *r.unit ? std::string(" ") + r.unit : "";
  const std::string got = ", got " + format_number(r.value);
  std::string message;
  if (r.low == 0.0 && !r.low_open && r.value < 0.0)
    message = std::string("setting ") + r.name + " must not be negative: a number in " + interval +
              unit + got;
  else if (r.low > 0.0 && !(r.value > 0.0))
    message = std::string("setting ") + r.name + " must be positive: a number in " + interval +
              unit + got;
  else
    message = std::string("setting ") + r.name + " must be a number in " + interval + unit + got;
  if (*r.unit_words) message += std::string(": its unit is ") + r.unit_words;
  if (*r.other_unit && in_range(r, r.value * r.other_factor))
    message += " (" + format_number(r.value) + " " + r.other_unit + " would be " +
               format_number(r.value * r.other_factor) + unit + ")";
  return message;
}

constexpr double kPi = 3.141592653589793;

}  // namespace

std::string validate_values(const ModelSettings& s) {
  const QuadrotorParameters& p = s.plant.parameters;
  const RealismSettings& r = s.plant.realism;
  // Each from a nano quadrotor to a heavy multirotor and the weather it could fly in, with room
  // to spare; beyond them a value is a slip of the unit (a motor_tau of 25 meant in ms), and some
  // would overflow a flight's squared errors (gravity = 1e300 gave J = inf with no divergence).
  // The bounds of mass (10 t) and gravity (100 m/s^2) are wider than the rest: both are pinned
  // by the command line's contract tests. docs/cli.md lists them (a test compares).
  constexpr double kMs = 1e-3, kMm = 1e-3, kDegree = kPi / 180, kRpm = 2 * kPi / 60;
  const Range ranges[] = {
      {"Ixx", p.Ixx, 0, 1e3, true, false, "kg m^2", ""},
      {"Iyy", p.Iyy, 0, 1e3, true, false, "kg m^2", ""},
      {"Izz", p.Izz, 0, 1e3, true, false, "kg m^2", ""},
      {"Jr", p.Jr, 0, 10, false, false, "kg m^2", ""},
      {"arm_length", p.arm_length, 0, 10, true, false, "m", "metres", "mm", kMm},
      {"thrust_factor", p.thrust_factor, 0, 1, true, false, "N s^2", ""},
      {"drag_factor", p.drag_factor, 0, 1, true, false, "N m s^2", ""},
      {"mass", p.mass, 0, 1e4, true, false, "kg", "kilograms", "g", 1e-3},
      {"gravity", p.gravity, 0, 100, true, false, "m/s^2", ""},
      {"max_rotor_speed", p.max_rotor_speed, 0, 5000, true, false, "rad/s", "radians per second",
       "rpm", kRpm},
      {"prefilter_pole", s.plant.prefilter.pole, 0, 1000, true, false, "rad/s", ""},
      {"prefilter_dc_gain", s.plant.prefilter.dc_gain, 0, 10, true, false, "", ""},
      {"dt", s.plant.dt, 0, 0.1, true, false, "s", "seconds", "ms", kMs},
      {"divergence_angle", s.plant.divergence_angle, 0, kPi, true, false, "rad", "radians",
       "degrees", kDegree, "(0, pi]"},
      {"tilt_limit", s.pid.tilt_limit, 0, kPi / 2, true, true, "rad", "radians", "degrees", kDegree,
       "(0, pi/2)"},
      {"kp_max", s.box.kp_max, 0, 1e4, true, false, "", ""},
      {"ki_max", s.box.ki_max, 0, 1e4, true, false, "", ""},
      {"kd_max", s.box.kd_max, 0, 1e4, true, false, "", ""},
      {"divergence_penalty", s.divergence_penalty, 0, 1e12, true, false, "", ""},
      {"motor_tau", r.motor_tau, 0, 1, false, false, "s", "seconds", "ms", kMs},
      {"control_rate", r.control_rate, 0, 1e4, false, false, "Hz", "hertz"},
      {"control_delay", r.control_delay, 0, 1, false, false, "s", "seconds", "ms", kMs},
      {"noise_position", r.noise_position, 0, 10, false, false, "m", "metres", "mm", kMm},
      {"noise_velocity", r.noise_velocity, 0, 10, false, false, "m/s", ""},
      {"noise_angle", r.noise_angle, 0, 0.5, false, false, "rad", "radians", "degrees", kDegree},
      {"noise_rate", r.noise_rate, 0, 10, false, false, "rad/s", "radians per second", "degrees/s",
       kDegree},
      {"drag", r.drag, 0, 100, false, false, "N s/m", ""},
      {"wind_speed", r.wind_speed, 0, 30, false, false, "m/s", "metres per second", "km/h",
       1 / 3.6},
      {"wind_direction", r.wind_direction, -2 * kPi, 2 * kPi, false, false, "rad", "radians",
       "degrees", kDegree, "[-2 pi, 2 pi]"},
      {"mass_scale", r.mass_scale, 0.1, 10, false, false, "", ""},
      {"Ixx_scale", r.Ixx_scale, 0.1, 10, false, false, "", ""},
      {"Iyy_scale", r.Iyy_scale, 0.1, 10, false, false, "", ""},
      {"Izz_scale", r.Izz_scale, 0.1, 10, false, false, "", ""},
      {"thrust_scale", r.thrust_scale, 0.1, 10, false, false, "", ""},
      {"torque_scale", r.torque_scale, 0.1, 10, false, false, "", ""},
      {"effort_weight", s.effort_weight, 0, 1000, false, false, "", ""},
  };
  for (const Range& range : ranges)
    if (!in_range(range, range.value)) return out_of_range(range);
  return "";
}

std::string validate(const ModelSettings& s) {
  if (std::string error = validate_values(s); !error.empty()) return error;
  const RealismSettings& r = s.plant.realism;
  const double dt = s.plant.dt;
  if (s.plant.rotor_model == RotorModel::kLagged && !(r.motor_tau > 0.0))
    return "setting rotor_model=lagged needs motor_tau > 0 (docs/model.md section 9.1)";
  if (r.motor_tau > 0.0 && r.motor_tau < dt)
    return "setting motor_tau = " + format_number(r.motor_tau) +
           " s is below dt = " + format_number(dt) + " s, where RK4 is unstable";
  if (r.control_delay > 0.0 && !(r.control_rate > 0.0))
    return "setting control_delay needs a control_rate (docs/model.md section 9.2)";
  if (r.control_rate > 0.0) {
    const std::optional<long> period = whole_steps(1.0 / r.control_rate, dt);
    if (!period || *period < 1)
      return "setting control_rate = " + format_number(r.control_rate) +
             " Hz: its period is not a whole number of dt = " + format_number(dt) + " s steps";
    if (!whole_steps(r.control_delay, dt))
      return "setting control_delay = " + format_number(r.control_delay) +
             " s is not a whole number of dt = " + format_number(dt) + " s steps";
  }
  // A setting that the others leave without effect would be ignored silently (docs/model.md
  // section 9.1, 9.3-9.4).
  if (s.plant.rotor_model == RotorModel::kSaturated && r.motor_tau > 0.0)
    return "setting rotor_model=saturated has no effect with motor_tau > 0, which makes the "
           "rotors lagged (and lagged rotors saturate too)";
  if (!(r.drag > 0.0) && (r.wind_speed > 0.0 || r.turbulence != Turbulence::kNone))
    return std::string("setting ") + (r.wind_speed > 0.0 ? "wind_speed" : "turbulence") +
           " has no effect without drag: the air acts on the vehicle through the drag (set "
           "drag, in N s/m; 0.15 suits this vehicle)";
  if (r.wind_direction != 0.0 && !(r.wind_speed > 0.0) && r.turbulence == Turbulence::kNone)
    return "setting wind_direction has no effect without wind_speed or turbulence";
  if (r.disturbance_seed != RealismSettings{}.disturbance_seed && !r.has_noise() &&
      r.turbulence == Turbulence::kNone)
    return "setting disturbance_seed has no effect without measurement noise or turbulence, "
           "whose draws it seeds";
  return "";
}

}  // namespace quadtune
