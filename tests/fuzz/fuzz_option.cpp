// `--option name.key=value`, one a line (optimizers/registry.h, optimizers/options.h): an
// accepted option makes an optimizer whose resolved options set back to the same optimizer.

#include <vector>

#include "quadtune/optimizers/registry.h"
#include "tests/fuzz/fuzz_target.h"

QUADTUNE_FUZZ_TARGET(option) {
  using namespace quadtune;
  static const OptimizerRegistry registry = builtin_optimizers();
  std::size_t start = 0;
  while (start <= input.size()) {
    const std::size_t end = std::min(input.find('\n', start), input.size());
    const std::string_view line = input.substr(start, end - start);
    start = end + 1;
    QualifiedOption o;
    try {
      o = parse_qualified_option(line);
    } catch (const std::invalid_argument&) {
      continue;
    }
    const std::vector<OptionAssignment> assignment = {{o.key, o.value}};
    nlohmann::ordered_json resolved;
    try {
      resolved = registry.make(o.optimizer, assignment).options();
    } catch (const std::invalid_argument&) {
      continue;
    }
    std::vector<OptionAssignment> all;
    for (const auto& [key, value] : resolved.items())
      all.emplace_back(key, value.is_string() ? value.get<std::string>() : value.dump());
    fuzz::require(registry.make(o.optimizer, all).options() == resolved,
                  "resolved options set back to themselves");
  }
}
