#include "quadtune/reports/markdown_writer.h"

#include <sstream>

namespace quadtune::reports {
namespace {

// A table cell: pipes escaped, no line breaks.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

void write_row(std::ostringstream& out, const std::vector<std::string>& cells) {
  out << "|";
  for (const std::string& c : cells) out << " " << cell(c) << " |";
  out << "\n";
}

void write_table(std::ostringstream& out, const Table& table) {
  if (!table.caption.empty()) out << "*" << table.caption << "*\n\n";
  write_row(out, table.header);
  out << "|";
  for (std::size_t i = 0; i < table.header.size(); ++i) out << (i == 0 ? " --- |" : " ---: |");
  out << "\n";
  for (const auto& row : table.rows) write_row(out, row);
  out << "\n";
}

}  // namespace

std::string render_markdown(const Document& document) {
  const std::vector<std::string> anchors = section_anchors(document);
  std::ostringstream out;
  out << "# " << document.title << "\n\n";
  for (const std::string& line : document.first.lead) out << line << "\n\n";
  if (!document.first.answers.rows.empty()) write_table(out, document.first.answers);
  for (const std::string& h : document.first.headlines) out << "- " << h << "\n";
  if (!document.first.headlines.empty()) out << "\n";
  out << "## Contents\n\n";
  for (std::size_t i = 0; i < document.sections.size(); ++i) {
    const Section& s = document.sections[i];
    out << (s.level <= 2 ? "- " : "  - ") << "[" << short_topic(s) << "](#" << anchors[i] << ")\n";
  }
  out << "\n";
  for (std::size_t i = 0; i < document.sections.size(); ++i) {
    const Section& section = document.sections[i];
    out << "<a id=\"" << anchors[i] << "\"></a>\n\n"
        << std::string(static_cast<std::size_t>(section.level), '#') << " " << section.heading()
        << "\n\n";
    for (const std::string& note : section.notes) out << note << "\n\n";
    for (const Table& table : section.tables) write_table(out, table);
    for (const Figure& figure : section.figures)
      out << "![" << figure.caption << "](" << figure.file << ")\n\n";
  }
  out << "## Provenance\n\n";
  write_table(out, Table{"", {"what", "value"}, [&] {
                           std::vector<std::vector<std::string>> rows;
                           for (const auto& [what, value] : document.provenance)
                             rows.push_back({what, value});
                           return rows;
                         }()});
  out << "Campaign config:\n\n```json\n" << document.config_json << "\n```\n";
  return out.str();
}

}  // namespace quadtune::reports
