#pragma once

// One writer per campaign folder: an exclusive flock(2) on DIR/.lock, held for as long as the
// object lives. The kernel releases it when the process ends, however it ends, so a killed run
// leaves nothing stale behind (the file stays; only the lock counts). The holder writes its pid
// and host into the file, so that a refused second campaign can name it.

#include <filesystem>
#include <string>

namespace quadtune {

class CampaignLock {
 public:
  // Takes the lock on `dir`/.lock, or throws std::invalid_argument naming the holder's pid and
  // host when another process holds it.
  explicit CampaignLock(const std::filesystem::path& dir);
  ~CampaignLock();
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace quadtune
