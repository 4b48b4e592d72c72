#!/usr/bin/env bash
# Solve time and peak memory of the optimal metering LP (one core):
#   tools/bench_optimal.sh [SCENARIO] [--lp-dt S] [--method dual|primal|barrier]
# Builds tools/bench/optimal_lp_bench (needs COIN-OR CLP) and runs it under /usr/bin/time -v,
# with the LP cache off (every run solves).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
BUILD_DIR=${LWRL_BUILD_DIR:-build}
cmake --build "$BUILD_DIR" --target optimal_lp_bench >/dev/null
LWRL_CACHE_DIR=off OMP_NUM_THREADS=1 /usr/bin/time -v "$BUILD_DIR/tools/bench/optimal_lp_bench" "$@" 2>"$BUILD_DIR/bench_optimal.time" || {
  status=$?; cat "$BUILD_DIR/bench_optimal.time" >&2; exit $status; }
grep -E "Elapsed \(wall|Maximum resident" "$BUILD_DIR/bench_optimal.time"
