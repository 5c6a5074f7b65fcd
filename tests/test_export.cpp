// `quadtune export` (reports/export.h): the IOHprofiler export of a small campaign has the
// structure of the real logger output in tests/fixtures/ioh-analyzer (same JSON keys at the same
// nesting, the same .dat header and line rules), the COCO files follow bbob-new2's line rules, the
// CSV holds every history; every improvement of every record appears and its values read back.
// Bad input exits with status 2 and one line, and leaves nothing behind.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/reports/reference_optima.h"
#include "tests/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using quadtune::testing::CliRun;
using quadtune::testing::own_folder;
using quadtune::testing::read_text;
using quadtune::testing::run_quadtune_cli;
using quadtune::testing::write_text;

// Two pso configurations (so one label is "pso (2)"), random search; a quadrotor problem and one
// test function in two dimensions; 2 seeds, budget 60: about a second.
constexpr const char* kConfig = R"({
  "optimizers": [{"name": "pso", "options": {"population": 10}}, {"name": "random"},
                 {"name": "pso", "options": {"population": 5}}],
  "problems": ["loop:yaw", "sphere:3", "sphere:5"], "seeds": 2, "budget": 60, "seed": 11})";

const fs::path& campaign() {
  static const fs::path dir = [] {
    std::string error;
    const fs::path d = quadtune::testing::shared_campaign("export-campaign", kConfig, error);
    if (!error.empty()) ADD_FAILURE() << "campaign failed: " << error;
    return d;
  }();
  return dir;
}

std::vector<nlohmann::json> records() {
  std::vector<nlohmann::json> out;
  std::istringstream lines(read_text(campaign() / "results.jsonl"));
  std::string line;
  while (std::getline(lines, line))
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

// f_ref of a problem, read from the repository's reference file independently of the library.
double f_ref(const std::string& problem) {
  const nlohmann::json file = nlohmann::json::parse(
      read_text(fs::path(QUADTUNE_SOURCE_DIR) / "configs" / "reference_optima.json"));
  if (file["problems"].contains(problem)) return file["problems"][problem]["f_ref"];
  return file["test_functions"][problem.substr(0, problem.find(':'))]["f_ref"];
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<std::string> fields(const std::string& line, char separator = ' ') {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, separator)) out.push_back(field);
  return out;
}

fs::path export_to(const std::string& format) {
  const fs::path out = own_folder("export-" + format) / "out";
  const CliRun r = run_quadtune_cli("export " + campaign().string() + " --format " + format +
                                    " --out " + out.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, out.string() + "\n");
  return out;
}

// The key structure of a JSON value: objects by their keys in order, arrays by their first
// element, scalars by their type.
std::string shape(const nlohmann::ordered_json& j) {
  if (j.is_object()) {
    std::string s = "{";
    for (const auto& [key, value] : j.items()) s += key + ":" + shape(value) + ",";
    return s + "}";
  }
  if (j.is_array()) return j.empty() ? "[]" : "[" + shape(j.front()) + "]";
  if (j.is_number()) return "number";
  return j.type_name();
}

// The .dat rules of the Analyzer logger: every run starts with the header "evaluations raw_y";
// its lines are "<integer> <fixed point with 10 decimals>", single-space separated, evaluations
// increasing; every line but the last improves on the one before. Returns the runs' lines.
std::vector<std::vector<std::pair<long long, double>>> check_ioh_dat(const std::string& text) {
  std::vector<std::vector<std::pair<long long, double>>> runs;
  const std::regex line_rule(R"(^[0-9]+ -?[0-9]+\.[0-9]{10}$)");
  EXPECT_EQ(text.find('\t'), std::string::npos);
  EXPECT_TRUE(!text.empty() && text.back() == '\n');
  for (const std::string& line : lines_of(text)) {
    if (line == "evaluations raw_y") {
      runs.emplace_back();
      continue;
    }
    EXPECT_FALSE(runs.empty()) << "a line before the first header: " << line;
    if (runs.empty()) continue;
    EXPECT_TRUE(std::regex_match(line, line_rule)) << line;
    const std::vector<std::string> f = fields(line);
    runs.back().emplace_back(std::stoll(f[0]), std::strtod(f[1].c_str(), nullptr));
  }
  for (const auto& run : runs) {
    EXPECT_FALSE(run.empty());
    for (std::size_t i = 1; i < run.size(); ++i) {
      EXPECT_GT(run[i].first, run[i - 1].first);
      if (i + 1 < run.size()) {
        EXPECT_LT(run[i].second, run[i - 1].second);
      }
    }
  }
  return runs;
}

const fs::path kFixture =
    fs::path(QUADTUNE_SOURCE_DIR) / "tests" / "fixtures" / "ioh-analyzer" / "ioh_data";

TEST(Export, TheFixtureFollowsTheRulesTheExportIsCheckedAgainst) {
  // The checker accepts the real logger output: the two runs of 50 evaluations.
  const auto runs =
      check_ioh_dat(read_text(kFixture / "data_f100_quad_demo" / "IOHprofiler_f100_DIM3.dat"));
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].back().first, 50);
  EXPECT_EQ(runs[1].front().first, 1);
}

TEST(Export, IohMatchesTheFixtureAndHoldsEveryImprovement) {
  const fs::path out = export_to("ioh");
  const nlohmann::ordered_json fixture =
      nlohmann::ordered_json::parse(read_text(kFixture / "IOHprofiler_f100_quad_demo.json"));
  const std::vector<nlohmann::json> all = records();

  // One folder per optimizer configuration, each with a JSON per function (loop:yaw, sphere).
  std::set<std::string> folders;
  for (const auto& entry : fs::directory_iterator(out)) folders.insert(entry.path().filename());
  EXPECT_EQ(folders, (std::set<std::string>{"pso", "pso-2", "random"}));

  std::size_t runs_seen = 0;
  std::set<std::string> algorithms;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (entry.path().extension() != ".json") continue;
    const std::string text = read_text(entry.path());
    const nlohmann::ordered_json meta = nlohmann::ordered_json::parse(text);
    // The same keys at the same nesting, in the same order, as the logger's.
    EXPECT_EQ(shape(meta), shape(fixture)) << entry.path();
    // Laid out as the logger writes it: tab indents, the first lines as in the fixture.
    EXPECT_EQ(text.substr(0, 2), "{\n");
    EXPECT_NE(text.find("\n\t\"maximization\": false, \n\t\"algorithm\": {\"name\": "),
              std::string::npos);
    EXPECT_EQ(meta["maximization"], false);
    EXPECT_EQ(meta["attributes"], nlohmann::json({"evaluations", "raw_y"}));
    EXPECT_EQ(meta["run_attributes"], nlohmann::json({"seed"}));
    EXPECT_EQ(meta["suite"], "quadtune");
    // IOHanalyzer takes the v0.3 reader only for a version >= 0.3.3.
    EXPECT_EQ(meta["version"], fixture["version"]);
    const std::string function = meta["function_name"];
    EXPECT_EQ(entry.path().filename().string(),
              "IOHprofiler_f" + std::to_string(meta["function_id"].get<int>()) + "_" +
                  (function == "loop:yaw" ? "loop-yaw" : function) + ".json");
    algorithms.insert(meta["algorithm"]["name"]);
    const nlohmann::json options =
        nlohmann::json::parse(meta["algorithm"]["info"].get<std::string>());

    for (const auto& scenario : meta["scenarios"]) {
      const std::size_t dimension = scenario["dimension"];
      const std::string path = scenario["path"];
      EXPECT_TRUE(std::regex_match(path, std::regex("data_f[0-9]+_[a-z-]+/IOHprofiler_f[0-9]+_DIM" +
                                                    std::to_string(dimension) + "\\.dat")))
          << path;
      const auto dat = check_ioh_dat(read_text(entry.path().parent_path() / path));
      ASSERT_EQ(dat.size(), scenario["runs"].size());
      for (std::size_t i = 0; i < dat.size(); ++i) {
        const nlohmann::ordered_json& run = scenario["runs"][i];
        // Its record, by seed, has these options, this problem and this dimension.
        const nlohmann::json* record = nullptr;
        for (const nlohmann::json& r : all)
          if (r["seed"] == run["seed"]) record = &r;
        ASSERT_NE(record, nullptr) << run.dump();
        EXPECT_EQ((*record)["options"], options);
        const std::string problem = (*record)["problem"];
        EXPECT_EQ(function, problem.rfind("sphere:", 0) == 0 ? "sphere" : problem);
        EXPECT_EQ((*record)["best_x"].size(), dimension);
        EXPECT_EQ(run["instance"], (*record)["repetition"].get<int>() + 1);
        EXPECT_EQ(run["evals"], (*record)["evaluations"]);
        EXPECT_EQ(run["best"]["y"].get<double>(), (*record)["best_f"].get<double>());
        EXPECT_EQ(run["best"]["x"], (*record)["best_x"]);
        const nlohmann::json& history = (*record)["history"];
        EXPECT_EQ(run["best"]["evals"], history.back()[0]);
        // Every improvement, then the last evaluation with the best J.
        std::vector<std::pair<long long, double>> expected;
        for (const auto& h : history) expected.emplace_back(h[0].get<long long>(), h[1]);
        if (expected.back().first < (*record)["evaluations"].get<long long>())
          expected.emplace_back((*record)["evaluations"].get<long long>(), expected.back().second);
        ASSERT_EQ(dat[i].size(), expected.size());
        for (std::size_t k = 0; k < expected.size(); ++k) {
          EXPECT_EQ(dat[i][k].first, expected[k].first);
          EXPECT_NEAR(dat[i][k].second, expected[k].second, 0.51e-10);  // {:.10f}
        }
        ++runs_seen;
      }
    }
  }
  EXPECT_EQ(runs_seen, all.size());
  EXPECT_EQ(algorithms, (std::set<std::string>{"pso", "pso (2)", "random"}));
}

// The number in "... - Fopt (<number>) + ..." of a .dat header.
double header_f_opt(const std::string& line) {
  const std::size_t open = line.find(" (");
  return std::strtod(line.c_str() + open + 2, nullptr);
}

// Whether a COCO run's lines (evaluations, 0, best - f_opt, f, best) are the record's history, to
// the 10 significant digits of %+10.9e, then its last evaluation.
bool same_run(const std::vector<std::vector<double>>& lines, const nlohmann::json& record) {
  const nlohmann::json& history = record["history"];
  const double evaluations = record["evaluations"];
  const std::size_t expected = history.size() + (history.back()[0] < evaluations ? 1 : 0);
  if (lines.size() != expected || lines.back()[0] != evaluations) return false;
  for (std::size_t k = 0; k < history.size(); ++k) {
    const double best = history[k][1];
    if (lines[k][0] != history[k][0].get<double>() ||
        std::fabs(lines[k][4] - best) > 5e-10 * std::fabs(best))
      return false;
  }
  return true;
}

TEST(Export, CocoFollowsTheLineRulesAndItsValuesReadBack) {
  const fs::path out = export_to("coco");
  const std::vector<nlohmann::json> all = records();
  const std::regex first_rule(
      "suite = 'quadtune', funcId = ([0-9]+), DIM = ([0-9]+), Precision = 1\\.000e-08, "
      "algId = '([^']+)', coco_version = '[0-9.]+', logger = 'bbob', data_format = "
      "'bbob-new2'.*");
  const std::regex data_rule(
      "^[0-9]+ 0 [+-][0-9]\\.[0-9]{9}e[+-][0-9]{2} [+-][0-9]\\.[0-9]{9}e[+-][0-9]{2} "
      "[+-][0-9]\\.[0-9]{9}e[+-][0-9]{2}$");
  const std::regex run_entry(", 1:([0-9]+)\\|([-+0-9.e]+)");
  std::size_t runs_seen = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (entry.path().extension() != ".info") continue;
    const std::vector<std::string> info = lines_of(read_text(entry.path()));
    // Blocks of three lines, an empty line between two.
    ASSERT_EQ(info.size() % 4, 3u) << entry.path();
    for (std::size_t b = 0; b < info.size(); b += 4) {
      if (b > 0) {
        EXPECT_EQ(info[b - 1], "");
      }
      std::smatch m;
      ASSERT_TRUE(std::regex_match(info[b], m, first_rule)) << info[b];
      const int id = std::stoi(m[1]);
      // cocopp 2.7 reads 1-92 as noiseless and drops any id outside 1-92 and 101-130.
      EXPECT_GE(id, 1);
      EXPECT_LE(id, 92);
      const std::size_t dimension = std::stoul(m[2]);
      EXPECT_EQ(entry.path().filename().string(), "bbobexp_f" + std::to_string(id) + ".info");
      EXPECT_EQ(info[b + 1].substr(0, 2), "% ");
      const std::string& files = info[b + 2];
      const std::string stem = "data_f" + std::to_string(id) + "/bbobexp_f" + std::to_string(id) +
                               "_DIM" + std::to_string(dimension);
      ASSERT_EQ(files.substr(0, stem.size() + 4), stem + ".dat");
      std::vector<std::pair<long long, double>> finals;
      for (auto it = std::sregex_iterator(files.begin(), files.end(), run_entry);
           it != std::sregex_iterator(); ++it)
        finals.emplace_back(std::stoll((*it)[1]), std::strtod((*it)[2].str().c_str(), nullptr));

      // The .dat and .tdat: a '%' header per run, then the data lines.
      for (const char* kind : {".dat", ".tdat"}) {
        const std::vector<std::string> lines =
            lines_of(read_text(entry.path().parent_path() / (stem + kind)));
        std::vector<std::vector<std::vector<double>>> runs;
        double f_opt = 0.0;
        for (const std::string& line : lines) {
          if (line[0] == '%') {
            EXPECT_EQ(line.substr(0, 41), "% f evaluations | g evaluations | best no");
            f_opt = header_f_opt(line);
            runs.emplace_back();
            continue;
          }
          ASSERT_FALSE(runs.empty());
          EXPECT_TRUE(std::regex_match(line, data_rule)) << line;
          std::vector<double> v;
          for (const std::string& f : fields(line)) v.push_back(std::strtod(f.c_str(), nullptr));
          runs.back().push_back(v);
        }
        ASSERT_EQ(runs.size(), finals.size());
        for (std::size_t i = 0; i < runs.size(); ++i) {
          // The run's record: the one whose final J the .info gives, on this function.
          const auto& lines_of_run = runs[i];
          EXPECT_EQ(lines_of_run.front()[0], 1.0);  // cocopp asserts the first line is evaluation 1
          EXPECT_EQ(lines_of_run.back()[0], static_cast<double>(finals[i].first));
          for (const auto& v : lines_of_run)
            EXPECT_NEAR(v[2], v[4] - f_opt, 1e-9 * std::fabs(v[4]) + 1e-300);
          for (std::size_t k = 1; k < lines_of_run.size(); ++k) {
            EXPECT_GT(lines_of_run[k][0], lines_of_run[k - 1][0]);
            EXPECT_LE(lines_of_run[k][4], lines_of_run[k - 1][4]);
          }
        }
        if (std::string(kind) == ".tdat") continue;
        // Each run is the improvements of exactly one record of this dimension, f_opt its f_ref.
        for (const auto& run : runs) {
          std::size_t matches = 0;
          for (const nlohmann::json& r : all)
            if (r["best_x"].size() == dimension && same_run(run, r)) {
              ++matches;
              EXPECT_NEAR(f_opt, f_ref(r["problem"]), 1e-12 * std::fabs(f_opt) + 1e-300);
            }
          EXPECT_EQ(matches, 1u) << stem;
        }
        runs_seen += runs.size();
      }
    }
  }
  EXPECT_EQ(runs_seen, all.size());
  // The README maps every problem to its funcId: loop:yaw its function_id, the sphere family its
  // coco_function_id, both from the reference file.
  const std::string readme = read_text(out / "README.md");
  const nlohmann::json file = nlohmann::json::parse(
      read_text(fs::path(QUADTUNE_SOURCE_DIR) / "configs" / "reference_optima.json"));
  EXPECT_NE(
      readme.find("| " + file["problems"]["loop:yaw"]["function_id"].dump() + " | loop:yaw |"),
      std::string::npos)
      << readme;
  for (const char* sphere : {"sphere:3", "sphere:5"})
    EXPECT_NE(readme.find("| " + file["test_functions"]["sphere"]["coco_function_id"].dump() +
                          " | " + sphere + " |"),
              std::string::npos)
        << readme;
  EXPECT_TRUE(fs::exists(
      out / "pso" /
      ("bbobexp_f" + file["test_functions"]["sphere"]["coco_function_id"].dump() + ".info")));
}

// FNV-1a (64-bit), computed here independently of the library.
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

// Every id of a campaign with test functions, quadrotor problems (the robust ones included) and
// problems the reference file does not list lies in 1-92; the catalogued ones are the file's, the
// rest the hash of their name into the file's range; no two problems share one unless they are
// one family; and the ids do not depend on which other problems the campaign has.
TEST(Export, CocoFunctionIdsAreInCocoppsNoiselessRangeAndStable) {
  namespace r = quadtune::reports;
  const nlohmann::json file = nlohmann::json::parse(
      read_text(fs::path(QUADTUNE_SOURCE_DIR) / "configs" / "reference_optima.json"));
  const std::vector<std::string> problems = {"step",
                                             "step18",
                                             "loop:position",
                                             "loop:altitude",
                                             "loop:attitude",
                                             "loop:yaw",
                                             "robust:step",
                                             "robust:step+climb",
                                             "robust:figure8+helix",
                                             "sphere:3",
                                             "sphere:10",
                                             "rosenbrock:5",
                                             "rastrigin:4",
                                             "ackley:2",
                                             "ellipsoid:6",
                                             "ellipsoid_rotated:6",
                                             "my:own problem"};
  const std::map<std::string, int> ids = r::coco_ids(problems, r::ReferenceOptima::builtin());
  ASSERT_EQ(ids.size(), problems.size());
  const int first = file["coco"]["uncatalogued_first"], last = file["coco"]["uncatalogued_last"];
  std::map<int, std::string> family_of_id;
  for (const std::string& p : problems) {
    SCOPED_TRACE(p);
    const int id = ids.at(p);
    EXPECT_GE(id, 1);
    EXPECT_LE(id, 92);
    const std::string family = p.substr(0, p.find(':'));
    if (file["problems"].contains(p)) {
      EXPECT_EQ(id, file["problems"][p]["function_id"].get<int>());
    } else if (file["test_functions"].contains(family)) {
      EXPECT_EQ(id, file["test_functions"][family]["coco_function_id"].get<int>());
    } else {
      // Uncatalogued: the hash, unless it collided with another name of this campaign.
      EXPECT_GE(id, first);
      EXPECT_LE(id, last);
      const int hashed =
          first + static_cast<int>(fnv1a(p) % static_cast<std::uint64_t>(last - first + 1));
      EXPECT_EQ(id, hashed);
    }
    const std::string key = file["problems"].contains(p) ? p : family;
    const auto [it, fresh] = family_of_id.emplace(id, key);
    if (!fresh) {
      EXPECT_EQ(it->second, key) << "id " << id << " shared";
    }
  }
  // The same ids with the problems in another order or a few left out.
  const std::map<std::string, int> fewer = r::coco_ids(
      {"my:own problem", "robust:step+climb", "sphere:3"}, r::ReferenceOptima::builtin());
  for (const auto& [p, id] : fewer) EXPECT_EQ(id, ids.at(p)) << p;
  // Two names that hash alike in one export: the later (by name) takes the next free id.
  std::vector<std::string> many;
  for (int i = 0; i <= last - first; ++i) many.push_back("user:" + std::to_string(i));
  const std::map<std::string, int> crowded = r::coco_ids(many, r::ReferenceOptima::builtin());
  std::set<int> distinct;
  for (const auto& [p, id] : crowded) distinct.insert(id);
  EXPECT_EQ(distinct.size(), many.size());
  many.push_back("user:one too many");
  EXPECT_THROW(r::coco_ids(many, r::ReferenceOptima::builtin()), std::invalid_argument);
}

// A CSV line's fields, with RFC 4180 quotes.
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

TEST(Export, CsvRoundTripsToTheRecordsHistories) {
  const fs::path out = export_to("csv");
  const std::vector<std::string> lines = lines_of(read_text(out / "runs.csv"));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "optimizer,options,problem,dimension,seed,evaluations,seconds,best_f");
  // (seed) -> rows
  std::map<unsigned long long, std::vector<std::vector<std::string>>> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = csv_fields(lines[i]);
    ASSERT_EQ(f.size(), 8u) << lines[i];
    rows[std::stoull(f[4])].push_back(f);
  }
  const std::vector<nlohmann::json> all = records();
  ASSERT_EQ(rows.size(), all.size());
  std::size_t improvements = 0;
  for (const nlohmann::json& r : all) {
    const auto& run = rows.at(r["seed"].get<unsigned long long>());
    const nlohmann::json& history = r["history"];
    ASSERT_EQ(run.size(), history.size());
    // The history starts at evaluation 1, the run's first point x0 (the profiles' f(x0)).
    EXPECT_EQ(history[0][0], 1);
    for (std::size_t k = 0; k < run.size(); ++k) {
      EXPECT_EQ(nlohmann::json::parse(run[k][1]), r["options"]);
      EXPECT_EQ(run[k][2], r["problem"]);
      EXPECT_EQ(std::stoul(run[k][3]), r["best_x"].size());
      EXPECT_EQ(std::strtod(run[k][5].c_str(), nullptr), history[k][0].get<double>());
      // Exactly the recorded value, and the seconds at the run's mean time per evaluation.
      EXPECT_EQ(std::strtod(run[k][7].c_str(), nullptr), history[k][1].get<double>());
      const double seconds =
          history[k][0].get<double>() * r["wall_s"].get<double>() / r["evaluations"].get<double>();
      EXPECT_NEAR(std::strtod(run[k][6].c_str(), nullptr), seconds, 1e-12 * seconds);
      ++improvements;
    }
    EXPECT_EQ(run[0][0].substr(0, 3), r["optimizer"].get<std::string>().substr(0, 3));
  }
  EXPECT_EQ(improvements, lines.size() - 1);
}

int line_count(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// Status 2, one line naming the problem, and nothing written at `out` or beside it.
void expect_refused(const std::string& args, const std::string& what, const fs::path& out) {
  const std::set<fs::path> before = [&] {
    std::set<fs::path> s;
    for (const auto& e : fs::directory_iterator(out.parent_path())) s.insert(e.path());
    return s;
  }();
  const CliRun r = run_quadtune_cli(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  std::set<fs::path> after;
  for (const auto& e : fs::directory_iterator(out.parent_path())) after.insert(e.path());
  EXPECT_EQ(after, before) << args;
}

TEST(Export, BadInputExitsWithStatusTwoAndLeavesNothing) {
  const fs::path root = own_folder("export-bad");
  const fs::path out = root / "out";
  const std::string dir = campaign().string();
  expect_refused("export " + dir + " --format nevergrad --out " + out.string(),
                 "unknown export format 'nevergrad' (valid: ioh, coco, csv, bbob-biobj)", out);
  expect_refused("export " + dir + " --out " + out.string(), "--format is required", out);
  expect_refused("export " + dir + " --format ioh", "--out is required", out);
  expect_refused("export " + (root / "nowhere").string() + " --format csv --out " + out.string(),
                 "does not exist", out);

  const fs::path empty = root / "empty";  // a campaign without a record
  fs::create_directories(empty);
  fs::copy_file(campaign() / "campaign.json", empty / "campaign.json");
  write_text(empty / "results.jsonl", "\n");
  expect_refused("export " + empty.string() + " --format coco --out " + out.string(),
                 "no result records", out);

  const fs::path occupied = root / "occupied";
  fs::create_directories(occupied);
  write_text(occupied / "notes.txt", "mine");
  expect_refused("export " + dir + " --format ioh --out " + occupied.string(), "is not empty",
                 occupied);
  EXPECT_EQ(read_text(occupied / "notes.txt"), "mine");

  // An empty folder is filled; nothing is left beside it.
  const fs::path ready = root / "ready";
  fs::create_directories(ready);
  const CliRun r = run_quadtune_cli("export " + dir + " --format csv --out " + ready.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(ready / "runs.csv"));
  std::set<std::string> beside;
  for (const auto& e : fs::directory_iterator(root)) beside.insert(e.path().filename());
  EXPECT_EQ(beside, (std::set<std::string>{"empty", "occupied", "ready"}));
}

}  // namespace
