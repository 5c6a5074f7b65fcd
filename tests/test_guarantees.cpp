// What quadtune guarantees (docs/guarantees.md), each with its fault injected into the real
// `quadtune`: two campaigns on one folder, records of a recorded cell, a file size limit
// (RLIMIT_FSIZE with SIGXFSZ ignored: writes fail with EFBIG, as on a full disk) on the campaign,
// the report and `simulate --csv`, SIGINT and SIGTERM sent to a running campaign, and numbers at
// the edge of their ranges.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/campaign/campaign.h"
#include "quadtune/campaign/campaign_lock.h"
#include "quadtune/campaign/campaign_progress.h"
#include "quadtune/campaign/result_record.h"
#include "quadtune/util/json_text.h"
#include "tests/campaign_helpers.h"
#include "tests/child_process.h"

namespace quadtune {
namespace {

namespace fs = std::filesystem;
using testing::ChildResult;
using testing::file_text;
using testing::run_quadtune_child;
using testing::RunningChild;
using testing::start_quadtune;

const OptimizerRegistry& registry() {
  return testing::builtin_registry();
}

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::path(QUADTUNE_TEST_WORK_DIR) / "guarantees" / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Without the run's wall time, its optimizer's CPU time and its held-out test's wall time.
std::string without_wall_time(const std::string& line) {
  nlohmann::json record = nlohmann::json::parse(line);
  testing::erase_timings(record);
  return record.dump();
}

// Records without their wall times, sorted: what must not depend on how the campaign ran.
std::vector<std::string> canonical(const std::vector<std::string>& lines) {
  std::vector<std::string> records;
  for (const std::string& line : lines) records.push_back(without_wall_time(line));
  std::sort(records.begin(), records.end());
  return records;
}

int line_count(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// Test functions only: 12 cells of milliseconds.
const char* kQuickConfig = R"({
  "optimizers": [{"name": "pso", "options": {"population": 6}}, {"name": "random"}],
  "problems": ["sphere:3", "rastrigin:2"], "seeds": 3, "budget": 300, "seed": 21})";

fs::path write_config(const fs::path& dir, const std::string& text) {
  const fs::path path = dir / "config.json";
  std::ofstream(path) << text;
  return path;
}

// A finished campaign of kQuickConfig, run in this process, one cell after the other (without
// lane sharing), so that its records are in the order of the cells.
fs::path quick_campaign(const fs::path& root) {
  const fs::path dir = root / "whole";
  std::ostringstream log;
  CampaignRunOptions options{dir.string(), 1, false, 0};
  options.lane_sharing = false;
  run_campaign(parse_campaign_config(kQuickConfig, registry()), registry(), options, log);
  return dir;
}

// Waits until `predicate` holds, for at most a minute.
template <class Predicate>
bool eventually(Predicate predicate) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (predicate()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// --- One writer per folder ---------------------------------------------------------------

TEST(Guarantees, ASecondCampaignOnALockedFolderExitsTwoNamingTheHolder) {
  const fs::path root = scratch("lock"), dir = root / "campaign";
  // Cells of minutes each: the first campaign is still running when the second starts.
  const fs::path config =
      write_config(root, R"({"optimizers": [{"name": "random"}], "problems": ["step"], "seeds": 2,
                "budget": 1000000})");
  RunningChild first(start_quadtune({"campaign", config.string(), "--out", dir.string(), "--quiet"},
                                    root / "first.out", root / "first.err"));
  const std::string pid = std::to_string(first.pid());
  ASSERT_TRUE(eventually([&] { return file_text(dir / ".lock").find(pid + " ") == 0; }))
      << file_text(root / "first.err");

  const ChildResult second = run_quadtune_child(
      {"campaign", config.string(), "--out", dir.string(), "--quiet"}, root / "second");
  EXPECT_EQ(second.status, 2);
  EXPECT_EQ(line_count(second.err), 1) << second.err;
  EXPECT_NE(
      second.err.find("in use by another campaign (pid " + pid + " on host " + host_name() + ")"),
      std::string::npos)
      << second.err;
  // The same in this process: a second lock is refused while the first is held.
  EXPECT_THROW(CampaignLock{dir}, std::invalid_argument);

  // The lock goes with the process, however it ends.
  ::kill(first.pid(), SIGKILL);
  EXPECT_EQ(first.wait(), 128 + SIGKILL);
  EXPECT_NO_THROW(CampaignLock{dir});
}

// --- No duplicates -----------------------------------------------------------------------

TEST(Guarantees, ARecordOfARecordedCellIsNeverAppended) {
  const fs::path root = scratch("duplicates");
  const std::vector<std::string> whole = lines_of(quick_campaign(root) / "results.jsonl");
  const CampaignConfig config = parse_campaign_config(kQuickConfig, registry());

  // A writer that ignores the lock (an older quadtune) appends a cell while this one runs it.
  const fs::path dir = root / "foreign";
  std::ostringstream log;
  {
    CampaignWriter writer(config, {dir.string(), 1, false, 0}, log);
    ASSERT_EQ(writer.remaining().size(), whole.size());
    std::ofstream(dir / "results.jsonl", std::ios::app) << whole[4] << "\n";
    std::size_t appended = 0;
    const std::exception_ptr error =
        run_cells(config, registry(), share_of(writer.cells(), writer.remaining(), 0, 1), 2,
                  [&](const std::string& record, std::size_t evaluations) {
                    appended += writer.append(record, evaluations);
                  });
    ASSERT_FALSE(error);
    EXPECT_EQ(appended, whole.size() - 1);
  }
  EXPECT_NE(log.str().find("not appending a second record of cell"), std::string::npos)
      << log.str();
  EXPECT_EQ(canonical(lines_of(dir / "results.jsonl")), canonical(whole));

  // A file that already holds a cell twice: the resume warns, counts it once, and adds no third.
  const fs::path twice = root / "twice";
  fs::create_directories(twice);
  fs::copy_file(root / "whole" / "campaign.json", twice / "campaign.json");
  std::ofstream(twice / "results.jsonl") << whole[0] << "\n"
                                         << whole[1] << "\n"
                                         << whole[0] << "\n";
  std::ostringstream resume_log;
  const CampaignOutcome outcome =
      run_campaign(config, registry(), {twice.string(), 2, false, 0}, resume_log);
  EXPECT_EQ(outcome.already_done, 2u);
  EXPECT_EQ(outcome.ran, whole.size() - 2);
  EXPECT_NE(resume_log.str().find("lines 3 repeat cells of earlier lines"), std::string::npos)
      << resume_log.str();
  const std::vector<std::string> lines = lines_of(twice / "results.jsonl");
  EXPECT_EQ(lines.size(), whole.size() + 1);
  EXPECT_EQ(std::set<std::string>(lines.begin(), lines.end()).size(), whole.size());
}

TEST(Guarantees, TheReportCountsARepeatedCellOnceAndSaysSo) {
  const fs::path root = scratch("report-duplicates");
  const fs::path whole = quick_campaign(root), dir = root / "campaign";
  fs::create_directories(dir);
  fs::copy_file(whole / "campaign.json", dir / "campaign.json");
  const std::vector<std::string> lines = lines_of(whole / "results.jsonl");
  // The whole campaign twice, as two concurrent writers without the lock left it.
  std::ofstream out(dir / "results.jsonl");
  for (int round = 0; round < 2; ++round)
    for (const std::string& line : lines) out << line << "\n";
  out.close();
  const ChildResult r = run_quadtune_child({"report", dir.string()}, root / "report");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  const std::string named =
      std::to_string(lines.size() + 1) + " (as 1), " + std::to_string(lines.size() + 2) + " (as 2)";
  EXPECT_NE(r.err.find(std::to_string(lines.size()) + " records repeat the cells"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
  const std::string md = file_text(dir / "report" / "report.md");
  EXPECT_NE(md.find(std::to_string(lines.size()) + " runs of 2 optimizers"), std::string::npos);
  EXPECT_NE(md.find(named), std::string::npos);
}

// --- A record is complete or absent: full disks ------------------------------------------

TEST(Guarantees, AFullDiskStopsTheCampaignAtItsLastCompleteRecordAndItResumes) {
  const fs::path root = scratch("full-disk");
  const fs::path whole = quick_campaign(root);
  const std::vector<std::string> lines = lines_of(whole / "results.jsonl");
  // Room for three records and half of the fourth.
  const rlim_t limit =
      lines[0].size() + lines[1].size() + lines[2].size() + 3 + lines[3].size() / 2;
  ASSERT_LT(fs::file_size(whole / "campaign.json"), limit);

  const fs::path config = write_config(root, kQuickConfig), dir = root / "campaign";
  const std::vector<std::string> args = {"campaign", config.string(), "--out", dir.string(),
                                         "--quiet"};
  // One cell after the other, as quick_campaign's, so that the first three records are its.
  std::vector<std::string> in_order = args;
  in_order.insert(in_order.end(), {"--lane-sharing", "off"});
  const ChildResult full = run_quadtune_child(in_order, root / "full", limit);
  EXPECT_EQ(full.status, 1);
  EXPECT_EQ(line_count(full.err), 1) << full.err;
  EXPECT_NE(full.err.find("cannot append a record to " + (dir / "results.jsonl").string() +
                          ": File too large"),
            std::string::npos)
      << full.err;
  EXPECT_EQ(file_text(dir / "results.jsonl").back(), '\n');
  EXPECT_EQ(canonical(lines_of(dir / "results.jsonl")), canonical({lines[0], lines[1], lines[2]}));

  const ChildResult resumed = run_quadtune_child(args, root / "resumed");
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_TRUE(resumed.err.empty()) << resumed.err;  // nothing partial to discard
  EXPECT_EQ(canonical(lines_of(dir / "results.jsonl")), canonical(lines));
}

TEST(Guarantees, AFullDiskLeavesTheReportFolderAsItWas) {
  const fs::path root = scratch("full-disk-report");
  const fs::path campaign = quick_campaign(root), report = root / "report";
  const ChildResult first =
      run_quadtune_child({"report", campaign.string(), "--out", report.string()}, root / "first");
  ASSERT_EQ(first.status, 0) << first.err;
  const std::string index = file_text(report / "index.html");
  for (const rlim_t limit : {rlim_t{1000}, rlim_t{index.size() / 2}}) {
    const ChildResult full = run_quadtune_child(
        {"report", campaign.string(), "--out", report.string()}, root / "full", limit);
    EXPECT_EQ(full.status, 1) << limit;
    EXPECT_EQ(line_count(full.err), 1) << full.err;
    EXPECT_NE(full.err.find("File too large"), std::string::npos) << full.err;
    EXPECT_TRUE(full.out.empty()) << full.out;
    EXPECT_EQ(file_text(report / "index.html"), index);
    std::vector<std::string> entries;
    for (const fs::directory_entry& e : fs::directory_iterator(root))
      entries.push_back(e.path().filename().string());
    std::sort(entries.begin(), entries.end());
    EXPECT_EQ(entries, (std::vector<std::string>{"first", "full", "report", "whole"}));
  }
}

TEST(Guarantees, AFullDiskLeavesNoCsv) {
  const fs::path root = scratch("full-disk-csv"), csv = root / "flight.csv";
  const ChildResult full = run_quadtune_child(
      {"simulate", "--scenario", "step", "--csv", csv.string()}, root / "run", 100000);
  EXPECT_EQ(full.status, 2);
  EXPECT_EQ(line_count(full.err), 1) << full.err;
  EXPECT_NE(full.err.find("cannot write CSV file '" + csv.string() + "': File too large"),
            std::string::npos)
      << full.err;
  EXPECT_TRUE(full.out.empty()) << full.out;
  for (const fs::directory_entry& e : fs::directory_iterator(root))
    EXPECT_EQ(e.path().filename(), "run") << "left behind: " << e.path();
}

// --- Signals -----------------------------------------------------------------------------

class GuaranteesSignal : public ::testing::TestWithParam<int> {};

// Three cells of milliseconds, then three of minutes: the signal comes while the long ones run,
// and they are abandoned within a second or two.
TEST_P(GuaranteesSignal, StopsTheCampaignAbandoningTheCellsInFlight) {
  const int signal = GetParam();
  const fs::path root = scratch("signal-" + std::to_string(signal)), dir = root / "campaign";
  const char* text = R"({"optimizers": [{"name": "random", "options": {"batch_size": 5}}],
    "problems": ["sphere:2", "step"], "seeds": 3, "budget": 100000, "seed": 4})";
  const fs::path config = write_config(root, text);
  RunningChild child(
      start_quadtune({"campaign", config.string(), "--out", dir.string(), "--jobs", "2", "--quiet"},
                     root / "out", root / "err"));
  ASSERT_TRUE(eventually([&] { return lines_of(dir / "results.jsonl").size() >= 3; }))
      << file_text(root / "err");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // two step cells in flight
  const auto sent = std::chrono::steady_clock::now();
  ::kill(child.pid(), signal);
  const int status = child.wait();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  EXPECT_EQ(status, 128 + signal);
  EXPECT_LT(seconds, 2.0);
  const std::string err = file_text(root / "err");
  EXPECT_EQ(line_count(err), 1) << err;
  EXPECT_NE(err.find(std::string("stopped by ") + (signal == SIGINT ? "SIGINT" : "SIGTERM") +
                     ": 3 of 6 cells"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("to resume, run: quadtune campaign " + config.string() + " --out " +
                     dir.string() + " --jobs 2"),
            std::string::npos)
      << err;
  // stdout says that the campaign was interrupted, with no summary of a finished one.
  const std::string out = file_text(root / "out");
  EXPECT_EQ(line_count(out), 1) << out;
  EXPECT_EQ(out.rfind(std::string("campaign: interrupted by ") +
                          (signal == SIGINT ? "SIGINT" : "SIGTERM") + " after ",
                      0),
            0u)
      << out;
  EXPECT_NE(out.find(": 3 of 6 cells done (3 run now), 3 left; results so far in " +
                     (dir / "results.jsonl").string()),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("already done"), std::string::npos) << out;
  const std::string results = file_text(dir / "results.jsonl");
  ASSERT_FALSE(results.empty());
  EXPECT_EQ(results.back(), '\n');
  for (const std::string& line : lines_of(dir / "results.jsonl"))
    EXPECT_EQ(nlohmann::json::parse(line).at("problem"), "sphere:2");  // step cells abandoned

  // Nothing partial to discard: a resume would go on with the three step cells.
  std::ostringstream log;
  const CampaignWriter resume(parse_campaign_config(text, registry()), {dir.string(), 1, false, 0},
                              log);
  EXPECT_EQ(resume.remaining().size(), 3u);
  EXPECT_TRUE(log.str().empty()) << log.str();
}

INSTANTIATE_TEST_SUITE_P(IntAndTerm, GuaranteesSignal, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& info) {
                           return std::string(info.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

// SIGTERM in the middle, then the same command again: the records of an uninterrupted run.
TEST(Guarantees, ACampaignStoppedBySigtermResumesToTheSameRecords) {
  const fs::path root = scratch("sigterm-resume"), dir = root / "campaign";
  const char* text = R"({"optimizers": [{"name": "random", "options": {"batch_size": 5}},
    {"name": "pso", "options": {"population": 5}}], "problems": ["loop:yaw"], "seeds": 3,
    "budget": 25, "seed": 3})";
  const fs::path config = write_config(root, text);
  std::ostringstream log;
  run_campaign(parse_campaign_config(text, registry()), registry(),
               {(root / "whole").string(), 1, false, 0}, log);
  const std::vector<std::string> args = {"campaign", config.string(), "--out", dir.string(),
                                         "--quiet"};
  // Without lane sharing, whose cells in flight finish together, so that the signal comes
  // between two; the resume shares lanes, to the same records.
  std::vector<std::string> unshared = args;
  unshared.insert(unshared.end(), {"--lane-sharing", "off"});
  RunningChild child(start_quadtune(unshared, root / "out", root / "err"));
  ASSERT_TRUE(eventually([&] { return lines_of(dir / "results.jsonl").size() >= 2; }));
  ::kill(child.pid(), SIGTERM);
  const int status = child.wait();
  ASSERT_EQ(status, 128 + SIGTERM) << "the campaign ended before the signal came";
  EXPECT_LT(lines_of(dir / "results.jsonl").size(), 6u);
  const ChildResult resumed = run_quadtune_child(args, root / "resumed");
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(canonical(lines_of(dir / "results.jsonl")),
            canonical(lines_of(root / "whole" / "results.jsonl")));
}

// --- Progress -----------------------------------------------------------------------------

// The rate and the ETA come once a cell of this run has finished: before, there is nothing to
// measure them by, and "ETA 0 s" would be a guess dressed as a measurement.
TEST(Guarantees, TheProgressShowsAnEtaOnlyOnceThereIsARate) {
  EXPECT_EQ(campaign_progress_text({40, 0, 0, 0, 3.0, false}), "0/40 cells");
  // Resumed at 10: the ten of earlier runs give no rate for this one.
  EXPECT_EQ(campaign_progress_text({40, 10, 10, 0, 3.0, false}), "10/40 cells");
  // 2 cells of 500 evaluations in 4 s: 250 evaluations/s, 2 s a cell, 28 cells left.
  EXPECT_EQ(campaign_progress_text({40, 12, 10, 1000, 4.0, false}),
            "12/40 cells, 250 evals/s, ETA 56 s");
  // The last line, finished or stopped, has no ETA.
  EXPECT_EQ(campaign_progress_text({40, 40, 10, 15000, 60.0, true}), "40/40 cells, 250 evals/s");
  EXPECT_EQ(campaign_progress_text({40, 12, 10, 1000, 4.0, true}), "12/40 cells, 250 evals/s");
  EXPECT_EQ(campaign_progress_text({40, 0, 0, 0, 0.0, true}), "0/40 cells");
}

// A campaign stopped before any cell finished: neither a rate nor an ETA on stderr, and stdout
// says it was interrupted.
TEST(Guarantees, ACampaignStoppedBeforeItsFirstCellShowsNoEta) {
  const fs::path root = scratch("no-eta"), dir = root / "campaign";
  const fs::path config =
      write_config(root, R"({"optimizers": [{"name": "random"}], "problems": ["step"], "seeds": 2,
                "budget": 1000000})");
  RunningChild child(start_quadtune({"campaign", config.string(), "--out", dir.string()},
                                    root / "out", root / "err"));
  const std::string pid = std::to_string(child.pid());
  ASSERT_TRUE(eventually([&] { return file_text(dir / ".lock").find(pid + " ") == 0; }))
      << file_text(root / "err");
  ::kill(child.pid(), SIGINT);
  EXPECT_EQ(child.wait(), 128 + SIGINT);
  const std::string err = file_text(root / "err");
  EXPECT_NE(err.find("quadtune campaign: 0/2 cells\n"), std::string::npos) << err;
  EXPECT_EQ(err.find("ETA"), std::string::npos) << err;
  EXPECT_EQ(err.find("evals/s"), std::string::npos) << err;
  const std::string out = file_text(root / "out");
  EXPECT_NE(out.find("campaign: interrupted by SIGINT after "), std::string::npos) << out;
  EXPECT_NE(out.find(": 0 of 2 cells done (0 run now), 2 left"), std::string::npos) << out;
}

// --- JSON in the project's words ----------------------------------------------------------

TEST(Guarantees, JsonErrorsNameTheLineAndColumnInOurWords) {
  const auto message = [](const std::string& text) {
    try {
      parse_json_text(text, "F");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("{\"a\": 1,\n \"b\": oops}"),
            "F is not valid JSON: line 2, column 7: 'oops' is not a JSON value");
  EXPECT_EQ(message("{\"a\": [1, 2"),
            "F is not valid JSON: line 1, column 12: the text ends before the JSON does");
  EXPECT_EQ(message("{\"a\": 1}\n}"),
            "F is not valid JSON: line 2, column 1: '}' after the end of the JSON value");
  EXPECT_EQ(message("{\"a\" 1}"),
            "F is not valid JSON: line 1, column 6: a number where ':' should be");
  EXPECT_EQ(message("{\"a\": 1,\n\n  \"b\": 1e99999}"),
            "F is not valid JSON: line 3, column 8: the number 1e99999 is beyond the range of a "
            "double");
  EXPECT_EQ(message("{\"a\": 1, \"a\": 2}"),
            "F is not valid JSON: the key \"a\" is given twice in one object");
  EXPECT_EQ(message("{\"a\": {\"b\": 1}, \"b\": {\"b\": 2}}"), "accepted");
  EXPECT_EQ(message(" \n "), "F is not valid JSON: it is empty");
  EXPECT_EQ(message("[1,]"), "F is not valid JSON: line 1, column 4: ']' where a value should be");
  EXPECT_EQ(
      message("{\"a\": -}"),
      "F is not valid JSON: line 1, column 7: '-' is not a number (expected digit after '-')");
  EXPECT_EQ(message("{\"a\":\n  \"unterminated"),
            "F is not valid JSON: line 2, column 3: in the string that begins here: missing "
            "closing quote");
  for (const char* text : {"{", "[1,]", "{\"a\": \"\n\"}", "nul", "{\"a\": -}", "\xff"})
    EXPECT_EQ(message(text).find("json.exception"), std::string::npos) << message(text);
}

// Each JSON file a user gives: the campaign config, a campaign's campaign.json and
// results.jsonl, and a Google Benchmark file.
TEST(Guarantees, EveryJsonFileIsReadInOurWords) {
  const fs::path root = scratch("json-words");
  const fs::path config = write_config(root,
                                       "{\"optimizers\": [{\"name\": \"random\"}],\n"
                                       " \"problems\": [\"sphere:2\"],\n"
                                       " \"seeds\": 2,, \"budget\": 5}");
  ChildResult r =
      run_quadtune_child({"campaign", config.string(), "--out", (root / "x").string()}, root / "c");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("campaign config is not valid JSON: line 3, column 13: ',' where a string "
                       "should be"),
            std::string::npos)
      << r.err;

  const fs::path campaign = quick_campaign(root);
  std::ofstream(campaign / "campaign.json", std::ios::app) << "\n{";
  r = run_quadtune_child({"report", campaign.string(), "--out", (root / "r").string()},
                         root / "report");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("campaign.json is not valid JSON: line "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("after the end of the JSON value"), std::string::npos) << r.err;
  // The resume reads it alike.
  const fs::path quick = root / "quick.json";
  std::ofstream(quick) << kQuickConfig;
  r = run_quadtune_child({"campaign", quick.string(), "--out", campaign.string()}, root / "resume");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find((campaign / "campaign.json").string() + " is not valid JSON: line "),
            std::string::npos)
      << r.err;

  const fs::path good = quick_campaign(root / "good");
  const fs::path bench = root / "bench.json";
  std::ofstream(bench) << "{\"benchmarks\": [\n  {\"name\": \"BM_x\" \"real_time\": 1}]}";
  r = run_quadtune_child(
      {"report", good.string(), "--out", (root / "r").string(), "--bench", bench.string()},
      root / "bench");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--bench file " + bench.string() +
                       " is not valid JSON: line 2, column 19: a string where '}' should be"),
            std::string::npos)
      << r.err;

  std::ofstream(good / "results.jsonl", std::ios::app) << "{\"optimizer\": \"pso\", oops}\n";
  r = run_quadtune_child({"report", good.string(), "--out", (root / "r2").string()}, root / "bad");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("line 13 is not a result record (not JSON at column 22: 'oops' is not a "
                       "JSON value, where a string should be); skipped"),
            std::string::npos)
      << r.err;
  for (const char* run : {"c", "report", "resume", "bench", "bad"})
    EXPECT_EQ(file_text(root / run / "err").find("json.exception"), std::string::npos) << run;
}

// --- Numbers at the edge -----------------------------------------------------------------

struct EdgeNumber {
  const char* what;
  std::vector<std::string> args;
  const char* config;   // written to config.json and given first, if not empty
  const char* message;  // a fragment of the one line
};

class GuaranteesEdgeNumber : public ::testing::TestWithParam<EdgeNumber> {};

TEST_P(GuaranteesEdgeNumber, IsRefusedWithOneLineAndStatusTwo) {
  const EdgeNumber& edge = GetParam();
  const fs::path root = scratch(std::string("edge-") + edge.what);
  std::vector<std::string> args = edge.args;
  if (*edge.config) args.insert(args.begin() + 1, write_config(root, edge.config).string());
  const ChildResult r = run_quadtune_child(args, root / "run");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(edge.message), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("std::"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("vector::"), std::string::npos) << r.err;
}

const EdgeNumber kEdgeNumbers[] = {
    {"population",
     {"tune", "--optimizer", "pso", "--option", "pso.population=1000000000000"},
     "",
     "pso: option population expects an integer of at most 1000000"},
    {"batch_size",
     {"tune", "--optimizer", "random", "--problem", "sphere:2", "--option",
      "random.batch_size=99999999999"},
     "",
     "batch_size"},
    {"budget",
     {"tune", "--optimizer", "random", "--budget", "18446744073709551615"},
     "",
     "--budget must be at most 1000000000000"},
    {"tiny_dt", {"tune", "--optimizer", "random", "--set", "dt=1e-9", "--budget", "1"}, "", "dt"},
    {"tiny_simulate_dt", {"simulate", "--scenario", "step", "--dt", "1e-12"}, "", "dt"},
    {"campaign_budget",
     {"campaign", "--out", "never"},
     R"({"optimizers": [{"name": "random"}], "problems": ["sphere:2"], "budget": 1e13})",
     "budget"},
    {"campaign_big_budget",
     {"campaign", "--out", "never"},
     R"({"optimizers": [{"name": "random"}], "problems": ["sphere:2"], "budget": 10000000000000})",
     "budget must be at most 1000000000000"},
    {"campaign_cells",
     {"campaign", "--out", "never"},
     R"({"optimizers": [{"name": "random"}, {"name": "pso"}, {"name": "ga"}],
         "problems": ["sphere:2", "sphere:3", "sphere:4", "sphere:5"], "seeds": 100000})",
     "1200000 cells, more than the 1000000 allowed"},
    {"campaign_population",
     {"campaign", "--out", "never"},
     R"({"optimizers": [{"name": "ga", "options": {"population": 4000000000}}],
         "problems": ["sphere:2"]})",
     "population"},
    {"jobs", {"campaign", "--out", "never", "--jobs", "100000"}, "", "--jobs"},
    // JSON numbers must be numbers, and names strings.
    {"campaign_number_as_string",
     {"campaign", "--out", "never"},
     R"({"optimizers": [{"name": "pso", "options": {"population": "40"}}],
         "problems": ["sphere:2"]})",
     "campaign config: optimizers[0].options.population must be a number, got \"40\""},
    {"campaign_name_as_number",
     {"campaign", "--out", "never"},
     R"({"optimizers": [{"name": "pso", "options": {"topology": 1}}], "problems": ["sphere:2"]})",
     "campaign config: optimizers[0].options.topology must be a string, got 1"},
    {"campaign_repeated_key",
     {"campaign", "--out", "never"},
     R"({"optimizers": [{"name": "pso"}], "problems": ["sphere:2"], "budget": 5, "budget": 6})",
     "campaign config is not valid JSON: the key \"budget\" is given twice in one object"},
};

INSTANTIATE_TEST_SUITE_P(All, GuaranteesEdgeNumber, ::testing::ValuesIn(kEdgeNumbers),
                         [](const auto& info) { return std::string(info.param.what); });

}  // namespace
}  // namespace quadtune
