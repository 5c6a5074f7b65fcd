#include "quadtune/optimizers/python_optimizer.h"

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

#include "quadtune/optimizers/external_work.h"
#include "quadtune/optimizers/point_checks.h"
#include "quadtune/optimizers/python_process.h"

namespace quadtune {
namespace {

// The most coordinates one request may carry (1 GiB of doubles): a larger count is a corrupt
// message, not a population.
constexpr std::uint64_t kMostCoordinates = std::uint64_t{1} << 27;
constexpr std::uint64_t kMostMessageBytes = std::uint64_t{1} << 20;
// How soon a stopped campaign abandons a cell whose process is computing.
constexpr std::chrono::milliseconds kStopLatency(100);

bool is_identifier(std::string_view text) {
  if (text.empty() || (text[0] >= '0' && text[0] <= '9')) return false;
  for (char c : text)
    if (!(c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')))
      return false;
  return true;
}

bool is_module_name(std::string_view text) {
  for (;;) {
    const std::size_t dot = text.find('.');
    if (!is_identifier(text.substr(0, dot))) return false;
    if (dot == std::string_view::npos) return true;
    text.remove_prefix(dot + 1);
  }
}

// An option's text as JSON: a number or a boolean where it parses as one, otherwise the text.
nlohmann::ordered_json option_value(const std::string& text) {
  const nlohmann::ordered_json parsed = nlohmann::ordered_json::parse(text, nullptr, false);
  if (!parsed.is_discarded() && (parsed.is_number() || parsed.is_boolean())) return parsed;
  return text;
}

// A run's side of the socket: the process, and what the run has seen of it.
class PythonCell {
 public:
  PythonCell(const std::string& name, Context& context) : name_(name), context_(context) {
    const ExternalWait waiting;
    slot_.emplace();
    process_.emplace();
  }

  void send_run(const std::string& module, const std::string& function,
                const nlohmann::ordered_json& options) {
    const nlohmann::ordered_json run = {{"protocol", PythonOptimizer::kProtocol},
                                        {"tool_pid", ::getpid()},
                                        {"optimizer", name_},
                                        {"module", module},
                                        {"function", function},
                                        {"options", options},
                                        {"seed", context_.random().seed()},
                                        {"budget", context_.budget()},
                                        {"problem", context_.problem().name},
                                        {"lower", context_.lower()},
                                        {"upper", context_.upper()},
                                        {"start", context_.start()}};
    const std::string text = run.dump();
    send('R', text.size(), text.data(), text.size());
  }

  // Serves the process's requests until FUNCTION ends.
  Outcome serve() {
    for (;;) {
      const auto [kind, count] = receive_header();
      switch (kind) {
        case 'C':  // p(x)
        case 'E':  // p.evaluate(X)
          evaluate(count, kind == 'C');
          break;
        case 'D':
          wait();
          if (exhausted_ || context_.remaining() == 0) throw BudgetExhausted{};
          return {Termination::kConverged, "the Python function returned"};
        case 'X': {
          const std::string message = receive_text(count);
          wait();
          throw ExternalOptimizerFailed(name_ + ": " + message + " (Python's traceback is above)");
        }
        default:
          throw ExternalOptimizerFailed(name_ + ": its Python process sent an unknown request (" +
                                        std::to_string(static_cast<int>(kind)) + ")");
      }
    }
  }

 private:
  void evaluate(std::uint64_t count, bool one_point) {
    const std::size_t dimension = context_.dimension();
    if (count == 0 || (one_point && count != 1) ||
        count > kMostCoordinates / std::max<std::size_t>(1, dimension))
      throw ExternalOptimizerFailed(name_ + ": its Python process asked for " +
                                    std::to_string(count) + " evaluations at once");
    points_.resize(count * dimension);
    receive_bytes(points_.data(), points_.size() * sizeof(double));
    values_.assign(count, 0.0);
    const std::size_t fit = std::min<std::size_t>(count, context_.remaining());
    // Checked as quadtune.Problem checks its points, before anything counts.
    std::string error = points_error(points_, dimension, context_.lower(), context_.upper(),
                                     one_point ? "x" : "X", one_point);
    if (error.empty()) {
      try {
        context_.evaluate(PointSet{points_, dimension}, values_);
        return send(0, count, values_.data(), count * sizeof(double));
      } catch (const BudgetExhausted&) {
        exhausted_ = true;
        return send(1, fit, values_.data(), fit * sizeof(double));
      } catch (const std::exception& e) {  // the problem refused a point
        error = e.what();
      }
    }
    send(2, error.size(), error.data(), error.size());  // a ValueError in Python
  }

  // A message's first 9 bytes, both ways: its kind (or status) and a count.
  struct Header {
    char kind;
    std::uint64_t count;
  };
  static constexpr std::size_t kHeaderBytes = 1 + sizeof(std::uint64_t);

  Header receive_header() {
    char bytes[kHeaderBytes];
    receive_bytes(bytes, sizeof(bytes));
    Header header{bytes[0], 0};
    std::memcpy(&header.count, bytes + 1, sizeof(header.count));
    return header;
  }
  std::string receive_text(std::uint64_t length) {
    if (length > kMostMessageBytes)
      throw ExternalOptimizerFailed(name_ + ": its Python process sent a message of " +
                                    std::to_string(length) + " bytes");
    std::string text(length, '\0');
    receive_bytes(text.data(), text.size());
    return text;
  }
  // While the process works, the cell waits outside the lanes, and gives up if it is abandoned.
  void receive_bytes(void* data, std::size_t bytes) {
    const ExternalWait waiting;
    const ExternalWorkHost* host = external_work_host();
    while (!process_->ready(kStopLatency))
      if (host && host->stop_requested()) throw StopRequested{};
    if (!process_->receive(data, bytes)) died();
  }
  void send(char kind, std::uint64_t count, const void* body, std::size_t body_bytes) {
    char header[kHeaderBytes];
    header[0] = kind;
    std::memcpy(header + 1, &count, sizeof(count));
    if (!process_->send(header, sizeof(header), body, body_bytes)) died();
  }
  void wait() {
    const ExternalWait waiting;
    process_->wait();
  }
  [[noreturn]] void died() {
    std::string how;
    {
      const ExternalWait waiting;
      how = process_->wait();
    }
    throw ExternalOptimizerFailed(name_ + ": its Python process " + how +
                                  " before the run ended (" + PythonProcess::interpreter() +
                                  " -m quadtune._cell; see docs/python.md)");
  }

  const std::string& name_;
  Context& context_;
  std::optional<ExternalProcessSlot> slot_;
  std::optional<PythonProcess> process_;  // destroyed (killed if running) before slot_
  std::vector<double> points_, values_;
  bool exhausted_ = false;
};

}  // namespace

PythonOptimizer::PythonOptimizer(std::string_view member, std::span<const OptionAssignment> options)
    : name_(std::string(kPrefix) + std::string(member)),
      options_(nlohmann::ordered_json::object()) {
  const std::size_t colon = member.rfind(':');
  if (colon == std::string_view::npos || !is_module_name(member.substr(0, colon)) ||
      !is_identifier(member.substr(colon + 1)))
    throw std::invalid_argument(
        "expected python:MODULE:FUNCTION (MODULE a Python module such as "
        "quadtune.examples.scipy_de, FUNCTION a function in it), got '" +
        name_ + "'");
  module_ = std::string(member.substr(0, colon));
  function_ = std::string(member.substr(colon + 1));
  for (const auto& [key, value] : options) {
    if (!is_identifier(key))
      throw std::invalid_argument(name_ + ": option '" + key +
                                  "' is not a Python identifier (it is passed as a keyword)");
    options_[key] = option_value(value);
  }
}

Outcome PythonOptimizer::run(Context& context) const {
  PythonCell cell(name_, context);
  cell.send_run(module_, function_, options_);
  return cell.serve();
}

}  // namespace quadtune
