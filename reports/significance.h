#pragma once

// The report's hypothesis tests and what they can show (docs/reports.md): two-sided rank-sum
// tests of optimizers against a baseline or of every pair, Holm-corrected over the family; the
// significance floor that the seeds allow (docs/reports.md: with n seeds per optimizer and k
// corrected comparisons the smallest exact p is k 2 / C(2n, n), so too few seeds can separate
// nothing); and p-values in words.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace quadtune::reports {

// The significance level of every test, after Holm's correction.
inline constexpr double kSignificance = 0.05;

enum class Verdict { won, lost, tie };  // won: the tested sample is lower (better)

struct Comparison {
  std::string optimizer;  // the tested sample
  std::string against;    // the sample it is tested against
  double u = 0.0;
  double p_value = 1.0;
  double p_holm = 1.0;
  Verdict verdict = Verdict::tie;
};

// One rank-sum test to run: sample a (named) against sample b (named).
struct PairedSamples {
  std::string name, against;
  std::vector<double> a, b;
};
// The two-sided rank-sum test of each a against its b, Holm-corrected over all of them; won (a
// lower) or lost at kSignificance after the correction, otherwise tie. In the order given.
std::vector<Comparison> rank_sum_comparisons(const std::vector<PairedSamples>& tests);

// What a family of rank-sum tests can show at all, from the sample sizes alone.
struct SignificanceFloor {
  std::size_t comparisons = 0;
  std::size_t seeds = 0;         // the largest sample of the family, for the sentence
  std::size_t fewest = 0;        // and the smallest
  double smallest_p = 1.0;       // the least p any one test can give
  double smallest_holm = 1.0;    // comparisons x smallest_p, at most 1: the least corrected p
  std::size_t seeds_needed = 0;  // seeds per sample at which the family could reach kSignificance

  bool can_separate() const { return comparisons == 0 || smallest_holm <= kSignificance; }
  // One line when the family cannot separate anything, else "".
  std::string sentence(const std::string& what) const;
};
SignificanceFloor rank_sum_floor(const std::vector<PairedSamples>& tests);

// Friedman's test over `blocks` blocks of `treatments`: the least p, where every block ranks the
// treatments alike (statistic blocks (treatments - 1)), against chi-square.
double friedman_smallest_p(std::size_t blocks, std::size_t treatments);

// "p = 0.012, significant at 0.05" or "p = 0.31, not significant at 0.05".
std::string p_in_words(double p);
// "significant" / "not significant" for a corrected p.
bool significant(double p);

// The verdict as the tables read it: "lower", "higher" or "not significant".
std::string verdict_name(Verdict verdict);

// Holm over every pair of the named samples (lower is better): the compact matrix of the report's
// --all-pairs. cells[i][j] is the test of samples[i] against samples[j] (empty on the diagonal).
struct PairwiseMatrix {
  std::vector<std::string> names;
  std::vector<std::vector<std::optional<Comparison>>> cells;
  SignificanceFloor floor;
};
PairwiseMatrix all_pairs(const std::vector<std::pair<std::string, std::vector<double>>>& samples);

}  // namespace quadtune::reports
