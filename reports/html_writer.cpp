#include "quadtune/reports/html_writer.h"

#include <sstream>

namespace quadtune::reports {
namespace {

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Laid out for a 1400 px window: nothing overflows it (tests/report/run_browser_test.cmake checks
// with headless Chromium); a table wider than the page wraps its cells, and its frame scrolls
// rather than the page as a last resort.
constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; max-width: 1320px; margin: 1em auto;
       padding: 0 1em; color: #1b1b1b; line-height: 1.4; }
h1 { border-bottom: 2px solid #444; padding-bottom: .2em; margin: .2em 0 .4em; font-size: 1.6em; }
h2 { border-bottom: 1px solid #bbb; margin-top: 1.8em; font-size: 1.3em; }
p.lead { margin: .2em 0; color: #333; }
ul.headlines { margin: .4em 0 .8em; padding-left: 1.4em; }
ul.headlines li { margin: .15em 0; }
nav.contents ul { padding-left: 1.4em; margin: .3em 0; }
nav.contents li { margin: .2em 0; }
details { margin: .5em 0; border-left: 3px solid #ddd; padding-left: .6em; }
details > summary { cursor: pointer; font-weight: 600; margin: .3em 0; }
details[open] > summary { margin-bottom: .6em; }
div.frame { max-width: 100%; overflow-x: auto; }
table { border-collapse: collapse; margin: .3em 0 1.2em; font-size: .88em; }
p.caption { font-style: italic; margin-bottom: .2em; }
th, td { border: 1px solid #c8c8c8; padding: .2em .5em; text-align: right; overflow-wrap: break-word; }
th { background: #f0f0f0; }
td:first-child, th:first-child { text-align: left; }
table.answers td, table.answers th { text-align: left; vertical-align: top; }
table.answers td:first-child { white-space: nowrap; }
figure { margin: 1em 0 2em; }
figure img { max-width: 100%; height: auto; border: 1px solid #e2e2e2; }
figcaption { font-size: .9em; color: #444; }
pre { background: #f6f6f6; padding: .8em; white-space: pre-wrap; overflow-wrap: anywhere; font-size: .85em; }
)";

void write_table(std::ostringstream& out, const Table& table, const std::string& css_class = "") {
  // The caption as a paragraph above the table: a <caption> would wrap to a narrow table's width.
  if (!table.caption.empty()) out << "<p class=\"caption\">" << escape(table.caption) << "</p>\n";
  out << "<div class=\"frame\"><table" << (css_class.empty() ? "" : " class=\"" + css_class + "\"")
      << ">\n<thead><tr>";
  for (const std::string& h : table.header) out << "<th>" << escape(h) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (const auto& row : table.rows) {
    out << "<tr>";
    for (const std::string& cell : row) out << "<td>" << escape(cell) << "</td>";
    out << "</tr>\n";
  }
  out << "</tbody>\n</table></div>\n";
}

void write_body(std::ostringstream& out, const Section& section) {
  for (const std::string& note : section.notes) out << "<p>" << escape(note) << "</p>\n";
  for (const Table& table : section.tables) write_table(out, table);
  for (const Figure& figure : section.figures)
    out << "<figure><img src=\"" << escape(figure.file) << "\" alt=\"" << escape(figure.caption)
        << "\" loading=\"lazy\"><figcaption>" << escape(figure.caption)
        << "</figcaption></figure>\n";
}

// The contents: a line per level-2 section, its level-3 sections after it on the same line.
void write_contents(std::ostringstream& out, const Document& document,
                    const std::vector<std::string>& anchors) {
  out << "<nav class=\"contents\" id=\"contents\"><h2>Contents</h2>\n<ul>\n";
  bool open = false;
  bool first_child = true;
  for (std::size_t i = 0; i < document.sections.size(); ++i) {
    const Section& s = document.sections[i];
    const std::string link = "<a href=\"#" + anchors[i] + "\">" + escape(short_topic(s)) + "</a>";
    if (s.level <= 2) {
      if (open) out << "</li>\n";
      out << "<li>" << link;
      open = true;
      first_child = true;
    } else {
      out << (first_child ? ": " : " &middot; ") << link;
      first_child = false;
    }
  }
  if (open) out << "</li>\n";
  out << "<li><a href=\"#provenance\">provenance</a></li>\n</ul></nav>\n";
}

}  // namespace

std::string render_html(const Document& document) {
  const std::vector<std::string> anchors = section_anchors(document);
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>"
      << escape(document.title) << "</title>\n<style>" << kStyle
      << "</style>\n</head>\n<body>\n<h1>" << escape(document.title) << "</h1>\n";
  for (const std::string& line : document.first.lead)
    out << "<p class=\"lead\">" << escape(line) << "</p>\n";
  if (!document.first.answers.rows.empty()) {
    out << "<div id=\"answers\">\n";
    write_table(out, document.first.answers, "answers");
    out << "</div>\n";
  }
  if (!document.first.headlines.empty()) {
    out << "<ul class=\"headlines\">\n";
    for (const std::string& h : document.first.headlines) out << "<li>" << escape(h) << "</li>\n";
    out << "</ul>\n";
  }
  write_contents(out, document, anchors);
  for (std::size_t i = 0; i < document.sections.size(); ++i) {
    const Section& section = document.sections[i];
    if (section.level <= 2) {
      out << "<h2 id=\"" << anchors[i] << "\">" << escape(section.heading()) << "</h2>\n";
      write_body(out, section);
    } else {
      out << "<details id=\"" << anchors[i] << "\"><summary>" << escape(section.heading())
          << "</summary>\n";
      write_body(out, section);
      out << "</details>\n";
    }
  }
  out << "<details id=\"provenance\"><summary>Provenance and the campaign's config</summary>\n"
      << "<div class=\"frame\"><table>\n<tbody>\n";
  for (const auto& [what, value] : document.provenance)
    out << "<tr><th>" << escape(what) << "</th><td>" << escape(value) << "</td></tr>\n";
  out << "</tbody>\n</table></div>\n<p>Campaign config:</p>\n<pre>" << escape(document.config_json)
      << "</pre>\n</details>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace quadtune::reports
