#include "quadtune/campaign/campaign.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <set>
#include <span>
#include <stdexcept>
#include <vector>

#include "quadtune/campaign/campaign_lock.h"
#include "quadtune/campaign/campaign_progress.h"
#include "quadtune/campaign/cell_pool.h"
#include "quadtune/campaign/result_record.h"
#include "quadtune/campaign/results_file.h"
#include "quadtune/campaign/shared_evaluator.h"
#include "quadtune/campaign/tuning_run.h"
#include "quadtune/campaign/version.h"
#include "quadtune/optimizers/context.h"
#include "quadtune/optimizers/external_work.h"
#include "quadtune/optimizers/observer.h"
#include "quadtune/problems/multi_objective_problems.h"
#include "quadtune/problems/problem_registry.h"
#include "quadtune/problems/quadrotor_batch.h"
#include "quadtune/util/file_text.h"
#include "quadtune/util/json_text.h"

namespace quadtune {
namespace {

namespace fs = std::filesystem;

// Writes `text` to `path` through a temporary file and a rename, so a reader never sees half.
void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".partial";
  try {
    write_file_text(temporary, text);
  } catch (const std::runtime_error&) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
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
    const nlohmann::json existing =
        parse_json_text(read_file_text(manifest).value_or(""), manifest.string());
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
// not a complete record, was cut by a kill: it is removed from the file, with a warning. Several
// records of one cell (only a writer that ignored the lock can leave them) are counted once.
std::set<std::string> finished_cells(const fs::path& results, std::ostream& log) {
  std::set<std::string> done;
  if (!fs::exists(results)) return done;
  const std::optional<std::string> text = read_file_text(results);
  if (!text) throw std::invalid_argument("cannot read " + results.string());
  const ResultsScan scan = scan_results(*text);
  if (scan.bad_line > 0)
    throw std::invalid_argument(results.string() + ": line " + std::to_string(scan.bad_line) +
                                " is not a result record; remove it to resume");
  std::string repeated;
  for (const auto& [key, line] : scan.records)
    if (!done.insert(key).second) repeated += (repeated.empty() ? "" : ", ") + std::to_string(line);
  if (!repeated.empty())
    log << "quadtune campaign: warning: " << results.string() << " lines " << repeated
        << " repeat cells of earlier lines (a writer that ignored the campaign lock); each cell "
           "counts once\n";
  if (scan.partial_last_line) {
    log << "quadtune campaign: discarding a partial last line (" << text->size() - scan.kept_bytes
        << " bytes) of " << results.string() << ", left by an interrupted run\n";
    fs::resize_file(results, scan.kept_bytes);
  } else if (scan.missing_newline) {
    // A whole record without its newline: keep it and finish the line.
    std::ofstream out(results, std::ios::binary | std::ios::app);
    out << '\n';
    out.close();
    if (!out) throw std::runtime_error("cannot write " + results.string());
  }
  return done;
}

// Cells in flight per core and lane with lane sharing. One sequential cell has one point pending
// at most; with `lanes` points per batch, 4 lanes' worth of cells per core keeps a full batch
// pending while the cells of the batches running ask for their next points.
constexpr std::size_t kCellsPerCore = 4;
constexpr std::size_t kMostCellsInFlight = 2048;  // threads, whatever --jobs says

// Stops a cell's optimizer at its next evaluation once `stop` is set: the cell is abandoned.
class StopObserver : public Observer {
 public:
  explicit StopObserver(const std::atomic<bool>& stop) : stop_(stop) {}
  bool on_evaluation(std::span<const double>, double, const Progress&) override { return stop_; }
  bool on_generation(const Progress&) override { return stop_; }

 private:
  const std::atomic<bool>& stop_;
};

// The ExternalWorkHost (optimizers/external_work.h) of a cell outside the shared lanes: nothing to
// share or bound (such cells are --jobs threads), only the campaign's stop to pass on.
class StopHost : public ExternalWorkHost {
 public:
  explicit StopHost(const std::atomic<bool>& stop) : stop_(stop) {}
  void enter_external_work() override {}
  void leave_external_work() override {}
  void acquire_external_process() override {}
  void release_external_process() override {}
  bool stop_requested() const override { return stop_; }

 private:
  const std::atomic<bool>& stop_;
};

// With lane sharing: once its run has ended, a cell holds a core for its record's extra flights
// (the generalisation scores), simulation that does not go through the shared lanes. What the
// run's points cost in the lanes is taken first, for the record's cost.lanes.
class HoldCoreAtEnd : public Observer {
 public:
  explicit HoldCoreAtEnd(SharedEvaluator::Cell* cell) : cell_(cell) {}
  void on_end(const Summary&) override {
    if (!cell_) return;
    usage_ = cell_->lane_usage();
    cell_->hold_core();
  }
  // The lanes' part of a record's cost (docs/cli.md, result record): null without lane sharing.
  nlohmann::ordered_json lanes_json() const {
    if (!usage_) return nullptr;
    return {{"points", usage_->points},
            {"batch_cpu_s", usage_->batch_cpu_s},
            {"wait_s", usage_->wait_s}};
  }

 private:
  SharedEvaluator::Cell* cell_;
  std::optional<SharedEvaluator::Cell::LaneUsage> usage_;
};

// Runs one cell and hands back its record, or nothing if it was abandoned (stopped in the middle,
// to run again on resume). With `lanes`, a cell of a problem that shares them simulates there, one
// that does not on one of the lanes' cores.
std::optional<CellRecord> run_cell(const CampaignConfig& config, const OptimizerRegistry& registry,
                                   const ModelSettings& settings, const CampaignCell& cell,
                                   SharedEvaluator* lanes, const std::atomic<bool>& stop) {
  try {
    const bool shared = lanes && shares_lanes(cell.problem);
    std::optional<SharedEvaluator::Cell> in_flight;  // with lane sharing
    if (shared) in_flight.emplace(*lanes);
    StopHost stop_host(stop);
    std::optional<ScopedExternalWorkHost> host;  // a Cell is its thread's own
    if (!in_flight) host.emplace(&stop_host);
    const CampaignOptimizer& o = config.optimizers[cell.optimizer];
    StopObserver stopper(stop);
    HoldCoreAtEnd extras(in_flight ? &*in_flight : nullptr);
    TuningRun run;
    auto tune = [&] {
      run = run_tuning(registry.make(o.name, o.options), cell.problem, settings, cell.budget,
                       cell.seed, {&stopper, &extras}, shared ? lanes : nullptr);
    };
    if (lanes && !shared)
      lanes->run_on_core(tune);  // --jobs cores simulate, whatever is in flight
    else
      tune();
    if (run.summary.termination == Termination::kStoppedByObserver) return std::nullopt;
    nlohmann::ordered_json record = result_record(run.summary, run.extras);
    if (const nlohmann::ordered_json used = extras.lanes_json();
        !used.is_null() && record.contains("cost"))
      record["cost"]["lanes"] = used;
    record["repetition"] = cell.repetition;
    record["campaign_seed"] = config.seed;
    return CellRecord{record.dump(), run.summary.evaluations};
  } catch (const StopRequested&) {
    // The shared lanes stopped with the campaign while the cell flew its record's flights:
    // abandoned as well.
    return std::nullopt;
  }
}

// Progress on stderr (campaign/campaign_progress.h): cells done of the total, evaluations per
// second and an ETA; a bar on a terminal, a line every few seconds otherwise. One thread at a
// time.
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
    ++done_;
    evaluations_ += evaluations;
    draw(false);
  }
  void finish() { draw(true); }

 private:
  void draw(bool final) {
    if (!enabled_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    if (!final && elapsed - last_drawn_ < (terminal_ ? 0.2 : 5.0)) return;
    last_drawn_ = elapsed;
    const std::string text =
        campaign_progress_text({total_, done_, start_done_, evaluations_, elapsed, final});
    if (terminal_) {
      constexpr int kWidth = 30;
      const int filled =
          total_
              ? static_cast<int>(kWidth * static_cast<double>(done_) / static_cast<double>(total_))
              : kWidth;
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(kWidth, '.');
      // Spaces at the end clear what a longer line before left.
      log_ << "\r[" << bar << "] " << text << "                " << (final ? "\n" : "")
           << std::flush;
    } else {
      log_ << "quadtune campaign: " << text << '\n' << std::flush;
    }
  }

  std::size_t total_, done_, start_done_;
  std::size_t evaluations_ = 0;
  std::ostream& log_;
  bool enabled_, terminal_;
  double last_drawn_ = -1e9;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace

// Here rather than in campaign_config.cpp, so that the parser links without the plant.
std::string compiler_description() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

struct CampaignWriter::State {
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  std::vector<CampaignCell> cells;
  std::vector<std::size_t> remaining;
  std::size_t already_done = 0;
  std::size_t appended = 0;
  std::set<std::string> recorded;  // the cells in results.jsonl
  std::optional<CampaignLock> lock;
  std::optional<ResultAppender> writer;
  std::ostream* log = nullptr;
  std::optional<CampaignProgress> progress;
};

CampaignWriter::CampaignWriter(const CampaignConfig& config, const CampaignRunOptions& options,
                               std::ostream& log)
    : state_(std::make_unique<State>()) {
  const fs::path dir(options.out_dir);
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir))
    throw std::invalid_argument("cannot create --out directory " + dir.string());
  State& s = *state_;
  s.lock.emplace(dir);  // before anything in DIR is read or written
  s.log = &log;
  prepare_manifest(dir, to_json(config));
  const fs::path results = dir / "results.jsonl";
  s.recorded = finished_cells(results, log);

  s.cells = campaign_cells(config);
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    if (s.recorded.count(cell_key(config, s.cells[i])))
      ++s.already_done;
    else
      s.remaining.push_back(i);
  }
  if (options.max_cells > 0 && s.remaining.size() > options.max_cells)
    s.remaining.resize(options.max_cells);
  s.writer.emplace(results);
  s.progress.emplace(s.cells.size(), s.already_done, options.progress, log);
}

CampaignWriter::~CampaignWriter() = default;

const std::vector<CampaignCell>& CampaignWriter::cells() const {
  return state_->cells;
}
const std::vector<std::size_t>& CampaignWriter::remaining() const {
  return state_->remaining;
}

bool CampaignWriter::append(const std::string& record, std::size_t evaluations) {
  State& s = *state_;
  const std::string others = s.writer->appended_by_others();
  for (const auto& [key, line] : scan_results(others).records) s.recorded.insert(key);
  const std::string key = record_cell_key(nlohmann::json::parse(record));
  if (!s.recorded.insert(key).second) {
    *s.log << "quadtune campaign: warning: not appending a second record of cell " << key
           << ", which another writer put in results.jsonl\n";
    return false;
  }
  try {
    s.writer->append(record);
  } catch (...) {
    s.recorded.erase(key);
    throw;
  }
  ++s.appended;
  s.progress->cell_finished(evaluations);
  return true;
}

CampaignOutcome CampaignWriter::finish() {
  state_->progress->finish();
  CampaignOutcome outcome;
  outcome.total_cells = state_->cells.size();
  outcome.already_done = state_->already_done;
  outcome.ran = state_->appended;
  outcome.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - state_->started).count();
  return outcome;
}

std::vector<CampaignCell> share_of(const std::vector<CampaignCell>& cells,
                                   const std::vector<std::size_t>& remaining, std::size_t rank,
                                   std::size_t ranks) {
  std::vector<CampaignCell> share;
  for (std::size_t i = rank; i < remaining.size(); i += ranks)
    share.push_back(cells.at(remaining[i]));
  return share;
}

std::exception_ptr run_cells(const CampaignConfig& config, const OptimizerRegistry& registry,
                             const std::vector<CampaignCell>& cells, std::size_t jobs,
                             const RecordHandler& on_record, const std::function<bool()>& poll,
                             bool lane_sharing) {
  const ModelSettings settings;
  jobs = std::max<std::size_t>(1, jobs);
  // With lane sharing, `jobs` cores simulate and many more cells are in flight, so that enough
  // points are pending to fill the lanes (campaign/shared_evaluator.h).
  std::optional<SharedEvaluator> lanes;
  if (lane_sharing) lanes.emplace(jobs, batch_lane_count());
  const std::size_t thread_count = std::min(
      lanes ? std::min(jobs * kCellsPerCore * batch_lane_count(), kMostCellsInFlight) : jobs,
      cells.size());
  // The cells waiting for their points stop at once.
  CellPool pool([&] {
    if (lanes) lanes->stop();
  });
  return pool.run(
      thread_count, cells.size(),
      [&](std::size_t i) {
        return run_cell(config, registry, settings, cells[i], lanes ? &*lanes : nullptr,
                        pool.stop_flag());
      },
      [&](const CellRecord& done) { on_record(done.record, done.evaluations); }, poll);
}

int interrupt_signal(const CampaignRunOptions& options) {
  return options.interrupt ? options.interrupt->load() : 0;
}

CampaignOutcome run_campaign(const CampaignConfig& config, const OptimizerRegistry& registry,
                             const CampaignRunOptions& options, std::ostream& log) {
  CampaignWriter writer(config, options, log);
  const std::exception_ptr error = run_cells(
      config, registry, share_of(writer.cells(), writer.remaining(), 0, 1), options.jobs,
      [&](const std::string& record, std::size_t evaluations) {
        writer.append(record, evaluations);
      },
      [&] { return interrupt_signal(options) != 0; }, options.lane_sharing);
  if (error) std::rethrow_exception(error);
  CampaignOutcome outcome = writer.finish();
  if (outcome.already_done + outcome.ran < outcome.total_cells)
    outcome.interrupted_by = interrupt_signal(options);
  return outcome;
}

}  // namespace quadtune
