// `quadtune report` (docs/cli.md, docs/reports.md and docs/guarantees.md): the report of a small
// campaign that the test runs itself has every table and figure, well formed, with headings
// computed from the data; bad input exits with status 2 and one line, and never leaves half a
// report.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli_runner.h"
#include "tests/xml_check.h"

namespace {

namespace fs = std::filesystem;

struct CliResult {
  int status = -1;
  std::string out, err;
};

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

const fs::path& work_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::path(QUADTUNE_TEST_WORK_DIR) / "report";
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// A folder of this test process's own.
fs::path scratch(const std::string& name) {
  const fs::path dir = work_dir() / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

CliResult run_quadtune(const std::string& args) {
  const fs::path dir = scratch("cli");
  const std::string command = std::string(QUADTUNE_CLI) + " " + args + " >" +
                              (dir / "out").string() + " 2>" + (dir / "err").string();
  const int raw = std::system(command.c_str());
  CliResult r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(dir / "out"),
              read_file(dir / "err")};
  fs::remove_all(dir);
  return r;
}

int line_count(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// Four optimizers with fpa, the joint problem and a per-loop one, 3 seeds, budget 60: a few
// seconds. Every test process shares the one campaign; a lock keeps two from writing it at once,
// and a finished campaign is only resumed (nothing to run).
constexpr const char* kCampaignConfig = R"({
  "optimizers": [{"name": "fpa"}, {"name": "pso", "options": {"population": 10}},
                 {"name": "ga", "options": {"population": 10}}, {"name": "random"}],
  "problems": ["step", "loop:yaw"], "seeds": 3, "budget": 60, "seed": 4})";
const std::vector<std::string> kOptimizers = {"fpa", "pso", "ga", "random"};
const std::vector<std::string> kProblems = {"step", "loop:yaw"};

const fs::path& campaign_dir() {
  static const fs::path dir = [] {
    work_dir();
    std::string error;
    const fs::path d =
        quadtune::testing::shared_campaign("report/campaign", kCampaignConfig, error);
    if (!error.empty()) ADD_FAILURE() << "campaign failed: " << error;
    return d;
  }();
  return dir;
}

std::string slug(const std::string& problem) {
  std::string s = problem;
  std::replace(s.begin(), s.end(), ':', '-');
  return s;
}

// The figures a problem must have: the fixed-target and fixed-budget plots, its data and
// performance profiles, and for these quadrotor problems the paper's three figures on its three
// trajectories, and the box plot of test-set J of the robustness part.
std::vector<std::string> expected_figures(const std::string& problem) {
  const std::string p = "figures/" + slug(problem) + "-";
  std::vector<std::string> files = {p + "ecdf-evaluations.svg", p + "ecdf-seconds.svg",
                                    p + "convergence.svg",      p + "final-j.svg",
                                    p + "data-profiles.svg",    p + "performance-profiles.svg"};
  for (const char* scenario : {"figure8", "helix", "square"})
    for (const char* kind : {"inputs", "attitude", "path"})
      files.push_back(p + scenario + "-" + kind + ".svg");
  // The records carry held_out: the robustness part's box plot of test-set J.
  files.push_back(p + "test-j.svg");
  return files;
}

std::vector<std::string> matches(const std::string& text, const std::string& pattern) {
  std::vector<std::string> out;
  const std::regex re(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1].str());
  return out;
}

struct Report {
  CliResult cli;
  fs::path dir;
};

Report make_report(const std::string& name, const std::string& extra = "") {
  const fs::path out = scratch(name) / "report";
  return {
      run_quadtune("report " + campaign_dir().string() + " --out " + out.string() + " " + extra),
      out};
}

// Median final J per optimizer on `problem`, straight from the records.
std::map<std::string, double> medians_from_records(const std::string& problem) {
  std::map<std::string, std::vector<double>> values;
  std::istringstream lines(read_file(campaign_dir() / "results.jsonl"));
  std::string line;
  while (std::getline(lines, line)) {
    const nlohmann::json r = nlohmann::json::parse(line);
    if (r.at("problem") == problem) values[r.at("optimizer")].push_back(r.at("best_f"));
  }
  std::map<std::string, double> medians;
  for (auto& [optimizer, v] : values) {
    std::sort(v.begin(), v.end());
    medians[optimizer] =
        v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
  }
  return medians;
}

// "helix" for "figures/step-helix-inputs.svg" (a paper figure), else "".
std::string paper_figure_scenario(const std::string& figure) {
  for (const char* scenario : {"figure8", "helix", "square"})
    for (const char* kind : {"-inputs.svg", "-attitude.svg", "-path.svg"})
      // Built by appending (GCC 12 warns falsely on "-" + std::string(...)).
      if (std::string suffix = std::string(1, '-').append(scenario).append(kind);
          figure.ends_with(suffix))
        return scenario;
  return "";
}

std::string problem_of(const std::string& figure) {
  for (const std::string& problem : kProblems)
    if (figure.starts_with("figures/" + slug(problem) + "-")) return problem;
  return "";
}

// J on `scenario` of each optimizer's best gains, from the Markdown generalisation table of
// `problem` (a diverged flight's cell reads "DIVERGED at t = ... s (J ...)").
std::map<std::string, double> generalisation_j(const std::string& md, const std::string& problem,
                                               const std::string& scenario) {
  std::map<std::string, double> out;
  const std::size_t section =
      md.find("(" + problem + ": the paper's trajectories, flown once, nominally)");
  const std::size_t header = md.find("| gains | seed |", section);
  if (section == std::string::npos || header == std::string::npos) return out;
  std::istringstream lines(md.substr(header));
  std::string line;
  std::vector<std::string> columns;
  for (int n = 0; std::getline(lines, line) && line.starts_with("|"); ++n) {
    std::vector<std::string> cells;
    std::istringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');)
      cells.push_back(cell.substr(1, cell.size() - 2));
    if (n == 0) columns = cells;
    if (n < 2 || cells.empty() || cells[0] == "paper gains") continue;
    for (std::size_t c = 0; c < columns.size() && c < cells.size(); ++c)
      if (columns[c] == "J on " + scenario) {
        const std::size_t j = cells[c].find("(J ");
        out[cells[0]] = std::stod(j == std::string::npos ? cells[c] : cells[c].substr(j + 3));
      }
  }
  return out;
}

TEST(Report, HasEveryTableAndFigureWellFormed) {
  const Report report = make_report("full");
  ASSERT_EQ(report.cli.status, 0) << report.cli.err;
  // stdout is the one line naming index.html.
  EXPECT_EQ(report.cli.out, (report.dir / "index.html").string() + "\n");

  // The profiles over all problems, then each problem's figures.
  std::vector<std::string> figures = {"figures/all-data-profiles.svg",
                                      "figures/all-performance-profiles.svg"};
  for (const std::string& problem : kProblems)
    for (const std::string& figure : expected_figures(problem)) figures.push_back(figure);
  const std::string md = read_file(report.dir / "report.md");
  for (const std::string& figure : figures) {
    const fs::path svg = report.dir / figure;
    ASSERT_TRUE(fs::exists(svg)) << figure;
    const std::string text = read_file(svg);
    ASSERT_GT(text.size(), 500u) << figure;
    const quadtune::testing::XmlCheck xml = quadtune::testing::check_xml(text);
    EXPECT_TRUE(xml.well_formed) << figure << ": " << xml.error;
    EXPECT_EQ(xml.root, "svg") << figure;
    // Every optimizer appears in the legend of every figure (the box plot's on its axis), but
    // the paper's figures show the best three on their trajectory and the paper's gains.
    const std::string scenario = paper_figure_scenario(figure);
    // The test-set box plot leaves out an optimizer without a single seed that has survivors
    // everywhere; tests/test_robustness_report.cpp checks its axis against the records.
    if (figure.ends_with("test-j.svg")) continue;
    if (scenario.empty()) {
      for (const std::string& optimizer : kOptimizers)
        EXPECT_NE(text.find(">" + optimizer), std::string::npos) << optimizer << " in " << figure;
      continue;
    }
    const std::map<std::string, double> j = generalisation_j(md, problem_of(figure), scenario);
    ASSERT_EQ(j.size(), kOptimizers.size()) << figure;
    EXPECT_NE(text.find(">paper gains"), std::string::npos) << figure;
    std::vector<std::string> shown, hidden;
    for (const std::string& optimizer : kOptimizers)
      (text.find(">" + optimizer) != std::string::npos ? shown : hidden).push_back(optimizer);
    EXPECT_EQ(shown.size(), 3u) << figure;
    // No optimizer left out tracks better than one shown (J as the table rounds it).
    for (const std::string& s : shown)
      for (const std::string& h : hidden) EXPECT_LE(j.at(s), j.at(h)) << s << " over " << h;
  }
  // No temporary file is left behind: only the expected figures.
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(report.dir))
    if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), report.dir).string());
  std::set<std::string> expected = {"index.html", "report.md"};
  for (const std::string& figure : figures) expected.insert(figure);
  EXPECT_EQ(files, expected);
  for (const auto& entry : fs::directory_iterator(report.dir.parent_path()))
    EXPECT_EQ(entry.path().filename(), "report") << "left beside the report: " << entry.path();

  // The HTML: the tables of each problem (accuracy, targets, statistics, cost, generalisation),
  // the ranking across the two problems, provenance; every image an existing figure; no network.
  const std::string html = read_file(report.dir / "index.html");
  EXPECT_GE(matches(html, "(<table>)").size(), 5u * kProblems.size() + 2);
  for (const char* header : {"median J", "IQR", "diverged best points", "ERT (evaluations)",
                             "p (Holm)", "optimizer overhead per evaluation", "cost per run",
                             "wall time per run (context)", "J on helix", "mean rank"})
    EXPECT_NE(html.find(header), std::string::npos) << header;
  const std::vector<std::string> images = matches(html, "<img src=\"([^\"]+)\"");
  EXPECT_EQ(images.size(), expected.size() - 2);
  for (const std::string& image : images) EXPECT_TRUE(fs::exists(report.dir / image)) << image;
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  // No checking text in the page (tests/report/run_browser_test.cmake checks it from outside),
  // and the title is the campaign folder's path where the config has no name.
  EXPECT_EQ(html.find("Page check"), std::string::npos);
  EXPECT_NE(
      html.find("<title>quadtune report: " + fs::absolute(campaign_dir()).string() + "</title>"),
      std::string::npos);

  // The Markdown: the same figures by relative link, and pipe tables.
  const std::vector<std::string> links = matches(md, R"(!\[[^\]]*\]\(([^)]+)\))");
  EXPECT_EQ(links.size(), images.size());
  for (const std::string& link : links) {
    EXPECT_FALSE(fs::path(link).is_absolute()) << link;
    EXPECT_TRUE(fs::exists(report.dir / link)) << link;
  }
  EXPECT_NE(md.find("| optimizer | runs | median J |"), std::string::npos);

  // Provenance from campaign.json.
  const nlohmann::json manifest =
      nlohmann::json::parse(read_file(campaign_dir() / "campaign.json"));
  for (const char* key : {"version", "host", "started"})
    EXPECT_NE(md.find(manifest["provenance"][key].get<std::string>()), std::string::npos) << key;
}

std::string printed(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

TEST(Report, HeadingsOpenWithFindingsFromTheDataAndARerunReplacesTheReport) {
  const Report report = make_report("findings");
  ASSERT_EQ(report.cli.status, 0) << report.cli.err;
  const std::string md = read_file(report.dir / "report.md");
  for (const std::string& problem : kProblems) {
    const std::map<std::string, double> medians = medians_from_records(problem);
    ASSERT_EQ(medians.size(), kOptimizers.size());
    const auto best =
        std::min_element(medians.begin(), medians.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    // Three seeds and three tests against fpa: the least Holm p is 3 * 2 / C(6, 3) = 0.3, so the
    // accuracy heading names no winner, only the range measured from the lowest median, found
    // here independently.
    const std::string heading = "### Median final J over 3 seeds runs from " +
                                printed("%.4g", best->second) + " (" + best->first + ")";
    const std::size_t at = md.find(heading);
    ASSERT_NE(at, std::string::npos) << problem << ": expected '" << heading << "'";
    EXPECT_NE(md.find("so few seeds cannot separate them (" + problem + ": accuracy)", at),
              std::string::npos);
    EXPECT_NE(md.find("### So few seeds cannot separate any optimizer from fpa (rank-sum, Holm, 3 "
                      "seeds) (" +
                      problem + ": statistics)"),
              std::string::npos);
    EXPECT_NE(md.find("Too few seeds to separate the optimizers' final J: with 3 seeds the "
                      "smallest rank-sum p is 0.1, 0.3 after Holm over 3 comparisons, above 0.05; "
                      "5 seeds could reach it."),
              std::string::npos);
  }
  // Every heading below the title opens with a sentence, not a bare topic.
  for (const std::string& heading : matches(md, "\n#{2,3} ([^\n]+)")) {
    if (heading == "Provenance" || heading == "Contents") continue;
    EXPECT_GT(heading.size(), 25u) << heading;
  }

  // Run again into the same REPORTDIR, the report is replaced whole: nothing of the old one stays.
  write_file(report.dir / "figures" / "stale.svg", "<svg/>");
  const CliResult again =
      run_quadtune("report " + campaign_dir().string() + " --out " + report.dir.string());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_FALSE(fs::exists(report.dir / "figures" / "stale.svg"));
  // The same but for the timed cost of the problems, which the report measures afresh.
  const auto without_costs = [](const std::string& text) {
    return std::regex_replace(text, std::regex("[0-9.]+ (ns|us|ms|s)\\b"), "T");
  };
  EXPECT_EQ(without_costs(read_file(report.dir / "report.md")), without_costs(md));
}

// A copy of the campaign whose records are rewritten by `edit`, and whose config by `manifest`.
template <typename Edit>
fs::path edited_campaign(const std::string& name, Edit edit,
                         const std::function<void(nlohmann::json&)>& manifest = {}) {
  const fs::path dir = scratch(name) / "campaign";
  fs::create_directories(dir);
  nlohmann::json m = nlohmann::json::parse(read_file(campaign_dir() / "campaign.json"));
  if (manifest) manifest(m);
  write_file(dir / "campaign.json", m.dump(2));
  std::istringstream lines(read_file(campaign_dir() / "results.jsonl"));
  std::string line, text;
  while (std::getline(lines, line))
    for (const nlohmann::json& j : edit(nlohmann::json::parse(line))) text += j.dump() + "\n";
  write_file(dir / "results.jsonl", text);
  return dir;
}

// Twelve seeds of step, pso always far below the rest: the finding names it, and the test
// against fpa says it is significantly lower, with the seeds named.
TEST(Report, EnoughSeedsNameTheWinnerAndTheTest) {
  const fs::path campaign = edited_campaign("twelve-seeds", [](nlohmann::json j) {
    std::vector<nlohmann::json> out;
    if (j["problem"] != "step") return out;
    for (int copy = 0; copy < 4; ++copy) {
      nlohmann::json k = j;
      k["seed"] = j["seed"].get<std::uint64_t>() + static_cast<std::uint64_t>(copy);
      const double base = k["optimizer"] == "pso" ? 0.05 : 0.5;
      k["best_f"] = base + 0.001 * (copy + 1) + 1e-6 * (j["seed"].get<std::uint64_t>() % 997);
      k["history"] = nlohmann::json::array({nlohmann::json::array({1, k["best_f"]})});
      out.push_back(k);
    }
    return out;
  });
  const CliResult r = run_quadtune("report " + campaign.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string md = read_file(campaign / "report" / "report.md");
  EXPECT_NE(md.find("### pso has the lowest median final J, 0.05"), std::string::npos);
  EXPECT_NE(md.find(" over 12 seeds, against 0.5"), std::string::npos);
  EXPECT_NE(md.find("for fpa (the baseline) (step: accuracy)"), std::string::npos);
  EXPECT_NE(md.find("### Against fpa (rank-sum, Holm, 12 seeds), pso is significantly lower"),
            std::string::npos);
  // The first screen says who, by how much and that it is significant.
  const std::size_t answers = md.find("| step | 12 seeds, budget 60 | pso, median J 0.05");
  ASSERT_NE(answers, std::string::npos);
  EXPECT_LT(answers, md.find("## Contents"));
  const std::string row = md.substr(answers, md.find('\n', answers) - answers);
  EXPECT_NE(row.find("| fpa (baseline) 0.5"), std::string::npos) << row;
  EXPECT_NE(row.find("| yes: p (Holm) "), std::string::npos) << row;
}

TEST(Report, CostsComeFromAGoogleBenchmarkFileWhenGiven) {
  const fs::path bench = scratch("bench") / "bench.json";
  // As quadtune-bench writes them: the problem's own cost per point on the scalar and the batch
  // path of step.
  write_file(bench, R"({"context": {"git_revision": "abc123"}, "benchmarks": [
    {"name": "BM_StepEvaluation", "run_type": "iteration", "iterations": 100, "real_time": 3.0,
     "cpu_time": 3.0, "time_unit": "ms", "s_per_eval": 0.003},
    {"name": "BM_StepBatch/8", "run_type": "iteration", "iterations": 100, "real_time": 3.2,
     "cpu_time": 3.2, "time_unit": "ms", "s_per_eval": 0.0004}]})");
  const Report report = make_report("with-bench", "--bench " + bench.string());
  ASSERT_EQ(report.cli.status, 0) << report.cli.err;
  const std::string md = read_file(report.dir / "report.md");
  // Every optimizer of this campaign sends its points down the batch path: only that one is priced.
  EXPECT_NE(md.find("The problem's own cost per evaluation on step: batch path 400 us per point "
                    "(8 points a call) (batch: Google Benchmark BM_StepBatch/8)."),
            std::string::npos);
  EXPECT_NE(md.find("abc123"), std::string::npos);
  // Each optimizer's cost per run on step, computed here from its records and the benchmark: its
  // own CPU time plus its points' cost on their paths (those answered from the run's memory cost
  // no flight), median over the seeds.
  std::map<std::string, std::vector<double>> per_run;
  std::istringstream lines(read_file(campaign_dir() / "results.jsonl"));
  std::string line;
  while (std::getline(lines, line)) {
    const nlohmann::json rec = nlohmann::json::parse(line);
    if (rec["problem"] != "step") continue;
    const nlohmann::json& calls = rec["cost"]["calls"];
    per_run[rec["optimizer"]].push_back(rec["cost"]["optimizer_cpu_s"].get<double>() +
                                        0.003 * (calls["objective"].get<double>() -
                                                 calls["repeated"]["objective"].get<double>() +
                                                 calls["residuals"].get<double>()) +
                                        0.0004 * (calls["batch_points"].get<double>() -
                                                  calls["repeated"]["batch_points"].get<double>()));
  }
  const std::size_t table =
      md.find("| optimizer | evaluations (mean) | paths |", md.find("(step: cost)"));
  ASSERT_NE(table, std::string::npos);
  for (auto& [optimizer, v] : per_run) {
    std::sort(v.begin(), v.end());
    const double seconds = v[1];  // three seeds
    const std::string cell =
        seconds >= 1 ? printed("%.3g s", seconds) : printed("%.3g ms", seconds * 1e3);
    const std::size_t row = md.find("| " + optimizer + " | ", table);
    ASSERT_NE(row, std::string::npos) << optimizer;
    EXPECT_NE(md.substr(row, md.find('\n', row) - row).find("| " + cell + " |"), std::string::npos)
        << optimizer << ": " << cell << " in " << md.substr(row, md.find('\n', row) - row);
  }
  // loop:yaw is not in the benchmark: its cost is timed by the report.
  EXPECT_NE(md.find("The problem's own cost per evaluation on loop:yaw: batch path"),
            std::string::npos);
  EXPECT_NE(md.find("(batch: timed by the report, thread CPU time over at least 0.2 s a path)"),
            std::string::npos);
}

TEST(Report, ACorruptLineIsSkippedWithAWarningNamingIt) {
  const fs::path dir = scratch("corrupt") / "campaign";
  fs::create_directories(dir);
  fs::copy_file(campaign_dir() / "campaign.json", dir / "campaign.json");
  std::istringstream lines(read_file(campaign_dir() / "results.jsonl"));
  std::string line, text;
  for (int n = 1; std::getline(lines, line); ++n) {
    // Line 3 is not JSON; the record after it carries a field from the future, which is ignored.
    if (n == 3) {
      text += "{\"optimizer\": \"pso\", oops\n";
      line.insert(1, "\"from_a_later_version\": {\"x\": [1, 2]}, ");
    }
    text += line + "\n";
  }
  write_file(dir / "results.jsonl", text);
  const CliResult r = run_quadtune("report " + dir.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("line 3 is not a result record"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "report" / "index.html"));  // the default REPORTDIR
  const std::string md = read_file(dir / "report" / "report.md");
  EXPECT_NE(md.find("line 3"), std::string::npos);
  // Every record is used, the one with the unknown field included.
  EXPECT_NE(md.find("24 runs of 4 optimizers on 2 problems"), std::string::npos);
}

// f_ref of a problem, read from the repository's file independently of the report.
double reference_optimum(const std::string& problem) {
  const nlohmann::json file = nlohmann::json::parse(
      read_file(fs::path(QUADTUNE_SOURCE_DIR) / "configs" / "reference_optima.json"));
  return file["problems"][problem]["f_ref"];
}

TEST(Report, FixedTargetsComeFromTheReferenceOptimaAndTheProfilesAreExplained) {
  const Report report = make_report("targets");
  ASSERT_EQ(report.cli.status, 0) << report.cli.err;
  const std::string md = read_file(report.dir / "report.md");
  for (const std::string& problem : kProblems) {
    const double f_ref = reference_optimum(problem);
    const std::size_t section = md.find("(" + problem + ": fixed target)");
    ASSERT_NE(section, std::string::npos) << problem;
    // The caption names f_ref and its file, and the targets are f_ref (1 + 10^-k).
    EXPECT_NE(md.find("f_ref = " + printed("%.6g", f_ref) +
                          " the problem's best J known, from configs/reference_optima.json",
                      section),
              std::string::npos)
        << problem;
    EXPECT_NE(md.find("f_ref(1+10^-1) = " + printed("%.5g", f_ref * 1.1) + ": success", section),
              std::string::npos)
        << problem;
    EXPECT_NE(md.find("(" + problem + ": data and performance profiles)"), std::string::npos);
  }
  EXPECT_EQ(md.find("Below f_ref"), std::string::npos);
  EXPECT_NE(md.find("Moré and Wild's \"problem\" is here a (problem, seed) pair"),
            std::string::npos);
}

TEST(Report, ARunBelowTheReferenceOptimumIsFlagged) {
  const fs::path dir = scratch("below") / "campaign";
  fs::create_directories(dir);
  fs::copy_file(campaign_dir() / "campaign.json", dir / "campaign.json");
  std::istringstream lines(read_file(campaign_dir() / "results.jsonl"));
  std::string line, text;
  nlohmann::json lowered;
  const double f_ref = reference_optimum("step");
  while (std::getline(lines, line)) {
    nlohmann::json r = nlohmann::json::parse(line);
    // The first record on step ends at half of f_ref.
    if (lowered.is_null() && r["problem"] == "step") {
      r["best_f"] = f_ref / 2;
      r["history"].push_back({r["evaluations"], f_ref / 2});
      lowered = r;
    }
    text += r.dump() + "\n";
  }
  write_file(dir / "results.jsonl", text);
  const CliResult r = run_quadtune("report " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string md = read_file(dir / "report" / "report.md");
  const std::string flag = "Below f_ref: " + lowered["optimizer"].get<std::string>() +
                           " with seed " + std::to_string(lowered["seed"].get<std::uint64_t>()) +
                           " reached J = " + printed("%.10g", f_ref / 2) +
                           ", under f_ref = " + printed("%.10g", f_ref) +
                           ". Update configs/reference_optima.json";
  EXPECT_NE(md.find(flag), std::string::npos) << flag;
  // Also in the overview, and the targets stay f_ref's.
  EXPECT_LT(md.find("Below f_ref: 1 run(s) on step"), md.find("## Contents"));
  EXPECT_NE(md.find("f_ref(1+10^-0) = " + printed("%.5g", 2 * f_ref)), std::string::npos);
}

// Bad input: status 2, one line on stderr, and no report directory.
void expect_usage_error(const std::string& args, const std::string& what, const fs::path& no_dir) {
  const CliResult r = run_quadtune(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_EQ(line_count(r.err), 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << args << "\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  if (!no_dir.empty()) {
    EXPECT_FALSE(fs::exists(no_dir)) << no_dir;
  }
}

TEST(Report, BadInputExitsWithStatusTwoAndOneLine) {
  const fs::path root = scratch("bad");
  const fs::path out = root / "out";

  const fs::path empty = root / "empty";  // a campaign without results
  fs::create_directories(empty);
  fs::copy_file(campaign_dir() / "campaign.json", empty / "campaign.json");
  write_file(empty / "results.jsonl", "");
  expect_usage_error("report " + empty.string() + " --out " + out.string(), "no result records",
                     out);
  fs::remove(empty / "results.jsonl");
  expect_usage_error("report " + empty.string() + " --out " + out.string(),
                     "results.jsonl is missing", out);

  const fs::path no_manifest = root / "no-manifest";
  fs::create_directories(no_manifest);
  fs::copy_file(campaign_dir() / "results.jsonl", no_manifest / "results.jsonl");
  expect_usage_error("report " + no_manifest.string() + " --out " + out.string(),
                     "campaign.json is missing", out);
  expect_usage_error("report " + (root / "nowhere").string(), "does not exist", root / "nowhere");
  expect_usage_error("report", "dir is required", {});
  expect_usage_error("report " + campaign_dir().string() + " --colour red", "--colour", {});
  expect_usage_error(
      "report " + campaign_dir().string() + " --out " + out.string() + " --baseline cmaes",
      "--baseline cmaes did not run in this campaign (its optimizers: fpa, pso, "
      "ga, random)",
      out);

  const std::string good = "report " + campaign_dir().string() + " --out " + out.string();
  expect_usage_error(good + " --bench " + (root / "missing.json").string(), "cannot read --bench",
                     out);
  write_file(root / "malformed.json", "{\"benchmarks\": [");
  expect_usage_error(good + " --bench " + (root / "malformed.json").string(), "not valid JSON",
                     out);
  write_file(root / "other.json", "{\"results\": []}");
  expect_usage_error(good + " --bench " + (root / "other.json").string(), "no \"benchmarks\" list",
                     out);

  // A directory that is not a report is never replaced.
  const fs::path occupied = root / "occupied";
  fs::create_directories(occupied);
  write_file(occupied / "notes.txt", "mine");
  expect_usage_error("report " + campaign_dir().string() + " --out " + occupied.string(),
                     "not a report", {});
  EXPECT_EQ(read_file(occupied / "notes.txt"), "mine");
}

// A record that says it repeated more points than it evaluated is not a record: skipped, with
// a warning that says why, as any malformed line.
TEST(Report, ARecordThatRepeatsMorePointsThanItEvaluatedIsSkipped) {
  const fs::path root = scratch("overcounted");
  const fs::path overcounted = root / "campaign";
  fs::create_directories(overcounted);
  fs::copy_file(campaign_dir() / "campaign.json", overcounted / "campaign.json");
  std::istringstream lines(read_file(campaign_dir() / "results.jsonl"));
  std::string line, text;
  for (int i = 0; std::getline(lines, line); ++i) {
    nlohmann::json rec = nlohmann::json::parse(line);
    if (i == 0)
      rec["cost"]["calls"]["repeated"]["batch_points"] =
          rec["cost"]["calls"]["batch_points"].get<double>() + 1;
    text += rec.dump() + "\n";
  }
  write_file(overcounted / "results.jsonl", text);
  const CliResult r =
      run_quadtune("report " + overcounted.string() + " --out " + (root / "out").string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("line 1 is not a result record ('cost' repeats more points than its calls "
                       "evaluated); skipped"),
            std::string::npos)
      << r.err;
}

// --baseline tests against the one named; --all-pairs adds the matrix; the config's name titles
// the page.
TEST(Report, TheBaselineIsChosenAndAllPairsAreTested) {
  const Report report = make_report("baseline", "--baseline pso --all-pairs");
  ASSERT_EQ(report.cli.status, 0) << report.cli.err;
  const std::string md = read_file(report.dir / "report.md");
  EXPECT_NE(md.find("The baseline is pso: chosen with --baseline"), std::string::npos);
  EXPECT_NE(md.find("rank-sum test of each optimizer's final J against pso (chosen with "
                    "--baseline), Holm-corrected over the 3 comparisons"),
            std::string::npos);
  EXPECT_NE(md.find("| optimizer | seeds | median J | pso median J |"), std::string::npos);
  // The matrix: a numbered column per optimizer, Holm over all 6 pairs.
  EXPECT_NE(md.find("Holm-corrected over all 6 pairs"), std::string::npos);
  EXPECT_NE(md.find("| optimizer | 1 | 2 | 3 | 4 |"), std::string::npos);
  EXPECT_NE(md.find("All pairs: Too few seeds to separate any pair"), std::string::npos);
  // The robustness tests are against pso too.
  EXPECT_NE(md.find("| failure rate against pso |"), std::string::npos);
}

TEST(Report, WithoutFpaTheBestByMedianIsTheBaselineAndTheConfigNamesThePage) {
  const fs::path campaign = edited_campaign(
      "no-fpa",
      [](nlohmann::json j) {
        return j["optimizer"] == "fpa" ? std::vector<nlohmann::json>{}
                                       : std::vector<nlohmann::json>{j};
      },
      [](nlohmann::json& m) { m["config"]["name"] = "three optimizers, no fpa"; });
  const CliResult r = run_quadtune("report " + campaign.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string md = read_file(campaign / "report" / "report.md");
  const std::string html = read_file(campaign / "report" / "index.html");
  EXPECT_EQ(md.rfind("# quadtune report: three optimizers, no fpa\n", 0), 0u);
  EXPECT_NE(html.find("<title>quadtune report: three optimizers, no fpa</title>"),
            std::string::npos);
  for (const std::string& problem : kProblems) {
    std::map<std::string, double> medians = medians_from_records(problem);
    medians.erase("fpa");
    const auto best =
        std::min_element(medians.begin(), medians.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    EXPECT_NE(md.find("The baseline is " + best->first +
                      ": the lowest median final J, since fpa did not run"),
              std::string::npos)
        << problem;
  }
  // Two or more optimizers: tests, and never "no fpa".
  EXPECT_NE(md.find("| optimizer | seeds | median J |"), std::string::npos);
  EXPECT_EQ(md.find("| no fpa |"), std::string::npos);
  EXPECT_EQ(md.find("did not run on this problem, so no optimizer is tested"), std::string::npos);
}

}  // namespace
