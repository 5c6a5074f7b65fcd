// The report's robustness part (MODEL.md section 10, DESIGN.md section 7): the held_out reader and
// its policy for malformed values, the ranking (failure rate first, then the survivors' mean J,
// medians over seeds, a null after every number), its tables; and in the report of a campaign
// whose records carry held_out, every table and figure, the leader the test computes itself from
// results.jsonl, and the nominal-against-robust table exactly when step and robust:step are both
// there. A campaign without held_out still reports, with one line saying so.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

#include "reports/campaign_data.h"
#include "reports/held_out.h"
#include "reports/robustness.h"
#include "reports/robustness_sections.h"
#include "tests/cli_runner.h"
#include "tests/xml_check.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using quadtune::testing::read_text;
using quadtune::testing::write_text;
namespace r = quadtune::reports;

const std::vector<std::string> kTrajectories = {"step", "figure8", "helix", "square"};

// A held_out object of the agreed schema (INTERFACES.md section 2) with made-up but consistent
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

// The side-by-side headline that the records call for.
std::string training_headline_from_records(const fs::path& campaign) {
  const auto nominal_keys = keys_from_records(campaign, "step");
  bool all_tied = nominal_keys.size() > 1;
  for (const auto& k : nominal_keys) all_tied = all_tied && k.second == nominal_keys[0].second;
  const std::string nominal = leader_from_records(campaign, "step");
  const std::string robust = leader_from_records(campaign, "robust:step");
  if (nominal == robust)
    return "## Robust training does not change the winner: " + nominal + " ranks first";
  if (all_tied)
    return "## Robust training finds a winner where nominal training has none: trained on step, "
           "every optimizer ties";
  return "## Robust training changes the winner: " + nominal + " ranks first trained on step";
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

TEST(RobustnessReport, RanksByFailureRateThenMeanJWithNullsLastAndTestsAgainstFpa) {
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
  const std::optional<r::ProblemRobustness> p = r::analyse_robustness(data, "step");
  ASSERT_TRUE(p);
  ASSERT_EQ(p->ranked.size(), 3u);
  EXPECT_EQ(p->ranked[0].optimizer, "fpa");
  EXPECT_EQ(p->ranked[1].optimizer, "pso");
  EXPECT_EQ(p->ranked[2].optimizer, "ga");
  EXPECT_FALSE(p->ranked[2].median_mean_j);
  EXPECT_NEAR(p->ranked[1].median_mean_j.value(), 0.063, 1e-12);
  // Five seeds each, every pso rate above every fpa rate (tied within each sample, so the normal
  // approximation: z = 12 / sqrt(25 / 12 (11 - 240 / 90)), p = 0.0040); pso and ga have the same
  // rates, so Holm doubles both p-values, and both lose on the failure rate.
  const r::Comparison& pso = p->find("pso")->failure_test.value();
  EXPECT_EQ(pso.verdict, r::Verdict::lost);
  EXPECT_NEAR(pso.p_value, 0.00397, 5e-5);
  EXPECT_DOUBLE_EQ(pso.p_holm, 2 * pso.p_value);
  EXPECT_EQ(p->find("ga")->failure_test.value().verdict, r::Verdict::lost);
  EXPECT_FALSE(p->find("fpa")->failure_test);
  // Every table has a row per optimizer and a cell per header.
  for (const r::Table& t :
       {r::robustness_ranking_table(*p), r::failure_table(*p), r::effort_table(*p)}) {
    ASSERT_EQ(t.rows.size(), 3u) << t.caption;
    for (const auto& row : t.rows) EXPECT_EQ(row.size(), t.header.size()) << t.caption;
  }
  EXPECT_EQ(r::robustness_ranking_table(*p).rows[2][8], "no survivor");
  EXPECT_EQ(r::robustness_finding(*p).rfind("fpa ranks first on step's test set", 0), 0u);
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

TEST(RobustnessReport, TheTrainingTableSaysWhetherTheWinnerChanges) {
  std::vector<json> records;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    // On step pso leads; robust:step lowers ga's failures below everyone's.
    records.push_back(record("fpa", "step", seed, held_out_with(0.5, 0.1)));
    records.push_back(record("pso", "step", seed, held_out_with(0.25, 0.08)));
    records.push_back(record("ga", "step", seed, held_out_with(0.75, 0.07)));
    records.push_back(record("fpa", "robust:step", seed, held_out_with(0.25, 0.1)));
    records.push_back(record("pso", "robust:step", seed, held_out_with(0.25, 0.09)));
    records.push_back(record("ga", "robust:step", seed, held_out_with(0.0, 0.09)));
  }
  const r::CampaignData data = campaign_of(records);
  const auto nominal = r::analyse_robustness(data, "step");
  const auto robust = r::analyse_robustness(data, "robust:step");
  ASSERT_TRUE(nominal && robust);
  const r::TrainingComparison c = r::compare_training(data, *nominal, *robust);
  ASSERT_EQ(c.rows.size(), 3u);
  const r::Table t = r::training_table(c);
  for (const auto& row : t.rows) EXPECT_EQ(row.size(), t.header.size());
  EXPECT_EQ(t.rows[2][0], "ga");
  EXPECT_EQ(t.rows[2][4], "3");  // last on step
  EXPECT_EQ(t.rows[2][8], "1");  // first on robust:step
  const std::string finding = r::training_finding(c);
  EXPECT_EQ(finding.rfind("Robust training changes the winner: pso ranks first trained on step", 0),
            0u)
      << finding;
  EXPECT_NE(finding.find("ga trained on robust:step"), std::string::npos) << finding;
  EXPECT_NE(finding.find("lowers the median failure rate for 2 of 3 optimizers"), std::string::npos)
      << finding;

  // Every step-trained optimizer failing every flight: no winner on step to name.
  std::vector<json> all_fail;
  for (unsigned seed = 1; seed <= 4; ++seed)
    for (const char* o : {"fpa", "pso", "ga"}) {
      all_fail.push_back(record(o, "step", seed, held_out_with(1.0, std::nullopt)));
      all_fail.push_back(
          record(o, "robust:step", seed, held_out_with(std::string(o) == "ga" ? 0.0 : 0.5, 0.1)));
    }
  const r::CampaignData tied = campaign_of(all_fail);
  const auto tied_nominal = r::analyse_robustness(tied, "step");
  const auto tied_robust = r::analyse_robustness(tied, "robust:step");
  ASSERT_TRUE(tied_nominal && tied_robust);
  const std::string none =
      r::training_finding(r::compare_training(tied, *tied_nominal, *tied_robust));
  EXPECT_EQ(none.rfind("Robust training finds a winner where nominal training has none: trained on "
                       "step, every optimizer ties on the test set",
                       0),
            0u)
      << none;
  EXPECT_NE(none.find("ga ranks first"), std::string::npos) << none;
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
  for (const char* header : {"| rank | optimizer | seeds | median failure rate |",
                             "| optimizer | step: failure rate | figure8: failure rate |",
                             "| optimizer | step: effort | figure8: effort |"}) {
    const std::size_t at = rep.md.find(header, rep.md.find("(" + problem + ": robustness on"));
    ASSERT_NE(at, std::string::npos) << problem << " " << header;
    // The header, the rule, then a row per optimizer.
    std::istringstream rows(rep.md.substr(at));
    std::string row;
    std::getline(rows, row);
    const auto cells = std::count(row.begin(), row.end(), '|');
    std::getline(rows, row);
    for (std::size_t i = 0; i < kOptimizers.size(); ++i) {
      ASSERT_TRUE(std::getline(rows, row));
      EXPECT_EQ(std::count(row.begin(), row.end(), '|'), cells) << row;
    }
    ASSERT_TRUE(std::getline(rows, row));
    EXPECT_EQ(row, "") << "more rows than optimizers under " << header;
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
    EXPECT_NE(rep.md.find("### " + leader + " ranks first on " + problem + "'s test set ("),
              std::string::npos)
        << problem << ": expected " << leader;
    EXPECT_NE(rep.html.find("<h3>" + leader + " ranks first on " + problem + "'s test set ("),
              std::string::npos);
  }
  // Only step is in the campaign: no side-by-side table.
  EXPECT_EQ(rep.md.find("nominal against robust training"), std::string::npos);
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
  EXPECT_EQ(occurrences(rep.md, "(nominal against robust training, step and robust:step)"), 1u);
  expect_robustness_part(rep, "robust:step");
  const std::string headline = training_headline_from_records(campaign);
  EXPECT_NE(rep.md.find(headline), std::string::npos) << headline;
  // The headline comes before every problem's sections; its table has a row per optimizer.
  EXPECT_LT(rep.md.find(headline), rep.md.find("(problem step)"));
  const std::size_t table = rep.md.find("| optimizer | step-trained: seeds |");
  ASSERT_NE(table, std::string::npos);
  for (const std::string& o : kOptimizers)
    EXPECT_NE(rep.md.find("| " + o + " | 3 |", table), std::string::npos) << o;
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
  const std::string headline = training_headline_from_records(campaign);
  EXPECT_EQ(occurrences(rep.md, headline), 1u) << headline;
  const std::size_t table = rep.md.find("| optimizer | step-trained: seeds |");
  ASSERT_NE(table, std::string::npos);
  for (const char* o : {"fpa", "random"})
    EXPECT_NE(rep.md.find("| " + std::string(o) + " | 2 |", table), std::string::npos) << o;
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
