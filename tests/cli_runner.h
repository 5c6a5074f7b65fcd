#pragma once

// Running the built `quadtune` from a test: its exit status, stdout and stderr; and a campaign
// that every test process of one name shares (run once under a lock, then only resumed).

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace quadtune::testing {

struct CliRun {
  int status = -1;
  std::string out, err;
};

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// A folder of this test process's own below the build tree's test folder.
inline std::filesystem::path own_folder(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(QUADTUNE_TEST_WORK_DIR) / (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline CliRun run_quadtune_cli(const std::string& args) {
  const std::filesystem::path dir = own_folder("cli-run");
  const std::string command = std::string(QUADTUNE_CLI) + " " + args + " >" +
                              (dir / "out").string() + " 2>" + (dir / "err").string();
  const int raw = std::system(command.c_str());
  CliRun r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_text(dir / "out"), read_text(dir / "err")};
  std::filesystem::remove_all(dir);
  return r;
}

// The campaign of `config` in QUADTUNE_TEST_WORK_DIR/name, run by the first test process that
// asks (the others wait on a lock and find it complete). Returns its folder; `error` is set when
// the campaign failed.
inline std::filesystem::path shared_campaign(const std::string& name, const std::string& config,
                                             std::string& error) {
  const std::filesystem::path root = std::filesystem::path(QUADTUNE_TEST_WORK_DIR);
  const std::filesystem::path dir = root / name;
  const int lock = ::open((root / (name + ".lock")).c_str(), O_CREAT | O_RDWR, 0644);
  ::flock(lock, LOCK_EX);
  write_text(root / (name + "-config.json"), config);
  // A campaign left by an older build of the tool is run again: its records may lack what this
  // build writes.
  std::error_code ignored;
  if (std::filesystem::last_write_time(dir / "campaign.json", ignored) <
      std::filesystem::last_write_time(QUADTUNE_CLI, ignored))
    std::filesystem::remove_all(dir);
  const std::string args = "campaign " + (root / (name + "-config.json")).string() + " --out " +
                           dir.string() + " --jobs 2 --quiet";
  CliRun r = run_quadtune_cli(args);
  if (r.status == 2) {  // a campaign of an older config: start again
    std::filesystem::remove_all(dir);
    r = run_quadtune_cli(args);
  }
  ::flock(lock, LOCK_UN);
  ::close(lock);
  if (r.status != 0) error = r.err;
  return dir;
}

}  // namespace quadtune::testing
