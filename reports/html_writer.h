#pragma once

// index.html: one self-contained page (inline CSS, figures by relative path, no network). An inline
// script checks on load that every image decoded and records the outcome, with any script error,
// in #report-check's data-status ("ok" or "error: ..."), which the headless-browser test reads.

#include <string>

#include "reports/document.h"

namespace quadtune::reports {

std::string render_html(const Document& document);

}  // namespace quadtune::reports
