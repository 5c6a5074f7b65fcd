#!/usr/bin/env bash
# The main job: builds quadtune and simulates the paper's gains on the four scenarios of
# MODEL.md section 6, printing each J (compare MODEL.md section 8).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
for scenario in step figure8 helix square; do
  "${QUADTUNE_BUILD_DIR:-build}/quadtune" simulate --scenario "$scenario" --gains paper
done
