#pragma once

// The valid name nearest a misspelt one, for "did you mean ...?" in error messages: the fewest
// insertions, deletions, substitutions and swaps of two neighbouring characters (optimal string
// alignment), if that is at most a third of the name's length (and at least 1). A name that the
// given one begins, or that begins with it, is near too ("--opt" for "--optimizer").

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace quadtune {

inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  // d[i][j]: the distance between a's first i characters and b's first j.
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

// The nearest of `names` to `given`, or "" when none is near.
template <class Range>
std::string closest_name(std::string_view given, const Range& names) {
  // Names of hundreds of characters are no one's typo, and would cost a large table.
  if (given.empty() || given.size() > 100) return "";
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(1, given.size() / 3) + 1;
  for (const auto& item : names) {
    const std::string_view name(item);
    if (name.size() > 100 || name == given) continue;
    const bool prefix = name.size() > given.size() ? name.substr(0, given.size()) == given
                                                   : given.substr(0, name.size()) == name;
    const std::size_t distance = edit_distance(given, name);
    // A prefix of 3 characters or more counts as one edit.
    const std::size_t score = prefix && std::min(name.size(), given.size()) >= 3
                                  ? std::min<std::size_t>(distance, 1)
                                  : distance;
    if (score < best_distance) {
      best_distance = score;
      best = std::string(name);
    }
  }
  return best;
}

// " (did you mean X?)", or "" when no name is near.
template <class Range>
std::string did_you_mean(std::string_view given, const Range& names) {
  const std::string name = closest_name(given, names);
  return name.empty() ? "" : " (did you mean " + name + "?)";
}

}  // namespace quadtune
