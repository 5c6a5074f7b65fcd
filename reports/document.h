#pragma once

// The report as data, before it is written as HTML (html_writer.h) or Markdown
// (markdown_writer.h): sections whose headings open with a finding computed from the results,
// with their tables and figures.

#include <string>
#include <utility>
#include <vector>

namespace quadtune::reports {

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct Figure {
  std::string file;  // relative to the report directory, e.g. "figures/step-ecdf-evaluations.svg"
  std::string caption;
};

struct Section {
  int level = 2;                   // 2 for a problem or a summary, 3 inside a problem
  std::string finding;             // one sentence computed from the data; the heading opens with it
  std::string topic;               // what the section shows, e.g. "step: fixed target"
  std::vector<std::string> notes;  // plain paragraphs: definitions, what was measured
  std::vector<Table> tables;
  std::vector<Figure> figures;

  // The finding, then the topic in parentheses (the finding's full stop dropped before it).
  std::string heading() const {
    if (topic.empty()) return finding;
    const bool stop = !finding.empty() && finding.back() == '.';
    return finding.substr(0, finding.size() - (stop ? 1 : 0)) + " (" + topic + ")";
  }
};

struct Document {
  std::string title;
  std::vector<Section> sections;
  std::vector<std::pair<std::string, std::string>> provenance;  // (what, value)
  std::string config_json;                                      // campaign.json's config
};

}  // namespace quadtune::reports
