#pragma once

// Extension API: an out-of-tree optimizer includes this as <quadtune/optimizers/optimizer.h>
// (docs/optimizers.md).
//
// An optimizer is a plain value (docs/design.md section 3, after pagmo2's algorithm): any type with
//
//   static constexpr const char* kName;          // e.g. "pso"
//   static constexpr const char* kDescription;   // one line, with its source
//   using Options = ...;                         // see optimizers/options.h
//   explicit Algorithm(const Options&);
//   const Options& options() const;
//   Outcome run(Context&) const;                 // evaluates through the context only
//
// and optionally
//
//   std::string check(const Problem&) const;     // "" when it can run on that problem, else why
//                                                // not (e.g. it needs a gradient the problem
//                                                lacks)
//   nlohmann::ordered_json options_json() const; // instead of options(), for options that are
//                                                // not known in advance (python:)
//
// is wrapped by Optimizer without a base class. run() returns when the algorithm stops by itself
// (converged or failed); running out of budget or being stopped by an observer ends it from
// inside Context::evaluate.
//
// A multi-objective algorithm is the same with
//
//   Outcome run(MultiObjectiveContext&) const;   // optimizers/multi_objective_context.h
//   std::string check(const MultiObjectiveProblem&) const;   // optional
//
// instead of (or beside: `random` has both) the single-objective run(). An algorithm whose
// options are not one reflected struct (a wrapper around another optimizer, as `scalarised:`)
// may give `nlohmann::ordered_json options_json() const` for its resolved options.

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "quadtune/optimizers/context.h"
#include "quadtune/optimizers/multi_objective_context.h"
#include "quadtune/optimizers/options.h"
#include "quadtune/optimizers/summary.h"

namespace quadtune {

// How an algorithm that returned from run() ended.
struct Outcome {
  Termination termination = Termination::kConverged;
  std::string message;
};

class Optimizer {
 public:
  template <class Algorithm>
  explicit Optimizer(Algorithm algorithm, std::string name = Algorithm::kName)
      : self_(std::make_shared<const Model<Algorithm>>(std::move(algorithm))),
        name_(std::move(name)) {}

  const std::string& name() const { return name_; }
  nlohmann::ordered_json options() const { return self_->options(); }
  // Which problems it solves: single-objective ones (Problem), multi-objective ones
  // (MultiObjectiveProblem), or both.
  bool single_objective() const { return self_->single_objective(); }
  bool multi_objective() const { return self_->multi_objective(); }
  // Throws std::logic_error for the kind of problem the algorithm does not solve (minimize()
  // refuses it first, with std::invalid_argument).
  Outcome run(Context& context) const { return self_->run(context); }
  Outcome run(MultiObjectiveContext& context) const { return self_->run(context); }
  std::string check(const Problem& problem) const { return self_->check(problem); }
  std::string check(const MultiObjectiveProblem& problem) const { return self_->check(problem); }

 private:
  struct Concept {
    virtual ~Concept() = default;
    virtual nlohmann::ordered_json options() const = 0;
    virtual bool single_objective() const = 0;
    virtual bool multi_objective() const = 0;
    virtual Outcome run(Context& context) const = 0;
    virtual Outcome run(MultiObjectiveContext& context) const = 0;
    virtual std::string check(const Problem& problem) const = 0;
    virtual std::string check(const MultiObjectiveProblem& problem) const = 0;
  };
  template <class Algorithm>
  struct Model final : Concept {
    explicit Model(Algorithm a) : algorithm(std::move(a)) {}
    static constexpr bool kSingle = requires(const Algorithm& a, Context& c) { a.run(c); };
    static constexpr bool kMulti = requires(const Algorithm& a, MultiObjectiveContext& c) {
      a.run(c);
    };
    static_assert(kSingle || kMulti,
                  "an optimizer needs run(Context&) or run(MultiObjectiveContext&)");

    nlohmann::ordered_json options() const override {
      if constexpr (requires { algorithm.options_json(); })
        return algorithm.options_json();
      else
        return options_to_json(algorithm.options());
    }
    bool single_objective() const override { return kSingle; }
    bool multi_objective() const override { return kMulti; }
    Outcome run(Context& context) const override {
      if constexpr (kSingle) return algorithm.run(context);
      throw std::logic_error(std::string(kNameOf()) + " solves multi-objective problems only");
    }
    Outcome run(MultiObjectiveContext& context) const override {
      if constexpr (kMulti) return algorithm.run(context);
      throw std::logic_error(std::string(kNameOf()) + " solves single-objective problems only");
    }
    std::string check(const Problem& problem) const override {
      if constexpr (requires { algorithm.check(problem); }) return algorithm.check(problem);
      return "";
    }
    std::string check(const MultiObjectiveProblem& problem) const override {
      if constexpr (requires { algorithm.check(problem); }) return algorithm.check(problem);
      return "";
    }
    static const char* kNameOf() { return Algorithm::kName; }
    Algorithm algorithm;
  };

  std::shared_ptr<const Concept> self_;
  std::string name_;
};

}  // namespace quadtune
