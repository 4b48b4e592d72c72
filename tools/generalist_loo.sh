#!/usr/bin/env bash
# Leave-one-corridor-out evaluation of the generalist (docs/generalist.md): for each corridor of
# experiments/generalist/generalist.yaml (the built-in i210e and the corpus freeway files),
# train a generalist without it, then evaluate it there zero-shot against NoRM and ALINEA over
# 5 noisy days (experiments/generalist/corridor.yaml), as trained (G) and with its rate never
# below ALINEA's (G_floor, env.floor_at_expert). Two trainings run side by side, one rank thread
# each. Every 10 iterations a training keeps a snapshot (train.snapshot_every), each evaluated
# there too (G over the 5 days): the zero-shot learning curve. The tables
# (tools/generalist_table.py) go to stdout and to OUT/loo.md.
# With --fine-tune, each generalist is then fine-tuned on its held-out corridor
# (experiments/generalist/fine_tune.yaml, two side by side, one rank thread each) and compared
# there with its zero-shot self (OUT/<tag>/<seed>/fine_tune/compare).
#   tools/generalist_loo.sh [--iterations N] [--seeds "0 1"] [--out runs/loo] [--only TAG ...]
#                           [--fine-tune]
# Needs $LWRL_BEATS_DIR with the corpus/ folder.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
lwrl=${LWRL_CLI:-$here/build/tools/lwrl/lwrl}
py=${PYTHON:-/usr/bin/python3}
iterations=100
seeds="0"
out=runs/loo
only=()
fine_tune=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --iterations) iterations=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --only) only+=("$2"); shift 2 ;;
    --fine-tune) fine_tune=1; shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "generalist_loo: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -x "$lwrl" ]] || { echo "generalist_loo: $lwrl not built (run tools/test.sh)" >&2; exit 2; }
exp=$here/experiments/generalist/generalist.yaml
eval_exp=$here/experiments/generalist/corridor.yaml
mapfile -t corridors < <(grep -v '^#' "$here/tools/generalist_corridors.txt")
selected() {
  [[ ${#only[@]} -eq 0 ]] && return 0
  local t; for t in "${only[@]}"; do [[ $t == "$1" ]] && return 0; done; return 1
}
mkdir -p "$out"
jobs_running() { jobs -rp | wc -l; }
for seed in $seeds; do
  for entry in "${corridors[@]}"; do
    IFS='|' read -r tag scenario _ <<<"$entry"
    selected "$tag" || continue
    run=$out/$tag/$seed
    [[ -f $run/policy.pt ]] && continue  # trained before
    while [[ $(jobs_running) -ge 2 ]]; do sleep 5; done
    echo "training without $tag (seed $seed) -> $run" >&2
    "$lwrl" train "$exp" --seed "$seed" --no-eval --out "$run" \
      --set "env.exclude=[\"$scenario\"]" --set train.iterations="$iterations" \
      --set train.ranks=1 --set train.snapshot_every=10 >"$out/$tag.$seed.log" 2>&1 &
  done
done
wait
for seed in $seeds; do
  for entry in "${corridors[@]}"; do
    IFS='|' read -r tag scenario extra <<<"$entry"
    selected "$tag" || continue
    run=$out/$tag/$seed
    # The same policy deployed with its rate never below ALINEA's (env.floor_at_expert): a run
    # directory that shares the checkpoint.
    mkdir -p "$run/floor"
    if grep -q '^  floor_at_expert:' "$run/config.yaml"; then
      sed 's/^  floor_at_expert: .*/  floor_at_expert: true/' "$run/config.yaml" >"$run/floor/config.yaml"
    else
      sed 's/^  type: corridors$/  type: corridors\n  floor_at_expert: true/' "$run/config.yaml" >"$run/floor/config.yaml"
    fi
    ln -sf ../checkpoint.pt "$run/floor/checkpoint.pt"
    sets=(--set "env.scenario=$scenario")
    [[ -n $extra ]] && sets+=(--set "$extra")
    "$lwrl" compare "$eval_exp" "${sets[@]}" --run "G=$run" --run "G_floor=$run/floor" --no-optimal \
      --out "$run/zero_shot" >"$run/zero_shot.log" 2>&1 || {
      echo "generalist_loo: the evaluation on $tag failed, see $run/zero_shot.log" >&2; exit 1; }
    # The learning curve on the held-out corridor: every snapshot, zero-shot (runs trained
    # before snapshots existed have none).
    if [[ -d $run/snapshots && ! -f $run/curve/compare.csv ]]; then
      curve=()
      for snap in $(ls "$run/snapshots" | sort -n); do curve+=(--run "G_$snap=$run/snapshots/$snap"); done
      "$lwrl" compare "$eval_exp" "${sets[@]}" "${curve[@]}" --no-optimal --out "$run/curve" \
        >"$run/curve.log" 2>&1 || {
        echo "generalist_loo: the curve on $tag failed, see $run/curve.log" >&2; exit 1; }
    fi
  done
done
if [[ $fine_tune == 1 ]]; then
  ft_exp=$here/experiments/generalist/fine_tune.yaml
  for seed in $seeds; do
    for entry in "${corridors[@]}"; do
      IFS='|' read -r tag scenario extra <<<"$entry"
      selected "$tag" || continue
      run=$out/$tag/$seed
      [[ -f $run/fine_tune/policy.pt ]] && continue
      # The corridor as the set of one that fine_tune.yaml trains on, with its own start_s.
      corridor="scenario: \"$scenario\""
      [[ $extra == env.start_s=* ]] && corridor+=", start_s: ${extra#env.start_s=}"
      while [[ $(jobs_running) -ge 2 ]]; do sleep 5; done
      echo "fine-tuning $run on $tag -> $run/fine_tune" >&2
      "$lwrl" train "$ft_exp" --seed "$seed" --init "$run" --no-eval --out "$run/fine_tune" \
        --set "env.corridors=[{$corridor}]" --set train.ranks=1 >"$out/$tag.$seed.ft.log" 2>&1 &
    done
  done
  wait
  for seed in $seeds; do
    for entry in "${corridors[@]}"; do
      IFS='|' read -r tag scenario extra <<<"$entry"
      selected "$tag" || continue
      run=$out/$tag/$seed
      sets=(--set "env.scenario=$scenario")
      [[ -n $extra ]] && sets+=(--set "$extra")
      "$lwrl" compare "$eval_exp" "${sets[@]}" --run "G=$run" --run "FT=$run/fine_tune" --no-optimal \
        --out "$run/fine_tune/compare" >"$run/fine_tune/compare.log" 2>&1 || {
        echo "generalist_loo: the fine-tuned evaluation on $tag failed, see $run/fine_tune/compare.log" >&2; exit 1; }
    done
  done
fi
"$py" "$here/tools/generalist_table.py" "$out" | tee "$out/loo.md"
