#pragma once

namespace quadtune {

// The git revision this binary was built from, such as "1a2b3c4d5e6f" or "1a2b3c4d5e6f-dirty".
const char* git_revision();

}  // namespace quadtune
