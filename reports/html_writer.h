#pragma once

// index.html: one self-contained page (inline CSS, figures by relative path, no script, no
// network). The first screen answers per problem; then the contents, with an anchor per section;
// the sections inside a problem are collapsed (<details>).

#include <string>

#include "quadtune/reports/document.h"

namespace quadtune::reports {

std::string render_html(const Document& document);

}  // namespace quadtune::reports
