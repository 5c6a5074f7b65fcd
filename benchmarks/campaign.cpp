#include "benchmarks/campaign.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "benchmarks/result_record.h"
#include "benchmarks/tuning_run.h"
#include "benchmarks/version.h"

namespace quadtune {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to `path` through a temporary file and a rename, so a reader never sees half.
void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw std::invalid_argument("cannot write " + temporary.string());
  }
  fs::rename(temporary, path);
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

// Checks or creates DIR/campaign.json.
void prepare_manifest(const fs::path& dir, const nlohmann::ordered_json& config) {
  const fs::path manifest = dir / "campaign.json";
  if (fs::exists(manifest)) {
    nlohmann::json existing;
    try {
      existing = nlohmann::json::parse(read_text(manifest));
    } catch (const nlohmann::json::parse_error&) {
      throw std::invalid_argument(manifest.string() + " is not valid JSON");
    }
    if (!existing.contains("config") || existing["config"] != nlohmann::json(config))
      throw std::invalid_argument(dir.string() +
                                  " holds a different campaign; resume it with its own config "
                                  "(see its campaign.json) or choose another --out");
    return;
  }
  const nlohmann::ordered_json doc = {{"config", config},
                                      {"provenance",
                                       {{"version", git_revision()},
                                        {"compiler", compiler_description()},
                                        {"host", host_name()},
                                        {"started", utc_now()}}}};
  write_atomically(manifest, doc.dump(2) + "\n");
}

// Reads the finished cells of DIR/results.jsonl. A last line without its newline, or one that is
// not a complete record, was cut by a kill: it is removed from the file, with a warning.
std::set<std::string> finished_cells(const fs::path& results, std::ostream& log) {
  std::set<std::string> done;
  if (!fs::exists(results)) return done;
  const std::string text = read_text(results);
  std::size_t start = 0, line_number = 0, kept = 0;
  while (start < text.size()) {
    ++line_number;
    const std::size_t end = text.find('\n', start);
    const bool complete = end != std::string::npos;
    const std::string line = text.substr(start, complete ? end - start : std::string::npos);
    try {
      done.insert(cell_key(nlohmann::json::parse(line)));
      kept = complete ? end + 1 : text.size();
    } catch (const std::exception&) {
      if (complete && end + 1 < text.size())
        throw std::invalid_argument(results.string() + ": line " + std::to_string(line_number) +
                                    " is not a result record; remove it to resume");
      log << "quadtune campaign: discarding a partial last line (" << line.size() << " bytes) of "
          << results.string() << ", left by an interrupted run\n";
      fs::resize_file(results, kept);
      break;
    }
    if (!complete) {
      // A whole record without its newline: keep it and finish the line.
      std::ofstream(results, std::ios::binary | std::ios::app) << '\n';
      break;
    }
    start = end + 1;
  }
  return done;
}

// Appends whole lines, each flushed and fsynced before the call returns.
class ResultWriter {
 public:
  explicit ResultWriter(const fs::path& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw std::invalid_argument("cannot write " + path.string() + ": " + std::strerror(errno));
  }
  ResultWriter(const ResultWriter&) = delete;
  ResultWriter& operator=(const ResultWriter&) = delete;
  ~ResultWriter() { ::close(fd_); }

  void append(const std::string& line) {
    const std::string text = line + "\n";
    std::lock_guard<std::mutex> lock(mutex_);
    std::size_t written = 0;
    while (written < text.size()) {
      const ssize_t n = ::write(fd_, text.data() + written, text.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0)
        throw std::runtime_error("cannot write " + path_.string() + ": " + std::strerror(errno));
      written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd_) != 0) throw std::runtime_error("cannot sync " + path_.string());
  }

 private:
  fs::path path_;
  int fd_ = -1;
  std::mutex mutex_;
};

// Progress on stderr: cells done of the total, evaluations per second and an ETA; a bar on a
// terminal, a line every few seconds otherwise.
class CampaignProgress {
 public:
  CampaignProgress(std::size_t total, std::size_t done, bool enabled, std::ostream& log)
      : total_(total),
        done_(done),
        start_done_(done),
        log_(log),
        enabled_(enabled),
        terminal_(::isatty(STDERR_FILENO) == 1),
        started_(std::chrono::steady_clock::now()) {}

  void cell_finished(std::size_t evaluations) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    evaluations_ += evaluations;
    draw(false);
  }
  void finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    draw(true);
  }

 private:
  void draw(bool final) {
    if (!enabled_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    if (!final && elapsed - last_drawn_ < (terminal_ ? 0.2 : 5.0)) return;
    last_drawn_ = elapsed;
    const std::size_t ran = done_ - start_done_;
    const double rate = elapsed > 0 ? static_cast<double>(evaluations_) / elapsed : 0.0;
    const double eta =
        ran > 0 ? elapsed / static_cast<double>(ran) * static_cast<double>(total_ - done_) : 0.0;
    char line[160];
    if (terminal_) {
      constexpr int kWidth = 30;
      const int filled =
          total_
              ? static_cast<int>(kWidth * static_cast<double>(done_) / static_cast<double>(total_))
              : kWidth;
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(kWidth, '.');
      std::snprintf(line, sizeof(line), "\r[%s] %zu/%zu cells  %.0f evals/s  ETA %.0f s  ",
                    bar.c_str(), done_, total_, rate, eta);
      log_ << line << (final ? "\n" : "") << std::flush;
    } else {
      std::snprintf(line, sizeof(line),
                    "quadtune campaign: %zu/%zu cells, %.0f evals/s, ETA %.0f s\n", done_, total_,
                    rate, eta);
      log_ << line << std::flush;
    }
  }

  std::size_t total_, done_, start_done_;
  std::size_t evaluations_ = 0;
  std::ostream& log_;
  bool enabled_, terminal_;
  double last_drawn_ = -1e9;
  std::chrono::steady_clock::time_point started_;
  std::mutex mutex_;
};

}  // namespace

std::string compiler_description() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

CampaignOutcome run_campaign(const CampaignConfig& config, const OptimizerRegistry& registry,
                             const CampaignRunOptions& options, std::ostream& log) {
  const auto started = std::chrono::steady_clock::now();
  const fs::path dir(options.out_dir);
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir))
    throw std::invalid_argument("cannot create --out directory " + dir.string());
  prepare_manifest(dir, to_json(config));
  const fs::path results = dir / "results.jsonl";
  const std::set<std::string> done = finished_cells(results, log);

  const std::vector<CampaignCell> cells = campaign_cells(config);
  std::vector<CampaignCell> pending;
  for (const CampaignCell& cell : cells)
    if (!done.count(cell_key(config, cell))) pending.push_back(cell);
  if (options.max_cells > 0 && pending.size() > options.max_cells) pending.resize(options.max_cells);

  CampaignOutcome outcome;
  outcome.total_cells = cells.size();
  for (const CampaignCell& cell : cells) outcome.already_done += done.count(cell_key(config, cell));

  ResultWriter writer(results);
  CampaignProgress progress(cells.size(), outcome.already_done, options.progress, log);
  const ModelSettings settings;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::mutex error_mutex;

  auto worker = [&] {
    while (!failed) {
      const std::size_t i = next++;
      if (i >= pending.size()) return;
      const CampaignCell& cell = pending[i];
      try {
        const CampaignOptimizer& o = config.optimizers[cell.optimizer];
        const TuningRun run = run_tuning(registry.make(o.name, o.options), cell.problem, settings,
                                         config.budget, cell.seed);
        nlohmann::ordered_json record = result_record(run.summary, run.extras);
        record["repetition"] = cell.repetition;
        record["campaign_seed"] = config.seed;
        writer.append(record.dump());
        progress.cell_finished(run.summary.evaluations);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!first_error) first_error = std::current_exception();
        failed = true;
      }
    }
  };
  const std::size_t jobs = std::max<std::size_t>(1, std::min(options.jobs, pending.size()));
  std::vector<std::thread> threads;
  for (std::size_t j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (first_error) std::rethrow_exception(first_error);
  progress.finish();

  outcome.ran = pending.size();
  outcome.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return outcome;
}

}  // namespace quadtune
