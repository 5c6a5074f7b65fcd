#pragma once

// A small XML well-formedness check for the report's SVG figures (no XML library is among the
// project's dependencies): balanced, properly nested tags, quoted attributes, terminated comments,
// CDATA and processing instructions, entities ended by ';', and exactly one root element.

#include <cctype>
#include <string>
#include <vector>

namespace quadtune::testing {

struct XmlCheck {
  bool well_formed = false;
  std::string root;   // the root element's name
  std::string error;  // why not, with the offset
};

inline XmlCheck check_xml(const std::string& text) {
  XmlCheck result;
  std::vector<std::string> open;
  std::size_t roots = 0, i = 0;
  const auto fail = [&](const std::string& why) {
    result.error = why + " at offset " + std::to_string(i);
    return result;
  };
  const auto skip_past = [&](const std::string& end) {
    const std::size_t at = text.find(end, i);
    if (at == std::string::npos) return false;
    i = at + end.size();
    return true;
  };
  const auto name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' ||
           c == '.';
  };
  while (i < text.size()) {
    if (text[i] != '<') {
      if (text[i] == '&') {
        const std::size_t end = text.find(';', i);
        if (end == std::string::npos || end - i > 12) return fail("an unterminated entity");
      } else if (open.empty() && !std::isspace(static_cast<unsigned char>(text[i]))) {
        return fail("text outside the root element");
      }
      ++i;
      continue;
    }
    if (text.compare(i, 4, "<!--") == 0) {
      if (!skip_past("-->")) return fail("an unterminated comment");
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      if (!skip_past("]]>")) return fail("an unterminated CDATA section");
    } else if (text.compare(i, 2, "<?") == 0) {
      if (!skip_past("?>")) return fail("an unterminated processing instruction");
    } else if (text.compare(i, 2, "<!") == 0) {  // DOCTYPE, possibly with an internal subset
      const std::size_t bracket = text.find('[', i), close = text.find('>', i);
      if (bracket != std::string::npos && bracket < close) {
        i = bracket;
        if (!skip_past("]")) return fail("an unterminated DOCTYPE subset");
      }
      if (!skip_past(">")) return fail("an unterminated declaration");
    } else if (text.compare(i, 2, "</") == 0) {
      i += 2;
      const std::size_t start = i;
      while (i < text.size() && name_char(text[i])) ++i;
      const std::string name = text.substr(start, i - start);
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i >= text.size() || text[i] != '>') return fail("a malformed end tag");
      ++i;
      if (open.empty() || open.back() != name) return fail("</" + name + "> closes nothing open");
      open.pop_back();
    } else {
      ++i;
      const std::size_t start = i;
      while (i < text.size() && name_char(text[i])) ++i;
      const std::string name = text.substr(start, i - start);
      if (name.empty()) return fail("a tag without a name");
      if (open.empty() && ++roots > 1) return fail("a second root element");
      if (open.empty() && roots == 1) result.root = name;
      bool self_closing = false;
      for (;;) {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        if (i >= text.size()) return fail("an unterminated tag <" + name + ">");
        if (text.compare(i, 2, "/>") == 0) {
          self_closing = true;
          i += 2;
          break;
        }
        if (text[i] == '>') {
          ++i;
          break;
        }
        const std::size_t attribute = i;
        while (i < text.size() && name_char(text[i])) ++i;
        if (i == attribute) return fail("a malformed attribute in <" + name + ">");
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        if (i >= text.size() || text[i] != '=') return fail("an attribute without a value");
        ++i;
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        if (i >= text.size() || (text[i] != '"' && text[i] != '\''))
          return fail("an unquoted value");
        const char quote = text[i++];
        const std::size_t end = text.find(quote, i);
        if (end == std::string::npos) return fail("an unterminated attribute value");
        if (text.substr(i, end - i).find('<') != std::string::npos) return fail("'<' in a value");
        i = end + 1;
      }
      if (!self_closing) open.push_back(name);
    }
  }
  if (!open.empty()) return fail("<" + open.back() + "> is never closed");
  if (roots != 1) return fail("no root element");
  result.well_formed = true;
  return result;
}

}  // namespace quadtune::testing
