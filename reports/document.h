#pragma once

// The report as data, before it is written as HTML (html_writer.h) or Markdown
// (markdown_writer.h): a first screen that answers per problem, then sections whose headings open
// with a finding computed from the results, with their tables and figures.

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

// What the page shows before its contents: per problem who is best, by how much, whether it is
// significant, at what cost and whether its gains survive the test set; then one short sentence
// per finding.
struct FirstScreen {
  std::vector<std::string> lead;  // what was run, and any warning
  Table answers;                  // a row per problem
  std::vector<std::string> headlines;
};

struct Document {
  std::string title;
  FirstScreen first;
  std::vector<Section> sections;
  std::vector<std::pair<std::string, std::string>> provenance;  // (what, value)
  std::string config_json;                                      // campaign.json's config
};

// Each section's anchor: its topic as letters, digits and '-', made unique by a number.
std::vector<std::string> section_anchors(const Document& document);
// The part of a level-3 topic after its problem ("accuracy" of "step: accuracy"), for the
// contents.
std::string short_topic(const Section& section);

}  // namespace quadtune::reports
