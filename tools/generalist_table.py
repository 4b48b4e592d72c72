#!/usr/bin/env python3
"""The leave-one-corridor-out table of the generalist (tools/generalist_loo.sh writes the runs).

Reads OUT/<corridor>/<seed>/zero_shot/compare.csv (lwrl compare with NoRM, ALINEA and the
generalist G) and prints one Markdown row per corridor: NoRM VHT, the paired VHT change of
ALINEA and of G against NoRM (mean over seeds of the 5-day means, +- their standard deviation
over seeds when there are several), G's share of ALINEA's gain, the ramp-queue hours and the
longest ramp queue of both, and the two targets: do no harm (G at most NoRM + 0.5 %) and, where
ALINEA gains at least 1 %, at least ALINEA's gain.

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
    print("| held-out corridor | seeds | NoRM veh.h | ALINEA dVHT | G dVHT (zero-shot) | G share of "
          "ALINEA's gain | queue veh.h ALINEA / G | longest queue (veh) ALINEA / G | no harm | "
          ">= ALINEA |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for corridor in sorted(p for p in out.iterdir() if p.is_dir()):
        runs = sorted(corridor.glob("*/zero_shot/compare.csv"))
        if not runs:
            continue
        norm, alinea, g, share, qa, qg, ma, mg = ([] for _ in range(8))
        for path in runs:
            r = rows_of(path)
            if not {"NoRM", "ALINEA", "G"} <= r.keys():
                raise SystemExit(f"{path}: expected the rows NoRM, ALINEA and G")
            norm.append(float(r["NoRM"]["vht_mean"]))
            alinea.append(float(r["ALINEA"]["vht_change_paired_mean"]))
            g.append(float(r["G"]["vht_change_paired_mean"]))
            if alinea[-1] < 0:
                share.append(100.0 * g[-1] / alinea[-1])
            qa.append(float(r["ALINEA"]["queue_vht_mean"]))
            qg.append(float(r["G"]["queue_vht_mean"]))
            ma.append(float(r["ALINEA"].get("max_queue_veh_mean", "nan")))
            mg.append(float(r["G"].get("max_queue_veh_mean", "nan")))
        no_harm = all(x <= 0.5 for x in g)
        gains = statistics.mean(alinea) <= -1.0
        beats = "yes" if gains and all(s >= 100 for s in share) else ("no" if gains else "-")
        print(f"| {corridor.name} | {len(runs)} | {statistics.mean(norm):.0f} | "
              f"{mean_sd(alinea, 2)} % | {mean_sd(g, 2)} % | "
              f"{mean_sd(share, 0) + ' %' if share else 'n/a'} | "
              f"{statistics.mean(qa):.0f} / {statistics.mean(qg):.0f} | "
              f"{statistics.mean(ma):.0f} / {statistics.mean(mg):.0f} | "
              f"{'yes' if no_harm else 'no'} | {beats} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
