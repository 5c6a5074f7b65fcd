#pragma once

// Runs the built `quadtune` as a child process, for the tests that inject faults into it: a file
// size limit (RLIMIT_FSIZE, with SIGXFSZ ignored, so that a write beyond it fails with EFBIG as
// on a full disk), or a signal sent while it runs.

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace quadtune::testing {

struct ChildResult {
  int status = -1;  // the exit status, or 128 + the signal that killed it
  std::string out, err;
  double seconds = 0.0;
};

inline std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Starts `quadtune ARGS...`, its stdout and stderr going to `out` and `err`; a write beyond
// `file_size_limit` bytes fails with EFBIG.
inline pid_t start_quadtune(const std::vector<std::string>& args, const std::filesystem::path& out,
                            const std::filesystem::path& err,
                            rlim_t file_size_limit = RLIM_INFINITY) {
  std::vector<std::string> all = {QUADTUNE_CLI};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out_path = out.string(), err_path = err.string();
  const pid_t child = ::fork();
  if (child == 0) {  // only async-signal-safe calls until exec
    const rlimit limit{file_size_limit, file_size_limit};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    ::signal(SIGXFSZ, SIG_IGN);  // kept across exec
    const int o = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, STDOUT_FILENO);
    ::dup2(e, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return child;
}

inline int wait_for_exit(pid_t child) {
  int raw = 0;
  while (::waitpid(child, &raw, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : WIFSIGNALED(raw) ? 128 + WTERMSIG(raw) : -1;
}

// A started child, killed (SIGKILL) and reaped at the end of its scope unless waited for: a
// failed assertion leaves no quadtune running on after its test.
class RunningChild {
 public:
  explicit RunningChild(pid_t pid) : pid_(pid) {}
  ~RunningChild() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    wait_for_exit(pid_);
  }
  RunningChild(const RunningChild&) = delete;
  RunningChild& operator=(const RunningChild&) = delete;
  pid_t pid() const { return pid_; }
  int wait() {
    const int status = wait_for_exit(pid_);
    pid_ = -1;
    return status;
  }

 private:
  pid_t pid_;
};

// Runs `quadtune ARGS...` to its end; `scratch` holds its stdout and stderr files.
inline ChildResult run_quadtune_child(const std::vector<std::string>& args,
                                      const std::filesystem::path& scratch,
                                      rlim_t file_size_limit = RLIM_INFINITY) {
  std::filesystem::create_directories(scratch);
  const auto started = std::chrono::steady_clock::now();
  const pid_t child = start_quadtune(args, scratch / "stdout", scratch / "stderr", file_size_limit);
  ChildResult r;
  r.status = wait_for_exit(child);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  r.out = file_text(scratch / "stdout");
  r.err = file_text(scratch / "stderr");
  return r;
}

}  // namespace quadtune::testing
