#include "quadtune/campaign/campaign_config.h"

#include <set>
#include <stdexcept>

#include "quadtune/problems/multi_objective_names.h"
#include "quadtune/util/join.h"
#include "quadtune/util/json_text.h"

namespace quadtune {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& why) {
  throw std::invalid_argument("campaign config: " + key + " " + why);
}

std::string shown(const nlohmann::json& value) {
  std::string text = value.dump();
  return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

void only_keys(const nlohmann::json& object, const std::string& where,
               const std::vector<std::string>& allowed) {
  for (const auto& [key, value] : object.items())
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      fail(where + key, "is not a known key (known: " + join_names(allowed) + ")");
}

std::uint64_t unsigned_integer(const nlohmann::json& value, const std::string& key,
                               std::uint64_t minimum) {
  if (!value.is_number_integer() ||
      (value.is_number_integer() && !value.is_number_unsigned() && value.get<std::int64_t>() < 0))
    fail(key, "must be a non-negative integer, got " + shown(value));
  const std::uint64_t v = value.get<std::uint64_t>();
  if (v < minimum)
    fail(key, "must be at least " + std::to_string(minimum) + ", got " + shown(value));
  return v;
}

// An option value from JSON as the text set_option parses.
std::string option_text(const nlohmann::json& value, const std::string& key) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean() || value.is_number()) return value.dump();
  fail(key, "must be a number, a string or a boolean, got " + shown(value));
}

// What a JSON value is, in words.
std::string kind_of(const nlohmann::json& value) {
  if (value.is_number()) return "a number";
  if (value.is_boolean()) return "a boolean";
  if (value.is_string()) return "a string";
  return "neither a number, a string nor a boolean";
}

// Each given option's JSON type must be that of its value: a number for a number ("population":
// "40" is refused), a boolean for a boolean, a string (or a boolean, below) for a string (a name).
// `options` are the optimizer's options with their values (defaults or resolved).
void check_option_types(const nlohmann::json& given, const nlohmann::ordered_json& options,
                        const std::string& key) {
  for (const auto& [option, value] : given.items()) {
    const auto found = options.find(option);
    if (found == options.end() || found->is_null()) continue;
    // A boolean may stand for a name: `"restarts": false`, from when restarts was a bool, is
    // the choice's "false", which set_option takes as none, or refuses naming the choices.
    if (value.is_boolean() && found->is_string()) continue;
    if (kind_of(value) != kind_of(*found))
      fail(key + "." + option, "must be " + kind_of(*found) + ", got " + shown(value));
  }
}

// The defaults of the optimizer `name` as the registry lists them, or null for a family's member
// that the registry does not list (nlopt:*); such are checked once made.
nlohmann::ordered_json listed_defaults(const OptimizerRegistry& registry, const std::string& name) {
  const auto defaults = [](const OptimizerInfo& info) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (const OptionDoc& o : info.options) out[o.key] = nlohmann::json::parse(o.default_value);
    return out;
  };
  for (const OptimizerInfo& info : registry.list()) {
    if (info.name == name) return defaults(info);
    for (const OptimizerInfo& member : info.members)
      if (member.name == name) return defaults(member);
  }
  return nullptr;
}

CampaignOptimizer resolve(const std::string& name, std::vector<OptionAssignment> options,
                          const OptimizerRegistry& registry, const std::string& key) {
  try {
    const Optimizer optimizer = registry.make(name, options);
    return {name, std::move(options), optimizer.options(), optimizer.single_objective(),
            optimizer.multi_objective()};
  } catch (const std::invalid_argument& e) {
    fail(key, std::string("is invalid: ") + e.what());
  }
}

// splitmix64 (Steele, Lea & Flood 2014), to derive independent run seeds.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t hash_text(std::uint64_t h, const std::string& text) {
  for (unsigned char c : text) h = mix(h ^ c);
  return mix(h ^ text.size());
}

// `seeds`: a count in [1, 100000] or a non-empty list of distinct run seeds.
void parse_seeds(const nlohmann::json& seeds, const std::string& key, std::size_t& count,
                 std::vector<std::uint64_t>& list) {
  if (seeds.is_array()) {
    if (seeds.empty()) fail(key, "must not be an empty list");
    std::set<std::uint64_t> unique;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const std::string item = key + "[" + std::to_string(i) + "]";
      const std::uint64_t s = unsigned_integer(seeds[i], item, 0);
      if (!unique.insert(s).second) fail(item, "duplicates seed " + std::to_string(s));
      list.push_back(s);
    }
  } else {
    count = unsigned_integer(seeds, key, 1);
    if (count > 100000) fail(key, "must be at most 100000, got " + shown(seeds));
  }
}

std::size_t parse_budget(const nlohmann::json& budget, const std::string& key) {
  const std::uint64_t v = unsigned_integer(budget, key, 1);
  if (v > kMaxBudget)
    fail(key, "must be at most " + std::to_string(kMaxBudget) + ", got " + shown(budget));
  return v;
}

// A `problems` entry: a name, or {"name", "budget", "seeds"} with the last two optional.
std::string parse_problem(const nlohmann::json& entry, const std::string& key,
                          CampaignConfig& config) {
  if (entry.is_string()) return entry.get<std::string>();
  if (!entry.is_object())
    fail(key, "must be a string (a name) or an object {\"name\", \"budget\", \"seeds\"}, got " +
                  shown(entry));
  only_keys(entry, key + ".", {"name", "budget", "seeds"});
  if (!entry.contains("name") || !entry["name"].is_string())
    fail(key + ".name", "must be a string");
  const std::string name = entry["name"].get<std::string>();
  ProblemOverrides overrides;
  if (entry.contains("budget")) overrides.budget = parse_budget(entry["budget"], key + ".budget");
  if (entry.contains("seeds")) {
    std::size_t count = 0;
    parse_seeds(entry["seeds"], key + ".seeds", count, overrides.seed_list);
    if (overrides.seed_list.empty()) overrides.seed_count = count;
  }
  if (overrides.budget || overrides.seed_count || !overrides.seed_list.empty())
    config.problem_overrides[name] = std::move(overrides);
  return name;
}

const ProblemOverrides* overrides_of(const CampaignConfig& config, const std::string& problem) {
  const auto found = config.problem_overrides.find(problem);
  return found == config.problem_overrides.end() ? nullptr : &found->second;
}

}  // namespace

std::size_t problem_budget(const CampaignConfig& config, const std::string& problem) {
  const ProblemOverrides* o = overrides_of(config, problem);
  return o && o->budget ? *o->budget : config.budget;
}

std::size_t problem_repetitions(const CampaignConfig& config, const std::string& problem) {
  const ProblemOverrides* o = overrides_of(config, problem);
  if (o && !o->seed_list.empty()) return o->seed_list.size();
  if (o && o->seed_count) return *o->seed_count;
  return config.seed_list.empty() ? config.seed_count : config.seed_list.size();
}

CampaignConfig parse_campaign_config(const std::string& text, const OptimizerRegistry& registry,
                                     const ProblemCheck& check_problem) {
  const nlohmann::json doc = parse_json_text(text, "campaign config");
  if (!doc.is_object()) throw std::invalid_argument("campaign config must be a JSON object");
  only_keys(doc, "", {"name", "optimizers", "problems", "seeds", "budget", "seed"});
  for (const char* required : {"optimizers", "problems"})
    if (!doc.contains(required)) fail(required, "is missing");

  CampaignConfig config;
  if (doc.contains("name")) {
    if (!doc["name"].is_string()) fail("name", "must be a string, got " + shown(doc["name"]));
    config.name = doc["name"].get<std::string>();
  }
  const nlohmann::json& optimizers = doc["optimizers"];
  if (!optimizers.is_array() || optimizers.empty())
    fail("optimizers", "must be a non-empty list, got " + shown(optimizers));
  std::set<std::string> seen_optimizers;
  for (std::size_t i = 0; i < optimizers.size(); ++i) {
    const std::string key = "optimizers[" + std::to_string(i) + "]";
    const nlohmann::json& entry = optimizers[i];
    if (!entry.is_object())
      fail(key, "must be an object {\"name\", \"options\"}, got " + shown(entry));
    only_keys(entry, key + ".", {"name", "options"});
    if (!entry.contains("name") || !entry["name"].is_string())
      fail(key + ".name", "must be a string");
    std::vector<OptionAssignment> options;
    if (entry.contains("options")) {
      if (!entry["options"].is_object())
        fail(key + ".options", "must be an object, got " + shown(entry["options"]));
      for (const auto& [option, value] : entry["options"].items())
        options.emplace_back(option, option_text(value, key + ".options." + option));
    }
    // The types before the values, so that a name given as a number is told as such.
    if (entry.contains("options"))
      if (const nlohmann::ordered_json defaults = listed_defaults(registry, entry["name"]);
          defaults.is_object())
        check_option_types(entry["options"], defaults, key + ".options");
    CampaignOptimizer resolved = resolve(entry["name"], std::move(options), registry, key);
    if (entry.contains("options"))
      check_option_types(entry["options"], resolved.resolved_options, key + ".options");
    const std::string identity = resolved.name + resolved.resolved_options.dump();
    if (!seen_optimizers.insert(identity).second)
      fail(key, "duplicates an earlier optimizer with the same options: every cell would repeat");
    config.optimizers.push_back(std::move(resolved));
  }

  const nlohmann::json& problems = doc["problems"];
  if (!problems.is_array() || problems.empty())
    fail("problems", "must be a non-empty list of names, got " + shown(problems));
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const std::string key = "problems[" + std::to_string(i) + "]";
    const std::string name = parse_problem(problems[i], key, config);
    try {
      check_problem(name);
    } catch (const std::invalid_argument& e) {
      fail(key, std::string("is invalid: ") + e.what());
    }
    if (std::find(config.problems.begin(), config.problems.end(), name) != config.problems.end())
      fail(key, "duplicates problem '" + name + "'");
    config.problems.push_back(name);
  }

  // Every optimizer must solve every problem's kind, or each such cell would fail.
  for (std::size_t i = 0; i < config.optimizers.size(); ++i)
    for (const std::string& problem : config.problems) {
      const CampaignOptimizer& o = config.optimizers[i];
      const bool multi = is_multi_objective_problem_name(problem);
      if (multi && !o.multi_objective)
        fail("optimizers[" + std::to_string(i) + "]",
             "'" + o.name + "' is single-objective, but problem '" + problem +
                 "' is multi-objective (scalarised:" + o.name + " runs it on weighted ones)");
      if (!multi && !o.single_objective)
        fail(
            "optimizers[" + std::to_string(i) + "]",
            "'" + o.name + "' is multi-objective, but problem '" + problem + "' has one objective");
    }

  if (doc.contains("seeds"))
    parse_seeds(doc["seeds"], "seeds", config.seed_count, config.seed_list);
  if (doc.contains("budget")) config.budget = parse_budget(doc["budget"], "budget");
  if (doc.contains("seed")) config.seed = unsigned_integer(doc["seed"], "seed", 0);
  // Checked before campaign_cells allocates them.
  double cells = 0.0;
  for (const std::string& problem : config.problems)
    cells += static_cast<double>(config.optimizers.size()) *
             static_cast<double>(problem_repetitions(config, problem));
  if (cells > static_cast<double>(kMaxCells))
    throw std::invalid_argument("campaign config: optimizers x problems x seeds is " +
                                std::to_string(static_cast<unsigned long long>(cells)) +
                                " cells, more than the " + std::to_string(kMaxCells) + " allowed");
  return config;
}

CampaignConfig default_campaign_config(const OptimizerRegistry& registry) {
  CampaignConfig config;
  for (const char* name :
       {"fpa", "fpa-yang", "ga", "pso", "bat", "random", "nlopt:LN_BOBYQA", "nlopt:LN_SBPLX",
        "nlopt:GN_CRS2_LM", "ceres", "cmaes", "lshade", "pagmo:de", "pagmo:sade"}) {
    try {
      config.optimizers.push_back({name, {}, registry.make(name).options()});
    } catch (const std::invalid_argument&) {
      // Not in this build (QUADTUNE_WITH_NLOPT, QUADTUNE_WITH_CERES or QUADTUNE_WITH_PAGMO off).
    }
  }
  config.problems = {"step", kDefaultRobustProblem};
  // robust:step+climb flies 32 flights per evaluation: a smaller budget keeps the main job
  // within its five minutes; ten seeds, so that a rank-sum test can separate two optimizers
  // (with 3 seeds its smallest two-sided p is 0.1).
  config.problem_overrides[kDefaultRobustProblem] = {kDefaultRobustBudget, kDefaultRobustSeeds, {}};
  return config;
}

nlohmann::ordered_json to_json(const CampaignConfig& config) {
  nlohmann::ordered_json optimizers = nlohmann::ordered_json::array();
  for (const CampaignOptimizer& o : config.optimizers)
    optimizers.push_back({{"name", o.name}, {"options", o.resolved_options}});
  nlohmann::ordered_json seeds = config.seed_list.empty()
                                     ? nlohmann::ordered_json(config.seed_count)
                                     : nlohmann::ordered_json(config.seed_list);
  nlohmann::ordered_json problems = nlohmann::ordered_json::array();
  for (const std::string& name : config.problems) {
    const ProblemOverrides* o = overrides_of(config, name);
    if (!o) {
      problems.push_back(name);
      continue;
    }
    nlohmann::ordered_json entry = {{"name", name}};
    if (o->budget) entry["budget"] = *o->budget;
    if (!o->seed_list.empty())
      entry["seeds"] = o->seed_list;
    else if (o->seed_count)
      entry["seeds"] = *o->seed_count;
    problems.push_back(entry);
  }
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  // Written only when given, so that a campaign of an older config resumes with it unchanged.
  if (!config.name.empty()) out["name"] = config.name;
  out["optimizers"] = optimizers;
  out["problems"] = problems;
  out["seeds"] = seeds;
  out["budget"] = config.budget;
  out["seed"] = config.seed;
  return out;
}

std::vector<CampaignCell> campaign_cells(const CampaignConfig& config) {
  std::vector<CampaignCell> cells;
  for (std::size_t o = 0; o < config.optimizers.size(); ++o) {
    const std::string identity =
        config.optimizers[o].name + config.optimizers[o].resolved_options.dump();
    for (const std::string& problem : config.problems) {
      const ProblemOverrides* overrides = overrides_of(config, problem);
      // The problem's own seeds if it has any, else the campaign's.
      const bool own_seeds = overrides && (overrides->seed_count || !overrides->seed_list.empty());
      const std::vector<std::uint64_t>& list = own_seeds ? overrides->seed_list : config.seed_list;
      const std::size_t repetitions = problem_repetitions(config, problem);
      const std::size_t budget = problem_budget(config, problem);
      for (std::size_t r = 0; r < repetitions; ++r) {
        const std::uint64_t seed =
            list.empty() ? hash_text(hash_text(mix(config.seed) ^ r, identity), problem) : list[r];
        cells.push_back({o, problem, r, seed, budget});
      }
    }
  }
  return cells;
}

std::string cell_key(const CampaignConfig& config, const CampaignCell& cell) {
  const CampaignOptimizer& o = config.optimizers[cell.optimizer];
  return o.name + "|" + nlohmann::json(o.resolved_options).dump() + "|" + cell.problem + "|" +
         std::to_string(cell.seed);
}

}  // namespace quadtune
