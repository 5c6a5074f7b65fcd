// Lane sharing across cells (campaign/shared_evaluator.h): the evaluator on its own (full lanes
// from concurrent cells, a cell alone, cells ending at different times, a failing point, a stop,
// a thread blocked outside it), and campaigns with sharing on and off (the same records at
// --jobs 1 and 2, a failing cell, a stop, the command line).

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <barrier>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "quadtune/campaign/campaign.h"
#include "quadtune/campaign/shared_evaluator.h"
#include "quadtune/optimizers/context.h"
#include "quadtune/optimizers/external_work.h"
#include "quadtune/optimizers/optimizer.h"
#include "quadtune/optimizers/registry.h"
#include "tests/campaign_helpers.h"
#include "tests/child_process.h"

namespace quadtune {
namespace {

namespace fs = std::filesystem;
using testing::ChildResult;
using testing::run_quadtune_child;

constexpr std::size_t kLanes = 8;

// Runs `body` and fails the test, ending the process, if it has not returned within `limit`: a
// deadlock shows as a failure rather than a hung suite.
void finishes_within(std::chrono::seconds limit, const std::function<void()>& body) {
  std::promise<void> done;
  std::future<void> finished = done.get_future();
  std::thread runner([&] {
    try {
      body();
      done.set_value();
    } catch (...) {
      done.set_exception(std::current_exception());
    }
  });
  if (finished.wait_for(limit) != std::future_status::ready) {
    std::fprintf(stderr, "not finished within %lld s: a deadlock\n",
                 static_cast<long long>(limit.count()));
    std::_Exit(1);
  }
  runner.join();
  finished.get();
}

// f(x) = sum_i (x_i - i)^2 + 0.5 x_0 x_1, refusing a negative x_0 (as the quadrotor refuses a
// non-finite gain). Its batch objective records the size of every batch.
struct BatchLog {
  std::mutex mutex;
  std::vector<std::size_t> sizes;
};

double shifted(std::span<const double> x) {
  if (x[0] < 0.0) throw std::invalid_argument("x_0 must not be negative");
  double f = 0.5 * x[0] * x[1];
  for (std::size_t i = 0; i < x.size(); ++i)
    f += (x[i] - static_cast<double>(i)) * (x[i] - static_cast<double>(i));
  return f;
}

Problem logged_problem(const std::shared_ptr<BatchLog>& log) {
  Problem p;
  p.name = "shifted";
  p.lower = {-10.0, -10.0};
  p.upper = {10.0, 10.0};
  p.objective = shifted;
  p.batch_objective = [log](const PointSet& points, std::span<double> values) {
    {
      std::lock_guard<std::mutex> lock(log->mutex);
      log->sizes.push_back(points.size());
    }
    for (std::size_t i = 0; i < points.size(); ++i) values[i] = shifted(points[i]);
  };
  return p;
}

std::vector<double> point(std::size_t cell, std::size_t step) {
  return {0.25 * static_cast<double>(cell), 0.125 * static_cast<double>(step) - 1.0};
}

// `count` threads, each a cell of `evaluator` running body(cell index, cell).
void run_cells_on_threads(SharedEvaluator& evaluator, std::size_t count,
                          const std::function<void(std::size_t, SharedEvaluator::Cell&)>& body) {
  std::vector<std::thread> threads;
  std::vector<std::exception_ptr> errors(count);
  for (std::size_t c = 0; c < count; ++c)
    threads.emplace_back([&, c] {
      try {
        SharedEvaluator::Cell cell(evaluator);
        body(c, cell);
      } catch (...) {
        errors[c] = std::current_exception();
      }
    });
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

TEST(SharedEvaluator, ACellAloneStillCompletesInPartialBatches) {
  auto log = std::make_shared<BatchLog>();
  finishes_within(std::chrono::seconds(60), [&] {
    SharedEvaluator evaluator(1, kLanes, std::chrono::hours(1));
    const Problem shared = evaluator.share("shifted", logged_problem(log));
    run_cells_on_threads(evaluator, 1, [&](std::size_t, SharedEvaluator::Cell&) {
      for (std::size_t step = 0; step < 5; ++step) {
        const std::vector<double> x = point(1, step);
        EXPECT_EQ(shared.objective(x), shifted(x));
      }
      // Eleven points at once: a full batch, then the three left once the cell alone waits.
      std::vector<double> coordinates;
      for (std::size_t i = 0; i < 11; ++i) {
        const std::vector<double> x = point(i, i);
        coordinates.insert(coordinates.end(), x.begin(), x.end());
      }
      std::vector<double> values(11);
      shared.batch_objective(PointSet{coordinates, 2}, values);
      for (std::size_t i = 0; i < 11; ++i) EXPECT_EQ(values[i], shifted(point(i, i)));
    });
    const SharedEvaluator::Statistics s = evaluator.statistics();
    EXPECT_EQ(s.batches, 7u);
    EXPECT_EQ(s.partial_batches, 6u);
    EXPECT_EQ(s.points, 16u);
  });
  EXPECT_EQ(log->sizes, (std::vector<std::size_t>{1, 1, 1, 1, 1, 8, 3}));
}

// Sixteen cells in step (a barrier between rounds, as sequential optimizers of one budget keep
// roughly): every batch is full, two per round.
TEST(SharedEvaluator, ConcurrentCellsFillTheLanes) {
  constexpr std::size_t kCells = 16, kRounds = 6;
  auto log = std::make_shared<BatchLog>();
  finishes_within(std::chrono::seconds(60), [&] {
    SharedEvaluator evaluator(2, kLanes, std::chrono::hours(1));
    const Problem shared = evaluator.share("shifted", logged_problem(log));
    std::barrier round(kCells);
    run_cells_on_threads(evaluator, kCells, [&](std::size_t c, SharedEvaluator::Cell&) {
      for (std::size_t step = 0; step < kRounds; ++step) {
        round.arrive_and_wait();
        const std::vector<double> x = point(c, step);
        EXPECT_EQ(shared.objective(x), shifted(x));
      }
    });
    const SharedEvaluator::Statistics s = evaluator.statistics();
    EXPECT_EQ(s.batches, 2 * kRounds);
    EXPECT_EQ(s.partial_batches, 0u);
    EXPECT_EQ(s.points, kCells * kRounds);
  });
  for (std::size_t size : log->sizes) EXPECT_EQ(size, kLanes);
}

// Cells that end their own points at different times, then each ask for one deferred point (a
// record's generalisation flight): the deferred points wait, while the other points keep the core
// busy, until they fill the lanes; a deferred point alone still runs when nothing else can.
TEST(SharedEvaluator, DeferredPointsWaitForTheLanesToFill) {
  auto log = std::make_shared<BatchLog>(), deferred_log = std::make_shared<BatchLog>();
  finishes_within(std::chrono::seconds(60), [&] {
    SharedEvaluator evaluator(1, kLanes, std::chrono::hours(1));
    const Problem shared = evaluator.share("shifted", logged_problem(log));
    const Problem deferred = evaluator.share_deferred("later", logged_problem(deferred_log));
    std::barrier all_active(kLanes);
    run_cells_on_threads(evaluator, kLanes, [&](std::size_t c, SharedEvaluator::Cell&) {
      all_active.arrive_and_wait();
      for (std::size_t step = 0; step <= c; ++step) {
        const std::vector<double> x = point(c, step);
        EXPECT_EQ(shared.objective(x), shifted(x));
      }
      const std::vector<double> x = point(c, 9);
      EXPECT_EQ(deferred.objective(x), shifted(x));
    });
    EXPECT_EQ(deferred_log->sizes, (std::vector<std::size_t>{kLanes}));
    // One cell alone: its deferred point runs once nothing else is pending or running.
    run_cells_on_threads(evaluator, 1, [&](std::size_t, SharedEvaluator::Cell&) {
      const std::vector<double> x = point(3, 4);
      EXPECT_EQ(deferred.objective(x), shifted(x));
    });
  });
  EXPECT_EQ(deferred_log->sizes, (std::vector<std::size_t>{kLanes, 1}));
}

TEST(SharedEvaluator, CellsEndingAtDifferentTimesAllComplete) {
  auto log = std::make_shared<BatchLog>();
  finishes_within(std::chrono::seconds(120), [&] {
    for (int repetition = 0; repetition < 20; ++repetition) {
      SharedEvaluator evaluator(2, kLanes, std::chrono::hours(1));
      const Problem shared = evaluator.share("shifted", logged_problem(log));
      std::atomic<std::size_t> evaluations{0};
      run_cells_on_threads(evaluator, 24, [&](std::size_t c, SharedEvaluator::Cell&) {
        for (std::size_t step = 0; step <= c; ++step) {
          const std::vector<double> x = point(c, step);
          ASSERT_EQ(shared.objective(x), shifted(x));
          ++evaluations;
        }
        if (c % 3 != 0) return;
        const std::vector<double> a = point(c, 1), b = point(c, 2);
        const std::vector<double> coordinates = {a[0], a[1], b[0], b[1]};
        std::vector<double> values(2);
        shared.batch_objective(PointSet{coordinates, 2}, values);
        ASSERT_EQ(values, (std::vector<double>{shifted(a), shifted(b)}));
        evaluations += 2;
      });
      EXPECT_EQ(evaluator.statistics().points, evaluations.load());
    }
  });
}

TEST(SharedEvaluator, AFailingPointFailsOnlyItsOwnCell) {
  finishes_within(std::chrono::seconds(60), [&] {
    SharedEvaluator evaluator(kLanes, kLanes, std::chrono::hours(1));
    const Problem shared = evaluator.share("shifted", logged_problem(std::make_shared<BatchLog>()));
    std::barrier start(kLanes);
    std::vector<std::string> outcomes(kLanes);
    run_cells_on_threads(evaluator, kLanes, [&](std::size_t c, SharedEvaluator::Cell&) {
      std::vector<double> x = point(c, c);
      if (c == 3) x[0] = -1.0;
      start.arrive_and_wait();
      try {
        outcomes[c] = std::to_string(shared.objective(x) == shifted(x));
      } catch (const std::invalid_argument& e) {
        outcomes[c] = e.what();
      }
    });
    EXPECT_EQ(evaluator.statistics().batches, 1u);  // all eight in one batch, which failed
    for (std::size_t c = 0; c < kLanes; ++c)
      EXPECT_EQ(outcomes[c], c == 3 ? "x_0 must not be negative" : "1") << "cell " << c;
  });
}

// A cell that computes (it never waits) keeps the others' points from a partial batch; stop()
// ends their wait at once, and every later evaluation throws too.
TEST(SharedEvaluator, StopEndsTheCellsWaitingForTheirPoints) {
  finishes_within(std::chrono::seconds(60), [&] {
    SharedEvaluator evaluator(2, kLanes, std::chrono::hours(1));
    const Problem shared = evaluator.share("shifted", logged_problem(std::make_shared<BatchLog>()));
    std::promise<void> release;
    std::shared_future<void> released = release.get_future().share();
    std::atomic<std::size_t> stopped{0};
    // The busy cell registers before any other starts: a cell alone would otherwise fly its
    // point at once in a batch of one (CI's sanitizer pass once saw two such batches).
    std::promise<void> registered;
    std::thread busy([&] {
      const SharedEvaluator::Cell cell(evaluator);
      registered.set_value();
      released.wait();
      try {
        shared.objective(point(0, 0));
      } catch (const StopRequested&) {
        ++stopped;
      }
    });
    registered.get_future().wait();
    std::thread others([&] {
      run_cells_on_threads(evaluator, 3, [&](std::size_t c, SharedEvaluator::Cell&) {
        try {
          shared.objective(point(c + 1, 0));
        } catch (const StopRequested&) {
          ++stopped;
        }
      });
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    evaluator.stop();
    others.join();
    EXPECT_EQ(stopped.load(), 3u);
    release.set_value();
    busy.join();
    EXPECT_EQ(stopped.load(), 4u);
    EXPECT_EQ(evaluator.statistics().batches, 0u);
  });
}

// Cell A holds a lock and waits for its point; cell B, active, waits for A's lock (as NLopt's
// runs would if its generator were one per process), so not every cell waits for its points.
// Only the patience gets A's point through.
TEST(SharedEvaluator, PatienceFreesACellWaitingOnAThreadBlockedElsewhere) {
  finishes_within(std::chrono::seconds(60), [&] {
    SharedEvaluator evaluator(1, kLanes, std::chrono::milliseconds(50));
    const Problem shared = evaluator.share("shifted", logged_problem(std::make_shared<BatchLog>()));
    std::mutex library;
    std::promise<void> a_locked;
    std::thread a([&] {
      const SharedEvaluator::Cell cell(evaluator);
      const std::lock_guard<std::mutex> lock(library);
      a_locked.set_value();
      EXPECT_EQ(shared.objective(point(1, 1)), shifted(point(1, 1)));
    });
    a_locked.get_future().wait();
    std::thread b([&] {
      const SharedEvaluator::Cell cell(evaluator);
      const std::lock_guard<std::mutex> lock(library);
      EXPECT_EQ(shared.objective(point(2, 2)), shifted(point(2, 2)));
    });
    a.join();
    b.join();
    EXPECT_EQ(evaluator.statistics().points, 2u);
  });
}

// --jobs is the number of cores simulating: batches, residuals, the simulation after hold_core()
// and the unshared cells' runs (run_on_core) never run on more cores than the evaluator has,
// however many cells are in flight.
TEST(SharedEvaluator, NeverSimulatesOnMoreCoresThanItHas) {
  constexpr std::size_t kCores = 2;
  std::atomic<int> simulating{0}, most{0};
  const auto simulate = [&] {
    const int now = ++simulating;
    for (int seen = most.load(); now > seen && !most.compare_exchange_weak(seen, now);) {
    }
    std::this_thread::sleep_for(std::chrono::microseconds(300));
    --simulating;
  };
  Problem problem = logged_problem(std::make_shared<BatchLog>());
  problem.batch_objective = [&](const PointSet& points, std::span<double> values) {
    simulate();
    for (std::size_t i = 0; i < points.size(); ++i) values[i] = shifted(points[i]);
  };
  problem.residual_count = 1;
  problem.residuals = [&](std::span<const double> x, std::span<double> r, double& f) {
    simulate();
    f = shifted(x);
    r[0] = std::sqrt(f);
    return true;
  };
  finishes_within(std::chrono::seconds(60), [&] {
    SharedEvaluator evaluator(kCores, kLanes, std::chrono::hours(1));
    const Problem shared = evaluator.share("shifted", problem);
    std::vector<std::thread> unshared;  // threads without a Cell: no batch waits for them
    for (int t = 0; t < 4; ++t)
      unshared.emplace_back([&] {
        for (int run = 0; run < 10; ++run) evaluator.run_on_core(simulate);
      });
    run_cells_on_threads(evaluator, 24, [&](std::size_t c, SharedEvaluator::Cell& cell) {
      std::array<double, 1> r{};
      for (std::size_t step = 0; step < 10; ++step) {
        const std::vector<double> x = point(c, step);
        double f = 0.0;
        if (c % 4 == 0) {
          ASSERT_TRUE(shared.residuals(x, r, f));
        } else {
          f = shared.objective(x);
        }
        ASSERT_EQ(f, shifted(x));
      }
      // A record's extra flights, under the core the cell then holds to its end.
      cell.hold_core();
      simulate();
      double f = 0.0;
      ASSERT_TRUE(shared.residuals(point(c, 0), r, f));
    });
    for (std::thread& t : unshared) t.join();
  });
  EXPECT_GE(most.load(), 1);
  EXPECT_LE(most.load(), static_cast<int>(kCores));
}

// A cell waiting for work outside its thread (a python: cell's process, optimizers/
// external_work.h) is not active meanwhile: the other cell's partial batch runs at once, where
// it would otherwise wait out the patience (an hour here).
TEST(SharedEvaluator, ACellWaitingOnExternalWorkDoesNotHoldBackTheBatches) {
  finishes_within(std::chrono::seconds(60), [&] {
    SharedEvaluator evaluator(1, kLanes, std::chrono::hours(1));
    const Problem shared = evaluator.share("shifted", logged_problem(std::make_shared<BatchLog>()));
    std::promise<void> away, evaluated;
    std::thread a([&] {
      const SharedEvaluator::Cell cell(evaluator);
      ASSERT_EQ(external_work_host(), &cell);
      {
        const ExternalWait waiting;
        away.set_value();
        evaluated.get_future().wait();
      }
      EXPECT_EQ(shared.objective(point(1, 1)), shifted(point(1, 1)));  // back, alone
    });
    away.get_future().wait();
    std::thread b([&] {
      const SharedEvaluator::Cell cell(evaluator);
      EXPECT_EQ(shared.objective(point(2, 2)), shifted(point(2, 2)));
      evaluated.set_value();
    });
    a.join();
    b.join();
    EXPECT_EQ(evaluator.statistics().partial_batches, 2u);
  });
  EXPECT_EQ(external_work_host(), nullptr);  // no Cell on this thread
}

// At most `cores` external processes at once; once stopped, a cell waiting for one is stopped.
TEST(SharedEvaluator, ExternalProcessesAreAsManyAsCoresAndStopWithIt) {
  finishes_within(std::chrono::seconds(60), [&] {
    constexpr std::size_t kCores = 2;
    SharedEvaluator evaluator(kCores, kLanes);
    std::atomic<int> alive{0}, most{0};
    run_cells_on_threads(evaluator, 6, [&](std::size_t, SharedEvaluator::Cell&) {
      const ExternalWait waiting;
      const ExternalProcessSlot slot;
      const int now = ++alive;
      for (int seen = most.load(); now > seen && !most.compare_exchange_weak(seen, now);) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      --alive;
    });
    EXPECT_GE(most.load(), 1);
    EXPECT_LE(most.load(), static_cast<int>(kCores));

    std::promise<void> stopped;
    const std::shared_future<void> release = stopped.get_future().share();
    std::atomic<std::size_t> holding{0};
    std::atomic<int> refused{0};
    std::vector<std::thread> cells;
    for (std::size_t c = 0; c < kCores; ++c)
      cells.emplace_back([&] {
        const SharedEvaluator::Cell cell(evaluator);
        const ExternalWait waiting;
        const ExternalProcessSlot slot;
        ++holding;
        release.wait();
      });
    while (holding < kCores) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    // Every slot is taken: the late cell waits for one until the stop, or finds it stopped.
    std::thread late([&] {
      const SharedEvaluator::Cell cell(evaluator);
      const ExternalWait waiting;
      try {
        const ExternalProcessSlot slot;
      } catch (const StopRequested&) {
        ++refused;
      }
    });
    evaluator.stop();
    late.join();
    EXPECT_EQ(refused.load(), 1);
    stopped.set_value();
    for (std::thread& t : cells) t.join();
  });
}

// --- Campaigns -----------------------------------------------------------------------------

const OptimizerRegistry& registry() {
  return testing::builtin_registry();
}

fs::path fresh_dir(const std::string& name) {
  return testing::fresh_temp_dir("lanes", name);
}

// The records of a results file without their wall times, sorted.
std::vector<std::string> canonical_records(const fs::path& results) {
  std::ifstream in(results);
  std::vector<std::string> records;
  for (std::string line; std::getline(in, line);) {
    nlohmann::json record = nlohmann::json::parse(line);
    testing::erase_timings(record);
    records.push_back(record.dump());
  }
  std::sort(records.begin(), records.end());
  return records;
}

std::vector<std::string> campaign_records(const std::string& config, const std::string& name,
                                          std::size_t jobs, bool lane_sharing) {
  const fs::path dir = fresh_dir(name);
  std::ostringstream log;
  CampaignRunOptions options{dir.string(), jobs, false, 0};
  options.lane_sharing = lane_sharing;
  finishes_within(std::chrono::seconds(300), [&] {
    const CampaignOutcome outcome =
        run_campaign(parse_campaign_config(config, registry()), registry(), options, log);
    EXPECT_EQ(outcome.ran, outcome.total_cells);
  });
  std::vector<std::string> records = canonical_records(dir / "results.jsonl");
  fs::remove_all(dir);
  return records;
}

// Sequential optimizers, small batches and a population, whose objectives' batch path equals
// their scalar path: the records must not depend on sharing or on --jobs.
std::string test_function_config() {
  std::string optimizers =
      R"({"name": "random", "options": {"batch_size": 3}}, {"name": "pso", "options":
          {"population": 5}}, {"name": "cmaes"})";
  for (const char* name : {"nlopt:LN_BOBYQA", "nlopt:LN_SBPLX"})
    if (registry().contains(name)) optimizers += R"(, {"name": ")" + std::string(name) + "\"}";
  return R"({"optimizers": [)" + optimizers +
         R"(], "problems": ["sphere:3", "rosenbrock:4"], "seeds": 3, "budget": 90, "seed": 5})";
}

TEST(LaneSharing, RecordsAreTheSameOnAndOffAtOneAndTwoJobs) {
  const std::string config = test_function_config();
  const std::vector<std::string> off = campaign_records(config, "off", 1, false);
  ASSERT_FALSE(off.empty());
  EXPECT_EQ(campaign_records(config, "on-1", 1, true), off);
  EXPECT_EQ(campaign_records(config, "on-2", 2, true), off);
  EXPECT_EQ(campaign_records(config, "off-2", 2, false), off);
}

// The quadrotor's lanes are bit-identical to its scalar path (tests/test_one_arithmetic.cpp), so
// sharing changes no record there either (robust:step's mean over its variants included): not J,
// not the history, not the generalisation flights (which share lanes too), not ceres's residuals.
TEST(LaneSharing, QuadrotorRecordsAreTheSameOnAndOffAtOneAndTwoJobs) {
  std::string optimizers = R"({"name": "random", "options": {"batch_size": 3}}, {"name": "cmaes",
      "options": {"population": 4}})";
  if (registry().contains("nlopt:LN_BOBYQA")) optimizers += R"(, {"name": "nlopt:LN_BOBYQA"})";
  // ceres's difference Jacobians and trial points share the lanes as batches of residuals.
  if (registry().contains("ceres")) optimizers += R"(, {"name": "ceres"})";
  const std::string config = R"({"optimizers": [)" + optimizers +
                             R"(], "problems": ["step", "loop:yaw", {"name": "robust:step",
                                 "budget": 5, "seeds": 1}], "seeds": 2, "budget": 14,
                                 "seed": 8})";
  const std::vector<std::string> off = campaign_records(config, "step-off", 1, false);
  ASSERT_FALSE(off.empty());
  EXPECT_NE(off.front().find("\"generalisation\""), std::string::npos);
  EXPECT_EQ(campaign_records(config, "step-on-1", 1, true), off);
  EXPECT_EQ(campaign_records(config, "step-on-2", 2, true), off);
}

// With lane sharing each record's cost says what its points cost in the lanes: every evaluation
// of these optimizers is a point there, each point carries its share of its batch's CPU time, and
// the cell waited at least that long for them. Without lane sharing there is no such part.
TEST(LaneSharing, EachRecordSaysWhatItsPointsCostInTheLanes) {
  for (const bool lane_sharing : {true, false}) {
    const fs::path dir = fresh_dir(lane_sharing ? "usage-on" : "usage-off");
    std::ostringstream log;
    CampaignRunOptions options{dir.string(), 2, false, 0};
    options.lane_sharing = lane_sharing;
    // Test functions do not share lanes (campaign/tuning_run.h, shares_lanes): quadrotor ones.
    const char* config = R"({"optimizers": [{"name": "random", "options": {"batch_size": 3}},
        {"name": "pso", "options": {"population": 5}}, {"name": "cmaes"}],
        "problems": ["step", {"name": "robust:step", "budget": 6}], "seeds": 1, "budget": 20,
        "seed": 3})";
    run_campaign(parse_campaign_config(config, registry()), registry(), options, log);
    std::ifstream in(dir / "results.jsonl");
    std::size_t records = 0;
    for (std::string line; std::getline(in, line); ++records) {
      const nlohmann::json record = nlohmann::json::parse(line);
      ASSERT_TRUE(record.contains("cost")) << line;
      const nlohmann::json& cost = record["cost"];
      if (!lane_sharing) {
        EXPECT_FALSE(cost.contains("lanes")) << line;
        continue;
      }
      ASSERT_TRUE(cost.contains("lanes")) << line;
      const nlohmann::json& lanes = cost["lanes"];
      EXPECT_EQ(lanes["points"], record["evaluations"]) << line;
      EXPECT_GT(lanes["batch_cpu_s"].get<double>(), 0.0) << line;
      EXPECT_GE(lanes["wait_s"].get<double>() + 1e-6, lanes["batch_cpu_s"].get<double>()) << line;
    }
    EXPECT_GT(records, 0u);
    fs::remove_all(dir);
  }
}

TEST(LaneSharing, ACampaignOfOneCellCompletes) {
  const char* config = R"({"optimizers": [{"name": "random", "options": {"batch_size": 1}}],
    "problems": ["rosenbrock:2"], "seeds": 1, "budget": 40, "seed": 2})";
  EXPECT_EQ(campaign_records(config, "alone-on", 2, true),
            campaign_records(config, "alone-off", 2, false));
}

// Evaluates `after` points, one at a time, then throws what minimize() does not turn into a
// failed run (a std::exception would be a record with termination "failed"): a cell that fails
// in the middle of a run while other cells wait for their points.
struct Deliberate {};
struct FailingLater {
  static constexpr const char* kName = "failing-later";
  static constexpr const char* kDescription = "fails after a few evaluations";
  struct Options {
    std::size_t after = 3;
    template <class V>
    void visit(V& v) {
      v("after", after, "evaluations before the failure");
    }
    std::string validate() const { return ""; }
  };
  explicit FailingLater(const Options& o) : options_(o) {}
  const Options& options() const { return options_; }
  std::string check(const Problem&) const { return ""; }
  Outcome run(Context& context) const {
    for (std::size_t i = 0; i < options_.after; ++i) context.evaluate(context.start());
    throw Deliberate{};
  }
  Options options_;
};

TEST(LaneSharing, AFailingCellStopsTheCampaign) {
  OptimizerRegistry with_failing = builtin_optimizers();
  with_failing.add<FailingLater>();
  const CampaignConfig config = parse_campaign_config(
      R"({"optimizers": [{"name": "random", "options": {"batch_size": 1}},
          {"name": "failing-later"}], "problems": ["step"], "seeds": 12, "budget": 20000})",
      with_failing);
  finishes_within(std::chrono::seconds(120), [&] {
    std::size_t records = 0;
    const std::exception_ptr error = run_cells(
        config, with_failing, campaign_cells(config), 2,
        [&](const std::string&, std::size_t) { ++records; }, {}, true);
    ASSERT_TRUE(error);
    EXPECT_THROW(std::rethrow_exception(error), Deliberate);
    EXPECT_EQ(records, 0u);  // the random cells were stopped long before their budget
  });
}

TEST(LaneSharing, APollThatAsksStopsTheCells) {
  const CampaignConfig config = parse_campaign_config(
      R"({"optimizers": [{"name": "random", "options": {"batch_size": 1}}],
          "problems": ["sphere:2"], "seeds": 40, "budget": 1000000})",
      registry());
  finishes_within(std::chrono::seconds(120), [&] {
    std::size_t records = 0, polls = 0;
    const auto started = std::chrono::steady_clock::now();
    const std::exception_ptr error = run_cells(
        config, registry(), campaign_cells(config), 2,
        [&](const std::string&, std::size_t) { ++records; }, [&] { return ++polls > 3; }, true);
    EXPECT_FALSE(error);
    EXPECT_EQ(records, 0u);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
              30.0);
  });
}

// A stopped quadrotor cell still flies its generalisation flights (run_tuning does), in lanes
// that have stopped: it is abandoned like the others, and the stop is no error.
TEST(LaneSharing, APollThatAsksStopsQuadrotorCellsWithoutAnError) {
  const CampaignConfig config = parse_campaign_config(
      R"({"optimizers": [{"name": "random", "options": {"batch_size": 1}}],
          "problems": ["loop:yaw"], "seeds": 12, "budget": 1000000})",
      registry());
  finishes_within(std::chrono::seconds(120), [&] {
    std::size_t records = 0, polls = 0;
    const std::exception_ptr error = run_cells(
        config, registry(), campaign_cells(config), 2,
        [&](const std::string&, std::size_t) { ++records; }, [&] { return ++polls > 20; }, true);
    EXPECT_FALSE(error);
    EXPECT_EQ(records, 0u);
  });
}

TEST(LaneSharing, TheCommandLineRefusesABadValueAndDocumentsTheOption) {
  const fs::path root = fresh_dir("cli");
  const ChildResult bad = run_quadtune_child(
      {"campaign", "--out", (root / "never").string(), "--lane-sharing", "maybe"}, root / "bad");
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  EXPECT_NE(bad.err.find("--lane-sharing must be on or off, got 'maybe'"), std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(root / "never"));
  const ChildResult help = run_quadtune_child({"campaign", "--help"}, root / "help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--lane-sharing"), std::string::npos) << help.out;
  fs::remove_all(root);
}

}  // namespace
}  // namespace quadtune
