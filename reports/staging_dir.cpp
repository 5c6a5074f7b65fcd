#include "quadtune/reports/staging_dir.h"

#include <unistd.h>

#include <stdexcept>
#include <string>
#include <system_error>

namespace quadtune::reports {

namespace fs = std::filesystem;

StagingDir::StagingDir(fs::path path) : path_(std::move(path)) {
  std::error_code error;
  fs::remove_all(path_, error);
  fs::create_directories(path_, error);
  if (error)
    throw std::invalid_argument("cannot create " + path_.string() + ": " + error.message());
}

StagingDir::~StagingDir() {
  std::error_code ignored;
  if (!committed_) fs::remove_all(path_, ignored);
}

void StagingDir::commit(const fs::path& target) {
  const fs::path old = target.string() + ".old-" + std::to_string(::getpid());
  const bool replacing = fs::exists(target);
  if (replacing) fs::rename(target, old);
  fs::rename(path_, target);
  committed_ = true;
  std::error_code ignored;
  if (replacing) fs::remove_all(old, ignored);
}

fs::path staging_path(const fs::path& target) {
  std::string name = target.filename().string();
  name.insert(0, 1, '.');
  name += ".partial-" + std::to_string(::getpid());
  return target.parent_path() / name;
}

fs::path normal_target(const fs::path& path) {
  fs::path target = fs::absolute(path).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();
  return target;
}

}  // namespace quadtune::reports
