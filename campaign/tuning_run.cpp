#include "quadtune/campaign/tuning_run.h"

#include <time.h>

#include <algorithm>
#include <iterator>
#include <memory>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>

#include "quadtune/campaign/multi_objective_record.h"
#include "quadtune/campaign/shared_evaluator.h"
#include "quadtune/optimizers/evaluation_memory.h"
#include "quadtune/optimizers/mo_test_functions.h"
#include "quadtune/optimizers/test_functions.h"
#include "quadtune/problems/fitness.h"
#include "quadtune/problems/held_out.h"
#include "quadtune/problems/mo_reference.h"
#include "quadtune/problems/multi_objective_problems.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/util/remembered.h"
#include "quadtune/util/thread_cpu.h"

namespace quadtune {
namespace {

// generalisation() (problems/problem_registry.h) with each held-out flight a point of a problem
// flown in the shared lanes: on the scenario, every gain tuned, J over the joint loops, which is
// the J generalisation() computes.
std::vector<std::pair<std::string, double>> generalisation_in_lanes(
    SharedEvaluator& lanes, const QuadrotorTuningProblem& problem, std::span<const double> x) {
  const std::vector<double> gains = problem.full_gains(x);
  const TuningProblemDefinition& tuned = problem.definition();
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& scenario : kGeneralisationScenarios) {
    TuningProblemDefinition flight{"generalisation:" + scenario,
                                   "",
                                   tuned.layout,
                                   {},
                                   {std::begin(kJointFitnessLoops), std::end(kJointFitnessLoops)},
                                   {scenario}};
    const std::string key =
        flight.name + " " + std::to_string(gains.size()) + " " + to_json(problem.settings()).dump();
    const Problem shared =
        lanes.share_deferred(key, as_generic_problem(std::make_shared<const QuadrotorTuningProblem>(
                                      std::move(flight), problem.settings())));
    out.emplace_back(scenario, shared.objective(gains));
  }
  return out;
}

// A record's generalisation scores, remembered for the process's life by the problem's settings
// and the full gains (util/remembered.h): in the lanes or not, they are the same J.
template <class Compute>
ScenarioScores remembered_generalisation(const QuadrotorTuningProblem& problem,
                                         std::span<const double> x, Compute&& compute) {
  static Remembered<ScenarioScores> scores(1 << 16);
  return scores.get(bits_key(to_json(problem.settings()).dump(), problem.full_gains(x)),
                    std::forward<Compute>(compute));
}

// The cost of one reading of the clock (a system call, not the vDSO): the least of a few
// back-to-back differences. Each stretch between two evaluations holds about one reading, which
// is the meter's cost, not the optimizer's.
double clock_reading_seconds() {
  double least = 1.0;
  double last = thread_cpu_seconds();
  for (int i = 0; i < 32; ++i) {
    const double now = thread_cpu_seconds();
    least = std::min(least, now - last);
    last = now;
  }
  return std::max(0.0, least);
}

// The optimizer's own CPU time (docs/cli.md, result record "cost"): the run's thread CPU time
// outside the problem's callbacks. Every callback of the Problem (objective, batch, residuals,
// Jacobian, gradient) is wrapped to stop the optimizer's clock on entry and restart it on exit;
// with lane sharing the cell's thread waits inside the objective for its points, and that wait is
// the evaluation's, not the optimizer's. A callback that calls another (a batch made of objective
// calls) is counted once, on the outer path; a call from another thread than the run's (none of
// the built-in optimizers makes one) is counted but not timed. The meter is the run's first
// observer, its clock running from on_begin to on_end, and every other observer's on_begin and
// on_end are called with the clock stopped (the campaign waits in on_end for a core to fly the
// record's flights, which is not the optimizer's). Their per-evaluation hooks stay on the clock:
// pausing it costs two readings each, more than what the campaign's observers do there.
class CostMeter : public Observer {
 public:
  CostMeter() : reading_(clock_reading_seconds()) {}

  Problem metered(Problem p) {
    const auto wrap = [this](auto callback, std::size_t OptimizerCost::*calls, auto points) {
      using Callback = decltype(callback);
      return Callback([this, callback, calls, points](auto&&... args) {
        Inside inside(*this);
        ++(cost_.*calls);
        if constexpr (!std::is_same_v<decltype(points), std::nullptr_t>)
          cost_.batch_points += points(args...);
        return callback(std::forward<decltype(args)>(args)...);
      });
    };
    if (p.objective) p.objective = wrap(p.objective, &OptimizerCost::objective_calls, nullptr);
    if (p.batch_objective)
      p.batch_objective =
          wrap(p.batch_objective, &OptimizerCost::batch_calls,
               [](const PointSet& points, std::span<double>) { return points.size(); });
    if (p.residuals) p.residuals = wrap(p.residuals, &OptimizerCost::residual_calls, nullptr);
    if (p.residual_jacobian)
      p.residual_jacobian = wrap(p.residual_jacobian, &OptimizerCost::jacobian_calls, nullptr);
    if (p.gradient) p.gradient = wrap(p.gradient, &OptimizerCost::gradient_calls, nullptr);
    return p;
  }

  void on_begin(const RunInfo&) override {
    owner_ = std::this_thread::get_id();
    outside_since_ = thread_cpu_seconds();
    running_ = true;
  }
  void on_end(const Summary&) override {
    if (running_ && on_owner()) close_stretch();
    running_ = false;
  }
  const OptimizerCost& cost() const { return cost_; }

 public:
  // Keeps the optimizer's clock stopped while a callback runs.
  class Inside {
   public:
    explicit Inside(CostMeter& m) : m_(m), timed_(m.depth_++ == 0 && m.running_ && m.on_owner()) {
      if (timed_) m_.close_stretch();
    }
    ~Inside() {
      --m_.depth_;
      if (timed_) m_.outside_since_ = thread_cpu_seconds();
    }
    Inside(const Inside&) = delete;
    Inside& operator=(const Inside&) = delete;

   private:
    CostMeter& m_;
    bool timed_;
  };

 private:
  bool on_owner() const { return std::this_thread::get_id() == owner_; }
  void close_stretch() {
    cost_.optimizer_cpu_s += std::max(0.0, thread_cpu_seconds() - outside_since_ - reading_);
  }

  double reading_;
  std::thread::id owner_;
  double outside_since_ = 0.0;
  int depth_ = 0;
  bool running_ = false;
  OptimizerCost cost_;
};

// Another observer of the run, its on_begin and on_end called with the meter's clock stopped.
class UnmeteredObserver : public Observer {
 public:
  UnmeteredObserver(Observer& inner, CostMeter& meter) : inner_(inner), meter_(meter) {}
  void on_begin(const RunInfo& info) override {
    CostMeter::Inside paused(meter_);
    inner_.on_begin(info);
  }
  bool on_evaluation(std::span<const double> x, double f, const Progress& p) override {
    return inner_.on_evaluation(x, f, p);
  }
  bool on_generation(const Progress& p) override { return inner_.on_generation(p); }
  void on_end(const Summary& summary) override {
    CostMeter::Inside paused(meter_);
    inner_.on_end(summary);
  }

 private:
  Observer& inner_;
  CostMeter& meter_;
};
// A multi-objective run: the optimizer on mo:P (or a test function), then the record's `mo`
// field, with the held-out test of the front's three points for a quadrotor problem, and the
// first objective's generalisation scores and held-out test as in a single-objective record.
TuningRun run_multi_objective_tuning(const Optimizer& optimizer, std::string_view problem_name,
                                     const ModelSettings& settings, std::size_t budget,
                                     std::uint64_t seed, std::vector<Observer*> observers) {
  std::shared_ptr<const QuadrotorTuningProblem> quadrotor;
  MultiObjectiveProblem problem;
  std::optional<int> function_id;
  if (is_mo_test_function_name(problem_name)) {
    problem = make_mo_test_function(problem_name);
  } else {
    quadrotor = std::make_shared<const QuadrotorTuningProblem>(
        make_tradeoff_quadrotor_problem(problem_name, settings));
    problem = as_tradeoff_problem(quadrotor, std::string(problem_name));
    if (const auto entry = MultiObjectiveReferences::builtin().find(problem_name))
      function_id = entry->function_id;
  }
  const MultiObjectiveSummary result =
      minimize(optimizer, problem, {budget, seed, std::move(observers)});
  TuningRun run{result.summary, {}};
  // A run stopped by an observer is abandoned: its tests would only delay the stop.
  const bool test = quadrotor && result.summary.termination != Termination::kStoppedByObserver;
  PointExtrasOf extras;
  if (test)
    extras = [&](const std::vector<double>& x) {
      return PointExtras{
          quadrotor->full_gains(x),
          to_json(remembered_held_out_test(quadrotor->settings(), quadrotor->loop_gains(x)))};
    };
  run.extras.multi_objective = multi_objective_record(result, extras, function_id);
  if (quadrotor && !run.summary.best_x.empty()) {
    run.extras.generalisation = generalisation(*quadrotor, run.summary.best_x);
    run.extras.best_gains = quadrotor->full_gains(run.summary.best_x);
    // best_x's test: the best_J point's where that is best_x (it is chosen inside the frame, so
    // it is not when the lowest J lies beyond the nadir's effort), else flown here.
    const nlohmann::ordered_json& points = run.extras.multi_objective["points"];
    if (test && points.contains("best_J") && points["best_J"]["x"] == run.summary.best_x &&
        points["best_J"].contains("held_out"))
      run.extras.held_out = points["best_J"]["held_out"];
    else if (test)
      run.extras.held_out = extras(run.summary.best_x).held_out;
  }
  return run;
}

}  // namespace

bool shares_lanes(std::string_view problem) {
  // A multi-objective cell evaluates whole generations (or a scalarised optimizer's) itself and
  // runs on a core of its own.
  return !is_test_function_name(problem) && !is_multi_objective_problem_name(problem);
}

TuningRun run_tuning(const Optimizer& optimizer, std::string_view problem_name,
                     const ModelSettings& settings, std::size_t budget, std::uint64_t seed,
                     std::vector<Observer*> observers, SharedEvaluator* lanes) {
  if (is_multi_objective_problem_name(problem_name))
    return run_multi_objective_tuning(optimizer, problem_name, settings, budget, seed,
                                      std::move(observers));
  auto [problem, quadrotor] = make_named_problem(problem_name, settings);
  // The same problem with the same settings shares lanes.
  if (lanes)
    problem = lanes->share(std::string(problem_name) + " " + to_json(settings).dump(), problem);
  // A quadrotor point asked for again is answered from the run's memory, not flown again
  // (optimizers/evaluation_memory.h); inside the meter, so the lookups are the problem's time.
  EvaluationMemory memory;
  if (quadrotor) problem = memory.remembering(std::move(problem));
  CostMeter meter;
  problem = meter.metered(std::move(problem));
  std::vector<UnmeteredObserver> unmetered;
  unmetered.reserve(observers.size());
  std::vector<Observer*> all = {&meter};
  for (Observer* o : observers) all.push_back(&unmetered.emplace_back(*o, meter));
  TuningRun run{minimize(optimizer, problem, {budget, seed, std::move(all)}), {}};
  run.extras.cost = meter.cost();
  run.extras.cost->repeated_objective = memory.repeats().objective;
  run.extras.cost->repeated_batch_points = memory.repeats().batch_points;
  if (quadrotor && !run.summary.best_x.empty()) {
    run.extras.generalisation = remembered_generalisation(*quadrotor, run.summary.best_x, [&] {
      return lanes ? generalisation_in_lanes(*lanes, *quadrotor, run.summary.best_x)
                   : generalisation(*quadrotor, run.summary.best_x);
    });
    // A run stopped by an observer is abandoned (an interrupted campaign cell, run again on
    // resume): its test would only delay the stop.
    if (run.summary.termination != Termination::kStoppedByObserver)
      run.extras.held_out = held_out_record(*quadrotor, run.summary.best_x);
    run.extras.best_gains = quadrotor->full_gains(run.summary.best_x);
  }
  return run;
}

}  // namespace quadtune
