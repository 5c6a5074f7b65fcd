#pragma once

// `python:MODULE:FUNCTION`: an optimizer written in Python (docs/python.md). Each run starts a
// Python process of its own (optimizers/python_process.h), which imports MODULE and calls
//
//   FUNCTION(problem, seed, **options)
//
// with a budget-bound problem (python/quadtune/_cell.py: dimension, lower, upper, name, budget,
// p(x), p.evaluate(X), evaluations, remaining). Its evaluations come back here and go through the
// run's Context, so the budget is counted, and the history and best point are recorded, exactly
// as for a C++ optimizer, and a campaign's shared lanes evaluate them with every other cell's.
// Each point is checked here as quadtune.Problem checks its own (finite, inside the box:
// points_error of optimizers/point_checks.h), a refused one raising ValueError there and counting
// nothing. Past the budget the problem raises quadtune.BudgetExhausted (the points that fit are
// still evaluated), which ends the run as budget_exhausted; FUNCTION returning ends it as
// converged. A Python exception, or the process dying, throws ExternalOptimizerFailed: no record,
// and a campaign stops with that line. A stopped campaign abandons the cell within 0.1 s even while
// its process computes (ExternalWorkHost::stop_requested, optimizers/external_work.h), and the
// process is killed with the run; a killed tool takes it along (the process asks Linux for
// SIGKILL when the thread that started it ends, PR_SET_PDEATHSIG). The options are the run's
// `key=value` assignments, each value a JSON number or boolean where it parses as one and a string
// otherwise; any key that is a Python identifier is accepted here (FUNCTION's signature says which
// it takes).
//
// The protocol on the process's socket, native byte order (the process is on this machine): every
// message is a kind and a u64 count n (9 bytes), then its body.
//   tool -> Python  'R' n, the run as n bytes of JSON (kProtocol, tool_pid, optimizer, module,
//                   function, options, seed, budget, problem, lower, upper, start); then one
//                   reply per request: 0 n, n values; 1 n, the n values of the points that
//                   fitted in the budget; or 2 n, n bytes of a ValueError's message
//   Python -> tool  'E' n, n * dimension doubles: p.evaluate(X) of n points, row by row
//                   'C' 1, dimension doubles: p(x) (the two differ only in error messages)
//                   'D' 0: FUNCTION returned
//                   'X' n, n bytes of text: FUNCTION raised (the traceback went to stderr)

#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "quadtune/optimizers/optimizer.h"
#include "quadtune/optimizers/registry.h"

namespace quadtune {

class PythonOptimizer {
 public:
  static constexpr const char* kPrefix = "python:";
  static constexpr const char* kName = "python:<MODULE>:<FUNCTION>";
  static constexpr const char* kDescription =
      "a Python function FUNCTION(problem, seed, **options) of MODULE, one Python process per "
      "run (docs/python.md); options are free keys";
  static constexpr int kProtocol = 1;

  // `member` is MODULE:FUNCTION. Throws std::invalid_argument for a malformed name or an option
  // key that is not a Python identifier.
  PythonOptimizer(std::string_view member, std::span<const OptionAssignment> options);

  const std::string& name() const { return name_; }
  nlohmann::ordered_json options_json() const { return options_; }
  Outcome run(Context& context) const;

 private:
  std::string name_, module_, function_;
  nlohmann::ordered_json options_;
};

}  // namespace quadtune
