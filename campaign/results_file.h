#pragma once

// DIR/results.jsonl from the campaign's side (docs/guarantees.md): which cells a file holds, and
// appending whole records. A record is either complete in the file or absent from it:
// - a kill can only leave a partial last line, which the next run drops (scan_results finds it);
// - a failed append (a full disk, EFBIG under a file size limit, EIO) is cut back before the
//   error is reported, so the file still ends at its last complete record.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace quadtune {

// The identity of a result record's cell: optimizer, options, problem and seed. Throws
// nlohmann::json::exception for an object without them.
std::string record_cell_key(const nlohmann::json& record);

struct ResultsScan {
  // Each record's cell key and line number (from 1), in file order, duplicates included.
  std::vector<std::pair<std::string, std::size_t>> records;
  // The length of the text up to the end of the last record: what to keep of the file.
  std::size_t kept_bytes = 0;
  // The last line was cut by a kill (not a record): the bytes after kept_bytes.
  bool partial_last_line = false;
  // The last line is a whole record without its newline.
  bool missing_newline = false;
  // The first line before the last that is not a record, which no kill can leave (0: none).
  std::size_t bad_line = 0;
};

// Reads results.jsonl's text. Never throws.
ResultsScan scan_results(std::string_view text);

// Appends lines to a results file, each written whole, flushed and fsynced before the call
// returns. One thread at a time.
class ResultAppender {
 public:
  // Throws std::invalid_argument when the file cannot be opened for appending.
  explicit ResultAppender(const std::filesystem::path& path);
  ~ResultAppender();
  ResultAppender(const ResultAppender&) = delete;
  ResultAppender& operator=(const ResultAppender&) = delete;

  // Appends `line` and a newline. On a write error the file is cut back to its length before the
  // call and std::runtime_error names the file and the error.
  void append(const std::string& line);
  // What other processes appended since this one last wrote (only a writer that ignores the
  // campaign lock, such as an older quadtune, can), so that its cells are not written twice.
  std::string appended_by_others();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::size_t size_ = 0;  // the file's length after this writer's last append
};

}  // namespace quadtune
