#!/usr/bin/env bash
# RUN/floor: the generalist RUN deployed with its rate never below ALINEA's
# (env.floor_at_expert: true, docs/generalist.md), a run directory sharing RUN's checkpoint.
#   tools/generalist_floor.sh RUN
set -euo pipefail
run=${1:?usage: tools/generalist_floor.sh RUN}
[[ -f $run/config.yaml && -f $run/checkpoint.pt ]] || {
  echo "generalist_floor: $run is not a run directory (config.yaml, checkpoint.pt)" >&2; exit 2; }
grep -q '^  type: corridors$' "$run/config.yaml" || {
  echo "generalist_floor: $run/config.yaml: env.type is not corridors (not a generalist)" >&2; exit 2; }
mkdir -p "$run/floor"
if grep -q '^  floor_at_expert:' "$run/config.yaml"; then
  sed 's/^  floor_at_expert: .*/  floor_at_expert: true/' "$run/config.yaml" >"$run/floor/config.yaml"
else  # runs from before the key was written out
  sed 's/^  type: corridors$/  type: corridors\n  floor_at_expert: true/' "$run/config.yaml" >"$run/floor/config.yaml"
fi
ln -sf ../checkpoint.pt "$run/floor/checkpoint.pt"
