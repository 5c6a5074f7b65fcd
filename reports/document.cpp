#include "quadtune/reports/document.h"

#include <cctype>
#include <set>

namespace quadtune::reports {

std::vector<std::string> section_anchors(const Document& document) {
  std::vector<std::string> out;
  std::set<std::string> used = {"contents", "provenance", "answers"};
  for (const Section& s : document.sections) {
    std::string slug;
    for (char c : s.topic.empty() ? s.finding : s.topic) {
      if (std::isalnum(static_cast<unsigned char>(c)))
        slug += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      else if (!slug.empty() && slug.back() != '-')
        slug += '-';
    }
    while (!slug.empty() && slug.back() == '-') slug.pop_back();
    if (slug.size() > 60) slug.resize(60);
    if (slug.empty()) slug = "section";
    std::string id = slug;
    for (int n = 2; !used.insert(id).second; ++n) id = slug + "-" + std::to_string(n);
    out.push_back(id);
  }
  return out;
}

std::string short_topic(const Section& section) {
  const std::string& topic = section.topic.empty() ? section.finding : section.topic;
  if (section.level < 3) return topic;
  const std::size_t colon = topic.find(": ");
  return colon == std::string::npos ? topic : topic.substr(colon + 2);
}

}  // namespace quadtune::reports
