#include "quadtune/campaign/campaign_mpi.h"

// MPI's C API only: without these, Open MPI's and MPICH's mpi.h pull in their C++ bindings,
// which are deprecated and live in another library.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <stdexcept>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace quadtune {
namespace mpi {
namespace {

// The point-to-point messages, all JSON text (MPI_CHAR).
enum Tag : int {
  kRecord = 1,  // rank r -> 0: one finished cell's record
  kDone = 2,    // rank r -> 0: r ran its share; empty, or the failure that stopped it
  kStop = 3,    // rank 0 -> r: stop after the cells in flight (another rank failed)
  kFinish = 4,  // rank 0 -> r: the campaign's outcome or failure; the last message r gets
};

// Failure statuses inside run_campaign_mpi, mapped back to exception types by raise().
constexpr int kBadInput = 2;  // std::invalid_argument
constexpr int kError = 1;     // std::runtime_error

constexpr auto kPollInterval = std::chrono::milliseconds(5);

int world_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int world_size() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

nlohmann::json failure_json(const Failure& failure) {
  return {{"status", failure.status}, {"message", failure.message}};
}

Failure failure_from(const nlohmann::json& doc) {
  return {doc.at("status").get<int>(), doc.at("message").get<std::string>(), 0};
}

Failure failure_of(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::invalid_argument& e) {
    return {kBadInput, e.what()};
  } catch (const std::exception& e) {
    return {kError, e.what()};
  } catch (...) {
    return {kError, "unknown error"};
  }
}

[[noreturn]] void raise(const Failure& failure) {
  if (failure.status == kBadInput) throw std::invalid_argument(failure.message);
  throw std::runtime_error(failure.message);
}

void send_text(const std::string& text, int destination, Tag tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, destination, tag, MPI_COMM_WORLD);
}

// A message from `source` with `tag` (MPI_ANY_SOURCE, MPI_ANY_TAG allowed), if one has arrived.
std::optional<MPI_Status> arrived(int source, int tag) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  return status;
}

// Waits for one without spinning: a blocking MPI_Recv would busy-poll a core.
MPI_Status wait_for(int source, int tag) {
  for (;;) {
    if (const std::optional<MPI_Status> status = arrived(source, tag)) return *status;
    std::this_thread::sleep_for(kPollInterval);
  }
}

// Receives the message `status` announced.
std::string receive_text(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return text;
}

// Collective: `text` of rank `root` on every rank.
void broadcast(std::string& text, int root) {
  unsigned long long size = text.size();
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, root, MPI_COMM_WORLD);
  text.resize(size);
  MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, root, MPI_COMM_WORLD);
}

}  // namespace

bool launched() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return launcher_environment() || (initialized && !finalized);
}

SessionState open_session() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (finalized)
    throw std::runtime_error("MPI was finalised already: one MPI campaign per process");
  SessionState state;
  if (!initialized) {
    // Open MPI and MPICH provide at least MPI_THREAD_FUNNELED.
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    state.owned = true;
  }
  state.rank = world_rank();
  state.size = world_size();
  return state;
}

void close_session(const SessionState& state) {
  if (state.owned) MPI_Finalize();
}

std::optional<Failure> agree(const std::optional<Failure>& mine) {
  const int rank = world_rank(), size = world_size();
  int lowest = mine ? rank : size;
  MPI_Allreduce(MPI_IN_PLACE, &lowest, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (lowest == size) return std::nullopt;
  std::string text = rank == lowest ? failure_json(*mine).dump() : std::string();
  broadcast(text, lowest);
  Failure failure = failure_from(nlohmann::json::parse(text));
  failure.rank = lowest;
  return failure;
}

}  // namespace mpi

namespace {

using namespace mpi;

nlohmann::json outcome_json(const CampaignOutcome& o) {
  return {{"total_cells", o.total_cells},
          {"already_done", o.already_done},
          {"ran", o.ran},
          {"wall_seconds", o.wall_seconds},
          {"interrupted_by", o.interrupted_by}};
}

CampaignOutcome outcome_from(const nlohmann::json& doc) {
  CampaignOutcome o;
  o.total_cells = doc.at("total_cells");
  o.already_done = doc.at("already_done");
  o.ran = doc.at("ran");
  o.wall_seconds = doc.at("wall_seconds");
  o.interrupted_by = doc.at("interrupted_by");
  return o;
}

// Rank 0: runs its share while appending the records the other ranks send, stops them all at the
// first failure or signal (its own, or one a rank reports), waits until every rank has reported,
// and sends each the end of the campaign (kFinish), which it returns too.
nlohmann::json lead(CampaignWriter& writer, const CampaignConfig& config,
                    const OptimizerRegistry& registry, const std::vector<CampaignCell>& share,
                    const CampaignRunOptions& options) {
  const int size = world_size();
  std::optional<Failure> failure;
  int interrupted = 0;
  const auto note = [&](const Failure& f) {
    if (!failure) failure = f;
  };
  std::vector<bool> reported(static_cast<std::size_t>(size), false);  // sent kDone
  reported[0] = true;
  const auto all_reported = [&] {
    return std::find(reported.begin(), reported.end(), false) == reported.end();
  };
  bool stop_sent = false;

  const auto serve = [&] {
    while (const std::optional<MPI_Status> status = arrived(MPI_ANY_SOURCE, MPI_ANY_TAG)) {
      const std::string text = receive_text(*status);
      if (status->MPI_TAG == kRecord) {
        try {
          writer.append(text, nlohmann::json::parse(text).at("evaluations").get<std::size_t>());
        } catch (...) {
          note(failure_of(std::current_exception()));
        }
      } else if (status->MPI_TAG == kDone) {
        reported[static_cast<std::size_t>(status->MPI_SOURCE)] = true;
        if (!text.empty()) {
          const nlohmann::json done = nlohmann::json::parse(text);
          if (done.contains("interrupted")) {
            if (!interrupted) interrupted = done["interrupted"].get<int>();
          } else {
            note(failure_from(done));
          }
        }
      }
    }
    if (!interrupted) interrupted = interrupt_signal(options);
    if ((failure || interrupted) && !stop_sent) {
      for (int r = 1; r < size; ++r)
        if (!reported[static_cast<std::size_t>(r)]) send_text("", r, kStop);
      stop_sent = true;
    }
    return failure.has_value() || interrupted != 0;
  };

  const std::exception_ptr error = run_cells(
      config, registry, share, options.jobs,
      [&](const std::string& record, std::size_t evaluations) {
        writer.append(record, evaluations);
      },
      serve, options.lane_sharing);
  if (error) note(failure_of(error));
  for (serve(); !all_reported(); serve()) std::this_thread::sleep_for(kPollInterval);

  CampaignOutcome outcome;
  if (!failure) {
    outcome = writer.finish();
    if (outcome.already_done + outcome.ran < outcome.total_cells)
      outcome.interrupted_by = interrupted;
  }
  const nlohmann::json end = failure ? nlohmann::json{{"failure", failure_json(*failure)}}
                                     : nlohmann::json{{"outcome", outcome_json(outcome)}};
  const std::string text = end.dump();
  for (int r = 1; r < size; ++r) send_text(text, r, kFinish);
  return end;
}

// Ranks 1..K-1: run the share, sending each record to rank 0; stop early if rank 0 says so or a
// signal comes; report (the failure or the signal, if any), then wait for the end of the campaign.
nlohmann::json follow(const CampaignConfig& config, const OptimizerRegistry& registry,
                      const std::vector<CampaignCell>& share, const CampaignRunOptions& options) {
  bool stop = false;
  const std::exception_ptr error = run_cells(
      config, registry, share, options.jobs,
      [](const std::string& record, std::size_t) { send_text(record, 0, kRecord); },
      [&] {
        if (const std::optional<MPI_Status> status = arrived(0, kStop)) {
          receive_text(*status);
          stop = true;
        }
        return stop || interrupt_signal(options) != 0;
      },
      options.lane_sharing);
  const int signal = interrupt_signal(options);
  const std::string done = error    ? failure_json(failure_of(error)).dump()
                           : signal ? nlohmann::json{{"interrupted", signal}}.dump()
                                    : std::string();
  send_text(done, 0, kDone);
  for (;;) {
    // A kStop sent while our kDone was on its way arrives first: drop it.
    const MPI_Status status = wait_for(0, MPI_ANY_TAG);
    const std::string text = receive_text(status);
    if (status.MPI_TAG == kFinish) return nlohmann::json::parse(text);
  }
}

}  // namespace

CampaignOutcome run_campaign_mpi(const CampaignConfig& config, const OptimizerRegistry& registry,
                                 const CampaignRunOptions& options, std::ostream& log) {
  const int rank = world_rank(), size = world_size();
  const std::string config_text = to_json(config).dump();

  // Rank 0 prepares DIR and broadcasts the plan: the remaining cells, or why there are none.
  std::optional<CampaignWriter> writer;
  std::string plan_text;
  if (rank == 0) {
    nlohmann::json plan;
    try {
      writer.emplace(config, options, log);
      plan = {{"config", config_text}, {"remaining", writer->remaining()}};
    } catch (...) {
      plan = {{"failure", failure_json(failure_of(std::current_exception()))}};
    }
    plan_text = plan.dump();
  }
  broadcast(plan_text, 0);
  const nlohmann::json plan = nlohmann::json::parse(plan_text);
  if (plan.contains("failure")) raise(failure_from(plan["failure"]));

  // The plan's cell indices mean the same cells only if every rank parsed the same config.
  std::optional<Failure> mismatch;
  if (plan.at("config").get<std::string>() != config_text)
    mismatch = Failure{kBadInput, "MPI rank " + std::to_string(rank) +
                                      " read a different campaign config than rank 0: every rank "
                                      "must read the same CONFIG with the same quadtune"};
  if (const std::optional<Failure> failure = agree(mismatch)) raise(*failure);

  const std::vector<CampaignCell> share =
      share_of(campaign_cells(config), plan.at("remaining").get<std::vector<std::size_t>>(),
               static_cast<std::size_t>(rank), static_cast<std::size_t>(size));
  const nlohmann::json end = rank == 0 ? lead(*writer, config, registry, share, options)
                                       : follow(config, registry, share, options);
  if (end.contains("failure")) raise(failure_from(end["failure"]));
  return outcome_from(end.at("outcome"));
}

const MpiBackend& linked_mpi() {
  static const MpiBackend backend{&mpi::launched, &mpi::open_session, &mpi::close_session,
                                  &mpi::agree, &run_campaign_mpi};
  return backend;
}

}  // namespace quadtune
