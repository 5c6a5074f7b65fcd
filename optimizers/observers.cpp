#include "quadtune/optimizers/observers.h"

#include <unistd.h>

#include <string>

namespace quadtune {

ProgressBar::ProgressBar(std::FILE* stream)
    : stream_(stream), enabled_(stream != nullptr && ::isatty(::fileno(stream)) == 1) {}

void ProgressBar::on_begin(const RunInfo&) {
  last_drawn_ = 0;
  last_time_ = -1.0;
}

bool ProgressBar::on_evaluation(std::span<const double>, double, const Progress& p) {
  // Redraw at most ten times a second.
  if (enabled_ && (last_time_ < 0.0 || p.elapsed_seconds - last_time_ >= 0.1)) draw(p);
  return false;
}

void ProgressBar::draw(const Progress& p) {
  constexpr int kWidth = 30;
  const double fraction =
      p.budget == 0 ? 1.0 : static_cast<double>(p.evaluations) / static_cast<double>(p.budget);
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(stream_, "\r[%s] %zu/%zu  best %.6g  %.1f s", bar.c_str(), p.evaluations, p.budget,
               p.best_f, p.elapsed_seconds);
  std::fflush(stream_);
  last_drawn_ = p.evaluations;
  last_time_ = p.elapsed_seconds;
}

void ProgressBar::on_end(const Summary& s) {
  if (!enabled_) return;
  draw({s.evaluations, s.budget, s.generations, s.best_f, s.wall_seconds});
  std::fputc('\n', stream_);
}

}  // namespace quadtune
