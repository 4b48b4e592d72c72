#!/usr/bin/env bash
# Benchmarks (never part of the tests): Release build of tools/bench/*, then a run of each,
# printing Google Benchmark's table.   tools/bench.sh [filter-regex]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
bash tools/setup.sh
BUILD_DIR=${LWRL_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLWRL_BUILD_BENCH=ON >/dev/null
cmake --build "$BUILD_DIR" -j"${LWRL_JOBS:-2}"
# A filter naming an executable (godunov, ctm, nets) runs all of it; otherwise it selects
# benchmarks by name in every executable.
filter=${1:-.}
for b in "$BUILD_DIR"/tools/bench/bench_*; do
  [[ -x "$b" ]] || continue
  name=$(basename "$b")
  if [[ "$name" == *"$filter"* ]]; then f=.; else f=$filter; fi
  echo "== $name"
  OMP_NUM_THREADS=1 "$b" --benchmark_filter="$f"
done
