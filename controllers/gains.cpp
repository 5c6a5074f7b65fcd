#include "quadtune/controllers/gains.h"

#include <charconv>
#include <cmath>

namespace quadtune {

std::vector<double> paper_gains(GainLayout layout) {
  if (layout == GainLayout::kShared12) return {kPaperGains.begin(), kPaperGains.end()};
  const LoopGains<double> loops =
      expand_gains(GainLayout::kShared12, std::span<const double>(kPaperGains));
  std::vector<double> k;
  for (const PidGains<double>& g : loops) k.insert(k.end(), {g.kp, g.ki, g.kd});
  return k;
}

std::vector<std::string> gain_names(GainLayout layout) {
  static const char* const shared_loops[4] = {"xy", "z", "phitheta", "psi"};
  std::vector<std::string> names;
  const int triples = gain_count(layout) / 3;
  for (int t = 0; t < triples; ++t) {
    const std::string loop = layout == GainLayout::kShared12 ? shared_loops[t] : loop_name(t);
    for (const char* kind : {"Kp_", "Ki_", "Kd_"}) names.push_back(kind + loop);
  }
  return names;
}

std::vector<double> gain_upper_bounds(GainLayout layout, const GainBox& box) {
  std::vector<double> upper;
  for (int t = 0; t < gain_count(layout) / 3; ++t)
    upper.insert(upper.end(), {box.kp_max, box.ki_max, box.kd_max});
  return upper;
}

std::vector<double> parse_gain_list(std::string_view text) {
  std::vector<double> k;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string_view item =
        text.substr(start, comma == std::string_view::npos ? text.npos : comma - start);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    double value = 0.0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || error != std::errc() || end != item.data() + item.size())
      throw std::invalid_argument("gain " + std::to_string(k.size() + 1) + " is not a number: '" +
                                  std::string(item) + "'");
    if (!std::isfinite(value))
      throw std::invalid_argument("gain " + std::to_string(k.size() + 1) +
                                  " must be finite, got '" + std::string(item) + "'");
    k.push_back(value);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return k;
}

std::vector<double> parse_gains(std::string_view text, GainLayout layout) {
  if (text == "paper") return paper_gains(layout);
  const std::size_t expected = static_cast<std::size_t>(gain_count(layout));
  std::vector<double> k = parse_gain_list(text);
  if (k.size() != expected)
    throw std::invalid_argument("expected " + std::to_string(expected) +
                                " comma-separated gains or 'paper', got " +
                                std::to_string(k.size()));
  return k;
}

}  // namespace quadtune
