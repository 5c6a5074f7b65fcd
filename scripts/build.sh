#!/usr/bin/env bash
# Configures and builds quadtune in Release into build/ (or $QUADTUNE_BUILD_DIR), warnings as
# errors. Extra arguments go to CMake.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${QUADTUNE_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DQUADTUNE_WERROR=ON "$@" >/dev/null
cmake --build "$build_dir" -j2
