// Campaigns: config validation, cells and seeds, resume after an interruption (a partial last
// line, a SIGKILL), refusal of a different config, identical results at any --jobs, and the
// cell loop shared with the MPI runner (run under mpirun by tests/mpi/run_test.cmake).

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "quadtune/campaign/campaign.h"
#include "quadtune/optimizers/optimizer.h"
#include "quadtune/optimizers/registry.h"
#include "tests/campaign_helpers.h"

namespace quadtune {
namespace {

namespace fs = std::filesystem;

const OptimizerRegistry& registry() {
  return testing::builtin_registry();
}

fs::path fresh_dir(const std::string& name) {
  return testing::fresh_temp_dir("campaign", name);
}

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The records of a results file without their wall times (the run's and its held-out test's),
// sorted: what must not depend on how the campaign was run.
std::vector<std::string> canonical_records(const fs::path& results) {
  std::vector<std::string> records;
  for (const std::string& line : lines_of(results)) {
    nlohmann::json record = nlohmann::json::parse(line);
    testing::erase_timings(record);
    records.push_back(record.dump());
  }
  std::sort(records.begin(), records.end());
  return records;
}

const char* kSmallConfig = R"({
  "optimizers": [{"name": "pso", "options": {"population": 8}}, {"name": "random"},
                 {"name": "ga", "options": {"population": 10}}],
  "problems": ["sphere:3", "rastrigin:2"], "seeds": 3, "budget": 200, "seed": 11})";

CampaignOutcome run(const std::string& config, const fs::path& dir, std::size_t jobs,
                    std::size_t max_cells = 0) {
  std::ostringstream log;
  return run_campaign(parse_campaign_config(config, registry()), registry(),
                      {dir.string(), jobs, false, max_cells}, log);
}

TEST(CampaignConfig, DefaultCampaign) {
  const CampaignConfig c = default_campaign_config(registry());
  EXPECT_EQ(c.problems, (std::vector<std::string>{"step", "robust:step+climb"}));
  EXPECT_EQ(c.seed_count, 10u);
  EXPECT_EQ(c.budget, 1000u);
  EXPECT_EQ(problem_budget(c, "robust:step+climb"), kDefaultRobustBudget);
  EXPECT_EQ(problem_repetitions(c, "robust:step+climb"), kDefaultRobustSeeds);
  // At least ten seeds, so that a rank-sum test can separate two optimizers (with 3 its smallest
  // two-sided p is 0.1), and 200 evaluations on the robust problem.
  EXPECT_GE(kDefaultRobustSeeds, 10u);
  EXPECT_GE(kDefaultRobustBudget, 200u);
  ASSERT_GE(c.optimizers.size(), 6u);
  EXPECT_EQ(c.optimizers[0].name, "fpa");
  EXPECT_EQ(campaign_cells(c).size(), c.optimizers.size() * (10 + kDefaultRobustSeeds));
  // It writes and reads back as itself (campaign.json, resume).
  EXPECT_EQ(to_json(parse_campaign_config(to_json(c).dump(), registry())), to_json(c));
  // The strongest baselines are in every build.
  for (const char* name : {"cmaes", "lshade"})
    EXPECT_TRUE(std::any_of(c.optimizers.begin(), c.optimizers.end(),
                            [&](const CampaignOptimizer& o) { return o.name == name; }))
        << name;
#ifdef QUADTUNE_HAVE_PAGMO
  for (const char* name : {"pagmo:de", "pagmo:sade"})
    EXPECT_TRUE(std::any_of(c.optimizers.begin(), c.optimizers.end(),
                            [&](const CampaignOptimizer& o) { return o.name == name; }))
        << name;
#endif
}

#if defined(QUADTUNE_HAVE_NLOPT) && defined(QUADTUNE_HAVE_CERES) && defined(QUADTUNE_HAVE_PAGMO)
TEST(CampaignConfig, PaperConfigIsValid) {
  std::ifstream in(std::string(QUADTUNE_SOURCE_DIR) + "/configs/paper.json");
  std::stringstream text;
  text << in.rdbuf();
  const CampaignConfig c = parse_campaign_config(text.str(), registry());
  EXPECT_EQ(c.seed_count, 30u);
  EXPECT_EQ(c.budget, 5000u);
  EXPECT_EQ(c.problems.size(), 5u);
}
#endif

#if defined(QUADTUNE_HAVE_NLOPT) && defined(QUADTUNE_HAVE_CERES) && defined(QUADTUNE_HAVE_PAGMO)
TEST(CampaignConfig, RobustConfigIsValid) {
  std::ifstream in(std::string(QUADTUNE_SOURCE_DIR) + "/configs/robust.json");
  std::stringstream text;
  text << in.rdbuf();
  const CampaignConfig c = parse_campaign_config(text.str(), registry());
  EXPECT_EQ(c.seed_count, 30u);
  EXPECT_EQ(c.budget, 5000u);
  EXPECT_EQ(c.problems, (std::vector<std::string>{"step", "robust:step", "robust:step+climb"}));
  EXPECT_EQ(c.optimizers.size(), default_campaign_config(registry()).optimizers.size());
}
#endif

// A problem given as an object has its own budget and seeds; the others keep the campaign's.
TEST(CampaignConfig, ProblemsMayHaveTheirOwnBudgetAndSeeds) {
  const char* text = R"({"optimizers": [{"name": "random"}],
    "problems": ["sphere:2", {"name": "sphere:3", "budget": 30, "seeds": 2},
                 {"name": "sphere:4", "seeds": [7, 8, 9]}, {"name": "sphere:5"}],
    "seeds": 4, "budget": 50, "seed": 3})";
  const CampaignConfig c = parse_campaign_config(text, registry());
  EXPECT_EQ(c.problems.size(), 4u);
  EXPECT_EQ(problem_budget(c, "sphere:2"), 50u);
  EXPECT_EQ(problem_budget(c, "sphere:3"), 30u);
  EXPECT_EQ(problem_budget(c, "sphere:4"), 50u);
  EXPECT_EQ(problem_repetitions(c, "sphere:3"), 2u);
  EXPECT_EQ(problem_repetitions(c, "sphere:4"), 3u);
  EXPECT_EQ(problem_repetitions(c, "sphere:5"), 4u);
  const std::vector<CampaignCell> cells = campaign_cells(c);
  ASSERT_EQ(cells.size(), 4u + 2u + 3u + 4u);
  EXPECT_EQ(cells[4].problem, "sphere:3");
  EXPECT_EQ(cells[4].budget, 30u);
  EXPECT_EQ(cells[0].budget, 50u);
  EXPECT_EQ(cells[6].seed, 7u);
  EXPECT_EQ(cells[8].seed, 9u);
  // A count's derived seeds are those the campaign's count gives the same repetition.
  const CampaignConfig plain = parse_campaign_config(
      R"({"optimizers": [{"name": "random"}], "problems": ["sphere:3"], "seeds": 4, "seed": 3})",
      registry());
  EXPECT_EQ(cells[5].seed, campaign_cells(plain)[1].seed);
  // Written back: a plain name without overrides ({"name"} alone included), else the object.
  const nlohmann::ordered_json json = to_json(c);
  EXPECT_EQ(json["problems"][0], "sphere:2");
  EXPECT_EQ(json["problems"][1].dump(), R"({"name":"sphere:3","budget":30,"seeds":2})");
  EXPECT_EQ(json["problems"][2].dump(), R"({"name":"sphere:4","seeds":[7,8,9]})");
  EXPECT_EQ(json["problems"][3], "sphere:5");
  EXPECT_EQ(to_json(parse_campaign_config(json.dump(), registry())), json);
}

// A campaign runs each problem's cells at its own budget.
TEST(Campaign, ProblemOverridesReachTheRecords) {
  const fs::path dir = fresh_dir("overrides");
  const CampaignOutcome outcome = run(R"({"optimizers": [{"name": "random"}],
    "problems": ["sphere:2", {"name": "sphere:3", "budget": 7, "seeds": 1}], "seeds": 2,
    "budget": 11})",
                                      dir, 1);
  EXPECT_EQ(outcome.total_cells, 3u);
  std::map<std::string, std::vector<std::size_t>> budgets;
  for (const std::string& line : lines_of(dir / "results.jsonl")) {
    const nlohmann::json record = nlohmann::json::parse(line);
    budgets[record["problem"]].push_back(record["evaluations"]);
  }
  EXPECT_EQ(budgets["sphere:2"], (std::vector<std::size_t>{11, 11}));
  EXPECT_EQ(budgets["sphere:3"], (std::vector<std::size_t>{7}));
  // Resumed, the same config has nothing left to do.
  EXPECT_EQ(run(R"({"optimizers": [{"name": "random"}],
    "problems": ["sphere:2", {"name": "sphere:3", "budget": 7, "seeds": 1}], "seeds": 2,
    "budget": 11})",
                dir, 1)
                .ran,
            0u);
}

TEST(CampaignConfig, SeedsAreDerivedPerCellOrGivenExplicitly) {
  const CampaignConfig derived = parse_campaign_config(kSmallConfig, registry());
  const std::vector<CampaignCell> cells = campaign_cells(derived);
  ASSERT_EQ(cells.size(), 18u);
  std::set<std::uint64_t> seeds;
  for (const CampaignCell& c : cells) seeds.insert(c.seed);
  EXPECT_EQ(seeds.size(), cells.size());  // no two cells share a stream
  EXPECT_EQ(campaign_cells(parse_campaign_config(kSmallConfig, registry()))[5].seed, cells[5].seed);
  const CampaignConfig listed = parse_campaign_config(
      R"({"optimizers": [{"name": "random"}], "problems": ["sphere:2"], "seeds": [4, 9]})",
      registry());
  const std::vector<CampaignCell> listed_cells = campaign_cells(listed);
  ASSERT_EQ(listed_cells.size(), 2u);
  EXPECT_EQ(listed_cells[0].seed, 4u);
  EXPECT_EQ(listed_cells[1].seed, 9u);
}

struct BadConfig {
  const char* what;
  const char* json;
  const char* message;
};

class CampaignBadConfig : public ::testing::TestWithParam<BadConfig> {};

TEST_P(CampaignBadConfig, IsRejectedNamingTheProblem) {
  try {
    parse_campaign_config(GetParam().json, registry());
    FAIL() << "accepted " << GetParam().json;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
  }
}

const BadConfig kBadConfigs[] = {
    {"malformed_json", R"({"optimizers": [)", "not valid JSON"},
    {"not_an_object", "[1, 2]", "must be a JSON object"},
    {"unknown_key", R"({"optimizers": [{"name": "ga"}], "problems": ["step"], "budgt": 5})",
     "budgt is not a known key"},
    {"unknown_optimizer_key",
     R"({"optimizers": [{"name": "ga", "opts": {}}], "problems": ["step"]})", "optimizers[0].opts"},
    {"missing_problems", R"({"optimizers": [{"name": "ga"}]})", "problems is missing"},
    {"empty_optimizers", R"({"optimizers": [], "problems": ["step"]})", "optimizers must be"},
    {"empty_problems", R"({"optimizers": [{"name": "ga"}], "problems": []})", "problems must be"},
    {"optimizers_wrong_type", R"({"optimizers": {"name": "ga"}, "problems": ["step"]})",
     "optimizers must be"},
    {"problem_wrong_type", R"({"optimizers": [{"name": "ga"}], "problems": [3]})",
     "problems[0] must be a string"},
    {"name_wrong_type", R"({"optimizers": [{"name": 3}], "problems": ["step"]})",
     "optimizers[0].name"},
    {"options_wrong_type",
     R"({"optimizers": [{"name": "ga", "options": [1]}], "problems": ["step"]})",
     "optimizers[0].options"},
    {"negative_budget", R"({"optimizers": [{"name": "ga"}], "problems": ["step"], "budget": -1})",
     "budget"},
    {"zero_budget", R"({"optimizers": [{"name": "ga"}], "problems": ["step"], "budget": 0})",
     "budget must be at least 1"},
    {"fractional_budget",
     R"({"optimizers": [{"name": "ga"}], "problems": ["step"], "budget": 2.5})", "budget"},
    {"string_budget", R"({"optimizers": [{"name": "ga"}], "problems": ["step"], "budget": "100"})",
     "budget"},
    {"zero_seeds", R"({"optimizers": [{"name": "ga"}], "problems": ["step"], "seeds": 0})",
     "seeds"},
    {"empty_seed_list", R"({"optimizers": [{"name": "ga"}], "problems": ["step"], "seeds": []})",
     "seeds must not be an empty list"},
    {"negative_seed", R"({"optimizers": [{"name": "ga"}], "problems": ["step"], "seed": -4})",
     "seed"},
    {"unknown_optimizer", R"({"optimizers": [{"name": "simplex"}], "problems": ["step"]})",
     "unknown optimizer 'simplex'"},
    {"unknown_option",
     R"({"optimizers": [{"name": "ga", "options": {"size": 3}}], "problems": ["step"]})",
     "unknown option 'size'"},
    {"invalid_option",
     R"({"optimizers": [{"name": "ga", "options": {"population": 1}}], "problems": ["step"]})",
     "population"},
    {"unknown_problem", R"({"optimizers": [{"name": "ga"}], "problems": ["hover"]})",
     "unknown problem 'hover'"},
    {"duplicate_optimizer",
     R"({"optimizers": [{"name": "ga"}, {"name": "ga", "options": {"population": 50}}], "problems": ["step"]})",
     "optimizers[1] duplicates"},
    {"duplicate_problem", R"({"optimizers": [{"name": "ga"}], "problems": ["step", "step"]})",
     "problems[1] duplicates"},
    {"duplicate_seed", R"({"optimizers": [{"name": "ga"}], "problems": ["step"], "seeds": [3, 3]})",
     "seeds[1] duplicates"},
    // A problem's own budget and seeds.
    {"problem_unknown_key",
     R"({"optimizers": [{"name": "ga"}], "problems": [{"name": "step", "budgt": 5}]})",
     "problems[0].budgt is not a known key"},
    {"problem_without_name", R"({"optimizers": [{"name": "ga"}], "problems": [{"budget": 5}]})",
     "problems[0].name must be a string"},
    {"problem_name_wrong_type",
     R"({"optimizers": [{"name": "ga"}], "problems": [{"name": ["step"]}]})",
     "problems[0].name must be a string"},
    {"problem_unknown_name",
     R"({"optimizers": [{"name": "ga"}], "problems": [{"name": "hover", "budget": 5}]})",
     "unknown problem 'hover'"},
    {"problem_zero_budget",
     R"({"optimizers": [{"name": "ga"}], "problems": [{"name": "step", "budget": 0}]})",
     "problems[0].budget must be at least 1"},
    {"problem_huge_budget",
     R"({"optimizers": [{"name": "ga"}], "problems": [{"name": "step", "budget": 1e15}]})",
     "problems[0].budget"},
    {"problem_fractional_seeds",
     R"({"optimizers": [{"name": "ga"}], "problems": [{"name": "step", "seeds": 1.5}]})",
     "problems[0].seeds"},
    {"problem_empty_seed_list",
     R"({"optimizers": [{"name": "ga"}], "problems": [{"name": "step", "seeds": []}]})",
     "problems[0].seeds must not be an empty list"},
    {"problem_duplicate_seed",
     R"({"optimizers": [{"name": "ga"}], "problems": [{"name": "step", "seeds": [1, 1]}]})",
     "problems[0].seeds[1] duplicates"},
    {"problem_duplicate_as_object",
     R"({"optimizers": [{"name": "ga"}], "problems": ["step", {"name": "step", "budget": 9}]})",
     "problems[1] duplicates"},
    {"problem_too_many_cells",
     R"({"optimizers": [{"name": "ga"}], "problems": [{"name": "sphere:2", "seeds": 100000}, {"name": "sphere:3", "seeds": 100000}, {"name": "sphere:4", "seeds": 100000}, {"name": "sphere:5", "seeds": 100000}, {"name": "sphere:6", "seeds": 100000}, {"name": "sphere:7", "seeds": 100000}, {"name": "sphere:8", "seeds": 100000}, {"name": "sphere:9", "seeds": 100000}, {"name": "sphere:10", "seeds": 100000}, {"name": "sphere:11", "seeds": 100000}, {"name": "sphere:12", "seeds": 100000}]})",
     "cells, more than"},
};

INSTANTIATE_TEST_SUITE_P(All, CampaignBadConfig, ::testing::ValuesIn(kBadConfigs),
                         [](const auto& info) { return std::string(info.param.what); });

TEST(Campaign, WritesEveryCellOnceAndResumesWithNothingToDo) {
  const fs::path dir = fresh_dir("once");
  const CampaignOutcome first = run(kSmallConfig, dir, 1);
  EXPECT_EQ(first.total_cells, 18u);
  EXPECT_EQ(first.ran, 18u);
  EXPECT_EQ(lines_of(dir / "results.jsonl").size(), 18u);
  const nlohmann::json manifest = nlohmann::json::parse(std::ifstream(dir / "campaign.json"));
  EXPECT_EQ(manifest["config"]["budget"], 200);
  for (const char* key : {"version", "compiler", "host"})
    EXPECT_TRUE(manifest["provenance"].contains(key)) << key;
  const CampaignOutcome again = run(kSmallConfig, dir, 1);
  EXPECT_EQ(again.already_done, 18u);
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(lines_of(dir / "results.jsonl").size(), 18u);
}

TEST(Campaign, SameResultsAtAnyJobCount) {
  const fs::path one = fresh_dir("jobs1"), two = fresh_dir("jobs2");
  run(kSmallConfig, one, 1);
  run(kSmallConfig, two, 2);
  EXPECT_EQ(canonical_records(one / "results.jsonl"), canonical_records(two / "results.jsonl"));
}

#ifdef QUADTUNE_HAVE_NLOPT
// NLopt cells run concurrently where NLopt's generator is per thread (Debian's): CRS2 draws from
// it on every step and SBPLX from a random start, so any sharing would change the records.
TEST(Campaign, SameNloptResultsAtAnyJobCount) {
  const char* config = R"({
    "optimizers": [{"name": "nlopt:GN_CRS2_LM"}, {"name": "nlopt:LN_SBPLX"}],
    "problems": ["sphere:3", "rastrigin:2"], "seeds": 3, "budget": 300, "seed": 5})";
  const fs::path one = fresh_dir("nlopt-jobs1"), two = fresh_dir("nlopt-jobs2");
  run(config, one, 1);
  run(config, two, 2);
  EXPECT_EQ(lines_of(two / "results.jsonl").size(), 12u);
  EXPECT_EQ(canonical_records(one / "results.jsonl"), canonical_records(two / "results.jsonl"));
}
#endif

TEST(Campaign, ResumesAfterAPartialLineWithoutLosingOrDuplicatingCells) {
  const fs::path whole = fresh_dir("whole"), cut = fresh_dir("cut");
  run(kSmallConfig, whole, 1);
  run(kSmallConfig, cut, 1, 7);  // interrupted after 7 cells ...
  {
    std::ofstream out(cut / "results.jsonl", std::ios::app);
    out << R"({"optimizer":"pso","options":{"popul)";  // ... in the middle of the 8th record
  }
  std::ostringstream log;
  run_campaign(parse_campaign_config(kSmallConfig, registry()), registry(),
               {cut.string(), 2, false, 0}, log);
  EXPECT_NE(log.str().find("discarding a partial last line"), std::string::npos) << log.str();
  EXPECT_EQ(canonical_records(cut / "results.jsonl"), canonical_records(whole / "results.jsonl"));
}

TEST(Campaign, RefusesADifferentConfigAndACorruptRecord) {
  const fs::path dir = fresh_dir("refuse");
  run(kSmallConfig, dir, 1, 2);
  const std::string other = R"({"optimizers": [{"name": "random"}], "problems": ["sphere:3"]})";
  EXPECT_THROW(run(other, dir, 1), std::invalid_argument);
  // A damaged line that is not the last one is not a kill's leftover: refuse rather than guess.
  std::vector<std::string> lines = lines_of(dir / "results.jsonl");
  {
    std::ofstream out(dir / "results.jsonl", std::ios::trunc);
    out << "garbage\n" << lines[1] << "\n";
  }
  EXPECT_THROW(run(kSmallConfig, dir, 1), std::invalid_argument);
}

// run_cells, the loop that run_campaign and every MPI rank run their cells through.
TEST(Campaign, RunCellsHandsEveryRecordOverOnTheCallingThread) {
  const CampaignConfig config = parse_campaign_config(
      R"({"optimizers": [{"name": "random"}], "problems": ["sphere:2"], "seeds": 2, "budget": 5})",
      registry());
  const std::vector<CampaignCell> cells = campaign_cells(config);
  const std::thread::id caller = std::this_thread::get_id();
  // Cells this short often finish before the second thread has started: run_cells must still
  // return (it once waited for that thread forever).
  for (int round = 0; round < 200; ++round) {
    std::vector<std::string> records;
    bool on_caller = true;
    const std::exception_ptr error = run_cells(
        config, registry(), cells, 4, [&](const std::string& record, std::size_t evaluations) {
          on_caller = on_caller && std::this_thread::get_id() == caller;
          EXPECT_EQ(evaluations, 5u);
          records.push_back(record);
        });
    ASSERT_FALSE(error);
    ASSERT_EQ(records.size(), cells.size());
    ASSERT_TRUE(on_caller);
  }
}

TEST(Campaign, RunCellsStopsWhenPollAsks) {
  const CampaignConfig config = parse_campaign_config(
      R"({"optimizers": [{"name": "random"}], "problems": ["loop:yaw"], "seeds": 20, "budget": 25})",
      registry());
  const std::vector<CampaignCell> cells = campaign_cells(config);
  std::size_t records = 0, polls = 0;
  const std::exception_ptr error = run_cells(
      config, registry(), cells, 1, [&](const std::string&, std::size_t) { ++records; },
      [&] { return ++polls > 0; });
  EXPECT_FALSE(error);
  EXPECT_GE(polls, 1u);
  EXPECT_LT(records, cells.size());
}

// An optimizer that refuses every problem, so that its cells throw.
struct Refusing {
  static constexpr const char* kName = "refusing";
  static constexpr const char* kDescription = "refuses every problem";
  struct Options {
    template <class V>
    void visit(V&) {}
    std::string validate() const { return ""; }
  };
  explicit Refusing(const Options& o) : options_(o) {}
  const Options& options() const { return options_; }
  std::string check(const Problem&) const { return "refuses every problem"; }
  Outcome run(Context&) const { return {}; }
  Options options_;
};

TEST(Campaign, RunCellsReturnsTheFirstError) {
  OptimizerRegistry with_refusing = builtin_optimizers();
  with_refusing.add<Refusing>();
  const CampaignConfig config = parse_campaign_config(
      R"({"optimizers": [{"name": "random"}, {"name": "refusing"}], "problems": ["sphere:2"],
          "seeds": 3, "budget": 5})",
      with_refusing);
  std::size_t records = 0;
  const std::exception_ptr error = run_cells(config, with_refusing, campaign_cells(config), 2,
                                             [&](const std::string&, std::size_t) { ++records; });
  ASSERT_TRUE(error);
  EXPECT_THROW(std::rethrow_exception(error), std::invalid_argument);
  EXPECT_LE(records, 3u);  // the random cells that ran before it
}

// Kill the real command with SIGKILL in the middle, resume it, and compare with a run that was
// never interrupted.
TEST(Campaign, SurvivesSigkillAndResumes) {
  const fs::path whole = fresh_dir("kill-whole"), killed = fresh_dir("kill");
  const fs::path config = fresh_dir("kill-config.json");
  std::ofstream(config) << R"({"optimizers": [{"name": "random", "options": {"batch_size": 5}},
    {"name": "pso", "options": {"population": 5}}], "problems": ["loop:yaw"], "seeds": 3,
    "budget": 25, "seed": 3})";
  const std::string cli = QUADTUNE_CLI;
  ASSERT_EQ(std::system((cli + " campaign " + config.string() + " --quiet --out " + whole.string() +
                         " >/dev/null")
                            .c_str()),
            0);

  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::freopen("/dev/null", "w", stdout);
    // Without lane sharing, so that its cells finish one by one and the kill comes between two
    // (with it, cells in flight share lanes and finish together); the resume shares lanes, and
    // the records must be the same anyway.
    ::execl(cli.c_str(), cli.c_str(), "campaign", config.c_str(), "--quiet", "--out",
            killed.c_str(), "--lane-sharing", "off", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait for a few cells, then kill it mid-campaign.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         (!fs::exists(killed / "results.jsonl") || lines_of(killed / "results.jsonl").size() < 2))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the campaign finished before it could be killed";
  const std::size_t before = lines_of(killed / "results.jsonl").size();
  EXPECT_LT(before, 6u);

  ASSERT_EQ(std::system((cli + " campaign " + config.string() + " --quiet --out " +
                         killed.string() + " >/dev/null 2>&1")
                            .c_str()),
            0);
  EXPECT_EQ(canonical_records(killed / "results.jsonl"),
            canonical_records(whole / "results.jsonl"));
}

}  // namespace
}  // namespace quadtune
