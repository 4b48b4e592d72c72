#!/usr/bin/env bash
# Distributed-training benchmark (docs/architecture.md; not a test): time per iteration and sampling
# throughput of one experiment (default: the I-210 MWR experiment) with 1 and with N MPI ranks
# on this machine, each rank with one env thread and one torch thread, plus one process with N
# env threads (the other way to use N cores). Prints the mean over iterations 2.. (the first
# warms up) and the speed-ups.
#   tools/bench_mpi.sh [experiment.yaml] [iterations] [ranks]
# Runs go to runs/bench/mpi/<setting>.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
exp=${1:-experiments/i210e/mwr.yaml}
iterations=${2:-6}
ranks=${3:-2}
BUILD_DIR=${LWRL_BUILD_DIR:-build}
PY=${LWRL_PYTHON:-/usr/bin/python3}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j"${LWRL_JOBS:-2}" --target lwrl
lwrl="$BUILD_DIR/tools/lwrl/lwrl"
mpiexec=(mpiexec -n "$ranks")
if [[ "$(mpiexec --version 2>&1 || true)" =~ (Open MPI|OpenRTE|open-mpi) ]]; then
  mpiexec+=(--oversubscribe --bind-to none)
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
common=(--log-level warn train "$exp" --no-eval --set "train.iterations=$iterations"
        --set train.eval_every=0 --set train.torch_threads=1)
out=runs/bench/mpi
rm -rf "$out"
echo "== 1 process, 1 env thread"
"$lwrl" "${common[@]}" --set train.env_threads=1 --out "$out/1rank_1thread"
echo "== 1 process, $ranks env threads"
"$lwrl" "${common[@]}" --set "train.env_threads=$ranks" --out "$out/1rank_${ranks}threads"
echo "== $ranks MPI ranks, 1 env thread each"
"${mpiexec[@]}" "$lwrl" "${common[@]}" --set train.env_threads=1 --out "$out/${ranks}ranks"

"$PY" - "$out" "$ranks" "$exp" <<'PYEOF'
import csv, statistics, sys
out, ranks, exp = sys.argv[1], int(sys.argv[2]), sys.argv[3]
settings = [("1 process, 1 env thread", "1rank_1thread"),
            (f"1 process, {ranks} env threads", f"1rank_{ranks}threads"),
            (f"{ranks} MPI ranks x 1 env thread", f"{ranks}ranks")]
print(f"\n{exp}: mean over iterations 2.. ({out}/*/progress.csv)")
print(f"{'setting':<32}{'itr s':>8}{'sample s':>10}{'update s':>10}{'steps/s':>10}{'speed-up':>10}")
base = None
for label, d in settings:
    rows = list(csv.DictReader(open(f"{out}/{d}/progress.csv")))[1:]
    m = lambda k: statistics.mean(float(r[k]) for r in rows)
    itr = m("ItrTime")
    base = base or itr
    print(f"{label:<32}{itr:>8.2f}{m('SampleTime'):>10.2f}{m('UpdateTime'):>10.2f}"
          f"{m('StepsPerSecond'):>10.0f}{base / itr:>9.2f}x")
PYEOF
