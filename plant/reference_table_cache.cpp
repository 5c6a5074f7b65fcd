#include "quadtune/plant/reference_table_cache.h"

#include <map>
#include <mutex>
#include <string>
#include <tuple>

#include "quadtune/plant/trajectory.h"

namespace quadtune {

std::shared_ptr<const ReferenceTable> shared_reference_table(std::string_view scenario,
                                                             const PrefilterSettings& filter,
                                                             double dt) {
  using Key = std::tuple<std::string, double, double, double>;
  static std::mutex mutex;
  static std::map<Key, std::shared_ptr<const ReferenceTable>> tables;

  const Key key{std::string(scenario), filter.pole, filter.dc_gain, dt};
  // Built under the lock: two cells asking for the same new table wait for one build.
  const std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<const ReferenceTable>& table = tables[key];
  if (!table) table = std::make_shared<const ReferenceTable>(make_scenario(scenario), filter, dt);
  return table;
}

}  // namespace quadtune
