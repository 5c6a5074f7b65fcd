#pragma once

// JSON that a user gives (a campaign config, a campaign's campaign.json and results.jsonl, a
// Google Benchmark file), parsed with errors in quadtune's own words: where (line and column) and
// what, never the library's "[json.exception.parse_error.101]". A key given twice in one object
// is an error too, where the library would keep the last value silently.

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace quadtune {
namespace json_text_detail {

// The line and column (from 1) of the character at `offset` (0-based; the end of the text if
// beyond it).
inline std::pair<std::size_t, std::size_t> position_of(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const auto lines =
      static_cast<std::size_t>(std::count(text.begin(), text.begin() + offset, '\n'));
  const std::size_t line_start =
      offset == 0 ? std::string_view::npos : text.rfind('\n', offset - 1);
  const std::size_t column =
      line_start == std::string_view::npos ? offset + 1 : offset - line_start;
  return {lines + 1, column};
}

// The library's own words for a token ("'}'", "string literal", ...) as ours.
inline std::string token_words(const std::string& token) {
  if (token == "end of input") return "the end of the text";
  if (token == "string literal") return "a string";
  if (token == "number literal") return "a number";
  if (token == "true literal" || token == "false literal" || token == "null literal")
    return "'" + token.substr(0, token.find(' ')) + "'";
  if (token == "'[', '{', or a literal") return "a value";
  return token;
}

inline bool word_character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
}

// Where and why a text is not JSON, in our words.
struct Failure {
  std::size_t offset = 0;  // where the token to blame begins
  std::string reason;
};

// From the library's message, "syntax error while parsing CONTEXT - unexpected TOKEN; expected
// TOKEN" or "syntax error ... - LEXER ERROR; last read: 'TEXT'[; expected TOKEN]", and `end`, the
// offset just past the last character the parser read. The library's "last read" text can hold
// earlier tokens too, so the token is found in the text itself.
inline Failure describe_failure(std::string_view text, std::size_t end, const std::string& what) {
  std::string detail = what;
  if (const std::size_t dash = detail.find(" - "); dash != std::string::npos)
    detail = detail.substr(dash + 3);
  std::string wanted;
  if (const std::size_t expected = detail.rfind("; expected ");
      expected != std::string::npos && detail.find("; last read: ") < expected) {
    wanted = detail.substr(expected + 11);
    detail.resize(expected);
  } else if (detail.rfind("unexpected ", 0) == 0 && expected != std::string::npos) {
    wanted = detail.substr(expected + 11);
    detail.resize(expected);
  }
  const std::string where = wanted.empty() || wanted == "end of input"
                                ? ""
                                : " where " + token_words(wanted) + " should be";
  // The last character read, and the word (a number or a literal) around it.
  const std::size_t last = std::min(end, text.size()) - (end == 0 ? 0 : 1);
  std::size_t word_start = last;
  if (!text.empty() && !word_character(text[word_start]) && word_start > 0 &&
      word_character(text[word_start - 1]))
    --word_start;  // the character that ended a word
  while (word_start > 0 && word_character(text[word_start - 1])) --word_start;
  std::size_t word_end = word_start;
  while (word_end < text.size() && word_character(text[word_end])) ++word_end;
  const std::string word(text.substr(word_start, word_end - word_start));
  // The quote that opens the string around the last character read.
  std::size_t quote = last;
  const auto escaped = [&](std::size_t i) {
    std::size_t slashes = 0;
    while (i > slashes && text[i - slashes - 1] == '\\') ++slashes;
    return slashes % 2 == 1;
  };
  while (quote > 0 && (text[quote - 1] != '"' || escaped(quote - 1))) --quote;
  quote = quote > 0 ? quote - 1 : 0;

  if (detail.rfind("unexpected ", 0) == 0) {
    const std::string found = detail.substr(11);
    if (found == "end of input") return {text.size(), "the text ends before the JSON does"};
    const std::string said = wanted == "end of input"
                                 ? token_words(found) + " after the end of the JSON value"
                                 : token_words(found) + where;
    if (found == "string literal") return {quote, said};
    if (found == "number literal" || found.find(" literal") != std::string::npos)
      return {word_start, said};
    return {last, said};
  }
  const std::string lexer = detail.substr(0, detail.find("; last read: "));
  if (lexer == "invalid literal" && word.empty()) {
    const auto c = static_cast<unsigned char>(text[last]);
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02x", c);
    const std::string shown =
        std::isprint(c) ? "'" + std::string(1, text[last]) + "'" : std::string("byte ") + byte;
    return {last, shown + " cannot begin a JSON value" + where};
  }
  if (lexer == "invalid literal")
    return {word_start, "'" + word + "' is not a JSON value" + (where.empty() ? "" : "," + where)};
  if (lexer.rfind("invalid number; ", 0) == 0)
    return {word_start, "'" + word + "' is not a number (" + lexer.substr(16) + ")"};
  if (lexer.rfind("invalid string: ", 0) == 0)
    return {quote, "in the string that begins here: " + lexer.substr(16)};
  return {last, lexer + where};
}

}  // namespace json_text_detail

// Text that is not JSON: where, and why in words.
class JsonSyntaxError : public std::invalid_argument {
 public:
  JsonSyntaxError(const std::string& what, std::size_t line, std::size_t column,
                  const std::string& reason)
      : std::invalid_argument(what + " is not valid JSON: " +
                              (line == 0 ? reason
                                         : "line " + std::to_string(line) + ", column " +
                                               std::to_string(column) + ": " + reason)),
        line_(line),
        column_(column),
        reason_(reason) {}
  std::size_t line() const { return line_; }      // 0 where no place is to blame (empty text)
  std::size_t column() const { return column_; }  // from 1
  const std::string& reason() const { return reason_; }

 private:
  std::size_t line_, column_;
  std::string reason_;
};

// The message of a nlohmann exception without its "[json.exception.type_error.302] " prefix, for
// errors that come after parsing (a wrong type read with get<>()).
inline std::string json_error_text(const nlohmann::json::exception& error) {
  const std::string what = error.what();
  const std::size_t end = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? what.substr(end + 2)
                                                                            : what;
}

namespace json_text_detail {

// The library's DOM builder, which also refuses a key given twice in one object and keeps where
// and why the text failed.
template <class Json>
class CheckedDomParser : public nlohmann::detail::json_sax_dom_parser<Json> {
  using Base = nlohmann::detail::json_sax_dom_parser<Json>;

 public:
  CheckedDomParser(Json& root, std::string_view text) : Base(root, false), text_(text) {}

  bool start_object(std::size_t size) {
    keys_.emplace_back();
    return Base::start_object(size);
  }
  bool end_object() {
    keys_.pop_back();
    return Base::end_object();
  }
  bool key(typename Json::string_t& name) {
    if (!keys_.back().insert(name).second && repeated_.empty()) repeated_ = name;
    return Base::key(name);
  }
  // `position` counts the characters read.
  template <class Exception>
  bool parse_error(std::size_t position, const std::string&, const Exception& error) {
    failed_ = true;
    if (error.id == 406) {  // out_of_range: a number beyond a double, 1e99999
      // The number ends at `position`; it is the word before.
      std::size_t start = std::min(position, text_.size());
      while (start > 0 && word_character(text_[start - 1])) --start;
      failure_ = {start, "the number " + std::string(text_.substr(start, position - start)) +
                             " is beyond the range of a double"};
    } else {
      failure_ = describe_failure(text_, position, error.what());
    }
    return false;
  }

  bool failed() const { return failed_; }
  const Failure& failure() const { return failure_; }
  const std::string& repeated() const { return repeated_; }

 private:
  std::vector<std::set<typename Json::string_t>> keys_;  // of each object being read
  std::string repeated_;
  std::string_view text_;
  bool failed_ = false;
  Failure failure_;
};

}  // namespace json_text_detail

// Parses `text`; throws JsonSyntaxError, "WHAT is not valid JSON: line L, column C: why".
template <class Json = nlohmann::json>
Json parse_json_text(std::string_view text, const std::string& what) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
    throw JsonSyntaxError(what, 0, 0, "it is empty");
  Json doc;
  json_text_detail::CheckedDomParser<Json> parser(doc, text);
  Json::sax_parse(text, &parser);
  if (parser.failed()) {
    const auto [line, column] = json_text_detail::position_of(text, parser.failure().offset);
    throw JsonSyntaxError(what, line, column, parser.failure().reason);
  }
  if (!parser.repeated().empty())
    throw JsonSyntaxError(what, 0, 0,
                          "the key \"" + parser.repeated() + "\" is given twice in one object");
  return doc;
}

}  // namespace quadtune
