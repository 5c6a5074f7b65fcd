#pragma once

// The words of a campaign's progress line on stderr (campaign/campaign.cpp draws it): cells done
// of the total, and once a cell has finished in this run, the evaluations per second and an ETA
// from them. Before that there is no rate to tell, and a line says so rather than "ETA 0 s".

#include <cstddef>
#include <cstdio>
#include <string>

namespace quadtune {

struct CampaignProgressState {
  std::size_t total = 0;        // cells in the campaign
  std::size_t done = 0;         // cells done, those of earlier runs included
  std::size_t start_done = 0;   // cells done when this run began
  std::size_t evaluations = 0;  // of the cells this run finished
  double elapsed = 0.0;         // seconds since this run began
  bool final = false;           // the last line, when the run ends (or stops)
};

// "12/40 cells, 5300 evals/s, ETA 31 s"; "0/40 cells" before any cell of this run has finished,
// and no ETA on the last line or with nothing left to do.
inline std::string campaign_progress_text(const CampaignProgressState& s) {
  char text[160];
  int n = std::snprintf(text, sizeof text, "%zu/%zu cells", s.done, s.total);
  const std::size_t ran = s.done - s.start_done;
  if (ran > 0 && s.elapsed > 0.0) {
    n += std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), ", %.0f evals/s",
                       static_cast<double>(s.evaluations) / s.elapsed);
    if (!s.final && s.done < s.total)
      std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), ", ETA %.0f s",
                    s.elapsed / static_cast<double>(ran) * static_cast<double>(s.total - s.done));
  }
  return text;
}

}  // namespace quadtune
