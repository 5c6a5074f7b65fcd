#!/usr/bin/env bash
# Builds quadtune and runs the whole GoogleTest suite through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh "$@"
ctest --test-dir "${QUADTUNE_BUILD_DIR:-build}" --output-on-failure -j2
