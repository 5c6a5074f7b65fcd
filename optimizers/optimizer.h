#pragma once

// An optimizer is a plain value (DESIGN.md section 3, after pagmo2's algorithm): any type with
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

#include <memory>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "optimizers/context.h"
#include "optimizers/options.h"
#include "optimizers/summary.h"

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
  Outcome run(Context& context) const { return self_->run(context); }
  std::string check(const Problem& problem) const { return self_->check(problem); }

 private:
  struct Concept {
    virtual ~Concept() = default;
    virtual nlohmann::ordered_json options() const = 0;
    virtual Outcome run(Context& context) const = 0;
    virtual std::string check(const Problem& problem) const = 0;
  };
  template <class Algorithm>
  struct Model final : Concept {
    explicit Model(Algorithm a) : algorithm(std::move(a)) {}
    nlohmann::ordered_json options() const override {
      if constexpr (requires { algorithm.options_json(); })
        return algorithm.options_json();
      else
        return options_to_json(algorithm.options());
    }
    Outcome run(Context& context) const override { return algorithm.run(context); }
    std::string check(const Problem& problem) const override {
      if constexpr (requires { algorithm.check(problem); }) return algorithm.check(problem);
      return "";
    }
    Algorithm algorithm;
  };

  std::shared_ptr<const Concept> self_;
  std::string name_;
};

}  // namespace quadtune
