#!/usr/bin/env bash
# The main job: set-up if needed, Release build, then `lwrl train` on an experiment
# (default: the paper's I-210 East MWR experiment), ending with its comparison table.
#   tools/run.sh [experiment.yaml] [lwrl train options...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
bash tools/setup.sh
BUILD_DIR=${LWRL_BUILD_DIR:-build}
# Configure once (Release); later builds regenerate by themselves when a CMakeLists changes.
[[ -f "$BUILD_DIR/build.ninja" ]] || cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j"${LWRL_JOBS:-2}" --target lwrl
exp=${1:-experiments/i210e/mwr.yaml}
[[ $# -gt 0 ]] && shift
exec "$BUILD_DIR/tools/lwrl/lwrl" train "$exp" "$@"
