#pragma once

// The whole content of a file, for the readers of configs, manifests, results and benchmark
// JSON (campaign/, cli/ and reports/ alike), and its writer.

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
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

// Writes `text` as the whole of `path` (created or truncated). Throws std::runtime_error naming
// the file and the system's reason (a full disk, EFBIG beyond a file size limit, EIO), in which
// case the file may hold part of `text`: write to a temporary name and rename it into place.
inline void write_file_text(const std::filesystem::path& path, const std::string& text) {
  const auto fail = [&](int error) {
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(error));
  };
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(errno);
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      fail(error);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) fail(errno);
}

}  // namespace quadtune
