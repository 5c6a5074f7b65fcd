#!/usr/bin/env bash
# Configures and builds quadtune in Release into build/ (or $QUADTUNE_BUILD_DIR), warnings as
# errors, with MPI campaigns (QUADTUNE_WITH_MPI). Extra arguments go to CMake, after these:
# -DQUADTUNE_WITH_MPI=OFF builds without MPI.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${QUADTUNE_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DQUADTUNE_WERROR=ON -DQUADTUNE_WITH_MPI=ON \
  "$@" >/dev/null
cmake --build "$build_dir" -j2
