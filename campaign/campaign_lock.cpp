#include "quadtune/campaign/campaign_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

#include "quadtune/campaign/result_record.h"

namespace quadtune {
namespace {

// The holder's "pid host" line. It writes it right after taking the lock, so an empty file means
// it is just starting: wait a moment for the line.
std::string holder_of(int fd) {
  std::string text;
  for (int attempt = 0; attempt < 20 && text.empty(); ++attempt) {
    if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    char buffer[256];
    const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
    if (n > 0) text.assign(buffer, static_cast<std::size_t>(n));
  }
  const std::size_t space = text.find(' ');
  const std::size_t end = text.find('\n');
  if (space == std::string::npos || end == std::string::npos || end < space)
    return "another process";
  return "pid " + text.substr(0, space) + " on host " + text.substr(space + 1, end - space - 1);
}

}  // namespace

CampaignLock::CampaignLock(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / ".lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::invalid_argument("cannot open " + path.string() + ": " + std::strerror(errno));
  int status;
  while ((status = ::flock(fd_, LOCK_EX | LOCK_NB)) != 0 && errno == EINTR) {
  }
  if (status != 0) {
    const int error = errno;
    const std::string holder = error == EWOULDBLOCK ? holder_of(fd_) : std::string();
    ::close(fd_);
    if (error == EWOULDBLOCK)
      throw std::invalid_argument(dir.string() + " is in use by another campaign (" + holder +
                                  "); wait for it to end, or choose another --out");
    throw std::invalid_argument("cannot lock " + path.string() + ": " + std::strerror(error));
  }
  // Best effort: the line only names the holder in another process's refusal.
  const std::string line = std::to_string(::getpid()) + " " + host_name() + "\n";
  const bool named = ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, line.data(), line.size(), 0) ==
                                                     static_cast<ssize_t>(line.size());
  (void)named;
}

CampaignLock::~CampaignLock() {
  ::close(fd_);  // releases the lock
}

}  // namespace quadtune
