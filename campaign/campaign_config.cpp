#include "campaign/campaign_config.h"

#include <set>
#include <stdexcept>

#include "util/join.h"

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

CampaignOptimizer resolve(const std::string& name, std::vector<OptionAssignment> options,
                          const OptimizerRegistry& registry, const std::string& key) {
  try {
    const Optimizer optimizer = registry.make(name, options);
    return {name, std::move(options), optimizer.options()};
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

}  // namespace

CampaignConfig parse_campaign_config(const std::string& text, const OptimizerRegistry& registry,
                                     const ProblemCheck& check_problem) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e99999
    throw std::invalid_argument(std::string("campaign config is not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) throw std::invalid_argument("campaign config must be a JSON object");
  only_keys(doc, "", {"optimizers", "problems", "seeds", "budget", "seed"});
  for (const char* required : {"optimizers", "problems"})
    if (!doc.contains(required)) fail(required, "is missing");

  CampaignConfig config;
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
    CampaignOptimizer resolved = resolve(entry["name"], std::move(options), registry, key);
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
    if (!problems[i].is_string()) fail(key, "must be a string, got " + shown(problems[i]));
    const std::string name = problems[i];
    try {
      check_problem(name);
    } catch (const std::invalid_argument& e) {
      fail(key, std::string("is invalid: ") + e.what());
    }
    if (std::find(config.problems.begin(), config.problems.end(), name) != config.problems.end())
      fail(key, "duplicates problem '" + name + "'");
    config.problems.push_back(name);
  }

  if (doc.contains("seeds")) {
    const nlohmann::json& seeds = doc["seeds"];
    if (seeds.is_array()) {
      if (seeds.empty()) fail("seeds", "must not be an empty list");
      std::set<std::uint64_t> unique;
      for (std::size_t i = 0; i < seeds.size(); ++i) {
        const std::string key = "seeds[" + std::to_string(i) + "]";
        const std::uint64_t s = unsigned_integer(seeds[i], key, 0);
        if (!unique.insert(s).second) fail(key, "duplicates seed " + std::to_string(s));
        config.seed_list.push_back(s);
      }
    } else {
      config.seed_count = unsigned_integer(seeds, "seeds", 1);
      if (config.seed_count > 100000) fail("seeds", "must be at most 100000, got " + shown(seeds));
    }
  }
  if (doc.contains("budget")) {
    config.budget = unsigned_integer(doc["budget"], "budget", 1);
    if (config.budget > kMaxBudget)
      fail("budget",
           "must be at most " + std::to_string(kMaxBudget) + ", got " + shown(doc["budget"]));
  }
  if (doc.contains("seed")) config.seed = unsigned_integer(doc["seed"], "seed", 0);
  // Checked before campaign_cells allocates them.
  const std::size_t repetitions =
      config.seed_list.empty() ? config.seed_count : config.seed_list.size();
  const double cells = static_cast<double>(config.optimizers.size()) *
                       static_cast<double>(config.problems.size()) *
                       static_cast<double>(repetitions);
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
  config.problems = {"step"};
  return config;
}

nlohmann::ordered_json to_json(const CampaignConfig& config) {
  nlohmann::ordered_json optimizers = nlohmann::ordered_json::array();
  for (const CampaignOptimizer& o : config.optimizers)
    optimizers.push_back({{"name", o.name}, {"options", o.resolved_options}});
  nlohmann::ordered_json seeds = config.seed_list.empty()
                                     ? nlohmann::ordered_json(config.seed_count)
                                     : nlohmann::ordered_json(config.seed_list);
  return {{"optimizers", optimizers},
          {"problems", config.problems},
          {"seeds", seeds},
          {"budget", config.budget},
          {"seed", config.seed}};
}

std::vector<CampaignCell> campaign_cells(const CampaignConfig& config) {
  std::vector<CampaignCell> cells;
  const std::size_t repetitions =
      config.seed_list.empty() ? config.seed_count : config.seed_list.size();
  for (std::size_t o = 0; o < config.optimizers.size(); ++o) {
    const std::string identity =
        config.optimizers[o].name + config.optimizers[o].resolved_options.dump();
    for (const std::string& problem : config.problems) {
      for (std::size_t r = 0; r < repetitions; ++r) {
        const std::uint64_t seed =
            config.seed_list.empty() ? hash_text(hash_text(mix(config.seed) ^ r, identity), problem)
                                     : config.seed_list[r];
        cells.push_back({o, problem, r, seed});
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
