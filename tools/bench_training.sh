#!/usr/bin/env bash
# Training benchmark (not a test): trains every algorithm of an experiment family over
# several seeds, prints the median final return, env steps per second and time per update, and
# draws the learning curves of seed 0 on one figure.
#   tools/bench_training.sh [pendulum|bay_bridge|painter|i210e|all] [seeds] [extra lwrl train args]
# Runs go to runs/bench/<experiment>/<seed>; figures to runs/bench/<family>_curves.png.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
family=${1:-all}
seeds=${2:-3}
shift $(( $# > 2 ? 2 : $# )) || true
BUILD_DIR=${LWRL_BUILD_DIR:-build}
PY=${LWRL_PYTHON:-/usr/bin/python3}
bash tools/setup.sh >/dev/null
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j"${LWRL_JOBS:-2}" --target lwrl
lwrl="$BUILD_DIR/tools/lwrl/lwrl"

families=("$family")
[[ "$family" == all ]] && families=(pendulum bay_bridge painter)
for fam in "${families[@]}"; do
  dirs=() labels=()
  for exp in experiments/"$fam"/*.yaml; do
    [[ "$exp" == *beats* ]] && continue
    name=$(basename "$exp" .yaml)
    for ((s = 0; s < seeds; s++)); do
      out="runs/bench/${fam}_${name}/$s"
      echo "== $exp seed $s -> $out"
      "$lwrl" --log-level warn train "$exp" --seed "$s" --out "$out" --no-eval "$@"
    done
    dirs+=("runs/bench/${fam}_${name}/0")
    labels+=("$name")
  done
  "$PY" - "$fam" "$seeds" "${labels[@]}" <<'PYEOF'
import csv, statistics, sys
fam, seeds, labels = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
print(f"\n{fam}: median over {seeds} seeds of the mean AverageReturn of the last 5 iterations")
print(f"{'algorithm':<14}{'final return':>14}{'best seed':>12}{'env steps':>11}{'steps/s':>10}{'update s':>10}{'itr s':>8}")
for name in labels:
    finals, best, sps, upd, itr, steps = [], [], [], [], [], 0
    for s in range(seeds):
        rows = list(csv.DictReader(open(f"runs/bench/{fam}_{name}/{s}/progress.csv")))
        ret = [float(r["AverageReturn"]) for r in rows if r["AverageReturn"]]
        finals.append(statistics.mean(ret[-5:]))
        sps += [float(r["StepsPerSecond"]) for r in rows]
        upd += [float(r["UpdateTime"]) for r in rows]
        itr += [float(r["ItrTime"]) for r in rows]
        steps = int(float(rows[-1]["EnvSteps"]))
    print(f"{name:<14}{statistics.median(finals):>14.2f}{max(finals):>12.2f}{steps:>11}"
          f"{statistics.mean(sps):>10.0f}{statistics.mean(upd):>10.3f}{statistics.mean(itr):>8.3f}")
PYEOF
  "$PY" tools/plot.py compare "${dirs[@]}" --labels "${labels[@]}" --out "runs/bench/${fam}" \
    --title "$fam: learning curves (seed 0)" || true
done
