#include "quadtune/campaign/results_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace quadtune {
namespace {

std::size_t file_size(int fd) {
  struct stat st {};
  return ::fstat(fd, &st) == 0 ? static_cast<std::size_t>(st.st_size) : 0;
}

}  // namespace

std::string record_cell_key(const nlohmann::json& record) {
  return record.at("optimizer").get<std::string>() + "|" + record.at("options").dump() + "|" +
         record.at("problem").get<std::string>() + "|" +
         std::to_string(record.at("seed").get<std::uint64_t>());
}

ResultsScan scan_results(std::string_view text) {
  ResultsScan scan;
  std::size_t start = 0, line_number = 0;
  while (start < text.size()) {
    ++line_number;
    const std::size_t end = text.find('\n', start);
    const bool complete = end != std::string_view::npos;
    const std::string_view line =
        text.substr(start, complete ? end - start : std::string_view::npos);
    try {
      const nlohmann::json record = nlohmann::json::parse(line);
      if (!record.is_object() || !record.at("seed").is_number_unsigned())
        throw std::invalid_argument("not a result record");
      scan.records.emplace_back(record_cell_key(record), line_number);
    } catch (const std::exception&) {
      if (complete && end + 1 < text.size())
        scan.bad_line = line_number;
      else
        scan.partial_last_line = true;
      return scan;
    }
    scan.kept_bytes = complete ? end + 1 : text.size();
    scan.missing_newline = !complete;
    if (!complete) break;
    start = end + 1;
  }
  return scan;
}

ResultAppender::ResultAppender(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::invalid_argument("cannot write " + path.string() + ": " + std::strerror(errno));
  size_ = file_size(fd_);
}

ResultAppender::~ResultAppender() {
  ::close(fd_);
}

void ResultAppender::append(const std::string& line) {
  const std::string text = line + "\n";
  const std::size_t before = file_size(fd_);
  const auto fail = [&](const char* what) {
    const int error = errno;
    // Cut the partial line back off; should even that fail, the next run drops it as a kill's.
    while (::ftruncate(fd_, static_cast<off_t>(before)) != 0 && errno == EINTR) {
    }
    size_ = file_size(fd_);
    throw std::runtime_error(std::string("cannot ") + what + " " + path_.string() + ": " +
                             std::strerror(error) +
                             "; it ends at its last complete record, so run the same command "
                             "again to resume once the cause is fixed");
  };
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      fail("append a record to");
    }
    written += static_cast<std::size_t>(n);
  }
  int synced;
  while ((synced = ::fsync(fd_)) != 0 && errno == EINTR) {
  }
  if (synced != 0) fail("sync");
  size_ = before + text.size();
}

std::string ResultAppender::appended_by_others() {
  const std::size_t now = file_size(fd_);
  std::string text;
  if (now > size_) {
    text.resize(now - size_);
    const ssize_t n = ::pread(fd_, text.data(), text.size(), static_cast<off_t>(size_));
    text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  }
  size_ = now;
  return text;
}

}  // namespace quadtune
