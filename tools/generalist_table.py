#!/usr/bin/env python3
"""The leave-one-corridor-out table of the generalist (tools/generalist_loo.sh writes the runs).

Reads OUT/<corridor>/<seed>/zero_shot/compare.csv (lwrl compare with NoRM, ALINEA, the
generalist G and G_floor, the same policy never below ALINEA's rate) and prints one Markdown
row per corridor and generalist row: NoRM VHT, the paired VHT change of ALINEA and of the
generalist against NoRM (mean over seeds of the 5-day means, +- their standard deviation over
seeds when there are several), its share of ALINEA's gain, the queue hours and the longest ramp
queue of each, and whether each does no harm (at most NoRM + 0.5 % on every seed).

    tools/generalist_table.py runs/loo
"""
import csv
import statistics
import sys
from pathlib import Path


def rows_of(path):
    with open(path, newline="") as f:
        return {r["approach"]: r for r in csv.DictReader(f)}


def mean_sd(values, digits):
    if not values:
        return "n/a"
    m = statistics.mean(values)
    if len(values) == 1:
        return f"{m:.{digits}f}"
    return f"{m:.{digits}f} +- {statistics.stdev(values):.{digits}f}"


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 2
    out = Path(argv[1])
    labels = ("G", "G_floor")
    print("| held-out corridor | NoRM veh.h | ALINEA dVHT | G dVHT | G_floor dVHT | share of ALINEA's "
          "gain, G / G_floor | queue veh.h, ALINEA / G / G_floor | longest ramp queue (veh), "
          "ALINEA / G / G_floor | no harm, G / G_floor |")
    print("|---|---|---|---|---|---|---|---|---|")
    for corridor in sorted(p for p in out.iterdir() if p.is_dir()):
        runs = sorted(corridor.glob("*/zero_shot/compare.csv"))
        if not runs:
            continue
        norm, alinea, qa, ma = [], [], [], []
        g = {k: [] for k in labels}
        share = {k: [] for k in labels}
        q = {k: [] for k in labels}
        m = {k: [] for k in labels}
        for path in runs:
            r = rows_of(path)
            if not {"NoRM", "ALINEA", *labels} <= r.keys():
                raise SystemExit(f"{path}: expected the rows NoRM, ALINEA, G and G_floor")
            norm.append(float(r["NoRM"]["vht_mean"]))
            alinea.append(float(r["ALINEA"]["vht_change_paired_mean"]))
            qa.append(float(r["ALINEA"]["queue_vht_mean"]))
            ma.append(float(r["ALINEA"].get("max_queue_veh_mean", "nan")))
            for k in labels:
                g[k].append(float(r[k]["vht_change_paired_mean"]))
                if alinea[-1] < 0:
                    share[k].append(100.0 * g[k][-1] / alinea[-1])
                q[k].append(float(r[k]["queue_vht_mean"]))
                m[k].append(float(r[k].get("max_queue_veh_mean", "nan")))
        shares = " / ".join(mean_sd(share[k], 0) + (" %" if share[k] else "") for k in labels)
        harm = " / ".join("yes" if all(x <= 0.5 for x in g[k]) else "no" for k in labels)
        print(f"| {corridor.name} ({len(runs)} seed{'s' if len(runs) > 1 else ''}) | "
              f"{statistics.mean(norm):.0f} | {mean_sd(alinea, 2)} % | {mean_sd(g['G'], 2)} % | "
              f"{mean_sd(g['G_floor'], 2)} % | {shares} | "
              f"{statistics.mean(qa):.0f} / {statistics.mean(q['G']):.0f} / "
              f"{statistics.mean(q['G_floor']):.0f} | {statistics.mean(ma):.0f} / "
              f"{statistics.mean(m['G']):.0f} / {statistics.mean(m['G_floor']):.0f} | {harm} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
