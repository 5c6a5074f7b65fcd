#pragma once

// Optimizers by name. Options are set as `key=value` text, from `--option name.key=value` on the
// command line or from JSON, and validated before a run starts.
//
// Adding an optimizer to quadtune takes two new files and three edits (docs/development.md):
// optimizers/NAME.h and NAME.cpp; the include and an `add<...>()` line in builtin_optimizers.cpp,
// the .cpp in QUADTUNE_OPTIMIZER_SOURCES (CMakeLists.txt), and an entry in tests/optimizer_cases.h
// (for a multi-objective optimizer, one with run(MultiObjectiveContext&), in
// tests/multi_objective_cases.h).
// Out of tree, no edit:
//
//   quadtune::OptimizerRegistry registry = quadtune::builtin_optimizers();
//   registry.add<MyOptimizer>();

#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "optimizers/backends.h"
#include "optimizers/optimizer.h"
#include "optimizers/options.h"

namespace quadtune {

using OptionAssignment = std::pair<std::string, std::string>;  // key, value text

struct OptimizerInfo {
  std::string name;  // for a family, the prefix with a placeholder, e.g. "nlopt:<ALGORITHM>"
  std::string description;
  std::vector<OptionDoc> options;  // with their defaults
  // A family's members, where it can list them (e.g. pagmo:de), each with its own options.
  std::vector<OptimizerInfo> members = {};
  // The problems it solves: single-objective (Problem), multi-objective (MultiObjectiveProblem).
  bool single_objective = true;
  bool multi_objective = false;
};

// "single-objective", "multi-objective" or "single- and multi-objective".
std::string objective_kind(const OptimizerInfo& info);

class OptimizerRegistry {
 public:
  // Makes an optimizer from option assignments; throws std::invalid_argument.
  using Factory = std::function<Optimizer(std::span<const OptionAssignment>)>;
  // Makes one member of a family (e.g. "nlopt:" + "LN_BOBYQA") from the part after the prefix.
  using FamilyFactory =
      std::function<Optimizer(std::string_view member, std::span<const OptionAssignment>)>;

  // Makes a member of a family that wraps other optimizers of this registry (e.g.
  // "scalarised:" + "cmaes").
  using WrapperFactory = std::function<Optimizer(const OptimizerRegistry&, std::string_view member,
                                                 std::span<const OptionAssignment>)>;

  // Algorithm(options, args...) makes each one: `args` are what it needs beyond its options
  // (e.g. its backend, optimizers/backends.h).
  template <class Algorithm, class... Args>
  void add(Args... args) {
    OptimizerInfo info{Algorithm::kName, Algorithm::kDescription,
                       option_docs(typename Algorithm::Options{})};
    info.single_objective = requires(const Algorithm& a, Context& c) {
      a.run(c);
    };
    info.multi_objective = requires(const Algorithm& a, MultiObjectiveContext& c) {
      a.run(c);
    };
    add(std::move(info), [args...](std::span<const OptionAssignment> assignments) {
      return Optimizer(Algorithm(
          resolve_options<typename Algorithm::Options>(Algorithm::kName, assignments), args...));
    });
  }
  void add(OptimizerInfo info, Factory factory);
  void add_family(std::string prefix, OptimizerInfo info, FamilyFactory factory);
  void add_wrapper_family(std::string prefix, OptimizerInfo info, WrapperFactory factory);

  // Throws std::invalid_argument for an unknown name (listing the valid ones), an unknown option
  // or an invalid value.
  Optimizer make(std::string_view name, std::span<const OptionAssignment> options = {}) const;
  // Whether make(name) finds an optimizer: a registered name, or a member that its family's
  // factory accepts with default options (e.g. "nlopt:LN_BOBYQA").
  bool contains(std::string_view name) const;
  const std::vector<OptimizerInfo>& list() const& { return infos_; }
  // By value on a temporary, so `for (auto& i : builtin_optimizers().list())` is safe.
  std::vector<OptimizerInfo> list() && { return std::move(infos_); }

  // Default options (or `options`), then each assignment, then validate(); errors name the
  // optimizer.
  template <class Options>
  static Options resolve_options(std::string_view optimizer,
                                 std::span<const OptionAssignment> assignments,
                                 Options options = {}) {
    for (const auto& [key, value] : assignments) {
      try {
        set_option(options, key, value);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string(optimizer) + ": " + e.what());
      }
    }
    if (const std::string error = options.validate(); !error.empty())
      throw std::invalid_argument(std::string(optimizer) + ": " + error);
    return options;
  }

 private:
  struct Entry {
    std::string name;
    Factory factory;
  };
  struct Family {
    std::string prefix;
    FamilyFactory factory;  // one of the two
    WrapperFactory wrapper;
    Optimizer make(const OptimizerRegistry& registry, std::string_view member,
                   std::span<const OptionAssignment> assignments) const {
      return factory ? factory(member, assignments) : wrapper(registry, member, assignments);
    }
  };
  std::vector<OptimizerInfo> infos_;
  std::vector<Entry> entries_;
  std::vector<Family> families_;
};

// A registry holding every optimizer that ships with quadtune, its Ceres and pagmo optimizers
// running through `backends` (those whose entry is null are left out).
OptimizerRegistry builtin_optimizers(const OptimizerBackends& backends);
// The same with the backends linked into the library (linked_backends()).
OptimizerRegistry builtin_optimizers();

// Splits "name.key=value" into the optimizer name, key and value; throws std::invalid_argument.
struct QualifiedOption {
  std::string optimizer, key, value;
};
QualifiedOption parse_qualified_option(std::string_view text);

}  // namespace quadtune
