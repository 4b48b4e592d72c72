#!/usr/bin/env bash
# The NoRM / ALINEA table of BeATS corridor files: one deterministic day each, with the env of
# experiments/i680n/beats_mwr.yaml (a decision every 32 s, 12:00-16:00 unless --set says
# otherwise) on the importer's default grid (uniform; --set env.regrid=per_link for the other)
# and HOV lanes (lane_group; --set env.hov_lanes=merged), as a Markdown table on stdout.
#   tools/corpus_table.sh [--set KEY=VALUE ...] FILE.xml ...
#   tools/corpus_table.sh "$LWRL_BEATS_DIR"/corpus/*.xml
# Files lwrl refuses (not a freeway corridor, no metered ramp) get a row saying so.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
lwrl=${LWRL_CLI:-$here/build/tools/lwrl/lwrl}
sets=(--set env.regrid=uniform)
import_opts=()
files=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --set) sets+=(--set "$2"); import_opts+=($(sed -n 's/^env\.regrid=\(.*\)/--regrid \1/p; s/^env\.hov_lanes=\(.*\)/--hov \1/p' <<<"$2")); shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) files+=("$1"); shift ;;
  esac
done
if [[ ${#files[@]} -eq 0 ]]; then
  echo "usage: tools/corpus_table.sh [--set KEY=VALUE ...] FILE.xml ..." >&2
  exit 2
fi
[[ -x "$lwrl" ]] || { echo "corpus_table: $lwrl not built (run tools/test.sh)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
col() {  # col CSV NAME: the value of column NAME in the first data row
  awk -F, -v name="$2" 'NR==1{for(i=1;i<=NF;i++) if($i==name) c=i} NR==2{print $c}' "$1"
}
echo "| corridor file | cells | on / off ramps | NoRM VHT | NoRM queue veh.h | NoRM delay | ALINEA VHT | ALINEA queue veh.h | ALINEA vs NoRM |"
echo "|---|---|---|---|---|---|---|---|---|"
for f in "${files[@]}"; do
  name=$(basename "$f")
  if ! summary=$("$lwrl" import "$f" -o "$tmp/s.yaml" "${import_opts[@]}" 2>"$tmp/err"); then
    echo "| \`$name\` | refused: $(grep -v '^warning' "$tmp/err" | head -1 | sed 's/.*: not a/not a/' | cut -c1-90) | | | | | | | |"
    continue
  fi
  cells=$(sed -n 's/.*: \([0-9]*\) cells.*/\1/p' <<<"$summary")
  on=$(sed -n 's/.* \([0-9]*\) on-ramps.*/\1/p' <<<"$summary")
  off=$(sed -n 's/.* \([0-9]*\) off-ramps.*/\1/p' <<<"$summary")
  ok=true
  for c in norm alinea; do
    if ! "$lwrl" eval --controller "$c" --env "$here/experiments/i680n/beats_mwr.yaml" \
        --set env.scenario="$f" --set env.demand_noise=0 --set 'eval.env_set=[]' "${sets[@]}" \
        --episodes 1 --out "$tmp/$c" >"$tmp/$c.log" 2>&1; then
      ok=false
      why=$(grep -v ' warning ' "$tmp/$c.log" | grep -i error | head -1 | cut -c1-90)
    fi
  done
  if ! $ok; then
    echo "| \`$name\` | $cells | $on / $off | refused: $why | | | | | |"
    continue
  fi
  n=$tmp/norm/eval_NoRM.csv a=$tmp/alinea/eval_ALINEA.csv
  nv=$(col "$n" vht_mean) av=$(col "$a" vht_mean)
  awk -v name="$name" -v cells="$cells" -v on="$on" -v off="$off" -v nv="$nv" -v nq="$(col "$n" queue_vht_mean)" \
      -v nd="$(col "$n" delay_mean)" -v av="$av" -v aq="$(col "$a" queue_vht_mean)" 'BEGIN{
    ch = nv > 0 ? sprintf("%+.2f %%", 100 * (av / nv - 1)) : "n/a";
    printf "| `%s` | %s | %s / %s | %.0f | %.0f | %.0f | %.0f | %.0f | %s |\n", name, cells, on, off, nv, nq, nd, av, aq, ch }'
done
