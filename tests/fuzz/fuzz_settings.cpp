// `--set name=value`, one assignment a line (benchmarks/model_settings.h): whatever is accepted
// leaves settings that validate.

#include "benchmarks/model_settings.h"
#include "tests/fuzz/fuzz_target.h"

QUADTUNE_FUZZ_TARGET(settings) {
  using namespace quadtune;
  ModelSettings settings;
  std::size_t start = 0;
  while (start <= input.size()) {
    const std::size_t end = std::min(input.find('\n', start), input.size());
    try {
      apply_setting_assignment(settings, input.substr(start, end - start));
    } catch (const std::invalid_argument&) {
    }
    fuzz::require(validate(settings).empty(), "the settings stay valid");
    start = end + 1;
  }
  const nlohmann::json values = to_json(settings);
  fuzz::require(values.is_object(), "the settings print");
}
