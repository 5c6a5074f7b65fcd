#pragma once

// Extension API: an out-of-tree optimizer includes this as <quadtune/optimizers/options.h>
// (docs/optimizers.md).
//
// Reflection for an algorithm's Options struct, so that every option is settable by name from the
// command line and JSON (`name.key=value`) and listed with its default, with no per-algorithm
// parsing code. An Options struct lists its fields once:
//
//   struct Options {
//     int population = 30;   // particles
//     template <class Visitor> void visit(Visitor& v) {
//       v("population", population, "number of particles");
//     }
//     std::string validate() const;   // "" when valid, else a one-line reason
//   };
//
// Field types, exactly these:
// - bool: true/1/on or false/0/off;
// - std::string: any text, which the struct's validate() checks (names of members, lists);
// - any integer type: values at most 10^6 in magnitude;
// - any floating-point type: finite values;
// - a choice, an enum with a name table (ChoiceOption below): one of its names, shown and written
//   to JSON by name.

#include <charconv>
#include <cmath>
#include <concepts>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace quadtune {

struct OptionDoc {
  std::string key;
  std::string default_value;  // as JSON text
  std::string description;
};

// The largest magnitude an integer option may have (a population, a batch, an iteration count).
inline constexpr long long kMaxIntegerOption = 1'000'000;

// One name of a choice option's value. A name that is not `listed` is accepted but never shown
// (an older spelling, e.g. `restarts=true`, kept so that old command lines and configs work).
template <class E>
struct OptionName {
  E value;
  const char* name;
  bool listed = true;
};

// A choice option: an enum whose names a function option_names(E), beside the enum (found by
// argument-dependent lookup), returns, each listed value once, the first listed name of a value
// being the one shown:
//
//   enum class Start { kCentre, kRandom };
//   inline constexpr OptionName<Start> kStartNames[] = {{Start::kCentre, "centre"},
//                                                      {Start::kRandom, "random"}};
//   constexpr std::span<const OptionName<Start>> option_names(Start) { return kStartNames; }
template <class E>
concept ChoiceOption = std::is_enum_v<E> && requires(E e) {
  { option_names(e) } -> std::convertible_to<std::span<const OptionName<E>>>;
};

// The name a choice's value is shown and written by.
template <ChoiceOption E>
const char* option_name(E value) {
  for (const OptionName<E>& n : option_names(E{}))
    if (n.listed && n.value == value) return n.name;
  return "?";  // not reached for a value of the table
}

// "a or b", "a, b or c": the listed names.
template <ChoiceOption E>
std::string option_name_list() {
  std::vector<std::string> names;
  for (const OptionName<E>& n : option_names(E{}))
    if (n.listed) names.push_back(n.name);
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
}

namespace detail {

// A field as JSON: a choice by its name.
template <class Field>
nlohmann::json option_json(const Field& field) {
  if constexpr (ChoiceOption<Field>)
    return option_name(field);
  else
    return field;
}

template <class Field>
void parse_option_value(std::string_view key, std::string_view text, Field& field) {
  auto fail = [&](const char* expected) {
    throw std::invalid_argument("option " + std::string(key) + " expects " + expected + ", got '" +
                                std::string(text) + "'");
  };
  if constexpr (ChoiceOption<Field>) {
    for (const OptionName<Field>& n : option_names(Field{}))
      if (text == n.name) {
        field = n.value;
        return;
      }
    throw std::invalid_argument(std::string(key) + " must be " + option_name_list<Field>() +
                                ", got '" + std::string(text) + "'");
  } else if constexpr (std::is_same_v<Field, bool>) {
    if (text == "true" || text == "1" || text == "on")
      field = true;
    else if (text == "false" || text == "0" || text == "off")
      field = false;
    else
      fail("true or false");
  } else if constexpr (std::is_same_v<Field, std::string>) {
    field = std::string(text);
  } else if constexpr (std::is_integral_v<Field>) {
    Field value{};
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size())
      fail(std::is_signed_v<Field> ? "an integer" : "a non-negative integer");
    // Integer options size populations, batches and iteration counts: checked here, before any
    // algorithm allocates by them.
    if (value > static_cast<Field>(kMaxIntegerOption) ||
        (std::is_signed_v<Field> && value < -static_cast<Field>(kMaxIntegerOption)))
      fail("an integer of at most 1000000");
    field = value;
  } else {
    static_assert(std::is_floating_point_v<Field>, "unsupported option type");
    Field value{};
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) fail("a number");
    if (!std::isfinite(value)) fail("a finite number");
    field = value;
  }
}

struct OptionSetter {
  std::string_view key;
  std::string_view text;
  bool found = false;
  template <class Field>
  void operator()(const char* name, Field& field, const char*) {
    if (key != name) return;
    parse_option_value(key, text, field);
    found = true;
  }
};

struct OptionJsonWriter {
  nlohmann::ordered_json& out;
  template <class Field>
  void operator()(const char* name, Field& field, const char*) {
    out[name] = option_json(field);
  }
};

struct OptionDocWriter {
  std::vector<OptionDoc>& docs;
  template <class Field>
  void operator()(const char* name, Field& field, const char* description) {
    docs.push_back({name, option_json(field).dump(), description});
  }
};

}  // namespace detail

// Sets option `key` of `options` from text; throws std::invalid_argument naming the valid keys
// when the key is unknown, or the expected type when the value does not parse.
template <class Options>
void set_option(Options& options, std::string_view key, std::string_view text) {
  detail::OptionSetter setter{key, text};
  options.visit(setter);
  if (setter.found) return;
  std::vector<OptionDoc> docs;
  detail::OptionDocWriter writer{docs};
  options.visit(writer);
  const std::string valid = join_names(docs, [](const OptionDoc& d) { return d.key; });
  throw std::invalid_argument("unknown option '" + std::string(key) +
                              "' (valid: " + (valid.empty() ? "none" : valid) + ")");
}

// Every option by name, in declaration order.
template <class Options>
nlohmann::ordered_json options_to_json(const Options& options) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  Options copy = options;  // visit() takes fields by reference
  detail::OptionJsonWriter writer{out};
  copy.visit(writer);
  return out;
}

template <class Options>
std::vector<OptionDoc> option_docs(const Options& options) {
  std::vector<OptionDoc> docs;
  Options copy = options;
  detail::OptionDocWriter writer{docs};
  copy.visit(writer);
  return docs;
}

}  // namespace quadtune
#include "quadtune/util/join.h"
