#include "quadtune/optimizers/scalarised.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "quadtune/optimizers/minimize.h"

namespace quadtune {
namespace {

bool own_key(const std::string& key) {
  std::vector<OptionDoc> docs = option_docs(ScalarisedOptions{});
  return std::any_of(docs.begin(), docs.end(), [&](const OptionDoc& d) { return d.key == key; });
}

// A weight vector drawn uniformly on the simplex: normalised exponential draws (for two
// objectives, w_1 uniform on [0, 1) and w_2 = 1 - w_1).
std::vector<double> draw_weights(Random& random, std::size_t objectives) {
  std::vector<double> w(objectives);
  if (objectives == 2) {
    w[0] = random.uniform();
    w[1] = 1.0 - w[0];
    return w;
  }
  double total = 0.0;
  for (double& v : w) total += v = -std::log(1.0 - random.uniform());
  for (double& v : w) v = total > 0.0 ? v / total : 1.0 / static_cast<double>(objectives);
  return w;
}

// The single-objective problem a weight vector makes of the context's: every evaluation goes
// through the context (its budget, archive and observers), then is scalarised.
class WeightedProblem {
 public:
  WeightedProblem(MultiObjectiveContext& context, const ScalarisedOptions& options,
                  std::vector<double> weights)
      : context_(context), options_(options), weights_(std::move(weights)) {}

  double scalarise(std::span<const double> f) const {
    const std::optional<HypervolumeReference>& reference = context_.problem().reference;
    double weighted = 0.0, largest = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < f.size(); ++k) {
      const double normalised =
          reference ? (f[k] - reference->ideal[k]) / (reference->nadir[k] - reference->ideal[k])
                    : f[k];
      weighted += weights_[k] * normalised;
      largest = std::max(largest, weights_[k] * normalised);
    }
    if (options_.scalarisation == "weighted_sum") return weighted;
    return largest + options_.rho * weighted;
  }

  Problem problem() const {
    const MultiObjectiveProblem& mo = context_.problem();
    const std::size_t m = mo.objective_count();
    Problem p;
    p.name = mo.name + " scalarised";
    p.lower = mo.lower;
    p.upper = mo.upper;
    p.start = mo.start;
    p.objective = [this, m](std::span<const double> x) {
      std::vector<double> f(m);
      context_.evaluate(x, f);
      return scalarise(f);
    };
    p.batch_objective = [this, m](const PointSet& points, std::span<double> values) {
      std::vector<double> f(points.size() * m);
      context_.evaluate(points, f);
      for (std::size_t i = 0; i < points.size(); ++i)
        values[i] = scalarise(std::span<const double>(f).subspan(i * m, m));
    };
    return p;
  }

 private:
  MultiObjectiveContext& context_;
  const ScalarisedOptions& options_;
  std::vector<double> weights_;
};

}  // namespace

std::string ScalarisedOptions::validate() const {
  if (weight_vectors < 1) return "weight_vectors must be at least 1";
  if (scalarisation != "tchebycheff" && scalarisation != "weighted_sum")
    return "scalarisation must be tchebycheff or weighted_sum, got '" + scalarisation + "'";
  if (!(rho >= 0.0 && rho <= 1.0)) return "rho must lie in [0, 1]";
  return "";
}

nlohmann::ordered_json Scalarised::options_json() const {
  nlohmann::ordered_json out = options_to_json(options_);
  const nlohmann::ordered_json inner = inner_.options();
  for (const auto& [key, value] : inner.items()) out[key] = value;
  return out;
}

std::string Scalarised::check(const MultiObjectiveProblem& problem) const {
  Problem box;
  box.name = problem.name;
  box.lower = problem.lower;
  box.upper = problem.upper;
  box.objective = [](std::span<const double>) { return 0.0; };
  return inner_.check(box);
}

Outcome Scalarised::run(MultiObjectiveContext& context) const {
  const std::size_t per_run =
      (context.budget() + options_.weight_vectors - 1) / options_.weight_vectors;
  for (std::size_t run = 0; context.remaining() > 0; ++run) {
    const WeightedProblem weighted(context, options_,
                                   draw_weights(context.random(), context.objective_count()));
    const std::uint64_t seed = context.random().next();
    const std::size_t before = context.evaluations();
    const Summary inner =
        minimize(inner_, weighted.problem(), {std::min(per_run, context.remaining()), seed, {}});
    // The context's observers asked to stop, inside the inner run.
    if (inner.termination == Termination::kStoppedByObserver) throw StopRequested{};
    if (inner.termination == Termination::kFailed)
      return {Termination::kFailed, inner_.name() + " failed on weight vector " +
                                        std::to_string(run + 1) + ": " + inner.message};
    if (context.evaluations() == before)
      return {Termination::kFailed,
              inner_.name() + " evaluated nothing on weight vector " + std::to_string(run + 1)};
    if (context.remaining() > 0) context.add_restart();
  }
  throw BudgetExhausted{};
}

Optimizer Scalarised::make(const OptimizerRegistry& registry, std::string_view inner_name,
                           std::span<const OptionAssignment> assignments) {
  std::vector<OptionAssignment> own, inner_options;
  for (const OptionAssignment& a : assignments)
    (own_key(a.first) ? own : inner_options).push_back(a);
  const std::string name = kPrefix + std::string(inner_name);
  Optimizer inner = [&] {
    try {
      return registry.make(inner_name, inner_options);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string(kPrefix) + e.what());
    }
  }();
  if (!inner.single_objective())
    throw std::invalid_argument(name + ": " + inner.name() +
                                " is not a single-objective optimizer, so there is nothing to "
                                "scalarise for");
  Scalarised scalarised(std::move(inner),
                        OptimizerRegistry::resolve_options<ScalarisedOptions>(name, own));
  const std::string full_name = scalarised.name();
  return Optimizer(std::move(scalarised), full_name);
}

}  // namespace quadtune
