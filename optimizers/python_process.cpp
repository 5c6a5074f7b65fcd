#include "quadtune/optimizers/python_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <vector>

#include "quadtune/optimizers/context.h"

extern char** environ;

#ifndef QUADTUNE_PYTHON_EXECUTABLE
#define QUADTUNE_PYTHON_EXECUTABLE "python3"
#endif
#ifndef QUADTUNE_PYTHON_PACKAGE_DIR
#define QUADTUNE_PYTHON_PACKAGE_DIR "../lib/python3/dist-packages"
#endif

namespace quadtune {
namespace {

constexpr int kChildSocket = 3;  // the process's end of the socket pair (python/quadtune/_cell.py)

[[noreturn]] void cannot_start(const std::string& why) {
  throw ExternalOptimizerFailed("python: cannot start " + PythonProcess::interpreter() + ": " +
                                why);
}

std::filesystem::path program_directory() {
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : program.parent_path();
}

std::string environment_value(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

// This process's environment with the cell's variables (see the header).
std::vector<std::string> child_environment() {
  std::vector<std::string> out;
  bool hash_seed = false, omp = false, openblas = false, mkl = false;
  const std::string package = PythonProcess::package_directory();
  for (char** entry = environ; *entry; ++entry) {
    const std::string_view text(*entry);
    const std::string_view name = text.substr(0, text.find('='));
    if (name == "PYTHONPATH" && !package.empty()) continue;  // put back below, after the package
    hash_seed = hash_seed || name == "PYTHONHASHSEED";
    omp = omp || name == "OMP_NUM_THREADS";
    openblas = openblas || name == "OPENBLAS_NUM_THREADS";
    mkl = mkl || name == "MKL_NUM_THREADS";
    out.emplace_back(text);
  }
  if (!package.empty()) {
    const std::string path = environment_value("PYTHONPATH");
    out.push_back("PYTHONPATH=" + package + (path.empty() ? "" : ":" + path));
  }
  if (!hash_seed) out.emplace_back("PYTHONHASHSEED=0");
  if (!omp) out.emplace_back("OMP_NUM_THREADS=1");
  if (!openblas) out.emplace_back("OPENBLAS_NUM_THREADS=1");
  if (!mkl) out.emplace_back("MKL_NUM_THREADS=1");
  out.emplace_back("PYTHONUNBUFFERED=1");  // its prints, onto stderr, appear as they are made
  return out;
}

std::vector<char*> pointers(std::vector<std::string>& texts) {
  std::vector<char*> out;
  for (std::string& t : texts) out.push_back(t.data());
  out.push_back(nullptr);
  return out;
}

// posix_spawn's file actions and attributes, released at the end of the scope.
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attributes;
  SpawnSetup() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attributes);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

}  // namespace

std::string PythonProcess::interpreter() {
  const std::string chosen = environment_value("QUADTUNE_PYTHON");
  return chosen.empty() ? QUADTUNE_PYTHON_EXECUTABLE : chosen;
}

std::string PythonProcess::package_directory() {
  const std::string chosen = environment_value("QUADTUNE_PYTHONPATH");
  if (!chosen.empty()) return chosen;
  const std::filesystem::path directory = program_directory();
  for (const std::filesystem::path& place :
       {directory / "python", (directory / QUADTUNE_PYTHON_PACKAGE_DIR).lexically_normal()}) {
    std::error_code error;
    if (std::filesystem::exists(place / "quadtune" / "_cell.py", error)) return place.string();
  }
  return "";
}

PythonProcess::PythonProcess() {
  int ends[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
    cannot_start(std::string("no socket pair: ") + std::strerror(errno));
  socket_ = ends[0];
  // The child's end moves to 3 from a descriptor above it, so that no dup2 closes another.
  const int child_end = ::fcntl(ends[1], F_DUPFD_CLOEXEC, 10);
  ::close(ends[1]);
  if (child_end < 0) cannot_start(std::string("no descriptor: ") + std::strerror(errno));

  SpawnSetup setup;
  posix_spawn_file_actions_addopen(&setup.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&setup.actions, STDERR_FILENO, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&setup.actions, child_end, kChildSocket);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ}) sigaddset(&defaults, s);
  posix_spawnattr_setflags(&setup.attributes,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&setup.attributes, 0);
  posix_spawnattr_setsigmask(&setup.attributes, &none);
  posix_spawnattr_setsigdefault(&setup.attributes, &defaults);

  const std::string python = interpreter();
  std::vector<std::string> arguments = {python, "-m", "quadtune._cell"};
  std::vector<std::string> environment = child_environment();
  const std::vector<char*> argv = pointers(arguments), envp = pointers(environment);
  const int status = ::posix_spawnp(&pid_, python.c_str(), &setup.actions, &setup.attributes,
                                    argv.data(), envp.data());
  ::close(child_end);
  if (status != 0) {
    pid_ = -1;
    ::close(socket_);
    socket_ = -1;
    cannot_start(std::strerror(status));
  }
}

PythonProcess::~PythonProcess() {
  if (pid_ > 0) {
    ::kill(-pid_, SIGKILL);  // its process group: whatever it started too
    wait();
  }
  if (socket_ >= 0) ::close(socket_);
}

bool PythonProcess::send(const void* head, std::size_t head_bytes, const void* body,
                         std::size_t body_bytes) {
  iovec parts[2] = {{const_cast<void*>(head), head_bytes}, {const_cast<void*>(body), body_bytes}};
  msghdr message{};
  message.msg_iov = parts;
  message.msg_iovlen = 2;
  while (message.msg_iovlen > 0) {
    const ssize_t sent = ::sendmsg(socket_, &message, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent < 0) return false;
    // Past what went: whole parts, then into the next one.
    auto left = static_cast<std::size_t>(sent);
    while (message.msg_iovlen > 0 && left >= message.msg_iov->iov_len) {
      left -= message.msg_iov->iov_len;
      ++message.msg_iov;
      --message.msg_iovlen;
    }
    if (message.msg_iovlen > 0) {
      message.msg_iov->iov_base = static_cast<char*>(message.msg_iov->iov_base) + left;
      message.msg_iov->iov_len -= left;
    }
  }
  return true;
}

bool PythonProcess::receive(void* data, std::size_t bytes) {
  char* next = static_cast<char*>(data);
  while (bytes > 0) {
    const ssize_t got = ::recv(socket_, next, bytes, 0);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    next += got;
    bytes -= static_cast<std::size_t>(got);
  }
  return true;
}

bool PythonProcess::ready(std::chrono::milliseconds timeout) {
  pollfd entry{socket_, POLLIN, 0};
  const int result = ::poll(&entry, 1, static_cast<int>(timeout.count()));
  return result != 0;  // an error too: receive() then says so
}

std::string PythonProcess::wait() {
  if (pid_ <= 0) return "had already ended";
  int raw = 0;
  pid_t result;
  do result = ::waitpid(pid_, &raw, 0);
  while (result < 0 && errno == EINTR);
  pid_ = -1;
  if (result < 0) return std::string("could not be waited for: ") + std::strerror(errno);
  if (WIFEXITED(raw)) return "exited with status " + std::to_string(WEXITSTATUS(raw));
  if (WIFSIGNALED(raw)) {
    const char* name = ::sigabbrev_np(WTERMSIG(raw));
    return std::string("was killed by ") +
           (name ? std::string("SIG") + name : "signal " + std::to_string(WTERMSIG(raw)));
  }
  return "ended";
}

}  // namespace quadtune
