#pragma once

// report.md: GitHub-flavoured Markdown with pipe tables and relative image links, so that it
// renders on a code-hosting site beside its figures/ folder.

#include <string>

#include "quadtune/reports/document.h"

namespace quadtune::reports {

std::string render_markdown(const Document& document);

}  // namespace quadtune::reports
