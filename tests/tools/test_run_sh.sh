#!/usr/bin/env bash
# tools/run.sh, the README's first command, starts and trains: a one-iteration Pendulum run
# through it must exit 0 and write one progress row.
#   test_run_sh.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
LWRL_BUILD_DIR="$build" bash "$src/tools/run.sh" experiments/pendulum/ppo_clip.yaml \
  --set train.iterations=1 --set train.batch_size=400 --set train.num_envs=2 \
  --set train.env_threads=1 --out "$out" --no-eval >"$out/log" 2>&1 || {
  cat "$out/log"; echo "tools/run.sh failed"; exit 1; }
progress=$(find "$out" -name progress.csv | head -1)
[[ -n "$progress" ]] || { cat "$out/log"; echo "no progress.csv under $out"; exit 1; }
rows=$(( $(wc -l < "$progress") - 1 ))
[[ "$rows" -eq 1 ]] || { echo "expected 1 progress row, got $rows"; exit 1; }
echo "tools/run.sh trained one iteration: $progress"
