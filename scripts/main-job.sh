#!/usr/bin/env bash
# The main job: builds quadtune, runs the built-in default campaign into out/default (resumed if
# it was interrupted) and writes its comparison report; the last line printed is the path of the
# report's index.html.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
quadtune="${QUADTUNE_BUILD_DIR:-build}/quadtune"
"$quadtune" campaign --out out/default --jobs 2
"$quadtune" report out/default
