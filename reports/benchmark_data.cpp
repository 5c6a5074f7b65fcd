#include "quadtune/reports/benchmark_data.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <regex>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "quadtune/util/file_text.h"
#include "quadtune/util/json_text.h"

namespace quadtune::reports {
namespace {

double seconds_per_unit(const std::string& unit) {
  if (unit == "ns") return 1e-9;
  if (unit == "us") return 1e-6;
  if (unit == "ms") return 1e-3;
  if (unit == "s") return 1.0;
  throw std::invalid_argument("unknown time_unit '" + unit + "'");
}

std::optional<double> counter_of(const BenchmarkFile& file, const std::string& name,
                                 const std::string& key) {
  const auto it = file.entries.find(name);
  if (it == file.entries.end()) return std::nullopt;
  const auto c = it->second.counters.find(key);
  if (c == it->second.counters.end()) return std::nullopt;
  return c->second;
}

// The benchmark's name without the run options Google Benchmark appends, such as
// "BM_TuneStep/pso/iterations:1/real_time" -> "BM_TuneStep/pso".
std::string family_and_arguments(const std::string& name) {
  static const std::regex kRunOption(
      "(iterations|threads|repeats):[0-9]+|real_time|manual_time|process_time|"
      "(min_time|min_warmup_time):.*");
  std::string out;
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t slash = std::min(name.find('/', start), name.size());
    const std::string segment = name.substr(start, slash - start);
    if (out.empty() || !std::regex_match(segment, kRunOption))
      out += (out.empty() ? "" : "/") + segment;
    start = slash + 1;
  }
  return out;
}

}  // namespace

std::optional<double> BenchmarkFile::counter(const std::string& name,
                                             const std::string& key) const {
  return counter_of(*this, name, key);
}

std::optional<double> BenchmarkFile::tune_seconds_per_run(const std::string& optimizer) const {
  const auto it = entries.find("BM_TuneStep/" + optimizer);
  if (it == entries.end()) return std::nullopt;
  return it->second.real_time_s;
}

std::optional<double> BenchmarkFile::tune_evaluations(const std::string& optimizer) const {
  return counter_of(*this, "BM_TuneStep/" + optimizer, "evaluations");
}

std::optional<double> BenchmarkFile::tune_seconds_per_evaluation(
    const std::string& optimizer) const {
  const std::optional<double> run = tune_seconds_per_run(optimizer);
  const std::optional<double> evaluations = tune_evaluations(optimizer);
  if (!run || !evaluations || *evaluations < 1) return std::nullopt;
  return *run / *evaluations;
}

std::optional<double> BenchmarkFile::overhead_seconds_per_evaluation(
    const std::string& optimizer) const {
  const std::optional<double> whole =
      counter_of(*this, "BM_OptimizerOverhead/" + optimizer, "s_per_eval");
  const std::optional<double> objective = counter_of(*this, "BM_Sphere12Objective", "s_per_eval");
  if (!whole || !objective) return std::nullopt;
  return *whole - *objective;
}

std::optional<double> BenchmarkFile::step_evaluation_seconds() const {
  return counter_of(*this, "BM_StepEvaluation", "s_per_eval");
}

BenchmarkFile load_benchmark_file(const std::filesystem::path& path) {
  const std::optional<std::string> text = read_file_text(path);
  if (!text) throw std::invalid_argument("cannot read --bench file " + path.string());
  return parse_benchmark_json(*text, path.string());
}

BenchmarkFile parse_benchmark_json(const std::string& text, const std::string& path) {
  const nlohmann::json doc = parse_json_text(text, "--bench file " + path);
  if (!doc.is_object() || !doc.contains("benchmarks") || !doc["benchmarks"].is_array())
    throw std::invalid_argument("--bench file " + path +
                                " has no \"benchmarks\" list (is it Google Benchmark JSON?)");
  BenchmarkFile file;
  file.path = path;
  if (const auto c = doc.find("context"); c != doc.end() && c->is_object())
    file.git_revision = c->value("git_revision", "");
  try {
    for (const nlohmann::json& b : doc["benchmarks"]) {
      // Repetition aggregates (mean, median, stddev) would shadow the runs they summarise.
      if (b.value("run_type", "iteration") != "iteration") continue;
      BenchmarkEntry entry;
      entry.real_time_s =
          b.at("real_time").get<double>() * seconds_per_unit(b.value("time_unit", "ns"));
      if (!std::isfinite(entry.real_time_s) || entry.real_time_s < 0)
        throw std::invalid_argument("--bench file " + path + ": " + b.at("name").dump() +
                                    " has a real_time that is not a time");
      // Counters are the numeric fields Google Benchmark does not define itself.
      static const char* kOwnFields[] = {
          "real_time",        "cpu_time", "iterations",   "repetitions",
          "repetition_index", "threads",  "family_index", "per_family_instance_index"};
      for (const auto& [key, value] : b.items()) {
        if (!value.is_number()) continue;
        bool own = false;
        for (const char* f : kOwnFields) own = own || key == f;
        if (!own) entry.counters[key] = value.get<double>();
      }
      file.entries[family_and_arguments(b.at("name").get<std::string>())] = std::move(entry);
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("--bench file " + path + " has a malformed benchmark (" +
                                json_error_text(e) + ")");
  }
  return file;
}

}  // namespace quadtune::reports
