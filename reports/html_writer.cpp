#include "reports/html_writer.h"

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

constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; max-width: 1180px; margin: 2em auto;
       padding: 0 1em; color: #1b1b1b; line-height: 1.45; }
h1 { border-bottom: 2px solid #444; padding-bottom: .2em; }
h2 { border-bottom: 1px solid #bbb; margin-top: 2.2em; }
h3 { margin-top: 1.6em; }
table { border-collapse: collapse; margin: .3em 0 1.4em; font-size: .92em; }
p.caption { font-style: italic; margin-bottom: .2em; }
th, td { border: 1px solid #c8c8c8; padding: .25em .6em; text-align: right; }
th { background: #f0f0f0; }
td:first-child, th:first-child { text-align: left; }
figure { margin: 1em 0 2em; }
figure img { max-width: 100%; border: 1px solid #e2e2e2; }
figcaption { font-size: .9em; color: #444; }
pre { background: #f6f6f6; padding: .8em; overflow-x: auto; font-size: .85em; }
#report-check { font-size: .8em; color: #666; }
)";

// Records in #report-check whether every image decoded and any script error (see the header).
constexpr const char* kCheckScript = R"(
(function () {
  var errors = [];
  window.onerror = function (message) { errors.push(String(message)); record(); };
  function record() {
    var check = document.getElementById('report-check');
    var broken = [];
    var images = document.getElementsByTagName('img');
    for (var i = 0; i < images.length; ++i)
      if (!(images[i].complete && images[i].naturalWidth > 0)) broken.push(images[i].getAttribute('src'));
    var problems = errors.concat(broken.map(function (s) { return 'broken image ' + s; }));
    check.setAttribute('data-status', problems.length ? 'error: ' + problems.join('; ') : 'ok');
    check.setAttribute('data-images', String(images.length));
    check.textContent = problems.length ? 'Page check: ' + problems.join('; ')
                                        : 'Page check: all ' + images.length + ' figures loaded.';
  }
  window.addEventListener('load', record);
})();
)";

void write_table(std::ostringstream& out, const Table& table) {
  // The caption as a paragraph above the table: a <caption> would wrap to a narrow table's width.
  if (!table.caption.empty()) out << "<p class=\"caption\">" << escape(table.caption) << "</p>\n";
  out << "<table>\n";
  out << "<thead><tr>";
  for (const std::string& h : table.header) out << "<th>" << escape(h) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (const auto& row : table.rows) {
    out << "<tr>";
    for (const std::string& cell : row) out << "<td>" << escape(cell) << "</td>";
    out << "</tr>\n";
  }
  out << "</tbody>\n</table>\n";
}

}  // namespace

std::string render_html(const Document& document) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
      << escape(document.title) << "</title>\n<style>" << kStyle << "</style>\n<script>"
      << kCheckScript << "</script>\n</head>\n<body>\n<h1>" << escape(document.title) << "</h1>\n";
  out << "<p id=\"report-check\" data-status=\"pending\">Page check: pending.</p>\n";
  for (const Section& section : document.sections) {
    const int level = section.level;
    out << "<h" << level << ">" << escape(section.heading()) << "</h" << level << ">\n";
    for (const std::string& note : section.notes) out << "<p>" << escape(note) << "</p>\n";
    for (const Table& table : section.tables) write_table(out, table);
    for (const Figure& figure : section.figures)
      out << "<figure><img src=\"" << escape(figure.file) << "\" alt=\"" << escape(figure.caption)
          << "\"><figcaption>" << escape(figure.caption) << "</figcaption></figure>\n";
  }
  out << "<h2>Provenance</h2>\n<table>\n<tbody>\n";
  for (const auto& [what, value] : document.provenance)
    out << "<tr><th>" << escape(what) << "</th><td>" << escape(value) << "</td></tr>\n";
  out << "</tbody>\n</table>\n<p>Campaign config:</p>\n<pre>" << escape(document.config_json)
      << "</pre>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace quadtune::reports
