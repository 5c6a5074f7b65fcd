// The report's tests and what they can show (reports/significance.h, reports/analysis.h): the
// significance floor that the seeds allow, Holm over a family, the pairwise matrix read
// from both sides, Friedman's least p, and the baseline rule (docs/reports.md).

#include "quadtune/reports/significance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "quadtune/reports/analysis.h"
#include "quadtune/reports/statistics.h"

namespace quadtune::reports {
namespace {

std::vector<double> consecutive(std::size_t n, double first) {
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i) v.push_back(first + static_cast<double>(i));
  return v;
}

// k tests of n against n values: the least Holm p is k 2 / C(2n, n).
std::vector<PairedSamples> family(std::size_t k, std::size_t n) {
  std::vector<PairedSamples> tests;
  for (std::size_t i = 0; i < k; ++i) {
    std::string name = std::to_string(i);
    name.insert(0, 1, 'o');  // built so (GCC 12 warns falsely on "o" + to_string(i))
    tests.push_back({name, "base", consecutive(n, 0.0), consecutive(n, 100.0)});
  }
  return tests;
}

TEST(SignificanceFloor, ThreeSeedsCannotSeparateAndTenCan) {
  // 13 comparisons of 3 seeds: 2 / C(6, 3) = 0.1, times 13 is above 1: nothing can be
  // significant, and the sentence says so with the seeds that could (13 * 2 / C(2n, n) <= 0.05
  // first at n = 6: C(12, 6) = 924, 26 / 924 = 0.028).
  const SignificanceFloor few = rank_sum_floor(family(13, 3));
  EXPECT_EQ(few.comparisons, 13u);
  EXPECT_DOUBLE_EQ(few.smallest_p, 0.1);
  EXPECT_DOUBLE_EQ(few.smallest_holm, 1.0);
  EXPECT_FALSE(few.can_separate());
  EXPECT_EQ(few.seeds_needed, 6u);
  const std::string line = few.sentence("the optimizers");
  EXPECT_EQ(line.rfind("Too few seeds to separate the optimizers: with 3 seeds the smallest "
                       "rank-sum p is 0.1, 1 after Holm over 13 comparisons, above 0.05; 6 seeds "
                       "could reach it.",
                       0),
            0u)
      << line;
  // Every test at its floor: each p is 0.1, each Holm p 1, none significant.
  for (const Comparison& c : rank_sum_comparisons(family(13, 3))) {
    EXPECT_NEAR(c.p_value, 0.1, 1e-12);
    EXPECT_EQ(c.verdict, Verdict::tie);
  }
  // Ten seeds: 13 * 2 / 184756 is far below 0.05, and the same samples are all significant.
  const SignificanceFloor ten = rank_sum_floor(family(13, 10));
  EXPECT_TRUE(ten.can_separate());
  EXPECT_EQ(ten.sentence("x"), "");
  for (const Comparison& c : rank_sum_comparisons(family(13, 10))) {
    EXPECT_EQ(c.verdict, Verdict::won);
    EXPECT_NEAR(c.p_holm, 13 * 2.0 / 184756.0, 1e-15);
  }
  // One comparison of 3 seeds: the bare 0.1, no Holm clause.
  EXPECT_EQ(rank_sum_floor(family(1, 3)).sentence("a and b").find("after Holm"), std::string::npos);
  // Unequal samples: 2 / C(n1 + n2, n1).
  EXPECT_NEAR(rank_sum_floor({{"a", "b", consecutive(4, 0), consecutive(6, 9)}}).smallest_p,
              2.0 / 210.0, 1e-15);
}

TEST(SignificanceFloor, TheMatrixOfAllPairsReadsTheSameTestFromBothSides) {
  const PairwiseMatrix m = all_pairs({{"low", consecutive(10, 0.0)},
                                      {"mid", consecutive(10, 100.0)},
                                      {"also mid", consecutive(10, 100.5)}});
  ASSERT_EQ(m.names.size(), 3u);
  EXPECT_EQ(m.floor.comparisons, 3u);
  EXPECT_FALSE(m.cells[0][0]);
  ASSERT_TRUE(m.cells[0][1] && m.cells[1][0]);
  EXPECT_EQ(m.cells[0][1]->verdict, Verdict::won);
  EXPECT_EQ(m.cells[1][0]->verdict, Verdict::lost);
  EXPECT_EQ(m.cells[0][1]->p_holm, m.cells[1][0]->p_holm);
  EXPECT_DOUBLE_EQ(m.cells[0][1]->u + m.cells[1][0]->u, 100.0);
  EXPECT_EQ(m.cells[1][0]->optimizer, "mid");
  EXPECT_EQ(m.cells[1][0]->against, "low");
  // mid against also mid: interleaved values, not significant.
  EXPECT_EQ(m.cells[1][2]->verdict, Verdict::tie);
}

// With every block ranking alike, Friedman's statistic is blocks (k - 1): two problems and three
// optimizers give chi-square 4 at 2 degrees of freedom, p = e^-2 = 0.135, which no two-problem
// ranking of three optimizers can go below.
TEST(SignificanceFloor, FriedmansLeastPFromTheBlocksAlone) {
  EXPECT_NEAR(friedman_smallest_p(2, 3), std::exp(-2.0), 1e-12);
  EXPECT_NEAR(friedman_smallest_p(2, 3), friedman_test({{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}}).p_value,
              1e-12);
  EXPECT_DOUBLE_EQ(friedman_smallest_p(1, 5), 1.0);
  EXPECT_EQ(p_in_words(0.135), "p = 0.135, not significant at 0.05");
  EXPECT_EQ(p_in_words(0.01), "p = 0.01, significant at 0.05");
}

TEST(Baseline, TheRequestedOneThenFpaThenTheBestByMedian) {
  const std::vector<std::string> with_fpa = {"pso", "fpa", "ga"};
  EXPECT_EQ(choose_baseline("ga", with_fpa, "pso").first, "ga");
  EXPECT_EQ(choose_baseline("", with_fpa, "pso").first, "fpa");
  const std::vector<std::string> without = {"pso", "ga"};
  const auto [name, why] = choose_baseline("", without, "ga");
  EXPECT_EQ(name, "ga");
  EXPECT_NE(why.find("fpa did not run"), std::string::npos) << why;
  // Asked for one that did not run on this problem: the default rule, and the reason says so.
  const auto [other, reason] = choose_baseline("cmaes", with_fpa, "pso");
  EXPECT_EQ(other, "fpa");
  EXPECT_NE(reason.find("cmaes (--baseline) did not run on this problem"), std::string::npos);
}

}  // namespace
}  // namespace quadtune::reports
