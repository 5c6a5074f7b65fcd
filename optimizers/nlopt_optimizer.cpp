#include "quadtune/optimizers/nlopt_optimizer.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <exception>
#include <mutex>
#include <new>
#include <span>
#include <stdexcept>
#include <thread>

#include <nlopt.hpp>

#include "quadtune/util/join.h"

namespace quadtune {

std::string NloptOptions::validate() const {
  if (!(initial_step >= 0.0 && initial_step <= 0.5))
    return "initial_step must lie in [0, 0.5] (0: NLopt's default; BOBYQA needs at most half "
           "the box)";
  if (xtol_rel < 0.0) return "xtol_rel must be non-negative (0 disables it)";
  if (ftol_rel < 0.0) return "ftol_rel must be non-negative (0 disables it)";
  if (population == 1) return "population must be 0 (NLopt's default) or at least 2";
  if (population > static_cast<std::size_t>(INT_MAX)) return "population is too large";
  return "";
}

namespace {

// NLopt's generator may be one per process: then one NLopt run at a time (see the header).
std::mutex& nlopt_mutex() {
  static std::mutex mutex;
  return mutex;
}

// The points a short CRS2 run (a method that draws from NLopt's generator) evaluates, from the
// generator's current state.
std::vector<double> random_probe() {
  nlopt::opt opt(nlopt::GN_CRS2_LM, 2);
  opt.set_lower_bounds(std::vector<double>{-1.0, -1.0});
  opt.set_upper_bounds(std::vector<double>{1.0, 1.0});
  opt.set_maxeval(24);
  std::vector<double> points;
  opt.set_min_objective(
      [](unsigned n, const double* x, double*, void* data) {
        auto& seen = *static_cast<std::vector<double>*>(data);
        seen.insert(seen.end(), x, x + n);
        return x[0] * x[0] + x[1] * x[1];
      },
      &points);
  std::vector<double> x{0.5, 0.5};
  double f = 0.0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
    // Only the points matter.
  }
  return points;
}

// Whether this NLopt keeps its generator per thread, tested once with the public API only: a
// thread that reseeds and draws between our seeding and our run must leave our run as it was.
bool nlopt_generator_is_thread_local() {
  static const bool thread_local_generator = [] {
    const std::lock_guard<std::mutex> lock(nlopt_mutex());
    nlopt::srand(12345);
    const std::vector<double> alone = random_probe();
    nlopt::srand(12345);
    std::thread other([] {
      nlopt::srand(54321);
      random_probe();
    });
    other.join();
    return random_probe() == alone;
  }();
  return thread_local_generator;
}

std::string algorithm_string(int a) {
  return nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a));
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

// Why quadtune does not offer an algorithm, or "" when it does.
std::string unavailable_reason(int a) {
  switch (a) {
    case NLOPT_LD_LBFGS_NOCEDAL:
      return "LD_LBFGS_NOCEDAL is not implemented in NLopt 2.7";
    case NLOPT_GD_STOGO:
    case NLOPT_GD_STOGO_RAND:
    case NLOPT_GN_AGS:
      return algorithm_string(a) + " is only in NLopt's C++ library (libnlopt_cxx), not the C one";
    case NLOPT_LN_NEWUOA:
      return "LN_NEWUOA ignores the bounds and would evaluate outside the box; use LN_NEWUOA_BOUND";
    // Their runs depend on what the heap held before them: with glibc's MALLOC_PERTURB_ set,
    // the same seed gives other points (and, on rastrigin:4, a NaN step). Not reproducible, so
    // not a benchmark entry. Test: Nlopt.EveryOfferedAlgorithmIgnoresTheHeapsContents.
    case NLOPT_LD_TNEWTON_PRECOND:
    case NLOPT_LD_TNEWTON_PRECOND_RESTART:
      return algorithm_string(a) +
             " reads uninitialised memory in NLopt 2.7 (its runs depend on the heap's contents); "
             "use"
             " LD_TNEWTON or LD_TNEWTON_RESTART";
    default:
      return "";
  }
}

bool available(int a) {
  return unavailable_reason(a).empty();
}

bool requires_local(int a) {
  return a == NLOPT_G_MLSL || a == NLOPT_G_MLSL_LDS || a == NLOPT_AUGLAG || a == NLOPT_AUGLAG_EQ;
}

bool accepts_local(int a) {
  return requires_local(a) || a == NLOPT_GN_MLSL || a == NLOPT_GD_MLSL || a == NLOPT_GN_MLSL_LDS ||
         a == NLOPT_GD_MLSL_LDS || a == NLOPT_LN_AUGLAG || a == NLOPT_LN_AUGLAG_EQ ||
         a == NLOPT_LD_AUGLAG || a == NLOPT_LD_AUGLAG_EQ;
}

// A local optimizer for MLSL or AUGLAG: an LN_ or LD_ algorithm that needs no local one itself.
bool usable_as_local(int a) {
  const std::string s = algorithm_string(a);
  return available(a) && !accepts_local(a) && (starts_with(s, "LN_") || starts_with(s, "LD_"));
}

bool is_global(int a) {
  return algorithm_string(a)[0] == 'G';
}

bool uses_gradient(int a) {
  const std::string s = algorithm_string(a);
  return starts_with(s, "LD_") || starts_with(s, "GD_");
}

// The default local optimizers of GD_MLSL(_LDS) and LD_AUGLAG(_EQ) are gradient-based.
bool default_local_uses_gradient(int a) {
  return a == NLOPT_GD_MLSL || a == NLOPT_GD_MLSL_LDS || a == NLOPT_LD_AUGLAG ||
         a == NLOPT_LD_AUGLAG_EQ;
}

std::vector<std::string> names(bool derivative_free_only) {
  std::vector<std::string> out;
  for (int a = 0; a < NLOPT_NUM_ALGORITHMS; ++a) {
    if (!available(a)) continue;
    const std::string s = algorithm_string(a);
    if (derivative_free_only && uses_gradient(a)) continue;
    if (derivative_free_only && default_local_uses_gradient(a)) continue;
    const std::string local = derivative_free_only ? "+<LN_LOCAL>" : "+<LOCAL>";
    if (requires_local(a))
      out.push_back(s + local);
    else if (accepts_local(a))
      out.push_back(s + "[" + local + "]");
    else
      out.push_back(s);
  }
  return out;
}

// The NLopt algorithm named `text`, or -1 (with `why` set) when there is none or it is not
// offered.
int parse_algorithm(std::string_view text, std::string& why) {
  const std::string name(text);
  const int a = nlopt_algorithm_from_string(name.c_str());
  if (a < 0 || a >= NLOPT_NUM_ALGORITHMS) {
    why = "unknown NLopt algorithm '" + name + "'";
    return -1;
  }
  why = unavailable_reason(a);
  return why.empty() ? a : -1;
}

[[noreturn]] void unknown_algorithm(std::string_view algorithm, const std::string& why) {
  throw std::invalid_argument(std::string("nlopt:") + std::string(algorithm) + ": " + why +
                              " (valid: " + join_names(NloptOptimizer::algorithm_names()) +
                              "; LOCAL is an LN_ or LD_ algorithm)");
}

// What the objective callback shares with run_once().
struct CallbackData {
  Context* context;
  InterruptionLatch latch;
  std::exception_ptr error;  // an exception from the problem, carried across NLopt
};

double objective(unsigned n, const double* x, double* gradient, void* data) {
  CallbackData& d = *static_cast<CallbackData*>(data);
  // Stopping already: an algorithm that calls again before it checks gets no more evaluations.
  if (d.latch.interrupted() || d.error) throw nlopt::forced_stop();
  double f = HUGE_VAL;
  bool evaluated = false;
  try {
    evaluated = d.latch.guard([&] {
      const std::span<const double> point(x, n);
      if (gradient == nullptr) {
        f = d.context->evaluate(point);
        return;
      }
      f = d.context->evaluate_gradient(point, {gradient, n});
      // NLopt would step to NaN: say where instead.
      if (!std::all_of(gradient, gradient + n, [](double g) { return std::isfinite(g); }))
        throw std::runtime_error("the gradient of " + d.context->problem().name +
                                 " is not finite at evaluation " +
                                 std::to_string(d.context->evaluations()));
    });
  } catch (...) {
    d.error = std::current_exception();
  }
  // nlopt.hpp's wrapper catches this, records a forced stop and stops NLopt gracefully; its
  // optimize() then throws nlopt::forced_stop, which run_once() catches.
  if (!evaluated) throw nlopt::forced_stop();
  return f;
}

// How one NLopt run ended, when it was not interrupted (interruptions are rethrown).
struct RunEnd {
  int result = NLOPT_FAILURE;  // nlopt_result
  std::string error;           // a failure's message; empty otherwise
};

}  // namespace

NloptOptimizer::NloptOptimizer(std::string_view algorithm, const Options& options)
    : options_(options), algorithm_(algorithm) {
  const std::size_t plus = algorithm.find('+');
  std::string why;
  main_ = parse_algorithm(algorithm.substr(0, plus), why);
  if (main_ < 0) unknown_algorithm(algorithm, why);
  if (plus != std::string_view::npos) {
    if (!accepts_local(main_))
      unknown_algorithm(algorithm, algorithm_string(main_) + " takes no local optimizer");
    local_ = parse_algorithm(algorithm.substr(plus + 1), why);
    if (local_ < 0) unknown_algorithm(algorithm, why);
    if (!usable_as_local(local_))
      unknown_algorithm(algorithm, "the local optimizer must be an LN_ or LD_ algorithm");
  } else if (requires_local(main_)) {
    unknown_algorithm(algorithm, algorithm_string(main_) + " needs a local optimizer, as in " +
                                     algorithm_string(main_) + "+LN_BOBYQA");
  }
  needs_gradient_ = uses_gradient(main_) || (local_ >= 0 && uses_gradient(local_)) ||
                    (local_ < 0 && default_local_uses_gradient(main_));
}

std::vector<std::string> NloptOptimizer::algorithm_names() {
  return names(false);
}
std::vector<std::string> NloptOptimizer::derivative_free_names() {
  return names(true);
}

std::string NloptOptimizer::check(const Problem& problem) const {
  if (needs_gradient_ && !problem.has_gradient())
    return algorithm_ + " needs the objective's gradient, which " + problem.name +
           " does not have; derivative-free algorithms: " + join_names(derivative_free_names());
  if (main_ == NLOPT_GN_CRS2_LM && options_.population > 0 &&
      options_.population < problem.dimension() + 1)
    return "GN_CRS2_LM needs a population of at least dimension + 1 = " +
           std::to_string(problem.dimension() + 1) + ", got " + std::to_string(options_.population);
  return "";
}

namespace {

// One NLopt run from x (which it leaves at NLopt's best point). Rethrows an interruption or an
// exception from the problem; returns NLopt's result or failure otherwise.
RunEnd run_once(Context& context, const NloptOptions& options, int main, int local,
                std::vector<double>& x) {
  const std::size_t n = context.dimension();
  nlopt::opt opt(static_cast<nlopt::algorithm>(main), static_cast<unsigned>(n));
  CallbackData data{&context, {}, nullptr};
  RunEnd end;
  try {
    opt.set_min_objective(objective, &data);
    opt.set_lower_bounds(context.lower());
    opt.set_upper_bounds(context.upper());
    opt.set_maxeval(static_cast<int>(std::min<std::size_t>(context.remaining(), INT_MAX)));
    // No absolute x tolerance, as by default, but stored: NLopt 2.7.1 copies this vector into
    // the default local optimizer of MLSL and AUGLAG and crashes when it is unset
    // (stevengj/nlopt#461, fixed after 2.7.1).
    opt.set_xtol_abs(0.0);
    if (options.initial_step > 0.0) {
      std::vector<double> step(n);
      for (std::size_t i = 0; i < n; ++i)
        step[i] = options.initial_step * (context.upper()[i] - context.lower()[i]);
      opt.set_initial_step(step);
    }
    if (options.population > 0) opt.set_population(static_cast<unsigned>(options.population));
    if (!is_global(main)) {
      opt.set_xtol_rel(options.xtol_rel);
      opt.set_ftol_rel(options.ftol_rel);
    }
    if (local >= 0) {
      nlopt::opt local_opt(static_cast<nlopt::algorithm>(local), static_cast<unsigned>(n));
      local_opt.set_xtol_rel(options.xtol_rel);
      local_opt.set_ftol_rel(options.ftol_rel);
      opt.set_local_optimizer(local_opt);
    }

    // The seed is drawn outside the lock, from this run's generator only.
    const unsigned long seed = static_cast<unsigned long>(context.random().next());
    double f = 0.0;
    {
      std::unique_lock<std::mutex> lock(nlopt_mutex(), std::defer_lock);
      if (!nlopt_generator_is_thread_local()) lock.lock();
      nlopt::srand(seed);
      end.result = opt.optimize(x, f);
    }
  } catch (const nlopt::forced_stop&) {
    // Only the callback forces a stop; the reason follows below.
    end.result = NLOPT_FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    end.result = NLOPT_ROUNDOFF_LIMITED;  // not an error: run() decides
  } catch (const std::invalid_argument& e) {
    end.result = NLOPT_INVALID_ARGS;
    end.error = std::string("invalid arguments: ") + e.what();
  } catch (const std::bad_alloc&) {
    end.result = NLOPT_OUT_OF_MEMORY;
    end.error = "out of memory";
  } catch (const std::runtime_error& e) {
    end.result = NLOPT_FAILURE;
    end.error = e.what();
  }
  if (data.error) std::rethrow_exception(data.error);
  data.latch.rethrow_if_interrupted();
  if (end.result == NLOPT_FORCED_STOP) end.error = "NLopt stopped by itself";
  return end;
}

std::vector<double> random_point(Context& context) {
  std::vector<double> x(context.dimension());
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = context.random().uniform(context.lower()[i], context.upper()[i]);
  return x;
}

}  // namespace

Outcome NloptOptimizer::run(Context& context) const {
  const std::string what = name() + ": ";
  std::vector<double> x =
      options_.start == Start::kRandom ? random_point(context) : context.start();
  while (true) {
    if (context.remaining() == 0) throw BudgetExhausted{};  // maxeval 0 would mean no limit
    const std::size_t before = context.evaluations();
    const RunEnd end = run_once(context, options_, main_, local_, x);
    const char* result = nlopt_result_to_string(static_cast<nlopt_result>(end.result));
    if (!end.error.empty()) return {Termination::kFailed, what + result + ": " + end.error};
    if (context.remaining() == 0) throw BudgetExhausted{};
    if (context.evaluations() == before)
      return {Termination::kFailed, what + "NLopt returned " + result + " without evaluating"};
    switch (end.result) {
      case NLOPT_MAXEVAL_REACHED:
        continue;  // NLopt counted more than the Context did: go on from its best point
      case NLOPT_MAXTIME_REACHED:
        return {Termination::kStoppedByObserver, what + result};
      case NLOPT_ROUNDOFF_LIMITED:
        // The local search can make no more progress, typically at an optimum with f or x near
        // 0, where the relative tolerances cannot hold: a failure of this run, but with
        // restarts the same as converging.
        if (options_.restarts == Restarts::kNone)
          return {Termination::kFailed, what + result + ": roundoff errors limited progress"};
        break;
      default:  // SUCCESS, STOPVAL_REACHED, FTOL_REACHED, XTOL_REACHED
        if (options_.restarts == Restarts::kNone) return {Termination::kConverged, what + result};
    }
    context.add_restart();
    x = random_point(context);
  }
}

}  // namespace quadtune
