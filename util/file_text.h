#pragma once

// The whole content of a file, for the readers of configs, manifests, results and benchmark
// JSON (benchmarks/ and reports/ alike).

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace quadtune {

// The file's bytes, or nullopt when it cannot be read: missing, a directory, or not readable.
inline std::optional<std::string> read_file_text(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace quadtune
