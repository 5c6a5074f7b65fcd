#include "quadtune/reports/significance.h"

#include <algorithm>
#include <cmath>

#include "quadtune/reports/format.h"
#include "quadtune/reports/statistics.h"

namespace quadtune::reports {

std::vector<Comparison> rank_sum_comparisons(const std::vector<PairedSamples>& tests) {
  std::vector<Comparison> out;
  std::vector<double> p_values;
  for (const PairedSamples& t : tests) {
    const RankSumResult test = rank_sum_test(t.a, t.b);
    Comparison c;
    c.optimizer = t.name;
    c.against = t.against;
    c.u = test.u;
    c.p_value = test.p_value;
    c.verdict = test.direction < 0   ? Verdict::won
                : test.direction > 0 ? Verdict::lost
                                     : Verdict::tie;
    out.push_back(c);
    p_values.push_back(test.p_value);
  }
  const std::vector<double> adjusted = holm_adjust(p_values);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].p_holm = adjusted[i];
    if (!significant(out[i].p_holm)) out[i].verdict = Verdict::tie;
  }
  return out;
}

SignificanceFloor rank_sum_floor(const std::vector<PairedSamples>& tests) {
  SignificanceFloor f;
  f.comparisons = tests.size();
  for (const PairedSamples& t : tests) {
    f.smallest_p = std::min(f.smallest_p, smallest_rank_sum_p(t.a.size(), t.b.size()));
    f.seeds = std::max({f.seeds, t.a.size(), t.b.size()});
    f.fewest = f.fewest == 0 ? std::min(t.a.size(), t.b.size())
                             : std::min({f.fewest, t.a.size(), t.b.size()});
  }
  f.smallest_holm = std::min(1.0, static_cast<double>(f.comparisons) * f.smallest_p);
  for (std::size_t n = 1; n <= kExactRankSumLimit; ++n)
    if (static_cast<double>(f.comparisons) * smallest_rank_sum_p(n, n) <= kSignificance) {
      f.seeds_needed = n;
      break;
    }
  return f;
}

std::string SignificanceFloor::sentence(const std::string& what) const {
  if (can_separate()) return "";
  const std::string k = std::to_string(comparisons);
  const std::string samples = (fewest == seeds ? "" : std::to_string(fewest) + " against ") +
                              std::to_string(seeds) + (seeds == 1 ? " seed" : " seeds");
  return "Too few seeds to separate " + what + ": with " + samples +
         " the smallest rank-sum p is " + format_number(smallest_p, 3) +
         (comparisons > 1
              ? ", " + format_number(smallest_holm, 3) + " after Holm over " + k + " comparisons"
              : "") +
         ", above " + format_number(kSignificance) + "; " + std::to_string(seeds_needed) +
         " seeds could reach it.";
}

double friedman_smallest_p(std::size_t blocks, std::size_t treatments) {
  if (blocks < 2 || treatments < 2) return 1.0;
  const auto k = static_cast<double>(treatments);
  return chi_square_survival(static_cast<double>(blocks) * (k - 1.0), k - 1.0);
}

bool significant(double p) {
  return p < kSignificance;
}

std::string p_in_words(double p) {
  const std::string value = format_p(p);  // "< 1e-4" carries its own relation
  return "p " + (value.front() == '<' ? value : "= " + value) +
         (significant(p) ? ", significant at " : ", not significant at ") +
         format_number(kSignificance);
}

std::string verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::won:
      return "lower";
    case Verdict::lost:
      return "higher";
    case Verdict::tie:
      return "not significant";
  }
  return "not significant";
}

PairwiseMatrix all_pairs(const std::vector<std::pair<std::string, std::vector<double>>>& samples) {
  PairwiseMatrix m;
  std::vector<PairedSamples> tests;
  std::vector<std::pair<std::size_t, std::size_t>> where;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    m.names.push_back(samples[i].first);
    for (std::size_t j = i + 1; j < samples.size(); ++j) {
      tests.push_back({samples[i].first, samples[j].first, samples[i].second, samples[j].second});
      where.emplace_back(i, j);
    }
  }
  m.floor = rank_sum_floor(tests);
  m.cells.assign(samples.size(), std::vector<std::optional<Comparison>>(samples.size()));
  const std::vector<Comparison> results = rank_sum_comparisons(tests);
  for (std::size_t t = 0; t < results.size(); ++t) {
    const auto [i, j] = where[t];
    m.cells[i][j] = results[t];
    // The same test read from the other side.
    Comparison mirrored = results[t];
    std::swap(mirrored.optimizer, mirrored.against);
    mirrored.u = static_cast<double>(tests[t].a.size() * tests[t].b.size()) - results[t].u;
    mirrored.verdict = results[t].verdict == Verdict::won    ? Verdict::lost
                       : results[t].verdict == Verdict::lost ? Verdict::won
                                                             : Verdict::tie;
    m.cells[j][i] = mirrored;
  }
  return m;
}

}  // namespace quadtune::reports
