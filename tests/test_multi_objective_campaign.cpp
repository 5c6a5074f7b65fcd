// A small multi-objective campaign through the quadtune tool: its records hold the front, the
// hypervolume history and the held-out test of the front's three points; the report reads them
// (hypervolume ranking, attainment figure, gap ECDF, test-set table); the bbob-biobj export
// writes them; and bad names, options and pairings get one line and exit status 2.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadtune/optimizers/pareto.h"
#include "tests/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using quadtune::testing::read_text;
using quadtune::testing::run_quadtune_cli;

const char* kConfig = R"({"optimizers": [{"name": "nsga2", "options": {"population": 8}},
    {"name": "random", "options": {"batch_size": 8}},
    {"name": "scalarised:random", "options": {"weight_vectors": 2, "batch_size": 8}}],
  "problems": ["mo:step", {"name": "zdt1:4", "budget": 200}], "seeds": 2, "budget": 40,
  "seed": 3})";

fs::path campaign() {
  static const fs::path dir = [] {
    std::string error;
    const fs::path d =
        quadtune::testing::shared_campaign("multi-objective-campaign", kConfig, error);
    EXPECT_EQ(error, "");
    return d;
  }();
  return dir;
}

std::vector<json> records() {
  std::vector<json> out;
  std::istringstream lines(read_text(campaign() / "results.jsonl"));
  std::string line;
  while (std::getline(lines, line)) out.push_back(json::parse(line));
  return out;
}

TEST(MultiObjectiveCampaign, RecordsHoldTheFrontHypervolumeAndThreeTestedPoints) {
  const std::vector<json> all = records();
  ASSERT_EQ(all.size(), 3u * 2u * 2u);
  for (const json& r : all) {
    ASSERT_TRUE(r.contains("mo")) << r.dump();
    const json& mo = r["mo"];
    EXPECT_EQ(mo["objectives"].size(), 2u);
    ASSERT_TRUE(mo["reference"].is_object());
    EXPECT_EQ(mo["reference"]["normalised_point"], json::array({1.0, 1.0}));
    // The front is non-dominated and its hypervolume is the history's last entry.
    std::vector<double> values;
    for (const json& p : mo["front"]) {
      values.push_back(p["f"][0].get<double>());
      values.push_back(p["f"][1].get<double>());
      EXPECT_GE(p["evaluation"].get<int>(), 1);
    }
    EXPECT_EQ(quadtune::non_dominated_indices(values, 2).size(), mo["front"].size());
    if (!mo["hypervolume_history"].empty()) {
      EXPECT_EQ(mo["hypervolume_history"].back()[1], mo["hypervolume"]);
    }
    EXPECT_EQ(r["evaluations"], r["budget"]);
    EXPECT_TRUE(mo["points"].contains("knee")) << r.dump();
    if (r["problem"] == "mo:step") {
      for (const char* point : {"best_J", "best_effort", "knee"}) {
        ASSERT_TRUE(mo["points"].contains(point));
        EXPECT_EQ(mo["points"][point]["held_out"]["flights"], 128) << point;
        EXPECT_EQ(mo["points"][point]["gains"].size(), 12u);
      }
      // The record's own best point is the front's lowest J; the best_J point is the lowest J
      // inside the frame, the same point unless that one's effort lies beyond the nadir.
      EXPECT_EQ(r["best_f"], mo["front"][0]["f"][0]);
      EXPECT_EQ(r["best_x"], mo["front"][0]["x"]);
      EXPECT_EQ(r["held_out"]["flights"], 128);
      if (mo["points"]["best_J"]["x"] == r["best_x"]) {
        EXPECT_EQ(r["held_out"]["failures"], mo["points"]["best_J"]["held_out"]["failures"]);
      } else {
        EXPECT_GE(mo["front"][0]["f"][1].get<double>(), mo["reference"]["nadir"][1].get<double>());
      }
      EXPECT_TRUE(r.contains("generalisation"));
    } else {
      EXPECT_FALSE(mo["points"]["knee"].contains("held_out"));
      EXPECT_EQ(mo["reference"]["front_hypervolume"].get<double>(), 2.0 / 3.0);
    }
  }
}

TEST(MultiObjectiveCampaign, TheReportReadsTheRecords) {
  const fs::path out = quadtune::testing::own_folder("mo-report") / "report";
  const quadtune::testing::CliRun r =
      run_quadtune_cli("report " + campaign().string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string md = read_text(out / "report.md");
  for (const char* problem : {"mo:step", "zdt1:4"}) {
    const std::string p(problem);
    EXPECT_NE(md.find("(multi-objective problem " + p + ")"), std::string::npos) << p;
    EXPECT_NE(md.find("(" + p + ": hypervolume)"), std::string::npos) << p;
    EXPECT_NE(md.find("(" + p + ": attainment surfaces)"), std::string::npos) << p;
    EXPECT_NE(md.find("(" + p + ": hypervolume gap)"), std::string::npos) << p;
    // No single-objective sections for a multi-objective problem.
    EXPECT_EQ(md.find("(problem " + p + ")"), std::string::npos) << p;
  }
  EXPECT_TRUE(fs::exists(out / "figures" / "mo-step-attainment.svg"));
  EXPECT_TRUE(fs::exists(out / "figures" / "zdt1-4-hypervolume-gap-ecdf.svg"));
  EXPECT_NE(md.find("| rank | optimizer | runs | median HV |"), std::string::npos);
  // The test set of the three points, on mo:step only, with the answer in the heading.
  EXPECT_NE(md.find("(mo:step: the front on the test set)"), std::string::npos);
  EXPECT_NE(md.find("| nsga2 | knee |"), std::string::npos);
  EXPECT_NE(md.find("at the best J points"), std::string::npos);
}

TEST(MultiObjectiveCampaign, TheBbobBiobjExportHasAnInfoPerOptimizerAndTheIds) {
  const fs::path out = quadtune::testing::own_folder("mo-export") / "biobj";
  const quadtune::testing::CliRun r = run_quadtune_cli(
      "export " + campaign().string() + " --format bbob-biobj --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string info = read_text(out / "nsga2" / "quadtune-biobj_hyp.info");
  EXPECT_EQ(info.rfind("suite = 'quadtune-biobj', algorithm = 'nsga2', indicator = 'hyp'", 0), 0u)
      << info;
  EXPECT_NE(info.find(", dim = 12, "), std::string::npos);
  EXPECT_NE(info.find(", dim = 4, "), std::string::npos);
  const std::string readme = read_text(out / "README.txt");
  EXPECT_NE(readme.find("mo:step"), std::string::npos);
  EXPECT_NE(readme.find("zdt1:4"), std::string::npos);
  // Every .dat run starts at evaluation 1, and its indicator never grows.
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (entry.path().extension() != ".dat") continue;
    std::istringstream lines(read_text(entry.path()));
    std::string line;
    bool expect_first = false;
    double previous = 0.0;
    while (std::getline(lines, line)) {
      if (line.rfind("% function evaluation", 0) == 0) {
        expect_first = true;
        continue;
      }
      if (line.empty() || line[0] == '%') continue;
      std::istringstream fields(line);
      long evaluations = 0;
      double indicator = 0.0;
      fields >> evaluations >> indicator;
      if (expect_first) {
        EXPECT_EQ(evaluations, 1) << entry.path();
        expect_first = false;
      } else {
        EXPECT_LE(indicator, previous) << entry.path();
      }
      previous = indicator;
    }
  }
  // A campaign without a multi-objective run cannot be exported so.
  const fs::path single = out.parent_path() / "single";
  quadtune::testing::write_text(out.parent_path() / "single.json",
                                R"({"optimizers": [{"name": "random"}], "problems": ["sphere:2"],
                                    "seeds": 1, "budget": 10})");
  ASSERT_EQ(run_quadtune_cli("campaign " + (out.parent_path() / "single.json").string() +
                             " --out " + single.string() + " --quiet")
                .status,
            0);
  const quadtune::testing::CliRun none =
      run_quadtune_cli("export " + single.string() + " --format bbob-biobj --out " +
                       (out.parent_path() / "none").string());
  EXPECT_EQ(none.status, 2) << none.err;
  EXPECT_EQ(std::count(none.err.begin(), none.err.end(), '\n'), 1) << none.err;
}

TEST(MultiObjectiveCampaign, TuneRunsAMultiObjectiveOptimizerAndPrintsTheFront) {
  const quadtune::testing::CliRun r =
      run_quadtune_cli("tune --optimizer nsga2 --problem zdt1:5 --budget 200 --seed 4 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json record = json::parse(r.out);
  EXPECT_EQ(record["evaluations"], 200);
  EXPECT_GT(record["mo"]["hypervolume"].get<double>(), 0.0);
  const quadtune::testing::CliRun text =
      run_quadtune_cli("tune --optimizer scalarised:cmaes --problem zdt1:5 --budget 100");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("front: "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("knee"), std::string::npos) << text.out;
}

// One line on stderr and status 2 for every bad name, option or pairing.
TEST(MultiObjectiveCampaign, BadNamesOptionsAndPairingsExitTwoWithOneLine) {
  const std::vector<std::string> bad = {
      "tune --optimizer nsga2 --problem mo:nope",
      "tune --optimizer nsga2 --problem mo:sphere:3",
      "tune --optimizer nsga2 --problem mo:",
      "tune --optimizer nsga2 --problem zdt1:1",
      "tune --optimizer nsga2 --problem step",     // a multi-objective optimizer, one objective
      "tune --optimizer cmaes --problem mo:step",  // a single-objective one, two objectives
      "tune --optimizer scalarised:nope --problem mo:step",
      "tune --optimizer scalarised:nsga2 --problem mo:step",
      "tune --optimizer scalarised:cmaes --problem mo:step --option scalarised:cmaes.rho=3",
      "tune --optimizer nsga2 --problem mo:step --option nsga2.population=2",
      "tune --optimizer nsga2 --problem mo:step --set effort_weight=0.1",
#ifdef QUADTUNE_HAVE_PAGMO
      "tune --optimizer pagmo:nsga2 --problem mo:step --option pagmo:nsga2.population=10",
      "tune --optimizer pagmo:nope --problem mo:step",
#endif
  };
  for (const std::string& args : bad) {
    const quadtune::testing::CliRun r = run_quadtune_cli(args + " --budget 8");
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  // A campaign config pairing a single-objective optimizer with mo:step is refused before it runs.
  const fs::path dir = quadtune::testing::own_folder("mo-bad-config");
  quadtune::testing::write_text(dir / "c.json",
                                R"({"optimizers": [{"name": "cmaes"}], "problems": ["mo:step"]})");
  const quadtune::testing::CliRun r = run_quadtune_cli("campaign " + (dir / "c.json").string() +
                                                       " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("scalarised:cmaes"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "results.jsonl"));
}

TEST(MultiObjectiveCampaign, ListShowsTheFamilyAndTheMultiObjectiveOptimizers) {
  const quadtune::testing::CliRun r = run_quadtune_cli("list");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* what :
       {"mo:P", "zdt1:N", "nsga2", "scalarised:<optimizer>", "[multi-objective]"})
    EXPECT_NE(r.out.find(what), std::string::npos) << what;
#ifdef QUADTUNE_HAVE_PAGMO
  for (const char* what : {"pagmo:nsga2", "pagmo:moead", "pagmo:nspso"})
    EXPECT_NE(r.out.find(what), std::string::npos) << what;
#endif
}

}  // namespace
