// The report's robustness part (docs/model.md section 10, docs/reports.md): the held_out reader and
// its policy for malformed values, the ranking (failure rate first, then the survivors' mean J,
// medians over seeds, a null after every number), its tables; and in the report of a campaign
// whose records carry held_out, every table and figure, the leader the test computes itself from
// results.jsonl (or, with too few seeds to separate any, none named), and the training problems
// (step and every robust:... one) side by side exactly when two of them are there. A campaign
// without held_out still reports, with one line saying so.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/reports/campaign_data.h"
#include "quadtune/reports/held_out_data.h"
#include "quadtune/reports/robustness.h"
#include "quadtune/reports/robustness_sections.h"
#include "tests/cli_runner.h"
#include "tests/xml_check.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using quadtune::testing::read_text;
using quadtune::testing::write_text;
namespace r = quadtune::reports;

const std::vector<std::string> kTrajectories = {"step", "figure8", "helix", "square"};

// A held_out object of the schema of docs/cli.md with made-up but consistent
// numbers: 32 variants per trajectory, failures drawn so that some trajectories lose every
// variant (their J statistics null, and then the top-level mean_J null too).
json synthetic_held_out(std::mt19937_64& random, double failure_level) {
  json trajectories = json::object();
  unsigned failures = 0;
  double sum_j = 0.0;
  bool all_survive = true;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const std::string& t : kTrajectories) {
    unsigned f = 0;
    for (int v = 0; v < 32; ++v) f += unit(random) < failure_level ? 1 : 0;
    if (unit(random) < 0.04) f = 32;  // now and then a trajectory with no survivor
    json x = {{"flights", 32}, {"failures", f}, {"failure_rate", f / 32.0}};
    if (f == 32) {
      for (const char* key : {"mean_J", "worst_J", "cvar_J", "mean_effort", "mean_saturation"})
        x[key] = nullptr;
      all_survive = false;
    } else {
      const double mean = 0.05 + 0.1 * unit(random);
      x["mean_J"] = mean;
      x["worst_J"] = mean * 1.8;
      x["cvar_J"] = mean * 1.5;
      x["mean_effort"] = 0.1 + unit(random);
      x["mean_saturation"] = 0.2 * unit(random);
      sum_j += mean;
    }
    failures += f;
    trajectories[t] = x;
  }
  json h = {{"distribution", "flight"},
            {"set_seed", 2},
            {"variants", 32},
            {"flights", 128},
            {"failures", failures},
            {"failure_rate", failures / 128.0},
            {"trajectories", trajectories},
            {"seconds", 0.2}};
  h["mean_J"] = all_survive ? json(sum_j / 4.0) : json(nullptr);
  return h;
}

// Per (problem, optimizer), the median over seeds of a held_out key, a null (or absent) after
// every number; computed here independently of the report.
double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  if (n % 2) return v[n / 2];
  const double a = v[n / 2 - 1], b = v[n / 2];
  return std::isinf(a) || std::isinf(b) ? std::numeric_limits<double>::infinity() : (a + b) / 2;
}

// The first-ranked optimizer of `problem` from results.jsonl: the lowest median failure rate,
// then the lowest median mean_J, then the config's order.
// Each optimizer's ranking keys on `problem`, computed from results.jsonl itself: the median
// failure rate, then the median survivors' mean J (a null as infinity), in campaign order.
std::vector<std::pair<std::string, std::pair<double, double>>> keys_from_records(
    const fs::path& campaign, const std::string& problem) {
  const json manifest = json::parse(read_text(campaign / "campaign.json"));
  std::vector<std::string> order;
  for (const json& o : manifest["config"]["optimizers"]) order.push_back(o["name"]);
  std::map<std::string, std::vector<double>> rates, js;
  std::istringstream lines(read_text(campaign / "results.jsonl"));
  std::string line;
  while (std::getline(lines, line)) {
    const json rec = json::parse(line);
    if (rec["problem"] != problem || !rec.contains("held_out")) continue;
    const json& h = rec["held_out"];
    rates[rec["optimizer"]].push_back(h["failure_rate"]);
    js[rec["optimizer"]].push_back(h["mean_J"].is_number()
                                       ? h["mean_J"].get<double>()
                                       : std::numeric_limits<double>::infinity());
  }
  std::vector<std::pair<std::string, std::pair<double, double>>> out;
  for (const std::string& o : order)
    if (rates.count(o)) out.push_back({o, {median_of(rates[o]), median_of(js[o])}});
  return out;
}

std::string leader_from_records(const fs::path& campaign, const std::string& problem) {
  std::string best;
  std::pair<double, double> best_keys;
  for (const auto& [o, keys] : keys_from_records(campaign, problem))
    if (best.empty() || keys < best_keys) {
      best = o;
      best_keys = keys;
    }
  return best;
}

// Each training problem's failure rate over all its records (every optimizer and seed), from
// results.jsonl itself, lowest first.
std::vector<std::pair<double, std::string>> pooled_rates_from_records(const fs::path& campaign) {
  std::map<std::string, std::vector<double>> rates;
  std::istringstream lines(read_text(campaign / "results.jsonl"));
  std::string line;
  while (std::getline(lines, line)) {
    const json rec = json::parse(line);
    const std::string problem = rec["problem"];
    if (!rec.contains("held_out") || (problem != "step" && problem.rfind("robust:", 0) != 0))
      continue;
    rates[problem].push_back(rec["held_out"]["failure_rate"]);
  }
  std::vector<std::pair<double, std::string>> out;
  for (const auto& [problem, v] : rates) {
    double sum = 0.0;
    for (double x : v) sum += x;
    out.push_back({sum / static_cast<double>(v.size()), problem});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g%%", 100.0 * fraction);
  return text;
}

// The side-by-side headline that the records call for: the pooled failure rates, lowest first,
// each with the problem it was trained on.
std::vector<std::string> training_headline_parts(const fs::path& campaign) {
  std::vector<std::string> parts = {
      "## The test set's failure rate, over every optimizer and seed: "};
  for (const auto& [rate, problem] : pooled_rates_from_records(campaign)) {
    parts.push_back(percent(rate) + " [");
    parts.push_back("] trained on " + problem);
  }
  return parts;
}

// The parts appear in `md` in order, on the line of the first.
void expect_in_order(const std::string& md, const std::vector<std::string>& parts) {
  const std::size_t start = md.find(parts.front());
  ASSERT_NE(start, std::string::npos) << parts.front();
  const std::string line = md.substr(start, md.find('\n', start) - start);
  std::size_t at = 0;
  for (const std::string& part : parts) {
    const std::size_t found = line.find(part, at);
    ASSERT_NE(found, std::string::npos) << part << " in " << line;
    at = found + part.size();
  }
}

// --- the reader, the ranking and the tables, in process -----------------------------------------

constexpr const char* kManifest =
    R"({"config": {"optimizers": [{"name": "fpa"}, {"name": "pso"}, {"name": "ga"}],
        "problems": ["step", "robust:step"]}})";

json record(const std::string& optimizer, const std::string& problem, unsigned seed,
            const json& held_out) {
  json j = {{"optimizer", optimizer}, {"problem", problem},      {"seed", seed},
            {"budget", 10},           {"evaluations", 10},       {"wall_s", 0.1},
            {"best_f", 0.05},         {"history", json::array()}};
  if (!held_out.is_null()) j["held_out"] = held_out;
  return j;
}

// held_out with the given top-level failure rate and mean J (null for nullopt); the trajectories
// carry the same rate.
json held_out_with(double rate, std::optional<double> mean_j) {
  json trajectories = json::object();
  const auto failures = static_cast<unsigned>(std::lround(rate * 32));
  for (const std::string& t : kTrajectories)
    trajectories[t] = {{"flights", 32},
                       {"failures", failures},
                       {"failure_rate", failures / 32.0},
                       {"mean_J", mean_j ? json(*mean_j) : json(nullptr)},
                       {"worst_J", mean_j ? json(*mean_j * 2) : json(nullptr)},
                       {"cvar_J", mean_j ? json(*mean_j * 1.5) : json(nullptr)},
                       {"mean_effort", 0.5},
                       {"mean_saturation", 0.01}};
  return {{"distribution", "flight"},
          {"set_seed", 2},
          {"variants", 32},
          {"flights", 128},
          {"failures", failures * 4},
          {"failure_rate", rate},
          {"mean_J", mean_j ? json(*mean_j) : json(nullptr)},
          {"trajectories", trajectories},
          {"seconds", 0.1}};
}

r::CampaignData campaign_of(const std::vector<json>& records) {
  r::CampaignData data;
  r::read_manifest(data, kManifest, "campaign.json");
  std::string text;
  for (const json& j : records) text += j.dump() + "\n";
  r::read_results(data, text, "results.jsonl");
  return data;
}

TEST(RobustnessReport, ReadsHeldOutInTheAgreedOrderAndNullsAsNoSurvivor) {
  std::mt19937_64 random(7);
  json h = synthetic_held_out(random, 0.2);
  h["trajectories"]["helix"]["failures"] = 32;
  h["trajectories"]["helix"]["failure_rate"] = 1.0;
  h["trajectories"]["helix"]["mean_J"] = nullptr;
  h["mean_J"] = nullptr;
  const std::optional<r::HeldOut> parsed = r::parse_held_out(record("fpa", "step", 1, h));
  ASSERT_TRUE(parsed);
  ASSERT_EQ(parsed->trajectories.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(parsed->trajectories[i].name, kTrajectories[i]);
  EXPECT_EQ(parsed->flights, 128u);
  EXPECT_FALSE(parsed->mean_j);
  EXPECT_FALSE(parsed->find("helix")->mean_j);
  EXPECT_DOUBLE_EQ(parsed->find("step")->mean_j.value(),
                   h["trajectories"]["step"]["mean_J"].get<double>());
  // An older record has none; null is the same.
  EXPECT_FALSE(r::parse_held_out(record("fpa", "step", 1, nullptr)));
  EXPECT_FALSE(r::parse_held_out(json::parse(R"({"held_out": null})")));
}

TEST(RobustnessReport, AMalformedHeldOutMakesTheLineNotARecordWithAWarning) {
  std::mt19937_64 random(8);
  const json good = synthetic_held_out(random, 0.1);
  std::vector<json> bad(6, good);
  bad[0]["flights"] = -1;
  bad[1]["trajectories"]["step"]["failures"] = 33;  // more than its 32 flights
  bad[2]["failure_rate"] = 1.5;
  bad[3]["trajectories"]["helix"]["mean_J"] = "fast";
  bad[4] = "not an object";
  bad[5]["trajectories"] = json::array();
  for (const json& b : bad)
    EXPECT_THROW(r::parse_held_out(json{{"held_out", b}}), std::invalid_argument) << b;

  std::vector<json> records = {record("fpa", "step", 1, good)};
  for (const json& b : bad) records.push_back(record("pso", "step", 1, b));
  const r::CampaignData data = campaign_of(records);
  EXPECT_EQ(data.records.size(), 1u);
  ASSERT_EQ(data.warnings.size(), bad.size());
  EXPECT_NE(data.warnings[0].find("line 2 is not a result record ('held_out' flights"),
            std::string::npos)
      << data.warnings[0];
}

TEST(RobustnessReport, RanksByFailureRateThenMeanJWithNullsLastAndTestsAgainstTheBaseline) {
  // fpa fails least; pso and ga fail alike, and ga has the lower J except for a null median.
  std::vector<json> records;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    records.push_back(record("fpa", "step", seed, held_out_with(0.0, 0.09 + 0.001 * seed)));
    records.push_back(record("pso", "step", seed, held_out_with(0.25, 0.06 + 0.001 * seed)));
    // ga: J null on 3 of 5 seeds, so its median J is null and it ranks after pso.
    records.push_back(
        record("ga", "step", seed,
               held_out_with(0.25, seed <= 3 ? std::nullopt : std::optional<double>(0.01))));
  }
  const r::CampaignData data = campaign_of(records);
  const std::optional<r::ProblemRobustness> p = r::analyse_robustness(data, "step", "fpa");
  ASSERT_TRUE(p);
  ASSERT_EQ(p->ranked.size(), 3u);
  EXPECT_EQ(p->ranked[0].optimizer, "fpa");
  EXPECT_EQ(p->ranked[1].optimizer, "pso");
  EXPECT_EQ(p->ranked[2].optimizer, "ga");
  EXPECT_FALSE(p->ranked[2].median_mean_j);
  EXPECT_NEAR(p->ranked[1].median_mean_j.value(), 0.063, 1e-12);
  // Five seeds each, every pso rate above every fpa rate (tied within each sample; exact, the one
  // split of C(10, 5) = 252 on each side: p = 2 / 252); pso and ga have the same rates, so Holm
  // doubles both p-values, and both lose on the failure rate. The baseline is fpa (asked for).
  EXPECT_EQ(p->baseline, "fpa");
  const r::Comparison& pso = p->find("pso")->failure_test.value();
  EXPECT_EQ(pso.verdict, r::Verdict::lost);
  EXPECT_EQ(pso.against, "fpa");
  EXPECT_NEAR(pso.p_value, 2.0 / 252.0, 1e-12);
  EXPECT_DOUBLE_EQ(pso.p_holm, 2 * pso.p_value);
  EXPECT_TRUE(p->floor.can_separate());
  EXPECT_EQ(p->find("ga")->failure_test.value().verdict, r::Verdict::lost);
  EXPECT_FALSE(p->find("fpa")->failure_test);
  // Every table has a row per optimizer and a cell per header.
  for (const r::Table& t :
       {r::robustness_ranking_table(*p), r::failure_table(*p), r::effort_table(*p)}) {
    ASSERT_EQ(t.rows.size(), 3u) << t.caption;
    for (const auto& row : t.rows) EXPECT_EQ(row.size(), t.header.size()) << t.caption;
  }
  EXPECT_EQ(r::robustness_ranking_table(*p).rows[2][6], "no survivor");
  EXPECT_EQ(r::robustness_ranking_table(*p).rows[0][5], "baseline");
  const std::string finding = r::robustness_finding(*p);
  EXPECT_EQ(finding.rfind("fpa fails least, a median 0% [0%, 0%] of step's 128 test flights (5 "
                          "seeds)",
                          0),
            0u)
      << finding;
  // Against another baseline the tests change sides; without one asked for, the leader.
  EXPECT_EQ(r::analyse_robustness(data, "step", "pso")->find("fpa")->failure_test->verdict,
            r::Verdict::won);
  EXPECT_EQ(r::analyse_robustness(data, "step")->baseline, "fpa");
  // No record of robust:step, and so no side-by-side table to make.
  EXPECT_FALSE(r::analyse_robustness(data, "robust:step"));
}

TEST(RobustnessReport, MediansPutNullsAfterEveryNumber) {
  using O = std::optional<double>;
  EXPECT_EQ(r::median_nulls_last({O(1), O(3), O()}).value(), 3.0);
  EXPECT_EQ(r::median_nulls_last({O(1), O(3), O(), O(5)}).value(), 4.0);
  EXPECT_FALSE(r::median_nulls_last({O(1), O(), O()}));
  EXPECT_FALSE(r::median_nulls_last({O(1), O()}));
  EXPECT_FALSE(r::median_nulls_last({}));
  EXPECT_EQ(r::median_of_present({O(1), O(), O()}).value(), 1.0);
}

TEST(RobustnessReport, TheTrainingProblemsStandSideBySideOnTheSameTestSet) {
  // step fails most, robust:step less, robust:step+climb least; a problem that is neither step
  // nor robust (loop:yaw) is not a training problem of the comparison.
  std::vector<json> records;
  for (unsigned seed = 1; seed <= 4; ++seed)
    for (const char* o : {"fpa", "pso", "ga"}) {
      records.push_back(record(o, "step", seed, held_out_with(0.5 + 0.0625 * (seed % 2), 0.1)));
      records.push_back(record(o, "robust:step", seed, held_out_with(0.25, 0.09)));
      records.push_back(
          record(o, "robust:step+climb", seed, held_out_with(seed == 1 ? 0.0625 : 0.0, 0.08)));
      records.push_back(record(o, "loop:yaw", seed, held_out_with(0.9, 0.2)));
    }
  const r::CampaignData data = campaign_of(records);
  std::vector<std::optional<r::ProblemRobustness>> all;
  for (const char* problem : {"robust:step+climb", "loop:yaw", "step", "robust:step"})
    all.push_back(r::analyse_robustness(data, problem));
  std::vector<const r::ProblemRobustness*> pointers;
  for (const auto& p : all) pointers.push_back(&*p);
  const std::optional<r::TrainingComparison> c = r::compare_training(data, pointers);
  ASSERT_TRUE(c);
  // step first, then the robust ones in the order given; loop:yaw left out.
  ASSERT_EQ(c->problems.size(), 3u);
  EXPECT_EQ(c->problems[0].robustness->problem, "step");
  EXPECT_EQ(c->problems[1].robustness->problem, "robust:step+climb");
  EXPECT_EQ(c->problems[2].robustness->problem, "robust:step");
  // Pooled over the 12 records of each: the mean failure rate, and per trajectory the same.
  EXPECT_NEAR(c->problems[0].mean_failure_rate, 0.5 + 0.0625 / 2, 1e-12);
  EXPECT_NEAR(c->problems[1].mean_failure_rate, 0.0625 / 4, 1e-12);
  EXPECT_NEAR(c->problems[2].mean_failure_rate, 0.25, 1e-12);
  EXPECT_EQ(c->problems[0].failure_rates.size(), 12u);
  ASSERT_EQ(c->problems[0].trajectories.size(), 4u);
  EXPECT_NEAR(c->problems[2].trajectories[2].mean_failure_rate, 0.25, 1e-12);
  EXPECT_LE(c->problems[0].failure_interval.low, c->problems[0].mean_failure_rate);
  EXPECT_GE(c->problems[0].failure_interval.high, c->problems[0].mean_failure_rate);
  // Every pair of problems tested on the pooled records (12 against 12, significant), and each
  // optimizer's pairs (4 seeds against 4, Holm over 9 tests: 9 * 2 / 70 > 0.05, so none can be).
  EXPECT_EQ(c->pooled_tests.size(), 3u);
  for (const r::Comparison& t : c->pooled_tests) EXPECT_NE(t.verdict, r::Verdict::tie);
  ASSERT_EQ(c->rows.size(), 3u);
  EXPECT_EQ(c->rows[0].tests.size(), 3u);
  EXPECT_FALSE(c->row_floor.can_separate());
  const r::Table pooled = r::training_table(*c);
  ASSERT_EQ(pooled.rows.size(), 3u);
  for (const auto& row : pooled.rows) EXPECT_EQ(row.size(), pooled.header.size());
  EXPECT_EQ(pooled.header[2], "step");
  EXPECT_EQ(pooled.header.back(), "against robust:step");
  // step's row against robust:step+climb: step's gains fail more; the diagonal has no test.
  EXPECT_EQ(pooled.rows[0][7], "-");
  EXPECT_NE(pooled.rows[0][8].find(", fails more"), std::string::npos) << pooled.rows[0][8];
  EXPECT_NE(pooled.rows[1][7].find(", fails less"), std::string::npos) << pooled.rows[1][7];
  const r::Table per = r::training_optimizer_table(*c);
  ASSERT_EQ(per.rows.size(), 3u);
  for (const auto& row : per.rows) EXPECT_EQ(row.size(), per.header.size());
  EXPECT_EQ(per.header.back(), "robust:step against robust:step+climb");
  // The finding: lowest failure rate first, every pair significant.
  const std::string finding = r::training_finding(*c);
  const std::size_t climb = finding.find("trained on robust:step+climb");
  const std::size_t robust = finding.find("trained on robust:step and");
  const std::size_t nominal = finding.find("trained on step;");
  EXPECT_TRUE(climb < robust && robust < nominal) << finding;
  EXPECT_NE(finding.find("every pair significant"), std::string::npos) << finding;
  // One training problem alone: nothing to set beside it.
  EXPECT_FALSE(r::compare_training(data, {pointers[2]}));
}

// --- the report of a real small campaign
// ----------------------------------------------------------

constexpr const char* kCampaignConfig = R"({
  "optimizers": [{"name": "fpa"}, {"name": "pso", "options": {"population": 8}},
                 {"name": "random"}],
  "problems": ["step", "loop:yaw"], "seeds": 3, "budget": 40, "seed": 12})";
const std::vector<std::string> kOptimizers = {"fpa", "pso", "random"};
const std::vector<std::string> kProblems = {"step", "loop:yaw"};

const fs::path& campaign_dir() {
  static const fs::path dir = [] {
    std::string error;
    const fs::path d =
        quadtune::testing::shared_campaign("robustness-campaign", kCampaignConfig, error);
    if (!error.empty()) ADD_FAILURE() << "campaign failed: " << error;
    return d;
  }();
  return dir;
}

// A copy of the campaign whose records are rewritten by `edit` (a record it returns null for is
// dropped).
template <typename Edit>
fs::path edited_campaign(const std::string& name, Edit edit) {
  const fs::path dir = quadtune::testing::own_folder(name) / "campaign";
  fs::create_directories(dir);
  fs::copy_file(campaign_dir() / "campaign.json", dir / "campaign.json");
  std::istringstream lines(read_text(campaign_dir() / "results.jsonl"));
  std::string line, text;
  while (std::getline(lines, line)) {
    std::vector<json> out = edit(json::parse(line));
    for (const json& j : out) text += j.dump() + "\n";
  }
  write_text(dir / "results.jsonl", text);
  return dir;
}

// Every record with synthetic held_out; with `robust`, each step record also as a robust:step
// one (the same gains, another test-set outcome), as the variants branch's problem writes them.
fs::path campaign_with_held_out(const std::string& name, bool robust) {
  std::mt19937_64 random(2026);
  return edited_campaign(name, [&](json j) {
    const std::string optimizer = j["optimizer"];
    // Different levels per optimizer so that the ranking is not a tie.
    const double level = optimizer == "fpa" ? 0.10 : optimizer == "pso" ? 0.05 : 0.3;
    j["held_out"] = synthetic_held_out(random, level);
    std::vector<json> out = {j};
    if (robust && j["problem"] == "step") {
      json k = j;
      k["problem"] = "robust:step";
      k["held_out"] = synthetic_held_out(random, level / 3);
      out.push_back(k);
    }
    return out;
  });
}

struct Report {
  quadtune::testing::CliRun cli;
  std::string md, html;
  fs::path campaign, dir;
};

// Whether some record of (problem, optimizer) has a held_out mean_J (survivors everywhere).
bool has_test_j(const fs::path& campaign, const std::string& problem,
                const std::string& optimizer) {
  std::istringstream lines(read_text(campaign / "results.jsonl"));
  std::string line;
  while (std::getline(lines, line)) {
    const json rec = json::parse(line);
    if (rec["problem"] == problem && rec["optimizer"] == optimizer && rec.contains("held_out") &&
        rec["held_out"].value("mean_J", json()).is_number())
      return true;
  }
  return false;
}

// The report of `campaign` in a folder of this process's own (the shared campaign's folder is
// every test process's).
Report report_of(const fs::path& campaign) {
  Report rep;
  rep.campaign = campaign;
  rep.dir = quadtune::testing::own_folder("robustness-report-of-" +
                                          campaign.parent_path().filename().string()) /
            "report";
  rep.cli = quadtune::testing::run_quadtune_cli("report " + campaign.string() + " --out " +
                                                rep.dir.string());
  rep.md = read_text(rep.dir / "report.md");
  rep.html = read_text(rep.dir / "index.html");
  return rep;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The robustness part of `problem`: its three sections, its three tables with a row per optimizer
// (in Markdown), its box plot well formed with every optimizer on its axis.
void expect_robustness_part(const Report& rep, const std::string& problem) {
  for (const char* topic : {": robustness on the test set)", ": test-set failures per trajectory)",
                            ": test-set effort and saturation)"})
    EXPECT_EQ(occurrences(rep.md, "(" + problem + topic), 1u) << problem << topic;
  for (const auto& [topic, header] : std::vector<std::pair<std::string, std::string>>{
           {": robustness on the test set)",
            "| rank | optimizer | seeds | median failure rate [95%] |"},
           {": test-set failures per trajectory)", "| optimizer | step | figure8 | helix |"},
           {": test-set effort and saturation)", "| optimizer |"}}) {
    const std::size_t section = rep.md.find("(" + problem + topic);
    const std::size_t next = rep.md.find("\n#", section);
    const std::size_t at = rep.md.find(header, section);
    // No optimizer with a survivor to measure: one line, no table.
    if ((at == std::string::npos || at > next) && topic == ": test-set effort and saturation") {
      EXPECT_NE(rep.md.substr(section, next - section)
                    .find("Rows left out, no survivor in every column: "),
                std::string::npos);
      continue;
    }
    ASSERT_NE(at, std::string::npos) << problem << " " << header;
    // The header, the rule, then a row per optimizer, but for the effort table's optimizers
    // without a survivor anywhere, which its caption names instead.
    std::size_t expected_rows = kOptimizers.size();
    const std::size_t caption = rep.md.rfind("\n*", at);
    const std::string caption_text = rep.md.substr(caption, at - caption);
    if (const std::size_t left = caption_text.find("Rows left out, no survivor in every column: ");
        left != std::string::npos)
      expected_rows -= std::count(caption_text.begin() + static_cast<std::ptrdiff_t>(left),
                                  caption_text.end(), ',') +
                       1;
    std::istringstream rows(rep.md.substr(at));
    std::string row;
    std::getline(rows, row);
    const auto cells = std::count(row.begin(), row.end(), '|');
    std::getline(rows, row);
    for (std::size_t i = 0; i < expected_rows; ++i) {
      ASSERT_TRUE(std::getline(rows, row));
      EXPECT_EQ(std::count(row.begin(), row.end(), '|'), cells) << row;
    }
    ASSERT_TRUE(std::getline(rows, row));
    EXPECT_EQ(row, "") << "more rows than expected under " << header;
  }
  std::string slug = problem;
  std::replace(slug.begin(), slug.end(), ':', '-');
  const fs::path svg = rep.dir / "figures" / (slug + "-test-j.svg");
  ASSERT_TRUE(fs::exists(svg)) << svg;
  const std::string text = read_text(svg);
  const quadtune::testing::XmlCheck xml = quadtune::testing::check_xml(text);
  EXPECT_TRUE(xml.well_formed) << xml.error;
  EXPECT_EQ(xml.root, "svg");
  // On its axis every optimizer with a test-set J on some seed, and only those.
  for (const std::string& o : kOptimizers)
    EXPECT_EQ(text.find(">" + o + "<") != std::string::npos, has_test_j(rep.campaign, problem, o))
        << problem << " " << o;
  EXPECT_NE(rep.html.find("<img src=\"figures/" + slug + "-test-j.svg\""), std::string::npos);
  EXPECT_NE(rep.md.find("](figures/" + slug + "-test-j.svg)"), std::string::npos);
}

// Every problem's robustness part, its leader the one found here from results.jsonl; no
// side-by-side table and no "no held_out" line.
void expect_ranked_report(const fs::path& campaign) {
  const Report rep = report_of(campaign);
  ASSERT_EQ(rep.cli.status, 0) << rep.cli.err;
  EXPECT_EQ(rep.cli.err, "");
  for (const std::string& problem : kProblems) {
    expect_robustness_part(rep, problem);
    const std::string leader = leader_from_records(campaign, problem);
    ASSERT_FALSE(leader.empty());
    // Three seeds and two tests against the baseline: 2 * 2 / C(6, 3) = 0.2, so no difference can
    // be significant and the heading names no winner, only the range measured, from the leader.
    double leader_rate = 0.0;
    for (const auto& [o, keys] : keys_from_records(campaign, problem))
      if (o == leader) leader_rate = keys.first;
    const std::string heading =
        "Median failure rates run from " + percent(leader_rate) + " (" + leader + ") to ";
    EXPECT_NE(rep.md.find("### " + heading), std::string::npos)
        << problem << ": expected " << heading;
    EXPECT_NE(rep.md.find("so few seeds cannot separate them (" + problem + ": robustness on"),
              std::string::npos);
    EXPECT_NE(rep.html.find("<summary>" + heading), std::string::npos);
    EXPECT_NE(rep.md.find("Too few seeds to separate the optimizers' failure rates: with 3 seeds"),
              std::string::npos);
  }
  // Only step is in the campaign: no side-by-side table.
  EXPECT_EQ(rep.md.find("training problems on the same test set"), std::string::npos);
  EXPECT_EQ(rep.md.find("No record of"), std::string::npos);
}

TEST(RobustnessReport, HasEveryRobustnessTableAndFigureAndTheLeaderFromTheRecords) {
  expect_ranked_report(campaign_with_held_out("robust-part", false));
}

// The campaign's own records, held_out written by the campaign runner (problems/held_out.h).
TEST(RobustnessReport, RanksTheHeldOutTestOfARealCampaign) {
  std::istringstream lines(read_text(campaign_dir() / "results.jsonl"));
  std::string line;
  std::size_t records = 0;
  while (std::getline(lines, line)) {
    const json rec = json::parse(line);
    ASSERT_TRUE(rec.contains("held_out")) << line;
    EXPECT_EQ(rec["held_out"]["flights"], 128) << line;
    ++records;
  }
  EXPECT_EQ(records, kOptimizers.size() * kProblems.size() * 3);
  expect_ranked_report(campaign_dir());
}

TEST(RobustnessReport, TheSideBySideTableAppearsWithStepAndRobustStep) {
  const fs::path campaign = campaign_with_held_out("side-by-side", true);
  const Report rep = report_of(campaign);
  ASSERT_EQ(rep.cli.status, 0) << rep.cli.err;
  EXPECT_EQ(occurrences(rep.md, "(training problems on the same test set: step and robust:step)"),
            1u);
  expect_robustness_part(rep, "robust:step");
  const std::vector<std::string> headline = training_headline_parts(campaign);
  expect_in_order(rep.md, headline);
  // The headline comes before every problem's sections, and on the first screen; its tables have
  // a row per training problem and per optimizer.
  EXPECT_LT(rep.md.find(headline.front()), rep.md.find("(problem step)"));
  EXPECT_LT(rep.md.find("- The test set's failure rate"), rep.md.find("## Contents"));
  EXPECT_NE(rep.md.find("| trained on | records | step | figure8 | helix | square | all test "
                        "flights | against step | against robust:step |"),
            std::string::npos);
  const std::size_t table =
      rep.md.find("| optimizer | step-trained | robust:step-trained | robust:step against step |");
  ASSERT_NE(table, std::string::npos);
  for (const std::string& o : kOptimizers) {
    const std::size_t row = rep.md.find("| " + o + " | ", table);
    ASSERT_NE(row, std::string::npos) << o;
    EXPECT_NE(rep.md.substr(row, rep.md.find('\n', row) - row).find(" (3) |"), std::string::npos);
  }
}

// A real campaign on step and robust:step: the headline from the runner's own records.
TEST(RobustnessReport, TheSideBySideTableOfARealStepAndRobustStepCampaign) {
  std::string error;
  const fs::path campaign =
      quadtune::testing::shared_campaign("robustness-side-by-side-campaign",
                                         R"({"optimizers": [{"name": "fpa"}, {"name": "random"}],
          "problems": ["step", "robust:step"], "seeds": 2, "budget": 20, "seed": 5})",
                                         error);
  ASSERT_EQ(error, "");
  const Report rep = report_of(campaign);
  ASSERT_EQ(rep.cli.status, 0) << rep.cli.err;
  ASSERT_FALSE(leader_from_records(campaign, "step").empty());
  ASSERT_FALSE(leader_from_records(campaign, "robust:step").empty());
  expect_in_order(rep.md, training_headline_parts(campaign));
  const std::size_t table = rep.md.find("| optimizer | step-trained | robust:step-trained |");
  ASSERT_NE(table, std::string::npos);
  for (const char* o : {"fpa", "random"}) {
    const std::size_t row = rep.md.find("| " + std::string(o) + " | ", table);
    ASSERT_NE(row, std::string::npos) << o;
    EXPECT_NE(rep.md.substr(row, rep.md.find('\n', row) - row).find(" (2) |"), std::string::npos);
  }
}

TEST(RobustnessReport, ACampaignWithoutHeldOutSaysSoInOneLine) {
  const fs::path campaign = edited_campaign("no-held-out", [](json j) {
    j.erase("held_out");
    return std::vector<json>{j};
  });
  const Report rep = report_of(campaign);
  ASSERT_EQ(rep.cli.status, 0) << rep.cli.err;
  for (const std::string& problem : kProblems) {
    const std::string line = "### No record of " + problem + " holds a held-out test";
    EXPECT_EQ(occurrences(rep.md, line), 1u) << line;
  }
  EXPECT_EQ(rep.md.find("robustness on the test set"), std::string::npos);
  EXPECT_FALSE(fs::exists(rep.dir / "figures" / "step-test-j.svg"));
}

}  // namespace
