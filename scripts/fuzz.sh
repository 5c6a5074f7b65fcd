#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz/ with clang-14, ASan and UBSan in build-fuzz/ (or
# $QUADTUNE_FUZZ_BUILD_DIR) and runs each for $QUADTUNE_FUZZ_SECONDS seconds (default 25; seven
# targets, about 3 minutes), from its seed corpus in tests/fuzz/corpus/<target>/ (read only: new
# inputs go to build-fuzz/corpus/<target>/). Any crash, hang (-timeout), leak, sanitizer report or
# broken invariant fails the script; libFuzzer leaves the input as build-fuzz/crash-*: add it to
# the target's corpus as a regression input once fixed (the test suite replays every corpus).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build_dir=$(realpath -m "${QUADTUNE_FUZZ_BUILD_DIR:-build-fuzz}")
seconds=${QUADTUNE_FUZZ_SECONDS:-25}
# A fixed libFuzzer seed, so that CI mutates the same way on every run and a finding reproduces
# (QUADTUNE_FUZZ_SEED=0 for a random one, to explore further by hand).
seed=${QUADTUNE_FUZZ_SEED:-1}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="${CXX_FUZZ:-clang++-14}" -DQUADTUNE_FUZZ=ON -DQUADTUNE_BUILD_TESTS=OFF \
  -DQUADTUNE_BUILD_BENCHMARKS=OFF -DQUADTUNE_WITH_CERES=OFF -DQUADTUNE_WITH_NLOPT=OFF \
  -DQUADTUNE_WITH_MPI=OFF -DQUADTUNE_WITH_PAGMO=OFF "$@" >/dev/null
cmake --build "$build_dir" -j2 --target quadtune_fuzz_targets
targets=(campaign_config results_jsonl campaign_json benchmark_json gains settings option)
for target in "${targets[@]}"; do
  work="$build_dir/corpus/$target"
  mkdir -p "$work"
  log="$build_dir/fuzz-$target.log"
  if ! (cd "$build_dir" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "./tests/fuzz/fuzz_$target" "$work" "$root/tests/fuzz/corpus/$target" \
        -max_total_time="$seconds" -seed="$seed" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
        -print_final_stats=1) >"$log" 2>&1; then
    tail -n 60 "$log"
    echo "fuzz: $target FAILED (log: $log)"
    exit 1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  echo "fuzz: $target: $runs executions in $seconds s, no finding"
done
