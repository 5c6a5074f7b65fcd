#pragma once

// A fuzz target's body, written once for two builds:
// - the libFuzzer build (scripts/fuzz.sh: clang, QUADTUNE_FUZZ=ON) makes it the program's
//   LLVMFuzzerTestOneInput;
// - the test suite registers it by name, and tests/test_fuzz_corpora.cpp runs every file of
//   tests/fuzz/corpus/<name>/ through it: the seed corpora and every finding kept as a
//   regression input.
// A body returns normally for every input. Anything else is a finding: an exception other than
// the parser's documented std::invalid_argument, a broken invariant (require), a crash, a hang
// or a sanitizer report.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace quadtune::fuzz {

using Body = void (*)(std::string_view input);
bool register_target(const char* name, Body body);
Body find_target(std::string_view name);

// A property every accepted input must have.
inline void require(bool holds, const char* what) {
  if (!holds) throw std::logic_error(std::string("fuzz invariant broken: ") + what);
}

}  // namespace quadtune::fuzz

#ifdef QUADTUNE_LIBFUZZER
#define QUADTUNE_FUZZ_TARGET(name)                                                    \
  static void name##_body(std::string_view input);                                    \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    name##_body(std::string_view(reinterpret_cast<const char*>(data), size));         \
    return 0;                                                                         \
  }                                                                                   \
  static void name##_body(std::string_view input)
#else
#define QUADTUNE_FUZZ_TARGET(name)                           \
  static void name##_body(std::string_view input);           \
  [[maybe_unused]] static const bool name##_registered =     \
      ::quadtune::fuzz::register_target(#name, name##_body); \
  static void name##_body(std::string_view input)
#endif
