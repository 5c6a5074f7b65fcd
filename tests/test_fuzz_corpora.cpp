// The fuzz targets' corpora without the fuzzer (tests/fuzz/): every seed input and every finding
// kept as a regression input, through the same bodies libFuzzer runs.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/child_process.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

namespace fs = std::filesystem;

void replay(const std::string& target) {
  const quadtune::fuzz::Body body = quadtune::fuzz::find_target(target);
  ASSERT_NE(body, nullptr) << target << " is not registered";
  const fs::path corpus = fs::path(QUADTUNE_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / target;
  std::size_t inputs = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(corpus)) {
    const std::string input = quadtune::testing::file_text(entry.path());
    try {
      body(input);
    } catch (const std::exception& e) {
      ADD_FAILURE() << entry.path() << ": " << e.what();
    }
    ++inputs;
  }
  EXPECT_GE(inputs, 3u) << corpus;
}

TEST(FuzzCorpus, CampaignConfig) {
  replay("campaign_config");
}
TEST(FuzzCorpus, ResultsJsonl) {
  replay("results_jsonl");
}
TEST(FuzzCorpus, CampaignJson) {
  replay("campaign_json");
}
TEST(FuzzCorpus, BenchmarkJson) {
  replay("benchmark_json");
}
TEST(FuzzCorpus, Gains) {
  replay("gains");
}
TEST(FuzzCorpus, Settings) {
  replay("settings");
}
TEST(FuzzCorpus, Option) {
  replay("option");
}

}  // namespace
