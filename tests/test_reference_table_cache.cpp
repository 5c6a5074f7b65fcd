// The process-wide reference table cache: one table per (scenario, prefilter, dt), equal to a
// freshly built one, safe to fill from several threads.
#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

#include "quadtune/plant/reference_table_cache.h"
#include "quadtune/plant/trajectory.h"

namespace quadtune {
namespace {

TEST(ReferenceTableCache, SharesOneTablePerScenarioFilterAndStep) {
  const PrefilterSettings filter;
  const auto first = shared_reference_table("helix", filter, 1e-3);
  EXPECT_EQ(first.get(), shared_reference_table("helix", filter, 1e-3).get());
  EXPECT_NE(first.get(), shared_reference_table("helix", filter, 2e-3).get());
  EXPECT_NE(first.get(), shared_reference_table("square", filter, 1e-3).get());
  PrefilterSettings slower = filter;
  slower.pole = 5.0;
  EXPECT_NE(first.get(), shared_reference_table("helix", slower, 1e-3).get());
}

TEST(ReferenceTableCache, CachedTableEqualsAFreshOne) {
  const PrefilterSettings filter;
  const ReferenceTable fresh(make_scenario("figure8"), filter, 1e-3);
  const auto cached = shared_reference_table("figure8", filter, 1e-3);
  ASSERT_EQ(fresh.steps(), cached->steps());
  for (long n = 0; n < fresh.steps(); n += 997)
    for (int stage = 0; stage < 4; ++stage)
      for (int c = 0; c < kReferenceChannels; ++c) {
        EXPECT_EQ(fresh.at(n, stage).value[c], cached->at(n, stage).value[c]);
        EXPECT_EQ(fresh.at(n, stage).rate[c], cached->at(n, stage).rate[c]);
      }
}

TEST(ReferenceTableCache, ThreadsAskingAtOnceGetTheSameTable) {
  const PrefilterSettings filter;
  std::vector<const ReferenceTable*> seen(4, nullptr);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < seen.size(); ++i)
    threads.emplace_back([&, i] { seen[i] = shared_reference_table("step", filter, 5e-4).get(); });
  for (std::thread& t : threads) t.join();
  for (const ReferenceTable* table : seen) EXPECT_EQ(table, seen.front());
}

TEST(ReferenceTableCache, UnknownScenarioThrowsAndCachesNothing) {
  EXPECT_THROW(shared_reference_table("loop", PrefilterSettings{}, 1e-3), std::invalid_argument);
  EXPECT_THROW(shared_reference_table("loop", PrefilterSettings{}, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace quadtune
