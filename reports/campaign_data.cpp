#include "quadtune/reports/campaign_data.h"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "quadtune/util/file_text.h"
#include "quadtune/util/json_text.h"

namespace quadtune::reports {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path, const std::string& what) {
  std::optional<std::string> text = read_file_text(path);
  if (!text) throw std::invalid_argument("cannot read " + what + " " + path.string());
  return std::move(*text);
}

std::string string_or_empty(const nlohmann::json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// One optimizer of the config: its name and resolved options, and the label the report uses.
struct ConfiguredOptimizer {
  std::string name;
  nlohmann::json options;
  std::string label;
};

std::vector<ConfiguredOptimizer> configured_optimizers(const nlohmann::json& config) {
  std::vector<ConfiguredOptimizer> out;
  const auto it = config.find("optimizers");
  if (it == config.end() || !it->is_array()) return out;
  std::map<std::string, int> occurrences;
  for (const nlohmann::json& entry : *it) {
    if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string()) continue;
    ConfiguredOptimizer o;
    o.name = entry["name"].get<std::string>();
    o.options = entry.value("options", nlohmann::json::object());
    // The same optimizer with other options gets its occurrence number, e.g. "pso (2)".
    const int n = ++occurrences[o.name];
    o.label = n == 1 ? o.name : o.name + " (" + std::to_string(n) + ")";
    out.push_back(std::move(o));
  }
  return out;
}

double number(const nlohmann::json& record, const char* key) {
  const nlohmann::json& v = record.at(key);
  if (!v.is_number()) throw std::invalid_argument(std::string("'") + key + "' is not a number");
  return v.get<double>();
}

// A non-negative finite number of a cost object, 0 where absent.
double cost_number(const nlohmann::json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end()) return 0.0;
  if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0)
    throw std::invalid_argument(std::string("'cost' ") + key + " is not a non-negative number");
  return it->get<double>();
}

std::optional<RecordCost> parse_cost(const nlohmann::json& record) {
  const auto it = record.find("cost");
  if (it == record.end() || it->is_null()) return std::nullopt;
  if (!it->is_object() || !it->contains("optimizer_cpu_s"))
    throw std::invalid_argument("'cost' has no optimizer_cpu_s");
  RecordCost c;
  c.optimizer_cpu_s = cost_number(*it, "optimizer_cpu_s");
  if (const auto calls = it->find("calls"); calls != it->end()) {
    if (!calls->is_object()) throw std::invalid_argument("'cost' calls is not an object");
    c.objective = cost_number(*calls, "objective");
    c.batch_points = cost_number(*calls, "batch_points");
    c.batch_calls = cost_number(*calls, "batch");
    c.residuals = cost_number(*calls, "residuals");
    c.residual_jacobian = cost_number(*calls, "residual_jacobian");
    c.gradient = cost_number(*calls, "gradient");
    if (const auto repeated = calls->find("repeated"); repeated != calls->end()) {
      if (!repeated->is_object()) throw std::invalid_argument("'cost' repeated is not an object");
      c.repeated_objective = cost_number(*repeated, "objective");
      c.repeated_batch_points = cost_number(*repeated, "batch_points");
      if (c.repeated_objective > c.objective || c.repeated_batch_points > c.batch_points)
        throw std::invalid_argument("'cost' repeats more points than its calls evaluated");
    }
  }
  return c;
}

// Parses one record; throws for a line that is not one.
RunRecord parse_record(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("not a JSON object");
  RunRecord r;
  r.optimizer = j.at("optimizer").get<std::string>();
  r.problem = j.at("problem").get<std::string>();
  // A seed is a JSON unsigned integer: a float such as 1e30 has no unsigned value (converting it
  // would be undefined behaviour; found by the fuzzer).
  if (!j.at("seed").is_number_unsigned())
    throw std::invalid_argument("'seed' is not a non-negative integer");
  r.seed = j.at("seed").get<unsigned long long>();
  r.budget = number(j, "budget");
  r.evaluations = number(j, "evaluations");
  r.wall_s = number(j, "wall_s");
  const nlohmann::json& best = j.at("best_f");
  if (best.is_number() && std::isfinite(best.get<double>())) r.best_f = best.get<double>();
  r.termination = string_or_empty(j, "termination");
  r.options = j.value("options", nlohmann::json::object());
  if (const auto k = j.find("repetition"); k != j.end() && k->is_number_unsigned())
    r.repetition = k->get<unsigned long long>();
  if (const auto x = j.find("best_x"); x != j.end() && x->is_array())
    r.best_x = x->get<std::vector<double>>();
  if (const auto g = j.find("best_gains"); g != j.end() && g->is_array())
    r.best_gains = g->get<std::vector<double>>();
  for (const nlohmann::json& entry : j.at("history")) {
    if (!entry.is_array() || entry.size() != 2 || !entry[0].is_number())
      throw std::invalid_argument("a history entry is not [evaluations, best_f]");
    if (entry[1].is_number())
      r.history.emplace_back(entry[0].get<double>(), entry[1].get<double>());
  }
  if (const auto g = j.find("generalisation"); g != j.end() && g->is_object())
    for (const auto& [scenario, value] : g->items())
      r.generalisation[scenario] =
          value.is_number() ? value.get<double>() : std::numeric_limits<double>::infinity();
  r.held_out = parse_held_out(j);
  r.cost = parse_cost(j);
  r.multi_objective = parse_multi_objective(j);
  return r;
}

Provenance parse_provenance(const nlohmann::json& manifest) {
  Provenance p;
  if (const auto it = manifest.find("provenance"); it != manifest.end() && it->is_object()) {
    p.version = string_or_empty(*it, "version");
    p.compiler = string_or_empty(*it, "compiler");
    p.host = string_or_empty(*it, "host");
    p.started = string_or_empty(*it, "started");
  }
  return p;
}

}  // namespace

bool RunRecord::diverged() const {
  return !best_f || *best_f >= kDivergencePenalty;
}

double RunRecord::final_j() const {
  return best_f ? *best_f : std::numeric_limits<double>::infinity();
}

std::vector<const RunRecord*> CampaignData::runs(const std::string& optimizer,
                                                 const std::string& problem) const {
  std::vector<const RunRecord*> out;
  for (const RunRecord& r : records)
    if (r.optimizer == optimizer && r.problem == problem) out.push_back(&r);
  return out;
}

void read_manifest(CampaignData& data, const std::string& text, const std::string& where) {
  const nlohmann::ordered_json manifest = parse_json_text<nlohmann::ordered_json>(text, where);
  if (!manifest.is_object() || !manifest.contains("config") || !manifest["config"].is_object())
    throw std::invalid_argument(where + " has no \"config\" object");
  data.config = manifest["config"];
  data.name = string_or_empty(data.config, "name");
  data.provenance = parse_provenance(manifest);
  data.optimizers.clear();
  for (const ConfiguredOptimizer& o : configured_optimizers(data.config))
    data.optimizers.push_back(o.label);
}

void read_results(CampaignData& data, const std::string& text, const std::string& where) {
  const std::vector<ConfiguredOptimizer> configured = configured_optimizers(data.config);
  // The line of each cell's first record, by cell: optimizer, options, problem and seed.
  std::map<std::string, std::size_t> first_line;
  std::vector<std::pair<std::size_t, std::size_t>> repeats;  // (line, the earlier line)
  std::istringstream lines(text);
  std::string line;
  for (std::size_t line_number = 1; std::getline(lines, line); ++line_number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      const nlohmann::json j = parse_json_text(line, "the line");
      RunRecord record = parse_record(j);
      // The label of the configured optimizer with this name and these options.
      const nlohmann::json options = j.value("options", nlohmann::json::object());
      const std::string cell = record.optimizer + "|" + options.dump() + "|" + record.problem +
                               "|" + std::to_string(record.seed);
      if (const auto [it, inserted] = first_line.emplace(cell, line_number); !inserted) {
        repeats.emplace_back(line_number, it->second);
        continue;
      }
      bool matched = false;
      for (const ConfiguredOptimizer& o : configured)
        if (o.name == record.optimizer && o.options == options) {
          record.optimizer = o.label;
          matched = true;
          break;
        }
      if (!matched) {
        bool known = false;
        for (const std::string& label : data.optimizers) known = known || label == record.optimizer;
        if (!known) data.optimizers.push_back(record.optimizer);
      }
      data.records.push_back(std::move(record));
    } catch (const JsonSyntaxError& e) {
      data.warnings.push_back(where + ": line " + std::to_string(line_number) +
                              " is not a result record (not JSON" +
                              (e.line() ? " at column " + std::to_string(e.column()) : "") + ": " +
                              e.reason() + "); skipped");
    } catch (const nlohmann::json::exception& e) {  // a field of the wrong type
      data.warnings.push_back(where + ": line " + std::to_string(line_number) +
                              " is not a result record (" + json_error_text(e) + "); skipped");
    } catch (const std::exception& e) {
      data.warnings.push_back(where + ": line " + std::to_string(line_number) +
                              " is not a result record (" + e.what() + "); skipped");
    }
  }
  if (!repeats.empty()) {
    // One line however many: a campaign run twice into one folder repeats every cell.
    constexpr std::size_t kNamed = 10;
    std::string named;
    for (std::size_t i = 0; i < repeats.size() && i < kNamed; ++i)
      named += (i ? ", " : "") + std::to_string(repeats[i].first) + " (as " +
               std::to_string(repeats[i].second) + ")";
    if (repeats.size() > kNamed)
      named += " and " + std::to_string(repeats.size() - kNamed) + " more";
    data.warnings.push_back(
        where + ": " + std::to_string(repeats.size()) +
        (repeats.size() == 1 ? " record repeats the cell" : " records repeat the cells") +
        " (optimizer, options, problem, seed) of an earlier line, written by "
        "another or an older writer; each cell is counted once, lines " +
        named + " are not counted");
  }
  if (data.records.empty()) throw std::invalid_argument(where + " holds no result records");

  // Problems in the config's order, then any only the records name.
  std::vector<std::string> order;
  if (const auto it = data.config.find("problems"); it != data.config.end() && it->is_array())
    for (const auto& p : *it) {
      // A name, or a problem with its own budget and seeds: {"name": ..., ...}.
      if (p.is_string()) order.push_back(p.get<std::string>());
      if (p.is_object() && p.contains("name") && p["name"].is_string())
        order.push_back(p["name"].get<std::string>());
    }
  for (const RunRecord& r : data.records) order.push_back(r.problem);
  for (const std::string& p : order) {
    bool seen = false;
    for (const std::string& q : data.problems) seen = seen || q == p;
    bool has_records = false;
    for (const RunRecord& r : data.records) has_records = has_records || r.problem == p;
    if (!seen && has_records) data.problems.push_back(p);
  }
  // Optimizers without a single record are left out.
  std::vector<std::string> present;
  for (const std::string& o : data.optimizers) {
    bool has_records = false;
    for (const RunRecord& r : data.records) has_records = has_records || r.optimizer == o;
    if (has_records) present.push_back(o);
  }
  data.optimizers = std::move(present);
}

CampaignData load_campaign(const fs::path& directory) {
  CampaignData data;
  data.directory = directory;
  if (!fs::is_directory(directory))
    throw std::invalid_argument("campaign directory " + directory.string() + " does not exist");
  const fs::path manifest_path = directory / "campaign.json";
  if (!fs::exists(manifest_path))
    throw std::invalid_argument(manifest_path.string() +
                                " is missing (is this a `quadtune campaign` directory?)");
  read_manifest(data, read_text(manifest_path, "campaign file"), manifest_path.string());
  const fs::path results_path = directory / "results.jsonl";
  if (!fs::exists(results_path))
    throw std::invalid_argument(results_path.string() + " is missing: the campaign has no results");
  read_results(data, read_text(results_path, "results file"), results_path.string());
  return data;
}

}  // namespace quadtune::reports
