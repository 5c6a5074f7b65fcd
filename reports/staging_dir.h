#pragma once

// A hidden folder beside a result folder (a report, an export) in which the result is built and
// then renamed into place whole, so that a failure never leaves half of one: the folder is
// removed unless it is committed.

#include <filesystem>

namespace quadtune::reports {

class StagingDir {
 public:
  // Creates `path` (removing what a crashed run left there); throws std::invalid_argument if it
  // cannot.
  explicit StagingDir(std::filesystem::path path);
  StagingDir(const StagingDir&) = delete;
  StagingDir& operator=(const StagingDir&) = delete;
  ~StagingDir();
  const std::filesystem::path& path() const { return path_; }

  // Puts the finished folder in place of `target` (a folder there is replaced).
  void commit(const std::filesystem::path& target);

 private:
  std::filesystem::path path_;
  bool committed_ = false;
};

// The staging folder for `target`: ".NAME.partial-PID" beside it.
std::filesystem::path staging_path(const std::filesystem::path& target);

// `path` made absolute and normal, without a trailing separator ("out/report/" -> ".../report").
std::filesystem::path normal_target(const std::filesystem::path& path);

}  // namespace quadtune::reports
