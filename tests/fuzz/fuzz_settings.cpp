// `--set name=value`, one assignment a line (problems/model_settings.h): whatever is accepted
// leaves every value in its range. Checks across settings (control_delay needs a control_rate,
// motor_tau at least dt, ...) run once all are set, so that their order does not matter: the
// whole set then validates to a message or to nothing, without throwing.

#include "quadtune/problems/model_settings.h"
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
    fuzz::require(validate_values(settings).empty(), "every accepted value is in its range");
    start = end + 1;
  }
  (void)validate(settings);
  const nlohmann::json values = to_json(settings);
  fuzz::require(values.is_object(), "the settings print");
}
