// The quadtune tool's backend modules (cli/backend_modules.h): the tool runs Ceres and pagmo
// from modules loaded on demand, and the library (this test program) links them directly. Both
// must give the same run, bit for bit; and a tool without its modules must say so in one line.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "quadtune/campaign/tuning_run.h"
#include "quadtune/optimizers/registry.h"
#include "tests/cli_runner.h"

namespace quadtune {
namespace {

// `quadtune tune` in the tool against run_tuning in this process: the same best point, value and
// history.
void expect_tool_run_equals_library_run(const std::string& optimizer, const std::string& problem,
                                        std::size_t budget, std::uint64_t seed) {
  const testing::CliRun tool = testing::run_quadtune_cli(
      "tune --optimizer " + optimizer + " --problem " + problem + " --budget " +
      std::to_string(budget) + " --seed " + std::to_string(seed) + " --json");
  ASSERT_EQ(tool.status, 0) << tool.err;
  const nlohmann::json record = nlohmann::json::parse(tool.out);
  const OptimizerRegistry registry = builtin_optimizers();
  const TuningRun run =
      run_tuning(registry.make(optimizer, {}), problem, ModelSettings{}, budget, seed);
  EXPECT_EQ(record["evaluations"].get<std::size_t>(), run.summary.evaluations);
  EXPECT_EQ(record["best_f"].get<double>(), run.summary.best_f);  // bit for bit
  EXPECT_EQ(record["best_x"].get<std::vector<double>>(), run.summary.best_x);
  ASSERT_EQ(record["history"].size(), run.summary.history.size());
  for (std::size_t i = 0; i < run.summary.history.size(); ++i) {
    EXPECT_EQ(record["history"][i][0].get<std::size_t>(), run.summary.history[i].first);
    EXPECT_EQ(record["history"][i][1].get<double>(), run.summary.history[i].second);
  }
}

#ifdef QUADTUNE_HAVE_CERES
TEST(BackendModules, TheToolsCeresRunIsTheLibrarys) {
  expect_tool_run_equals_library_run("ceres", "rosenbrock:3", 80, 3);
  expect_tool_run_equals_library_run("ceres-autodiff", "step", 6, 1);
}
#endif

#ifdef QUADTUNE_HAVE_PAGMO
TEST(BackendModules, TheToolsPagmoRunIsTheLibrarys) {
  expect_tool_run_equals_library_run("pagmo:de", "sphere:3", 90, 2);
}
#endif

// A copy of the tool alone in a folder finds no module: one line naming it, and status 1 (not
// the usage status: the installation is at fault, not the command line); a command that needs no
// module still runs.
TEST(BackendModules, AToolWithoutItsModulesSaysSoInOneLine) {
  const std::filesystem::path dir = testing::own_folder("lonely-tool");
  const std::filesystem::path tool = dir / "quadtune";
  std::filesystem::copy_file(QUADTUNE_CLI, tool);
  auto run = [&](const std::string& args) {
    const std::string command =
        tool.string() + " " + args + " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
    const int raw = std::system(command.c_str());
    return testing::CliRun{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, testing::read_text(dir / "out"),
                           testing::read_text(dir / "err")};
  };
  const testing::CliRun simulate = run("simulate --scenario step");
  EXPECT_EQ(simulate.status, 0) << simulate.err;
  EXPECT_NE(simulate.out.find("J = 0.436295"), std::string::npos) << simulate.out;
#ifdef QUADTUNE_HAVE_CERES
  const testing::CliRun ceres = run("tune --optimizer ceres --problem sphere:2 --budget 10");
  EXPECT_EQ(ceres.status, 1);
  EXPECT_EQ(std::count(ceres.err.begin(), ceres.err.end(), '\n'), 1) << ceres.err;
  EXPECT_NE(ceres.err.find("the ceres optimizers need quadtune-ceres.so"), std::string::npos)
      << ceres.err;
#endif
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace quadtune
